<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 16:44:17 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/narrow_street.nod.xml"/>
        <edge-files value="src/narrow_street.edg.xml"/>
    </input>

    <output>
        <output-file value="narrow_street.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.junctions.radius value="9"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="8"/>
    </junctions>

    <report>
        <xml-validation value="never"/>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="8" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,300.00,0.00" origBoundary="0.00,0.00,300.00,0.00" projParameter="!"/>

    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="8.33" length="0.10" width="7.20" shape="150.00,-3.60 150.00,-3.60"/>
    </edge>

    <edge id="S0" from="A" to="B" priority="-1">
        <lane id="S0_0" index="0" speed="8.33" length="150.00" width="7.20" shape="0.00,-3.60 150.00,-3.60"/>
    </edge>
    <edge id="S1" from="B" to="C" priority="-1">
        <lane id="S1_0" index="0" speed="8.33" length="150.00" width="7.20" shape="150.00,-3.60 300.00,-3.60"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-7.20"/>
    <junction id="B" type="priority" x="150.00" y="0.00" incLanes="S0_0" intLanes=":B_0_0" shape="150.00,0.00 150.00,-7.20 150.00,0.00" radius="1.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="C" type="dead_end" x="300.00" y="0.00" incLanes="S1_0" intLanes="" shape="300.00,-7.20 300.00,0.00"/>

    <connection from="S0" to="S1" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="M"/>

    <connection from=":B_0" to="S1" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
