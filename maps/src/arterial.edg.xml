<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="A0" from="W" to="X" numLanes="3" speed="16.67" width="3.5"/>
    <edge id="-A0" from="X" to="W" numLanes="3" speed="16.67" width="3.5"/>
    <edge id="A1" from="X" to="E" numLanes="3" speed="16.67" width="3.5"/>
    <edge id="-A1" from="E" to="X" numLanes="3" speed="16.67" width="3.5"/>
    <edge id="SN0" from="S" to="X" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="-SN0" from="X" to="S" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="SN1" from="X" to="N" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="-SN1" from="N" to="X" numLanes="1" speed="13.89" width="3.5"/>
</edges>
