<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="0.000" y="0.000" type="priority"/>
    <node id="J01" x="0.000" y="100.000" type="traffic_light"/>
    <node id="J02" x="0.000" y="200.000" type="priority"/>
    <node id="J10" x="100.000" y="0.000" type="right_before_left"/>
    <node id="J11" x="100.000" y="100.000" type="traffic_light"/>
    <node id="J12" x="100.000" y="200.000" type="right_before_left"/>
    <node id="J20" x="200.000" y="0.000" type="priority"/>
    <node id="J21" x="200.000" y="100.000" type="priority"/>
    <node id="J22" x="200.000" y="200.000" type="priority"/>
    <node id="W" x="-80.000" y="100.000" type="priority"/>
    <node id="E" x="280.000" y="100.000" type="priority"/>
</nodes>
