<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="S0" from="A" to="B" numLanes="1" speed="8.33" width="7.2"/>
    <edge id="S1" from="B" to="C" numLanes="1" speed="8.33" width="7.2"/>
</edges>
