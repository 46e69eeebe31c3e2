<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="yard_e" from="w" to="e" numLanes="1" width="3.0" speed="3"/>
    <edge id="yard_w" from="e" to="w" numLanes="1" width="3.0" speed="3"/>
</edges>
