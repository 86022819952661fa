<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="W" x="0.000" y="0.000" type="priority"/>
    <node id="X" x="400.000" y="0.000" type="traffic_light"/>
    <node id="E" x="800.000" y="0.000" type="priority"/>
    <node id="N" x="400.000" y="150.000" type="priority"/>
    <node id="S" x="400.000" y="-150.000" type="priority"/>
</nodes>
