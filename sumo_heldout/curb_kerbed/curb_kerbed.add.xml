<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21 04:11:15.853841 by generateParkingAreas.py UNKNOWN
<configuration>
    <angle value="0.0"/>
    <length value="6.6"/>
    <max value="10"/>
    <min value="10"/>
    <net-file value="curb.net.xml"/>
    <output-file value="curb.add.xml"/>
    <prefix value="ho"/>
    <seed value="3"/>
    <space-length value="6.6"/>
    <width value="2.3"/>
</configuration>
-->

<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="hostreet_e" lane="street_e_0" roadsideCapacity="10" length="6.6" width="2.3" angle="0.0"/>
    <parkingArea id="hostreet_w" lane="street_w_0" roadsideCapacity="10" length="6.6" width="2.3" angle="0.0"/>
    <poly id="kerb_south" type="parkrl.curb" color="gray" fill="1" shape="0,-6.1 75,-6.1 75,-5.8 0,-5.8"/>
    <poly id="kerb_north" type="parkrl.curb" color="gray" fill="1" shape="0,5.8 75,5.8 75,6.1 0,6.1"/>
</additional>
