<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="in" x="-60.000" y="0.000" type="priority"/>
    <node id="a" x="0.000" y="0.000" type="priority"/>
    <node id="b" x="332.487" y="46.603" type="priority"/>
    <node id="out" x="384.449" y="16.603" type="priority"/>
</nodes>
