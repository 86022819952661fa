<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 16:31:19 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/arterial.nod.xml"/>
        <edge-files value="src/arterial.edg.xml"/>
    </input>

    <output>
        <output-file value="arterial.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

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

    <location netOffset="0.00,0.00" convBoundary="0.00,-150.00,800.00,150.00" origBoundary="0.00,-150.00,800.00,150.00" projParameter="!"/>

    <edge id=":X_0" function="internal">
        <lane id=":X_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="398.25,14.50 397.89,11.98 396.81,10.19 395.02,9.11 392.50,8.75"/>
    </edge>
    <edge id=":X_1" function="internal">
        <lane id=":X_1_0" index="0" speed="13.89" length="29.00" width="3.50" shape="398.25,14.50 398.25,-14.50"/>
    </edge>
    <edge id=":X_2" function="internal">
        <lane id=":X_2_0" index="0" speed="9.62" length="7.90" width="3.50" shape="398.25,14.50 398.83,7.39 399.08,6.67"/>
    </edge>
    <edge id=":X_16" function="internal">
        <lane id=":X_16_0" index="0" speed="9.62" length="12.97" width="3.50" shape="399.08,6.67 400.56,2.31 403.45,-0.73 407.50,-1.75"/>
    </edge>
    <edge id=":X_3" function="internal">
        <lane id=":X_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="407.50,8.75 404.98,9.11 403.19,10.19 402.11,11.98 401.75,14.50"/>
    </edge>
    <edge id=":X_4" function="internal">
        <lane id=":X_4_0" index="0" speed="16.67" length="15.00" width="3.50" shape="407.50,8.75 392.50,8.75"/>
        <lane id=":X_4_1" index="1" speed="16.67" length="15.00" width="3.50" shape="407.50,5.25 392.50,5.25"/>
        <lane id=":X_4_2" index="2" speed="16.67" length="15.00" width="3.50" shape="407.50,1.75 392.50,1.75"/>
    </edge>
    <edge id=":X_7" function="internal">
        <lane id=":X_7_0" index="0" speed="9.62" length="3.60" width="3.50" shape="407.50,1.75 404.01,0.87"/>
    </edge>
    <edge id=":X_17" function="internal">
        <lane id=":X_17_0" index="0" speed="9.62" length="17.27" width="3.50" shape="404.01,0.87 403.45,0.73 400.56,-2.31 398.83,-7.39 398.25,-14.50"/>
    </edge>
    <edge id=":X_8" function="internal">
        <lane id=":X_8_0" index="0" speed="6.62" length="9.27" width="3.50" shape="401.75,-14.50 402.11,-11.98 403.19,-10.19 404.98,-9.11 407.50,-8.75"/>
    </edge>
    <edge id=":X_9" function="internal">
        <lane id=":X_9_0" index="0" speed="13.89" length="29.00" width="3.50" shape="401.75,-14.50 401.75,14.50"/>
    </edge>
    <edge id=":X_10" function="internal">
        <lane id=":X_10_0" index="0" speed="9.62" length="7.90" width="3.50" shape="401.75,-14.50 401.17,-7.39 400.92,-6.67"/>
    </edge>
    <edge id=":X_18" function="internal">
        <lane id=":X_18_0" index="0" speed="9.62" length="12.97" width="3.50" shape="400.92,-6.67 399.44,-2.31 396.55,0.73 392.50,1.75"/>
    </edge>
    <edge id=":X_11" function="internal">
        <lane id=":X_11_0" index="0" speed="6.62" length="9.27" width="3.50" shape="392.50,-8.75 395.02,-9.11 396.81,-10.19 397.89,-11.98 398.25,-14.50"/>
    </edge>
    <edge id=":X_12" function="internal">
        <lane id=":X_12_0" index="0" speed="16.67" length="15.00" width="3.50" shape="392.50,-8.75 407.50,-8.75"/>
        <lane id=":X_12_1" index="1" speed="16.67" length="15.00" width="3.50" shape="392.50,-5.25 407.50,-5.25"/>
        <lane id=":X_12_2" index="2" speed="16.67" length="15.00" width="3.50" shape="392.50,-1.75 407.50,-1.75"/>
    </edge>
    <edge id=":X_15" function="internal">
        <lane id=":X_15_0" index="0" speed="9.62" length="3.60" width="3.50" shape="392.50,-1.75 395.99,-0.87"/>
    </edge>
    <edge id=":X_19" function="internal">
        <lane id=":X_19_0" index="0" speed="9.62" length="17.27" width="3.50" shape="395.99,-0.87 396.55,-0.73 399.44,2.31 401.17,7.39 401.75,14.50"/>
    </edge>

    <edge id="-A0" from="X" to="W" priority="-1">
        <lane id="-A0_0" index="0" speed="16.67" length="392.50" width="3.50" shape="392.50,8.75 0.00,8.75"/>
        <lane id="-A0_1" index="1" speed="16.67" length="392.50" width="3.50" shape="392.50,5.25 0.00,5.25"/>
        <lane id="-A0_2" index="2" speed="16.67" length="392.50" width="3.50" shape="392.50,1.75 0.00,1.75"/>
    </edge>
    <edge id="-A1" from="E" to="X" priority="-1">
        <lane id="-A1_0" index="0" speed="16.67" length="392.50" width="3.50" shape="800.00,8.75 407.50,8.75"/>
        <lane id="-A1_1" index="1" speed="16.67" length="392.50" width="3.50" shape="800.00,5.25 407.50,5.25"/>
        <lane id="-A1_2" index="2" speed="16.67" length="392.50" width="3.50" shape="800.00,1.75 407.50,1.75"/>
    </edge>
    <edge id="-SN0" from="X" to="S" priority="-1">
        <lane id="-SN0_0" index="0" speed="13.89" length="135.50" width="3.50" shape="398.25,-14.50 398.25,-150.00"/>
    </edge>
    <edge id="-SN1" from="N" to="X" priority="-1">
        <lane id="-SN1_0" index="0" speed="13.89" length="135.50" width="3.50" shape="398.25,150.00 398.25,14.50"/>
    </edge>
    <edge id="A0" from="W" to="X" priority="-1">
        <lane id="A0_0" index="0" speed="16.67" length="392.50" width="3.50" shape="0.00,-8.75 392.50,-8.75"/>
        <lane id="A0_1" index="1" speed="16.67" length="392.50" width="3.50" shape="0.00,-5.25 392.50,-5.25"/>
        <lane id="A0_2" index="2" speed="16.67" length="392.50" width="3.50" shape="0.00,-1.75 392.50,-1.75"/>
    </edge>
    <edge id="A1" from="X" to="E" priority="-1">
        <lane id="A1_0" index="0" speed="16.67" length="392.50" width="3.50" shape="407.50,-8.75 800.00,-8.75"/>
        <lane id="A1_1" index="1" speed="16.67" length="392.50" width="3.50" shape="407.50,-5.25 800.00,-5.25"/>
        <lane id="A1_2" index="2" speed="16.67" length="392.50" width="3.50" shape="407.50,-1.75 800.00,-1.75"/>
    </edge>
    <edge id="SN0" from="S" to="X" priority="-1">
        <lane id="SN0_0" index="0" speed="13.89" length="135.50" width="3.50" shape="401.75,-150.00 401.75,-14.50"/>
    </edge>
    <edge id="SN1" from="X" to="N" priority="-1">
        <lane id="SN1_0" index="0" speed="13.89" length="135.50" width="3.50" shape="401.75,14.50 401.75,150.00"/>
    </edge>

    <tlLogic id="X" type="static" programID="0" offset="0">
        <phase duration="41" state="rrrGGGGgrrrGGGGg"/>
        <phase duration="4"  state="rrryyyyyrrryyyyy"/>
        <phase duration="41" state="GGgrrrrrGGgrrrrr"/>
        <phase duration="4"  state="yyyrrrrryyyrrrrr"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="800.00" y="0.00" incLanes="A1_0 A1_1 A1_2" intLanes="" shape="800.00,0.00 800.00,-10.50 800.00,0.00"/>
    <junction id="N" type="dead_end" x="400.00" y="150.00" incLanes="SN1_0" intLanes="" shape="400.00,150.00 403.50,150.00 400.00,150.00"/>
    <junction id="S" type="dead_end" x="400.00" y="-150.00" incLanes="-SN0_0" intLanes="" shape="400.00,-150.00 396.50,-150.00 400.00,-150.00"/>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="-A0_0 -A0_1 -A0_2" intLanes="" shape="0.00,0.00 0.00,10.50 0.00,0.00"/>
    <junction id="X" type="traffic_light" x="400.00" y="0.00" incLanes="-SN1_0 -A1_0 -A1_1 -A1_2 SN0_0 A0_0 A0_1 A0_2" intLanes=":X_0_0 :X_1_0 :X_16_0 :X_3_0 :X_4_0 :X_4_1 :X_4_2 :X_17_0 :X_8_0 :X_9_0 :X_18_0 :X_11_0 :X_12_0 :X_12_1 :X_12_2 :X_19_0" shape="396.50,14.50 403.50,14.50 403.70,12.92 403.94,12.28 404.29,11.73 404.73,11.29 405.28,10.94 405.92,10.70 406.66,10.55 407.50,10.50 407.50,-10.50 405.92,-10.70 405.28,-10.94 404.73,-11.29 404.29,-11.73 403.94,-12.28 403.70,-12.92 403.55,-13.66 403.50,-14.50 396.50,-14.50 396.30,-12.92 396.06,-12.28 395.71,-11.73 395.27,-11.29 394.72,-10.94 394.08,-10.70 393.34,-10.55 392.50,-10.50 392.50,10.50 394.08,10.70 394.72,10.94 395.27,11.29 395.71,11.73 396.06,12.28 396.30,12.92 396.45,13.66">
        <request index="0"  response="0000000001110000" foes="0000000001110000" cont="0"/>
        <request index="1"  response="1111100011110000" foes="1111110011110000" cont="0"/>
        <request index="2"  response="1111001011110000" foes="1111001011110000" cont="1"/>
        <request index="3"  response="0000000000000000" foes="1000001000000000" cont="0"/>
        <request index="4"  response="0000010000000100" foes="1000011000000111" cont="0"/>
        <request index="5"  response="0000010000000100" foes="1000011000000111" cont="0"/>
        <request index="6"  response="0000010000000100" foes="1000011000000111" cont="0"/>
        <request index="7"  response="0111110000000100" foes="0111111000000110" cont="1"/>
        <request index="8"  response="0111000000000000" foes="0111000000000000" cont="0"/>
        <request index="9"  response="1111000011111000" foes="1111000011111100" cont="0"/>
        <request index="10" response="1111000011110010" foes="1111000011110010" cont="1"/>
        <request index="11" response="0000000000000000" foes="0000000010000010" cont="0"/>
        <request index="12" response="0000010000000100" foes="0000011110000110" cont="0"/>
        <request index="13" response="0000010000000100" foes="0000011110000110" cont="0"/>
        <request index="14" response="0000010000000100" foes="0000011110000110" cont="0"/>
        <request index="15" response="0000010001111100" foes="0000011001111110" cont="1"/>
    </junction>

    <junction id=":X_16_0" type="internal" x="399.08" y="6.67" incLanes=":X_2_0 SN0_0" intLanes=":X_4_0 :X_4_1 :X_4_2 :X_7_0 :X_8_0 :X_9_0 :X_12_0 :X_12_1 :X_12_2 :X_15_0"/>
    <junction id=":X_17_0" type="internal" x="404.01" y="0.87" incLanes=":X_7_0 A0_0 A0_1 A0_2" intLanes=":X_1_0 :X_2_0 :X_9_0 :X_10_0 :X_11_0 :X_12_0 :X_12_1 :X_12_2"/>
    <junction id=":X_18_0" type="internal" x="400.92" y="-6.67" incLanes=":X_10_0 -SN1_0" intLanes=":X_0_0 :X_1_0 :X_4_0 :X_4_1 :X_4_2 :X_7_0 :X_12_0 :X_12_1 :X_12_2 :X_15_0"/>
    <junction id=":X_19_0" type="internal" x="395.99" y="-0.87" incLanes=":X_15_0 -A1_0 -A1_1 -A1_2" intLanes=":X_1_0 :X_2_0 :X_3_0 :X_4_0 :X_4_1 :X_4_2 :X_9_0 :X_10_0"/>

    <connection from="-A1" to="SN1" fromLane="0" toLane="0" via=":X_3_0" tl="X" linkIndex="3" dir="r" state="O"/>
    <connection from="-A1" to="-A0" fromLane="0" toLane="0" via=":X_4_0" tl="X" linkIndex="4" dir="s" state="O"/>
    <connection from="-A1" to="-A0" fromLane="1" toLane="1" via=":X_4_1" tl="X" linkIndex="5" dir="s" state="O"/>
    <connection from="-A1" to="-A0" fromLane="2" toLane="2" via=":X_4_2" tl="X" linkIndex="6" dir="s" state="O"/>
    <connection from="-A1" to="-SN0" fromLane="2" toLane="0" via=":X_7_0" tl="X" linkIndex="7" dir="l" state="o"/>
    <connection from="-SN1" to="-A0" fromLane="0" toLane="0" via=":X_0_0" tl="X" linkIndex="0" dir="r" state="o"/>
    <connection from="-SN1" to="-SN0" fromLane="0" toLane="0" via=":X_1_0" tl="X" linkIndex="1" dir="s" state="o"/>
    <connection from="-SN1" to="A1" fromLane="0" toLane="2" via=":X_2_0" tl="X" linkIndex="2" dir="l" state="o"/>
    <connection from="A0" to="-SN0" fromLane="0" toLane="0" via=":X_11_0" tl="X" linkIndex="11" dir="r" state="O"/>
    <connection from="A0" to="A1" fromLane="0" toLane="0" via=":X_12_0" tl="X" linkIndex="12" dir="s" state="O"/>
    <connection from="A0" to="A1" fromLane="1" toLane="1" via=":X_12_1" tl="X" linkIndex="13" dir="s" state="O"/>
    <connection from="A0" to="A1" fromLane="2" toLane="2" via=":X_12_2" tl="X" linkIndex="14" dir="s" state="O"/>
    <connection from="A0" to="SN1" fromLane="2" toLane="0" via=":X_15_0" tl="X" linkIndex="15" dir="l" state="o"/>
    <connection from="SN0" to="A1" fromLane="0" toLane="0" via=":X_8_0" tl="X" linkIndex="8" dir="r" state="o"/>
    <connection from="SN0" to="SN1" fromLane="0" toLane="0" via=":X_9_0" tl="X" linkIndex="9" dir="s" state="o"/>
    <connection from="SN0" to="-A0" fromLane="0" toLane="2" via=":X_10_0" tl="X" linkIndex="10" dir="l" state="o"/>

    <connection from=":X_0" to="-A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":X_1" to="-SN0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_2" to="A1" fromLane="0" toLane="2" via=":X_16_0" dir="l" state="m"/>
    <connection from=":X_16" to="A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":X_3" to="SN1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":X_4" to="-A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_4" to="-A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":X_4" to="-A0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":X_7" to="-SN0" fromLane="0" toLane="0" via=":X_17_0" dir="l" state="m"/>
    <connection from=":X_17" to="-SN0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":X_8" to="A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":X_9" to="SN1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_10" to="-A0" fromLane="0" toLane="2" via=":X_18_0" dir="l" state="m"/>
    <connection from=":X_18" to="-A0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":X_11" to="-SN0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":X_12" to="A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":X_12" to="A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":X_12" to="A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":X_15" to="SN1" fromLane="0" toLane="0" via=":X_19_0" dir="l" state="m"/>
    <connection from=":X_19" to="SN1" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
