<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="A" x="0.000" y="0.000" type="priority"/>
    <node id="B" x="150.000" y="0.000" type="priority"/>
    <node id="C" x="300.000" y="0.000" type="priority"/>
</nodes>
