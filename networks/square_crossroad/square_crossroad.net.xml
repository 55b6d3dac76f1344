<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:13:58.238367+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="square_crossroad.nod.xml"/>
        <edge-files value="square_crossroad.edg.xml"/>
        <type-files value="square_crossroad.typ.xml"/>
    </input>

    <output>
        <output-file value="square_crossroad.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,800.00,800.00" origBoundary="0.00,0.00,800.00,800.00" projParameter="!"/>

    <type id="urban2" priority="2" numLanes="2" speed="13.89" width="3.20"/>
    <type id="urban4" priority="2" numLanes="4" speed="13.89" width="3.20"/>

    <edge id=":n0_0_0" function="internal">
        <lane id=":n0_0_0_0" index="0" speed="8.96" length="18.06" width="3.20" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":n0_0_0_1" index="1" speed="7.66" length="12.90" width="3.20" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":n0_0_2" function="internal">
        <lane id=":n0_0_2_0" index="0" speed="3.90" length="2.58" width="3.20" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":n0_0_2_1" index="1" speed="6.08" length="7.74" width="3.20" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":n0_1_0" function="internal">
        <lane id=":n0_1_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="-4.80,210.40 -4.80,189.60"/>
        <lane id=":n0_1_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="-1.60,210.40 -1.60,189.60"/>
    </edge>
    <edge id=":n0_1_2" function="internal">
        <lane id=":n0_1_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="-1.60,210.40 -0.89,205.44"/>
    </edge>
    <edge id=":n0_1_8" function="internal">
        <lane id=":n0_1_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="-0.89,205.44 -0.85,205.15 1.40,201.40 5.15,199.15 10.40,198.40"/>
    </edge>
    <edge id=":n0_1_3" function="internal">
        <lane id=":n0_1_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="10.40,204.80 7.95,205.15 6.20,206.20 5.15,207.95 4.80,210.40"/>
    </edge>
    <edge id=":n0_1_4" function="internal">
        <lane id=":n0_1_4_0" index="0" speed="9.26" length="19.35" width="3.20" shape="10.40,201.60 5.15,200.85 1.40,198.60 -0.85,194.85 -1.60,189.60"/>
    </edge>
    <edge id=":n0_1_5" function="internal">
        <lane id=":n0_1_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="4.80,189.60 5.15,192.05 6.20,193.80 7.95,194.85 10.40,195.20"/>
    </edge>
    <edge id=":n0_1_6" function="internal">
        <lane id=":n0_1_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="4.80,189.60 4.80,210.40"/>
        <lane id=":n0_1_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1.60,189.60 1.60,210.40"/>
    </edge>
    <edge id=":n0_2_0" function="internal">
        <lane id=":n0_2_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="-4.80,410.40 -4.80,389.60"/>
        <lane id=":n0_2_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="-1.60,410.40 -1.60,389.60"/>
    </edge>
    <edge id=":n0_2_2" function="internal">
        <lane id=":n0_2_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="-1.60,410.40 -0.89,405.44"/>
    </edge>
    <edge id=":n0_2_8" function="internal">
        <lane id=":n0_2_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="-0.89,405.44 -0.85,405.15 1.40,401.40 5.15,399.15 10.40,398.40"/>
    </edge>
    <edge id=":n0_2_3" function="internal">
        <lane id=":n0_2_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="10.40,404.80 7.95,405.15 6.20,406.20 5.15,407.95 4.80,410.40"/>
    </edge>
    <edge id=":n0_2_4" function="internal">
        <lane id=":n0_2_4_0" index="0" speed="9.26" length="19.35" width="3.20" shape="10.40,401.60 5.15,400.85 1.40,398.60 -0.85,394.85 -1.60,389.60"/>
    </edge>
    <edge id=":n0_2_5" function="internal">
        <lane id=":n0_2_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="4.80,389.60 5.15,392.05 6.20,393.80 7.95,394.85 10.40,395.20"/>
    </edge>
    <edge id=":n0_2_6" function="internal">
        <lane id=":n0_2_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="4.80,389.60 4.80,410.40"/>
        <lane id=":n0_2_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1.60,389.60 1.60,410.40"/>
    </edge>
    <edge id=":n0_3_0" function="internal">
        <lane id=":n0_3_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="-4.80,610.40 -4.80,589.60"/>
        <lane id=":n0_3_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="-1.60,610.40 -1.60,589.60"/>
    </edge>
    <edge id=":n0_3_2" function="internal">
        <lane id=":n0_3_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="-1.60,610.40 -0.89,605.44"/>
    </edge>
    <edge id=":n0_3_8" function="internal">
        <lane id=":n0_3_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="-0.89,605.44 -0.85,605.15 1.40,601.40 5.15,599.15 10.40,598.40"/>
    </edge>
    <edge id=":n0_3_3" function="internal">
        <lane id=":n0_3_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="10.40,604.80 7.95,605.15 6.20,606.20 5.15,607.95 4.80,610.40"/>
    </edge>
    <edge id=":n0_3_4" function="internal">
        <lane id=":n0_3_4_0" index="0" speed="9.26" length="19.35" width="3.20" shape="10.40,601.60 5.15,600.85 1.40,598.60 -0.85,594.85 -1.60,589.60"/>
    </edge>
    <edge id=":n0_3_5" function="internal">
        <lane id=":n0_3_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="4.80,589.60 5.15,592.05 6.20,593.80 7.95,594.85 10.40,595.20"/>
    </edge>
    <edge id=":n0_3_6" function="internal">
        <lane id=":n0_3_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="4.80,589.60 4.80,610.40"/>
        <lane id=":n0_3_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="1.60,589.60 1.60,610.40"/>
    </edge>
    <edge id=":n0_4_0" function="internal">
        <lane id=":n0_4_0_0" index="0" speed="8.96" length="18.06" width="3.20" shape="6.40,804.80 1.50,804.10 -2.00,802.00 -4.10,798.50 -4.80,793.60"/>
        <lane id=":n0_4_0_1" index="1" speed="7.66" length="12.90" width="3.20" shape="6.40,801.60 2.90,801.10 0.40,799.60 -1.10,797.10 -1.60,793.60"/>
    </edge>
    <edge id=":n0_4_2" function="internal">
        <lane id=":n0_4_2_0" index="0" speed="3.90" length="2.58" width="3.20" shape="4.80,793.60 4.90,794.30 5.20,794.80 5.70,795.10 6.40,795.20"/>
        <lane id=":n0_4_2_1" index="1" speed="6.08" length="7.74" width="3.20" shape="1.60,793.60 1.90,795.70 2.80,797.20 4.30,798.10 6.40,798.40"/>
    </edge>
    <edge id=":n1_0_0" function="internal">
        <lane id=":n1_0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,10.40 194.85,7.95 193.80,6.20 192.05,5.15 189.60,4.80"/>
    </edge>
    <edge id=":n1_0_1" function="internal">
        <lane id=":n1_0_1_0" index="0" speed="9.26" length="19.35" width="3.20" shape="198.40,10.40 199.15,5.15 201.40,1.40 205.15,-0.85 210.40,-1.60"/>
    </edge>
    <edge id=":n1_0_2" function="internal">
        <lane id=":n1_0_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,4.80 207.95,5.15 206.20,6.20 205.15,7.95 204.80,10.40"/>
    </edge>
    <edge id=":n1_0_3" function="internal">
        <lane id=":n1_0_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,4.80 189.60,4.80"/>
        <lane id=":n1_0_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,1.60 189.60,1.60"/>
    </edge>
    <edge id=":n1_0_5" function="internal">
        <lane id=":n1_0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,-4.80 210.40,-4.80"/>
        <lane id=":n1_0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,-1.60 210.40,-1.60"/>
    </edge>
    <edge id=":n1_0_7" function="internal">
        <lane id=":n1_0_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,-1.60 194.56,-0.89"/>
    </edge>
    <edge id=":n1_0_8" function="internal">
        <lane id=":n1_0_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,-0.89 194.85,-0.85 198.60,1.40 200.85,5.15 201.60,10.40"/>
    </edge>
    <edge id=":n1_1_0" function="internal">
        <lane id=":n1_1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":n1_1_1" function="internal">
        <lane id=":n1_1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":n1_1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":n1_1_3" function="internal">
        <lane id=":n1_1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":n1_1_16" function="internal">
        <lane id=":n1_1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":n1_1_4" function="internal">
        <lane id=":n1_1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":n1_1_5" function="internal">
        <lane id=":n1_1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":n1_1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":n1_1_7" function="internal">
        <lane id=":n1_1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,201.60 205.44,200.89"/>
    </edge>
    <edge id=":n1_1_17" function="internal">
        <lane id=":n1_1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,200.89 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":n1_1_8" function="internal">
        <lane id=":n1_1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":n1_1_9" function="internal">
        <lane id=":n1_1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":n1_1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":n1_1_11" function="internal">
        <lane id=":n1_1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":n1_1_18" function="internal">
        <lane id=":n1_1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":n1_1_12" function="internal">
        <lane id=":n1_1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":n1_1_13" function="internal">
        <lane id=":n1_1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":n1_1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":n1_1_15" function="internal">
        <lane id=":n1_1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,198.40 194.56,199.11"/>
    </edge>
    <edge id=":n1_1_19" function="internal">
        <lane id=":n1_1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,199.11 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":n1_2_0" function="internal">
        <lane id=":n1_2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,410.40 194.85,407.95 193.80,406.20 192.05,405.15 189.60,404.80"/>
    </edge>
    <edge id=":n1_2_1" function="internal">
        <lane id=":n1_2_1_0" index="0" speed="13.89" length="27.20" width="3.20" shape="195.20,410.40 195.20,383.20"/>
        <lane id=":n1_2_1_1" index="1" speed="13.89" length="27.20" width="3.20" shape="198.40,410.40 198.40,383.20"/>
    </edge>
    <edge id=":n1_2_3" function="internal">
        <lane id=":n1_2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,410.40 199.11,405.44"/>
    </edge>
    <edge id=":n1_2_18" function="internal">
        <lane id=":n1_2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,405.44 199.15,405.15 201.40,401.40 205.15,399.15 210.40,398.40"/>
    </edge>
    <edge id=":n1_2_4" function="internal">
        <lane id=":n1_2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,404.80 207.95,405.15 206.20,406.20 205.15,407.95 204.80,410.40"/>
    </edge>
    <edge id=":n1_2_5" function="internal">
        <lane id=":n1_2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,404.80 189.60,404.80"/>
        <lane id=":n1_2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,401.60 189.60,401.60"/>
    </edge>
    <edge id=":n1_2_7" function="internal">
        <lane id=":n1_2_7_0" index="0" speed="10.41" length="3.37" width="3.20" shape="210.40,401.60 207.11,400.88"/>
    </edge>
    <edge id=":n1_2_19" function="internal">
        <lane id=":n1_2_19_0" index="0" speed="10.41" length="21.36" width="3.20" shape="207.11,400.88 205.15,400.45 201.40,397.00 199.15,391.25 198.40,383.20"/>
    </edge>
    <edge id=":n1_2_8" function="internal">
        <lane id=":n1_2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,383.20 205.15,385.65 206.20,387.40 207.95,388.45 210.40,388.80"/>
    </edge>
    <edge id=":n1_2_9" function="internal">
        <lane id=":n1_2_9_0" index="0" speed="13.89" length="27.20" width="3.20" shape="204.80,383.20 204.80,410.40"/>
        <lane id=":n1_2_9_1" index="1" speed="13.89" length="27.20" width="3.20" shape="201.60,383.20 201.60,410.40"/>
    </edge>
    <edge id=":n1_2_11" function="internal">
        <lane id=":n1_2_11_0" index="0" speed="10.41" length="7.59" width="3.20" shape="201.60,383.20 200.90,390.75"/>
    </edge>
    <edge id=":n1_2_20" function="internal">
        <lane id=":n1_2_20_0" index="0" speed="10.41" length="17.14" width="3.20" shape="200.90,390.75 200.85,391.25 198.60,397.00 194.85,400.45 189.60,401.60"/>
    </edge>
    <edge id=":n1_2_12" function="internal">
        <lane id=":n1_2_12_0" index="0" speed="8.10" length="14.57" width="3.20" shape="189.60,395.20 192.05,394.45 193.80,392.20 194.85,388.45 195.20,383.20"/>
    </edge>
    <edge id=":n1_2_13" function="internal">
        <lane id=":n1_2_13_0" index="0" speed="13.89" length="21.27" width="3.20" shape="189.60,395.20 195.54,394.20 199.67,392.00 203.97,389.80 210.40,388.80"/>
        <lane id=":n1_2_13_1" index="1" speed="13.89" length="21.27" width="3.20" shape="189.60,395.20 195.59,394.70 199.80,393.60 204.12,392.50 210.40,392.00"/>
        <lane id=":n1_2_13_2" index="2" speed="13.89" length="21.27" width="3.20" shape="189.60,398.40 195.59,397.90 199.80,396.80 204.12,395.70 210.40,395.20"/>
        <lane id=":n1_2_13_3" index="3" speed="13.89" length="21.27" width="3.20" shape="189.60,398.40 210.40,398.40"/>
    </edge>
    <edge id=":n1_2_17" function="internal">
        <lane id=":n1_2_17_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,398.40 194.56,399.11"/>
    </edge>
    <edge id=":n1_2_21" function="internal">
        <lane id=":n1_2_21_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,399.11 194.85,399.15 198.60,401.40 200.85,405.15 201.60,410.40"/>
    </edge>
    <edge id=":n1_3_0" function="internal">
        <lane id=":n1_3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,610.40 194.85,607.95 193.80,606.20 192.05,605.15 189.60,604.80"/>
    </edge>
    <edge id=":n1_3_1" function="internal">
        <lane id=":n1_3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,610.40 195.20,589.60"/>
        <lane id=":n1_3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,610.40 198.40,589.60"/>
    </edge>
    <edge id=":n1_3_3" function="internal">
        <lane id=":n1_3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,610.40 199.11,605.44"/>
    </edge>
    <edge id=":n1_3_16" function="internal">
        <lane id=":n1_3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,605.44 199.15,605.15 201.40,601.40 205.15,599.15 210.40,598.40"/>
    </edge>
    <edge id=":n1_3_4" function="internal">
        <lane id=":n1_3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,604.80 207.95,605.15 206.20,606.20 205.15,607.95 204.80,610.40"/>
    </edge>
    <edge id=":n1_3_5" function="internal">
        <lane id=":n1_3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,604.80 189.60,604.80"/>
        <lane id=":n1_3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,601.60 189.60,601.60"/>
    </edge>
    <edge id=":n1_3_7" function="internal">
        <lane id=":n1_3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,601.60 205.44,600.89"/>
    </edge>
    <edge id=":n1_3_17" function="internal">
        <lane id=":n1_3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,600.89 205.15,600.85 201.40,598.60 199.15,594.85 198.40,589.60"/>
    </edge>
    <edge id=":n1_3_8" function="internal">
        <lane id=":n1_3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,589.60 205.15,592.05 206.20,593.80 207.95,594.85 210.40,595.20"/>
    </edge>
    <edge id=":n1_3_9" function="internal">
        <lane id=":n1_3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,589.60 204.80,610.40"/>
        <lane id=":n1_3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,589.60 201.60,610.40"/>
    </edge>
    <edge id=":n1_3_11" function="internal">
        <lane id=":n1_3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,589.60 200.89,594.56"/>
    </edge>
    <edge id=":n1_3_18" function="internal">
        <lane id=":n1_3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,594.56 200.85,594.85 198.60,598.60 194.85,600.85 189.60,601.60"/>
    </edge>
    <edge id=":n1_3_12" function="internal">
        <lane id=":n1_3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,595.20 192.05,594.85 193.80,593.80 194.85,592.05 195.20,589.60"/>
    </edge>
    <edge id=":n1_3_13" function="internal">
        <lane id=":n1_3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,595.20 210.40,595.20"/>
        <lane id=":n1_3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,598.40 210.40,598.40"/>
    </edge>
    <edge id=":n1_3_15" function="internal">
        <lane id=":n1_3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="189.60,598.40 194.56,599.11"/>
    </edge>
    <edge id=":n1_3_19" function="internal">
        <lane id=":n1_3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="194.56,599.11 194.85,599.15 198.60,601.40 200.85,605.15 201.60,610.40"/>
    </edge>
    <edge id=":n1_4_0" function="internal">
        <lane id=":n1_4_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,804.80 189.60,804.80"/>
        <lane id=":n1_4_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,801.60 189.60,801.60"/>
    </edge>
    <edge id=":n1_4_2" function="internal">
        <lane id=":n1_4_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="210.40,801.60 205.44,800.89"/>
    </edge>
    <edge id=":n1_4_8" function="internal">
        <lane id=":n1_4_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="205.44,800.89 205.15,800.85 201.40,798.60 199.15,794.85 198.40,789.60"/>
    </edge>
    <edge id=":n1_4_3" function="internal">
        <lane id=":n1_4_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,789.60 205.15,792.05 206.20,793.80 207.95,794.85 210.40,795.20"/>
    </edge>
    <edge id=":n1_4_4" function="internal">
        <lane id=":n1_4_4_0" index="0" speed="9.26" length="19.35" width="3.20" shape="201.60,789.60 200.85,794.85 198.60,798.60 194.85,800.85 189.60,801.60"/>
    </edge>
    <edge id=":n1_4_5" function="internal">
        <lane id=":n1_4_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,795.20 192.05,794.85 193.80,793.80 194.85,792.05 195.20,789.60"/>
    </edge>
    <edge id=":n1_4_6" function="internal">
        <lane id=":n1_4_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,795.20 210.40,795.20"/>
        <lane id=":n1_4_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,798.40 210.40,798.40"/>
    </edge>
    <edge id=":n2_0_0" function="internal">
        <lane id=":n2_0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,10.40 394.85,7.95 393.80,6.20 392.05,5.15 389.60,4.80"/>
    </edge>
    <edge id=":n2_0_1" function="internal">
        <lane id=":n2_0_1_0" index="0" speed="9.26" length="19.35" width="3.20" shape="398.40,10.40 399.15,5.15 401.40,1.40 405.15,-0.85 410.40,-1.60"/>
    </edge>
    <edge id=":n2_0_2" function="internal">
        <lane id=":n2_0_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,4.80 407.95,5.15 406.20,6.20 405.15,7.95 404.80,10.40"/>
    </edge>
    <edge id=":n2_0_3" function="internal">
        <lane id=":n2_0_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,4.80 389.60,4.80"/>
        <lane id=":n2_0_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,1.60 389.60,1.60"/>
    </edge>
    <edge id=":n2_0_5" function="internal">
        <lane id=":n2_0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,-4.80 410.40,-4.80"/>
        <lane id=":n2_0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,-1.60 410.40,-1.60"/>
    </edge>
    <edge id=":n2_0_7" function="internal">
        <lane id=":n2_0_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,-1.60 394.56,-0.89"/>
    </edge>
    <edge id=":n2_0_8" function="internal">
        <lane id=":n2_0_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,-0.89 394.85,-0.85 398.60,1.40 400.85,5.15 401.60,10.40"/>
    </edge>
    <edge id=":n2_1_0" function="internal">
        <lane id=":n2_1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,210.40 394.85,207.95 393.80,206.20 392.05,205.15 389.60,204.80"/>
    </edge>
    <edge id=":n2_1_1" function="internal">
        <lane id=":n2_1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,210.40 395.20,189.60"/>
        <lane id=":n2_1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,210.40 398.40,189.60"/>
    </edge>
    <edge id=":n2_1_3" function="internal">
        <lane id=":n2_1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,210.40 399.11,205.44"/>
    </edge>
    <edge id=":n2_1_16" function="internal">
        <lane id=":n2_1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,205.44 399.15,205.15 401.40,201.40 405.15,199.15 410.40,198.40"/>
    </edge>
    <edge id=":n2_1_4" function="internal">
        <lane id=":n2_1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,204.80 407.95,205.15 406.20,206.20 405.15,207.95 404.80,210.40"/>
    </edge>
    <edge id=":n2_1_5" function="internal">
        <lane id=":n2_1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,204.80 389.60,204.80"/>
        <lane id=":n2_1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,201.60 389.60,201.60"/>
    </edge>
    <edge id=":n2_1_7" function="internal">
        <lane id=":n2_1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,201.60 405.44,200.89"/>
    </edge>
    <edge id=":n2_1_17" function="internal">
        <lane id=":n2_1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,200.89 405.15,200.85 401.40,198.60 399.15,194.85 398.40,189.60"/>
    </edge>
    <edge id=":n2_1_8" function="internal">
        <lane id=":n2_1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,189.60 405.15,192.05 406.20,193.80 407.95,194.85 410.40,195.20"/>
    </edge>
    <edge id=":n2_1_9" function="internal">
        <lane id=":n2_1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,189.60 404.80,210.40"/>
        <lane id=":n2_1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,189.60 401.60,210.40"/>
    </edge>
    <edge id=":n2_1_11" function="internal">
        <lane id=":n2_1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,189.60 400.89,194.56"/>
    </edge>
    <edge id=":n2_1_18" function="internal">
        <lane id=":n2_1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,194.56 400.85,194.85 398.60,198.60 394.85,200.85 389.60,201.60"/>
    </edge>
    <edge id=":n2_1_12" function="internal">
        <lane id=":n2_1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,195.20 392.05,194.85 393.80,193.80 394.85,192.05 395.20,189.60"/>
    </edge>
    <edge id=":n2_1_13" function="internal">
        <lane id=":n2_1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,195.20 410.40,195.20"/>
        <lane id=":n2_1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,198.40 410.40,198.40"/>
    </edge>
    <edge id=":n2_1_15" function="internal">
        <lane id=":n2_1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,198.40 394.56,199.11"/>
    </edge>
    <edge id=":n2_1_19" function="internal">
        <lane id=":n2_1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,199.11 394.85,199.15 398.60,201.40 400.85,205.15 401.60,210.40"/>
    </edge>
    <edge id=":n2_2_0" function="internal">
        <lane id=":n2_2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,410.40 394.85,407.95 393.80,406.20 392.05,405.15 389.60,404.80"/>
    </edge>
    <edge id=":n2_2_1" function="internal">
        <lane id=":n2_2_1_0" index="0" speed="13.89" length="27.20" width="3.20" shape="395.20,410.40 395.20,383.20"/>
        <lane id=":n2_2_1_1" index="1" speed="13.89" length="27.20" width="3.20" shape="398.40,410.40 398.40,383.20"/>
    </edge>
    <edge id=":n2_2_3" function="internal">
        <lane id=":n2_2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,410.40 399.11,405.44"/>
    </edge>
    <edge id=":n2_2_16" function="internal">
        <lane id=":n2_2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,405.44 399.15,405.15 401.40,401.40 405.15,399.15 410.40,398.40"/>
    </edge>
    <edge id=":n2_2_4" function="internal">
        <lane id=":n2_2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,404.80 407.95,405.15 406.20,406.20 405.15,407.95 404.80,410.40"/>
    </edge>
    <edge id=":n2_2_5" function="internal">
        <lane id=":n2_2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,404.80 389.60,404.80"/>
        <lane id=":n2_2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,401.60 389.60,401.60"/>
    </edge>
    <edge id=":n2_2_7" function="internal">
        <lane id=":n2_2_7_0" index="0" speed="10.41" length="5.16" width="3.20" shape="410.40,401.60 405.36,400.50"/>
    </edge>
    <edge id=":n2_2_17" function="internal">
        <lane id=":n2_2_17_0" index="0" speed="10.41" length="19.57" width="3.20" shape="405.36,400.50 405.15,400.45 401.40,397.00 399.15,391.25 398.40,383.20"/>
    </edge>
    <edge id=":n2_2_8" function="internal">
        <lane id=":n2_2_8_0" index="0" speed="8.10" length="14.57" width="3.20" shape="404.80,383.20 405.15,388.45 406.20,392.20 407.95,394.45 410.40,395.20"/>
    </edge>
    <edge id=":n2_2_9" function="internal">
        <lane id=":n2_2_9_0" index="0" speed="13.89" length="27.20" width="3.20" shape="404.80,383.20 404.80,410.40"/>
        <lane id=":n2_2_9_1" index="1" speed="13.89" length="27.20" width="3.20" shape="401.60,383.20 401.60,410.40"/>
    </edge>
    <edge id=":n2_2_11" function="internal">
        <lane id=":n2_2_11_0" index="0" speed="10.41" length="7.59" width="3.20" shape="401.60,383.20 400.90,390.75"/>
    </edge>
    <edge id=":n2_2_18" function="internal">
        <lane id=":n2_2_18_0" index="0" speed="10.41" length="17.14" width="3.20" shape="400.90,390.75 400.85,391.25 398.60,397.00 394.85,400.45 389.60,401.60"/>
    </edge>
    <edge id=":n2_2_12" function="internal">
        <lane id=":n2_2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,388.80 392.05,388.45 393.80,387.40 394.85,385.65 395.20,383.20"/>
    </edge>
    <edge id=":n2_2_13" function="internal">
        <lane id=":n2_2_13_0" index="0" speed="13.89" length="21.12" width="3.20" shape="389.60,392.00 395.88,392.50 400.20,393.60 404.41,394.70 410.40,395.20"/>
        <lane id=":n2_2_13_1" index="1" speed="13.89" length="21.12" width="3.20" shape="389.60,395.20 395.88,395.70 400.20,396.80 404.41,397.90 410.40,398.40"/>
    </edge>
    <edge id=":n2_2_15" function="internal">
        <lane id=":n2_2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,398.40 394.56,399.11"/>
    </edge>
    <edge id=":n2_2_19" function="internal">
        <lane id=":n2_2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,399.11 394.85,399.15 398.60,401.40 400.85,405.15 401.60,410.40"/>
    </edge>
    <edge id=":n2_3_0" function="internal">
        <lane id=":n2_3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,610.40 394.85,607.95 393.80,606.20 392.05,605.15 389.60,604.80"/>
    </edge>
    <edge id=":n2_3_1" function="internal">
        <lane id=":n2_3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,610.40 395.20,589.60"/>
        <lane id=":n2_3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,610.40 398.40,589.60"/>
    </edge>
    <edge id=":n2_3_3" function="internal">
        <lane id=":n2_3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,610.40 399.11,605.44"/>
    </edge>
    <edge id=":n2_3_16" function="internal">
        <lane id=":n2_3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,605.44 399.15,605.15 401.40,601.40 405.15,599.15 410.40,598.40"/>
    </edge>
    <edge id=":n2_3_4" function="internal">
        <lane id=":n2_3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,604.80 407.95,605.15 406.20,606.20 405.15,607.95 404.80,610.40"/>
    </edge>
    <edge id=":n2_3_5" function="internal">
        <lane id=":n2_3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,604.80 389.60,604.80"/>
        <lane id=":n2_3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,601.60 389.60,601.60"/>
    </edge>
    <edge id=":n2_3_7" function="internal">
        <lane id=":n2_3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,601.60 405.44,600.89"/>
    </edge>
    <edge id=":n2_3_17" function="internal">
        <lane id=":n2_3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,600.89 405.15,600.85 401.40,598.60 399.15,594.85 398.40,589.60"/>
    </edge>
    <edge id=":n2_3_8" function="internal">
        <lane id=":n2_3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,589.60 405.15,592.05 406.20,593.80 407.95,594.85 410.40,595.20"/>
    </edge>
    <edge id=":n2_3_9" function="internal">
        <lane id=":n2_3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,589.60 404.80,610.40"/>
        <lane id=":n2_3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,589.60 401.60,610.40"/>
    </edge>
    <edge id=":n2_3_11" function="internal">
        <lane id=":n2_3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,589.60 400.89,594.56"/>
    </edge>
    <edge id=":n2_3_18" function="internal">
        <lane id=":n2_3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,594.56 400.85,594.85 398.60,598.60 394.85,600.85 389.60,601.60"/>
    </edge>
    <edge id=":n2_3_12" function="internal">
        <lane id=":n2_3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,595.20 392.05,594.85 393.80,593.80 394.85,592.05 395.20,589.60"/>
    </edge>
    <edge id=":n2_3_13" function="internal">
        <lane id=":n2_3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,595.20 410.40,595.20"/>
        <lane id=":n2_3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,598.40 410.40,598.40"/>
    </edge>
    <edge id=":n2_3_15" function="internal">
        <lane id=":n2_3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="389.60,598.40 394.56,599.11"/>
    </edge>
    <edge id=":n2_3_19" function="internal">
        <lane id=":n2_3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="394.56,599.11 394.85,599.15 398.60,601.40 400.85,605.15 401.60,610.40"/>
    </edge>
    <edge id=":n2_4_0" function="internal">
        <lane id=":n2_4_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,804.80 389.60,804.80"/>
        <lane id=":n2_4_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,801.60 389.60,801.60"/>
    </edge>
    <edge id=":n2_4_2" function="internal">
        <lane id=":n2_4_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="410.40,801.60 405.44,800.89"/>
    </edge>
    <edge id=":n2_4_8" function="internal">
        <lane id=":n2_4_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="405.44,800.89 405.15,800.85 401.40,798.60 399.15,794.85 398.40,789.60"/>
    </edge>
    <edge id=":n2_4_3" function="internal">
        <lane id=":n2_4_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,789.60 405.15,792.05 406.20,793.80 407.95,794.85 410.40,795.20"/>
    </edge>
    <edge id=":n2_4_4" function="internal">
        <lane id=":n2_4_4_0" index="0" speed="9.26" length="19.35" width="3.20" shape="401.60,789.60 400.85,794.85 398.60,798.60 394.85,800.85 389.60,801.60"/>
    </edge>
    <edge id=":n2_4_5" function="internal">
        <lane id=":n2_4_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,795.20 392.05,794.85 393.80,793.80 394.85,792.05 395.20,789.60"/>
    </edge>
    <edge id=":n2_4_6" function="internal">
        <lane id=":n2_4_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,795.20 410.40,795.20"/>
        <lane id=":n2_4_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,798.40 410.40,798.40"/>
    </edge>
    <edge id=":n3_0_0" function="internal">
        <lane id=":n3_0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,10.40 594.85,7.95 593.80,6.20 592.05,5.15 589.60,4.80"/>
    </edge>
    <edge id=":n3_0_1" function="internal">
        <lane id=":n3_0_1_0" index="0" speed="9.26" length="19.35" width="3.20" shape="598.40,10.40 599.15,5.15 601.40,1.40 605.15,-0.85 610.40,-1.60"/>
    </edge>
    <edge id=":n3_0_2" function="internal">
        <lane id=":n3_0_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,4.80 607.95,5.15 606.20,6.20 605.15,7.95 604.80,10.40"/>
    </edge>
    <edge id=":n3_0_3" function="internal">
        <lane id=":n3_0_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,4.80 589.60,4.80"/>
        <lane id=":n3_0_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,1.60 589.60,1.60"/>
    </edge>
    <edge id=":n3_0_5" function="internal">
        <lane id=":n3_0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,-4.80 610.40,-4.80"/>
        <lane id=":n3_0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,-1.60 610.40,-1.60"/>
    </edge>
    <edge id=":n3_0_7" function="internal">
        <lane id=":n3_0_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,-1.60 594.56,-0.89"/>
    </edge>
    <edge id=":n3_0_8" function="internal">
        <lane id=":n3_0_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,-0.89 594.85,-0.85 598.60,1.40 600.85,5.15 601.60,10.40"/>
    </edge>
    <edge id=":n3_1_0" function="internal">
        <lane id=":n3_1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,210.40 594.85,207.95 593.80,206.20 592.05,205.15 589.60,204.80"/>
    </edge>
    <edge id=":n3_1_1" function="internal">
        <lane id=":n3_1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="595.20,210.40 595.20,189.60"/>
        <lane id=":n3_1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="598.40,210.40 598.40,189.60"/>
    </edge>
    <edge id=":n3_1_3" function="internal">
        <lane id=":n3_1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="598.40,210.40 599.11,205.44"/>
    </edge>
    <edge id=":n3_1_16" function="internal">
        <lane id=":n3_1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="599.11,205.44 599.15,205.15 601.40,201.40 605.15,199.15 610.40,198.40"/>
    </edge>
    <edge id=":n3_1_4" function="internal">
        <lane id=":n3_1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,204.80 607.95,205.15 606.20,206.20 605.15,207.95 604.80,210.40"/>
    </edge>
    <edge id=":n3_1_5" function="internal">
        <lane id=":n3_1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,204.80 589.60,204.80"/>
        <lane id=":n3_1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,201.60 589.60,201.60"/>
    </edge>
    <edge id=":n3_1_7" function="internal">
        <lane id=":n3_1_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,201.60 605.44,200.89"/>
    </edge>
    <edge id=":n3_1_17" function="internal">
        <lane id=":n3_1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,200.89 605.15,200.85 601.40,198.60 599.15,194.85 598.40,189.60"/>
    </edge>
    <edge id=":n3_1_8" function="internal">
        <lane id=":n3_1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,189.60 605.15,192.05 606.20,193.80 607.95,194.85 610.40,195.20"/>
    </edge>
    <edge id=":n3_1_9" function="internal">
        <lane id=":n3_1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="604.80,189.60 604.80,210.40"/>
        <lane id=":n3_1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="601.60,189.60 601.60,210.40"/>
    </edge>
    <edge id=":n3_1_11" function="internal">
        <lane id=":n3_1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="601.60,189.60 600.89,194.56"/>
    </edge>
    <edge id=":n3_1_18" function="internal">
        <lane id=":n3_1_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="600.89,194.56 600.85,194.85 598.60,198.60 594.85,200.85 589.60,201.60"/>
    </edge>
    <edge id=":n3_1_12" function="internal">
        <lane id=":n3_1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,195.20 592.05,194.85 593.80,193.80 594.85,192.05 595.20,189.60"/>
    </edge>
    <edge id=":n3_1_13" function="internal">
        <lane id=":n3_1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,195.20 610.40,195.20"/>
        <lane id=":n3_1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,198.40 610.40,198.40"/>
    </edge>
    <edge id=":n3_1_15" function="internal">
        <lane id=":n3_1_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,198.40 594.56,199.11"/>
    </edge>
    <edge id=":n3_1_19" function="internal">
        <lane id=":n3_1_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,199.11 594.85,199.15 598.60,201.40 600.85,205.15 601.60,210.40"/>
    </edge>
    <edge id=":n3_2_0" function="internal">
        <lane id=":n3_2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,410.40 594.85,407.95 593.80,406.20 592.05,405.15 589.60,404.80"/>
    </edge>
    <edge id=":n3_2_1" function="internal">
        <lane id=":n3_2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="595.20,410.40 595.20,389.60"/>
        <lane id=":n3_2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="598.40,410.40 598.40,389.60"/>
    </edge>
    <edge id=":n3_2_3" function="internal">
        <lane id=":n3_2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="598.40,410.40 599.11,405.44"/>
    </edge>
    <edge id=":n3_2_16" function="internal">
        <lane id=":n3_2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="599.11,405.44 599.15,405.15 601.40,401.40 605.15,399.15 610.40,398.40"/>
    </edge>
    <edge id=":n3_2_4" function="internal">
        <lane id=":n3_2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,404.80 607.95,405.15 606.20,406.20 605.15,407.95 604.80,410.40"/>
    </edge>
    <edge id=":n3_2_5" function="internal">
        <lane id=":n3_2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,404.80 589.60,404.80"/>
        <lane id=":n3_2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,401.60 589.60,401.60"/>
    </edge>
    <edge id=":n3_2_7" function="internal">
        <lane id=":n3_2_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,401.60 605.44,400.89"/>
    </edge>
    <edge id=":n3_2_17" function="internal">
        <lane id=":n3_2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,400.89 605.15,400.85 601.40,398.60 599.15,394.85 598.40,389.60"/>
    </edge>
    <edge id=":n3_2_8" function="internal">
        <lane id=":n3_2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,389.60 605.15,392.05 606.20,393.80 607.95,394.85 610.40,395.20"/>
    </edge>
    <edge id=":n3_2_9" function="internal">
        <lane id=":n3_2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="604.80,389.60 604.80,410.40"/>
        <lane id=":n3_2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="601.60,389.60 601.60,410.40"/>
    </edge>
    <edge id=":n3_2_11" function="internal">
        <lane id=":n3_2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="601.60,389.60 600.89,394.56"/>
    </edge>
    <edge id=":n3_2_18" function="internal">
        <lane id=":n3_2_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="600.89,394.56 600.85,394.85 598.60,398.60 594.85,400.85 589.60,401.60"/>
    </edge>
    <edge id=":n3_2_12" function="internal">
        <lane id=":n3_2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,395.20 592.05,394.85 593.80,393.80 594.85,392.05 595.20,389.60"/>
    </edge>
    <edge id=":n3_2_13" function="internal">
        <lane id=":n3_2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,395.20 610.40,395.20"/>
        <lane id=":n3_2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,398.40 610.40,398.40"/>
    </edge>
    <edge id=":n3_2_15" function="internal">
        <lane id=":n3_2_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,398.40 594.56,399.11"/>
    </edge>
    <edge id=":n3_2_19" function="internal">
        <lane id=":n3_2_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,399.11 594.85,399.15 598.60,401.40 600.85,405.15 601.60,410.40"/>
    </edge>
    <edge id=":n3_3_0" function="internal">
        <lane id=":n3_3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="595.20,610.40 594.85,607.95 593.80,606.20 592.05,605.15 589.60,604.80"/>
    </edge>
    <edge id=":n3_3_1" function="internal">
        <lane id=":n3_3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="595.20,610.40 595.20,589.60"/>
        <lane id=":n3_3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="598.40,610.40 598.40,589.60"/>
    </edge>
    <edge id=":n3_3_3" function="internal">
        <lane id=":n3_3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="598.40,610.40 599.11,605.44"/>
    </edge>
    <edge id=":n3_3_16" function="internal">
        <lane id=":n3_3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="599.11,605.44 599.15,605.15 601.40,601.40 605.15,599.15 610.40,598.40"/>
    </edge>
    <edge id=":n3_3_4" function="internal">
        <lane id=":n3_3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="610.40,604.80 607.95,605.15 606.20,606.20 605.15,607.95 604.80,610.40"/>
    </edge>
    <edge id=":n3_3_5" function="internal">
        <lane id=":n3_3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,604.80 589.60,604.80"/>
        <lane id=":n3_3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,601.60 589.60,601.60"/>
    </edge>
    <edge id=":n3_3_7" function="internal">
        <lane id=":n3_3_7_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,601.60 605.44,600.89"/>
    </edge>
    <edge id=":n3_3_17" function="internal">
        <lane id=":n3_3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,600.89 605.15,600.85 601.40,598.60 599.15,594.85 598.40,589.60"/>
    </edge>
    <edge id=":n3_3_8" function="internal">
        <lane id=":n3_3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,589.60 605.15,592.05 606.20,593.80 607.95,594.85 610.40,595.20"/>
    </edge>
    <edge id=":n3_3_9" function="internal">
        <lane id=":n3_3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="604.80,589.60 604.80,610.40"/>
        <lane id=":n3_3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="601.60,589.60 601.60,610.40"/>
    </edge>
    <edge id=":n3_3_11" function="internal">
        <lane id=":n3_3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="601.60,589.60 600.89,594.56"/>
    </edge>
    <edge id=":n3_3_18" function="internal">
        <lane id=":n3_3_18_0" index="0" speed="9.26" length="14.34" width="3.20" shape="600.89,594.56 600.85,594.85 598.60,598.60 594.85,600.85 589.60,601.60"/>
    </edge>
    <edge id=":n3_3_12" function="internal">
        <lane id=":n3_3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,595.20 592.05,594.85 593.80,593.80 594.85,592.05 595.20,589.60"/>
    </edge>
    <edge id=":n3_3_13" function="internal">
        <lane id=":n3_3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,595.20 610.40,595.20"/>
        <lane id=":n3_3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,598.40 610.40,598.40"/>
    </edge>
    <edge id=":n3_3_15" function="internal">
        <lane id=":n3_3_15_0" index="0" speed="9.26" length="5.01" width="3.20" shape="589.60,598.40 594.56,599.11"/>
    </edge>
    <edge id=":n3_3_19" function="internal">
        <lane id=":n3_3_19_0" index="0" speed="9.26" length="14.34" width="3.20" shape="594.56,599.11 594.85,599.15 598.60,601.40 600.85,605.15 601.60,610.40"/>
    </edge>
    <edge id=":n3_4_0" function="internal">
        <lane id=":n3_4_0_0" index="0" speed="13.89" length="20.80" width="3.20" shape="610.40,804.80 589.60,804.80"/>
        <lane id=":n3_4_0_1" index="1" speed="13.89" length="20.80" width="3.20" shape="610.40,801.60 589.60,801.60"/>
    </edge>
    <edge id=":n3_4_2" function="internal">
        <lane id=":n3_4_2_0" index="0" speed="9.26" length="5.01" width="3.20" shape="610.40,801.60 605.44,800.89"/>
    </edge>
    <edge id=":n3_4_8" function="internal">
        <lane id=":n3_4_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="605.44,800.89 605.15,800.85 601.40,798.60 599.15,794.85 598.40,789.60"/>
    </edge>
    <edge id=":n3_4_3" function="internal">
        <lane id=":n3_4_3_0" index="0" speed="6.51" length="9.03" width="3.20" shape="604.80,789.60 605.15,792.05 606.20,793.80 607.95,794.85 610.40,795.20"/>
    </edge>
    <edge id=":n3_4_4" function="internal">
        <lane id=":n3_4_4_0" index="0" speed="9.26" length="19.35" width="3.20" shape="601.60,789.60 600.85,794.85 598.60,798.60 594.85,800.85 589.60,801.60"/>
    </edge>
    <edge id=":n3_4_5" function="internal">
        <lane id=":n3_4_5_0" index="0" speed="6.51" length="9.03" width="3.20" shape="589.60,795.20 592.05,794.85 593.80,793.80 594.85,792.05 595.20,789.60"/>
    </edge>
    <edge id=":n3_4_6" function="internal">
        <lane id=":n3_4_6_0" index="0" speed="13.89" length="20.80" width="3.20" shape="589.60,795.20 610.40,795.20"/>
        <lane id=":n3_4_6_1" index="1" speed="13.89" length="20.80" width="3.20" shape="589.60,798.40 610.40,798.40"/>
    </edge>
    <edge id=":n4_0_0" function="internal">
        <lane id=":n4_0_0_0" index="0" speed="3.90" length="2.58" width="3.20" shape="795.20,6.40 795.10,5.70 794.80,5.20 794.30,4.90 793.60,4.80"/>
        <lane id=":n4_0_0_1" index="1" speed="6.08" length="7.74" width="3.20" shape="798.40,6.40 798.10,4.30 797.20,2.80 795.70,1.90 793.60,1.60"/>
    </edge>
    <edge id=":n4_0_2" function="internal">
        <lane id=":n4_0_2_0" index="0" speed="8.96" length="18.06" width="3.20" shape="793.60,-4.80 798.50,-4.10 802.00,-2.00 804.10,1.50 804.80,6.40"/>
        <lane id=":n4_0_2_1" index="1" speed="7.66" length="12.90" width="3.20" shape="793.60,-1.60 797.10,-1.10 799.60,0.40 801.10,2.90 801.60,6.40"/>
    </edge>
    <edge id=":n4_1_0" function="internal">
        <lane id=":n4_1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,210.40 794.85,207.95 793.80,206.20 792.05,205.15 789.60,204.80"/>
    </edge>
    <edge id=":n4_1_1" function="internal">
        <lane id=":n4_1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="795.20,210.40 795.20,189.60"/>
        <lane id=":n4_1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="798.40,210.40 798.40,189.60"/>
    </edge>
    <edge id=":n4_1_3" function="internal">
        <lane id=":n4_1_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="804.80,189.60 804.80,210.40"/>
        <lane id=":n4_1_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="801.60,189.60 801.60,210.40"/>
    </edge>
    <edge id=":n4_1_5" function="internal">
        <lane id=":n4_1_5_0" index="0" speed="9.26" length="5.01" width="3.20" shape="801.60,189.60 800.89,194.56"/>
    </edge>
    <edge id=":n4_1_8" function="internal">
        <lane id=":n4_1_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="800.89,194.56 800.85,194.85 798.60,198.60 794.85,200.85 789.60,201.60"/>
    </edge>
    <edge id=":n4_1_6" function="internal">
        <lane id=":n4_1_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,195.20 792.05,194.85 793.80,193.80 794.85,192.05 795.20,189.60"/>
    </edge>
    <edge id=":n4_1_7" function="internal">
        <lane id=":n4_1_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="789.60,198.40 794.85,199.15 798.60,201.40 800.85,205.15 801.60,210.40"/>
    </edge>
    <edge id=":n4_2_0" function="internal">
        <lane id=":n4_2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,410.40 794.85,407.95 793.80,406.20 792.05,405.15 789.60,404.80"/>
    </edge>
    <edge id=":n4_2_1" function="internal">
        <lane id=":n4_2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="795.20,410.40 795.20,389.60"/>
        <lane id=":n4_2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="798.40,410.40 798.40,389.60"/>
    </edge>
    <edge id=":n4_2_3" function="internal">
        <lane id=":n4_2_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="804.80,389.60 804.80,410.40"/>
        <lane id=":n4_2_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="801.60,389.60 801.60,410.40"/>
    </edge>
    <edge id=":n4_2_5" function="internal">
        <lane id=":n4_2_5_0" index="0" speed="9.26" length="5.01" width="3.20" shape="801.60,389.60 800.89,394.56"/>
    </edge>
    <edge id=":n4_2_8" function="internal">
        <lane id=":n4_2_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="800.89,394.56 800.85,394.85 798.60,398.60 794.85,400.85 789.60,401.60"/>
    </edge>
    <edge id=":n4_2_6" function="internal">
        <lane id=":n4_2_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,395.20 792.05,394.85 793.80,393.80 794.85,392.05 795.20,389.60"/>
    </edge>
    <edge id=":n4_2_7" function="internal">
        <lane id=":n4_2_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="789.60,398.40 794.85,399.15 798.60,401.40 800.85,405.15 801.60,410.40"/>
    </edge>
    <edge id=":n4_3_0" function="internal">
        <lane id=":n4_3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="795.20,610.40 794.85,607.95 793.80,606.20 792.05,605.15 789.60,604.80"/>
    </edge>
    <edge id=":n4_3_1" function="internal">
        <lane id=":n4_3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="795.20,610.40 795.20,589.60"/>
        <lane id=":n4_3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="798.40,610.40 798.40,589.60"/>
    </edge>
    <edge id=":n4_3_3" function="internal">
        <lane id=":n4_3_3_0" index="0" speed="13.89" length="20.80" width="3.20" shape="804.80,589.60 804.80,610.40"/>
        <lane id=":n4_3_3_1" index="1" speed="13.89" length="20.80" width="3.20" shape="801.60,589.60 801.60,610.40"/>
    </edge>
    <edge id=":n4_3_5" function="internal">
        <lane id=":n4_3_5_0" index="0" speed="9.26" length="5.01" width="3.20" shape="801.60,589.60 800.89,594.56"/>
    </edge>
    <edge id=":n4_3_8" function="internal">
        <lane id=":n4_3_8_0" index="0" speed="9.26" length="14.34" width="3.20" shape="800.89,594.56 800.85,594.85 798.60,598.60 794.85,600.85 789.60,601.60"/>
    </edge>
    <edge id=":n4_3_6" function="internal">
        <lane id=":n4_3_6_0" index="0" speed="6.51" length="9.03" width="3.20" shape="789.60,595.20 792.05,594.85 793.80,593.80 794.85,592.05 795.20,589.60"/>
    </edge>
    <edge id=":n4_3_7" function="internal">
        <lane id=":n4_3_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="789.60,598.40 794.85,599.15 798.60,601.40 800.85,605.15 801.60,610.40"/>
    </edge>
    <edge id=":n4_4_0" function="internal">
        <lane id=":n4_4_0_0" index="0" speed="8.96" length="18.06" width="3.20" shape="804.80,793.60 804.10,798.50 802.00,802.00 798.50,804.10 793.60,804.80"/>
        <lane id=":n4_4_0_1" index="1" speed="7.66" length="12.90" width="3.20" shape="801.60,793.60 801.10,797.10 799.60,799.60 797.10,801.10 793.60,801.60"/>
    </edge>
    <edge id=":n4_4_2" function="internal">
        <lane id=":n4_4_2_0" index="0" speed="3.90" length="2.58" width="3.20" shape="793.60,795.20 794.30,795.10 794.80,794.80 795.10,794.30 795.20,793.60"/>
        <lane id=":n4_4_2_1" index="1" speed="6.08" length="7.74" width="3.20" shape="793.60,798.40 795.70,798.10 797.20,797.20 798.10,795.70 798.40,793.60"/>
    </edge>

    <edge id="n0_0_to_n0_1" from="n0_0" to="n0_1" priority="2" type="urban2">
        <lane id="n0_0_to_n0_1_0" index="0" speed="13.89" length="183.20" width="3.20" shape="4.80,6.40 4.80,189.60"/>
        <lane id="n0_0_to_n0_1_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1.60,6.40 1.60,189.60"/>
    </edge>
    <edge id="n0_0_to_n1_0" from="n0_0" to="n1_0" priority="2" type="urban2">
        <lane id="n0_0_to_n1_0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="6.40,-4.80 189.60,-4.80"/>
        <lane id="n0_0_to_n1_0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="6.40,-1.60 189.60,-1.60"/>
    </edge>
    <edge id="n0_1_to_n0_0" from="n0_1" to="n0_0" priority="2" type="urban2">
        <lane id="n0_1_to_n0_0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="-4.80,189.60 -4.80,6.40"/>
        <lane id="n0_1_to_n0_0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="-1.60,189.60 -1.60,6.40"/>
    </edge>
    <edge id="n0_1_to_n0_2" from="n0_1" to="n0_2" priority="2" type="urban2">
        <lane id="n0_1_to_n0_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="4.80,210.40 4.80,389.60"/>
        <lane id="n0_1_to_n0_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1.60,210.40 1.60,389.60"/>
    </edge>
    <edge id="n0_1_to_n1_1" from="n0_1" to="n1_1" priority="2" type="urban2">
        <lane id="n0_1_to_n1_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="10.40,195.20 189.60,195.20"/>
        <lane id="n0_1_to_n1_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="10.40,198.40 189.60,198.40"/>
    </edge>
    <edge id="n0_2_to_n0_1" from="n0_2" to="n0_1" priority="2" type="urban2">
        <lane id="n0_2_to_n0_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="-4.80,389.60 -4.80,210.40"/>
        <lane id="n0_2_to_n0_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="-1.60,389.60 -1.60,210.40"/>
    </edge>
    <edge id="n0_2_to_n0_3" from="n0_2" to="n0_3" priority="2" type="urban2">
        <lane id="n0_2_to_n0_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="4.80,410.40 4.80,589.60"/>
        <lane id="n0_2_to_n0_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="1.60,410.40 1.60,589.60"/>
    </edge>
    <edge id="n0_2_to_n1_2" from="n0_2" to="n1_2" priority="2" type="urban2">
        <lane id="n0_2_to_n1_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="10.40,395.20 189.60,395.20"/>
        <lane id="n0_2_to_n1_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="10.40,398.40 189.60,398.40"/>
    </edge>
    <edge id="n0_3_to_n0_2" from="n0_3" to="n0_2" priority="2" type="urban2">
        <lane id="n0_3_to_n0_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="-4.80,589.60 -4.80,410.40"/>
        <lane id="n0_3_to_n0_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="-1.60,589.60 -1.60,410.40"/>
    </edge>
    <edge id="n0_3_to_n0_4" from="n0_3" to="n0_4" priority="2" type="urban2">
        <lane id="n0_3_to_n0_4_0" index="0" speed="13.89" length="183.20" width="3.20" shape="4.80,610.40 4.80,793.60"/>
        <lane id="n0_3_to_n0_4_1" index="1" speed="13.89" length="183.20" width="3.20" shape="1.60,610.40 1.60,793.60"/>
    </edge>
    <edge id="n0_3_to_n1_3" from="n0_3" to="n1_3" priority="2" type="urban2">
        <lane id="n0_3_to_n1_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="10.40,595.20 189.60,595.20"/>
        <lane id="n0_3_to_n1_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="10.40,598.40 189.60,598.40"/>
    </edge>
    <edge id="n0_4_to_n0_3" from="n0_4" to="n0_3" priority="2" type="urban2">
        <lane id="n0_4_to_n0_3_0" index="0" speed="13.89" length="183.20" width="3.20" shape="-4.80,793.60 -4.80,610.40"/>
        <lane id="n0_4_to_n0_3_1" index="1" speed="13.89" length="183.20" width="3.20" shape="-1.60,793.60 -1.60,610.40"/>
    </edge>
    <edge id="n0_4_to_n1_4" from="n0_4" to="n1_4" priority="2" type="urban2">
        <lane id="n0_4_to_n1_4_0" index="0" speed="13.89" length="183.20" width="3.20" shape="6.40,795.20 189.60,795.20"/>
        <lane id="n0_4_to_n1_4_1" index="1" speed="13.89" length="183.20" width="3.20" shape="6.40,798.40 189.60,798.40"/>
    </edge>
    <edge id="n1_0_to_n0_0" from="n1_0" to="n0_0" priority="2" type="urban2">
        <lane id="n1_0_to_n0_0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="189.60,4.80 6.40,4.80"/>
        <lane id="n1_0_to_n0_0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="189.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="n1_0_to_n1_1" from="n1_0" to="n1_1" priority="2" type="urban2">
        <lane id="n1_0_to_n1_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,10.40 204.80,189.60"/>
        <lane id="n1_0_to_n1_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,10.40 201.60,189.60"/>
    </edge>
    <edge id="n1_0_to_n2_0" from="n1_0" to="n2_0" priority="2" type="urban2">
        <lane id="n1_0_to_n2_0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,-4.80 389.60,-4.80"/>
        <lane id="n1_0_to_n2_0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,-1.60 389.60,-1.60"/>
    </edge>
    <edge id="n1_1_to_n0_1" from="n1_1" to="n0_1" priority="2" type="urban2">
        <lane id="n1_1_to_n0_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="189.60,204.80 10.40,204.80"/>
        <lane id="n1_1_to_n0_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="189.60,201.60 10.40,201.60"/>
    </edge>
    <edge id="n1_1_to_n1_0" from="n1_1" to="n1_0" priority="2" type="urban2">
        <lane id="n1_1_to_n1_0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,189.60 195.20,10.40"/>
        <lane id="n1_1_to_n1_0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,189.60 198.40,10.40"/>
    </edge>
    <edge id="n1_1_to_n1_2" from="n1_1" to="n1_2" priority="2" type="urban2">
        <lane id="n1_1_to_n1_2_0" index="0" speed="13.89" length="172.80" width="3.20" shape="204.80,210.40 204.80,383.20"/>
        <lane id="n1_1_to_n1_2_1" index="1" speed="13.89" length="172.80" width="3.20" shape="201.60,210.40 201.60,383.20"/>
    </edge>
    <edge id="n1_1_to_n2_1" from="n1_1" to="n2_1" priority="2" type="urban2">
        <lane id="n1_1_to_n2_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,195.20 389.60,195.20"/>
        <lane id="n1_1_to_n2_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,198.40 389.60,198.40"/>
    </edge>
    <edge id="n1_2_to_n0_2" from="n1_2" to="n0_2" priority="2" type="urban2">
        <lane id="n1_2_to_n0_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="189.60,404.80 10.40,404.80"/>
        <lane id="n1_2_to_n0_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="189.60,401.60 10.40,401.60"/>
    </edge>
    <edge id="n1_2_to_n1_1" from="n1_2" to="n1_1" priority="2" type="urban2">
        <lane id="n1_2_to_n1_1_0" index="0" speed="13.89" length="172.80" width="3.20" shape="195.20,383.20 195.20,210.40"/>
        <lane id="n1_2_to_n1_1_1" index="1" speed="13.89" length="172.80" width="3.20" shape="198.40,383.20 198.40,210.40"/>
    </edge>
    <edge id="n1_2_to_n1_3" from="n1_2" to="n1_3" priority="2" type="urban2">
        <lane id="n1_2_to_n1_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,410.40 204.80,589.60"/>
        <lane id="n1_2_to_n1_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,410.40 201.60,589.60"/>
    </edge>
    <edge id="n1_2_to_n2_2" from="n1_2" to="n2_2" priority="2" type="urban4">
        <lane id="n1_2_to_n2_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,388.80 389.60,388.80"/>
        <lane id="n1_2_to_n2_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,392.00 389.60,392.00"/>
        <lane id="n1_2_to_n2_2_2" index="2" speed="13.89" length="179.20" width="3.20" shape="210.40,395.20 389.60,395.20"/>
        <lane id="n1_2_to_n2_2_3" index="3" speed="13.89" length="179.20" width="3.20" shape="210.40,398.40 389.60,398.40"/>
    </edge>
    <edge id="n1_3_to_n0_3" from="n1_3" to="n0_3" priority="2" type="urban2">
        <lane id="n1_3_to_n0_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="189.60,604.80 10.40,604.80"/>
        <lane id="n1_3_to_n0_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="189.60,601.60 10.40,601.60"/>
    </edge>
    <edge id="n1_3_to_n1_2" from="n1_3" to="n1_2" priority="2" type="urban2">
        <lane id="n1_3_to_n1_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,589.60 195.20,410.40"/>
        <lane id="n1_3_to_n1_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,589.60 198.40,410.40"/>
    </edge>
    <edge id="n1_3_to_n1_4" from="n1_3" to="n1_4" priority="2" type="urban2">
        <lane id="n1_3_to_n1_4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="204.80,610.40 204.80,789.60"/>
        <lane id="n1_3_to_n1_4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="201.60,610.40 201.60,789.60"/>
    </edge>
    <edge id="n1_3_to_n2_3" from="n1_3" to="n2_3" priority="2" type="urban2">
        <lane id="n1_3_to_n2_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,595.20 389.60,595.20"/>
        <lane id="n1_3_to_n2_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,598.40 389.60,598.40"/>
    </edge>
    <edge id="n1_4_to_n0_4" from="n1_4" to="n0_4" priority="2" type="urban2">
        <lane id="n1_4_to_n0_4_0" index="0" speed="13.89" length="183.20" width="3.20" shape="189.60,804.80 6.40,804.80"/>
        <lane id="n1_4_to_n0_4_1" index="1" speed="13.89" length="183.20" width="3.20" shape="189.60,801.60 6.40,801.60"/>
    </edge>
    <edge id="n1_4_to_n1_3" from="n1_4" to="n1_3" priority="2" type="urban2">
        <lane id="n1_4_to_n1_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="195.20,789.60 195.20,610.40"/>
        <lane id="n1_4_to_n1_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="198.40,789.60 198.40,610.40"/>
    </edge>
    <edge id="n1_4_to_n2_4" from="n1_4" to="n2_4" priority="2" type="urban2">
        <lane id="n1_4_to_n2_4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="210.40,795.20 389.60,795.20"/>
        <lane id="n1_4_to_n2_4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="210.40,798.40 389.60,798.40"/>
    </edge>
    <edge id="n2_0_to_n1_0" from="n2_0" to="n1_0" priority="2" type="urban2">
        <lane id="n2_0_to_n1_0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,4.80 210.40,4.80"/>
        <lane id="n2_0_to_n1_0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,1.60 210.40,1.60"/>
    </edge>
    <edge id="n2_0_to_n2_1" from="n2_0" to="n2_1" priority="2" type="urban2">
        <lane id="n2_0_to_n2_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,10.40 404.80,189.60"/>
        <lane id="n2_0_to_n2_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,10.40 401.60,189.60"/>
    </edge>
    <edge id="n2_0_to_n3_0" from="n2_0" to="n3_0" priority="2" type="urban2">
        <lane id="n2_0_to_n3_0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,-4.80 589.60,-4.80"/>
        <lane id="n2_0_to_n3_0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,-1.60 589.60,-1.60"/>
    </edge>
    <edge id="n2_1_to_n1_1" from="n2_1" to="n1_1" priority="2" type="urban2">
        <lane id="n2_1_to_n1_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,204.80 210.40,204.80"/>
        <lane id="n2_1_to_n1_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,201.60 210.40,201.60"/>
    </edge>
    <edge id="n2_1_to_n2_0" from="n2_1" to="n2_0" priority="2" type="urban2">
        <lane id="n2_1_to_n2_0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,189.60 395.20,10.40"/>
        <lane id="n2_1_to_n2_0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,189.60 398.40,10.40"/>
    </edge>
    <edge id="n2_1_to_n2_2" from="n2_1" to="n2_2" priority="2" type="urban2">
        <lane id="n2_1_to_n2_2_0" index="0" speed="13.89" length="172.80" width="3.20" shape="404.80,210.40 404.80,383.20"/>
        <lane id="n2_1_to_n2_2_1" index="1" speed="13.89" length="172.80" width="3.20" shape="401.60,210.40 401.60,383.20"/>
    </edge>
    <edge id="n2_1_to_n3_1" from="n2_1" to="n3_1" priority="2" type="urban2">
        <lane id="n2_1_to_n3_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,195.20 589.60,195.20"/>
        <lane id="n2_1_to_n3_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,198.40 589.60,198.40"/>
    </edge>
    <edge id="n2_2_to_n1_2" from="n2_2" to="n1_2" priority="2" type="urban2">
        <lane id="n2_2_to_n1_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,404.80 210.40,404.80"/>
        <lane id="n2_2_to_n1_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,401.60 210.40,401.60"/>
    </edge>
    <edge id="n2_2_to_n2_1" from="n2_2" to="n2_1" priority="2" type="urban2">
        <lane id="n2_2_to_n2_1_0" index="0" speed="13.89" length="172.80" width="3.20" shape="395.20,383.20 395.20,210.40"/>
        <lane id="n2_2_to_n2_1_1" index="1" speed="13.89" length="172.80" width="3.20" shape="398.40,383.20 398.40,210.40"/>
    </edge>
    <edge id="n2_2_to_n2_3" from="n2_2" to="n2_3" priority="2" type="urban2">
        <lane id="n2_2_to_n2_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,410.40 404.80,589.60"/>
        <lane id="n2_2_to_n2_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,410.40 401.60,589.60"/>
    </edge>
    <edge id="n2_2_to_n3_2" from="n2_2" to="n3_2" priority="2" type="urban2">
        <lane id="n2_2_to_n3_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,395.20 589.60,395.20"/>
        <lane id="n2_2_to_n3_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,398.40 589.60,398.40"/>
    </edge>
    <edge id="n2_3_to_n1_3" from="n2_3" to="n1_3" priority="2" type="urban2">
        <lane id="n2_3_to_n1_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,604.80 210.40,604.80"/>
        <lane id="n2_3_to_n1_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,601.60 210.40,601.60"/>
    </edge>
    <edge id="n2_3_to_n2_2" from="n2_3" to="n2_2" priority="2" type="urban2">
        <lane id="n2_3_to_n2_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,589.60 395.20,410.40"/>
        <lane id="n2_3_to_n2_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,589.60 398.40,410.40"/>
    </edge>
    <edge id="n2_3_to_n2_4" from="n2_3" to="n2_4" priority="2" type="urban2">
        <lane id="n2_3_to_n2_4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="404.80,610.40 404.80,789.60"/>
        <lane id="n2_3_to_n2_4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="401.60,610.40 401.60,789.60"/>
    </edge>
    <edge id="n2_3_to_n3_3" from="n2_3" to="n3_3" priority="2" type="urban2">
        <lane id="n2_3_to_n3_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,595.20 589.60,595.20"/>
        <lane id="n2_3_to_n3_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,598.40 589.60,598.40"/>
    </edge>
    <edge id="n2_4_to_n1_4" from="n2_4" to="n1_4" priority="2" type="urban2">
        <lane id="n2_4_to_n1_4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="389.60,804.80 210.40,804.80"/>
        <lane id="n2_4_to_n1_4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="389.60,801.60 210.40,801.60"/>
    </edge>
    <edge id="n2_4_to_n2_3" from="n2_4" to="n2_3" priority="2" type="urban2">
        <lane id="n2_4_to_n2_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="395.20,789.60 395.20,610.40"/>
        <lane id="n2_4_to_n2_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="398.40,789.60 398.40,610.40"/>
    </edge>
    <edge id="n2_4_to_n3_4" from="n2_4" to="n3_4" priority="2" type="urban2">
        <lane id="n2_4_to_n3_4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="410.40,795.20 589.60,795.20"/>
        <lane id="n2_4_to_n3_4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="410.40,798.40 589.60,798.40"/>
    </edge>
    <edge id="n3_0_to_n2_0" from="n3_0" to="n2_0" priority="2" type="urban2">
        <lane id="n3_0_to_n2_0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,4.80 410.40,4.80"/>
        <lane id="n3_0_to_n2_0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,1.60 410.40,1.60"/>
    </edge>
    <edge id="n3_0_to_n3_1" from="n3_0" to="n3_1" priority="2" type="urban2">
        <lane id="n3_0_to_n3_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,10.40 604.80,189.60"/>
        <lane id="n3_0_to_n3_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,10.40 601.60,189.60"/>
    </edge>
    <edge id="n3_0_to_n4_0" from="n3_0" to="n4_0" priority="2" type="urban2">
        <lane id="n3_0_to_n4_0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="610.40,-4.80 793.60,-4.80"/>
        <lane id="n3_0_to_n4_0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="610.40,-1.60 793.60,-1.60"/>
    </edge>
    <edge id="n3_1_to_n2_1" from="n3_1" to="n2_1" priority="2" type="urban2">
        <lane id="n3_1_to_n2_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,204.80 410.40,204.80"/>
        <lane id="n3_1_to_n2_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,201.60 410.40,201.60"/>
    </edge>
    <edge id="n3_1_to_n3_0" from="n3_1" to="n3_0" priority="2" type="urban2">
        <lane id="n3_1_to_n3_0_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,189.60 595.20,10.40"/>
        <lane id="n3_1_to_n3_0_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,189.60 598.40,10.40"/>
    </edge>
    <edge id="n3_1_to_n3_2" from="n3_1" to="n3_2" priority="2" type="urban2">
        <lane id="n3_1_to_n3_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,210.40 604.80,389.60"/>
        <lane id="n3_1_to_n3_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,210.40 601.60,389.60"/>
    </edge>
    <edge id="n3_1_to_n4_1" from="n3_1" to="n4_1" priority="2" type="urban2">
        <lane id="n3_1_to_n4_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,195.20 789.60,195.20"/>
        <lane id="n3_1_to_n4_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,198.40 789.60,198.40"/>
    </edge>
    <edge id="n3_2_to_n2_2" from="n3_2" to="n2_2" priority="2" type="urban2">
        <lane id="n3_2_to_n2_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,404.80 410.40,404.80"/>
        <lane id="n3_2_to_n2_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,401.60 410.40,401.60"/>
    </edge>
    <edge id="n3_2_to_n3_1" from="n3_2" to="n3_1" priority="2" type="urban2">
        <lane id="n3_2_to_n3_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,389.60 595.20,210.40"/>
        <lane id="n3_2_to_n3_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,389.60 598.40,210.40"/>
    </edge>
    <edge id="n3_2_to_n3_3" from="n3_2" to="n3_3" priority="2" type="urban2">
        <lane id="n3_2_to_n3_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,410.40 604.80,589.60"/>
        <lane id="n3_2_to_n3_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,410.40 601.60,589.60"/>
    </edge>
    <edge id="n3_2_to_n4_2" from="n3_2" to="n4_2" priority="2" type="urban2">
        <lane id="n3_2_to_n4_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,395.20 789.60,395.20"/>
        <lane id="n3_2_to_n4_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,398.40 789.60,398.40"/>
    </edge>
    <edge id="n3_3_to_n2_3" from="n3_3" to="n2_3" priority="2" type="urban2">
        <lane id="n3_3_to_n2_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,604.80 410.40,604.80"/>
        <lane id="n3_3_to_n2_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,601.60 410.40,601.60"/>
    </edge>
    <edge id="n3_3_to_n3_2" from="n3_3" to="n3_2" priority="2" type="urban2">
        <lane id="n3_3_to_n3_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,589.60 595.20,410.40"/>
        <lane id="n3_3_to_n3_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,589.60 598.40,410.40"/>
    </edge>
    <edge id="n3_3_to_n3_4" from="n3_3" to="n3_4" priority="2" type="urban2">
        <lane id="n3_3_to_n3_4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="604.80,610.40 604.80,789.60"/>
        <lane id="n3_3_to_n3_4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="601.60,610.40 601.60,789.60"/>
    </edge>
    <edge id="n3_3_to_n4_3" from="n3_3" to="n4_3" priority="2" type="urban2">
        <lane id="n3_3_to_n4_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="610.40,595.20 789.60,595.20"/>
        <lane id="n3_3_to_n4_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="610.40,598.40 789.60,598.40"/>
    </edge>
    <edge id="n3_4_to_n2_4" from="n3_4" to="n2_4" priority="2" type="urban2">
        <lane id="n3_4_to_n2_4_0" index="0" speed="13.89" length="179.20" width="3.20" shape="589.60,804.80 410.40,804.80"/>
        <lane id="n3_4_to_n2_4_1" index="1" speed="13.89" length="179.20" width="3.20" shape="589.60,801.60 410.40,801.60"/>
    </edge>
    <edge id="n3_4_to_n3_3" from="n3_4" to="n3_3" priority="2" type="urban2">
        <lane id="n3_4_to_n3_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="595.20,789.60 595.20,610.40"/>
        <lane id="n3_4_to_n3_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="598.40,789.60 598.40,610.40"/>
    </edge>
    <edge id="n3_4_to_n4_4" from="n3_4" to="n4_4" priority="2" type="urban2">
        <lane id="n3_4_to_n4_4_0" index="0" speed="13.89" length="183.20" width="3.20" shape="610.40,795.20 793.60,795.20"/>
        <lane id="n3_4_to_n4_4_1" index="1" speed="13.89" length="183.20" width="3.20" shape="610.40,798.40 793.60,798.40"/>
    </edge>
    <edge id="n4_0_to_n3_0" from="n4_0" to="n3_0" priority="2" type="urban2">
        <lane id="n4_0_to_n3_0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="793.60,4.80 610.40,4.80"/>
        <lane id="n4_0_to_n3_0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="793.60,1.60 610.40,1.60"/>
    </edge>
    <edge id="n4_0_to_n4_1" from="n4_0" to="n4_1" priority="2" type="urban2">
        <lane id="n4_0_to_n4_1_0" index="0" speed="13.89" length="183.20" width="3.20" shape="804.80,6.40 804.80,189.60"/>
        <lane id="n4_0_to_n4_1_1" index="1" speed="13.89" length="183.20" width="3.20" shape="801.60,6.40 801.60,189.60"/>
    </edge>
    <edge id="n4_1_to_n3_1" from="n4_1" to="n3_1" priority="2" type="urban2">
        <lane id="n4_1_to_n3_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,204.80 610.40,204.80"/>
        <lane id="n4_1_to_n3_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,201.60 610.40,201.60"/>
    </edge>
    <edge id="n4_1_to_n4_0" from="n4_1" to="n4_0" priority="2" type="urban2">
        <lane id="n4_1_to_n4_0_0" index="0" speed="13.89" length="183.20" width="3.20" shape="795.20,189.60 795.20,6.40"/>
        <lane id="n4_1_to_n4_0_1" index="1" speed="13.89" length="183.20" width="3.20" shape="798.40,189.60 798.40,6.40"/>
    </edge>
    <edge id="n4_1_to_n4_2" from="n4_1" to="n4_2" priority="2" type="urban2">
        <lane id="n4_1_to_n4_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="804.80,210.40 804.80,389.60"/>
        <lane id="n4_1_to_n4_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="801.60,210.40 801.60,389.60"/>
    </edge>
    <edge id="n4_2_to_n3_2" from="n4_2" to="n3_2" priority="2" type="urban2">
        <lane id="n4_2_to_n3_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,404.80 610.40,404.80"/>
        <lane id="n4_2_to_n3_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,401.60 610.40,401.60"/>
    </edge>
    <edge id="n4_2_to_n4_1" from="n4_2" to="n4_1" priority="2" type="urban2">
        <lane id="n4_2_to_n4_1_0" index="0" speed="13.89" length="179.20" width="3.20" shape="795.20,389.60 795.20,210.40"/>
        <lane id="n4_2_to_n4_1_1" index="1" speed="13.89" length="179.20" width="3.20" shape="798.40,389.60 798.40,210.40"/>
    </edge>
    <edge id="n4_2_to_n4_3" from="n4_2" to="n4_3" priority="2" type="urban2">
        <lane id="n4_2_to_n4_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="804.80,410.40 804.80,589.60"/>
        <lane id="n4_2_to_n4_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="801.60,410.40 801.60,589.60"/>
    </edge>
    <edge id="n4_3_to_n3_3" from="n4_3" to="n3_3" priority="2" type="urban2">
        <lane id="n4_3_to_n3_3_0" index="0" speed="13.89" length="179.20" width="3.20" shape="789.60,604.80 610.40,604.80"/>
        <lane id="n4_3_to_n3_3_1" index="1" speed="13.89" length="179.20" width="3.20" shape="789.60,601.60 610.40,601.60"/>
    </edge>
    <edge id="n4_3_to_n4_2" from="n4_3" to="n4_2" priority="2" type="urban2">
        <lane id="n4_3_to_n4_2_0" index="0" speed="13.89" length="179.20" width="3.20" shape="795.20,589.60 795.20,410.40"/>
        <lane id="n4_3_to_n4_2_1" index="1" speed="13.89" length="179.20" width="3.20" shape="798.40,589.60 798.40,410.40"/>
    </edge>
    <edge id="n4_3_to_n4_4" from="n4_3" to="n4_4" priority="2" type="urban2">
        <lane id="n4_3_to_n4_4_0" index="0" speed="13.89" length="183.20" width="3.20" shape="804.80,610.40 804.80,793.60"/>
        <lane id="n4_3_to_n4_4_1" index="1" speed="13.89" length="183.20" width="3.20" shape="801.60,610.40 801.60,793.60"/>
    </edge>
    <edge id="n4_4_to_n3_4" from="n4_4" to="n3_4" priority="2" type="urban2">
        <lane id="n4_4_to_n3_4_0" index="0" speed="13.89" length="183.20" width="3.20" shape="793.60,804.80 610.40,804.80"/>
        <lane id="n4_4_to_n3_4_1" index="1" speed="13.89" length="183.20" width="3.20" shape="793.60,801.60 610.40,801.60"/>
    </edge>
    <edge id="n4_4_to_n4_3" from="n4_4" to="n4_3" priority="2" type="urban2">
        <lane id="n4_4_to_n4_3_0" index="0" speed="13.89" length="183.20" width="3.20" shape="795.20,793.60 795.20,610.40"/>
        <lane id="n4_4_to_n4_3_1" index="1" speed="13.89" length="183.20" width="3.20" shape="798.40,793.60 798.40,610.40"/>
    </edge>

    <tlLogic id="n1_1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="n1_2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyyy"/>
    </tlLogic>
    <tlLogic id="n1_3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="n2_1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="n2_2" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
        <phase duration="37" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="n2_3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="n3_1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="n3_2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="n3_3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="n0_0" type="priority" x="0.00" y="0.00" incLanes="n0_1_to_n0_0_0 n0_1_to_n0_0_1 n1_0_to_n0_0_0 n1_0_to_n0_0_1" intLanes=":n0_0_0_0 :n0_0_0_1 :n0_0_2_0 :n0_0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n0_1" type="priority" x="0.00" y="200.00" incLanes="n0_2_to_n0_1_0 n0_2_to_n0_1_1 n1_1_to_n0_1_0 n1_1_to_n0_1_1 n0_0_to_n0_1_0 n0_0_to_n0_1_1" intLanes=":n0_1_0_0 :n0_1_0_1 :n0_1_8_0 :n0_1_3_0 :n0_1_4_0 :n0_1_5_0 :n0_1_6_0 :n0_1_6_1" shape="-6.40,210.40 6.40,210.40 6.84,208.18 7.40,207.40 8.18,206.84 9.18,206.51 10.40,206.40 10.40,193.60 8.18,193.16 7.40,192.60 6.84,191.82 6.51,190.82 6.40,189.60 -6.40,189.60">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="n0_2" type="priority" x="0.00" y="400.00" incLanes="n0_3_to_n0_2_0 n0_3_to_n0_2_1 n1_2_to_n0_2_0 n1_2_to_n0_2_1 n0_1_to_n0_2_0 n0_1_to_n0_2_1" intLanes=":n0_2_0_0 :n0_2_0_1 :n0_2_8_0 :n0_2_3_0 :n0_2_4_0 :n0_2_5_0 :n0_2_6_0 :n0_2_6_1" shape="-6.40,410.40 6.40,410.40 6.84,408.18 7.40,407.40 8.18,406.84 9.18,406.51 10.40,406.40 10.40,393.60 8.18,393.16 7.40,392.60 6.84,391.82 6.51,390.82 6.40,389.60 -6.40,389.60">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="n0_3" type="priority" x="0.00" y="600.00" incLanes="n0_4_to_n0_3_0 n0_4_to_n0_3_1 n1_3_to_n0_3_0 n1_3_to_n0_3_1 n0_2_to_n0_3_0 n0_2_to_n0_3_1" intLanes=":n0_3_0_0 :n0_3_0_1 :n0_3_8_0 :n0_3_3_0 :n0_3_4_0 :n0_3_5_0 :n0_3_6_0 :n0_3_6_1" shape="-6.40,610.40 6.40,610.40 6.84,608.18 7.40,607.40 8.18,606.84 9.18,606.51 10.40,606.40 10.40,593.60 8.18,593.16 7.40,592.60 6.84,591.82 6.51,590.82 6.40,589.60 -6.40,589.60">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="n0_4" type="priority" x="0.00" y="800.00" incLanes="n1_4_to_n0_4_0 n1_4_to_n0_4_1 n0_3_to_n0_4_0 n0_3_to_n0_4_1" intLanes=":n0_4_0_0 :n0_4_0_1 :n0_4_2_0 :n0_4_2_1" shape="6.40,806.40 6.40,793.60 -6.40,793.60 -6.04,797.51 -4.98,800.71 -3.20,803.20 -0.71,804.98 2.49,806.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n1_0" type="priority" x="200.00" y="0.00" incLanes="n1_1_to_n1_0_0 n1_1_to_n1_0_1 n2_0_to_n1_0_0 n2_0_to_n1_0_1 n0_0_to_n1_0_0 n0_0_to_n1_0_1" intLanes=":n1_0_0_0 :n1_0_1_0 :n1_0_2_0 :n1_0_3_0 :n1_0_3_1 :n1_0_5_0 :n1_0_5_1 :n1_0_8_0" shape="193.60,10.40 206.40,10.40 206.84,8.18 207.40,7.40 208.18,6.84 209.18,6.51 210.40,6.40 210.40,-6.40 189.60,-6.40 189.60,6.40 191.82,6.84 192.60,7.40 193.16,8.18 193.49,9.18">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="n1_1" type="traffic_light" x="200.00" y="200.00" incLanes="n1_2_to_n1_1_0 n1_2_to_n1_1_1 n2_1_to_n1_1_0 n2_1_to_n1_1_1 n1_0_to_n1_1_0 n1_0_to_n1_1_1 n0_1_to_n1_1_0 n0_1_to_n1_1_1" intLanes=":n1_1_0_0 :n1_1_1_0 :n1_1_1_1 :n1_1_16_0 :n1_1_4_0 :n1_1_5_0 :n1_1_5_1 :n1_1_17_0 :n1_1_8_0 :n1_1_9_0 :n1_1_9_1 :n1_1_18_0 :n1_1_12_0 :n1_1_13_0 :n1_1_13_1 :n1_1_19_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n1_2" type="traffic_light" x="200.00" y="400.00" incLanes="n1_3_to_n1_2_0 n1_3_to_n1_2_1 n2_2_to_n1_2_0 n2_2_to_n1_2_1 n1_1_to_n1_2_0 n1_1_to_n1_2_1 n0_2_to_n1_2_0 n0_2_to_n1_2_1" intLanes=":n1_2_0_0 :n1_2_1_0 :n1_2_1_1 :n1_2_18_0 :n1_2_4_0 :n1_2_5_0 :n1_2_5_1 :n1_2_19_0 :n1_2_8_0 :n1_2_9_0 :n1_2_9_1 :n1_2_20_0 :n1_2_12_0 :n1_2_13_0 :n1_2_13_1 :n1_2_13_2 :n1_2_13_3 :n1_2_21_0" shape="193.60,410.40 206.40,410.40 206.84,408.18 207.40,407.40 208.18,406.84 209.18,406.51 210.40,406.40 210.40,387.20 208.18,386.76 207.40,386.20 206.84,385.42 206.51,384.42 206.40,383.20 193.60,383.20 193.49,386.38 193.16,388.98 192.60,391.00 191.82,392.44 190.82,393.31 189.60,393.60 189.60,406.40 191.82,406.84 192.60,407.40 193.16,408.18 193.49,409.18">
        <request index="0"  response="000000000000000000" foes="000000000001100000" cont="0"/>
        <request index="1"  response="100000000000000000" foes="111111100011100000" cont="0"/>
        <request index="2"  response="100000000010000000" foes="111111100011100000" cont="0"/>
        <request index="3"  response="100000011010000000" foes="111110011011100000" cont="1"/>
        <request index="4"  response="000000011000000000" foes="000000011000000000" cont="0"/>
        <request index="5"  response="000000111000001111" foes="100000111000001111" cont="0"/>
        <request index="6"  response="000000111000001111" foes="100000111000001111" cont="0"/>
        <request index="7"  response="011110111000001110" foes="011110111000001110" cont="1"/>
        <request index="8"  response="000000000000000000" foes="011110000000000000" cont="0"/>
        <request index="9"  response="000000000010000000" foes="111110000011111000" cont="0"/>
        <request index="10" response="100000000010000000" foes="111110000011111000" cont="0"/>
        <request index="11" response="100000000010000110" foes="111110000011100110" cont="1"/>
        <request index="12" response="000000000000000110" foes="000000000000000110" cont="0"/>
        <request index="13" response="000000111100001110" foes="000000111110001110" cont="0"/>
        <request index="14" response="000000111100001110" foes="000000111110001110" cont="0"/>
        <request index="15" response="000000111100001110" foes="000000111110001110" cont="0"/>
        <request index="16" response="000000111100001110" foes="000000111110001110" cont="0"/>
        <request index="17" response="000000111001101110" foes="000000111001101110" cont="1"/>
    </junction>
    <junction id="n1_3" type="traffic_light" x="200.00" y="600.00" incLanes="n1_4_to_n1_3_0 n1_4_to_n1_3_1 n2_3_to_n1_3_0 n2_3_to_n1_3_1 n1_2_to_n1_3_0 n1_2_to_n1_3_1 n0_3_to_n1_3_0 n0_3_to_n1_3_1" intLanes=":n1_3_0_0 :n1_3_1_0 :n1_3_1_1 :n1_3_16_0 :n1_3_4_0 :n1_3_5_0 :n1_3_5_1 :n1_3_17_0 :n1_3_8_0 :n1_3_9_0 :n1_3_9_1 :n1_3_18_0 :n1_3_12_0 :n1_3_13_0 :n1_3_13_1 :n1_3_19_0" shape="193.60,610.40 206.40,610.40 206.84,608.18 207.40,607.40 208.18,606.84 209.18,606.51 210.40,606.40 210.40,593.60 208.18,593.16 207.40,592.60 206.84,591.82 206.51,590.82 206.40,589.60 193.60,589.60 193.16,591.82 192.60,592.60 191.82,593.16 190.82,593.49 189.60,593.60 189.60,606.40 191.82,606.84 192.60,607.40 193.16,608.18 193.49,609.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n1_4" type="priority" x="200.00" y="800.00" incLanes="n2_4_to_n1_4_0 n2_4_to_n1_4_1 n1_3_to_n1_4_0 n1_3_to_n1_4_1 n0_4_to_n1_4_0 n0_4_to_n1_4_1" intLanes=":n1_4_0_0 :n1_4_0_1 :n1_4_8_0 :n1_4_3_0 :n1_4_4_0 :n1_4_5_0 :n1_4_6_0 :n1_4_6_1" shape="210.40,806.40 210.40,793.60 208.18,793.16 207.40,792.60 206.84,791.82 206.51,790.82 206.40,789.60 193.60,789.60 193.16,791.82 192.60,792.60 191.82,793.16 190.82,793.49 189.60,793.60 189.60,806.40">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="n2_0" type="priority" x="400.00" y="0.00" incLanes="n2_1_to_n2_0_0 n2_1_to_n2_0_1 n3_0_to_n2_0_0 n3_0_to_n2_0_1 n1_0_to_n2_0_0 n1_0_to_n2_0_1" intLanes=":n2_0_0_0 :n2_0_1_0 :n2_0_2_0 :n2_0_3_0 :n2_0_3_1 :n2_0_5_0 :n2_0_5_1 :n2_0_8_0" shape="393.60,10.40 406.40,10.40 406.84,8.18 407.40,7.40 408.18,6.84 409.18,6.51 410.40,6.40 410.40,-6.40 389.60,-6.40 389.60,6.40 391.82,6.84 392.60,7.40 393.16,8.18 393.49,9.18">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="n2_1" type="traffic_light" x="400.00" y="200.00" incLanes="n2_2_to_n2_1_0 n2_2_to_n2_1_1 n3_1_to_n2_1_0 n3_1_to_n2_1_1 n2_0_to_n2_1_0 n2_0_to_n2_1_1 n1_1_to_n2_1_0 n1_1_to_n2_1_1" intLanes=":n2_1_0_0 :n2_1_1_0 :n2_1_1_1 :n2_1_16_0 :n2_1_4_0 :n2_1_5_0 :n2_1_5_1 :n2_1_17_0 :n2_1_8_0 :n2_1_9_0 :n2_1_9_1 :n2_1_18_0 :n2_1_12_0 :n2_1_13_0 :n2_1_13_1 :n2_1_19_0" shape="393.60,210.40 406.40,210.40 406.84,208.18 407.40,207.40 408.18,206.84 409.18,206.51 410.40,206.40 410.40,193.60 408.18,193.16 407.40,192.60 406.84,191.82 406.51,190.82 406.40,189.60 393.60,189.60 393.16,191.82 392.60,192.60 391.82,193.16 390.82,193.49 389.60,193.60 389.60,206.40 391.82,206.84 392.60,207.40 393.16,208.18 393.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n2_2" type="traffic_light" x="400.00" y="400.00" incLanes="n2_3_to_n2_2_0 n2_3_to_n2_2_1 n3_2_to_n2_2_0 n3_2_to_n2_2_1 n2_1_to_n2_2_0 n2_1_to_n2_2_1 n1_2_to_n2_2_0 n1_2_to_n2_2_1 n1_2_to_n2_2_2 n1_2_to_n2_2_3" intLanes=":n2_2_0_0 :n2_2_1_0 :n2_2_1_1 :n2_2_16_0 :n2_2_4_0 :n2_2_5_0 :n2_2_5_1 :n2_2_17_0 :n2_2_8_0 :n2_2_9_0 :n2_2_9_1 :n2_2_18_0 :n2_2_12_0 :n2_2_13_0 :n2_2_13_1 :n2_2_19_0" shape="393.60,410.40 406.40,410.40 406.84,408.18 407.40,407.40 408.18,406.84 409.18,406.51 410.40,406.40 410.40,393.60 408.18,392.44 407.40,391.00 406.84,388.98 406.51,386.38 406.40,383.20 393.60,383.20 393.16,385.42 392.60,386.20 391.82,386.76 390.82,387.09 389.60,387.20 389.60,406.40 391.82,406.84 392.60,407.40 393.16,408.18 393.49,409.18">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n2_3" type="traffic_light" x="400.00" y="600.00" incLanes="n2_4_to_n2_3_0 n2_4_to_n2_3_1 n3_3_to_n2_3_0 n3_3_to_n2_3_1 n2_2_to_n2_3_0 n2_2_to_n2_3_1 n1_3_to_n2_3_0 n1_3_to_n2_3_1" intLanes=":n2_3_0_0 :n2_3_1_0 :n2_3_1_1 :n2_3_16_0 :n2_3_4_0 :n2_3_5_0 :n2_3_5_1 :n2_3_17_0 :n2_3_8_0 :n2_3_9_0 :n2_3_9_1 :n2_3_18_0 :n2_3_12_0 :n2_3_13_0 :n2_3_13_1 :n2_3_19_0" shape="393.60,610.40 406.40,610.40 406.84,608.18 407.40,607.40 408.18,606.84 409.18,606.51 410.40,606.40 410.40,593.60 408.18,593.16 407.40,592.60 406.84,591.82 406.51,590.82 406.40,589.60 393.60,589.60 393.16,591.82 392.60,592.60 391.82,593.16 390.82,593.49 389.60,593.60 389.60,606.40 391.82,606.84 392.60,607.40 393.16,608.18 393.49,609.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n2_4" type="priority" x="400.00" y="800.00" incLanes="n3_4_to_n2_4_0 n3_4_to_n2_4_1 n2_3_to_n2_4_0 n2_3_to_n2_4_1 n1_4_to_n2_4_0 n1_4_to_n2_4_1" intLanes=":n2_4_0_0 :n2_4_0_1 :n2_4_8_0 :n2_4_3_0 :n2_4_4_0 :n2_4_5_0 :n2_4_6_0 :n2_4_6_1" shape="410.40,806.40 410.40,793.60 408.18,793.16 407.40,792.60 406.84,791.82 406.51,790.82 406.40,789.60 393.60,789.60 393.16,791.82 392.60,792.60 391.82,793.16 390.82,793.49 389.60,793.60 389.60,806.40">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="n3_0" type="priority" x="600.00" y="0.00" incLanes="n3_1_to_n3_0_0 n3_1_to_n3_0_1 n4_0_to_n3_0_0 n4_0_to_n3_0_1 n2_0_to_n3_0_0 n2_0_to_n3_0_1" intLanes=":n3_0_0_0 :n3_0_1_0 :n3_0_2_0 :n3_0_3_0 :n3_0_3_1 :n3_0_5_0 :n3_0_5_1 :n3_0_8_0" shape="593.60,10.40 606.40,10.40 606.84,8.18 607.40,7.40 608.18,6.84 609.18,6.51 610.40,6.40 610.40,-6.40 589.60,-6.40 589.60,6.40 591.82,6.84 592.60,7.40 593.16,8.18 593.49,9.18">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="n3_1" type="traffic_light" x="600.00" y="200.00" incLanes="n3_2_to_n3_1_0 n3_2_to_n3_1_1 n4_1_to_n3_1_0 n4_1_to_n3_1_1 n3_0_to_n3_1_0 n3_0_to_n3_1_1 n2_1_to_n3_1_0 n2_1_to_n3_1_1" intLanes=":n3_1_0_0 :n3_1_1_0 :n3_1_1_1 :n3_1_16_0 :n3_1_4_0 :n3_1_5_0 :n3_1_5_1 :n3_1_17_0 :n3_1_8_0 :n3_1_9_0 :n3_1_9_1 :n3_1_18_0 :n3_1_12_0 :n3_1_13_0 :n3_1_13_1 :n3_1_19_0" shape="593.60,210.40 606.40,210.40 606.84,208.18 607.40,207.40 608.18,206.84 609.18,206.51 610.40,206.40 610.40,193.60 608.18,193.16 607.40,192.60 606.84,191.82 606.51,190.82 606.40,189.60 593.60,189.60 593.16,191.82 592.60,192.60 591.82,193.16 590.82,193.49 589.60,193.60 589.60,206.40 591.82,206.84 592.60,207.40 593.16,208.18 593.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n3_2" type="traffic_light" x="600.00" y="400.00" incLanes="n3_3_to_n3_2_0 n3_3_to_n3_2_1 n4_2_to_n3_2_0 n4_2_to_n3_2_1 n3_1_to_n3_2_0 n3_1_to_n3_2_1 n2_2_to_n3_2_0 n2_2_to_n3_2_1" intLanes=":n3_2_0_0 :n3_2_1_0 :n3_2_1_1 :n3_2_16_0 :n3_2_4_0 :n3_2_5_0 :n3_2_5_1 :n3_2_17_0 :n3_2_8_0 :n3_2_9_0 :n3_2_9_1 :n3_2_18_0 :n3_2_12_0 :n3_2_13_0 :n3_2_13_1 :n3_2_19_0" shape="593.60,410.40 606.40,410.40 606.84,408.18 607.40,407.40 608.18,406.84 609.18,406.51 610.40,406.40 610.40,393.60 608.18,393.16 607.40,392.60 606.84,391.82 606.51,390.82 606.40,389.60 593.60,389.60 593.16,391.82 592.60,392.60 591.82,393.16 590.82,393.49 589.60,393.60 589.60,406.40 591.82,406.84 592.60,407.40 593.16,408.18 593.49,409.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n3_3" type="traffic_light" x="600.00" y="600.00" incLanes="n3_4_to_n3_3_0 n3_4_to_n3_3_1 n4_3_to_n3_3_0 n4_3_to_n3_3_1 n3_2_to_n3_3_0 n3_2_to_n3_3_1 n2_3_to_n3_3_0 n2_3_to_n3_3_1" intLanes=":n3_3_0_0 :n3_3_1_0 :n3_3_1_1 :n3_3_16_0 :n3_3_4_0 :n3_3_5_0 :n3_3_5_1 :n3_3_17_0 :n3_3_8_0 :n3_3_9_0 :n3_3_9_1 :n3_3_18_0 :n3_3_12_0 :n3_3_13_0 :n3_3_13_1 :n3_3_19_0" shape="593.60,610.40 606.40,610.40 606.84,608.18 607.40,607.40 608.18,606.84 609.18,606.51 610.40,606.40 610.40,593.60 608.18,593.16 607.40,592.60 606.84,591.82 606.51,590.82 606.40,589.60 593.60,589.60 593.16,591.82 592.60,592.60 591.82,593.16 590.82,593.49 589.60,593.60 589.60,606.40 591.82,606.84 592.60,607.40 593.16,608.18 593.49,609.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n3_4" type="priority" x="600.00" y="800.00" incLanes="n4_4_to_n3_4_0 n4_4_to_n3_4_1 n3_3_to_n3_4_0 n3_3_to_n3_4_1 n2_4_to_n3_4_0 n2_4_to_n3_4_1" intLanes=":n3_4_0_0 :n3_4_0_1 :n3_4_8_0 :n3_4_3_0 :n3_4_4_0 :n3_4_5_0 :n3_4_6_0 :n3_4_6_1" shape="610.40,806.40 610.40,793.60 608.18,793.16 607.40,792.60 606.84,791.82 606.51,790.82 606.40,789.60 593.60,789.60 593.16,791.82 592.60,792.60 591.82,793.16 590.82,793.49 589.60,793.60 589.60,806.40">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="n4_0" type="priority" x="800.00" y="0.00" incLanes="n4_1_to_n4_0_0 n4_1_to_n4_0_1 n3_0_to_n4_0_0 n3_0_to_n4_0_1" intLanes=":n4_0_0_0 :n4_0_0_1 :n4_0_2_0 :n4_0_2_1" shape="793.60,6.40 806.40,6.40 806.04,2.49 804.98,-0.71 803.20,-3.20 800.71,-4.98 797.51,-6.04 793.60,-6.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n4_1" type="priority" x="800.00" y="200.00" incLanes="n4_2_to_n4_1_0 n4_2_to_n4_1_1 n4_0_to_n4_1_0 n4_0_to_n4_1_1 n3_1_to_n4_1_0 n3_1_to_n4_1_1" intLanes=":n4_1_0_0 :n4_1_1_0 :n4_1_1_1 :n4_1_3_0 :n4_1_3_1 :n4_1_8_0 :n4_1_6_0 :n4_1_7_0" shape="793.60,210.40 806.40,210.40 806.40,189.60 793.60,189.60 793.16,191.82 792.60,192.60 791.82,193.16 790.82,193.49 789.60,193.60 789.60,206.40 791.82,206.84 792.60,207.40 793.16,208.18 793.49,209.18">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="n4_2" type="priority" x="800.00" y="400.00" incLanes="n4_3_to_n4_2_0 n4_3_to_n4_2_1 n4_1_to_n4_2_0 n4_1_to_n4_2_1 n3_2_to_n4_2_0 n3_2_to_n4_2_1" intLanes=":n4_2_0_0 :n4_2_1_0 :n4_2_1_1 :n4_2_3_0 :n4_2_3_1 :n4_2_8_0 :n4_2_6_0 :n4_2_7_0" shape="793.60,410.40 806.40,410.40 806.40,389.60 793.60,389.60 793.16,391.82 792.60,392.60 791.82,393.16 790.82,393.49 789.60,393.60 789.60,406.40 791.82,406.84 792.60,407.40 793.16,408.18 793.49,409.18">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="n4_3" type="priority" x="800.00" y="600.00" incLanes="n4_4_to_n4_3_0 n4_4_to_n4_3_1 n4_2_to_n4_3_0 n4_2_to_n4_3_1 n3_3_to_n4_3_0 n3_3_to_n4_3_1" intLanes=":n4_3_0_0 :n4_3_1_0 :n4_3_1_1 :n4_3_3_0 :n4_3_3_1 :n4_3_8_0 :n4_3_6_0 :n4_3_7_0" shape="793.60,610.40 806.40,610.40 806.40,589.60 793.60,589.60 793.16,591.82 792.60,592.60 791.82,593.16 790.82,593.49 789.60,593.60 789.60,606.40 791.82,606.84 792.60,607.40 793.16,608.18 793.49,609.18">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="n4_4" type="priority" x="800.00" y="800.00" incLanes="n4_3_to_n4_4_0 n4_3_to_n4_4_1 n3_4_to_n4_4_0 n3_4_to_n4_4_1" intLanes=":n4_4_0_0 :n4_4_0_1 :n4_4_2_0 :n4_4_2_1" shape="806.40,793.60 793.60,793.60 793.60,806.40 797.51,806.04 800.71,804.98 803.20,803.20 804.98,800.71 806.04,797.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":n0_1_8_0" type="internal" x="-0.89" y="205.44" incLanes=":n0_1_2_0 n0_0_to_n0_1_0 n0_0_to_n0_1_1" intLanes=":n0_1_4_0 :n0_1_6_0 :n0_1_6_1"/>
    <junction id=":n0_2_8_0" type="internal" x="-0.89" y="405.44" incLanes=":n0_2_2_0 n0_1_to_n0_2_0 n0_1_to_n0_2_1" intLanes=":n0_2_4_0 :n0_2_6_0 :n0_2_6_1"/>
    <junction id=":n0_3_8_0" type="internal" x="-0.89" y="605.44" incLanes=":n0_3_2_0 n0_2_to_n0_3_0 n0_2_to_n0_3_1" intLanes=":n0_3_4_0 :n0_3_6_0 :n0_3_6_1"/>
    <junction id=":n1_0_8_0" type="internal" x="194.56" y="-0.89" incLanes=":n1_0_7_0 n2_0_to_n1_0_0 n2_0_to_n1_0_1" intLanes=":n1_0_1_0 :n1_0_3_0 :n1_0_3_1"/>
    <junction id=":n1_1_16_0" type="internal" x="199.11" y="205.44" incLanes=":n1_1_3_0 n1_0_to_n1_1_0 n1_0_to_n1_1_1" intLanes=":n1_1_5_0 :n1_1_5_1 :n1_1_7_0 :n1_1_8_0 :n1_1_9_0 :n1_1_9_1 :n1_1_13_0 :n1_1_13_1 :n1_1_15_0"/>
    <junction id=":n1_1_17_0" type="internal" x="205.44" y="200.89" incLanes=":n1_1_7_0 n0_1_to_n1_1_0 n0_1_to_n1_1_1" intLanes=":n1_1_1_0 :n1_1_1_1 :n1_1_3_0 :n1_1_9_0 :n1_1_9_1 :n1_1_11_0 :n1_1_12_0 :n1_1_13_0 :n1_1_13_1"/>
    <junction id=":n1_1_18_0" type="internal" x="200.89" y="194.56" incLanes=":n1_1_11_0 n1_2_to_n1_1_0 n1_2_to_n1_1_1" intLanes=":n1_1_0_0 :n1_1_1_0 :n1_1_1_1 :n1_1_5_0 :n1_1_5_1 :n1_1_7_0 :n1_1_13_0 :n1_1_13_1 :n1_1_15_0"/>
    <junction id=":n1_1_19_0" type="internal" x="194.56" y="199.11" incLanes=":n1_1_15_0 n2_1_to_n1_1_0 n2_1_to_n1_1_1" intLanes=":n1_1_1_0 :n1_1_1_1 :n1_1_3_0 :n1_1_4_0 :n1_1_5_0 :n1_1_5_1 :n1_1_9_0 :n1_1_9_1 :n1_1_11_0"/>
    <junction id=":n1_2_18_0" type="internal" x="199.11" y="405.44" incLanes=":n1_2_3_0 n1_1_to_n1_2_0 n1_1_to_n1_2_1" intLanes=":n1_2_5_0 :n1_2_5_1 :n1_2_7_0 :n1_2_8_0 :n1_2_9_0 :n1_2_9_1 :n1_2_13_0 :n1_2_13_1 :n1_2_13_2 :n1_2_13_3 :n1_2_17_0"/>
    <junction id=":n1_2_19_0" type="internal" x="207.11" y="400.88" incLanes=":n1_2_7_0 n0_2_to_n1_2_0 n0_2_to_n1_2_1" intLanes=":n1_2_1_0 :n1_2_1_1 :n1_2_3_0 :n1_2_9_0 :n1_2_9_1 :n1_2_11_0 :n1_2_12_0 :n1_2_13_0 :n1_2_13_1 :n1_2_13_2 :n1_2_13_3"/>
    <junction id=":n1_2_20_0" type="internal" x="200.90" y="390.75" incLanes=":n1_2_11_0 n1_3_to_n1_2_0 n1_3_to_n1_2_1" intLanes=":n1_2_0_0 :n1_2_1_0 :n1_2_1_1 :n1_2_5_0 :n1_2_5_1 :n1_2_7_0 :n1_2_13_0 :n1_2_13_1 :n1_2_13_2 :n1_2_13_3 :n1_2_17_0"/>
    <junction id=":n1_2_21_0" type="internal" x="194.56" y="399.11" incLanes=":n1_2_17_0 n2_2_to_n1_2_0 n2_2_to_n1_2_1" intLanes=":n1_2_1_0 :n1_2_1_1 :n1_2_3_0 :n1_2_4_0 :n1_2_5_0 :n1_2_5_1 :n1_2_9_0 :n1_2_9_1 :n1_2_11_0"/>
    <junction id=":n1_3_16_0" type="internal" x="199.11" y="605.44" incLanes=":n1_3_3_0 n1_2_to_n1_3_0 n1_2_to_n1_3_1" intLanes=":n1_3_5_0 :n1_3_5_1 :n1_3_7_0 :n1_3_8_0 :n1_3_9_0 :n1_3_9_1 :n1_3_13_0 :n1_3_13_1 :n1_3_15_0"/>
    <junction id=":n1_3_17_0" type="internal" x="205.44" y="600.89" incLanes=":n1_3_7_0 n0_3_to_n1_3_0 n0_3_to_n1_3_1" intLanes=":n1_3_1_0 :n1_3_1_1 :n1_3_3_0 :n1_3_9_0 :n1_3_9_1 :n1_3_11_0 :n1_3_12_0 :n1_3_13_0 :n1_3_13_1"/>
    <junction id=":n1_3_18_0" type="internal" x="200.89" y="594.56" incLanes=":n1_3_11_0 n1_4_to_n1_3_0 n1_4_to_n1_3_1" intLanes=":n1_3_0_0 :n1_3_1_0 :n1_3_1_1 :n1_3_5_0 :n1_3_5_1 :n1_3_7_0 :n1_3_13_0 :n1_3_13_1 :n1_3_15_0"/>
    <junction id=":n1_3_19_0" type="internal" x="194.56" y="599.11" incLanes=":n1_3_15_0 n2_3_to_n1_3_0 n2_3_to_n1_3_1" intLanes=":n1_3_1_0 :n1_3_1_1 :n1_3_3_0 :n1_3_4_0 :n1_3_5_0 :n1_3_5_1 :n1_3_9_0 :n1_3_9_1 :n1_3_11_0"/>
    <junction id=":n1_4_8_0" type="internal" x="205.44" y="800.89" incLanes=":n1_4_2_0 n0_4_to_n1_4_0 n0_4_to_n1_4_1" intLanes=":n1_4_4_0 :n1_4_6_0 :n1_4_6_1"/>
    <junction id=":n2_0_8_0" type="internal" x="394.56" y="-0.89" incLanes=":n2_0_7_0 n3_0_to_n2_0_0 n3_0_to_n2_0_1" intLanes=":n2_0_1_0 :n2_0_3_0 :n2_0_3_1"/>
    <junction id=":n2_1_16_0" type="internal" x="399.11" y="205.44" incLanes=":n2_1_3_0 n2_0_to_n2_1_0 n2_0_to_n2_1_1" intLanes=":n2_1_5_0 :n2_1_5_1 :n2_1_7_0 :n2_1_8_0 :n2_1_9_0 :n2_1_9_1 :n2_1_13_0 :n2_1_13_1 :n2_1_15_0"/>
    <junction id=":n2_1_17_0" type="internal" x="405.44" y="200.89" incLanes=":n2_1_7_0 n1_1_to_n2_1_0 n1_1_to_n2_1_1" intLanes=":n2_1_1_0 :n2_1_1_1 :n2_1_3_0 :n2_1_9_0 :n2_1_9_1 :n2_1_11_0 :n2_1_12_0 :n2_1_13_0 :n2_1_13_1"/>
    <junction id=":n2_1_18_0" type="internal" x="400.89" y="194.56" incLanes=":n2_1_11_0 n2_2_to_n2_1_0 n2_2_to_n2_1_1" intLanes=":n2_1_0_0 :n2_1_1_0 :n2_1_1_1 :n2_1_5_0 :n2_1_5_1 :n2_1_7_0 :n2_1_13_0 :n2_1_13_1 :n2_1_15_0"/>
    <junction id=":n2_1_19_0" type="internal" x="394.56" y="199.11" incLanes=":n2_1_15_0 n3_1_to_n2_1_0 n3_1_to_n2_1_1" intLanes=":n2_1_1_0 :n2_1_1_1 :n2_1_3_0 :n2_1_4_0 :n2_1_5_0 :n2_1_5_1 :n2_1_9_0 :n2_1_9_1 :n2_1_11_0"/>
    <junction id=":n2_2_16_0" type="internal" x="399.11" y="405.44" incLanes=":n2_2_3_0 n2_1_to_n2_2_0 n2_1_to_n2_2_1" intLanes=":n2_2_5_0 :n2_2_5_1 :n2_2_7_0 :n2_2_8_0 :n2_2_9_0 :n2_2_9_1 :n2_2_13_0 :n2_2_13_1 :n2_2_15_0"/>
    <junction id=":n2_2_17_0" type="internal" x="405.36" y="400.50" incLanes=":n2_2_7_0 n1_2_to_n2_2_0 n1_2_to_n2_2_1 n1_2_to_n2_2_2" intLanes=":n2_2_1_0 :n2_2_1_1 :n2_2_3_0 :n2_2_9_0 :n2_2_9_1 :n2_2_11_0 :n2_2_12_0 :n2_2_13_0 :n2_2_13_1"/>
    <junction id=":n2_2_18_0" type="internal" x="400.90" y="390.75" incLanes=":n2_2_11_0 n2_3_to_n2_2_0 n2_3_to_n2_2_1" intLanes=":n2_2_0_0 :n2_2_1_0 :n2_2_1_1 :n2_2_5_0 :n2_2_5_1 :n2_2_7_0 :n2_2_13_0 :n2_2_13_1 :n2_2_15_0"/>
    <junction id=":n2_2_19_0" type="internal" x="394.56" y="399.11" incLanes=":n2_2_15_0 n3_2_to_n2_2_0 n3_2_to_n2_2_1" intLanes=":n2_2_1_0 :n2_2_1_1 :n2_2_3_0 :n2_2_4_0 :n2_2_5_0 :n2_2_5_1 :n2_2_9_0 :n2_2_9_1 :n2_2_11_0"/>
    <junction id=":n2_3_16_0" type="internal" x="399.11" y="605.44" incLanes=":n2_3_3_0 n2_2_to_n2_3_0 n2_2_to_n2_3_1" intLanes=":n2_3_5_0 :n2_3_5_1 :n2_3_7_0 :n2_3_8_0 :n2_3_9_0 :n2_3_9_1 :n2_3_13_0 :n2_3_13_1 :n2_3_15_0"/>
    <junction id=":n2_3_17_0" type="internal" x="405.44" y="600.89" incLanes=":n2_3_7_0 n1_3_to_n2_3_0 n1_3_to_n2_3_1" intLanes=":n2_3_1_0 :n2_3_1_1 :n2_3_3_0 :n2_3_9_0 :n2_3_9_1 :n2_3_11_0 :n2_3_12_0 :n2_3_13_0 :n2_3_13_1"/>
    <junction id=":n2_3_18_0" type="internal" x="400.89" y="594.56" incLanes=":n2_3_11_0 n2_4_to_n2_3_0 n2_4_to_n2_3_1" intLanes=":n2_3_0_0 :n2_3_1_0 :n2_3_1_1 :n2_3_5_0 :n2_3_5_1 :n2_3_7_0 :n2_3_13_0 :n2_3_13_1 :n2_3_15_0"/>
    <junction id=":n2_3_19_0" type="internal" x="394.56" y="599.11" incLanes=":n2_3_15_0 n3_3_to_n2_3_0 n3_3_to_n2_3_1" intLanes=":n2_3_1_0 :n2_3_1_1 :n2_3_3_0 :n2_3_4_0 :n2_3_5_0 :n2_3_5_1 :n2_3_9_0 :n2_3_9_1 :n2_3_11_0"/>
    <junction id=":n2_4_8_0" type="internal" x="405.44" y="800.89" incLanes=":n2_4_2_0 n1_4_to_n2_4_0 n1_4_to_n2_4_1" intLanes=":n2_4_4_0 :n2_4_6_0 :n2_4_6_1"/>
    <junction id=":n3_0_8_0" type="internal" x="594.56" y="-0.89" incLanes=":n3_0_7_0 n4_0_to_n3_0_0 n4_0_to_n3_0_1" intLanes=":n3_0_1_0 :n3_0_3_0 :n3_0_3_1"/>
    <junction id=":n3_1_16_0" type="internal" x="599.11" y="205.44" incLanes=":n3_1_3_0 n3_0_to_n3_1_0 n3_0_to_n3_1_1" intLanes=":n3_1_5_0 :n3_1_5_1 :n3_1_7_0 :n3_1_8_0 :n3_1_9_0 :n3_1_9_1 :n3_1_13_0 :n3_1_13_1 :n3_1_15_0"/>
    <junction id=":n3_1_17_0" type="internal" x="605.44" y="200.89" incLanes=":n3_1_7_0 n2_1_to_n3_1_0 n2_1_to_n3_1_1" intLanes=":n3_1_1_0 :n3_1_1_1 :n3_1_3_0 :n3_1_9_0 :n3_1_9_1 :n3_1_11_0 :n3_1_12_0 :n3_1_13_0 :n3_1_13_1"/>
    <junction id=":n3_1_18_0" type="internal" x="600.89" y="194.56" incLanes=":n3_1_11_0 n3_2_to_n3_1_0 n3_2_to_n3_1_1" intLanes=":n3_1_0_0 :n3_1_1_0 :n3_1_1_1 :n3_1_5_0 :n3_1_5_1 :n3_1_7_0 :n3_1_13_0 :n3_1_13_1 :n3_1_15_0"/>
    <junction id=":n3_1_19_0" type="internal" x="594.56" y="199.11" incLanes=":n3_1_15_0 n4_1_to_n3_1_0 n4_1_to_n3_1_1" intLanes=":n3_1_1_0 :n3_1_1_1 :n3_1_3_0 :n3_1_4_0 :n3_1_5_0 :n3_1_5_1 :n3_1_9_0 :n3_1_9_1 :n3_1_11_0"/>
    <junction id=":n3_2_16_0" type="internal" x="599.11" y="405.44" incLanes=":n3_2_3_0 n3_1_to_n3_2_0 n3_1_to_n3_2_1" intLanes=":n3_2_5_0 :n3_2_5_1 :n3_2_7_0 :n3_2_8_0 :n3_2_9_0 :n3_2_9_1 :n3_2_13_0 :n3_2_13_1 :n3_2_15_0"/>
    <junction id=":n3_2_17_0" type="internal" x="605.44" y="400.89" incLanes=":n3_2_7_0 n2_2_to_n3_2_0 n2_2_to_n3_2_1" intLanes=":n3_2_1_0 :n3_2_1_1 :n3_2_3_0 :n3_2_9_0 :n3_2_9_1 :n3_2_11_0 :n3_2_12_0 :n3_2_13_0 :n3_2_13_1"/>
    <junction id=":n3_2_18_0" type="internal" x="600.89" y="394.56" incLanes=":n3_2_11_0 n3_3_to_n3_2_0 n3_3_to_n3_2_1" intLanes=":n3_2_0_0 :n3_2_1_0 :n3_2_1_1 :n3_2_5_0 :n3_2_5_1 :n3_2_7_0 :n3_2_13_0 :n3_2_13_1 :n3_2_15_0"/>
    <junction id=":n3_2_19_0" type="internal" x="594.56" y="399.11" incLanes=":n3_2_15_0 n4_2_to_n3_2_0 n4_2_to_n3_2_1" intLanes=":n3_2_1_0 :n3_2_1_1 :n3_2_3_0 :n3_2_4_0 :n3_2_5_0 :n3_2_5_1 :n3_2_9_0 :n3_2_9_1 :n3_2_11_0"/>
    <junction id=":n3_3_16_0" type="internal" x="599.11" y="605.44" incLanes=":n3_3_3_0 n3_2_to_n3_3_0 n3_2_to_n3_3_1" intLanes=":n3_3_5_0 :n3_3_5_1 :n3_3_7_0 :n3_3_8_0 :n3_3_9_0 :n3_3_9_1 :n3_3_13_0 :n3_3_13_1 :n3_3_15_0"/>
    <junction id=":n3_3_17_0" type="internal" x="605.44" y="600.89" incLanes=":n3_3_7_0 n2_3_to_n3_3_0 n2_3_to_n3_3_1" intLanes=":n3_3_1_0 :n3_3_1_1 :n3_3_3_0 :n3_3_9_0 :n3_3_9_1 :n3_3_11_0 :n3_3_12_0 :n3_3_13_0 :n3_3_13_1"/>
    <junction id=":n3_3_18_0" type="internal" x="600.89" y="594.56" incLanes=":n3_3_11_0 n3_4_to_n3_3_0 n3_4_to_n3_3_1" intLanes=":n3_3_0_0 :n3_3_1_0 :n3_3_1_1 :n3_3_5_0 :n3_3_5_1 :n3_3_7_0 :n3_3_13_0 :n3_3_13_1 :n3_3_15_0"/>
    <junction id=":n3_3_19_0" type="internal" x="594.56" y="599.11" incLanes=":n3_3_15_0 n4_3_to_n3_3_0 n4_3_to_n3_3_1" intLanes=":n3_3_1_0 :n3_3_1_1 :n3_3_3_0 :n3_3_4_0 :n3_3_5_0 :n3_3_5_1 :n3_3_9_0 :n3_3_9_1 :n3_3_11_0"/>
    <junction id=":n3_4_8_0" type="internal" x="605.44" y="800.89" incLanes=":n3_4_2_0 n2_4_to_n3_4_0 n2_4_to_n3_4_1" intLanes=":n3_4_4_0 :n3_4_6_0 :n3_4_6_1"/>
    <junction id=":n4_1_8_0" type="internal" x="800.89" y="194.56" incLanes=":n4_1_5_0 n4_2_to_n4_1_0 n4_2_to_n4_1_1" intLanes=":n4_1_1_0 :n4_1_1_1 :n4_1_7_0"/>
    <junction id=":n4_2_8_0" type="internal" x="800.89" y="394.56" incLanes=":n4_2_5_0 n4_3_to_n4_2_0 n4_3_to_n4_2_1" intLanes=":n4_2_1_0 :n4_2_1_1 :n4_2_7_0"/>
    <junction id=":n4_3_8_0" type="internal" x="800.89" y="594.56" incLanes=":n4_3_5_0 n4_4_to_n4_3_0 n4_4_to_n4_3_1" intLanes=":n4_3_1_0 :n4_3_1_1 :n4_3_7_0"/>

    <connection from="n0_0_to_n0_1" to="n0_1_to_n1_1" fromLane="0" toLane="0" via=":n0_1_5_0" dir="r" state="M"/>
    <connection from="n0_0_to_n0_1" to="n0_1_to_n0_2" fromLane="0" toLane="0" via=":n0_1_6_0" dir="s" state="M"/>
    <connection from="n0_0_to_n0_1" to="n0_1_to_n0_2" fromLane="1" toLane="1" via=":n0_1_6_1" dir="s" state="M"/>
    <connection from="n0_0_to_n1_0" to="n1_0_to_n2_0" fromLane="0" toLane="0" via=":n1_0_5_0" dir="s" state="M"/>
    <connection from="n0_0_to_n1_0" to="n1_0_to_n2_0" fromLane="1" toLane="1" via=":n1_0_5_1" dir="s" state="M"/>
    <connection from="n0_0_to_n1_0" to="n1_0_to_n1_1" fromLane="1" toLane="1" via=":n1_0_7_0" dir="l" state="m"/>
    <connection from="n0_1_to_n0_0" to="n0_0_to_n1_0" fromLane="0" toLane="0" via=":n0_0_0_0" dir="l" state="M"/>
    <connection from="n0_1_to_n0_0" to="n0_0_to_n1_0" fromLane="1" toLane="1" via=":n0_0_0_1" dir="l" state="M"/>
    <connection from="n0_1_to_n0_2" to="n0_2_to_n1_2" fromLane="0" toLane="0" via=":n0_2_5_0" dir="r" state="M"/>
    <connection from="n0_1_to_n0_2" to="n0_2_to_n0_3" fromLane="0" toLane="0" via=":n0_2_6_0" dir="s" state="M"/>
    <connection from="n0_1_to_n0_2" to="n0_2_to_n0_3" fromLane="1" toLane="1" via=":n0_2_6_1" dir="s" state="M"/>
    <connection from="n0_1_to_n1_1" to="n1_1_to_n1_0" fromLane="0" toLane="0" via=":n1_1_12_0" tl="n1_1" linkIndex="12" dir="r" state="o"/>
    <connection from="n0_1_to_n1_1" to="n1_1_to_n2_1" fromLane="0" toLane="0" via=":n1_1_13_0" tl="n1_1" linkIndex="13" dir="s" state="o"/>
    <connection from="n0_1_to_n1_1" to="n1_1_to_n2_1" fromLane="1" toLane="1" via=":n1_1_13_1" tl="n1_1" linkIndex="14" dir="s" state="o"/>
    <connection from="n0_1_to_n1_1" to="n1_1_to_n1_2" fromLane="1" toLane="1" via=":n1_1_15_0" tl="n1_1" linkIndex="15" dir="l" state="o"/>
    <connection from="n0_2_to_n0_1" to="n0_1_to_n0_0" fromLane="0" toLane="0" via=":n0_1_0_0" dir="s" state="M"/>
    <connection from="n0_2_to_n0_1" to="n0_1_to_n0_0" fromLane="1" toLane="1" via=":n0_1_0_1" dir="s" state="M"/>
    <connection from="n0_2_to_n0_1" to="n0_1_to_n1_1" fromLane="1" toLane="1" via=":n0_1_2_0" dir="l" state="m"/>
    <connection from="n0_2_to_n0_3" to="n0_3_to_n1_3" fromLane="0" toLane="0" via=":n0_3_5_0" dir="r" state="M"/>
    <connection from="n0_2_to_n0_3" to="n0_3_to_n0_4" fromLane="0" toLane="0" via=":n0_3_6_0" dir="s" state="M"/>
    <connection from="n0_2_to_n0_3" to="n0_3_to_n0_4" fromLane="1" toLane="1" via=":n0_3_6_1" dir="s" state="M"/>
    <connection from="n0_2_to_n1_2" to="n1_2_to_n1_1" fromLane="0" toLane="0" via=":n1_2_12_0" tl="n1_2" linkIndex="12" dir="r" state="o"/>
    <connection from="n0_2_to_n1_2" to="n1_2_to_n2_2" fromLane="0" toLane="0" via=":n1_2_13_0" tl="n1_2" linkIndex="13" dir="s" state="o"/>
    <connection from="n0_2_to_n1_2" to="n1_2_to_n2_2" fromLane="0" toLane="1" via=":n1_2_13_1" tl="n1_2" linkIndex="14" dir="s" state="o"/>
    <connection from="n0_2_to_n1_2" to="n1_2_to_n2_2" fromLane="1" toLane="2" via=":n1_2_13_2" tl="n1_2" linkIndex="15" dir="s" state="o"/>
    <connection from="n0_2_to_n1_2" to="n1_2_to_n2_2" fromLane="1" toLane="3" via=":n1_2_13_3" tl="n1_2" linkIndex="16" dir="s" state="o"/>
    <connection from="n0_2_to_n1_2" to="n1_2_to_n1_3" fromLane="1" toLane="1" via=":n1_2_17_0" tl="n1_2" linkIndex="17" dir="l" state="o"/>
    <connection from="n0_3_to_n0_2" to="n0_2_to_n0_1" fromLane="0" toLane="0" via=":n0_2_0_0" dir="s" state="M"/>
    <connection from="n0_3_to_n0_2" to="n0_2_to_n0_1" fromLane="1" toLane="1" via=":n0_2_0_1" dir="s" state="M"/>
    <connection from="n0_3_to_n0_2" to="n0_2_to_n1_2" fromLane="1" toLane="1" via=":n0_2_2_0" dir="l" state="m"/>
    <connection from="n0_3_to_n0_4" to="n0_4_to_n1_4" fromLane="0" toLane="0" via=":n0_4_2_0" dir="r" state="M"/>
    <connection from="n0_3_to_n0_4" to="n0_4_to_n1_4" fromLane="1" toLane="1" via=":n0_4_2_1" dir="r" state="M"/>
    <connection from="n0_3_to_n1_3" to="n1_3_to_n1_2" fromLane="0" toLane="0" via=":n1_3_12_0" tl="n1_3" linkIndex="12" dir="r" state="o"/>
    <connection from="n0_3_to_n1_3" to="n1_3_to_n2_3" fromLane="0" toLane="0" via=":n1_3_13_0" tl="n1_3" linkIndex="13" dir="s" state="o"/>
    <connection from="n0_3_to_n1_3" to="n1_3_to_n2_3" fromLane="1" toLane="1" via=":n1_3_13_1" tl="n1_3" linkIndex="14" dir="s" state="o"/>
    <connection from="n0_3_to_n1_3" to="n1_3_to_n1_4" fromLane="1" toLane="1" via=":n1_3_15_0" tl="n1_3" linkIndex="15" dir="l" state="o"/>
    <connection from="n0_4_to_n0_3" to="n0_3_to_n0_2" fromLane="0" toLane="0" via=":n0_3_0_0" dir="s" state="M"/>
    <connection from="n0_4_to_n0_3" to="n0_3_to_n0_2" fromLane="1" toLane="1" via=":n0_3_0_1" dir="s" state="M"/>
    <connection from="n0_4_to_n0_3" to="n0_3_to_n1_3" fromLane="1" toLane="1" via=":n0_3_2_0" dir="l" state="m"/>
    <connection from="n0_4_to_n1_4" to="n1_4_to_n1_3" fromLane="0" toLane="0" via=":n1_4_5_0" dir="r" state="M"/>
    <connection from="n0_4_to_n1_4" to="n1_4_to_n2_4" fromLane="0" toLane="0" via=":n1_4_6_0" dir="s" state="M"/>
    <connection from="n0_4_to_n1_4" to="n1_4_to_n2_4" fromLane="1" toLane="1" via=":n1_4_6_1" dir="s" state="M"/>
    <connection from="n1_0_to_n0_0" to="n0_0_to_n0_1" fromLane="0" toLane="0" via=":n0_0_2_0" dir="r" state="M"/>
    <connection from="n1_0_to_n0_0" to="n0_0_to_n0_1" fromLane="1" toLane="1" via=":n0_0_2_1" dir="r" state="M"/>
    <connection from="n1_0_to_n1_1" to="n1_1_to_n2_1" fromLane="0" toLane="0" via=":n1_1_8_0" tl="n1_1" linkIndex="8" dir="r" state="O"/>
    <connection from="n1_0_to_n1_1" to="n1_1_to_n1_2" fromLane="0" toLane="0" via=":n1_1_9_0" tl="n1_1" linkIndex="9" dir="s" state="O"/>
    <connection from="n1_0_to_n1_1" to="n1_1_to_n1_2" fromLane="1" toLane="1" via=":n1_1_9_1" tl="n1_1" linkIndex="10" dir="s" state="O"/>
    <connection from="n1_0_to_n1_1" to="n1_1_to_n0_1" fromLane="1" toLane="1" via=":n1_1_11_0" tl="n1_1" linkIndex="11" dir="l" state="o"/>
    <connection from="n1_0_to_n2_0" to="n2_0_to_n3_0" fromLane="0" toLane="0" via=":n2_0_5_0" dir="s" state="M"/>
    <connection from="n1_0_to_n2_0" to="n2_0_to_n3_0" fromLane="1" toLane="1" via=":n2_0_5_1" dir="s" state="M"/>
    <connection from="n1_0_to_n2_0" to="n2_0_to_n2_1" fromLane="1" toLane="1" via=":n2_0_7_0" dir="l" state="m"/>
    <connection from="n1_1_to_n0_1" to="n0_1_to_n0_2" fromLane="0" toLane="0" via=":n0_1_3_0" dir="r" state="m"/>
    <connection from="n1_1_to_n0_1" to="n0_1_to_n0_0" fromLane="1" toLane="1" via=":n0_1_4_0" dir="l" state="m"/>
    <connection from="n1_1_to_n1_0" to="n1_0_to_n0_0" fromLane="0" toLane="0" via=":n1_0_0_0" dir="r" state="m"/>
    <connection from="n1_1_to_n1_0" to="n1_0_to_n2_0" fromLane="1" toLane="1" via=":n1_0_1_0" dir="l" state="m"/>
    <connection from="n1_1_to_n1_2" to="n1_2_to_n2_2" fromLane="0" toLane="0" via=":n1_2_8_0" tl="n1_2" linkIndex="8" dir="r" state="O"/>
    <connection from="n1_1_to_n1_2" to="n1_2_to_n1_3" fromLane="0" toLane="0" via=":n1_2_9_0" tl="n1_2" linkIndex="9" dir="s" state="O"/>
    <connection from="n1_1_to_n1_2" to="n1_2_to_n1_3" fromLane="1" toLane="1" via=":n1_2_9_1" tl="n1_2" linkIndex="10" dir="s" state="O"/>
    <connection from="n1_1_to_n1_2" to="n1_2_to_n0_2" fromLane="1" toLane="1" via=":n1_2_11_0" tl="n1_2" linkIndex="11" dir="l" state="o"/>
    <connection from="n1_1_to_n2_1" to="n2_1_to_n2_0" fromLane="0" toLane="0" via=":n2_1_12_0" tl="n2_1" linkIndex="12" dir="r" state="o"/>
    <connection from="n1_1_to_n2_1" to="n2_1_to_n3_1" fromLane="0" toLane="0" via=":n2_1_13_0" tl="n2_1" linkIndex="13" dir="s" state="o"/>
    <connection from="n1_1_to_n2_1" to="n2_1_to_n3_1" fromLane="1" toLane="1" via=":n2_1_13_1" tl="n2_1" linkIndex="14" dir="s" state="o"/>
    <connection from="n1_1_to_n2_1" to="n2_1_to_n2_2" fromLane="1" toLane="1" via=":n2_1_15_0" tl="n2_1" linkIndex="15" dir="l" state="o"/>
    <connection from="n1_2_to_n0_2" to="n0_2_to_n0_3" fromLane="0" toLane="0" via=":n0_2_3_0" dir="r" state="m"/>
    <connection from="n1_2_to_n0_2" to="n0_2_to_n0_1" fromLane="1" toLane="1" via=":n0_2_4_0" dir="l" state="m"/>
    <connection from="n1_2_to_n1_1" to="n1_1_to_n0_1" fromLane="0" toLane="0" via=":n1_1_0_0" tl="n1_1" linkIndex="0" dir="r" state="O"/>
    <connection from="n1_2_to_n1_1" to="n1_1_to_n1_0" fromLane="0" toLane="0" via=":n1_1_1_0" tl="n1_1" linkIndex="1" dir="s" state="O"/>
    <connection from="n1_2_to_n1_1" to="n1_1_to_n1_0" fromLane="1" toLane="1" via=":n1_1_1_1" tl="n1_1" linkIndex="2" dir="s" state="O"/>
    <connection from="n1_2_to_n1_1" to="n1_1_to_n2_1" fromLane="1" toLane="1" via=":n1_1_3_0" tl="n1_1" linkIndex="3" dir="l" state="o"/>
    <connection from="n1_2_to_n1_3" to="n1_3_to_n2_3" fromLane="0" toLane="0" via=":n1_3_8_0" tl="n1_3" linkIndex="8" dir="r" state="O"/>
    <connection from="n1_2_to_n1_3" to="n1_3_to_n1_4" fromLane="0" toLane="0" via=":n1_3_9_0" tl="n1_3" linkIndex="9" dir="s" state="O"/>
    <connection from="n1_2_to_n1_3" to="n1_3_to_n1_4" fromLane="1" toLane="1" via=":n1_3_9_1" tl="n1_3" linkIndex="10" dir="s" state="O"/>
    <connection from="n1_2_to_n1_3" to="n1_3_to_n0_3" fromLane="1" toLane="1" via=":n1_3_11_0" tl="n1_3" linkIndex="11" dir="l" state="o"/>
    <connection from="n1_2_to_n2_2" to="n2_2_to_n2_1" fromLane="0" toLane="0" via=":n2_2_12_0" tl="n2_2" linkIndex="12" dir="r" state="O"/>
    <connection from="n1_2_to_n2_2" to="n2_2_to_n3_2" fromLane="1" toLane="0" via=":n2_2_13_0" tl="n2_2" linkIndex="13" dir="s" state="O"/>
    <connection from="n1_2_to_n2_2" to="n2_2_to_n3_2" fromLane="2" toLane="1" via=":n2_2_13_1" tl="n2_2" linkIndex="14" dir="s" state="O"/>
    <connection from="n1_2_to_n2_2" to="n2_2_to_n2_3" fromLane="3" toLane="1" via=":n2_2_15_0" tl="n2_2" linkIndex="15" dir="l" state="o"/>
    <connection from="n1_3_to_n0_3" to="n0_3_to_n0_4" fromLane="0" toLane="0" via=":n0_3_3_0" dir="r" state="m"/>
    <connection from="n1_3_to_n0_3" to="n0_3_to_n0_2" fromLane="1" toLane="1" via=":n0_3_4_0" dir="l" state="m"/>
    <connection from="n1_3_to_n1_2" to="n1_2_to_n0_2" fromLane="0" toLane="0" via=":n1_2_0_0" tl="n1_2" linkIndex="0" dir="r" state="O"/>
    <connection from="n1_3_to_n1_2" to="n1_2_to_n1_1" fromLane="0" toLane="0" via=":n1_2_1_0" tl="n1_2" linkIndex="1" dir="s" state="O"/>
    <connection from="n1_3_to_n1_2" to="n1_2_to_n1_1" fromLane="1" toLane="1" via=":n1_2_1_1" tl="n1_2" linkIndex="2" dir="s" state="O"/>
    <connection from="n1_3_to_n1_2" to="n1_2_to_n2_2" fromLane="1" toLane="3" via=":n1_2_3_0" tl="n1_2" linkIndex="3" dir="l" state="o"/>
    <connection from="n1_3_to_n1_4" to="n1_4_to_n2_4" fromLane="0" toLane="0" via=":n1_4_3_0" dir="r" state="m"/>
    <connection from="n1_3_to_n1_4" to="n1_4_to_n0_4" fromLane="1" toLane="1" via=":n1_4_4_0" dir="l" state="m"/>
    <connection from="n1_3_to_n2_3" to="n2_3_to_n2_2" fromLane="0" toLane="0" via=":n2_3_12_0" tl="n2_3" linkIndex="12" dir="r" state="o"/>
    <connection from="n1_3_to_n2_3" to="n2_3_to_n3_3" fromLane="0" toLane="0" via=":n2_3_13_0" tl="n2_3" linkIndex="13" dir="s" state="o"/>
    <connection from="n1_3_to_n2_3" to="n2_3_to_n3_3" fromLane="1" toLane="1" via=":n2_3_13_1" tl="n2_3" linkIndex="14" dir="s" state="o"/>
    <connection from="n1_3_to_n2_3" to="n2_3_to_n2_4" fromLane="1" toLane="1" via=":n2_3_15_0" tl="n2_3" linkIndex="15" dir="l" state="o"/>
    <connection from="n1_4_to_n0_4" to="n0_4_to_n0_3" fromLane="0" toLane="0" via=":n0_4_0_0" dir="l" state="M"/>
    <connection from="n1_4_to_n0_4" to="n0_4_to_n0_3" fromLane="1" toLane="1" via=":n0_4_0_1" dir="l" state="M"/>
    <connection from="n1_4_to_n1_3" to="n1_3_to_n0_3" fromLane="0" toLane="0" via=":n1_3_0_0" tl="n1_3" linkIndex="0" dir="r" state="O"/>
    <connection from="n1_4_to_n1_3" to="n1_3_to_n1_2" fromLane="0" toLane="0" via=":n1_3_1_0" tl="n1_3" linkIndex="1" dir="s" state="O"/>
    <connection from="n1_4_to_n1_3" to="n1_3_to_n1_2" fromLane="1" toLane="1" via=":n1_3_1_1" tl="n1_3" linkIndex="2" dir="s" state="O"/>
    <connection from="n1_4_to_n1_3" to="n1_3_to_n2_3" fromLane="1" toLane="1" via=":n1_3_3_0" tl="n1_3" linkIndex="3" dir="l" state="o"/>
    <connection from="n1_4_to_n2_4" to="n2_4_to_n2_3" fromLane="0" toLane="0" via=":n2_4_5_0" dir="r" state="M"/>
    <connection from="n1_4_to_n2_4" to="n2_4_to_n3_4" fromLane="0" toLane="0" via=":n2_4_6_0" dir="s" state="M"/>
    <connection from="n1_4_to_n2_4" to="n2_4_to_n3_4" fromLane="1" toLane="1" via=":n2_4_6_1" dir="s" state="M"/>
    <connection from="n2_0_to_n1_0" to="n1_0_to_n1_1" fromLane="0" toLane="0" via=":n1_0_2_0" dir="r" state="M"/>
    <connection from="n2_0_to_n1_0" to="n1_0_to_n0_0" fromLane="0" toLane="0" via=":n1_0_3_0" dir="s" state="M"/>
    <connection from="n2_0_to_n1_0" to="n1_0_to_n0_0" fromLane="1" toLane="1" via=":n1_0_3_1" dir="s" state="M"/>
    <connection from="n2_0_to_n2_1" to="n2_1_to_n3_1" fromLane="0" toLane="0" via=":n2_1_8_0" tl="n2_1" linkIndex="8" dir="r" state="O"/>
    <connection from="n2_0_to_n2_1" to="n2_1_to_n2_2" fromLane="0" toLane="0" via=":n2_1_9_0" tl="n2_1" linkIndex="9" dir="s" state="O"/>
    <connection from="n2_0_to_n2_1" to="n2_1_to_n2_2" fromLane="1" toLane="1" via=":n2_1_9_1" tl="n2_1" linkIndex="10" dir="s" state="O"/>
    <connection from="n2_0_to_n2_1" to="n2_1_to_n1_1" fromLane="1" toLane="1" via=":n2_1_11_0" tl="n2_1" linkIndex="11" dir="l" state="o"/>
    <connection from="n2_0_to_n3_0" to="n3_0_to_n4_0" fromLane="0" toLane="0" via=":n3_0_5_0" dir="s" state="M"/>
    <connection from="n2_0_to_n3_0" to="n3_0_to_n4_0" fromLane="1" toLane="1" via=":n3_0_5_1" dir="s" state="M"/>
    <connection from="n2_0_to_n3_0" to="n3_0_to_n3_1" fromLane="1" toLane="1" via=":n3_0_7_0" dir="l" state="m"/>
    <connection from="n2_1_to_n1_1" to="n1_1_to_n1_2" fromLane="0" toLane="0" via=":n1_1_4_0" tl="n1_1" linkIndex="4" dir="r" state="o"/>
    <connection from="n2_1_to_n1_1" to="n1_1_to_n0_1" fromLane="0" toLane="0" via=":n1_1_5_0" tl="n1_1" linkIndex="5" dir="s" state="o"/>
    <connection from="n2_1_to_n1_1" to="n1_1_to_n0_1" fromLane="1" toLane="1" via=":n1_1_5_1" tl="n1_1" linkIndex="6" dir="s" state="o"/>
    <connection from="n2_1_to_n1_1" to="n1_1_to_n1_0" fromLane="1" toLane="1" via=":n1_1_7_0" tl="n1_1" linkIndex="7" dir="l" state="o"/>
    <connection from="n2_1_to_n2_0" to="n2_0_to_n1_0" fromLane="0" toLane="0" via=":n2_0_0_0" dir="r" state="m"/>
    <connection from="n2_1_to_n2_0" to="n2_0_to_n3_0" fromLane="1" toLane="1" via=":n2_0_1_0" dir="l" state="m"/>
    <connection from="n2_1_to_n2_2" to="n2_2_to_n3_2" fromLane="0" toLane="0" via=":n2_2_8_0" tl="n2_2" linkIndex="8" dir="r" state="o"/>
    <connection from="n2_1_to_n2_2" to="n2_2_to_n2_3" fromLane="0" toLane="0" via=":n2_2_9_0" tl="n2_2" linkIndex="9" dir="s" state="o"/>
    <connection from="n2_1_to_n2_2" to="n2_2_to_n2_3" fromLane="1" toLane="1" via=":n2_2_9_1" tl="n2_2" linkIndex="10" dir="s" state="o"/>
    <connection from="n2_1_to_n2_2" to="n2_2_to_n1_2" fromLane="1" toLane="1" via=":n2_2_11_0" tl="n2_2" linkIndex="11" dir="l" state="o"/>
    <connection from="n2_1_to_n3_1" to="n3_1_to_n3_0" fromLane="0" toLane="0" via=":n3_1_12_0" tl="n3_1" linkIndex="12" dir="r" state="o"/>
    <connection from="n2_1_to_n3_1" to="n3_1_to_n4_1" fromLane="0" toLane="0" via=":n3_1_13_0" tl="n3_1" linkIndex="13" dir="s" state="o"/>
    <connection from="n2_1_to_n3_1" to="n3_1_to_n4_1" fromLane="1" toLane="1" via=":n3_1_13_1" tl="n3_1" linkIndex="14" dir="s" state="o"/>
    <connection from="n2_1_to_n3_1" to="n3_1_to_n3_2" fromLane="1" toLane="1" via=":n3_1_15_0" tl="n3_1" linkIndex="15" dir="l" state="o"/>
    <connection from="n2_2_to_n1_2" to="n1_2_to_n1_3" fromLane="0" toLane="0" via=":n1_2_4_0" tl="n1_2" linkIndex="4" dir="r" state="o"/>
    <connection from="n2_2_to_n1_2" to="n1_2_to_n0_2" fromLane="0" toLane="0" via=":n1_2_5_0" tl="n1_2" linkIndex="5" dir="s" state="o"/>
    <connection from="n2_2_to_n1_2" to="n1_2_to_n0_2" fromLane="1" toLane="1" via=":n1_2_5_1" tl="n1_2" linkIndex="6" dir="s" state="o"/>
    <connection from="n2_2_to_n1_2" to="n1_2_to_n1_1" fromLane="1" toLane="1" via=":n1_2_7_0" tl="n1_2" linkIndex="7" dir="l" state="o"/>
    <connection from="n2_2_to_n2_1" to="n2_1_to_n1_1" fromLane="0" toLane="0" via=":n2_1_0_0" tl="n2_1" linkIndex="0" dir="r" state="O"/>
    <connection from="n2_2_to_n2_1" to="n2_1_to_n2_0" fromLane="0" toLane="0" via=":n2_1_1_0" tl="n2_1" linkIndex="1" dir="s" state="O"/>
    <connection from="n2_2_to_n2_1" to="n2_1_to_n2_0" fromLane="1" toLane="1" via=":n2_1_1_1" tl="n2_1" linkIndex="2" dir="s" state="O"/>
    <connection from="n2_2_to_n2_1" to="n2_1_to_n3_1" fromLane="1" toLane="1" via=":n2_1_3_0" tl="n2_1" linkIndex="3" dir="l" state="o"/>
    <connection from="n2_2_to_n2_3" to="n2_3_to_n3_3" fromLane="0" toLane="0" via=":n2_3_8_0" tl="n2_3" linkIndex="8" dir="r" state="O"/>
    <connection from="n2_2_to_n2_3" to="n2_3_to_n2_4" fromLane="0" toLane="0" via=":n2_3_9_0" tl="n2_3" linkIndex="9" dir="s" state="O"/>
    <connection from="n2_2_to_n2_3" to="n2_3_to_n2_4" fromLane="1" toLane="1" via=":n2_3_9_1" tl="n2_3" linkIndex="10" dir="s" state="O"/>
    <connection from="n2_2_to_n2_3" to="n2_3_to_n1_3" fromLane="1" toLane="1" via=":n2_3_11_0" tl="n2_3" linkIndex="11" dir="l" state="o"/>
    <connection from="n2_2_to_n3_2" to="n3_2_to_n3_1" fromLane="0" toLane="0" via=":n3_2_12_0" tl="n3_2" linkIndex="12" dir="r" state="o"/>
    <connection from="n2_2_to_n3_2" to="n3_2_to_n4_2" fromLane="0" toLane="0" via=":n3_2_13_0" tl="n3_2" linkIndex="13" dir="s" state="o"/>
    <connection from="n2_2_to_n3_2" to="n3_2_to_n4_2" fromLane="1" toLane="1" via=":n3_2_13_1" tl="n3_2" linkIndex="14" dir="s" state="o"/>
    <connection from="n2_2_to_n3_2" to="n3_2_to_n3_3" fromLane="1" toLane="1" via=":n3_2_15_0" tl="n3_2" linkIndex="15" dir="l" state="o"/>
    <connection from="n2_3_to_n1_3" to="n1_3_to_n1_4" fromLane="0" toLane="0" via=":n1_3_4_0" tl="n1_3" linkIndex="4" dir="r" state="o"/>
    <connection from="n2_3_to_n1_3" to="n1_3_to_n0_3" fromLane="0" toLane="0" via=":n1_3_5_0" tl="n1_3" linkIndex="5" dir="s" state="o"/>
    <connection from="n2_3_to_n1_3" to="n1_3_to_n0_3" fromLane="1" toLane="1" via=":n1_3_5_1" tl="n1_3" linkIndex="6" dir="s" state="o"/>
    <connection from="n2_3_to_n1_3" to="n1_3_to_n1_2" fromLane="1" toLane="1" via=":n1_3_7_0" tl="n1_3" linkIndex="7" dir="l" state="o"/>
    <connection from="n2_3_to_n2_2" to="n2_2_to_n1_2" fromLane="0" toLane="0" via=":n2_2_0_0" tl="n2_2" linkIndex="0" dir="r" state="o"/>
    <connection from="n2_3_to_n2_2" to="n2_2_to_n2_1" fromLane="0" toLane="0" via=":n2_2_1_0" tl="n2_2" linkIndex="1" dir="s" state="o"/>
    <connection from="n2_3_to_n2_2" to="n2_2_to_n2_1" fromLane="1" toLane="1" via=":n2_2_1_1" tl="n2_2" linkIndex="2" dir="s" state="o"/>
    <connection from="n2_3_to_n2_2" to="n2_2_to_n3_2" fromLane="1" toLane="1" via=":n2_2_3_0" tl="n2_2" linkIndex="3" dir="l" state="o"/>
    <connection from="n2_3_to_n2_4" to="n2_4_to_n3_4" fromLane="0" toLane="0" via=":n2_4_3_0" dir="r" state="m"/>
    <connection from="n2_3_to_n2_4" to="n2_4_to_n1_4" fromLane="1" toLane="1" via=":n2_4_4_0" dir="l" state="m"/>
    <connection from="n2_3_to_n3_3" to="n3_3_to_n3_2" fromLane="0" toLane="0" via=":n3_3_12_0" tl="n3_3" linkIndex="12" dir="r" state="o"/>
    <connection from="n2_3_to_n3_3" to="n3_3_to_n4_3" fromLane="0" toLane="0" via=":n3_3_13_0" tl="n3_3" linkIndex="13" dir="s" state="o"/>
    <connection from="n2_3_to_n3_3" to="n3_3_to_n4_3" fromLane="1" toLane="1" via=":n3_3_13_1" tl="n3_3" linkIndex="14" dir="s" state="o"/>
    <connection from="n2_3_to_n3_3" to="n3_3_to_n3_4" fromLane="1" toLane="1" via=":n3_3_15_0" tl="n3_3" linkIndex="15" dir="l" state="o"/>
    <connection from="n2_4_to_n1_4" to="n1_4_to_n0_4" fromLane="0" toLane="0" via=":n1_4_0_0" dir="s" state="M"/>
    <connection from="n2_4_to_n1_4" to="n1_4_to_n0_4" fromLane="1" toLane="1" via=":n1_4_0_1" dir="s" state="M"/>
    <connection from="n2_4_to_n1_4" to="n1_4_to_n1_3" fromLane="1" toLane="1" via=":n1_4_2_0" dir="l" state="m"/>
    <connection from="n2_4_to_n2_3" to="n2_3_to_n1_3" fromLane="0" toLane="0" via=":n2_3_0_0" tl="n2_3" linkIndex="0" dir="r" state="O"/>
    <connection from="n2_4_to_n2_3" to="n2_3_to_n2_2" fromLane="0" toLane="0" via=":n2_3_1_0" tl="n2_3" linkIndex="1" dir="s" state="O"/>
    <connection from="n2_4_to_n2_3" to="n2_3_to_n2_2" fromLane="1" toLane="1" via=":n2_3_1_1" tl="n2_3" linkIndex="2" dir="s" state="O"/>
    <connection from="n2_4_to_n2_3" to="n2_3_to_n3_3" fromLane="1" toLane="1" via=":n2_3_3_0" tl="n2_3" linkIndex="3" dir="l" state="o"/>
    <connection from="n2_4_to_n3_4" to="n3_4_to_n3_3" fromLane="0" toLane="0" via=":n3_4_5_0" dir="r" state="M"/>
    <connection from="n2_4_to_n3_4" to="n3_4_to_n4_4" fromLane="0" toLane="0" via=":n3_4_6_0" dir="s" state="M"/>
    <connection from="n2_4_to_n3_4" to="n3_4_to_n4_4" fromLane="1" toLane="1" via=":n3_4_6_1" dir="s" state="M"/>
    <connection from="n3_0_to_n2_0" to="n2_0_to_n2_1" fromLane="0" toLane="0" via=":n2_0_2_0" dir="r" state="M"/>
    <connection from="n3_0_to_n2_0" to="n2_0_to_n1_0" fromLane="0" toLane="0" via=":n2_0_3_0" dir="s" state="M"/>
    <connection from="n3_0_to_n2_0" to="n2_0_to_n1_0" fromLane="1" toLane="1" via=":n2_0_3_1" dir="s" state="M"/>
    <connection from="n3_0_to_n3_1" to="n3_1_to_n4_1" fromLane="0" toLane="0" via=":n3_1_8_0" tl="n3_1" linkIndex="8" dir="r" state="O"/>
    <connection from="n3_0_to_n3_1" to="n3_1_to_n3_2" fromLane="0" toLane="0" via=":n3_1_9_0" tl="n3_1" linkIndex="9" dir="s" state="O"/>
    <connection from="n3_0_to_n3_1" to="n3_1_to_n3_2" fromLane="1" toLane="1" via=":n3_1_9_1" tl="n3_1" linkIndex="10" dir="s" state="O"/>
    <connection from="n3_0_to_n3_1" to="n3_1_to_n2_1" fromLane="1" toLane="1" via=":n3_1_11_0" tl="n3_1" linkIndex="11" dir="l" state="o"/>
    <connection from="n3_0_to_n4_0" to="n4_0_to_n4_1" fromLane="0" toLane="0" via=":n4_0_2_0" dir="l" state="M"/>
    <connection from="n3_0_to_n4_0" to="n4_0_to_n4_1" fromLane="1" toLane="1" via=":n4_0_2_1" dir="l" state="M"/>
    <connection from="n3_1_to_n2_1" to="n2_1_to_n2_2" fromLane="0" toLane="0" via=":n2_1_4_0" tl="n2_1" linkIndex="4" dir="r" state="o"/>
    <connection from="n3_1_to_n2_1" to="n2_1_to_n1_1" fromLane="0" toLane="0" via=":n2_1_5_0" tl="n2_1" linkIndex="5" dir="s" state="o"/>
    <connection from="n3_1_to_n2_1" to="n2_1_to_n1_1" fromLane="1" toLane="1" via=":n2_1_5_1" tl="n2_1" linkIndex="6" dir="s" state="o"/>
    <connection from="n3_1_to_n2_1" to="n2_1_to_n2_0" fromLane="1" toLane="1" via=":n2_1_7_0" tl="n2_1" linkIndex="7" dir="l" state="o"/>
    <connection from="n3_1_to_n3_0" to="n3_0_to_n2_0" fromLane="0" toLane="0" via=":n3_0_0_0" dir="r" state="m"/>
    <connection from="n3_1_to_n3_0" to="n3_0_to_n4_0" fromLane="1" toLane="1" via=":n3_0_1_0" dir="l" state="m"/>
    <connection from="n3_1_to_n3_2" to="n3_2_to_n4_2" fromLane="0" toLane="0" via=":n3_2_8_0" tl="n3_2" linkIndex="8" dir="r" state="O"/>
    <connection from="n3_1_to_n3_2" to="n3_2_to_n3_3" fromLane="0" toLane="0" via=":n3_2_9_0" tl="n3_2" linkIndex="9" dir="s" state="O"/>
    <connection from="n3_1_to_n3_2" to="n3_2_to_n3_3" fromLane="1" toLane="1" via=":n3_2_9_1" tl="n3_2" linkIndex="10" dir="s" state="O"/>
    <connection from="n3_1_to_n3_2" to="n3_2_to_n2_2" fromLane="1" toLane="1" via=":n3_2_11_0" tl="n3_2" linkIndex="11" dir="l" state="o"/>
    <connection from="n3_1_to_n4_1" to="n4_1_to_n4_0" fromLane="0" toLane="0" via=":n4_1_6_0" dir="r" state="m"/>
    <connection from="n3_1_to_n4_1" to="n4_1_to_n4_2" fromLane="1" toLane="1" via=":n4_1_7_0" dir="l" state="m"/>
    <connection from="n3_2_to_n2_2" to="n2_2_to_n2_3" fromLane="0" toLane="0" via=":n2_2_4_0" tl="n2_2" linkIndex="4" dir="r" state="O"/>
    <connection from="n3_2_to_n2_2" to="n2_2_to_n1_2" fromLane="0" toLane="0" via=":n2_2_5_0" tl="n2_2" linkIndex="5" dir="s" state="O"/>
    <connection from="n3_2_to_n2_2" to="n2_2_to_n1_2" fromLane="1" toLane="1" via=":n2_2_5_1" tl="n2_2" linkIndex="6" dir="s" state="O"/>
    <connection from="n3_2_to_n2_2" to="n2_2_to_n2_1" fromLane="1" toLane="1" via=":n2_2_7_0" tl="n2_2" linkIndex="7" dir="l" state="o"/>
    <connection from="n3_2_to_n3_1" to="n3_1_to_n2_1" fromLane="0" toLane="0" via=":n3_1_0_0" tl="n3_1" linkIndex="0" dir="r" state="O"/>
    <connection from="n3_2_to_n3_1" to="n3_1_to_n3_0" fromLane="0" toLane="0" via=":n3_1_1_0" tl="n3_1" linkIndex="1" dir="s" state="O"/>
    <connection from="n3_2_to_n3_1" to="n3_1_to_n3_0" fromLane="1" toLane="1" via=":n3_1_1_1" tl="n3_1" linkIndex="2" dir="s" state="O"/>
    <connection from="n3_2_to_n3_1" to="n3_1_to_n4_1" fromLane="1" toLane="1" via=":n3_1_3_0" tl="n3_1" linkIndex="3" dir="l" state="o"/>
    <connection from="n3_2_to_n3_3" to="n3_3_to_n4_3" fromLane="0" toLane="0" via=":n3_3_8_0" tl="n3_3" linkIndex="8" dir="r" state="O"/>
    <connection from="n3_2_to_n3_3" to="n3_3_to_n3_4" fromLane="0" toLane="0" via=":n3_3_9_0" tl="n3_3" linkIndex="9" dir="s" state="O"/>
    <connection from="n3_2_to_n3_3" to="n3_3_to_n3_4" fromLane="1" toLane="1" via=":n3_3_9_1" tl="n3_3" linkIndex="10" dir="s" state="O"/>
    <connection from="n3_2_to_n3_3" to="n3_3_to_n2_3" fromLane="1" toLane="1" via=":n3_3_11_0" tl="n3_3" linkIndex="11" dir="l" state="o"/>
    <connection from="n3_2_to_n4_2" to="n4_2_to_n4_1" fromLane="0" toLane="0" via=":n4_2_6_0" dir="r" state="m"/>
    <connection from="n3_2_to_n4_2" to="n4_2_to_n4_3" fromLane="1" toLane="1" via=":n4_2_7_0" dir="l" state="m"/>
    <connection from="n3_3_to_n2_3" to="n2_3_to_n2_4" fromLane="0" toLane="0" via=":n2_3_4_0" tl="n2_3" linkIndex="4" dir="r" state="o"/>
    <connection from="n3_3_to_n2_3" to="n2_3_to_n1_3" fromLane="0" toLane="0" via=":n2_3_5_0" tl="n2_3" linkIndex="5" dir="s" state="o"/>
    <connection from="n3_3_to_n2_3" to="n2_3_to_n1_3" fromLane="1" toLane="1" via=":n2_3_5_1" tl="n2_3" linkIndex="6" dir="s" state="o"/>
    <connection from="n3_3_to_n2_3" to="n2_3_to_n2_2" fromLane="1" toLane="1" via=":n2_3_7_0" tl="n2_3" linkIndex="7" dir="l" state="o"/>
    <connection from="n3_3_to_n3_2" to="n3_2_to_n2_2" fromLane="0" toLane="0" via=":n3_2_0_0" tl="n3_2" linkIndex="0" dir="r" state="O"/>
    <connection from="n3_3_to_n3_2" to="n3_2_to_n3_1" fromLane="0" toLane="0" via=":n3_2_1_0" tl="n3_2" linkIndex="1" dir="s" state="O"/>
    <connection from="n3_3_to_n3_2" to="n3_2_to_n3_1" fromLane="1" toLane="1" via=":n3_2_1_1" tl="n3_2" linkIndex="2" dir="s" state="O"/>
    <connection from="n3_3_to_n3_2" to="n3_2_to_n4_2" fromLane="1" toLane="1" via=":n3_2_3_0" tl="n3_2" linkIndex="3" dir="l" state="o"/>
    <connection from="n3_3_to_n3_4" to="n3_4_to_n4_4" fromLane="0" toLane="0" via=":n3_4_3_0" dir="r" state="m"/>
    <connection from="n3_3_to_n3_4" to="n3_4_to_n2_4" fromLane="1" toLane="1" via=":n3_4_4_0" dir="l" state="m"/>
    <connection from="n3_3_to_n4_3" to="n4_3_to_n4_2" fromLane="0" toLane="0" via=":n4_3_6_0" dir="r" state="m"/>
    <connection from="n3_3_to_n4_3" to="n4_3_to_n4_4" fromLane="1" toLane="1" via=":n4_3_7_0" dir="l" state="m"/>
    <connection from="n3_4_to_n2_4" to="n2_4_to_n1_4" fromLane="0" toLane="0" via=":n2_4_0_0" dir="s" state="M"/>
    <connection from="n3_4_to_n2_4" to="n2_4_to_n1_4" fromLane="1" toLane="1" via=":n2_4_0_1" dir="s" state="M"/>
    <connection from="n3_4_to_n2_4" to="n2_4_to_n2_3" fromLane="1" toLane="1" via=":n2_4_2_0" dir="l" state="m"/>
    <connection from="n3_4_to_n3_3" to="n3_3_to_n2_3" fromLane="0" toLane="0" via=":n3_3_0_0" tl="n3_3" linkIndex="0" dir="r" state="O"/>
    <connection from="n3_4_to_n3_3" to="n3_3_to_n3_2" fromLane="0" toLane="0" via=":n3_3_1_0" tl="n3_3" linkIndex="1" dir="s" state="O"/>
    <connection from="n3_4_to_n3_3" to="n3_3_to_n3_2" fromLane="1" toLane="1" via=":n3_3_1_1" tl="n3_3" linkIndex="2" dir="s" state="O"/>
    <connection from="n3_4_to_n3_3" to="n3_3_to_n4_3" fromLane="1" toLane="1" via=":n3_3_3_0" tl="n3_3" linkIndex="3" dir="l" state="o"/>
    <connection from="n3_4_to_n4_4" to="n4_4_to_n4_3" fromLane="0" toLane="0" via=":n4_4_2_0" dir="r" state="M"/>
    <connection from="n3_4_to_n4_4" to="n4_4_to_n4_3" fromLane="1" toLane="1" via=":n4_4_2_1" dir="r" state="M"/>
    <connection from="n4_0_to_n3_0" to="n3_0_to_n3_1" fromLane="0" toLane="0" via=":n3_0_2_0" dir="r" state="M"/>
    <connection from="n4_0_to_n3_0" to="n3_0_to_n2_0" fromLane="0" toLane="0" via=":n3_0_3_0" dir="s" state="M"/>
    <connection from="n4_0_to_n3_0" to="n3_0_to_n2_0" fromLane="1" toLane="1" via=":n3_0_3_1" dir="s" state="M"/>
    <connection from="n4_0_to_n4_1" to="n4_1_to_n4_2" fromLane="0" toLane="0" via=":n4_1_3_0" dir="s" state="M"/>
    <connection from="n4_0_to_n4_1" to="n4_1_to_n4_2" fromLane="1" toLane="1" via=":n4_1_3_1" dir="s" state="M"/>
    <connection from="n4_0_to_n4_1" to="n4_1_to_n3_1" fromLane="1" toLane="1" via=":n4_1_5_0" dir="l" state="m"/>
    <connection from="n4_1_to_n3_1" to="n3_1_to_n3_2" fromLane="0" toLane="0" via=":n3_1_4_0" tl="n3_1" linkIndex="4" dir="r" state="o"/>
    <connection from="n4_1_to_n3_1" to="n3_1_to_n2_1" fromLane="0" toLane="0" via=":n3_1_5_0" tl="n3_1" linkIndex="5" dir="s" state="o"/>
    <connection from="n4_1_to_n3_1" to="n3_1_to_n2_1" fromLane="1" toLane="1" via=":n3_1_5_1" tl="n3_1" linkIndex="6" dir="s" state="o"/>
    <connection from="n4_1_to_n3_1" to="n3_1_to_n3_0" fromLane="1" toLane="1" via=":n3_1_7_0" tl="n3_1" linkIndex="7" dir="l" state="o"/>
    <connection from="n4_1_to_n4_0" to="n4_0_to_n3_0" fromLane="0" toLane="0" via=":n4_0_0_0" dir="r" state="M"/>
    <connection from="n4_1_to_n4_0" to="n4_0_to_n3_0" fromLane="1" toLane="1" via=":n4_0_0_1" dir="r" state="M"/>
    <connection from="n4_1_to_n4_2" to="n4_2_to_n4_3" fromLane="0" toLane="0" via=":n4_2_3_0" dir="s" state="M"/>
    <connection from="n4_1_to_n4_2" to="n4_2_to_n4_3" fromLane="1" toLane="1" via=":n4_2_3_1" dir="s" state="M"/>
    <connection from="n4_1_to_n4_2" to="n4_2_to_n3_2" fromLane="1" toLane="1" via=":n4_2_5_0" dir="l" state="m"/>
    <connection from="n4_2_to_n3_2" to="n3_2_to_n3_3" fromLane="0" toLane="0" via=":n3_2_4_0" tl="n3_2" linkIndex="4" dir="r" state="o"/>
    <connection from="n4_2_to_n3_2" to="n3_2_to_n2_2" fromLane="0" toLane="0" via=":n3_2_5_0" tl="n3_2" linkIndex="5" dir="s" state="o"/>
    <connection from="n4_2_to_n3_2" to="n3_2_to_n2_2" fromLane="1" toLane="1" via=":n3_2_5_1" tl="n3_2" linkIndex="6" dir="s" state="o"/>
    <connection from="n4_2_to_n3_2" to="n3_2_to_n3_1" fromLane="1" toLane="1" via=":n3_2_7_0" tl="n3_2" linkIndex="7" dir="l" state="o"/>
    <connection from="n4_2_to_n4_1" to="n4_1_to_n3_1" fromLane="0" toLane="0" via=":n4_1_0_0" dir="r" state="M"/>
    <connection from="n4_2_to_n4_1" to="n4_1_to_n4_0" fromLane="0" toLane="0" via=":n4_1_1_0" dir="s" state="M"/>
    <connection from="n4_2_to_n4_1" to="n4_1_to_n4_0" fromLane="1" toLane="1" via=":n4_1_1_1" dir="s" state="M"/>
    <connection from="n4_2_to_n4_3" to="n4_3_to_n4_4" fromLane="0" toLane="0" via=":n4_3_3_0" dir="s" state="M"/>
    <connection from="n4_2_to_n4_3" to="n4_3_to_n4_4" fromLane="1" toLane="1" via=":n4_3_3_1" dir="s" state="M"/>
    <connection from="n4_2_to_n4_3" to="n4_3_to_n3_3" fromLane="1" toLane="1" via=":n4_3_5_0" dir="l" state="m"/>
    <connection from="n4_3_to_n3_3" to="n3_3_to_n3_4" fromLane="0" toLane="0" via=":n3_3_4_0" tl="n3_3" linkIndex="4" dir="r" state="o"/>
    <connection from="n4_3_to_n3_3" to="n3_3_to_n2_3" fromLane="0" toLane="0" via=":n3_3_5_0" tl="n3_3" linkIndex="5" dir="s" state="o"/>
    <connection from="n4_3_to_n3_3" to="n3_3_to_n2_3" fromLane="1" toLane="1" via=":n3_3_5_1" tl="n3_3" linkIndex="6" dir="s" state="o"/>
    <connection from="n4_3_to_n3_3" to="n3_3_to_n3_2" fromLane="1" toLane="1" via=":n3_3_7_0" tl="n3_3" linkIndex="7" dir="l" state="o"/>
    <connection from="n4_3_to_n4_2" to="n4_2_to_n3_2" fromLane="0" toLane="0" via=":n4_2_0_0" dir="r" state="M"/>
    <connection from="n4_3_to_n4_2" to="n4_2_to_n4_1" fromLane="0" toLane="0" via=":n4_2_1_0" dir="s" state="M"/>
    <connection from="n4_3_to_n4_2" to="n4_2_to_n4_1" fromLane="1" toLane="1" via=":n4_2_1_1" dir="s" state="M"/>
    <connection from="n4_3_to_n4_4" to="n4_4_to_n3_4" fromLane="0" toLane="0" via=":n4_4_0_0" dir="l" state="M"/>
    <connection from="n4_3_to_n4_4" to="n4_4_to_n3_4" fromLane="1" toLane="1" via=":n4_4_0_1" dir="l" state="M"/>
    <connection from="n4_4_to_n3_4" to="n3_4_to_n2_4" fromLane="0" toLane="0" via=":n3_4_0_0" dir="s" state="M"/>
    <connection from="n4_4_to_n3_4" to="n3_4_to_n2_4" fromLane="1" toLane="1" via=":n3_4_0_1" dir="s" state="M"/>
    <connection from="n4_4_to_n3_4" to="n3_4_to_n3_3" fromLane="1" toLane="1" via=":n3_4_2_0" dir="l" state="m"/>
    <connection from="n4_4_to_n4_3" to="n4_3_to_n3_3" fromLane="0" toLane="0" via=":n4_3_0_0" dir="r" state="M"/>
    <connection from="n4_4_to_n4_3" to="n4_3_to_n4_2" fromLane="0" toLane="0" via=":n4_3_1_0" dir="s" state="M"/>
    <connection from="n4_4_to_n4_3" to="n4_3_to_n4_2" fromLane="1" toLane="1" via=":n4_3_1_1" dir="s" state="M"/>

    <connection from=":n0_0_0" to="n0_0_to_n1_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_0_0" to="n0_0_to_n1_0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":n0_0_2" to="n0_0_to_n0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_0_2" to="n0_0_to_n0_1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":n0_1_0" to="n0_1_to_n0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_1_0" to="n0_1_to_n0_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n0_1_2" to="n0_1_to_n1_1" fromLane="0" toLane="1" via=":n0_1_8_0" dir="l" state="m"/>
    <connection from=":n0_1_8" to="n0_1_to_n1_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n0_1_3" to="n0_1_to_n0_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_1_4" to="n0_1_to_n0_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n0_1_5" to="n0_1_to_n1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_1_6" to="n0_1_to_n0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_1_6" to="n0_1_to_n0_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n0_2_0" to="n0_2_to_n0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_2_0" to="n0_2_to_n0_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n0_2_2" to="n0_2_to_n1_2" fromLane="0" toLane="1" via=":n0_2_8_0" dir="l" state="m"/>
    <connection from=":n0_2_8" to="n0_2_to_n1_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n0_2_3" to="n0_2_to_n0_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_2_4" to="n0_2_to_n0_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n0_2_5" to="n0_2_to_n1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_2_6" to="n0_2_to_n0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_2_6" to="n0_2_to_n0_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n0_3_0" to="n0_3_to_n0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_3_0" to="n0_3_to_n0_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n0_3_2" to="n0_3_to_n1_3" fromLane="0" toLane="1" via=":n0_3_8_0" dir="l" state="m"/>
    <connection from=":n0_3_8" to="n0_3_to_n1_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n0_3_3" to="n0_3_to_n0_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_3_4" to="n0_3_to_n0_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n0_3_5" to="n0_3_to_n1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_3_6" to="n0_3_to_n0_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_3_6" to="n0_3_to_n0_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n0_4_0" to="n0_4_to_n0_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_4_0" to="n0_4_to_n0_3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":n0_4_2" to="n0_4_to_n1_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_4_2" to="n0_4_to_n1_4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":n1_0_0" to="n1_0_to_n0_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_0_1" to="n1_0_to_n2_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_0_2" to="n1_0_to_n1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_0_3" to="n1_0_to_n0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0_3" to="n1_0_to_n0_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_0_5" to="n1_0_to_n2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0_5" to="n1_0_to_n2_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_0_7" to="n1_0_to_n1_1" fromLane="0" toLane="1" via=":n1_0_8_0" dir="l" state="m"/>
    <connection from=":n1_0_8" to="n1_0_to_n1_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_1_0" to="n1_1_to_n0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1_1" to="n1_1_to_n1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_1" to="n1_1_to_n1_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_1_3" to="n1_1_to_n2_1" fromLane="0" toLane="1" via=":n1_1_16_0" dir="l" state="m"/>
    <connection from=":n1_1_16" to="n1_1_to_n2_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_1_4" to="n1_1_to_n1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1_5" to="n1_1_to_n0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_5" to="n1_1_to_n0_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_1_7" to="n1_1_to_n1_0" fromLane="0" toLane="1" via=":n1_1_17_0" dir="l" state="m"/>
    <connection from=":n1_1_17" to="n1_1_to_n1_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_1_8" to="n1_1_to_n2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1_9" to="n1_1_to_n1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_9" to="n1_1_to_n1_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_1_11" to="n1_1_to_n0_1" fromLane="0" toLane="1" via=":n1_1_18_0" dir="l" state="m"/>
    <connection from=":n1_1_18" to="n1_1_to_n0_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_1_12" to="n1_1_to_n1_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1_13" to="n1_1_to_n2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_13" to="n1_1_to_n2_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_1_15" to="n1_1_to_n1_2" fromLane="0" toLane="1" via=":n1_1_19_0" dir="l" state="m"/>
    <connection from=":n1_1_19" to="n1_1_to_n1_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_2_0" to="n1_2_to_n0_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_2_1" to="n1_2_to_n1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2_1" to="n1_2_to_n1_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_2_3" to="n1_2_to_n2_2" fromLane="0" toLane="3" via=":n1_2_18_0" dir="l" state="m"/>
    <connection from=":n1_2_18" to="n1_2_to_n2_2" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":n1_2_4" to="n1_2_to_n1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_2_5" to="n1_2_to_n0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2_5" to="n1_2_to_n0_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_2_7" to="n1_2_to_n1_1" fromLane="0" toLane="1" via=":n1_2_19_0" dir="l" state="m"/>
    <connection from=":n1_2_19" to="n1_2_to_n1_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_2_8" to="n1_2_to_n2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_2_9" to="n1_2_to_n1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2_9" to="n1_2_to_n1_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_2_11" to="n1_2_to_n0_2" fromLane="0" toLane="1" via=":n1_2_20_0" dir="l" state="m"/>
    <connection from=":n1_2_20" to="n1_2_to_n0_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_2_12" to="n1_2_to_n1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_2_13" to="n1_2_to_n2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2_13" to="n1_2_to_n2_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_2_13" to="n1_2_to_n2_2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":n1_2_13" to="n1_2_to_n2_2" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":n1_2_17" to="n1_2_to_n1_3" fromLane="0" toLane="1" via=":n1_2_21_0" dir="l" state="m"/>
    <connection from=":n1_2_21" to="n1_2_to_n1_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_3_0" to="n1_3_to_n0_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_3_1" to="n1_3_to_n1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_3_1" to="n1_3_to_n1_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_3_3" to="n1_3_to_n2_3" fromLane="0" toLane="1" via=":n1_3_16_0" dir="l" state="m"/>
    <connection from=":n1_3_16" to="n1_3_to_n2_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_3_4" to="n1_3_to_n1_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_3_5" to="n1_3_to_n0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_3_5" to="n1_3_to_n0_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_3_7" to="n1_3_to_n1_2" fromLane="0" toLane="1" via=":n1_3_17_0" dir="l" state="m"/>
    <connection from=":n1_3_17" to="n1_3_to_n1_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_3_8" to="n1_3_to_n2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_3_9" to="n1_3_to_n1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_3_9" to="n1_3_to_n1_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_3_11" to="n1_3_to_n0_3" fromLane="0" toLane="1" via=":n1_3_18_0" dir="l" state="m"/>
    <connection from=":n1_3_18" to="n1_3_to_n0_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_3_12" to="n1_3_to_n1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_3_13" to="n1_3_to_n2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_3_13" to="n1_3_to_n2_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_3_15" to="n1_3_to_n1_4" fromLane="0" toLane="1" via=":n1_3_19_0" dir="l" state="m"/>
    <connection from=":n1_3_19" to="n1_3_to_n1_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_4_0" to="n1_4_to_n0_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_4_0" to="n1_4_to_n0_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n1_4_2" to="n1_4_to_n1_3" fromLane="0" toLane="1" via=":n1_4_8_0" dir="l" state="m"/>
    <connection from=":n1_4_8" to="n1_4_to_n1_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_4_3" to="n1_4_to_n2_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_4_4" to="n1_4_to_n0_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_4_5" to="n1_4_to_n1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_4_6" to="n1_4_to_n2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_4_6" to="n1_4_to_n2_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_0_0" to="n2_0_to_n1_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_0_1" to="n2_0_to_n3_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_0_2" to="n2_0_to_n2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_0_3" to="n2_0_to_n1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0_3" to="n2_0_to_n1_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_0_5" to="n2_0_to_n3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0_5" to="n2_0_to_n3_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_0_7" to="n2_0_to_n2_1" fromLane="0" toLane="1" via=":n2_0_8_0" dir="l" state="m"/>
    <connection from=":n2_0_8" to="n2_0_to_n2_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_1_0" to="n2_1_to_n1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_1" to="n2_1_to_n2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_1" to="n2_1_to_n2_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_1_3" to="n2_1_to_n3_1" fromLane="0" toLane="1" via=":n2_1_16_0" dir="l" state="m"/>
    <connection from=":n2_1_16" to="n2_1_to_n3_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_1_4" to="n2_1_to_n2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_5" to="n2_1_to_n1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_5" to="n2_1_to_n1_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_1_7" to="n2_1_to_n2_0" fromLane="0" toLane="1" via=":n2_1_17_0" dir="l" state="m"/>
    <connection from=":n2_1_17" to="n2_1_to_n2_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_1_8" to="n2_1_to_n3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_9" to="n2_1_to_n2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_9" to="n2_1_to_n2_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_1_11" to="n2_1_to_n1_1" fromLane="0" toLane="1" via=":n2_1_18_0" dir="l" state="m"/>
    <connection from=":n2_1_18" to="n2_1_to_n1_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_1_12" to="n2_1_to_n2_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_13" to="n2_1_to_n3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_13" to="n2_1_to_n3_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_1_15" to="n2_1_to_n2_2" fromLane="0" toLane="1" via=":n2_1_19_0" dir="l" state="m"/>
    <connection from=":n2_1_19" to="n2_1_to_n2_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_2_0" to="n2_2_to_n1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_1" to="n2_2_to_n2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_1" to="n2_2_to_n2_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_2_3" to="n2_2_to_n3_2" fromLane="0" toLane="1" via=":n2_2_16_0" dir="l" state="m"/>
    <connection from=":n2_2_16" to="n2_2_to_n3_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_2_4" to="n2_2_to_n2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_5" to="n2_2_to_n1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_5" to="n2_2_to_n1_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_2_7" to="n2_2_to_n2_1" fromLane="0" toLane="1" via=":n2_2_17_0" dir="l" state="m"/>
    <connection from=":n2_2_17" to="n2_2_to_n2_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_2_8" to="n2_2_to_n3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_9" to="n2_2_to_n2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_9" to="n2_2_to_n2_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_2_11" to="n2_2_to_n1_2" fromLane="0" toLane="1" via=":n2_2_18_0" dir="l" state="m"/>
    <connection from=":n2_2_18" to="n2_2_to_n1_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_2_12" to="n2_2_to_n2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_13" to="n2_2_to_n3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_13" to="n2_2_to_n3_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_2_15" to="n2_2_to_n2_3" fromLane="0" toLane="1" via=":n2_2_19_0" dir="l" state="m"/>
    <connection from=":n2_2_19" to="n2_2_to_n2_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_3_0" to="n2_3_to_n1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3_1" to="n2_3_to_n2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_3_1" to="n2_3_to_n2_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_3_3" to="n2_3_to_n3_3" fromLane="0" toLane="1" via=":n2_3_16_0" dir="l" state="m"/>
    <connection from=":n2_3_16" to="n2_3_to_n3_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_3_4" to="n2_3_to_n2_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3_5" to="n2_3_to_n1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_3_5" to="n2_3_to_n1_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_3_7" to="n2_3_to_n2_2" fromLane="0" toLane="1" via=":n2_3_17_0" dir="l" state="m"/>
    <connection from=":n2_3_17" to="n2_3_to_n2_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_3_8" to="n2_3_to_n3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3_9" to="n2_3_to_n2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_3_9" to="n2_3_to_n2_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_3_11" to="n2_3_to_n1_3" fromLane="0" toLane="1" via=":n2_3_18_0" dir="l" state="m"/>
    <connection from=":n2_3_18" to="n2_3_to_n1_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_3_12" to="n2_3_to_n2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3_13" to="n2_3_to_n3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_3_13" to="n2_3_to_n3_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_3_15" to="n2_3_to_n2_4" fromLane="0" toLane="1" via=":n2_3_19_0" dir="l" state="m"/>
    <connection from=":n2_3_19" to="n2_3_to_n2_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_4_0" to="n2_4_to_n1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_4_0" to="n2_4_to_n1_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_4_2" to="n2_4_to_n2_3" fromLane="0" toLane="1" via=":n2_4_8_0" dir="l" state="m"/>
    <connection from=":n2_4_8" to="n2_4_to_n2_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_4_3" to="n2_4_to_n3_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_4_4" to="n2_4_to_n1_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_4_5" to="n2_4_to_n2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_4_6" to="n2_4_to_n3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_4_6" to="n2_4_to_n3_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_0_0" to="n3_0_to_n2_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_0_1" to="n3_0_to_n4_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_0_2" to="n3_0_to_n3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_0_3" to="n3_0_to_n2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0_3" to="n3_0_to_n2_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_0_5" to="n3_0_to_n4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0_5" to="n3_0_to_n4_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_0_7" to="n3_0_to_n3_1" fromLane="0" toLane="1" via=":n3_0_8_0" dir="l" state="m"/>
    <connection from=":n3_0_8" to="n3_0_to_n3_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_1_0" to="n3_1_to_n2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_1" to="n3_1_to_n3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_1" to="n3_1_to_n3_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_1_3" to="n3_1_to_n4_1" fromLane="0" toLane="1" via=":n3_1_16_0" dir="l" state="m"/>
    <connection from=":n3_1_16" to="n3_1_to_n4_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_1_4" to="n3_1_to_n3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_5" to="n3_1_to_n2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_5" to="n3_1_to_n2_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_1_7" to="n3_1_to_n3_0" fromLane="0" toLane="1" via=":n3_1_17_0" dir="l" state="m"/>
    <connection from=":n3_1_17" to="n3_1_to_n3_0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_1_8" to="n3_1_to_n4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_9" to="n3_1_to_n3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_9" to="n3_1_to_n3_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_1_11" to="n3_1_to_n2_1" fromLane="0" toLane="1" via=":n3_1_18_0" dir="l" state="m"/>
    <connection from=":n3_1_18" to="n3_1_to_n2_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_1_12" to="n3_1_to_n3_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_13" to="n3_1_to_n4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_13" to="n3_1_to_n4_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_1_15" to="n3_1_to_n3_2" fromLane="0" toLane="1" via=":n3_1_19_0" dir="l" state="m"/>
    <connection from=":n3_1_19" to="n3_1_to_n3_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_2_0" to="n3_2_to_n2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_1" to="n3_2_to_n3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_1" to="n3_2_to_n3_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_2_3" to="n3_2_to_n4_2" fromLane="0" toLane="1" via=":n3_2_16_0" dir="l" state="m"/>
    <connection from=":n3_2_16" to="n3_2_to_n4_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_2_4" to="n3_2_to_n3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_5" to="n3_2_to_n2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_5" to="n3_2_to_n2_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_2_7" to="n3_2_to_n3_1" fromLane="0" toLane="1" via=":n3_2_17_0" dir="l" state="m"/>
    <connection from=":n3_2_17" to="n3_2_to_n3_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_2_8" to="n3_2_to_n4_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_9" to="n3_2_to_n3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_9" to="n3_2_to_n3_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_2_11" to="n3_2_to_n2_2" fromLane="0" toLane="1" via=":n3_2_18_0" dir="l" state="m"/>
    <connection from=":n3_2_18" to="n3_2_to_n2_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_2_12" to="n3_2_to_n3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_13" to="n3_2_to_n4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_13" to="n3_2_to_n4_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_2_15" to="n3_2_to_n3_3" fromLane="0" toLane="1" via=":n3_2_19_0" dir="l" state="m"/>
    <connection from=":n3_2_19" to="n3_2_to_n3_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_3_0" to="n3_3_to_n2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3_1" to="n3_3_to_n3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_3_1" to="n3_3_to_n3_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_3_3" to="n3_3_to_n4_3" fromLane="0" toLane="1" via=":n3_3_16_0" dir="l" state="m"/>
    <connection from=":n3_3_16" to="n3_3_to_n4_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_3_4" to="n3_3_to_n3_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3_5" to="n3_3_to_n2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_3_5" to="n3_3_to_n2_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_3_7" to="n3_3_to_n3_2" fromLane="0" toLane="1" via=":n3_3_17_0" dir="l" state="m"/>
    <connection from=":n3_3_17" to="n3_3_to_n3_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_3_8" to="n3_3_to_n4_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3_9" to="n3_3_to_n3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_3_9" to="n3_3_to_n3_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_3_11" to="n3_3_to_n2_3" fromLane="0" toLane="1" via=":n3_3_18_0" dir="l" state="m"/>
    <connection from=":n3_3_18" to="n3_3_to_n2_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_3_12" to="n3_3_to_n3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3_13" to="n3_3_to_n4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_3_13" to="n3_3_to_n4_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_3_15" to="n3_3_to_n3_4" fromLane="0" toLane="1" via=":n3_3_19_0" dir="l" state="m"/>
    <connection from=":n3_3_19" to="n3_3_to_n3_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_4_0" to="n3_4_to_n2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_4_0" to="n3_4_to_n2_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_4_2" to="n3_4_to_n3_3" fromLane="0" toLane="1" via=":n3_4_8_0" dir="l" state="m"/>
    <connection from=":n3_4_8" to="n3_4_to_n3_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_4_3" to="n3_4_to_n4_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_4_4" to="n3_4_to_n2_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n3_4_5" to="n3_4_to_n3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_4_6" to="n3_4_to_n4_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_4_6" to="n3_4_to_n4_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n4_0_0" to="n4_0_to_n3_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_0_0" to="n4_0_to_n3_0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":n4_0_2" to="n4_0_to_n4_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_0_2" to="n4_0_to_n4_1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":n4_1_0" to="n4_1_to_n3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_1_1" to="n4_1_to_n4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_1_1" to="n4_1_to_n4_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n4_1_3" to="n4_1_to_n4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_1_3" to="n4_1_to_n4_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n4_1_5" to="n4_1_to_n3_1" fromLane="0" toLane="1" via=":n4_1_8_0" dir="l" state="m"/>
    <connection from=":n4_1_8" to="n4_1_to_n3_1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n4_1_6" to="n4_1_to_n4_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_1_7" to="n4_1_to_n4_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n4_2_0" to="n4_2_to_n3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_2_1" to="n4_2_to_n4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_2_1" to="n4_2_to_n4_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n4_2_3" to="n4_2_to_n4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_2_3" to="n4_2_to_n4_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n4_2_5" to="n4_2_to_n3_2" fromLane="0" toLane="1" via=":n4_2_8_0" dir="l" state="m"/>
    <connection from=":n4_2_8" to="n4_2_to_n3_2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n4_2_6" to="n4_2_to_n4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_2_7" to="n4_2_to_n4_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n4_3_0" to="n4_3_to_n3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_3_1" to="n4_3_to_n4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_3_1" to="n4_3_to_n4_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n4_3_3" to="n4_3_to_n4_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_3_3" to="n4_3_to_n4_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n4_3_5" to="n4_3_to_n3_3" fromLane="0" toLane="1" via=":n4_3_8_0" dir="l" state="m"/>
    <connection from=":n4_3_8" to="n4_3_to_n3_3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n4_3_6" to="n4_3_to_n4_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_3_7" to="n4_3_to_n4_4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n4_4_0" to="n4_4_to_n3_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_4_0" to="n4_4_to_n3_4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":n4_4_2" to="n4_4_to_n4_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_4_2" to="n4_4_to_n4_3" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
