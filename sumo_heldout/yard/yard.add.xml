<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21 04:11:16.870172 by generateParkingAreas.py UNKNOWN
<configuration>
    <angle value="90.0"/>
    <length value="2.6"/>
    <max value="16"/>
    <min value="16"/>
    <net-file value="yard.net.xml"/>
    <output-file value="yard.add.xml"/>
    <prefix value="ho"/>
    <seed value="3"/>
    <space-length value="4.9"/>
    <width value="2.6"/>
</configuration>
-->

<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="hoyard_e" lane="yard_e_0" roadsideCapacity="16" length="4.9" width="2.6" angle="90.0"/>
    <parkingArea id="hoyard_w" lane="yard_w_0" roadsideCapacity="16" length="4.9" width="2.6" angle="90.0"/>
</additional>
