<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:31:33.948354+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="two_lane_road.nod.xml"/>
        <edge-files value="two_lane_road.edg.xml"/>
    </input>

    <output>
        <output-file value="two_lane_road.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1000.00,0.00" origBoundary="0.00,0.00,1000.00,0.00" projParameter="!"/>

    <edge id="east_to_west" from="east" to="west" priority="1">
        <lane id="east_to_west_0" index="0" speed="13.89" length="1000.00" width="3.50" shape="1000.00,1.75 0.00,1.75"/>
    </edge>
    <edge id="west_to_east" from="west" to="east" priority="1">
        <lane id="west_to_east_0" index="0" speed="13.89" length="1000.00" width="3.50" shape="0.00,-1.75 1000.00,-1.75"/>
    </edge>

    <junction id="east" type="dead_end" x="1000.00" y="0.00" incLanes="west_to_east_0" intLanes="" shape="1000.00,0.00 1000.00,-3.50 1000.00,0.00"/>
    <junction id="west" type="dead_end" x="0.00" y="0.00" incLanes="east_to_west_0" intLanes="" shape="0.00,0.00 0.00,3.50 0.00,0.00"/>

</net>
