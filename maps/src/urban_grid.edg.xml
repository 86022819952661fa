<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="J00toJ10" from="J00" to="J10" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J10toJ00" from="J10" to="J00" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J00toJ01" from="J00" to="J01" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J01toJ00" from="J01" to="J00" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J01toJ11" from="J01" to="J11" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J11toJ01" from="J11" to="J01" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J01toJ02" from="J01" to="J02" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J02toJ01" from="J02" to="J01" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J02toJ12" from="J02" to="J12" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J12toJ02" from="J12" to="J02" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J10toJ20" from="J10" to="J20" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J20toJ10" from="J20" to="J10" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J10toJ11" from="J10" to="J11" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J11toJ10" from="J11" to="J10" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J11toJ21" from="J11" to="J21" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J21toJ11" from="J21" to="J11" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J11toJ12" from="J11" to="J12" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J12toJ11" from="J12" to="J11" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J12toJ22" from="J12" to="J22" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J22toJ12" from="J22" to="J12" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J20toJ21" from="J20" to="J21" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J21toJ20" from="J21" to="J20" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J21toJ22" from="J21" to="J22" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J22toJ21" from="J22" to="J21" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="WtoJ01" from="W" to="J01" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J01toW" from="J01" to="W" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="J21toE" from="J21" to="E" numLanes="1" speed="13.89" width="3.5"/>
    <edge id="EtoJ21" from="E" to="J21" numLanes="1" speed="13.89" width="3.5"/>
</edges>
