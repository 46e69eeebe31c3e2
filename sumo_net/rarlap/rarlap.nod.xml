<?xml version="1.0" encoding="UTF-8"?>
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="e" x="20.5" y="3.16" type="dead_end"/>
    <node id="w" x="-10" y="3.16" type="dead_end"/>
</nodes>
