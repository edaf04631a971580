<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 5/27/2021 11:41:22 AM by Eclipse SUMO netedit Version 1.9.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="C:\Users\James\Desktop\cologne\cologne1.net.xml"/>
    </input>

    <output>
        <output-file value="C:\Users\James\Desktop\cologne\cologne1.net.xml"/>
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

    <location netOffset="-342498.65,-5630866.92" convBoundary="11543.90,13228.14,12159.14,13425.53" origBoundary="6.166558,50.735925,7.295276,51.840721" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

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

    <edge id=":360130_0" function="internal">
        <lane id=":360130_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="11723.75,13313.38 11722.75,13312.34 11722.53,13311.48 11723.09,13310.78 11724.43,13310.26"/>
    </edge>
    <edge id=":364075_0" function="internal">
        <lane id=":364075_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="7.90" shape="11759.26,13376.54 11761.55,13376.50 11763.41,13375.94 11764.85,13374.87 11765.86,13373.29"/>
    </edge>
    <edge id=":364075_1" function="internal">
        <lane id=":364075_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="8.98" shape="11762.39,13381.62 11765.86,13373.29"/>
        <lane id=":364075_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="8.98" shape="11765.36,13382.82 11768.79,13374.58"/>
    </edge>
    <edge id=":cluster_309733003_3214708408_3214708428_3259525887_3259525888_357183_0" function="internal">
        <lane id=":cluster_309733003_3214708408_3214708428_3259525887_3259525888_357183_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.67" shape="12158.52,13367.46 12159.22,13368.72 12159.21,13369.62 12158.49,13370.14 12157.05,13370.30"/>
    </edge>
    <edge id=":cluster_357187_359543_0" function="internal">
        <lane id=":cluster_357187_359543_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="10.87" shape="11811.52,13336.24 11808.77,13336.07 11806.49,13336.89 11804.67,13338.71 11803.31,13341.52"/>
    </edge>
    <edge id=":cluster_357187_359543_1" function="internal">
        <lane id=":cluster_357187_359543_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="33.54" shape="11811.52,13336.24 11778.79,13328.84"/>
        <lane id=":cluster_357187_359543_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="33.54" shape="11812.22,13333.12 11779.52,13325.73"/>
    </edge>
    <edge id=":cluster_357187_359543_3" function="internal">
        <lane id=":cluster_357187_359543_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="8.62" shape="11812.22,13333.12 11805.29,13330.36 11804.34,13329.70"/>
    </edge>
    <edge id=":cluster_357187_359543_4" function="internal">
        <lane id=":cluster_357187_359543_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="11812.22,13333.12 11811.23,13332.08 11811.01,13331.21"/>
    </edge>
    <edge id=":cluster_357187_359543_20" function="internal">
        <lane id=":cluster_357187_359543_20_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="19.58" shape="11804.34,13329.70 11798.59,13325.70 11793.93,13320.19 11793.11,13314.89"/>
    </edge>
    <edge id=":cluster_357187_359543_21" function="internal">
        <lane id=":cluster_357187_359543_21_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="11811.01,13331.21 11811.58,13330.52 11812.93,13330.00"/>
    </edge>
    <edge id=":cluster_357187_359543_5" function="internal">
        <lane id=":cluster_357187_359543_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="9.07" shape="11809.77,13320.15 11809.33,13322.61 11809.82,13324.55 11811.26,13325.98 11813.63,13326.88"/>
    </edge>
    <edge id=":cluster_357187_359543_6" function="internal">
        <lane id=":cluster_357187_359543_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="22.37" shape="11809.77,13320.15 11803.31,13341.52"/>
        <lane id=":cluster_357187_359543_6_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="22.37" shape="11806.72,13319.18 11800.23,13340.63"/>
    </edge>
    <edge id=":cluster_357187_359543_8" function="internal">
        <lane id=":cluster_357187_359543_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="19.63" shape="11806.72,13319.18 11803.51,13324.09 11797.91,13326.81 11790.39,13327.33"/>
    </edge>
    <edge id=":cluster_357187_359543_9" function="internal">
        <lane id=":cluster_357187_359543_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="18.11" shape="11806.72,13319.18 11801.71,13323.22 11797.77,13323.84 11794.90,13321.07 11793.87,13317.52"/>
    </edge>
    <edge id=":cluster_357187_359543_22" function="internal">
        <lane id=":cluster_357187_359543_22_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="11.00" shape="11790.39,13327.33 11789.91,13327.36 11779.52,13325.73"/>
    </edge>
    <edge id=":cluster_357187_359543_23" function="internal">
        <lane id=":cluster_357187_359543_23_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="2.74" shape="11793.87,13317.52 11793.11,13314.89"/>
    </edge>
    <edge id=":cluster_357187_359543_10" function="internal">
        <lane id=":cluster_357187_359543_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="11.86" shape="11780.98,13319.50 11784.01,13319.73 11786.54,13318.88 11788.55,13316.94 11790.06,13313.93"/>
    </edge>
    <edge id=":cluster_357187_359543_11" function="internal">
        <lane id=":cluster_357187_359543_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="33.48" shape="11780.98,13319.50 11813.63,13326.88"/>
        <lane id=":cluster_357187_359543_11_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="33.48" shape="11780.25,13322.61 11812.93,13330.00"/>
    </edge>
    <edge id=":cluster_357187_359543_13" function="internal">
        <lane id=":cluster_357187_359543_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="8.76" shape="11780.25,13322.61 11787.32,13325.43 11788.28,13326.07"/>
    </edge>
    <edge id=":cluster_357187_359543_14" function="internal">
        <lane id=":cluster_357187_359543_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="11780.25,13322.61 11781.24,13323.67 11781.45,13324.54"/>
    </edge>
    <edge id=":cluster_357187_359543_24" function="internal">
        <lane id=":cluster_357187_359543_24_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="19.77" shape="11788.28,13326.07 11794.27,13330.09 11799.21,13335.52 11800.23,13340.63"/>
    </edge>
    <edge id=":cluster_357187_359543_25" function="internal">
        <lane id=":cluster_357187_359543_25_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.34" shape="11781.45,13324.54 11780.87,13325.22 11779.52,13325.73"/>
    </edge>
    <edge id=":cluster_357187_359543_15" function="internal">
        <lane id=":cluster_357187_359543_15_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="8.93" shape="11782.39,13335.48 11782.95,13333.08 11782.54,13331.17 11781.15,13329.76 11778.79,13328.84"/>
    </edge>
    <edge id=":cluster_357187_359543_16" function="internal">
        <lane id=":cluster_357187_359543_16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="22.84" shape="11782.39,13335.48 11790.06,13313.93"/>
        <lane id=":cluster_357187_359543_16_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="22.84" shape="11785.48,13336.37 11793.11,13314.89"/>
    </edge>
    <edge id=":cluster_357187_359543_18" function="internal">
        <lane id=":cluster_357187_359543_18_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="19.76" shape="11785.48,13336.37 11788.91,13331.65 11794.62,13329.01 11802.23,13328.49"/>
    </edge>
    <edge id=":cluster_357187_359543_19" function="internal">
        <lane id=":cluster_357187_359543_19_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="19.59" shape="11785.48,13336.37 11790.76,13331.90 11794.98,13331.12 11798.14,13334.03 11799.38,13337.93"/>
    </edge>
    <edge id=":cluster_357187_359543_26" function="internal">
        <lane id=":cluster_357187_359543_26_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="16.66" length="10.81" shape="11802.23,13328.49 11802.63,13328.46 11812.93,13330.00"/>
    </edge>
    <edge id=":cluster_357187_359543_27" function="internal">
        <lane id=":cluster_357187_359543_27_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="2.83" shape="11799.38,13337.93 11800.23,13340.63"/>
    </edge>

    <edge id="-28198821#4" from="cluster_357187_359543" to="360130" priority="7" type="highway.secondary" shape="11787.85,13326.04 11774.94,13323.01 11724.09,13311.82">
        <lane id="-28198821#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="57.10" shape="11778.79,13328.84 11773.88,13327.69 11723.06,13316.51"/>
        <lane id="-28198821#4_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="57.10" shape="11779.52,13325.73 11774.59,13324.57 11723.75,13313.38"/>
    </edge>
    <edge id="-32038056#3" from="cluster_309733003_3214708408_3214708428_3259525887_3259525888_357183" to="cluster_357187_359543" priority="7" type="highway.secondary" shape="12149.73,13364.72 12128.26,13353.63 12086.04,13341.61 12031.66,13335.36 12008.75,13335.53 11940.34,13340.32 11882.98,13342.22 11853.29,13339.52 11819.21,13332.90 11814.30,13331.95 11804.99,13329.85">
        <lane id="-32038056#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="351.23" shape="12155.58,13373.15 12126.48,13358.12 12085.10,13346.33 12031.40,13340.16 12008.94,13340.33 11940.59,13345.11 11882.84,13347.03 11852.61,13344.28 11818.30,13337.61 11813.32,13336.65 11811.52,13336.24"/>
        <lane id="-32038056#3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="351.23" shape="12157.05,13370.30 12127.67,13355.13 12085.73,13343.18 12031.57,13336.96 12008.81,13337.13 11940.42,13341.92 11882.93,13343.82 11853.06,13341.11 11818.91,13334.47 11813.97,13333.52 11812.22,13333.12"/>
    </edge>
    <edge id="130165204" from="360135" to="364075" priority="4" type="highway.residential" spreadType="center" shape="11550.47,13289.43 11545.69,13307.36 11543.90,13316.01 11553.85,13326.63 11564.69,13329.24 11598.21,13337.31 11607.99,13339.57 11649.43,13349.15 11678.35,13356.53 11683.88,13357.93 11698.21,13361.58 11703.12,13362.83 11707.92,13364.05 11752.60,13375.43 11755.89,13376.26 11765.94,13377.10">
        <lane id="130165204_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="253.38" shape="11550.47,13289.43 11545.69,13307.36 11543.90,13316.01 11553.85,13326.63 11564.69,13329.24 11598.21,13337.31 11607.99,13339.57 11649.43,13349.15 11678.35,13356.53 11683.88,13357.93 11698.21,13361.58 11703.12,13362.83 11707.92,13364.05 11752.60,13375.43 11755.89,13376.26 11759.26,13376.54"/>
    </edge>
    <edge id="23429231#1" from="364089" to="cluster_357187_359543" priority="9" type="highway.primary" spreadType="center" shape="11839.04,13228.14 11808.23,13319.72 11804.99,13329.85">
        <lane id="23429231#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="96.57" shape="11840.56,13228.65 11809.77,13320.15"/>
        <lane id="23429231#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="96.57" shape="11837.52,13227.63 11806.72,13319.18"/>
    </edge>
    <edge id="27115123#2" from="360018" to="364075" priority="9" type="highway.primary" spreadType="center">
        <lane id="27115123#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="38.68" shape="11747.95,13417.50 11762.39,13381.62"/>
        <lane id="27115123#2_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="38.68" shape="11750.91,13418.70 11765.36,13382.82"/>
    </edge>
    <edge id="27115123#3" from="364075" to="cluster_357187_359543" priority="9" type="highway.primary" spreadType="center" shape="11765.94,13377.10 11783.61,13336.75 11787.85,13326.04">
        <lane id="27115123#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="41.48" shape="11765.86,13373.29 11782.13,13336.13 11782.39,13335.48"/>
        <lane id="27115123#3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="41.48" shape="11768.79,13374.58 11785.09,13337.37 11785.48,13336.37"/>
    </edge>
    <edge id="28198821#3" from="360130" to="cluster_357187_359543" priority="7" type="highway.secondary" shape="11724.09,13311.82 11774.94,13323.01 11787.85,13326.04">
        <lane id="28198821#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="57.19" shape="11725.12,13307.13 11776.00,13318.33 11780.98,13319.50"/>
        <lane id="28198821#3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="57.19" shape="11724.43,13310.26 11775.29,13321.45 11780.25,13322.61"/>
    </edge>
    <edge id="32038051#0" from="cluster_357187_359543" to="360027" priority="9" type="highway.primary" spreadType="center" shape="11804.99,13329.85 11801.82,13340.93 11772.93,13425.53">
        <lane id="32038051#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="89.25" shape="11803.31,13341.52 11774.44,13426.05"/>
        <lane id="32038051#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="89.25" shape="11800.23,13340.63 11771.42,13425.01"/>
    </edge>
    <edge id="32038056#0" from="cluster_357187_359543" to="cluster_309733003_3214708408_3214708428_3259525887_3259525888_357183" priority="7" type="highway.secondary" shape="11804.99,13329.85 11814.30,13331.95 11819.21,13332.90 11853.29,13339.52 11882.98,13342.22 11940.34,13340.32 12008.75,13335.53 12031.66,13335.36 12086.04,13341.61 12128.26,13353.63 12149.73,13364.72">
        <lane id="32038056#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="352.87" shape="11813.63,13326.88 11815.28,13327.25 11820.12,13328.19 11853.97,13334.76 11883.12,13337.41 11940.09,13335.53 12008.56,13330.73 12031.92,13330.56 12086.98,13336.89 12130.04,13349.14 12159.99,13364.62"/>
        <lane id="32038056#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="352.87" shape="11812.93,13330.00 11814.63,13330.38 11819.51,13331.33 11853.52,13337.93 11883.03,13340.62 11940.26,13338.72 12008.69,13333.93 12031.75,13333.76 12086.35,13340.04 12128.85,13352.13 12158.52,13367.46"/>
    </edge>
    <edge id="32324544#0" from="cluster_357187_359543" to="364088" priority="9" type="highway.primary" spreadType="center" shape="11787.85,13326.04 11790.97,13316.15 11821.64,13229.07">
        <lane id="32324544#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="90.48" shape="11790.06,13313.93 11820.13,13228.54"/>
        <lane id="32324544#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="19.44" length="90.48" shape="11793.11,13314.89 11823.15,13229.60"/>
    </edge>

    <tlLogic id="GS_cluster_357187_359543" type="static" programID="0" offset="0">
        <phase duration="29" state="rrrrrGGGggrrrrrGGGgg" minDur="5" maxDur="50"/>
        <phase duration="5"  state="rrrrryyyggrrrrryyygg"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrrrGG" minDur="5" maxDur="50"/>
        <phase duration="5"  state="rrrrrrrryyrrrrrrrryy"/>
        <phase duration="29" state="GGGggrrrrrGGGggrrrrr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="yyyggrrrrryyyggrrrrr"/>
        <phase duration="6"  state="rrrGGrrrrrrrrGGrrrrr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="rrryyrrrrrrrryyrrrrr"/>
    </tlLogic>

    <junction id="360018" type="dead_end" x="11749.43" y="13418.10" incLanes="" intLanes="" shape="11752.40,13419.30 11746.46,13416.90"/>
    <junction id="360027" type="dead_end" x="11772.93" y="13425.53" incLanes="32038051#0_0 32038051#0_1" intLanes="" shape="11775.96,13426.56 11769.90,13424.50"/>
    <junction id="360130" type="priority" x="11724.09" y="13311.82" incLanes="-28198821#4_0 -28198821#4_1" intLanes=":360130_0_0" shape="11724.09,13311.82 11722.71,13318.07 11724.09,13311.82">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="360135" type="dead_end" x="11550.47" y="13289.43" incLanes="" intLanes="" shape="11548.92,13289.02 11552.02,13289.84"/>
    <junction id="364075" type="priority" x="11765.94" y="13377.10" incLanes="130165204_0 27115123#2_0 27115123#2_1" intLanes=":364075_0_0 :364075_1_0 :364075_1_1" shape="11770.26,13375.22 11764.40,13372.65 11759.39,13374.95 11759.13,13378.14 11760.91,13381.03 11766.85,13383.42">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="364088" type="dead_end" x="11821.64" y="13229.07" incLanes="32324544#0_0 32324544#0_1" intLanes="" shape="11818.62,13228.01 11824.66,13230.13"/>
    <junction id="364089" type="dead_end" x="11839.04" y="13228.14" incLanes="" intLanes="" shape="11836.01,13227.12 11842.07,13229.16"/>
    <junction id="cluster_309733003_3214708408_3214708428_3259525887_3259525888_357183" type="priority" x="12159.14" y="13366.26" incLanes="32038056#0_0 32038056#0_1" intLanes=":cluster_309733003_3214708408_3214708428_3259525887_3259525888_357183_0_0" shape="12157.79,13368.88 12160.72,13363.19 12157.79,13368.88">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="cluster_357187_359543" type="traffic_light" x="11796.42" y="13327.95" incLanes="-32038056#3_0 -32038056#3_1 23429231#1_0 23429231#1_1 28198821#3_0 28198821#3_1 27115123#3_0 27115123#3_1" intLanes=":cluster_357187_359543_0_0 :cluster_357187_359543_1_0 :cluster_357187_359543_1_1 :cluster_357187_359543_20_0 :cluster_357187_359543_21_0 :cluster_357187_359543_5_0 :cluster_357187_359543_6_0 :cluster_357187_359543_6_1 :cluster_357187_359543_22_0 :cluster_357187_359543_23_0 :cluster_357187_359543_10_0 :cluster_357187_359543_11_0 :cluster_357187_359543_11_1 :cluster_357187_359543_24_0 :cluster_357187_359543_25_0 :cluster_357187_359543_15_0 :cluster_357187_359543_16_0 :cluster_357187_359543_16_1 :cluster_357187_359543_26_0 :cluster_357187_359543_27_0" shape="11811.17,13337.80 11813.98,13325.32 11811.30,13320.63 11788.53,13313.45 11781.35,13317.94 11778.43,13330.40 11780.85,13335.04 11804.85,13341.96">
        <request index="0"  response="00000000000011000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01110001100111000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000010000000001000" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000010000000001000" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110010000000001000" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00110000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01110000000111000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000000" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000010000000001000" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000010000000001000" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000010000011001000" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>

    <junction id=":cluster_357187_359543_20_0" type="internal" x="11804.34" y="13329.70" incLanes=":cluster_357187_359543_3_0 28198821#3_0 28198821#3_1" intLanes=":cluster_357187_359543_6_0 :cluster_357187_359543_6_1 :cluster_357187_359543_8_0 :cluster_357187_359543_9_0 :cluster_357187_359543_10_0 :cluster_357187_359543_11_0 :cluster_357187_359543_11_1 :cluster_357187_359543_16_0 :cluster_357187_359543_16_1 :cluster_357187_359543_18_0"/>
    <junction id=":cluster_357187_359543_21_0" type="internal" x="11811.01" y="13331.21" incLanes=":cluster_357187_359543_4_0 23429231#1_0 27115123#3_1 28198821#3_0 28198821#3_1" intLanes=":cluster_357187_359543_5_0 :cluster_357187_359543_11_0 :cluster_357187_359543_11_1 :cluster_357187_359543_18_0"/>
    <junction id=":cluster_357187_359543_22_0" type="internal" x="11790.39" y="13327.33" incLanes=":cluster_357187_359543_8_0 27115123#3_0 27115123#3_1" intLanes=":cluster_357187_359543_1_0 :cluster_357187_359543_1_1 :cluster_357187_359543_3_0 :cluster_357187_359543_11_0 :cluster_357187_359543_11_1 :cluster_357187_359543_13_0 :cluster_357187_359543_14_0 :cluster_357187_359543_15_0 :cluster_357187_359543_16_0 :cluster_357187_359543_16_1"/>
    <junction id=":cluster_357187_359543_23_0" type="internal" x="11793.87" y="13317.52" incLanes=":cluster_357187_359543_9_0 -32038056#3_1 27115123#3_0 27115123#3_1 28198821#3_0" intLanes=":cluster_357187_359543_3_0 :cluster_357187_359543_10_0 :cluster_357187_359543_16_0 :cluster_357187_359543_16_1"/>
    <junction id=":cluster_357187_359543_24_0" type="internal" x="11788.28" y="13326.07" incLanes=":cluster_357187_359543_13_0 -32038056#3_0 -32038056#3_1" intLanes=":cluster_357187_359543_0_0 :cluster_357187_359543_1_0 :cluster_357187_359543_1_1 :cluster_357187_359543_6_0 :cluster_357187_359543_6_1 :cluster_357187_359543_8_0 :cluster_357187_359543_16_0 :cluster_357187_359543_16_1 :cluster_357187_359543_18_0 :cluster_357187_359543_19_0"/>
    <junction id=":cluster_357187_359543_25_0" type="internal" x="11781.45" y="13324.54" incLanes=":cluster_357187_359543_14_0 -32038056#3_0 -32038056#3_1 23429231#1_1 27115123#3_0" intLanes=":cluster_357187_359543_1_0 :cluster_357187_359543_1_1 :cluster_357187_359543_8_0 :cluster_357187_359543_15_0"/>
    <junction id=":cluster_357187_359543_26_0" type="internal" x="11802.23" y="13328.49" incLanes=":cluster_357187_359543_18_0 23429231#1_0 23429231#1_1" intLanes=":cluster_357187_359543_1_0 :cluster_357187_359543_1_1 :cluster_357187_359543_3_0 :cluster_357187_359543_4_0 :cluster_357187_359543_5_0 :cluster_357187_359543_6_0 :cluster_357187_359543_6_1 :cluster_357187_359543_11_0 :cluster_357187_359543_11_1 :cluster_357187_359543_13_0"/>
    <junction id=":cluster_357187_359543_27_0" type="internal" x="11799.38" y="13337.93" incLanes=":cluster_357187_359543_19_0 -32038056#3_0 23429231#1_0 23429231#1_1 28198821#3_1" intLanes=":cluster_357187_359543_0_0 :cluster_357187_359543_6_0 :cluster_357187_359543_6_1 :cluster_357187_359543_13_0"/>

    <connection from="-28198821#4" to="28198821#3" fromLane="1" toLane="1" via=":360130_0_0" dir="t" state="M"/>
    <connection from="-32038056#3" to="32038051#0" fromLane="0" toLane="0" via=":cluster_357187_359543_0_0" tl="GS_cluster_357187_359543" linkIndex="0" dir="r" state="o"/>
    <connection from="-32038056#3" to="-28198821#4" fromLane="0" toLane="0" via=":cluster_357187_359543_1_0" tl="GS_cluster_357187_359543" linkIndex="1" dir="s" state="o"/>
    <connection from="-32038056#3" to="-28198821#4" fromLane="1" toLane="1" via=":cluster_357187_359543_1_1" tl="GS_cluster_357187_359543" linkIndex="2" dir="s" state="o"/>
    <connection from="-32038056#3" to="32324544#0" fromLane="1" toLane="1" via=":cluster_357187_359543_3_0" tl="GS_cluster_357187_359543" linkIndex="3" dir="l" state="o"/>
    <connection from="-32038056#3" to="32038056#0" fromLane="1" toLane="1" via=":cluster_357187_359543_4_0" tl="GS_cluster_357187_359543" linkIndex="4" dir="t" state="o"/>
    <connection from="130165204" to="27115123#3" fromLane="0" toLane="0" via=":364075_0_0" dir="r" state="m"/>
    <connection from="23429231#1" to="32038056#0" fromLane="0" toLane="0" via=":cluster_357187_359543_5_0" tl="GS_cluster_357187_359543" linkIndex="5" dir="r" state="O"/>
    <connection from="23429231#1" to="32038051#0" fromLane="0" toLane="0" via=":cluster_357187_359543_6_0" tl="GS_cluster_357187_359543" linkIndex="6" dir="s" state="O"/>
    <connection from="23429231#1" to="32038051#0" fromLane="1" toLane="1" via=":cluster_357187_359543_6_1" tl="GS_cluster_357187_359543" linkIndex="7" dir="s" state="O"/>
    <connection from="23429231#1" to="-28198821#4" fromLane="1" toLane="1" via=":cluster_357187_359543_8_0" tl="GS_cluster_357187_359543" linkIndex="8" dir="l" state="o"/>
    <connection from="23429231#1" to="32324544#0" fromLane="1" toLane="1" via=":cluster_357187_359543_9_0" tl="GS_cluster_357187_359543" linkIndex="9" dir="t" state="o"/>
    <connection from="27115123#2" to="27115123#3" fromLane="0" toLane="0" via=":364075_1_0" dir="s" state="M"/>
    <connection from="27115123#2" to="27115123#3" fromLane="1" toLane="1" via=":364075_1_1" dir="s" state="M"/>
    <connection from="27115123#3" to="-28198821#4" fromLane="0" toLane="0" via=":cluster_357187_359543_15_0" tl="GS_cluster_357187_359543" linkIndex="15" dir="r" state="O"/>
    <connection from="27115123#3" to="32324544#0" fromLane="0" toLane="0" via=":cluster_357187_359543_16_0" tl="GS_cluster_357187_359543" linkIndex="16" dir="s" state="O"/>
    <connection from="27115123#3" to="32324544#0" fromLane="1" toLane="1" via=":cluster_357187_359543_16_1" tl="GS_cluster_357187_359543" linkIndex="17" dir="s" state="O"/>
    <connection from="27115123#3" to="32038056#0" fromLane="1" toLane="1" via=":cluster_357187_359543_18_0" tl="GS_cluster_357187_359543" linkIndex="18" dir="l" state="o"/>
    <connection from="27115123#3" to="32038051#0" fromLane="1" toLane="1" via=":cluster_357187_359543_19_0" tl="GS_cluster_357187_359543" linkIndex="19" dir="t" state="o"/>
    <connection from="28198821#3" to="32324544#0" fromLane="0" toLane="0" via=":cluster_357187_359543_10_0" tl="GS_cluster_357187_359543" linkIndex="10" dir="r" state="o"/>
    <connection from="28198821#3" to="32038056#0" fromLane="0" toLane="0" via=":cluster_357187_359543_11_0" tl="GS_cluster_357187_359543" linkIndex="11" dir="s" state="o"/>
    <connection from="28198821#3" to="32038056#0" fromLane="1" toLane="1" via=":cluster_357187_359543_11_1" tl="GS_cluster_357187_359543" linkIndex="12" dir="s" state="o"/>
    <connection from="28198821#3" to="32038051#0" fromLane="1" toLane="1" via=":cluster_357187_359543_13_0" tl="GS_cluster_357187_359543" linkIndex="13" dir="l" state="o"/>
    <connection from="28198821#3" to="-28198821#4" fromLane="1" toLane="1" via=":cluster_357187_359543_14_0" tl="GS_cluster_357187_359543" linkIndex="14" dir="t" state="o"/>
    <connection from="32038056#0" to="-32038056#3" fromLane="1" toLane="1" via=":cluster_309733003_3214708408_3214708428_3259525887_3259525888_357183_0_0" dir="t" state="M"/>

    <connection from=":360130_0" to="28198821#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":364075_0" to="27115123#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":364075_1" to="27115123#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":364075_1" to="27115123#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_309733003_3214708408_3214708428_3259525887_3259525888_357183_0" to="-32038056#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_357187_359543_0" to="32038051#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_357187_359543_1" to="-28198821#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_357187_359543_1" to="-28198821#4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_357187_359543_3" to="32324544#0" fromLane="0" toLane="1" via=":cluster_357187_359543_20_0" dir="l" state="m"/>
    <connection from=":cluster_357187_359543_20" to="32324544#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_357187_359543_4" to="32038056#0" fromLane="0" toLane="1" via=":cluster_357187_359543_21_0" dir="t" state="m"/>
    <connection from=":cluster_357187_359543_21" to="32038056#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_357187_359543_5" to="32038056#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_357187_359543_6" to="32038051#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_357187_359543_6" to="32038051#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_357187_359543_8" to="-28198821#4" fromLane="0" toLane="1" via=":cluster_357187_359543_22_0" dir="l" state="m"/>
    <connection from=":cluster_357187_359543_22" to="-28198821#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_357187_359543_9" to="32324544#0" fromLane="0" toLane="1" via=":cluster_357187_359543_23_0" dir="t" state="m"/>
    <connection from=":cluster_357187_359543_23" to="32324544#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_357187_359543_10" to="32324544#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_357187_359543_11" to="32038056#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_357187_359543_11" to="32038056#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_357187_359543_13" to="32038051#0" fromLane="0" toLane="1" via=":cluster_357187_359543_24_0" dir="l" state="m"/>
    <connection from=":cluster_357187_359543_24" to="32038051#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_357187_359543_14" to="-28198821#4" fromLane="0" toLane="1" via=":cluster_357187_359543_25_0" dir="t" state="m"/>
    <connection from=":cluster_357187_359543_25" to="-28198821#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_357187_359543_15" to="-28198821#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_357187_359543_16" to="32324544#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_357187_359543_16" to="32324544#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_357187_359543_18" to="32038056#0" fromLane="0" toLane="1" via=":cluster_357187_359543_26_0" dir="l" state="m"/>
    <connection from=":cluster_357187_359543_26" to="32038056#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_357187_359543_19" to="32038051#0" fromLane="0" toLane="1" via=":cluster_357187_359543_27_0" dir="t" state="m"/>
    <connection from=":cluster_357187_359543_27" to="32038051#0" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
