<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 16:44:17 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/urban_grid.nod.xml"/>
        <edge-files value="src/urban_grid.edg.xml"/>
    </input>

    <output>
        <output-file value="urban_grid.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-80.00,0.00,280.00,200.00" origBoundary="-80.00,0.00,280.00,200.00" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="-1.75,3.50 -1.42,1.20 -0.44,-0.44 1.20,-1.42 3.50,-1.75"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="3.50,1.75 2.73,1.86 2.19,2.19 1.86,2.73 1.75,3.50"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="8.81" length="17.34" width="3.50" shape="-1.75,112.50 -2.42,107.80 -4.44,104.44 -7.80,102.42 -12.50,101.75"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="13.89" length="25.00" width="3.50" shape="-1.75,112.50 -1.75,87.50"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" speed="10.07" length="6.07" width="3.50" shape="-1.75,112.50 -0.89,106.49"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" speed="10.07" length="16.91" width="3.50" shape="-0.89,106.49 -0.86,106.27 1.81,101.81 6.27,99.14 12.50,98.25"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="8.81" length="17.34" width="3.50" shape="12.50,101.75 7.80,102.42 4.44,104.44 2.42,107.80 1.75,112.50"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="13.89" length="25.00" width="3.50" shape="12.50,101.75 -12.50,101.75"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="10.07" length="6.07" width="3.50" shape="12.50,101.75 6.49,100.89"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" speed="10.07" length="16.91" width="3.50" shape="6.49,100.89 6.27,100.86 1.81,98.19 -0.86,93.73 -1.75,87.50"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="8.81" length="17.34" width="3.50" shape="1.75,87.50 2.42,92.20 4.44,95.56 7.80,97.58 12.50,98.25"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" speed="13.89" length="25.00" width="3.50" shape="1.75,87.50 1.75,112.50"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" speed="10.07" length="6.07" width="3.50" shape="1.75,87.50 0.89,93.51"/>
    </edge>
    <edge id=":J01_14" function="internal">
        <lane id=":J01_14_0" index="0" speed="10.07" length="16.91" width="3.50" shape="0.89,93.51 0.86,93.73 -1.81,98.19 -6.27,100.86 -12.50,101.75"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" speed="8.81" length="17.34" width="3.50" shape="-12.50,98.25 -7.80,97.58 -4.44,95.56 -2.42,92.20 -1.75,87.50"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" speed="13.89" length="25.00" width="3.50" shape="-12.50,98.25 12.50,98.25"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" speed="10.07" length="6.07" width="3.50" shape="-12.50,98.25 -6.49,99.11"/>
    </edge>
    <edge id=":J01_15" function="internal">
        <lane id=":J01_15_0" index="0" speed="10.07" length="16.91" width="3.50" shape="-6.49,99.11 -6.27,99.14 -1.81,101.81 0.86,106.27 1.75,112.50"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="3.50,201.75 1.20,201.42 -0.44,200.44 -1.42,198.80 -1.75,196.50"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="1.75,196.50 1.86,197.27 2.19,197.81 2.73,198.14 3.50,198.25"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="8.81" length="17.34" width="3.50" shape="98.25,12.50 97.58,7.80 95.56,4.44 92.20,2.42 87.50,1.75"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="10.07" length="22.98" width="3.50" shape="98.25,12.50 99.14,6.27 101.81,1.81 106.27,-0.86 112.50,-1.75"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="8.81" length="17.34" width="3.50" shape="112.50,1.75 107.80,2.42 104.44,4.44 102.42,7.80 101.75,12.50"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="13.89" length="25.00" width="3.50" shape="112.50,1.75 87.50,1.75"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="13.89" length="25.00" width="3.50" shape="87.50,-1.75 112.50,-1.75"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" speed="10.07" length="22.98" width="3.50" shape="87.50,-1.75 93.73,-0.86 98.19,1.81 100.86,6.27 101.75,12.50"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="8.81" length="17.34" width="3.50" shape="98.25,112.50 97.58,107.80 95.56,104.44 92.20,102.42 87.50,101.75"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="13.89" length="25.00" width="3.50" shape="98.25,112.50 98.25,87.50"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" speed="10.07" length="6.07" width="3.50" shape="98.25,112.50 99.11,106.49"/>
    </edge>
    <edge id=":J11_12" function="internal">
        <lane id=":J11_12_0" index="0" speed="10.07" length="16.91" width="3.50" shape="99.11,106.49 99.14,106.27 101.81,101.81 106.27,99.14 112.50,98.25"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="8.81" length="17.34" width="3.50" shape="112.50,101.75 107.80,102.42 104.44,104.44 102.42,107.80 101.75,112.50"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="13.89" length="25.00" width="3.50" shape="112.50,101.75 87.50,101.75"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="10.07" length="6.07" width="3.50" shape="112.50,101.75 106.49,100.89"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" speed="10.07" length="16.91" width="3.50" shape="106.49,100.89 106.27,100.86 101.81,98.19 99.14,93.73 98.25,87.50"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="8.81" length="17.34" width="3.50" shape="101.75,87.50 102.42,92.20 104.44,95.56 107.80,97.58 112.50,98.25"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="13.89" length="25.00" width="3.50" shape="101.75,87.50 101.75,112.50"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="10.07" length="6.07" width="3.50" shape="101.75,87.50 100.89,93.51"/>
    </edge>
    <edge id=":J11_14" function="internal">
        <lane id=":J11_14_0" index="0" speed="10.07" length="16.91" width="3.50" shape="100.89,93.51 100.86,93.73 98.19,98.19 93.73,100.86 87.50,101.75"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" speed="8.81" length="17.34" width="3.50" shape="87.50,98.25 92.20,97.58 95.56,95.56 97.58,92.20 98.25,87.50"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" speed="13.89" length="25.00" width="3.50" shape="87.50,98.25 112.50,98.25"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="10.07" length="6.07" width="3.50" shape="87.50,98.25 93.51,99.11"/>
    </edge>
    <edge id=":J11_15" function="internal">
        <lane id=":J11_15_0" index="0" speed="10.07" length="16.91" width="3.50" shape="93.51,99.11 93.73,99.14 98.19,101.81 100.86,106.27 101.75,112.50"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="13.89" length="25.00" width="3.50" shape="112.50,201.75 87.50,201.75"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="10.07" length="22.98" width="3.50" shape="112.50,201.75 106.27,200.86 101.81,198.19 99.14,193.73 98.25,187.50"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" speed="8.81" length="17.34" width="3.50" shape="101.75,187.50 102.42,192.20 104.44,195.56 107.80,197.58 112.50,198.25"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="10.07" length="22.98" width="3.50" shape="101.75,187.50 100.86,193.73 98.19,198.19 93.73,200.86 87.50,201.75"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="8.81" length="17.34" width="3.50" shape="87.50,198.25 92.20,197.58 95.56,195.56 97.58,192.20 98.25,187.50"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" speed="13.89" length="25.00" width="3.50" shape="87.50,198.25 112.50,198.25"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="4.08" length="2.82" width="3.50" shape="198.25,3.50 198.14,2.73 197.81,2.19 197.27,1.86 196.50,1.75"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="6.36" length="8.47" width="3.50" shape="196.50,-1.75 198.80,-1.42 200.44,-0.44 201.42,1.20 201.75,3.50"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="8.81" length="17.34" width="3.50" shape="198.25,112.50 197.58,107.80 195.56,104.44 192.20,102.42 187.50,101.75"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="13.89" length="25.00" width="3.50" shape="198.25,112.50 198.25,87.50"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" speed="10.07" length="6.07" width="3.50" shape="198.25,112.50 199.11,106.49"/>
    </edge>
    <edge id=":J21_12" function="internal">
        <lane id=":J21_12_0" index="0" speed="10.07" length="16.91" width="3.50" shape="199.11,106.49 199.14,106.27 201.81,101.81 206.27,99.14 212.50,98.25"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="8.81" length="17.34" width="3.50" shape="212.50,101.75 207.80,102.42 204.44,104.44 202.42,107.80 201.75,112.50"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" speed="13.89" length="25.00" width="3.50" shape="212.50,101.75 187.50,101.75"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" speed="10.07" length="22.98" width="3.50" shape="212.50,101.75 206.27,100.86 201.81,98.19 199.14,93.73 198.25,87.50"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" speed="8.81" length="17.34" width="3.50" shape="201.75,87.50 202.42,92.20 204.44,95.56 207.80,97.58 212.50,98.25"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" speed="13.89" length="25.00" width="3.50" shape="201.75,87.50 201.75,112.50"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" speed="10.07" length="6.07" width="3.50" shape="201.75,87.50 200.89,93.51"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" speed="10.07" length="16.91" width="3.50" shape="200.89,93.51 200.86,93.73 198.19,98.19 193.73,100.86 187.50,101.75"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" speed="8.81" length="17.34" width="3.50" shape="187.50,98.25 192.20,97.58 195.56,95.56 197.58,92.20 198.25,87.50"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" speed="13.89" length="25.00" width="3.50" shape="187.50,98.25 212.50,98.25"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" speed="10.07" length="22.98" width="3.50" shape="187.50,98.25 193.73,99.14 198.19,101.81 200.86,106.27 201.75,112.50"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="201.75,196.50 201.42,198.80 200.44,200.44 198.80,201.42 196.50,201.75"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="196.50,198.25 197.27,198.14 197.81,197.81 198.14,197.27 198.25,196.50"/>
    </edge>

    <edge id="EtoJ21" from="E" to="J21" priority="-1">
        <lane id="EtoJ21_0" index="0" speed="13.89" length="67.50" width="3.50" shape="280.00,101.75 212.50,101.75"/>
    </edge>
    <edge id="J00toJ01" from="J00" to="J01" priority="-1">
        <lane id="J00toJ01_0" index="0" speed="13.89" length="84.00" width="3.50" shape="1.75,3.50 1.75,87.50"/>
    </edge>
    <edge id="J00toJ10" from="J00" to="J10" priority="-1">
        <lane id="J00toJ10_0" index="0" speed="13.89" length="84.00" width="3.50" shape="3.50,-1.75 87.50,-1.75"/>
    </edge>
    <edge id="J01toJ00" from="J01" to="J00" priority="-1">
        <lane id="J01toJ00_0" index="0" speed="13.89" length="84.00" width="3.50" shape="-1.75,87.50 -1.75,3.50"/>
    </edge>
    <edge id="J01toJ02" from="J01" to="J02" priority="-1">
        <lane id="J01toJ02_0" index="0" speed="13.89" length="84.00" width="3.50" shape="1.75,112.50 1.75,196.50"/>
    </edge>
    <edge id="J01toJ11" from="J01" to="J11" priority="-1">
        <lane id="J01toJ11_0" index="0" speed="13.89" length="75.00" width="3.50" shape="12.50,98.25 87.50,98.25"/>
    </edge>
    <edge id="J01toW" from="J01" to="W" priority="-1">
        <lane id="J01toW_0" index="0" speed="13.89" length="67.50" width="3.50" shape="-12.50,101.75 -80.00,101.75"/>
    </edge>
    <edge id="J02toJ01" from="J02" to="J01" priority="-1">
        <lane id="J02toJ01_0" index="0" speed="13.89" length="84.00" width="3.50" shape="-1.75,196.50 -1.75,112.50"/>
    </edge>
    <edge id="J02toJ12" from="J02" to="J12" priority="-1">
        <lane id="J02toJ12_0" index="0" speed="13.89" length="84.00" width="3.50" shape="3.50,198.25 87.50,198.25"/>
    </edge>
    <edge id="J10toJ00" from="J10" to="J00" priority="-1">
        <lane id="J10toJ00_0" index="0" speed="13.89" length="84.00" width="3.50" shape="87.50,1.75 3.50,1.75"/>
    </edge>
    <edge id="J10toJ11" from="J10" to="J11" priority="-1">
        <lane id="J10toJ11_0" index="0" speed="13.89" length="75.00" width="3.50" shape="101.75,12.50 101.75,87.50"/>
    </edge>
    <edge id="J10toJ20" from="J10" to="J20" priority="-1">
        <lane id="J10toJ20_0" index="0" speed="13.89" length="84.00" width="3.50" shape="112.50,-1.75 196.50,-1.75"/>
    </edge>
    <edge id="J11toJ01" from="J11" to="J01" priority="-1">
        <lane id="J11toJ01_0" index="0" speed="13.89" length="75.00" width="3.50" shape="87.50,101.75 12.50,101.75"/>
    </edge>
    <edge id="J11toJ10" from="J11" to="J10" priority="-1">
        <lane id="J11toJ10_0" index="0" speed="13.89" length="75.00" width="3.50" shape="98.25,87.50 98.25,12.50"/>
    </edge>
    <edge id="J11toJ12" from="J11" to="J12" priority="-1">
        <lane id="J11toJ12_0" index="0" speed="13.89" length="75.00" width="3.50" shape="101.75,112.50 101.75,187.50"/>
    </edge>
    <edge id="J11toJ21" from="J11" to="J21" priority="-1">
        <lane id="J11toJ21_0" index="0" speed="13.89" length="75.00" width="3.50" shape="112.50,98.25 187.50,98.25"/>
    </edge>
    <edge id="J12toJ02" from="J12" to="J02" priority="-1">
        <lane id="J12toJ02_0" index="0" speed="13.89" length="84.00" width="3.50" shape="87.50,201.75 3.50,201.75"/>
    </edge>
    <edge id="J12toJ11" from="J12" to="J11" priority="-1">
        <lane id="J12toJ11_0" index="0" speed="13.89" length="75.00" width="3.50" shape="98.25,187.50 98.25,112.50"/>
    </edge>
    <edge id="J12toJ22" from="J12" to="J22" priority="-1">
        <lane id="J12toJ22_0" index="0" speed="13.89" length="84.00" width="3.50" shape="112.50,198.25 196.50,198.25"/>
    </edge>
    <edge id="J20toJ10" from="J20" to="J10" priority="-1">
        <lane id="J20toJ10_0" index="0" speed="13.89" length="84.00" width="3.50" shape="196.50,1.75 112.50,1.75"/>
    </edge>
    <edge id="J20toJ21" from="J20" to="J21" priority="-1">
        <lane id="J20toJ21_0" index="0" speed="13.89" length="84.00" width="3.50" shape="201.75,3.50 201.75,87.50"/>
    </edge>
    <edge id="J21toE" from="J21" to="E" priority="-1">
        <lane id="J21toE_0" index="0" speed="13.89" length="67.50" width="3.50" shape="212.50,98.25 280.00,98.25"/>
    </edge>
    <edge id="J21toJ11" from="J21" to="J11" priority="-1">
        <lane id="J21toJ11_0" index="0" speed="13.89" length="75.00" width="3.50" shape="187.50,101.75 112.50,101.75"/>
    </edge>
    <edge id="J21toJ20" from="J21" to="J20" priority="-1">
        <lane id="J21toJ20_0" index="0" speed="13.89" length="84.00" width="3.50" shape="198.25,87.50 198.25,3.50"/>
    </edge>
    <edge id="J21toJ22" from="J21" to="J22" priority="-1">
        <lane id="J21toJ22_0" index="0" speed="13.89" length="84.00" width="3.50" shape="201.75,112.50 201.75,196.50"/>
    </edge>
    <edge id="J22toJ12" from="J22" to="J12" priority="-1">
        <lane id="J22toJ12_0" index="0" speed="13.89" length="84.00" width="3.50" shape="196.50,201.75 112.50,201.75"/>
    </edge>
    <edge id="J22toJ21" from="J22" to="J21" priority="-1">
        <lane id="J22toJ21_0" index="0" speed="13.89" length="84.00" width="3.50" shape="198.25,196.50 198.25,112.50"/>
    </edge>
    <edge id="WtoJ01" from="W" to="J01" priority="-1">
        <lane id="WtoJ01_0" index="0" speed="13.89" length="67.50" width="3.50" shape="-80.00,98.25 -12.50,98.25"/>
    </edge>

    <tlLogic id="J01" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>
    <tlLogic id="J11" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="42" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
    </tlLogic>

    <junction id="E" type="dead_end" x="280.00" y="100.00" incLanes="J21toE_0" intLanes="" shape="280.00,100.00 280.00,96.50 280.00,100.00"/>
    <junction id="J00" type="priority" x="0.00" y="0.00" incLanes="J01toJ00_0 J10toJ00_0" intLanes=":J00_0_0 :J00_1_0" shape="-3.50,3.50 3.50,3.50 3.50,-3.50 0.73,-3.15 -0.39,-2.72 -1.34,-2.12 -2.12,-1.34 -2.72,-0.39 -3.15,0.73 -3.41,2.03" radius="9.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J01" type="traffic_light" x="0.00" y="100.00" incLanes="J02toJ01_0 J11toJ01_0 J00toJ01_0 WtoJ01_0" intLanes=":J01_0_0 :J01_1_0 :J01_12_0 :J01_3_0 :J01_4_0 :J01_13_0 :J01_6_0 :J01_7_0 :J01_14_0 :J01_9_0 :J01_10_0 :J01_15_0" shape="-3.50,112.50 3.50,112.50 3.94,108.94 4.50,107.50 5.28,106.28 6.28,105.28 7.50,104.50 8.94,103.94 10.61,103.61 12.50,103.50 12.50,96.50 8.94,96.06 7.50,95.50 6.28,94.72 5.28,93.72 4.50,92.50 3.94,91.06 3.61,89.39 3.50,87.50 -3.50,87.50 -3.94,91.06 -4.50,92.50 -5.28,93.72 -6.28,94.72 -7.50,95.50 -8.94,96.06 -10.61,96.39 -12.50,96.50 -12.50,103.50 -8.94,103.94 -7.50,104.50 -6.28,105.28 -5.28,106.28 -4.50,107.50 -3.94,108.94 -3.61,110.61" radius="9.00">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="J02" type="priority" x="0.00" y="200.00" incLanes="J12toJ02_0 J01toJ02_0" intLanes=":J02_0_0 :J02_1_0" shape="3.50,203.50 3.50,196.50 -3.50,196.50 -3.15,199.27 -2.72,200.39 -2.12,201.34 -1.34,202.12 -0.39,202.72 0.73,203.15 2.03,203.41" radius="9.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J10" type="right_before_left" x="100.00" y="0.00" incLanes="J11toJ10_0 J20toJ10_0 J00toJ10_0" intLanes=":J10_0_0 :J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_5_0" shape="96.50,12.50 103.50,12.50 103.94,8.94 104.50,7.50 105.28,6.28 106.28,5.28 107.50,4.50 108.94,3.94 110.61,3.61 112.50,3.50 112.50,-3.50 87.50,-3.50 87.50,3.50 91.06,3.94 92.50,4.50 93.72,5.28 94.72,6.28 95.50,7.50 96.06,8.94 96.39,10.61" radius="9.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="J11" type="traffic_light" x="100.00" y="100.00" incLanes="J12toJ11_0 J21toJ11_0 J10toJ11_0 J01toJ11_0" intLanes=":J11_0_0 :J11_1_0 :J11_12_0 :J11_3_0 :J11_4_0 :J11_13_0 :J11_6_0 :J11_7_0 :J11_14_0 :J11_9_0 :J11_10_0 :J11_15_0" shape="96.50,112.50 103.50,112.50 103.94,108.94 104.50,107.50 105.28,106.28 106.28,105.28 107.50,104.50 108.94,103.94 110.61,103.61 112.50,103.50 112.50,96.50 108.94,96.06 107.50,95.50 106.28,94.72 105.28,93.72 104.50,92.50 103.94,91.06 103.61,89.39 103.50,87.50 96.50,87.50 96.06,91.06 95.50,92.50 94.72,93.72 93.72,94.72 92.50,95.50 91.06,96.06 89.39,96.39 87.50,96.50 87.50,103.50 91.06,103.94 92.50,104.50 93.72,105.28 94.72,106.28 95.50,107.50 96.06,108.94 96.39,110.61" radius="9.00">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="J12" type="right_before_left" x="100.00" y="200.00" incLanes="J22toJ12_0 J11toJ12_0 J02toJ12_0" intLanes=":J12_0_0 :J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_5_0" shape="112.50,203.50 112.50,196.50 108.94,196.06 107.50,195.50 106.28,194.72 105.28,193.72 104.50,192.50 103.94,191.06 103.61,189.39 103.50,187.50 96.50,187.50 96.06,191.06 95.50,192.50 94.72,193.72 93.72,194.72 92.50,195.50 91.06,196.06 89.39,196.39 87.50,196.50 87.50,203.50" radius="9.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="J20" type="priority" x="200.00" y="0.00" incLanes="J21toJ20_0 J10toJ20_0" intLanes=":J20_0_0 :J20_1_0" shape="196.50,3.50 203.50,3.50 203.15,0.73 202.72,-0.39 202.12,-1.34 201.34,-2.12 200.39,-2.72 199.27,-3.15 197.97,-3.41 196.50,-3.50" radius="9.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J21" type="priority" x="200.00" y="100.00" incLanes="J22toJ21_0 EtoJ21_0 J20toJ21_0 J11toJ21_0" intLanes=":J21_0_0 :J21_1_0 :J21_12_0 :J21_3_0 :J21_4_0 :J21_5_0 :J21_6_0 :J21_7_0 :J21_13_0 :J21_9_0 :J21_10_0 :J21_11_0" shape="196.50,112.50 203.50,112.50 203.94,108.94 204.50,107.50 205.28,106.28 206.28,105.28 207.50,104.50 208.94,103.94 210.61,103.61 212.50,103.50 212.50,96.50 208.94,96.06 207.50,95.50 206.28,94.72 205.28,93.72 204.50,92.50 203.94,91.06 203.61,89.39 203.50,87.50 196.50,87.50 196.06,91.06 195.50,92.50 194.72,93.72 193.72,94.72 192.50,95.50 191.06,96.06 189.39,96.39 187.50,96.50 187.50,103.50 191.06,103.94 192.50,104.50 193.72,105.28 194.72,106.28 195.50,107.50 196.06,108.94 196.39,110.61" radius="9.00">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="J22" type="priority" x="200.00" y="200.00" incLanes="J21toJ22_0 J12toJ22_0" intLanes=":J22_0_0 :J22_1_0" shape="203.50,196.50 196.50,196.50 196.50,203.50 199.27,203.15 200.39,202.72 201.34,202.12 202.12,201.34 202.72,200.39 203.15,199.27 203.41,197.97" radius="9.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="W" type="dead_end" x="-80.00" y="100.00" incLanes="J01toW_0" intLanes="" shape="-80.00,100.00 -80.00,103.50 -80.00,100.00"/>

    <junction id=":J01_12_0" type="internal" x="-0.89" y="106.49" incLanes=":J01_2_0 J00toJ01_0" intLanes=":J01_4_0 :J01_5_0 :J01_6_0 :J01_7_0 :J01_10_0 :J01_11_0"/>
    <junction id=":J01_13_0" type="internal" x="6.49" y="100.89" incLanes=":J01_5_0 WtoJ01_0" intLanes=":J01_1_0 :J01_2_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0"/>
    <junction id=":J01_14_0" type="internal" x="0.89" y="93.51" incLanes=":J01_8_0 J02toJ01_0" intLanes=":J01_0_0 :J01_1_0 :J01_4_0 :J01_5_0 :J01_10_0 :J01_11_0"/>
    <junction id=":J01_15_0" type="internal" x="-6.49" y="99.11" incLanes=":J01_11_0 J11toJ01_0" intLanes=":J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_7_0 :J01_8_0"/>
    <junction id=":J11_12_0" type="internal" x="99.11" y="106.49" incLanes=":J11_2_0 J10toJ11_0" intLanes=":J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_10_0 :J11_11_0"/>
    <junction id=":J11_13_0" type="internal" x="106.49" y="100.89" incLanes=":J11_5_0 J01toJ11_0" intLanes=":J11_1_0 :J11_2_0 :J11_7_0 :J11_8_0 :J11_9_0 :J11_10_0"/>
    <junction id=":J11_14_0" type="internal" x="100.89" y="93.51" incLanes=":J11_8_0 J12toJ11_0" intLanes=":J11_0_0 :J11_1_0 :J11_4_0 :J11_5_0 :J11_10_0 :J11_11_0"/>
    <junction id=":J11_15_0" type="internal" x="93.51" y="99.11" incLanes=":J11_11_0 J21toJ11_0" intLanes=":J11_1_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_7_0 :J11_8_0"/>
    <junction id=":J21_12_0" type="internal" x="199.11" y="106.49" incLanes=":J21_2_0 J20toJ21_0" intLanes=":J21_4_0 :J21_5_0 :J21_6_0 :J21_7_0 :J21_10_0 :J21_11_0"/>
    <junction id=":J21_13_0" type="internal" x="200.89" y="93.51" incLanes=":J21_8_0 J22toJ21_0" intLanes=":J21_0_0 :J21_1_0 :J21_4_0 :J21_5_0 :J21_10_0 :J21_11_0"/>

    <connection from="EtoJ21" to="J21toJ22" fromLane="0" toLane="0" via=":J21_3_0" dir="r" state="m"/>
    <connection from="EtoJ21" to="J21toJ11" fromLane="0" toLane="0" via=":J21_4_0" dir="s" state="m"/>
    <connection from="EtoJ21" to="J21toJ20" fromLane="0" toLane="0" via=":J21_5_0" dir="l" state="m"/>
    <connection from="J00toJ01" to="J01toJ11" fromLane="0" toLane="0" via=":J01_6_0" tl="J01" linkIndex="6" dir="r" state="O"/>
    <connection from="J00toJ01" to="J01toJ02" fromLane="0" toLane="0" via=":J01_7_0" tl="J01" linkIndex="7" dir="s" state="O"/>
    <connection from="J00toJ01" to="J01toW" fromLane="0" toLane="0" via=":J01_8_0" tl="J01" linkIndex="8" dir="l" state="o"/>
    <connection from="J00toJ10" to="J10toJ20" fromLane="0" toLane="0" via=":J10_4_0" dir="s" state="M"/>
    <connection from="J00toJ10" to="J10toJ11" fromLane="0" toLane="0" via=":J10_5_0" dir="l" state="="/>
    <connection from="J01toJ00" to="J00toJ10" fromLane="0" toLane="0" via=":J00_0_0" dir="l" state="M"/>
    <connection from="J01toJ02" to="J02toJ12" fromLane="0" toLane="0" via=":J02_1_0" dir="r" state="M"/>
    <connection from="J01toJ11" to="J11toJ10" fromLane="0" toLane="0" via=":J11_9_0" tl="J11" linkIndex="9" dir="r" state="o"/>
    <connection from="J01toJ11" to="J11toJ21" fromLane="0" toLane="0" via=":J11_10_0" tl="J11" linkIndex="10" dir="s" state="o"/>
    <connection from="J01toJ11" to="J11toJ12" fromLane="0" toLane="0" via=":J11_11_0" tl="J11" linkIndex="11" dir="l" state="o"/>
    <connection from="J02toJ01" to="J01toW" fromLane="0" toLane="0" via=":J01_0_0" tl="J01" linkIndex="0" dir="r" state="O"/>
    <connection from="J02toJ01" to="J01toJ00" fromLane="0" toLane="0" via=":J01_1_0" tl="J01" linkIndex="1" dir="s" state="O"/>
    <connection from="J02toJ01" to="J01toJ11" fromLane="0" toLane="0" via=":J01_2_0" tl="J01" linkIndex="2" dir="l" state="o"/>
    <connection from="J02toJ12" to="J12toJ11" fromLane="0" toLane="0" via=":J12_4_0" dir="r" state="M"/>
    <connection from="J02toJ12" to="J12toJ22" fromLane="0" toLane="0" via=":J12_5_0" dir="s" state="="/>
    <connection from="J10toJ00" to="J00toJ01" fromLane="0" toLane="0" via=":J00_1_0" dir="r" state="M"/>
    <connection from="J10toJ11" to="J11toJ21" fromLane="0" toLane="0" via=":J11_6_0" tl="J11" linkIndex="6" dir="r" state="O"/>
    <connection from="J10toJ11" to="J11toJ12" fromLane="0" toLane="0" via=":J11_7_0" tl="J11" linkIndex="7" dir="s" state="O"/>
    <connection from="J10toJ11" to="J11toJ01" fromLane="0" toLane="0" via=":J11_8_0" tl="J11" linkIndex="8" dir="l" state="o"/>
    <connection from="J10toJ20" to="J20toJ21" fromLane="0" toLane="0" via=":J20_1_0" dir="l" state="M"/>
    <connection from="J11toJ01" to="J01toJ02" fromLane="0" toLane="0" via=":J01_3_0" tl="J01" linkIndex="3" dir="r" state="o"/>
    <connection from="J11toJ01" to="J01toW" fromLane="0" toLane="0" via=":J01_4_0" tl="J01" linkIndex="4" dir="s" state="o"/>
    <connection from="J11toJ01" to="J01toJ00" fromLane="0" toLane="0" via=":J01_5_0" tl="J01" linkIndex="5" dir="l" state="o"/>
    <connection from="J11toJ10" to="J10toJ00" fromLane="0" toLane="0" via=":J10_0_0" dir="r" state="M"/>
    <connection from="J11toJ10" to="J10toJ20" fromLane="0" toLane="0" via=":J10_1_0" dir="l" state="="/>
    <connection from="J11toJ12" to="J12toJ22" fromLane="0" toLane="0" via=":J12_2_0" dir="r" state="M"/>
    <connection from="J11toJ12" to="J12toJ02" fromLane="0" toLane="0" via=":J12_3_0" dir="l" state="="/>
    <connection from="J11toJ21" to="J21toJ20" fromLane="0" toLane="0" via=":J21_9_0" dir="r" state="m"/>
    <connection from="J11toJ21" to="J21toE" fromLane="0" toLane="0" via=":J21_10_0" dir="s" state="m"/>
    <connection from="J11toJ21" to="J21toJ22" fromLane="0" toLane="0" via=":J21_11_0" dir="l" state="m"/>
    <connection from="J12toJ02" to="J02toJ01" fromLane="0" toLane="0" via=":J02_0_0" dir="l" state="M"/>
    <connection from="J12toJ11" to="J11toJ01" fromLane="0" toLane="0" via=":J11_0_0" tl="J11" linkIndex="0" dir="r" state="O"/>
    <connection from="J12toJ11" to="J11toJ10" fromLane="0" toLane="0" via=":J11_1_0" tl="J11" linkIndex="1" dir="s" state="O"/>
    <connection from="J12toJ11" to="J11toJ21" fromLane="0" toLane="0" via=":J11_2_0" tl="J11" linkIndex="2" dir="l" state="o"/>
    <connection from="J12toJ22" to="J22toJ21" fromLane="0" toLane="0" via=":J22_1_0" dir="r" state="M"/>
    <connection from="J20toJ10" to="J10toJ11" fromLane="0" toLane="0" via=":J10_2_0" dir="r" state="M"/>
    <connection from="J20toJ10" to="J10toJ00" fromLane="0" toLane="0" via=":J10_3_0" dir="s" state="="/>
    <connection from="J20toJ21" to="J21toE" fromLane="0" toLane="0" via=":J21_6_0" dir="r" state="M"/>
    <connection from="J20toJ21" to="J21toJ22" fromLane="0" toLane="0" via=":J21_7_0" dir="s" state="M"/>
    <connection from="J20toJ21" to="J21toJ11" fromLane="0" toLane="0" via=":J21_8_0" dir="l" state="m"/>
    <connection from="J21toJ11" to="J11toJ12" fromLane="0" toLane="0" via=":J11_3_0" tl="J11" linkIndex="3" dir="r" state="o"/>
    <connection from="J21toJ11" to="J11toJ01" fromLane="0" toLane="0" via=":J11_4_0" tl="J11" linkIndex="4" dir="s" state="o"/>
    <connection from="J21toJ11" to="J11toJ10" fromLane="0" toLane="0" via=":J11_5_0" tl="J11" linkIndex="5" dir="l" state="o"/>
    <connection from="J21toJ20" to="J20toJ10" fromLane="0" toLane="0" via=":J20_0_0" dir="r" state="M"/>
    <connection from="J21toJ22" to="J22toJ12" fromLane="0" toLane="0" via=":J22_0_0" dir="l" state="M"/>
    <connection from="J22toJ12" to="J12toJ02" fromLane="0" toLane="0" via=":J12_0_0" dir="s" state="M"/>
    <connection from="J22toJ12" to="J12toJ11" fromLane="0" toLane="0" via=":J12_1_0" dir="l" state="="/>
    <connection from="J22toJ21" to="J21toJ11" fromLane="0" toLane="0" via=":J21_0_0" dir="r" state="M"/>
    <connection from="J22toJ21" to="J21toJ20" fromLane="0" toLane="0" via=":J21_1_0" dir="s" state="M"/>
    <connection from="J22toJ21" to="J21toE" fromLane="0" toLane="0" via=":J21_2_0" dir="l" state="m"/>
    <connection from="WtoJ01" to="J01toJ00" fromLane="0" toLane="0" via=":J01_9_0" tl="J01" linkIndex="9" dir="r" state="o"/>
    <connection from="WtoJ01" to="J01toJ11" fromLane="0" toLane="0" via=":J01_10_0" tl="J01" linkIndex="10" dir="s" state="o"/>
    <connection from="WtoJ01" to="J01toJ02" fromLane="0" toLane="0" via=":J01_11_0" tl="J01" linkIndex="11" dir="l" state="o"/>

    <connection from=":J00_0" to="J00toJ10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_1" to="J00toJ01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_0" to="J01toW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_1" to="J01toJ00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_2" to="J01toJ11" fromLane="0" toLane="0" via=":J01_12_0" dir="l" state="m"/>
    <connection from=":J01_12" to="J01toJ11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_3" to="J01toJ02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_4" to="J01toW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_5" to="J01toJ00" fromLane="0" toLane="0" via=":J01_13_0" dir="l" state="m"/>
    <connection from=":J01_13" to="J01toJ00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_6" to="J01toJ11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_7" to="J01toJ02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_8" to="J01toW" fromLane="0" toLane="0" via=":J01_14_0" dir="l" state="m"/>
    <connection from=":J01_14" to="J01toW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_9" to="J01toJ00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_10" to="J01toJ11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_11" to="J01toJ02" fromLane="0" toLane="0" via=":J01_15_0" dir="l" state="m"/>
    <connection from=":J01_15" to="J01toJ02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_0" to="J02toJ01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_1" to="J02toJ12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_0" to="J10toJ00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_1" to="J10toJ20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_2" to="J10toJ11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_3" to="J10toJ00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_4" to="J10toJ20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_5" to="J10toJ11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_0" to="J11toJ01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_1" to="J11toJ10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_2" to="J11toJ21" fromLane="0" toLane="0" via=":J11_12_0" dir="l" state="m"/>
    <connection from=":J11_12" to="J11toJ21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_3" to="J11toJ12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_4" to="J11toJ01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_5" to="J11toJ10" fromLane="0" toLane="0" via=":J11_13_0" dir="l" state="m"/>
    <connection from=":J11_13" to="J11toJ10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_6" to="J11toJ21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_7" to="J11toJ12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_8" to="J11toJ01" fromLane="0" toLane="0" via=":J11_14_0" dir="l" state="m"/>
    <connection from=":J11_14" to="J11toJ01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_9" to="J11toJ10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_10" to="J11toJ21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_11" to="J11toJ12" fromLane="0" toLane="0" via=":J11_15_0" dir="l" state="m"/>
    <connection from=":J11_15" to="J11toJ12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_0" to="J12toJ02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_1" to="J12toJ11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_2" to="J12toJ22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_3" to="J12toJ02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_4" to="J12toJ11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_5" to="J12toJ22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_0" to="J20toJ10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_1" to="J20toJ21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_0" to="J21toJ11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_1" to="J21toJ20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_2" to="J21toE" fromLane="0" toLane="0" via=":J21_12_0" dir="l" state="m"/>
    <connection from=":J21_12" to="J21toE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_3" to="J21toJ22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_4" to="J21toJ11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_5" to="J21toJ20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_6" to="J21toE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_7" to="J21toJ22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_8" to="J21toJ11" fromLane="0" toLane="0" via=":J21_13_0" dir="l" state="m"/>
    <connection from=":J21_13" to="J21toJ11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_9" to="J21toJ20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_10" to="J21toE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_11" to="J21toJ22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_0" to="J22toJ12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_1" to="J22toJ21" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
