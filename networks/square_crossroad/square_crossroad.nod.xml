<?xml version="1.0" encoding="UTF-8"?>
<!-- square_crossroad: a 5x5 grid of junctions, 200 m blocks (800 m x 800 m).
     Interior crossroads are signalised; border junctions use right-of-way priority. -->
<nodes>
    <node id="n0_0" x="0.0" y="0.0" type="priority"/>
    <node id="n0_1" x="0.0" y="200.0" type="priority"/>
    <node id="n0_2" x="0.0" y="400.0" type="priority"/>
    <node id="n0_3" x="0.0" y="600.0" type="priority"/>
    <node id="n0_4" x="0.0" y="800.0" type="priority"/>
    <node id="n1_0" x="200.0" y="0.0" type="priority"/>
    <node id="n1_1" x="200.0" y="200.0" type="traffic_light"/>
    <node id="n1_2" x="200.0" y="400.0" type="traffic_light"/>
    <node id="n1_3" x="200.0" y="600.0" type="traffic_light"/>
    <node id="n1_4" x="200.0" y="800.0" type="priority"/>
    <node id="n2_0" x="400.0" y="0.0" type="priority"/>
    <node id="n2_1" x="400.0" y="200.0" type="traffic_light"/>
    <node id="n2_2" x="400.0" y="400.0" type="traffic_light"/>
    <node id="n2_3" x="400.0" y="600.0" type="traffic_light"/>
    <node id="n2_4" x="400.0" y="800.0" type="priority"/>
    <node id="n3_0" x="600.0" y="0.0" type="priority"/>
    <node id="n3_1" x="600.0" y="200.0" type="traffic_light"/>
    <node id="n3_2" x="600.0" y="400.0" type="traffic_light"/>
    <node id="n3_3" x="600.0" y="600.0" type="traffic_light"/>
    <node id="n3_4" x="600.0" y="800.0" type="priority"/>
    <node id="n4_0" x="800.0" y="0.0" type="priority"/>
    <node id="n4_1" x="800.0" y="200.0" type="priority"/>
    <node id="n4_2" x="800.0" y="400.0" type="priority"/>
    <node id="n4_3" x="800.0" y="600.0" type="priority"/>
    <node id="n4_4" x="800.0" y="800.0" type="priority"/>
</nodes>
