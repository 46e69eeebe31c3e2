<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 14:01:19 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="diagonal.nod.xml"/>
        <edge-files value="diagonal.edg.xml"/>
    </input>

    <output>
        <output-file value="diagonal.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="20.00,0.00,50.00,40.00" origBoundary="20.00,0.00,50.00,40.00" projParameter="!"/>

    <edge id="e" from="a" to="b" priority="-1">
        <lane id="e_0" index="0" speed="5.00" length="50.00" width="3.00" shape="51.20,0.90 21.20,40.90"/>
    </edge>

    <junction id="a" type="dead_end" x="50.00" y="0.00" incLanes="" intLanes="" shape="50.00,0.00 52.40,1.80"/>
    <junction id="b" type="dead_end" x="20.00" y="40.00" incLanes="e_0" intLanes="" shape="22.40,41.80 20.00,40.00"/>

</net>
