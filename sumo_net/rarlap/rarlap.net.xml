<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21 08:01:50 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="rarlap.nod.xml"/>
        <edge-files value="rarlap.edg.xml"/>
    </input>

    <output>
        <output-file value="rarlap.net.xml"/>
        <output.street-names value="false"/>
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

    <location netOffset="0.00,0.00" convBoundary="-10.00,3.16,20.50,3.16" origBoundary="-10.00,3.16,20.50,3.16" projParameter="!"/>

    <edge id="aisle" from="e" to="w" priority="-1" spreadType="center">
        <lane id="aisle_0" index="0" speed="3.00" length="30.50" width="7.00" shape="20.50,3.16 -10.00,3.16"/>
    </edge>

    <junction id="e" type="dead_end" x="20.50" y="3.16" incLanes="" intLanes="" shape="20.50,-0.34 20.50,6.66"/>
    <junction id="w" type="dead_end" x="-10.00" y="3.16" incLanes="aisle_0" intLanes="" shape="-10.00,6.66 -10.00,-0.34"/>

</net>
