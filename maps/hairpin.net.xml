<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 16:44:17 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/hairpin.nod.xml"/>
        <edge-files value="src/hairpin.edg.xml"/>
    </input>

    <output>
        <output-file value="hairpin.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-80.00,0.00,12.00,24.00" origBoundary="-80.00,0.00,12.00,24.00" projParameter="!"/>

    <edge id=":h0_0" function="internal">
        <lane id=":h0_0_0" index="0" speed="11.11" length="0.17" width="3.50" shape="0.05,1.75 -0.11,1.75"/>
    </edge>
    <edge id=":h0_1" function="internal">
        <lane id=":h0_1_0" index="0" speed="11.11" length="0.32" width="3.50" shape="-0.11,-1.75 0.21,-1.74"/>
    </edge>
    <edge id=":h1_0" function="internal">
        <lane id=":h1_0_0" index="0" speed="11.11" length="0.30" width="3.50" shape="0.19,25.74 -0.11,25.75"/>
    </edge>
    <edge id=":h1_1" function="internal">
        <lane id=":h1_1_0" index="0" speed="11.11" length="0.16" width="3.50" shape="-0.11,22.25 0.05,22.25"/>
    </edge>

    <edge id="-bend" from="h1" to="h0" priority="-1" shape="0.00,24.00 0.99,23.96 1.98,23.84 2.95,23.63 3.90,23.35 4.82,22.99 5.71,22.55 6.56,22.05 7.37,21.47 8.13,20.83 8.83,20.13 9.47,19.37 10.05,18.56 10.55,17.71 10.99,16.82 11.35,15.90 11.63,14.95 11.84,13.97 11.96,12.99 12.00,12.00 11.96,11.01 11.84,10.03 11.63,9.05 11.35,8.10 10.99,7.18 10.55,6.29 10.05,5.44 9.47,4.63 8.83,3.87 8.13,3.17 7.37,2.53 6.56,1.95 5.71,1.45 4.82,1.01 3.90,0.65 2.95,0.37 1.98,0.16 0.99,0.04 0.00,0.00">
        <lane id="-bend_0" index="0" speed="11.11" length="32.08" width="3.50" shape="0.05,22.25 0.85,22.22 1.69,22.11 2.52,21.94 3.33,21.69 4.12,21.39 4.88,21.01 5.61,20.58 6.30,20.09 6.94,19.54 7.54,18.94 8.09,18.30 8.58,17.61 9.01,16.88 9.39,16.12 9.69,15.33 9.94,14.52 10.11,13.69 10.22,12.85 10.25,12.00 10.22,11.15 10.11,10.31 9.94,9.48 9.69,8.67 9.39,7.88 9.01,7.12 8.58,6.39 8.09,5.70 7.54,5.06 6.94,4.46 6.30,3.91 5.61,3.42 4.88,2.99 4.12,2.61 3.33,2.31 2.52,2.06 1.69,1.89 0.85,1.78 0.05,1.75"/>
    </edge>
    <edge id="-down" from="e" to="h1" priority="-1">
        <lane id="-down_0" index="0" speed="11.11" length="79.89" width="3.50" shape="-80.00,22.25 -0.11,22.25"/>
    </edge>
    <edge id="-up" from="h0" to="s" priority="-1">
        <lane id="-up_0" index="0" speed="11.11" length="79.89" width="3.50" shape="-0.11,1.75 -80.00,1.75"/>
    </edge>
    <edge id="bend" from="h0" to="h1" priority="-1" shape="0.00,0.00 0.99,0.04 1.98,0.16 2.95,0.37 3.90,0.65 4.82,1.01 5.71,1.45 6.56,1.95 7.37,2.53 8.13,3.17 8.83,3.87 9.47,4.63 10.05,5.44 10.55,6.29 10.99,7.18 11.35,8.10 11.63,9.05 11.84,10.03 11.96,11.01 12.00,12.00 11.96,12.99 11.84,13.97 11.63,14.95 11.35,15.90 10.99,16.82 10.55,17.71 10.05,18.56 9.47,19.37 8.83,20.13 8.13,20.83 7.37,21.47 6.56,22.05 5.71,22.55 4.82,22.99 3.90,23.35 2.95,23.63 1.98,23.84 0.99,23.96 0.00,24.00">
        <lane id="bend_0" index="0" speed="11.11" length="42.79" width="3.50" shape="0.21,-1.74 1.14,-1.70 2.26,-1.56 3.38,-1.33 4.46,-1.01 5.52,-0.59 6.54,-0.09 7.52,0.49 8.45,1.15 9.31,1.88 10.12,2.69 10.85,3.55 11.51,4.48 12.09,5.46 12.59,6.48 13.01,7.54 13.33,8.62 13.56,9.74 13.70,10.86 13.75,12.00 13.70,13.14 13.56,14.26 13.33,15.38 13.01,16.46 12.59,17.52 12.09,18.54 11.51,19.52 10.85,20.45 10.12,21.31 9.31,22.12 8.45,22.85 7.52,23.51 6.54,24.09 5.52,24.59 4.46,25.01 3.38,25.33 2.26,25.56 1.14,25.70 0.19,25.74"/>
    </edge>
    <edge id="down" from="h1" to="e" priority="-1">
        <lane id="down_0" index="0" speed="11.11" length="79.89" width="3.50" shape="-0.11,25.75 -80.00,25.75"/>
    </edge>
    <edge id="up" from="s" to="h0" priority="-1">
        <lane id="up_0" index="0" speed="11.11" length="79.89" width="3.50" shape="-80.00,-1.75 -0.11,-1.75"/>
    </edge>

    <junction id="e" type="dead_end" x="-80.00" y="24.00" incLanes="down_0" intLanes="" shape="-80.00,24.00 -80.00,27.50 -80.00,24.00"/>
    <junction id="h0" type="priority" x="0.00" y="0.00" incLanes="-bend_0 up_0" intLanes=":h0_0_0 :h0_1_0" shape="-0.02,3.50 0.29,-3.49 -0.11,-3.50 -0.11,3.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h1" type="priority" x="0.00" y="24.00" incLanes="bend_0 -down_0" intLanes=":h1_0_0 :h1_1_0" shape="0.25,27.49 -0.01,20.50 -0.11,27.50" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s" type="dead_end" x="-80.00" y="0.00" incLanes="-up_0" intLanes="" shape="-80.00,0.00 -80.00,3.50 -80.00,0.00"/>

    <connection from="-bend" to="-up" fromLane="0" toLane="0" via=":h0_0_0" dir="s" state="M"/>
    <connection from="-down" to="-bend" fromLane="0" toLane="0" via=":h1_1_0" dir="s" state="M"/>
    <connection from="bend" to="down" fromLane="0" toLane="0" via=":h1_0_0" dir="s" state="M"/>
    <connection from="up" to="bend" fromLane="0" toLane="0" via=":h0_1_0" dir="s" state="M"/>

    <connection from=":h0_0" to="-up" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h0_1" to="bend" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1_0" to="down" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h1_1" to="-bend" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
