<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="E0" from="A" to="B" numLanes="2" speed="13.89" width="3.5"/>
    <edge id="E1" from="B" to="C" numLanes="2" speed="13.89" width="3.5"/>
</edges>
