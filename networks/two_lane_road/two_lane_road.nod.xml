<?xml version="1.0" encoding="UTF-8"?>
<!-- A straight rural road, 1 km, one 3.5 m lane per direction (the oncoming scenario, docs/scenarios.md). -->
<nodes>
    <node id="west" x="0.0" y="0.0" type="priority"/>
    <node id="east" x="1000.0" y="0.0" type="priority"/>
</nodes>
