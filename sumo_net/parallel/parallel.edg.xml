<?xml version="1.0" encoding="UTF-8"?>
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="street_e" from="w" to="e" numLanes="1" width="3.5" speed="8"/>
    <edge id="street_w" from="e" to="w" numLanes="1" width="3.5" speed="8"/>
</edges>
