<?xml version="1.0" encoding="UTF-8"?>
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="w" x="0" y="0" type="dead_end"/>
    <node id="e" x="80" y="0" type="dead_end"/>
</nodes>
