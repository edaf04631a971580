<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2021-05-28 08:43:00 by Eclipse SUMO netedit Version 1.9.1
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="C:\Users\James\Dropbox\MATraffic\environments\ingolstadt7\ingolstadt7.net.xml"/>
    </input>

    <output>
        <output-file value="C:\Users\James\Dropbox\MATraffic\environments\ingolstadt1\ingolstadt1.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
        <lefthand value="false"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.limit-turn-speed value="5.5"/>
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

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-464198.88,-4952821.58" convBoundary="212893.09,451293.39,213035.92,451601.45" origBoundary="8.520516,43.618350,29.768112,49.031374" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.bridleway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.bus_guideway" priority="1" numLanes="1" speed="27.78" allow="bus" oneway="1"/>
    <type id="highway.cycleway" priority="1" numLanes="1" speed="8.33" allow="bicycle" oneway="1" width="1.00"/>
    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.ford" priority="1" numLanes="1" speed="2.78" allow="army" oneway="1"/>
    <type id="highway.living_street" priority="3" numLanes="1" speed="2.78" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.motorway" priority="13" numLanes="2" speed="44.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="12" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.path" priority="1" numLanes="1" speed="2.78" allow="pedestrian bicycle" oneway="1" width="2.00"/>
    <type id="highway.pedestrian" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.primary" priority="9" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.primary_link" priority="8" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.raceway" priority="14" numLanes="2" speed="83.33" allow="vip" oneway="1"/>
    <type id="highway.residential" priority="4" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.secondary" priority="7" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.secondary_link" priority="6" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.service" priority="2" numLanes="1" speed="5.56" allow="pedestrian delivery bicycle" oneway="1"/>
    <type id="highway.stairs" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.step" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.steps" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.tertiary" priority="6" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.tertiary_link" priority="5" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.track" priority="1" numLanes="1" speed="5.56" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.trunk" priority="11" numLanes="2" speed="27.78" disallow="pedestrian bicycle tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.trunk_link" priority="10" numLanes="1" speed="22.22" disallow="pedestrian bicycle tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.unclassified" priority="5" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="highway.unsurfaced" priority="1" numLanes="1" speed="8.33" disallow="tram rail_urban rail rail_electric ship" oneway="1"/>
    <type id="railway.light_rail" priority="18" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.preserved" priority="15" numLanes="1" speed="27.78" allow="rail" oneway="1"/>
    <type id="railway.rail" priority="19" numLanes="1" speed="83.33" allow="rail rail_electric" oneway="1"/>
    <type id="railway.subway" priority="17" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.tram" priority="16" numLanes="1" speed="13.89" allow="tram" oneway="1"/>

    <edge id=":1200363973_0" function="internal">
        <lane id=":1200363973_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.10" shape="213003.70,451489.81 213004.11,451491.98 213005.19,451493.29 213006.36,451494.60 213007.03,451496.77"/>
        <lane id=":1200363973_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.10" shape="213000.51,451489.68 213000.91,451491.96 213001.99,451493.35 213003.16,451494.74 213003.84,451497.02"/>
        <lane id=":1200363973_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.10" shape="213000.51,451489.68 213000.42,451491.93 213000.41,451493.48 213000.48,451495.02 213000.64,451497.27"/>
        <lane id=":1200363973_0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.10" shape="213000.51,451489.68 212999.91,451492.09 212998.79,451493.60 212997.77,451495.11 212997.45,451497.52"/>
    </edge>
    <edge id=":cluster_1041665560_1641678966_0" function="internal">
        <lane id=":cluster_1041665560_1641678966_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.56" length="5.37" shape="212975.21,451421.77 212973.98,451427.00"/>
    </edge>
    <edge id=":cluster_1526094852_194342371_0" function="internal">
        <lane id=":cluster_1526094852_194342371_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.37" shape="212972.13,451456.94 212963.15,451454.27"/>
    </edge>
    <edge id=":cluster_1526094852_194342371_1" function="internal">
        <lane id=":cluster_1526094852_194342371_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.56" length="8.96" shape="212969.96,451443.86 212969.71,451446.35 212970.27,451448.33 212971.64,451449.80 212973.82,451450.77"/>
    </edge>
    <edge id=":cluster_1526094852_194342371_2" function="internal">
        <lane id=":cluster_1526094852_194342371_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.62" length="13.49" shape="212969.96,451443.86 212968.49,451448.90 212966.86,451452.31 212965.09,451454.10 212963.15,451454.27"/>
    </edge>
    <edge id=":cluster_1526094852_194342371_3" function="internal">
        <lane id=":cluster_1526094852_194342371_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.17" shape="212965.09,451448.17 212973.82,451450.77"/>
        <lane id=":cluster_1526094852_194342371_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.17" shape="212964.12,451451.22 212972.98,451453.85"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_0" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.95" shape="213007.79,451453.44 213007.05,451457.73 213006.19,451460.62 213005.36,451463.50 213004.73,451467.80"/>
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.95" shape="213004.65,451452.70 213003.90,451457.13 213003.02,451460.10 213002.19,451463.08 213001.54,451467.52"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_2" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="10.12" length="12.87" shape="213001.51,451451.95 212999.42,451457.98 212995.11,451460.77 212993.76,451460.81"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_8" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="10.12" length="13.19" shape="212993.76,451460.81 212988.80,451460.98 212980.75,451459.29"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_3" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.46" length="9.14" shape="212982.43,451453.11 212984.93,451453.43 212986.91,451452.85 212988.35,451451.39 212989.27,451449.05"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_4" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.00" length="23.95" shape="212981.59,451456.20 212990.51,451459.00 212996.81,451461.82 213000.49,451464.66 213001.54,451467.52"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_5" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.50" length="10.85" shape="212987.75,451466.31 212987.51,451464.01 212986.27,451462.07 212984.01,451460.50 212980.75,451459.29"/>
    </edge>
    <edge id=":cluster_274083968_cluster_1200364014_1200364088_6" function="internal">
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.98" shape="212987.75,451466.31 212988.59,451461.31 212989.68,451457.99 212990.96,451454.70 212992.38,451449.79"/>
        <lane id=":cluster_274083968_cluster_1200364014_1200364088_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.98" shape="212990.93,451466.59 212991.76,451461.72 212992.84,451458.50 212994.11,451455.30 212995.49,451450.53"/>
    </edge>

    <edge id="-164051413" from="cluster_274083968_cluster_1200364014_1200364088" to="cluster_1526094852_194342371" priority="6" type="highway.tertiary" shape="212983.02,451458.25 212968.39,451454.26">
        <lane id="-164051413_0" index="0" allow="pedestrian" speed="13.89" length="8.93" width="2.00" shape="212980.06,451461.80 212971.45,451459.45"/>
        <lane id="-164051413_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.93" shape="212980.75,451459.29 212972.13,451456.94"/>
    </edge>
    <edge id="-653473569#5" from="cluster_1526094852_194342371" to="274041341" priority="6" type="highway.tertiary" shape="212968.39,451454.26 212933.48,451443.16 212893.09,451433.20">
        <lane id="-653473569#5_0" index="0" allow="pedestrian" speed="13.89" length="73.05" width="2.00" shape="212962.36,451456.75 212932.34,451447.20 212892.08,451437.28"/>
        <lane id="-653473569#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.05" shape="212963.15,451454.27 212933.05,451444.70 212892.71,451434.75"/>
    </edge>
    <edge id="104010354" from="1200363969" to="cluster_274083968_cluster_1200364014_1200364088" priority="7" type="highway.secondary" spreadType="center" shape="212988.39,451522.47 212987.97,451518.88 212986.54,451506.43 212986.13,451492.17 212986.93,451477.51 212988.20,451467.67 212989.11,451459.40">
        <lane id="104010354_0" index="0" allow="pedestrian" speed="13.89" length="56.41" width="2.00" shape="212985.21,451522.84 212984.79,451519.25 212983.35,451506.66 212982.93,451492.13 212983.74,451477.22 212985.02,451467.29 212985.16,451466.09"/>
        <lane id="104010354_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="56.41" shape="212987.79,451522.54 212987.37,451518.95 212985.94,451506.47 212985.53,451492.16 212986.33,451477.46 212987.60,451467.60 212987.75,451466.31"/>
        <lane id="104010354_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="56.41" shape="212990.97,451522.17 212990.55,451518.58 212989.14,451506.24 212988.73,451492.20 212989.52,451477.75 212990.78,451467.98 212990.93,451466.59"/>
    </edge>
    <edge id="104010475#0" from="cluster_274083968_cluster_1200364014_1200364088" to="1200363973" priority="7" type="highway.secondary" spreadType="center" shape="213004.75,451460.73 213004.00,451469.28 213003.54,451479.21 213002.95,451493.49">
        <lane id="104010475#0_0" index="0" allow="pedestrian" speed="13.89" length="22.04" width="2.00" shape="213007.32,451468.03 213007.19,451469.49 213006.74,451479.35 213006.30,451489.92"/>
        <lane id="104010475#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="22.04" shape="213004.73,451467.80 213004.60,451469.32 213004.14,451479.24 213003.70,451489.81"/>
        <lane id="104010475#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="22.04" shape="213001.54,451467.52 213001.41,451469.11 213000.94,451479.10 213000.51,451489.68"/>
    </edge>
    <edge id="104012170" from="1200363973" to="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" priority="7" type="highway.secondary" spreadType="center" shape="213002.95,451493.37 213005.30,451523.62 213012.04,451545.24">
        <lane id="104012170_0" index="0" allow="pedestrian" speed="13.89" length="109.94" width="2.00" shape="213009.62,451496.57 213011.62,451522.40 213036.24,451601.35"/>
        <lane id="104012170_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="109.94" shape="213007.03,451496.77 213009.06,451522.90 213033.75,451602.13"/>
        <lane id="104012170_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="109.94" shape="213003.84,451497.02 213005.89,451523.51 213030.70,451603.08"/>
        <lane id="104012170_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="109.94" shape="213000.64,451497.27 213002.73,451524.11 213027.64,451604.03"/>
        <lane id="104012170_4" index="4" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="109.94" shape="212997.45,451497.52 212999.57,451524.72 213024.59,451604.98"/>
    </edge>
    <edge id="124812857#0" from="cluster_274083968_cluster_1200364014_1200364088" to="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" priority="7" type="highway.secondary" spreadType="center" shape="212989.13,451459.28 212994.06,451438.24 212998.98,451414.83 213006.48,451381.09 213021.86,451309.13">
        <lane id="124812857#0_0" index="0" allow="pedestrian" speed="13.89" length="143.49" width="2.00" shape="212986.74,451448.45 212989.37,451437.20 212994.29,451413.82 213001.79,451380.07 213017.13,451308.30"/>
        <lane id="124812857#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.49" shape="212989.27,451449.05 212991.91,451437.76 212996.83,451414.37 213004.33,451380.62 213019.67,451308.86"/>
        <lane id="124812857#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.49" shape="212992.38,451449.79 212995.04,451438.46 212999.96,451415.04 213007.46,451381.30 213022.79,451309.54"/>
        <lane id="124812857#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.49" shape="212995.49,451450.53 212998.16,451439.15 213003.09,451415.72 213010.58,451381.98 213025.92,451310.23"/>
    </edge>
    <edge id="164051413" from="cluster_1526094852_194342371" to="cluster_274083968_cluster_1200364014_1200364088" priority="6" type="highway.tertiary" shape="212968.39,451454.26 212983.02,451458.25">
        <lane id="164051413_0" index="0" allow="pedestrian" speed="13.89" length="8.93" width="2.00" shape="212974.50,451448.26 212983.12,451450.61"/>
        <lane id="164051413_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.93" shape="212973.82,451450.77 212982.43,451453.11"/>
        <lane id="164051413_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="8.93" shape="212972.98,451453.85 212981.59,451456.20"/>
    </edge>
    <edge id="201963537#1" from="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" to="cluster_274083968_cluster_1200364014_1200364088" priority="7" type="highway.secondary" spreadType="center" shape="213035.76,451312.39 213021.61,451376.80 213013.79,451412.34 213008.35,451437.63 213005.86,451450.90 213004.74,451460.75">
        <lane id="201963537#1_0" index="0" allow="pedestrian" speed="13.89" length="143.76" width="2.00" shape="213040.45,451313.42 213026.30,451377.83 213018.48,451413.36 213013.06,451438.58 213010.61,451451.61 213010.33,451454.04"/>
        <lane id="201963537#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.76" shape="213037.91,451312.86 213023.76,451377.27 213015.94,451412.81 213010.51,451438.06 213008.04,451451.23 213007.79,451453.44"/>
        <lane id="201963537#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.76" shape="213034.78,451312.18 213020.63,451376.59 213012.81,451412.13 213007.37,451437.43 213004.87,451450.75 213004.65,451452.70"/>
        <lane id="201963537#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="143.76" shape="213031.66,451311.49 213017.51,451375.90 213009.69,451411.45 213004.23,451436.80 213001.70,451450.27 213001.51,451451.95"/>
    </edge>
    <edge id="25149219#1" from="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" to="cluster_1041665560_1641678966" priority="2" type="highway.service" spreadType="center" shape="213016.50,451293.66 213009.91,451293.39 213006.92,451294.30 213003.42,451297.49 213001.25,451303.01 213000.94,451308.09 213001.65,451312.63 212999.88,451322.20 212976.18,451422.00">
        <lane id="25149219#1_0" index="0" allow="pedestrian" speed="5.56" length="141.96" width="2.00" shape="213016.43,451295.26 213010.12,451295.00 213007.73,451295.73 213004.77,451298.42 213002.83,451303.36 213002.55,451308.01 213003.27,451312.65 213001.45,451322.53 212977.74,451422.37"/>
        <lane id="25149219#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.56" length="141.96" shape="213016.54,451292.66 213009.78,451292.38 213006.41,451293.41 213002.57,451296.91 213000.26,451302.79 212999.94,451308.14 213000.64,451312.62 212998.90,451321.99 212975.21,451421.77"/>
    </edge>
    <edge id="391891458#0" from="cluster_1041665560_1641678966" to="cluster_1526094852_194342371" priority="2" type="highway.service" spreadType="center" shape="212974.95,451427.23 212970.76,451444.81">
        <lane id="391891458#0_0" index="0" allow="pedestrian" speed="5.56" length="17.33" width="2.00" shape="212976.51,451427.60 212972.49,451444.46"/>
        <lane id="391891458#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.56" length="17.33" shape="212973.98,451427.00 212969.96,451443.86"/>
    </edge>
    <edge id="653473569#5" from="274041341" to="cluster_1526094852_194342371" priority="6" type="highway.tertiary" shape="212893.09,451433.20 212933.48,451443.16 212968.39,451454.26">
        <lane id="653473569#5_0" index="0" allow="pedestrian" speed="13.89" length="73.55" width="2.00" shape="212894.86,451426.02 212935.49,451436.03 212965.88,451445.70"/>
        <lane id="653473569#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.55" shape="212894.24,451428.54 212934.78,451438.54 212965.09,451448.17"/>
        <lane id="653473569#5_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="73.55" shape="212893.47,451431.65 212933.91,451441.62 212964.12,451451.22"/>
    </edge>

    <tlLogic id="gneJ207" type="static" programID="0" offset="0">
        <phase duration="38" state="GGgGrGGG"/>
        <phase duration="3"  state="yygyryyy"/>
        <phase duration="6"  state="GGGrrrrr"/>
        <phase duration="3"  state="yyyrrrrr"/>
        <phase duration="37" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyyrr"/>
    </tlLogic>

    <junction id="1200363969" type="dead_end" x="212989.38" y="451522.35" incLanes="" intLanes="" shape="212992.56,451521.98 212984.22,451522.95"/>
    <junction id="1200363973" type="priority" x="213001.95" y="451493.45" incLanes="104010475#0_0 104010475#0_1 104010475#0_2" intLanes=":1200363973_0_0 :1200363973_0_1 :1200363973_0_2 :1200363973_0_3" shape="212995.86,451497.64 213010.61,451496.49 213009.60,451493.99 213008.79,451493.23 213008.03,451492.47 213007.47,451491.46 213007.30,451489.96 212998.91,451489.61 212997.96,451492.65 212997.19,451493.63 212996.46,451494.61 212995.96,451495.86">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="274041341" type="dead_end" x="212893.09" y="451433.20" incLanes="-653473569#5_0 -653473569#5_1" intLanes="" shape="212893.09,451433.20 212891.84,451438.25 212893.09,451433.20"/>
    <junction id="cluster_1041665560_1641678966" type="priority" x="212975.57" y="451424.61" incLanes="25149219#1_0 25149219#1_1" intLanes=":cluster_1041665560_1641678966_0_0" shape="212978.71,451422.60 212973.65,451421.40 212972.42,451426.63 212977.48,451427.83">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="cluster_1041665625_cluster_1387938793_1387938796_cluster_1757124361_1757124367_32564126" type="dead_end" x="213023.53" y="451299.65" incLanes="124812857#0_0 124812857#0_1 124812857#0_2 124812857#0_3" intLanes="" shape="213016.61,451291.06 213016.39,451296.26 213017.37,451297.61 213017.47,451299.26 213017.29,451301.55 213016.86,451304.50 213016.15,451308.08 213041.42,451313.63 213042.04,451307.07 213040.75,451301.63 213037.57,451297.31 213032.48,451294.11 213025.49,451292.03" fringe="outer"/>
    <junction id="cluster_1526094852_194342371" type="priority" x="212969.58" y="451449.54" incLanes="-164051413_0 -164051413_1 391891458#0_0 391891458#0_1 653473569#5_0 653473569#5_1 653473569#5_2" intLanes=":cluster_1526094852_194342371_0_0 :cluster_1526094852_194342371_1_0 :cluster_1526094852_194342371_2_0 :cluster_1526094852_194342371_3_0 :cluster_1526094852_194342371_3_1" shape="212971.19,451460.41 212974.77,451447.29 212973.82,451446.78 212973.54,451446.40 212973.38,451445.92 212973.36,451445.35 212973.46,451444.70 212968.40,451443.49 212967.96,451444.44 212967.63,451444.71 212967.22,451444.86 212966.74,451444.87 212966.18,451444.74 212962.06,451457.70">
        <request index="0" response="00000" foes="00100" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="11001" foes="11001" cont="0"/>
        <request index="3" response="00000" foes="00110" cont="0"/>
        <request index="4" response="00000" foes="00110" cont="0"/>
    </junction>
    <junction id="cluster_274083968_cluster_1200364014_1200364088" type="traffic_light" x="212989.97" y="451459.17" incLanes="201963537#1_0 201963537#1_1 201963537#1_2 201963537#1_3 164051413_0 164051413_1 164051413_2 104010354_0 104010354_1 104010354_2" intLanes=":cluster_274083968_cluster_1200364014_1200364088_0_0 :cluster_274083968_cluster_1200364014_1200364088_0_1 :cluster_274083968_cluster_1200364014_1200364088_8_0 :cluster_274083968_cluster_1200364014_1200364088_3_0 :cluster_274083968_cluster_1200364014_1200364088_4_0 :cluster_274083968_cluster_1200364014_1200364088_5_0 :cluster_274083968_cluster_1200364014_1200364088_6_0 :cluster_274083968_cluster_1200364014_1200364088_6_1" shape="213011.31,451454.28 212985.76,451448.22 212985.30,451449.24 212984.94,451449.55 212984.50,451449.72 212983.98,451449.75 212983.38,451449.64 212979.80,451462.76 212982.32,451463.68 212983.18,451464.20 212983.77,451464.75 212984.10,451465.36 212984.16,451466.00 213008.32,451468.12 213008.70,451465.13 213009.19,451462.96 213009.75,451461.19 213010.32,451459.42 213010.86,451457.26">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11100000" foes="11110000" cont="1"/>
        <request index="3" response="00000000" foes="00000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000100" cont="0"/>
        <request index="6" response="00000000" foes="00010100" cont="0"/>
        <request index="7" response="00000000" foes="00010100" cont="0"/>
    </junction>
    <junction id="cluster_306484187_cluster_1200363791_1200363826_1200363834_1200363898_1200363927_1200363938_1200363947_1200364074_1200364103_1507566554_1507566556_255882157_306484190" type="dead_end" x="213035.92" y="451601.45" incLanes="104012170_0 104012170_1 104012170_2 104012170_3 104012170_4" intLanes="" shape="213037.19,451601.05 213023.06,451605.46" fringe="outer"/>

    <junction id=":cluster_274083968_cluster_1200364014_1200364088_8_0" type="internal" x="212993.76" y="451460.81" incLanes=":cluster_274083968_cluster_1200364014_1200364088_2_0 104010354_1 104010354_2" intLanes=":cluster_274083968_cluster_1200364014_1200364088_4_0 :cluster_274083968_cluster_1200364014_1200364088_5_0 :cluster_274083968_cluster_1200364014_1200364088_6_0 :cluster_274083968_cluster_1200364014_1200364088_6_1"/>

    <connection from="-164051413" to="-653473569#5" fromLane="1" toLane="1" via=":cluster_1526094852_194342371_0_0" dir="s" state="M"/>
    <connection from="104010354" to="-164051413" fromLane="1" toLane="1" via=":cluster_274083968_cluster_1200364014_1200364088_5_0" tl="gneJ207" linkIndex="5" dir="r" state="O"/>
    <connection from="104010354" to="124812857#0" fromLane="1" toLane="2" via=":cluster_274083968_cluster_1200364014_1200364088_6_0" tl="gneJ207" linkIndex="6" dir="s" state="O"/>
    <connection from="104010354" to="124812857#0" fromLane="2" toLane="3" via=":cluster_274083968_cluster_1200364014_1200364088_6_1" tl="gneJ207" linkIndex="7" dir="s" state="O"/>
    <connection from="104010475#0" to="104012170" fromLane="1" toLane="1" via=":1200363973_0_0" dir="s" state="M"/>
    <connection from="104010475#0" to="104012170" fromLane="2" toLane="2" via=":1200363973_0_1" dir="s" state="M"/>
    <connection from="104010475#0" to="104012170" fromLane="2" toLane="3" via=":1200363973_0_2" dir="s" state="M"/>
    <connection from="104010475#0" to="104012170" fromLane="2" toLane="4" via=":1200363973_0_3" dir="s" state="M"/>
    <connection from="164051413" to="124812857#0" fromLane="1" toLane="1" via=":cluster_274083968_cluster_1200364014_1200364088_3_0" tl="gneJ207" linkIndex="3" dir="r" state="O"/>
    <connection from="164051413" to="104010475#0" fromLane="2" toLane="2" via=":cluster_274083968_cluster_1200364014_1200364088_4_0" tl="gneJ207" linkIndex="4" dir="l" state="o"/>
    <connection from="201963537#1" to="104010475#0" fromLane="1" toLane="1" via=":cluster_274083968_cluster_1200364014_1200364088_0_0" tl="gneJ207" linkIndex="0" dir="s" state="O"/>
    <connection from="201963537#1" to="104010475#0" fromLane="2" toLane="2" via=":cluster_274083968_cluster_1200364014_1200364088_0_1" tl="gneJ207" linkIndex="1" dir="s" state="O"/>
    <connection from="201963537#1" to="-164051413" fromLane="3" toLane="1" via=":cluster_274083968_cluster_1200364014_1200364088_2_0" tl="gneJ207" linkIndex="2" dir="l" state="o"/>
    <connection from="25149219#1" to="391891458#0" fromLane="1" toLane="1" via=":cluster_1041665560_1641678966_0_0" dir="s" state="M"/>
    <connection from="391891458#0" to="164051413" fromLane="1" toLane="1" via=":cluster_1526094852_194342371_1_0" dir="r" state="m"/>
    <connection from="391891458#0" to="-653473569#5" fromLane="1" toLane="1" via=":cluster_1526094852_194342371_2_0" dir="l" state="m"/>
    <connection from="653473569#5" to="164051413" fromLane="1" toLane="1" via=":cluster_1526094852_194342371_3_0" dir="s" state="M"/>
    <connection from="653473569#5" to="164051413" fromLane="2" toLane="2" via=":cluster_1526094852_194342371_3_1" dir="s" state="M"/>

    <connection from=":1200363973_0" to="104012170" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200363973_0" to="104012170" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1200363973_0" to="104012170" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1200363973_0" to="104012170" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":cluster_1041665560_1641678966_0" to="391891458#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1526094852_194342371_0" to="-653473569#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1526094852_194342371_1" to="164051413" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_1526094852_194342371_2" to="-653473569#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_1526094852_194342371_3" to="164051413" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1526094852_194342371_3" to="164051413" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_0" to="104010475#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_0" to="104010475#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_2" to="-164051413" fromLane="0" toLane="1" via=":cluster_274083968_cluster_1200364014_1200364088_8_0" dir="l" state="m"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_8" to="-164051413" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_3" to="124812857#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_4" to="104010475#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_5" to="-164051413" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_6" to="124812857#0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_274083968_cluster_1200364014_1200364088_6" to="124812857#0" fromLane="1" toLane="3" dir="s" state="M"/>

</net>
