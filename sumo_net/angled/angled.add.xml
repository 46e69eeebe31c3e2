<?xml version="1.0" encoding="UTF-8"?>
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="south" lane="aisle_0" startPos="5" endPos="54.4975" roadsideCapacity="14" angle="135" width="2.5" length="5"/>
    <parkingArea id="north" lane="aisle_0" startPos="5" endPos="54.4975" roadsideCapacity="0" width="2.5" length="5">
        <space x="6.7678" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="10.3033" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="13.8388" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="17.3744" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="20.9099" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="24.4454" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="27.981" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="31.5165" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="35.052" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="38.5876" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="42.1231" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="45.6586" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="49.1942" y="2.8839" width="2.5" length="5" angle="315"/>
        <space x="52.7297" y="2.8839" width="2.5" length="5" angle="315"/>
    </parkingArea>
    <poly id="wall_north" type="parkrl.wall" color="gray" fill="1" shape="0,7.35 64,7.35 64,7.85 0,7.85"/>
    <poly id="wall_south" type="parkrl.wall" color="gray" fill="1" shape="0,-7.85 64,-7.85 64,-7.35 0,-7.35"/>
</additional>
