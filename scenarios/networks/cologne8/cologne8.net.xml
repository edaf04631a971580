<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 5/27/2021 11:43:32 AM by Eclipse SUMO netedit Version 1.9.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="C:\Users\James\Desktop\cologne\cologne8.net.xml"/>
    </input>

    <output>
        <output-file value="C:\Users\James\Desktop\cologne\cologne8.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
        <lefthand value="false"/>
    </processing>

    <junctions>
        <no-internal-links value="false"/>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="0"/>
        <junctions.limit-turn-speed value="-1"/>
        <rectangular-lane-cut value="false"/>
    </junctions>

    <pedestrian>
        <walkingareas value="false"/>
    </pedestrian>

    <report>
        <aggregate-warnings value="5"/>
    </report>

</configuration>
-->

<net version="1.9" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-342498.65,-5630866.92" convBoundary="13565.01,16795.57,14657.34,18337.23" origBoundary="6.166558,50.735925,7.295276,51.840721" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.bridleway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.bus_guideway" priority="1" numLanes="1" speed="13.89" allow="bus" oneway="1"/>
    <type id="highway.cycleway" priority="1" numLanes="1" speed="8.33" allow="bicycle" oneway="1" width="1.00"/>
    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.ford" priority="1" numLanes="1" speed="2.78" allow="army" oneway="1"/>
    <type id="highway.living_street" priority="3" numLanes="1" speed="2.78" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.motorway" priority="13" numLanes="2" speed="27.78" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="12" numLanes="1" speed="16.67" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.path" priority="1" numLanes="1" speed="2.78" allow="pedestrian bicycle" oneway="1" width="2.00"/>
    <type id="highway.pedestrian" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.primary" priority="9" numLanes="2" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.primary_link" priority="8" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.primary|railway.tram" priority="15" numLanes="2" speed="13.89" disallow="rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.raceway" priority="14" numLanes="2" speed="83.33" allow="vip" oneway="1"/>
    <type id="highway.residential" priority="4" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.secondary" priority="7" numLanes="2" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.secondary_link" priority="6" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.service" priority="2" numLanes="1" speed="5.56" allow="pedestrian delivery bicycle" oneway="1"/>
    <type id="highway.services" priority="1" numLanes="1" speed="8.33" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.service|railway.rail" priority="15" numLanes="1" speed="83.33" allow="pedestrian delivery bicycle rail rail_electric" oneway="1"/>
    <type id="highway.stairs" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.step" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.steps" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.tertiary" priority="6" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.tertiary_link" priority="5" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.tertiary|railway.tram" priority="15" numLanes="1" speed="13.89" disallow="rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.track" priority="1" numLanes="1" speed="5.56" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.trunk" priority="11" numLanes="2" speed="13.89" disallow="pedestrian bicycle tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.trunk_link" priority="10" numLanes="1" speed="13.89" disallow="pedestrian bicycle tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.unclassified" priority="5" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.unsurfaced" priority="1" numLanes="1" speed="8.33" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="railway.light_rail" priority="15" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.preserved" priority="15" numLanes="1" speed="27.78" allow="rail" oneway="1"/>
    <type id="railway.rail" priority="15" numLanes="1" speed="83.33" allow="rail rail_electric" oneway="1"/>
    <type id="railway.subway" priority="15" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.tram" priority="15" numLanes="1" speed="13.89" allow="tram" oneway="1"/>

    <edge id=":1679948677_0" function="internal">
        <lane id=":1679948677_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="14595.03,17240.95 14593.66,17240.50 14593.06,17239.84 14593.23,17238.96 14594.17,17237.87"/>
    </edge>
    <edge id=":1679948681_0" function="internal">
        <lane id=":1679948681_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.02" shape="14174.16,17237.30 14173.50,17229.30"/>
    </edge>
    <edge id=":1679948681_1" function="internal">
        <lane id=":1679948681_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14174.16,17237.30 14174.85,17236.04 14175.61,17235.57"/>
    </edge>
    <edge id=":1679948681_5" function="internal">
        <lane id=":1679948681_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14175.61,17235.57 14176.44,17235.89 14177.35,17237.02"/>
    </edge>
    <edge id=":1679948681_2" function="internal">
        <lane id=":1679948681_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.37" shape="14176.70,17229.07 14177.38,17231.47 14178.59,17232.90 14179.82,17234.34 14180.53,17236.74"/>
        <lane id=":1679948681_2_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.37" shape="14176.70,17229.07 14177.35,17237.02"/>
    </edge>
    <edge id=":1679948681_4" function="internal">
        <lane id=":1679948681_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14176.70,17229.07 14175.99,17230.32 14175.22,17230.78"/>
    </edge>
    <edge id=":1679948681_6" function="internal">
        <lane id=":1679948681_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14175.22,17230.78 14174.39,17230.44 14173.50,17229.30"/>
    </edge>
    <edge id=":2340562483_0" function="internal">
        <lane id=":2340562483_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="3.15" shape="14648.00,17225.97 14647.81,17225.09 14647.40,17224.56 14646.75,17224.39 14645.87,17224.56"/>
    </edge>
    <edge id=":2340562483_1" function="internal">
        <lane id=":2340562483_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14648.00,17225.97 14648.72,17224.72 14649.49,17224.28 14650.32,17224.62 14651.19,17225.77"/>
    </edge>
    <edge id=":2340562483_2" function="internal">
        <lane id=":2340562483_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.44" shape="14644.80,17221.55 14647.45,17221.01 14649.39,17221.54 14650.64,17223.13 14651.19,17225.77"/>
    </edge>
    <edge id=":2340562483_3" function="internal">
        <lane id=":2340562483_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="14644.80,17221.55 14646.20,17221.90 14646.84,17222.52 14646.73,17223.41 14645.87,17224.56"/>
    </edge>
    <edge id=":247379907_0" function="internal">
        <lane id=":247379907_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="21.93" shape="14064.92,18084.58 14061.48,18081.27 14057.03,18078.96 14051.55,18077.65 14045.05,18077.34"/>
    </edge>
    <edge id=":247379907_1" function="internal">
        <lane id=":247379907_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="28.54" shape="14064.92,18084.58 14061.35,18079.93 14056.26,18073.23 14051.24,18066.49 14047.88,18061.69"/>
    </edge>
    <edge id=":247379907_2" function="internal">
        <lane id=":247379907_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="8.63" shape="14064.92,18084.58 14061.24,18078.47 14061.12,18076.98"/>
    </edge>
    <edge id=":247379907_3" function="internal">
        <lane id=":247379907_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14064.92,18084.58 14064.82,18083.14 14065.21,18082.34"/>
    </edge>
    <edge id=":247379907_18" function="internal">
        <lane id=":247379907_18_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="13.31" shape="14061.12,18076.98 14060.89,18074.08 14063.87,18071.40 14070.19,18070.43"/>
    </edge>
    <edge id=":247379907_19" function="internal">
        <lane id=":247379907_19_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14065.21,18082.34 14066.09,18082.17 14067.45,18082.63"/>
    </edge>
    <edge id=":247379907_4" function="internal">
        <lane id=":247379907_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.40" shape="14070.27,18076.83 14067.40,18077.23 14065.97,18078.33 14065.99,18080.13 14067.45,18082.63"/>
    </edge>
    <edge id=":247379907_5" function="internal">
        <lane id=":247379907_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="25.24" shape="14070.27,18076.83 14045.05,18077.34"/>
        <lane id=":247379907_5_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="25.24" shape="14070.23,18073.63 14044.97,18074.14"/>
    </edge>
    <edge id=":247379907_7" function="internal">
        <lane id=":247379907_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.09" shape="14070.23,18073.63 14063.34,18072.96 14061.31,18072.21"/>
    </edge>
    <edge id=":247379907_8" function="internal">
        <lane id=":247379907_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14070.23,18073.63 14069.02,18072.85 14068.61,18072.05"/>
    </edge>
    <edge id=":247379907_20" function="internal">
        <lane id=":247379907_20_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="17.44" shape="14061.31,18072.21 14057.32,18070.74 14052.17,18066.99 14047.88,18061.69"/>
    </edge>
    <edge id=":247379907_21" function="internal">
        <lane id=":247379907_21_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14068.61,18072.05 14069.00,18071.25 14070.19,18070.43"/>
    </edge>
    <edge id=":247379907_9" function="internal">
        <lane id=":247379907_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="21.96" shape="14050.44,18059.75 14053.50,18063.10 14057.80,18065.46 14063.35,18066.84 14070.14,18067.23"/>
    </edge>
    <edge id=":247379907_10" function="internal">
        <lane id=":247379907_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="28.52" shape="14050.44,18059.75 14053.80,18064.55 14058.81,18071.29 14063.89,18077.98 14067.45,18082.63"/>
    </edge>
    <edge id=":247379907_11" function="internal">
        <lane id=":247379907_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="7.71" shape="14050.44,18059.75 14053.43,18065.90 14053.45,18066.77"/>
    </edge>
    <edge id=":247379907_12" function="internal">
        <lane id=":247379907_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14050.44,18059.75 14050.53,18061.20 14050.13,18062.00"/>
    </edge>
    <edge id=":247379907_22" function="internal">
        <lane id=":247379907_22_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="13.34" shape="14053.45,18066.77 14053.52,18070.35 14050.69,18073.09 14044.97,18074.14"/>
    </edge>
    <edge id=":247379907_23" function="internal">
        <lane id=":247379907_23_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14050.13,18062.00 14049.25,18062.17 14047.88,18061.69"/>
    </edge>
    <edge id=":247379907_13" function="internal">
        <lane id=":247379907_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.34" shape="14044.79,18067.74 14047.54,18067.29 14048.97,18066.14 14049.08,18064.27 14047.88,18061.69"/>
    </edge>
    <edge id=":247379907_14" function="internal">
        <lane id=":247379907_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="25.33" shape="14044.79,18067.74 14070.14,18067.23"/>
        <lane id=":247379907_14_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="25.33" shape="14044.88,18070.94 14070.19,18070.43"/>
    </edge>
    <edge id=":247379907_16" function="internal">
        <lane id=":247379907_16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="8.87" shape="14044.88,18070.94 14051.29,18071.53 14053.57,18072.37"/>
    </edge>
    <edge id=":247379907_17" function="internal">
        <lane id=":247379907_17_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14044.88,18070.94 14046.10,18071.71 14046.52,18072.49"/>
    </edge>
    <edge id=":247379907_24" function="internal">
        <lane id=":247379907_24_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="17.55" shape="14053.57,18072.37 14057.19,18073.68 14062.58,18077.38 14067.45,18082.63"/>
    </edge>
    <edge id=":247379907_25" function="internal">
        <lane id=":247379907_25_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14046.52,18072.49 14046.14,18073.31 14044.97,18074.14"/>
    </edge>
    <edge id=":247379910_0" function="internal">
        <lane id=":247379910_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14295.12,18337.07 14294.45,18338.34 14293.69,18338.82 14292.85,18338.50 14291.94,18337.39"/>
    </edge>
    <edge id=":247380547_0" function="internal">
        <lane id=":247380547_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.26" shape="14050.31,17402.14 14039.05,17402.32"/>
    </edge>
    <edge id=":247380547_1" function="internal">
        <lane id=":247380547_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.04" shape="14044.28,17396.59 14044.15,17399.10 14043.24,17400.89 14041.54,17401.96 14039.05,17402.32"/>
    </edge>
    <edge id=":247380550_0" function="internal">
        <lane id=":247380550_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="8.46" shape="13961.27,16963.35 13962.98,16962.76 13964.53,16963.25 13965.90,16964.84 13967.10,16967.51"/>
    </edge>
    <edge id=":247380550_1" function="internal">
        <lane id=":247380550_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13961.27,16963.35 13962.71,16963.39 13963.47,16963.85 13963.56,16964.74 13962.97,16966.06"/>
    </edge>
    <edge id=":247380551_0" function="internal">
        <lane id=":247380551_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.04" shape="14030.75,17210.83 14028.36,17211.45 14026.73,17212.68 14025.88,17214.54 14025.80,17217.03"/>
    </edge>
    <edge id=":247380551_1" function="internal">
        <lane id=":247380551_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.27" shape="14030.75,17210.83 14019.55,17212.14"/>
    </edge>
    <edge id=":247380551_2" function="internal">
        <lane id=":247380551_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14030.75,17210.83 14029.47,17210.17 14028.98,17209.41"/>
    </edge>
    <edge id=":247380551_9" function="internal">
        <lane id=":247380551_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14028.98,17209.41 14029.29,17208.58 14030.40,17207.65"/>
    </edge>
    <edge id=":247380551_3" function="internal">
        <lane id=":247380551_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.25" shape="14023.88,17202.69 14024.62,17205.09 14025.95,17206.72 14027.88,17207.57 14030.40,17207.65"/>
    </edge>
    <edge id=":247380551_4" function="internal">
        <lane id=":247380551_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.47" shape="14023.88,17202.69 14025.80,17217.03"/>
    </edge>
    <edge id=":247380551_5" function="internal">
        <lane id=":247380551_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.78" shape="14023.88,17202.69 14024.13,17206.56 14023.49,17209.42 14021.97,17211.28 14019.55,17212.14"/>
    </edge>
    <edge id=":247380551_6" function="internal">
        <lane id=":247380551_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.32" shape="14019.16,17208.96 14030.40,17207.65"/>
    </edge>
    <edge id=":247380551_7" function="internal">
        <lane id=":247380551_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.13" shape="14019.16,17208.96 14021.71,17209.20 14022.98,17210.13"/>
    </edge>
    <edge id=":247380551_8" function="internal">
        <lane id=":247380551_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14019.16,17208.96 14020.45,17209.61 14020.95,17210.36"/>
    </edge>
    <edge id=":247380551_10" function="internal">
        <lane id=":247380551_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="7.66" shape="14022.98,17210.13 14023.66,17210.63 14025.03,17213.24 14025.80,17217.03"/>
    </edge>
    <edge id=":247380551_11" function="internal">
        <lane id=":247380551_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14020.95,17210.36 14020.65,17211.20 14019.55,17212.14"/>
    </edge>
    <edge id=":252015689_0" function="internal">
        <lane id=":252015689_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="4.67" shape="13685.91,17442.75 13684.88,17443.75 13684.01,17443.97 13683.31,17443.41 13682.79,17442.07"/>
    </edge>
    <edge id=":252016270_0" function="internal">
        <lane id=":252016270_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.17" shape="13891.69,17140.80 13890.98,17138.44 13889.66,17136.86 13887.73,17136.05 13885.18,17136.02"/>
    </edge>
    <edge id=":252016270_1" function="internal">
        <lane id=":252016270_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.29" shape="13891.69,17140.80 13891.21,17137.66 13890.76,17135.23 13890.20,17132.82 13889.40,17129.75"/>
    </edge>
    <edge id=":252016270_2" function="internal">
        <lane id=":252016270_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="8.89" shape="13891.69,17140.80 13891.68,17138.35 13892.47,17136.51 13894.03,17135.26 13896.39,17134.61"/>
    </edge>
    <edge id=":252016271_0" function="internal">
        <lane id=":252016271_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="8.48" shape="13805.47,17145.87 13803.10,17146.44 13801.36,17147.50 13800.24,17149.05 13799.76,17151.08"/>
    </edge>
    <edge id=":252016271_1" function="internal">
        <lane id=":252016271_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="11.49" shape="13805.47,17145.87 13801.74,17145.94 13799.15,17145.08 13797.70,17143.29 13797.40,17140.58"/>
    </edge>
    <edge id=":252016271_2" function="internal">
        <lane id=":252016271_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.26" shape="13800.59,17140.85 13799.76,17151.08"/>
    </edge>
    <edge id=":252016271_3" function="internal">
        <lane id=":252016271_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13800.59,17140.85 13799.69,17141.98 13798.86,17142.31"/>
    </edge>
    <edge id=":252016271_6" function="internal">
        <lane id=":252016271_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13798.86,17142.31 13798.10,17141.84 13797.40,17140.58"/>
    </edge>
    <edge id=":252016271_4" function="internal">
        <lane id=":252016271_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.29" shape="13796.56,17150.84 13797.40,17140.58"/>
    </edge>
    <edge id=":252016271_5" function="internal">
        <lane id=":252016271_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13796.56,17150.84 13797.45,17149.70 13798.28,17149.37"/>
    </edge>
    <edge id=":252016271_7" function="internal">
        <lane id=":252016271_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13798.28,17149.37 13799.05,17149.83 13799.76,17151.08"/>
    </edge>
    <edge id=":252016273_0" function="internal">
        <lane id=":252016273_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.04" shape="13922.92,17390.55 13920.41,17390.61 13918.60,17391.47 13917.48,17393.14 13917.05,17395.62"/>
    </edge>
    <edge id=":252016273_1" function="internal">
        <lane id=":252016273_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.46" shape="13922.92,17390.55 13908.54,17389.02"/>
    </edge>
    <edge id=":252016273_2" function="internal">
        <lane id=":252016273_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.15" shape="13922.92,17390.55 13919.70,17389.80 13917.36,17388.43 13915.90,17386.44 13915.32,17383.83"/>
    </edge>
    <edge id=":252016273_3" function="internal">
        <lane id=":252016273_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.45" shape="13913.85,17395.53 13913.58,17392.87 13912.60,17390.90 13910.92,17389.61 13908.54,17389.02"/>
    </edge>
    <edge id=":252016273_4" function="internal">
        <lane id=":252016273_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.82" shape="13913.85,17395.53 13914.17,17392.30 13914.73,17389.68 13915.21,17387.06 13915.32,17383.83"/>
    </edge>
    <edge id=":252016273_5" function="internal">
        <lane id=":252016273_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13913.85,17395.53 13914.68,17394.35 13915.49,17393.97 13916.28,17394.39 13917.05,17395.62"/>
    </edge>
    <edge id=":252016274_0" function="internal">
        <lane id=":252016274_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.04" shape="13904.59,17232.05 13904.02,17229.62 13902.81,17228.00 13900.95,17227.21 13898.45,17227.23"/>
    </edge>
    <edge id=":252016274_1" function="internal">
        <lane id=":252016274_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.49" shape="13904.59,17232.05 13902.91,17217.66"/>
    </edge>
    <edge id=":252016274_2" function="internal">
        <lane id=":252016274_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.82" shape="13904.59,17232.05 13904.59,17228.13 13905.36,17225.23 13906.91,17223.36 13909.24,17222.53"/>
    </edge>
    <edge id=":252016274_3" function="internal">
        <lane id=":252016274_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.27" shape="13909.62,17225.70 13898.45,17227.23"/>
    </edge>
    <edge id=":252016274_4" function="internal">
        <lane id=":252016274_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="3.92" shape="13909.62,17225.70 13907.16,17225.44 13906.00,17224.59"/>
    </edge>
    <edge id=":252016274_5" function="internal">
        <lane id=":252016274_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="13909.62,17225.70 13908.33,17225.05 13907.84,17224.30"/>
    </edge>
    <edge id=":252016274_9" function="internal">
        <lane id=":252016274_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="7.78" shape="13906.00,17224.59 13905.22,17224.02 13903.81,17221.42 13902.91,17217.66"/>
    </edge>
    <edge id=":252016274_10" function="internal">
        <lane id=":252016274_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="13907.84,17224.30 13908.14,17223.46 13909.24,17222.53"/>
    </edge>
    <edge id=":252016274_6" function="internal">
        <lane id=":252016274_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.22" shape="13897.96,17224.07 13900.43,17223.34 13902.08,17222.03 13902.91,17220.13 13902.91,17217.66"/>
    </edge>
    <edge id=":252016274_7" function="internal">
        <lane id=":252016274_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.38" shape="13897.96,17224.07 13909.24,17222.53"/>
    </edge>
    <edge id=":252016274_8" function="internal">
        <lane id=":252016274_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="13897.96,17224.07 13899.27,17224.68 13899.79,17225.41"/>
    </edge>
    <edge id=":252016274_11" function="internal">
        <lane id=":252016274_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="13899.79,17225.41 13899.52,17226.26 13898.45,17227.23"/>
    </edge>
    <edge id=":252016275_0" function="internal">
        <lane id=":252016275_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13838.68,17057.90 13837.24,17058.02 13836.43,17057.65 13836.24,17056.77 13836.68,17055.40"/>
    </edge>
    <edge id=":252016277_0" function="internal">
        <lane id=":252016277_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.14" shape="13866.21,17043.55 13865.17,17041.08 13863.70,17039.89 13861.81,17039.98 13859.50,17041.34"/>
    </edge>
    <edge id=":252016277_1" function="internal">
        <lane id=":252016277_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.80" shape="13866.21,17043.55 13865.54,17039.90 13865.63,17036.86 13866.50,17034.42 13868.14,17032.59"/>
    </edge>
    <edge id=":252016277_2" function="internal">
        <lane id=":252016277_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.35" shape="13857.51,17038.84 13860.26,17036.97 13862.80,17035.68 13865.35,17034.40 13868.14,17032.59"/>
    </edge>
    <edge id=":252016277_3" function="internal">
        <lane id=":252016277_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13857.51,17038.84 13858.95,17038.72 13859.76,17039.09 13859.95,17039.97 13859.50,17041.34"/>
    </edge>
    <edge id=":252016278_0" function="internal">
        <lane id=":252016278_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.46" shape="13944.06,16977.97 13940.40,16979.60 13937.17,16979.62 13934.37,16978.01 13931.99,16974.80"/>
    </edge>
    <edge id=":252016278_1" function="internal">
        <lane id=":252016278_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13944.06,16977.97 13942.62,16977.94 13941.85,16977.47 13941.76,16976.58 13942.35,16975.27"/>
    </edge>
    <edge id=":252016278_2" function="internal">
        <lane id=":252016278_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.04" shape="13934.81,16973.28 13936.30,16975.29 13938.05,16976.29 13940.07,16976.28 13942.35,16975.27"/>
    </edge>
    <edge id=":252016278_3" function="internal">
        <lane id=":252016278_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13934.81,16973.28 13934.67,16974.72 13934.16,16975.45 13933.27,16975.47 13931.99,16974.80"/>
    </edge>
    <edge id=":252016278_4" function="internal">
        <lane id=":252016278_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.01" shape="13931.34,16984.80 13932.99,16982.96 13933.65,16980.68 13933.32,16977.96 13931.99,16974.80"/>
    </edge>
    <edge id=":252016278_5" function="internal">
        <lane id=":252016278_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.56" shape="13931.34,16984.80 13942.35,16975.27"/>
    </edge>
    <edge id=":252016280_0" function="internal">
        <lane id=":252016280_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.91" shape="13946.55,16844.30 13947.35,16844.47 13947.86,16844.85 13948.08,16845.45 13948.01,16846.27"/>
    </edge>
    <edge id=":252016281_0" function="internal">
        <lane id=":252016281_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.03" shape="13832.21,16883.61 13829.72,16883.54 13827.84,16884.29 13826.56,16885.87 13825.87,16888.26"/>
    </edge>
    <edge id=":252016281_1" function="internal">
        <lane id=":252016281_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="11.75" shape="13832.21,16883.61 13828.44,16882.62 13825.84,16881.15 13824.42,16879.19 13824.19,16876.75"/>
    </edge>
    <edge id=":252016281_2" function="internal">
        <lane id=":252016281_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.19" shape="13827.36,16877.17 13825.87,16888.26"/>
    </edge>
    <edge id=":252016281_3" function="internal">
        <lane id=":252016281_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13827.36,16877.17 13826.41,16878.25 13825.57,16878.55"/>
    </edge>
    <edge id=":252016281_6" function="internal">
        <lane id=":252016281_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13825.57,16878.55 13824.82,16878.05 13824.19,16876.75"/>
    </edge>
    <edge id=":252016281_4" function="internal">
        <lane id=":252016281_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.18" shape="13822.70,16887.83 13824.19,16876.75"/>
    </edge>
    <edge id=":252016281_5" function="internal">
        <lane id=":252016281_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13822.70,16887.83 13823.66,16886.75 13824.51,16886.46"/>
    </edge>
    <edge id=":252016281_7" function="internal">
        <lane id=":252016281_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13824.51,16886.46 13825.24,16886.97 13825.87,16888.26"/>
    </edge>
    <edge id=":252016282_0" function="internal">
        <lane id=":252016282_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.41" shape="13936.31,16895.95 13935.83,16899.09 13935.81,16901.62 13935.79,16904.15 13935.33,16907.30"/>
    </edge>
    <edge id=":252016282_1" function="internal">
        <lane id=":252016282_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="10.53" shape="13936.31,16895.95 13935.31,16898.22 13933.57,16899.66 13931.09,16900.28 13927.87,16900.07"/>
    </edge>
    <edge id=":252016282_2" function="internal">
        <lane id=":252016282_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.04" shape="13932.21,16906.58 13932.41,16904.10 13931.75,16902.18 13930.24,16900.84 13927.87,16900.07"/>
    </edge>
    <edge id=":252016282_3" function="internal">
        <lane id=":252016282_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13932.21,16906.58 13933.25,16905.59 13934.12,16905.38 13934.81,16905.95 13935.33,16907.30"/>
    </edge>
    <edge id=":252017285_0" function="internal">
        <lane id=":252017285_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="11.00" shape="13799.33,17242.47 13796.35,17243.29 13794.13,17244.72 13792.66,17246.76 13791.94,17249.42"/>
    </edge>
    <edge id=":252017285_1" function="internal">
        <lane id=":252017285_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="15.66" shape="13799.33,17242.47 13795.51,17242.93 13791.53,17243.15 13787.56,17243.13 13783.72,17242.84"/>
    </edge>
    <edge id=":252017285_2" function="internal">
        <lane id=":252017285_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="6.64" shape="13799.33,17242.47 13795.04,17242.51 13792.91,17241.50"/>
    </edge>
    <edge id=":252017285_3" function="internal">
        <lane id=":252017285_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="13799.33,17242.47 13798.03,17241.85 13797.51,17241.12"/>
    </edge>
    <edge id=":252017285_16" function="internal">
        <lane id=":252017285_16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="8.49" shape="13792.91,17241.50 13792.09,17241.10 13790.47,17238.26 13790.19,17233.97"/>
    </edge>
    <edge id=":252017285_17" function="internal">
        <lane id=":252017285_17_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="13797.51,17241.12 13797.79,17240.27 13798.86,17239.30"/>
    </edge>
    <edge id=":252017285_4" function="internal">
        <lane id=":252017285_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.07" shape="13793.38,17234.21 13793.55,17236.78 13794.52,17238.49 13796.29,17239.33 13798.86,17239.30"/>
    </edge>
    <edge id=":252017285_5" function="internal">
        <lane id=":252017285_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.27" shape="13793.38,17234.21 13791.94,17249.42"/>
    </edge>
    <edge id=":252017285_6" function="internal">
        <lane id=":252017285_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="6.57" shape="13793.38,17234.21 13792.50,17238.37 13791.20,17240.30"/>
    </edge>
    <edge id=":252017285_7" function="internal">
        <lane id=":252017285_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13793.38,17234.21 13792.49,17235.35 13791.66,17235.68"/>
    </edge>
    <edge id=":252017285_18" function="internal">
        <lane id=":252017285_18_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.32" shape="13791.20,17240.30 13790.59,17241.19 13787.67,17242.68 13783.72,17242.84"/>
    </edge>
    <edge id=":252017285_19" function="internal">
        <lane id=":252017285_19_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13791.66,17235.68 13790.89,17235.22 13790.19,17233.97"/>
    </edge>
    <edge id=":252017285_8" function="internal">
        <lane id=":252017285_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.60" shape="13784.08,17239.66 13786.57,17239.55 13788.42,17238.56 13789.62,17236.70 13790.19,17233.97"/>
    </edge>
    <edge id=":252017285_9" function="internal">
        <lane id=":252017285_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.83" shape="13784.08,17239.66 13787.79,17239.95 13791.48,17239.98 13795.16,17239.76 13798.86,17239.30"/>
    </edge>
    <edge id=":252017285_10" function="internal">
        <lane id=":252017285_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.41" shape="13784.08,17239.66 13787.89,17240.65 13789.07,17241.54"/>
    </edge>
    <edge id=":252017285_11" function="internal">
        <lane id=":252017285_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13784.08,17239.66 13785.18,17240.59 13785.49,17241.43"/>
    </edge>
    <edge id=":252017285_20" function="internal">
        <lane id=":252017285_20_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.88" shape="13789.07,17241.54 13790.48,17242.61 13791.83,17245.53 13791.94,17249.42"/>
    </edge>
    <edge id=":252017285_21" function="internal">
        <lane id=":252017285_21_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13785.49,17241.43 13785.00,17242.18 13783.72,17242.84"/>
    </edge>
    <edge id=":252017285_12" function="internal">
        <lane id=":252017285_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.13" shape="13788.76,17249.05 13788.69,17246.58 13787.82,17244.72 13786.16,17243.47 13783.72,17242.84"/>
    </edge>
    <edge id=":252017285_13" function="internal">
        <lane id=":252017285_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.15" shape="13788.76,17249.05 13790.19,17233.97"/>
    </edge>
    <edge id=":252017285_14" function="internal">
        <lane id=":252017285_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="5.82" shape="13788.76,17249.05 13789.75,17245.31 13790.87,17243.71"/>
    </edge>
    <edge id=":252017285_15" function="internal">
        <lane id=":252017285_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13788.76,17249.05 13789.69,17247.95 13790.53,17247.65"/>
    </edge>
    <edge id=":252017285_22" function="internal">
        <lane id=":252017285_22_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.40" shape="13790.87,17243.71 13791.76,17242.44 13794.80,17240.44 13798.86,17239.30"/>
    </edge>
    <edge id=":252017285_23" function="internal">
        <lane id=":252017285_23_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13790.53,17247.65 13791.28,17248.13 13791.94,17249.42"/>
    </edge>
    <edge id=":252017289_0" function="internal">
        <lane id=":252017289_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="10.49" shape="13701.00,17346.79 13700.83,17349.81 13701.13,17351.99 13701.52,17354.18 13701.63,17357.23"/>
    </edge>
    <edge id=":252017289_1" function="internal">
        <lane id=":252017289_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.90" shape="13701.00,17346.79 13700.25,17349.04 13698.74,17350.53 13696.47,17351.28 13693.45,17351.28"/>
    </edge>
    <edge id=":252017289_2" function="internal">
        <lane id=":252017289_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="8.60" shape="13698.43,17357.09 13698.20,17354.76 13697.30,17353.02 13695.71,17351.86 13693.45,17351.28"/>
    </edge>
    <edge id=":252017289_3" function="internal">
        <lane id=":252017289_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="4.67" shape="13698.43,17357.09 13699.28,17355.92 13700.10,17355.56 13700.88,17355.99 13701.63,17357.23"/>
    </edge>
    <edge id=":252041405_0" function="internal">
        <lane id=":252041405_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.04" shape="14009.47,17114.62 14011.54,17125.46"/>
    </edge>
    <edge id=":252041405_1" function="internal">
        <lane id=":252041405_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="8.99" shape="14005.10,17120.82 14007.60,17120.84 14009.50,17121.62 14010.81,17123.16 14011.54,17125.46"/>
    </edge>
    <edge id=":252046468_0" function="internal">
        <lane id=":252046468_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.92" shape="13722.42,17235.88 13720.01,17235.95 13718.18,17236.79 13716.92,17238.38 13716.24,17240.74"/>
    </edge>
    <edge id=":252046468_1" function="internal">
        <lane id=":252046468_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.97" shape="13722.42,17235.88 13711.53,17234.64"/>
    </edge>
    <edge id=":252046468_2" function="internal">
        <lane id=":252046468_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13722.42,17235.88 13721.32,17234.95 13721.02,17234.11"/>
    </edge>
    <edge id=":252046468_6" function="internal">
        <lane id=":252046468_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13721.02,17234.11 13721.50,17233.36 13722.79,17232.70"/>
    </edge>
    <edge id=":252046468_3" function="internal">
        <lane id=":252046468_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.97" shape="13711.89,17231.46 13722.79,17232.70"/>
    </edge>
    <edge id=":252046468_4" function="internal">
        <lane id=":252046468_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.03" shape="13711.89,17231.46 13714.26,17232.28 13715.23,17233.45"/>
    </edge>
    <edge id=":252046468_5" function="internal">
        <lane id=":252046468_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13711.89,17231.46 13712.99,17232.39 13713.30,17233.23"/>
    </edge>
    <edge id=":252046468_7" function="internal">
        <lane id=":252046468_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.57" shape="13715.23,17233.45 13715.77,17234.10 13716.43,17236.92 13716.24,17240.74"/>
    </edge>
    <edge id=":252046468_8" function="internal">
        <lane id=":252046468_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13713.30,17233.23 13712.81,17233.98 13711.53,17234.64"/>
    </edge>
    <edge id=":252046469_0" function="internal">
        <lane id=":252046469_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="9.55" shape="13674.68,17349.20 13671.89,17349.04 13669.98,17349.30 13668.09,17349.90 13665.39,17350.78"/>
    </edge>
    <edge id=":252046469_1" function="internal">
        <lane id=":252046469_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.95" shape="13674.68,17349.20 13671.67,17348.53 13669.63,17347.29 13668.55,17345.49 13668.44,17343.12"/>
    </edge>
    <edge id=":252046469_2" function="internal">
        <lane id=":252046469_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="6.44" shape="13664.48,17347.71 13666.03,17347.04 13667.20,17346.05 13668.00,17344.74 13668.44,17343.12"/>
    </edge>
    <edge id=":252046469_3" function="internal">
        <lane id=":252046469_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="4.67" shape="13664.48,17347.71 13665.86,17348.14 13666.47,17348.79 13666.31,17349.68 13665.39,17350.78"/>
    </edge>
    <edge id=":256189976_0" function="internal">
        <lane id=":256189976_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="0.10" shape="13995.09,17054.48 13995.09,17054.48"/>
    </edge>
    <edge id=":256189978_0" function="internal">
        <lane id=":256189978_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14154.63,17014.59 14155.32,17013.33 14156.08,17012.86 14156.91,17013.18 14157.81,17014.31"/>
    </edge>
    <edge id=":256190118_0" function="internal">
        <lane id=":256190118_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.03" shape="14101.98,17208.68 14101.42,17206.26 14100.22,17204.62 14098.38,17203.76 14095.90,17203.68"/>
    </edge>
    <edge id=":256190118_1" function="internal">
        <lane id=":256190118_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.87" shape="14101.98,17208.68 14102.00,17204.79 14102.82,17201.92 14104.43,17200.07 14106.82,17199.24"/>
    </edge>
    <edge id=":256190118_2" function="internal">
        <lane id=":256190118_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.35" shape="14107.18,17202.42 14095.90,17203.68"/>
    </edge>
    <edge id=":256190118_3" function="internal">
        <lane id=":256190118_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14107.18,17202.42 14105.90,17201.76 14105.41,17201.01"/>
    </edge>
    <edge id=":256190118_8" function="internal">
        <lane id=":256190118_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14105.41,17201.01 14105.72,17200.17 14106.82,17199.24"/>
    </edge>
    <edge id=":256190118_4" function="internal">
        <lane id=":256190118_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.03" shape="14100.71,17194.26 14101.29,17196.68 14102.50,17198.31 14104.34,17199.17 14106.82,17199.24"/>
    </edge>
    <edge id=":256190118_5" function="internal">
        <lane id=":256190118_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.85" shape="14100.71,17194.26 14100.71,17198.15 14099.91,17201.02 14098.31,17202.86 14095.90,17203.68"/>
    </edge>
    <edge id=":256190118_6" function="internal">
        <lane id=":256190118_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.34" shape="14095.55,17200.50 14106.82,17199.24"/>
    </edge>
    <edge id=":256190118_7" function="internal">
        <lane id=":256190118_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14095.55,17200.50 14096.83,17201.16 14097.32,17201.92"/>
    </edge>
    <edge id=":256190118_9" function="internal">
        <lane id=":256190118_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14097.32,17201.92 14097.00,17202.75 14095.90,17203.68"/>
    </edge>
    <edge id=":256190139_0" function="internal">
        <lane id=":256190139_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="8.53" shape="14190.82,17407.62 14190.22,17405.48 14189.04,17403.95 14187.26,17403.03 14184.90,17402.72"/>
    </edge>
    <edge id=":256190139_1" function="internal">
        <lane id=":256190139_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.23" shape="14190.82,17407.62 14189.63,17397.46"/>
    </edge>
    <edge id=":256190139_2" function="internal">
        <lane id=":256190139_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14190.82,17407.62 14191.47,17406.33 14192.21,17405.83"/>
    </edge>
    <edge id=":256190139_6" function="internal">
        <lane id=":256190139_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14192.21,17405.83 14193.06,17406.13 14194.00,17407.22"/>
    </edge>
    <edge id=":256190139_3" function="internal">
        <lane id=":256190139_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.18" shape="14192.81,17397.11 14194.00,17407.22"/>
    </edge>
    <edge id=":256190139_4" function="internal">
        <lane id=":256190139_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="3.95" shape="14192.81,17397.11 14192.55,17399.58 14191.63,17400.73"/>
    </edge>
    <edge id=":256190139_5" function="internal">
        <lane id=":256190139_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14192.81,17397.11 14192.15,17398.39 14191.40,17398.88"/>
    </edge>
    <edge id=":256190139_7" function="internal">
        <lane id=":256190139_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="7.24" shape="14191.63,17400.73 14191.14,17401.33 14188.60,17402.38 14184.90,17402.72"/>
    </edge>
    <edge id=":256190139_8" function="internal">
        <lane id=":256190139_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14191.40,17398.88 14190.56,17398.57 14189.63,17397.46"/>
    </edge>
    <edge id=":256190156_0" function="internal">
        <lane id=":256190156_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="10.55" shape="14123.57,17402.57 14113.02,17402.52"/>
    </edge>
    <edge id=":256190156_1" function="internal">
        <lane id=":256190156_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="8.71" shape="14123.57,17402.57 14121.30,17402.23 14119.61,17401.21 14118.50,17399.52 14117.98,17397.16"/>
    </edge>
    <edge id=":256201389_0" function="internal">
        <lane id=":256201389_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.04" shape="14497.38,17274.33 14496.73,17271.90 14495.45,17270.35 14493.56,17269.68 14491.06,17269.88"/>
    </edge>
    <edge id=":256201389_1" function="internal">
        <lane id=":256201389_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.31" shape="14497.38,17274.33 14497.40,17270.32 14498.53,17267.14 14500.76,17264.79 14504.11,17263.27"/>
    </edge>
    <edge id=":256201389_2" function="internal">
        <lane id=":256201389_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.53" shape="14497.38,17274.33 14498.03,17273.04 14498.78,17272.55 14498.96,17272.61"/>
    </edge>
    <edge id=":256201389_9" function="internal">
        <lane id=":256201389_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.15" shape="14498.96,17272.61 14499.62,17272.85 14500.56,17273.94"/>
    </edge>
    <edge id=":256201389_3" function="internal">
        <lane id=":256201389_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.71" shape="14504.98,17266.35 14502.77,17267.37 14501.29,17268.98 14500.56,17271.17 14500.56,17273.94"/>
    </edge>
    <edge id=":256201389_4" function="internal">
        <lane id=":256201389_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.37" shape="14504.98,17266.35 14491.06,17269.88"/>
    </edge>
    <edge id=":256201389_5" function="internal">
        <lane id=":256201389_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14504.98,17266.35 14503.61,17265.90 14503.01,17265.24"/>
    </edge>
    <edge id=":256201389_10" function="internal">
        <lane id=":256201389_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14503.01,17265.24 14503.17,17264.36 14504.11,17263.27"/>
    </edge>
    <edge id=":256201389_6" function="internal">
        <lane id=":256201389_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.20" shape="14490.34,17266.76 14504.11,17263.27"/>
    </edge>
    <edge id=":256201389_7" function="internal">
        <lane id=":256201389_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.72" shape="14490.34,17266.76 14494.39,17266.43 14495.95,17266.99"/>
    </edge>
    <edge id=":256201389_8" function="internal">
        <lane id=":256201389_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14490.34,17266.76 14491.69,17267.27 14492.26,17267.96"/>
    </edge>
    <edge id=":256201389_11" function="internal">
        <lane id=":256201389_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.88" shape="14495.95,17266.99 14497.44,17267.52 14499.50,17270.02 14500.56,17273.94"/>
    </edge>
    <edge id=":256201389_12" function="internal">
        <lane id=":256201389_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14492.26,17267.96 14492.05,17268.83 14491.06,17269.88"/>
    </edge>
    <edge id=":256490868_0" function="internal">
        <lane id=":256490868_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="13834.26,16795.39 13835.19,16794.29 13836.03,16793.98 13836.78,16794.47 13837.44,16795.75"/>
    </edge>
    <edge id=":258346770_0" function="internal">
        <lane id=":258346770_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.06" shape="13763.46,17491.11 13763.45,17493.66 13764.28,17495.48 13765.94,17496.56 13768.44,17496.90"/>
    </edge>
    <edge id=":258346770_1" function="internal">
        <lane id=":258346770_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.14" shape="13763.46,17491.11 13761.54,17502.08"/>
    </edge>
    <edge id=":258346770_2" function="internal">
        <lane id=":258346770_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13763.46,17491.11 13762.49,17492.18 13761.64,17492.46"/>
    </edge>
    <edge id=":258346770_6" function="internal">
        <lane id=":258346770_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13761.64,17492.46 13760.91,17491.95 13760.29,17490.64"/>
    </edge>
    <edge id=":258346770_3" function="internal">
        <lane id=":258346770_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.94" shape="13758.41,17501.42 13760.29,17490.64"/>
    </edge>
    <edge id=":258346770_4" function="internal">
        <lane id=":258346770_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="3.56" shape="13758.41,17501.42 13759.39,17499.47 13760.51,17498.68"/>
    </edge>
    <edge id=":258346770_5" function="internal">
        <lane id=":258346770_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13758.41,17501.42 13759.44,17500.41 13760.30,17500.19"/>
    </edge>
    <edge id=":258346770_7" function="internal">
        <lane id=":258346770_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="8.25" shape="13760.51,17498.68 13761.38,17498.07 13764.40,17497.21 13768.44,17496.90"/>
    </edge>
    <edge id=":258346770_8" function="internal">
        <lane id=":258346770_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13760.30,17500.19 13761.01,17500.74 13761.54,17502.08"/>
    </edge>
    <edge id=":258346772_0" function="internal">
        <lane id=":258346772_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13920.73,17587.16 13920.08,17588.44 13919.33,17588.94 13918.49,17588.64 13917.55,17587.54"/>
    </edge>
    <edge id=":258346773_0" function="internal">
        <lane id=":258346773_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.51" shape="13910.91,17500.48 13910.86,17485.97"/>
    </edge>
    <edge id=":258346773_1" function="internal">
        <lane id=":258346773_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.26" shape="13910.91,17500.48 13911.41,17496.63 13913.03,17493.85 13915.78,17492.16 13919.66,17491.54"/>
    </edge>
    <edge id=":258346773_2" function="internal">
        <lane id=":258346773_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13910.91,17500.48 13911.69,17499.27 13912.48,17498.86 13913.29,17499.25 13914.11,17500.43"/>
    </edge>
    <edge id=":258346773_3" function="internal">
        <lane id=":258346773_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.11" shape="13919.72,17494.74 13917.23,17495.13 13915.47,17496.21 13914.43,17497.98 13914.11,17500.43"/>
    </edge>
    <edge id=":258346773_4" function="internal">
        <lane id=":258346773_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.30" shape="13919.72,17494.74 13915.81,17494.25 13913.04,17492.63 13911.39,17489.87 13910.86,17485.97"/>
    </edge>
    <edge id=":258346773_5" function="internal">
        <lane id=":258346773_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13919.72,17494.74 13918.50,17493.96 13918.09,17493.17 13918.47,17492.36 13919.66,17491.54"/>
    </edge>
    <edge id=":258346773_6" function="internal">
        <lane id=":258346773_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.03" shape="13914.06,17486.00 13914.39,17488.46 13915.44,17490.20 13917.19,17491.23 13919.66,17491.54"/>
    </edge>
    <edge id=":258346773_7" function="internal">
        <lane id=":258346773_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.44" shape="13914.06,17486.00 13914.11,17500.43"/>
    </edge>
    <edge id=":258346773_8" function="internal">
        <lane id=":258346773_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13914.06,17486.00 13913.25,17487.19 13912.45,17487.58 13911.65,17487.18 13910.86,17485.97"/>
    </edge>
    <edge id=":258346773_9" function="internal">
        <lane id=":258346773_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="10.66" shape="13905.17,17493.55 13907.63,17493.00 13909.41,17491.55 13910.48,17489.20 13910.86,17485.97"/>
    </edge>
    <edge id=":258346773_10" function="internal">
        <lane id=":258346773_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.64" shape="13905.17,17493.55 13908.83,17493.17 13912.41,17492.51 13915.99,17491.86 13919.66,17491.54"/>
    </edge>
    <edge id=":258346773_11" function="internal">
        <lane id=":258346773_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.90" shape="13905.17,17493.55 13909.04,17493.85 13911.82,17495.10 13913.51,17497.29 13914.11,17500.43"/>
    </edge>
    <edge id=":258346776_0" function="internal">
        <lane id=":258346776_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.11" shape="13980.70,17499.20 13980.27,17496.77 13979.16,17495.04 13977.35,17494.03 13974.86,17493.72"/>
    </edge>
    <edge id=":258346776_1" function="internal">
        <lane id=":258346776_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.42" shape="13980.70,17499.20 13980.22,17484.79"/>
    </edge>
    <edge id=":258346776_2" function="internal">
        <lane id=":258346776_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13980.70,17499.20 13981.46,17497.98 13982.25,17497.56 13983.06,17497.93 13983.89,17499.11"/>
    </edge>
    <edge id=":258346776_3" function="internal">
        <lane id=":258346776_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.45" shape="13983.41,17484.67 13983.89,17499.11"/>
    </edge>
    <edge id=":258346776_4" function="internal">
        <lane id=":258346776_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.27" shape="13983.41,17484.67 13983.01,17488.57 13981.44,17491.38 13978.73,17493.10 13974.86,17493.72"/>
    </edge>
    <edge id=":258346776_5" function="internal">
        <lane id=":258346776_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13983.41,17484.67 13982.66,17485.90 13981.88,17486.33 13981.06,17485.96 13980.22,17484.79"/>
    </edge>
    <edge id=":258346776_6" function="internal">
        <lane id=":258346776_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.03" shape="13974.80,17490.52 13977.25,17490.13 13978.97,17489.04 13979.96,17487.26 13980.22,17484.79"/>
    </edge>
    <edge id=":258346776_7" function="internal">
        <lane id=":258346776_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.23" shape="13974.80,17490.52 13978.68,17491.00 13981.50,17492.59 13983.23,17495.29 13983.89,17499.11"/>
    </edge>
    <edge id=":258346776_8" function="internal">
        <lane id=":258346776_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13974.80,17490.52 13976.01,17491.30 13976.43,17492.09 13976.04,17492.90 13974.86,17493.72"/>
    </edge>
    <edge id=":258347996_0" function="internal">
        <lane id=":258347996_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.22" shape="14198.16,17465.69 14196.76,17454.56"/>
    </edge>
    <edge id=":258347996_1" function="internal">
        <lane id=":258347996_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14198.16,17465.69 14198.81,17464.40 14199.55,17463.91"/>
    </edge>
    <edge id=":258347996_6" function="internal">
        <lane id=":258347996_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14199.55,17463.91 14200.39,17464.20 14201.34,17465.30"/>
    </edge>
    <edge id=":258347996_2" function="internal">
        <lane id=":258347996_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.23" shape="14199.94,17454.15 14201.34,17465.30"/>
    </edge>
    <edge id=":258347996_3" function="internal">
        <lane id=":258347996_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14199.94,17454.15 14199.29,17455.44 14198.55,17455.94"/>
    </edge>
    <edge id=":258347996_7" function="internal">
        <lane id=":258347996_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14198.55,17455.94 14197.71,17455.65 14196.76,17454.56"/>
    </edge>
    <edge id=":258347996_4" function="internal">
        <lane id=":258347996_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.04" shape="14191.70,17460.38 14194.19,17459.98 14195.86,17458.88 14196.72,17457.07 14196.76,17454.56"/>
    </edge>
    <edge id=":258347996_5" function="internal">
        <lane id=":258347996_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="11.85" shape="14191.70,17460.38 14195.68,17460.64 14198.61,17461.55 14200.50,17463.10 14201.34,17465.30"/>
    </edge>
    <edge id=":258347997_0" function="internal">
        <lane id=":258347997_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.04" shape="13914.52,17458.56 13914.78,17461.04 13915.77,17462.80 13917.51,17463.84 13919.98,17464.16"/>
    </edge>
    <edge id=":258347997_1" function="internal">
        <lane id=":258347997_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.25" shape="13914.52,17458.56 13914.22,17469.80"/>
    </edge>
    <edge id=":258347997_2" function="internal">
        <lane id=":258347997_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13914.52,17458.56 13913.67,17459.73 13912.86,17460.09 13912.08,17459.66 13911.32,17458.43"/>
    </edge>
    <edge id=":258347997_3" function="internal">
        <lane id=":258347997_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.33" shape="13911.02,17469.76 13911.32,17458.43"/>
    </edge>
    <edge id=":258347997_4" function="internal">
        <lane id=":258347997_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.80" shape="13911.02,17469.76 13911.60,17467.36 13913.29,17465.63 13916.09,17464.56 13919.98,17464.16"/>
    </edge>
    <edge id=":258347997_5" function="internal">
        <lane id=":258347997_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13911.02,17469.76 13911.83,17468.57 13912.64,17468.18 13913.43,17468.59 13914.22,17469.80"/>
    </edge>
    <edge id=":258347999_0" function="internal">
        <lane id=":258347999_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13985.42,17552.40 13984.65,17553.63 13983.87,17554.05 13983.05,17553.67 13982.22,17552.50"/>
    </edge>
    <edge id=":258348002_0" function="internal">
        <lane id=":258348002_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="7.82" shape="13979.52,17466.49 13979.86,17465.08 13981.01,17464.06 13982.97,17463.43 13985.74,17463.19"/>
    </edge>
    <edge id=":258348002_1" function="internal">
        <lane id=":258348002_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13979.52,17466.49 13980.28,17465.26 13981.06,17464.83 13981.87,17465.20 13982.72,17466.37"/>
    </edge>
    <edge id=":258348002_2" function="internal">
        <lane id=":258348002_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.40" shape="13976.34,17463.33 13985.74,17463.19"/>
    </edge>
    <edge id=":258348002_3" function="internal">
        <lane id=":258348002_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="7.79" shape="13976.34,17463.33 13979.09,17463.48 13981.06,17464.04 13982.28,17465.01 13982.72,17466.37"/>
    </edge>
    <edge id=":258348232_0" function="internal">
        <lane id=":258348232_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="8.15" shape="14049.62,17465.96 14049.79,17464.32 14050.84,17463.14 14052.79,17462.41 14055.62,17462.14"/>
    </edge>
    <edge id=":258348232_1" function="internal">
        <lane id=":258348232_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="14049.62,17465.96 14050.24,17464.65 14050.97,17464.14 14051.82,17464.41 14052.79,17465.48"/>
    </edge>
    <edge id=":258348232_2" function="internal">
        <lane id=":258348232_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.46" shape="14046.17,17462.28 14055.62,17462.14"/>
    </edge>
    <edge id=":258348232_3" function="internal">
        <lane id=":258348232_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="8.01" shape="14046.17,17462.28 14048.88,17462.44 14050.89,17463.03 14052.19,17464.04 14052.79,17465.48"/>
    </edge>
    <edge id=":258348233_0" function="internal">
        <lane id=":258348233_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="14065.38,17549.43 14064.77,17550.74 14064.04,17551.25 14063.19,17550.98 14062.22,17549.91"/>
    </edge>
    <edge id=":258348534_0" function="internal">
        <lane id=":258348534_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13831.05,17599.74 13830.19,17600.90 13829.37,17601.26 13828.59,17600.82 13827.85,17599.58"/>
    </edge>
    <edge id=":258348535_0" function="internal">
        <lane id=":258348535_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13839.07,17429.23 13839.92,17428.07 13840.74,17427.70 13841.52,17428.13 13842.27,17429.37"/>
    </edge>
    <edge id=":258585973_0" function="internal">
        <lane id=":258585973_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14433.14,18067.82 14434.37,18068.58 14434.80,18069.36 14434.43,18070.17 14433.26,18071.02"/>
    </edge>
    <edge id=":26110729_0" function="internal">
        <lane id=":26110729_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.49" shape="14265.47,18084.58 14264.78,18082.00 14263.33,18080.14 14261.13,18079.01 14258.17,18078.60"/>
    </edge>
    <edge id=":26110729_1" function="internal">
        <lane id=":26110729_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="21.32" shape="14265.47,18084.58 14263.63,18063.34"/>
    </edge>
    <edge id=":26110729_2" function="internal">
        <lane id=":26110729_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.12" shape="14265.47,18084.58 14265.48,18079.22 14266.39,18076.61"/>
    </edge>
    <edge id=":26110729_3" function="internal">
        <lane id=":26110729_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14265.47,18084.58 14266.15,18083.31 14266.91,18082.84"/>
    </edge>
    <edge id=":26110729_18" function="internal">
        <lane id=":26110729_18_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.06" shape="14266.39,18076.61 14266.83,18075.33 14269.50,18072.93 14273.51,18072.00"/>
    </edge>
    <edge id=":26110729_19" function="internal">
        <lane id=":26110729_19_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14266.91,18082.84 14267.74,18083.16 14268.65,18084.28"/>
    </edge>
    <edge id=":26110729_4" function="internal">
        <lane id=":26110729_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.03" shape="14273.76,18078.39 14271.30,18078.85 14269.63,18079.98 14268.75,18081.79 14268.65,18084.28"/>
    </edge>
    <edge id=":26110729_5" function="internal">
        <lane id=":26110729_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.51" shape="14273.76,18078.39 14258.17,18078.60"/>
        <lane id=":26110729_5_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.51" shape="14273.64,18075.20 14258.21,18075.40"/>
    </edge>
    <edge id=":26110729_7" function="internal">
        <lane id=":26110729_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.75" shape="14273.64,18075.20 14269.51,18074.60 14268.22,18073.67"/>
    </edge>
    <edge id=":26110729_8" function="internal">
        <lane id=":26110729_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14273.64,18075.20 14272.41,18074.44 14271.97,18073.66"/>
    </edge>
    <edge id=":26110729_20" function="internal">
        <lane id=":26110729_20_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.79" shape="14268.22,18073.67 14266.47,18072.42 14264.51,18068.66 14263.63,18063.34"/>
    </edge>
    <edge id=":26110729_21" function="internal">
        <lane id=":26110729_21_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14271.97,18073.66 14272.34,18072.85 14273.51,18072.00"/>
    </edge>
    <edge id=":26110729_9" function="internal">
        <lane id=":26110729_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.89" shape="14266.82,18063.08 14267.36,18065.68 14268.63,18067.50 14270.64,18068.54 14273.38,18068.80"/>
    </edge>
    <edge id=":26110729_10" function="internal">
        <lane id=":26110729_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="21.28" shape="14266.82,18063.08 14268.65,18084.28"/>
    </edge>
    <edge id=":26110729_11" function="internal">
        <lane id=":26110729_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.36" shape="14266.82,18063.08 14266.54,18068.52 14265.84,18070.30"/>
    </edge>
    <edge id=":26110729_12" function="internal">
        <lane id=":26110729_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14266.82,18063.08 14266.12,18064.34 14265.36,18064.80"/>
    </edge>
    <edge id=":26110729_22" function="internal">
        <lane id=":26110729_22_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.94" shape="14265.84,18070.30 14265.02,18072.38 14262.24,18074.68 14258.21,18075.40"/>
    </edge>
    <edge id=":26110729_23" function="internal">
        <lane id=":26110729_23_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14265.36,18064.80 14264.53,18064.47 14263.63,18063.34"/>
    </edge>
    <edge id=":26110729_13" function="internal">
        <lane id=":26110729_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.03" shape="14258.29,18069.00 14260.74,18068.68 14262.46,18067.62 14263.42,18065.84 14263.63,18063.34"/>
    </edge>
    <edge id=":26110729_14" function="internal">
        <lane id=":26110729_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.18" shape="14258.29,18069.00 14273.38,18068.80"/>
        <lane id=":26110729_14_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.18" shape="14258.25,18072.20 14273.51,18072.00"/>
    </edge>
    <edge id=":26110729_16" function="internal">
        <lane id=":26110729_16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.39" shape="14258.25,18072.20 14262.32,18073.00 14263.32,18073.74"/>
    </edge>
    <edge id=":26110729_17" function="internal">
        <lane id=":26110729_17_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14258.25,18072.20 14259.44,18073.02 14259.83,18073.82"/>
    </edge>
    <edge id=":26110729_24" function="internal">
        <lane id=":26110729_24_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="12.28" shape="14263.32,18073.74 14265.42,18075.28 14267.53,18079.04 14268.65,18084.28"/>
    </edge>
    <edge id=":26110729_25" function="internal">
        <lane id=":26110729_25_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14259.83,18073.82 14259.42,18074.62 14258.21,18075.40"/>
    </edge>
    <edge id=":266570009_0" function="internal">
        <lane id=":266570009_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="13902.19,18089.12 13900.85,18088.57 13900.30,18087.87 13900.53,18087.00 13901.55,18085.98"/>
    </edge>
    <edge id=":266574870_0" function="internal">
        <lane id=":266574870_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14520.62,17439.08 14519.97,17440.36 14519.22,17440.86 14518.38,17440.56 14517.44,17439.46"/>
    </edge>
    <edge id=":26716586_0" function="internal">
        <lane id=":26716586_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.26" shape="13823.64,16904.63 13822.70,16912.83"/>
    </edge>
    <edge id=":26716586_1" function="internal">
        <lane id=":26716586_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13823.64,16904.63 13822.69,16905.71 13821.84,16905.99"/>
    </edge>
    <edge id=":26716586_5" function="internal">
        <lane id=":26716586_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13821.84,16905.99 13821.10,16905.49 13820.47,16904.19"/>
    </edge>
    <edge id=":26716586_2" function="internal">
        <lane id=":26716586_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.80" shape="13815.66,16910.01 13817.60,16908.68 13819.05,16907.26 13820.01,16905.77 13820.47,16904.19"/>
    </edge>
    <edge id=":26716586_3" function="internal">
        <lane id=":26716586_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.35" shape="13819.52,16912.49 13820.47,16904.19"/>
    </edge>
    <edge id=":26716586_4" function="internal">
        <lane id=":26716586_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13819.52,16912.49 13820.45,16911.38 13821.28,16911.07"/>
    </edge>
    <edge id=":26716586_6" function="internal">
        <lane id=":26716586_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13821.28,16911.07 13822.04,16911.55 13822.70,16912.83"/>
    </edge>
    <edge id=":26718384_0" function="internal">
        <lane id=":26718384_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="1.14" shape="13775.20,17075.27 13775.53,17075.32 13775.75,17075.40 13775.94,17075.54 13776.17,17075.79"/>
    </edge>
    <edge id=":268061678_0" function="internal">
        <lane id=":268061678_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="14126.01,18159.04 14126.10,18160.48 14125.71,18161.28 14124.83,18161.45 14123.47,18160.98"/>
    </edge>
    <edge id=":274331914_0" function="internal">
        <lane id=":274331914_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14288.62,17396.99 14287.98,17398.28 14287.23,17398.78 14286.39,17398.48 14285.44,17397.39"/>
    </edge>
    <edge id=":274333875_0" function="internal">
        <lane id=":274333875_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.04" shape="14276.04,17324.08 14275.37,17321.67 14274.09,17320.11 14272.20,17319.41 14269.70,17319.56"/>
    </edge>
    <edge id=":274333875_1" function="internal">
        <lane id=":274333875_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.31" shape="14276.04,17324.08 14276.06,17320.09 14277.25,17317.00 14279.62,17314.80 14283.17,17313.49"/>
    </edge>
    <edge id=":274333875_2" function="internal">
        <lane id=":274333875_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14276.04,17324.08 14276.68,17322.79 14277.42,17322.29 14278.27,17322.58 14279.22,17323.67"/>
    </edge>
    <edge id=":274333875_3" function="internal">
        <lane id=":274333875_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.44" shape="14283.82,17316.63 14281.52,17317.49 14279.99,17318.95 14279.22,17321.01 14279.22,17323.67"/>
    </edge>
    <edge id=":274333875_4" function="internal">
        <lane id=":274333875_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.42" shape="14283.82,17316.63 14269.70,17319.56"/>
    </edge>
    <edge id=":274333875_5" function="internal">
        <lane id=":274333875_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14283.82,17316.63 14282.48,17316.09 14281.93,17315.39"/>
    </edge>
    <edge id=":274333875_9" function="internal">
        <lane id=":274333875_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14281.93,17315.39 14282.16,17314.52 14283.17,17313.49"/>
    </edge>
    <edge id=":274333875_6" function="internal">
        <lane id=":274333875_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.41" shape="14269.05,17316.43 14283.17,17313.49"/>
    </edge>
    <edge id=":274333875_7" function="internal">
        <lane id=":274333875_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.94" shape="14269.05,17316.43 14273.06,17316.18 14274.87,17316.85"/>
    </edge>
    <edge id=":274333875_8" function="internal">
        <lane id=":274333875_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14269.05,17316.43 14270.39,17316.97 14270.95,17317.67"/>
    </edge>
    <edge id=":274333875_10" function="internal">
        <lane id=":274333875_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.55" shape="14274.87,17316.85 14276.09,17317.31 14278.14,17319.80 14279.22,17323.67"/>
    </edge>
    <edge id=":274333875_11" function="internal">
        <lane id=":274333875_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14270.95,17317.67 14270.72,17318.53 14269.70,17319.56"/>
    </edge>
    <edge id=":274353299_0" function="internal">
        <lane id=":274353299_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14658.94,17350.53 14658.21,17351.78 14657.44,17352.23 14656.62,17351.88 14655.74,17350.73"/>
    </edge>
    <edge id=":280120513_0" function="internal">
        <lane id=":280120513_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.91" shape="14183.63,17342.63 14182.17,17327.79"/>
    </edge>
    <edge id=":280120513_1" function="internal">
        <lane id=":280120513_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.61" shape="14183.63,17342.63 14183.98,17338.84 14185.95,17335.77 14186.09,17335.69"/>
    </edge>
    <edge id=":280120513_2" function="internal">
        <lane id=":280120513_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.57" shape="14183.63,17342.63 14184.30,17341.35 14185.05,17340.87 14185.26,17340.95"/>
    </edge>
    <edge id=":280120513_9" function="internal">
        <lane id=":280120513_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.56" shape="14186.09,17335.69 14189.54,17333.44 14194.74,17331.83"/>
    </edge>
    <edge id=":280120513_10" function="internal">
        <lane id=":280120513_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.11" shape="14185.26,17340.95 14185.89,17341.18 14186.81,17342.28"/>
    </edge>
    <edge id=":280120513_3" function="internal">
        <lane id=":280120513_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="12.40" shape="14195.39,17334.96 14191.41,17336.13 14188.66,17337.74 14187.13,17339.79 14186.81,17342.28"/>
    </edge>
    <edge id=":280120513_4" function="internal">
        <lane id=":280120513_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="17.52" shape="14195.39,17334.96 14189.93,17335.47 14185.91,17334.45 14183.32,17331.89 14182.17,17327.79"/>
    </edge>
    <edge id=":280120513_5" function="internal">
        <lane id=":280120513_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.56" shape="14195.39,17334.96 14194.05,17334.42 14193.49,17333.72 14193.55,17333.50"/>
    </edge>
    <edge id=":280120513_11" function="internal">
        <lane id=":280120513_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.11" shape="14193.55,17333.50 14193.72,17332.86 14194.74,17331.83"/>
    </edge>
    <edge id=":280120513_6" function="internal">
        <lane id=":280120513_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.04" shape="14188.55,17327.23 14189.13,17329.68 14190.35,17331.27 14192.22,17331.98 14194.74,17331.83"/>
    </edge>
    <edge id=":280120513_7" function="internal">
        <lane id=":280120513_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.23" shape="14188.55,17327.23 14188.48,17332.07 14187.73,17335.72 14186.95,17338.90 14186.81,17342.28"/>
    </edge>
    <edge id=":280120513_8" function="internal">
        <lane id=":280120513_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14185.36,17327.51 14184.67,17328.78 14183.91,17329.25"/>
    </edge>
    <edge id=":280120513_12" function="internal">
        <lane id=":280120513_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14183.91,17329.25 14183.08,17328.92 14182.17,17327.79"/>
    </edge>
    <edge id=":294223020_0" function="internal">
        <lane id=":294223020_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="13675.22,17866.71 13674.14,17867.66 13673.26,17867.85 13672.59,17867.26 13672.12,17865.89"/>
    </edge>
    <edge id=":3008854750_0" function="internal">
        <lane id=":3008854750_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.00" shape="14163.57,17113.36 14162.85,17105.39"/>
    </edge>
    <edge id=":3008854750_1" function="internal">
        <lane id=":3008854750_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14163.57,17113.36 14164.26,17112.09 14165.02,17111.62"/>
    </edge>
    <edge id=":3008854750_5" function="internal">
        <lane id=":3008854750_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14165.02,17111.62 14165.85,17111.95 14166.75,17113.07"/>
    </edge>
    <edge id=":3008854750_2" function="internal">
        <lane id=":3008854750_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.40" shape="14166.03,17105.10 14166.75,17107.51 14167.99,17108.94 14169.22,17110.37 14169.94,17112.78"/>
        <lane id=":3008854750_2_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.40" shape="14166.03,17105.10 14166.75,17113.07"/>
    </edge>
    <edge id=":3008854750_4" function="internal">
        <lane id=":3008854750_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14166.03,17105.10 14165.34,17106.37 14164.58,17106.84"/>
    </edge>
    <edge id=":3008854750_6" function="internal">
        <lane id=":3008854750_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14164.58,17106.84 14163.75,17106.51 14162.85,17105.39"/>
    </edge>
    <edge id=":315372838_0" function="internal">
        <lane id=":315372838_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.34" shape="13912.11,17319.20 13911.47,17309.88"/>
    </edge>
    <edge id=":315372838_1" function="internal">
        <lane id=":315372838_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="7.80" shape="13912.11,17319.20 13912.17,17316.43 13912.67,17314.43 13913.60,17313.22 13914.97,17312.77"/>
    </edge>
    <edge id=":315372838_2" function="internal">
        <lane id=":315372838_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="7.76" shape="13915.08,17315.97 13913.71,17315.63 13912.65,17314.50 13911.90,17312.58 13911.47,17309.88"/>
    </edge>
    <edge id=":315372838_3" function="internal">
        <lane id=":315372838_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13915.08,17315.97 13913.85,17315.21 13913.43,17314.43 13913.80,17313.61 13914.97,17312.77"/>
    </edge>
    <edge id=":315373118_0" function="internal">
        <lane id=":315373118_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.43" shape="14035.34,17305.42 14036.32,17314.80"/>
    </edge>
    <edge id=":315373118_1" function="internal">
        <lane id=":315373118_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="7.97" shape="14035.34,17305.42 14035.43,17308.23 14035.00,17310.25 14034.05,17311.48 14032.58,17311.93"/>
    </edge>
    <edge id=":315373118_2" function="internal">
        <lane id=":315373118_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="7.89" shape="14032.47,17308.74 14033.92,17309.07 14035.05,17310.20 14035.85,17312.10 14036.32,17314.80"/>
    </edge>
    <edge id=":315373118_3" function="internal">
        <lane id=":315373118_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="14032.47,17308.74 14033.69,17309.49 14034.12,17310.28 14033.75,17311.09 14032.58,17311.93"/>
    </edge>
    <edge id=":32319828_0" function="internal">
        <lane id=":32319828_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.84" shape="13833.52,16829.56 13833.46,16832.74 13834.14,16835.07 13835.54,16836.53 13837.66,16837.13"/>
    </edge>
    <edge id=":32319828_1" function="internal">
        <lane id=":32319828_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.22" shape="13833.52,16829.56 13832.14,16840.70"/>
    </edge>
    <edge id=":32319828_2" function="internal">
        <lane id=":32319828_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="3.69" shape="13833.52,16829.56 13832.76,16831.62 13831.54,16832.50"/>
    </edge>
    <edge id=":32319828_3" function="internal">
        <lane id=":32319828_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13833.52,16829.56 13832.59,16830.66 13831.75,16830.96"/>
    </edge>
    <edge id=":32319828_8" function="internal">
        <lane id=":32319828_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="6.90" shape="13831.54,16832.50 13831.06,16832.85 13828.41,16833.25 13824.81,16832.81"/>
    </edge>
    <edge id=":32319828_9" function="internal">
        <lane id=":32319828_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13831.75,16830.96 13831.00,16830.47 13830.34,16829.19"/>
    </edge>
    <edge id=":32319828_4" function="internal">
        <lane id=":32319828_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.56" shape="13828.97,16840.28 13829.03,16837.40 13828.35,16835.20 13826.95,16833.67 13824.81,16832.81"/>
    </edge>
    <edge id=":32319828_5" function="internal">
        <lane id=":32319828_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.17" shape="13828.97,16840.28 13830.34,16829.19"/>
    </edge>
    <edge id=":32319828_6" function="internal">
        <lane id=":32319828_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="3.13" shape="13828.97,16840.28 13829.70,16838.69 13830.87,16837.96"/>
    </edge>
    <edge id=":32319828_7" function="internal">
        <lane id=":32319828_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13828.97,16840.28 13829.92,16839.19 13830.77,16838.90"/>
    </edge>
    <edge id=":32319828_10" function="internal">
        <lane id=":32319828_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="6.94" shape="13830.87,16837.96 13831.39,16837.64 13834.04,16837.12 13837.66,16837.13"/>
    </edge>
    <edge id=":32319828_11" function="internal">
        <lane id=":32319828_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13830.77,16838.90 13831.51,16839.40 13832.14,16840.70"/>
    </edge>
    <edge id=":3302156369_0" function="internal">
        <lane id=":3302156369_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14504.58,17166.29 14505.15,17164.96 14505.86,17164.43 14506.72,17164.67 14507.72,17165.71"/>
    </edge>
    <edge id=":3302422976_0" function="internal">
        <lane id=":3302422976_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.50" shape="14319.86,17308.97 14305.69,17312.07"/>
    </edge>
    <edge id=":3302422976_1" function="internal">
        <lane id=":3302422976_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="6.04" shape="14319.86,17308.97 14315.88,17309.29 14313.94,17308.62"/>
    </edge>
    <edge id=":3302422976_2" function="internal">
        <lane id=":3302422976_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14319.86,17308.97 14318.51,17308.46 14317.95,17307.76"/>
    </edge>
    <edge id=":3302422976_9" function="internal">
        <lane id=":3302422976_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.41" shape="14313.94,17308.62 14312.83,17308.24 14310.71,17305.80 14309.53,17301.98"/>
    </edge>
    <edge id=":3302422976_10" function="internal">
        <lane id=":3302422976_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14317.95,17307.76 14318.16,17306.90 14319.15,17305.85"/>
    </edge>
    <edge id=":3302422976_3" function="internal">
        <lane id=":3302422976_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.04" shape="14312.69,17301.48 14313.43,17303.87 14314.75,17305.39 14316.66,17306.05 14319.15,17305.85"/>
    </edge>
    <edge id=":3302422976_4" function="internal">
        <lane id=":3302422976_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.32" shape="14312.69,17301.48 14312.78,17305.45 14311.64,17308.54 14309.28,17310.75 14305.69,17312.07"/>
    </edge>
    <edge id=":3302422976_5" function="internal">
        <lane id=":3302422976_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14312.69,17301.48 14312.08,17302.79 14311.36,17303.31 14310.50,17303.04 14309.53,17301.98"/>
    </edge>
    <edge id=":3302422976_6" function="internal">
        <lane id=":3302422976_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.33" shape="14305.04,17308.93 14307.35,17308.08 14308.87,17306.63 14309.59,17304.60 14309.53,17301.98"/>
    </edge>
    <edge id=":3302422976_7" function="internal">
        <lane id=":3302422976_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.44" shape="14305.04,17308.93 14319.15,17305.85"/>
    </edge>
    <edge id=":3302422976_8" function="internal">
        <lane id=":3302422976_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14305.04,17308.93 14306.38,17309.47 14306.93,17310.17"/>
    </edge>
    <edge id=":3302422976_11" function="internal">
        <lane id=":3302422976_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14306.93,17310.17 14306.71,17311.04 14305.69,17312.07"/>
    </edge>
    <edge id=":3302422984_0" function="internal">
        <lane id=":3302422984_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14294.47,17207.58 14295.07,17206.27 14295.80,17205.75 14296.65,17206.02 14297.63,17207.08"/>
    </edge>
    <edge id=":3329935579_0" function="internal">
        <lane id=":3329935579_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13565.21,17530.48 13563.92,17529.84 13563.42,17529.09 13563.72,17528.25 13564.81,17527.30"/>
    </edge>
    <edge id=":3588475451_0" function="internal">
        <lane id=":3588475451_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.43" shape="14531.03,17258.97 14517.15,17262.90"/>
    </edge>
    <edge id=":3588475451_1" function="internal">
        <lane id=":3588475451_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="5.96" shape="14531.03,17258.97 14527.03,17259.51 14525.19,17258.96"/>
    </edge>
    <edge id=":3588475451_2" function="internal">
        <lane id=":3588475451_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14531.03,17258.97 14529.66,17258.53 14529.06,17257.87"/>
    </edge>
    <edge id=":3588475451_9" function="internal">
        <lane id=":3588475451_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="8.60" shape="14525.19,17258.96 14523.92,17258.59 14521.73,17256.21 14520.43,17252.38"/>
    </edge>
    <edge id=":3588475451_10" function="internal">
        <lane id=":3588475451_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14529.06,17257.87 14529.23,17256.99 14530.16,17255.90"/>
    </edge>
    <edge id=":3588475451_3" function="internal">
        <lane id=":3588475451_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.04" shape="14523.58,17251.80 14524.38,17254.18 14525.75,17255.66 14527.68,17256.23 14530.16,17255.90"/>
    </edge>
    <edge id=":3588475451_4" function="internal">
        <lane id=":3588475451_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.34" shape="14523.58,17251.80 14523.79,17255.80 14522.79,17258.99 14520.57,17261.35 14517.15,17262.90"/>
    </edge>
    <edge id=":3588475451_5" function="internal">
        <lane id=":3588475451_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="14523.58,17251.80 14523.01,17253.13 14522.30,17253.67 14521.44,17253.42 14520.43,17252.38"/>
    </edge>
    <edge id=":3588475451_6" function="internal">
        <lane id=":3588475451_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.52" shape="14516.28,17259.82 14518.51,17258.80 14519.94,17257.22 14520.59,17255.08 14520.43,17252.38"/>
    </edge>
    <edge id=":3588475451_7" function="internal">
        <lane id=":3588475451_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="14.43" shape="14516.28,17259.82 14530.16,17255.90"/>
    </edge>
    <edge id=":3588475451_8" function="internal">
        <lane id=":3588475451_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14516.28,17259.82 14517.65,17260.27 14518.26,17260.93"/>
    </edge>
    <edge id=":3588475451_11" function="internal">
        <lane id=":3588475451_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="14518.26,17260.93 14518.09,17261.81 14517.15,17262.90"/>
    </edge>
    <edge id=":476189_0" function="internal">
        <lane id=":476189_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.40" shape="13812.94,16994.55 13811.89,17004.90"/>
    </edge>
    <edge id=":476189_1" function="internal">
        <lane id=":476189_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="3.83" shape="13812.94,16994.55 13812.12,16996.83 13811.02,16997.71"/>
    </edge>
    <edge id=":476189_2" function="internal">
        <lane id=":476189_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13812.94,16994.55 13812.00,16995.64 13811.15,16995.94"/>
    </edge>
    <edge id=":476189_6" function="internal">
        <lane id=":476189_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="7.49" shape="13811.02,16997.71 13810.32,16998.28 13807.54,16998.89 13803.80,16998.68"/>
    </edge>
    <edge id=":476189_7" function="internal">
        <lane id=":476189_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13811.15,16995.94 13810.41,16995.44 13809.77,16994.15"/>
    </edge>
    <edge id=":476189_3" function="internal">
        <lane id=":476189_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.68" shape="13808.70,17004.66 13808.54,17002.34 13807.67,17000.57 13806.09,16999.35 13803.80,16998.68"/>
    </edge>
    <edge id=":476189_4" function="internal">
        <lane id=":476189_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="10.56" shape="13808.70,17004.66 13809.77,16994.15"/>
    </edge>
    <edge id=":476189_5" function="internal">
        <lane id=":476189_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13808.70,17004.66 13809.59,17003.52 13810.42,17003.18"/>
    </edge>
    <edge id=":476189_8" function="internal">
        <lane id=":476189_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13810.42,17003.18 13811.19,17003.64 13811.89,17004.90"/>
    </edge>
    <edge id=":62426694_0" function="internal">
        <lane id=":62426694_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.03" shape="14171.37,17200.86 14170.84,17198.43 14169.65,17196.79 14167.81,17195.93 14165.32,17195.85"/>
    </edge>
    <edge id=":62426694_1" function="internal">
        <lane id=":62426694_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.43" shape="14171.37,17200.86 14170.18,17186.48"/>
    </edge>
    <edge id=":62426694_2" function="internal">
        <lane id=":62426694_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.57" shape="14171.37,17200.86 14172.08,17199.61 14172.85,17199.15 14173.06,17199.23"/>
    </edge>
    <edge id=":62426694_9" function="internal">
        <lane id=":62426694_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.11" shape="14173.06,17199.23 14173.68,17199.49 14174.56,17200.62"/>
    </edge>
    <edge id=":62426694_3" function="internal">
        <lane id=":62426694_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.93" shape="14176.56,17185.91 14176.48,17190.63 14175.67,17194.17 14174.81,17197.26 14174.56,17200.62"/>
    </edge>
    <edge id=":62426694_4" function="internal">
        <lane id=":62426694_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="5.96" shape="14173.37,17186.20 14173.16,17190.05 14172.24,17191.94"/>
    </edge>
    <edge id=":62426694_5" function="internal">
        <lane id=":62426694_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14173.37,17186.20 14172.68,17187.46 14171.92,17187.93"/>
    </edge>
    <edge id=":62426694_10" function="internal">
        <lane id=":62426694_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="8.31" shape="14172.24,17191.94 14171.75,17192.94 14169.14,17194.87 14165.32,17195.85"/>
    </edge>
    <edge id=":62426694_11" function="internal">
        <lane id=":62426694_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="14171.92,17187.93 14171.09,17187.61 14170.18,17186.48"/>
    </edge>
    <edge id=":62426694_6" function="internal">
        <lane id=":62426694_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.19" shape="14164.96,17192.67 14167.44,17192.04 14169.13,17190.80 14170.05,17188.95 14170.18,17186.48"/>
    </edge>
    <edge id=":62426694_7" function="internal">
        <lane id=":62426694_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="14.34" shape="14164.96,17192.67 14168.91,17192.79 14171.83,17194.16 14173.71,17196.77 14174.56,17200.62"/>
    </edge>
    <edge id=":62426694_8" function="internal">
        <lane id=":62426694_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.56" shape="14164.96,17192.67 14166.25,17193.33 14166.73,17194.08 14166.66,17194.29"/>
    </edge>
    <edge id=":62426694_12" function="internal">
        <lane id=":62426694_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.11" shape="14166.66,17194.29 14166.43,17194.92 14165.32,17195.85"/>
    </edge>
    <edge id=":652791048_0" function="internal">
        <lane id=":652791048_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="14588.51,17239.39 14589.89,17239.83 14590.49,17240.49 14590.32,17241.37 14589.39,17242.47"/>
    </edge>
    <edge id=":762399659_0" function="internal">
        <lane id=":762399659_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="4.67" shape="13614.16,17398.58 13613.25,17399.70 13612.42,17400.02 13611.66,17399.55 13610.98,17398.28"/>
    </edge>
    <edge id=":796761043_0" function="internal">
        <lane id=":796761043_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="8.97" shape="13782.93,17377.43 13780.46,17377.55 13778.61,17378.41 13777.37,17380.02 13776.75,17382.37"/>
    </edge>
    <edge id=":796761043_1" function="internal">
        <lane id=":796761043_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="11.68" shape="13782.93,17377.43 13779.15,17376.73 13776.54,17375.42 13775.11,17373.51 13774.84,17370.99"/>
    </edge>
    <edge id=":796761043_2" function="internal">
        <lane id=":796761043_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.09" shape="13778.02,17371.36 13776.75,17382.37"/>
    </edge>
    <edge id=":796761043_3" function="internal">
        <lane id=":796761043_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13778.02,17371.36 13777.09,17372.46 13776.25,17372.77"/>
    </edge>
    <edge id=":796761043_6" function="internal">
        <lane id=":796761043_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13776.25,17372.77 13775.50,17372.28 13774.84,17370.99"/>
    </edge>
    <edge id=":796761043_4" function="internal">
        <lane id=":796761043_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.08" shape="13773.57,17382.00 13774.84,17370.99"/>
    </edge>
    <edge id=":796761043_5" function="internal">
        <lane id=":796761043_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13773.57,17382.00 13774.51,17380.90 13775.35,17380.59"/>
    </edge>
    <edge id=":796761043_7" function="internal">
        <lane id=":796761043_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13775.35,17380.59 13776.09,17381.08 13776.75,17382.37"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_0" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="25.22" shape="13754.67,17616.27 13748.51,17610.09 13743.51,17608.03 13739.69,17610.10 13737.03,17616.29"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_1" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="32.36" shape="13754.67,17616.27 13750.34,17611.48 13743.58,17604.48 13736.67,17597.65 13731.86,17593.36"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_2" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="13.52" shape="13754.67,17616.27 13747.66,17607.06 13746.65,17605.40"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_3" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="13754.67,17616.27 13754.53,17614.84 13754.90,17614.02"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_16" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="18.69" shape="13746.65,17605.40 13742.92,17599.31 13740.45,17593.04 13740.24,17588.24"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_17" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_17_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.34" shape="13754.90,17614.02 13755.77,17613.82 13757.15,17614.25"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_4" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="29.35" shape="13743.36,17588.95 13743.66,17593.01 13746.06,17598.58 13750.55,17605.66 13757.15,17614.25"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_5" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="28.06" shape="13743.36,17588.95 13737.03,17616.29"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_6" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="6.43" shape="13743.36,17588.95 13741.70,17593.38 13740.43,17594.51"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_7" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13743.36,17588.95 13742.31,17589.94 13741.44,17590.15"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_18" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_18_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.55" shape="13740.43,17594.51 13739.22,17595.59 13735.94,17595.58 13731.86,17593.36"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_19" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_19_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13741.44,17590.15 13740.75,17589.59 13740.24,17588.24"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_8" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="9.11" shape="13733.67,17590.72 13736.01,17592.00 13737.88,17592.01 13739.29,17590.75 13740.24,17588.24"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_9" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="33.26" shape="13733.67,17590.72 13738.59,17595.11 13745.73,17602.15 13752.71,17609.36 13757.15,17614.25"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_10" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="6.76" shape="13733.67,17590.72 13736.97,17594.61 13737.45,17596.20"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_11" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.54" shape="13733.67,17590.72 13734.21,17592.06 13734.08,17592.95 13733.91,17593.04"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_20" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_20_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="20.41" shape="13737.45,17596.20 13738.63,17600.17 13738.65,17607.40 13737.03,17616.29"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_21" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_21_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="2.14" shape="13733.91,17593.04 13733.30,17593.38 13731.86,17593.36"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_12" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="23.34" shape="13733.93,17615.51 13735.43,17607.61 13735.59,17601.28 13734.40,17596.53 13731.86,17593.36"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_13" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="27.99" shape="13733.93,17615.51 13740.24,17588.24"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_14" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="5.85" shape="13733.93,17615.51 13736.75,17610.39"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_15" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13733.93,17615.51 13735.00,17614.54 13735.87,17614.35"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_22" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_22_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="11.11" length="24.29" shape="13736.75,17610.39 13737.73,17608.62 13743.65,17606.43 13750.51,17608.46 13757.15,17614.25"/>
    </edge>
    <edge id=":cluster_1098574052_1098574061_247379905_23" function="internal">
        <lane id=":cluster_1098574052_1098574061_247379905_23_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13735.87,17614.35 13736.55,17614.93 13737.03,17616.29"/>
    </edge>
    <edge id=":cluster_252046467_252046470_0" function="internal">
        <lane id=":cluster_252046467_252046470_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="1.93" shape="13689.45,17232.13 13688.34,17231.20 13688.18,17230.74"/>
    </edge>
    <edge id=":cluster_252046467_252046470_3" function="internal">
        <lane id=":cluster_252046467_252046470_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.74" shape="13688.18,17230.74 13688.04,17230.36 13688.52,17229.61 13689.81,17228.95"/>
    </edge>
    <edge id=":cluster_252046467_252046470_1" function="internal">
        <lane id=":cluster_252046467_252046470_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="17.86" shape="13674.96,17221.62 13675.63,17224.17 13678.33,17226.24 13683.06,17227.83 13689.81,17228.95"/>
    </edge>
    <edge id=":cluster_252046467_252046470_2" function="internal">
        <lane id=":cluster_252046467_252046470_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.68" shape="13683.16,17237.01 13684.02,17233.26 13685.42,17230.66 13687.35,17229.23 13689.81,17228.95"/>
    </edge>
    <edge id=":cluster_258346775_2665408833_0" function="internal">
        <lane id=":cluster_258346775_2665408833_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="9.04" shape="13839.78,17490.40 13840.03,17492.89 13841.03,17494.64 13842.78,17495.64 13845.27,17495.90"/>
    </edge>
    <edge id=":cluster_258346775_2665408833_1" function="internal">
        <lane id=":cluster_258346775_2665408833_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.58" shape="13839.78,17490.40 13839.08,17493.64 13837.73,17496.29 13836.38,17498.94 13835.66,17502.18"/>
    </edge>
    <edge id=":cluster_258346775_2665408833_2" function="internal">
        <lane id=":cluster_258346775_2665408833_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13839.78,17490.40 13838.93,17491.56 13838.11,17491.93 13837.33,17491.50 13836.58,17490.27"/>
    </edge>
    <edge id=":cluster_258346775_2665408833_3" function="internal">
        <lane id=":cluster_258346775_2665408833_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.64" shape="13827.05,17496.39 13831.12,17495.98 13834.07,17494.82 13835.89,17492.92 13836.58,17490.27"/>
    </edge>
    <edge id=":cluster_258346775_2665408833_4" function="internal">
        <lane id=":cluster_258346775_2665408833_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="18.23" shape="13827.05,17496.39 13845.27,17495.90"/>
    </edge>
    <edge id=":cluster_258346775_2665408833_5" function="internal">
        <lane id=":cluster_258346775_2665408833_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="11.83" shape="13827.05,17496.39 13830.92,17496.73 13833.65,17497.80 13835.23,17499.62 13835.66,17502.18"/>
    </edge>
    <edge id=":cluster_258346775_2665408833_6" function="internal">
        <lane id=":cluster_258346775_2665408833_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.57" shape="13832.47,17502.03 13833.18,17498.79 13834.54,17496.15 13835.89,17493.51 13836.58,17490.27"/>
    </edge>
    <edge id=":cluster_258346775_2665408833_7" function="internal">
        <lane id=":cluster_258346775_2665408833_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="15.39" shape="13832.47,17502.03 13833.37,17499.53 13835.80,17497.68 13839.77,17496.47 13845.27,17495.90"/>
    </edge>
    <edge id=":cluster_258346775_2665408833_8" function="internal">
        <lane id=":cluster_258346775_2665408833_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.67" shape="13832.47,17502.03 13833.32,17500.87 13834.14,17500.51 13834.92,17500.94 13835.66,17502.18"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_0" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.10" shape="13803.69,17104.50 13803.69,17104.49"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_1" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="8.78" shape="13803.69,17104.50 13803.00,17099.90 13799.78,17098.45 13799.20,17098.62"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_2" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13803.69,17104.50 13802.79,17105.62 13801.95,17105.94"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_9" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="14.97" shape="13799.20,17098.62 13794.04,17100.15 13785.78,17105.00"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_10" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13801.95,17105.94 13801.19,17105.47 13800.51,17104.20"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_3" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="34.57" shape="13788.74,17097.17 13792.92,17110.83 13796.28,17116.56 13798.81,17114.35 13800.51,17104.20"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_4" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="16.65" shape="13788.74,17097.17 13803.69,17104.49"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_5" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="9.00" shape="13788.74,17097.17 13789.04,17099.52 13788.64,17101.61 13787.56,17103.44 13785.78,17105.00"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_6" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="19.28" shape="13800.51,17104.21 13799.90,17100.62 13797.24,17099.55 13792.53,17101.02 13785.78,17105.00"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_7" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="0.10" shape="13800.51,17104.21 13800.51,17104.20"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_8" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13800.51,17104.21 13801.41,17103.09 13802.24,17102.76"/>
    </edge>
    <edge id=":cluster_26718385_738066527_738066531_738066575_11" function="internal">
        <lane id=":cluster_26718385_738066527_738066531_738066575_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="13802.24,17102.76 13803.00,17103.22 13803.69,17104.49"/>
    </edge>

    <edge id="-132042183" from="252016278" to="247380550" priority="4" type="highway.residential">
        <lane id="-132042183_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="22.36" shape="13942.35,16975.27 13961.27,16963.35"/>
    </edge>
    <edge id="-133081985#0" from="252016271" to="cluster_26718385_738066527_738066531_738066575" priority="9" type="highway.primary" shape="13798.52,17146.27 13802.10,17104.35">
        <lane id="-133081985#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="36.50" shape="13797.40,17140.58 13800.51,17104.21"/>
    </edge>
    <edge id="-133081985#1" from="252017285" to="252016271" priority="9" type="highway.primary">
        <lane id="-133081985#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="83.37" shape="13790.19,17233.97 13796.56,17150.84"/>
    </edge>
    <edge id="-133081987#2" from="476189" to="26716586" priority="9" type="highway.primary" shape="13810.68,16999.70 13812.51,16985.21 13817.80,16943.31 13819.37,16928.85 13821.79,16906.36">
        <lane id="-133081987#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="82.25" shape="13809.77,16994.15 13810.92,16985.01 13816.21,16943.12 13817.78,16928.68 13819.52,16912.49"/>
    </edge>
    <edge id="-186623965#14" from="26110729" to="258585973" priority="7" type="highway.secondary" shape="14266.03,18073.90 14276.99,18073.46 14307.66,18072.86 14347.08,18072.05 14358.38,18071.69 14418.70,18069.97 14433.20,18069.42">
        <lane id="-186623965#14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="159.69" shape="14273.38,18068.80 14276.85,18068.66 14307.56,18068.06 14346.95,18067.25 14358.24,18066.89 14418.54,18065.17 14433.02,18064.62"/>
        <lane id="-186623965#14_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="159.69" shape="14273.51,18072.00 14276.94,18071.86 14307.63,18071.26 14347.04,18070.45 14358.33,18070.09 14418.65,18068.37 14433.14,18067.82"/>
    </edge>
    <edge id="-186623965#16" from="247379907" to="26110729" priority="7" type="highway.secondary" shape="14057.43,18072.20 14091.30,18071.76 14266.03,18073.90">
        <lane id="-186623965#16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="188.11" shape="14070.14,18067.23 14091.30,18066.96 14258.29,18069.00"/>
        <lane id="-186623965#16_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="188.11" shape="14070.19,18070.43 14091.30,18070.16 14258.25,18072.20"/>
    </edge>
    <edge id="-186623965#18" from="266570009" to="247379907" priority="7" type="highway.secondary" shape="13901.87,18087.55 13942.55,18079.30 13991.89,18073.97 14057.43,18072.20">
        <lane id="-186623965#18_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="144.74" shape="13900.92,18082.85 13941.81,18074.55 13991.57,18069.18 14044.79,18067.74"/>
        <lane id="-186623965#18_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="144.74" shape="13901.55,18085.98 13942.30,18077.72 13991.78,18072.37 14044.88,18070.94"/>
    </edge>
    <edge id="-194017408#1" from="2340562483" to="1679948677" priority="6" type="highway.tertiary" shape="14649.33,17221.64 14615.59,17233.57 14594.60,17239.41">
        <lane id="-194017408#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="53.44" shape="14645.87,17224.56 14616.07,17235.10 14595.03,17240.95"/>
    </edge>
    <edge id="-225249129#0" from="3588475451" to="256201389" priority="6" type="highway.tertiary">
        <lane id="-225249129#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.65" shape="14517.15,17262.90 14504.98,17266.35"/>
    </edge>
    <edge id="-225249129#1" from="652791048" to="3588475451" priority="6" type="highway.tertiary">
        <lane id="-225249129#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="60.64" shape="14589.39,17242.47 14531.03,17258.97"/>
    </edge>
    <edge id="-22917421#14" from="cluster_1098574052_1098574061_247379905" to="247379907" priority="5" type="highway.unclassified" shape="13755.91,17615.26 13765.26,17626.69 13794.97,17674.38 13831.78,17733.45 13892.33,17823.21 13909.00,17848.91 13917.00,17862.86 13950.38,17909.99 14000.59,17984.32 14012.42,18002.83 14040.75,18047.48 14051.33,18064.14 14057.43,18072.20">
        <lane id="-22917421#14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="533.59" shape="13757.15,17614.25 13766.56,17625.76 13796.33,17673.53 13833.12,17732.58 13893.66,17822.33 13910.37,17848.08 13918.35,17862.00 13951.70,17909.08 14001.93,17983.44 14013.77,18001.97 14042.10,18046.62 14050.44,18059.75"/>
    </edge>
    <edge id="-22917421#4" from="247379907" to="268061678" priority="5" type="highway.unclassified" shape="14057.43,18072.20 14063.55,18080.17 14124.74,18160.01">
        <lane id="-22917421#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="96.26" shape="14067.45,18082.63 14126.01,18159.04"/>
    </edge>
    <edge id="-22959475#4" from="3329935579" to="cluster_1098574052_1098574061_247379905" priority="4" type="highway.residential" shape="13565.01,17528.89 13601.59,17524.18 13614.26,17523.12 13638.06,17526.15 13649.52,17530.32 13660.06,17538.14 13708.33,17573.92 13736.43,17594.76 13739.86,17597.12">
        <lane id="-22959475#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="190.59" shape="13564.81,17527.30 13601.42,17522.59 13614.29,17521.51 13638.44,17524.59 13650.29,17528.90 13661.01,17536.85 13709.28,17572.63 13733.67,17590.72"/>
    </edge>
    <edge id="-23283472#2" from="252016278" to="252016282" priority="4" type="highway.residential" shape="13936.92,16980.58 13931.25,16970.04 13926.39,16958.17 13925.01,16951.78 13925.08,16945.00 13925.77,16941.75 13926.67,16938.08 13935.05,16901.31">
        <lane id="-23283472#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="70.88" shape="13931.99,16974.80 13929.80,16970.72 13924.86,16958.65 13923.41,16951.94 13923.48,16944.82 13924.21,16941.39 13925.11,16937.71 13932.21,16906.58"/>
    </edge>
    <edge id="-23283579#0" from="252046468" to="252017285" priority="4" type="highway.residential">
        <lane id="-23283579#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="61.69" shape="13722.79,17232.70 13784.08,17239.66"/>
    </edge>
    <edge id="-23283579#1" from="cluster_252046467_252046470" to="252046468" priority="4" type="highway.residential" shape="13684.14,17229.92 13717.25,17233.68">
        <lane id="-23283579#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="22.22" shape="13689.81,17228.95 13711.89,17231.46"/>
    </edge>
    <edge id="-23283580#1" from="252015689" to="252017289" priority="3" type="highway.living_street" shape="13684.35,17442.41 13690.88,17412.24 13689.69,17406.16 13695.01,17368.30 13699.73,17363.99 13700.25,17352.03">
        <lane id="-23283580#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="88.23" shape="13682.79,17442.07 13689.25,17412.22 13688.07,17406.20 13693.51,17367.51 13698.16,17363.26 13698.43,17357.09"/>
    </edge>
    <edge id="-23648008#0" from="274333875" to="280120513" priority="6" type="highway.tertiary">
        <lane id="-23648008#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="75.90" shape="14269.70,17319.56 14195.39,17334.96"/>
    </edge>
    <edge id="-23648008#1" from="3302422976" to="274333875" priority="6" type="highway.tertiary">
        <lane id="-23648008#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="22.35" shape="14305.69,17312.07 14283.82,17316.63"/>
    </edge>
    <edge id="-23648008#3" from="256201389" to="3302422976" priority="6" type="highway.tertiary" shape="14498.06,17266.64 14432.02,17281.72 14312.27,17309.06">
        <lane id="-23648008#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="175.60" shape="14491.06,17269.88 14432.38,17283.28 14319.86,17308.97"/>
    </edge>
    <edge id="-23686088#0" from="252016281" to="32319828" priority="9" type="highway.primary">
        <lane id="-23686088#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="36.79" shape="13824.19,16876.75 13828.97,16840.28"/>
    </edge>
    <edge id="-23686088#1" from="26716586" to="252016281" priority="9" type="highway.primary">
        <lane id="-23686088#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.51" shape="13820.47,16904.19 13822.70,16887.83"/>
    </edge>
    <edge id="-23840712#0" from="258346773" to="258346772" priority="4" type="highway.residential" shape="13912.40,17493.27 13913.07,17537.81 13919.14,17587.35">
        <lane id="-23840712#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="87.09" shape="13914.11,17500.43 13914.67,17537.70 13920.73,17587.16"/>
    </edge>
    <edge id="-23840712#3" from="258347997" to="258346773" priority="4" type="highway.residential" shape="13912.69,17464.27 13912.59,17471.69 13912.46,17486.40 13912.40,17493.27">
        <lane id="-23840712#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="16.20" shape="13914.22,17469.80 13914.19,17471.71 13914.06,17486.00"/>
    </edge>
    <edge id="-23840712#4" from="252016273" to="258347997" priority="4" type="highway.residential" shape="13915.61,17389.67 13915.43,17396.34 13912.69,17464.27">
        <lane id="-23840712#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="62.99" shape="13917.05,17395.62 13917.03,17396.39 13914.52,17458.56"/>
    </edge>
    <edge id="-23840888#0" from="258346776" to="258347999" priority="4" type="highway.residential">
        <lane id="-23840888#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="53.32" shape="13983.89,17499.11 13985.42,17552.40"/>
    </edge>
    <edge id="-23840888#1" from="258348002" to="258346776" priority="4" type="highway.residential">
        <lane id="-23840888#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="18.31" shape="13982.72,17466.37 13983.41,17484.67"/>
    </edge>
    <edge id="-23840935" from="258348233" to="258348232" priority="4" type="highway.residential">
        <lane id="-23840935_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="84.89" shape="14062.22,17549.91 14049.62,17465.96"/>
    </edge>
    <edge id="-23840971" from="258348535" to="cluster_258346775_2665408833" priority="4" type="highway.residential" shape="13840.67,17429.30 13837.94,17496.19">
        <lane id="-23840971_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="61.08" shape="13842.27,17429.37 13839.78,17490.40"/>
    </edge>
    <edge id="-23840972" from="258348534" to="cluster_258346775_2665408833" priority="4" type="highway.residential" shape="13829.45,17599.66 13830.71,17572.91 13834.34,17496.33">
        <lane id="-23840972_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="97.66" shape="13827.85,17599.58 13829.11,17572.83 13832.47,17502.03"/>
    </edge>
    <edge id="-24487264" from="266574870" to="256201389" priority="4" type="highway.residential">
        <lane id="-24487264_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="166.35" shape="14517.44,17439.46 14497.38,17274.33"/>
    </edge>
    <edge id="-24610382" from="252016275" to="252016277" priority="4" type="highway.residential">
        <lane id="-24610382_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="26.61" shape="13836.68,17055.40 13857.51,17038.84"/>
    </edge>
    <edge id="-25166682#0" from="274331914" to="274333875" priority="4" type="highway.residential">
        <lane id="-25166682#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.92" shape="14285.44,17397.39 14276.04,17324.08"/>
    </edge>
    <edge id="-25168493" from="2340562483" to="274353299" priority="4" type="highway.residential">
        <lane id="-25168493_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="125.00" shape="14651.19,17225.77 14658.94,17350.53"/>
    </edge>
    <edge id="-28675493" from="1679948681" to="280120513" priority="6" type="highway.tertiary">
        <lane id="-28675493_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="90.85" shape="14180.53,17236.74 14188.55,17327.23"/>
        <lane id="-28675493_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="90.85" shape="14177.35,17237.02 14185.36,17327.51"/>
    </edge>
    <edge id="-28675494#1" from="3008854750" to="62426694" priority="6" type="highway.tertiary" shape="14164.80,17109.23 14171.44,17182.60 14172.42,17193.44">
        <lane id="-28675494#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.43" shape="14169.94,17112.78 14176.22,17182.17 14176.56,17185.91"/>
        <lane id="-28675494#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.43" shape="14166.75,17113.07 14173.03,17182.46 14173.37,17186.20"/>
    </edge>
    <edge id="-28675510#0" from="796761043" to="252017285" priority="9" type="highway.primary">
        <lane id="-28675510#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="122.73" shape="13774.84,17370.99 13788.76,17249.05"/>
    </edge>
    <edge id="-28675510#11" from="294223020" to="cluster_1098574052_1098574061_247379905" priority="9" type="highway.primary" shape="13673.67,17866.30 13681.04,17838.14 13683.63,17827.56 13729.06,17641.35 13733.97,17621.99 13734.79,17618.65 13735.48,17615.90">
        <lane id="-28675510#11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="257.90" shape="13672.12,17865.89 13679.49,17837.75 13682.08,17827.18 13727.51,17640.96 13732.42,17621.60 13733.24,17618.26 13733.93,17615.51"/>
    </edge>
    <edge id="-28675510#3" from="258346770" to="796761043" priority="9" type="highway.primary" shape="13761.00,17496.85 13762.47,17486.81 13769.45,17430.97 13775.80,17376.72">
        <lane id="-28675510#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="109.46" shape="13760.29,17490.64 13760.88,17486.59 13767.86,17430.78 13773.57,17382.00"/>
    </edge>
    <edge id="-28675510#5" from="cluster_1098574052_1098574061_247379905" to="258346770" priority="9" type="highway.primary" shape="13739.86,17597.12 13742.49,17585.55 13761.00,17496.85">
        <lane id="-28675510#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="88.70" shape="13740.24,17588.24 13740.93,17585.21 13758.41,17501.42"/>
    </edge>
    <edge id="-28691861" from="315373118" to="315372838" priority="4" type="highway.residential">
        <lane id="-28691861_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="117.57" shape="14032.58,17311.93 13915.08,17315.97"/>
    </edge>
    <edge id="-290365598#1" from="258346776" to="258346773" priority="4" type="highway.residential" shape="13982.09,17491.99 13952.85,17492.53 13912.40,17493.27">
        <lane id="-290365598#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="55.15" shape="13974.86,17493.72 13952.88,17494.13 13919.72,17494.74"/>
    </edge>
    <edge id="-297047307" from="280120513" to="256190139" priority="6" type="highway.tertiary" shape="14184.47,17335.59 14188.94,17376.46 14191.82,17402.74">
        <lane id="-297047307_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="55.16" shape="14186.81,17342.28 14190.53,17376.29 14192.81,17397.11"/>
    </edge>
    <edge id="-297047308" from="62426694" to="1679948681" priority="6" type="highway.tertiary">
        <lane id="-297047308_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="28.52" shape="14174.56,17200.62 14176.70,17229.07"/>
    </edge>
    <edge id="-297047309#0" from="256189978" to="3008854750" priority="6" type="highway.tertiary">
        <lane id="-297047309#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="91.17" shape="14157.81,17014.31 14166.03,17105.10"/>
    </edge>
    <edge id="-297047310#2" from="258347996" to="26110729" priority="6" type="highway.tertiary" shape="14199.10,17460.28 14206.17,17517.16 14210.41,17548.86 14211.68,17558.34 14212.86,17565.78 14215.66,17587.81 14217.69,17607.85 14222.01,17650.54 14224.20,17669.62 14225.18,17678.14 14227.02,17692.37 14232.59,17735.37 14235.65,17756.43 14239.79,17796.17 14240.46,17801.87 14240.83,17805.06 14254.78,17942.87 14255.47,17949.78 14264.15,18043.78 14265.35,18065.39 14266.03,18073.90">
        <lane id="-297047310#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="601.46" shape="14201.34,17465.30 14207.76,17516.96 14212.00,17548.65 14213.26,17558.11 14214.44,17565.55 14217.25,17587.63 14219.28,17607.69 14223.60,17650.37 14225.79,17669.44 14226.77,17677.95 14228.61,17692.16 14234.18,17735.15 14237.24,17756.23 14241.38,17796.00 14242.05,17801.68 14242.42,17804.89 14256.37,17942.71 14257.06,17949.63 14265.75,18043.66 14266.82,18063.08"/>
    </edge>
    <edge id="-297047310#3" from="256190139" to="258347996" priority="6" type="highway.tertiary">
        <lane id="-297047310#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="47.31" shape="14194.00,17407.22 14199.94,17454.15"/>
    </edge>
    <edge id="-309744810#1" from="cluster_26718385_738066527_738066531_738066575" to="476189" priority="9" type="highway.primary" shape="13802.10,17104.35 13804.49,17078.10 13805.05,17071.83 13806.28,17057.89 13809.80,17011.42 13810.68,16999.70">
        <lane id="-309744810#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="99.89" shape="13800.51,17104.20 13802.90,17077.96 13803.46,17071.69 13804.69,17057.76 13808.20,17011.30 13808.70,17004.66"/>
    </edge>
    <edge id="-323450710#0" from="3302422984" to="3302422976" priority="4" type="highway.residential" shape="14296.05,17207.33 14310.47,17297.73 14312.27,17309.06">
        <lane id="-323450710#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="95.59" shape="14297.63,17207.08 14312.05,17297.48 14312.69,17301.48"/>
    </edge>
    <edge id="-353069169#0" from="3302156369" to="3588475451" priority="4" type="highway.residential" shape="14506.15,17166.00 14519.07,17236.13 14520.10,17241.74 14521.65,17250.16 14523.37,17259.48">
        <lane id="-353069169#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="87.54" shape="14507.72,17165.71 14520.64,17235.84 14521.67,17241.45 14523.22,17249.87 14523.58,17251.80"/>
    </edge>
    <edge id="-42925825#2" from="247379910" to="26110729" priority="6" type="highway.tertiary" shape="14293.53,18337.23 14287.34,18275.83 14266.71,18081.13 14266.03,18073.90">
        <lane id="-42925825#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="254.19" shape="14291.94,18337.39 14285.75,18275.99 14265.47,18084.58"/>
    </edge>
    <edge id="-4936412" from="256490868" to="32319828" priority="9" type="highway.primary">
        <lane id="-4936412_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="34.03" shape="13837.44,16795.75 13833.52,16829.56"/>
    </edge>
    <edge id="-8716807#0" from="252016274" to="252017285" priority="5" type="highway.unclassified" shape="13903.95,17224.77 13796.66,17241.26 13791.17,17242.08">
        <lane id="-8716807#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="100.28" shape="13898.45,17227.23 13799.33,17242.47"/>
    </edge>
    <edge id="-8716807#4" from="247380551" to="252016274" priority="5" type="highway.unclassified" shape="14025.02,17209.85 14018.17,17210.70 13997.90,17213.20 13961.79,17217.84 13923.92,17222.38 13903.95,17224.77">
        <lane id="-8716807#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="110.77" shape="14019.55,17212.14 14018.37,17212.29 13998.10,17214.79 13961.99,17219.43 13924.11,17223.97 13909.62,17225.70"/>
    </edge>
    <edge id="-8716807#5" from="256190118" to="247380551" priority="5" type="highway.unclassified">
        <lane id="-8716807#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="65.54" shape="14095.90,17203.68 14030.75,17210.83"/>
    </edge>
    <edge id="-8716807#6" from="62426694" to="256190118" priority="5" type="highway.unclassified">
        <lane id="-8716807#6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="58.51" shape="14165.32,17195.85 14107.18,17202.42"/>
    </edge>
    <edge id="132042183" from="247380550" to="252016278" priority="4" type="highway.residential">
        <lane id="132042183_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="22.36" shape="13962.97,16966.06 13944.06,16977.97"/>
    </edge>
    <edge id="133081985#0" from="cluster_26718385_738066527_738066531_738066575" to="252016271" priority="9" type="highway.primary" shape="13802.10,17104.35 13798.52,17146.27">
        <lane id="133081985#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="36.50" shape="13803.69,17104.49 13800.59,17140.85"/>
    </edge>
    <edge id="133081985#1" from="252016271" to="252017285" priority="9" type="highway.primary">
        <lane id="133081985#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="83.37" shape="13799.76,17151.08 13793.38,17234.21"/>
    </edge>
    <edge id="133081987#0" from="26716586" to="476189" priority="9" type="highway.primary" shape="13821.79,16906.36 13819.37,16928.85 13817.80,16943.31 13812.51,16985.21 13810.68,16999.70">
        <lane id="133081987#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="82.31" shape="13822.70,16912.83 13820.96,16929.02 13819.39,16943.50 13814.10,16985.41 13812.94,16994.55"/>
    </edge>
    <edge id="133081987#3" from="476189" to="cluster_26718385_738066527_738066531_738066575" priority="9" type="highway.primary" shape="13810.68,16999.70 13809.80,17011.42 13806.28,17057.89 13805.05,17071.83 13804.49,17078.10 13802.10,17104.35">
        <lane id="133081987#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="99.94" shape="13811.89,17004.90 13811.40,17011.54 13807.87,17058.02 13806.64,17071.97 13806.08,17078.24 13803.69,17104.50"/>
    </edge>
    <edge id="155600123#0" from="26110729" to="258347996" priority="6" type="highway.tertiary" shape="14266.03,18073.90 14265.35,18065.39 14264.15,18043.78 14255.47,17949.78 14254.78,17942.87 14240.83,17805.06 14240.46,17801.87 14239.79,17796.17 14235.65,17756.43 14232.59,17735.37 14227.02,17692.37 14225.18,17678.14 14224.20,17669.62 14222.01,17650.54 14217.69,17607.85 14215.66,17587.81 14212.86,17565.78 14211.68,17558.34 14210.41,17548.86 14206.17,17517.16 14199.10,17460.28">
        <lane id="155600123#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="601.32" shape="14263.63,18063.34 14262.55,18043.90 14253.88,17949.93 14253.19,17943.03 14239.24,17805.22 14238.87,17802.06 14238.20,17796.35 14234.06,17756.63 14231.00,17735.59 14225.43,17692.58 14223.59,17678.33 14222.61,17669.80 14220.42,17650.71 14216.10,17608.01 14214.07,17587.99 14211.28,17566.01 14210.10,17558.57 14208.82,17549.07 14204.58,17517.36 14198.16,17465.69"/>
    </edge>
    <edge id="155723703#0" from="32319828" to="32319829" priority="4" type="highway.residential" spreadType="center" shape="13831.28,16834.98 13827.34,16833.34 13734.18,16813.85">
        <lane id="155723703#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="92.60" shape="13824.81,16832.81 13734.18,16813.85"/>
    </edge>
    <edge id="160807420" from="26715772" to="26716586" priority="4" type="highway.residential" spreadType="center" shape="13733.34,16897.00 13806.10,16910.90 13814.92,16910.45 13817.89,16908.69 13821.79,16906.36">
        <lane id="160807420_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="83.77" shape="13733.34,16897.00 13806.10,16910.90 13814.92,16910.45 13815.66,16910.01"/>
    </edge>
    <edge id="186623965#15" from="26110729" to="247379907" priority="7" type="highway.secondary" shape="14266.03,18073.90 14091.30,18071.76 14057.43,18072.20">
        <lane id="186623965#15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="187.95" shape="14258.17,18078.60 14091.30,18076.56 14070.27,18076.83"/>
        <lane id="186623965#15_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="187.95" shape="14258.21,18075.40 14091.30,18073.36 14070.23,18073.63"/>
    </edge>
    <edge id="186623965#17" from="247379907" to="266570009" priority="7" type="highway.secondary" shape="14057.43,18072.20 13991.89,18073.97 13942.55,18079.30 13901.87,18087.55">
        <lane id="186623965#17_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.63" shape="14045.05,18077.34 13992.21,18078.76 13943.29,18084.05 13902.82,18092.25"/>
        <lane id="186623965#17_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.63" shape="14044.97,18074.14 13992.00,18075.57 13942.80,18080.88 13902.19,18089.12"/>
    </edge>
    <edge id="186623965#9" from="258585973" to="26110729" priority="7" type="highway.secondary" shape="14433.20,18069.42 14418.70,18069.97 14358.38,18071.69 14347.08,18072.05 14307.66,18072.86 14276.99,18073.46 14266.03,18073.90">
        <lane id="186623965#9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="159.68" shape="14433.38,18074.22 14418.86,18074.77 14358.52,18076.49 14347.21,18076.85 14307.76,18077.66 14277.13,18078.26 14273.76,18078.39"/>
        <lane id="186623965#9_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="159.68" shape="14433.26,18071.02 14418.75,18071.57 14358.43,18073.29 14347.12,18073.65 14307.69,18074.46 14277.04,18075.06 14273.64,18075.20"/>
    </edge>
    <edge id="194017408#0" from="1679948677" to="2340562483" priority="6" type="highway.tertiary" shape="14594.60,17239.41 14615.59,17233.57 14649.33,17221.64">
        <lane id="194017408#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="53.22" shape="14594.17,17237.87 14615.11,17232.04 14644.80,17221.55"/>
    </edge>
    <edge id="225249129#0" from="256201389" to="3588475451" priority="6" type="highway.tertiary">
        <lane id="225249129#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="12.65" shape="14504.11,17263.27 14516.28,17259.82"/>
    </edge>
    <edge id="225249129#1" from="3588475451" to="652791048" priority="6" type="highway.tertiary">
        <lane id="225249129#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="60.64" shape="14530.16,17255.90 14588.51,17239.39"/>
    </edge>
    <edge id="22917421#3" from="268061678" to="247379907" priority="5" type="highway.unclassified" shape="14124.74,18160.01 14063.55,18080.17 14057.43,18072.20">
        <lane id="22917421#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="96.26" shape="14123.47,18160.98 14064.92,18084.58"/>
    </edge>
    <edge id="22917421#5" from="247379907" to="cluster_1098574052_1098574061_247379905" priority="5" type="highway.unclassified" shape="14057.43,18072.20 14051.33,18064.14 14040.75,18047.48 14012.42,18002.83 14000.59,17984.32 13950.38,17909.99 13917.00,17862.86 13909.00,17848.91 13892.33,17823.21 13831.78,17733.45 13794.97,17674.38 13765.26,17626.69 13755.91,17615.26">
        <lane id="22917421#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="533.47" shape="14047.88,18061.69 14039.40,18048.34 14011.07,18003.69 13999.25,17985.20 13949.06,17910.90 13915.65,17863.72 13907.63,17849.74 13891.00,17824.09 13830.44,17734.32 13793.61,17675.23 13763.96,17627.62 13754.67,17616.27"/>
    </edge>
    <edge id="22959475#0" from="cluster_1098574052_1098574061_247379905" to="3329935579" priority="4" type="highway.residential" shape="13739.86,17597.12 13736.43,17594.76 13708.33,17573.92 13660.06,17538.14 13649.52,17530.32 13638.06,17526.15 13614.26,17523.12 13601.59,17524.18 13565.01,17528.89">
        <lane id="22959475#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="188.24" shape="13731.86,17593.36 13707.38,17575.21 13659.11,17539.43 13648.75,17531.74 13637.68,17527.71 13614.23,17524.73 13601.76,17525.77 13565.21,17530.48"/>
    </edge>
    <edge id="22959550#0" from="256190139" to="256190156" priority="4" type="highway.residential" spreadType="center">
        <lane id="22959550#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="61.33" shape="14184.90,17402.72 14123.57,17402.57"/>
    </edge>
    <edge id="22959550#1" from="256190156" to="247380547" priority="4" type="highway.residential" spreadType="center" shape="14118.44,17402.56 14052.75,17402.06 14044.81,17402.32">
        <lane id="22959550#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="62.71" shape="14113.02,17402.52 14052.75,17402.06 14050.31,17402.14"/>
    </edge>
    <edge id="22959550#3" from="247380547" to="252016273" priority="4" type="highway.residential" spreadType="center" shape="14044.81,17402.32 14020.48,17402.30 13915.61,17389.67">
        <lane id="22959550#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="116.84" shape="14039.05,17402.32 14020.48,17402.30 13922.92,17390.55"/>
    </edge>
    <edge id="22959550#4" from="252016273" to="796761043" priority="4" type="highway.residential" spreadType="center" shape="13915.61,17389.67 13780.75,17377.23 13775.80,17376.72">
        <lane id="22959550#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="126.14" shape="13908.54,17389.02 13782.93,17377.43"/>
    </edge>
    <edge id="22959552#0" from="247380550" to="256189976" priority="4" type="highway.residential" spreadType="center" shape="13965.41,16962.63 13980.78,17007.08 13995.09,17054.48">
        <lane id="22959552#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="91.39" shape="13967.10,16967.51 13980.78,17007.08 13995.09,17054.48"/>
    </edge>
    <edge id="22959552#1" from="256189976" to="252041405" priority="4" type="highway.residential" spreadType="center" shape="13995.09,17054.48 14004.07,17089.99 14010.68,17120.11">
        <lane id="22959552#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="61.84" shape="13995.09,17054.48 14004.07,17089.99 14009.47,17114.62"/>
    </edge>
    <edge id="22959552#2" from="252041405" to="247380551" priority="4" type="highway.residential" spreadType="center" shape="14010.68,17120.11 14017.86,17165.05 14021.80,17189.70 14025.02,17209.85">
        <lane id="22959552#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="78.21" shape="14011.54,17125.46 14017.86,17165.05 14021.80,17189.70 14023.88,17202.69"/>
    </edge>
    <edge id="22959552#4" from="247380551" to="315373118" priority="4" type="highway.residential" spreadType="center">
        <lane id="22959552#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="88.91" shape="14025.80,17217.03 14035.34,17305.42"/>
    </edge>
    <edge id="22959552#5" from="315373118" to="247380547" priority="4" type="highway.residential" spreadType="center" shape="14035.86,17310.22 14040.98,17360.81 14044.81,17402.32">
        <lane id="22959552#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="82.18" shape="14036.32,17314.80 14040.98,17360.81 14044.28,17396.59"/>
    </edge>
    <edge id="23283435#1" from="cluster_26718385_738066527_738066531_738066575" to="cluster_252046467_252046470" priority="3" type="highway.living_street" spreadType="center" shape="13788.45,17103.20 13773.67,17113.18 13751.97,17128.94 13686.74,17179.89 13682.55,17182.91 13679.13,17186.95 13674.26,17227.42">
        <lane id="23283435#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="169.58" shape="13785.78,17105.00 13773.67,17113.18 13751.97,17128.94 13686.74,17179.89 13682.55,17182.91 13679.13,17186.95 13674.96,17221.62"/>
    </edge>
    <edge id="23283436" from="476189" to="252016108" priority="4" type="highway.residential" spreadType="center">
        <lane id="23283436_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="65.76" shape="13803.80,16998.68 13738.75,16989.03"/>
    </edge>
    <edge id="23283469" from="252016270" to="252016271" priority="4" type="highway.residential" spreadType="center" shape="13890.89,17135.31 13805.04,17145.92 13798.52,17146.27">
        <lane id="23283469_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="80.31" shape="13885.18,17136.02 13805.47,17145.87"/>
    </edge>
    <edge id="23283470#0" from="252016273" to="315372838" priority="4" type="highway.residential" spreadType="center" shape="13915.61,17389.67 13913.19,17340.99 13911.88,17314.48">
        <lane id="23283470#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="64.71" shape="13915.32,17383.83 13913.19,17340.99 13912.11,17319.20"/>
    </edge>
    <edge id="23283470#2" from="315372838" to="252016274" priority="4" type="highway.residential" spreadType="center">
        <lane id="23283470#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="78.13" shape="13911.47,17309.88 13904.59,17232.05"/>
    </edge>
    <edge id="23283470#3" from="252016274" to="252016270" priority="4" type="highway.residential" spreadType="center" shape="13903.95,17224.77 13901.17,17205.68 13897.71,17182.04 13890.89,17135.31">
        <lane id="23283470#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="77.68" shape="13902.91,17217.66 13901.17,17205.68 13897.71,17182.04 13891.69,17140.80"/>
    </edge>
    <edge id="23283470#5" from="252016270" to="252016277" priority="4" type="highway.residential" spreadType="center">
        <lane id="23283470#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="89.27" shape="13889.40,17129.75 13866.21,17043.55"/>
    </edge>
    <edge id="23283472#0" from="252016282" to="252016278" priority="4" type="highway.residential" shape="13935.05,16901.31 13926.67,16938.08 13925.77,16941.75 13925.08,16945.00 13925.01,16951.78 13926.39,16958.17 13931.25,16970.04 13936.92,16980.58">
        <lane id="23283472#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="68.57" shape="13935.33,16907.30 13928.23,16938.44 13927.33,16942.11 13926.68,16945.18 13926.61,16951.62 13927.92,16957.69 13932.70,16969.36 13934.81,16973.28"/>
    </edge>
    <edge id="23283473" from="252016282" to="252016281" priority="4" type="highway.residential" spreadType="center" shape="13935.05,16901.31 13829.59,16883.16 13825.06,16882.40">
        <lane id="23283473_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="97.06" shape="13927.87,16900.07 13832.21,16883.61"/>
    </edge>
    <edge id="23283474" from="252016280" to="252016282" priority="4" type="highway.residential" spreadType="center">
        <lane id="23283474_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="51.04" shape="13948.01,16846.27 13936.31,16895.95"/>
    </edge>
    <edge id="23283579#0" from="252017285" to="252046468" priority="4" type="highway.residential">
        <lane id="23283579#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="61.69" shape="13783.72,17242.84 13722.42,17235.88"/>
    </edge>
    <edge id="23283579#1" from="252046468" to="cluster_252046467_252046470" priority="4" type="highway.residential" shape="13717.25,17233.68 13684.14,17229.92">
        <lane id="23283579#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="22.22" shape="13711.53,17234.64 13689.45,17232.13"/>
    </edge>
    <edge id="23283580#0" from="252017289" to="252015689" priority="3" type="highway.living_street" shape="13700.25,17352.03 13699.73,17363.99 13695.01,17368.30 13689.69,17406.16 13690.88,17412.24 13684.35,17442.41">
        <lane id="23283580#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="88.83" shape="13701.63,17357.23 13701.30,17364.72 13696.51,17369.09 13691.31,17406.12 13692.51,17412.26 13685.91,17442.75"/>
    </edge>
    <edge id="23285888#0" from="252016270" to="252041405" priority="4" type="highway.residential" spreadType="center" shape="13890.89,17135.31 13914.02,17132.38 13990.68,17122.64 14010.68,17120.11">
        <lane id="23285888#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="109.58" shape="13896.39,17134.61 13914.02,17132.38 13990.68,17122.64 14005.10,17120.82"/>
    </edge>
    <edge id="23286179#0" from="252046468" to="252017289" priority="4" type="highway.residential" spreadType="center">
        <lane id="23286179#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="107.14" shape="13716.24,17240.74 13701.00,17346.79"/>
    </edge>
    <edge id="23286179#1" from="252017289" to="252046469" priority="4" type="highway.residential" spreadType="center">
        <lane id="23286179#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="18.88" shape="13693.45,17351.28 13674.68,17349.20"/>
    </edge>
    <edge id="23286179#2" from="252046469" to="cluster_252046467_252046470" priority="4" type="highway.residential" spreadType="center" shape="13667.70,17348.43 13684.14,17229.92">
        <lane id="23286179#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="107.12" shape="13668.44,17343.12 13683.16,17237.01"/>
    </edge>
    <edge id="23286180" from="252046469" to="762399659" priority="3" type="highway.living_street" shape="13667.70,17348.43 13615.69,17363.84 13614.97,17373.38 13612.57,17398.43">
        <lane id="23286180_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="83.92" shape="13665.39,17350.78 13617.20,17365.06 13616.56,17373.52 13614.16,17398.58"/>
    </edge>
    <edge id="23647118" from="256189977" to="256190118" priority="4" type="highway.residential" spreadType="center">
        <lane id="23647118_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="163.40" shape="14085.91,17031.54 14100.71,17194.26"/>
    </edge>
    <edge id="23647126" from="256190156" to="256190118" priority="4" type="highway.residential" spreadType="center">
        <lane id="23647126_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="189.15" shape="14117.98,17397.16 14101.98,17208.68"/>
    </edge>
    <edge id="23648008#0" from="280120513" to="274333875" priority="6" type="highway.tertiary">
        <lane id="23648008#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="75.90" shape="14194.74,17331.83 14269.05,17316.43"/>
    </edge>
    <edge id="23648008#1" from="274333875" to="3302422976" priority="6" type="highway.tertiary">
        <lane id="23648008#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="22.35" shape="14283.17,17313.49 14305.04,17308.93"/>
    </edge>
    <edge id="23648008#2" from="3302422976" to="256201389" priority="6" type="highway.tertiary" shape="14312.27,17309.06 14432.02,17281.72 14498.06,17266.64">
        <lane id="23648008#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="175.60" shape="14319.15,17305.85 14431.66,17280.16 14490.34,17266.76"/>
    </edge>
    <edge id="23656410#0" from="26718384" to="cluster_26718385_738066527_738066531_738066575" priority="3" type="highway.living_street" spreadType="center" shape="13775.78,17075.35 13786.06,17086.91 13789.58,17100.40">
        <lane id="23656410#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="25.48" shape="13776.17,17075.79 13786.06,17086.91 13788.74,17097.17"/>
    </edge>
    <edge id="23686088#0" from="32319828" to="252016281" priority="9" type="highway.primary">
        <lane id="23686088#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="36.79" shape="13832.14,16840.70 13827.36,16877.17"/>
    </edge>
    <edge id="23686088#1" from="252016281" to="26716586" priority="9" type="highway.primary">
        <lane id="23686088#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.51" shape="13825.87,16888.26 13823.64,16904.63"/>
    </edge>
    <edge id="23840712#0" from="258346772" to="258346773" priority="4" type="highway.residential" shape="13919.14,17587.35 13913.07,17537.81 13912.40,17493.27">
        <lane id="23840712#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="87.44" shape="13917.55,17587.54 13911.47,17537.92 13910.91,17500.48"/>
    </edge>
    <edge id="23840712#1" from="258346773" to="258347997" priority="4" type="highway.residential" shape="13912.40,17493.27 13912.46,17486.40 13912.59,17471.69 13912.69,17464.27">
        <lane id="23840712#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="16.21" shape="13910.86,17485.97 13910.99,17471.67 13911.02,17469.76"/>
    </edge>
    <edge id="23840712#4" from="258347997" to="252016273" priority="4" type="highway.residential" shape="13912.69,17464.27 13915.43,17396.34 13915.61,17389.67">
        <lane id="23840712#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="62.95" shape="13911.32,17458.43 13913.83,17396.28 13913.85,17395.53"/>
    </edge>
    <edge id="23840713#0" from="258346770" to="cluster_258346775_2665408833" priority="4" type="highway.residential" spreadType="center" shape="13761.00,17496.85 13766.16,17496.92 13834.34,17496.33">
        <lane id="23840713#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="58.61" shape="13768.44,17496.90 13827.05,17496.39"/>
    </edge>
    <edge id="23840713#2" from="cluster_258346775_2665408833" to="258346773" priority="4" type="highway.residential" spreadType="center" shape="13837.94,17496.19 13912.40,17493.27">
        <lane id="23840713#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="59.94" shape="13845.27,17495.90 13905.17,17493.55"/>
    </edge>
    <edge id="23840887#0" from="258347997" to="258348002" priority="4" type="highway.residential" spreadType="center" shape="13912.69,17464.27 13952.45,17463.66 13981.00,17463.26">
        <lane id="23840887#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="56.36" shape="13919.98,17464.16 13952.45,17463.66 13976.34,17463.33"/>
    </edge>
    <edge id="23840887#2" from="258348002" to="258348232" priority="4" type="highway.residential" spreadType="center">
        <lane id="23840887#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="60.44" shape="13985.74,17463.19 14046.17,17462.28"/>
    </edge>
    <edge id="23840887#3" from="258348232" to="258347996" priority="4" type="highway.residential" spreadType="center" shape="14050.68,17462.21 14053.33,17462.17 14199.10,17460.28">
        <lane id="23840887#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="136.09" shape="14055.62,17462.14 14191.70,17460.38"/>
    </edge>
    <edge id="23840888#0" from="258347999" to="258346776" priority="4" type="highway.residential">
        <lane id="23840888#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="53.32" shape="13982.22,17552.50 13980.70,17499.20"/>
    </edge>
    <edge id="23840888#1" from="258346776" to="258348002" priority="4" type="highway.residential">
        <lane id="23840888#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="18.31" shape="13980.22,17484.79 13979.52,17466.49"/>
    </edge>
    <edge id="23840935" from="258348232" to="258348233" priority="4" type="highway.residential">
        <lane id="23840935_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="84.89" shape="14052.79,17465.48 14065.38,17549.43"/>
    </edge>
    <edge id="23840971" from="cluster_258346775_2665408833" to="258348535" priority="4" type="highway.residential" shape="13837.94,17496.19 13840.67,17429.30">
        <lane id="23840971_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="61.08" shape="13836.58,17490.27 13839.07,17429.23"/>
    </edge>
    <edge id="23840972" from="cluster_258346775_2665408833" to="258348534" priority="4" type="highway.residential" shape="13834.34,17496.33 13830.71,17572.91 13829.45,17599.66">
        <lane id="23840972_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="97.66" shape="13835.66,17502.18 13832.31,17572.99 13831.05,17599.74"/>
    </edge>
    <edge id="24487264" from="256201389" to="266574870" priority="4" type="highway.residential">
        <lane id="24487264_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="166.35" shape="14500.56,17273.94 14520.62,17439.08"/>
    </edge>
    <edge id="24610382" from="252016277" to="252016275" priority="4" type="highway.residential">
        <lane id="24610382_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="26.61" shape="13859.50,17041.34 13838.68,17057.90"/>
    </edge>
    <edge id="24675285" from="268197981" to="26718384" priority="4" type="highway.residential" spreadType="center">
        <lane id="24675285_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="63.32" shape="13712.51,17066.34 13775.20,17075.27"/>
    </edge>
    <edge id="24694889" from="252016277" to="252016278" priority="4" type="highway.residential" spreadType="center">
        <lane id="24694889_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="79.24" shape="13868.14,17032.59 13931.34,16984.80"/>
    </edge>
    <edge id="25166682#0" from="274333875" to="274331914" priority="4" type="highway.residential">
        <lane id="25166682#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.92" shape="14279.22,17323.67 14288.62,17396.99"/>
    </edge>
    <edge id="25168493" from="274353299" to="2340562483" priority="4" type="highway.residential">
        <lane id="25168493_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="125.00" shape="14655.74,17350.73 14648.00,17225.97"/>
    </edge>
    <edge id="28675493" from="280120513" to="1679948681" priority="6" type="highway.tertiary">
        <lane id="28675493_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="90.85" shape="14182.17,17327.79 14174.16,17237.30"/>
    </edge>
    <edge id="28675494#0" from="62426694" to="3008854750" priority="6" type="highway.tertiary" shape="14172.42,17193.44 14171.44,17182.60 14164.80,17109.23">
        <lane id="28675494#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.42" shape="14170.18,17186.48 14169.85,17182.74 14163.57,17113.36"/>
    </edge>
    <edge id="28675510#0" from="252017285" to="796761043" priority="9" type="highway.primary">
        <lane id="28675510#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="122.73" shape="13791.94,17249.42 13778.02,17371.36"/>
    </edge>
    <edge id="28675510#1" from="796761043" to="258346770" priority="9" type="highway.primary" shape="13775.80,17376.72 13769.45,17430.97 13762.47,17486.81 13761.00,17496.85">
        <lane id="28675510#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="109.55" shape="13776.75,17382.37 13771.04,17431.16 13764.06,17487.03 13763.46,17491.11"/>
    </edge>
    <edge id="28675510#4" from="258346770" to="cluster_1098574052_1098574061_247379905" priority="9" type="highway.primary" shape="13761.00,17496.85 13742.49,17585.55 13739.86,17597.12">
        <lane id="28675510#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="88.75" shape="13761.54,17502.08 13744.05,17585.89 13743.36,17588.95"/>
    </edge>
    <edge id="28675510#7" from="cluster_1098574052_1098574061_247379905" to="294223020" priority="9" type="highway.primary" shape="13735.48,17615.90 13734.79,17618.65 13733.97,17621.99 13729.06,17641.35 13683.63,17827.56 13681.04,17838.14 13673.67,17866.30">
        <lane id="28675510#7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="257.94" shape="13737.03,17616.29 13736.34,17619.04 13735.52,17622.38 13730.61,17641.74 13685.18,17827.94 13682.59,17838.53 13675.22,17866.71"/>
    </edge>
    <edge id="28691861" from="315372838" to="315373118" priority="4" type="highway.residential">
        <lane id="28691861_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="117.57" shape="13914.97,17312.77 14032.47,17308.74"/>
    </edge>
    <edge id="290365598#0" from="258346773" to="258346776" priority="4" type="highway.residential" shape="13912.40,17493.27 13952.85,17492.53 13982.09,17491.99">
        <lane id="290365598#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="55.15" shape="13919.66,17491.54 13952.82,17490.93 13974.80,17490.52"/>
    </edge>
    <edge id="297047308" from="1679948681" to="62426694" priority="6" type="highway.tertiary">
        <lane id="297047308_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="28.52" shape="14173.50,17229.30 14171.37,17200.86"/>
    </edge>
    <edge id="297047309#0" from="3008854750" to="256189978" priority="6" type="highway.tertiary">
        <lane id="297047309#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="91.17" shape="14162.85,17105.39 14154.63,17014.59"/>
    </edge>
    <edge id="297047310#3" from="258347996" to="256190139" priority="6" type="highway.tertiary">
        <lane id="297047310#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="47.31" shape="14196.76,17454.56 14190.82,17407.62"/>
    </edge>
    <edge id="297047310#4" from="256190139" to="280120513" priority="6" type="highway.tertiary" shape="14191.82,17402.74 14188.94,17376.46 14184.47,17335.59">
        <lane id="297047310#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="55.16" shape="14189.63,17397.46 14187.35,17376.63 14183.63,17342.63"/>
    </edge>
    <edge id="323416262" from="3588475451" to="3302156369" priority="4" type="highway.residential" shape="14523.37,17259.48 14521.65,17250.16 14520.10,17241.74 14519.07,17236.13 14506.15,17166.00">
        <lane id="323416262_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="87.54" shape="14520.43,17252.38 14520.08,17250.45 14518.53,17242.03 14517.50,17236.42 14504.58,17166.29"/>
    </edge>
    <edge id="323450710#0" from="3302422976" to="3302422984" priority="4" type="highway.residential" shape="14312.27,17309.06 14310.47,17297.73 14296.05,17207.33">
        <lane id="323450710#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="95.59" shape="14309.53,17301.98 14308.89,17297.98 14294.47,17207.58"/>
    </edge>
    <edge id="42925825#0" from="26110729" to="247379910" priority="6" type="highway.tertiary" shape="14266.03,18073.90 14266.71,18081.13 14287.34,18275.83 14293.53,18337.23">
        <lane id="42925825#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="254.17" shape="14268.65,18084.28 14288.93,18275.67 14295.12,18337.07"/>
    </edge>
    <edge id="4936412" from="32319828" to="256490868" priority="9" type="highway.primary">
        <lane id="4936412_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="34.03" shape="13830.34,16829.19 13834.26,16795.39"/>
    </edge>
    <edge id="60909001" from="762399659" to="252046469" priority="3" type="highway.living_street" shape="13612.57,17398.43 13614.97,17373.38 13615.69,17363.84 13667.70,17348.43">
        <lane id="60909001_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="2.78" length="88.27" shape="13610.98,17398.28 13613.38,17373.24 13614.18,17362.62 13664.48,17347.71"/>
    </edge>
    <edge id="8716807#0" from="252017285" to="252016274" priority="5" type="highway.unclassified" shape="13791.17,17242.08 13796.66,17241.26 13903.95,17224.77">
        <lane id="8716807#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="100.27" shape="13798.86,17239.30 13897.96,17224.07"/>
    </edge>
    <edge id="8716807#1" from="252016274" to="247380551" priority="5" type="highway.unclassified" shape="13903.95,17224.77 13923.92,17222.38 13961.79,17217.84 13997.90,17213.20 14018.17,17210.70 14025.02,17209.85">
        <lane id="8716807#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="110.75" shape="13909.24,17222.53 13923.73,17220.79 13961.59,17216.25 13997.70,17211.61 14017.97,17209.11 14019.16,17208.96"/>
    </edge>
    <edge id="8716807#5" from="247380551" to="256190118" priority="5" type="highway.unclassified">
        <lane id="8716807#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="65.54" shape="14030.40,17207.65 14095.55,17200.50"/>
    </edge>
    <edge id="8716807#6" from="256190118" to="62426694" priority="5" type="highway.unclassified">
        <lane id="8716807#6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="58.51" shape="14106.82,17199.24 14164.96,17192.67"/>
    </edge>
    <edge id="8716827#0" from="32319828" to="252016280" priority="4" type="highway.residential" spreadType="center" shape="13831.28,16834.98 13836.34,16837.04 13908.92,16841.98 13948.44,16844.42">
        <lane id="8716827#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="109.12" shape="13837.66,16837.13 13908.92,16841.98 13946.55,16844.30"/>
    </edge>

    <tlLogic id="247379907" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrGGGggrrrrGGGgg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrryyyggrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrGGrrrrrrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrrrrryyrrrrrrryy"/>
        <phase duration="33" state="GGggrrrrrGGggrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyggrrrrryyggrrrrr"/>
        <phase duration="6"  state="rrGGrrrrrrrGGrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyrrrrrrryyrrrrr"/>
    </tlLogic>
    <tlLogic id="252017285" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrGGggrrrrGGgg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="33" state="GGggrrrrGGggrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="256201389" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGgGgg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryygygg"/>
        <phase duration="6"  state="rrrrrGrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrrryryy"/>
        <phase duration="37" state="GGgGrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="26110729" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrGGGggrrrrGGGgg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrryyyggrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrGGrrrrrrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrrrrryyrrrrrrryy"/>
        <phase duration="33" state="GGggrrrrrGGggrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyggrrrrryyggrrrrr"/>
        <phase duration="6"  state="rrGGrrrrrrrGGrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyrrrrrrryyrrrrr"/>
    </tlLogic>
    <tlLogic id="280120513" type="static" programID="0" offset="0">
        <phase duration="38" state="GggrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yggrrryyg"/>
        <phase duration="6"  state="rGGrrrrrG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="ryyrrrrry"/>
        <phase duration="37" state="rrrGGgGrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrryyyyrr"/>
    </tlLogic>
    <tlLogic id="32319828" type="static" programID="0" offset="0">
        <phase duration="78" state="GGggGGgg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyggyygg"/>
        <phase duration="6"  state="rrGGrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyrryy"/>
    </tlLogic>
    <tlLogic id="62426694" type="static" programID="0" offset="0">
        <phase duration="38" state="GGgGggrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yygyggrrr"/>
        <phase duration="6"  state="rrGrGGrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryryyrrr"/>
        <phase duration="37" state="GrrrrrGGg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yrrrrryyy"/>
    </tlLogic>
    <tlLogic id="cluster_1098574052_1098574061_247379905" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrrGGggrrrrGGgg" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrryyggrrrryygg"/>
        <phase duration="6"  state="rrrrrrGGrrrrrrGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrrrryyrrrrrryy"/>
        <phase duration="33" state="GGggrrrrGGggrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyggrrrryyggrrrr"/>
        <phase duration="6"  state="rrGGrrrrrrGGrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rryyrrrrrryyrrrr"/>
    </tlLogic>

    <junction id="1679948677" type="priority" x="14594.60" y="17239.41" incLanes="-194017408#1_0" intLanes=":1679948677_0_0" shape="14594.60,17239.41 14595.46,17242.49 14594.60,17239.41">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1679948681" type="priority" x="14175.40" y="17233.18" incLanes="28675493_0 -297047308_0" intLanes=":1679948681_0_0 :1679948681_5_0 :1679948681_2_0 :1679948681_2_1 :1679948681_6_0" shape="14172.56,17237.44 14182.13,17236.60 14178.29,17228.95 14171.91,17229.42">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="01100" foes="01100" cont="1"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00001" foes="00001" cont="1"/>
    </junction>
    <junction id="2340562483" type="priority" x="14649.33" y="17221.64" incLanes="25168493_0 194017408#0_0" intLanes=":2340562483_0_0 :2340562483_1_0 :2340562483_2_0 :2340562483_3_0" shape="14646.40,17226.07 14652.79,17225.67 14644.27,17220.04">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="247379907" type="traffic_light" x="14057.43" y="18072.20" incLanes="22917421#3_0 186623965#15_0 186623965#15_1 -22917421#14_0 -186623965#18_0 -186623965#18_1" intLanes=":247379907_0_0 :247379907_1_0 :247379907_18_0 :247379907_19_0 :247379907_4_0 :247379907_5_0 :247379907_5_1 :247379907_20_0 :247379907_21_0 :247379907_9_0 :247379907_10_0 :247379907_22_0 :247379907_23_0 :247379907_13_0 :247379907_14_0 :247379907_14_1 :247379907_24_0 :247379907_25_0" shape="14063.65,18085.56 14068.72,18081.66 14070.29,18078.43 14070.12,18065.63 14051.72,18058.78 14046.60,18062.66 14044.75,18066.14 14045.10,18078.94">
        <request index="0"  response="000000000001100000" foes="000000000001100000" cont="0"/>
        <request index="1"  response="011110000011100000" foes="011111100011100000" cont="0"/>
        <request index="2"  response="011100010011100000" foes="011100010111100000" cont="1"/>
        <request index="3"  response="010000010000010000" foes="010000010000010000" cont="1"/>
        <request index="4"  response="000000000000000000" foes="010000010000001000" cont="0"/>
        <request index="5"  response="000000100000000100" foes="110000110000000111" cont="0"/>
        <request index="6"  response="000000100000000100" foes="110000110000000111" cont="0"/>
        <request index="7"  response="001110100000000100" foes="001111110000000110" cont="1"/>
        <request index="8"  response="001100000000000100" foes="001100000000000100" cont="1"/>
        <request index="9"  response="001100000000000000" foes="001100000000000000" cont="0"/>
        <request index="10" response="011100000011110000" foes="011100000011111100" cont="0"/>
        <request index="11" response="011100000011100010" foes="111100000011100010" cont="1"/>
        <request index="12" response="000010000010000010" foes="000010000010000010" cont="1"/>
        <request index="13" response="000000000000000000" foes="000001000010000010" cont="0"/>
        <request index="14" response="000000100000000100" foes="000000111110000110" cont="0"/>
        <request index="15" response="000000100000000100" foes="000000111110000110" cont="0"/>
        <request index="16" response="000000100001110100" foes="000000110001111110" cont="1"/>
        <request index="17" response="000000100001100000" foes="000000100001100000" cont="1"/>
    </junction>
    <junction id="247379910" type="priority" x="14293.53" y="18337.23" incLanes="42925825#0_0" intLanes=":247379910_0_0" shape="14293.53,18337.23 14296.71,18336.91 14293.53,18337.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="247380547" type="right_before_left" x="14044.81" y="17402.32" incLanes="22959550#1_0 22959552#5_0" intLanes=":247380547_0_0 :247380547_1_0" shape="14050.37,17403.74 14050.26,17400.54 14045.87,17396.44 14042.69,17396.74 14039.06,17400.72 14039.05,17403.92">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="247380550" type="right_before_left" x="13965.41" y="16962.63" incLanes="-132042183_0" intLanes=":247380550_0_0 :247380550_1_0" shape="13965.58,16968.03 13968.61,16966.98 13960.41,16962.00 13963.82,16967.41">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="247380551" type="priority" x="14025.02" y="17209.85" incLanes="-8716807#5_0 22959552#2_0 8716807#1_0" intLanes=":247380551_0_0 :247380551_1_0 :247380551_9_0 :247380551_3_0 :247380551_4_0 :247380551_5_0 :247380551_6_0 :247380551_10_0 :247380551_11_0" shape="14024.20,17217.20 14027.39,17216.86 14030.92,17212.42 14030.23,17206.06 14025.46,17202.44 14022.30,17202.94 14018.96,17207.38 14019.75,17213.73">
        <request index="0" response="000000000" foes="010010000" cont="0"/>
        <request index="1" response="000000000" foes="110110000" cont="0"/>
        <request index="2" response="001001000" foes="001001000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000011" foes="011000011" cont="0"/>
        <request index="5" response="011000010" foes="111000010" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000011" foes="000110011" cont="1"/>
        <request index="8" response="000100010" foes="000100010" cont="1"/>
    </junction>
    <junction id="252015689" type="priority" x="13684.35" y="17442.41" incLanes="23283580#0_0" intLanes=":252015689_0_0" shape="13684.35,17442.41 13687.48,17443.09 13684.35,17442.41">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="252016108" type="dead_end" x="13738.75" y="16989.03" incLanes="23283436_0" intLanes="" shape="13738.52,16990.61 13738.98,16987.45"/>
    <junction id="252016270" type="priority" x="13890.89" y="17135.31" incLanes="23283470#3_0" intLanes=":252016270_0_0 :252016270_1_0 :252016270_2_0" shape="13890.11,17141.03 13893.27,17140.56 13896.59,17136.20 13896.19,17133.03 13890.94,17129.34 13887.85,17130.17 13884.98,17134.43 13885.38,17137.60">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="252016271" type="priority" x="13798.52" y="17146.27" incLanes="23283469_0 133081985#0_0 -133081985#1_0" intLanes=":252016271_0_0 :252016271_1_0 :252016271_2_0 :252016271_6_0 :252016271_4_0 :252016271_7_0" shape="13805.56,17147.47 13805.39,17144.27 13802.18,17140.99 13795.81,17140.44 13794.97,17150.72 13801.35,17151.21">
        <request index="0" response="000100" foes="100100" cont="0"/>
        <request index="1" response="010100" foes="011100" cont="0"/>
        <request index="2" response="000000" foes="100011" cont="0"/>
        <request index="3" response="010010" foes="010010" cont="1"/>
        <request index="4" response="000000" foes="001010" cont="0"/>
        <request index="5" response="000101" foes="000101" cont="1"/>
    </junction>
    <junction id="252016273" type="right_before_left" x="13915.61" y="17389.67" incLanes="22959550#3_0 23840712#4_0" intLanes=":252016273_0_0 :252016273_1_0 :252016273_2_0 :252016273_3_0 :252016273_4_0 :252016273_5_0" shape="13922.73,17392.14 13923.11,17388.96 13916.92,17383.75 13913.72,17383.91 13908.68,17387.42 13908.39,17390.61 13912.25,17395.49 13918.65,17395.66">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="011000" foes="011000" cont="0"/>
        <request index="2" response="010000" foes="010000" cont="0"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000110" cont="0"/>
        <request index="5" response="000001" foes="000001" cont="0"/>
    </junction>
    <junction id="252016274" type="priority" x="13903.95" y="17224.77" incLanes="23283470#2_0 -8716807#4_0 8716807#0_0" intLanes=":252016274_0_0 :252016274_1_0 :252016274_2_0 :252016274_3_0 :252016274_9_0 :252016274_10_0 :252016274_6_0 :252016274_7_0 :252016274_11_0" shape="13903.00,17232.19 13906.19,17231.91 13909.81,17227.29 13909.05,17220.94 13904.50,17217.43 13901.33,17217.89 13897.72,17222.49 13898.69,17228.82">
        <request index="0" response="000001000" foes="100001000" cont="0"/>
        <request index="1" response="011011000" foes="011011000" cont="0"/>
        <request index="2" response="010011000" foes="010111000" cont="0"/>
        <request index="3" response="000000000" foes="100000111" cont="0"/>
        <request index="4" response="011000000" foes="011000110" cont="1"/>
        <request index="5" response="010000100" foes="010000100" cont="1"/>
        <request index="6" response="000000000" foes="000010010" cont="0"/>
        <request index="7" response="000000000" foes="000110110" cont="0"/>
        <request index="8" response="000001001" foes="000001001" cont="1"/>
    </junction>
    <junction id="252016275" type="priority" x="13837.68" y="17056.65" incLanes="24610382_0" intLanes=":252016275_0_0" shape="13837.68,17056.65 13839.67,17059.15 13837.68,17056.65">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="252016277" type="right_before_left" x="13864.09" y="17035.65" incLanes="23283470#5_0 -24610382_0" intLanes=":252016277_0_0 :252016277_1_0 :252016277_2_0 :252016277_3_0" shape="13864.67,17043.97 13867.76,17043.14 13869.11,17033.86 13867.18,17031.31 13856.52,17037.58 13860.50,17042.59">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="252016278" type="right_before_left" x="13936.92" y="16980.58" incLanes="132042183_0 23283472#0_0 24694889_0" intLanes=":252016278_0_0 :252016278_1_0 :252016278_2_0 :252016278_3_0 :252016278_4_0 :252016278_5_0" shape="13944.91,16979.33 13941.50,16973.91 13936.22,16972.52 13930.58,16975.55 13930.38,16983.52 13932.31,16986.07">
        <request index="0" response="110000" foes="111000" cont="0"/>
        <request index="1" response="100100" foes="100100" cont="0"/>
        <request index="2" response="000000" foes="100010" cont="0"/>
        <request index="3" response="010001" foes="010001" cont="0"/>
        <request index="4" response="000000" foes="001001" cont="0"/>
        <request index="5" response="000100" foes="000111" cont="0"/>
    </junction>
    <junction id="252016280" type="priority" x="13948.44" y="16844.42" incLanes="8716827#0_0" intLanes=":252016280_0_0" shape="13946.65,16842.71 13946.45,16845.90 13949.56,16846.63">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="252016281" type="priority" x="13825.06" y="16882.40" incLanes="23283473_0 23686088#0_0 -23686088#1_0" intLanes=":252016281_0_0 :252016281_1_0 :252016281_2_0 :252016281_6_0 :252016281_4_0 :252016281_7_0" shape="13831.94,16885.19 13832.47,16882.03 13828.95,16877.38 13822.60,16876.54 13821.12,16887.61 13827.46,16888.48">
        <request index="0" response="000100" foes="100100" cont="0"/>
        <request index="1" response="010100" foes="011100" cont="0"/>
        <request index="2" response="000000" foes="100011" cont="0"/>
        <request index="3" response="010010" foes="010010" cont="1"/>
        <request index="4" response="000000" foes="001010" cont="0"/>
        <request index="5" response="000101" foes="000101" cont="1"/>
    </junction>
    <junction id="252016282" type="right_before_left" x="13935.05" y="16901.31" incLanes="23283474_0 -23283472#2_0" intLanes=":252016282_0_0 :252016282_1_0 :252016282_2_0 :252016282_3_0" shape="13937.87,16896.32 13934.75,16895.58 13928.14,16898.50 13927.59,16901.65 13930.65,16906.23 13936.89,16907.65">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="252017285" type="traffic_light" x="13791.17" y="17242.08" incLanes="-8716807#0_0 133081985#1_0 -23283579#0_0 -28675510#0_0" intLanes=":252017285_0_0 :252017285_1_0 :252017285_16_0 :252017285_17_0 :252017285_4_0 :252017285_5_0 :252017285_18_0 :252017285_19_0 :252017285_8_0 :252017285_9_0 :252017285_20_0 :252017285_21_0 :252017285_12_0 :252017285_13_0 :252017285_22_0 :252017285_23_0" shape="13799.57,17244.05 13798.62,17237.72 13794.97,17234.33 13788.59,17233.84 13784.26,17238.07 13783.54,17244.43 13787.17,17248.87 13793.53,17249.60">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110001101100000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000010000000100" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011010000000100" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000010000000100" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000010000110100" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="252017289" type="priority" x="13700.25" y="17352.03" incLanes="23286179#0_0 -23283580#1_0" intLanes=":252017289_0_0 :252017289_1_0 :252017289_2_0 :252017289_3_0" shape="13702.59,17347.02 13699.42,17346.57 13693.63,17349.69 13693.27,17352.87 13696.83,17357.02 13703.22,17357.30">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="0010" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="252041405" type="right_before_left" x="14010.68" y="17120.11" incLanes="22959552#1_0 23285888#0_0" intLanes=":252041405_0_0 :252041405_1_0" shape="14009.96,17125.71 14013.12,17125.21 14011.04,17114.27 14007.91,17114.96 14004.90,17119.23 14005.30,17122.40">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="252046468" type="priority" x="13717.25" y="17233.68" incLanes="23283579#0_0 -23283579#1_0" intLanes=":252046468_0_0 :252046468_1_0 :252046468_6_0 :252046468_3_0 :252046468_7_0 :252046468_8_0" shape="13722.24,17237.47 13722.97,17231.11 13712.07,17229.87 13711.35,17236.23 13714.65,17240.51 13717.82,17240.97">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="1"/>
        <request index="5" response="000010" foes="000010" cont="1"/>
    </junction>
    <junction id="252046469" type="priority" x="13667.70" y="17348.43" incLanes="23286179#1_0 60909001_0" intLanes=":252046469_0_0 :252046469_1_0 :252046469_2_0 :252046469_3_0" shape="13674.51,17350.79 13674.86,17347.61 13670.02,17343.33 13666.85,17342.90 13664.03,17346.18 13665.84,17352.32">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="0010" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="256189976" type="priority" x="13995.09" y="17054.48" incLanes="22959552#0_0" intLanes=":256189976_0_0" shape="13993.56,17054.97 13996.67,17054.18 13996.59,17053.92 13993.53,17054.85">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="256189977" type="dead_end" x="14085.91" y="17031.54" incLanes="" intLanes="" shape="14084.32,17031.68 14087.50,17031.40"/>
    <junction id="256189978" type="priority" x="14156.22" y="17014.45" incLanes="297047309#0_0" intLanes=":256189978_0_0" shape="14156.22,17014.45 14153.03,17014.74 14156.22,17014.45">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="256190118" type="priority" x="14101.37" y="17201.47" incLanes="23647126_0 -8716807#6_0 23647118_0 8716807#5_0" intLanes=":256190118_0_0 :256190118_1_0 :256190118_2_0 :256190118_8_0 :256190118_4_0 :256190118_5_0 :256190118_6_0 :256190118_9_0" shape="14100.39,17208.82 14103.58,17208.55 14107.36,17204.01 14106.64,17197.65 14102.31,17194.12 14099.12,17194.41 14095.38,17198.91 14096.07,17205.27">
        <request index="0" response="00000100" foes="10100100" cont="0"/>
        <request index="1" response="01010100" foes="01011100" cont="0"/>
        <request index="2" response="00000000" foes="10100011" cont="0"/>
        <request index="3" response="01010010" foes="01010010" cont="1"/>
        <request index="4" response="01000000" foes="01001010" cont="0"/>
        <request index="5" response="01000101" foes="11000101" cont="0"/>
        <request index="6" response="00000000" foes="00111010" cont="0"/>
        <request index="7" response="00100101" foes="00100101" cont="1"/>
    </junction>
    <junction id="256190139" type="priority" x="14191.82" y="17402.74" incLanes="297047310#3_0 -297047307_0" intLanes=":256190139_0_0 :256190139_1_0 :256190139_6_0 :256190139_3_0 :256190139_7_0 :256190139_8_0" shape="14189.24,17407.82 14195.59,17407.02 14194.40,17396.94 14188.04,17397.64 14184.91,17401.12 14184.90,17404.32">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="1"/>
        <request index="5" response="000010" foes="000010" cont="1"/>
    </junction>
    <junction id="256190156" type="priority" x="14118.44" y="17402.56" incLanes="22959550#0_0" intLanes=":256190156_0_0 :256190156_1_0" shape="14123.57,17404.17 14123.58,17400.97 14119.58,17397.02 14116.39,17397.29 14113.03,17400.92 14113.01,17404.12">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="256201389" type="traffic_light" x="14498.06" y="17266.64" incLanes="-24487264_0 -225249129#0_0 23648008#2_0" intLanes=":256201389_0_0 :256201389_1_0 :256201389_9_0 :256201389_3_0 :256201389_4_0 :256201389_10_0 :256201389_6_0 :256201389_11_0 :256201389_12_0" shape="14495.79,17274.52 14502.15,17273.75 14505.42,17267.88 14503.67,17261.73 14489.99,17265.20 14491.41,17271.44">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="256490868" type="priority" x="13835.85" y="16795.57" incLanes="4936412_0" intLanes=":256490868_0_0" shape="13835.85,16795.57 13832.67,16795.20 13835.85,16795.57">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="258346770" type="priority" x="13761.00" y="17496.85" incLanes="28675510#1_0 -28675510#5_0" intLanes=":258346770_0_0 :258346770_1_0 :258346770_6_0 :258346770_3_0 :258346770_7_0 :258346770_8_0" shape="13768.42,17498.50 13768.46,17495.30 13765.04,17491.34 13758.71,17490.41 13756.84,17501.10 13763.11,17502.41">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="1"/>
        <request index="5" response="000010" foes="000010" cont="1"/>
    </junction>
    <junction id="258346772" type="priority" x="13919.14" y="17587.35" incLanes="-23840712#0_0" intLanes=":258346772_0_0" shape="13919.14,17587.35 13922.32,17586.96 13919.14,17587.35">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="258346773" type="right_before_left" x="13912.40" y="17493.27" incLanes="23840712#0_0 -290365598#1_0 -23840712#3_0 23840713#2_0" intLanes=":258346773_0_0 :258346773_1_0 :258346773_2_0 :258346773_3_0 :258346773_4_0 :258346773_5_0 :258346773_6_0 :258346773_7_0 :258346773_8_0 :258346773_9_0 :258346773_10_0 :258346773_11_0" shape="13909.31,17500.51 13915.71,17500.41 13919.74,17496.34 13919.63,17489.94 13915.66,17486.01 13909.26,17485.95 13905.10,17491.95 13905.23,17495.15">
        <request index="0"  response="111000000000" foes="111100010000" cont="0"/>
        <request index="1"  response="110011000000" foes="110011110000" cont="0"/>
        <request index="2"  response="100010001000" foes="100010001000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000100" cont="0"/>
        <request index="4"  response="011000000011" foes="011110000011" cont="0"/>
        <request index="5"  response="010001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="000000000000" foes="010000100010" cont="0"/>
        <request index="7"  response="000000011000" foes="110000011110" cont="0"/>
        <request index="8"  response="001000010001" foes="001000010001" cont="0"/>
        <request index="9"  response="000000000000" foes="000100010001" cont="0"/>
        <request index="10" response="000011000000" foes="000011110011" cont="0"/>
        <request index="11" response="000010001000" foes="000010001111" cont="0"/>
    </junction>
    <junction id="258346776" type="right_before_left" x="13982.09" y="17491.99" incLanes="23840888#0_0 -23840888#1_0 290365598#0_0" intLanes=":258346776_0_0 :258346776_1_0 :258346776_2_0 :258346776_3_0 :258346776_4_0 :258346776_5_0 :258346776_6_0 :258346776_7_0 :258346776_8_0" shape="13979.10,17499.25 13985.49,17499.06 13985.01,17484.61 13978.62,17484.85 13974.77,17488.92 13974.89,17495.32">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="258347996" type="priority" x="14199.10" y="17460.28" incLanes="155600123#0_0 -297047310#3_0 23840887#3_0" intLanes=":258347996_0_0 :258347996_6_0 :258347996_2_0 :258347996_7_0 :258347996_4_0 :258347996_5_0" shape="14196.57,17465.89 14202.92,17465.10 14201.52,17453.95 14195.18,17454.76 14191.68,17458.78 14191.72,17461.98">
        <request index="0" response="000000" foes="111000" cont="0"/>
        <request index="1" response="100100" foes="100100" cont="1"/>
        <request index="2" response="000000" foes="100010" cont="0"/>
        <request index="3" response="010001" foes="010001" cont="1"/>
        <request index="4" response="000001" foes="001001" cont="0"/>
        <request index="5" response="000101" foes="000111" cont="0"/>
    </junction>
    <junction id="258347997" type="right_before_left" x="13912.69" y="17464.27" incLanes="-23840712#4_0 23840712#1_0" intLanes=":258347997_0_0 :258347997_1_0 :258347997_2_0 :258347997_3_0 :258347997_4_0 :258347997_5_0" shape="13920.01,17465.76 13919.96,17462.56 13916.12,17458.62 13909.73,17458.36 13909.42,17469.73 13915.82,17469.82">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="0"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="0"/>
        <request index="5" response="000010" foes="000010" cont="0"/>
    </junction>
    <junction id="258347999" type="priority" x="13983.82" y="17552.45" incLanes="-23840888#0_0" intLanes=":258347999_0_0" shape="13983.82,17552.45 13987.02,17552.36 13983.82,17552.45">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="258348002" type="right_before_left" x="13981.00" y="17463.26" incLanes="23840888#1_0 23840887#0_0" intLanes=":258348002_0_0 :258348002_1_0 :258348002_2_0 :258348002_3_0" shape="13977.92,17466.55 13984.32,17466.31 13985.76,17464.79 13985.71,17461.59 13976.32,17461.73 13976.36,17464.93">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="258348232" type="right_before_left" x="14050.68" y="17462.21" incLanes="-23840935_0 23840887#2_0" intLanes=":258348232_0_0 :258348232_1_0 :258348232_2_0 :258348232_3_0" shape="14048.04,17466.19 14054.37,17465.24 14055.65,17463.74 14055.60,17460.54 14046.14,17460.68 14046.19,17463.88">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="258348233" type="priority" x="14063.80" y="17549.67" incLanes="23840935_0" intLanes=":258348233_0_0" shape="14063.80,17549.67 14066.96,17549.20 14063.80,17549.67">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="258348534" type="priority" x="13829.45" y="17599.66" incLanes="23840972_0" intLanes=":258348534_0_0" shape="13829.45,17599.66 13832.65,17599.81 13829.45,17599.66">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="258348535" type="priority" x="13840.67" y="17429.30" incLanes="23840971_0" intLanes=":258348535_0_0" shape="13840.67,17429.30 13837.47,17429.17 13840.67,17429.30">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="258585973" type="priority" x="14433.20" y="18069.42" incLanes="-186623965#14_0 -186623965#14_1" intLanes=":258585973_0_0" shape="14433.20,18069.42 14432.96,18063.02 14433.20,18069.42">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26110729" type="traffic_light" x="14266.03" y="18073.90" incLanes="-42925825#2_0 186623965#9_0 186623965#9_1 -297047310#2_0 -186623965#16_0 -186623965#16_1" intLanes=":26110729_0_0 :26110729_1_0 :26110729_18_0 :26110729_19_0 :26110729_4_0 :26110729_5_0 :26110729_5_1 :26110729_20_0 :26110729_21_0 :26110729_9_0 :26110729_10_0 :26110729_22_0 :26110729_23_0 :26110729_13_0 :26110729_14_0 :26110729_14_1 :26110729_24_0 :26110729_25_0" shape="14263.87,18084.73 14270.25,18084.13 14273.83,18079.99 14273.32,18067.20 14268.42,18062.95 14262.04,18063.46 14258.31,18067.40 14258.15,18080.20">
        <request index="0"  response="000000000001100000" foes="000000000001100000" cont="0"/>
        <request index="1"  response="011110000011100000" foes="011111100011100000" cont="0"/>
        <request index="2"  response="011100010011100000" foes="011100010111100000" cont="1"/>
        <request index="3"  response="010000010000010000" foes="010000010000010000" cont="1"/>
        <request index="4"  response="000000000000000000" foes="010000010000001000" cont="0"/>
        <request index="5"  response="000000100000000100" foes="110000110000000111" cont="0"/>
        <request index="6"  response="000000100000000100" foes="110000110000000111" cont="0"/>
        <request index="7"  response="001110100000000100" foes="001111110000000110" cont="1"/>
        <request index="8"  response="001100000000000100" foes="001100000000000100" cont="1"/>
        <request index="9"  response="001100000000000000" foes="001100000000000000" cont="0"/>
        <request index="10" response="011100000011110000" foes="011100000011111100" cont="0"/>
        <request index="11" response="011100000011100010" foes="111100000011100010" cont="1"/>
        <request index="12" response="000010000010000010" foes="000010000010000010" cont="1"/>
        <request index="13" response="000000000000000000" foes="000001000010000010" cont="0"/>
        <request index="14" response="000000100000000100" foes="000000111110000110" cont="0"/>
        <request index="15" response="000000100000000100" foes="000000111110000110" cont="0"/>
        <request index="16" response="000000100001110100" foes="000000110001111110" cont="1"/>
        <request index="17" response="000000100001100000" foes="000000100001100000" cont="1"/>
    </junction>
    <junction id="266570009" type="priority" x="13901.87" y="18087.55" incLanes="186623965#17_0 186623965#17_1" intLanes=":266570009_0_0" shape="13901.87,18087.55 13903.14,18093.82 13901.87,18087.55">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="266574870" type="priority" x="14519.03" y="17439.27" incLanes="24487264_0" intLanes=":266574870_0_0" shape="14519.03,17439.27 14522.21,17438.88 14519.03,17439.27">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26715772" type="dead_end" x="13733.34" y="16897.00" incLanes="" intLanes="" shape="13733.04,16898.57 13733.64,16895.43"/>
    <junction id="26716586" type="priority" x="13821.79" y="16906.36" incLanes="23686088#1_0 160807420_0 -133081987#2_0" intLanes=":26716586_0_0 :26716586_5_0 :26716586_2_0 :26716586_3_0 :26716586_6_0" shape="13825.23,16904.84 13818.89,16903.98 13814.84,16908.64 13816.48,16911.38 13817.93,16912.32 13824.29,16913.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="01100" foes="01100" cont="1"/>
        <request index="2" response="01000" foes="01010" cont="0"/>
        <request index="3" response="00000" foes="00110" cont="0"/>
        <request index="4" response="00001" foes="00001" cont="1"/>
    </junction>
    <junction id="26718384" type="priority" x="13775.78" y="17075.35" incLanes="24675285_0" intLanes=":26718384_0_0" shape="13774.97,17076.85 13777.37,17074.72 13775.43,17073.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="268061678" type="priority" x="14124.74" y="18160.01" incLanes="-22917421#4_0" intLanes=":268061678_0_0" shape="14124.74,18160.01 14127.28,18158.06 14124.74,18160.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="268197981" type="dead_end" x="13712.51" y="17066.34" incLanes="" intLanes="" shape="13712.28,17067.92 13712.74,17064.76"/>
    <junction id="274331914" type="priority" x="14287.03" y="17397.19" incLanes="25166682#0_0" intLanes=":274331914_0_0" shape="14287.03,17397.19 14290.20,17396.78 14287.03,17397.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="274333875" type="priority" x="14276.68" y="17316.48" incLanes="-25166682#0_0 -23648008#1_0 23648008#0_0" intLanes=":274333875_0_0 :274333875_1_0 :274333875_2_0 :274333875_3_0 :274333875_4_0 :274333875_9_0 :274333875_6_0 :274333875_10_0 :274333875_11_0" shape="14274.45,17324.28 14280.80,17323.47 14284.15,17318.19 14282.84,17311.93 14268.73,17314.86 14270.03,17321.13">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="274353299" type="priority" x="14657.34" y="17350.63" incLanes="-25168493_0" intLanes=":274353299_0_0" shape="14657.34,17350.63 14660.53,17350.43 14657.34,17350.63">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="280120513" type="traffic_light" x="14184.47" y="17335.59" incLanes="297047310#4_0 -23648008#0_0 -28675493_0 -28675493_1" intLanes=":280120513_0_0 :280120513_9_0 :280120513_10_0 :280120513_3_0 :280120513_4_0 :280120513_11_0 :280120513_6_0 :280120513_7_0 :280120513_12_0" shape="14182.04,17342.81 14188.40,17342.11 14195.71,17336.53 14194.41,17330.26 14190.14,17327.09 14180.58,17327.94">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="294223020" type="priority" x="13673.67" y="17866.30" incLanes="28675510#7_0" intLanes=":294223020_0_0" shape="13673.67,17866.30 13676.77,17867.11 13673.67,17866.30">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3008854750" type="priority" x="14164.80" y="17109.23" incLanes="28675494#0_0 -297047309#0_0" intLanes=":3008854750_0_0 :3008854750_5_0 :3008854750_2_0 :3008854750_2_1 :3008854750_6_0" shape="14161.97,17113.50 14171.53,17112.64 14167.63,17104.96 14161.25,17105.53">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="01100" foes="01100" cont="1"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00001" foes="00001" cont="1"/>
    </junction>
    <junction id="315372838" type="right_before_left" x="13911.88" y="17314.48" incLanes="23283470#0_0 -28691861_0" intLanes=":315372838_0_0 :315372838_1_0 :315372838_2_0 :315372838_3_0" shape="13910.52,17319.28 13913.71,17319.12 13915.14,17317.57 13914.92,17311.17 13913.07,17309.74 13909.88,17310.02">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="315373118" type="right_before_left" x="14035.86" y="17310.22" incLanes="22959552#4_0 28691861_0" intLanes=":315373118_0_0 :315373118_1_0 :315373118_2_0 :315373118_3_0" shape="14034.73,17314.96 14037.92,17314.64 14036.93,17305.25 14033.75,17305.59 14032.41,17307.14 14032.63,17313.53">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="32319828" type="traffic_light" x="13831.28" y="16834.98" incLanes="-4936412_0 -23686088#0_0" intLanes=":32319828_0_0 :32319828_1_0 :32319828_8_0 :32319828_9_0 :32319828_4_0 :32319828_5_0 :32319828_10_0 :32319828_11_0" shape="13837.04,16838.69 13838.28,16835.57 13835.11,16829.74 13828.75,16829.01 13825.44,16831.31 13824.19,16834.32 13827.38,16840.07 13833.73,16840.90">
        <request index="0" response="00000000" foes="01000000" cont="0"/>
        <request index="1" response="00000000" foes="11000000" cont="0"/>
        <request index="2" response="00110000" foes="00110000" cont="1"/>
        <request index="3" response="00100000" foes="00100000" cont="1"/>
        <request index="4" response="00000000" foes="00000100" cont="0"/>
        <request index="5" response="00000000" foes="00001100" cont="0"/>
        <request index="6" response="00000011" foes="00000011" cont="1"/>
        <request index="7" response="00000010" foes="00000010" cont="1"/>
    </junction>
    <junction id="32319829" type="dead_end" x="13734.18" y="16813.85" incLanes="155723703#0_0" intLanes="" shape="13733.85,16815.42 13734.51,16812.28"/>
    <junction id="3302156369" type="priority" x="14506.15" y="17166.00" incLanes="323416262_0" intLanes=":3302156369_0_0" shape="14506.15,17166.00 14503.00,17166.58 14506.15,17166.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3302422976" type="priority" x="14312.27" y="17309.06" incLanes="-23648008#3_0 -323450710#0_0 23648008#1_0" intLanes=":3302422976_0_0 :3302422976_9_0 :3302422976_10_0 :3302422976_3_0 :3302422976_4_0 :3302422976_5_0 :3302422976_6_0 :3302422976_7_0 :3302422976_11_0" shape="14320.22,17310.53 14318.79,17304.29 14314.27,17301.23 14307.95,17302.23 14304.72,17307.37 14306.02,17313.63">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="3302422984" type="priority" x="14296.05" y="17207.33" incLanes="323450710#0_0" intLanes=":3302422984_0_0" shape="14296.05,17207.33 14292.89,17207.83 14296.05,17207.33">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3329935579" type="priority" x="13565.01" y="17528.89" incLanes="22959475#0_0" intLanes=":3329935579_0_0" shape="13565.01,17528.89 13565.42,17532.06 13565.01,17528.89">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3588475451" type="priority" x="14523.37" y="17259.48" incLanes="-225249129#1_0 -353069169#0_0 225249129#0_0" intLanes=":3588475451_0_0 :3588475451_9_0 :3588475451_10_0 :3588475451_3_0 :3588475451_4_0 :3588475451_5_0 :3588475451_6_0 :3588475451_7_0 :3588475451_11_0" shape="14531.47,17260.51 14529.73,17254.36 14525.15,17251.51 14518.86,17252.67 14515.85,17258.28 14517.59,17264.44">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="476189" type="priority" x="13810.68" y="16999.70" incLanes="133081987#0_0 -309744810#1_0" intLanes=":476189_0_0 :476189_6_0 :476189_7_0 :476189_3_0 :476189_4_0 :476189_8_0" shape="13814.53,16994.75 13808.18,16993.95 13804.03,16997.10 13803.56,17000.26 13807.11,17004.54 13813.49,17005.02">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="011000" foes="011000" cont="1"/>
        <request index="2" response="010000" foes="010000" cont="1"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000110" cont="0"/>
        <request index="5" response="000001" foes="000001" cont="1"/>
    </junction>
    <junction id="62426694" type="traffic_light" x="14172.42" y="17193.44" incLanes="297047308_0 -28675494#1_0 -28675494#1_1 8716807#6_0" intLanes=":62426694_0_0 :62426694_1_0 :62426694_9_0 :62426694_3_0 :62426694_10_0 :62426694_11_0 :62426694_6_0 :62426694_7_0 :62426694_12_0" shape="14169.78,17200.98 14176.16,17200.50 14178.15,17185.76 14168.59,17186.63 14164.78,17191.08 14165.50,17197.44">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="652791048" type="priority" x="14588.95" y="17240.93" incLanes="225249129#1_0" intLanes=":652791048_0_0" shape="14588.95,17240.93 14588.08,17237.85 14588.95,17240.93">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="762399659" type="priority" x="13612.57" y="17398.43" incLanes="23286180_0" intLanes=":762399659_0_0" shape="13612.57,17398.43 13615.76,17398.74 13612.57,17398.43">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="796761043" type="priority" x="13775.80" y="17376.72" incLanes="22959550#4_0 28675510#0_0 -28675510#3_0" intLanes=":796761043_0_0 :796761043_1_0 :796761043_2_0 :796761043_6_0 :796761043_4_0 :796761043_7_0" shape="13782.76,17379.02 13783.09,17375.84 13779.61,17371.54 13773.25,17370.81 13771.98,17381.81 13778.34,17382.56">
        <request index="0" response="000100" foes="100100" cont="0"/>
        <request index="1" response="010100" foes="011100" cont="0"/>
        <request index="2" response="000000" foes="100011" cont="0"/>
        <request index="3" response="010010" foes="010010" cont="1"/>
        <request index="4" response="000000" foes="001010" cont="0"/>
        <request index="5" response="000101" foes="000101" cont="1"/>
    </junction>
    <junction id="cluster_1098574052_1098574061_247379905" type="traffic_light" x="13743.75" y="17609.43" incLanes="22917421#5_0 28675510#4_0 -22959475#4_0 -28675510#11_0" intLanes=":cluster_1098574052_1098574061_247379905_0_0 :cluster_1098574052_1098574061_247379905_1_0 :cluster_1098574052_1098574061_247379905_16_0 :cluster_1098574052_1098574061_247379905_17_0 :cluster_1098574052_1098574061_247379905_4_0 :cluster_1098574052_1098574061_247379905_5_0 :cluster_1098574052_1098574061_247379905_18_0 :cluster_1098574052_1098574061_247379905_19_0 :cluster_1098574052_1098574061_247379905_8_0 :cluster_1098574052_1098574061_247379905_9_0 :cluster_1098574052_1098574061_247379905_20_0 :cluster_1098574052_1098574061_247379905_21_0 :cluster_1098574052_1098574061_247379905_12_0 :cluster_1098574052_1098574061_247379905_13_0 :cluster_1098574052_1098574061_247379905_22_0 :cluster_1098574052_1098574061_247379905_23_0" shape="13753.43,17617.29 13758.39,17613.23 13744.92,17589.30 13738.68,17587.88 13734.58,17589.40 13730.95,17594.68 13732.38,17615.12 13738.58,17616.68">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110001101100000" foes="0110001111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000010000000100" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011010000000100" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100011" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000010000000100" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000010000110100" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="cluster_252046467_252046470" type="priority" x="13679.20" y="17228.67" incLanes="23283579#1_0 23283435#1_0 23286179#2_0" intLanes=":cluster_252046467_252046470_3_0 :cluster_252046467_252046470_1_0 :cluster_252046467_252046470_2_0" shape="13689.26,17233.72 13689.99,17227.36 13676.55,17221.81 13673.37,17221.43 13681.57,17236.79 13684.74,17237.23">
        <request index="0" response="110" foes="110" cont="1"/>
        <request index="1" response="100" foes="101" cont="0"/>
        <request index="2" response="000" foes="011" cont="0"/>
    </junction>
    <junction id="cluster_258346775_2665408833" type="right_before_left" x="13836.14" y="17496.26" incLanes="-23840971_0 23840713#0_0 -23840972_0" intLanes=":cluster_258346775_2665408833_0_0 :cluster_258346775_2665408833_1_0 :cluster_258346775_2665408833_2_0 :cluster_258346775_2665408833_3_0 :cluster_258346775_2665408833_4_0 :cluster_258346775_2665408833_5_0 :cluster_258346775_2665408833_6_0 :cluster_258346775_2665408833_7_0 :cluster_258346775_2665408833_8_0" shape="13845.34,17497.50 13845.21,17494.30 13841.38,17490.46 13834.98,17490.20 13827.03,17494.79 13827.06,17497.99 13830.87,17501.95 13837.26,17502.26">
        <request index="0" response="000000000" foes="010010000" cont="0"/>
        <request index="1" response="000000000" foes="110110000" cont="0"/>
        <request index="2" response="001001000" foes="001001000" cont="0"/>
        <request index="3" response="000000000" foes="001000100" cont="0"/>
        <request index="4" response="000000011" foes="011000011" cont="0"/>
        <request index="5" response="000000010" foes="111000010" cont="0"/>
        <request index="6" response="000111000" foes="000111100" cont="0"/>
        <request index="7" response="000110011" foes="000110011" cont="0"/>
        <request index="8" response="000100010" foes="000100010" cont="0"/>
    </junction>
    <junction id="cluster_26718385_738066527_738066531_738066575" type="priority" x="13794.50" y="17102.27" incLanes="133081987#3_0 23656410#0_0 -133081985#0_0" intLanes=":cluster_26718385_738066527_738066531_738066575_0_0 :cluster_26718385_738066527_738066531_738066575_9_0 :cluster_26718385_738066527_738066531_738066575_10_0 :cluster_26718385_738066527_738066531_738066575_3_0 :cluster_26718385_738066527_738066531_738066575_4_0 :cluster_26718385_738066527_738066531_738066575_5_0 :cluster_26718385_738066527_738066531_738066575_6_0 :cluster_26718385_738066527_738066531_738066575_7_0 :cluster_26718385_738066527_738066531_738066575_11_0" shape="13805.29,17104.64 13798.91,17104.06 13790.28,17096.76 13787.19,17097.57 13784.88,17103.68 13786.67,17106.33 13798.91,17104.08 13805.29,17104.62">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>

    <junction id=":1679948681_5_0" type="internal" x="14175.61" y="17235.57" incLanes=":1679948681_1_0 -297047308_0" intLanes=":1679948681_2_0 :1679948681_2_1"/>
    <junction id=":1679948681_6_0" type="internal" x="14175.22" y="17230.78" incLanes=":1679948681_4_0 28675493_0" intLanes=":1679948681_0_0"/>
    <junction id=":247379907_18_0" type="internal" x="14061.12" y="18076.98" incLanes=":247379907_2_0 -22917421#14_0" intLanes=":247379907_5_0 :247379907_5_1 :247379907_7_0 :247379907_8_0 :247379907_9_0 :247379907_10_0 :247379907_14_0 :247379907_14_1 :247379907_16_0"/>
    <junction id=":247379907_19_0" type="internal" x="14065.21" y="18082.34" incLanes=":247379907_3_0 -186623965#18_1 -22917421#14_0 186623965#15_0" intLanes=":247379907_4_0 :247379907_10_0 :247379907_16_0"/>
    <junction id=":247379907_20_0" type="internal" x="14061.31" y="18072.21" incLanes=":247379907_7_0 -186623965#18_0 -186623965#18_1" intLanes=":247379907_1_0 :247379907_2_0 :247379907_10_0 :247379907_11_0 :247379907_12_0 :247379907_13_0 :247379907_14_0 :247379907_14_1"/>
    <junction id=":247379907_21_0" type="internal" x="14068.61" y="18072.05" incLanes=":247379907_8_0 -186623965#18_0 -186623965#18_1 -22917421#14_0 22917421#3_0" intLanes=":247379907_2_0 :247379907_9_0 :247379907_14_0 :247379907_14_1"/>
    <junction id=":247379907_22_0" type="internal" x="14053.45" y="18066.77" incLanes=":247379907_11_0 22917421#3_0" intLanes=":247379907_0_0 :247379907_1_0 :247379907_5_0 :247379907_5_1 :247379907_7_0 :247379907_14_0 :247379907_14_1 :247379907_16_0 :247379907_17_0"/>
    <junction id=":247379907_23_0" type="internal" x="14050.13" y="18062.00" incLanes=":247379907_12_0 -186623965#18_0 186623965#15_1 22917421#3_0" intLanes=":247379907_1_0 :247379907_7_0 :247379907_13_0"/>
    <junction id=":247379907_24_0" type="internal" x="14053.57" y="18072.37" incLanes=":247379907_16_0 186623965#15_0 186623965#15_1" intLanes=":247379907_1_0 :247379907_2_0 :247379907_3_0 :247379907_4_0 :247379907_5_0 :247379907_5_1 :247379907_10_0 :247379907_11_0"/>
    <junction id=":247379907_25_0" type="internal" x="14046.52" y="18072.49" incLanes=":247379907_17_0 -22917421#14_0 186623965#15_0 186623965#15_1 22917421#3_0" intLanes=":247379907_0_0 :247379907_5_0 :247379907_5_1 :247379907_11_0"/>
    <junction id=":247380551_9_0" type="internal" x="14028.98" y="17209.41" incLanes=":247380551_2_0 22959552#2_0 8716807#1_0" intLanes=":247380551_3_0 :247380551_6_0"/>
    <junction id=":247380551_10_0" type="internal" x="14022.98" y="17210.13" incLanes=":247380551_7_0 -8716807#5_0" intLanes=":247380551_0_0 :247380551_1_0 :247380551_4_0 :247380551_5_0"/>
    <junction id=":247380551_11_0" type="internal" x="14020.95" y="17210.36" incLanes=":247380551_8_0 -8716807#5_0 22959552#2_0" intLanes=":247380551_1_0 :247380551_5_0"/>
    <junction id=":252016271_6_0" type="internal" x="13798.86" y="17142.31" incLanes=":252016271_3_0 -133081985#1_0 23283469_0" intLanes=":252016271_1_0 :252016271_4_0"/>
    <junction id=":252016271_7_0" type="internal" x="13798.28" y="17149.37" incLanes=":252016271_5_0 133081985#0_0 23283469_0" intLanes=":252016271_0_0 :252016271_2_0"/>
    <junction id=":252016274_9_0" type="internal" x="13906.00" y="17224.59" incLanes=":252016274_4_0 8716807#0_0" intLanes=":252016274_1_0 :252016274_2_0 :252016274_6_0 :252016274_7_0"/>
    <junction id=":252016274_10_0" type="internal" x="13907.84" y="17224.30" incLanes=":252016274_5_0 23283470#2_0 8716807#0_0" intLanes=":252016274_2_0 :252016274_7_0"/>
    <junction id=":252016274_11_0" type="internal" x="13899.79" y="17225.41" incLanes=":252016274_8_0 -8716807#4_0 23283470#2_0" intLanes=":252016274_0_0 :252016274_3_0"/>
    <junction id=":252016281_6_0" type="internal" x="13825.57" y="16878.55" incLanes=":252016281_3_0 -23686088#1_0 23283473_0" intLanes=":252016281_1_0 :252016281_4_0"/>
    <junction id=":252016281_7_0" type="internal" x="13824.51" y="16886.46" incLanes=":252016281_5_0 23283473_0 23686088#0_0" intLanes=":252016281_0_0 :252016281_2_0"/>
    <junction id=":252017285_16_0" type="internal" x="13792.91" y="17241.50" incLanes=":252017285_2_0 -23283579#0_0" intLanes=":252017285_5_0 :252017285_6_0 :252017285_7_0 :252017285_8_0 :252017285_9_0 :252017285_13_0 :252017285_14_0"/>
    <junction id=":252017285_17_0" type="internal" x="13797.51" y="17241.12" incLanes=":252017285_3_0 -23283579#0_0 -28675510#0_0 133081985#1_0" intLanes=":252017285_4_0 :252017285_9_0 :252017285_14_0"/>
    <junction id=":252017285_18_0" type="internal" x="13791.20" y="17240.30" incLanes=":252017285_6_0 -28675510#0_0" intLanes=":252017285_1_0 :252017285_2_0 :252017285_9_0 :252017285_10_0 :252017285_11_0 :252017285_12_0 :252017285_13_0"/>
    <junction id=":252017285_19_0" type="internal" x="13791.66" y="17235.68" incLanes=":252017285_7_0 -23283579#0_0 -28675510#0_0 -8716807#0_0" intLanes=":252017285_2_0 :252017285_8_0 :252017285_13_0"/>
    <junction id=":252017285_20_0" type="internal" x="13789.07" y="17241.54" incLanes=":252017285_10_0 -8716807#0_0" intLanes=":252017285_0_0 :252017285_1_0 :252017285_5_0 :252017285_6_0 :252017285_13_0 :252017285_14_0 :252017285_15_0"/>
    <junction id=":252017285_21_0" type="internal" x="13785.49" y="17241.43" incLanes=":252017285_11_0 -28675510#0_0 -8716807#0_0 133081985#1_0" intLanes=":252017285_1_0 :252017285_6_0 :252017285_12_0"/>
    <junction id=":252017285_22_0" type="internal" x="13790.87" y="17243.71" incLanes=":252017285_14_0 133081985#1_0" intLanes=":252017285_1_0 :252017285_2_0 :252017285_3_0 :252017285_4_0 :252017285_5_0 :252017285_9_0 :252017285_10_0"/>
    <junction id=":252017285_23_0" type="internal" x="13790.53" y="17247.65" incLanes=":252017285_15_0 -23283579#0_0 -8716807#0_0 133081985#1_0" intLanes=":252017285_0_0 :252017285_5_0 :252017285_10_0"/>
    <junction id=":252046468_6_0" type="internal" x="13721.02" y="17234.11" incLanes=":252046468_2_0 -23283579#1_0" intLanes=":252046468_3_0"/>
    <junction id=":252046468_7_0" type="internal" x="13715.23" y="17233.45" incLanes=":252046468_4_0 23283579#0_0" intLanes=":252046468_0_0 :252046468_1_0"/>
    <junction id=":252046468_8_0" type="internal" x="13713.30" y="17233.23" incLanes=":252046468_5_0 23283579#0_0" intLanes=":252046468_1_0"/>
    <junction id=":256190118_8_0" type="internal" x="14105.41" y="17201.01" incLanes=":256190118_3_0 23647118_0 23647126_0 8716807#5_0" intLanes=":256190118_1_0 :256190118_4_0 :256190118_6_0"/>
    <junction id=":256190118_9_0" type="internal" x="14097.32" y="17201.92" incLanes=":256190118_7_0 -8716807#6_0 23647118_0 23647126_0" intLanes=":256190118_0_0 :256190118_2_0 :256190118_5_0"/>
    <junction id=":256190139_6_0" type="internal" x="14192.21" y="17405.83" incLanes=":256190139_2_0 -297047307_0" intLanes=":256190139_3_0"/>
    <junction id=":256190139_7_0" type="internal" x="14191.63" y="17400.73" incLanes=":256190139_4_0 297047310#3_0" intLanes=":256190139_0_0 :256190139_1_0"/>
    <junction id=":256190139_8_0" type="internal" x="14191.40" y="17398.88" incLanes=":256190139_5_0 297047310#3_0" intLanes=":256190139_1_0"/>
    <junction id=":256201389_9_0" type="internal" x="14498.96" y="17272.61" incLanes=":256201389_2_0 -225249129#0_0 23648008#2_0" intLanes=":256201389_3_0 :256201389_7_0"/>
    <junction id=":256201389_10_0" type="internal" x="14503.01" y="17265.24" incLanes=":256201389_5_0 -24487264_0 23648008#2_0" intLanes=":256201389_1_0 :256201389_6_0"/>
    <junction id=":256201389_11_0" type="internal" x="14495.95" y="17266.99" incLanes=":256201389_7_0 -225249129#0_0" intLanes=":256201389_1_0 :256201389_2_0 :256201389_3_0 :256201389_4_0"/>
    <junction id=":256201389_12_0" type="internal" x="14492.26" y="17267.96" incLanes=":256201389_8_0 -225249129#0_0 -24487264_0" intLanes=":256201389_0_0 :256201389_4_0"/>
    <junction id=":258346770_6_0" type="internal" x="13761.64" y="17492.46" incLanes=":258346770_2_0 -28675510#5_0" intLanes=":258346770_3_0"/>
    <junction id=":258346770_7_0" type="internal" x="13760.51" y="17498.68" incLanes=":258346770_4_0 28675510#1_0" intLanes=":258346770_0_0 :258346770_1_0"/>
    <junction id=":258346770_8_0" type="internal" x="13760.30" y="17500.19" incLanes=":258346770_5_0 28675510#1_0" intLanes=":258346770_1_0"/>
    <junction id=":258347996_6_0" type="internal" x="14199.55" y="17463.91" incLanes=":258347996_1_0 -297047310#3_0 23840887#3_0" intLanes=":258347996_2_0 :258347996_5_0"/>
    <junction id=":258347996_7_0" type="internal" x="14198.55" y="17455.94" incLanes=":258347996_3_0 155600123#0_0 23840887#3_0" intLanes=":258347996_0_0 :258347996_4_0"/>
    <junction id=":26110729_18_0" type="internal" x="14266.39" y="18076.61" incLanes=":26110729_2_0 -297047310#2_0" intLanes=":26110729_5_0 :26110729_5_1 :26110729_7_0 :26110729_8_0 :26110729_9_0 :26110729_10_0 :26110729_14_0 :26110729_14_1 :26110729_16_0"/>
    <junction id=":26110729_19_0" type="internal" x="14266.91" y="18082.84" incLanes=":26110729_3_0 -186623965#16_1 -297047310#2_0 186623965#9_0" intLanes=":26110729_4_0 :26110729_10_0 :26110729_16_0"/>
    <junction id=":26110729_20_0" type="internal" x="14268.22" y="18073.67" incLanes=":26110729_7_0 -186623965#16_0 -186623965#16_1" intLanes=":26110729_1_0 :26110729_2_0 :26110729_10_0 :26110729_11_0 :26110729_12_0 :26110729_13_0 :26110729_14_0 :26110729_14_1"/>
    <junction id=":26110729_21_0" type="internal" x="14271.97" y="18073.66" incLanes=":26110729_8_0 -186623965#16_0 -186623965#16_1 -297047310#2_0 -42925825#2_0" intLanes=":26110729_2_0 :26110729_9_0 :26110729_14_0 :26110729_14_1"/>
    <junction id=":26110729_22_0" type="internal" x="14265.84" y="18070.30" incLanes=":26110729_11_0 -42925825#2_0" intLanes=":26110729_0_0 :26110729_1_0 :26110729_5_0 :26110729_5_1 :26110729_7_0 :26110729_14_0 :26110729_14_1 :26110729_16_0 :26110729_17_0"/>
    <junction id=":26110729_23_0" type="internal" x="14265.36" y="18064.80" incLanes=":26110729_12_0 -186623965#16_0 -42925825#2_0 186623965#9_1" intLanes=":26110729_1_0 :26110729_7_0 :26110729_13_0"/>
    <junction id=":26110729_24_0" type="internal" x="14263.32" y="18073.74" incLanes=":26110729_16_0 186623965#9_0 186623965#9_1" intLanes=":26110729_1_0 :26110729_2_0 :26110729_3_0 :26110729_4_0 :26110729_5_0 :26110729_5_1 :26110729_10_0 :26110729_11_0"/>
    <junction id=":26110729_25_0" type="internal" x="14259.83" y="18073.82" incLanes=":26110729_17_0 -297047310#2_0 -42925825#2_0 186623965#9_0 186623965#9_1" intLanes=":26110729_0_0 :26110729_5_0 :26110729_5_1 :26110729_11_0"/>
    <junction id=":26716586_5_0" type="internal" x="13821.84" y="16905.99" incLanes=":26716586_1_0 -133081987#2_0 160807420_0" intLanes=":26716586_2_0 :26716586_3_0"/>
    <junction id=":26716586_6_0" type="internal" x="13821.28" y="16911.07" incLanes=":26716586_4_0 23686088#1_0" intLanes=":26716586_0_0"/>
    <junction id=":274333875_9_0" type="internal" x="14281.93" y="17315.39" incLanes=":274333875_5_0 -25166682#0_0 23648008#0_0" intLanes=":274333875_1_0 :274333875_6_0"/>
    <junction id=":274333875_10_0" type="internal" x="14274.87" y="17316.85" incLanes=":274333875_7_0 -23648008#1_0" intLanes=":274333875_1_0 :274333875_2_0 :274333875_3_0 :274333875_4_0"/>
    <junction id=":274333875_11_0" type="internal" x="14270.95" y="17317.67" incLanes=":274333875_8_0 -23648008#1_0 -25166682#0_0" intLanes=":274333875_0_0 :274333875_4_0"/>
    <junction id=":280120513_9_0" type="internal" x="14186.09" y="17335.69" incLanes=":280120513_1_0 -28675493_0" intLanes=":280120513_4_0 :280120513_5_0 :280120513_6_0 :280120513_7_0"/>
    <junction id=":280120513_10_0" type="internal" x="14185.26" y="17340.95" incLanes=":280120513_2_0 -23648008#0_0 -28675493_0" intLanes=":280120513_3_0 :280120513_7_0"/>
    <junction id=":280120513_11_0" type="internal" x="14193.55" y="17333.50" incLanes=":280120513_5_0 -28675493_0 297047310#4_0" intLanes=":280120513_1_0 :280120513_6_0"/>
    <junction id=":280120513_12_0" type="internal" x="14183.91" y="17329.25" incLanes=":280120513_8_0 -23648008#0_0 297047310#4_0" intLanes=":280120513_0_0 :280120513_4_0"/>
    <junction id=":3008854750_5_0" type="internal" x="14165.02" y="17111.62" incLanes=":3008854750_1_0 -297047309#0_0" intLanes=":3008854750_2_0 :3008854750_2_1"/>
    <junction id=":3008854750_6_0" type="internal" x="14164.58" y="17106.84" incLanes=":3008854750_4_0 28675494#0_0" intLanes=":3008854750_0_0"/>
    <junction id=":32319828_8_0" type="internal" x="13831.54" y="16832.50" incLanes=":32319828_2_0 -23686088#0_0" intLanes=":32319828_4_0 :32319828_5_0"/>
    <junction id=":32319828_9_0" type="internal" x="13831.75" y="16830.96" incLanes=":32319828_3_0 -23686088#0_0" intLanes=":32319828_5_0"/>
    <junction id=":32319828_10_0" type="internal" x="13830.87" y="16837.96" incLanes=":32319828_6_0 -4936412_0" intLanes=":32319828_0_0 :32319828_1_0"/>
    <junction id=":32319828_11_0" type="internal" x="13830.77" y="16838.90" incLanes=":32319828_7_0 -4936412_0" intLanes=":32319828_1_0"/>
    <junction id=":3302422976_9_0" type="internal" x="14313.94" y="17308.62" incLanes=":3302422976_1_0 23648008#1_0" intLanes=":3302422976_4_0 :3302422976_5_0 :3302422976_6_0 :3302422976_7_0"/>
    <junction id=":3302422976_10_0" type="internal" x="14317.95" y="17307.76" incLanes=":3302422976_2_0 -323450710#0_0 23648008#1_0" intLanes=":3302422976_3_0 :3302422976_7_0"/>
    <junction id=":3302422976_11_0" type="internal" x="14306.93" y="17310.17" incLanes=":3302422976_8_0 -23648008#3_0 -323450710#0_0" intLanes=":3302422976_0_0 :3302422976_4_0"/>
    <junction id=":3588475451_9_0" type="internal" x="14525.19" y="17258.96" incLanes=":3588475451_1_0 225249129#0_0" intLanes=":3588475451_4_0 :3588475451_5_0 :3588475451_6_0 :3588475451_7_0"/>
    <junction id=":3588475451_10_0" type="internal" x="14529.06" y="17257.87" incLanes=":3588475451_2_0 -353069169#0_0 225249129#0_0" intLanes=":3588475451_3_0 :3588475451_7_0"/>
    <junction id=":3588475451_11_0" type="internal" x="14518.26" y="17260.93" incLanes=":3588475451_8_0 -225249129#1_0 -353069169#0_0" intLanes=":3588475451_0_0 :3588475451_4_0"/>
    <junction id=":476189_6_0" type="internal" x="13811.02" y="16997.71" incLanes=":476189_1_0 -309744810#1_0" intLanes=":476189_3_0 :476189_4_0"/>
    <junction id=":476189_7_0" type="internal" x="13811.15" y="16995.94" incLanes=":476189_2_0 -309744810#1_0" intLanes=":476189_4_0"/>
    <junction id=":476189_8_0" type="internal" x="13810.42" y="17003.18" incLanes=":476189_5_0 133081987#0_0" intLanes=":476189_0_0"/>
    <junction id=":62426694_9_0" type="internal" x="14173.06" y="17199.23" incLanes=":62426694_2_0 -28675494#1_0 8716807#6_0" intLanes=":62426694_3_0 :62426694_7_0"/>
    <junction id=":62426694_10_0" type="internal" x="14172.24" y="17191.94" incLanes=":62426694_4_0 297047308_0" intLanes=":62426694_0_0 :62426694_1_0 :62426694_7_0 :62426694_8_0"/>
    <junction id=":62426694_11_0" type="internal" x="14171.92" y="17187.93" incLanes=":62426694_5_0 297047308_0 8716807#6_0" intLanes=":62426694_1_0 :62426694_6_0"/>
    <junction id=":62426694_12_0" type="internal" x="14166.66" y="17194.29" incLanes=":62426694_8_0 -28675494#1_1 297047308_0" intLanes=":62426694_0_0 :62426694_4_0"/>
    <junction id=":796761043_6_0" type="internal" x="13776.25" y="17372.77" incLanes=":796761043_3_0 -28675510#3_0 22959550#4_0" intLanes=":796761043_1_0 :796761043_4_0"/>
    <junction id=":796761043_7_0" type="internal" x="13775.35" y="17380.59" incLanes=":796761043_5_0 22959550#4_0 28675510#0_0" intLanes=":796761043_0_0 :796761043_2_0"/>
    <junction id=":cluster_1098574052_1098574061_247379905_16_0" type="internal" x="13746.65" y="17605.40" incLanes=":cluster_1098574052_1098574061_247379905_2_0 -22959475#4_0" intLanes=":cluster_1098574052_1098574061_247379905_5_0 :cluster_1098574052_1098574061_247379905_6_0 :cluster_1098574052_1098574061_247379905_7_0 :cluster_1098574052_1098574061_247379905_8_0 :cluster_1098574052_1098574061_247379905_9_0 :cluster_1098574052_1098574061_247379905_13_0 :cluster_1098574052_1098574061_247379905_14_0"/>
    <junction id=":cluster_1098574052_1098574061_247379905_17_0" type="internal" x="13754.90" y="17614.02" incLanes=":cluster_1098574052_1098574061_247379905_3_0 -22959475#4_0 -28675510#11_0 28675510#4_0" intLanes=":cluster_1098574052_1098574061_247379905_4_0 :cluster_1098574052_1098574061_247379905_9_0 :cluster_1098574052_1098574061_247379905_14_0"/>
    <junction id=":cluster_1098574052_1098574061_247379905_18_0" type="internal" x="13740.43" y="17594.51" incLanes=":cluster_1098574052_1098574061_247379905_6_0 -28675510#11_0" intLanes=":cluster_1098574052_1098574061_247379905_1_0 :cluster_1098574052_1098574061_247379905_2_0 :cluster_1098574052_1098574061_247379905_9_0 :cluster_1098574052_1098574061_247379905_10_0 :cluster_1098574052_1098574061_247379905_11_0 :cluster_1098574052_1098574061_247379905_12_0 :cluster_1098574052_1098574061_247379905_13_0"/>
    <junction id=":cluster_1098574052_1098574061_247379905_19_0" type="internal" x="13741.44" y="17590.15" incLanes=":cluster_1098574052_1098574061_247379905_7_0 -22959475#4_0 -28675510#11_0 22917421#5_0" intLanes=":cluster_1098574052_1098574061_247379905_2_0 :cluster_1098574052_1098574061_247379905_8_0 :cluster_1098574052_1098574061_247379905_13_0"/>
    <junction id=":cluster_1098574052_1098574061_247379905_20_0" type="internal" x="13737.45" y="17596.20" incLanes=":cluster_1098574052_1098574061_247379905_10_0 22917421#5_0" intLanes=":cluster_1098574052_1098574061_247379905_0_0 :cluster_1098574052_1098574061_247379905_1_0 :cluster_1098574052_1098574061_247379905_5_0 :cluster_1098574052_1098574061_247379905_6_0 :cluster_1098574052_1098574061_247379905_13_0 :cluster_1098574052_1098574061_247379905_14_0 :cluster_1098574052_1098574061_247379905_15_0"/>
    <junction id=":cluster_1098574052_1098574061_247379905_21_0" type="internal" x="13733.91" y="17593.04" incLanes=":cluster_1098574052_1098574061_247379905_11_0 -28675510#11_0 22917421#5_0 28675510#4_0" intLanes=":cluster_1098574052_1098574061_247379905_1_0 :cluster_1098574052_1098574061_247379905_6_0 :cluster_1098574052_1098574061_247379905_12_0"/>
    <junction id=":cluster_1098574052_1098574061_247379905_22_0" type="internal" x="13736.75" y="17610.39" incLanes=":cluster_1098574052_1098574061_247379905_14_0 28675510#4_0" intLanes=":cluster_1098574052_1098574061_247379905_1_0 :cluster_1098574052_1098574061_247379905_2_0 :cluster_1098574052_1098574061_247379905_3_0 :cluster_1098574052_1098574061_247379905_4_0 :cluster_1098574052_1098574061_247379905_5_0 :cluster_1098574052_1098574061_247379905_9_0 :cluster_1098574052_1098574061_247379905_10_0"/>
    <junction id=":cluster_1098574052_1098574061_247379905_23_0" type="internal" x="13735.87" y="17614.35" incLanes=":cluster_1098574052_1098574061_247379905_15_0 -22959475#4_0 22917421#5_0 28675510#4_0" intLanes=":cluster_1098574052_1098574061_247379905_0_0 :cluster_1098574052_1098574061_247379905_5_0 :cluster_1098574052_1098574061_247379905_10_0"/>
    <junction id=":cluster_252046467_252046470_3_0" type="internal" x="13688.18" y="17230.74" incLanes=":cluster_252046467_252046470_0_0 23283435#1_0 23286179#2_0" intLanes=":cluster_252046467_252046470_1_0 :cluster_252046467_252046470_2_0"/>
    <junction id=":cluster_26718385_738066527_738066531_738066575_9_0" type="internal" x="13799.20" y="17098.62" incLanes=":cluster_26718385_738066527_738066531_738066575_1_0 -133081985#0_0" intLanes=":cluster_26718385_738066527_738066531_738066575_4_0 :cluster_26718385_738066527_738066531_738066575_5_0 :cluster_26718385_738066527_738066531_738066575_6_0 :cluster_26718385_738066527_738066531_738066575_7_0"/>
    <junction id=":cluster_26718385_738066527_738066531_738066575_10_0" type="internal" x="13801.95" y="17105.94" incLanes=":cluster_26718385_738066527_738066531_738066575_2_0 -133081985#0_0 23656410#0_0" intLanes=":cluster_26718385_738066527_738066531_738066575_3_0 :cluster_26718385_738066527_738066531_738066575_7_0"/>
    <junction id=":cluster_26718385_738066527_738066531_738066575_11_0" type="internal" x="13802.24" y="17102.76" incLanes=":cluster_26718385_738066527_738066531_738066575_8_0 133081987#3_0 23656410#0_0" intLanes=":cluster_26718385_738066527_738066531_738066575_0_0 :cluster_26718385_738066527_738066531_738066575_4_0"/>

    <connection from="-132042183" to="22959552#0" fromLane="0" toLane="0" via=":247380550_0_0" dir="l" state="="/>
    <connection from="-132042183" to="132042183" fromLane="0" toLane="0" via=":247380550_1_0" dir="t" state="="/>
    <connection from="-133081985#0" to="23283435#1" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_6_0" dir="r" state="M"/>
    <connection from="-133081985#0" to="-309744810#1" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_7_0" dir="s" state="M"/>
    <connection from="-133081985#0" to="133081985#0" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_8_0" dir="t" state="m"/>
    <connection from="-133081985#1" to="-133081985#0" fromLane="0" toLane="0" via=":252016271_4_0" dir="s" state="M"/>
    <connection from="-133081985#1" to="133081985#1" fromLane="0" toLane="0" via=":252016271_5_0" dir="t" state="m"/>
    <connection from="-133081987#2" to="-23686088#1" fromLane="0" toLane="0" via=":26716586_3_0" dir="s" state="M"/>
    <connection from="-133081987#2" to="133081987#0" fromLane="0" toLane="0" via=":26716586_4_0" dir="t" state="m"/>
    <connection from="-186623965#14" to="186623965#9" fromLane="1" toLane="1" via=":258585973_0_0" dir="t" state="M"/>
    <connection from="-186623965#16" to="155600123#0" fromLane="0" toLane="0" via=":26110729_13_0" tl="26110729" linkIndex="13" dir="r" state="O"/>
    <connection from="-186623965#16" to="-186623965#14" fromLane="0" toLane="0" via=":26110729_14_0" tl="26110729" linkIndex="14" dir="s" state="O"/>
    <connection from="-186623965#16" to="-186623965#14" fromLane="1" toLane="1" via=":26110729_14_1" tl="26110729" linkIndex="15" dir="s" state="O"/>
    <connection from="-186623965#16" to="42925825#0" fromLane="1" toLane="0" via=":26110729_16_0" tl="26110729" linkIndex="16" dir="l" state="o"/>
    <connection from="-186623965#16" to="186623965#15" fromLane="1" toLane="1" via=":26110729_17_0" tl="26110729" linkIndex="17" dir="t" state="o"/>
    <connection from="-186623965#18" to="22917421#5" fromLane="0" toLane="0" via=":247379907_13_0" tl="247379907" linkIndex="13" dir="r" state="O"/>
    <connection from="-186623965#18" to="-186623965#16" fromLane="0" toLane="0" via=":247379907_14_0" tl="247379907" linkIndex="14" dir="s" state="O"/>
    <connection from="-186623965#18" to="-186623965#16" fromLane="1" toLane="1" via=":247379907_14_1" tl="247379907" linkIndex="15" dir="s" state="O"/>
    <connection from="-186623965#18" to="-22917421#4" fromLane="1" toLane="0" via=":247379907_16_0" tl="247379907" linkIndex="16" dir="l" state="o"/>
    <connection from="-186623965#18" to="186623965#17" fromLane="1" toLane="1" via=":247379907_17_0" tl="247379907" linkIndex="17" dir="t" state="o"/>
    <connection from="-194017408#1" to="194017408#0" fromLane="0" toLane="0" via=":1679948677_0_0" dir="t" state="M"/>
    <connection from="-225249129#0" to="24487264" fromLane="0" toLane="0" via=":256201389_3_0" tl="256201389" linkIndex="3" dir="r" state="O"/>
    <connection from="-225249129#0" to="-23648008#3" fromLane="0" toLane="0" via=":256201389_4_0" tl="256201389" linkIndex="4" dir="s" state="O"/>
    <connection from="-225249129#0" to="225249129#0" fromLane="0" toLane="0" via=":256201389_5_0" tl="256201389" linkIndex="5" dir="t" state="o"/>
    <connection from="-225249129#1" to="-225249129#0" fromLane="0" toLane="0" via=":3588475451_0_0" dir="s" state="M"/>
    <connection from="-225249129#1" to="323416262" fromLane="0" toLane="0" via=":3588475451_1_0" dir="l" state="m"/>
    <connection from="-225249129#1" to="225249129#1" fromLane="0" toLane="0" via=":3588475451_2_0" dir="t" state="m"/>
    <connection from="-22917421#14" to="-186623965#16" fromLane="0" toLane="0" via=":247379907_9_0" tl="247379907" linkIndex="9" dir="r" state="o"/>
    <connection from="-22917421#14" to="-22917421#4" fromLane="0" toLane="0" via=":247379907_10_0" tl="247379907" linkIndex="10" dir="s" state="o"/>
    <connection from="-22917421#14" to="186623965#17" fromLane="0" toLane="1" via=":247379907_11_0" tl="247379907" linkIndex="11" dir="l" state="o"/>
    <connection from="-22917421#14" to="22917421#5" fromLane="0" toLane="0" via=":247379907_12_0" tl="247379907" linkIndex="12" dir="t" state="o"/>
    <connection from="-22917421#4" to="22917421#3" fromLane="0" toLane="0" via=":268061678_0_0" dir="t" state="M"/>
    <connection from="-22959475#4" to="-28675510#5" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_8_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="8" dir="r" state="o"/>
    <connection from="-22959475#4" to="-22917421#14" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_9_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="9" dir="s" state="o"/>
    <connection from="-22959475#4" to="28675510#7" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_10_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="10" dir="l" state="o"/>
    <connection from="-22959475#4" to="22959475#0" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_11_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="11" dir="t" state="o"/>
    <connection from="-23283472#2" to="23283473" fromLane="0" toLane="0" via=":252016282_2_0" dir="r" state="="/>
    <connection from="-23283472#2" to="23283472#0" fromLane="0" toLane="0" via=":252016282_3_0" dir="t" state="="/>
    <connection from="-23283579#0" to="-133081985#1" fromLane="0" toLane="0" via=":252017285_8_0" tl="252017285" linkIndex="8" dir="r" state="o"/>
    <connection from="-23283579#0" to="8716807#0" fromLane="0" toLane="0" via=":252017285_9_0" tl="252017285" linkIndex="9" dir="s" state="o"/>
    <connection from="-23283579#0" to="28675510#0" fromLane="0" toLane="0" via=":252017285_10_0" tl="252017285" linkIndex="10" dir="l" state="o"/>
    <connection from="-23283579#0" to="23283579#0" fromLane="0" toLane="0" via=":252017285_11_0" tl="252017285" linkIndex="11" dir="t" state="o"/>
    <connection from="-23283579#1" to="-23283579#0" fromLane="0" toLane="0" via=":252046468_3_0" dir="s" state="M"/>
    <connection from="-23283579#1" to="23286179#0" fromLane="0" toLane="0" via=":252046468_4_0" dir="l" state="m"/>
    <connection from="-23283579#1" to="23283579#1" fromLane="0" toLane="0" via=":252046468_5_0" dir="t" state="m"/>
    <connection from="-23283580#1" to="23286179#1" fromLane="0" toLane="0" via=":252017289_2_0" dir="r" state="m"/>
    <connection from="-23283580#1" to="23283580#0" fromLane="0" toLane="0" via=":252017289_3_0" dir="t" state="m"/>
    <connection from="-23648008#0" to="-297047307" fromLane="0" toLane="0" via=":280120513_3_0" tl="280120513" linkIndex="3" dir="r" state="o"/>
    <connection from="-23648008#0" to="28675493" fromLane="0" toLane="0" via=":280120513_4_0" tl="280120513" linkIndex="4" dir="l" state="o"/>
    <connection from="-23648008#0" to="23648008#0" fromLane="0" toLane="0" via=":280120513_5_0" tl="280120513" linkIndex="5" dir="t" state="o"/>
    <connection from="-23648008#1" to="25166682#0" fromLane="0" toLane="0" via=":274333875_3_0" dir="r" state="M"/>
    <connection from="-23648008#1" to="-23648008#0" fromLane="0" toLane="0" via=":274333875_4_0" dir="s" state="M"/>
    <connection from="-23648008#1" to="23648008#1" fromLane="0" toLane="0" via=":274333875_5_0" dir="t" state="m"/>
    <connection from="-23648008#3" to="-23648008#1" fromLane="0" toLane="0" via=":3302422976_0_0" dir="s" state="M"/>
    <connection from="-23648008#3" to="323450710#0" fromLane="0" toLane="0" via=":3302422976_1_0" dir="l" state="m"/>
    <connection from="-23648008#3" to="23648008#2" fromLane="0" toLane="0" via=":3302422976_2_0" dir="t" state="m"/>
    <connection from="-23686088#0" to="155723703#0" fromLane="0" toLane="0" via=":32319828_4_0" tl="32319828" linkIndex="4" dir="r" state="O"/>
    <connection from="-23686088#0" to="4936412" fromLane="0" toLane="0" via=":32319828_5_0" tl="32319828" linkIndex="5" dir="s" state="O"/>
    <connection from="-23686088#0" to="8716827#0" fromLane="0" toLane="0" via=":32319828_6_0" tl="32319828" linkIndex="6" dir="l" state="o"/>
    <connection from="-23686088#0" to="23686088#0" fromLane="0" toLane="0" via=":32319828_7_0" tl="32319828" linkIndex="7" dir="t" state="o"/>
    <connection from="-23686088#1" to="-23686088#0" fromLane="0" toLane="0" via=":252016281_4_0" dir="s" state="M"/>
    <connection from="-23686088#1" to="23686088#1" fromLane="0" toLane="0" via=":252016281_5_0" dir="t" state="m"/>
    <connection from="-23840712#0" to="23840712#0" fromLane="0" toLane="0" via=":258346772_0_0" dir="t" state="M"/>
    <connection from="-23840712#3" to="290365598#0" fromLane="0" toLane="0" via=":258346773_6_0" dir="r" state="="/>
    <connection from="-23840712#3" to="-23840712#0" fromLane="0" toLane="0" via=":258346773_7_0" dir="s" state="="/>
    <connection from="-23840712#3" to="23840712#1" fromLane="0" toLane="0" via=":258346773_8_0" dir="t" state="="/>
    <connection from="-23840712#4" to="23840887#0" fromLane="0" toLane="0" via=":258347997_0_0" dir="r" state="="/>
    <connection from="-23840712#4" to="-23840712#3" fromLane="0" toLane="0" via=":258347997_1_0" dir="s" state="="/>
    <connection from="-23840712#4" to="23840712#4" fromLane="0" toLane="0" via=":258347997_2_0" dir="t" state="="/>
    <connection from="-23840888#0" to="23840888#0" fromLane="0" toLane="0" via=":258347999_0_0" dir="t" state="M"/>
    <connection from="-23840888#1" to="-23840888#0" fromLane="0" toLane="0" via=":258346776_3_0" dir="s" state="="/>
    <connection from="-23840888#1" to="-290365598#1" fromLane="0" toLane="0" via=":258346776_4_0" dir="l" state="="/>
    <connection from="-23840888#1" to="23840888#1" fromLane="0" toLane="0" via=":258346776_5_0" dir="t" state="="/>
    <connection from="-23840935" to="23840887#3" fromLane="0" toLane="0" via=":258348232_0_0" dir="l" state="="/>
    <connection from="-23840935" to="23840935" fromLane="0" toLane="0" via=":258348232_1_0" dir="t" state="="/>
    <connection from="-23840971" to="23840713#2" fromLane="0" toLane="0" via=":cluster_258346775_2665408833_0_0" dir="r" state="="/>
    <connection from="-23840971" to="23840972" fromLane="0" toLane="0" via=":cluster_258346775_2665408833_1_0" dir="s" state="="/>
    <connection from="-23840971" to="23840971" fromLane="0" toLane="0" via=":cluster_258346775_2665408833_2_0" dir="t" state="="/>
    <connection from="-23840972" to="23840971" fromLane="0" toLane="0" via=":cluster_258346775_2665408833_6_0" dir="s" state="="/>
    <connection from="-23840972" to="23840713#2" fromLane="0" toLane="0" via=":cluster_258346775_2665408833_7_0" dir="l" state="="/>
    <connection from="-23840972" to="23840972" fromLane="0" toLane="0" via=":cluster_258346775_2665408833_8_0" dir="t" state="="/>
    <connection from="-24487264" to="-23648008#3" fromLane="0" toLane="0" via=":256201389_0_0" tl="256201389" linkIndex="0" dir="r" state="o"/>
    <connection from="-24487264" to="225249129#0" fromLane="0" toLane="0" via=":256201389_1_0" tl="256201389" linkIndex="1" dir="l" state="o"/>
    <connection from="-24487264" to="24487264" fromLane="0" toLane="0" via=":256201389_2_0" tl="256201389" linkIndex="2" dir="t" state="o"/>
    <connection from="-24610382" to="24694889" fromLane="0" toLane="0" via=":252016277_2_0" dir="s" state="="/>
    <connection from="-24610382" to="24610382" fromLane="0" toLane="0" via=":252016277_3_0" dir="t" state="="/>
    <connection from="-25166682#0" to="-23648008#0" fromLane="0" toLane="0" via=":274333875_0_0" dir="r" state="m"/>
    <connection from="-25166682#0" to="23648008#1" fromLane="0" toLane="0" via=":274333875_1_0" dir="l" state="m"/>
    <connection from="-25166682#0" to="25166682#0" fromLane="0" toLane="0" via=":274333875_2_0" dir="t" state="m"/>
    <connection from="-25168493" to="25168493" fromLane="0" toLane="0" via=":274353299_0_0" dir="t" state="M"/>
    <connection from="-28675493" to="23648008#0" fromLane="0" toLane="0" via=":280120513_6_0" tl="280120513" linkIndex="6" dir="r" state="O"/>
    <connection from="-28675493" to="-297047307" fromLane="0" toLane="0" via=":280120513_7_0" tl="280120513" linkIndex="7" dir="s" state="O"/>
    <connection from="-28675493" to="28675493" fromLane="1" toLane="0" via=":280120513_8_0" tl="280120513" linkIndex="8" dir="t" state="o"/>
    <connection from="-28675494#1" to="-297047308" fromLane="0" toLane="0" via=":62426694_3_0" tl="62426694" linkIndex="3" dir="s" state="O"/>
    <connection from="-28675494#1" to="-8716807#6" fromLane="1" toLane="0" via=":62426694_4_0" tl="62426694" linkIndex="4" dir="l" state="o"/>
    <connection from="-28675494#1" to="28675494#0" fromLane="1" toLane="0" via=":62426694_5_0" tl="62426694" linkIndex="5" dir="t" state="o"/>
    <connection from="-28675510#0" to="23283579#0" fromLane="0" toLane="0" via=":252017285_12_0" tl="252017285" linkIndex="12" dir="r" state="O"/>
    <connection from="-28675510#0" to="-133081985#1" fromLane="0" toLane="0" via=":252017285_13_0" tl="252017285" linkIndex="13" dir="s" state="O"/>
    <connection from="-28675510#0" to="8716807#0" fromLane="0" toLane="0" via=":252017285_14_0" tl="252017285" linkIndex="14" dir="l" state="o"/>
    <connection from="-28675510#0" to="28675510#0" fromLane="0" toLane="0" via=":252017285_15_0" tl="252017285" linkIndex="15" dir="t" state="o"/>
    <connection from="-28675510#11" to="22959475#0" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_12_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="12" dir="r" state="O"/>
    <connection from="-28675510#11" to="-28675510#5" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_13_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="13" dir="s" state="O"/>
    <connection from="-28675510#11" to="-22917421#14" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_14_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="14" dir="l" state="o"/>
    <connection from="-28675510#11" to="28675510#7" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_15_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="15" dir="t" state="o"/>
    <connection from="-28675510#3" to="-28675510#0" fromLane="0" toLane="0" via=":796761043_4_0" dir="s" state="M"/>
    <connection from="-28675510#3" to="28675510#1" fromLane="0" toLane="0" via=":796761043_5_0" dir="t" state="m"/>
    <connection from="-28675510#5" to="-28675510#3" fromLane="0" toLane="0" via=":258346770_3_0" dir="s" state="M"/>
    <connection from="-28675510#5" to="23840713#0" fromLane="0" toLane="0" via=":258346770_4_0" dir="l" state="m"/>
    <connection from="-28675510#5" to="28675510#4" fromLane="0" toLane="0" via=":258346770_5_0" dir="t" state="m"/>
    <connection from="-28691861" to="23283470#2" fromLane="0" toLane="0" via=":315372838_2_0" dir="l" state="="/>
    <connection from="-28691861" to="28691861" fromLane="0" toLane="0" via=":315372838_3_0" dir="t" state="="/>
    <connection from="-290365598#1" to="-23840712#0" fromLane="0" toLane="0" via=":258346773_3_0" dir="r" state="="/>
    <connection from="-290365598#1" to="23840712#1" fromLane="0" toLane="0" via=":258346773_4_0" dir="l" state="="/>
    <connection from="-290365598#1" to="290365598#0" fromLane="0" toLane="0" via=":258346773_5_0" dir="t" state="="/>
    <connection from="-297047307" to="-297047310#3" fromLane="0" toLane="0" via=":256190139_3_0" dir="s" state="M"/>
    <connection from="-297047307" to="22959550#0" fromLane="0" toLane="0" via=":256190139_4_0" dir="l" state="m"/>
    <connection from="-297047307" to="297047310#4" fromLane="0" toLane="0" via=":256190139_5_0" dir="t" state="m"/>
    <connection from="-297047308" to="-28675493" fromLane="0" toLane="0" via=":1679948681_2_0" dir="s" state="M"/>
    <connection from="-297047308" to="-28675493" fromLane="0" toLane="1" via=":1679948681_2_1" dir="s" state="M"/>
    <connection from="-297047308" to="297047308" fromLane="0" toLane="0" via=":1679948681_4_0" dir="t" state="m"/>
    <connection from="-297047309#0" to="-28675494#1" fromLane="0" toLane="0" via=":3008854750_2_0" dir="s" state="M"/>
    <connection from="-297047309#0" to="-28675494#1" fromLane="0" toLane="1" via=":3008854750_2_1" dir="s" state="M"/>
    <connection from="-297047309#0" to="297047309#0" fromLane="0" toLane="0" via=":3008854750_4_0" dir="t" state="m"/>
    <connection from="-297047310#2" to="-186623965#14" fromLane="0" toLane="0" via=":26110729_9_0" tl="26110729" linkIndex="9" dir="r" state="o"/>
    <connection from="-297047310#2" to="42925825#0" fromLane="0" toLane="0" via=":26110729_10_0" tl="26110729" linkIndex="10" dir="s" state="o"/>
    <connection from="-297047310#2" to="186623965#15" fromLane="0" toLane="1" via=":26110729_11_0" tl="26110729" linkIndex="11" dir="l" state="o"/>
    <connection from="-297047310#2" to="155600123#0" fromLane="0" toLane="0" via=":26110729_12_0" tl="26110729" linkIndex="12" dir="t" state="o"/>
    <connection from="-297047310#3" to="-297047310#2" fromLane="0" toLane="0" via=":258347996_2_0" dir="s" state="M"/>
    <connection from="-297047310#3" to="297047310#3" fromLane="0" toLane="0" via=":258347996_3_0" dir="t" state="m"/>
    <connection from="-309744810#1" to="23283436" fromLane="0" toLane="0" via=":476189_3_0" dir="r" state="M"/>
    <connection from="-309744810#1" to="-133081987#2" fromLane="0" toLane="0" via=":476189_4_0" dir="s" state="M"/>
    <connection from="-309744810#1" to="133081987#3" fromLane="0" toLane="0" via=":476189_5_0" dir="t" state="m"/>
    <connection from="-323450710#0" to="23648008#2" fromLane="0" toLane="0" via=":3302422976_3_0" dir="r" state="m"/>
    <connection from="-323450710#0" to="-23648008#1" fromLane="0" toLane="0" via=":3302422976_4_0" dir="l" state="m"/>
    <connection from="-323450710#0" to="323450710#0" fromLane="0" toLane="0" via=":3302422976_5_0" dir="t" state="m"/>
    <connection from="-353069169#0" to="225249129#1" fromLane="0" toLane="0" via=":3588475451_3_0" dir="r" state="m"/>
    <connection from="-353069169#0" to="-225249129#0" fromLane="0" toLane="0" via=":3588475451_4_0" dir="l" state="m"/>
    <connection from="-353069169#0" to="323416262" fromLane="0" toLane="0" via=":3588475451_5_0" dir="t" state="m"/>
    <connection from="-42925825#2" to="186623965#15" fromLane="0" toLane="0" via=":26110729_0_0" tl="26110729" linkIndex="0" dir="r" state="o"/>
    <connection from="-42925825#2" to="155600123#0" fromLane="0" toLane="0" via=":26110729_1_0" tl="26110729" linkIndex="1" dir="s" state="o"/>
    <connection from="-42925825#2" to="-186623965#14" fromLane="0" toLane="1" via=":26110729_2_0" tl="26110729" linkIndex="2" dir="l" state="o"/>
    <connection from="-42925825#2" to="42925825#0" fromLane="0" toLane="0" via=":26110729_3_0" tl="26110729" linkIndex="3" dir="t" state="o"/>
    <connection from="-4936412" to="8716827#0" fromLane="0" toLane="0" via=":32319828_0_0" tl="32319828" linkIndex="0" dir="r" state="O"/>
    <connection from="-4936412" to="23686088#0" fromLane="0" toLane="0" via=":32319828_1_0" tl="32319828" linkIndex="1" dir="s" state="O"/>
    <connection from="-4936412" to="155723703#0" fromLane="0" toLane="0" via=":32319828_2_0" tl="32319828" linkIndex="2" dir="l" state="o"/>
    <connection from="-4936412" to="4936412" fromLane="0" toLane="0" via=":32319828_3_0" tl="32319828" linkIndex="3" dir="t" state="o"/>
    <connection from="-8716807#0" to="28675510#0" fromLane="0" toLane="0" via=":252017285_0_0" tl="252017285" linkIndex="0" dir="r" state="o"/>
    <connection from="-8716807#0" to="23283579#0" fromLane="0" toLane="0" via=":252017285_1_0" tl="252017285" linkIndex="1" dir="s" state="o"/>
    <connection from="-8716807#0" to="-133081985#1" fromLane="0" toLane="0" via=":252017285_2_0" tl="252017285" linkIndex="2" dir="l" state="o"/>
    <connection from="-8716807#0" to="8716807#0" fromLane="0" toLane="0" via=":252017285_3_0" tl="252017285" linkIndex="3" dir="t" state="o"/>
    <connection from="-8716807#4" to="-8716807#0" fromLane="0" toLane="0" via=":252016274_3_0" dir="s" state="M"/>
    <connection from="-8716807#4" to="23283470#3" fromLane="0" toLane="0" via=":252016274_4_0" dir="l" state="m"/>
    <connection from="-8716807#4" to="8716807#1" fromLane="0" toLane="0" via=":252016274_5_0" dir="t" state="m"/>
    <connection from="-8716807#5" to="22959552#4" fromLane="0" toLane="0" via=":247380551_0_0" dir="r" state="M"/>
    <connection from="-8716807#5" to="-8716807#4" fromLane="0" toLane="0" via=":247380551_1_0" dir="s" state="M"/>
    <connection from="-8716807#5" to="8716807#5" fromLane="0" toLane="0" via=":247380551_2_0" dir="t" state="m"/>
    <connection from="-8716807#6" to="-8716807#5" fromLane="0" toLane="0" via=":256190118_2_0" dir="s" state="M"/>
    <connection from="-8716807#6" to="8716807#6" fromLane="0" toLane="0" via=":256190118_3_0" dir="t" state="m"/>
    <connection from="132042183" to="-23283472#2" fromLane="0" toLane="0" via=":252016278_0_0" dir="l" state="="/>
    <connection from="132042183" to="-132042183" fromLane="0" toLane="0" via=":252016278_1_0" dir="t" state="="/>
    <connection from="133081985#0" to="133081985#1" fromLane="0" toLane="0" via=":252016271_2_0" dir="s" state="M"/>
    <connection from="133081985#0" to="-133081985#0" fromLane="0" toLane="0" via=":252016271_3_0" dir="t" state="m"/>
    <connection from="133081985#1" to="8716807#0" fromLane="0" toLane="0" via=":252017285_4_0" tl="252017285" linkIndex="4" dir="r" state="O"/>
    <connection from="133081985#1" to="28675510#0" fromLane="0" toLane="0" via=":252017285_5_0" tl="252017285" linkIndex="5" dir="s" state="O"/>
    <connection from="133081985#1" to="23283579#0" fromLane="0" toLane="0" via=":252017285_6_0" tl="252017285" linkIndex="6" dir="l" state="o"/>
    <connection from="133081985#1" to="-133081985#1" fromLane="0" toLane="0" via=":252017285_7_0" tl="252017285" linkIndex="7" dir="t" state="o"/>
    <connection from="133081987#0" to="133081987#3" fromLane="0" toLane="0" via=":476189_0_0" dir="s" state="M"/>
    <connection from="133081987#0" to="23283436" fromLane="0" toLane="0" via=":476189_1_0" dir="l" state="m"/>
    <connection from="133081987#0" to="-133081987#2" fromLane="0" toLane="0" via=":476189_2_0" dir="t" state="m"/>
    <connection from="133081987#3" to="133081985#0" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_0_0" dir="s" state="M"/>
    <connection from="133081987#3" to="23283435#1" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_1_0" dir="l" state="m"/>
    <connection from="133081987#3" to="-309744810#1" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_2_0" dir="t" state="m"/>
    <connection from="155600123#0" to="297047310#3" fromLane="0" toLane="0" via=":258347996_0_0" dir="s" state="M"/>
    <connection from="155600123#0" to="-297047310#2" fromLane="0" toLane="0" via=":258347996_1_0" dir="t" state="m"/>
    <connection from="160807420" to="-23686088#1" fromLane="0" toLane="0" via=":26716586_2_0" dir="r" state="m"/>
    <connection from="186623965#15" to="-22917421#4" fromLane="0" toLane="0" via=":247379907_4_0" tl="247379907" linkIndex="4" dir="r" state="O"/>
    <connection from="186623965#15" to="186623965#17" fromLane="0" toLane="0" via=":247379907_5_0" tl="247379907" linkIndex="5" dir="s" state="O"/>
    <connection from="186623965#15" to="186623965#17" fromLane="1" toLane="1" via=":247379907_5_1" tl="247379907" linkIndex="6" dir="s" state="O"/>
    <connection from="186623965#15" to="22917421#5" fromLane="1" toLane="0" via=":247379907_7_0" tl="247379907" linkIndex="7" dir="l" state="o"/>
    <connection from="186623965#15" to="-186623965#16" fromLane="1" toLane="1" via=":247379907_8_0" tl="247379907" linkIndex="8" dir="t" state="o"/>
    <connection from="186623965#17" to="-186623965#18" fromLane="1" toLane="1" via=":266570009_0_0" dir="t" state="M"/>
    <connection from="186623965#9" to="42925825#0" fromLane="0" toLane="0" via=":26110729_4_0" tl="26110729" linkIndex="4" dir="r" state="O"/>
    <connection from="186623965#9" to="186623965#15" fromLane="0" toLane="0" via=":26110729_5_0" tl="26110729" linkIndex="5" dir="s" state="O"/>
    <connection from="186623965#9" to="186623965#15" fromLane="1" toLane="1" via=":26110729_5_1" tl="26110729" linkIndex="6" dir="s" state="O"/>
    <connection from="186623965#9" to="155600123#0" fromLane="1" toLane="0" via=":26110729_7_0" tl="26110729" linkIndex="7" dir="l" state="o"/>
    <connection from="186623965#9" to="-186623965#14" fromLane="1" toLane="1" via=":26110729_8_0" tl="26110729" linkIndex="8" dir="t" state="o"/>
    <connection from="194017408#0" to="-25168493" fromLane="0" toLane="0" keepClear="0" via=":2340562483_2_0" dir="l" state="M"/>
    <connection from="194017408#0" to="-194017408#1" fromLane="0" toLane="0" via=":2340562483_3_0" dir="t" state="m"/>
    <connection from="225249129#0" to="323416262" fromLane="0" toLane="0" via=":3588475451_6_0" dir="r" state="M"/>
    <connection from="225249129#0" to="225249129#1" fromLane="0" toLane="0" via=":3588475451_7_0" dir="s" state="M"/>
    <connection from="225249129#0" to="-225249129#0" fromLane="0" toLane="0" via=":3588475451_8_0" dir="t" state="m"/>
    <connection from="225249129#1" to="-225249129#1" fromLane="0" toLane="0" via=":652791048_0_0" dir="t" state="M"/>
    <connection from="22917421#3" to="186623965#17" fromLane="0" toLane="0" via=":247379907_0_0" tl="247379907" linkIndex="0" dir="r" state="o"/>
    <connection from="22917421#3" to="22917421#5" fromLane="0" toLane="0" via=":247379907_1_0" tl="247379907" linkIndex="1" dir="s" state="o"/>
    <connection from="22917421#3" to="-186623965#16" fromLane="0" toLane="1" via=":247379907_2_0" tl="247379907" linkIndex="2" dir="l" state="o"/>
    <connection from="22917421#3" to="-22917421#4" fromLane="0" toLane="0" via=":247379907_3_0" tl="247379907" linkIndex="3" dir="t" state="o"/>
    <connection from="22917421#5" to="28675510#7" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_0_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="0" dir="r" state="o"/>
    <connection from="22917421#5" to="22959475#0" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_1_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="1" dir="s" state="o"/>
    <connection from="22917421#5" to="-28675510#5" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_2_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="2" dir="l" state="o"/>
    <connection from="22917421#5" to="-22917421#14" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_3_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="3" dir="t" state="o"/>
    <connection from="22959475#0" to="-22959475#4" fromLane="0" toLane="0" via=":3329935579_0_0" dir="t" state="M"/>
    <connection from="22959550#0" to="22959550#1" fromLane="0" toLane="0" via=":256190156_0_0" dir="s" state="M"/>
    <connection from="22959550#0" to="23647126" fromLane="0" toLane="0" via=":256190156_1_0" dir="l" state="M"/>
    <connection from="22959550#1" to="22959550#3" fromLane="0" toLane="0" via=":247380547_0_0" dir="s" state="="/>
    <connection from="22959550#3" to="-23840712#4" fromLane="0" toLane="0" via=":252016273_0_0" dir="r" state="="/>
    <connection from="22959550#3" to="22959550#4" fromLane="0" toLane="0" via=":252016273_1_0" dir="s" state="="/>
    <connection from="22959550#3" to="23283470#0" fromLane="0" toLane="0" via=":252016273_2_0" dir="l" state="="/>
    <connection from="22959550#4" to="28675510#1" fromLane="0" toLane="0" via=":796761043_0_0" dir="r" state="m"/>
    <connection from="22959550#4" to="-28675510#0" fromLane="0" toLane="0" via=":796761043_1_0" dir="l" state="m"/>
    <connection from="22959552#0" to="22959552#1" fromLane="0" toLane="0" via=":256189976_0_0" dir="s" state="M"/>
    <connection from="22959552#1" to="22959552#2" fromLane="0" toLane="0" via=":252041405_0_0" dir="s" state="="/>
    <connection from="22959552#2" to="8716807#5" fromLane="0" toLane="0" via=":247380551_3_0" dir="r" state="m"/>
    <connection from="22959552#2" to="22959552#4" fromLane="0" toLane="0" via=":247380551_4_0" dir="s" state="m"/>
    <connection from="22959552#2" to="-8716807#4" fromLane="0" toLane="0" via=":247380551_5_0" dir="l" state="m"/>
    <connection from="22959552#4" to="22959552#5" fromLane="0" toLane="0" via=":315373118_0_0" dir="s" state="="/>
    <connection from="22959552#4" to="-28691861" fromLane="0" toLane="0" via=":315373118_1_0" dir="l" state="="/>
    <connection from="22959552#5" to="22959550#3" fromLane="0" toLane="0" via=":247380547_1_0" dir="l" state="="/>
    <connection from="23283435#1" to="-23283579#1" fromLane="0" toLane="0" via=":cluster_252046467_252046470_1_0" dir="r" state="m"/>
    <connection from="23283469" to="133081985#1" fromLane="0" toLane="0" via=":252016271_0_0" dir="r" state="m"/>
    <connection from="23283469" to="-133081985#0" fromLane="0" toLane="0" via=":252016271_1_0" dir="l" state="m"/>
    <connection from="23283470#0" to="23283470#2" fromLane="0" toLane="0" via=":315372838_0_0" dir="s" state="="/>
    <connection from="23283470#0" to="28691861" fromLane="0" toLane="0" via=":315372838_1_0" dir="l" state="="/>
    <connection from="23283470#2" to="-8716807#0" fromLane="0" toLane="0" via=":252016274_0_0" dir="r" state="m"/>
    <connection from="23283470#2" to="23283470#3" fromLane="0" toLane="0" via=":252016274_1_0" dir="s" state="m"/>
    <connection from="23283470#2" to="8716807#1" fromLane="0" toLane="0" via=":252016274_2_0" dir="l" state="m"/>
    <connection from="23283470#3" to="23283469" fromLane="0" toLane="0" via=":252016270_0_0" dir="r" state="M"/>
    <connection from="23283470#3" to="23283470#5" fromLane="0" toLane="0" via=":252016270_1_0" dir="s" state="M"/>
    <connection from="23283470#3" to="23285888#0" fromLane="0" toLane="0" via=":252016270_2_0" dir="l" state="M"/>
    <connection from="23283470#5" to="24610382" fromLane="0" toLane="0" via=":252016277_0_0" dir="r" state="="/>
    <connection from="23283470#5" to="24694889" fromLane="0" toLane="0" via=":252016277_1_0" dir="l" state="="/>
    <connection from="23283472#0" to="-132042183" fromLane="0" toLane="0" via=":252016278_2_0" dir="r" state="="/>
    <connection from="23283472#0" to="-23283472#2" fromLane="0" toLane="0" via=":252016278_3_0" dir="t" state="="/>
    <connection from="23283473" to="23686088#1" fromLane="0" toLane="0" via=":252016281_0_0" dir="r" state="m"/>
    <connection from="23283473" to="-23686088#0" fromLane="0" toLane="0" via=":252016281_1_0" dir="l" state="m"/>
    <connection from="23283474" to="23283472#0" fromLane="0" toLane="0" via=":252016282_0_0" dir="s" state="="/>
    <connection from="23283474" to="23283473" fromLane="0" toLane="0" via=":252016282_1_0" dir="l" state="="/>
    <connection from="23283579#0" to="23286179#0" fromLane="0" toLane="0" via=":252046468_0_0" dir="r" state="M"/>
    <connection from="23283579#0" to="23283579#1" fromLane="0" toLane="0" via=":252046468_1_0" dir="s" state="M"/>
    <connection from="23283579#0" to="-23283579#0" fromLane="0" toLane="0" via=":252046468_2_0" dir="t" state="m"/>
    <connection from="23283579#1" to="-23283579#1" fromLane="0" toLane="0" via=":cluster_252046467_252046470_0_0" dir="t" state="m"/>
    <connection from="23283580#0" to="-23283580#1" fromLane="0" toLane="0" via=":252015689_0_0" dir="t" state="M"/>
    <connection from="23285888#0" to="22959552#2" fromLane="0" toLane="0" via=":252041405_1_0" dir="l" state="="/>
    <connection from="23286179#0" to="23283580#0" fromLane="0" toLane="0" via=":252017289_0_0" dir="s" state="M"/>
    <connection from="23286179#0" to="23286179#1" fromLane="0" toLane="0" via=":252017289_1_0" dir="l" state="M"/>
    <connection from="23286179#1" to="23286180" fromLane="0" toLane="0" via=":252046469_0_0" dir="s" state="M"/>
    <connection from="23286179#1" to="23286179#2" fromLane="0" toLane="0" via=":252046469_1_0" dir="l" state="M"/>
    <connection from="23286179#2" to="-23283579#1" fromLane="0" toLane="0" via=":cluster_252046467_252046470_2_0" dir="l" state="M"/>
    <connection from="23286180" to="60909001" fromLane="0" toLane="0" via=":762399659_0_0" dir="t" state="M"/>
    <connection from="23647118" to="8716807#6" fromLane="0" toLane="0" via=":256190118_4_0" dir="r" state="m"/>
    <connection from="23647118" to="-8716807#5" fromLane="0" toLane="0" via=":256190118_5_0" dir="l" state="m"/>
    <connection from="23647126" to="-8716807#5" fromLane="0" toLane="0" via=":256190118_0_0" dir="r" state="m"/>
    <connection from="23647126" to="8716807#6" fromLane="0" toLane="0" via=":256190118_1_0" dir="l" state="m"/>
    <connection from="23648008#0" to="23648008#1" fromLane="0" toLane="0" via=":274333875_6_0" dir="s" state="M"/>
    <connection from="23648008#0" to="25166682#0" fromLane="0" toLane="0" via=":274333875_7_0" dir="l" state="m"/>
    <connection from="23648008#0" to="-23648008#0" fromLane="0" toLane="0" via=":274333875_8_0" dir="t" state="m"/>
    <connection from="23648008#1" to="323450710#0" fromLane="0" toLane="0" via=":3302422976_6_0" dir="r" state="M"/>
    <connection from="23648008#1" to="23648008#2" fromLane="0" toLane="0" via=":3302422976_7_0" dir="s" state="M"/>
    <connection from="23648008#1" to="-23648008#1" fromLane="0" toLane="0" via=":3302422976_8_0" dir="t" state="m"/>
    <connection from="23648008#2" to="225249129#0" fromLane="0" toLane="0" via=":256201389_6_0" tl="256201389" linkIndex="6" dir="s" state="O"/>
    <connection from="23648008#2" to="24487264" fromLane="0" toLane="0" via=":256201389_7_0" tl="256201389" linkIndex="7" dir="l" state="o"/>
    <connection from="23648008#2" to="-23648008#3" fromLane="0" toLane="0" via=":256201389_8_0" tl="256201389" linkIndex="8" dir="t" state="o"/>
    <connection from="23656410#0" to="-309744810#1" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_3_0" dir="r" state="m"/>
    <connection from="23656410#0" to="133081985#0" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_4_0" dir="s" state="m"/>
    <connection from="23656410#0" to="23283435#1" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_5_0" dir="l" state="m"/>
    <connection from="23686088#0" to="23686088#1" fromLane="0" toLane="0" via=":252016281_2_0" dir="s" state="M"/>
    <connection from="23686088#0" to="-23686088#0" fromLane="0" toLane="0" via=":252016281_3_0" dir="t" state="m"/>
    <connection from="23686088#1" to="133081987#0" fromLane="0" toLane="0" via=":26716586_0_0" dir="s" state="M"/>
    <connection from="23686088#1" to="-23686088#1" fromLane="0" toLane="0" via=":26716586_1_0" dir="t" state="m"/>
    <connection from="23840712#0" to="23840712#1" fromLane="0" toLane="0" via=":258346773_0_0" dir="s" state="="/>
    <connection from="23840712#0" to="290365598#0" fromLane="0" toLane="0" via=":258346773_1_0" dir="l" state="="/>
    <connection from="23840712#0" to="-23840712#0" fromLane="0" toLane="0" via=":258346773_2_0" dir="t" state="="/>
    <connection from="23840712#1" to="23840712#4" fromLane="0" toLane="0" via=":258347997_3_0" dir="s" state="="/>
    <connection from="23840712#1" to="23840887#0" fromLane="0" toLane="0" via=":258347997_4_0" dir="l" state="="/>
    <connection from="23840712#1" to="-23840712#3" fromLane="0" toLane="0" via=":258347997_5_0" dir="t" state="="/>
    <connection from="23840712#4" to="22959550#4" fromLane="0" toLane="0" via=":252016273_3_0" dir="r" state="="/>
    <connection from="23840712#4" to="23283470#0" fromLane="0" toLane="0" via=":252016273_4_0" dir="s" state="="/>
    <connection from="23840712#4" to="-23840712#4" fromLane="0" toLane="0" via=":252016273_5_0" dir="t" state="="/>
    <connection from="23840713#0" to="23840971" fromLane="0" toLane="0" via=":cluster_258346775_2665408833_3_0" dir="r" state="="/>
    <connection from="23840713#0" to="23840713#2" fromLane="0" toLane="0" via=":cluster_258346775_2665408833_4_0" dir="s" state="="/>
    <connection from="23840713#0" to="23840972" fromLane="0" toLane="0" via=":cluster_258346775_2665408833_5_0" dir="l" state="="/>
    <connection from="23840713#2" to="23840712#1" fromLane="0" toLane="0" via=":258346773_9_0" dir="r" state="="/>
    <connection from="23840713#2" to="290365598#0" fromLane="0" toLane="0" via=":258346773_10_0" dir="s" state="="/>
    <connection from="23840713#2" to="-23840712#0" fromLane="0" toLane="0" via=":258346773_11_0" dir="l" state="="/>
    <connection from="23840887#0" to="23840887#2" fromLane="0" toLane="0" via=":258348002_2_0" dir="s" state="="/>
    <connection from="23840887#0" to="-23840888#1" fromLane="0" toLane="0" via=":258348002_3_0" dir="l" state="="/>
    <connection from="23840887#2" to="23840887#3" fromLane="0" toLane="0" via=":258348232_2_0" dir="s" state="="/>
    <connection from="23840887#2" to="23840935" fromLane="0" toLane="0" via=":258348232_3_0" dir="l" state="="/>
    <connection from="23840887#3" to="297047310#3" fromLane="0" toLane="0" via=":258347996_4_0" dir="r" state="m"/>
    <connection from="23840887#3" to="-297047310#2" fromLane="0" toLane="0" via=":258347996_5_0" dir="l" state="m"/>
    <connection from="23840888#0" to="-290365598#1" fromLane="0" toLane="0" via=":258346776_0_0" dir="r" state="="/>
    <connection from="23840888#0" to="23840888#1" fromLane="0" toLane="0" via=":258346776_1_0" dir="s" state="="/>
    <connection from="23840888#0" to="-23840888#0" fromLane="0" toLane="0" via=":258346776_2_0" dir="t" state="="/>
    <connection from="23840888#1" to="23840887#2" fromLane="0" toLane="0" via=":258348002_0_0" dir="l" state="="/>
    <connection from="23840888#1" to="-23840888#1" fromLane="0" toLane="0" via=":258348002_1_0" dir="t" state="="/>
    <connection from="23840935" to="-23840935" fromLane="0" toLane="0" via=":258348233_0_0" dir="t" state="M"/>
    <connection from="23840971" to="-23840971" fromLane="0" toLane="0" via=":258348535_0_0" dir="t" state="M"/>
    <connection from="23840972" to="-23840972" fromLane="0" toLane="0" via=":258348534_0_0" dir="t" state="M"/>
    <connection from="24487264" to="-24487264" fromLane="0" toLane="0" via=":266574870_0_0" dir="t" state="M"/>
    <connection from="24610382" to="-24610382" fromLane="0" toLane="0" via=":252016275_0_0" dir="t" state="M"/>
    <connection from="24675285" to="23656410#0" fromLane="0" toLane="0" via=":26718384_0_0" dir="s" state="M"/>
    <connection from="24694889" to="-23283472#2" fromLane="0" toLane="0" via=":252016278_4_0" dir="r" state="="/>
    <connection from="24694889" to="-132042183" fromLane="0" toLane="0" via=":252016278_5_0" dir="s" state="="/>
    <connection from="25166682#0" to="-25166682#0" fromLane="0" toLane="0" via=":274331914_0_0" dir="t" state="M"/>
    <connection from="25168493" to="-194017408#1" fromLane="0" toLane="0" keepClear="0" via=":2340562483_0_0" dir="r" state="M"/>
    <connection from="25168493" to="-25168493" fromLane="0" toLane="0" via=":2340562483_1_0" dir="t" state="m"/>
    <connection from="28675493" to="297047308" fromLane="0" toLane="0" via=":1679948681_0_0" dir="s" state="M"/>
    <connection from="28675493" to="-28675493" fromLane="0" toLane="1" via=":1679948681_1_0" dir="t" state="m"/>
    <connection from="28675494#0" to="297047309#0" fromLane="0" toLane="0" via=":3008854750_0_0" dir="s" state="M"/>
    <connection from="28675494#0" to="-28675494#1" fromLane="0" toLane="1" via=":3008854750_1_0" dir="t" state="m"/>
    <connection from="28675510#0" to="28675510#1" fromLane="0" toLane="0" via=":796761043_2_0" dir="s" state="M"/>
    <connection from="28675510#0" to="-28675510#0" fromLane="0" toLane="0" via=":796761043_3_0" dir="t" state="m"/>
    <connection from="28675510#1" to="23840713#0" fromLane="0" toLane="0" via=":258346770_0_0" dir="r" state="M"/>
    <connection from="28675510#1" to="28675510#4" fromLane="0" toLane="0" via=":258346770_1_0" dir="s" state="M"/>
    <connection from="28675510#1" to="-28675510#3" fromLane="0" toLane="0" via=":258346770_2_0" dir="t" state="m"/>
    <connection from="28675510#4" to="-22917421#14" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_4_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="4" dir="r" state="O"/>
    <connection from="28675510#4" to="28675510#7" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_5_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="5" dir="s" state="O"/>
    <connection from="28675510#4" to="22959475#0" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_6_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="6" dir="l" state="o"/>
    <connection from="28675510#4" to="-28675510#5" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_7_0" tl="cluster_1098574052_1098574061_247379905" linkIndex="7" dir="t" state="o"/>
    <connection from="28675510#7" to="-28675510#11" fromLane="0" toLane="0" via=":294223020_0_0" dir="t" state="M"/>
    <connection from="28691861" to="22959552#5" fromLane="0" toLane="0" via=":315373118_2_0" dir="l" state="="/>
    <connection from="28691861" to="-28691861" fromLane="0" toLane="0" via=":315373118_3_0" dir="t" state="="/>
    <connection from="290365598#0" to="23840888#1" fromLane="0" toLane="0" via=":258346776_6_0" dir="r" state="="/>
    <connection from="290365598#0" to="-23840888#0" fromLane="0" toLane="0" via=":258346776_7_0" dir="l" state="="/>
    <connection from="290365598#0" to="-290365598#1" fromLane="0" toLane="0" via=":258346776_8_0" dir="t" state="="/>
    <connection from="297047308" to="-8716807#6" fromLane="0" toLane="0" via=":62426694_0_0" tl="62426694" linkIndex="0" dir="r" state="O"/>
    <connection from="297047308" to="28675494#0" fromLane="0" toLane="0" via=":62426694_1_0" tl="62426694" linkIndex="1" dir="s" state="O"/>
    <connection from="297047308" to="-297047308" fromLane="0" toLane="0" via=":62426694_2_0" tl="62426694" linkIndex="2" dir="t" state="o"/>
    <connection from="297047309#0" to="-297047309#0" fromLane="0" toLane="0" via=":256189978_0_0" dir="t" state="M"/>
    <connection from="297047310#3" to="22959550#0" fromLane="0" toLane="0" via=":256190139_0_0" dir="r" state="M"/>
    <connection from="297047310#3" to="297047310#4" fromLane="0" toLane="0" via=":256190139_1_0" dir="s" state="M"/>
    <connection from="297047310#3" to="-297047310#3" fromLane="0" toLane="0" via=":256190139_2_0" dir="t" state="m"/>
    <connection from="297047310#4" to="28675493" fromLane="0" toLane="0" via=":280120513_0_0" tl="280120513" linkIndex="0" dir="s" state="O"/>
    <connection from="297047310#4" to="23648008#0" fromLane="0" toLane="0" via=":280120513_1_0" tl="280120513" linkIndex="1" dir="l" state="o"/>
    <connection from="297047310#4" to="-297047307" fromLane="0" toLane="0" via=":280120513_2_0" tl="280120513" linkIndex="2" dir="t" state="o"/>
    <connection from="323416262" to="-353069169#0" fromLane="0" toLane="0" via=":3302156369_0_0" dir="t" state="M"/>
    <connection from="323450710#0" to="-323450710#0" fromLane="0" toLane="0" via=":3302422984_0_0" dir="t" state="M"/>
    <connection from="42925825#0" to="-42925825#2" fromLane="0" toLane="0" via=":247379910_0_0" dir="t" state="M"/>
    <connection from="4936412" to="-4936412" fromLane="0" toLane="0" via=":256490868_0_0" dir="t" state="M"/>
    <connection from="60909001" to="23286179#2" fromLane="0" toLane="0" via=":252046469_2_0" dir="r" state="m"/>
    <connection from="60909001" to="23286180" fromLane="0" toLane="0" via=":252046469_3_0" dir="t" state="m"/>
    <connection from="8716807#0" to="23283470#3" fromLane="0" toLane="0" via=":252016274_6_0" dir="r" state="M"/>
    <connection from="8716807#0" to="8716807#1" fromLane="0" toLane="0" via=":252016274_7_0" dir="s" state="M"/>
    <connection from="8716807#0" to="-8716807#0" fromLane="0" toLane="0" via=":252016274_8_0" dir="t" state="m"/>
    <connection from="8716807#1" to="8716807#5" fromLane="0" toLane="0" via=":247380551_6_0" dir="s" state="M"/>
    <connection from="8716807#1" to="22959552#4" fromLane="0" toLane="0" via=":247380551_7_0" dir="l" state="m"/>
    <connection from="8716807#1" to="-8716807#4" fromLane="0" toLane="0" via=":247380551_8_0" dir="t" state="m"/>
    <connection from="8716807#5" to="8716807#6" fromLane="0" toLane="0" via=":256190118_6_0" dir="s" state="M"/>
    <connection from="8716807#5" to="-8716807#5" fromLane="0" toLane="0" via=":256190118_7_0" dir="t" state="m"/>
    <connection from="8716807#6" to="28675494#0" fromLane="0" toLane="0" via=":62426694_6_0" tl="62426694" linkIndex="6" dir="r" state="o"/>
    <connection from="8716807#6" to="-297047308" fromLane="0" toLane="0" via=":62426694_7_0" tl="62426694" linkIndex="7" dir="l" state="o"/>
    <connection from="8716807#6" to="-8716807#6" fromLane="0" toLane="0" via=":62426694_8_0" tl="62426694" linkIndex="8" dir="t" state="o"/>
    <connection from="8716827#0" to="23283474" fromLane="0" toLane="0" via=":252016280_0_0" dir="l" state="M"/>

    <connection from=":1679948677_0" to="194017408#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1679948681_0" to="297047308" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1679948681_1" to="-28675493" fromLane="0" toLane="1" via=":1679948681_5_0" dir="t" state="m"/>
    <connection from=":1679948681_5" to="-28675493" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1679948681_2" to="-28675493" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1679948681_2" to="-28675493" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1679948681_4" to="297047308" fromLane="0" toLane="0" via=":1679948681_6_0" dir="t" state="m"/>
    <connection from=":1679948681_6" to="297047308" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2340562483_0" to="-194017408#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2340562483_1" to="-25168493" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2340562483_2" to="-25168493" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2340562483_3" to="-194017408#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":247379907_0" to="186623965#17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":247379907_1" to="22917421#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247379907_2" to="-186623965#16" fromLane="0" toLane="1" via=":247379907_18_0" dir="l" state="m"/>
    <connection from=":247379907_18" to="-186623965#16" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":247379907_3" to="-22917421#4" fromLane="0" toLane="0" via=":247379907_19_0" dir="t" state="m"/>
    <connection from=":247379907_19" to="-22917421#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":247379907_4" to="-22917421#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":247379907_5" to="186623965#17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247379907_5" to="186623965#17" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":247379907_7" to="22917421#5" fromLane="0" toLane="0" via=":247379907_20_0" dir="l" state="m"/>
    <connection from=":247379907_20" to="22917421#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":247379907_8" to="-186623965#16" fromLane="0" toLane="1" via=":247379907_21_0" dir="t" state="m"/>
    <connection from=":247379907_21" to="-186623965#16" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":247379907_9" to="-186623965#16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":247379907_10" to="-22917421#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247379907_11" to="186623965#17" fromLane="0" toLane="1" via=":247379907_22_0" dir="l" state="m"/>
    <connection from=":247379907_22" to="186623965#17" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":247379907_12" to="22917421#5" fromLane="0" toLane="0" via=":247379907_23_0" dir="t" state="m"/>
    <connection from=":247379907_23" to="22917421#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":247379907_13" to="22917421#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":247379907_14" to="-186623965#16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247379907_14" to="-186623965#16" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":247379907_16" to="-22917421#4" fromLane="0" toLane="0" via=":247379907_24_0" dir="l" state="m"/>
    <connection from=":247379907_24" to="-22917421#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":247379907_17" to="186623965#17" fromLane="0" toLane="1" via=":247379907_25_0" dir="t" state="m"/>
    <connection from=":247379907_25" to="186623965#17" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":247379910_0" to="-42925825#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":247380547_0" to="22959550#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247380547_1" to="22959550#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":247380550_0" to="22959552#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":247380550_1" to="132042183" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":247380551_0" to="22959552#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":247380551_1" to="-8716807#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247380551_2" to="8716807#5" fromLane="0" toLane="0" via=":247380551_9_0" dir="t" state="m"/>
    <connection from=":247380551_9" to="8716807#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":247380551_3" to="8716807#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":247380551_4" to="22959552#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247380551_5" to="-8716807#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":247380551_6" to="8716807#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247380551_7" to="22959552#4" fromLane="0" toLane="0" via=":247380551_10_0" dir="l" state="m"/>
    <connection from=":247380551_10" to="22959552#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":247380551_8" to="-8716807#4" fromLane="0" toLane="0" via=":247380551_11_0" dir="t" state="m"/>
    <connection from=":247380551_11" to="-8716807#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252015689_0" to="-23283580#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016270_0" to="23283469" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252016270_1" to="23283470#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016270_2" to="23285888#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252016271_0" to="133081985#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252016271_1" to="-133081985#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252016271_2" to="133081985#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016271_3" to="-133081985#0" fromLane="0" toLane="0" via=":252016271_6_0" dir="t" state="m"/>
    <connection from=":252016271_6" to="-133081985#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016271_4" to="-133081985#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016271_5" to="133081985#1" fromLane="0" toLane="0" via=":252016271_7_0" dir="t" state="m"/>
    <connection from=":252016271_7" to="133081985#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016273_0" to="-23840712#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252016273_1" to="22959550#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016273_2" to="23283470#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252016273_3" to="22959550#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252016273_4" to="23283470#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016273_5" to="-23840712#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016274_0" to="-8716807#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252016274_1" to="23283470#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016274_2" to="8716807#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252016274_3" to="-8716807#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016274_4" to="23283470#3" fromLane="0" toLane="0" via=":252016274_9_0" dir="l" state="m"/>
    <connection from=":252016274_9" to="23283470#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252016274_5" to="8716807#1" fromLane="0" toLane="0" via=":252016274_10_0" dir="t" state="m"/>
    <connection from=":252016274_10" to="8716807#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016274_6" to="23283470#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252016274_7" to="8716807#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016274_8" to="-8716807#0" fromLane="0" toLane="0" via=":252016274_11_0" dir="t" state="m"/>
    <connection from=":252016274_11" to="-8716807#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016275_0" to="-24610382" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016277_0" to="24610382" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252016277_1" to="24694889" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252016277_2" to="24694889" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016277_3" to="24610382" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016278_0" to="-23283472#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252016278_1" to="-132042183" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016278_2" to="-132042183" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252016278_3" to="-23283472#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016278_4" to="-23283472#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252016278_5" to="-132042183" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016280_0" to="23283474" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252016281_0" to="23686088#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252016281_1" to="-23686088#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252016281_2" to="23686088#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016281_3" to="-23686088#0" fromLane="0" toLane="0" via=":252016281_6_0" dir="t" state="m"/>
    <connection from=":252016281_6" to="-23686088#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016281_4" to="-23686088#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016281_5" to="23686088#1" fromLane="0" toLane="0" via=":252016281_7_0" dir="t" state="m"/>
    <connection from=":252016281_7" to="23686088#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252016282_0" to="23283472#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252016282_1" to="23283473" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252016282_2" to="23283473" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252016282_3" to="23283472#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252017285_0" to="28675510#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252017285_1" to="23283579#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252017285_2" to="-133081985#1" fromLane="0" toLane="0" via=":252017285_16_0" dir="l" state="m"/>
    <connection from=":252017285_16" to="-133081985#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252017285_3" to="8716807#0" fromLane="0" toLane="0" via=":252017285_17_0" dir="t" state="m"/>
    <connection from=":252017285_17" to="8716807#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252017285_4" to="8716807#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252017285_5" to="28675510#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252017285_6" to="23283579#0" fromLane="0" toLane="0" via=":252017285_18_0" dir="l" state="m"/>
    <connection from=":252017285_18" to="23283579#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252017285_7" to="-133081985#1" fromLane="0" toLane="0" via=":252017285_19_0" dir="t" state="m"/>
    <connection from=":252017285_19" to="-133081985#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252017285_8" to="-133081985#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252017285_9" to="8716807#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252017285_10" to="28675510#0" fromLane="0" toLane="0" via=":252017285_20_0" dir="l" state="m"/>
    <connection from=":252017285_20" to="28675510#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252017285_11" to="23283579#0" fromLane="0" toLane="0" via=":252017285_21_0" dir="t" state="m"/>
    <connection from=":252017285_21" to="23283579#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252017285_12" to="23283579#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252017285_13" to="-133081985#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252017285_14" to="8716807#0" fromLane="0" toLane="0" via=":252017285_22_0" dir="l" state="m"/>
    <connection from=":252017285_22" to="8716807#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252017285_15" to="28675510#0" fromLane="0" toLane="0" via=":252017285_23_0" dir="t" state="m"/>
    <connection from=":252017285_23" to="28675510#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252017289_0" to="23283580#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252017289_1" to="23286179#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252017289_2" to="23286179#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252017289_3" to="23283580#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252041405_0" to="22959552#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252041405_1" to="22959552#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252046468_0" to="23286179#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252046468_1" to="23283579#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252046468_2" to="-23283579#0" fromLane="0" toLane="0" via=":252046468_6_0" dir="t" state="m"/>
    <connection from=":252046468_6" to="-23283579#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252046468_3" to="-23283579#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252046468_4" to="23286179#0" fromLane="0" toLane="0" via=":252046468_7_0" dir="l" state="m"/>
    <connection from=":252046468_7" to="23286179#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252046468_5" to="23283579#1" fromLane="0" toLane="0" via=":252046468_8_0" dir="t" state="m"/>
    <connection from=":252046468_8" to="23283579#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":252046469_0" to="23286180" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":252046469_1" to="23286179#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":252046469_2" to="23286179#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":252046469_3" to="23286180" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":256189976_0" to="22959552#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":256189978_0" to="-297047309#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":256190118_0" to="-8716807#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":256190118_1" to="8716807#6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":256190118_2" to="-8716807#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":256190118_3" to="8716807#6" fromLane="0" toLane="0" via=":256190118_8_0" dir="t" state="m"/>
    <connection from=":256190118_8" to="8716807#6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":256190118_4" to="8716807#6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":256190118_5" to="-8716807#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":256190118_6" to="8716807#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":256190118_7" to="-8716807#5" fromLane="0" toLane="0" via=":256190118_9_0" dir="t" state="m"/>
    <connection from=":256190118_9" to="-8716807#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":256190139_0" to="22959550#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":256190139_1" to="297047310#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":256190139_2" to="-297047310#3" fromLane="0" toLane="0" via=":256190139_6_0" dir="t" state="m"/>
    <connection from=":256190139_6" to="-297047310#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":256190139_3" to="-297047310#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":256190139_4" to="22959550#0" fromLane="0" toLane="0" via=":256190139_7_0" dir="l" state="m"/>
    <connection from=":256190139_7" to="22959550#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":256190139_5" to="297047310#4" fromLane="0" toLane="0" via=":256190139_8_0" dir="t" state="m"/>
    <connection from=":256190139_8" to="297047310#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":256190156_0" to="22959550#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":256190156_1" to="23647126" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":256201389_0" to="-23648008#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":256201389_1" to="225249129#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":256201389_2" to="24487264" fromLane="0" toLane="0" via=":256201389_9_0" dir="t" state="m"/>
    <connection from=":256201389_9" to="24487264" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":256201389_3" to="24487264" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":256201389_4" to="-23648008#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":256201389_5" to="225249129#0" fromLane="0" toLane="0" via=":256201389_10_0" dir="t" state="m"/>
    <connection from=":256201389_10" to="225249129#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":256201389_6" to="225249129#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":256201389_7" to="24487264" fromLane="0" toLane="0" via=":256201389_11_0" dir="l" state="m"/>
    <connection from=":256201389_11" to="24487264" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":256201389_8" to="-23648008#3" fromLane="0" toLane="0" via=":256201389_12_0" dir="t" state="m"/>
    <connection from=":256201389_12" to="-23648008#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":256490868_0" to="-4936412" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258346770_0" to="23840713#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":258346770_1" to="28675510#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258346770_2" to="-28675510#3" fromLane="0" toLane="0" via=":258346770_6_0" dir="t" state="m"/>
    <connection from=":258346770_6" to="-28675510#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258346770_3" to="-28675510#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258346770_4" to="23840713#0" fromLane="0" toLane="0" via=":258346770_7_0" dir="l" state="m"/>
    <connection from=":258346770_7" to="23840713#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258346770_5" to="28675510#4" fromLane="0" toLane="0" via=":258346770_8_0" dir="t" state="m"/>
    <connection from=":258346770_8" to="28675510#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258346772_0" to="23840712#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258346773_0" to="23840712#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258346773_1" to="290365598#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258346773_2" to="-23840712#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258346773_3" to="-23840712#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":258346773_4" to="23840712#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258346773_5" to="290365598#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258346773_6" to="290365598#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":258346773_7" to="-23840712#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258346773_8" to="23840712#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258346773_9" to="23840712#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":258346773_10" to="290365598#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258346773_11" to="-23840712#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258346776_0" to="-290365598#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":258346776_1" to="23840888#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258346776_2" to="-23840888#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258346776_3" to="-23840888#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258346776_4" to="-290365598#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258346776_5" to="23840888#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258346776_6" to="23840888#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":258346776_7" to="-23840888#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258346776_8" to="-290365598#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258347996_0" to="297047310#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258347996_1" to="-297047310#2" fromLane="0" toLane="0" via=":258347996_6_0" dir="t" state="m"/>
    <connection from=":258347996_6" to="-297047310#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258347996_2" to="-297047310#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258347996_3" to="297047310#3" fromLane="0" toLane="0" via=":258347996_7_0" dir="t" state="m"/>
    <connection from=":258347996_7" to="297047310#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258347996_4" to="297047310#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":258347996_5" to="-297047310#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258347997_0" to="23840887#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":258347997_1" to="-23840712#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258347997_2" to="23840712#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258347997_3" to="23840712#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258347997_4" to="23840887#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258347997_5" to="-23840712#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258347999_0" to="23840888#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258348002_0" to="23840887#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258348002_1" to="-23840888#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258348002_2" to="23840887#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258348002_3" to="-23840888#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258348232_0" to="23840887#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258348232_1" to="23840935" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258348232_2" to="23840887#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":258348232_3" to="23840935" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":258348233_0" to="-23840935" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258348534_0" to="-23840972" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258348535_0" to="-23840971" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":258585973_0" to="186623965#9" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":26110729_0" to="186623965#15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26110729_1" to="155600123#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26110729_2" to="-186623965#14" fromLane="0" toLane="1" via=":26110729_18_0" dir="l" state="m"/>
    <connection from=":26110729_18" to="-186623965#14" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":26110729_3" to="42925825#0" fromLane="0" toLane="0" via=":26110729_19_0" dir="t" state="m"/>
    <connection from=":26110729_19" to="42925825#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":26110729_4" to="42925825#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26110729_5" to="186623965#15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26110729_5" to="186623965#15" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":26110729_7" to="155600123#0" fromLane="0" toLane="0" via=":26110729_20_0" dir="l" state="m"/>
    <connection from=":26110729_20" to="155600123#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26110729_8" to="-186623965#14" fromLane="0" toLane="1" via=":26110729_21_0" dir="t" state="m"/>
    <connection from=":26110729_21" to="-186623965#14" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":26110729_9" to="-186623965#14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26110729_10" to="42925825#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26110729_11" to="186623965#15" fromLane="0" toLane="1" via=":26110729_22_0" dir="l" state="m"/>
    <connection from=":26110729_22" to="186623965#15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":26110729_12" to="155600123#0" fromLane="0" toLane="0" via=":26110729_23_0" dir="t" state="m"/>
    <connection from=":26110729_23" to="155600123#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":26110729_13" to="155600123#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26110729_14" to="-186623965#14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26110729_14" to="-186623965#14" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":26110729_16" to="42925825#0" fromLane="0" toLane="0" via=":26110729_24_0" dir="l" state="m"/>
    <connection from=":26110729_24" to="42925825#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26110729_17" to="186623965#15" fromLane="0" toLane="1" via=":26110729_25_0" dir="t" state="m"/>
    <connection from=":26110729_25" to="186623965#15" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":266570009_0" to="-186623965#18" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":266574870_0" to="-24487264" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":26716586_0" to="133081987#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26716586_1" to="-23686088#1" fromLane="0" toLane="0" via=":26716586_5_0" dir="t" state="m"/>
    <connection from=":26716586_5" to="-23686088#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":26716586_2" to="-23686088#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26716586_3" to="-23686088#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26716586_4" to="133081987#0" fromLane="0" toLane="0" via=":26716586_6_0" dir="t" state="m"/>
    <connection from=":26716586_6" to="133081987#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":26718384_0" to="23656410#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":268061678_0" to="22917421#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":274331914_0" to="-25166682#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":274333875_0" to="-23648008#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":274333875_1" to="23648008#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":274333875_2" to="25166682#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":274333875_3" to="25166682#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":274333875_4" to="-23648008#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274333875_5" to="23648008#1" fromLane="0" toLane="0" via=":274333875_9_0" dir="t" state="m"/>
    <connection from=":274333875_9" to="23648008#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":274333875_6" to="23648008#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274333875_7" to="25166682#0" fromLane="0" toLane="0" via=":274333875_10_0" dir="l" state="m"/>
    <connection from=":274333875_10" to="25166682#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":274333875_8" to="-23648008#0" fromLane="0" toLane="0" via=":274333875_11_0" dir="t" state="m"/>
    <connection from=":274333875_11" to="-23648008#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":274353299_0" to="25168493" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":280120513_0" to="28675493" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280120513_1" to="23648008#0" fromLane="0" toLane="0" via=":280120513_9_0" dir="l" state="m"/>
    <connection from=":280120513_9" to="23648008#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":280120513_2" to="-297047307" fromLane="0" toLane="0" via=":280120513_10_0" dir="t" state="m"/>
    <connection from=":280120513_10" to="-297047307" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":280120513_3" to="-297047307" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":280120513_4" to="28675493" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":280120513_5" to="23648008#0" fromLane="0" toLane="0" via=":280120513_11_0" dir="t" state="m"/>
    <connection from=":280120513_11" to="23648008#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":280120513_6" to="23648008#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":280120513_7" to="-297047307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":280120513_8" to="28675493" fromLane="0" toLane="0" via=":280120513_12_0" dir="t" state="m"/>
    <connection from=":280120513_12" to="28675493" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":294223020_0" to="-28675510#11" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3008854750_0" to="297047309#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3008854750_1" to="-28675494#1" fromLane="0" toLane="1" via=":3008854750_5_0" dir="t" state="m"/>
    <connection from=":3008854750_5" to="-28675494#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":3008854750_2" to="-28675494#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3008854750_2" to="-28675494#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3008854750_4" to="297047309#0" fromLane="0" toLane="0" via=":3008854750_6_0" dir="t" state="m"/>
    <connection from=":3008854750_6" to="297047309#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":315372838_0" to="23283470#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":315372838_1" to="28691861" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":315372838_2" to="23283470#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":315372838_3" to="28691861" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":315373118_0" to="22959552#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":315373118_1" to="-28691861" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":315373118_2" to="22959552#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":315373118_3" to="-28691861" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":32319828_0" to="8716827#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":32319828_1" to="23686088#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32319828_2" to="155723703#0" fromLane="0" toLane="0" via=":32319828_8_0" dir="l" state="m"/>
    <connection from=":32319828_8" to="155723703#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":32319828_3" to="4936412" fromLane="0" toLane="0" via=":32319828_9_0" dir="t" state="m"/>
    <connection from=":32319828_9" to="4936412" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":32319828_4" to="155723703#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":32319828_5" to="4936412" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32319828_6" to="8716827#0" fromLane="0" toLane="0" via=":32319828_10_0" dir="l" state="m"/>
    <connection from=":32319828_10" to="8716827#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":32319828_7" to="23686088#0" fromLane="0" toLane="0" via=":32319828_11_0" dir="t" state="m"/>
    <connection from=":32319828_11" to="23686088#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3302156369_0" to="-353069169#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3302422976_0" to="-23648008#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3302422976_1" to="323450710#0" fromLane="0" toLane="0" via=":3302422976_9_0" dir="l" state="m"/>
    <connection from=":3302422976_9" to="323450710#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3302422976_2" to="23648008#2" fromLane="0" toLane="0" via=":3302422976_10_0" dir="t" state="m"/>
    <connection from=":3302422976_10" to="23648008#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3302422976_3" to="23648008#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3302422976_4" to="-23648008#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3302422976_5" to="323450710#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3302422976_6" to="323450710#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3302422976_7" to="23648008#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3302422976_8" to="-23648008#1" fromLane="0" toLane="0" via=":3302422976_11_0" dir="t" state="m"/>
    <connection from=":3302422976_11" to="-23648008#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3302422984_0" to="-323450710#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3329935579_0" to="-22959475#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3588475451_0" to="-225249129#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3588475451_1" to="323416262" fromLane="0" toLane="0" via=":3588475451_9_0" dir="l" state="m"/>
    <connection from=":3588475451_9" to="323416262" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3588475451_2" to="225249129#1" fromLane="0" toLane="0" via=":3588475451_10_0" dir="t" state="m"/>
    <connection from=":3588475451_10" to="225249129#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3588475451_3" to="225249129#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3588475451_4" to="-225249129#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3588475451_5" to="323416262" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3588475451_6" to="323416262" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3588475451_7" to="225249129#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3588475451_8" to="-225249129#0" fromLane="0" toLane="0" via=":3588475451_11_0" dir="t" state="m"/>
    <connection from=":3588475451_11" to="-225249129#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":476189_0" to="133081987#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":476189_1" to="23283436" fromLane="0" toLane="0" via=":476189_6_0" dir="l" state="m"/>
    <connection from=":476189_6" to="23283436" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":476189_2" to="-133081987#2" fromLane="0" toLane="0" via=":476189_7_0" dir="t" state="m"/>
    <connection from=":476189_7" to="-133081987#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":476189_3" to="23283436" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":476189_4" to="-133081987#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":476189_5" to="133081987#3" fromLane="0" toLane="0" via=":476189_8_0" dir="t" state="m"/>
    <connection from=":476189_8" to="133081987#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":62426694_0" to="-8716807#6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":62426694_1" to="28675494#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62426694_2" to="-297047308" fromLane="0" toLane="0" via=":62426694_9_0" dir="t" state="m"/>
    <connection from=":62426694_9" to="-297047308" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":62426694_3" to="-297047308" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62426694_4" to="-8716807#6" fromLane="0" toLane="0" via=":62426694_10_0" dir="l" state="m"/>
    <connection from=":62426694_10" to="-8716807#6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":62426694_5" to="28675494#0" fromLane="0" toLane="0" via=":62426694_11_0" dir="t" state="m"/>
    <connection from=":62426694_11" to="28675494#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":62426694_6" to="28675494#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":62426694_7" to="-297047308" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":62426694_8" to="-8716807#6" fromLane="0" toLane="0" via=":62426694_12_0" dir="t" state="m"/>
    <connection from=":62426694_12" to="-8716807#6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":652791048_0" to="-225249129#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":762399659_0" to="60909001" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":796761043_0" to="28675510#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":796761043_1" to="-28675510#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":796761043_2" to="28675510#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":796761043_3" to="-28675510#0" fromLane="0" toLane="0" via=":796761043_6_0" dir="t" state="m"/>
    <connection from=":796761043_6" to="-28675510#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":796761043_4" to="-28675510#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":796761043_5" to="28675510#1" fromLane="0" toLane="0" via=":796761043_7_0" dir="t" state="m"/>
    <connection from=":796761043_7" to="28675510#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_0" to="28675510#7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_1" to="22959475#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_2" to="-28675510#5" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_16_0" dir="l" state="m"/>
    <connection from=":cluster_1098574052_1098574061_247379905_16" to="-28675510#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_3" to="-22917421#14" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_17_0" dir="t" state="m"/>
    <connection from=":cluster_1098574052_1098574061_247379905_17" to="-22917421#14" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_4" to="-22917421#14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_5" to="28675510#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_6" to="22959475#0" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_18_0" dir="l" state="m"/>
    <connection from=":cluster_1098574052_1098574061_247379905_18" to="22959475#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_7" to="-28675510#5" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_19_0" dir="t" state="m"/>
    <connection from=":cluster_1098574052_1098574061_247379905_19" to="-28675510#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_8" to="-28675510#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_9" to="-22917421#14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_10" to="28675510#7" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_20_0" dir="l" state="m"/>
    <connection from=":cluster_1098574052_1098574061_247379905_20" to="28675510#7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_11" to="22959475#0" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_21_0" dir="t" state="m"/>
    <connection from=":cluster_1098574052_1098574061_247379905_21" to="22959475#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_12" to="22959475#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_13" to="-28675510#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_14" to="-22917421#14" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_22_0" dir="l" state="m"/>
    <connection from=":cluster_1098574052_1098574061_247379905_22" to="-22917421#14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_1098574052_1098574061_247379905_15" to="28675510#7" fromLane="0" toLane="0" via=":cluster_1098574052_1098574061_247379905_23_0" dir="t" state="m"/>
    <connection from=":cluster_1098574052_1098574061_247379905_23" to="28675510#7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_252046467_252046470_0" to="-23283579#1" fromLane="0" toLane="0" via=":cluster_252046467_252046470_3_0" dir="t" state="m"/>
    <connection from=":cluster_252046467_252046470_3" to="-23283579#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_252046467_252046470_1" to="-23283579#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_252046467_252046470_2" to="-23283579#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_258346775_2665408833_0" to="23840713#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_258346775_2665408833_1" to="23840972" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_258346775_2665408833_2" to="23840971" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_258346775_2665408833_3" to="23840971" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_258346775_2665408833_4" to="23840713#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_258346775_2665408833_5" to="23840972" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_258346775_2665408833_6" to="23840971" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_258346775_2665408833_7" to="23840713#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_258346775_2665408833_8" to="23840972" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_0" to="133081985#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_1" to="23283435#1" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_9_0" dir="l" state="m"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_9" to="23283435#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_2" to="-309744810#1" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_10_0" dir="t" state="m"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_10" to="-309744810#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_3" to="-309744810#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_4" to="133081985#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_5" to="23283435#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_6" to="23283435#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_7" to="-309744810#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_8" to="133081985#0" fromLane="0" toLane="0" via=":cluster_26718385_738066527_738066531_738066575_11_0" dir="t" state="m"/>
    <connection from=":cluster_26718385_738066527_738066531_738066575_11" to="133081985#0" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
