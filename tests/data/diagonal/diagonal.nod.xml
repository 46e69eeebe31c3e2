<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="a" x="50" y="0" type="dead_end"/>
    <node id="b" x="20" y="40" type="dead_end"/>
</nodes>
