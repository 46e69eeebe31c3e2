<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="e" from="a" to="b" numLanes="1" width="3.0" speed="5"/>
</edges>
