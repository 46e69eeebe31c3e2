<?xml version="1.0" encoding="UTF-8"?>
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="north" lane="aisle_w_0" roadsideCapacity="0" width="2.5" length="5">
        <space x="6.25" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="8.75" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="11.25" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="13.75" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="16.25" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="18.75" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="21.25" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="23.75" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="26.25" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="28.75" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="31.25" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="33.75" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="36.25" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="38.75" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="41.25" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="43.75" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="46.25" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="48.75" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="51.25" y="8.25" width="2.5" length="5" angle="180"/>
        <space x="53.75" y="8.25" width="2.5" length="5" angle="180"/>
    </parkingArea>
    <parkingArea id="south" lane="aisle_e_0" roadsideCapacity="0" width="2.5" length="5">
        <space x="6.25" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="8.75" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="11.25" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="13.75" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="16.25" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="18.75" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="21.25" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="23.75" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="26.25" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="28.75" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="31.25" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="33.75" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="36.25" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="38.75" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="41.25" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="43.75" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="46.25" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="48.75" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="51.25" y="-8.25" width="2.5" length="5" angle="0"/>
        <space x="53.75" y="-8.25" width="2.5" length="5" angle="0"/>
    </parkingArea>
    <poly id="wall_north" type="parkrl.wall" color="gray" fill="1" shape="0,8.25 60,8.25 60,8.75 0,8.75"/>
    <poly id="wall_south" type="parkrl.wall" color="gray" fill="1" shape="0,-8.75 60,-8.75 60,-8.25 0,-8.25"/>
</additional>
