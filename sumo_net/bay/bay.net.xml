<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21 08:01:49 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="bay.nod.xml"/>
        <edge-files value="bay.edg.xml"/>
    </input>

    <output>
        <output-file value="bay.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,60.00,0.00" origBoundary="0.00,0.00,60.00,0.00" projParameter="!"/>

    <edge id="aisle_e" from="w" to="e" priority="-1">
        <lane id="aisle_e_0" index="0" speed="3.00" length="60.00" width="3.25" shape="0.00,-1.62 60.00,-1.62"/>
    </edge>
    <edge id="aisle_w" from="e" to="w" priority="-1">
        <lane id="aisle_w_0" index="0" speed="3.00" length="60.00" width="3.25" shape="60.00,1.62 0.00,1.62"/>
    </edge>

    <junction id="e" type="dead_end" x="60.00" y="0.00" incLanes="aisle_e_0" intLanes="" shape="60.00,0.00 60.00,-3.25 60.00,0.00"/>
    <junction id="w" type="dead_end" x="0.00" y="0.00" incLanes="aisle_w_0" intLanes="" shape="0.00,0.00 0.00,3.25 0.00,0.00"/>

</net>
