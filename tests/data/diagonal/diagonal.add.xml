<?xml version="1.0" encoding="UTF-8"?>
<!-- Roadside parking areas with each kind of SUMO 1.15 angle geometry. -->
<additional>
    <parkingArea id="parallel" lane="e_0" startPos="5" endPos="45" roadsideCapacity="4"/>
    <parkingArea id="angle45" lane="e_0" startPos="5" endPos="45" roadsideCapacity="3" angle="45" width="2.5" length="5"/>
    <parkingArea id="angle135" lane="e_0" startPos="5" endPos="45" roadsideCapacity="3" angle="135" width="2.5" length="5"/>
    <parkingArea id="angle270" lane="e_0" startPos="5" endPos="45" roadsideCapacity="2" angle="270" width="2" length="7"/>
    <parkingArea id="angle300" lane="e_0" startPos="5" endPos="45" roadsideCapacity="2" angle="300" width="2" length="7"/>
    <parkingArea id="angleneg" lane="e_0" startPos="5" endPos="45" roadsideCapacity="2" angle="-60" width="2" length="7"/>
</additional>
