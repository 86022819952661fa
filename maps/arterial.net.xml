<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 16:44:17 by Eclipse SUMO netconvert Version 1.15.0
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

    <location netOffset="0.00,0.00" convBoundary="0.00,-150.00,800.00,150.00" origBoundary="0.00,-150.00,800.00,150.00" projParameter="!"/>

    <edge id=":X_0" function="internal">
        <lane id=":X_0_0" index="0" speed="8.81" length="17.34" width="3.50" shape="398.25,19.50 397.58,14.80 395.56,11.44 392.20,9.42 387.50,8.75"/>
    </edge>
    <edge id=":X_1" function="internal">
        <lane id=":X_1_0" index="0" speed="13.89" length="39.00" width="3.50" shape="398.25,19.50 398.25,-19.50"/>
    </edge>
    <edge id=":X_2" function="internal">
        <lane id=":X_2_0" index="0" speed="11.23" length="8.96" width="3.50" shape="398.25,19.50 399.10,10.58"/>
    </edge>
    <edge id=":X_16" function="internal">
        <lane id=":X_16_0" index="0" speed="11.23" length="19.89" width="3.50" shape="399.10,10.58 399.14,10.20 401.81,3.56 406.27,-0.42 412.50,-1.75"/>
    </edge>
    <edge id=":X_3" function="internal">
        <lane id=":X_3_0" index="0" speed="8.81" length="17.34" width="3.50" shape="412.50,8.75 407.80,9.42 404.44,11.44 402.42,14.80 401.75,19.50"/>
    </edge>
    <edge id=":X_4" function="internal">
        <lane id=":X_4_0" index="0" speed="16.67" length="25.00" width="3.50" shape="412.50,8.75 387.50,8.75"/>
        <lane id=":X_4_1" index="1" speed="16.67" length="25.00" width="3.50" shape="412.50,5.25 387.50,5.25"/>
        <lane id=":X_4_2" index="2" speed="16.67" length="25.00" width="3.50" shape="412.50,1.75 387.50,1.75"/>
    </edge>
    <edge id=":X_7" function="internal">
        <lane id=":X_7_0" index="0" speed="11.23" length="4.17" width="3.50" shape="412.50,1.75 408.42,0.88"/>
    </edge>
    <edge id=":X_17" function="internal">
        <lane id=":X_17_0" index="0" speed="11.23" length="24.67" width="3.50" shape="408.42,0.88 406.27,0.42 401.81,-3.56 399.14,-10.20 398.25,-19.50"/>
    </edge>
    <edge id=":X_8" function="internal">
        <lane id=":X_8_0" index="0" speed="8.81" length="17.34" width="3.50" shape="401.75,-19.50 402.42,-14.80 404.44,-11.44 407.80,-9.42 412.50,-8.75"/>
    </edge>
    <edge id=":X_9" function="internal">
        <lane id=":X_9_0" index="0" speed="13.89" length="39.00" width="3.50" shape="401.75,-19.50 401.75,19.50"/>
    </edge>
    <edge id=":X_10" function="internal">
        <lane id=":X_10_0" index="0" speed="11.23" length="8.96" width="3.50" shape="401.75,-19.50 400.90,-10.58"/>
    </edge>
    <edge id=":X_18" function="internal">
        <lane id=":X_18_0" index="0" speed="11.23" length="19.89" width="3.50" shape="400.90,-10.58 400.86,-10.20 398.19,-3.56 393.73,0.42 387.50,1.75"/>
    </edge>
    <edge id=":X_11" function="internal">
        <lane id=":X_11_0" index="0" speed="8.81" length="17.34" width="3.50" shape="387.50,-8.75 392.20,-9.42 395.56,-11.44 397.58,-14.80 398.25,-19.50"/>
    </edge>
    <edge id=":X_12" function="internal">
        <lane id=":X_12_0" index="0" speed="16.67" length="25.00" width="3.50" shape="387.50,-8.75 412.50,-8.75"/>
        <lane id=":X_12_1" index="1" speed="16.67" length="25.00" width="3.50" shape="387.50,-5.25 412.50,-5.25"/>
        <lane id=":X_12_2" index="2" speed="16.67" length="25.00" width="3.50" shape="387.50,-1.75 412.50,-1.75"/>
    </edge>
    <edge id=":X_15" function="internal">
        <lane id=":X_15_0" index="0" speed="11.23" length="4.17" width="3.50" shape="387.50,-1.75 391.58,-0.88"/>
    </edge>
    <edge id=":X_19" function="internal">
        <lane id=":X_19_0" index="0" speed="11.23" length="24.67" width="3.50" shape="391.58,-0.88 393.73,-0.42 398.19,3.56 400.86,10.20 401.75,19.50"/>
    </edge>

    <edge id="-A0" from="X" to="W" priority="-1">
        <lane id="-A0_0" index="0" speed="16.67" length="387.50" width="3.50" shape="387.50,8.75 0.00,8.75"/>
        <lane id="-A0_1" index="1" speed="16.67" length="387.50" width="3.50" shape="387.50,5.25 0.00,5.25"/>
        <lane id="-A0_2" index="2" speed="16.67" length="387.50" width="3.50" shape="387.50,1.75 0.00,1.75"/>
    </edge>
    <edge id="-A1" from="E" to="X" priority="-1">
        <lane id="-A1_0" index="0" speed="16.67" length="387.50" width="3.50" shape="800.00,8.75 412.50,8.75"/>
        <lane id="-A1_1" index="1" speed="16.67" length="387.50" width="3.50" shape="800.00,5.25 412.50,5.25"/>
        <lane id="-A1_2" index="2" speed="16.67" length="387.50" width="3.50" shape="800.00,1.75 412.50,1.75"/>
    </edge>
    <edge id="-SN0" from="X" to="S" priority="-1">
        <lane id="-SN0_0" index="0" speed="13.89" length="130.50" width="3.50" shape="398.25,-19.50 398.25,-150.00"/>
    </edge>
    <edge id="-SN1" from="N" to="X" priority="-1">
        <lane id="-SN1_0" index="0" speed="13.89" length="130.50" width="3.50" shape="398.25,150.00 398.25,19.50"/>
    </edge>
    <edge id="A0" from="W" to="X" priority="-1">
        <lane id="A0_0" index="0" speed="16.67" length="387.50" width="3.50" shape="0.00,-8.75 387.50,-8.75"/>
        <lane id="A0_1" index="1" speed="16.67" length="387.50" width="3.50" shape="0.00,-5.25 387.50,-5.25"/>
        <lane id="A0_2" index="2" speed="16.67" length="387.50" width="3.50" shape="0.00,-1.75 387.50,-1.75"/>
    </edge>
    <edge id="A1" from="X" to="E" priority="-1">
        <lane id="A1_0" index="0" speed="16.67" length="387.50" width="3.50" shape="412.50,-8.75 800.00,-8.75"/>
        <lane id="A1_1" index="1" speed="16.67" length="387.50" width="3.50" shape="412.50,-5.25 800.00,-5.25"/>
        <lane id="A1_2" index="2" speed="16.67" length="387.50" width="3.50" shape="412.50,-1.75 800.00,-1.75"/>
    </edge>
    <edge id="SN0" from="S" to="X" priority="-1">
        <lane id="SN0_0" index="0" speed="13.89" length="130.50" width="3.50" shape="401.75,-150.00 401.75,-19.50"/>
    </edge>
    <edge id="SN1" from="X" to="N" priority="-1">
        <lane id="SN1_0" index="0" speed="13.89" length="130.50" width="3.50" shape="401.75,19.50 401.75,150.00"/>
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
    <junction id="X" type="traffic_light" x="400.00" y="0.00" incLanes="-SN1_0 -A1_0 -A1_1 -A1_2 SN0_0 A0_0 A0_1 A0_2" intLanes=":X_0_0 :X_1_0 :X_16_0 :X_3_0 :X_4_0 :X_4_1 :X_4_2 :X_17_0 :X_8_0 :X_9_0 :X_18_0 :X_11_0 :X_12_0 :X_12_1 :X_12_2 :X_19_0" shape="396.50,19.50 403.50,19.50 403.94,15.94 404.50,14.50 405.28,13.28 406.28,12.28 407.50,11.50 408.94,10.94 410.61,10.61 412.50,10.50 412.50,-10.50 408.94,-10.94 407.50,-11.50 406.28,-12.28 405.28,-13.28 404.50,-14.50 403.94,-15.94 403.61,-17.61 403.50,-19.50 396.50,-19.50 396.06,-15.94 395.50,-14.50 394.72,-13.28 393.72,-12.28 392.50,-11.50 391.06,-10.94 389.39,-10.61 387.50,-10.50 387.50,10.50 391.06,10.94 392.50,11.50 393.72,12.28 394.72,13.28 395.50,14.50 396.06,15.94 396.39,17.61" radius="9.00">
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

    <junction id=":X_16_0" type="internal" x="399.10" y="10.58" incLanes=":X_2_0 SN0_0" intLanes=":X_4_0 :X_4_1 :X_4_2 :X_7_0 :X_8_0 :X_9_0 :X_12_0 :X_12_1 :X_12_2 :X_15_0"/>
    <junction id=":X_17_0" type="internal" x="408.42" y="0.88" incLanes=":X_7_0 A0_0 A0_1 A0_2" intLanes=":X_1_0 :X_2_0 :X_9_0 :X_10_0 :X_11_0 :X_12_0 :X_12_1 :X_12_2"/>
    <junction id=":X_18_0" type="internal" x="400.90" y="-10.58" incLanes=":X_10_0 -SN1_0" intLanes=":X_0_0 :X_1_0 :X_4_0 :X_4_1 :X_4_2 :X_7_0 :X_12_0 :X_12_1 :X_12_2 :X_15_0"/>
    <junction id=":X_19_0" type="internal" x="391.58" y="-0.88" incLanes=":X_15_0 -A1_0 -A1_1 -A1_2" intLanes=":X_1_0 :X_2_0 :X_3_0 :X_4_0 :X_4_1 :X_4_2 :X_9_0 :X_10_0"/>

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
