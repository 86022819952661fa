<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="s" x="-80.000" y="0.000" type="priority"/>
    <node id="h0" x="0.000" y="0.000" type="priority"/>
    <node id="h1" x="0.000" y="24.000" type="priority"/>
    <node id="e" x="-80.000" y="24.000" type="priority"/>
</nodes>
