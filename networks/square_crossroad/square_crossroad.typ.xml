<?xml version="1.0" encoding="UTF-8"?>
<types>
    <type id="urban2" numLanes="2" speed="13.89" width="3.20" priority="2"/>
    <!-- the paper scenario's edge: four lanes, so that every function's avoidance stays on its carriageway -->
    <type id="urban4" numLanes="4" speed="13.89" width="3.20" priority="2"/>
</types>
