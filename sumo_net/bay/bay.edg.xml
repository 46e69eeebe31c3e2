<?xml version="1.0" encoding="UTF-8"?>
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="aisle_e" from="w" to="e" numLanes="1" width="3.25" speed="3"/>
    <edge id="aisle_w" from="e" to="w" numLanes="1" width="3.25" speed="3"/>
</edges>
