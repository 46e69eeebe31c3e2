<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="w" x="0" y="0" type="dead_end"/>
    <node id="e" x="75" y="0" type="dead_end"/>
</nodes>
