<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="west_to_east" from="west" to="east" numLanes="1" width="3.5" speed="13.89" priority="1"/>
    <edge id="east_to_west" from="east" to="west" numLanes="1" width="3.5" speed="13.89" priority="1"/>
</edges>
