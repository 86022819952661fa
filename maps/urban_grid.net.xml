<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 16:31:19 by Eclipse SUMO netconvert Version 1.15.0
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
        <lane id=":J01_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="-1.75,107.50 -2.11,104.98 -3.19,103.19 -4.98,102.11 -7.50,101.75"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="13.89" length="15.00" width="3.50" shape="-1.75,107.50 -1.75,92.50"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" speed="8.01" length="4.50" width="3.50" shape="-1.75,107.50 -0.92,104.22 -0.26,103.31"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" speed="8.01" length="9.63" width="3.50" shape="-0.26,103.31 1.24,101.24 4.22,99.08 7.50,98.25"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="7.50,101.75 4.98,102.11 3.19,103.19 2.11,104.98 1.75,107.50"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="7.50,101.75 -7.50,101.75"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="8.01" length="4.50" width="3.50" shape="7.50,101.75 4.22,100.92 3.31,100.26"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" speed="8.01" length="9.63" width="3.50" shape="3.31,100.26 1.24,98.76 -0.92,95.78 -1.75,92.50"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="1.75,92.50 2.11,95.02 3.19,96.81 4.98,97.89 7.50,98.25"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" speed="13.89" length="15.00" width="3.50" shape="1.75,92.50 1.75,107.50"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" speed="8.01" length="4.50" width="3.50" shape="1.75,92.50 0.92,95.78 0.26,96.69"/>
    </edge>
    <edge id=":J01_14" function="internal">
        <lane id=":J01_14_0" index="0" speed="8.01" length="9.63" width="3.50" shape="0.26,96.69 -1.24,98.76 -4.22,100.92 -7.50,101.75"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="-7.50,98.25 -4.98,97.89 -3.19,96.81 -2.11,95.02 -1.75,92.50"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" speed="13.89" length="15.00" width="3.50" shape="-7.50,98.25 7.50,98.25"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" speed="8.01" length="4.50" width="3.50" shape="-7.50,98.25 -4.22,99.08 -3.31,99.74"/>
    </edge>
    <edge id=":J01_15" function="internal">
        <lane id=":J01_15_0" index="0" speed="8.01" length="9.63" width="3.50" shape="-3.31,99.74 -1.24,101.24 0.92,104.22 1.75,107.50"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="3.50,201.75 1.20,201.42 -0.44,200.44 -1.42,198.80 -1.75,196.50"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="1.75,196.50 1.86,197.27 2.19,197.81 2.73,198.14 3.50,198.25"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="98.25,7.50 97.89,4.98 96.81,3.19 95.02,2.11 92.50,1.75"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="8.22" length="14.92" width="3.50" shape="98.25,7.50 98.83,3.45 100.56,0.56 103.45,-1.17 107.50,-1.75"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="107.50,1.75 104.98,2.11 103.19,3.19 102.11,4.98 101.75,7.50"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="13.89" length="15.00" width="3.50" shape="107.50,1.75 92.50,1.75"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="92.50,-1.75 107.50,-1.75"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" speed="8.22" length="14.92" width="3.50" shape="92.50,-1.75 96.55,-1.17 99.44,0.56 101.17,3.45 101.75,7.50"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="98.25,107.50 97.89,104.98 96.81,103.19 95.02,102.11 92.50,101.75"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="13.89" length="15.00" width="3.50" shape="98.25,107.50 98.25,92.50"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" speed="8.01" length="4.50" width="3.50" shape="98.25,107.50 99.08,104.22 99.74,103.31"/>
    </edge>
    <edge id=":J11_12" function="internal">
        <lane id=":J11_12_0" index="0" speed="8.01" length="9.63" width="3.50" shape="99.74,103.31 101.24,101.24 104.22,99.08 107.50,98.25"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="107.50,101.75 104.98,102.11 103.19,103.19 102.11,104.98 101.75,107.50"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="107.50,101.75 92.50,101.75"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="8.01" length="4.50" width="3.50" shape="107.50,101.75 104.22,100.92 103.31,100.26"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" speed="8.01" length="9.63" width="3.50" shape="103.31,100.26 101.24,98.76 99.08,95.78 98.25,92.50"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="101.75,92.50 102.11,95.02 103.19,96.81 104.98,97.89 107.50,98.25"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="13.89" length="15.00" width="3.50" shape="101.75,92.50 101.75,107.50"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="8.01" length="4.50" width="3.50" shape="101.75,92.50 100.92,95.78 100.26,96.69"/>
    </edge>
    <edge id=":J11_14" function="internal">
        <lane id=":J11_14_0" index="0" speed="8.01" length="9.63" width="3.50" shape="100.26,96.69 98.76,98.76 95.78,100.92 92.50,101.75"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="92.50,98.25 95.02,97.89 96.81,96.81 97.89,95.02 98.25,92.50"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" speed="13.89" length="15.00" width="3.50" shape="92.50,98.25 107.50,98.25"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="8.01" length="4.50" width="3.50" shape="92.50,98.25 95.78,99.08 96.69,99.74"/>
    </edge>
    <edge id=":J11_15" function="internal">
        <lane id=":J11_15_0" index="0" speed="8.01" length="9.63" width="3.50" shape="96.69,99.74 98.76,101.24 100.92,104.22 101.75,107.50"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="13.89" length="15.00" width="3.50" shape="107.50,201.75 92.50,201.75"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="8.22" length="14.92" width="3.50" shape="107.50,201.75 103.45,201.17 100.56,199.44 98.83,196.55 98.25,192.50"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="101.75,192.50 102.11,195.02 103.19,196.81 104.98,197.89 107.50,198.25"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="8.22" length="14.92" width="3.50" shape="101.75,192.50 101.17,196.55 99.44,199.44 96.55,201.17 92.50,201.75"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="6.62" length="9.27" width="3.50" shape="92.50,198.25 95.02,197.89 96.81,196.81 97.89,195.02 98.25,192.50"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" speed="13.89" length="15.00" width="3.50" shape="92.50,198.25 107.50,198.25"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="4.08" length="2.82" width="3.50" shape="198.25,3.50 198.14,2.73 197.81,2.19 197.27,1.86 196.50,1.75"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="6.36" length="8.47" width="3.50" shape="196.50,-1.75 198.80,-1.42 200.44,-0.44 201.42,1.20 201.75,3.50"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="198.25,107.50 197.89,104.98 196.81,103.19 195.02,102.11 192.50,101.75"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="13.89" length="15.00" width="3.50" shape="198.25,107.50 198.25,92.50"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" speed="8.01" length="4.50" width="3.50" shape="198.25,107.50 199.08,104.22 199.74,103.31"/>
    </edge>
    <edge id=":J21_12" function="internal">
        <lane id=":J21_12_0" index="0" speed="8.01" length="9.63" width="3.50" shape="199.74,103.31 201.24,101.24 204.22,99.08 207.50,98.25"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="6.62" length="9.27" width="3.50" shape="207.50,101.75 204.98,102.11 203.19,103.19 202.11,104.98 201.75,107.50"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" speed="13.89" length="15.00" width="3.50" shape="207.50,101.75 192.50,101.75"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" speed="8.01" length="14.13" width="3.50" shape="207.50,101.75 204.22,100.92 201.24,98.76 199.08,95.78 198.25,92.50"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" speed="6.62" length="9.27" width="3.50" shape="201.75,92.50 202.11,95.02 203.19,96.81 204.98,97.89 207.50,98.25"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" speed="13.89" length="15.00" width="3.50" shape="201.75,92.50 201.75,107.50"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" speed="8.01" length="4.50" width="3.50" shape="201.75,92.50 200.92,95.78 200.26,96.69"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" speed="8.01" length="9.63" width="3.50" shape="200.26,96.69 198.76,98.76 195.78,100.92 192.50,101.75"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" speed="6.62" length="9.27" width="3.50" shape="192.50,98.25 195.02,97.89 196.81,96.81 197.89,95.02 198.25,92.50"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" speed="13.89" length="15.00" width="3.50" shape="192.50,98.25 207.50,98.25"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" speed="8.01" length="14.13" width="3.50" shape="192.50,98.25 195.78,99.08 198.76,101.24 200.92,104.22 201.75,107.50"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="6.36" length="8.47" width="3.50" shape="201.75,196.50 201.42,198.80 200.44,200.44 198.80,201.42 196.50,201.75"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="4.08" length="2.82" width="3.50" shape="196.50,198.25 197.27,198.14 197.81,197.81 198.14,197.27 198.25,196.50"/>
    </edge>

    <edge id="EtoJ21" from="E" to="J21" priority="-1">
        <lane id="EtoJ21_0" index="0" speed="13.89" length="72.50" width="3.50" shape="280.00,101.75 207.50,101.75"/>
    </edge>
    <edge id="J00toJ01" from="J00" to="J01" priority="-1">
        <lane id="J00toJ01_0" index="0" speed="13.89" length="89.00" width="3.50" shape="1.75,3.50 1.75,92.50"/>
    </edge>
    <edge id="J00toJ10" from="J00" to="J10" priority="-1">
        <lane id="J00toJ10_0" index="0" speed="13.89" length="89.00" width="3.50" shape="3.50,-1.75 92.50,-1.75"/>
    </edge>
    <edge id="J01toJ00" from="J01" to="J00" priority="-1">
        <lane id="J01toJ00_0" index="0" speed="13.89" length="89.00" width="3.50" shape="-1.75,92.50 -1.75,3.50"/>
    </edge>
    <edge id="J01toJ02" from="J01" to="J02" priority="-1">
        <lane id="J01toJ02_0" index="0" speed="13.89" length="89.00" width="3.50" shape="1.75,107.50 1.75,196.50"/>
    </edge>
    <edge id="J01toJ11" from="J01" to="J11" priority="-1">
        <lane id="J01toJ11_0" index="0" speed="13.89" length="85.00" width="3.50" shape="7.50,98.25 92.50,98.25"/>
    </edge>
    <edge id="J01toW" from="J01" to="W" priority="-1">
        <lane id="J01toW_0" index="0" speed="13.89" length="72.50" width="3.50" shape="-7.50,101.75 -80.00,101.75"/>
    </edge>
    <edge id="J02toJ01" from="J02" to="J01" priority="-1">
        <lane id="J02toJ01_0" index="0" speed="13.89" length="89.00" width="3.50" shape="-1.75,196.50 -1.75,107.50"/>
    </edge>
    <edge id="J02toJ12" from="J02" to="J12" priority="-1">
        <lane id="J02toJ12_0" index="0" speed="13.89" length="89.00" width="3.50" shape="3.50,198.25 92.50,198.25"/>
    </edge>
    <edge id="J10toJ00" from="J10" to="J00" priority="-1">
        <lane id="J10toJ00_0" index="0" speed="13.89" length="89.00" width="3.50" shape="92.50,1.75 3.50,1.75"/>
    </edge>
    <edge id="J10toJ11" from="J10" to="J11" priority="-1">
        <lane id="J10toJ11_0" index="0" speed="13.89" length="85.00" width="3.50" shape="101.75,7.50 101.75,92.50"/>
    </edge>
    <edge id="J10toJ20" from="J10" to="J20" priority="-1">
        <lane id="J10toJ20_0" index="0" speed="13.89" length="89.00" width="3.50" shape="107.50,-1.75 196.50,-1.75"/>
    </edge>
    <edge id="J11toJ01" from="J11" to="J01" priority="-1">
        <lane id="J11toJ01_0" index="0" speed="13.89" length="85.00" width="3.50" shape="92.50,101.75 7.50,101.75"/>
    </edge>
    <edge id="J11toJ10" from="J11" to="J10" priority="-1">
        <lane id="J11toJ10_0" index="0" speed="13.89" length="85.00" width="3.50" shape="98.25,92.50 98.25,7.50"/>
    </edge>
    <edge id="J11toJ12" from="J11" to="J12" priority="-1">
        <lane id="J11toJ12_0" index="0" speed="13.89" length="85.00" width="3.50" shape="101.75,107.50 101.75,192.50"/>
    </edge>
    <edge id="J11toJ21" from="J11" to="J21" priority="-1">
        <lane id="J11toJ21_0" index="0" speed="13.89" length="85.00" width="3.50" shape="107.50,98.25 192.50,98.25"/>
    </edge>
    <edge id="J12toJ02" from="J12" to="J02" priority="-1">
        <lane id="J12toJ02_0" index="0" speed="13.89" length="89.00" width="3.50" shape="92.50,201.75 3.50,201.75"/>
    </edge>
    <edge id="J12toJ11" from="J12" to="J11" priority="-1">
        <lane id="J12toJ11_0" index="0" speed="13.89" length="85.00" width="3.50" shape="98.25,192.50 98.25,107.50"/>
    </edge>
    <edge id="J12toJ22" from="J12" to="J22" priority="-1">
        <lane id="J12toJ22_0" index="0" speed="13.89" length="89.00" width="3.50" shape="107.50,198.25 196.50,198.25"/>
    </edge>
    <edge id="J20toJ10" from="J20" to="J10" priority="-1">
        <lane id="J20toJ10_0" index="0" speed="13.89" length="89.00" width="3.50" shape="196.50,1.75 107.50,1.75"/>
    </edge>
    <edge id="J20toJ21" from="J20" to="J21" priority="-1">
        <lane id="J20toJ21_0" index="0" speed="13.89" length="89.00" width="3.50" shape="201.75,3.50 201.75,92.50"/>
    </edge>
    <edge id="J21toE" from="J21" to="E" priority="-1">
        <lane id="J21toE_0" index="0" speed="13.89" length="72.50" width="3.50" shape="207.50,98.25 280.00,98.25"/>
    </edge>
    <edge id="J21toJ11" from="J21" to="J11" priority="-1">
        <lane id="J21toJ11_0" index="0" speed="13.89" length="85.00" width="3.50" shape="192.50,101.75 107.50,101.75"/>
    </edge>
    <edge id="J21toJ20" from="J21" to="J20" priority="-1">
        <lane id="J21toJ20_0" index="0" speed="13.89" length="89.00" width="3.50" shape="198.25,92.50 198.25,3.50"/>
    </edge>
    <edge id="J21toJ22" from="J21" to="J22" priority="-1">
        <lane id="J21toJ22_0" index="0" speed="13.89" length="89.00" width="3.50" shape="201.75,107.50 201.75,196.50"/>
    </edge>
    <edge id="J22toJ12" from="J22" to="J12" priority="-1">
        <lane id="J22toJ12_0" index="0" speed="13.89" length="89.00" width="3.50" shape="196.50,201.75 107.50,201.75"/>
    </edge>
    <edge id="J22toJ21" from="J22" to="J21" priority="-1">
        <lane id="J22toJ21_0" index="0" speed="13.89" length="89.00" width="3.50" shape="198.25,196.50 198.25,107.50"/>
    </edge>
    <edge id="WtoJ01" from="W" to="J01" priority="-1">
        <lane id="WtoJ01_0" index="0" speed="13.89" length="72.50" width="3.50" shape="-80.00,98.25 -7.50,98.25"/>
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
    <junction id="J00" type="priority" x="0.00" y="0.00" incLanes="J01toJ00_0 J10toJ00_0" intLanes=":J00_0_0 :J00_1_0" shape="-3.50,3.50 3.50,3.50 3.50,-3.50 0.73,-3.15 -0.39,-2.72 -1.34,-2.12 -2.12,-1.34 -2.72,-0.39 -3.15,0.73 -3.41,2.03">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J01" type="traffic_light" x="0.00" y="100.00" incLanes="J02toJ01_0 J11toJ01_0 J00toJ01_0 WtoJ01_0" intLanes=":J01_0_0 :J01_1_0 :J01_12_0 :J01_3_0 :J01_4_0 :J01_13_0 :J01_6_0 :J01_7_0 :J01_14_0 :J01_9_0 :J01_10_0 :J01_15_0" shape="-3.50,107.50 3.50,107.50 3.70,105.92 3.94,105.28 4.29,104.73 4.73,104.29 5.28,103.94 5.92,103.70 6.66,103.55 7.50,103.50 7.50,96.50 5.92,96.30 5.28,96.06 4.73,95.71 4.29,95.27 3.94,94.72 3.70,94.08 3.55,93.34 3.50,92.50 -3.50,92.50 -3.70,94.08 -3.94,94.72 -4.29,95.27 -4.73,95.71 -5.28,96.06 -5.92,96.30 -6.66,96.45 -7.50,96.50 -7.50,103.50 -5.92,103.70 -5.28,103.94 -4.73,104.29 -4.29,104.73 -3.94,105.28 -3.70,105.92 -3.55,106.66">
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
    <junction id="J02" type="priority" x="0.00" y="200.00" incLanes="J12toJ02_0 J01toJ02_0" intLanes=":J02_0_0 :J02_1_0" shape="3.50,203.50 3.50,196.50 -3.50,196.50 -3.15,199.27 -2.72,200.39 -2.12,201.34 -1.34,202.12 -0.39,202.72 0.73,203.15 2.03,203.41">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J10" type="right_before_left" x="100.00" y="0.00" incLanes="J11toJ10_0 J20toJ10_0 J00toJ10_0" intLanes=":J10_0_0 :J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_5_0" shape="96.50,7.50 103.50,7.50 103.70,5.92 103.94,5.28 104.29,4.73 104.73,4.29 105.28,3.94 105.92,3.70 106.66,3.55 107.50,3.50 107.50,-3.50 92.50,-3.50 92.50,3.50 94.08,3.70 94.72,3.94 95.27,4.29 95.71,4.73 96.06,5.28 96.30,5.92 96.45,6.66">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="J11" type="traffic_light" x="100.00" y="100.00" incLanes="J12toJ11_0 J21toJ11_0 J10toJ11_0 J01toJ11_0" intLanes=":J11_0_0 :J11_1_0 :J11_12_0 :J11_3_0 :J11_4_0 :J11_13_0 :J11_6_0 :J11_7_0 :J11_14_0 :J11_9_0 :J11_10_0 :J11_15_0" shape="96.50,107.50 103.50,107.50 103.70,105.92 103.94,105.28 104.29,104.73 104.73,104.29 105.28,103.94 105.92,103.70 106.66,103.55 107.50,103.50 107.50,96.50 105.92,96.30 105.28,96.06 104.73,95.71 104.29,95.27 103.94,94.72 103.70,94.08 103.55,93.34 103.50,92.50 96.50,92.50 96.30,94.08 96.06,94.72 95.71,95.27 95.27,95.71 94.72,96.06 94.08,96.30 93.34,96.45 92.50,96.50 92.50,103.50 94.08,103.70 94.72,103.94 95.27,104.29 95.71,104.73 96.06,105.28 96.30,105.92 96.45,106.66">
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
    <junction id="J12" type="right_before_left" x="100.00" y="200.00" incLanes="J22toJ12_0 J11toJ12_0 J02toJ12_0" intLanes=":J12_0_0 :J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_5_0" shape="107.50,203.50 107.50,196.50 105.92,196.30 105.28,196.06 104.73,195.71 104.29,195.27 103.94,194.72 103.70,194.08 103.55,193.34 103.50,192.50 96.50,192.50 96.30,194.08 96.06,194.72 95.71,195.27 95.27,195.71 94.72,196.06 94.08,196.30 93.34,196.45 92.50,196.50 92.50,203.50">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="J20" type="priority" x="200.00" y="0.00" incLanes="J21toJ20_0 J10toJ20_0" intLanes=":J20_0_0 :J20_1_0" shape="196.50,3.50 203.50,3.50 203.15,0.73 202.72,-0.39 202.12,-1.34 201.34,-2.12 200.39,-2.72 199.27,-3.15 197.97,-3.41 196.50,-3.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="J21" type="priority" x="200.00" y="100.00" incLanes="J22toJ21_0 EtoJ21_0 J20toJ21_0 J11toJ21_0" intLanes=":J21_0_0 :J21_1_0 :J21_12_0 :J21_3_0 :J21_4_0 :J21_5_0 :J21_6_0 :J21_7_0 :J21_13_0 :J21_9_0 :J21_10_0 :J21_11_0" shape="196.50,107.50 203.50,107.50 203.70,105.92 203.94,105.28 204.29,104.73 204.73,104.29 205.28,103.94 205.92,103.70 206.66,103.55 207.50,103.50 207.50,96.50 205.92,96.30 205.28,96.06 204.73,95.71 204.29,95.27 203.94,94.72 203.70,94.08 203.55,93.34 203.50,92.50 196.50,92.50 196.30,94.08 196.06,94.72 195.71,95.27 195.27,95.71 194.72,96.06 194.08,96.30 193.34,96.45 192.50,96.50 192.50,103.50 194.08,103.70 194.72,103.94 195.27,104.29 195.71,104.73 196.06,105.28 196.30,105.92 196.45,106.66">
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
    <junction id="J22" type="priority" x="200.00" y="200.00" incLanes="J21toJ22_0 J12toJ22_0" intLanes=":J22_0_0 :J22_1_0" shape="203.50,196.50 196.50,196.50 196.50,203.50 199.27,203.15 200.39,202.72 201.34,202.12 202.12,201.34 202.72,200.39 203.15,199.27 203.41,197.97">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="W" type="dead_end" x="-80.00" y="100.00" incLanes="J01toW_0" intLanes="" shape="-80.00,100.00 -80.00,103.50 -80.00,100.00"/>

    <junction id=":J01_12_0" type="internal" x="-0.26" y="103.31" incLanes=":J01_2_0 J00toJ01_0" intLanes=":J01_4_0 :J01_5_0 :J01_6_0 :J01_7_0 :J01_10_0 :J01_11_0"/>
    <junction id=":J01_13_0" type="internal" x="3.31" y="100.26" incLanes=":J01_5_0 WtoJ01_0" intLanes=":J01_1_0 :J01_2_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0"/>
    <junction id=":J01_14_0" type="internal" x="0.26" y="96.69" incLanes=":J01_8_0 J02toJ01_0" intLanes=":J01_0_0 :J01_1_0 :J01_4_0 :J01_5_0 :J01_10_0 :J01_11_0"/>
    <junction id=":J01_15_0" type="internal" x="-3.31" y="99.74" incLanes=":J01_11_0 J11toJ01_0" intLanes=":J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_7_0 :J01_8_0"/>
    <junction id=":J11_12_0" type="internal" x="99.74" y="103.31" incLanes=":J11_2_0 J10toJ11_0" intLanes=":J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_10_0 :J11_11_0"/>
    <junction id=":J11_13_0" type="internal" x="103.31" y="100.26" incLanes=":J11_5_0 J01toJ11_0" intLanes=":J11_1_0 :J11_2_0 :J11_7_0 :J11_8_0 :J11_9_0 :J11_10_0"/>
    <junction id=":J11_14_0" type="internal" x="100.26" y="96.69" incLanes=":J11_8_0 J12toJ11_0" intLanes=":J11_0_0 :J11_1_0 :J11_4_0 :J11_5_0 :J11_10_0 :J11_11_0"/>
    <junction id=":J11_15_0" type="internal" x="96.69" y="99.74" incLanes=":J11_11_0 J21toJ11_0" intLanes=":J11_1_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_7_0 :J11_8_0"/>
    <junction id=":J21_12_0" type="internal" x="199.74" y="103.31" incLanes=":J21_2_0 J20toJ21_0" intLanes=":J21_4_0 :J21_5_0 :J21_6_0 :J21_7_0 :J21_10_0 :J21_11_0"/>
    <junction id=":J21_13_0" type="internal" x="200.26" y="96.69" incLanes=":J21_8_0 J22toJ21_0" intLanes=":J21_0_0 :J21_1_0 :J21_4_0 :J21_5_0 :J21_10_0 :J21_11_0"/>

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
