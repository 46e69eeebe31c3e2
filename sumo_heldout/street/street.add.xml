<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21 04:11:14.902191 by generateParkingAreas.py UNKNOWN
<configuration>
    <angle value="90.0"/>
    <length value="2.7"/>
    <max value="20"/>
    <min value="20"/>
    <net-file value="street.net.xml"/>
    <output-file value="street.add.xml"/>
    <prefix value="ho"/>
    <seed value="3"/>
    <space-length value="5.2"/>
    <width value="2.7"/>
</configuration>
-->

<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="hostreet_e" lane="street_e_0" roadsideCapacity="20" length="5.2" width="2.7" angle="90.0"/>
    <parkingArea id="hostreet_w" lane="street_w_0" roadsideCapacity="20" length="5.2" width="2.7" angle="90.0"/>
</additional>
