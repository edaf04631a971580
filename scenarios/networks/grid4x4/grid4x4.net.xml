<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 5/23/2021 4:30:41 PM by Eclipse SUMO netedit Version 1.9.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="C:\Users\James\grid4x4"/>
    </input>

    <output>
        <output-file value="C:\Users\James\grid4x4"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1500.00,1500.00" origBoundary="0.00,0.00,1500.00,1500.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" shape="292.00,313.60 291.65,311.15 290.60,309.40 288.85,308.35 286.40,308.00"/>
        <lane id=":A0_0_1" index="1" speed="7.33" length="11.73" shape="292.00,313.60 291.65,309.75 290.60,307.00 288.85,305.35 286.40,304.80"/>
        <lane id=":A0_0_2" index="2" speed="8.10" length="14.57" shape="292.00,313.60 291.65,308.35 290.60,304.60 288.85,302.35 286.40,301.60"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="13.89" length="27.37" shape="295.20,313.60 294.70,305.50 293.60,300.00 292.50,294.50 292.00,286.40"/>
        <lane id=":A0_3_1" index="1" speed="13.89" length="27.37" shape="295.20,313.60 295.20,286.40"/>
        <lane id=":A0_3_2" index="2" speed="13.89" length="27.37" shape="295.20,313.60 295.70,305.50 296.80,300.00 297.90,294.50 298.40,286.40"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="11.39" length="16.28" shape="298.40,313.60 299.35,304.15 301.99,297.90"/>
        <lane id=":A0_6_1" index="1" speed="10.88" length="12.29" shape="298.40,313.60 299.35,305.55 301.21,301.80"/>
        <lane id=":A0_6_2" index="2" speed="10.36" length="9.13" shape="298.40,313.60 299.35,306.95 300.59,304.88"/>
    </edge>
    <edge id=":A0_36" function="internal">
        <lane id=":A0_36_0" index="0" speed="11.39" length="13.57" shape="301.99,297.90 302.20,297.40 306.95,293.35 313.60,292.00"/>
    </edge>
    <edge id=":A0_37" function="internal">
        <lane id=":A0_37_0" index="0" speed="10.88" length="14.85" shape="301.21,301.80 302.20,299.80 306.95,296.35 313.60,295.20"/>
    </edge>
    <edge id=":A0_38" function="internal">
        <lane id=":A0_38_0" index="0" speed="10.36" length="15.38" shape="300.59,304.88 302.20,302.20 306.95,299.35 313.60,298.40"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="6.51" length="9.03" shape="313.60,308.00 311.15,308.35 309.40,309.40 308.35,311.15 308.00,313.60"/>
        <lane id=":A0_9_1" index="1" speed="7.33" length="11.73" shape="313.60,308.00 309.75,308.35 307.00,309.40 305.35,311.15 304.80,313.60"/>
        <lane id=":A0_9_2" index="2" speed="8.10" length="14.57" shape="313.60,308.00 308.35,308.35 304.60,309.40 302.35,311.15 301.60,313.60"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="13.89" length="27.37" shape="313.60,304.80 305.50,305.30 300.00,306.40 294.50,307.50 286.40,308.00"/>
        <lane id=":A0_12_1" index="1" speed="13.89" length="27.37" shape="313.60,304.80 286.40,304.80"/>
        <lane id=":A0_12_2" index="2" speed="13.89" length="27.37" shape="313.60,304.80 305.50,304.30 300.00,303.20 294.50,302.10 286.40,301.60"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="11.39" length="16.28" shape="313.60,301.60 304.15,300.65 297.90,298.01"/>
        <lane id=":A0_15_1" index="1" speed="10.88" length="12.29" shape="313.60,301.60 305.55,300.65 301.80,298.79"/>
        <lane id=":A0_15_2" index="2" speed="10.36" length="9.13" shape="313.60,301.60 306.95,300.65 304.88,299.41"/>
    </edge>
    <edge id=":A0_39" function="internal">
        <lane id=":A0_39_0" index="0" speed="11.39" length="13.57" shape="297.90,298.01 297.40,297.80 293.35,293.05 292.00,286.40"/>
    </edge>
    <edge id=":A0_40" function="internal">
        <lane id=":A0_40_0" index="0" speed="10.88" length="14.85" shape="301.80,298.79 299.80,297.80 296.35,293.05 295.20,286.40"/>
    </edge>
    <edge id=":A0_41" function="internal">
        <lane id=":A0_41_0" index="0" speed="10.36" length="15.38" shape="304.88,299.41 302.20,297.80 299.35,293.05 298.40,286.40"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" speed="6.51" length="9.03" shape="308.00,286.40 308.35,288.85 309.40,290.60 311.15,291.65 313.60,292.00"/>
        <lane id=":A0_18_1" index="1" speed="7.33" length="11.73" shape="308.00,286.40 308.35,290.25 309.40,293.00 311.15,294.65 313.60,295.20"/>
        <lane id=":A0_18_2" index="2" speed="8.10" length="14.57" shape="308.00,286.40 308.35,291.65 309.40,295.40 311.15,297.65 313.60,298.40"/>
    </edge>
    <edge id=":A0_21" function="internal">
        <lane id=":A0_21_0" index="0" speed="13.89" length="27.37" shape="304.80,286.40 305.30,294.50 306.40,300.00 307.50,305.50 308.00,313.60"/>
        <lane id=":A0_21_1" index="1" speed="13.89" length="27.37" shape="304.80,286.40 304.80,313.60"/>
        <lane id=":A0_21_2" index="2" speed="13.89" length="27.37" shape="304.80,286.40 304.30,294.50 303.20,300.00 302.10,305.50 301.60,313.60"/>
    </edge>
    <edge id=":A0_24" function="internal">
        <lane id=":A0_24_0" index="0" speed="11.39" length="16.28" shape="301.60,286.40 300.65,295.85 298.01,302.10"/>
        <lane id=":A0_24_1" index="1" speed="10.88" length="12.29" shape="301.60,286.40 300.65,294.45 298.79,298.20"/>
        <lane id=":A0_24_2" index="2" speed="10.36" length="9.13" shape="301.60,286.40 300.65,293.05 299.41,295.12"/>
    </edge>
    <edge id=":A0_42" function="internal">
        <lane id=":A0_42_0" index="0" speed="11.39" length="13.57" shape="298.01,302.10 297.80,302.60 293.05,306.65 286.40,308.00"/>
    </edge>
    <edge id=":A0_43" function="internal">
        <lane id=":A0_43_0" index="0" speed="10.88" length="14.85" shape="298.79,298.20 297.80,300.20 293.05,303.65 286.40,304.80"/>
    </edge>
    <edge id=":A0_44" function="internal">
        <lane id=":A0_44_0" index="0" speed="10.36" length="15.38" shape="299.41,295.12 297.80,297.80 293.05,300.65 286.40,301.60"/>
    </edge>
    <edge id=":A0_27" function="internal">
        <lane id=":A0_27_0" index="0" speed="6.51" length="9.03" shape="286.40,292.00 288.85,291.65 290.60,290.60 291.65,288.85 292.00,286.40"/>
        <lane id=":A0_27_1" index="1" speed="7.33" length="11.73" shape="286.40,292.00 290.25,291.65 293.00,290.60 294.65,288.85 295.20,286.40"/>
        <lane id=":A0_27_2" index="2" speed="8.10" length="14.57" shape="286.40,292.00 291.65,291.65 295.40,290.60 297.65,288.85 298.40,286.40"/>
    </edge>
    <edge id=":A0_30" function="internal">
        <lane id=":A0_30_0" index="0" speed="13.89" length="27.37" shape="286.40,295.20 294.50,294.70 300.00,293.60 305.50,292.50 313.60,292.00"/>
        <lane id=":A0_30_1" index="1" speed="13.89" length="27.37" shape="286.40,295.20 313.60,295.20"/>
        <lane id=":A0_30_2" index="2" speed="13.89" length="27.37" shape="286.40,295.20 294.50,295.70 300.00,296.80 305.50,297.90 313.60,298.40"/>
    </edge>
    <edge id=":A0_33" function="internal">
        <lane id=":A0_33_0" index="0" speed="11.39" length="16.28" shape="286.40,298.40 295.85,299.35 302.10,301.99"/>
        <lane id=":A0_33_1" index="1" speed="10.88" length="12.29" shape="286.40,298.40 294.45,299.35 298.20,301.21"/>
        <lane id=":A0_33_2" index="2" speed="10.36" length="9.13" shape="286.40,298.40 293.05,299.35 295.12,300.59"/>
    </edge>
    <edge id=":A0_45" function="internal">
        <lane id=":A0_45_0" index="0" speed="11.39" length="13.57" shape="302.10,301.99 302.60,302.20 306.65,306.95 308.00,313.60"/>
    </edge>
    <edge id=":A0_46" function="internal">
        <lane id=":A0_46_0" index="0" speed="10.88" length="14.85" shape="298.20,301.21 300.20,302.20 303.65,306.95 304.80,313.60"/>
    </edge>
    <edge id=":A0_47" function="internal">
        <lane id=":A0_47_0" index="0" speed="10.36" length="15.38" shape="295.12,300.59 297.80,302.20 300.65,306.95 301.60,313.60"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" shape="292.00,613.60 291.65,611.15 290.60,609.40 288.85,608.35 286.40,608.00"/>
        <lane id=":A1_0_1" index="1" speed="7.33" length="11.73" shape="292.00,613.60 291.65,609.75 290.60,607.00 288.85,605.35 286.40,604.80"/>
        <lane id=":A1_0_2" index="2" speed="8.10" length="14.57" shape="292.00,613.60 291.65,608.35 290.60,604.60 288.85,602.35 286.40,601.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="13.89" length="27.37" shape="295.20,613.60 294.70,605.50 293.60,600.00 292.50,594.50 292.00,586.40"/>
        <lane id=":A1_3_1" index="1" speed="13.89" length="27.37" shape="295.20,613.60 295.20,586.40"/>
        <lane id=":A1_3_2" index="2" speed="13.89" length="27.37" shape="295.20,613.60 295.70,605.50 296.80,600.00 297.90,594.50 298.40,586.40"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="11.39" length="16.28" shape="298.40,613.60 299.35,604.15 301.99,597.90"/>
        <lane id=":A1_6_1" index="1" speed="10.88" length="12.29" shape="298.40,613.60 299.35,605.55 301.21,601.80"/>
        <lane id=":A1_6_2" index="2" speed="10.36" length="9.13" shape="298.40,613.60 299.35,606.95 300.59,604.88"/>
    </edge>
    <edge id=":A1_36" function="internal">
        <lane id=":A1_36_0" index="0" speed="11.39" length="13.57" shape="301.99,597.90 302.20,597.40 306.95,593.35 313.60,592.00"/>
    </edge>
    <edge id=":A1_37" function="internal">
        <lane id=":A1_37_0" index="0" speed="10.88" length="14.85" shape="301.21,601.80 302.20,599.80 306.95,596.35 313.60,595.20"/>
    </edge>
    <edge id=":A1_38" function="internal">
        <lane id=":A1_38_0" index="0" speed="10.36" length="15.38" shape="300.59,604.88 302.20,602.20 306.95,599.35 313.60,598.40"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="6.51" length="9.03" shape="313.60,608.00 311.15,608.35 309.40,609.40 308.35,611.15 308.00,613.60"/>
        <lane id=":A1_9_1" index="1" speed="7.33" length="11.73" shape="313.60,608.00 309.75,608.35 307.00,609.40 305.35,611.15 304.80,613.60"/>
        <lane id=":A1_9_2" index="2" speed="8.10" length="14.57" shape="313.60,608.00 308.35,608.35 304.60,609.40 302.35,611.15 301.60,613.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="13.89" length="27.37" shape="313.60,604.80 305.50,605.30 300.00,606.40 294.50,607.50 286.40,608.00"/>
        <lane id=":A1_12_1" index="1" speed="13.89" length="27.37" shape="313.60,604.80 286.40,604.80"/>
        <lane id=":A1_12_2" index="2" speed="13.89" length="27.37" shape="313.60,604.80 305.50,604.30 300.00,603.20 294.50,602.10 286.40,601.60"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="11.39" length="16.28" shape="313.60,601.60 304.15,600.65 297.90,598.01"/>
        <lane id=":A1_15_1" index="1" speed="10.88" length="12.29" shape="313.60,601.60 305.55,600.65 301.80,598.79"/>
        <lane id=":A1_15_2" index="2" speed="10.36" length="9.13" shape="313.60,601.60 306.95,600.65 304.88,599.41"/>
    </edge>
    <edge id=":A1_39" function="internal">
        <lane id=":A1_39_0" index="0" speed="11.39" length="13.57" shape="297.90,598.01 297.40,597.80 293.35,593.05 292.00,586.40"/>
    </edge>
    <edge id=":A1_40" function="internal">
        <lane id=":A1_40_0" index="0" speed="10.88" length="14.85" shape="301.80,598.79 299.80,597.80 296.35,593.05 295.20,586.40"/>
    </edge>
    <edge id=":A1_41" function="internal">
        <lane id=":A1_41_0" index="0" speed="10.36" length="15.38" shape="304.88,599.41 302.20,597.80 299.35,593.05 298.40,586.40"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="6.51" length="9.03" shape="308.00,586.40 308.35,588.85 309.40,590.60 311.15,591.65 313.60,592.00"/>
        <lane id=":A1_18_1" index="1" speed="7.33" length="11.73" shape="308.00,586.40 308.35,590.25 309.40,593.00 311.15,594.65 313.60,595.20"/>
        <lane id=":A1_18_2" index="2" speed="8.10" length="14.57" shape="308.00,586.40 308.35,591.65 309.40,595.40 311.15,597.65 313.60,598.40"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="13.89" length="27.37" shape="304.80,586.40 305.30,594.50 306.40,600.00 307.50,605.50 308.00,613.60"/>
        <lane id=":A1_21_1" index="1" speed="13.89" length="27.37" shape="304.80,586.40 304.80,613.60"/>
        <lane id=":A1_21_2" index="2" speed="13.89" length="27.37" shape="304.80,586.40 304.30,594.50 303.20,600.00 302.10,605.50 301.60,613.60"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" speed="11.39" length="16.28" shape="301.60,586.40 300.65,595.85 298.01,602.10"/>
        <lane id=":A1_24_1" index="1" speed="10.88" length="12.29" shape="301.60,586.40 300.65,594.45 298.79,598.20"/>
        <lane id=":A1_24_2" index="2" speed="10.36" length="9.13" shape="301.60,586.40 300.65,593.05 299.41,595.12"/>
    </edge>
    <edge id=":A1_42" function="internal">
        <lane id=":A1_42_0" index="0" speed="11.39" length="13.57" shape="298.01,602.10 297.80,602.60 293.05,606.65 286.40,608.00"/>
    </edge>
    <edge id=":A1_43" function="internal">
        <lane id=":A1_43_0" index="0" speed="10.88" length="14.85" shape="298.79,598.20 297.80,600.20 293.05,603.65 286.40,604.80"/>
    </edge>
    <edge id=":A1_44" function="internal">
        <lane id=":A1_44_0" index="0" speed="10.36" length="15.38" shape="299.41,595.12 297.80,597.80 293.05,600.65 286.40,601.60"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" speed="6.51" length="9.03" shape="286.40,592.00 288.85,591.65 290.60,590.60 291.65,588.85 292.00,586.40"/>
        <lane id=":A1_27_1" index="1" speed="7.33" length="11.73" shape="286.40,592.00 290.25,591.65 293.00,590.60 294.65,588.85 295.20,586.40"/>
        <lane id=":A1_27_2" index="2" speed="8.10" length="14.57" shape="286.40,592.00 291.65,591.65 295.40,590.60 297.65,588.85 298.40,586.40"/>
    </edge>
    <edge id=":A1_30" function="internal">
        <lane id=":A1_30_0" index="0" speed="13.89" length="27.37" shape="286.40,595.20 294.50,594.70 300.00,593.60 305.50,592.50 313.60,592.00"/>
        <lane id=":A1_30_1" index="1" speed="13.89" length="27.37" shape="286.40,595.20 313.60,595.20"/>
        <lane id=":A1_30_2" index="2" speed="13.89" length="27.37" shape="286.40,595.20 294.50,595.70 300.00,596.80 305.50,597.90 313.60,598.40"/>
    </edge>
    <edge id=":A1_33" function="internal">
        <lane id=":A1_33_0" index="0" speed="11.39" length="16.28" shape="286.40,598.40 295.85,599.35 302.10,601.99"/>
        <lane id=":A1_33_1" index="1" speed="10.88" length="12.29" shape="286.40,598.40 294.45,599.35 298.20,601.21"/>
        <lane id=":A1_33_2" index="2" speed="10.36" length="9.13" shape="286.40,598.40 293.05,599.35 295.12,600.59"/>
    </edge>
    <edge id=":A1_45" function="internal">
        <lane id=":A1_45_0" index="0" speed="11.39" length="13.57" shape="302.10,601.99 302.60,602.20 306.65,606.95 308.00,613.60"/>
    </edge>
    <edge id=":A1_46" function="internal">
        <lane id=":A1_46_0" index="0" speed="10.88" length="14.85" shape="298.20,601.21 300.20,602.20 303.65,606.95 304.80,613.60"/>
    </edge>
    <edge id=":A1_47" function="internal">
        <lane id=":A1_47_0" index="0" speed="10.36" length="15.38" shape="295.12,600.59 297.80,602.20 300.65,606.95 301.60,613.60"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" shape="292.00,913.60 291.65,911.15 290.60,909.40 288.85,908.35 286.40,908.00"/>
        <lane id=":A2_0_1" index="1" speed="7.33" length="11.73" shape="292.00,913.60 291.65,909.75 290.60,907.00 288.85,905.35 286.40,904.80"/>
        <lane id=":A2_0_2" index="2" speed="8.10" length="14.57" shape="292.00,913.60 291.65,908.35 290.60,904.60 288.85,902.35 286.40,901.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="13.89" length="27.37" shape="295.20,913.60 294.70,905.50 293.60,900.00 292.50,894.50 292.00,886.40"/>
        <lane id=":A2_3_1" index="1" speed="13.89" length="27.37" shape="295.20,913.60 295.20,886.40"/>
        <lane id=":A2_3_2" index="2" speed="13.89" length="27.37" shape="295.20,913.60 295.70,905.50 296.80,900.00 297.90,894.50 298.40,886.40"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="11.39" length="16.28" shape="298.40,913.60 299.35,904.15 301.99,897.90"/>
        <lane id=":A2_6_1" index="1" speed="10.88" length="12.29" shape="298.40,913.60 299.35,905.55 301.21,901.80"/>
        <lane id=":A2_6_2" index="2" speed="10.36" length="9.13" shape="298.40,913.60 299.35,906.95 300.59,904.88"/>
    </edge>
    <edge id=":A2_36" function="internal">
        <lane id=":A2_36_0" index="0" speed="11.39" length="13.57" shape="301.99,897.90 302.20,897.40 306.95,893.35 313.60,892.00"/>
    </edge>
    <edge id=":A2_37" function="internal">
        <lane id=":A2_37_0" index="0" speed="10.88" length="14.85" shape="301.21,901.80 302.20,899.80 306.95,896.35 313.60,895.20"/>
    </edge>
    <edge id=":A2_38" function="internal">
        <lane id=":A2_38_0" index="0" speed="10.36" length="15.38" shape="300.59,904.88 302.20,902.20 306.95,899.35 313.60,898.40"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="6.51" length="9.03" shape="313.60,908.00 311.15,908.35 309.40,909.40 308.35,911.15 308.00,913.60"/>
        <lane id=":A2_9_1" index="1" speed="7.33" length="11.73" shape="313.60,908.00 309.75,908.35 307.00,909.40 305.35,911.15 304.80,913.60"/>
        <lane id=":A2_9_2" index="2" speed="8.10" length="14.57" shape="313.60,908.00 308.35,908.35 304.60,909.40 302.35,911.15 301.60,913.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="13.89" length="27.37" shape="313.60,904.80 305.50,905.30 300.00,906.40 294.50,907.50 286.40,908.00"/>
        <lane id=":A2_12_1" index="1" speed="13.89" length="27.37" shape="313.60,904.80 286.40,904.80"/>
        <lane id=":A2_12_2" index="2" speed="13.89" length="27.37" shape="313.60,904.80 305.50,904.30 300.00,903.20 294.50,902.10 286.40,901.60"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="11.39" length="16.28" shape="313.60,901.60 304.15,900.65 297.90,898.01"/>
        <lane id=":A2_15_1" index="1" speed="10.88" length="12.29" shape="313.60,901.60 305.55,900.65 301.80,898.79"/>
        <lane id=":A2_15_2" index="2" speed="10.36" length="9.13" shape="313.60,901.60 306.95,900.65 304.88,899.41"/>
    </edge>
    <edge id=":A2_39" function="internal">
        <lane id=":A2_39_0" index="0" speed="11.39" length="13.57" shape="297.90,898.01 297.40,897.80 293.35,893.05 292.00,886.40"/>
    </edge>
    <edge id=":A2_40" function="internal">
        <lane id=":A2_40_0" index="0" speed="10.88" length="14.85" shape="301.80,898.79 299.80,897.80 296.35,893.05 295.20,886.40"/>
    </edge>
    <edge id=":A2_41" function="internal">
        <lane id=":A2_41_0" index="0" speed="10.36" length="15.38" shape="304.88,899.41 302.20,897.80 299.35,893.05 298.40,886.40"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" speed="6.51" length="9.03" shape="308.00,886.40 308.35,888.85 309.40,890.60 311.15,891.65 313.60,892.00"/>
        <lane id=":A2_18_1" index="1" speed="7.33" length="11.73" shape="308.00,886.40 308.35,890.25 309.40,893.00 311.15,894.65 313.60,895.20"/>
        <lane id=":A2_18_2" index="2" speed="8.10" length="14.57" shape="308.00,886.40 308.35,891.65 309.40,895.40 311.15,897.65 313.60,898.40"/>
    </edge>
    <edge id=":A2_21" function="internal">
        <lane id=":A2_21_0" index="0" speed="13.89" length="27.37" shape="304.80,886.40 305.30,894.50 306.40,900.00 307.50,905.50 308.00,913.60"/>
        <lane id=":A2_21_1" index="1" speed="13.89" length="27.37" shape="304.80,886.40 304.80,913.60"/>
        <lane id=":A2_21_2" index="2" speed="13.89" length="27.37" shape="304.80,886.40 304.30,894.50 303.20,900.00 302.10,905.50 301.60,913.60"/>
    </edge>
    <edge id=":A2_24" function="internal">
        <lane id=":A2_24_0" index="0" speed="11.39" length="16.28" shape="301.60,886.40 300.65,895.85 298.01,902.10"/>
        <lane id=":A2_24_1" index="1" speed="10.88" length="12.29" shape="301.60,886.40 300.65,894.45 298.79,898.20"/>
        <lane id=":A2_24_2" index="2" speed="10.36" length="9.13" shape="301.60,886.40 300.65,893.05 299.41,895.12"/>
    </edge>
    <edge id=":A2_42" function="internal">
        <lane id=":A2_42_0" index="0" speed="11.39" length="13.57" shape="298.01,902.10 297.80,902.60 293.05,906.65 286.40,908.00"/>
    </edge>
    <edge id=":A2_43" function="internal">
        <lane id=":A2_43_0" index="0" speed="10.88" length="14.85" shape="298.79,898.20 297.80,900.20 293.05,903.65 286.40,904.80"/>
    </edge>
    <edge id=":A2_44" function="internal">
        <lane id=":A2_44_0" index="0" speed="10.36" length="15.38" shape="299.41,895.12 297.80,897.80 293.05,900.65 286.40,901.60"/>
    </edge>
    <edge id=":A2_27" function="internal">
        <lane id=":A2_27_0" index="0" speed="6.51" length="9.03" shape="286.40,892.00 288.85,891.65 290.60,890.60 291.65,888.85 292.00,886.40"/>
        <lane id=":A2_27_1" index="1" speed="7.33" length="11.73" shape="286.40,892.00 290.25,891.65 293.00,890.60 294.65,888.85 295.20,886.40"/>
        <lane id=":A2_27_2" index="2" speed="8.10" length="14.57" shape="286.40,892.00 291.65,891.65 295.40,890.60 297.65,888.85 298.40,886.40"/>
    </edge>
    <edge id=":A2_30" function="internal">
        <lane id=":A2_30_0" index="0" speed="13.89" length="27.37" shape="286.40,895.20 294.50,894.70 300.00,893.60 305.50,892.50 313.60,892.00"/>
        <lane id=":A2_30_1" index="1" speed="13.89" length="27.37" shape="286.40,895.20 313.60,895.20"/>
        <lane id=":A2_30_2" index="2" speed="13.89" length="27.37" shape="286.40,895.20 294.50,895.70 300.00,896.80 305.50,897.90 313.60,898.40"/>
    </edge>
    <edge id=":A2_33" function="internal">
        <lane id=":A2_33_0" index="0" speed="11.39" length="16.28" shape="286.40,898.40 295.85,899.35 302.10,901.99"/>
        <lane id=":A2_33_1" index="1" speed="10.88" length="12.29" shape="286.40,898.40 294.45,899.35 298.20,901.21"/>
        <lane id=":A2_33_2" index="2" speed="10.36" length="9.13" shape="286.40,898.40 293.05,899.35 295.12,900.59"/>
    </edge>
    <edge id=":A2_45" function="internal">
        <lane id=":A2_45_0" index="0" speed="11.39" length="13.57" shape="302.10,901.99 302.60,902.20 306.65,906.95 308.00,913.60"/>
    </edge>
    <edge id=":A2_46" function="internal">
        <lane id=":A2_46_0" index="0" speed="10.88" length="14.85" shape="298.20,901.21 300.20,902.20 303.65,906.95 304.80,913.60"/>
    </edge>
    <edge id=":A2_47" function="internal">
        <lane id=":A2_47_0" index="0" speed="10.36" length="15.38" shape="295.12,900.59 297.80,902.20 300.65,906.95 301.60,913.60"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" shape="292.00,1213.60 291.65,1211.15 290.60,1209.40 288.85,1208.35 286.40,1208.00"/>
        <lane id=":A3_0_1" index="1" speed="7.33" length="11.73" shape="292.00,1213.60 291.65,1209.75 290.60,1207.00 288.85,1205.35 286.40,1204.80"/>
        <lane id=":A3_0_2" index="2" speed="8.10" length="14.57" shape="292.00,1213.60 291.65,1208.35 290.60,1204.60 288.85,1202.35 286.40,1201.60"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="13.89" length="27.37" shape="295.20,1213.60 294.70,1205.50 293.60,1200.00 292.50,1194.50 292.00,1186.40"/>
        <lane id=":A3_3_1" index="1" speed="13.89" length="27.37" shape="295.20,1213.60 295.20,1186.40"/>
        <lane id=":A3_3_2" index="2" speed="13.89" length="27.37" shape="295.20,1213.60 295.70,1205.50 296.80,1200.00 297.90,1194.50 298.40,1186.40"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="11.39" length="16.28" shape="298.40,1213.60 299.35,1204.15 301.99,1197.90"/>
        <lane id=":A3_6_1" index="1" speed="10.88" length="12.29" shape="298.40,1213.60 299.35,1205.55 301.21,1201.80"/>
        <lane id=":A3_6_2" index="2" speed="10.36" length="9.13" shape="298.40,1213.60 299.35,1206.95 300.59,1204.88"/>
    </edge>
    <edge id=":A3_36" function="internal">
        <lane id=":A3_36_0" index="0" speed="11.39" length="13.57" shape="301.99,1197.90 302.20,1197.40 306.95,1193.35 313.60,1192.00"/>
    </edge>
    <edge id=":A3_37" function="internal">
        <lane id=":A3_37_0" index="0" speed="10.88" length="14.85" shape="301.21,1201.80 302.20,1199.80 306.95,1196.35 313.60,1195.20"/>
    </edge>
    <edge id=":A3_38" function="internal">
        <lane id=":A3_38_0" index="0" speed="10.36" length="15.38" shape="300.59,1204.88 302.20,1202.20 306.95,1199.35 313.60,1198.40"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="6.51" length="9.03" shape="313.60,1208.00 311.15,1208.35 309.40,1209.40 308.35,1211.15 308.00,1213.60"/>
        <lane id=":A3_9_1" index="1" speed="7.33" length="11.73" shape="313.60,1208.00 309.75,1208.35 307.00,1209.40 305.35,1211.15 304.80,1213.60"/>
        <lane id=":A3_9_2" index="2" speed="8.10" length="14.57" shape="313.60,1208.00 308.35,1208.35 304.60,1209.40 302.35,1211.15 301.60,1213.60"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" speed="13.89" length="27.37" shape="313.60,1204.80 305.50,1205.30 300.00,1206.40 294.50,1207.50 286.40,1208.00"/>
        <lane id=":A3_12_1" index="1" speed="13.89" length="27.37" shape="313.60,1204.80 286.40,1204.80"/>
        <lane id=":A3_12_2" index="2" speed="13.89" length="27.37" shape="313.60,1204.80 305.50,1204.30 300.00,1203.20 294.50,1202.10 286.40,1201.60"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="11.39" length="16.28" shape="313.60,1201.60 304.15,1200.65 297.90,1198.01"/>
        <lane id=":A3_15_1" index="1" speed="10.88" length="12.29" shape="313.60,1201.60 305.55,1200.65 301.80,1198.79"/>
        <lane id=":A3_15_2" index="2" speed="10.36" length="9.13" shape="313.60,1201.60 306.95,1200.65 304.88,1199.41"/>
    </edge>
    <edge id=":A3_39" function="internal">
        <lane id=":A3_39_0" index="0" speed="11.39" length="13.57" shape="297.90,1198.01 297.40,1197.80 293.35,1193.05 292.00,1186.40"/>
    </edge>
    <edge id=":A3_40" function="internal">
        <lane id=":A3_40_0" index="0" speed="10.88" length="14.85" shape="301.80,1198.79 299.80,1197.80 296.35,1193.05 295.20,1186.40"/>
    </edge>
    <edge id=":A3_41" function="internal">
        <lane id=":A3_41_0" index="0" speed="10.36" length="15.38" shape="304.88,1199.41 302.20,1197.80 299.35,1193.05 298.40,1186.40"/>
    </edge>
    <edge id=":A3_18" function="internal">
        <lane id=":A3_18_0" index="0" speed="6.51" length="9.03" shape="308.00,1186.40 308.35,1188.85 309.40,1190.60 311.15,1191.65 313.60,1192.00"/>
        <lane id=":A3_18_1" index="1" speed="7.33" length="11.73" shape="308.00,1186.40 308.35,1190.25 309.40,1193.00 311.15,1194.65 313.60,1195.20"/>
        <lane id=":A3_18_2" index="2" speed="8.10" length="14.57" shape="308.00,1186.40 308.35,1191.65 309.40,1195.40 311.15,1197.65 313.60,1198.40"/>
    </edge>
    <edge id=":A3_21" function="internal">
        <lane id=":A3_21_0" index="0" speed="13.89" length="27.37" shape="304.80,1186.40 305.30,1194.50 306.40,1200.00 307.50,1205.50 308.00,1213.60"/>
        <lane id=":A3_21_1" index="1" speed="13.89" length="27.37" shape="304.80,1186.40 304.80,1213.60"/>
        <lane id=":A3_21_2" index="2" speed="13.89" length="27.37" shape="304.80,1186.40 304.30,1194.50 303.20,1200.00 302.10,1205.50 301.60,1213.60"/>
    </edge>
    <edge id=":A3_24" function="internal">
        <lane id=":A3_24_0" index="0" speed="11.39" length="16.28" shape="301.60,1186.40 300.65,1195.85 298.01,1202.10"/>
        <lane id=":A3_24_1" index="1" speed="10.88" length="12.29" shape="301.60,1186.40 300.65,1194.45 298.79,1198.20"/>
        <lane id=":A3_24_2" index="2" speed="10.36" length="9.13" shape="301.60,1186.40 300.65,1193.05 299.41,1195.12"/>
    </edge>
    <edge id=":A3_42" function="internal">
        <lane id=":A3_42_0" index="0" speed="11.39" length="13.57" shape="298.01,1202.10 297.80,1202.60 293.05,1206.65 286.40,1208.00"/>
    </edge>
    <edge id=":A3_43" function="internal">
        <lane id=":A3_43_0" index="0" speed="10.88" length="14.85" shape="298.79,1198.20 297.80,1200.20 293.05,1203.65 286.40,1204.80"/>
    </edge>
    <edge id=":A3_44" function="internal">
        <lane id=":A3_44_0" index="0" speed="10.36" length="15.38" shape="299.41,1195.12 297.80,1197.80 293.05,1200.65 286.40,1201.60"/>
    </edge>
    <edge id=":A3_27" function="internal">
        <lane id=":A3_27_0" index="0" speed="6.51" length="9.03" shape="286.40,1192.00 288.85,1191.65 290.60,1190.60 291.65,1188.85 292.00,1186.40"/>
        <lane id=":A3_27_1" index="1" speed="7.33" length="11.73" shape="286.40,1192.00 290.25,1191.65 293.00,1190.60 294.65,1188.85 295.20,1186.40"/>
        <lane id=":A3_27_2" index="2" speed="8.10" length="14.57" shape="286.40,1192.00 291.65,1191.65 295.40,1190.60 297.65,1188.85 298.40,1186.40"/>
    </edge>
    <edge id=":A3_30" function="internal">
        <lane id=":A3_30_0" index="0" speed="13.89" length="27.37" shape="286.40,1195.20 294.50,1194.70 300.00,1193.60 305.50,1192.50 313.60,1192.00"/>
        <lane id=":A3_30_1" index="1" speed="13.89" length="27.37" shape="286.40,1195.20 313.60,1195.20"/>
        <lane id=":A3_30_2" index="2" speed="13.89" length="27.37" shape="286.40,1195.20 294.50,1195.70 300.00,1196.80 305.50,1197.90 313.60,1198.40"/>
    </edge>
    <edge id=":A3_33" function="internal">
        <lane id=":A3_33_0" index="0" speed="11.39" length="16.28" shape="286.40,1198.40 295.85,1199.35 302.10,1201.99"/>
        <lane id=":A3_33_1" index="1" speed="10.88" length="12.29" shape="286.40,1198.40 294.45,1199.35 298.20,1201.21"/>
        <lane id=":A3_33_2" index="2" speed="10.36" length="9.13" shape="286.40,1198.40 293.05,1199.35 295.12,1200.59"/>
    </edge>
    <edge id=":A3_45" function="internal">
        <lane id=":A3_45_0" index="0" speed="11.39" length="13.57" shape="302.10,1201.99 302.60,1202.20 306.65,1206.95 308.00,1213.60"/>
    </edge>
    <edge id=":A3_46" function="internal">
        <lane id=":A3_46_0" index="0" speed="10.88" length="14.85" shape="298.20,1201.21 300.20,1202.20 303.65,1206.95 304.80,1213.60"/>
    </edge>
    <edge id=":A3_47" function="internal">
        <lane id=":A3_47_0" index="0" speed="10.36" length="15.38" shape="295.12,1200.59 297.80,1202.20 300.65,1206.95 301.60,1213.60"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="592.00,313.60 591.65,311.15 590.60,309.40 588.85,308.35 586.40,308.00"/>
        <lane id=":B0_0_1" index="1" speed="7.33" length="11.73" shape="592.00,313.60 591.65,309.75 590.60,307.00 588.85,305.35 586.40,304.80"/>
        <lane id=":B0_0_2" index="2" speed="8.10" length="14.57" shape="592.00,313.60 591.65,308.35 590.60,304.60 588.85,302.35 586.40,301.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="13.89" length="27.37" shape="595.20,313.60 594.70,305.50 593.60,300.00 592.50,294.50 592.00,286.40"/>
        <lane id=":B0_3_1" index="1" speed="13.89" length="27.37" shape="595.20,313.60 595.20,286.40"/>
        <lane id=":B0_3_2" index="2" speed="13.89" length="27.37" shape="595.20,313.60 595.70,305.50 596.80,300.00 597.90,294.50 598.40,286.40"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="11.39" length="16.28" shape="598.40,313.60 599.35,304.15 601.99,297.90"/>
        <lane id=":B0_6_1" index="1" speed="10.88" length="12.29" shape="598.40,313.60 599.35,305.55 601.21,301.80"/>
        <lane id=":B0_6_2" index="2" speed="10.36" length="9.13" shape="598.40,313.60 599.35,306.95 600.59,304.88"/>
    </edge>
    <edge id=":B0_36" function="internal">
        <lane id=":B0_36_0" index="0" speed="11.39" length="13.57" shape="601.99,297.90 602.20,297.40 606.95,293.35 613.60,292.00"/>
    </edge>
    <edge id=":B0_37" function="internal">
        <lane id=":B0_37_0" index="0" speed="10.88" length="14.85" shape="601.21,301.80 602.20,299.80 606.95,296.35 613.60,295.20"/>
    </edge>
    <edge id=":B0_38" function="internal">
        <lane id=":B0_38_0" index="0" speed="10.36" length="15.38" shape="600.59,304.88 602.20,302.20 606.95,299.35 613.60,298.40"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="6.51" length="9.03" shape="613.60,308.00 611.15,308.35 609.40,309.40 608.35,311.15 608.00,313.60"/>
        <lane id=":B0_9_1" index="1" speed="7.33" length="11.73" shape="613.60,308.00 609.75,308.35 607.00,309.40 605.35,311.15 604.80,313.60"/>
        <lane id=":B0_9_2" index="2" speed="8.10" length="14.57" shape="613.60,308.00 608.35,308.35 604.60,309.40 602.35,311.15 601.60,313.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="13.89" length="27.37" shape="613.60,304.80 605.50,305.30 600.00,306.40 594.50,307.50 586.40,308.00"/>
        <lane id=":B0_12_1" index="1" speed="13.89" length="27.37" shape="613.60,304.80 586.40,304.80"/>
        <lane id=":B0_12_2" index="2" speed="13.89" length="27.37" shape="613.60,304.80 605.50,304.30 600.00,303.20 594.50,302.10 586.40,301.60"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="11.39" length="16.28" shape="613.60,301.60 604.15,300.65 597.90,298.01"/>
        <lane id=":B0_15_1" index="1" speed="10.88" length="12.29" shape="613.60,301.60 605.55,300.65 601.80,298.79"/>
        <lane id=":B0_15_2" index="2" speed="10.36" length="9.13" shape="613.60,301.60 606.95,300.65 604.88,299.41"/>
    </edge>
    <edge id=":B0_39" function="internal">
        <lane id=":B0_39_0" index="0" speed="11.39" length="13.57" shape="597.90,298.01 597.40,297.80 593.35,293.05 592.00,286.40"/>
    </edge>
    <edge id=":B0_40" function="internal">
        <lane id=":B0_40_0" index="0" speed="10.88" length="14.85" shape="601.80,298.79 599.80,297.80 596.35,293.05 595.20,286.40"/>
    </edge>
    <edge id=":B0_41" function="internal">
        <lane id=":B0_41_0" index="0" speed="10.36" length="15.38" shape="604.88,299.41 602.20,297.80 599.35,293.05 598.40,286.40"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" speed="6.51" length="9.03" shape="608.00,286.40 608.35,288.85 609.40,290.60 611.15,291.65 613.60,292.00"/>
        <lane id=":B0_18_1" index="1" speed="7.33" length="11.73" shape="608.00,286.40 608.35,290.25 609.40,293.00 611.15,294.65 613.60,295.20"/>
        <lane id=":B0_18_2" index="2" speed="8.10" length="14.57" shape="608.00,286.40 608.35,291.65 609.40,295.40 611.15,297.65 613.60,298.40"/>
    </edge>
    <edge id=":B0_21" function="internal">
        <lane id=":B0_21_0" index="0" speed="13.89" length="27.37" shape="604.80,286.40 605.30,294.50 606.40,300.00 607.50,305.50 608.00,313.60"/>
        <lane id=":B0_21_1" index="1" speed="13.89" length="27.37" shape="604.80,286.40 604.80,313.60"/>
        <lane id=":B0_21_2" index="2" speed="13.89" length="27.37" shape="604.80,286.40 604.30,294.50 603.20,300.00 602.10,305.50 601.60,313.60"/>
    </edge>
    <edge id=":B0_24" function="internal">
        <lane id=":B0_24_0" index="0" speed="11.39" length="16.28" shape="601.60,286.40 600.65,295.85 598.01,302.10"/>
        <lane id=":B0_24_1" index="1" speed="10.88" length="12.29" shape="601.60,286.40 600.65,294.45 598.79,298.20"/>
        <lane id=":B0_24_2" index="2" speed="10.36" length="9.13" shape="601.60,286.40 600.65,293.05 599.41,295.12"/>
    </edge>
    <edge id=":B0_42" function="internal">
        <lane id=":B0_42_0" index="0" speed="11.39" length="13.57" shape="598.01,302.10 597.80,302.60 593.05,306.65 586.40,308.00"/>
    </edge>
    <edge id=":B0_43" function="internal">
        <lane id=":B0_43_0" index="0" speed="10.88" length="14.85" shape="598.79,298.20 597.80,300.20 593.05,303.65 586.40,304.80"/>
    </edge>
    <edge id=":B0_44" function="internal">
        <lane id=":B0_44_0" index="0" speed="10.36" length="15.38" shape="599.41,295.12 597.80,297.80 593.05,300.65 586.40,301.60"/>
    </edge>
    <edge id=":B0_27" function="internal">
        <lane id=":B0_27_0" index="0" speed="6.51" length="9.03" shape="586.40,292.00 588.85,291.65 590.60,290.60 591.65,288.85 592.00,286.40"/>
        <lane id=":B0_27_1" index="1" speed="7.33" length="11.73" shape="586.40,292.00 590.25,291.65 593.00,290.60 594.65,288.85 595.20,286.40"/>
        <lane id=":B0_27_2" index="2" speed="8.10" length="14.57" shape="586.40,292.00 591.65,291.65 595.40,290.60 597.65,288.85 598.40,286.40"/>
    </edge>
    <edge id=":B0_30" function="internal">
        <lane id=":B0_30_0" index="0" speed="13.89" length="27.37" shape="586.40,295.20 594.50,294.70 600.00,293.60 605.50,292.50 613.60,292.00"/>
        <lane id=":B0_30_1" index="1" speed="13.89" length="27.37" shape="586.40,295.20 613.60,295.20"/>
        <lane id=":B0_30_2" index="2" speed="13.89" length="27.37" shape="586.40,295.20 594.50,295.70 600.00,296.80 605.50,297.90 613.60,298.40"/>
    </edge>
    <edge id=":B0_33" function="internal">
        <lane id=":B0_33_0" index="0" speed="11.39" length="16.28" shape="586.40,298.40 595.85,299.35 602.10,301.99"/>
        <lane id=":B0_33_1" index="1" speed="10.88" length="12.29" shape="586.40,298.40 594.45,299.35 598.20,301.21"/>
        <lane id=":B0_33_2" index="2" speed="10.36" length="9.13" shape="586.40,298.40 593.05,299.35 595.12,300.59"/>
    </edge>
    <edge id=":B0_45" function="internal">
        <lane id=":B0_45_0" index="0" speed="11.39" length="13.57" shape="602.10,301.99 602.60,302.20 606.65,306.95 608.00,313.60"/>
    </edge>
    <edge id=":B0_46" function="internal">
        <lane id=":B0_46_0" index="0" speed="10.88" length="14.85" shape="598.20,301.21 600.20,302.20 603.65,306.95 604.80,313.60"/>
    </edge>
    <edge id=":B0_47" function="internal">
        <lane id=":B0_47_0" index="0" speed="10.36" length="15.38" shape="595.12,300.59 597.80,302.20 600.65,306.95 601.60,313.60"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="592.00,613.60 591.65,611.15 590.60,609.40 588.85,608.35 586.40,608.00"/>
        <lane id=":B1_0_1" index="1" speed="7.33" length="11.73" shape="592.00,613.60 591.65,609.75 590.60,607.00 588.85,605.35 586.40,604.80"/>
        <lane id=":B1_0_2" index="2" speed="8.10" length="14.57" shape="592.00,613.60 591.65,608.35 590.60,604.60 588.85,602.35 586.40,601.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="13.89" length="27.37" shape="595.20,613.60 594.70,605.50 593.60,600.00 592.50,594.50 592.00,586.40"/>
        <lane id=":B1_3_1" index="1" speed="13.89" length="27.37" shape="595.20,613.60 595.20,586.40"/>
        <lane id=":B1_3_2" index="2" speed="13.89" length="27.37" shape="595.20,613.60 595.70,605.50 596.80,600.00 597.90,594.50 598.40,586.40"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="11.39" length="16.28" shape="598.40,613.60 599.35,604.15 601.99,597.90"/>
        <lane id=":B1_6_1" index="1" speed="10.88" length="12.29" shape="598.40,613.60 599.35,605.55 601.21,601.80"/>
        <lane id=":B1_6_2" index="2" speed="10.36" length="9.13" shape="598.40,613.60 599.35,606.95 600.59,604.88"/>
    </edge>
    <edge id=":B1_36" function="internal">
        <lane id=":B1_36_0" index="0" speed="11.39" length="13.57" shape="601.99,597.90 602.20,597.40 606.95,593.35 613.60,592.00"/>
    </edge>
    <edge id=":B1_37" function="internal">
        <lane id=":B1_37_0" index="0" speed="10.88" length="14.85" shape="601.21,601.80 602.20,599.80 606.95,596.35 613.60,595.20"/>
    </edge>
    <edge id=":B1_38" function="internal">
        <lane id=":B1_38_0" index="0" speed="10.36" length="15.38" shape="600.59,604.88 602.20,602.20 606.95,599.35 613.60,598.40"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="6.51" length="9.03" shape="613.60,608.00 611.15,608.35 609.40,609.40 608.35,611.15 608.00,613.60"/>
        <lane id=":B1_9_1" index="1" speed="7.33" length="11.73" shape="613.60,608.00 609.75,608.35 607.00,609.40 605.35,611.15 604.80,613.60"/>
        <lane id=":B1_9_2" index="2" speed="8.10" length="14.57" shape="613.60,608.00 608.35,608.35 604.60,609.40 602.35,611.15 601.60,613.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="13.89" length="27.37" shape="613.60,604.80 605.50,605.30 600.00,606.40 594.50,607.50 586.40,608.00"/>
        <lane id=":B1_12_1" index="1" speed="13.89" length="27.37" shape="613.60,604.80 586.40,604.80"/>
        <lane id=":B1_12_2" index="2" speed="13.89" length="27.37" shape="613.60,604.80 605.50,604.30 600.00,603.20 594.50,602.10 586.40,601.60"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="11.39" length="16.28" shape="613.60,601.60 604.15,600.65 597.90,598.01"/>
        <lane id=":B1_15_1" index="1" speed="10.88" length="12.29" shape="613.60,601.60 605.55,600.65 601.80,598.79"/>
        <lane id=":B1_15_2" index="2" speed="10.36" length="9.13" shape="613.60,601.60 606.95,600.65 604.88,599.41"/>
    </edge>
    <edge id=":B1_39" function="internal">
        <lane id=":B1_39_0" index="0" speed="11.39" length="13.57" shape="597.90,598.01 597.40,597.80 593.35,593.05 592.00,586.40"/>
    </edge>
    <edge id=":B1_40" function="internal">
        <lane id=":B1_40_0" index="0" speed="10.88" length="14.85" shape="601.80,598.79 599.80,597.80 596.35,593.05 595.20,586.40"/>
    </edge>
    <edge id=":B1_41" function="internal">
        <lane id=":B1_41_0" index="0" speed="10.36" length="15.38" shape="604.88,599.41 602.20,597.80 599.35,593.05 598.40,586.40"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="6.51" length="9.03" shape="608.00,586.40 608.35,588.85 609.40,590.60 611.15,591.65 613.60,592.00"/>
        <lane id=":B1_18_1" index="1" speed="7.33" length="11.73" shape="608.00,586.40 608.35,590.25 609.40,593.00 611.15,594.65 613.60,595.20"/>
        <lane id=":B1_18_2" index="2" speed="8.10" length="14.57" shape="608.00,586.40 608.35,591.65 609.40,595.40 611.15,597.65 613.60,598.40"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" speed="13.89" length="27.37" shape="604.80,586.40 605.30,594.50 606.40,600.00 607.50,605.50 608.00,613.60"/>
        <lane id=":B1_21_1" index="1" speed="13.89" length="27.37" shape="604.80,586.40 604.80,613.60"/>
        <lane id=":B1_21_2" index="2" speed="13.89" length="27.37" shape="604.80,586.40 604.30,594.50 603.20,600.00 602.10,605.50 601.60,613.60"/>
    </edge>
    <edge id=":B1_24" function="internal">
        <lane id=":B1_24_0" index="0" speed="11.39" length="16.28" shape="601.60,586.40 600.65,595.85 598.01,602.10"/>
        <lane id=":B1_24_1" index="1" speed="10.88" length="12.29" shape="601.60,586.40 600.65,594.45 598.79,598.20"/>
        <lane id=":B1_24_2" index="2" speed="10.36" length="9.13" shape="601.60,586.40 600.65,593.05 599.41,595.12"/>
    </edge>
    <edge id=":B1_42" function="internal">
        <lane id=":B1_42_0" index="0" speed="11.39" length="13.57" shape="598.01,602.10 597.80,602.60 593.05,606.65 586.40,608.00"/>
    </edge>
    <edge id=":B1_43" function="internal">
        <lane id=":B1_43_0" index="0" speed="10.88" length="14.85" shape="598.79,598.20 597.80,600.20 593.05,603.65 586.40,604.80"/>
    </edge>
    <edge id=":B1_44" function="internal">
        <lane id=":B1_44_0" index="0" speed="10.36" length="15.38" shape="599.41,595.12 597.80,597.80 593.05,600.65 586.40,601.60"/>
    </edge>
    <edge id=":B1_27" function="internal">
        <lane id=":B1_27_0" index="0" speed="6.51" length="9.03" shape="586.40,592.00 588.85,591.65 590.60,590.60 591.65,588.85 592.00,586.40"/>
        <lane id=":B1_27_1" index="1" speed="7.33" length="11.73" shape="586.40,592.00 590.25,591.65 593.00,590.60 594.65,588.85 595.20,586.40"/>
        <lane id=":B1_27_2" index="2" speed="8.10" length="14.57" shape="586.40,592.00 591.65,591.65 595.40,590.60 597.65,588.85 598.40,586.40"/>
    </edge>
    <edge id=":B1_30" function="internal">
        <lane id=":B1_30_0" index="0" speed="13.89" length="27.37" shape="586.40,595.20 594.50,594.70 600.00,593.60 605.50,592.50 613.60,592.00"/>
        <lane id=":B1_30_1" index="1" speed="13.89" length="27.37" shape="586.40,595.20 613.60,595.20"/>
        <lane id=":B1_30_2" index="2" speed="13.89" length="27.37" shape="586.40,595.20 594.50,595.70 600.00,596.80 605.50,597.90 613.60,598.40"/>
    </edge>
    <edge id=":B1_33" function="internal">
        <lane id=":B1_33_0" index="0" speed="11.39" length="16.28" shape="586.40,598.40 595.85,599.35 602.10,601.99"/>
        <lane id=":B1_33_1" index="1" speed="10.88" length="12.29" shape="586.40,598.40 594.45,599.35 598.20,601.21"/>
        <lane id=":B1_33_2" index="2" speed="10.36" length="9.13" shape="586.40,598.40 593.05,599.35 595.12,600.59"/>
    </edge>
    <edge id=":B1_45" function="internal">
        <lane id=":B1_45_0" index="0" speed="11.39" length="13.57" shape="602.10,601.99 602.60,602.20 606.65,606.95 608.00,613.60"/>
    </edge>
    <edge id=":B1_46" function="internal">
        <lane id=":B1_46_0" index="0" speed="10.88" length="14.85" shape="598.20,601.21 600.20,602.20 603.65,606.95 604.80,613.60"/>
    </edge>
    <edge id=":B1_47" function="internal">
        <lane id=":B1_47_0" index="0" speed="10.36" length="15.38" shape="595.12,600.59 597.80,602.20 600.65,606.95 601.60,613.60"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" shape="592.00,913.60 591.65,911.15 590.60,909.40 588.85,908.35 586.40,908.00"/>
        <lane id=":B2_0_1" index="1" speed="7.33" length="11.73" shape="592.00,913.60 591.65,909.75 590.60,907.00 588.85,905.35 586.40,904.80"/>
        <lane id=":B2_0_2" index="2" speed="8.10" length="14.57" shape="592.00,913.60 591.65,908.35 590.60,904.60 588.85,902.35 586.40,901.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="13.89" length="27.37" shape="595.20,913.60 594.70,905.50 593.60,900.00 592.50,894.50 592.00,886.40"/>
        <lane id=":B2_3_1" index="1" speed="13.89" length="27.37" shape="595.20,913.60 595.20,886.40"/>
        <lane id=":B2_3_2" index="2" speed="13.89" length="27.37" shape="595.20,913.60 595.70,905.50 596.80,900.00 597.90,894.50 598.40,886.40"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="11.39" length="16.28" shape="598.40,913.60 599.35,904.15 601.99,897.90"/>
        <lane id=":B2_6_1" index="1" speed="10.88" length="12.29" shape="598.40,913.60 599.35,905.55 601.21,901.80"/>
        <lane id=":B2_6_2" index="2" speed="10.36" length="9.13" shape="598.40,913.60 599.35,906.95 600.59,904.88"/>
    </edge>
    <edge id=":B2_36" function="internal">
        <lane id=":B2_36_0" index="0" speed="11.39" length="13.57" shape="601.99,897.90 602.20,897.40 606.95,893.35 613.60,892.00"/>
    </edge>
    <edge id=":B2_37" function="internal">
        <lane id=":B2_37_0" index="0" speed="10.88" length="14.85" shape="601.21,901.80 602.20,899.80 606.95,896.35 613.60,895.20"/>
    </edge>
    <edge id=":B2_38" function="internal">
        <lane id=":B2_38_0" index="0" speed="10.36" length="15.38" shape="600.59,904.88 602.20,902.20 606.95,899.35 613.60,898.40"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="6.51" length="9.03" shape="613.60,908.00 611.15,908.35 609.40,909.40 608.35,911.15 608.00,913.60"/>
        <lane id=":B2_9_1" index="1" speed="7.33" length="11.73" shape="613.60,908.00 609.75,908.35 607.00,909.40 605.35,911.15 604.80,913.60"/>
        <lane id=":B2_9_2" index="2" speed="8.10" length="14.57" shape="613.60,908.00 608.35,908.35 604.60,909.40 602.35,911.15 601.60,913.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="13.89" length="27.37" shape="613.60,904.80 605.50,905.30 600.00,906.40 594.50,907.50 586.40,908.00"/>
        <lane id=":B2_12_1" index="1" speed="13.89" length="27.37" shape="613.60,904.80 586.40,904.80"/>
        <lane id=":B2_12_2" index="2" speed="13.89" length="27.37" shape="613.60,904.80 605.50,904.30 600.00,903.20 594.50,902.10 586.40,901.60"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="11.39" length="16.28" shape="613.60,901.60 604.15,900.65 597.90,898.01"/>
        <lane id=":B2_15_1" index="1" speed="10.88" length="12.29" shape="613.60,901.60 605.55,900.65 601.80,898.79"/>
        <lane id=":B2_15_2" index="2" speed="10.36" length="9.13" shape="613.60,901.60 606.95,900.65 604.88,899.41"/>
    </edge>
    <edge id=":B2_39" function="internal">
        <lane id=":B2_39_0" index="0" speed="11.39" length="13.57" shape="597.90,898.01 597.40,897.80 593.35,893.05 592.00,886.40"/>
    </edge>
    <edge id=":B2_40" function="internal">
        <lane id=":B2_40_0" index="0" speed="10.88" length="14.85" shape="601.80,898.79 599.80,897.80 596.35,893.05 595.20,886.40"/>
    </edge>
    <edge id=":B2_41" function="internal">
        <lane id=":B2_41_0" index="0" speed="10.36" length="15.38" shape="604.88,899.41 602.20,897.80 599.35,893.05 598.40,886.40"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="6.51" length="9.03" shape="608.00,886.40 608.35,888.85 609.40,890.60 611.15,891.65 613.60,892.00"/>
        <lane id=":B2_18_1" index="1" speed="7.33" length="11.73" shape="608.00,886.40 608.35,890.25 609.40,893.00 611.15,894.65 613.60,895.20"/>
        <lane id=":B2_18_2" index="2" speed="8.10" length="14.57" shape="608.00,886.40 608.35,891.65 609.40,895.40 611.15,897.65 613.60,898.40"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" speed="13.89" length="27.37" shape="604.80,886.40 605.30,894.50 606.40,900.00 607.50,905.50 608.00,913.60"/>
        <lane id=":B2_21_1" index="1" speed="13.89" length="27.37" shape="604.80,886.40 604.80,913.60"/>
        <lane id=":B2_21_2" index="2" speed="13.89" length="27.37" shape="604.80,886.40 604.30,894.50 603.20,900.00 602.10,905.50 601.60,913.60"/>
    </edge>
    <edge id=":B2_24" function="internal">
        <lane id=":B2_24_0" index="0" speed="11.39" length="16.28" shape="601.60,886.40 600.65,895.85 598.01,902.10"/>
        <lane id=":B2_24_1" index="1" speed="10.88" length="12.29" shape="601.60,886.40 600.65,894.45 598.79,898.20"/>
        <lane id=":B2_24_2" index="2" speed="10.36" length="9.13" shape="601.60,886.40 600.65,893.05 599.41,895.12"/>
    </edge>
    <edge id=":B2_42" function="internal">
        <lane id=":B2_42_0" index="0" speed="11.39" length="13.57" shape="598.01,902.10 597.80,902.60 593.05,906.65 586.40,908.00"/>
    </edge>
    <edge id=":B2_43" function="internal">
        <lane id=":B2_43_0" index="0" speed="10.88" length="14.85" shape="598.79,898.20 597.80,900.20 593.05,903.65 586.40,904.80"/>
    </edge>
    <edge id=":B2_44" function="internal">
        <lane id=":B2_44_0" index="0" speed="10.36" length="15.38" shape="599.41,895.12 597.80,897.80 593.05,900.65 586.40,901.60"/>
    </edge>
    <edge id=":B2_27" function="internal">
        <lane id=":B2_27_0" index="0" speed="6.51" length="9.03" shape="586.40,892.00 588.85,891.65 590.60,890.60 591.65,888.85 592.00,886.40"/>
        <lane id=":B2_27_1" index="1" speed="7.33" length="11.73" shape="586.40,892.00 590.25,891.65 593.00,890.60 594.65,888.85 595.20,886.40"/>
        <lane id=":B2_27_2" index="2" speed="8.10" length="14.57" shape="586.40,892.00 591.65,891.65 595.40,890.60 597.65,888.85 598.40,886.40"/>
    </edge>
    <edge id=":B2_30" function="internal">
        <lane id=":B2_30_0" index="0" speed="13.89" length="27.37" shape="586.40,895.20 594.50,894.70 600.00,893.60 605.50,892.50 613.60,892.00"/>
        <lane id=":B2_30_1" index="1" speed="13.89" length="27.37" shape="586.40,895.20 613.60,895.20"/>
        <lane id=":B2_30_2" index="2" speed="13.89" length="27.37" shape="586.40,895.20 594.50,895.70 600.00,896.80 605.50,897.90 613.60,898.40"/>
    </edge>
    <edge id=":B2_33" function="internal">
        <lane id=":B2_33_0" index="0" speed="11.39" length="16.28" shape="586.40,898.40 595.85,899.35 602.10,901.99"/>
        <lane id=":B2_33_1" index="1" speed="10.88" length="12.29" shape="586.40,898.40 594.45,899.35 598.20,901.21"/>
        <lane id=":B2_33_2" index="2" speed="10.36" length="9.13" shape="586.40,898.40 593.05,899.35 595.12,900.59"/>
    </edge>
    <edge id=":B2_45" function="internal">
        <lane id=":B2_45_0" index="0" speed="11.39" length="13.57" shape="602.10,901.99 602.60,902.20 606.65,906.95 608.00,913.60"/>
    </edge>
    <edge id=":B2_46" function="internal">
        <lane id=":B2_46_0" index="0" speed="10.88" length="14.85" shape="598.20,901.21 600.20,902.20 603.65,906.95 604.80,913.60"/>
    </edge>
    <edge id=":B2_47" function="internal">
        <lane id=":B2_47_0" index="0" speed="10.36" length="15.38" shape="595.12,900.59 597.80,902.20 600.65,906.95 601.60,913.60"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" shape="592.00,1213.60 591.65,1211.15 590.60,1209.40 588.85,1208.35 586.40,1208.00"/>
        <lane id=":B3_0_1" index="1" speed="7.33" length="11.73" shape="592.00,1213.60 591.65,1209.75 590.60,1207.00 588.85,1205.35 586.40,1204.80"/>
        <lane id=":B3_0_2" index="2" speed="8.10" length="14.57" shape="592.00,1213.60 591.65,1208.35 590.60,1204.60 588.85,1202.35 586.40,1201.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="13.89" length="27.37" shape="595.20,1213.60 594.70,1205.50 593.60,1200.00 592.50,1194.50 592.00,1186.40"/>
        <lane id=":B3_3_1" index="1" speed="13.89" length="27.37" shape="595.20,1213.60 595.20,1186.40"/>
        <lane id=":B3_3_2" index="2" speed="13.89" length="27.37" shape="595.20,1213.60 595.70,1205.50 596.80,1200.00 597.90,1194.50 598.40,1186.40"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="11.39" length="16.28" shape="598.40,1213.60 599.35,1204.15 601.99,1197.90"/>
        <lane id=":B3_6_1" index="1" speed="10.88" length="12.29" shape="598.40,1213.60 599.35,1205.55 601.21,1201.80"/>
        <lane id=":B3_6_2" index="2" speed="10.36" length="9.13" shape="598.40,1213.60 599.35,1206.95 600.59,1204.88"/>
    </edge>
    <edge id=":B3_36" function="internal">
        <lane id=":B3_36_0" index="0" speed="11.39" length="13.57" shape="601.99,1197.90 602.20,1197.40 606.95,1193.35 613.60,1192.00"/>
    </edge>
    <edge id=":B3_37" function="internal">
        <lane id=":B3_37_0" index="0" speed="10.88" length="14.85" shape="601.21,1201.80 602.20,1199.80 606.95,1196.35 613.60,1195.20"/>
    </edge>
    <edge id=":B3_38" function="internal">
        <lane id=":B3_38_0" index="0" speed="10.36" length="15.38" shape="600.59,1204.88 602.20,1202.20 606.95,1199.35 613.60,1198.40"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="6.51" length="9.03" shape="613.60,1208.00 611.15,1208.35 609.40,1209.40 608.35,1211.15 608.00,1213.60"/>
        <lane id=":B3_9_1" index="1" speed="7.33" length="11.73" shape="613.60,1208.00 609.75,1208.35 607.00,1209.40 605.35,1211.15 604.80,1213.60"/>
        <lane id=":B3_9_2" index="2" speed="8.10" length="14.57" shape="613.60,1208.00 608.35,1208.35 604.60,1209.40 602.35,1211.15 601.60,1213.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="13.89" length="27.37" shape="613.60,1204.80 605.50,1205.30 600.00,1206.40 594.50,1207.50 586.40,1208.00"/>
        <lane id=":B3_12_1" index="1" speed="13.89" length="27.37" shape="613.60,1204.80 586.40,1204.80"/>
        <lane id=":B3_12_2" index="2" speed="13.89" length="27.37" shape="613.60,1204.80 605.50,1204.30 600.00,1203.20 594.50,1202.10 586.40,1201.60"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="11.39" length="16.28" shape="613.60,1201.60 604.15,1200.65 597.90,1198.01"/>
        <lane id=":B3_15_1" index="1" speed="10.88" length="12.29" shape="613.60,1201.60 605.55,1200.65 601.80,1198.79"/>
        <lane id=":B3_15_2" index="2" speed="10.36" length="9.13" shape="613.60,1201.60 606.95,1200.65 604.88,1199.41"/>
    </edge>
    <edge id=":B3_39" function="internal">
        <lane id=":B3_39_0" index="0" speed="11.39" length="13.57" shape="597.90,1198.01 597.40,1197.80 593.35,1193.05 592.00,1186.40"/>
    </edge>
    <edge id=":B3_40" function="internal">
        <lane id=":B3_40_0" index="0" speed="10.88" length="14.85" shape="601.80,1198.79 599.80,1197.80 596.35,1193.05 595.20,1186.40"/>
    </edge>
    <edge id=":B3_41" function="internal">
        <lane id=":B3_41_0" index="0" speed="10.36" length="15.38" shape="604.88,1199.41 602.20,1197.80 599.35,1193.05 598.40,1186.40"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="6.51" length="9.03" shape="608.00,1186.40 608.35,1188.85 609.40,1190.60 611.15,1191.65 613.60,1192.00"/>
        <lane id=":B3_18_1" index="1" speed="7.33" length="11.73" shape="608.00,1186.40 608.35,1190.25 609.40,1193.00 611.15,1194.65 613.60,1195.20"/>
        <lane id=":B3_18_2" index="2" speed="8.10" length="14.57" shape="608.00,1186.40 608.35,1191.65 609.40,1195.40 611.15,1197.65 613.60,1198.40"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" speed="13.89" length="27.37" shape="604.80,1186.40 605.30,1194.50 606.40,1200.00 607.50,1205.50 608.00,1213.60"/>
        <lane id=":B3_21_1" index="1" speed="13.89" length="27.37" shape="604.80,1186.40 604.80,1213.60"/>
        <lane id=":B3_21_2" index="2" speed="13.89" length="27.37" shape="604.80,1186.40 604.30,1194.50 603.20,1200.00 602.10,1205.50 601.60,1213.60"/>
    </edge>
    <edge id=":B3_24" function="internal">
        <lane id=":B3_24_0" index="0" speed="11.39" length="16.28" shape="601.60,1186.40 600.65,1195.85 598.01,1202.10"/>
        <lane id=":B3_24_1" index="1" speed="10.88" length="12.29" shape="601.60,1186.40 600.65,1194.45 598.79,1198.20"/>
        <lane id=":B3_24_2" index="2" speed="10.36" length="9.13" shape="601.60,1186.40 600.65,1193.05 599.41,1195.12"/>
    </edge>
    <edge id=":B3_42" function="internal">
        <lane id=":B3_42_0" index="0" speed="11.39" length="13.57" shape="598.01,1202.10 597.80,1202.60 593.05,1206.65 586.40,1208.00"/>
    </edge>
    <edge id=":B3_43" function="internal">
        <lane id=":B3_43_0" index="0" speed="10.88" length="14.85" shape="598.79,1198.20 597.80,1200.20 593.05,1203.65 586.40,1204.80"/>
    </edge>
    <edge id=":B3_44" function="internal">
        <lane id=":B3_44_0" index="0" speed="10.36" length="15.38" shape="599.41,1195.12 597.80,1197.80 593.05,1200.65 586.40,1201.60"/>
    </edge>
    <edge id=":B3_27" function="internal">
        <lane id=":B3_27_0" index="0" speed="6.51" length="9.03" shape="586.40,1192.00 588.85,1191.65 590.60,1190.60 591.65,1188.85 592.00,1186.40"/>
        <lane id=":B3_27_1" index="1" speed="7.33" length="11.73" shape="586.40,1192.00 590.25,1191.65 593.00,1190.60 594.65,1188.85 595.20,1186.40"/>
        <lane id=":B3_27_2" index="2" speed="8.10" length="14.57" shape="586.40,1192.00 591.65,1191.65 595.40,1190.60 597.65,1188.85 598.40,1186.40"/>
    </edge>
    <edge id=":B3_30" function="internal">
        <lane id=":B3_30_0" index="0" speed="13.89" length="27.37" shape="586.40,1195.20 594.50,1194.70 600.00,1193.60 605.50,1192.50 613.60,1192.00"/>
        <lane id=":B3_30_1" index="1" speed="13.89" length="27.37" shape="586.40,1195.20 613.60,1195.20"/>
        <lane id=":B3_30_2" index="2" speed="13.89" length="27.37" shape="586.40,1195.20 594.50,1195.70 600.00,1196.80 605.50,1197.90 613.60,1198.40"/>
    </edge>
    <edge id=":B3_33" function="internal">
        <lane id=":B3_33_0" index="0" speed="11.39" length="16.28" shape="586.40,1198.40 595.85,1199.35 602.10,1201.99"/>
        <lane id=":B3_33_1" index="1" speed="10.88" length="12.29" shape="586.40,1198.40 594.45,1199.35 598.20,1201.21"/>
        <lane id=":B3_33_2" index="2" speed="10.36" length="9.13" shape="586.40,1198.40 593.05,1199.35 595.12,1200.59"/>
    </edge>
    <edge id=":B3_45" function="internal">
        <lane id=":B3_45_0" index="0" speed="11.39" length="13.57" shape="602.10,1201.99 602.60,1202.20 606.65,1206.95 608.00,1213.60"/>
    </edge>
    <edge id=":B3_46" function="internal">
        <lane id=":B3_46_0" index="0" speed="10.88" length="14.85" shape="598.20,1201.21 600.20,1202.20 603.65,1206.95 604.80,1213.60"/>
    </edge>
    <edge id=":B3_47" function="internal">
        <lane id=":B3_47_0" index="0" speed="10.36" length="15.38" shape="595.12,1200.59 597.80,1202.20 600.65,1206.95 601.60,1213.60"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" shape="892.00,313.60 891.65,311.15 890.60,309.40 888.85,308.35 886.40,308.00"/>
        <lane id=":C0_0_1" index="1" speed="7.33" length="11.73" shape="892.00,313.60 891.65,309.75 890.60,307.00 888.85,305.35 886.40,304.80"/>
        <lane id=":C0_0_2" index="2" speed="8.10" length="14.57" shape="892.00,313.60 891.65,308.35 890.60,304.60 888.85,302.35 886.40,301.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="13.89" length="27.37" shape="895.20,313.60 894.70,305.50 893.60,300.00 892.50,294.50 892.00,286.40"/>
        <lane id=":C0_3_1" index="1" speed="13.89" length="27.37" shape="895.20,313.60 895.20,286.40"/>
        <lane id=":C0_3_2" index="2" speed="13.89" length="27.37" shape="895.20,313.60 895.70,305.50 896.80,300.00 897.90,294.50 898.40,286.40"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="11.39" length="16.28" shape="898.40,313.60 899.35,304.15 901.99,297.90"/>
        <lane id=":C0_6_1" index="1" speed="10.88" length="12.29" shape="898.40,313.60 899.35,305.55 901.21,301.80"/>
        <lane id=":C0_6_2" index="2" speed="10.36" length="9.13" shape="898.40,313.60 899.35,306.95 900.59,304.88"/>
    </edge>
    <edge id=":C0_36" function="internal">
        <lane id=":C0_36_0" index="0" speed="11.39" length="13.57" shape="901.99,297.90 902.20,297.40 906.95,293.35 913.60,292.00"/>
    </edge>
    <edge id=":C0_37" function="internal">
        <lane id=":C0_37_0" index="0" speed="10.88" length="14.85" shape="901.21,301.80 902.20,299.80 906.95,296.35 913.60,295.20"/>
    </edge>
    <edge id=":C0_38" function="internal">
        <lane id=":C0_38_0" index="0" speed="10.36" length="15.38" shape="900.59,304.88 902.20,302.20 906.95,299.35 913.60,298.40"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="6.51" length="9.03" shape="913.60,308.00 911.15,308.35 909.40,309.40 908.35,311.15 908.00,313.60"/>
        <lane id=":C0_9_1" index="1" speed="7.33" length="11.73" shape="913.60,308.00 909.75,308.35 907.00,309.40 905.35,311.15 904.80,313.60"/>
        <lane id=":C0_9_2" index="2" speed="8.10" length="14.57" shape="913.60,308.00 908.35,308.35 904.60,309.40 902.35,311.15 901.60,313.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="13.89" length="27.37" shape="913.60,304.80 905.50,305.30 900.00,306.40 894.50,307.50 886.40,308.00"/>
        <lane id=":C0_12_1" index="1" speed="13.89" length="27.37" shape="913.60,304.80 886.40,304.80"/>
        <lane id=":C0_12_2" index="2" speed="13.89" length="27.37" shape="913.60,304.80 905.50,304.30 900.00,303.20 894.50,302.10 886.40,301.60"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="11.39" length="16.28" shape="913.60,301.60 904.15,300.65 897.90,298.01"/>
        <lane id=":C0_15_1" index="1" speed="10.88" length="12.29" shape="913.60,301.60 905.55,300.65 901.80,298.79"/>
        <lane id=":C0_15_2" index="2" speed="10.36" length="9.13" shape="913.60,301.60 906.95,300.65 904.88,299.41"/>
    </edge>
    <edge id=":C0_39" function="internal">
        <lane id=":C0_39_0" index="0" speed="11.39" length="13.57" shape="897.90,298.01 897.40,297.80 893.35,293.05 892.00,286.40"/>
    </edge>
    <edge id=":C0_40" function="internal">
        <lane id=":C0_40_0" index="0" speed="10.88" length="14.85" shape="901.80,298.79 899.80,297.80 896.35,293.05 895.20,286.40"/>
    </edge>
    <edge id=":C0_41" function="internal">
        <lane id=":C0_41_0" index="0" speed="10.36" length="15.38" shape="904.88,299.41 902.20,297.80 899.35,293.05 898.40,286.40"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" speed="6.51" length="9.03" shape="908.00,286.40 908.35,288.85 909.40,290.60 911.15,291.65 913.60,292.00"/>
        <lane id=":C0_18_1" index="1" speed="7.33" length="11.73" shape="908.00,286.40 908.35,290.25 909.40,293.00 911.15,294.65 913.60,295.20"/>
        <lane id=":C0_18_2" index="2" speed="8.10" length="14.57" shape="908.00,286.40 908.35,291.65 909.40,295.40 911.15,297.65 913.60,298.40"/>
    </edge>
    <edge id=":C0_21" function="internal">
        <lane id=":C0_21_0" index="0" speed="13.89" length="27.37" shape="904.80,286.40 905.30,294.50 906.40,300.00 907.50,305.50 908.00,313.60"/>
        <lane id=":C0_21_1" index="1" speed="13.89" length="27.37" shape="904.80,286.40 904.80,313.60"/>
        <lane id=":C0_21_2" index="2" speed="13.89" length="27.37" shape="904.80,286.40 904.30,294.50 903.20,300.00 902.10,305.50 901.60,313.60"/>
    </edge>
    <edge id=":C0_24" function="internal">
        <lane id=":C0_24_0" index="0" speed="11.39" length="16.28" shape="901.60,286.40 900.65,295.85 898.01,302.10"/>
        <lane id=":C0_24_1" index="1" speed="10.88" length="12.29" shape="901.60,286.40 900.65,294.45 898.79,298.20"/>
        <lane id=":C0_24_2" index="2" speed="10.36" length="9.13" shape="901.60,286.40 900.65,293.05 899.41,295.12"/>
    </edge>
    <edge id=":C0_42" function="internal">
        <lane id=":C0_42_0" index="0" speed="11.39" length="13.57" shape="898.01,302.10 897.80,302.60 893.05,306.65 886.40,308.00"/>
    </edge>
    <edge id=":C0_43" function="internal">
        <lane id=":C0_43_0" index="0" speed="10.88" length="14.85" shape="898.79,298.20 897.80,300.20 893.05,303.65 886.40,304.80"/>
    </edge>
    <edge id=":C0_44" function="internal">
        <lane id=":C0_44_0" index="0" speed="10.36" length="15.38" shape="899.41,295.12 897.80,297.80 893.05,300.65 886.40,301.60"/>
    </edge>
    <edge id=":C0_27" function="internal">
        <lane id=":C0_27_0" index="0" speed="6.51" length="9.03" shape="886.40,292.00 888.85,291.65 890.60,290.60 891.65,288.85 892.00,286.40"/>
        <lane id=":C0_27_1" index="1" speed="7.33" length="11.73" shape="886.40,292.00 890.25,291.65 893.00,290.60 894.65,288.85 895.20,286.40"/>
        <lane id=":C0_27_2" index="2" speed="8.10" length="14.57" shape="886.40,292.00 891.65,291.65 895.40,290.60 897.65,288.85 898.40,286.40"/>
    </edge>
    <edge id=":C0_30" function="internal">
        <lane id=":C0_30_0" index="0" speed="13.89" length="27.37" shape="886.40,295.20 894.50,294.70 900.00,293.60 905.50,292.50 913.60,292.00"/>
        <lane id=":C0_30_1" index="1" speed="13.89" length="27.37" shape="886.40,295.20 913.60,295.20"/>
        <lane id=":C0_30_2" index="2" speed="13.89" length="27.37" shape="886.40,295.20 894.50,295.70 900.00,296.80 905.50,297.90 913.60,298.40"/>
    </edge>
    <edge id=":C0_33" function="internal">
        <lane id=":C0_33_0" index="0" speed="11.39" length="16.28" shape="886.40,298.40 895.85,299.35 902.10,301.99"/>
        <lane id=":C0_33_1" index="1" speed="10.88" length="12.29" shape="886.40,298.40 894.45,299.35 898.20,301.21"/>
        <lane id=":C0_33_2" index="2" speed="10.36" length="9.13" shape="886.40,298.40 893.05,299.35 895.12,300.59"/>
    </edge>
    <edge id=":C0_45" function="internal">
        <lane id=":C0_45_0" index="0" speed="11.39" length="13.57" shape="902.10,301.99 902.60,302.20 906.65,306.95 908.00,313.60"/>
    </edge>
    <edge id=":C0_46" function="internal">
        <lane id=":C0_46_0" index="0" speed="10.88" length="14.85" shape="898.20,301.21 900.20,302.20 903.65,306.95 904.80,313.60"/>
    </edge>
    <edge id=":C0_47" function="internal">
        <lane id=":C0_47_0" index="0" speed="10.36" length="15.38" shape="895.12,300.59 897.80,302.20 900.65,306.95 901.60,313.60"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="892.00,613.60 891.65,611.15 890.60,609.40 888.85,608.35 886.40,608.00"/>
        <lane id=":C1_0_1" index="1" speed="7.33" length="11.73" shape="892.00,613.60 891.65,609.75 890.60,607.00 888.85,605.35 886.40,604.80"/>
        <lane id=":C1_0_2" index="2" speed="8.10" length="14.57" shape="892.00,613.60 891.65,608.35 890.60,604.60 888.85,602.35 886.40,601.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="13.89" length="27.37" shape="895.20,613.60 894.70,605.50 893.60,600.00 892.50,594.50 892.00,586.40"/>
        <lane id=":C1_3_1" index="1" speed="13.89" length="27.37" shape="895.20,613.60 895.20,586.40"/>
        <lane id=":C1_3_2" index="2" speed="13.89" length="27.37" shape="895.20,613.60 895.70,605.50 896.80,600.00 897.90,594.50 898.40,586.40"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="11.39" length="16.28" shape="898.40,613.60 899.35,604.15 901.99,597.90"/>
        <lane id=":C1_6_1" index="1" speed="10.88" length="12.29" shape="898.40,613.60 899.35,605.55 901.21,601.80"/>
        <lane id=":C1_6_2" index="2" speed="10.36" length="9.13" shape="898.40,613.60 899.35,606.95 900.59,604.88"/>
    </edge>
    <edge id=":C1_36" function="internal">
        <lane id=":C1_36_0" index="0" speed="11.39" length="13.57" shape="901.99,597.90 902.20,597.40 906.95,593.35 913.60,592.00"/>
    </edge>
    <edge id=":C1_37" function="internal">
        <lane id=":C1_37_0" index="0" speed="10.88" length="14.85" shape="901.21,601.80 902.20,599.80 906.95,596.35 913.60,595.20"/>
    </edge>
    <edge id=":C1_38" function="internal">
        <lane id=":C1_38_0" index="0" speed="10.36" length="15.38" shape="900.59,604.88 902.20,602.20 906.95,599.35 913.60,598.40"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="6.51" length="9.03" shape="913.60,608.00 911.15,608.35 909.40,609.40 908.35,611.15 908.00,613.60"/>
        <lane id=":C1_9_1" index="1" speed="7.33" length="11.73" shape="913.60,608.00 909.75,608.35 907.00,609.40 905.35,611.15 904.80,613.60"/>
        <lane id=":C1_9_2" index="2" speed="8.10" length="14.57" shape="913.60,608.00 908.35,608.35 904.60,609.40 902.35,611.15 901.60,613.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="13.89" length="27.37" shape="913.60,604.80 905.50,605.30 900.00,606.40 894.50,607.50 886.40,608.00"/>
        <lane id=":C1_12_1" index="1" speed="13.89" length="27.37" shape="913.60,604.80 886.40,604.80"/>
        <lane id=":C1_12_2" index="2" speed="13.89" length="27.37" shape="913.60,604.80 905.50,604.30 900.00,603.20 894.50,602.10 886.40,601.60"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="11.39" length="16.28" shape="913.60,601.60 904.15,600.65 897.90,598.01"/>
        <lane id=":C1_15_1" index="1" speed="10.88" length="12.29" shape="913.60,601.60 905.55,600.65 901.80,598.79"/>
        <lane id=":C1_15_2" index="2" speed="10.36" length="9.13" shape="913.60,601.60 906.95,600.65 904.88,599.41"/>
    </edge>
    <edge id=":C1_39" function="internal">
        <lane id=":C1_39_0" index="0" speed="11.39" length="13.57" shape="897.90,598.01 897.40,597.80 893.35,593.05 892.00,586.40"/>
    </edge>
    <edge id=":C1_40" function="internal">
        <lane id=":C1_40_0" index="0" speed="10.88" length="14.85" shape="901.80,598.79 899.80,597.80 896.35,593.05 895.20,586.40"/>
    </edge>
    <edge id=":C1_41" function="internal">
        <lane id=":C1_41_0" index="0" speed="10.36" length="15.38" shape="904.88,599.41 902.20,597.80 899.35,593.05 898.40,586.40"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="6.51" length="9.03" shape="908.00,586.40 908.35,588.85 909.40,590.60 911.15,591.65 913.60,592.00"/>
        <lane id=":C1_18_1" index="1" speed="7.33" length="11.73" shape="908.00,586.40 908.35,590.25 909.40,593.00 911.15,594.65 913.60,595.20"/>
        <lane id=":C1_18_2" index="2" speed="8.10" length="14.57" shape="908.00,586.40 908.35,591.65 909.40,595.40 911.15,597.65 913.60,598.40"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" speed="13.89" length="27.37" shape="904.80,586.40 905.30,594.50 906.40,600.00 907.50,605.50 908.00,613.60"/>
        <lane id=":C1_21_1" index="1" speed="13.89" length="27.37" shape="904.80,586.40 904.80,613.60"/>
        <lane id=":C1_21_2" index="2" speed="13.89" length="27.37" shape="904.80,586.40 904.30,594.50 903.20,600.00 902.10,605.50 901.60,613.60"/>
    </edge>
    <edge id=":C1_24" function="internal">
        <lane id=":C1_24_0" index="0" speed="11.39" length="16.28" shape="901.60,586.40 900.65,595.85 898.01,602.10"/>
        <lane id=":C1_24_1" index="1" speed="10.88" length="12.29" shape="901.60,586.40 900.65,594.45 898.79,598.20"/>
        <lane id=":C1_24_2" index="2" speed="10.36" length="9.13" shape="901.60,586.40 900.65,593.05 899.41,595.12"/>
    </edge>
    <edge id=":C1_42" function="internal">
        <lane id=":C1_42_0" index="0" speed="11.39" length="13.57" shape="898.01,602.10 897.80,602.60 893.05,606.65 886.40,608.00"/>
    </edge>
    <edge id=":C1_43" function="internal">
        <lane id=":C1_43_0" index="0" speed="10.88" length="14.85" shape="898.79,598.20 897.80,600.20 893.05,603.65 886.40,604.80"/>
    </edge>
    <edge id=":C1_44" function="internal">
        <lane id=":C1_44_0" index="0" speed="10.36" length="15.38" shape="899.41,595.12 897.80,597.80 893.05,600.65 886.40,601.60"/>
    </edge>
    <edge id=":C1_27" function="internal">
        <lane id=":C1_27_0" index="0" speed="6.51" length="9.03" shape="886.40,592.00 888.85,591.65 890.60,590.60 891.65,588.85 892.00,586.40"/>
        <lane id=":C1_27_1" index="1" speed="7.33" length="11.73" shape="886.40,592.00 890.25,591.65 893.00,590.60 894.65,588.85 895.20,586.40"/>
        <lane id=":C1_27_2" index="2" speed="8.10" length="14.57" shape="886.40,592.00 891.65,591.65 895.40,590.60 897.65,588.85 898.40,586.40"/>
    </edge>
    <edge id=":C1_30" function="internal">
        <lane id=":C1_30_0" index="0" speed="13.89" length="27.37" shape="886.40,595.20 894.50,594.70 900.00,593.60 905.50,592.50 913.60,592.00"/>
        <lane id=":C1_30_1" index="1" speed="13.89" length="27.37" shape="886.40,595.20 913.60,595.20"/>
        <lane id=":C1_30_2" index="2" speed="13.89" length="27.37" shape="886.40,595.20 894.50,595.70 900.00,596.80 905.50,597.90 913.60,598.40"/>
    </edge>
    <edge id=":C1_33" function="internal">
        <lane id=":C1_33_0" index="0" speed="11.39" length="16.28" shape="886.40,598.40 895.85,599.35 902.10,601.99"/>
        <lane id=":C1_33_1" index="1" speed="10.88" length="12.29" shape="886.40,598.40 894.45,599.35 898.20,601.21"/>
        <lane id=":C1_33_2" index="2" speed="10.36" length="9.13" shape="886.40,598.40 893.05,599.35 895.12,600.59"/>
    </edge>
    <edge id=":C1_45" function="internal">
        <lane id=":C1_45_0" index="0" speed="11.39" length="13.57" shape="902.10,601.99 902.60,602.20 906.65,606.95 908.00,613.60"/>
    </edge>
    <edge id=":C1_46" function="internal">
        <lane id=":C1_46_0" index="0" speed="10.88" length="14.85" shape="898.20,601.21 900.20,602.20 903.65,606.95 904.80,613.60"/>
    </edge>
    <edge id=":C1_47" function="internal">
        <lane id=":C1_47_0" index="0" speed="10.36" length="15.38" shape="895.12,600.59 897.80,602.20 900.65,606.95 901.60,613.60"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" shape="892.00,913.60 891.65,911.15 890.60,909.40 888.85,908.35 886.40,908.00"/>
        <lane id=":C2_0_1" index="1" speed="7.33" length="11.73" shape="892.00,913.60 891.65,909.75 890.60,907.00 888.85,905.35 886.40,904.80"/>
        <lane id=":C2_0_2" index="2" speed="8.10" length="14.57" shape="892.00,913.60 891.65,908.35 890.60,904.60 888.85,902.35 886.40,901.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="13.89" length="27.37" shape="895.20,913.60 894.70,905.50 893.60,900.00 892.50,894.50 892.00,886.40"/>
        <lane id=":C2_3_1" index="1" speed="13.89" length="27.37" shape="895.20,913.60 895.20,886.40"/>
        <lane id=":C2_3_2" index="2" speed="13.89" length="27.37" shape="895.20,913.60 895.70,905.50 896.80,900.00 897.90,894.50 898.40,886.40"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="11.39" length="16.28" shape="898.40,913.60 899.35,904.15 901.99,897.90"/>
        <lane id=":C2_6_1" index="1" speed="10.88" length="12.29" shape="898.40,913.60 899.35,905.55 901.21,901.80"/>
        <lane id=":C2_6_2" index="2" speed="10.36" length="9.13" shape="898.40,913.60 899.35,906.95 900.59,904.88"/>
    </edge>
    <edge id=":C2_36" function="internal">
        <lane id=":C2_36_0" index="0" speed="11.39" length="13.57" shape="901.99,897.90 902.20,897.40 906.95,893.35 913.60,892.00"/>
    </edge>
    <edge id=":C2_37" function="internal">
        <lane id=":C2_37_0" index="0" speed="10.88" length="14.85" shape="901.21,901.80 902.20,899.80 906.95,896.35 913.60,895.20"/>
    </edge>
    <edge id=":C2_38" function="internal">
        <lane id=":C2_38_0" index="0" speed="10.36" length="15.38" shape="900.59,904.88 902.20,902.20 906.95,899.35 913.60,898.40"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="6.51" length="9.03" shape="913.60,908.00 911.15,908.35 909.40,909.40 908.35,911.15 908.00,913.60"/>
        <lane id=":C2_9_1" index="1" speed="7.33" length="11.73" shape="913.60,908.00 909.75,908.35 907.00,909.40 905.35,911.15 904.80,913.60"/>
        <lane id=":C2_9_2" index="2" speed="8.10" length="14.57" shape="913.60,908.00 908.35,908.35 904.60,909.40 902.35,911.15 901.60,913.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="13.89" length="27.37" shape="913.60,904.80 905.50,905.30 900.00,906.40 894.50,907.50 886.40,908.00"/>
        <lane id=":C2_12_1" index="1" speed="13.89" length="27.37" shape="913.60,904.80 886.40,904.80"/>
        <lane id=":C2_12_2" index="2" speed="13.89" length="27.37" shape="913.60,904.80 905.50,904.30 900.00,903.20 894.50,902.10 886.40,901.60"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="11.39" length="16.28" shape="913.60,901.60 904.15,900.65 897.90,898.01"/>
        <lane id=":C2_15_1" index="1" speed="10.88" length="12.29" shape="913.60,901.60 905.55,900.65 901.80,898.79"/>
        <lane id=":C2_15_2" index="2" speed="10.36" length="9.13" shape="913.60,901.60 906.95,900.65 904.88,899.41"/>
    </edge>
    <edge id=":C2_39" function="internal">
        <lane id=":C2_39_0" index="0" speed="11.39" length="13.57" shape="897.90,898.01 897.40,897.80 893.35,893.05 892.00,886.40"/>
    </edge>
    <edge id=":C2_40" function="internal">
        <lane id=":C2_40_0" index="0" speed="10.88" length="14.85" shape="901.80,898.79 899.80,897.80 896.35,893.05 895.20,886.40"/>
    </edge>
    <edge id=":C2_41" function="internal">
        <lane id=":C2_41_0" index="0" speed="10.36" length="15.38" shape="904.88,899.41 902.20,897.80 899.35,893.05 898.40,886.40"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="6.51" length="9.03" shape="908.00,886.40 908.35,888.85 909.40,890.60 911.15,891.65 913.60,892.00"/>
        <lane id=":C2_18_1" index="1" speed="7.33" length="11.73" shape="908.00,886.40 908.35,890.25 909.40,893.00 911.15,894.65 913.60,895.20"/>
        <lane id=":C2_18_2" index="2" speed="8.10" length="14.57" shape="908.00,886.40 908.35,891.65 909.40,895.40 911.15,897.65 913.60,898.40"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" speed="13.89" length="27.37" shape="904.80,886.40 905.30,894.50 906.40,900.00 907.50,905.50 908.00,913.60"/>
        <lane id=":C2_21_1" index="1" speed="13.89" length="27.37" shape="904.80,886.40 904.80,913.60"/>
        <lane id=":C2_21_2" index="2" speed="13.89" length="27.37" shape="904.80,886.40 904.30,894.50 903.20,900.00 902.10,905.50 901.60,913.60"/>
    </edge>
    <edge id=":C2_24" function="internal">
        <lane id=":C2_24_0" index="0" speed="11.39" length="16.28" shape="901.60,886.40 900.65,895.85 898.01,902.10"/>
        <lane id=":C2_24_1" index="1" speed="10.88" length="12.29" shape="901.60,886.40 900.65,894.45 898.79,898.20"/>
        <lane id=":C2_24_2" index="2" speed="10.36" length="9.13" shape="901.60,886.40 900.65,893.05 899.41,895.12"/>
    </edge>
    <edge id=":C2_42" function="internal">
        <lane id=":C2_42_0" index="0" speed="11.39" length="13.57" shape="898.01,902.10 897.80,902.60 893.05,906.65 886.40,908.00"/>
    </edge>
    <edge id=":C2_43" function="internal">
        <lane id=":C2_43_0" index="0" speed="10.88" length="14.85" shape="898.79,898.20 897.80,900.20 893.05,903.65 886.40,904.80"/>
    </edge>
    <edge id=":C2_44" function="internal">
        <lane id=":C2_44_0" index="0" speed="10.36" length="15.38" shape="899.41,895.12 897.80,897.80 893.05,900.65 886.40,901.60"/>
    </edge>
    <edge id=":C2_27" function="internal">
        <lane id=":C2_27_0" index="0" speed="6.51" length="9.03" shape="886.40,892.00 888.85,891.65 890.60,890.60 891.65,888.85 892.00,886.40"/>
        <lane id=":C2_27_1" index="1" speed="7.33" length="11.73" shape="886.40,892.00 890.25,891.65 893.00,890.60 894.65,888.85 895.20,886.40"/>
        <lane id=":C2_27_2" index="2" speed="8.10" length="14.57" shape="886.40,892.00 891.65,891.65 895.40,890.60 897.65,888.85 898.40,886.40"/>
    </edge>
    <edge id=":C2_30" function="internal">
        <lane id=":C2_30_0" index="0" speed="13.89" length="27.37" shape="886.40,895.20 894.50,894.70 900.00,893.60 905.50,892.50 913.60,892.00"/>
        <lane id=":C2_30_1" index="1" speed="13.89" length="27.37" shape="886.40,895.20 913.60,895.20"/>
        <lane id=":C2_30_2" index="2" speed="13.89" length="27.37" shape="886.40,895.20 894.50,895.70 900.00,896.80 905.50,897.90 913.60,898.40"/>
    </edge>
    <edge id=":C2_33" function="internal">
        <lane id=":C2_33_0" index="0" speed="11.39" length="16.28" shape="886.40,898.40 895.85,899.35 902.10,901.99"/>
        <lane id=":C2_33_1" index="1" speed="10.88" length="12.29" shape="886.40,898.40 894.45,899.35 898.20,901.21"/>
        <lane id=":C2_33_2" index="2" speed="10.36" length="9.13" shape="886.40,898.40 893.05,899.35 895.12,900.59"/>
    </edge>
    <edge id=":C2_45" function="internal">
        <lane id=":C2_45_0" index="0" speed="11.39" length="13.57" shape="902.10,901.99 902.60,902.20 906.65,906.95 908.00,913.60"/>
    </edge>
    <edge id=":C2_46" function="internal">
        <lane id=":C2_46_0" index="0" speed="10.88" length="14.85" shape="898.20,901.21 900.20,902.20 903.65,906.95 904.80,913.60"/>
    </edge>
    <edge id=":C2_47" function="internal">
        <lane id=":C2_47_0" index="0" speed="10.36" length="15.38" shape="895.12,900.59 897.80,902.20 900.65,906.95 901.60,913.60"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" shape="892.00,1213.60 891.65,1211.15 890.60,1209.40 888.85,1208.35 886.40,1208.00"/>
        <lane id=":C3_0_1" index="1" speed="7.33" length="11.73" shape="892.00,1213.60 891.65,1209.75 890.60,1207.00 888.85,1205.35 886.40,1204.80"/>
        <lane id=":C3_0_2" index="2" speed="8.10" length="14.57" shape="892.00,1213.60 891.65,1208.35 890.60,1204.60 888.85,1202.35 886.40,1201.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="13.89" length="27.37" shape="895.20,1213.60 894.70,1205.50 893.60,1200.00 892.50,1194.50 892.00,1186.40"/>
        <lane id=":C3_3_1" index="1" speed="13.89" length="27.37" shape="895.20,1213.60 895.20,1186.40"/>
        <lane id=":C3_3_2" index="2" speed="13.89" length="27.37" shape="895.20,1213.60 895.70,1205.50 896.80,1200.00 897.90,1194.50 898.40,1186.40"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="11.39" length="16.28" shape="898.40,1213.60 899.35,1204.15 901.99,1197.90"/>
        <lane id=":C3_6_1" index="1" speed="10.88" length="12.29" shape="898.40,1213.60 899.35,1205.55 901.21,1201.80"/>
        <lane id=":C3_6_2" index="2" speed="10.36" length="9.13" shape="898.40,1213.60 899.35,1206.95 900.59,1204.88"/>
    </edge>
    <edge id=":C3_36" function="internal">
        <lane id=":C3_36_0" index="0" speed="11.39" length="13.57" shape="901.99,1197.90 902.20,1197.40 906.95,1193.35 913.60,1192.00"/>
    </edge>
    <edge id=":C3_37" function="internal">
        <lane id=":C3_37_0" index="0" speed="10.88" length="14.85" shape="901.21,1201.80 902.20,1199.80 906.95,1196.35 913.60,1195.20"/>
    </edge>
    <edge id=":C3_38" function="internal">
        <lane id=":C3_38_0" index="0" speed="10.36" length="15.38" shape="900.59,1204.88 902.20,1202.20 906.95,1199.35 913.60,1198.40"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="6.51" length="9.03" shape="913.60,1208.00 911.15,1208.35 909.40,1209.40 908.35,1211.15 908.00,1213.60"/>
        <lane id=":C3_9_1" index="1" speed="7.33" length="11.73" shape="913.60,1208.00 909.75,1208.35 907.00,1209.40 905.35,1211.15 904.80,1213.60"/>
        <lane id=":C3_9_2" index="2" speed="8.10" length="14.57" shape="913.60,1208.00 908.35,1208.35 904.60,1209.40 902.35,1211.15 901.60,1213.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="13.89" length="27.37" shape="913.60,1204.80 905.50,1205.30 900.00,1206.40 894.50,1207.50 886.40,1208.00"/>
        <lane id=":C3_12_1" index="1" speed="13.89" length="27.37" shape="913.60,1204.80 886.40,1204.80"/>
        <lane id=":C3_12_2" index="2" speed="13.89" length="27.37" shape="913.60,1204.80 905.50,1204.30 900.00,1203.20 894.50,1202.10 886.40,1201.60"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="11.39" length="16.28" shape="913.60,1201.60 904.15,1200.65 897.90,1198.01"/>
        <lane id=":C3_15_1" index="1" speed="10.88" length="12.29" shape="913.60,1201.60 905.55,1200.65 901.80,1198.79"/>
        <lane id=":C3_15_2" index="2" speed="10.36" length="9.13" shape="913.60,1201.60 906.95,1200.65 904.88,1199.41"/>
    </edge>
    <edge id=":C3_39" function="internal">
        <lane id=":C3_39_0" index="0" speed="11.39" length="13.57" shape="897.90,1198.01 897.40,1197.80 893.35,1193.05 892.00,1186.40"/>
    </edge>
    <edge id=":C3_40" function="internal">
        <lane id=":C3_40_0" index="0" speed="10.88" length="14.85" shape="901.80,1198.79 899.80,1197.80 896.35,1193.05 895.20,1186.40"/>
    </edge>
    <edge id=":C3_41" function="internal">
        <lane id=":C3_41_0" index="0" speed="10.36" length="15.38" shape="904.88,1199.41 902.20,1197.80 899.35,1193.05 898.40,1186.40"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="6.51" length="9.03" shape="908.00,1186.40 908.35,1188.85 909.40,1190.60 911.15,1191.65 913.60,1192.00"/>
        <lane id=":C3_18_1" index="1" speed="7.33" length="11.73" shape="908.00,1186.40 908.35,1190.25 909.40,1193.00 911.15,1194.65 913.60,1195.20"/>
        <lane id=":C3_18_2" index="2" speed="8.10" length="14.57" shape="908.00,1186.40 908.35,1191.65 909.40,1195.40 911.15,1197.65 913.60,1198.40"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" speed="13.89" length="27.37" shape="904.80,1186.40 905.30,1194.50 906.40,1200.00 907.50,1205.50 908.00,1213.60"/>
        <lane id=":C3_21_1" index="1" speed="13.89" length="27.37" shape="904.80,1186.40 904.80,1213.60"/>
        <lane id=":C3_21_2" index="2" speed="13.89" length="27.37" shape="904.80,1186.40 904.30,1194.50 903.20,1200.00 902.10,1205.50 901.60,1213.60"/>
    </edge>
    <edge id=":C3_24" function="internal">
        <lane id=":C3_24_0" index="0" speed="11.39" length="16.28" shape="901.60,1186.40 900.65,1195.85 898.01,1202.10"/>
        <lane id=":C3_24_1" index="1" speed="10.88" length="12.29" shape="901.60,1186.40 900.65,1194.45 898.79,1198.20"/>
        <lane id=":C3_24_2" index="2" speed="10.36" length="9.13" shape="901.60,1186.40 900.65,1193.05 899.41,1195.12"/>
    </edge>
    <edge id=":C3_42" function="internal">
        <lane id=":C3_42_0" index="0" speed="11.39" length="13.57" shape="898.01,1202.10 897.80,1202.60 893.05,1206.65 886.40,1208.00"/>
    </edge>
    <edge id=":C3_43" function="internal">
        <lane id=":C3_43_0" index="0" speed="10.88" length="14.85" shape="898.79,1198.20 897.80,1200.20 893.05,1203.65 886.40,1204.80"/>
    </edge>
    <edge id=":C3_44" function="internal">
        <lane id=":C3_44_0" index="0" speed="10.36" length="15.38" shape="899.41,1195.12 897.80,1197.80 893.05,1200.65 886.40,1201.60"/>
    </edge>
    <edge id=":C3_27" function="internal">
        <lane id=":C3_27_0" index="0" speed="6.51" length="9.03" shape="886.40,1192.00 888.85,1191.65 890.60,1190.60 891.65,1188.85 892.00,1186.40"/>
        <lane id=":C3_27_1" index="1" speed="7.33" length="11.73" shape="886.40,1192.00 890.25,1191.65 893.00,1190.60 894.65,1188.85 895.20,1186.40"/>
        <lane id=":C3_27_2" index="2" speed="8.10" length="14.57" shape="886.40,1192.00 891.65,1191.65 895.40,1190.60 897.65,1188.85 898.40,1186.40"/>
    </edge>
    <edge id=":C3_30" function="internal">
        <lane id=":C3_30_0" index="0" speed="13.89" length="27.37" shape="886.40,1195.20 894.50,1194.70 900.00,1193.60 905.50,1192.50 913.60,1192.00"/>
        <lane id=":C3_30_1" index="1" speed="13.89" length="27.37" shape="886.40,1195.20 913.60,1195.20"/>
        <lane id=":C3_30_2" index="2" speed="13.89" length="27.37" shape="886.40,1195.20 894.50,1195.70 900.00,1196.80 905.50,1197.90 913.60,1198.40"/>
    </edge>
    <edge id=":C3_33" function="internal">
        <lane id=":C3_33_0" index="0" speed="11.39" length="16.28" shape="886.40,1198.40 895.85,1199.35 902.10,1201.99"/>
        <lane id=":C3_33_1" index="1" speed="10.88" length="12.29" shape="886.40,1198.40 894.45,1199.35 898.20,1201.21"/>
        <lane id=":C3_33_2" index="2" speed="10.36" length="9.13" shape="886.40,1198.40 893.05,1199.35 895.12,1200.59"/>
    </edge>
    <edge id=":C3_45" function="internal">
        <lane id=":C3_45_0" index="0" speed="11.39" length="13.57" shape="902.10,1201.99 902.60,1202.20 906.65,1206.95 908.00,1213.60"/>
    </edge>
    <edge id=":C3_46" function="internal">
        <lane id=":C3_46_0" index="0" speed="10.88" length="14.85" shape="898.20,1201.21 900.20,1202.20 903.65,1206.95 904.80,1213.60"/>
    </edge>
    <edge id=":C3_47" function="internal">
        <lane id=":C3_47_0" index="0" speed="10.36" length="15.38" shape="895.12,1200.59 897.80,1202.20 900.65,1206.95 901.60,1213.60"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" shape="1192.00,313.60 1191.65,311.15 1190.60,309.40 1188.85,308.35 1186.40,308.00"/>
        <lane id=":D0_0_1" index="1" speed="7.33" length="11.73" shape="1192.00,313.60 1191.65,309.75 1190.60,307.00 1188.85,305.35 1186.40,304.80"/>
        <lane id=":D0_0_2" index="2" speed="8.10" length="14.57" shape="1192.00,313.60 1191.65,308.35 1190.60,304.60 1188.85,302.35 1186.40,301.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="13.89" length="27.37" shape="1195.20,313.60 1194.70,305.50 1193.60,300.00 1192.50,294.50 1192.00,286.40"/>
        <lane id=":D0_3_1" index="1" speed="13.89" length="27.37" shape="1195.20,313.60 1195.20,286.40"/>
        <lane id=":D0_3_2" index="2" speed="13.89" length="27.37" shape="1195.20,313.60 1195.70,305.50 1196.80,300.00 1197.90,294.50 1198.40,286.40"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="11.39" length="16.28" shape="1198.40,313.60 1199.35,304.15 1201.99,297.90"/>
        <lane id=":D0_6_1" index="1" speed="10.88" length="12.29" shape="1198.40,313.60 1199.35,305.55 1201.21,301.80"/>
        <lane id=":D0_6_2" index="2" speed="10.36" length="9.13" shape="1198.40,313.60 1199.35,306.95 1200.59,304.88"/>
    </edge>
    <edge id=":D0_36" function="internal">
        <lane id=":D0_36_0" index="0" speed="11.39" length="13.57" shape="1201.99,297.90 1202.20,297.40 1206.95,293.35 1213.60,292.00"/>
    </edge>
    <edge id=":D0_37" function="internal">
        <lane id=":D0_37_0" index="0" speed="10.88" length="14.85" shape="1201.21,301.80 1202.20,299.80 1206.95,296.35 1213.60,295.20"/>
    </edge>
    <edge id=":D0_38" function="internal">
        <lane id=":D0_38_0" index="0" speed="10.36" length="15.38" shape="1200.59,304.88 1202.20,302.20 1206.95,299.35 1213.60,298.40"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="6.51" length="9.03" shape="1213.60,308.00 1211.15,308.35 1209.40,309.40 1208.35,311.15 1208.00,313.60"/>
        <lane id=":D0_9_1" index="1" speed="7.33" length="11.73" shape="1213.60,308.00 1209.75,308.35 1207.00,309.40 1205.35,311.15 1204.80,313.60"/>
        <lane id=":D0_9_2" index="2" speed="8.10" length="14.57" shape="1213.60,308.00 1208.35,308.35 1204.60,309.40 1202.35,311.15 1201.60,313.60"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="13.89" length="27.37" shape="1213.60,304.80 1205.50,305.30 1200.00,306.40 1194.50,307.50 1186.40,308.00"/>
        <lane id=":D0_12_1" index="1" speed="13.89" length="27.37" shape="1213.60,304.80 1186.40,304.80"/>
        <lane id=":D0_12_2" index="2" speed="13.89" length="27.37" shape="1213.60,304.80 1205.50,304.30 1200.00,303.20 1194.50,302.10 1186.40,301.60"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="11.39" length="16.28" shape="1213.60,301.60 1204.15,300.65 1197.90,298.01"/>
        <lane id=":D0_15_1" index="1" speed="10.88" length="12.29" shape="1213.60,301.60 1205.55,300.65 1201.80,298.79"/>
        <lane id=":D0_15_2" index="2" speed="10.36" length="9.13" shape="1213.60,301.60 1206.95,300.65 1204.88,299.41"/>
    </edge>
    <edge id=":D0_39" function="internal">
        <lane id=":D0_39_0" index="0" speed="11.39" length="13.57" shape="1197.90,298.01 1197.40,297.80 1193.35,293.05 1192.00,286.40"/>
    </edge>
    <edge id=":D0_40" function="internal">
        <lane id=":D0_40_0" index="0" speed="10.88" length="14.85" shape="1201.80,298.79 1199.80,297.80 1196.35,293.05 1195.20,286.40"/>
    </edge>
    <edge id=":D0_41" function="internal">
        <lane id=":D0_41_0" index="0" speed="10.36" length="15.38" shape="1204.88,299.41 1202.20,297.80 1199.35,293.05 1198.40,286.40"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" speed="6.51" length="9.03" shape="1208.00,286.40 1208.35,288.85 1209.40,290.60 1211.15,291.65 1213.60,292.00"/>
        <lane id=":D0_18_1" index="1" speed="7.33" length="11.73" shape="1208.00,286.40 1208.35,290.25 1209.40,293.00 1211.15,294.65 1213.60,295.20"/>
        <lane id=":D0_18_2" index="2" speed="8.10" length="14.57" shape="1208.00,286.40 1208.35,291.65 1209.40,295.40 1211.15,297.65 1213.60,298.40"/>
    </edge>
    <edge id=":D0_21" function="internal">
        <lane id=":D0_21_0" index="0" speed="13.89" length="27.37" shape="1204.80,286.40 1205.30,294.50 1206.40,300.00 1207.50,305.50 1208.00,313.60"/>
        <lane id=":D0_21_1" index="1" speed="13.89" length="27.37" shape="1204.80,286.40 1204.80,313.60"/>
        <lane id=":D0_21_2" index="2" speed="13.89" length="27.37" shape="1204.80,286.40 1204.30,294.50 1203.20,300.00 1202.10,305.50 1201.60,313.60"/>
    </edge>
    <edge id=":D0_24" function="internal">
        <lane id=":D0_24_0" index="0" speed="11.39" length="16.28" shape="1201.60,286.40 1200.65,295.85 1198.01,302.10"/>
        <lane id=":D0_24_1" index="1" speed="10.88" length="12.29" shape="1201.60,286.40 1200.65,294.45 1198.79,298.20"/>
        <lane id=":D0_24_2" index="2" speed="10.36" length="9.13" shape="1201.60,286.40 1200.65,293.05 1199.41,295.12"/>
    </edge>
    <edge id=":D0_42" function="internal">
        <lane id=":D0_42_0" index="0" speed="11.39" length="13.57" shape="1198.01,302.10 1197.80,302.60 1193.05,306.65 1186.40,308.00"/>
    </edge>
    <edge id=":D0_43" function="internal">
        <lane id=":D0_43_0" index="0" speed="10.88" length="14.85" shape="1198.79,298.20 1197.80,300.20 1193.05,303.65 1186.40,304.80"/>
    </edge>
    <edge id=":D0_44" function="internal">
        <lane id=":D0_44_0" index="0" speed="10.36" length="15.38" shape="1199.41,295.12 1197.80,297.80 1193.05,300.65 1186.40,301.60"/>
    </edge>
    <edge id=":D0_27" function="internal">
        <lane id=":D0_27_0" index="0" speed="6.51" length="9.03" shape="1186.40,292.00 1188.85,291.65 1190.60,290.60 1191.65,288.85 1192.00,286.40"/>
        <lane id=":D0_27_1" index="1" speed="7.33" length="11.73" shape="1186.40,292.00 1190.25,291.65 1193.00,290.60 1194.65,288.85 1195.20,286.40"/>
        <lane id=":D0_27_2" index="2" speed="8.10" length="14.57" shape="1186.40,292.00 1191.65,291.65 1195.40,290.60 1197.65,288.85 1198.40,286.40"/>
    </edge>
    <edge id=":D0_30" function="internal">
        <lane id=":D0_30_0" index="0" speed="13.89" length="27.37" shape="1186.40,295.20 1194.50,294.70 1200.00,293.60 1205.50,292.50 1213.60,292.00"/>
        <lane id=":D0_30_1" index="1" speed="13.89" length="27.37" shape="1186.40,295.20 1213.60,295.20"/>
        <lane id=":D0_30_2" index="2" speed="13.89" length="27.37" shape="1186.40,295.20 1194.50,295.70 1200.00,296.80 1205.50,297.90 1213.60,298.40"/>
    </edge>
    <edge id=":D0_33" function="internal">
        <lane id=":D0_33_0" index="0" speed="11.39" length="16.28" shape="1186.40,298.40 1195.85,299.35 1202.10,301.99"/>
        <lane id=":D0_33_1" index="1" speed="10.88" length="12.29" shape="1186.40,298.40 1194.45,299.35 1198.20,301.21"/>
        <lane id=":D0_33_2" index="2" speed="10.36" length="9.13" shape="1186.40,298.40 1193.05,299.35 1195.12,300.59"/>
    </edge>
    <edge id=":D0_45" function="internal">
        <lane id=":D0_45_0" index="0" speed="11.39" length="13.57" shape="1202.10,301.99 1202.60,302.20 1206.65,306.95 1208.00,313.60"/>
    </edge>
    <edge id=":D0_46" function="internal">
        <lane id=":D0_46_0" index="0" speed="10.88" length="14.85" shape="1198.20,301.21 1200.20,302.20 1203.65,306.95 1204.80,313.60"/>
    </edge>
    <edge id=":D0_47" function="internal">
        <lane id=":D0_47_0" index="0" speed="10.36" length="15.38" shape="1195.12,300.59 1197.80,302.20 1200.65,306.95 1201.60,313.60"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" shape="1192.00,613.60 1191.65,611.15 1190.60,609.40 1188.85,608.35 1186.40,608.00"/>
        <lane id=":D1_0_1" index="1" speed="7.33" length="11.73" shape="1192.00,613.60 1191.65,609.75 1190.60,607.00 1188.85,605.35 1186.40,604.80"/>
        <lane id=":D1_0_2" index="2" speed="8.10" length="14.57" shape="1192.00,613.60 1191.65,608.35 1190.60,604.60 1188.85,602.35 1186.40,601.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="13.89" length="27.37" shape="1195.20,613.60 1194.70,605.50 1193.60,600.00 1192.50,594.50 1192.00,586.40"/>
        <lane id=":D1_3_1" index="1" speed="13.89" length="27.37" shape="1195.20,613.60 1195.20,586.40"/>
        <lane id=":D1_3_2" index="2" speed="13.89" length="27.37" shape="1195.20,613.60 1195.70,605.50 1196.80,600.00 1197.90,594.50 1198.40,586.40"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="11.39" length="16.28" shape="1198.40,613.60 1199.35,604.15 1201.99,597.90"/>
        <lane id=":D1_6_1" index="1" speed="10.88" length="12.29" shape="1198.40,613.60 1199.35,605.55 1201.21,601.80"/>
        <lane id=":D1_6_2" index="2" speed="10.36" length="9.13" shape="1198.40,613.60 1199.35,606.95 1200.59,604.88"/>
    </edge>
    <edge id=":D1_36" function="internal">
        <lane id=":D1_36_0" index="0" speed="11.39" length="13.57" shape="1201.99,597.90 1202.20,597.40 1206.95,593.35 1213.60,592.00"/>
    </edge>
    <edge id=":D1_37" function="internal">
        <lane id=":D1_37_0" index="0" speed="10.88" length="14.85" shape="1201.21,601.80 1202.20,599.80 1206.95,596.35 1213.60,595.20"/>
    </edge>
    <edge id=":D1_38" function="internal">
        <lane id=":D1_38_0" index="0" speed="10.36" length="15.38" shape="1200.59,604.88 1202.20,602.20 1206.95,599.35 1213.60,598.40"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="6.51" length="9.03" shape="1213.60,608.00 1211.15,608.35 1209.40,609.40 1208.35,611.15 1208.00,613.60"/>
        <lane id=":D1_9_1" index="1" speed="7.33" length="11.73" shape="1213.60,608.00 1209.75,608.35 1207.00,609.40 1205.35,611.15 1204.80,613.60"/>
        <lane id=":D1_9_2" index="2" speed="8.10" length="14.57" shape="1213.60,608.00 1208.35,608.35 1204.60,609.40 1202.35,611.15 1201.60,613.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="13.89" length="27.37" shape="1213.60,604.80 1205.50,605.30 1200.00,606.40 1194.50,607.50 1186.40,608.00"/>
        <lane id=":D1_12_1" index="1" speed="13.89" length="27.37" shape="1213.60,604.80 1186.40,604.80"/>
        <lane id=":D1_12_2" index="2" speed="13.89" length="27.37" shape="1213.60,604.80 1205.50,604.30 1200.00,603.20 1194.50,602.10 1186.40,601.60"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="11.39" length="16.28" shape="1213.60,601.60 1204.15,600.65 1197.90,598.01"/>
        <lane id=":D1_15_1" index="1" speed="10.88" length="12.29" shape="1213.60,601.60 1205.55,600.65 1201.80,598.79"/>
        <lane id=":D1_15_2" index="2" speed="10.36" length="9.13" shape="1213.60,601.60 1206.95,600.65 1204.88,599.41"/>
    </edge>
    <edge id=":D1_39" function="internal">
        <lane id=":D1_39_0" index="0" speed="11.39" length="13.57" shape="1197.90,598.01 1197.40,597.80 1193.35,593.05 1192.00,586.40"/>
    </edge>
    <edge id=":D1_40" function="internal">
        <lane id=":D1_40_0" index="0" speed="10.88" length="14.85" shape="1201.80,598.79 1199.80,597.80 1196.35,593.05 1195.20,586.40"/>
    </edge>
    <edge id=":D1_41" function="internal">
        <lane id=":D1_41_0" index="0" speed="10.36" length="15.38" shape="1204.88,599.41 1202.20,597.80 1199.35,593.05 1198.40,586.40"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="6.51" length="9.03" shape="1208.00,586.40 1208.35,588.85 1209.40,590.60 1211.15,591.65 1213.60,592.00"/>
        <lane id=":D1_18_1" index="1" speed="7.33" length="11.73" shape="1208.00,586.40 1208.35,590.25 1209.40,593.00 1211.15,594.65 1213.60,595.20"/>
        <lane id=":D1_18_2" index="2" speed="8.10" length="14.57" shape="1208.00,586.40 1208.35,591.65 1209.40,595.40 1211.15,597.65 1213.60,598.40"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" speed="13.89" length="27.37" shape="1204.80,586.40 1205.30,594.50 1206.40,600.00 1207.50,605.50 1208.00,613.60"/>
        <lane id=":D1_21_1" index="1" speed="13.89" length="27.37" shape="1204.80,586.40 1204.80,613.60"/>
        <lane id=":D1_21_2" index="2" speed="13.89" length="27.37" shape="1204.80,586.40 1204.30,594.50 1203.20,600.00 1202.10,605.50 1201.60,613.60"/>
    </edge>
    <edge id=":D1_24" function="internal">
        <lane id=":D1_24_0" index="0" speed="11.39" length="16.28" shape="1201.60,586.40 1200.65,595.85 1198.01,602.10"/>
        <lane id=":D1_24_1" index="1" speed="10.88" length="12.29" shape="1201.60,586.40 1200.65,594.45 1198.79,598.20"/>
        <lane id=":D1_24_2" index="2" speed="10.36" length="9.13" shape="1201.60,586.40 1200.65,593.05 1199.41,595.12"/>
    </edge>
    <edge id=":D1_42" function="internal">
        <lane id=":D1_42_0" index="0" speed="11.39" length="13.57" shape="1198.01,602.10 1197.80,602.60 1193.05,606.65 1186.40,608.00"/>
    </edge>
    <edge id=":D1_43" function="internal">
        <lane id=":D1_43_0" index="0" speed="10.88" length="14.85" shape="1198.79,598.20 1197.80,600.20 1193.05,603.65 1186.40,604.80"/>
    </edge>
    <edge id=":D1_44" function="internal">
        <lane id=":D1_44_0" index="0" speed="10.36" length="15.38" shape="1199.41,595.12 1197.80,597.80 1193.05,600.65 1186.40,601.60"/>
    </edge>
    <edge id=":D1_27" function="internal">
        <lane id=":D1_27_0" index="0" speed="6.51" length="9.03" shape="1186.40,592.00 1188.85,591.65 1190.60,590.60 1191.65,588.85 1192.00,586.40"/>
        <lane id=":D1_27_1" index="1" speed="7.33" length="11.73" shape="1186.40,592.00 1190.25,591.65 1193.00,590.60 1194.65,588.85 1195.20,586.40"/>
        <lane id=":D1_27_2" index="2" speed="8.10" length="14.57" shape="1186.40,592.00 1191.65,591.65 1195.40,590.60 1197.65,588.85 1198.40,586.40"/>
    </edge>
    <edge id=":D1_30" function="internal">
        <lane id=":D1_30_0" index="0" speed="13.89" length="27.37" shape="1186.40,595.20 1194.50,594.70 1200.00,593.60 1205.50,592.50 1213.60,592.00"/>
        <lane id=":D1_30_1" index="1" speed="13.89" length="27.37" shape="1186.40,595.20 1213.60,595.20"/>
        <lane id=":D1_30_2" index="2" speed="13.89" length="27.37" shape="1186.40,595.20 1194.50,595.70 1200.00,596.80 1205.50,597.90 1213.60,598.40"/>
    </edge>
    <edge id=":D1_33" function="internal">
        <lane id=":D1_33_0" index="0" speed="11.39" length="16.28" shape="1186.40,598.40 1195.85,599.35 1202.10,601.99"/>
        <lane id=":D1_33_1" index="1" speed="10.88" length="12.29" shape="1186.40,598.40 1194.45,599.35 1198.20,601.21"/>
        <lane id=":D1_33_2" index="2" speed="10.36" length="9.13" shape="1186.40,598.40 1193.05,599.35 1195.12,600.59"/>
    </edge>
    <edge id=":D1_45" function="internal">
        <lane id=":D1_45_0" index="0" speed="11.39" length="13.57" shape="1202.10,601.99 1202.60,602.20 1206.65,606.95 1208.00,613.60"/>
    </edge>
    <edge id=":D1_46" function="internal">
        <lane id=":D1_46_0" index="0" speed="10.88" length="14.85" shape="1198.20,601.21 1200.20,602.20 1203.65,606.95 1204.80,613.60"/>
    </edge>
    <edge id=":D1_47" function="internal">
        <lane id=":D1_47_0" index="0" speed="10.36" length="15.38" shape="1195.12,600.59 1197.80,602.20 1200.65,606.95 1201.60,613.60"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" shape="1192.00,913.60 1191.65,911.15 1190.60,909.40 1188.85,908.35 1186.40,908.00"/>
        <lane id=":D2_0_1" index="1" speed="7.33" length="11.73" shape="1192.00,913.60 1191.65,909.75 1190.60,907.00 1188.85,905.35 1186.40,904.80"/>
        <lane id=":D2_0_2" index="2" speed="8.10" length="14.57" shape="1192.00,913.60 1191.65,908.35 1190.60,904.60 1188.85,902.35 1186.40,901.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="13.89" length="27.37" shape="1195.20,913.60 1194.70,905.50 1193.60,900.00 1192.50,894.50 1192.00,886.40"/>
        <lane id=":D2_3_1" index="1" speed="13.89" length="27.37" shape="1195.20,913.60 1195.20,886.40"/>
        <lane id=":D2_3_2" index="2" speed="13.89" length="27.37" shape="1195.20,913.60 1195.70,905.50 1196.80,900.00 1197.90,894.50 1198.40,886.40"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="11.39" length="16.28" shape="1198.40,913.60 1199.35,904.15 1201.99,897.90"/>
        <lane id=":D2_6_1" index="1" speed="10.88" length="12.29" shape="1198.40,913.60 1199.35,905.55 1201.21,901.80"/>
        <lane id=":D2_6_2" index="2" speed="10.36" length="9.13" shape="1198.40,913.60 1199.35,906.95 1200.59,904.88"/>
    </edge>
    <edge id=":D2_36" function="internal">
        <lane id=":D2_36_0" index="0" speed="11.39" length="13.57" shape="1201.99,897.90 1202.20,897.40 1206.95,893.35 1213.60,892.00"/>
    </edge>
    <edge id=":D2_37" function="internal">
        <lane id=":D2_37_0" index="0" speed="10.88" length="14.85" shape="1201.21,901.80 1202.20,899.80 1206.95,896.35 1213.60,895.20"/>
    </edge>
    <edge id=":D2_38" function="internal">
        <lane id=":D2_38_0" index="0" speed="10.36" length="15.38" shape="1200.59,904.88 1202.20,902.20 1206.95,899.35 1213.60,898.40"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="6.51" length="9.03" shape="1213.60,908.00 1211.15,908.35 1209.40,909.40 1208.35,911.15 1208.00,913.60"/>
        <lane id=":D2_9_1" index="1" speed="7.33" length="11.73" shape="1213.60,908.00 1209.75,908.35 1207.00,909.40 1205.35,911.15 1204.80,913.60"/>
        <lane id=":D2_9_2" index="2" speed="8.10" length="14.57" shape="1213.60,908.00 1208.35,908.35 1204.60,909.40 1202.35,911.15 1201.60,913.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="13.89" length="27.37" shape="1213.60,904.80 1205.50,905.30 1200.00,906.40 1194.50,907.50 1186.40,908.00"/>
        <lane id=":D2_12_1" index="1" speed="13.89" length="27.37" shape="1213.60,904.80 1186.40,904.80"/>
        <lane id=":D2_12_2" index="2" speed="13.89" length="27.37" shape="1213.60,904.80 1205.50,904.30 1200.00,903.20 1194.50,902.10 1186.40,901.60"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="11.39" length="16.28" shape="1213.60,901.60 1204.15,900.65 1197.90,898.01"/>
        <lane id=":D2_15_1" index="1" speed="10.88" length="12.29" shape="1213.60,901.60 1205.55,900.65 1201.80,898.79"/>
        <lane id=":D2_15_2" index="2" speed="10.36" length="9.13" shape="1213.60,901.60 1206.95,900.65 1204.88,899.41"/>
    </edge>
    <edge id=":D2_39" function="internal">
        <lane id=":D2_39_0" index="0" speed="11.39" length="13.57" shape="1197.90,898.01 1197.40,897.80 1193.35,893.05 1192.00,886.40"/>
    </edge>
    <edge id=":D2_40" function="internal">
        <lane id=":D2_40_0" index="0" speed="10.88" length="14.85" shape="1201.80,898.79 1199.80,897.80 1196.35,893.05 1195.20,886.40"/>
    </edge>
    <edge id=":D2_41" function="internal">
        <lane id=":D2_41_0" index="0" speed="10.36" length="15.38" shape="1204.88,899.41 1202.20,897.80 1199.35,893.05 1198.40,886.40"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="6.51" length="9.03" shape="1208.00,886.40 1208.35,888.85 1209.40,890.60 1211.15,891.65 1213.60,892.00"/>
        <lane id=":D2_18_1" index="1" speed="7.33" length="11.73" shape="1208.00,886.40 1208.35,890.25 1209.40,893.00 1211.15,894.65 1213.60,895.20"/>
        <lane id=":D2_18_2" index="2" speed="8.10" length="14.57" shape="1208.00,886.40 1208.35,891.65 1209.40,895.40 1211.15,897.65 1213.60,898.40"/>
    </edge>
    <edge id=":D2_21" function="internal">
        <lane id=":D2_21_0" index="0" speed="13.89" length="27.37" shape="1204.80,886.40 1205.30,894.50 1206.40,900.00 1207.50,905.50 1208.00,913.60"/>
        <lane id=":D2_21_1" index="1" speed="13.89" length="27.37" shape="1204.80,886.40 1204.80,913.60"/>
        <lane id=":D2_21_2" index="2" speed="13.89" length="27.37" shape="1204.80,886.40 1204.30,894.50 1203.20,900.00 1202.10,905.50 1201.60,913.60"/>
    </edge>
    <edge id=":D2_24" function="internal">
        <lane id=":D2_24_0" index="0" speed="11.39" length="16.28" shape="1201.60,886.40 1200.65,895.85 1198.01,902.10"/>
        <lane id=":D2_24_1" index="1" speed="10.88" length="12.29" shape="1201.60,886.40 1200.65,894.45 1198.79,898.20"/>
        <lane id=":D2_24_2" index="2" speed="10.36" length="9.13" shape="1201.60,886.40 1200.65,893.05 1199.41,895.12"/>
    </edge>
    <edge id=":D2_42" function="internal">
        <lane id=":D2_42_0" index="0" speed="11.39" length="13.57" shape="1198.01,902.10 1197.80,902.60 1193.05,906.65 1186.40,908.00"/>
    </edge>
    <edge id=":D2_43" function="internal">
        <lane id=":D2_43_0" index="0" speed="10.88" length="14.85" shape="1198.79,898.20 1197.80,900.20 1193.05,903.65 1186.40,904.80"/>
    </edge>
    <edge id=":D2_44" function="internal">
        <lane id=":D2_44_0" index="0" speed="10.36" length="15.38" shape="1199.41,895.12 1197.80,897.80 1193.05,900.65 1186.40,901.60"/>
    </edge>
    <edge id=":D2_27" function="internal">
        <lane id=":D2_27_0" index="0" speed="6.51" length="9.03" shape="1186.40,892.00 1188.85,891.65 1190.60,890.60 1191.65,888.85 1192.00,886.40"/>
        <lane id=":D2_27_1" index="1" speed="7.33" length="11.73" shape="1186.40,892.00 1190.25,891.65 1193.00,890.60 1194.65,888.85 1195.20,886.40"/>
        <lane id=":D2_27_2" index="2" speed="8.10" length="14.57" shape="1186.40,892.00 1191.65,891.65 1195.40,890.60 1197.65,888.85 1198.40,886.40"/>
    </edge>
    <edge id=":D2_30" function="internal">
        <lane id=":D2_30_0" index="0" speed="13.89" length="27.37" shape="1186.40,895.20 1194.50,894.70 1200.00,893.60 1205.50,892.50 1213.60,892.00"/>
        <lane id=":D2_30_1" index="1" speed="13.89" length="27.37" shape="1186.40,895.20 1213.60,895.20"/>
        <lane id=":D2_30_2" index="2" speed="13.89" length="27.37" shape="1186.40,895.20 1194.50,895.70 1200.00,896.80 1205.50,897.90 1213.60,898.40"/>
    </edge>
    <edge id=":D2_33" function="internal">
        <lane id=":D2_33_0" index="0" speed="11.39" length="16.28" shape="1186.40,898.40 1195.85,899.35 1202.10,901.99"/>
        <lane id=":D2_33_1" index="1" speed="10.88" length="12.29" shape="1186.40,898.40 1194.45,899.35 1198.20,901.21"/>
        <lane id=":D2_33_2" index="2" speed="10.36" length="9.13" shape="1186.40,898.40 1193.05,899.35 1195.12,900.59"/>
    </edge>
    <edge id=":D2_45" function="internal">
        <lane id=":D2_45_0" index="0" speed="11.39" length="13.57" shape="1202.10,901.99 1202.60,902.20 1206.65,906.95 1208.00,913.60"/>
    </edge>
    <edge id=":D2_46" function="internal">
        <lane id=":D2_46_0" index="0" speed="10.88" length="14.85" shape="1198.20,901.21 1200.20,902.20 1203.65,906.95 1204.80,913.60"/>
    </edge>
    <edge id=":D2_47" function="internal">
        <lane id=":D2_47_0" index="0" speed="10.36" length="15.38" shape="1195.12,900.59 1197.80,902.20 1200.65,906.95 1201.60,913.60"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" shape="1192.00,1213.60 1191.65,1211.15 1190.60,1209.40 1188.85,1208.35 1186.40,1208.00"/>
        <lane id=":D3_0_1" index="1" speed="7.33" length="11.73" shape="1192.00,1213.60 1191.65,1209.75 1190.60,1207.00 1188.85,1205.35 1186.40,1204.80"/>
        <lane id=":D3_0_2" index="2" speed="8.10" length="14.57" shape="1192.00,1213.60 1191.65,1208.35 1190.60,1204.60 1188.85,1202.35 1186.40,1201.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="13.89" length="27.37" shape="1195.20,1213.60 1194.70,1205.50 1193.60,1200.00 1192.50,1194.50 1192.00,1186.40"/>
        <lane id=":D3_3_1" index="1" speed="13.89" length="27.37" shape="1195.20,1213.60 1195.20,1186.40"/>
        <lane id=":D3_3_2" index="2" speed="13.89" length="27.37" shape="1195.20,1213.60 1195.70,1205.50 1196.80,1200.00 1197.90,1194.50 1198.40,1186.40"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="11.39" length="16.28" shape="1198.40,1213.60 1199.35,1204.15 1201.99,1197.90"/>
        <lane id=":D3_6_1" index="1" speed="10.88" length="12.29" shape="1198.40,1213.60 1199.35,1205.55 1201.21,1201.80"/>
        <lane id=":D3_6_2" index="2" speed="10.36" length="9.13" shape="1198.40,1213.60 1199.35,1206.95 1200.59,1204.88"/>
    </edge>
    <edge id=":D3_36" function="internal">
        <lane id=":D3_36_0" index="0" speed="11.39" length="13.57" shape="1201.99,1197.90 1202.20,1197.40 1206.95,1193.35 1213.60,1192.00"/>
    </edge>
    <edge id=":D3_37" function="internal">
        <lane id=":D3_37_0" index="0" speed="10.88" length="14.85" shape="1201.21,1201.80 1202.20,1199.80 1206.95,1196.35 1213.60,1195.20"/>
    </edge>
    <edge id=":D3_38" function="internal">
        <lane id=":D3_38_0" index="0" speed="10.36" length="15.38" shape="1200.59,1204.88 1202.20,1202.20 1206.95,1199.35 1213.60,1198.40"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="6.51" length="9.03" shape="1213.60,1208.00 1211.15,1208.35 1209.40,1209.40 1208.35,1211.15 1208.00,1213.60"/>
        <lane id=":D3_9_1" index="1" speed="7.33" length="11.73" shape="1213.60,1208.00 1209.75,1208.35 1207.00,1209.40 1205.35,1211.15 1204.80,1213.60"/>
        <lane id=":D3_9_2" index="2" speed="8.10" length="14.57" shape="1213.60,1208.00 1208.35,1208.35 1204.60,1209.40 1202.35,1211.15 1201.60,1213.60"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="13.89" length="27.37" shape="1213.60,1204.80 1205.50,1205.30 1200.00,1206.40 1194.50,1207.50 1186.40,1208.00"/>
        <lane id=":D3_12_1" index="1" speed="13.89" length="27.37" shape="1213.60,1204.80 1186.40,1204.80"/>
        <lane id=":D3_12_2" index="2" speed="13.89" length="27.37" shape="1213.60,1204.80 1205.50,1204.30 1200.00,1203.20 1194.50,1202.10 1186.40,1201.60"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="11.39" length="16.28" shape="1213.60,1201.60 1204.15,1200.65 1197.90,1198.01"/>
        <lane id=":D3_15_1" index="1" speed="10.88" length="12.29" shape="1213.60,1201.60 1205.55,1200.65 1201.80,1198.79"/>
        <lane id=":D3_15_2" index="2" speed="10.36" length="9.13" shape="1213.60,1201.60 1206.95,1200.65 1204.88,1199.41"/>
    </edge>
    <edge id=":D3_39" function="internal">
        <lane id=":D3_39_0" index="0" speed="11.39" length="13.57" shape="1197.90,1198.01 1197.40,1197.80 1193.35,1193.05 1192.00,1186.40"/>
    </edge>
    <edge id=":D3_40" function="internal">
        <lane id=":D3_40_0" index="0" speed="10.88" length="14.85" shape="1201.80,1198.79 1199.80,1197.80 1196.35,1193.05 1195.20,1186.40"/>
    </edge>
    <edge id=":D3_41" function="internal">
        <lane id=":D3_41_0" index="0" speed="10.36" length="15.38" shape="1204.88,1199.41 1202.20,1197.80 1199.35,1193.05 1198.40,1186.40"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="6.51" length="9.03" shape="1208.00,1186.40 1208.35,1188.85 1209.40,1190.60 1211.15,1191.65 1213.60,1192.00"/>
        <lane id=":D3_18_1" index="1" speed="7.33" length="11.73" shape="1208.00,1186.40 1208.35,1190.25 1209.40,1193.00 1211.15,1194.65 1213.60,1195.20"/>
        <lane id=":D3_18_2" index="2" speed="8.10" length="14.57" shape="1208.00,1186.40 1208.35,1191.65 1209.40,1195.40 1211.15,1197.65 1213.60,1198.40"/>
    </edge>
    <edge id=":D3_21" function="internal">
        <lane id=":D3_21_0" index="0" speed="13.89" length="27.37" shape="1204.80,1186.40 1205.30,1194.50 1206.40,1200.00 1207.50,1205.50 1208.00,1213.60"/>
        <lane id=":D3_21_1" index="1" speed="13.89" length="27.37" shape="1204.80,1186.40 1204.80,1213.60"/>
        <lane id=":D3_21_2" index="2" speed="13.89" length="27.37" shape="1204.80,1186.40 1204.30,1194.50 1203.20,1200.00 1202.10,1205.50 1201.60,1213.60"/>
    </edge>
    <edge id=":D3_24" function="internal">
        <lane id=":D3_24_0" index="0" speed="11.39" length="16.28" shape="1201.60,1186.40 1200.65,1195.85 1198.01,1202.10"/>
        <lane id=":D3_24_1" index="1" speed="10.88" length="12.29" shape="1201.60,1186.40 1200.65,1194.45 1198.79,1198.20"/>
        <lane id=":D3_24_2" index="2" speed="10.36" length="9.13" shape="1201.60,1186.40 1200.65,1193.05 1199.41,1195.12"/>
    </edge>
    <edge id=":D3_42" function="internal">
        <lane id=":D3_42_0" index="0" speed="11.39" length="13.57" shape="1198.01,1202.10 1197.80,1202.60 1193.05,1206.65 1186.40,1208.00"/>
    </edge>
    <edge id=":D3_43" function="internal">
        <lane id=":D3_43_0" index="0" speed="10.88" length="14.85" shape="1198.79,1198.20 1197.80,1200.20 1193.05,1203.65 1186.40,1204.80"/>
    </edge>
    <edge id=":D3_44" function="internal">
        <lane id=":D3_44_0" index="0" speed="10.36" length="15.38" shape="1199.41,1195.12 1197.80,1197.80 1193.05,1200.65 1186.40,1201.60"/>
    </edge>
    <edge id=":D3_27" function="internal">
        <lane id=":D3_27_0" index="0" speed="6.51" length="9.03" shape="1186.40,1192.00 1188.85,1191.65 1190.60,1190.60 1191.65,1188.85 1192.00,1186.40"/>
        <lane id=":D3_27_1" index="1" speed="7.33" length="11.73" shape="1186.40,1192.00 1190.25,1191.65 1193.00,1190.60 1194.65,1188.85 1195.20,1186.40"/>
        <lane id=":D3_27_2" index="2" speed="8.10" length="14.57" shape="1186.40,1192.00 1191.65,1191.65 1195.40,1190.60 1197.65,1188.85 1198.40,1186.40"/>
    </edge>
    <edge id=":D3_30" function="internal">
        <lane id=":D3_30_0" index="0" speed="13.89" length="27.37" shape="1186.40,1195.20 1194.50,1194.70 1200.00,1193.60 1205.50,1192.50 1213.60,1192.00"/>
        <lane id=":D3_30_1" index="1" speed="13.89" length="27.37" shape="1186.40,1195.20 1213.60,1195.20"/>
        <lane id=":D3_30_2" index="2" speed="13.89" length="27.37" shape="1186.40,1195.20 1194.50,1195.70 1200.00,1196.80 1205.50,1197.90 1213.60,1198.40"/>
    </edge>
    <edge id=":D3_33" function="internal">
        <lane id=":D3_33_0" index="0" speed="11.39" length="16.28" shape="1186.40,1198.40 1195.85,1199.35 1202.10,1201.99"/>
        <lane id=":D3_33_1" index="1" speed="10.88" length="12.29" shape="1186.40,1198.40 1194.45,1199.35 1198.20,1201.21"/>
        <lane id=":D3_33_2" index="2" speed="10.36" length="9.13" shape="1186.40,1198.40 1193.05,1199.35 1195.12,1200.59"/>
    </edge>
    <edge id=":D3_45" function="internal">
        <lane id=":D3_45_0" index="0" speed="11.39" length="13.57" shape="1202.10,1201.99 1202.60,1202.20 1206.65,1206.95 1208.00,1213.60"/>
    </edge>
    <edge id=":D3_46" function="internal">
        <lane id=":D3_46_0" index="0" speed="10.88" length="14.85" shape="1198.20,1201.21 1200.20,1202.20 1203.65,1206.95 1204.80,1213.60"/>
    </edge>
    <edge id=":D3_47" function="internal">
        <lane id=":D3_47_0" index="0" speed="10.36" length="15.38" shape="1195.12,1200.59 1197.80,1202.20 1200.65,1206.95 1201.60,1213.60"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="272.80" shape="308.00,313.60 308.00,586.40"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="272.80" shape="304.80,313.60 304.80,586.40"/>
        <lane id="A0A1_2" index="2" speed="13.89" length="272.80" shape="301.60,313.60 301.60,586.40"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="272.80" shape="313.60,292.00 586.40,292.00"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="272.80" shape="313.60,295.20 586.40,295.20"/>
        <lane id="A0B0_2" index="2" speed="13.89" length="272.80" shape="313.60,298.40 586.40,298.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="286.40" shape="292.00,286.40 292.00,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="13.89" length="286.40" shape="295.20,286.40 295.20,0.00"/>
        <lane id="A0bottom0_2" index="2" speed="13.89" length="286.40" shape="298.40,286.40 298.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" speed="13.89" length="286.40" shape="286.40,308.00 0.00,308.00"/>
        <lane id="A0left0_1" index="1" speed="13.89" length="286.40" shape="286.40,304.80 0.00,304.80"/>
        <lane id="A0left0_2" index="2" speed="13.89" length="286.40" shape="286.40,301.60 0.00,301.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="272.80" shape="292.00,586.40 292.00,313.60"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="272.80" shape="295.20,586.40 295.20,313.60"/>
        <lane id="A1A0_2" index="2" speed="13.89" length="272.80" shape="298.40,586.40 298.40,313.60"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="272.80" shape="308.00,613.60 308.00,886.40"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="272.80" shape="304.80,613.60 304.80,886.40"/>
        <lane id="A1A2_2" index="2" speed="13.89" length="272.80" shape="301.60,613.60 301.60,886.40"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="272.80" shape="313.60,592.00 586.40,592.00"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="272.80" shape="313.60,595.20 586.40,595.20"/>
        <lane id="A1B1_2" index="2" speed="13.89" length="272.80" shape="313.60,598.40 586.40,598.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" speed="13.89" length="286.40" shape="286.40,608.00 0.00,608.00"/>
        <lane id="A1left1_1" index="1" speed="13.89" length="286.40" shape="286.40,604.80 0.00,604.80"/>
        <lane id="A1left1_2" index="2" speed="13.89" length="286.40" shape="286.40,601.60 0.00,601.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="272.80" shape="292.00,886.40 292.00,613.60"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="272.80" shape="295.20,886.40 295.20,613.60"/>
        <lane id="A2A1_2" index="2" speed="13.89" length="272.80" shape="298.40,886.40 298.40,613.60"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="272.80" shape="308.00,913.60 308.00,1186.40"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="272.80" shape="304.80,913.60 304.80,1186.40"/>
        <lane id="A2A3_2" index="2" speed="13.89" length="272.80" shape="301.60,913.60 301.60,1186.40"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="272.80" shape="313.60,892.00 586.40,892.00"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="272.80" shape="313.60,895.20 586.40,895.20"/>
        <lane id="A2B2_2" index="2" speed="13.89" length="272.80" shape="313.60,898.40 586.40,898.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" speed="13.89" length="286.40" shape="286.40,908.00 0.00,908.00"/>
        <lane id="A2left2_1" index="1" speed="13.89" length="286.40" shape="286.40,904.80 0.00,904.80"/>
        <lane id="A2left2_2" index="2" speed="13.89" length="286.40" shape="286.40,901.60 0.00,901.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="272.80" shape="292.00,1186.40 292.00,913.60"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="272.80" shape="295.20,1186.40 295.20,913.60"/>
        <lane id="A3A2_2" index="2" speed="13.89" length="272.80" shape="298.40,1186.40 298.40,913.60"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="272.80" shape="313.60,1192.00 586.40,1192.00"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="272.80" shape="313.60,1195.20 586.40,1195.20"/>
        <lane id="A3B3_2" index="2" speed="13.89" length="272.80" shape="313.60,1198.40 586.40,1198.40"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1">
        <lane id="A3left3_0" index="0" speed="13.89" length="286.40" shape="286.40,1208.00 0.00,1208.00"/>
        <lane id="A3left3_1" index="1" speed="13.89" length="286.40" shape="286.40,1204.80 0.00,1204.80"/>
        <lane id="A3left3_2" index="2" speed="13.89" length="286.40" shape="286.40,1201.60 0.00,1201.60"/>
    </edge>
    <edge id="A3top0" from="A3" to="top0" priority="-1">
        <lane id="A3top0_0" index="0" speed="13.89" length="286.40" shape="308.00,1213.60 308.00,1500.00"/>
        <lane id="A3top0_1" index="1" speed="13.89" length="286.40" shape="304.80,1213.60 304.80,1500.00"/>
        <lane id="A3top0_2" index="2" speed="13.89" length="286.40" shape="301.60,1213.60 301.60,1500.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="272.80" shape="586.40,308.00 313.60,308.00"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="272.80" shape="586.40,304.80 313.60,304.80"/>
        <lane id="B0A0_2" index="2" speed="13.89" length="272.80" shape="586.40,301.60 313.60,301.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="272.80" shape="608.00,313.60 608.00,586.40"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="272.80" shape="604.80,313.60 604.80,586.40"/>
        <lane id="B0B1_2" index="2" speed="13.89" length="272.80" shape="601.60,313.60 601.60,586.40"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="272.80" shape="613.60,292.00 886.40,292.00"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="272.80" shape="613.60,295.20 886.40,295.20"/>
        <lane id="B0C0_2" index="2" speed="13.89" length="272.80" shape="613.60,298.40 886.40,298.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="286.40" shape="592.00,286.40 592.00,0.00"/>
        <lane id="B0bottom1_1" index="1" speed="13.89" length="286.40" shape="595.20,286.40 595.20,0.00"/>
        <lane id="B0bottom1_2" index="2" speed="13.89" length="286.40" shape="598.40,286.40 598.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="272.80" shape="586.40,608.00 313.60,608.00"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="272.80" shape="586.40,604.80 313.60,604.80"/>
        <lane id="B1A1_2" index="2" speed="13.89" length="272.80" shape="586.40,601.60 313.60,601.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="272.80" shape="592.00,586.40 592.00,313.60"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="272.80" shape="595.20,586.40 595.20,313.60"/>
        <lane id="B1B0_2" index="2" speed="13.89" length="272.80" shape="598.40,586.40 598.40,313.60"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="272.80" shape="608.00,613.60 608.00,886.40"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="272.80" shape="604.80,613.60 604.80,886.40"/>
        <lane id="B1B2_2" index="2" speed="13.89" length="272.80" shape="601.60,613.60 601.60,886.40"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="272.80" shape="613.60,592.00 886.40,592.00"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="272.80" shape="613.60,595.20 886.40,595.20"/>
        <lane id="B1C1_2" index="2" speed="13.89" length="272.80" shape="613.60,598.40 886.40,598.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="272.80" shape="586.40,908.00 313.60,908.00"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="272.80" shape="586.40,904.80 313.60,904.80"/>
        <lane id="B2A2_2" index="2" speed="13.89" length="272.80" shape="586.40,901.60 313.60,901.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="272.80" shape="592.00,886.40 592.00,613.60"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="272.80" shape="595.20,886.40 595.20,613.60"/>
        <lane id="B2B1_2" index="2" speed="13.89" length="272.80" shape="598.40,886.40 598.40,613.60"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="272.80" shape="608.00,913.60 608.00,1186.40"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="272.80" shape="604.80,913.60 604.80,1186.40"/>
        <lane id="B2B3_2" index="2" speed="13.89" length="272.80" shape="601.60,913.60 601.60,1186.40"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="272.80" shape="613.60,892.00 886.40,892.00"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="272.80" shape="613.60,895.20 886.40,895.20"/>
        <lane id="B2C2_2" index="2" speed="13.89" length="272.80" shape="613.60,898.40 886.40,898.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="272.80" shape="586.40,1208.00 313.60,1208.00"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="272.80" shape="586.40,1204.80 313.60,1204.80"/>
        <lane id="B3A3_2" index="2" speed="13.89" length="272.80" shape="586.40,1201.60 313.60,1201.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="272.80" shape="592.00,1186.40 592.00,913.60"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="272.80" shape="595.20,1186.40 595.20,913.60"/>
        <lane id="B3B2_2" index="2" speed="13.89" length="272.80" shape="598.40,1186.40 598.40,913.60"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="272.80" shape="613.60,1192.00 886.40,1192.00"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="272.80" shape="613.60,1195.20 886.40,1195.20"/>
        <lane id="B3C3_2" index="2" speed="13.89" length="272.80" shape="613.60,1198.40 886.40,1198.40"/>
    </edge>
    <edge id="B3top1" from="B3" to="top1" priority="-1">
        <lane id="B3top1_0" index="0" speed="13.89" length="286.40" shape="608.00,1213.60 608.00,1500.00"/>
        <lane id="B3top1_1" index="1" speed="13.89" length="286.40" shape="604.80,1213.60 604.80,1500.00"/>
        <lane id="B3top1_2" index="2" speed="13.89" length="286.40" shape="601.60,1213.60 601.60,1500.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="272.80" shape="886.40,308.00 613.60,308.00"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="272.80" shape="886.40,304.80 613.60,304.80"/>
        <lane id="C0B0_2" index="2" speed="13.89" length="272.80" shape="886.40,301.60 613.60,301.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="272.80" shape="908.00,313.60 908.00,586.40"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="272.80" shape="904.80,313.60 904.80,586.40"/>
        <lane id="C0C1_2" index="2" speed="13.89" length="272.80" shape="901.60,313.60 901.60,586.40"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="272.80" shape="913.60,292.00 1186.40,292.00"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="272.80" shape="913.60,295.20 1186.40,295.20"/>
        <lane id="C0D0_2" index="2" speed="13.89" length="272.80" shape="913.60,298.40 1186.40,298.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="286.40" shape="892.00,286.40 892.00,0.00"/>
        <lane id="C0bottom2_1" index="1" speed="13.89" length="286.40" shape="895.20,286.40 895.20,0.00"/>
        <lane id="C0bottom2_2" index="2" speed="13.89" length="286.40" shape="898.40,286.40 898.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="272.80" shape="886.40,608.00 613.60,608.00"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="272.80" shape="886.40,604.80 613.60,604.80"/>
        <lane id="C1B1_2" index="2" speed="13.89" length="272.80" shape="886.40,601.60 613.60,601.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="272.80" shape="892.00,586.40 892.00,313.60"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="272.80" shape="895.20,586.40 895.20,313.60"/>
        <lane id="C1C0_2" index="2" speed="13.89" length="272.80" shape="898.40,586.40 898.40,313.60"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="272.80" shape="908.00,613.60 908.00,886.40"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="272.80" shape="904.80,613.60 904.80,886.40"/>
        <lane id="C1C2_2" index="2" speed="13.89" length="272.80" shape="901.60,613.60 901.60,886.40"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="272.80" shape="913.60,592.00 1186.40,592.00"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="272.80" shape="913.60,595.20 1186.40,595.20"/>
        <lane id="C1D1_2" index="2" speed="13.89" length="272.80" shape="913.60,598.40 1186.40,598.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="272.80" shape="886.40,908.00 613.60,908.00"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="272.80" shape="886.40,904.80 613.60,904.80"/>
        <lane id="C2B2_2" index="2" speed="13.89" length="272.80" shape="886.40,901.60 613.60,901.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="272.80" shape="892.00,886.40 892.00,613.60"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="272.80" shape="895.20,886.40 895.20,613.60"/>
        <lane id="C2C1_2" index="2" speed="13.89" length="272.80" shape="898.40,886.40 898.40,613.60"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="272.80" shape="908.00,913.60 908.00,1186.40"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="272.80" shape="904.80,913.60 904.80,1186.40"/>
        <lane id="C2C3_2" index="2" speed="13.89" length="272.80" shape="901.60,913.60 901.60,1186.40"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="272.80" shape="913.60,892.00 1186.40,892.00"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="272.80" shape="913.60,895.20 1186.40,895.20"/>
        <lane id="C2D2_2" index="2" speed="13.89" length="272.80" shape="913.60,898.40 1186.40,898.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="272.80" shape="886.40,1208.00 613.60,1208.00"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="272.80" shape="886.40,1204.80 613.60,1204.80"/>
        <lane id="C3B3_2" index="2" speed="13.89" length="272.80" shape="886.40,1201.60 613.60,1201.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="272.80" shape="892.00,1186.40 892.00,913.60"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="272.80" shape="895.20,1186.40 895.20,913.60"/>
        <lane id="C3C2_2" index="2" speed="13.89" length="272.80" shape="898.40,1186.40 898.40,913.60"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="272.80" shape="913.60,1192.00 1186.40,1192.00"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="272.80" shape="913.60,1195.20 1186.40,1195.20"/>
        <lane id="C3D3_2" index="2" speed="13.89" length="272.80" shape="913.60,1198.40 1186.40,1198.40"/>
    </edge>
    <edge id="C3top2" from="C3" to="top2" priority="-1">
        <lane id="C3top2_0" index="0" speed="13.89" length="286.40" shape="908.00,1213.60 908.00,1500.00"/>
        <lane id="C3top2_1" index="1" speed="13.89" length="286.40" shape="904.80,1213.60 904.80,1500.00"/>
        <lane id="C3top2_2" index="2" speed="13.89" length="286.40" shape="901.60,1213.60 901.60,1500.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="272.80" shape="1186.40,308.00 913.60,308.00"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="272.80" shape="1186.40,304.80 913.60,304.80"/>
        <lane id="D0C0_2" index="2" speed="13.89" length="272.80" shape="1186.40,301.60 913.60,301.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="272.80" shape="1208.00,313.60 1208.00,586.40"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="272.80" shape="1204.80,313.60 1204.80,586.40"/>
        <lane id="D0D1_2" index="2" speed="13.89" length="272.80" shape="1201.60,313.60 1201.60,586.40"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="286.40" shape="1192.00,286.40 1192.00,0.00"/>
        <lane id="D0bottom3_1" index="1" speed="13.89" length="286.40" shape="1195.20,286.40 1195.20,0.00"/>
        <lane id="D0bottom3_2" index="2" speed="13.89" length="286.40" shape="1198.40,286.40 1198.40,0.00"/>
    </edge>
    <edge id="D0right0" from="D0" to="right0" priority="-1">
        <lane id="D0right0_0" index="0" speed="13.89" length="286.40" shape="1213.60,292.00 1500.00,292.00"/>
        <lane id="D0right0_1" index="1" speed="13.89" length="286.40" shape="1213.60,295.20 1500.00,295.20"/>
        <lane id="D0right0_2" index="2" speed="13.89" length="286.40" shape="1213.60,298.40 1500.00,298.40"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="272.80" shape="1186.40,608.00 913.60,608.00"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="272.80" shape="1186.40,604.80 913.60,604.80"/>
        <lane id="D1C1_2" index="2" speed="13.89" length="272.80" shape="1186.40,601.60 913.60,601.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="272.80" shape="1192.00,586.40 1192.00,313.60"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="272.80" shape="1195.20,586.40 1195.20,313.60"/>
        <lane id="D1D0_2" index="2" speed="13.89" length="272.80" shape="1198.40,586.40 1198.40,313.60"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="272.80" shape="1208.00,613.60 1208.00,886.40"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="272.80" shape="1204.80,613.60 1204.80,886.40"/>
        <lane id="D1D2_2" index="2" speed="13.89" length="272.80" shape="1201.60,613.60 1201.60,886.40"/>
    </edge>
    <edge id="D1right1" from="D1" to="right1" priority="-1">
        <lane id="D1right1_0" index="0" speed="13.89" length="286.40" shape="1213.60,592.00 1500.00,592.00"/>
        <lane id="D1right1_1" index="1" speed="13.89" length="286.40" shape="1213.60,595.20 1500.00,595.20"/>
        <lane id="D1right1_2" index="2" speed="13.89" length="286.40" shape="1213.60,598.40 1500.00,598.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="272.80" shape="1186.40,908.00 913.60,908.00"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="272.80" shape="1186.40,904.80 913.60,904.80"/>
        <lane id="D2C2_2" index="2" speed="13.89" length="272.80" shape="1186.40,901.60 913.60,901.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="272.80" shape="1192.00,886.40 1192.00,613.60"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="272.80" shape="1195.20,886.40 1195.20,613.60"/>
        <lane id="D2D1_2" index="2" speed="13.89" length="272.80" shape="1198.40,886.40 1198.40,613.60"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="272.80" shape="1208.00,913.60 1208.00,1186.40"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="272.80" shape="1204.80,913.60 1204.80,1186.40"/>
        <lane id="D2D3_2" index="2" speed="13.89" length="272.80" shape="1201.60,913.60 1201.60,1186.40"/>
    </edge>
    <edge id="D2right2" from="D2" to="right2" priority="-1">
        <lane id="D2right2_0" index="0" speed="13.89" length="286.40" shape="1213.60,892.00 1500.00,892.00"/>
        <lane id="D2right2_1" index="1" speed="13.89" length="286.40" shape="1213.60,895.20 1500.00,895.20"/>
        <lane id="D2right2_2" index="2" speed="13.89" length="286.40" shape="1213.60,898.40 1500.00,898.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="272.80" shape="1186.40,1208.00 913.60,1208.00"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="272.80" shape="1186.40,1204.80 913.60,1204.80"/>
        <lane id="D3C3_2" index="2" speed="13.89" length="272.80" shape="1186.40,1201.60 913.60,1201.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="272.80" shape="1192.00,1186.40 1192.00,913.60"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="272.80" shape="1195.20,1186.40 1195.20,913.60"/>
        <lane id="D3D2_2" index="2" speed="13.89" length="272.80" shape="1198.40,1186.40 1198.40,913.60"/>
    </edge>
    <edge id="D3right3" from="D3" to="right3" priority="-1">
        <lane id="D3right3_0" index="0" speed="13.89" length="286.40" shape="1213.60,1192.00 1500.00,1192.00"/>
        <lane id="D3right3_1" index="1" speed="13.89" length="286.40" shape="1213.60,1195.20 1500.00,1195.20"/>
        <lane id="D3right3_2" index="2" speed="13.89" length="286.40" shape="1213.60,1198.40 1500.00,1198.40"/>
    </edge>
    <edge id="D3top3" from="D3" to="top3" priority="-1">
        <lane id="D3top3_0" index="0" speed="13.89" length="286.40" shape="1208.00,1213.60 1208.00,1500.00"/>
        <lane id="D3top3_1" index="1" speed="13.89" length="286.40" shape="1204.80,1213.60 1204.80,1500.00"/>
        <lane id="D3top3_2" index="2" speed="13.89" length="286.40" shape="1201.60,1213.60 1201.60,1500.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="286.40" shape="308.00,0.00 308.00,286.40"/>
        <lane id="bottom0A0_1" index="1" speed="13.89" length="286.40" shape="304.80,0.00 304.80,286.40"/>
        <lane id="bottom0A0_2" index="2" speed="13.89" length="286.40" shape="301.60,0.00 301.60,286.40"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="286.40" shape="608.00,0.00 608.00,286.40"/>
        <lane id="bottom1B0_1" index="1" speed="13.89" length="286.40" shape="604.80,0.00 604.80,286.40"/>
        <lane id="bottom1B0_2" index="2" speed="13.89" length="286.40" shape="601.60,0.00 601.60,286.40"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="286.40" shape="908.00,0.00 908.00,286.40"/>
        <lane id="bottom2C0_1" index="1" speed="13.89" length="286.40" shape="904.80,0.00 904.80,286.40"/>
        <lane id="bottom2C0_2" index="2" speed="13.89" length="286.40" shape="901.60,0.00 901.60,286.40"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="286.40" shape="1208.00,0.00 1208.00,286.40"/>
        <lane id="bottom3D0_1" index="1" speed="13.89" length="286.40" shape="1204.80,0.00 1204.80,286.40"/>
        <lane id="bottom3D0_2" index="2" speed="13.89" length="286.40" shape="1201.60,0.00 1201.60,286.40"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" speed="13.89" length="286.40" shape="0.00,292.00 286.40,292.00"/>
        <lane id="left0A0_1" index="1" speed="13.89" length="286.40" shape="0.00,295.20 286.40,295.20"/>
        <lane id="left0A0_2" index="2" speed="13.89" length="286.40" shape="0.00,298.40 286.40,298.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" speed="13.89" length="286.40" shape="0.00,592.00 286.40,592.00"/>
        <lane id="left1A1_1" index="1" speed="13.89" length="286.40" shape="0.00,595.20 286.40,595.20"/>
        <lane id="left1A1_2" index="2" speed="13.89" length="286.40" shape="0.00,598.40 286.40,598.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" speed="13.89" length="286.40" shape="0.00,892.00 286.40,892.00"/>
        <lane id="left2A2_1" index="1" speed="13.89" length="286.40" shape="0.00,895.20 286.40,895.20"/>
        <lane id="left2A2_2" index="2" speed="13.89" length="286.40" shape="0.00,898.40 286.40,898.40"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="-1">
        <lane id="left3A3_0" index="0" speed="13.89" length="286.40" shape="0.00,1192.00 286.40,1192.00"/>
        <lane id="left3A3_1" index="1" speed="13.89" length="286.40" shape="0.00,1195.20 286.40,1195.20"/>
        <lane id="left3A3_2" index="2" speed="13.89" length="286.40" shape="0.00,1198.40 286.40,1198.40"/>
    </edge>
    <edge id="right0D0" from="right0" to="D0" priority="-1">
        <lane id="right0D0_0" index="0" speed="13.89" length="286.40" shape="1500.00,308.00 1213.60,308.00"/>
        <lane id="right0D0_1" index="1" speed="13.89" length="286.40" shape="1500.00,304.80 1213.60,304.80"/>
        <lane id="right0D0_2" index="2" speed="13.89" length="286.40" shape="1500.00,301.60 1213.60,301.60"/>
    </edge>
    <edge id="right1D1" from="right1" to="D1" priority="-1">
        <lane id="right1D1_0" index="0" speed="13.89" length="286.40" shape="1500.00,608.00 1213.60,608.00"/>
        <lane id="right1D1_1" index="1" speed="13.89" length="286.40" shape="1500.00,604.80 1213.60,604.80"/>
        <lane id="right1D1_2" index="2" speed="13.89" length="286.40" shape="1500.00,601.60 1213.60,601.60"/>
    </edge>
    <edge id="right2D2" from="right2" to="D2" priority="-1">
        <lane id="right2D2_0" index="0" speed="13.89" length="286.40" shape="1500.00,908.00 1213.60,908.00"/>
        <lane id="right2D2_1" index="1" speed="13.89" length="286.40" shape="1500.00,904.80 1213.60,904.80"/>
        <lane id="right2D2_2" index="2" speed="13.89" length="286.40" shape="1500.00,901.60 1213.60,901.60"/>
    </edge>
    <edge id="right3D3" from="right3" to="D3" priority="-1">
        <lane id="right3D3_0" index="0" speed="13.89" length="286.40" shape="1500.00,1208.00 1213.60,1208.00"/>
        <lane id="right3D3_1" index="1" speed="13.89" length="286.40" shape="1500.00,1204.80 1213.60,1204.80"/>
        <lane id="right3D3_2" index="2" speed="13.89" length="286.40" shape="1500.00,1201.60 1213.60,1201.60"/>
    </edge>
    <edge id="top0A3" from="top0" to="A3" priority="-1">
        <lane id="top0A3_0" index="0" speed="13.89" length="286.40" shape="292.00,1500.00 292.00,1213.60"/>
        <lane id="top0A3_1" index="1" speed="13.89" length="286.40" shape="295.20,1500.00 295.20,1213.60"/>
        <lane id="top0A3_2" index="2" speed="13.89" length="286.40" shape="298.40,1500.00 298.40,1213.60"/>
    </edge>
    <edge id="top1B3" from="top1" to="B3" priority="-1">
        <lane id="top1B3_0" index="0" speed="13.89" length="286.40" shape="592.00,1500.00 592.00,1213.60"/>
        <lane id="top1B3_1" index="1" speed="13.89" length="286.40" shape="595.20,1500.00 595.20,1213.60"/>
        <lane id="top1B3_2" index="2" speed="13.89" length="286.40" shape="598.40,1500.00 598.40,1213.60"/>
    </edge>
    <edge id="top2C3" from="top2" to="C3" priority="-1">
        <lane id="top2C3_0" index="0" speed="13.89" length="286.40" shape="892.00,1500.00 892.00,1213.60"/>
        <lane id="top2C3_1" index="1" speed="13.89" length="286.40" shape="895.20,1500.00 895.20,1213.60"/>
        <lane id="top2C3_2" index="2" speed="13.89" length="286.40" shape="898.40,1500.00 898.40,1213.60"/>
    </edge>
    <edge id="top3D3" from="top3" to="D3" priority="-1">
        <lane id="top3D3_0" index="0" speed="13.89" length="286.40" shape="1192.00,1500.00 1192.00,1213.60"/>
        <lane id="top3D3_1" index="1" speed="13.89" length="286.40" shape="1195.20,1500.00 1195.20,1213.60"/>
        <lane id="top3D3_2" index="2" speed="13.89" length="286.40" shape="1198.40,1500.00 1198.40,1213.60"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="10"  state="GGGGGGrrrsssrrrrrrGGGGGGrrrsssrrrrrr"/>    <!-- S-S, N-N -->
        <phase duration="3"   state="yyyyyyrrrsssrrrrrryyyyyyrrrsssrrrrrr"/>
        <phase duration="10"  state="sssrrrGGGsssrrrrrrsssrrrGGGsssrrrrrr"/>    <!-- S-E, N-W -->
        <phase duration="3"   state="sssrrrGGGsssrrrrrrsssrrryyysssrrrrrr"/>
        <phase duration="10"  state="GGGGGGGGGsssrrrrrrsssrrrrrrsssrrrrrr"/>    <!-- S-S, S-E -->
        <phase duration="3"   state="yyyyyyyyysssrrrrrrsssrrrrrrsssrrrrrr"/>
		<phase duration="10"  state="sssrrrrrrsssrrrrrrGGGGGGGGGsssrrrrrr"/>    <!-- N-N, N-W -->
		<phase duration="3"   state="sssrrrrrrsssrrrrrryyyyyyyyysssrrrrrr"/>

        <phase duration="10"  state="sssrrrrrrGGGGGGrrrsssrrrrrrGGGGGGrrr"/>    <!-- W-W, E-E -->
        <phase duration="3"   state="sssrrrrrryyyyyyrrrsssrrrrrryyyyyyrrr"/>
        <phase duration="10"  state="sssrrrrrrsssrrrGGGsssrrrrrrsssrrrGGG"/>    <!-- W-S, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrryyysssrrrrrrsssrrrGGG"/>
        <phase duration="10"  state="sssrrrrrrsssrrrrrrsssrrrrrrGGGGGGGGG"/>    <!-- E-E, E-N -->
        <phase duration="3"   state="sssrrrrrrsssrrrrrrsssrrrrrryyyyyyyyy"/>
		<phase duration="10"  state="sssrrrrrrGGGGGGGGGsssrrrrrrsssrrrrrr"/>    <!-- W-W, W-S -->
		<phase duration="3"   state="sssrrrrrryyyyyyyyysssrrrrrrsssrrrrrr"/>
    </tlLogic>

    <junction id="A0" type="traffic_light_right_on_red" x="300.00" y="300.00" incLanes="A1A0_0 A1A0_1 A1A0_2 B0A0_0 B0A0_1 B0A0_2 bottom0A0_0 bottom0A0_1 bottom0A0_2 left0A0_0 left0A0_1 left0A0_2" intLanes=":A0_0_0 :A0_0_1 :A0_0_2 :A0_3_0 :A0_3_1 :A0_3_2 :A0_36_0 :A0_37_0 :A0_38_0 :A0_9_0 :A0_9_1 :A0_9_2 :A0_12_0 :A0_12_1 :A0_12_2 :A0_39_0 :A0_40_0 :A0_41_0 :A0_18_0 :A0_18_1 :A0_18_2 :A0_21_0 :A0_21_1 :A0_21_2 :A0_42_0 :A0_43_0 :A0_44_0 :A0_27_0 :A0_27_1 :A0_27_2 :A0_30_0 :A0_30_1 :A0_30_2 :A0_45_0 :A0_46_0 :A0_47_0" shape="290.40,313.60 309.60,313.60 310.04,311.38 310.60,310.60 311.38,310.04 312.38,309.71 313.60,309.60 313.60,290.40 311.38,289.96 310.60,289.40 310.04,288.62 309.71,287.62 309.60,286.40 290.40,286.40 289.96,288.62 289.40,289.40 288.62,289.96 287.62,290.29 286.40,290.40 286.40,309.60 288.62,310.04 289.40,310.60 289.96,311.38 290.29,312.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="A1" type="traffic_light_right_on_red" x="300.00" y="600.00" incLanes="A2A1_0 A2A1_1 A2A1_2 B1A1_0 B1A1_1 B1A1_2 A0A1_0 A0A1_1 A0A1_2 left1A1_0 left1A1_1 left1A1_2" intLanes=":A1_0_0 :A1_0_1 :A1_0_2 :A1_3_0 :A1_3_1 :A1_3_2 :A1_36_0 :A1_37_0 :A1_38_0 :A1_9_0 :A1_9_1 :A1_9_2 :A1_12_0 :A1_12_1 :A1_12_2 :A1_39_0 :A1_40_0 :A1_41_0 :A1_18_0 :A1_18_1 :A1_18_2 :A1_21_0 :A1_21_1 :A1_21_2 :A1_42_0 :A1_43_0 :A1_44_0 :A1_27_0 :A1_27_1 :A1_27_2 :A1_30_0 :A1_30_1 :A1_30_2 :A1_45_0 :A1_46_0 :A1_47_0" shape="290.40,613.60 309.60,613.60 310.04,611.38 310.60,610.60 311.38,610.04 312.38,609.71 313.60,609.60 313.60,590.40 311.38,589.96 310.60,589.40 310.04,588.62 309.71,587.62 309.60,586.40 290.40,586.40 289.96,588.62 289.40,589.40 288.62,589.96 287.62,590.29 286.40,590.40 286.40,609.60 288.62,610.04 289.40,610.60 289.96,611.38 290.29,612.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="A2" type="traffic_light_right_on_red" x="300.00" y="900.00" incLanes="A3A2_0 A3A2_1 A3A2_2 B2A2_0 B2A2_1 B2A2_2 A1A2_0 A1A2_1 A1A2_2 left2A2_0 left2A2_1 left2A2_2" intLanes=":A2_0_0 :A2_0_1 :A2_0_2 :A2_3_0 :A2_3_1 :A2_3_2 :A2_36_0 :A2_37_0 :A2_38_0 :A2_9_0 :A2_9_1 :A2_9_2 :A2_12_0 :A2_12_1 :A2_12_2 :A2_39_0 :A2_40_0 :A2_41_0 :A2_18_0 :A2_18_1 :A2_18_2 :A2_21_0 :A2_21_1 :A2_21_2 :A2_42_0 :A2_43_0 :A2_44_0 :A2_27_0 :A2_27_1 :A2_27_2 :A2_30_0 :A2_30_1 :A2_30_2 :A2_45_0 :A2_46_0 :A2_47_0" shape="290.40,913.60 309.60,913.60 310.04,911.38 310.60,910.60 311.38,910.04 312.38,909.71 313.60,909.60 313.60,890.40 311.38,889.96 310.60,889.40 310.04,888.62 309.71,887.62 309.60,886.40 290.40,886.40 289.96,888.62 289.40,889.40 288.62,889.96 287.62,890.29 286.40,890.40 286.40,909.60 288.62,910.04 289.40,910.60 289.96,911.38 290.29,912.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="A3" type="traffic_light_right_on_red" x="300.00" y="1200.00" incLanes="top0A3_0 top0A3_1 top0A3_2 B3A3_0 B3A3_1 B3A3_2 A2A3_0 A2A3_1 A2A3_2 left3A3_0 left3A3_1 left3A3_2" intLanes=":A3_0_0 :A3_0_1 :A3_0_2 :A3_3_0 :A3_3_1 :A3_3_2 :A3_36_0 :A3_37_0 :A3_38_0 :A3_9_0 :A3_9_1 :A3_9_2 :A3_12_0 :A3_12_1 :A3_12_2 :A3_39_0 :A3_40_0 :A3_41_0 :A3_18_0 :A3_18_1 :A3_18_2 :A3_21_0 :A3_21_1 :A3_21_2 :A3_42_0 :A3_43_0 :A3_44_0 :A3_27_0 :A3_27_1 :A3_27_2 :A3_30_0 :A3_30_1 :A3_30_2 :A3_45_0 :A3_46_0 :A3_47_0" shape="290.40,1213.60 309.60,1213.60 310.04,1211.38 310.60,1210.60 311.38,1210.04 312.38,1209.71 313.60,1209.60 313.60,1190.40 311.38,1189.96 310.60,1189.40 310.04,1188.62 309.71,1187.62 309.60,1186.40 290.40,1186.40 289.96,1188.62 289.40,1189.40 288.62,1189.96 287.62,1190.29 286.40,1190.40 286.40,1209.60 288.62,1210.04 289.40,1210.60 289.96,1211.38 290.29,1212.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="B0" type="traffic_light_right_on_red" x="600.00" y="300.00" incLanes="B1B0_0 B1B0_1 B1B0_2 C0B0_0 C0B0_1 C0B0_2 bottom1B0_0 bottom1B0_1 bottom1B0_2 A0B0_0 A0B0_1 A0B0_2" intLanes=":B0_0_0 :B0_0_1 :B0_0_2 :B0_3_0 :B0_3_1 :B0_3_2 :B0_36_0 :B0_37_0 :B0_38_0 :B0_9_0 :B0_9_1 :B0_9_2 :B0_12_0 :B0_12_1 :B0_12_2 :B0_39_0 :B0_40_0 :B0_41_0 :B0_18_0 :B0_18_1 :B0_18_2 :B0_21_0 :B0_21_1 :B0_21_2 :B0_42_0 :B0_43_0 :B0_44_0 :B0_27_0 :B0_27_1 :B0_27_2 :B0_30_0 :B0_30_1 :B0_30_2 :B0_45_0 :B0_46_0 :B0_47_0" shape="590.40,313.60 609.60,313.60 610.04,311.38 610.60,310.60 611.38,310.04 612.38,309.71 613.60,309.60 613.60,290.40 611.38,289.96 610.60,289.40 610.04,288.62 609.71,287.62 609.60,286.40 590.40,286.40 589.96,288.62 589.40,289.40 588.62,289.96 587.62,290.29 586.40,290.40 586.40,309.60 588.62,310.04 589.40,310.60 589.96,311.38 590.29,312.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="B1" type="traffic_light_right_on_red" x="600.00" y="600.00" incLanes="B2B1_0 B2B1_1 B2B1_2 C1B1_0 C1B1_1 C1B1_2 B0B1_0 B0B1_1 B0B1_2 A1B1_0 A1B1_1 A1B1_2" intLanes=":B1_0_0 :B1_0_1 :B1_0_2 :B1_3_0 :B1_3_1 :B1_3_2 :B1_36_0 :B1_37_0 :B1_38_0 :B1_9_0 :B1_9_1 :B1_9_2 :B1_12_0 :B1_12_1 :B1_12_2 :B1_39_0 :B1_40_0 :B1_41_0 :B1_18_0 :B1_18_1 :B1_18_2 :B1_21_0 :B1_21_1 :B1_21_2 :B1_42_0 :B1_43_0 :B1_44_0 :B1_27_0 :B1_27_1 :B1_27_2 :B1_30_0 :B1_30_1 :B1_30_2 :B1_45_0 :B1_46_0 :B1_47_0" shape="590.40,613.60 609.60,613.60 610.04,611.38 610.60,610.60 611.38,610.04 612.38,609.71 613.60,609.60 613.60,590.40 611.38,589.96 610.60,589.40 610.04,588.62 609.71,587.62 609.60,586.40 590.40,586.40 589.96,588.62 589.40,589.40 588.62,589.96 587.62,590.29 586.40,590.40 586.40,609.60 588.62,610.04 589.40,610.60 589.96,611.38 590.29,612.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="B2" type="traffic_light_right_on_red" x="600.00" y="900.00" incLanes="B3B2_0 B3B2_1 B3B2_2 C2B2_0 C2B2_1 C2B2_2 B1B2_0 B1B2_1 B1B2_2 A2B2_0 A2B2_1 A2B2_2" intLanes=":B2_0_0 :B2_0_1 :B2_0_2 :B2_3_0 :B2_3_1 :B2_3_2 :B2_36_0 :B2_37_0 :B2_38_0 :B2_9_0 :B2_9_1 :B2_9_2 :B2_12_0 :B2_12_1 :B2_12_2 :B2_39_0 :B2_40_0 :B2_41_0 :B2_18_0 :B2_18_1 :B2_18_2 :B2_21_0 :B2_21_1 :B2_21_2 :B2_42_0 :B2_43_0 :B2_44_0 :B2_27_0 :B2_27_1 :B2_27_2 :B2_30_0 :B2_30_1 :B2_30_2 :B2_45_0 :B2_46_0 :B2_47_0" shape="590.40,913.60 609.60,913.60 610.04,911.38 610.60,910.60 611.38,910.04 612.38,909.71 613.60,909.60 613.60,890.40 611.38,889.96 610.60,889.40 610.04,888.62 609.71,887.62 609.60,886.40 590.40,886.40 589.96,888.62 589.40,889.40 588.62,889.96 587.62,890.29 586.40,890.40 586.40,909.60 588.62,910.04 589.40,910.60 589.96,911.38 590.29,912.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="B3" type="traffic_light_right_on_red" x="600.00" y="1200.00" incLanes="top1B3_0 top1B3_1 top1B3_2 C3B3_0 C3B3_1 C3B3_2 B2B3_0 B2B3_1 B2B3_2 A3B3_0 A3B3_1 A3B3_2" intLanes=":B3_0_0 :B3_0_1 :B3_0_2 :B3_3_0 :B3_3_1 :B3_3_2 :B3_36_0 :B3_37_0 :B3_38_0 :B3_9_0 :B3_9_1 :B3_9_2 :B3_12_0 :B3_12_1 :B3_12_2 :B3_39_0 :B3_40_0 :B3_41_0 :B3_18_0 :B3_18_1 :B3_18_2 :B3_21_0 :B3_21_1 :B3_21_2 :B3_42_0 :B3_43_0 :B3_44_0 :B3_27_0 :B3_27_1 :B3_27_2 :B3_30_0 :B3_30_1 :B3_30_2 :B3_45_0 :B3_46_0 :B3_47_0" shape="590.40,1213.60 609.60,1213.60 610.04,1211.38 610.60,1210.60 611.38,1210.04 612.38,1209.71 613.60,1209.60 613.60,1190.40 611.38,1189.96 610.60,1189.40 610.04,1188.62 609.71,1187.62 609.60,1186.40 590.40,1186.40 589.96,1188.62 589.40,1189.40 588.62,1189.96 587.62,1190.29 586.40,1190.40 586.40,1209.60 588.62,1210.04 589.40,1210.60 589.96,1211.38 590.29,1212.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="C0" type="traffic_light_right_on_red" x="900.00" y="300.00" incLanes="C1C0_0 C1C0_1 C1C0_2 D0C0_0 D0C0_1 D0C0_2 bottom2C0_0 bottom2C0_1 bottom2C0_2 B0C0_0 B0C0_1 B0C0_2" intLanes=":C0_0_0 :C0_0_1 :C0_0_2 :C0_3_0 :C0_3_1 :C0_3_2 :C0_36_0 :C0_37_0 :C0_38_0 :C0_9_0 :C0_9_1 :C0_9_2 :C0_12_0 :C0_12_1 :C0_12_2 :C0_39_0 :C0_40_0 :C0_41_0 :C0_18_0 :C0_18_1 :C0_18_2 :C0_21_0 :C0_21_1 :C0_21_2 :C0_42_0 :C0_43_0 :C0_44_0 :C0_27_0 :C0_27_1 :C0_27_2 :C0_30_0 :C0_30_1 :C0_30_2 :C0_45_0 :C0_46_0 :C0_47_0" shape="890.40,313.60 909.60,313.60 910.04,311.38 910.60,310.60 911.38,310.04 912.38,309.71 913.60,309.60 913.60,290.40 911.38,289.96 910.60,289.40 910.04,288.62 909.71,287.62 909.60,286.40 890.40,286.40 889.96,288.62 889.40,289.40 888.62,289.96 887.62,290.29 886.40,290.40 886.40,309.60 888.62,310.04 889.40,310.60 889.96,311.38 890.29,312.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="C1" type="traffic_light_right_on_red" x="900.00" y="600.00" incLanes="C2C1_0 C2C1_1 C2C1_2 D1C1_0 D1C1_1 D1C1_2 C0C1_0 C0C1_1 C0C1_2 B1C1_0 B1C1_1 B1C1_2" intLanes=":C1_0_0 :C1_0_1 :C1_0_2 :C1_3_0 :C1_3_1 :C1_3_2 :C1_36_0 :C1_37_0 :C1_38_0 :C1_9_0 :C1_9_1 :C1_9_2 :C1_12_0 :C1_12_1 :C1_12_2 :C1_39_0 :C1_40_0 :C1_41_0 :C1_18_0 :C1_18_1 :C1_18_2 :C1_21_0 :C1_21_1 :C1_21_2 :C1_42_0 :C1_43_0 :C1_44_0 :C1_27_0 :C1_27_1 :C1_27_2 :C1_30_0 :C1_30_1 :C1_30_2 :C1_45_0 :C1_46_0 :C1_47_0" shape="890.40,613.60 909.60,613.60 910.04,611.38 910.60,610.60 911.38,610.04 912.38,609.71 913.60,609.60 913.60,590.40 911.38,589.96 910.60,589.40 910.04,588.62 909.71,587.62 909.60,586.40 890.40,586.40 889.96,588.62 889.40,589.40 888.62,589.96 887.62,590.29 886.40,590.40 886.40,609.60 888.62,610.04 889.40,610.60 889.96,611.38 890.29,612.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light_right_on_red" x="900.00" y="900.00" incLanes="C3C2_0 C3C2_1 C3C2_2 D2C2_0 D2C2_1 D2C2_2 C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2" intLanes=":C2_0_0 :C2_0_1 :C2_0_2 :C2_3_0 :C2_3_1 :C2_3_2 :C2_36_0 :C2_37_0 :C2_38_0 :C2_9_0 :C2_9_1 :C2_9_2 :C2_12_0 :C2_12_1 :C2_12_2 :C2_39_0 :C2_40_0 :C2_41_0 :C2_18_0 :C2_18_1 :C2_18_2 :C2_21_0 :C2_21_1 :C2_21_2 :C2_42_0 :C2_43_0 :C2_44_0 :C2_27_0 :C2_27_1 :C2_27_2 :C2_30_0 :C2_30_1 :C2_30_2 :C2_45_0 :C2_46_0 :C2_47_0" shape="890.40,913.60 909.60,913.60 910.04,911.38 910.60,910.60 911.38,910.04 912.38,909.71 913.60,909.60 913.60,890.40 911.38,889.96 910.60,889.40 910.04,888.62 909.71,887.62 909.60,886.40 890.40,886.40 889.96,888.62 889.40,889.40 888.62,889.96 887.62,890.29 886.40,890.40 886.40,909.60 888.62,910.04 889.40,910.60 889.96,911.38 890.29,912.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light_right_on_red" x="900.00" y="1200.00" incLanes="top2C3_0 top2C3_1 top2C3_2 D3C3_0 D3C3_1 D3C3_2 C2C3_0 C2C3_1 C2C3_2 B3C3_0 B3C3_1 B3C3_2" intLanes=":C3_0_0 :C3_0_1 :C3_0_2 :C3_3_0 :C3_3_1 :C3_3_2 :C3_36_0 :C3_37_0 :C3_38_0 :C3_9_0 :C3_9_1 :C3_9_2 :C3_12_0 :C3_12_1 :C3_12_2 :C3_39_0 :C3_40_0 :C3_41_0 :C3_18_0 :C3_18_1 :C3_18_2 :C3_21_0 :C3_21_1 :C3_21_2 :C3_42_0 :C3_43_0 :C3_44_0 :C3_27_0 :C3_27_1 :C3_27_2 :C3_30_0 :C3_30_1 :C3_30_2 :C3_45_0 :C3_46_0 :C3_47_0" shape="890.40,1213.60 909.60,1213.60 910.04,1211.38 910.60,1210.60 911.38,1210.04 912.38,1209.71 913.60,1209.60 913.60,1190.40 911.38,1189.96 910.60,1189.40 910.04,1188.62 909.71,1187.62 909.60,1186.40 890.40,1186.40 889.96,1188.62 889.40,1189.40 888.62,1189.96 887.62,1190.29 886.40,1190.40 886.40,1209.60 888.62,1210.04 889.40,1210.60 889.96,1211.38 890.29,1212.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="D0" type="traffic_light_right_on_red" x="1200.00" y="300.00" incLanes="D1D0_0 D1D0_1 D1D0_2 right0D0_0 right0D0_1 right0D0_2 bottom3D0_0 bottom3D0_1 bottom3D0_2 C0D0_0 C0D0_1 C0D0_2" intLanes=":D0_0_0 :D0_0_1 :D0_0_2 :D0_3_0 :D0_3_1 :D0_3_2 :D0_36_0 :D0_37_0 :D0_38_0 :D0_9_0 :D0_9_1 :D0_9_2 :D0_12_0 :D0_12_1 :D0_12_2 :D0_39_0 :D0_40_0 :D0_41_0 :D0_18_0 :D0_18_1 :D0_18_2 :D0_21_0 :D0_21_1 :D0_21_2 :D0_42_0 :D0_43_0 :D0_44_0 :D0_27_0 :D0_27_1 :D0_27_2 :D0_30_0 :D0_30_1 :D0_30_2 :D0_45_0 :D0_46_0 :D0_47_0" shape="1190.40,313.60 1209.60,313.60 1210.04,311.38 1210.60,310.60 1211.38,310.04 1212.38,309.71 1213.60,309.60 1213.60,290.40 1211.38,289.96 1210.60,289.40 1210.04,288.62 1209.71,287.62 1209.60,286.40 1190.40,286.40 1189.96,288.62 1189.40,289.40 1188.62,289.96 1187.62,290.29 1186.40,290.40 1186.40,309.60 1188.62,310.04 1189.40,310.60 1189.96,311.38 1190.29,312.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light_right_on_red" x="1200.00" y="600.00" incLanes="D2D1_0 D2D1_1 D2D1_2 right1D1_0 right1D1_1 right1D1_2 D0D1_0 D0D1_1 D0D1_2 C1D1_0 C1D1_1 C1D1_2" intLanes=":D1_0_0 :D1_0_1 :D1_0_2 :D1_3_0 :D1_3_1 :D1_3_2 :D1_36_0 :D1_37_0 :D1_38_0 :D1_9_0 :D1_9_1 :D1_9_2 :D1_12_0 :D1_12_1 :D1_12_2 :D1_39_0 :D1_40_0 :D1_41_0 :D1_18_0 :D1_18_1 :D1_18_2 :D1_21_0 :D1_21_1 :D1_21_2 :D1_42_0 :D1_43_0 :D1_44_0 :D1_27_0 :D1_27_1 :D1_27_2 :D1_30_0 :D1_30_1 :D1_30_2 :D1_45_0 :D1_46_0 :D1_47_0" shape="1190.40,613.60 1209.60,613.60 1210.04,611.38 1210.60,610.60 1211.38,610.04 1212.38,609.71 1213.60,609.60 1213.60,590.40 1211.38,589.96 1210.60,589.40 1210.04,588.62 1209.71,587.62 1209.60,586.40 1190.40,586.40 1189.96,588.62 1189.40,589.40 1188.62,589.96 1187.62,590.29 1186.40,590.40 1186.40,609.60 1188.62,610.04 1189.40,610.60 1189.96,611.38 1190.29,612.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="D2" type="traffic_light_right_on_red" x="1200.00" y="900.00" incLanes="D3D2_0 D3D2_1 D3D2_2 right2D2_0 right2D2_1 right2D2_2 D1D2_0 D1D2_1 D1D2_2 C2D2_0 C2D2_1 C2D2_2" intLanes=":D2_0_0 :D2_0_1 :D2_0_2 :D2_3_0 :D2_3_1 :D2_3_2 :D2_36_0 :D2_37_0 :D2_38_0 :D2_9_0 :D2_9_1 :D2_9_2 :D2_12_0 :D2_12_1 :D2_12_2 :D2_39_0 :D2_40_0 :D2_41_0 :D2_18_0 :D2_18_1 :D2_18_2 :D2_21_0 :D2_21_1 :D2_21_2 :D2_42_0 :D2_43_0 :D2_44_0 :D2_27_0 :D2_27_1 :D2_27_2 :D2_30_0 :D2_30_1 :D2_30_2 :D2_45_0 :D2_46_0 :D2_47_0" shape="1190.40,913.60 1209.60,913.60 1210.04,911.38 1210.60,910.60 1211.38,910.04 1212.38,909.71 1213.60,909.60 1213.60,890.40 1211.38,889.96 1210.60,889.40 1210.04,888.62 1209.71,887.62 1209.60,886.40 1190.40,886.40 1189.96,888.62 1189.40,889.40 1188.62,889.96 1187.62,890.29 1186.40,890.40 1186.40,909.60 1188.62,910.04 1189.40,910.60 1189.96,911.38 1190.29,912.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="D3" type="traffic_light_right_on_red" x="1200.00" y="1200.00" incLanes="top3D3_0 top3D3_1 top3D3_2 right3D3_0 right3D3_1 right3D3_2 D2D3_0 D2D3_1 D2D3_2 C3D3_0 C3D3_1 C3D3_2" intLanes=":D3_0_0 :D3_0_1 :D3_0_2 :D3_3_0 :D3_3_1 :D3_3_2 :D3_36_0 :D3_37_0 :D3_38_0 :D3_9_0 :D3_9_1 :D3_9_2 :D3_12_0 :D3_12_1 :D3_12_2 :D3_39_0 :D3_40_0 :D3_41_0 :D3_18_0 :D3_18_1 :D3_18_2 :D3_21_0 :D3_21_1 :D3_21_2 :D3_42_0 :D3_43_0 :D3_44_0 :D3_27_0 :D3_27_1 :D3_27_2 :D3_30_0 :D3_30_1 :D3_30_2 :D3_45_0 :D3_46_0 :D3_47_0" shape="1190.40,1213.60 1209.60,1213.60 1210.04,1211.38 1210.60,1210.60 1211.38,1210.04 1212.38,1209.71 1213.60,1209.60 1213.60,1190.40 1211.38,1189.96 1210.60,1189.40 1210.04,1188.62 1209.71,1187.62 1209.60,1186.40 1190.40,1186.40 1189.96,1188.62 1189.40,1189.40 1188.62,1189.96 1187.62,1190.29 1186.40,1190.40 1186.40,1209.60 1188.62,1210.04 1189.40,1210.60 1189.96,1211.38 1190.29,1212.38">
        <request index="0"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="1"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="2"  response="000000000000000000000111000000000000" foes="000000000111000000000111000000000000" cont="0"/>
        <request index="3"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="4"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="5"  response="111000000000000000111000000000000000" foes="111111111111000000111111000000000000" cont="0"/>
        <request index="6"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="7"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="8"  response="111000000000111111111000000000000000" foes="111111000000111111111111000000000000" cont="1"/>
        <request index="9"  response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="10" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="11" response="000000000000111000000000000000000000" foes="111000000000111000000000000000000000" cont="0"/>
        <request index="12" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="13" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="14" response="000000000111111000000000000111111111" foes="111000000111111000000000000111111111" cont="0"/>
        <request index="15" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="16" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="17" response="000111111111111000000000000111111000" foes="000111111111111000000000000111111000" cont="1"/>
        <request index="18" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="19" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="20" response="000111000000000000000000000000000000" foes="000111000000000000000000000111000000" cont="0"/>
        <request index="21" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="22" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="23" response="111000000000000000111000000000000000" foes="111111000000000000111111111111000000" cont="0"/>
        <request index="24" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="25" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="26" response="111000000000000000111000000000111111" foes="111111000000000000111111000000111111" cont="1"/>
        <request index="27" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="28" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="29" response="000000000000000000000000000000111000" foes="000000000000000000111000000000111000" cont="0"/>
        <request index="30" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="31" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="32" response="000000000111111111000000000111111000" foes="000000000111111111111000000111111000" cont="0"/>
        <request index="33" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="34" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
        <request index="35" response="000000000111111000000111111111111000" foes="000000000111111000000111111111111000" cont="1"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="300.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1 A0bottom0_2" intLanes="" shape="300.00,0.00 290.40,0.00 300.00,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="600.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1 B0bottom1_2" intLanes="" shape="600.00,0.00 590.40,0.00 600.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="900.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1 C0bottom2_2" intLanes="" shape="900.00,0.00 890.40,0.00 900.00,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="1200.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1 D0bottom3_2" intLanes="" shape="1200.00,0.00 1190.40,0.00 1200.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="300.00" incLanes="A0left0_0 A0left0_1 A0left0_2" intLanes="" shape="0.00,300.00 0.00,309.60 0.00,300.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="600.00" incLanes="A1left1_0 A1left1_1 A1left1_2" intLanes="" shape="0.00,600.00 0.00,609.60 0.00,600.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="900.00" incLanes="A2left2_0 A2left2_1 A2left2_2" intLanes="" shape="0.00,900.00 0.00,909.60 0.00,900.00" fringe="outer"/>
    <junction id="left3" type="dead_end" x="0.00" y="1200.00" incLanes="A3left3_0 A3left3_1 A3left3_2" intLanes="" shape="0.00,1200.00 0.00,1209.60 0.00,1200.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="1500.00" y="300.00" incLanes="D0right0_0 D0right0_1 D0right0_2" intLanes="" shape="1500.00,300.00 1500.00,290.40 1500.00,300.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="1500.00" y="600.00" incLanes="D1right1_0 D1right1_1 D1right1_2" intLanes="" shape="1500.00,600.00 1500.00,590.40 1500.00,600.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="1500.00" y="900.00" incLanes="D2right2_0 D2right2_1 D2right2_2" intLanes="" shape="1500.00,900.00 1500.00,890.40 1500.00,900.00" fringe="outer"/>
    <junction id="right3" type="dead_end" x="1500.00" y="1200.00" incLanes="D3right3_0 D3right3_1 D3right3_2" intLanes="" shape="1500.00,1200.00 1500.00,1190.40 1500.00,1200.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="300.00" y="1500.00" incLanes="A3top0_0 A3top0_1 A3top0_2" intLanes="" shape="300.00,1500.00 309.60,1500.00 300.00,1500.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="600.00" y="1500.00" incLanes="B3top1_0 B3top1_1 B3top1_2" intLanes="" shape="600.00,1500.00 609.60,1500.00 600.00,1500.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="900.00" y="1500.00" incLanes="C3top2_0 C3top2_1 C3top2_2" intLanes="" shape="900.00,1500.00 909.60,1500.00 900.00,1500.00" fringe="outer"/>
    <junction id="top3" type="dead_end" x="1200.00" y="1500.00" incLanes="D3top3_0 D3top3_1 D3top3_2" intLanes="" shape="1200.00,1500.00 1209.60,1500.00 1200.00,1500.00" fringe="outer"/>

    <junction id=":A0_36_0" type="internal" x="301.99" y="297.90" incLanes=":A0_6_0 bottom0A0_0 bottom0A0_1" intLanes=":A0_12_0 :A0_12_1 :A0_12_2 :A0_15_0 :A0_15_1 :A0_15_2 :A0_18_0 :A0_18_1 :A0_18_2 :A0_21_0 :A0_21_1 :A0_21_2 :A0_30_0 :A0_30_1 :A0_30_2 :A0_33_0 :A0_33_1 :A0_33_2"/>
    <junction id=":A0_37_0" type="internal" x="301.21" y="301.80" incLanes=":A0_6_1 bottom0A0_0 bottom0A0_1" intLanes=":A0_12_0 :A0_12_1 :A0_12_2 :A0_15_0 :A0_15_1 :A0_15_2 :A0_18_0 :A0_18_1 :A0_18_2 :A0_21_0 :A0_21_1 :A0_21_2 :A0_30_0 :A0_30_1 :A0_30_2 :A0_33_0 :A0_33_1 :A0_33_2"/>
    <junction id=":A0_38_0" type="internal" x="300.59" y="304.88" incLanes=":A0_6_2 bottom0A0_0 bottom0A0_1" intLanes=":A0_12_0 :A0_12_1 :A0_12_2 :A0_15_0 :A0_15_1 :A0_15_2 :A0_18_0 :A0_18_1 :A0_18_2 :A0_21_0 :A0_21_1 :A0_21_2 :A0_30_0 :A0_30_1 :A0_30_2 :A0_33_0 :A0_33_1 :A0_33_2"/>
    <junction id=":A0_39_0" type="internal" x="297.90" y="298.01" incLanes=":A0_15_0 left0A0_0 left0A0_1" intLanes=":A0_3_0 :A0_3_1 :A0_3_2 :A0_6_0 :A0_6_1 :A0_6_2 :A0_21_0 :A0_21_1 :A0_21_2 :A0_24_0 :A0_24_1 :A0_24_2 :A0_27_0 :A0_27_1 :A0_27_2 :A0_30_0 :A0_30_1 :A0_30_2"/>
    <junction id=":A0_40_0" type="internal" x="301.80" y="298.79" incLanes=":A0_15_1 left0A0_0 left0A0_1" intLanes=":A0_3_0 :A0_3_1 :A0_3_2 :A0_6_0 :A0_6_1 :A0_6_2 :A0_21_0 :A0_21_1 :A0_21_2 :A0_24_0 :A0_24_1 :A0_24_2 :A0_27_0 :A0_27_1 :A0_27_2 :A0_30_0 :A0_30_1 :A0_30_2"/>
    <junction id=":A0_41_0" type="internal" x="304.88" y="299.41" incLanes=":A0_15_2 left0A0_0 left0A0_1" intLanes=":A0_3_0 :A0_3_1 :A0_3_2 :A0_6_0 :A0_6_1 :A0_6_2 :A0_21_0 :A0_21_1 :A0_21_2 :A0_24_0 :A0_24_1 :A0_24_2 :A0_27_0 :A0_27_1 :A0_27_2 :A0_30_0 :A0_30_1 :A0_30_2"/>
    <junction id=":A0_42_0" type="internal" x="298.01" y="302.10" incLanes=":A0_24_0 A1A0_0 A1A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_0_2 :A0_3_0 :A0_3_1 :A0_3_2 :A0_12_0 :A0_12_1 :A0_12_2 :A0_15_0 :A0_15_1 :A0_15_2 :A0_30_0 :A0_30_1 :A0_30_2 :A0_33_0 :A0_33_1 :A0_33_2"/>
    <junction id=":A0_43_0" type="internal" x="298.79" y="298.20" incLanes=":A0_24_1 A1A0_0 A1A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_0_2 :A0_3_0 :A0_3_1 :A0_3_2 :A0_12_0 :A0_12_1 :A0_12_2 :A0_15_0 :A0_15_1 :A0_15_2 :A0_30_0 :A0_30_1 :A0_30_2 :A0_33_0 :A0_33_1 :A0_33_2"/>
    <junction id=":A0_44_0" type="internal" x="299.41" y="295.12" incLanes=":A0_24_2 A1A0_0 A1A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_0_2 :A0_3_0 :A0_3_1 :A0_3_2 :A0_12_0 :A0_12_1 :A0_12_2 :A0_15_0 :A0_15_1 :A0_15_2 :A0_30_0 :A0_30_1 :A0_30_2 :A0_33_0 :A0_33_1 :A0_33_2"/>
    <junction id=":A0_45_0" type="internal" x="302.10" y="301.99" incLanes=":A0_33_0 B0A0_0 B0A0_1" intLanes=":A0_3_0 :A0_3_1 :A0_3_2 :A0_6_0 :A0_6_1 :A0_6_2 :A0_9_0 :A0_9_1 :A0_9_2 :A0_12_0 :A0_12_1 :A0_12_2 :A0_21_0 :A0_21_1 :A0_21_2 :A0_24_0 :A0_24_1 :A0_24_2"/>
    <junction id=":A0_46_0" type="internal" x="298.20" y="301.21" incLanes=":A0_33_1 B0A0_0 B0A0_1" intLanes=":A0_3_0 :A0_3_1 :A0_3_2 :A0_6_0 :A0_6_1 :A0_6_2 :A0_9_0 :A0_9_1 :A0_9_2 :A0_12_0 :A0_12_1 :A0_12_2 :A0_21_0 :A0_21_1 :A0_21_2 :A0_24_0 :A0_24_1 :A0_24_2"/>
    <junction id=":A0_47_0" type="internal" x="295.12" y="300.59" incLanes=":A0_33_2 B0A0_0 B0A0_1" intLanes=":A0_3_0 :A0_3_1 :A0_3_2 :A0_6_0 :A0_6_1 :A0_6_2 :A0_9_0 :A0_9_1 :A0_9_2 :A0_12_0 :A0_12_1 :A0_12_2 :A0_21_0 :A0_21_1 :A0_21_2 :A0_24_0 :A0_24_1 :A0_24_2"/>
    <junction id=":A1_36_0" type="internal" x="301.99" y="597.90" incLanes=":A1_6_0 A0A1_0 A0A1_1" intLanes=":A1_12_0 :A1_12_1 :A1_12_2 :A1_15_0 :A1_15_1 :A1_15_2 :A1_18_0 :A1_18_1 :A1_18_2 :A1_21_0 :A1_21_1 :A1_21_2 :A1_30_0 :A1_30_1 :A1_30_2 :A1_33_0 :A1_33_1 :A1_33_2"/>
    <junction id=":A1_37_0" type="internal" x="301.21" y="601.80" incLanes=":A1_6_1 A0A1_0 A0A1_1" intLanes=":A1_12_0 :A1_12_1 :A1_12_2 :A1_15_0 :A1_15_1 :A1_15_2 :A1_18_0 :A1_18_1 :A1_18_2 :A1_21_0 :A1_21_1 :A1_21_2 :A1_30_0 :A1_30_1 :A1_30_2 :A1_33_0 :A1_33_1 :A1_33_2"/>
    <junction id=":A1_38_0" type="internal" x="300.59" y="604.88" incLanes=":A1_6_2 A0A1_0 A0A1_1" intLanes=":A1_12_0 :A1_12_1 :A1_12_2 :A1_15_0 :A1_15_1 :A1_15_2 :A1_18_0 :A1_18_1 :A1_18_2 :A1_21_0 :A1_21_1 :A1_21_2 :A1_30_0 :A1_30_1 :A1_30_2 :A1_33_0 :A1_33_1 :A1_33_2"/>
    <junction id=":A1_39_0" type="internal" x="297.90" y="598.01" incLanes=":A1_15_0 left1A1_0 left1A1_1" intLanes=":A1_3_0 :A1_3_1 :A1_3_2 :A1_6_0 :A1_6_1 :A1_6_2 :A1_21_0 :A1_21_1 :A1_21_2 :A1_24_0 :A1_24_1 :A1_24_2 :A1_27_0 :A1_27_1 :A1_27_2 :A1_30_0 :A1_30_1 :A1_30_2"/>
    <junction id=":A1_40_0" type="internal" x="301.80" y="598.79" incLanes=":A1_15_1 left1A1_0 left1A1_1" intLanes=":A1_3_0 :A1_3_1 :A1_3_2 :A1_6_0 :A1_6_1 :A1_6_2 :A1_21_0 :A1_21_1 :A1_21_2 :A1_24_0 :A1_24_1 :A1_24_2 :A1_27_0 :A1_27_1 :A1_27_2 :A1_30_0 :A1_30_1 :A1_30_2"/>
    <junction id=":A1_41_0" type="internal" x="304.88" y="599.41" incLanes=":A1_15_2 left1A1_0 left1A1_1" intLanes=":A1_3_0 :A1_3_1 :A1_3_2 :A1_6_0 :A1_6_1 :A1_6_2 :A1_21_0 :A1_21_1 :A1_21_2 :A1_24_0 :A1_24_1 :A1_24_2 :A1_27_0 :A1_27_1 :A1_27_2 :A1_30_0 :A1_30_1 :A1_30_2"/>
    <junction id=":A1_42_0" type="internal" x="298.01" y="602.10" incLanes=":A1_24_0 A2A1_0 A2A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_0_2 :A1_3_0 :A1_3_1 :A1_3_2 :A1_12_0 :A1_12_1 :A1_12_2 :A1_15_0 :A1_15_1 :A1_15_2 :A1_30_0 :A1_30_1 :A1_30_2 :A1_33_0 :A1_33_1 :A1_33_2"/>
    <junction id=":A1_43_0" type="internal" x="298.79" y="598.20" incLanes=":A1_24_1 A2A1_0 A2A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_0_2 :A1_3_0 :A1_3_1 :A1_3_2 :A1_12_0 :A1_12_1 :A1_12_2 :A1_15_0 :A1_15_1 :A1_15_2 :A1_30_0 :A1_30_1 :A1_30_2 :A1_33_0 :A1_33_1 :A1_33_2"/>
    <junction id=":A1_44_0" type="internal" x="299.41" y="595.12" incLanes=":A1_24_2 A2A1_0 A2A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_0_2 :A1_3_0 :A1_3_1 :A1_3_2 :A1_12_0 :A1_12_1 :A1_12_2 :A1_15_0 :A1_15_1 :A1_15_2 :A1_30_0 :A1_30_1 :A1_30_2 :A1_33_0 :A1_33_1 :A1_33_2"/>
    <junction id=":A1_45_0" type="internal" x="302.10" y="601.99" incLanes=":A1_33_0 B1A1_0 B1A1_1" intLanes=":A1_3_0 :A1_3_1 :A1_3_2 :A1_6_0 :A1_6_1 :A1_6_2 :A1_9_0 :A1_9_1 :A1_9_2 :A1_12_0 :A1_12_1 :A1_12_2 :A1_21_0 :A1_21_1 :A1_21_2 :A1_24_0 :A1_24_1 :A1_24_2"/>
    <junction id=":A1_46_0" type="internal" x="298.20" y="601.21" incLanes=":A1_33_1 B1A1_0 B1A1_1" intLanes=":A1_3_0 :A1_3_1 :A1_3_2 :A1_6_0 :A1_6_1 :A1_6_2 :A1_9_0 :A1_9_1 :A1_9_2 :A1_12_0 :A1_12_1 :A1_12_2 :A1_21_0 :A1_21_1 :A1_21_2 :A1_24_0 :A1_24_1 :A1_24_2"/>
    <junction id=":A1_47_0" type="internal" x="295.12" y="600.59" incLanes=":A1_33_2 B1A1_0 B1A1_1" intLanes=":A1_3_0 :A1_3_1 :A1_3_2 :A1_6_0 :A1_6_1 :A1_6_2 :A1_9_0 :A1_9_1 :A1_9_2 :A1_12_0 :A1_12_1 :A1_12_2 :A1_21_0 :A1_21_1 :A1_21_2 :A1_24_0 :A1_24_1 :A1_24_2"/>
    <junction id=":A2_36_0" type="internal" x="301.99" y="897.90" incLanes=":A2_6_0 A1A2_0 A1A2_1" intLanes=":A2_12_0 :A2_12_1 :A2_12_2 :A2_15_0 :A2_15_1 :A2_15_2 :A2_18_0 :A2_18_1 :A2_18_2 :A2_21_0 :A2_21_1 :A2_21_2 :A2_30_0 :A2_30_1 :A2_30_2 :A2_33_0 :A2_33_1 :A2_33_2"/>
    <junction id=":A2_37_0" type="internal" x="301.21" y="901.80" incLanes=":A2_6_1 A1A2_0 A1A2_1" intLanes=":A2_12_0 :A2_12_1 :A2_12_2 :A2_15_0 :A2_15_1 :A2_15_2 :A2_18_0 :A2_18_1 :A2_18_2 :A2_21_0 :A2_21_1 :A2_21_2 :A2_30_0 :A2_30_1 :A2_30_2 :A2_33_0 :A2_33_1 :A2_33_2"/>
    <junction id=":A2_38_0" type="internal" x="300.59" y="904.88" incLanes=":A2_6_2 A1A2_0 A1A2_1" intLanes=":A2_12_0 :A2_12_1 :A2_12_2 :A2_15_0 :A2_15_1 :A2_15_2 :A2_18_0 :A2_18_1 :A2_18_2 :A2_21_0 :A2_21_1 :A2_21_2 :A2_30_0 :A2_30_1 :A2_30_2 :A2_33_0 :A2_33_1 :A2_33_2"/>
    <junction id=":A2_39_0" type="internal" x="297.90" y="898.01" incLanes=":A2_15_0 left2A2_0 left2A2_1" intLanes=":A2_3_0 :A2_3_1 :A2_3_2 :A2_6_0 :A2_6_1 :A2_6_2 :A2_21_0 :A2_21_1 :A2_21_2 :A2_24_0 :A2_24_1 :A2_24_2 :A2_27_0 :A2_27_1 :A2_27_2 :A2_30_0 :A2_30_1 :A2_30_2"/>
    <junction id=":A2_40_0" type="internal" x="301.80" y="898.79" incLanes=":A2_15_1 left2A2_0 left2A2_1" intLanes=":A2_3_0 :A2_3_1 :A2_3_2 :A2_6_0 :A2_6_1 :A2_6_2 :A2_21_0 :A2_21_1 :A2_21_2 :A2_24_0 :A2_24_1 :A2_24_2 :A2_27_0 :A2_27_1 :A2_27_2 :A2_30_0 :A2_30_1 :A2_30_2"/>
    <junction id=":A2_41_0" type="internal" x="304.88" y="899.41" incLanes=":A2_15_2 left2A2_0 left2A2_1" intLanes=":A2_3_0 :A2_3_1 :A2_3_2 :A2_6_0 :A2_6_1 :A2_6_2 :A2_21_0 :A2_21_1 :A2_21_2 :A2_24_0 :A2_24_1 :A2_24_2 :A2_27_0 :A2_27_1 :A2_27_2 :A2_30_0 :A2_30_1 :A2_30_2"/>
    <junction id=":A2_42_0" type="internal" x="298.01" y="902.10" incLanes=":A2_24_0 A3A2_0 A3A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_0_2 :A2_3_0 :A2_3_1 :A2_3_2 :A2_12_0 :A2_12_1 :A2_12_2 :A2_15_0 :A2_15_1 :A2_15_2 :A2_30_0 :A2_30_1 :A2_30_2 :A2_33_0 :A2_33_1 :A2_33_2"/>
    <junction id=":A2_43_0" type="internal" x="298.79" y="898.20" incLanes=":A2_24_1 A3A2_0 A3A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_0_2 :A2_3_0 :A2_3_1 :A2_3_2 :A2_12_0 :A2_12_1 :A2_12_2 :A2_15_0 :A2_15_1 :A2_15_2 :A2_30_0 :A2_30_1 :A2_30_2 :A2_33_0 :A2_33_1 :A2_33_2"/>
    <junction id=":A2_44_0" type="internal" x="299.41" y="895.12" incLanes=":A2_24_2 A3A2_0 A3A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_0_2 :A2_3_0 :A2_3_1 :A2_3_2 :A2_12_0 :A2_12_1 :A2_12_2 :A2_15_0 :A2_15_1 :A2_15_2 :A2_30_0 :A2_30_1 :A2_30_2 :A2_33_0 :A2_33_1 :A2_33_2"/>
    <junction id=":A2_45_0" type="internal" x="302.10" y="901.99" incLanes=":A2_33_0 B2A2_0 B2A2_1" intLanes=":A2_3_0 :A2_3_1 :A2_3_2 :A2_6_0 :A2_6_1 :A2_6_2 :A2_9_0 :A2_9_1 :A2_9_2 :A2_12_0 :A2_12_1 :A2_12_2 :A2_21_0 :A2_21_1 :A2_21_2 :A2_24_0 :A2_24_1 :A2_24_2"/>
    <junction id=":A2_46_0" type="internal" x="298.20" y="901.21" incLanes=":A2_33_1 B2A2_0 B2A2_1" intLanes=":A2_3_0 :A2_3_1 :A2_3_2 :A2_6_0 :A2_6_1 :A2_6_2 :A2_9_0 :A2_9_1 :A2_9_2 :A2_12_0 :A2_12_1 :A2_12_2 :A2_21_0 :A2_21_1 :A2_21_2 :A2_24_0 :A2_24_1 :A2_24_2"/>
    <junction id=":A2_47_0" type="internal" x="295.12" y="900.59" incLanes=":A2_33_2 B2A2_0 B2A2_1" intLanes=":A2_3_0 :A2_3_1 :A2_3_2 :A2_6_0 :A2_6_1 :A2_6_2 :A2_9_0 :A2_9_1 :A2_9_2 :A2_12_0 :A2_12_1 :A2_12_2 :A2_21_0 :A2_21_1 :A2_21_2 :A2_24_0 :A2_24_1 :A2_24_2"/>
    <junction id=":A3_36_0" type="internal" x="301.99" y="1197.90" incLanes=":A3_6_0 A2A3_0 A2A3_1" intLanes=":A3_12_0 :A3_12_1 :A3_12_2 :A3_15_0 :A3_15_1 :A3_15_2 :A3_18_0 :A3_18_1 :A3_18_2 :A3_21_0 :A3_21_1 :A3_21_2 :A3_30_0 :A3_30_1 :A3_30_2 :A3_33_0 :A3_33_1 :A3_33_2"/>
    <junction id=":A3_37_0" type="internal" x="301.21" y="1201.80" incLanes=":A3_6_1 A2A3_0 A2A3_1" intLanes=":A3_12_0 :A3_12_1 :A3_12_2 :A3_15_0 :A3_15_1 :A3_15_2 :A3_18_0 :A3_18_1 :A3_18_2 :A3_21_0 :A3_21_1 :A3_21_2 :A3_30_0 :A3_30_1 :A3_30_2 :A3_33_0 :A3_33_1 :A3_33_2"/>
    <junction id=":A3_38_0" type="internal" x="300.59" y="1204.88" incLanes=":A3_6_2 A2A3_0 A2A3_1" intLanes=":A3_12_0 :A3_12_1 :A3_12_2 :A3_15_0 :A3_15_1 :A3_15_2 :A3_18_0 :A3_18_1 :A3_18_2 :A3_21_0 :A3_21_1 :A3_21_2 :A3_30_0 :A3_30_1 :A3_30_2 :A3_33_0 :A3_33_1 :A3_33_2"/>
    <junction id=":A3_39_0" type="internal" x="297.90" y="1198.01" incLanes=":A3_15_0 left3A3_0 left3A3_1" intLanes=":A3_3_0 :A3_3_1 :A3_3_2 :A3_6_0 :A3_6_1 :A3_6_2 :A3_21_0 :A3_21_1 :A3_21_2 :A3_24_0 :A3_24_1 :A3_24_2 :A3_27_0 :A3_27_1 :A3_27_2 :A3_30_0 :A3_30_1 :A3_30_2"/>
    <junction id=":A3_40_0" type="internal" x="301.80" y="1198.79" incLanes=":A3_15_1 left3A3_0 left3A3_1" intLanes=":A3_3_0 :A3_3_1 :A3_3_2 :A3_6_0 :A3_6_1 :A3_6_2 :A3_21_0 :A3_21_1 :A3_21_2 :A3_24_0 :A3_24_1 :A3_24_2 :A3_27_0 :A3_27_1 :A3_27_2 :A3_30_0 :A3_30_1 :A3_30_2"/>
    <junction id=":A3_41_0" type="internal" x="304.88" y="1199.41" incLanes=":A3_15_2 left3A3_0 left3A3_1" intLanes=":A3_3_0 :A3_3_1 :A3_3_2 :A3_6_0 :A3_6_1 :A3_6_2 :A3_21_0 :A3_21_1 :A3_21_2 :A3_24_0 :A3_24_1 :A3_24_2 :A3_27_0 :A3_27_1 :A3_27_2 :A3_30_0 :A3_30_1 :A3_30_2"/>
    <junction id=":A3_42_0" type="internal" x="298.01" y="1202.10" incLanes=":A3_24_0 top0A3_0 top0A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_0_2 :A3_3_0 :A3_3_1 :A3_3_2 :A3_12_0 :A3_12_1 :A3_12_2 :A3_15_0 :A3_15_1 :A3_15_2 :A3_30_0 :A3_30_1 :A3_30_2 :A3_33_0 :A3_33_1 :A3_33_2"/>
    <junction id=":A3_43_0" type="internal" x="298.79" y="1198.20" incLanes=":A3_24_1 top0A3_0 top0A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_0_2 :A3_3_0 :A3_3_1 :A3_3_2 :A3_12_0 :A3_12_1 :A3_12_2 :A3_15_0 :A3_15_1 :A3_15_2 :A3_30_0 :A3_30_1 :A3_30_2 :A3_33_0 :A3_33_1 :A3_33_2"/>
    <junction id=":A3_44_0" type="internal" x="299.41" y="1195.12" incLanes=":A3_24_2 top0A3_0 top0A3_1" intLanes=":A3_0_0 :A3_0_1 :A3_0_2 :A3_3_0 :A3_3_1 :A3_3_2 :A3_12_0 :A3_12_1 :A3_12_2 :A3_15_0 :A3_15_1 :A3_15_2 :A3_30_0 :A3_30_1 :A3_30_2 :A3_33_0 :A3_33_1 :A3_33_2"/>
    <junction id=":A3_45_0" type="internal" x="302.10" y="1201.99" incLanes=":A3_33_0 B3A3_0 B3A3_1" intLanes=":A3_3_0 :A3_3_1 :A3_3_2 :A3_6_0 :A3_6_1 :A3_6_2 :A3_9_0 :A3_9_1 :A3_9_2 :A3_12_0 :A3_12_1 :A3_12_2 :A3_21_0 :A3_21_1 :A3_21_2 :A3_24_0 :A3_24_1 :A3_24_2"/>
    <junction id=":A3_46_0" type="internal" x="298.20" y="1201.21" incLanes=":A3_33_1 B3A3_0 B3A3_1" intLanes=":A3_3_0 :A3_3_1 :A3_3_2 :A3_6_0 :A3_6_1 :A3_6_2 :A3_9_0 :A3_9_1 :A3_9_2 :A3_12_0 :A3_12_1 :A3_12_2 :A3_21_0 :A3_21_1 :A3_21_2 :A3_24_0 :A3_24_1 :A3_24_2"/>
    <junction id=":A3_47_0" type="internal" x="295.12" y="1200.59" incLanes=":A3_33_2 B3A3_0 B3A3_1" intLanes=":A3_3_0 :A3_3_1 :A3_3_2 :A3_6_0 :A3_6_1 :A3_6_2 :A3_9_0 :A3_9_1 :A3_9_2 :A3_12_0 :A3_12_1 :A3_12_2 :A3_21_0 :A3_21_1 :A3_21_2 :A3_24_0 :A3_24_1 :A3_24_2"/>
    <junction id=":B0_36_0" type="internal" x="601.99" y="297.90" incLanes=":B0_6_0 bottom1B0_0 bottom1B0_1" intLanes=":B0_12_0 :B0_12_1 :B0_12_2 :B0_15_0 :B0_15_1 :B0_15_2 :B0_18_0 :B0_18_1 :B0_18_2 :B0_21_0 :B0_21_1 :B0_21_2 :B0_30_0 :B0_30_1 :B0_30_2 :B0_33_0 :B0_33_1 :B0_33_2"/>
    <junction id=":B0_37_0" type="internal" x="601.21" y="301.80" incLanes=":B0_6_1 bottom1B0_0 bottom1B0_1" intLanes=":B0_12_0 :B0_12_1 :B0_12_2 :B0_15_0 :B0_15_1 :B0_15_2 :B0_18_0 :B0_18_1 :B0_18_2 :B0_21_0 :B0_21_1 :B0_21_2 :B0_30_0 :B0_30_1 :B0_30_2 :B0_33_0 :B0_33_1 :B0_33_2"/>
    <junction id=":B0_38_0" type="internal" x="600.59" y="304.88" incLanes=":B0_6_2 bottom1B0_0 bottom1B0_1" intLanes=":B0_12_0 :B0_12_1 :B0_12_2 :B0_15_0 :B0_15_1 :B0_15_2 :B0_18_0 :B0_18_1 :B0_18_2 :B0_21_0 :B0_21_1 :B0_21_2 :B0_30_0 :B0_30_1 :B0_30_2 :B0_33_0 :B0_33_1 :B0_33_2"/>
    <junction id=":B0_39_0" type="internal" x="597.90" y="298.01" incLanes=":B0_15_0 A0B0_0 A0B0_1" intLanes=":B0_3_0 :B0_3_1 :B0_3_2 :B0_6_0 :B0_6_1 :B0_6_2 :B0_21_0 :B0_21_1 :B0_21_2 :B0_24_0 :B0_24_1 :B0_24_2 :B0_27_0 :B0_27_1 :B0_27_2 :B0_30_0 :B0_30_1 :B0_30_2"/>
    <junction id=":B0_40_0" type="internal" x="601.80" y="298.79" incLanes=":B0_15_1 A0B0_0 A0B0_1" intLanes=":B0_3_0 :B0_3_1 :B0_3_2 :B0_6_0 :B0_6_1 :B0_6_2 :B0_21_0 :B0_21_1 :B0_21_2 :B0_24_0 :B0_24_1 :B0_24_2 :B0_27_0 :B0_27_1 :B0_27_2 :B0_30_0 :B0_30_1 :B0_30_2"/>
    <junction id=":B0_41_0" type="internal" x="604.88" y="299.41" incLanes=":B0_15_2 A0B0_0 A0B0_1" intLanes=":B0_3_0 :B0_3_1 :B0_3_2 :B0_6_0 :B0_6_1 :B0_6_2 :B0_21_0 :B0_21_1 :B0_21_2 :B0_24_0 :B0_24_1 :B0_24_2 :B0_27_0 :B0_27_1 :B0_27_2 :B0_30_0 :B0_30_1 :B0_30_2"/>
    <junction id=":B0_42_0" type="internal" x="598.01" y="302.10" incLanes=":B0_24_0 B1B0_0 B1B0_1" intLanes=":B0_0_0 :B0_0_1 :B0_0_2 :B0_3_0 :B0_3_1 :B0_3_2 :B0_12_0 :B0_12_1 :B0_12_2 :B0_15_0 :B0_15_1 :B0_15_2 :B0_30_0 :B0_30_1 :B0_30_2 :B0_33_0 :B0_33_1 :B0_33_2"/>
    <junction id=":B0_43_0" type="internal" x="598.79" y="298.20" incLanes=":B0_24_1 B1B0_0 B1B0_1" intLanes=":B0_0_0 :B0_0_1 :B0_0_2 :B0_3_0 :B0_3_1 :B0_3_2 :B0_12_0 :B0_12_1 :B0_12_2 :B0_15_0 :B0_15_1 :B0_15_2 :B0_30_0 :B0_30_1 :B0_30_2 :B0_33_0 :B0_33_1 :B0_33_2"/>
    <junction id=":B0_44_0" type="internal" x="599.41" y="295.12" incLanes=":B0_24_2 B1B0_0 B1B0_1" intLanes=":B0_0_0 :B0_0_1 :B0_0_2 :B0_3_0 :B0_3_1 :B0_3_2 :B0_12_0 :B0_12_1 :B0_12_2 :B0_15_0 :B0_15_1 :B0_15_2 :B0_30_0 :B0_30_1 :B0_30_2 :B0_33_0 :B0_33_1 :B0_33_2"/>
    <junction id=":B0_45_0" type="internal" x="602.10" y="301.99" incLanes=":B0_33_0 C0B0_0 C0B0_1" intLanes=":B0_3_0 :B0_3_1 :B0_3_2 :B0_6_0 :B0_6_1 :B0_6_2 :B0_9_0 :B0_9_1 :B0_9_2 :B0_12_0 :B0_12_1 :B0_12_2 :B0_21_0 :B0_21_1 :B0_21_2 :B0_24_0 :B0_24_1 :B0_24_2"/>
    <junction id=":B0_46_0" type="internal" x="598.20" y="301.21" incLanes=":B0_33_1 C0B0_0 C0B0_1" intLanes=":B0_3_0 :B0_3_1 :B0_3_2 :B0_6_0 :B0_6_1 :B0_6_2 :B0_9_0 :B0_9_1 :B0_9_2 :B0_12_0 :B0_12_1 :B0_12_2 :B0_21_0 :B0_21_1 :B0_21_2 :B0_24_0 :B0_24_1 :B0_24_2"/>
    <junction id=":B0_47_0" type="internal" x="595.12" y="300.59" incLanes=":B0_33_2 C0B0_0 C0B0_1" intLanes=":B0_3_0 :B0_3_1 :B0_3_2 :B0_6_0 :B0_6_1 :B0_6_2 :B0_9_0 :B0_9_1 :B0_9_2 :B0_12_0 :B0_12_1 :B0_12_2 :B0_21_0 :B0_21_1 :B0_21_2 :B0_24_0 :B0_24_1 :B0_24_2"/>
    <junction id=":B1_36_0" type="internal" x="601.99" y="597.90" incLanes=":B1_6_0 B0B1_0 B0B1_1" intLanes=":B1_12_0 :B1_12_1 :B1_12_2 :B1_15_0 :B1_15_1 :B1_15_2 :B1_18_0 :B1_18_1 :B1_18_2 :B1_21_0 :B1_21_1 :B1_21_2 :B1_30_0 :B1_30_1 :B1_30_2 :B1_33_0 :B1_33_1 :B1_33_2"/>
    <junction id=":B1_37_0" type="internal" x="601.21" y="601.80" incLanes=":B1_6_1 B0B1_0 B0B1_1" intLanes=":B1_12_0 :B1_12_1 :B1_12_2 :B1_15_0 :B1_15_1 :B1_15_2 :B1_18_0 :B1_18_1 :B1_18_2 :B1_21_0 :B1_21_1 :B1_21_2 :B1_30_0 :B1_30_1 :B1_30_2 :B1_33_0 :B1_33_1 :B1_33_2"/>
    <junction id=":B1_38_0" type="internal" x="600.59" y="604.88" incLanes=":B1_6_2 B0B1_0 B0B1_1" intLanes=":B1_12_0 :B1_12_1 :B1_12_2 :B1_15_0 :B1_15_1 :B1_15_2 :B1_18_0 :B1_18_1 :B1_18_2 :B1_21_0 :B1_21_1 :B1_21_2 :B1_30_0 :B1_30_1 :B1_30_2 :B1_33_0 :B1_33_1 :B1_33_2"/>
    <junction id=":B1_39_0" type="internal" x="597.90" y="598.01" incLanes=":B1_15_0 A1B1_0 A1B1_1" intLanes=":B1_3_0 :B1_3_1 :B1_3_2 :B1_6_0 :B1_6_1 :B1_6_2 :B1_21_0 :B1_21_1 :B1_21_2 :B1_24_0 :B1_24_1 :B1_24_2 :B1_27_0 :B1_27_1 :B1_27_2 :B1_30_0 :B1_30_1 :B1_30_2"/>
    <junction id=":B1_40_0" type="internal" x="601.80" y="598.79" incLanes=":B1_15_1 A1B1_0 A1B1_1" intLanes=":B1_3_0 :B1_3_1 :B1_3_2 :B1_6_0 :B1_6_1 :B1_6_2 :B1_21_0 :B1_21_1 :B1_21_2 :B1_24_0 :B1_24_1 :B1_24_2 :B1_27_0 :B1_27_1 :B1_27_2 :B1_30_0 :B1_30_1 :B1_30_2"/>
    <junction id=":B1_41_0" type="internal" x="604.88" y="599.41" incLanes=":B1_15_2 A1B1_0 A1B1_1" intLanes=":B1_3_0 :B1_3_1 :B1_3_2 :B1_6_0 :B1_6_1 :B1_6_2 :B1_21_0 :B1_21_1 :B1_21_2 :B1_24_0 :B1_24_1 :B1_24_2 :B1_27_0 :B1_27_1 :B1_27_2 :B1_30_0 :B1_30_1 :B1_30_2"/>
    <junction id=":B1_42_0" type="internal" x="598.01" y="602.10" incLanes=":B1_24_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_0_2 :B1_3_0 :B1_3_1 :B1_3_2 :B1_12_0 :B1_12_1 :B1_12_2 :B1_15_0 :B1_15_1 :B1_15_2 :B1_30_0 :B1_30_1 :B1_30_2 :B1_33_0 :B1_33_1 :B1_33_2"/>
    <junction id=":B1_43_0" type="internal" x="598.79" y="598.20" incLanes=":B1_24_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_0_2 :B1_3_0 :B1_3_1 :B1_3_2 :B1_12_0 :B1_12_1 :B1_12_2 :B1_15_0 :B1_15_1 :B1_15_2 :B1_30_0 :B1_30_1 :B1_30_2 :B1_33_0 :B1_33_1 :B1_33_2"/>
    <junction id=":B1_44_0" type="internal" x="599.41" y="595.12" incLanes=":B1_24_2 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_0_2 :B1_3_0 :B1_3_1 :B1_3_2 :B1_12_0 :B1_12_1 :B1_12_2 :B1_15_0 :B1_15_1 :B1_15_2 :B1_30_0 :B1_30_1 :B1_30_2 :B1_33_0 :B1_33_1 :B1_33_2"/>
    <junction id=":B1_45_0" type="internal" x="602.10" y="601.99" incLanes=":B1_33_0 C1B1_0 C1B1_1" intLanes=":B1_3_0 :B1_3_1 :B1_3_2 :B1_6_0 :B1_6_1 :B1_6_2 :B1_9_0 :B1_9_1 :B1_9_2 :B1_12_0 :B1_12_1 :B1_12_2 :B1_21_0 :B1_21_1 :B1_21_2 :B1_24_0 :B1_24_1 :B1_24_2"/>
    <junction id=":B1_46_0" type="internal" x="598.20" y="601.21" incLanes=":B1_33_1 C1B1_0 C1B1_1" intLanes=":B1_3_0 :B1_3_1 :B1_3_2 :B1_6_0 :B1_6_1 :B1_6_2 :B1_9_0 :B1_9_1 :B1_9_2 :B1_12_0 :B1_12_1 :B1_12_2 :B1_21_0 :B1_21_1 :B1_21_2 :B1_24_0 :B1_24_1 :B1_24_2"/>
    <junction id=":B1_47_0" type="internal" x="595.12" y="600.59" incLanes=":B1_33_2 C1B1_0 C1B1_1" intLanes=":B1_3_0 :B1_3_1 :B1_3_2 :B1_6_0 :B1_6_1 :B1_6_2 :B1_9_0 :B1_9_1 :B1_9_2 :B1_12_0 :B1_12_1 :B1_12_2 :B1_21_0 :B1_21_1 :B1_21_2 :B1_24_0 :B1_24_1 :B1_24_2"/>
    <junction id=":B2_36_0" type="internal" x="601.99" y="897.90" incLanes=":B2_6_0 B1B2_0 B1B2_1" intLanes=":B2_12_0 :B2_12_1 :B2_12_2 :B2_15_0 :B2_15_1 :B2_15_2 :B2_18_0 :B2_18_1 :B2_18_2 :B2_21_0 :B2_21_1 :B2_21_2 :B2_30_0 :B2_30_1 :B2_30_2 :B2_33_0 :B2_33_1 :B2_33_2"/>
    <junction id=":B2_37_0" type="internal" x="601.21" y="901.80" incLanes=":B2_6_1 B1B2_0 B1B2_1" intLanes=":B2_12_0 :B2_12_1 :B2_12_2 :B2_15_0 :B2_15_1 :B2_15_2 :B2_18_0 :B2_18_1 :B2_18_2 :B2_21_0 :B2_21_1 :B2_21_2 :B2_30_0 :B2_30_1 :B2_30_2 :B2_33_0 :B2_33_1 :B2_33_2"/>
    <junction id=":B2_38_0" type="internal" x="600.59" y="904.88" incLanes=":B2_6_2 B1B2_0 B1B2_1" intLanes=":B2_12_0 :B2_12_1 :B2_12_2 :B2_15_0 :B2_15_1 :B2_15_2 :B2_18_0 :B2_18_1 :B2_18_2 :B2_21_0 :B2_21_1 :B2_21_2 :B2_30_0 :B2_30_1 :B2_30_2 :B2_33_0 :B2_33_1 :B2_33_2"/>
    <junction id=":B2_39_0" type="internal" x="597.90" y="898.01" incLanes=":B2_15_0 A2B2_0 A2B2_1" intLanes=":B2_3_0 :B2_3_1 :B2_3_2 :B2_6_0 :B2_6_1 :B2_6_2 :B2_21_0 :B2_21_1 :B2_21_2 :B2_24_0 :B2_24_1 :B2_24_2 :B2_27_0 :B2_27_1 :B2_27_2 :B2_30_0 :B2_30_1 :B2_30_2"/>
    <junction id=":B2_40_0" type="internal" x="601.80" y="898.79" incLanes=":B2_15_1 A2B2_0 A2B2_1" intLanes=":B2_3_0 :B2_3_1 :B2_3_2 :B2_6_0 :B2_6_1 :B2_6_2 :B2_21_0 :B2_21_1 :B2_21_2 :B2_24_0 :B2_24_1 :B2_24_2 :B2_27_0 :B2_27_1 :B2_27_2 :B2_30_0 :B2_30_1 :B2_30_2"/>
    <junction id=":B2_41_0" type="internal" x="604.88" y="899.41" incLanes=":B2_15_2 A2B2_0 A2B2_1" intLanes=":B2_3_0 :B2_3_1 :B2_3_2 :B2_6_0 :B2_6_1 :B2_6_2 :B2_21_0 :B2_21_1 :B2_21_2 :B2_24_0 :B2_24_1 :B2_24_2 :B2_27_0 :B2_27_1 :B2_27_2 :B2_30_0 :B2_30_1 :B2_30_2"/>
    <junction id=":B2_42_0" type="internal" x="598.01" y="902.10" incLanes=":B2_24_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_0_2 :B2_3_0 :B2_3_1 :B2_3_2 :B2_12_0 :B2_12_1 :B2_12_2 :B2_15_0 :B2_15_1 :B2_15_2 :B2_30_0 :B2_30_1 :B2_30_2 :B2_33_0 :B2_33_1 :B2_33_2"/>
    <junction id=":B2_43_0" type="internal" x="598.79" y="898.20" incLanes=":B2_24_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_0_2 :B2_3_0 :B2_3_1 :B2_3_2 :B2_12_0 :B2_12_1 :B2_12_2 :B2_15_0 :B2_15_1 :B2_15_2 :B2_30_0 :B2_30_1 :B2_30_2 :B2_33_0 :B2_33_1 :B2_33_2"/>
    <junction id=":B2_44_0" type="internal" x="599.41" y="895.12" incLanes=":B2_24_2 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_0_2 :B2_3_0 :B2_3_1 :B2_3_2 :B2_12_0 :B2_12_1 :B2_12_2 :B2_15_0 :B2_15_1 :B2_15_2 :B2_30_0 :B2_30_1 :B2_30_2 :B2_33_0 :B2_33_1 :B2_33_2"/>
    <junction id=":B2_45_0" type="internal" x="602.10" y="901.99" incLanes=":B2_33_0 C2B2_0 C2B2_1" intLanes=":B2_3_0 :B2_3_1 :B2_3_2 :B2_6_0 :B2_6_1 :B2_6_2 :B2_9_0 :B2_9_1 :B2_9_2 :B2_12_0 :B2_12_1 :B2_12_2 :B2_21_0 :B2_21_1 :B2_21_2 :B2_24_0 :B2_24_1 :B2_24_2"/>
    <junction id=":B2_46_0" type="internal" x="598.20" y="901.21" incLanes=":B2_33_1 C2B2_0 C2B2_1" intLanes=":B2_3_0 :B2_3_1 :B2_3_2 :B2_6_0 :B2_6_1 :B2_6_2 :B2_9_0 :B2_9_1 :B2_9_2 :B2_12_0 :B2_12_1 :B2_12_2 :B2_21_0 :B2_21_1 :B2_21_2 :B2_24_0 :B2_24_1 :B2_24_2"/>
    <junction id=":B2_47_0" type="internal" x="595.12" y="900.59" incLanes=":B2_33_2 C2B2_0 C2B2_1" intLanes=":B2_3_0 :B2_3_1 :B2_3_2 :B2_6_0 :B2_6_1 :B2_6_2 :B2_9_0 :B2_9_1 :B2_9_2 :B2_12_0 :B2_12_1 :B2_12_2 :B2_21_0 :B2_21_1 :B2_21_2 :B2_24_0 :B2_24_1 :B2_24_2"/>
    <junction id=":B3_36_0" type="internal" x="601.99" y="1197.90" incLanes=":B3_6_0 B2B3_0 B2B3_1" intLanes=":B3_12_0 :B3_12_1 :B3_12_2 :B3_15_0 :B3_15_1 :B3_15_2 :B3_18_0 :B3_18_1 :B3_18_2 :B3_21_0 :B3_21_1 :B3_21_2 :B3_30_0 :B3_30_1 :B3_30_2 :B3_33_0 :B3_33_1 :B3_33_2"/>
    <junction id=":B3_37_0" type="internal" x="601.21" y="1201.80" incLanes=":B3_6_1 B2B3_0 B2B3_1" intLanes=":B3_12_0 :B3_12_1 :B3_12_2 :B3_15_0 :B3_15_1 :B3_15_2 :B3_18_0 :B3_18_1 :B3_18_2 :B3_21_0 :B3_21_1 :B3_21_2 :B3_30_0 :B3_30_1 :B3_30_2 :B3_33_0 :B3_33_1 :B3_33_2"/>
    <junction id=":B3_38_0" type="internal" x="600.59" y="1204.88" incLanes=":B3_6_2 B2B3_0 B2B3_1" intLanes=":B3_12_0 :B3_12_1 :B3_12_2 :B3_15_0 :B3_15_1 :B3_15_2 :B3_18_0 :B3_18_1 :B3_18_2 :B3_21_0 :B3_21_1 :B3_21_2 :B3_30_0 :B3_30_1 :B3_30_2 :B3_33_0 :B3_33_1 :B3_33_2"/>
    <junction id=":B3_39_0" type="internal" x="597.90" y="1198.01" incLanes=":B3_15_0 A3B3_0 A3B3_1" intLanes=":B3_3_0 :B3_3_1 :B3_3_2 :B3_6_0 :B3_6_1 :B3_6_2 :B3_21_0 :B3_21_1 :B3_21_2 :B3_24_0 :B3_24_1 :B3_24_2 :B3_27_0 :B3_27_1 :B3_27_2 :B3_30_0 :B3_30_1 :B3_30_2"/>
    <junction id=":B3_40_0" type="internal" x="601.80" y="1198.79" incLanes=":B3_15_1 A3B3_0 A3B3_1" intLanes=":B3_3_0 :B3_3_1 :B3_3_2 :B3_6_0 :B3_6_1 :B3_6_2 :B3_21_0 :B3_21_1 :B3_21_2 :B3_24_0 :B3_24_1 :B3_24_2 :B3_27_0 :B3_27_1 :B3_27_2 :B3_30_0 :B3_30_1 :B3_30_2"/>
    <junction id=":B3_41_0" type="internal" x="604.88" y="1199.41" incLanes=":B3_15_2 A3B3_0 A3B3_1" intLanes=":B3_3_0 :B3_3_1 :B3_3_2 :B3_6_0 :B3_6_1 :B3_6_2 :B3_21_0 :B3_21_1 :B3_21_2 :B3_24_0 :B3_24_1 :B3_24_2 :B3_27_0 :B3_27_1 :B3_27_2 :B3_30_0 :B3_30_1 :B3_30_2"/>
    <junction id=":B3_42_0" type="internal" x="598.01" y="1202.10" incLanes=":B3_24_0 top1B3_0 top1B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_0_2 :B3_3_0 :B3_3_1 :B3_3_2 :B3_12_0 :B3_12_1 :B3_12_2 :B3_15_0 :B3_15_1 :B3_15_2 :B3_30_0 :B3_30_1 :B3_30_2 :B3_33_0 :B3_33_1 :B3_33_2"/>
    <junction id=":B3_43_0" type="internal" x="598.79" y="1198.20" incLanes=":B3_24_1 top1B3_0 top1B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_0_2 :B3_3_0 :B3_3_1 :B3_3_2 :B3_12_0 :B3_12_1 :B3_12_2 :B3_15_0 :B3_15_1 :B3_15_2 :B3_30_0 :B3_30_1 :B3_30_2 :B3_33_0 :B3_33_1 :B3_33_2"/>
    <junction id=":B3_44_0" type="internal" x="599.41" y="1195.12" incLanes=":B3_24_2 top1B3_0 top1B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_0_2 :B3_3_0 :B3_3_1 :B3_3_2 :B3_12_0 :B3_12_1 :B3_12_2 :B3_15_0 :B3_15_1 :B3_15_2 :B3_30_0 :B3_30_1 :B3_30_2 :B3_33_0 :B3_33_1 :B3_33_2"/>
    <junction id=":B3_45_0" type="internal" x="602.10" y="1201.99" incLanes=":B3_33_0 C3B3_0 C3B3_1" intLanes=":B3_3_0 :B3_3_1 :B3_3_2 :B3_6_0 :B3_6_1 :B3_6_2 :B3_9_0 :B3_9_1 :B3_9_2 :B3_12_0 :B3_12_1 :B3_12_2 :B3_21_0 :B3_21_1 :B3_21_2 :B3_24_0 :B3_24_1 :B3_24_2"/>
    <junction id=":B3_46_0" type="internal" x="598.20" y="1201.21" incLanes=":B3_33_1 C3B3_0 C3B3_1" intLanes=":B3_3_0 :B3_3_1 :B3_3_2 :B3_6_0 :B3_6_1 :B3_6_2 :B3_9_0 :B3_9_1 :B3_9_2 :B3_12_0 :B3_12_1 :B3_12_2 :B3_21_0 :B3_21_1 :B3_21_2 :B3_24_0 :B3_24_1 :B3_24_2"/>
    <junction id=":B3_47_0" type="internal" x="595.12" y="1200.59" incLanes=":B3_33_2 C3B3_0 C3B3_1" intLanes=":B3_3_0 :B3_3_1 :B3_3_2 :B3_6_0 :B3_6_1 :B3_6_2 :B3_9_0 :B3_9_1 :B3_9_2 :B3_12_0 :B3_12_1 :B3_12_2 :B3_21_0 :B3_21_1 :B3_21_2 :B3_24_0 :B3_24_1 :B3_24_2"/>
    <junction id=":C0_36_0" type="internal" x="901.99" y="297.90" incLanes=":C0_6_0 bottom2C0_0 bottom2C0_1" intLanes=":C0_12_0 :C0_12_1 :C0_12_2 :C0_15_0 :C0_15_1 :C0_15_2 :C0_18_0 :C0_18_1 :C0_18_2 :C0_21_0 :C0_21_1 :C0_21_2 :C0_30_0 :C0_30_1 :C0_30_2 :C0_33_0 :C0_33_1 :C0_33_2"/>
    <junction id=":C0_37_0" type="internal" x="901.21" y="301.80" incLanes=":C0_6_1 bottom2C0_0 bottom2C0_1" intLanes=":C0_12_0 :C0_12_1 :C0_12_2 :C0_15_0 :C0_15_1 :C0_15_2 :C0_18_0 :C0_18_1 :C0_18_2 :C0_21_0 :C0_21_1 :C0_21_2 :C0_30_0 :C0_30_1 :C0_30_2 :C0_33_0 :C0_33_1 :C0_33_2"/>
    <junction id=":C0_38_0" type="internal" x="900.59" y="304.88" incLanes=":C0_6_2 bottom2C0_0 bottom2C0_1" intLanes=":C0_12_0 :C0_12_1 :C0_12_2 :C0_15_0 :C0_15_1 :C0_15_2 :C0_18_0 :C0_18_1 :C0_18_2 :C0_21_0 :C0_21_1 :C0_21_2 :C0_30_0 :C0_30_1 :C0_30_2 :C0_33_0 :C0_33_1 :C0_33_2"/>
    <junction id=":C0_39_0" type="internal" x="897.90" y="298.01" incLanes=":C0_15_0 B0C0_0 B0C0_1" intLanes=":C0_3_0 :C0_3_1 :C0_3_2 :C0_6_0 :C0_6_1 :C0_6_2 :C0_21_0 :C0_21_1 :C0_21_2 :C0_24_0 :C0_24_1 :C0_24_2 :C0_27_0 :C0_27_1 :C0_27_2 :C0_30_0 :C0_30_1 :C0_30_2"/>
    <junction id=":C0_40_0" type="internal" x="901.80" y="298.79" incLanes=":C0_15_1 B0C0_0 B0C0_1" intLanes=":C0_3_0 :C0_3_1 :C0_3_2 :C0_6_0 :C0_6_1 :C0_6_2 :C0_21_0 :C0_21_1 :C0_21_2 :C0_24_0 :C0_24_1 :C0_24_2 :C0_27_0 :C0_27_1 :C0_27_2 :C0_30_0 :C0_30_1 :C0_30_2"/>
    <junction id=":C0_41_0" type="internal" x="904.88" y="299.41" incLanes=":C0_15_2 B0C0_0 B0C0_1" intLanes=":C0_3_0 :C0_3_1 :C0_3_2 :C0_6_0 :C0_6_1 :C0_6_2 :C0_21_0 :C0_21_1 :C0_21_2 :C0_24_0 :C0_24_1 :C0_24_2 :C0_27_0 :C0_27_1 :C0_27_2 :C0_30_0 :C0_30_1 :C0_30_2"/>
    <junction id=":C0_42_0" type="internal" x="898.01" y="302.10" incLanes=":C0_24_0 C1C0_0 C1C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_0_2 :C0_3_0 :C0_3_1 :C0_3_2 :C0_12_0 :C0_12_1 :C0_12_2 :C0_15_0 :C0_15_1 :C0_15_2 :C0_30_0 :C0_30_1 :C0_30_2 :C0_33_0 :C0_33_1 :C0_33_2"/>
    <junction id=":C0_43_0" type="internal" x="898.79" y="298.20" incLanes=":C0_24_1 C1C0_0 C1C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_0_2 :C0_3_0 :C0_3_1 :C0_3_2 :C0_12_0 :C0_12_1 :C0_12_2 :C0_15_0 :C0_15_1 :C0_15_2 :C0_30_0 :C0_30_1 :C0_30_2 :C0_33_0 :C0_33_1 :C0_33_2"/>
    <junction id=":C0_44_0" type="internal" x="899.41" y="295.12" incLanes=":C0_24_2 C1C0_0 C1C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_0_2 :C0_3_0 :C0_3_1 :C0_3_2 :C0_12_0 :C0_12_1 :C0_12_2 :C0_15_0 :C0_15_1 :C0_15_2 :C0_30_0 :C0_30_1 :C0_30_2 :C0_33_0 :C0_33_1 :C0_33_2"/>
    <junction id=":C0_45_0" type="internal" x="902.10" y="301.99" incLanes=":C0_33_0 D0C0_0 D0C0_1" intLanes=":C0_3_0 :C0_3_1 :C0_3_2 :C0_6_0 :C0_6_1 :C0_6_2 :C0_9_0 :C0_9_1 :C0_9_2 :C0_12_0 :C0_12_1 :C0_12_2 :C0_21_0 :C0_21_1 :C0_21_2 :C0_24_0 :C0_24_1 :C0_24_2"/>
    <junction id=":C0_46_0" type="internal" x="898.20" y="301.21" incLanes=":C0_33_1 D0C0_0 D0C0_1" intLanes=":C0_3_0 :C0_3_1 :C0_3_2 :C0_6_0 :C0_6_1 :C0_6_2 :C0_9_0 :C0_9_1 :C0_9_2 :C0_12_0 :C0_12_1 :C0_12_2 :C0_21_0 :C0_21_1 :C0_21_2 :C0_24_0 :C0_24_1 :C0_24_2"/>
    <junction id=":C0_47_0" type="internal" x="895.12" y="300.59" incLanes=":C0_33_2 D0C0_0 D0C0_1" intLanes=":C0_3_0 :C0_3_1 :C0_3_2 :C0_6_0 :C0_6_1 :C0_6_2 :C0_9_0 :C0_9_1 :C0_9_2 :C0_12_0 :C0_12_1 :C0_12_2 :C0_21_0 :C0_21_1 :C0_21_2 :C0_24_0 :C0_24_1 :C0_24_2"/>
    <junction id=":C1_36_0" type="internal" x="901.99" y="597.90" incLanes=":C1_6_0 C0C1_0 C0C1_1" intLanes=":C1_12_0 :C1_12_1 :C1_12_2 :C1_15_0 :C1_15_1 :C1_15_2 :C1_18_0 :C1_18_1 :C1_18_2 :C1_21_0 :C1_21_1 :C1_21_2 :C1_30_0 :C1_30_1 :C1_30_2 :C1_33_0 :C1_33_1 :C1_33_2"/>
    <junction id=":C1_37_0" type="internal" x="901.21" y="601.80" incLanes=":C1_6_1 C0C1_0 C0C1_1" intLanes=":C1_12_0 :C1_12_1 :C1_12_2 :C1_15_0 :C1_15_1 :C1_15_2 :C1_18_0 :C1_18_1 :C1_18_2 :C1_21_0 :C1_21_1 :C1_21_2 :C1_30_0 :C1_30_1 :C1_30_2 :C1_33_0 :C1_33_1 :C1_33_2"/>
    <junction id=":C1_38_0" type="internal" x="900.59" y="604.88" incLanes=":C1_6_2 C0C1_0 C0C1_1" intLanes=":C1_12_0 :C1_12_1 :C1_12_2 :C1_15_0 :C1_15_1 :C1_15_2 :C1_18_0 :C1_18_1 :C1_18_2 :C1_21_0 :C1_21_1 :C1_21_2 :C1_30_0 :C1_30_1 :C1_30_2 :C1_33_0 :C1_33_1 :C1_33_2"/>
    <junction id=":C1_39_0" type="internal" x="897.90" y="598.01" incLanes=":C1_15_0 B1C1_0 B1C1_1" intLanes=":C1_3_0 :C1_3_1 :C1_3_2 :C1_6_0 :C1_6_1 :C1_6_2 :C1_21_0 :C1_21_1 :C1_21_2 :C1_24_0 :C1_24_1 :C1_24_2 :C1_27_0 :C1_27_1 :C1_27_2 :C1_30_0 :C1_30_1 :C1_30_2"/>
    <junction id=":C1_40_0" type="internal" x="901.80" y="598.79" incLanes=":C1_15_1 B1C1_0 B1C1_1" intLanes=":C1_3_0 :C1_3_1 :C1_3_2 :C1_6_0 :C1_6_1 :C1_6_2 :C1_21_0 :C1_21_1 :C1_21_2 :C1_24_0 :C1_24_1 :C1_24_2 :C1_27_0 :C1_27_1 :C1_27_2 :C1_30_0 :C1_30_1 :C1_30_2"/>
    <junction id=":C1_41_0" type="internal" x="904.88" y="599.41" incLanes=":C1_15_2 B1C1_0 B1C1_1" intLanes=":C1_3_0 :C1_3_1 :C1_3_2 :C1_6_0 :C1_6_1 :C1_6_2 :C1_21_0 :C1_21_1 :C1_21_2 :C1_24_0 :C1_24_1 :C1_24_2 :C1_27_0 :C1_27_1 :C1_27_2 :C1_30_0 :C1_30_1 :C1_30_2"/>
    <junction id=":C1_42_0" type="internal" x="898.01" y="602.10" incLanes=":C1_24_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_0_1 :C1_0_2 :C1_3_0 :C1_3_1 :C1_3_2 :C1_12_0 :C1_12_1 :C1_12_2 :C1_15_0 :C1_15_1 :C1_15_2 :C1_30_0 :C1_30_1 :C1_30_2 :C1_33_0 :C1_33_1 :C1_33_2"/>
    <junction id=":C1_43_0" type="internal" x="898.79" y="598.20" incLanes=":C1_24_1 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_0_1 :C1_0_2 :C1_3_0 :C1_3_1 :C1_3_2 :C1_12_0 :C1_12_1 :C1_12_2 :C1_15_0 :C1_15_1 :C1_15_2 :C1_30_0 :C1_30_1 :C1_30_2 :C1_33_0 :C1_33_1 :C1_33_2"/>
    <junction id=":C1_44_0" type="internal" x="899.41" y="595.12" incLanes=":C1_24_2 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_0_1 :C1_0_2 :C1_3_0 :C1_3_1 :C1_3_2 :C1_12_0 :C1_12_1 :C1_12_2 :C1_15_0 :C1_15_1 :C1_15_2 :C1_30_0 :C1_30_1 :C1_30_2 :C1_33_0 :C1_33_1 :C1_33_2"/>
    <junction id=":C1_45_0" type="internal" x="902.10" y="601.99" incLanes=":C1_33_0 D1C1_0 D1C1_1" intLanes=":C1_3_0 :C1_3_1 :C1_3_2 :C1_6_0 :C1_6_1 :C1_6_2 :C1_9_0 :C1_9_1 :C1_9_2 :C1_12_0 :C1_12_1 :C1_12_2 :C1_21_0 :C1_21_1 :C1_21_2 :C1_24_0 :C1_24_1 :C1_24_2"/>
    <junction id=":C1_46_0" type="internal" x="898.20" y="601.21" incLanes=":C1_33_1 D1C1_0 D1C1_1" intLanes=":C1_3_0 :C1_3_1 :C1_3_2 :C1_6_0 :C1_6_1 :C1_6_2 :C1_9_0 :C1_9_1 :C1_9_2 :C1_12_0 :C1_12_1 :C1_12_2 :C1_21_0 :C1_21_1 :C1_21_2 :C1_24_0 :C1_24_1 :C1_24_2"/>
    <junction id=":C1_47_0" type="internal" x="895.12" y="600.59" incLanes=":C1_33_2 D1C1_0 D1C1_1" intLanes=":C1_3_0 :C1_3_1 :C1_3_2 :C1_6_0 :C1_6_1 :C1_6_2 :C1_9_0 :C1_9_1 :C1_9_2 :C1_12_0 :C1_12_1 :C1_12_2 :C1_21_0 :C1_21_1 :C1_21_2 :C1_24_0 :C1_24_1 :C1_24_2"/>
    <junction id=":C2_36_0" type="internal" x="901.99" y="897.90" incLanes=":C2_6_0 C1C2_0 C1C2_1" intLanes=":C2_12_0 :C2_12_1 :C2_12_2 :C2_15_0 :C2_15_1 :C2_15_2 :C2_18_0 :C2_18_1 :C2_18_2 :C2_21_0 :C2_21_1 :C2_21_2 :C2_30_0 :C2_30_1 :C2_30_2 :C2_33_0 :C2_33_1 :C2_33_2"/>
    <junction id=":C2_37_0" type="internal" x="901.21" y="901.80" incLanes=":C2_6_1 C1C2_0 C1C2_1" intLanes=":C2_12_0 :C2_12_1 :C2_12_2 :C2_15_0 :C2_15_1 :C2_15_2 :C2_18_0 :C2_18_1 :C2_18_2 :C2_21_0 :C2_21_1 :C2_21_2 :C2_30_0 :C2_30_1 :C2_30_2 :C2_33_0 :C2_33_1 :C2_33_2"/>
    <junction id=":C2_38_0" type="internal" x="900.59" y="904.88" incLanes=":C2_6_2 C1C2_0 C1C2_1" intLanes=":C2_12_0 :C2_12_1 :C2_12_2 :C2_15_0 :C2_15_1 :C2_15_2 :C2_18_0 :C2_18_1 :C2_18_2 :C2_21_0 :C2_21_1 :C2_21_2 :C2_30_0 :C2_30_1 :C2_30_2 :C2_33_0 :C2_33_1 :C2_33_2"/>
    <junction id=":C2_39_0" type="internal" x="897.90" y="898.01" incLanes=":C2_15_0 B2C2_0 B2C2_1" intLanes=":C2_3_0 :C2_3_1 :C2_3_2 :C2_6_0 :C2_6_1 :C2_6_2 :C2_21_0 :C2_21_1 :C2_21_2 :C2_24_0 :C2_24_1 :C2_24_2 :C2_27_0 :C2_27_1 :C2_27_2 :C2_30_0 :C2_30_1 :C2_30_2"/>
    <junction id=":C2_40_0" type="internal" x="901.80" y="898.79" incLanes=":C2_15_1 B2C2_0 B2C2_1" intLanes=":C2_3_0 :C2_3_1 :C2_3_2 :C2_6_0 :C2_6_1 :C2_6_2 :C2_21_0 :C2_21_1 :C2_21_2 :C2_24_0 :C2_24_1 :C2_24_2 :C2_27_0 :C2_27_1 :C2_27_2 :C2_30_0 :C2_30_1 :C2_30_2"/>
    <junction id=":C2_41_0" type="internal" x="904.88" y="899.41" incLanes=":C2_15_2 B2C2_0 B2C2_1" intLanes=":C2_3_0 :C2_3_1 :C2_3_2 :C2_6_0 :C2_6_1 :C2_6_2 :C2_21_0 :C2_21_1 :C2_21_2 :C2_24_0 :C2_24_1 :C2_24_2 :C2_27_0 :C2_27_1 :C2_27_2 :C2_30_0 :C2_30_1 :C2_30_2"/>
    <junction id=":C2_42_0" type="internal" x="898.01" y="902.10" incLanes=":C2_24_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_0_1 :C2_0_2 :C2_3_0 :C2_3_1 :C2_3_2 :C2_12_0 :C2_12_1 :C2_12_2 :C2_15_0 :C2_15_1 :C2_15_2 :C2_30_0 :C2_30_1 :C2_30_2 :C2_33_0 :C2_33_1 :C2_33_2"/>
    <junction id=":C2_43_0" type="internal" x="898.79" y="898.20" incLanes=":C2_24_1 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_0_1 :C2_0_2 :C2_3_0 :C2_3_1 :C2_3_2 :C2_12_0 :C2_12_1 :C2_12_2 :C2_15_0 :C2_15_1 :C2_15_2 :C2_30_0 :C2_30_1 :C2_30_2 :C2_33_0 :C2_33_1 :C2_33_2"/>
    <junction id=":C2_44_0" type="internal" x="899.41" y="895.12" incLanes=":C2_24_2 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_0_1 :C2_0_2 :C2_3_0 :C2_3_1 :C2_3_2 :C2_12_0 :C2_12_1 :C2_12_2 :C2_15_0 :C2_15_1 :C2_15_2 :C2_30_0 :C2_30_1 :C2_30_2 :C2_33_0 :C2_33_1 :C2_33_2"/>
    <junction id=":C2_45_0" type="internal" x="902.10" y="901.99" incLanes=":C2_33_0 D2C2_0 D2C2_1" intLanes=":C2_3_0 :C2_3_1 :C2_3_2 :C2_6_0 :C2_6_1 :C2_6_2 :C2_9_0 :C2_9_1 :C2_9_2 :C2_12_0 :C2_12_1 :C2_12_2 :C2_21_0 :C2_21_1 :C2_21_2 :C2_24_0 :C2_24_1 :C2_24_2"/>
    <junction id=":C2_46_0" type="internal" x="898.20" y="901.21" incLanes=":C2_33_1 D2C2_0 D2C2_1" intLanes=":C2_3_0 :C2_3_1 :C2_3_2 :C2_6_0 :C2_6_1 :C2_6_2 :C2_9_0 :C2_9_1 :C2_9_2 :C2_12_0 :C2_12_1 :C2_12_2 :C2_21_0 :C2_21_1 :C2_21_2 :C2_24_0 :C2_24_1 :C2_24_2"/>
    <junction id=":C2_47_0" type="internal" x="895.12" y="900.59" incLanes=":C2_33_2 D2C2_0 D2C2_1" intLanes=":C2_3_0 :C2_3_1 :C2_3_2 :C2_6_0 :C2_6_1 :C2_6_2 :C2_9_0 :C2_9_1 :C2_9_2 :C2_12_0 :C2_12_1 :C2_12_2 :C2_21_0 :C2_21_1 :C2_21_2 :C2_24_0 :C2_24_1 :C2_24_2"/>
    <junction id=":C3_36_0" type="internal" x="901.99" y="1197.90" incLanes=":C3_6_0 C2C3_0 C2C3_1" intLanes=":C3_12_0 :C3_12_1 :C3_12_2 :C3_15_0 :C3_15_1 :C3_15_2 :C3_18_0 :C3_18_1 :C3_18_2 :C3_21_0 :C3_21_1 :C3_21_2 :C3_30_0 :C3_30_1 :C3_30_2 :C3_33_0 :C3_33_1 :C3_33_2"/>
    <junction id=":C3_37_0" type="internal" x="901.21" y="1201.80" incLanes=":C3_6_1 C2C3_0 C2C3_1" intLanes=":C3_12_0 :C3_12_1 :C3_12_2 :C3_15_0 :C3_15_1 :C3_15_2 :C3_18_0 :C3_18_1 :C3_18_2 :C3_21_0 :C3_21_1 :C3_21_2 :C3_30_0 :C3_30_1 :C3_30_2 :C3_33_0 :C3_33_1 :C3_33_2"/>
    <junction id=":C3_38_0" type="internal" x="900.59" y="1204.88" incLanes=":C3_6_2 C2C3_0 C2C3_1" intLanes=":C3_12_0 :C3_12_1 :C3_12_2 :C3_15_0 :C3_15_1 :C3_15_2 :C3_18_0 :C3_18_1 :C3_18_2 :C3_21_0 :C3_21_1 :C3_21_2 :C3_30_0 :C3_30_1 :C3_30_2 :C3_33_0 :C3_33_1 :C3_33_2"/>
    <junction id=":C3_39_0" type="internal" x="897.90" y="1198.01" incLanes=":C3_15_0 B3C3_0 B3C3_1" intLanes=":C3_3_0 :C3_3_1 :C3_3_2 :C3_6_0 :C3_6_1 :C3_6_2 :C3_21_0 :C3_21_1 :C3_21_2 :C3_24_0 :C3_24_1 :C3_24_2 :C3_27_0 :C3_27_1 :C3_27_2 :C3_30_0 :C3_30_1 :C3_30_2"/>
    <junction id=":C3_40_0" type="internal" x="901.80" y="1198.79" incLanes=":C3_15_1 B3C3_0 B3C3_1" intLanes=":C3_3_0 :C3_3_1 :C3_3_2 :C3_6_0 :C3_6_1 :C3_6_2 :C3_21_0 :C3_21_1 :C3_21_2 :C3_24_0 :C3_24_1 :C3_24_2 :C3_27_0 :C3_27_1 :C3_27_2 :C3_30_0 :C3_30_1 :C3_30_2"/>
    <junction id=":C3_41_0" type="internal" x="904.88" y="1199.41" incLanes=":C3_15_2 B3C3_0 B3C3_1" intLanes=":C3_3_0 :C3_3_1 :C3_3_2 :C3_6_0 :C3_6_1 :C3_6_2 :C3_21_0 :C3_21_1 :C3_21_2 :C3_24_0 :C3_24_1 :C3_24_2 :C3_27_0 :C3_27_1 :C3_27_2 :C3_30_0 :C3_30_1 :C3_30_2"/>
    <junction id=":C3_42_0" type="internal" x="898.01" y="1202.10" incLanes=":C3_24_0 top2C3_0 top2C3_1" intLanes=":C3_0_0 :C3_0_1 :C3_0_2 :C3_3_0 :C3_3_1 :C3_3_2 :C3_12_0 :C3_12_1 :C3_12_2 :C3_15_0 :C3_15_1 :C3_15_2 :C3_30_0 :C3_30_1 :C3_30_2 :C3_33_0 :C3_33_1 :C3_33_2"/>
    <junction id=":C3_43_0" type="internal" x="898.79" y="1198.20" incLanes=":C3_24_1 top2C3_0 top2C3_1" intLanes=":C3_0_0 :C3_0_1 :C3_0_2 :C3_3_0 :C3_3_1 :C3_3_2 :C3_12_0 :C3_12_1 :C3_12_2 :C3_15_0 :C3_15_1 :C3_15_2 :C3_30_0 :C3_30_1 :C3_30_2 :C3_33_0 :C3_33_1 :C3_33_2"/>
    <junction id=":C3_44_0" type="internal" x="899.41" y="1195.12" incLanes=":C3_24_2 top2C3_0 top2C3_1" intLanes=":C3_0_0 :C3_0_1 :C3_0_2 :C3_3_0 :C3_3_1 :C3_3_2 :C3_12_0 :C3_12_1 :C3_12_2 :C3_15_0 :C3_15_1 :C3_15_2 :C3_30_0 :C3_30_1 :C3_30_2 :C3_33_0 :C3_33_1 :C3_33_2"/>
    <junction id=":C3_45_0" type="internal" x="902.10" y="1201.99" incLanes=":C3_33_0 D3C3_0 D3C3_1" intLanes=":C3_3_0 :C3_3_1 :C3_3_2 :C3_6_0 :C3_6_1 :C3_6_2 :C3_9_0 :C3_9_1 :C3_9_2 :C3_12_0 :C3_12_1 :C3_12_2 :C3_21_0 :C3_21_1 :C3_21_2 :C3_24_0 :C3_24_1 :C3_24_2"/>
    <junction id=":C3_46_0" type="internal" x="898.20" y="1201.21" incLanes=":C3_33_1 D3C3_0 D3C3_1" intLanes=":C3_3_0 :C3_3_1 :C3_3_2 :C3_6_0 :C3_6_1 :C3_6_2 :C3_9_0 :C3_9_1 :C3_9_2 :C3_12_0 :C3_12_1 :C3_12_2 :C3_21_0 :C3_21_1 :C3_21_2 :C3_24_0 :C3_24_1 :C3_24_2"/>
    <junction id=":C3_47_0" type="internal" x="895.12" y="1200.59" incLanes=":C3_33_2 D3C3_0 D3C3_1" intLanes=":C3_3_0 :C3_3_1 :C3_3_2 :C3_6_0 :C3_6_1 :C3_6_2 :C3_9_0 :C3_9_1 :C3_9_2 :C3_12_0 :C3_12_1 :C3_12_2 :C3_21_0 :C3_21_1 :C3_21_2 :C3_24_0 :C3_24_1 :C3_24_2"/>
    <junction id=":D0_36_0" type="internal" x="1201.99" y="297.90" incLanes=":D0_6_0 bottom3D0_0 bottom3D0_1" intLanes=":D0_12_0 :D0_12_1 :D0_12_2 :D0_15_0 :D0_15_1 :D0_15_2 :D0_18_0 :D0_18_1 :D0_18_2 :D0_21_0 :D0_21_1 :D0_21_2 :D0_30_0 :D0_30_1 :D0_30_2 :D0_33_0 :D0_33_1 :D0_33_2"/>
    <junction id=":D0_37_0" type="internal" x="1201.21" y="301.80" incLanes=":D0_6_1 bottom3D0_0 bottom3D0_1" intLanes=":D0_12_0 :D0_12_1 :D0_12_2 :D0_15_0 :D0_15_1 :D0_15_2 :D0_18_0 :D0_18_1 :D0_18_2 :D0_21_0 :D0_21_1 :D0_21_2 :D0_30_0 :D0_30_1 :D0_30_2 :D0_33_0 :D0_33_1 :D0_33_2"/>
    <junction id=":D0_38_0" type="internal" x="1200.59" y="304.88" incLanes=":D0_6_2 bottom3D0_0 bottom3D0_1" intLanes=":D0_12_0 :D0_12_1 :D0_12_2 :D0_15_0 :D0_15_1 :D0_15_2 :D0_18_0 :D0_18_1 :D0_18_2 :D0_21_0 :D0_21_1 :D0_21_2 :D0_30_0 :D0_30_1 :D0_30_2 :D0_33_0 :D0_33_1 :D0_33_2"/>
    <junction id=":D0_39_0" type="internal" x="1197.90" y="298.01" incLanes=":D0_15_0 C0D0_0 C0D0_1" intLanes=":D0_3_0 :D0_3_1 :D0_3_2 :D0_6_0 :D0_6_1 :D0_6_2 :D0_21_0 :D0_21_1 :D0_21_2 :D0_24_0 :D0_24_1 :D0_24_2 :D0_27_0 :D0_27_1 :D0_27_2 :D0_30_0 :D0_30_1 :D0_30_2"/>
    <junction id=":D0_40_0" type="internal" x="1201.80" y="298.79" incLanes=":D0_15_1 C0D0_0 C0D0_1" intLanes=":D0_3_0 :D0_3_1 :D0_3_2 :D0_6_0 :D0_6_1 :D0_6_2 :D0_21_0 :D0_21_1 :D0_21_2 :D0_24_0 :D0_24_1 :D0_24_2 :D0_27_0 :D0_27_1 :D0_27_2 :D0_30_0 :D0_30_1 :D0_30_2"/>
    <junction id=":D0_41_0" type="internal" x="1204.88" y="299.41" incLanes=":D0_15_2 C0D0_0 C0D0_1" intLanes=":D0_3_0 :D0_3_1 :D0_3_2 :D0_6_0 :D0_6_1 :D0_6_2 :D0_21_0 :D0_21_1 :D0_21_2 :D0_24_0 :D0_24_1 :D0_24_2 :D0_27_0 :D0_27_1 :D0_27_2 :D0_30_0 :D0_30_1 :D0_30_2"/>
    <junction id=":D0_42_0" type="internal" x="1198.01" y="302.10" incLanes=":D0_24_0 D1D0_0 D1D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_0_2 :D0_3_0 :D0_3_1 :D0_3_2 :D0_12_0 :D0_12_1 :D0_12_2 :D0_15_0 :D0_15_1 :D0_15_2 :D0_30_0 :D0_30_1 :D0_30_2 :D0_33_0 :D0_33_1 :D0_33_2"/>
    <junction id=":D0_43_0" type="internal" x="1198.79" y="298.20" incLanes=":D0_24_1 D1D0_0 D1D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_0_2 :D0_3_0 :D0_3_1 :D0_3_2 :D0_12_0 :D0_12_1 :D0_12_2 :D0_15_0 :D0_15_1 :D0_15_2 :D0_30_0 :D0_30_1 :D0_30_2 :D0_33_0 :D0_33_1 :D0_33_2"/>
    <junction id=":D0_44_0" type="internal" x="1199.41" y="295.12" incLanes=":D0_24_2 D1D0_0 D1D0_1" intLanes=":D0_0_0 :D0_0_1 :D0_0_2 :D0_3_0 :D0_3_1 :D0_3_2 :D0_12_0 :D0_12_1 :D0_12_2 :D0_15_0 :D0_15_1 :D0_15_2 :D0_30_0 :D0_30_1 :D0_30_2 :D0_33_0 :D0_33_1 :D0_33_2"/>
    <junction id=":D0_45_0" type="internal" x="1202.10" y="301.99" incLanes=":D0_33_0 right0D0_0 right0D0_1" intLanes=":D0_3_0 :D0_3_1 :D0_3_2 :D0_6_0 :D0_6_1 :D0_6_2 :D0_9_0 :D0_9_1 :D0_9_2 :D0_12_0 :D0_12_1 :D0_12_2 :D0_21_0 :D0_21_1 :D0_21_2 :D0_24_0 :D0_24_1 :D0_24_2"/>
    <junction id=":D0_46_0" type="internal" x="1198.20" y="301.21" incLanes=":D0_33_1 right0D0_0 right0D0_1" intLanes=":D0_3_0 :D0_3_1 :D0_3_2 :D0_6_0 :D0_6_1 :D0_6_2 :D0_9_0 :D0_9_1 :D0_9_2 :D0_12_0 :D0_12_1 :D0_12_2 :D0_21_0 :D0_21_1 :D0_21_2 :D0_24_0 :D0_24_1 :D0_24_2"/>
    <junction id=":D0_47_0" type="internal" x="1195.12" y="300.59" incLanes=":D0_33_2 right0D0_0 right0D0_1" intLanes=":D0_3_0 :D0_3_1 :D0_3_2 :D0_6_0 :D0_6_1 :D0_6_2 :D0_9_0 :D0_9_1 :D0_9_2 :D0_12_0 :D0_12_1 :D0_12_2 :D0_21_0 :D0_21_1 :D0_21_2 :D0_24_0 :D0_24_1 :D0_24_2"/>
    <junction id=":D1_36_0" type="internal" x="1201.99" y="597.90" incLanes=":D1_6_0 D0D1_0 D0D1_1" intLanes=":D1_12_0 :D1_12_1 :D1_12_2 :D1_15_0 :D1_15_1 :D1_15_2 :D1_18_0 :D1_18_1 :D1_18_2 :D1_21_0 :D1_21_1 :D1_21_2 :D1_30_0 :D1_30_1 :D1_30_2 :D1_33_0 :D1_33_1 :D1_33_2"/>
    <junction id=":D1_37_0" type="internal" x="1201.21" y="601.80" incLanes=":D1_6_1 D0D1_0 D0D1_1" intLanes=":D1_12_0 :D1_12_1 :D1_12_2 :D1_15_0 :D1_15_1 :D1_15_2 :D1_18_0 :D1_18_1 :D1_18_2 :D1_21_0 :D1_21_1 :D1_21_2 :D1_30_0 :D1_30_1 :D1_30_2 :D1_33_0 :D1_33_1 :D1_33_2"/>
    <junction id=":D1_38_0" type="internal" x="1200.59" y="604.88" incLanes=":D1_6_2 D0D1_0 D0D1_1" intLanes=":D1_12_0 :D1_12_1 :D1_12_2 :D1_15_0 :D1_15_1 :D1_15_2 :D1_18_0 :D1_18_1 :D1_18_2 :D1_21_0 :D1_21_1 :D1_21_2 :D1_30_0 :D1_30_1 :D1_30_2 :D1_33_0 :D1_33_1 :D1_33_2"/>
    <junction id=":D1_39_0" type="internal" x="1197.90" y="598.01" incLanes=":D1_15_0 C1D1_0 C1D1_1" intLanes=":D1_3_0 :D1_3_1 :D1_3_2 :D1_6_0 :D1_6_1 :D1_6_2 :D1_21_0 :D1_21_1 :D1_21_2 :D1_24_0 :D1_24_1 :D1_24_2 :D1_27_0 :D1_27_1 :D1_27_2 :D1_30_0 :D1_30_1 :D1_30_2"/>
    <junction id=":D1_40_0" type="internal" x="1201.80" y="598.79" incLanes=":D1_15_1 C1D1_0 C1D1_1" intLanes=":D1_3_0 :D1_3_1 :D1_3_2 :D1_6_0 :D1_6_1 :D1_6_2 :D1_21_0 :D1_21_1 :D1_21_2 :D1_24_0 :D1_24_1 :D1_24_2 :D1_27_0 :D1_27_1 :D1_27_2 :D1_30_0 :D1_30_1 :D1_30_2"/>
    <junction id=":D1_41_0" type="internal" x="1204.88" y="599.41" incLanes=":D1_15_2 C1D1_0 C1D1_1" intLanes=":D1_3_0 :D1_3_1 :D1_3_2 :D1_6_0 :D1_6_1 :D1_6_2 :D1_21_0 :D1_21_1 :D1_21_2 :D1_24_0 :D1_24_1 :D1_24_2 :D1_27_0 :D1_27_1 :D1_27_2 :D1_30_0 :D1_30_1 :D1_30_2"/>
    <junction id=":D1_42_0" type="internal" x="1198.01" y="602.10" incLanes=":D1_24_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_0_1 :D1_0_2 :D1_3_0 :D1_3_1 :D1_3_2 :D1_12_0 :D1_12_1 :D1_12_2 :D1_15_0 :D1_15_1 :D1_15_2 :D1_30_0 :D1_30_1 :D1_30_2 :D1_33_0 :D1_33_1 :D1_33_2"/>
    <junction id=":D1_43_0" type="internal" x="1198.79" y="598.20" incLanes=":D1_24_1 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_0_1 :D1_0_2 :D1_3_0 :D1_3_1 :D1_3_2 :D1_12_0 :D1_12_1 :D1_12_2 :D1_15_0 :D1_15_1 :D1_15_2 :D1_30_0 :D1_30_1 :D1_30_2 :D1_33_0 :D1_33_1 :D1_33_2"/>
    <junction id=":D1_44_0" type="internal" x="1199.41" y="595.12" incLanes=":D1_24_2 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_0_1 :D1_0_2 :D1_3_0 :D1_3_1 :D1_3_2 :D1_12_0 :D1_12_1 :D1_12_2 :D1_15_0 :D1_15_1 :D1_15_2 :D1_30_0 :D1_30_1 :D1_30_2 :D1_33_0 :D1_33_1 :D1_33_2"/>
    <junction id=":D1_45_0" type="internal" x="1202.10" y="601.99" incLanes=":D1_33_0 right1D1_0 right1D1_1" intLanes=":D1_3_0 :D1_3_1 :D1_3_2 :D1_6_0 :D1_6_1 :D1_6_2 :D1_9_0 :D1_9_1 :D1_9_2 :D1_12_0 :D1_12_1 :D1_12_2 :D1_21_0 :D1_21_1 :D1_21_2 :D1_24_0 :D1_24_1 :D1_24_2"/>
    <junction id=":D1_46_0" type="internal" x="1198.20" y="601.21" incLanes=":D1_33_1 right1D1_0 right1D1_1" intLanes=":D1_3_0 :D1_3_1 :D1_3_2 :D1_6_0 :D1_6_1 :D1_6_2 :D1_9_0 :D1_9_1 :D1_9_2 :D1_12_0 :D1_12_1 :D1_12_2 :D1_21_0 :D1_21_1 :D1_21_2 :D1_24_0 :D1_24_1 :D1_24_2"/>
    <junction id=":D1_47_0" type="internal" x="1195.12" y="600.59" incLanes=":D1_33_2 right1D1_0 right1D1_1" intLanes=":D1_3_0 :D1_3_1 :D1_3_2 :D1_6_0 :D1_6_1 :D1_6_2 :D1_9_0 :D1_9_1 :D1_9_2 :D1_12_0 :D1_12_1 :D1_12_2 :D1_21_0 :D1_21_1 :D1_21_2 :D1_24_0 :D1_24_1 :D1_24_2"/>
    <junction id=":D2_36_0" type="internal" x="1201.99" y="897.90" incLanes=":D2_6_0 D1D2_0 D1D2_1" intLanes=":D2_12_0 :D2_12_1 :D2_12_2 :D2_15_0 :D2_15_1 :D2_15_2 :D2_18_0 :D2_18_1 :D2_18_2 :D2_21_0 :D2_21_1 :D2_21_2 :D2_30_0 :D2_30_1 :D2_30_2 :D2_33_0 :D2_33_1 :D2_33_2"/>
    <junction id=":D2_37_0" type="internal" x="1201.21" y="901.80" incLanes=":D2_6_1 D1D2_0 D1D2_1" intLanes=":D2_12_0 :D2_12_1 :D2_12_2 :D2_15_0 :D2_15_1 :D2_15_2 :D2_18_0 :D2_18_1 :D2_18_2 :D2_21_0 :D2_21_1 :D2_21_2 :D2_30_0 :D2_30_1 :D2_30_2 :D2_33_0 :D2_33_1 :D2_33_2"/>
    <junction id=":D2_38_0" type="internal" x="1200.59" y="904.88" incLanes=":D2_6_2 D1D2_0 D1D2_1" intLanes=":D2_12_0 :D2_12_1 :D2_12_2 :D2_15_0 :D2_15_1 :D2_15_2 :D2_18_0 :D2_18_1 :D2_18_2 :D2_21_0 :D2_21_1 :D2_21_2 :D2_30_0 :D2_30_1 :D2_30_2 :D2_33_0 :D2_33_1 :D2_33_2"/>
    <junction id=":D2_39_0" type="internal" x="1197.90" y="898.01" incLanes=":D2_15_0 C2D2_0 C2D2_1" intLanes=":D2_3_0 :D2_3_1 :D2_3_2 :D2_6_0 :D2_6_1 :D2_6_2 :D2_21_0 :D2_21_1 :D2_21_2 :D2_24_0 :D2_24_1 :D2_24_2 :D2_27_0 :D2_27_1 :D2_27_2 :D2_30_0 :D2_30_1 :D2_30_2"/>
    <junction id=":D2_40_0" type="internal" x="1201.80" y="898.79" incLanes=":D2_15_1 C2D2_0 C2D2_1" intLanes=":D2_3_0 :D2_3_1 :D2_3_2 :D2_6_0 :D2_6_1 :D2_6_2 :D2_21_0 :D2_21_1 :D2_21_2 :D2_24_0 :D2_24_1 :D2_24_2 :D2_27_0 :D2_27_1 :D2_27_2 :D2_30_0 :D2_30_1 :D2_30_2"/>
    <junction id=":D2_41_0" type="internal" x="1204.88" y="899.41" incLanes=":D2_15_2 C2D2_0 C2D2_1" intLanes=":D2_3_0 :D2_3_1 :D2_3_2 :D2_6_0 :D2_6_1 :D2_6_2 :D2_21_0 :D2_21_1 :D2_21_2 :D2_24_0 :D2_24_1 :D2_24_2 :D2_27_0 :D2_27_1 :D2_27_2 :D2_30_0 :D2_30_1 :D2_30_2"/>
    <junction id=":D2_42_0" type="internal" x="1198.01" y="902.10" incLanes=":D2_24_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_0_1 :D2_0_2 :D2_3_0 :D2_3_1 :D2_3_2 :D2_12_0 :D2_12_1 :D2_12_2 :D2_15_0 :D2_15_1 :D2_15_2 :D2_30_0 :D2_30_1 :D2_30_2 :D2_33_0 :D2_33_1 :D2_33_2"/>
    <junction id=":D2_43_0" type="internal" x="1198.79" y="898.20" incLanes=":D2_24_1 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_0_1 :D2_0_2 :D2_3_0 :D2_3_1 :D2_3_2 :D2_12_0 :D2_12_1 :D2_12_2 :D2_15_0 :D2_15_1 :D2_15_2 :D2_30_0 :D2_30_1 :D2_30_2 :D2_33_0 :D2_33_1 :D2_33_2"/>
    <junction id=":D2_44_0" type="internal" x="1199.41" y="895.12" incLanes=":D2_24_2 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_0_1 :D2_0_2 :D2_3_0 :D2_3_1 :D2_3_2 :D2_12_0 :D2_12_1 :D2_12_2 :D2_15_0 :D2_15_1 :D2_15_2 :D2_30_0 :D2_30_1 :D2_30_2 :D2_33_0 :D2_33_1 :D2_33_2"/>
    <junction id=":D2_45_0" type="internal" x="1202.10" y="901.99" incLanes=":D2_33_0 right2D2_0 right2D2_1" intLanes=":D2_3_0 :D2_3_1 :D2_3_2 :D2_6_0 :D2_6_1 :D2_6_2 :D2_9_0 :D2_9_1 :D2_9_2 :D2_12_0 :D2_12_1 :D2_12_2 :D2_21_0 :D2_21_1 :D2_21_2 :D2_24_0 :D2_24_1 :D2_24_2"/>
    <junction id=":D2_46_0" type="internal" x="1198.20" y="901.21" incLanes=":D2_33_1 right2D2_0 right2D2_1" intLanes=":D2_3_0 :D2_3_1 :D2_3_2 :D2_6_0 :D2_6_1 :D2_6_2 :D2_9_0 :D2_9_1 :D2_9_2 :D2_12_0 :D2_12_1 :D2_12_2 :D2_21_0 :D2_21_1 :D2_21_2 :D2_24_0 :D2_24_1 :D2_24_2"/>
    <junction id=":D2_47_0" type="internal" x="1195.12" y="900.59" incLanes=":D2_33_2 right2D2_0 right2D2_1" intLanes=":D2_3_0 :D2_3_1 :D2_3_2 :D2_6_0 :D2_6_1 :D2_6_2 :D2_9_0 :D2_9_1 :D2_9_2 :D2_12_0 :D2_12_1 :D2_12_2 :D2_21_0 :D2_21_1 :D2_21_2 :D2_24_0 :D2_24_1 :D2_24_2"/>
    <junction id=":D3_36_0" type="internal" x="1201.99" y="1197.90" incLanes=":D3_6_0 D2D3_0 D2D3_1" intLanes=":D3_12_0 :D3_12_1 :D3_12_2 :D3_15_0 :D3_15_1 :D3_15_2 :D3_18_0 :D3_18_1 :D3_18_2 :D3_21_0 :D3_21_1 :D3_21_2 :D3_30_0 :D3_30_1 :D3_30_2 :D3_33_0 :D3_33_1 :D3_33_2"/>
    <junction id=":D3_37_0" type="internal" x="1201.21" y="1201.80" incLanes=":D3_6_1 D2D3_0 D2D3_1" intLanes=":D3_12_0 :D3_12_1 :D3_12_2 :D3_15_0 :D3_15_1 :D3_15_2 :D3_18_0 :D3_18_1 :D3_18_2 :D3_21_0 :D3_21_1 :D3_21_2 :D3_30_0 :D3_30_1 :D3_30_2 :D3_33_0 :D3_33_1 :D3_33_2"/>
    <junction id=":D3_38_0" type="internal" x="1200.59" y="1204.88" incLanes=":D3_6_2 D2D3_0 D2D3_1" intLanes=":D3_12_0 :D3_12_1 :D3_12_2 :D3_15_0 :D3_15_1 :D3_15_2 :D3_18_0 :D3_18_1 :D3_18_2 :D3_21_0 :D3_21_1 :D3_21_2 :D3_30_0 :D3_30_1 :D3_30_2 :D3_33_0 :D3_33_1 :D3_33_2"/>
    <junction id=":D3_39_0" type="internal" x="1197.90" y="1198.01" incLanes=":D3_15_0 C3D3_0 C3D3_1" intLanes=":D3_3_0 :D3_3_1 :D3_3_2 :D3_6_0 :D3_6_1 :D3_6_2 :D3_21_0 :D3_21_1 :D3_21_2 :D3_24_0 :D3_24_1 :D3_24_2 :D3_27_0 :D3_27_1 :D3_27_2 :D3_30_0 :D3_30_1 :D3_30_2"/>
    <junction id=":D3_40_0" type="internal" x="1201.80" y="1198.79" incLanes=":D3_15_1 C3D3_0 C3D3_1" intLanes=":D3_3_0 :D3_3_1 :D3_3_2 :D3_6_0 :D3_6_1 :D3_6_2 :D3_21_0 :D3_21_1 :D3_21_2 :D3_24_0 :D3_24_1 :D3_24_2 :D3_27_0 :D3_27_1 :D3_27_2 :D3_30_0 :D3_30_1 :D3_30_2"/>
    <junction id=":D3_41_0" type="internal" x="1204.88" y="1199.41" incLanes=":D3_15_2 C3D3_0 C3D3_1" intLanes=":D3_3_0 :D3_3_1 :D3_3_2 :D3_6_0 :D3_6_1 :D3_6_2 :D3_21_0 :D3_21_1 :D3_21_2 :D3_24_0 :D3_24_1 :D3_24_2 :D3_27_0 :D3_27_1 :D3_27_2 :D3_30_0 :D3_30_1 :D3_30_2"/>
    <junction id=":D3_42_0" type="internal" x="1198.01" y="1202.10" incLanes=":D3_24_0 top3D3_0 top3D3_1" intLanes=":D3_0_0 :D3_0_1 :D3_0_2 :D3_3_0 :D3_3_1 :D3_3_2 :D3_12_0 :D3_12_1 :D3_12_2 :D3_15_0 :D3_15_1 :D3_15_2 :D3_30_0 :D3_30_1 :D3_30_2 :D3_33_0 :D3_33_1 :D3_33_2"/>
    <junction id=":D3_43_0" type="internal" x="1198.79" y="1198.20" incLanes=":D3_24_1 top3D3_0 top3D3_1" intLanes=":D3_0_0 :D3_0_1 :D3_0_2 :D3_3_0 :D3_3_1 :D3_3_2 :D3_12_0 :D3_12_1 :D3_12_2 :D3_15_0 :D3_15_1 :D3_15_2 :D3_30_0 :D3_30_1 :D3_30_2 :D3_33_0 :D3_33_1 :D3_33_2"/>
    <junction id=":D3_44_0" type="internal" x="1199.41" y="1195.12" incLanes=":D3_24_2 top3D3_0 top3D3_1" intLanes=":D3_0_0 :D3_0_1 :D3_0_2 :D3_3_0 :D3_3_1 :D3_3_2 :D3_12_0 :D3_12_1 :D3_12_2 :D3_15_0 :D3_15_1 :D3_15_2 :D3_30_0 :D3_30_1 :D3_30_2 :D3_33_0 :D3_33_1 :D3_33_2"/>
    <junction id=":D3_45_0" type="internal" x="1202.10" y="1201.99" incLanes=":D3_33_0 right3D3_0 right3D3_1" intLanes=":D3_3_0 :D3_3_1 :D3_3_2 :D3_6_0 :D3_6_1 :D3_6_2 :D3_9_0 :D3_9_1 :D3_9_2 :D3_12_0 :D3_12_1 :D3_12_2 :D3_21_0 :D3_21_1 :D3_21_2 :D3_24_0 :D3_24_1 :D3_24_2"/>
    <junction id=":D3_46_0" type="internal" x="1198.20" y="1201.21" incLanes=":D3_33_1 right3D3_0 right3D3_1" intLanes=":D3_3_0 :D3_3_1 :D3_3_2 :D3_6_0 :D3_6_1 :D3_6_2 :D3_9_0 :D3_9_1 :D3_9_2 :D3_12_0 :D3_12_1 :D3_12_2 :D3_21_0 :D3_21_1 :D3_21_2 :D3_24_0 :D3_24_1 :D3_24_2"/>
    <junction id=":D3_47_0" type="internal" x="1195.12" y="1200.59" incLanes=":D3_33_2 right3D3_0 right3D3_1" intLanes=":D3_3_0 :D3_3_1 :D3_3_2 :D3_6_0 :D3_6_1 :D3_6_2 :D3_9_0 :D3_9_1 :D3_9_2 :D3_12_0 :D3_12_1 :D3_12_2 :D3_21_0 :D3_21_1 :D3_21_2 :D3_24_0 :D3_24_1 :D3_24_2"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_18_0" tl="A1" linkIndex="18" dir="r" state="O"/>
    <connection from="A0A1" to="A1B1" fromLane="0" toLane="1" via=":A1_18_1" tl="A1" linkIndex="19" dir="r" state="O"/>
    <connection from="A0A1" to="A1B1" fromLane="0" toLane="2" via=":A1_18_2" tl="A1" linkIndex="20" dir="r" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="0" via=":A1_21_0" tl="A1" linkIndex="21" dir="s" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_21_1" tl="A1" linkIndex="22" dir="s" state="O"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="2" via=":A1_21_2" tl="A1" linkIndex="23" dir="s" state="O"/>
    <connection from="A0A1" to="A1left1" fromLane="2" toLane="0" via=":A1_24_0" tl="A1" linkIndex="24" dir="l" state="o"/>
    <connection from="A0A1" to="A1left1" fromLane="2" toLane="1" via=":A1_24_1" tl="A1" linkIndex="25" dir="l" state="o"/>
    <connection from="A0A1" to="A1left1" fromLane="2" toLane="2" via=":A1_24_2" tl="A1" linkIndex="26" dir="l" state="o"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_27_0" tl="B0" linkIndex="27" dir="r" state="o"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="1" via=":B0_27_1" tl="B0" linkIndex="28" dir="r" state="o"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="2" via=":B0_27_2" tl="B0" linkIndex="29" dir="r" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="0" via=":B0_30_0" tl="B0" linkIndex="30" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_30_1" tl="B0" linkIndex="31" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="2" via=":B0_30_2" tl="B0" linkIndex="32" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="0" via=":B0_33_0" tl="B0" linkIndex="33" dir="l" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="1" via=":B0_33_1" tl="B0" linkIndex="34" dir="l" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="2" via=":B0_33_2" tl="B0" linkIndex="35" dir="l" state="o"/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="1" via=":A0_0_1" tl="A0" linkIndex="1" dir="r" state="O"/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="2" via=":A0_0_2" tl="A0" linkIndex="2" dir="r" state="O"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="0" via=":A0_3_0" tl="A0" linkIndex="3" dir="s" state="O"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_3_1" tl="A0" linkIndex="4" dir="s" state="O"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="2" via=":A0_3_2" tl="A0" linkIndex="5" dir="s" state="O"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="0" via=":A0_6_0" tl="A0" linkIndex="6" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="1" via=":A0_6_1" tl="A0" linkIndex="7" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="2" via=":A0_6_2" tl="A0" linkIndex="8" dir="l" state="o"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_18_0" tl="A2" linkIndex="18" dir="r" state="O"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="1" via=":A2_18_1" tl="A2" linkIndex="19" dir="r" state="O"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="2" via=":A2_18_2" tl="A2" linkIndex="20" dir="r" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="0" via=":A2_21_0" tl="A2" linkIndex="21" dir="s" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_21_1" tl="A2" linkIndex="22" dir="s" state="O"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="2" via=":A2_21_2" tl="A2" linkIndex="23" dir="s" state="O"/>
    <connection from="A1A2" to="A2left2" fromLane="2" toLane="0" via=":A2_24_0" tl="A2" linkIndex="24" dir="l" state="o"/>
    <connection from="A1A2" to="A2left2" fromLane="2" toLane="1" via=":A2_24_1" tl="A2" linkIndex="25" dir="l" state="o"/>
    <connection from="A1A2" to="A2left2" fromLane="2" toLane="2" via=":A2_24_2" tl="A2" linkIndex="26" dir="l" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_27_0" tl="B1" linkIndex="27" dir="r" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="1" via=":B1_27_1" tl="B1" linkIndex="28" dir="r" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="2" via=":B1_27_2" tl="B1" linkIndex="29" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="0" via=":B1_30_0" tl="B1" linkIndex="30" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_30_1" tl="B1" linkIndex="31" dir="s" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="2" via=":B1_30_2" tl="B1" linkIndex="32" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="0" via=":B1_33_0" tl="B1" linkIndex="33" dir="l" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="1" via=":B1_33_1" tl="B1" linkIndex="34" dir="l" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_33_2" tl="B1" linkIndex="35" dir="l" state="o"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="1" via=":A1_0_1" tl="A1" linkIndex="1" dir="r" state="O"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="2" via=":A1_0_2" tl="A1" linkIndex="2" dir="r" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_3_1" tl="A1" linkIndex="4" dir="s" state="O"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="2" via=":A1_3_2" tl="A1" linkIndex="5" dir="s" state="O"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="l" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="1" via=":A1_6_1" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_6_2" tl="A1" linkIndex="8" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_18_0" tl="A3" linkIndex="18" dir="r" state="O"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="1" via=":A3_18_1" tl="A3" linkIndex="19" dir="r" state="O"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="2" via=":A3_18_2" tl="A3" linkIndex="20" dir="r" state="O"/>
    <connection from="A2A3" to="A3top0" fromLane="1" toLane="0" via=":A3_21_0" tl="A3" linkIndex="21" dir="s" state="O"/>
    <connection from="A2A3" to="A3top0" fromLane="1" toLane="1" via=":A3_21_1" tl="A3" linkIndex="22" dir="s" state="O"/>
    <connection from="A2A3" to="A3top0" fromLane="1" toLane="2" via=":A3_21_2" tl="A3" linkIndex="23" dir="s" state="O"/>
    <connection from="A2A3" to="A3left3" fromLane="2" toLane="0" via=":A3_24_0" tl="A3" linkIndex="24" dir="l" state="o"/>
    <connection from="A2A3" to="A3left3" fromLane="2" toLane="1" via=":A3_24_1" tl="A3" linkIndex="25" dir="l" state="o"/>
    <connection from="A2A3" to="A3left3" fromLane="2" toLane="2" via=":A3_24_2" tl="A3" linkIndex="26" dir="l" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_27_0" tl="B2" linkIndex="27" dir="r" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="1" via=":B2_27_1" tl="B2" linkIndex="28" dir="r" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="2" via=":B2_27_2" tl="B2" linkIndex="29" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="0" via=":B2_30_0" tl="B2" linkIndex="30" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_30_1" tl="B2" linkIndex="31" dir="s" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="2" via=":B2_30_2" tl="B2" linkIndex="32" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="2" toLane="0" via=":B2_33_0" tl="B2" linkIndex="33" dir="l" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="2" toLane="1" via=":B2_33_1" tl="B2" linkIndex="34" dir="l" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="2" toLane="2" via=":B2_33_2" tl="B2" linkIndex="35" dir="l" state="o"/>
    <connection from="A3A2" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="O"/>
    <connection from="A3A2" to="A2left2" fromLane="0" toLane="1" via=":A2_0_1" tl="A2" linkIndex="1" dir="r" state="O"/>
    <connection from="A3A2" to="A2left2" fromLane="0" toLane="2" via=":A2_0_2" tl="A2" linkIndex="2" dir="r" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="0" via=":A2_3_0" tl="A2" linkIndex="3" dir="s" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_3_1" tl="A2" linkIndex="4" dir="s" state="O"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="2" via=":A2_3_2" tl="A2" linkIndex="5" dir="s" state="O"/>
    <connection from="A3A2" to="A2B2" fromLane="2" toLane="0" via=":A2_6_0" tl="A2" linkIndex="6" dir="l" state="o"/>
    <connection from="A3A2" to="A2B2" fromLane="2" toLane="1" via=":A2_6_1" tl="A2" linkIndex="7" dir="l" state="o"/>
    <connection from="A3A2" to="A2B2" fromLane="2" toLane="2" via=":A2_6_2" tl="A2" linkIndex="8" dir="l" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_27_0" tl="B3" linkIndex="27" dir="r" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="1" via=":B3_27_1" tl="B3" linkIndex="28" dir="r" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="2" via=":B3_27_2" tl="B3" linkIndex="29" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="0" via=":B3_30_0" tl="B3" linkIndex="30" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_30_1" tl="B3" linkIndex="31" dir="s" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="2" via=":B3_30_2" tl="B3" linkIndex="32" dir="s" state="o"/>
    <connection from="A3B3" to="B3top1" fromLane="2" toLane="0" via=":B3_33_0" tl="B3" linkIndex="33" dir="l" state="o"/>
    <connection from="A3B3" to="B3top1" fromLane="2" toLane="1" via=":B3_33_1" tl="B3" linkIndex="34" dir="l" state="o"/>
    <connection from="A3B3" to="B3top1" fromLane="2" toLane="2" via=":B3_33_2" tl="B3" linkIndex="35" dir="l" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_9_0" tl="A0" linkIndex="9" dir="r" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="1" via=":A0_9_1" tl="A0" linkIndex="10" dir="r" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="2" via=":A0_9_2" tl="A0" linkIndex="11" dir="r" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="0" via=":A0_12_0" tl="A0" linkIndex="12" dir="s" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_12_1" tl="A0" linkIndex="13" dir="s" state="o"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="2" via=":A0_12_2" tl="A0" linkIndex="14" dir="s" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="2" toLane="0" via=":A0_15_0" tl="A0" linkIndex="15" dir="l" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="2" toLane="1" via=":A0_15_1" tl="A0" linkIndex="16" dir="l" state="o"/>
    <connection from="B0A0" to="A0bottom0" fromLane="2" toLane="2" via=":A0_15_2" tl="A0" linkIndex="17" dir="l" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_18_0" tl="B1" linkIndex="18" dir="r" state="O"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="1" via=":B1_18_1" tl="B1" linkIndex="19" dir="r" state="O"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="2" via=":B1_18_2" tl="B1" linkIndex="20" dir="r" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="0" via=":B1_21_0" tl="B1" linkIndex="21" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_21_1" tl="B1" linkIndex="22" dir="s" state="O"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="2" via=":B1_21_2" tl="B1" linkIndex="23" dir="s" state="O"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="0" via=":B1_24_0" tl="B1" linkIndex="24" dir="l" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="1" via=":B1_24_1" tl="B1" linkIndex="25" dir="l" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="2" via=":B1_24_2" tl="B1" linkIndex="26" dir="l" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_27_0" tl="C0" linkIndex="27" dir="r" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="1" via=":C0_27_1" tl="C0" linkIndex="28" dir="r" state="o"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="2" via=":C0_27_2" tl="C0" linkIndex="29" dir="r" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="0" via=":C0_30_0" tl="C0" linkIndex="30" dir="s" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_30_1" tl="C0" linkIndex="31" dir="s" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="2" via=":C0_30_2" tl="C0" linkIndex="32" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="0" via=":C0_33_0" tl="C0" linkIndex="33" dir="l" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="1" via=":C0_33_1" tl="C0" linkIndex="34" dir="l" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="2" via=":C0_33_2" tl="C0" linkIndex="35" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="r" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="r" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="2" via=":A1_9_2" tl="A1" linkIndex="11" dir="r" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="s" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_12_1" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="2" via=":A1_12_2" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="0" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="1" via=":A1_15_1" tl="A1" linkIndex="16" dir="l" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="2" via=":A1_15_2" tl="A1" linkIndex="17" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="1" via=":B0_0_1" tl="B0" linkIndex="1" dir="r" state="O"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="2" via=":B0_0_2" tl="B0" linkIndex="2" dir="r" state="O"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="0" via=":B0_3_0" tl="B0" linkIndex="3" dir="s" state="O"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_3_1" tl="B0" linkIndex="4" dir="s" state="O"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="2" via=":B0_3_2" tl="B0" linkIndex="5" dir="s" state="O"/>
    <connection from="B1B0" to="B0C0" fromLane="2" toLane="0" via=":B0_6_0" tl="B0" linkIndex="6" dir="l" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="2" toLane="1" via=":B0_6_1" tl="B0" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="2" toLane="2" via=":B0_6_2" tl="B0" linkIndex="8" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_18_0" tl="B2" linkIndex="18" dir="r" state="O"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="1" via=":B2_18_1" tl="B2" linkIndex="19" dir="r" state="O"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="2" via=":B2_18_2" tl="B2" linkIndex="20" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="0" via=":B2_21_0" tl="B2" linkIndex="21" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_21_1" tl="B2" linkIndex="22" dir="s" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="2" via=":B2_21_2" tl="B2" linkIndex="23" dir="s" state="O"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="0" via=":B2_24_0" tl="B2" linkIndex="24" dir="l" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="1" via=":B2_24_1" tl="B2" linkIndex="25" dir="l" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="2" via=":B2_24_2" tl="B2" linkIndex="26" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_27_0" tl="C1" linkIndex="27" dir="r" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="1" via=":C1_27_1" tl="C1" linkIndex="28" dir="r" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="2" via=":C1_27_2" tl="C1" linkIndex="29" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="0" via=":C1_30_0" tl="C1" linkIndex="30" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_30_1" tl="C1" linkIndex="31" dir="s" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="2" via=":C1_30_2" tl="C1" linkIndex="32" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="0" via=":C1_33_0" tl="C1" linkIndex="33" dir="l" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="1" via=":C1_33_1" tl="C1" linkIndex="34" dir="l" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_33_2" tl="C1" linkIndex="35" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_9_0" tl="A2" linkIndex="9" dir="r" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="1" via=":A2_9_1" tl="A2" linkIndex="10" dir="r" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="2" via=":A2_9_2" tl="A2" linkIndex="11" dir="r" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="0" via=":A2_12_0" tl="A2" linkIndex="12" dir="s" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_12_1" tl="A2" linkIndex="13" dir="s" state="o"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="2" via=":A2_12_2" tl="A2" linkIndex="14" dir="s" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="0" via=":A2_15_0" tl="A2" linkIndex="15" dir="l" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="1" via=":A2_15_1" tl="A2" linkIndex="16" dir="l" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="2" via=":A2_15_2" tl="A2" linkIndex="17" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="1" via=":B1_0_1" tl="B1" linkIndex="1" dir="r" state="O"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="2" via=":B1_0_2" tl="B1" linkIndex="2" dir="r" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_3_1" tl="B1" linkIndex="4" dir="s" state="O"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="2" via=":B1_3_2" tl="B1" linkIndex="5" dir="s" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="l" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="1" via=":B1_6_1" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_6_2" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_18_0" tl="B3" linkIndex="18" dir="r" state="O"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="1" via=":B3_18_1" tl="B3" linkIndex="19" dir="r" state="O"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="2" via=":B3_18_2" tl="B3" linkIndex="20" dir="r" state="O"/>
    <connection from="B2B3" to="B3top1" fromLane="1" toLane="0" via=":B3_21_0" tl="B3" linkIndex="21" dir="s" state="O"/>
    <connection from="B2B3" to="B3top1" fromLane="1" toLane="1" via=":B3_21_1" tl="B3" linkIndex="22" dir="s" state="O"/>
    <connection from="B2B3" to="B3top1" fromLane="1" toLane="2" via=":B3_21_2" tl="B3" linkIndex="23" dir="s" state="O"/>
    <connection from="B2B3" to="B3A3" fromLane="2" toLane="0" via=":B3_24_0" tl="B3" linkIndex="24" dir="l" state="o"/>
    <connection from="B2B3" to="B3A3" fromLane="2" toLane="1" via=":B3_24_1" tl="B3" linkIndex="25" dir="l" state="o"/>
    <connection from="B2B3" to="B3A3" fromLane="2" toLane="2" via=":B3_24_2" tl="B3" linkIndex="26" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_27_0" tl="C2" linkIndex="27" dir="r" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="1" via=":C2_27_1" tl="C2" linkIndex="28" dir="r" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="2" via=":C2_27_2" tl="C2" linkIndex="29" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="0" via=":C2_30_0" tl="C2" linkIndex="30" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_30_1" tl="C2" linkIndex="31" dir="s" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="2" via=":C2_30_2" tl="C2" linkIndex="32" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="0" via=":C2_33_0" tl="C2" linkIndex="33" dir="l" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="1" via=":C2_33_1" tl="C2" linkIndex="34" dir="l" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="2" toLane="2" via=":C2_33_2" tl="C2" linkIndex="35" dir="l" state="o"/>
    <connection from="B3A3" to="A3top0" fromLane="0" toLane="0" via=":A3_9_0" tl="A3" linkIndex="9" dir="r" state="o"/>
    <connection from="B3A3" to="A3top0" fromLane="0" toLane="1" via=":A3_9_1" tl="A3" linkIndex="10" dir="r" state="o"/>
    <connection from="B3A3" to="A3top0" fromLane="0" toLane="2" via=":A3_9_2" tl="A3" linkIndex="11" dir="r" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="0" via=":A3_12_0" tl="A3" linkIndex="12" dir="s" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="1" via=":A3_12_1" tl="A3" linkIndex="13" dir="s" state="o"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="2" via=":A3_12_2" tl="A3" linkIndex="14" dir="s" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="2" toLane="0" via=":A3_15_0" tl="A3" linkIndex="15" dir="l" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="2" toLane="1" via=":A3_15_1" tl="A3" linkIndex="16" dir="l" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="2" toLane="2" via=":A3_15_2" tl="A3" linkIndex="17" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="1" via=":B2_0_1" tl="B2" linkIndex="1" dir="r" state="O"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="2" via=":B2_0_2" tl="B2" linkIndex="2" dir="r" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="0" via=":B2_3_0" tl="B2" linkIndex="3" dir="s" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_3_1" tl="B2" linkIndex="4" dir="s" state="O"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="2" via=":B2_3_2" tl="B2" linkIndex="5" dir="s" state="O"/>
    <connection from="B3B2" to="B2C2" fromLane="2" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="l" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="2" toLane="1" via=":B2_6_1" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="2" toLane="2" via=":B2_6_2" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_27_0" tl="C3" linkIndex="27" dir="r" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="1" via=":C3_27_1" tl="C3" linkIndex="28" dir="r" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="2" via=":C3_27_2" tl="C3" linkIndex="29" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="0" via=":C3_30_0" tl="C3" linkIndex="30" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_30_1" tl="C3" linkIndex="31" dir="s" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="2" via=":C3_30_2" tl="C3" linkIndex="32" dir="s" state="o"/>
    <connection from="B3C3" to="C3top2" fromLane="2" toLane="0" via=":C3_33_0" tl="C3" linkIndex="33" dir="l" state="o"/>
    <connection from="B3C3" to="C3top2" fromLane="2" toLane="1" via=":C3_33_1" tl="C3" linkIndex="34" dir="l" state="o"/>
    <connection from="B3C3" to="C3top2" fromLane="2" toLane="2" via=":C3_33_2" tl="C3" linkIndex="35" dir="l" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_9_0" tl="B0" linkIndex="9" dir="r" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="1" via=":B0_9_1" tl="B0" linkIndex="10" dir="r" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="2" via=":B0_9_2" tl="B0" linkIndex="11" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="0" via=":B0_12_0" tl="B0" linkIndex="12" dir="s" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_12_1" tl="B0" linkIndex="13" dir="s" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="2" via=":B0_12_2" tl="B0" linkIndex="14" dir="s" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="2" toLane="0" via=":B0_15_0" tl="B0" linkIndex="15" dir="l" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="2" toLane="1" via=":B0_15_1" tl="B0" linkIndex="16" dir="l" state="o"/>
    <connection from="C0B0" to="B0bottom1" fromLane="2" toLane="2" via=":B0_15_2" tl="B0" linkIndex="17" dir="l" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_18_0" tl="C1" linkIndex="18" dir="r" state="O"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="1" via=":C1_18_1" tl="C1" linkIndex="19" dir="r" state="O"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="2" via=":C1_18_2" tl="C1" linkIndex="20" dir="r" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="0" via=":C1_21_0" tl="C1" linkIndex="21" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_21_1" tl="C1" linkIndex="22" dir="s" state="O"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="2" via=":C1_21_2" tl="C1" linkIndex="23" dir="s" state="O"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="0" via=":C1_24_0" tl="C1" linkIndex="24" dir="l" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="1" via=":C1_24_1" tl="C1" linkIndex="25" dir="l" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_24_2" tl="C1" linkIndex="26" dir="l" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_27_0" tl="D0" linkIndex="27" dir="r" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="0" toLane="1" via=":D0_27_1" tl="D0" linkIndex="28" dir="r" state="o"/>
    <connection from="C0D0" to="D0bottom3" fromLane="0" toLane="2" via=":D0_27_2" tl="D0" linkIndex="29" dir="r" state="o"/>
    <connection from="C0D0" to="D0right0" fromLane="1" toLane="0" via=":D0_30_0" tl="D0" linkIndex="30" dir="s" state="o"/>
    <connection from="C0D0" to="D0right0" fromLane="1" toLane="1" via=":D0_30_1" tl="D0" linkIndex="31" dir="s" state="o"/>
    <connection from="C0D0" to="D0right0" fromLane="1" toLane="2" via=":D0_30_2" tl="D0" linkIndex="32" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="2" toLane="0" via=":D0_33_0" tl="D0" linkIndex="33" dir="l" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="2" toLane="1" via=":D0_33_1" tl="D0" linkIndex="34" dir="l" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="2" toLane="2" via=":D0_33_2" tl="D0" linkIndex="35" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="r" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="2" via=":B1_9_2" tl="B1" linkIndex="11" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_12_1" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="2" via=":B1_12_2" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="0" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="1" via=":B1_15_1" tl="B1" linkIndex="16" dir="l" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="2" via=":B1_15_2" tl="B1" linkIndex="17" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="1" via=":C0_0_1" tl="C0" linkIndex="1" dir="r" state="O"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="2" via=":C0_0_2" tl="C0" linkIndex="2" dir="r" state="O"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="0" via=":C0_3_0" tl="C0" linkIndex="3" dir="s" state="O"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_3_1" tl="C0" linkIndex="4" dir="s" state="O"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="2" via=":C0_3_2" tl="C0" linkIndex="5" dir="s" state="O"/>
    <connection from="C1C0" to="C0D0" fromLane="2" toLane="0" via=":C0_6_0" tl="C0" linkIndex="6" dir="l" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="2" toLane="1" via=":C0_6_1" tl="C0" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="2" toLane="2" via=":C0_6_2" tl="C0" linkIndex="8" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_18_0" tl="C2" linkIndex="18" dir="r" state="O"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="1" via=":C2_18_1" tl="C2" linkIndex="19" dir="r" state="O"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="2" via=":C2_18_2" tl="C2" linkIndex="20" dir="r" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="0" via=":C2_21_0" tl="C2" linkIndex="21" dir="s" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_21_1" tl="C2" linkIndex="22" dir="s" state="O"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="2" via=":C2_21_2" tl="C2" linkIndex="23" dir="s" state="O"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="0" via=":C2_24_0" tl="C2" linkIndex="24" dir="l" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="1" via=":C2_24_1" tl="C2" linkIndex="25" dir="l" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_24_2" tl="C2" linkIndex="26" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_27_0" tl="D1" linkIndex="27" dir="r" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="1" via=":D1_27_1" tl="D1" linkIndex="28" dir="r" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="2" via=":D1_27_2" tl="D1" linkIndex="29" dir="r" state="o"/>
    <connection from="C1D1" to="D1right1" fromLane="1" toLane="0" via=":D1_30_0" tl="D1" linkIndex="30" dir="s" state="o"/>
    <connection from="C1D1" to="D1right1" fromLane="1" toLane="1" via=":D1_30_1" tl="D1" linkIndex="31" dir="s" state="o"/>
    <connection from="C1D1" to="D1right1" fromLane="1" toLane="2" via=":D1_30_2" tl="D1" linkIndex="32" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="2" toLane="0" via=":D1_33_0" tl="D1" linkIndex="33" dir="l" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="2" toLane="1" via=":D1_33_1" tl="D1" linkIndex="34" dir="l" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="2" toLane="2" via=":D1_33_2" tl="D1" linkIndex="35" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="1" via=":B2_9_1" tl="B2" linkIndex="10" dir="r" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="2" via=":B2_9_2" tl="B2" linkIndex="11" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="0" via=":B2_12_0" tl="B2" linkIndex="12" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_12_1" tl="B2" linkIndex="13" dir="s" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="2" via=":B2_12_2" tl="B2" linkIndex="14" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="0" via=":B2_15_0" tl="B2" linkIndex="15" dir="l" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="1" via=":B2_15_1" tl="B2" linkIndex="16" dir="l" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_15_2" tl="B2" linkIndex="17" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="1" via=":C1_0_1" tl="C1" linkIndex="1" dir="r" state="O"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="2" via=":C1_0_2" tl="C1" linkIndex="2" dir="r" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="0" via=":C1_3_0" tl="C1" linkIndex="3" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_3_1" tl="C1" linkIndex="4" dir="s" state="O"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="2" via=":C1_3_2" tl="C1" linkIndex="5" dir="s" state="O"/>
    <connection from="C2C1" to="C1D1" fromLane="2" toLane="0" via=":C1_6_0" tl="C1" linkIndex="6" dir="l" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="2" toLane="1" via=":C1_6_1" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="2" toLane="2" via=":C1_6_2" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_18_0" tl="C3" linkIndex="18" dir="r" state="O"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="1" via=":C3_18_1" tl="C3" linkIndex="19" dir="r" state="O"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="2" via=":C3_18_2" tl="C3" linkIndex="20" dir="r" state="O"/>
    <connection from="C2C3" to="C3top2" fromLane="1" toLane="0" via=":C3_21_0" tl="C3" linkIndex="21" dir="s" state="O"/>
    <connection from="C2C3" to="C3top2" fromLane="1" toLane="1" via=":C3_21_1" tl="C3" linkIndex="22" dir="s" state="O"/>
    <connection from="C2C3" to="C3top2" fromLane="1" toLane="2" via=":C3_21_2" tl="C3" linkIndex="23" dir="s" state="O"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="0" via=":C3_24_0" tl="C3" linkIndex="24" dir="l" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="1" via=":C3_24_1" tl="C3" linkIndex="25" dir="l" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="2" toLane="2" via=":C3_24_2" tl="C3" linkIndex="26" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_27_0" tl="D2" linkIndex="27" dir="r" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="1" via=":D2_27_1" tl="D2" linkIndex="28" dir="r" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="2" via=":D2_27_2" tl="D2" linkIndex="29" dir="r" state="o"/>
    <connection from="C2D2" to="D2right2" fromLane="1" toLane="0" via=":D2_30_0" tl="D2" linkIndex="30" dir="s" state="o"/>
    <connection from="C2D2" to="D2right2" fromLane="1" toLane="1" via=":D2_30_1" tl="D2" linkIndex="31" dir="s" state="o"/>
    <connection from="C2D2" to="D2right2" fromLane="1" toLane="2" via=":D2_30_2" tl="D2" linkIndex="32" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="2" toLane="0" via=":D2_33_0" tl="D2" linkIndex="33" dir="l" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="2" toLane="1" via=":D2_33_1" tl="D2" linkIndex="34" dir="l" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="2" toLane="2" via=":D2_33_2" tl="D2" linkIndex="35" dir="l" state="o"/>
    <connection from="C3B3" to="B3top1" fromLane="0" toLane="0" via=":B3_9_0" tl="B3" linkIndex="9" dir="r" state="o"/>
    <connection from="C3B3" to="B3top1" fromLane="0" toLane="1" via=":B3_9_1" tl="B3" linkIndex="10" dir="r" state="o"/>
    <connection from="C3B3" to="B3top1" fromLane="0" toLane="2" via=":B3_9_2" tl="B3" linkIndex="11" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="0" via=":B3_12_0" tl="B3" linkIndex="12" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_12_1" tl="B3" linkIndex="13" dir="s" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="2" via=":B3_12_2" tl="B3" linkIndex="14" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="0" via=":B3_15_0" tl="B3" linkIndex="15" dir="l" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="1" via=":B3_15_1" tl="B3" linkIndex="16" dir="l" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="2" toLane="2" via=":B3_15_2" tl="B3" linkIndex="17" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="1" via=":C2_0_1" tl="C2" linkIndex="1" dir="r" state="O"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="2" via=":C2_0_2" tl="C2" linkIndex="2" dir="r" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="0" via=":C2_3_0" tl="C2" linkIndex="3" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_3_1" tl="C2" linkIndex="4" dir="s" state="O"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="2" via=":C2_3_2" tl="C2" linkIndex="5" dir="s" state="O"/>
    <connection from="C3C2" to="C2D2" fromLane="2" toLane="0" via=":C2_6_0" tl="C2" linkIndex="6" dir="l" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="2" toLane="1" via=":C2_6_1" tl="C2" linkIndex="7" dir="l" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="2" toLane="2" via=":C2_6_2" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_27_0" tl="D3" linkIndex="27" dir="r" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="1" via=":D3_27_1" tl="D3" linkIndex="28" dir="r" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="2" via=":D3_27_2" tl="D3" linkIndex="29" dir="r" state="o"/>
    <connection from="C3D3" to="D3right3" fromLane="1" toLane="0" via=":D3_30_0" tl="D3" linkIndex="30" dir="s" state="o"/>
    <connection from="C3D3" to="D3right3" fromLane="1" toLane="1" via=":D3_30_1" tl="D3" linkIndex="31" dir="s" state="o"/>
    <connection from="C3D3" to="D3right3" fromLane="1" toLane="2" via=":D3_30_2" tl="D3" linkIndex="32" dir="s" state="o"/>
    <connection from="C3D3" to="D3top3" fromLane="2" toLane="0" via=":D3_33_0" tl="D3" linkIndex="33" dir="l" state="o"/>
    <connection from="C3D3" to="D3top3" fromLane="2" toLane="1" via=":D3_33_1" tl="D3" linkIndex="34" dir="l" state="o"/>
    <connection from="C3D3" to="D3top3" fromLane="2" toLane="2" via=":D3_33_2" tl="D3" linkIndex="35" dir="l" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_9_0" tl="C0" linkIndex="9" dir="r" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="1" via=":C0_9_1" tl="C0" linkIndex="10" dir="r" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="2" via=":C0_9_2" tl="C0" linkIndex="11" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="0" via=":C0_12_0" tl="C0" linkIndex="12" dir="s" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_12_1" tl="C0" linkIndex="13" dir="s" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="2" via=":C0_12_2" tl="C0" linkIndex="14" dir="s" state="o"/>
    <connection from="D0C0" to="C0bottom2" fromLane="2" toLane="0" via=":C0_15_0" tl="C0" linkIndex="15" dir="l" state="o"/>
    <connection from="D0C0" to="C0bottom2" fromLane="2" toLane="1" via=":C0_15_1" tl="C0" linkIndex="16" dir="l" state="o"/>
    <connection from="D0C0" to="C0bottom2" fromLane="2" toLane="2" via=":C0_15_2" tl="C0" linkIndex="17" dir="l" state="o"/>
    <connection from="D0D1" to="D1right1" fromLane="0" toLane="0" via=":D1_18_0" tl="D1" linkIndex="18" dir="r" state="O"/>
    <connection from="D0D1" to="D1right1" fromLane="0" toLane="1" via=":D1_18_1" tl="D1" linkIndex="19" dir="r" state="O"/>
    <connection from="D0D1" to="D1right1" fromLane="0" toLane="2" via=":D1_18_2" tl="D1" linkIndex="20" dir="r" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="0" via=":D1_21_0" tl="D1" linkIndex="21" dir="s" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_21_1" tl="D1" linkIndex="22" dir="s" state="O"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="2" via=":D1_21_2" tl="D1" linkIndex="23" dir="s" state="O"/>
    <connection from="D0D1" to="D1C1" fromLane="2" toLane="0" via=":D1_24_0" tl="D1" linkIndex="24" dir="l" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="2" toLane="1" via=":D1_24_1" tl="D1" linkIndex="25" dir="l" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="2" toLane="2" via=":D1_24_2" tl="D1" linkIndex="26" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="r" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="r" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="2" via=":C1_9_2" tl="C1" linkIndex="11" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_12_1" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="2" via=":C1_12_2" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="2" toLane="0" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="2" toLane="1" via=":C1_15_1" tl="C1" linkIndex="16" dir="l" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="2" toLane="2" via=":C1_15_2" tl="C1" linkIndex="17" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="1" via=":D0_0_1" tl="D0" linkIndex="1" dir="r" state="O"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="2" via=":D0_0_2" tl="D0" linkIndex="2" dir="r" state="O"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="0" via=":D0_3_0" tl="D0" linkIndex="3" dir="s" state="O"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_3_1" tl="D0" linkIndex="4" dir="s" state="O"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="2" via=":D0_3_2" tl="D0" linkIndex="5" dir="s" state="O"/>
    <connection from="D1D0" to="D0right0" fromLane="2" toLane="0" via=":D0_6_0" tl="D0" linkIndex="6" dir="l" state="o"/>
    <connection from="D1D0" to="D0right0" fromLane="2" toLane="1" via=":D0_6_1" tl="D0" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D0right0" fromLane="2" toLane="2" via=":D0_6_2" tl="D0" linkIndex="8" dir="l" state="o"/>
    <connection from="D1D2" to="D2right2" fromLane="0" toLane="0" via=":D2_18_0" tl="D2" linkIndex="18" dir="r" state="O"/>
    <connection from="D1D2" to="D2right2" fromLane="0" toLane="1" via=":D2_18_1" tl="D2" linkIndex="19" dir="r" state="O"/>
    <connection from="D1D2" to="D2right2" fromLane="0" toLane="2" via=":D2_18_2" tl="D2" linkIndex="20" dir="r" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="0" via=":D2_21_0" tl="D2" linkIndex="21" dir="s" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_21_1" tl="D2" linkIndex="22" dir="s" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="2" via=":D2_21_2" tl="D2" linkIndex="23" dir="s" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="2" toLane="0" via=":D2_24_0" tl="D2" linkIndex="24" dir="l" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="2" toLane="1" via=":D2_24_1" tl="D2" linkIndex="25" dir="l" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="2" toLane="2" via=":D2_24_2" tl="D2" linkIndex="26" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="1" via=":C2_9_1" tl="C2" linkIndex="10" dir="r" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="2" via=":C2_9_2" tl="C2" linkIndex="11" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="0" via=":C2_12_0" tl="C2" linkIndex="12" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_12_1" tl="C2" linkIndex="13" dir="s" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="2" via=":C2_12_2" tl="C2" linkIndex="14" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="2" toLane="0" via=":C2_15_0" tl="C2" linkIndex="15" dir="l" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="2" toLane="1" via=":C2_15_1" tl="C2" linkIndex="16" dir="l" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="2" toLane="2" via=":C2_15_2" tl="C2" linkIndex="17" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="1" via=":D1_0_1" tl="D1" linkIndex="1" dir="r" state="O"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="2" via=":D1_0_2" tl="D1" linkIndex="2" dir="r" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="0" via=":D1_3_0" tl="D1" linkIndex="3" dir="s" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_3_1" tl="D1" linkIndex="4" dir="s" state="O"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="2" via=":D1_3_2" tl="D1" linkIndex="5" dir="s" state="O"/>
    <connection from="D2D1" to="D1right1" fromLane="2" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="l" state="o"/>
    <connection from="D2D1" to="D1right1" fromLane="2" toLane="1" via=":D1_6_1" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="D2D1" to="D1right1" fromLane="2" toLane="2" via=":D1_6_2" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="D2D3" to="D3right3" fromLane="0" toLane="0" via=":D3_18_0" tl="D3" linkIndex="18" dir="r" state="O"/>
    <connection from="D2D3" to="D3right3" fromLane="0" toLane="1" via=":D3_18_1" tl="D3" linkIndex="19" dir="r" state="O"/>
    <connection from="D2D3" to="D3right3" fromLane="0" toLane="2" via=":D3_18_2" tl="D3" linkIndex="20" dir="r" state="O"/>
    <connection from="D2D3" to="D3top3" fromLane="1" toLane="0" via=":D3_21_0" tl="D3" linkIndex="21" dir="s" state="O"/>
    <connection from="D2D3" to="D3top3" fromLane="1" toLane="1" via=":D3_21_1" tl="D3" linkIndex="22" dir="s" state="O"/>
    <connection from="D2D3" to="D3top3" fromLane="1" toLane="2" via=":D3_21_2" tl="D3" linkIndex="23" dir="s" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="2" toLane="0" via=":D3_24_0" tl="D3" linkIndex="24" dir="l" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="2" toLane="1" via=":D3_24_1" tl="D3" linkIndex="25" dir="l" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="2" toLane="2" via=":D3_24_2" tl="D3" linkIndex="26" dir="l" state="o"/>
    <connection from="D3C3" to="C3top2" fromLane="0" toLane="0" via=":C3_9_0" tl="C3" linkIndex="9" dir="r" state="o"/>
    <connection from="D3C3" to="C3top2" fromLane="0" toLane="1" via=":C3_9_1" tl="C3" linkIndex="10" dir="r" state="o"/>
    <connection from="D3C3" to="C3top2" fromLane="0" toLane="2" via=":C3_9_2" tl="C3" linkIndex="11" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="0" via=":C3_12_0" tl="C3" linkIndex="12" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_12_1" tl="C3" linkIndex="13" dir="s" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="2" via=":C3_12_2" tl="C3" linkIndex="14" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="2" toLane="0" via=":C3_15_0" tl="C3" linkIndex="15" dir="l" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="2" toLane="1" via=":C3_15_1" tl="C3" linkIndex="16" dir="l" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="2" toLane="2" via=":C3_15_2" tl="C3" linkIndex="17" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="O"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="1" via=":D2_0_1" tl="D2" linkIndex="1" dir="r" state="O"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="2" via=":D2_0_2" tl="D2" linkIndex="2" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="0" via=":D2_3_0" tl="D2" linkIndex="3" dir="s" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_3_1" tl="D2" linkIndex="4" dir="s" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="2" via=":D2_3_2" tl="D2" linkIndex="5" dir="s" state="O"/>
    <connection from="D3D2" to="D2right2" fromLane="2" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="l" state="o"/>
    <connection from="D3D2" to="D2right2" fromLane="2" toLane="1" via=":D2_6_1" tl="D2" linkIndex="7" dir="l" state="o"/>
    <connection from="D3D2" to="D2right2" fromLane="2" toLane="2" via=":D2_6_2" tl="D2" linkIndex="8" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_18_0" tl="A0" linkIndex="18" dir="r" state="O"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="1" via=":A0_18_1" tl="A0" linkIndex="19" dir="r" state="O"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="2" via=":A0_18_2" tl="A0" linkIndex="20" dir="r" state="O"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="0" via=":A0_21_0" tl="A0" linkIndex="21" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_21_1" tl="A0" linkIndex="22" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="2" via=":A0_21_2" tl="A0" linkIndex="23" dir="s" state="O"/>
    <connection from="bottom0A0" to="A0left0" fromLane="2" toLane="0" via=":A0_24_0" tl="A0" linkIndex="24" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0left0" fromLane="2" toLane="1" via=":A0_24_1" tl="A0" linkIndex="25" dir="l" state="o"/>
    <connection from="bottom0A0" to="A0left0" fromLane="2" toLane="2" via=":A0_24_2" tl="A0" linkIndex="26" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_18_0" tl="B0" linkIndex="18" dir="r" state="O"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="1" via=":B0_18_1" tl="B0" linkIndex="19" dir="r" state="O"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="2" via=":B0_18_2" tl="B0" linkIndex="20" dir="r" state="O"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="0" via=":B0_21_0" tl="B0" linkIndex="21" dir="s" state="O"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_21_1" tl="B0" linkIndex="22" dir="s" state="O"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="2" via=":B0_21_2" tl="B0" linkIndex="23" dir="s" state="O"/>
    <connection from="bottom1B0" to="B0A0" fromLane="2" toLane="0" via=":B0_24_0" tl="B0" linkIndex="24" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0A0" fromLane="2" toLane="1" via=":B0_24_1" tl="B0" linkIndex="25" dir="l" state="o"/>
    <connection from="bottom1B0" to="B0A0" fromLane="2" toLane="2" via=":B0_24_2" tl="B0" linkIndex="26" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0D0" fromLane="0" toLane="0" via=":C0_18_0" tl="C0" linkIndex="18" dir="r" state="O"/>
    <connection from="bottom2C0" to="C0D0" fromLane="0" toLane="1" via=":C0_18_1" tl="C0" linkIndex="19" dir="r" state="O"/>
    <connection from="bottom2C0" to="C0D0" fromLane="0" toLane="2" via=":C0_18_2" tl="C0" linkIndex="20" dir="r" state="O"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="0" via=":C0_21_0" tl="C0" linkIndex="21" dir="s" state="O"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_21_1" tl="C0" linkIndex="22" dir="s" state="O"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="2" via=":C0_21_2" tl="C0" linkIndex="23" dir="s" state="O"/>
    <connection from="bottom2C0" to="C0B0" fromLane="2" toLane="0" via=":C0_24_0" tl="C0" linkIndex="24" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0B0" fromLane="2" toLane="1" via=":C0_24_1" tl="C0" linkIndex="25" dir="l" state="o"/>
    <connection from="bottom2C0" to="C0B0" fromLane="2" toLane="2" via=":C0_24_2" tl="C0" linkIndex="26" dir="l" state="o"/>
    <connection from="bottom3D0" to="D0right0" fromLane="0" toLane="0" via=":D0_18_0" tl="D0" linkIndex="18" dir="r" state="O"/>
    <connection from="bottom3D0" to="D0right0" fromLane="0" toLane="1" via=":D0_18_1" tl="D0" linkIndex="19" dir="r" state="O"/>
    <connection from="bottom3D0" to="D0right0" fromLane="0" toLane="2" via=":D0_18_2" tl="D0" linkIndex="20" dir="r" state="O"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="0" via=":D0_21_0" tl="D0" linkIndex="21" dir="s" state="O"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="1" via=":D0_21_1" tl="D0" linkIndex="22" dir="s" state="O"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="2" via=":D0_21_2" tl="D0" linkIndex="23" dir="s" state="O"/>
    <connection from="bottom3D0" to="D0C0" fromLane="2" toLane="0" via=":D0_24_0" tl="D0" linkIndex="24" dir="l" state="o"/>
    <connection from="bottom3D0" to="D0C0" fromLane="2" toLane="1" via=":D0_24_1" tl="D0" linkIndex="25" dir="l" state="o"/>
    <connection from="bottom3D0" to="D0C0" fromLane="2" toLane="2" via=":D0_24_2" tl="D0" linkIndex="26" dir="l" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_27_0" tl="A0" linkIndex="27" dir="r" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="1" via=":A0_27_1" tl="A0" linkIndex="28" dir="r" state="o"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="2" via=":A0_27_2" tl="A0" linkIndex="29" dir="r" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="0" via=":A0_30_0" tl="A0" linkIndex="30" dir="s" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_30_1" tl="A0" linkIndex="31" dir="s" state="o"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="2" via=":A0_30_2" tl="A0" linkIndex="32" dir="s" state="o"/>
    <connection from="left0A0" to="A0A1" fromLane="2" toLane="0" via=":A0_33_0" tl="A0" linkIndex="33" dir="l" state="o"/>
    <connection from="left0A0" to="A0A1" fromLane="2" toLane="1" via=":A0_33_1" tl="A0" linkIndex="34" dir="l" state="o"/>
    <connection from="left0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_33_2" tl="A0" linkIndex="35" dir="l" state="o"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_27_0" tl="A1" linkIndex="27" dir="r" state="o"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="1" via=":A1_27_1" tl="A1" linkIndex="28" dir="r" state="o"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="2" via=":A1_27_2" tl="A1" linkIndex="29" dir="r" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="0" via=":A1_30_0" tl="A1" linkIndex="30" dir="s" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_30_1" tl="A1" linkIndex="31" dir="s" state="o"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="2" via=":A1_30_2" tl="A1" linkIndex="32" dir="s" state="o"/>
    <connection from="left1A1" to="A1A2" fromLane="2" toLane="0" via=":A1_33_0" tl="A1" linkIndex="33" dir="l" state="o"/>
    <connection from="left1A1" to="A1A2" fromLane="2" toLane="1" via=":A1_33_1" tl="A1" linkIndex="34" dir="l" state="o"/>
    <connection from="left1A1" to="A1A2" fromLane="2" toLane="2" via=":A1_33_2" tl="A1" linkIndex="35" dir="l" state="o"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_27_0" tl="A2" linkIndex="27" dir="r" state="o"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="1" via=":A2_27_1" tl="A2" linkIndex="28" dir="r" state="o"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="2" via=":A2_27_2" tl="A2" linkIndex="29" dir="r" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="0" via=":A2_30_0" tl="A2" linkIndex="30" dir="s" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_30_1" tl="A2" linkIndex="31" dir="s" state="o"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="2" via=":A2_30_2" tl="A2" linkIndex="32" dir="s" state="o"/>
    <connection from="left2A2" to="A2A3" fromLane="2" toLane="0" via=":A2_33_0" tl="A2" linkIndex="33" dir="l" state="o"/>
    <connection from="left2A2" to="A2A3" fromLane="2" toLane="1" via=":A2_33_1" tl="A2" linkIndex="34" dir="l" state="o"/>
    <connection from="left2A2" to="A2A3" fromLane="2" toLane="2" via=":A2_33_2" tl="A2" linkIndex="35" dir="l" state="o"/>
    <connection from="left3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_27_0" tl="A3" linkIndex="27" dir="r" state="o"/>
    <connection from="left3A3" to="A3A2" fromLane="0" toLane="1" via=":A3_27_1" tl="A3" linkIndex="28" dir="r" state="o"/>
    <connection from="left3A3" to="A3A2" fromLane="0" toLane="2" via=":A3_27_2" tl="A3" linkIndex="29" dir="r" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="0" via=":A3_30_0" tl="A3" linkIndex="30" dir="s" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_30_1" tl="A3" linkIndex="31" dir="s" state="o"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="2" via=":A3_30_2" tl="A3" linkIndex="32" dir="s" state="o"/>
    <connection from="left3A3" to="A3top0" fromLane="2" toLane="0" via=":A3_33_0" tl="A3" linkIndex="33" dir="l" state="o"/>
    <connection from="left3A3" to="A3top0" fromLane="2" toLane="1" via=":A3_33_1" tl="A3" linkIndex="34" dir="l" state="o"/>
    <connection from="left3A3" to="A3top0" fromLane="2" toLane="2" via=":A3_33_2" tl="A3" linkIndex="35" dir="l" state="o"/>
    <connection from="right0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_9_0" tl="D0" linkIndex="9" dir="r" state="o"/>
    <connection from="right0D0" to="D0D1" fromLane="0" toLane="1" via=":D0_9_1" tl="D0" linkIndex="10" dir="r" state="o"/>
    <connection from="right0D0" to="D0D1" fromLane="0" toLane="2" via=":D0_9_2" tl="D0" linkIndex="11" dir="r" state="o"/>
    <connection from="right0D0" to="D0C0" fromLane="1" toLane="0" via=":D0_12_0" tl="D0" linkIndex="12" dir="s" state="o"/>
    <connection from="right0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_12_1" tl="D0" linkIndex="13" dir="s" state="o"/>
    <connection from="right0D0" to="D0C0" fromLane="1" toLane="2" via=":D0_12_2" tl="D0" linkIndex="14" dir="s" state="o"/>
    <connection from="right0D0" to="D0bottom3" fromLane="2" toLane="0" via=":D0_15_0" tl="D0" linkIndex="15" dir="l" state="o"/>
    <connection from="right0D0" to="D0bottom3" fromLane="2" toLane="1" via=":D0_15_1" tl="D0" linkIndex="16" dir="l" state="o"/>
    <connection from="right0D0" to="D0bottom3" fromLane="2" toLane="2" via=":D0_15_2" tl="D0" linkIndex="17" dir="l" state="o"/>
    <connection from="right1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="r" state="o"/>
    <connection from="right1D1" to="D1D2" fromLane="0" toLane="1" via=":D1_9_1" tl="D1" linkIndex="10" dir="r" state="o"/>
    <connection from="right1D1" to="D1D2" fromLane="0" toLane="2" via=":D1_9_2" tl="D1" linkIndex="11" dir="r" state="o"/>
    <connection from="right1D1" to="D1C1" fromLane="1" toLane="0" via=":D1_12_0" tl="D1" linkIndex="12" dir="s" state="o"/>
    <connection from="right1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_12_1" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="right1D1" to="D1C1" fromLane="1" toLane="2" via=":D1_12_2" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="right1D1" to="D1D0" fromLane="2" toLane="0" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="right1D1" to="D1D0" fromLane="2" toLane="1" via=":D1_15_1" tl="D1" linkIndex="16" dir="l" state="o"/>
    <connection from="right1D1" to="D1D0" fromLane="2" toLane="2" via=":D1_15_2" tl="D1" linkIndex="17" dir="l" state="o"/>
    <connection from="right2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_9_0" tl="D2" linkIndex="9" dir="r" state="o"/>
    <connection from="right2D2" to="D2D3" fromLane="0" toLane="1" via=":D2_9_1" tl="D2" linkIndex="10" dir="r" state="o"/>
    <connection from="right2D2" to="D2D3" fromLane="0" toLane="2" via=":D2_9_2" tl="D2" linkIndex="11" dir="r" state="o"/>
    <connection from="right2D2" to="D2C2" fromLane="1" toLane="0" via=":D2_12_0" tl="D2" linkIndex="12" dir="s" state="o"/>
    <connection from="right2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_12_1" tl="D2" linkIndex="13" dir="s" state="o"/>
    <connection from="right2D2" to="D2C2" fromLane="1" toLane="2" via=":D2_12_2" tl="D2" linkIndex="14" dir="s" state="o"/>
    <connection from="right2D2" to="D2D1" fromLane="2" toLane="0" via=":D2_15_0" tl="D2" linkIndex="15" dir="l" state="o"/>
    <connection from="right2D2" to="D2D1" fromLane="2" toLane="1" via=":D2_15_1" tl="D2" linkIndex="16" dir="l" state="o"/>
    <connection from="right2D2" to="D2D1" fromLane="2" toLane="2" via=":D2_15_2" tl="D2" linkIndex="17" dir="l" state="o"/>
    <connection from="right3D3" to="D3top3" fromLane="0" toLane="0" via=":D3_9_0" tl="D3" linkIndex="9" dir="r" state="o"/>
    <connection from="right3D3" to="D3top3" fromLane="0" toLane="1" via=":D3_9_1" tl="D3" linkIndex="10" dir="r" state="o"/>
    <connection from="right3D3" to="D3top3" fromLane="0" toLane="2" via=":D3_9_2" tl="D3" linkIndex="11" dir="r" state="o"/>
    <connection from="right3D3" to="D3C3" fromLane="1" toLane="0" via=":D3_12_0" tl="D3" linkIndex="12" dir="s" state="o"/>
    <connection from="right3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_12_1" tl="D3" linkIndex="13" dir="s" state="o"/>
    <connection from="right3D3" to="D3C3" fromLane="1" toLane="2" via=":D3_12_2" tl="D3" linkIndex="14" dir="s" state="o"/>
    <connection from="right3D3" to="D3D2" fromLane="2" toLane="0" via=":D3_15_0" tl="D3" linkIndex="15" dir="l" state="o"/>
    <connection from="right3D3" to="D3D2" fromLane="2" toLane="1" via=":D3_15_1" tl="D3" linkIndex="16" dir="l" state="o"/>
    <connection from="right3D3" to="D3D2" fromLane="2" toLane="2" via=":D3_15_2" tl="D3" linkIndex="17" dir="l" state="o"/>
    <connection from="top0A3" to="A3left3" fromLane="0" toLane="0" via=":A3_0_0" tl="A3" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A3" to="A3left3" fromLane="0" toLane="1" via=":A3_0_1" tl="A3" linkIndex="1" dir="r" state="O"/>
    <connection from="top0A3" to="A3left3" fromLane="0" toLane="2" via=":A3_0_2" tl="A3" linkIndex="2" dir="r" state="O"/>
    <connection from="top0A3" to="A3A2" fromLane="1" toLane="0" via=":A3_3_0" tl="A3" linkIndex="3" dir="s" state="O"/>
    <connection from="top0A3" to="A3A2" fromLane="1" toLane="1" via=":A3_3_1" tl="A3" linkIndex="4" dir="s" state="O"/>
    <connection from="top0A3" to="A3A2" fromLane="1" toLane="2" via=":A3_3_2" tl="A3" linkIndex="5" dir="s" state="O"/>
    <connection from="top0A3" to="A3B3" fromLane="2" toLane="0" via=":A3_6_0" tl="A3" linkIndex="6" dir="l" state="o"/>
    <connection from="top0A3" to="A3B3" fromLane="2" toLane="1" via=":A3_6_1" tl="A3" linkIndex="7" dir="l" state="o"/>
    <connection from="top0A3" to="A3B3" fromLane="2" toLane="2" via=":A3_6_2" tl="A3" linkIndex="8" dir="l" state="o"/>
    <connection from="top1B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B3" to="B3A3" fromLane="0" toLane="1" via=":B3_0_1" tl="B3" linkIndex="1" dir="r" state="O"/>
    <connection from="top1B3" to="B3A3" fromLane="0" toLane="2" via=":B3_0_2" tl="B3" linkIndex="2" dir="r" state="O"/>
    <connection from="top1B3" to="B3B2" fromLane="1" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="s" state="O"/>
    <connection from="top1B3" to="B3B2" fromLane="1" toLane="1" via=":B3_3_1" tl="B3" linkIndex="4" dir="s" state="O"/>
    <connection from="top1B3" to="B3B2" fromLane="1" toLane="2" via=":B3_3_2" tl="B3" linkIndex="5" dir="s" state="O"/>
    <connection from="top1B3" to="B3C3" fromLane="2" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="l" state="o"/>
    <connection from="top1B3" to="B3C3" fromLane="2" toLane="1" via=":B3_6_1" tl="B3" linkIndex="7" dir="l" state="o"/>
    <connection from="top1B3" to="B3C3" fromLane="2" toLane="2" via=":B3_6_2" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="top2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="O"/>
    <connection from="top2C3" to="C3B3" fromLane="0" toLane="1" via=":C3_0_1" tl="C3" linkIndex="1" dir="r" state="O"/>
    <connection from="top2C3" to="C3B3" fromLane="0" toLane="2" via=":C3_0_2" tl="C3" linkIndex="2" dir="r" state="O"/>
    <connection from="top2C3" to="C3C2" fromLane="1" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="s" state="O"/>
    <connection from="top2C3" to="C3C2" fromLane="1" toLane="1" via=":C3_3_1" tl="C3" linkIndex="4" dir="s" state="O"/>
    <connection from="top2C3" to="C3C2" fromLane="1" toLane="2" via=":C3_3_2" tl="C3" linkIndex="5" dir="s" state="O"/>
    <connection from="top2C3" to="C3D3" fromLane="2" toLane="0" via=":C3_6_0" tl="C3" linkIndex="6" dir="l" state="o"/>
    <connection from="top2C3" to="C3D3" fromLane="2" toLane="1" via=":C3_6_1" tl="C3" linkIndex="7" dir="l" state="o"/>
    <connection from="top2C3" to="C3D3" fromLane="2" toLane="2" via=":C3_6_2" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="top3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="O"/>
    <connection from="top3D3" to="D3C3" fromLane="0" toLane="1" via=":D3_0_1" tl="D3" linkIndex="1" dir="r" state="O"/>
    <connection from="top3D3" to="D3C3" fromLane="0" toLane="2" via=":D3_0_2" tl="D3" linkIndex="2" dir="r" state="O"/>
    <connection from="top3D3" to="D3D2" fromLane="1" toLane="0" via=":D3_3_0" tl="D3" linkIndex="3" dir="s" state="O"/>
    <connection from="top3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_3_1" tl="D3" linkIndex="4" dir="s" state="O"/>
    <connection from="top3D3" to="D3D2" fromLane="1" toLane="2" via=":D3_3_2" tl="D3" linkIndex="5" dir="s" state="O"/>
    <connection from="top3D3" to="D3right3" fromLane="2" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="l" state="o"/>
    <connection from="top3D3" to="D3right3" fromLane="2" toLane="1" via=":D3_6_1" tl="D3" linkIndex="7" dir="l" state="o"/>
    <connection from="top3D3" to="D3right3" fromLane="2" toLane="2" via=":D3_6_2" tl="D3" linkIndex="8" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_0" to="A0left0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A0_0" to="A0left0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A0_3" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_3" to="A0bottom0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_3" to="A0bottom0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_6" to="A0B0" fromLane="0" toLane="0" via=":A0_36_0" dir="l" state="m"/>
    <connection from=":A0_36" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_6" to="A0B0" fromLane="1" toLane="1" via=":A0_37_0" dir="l" state="m"/>
    <connection from=":A0_37" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_6" to="A0B0" fromLane="2" toLane="2" via=":A0_38_0" dir="l" state="m"/>
    <connection from=":A0_38" to="A0B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A0_12" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_12" to="A0left0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_12" to="A0left0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_15" to="A0bottom0" fromLane="0" toLane="0" via=":A0_39_0" dir="l" state="m"/>
    <connection from=":A0_39" to="A0bottom0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_15" to="A0bottom0" fromLane="1" toLane="1" via=":A0_40_0" dir="l" state="m"/>
    <connection from=":A0_40" to="A0bottom0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_15" to="A0bottom0" fromLane="2" toLane="2" via=":A0_41_0" dir="l" state="m"/>
    <connection from=":A0_41" to="A0bottom0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_18" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_18" to="A0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A0_18" to="A0B0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A0_21" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_21" to="A0A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_21" to="A0A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_24" to="A0left0" fromLane="0" toLane="0" via=":A0_42_0" dir="l" state="m"/>
    <connection from=":A0_42" to="A0left0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_24" to="A0left0" fromLane="1" toLane="1" via=":A0_43_0" dir="l" state="m"/>
    <connection from=":A0_43" to="A0left0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_24" to="A0left0" fromLane="2" toLane="2" via=":A0_44_0" dir="l" state="m"/>
    <connection from=":A0_44" to="A0left0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A0_27" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_27" to="A0bottom0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A0_27" to="A0bottom0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A0_30" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_30" to="A0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_30" to="A0B0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0_33" to="A0A1" fromLane="0" toLane="0" via=":A0_45_0" dir="l" state="m"/>
    <connection from=":A0_45" to="A0A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_33" to="A0A1" fromLane="1" toLane="1" via=":A0_46_0" dir="l" state="m"/>
    <connection from=":A0_46" to="A0A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_33" to="A0A1" fromLane="2" toLane="2" via=":A0_47_0" dir="l" state="m"/>
    <connection from=":A0_47" to="A0A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A1_3" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_3" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1A0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="0" via=":A1_36_0" dir="l" state="m"/>
    <connection from=":A1_36" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="1" toLane="1" via=":A1_37_0" dir="l" state="m"/>
    <connection from=":A1_37" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1B1" fromLane="2" toLane="2" via=":A1_38_0" dir="l" state="m"/>
    <connection from=":A1_38" to="A1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A1_12" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_12" to="A1left1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_12" to="A1left1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_15" to="A1A0" fromLane="0" toLane="0" via=":A1_39_0" dir="l" state="m"/>
    <connection from=":A1_39" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_15" to="A1A0" fromLane="1" toLane="1" via=":A1_40_0" dir="l" state="m"/>
    <connection from=":A1_40" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_15" to="A1A0" fromLane="2" toLane="2" via=":A1_41_0" dir="l" state="m"/>
    <connection from=":A1_41" to="A1A0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A1_21" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_21" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_21" to="A1A2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_24" to="A1left1" fromLane="0" toLane="0" via=":A1_42_0" dir="l" state="m"/>
    <connection from=":A1_42" to="A1left1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_24" to="A1left1" fromLane="1" toLane="1" via=":A1_43_0" dir="l" state="m"/>
    <connection from=":A1_43" to="A1left1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_24" to="A1left1" fromLane="2" toLane="2" via=":A1_44_0" dir="l" state="m"/>
    <connection from=":A1_44" to="A1left1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_27" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_27" to="A1A0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_27" to="A1A0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A1_30" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_30" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_30" to="A1B1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_33" to="A1A2" fromLane="0" toLane="0" via=":A1_45_0" dir="l" state="m"/>
    <connection from=":A1_45" to="A1A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_33" to="A1A2" fromLane="1" toLane="1" via=":A1_46_0" dir="l" state="m"/>
    <connection from=":A1_46" to="A1A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_33" to="A1A2" fromLane="2" toLane="2" via=":A1_47_0" dir="l" state="m"/>
    <connection from=":A1_47" to="A1A2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A2_3" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_3" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_3" to="A2A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="0" via=":A2_36_0" dir="l" state="m"/>
    <connection from=":A2_36" to="A2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="1" toLane="1" via=":A2_37_0" dir="l" state="m"/>
    <connection from=":A2_37" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_6" to="A2B2" fromLane="2" toLane="2" via=":A2_38_0" dir="l" state="m"/>
    <connection from=":A2_38" to="A2B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A2_12" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_12" to="A2left2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_12" to="A2left2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2_15" to="A2A1" fromLane="0" toLane="0" via=":A2_39_0" dir="l" state="m"/>
    <connection from=":A2_39" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_15" to="A2A1" fromLane="1" toLane="1" via=":A2_40_0" dir="l" state="m"/>
    <connection from=":A2_40" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_15" to="A2A1" fromLane="2" toLane="2" via=":A2_41_0" dir="l" state="m"/>
    <connection from=":A2_41" to="A2A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_18" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_18" to="A2B2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A2_18" to="A2B2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A2_21" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_21" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_21" to="A2A3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2_24" to="A2left2" fromLane="0" toLane="0" via=":A2_42_0" dir="l" state="m"/>
    <connection from=":A2_42" to="A2left2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_24" to="A2left2" fromLane="1" toLane="1" via=":A2_43_0" dir="l" state="m"/>
    <connection from=":A2_43" to="A2left2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_24" to="A2left2" fromLane="2" toLane="2" via=":A2_44_0" dir="l" state="m"/>
    <connection from=":A2_44" to="A2left2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A2_27" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_27" to="A2A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A2_27" to="A2A1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A2_30" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_30" to="A2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_30" to="A2B2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A2_33" to="A2A3" fromLane="0" toLane="0" via=":A2_45_0" dir="l" state="m"/>
    <connection from=":A2_45" to="A2A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_33" to="A2A3" fromLane="1" toLane="1" via=":A2_46_0" dir="l" state="m"/>
    <connection from=":A2_46" to="A2A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_33" to="A2A3" fromLane="2" toLane="2" via=":A2_47_0" dir="l" state="m"/>
    <connection from=":A2_47" to="A2A3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A3_3" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_3" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_3" to="A3A2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="0" via=":A3_36_0" dir="l" state="m"/>
    <connection from=":A3_36" to="A3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_6" to="A3B3" fromLane="1" toLane="1" via=":A3_37_0" dir="l" state="m"/>
    <connection from=":A3_37" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_6" to="A3B3" fromLane="2" toLane="2" via=":A3_38_0" dir="l" state="m"/>
    <connection from=":A3_38" to="A3B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A3_9" to="A3top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_9" to="A3top0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A3_9" to="A3top0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A3_12" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_12" to="A3left3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_12" to="A3left3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A3_15" to="A3A2" fromLane="0" toLane="0" via=":A3_39_0" dir="l" state="m"/>
    <connection from=":A3_39" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_15" to="A3A2" fromLane="1" toLane="1" via=":A3_40_0" dir="l" state="m"/>
    <connection from=":A3_40" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_15" to="A3A2" fromLane="2" toLane="2" via=":A3_41_0" dir="l" state="m"/>
    <connection from=":A3_41" to="A3A2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A3_18" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_18" to="A3B3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A3_18" to="A3B3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A3_21" to="A3top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_21" to="A3top0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_21" to="A3top0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A3_24" to="A3left3" fromLane="0" toLane="0" via=":A3_42_0" dir="l" state="m"/>
    <connection from=":A3_42" to="A3left3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_24" to="A3left3" fromLane="1" toLane="1" via=":A3_43_0" dir="l" state="m"/>
    <connection from=":A3_43" to="A3left3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_24" to="A3left3" fromLane="2" toLane="2" via=":A3_44_0" dir="l" state="m"/>
    <connection from=":A3_44" to="A3left3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A3_27" to="A3A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_27" to="A3A2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A3_27" to="A3A2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":A3_30" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_30" to="A3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_30" to="A3B3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A3_33" to="A3top0" fromLane="0" toLane="0" via=":A3_45_0" dir="l" state="m"/>
    <connection from=":A3_45" to="A3top0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_33" to="A3top0" fromLane="1" toLane="1" via=":A3_46_0" dir="l" state="m"/>
    <connection from=":A3_46" to="A3top0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_33" to="A3top0" fromLane="2" toLane="2" via=":A3_47_0" dir="l" state="m"/>
    <connection from=":A3_47" to="A3top0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B0_3" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_3" to="B0bottom1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_3" to="B0bottom1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="0" via=":B0_36_0" dir="l" state="m"/>
    <connection from=":B0_36" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="1" toLane="1" via=":B0_37_0" dir="l" state="m"/>
    <connection from=":B0_37" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="2" toLane="2" via=":B0_38_0" dir="l" state="m"/>
    <connection from=":B0_38" to="B0C0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B0_12" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_12" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_12" to="B0A0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_15" to="B0bottom1" fromLane="0" toLane="0" via=":B0_39_0" dir="l" state="m"/>
    <connection from=":B0_39" to="B0bottom1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_15" to="B0bottom1" fromLane="1" toLane="1" via=":B0_40_0" dir="l" state="m"/>
    <connection from=":B0_40" to="B0bottom1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_15" to="B0bottom1" fromLane="2" toLane="2" via=":B0_41_0" dir="l" state="m"/>
    <connection from=":B0_41" to="B0bottom1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_18" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_18" to="B0C0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_18" to="B0C0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B0_21" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_21" to="B0B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_21" to="B0B1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_24" to="B0A0" fromLane="0" toLane="0" via=":B0_42_0" dir="l" state="m"/>
    <connection from=":B0_42" to="B0A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_24" to="B0A0" fromLane="1" toLane="1" via=":B0_43_0" dir="l" state="m"/>
    <connection from=":B0_43" to="B0A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_24" to="B0A0" fromLane="2" toLane="2" via=":B0_44_0" dir="l" state="m"/>
    <connection from=":B0_44" to="B0A0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_27" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_27" to="B0bottom1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_27" to="B0bottom1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B0_30" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_30" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_30" to="B0C0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_33" to="B0B1" fromLane="0" toLane="0" via=":B0_45_0" dir="l" state="m"/>
    <connection from=":B0_45" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_33" to="B0B1" fromLane="1" toLane="1" via=":B0_46_0" dir="l" state="m"/>
    <connection from=":B0_46" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_33" to="B0B1" fromLane="2" toLane="2" via=":B0_47_0" dir="l" state="m"/>
    <connection from=":B0_47" to="B0B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B1_3" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_3" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1B0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="0" via=":B1_36_0" dir="l" state="m"/>
    <connection from=":B1_36" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="1" toLane="1" via=":B1_37_0" dir="l" state="m"/>
    <connection from=":B1_37" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="2" toLane="2" via=":B1_38_0" dir="l" state="m"/>
    <connection from=":B1_38" to="B1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B1_12" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_12" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_12" to="B1A1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B0" fromLane="0" toLane="0" via=":B1_39_0" dir="l" state="m"/>
    <connection from=":B1_39" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_15" to="B1B0" fromLane="1" toLane="1" via=":B1_40_0" dir="l" state="m"/>
    <connection from=":B1_40" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_15" to="B1B0" fromLane="2" toLane="2" via=":B1_41_0" dir="l" state="m"/>
    <connection from=":B1_41" to="B1B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_18" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_18" to="B1C1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B1_18" to="B1C1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B1_21" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_21" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_21" to="B1B2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_24" to="B1A1" fromLane="0" toLane="0" via=":B1_42_0" dir="l" state="m"/>
    <connection from=":B1_42" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_24" to="B1A1" fromLane="1" toLane="1" via=":B1_43_0" dir="l" state="m"/>
    <connection from=":B1_43" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_24" to="B1A1" fromLane="2" toLane="2" via=":B1_44_0" dir="l" state="m"/>
    <connection from=":B1_44" to="B1A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_27" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_27" to="B1B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B1_27" to="B1B0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B1_30" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_30" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_30" to="B1C1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_33" to="B1B2" fromLane="0" toLane="0" via=":B1_45_0" dir="l" state="m"/>
    <connection from=":B1_45" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_33" to="B1B2" fromLane="1" toLane="1" via=":B1_46_0" dir="l" state="m"/>
    <connection from=":B1_46" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_33" to="B1B2" fromLane="2" toLane="2" via=":B1_47_0" dir="l" state="m"/>
    <connection from=":B1_47" to="B1B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" via=":B2_36_0" dir="l" state="m"/>
    <connection from=":B2_36" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="1" toLane="1" via=":B2_37_0" dir="l" state="m"/>
    <connection from=":B2_37" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="2" toLane="2" via=":B2_38_0" dir="l" state="m"/>
    <connection from=":B2_38" to="B2C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B2_12" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_12" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_12" to="B2A2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="0" via=":B2_39_0" dir="l" state="m"/>
    <connection from=":B2_39" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_15" to="B2B1" fromLane="1" toLane="1" via=":B2_40_0" dir="l" state="m"/>
    <connection from=":B2_40" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_15" to="B2B1" fromLane="2" toLane="2" via=":B2_41_0" dir="l" state="m"/>
    <connection from=":B2_41" to="B2B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_18" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_18" to="B2C2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B2_18" to="B2C2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B2_21" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_21" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_21" to="B2B3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_24" to="B2A2" fromLane="0" toLane="0" via=":B2_42_0" dir="l" state="m"/>
    <connection from=":B2_42" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_24" to="B2A2" fromLane="1" toLane="1" via=":B2_43_0" dir="l" state="m"/>
    <connection from=":B2_43" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_24" to="B2A2" fromLane="2" toLane="2" via=":B2_44_0" dir="l" state="m"/>
    <connection from=":B2_44" to="B2A2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_27" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_27" to="B2B1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B2_27" to="B2B1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B2_30" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_30" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_30" to="B2C2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B2_33" to="B2B3" fromLane="0" toLane="0" via=":B2_45_0" dir="l" state="m"/>
    <connection from=":B2_45" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_33" to="B2B3" fromLane="1" toLane="1" via=":B2_46_0" dir="l" state="m"/>
    <connection from=":B2_46" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_33" to="B2B3" fromLane="2" toLane="2" via=":B2_47_0" dir="l" state="m"/>
    <connection from=":B2_47" to="B2B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_6" to="B3C3" fromLane="0" toLane="0" via=":B3_36_0" dir="l" state="m"/>
    <connection from=":B3_36" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_6" to="B3C3" fromLane="1" toLane="1" via=":B3_37_0" dir="l" state="m"/>
    <connection from=":B3_37" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_6" to="B3C3" fromLane="2" toLane="2" via=":B3_38_0" dir="l" state="m"/>
    <connection from=":B3_38" to="B3C3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_9" to="B3top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3top1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_9" to="B3top1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B3_12" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_12" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_12" to="B3A3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="0" via=":B3_39_0" dir="l" state="m"/>
    <connection from=":B3_39" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_15" to="B3B2" fromLane="1" toLane="1" via=":B3_40_0" dir="l" state="m"/>
    <connection from=":B3_40" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_15" to="B3B2" fromLane="2" toLane="2" via=":B3_41_0" dir="l" state="m"/>
    <connection from=":B3_41" to="B3B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_18" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_18" to="B3C3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_18" to="B3C3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B3_21" to="B3top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_21" to="B3top1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_21" to="B3top1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_24" to="B3A3" fromLane="0" toLane="0" via=":B3_42_0" dir="l" state="m"/>
    <connection from=":B3_42" to="B3A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_24" to="B3A3" fromLane="1" toLane="1" via=":B3_43_0" dir="l" state="m"/>
    <connection from=":B3_43" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_24" to="B3A3" fromLane="2" toLane="2" via=":B3_44_0" dir="l" state="m"/>
    <connection from=":B3_44" to="B3A3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B3_27" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_27" to="B3B2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_27" to="B3B2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":B3_30" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_30" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_30" to="B3C3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B3_33" to="B3top1" fromLane="0" toLane="0" via=":B3_45_0" dir="l" state="m"/>
    <connection from=":B3_45" to="B3top1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_33" to="B3top1" fromLane="1" toLane="1" via=":B3_46_0" dir="l" state="m"/>
    <connection from=":B3_46" to="B3top1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_33" to="B3top1" fromLane="2" toLane="2" via=":B3_47_0" dir="l" state="m"/>
    <connection from=":B3_47" to="B3top1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C0_3" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_3" to="C0bottom2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_3" to="C0bottom2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="0" toLane="0" via=":C0_36_0" dir="l" state="m"/>
    <connection from=":C0_36" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="1" toLane="1" via=":C0_37_0" dir="l" state="m"/>
    <connection from=":C0_37" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_6" to="C0D0" fromLane="2" toLane="2" via=":C0_38_0" dir="l" state="m"/>
    <connection from=":C0_38" to="C0D0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C0_12" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_12" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_12" to="C0B0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0_15" to="C0bottom2" fromLane="0" toLane="0" via=":C0_39_0" dir="l" state="m"/>
    <connection from=":C0_39" to="C0bottom2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_15" to="C0bottom2" fromLane="1" toLane="1" via=":C0_40_0" dir="l" state="m"/>
    <connection from=":C0_40" to="C0bottom2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_15" to="C0bottom2" fromLane="2" toLane="2" via=":C0_41_0" dir="l" state="m"/>
    <connection from=":C0_41" to="C0bottom2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_18" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_18" to="C0D0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_18" to="C0D0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C0_21" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_21" to="C0C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_21" to="C0C1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0_24" to="C0B0" fromLane="0" toLane="0" via=":C0_42_0" dir="l" state="m"/>
    <connection from=":C0_42" to="C0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_24" to="C0B0" fromLane="1" toLane="1" via=":C0_43_0" dir="l" state="m"/>
    <connection from=":C0_43" to="C0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_24" to="C0B0" fromLane="2" toLane="2" via=":C0_44_0" dir="l" state="m"/>
    <connection from=":C0_44" to="C0B0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C0_27" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_27" to="C0bottom2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_27" to="C0bottom2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C0_30" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_30" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_30" to="C0D0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0_33" to="C0C1" fromLane="0" toLane="0" via=":C0_45_0" dir="l" state="m"/>
    <connection from=":C0_45" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_33" to="C0C1" fromLane="1" toLane="1" via=":C0_46_0" dir="l" state="m"/>
    <connection from=":C0_46" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_33" to="C0C1" fromLane="2" toLane="2" via=":C0_47_0" dir="l" state="m"/>
    <connection from=":C0_47" to="C0C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C1_3" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="0" via=":C1_36_0" dir="l" state="m"/>
    <connection from=":C1_36" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="1" toLane="1" via=":C1_37_0" dir="l" state="m"/>
    <connection from=":C1_37" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="2" toLane="2" via=":C1_38_0" dir="l" state="m"/>
    <connection from=":C1_38" to="C1D1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C1_12" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_12" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_12" to="C1B1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C0" fromLane="0" toLane="0" via=":C1_39_0" dir="l" state="m"/>
    <connection from=":C1_39" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_15" to="C1C0" fromLane="1" toLane="1" via=":C1_40_0" dir="l" state="m"/>
    <connection from=":C1_40" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_15" to="C1C0" fromLane="2" toLane="2" via=":C1_41_0" dir="l" state="m"/>
    <connection from=":C1_41" to="C1C0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_18" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_18" to="C1D1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C1_18" to="C1D1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C1_21" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_21" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_21" to="C1C2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_24" to="C1B1" fromLane="0" toLane="0" via=":C1_42_0" dir="l" state="m"/>
    <connection from=":C1_42" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_24" to="C1B1" fromLane="1" toLane="1" via=":C1_43_0" dir="l" state="m"/>
    <connection from=":C1_43" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_24" to="C1B1" fromLane="2" toLane="2" via=":C1_44_0" dir="l" state="m"/>
    <connection from=":C1_44" to="C1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_27" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_27" to="C1C0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C1_27" to="C1C0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C1_30" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_30" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_30" to="C1D1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_33" to="C1C2" fromLane="0" toLane="0" via=":C1_45_0" dir="l" state="m"/>
    <connection from=":C1_45" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_33" to="C1C2" fromLane="1" toLane="1" via=":C1_46_0" dir="l" state="m"/>
    <connection from=":C1_46" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_33" to="C1C2" fromLane="2" toLane="2" via=":C1_47_0" dir="l" state="m"/>
    <connection from=":C1_47" to="C1C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="0" via=":C2_36_0" dir="l" state="m"/>
    <connection from=":C2_36" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_6" to="C2D2" fromLane="1" toLane="1" via=":C2_37_0" dir="l" state="m"/>
    <connection from=":C2_37" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_6" to="C2D2" fromLane="2" toLane="2" via=":C2_38_0" dir="l" state="m"/>
    <connection from=":C2_38" to="C2D2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_12" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_12" to="C2B2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="0" via=":C2_39_0" dir="l" state="m"/>
    <connection from=":C2_39" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_15" to="C2C1" fromLane="1" toLane="1" via=":C2_40_0" dir="l" state="m"/>
    <connection from=":C2_40" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_15" to="C2C1" fromLane="2" toLane="2" via=":C2_41_0" dir="l" state="m"/>
    <connection from=":C2_41" to="C2C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_18" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_18" to="C2D2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C2_18" to="C2D2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C2_21" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_21" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_21" to="C2C3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_24" to="C2B2" fromLane="0" toLane="0" via=":C2_42_0" dir="l" state="m"/>
    <connection from=":C2_42" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_24" to="C2B2" fromLane="1" toLane="1" via=":C2_43_0" dir="l" state="m"/>
    <connection from=":C2_43" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_24" to="C2B2" fromLane="2" toLane="2" via=":C2_44_0" dir="l" state="m"/>
    <connection from=":C2_44" to="C2B2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C2_27" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_27" to="C2C1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C2_27" to="C2C1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C2_30" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_30" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_30" to="C2D2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C2_33" to="C2C3" fromLane="0" toLane="0" via=":C2_45_0" dir="l" state="m"/>
    <connection from=":C2_45" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_33" to="C2C3" fromLane="1" toLane="1" via=":C2_46_0" dir="l" state="m"/>
    <connection from=":C2_46" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_33" to="C2C3" fromLane="2" toLane="2" via=":C2_47_0" dir="l" state="m"/>
    <connection from=":C2_47" to="C2C3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3_6" to="C3D3" fromLane="0" toLane="0" via=":C3_36_0" dir="l" state="m"/>
    <connection from=":C3_36" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_6" to="C3D3" fromLane="1" toLane="1" via=":C3_37_0" dir="l" state="m"/>
    <connection from=":C3_37" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_6" to="C3D3" fromLane="2" toLane="2" via=":C3_38_0" dir="l" state="m"/>
    <connection from=":C3_38" to="C3D3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_9" to="C3top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3top2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C3_9" to="C3top2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C3_12" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_12" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_12" to="C3B3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3_15" to="C3C2" fromLane="0" toLane="0" via=":C3_39_0" dir="l" state="m"/>
    <connection from=":C3_39" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_15" to="C3C2" fromLane="1" toLane="1" via=":C3_40_0" dir="l" state="m"/>
    <connection from=":C3_40" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_15" to="C3C2" fromLane="2" toLane="2" via=":C3_41_0" dir="l" state="m"/>
    <connection from=":C3_41" to="C3C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_18" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_18" to="C3D3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C3_18" to="C3D3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C3_21" to="C3top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_21" to="C3top2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_21" to="C3top2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3_24" to="C3B3" fromLane="0" toLane="0" via=":C3_42_0" dir="l" state="m"/>
    <connection from=":C3_42" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_24" to="C3B3" fromLane="1" toLane="1" via=":C3_43_0" dir="l" state="m"/>
    <connection from=":C3_43" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_24" to="C3B3" fromLane="2" toLane="2" via=":C3_44_0" dir="l" state="m"/>
    <connection from=":C3_44" to="C3B3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C3_27" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_27" to="C3C2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C3_27" to="C3C2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":C3_30" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_30" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_30" to="C3D3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C3_33" to="C3top2" fromLane="0" toLane="0" via=":C3_45_0" dir="l" state="m"/>
    <connection from=":C3_45" to="C3top2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_33" to="C3top2" fromLane="1" toLane="1" via=":C3_46_0" dir="l" state="m"/>
    <connection from=":C3_46" to="C3top2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_33" to="C3top2" fromLane="2" toLane="2" via=":C3_47_0" dir="l" state="m"/>
    <connection from=":C3_47" to="C3top2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D0_3" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_3" to="D0bottom3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_3" to="D0bottom3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0_6" to="D0right0" fromLane="0" toLane="0" via=":D0_36_0" dir="l" state="m"/>
    <connection from=":D0_36" to="D0right0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_6" to="D0right0" fromLane="1" toLane="1" via=":D0_37_0" dir="l" state="m"/>
    <connection from=":D0_37" to="D0right0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_6" to="D0right0" fromLane="2" toLane="2" via=":D0_38_0" dir="l" state="m"/>
    <connection from=":D0_38" to="D0right0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D0_12" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_12" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_12" to="D0C0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0_15" to="D0bottom3" fromLane="0" toLane="0" via=":D0_39_0" dir="l" state="m"/>
    <connection from=":D0_39" to="D0bottom3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_15" to="D0bottom3" fromLane="1" toLane="1" via=":D0_40_0" dir="l" state="m"/>
    <connection from=":D0_40" to="D0bottom3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_15" to="D0bottom3" fromLane="2" toLane="2" via=":D0_41_0" dir="l" state="m"/>
    <connection from=":D0_41" to="D0bottom3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D0_18" to="D0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_18" to="D0right0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_18" to="D0right0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D0_21" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_21" to="D0D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_21" to="D0D1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0_24" to="D0C0" fromLane="0" toLane="0" via=":D0_42_0" dir="l" state="m"/>
    <connection from=":D0_42" to="D0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_24" to="D0C0" fromLane="1" toLane="1" via=":D0_43_0" dir="l" state="m"/>
    <connection from=":D0_43" to="D0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_24" to="D0C0" fromLane="2" toLane="2" via=":D0_44_0" dir="l" state="m"/>
    <connection from=":D0_44" to="D0C0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D0_27" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_27" to="D0bottom3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D0_27" to="D0bottom3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D0_30" to="D0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_30" to="D0right0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_30" to="D0right0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0_33" to="D0D1" fromLane="0" toLane="0" via=":D0_45_0" dir="l" state="m"/>
    <connection from=":D0_45" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_33" to="D0D1" fromLane="1" toLane="1" via=":D0_46_0" dir="l" state="m"/>
    <connection from=":D0_46" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_33" to="D0D1" fromLane="2" toLane="2" via=":D0_47_0" dir="l" state="m"/>
    <connection from=":D0_47" to="D0D1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D1_3" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1D0" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1_6" to="D1right1" fromLane="0" toLane="0" via=":D1_36_0" dir="l" state="m"/>
    <connection from=":D1_36" to="D1right1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_6" to="D1right1" fromLane="1" toLane="1" via=":D1_37_0" dir="l" state="m"/>
    <connection from=":D1_37" to="D1right1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_6" to="D1right1" fromLane="2" toLane="2" via=":D1_38_0" dir="l" state="m"/>
    <connection from=":D1_38" to="D1right1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D1_12" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_12" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_12" to="D1C1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D0" fromLane="0" toLane="0" via=":D1_39_0" dir="l" state="m"/>
    <connection from=":D1_39" to="D1D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_15" to="D1D0" fromLane="1" toLane="1" via=":D1_40_0" dir="l" state="m"/>
    <connection from=":D1_40" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_15" to="D1D0" fromLane="2" toLane="2" via=":D1_41_0" dir="l" state="m"/>
    <connection from=":D1_41" to="D1D0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D1_18" to="D1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_18" to="D1right1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D1_18" to="D1right1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D1_21" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_21" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_21" to="D1D2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1_24" to="D1C1" fromLane="0" toLane="0" via=":D1_42_0" dir="l" state="m"/>
    <connection from=":D1_42" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_24" to="D1C1" fromLane="1" toLane="1" via=":D1_43_0" dir="l" state="m"/>
    <connection from=":D1_43" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_24" to="D1C1" fromLane="2" toLane="2" via=":D1_44_0" dir="l" state="m"/>
    <connection from=":D1_44" to="D1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D1_27" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_27" to="D1D0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D1_27" to="D1D0" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D1_30" to="D1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_30" to="D1right1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_30" to="D1right1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1_33" to="D1D2" fromLane="0" toLane="0" via=":D1_45_0" dir="l" state="m"/>
    <connection from=":D1_45" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_33" to="D1D2" fromLane="1" toLane="1" via=":D1_46_0" dir="l" state="m"/>
    <connection from=":D1_46" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_33" to="D1D2" fromLane="2" toLane="2" via=":D1_47_0" dir="l" state="m"/>
    <connection from=":D1_47" to="D1D2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2_6" to="D2right2" fromLane="0" toLane="0" via=":D2_36_0" dir="l" state="m"/>
    <connection from=":D2_36" to="D2right2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_6" to="D2right2" fromLane="1" toLane="1" via=":D2_37_0" dir="l" state="m"/>
    <connection from=":D2_37" to="D2right2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_6" to="D2right2" fromLane="2" toLane="2" via=":D2_38_0" dir="l" state="m"/>
    <connection from=":D2_38" to="D2right2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D2_12" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_12" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_12" to="D2C2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D1" fromLane="0" toLane="0" via=":D2_39_0" dir="l" state="m"/>
    <connection from=":D2_39" to="D2D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_15" to="D2D1" fromLane="1" toLane="1" via=":D2_40_0" dir="l" state="m"/>
    <connection from=":D2_40" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_15" to="D2D1" fromLane="2" toLane="2" via=":D2_41_0" dir="l" state="m"/>
    <connection from=":D2_41" to="D2D1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D2_18" to="D2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_18" to="D2right2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D2_18" to="D2right2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D2_21" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_21" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_21" to="D2D3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2_24" to="D2C2" fromLane="0" toLane="0" via=":D2_42_0" dir="l" state="m"/>
    <connection from=":D2_42" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_24" to="D2C2" fromLane="1" toLane="1" via=":D2_43_0" dir="l" state="m"/>
    <connection from=":D2_43" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_24" to="D2C2" fromLane="2" toLane="2" via=":D2_44_0" dir="l" state="m"/>
    <connection from=":D2_44" to="D2C2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D2_27" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_27" to="D2D1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D2_27" to="D2D1" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D2_30" to="D2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_30" to="D2right2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_30" to="D2right2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D2_33" to="D2D3" fromLane="0" toLane="0" via=":D2_45_0" dir="l" state="m"/>
    <connection from=":D2_45" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_33" to="D2D3" fromLane="1" toLane="1" via=":D2_46_0" dir="l" state="m"/>
    <connection from=":D2_46" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_33" to="D2D3" fromLane="2" toLane="2" via=":D2_47_0" dir="l" state="m"/>
    <connection from=":D2_47" to="D2D3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D3_6" to="D3right3" fromLane="0" toLane="0" via=":D3_36_0" dir="l" state="m"/>
    <connection from=":D3_36" to="D3right3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_6" to="D3right3" fromLane="1" toLane="1" via=":D3_37_0" dir="l" state="m"/>
    <connection from=":D3_37" to="D3right3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_6" to="D3right3" fromLane="2" toLane="2" via=":D3_38_0" dir="l" state="m"/>
    <connection from=":D3_38" to="D3right3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D3_9" to="D3top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_9" to="D3top3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D3_9" to="D3top3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D3_12" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_12" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_12" to="D3C3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D3_15" to="D3D2" fromLane="0" toLane="0" via=":D3_39_0" dir="l" state="m"/>
    <connection from=":D3_39" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_15" to="D3D2" fromLane="1" toLane="1" via=":D3_40_0" dir="l" state="m"/>
    <connection from=":D3_40" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_15" to="D3D2" fromLane="2" toLane="2" via=":D3_41_0" dir="l" state="m"/>
    <connection from=":D3_41" to="D3D2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D3_18" to="D3right3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_18" to="D3right3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D3_18" to="D3right3" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D3_21" to="D3top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_21" to="D3top3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_21" to="D3top3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D3_24" to="D3C3" fromLane="0" toLane="0" via=":D3_42_0" dir="l" state="m"/>
    <connection from=":D3_42" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_24" to="D3C3" fromLane="1" toLane="1" via=":D3_43_0" dir="l" state="m"/>
    <connection from=":D3_43" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_24" to="D3C3" fromLane="2" toLane="2" via=":D3_44_0" dir="l" state="m"/>
    <connection from=":D3_44" to="D3C3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":D3_27" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_27" to="D3D2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D3_27" to="D3D2" fromLane="2" toLane="2" dir="r" state="M"/>
    <connection from=":D3_30" to="D3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_30" to="D3right3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_30" to="D3right3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D3_33" to="D3top3" fromLane="0" toLane="0" via=":D3_45_0" dir="l" state="m"/>
    <connection from=":D3_45" to="D3top3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_33" to="D3top3" fromLane="1" toLane="1" via=":D3_46_0" dir="l" state="m"/>
    <connection from=":D3_46" to="D3top3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_33" to="D3top3" fromLane="2" toLane="2" via=":D3_47_0" dir="l" state="m"/>
    <connection from=":D3_47" to="D3top3" fromLane="0" toLane="2" dir="l" state="M"/>

</net>
