<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="street_e" from="w" to="e" numLanes="1" width="3.5" speed="3"/>
    <edge id="street_w" from="e" to="w" numLanes="1" width="3.5" speed="3"/>
</edges>
