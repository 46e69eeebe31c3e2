<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21 04:11:15 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="curb.nod.xml"/>
        <edge-files value="curb.edg.xml"/>
    </input>

    <output>
        <output-file value="curb.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,75.00,0.00" origBoundary="0.00,0.00,75.00,0.00" projParameter="!"/>

    <edge id="street_e" from="w" to="e" priority="-1">
        <lane id="street_e_0" index="0" speed="3.00" length="75.00" width="3.50" shape="0.00,-1.75 75.00,-1.75"/>
    </edge>
    <edge id="street_w" from="e" to="w" priority="-1">
        <lane id="street_w_0" index="0" speed="3.00" length="75.00" width="3.50" shape="75.00,1.75 0.00,1.75"/>
    </edge>

    <junction id="e" type="dead_end" x="75.00" y="0.00" incLanes="street_e_0" intLanes="" shape="75.00,0.00 75.00,-3.50 75.00,0.00"/>
    <junction id="w" type="dead_end" x="0.00" y="0.00" incLanes="street_w_0" intLanes="" shape="0.00,0.00 0.00,3.50 0.00,0.00"/>

</net>
