<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 16:44:16 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/straight_2lane.nod.xml"/>
        <edge-files value="src/straight_2lane.edg.xml"/>
    </input>

    <output>
        <output-file value="straight_2lane.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,0.00" origBoundary="0.00,0.00,400.00,0.00" projParameter="!"/>

    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" speed="13.89" length="0.10" width="3.50" shape="200.00,-5.25 200.00,-5.25"/>
        <lane id=":B_0_1" index="1" speed="13.89" length="0.10" width="3.50" shape="200.00,-1.75 200.00,-1.75"/>
    </edge>

    <edge id="E0" from="A" to="B" priority="-1">
        <lane id="E0_0" index="0" speed="13.89" length="200.00" width="3.50" shape="0.00,-5.25 200.00,-5.25"/>
        <lane id="E0_1" index="1" speed="13.89" length="200.00" width="3.50" shape="0.00,-1.75 200.00,-1.75"/>
    </edge>
    <edge id="E1" from="B" to="C" priority="-1">
        <lane id="E1_0" index="0" speed="13.89" length="200.00" width="3.50" shape="200.00,-5.25 400.00,-5.25"/>
        <lane id="E1_1" index="1" speed="13.89" length="200.00" width="3.50" shape="200.00,-1.75 400.00,-1.75"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-7.00"/>
    <junction id="B" type="priority" x="200.00" y="0.00" incLanes="E0_0 E0_1" intLanes=":B_0_0 :B_0_1" shape="200.00,0.00 200.00,-7.00 200.00,0.00" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="C" type="dead_end" x="400.00" y="0.00" incLanes="E1_0 E1_1" intLanes="" shape="400.00,-7.00 400.00,0.00"/>

    <connection from="E0" to="E1" fromLane="0" toLane="0" via=":B_0_0" dir="s" state="M"/>
    <connection from="E0" to="E1" fromLane="1" toLane="1" via=":B_0_1" dir="s" state="M"/>

    <connection from=":B_0" to="E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_0" to="E1" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
