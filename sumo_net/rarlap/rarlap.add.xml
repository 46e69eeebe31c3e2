<?xml version="1.0" encoding="UTF-8"?>
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="row" lane="aisle_0" roadsideCapacity="0" width="2.9" length="5">
        <space x="-5.34" y="-4.01" width="2.9" length="5" angle="180" name="p0"/>
        <space x="-1.5" y="-4.71" width="3.5" length="5" angle="180" name="target"/>
        <space x="2.04" y="-4.36" width="2.9" length="5" angle="180" name="p1"/>
        <space x="5.144" y="-4.03" width="2.9" length="5" angle="180" name="p2"/>
        <space x="8.37" y="-4.99" width="2.9" length="5" angle="180" name="p3"/>
        <space x="11.33" y="-4.99" width="2.9" length="5" angle="180" name="p4"/>
        <space x="14.6" y="-4.99" width="2.9" length="5" angle="180" name="p5"/>
    </parkingArea>
    <poly id="wall_bottom" type="parkrl.wall" color="gray" fill="1" shape="-13.49,-15.54 23.81,-15.54 23.81,-14.54 -13.49,-14.54"/>
    <poly id="wall_top" type="parkrl.wall" color="gray" fill="1" shape="-13.82,13.41 25.18,13.41 25.18,14.41 -13.82,14.41"/>
    <poly id="wall_left" type="parkrl.wall" color="gray" fill="1" shape="-15.58,-15.76 -10.58,-15.76 -10.58,14.24 -15.58,14.24"/>
    <poly id="wall_right" type="parkrl.wall" color="gray" fill="1" shape="21.26,-15.22 25.26,-15.22 25.26,13.78 21.26,13.78"/>
    <poi id="start" type="parkrl.start" x="16.67" y="3.16" angle="270"/>
    <poi id="milestone" type="parkrl.milestone" x="5.34" y="2.79">
        <param key="radius_m" value="0.5"/>
    </poi>
</additional>
