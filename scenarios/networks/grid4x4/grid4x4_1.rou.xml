<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on Sun May 23 17:01:28 2021 by Eclipse SUMO duarouter Version 1.9.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="grid4x4.net.xml"/>
        <route-files value="./trips/grid4x4_1.trips.xml"/>
    </input>

    <output>
        <output-file value="./routes/grid4x4_1.rou.xml"/>
        <alternatives-output value="./routes/grid4x4_1.rou.alt.xml"/>
    </output>

</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="0" depart="0.00">
        <route edges="top3D3 D3D2 D2C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1" depart="9.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2" depart="14.00">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="3" depart="27.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="4" depart="34.00">
        <route edges="left2A2 A2B2 B2B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="5" depart="36.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="6" depart="38.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="7" depart="53.00">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="8" depart="57.00">
        <route edges="top2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="9" depart="61.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="10" depart="62.00">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="11" depart="70.00">
        <route edges="left1A1 A1B1 B1B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="12" depart="74.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="13" depart="76.00">
        <route edges="right1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="14" depart="77.00">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="15" depart="79.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="16" depart="84.00">
        <route edges="left2A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="17" depart="85.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="18" depart="87.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="19" depart="90.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="20" depart="98.00">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="21" depart="101.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="22" depart="104.00">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="23" depart="106.00">
        <route edges="bottom2C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="24" depart="110.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="25" depart="111.00">
        <route edges="right3D3 D3top3"/>
    </vehicle>
    <vehicle id="26" depart="111.00">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="27" depart="114.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="28" depart="117.00">
        <route edges="top0A3 A3A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="29" depart="118.00">
        <route edges="right2D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="30" depart="137.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="31" depart="138.00">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="32" depart="139.00">
        <route edges="top2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="33" depart="139.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="34" depart="143.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="35" depart="146.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="36" depart="154.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="37" depart="155.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="38" depart="169.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="39" depart="173.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="40" depart="175.00">
        <route edges="right0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="41" depart="176.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="42" depart="178.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="43" depart="186.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="44" depart="197.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="45" depart="204.00">
        <route edges="bottom1B0 B0B1 B1C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="46" depart="211.00">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="47" depart="212.00">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="48" depart="218.00">
        <route edges="top2C3 C3C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="49" depart="220.00">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="50" depart="222.00">
        <route edges="top2C3 C3C2 C2B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="51" depart="228.00">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="52" depart="229.00">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="53" depart="231.00">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="54" depart="236.00">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="55" depart="257.00">
        <route edges="left3A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="56" depart="259.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="57" depart="268.00">
        <route edges="bottom3D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="58" depart="275.00">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="59" depart="276.00">
        <route edges="top2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="60" depart="278.00">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="61" depart="279.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="62" depart="283.00">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="63" depart="285.00">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="64" depart="286.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="65" depart="294.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="66" depart="297.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="67" depart="302.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="68" depart="307.00">
        <route edges="bottom2C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="69" depart="310.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="70" depart="320.00">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="71" depart="324.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="72" depart="327.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="73" depart="329.00">
        <route edges="bottom3D0 D0C0 C0C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="74" depart="330.00">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="75" depart="349.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="76" depart="359.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="77" depart="377.00">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="78" depart="379.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="79" depart="380.00">
        <route edges="right0D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="80" depart="388.00">
        <route edges="top1B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="81" depart="391.00">
        <route edges="right0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="82" depart="397.00">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="83" depart="400.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="84" depart="402.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="85" depart="406.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="86" depart="407.00">
        <route edges="right1D1 D1C1 C1C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="87" depart="408.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="88" depart="409.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="89" depart="419.00">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="90" depart="421.00">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="91" depart="423.00">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="92" depart="426.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="93" depart="428.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="94" depart="430.00">
        <route edges="right0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="95" depart="431.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="96" depart="436.00">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="97" depart="442.00">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="98" depart="442.00">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="99" depart="443.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="100" depart="452.00">
        <route edges="top3D3 D3right3"/>
    </vehicle>
    <vehicle id="101" depart="453.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="102" depart="465.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="103" depart="466.00">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="104" depart="466.00">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="105" depart="467.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="106" depart="470.00">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="107" depart="472.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="108" depart="473.00">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="109" depart="474.00">
        <route edges="right2D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="110" depart="482.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="111" depart="487.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="112" depart="487.00">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="113" depart="490.00">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="114" depart="494.00">
        <route edges="left3A3 A3B3 B3B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="115" depart="502.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="116" depart="503.00">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="117" depart="507.00">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="118" depart="514.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="119" depart="525.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="120" depart="526.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="121" depart="531.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="122" depart="534.00">
        <route edges="right0D0 D0C0 C0C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="123" depart="534.00">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="124" depart="538.00">
        <route edges="right3D3 D3C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="125" depart="546.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="126" depart="546.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="127" depart="548.00">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="128" depart="549.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="129" depart="552.00">
        <route edges="right2D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="130" depart="555.00">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="131" depart="564.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="132" depart="565.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="133" depart="570.00">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="134" depart="572.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="135" depart="579.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="136" depart="580.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="137" depart="581.00">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="138" depart="582.00">
        <route edges="right0D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="139" depart="583.00">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="140" depart="590.00">
        <route edges="left1A1 A1B1 B1B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="141" depart="601.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="142" depart="603.00">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="143" depart="603.00">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="144" depart="611.00">
        <route edges="bottom1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="145" depart="616.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="146" depart="619.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="147" depart="621.00">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="148" depart="622.00">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="149" depart="637.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="150" depart="637.00">
        <route edges="left2A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="151" depart="639.00">
        <route edges="right3D3 D3C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="152" depart="644.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="153" depart="647.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="154" depart="651.00">
        <route edges="bottom2C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="155" depart="656.00">
        <route edges="left3A3 A3B3 B3B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="156" depart="663.00">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="157" depart="665.00">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="158" depart="667.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="159" depart="672.00">
        <route edges="top2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="160" depart="680.00">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="161" depart="683.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="162" depart="694.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="163" depart="694.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="164" depart="705.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="165" depart="706.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="166" depart="728.00">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="167" depart="730.00">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="168" depart="733.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="169" depart="736.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="170" depart="737.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="171" depart="741.00">
        <route edges="left2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="172" depart="745.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="173" depart="747.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="174" depart="751.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="175" depart="754.00">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="176" depart="755.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="177" depart="755.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="178" depart="759.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="179" depart="760.00">
        <route edges="left2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="180" depart="762.00">
        <route edges="top2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="181" depart="766.00">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="182" depart="766.00">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="183" depart="773.00">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="184" depart="773.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="185" depart="775.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="186" depart="782.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="187" depart="792.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="188" depart="793.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="189" depart="794.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="190" depart="801.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="191" depart="802.00">
        <route edges="left3A3 A3B3 B3B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="192" depart="803.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="193" depart="806.00">
        <route edges="right2D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="194" depart="807.00">
        <route edges="right2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="195" depart="808.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="196" depart="818.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="197" depart="818.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="198" depart="819.00">
        <route edges="right2D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="199" depart="819.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="200" depart="824.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="201" depart="829.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="202" depart="836.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="203" depart="841.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="204" depart="845.00">
        <route edges="bottom2C0 C0C1 C1D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="205" depart="847.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="206" depart="852.00">
        <route edges="right2D2 D2C2 C2C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="207" depart="855.00">
        <route edges="top3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="208" depart="859.00">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="209" depart="860.00">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="210" depart="861.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="211" depart="862.00">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="212" depart="864.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="213" depart="870.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="214" depart="875.00">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="215" depart="875.00">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="216" depart="876.00">
        <route edges="right0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="217" depart="882.00">
        <route edges="bottom2C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="218" depart="885.00">
        <route edges="right3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="219" depart="891.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="220" depart="891.00">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="221" depart="893.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="222" depart="896.00">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="223" depart="897.00">
        <route edges="right1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="224" depart="901.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="225" depart="902.00">
        <route edges="right0D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="226" depart="912.00">
        <route edges="left1A1 A1B1 B1B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="227" depart="917.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="228" depart="919.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="229" depart="921.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="230" depart="923.00">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="231" depart="925.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="232" depart="925.00">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="233" depart="927.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="234" depart="929.00">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="235" depart="930.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="236" depart="932.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="237" depart="933.00">
        <route edges="top1B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="238" depart="934.00">
        <route edges="bottom2C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="239" depart="937.00">
        <route edges="top1B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="240" depart="939.00">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="241" depart="943.00">
        <route edges="bottom2C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="242" depart="948.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="243" depart="949.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="244" depart="956.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="245" depart="959.00">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="246" depart="965.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="247" depart="966.00">
        <route edges="bottom2C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="248" depart="970.00">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="249" depart="971.00">
        <route edges="left0A0 A0A1 A1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="250" depart="977.00">
        <route edges="top1B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="251" depart="977.00">
        <route edges="bottom3D0 D0C0 C0C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="252" depart="977.00">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="253" depart="987.00">
        <route edges="left3A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="254" depart="990.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="255" depart="992.00">
        <route edges="right2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="256" depart="1000.00">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="257" depart="1000.00">
        <route edges="top2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="258" depart="1002.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="259" depart="1005.00">
        <route edges="right3D3 D3D2 D2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="260" depart="1007.00">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="261" depart="1008.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="262" depart="1008.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="263" depart="1015.00">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="264" depart="1016.00">
        <route edges="right0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="265" depart="1016.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="266" depart="1017.00">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="267" depart="1018.00">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="268" depart="1023.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="269" depart="1026.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="270" depart="1028.00">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="271" depart="1029.00">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="272" depart="1031.00">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="273" depart="1039.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="274" depart="1040.00">
        <route edges="right0D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="275" depart="1042.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="276" depart="1043.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="277" depart="1044.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="278" depart="1049.00">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="279" depart="1053.00">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="280" depart="1054.00">
        <route edges="top3D3 D3right3"/>
    </vehicle>
    <vehicle id="281" depart="1054.00">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="282" depart="1056.00">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="283" depart="1060.00">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="284" depart="1067.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="285" depart="1068.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="286" depart="1069.00">
        <route edges="top2C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="287" depart="1071.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="288" depart="1072.00">
        <route edges="right0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="289" depart="1075.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="290" depart="1077.00">
        <route edges="top0A3 A3A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="291" depart="1079.00">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="292" depart="1080.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="293" depart="1086.00">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="294" depart="1086.00">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="295" depart="1086.00">
        <route edges="right2D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="296" depart="1092.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="297" depart="1095.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="298" depart="1095.00">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="299" depart="1102.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="300" depart="1109.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="301" depart="1116.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="302" depart="1124.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="303" depart="1126.00">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="304" depart="1126.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="305" depart="1127.00">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="306" depart="1128.00">
        <route edges="top3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="307" depart="1130.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="308" depart="1130.00">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="309" depart="1132.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="310" depart="1133.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="311" depart="1138.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="312" depart="1143.00">
        <route edges="left2A2 A2B2 B2B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="313" depart="1145.00">
        <route edges="top1B3 B3B2 B2A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="314" depart="1145.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="315" depart="1150.00">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="316" depart="1151.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="317" depart="1152.00">
        <route edges="bottom2C0 C0C1 C1D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="318" depart="1157.00">
        <route edges="top3D3 D3D2 D2C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="319" depart="1158.00">
        <route edges="right2D2 D2C2 C2C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="320" depart="1158.00">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="321" depart="1159.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="322" depart="1160.00">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="323" depart="1162.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="324" depart="1164.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="325" depart="1175.00">
        <route edges="right2D2 D2C2 C2C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="326" depart="1175.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="327" depart="1176.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="328" depart="1178.00">
        <route edges="right0D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="329" depart="1180.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="330" depart="1182.00">
        <route edges="bottom1B0 B0B1 B1C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="331" depart="1184.00">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="332" depart="1187.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="333" depart="1192.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="334" depart="1193.00">
        <route edges="left2A2 A2B2 B2B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="335" depart="1195.00">
        <route edges="left0A0 A0A1 A1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="336" depart="1197.00">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="337" depart="1198.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="338" depart="1198.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="339" depart="1203.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="340" depart="1203.00">
        <route edges="right2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="341" depart="1203.00">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="342" depart="1204.00">
        <route edges="top1B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="343" depart="1210.00">
        <route edges="left2A2 A2B2 B2B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="344" depart="1213.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="345" depart="1213.00">
        <route edges="top2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="346" depart="1215.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="347" depart="1217.00">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="348" depart="1218.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="349" depart="1218.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="350" depart="1219.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="351" depart="1223.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="352" depart="1225.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="353" depart="1227.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="354" depart="1228.00">
        <route edges="left1A1 A1B1 B1B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="355" depart="1229.00">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="356" depart="1239.00">
        <route edges="right3D3 D3top3"/>
    </vehicle>
    <vehicle id="357" depart="1242.00">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="358" depart="1243.00">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="359" depart="1247.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="360" depart="1248.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="361" depart="1253.00">
        <route edges="top0A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="362" depart="1258.00">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="363" depart="1259.00">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="364" depart="1261.00">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="365" depart="1264.00">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="366" depart="1269.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="367" depart="1271.00">
        <route edges="right1D1 D1C1 C1C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="368" depart="1271.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="369" depart="1272.00">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="370" depart="1274.00">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="371" depart="1275.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="372" depart="1276.00">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="373" depart="1276.00">
        <route edges="left3A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="374" depart="1280.00">
        <route edges="bottom3D0 D0D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="375" depart="1285.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="376" depart="1286.00">
        <route edges="bottom3D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="377" depart="1287.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="378" depart="1288.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="379" depart="1288.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="380" depart="1289.00">
        <route edges="left3A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="381" depart="1290.00">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="382" depart="1290.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="383" depart="1291.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="384" depart="1296.00">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="385" depart="1297.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="386" depart="1305.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="387" depart="1306.00">
        <route edges="top1B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="388" depart="1309.00">
        <route edges="top0A3 A3A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="389" depart="1310.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="390" depart="1311.00">
        <route edges="right3D3 D3top3"/>
    </vehicle>
    <vehicle id="391" depart="1312.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="392" depart="1314.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="393" depart="1318.00">
        <route edges="top1B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="394" depart="1319.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="395" depart="1321.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="396" depart="1321.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="397" depart="1321.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="398" depart="1322.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="399" depart="1324.00">
        <route edges="left3A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="400" depart="1326.00">
        <route edges="left2A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="401" depart="1328.00">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="402" depart="1328.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="403" depart="1332.00">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="404" depart="1336.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="405" depart="1342.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="406" depart="1343.00">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="407" depart="1345.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="408" depart="1346.00">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="409" depart="1347.00">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="410" depart="1349.00">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="411" depart="1349.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="412" depart="1349.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="413" depart="1350.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="414" depart="1359.00">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="415" depart="1363.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="416" depart="1364.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="417" depart="1372.00">
        <route edges="left3A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="418" depart="1374.00">
        <route edges="right1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="419" depart="1382.00">
        <route edges="top1B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="420" depart="1383.00">
        <route edges="top1B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="421" depart="1384.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="422" depart="1385.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="423" depart="1386.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="424" depart="1387.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="425" depart="1391.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="426" depart="1392.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="427" depart="1392.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="428" depart="1393.00">
        <route edges="top0A3 A3A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="429" depart="1394.00">
        <route edges="top1B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="430" depart="1395.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="431" depart="1399.00">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="432" depart="1401.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="433" depart="1409.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="434" depart="1411.00">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="435" depart="1414.00">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="436" depart="1414.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="437" depart="1416.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="438" depart="1416.00">
        <route edges="left2A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="439" depart="1420.00">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="440" depart="1427.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="441" depart="1430.00">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="442" depart="1430.00">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="443" depart="1435.00">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="444" depart="1437.00">
        <route edges="right3D3 D3D2 D2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="445" depart="1440.00">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="446" depart="1441.00">
        <route edges="right1D1 D1C1 C1C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="447" depart="1442.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="448" depart="1446.00">
        <route edges="bottom3D0 D0D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="449" depart="1446.00">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="450" depart="1447.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="451" depart="1450.00">
        <route edges="left2A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="452" depart="1452.00">
        <route edges="left3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="453" depart="1452.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="454" depart="1453.00">
        <route edges="bottom3D0 D0right0"/>
    </vehicle>
    <vehicle id="455" depart="1456.00">
        <route edges="top2C3 C3C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="456" depart="1457.00">
        <route edges="bottom1B0 B0B1 B1C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="457" depart="1461.00">
        <route edges="bottom2C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="458" depart="1466.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="459" depart="1467.00">
        <route edges="top2C3 C3C2 C2B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="460" depart="1468.00">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="461" depart="1471.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="462" depart="1472.00">
        <route edges="bottom3D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="463" depart="1473.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="464" depart="1476.00">
        <route edges="right3D3 D3top3"/>
    </vehicle>
    <vehicle id="465" depart="1477.00">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="466" depart="1482.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="467" depart="1484.00">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="468" depart="1485.00">
        <route edges="top1B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="469" depart="1485.00">
        <route edges="bottom2C0 C0C1 C1D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="470" depart="1485.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="471" depart="1486.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="472" depart="1487.00">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="473" depart="1490.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="474" depart="1491.00">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="475" depart="1492.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="476" depart="1493.00">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="477" depart="1494.00">
        <route edges="top0A3 A3A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="478" depart="1496.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="479" depart="1498.00">
        <route edges="left3A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="480" depart="1499.00">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="481" depart="1499.00">
        <route edges="top2C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="482" depart="1500.00">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="483" depart="1500.00">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="484" depart="1502.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="485" depart="1503.00">
        <route edges="top1B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="486" depart="1504.00">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="487" depart="1506.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="488" depart="1506.00">
        <route edges="top3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="489" depart="1507.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="490" depart="1508.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="491" depart="1512.00">
        <route edges="left2A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="492" depart="1512.00">
        <route edges="left3A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="493" depart="1517.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="494" depart="1522.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="495" depart="1523.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="496" depart="1525.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="497" depart="1527.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="498" depart="1529.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="499" depart="1530.00">
        <route edges="right2D2 D2C2 C2C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="500" depart="1532.00">
        <route edges="right2D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="501" depart="1533.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="502" depart="1533.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="503" depart="1534.00">
        <route edges="right0D0 D0C0 C0C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="504" depart="1536.00">
        <route edges="right2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="505" depart="1537.00">
        <route edges="right0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="506" depart="1538.00">
        <route edges="right1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="507" depart="1539.00">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="508" depart="1540.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="509" depart="1540.00">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="510" depart="1540.00">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="511" depart="1544.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="512" depart="1545.00">
        <route edges="right1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="513" depart="1546.00">
        <route edges="left1A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="514" depart="1547.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="515" depart="1548.00">
        <route edges="right2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="516" depart="1549.00">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="517" depart="1550.00">
        <route edges="top0A3 A3B3 B3B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="518" depart="1553.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="519" depart="1554.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="520" depart="1555.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="521" depart="1555.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="522" depart="1556.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="523" depart="1558.00">
        <route edges="right1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="524" depart="1559.00">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="525" depart="1560.00">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="526" depart="1561.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="527" depart="1565.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="528" depart="1565.00">
        <route edges="left2A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="529" depart="1566.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="530" depart="1570.00">
        <route edges="top0A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="531" depart="1570.00">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="532" depart="1571.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="533" depart="1574.00">
        <route edges="bottom2C0 C0C1 C1D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="534" depart="1575.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="535" depart="1577.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="536" depart="1578.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="537" depart="1580.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="538" depart="1581.00">
        <route edges="right2D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="539" depart="1585.00">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="540" depart="1587.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="541" depart="1589.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="542" depart="1589.00">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="543" depart="1590.00">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="544" depart="1591.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="545" depart="1592.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="546" depart="1592.00">
        <route edges="top1B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="547" depart="1592.00">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="548" depart="1596.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="549" depart="1600.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="550" depart="1600.00">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="551" depart="1601.00">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="552" depart="1601.00">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="553" depart="1602.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="554" depart="1602.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="555" depart="1602.00">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="556" depart="1604.00">
        <route edges="left1A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="557" depart="1606.00">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="558" depart="1606.00">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="559" depart="1606.00">
        <route edges="bottom3D0 D0C0 C0C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="560" depart="1608.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="561" depart="1611.00">
        <route edges="bottom2C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="562" depart="1611.00">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="563" depart="1612.00">
        <route edges="bottom0A0 A0A1 A1B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="564" depart="1614.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="565" depart="1615.00">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="566" depart="1624.00">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="567" depart="1627.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="568" depart="1630.00">
        <route edges="bottom2C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="569" depart="1632.00">
        <route edges="right3D3 D3C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="570" depart="1632.00">
        <route edges="bottom2C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="571" depart="1632.00">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="572" depart="1634.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="573" depart="1638.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="574" depart="1647.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="575" depart="1648.00">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="576" depart="1648.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="577" depart="1649.00">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="578" depart="1650.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="579" depart="1650.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="580" depart="1652.00">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="581" depart="1652.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="582" depart="1652.00">
        <route edges="right1D1 D1C1 C1C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="583" depart="1653.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="584" depart="1654.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="585" depart="1655.00">
        <route edges="left3A3 A3top0"/>
    </vehicle>
    <vehicle id="586" depart="1657.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="587" depart="1657.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="588" depart="1658.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="589" depart="1658.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="590" depart="1658.00">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="591" depart="1660.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="592" depart="1661.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="593" depart="1661.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="594" depart="1662.00">
        <route edges="top2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="595" depart="1664.00">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="596" depart="1664.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="597" depart="1667.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="598" depart="1667.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="599" depart="1668.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="600" depart="1671.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="601" depart="1674.00">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="602" depart="1675.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="603" depart="1677.00">
        <route edges="top1B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="604" depart="1680.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="605" depart="1680.00">
        <route edges="left1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="606" depart="1681.00">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="607" depart="1681.00">
        <route edges="top3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="608" depart="1681.00">
        <route edges="left2A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="609" depart="1682.00">
        <route edges="left3A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="610" depart="1682.00">
        <route edges="right2D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="611" depart="1684.00">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="612" depart="1685.00">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="613" depart="1686.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="614" depart="1689.00">
        <route edges="right1D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="615" depart="1690.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="616" depart="1693.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="617" depart="1693.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="618" depart="1695.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="619" depart="1696.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="620" depart="1698.00">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="621" depart="1698.00">
        <route edges="top2C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="622" depart="1698.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="623" depart="1700.00">
        <route edges="bottom3D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="624" depart="1705.00">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="625" depart="1706.00">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="626" depart="1707.00">
        <route edges="right2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="627" depart="1708.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="628" depart="1710.00">
        <route edges="bottom2C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="629" depart="1710.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="630" depart="1711.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="631" depart="1711.00">
        <route edges="left1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="632" depart="1711.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="633" depart="1712.00">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="634" depart="1715.00">
        <route edges="top1B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="635" depart="1717.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="636" depart="1719.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="637" depart="1722.00">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="638" depart="1725.00">
        <route edges="bottom2C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="639" depart="1725.00">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="640" depart="1726.00">
        <route edges="top0A3 A3B3 B3B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="641" depart="1726.00">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="642" depart="1726.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="643" depart="1727.00">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="644" depart="1729.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="645" depart="1729.00">
        <route edges="top3D3 D3right3"/>
    </vehicle>
    <vehicle id="646" depart="1731.00">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="647" depart="1731.00">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="648" depart="1733.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="649" depart="1734.00">
        <route edges="top2C3 C3C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="650" depart="1735.00">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="651" depart="1735.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="652" depart="1737.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="653" depart="1737.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="654" depart="1739.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="655" depart="1741.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="656" depart="1743.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="657" depart="1743.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="658" depart="1745.00">
        <route edges="right0D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="659" depart="1746.00">
        <route edges="bottom3D0 D0D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="660" depart="1747.00">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="661" depart="1749.00">
        <route edges="left0A0 A0A1 A1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="662" depart="1753.00">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="663" depart="1753.00">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="664" depart="1754.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="665" depart="1755.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="666" depart="1757.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="667" depart="1759.00">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="668" depart="1760.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="669" depart="1762.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="670" depart="1762.00">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="671" depart="1764.00">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="672" depart="1766.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="673" depart="1767.00">
        <route edges="left1A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="674" depart="1767.00">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="675" depart="1769.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="676" depart="1771.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="677" depart="1771.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="678" depart="1772.00">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="679" depart="1772.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="680" depart="1773.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="681" depart="1774.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="682" depart="1775.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="683" depart="1777.00">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="684" depart="1778.00">
        <route edges="left3A3 A3B3 B3B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="685" depart="1779.00">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="686" depart="1780.00">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="687" depart="1781.00">
        <route edges="top2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="688" depart="1782.00">
        <route edges="right2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="689" depart="1782.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="690" depart="1783.00">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="691" depart="1783.00">
        <route edges="left3A3 A3top0"/>
    </vehicle>
    <vehicle id="692" depart="1784.00">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="693" depart="1784.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="694" depart="1785.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="695" depart="1786.00">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="696" depart="1787.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="697" depart="1788.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="698" depart="1789.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="699" depart="1791.00">
        <route edges="right0D0 D0C0 C0C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="700" depart="1792.00">
        <route edges="right0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="701" depart="1794.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="702" depart="1795.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="703" depart="1797.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="704" depart="1797.00">
        <route edges="top2C3 C3C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="705" depart="1797.00">
        <route edges="bottom0A0 A0A1 A1B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="706" depart="1798.00">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="707" depart="1798.00">
        <route edges="right1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="708" depart="1801.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="709" depart="1801.00">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="710" depart="1801.00">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="711" depart="1801.00">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="712" depart="1802.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="713" depart="1802.00">
        <route edges="left1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="714" depart="1803.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="715" depart="1803.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="716" depart="1804.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="717" depart="1804.00">
        <route edges="left0A0 A0A1 A1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="718" depart="1804.00">
        <route edges="top3D3 D3right3"/>
    </vehicle>
    <vehicle id="719" depart="1805.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="720" depart="1805.00">
        <route edges="bottom2C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="721" depart="1806.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="722" depart="1806.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="723" depart="1807.00">
        <route edges="top2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="724" depart="1809.00">
        <route edges="bottom2C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="725" depart="1812.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="726" depart="1812.00">
        <route edges="left3A3 A3B3 B3B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="727" depart="1813.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="728" depart="1814.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="729" depart="1814.00">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="730" depart="1815.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="731" depart="1815.00">
        <route edges="right2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="732" depart="1815.00">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="733" depart="1816.00">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="734" depart="1816.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="735" depart="1816.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="736" depart="1816.00">
        <route edges="right2D2 D2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="737" depart="1818.00">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="738" depart="1819.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="739" depart="1821.00">
        <route edges="top2C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="740" depart="1823.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="741" depart="1823.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="742" depart="1824.00">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="743" depart="1825.00">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="744" depart="1825.00">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="745" depart="1826.00">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="746" depart="1826.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="747" depart="1827.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="748" depart="1829.00">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="749" depart="1829.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="750" depart="1831.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="751" depart="1832.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="752" depart="1833.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="753" depart="1833.00">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="754" depart="1834.00">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="755" depart="1835.00">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="756" depart="1836.00">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="757" depart="1836.00">
        <route edges="right0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="758" depart="1839.00">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="759" depart="1839.00">
        <route edges="top2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="760" depart="1840.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="761" depart="1840.00">
        <route edges="left1A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="762" depart="1841.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="763" depart="1843.00">
        <route edges="left2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="764" depart="1843.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="765" depart="1845.00">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="766" depart="1847.00">
        <route edges="top3D3 D3right3"/>
    </vehicle>
    <vehicle id="767" depart="1848.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="768" depart="1848.00">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="769" depart="1849.00">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="770" depart="1849.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="771" depart="1852.00">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="772" depart="1852.00">
        <route edges="left1A1 A1B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="773" depart="1852.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="774" depart="1853.00">
        <route edges="bottom3D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="775" depart="1853.00">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="776" depart="1857.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="777" depart="1857.00">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="778" depart="1859.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="779" depart="1859.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="780" depart="1860.00">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="781" depart="1861.00">
        <route edges="bottom1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="782" depart="1862.00">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="783" depart="1863.00">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="784" depart="1866.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="785" depart="1867.00">
        <route edges="top2C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="786" depart="1869.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="787" depart="1869.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="788" depart="1870.00">
        <route edges="left2A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="789" depart="1871.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="790" depart="1871.00">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="791" depart="1872.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="792" depart="1872.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="793" depart="1872.00">
        <route edges="left3A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="794" depart="1873.00">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="795" depart="1873.00">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="796" depart="1873.00">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="797" depart="1874.00">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="798" depart="1875.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="799" depart="1877.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="800" depart="1877.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="801" depart="1878.00">
        <route edges="top1B3 B3B2 B2A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="802" depart="1879.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="803" depart="1880.00">
        <route edges="right3D3 D3top3"/>
    </vehicle>
    <vehicle id="804" depart="1880.00">
        <route edges="top3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="805" depart="1881.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="806" depart="1882.00">
        <route edges="right2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="807" depart="1884.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="808" depart="1886.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="809" depart="1886.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="810" depart="1887.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="811" depart="1887.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="812" depart="1889.00">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="813" depart="1889.00">
        <route edges="top1B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="814" depart="1890.00">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="815" depart="1891.00">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="816" depart="1892.00">
        <route edges="right1D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="817" depart="1893.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="818" depart="1893.00">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="819" depart="1895.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="820" depart="1897.00">
        <route edges="right3D3 D3top3"/>
    </vehicle>
    <vehicle id="821" depart="1899.00">
        <route edges="left2A2 A2B2 B2B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="822" depart="1899.00">
        <route edges="right1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="823" depart="1900.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="824" depart="1901.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="825" depart="1901.00">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="826" depart="1903.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="827" depart="1903.00">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="828" depart="1904.00">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="829" depart="1906.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="830" depart="1907.00">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="831" depart="1908.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="832" depart="1910.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="833" depart="1911.00">
        <route edges="right0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="834" depart="1914.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="835" depart="1915.00">
        <route edges="bottom2C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="836" depart="1915.00">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="837" depart="1916.00">
        <route edges="right2D2 D2C2 C2C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="838" depart="1917.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="839" depart="1917.00">
        <route edges="top1B3 B3B2 B2A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="840" depart="1918.00">
        <route edges="top3D3 D3right3"/>
    </vehicle>
    <vehicle id="841" depart="1918.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="842" depart="1919.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="843" depart="1921.00">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="844" depart="1922.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="845" depart="1924.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="846" depart="1924.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="847" depart="1925.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="848" depart="1926.00">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="849" depart="1928.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="850" depart="1928.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="851" depart="1929.00">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="852" depart="1930.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="853" depart="1932.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="854" depart="1933.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="855" depart="1935.00">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="856" depart="1936.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="857" depart="1936.00">
        <route edges="right0D0 D0C0 C0C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="858" depart="1937.00">
        <route edges="top0A3 A3B3 B3B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="859" depart="1939.00">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="860" depart="1940.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="861" depart="1941.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="862" depart="1944.00">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="863" depart="1944.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="864" depart="1947.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="865" depart="1949.00">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="866" depart="1952.00">
        <route edges="bottom1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="867" depart="1953.00">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="868" depart="1955.00">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="869" depart="1957.00">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="870" depart="1962.00">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="871" depart="1962.00">
        <route edges="right2D2 D2C2 C2C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="872" depart="1962.00">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="873" depart="1965.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="874" depart="1966.00">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="875" depart="1966.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="876" depart="1967.00">
        <route edges="right2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="877" depart="1968.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="878" depart="1969.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="879" depart="1971.00">
        <route edges="left1A1 A1B1 B1B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="880" depart="1972.00">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="881" depart="1973.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="882" depart="1973.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="883" depart="1974.00">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="884" depart="1975.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="885" depart="1975.00">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="886" depart="1978.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="887" depart="1979.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="888" depart="1981.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="889" depart="1982.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="890" depart="1983.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="891" depart="1986.00">
        <route edges="bottom1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="892" depart="1987.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="893" depart="1988.00">
        <route edges="left1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="894" depart="1988.00">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="895" depart="1989.00">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="896" depart="1989.00">
        <route edges="bottom2C0 C0C1 C1D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="897" depart="1990.00">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="898" depart="1991.00">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="899" depart="1991.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="900" depart="1992.00">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="901" depart="1994.00">
        <route edges="top3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="902" depart="1995.00">
        <route edges="left3A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="903" depart="1995.00">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="904" depart="1996.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="905" depart="1999.00">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="906" depart="1999.00">
        <route edges="right3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="907" depart="2002.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="908" depart="2003.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="909" depart="2003.00">
        <route edges="top3D3 D3D2 D2C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="910" depart="2004.00">
        <route edges="bottom2C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="911" depart="2004.00">
        <route edges="top1B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="912" depart="2006.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="913" depart="2007.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="914" depart="2009.00">
        <route edges="right0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="915" depart="2009.00">
        <route edges="top2C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="916" depart="2010.00">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="917" depart="2011.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="918" depart="2013.00">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="919" depart="2014.00">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="920" depart="2017.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="921" depart="2018.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="922" depart="2018.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="923" depart="2018.00">
        <route edges="right3D3 D3D2 D2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="924" depart="2019.00">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="925" depart="2022.00">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="926" depart="2022.00">
        <route edges="right0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="927" depart="2023.00">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="928" depart="2024.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="929" depart="2028.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="930" depart="2029.00">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="931" depart="2030.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="932" depart="2030.00">
        <route edges="right3D3 D3C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="933" depart="2032.00">
        <route edges="top3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="934" depart="2034.00">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="935" depart="2034.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="936" depart="2035.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="937" depart="2035.00">
        <route edges="right0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="938" depart="2036.00">
        <route edges="bottom3D0 D0C0 C0C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="939" depart="2036.00">
        <route edges="right1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="940" depart="2038.00">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="941" depart="2038.00">
        <route edges="left2A2 A2B2 B2B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="942" depart="2038.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="943" depart="2041.00">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="944" depart="2042.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="945" depart="2043.00">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="946" depart="2043.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="947" depart="2044.00">
        <route edges="right0D0 D0C0 C0C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="948" depart="2045.00">
        <route edges="right1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="949" depart="2046.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="950" depart="2046.00">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="951" depart="2048.00">
        <route edges="right3D3 D3D2 D2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="952" depart="2048.00">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="953" depart="2049.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="954" depart="2049.00">
        <route edges="left1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="955" depart="2050.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="956" depart="2051.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="957" depart="2052.00">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="958" depart="2053.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="959" depart="2056.00">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="960" depart="2058.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="961" depart="2060.00">
        <route edges="left2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="962" depart="2067.00">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="963" depart="2071.00">
        <route edges="right2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="964" depart="2072.00">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="965" depart="2072.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="966" depart="2073.00">
        <route edges="top3D3 D3right3"/>
    </vehicle>
    <vehicle id="967" depart="2075.00">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="968" depart="2077.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="969" depart="2078.00">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="970" depart="2082.00">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="971" depart="2083.00">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="972" depart="2083.00">
        <route edges="bottom1B0 B0B1 B1C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="973" depart="2087.00">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="974" depart="2087.00">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="975" depart="2089.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="976" depart="2093.00">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="977" depart="2093.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="978" depart="2095.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="979" depart="2096.00">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="980" depart="2098.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="981" depart="2099.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="982" depart="2100.00">
        <route edges="right0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="983" depart="2100.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="984" depart="2104.00">
        <route edges="right3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="985" depart="2105.00">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="986" depart="2109.00">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="987" depart="2110.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="988" depart="2111.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="989" depart="2114.00">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="990" depart="2116.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="991" depart="2118.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="992" depart="2118.00">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="993" depart="2119.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="994" depart="2122.00">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="995" depart="2125.00">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="996" depart="2125.00">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="997" depart="2127.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="998" depart="2128.00">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="999" depart="2128.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1000" depart="2130.00">
        <route edges="left0A0 A0A1 A1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1001" depart="2131.00">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1002" depart="2133.00">
        <route edges="top1B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1003" depart="2134.00">
        <route edges="top0A3 A3A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1004" depart="2136.00">
        <route edges="bottom1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1005" depart="2140.00">
        <route edges="right0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1006" depart="2140.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1007" depart="2141.00">
        <route edges="left3A3 A3top0"/>
    </vehicle>
    <vehicle id="1008" depart="2146.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1009" depart="2148.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1010" depart="2156.00">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1011" depart="2157.00">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1012" depart="2157.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1013" depart="2158.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1014" depart="2158.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1015" depart="2159.00">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1016" depart="2160.00">
        <route edges="right1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1017" depart="2160.00">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1018" depart="2161.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1019" depart="2164.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1020" depart="2165.00">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1021" depart="2167.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1022" depart="2168.00">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1023" depart="2168.00">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1024" depart="2170.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1025" depart="2171.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1026" depart="2172.00">
        <route edges="right1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1027" depart="2172.00">
        <route edges="left2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1028" depart="2174.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1029" depart="2176.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1030" depart="2178.00">
        <route edges="top2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1031" depart="2178.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1032" depart="2179.00">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1033" depart="2180.00">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="1034" depart="2183.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1035" depart="2186.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1036" depart="2191.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1037" depart="2191.00">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1038" depart="2193.00">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1039" depart="2196.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1040" depart="2198.00">
        <route edges="top2C3 C3C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1041" depart="2199.00">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1042" depart="2204.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1043" depart="2206.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1044" depart="2208.00">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1045" depart="2214.00">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1046" depart="2216.00">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1047" depart="2220.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1048" depart="2221.00">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1049" depart="2221.00">
        <route edges="left2A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1050" depart="2222.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1051" depart="2226.00">
        <route edges="left2A2 A2B2 B2B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1052" depart="2226.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1053" depart="2227.00">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1054" depart="2228.00">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1055" depart="2229.00">
        <route edges="bottom2C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1056" depart="2232.00">
        <route edges="left3A3 A3top0"/>
    </vehicle>
    <vehicle id="1057" depart="2235.00">
        <route edges="right2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1058" depart="2235.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1059" depart="2241.00">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1060" depart="2244.00">
        <route edges="right0D0 D0C0 C0C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1061" depart="2247.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1062" depart="2248.00">
        <route edges="bottom3D0 D0right0"/>
    </vehicle>
    <vehicle id="1063" depart="2249.00">
        <route edges="top2C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1064" depart="2253.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1065" depart="2253.00">
        <route edges="top1B3 B3B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1066" depart="2256.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1067" depart="2256.00">
        <route edges="right3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1068" depart="2257.00">
        <route edges="left2A2 A2B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1069" depart="2264.00">
        <route edges="bottom3D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1070" depart="2265.00">
        <route edges="top1B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1071" depart="2270.00">
        <route edges="bottom3D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1072" depart="2273.00">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1073" depart="2273.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1074" depart="2275.00">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1075" depart="2277.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1076" depart="2278.00">
        <route edges="right2D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1077" depart="2279.00">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1078" depart="2284.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1079" depart="2292.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1080" depart="2293.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1081" depart="2294.00">
        <route edges="top1B3 B3B2 B2A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1082" depart="2295.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1083" depart="2296.00">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1084" depart="2297.00">
        <route edges="bottom3D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1085" depart="2297.00">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1086" depart="2303.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1087" depart="2303.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1088" depart="2304.00">
        <route edges="right0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1089" depart="2305.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1090" depart="2306.00">
        <route edges="top2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1091" depart="2307.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1092" depart="2308.00">
        <route edges="left3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="1093" depart="2308.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1094" depart="2310.00">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1095" depart="2313.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="1096" depart="2314.00">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1097" depart="2315.00">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1098" depart="2318.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1099" depart="2318.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1100" depart="2319.00">
        <route edges="right2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1101" depart="2320.00">
        <route edges="left1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1102" depart="2322.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1103" depart="2324.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1104" depart="2325.00">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1105" depart="2325.00">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1106" depart="2329.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1107" depart="2331.00">
        <route edges="bottom1B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1108" depart="2331.00">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1109" depart="2332.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1110" depart="2334.00">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1111" depart="2335.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1112" depart="2335.00">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1113" depart="2341.00">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1114" depart="2344.00">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1115" depart="2345.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1116" depart="2351.00">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1117" depart="2352.00">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1118" depart="2352.00">
        <route edges="right1D1 D1C1 C1C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1119" depart="2356.00">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1120" depart="2358.00">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1121" depart="2358.00">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1122" depart="2359.00">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1123" depart="2364.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="1124" depart="2365.00">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1125" depart="2367.00">
        <route edges="left3A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1126" depart="2375.00">
        <route edges="right2D2 D2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1127" depart="2376.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1128" depart="2376.00">
        <route edges="top1B3 B3B2 B2A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1129" depart="2384.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1130" depart="2385.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1131" depart="2385.00">
        <route edges="right0D0 D0C0 C0C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1132" depart="2386.00">
        <route edges="left0A0 A0A1 A1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1133" depart="2389.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1134" depart="2390.00">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1135" depart="2400.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1136" depart="2403.00">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1137" depart="2406.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1138" depart="2409.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1139" depart="2416.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1140" depart="2418.00">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1141" depart="2421.00">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1142" depart="2423.00">
        <route edges="right2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1143" depart="2424.00">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1144" depart="2435.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1145" depart="2437.00">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1146" depart="2443.00">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1147" depart="2444.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1148" depart="2445.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1149" depart="2446.00">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1150" depart="2447.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1151" depart="2449.00">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1152" depart="2452.00">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1153" depart="2453.00">
        <route edges="right0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1154" depart="2453.00">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1155" depart="2454.00">
        <route edges="bottom3D0 D0right0"/>
    </vehicle>
    <vehicle id="1156" depart="2466.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1157" depart="2467.00">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1158" depart="2470.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1159" depart="2470.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1160" depart="2474.00">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1161" depart="2475.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1162" depart="2477.00">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1163" depart="2478.00">
        <route edges="top2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1164" depart="2479.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1165" depart="2479.00">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1166" depart="2479.00">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1167" depart="2486.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1168" depart="2487.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1169" depart="2487.00">
        <route edges="bottom1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1170" depart="2491.00">
        <route edges="right3D3 D3C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1171" depart="2491.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1172" depart="2495.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1173" depart="2497.00">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1174" depart="2500.00">
        <route edges="right2D2 D2C2 C2C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1175" depart="2503.00">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1176" depart="2504.00">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1177" depart="2505.00">
        <route edges="top1B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1178" depart="2506.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1179" depart="2508.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1180" depart="2508.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1181" depart="2509.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1182" depart="2513.00">
        <route edges="top2C3 C3C2 C2B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1183" depart="2515.00">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1184" depart="2515.00">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1185" depart="2516.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1186" depart="2516.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1187" depart="2518.00">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1188" depart="2519.00">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1189" depart="2523.00">
        <route edges="bottom3D0 D0C0 C0C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1190" depart="2524.00">
        <route edges="top3D3 D3D2 D2C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1191" depart="2526.00">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1192" depart="2531.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1193" depart="2532.00">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1194" depart="2534.00">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1195" depart="2535.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1196" depart="2539.00">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1197" depart="2542.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1198" depart="2544.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1199" depart="2545.00">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1200" depart="2546.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1201" depart="2547.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1202" depart="2548.00">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1203" depart="2549.00">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="1204" depart="2549.00">
        <route edges="bottom0A0 A0A1 A1B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1205" depart="2550.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1206" depart="2553.00">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1207" depart="2556.00">
        <route edges="top3D3 D3D2 D2C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1208" depart="2558.00">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1209" depart="2560.00">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1210" depart="2560.00">
        <route edges="top1B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1211" depart="2562.00">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1212" depart="2563.00">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="1213" depart="2563.00">
        <route edges="right1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1214" depart="2570.00">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1215" depart="2577.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1216" depart="2580.00">
        <route edges="right1D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1217" depart="2588.00">
        <route edges="right2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1218" depart="2593.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1219" depart="2594.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1220" depart="2604.00">
        <route edges="top2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1221" depart="2605.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1222" depart="2606.00">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1223" depart="2610.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1224" depart="2611.00">
        <route edges="left2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1225" depart="2611.00">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1226" depart="2612.00">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1227" depart="2613.00">
        <route edges="bottom0A0 A0A1 A1B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1228" depart="2615.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1229" depart="2616.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1230" depart="2617.00">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1231" depart="2618.00">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1232" depart="2619.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1233" depart="2624.00">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1234" depart="2626.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1235" depart="2627.00">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1236" depart="2628.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1237" depart="2628.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1238" depart="2631.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1239" depart="2633.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="1240" depart="2640.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1241" depart="2642.00">
        <route edges="right3D3 D3D2 D2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1242" depart="2642.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="1243" depart="2644.00">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1244" depart="2646.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1245" depart="2648.00">
        <route edges="right0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1246" depart="2648.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1247" depart="2654.00">
        <route edges="right0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1248" depart="2655.00">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1249" depart="2660.00">
        <route edges="right0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1250" depart="2662.00">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1251" depart="2666.00">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1252" depart="2668.00">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1253" depart="2672.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1254" depart="2672.00">
        <route edges="right3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1255" depart="2676.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1256" depart="2676.00">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1257" depart="2680.00">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1258" depart="2684.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1259" depart="2686.00">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1260" depart="2690.00">
        <route edges="right0D0 D0C0 C0C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1261" depart="2694.00">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1262" depart="2695.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1263" depart="2696.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1264" depart="2705.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1265" depart="2706.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1266" depart="2710.00">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1267" depart="2714.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1268" depart="2716.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1269" depart="2717.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1270" depart="2718.00">
        <route edges="left0A0 A0A1 A1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1271" depart="2721.00">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1272" depart="2728.00">
        <route edges="top1B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1273" depart="2729.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1274" depart="2730.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1275" depart="2739.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1276" depart="2739.00">
        <route edges="bottom0A0 A0left0"/>
    </vehicle>
    <vehicle id="1277" depart="2741.00">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1278" depart="2744.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="1279" depart="2745.00">
        <route edges="right2D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1280" depart="2745.00">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1281" depart="2748.00">
        <route edges="bottom1B0 B0B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1282" depart="2749.00">
        <route edges="right0D0 D0C0 C0C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1283" depart="2756.00">
        <route edges="left1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1284" depart="2757.00">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1285" depart="2759.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1286" depart="2763.00">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1287" depart="2764.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1288" depart="2767.00">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1289" depart="2767.00">
        <route edges="right0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="1290" depart="2769.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1291" depart="2772.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1292" depart="2773.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1293" depart="2775.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1294" depart="2777.00">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1295" depart="2785.00">
        <route edges="left0A0 A0A1 A1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1296" depart="2800.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1297" depart="2801.00">
        <route edges="right2D2 D2C2 C2C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1298" depart="2804.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1299" depart="2808.00">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="1300" depart="2814.00">
        <route edges="top2C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1301" depart="2816.00">
        <route edges="left1A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1302" depart="2820.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1303" depart="2823.00">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1304" depart="2823.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1305" depart="2825.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1306" depart="2833.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1307" depart="2834.00">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="1308" depart="2837.00">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="1309" depart="2838.00">
        <route edges="left3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="1310" depart="2839.00">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1311" depart="2847.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1312" depart="2847.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1313" depart="2851.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1314" depart="2853.00">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="1315" depart="2854.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1316" depart="2854.00">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1317" depart="2858.00">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1318" depart="2860.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1319" depart="2861.00">
        <route edges="left2A2 A2B2 B2B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1320" depart="2862.00">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="1321" depart="2865.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1322" depart="2869.00">
        <route edges="left0A0 A0B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1323" depart="2881.00">
        <route edges="top2C3 C3C2 C2B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1324" depart="2882.00">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1325" depart="2888.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="1326" depart="2897.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1327" depart="2901.00">
        <route edges="bottom1B0 B0B1 B1C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1328" depart="2903.00">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1329" depart="2914.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1330" depart="2918.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1331" depart="2919.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1332" depart="2923.00">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1333" depart="2924.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1334" depart="2925.00">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1335" depart="2926.00">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1336" depart="2927.00">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1337" depart="2931.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1338" depart="2933.00">
        <route edges="right1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1339" depart="2933.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1340" depart="2940.00">
        <route edges="top2C3 C3C2 C2B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1341" depart="2942.00">
        <route edges="top2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1342" depart="2944.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1343" depart="2948.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="1344" depart="2951.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1345" depart="2952.00">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1346" depart="2961.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1347" depart="2969.00">
        <route edges="top1B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1348" depart="2969.00">
        <route edges="top2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1349" depart="2971.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1350" depart="2985.00">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1351" depart="2987.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1352" depart="2987.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1353" depart="2989.00">
        <route edges="bottom2C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1354" depart="2994.00">
        <route edges="left1A1 A1B1 B1B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1355" depart="2998.00">
        <route edges="bottom3D0 D0D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1356" depart="2998.00">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1357" depart="3002.00">
        <route edges="right0D0 D0C0 C0C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1358" depart="3003.00">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1359" depart="3013.00">
        <route edges="right1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1360" depart="3017.00">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1361" depart="3022.00">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1362" depart="3036.00">
        <route edges="bottom2C0 C0C1 C1D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1363" depart="3036.00">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1364" depart="3038.00">
        <route edges="right2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1365" depart="3044.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1366" depart="3051.00">
        <route edges="top2C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1367" depart="3068.00">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1368" depart="3074.00">
        <route edges="top1B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1369" depart="3076.00">
        <route edges="bottom2C0 C0C1 C1D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1370" depart="3077.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1371" depart="3079.00">
        <route edges="left2A2 A2B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1372" depart="3090.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1373" depart="3095.00">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1374" depart="3098.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1375" depart="3108.00">
        <route edges="right1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1376" depart="3109.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1377" depart="3112.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1378" depart="3113.00">
        <route edges="left0A0 A0A1 A1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1379" depart="3115.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1380" depart="3117.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1381" depart="3117.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1382" depart="3119.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1383" depart="3126.00">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1384" depart="3130.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1385" depart="3143.00">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1386" depart="3144.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1387" depart="3149.00">
        <route edges="right2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1388" depart="3153.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1389" depart="3157.00">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1390" depart="3167.00">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1391" depart="3170.00">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1392" depart="3170.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1393" depart="3174.00">
        <route edges="left1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1394" depart="3177.00">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1395" depart="3185.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1396" depart="3190.00">
        <route edges="left3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="1397" depart="3193.00">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1398" depart="3194.00">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1399" depart="3196.00">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1400" depart="3198.00">
        <route edges="left0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1401" depart="3203.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1402" depart="3207.00">
        <route edges="right2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1403" depart="3210.00">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1404" depart="3216.00">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1405" depart="3231.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1406" depart="3237.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1407" depart="3240.00">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1408" depart="3245.00">
        <route edges="top1B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1409" depart="3246.00">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1410" depart="3246.00">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1411" depart="3250.00">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1412" depart="3259.00">
        <route edges="top1B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1413" depart="3265.00">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1414" depart="3278.00">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1415" depart="3279.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1416" depart="3285.00">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1417" depart="3285.00">
        <route edges="top2C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1418" depart="3298.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1419" depart="3303.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1420" depart="3307.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1421" depart="3310.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1422" depart="3315.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="1423" depart="3315.00">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1424" depart="3316.00">
        <route edges="right0D0 D0C0 C0C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1425" depart="3318.00">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1426" depart="3324.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1427" depart="3324.00">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1428" depart="3326.00">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1429" depart="3330.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1430" depart="3331.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1431" depart="3334.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1432" depart="3345.00">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1433" depart="3354.00">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1434" depart="3358.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1435" depart="3360.00">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1436" depart="3365.00">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="1437" depart="3381.00">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1438" depart="3384.00">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1439" depart="3393.00">
        <route edges="left2A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1440" depart="3396.00">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1441" depart="3401.00">
        <route edges="left3A3 A3B3 B3B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1442" depart="3402.00">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1443" depart="3404.00">
        <route edges="right1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1444" depart="3406.00">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1445" depart="3413.00">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1446" depart="3415.00">
        <route edges="right1D1 D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1447" depart="3421.00">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1448" depart="3422.00">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1449" depart="3423.00">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1450" depart="3426.00">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1451" depart="3427.00">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1452" depart="3427.00">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1453" depart="3428.00">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1454" depart="3430.00">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1455" depart="3442.00">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1456" depart="3445.00">
        <route edges="bottom2C0 C0C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1457" depart="3451.00">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1458" depart="3456.00">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1459" depart="3463.00">
        <route edges="bottom0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1460" depart="3467.00">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1461" depart="3470.00">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1462" depart="3471.00">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1463" depart="3475.00">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1464" depart="3478.00">
        <route edges="bottom3D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1465" depart="3479.00">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1466" depart="3479.00">
        <route edges="bottom3D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1467" depart="3482.00">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1468" depart="3482.00">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="1469" depart="3483.00">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1470" depart="3486.00">
        <route edges="top0A3 A3left3"/>
    </vehicle>
    <vehicle id="1471" depart="3493.00">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1472" depart="3494.00">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
</routes>
