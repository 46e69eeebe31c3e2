<?xml version="1.0" encoding="UTF-8"?>
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="curb_south" lane="street_e_0" startPos="10" endPos="70" roadsideCapacity="10" width="2.2"/>
    <parkingArea id="curb_north" lane="street_w_0" startPos="10" endPos="70" roadsideCapacity="0" width="2.2" length="6">
        <space x="10" y="4.6" width="2.2" length="6" angle="270"/>
        <space x="16" y="4.6" width="2.2" length="6" angle="270"/>
        <space x="22" y="4.6" width="2.2" length="6" angle="270"/>
        <space x="28" y="4.6" width="2.2" length="6" angle="270"/>
        <space x="34" y="4.6" width="2.2" length="6" angle="270"/>
        <space x="40" y="4.6" width="2.2" length="6" angle="270"/>
        <space x="46" y="4.6" width="2.2" length="6" angle="270"/>
        <space x="52" y="4.6" width="2.2" length="6" angle="270"/>
        <space x="58" y="4.6" width="2.2" length="6" angle="270"/>
        <space x="64" y="4.6" width="2.2" length="6" angle="270"/>
    </parkingArea>
    <poly id="curb_south" type="parkrl.curb" color="gray" fill="1" shape="0,-6 80,-6 80,-5.7 0,-5.7"/>
    <poly id="curb_north" type="parkrl.curb" color="gray" fill="1" shape="0,5.7 80,5.7 80,6 0,6"/>
</additional>
