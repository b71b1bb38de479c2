<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 23:31:54 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="grid.nod.xml"/>
        <edge-files value="grid.edg.xml"/>
    </input>

    <output>
        <output-file value="grid.net.xml"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <junctions>
        <no-turnarounds.except-deadend value="true"/>
        <junctions.limit-turn-speed value="5.5"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-381324.51,-4898617.73" convBoundary="0.00,0.00,458.66,457.90" origBoundary="-76.486000,44.231200,-76.480358,44.235249" projParameter="+proj=utm +zone=18 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":n00_0" function="internal">
        <lane id=":n00_0_0" index="0" speed="8.96" length="18.06" shape="-4.68,14.62 -4.07,9.71 -2.04,6.17 1.43,4.01 6.31,3.22"/>
        <lane id=":n00_0_1" index="1" speed="7.66" length="12.90" shape="-1.48,14.57 -1.05,11.06 0.41,8.53 2.88,6.99 6.37,6.42"/>
    </edge>
    <edge id=":n00_2" function="internal">
        <lane id=":n00_2_0" index="0" speed="3.90" length="2.58" shape="6.49,12.82 5.79,12.93 5.29,13.24 5.00,13.75 4.92,14.45"/>
        <lane id=":n00_2_1" index="1" speed="6.08" length="7.74" shape="6.43,9.62 4.33,9.96 2.85,10.89 1.98,12.40 1.72,14.51"/>
    </edge>
    <edge id=":n01_0" function="internal">
        <lane id=":n01_0_0" index="0" speed="6.51" length="9.03" shape="145.57,15.91 145.18,13.46 144.10,11.73 142.33,10.71 139.87,10.41"/>
    </edge>
    <edge id=":n01_1" function="internal">
        <lane id=":n01_1_0" index="0" speed="9.26" length="19.35" shape="148.77,15.85 149.43,10.59 151.61,6.80 155.32,4.48 160.55,3.63"/>
    </edge>
    <edge id=":n01_2" function="internal">
        <lane id=":n01_2_0" index="0" speed="6.51" length="9.03" shape="160.67,10.03 158.22,10.43 156.49,11.51 155.47,13.28 155.17,15.73"/>
    </edge>
    <edge id=":n01_3" function="internal">
        <lane id=":n01_3_0" index="0" speed="13.89" length="20.80" shape="160.67,10.03 139.87,10.41"/>
        <lane id=":n01_3_1" index="1" speed="13.89" length="20.80" shape="160.61,6.83 139.81,7.21"/>
    </edge>
    <edge id=":n01_5" function="internal">
        <lane id=":n01_5_0" index="0" speed="13.89" length="20.80" shape="139.70,0.81 160.49,0.43"/>
        <lane id=":n01_5_1" index="1" speed="13.89" length="20.80" shape="139.75,4.01 160.55,3.63"/>
    </edge>
    <edge id=":n01_7" function="internal">
        <lane id=":n01_7_0" index="0" speed="9.26" length="5.01" shape="139.75,4.01 144.73,4.63"/>
    </edge>
    <edge id=":n01_8" function="internal">
        <lane id=":n01_8_0" index="0" speed="9.26" length="14.34" shape="144.73,4.63 145.02,4.66 148.81,6.85 151.13,10.56 151.97,15.79"/>
    </edge>
    <edge id=":n02_0" function="internal">
        <lane id=":n02_0_0" index="0" speed="6.51" length="9.03" shape="295.76,13.19 295.37,10.75 294.29,9.02 292.52,8.00 290.06,7.70"/>
    </edge>
    <edge id=":n02_1" function="internal">
        <lane id=":n02_1_0" index="0" speed="9.26" length="19.35" shape="298.96,13.14 299.62,7.87 301.80,4.08 305.51,1.77 310.74,0.92"/>
    </edge>
    <edge id=":n02_2" function="internal">
        <lane id=":n02_2_0" index="0" speed="6.51" length="9.03" shape="310.86,7.32 308.41,7.71 306.68,8.80 305.66,10.56 305.36,13.02"/>
    </edge>
    <edge id=":n02_3" function="internal">
        <lane id=":n02_3_0" index="0" speed="13.89" length="20.80" shape="310.86,7.32 290.06,7.70"/>
        <lane id=":n02_3_1" index="1" speed="13.89" length="20.80" shape="310.80,4.12 290.00,4.50"/>
    </edge>
    <edge id=":n02_5" function="internal">
        <lane id=":n02_5_0" index="0" speed="13.89" length="20.80" shape="289.89,-1.90 310.68,-2.28"/>
        <lane id=":n02_5_1" index="1" speed="13.89" length="20.80" shape="289.95,1.30 310.74,0.92"/>
    </edge>
    <edge id=":n02_7" function="internal">
        <lane id=":n02_7_0" index="0" speed="9.26" length="5.01" shape="289.95,1.30 294.92,1.92"/>
    </edge>
    <edge id=":n02_8" function="internal">
        <lane id=":n02_8_0" index="0" speed="9.26" length="14.34" shape="294.92,1.92 295.21,1.95 299.00,4.13 301.32,7.84 302.16,13.08"/>
    </edge>
    <edge id=":n03_0" function="internal">
        <lane id=":n03_0_0" index="0" speed="3.90" length="2.58" shape="445.87,6.49 445.76,5.79 445.45,5.29 444.94,5.00 444.24,4.91"/>
        <lane id=":n03_0_1" index="1" speed="6.08" length="7.74" shape="449.07,6.43 448.73,4.33 447.81,2.85 446.29,1.98 444.18,1.72"/>
    </edge>
    <edge id=":n03_2" function="internal">
        <lane id=":n03_2_0" index="0" speed="8.96" length="18.06" shape="444.07,-4.68 448.98,-4.07 452.52,-2.04 454.68,1.43 455.47,6.31"/>
        <lane id=":n03_2_1" index="1" speed="7.66" length="12.90" shape="444.13,-1.48 447.64,-1.05 450.16,0.41 451.71,2.88 452.27,6.37"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" speed="13.89" length="20.80" shape="-1.90,168.54 -2.27,147.74"/>
        <lane id=":n10_0_1" index="1" speed="13.89" length="20.80" shape="1.30,168.48 0.92,147.68"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" speed="9.26" length="5.01" shape="1.30,168.48 1.92,163.51"/>
    </edge>
    <edge id=":n10_8" function="internal">
        <lane id=":n10_8_0" index="0" speed="9.26" length="14.34" shape="1.92,163.51 1.96,163.22 4.14,159.43 7.85,157.11 13.08,156.27"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" speed="6.51" length="9.03" shape="13.20,162.66 10.75,163.06 9.02,164.14 8.01,165.91 7.70,168.36"/>
    </edge>
    <edge id=":n10_4" function="internal">
        <lane id=":n10_4_0" index="0" speed="9.26" length="19.35" shape="13.14,159.47 7.88,158.81 4.09,156.63 1.77,152.92 0.92,147.68"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" speed="6.51" length="9.03" shape="7.32,147.57 7.72,150.01 8.80,151.74 10.57,152.76 13.02,153.07"/>
    </edge>
    <edge id=":n10_6" function="internal">
        <lane id=":n10_6_0" index="0" speed="13.89" length="20.80" shape="7.32,147.57 7.70,168.36"/>
        <lane id=":n10_6_1" index="1" speed="13.89" length="20.80" shape="4.12,147.63 4.50,168.42"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" speed="6.51" length="9.03" shape="148.28,165.82 147.89,163.38 146.80,161.65 145.04,160.63 142.58,160.32"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" speed="13.89" length="20.80" shape="148.28,165.82 147.90,145.03"/>
        <lane id=":n11_1_1" index="1" speed="13.89" length="20.80" shape="151.48,165.76 151.10,144.97"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" speed="9.26" length="5.01" shape="151.48,165.76 152.10,160.79"/>
    </edge>
    <edge id=":n11_16" function="internal">
        <lane id=":n11_16_0" index="0" speed="9.26" length="14.34" shape="152.10,160.79 152.13,160.50 154.32,156.71 158.03,154.39 163.26,153.55"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" speed="6.51" length="9.03" shape="163.38,159.95 160.93,160.34 159.20,161.42 158.18,163.19 157.88,165.65"/>
    </edge>
    <edge id=":n11_5" function="internal">
        <lane id=":n11_5_0" index="0" speed="13.89" length="20.80" shape="163.38,159.95 142.58,160.32"/>
        <lane id=":n11_5_1" index="1" speed="13.89" length="20.80" shape="163.32,156.75 142.52,157.13"/>
    </edge>
    <edge id=":n11_7" function="internal">
        <lane id=":n11_7_0" index="0" speed="9.26" length="5.01" shape="163.32,156.75 158.34,156.13"/>
    </edge>
    <edge id=":n11_17" function="internal">
        <lane id=":n11_17_0" index="0" speed="9.26" length="14.34" shape="158.34,156.13 158.06,156.09 154.27,153.91 151.95,150.20 151.10,144.97"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" speed="6.51" length="9.03" shape="157.50,144.85 157.90,147.30 158.98,149.03 160.75,150.04 163.20,150.35"/>
    </edge>
    <edge id=":n11_9" function="internal">
        <lane id=":n11_9_0" index="0" speed="13.89" length="20.80" shape="157.50,144.85 157.88,165.65"/>
        <lane id=":n11_9_1" index="1" speed="13.89" length="20.80" shape="154.30,144.91 154.68,165.71"/>
    </edge>
    <edge id=":n11_11" function="internal">
        <lane id=":n11_11_0" index="0" speed="9.26" length="5.01" shape="154.30,144.91 153.68,149.89"/>
    </edge>
    <edge id=":n11_18" function="internal">
        <lane id=":n11_18_0" index="0" speed="9.26" length="14.34" shape="153.68,149.89 153.65,150.17 151.47,153.96 147.76,156.28 142.52,157.13"/>
    </edge>
    <edge id=":n11_12" function="internal">
        <lane id=":n11_12_0" index="0" speed="6.51" length="9.03" shape="142.41,150.73 144.85,150.33 146.58,149.25 147.60,147.48 147.90,145.03"/>
    </edge>
    <edge id=":n11_13" function="internal">
        <lane id=":n11_13_0" index="0" speed="13.89" length="20.80" shape="142.41,150.73 163.20,150.35"/>
        <lane id=":n11_13_1" index="1" speed="13.89" length="20.80" shape="142.46,153.93 163.26,153.55"/>
    </edge>
    <edge id=":n11_15" function="internal">
        <lane id=":n11_15_0" index="0" speed="9.26" length="5.01" shape="142.46,153.93 147.44,154.54"/>
    </edge>
    <edge id=":n11_19" function="internal">
        <lane id=":n11_19_0" index="0" speed="9.26" length="14.34" shape="147.44,154.54 147.73,154.58 151.52,156.76 153.83,160.47 154.68,165.71"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" speed="6.51" length="9.03" shape="298.47,163.11 298.07,160.67 296.99,158.94 295.22,157.92 292.77,157.61"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" speed="13.89" length="20.80" shape="298.47,163.11 298.09,142.31"/>
        <lane id=":n12_1_1" index="1" speed="13.89" length="20.80" shape="301.67,163.05 301.29,142.26"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" speed="9.26" length="5.01" shape="301.67,163.05 302.29,158.08"/>
    </edge>
    <edge id=":n12_16" function="internal">
        <lane id=":n12_16_0" index="0" speed="9.26" length="14.34" shape="302.29,158.08 302.32,157.79 304.50,154.00 308.21,151.68 313.45,150.84"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" speed="6.51" length="9.03" shape="313.56,157.24 311.12,157.63 309.39,158.71 308.37,160.48 308.07,162.94"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" speed="13.89" length="20.80" shape="313.56,157.24 292.77,157.61"/>
        <lane id=":n12_5_1" index="1" speed="13.89" length="20.80" shape="313.51,154.04 292.71,154.41"/>
    </edge>
    <edge id=":n12_7" function="internal">
        <lane id=":n12_7_0" index="0" speed="9.26" length="5.01" shape="313.51,154.04 308.53,153.42"/>
    </edge>
    <edge id=":n12_17" function="internal">
        <lane id=":n12_17_0" index="0" speed="9.26" length="14.34" shape="308.53,153.42 308.24,153.38 304.45,151.20 302.14,147.49 301.29,142.26"/>
    </edge>
    <edge id=":n12_8" function="internal">
        <lane id=":n12_8_0" index="0" speed="6.51" length="9.03" shape="307.69,142.14 308.08,144.58 309.17,146.31 310.93,147.33 313.39,147.64"/>
    </edge>
    <edge id=":n12_9" function="internal">
        <lane id=":n12_9_0" index="0" speed="13.89" length="20.80" shape="307.69,142.14 308.07,162.94"/>
        <lane id=":n12_9_1" index="1" speed="13.89" length="20.80" shape="304.49,142.20 304.87,162.99"/>
    </edge>
    <edge id=":n12_11" function="internal">
        <lane id=":n12_11_0" index="0" speed="9.26" length="5.01" shape="304.49,142.20 303.87,147.17"/>
    </edge>
    <edge id=":n12_18" function="internal">
        <lane id=":n12_18_0" index="0" speed="9.26" length="14.34" shape="303.87,147.17 303.84,147.46 301.65,151.25 297.94,153.57 292.71,154.41"/>
    </edge>
    <edge id=":n12_12" function="internal">
        <lane id=":n12_12_0" index="0" speed="6.51" length="9.03" shape="292.59,148.01 295.04,147.62 296.77,146.54 297.79,144.77 298.09,142.31"/>
    </edge>
    <edge id=":n12_13" function="internal">
        <lane id=":n12_13_0" index="0" speed="13.89" length="20.80" shape="292.59,148.01 313.39,147.64"/>
        <lane id=":n12_13_1" index="1" speed="13.89" length="20.80" shape="292.65,151.21 313.45,150.84"/>
    </edge>
    <edge id=":n12_15" function="internal">
        <lane id=":n12_15_0" index="0" speed="9.26" length="5.01" shape="292.65,151.21 297.63,151.83"/>
    </edge>
    <edge id=":n12_19" function="internal">
        <lane id=":n12_19_0" index="0" speed="9.26" length="14.34" shape="297.63,151.83 297.91,151.87 301.70,154.05 304.02,157.76 304.87,162.99"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" speed="6.51" length="9.03" shape="448.65,160.40 448.25,157.96 447.17,156.23 445.40,155.21 442.95,154.90"/>
    </edge>
    <edge id=":n13_1" function="internal">
        <lane id=":n13_1_0" index="0" speed="13.89" length="20.80" shape="448.65,160.40 448.27,139.60"/>
        <lane id=":n13_1_1" index="1" speed="13.89" length="20.80" shape="451.84,160.34 451.47,139.55"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" speed="13.89" length="20.80" shape="457.87,139.43 458.24,160.23"/>
        <lane id=":n13_3_1" index="1" speed="13.89" length="20.80" shape="454.67,139.49 455.04,160.29"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" speed="9.26" length="5.01" shape="454.67,139.49 454.05,144.46"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" speed="9.26" length="14.34" shape="454.05,144.46 454.01,144.75 451.83,148.54 448.12,150.86 442.89,151.70"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" speed="6.51" length="9.03" shape="442.77,145.30 445.22,144.91 446.95,143.83 447.96,142.06 448.27,139.60"/>
    </edge>
    <edge id=":n13_7" function="internal">
        <lane id=":n13_7_0" index="0" speed="9.26" length="19.35" shape="442.83,148.50 448.09,149.16 451.88,151.34 454.20,155.05 455.04,160.29"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" speed="13.89" length="20.80" shape="0.81,318.47 0.44,297.67"/>
        <lane id=":n20_0_1" index="1" speed="13.89" length="20.80" shape="4.01,318.41 3.64,297.61"/>
    </edge>
    <edge id=":n20_2" function="internal">
        <lane id=":n20_2_0" index="0" speed="9.26" length="5.01" shape="4.01,318.41 4.63,313.43"/>
    </edge>
    <edge id=":n20_8" function="internal">
        <lane id=":n20_8_0" index="0" speed="9.26" length="14.34" shape="4.63,313.43 4.67,313.14 6.85,309.35 10.56,307.04 15.80,306.19"/>
    </edge>
    <edge id=":n20_3" function="internal">
        <lane id=":n20_3_0" index="0" speed="6.51" length="9.03" shape="15.91,312.59 13.47,312.99 11.74,314.07 10.72,315.84 10.41,318.29"/>
    </edge>
    <edge id=":n20_4" function="internal">
        <lane id=":n20_4_0" index="0" speed="9.26" length="19.35" shape="15.85,309.39 10.59,308.74 6.80,306.56 4.48,302.85 3.64,297.61"/>
    </edge>
    <edge id=":n20_5" function="internal">
        <lane id=":n20_5_0" index="0" speed="6.51" length="9.03" shape="10.04,297.50 10.43,299.94 11.51,301.67 13.28,302.69 15.74,302.99"/>
    </edge>
    <edge id=":n20_6" function="internal">
        <lane id=":n20_6_0" index="0" speed="13.89" length="20.80" shape="10.04,297.50 10.41,318.29"/>
        <lane id=":n20_6_1" index="1" speed="13.89" length="20.80" shape="6.84,297.55 7.21,318.35"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" speed="6.51" length="9.03" shape="150.99,315.75 150.60,313.31 149.51,311.58 147.75,310.56 145.29,310.25"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" speed="13.89" length="20.80" shape="150.99,315.75 150.61,294.95"/>
        <lane id=":n21_1_1" index="1" speed="13.89" length="20.80" shape="154.19,315.69 153.81,294.89"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" speed="9.26" length="5.01" shape="154.19,315.69 154.81,310.72"/>
    </edge>
    <edge id=":n21_16" function="internal">
        <lane id=":n21_16_0" index="0" speed="9.26" length="14.34" shape="154.81,310.72 154.84,310.43 157.03,306.64 160.74,304.32 165.97,303.48"/>
    </edge>
    <edge id=":n21_4" function="internal">
        <lane id=":n21_4_0" index="0" speed="6.51" length="9.03" shape="166.09,309.88 163.64,310.27 161.91,311.35 160.89,313.12 160.59,315.58"/>
    </edge>
    <edge id=":n21_5" function="internal">
        <lane id=":n21_5_0" index="0" speed="13.89" length="20.80" shape="166.09,309.88 145.29,310.25"/>
        <lane id=":n21_5_1" index="1" speed="13.89" length="20.80" shape="166.03,306.68 145.23,307.05"/>
    </edge>
    <edge id=":n21_7" function="internal">
        <lane id=":n21_7_0" index="0" speed="9.26" length="5.01" shape="166.03,306.68 161.05,306.06"/>
    </edge>
    <edge id=":n21_17" function="internal">
        <lane id=":n21_17_0" index="0" speed="9.26" length="14.34" shape="161.05,306.06 160.77,306.02 156.98,303.84 154.66,300.13 153.81,294.89"/>
    </edge>
    <edge id=":n21_8" function="internal">
        <lane id=":n21_8_0" index="0" speed="6.51" length="9.03" shape="160.21,294.78 160.61,297.22 161.69,298.95 163.46,299.97 165.91,300.28"/>
    </edge>
    <edge id=":n21_9" function="internal">
        <lane id=":n21_9_0" index="0" speed="13.89" length="20.80" shape="160.21,294.78 160.59,315.58"/>
        <lane id=":n21_9_1" index="1" speed="13.89" length="20.80" shape="157.01,294.84 157.39,315.63"/>
    </edge>
    <edge id=":n21_11" function="internal">
        <lane id=":n21_11_0" index="0" speed="9.26" length="5.01" shape="157.01,294.84 156.39,299.81"/>
    </edge>
    <edge id=":n21_18" function="internal">
        <lane id=":n21_18_0" index="0" speed="9.26" length="14.34" shape="156.39,299.81 156.36,300.10 154.18,303.89 150.47,306.21 145.23,307.05"/>
    </edge>
    <edge id=":n21_12" function="internal">
        <lane id=":n21_12_0" index="0" speed="6.51" length="9.03" shape="145.12,300.65 147.56,300.26 149.29,299.18 150.31,297.41 150.61,294.95"/>
    </edge>
    <edge id=":n21_13" function="internal">
        <lane id=":n21_13_0" index="0" speed="13.89" length="20.80" shape="145.12,300.65 165.91,300.28"/>
        <lane id=":n21_13_1" index="1" speed="13.89" length="20.80" shape="145.17,303.85 165.97,303.48"/>
    </edge>
    <edge id=":n21_15" function="internal">
        <lane id=":n21_15_0" index="0" speed="9.26" length="5.01" shape="145.17,303.85 150.15,304.47"/>
    </edge>
    <edge id=":n21_19" function="internal">
        <lane id=":n21_19_0" index="0" speed="9.26" length="14.34" shape="150.15,304.47 150.44,304.51 154.23,306.69 156.54,310.40 157.39,315.63"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" speed="6.51" length="9.03" shape="301.17,313.04 300.78,310.59 299.70,308.86 297.93,307.84 295.47,307.54"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" speed="13.89" length="20.80" shape="301.17,313.04 300.80,292.24"/>
        <lane id=":n22_1_1" index="1" speed="13.89" length="20.80" shape="304.37,312.98 304.00,292.18"/>
    </edge>
    <edge id=":n22_3" function="internal">
        <lane id=":n22_3_0" index="0" speed="9.26" length="5.01" shape="304.37,312.98 304.99,308.00"/>
    </edge>
    <edge id=":n22_16" function="internal">
        <lane id=":n22_16_0" index="0" speed="9.26" length="14.34" shape="304.99,308.00 305.03,307.72 307.21,303.93 310.92,301.61 316.15,300.76"/>
    </edge>
    <edge id=":n22_4" function="internal">
        <lane id=":n22_4_0" index="0" speed="6.51" length="9.03" shape="316.27,307.16 313.83,307.56 312.10,308.64 311.08,310.41 310.77,312.86"/>
    </edge>
    <edge id=":n22_5" function="internal">
        <lane id=":n22_5_0" index="0" speed="13.89" length="20.80" shape="316.27,307.16 295.47,307.54"/>
        <lane id=":n22_5_1" index="1" speed="13.89" length="20.80" shape="316.21,303.96 295.42,304.34"/>
    </edge>
    <edge id=":n22_7" function="internal">
        <lane id=":n22_7_0" index="0" speed="9.26" length="5.01" shape="316.21,303.96 311.24,303.34"/>
    </edge>
    <edge id=":n22_17" function="internal">
        <lane id=":n22_17_0" index="0" speed="9.26" length="14.34" shape="311.24,303.34 310.95,303.31 307.16,301.13 304.84,297.42 304.00,292.18"/>
    </edge>
    <edge id=":n22_8" function="internal">
        <lane id=":n22_8_0" index="0" speed="6.51" length="9.03" shape="310.40,292.07 310.79,294.51 311.87,296.24 313.64,297.26 316.10,297.56"/>
    </edge>
    <edge id=":n22_9" function="internal">
        <lane id=":n22_9_0" index="0" speed="13.89" length="20.80" shape="310.40,292.07 310.77,312.86"/>
        <lane id=":n22_9_1" index="1" speed="13.89" length="20.80" shape="307.20,292.12 307.57,312.92"/>
    </edge>
    <edge id=":n22_11" function="internal">
        <lane id=":n22_11_0" index="0" speed="9.26" length="5.01" shape="307.20,292.12 306.58,297.10"/>
    </edge>
    <edge id=":n22_18" function="internal">
        <lane id=":n22_18_0" index="0" speed="9.26" length="14.34" shape="306.58,297.10 306.54,297.39 304.36,301.18 300.65,303.49 295.42,304.34"/>
    </edge>
    <edge id=":n22_12" function="internal">
        <lane id=":n22_12_0" index="0" speed="6.51" length="9.03" shape="295.30,297.94 297.74,297.55 299.47,296.46 300.49,294.70 300.80,292.24"/>
    </edge>
    <edge id=":n22_13" function="internal">
        <lane id=":n22_13_0" index="0" speed="13.89" length="20.80" shape="295.30,297.94 316.10,297.56"/>
        <lane id=":n22_13_1" index="1" speed="13.89" length="20.80" shape="295.36,301.14 316.15,300.76"/>
    </edge>
    <edge id=":n22_15" function="internal">
        <lane id=":n22_15_0" index="0" speed="9.26" length="5.01" shape="295.36,301.14 300.33,301.76"/>
    </edge>
    <edge id=":n22_19" function="internal">
        <lane id=":n22_19_0" index="0" speed="9.26" length="14.34" shape="300.33,301.76 300.62,301.79 304.41,303.98 306.73,307.69 307.57,312.92"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" speed="6.51" length="9.03" shape="451.35,310.33 450.95,307.88 449.87,306.15 448.10,305.14 445.65,304.83"/>
    </edge>
    <edge id=":n23_1" function="internal">
        <lane id=":n23_1_0" index="0" speed="13.89" length="20.80" shape="451.35,310.33 450.97,289.53"/>
        <lane id=":n23_1_1" index="1" speed="13.89" length="20.80" shape="454.55,310.27 454.17,289.47"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" speed="13.89" length="20.80" shape="460.57,289.36 460.95,310.15"/>
        <lane id=":n23_3_1" index="1" speed="13.89" length="20.80" shape="457.37,289.42 457.75,310.21"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" speed="9.26" length="5.01" shape="457.37,289.42 456.75,294.39"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" speed="9.26" length="14.34" shape="456.75,294.39 456.72,294.68 454.53,298.47 450.83,300.79 445.59,301.63"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" speed="6.51" length="9.03" shape="445.47,295.23 447.92,294.84 449.65,293.76 450.67,291.99 450.97,289.53"/>
    </edge>
    <edge id=":n23_7" function="internal">
        <lane id=":n23_7_0" index="0" speed="9.26" length="19.35" shape="445.53,298.43 450.80,299.09 454.59,301.27 456.90,304.98 457.75,310.21"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" speed="8.96" length="18.06" shape="14.62,462.58 9.71,461.97 6.18,459.93 4.01,456.47 3.22,451.58"/>
        <lane id=":n30_0_1" index="1" speed="7.66" length="12.90" shape="14.57,459.38 11.06,458.94 8.53,457.49 6.99,455.02 6.42,451.53"/>
    </edge>
    <edge id=":n30_2" function="internal">
        <lane id=":n30_2_0" index="0" speed="3.90" length="2.58" shape="12.82,451.41 12.94,452.11 13.24,452.60 13.75,452.89 14.45,452.98"/>
        <lane id=":n30_2_1" index="1" speed="6.08" length="7.74" shape="9.62,451.47 9.96,453.56 10.89,455.05 12.40,455.92 14.51,456.18"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" speed="13.89" length="20.80" shape="168.80,459.79 148.00,460.17"/>
        <lane id=":n31_0_1" index="1" speed="13.89" length="20.80" shape="168.74,456.59 147.94,456.97"/>
    </edge>
    <edge id=":n31_2" function="internal">
        <lane id=":n31_2_0" index="0" speed="9.26" length="5.01" shape="168.74,456.59 163.76,455.97"/>
    </edge>
    <edge id=":n31_8" function="internal">
        <lane id=":n31_8_0" index="0" speed="9.26" length="14.34" shape="163.76,455.97 163.48,455.94 159.69,453.76 157.37,450.05 156.52,444.81"/>
    </edge>
    <edge id=":n31_3" function="internal">
        <lane id=":n31_3_0" index="0" speed="6.51" length="9.03" shape="162.92,444.70 163.32,447.14 164.40,448.87 166.17,449.89 168.62,450.19"/>
    </edge>
    <edge id=":n31_4" function="internal">
        <lane id=":n31_4_0" index="0" speed="9.26" length="19.35" shape="159.72,444.75 159.07,450.02 156.89,453.81 153.18,456.12 147.94,456.97"/>
    </edge>
    <edge id=":n31_5" function="internal">
        <lane id=":n31_5_0" index="0" speed="6.51" length="9.03" shape="147.83,450.57 150.27,450.17 152.00,449.09 153.02,447.32 153.32,444.87"/>
    </edge>
    <edge id=":n31_6" function="internal">
        <lane id=":n31_6_0" index="0" speed="13.89" length="20.80" shape="147.83,450.57 168.62,450.19"/>
        <lane id=":n31_6_1" index="1" speed="13.89" length="20.80" shape="147.88,453.77 168.68,453.39"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" speed="13.89" length="20.80" shape="318.98,457.08 298.18,457.45"/>
        <lane id=":n32_0_1" index="1" speed="13.89" length="20.80" shape="318.92,453.88 298.12,454.26"/>
    </edge>
    <edge id=":n32_2" function="internal">
        <lane id=":n32_2_0" index="0" speed="9.26" length="5.01" shape="318.92,453.88 313.94,453.26"/>
    </edge>
    <edge id=":n32_8" function="internal">
        <lane id=":n32_8_0" index="0" speed="9.26" length="14.34" shape="313.94,453.26 313.66,453.22 309.87,451.04 307.55,447.33 306.70,442.10"/>
    </edge>
    <edge id=":n32_3" function="internal">
        <lane id=":n32_3_0" index="0" speed="6.51" length="9.03" shape="313.10,441.98 313.50,444.43 314.58,446.16 316.35,447.17 318.80,447.48"/>
    </edge>
    <edge id=":n32_4" function="internal">
        <lane id=":n32_4_0" index="0" speed="9.26" length="19.35" shape="309.90,442.04 309.25,447.30 307.07,451.09 303.36,453.41 298.12,454.26"/>
    </edge>
    <edge id=":n32_5" function="internal">
        <lane id=":n32_5_0" index="0" speed="6.51" length="9.03" shape="298.01,447.86 300.45,447.46 302.18,446.38 303.20,444.61 303.50,442.16"/>
    </edge>
    <edge id=":n32_6" function="internal">
        <lane id=":n32_6_0" index="0" speed="13.89" length="20.80" shape="298.01,447.86 318.80,447.48"/>
        <lane id=":n32_6_1" index="1" speed="13.89" length="20.80" shape="298.06,451.06 318.86,450.68"/>
    </edge>
    <edge id=":n33_0" function="internal">
        <lane id=":n33_0_0" index="0" speed="8.96" length="18.06" shape="463.35,443.27 462.73,448.18 460.70,451.72 457.24,453.88 452.35,454.67"/>
        <lane id=":n33_0_1" index="1" speed="7.66" length="12.90" shape="460.15,443.33 459.71,446.84 458.26,449.37 455.78,450.91 452.29,451.47"/>
    </edge>
    <edge id=":n33_2" function="internal">
        <lane id=":n33_2_0" index="0" speed="3.90" length="2.58" shape="452.18,445.07 452.88,444.96 453.37,444.65 453.66,444.15 453.75,443.45"/>
        <lane id=":n33_2_1" index="1" speed="6.08" length="7.74" shape="452.23,448.27 454.33,447.94 455.81,447.01 456.69,445.49 456.95,443.39"/>
    </edge>

    <edge id="e00_01" from="n00" to="n01" priority="-1">
        <lane id="e00_01_0" index="0" speed="13.89" length="133.41" shape="6.31,3.22 139.70,0.81"/>
        <lane id="e00_01_1" index="1" speed="13.89" length="133.41" shape="6.37,6.42 139.75,4.01"/>
    </edge>
    <edge id="e00_10" from="n00" to="n10" priority="-1">
        <lane id="e00_10_0" index="0" speed="13.89" length="133.14" shape="4.92,14.45 7.32,147.57"/>
        <lane id="e00_10_1" index="1" speed="13.89" length="133.14" shape="1.72,14.51 4.12,147.63"/>
    </edge>
    <edge id="e01_00" from="n01" to="n00" priority="-1">
        <lane id="e01_00_0" index="0" speed="13.89" length="133.41" shape="139.87,10.41 6.49,12.82"/>
        <lane id="e01_00_1" index="1" speed="13.89" length="133.41" shape="139.81,7.21 6.43,9.62"/>
    </edge>
    <edge id="e01_02" from="n01" to="n02" priority="-1">
        <lane id="e01_02_0" index="0" speed="13.89" length="129.41" shape="160.49,0.43 289.89,-1.90"/>
        <lane id="e01_02_1" index="1" speed="13.89" length="129.41" shape="160.55,3.63 289.95,1.30"/>
    </edge>
    <edge id="e01_11" from="n01" to="n11" priority="-1">
        <lane id="e01_11_0" index="0" speed="13.89" length="129.14" shape="155.17,15.73 157.50,144.85"/>
        <lane id="e01_11_1" index="1" speed="13.89" length="129.14" shape="151.97,15.79 154.30,144.91"/>
    </edge>
    <edge id="e02_01" from="n02" to="n01" priority="-1">
        <lane id="e02_01_0" index="0" speed="13.89" length="129.41" shape="290.06,7.70 160.67,10.03"/>
        <lane id="e02_01_1" index="1" speed="13.89" length="129.41" shape="290.00,4.50 160.61,6.83"/>
    </edge>
    <edge id="e02_03" from="n02" to="n03" priority="-1">
        <lane id="e02_03_0" index="0" speed="13.89" length="133.41" shape="310.68,-2.28 444.07,-4.68"/>
        <lane id="e02_03_1" index="1" speed="13.89" length="133.41" shape="310.74,0.92 444.13,-1.48"/>
    </edge>
    <edge id="e02_12" from="n02" to="n12" priority="-1">
        <lane id="e02_12_0" index="0" speed="13.89" length="129.14" shape="305.36,13.02 307.69,142.14"/>
        <lane id="e02_12_1" index="1" speed="13.89" length="129.14" shape="302.16,13.08 304.49,142.20"/>
    </edge>
    <edge id="e03_02" from="n03" to="n02" priority="-1">
        <lane id="e03_02_0" index="0" speed="13.89" length="133.41" shape="444.24,4.91 310.86,7.32"/>
        <lane id="e03_02_1" index="1" speed="13.89" length="133.41" shape="444.18,1.72 310.80,4.12"/>
    </edge>
    <edge id="e03_13" from="n03" to="n13" priority="-1">
        <lane id="e03_13_0" index="0" speed="13.89" length="133.14" shape="455.47,6.31 457.87,139.43"/>
        <lane id="e03_13_1" index="1" speed="13.89" length="133.14" shape="452.27,6.37 454.67,139.49"/>
    </edge>
    <edge id="e10_00" from="n10" to="n00" priority="-1">
        <lane id="e10_00_0" index="0" speed="13.89" length="133.14" shape="-2.27,147.74 -4.68,14.62"/>
        <lane id="e10_00_1" index="1" speed="13.89" length="133.14" shape="0.92,147.68 -1.48,14.57"/>
    </edge>
    <edge id="e10_11" from="n10" to="n11" priority="-1">
        <lane id="e10_11_0" index="0" speed="13.89" length="129.40" shape="13.02,153.07 142.41,150.73"/>
        <lane id="e10_11_1" index="1" speed="13.89" length="129.40" shape="13.08,156.27 142.46,153.93"/>
    </edge>
    <edge id="e10_20" from="n10" to="n20" priority="-1">
        <lane id="e10_20_0" index="0" speed="13.89" length="129.15" shape="7.70,168.36 10.04,297.50"/>
        <lane id="e10_20_1" index="1" speed="13.89" length="129.15" shape="4.50,168.42 6.84,297.55"/>
    </edge>
    <edge id="e11_01" from="n11" to="n01" priority="-1">
        <lane id="e11_01_0" index="0" speed="13.89" length="129.14" shape="147.90,145.03 145.57,15.91"/>
        <lane id="e11_01_1" index="1" speed="13.89" length="129.14" shape="151.10,144.97 148.77,15.85"/>
    </edge>
    <edge id="e11_10" from="n11" to="n10" priority="-1">
        <lane id="e11_10_0" index="0" speed="13.89" length="129.40" shape="142.58,160.32 13.20,162.66"/>
        <lane id="e11_10_1" index="1" speed="13.89" length="129.40" shape="142.52,157.13 13.14,159.47"/>
    </edge>
    <edge id="e11_12" from="n11" to="n12" priority="-1">
        <lane id="e11_12_0" index="0" speed="13.89" length="129.41" shape="163.20,150.35 292.59,148.01"/>
        <lane id="e11_12_1" index="1" speed="13.89" length="129.41" shape="163.26,153.55 292.65,151.21"/>
    </edge>
    <edge id="e11_21" from="n11" to="n21" priority="-1">
        <lane id="e11_21_0" index="0" speed="13.89" length="129.15" shape="157.88,165.65 160.21,294.78"/>
        <lane id="e11_21_1" index="1" speed="13.89" length="129.15" shape="154.68,165.71 157.01,294.84"/>
    </edge>
    <edge id="e12_02" from="n12" to="n02" priority="-1">
        <lane id="e12_02_0" index="0" speed="13.89" length="129.14" shape="298.09,142.31 295.76,13.19"/>
        <lane id="e12_02_1" index="1" speed="13.89" length="129.14" shape="301.29,142.26 298.96,13.14"/>
    </edge>
    <edge id="e12_11" from="n12" to="n11" priority="-1">
        <lane id="e12_11_0" index="0" speed="13.89" length="129.41" shape="292.77,157.61 163.38,159.95"/>
        <lane id="e12_11_1" index="1" speed="13.89" length="129.41" shape="292.71,154.41 163.32,156.75"/>
    </edge>
    <edge id="e12_13" from="n12" to="n13" priority="-1">
        <lane id="e12_13_0" index="0" speed="13.89" length="129.40" shape="313.39,147.64 442.77,145.30"/>
        <lane id="e12_13_1" index="1" speed="13.89" length="129.40" shape="313.45,150.84 442.83,148.50"/>
    </edge>
    <edge id="e12_22" from="n12" to="n22" priority="-1">
        <lane id="e12_22_0" index="0" speed="13.89" length="129.15" shape="308.07,162.94 310.40,292.07"/>
        <lane id="e12_22_1" index="1" speed="13.89" length="129.15" shape="304.87,162.99 307.20,292.12"/>
    </edge>
    <edge id="e13_03" from="n13" to="n03" priority="-1">
        <lane id="e13_03_0" index="0" speed="13.89" length="133.14" shape="448.27,139.60 445.87,6.49"/>
        <lane id="e13_03_1" index="1" speed="13.89" length="133.14" shape="451.47,139.55 449.07,6.43"/>
    </edge>
    <edge id="e13_12" from="n13" to="n12" priority="-1">
        <lane id="e13_12_0" index="0" speed="13.89" length="129.40" shape="442.95,154.90 313.56,157.24"/>
        <lane id="e13_12_1" index="1" speed="13.89" length="129.40" shape="442.89,151.70 313.51,154.04"/>
    </edge>
    <edge id="e13_23" from="n13" to="n23" priority="-1">
        <lane id="e13_23_0" index="0" speed="13.89" length="129.15" shape="458.24,160.23 460.57,289.36"/>
        <lane id="e13_23_1" index="1" speed="13.89" length="129.15" shape="455.04,160.29 457.37,289.42"/>
    </edge>
    <edge id="e20_10" from="n20" to="n10" priority="-1">
        <lane id="e20_10_0" index="0" speed="13.89" length="129.15" shape="0.44,297.67 -1.90,168.54"/>
        <lane id="e20_10_1" index="1" speed="13.89" length="129.15" shape="3.64,297.61 1.30,168.48"/>
    </edge>
    <edge id="e20_21" from="n20" to="n21" priority="-1">
        <lane id="e20_21_0" index="0" speed="13.89" length="129.40" shape="15.74,302.99 145.12,300.65"/>
        <lane id="e20_21_1" index="1" speed="13.89" length="129.40" shape="15.80,306.19 145.17,303.85"/>
    </edge>
    <edge id="e20_30" from="n20" to="n30" priority="-1">
        <lane id="e20_30_0" index="0" speed="13.89" length="133.14" shape="10.41,318.29 12.82,451.41"/>
        <lane id="e20_30_1" index="1" speed="13.89" length="133.14" shape="7.21,318.35 9.62,451.47"/>
    </edge>
    <edge id="e21_11" from="n21" to="n11" priority="-1">
        <lane id="e21_11_0" index="0" speed="13.89" length="129.15" shape="150.61,294.95 148.28,165.82"/>
        <lane id="e21_11_1" index="1" speed="13.89" length="129.15" shape="153.81,294.89 151.48,165.76"/>
    </edge>
    <edge id="e21_20" from="n21" to="n20" priority="-1">
        <lane id="e21_20_0" index="0" speed="13.89" length="129.40" shape="145.29,310.25 15.91,312.59"/>
        <lane id="e21_20_1" index="1" speed="13.89" length="129.40" shape="145.23,307.05 15.85,309.39"/>
    </edge>
    <edge id="e21_22" from="n21" to="n22" priority="-1">
        <lane id="e21_22_0" index="0" speed="13.89" length="129.41" shape="165.91,300.28 295.30,297.94"/>
        <lane id="e21_22_1" index="1" speed="13.89" length="129.41" shape="165.97,303.48 295.36,301.14"/>
    </edge>
    <edge id="e21_31" from="n21" to="n31" priority="-1">
        <lane id="e21_31_0" index="0" speed="13.89" length="129.14" shape="160.59,315.58 162.92,444.70"/>
        <lane id="e21_31_1" index="1" speed="13.89" length="129.14" shape="157.39,315.63 159.72,444.75"/>
    </edge>
    <edge id="e22_12" from="n22" to="n12" priority="-1">
        <lane id="e22_12_0" index="0" speed="13.89" length="129.15" shape="300.80,292.24 298.47,163.11"/>
        <lane id="e22_12_1" index="1" speed="13.89" length="129.15" shape="304.00,292.18 301.67,163.05"/>
    </edge>
    <edge id="e22_21" from="n22" to="n21" priority="-1">
        <lane id="e22_21_0" index="0" speed="13.89" length="129.41" shape="295.47,307.54 166.09,309.88"/>
        <lane id="e22_21_1" index="1" speed="13.89" length="129.41" shape="295.42,304.34 166.03,306.68"/>
    </edge>
    <edge id="e22_23" from="n22" to="n23" priority="-1">
        <lane id="e22_23_0" index="0" speed="13.89" length="129.40" shape="316.10,297.56 445.47,295.23"/>
        <lane id="e22_23_1" index="1" speed="13.89" length="129.40" shape="316.15,300.76 445.53,298.43"/>
    </edge>
    <edge id="e22_32" from="n22" to="n32" priority="-1">
        <lane id="e22_32_0" index="0" speed="13.89" length="129.14" shape="310.77,312.86 313.10,441.98"/>
        <lane id="e22_32_1" index="1" speed="13.89" length="129.14" shape="307.57,312.92 309.90,442.04"/>
    </edge>
    <edge id="e23_13" from="n23" to="n13" priority="-1">
        <lane id="e23_13_0" index="0" speed="13.89" length="129.15" shape="450.97,289.53 448.65,160.40"/>
        <lane id="e23_13_1" index="1" speed="13.89" length="129.15" shape="454.17,289.47 451.84,160.34"/>
    </edge>
    <edge id="e23_22" from="n23" to="n22" priority="-1">
        <lane id="e23_22_0" index="0" speed="13.89" length="129.40" shape="445.65,304.83 316.27,307.16"/>
        <lane id="e23_22_1" index="1" speed="13.89" length="129.40" shape="445.59,301.63 316.21,303.96"/>
    </edge>
    <edge id="e23_33" from="n23" to="n33" priority="-1">
        <lane id="e23_33_0" index="0" speed="13.89" length="133.14" shape="460.95,310.15 463.35,443.27"/>
        <lane id="e23_33_1" index="1" speed="13.89" length="133.14" shape="457.75,310.21 460.15,443.33"/>
    </edge>
    <edge id="e30_20" from="n30" to="n20" priority="-1">
        <lane id="e30_20_0" index="0" speed="13.89" length="133.14" shape="3.22,451.58 0.81,318.47"/>
        <lane id="e30_20_1" index="1" speed="13.89" length="133.14" shape="6.42,451.53 4.01,318.41"/>
    </edge>
    <edge id="e30_31" from="n30" to="n31" priority="-1">
        <lane id="e30_31_0" index="0" speed="13.89" length="133.40" shape="14.45,452.98 147.83,450.57"/>
        <lane id="e30_31_1" index="1" speed="13.89" length="133.40" shape="14.51,456.18 147.88,453.77"/>
    </edge>
    <edge id="e31_21" from="n31" to="n21" priority="-1">
        <lane id="e31_21_0" index="0" speed="13.89" length="129.14" shape="153.32,444.87 150.99,315.75"/>
        <lane id="e31_21_1" index="1" speed="13.89" length="129.14" shape="156.52,444.81 154.19,315.69"/>
    </edge>
    <edge id="e31_30" from="n31" to="n30" priority="-1">
        <lane id="e31_30_0" index="0" speed="13.89" length="133.40" shape="148.00,460.17 14.62,462.58"/>
        <lane id="e31_30_1" index="1" speed="13.89" length="133.40" shape="147.94,456.97 14.57,459.38"/>
    </edge>
    <edge id="e31_32" from="n31" to="n32" priority="-1">
        <lane id="e31_32_0" index="0" speed="13.89" length="129.40" shape="168.62,450.19 298.01,447.86"/>
        <lane id="e31_32_1" index="1" speed="13.89" length="129.40" shape="168.68,453.39 298.06,451.06"/>
    </edge>
    <edge id="e32_22" from="n32" to="n22" priority="-1">
        <lane id="e32_22_0" index="0" speed="13.89" length="129.14" shape="303.50,442.16 301.17,313.04"/>
        <lane id="e32_22_1" index="1" speed="13.89" length="129.14" shape="306.70,442.10 304.37,312.98"/>
    </edge>
    <edge id="e32_31" from="n32" to="n31" priority="-1">
        <lane id="e32_31_0" index="0" speed="13.89" length="129.40" shape="298.18,457.45 168.80,459.79"/>
        <lane id="e32_31_1" index="1" speed="13.89" length="129.40" shape="298.12,454.26 168.74,456.59"/>
    </edge>
    <edge id="e32_33" from="n32" to="n33" priority="-1">
        <lane id="e32_33_0" index="0" speed="13.89" length="133.40" shape="318.80,447.48 452.18,445.07"/>
        <lane id="e32_33_1" index="1" speed="13.89" length="133.40" shape="318.86,450.68 452.23,448.27"/>
    </edge>
    <edge id="e33_23" from="n33" to="n23" priority="-1">
        <lane id="e33_23_0" index="0" speed="13.89" length="133.14" shape="453.75,443.45 451.35,310.33"/>
        <lane id="e33_23_1" index="1" speed="13.89" length="133.14" shape="456.95,443.39 454.55,310.27"/>
    </edge>
    <edge id="e33_32" from="n33" to="n32" priority="-1">
        <lane id="e33_32_0" index="0" speed="13.89" length="133.40" shape="452.35,454.67 318.98,457.08"/>
        <lane id="e33_32_1" index="1" speed="13.89" length="133.40" shape="452.29,451.47 318.92,453.88"/>
    </edge>

    <tlLogic id="n11" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="n12" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="n21" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>
    <tlLogic id="n22" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="42" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
    </tlLogic>

    <junction id="n00" type="priority" x="0.00" y="8.14" incLanes="e10_00_0 e10_00_1 e01_00_0 e01_00_1" intLanes=":n00_0_0 :n00_0_1 :n00_2_0 :n00_2_1" shape="-6.28,14.65 6.51,14.42 6.28,1.62 2.38,2.05 -0.80,3.17 -3.26,5.00 -4.99,7.52 -6.00,10.74">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n01" type="priority" x="150.18" y="5.42" incLanes="e11_01_0 e11_01_1 e02_01_0 e02_01_1 e00_01_0 e00_01_1" intLanes=":n01_0_0 :n01_1_0 :n01_2_0 :n01_3_0 :n01_3_1 :n01_5_0 :n01_5_1 :n01_8_0" shape="143.97,15.94 156.77,15.70 157.17,13.47 157.71,12.69 158.48,12.12 159.48,11.77 160.70,11.63 160.46,-1.17 139.67,-0.79 139.90,12.01 142.13,12.41 142.92,12.95 143.49,13.72 143.84,14.72">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="n02" type="priority" x="300.37" y="2.71" incLanes="e12_02_0 e12_02_1 e03_02_0 e03_02_1 e01_02_0 e01_02_1" intLanes=":n02_0_0 :n02_1_0 :n02_2_0 :n02_3_0 :n02_3_1 :n02_5_0 :n02_5_1 :n02_8_0" shape="294.16,13.22 306.96,12.99 307.36,10.76 307.90,9.97 308.67,9.40 309.67,9.05 310.89,8.92 310.66,-3.88 289.86,-3.50 290.09,9.30 292.32,9.70 293.11,10.24 293.68,11.01 294.03,12.00">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="n03" type="priority" x="450.55" y="0.00" incLanes="e13_03_0 e13_03_1 e02_03_0 e02_03_1" intLanes=":n03_0_0 :n03_0_1 :n03_2_0 :n03_2_1" shape="444.27,6.51 457.07,6.28 456.64,2.38 455.52,-0.80 453.70,-3.26 451.18,-4.99 447.96,-6.00 444.04,-6.28">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n10" type="priority" x="2.71" y="158.05" incLanes="e20_10_0 e20_10_1 e11_10_0 e11_10_1 e00_10_0 e00_10_1" intLanes=":n10_0_0 :n10_0_1 :n10_8_0 :n10_3_0 :n10_4_0 :n10_5_0 :n10_6_0 :n10_6_1" shape="-3.50,168.57 9.30,168.34 9.70,166.11 10.25,165.32 11.01,164.75 12.01,164.40 13.23,164.26 13.00,151.47 10.77,151.06 9.98,150.52 9.41,149.75 9.06,148.76 8.92,147.54 -3.87,147.77">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="n11" type="traffic_light" x="152.89" y="155.34" incLanes="e21_11_0 e21_11_1 e12_11_0 e12_11_1 e01_11_0 e01_11_1 e10_11_0 e10_11_1" intLanes=":n11_0_0 :n11_1_0 :n11_1_1 :n11_16_0 :n11_4_0 :n11_5_0 :n11_5_1 :n11_17_0 :n11_8_0 :n11_9_0 :n11_9_1 :n11_18_0 :n11_12_0 :n11_13_0 :n11_13_1 :n11_19_0" shape="146.68,165.85 159.48,165.62 159.88,163.39 160.42,162.60 161.19,162.03 162.19,161.68 163.41,161.55 163.17,148.75 160.94,148.35 160.16,147.80 159.59,147.04 159.24,146.04 159.10,144.82 146.30,145.05 145.90,147.28 145.36,148.07 144.59,148.64 143.60,148.99 142.38,149.13 142.61,161.92 144.84,162.33 145.63,162.87 146.20,163.64 146.55,164.63">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n12" type="traffic_light" x="303.08" y="152.62" incLanes="e22_12_0 e22_12_1 e13_12_0 e13_12_1 e02_12_0 e02_12_1 e11_12_0 e11_12_1" intLanes=":n12_0_0 :n12_1_0 :n12_1_1 :n12_16_0 :n12_4_0 :n12_5_0 :n12_5_1 :n12_17_0 :n12_8_0 :n12_9_0 :n12_9_1 :n12_18_0 :n12_12_0 :n12_13_0 :n12_13_1 :n12_19_0" shape="296.87,163.14 309.66,162.91 310.07,160.68 310.61,159.89 311.38,159.32 312.37,158.97 313.59,158.84 313.36,146.04 311.13,145.63 310.34,145.09 309.77,144.32 309.42,143.33 309.29,142.11 296.49,142.34 296.09,144.57 295.55,145.36 294.78,145.93 293.78,146.28 292.56,146.41 292.80,159.21 295.03,159.62 295.81,160.16 296.38,160.92 296.73,161.92">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n13" type="priority" x="453.26" y="149.92" incLanes="e23_13_0 e23_13_1 e03_13_0 e03_13_1 e12_13_0 e12_13_1" intLanes=":n13_0_0 :n13_1_0 :n13_1_1 :n13_3_0 :n13_3_1 :n13_8_0 :n13_6_0 :n13_7_0" shape="447.05,160.43 459.84,160.20 459.47,139.40 446.67,139.63 446.27,141.86 445.72,142.65 444.96,143.22 443.96,143.57 442.74,143.70 442.97,156.50 445.20,156.91 445.99,157.45 446.56,158.22 446.91,159.21">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="n20" type="priority" x="5.43" y="307.98" incLanes="e30_20_0 e30_20_1 e21_20_0 e21_20_1 e10_20_0 e10_20_1" intLanes=":n20_0_0 :n20_0_1 :n20_8_0 :n20_3_0 :n20_4_0 :n20_5_0 :n20_6_0 :n20_6_1" shape="-0.78,318.49 12.01,318.26 12.42,316.03 12.96,315.25 13.73,314.68 14.72,314.32 15.94,314.19 15.71,301.39 13.48,300.99 12.69,300.45 12.12,299.68 11.77,298.69 11.64,297.47 -1.16,297.70">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="n21" type="traffic_light" x="155.60" y="305.26" incLanes="e31_21_0 e31_21_1 e22_21_0 e22_21_1 e11_21_0 e11_21_1 e20_21_0 e20_21_1" intLanes=":n21_0_0 :n21_1_0 :n21_1_1 :n21_16_0 :n21_4_0 :n21_5_0 :n21_5_1 :n21_17_0 :n21_8_0 :n21_9_0 :n21_9_1 :n21_18_0 :n21_12_0 :n21_13_0 :n21_13_1 :n21_19_0" shape="149.39,315.78 162.19,315.55 162.59,313.32 163.13,312.53 163.90,311.96 164.90,311.61 166.12,311.48 165.88,298.68 163.65,298.27 162.87,297.73 162.30,296.96 161.95,295.97 161.81,294.75 149.01,294.98 148.61,297.21 148.07,298.00 147.30,298.57 146.31,298.92 145.09,299.05 145.32,311.85 147.55,312.26 148.34,312.80 148.91,313.56 149.26,314.56">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n22" type="traffic_light" x="305.78" y="302.55" incLanes="e32_22_0 e32_22_1 e23_22_0 e23_22_1 e12_22_0 e12_22_1 e21_22_0 e21_22_1" intLanes=":n22_0_0 :n22_1_0 :n22_1_1 :n22_16_0 :n22_4_0 :n22_5_0 :n22_5_1 :n22_17_0 :n22_8_0 :n22_9_0 :n22_9_1 :n22_18_0 :n22_12_0 :n22_13_0 :n22_13_1 :n22_19_0" shape="299.57,313.07 312.37,312.83 312.78,310.60 313.32,309.82 314.08,309.25 315.08,308.90 316.30,308.76 316.07,295.97 313.84,295.56 313.05,295.02 312.48,294.25 312.13,293.26 312.00,292.04 299.20,292.27 298.79,294.50 298.25,295.29 297.48,295.86 296.49,296.21 295.27,296.34 295.50,309.14 297.73,309.54 298.52,310.08 299.09,310.85 299.44,311.85">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="n23" type="priority" x="455.96" y="299.84" incLanes="e33_23_0 e33_23_1 e13_23_0 e13_23_1 e22_23_0 e22_23_1" intLanes=":n23_0_0 :n23_1_0 :n23_1_1 :n23_3_0 :n23_3_1 :n23_8_0 :n23_6_0 :n23_7_0" shape="449.75,310.36 462.55,310.13 462.17,289.33 449.37,289.56 448.97,291.79 448.43,292.58 447.66,293.15 446.67,293.50 445.45,293.63 445.68,306.43 447.91,306.83 448.69,307.37 449.26,308.14 449.62,309.14">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="n30" type="priority" x="8.14" y="457.90" incLanes="e31_30_0 e31_30_1 e20_30_0 e20_30_1" intLanes=":n30_0_0 :n30_0_1 :n30_2_0 :n30_2_1" shape="14.65,464.18 14.42,451.38 1.62,451.61 2.05,455.52 3.17,458.70 5.00,461.15 7.52,462.89 10.74,463.89">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n31" type="priority" x="158.31" y="455.18" incLanes="e32_31_0 e32_31_1 e21_31_0 e21_31_1 e30_31_0 e30_31_1" intLanes=":n31_0_0 :n31_0_1 :n31_8_0 :n31_3_0 :n31_4_0 :n31_5_0 :n31_6_0 :n31_6_1" shape="168.82,461.39 168.59,448.59 166.36,448.19 165.58,447.65 165.01,446.88 164.65,445.89 164.52,444.67 151.72,444.90 151.32,447.13 150.78,447.92 150.01,448.48 149.02,448.84 147.80,448.97 148.03,461.77">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="n32" type="priority" x="308.49" y="452.47" incLanes="e33_32_0 e33_32_1 e22_32_0 e22_32_1 e31_32_0 e31_32_1" intLanes=":n32_0_0 :n32_0_1 :n32_8_0 :n32_3_0 :n32_4_0 :n32_5_0 :n32_6_0 :n32_6_1" shape="319.00,458.68 318.77,445.88 316.54,445.48 315.76,444.94 315.19,444.17 314.84,443.17 314.70,441.95 301.90,442.18 301.50,444.41 300.96,445.20 300.19,445.77 299.20,446.12 297.98,446.26 298.21,459.05">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="n33" type="priority" x="458.66" y="449.76" incLanes="e23_33_0 e23_33_1 e32_33_0 e32_33_1" intLanes=":n33_0_0 :n33_0_1 :n33_2_0 :n33_2_1" shape="464.95,443.24 452.15,443.47 452.38,456.27 456.28,455.85 459.46,454.72 461.92,452.90 463.65,450.38 464.66,447.16">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":n01_8_0" type="internal" x="144.73" y="4.63" incLanes=":n01_7_0 e02_01_0 e02_01_1" intLanes=":n01_1_0 :n01_3_0 :n01_3_1"/>
    <junction id=":n02_8_0" type="internal" x="294.92" y="1.92" incLanes=":n02_7_0 e03_02_0 e03_02_1" intLanes=":n02_1_0 :n02_3_0 :n02_3_1"/>
    <junction id=":n10_8_0" type="internal" x="1.92" y="163.51" incLanes=":n10_2_0 e00_10_0 e00_10_1" intLanes=":n10_4_0 :n10_6_0 :n10_6_1"/>
    <junction id=":n11_16_0" type="internal" x="152.10" y="160.79" incLanes=":n11_3_0 e01_11_0 e01_11_1" intLanes=":n11_5_0 :n11_5_1 :n11_7_0 :n11_8_0 :n11_9_0 :n11_9_1 :n11_13_0 :n11_13_1 :n11_15_0"/>
    <junction id=":n11_17_0" type="internal" x="158.34" y="156.13" incLanes=":n11_7_0 e10_11_0 e10_11_1" intLanes=":n11_1_0 :n11_1_1 :n11_3_0 :n11_9_0 :n11_9_1 :n11_11_0 :n11_12_0 :n11_13_0 :n11_13_1"/>
    <junction id=":n11_18_0" type="internal" x="153.68" y="149.89" incLanes=":n11_11_0 e21_11_0 e21_11_1" intLanes=":n11_0_0 :n11_1_0 :n11_1_1 :n11_5_0 :n11_5_1 :n11_7_0 :n11_13_0 :n11_13_1 :n11_15_0"/>
    <junction id=":n11_19_0" type="internal" x="147.44" y="154.54" incLanes=":n11_15_0 e12_11_0 e12_11_1" intLanes=":n11_1_0 :n11_1_1 :n11_3_0 :n11_4_0 :n11_5_0 :n11_5_1 :n11_9_0 :n11_9_1 :n11_11_0"/>
    <junction id=":n12_16_0" type="internal" x="302.29" y="158.08" incLanes=":n12_3_0 e02_12_0 e02_12_1" intLanes=":n12_5_0 :n12_5_1 :n12_7_0 :n12_8_0 :n12_9_0 :n12_9_1 :n12_13_0 :n12_13_1 :n12_15_0"/>
    <junction id=":n12_17_0" type="internal" x="308.53" y="153.42" incLanes=":n12_7_0 e11_12_0 e11_12_1" intLanes=":n12_1_0 :n12_1_1 :n12_3_0 :n12_9_0 :n12_9_1 :n12_11_0 :n12_12_0 :n12_13_0 :n12_13_1"/>
    <junction id=":n12_18_0" type="internal" x="303.87" y="147.17" incLanes=":n12_11_0 e22_12_0 e22_12_1" intLanes=":n12_0_0 :n12_1_0 :n12_1_1 :n12_5_0 :n12_5_1 :n12_7_0 :n12_13_0 :n12_13_1 :n12_15_0"/>
    <junction id=":n12_19_0" type="internal" x="297.63" y="151.83" incLanes=":n12_15_0 e13_12_0 e13_12_1" intLanes=":n12_1_0 :n12_1_1 :n12_3_0 :n12_4_0 :n12_5_0 :n12_5_1 :n12_9_0 :n12_9_1 :n12_11_0"/>
    <junction id=":n13_8_0" type="internal" x="454.05" y="144.46" incLanes=":n13_5_0 e23_13_0 e23_13_1" intLanes=":n13_1_0 :n13_1_1 :n13_7_0"/>
    <junction id=":n20_8_0" type="internal" x="4.63" y="313.43" incLanes=":n20_2_0 e10_20_0 e10_20_1" intLanes=":n20_4_0 :n20_6_0 :n20_6_1"/>
    <junction id=":n21_16_0" type="internal" x="154.81" y="310.72" incLanes=":n21_3_0 e11_21_0 e11_21_1" intLanes=":n21_5_0 :n21_5_1 :n21_7_0 :n21_8_0 :n21_9_0 :n21_9_1 :n21_13_0 :n21_13_1 :n21_15_0"/>
    <junction id=":n21_17_0" type="internal" x="161.05" y="306.06" incLanes=":n21_7_0 e20_21_0 e20_21_1" intLanes=":n21_1_0 :n21_1_1 :n21_3_0 :n21_9_0 :n21_9_1 :n21_11_0 :n21_12_0 :n21_13_0 :n21_13_1"/>
    <junction id=":n21_18_0" type="internal" x="156.39" y="299.81" incLanes=":n21_11_0 e31_21_0 e31_21_1" intLanes=":n21_0_0 :n21_1_0 :n21_1_1 :n21_5_0 :n21_5_1 :n21_7_0 :n21_13_0 :n21_13_1 :n21_15_0"/>
    <junction id=":n21_19_0" type="internal" x="150.15" y="304.47" incLanes=":n21_15_0 e22_21_0 e22_21_1" intLanes=":n21_1_0 :n21_1_1 :n21_3_0 :n21_4_0 :n21_5_0 :n21_5_1 :n21_9_0 :n21_9_1 :n21_11_0"/>
    <junction id=":n22_16_0" type="internal" x="304.99" y="308.00" incLanes=":n22_3_0 e12_22_0 e12_22_1" intLanes=":n22_5_0 :n22_5_1 :n22_7_0 :n22_8_0 :n22_9_0 :n22_9_1 :n22_13_0 :n22_13_1 :n22_15_0"/>
    <junction id=":n22_17_0" type="internal" x="311.24" y="303.34" incLanes=":n22_7_0 e21_22_0 e21_22_1" intLanes=":n22_1_0 :n22_1_1 :n22_3_0 :n22_9_0 :n22_9_1 :n22_11_0 :n22_12_0 :n22_13_0 :n22_13_1"/>
    <junction id=":n22_18_0" type="internal" x="306.58" y="297.10" incLanes=":n22_11_0 e32_22_0 e32_22_1" intLanes=":n22_0_0 :n22_1_0 :n22_1_1 :n22_5_0 :n22_5_1 :n22_7_0 :n22_13_0 :n22_13_1 :n22_15_0"/>
    <junction id=":n22_19_0" type="internal" x="300.33" y="301.76" incLanes=":n22_15_0 e23_22_0 e23_22_1" intLanes=":n22_1_0 :n22_1_1 :n22_3_0 :n22_4_0 :n22_5_0 :n22_5_1 :n22_9_0 :n22_9_1 :n22_11_0"/>
    <junction id=":n23_8_0" type="internal" x="456.75" y="294.39" incLanes=":n23_5_0 e33_23_0 e33_23_1" intLanes=":n23_1_0 :n23_1_1 :n23_7_0"/>
    <junction id=":n31_8_0" type="internal" x="163.76" y="455.97" incLanes=":n31_2_0 e30_31_0 e30_31_1" intLanes=":n31_4_0 :n31_6_0 :n31_6_1"/>
    <junction id=":n32_8_0" type="internal" x="313.94" y="453.26" incLanes=":n32_2_0 e31_32_0 e31_32_1" intLanes=":n32_4_0 :n32_6_0 :n32_6_1"/>

    <connection from="e00_01" to="e01_02" fromLane="0" toLane="0" via=":n01_5_0" dir="s" state="M"/>
    <connection from="e00_01" to="e01_02" fromLane="1" toLane="1" via=":n01_5_1" dir="s" state="M"/>
    <connection from="e00_01" to="e01_11" fromLane="1" toLane="1" via=":n01_7_0" dir="l" state="m"/>
    <connection from="e00_10" to="e10_11" fromLane="0" toLane="0" via=":n10_5_0" dir="r" state="M"/>
    <connection from="e00_10" to="e10_20" fromLane="0" toLane="0" via=":n10_6_0" dir="s" state="M"/>
    <connection from="e00_10" to="e10_20" fromLane="1" toLane="1" via=":n10_6_1" dir="s" state="M"/>
    <connection from="e01_00" to="e00_10" fromLane="0" toLane="0" via=":n00_2_0" dir="r" state="M"/>
    <connection from="e01_00" to="e00_10" fromLane="1" toLane="1" via=":n00_2_1" dir="r" state="M"/>
    <connection from="e01_02" to="e02_03" fromLane="0" toLane="0" via=":n02_5_0" dir="s" state="M"/>
    <connection from="e01_02" to="e02_03" fromLane="1" toLane="1" via=":n02_5_1" dir="s" state="M"/>
    <connection from="e01_02" to="e02_12" fromLane="1" toLane="1" via=":n02_7_0" dir="l" state="m"/>
    <connection from="e01_11" to="e11_12" fromLane="0" toLane="0" via=":n11_8_0" tl="n11" linkIndex="8" dir="r" state="O"/>
    <connection from="e01_11" to="e11_21" fromLane="0" toLane="0" via=":n11_9_0" tl="n11" linkIndex="9" dir="s" state="O"/>
    <connection from="e01_11" to="e11_21" fromLane="1" toLane="1" via=":n11_9_1" tl="n11" linkIndex="10" dir="s" state="O"/>
    <connection from="e01_11" to="e11_10" fromLane="1" toLane="1" via=":n11_11_0" tl="n11" linkIndex="11" dir="l" state="o"/>
    <connection from="e02_01" to="e01_11" fromLane="0" toLane="0" via=":n01_2_0" dir="r" state="M"/>
    <connection from="e02_01" to="e01_00" fromLane="0" toLane="0" via=":n01_3_0" dir="s" state="M"/>
    <connection from="e02_01" to="e01_00" fromLane="1" toLane="1" via=":n01_3_1" dir="s" state="M"/>
    <connection from="e02_03" to="e03_13" fromLane="0" toLane="0" via=":n03_2_0" dir="l" state="M"/>
    <connection from="e02_03" to="e03_13" fromLane="1" toLane="1" via=":n03_2_1" dir="l" state="M"/>
    <connection from="e02_12" to="e12_13" fromLane="0" toLane="0" via=":n12_8_0" tl="n12" linkIndex="8" dir="r" state="O"/>
    <connection from="e02_12" to="e12_22" fromLane="0" toLane="0" via=":n12_9_0" tl="n12" linkIndex="9" dir="s" state="O"/>
    <connection from="e02_12" to="e12_22" fromLane="1" toLane="1" via=":n12_9_1" tl="n12" linkIndex="10" dir="s" state="O"/>
    <connection from="e02_12" to="e12_11" fromLane="1" toLane="1" via=":n12_11_0" tl="n12" linkIndex="11" dir="l" state="o"/>
    <connection from="e03_02" to="e02_12" fromLane="0" toLane="0" via=":n02_2_0" dir="r" state="M"/>
    <connection from="e03_02" to="e02_01" fromLane="0" toLane="0" via=":n02_3_0" dir="s" state="M"/>
    <connection from="e03_02" to="e02_01" fromLane="1" toLane="1" via=":n02_3_1" dir="s" state="M"/>
    <connection from="e03_13" to="e13_23" fromLane="0" toLane="0" via=":n13_3_0" dir="s" state="M"/>
    <connection from="e03_13" to="e13_23" fromLane="1" toLane="1" via=":n13_3_1" dir="s" state="M"/>
    <connection from="e03_13" to="e13_12" fromLane="1" toLane="1" via=":n13_5_0" dir="l" state="m"/>
    <connection from="e10_00" to="e00_01" fromLane="0" toLane="0" via=":n00_0_0" dir="l" state="M"/>
    <connection from="e10_00" to="e00_01" fromLane="1" toLane="1" via=":n00_0_1" dir="l" state="M"/>
    <connection from="e10_11" to="e11_01" fromLane="0" toLane="0" via=":n11_12_0" tl="n11" linkIndex="12" dir="r" state="o"/>
    <connection from="e10_11" to="e11_12" fromLane="0" toLane="0" via=":n11_13_0" tl="n11" linkIndex="13" dir="s" state="o"/>
    <connection from="e10_11" to="e11_12" fromLane="1" toLane="1" via=":n11_13_1" tl="n11" linkIndex="14" dir="s" state="o"/>
    <connection from="e10_11" to="e11_21" fromLane="1" toLane="1" via=":n11_15_0" tl="n11" linkIndex="15" dir="l" state="o"/>
    <connection from="e10_20" to="e20_21" fromLane="0" toLane="0" via=":n20_5_0" dir="r" state="M"/>
    <connection from="e10_20" to="e20_30" fromLane="0" toLane="0" via=":n20_6_0" dir="s" state="M"/>
    <connection from="e10_20" to="e20_30" fromLane="1" toLane="1" via=":n20_6_1" dir="s" state="M"/>
    <connection from="e11_01" to="e01_00" fromLane="0" toLane="0" via=":n01_0_0" dir="r" state="m"/>
    <connection from="e11_01" to="e01_02" fromLane="1" toLane="1" via=":n01_1_0" dir="l" state="m"/>
    <connection from="e11_10" to="e10_20" fromLane="0" toLane="0" via=":n10_3_0" dir="r" state="m"/>
    <connection from="e11_10" to="e10_00" fromLane="1" toLane="1" via=":n10_4_0" dir="l" state="m"/>
    <connection from="e11_12" to="e12_02" fromLane="0" toLane="0" via=":n12_12_0" tl="n12" linkIndex="12" dir="r" state="o"/>
    <connection from="e11_12" to="e12_13" fromLane="0" toLane="0" via=":n12_13_0" tl="n12" linkIndex="13" dir="s" state="o"/>
    <connection from="e11_12" to="e12_13" fromLane="1" toLane="1" via=":n12_13_1" tl="n12" linkIndex="14" dir="s" state="o"/>
    <connection from="e11_12" to="e12_22" fromLane="1" toLane="1" via=":n12_15_0" tl="n12" linkIndex="15" dir="l" state="o"/>
    <connection from="e11_21" to="e21_22" fromLane="0" toLane="0" via=":n21_8_0" tl="n21" linkIndex="8" dir="r" state="O"/>
    <connection from="e11_21" to="e21_31" fromLane="0" toLane="0" via=":n21_9_0" tl="n21" linkIndex="9" dir="s" state="O"/>
    <connection from="e11_21" to="e21_31" fromLane="1" toLane="1" via=":n21_9_1" tl="n21" linkIndex="10" dir="s" state="O"/>
    <connection from="e11_21" to="e21_20" fromLane="1" toLane="1" via=":n21_11_0" tl="n21" linkIndex="11" dir="l" state="o"/>
    <connection from="e12_02" to="e02_01" fromLane="0" toLane="0" via=":n02_0_0" dir="r" state="m"/>
    <connection from="e12_02" to="e02_03" fromLane="1" toLane="1" via=":n02_1_0" dir="l" state="m"/>
    <connection from="e12_11" to="e11_21" fromLane="0" toLane="0" via=":n11_4_0" tl="n11" linkIndex="4" dir="r" state="o"/>
    <connection from="e12_11" to="e11_10" fromLane="0" toLane="0" via=":n11_5_0" tl="n11" linkIndex="5" dir="s" state="o"/>
    <connection from="e12_11" to="e11_10" fromLane="1" toLane="1" via=":n11_5_1" tl="n11" linkIndex="6" dir="s" state="o"/>
    <connection from="e12_11" to="e11_01" fromLane="1" toLane="1" via=":n11_7_0" tl="n11" linkIndex="7" dir="l" state="o"/>
    <connection from="e12_13" to="e13_03" fromLane="0" toLane="0" via=":n13_6_0" dir="r" state="m"/>
    <connection from="e12_13" to="e13_23" fromLane="1" toLane="1" via=":n13_7_0" dir="l" state="m"/>
    <connection from="e12_22" to="e22_23" fromLane="0" toLane="0" via=":n22_8_0" tl="n22" linkIndex="8" dir="r" state="O"/>
    <connection from="e12_22" to="e22_32" fromLane="0" toLane="0" via=":n22_9_0" tl="n22" linkIndex="9" dir="s" state="O"/>
    <connection from="e12_22" to="e22_32" fromLane="1" toLane="1" via=":n22_9_1" tl="n22" linkIndex="10" dir="s" state="O"/>
    <connection from="e12_22" to="e22_21" fromLane="1" toLane="1" via=":n22_11_0" tl="n22" linkIndex="11" dir="l" state="o"/>
    <connection from="e13_03" to="e03_02" fromLane="0" toLane="0" via=":n03_0_0" dir="r" state="M"/>
    <connection from="e13_03" to="e03_02" fromLane="1" toLane="1" via=":n03_0_1" dir="r" state="M"/>
    <connection from="e13_12" to="e12_22" fromLane="0" toLane="0" via=":n12_4_0" tl="n12" linkIndex="4" dir="r" state="o"/>
    <connection from="e13_12" to="e12_11" fromLane="0" toLane="0" via=":n12_5_0" tl="n12" linkIndex="5" dir="s" state="o"/>
    <connection from="e13_12" to="e12_11" fromLane="1" toLane="1" via=":n12_5_1" tl="n12" linkIndex="6" dir="s" state="o"/>
    <connection from="e13_12" to="e12_02" fromLane="1" toLane="1" via=":n12_7_0" tl="n12" linkIndex="7" dir="l" state="o"/>
    <connection from="e13_23" to="e23_33" fromLane="0" toLane="0" via=":n23_3_0" dir="s" state="M"/>
    <connection from="e13_23" to="e23_33" fromLane="1" toLane="1" via=":n23_3_1" dir="s" state="M"/>
    <connection from="e13_23" to="e23_22" fromLane="1" toLane="1" via=":n23_5_0" dir="l" state="m"/>
    <connection from="e20_10" to="e10_00" fromLane="0" toLane="0" via=":n10_0_0" dir="s" state="M"/>
    <connection from="e20_10" to="e10_00" fromLane="1" toLane="1" via=":n10_0_1" dir="s" state="M"/>
    <connection from="e20_10" to="e10_11" fromLane="1" toLane="1" via=":n10_2_0" dir="l" state="m"/>
    <connection from="e20_21" to="e21_11" fromLane="0" toLane="0" via=":n21_12_0" tl="n21" linkIndex="12" dir="r" state="o"/>
    <connection from="e20_21" to="e21_22" fromLane="0" toLane="0" via=":n21_13_0" tl="n21" linkIndex="13" dir="s" state="o"/>
    <connection from="e20_21" to="e21_22" fromLane="1" toLane="1" via=":n21_13_1" tl="n21" linkIndex="14" dir="s" state="o"/>
    <connection from="e20_21" to="e21_31" fromLane="1" toLane="1" via=":n21_15_0" tl="n21" linkIndex="15" dir="l" state="o"/>
    <connection from="e20_30" to="e30_31" fromLane="0" toLane="0" via=":n30_2_0" dir="r" state="M"/>
    <connection from="e20_30" to="e30_31" fromLane="1" toLane="1" via=":n30_2_1" dir="r" state="M"/>
    <connection from="e21_11" to="e11_10" fromLane="0" toLane="0" via=":n11_0_0" tl="n11" linkIndex="0" dir="r" state="O"/>
    <connection from="e21_11" to="e11_01" fromLane="0" toLane="0" via=":n11_1_0" tl="n11" linkIndex="1" dir="s" state="O"/>
    <connection from="e21_11" to="e11_01" fromLane="1" toLane="1" via=":n11_1_1" tl="n11" linkIndex="2" dir="s" state="O"/>
    <connection from="e21_11" to="e11_12" fromLane="1" toLane="1" via=":n11_3_0" tl="n11" linkIndex="3" dir="l" state="o"/>
    <connection from="e21_20" to="e20_30" fromLane="0" toLane="0" via=":n20_3_0" dir="r" state="m"/>
    <connection from="e21_20" to="e20_10" fromLane="1" toLane="1" via=":n20_4_0" dir="l" state="m"/>
    <connection from="e21_22" to="e22_12" fromLane="0" toLane="0" via=":n22_12_0" tl="n22" linkIndex="12" dir="r" state="o"/>
    <connection from="e21_22" to="e22_23" fromLane="0" toLane="0" via=":n22_13_0" tl="n22" linkIndex="13" dir="s" state="o"/>
    <connection from="e21_22" to="e22_23" fromLane="1" toLane="1" via=":n22_13_1" tl="n22" linkIndex="14" dir="s" state="o"/>
    <connection from="e21_22" to="e22_32" fromLane="1" toLane="1" via=":n22_15_0" tl="n22" linkIndex="15" dir="l" state="o"/>
    <connection from="e21_31" to="e31_32" fromLane="0" toLane="0" via=":n31_3_0" dir="r" state="m"/>
    <connection from="e21_31" to="e31_30" fromLane="1" toLane="1" via=":n31_4_0" dir="l" state="m"/>
    <connection from="e22_12" to="e12_11" fromLane="0" toLane="0" via=":n12_0_0" tl="n12" linkIndex="0" dir="r" state="O"/>
    <connection from="e22_12" to="e12_02" fromLane="0" toLane="0" via=":n12_1_0" tl="n12" linkIndex="1" dir="s" state="O"/>
    <connection from="e22_12" to="e12_02" fromLane="1" toLane="1" via=":n12_1_1" tl="n12" linkIndex="2" dir="s" state="O"/>
    <connection from="e22_12" to="e12_13" fromLane="1" toLane="1" via=":n12_3_0" tl="n12" linkIndex="3" dir="l" state="o"/>
    <connection from="e22_21" to="e21_31" fromLane="0" toLane="0" via=":n21_4_0" tl="n21" linkIndex="4" dir="r" state="o"/>
    <connection from="e22_21" to="e21_20" fromLane="0" toLane="0" via=":n21_5_0" tl="n21" linkIndex="5" dir="s" state="o"/>
    <connection from="e22_21" to="e21_20" fromLane="1" toLane="1" via=":n21_5_1" tl="n21" linkIndex="6" dir="s" state="o"/>
    <connection from="e22_21" to="e21_11" fromLane="1" toLane="1" via=":n21_7_0" tl="n21" linkIndex="7" dir="l" state="o"/>
    <connection from="e22_23" to="e23_13" fromLane="0" toLane="0" via=":n23_6_0" dir="r" state="m"/>
    <connection from="e22_23" to="e23_33" fromLane="1" toLane="1" via=":n23_7_0" dir="l" state="m"/>
    <connection from="e22_32" to="e32_33" fromLane="0" toLane="0" via=":n32_3_0" dir="r" state="m"/>
    <connection from="e22_32" to="e32_31" fromLane="1" toLane="1" via=":n32_4_0" dir="l" state="m"/>
    <connection from="e23_13" to="e13_12" fromLane="0" toLane="0" via=":n13_0_0" dir="r" state="M"/>
    <connection from="e23_13" to="e13_03" fromLane="0" toLane="0" via=":n13_1_0" dir="s" state="M"/>
    <connection from="e23_13" to="e13_03" fromLane="1" toLane="1" via=":n13_1_1" dir="s" state="M"/>
    <connection from="e23_22" to="e22_32" fromLane="0" toLane="0" via=":n22_4_0" tl="n22" linkIndex="4" dir="r" state="o"/>
    <connection from="e23_22" to="e22_21" fromLane="0" toLane="0" via=":n22_5_0" tl="n22" linkIndex="5" dir="s" state="o"/>
    <connection from="e23_22" to="e22_21" fromLane="1" toLane="1" via=":n22_5_1" tl="n22" linkIndex="6" dir="s" state="o"/>
    <connection from="e23_22" to="e22_12" fromLane="1" toLane="1" via=":n22_7_0" tl="n22" linkIndex="7" dir="l" state="o"/>
    <connection from="e23_33" to="e33_32" fromLane="0" toLane="0" via=":n33_0_0" dir="l" state="M"/>
    <connection from="e23_33" to="e33_32" fromLane="1" toLane="1" via=":n33_0_1" dir="l" state="M"/>
    <connection from="e30_20" to="e20_10" fromLane="0" toLane="0" via=":n20_0_0" dir="s" state="M"/>
    <connection from="e30_20" to="e20_10" fromLane="1" toLane="1" via=":n20_0_1" dir="s" state="M"/>
    <connection from="e30_20" to="e20_21" fromLane="1" toLane="1" via=":n20_2_0" dir="l" state="m"/>
    <connection from="e30_31" to="e31_21" fromLane="0" toLane="0" via=":n31_5_0" dir="r" state="M"/>
    <connection from="e30_31" to="e31_32" fromLane="0" toLane="0" via=":n31_6_0" dir="s" state="M"/>
    <connection from="e30_31" to="e31_32" fromLane="1" toLane="1" via=":n31_6_1" dir="s" state="M"/>
    <connection from="e31_21" to="e21_20" fromLane="0" toLane="0" via=":n21_0_0" tl="n21" linkIndex="0" dir="r" state="O"/>
    <connection from="e31_21" to="e21_11" fromLane="0" toLane="0" via=":n21_1_0" tl="n21" linkIndex="1" dir="s" state="O"/>
    <connection from="e31_21" to="e21_11" fromLane="1" toLane="1" via=":n21_1_1" tl="n21" linkIndex="2" dir="s" state="O"/>
    <connection from="e31_21" to="e21_22" fromLane="1" toLane="1" via=":n21_3_0" tl="n21" linkIndex="3" dir="l" state="o"/>
    <connection from="e31_30" to="e30_20" fromLane="0" toLane="0" via=":n30_0_0" dir="l" state="M"/>
    <connection from="e31_30" to="e30_20" fromLane="1" toLane="1" via=":n30_0_1" dir="l" state="M"/>
    <connection from="e31_32" to="e32_22" fromLane="0" toLane="0" via=":n32_5_0" dir="r" state="M"/>
    <connection from="e31_32" to="e32_33" fromLane="0" toLane="0" via=":n32_6_0" dir="s" state="M"/>
    <connection from="e31_32" to="e32_33" fromLane="1" toLane="1" via=":n32_6_1" dir="s" state="M"/>
    <connection from="e32_22" to="e22_21" fromLane="0" toLane="0" via=":n22_0_0" tl="n22" linkIndex="0" dir="r" state="O"/>
    <connection from="e32_22" to="e22_12" fromLane="0" toLane="0" via=":n22_1_0" tl="n22" linkIndex="1" dir="s" state="O"/>
    <connection from="e32_22" to="e22_12" fromLane="1" toLane="1" via=":n22_1_1" tl="n22" linkIndex="2" dir="s" state="O"/>
    <connection from="e32_22" to="e22_23" fromLane="1" toLane="1" via=":n22_3_0" tl="n22" linkIndex="3" dir="l" state="o"/>
    <connection from="e32_31" to="e31_30" fromLane="0" toLane="0" via=":n31_0_0" dir="s" state="M"/>
    <connection from="e32_31" to="e31_30" fromLane="1" toLane="1" via=":n31_0_1" dir="s" state="M"/>
    <connection from="e32_31" to="e31_21" fromLane="1" toLane="1" via=":n31_2_0" dir="l" state="m"/>
    <connection from="e32_33" to="e33_23" fromLane="0" toLane="0" via=":n33_2_0" dir="r" state="M"/>
    <connection from="e32_33" to="e33_23" fromLane="1" toLane="1" via=":n33_2_1" dir="r" state="M"/>
    <connection from="e33_23" to="e23_22" fromLane="0" toLane="0" via=":n23_0_0" dir="r" state="M"/>
    <connection from="e33_23" to="e23_13" fromLane="0" toLane="0" via=":n23_1_0" dir="s" state="M"/>
    <connection from="e33_23" to="e23_13" fromLane="1" toLane="1" via=":n23_1_1" dir="s" state="M"/>
    <connection from="e33_32" to="e32_31" fromLane="0" toLane="0" via=":n32_0_0" dir="s" state="M"/>
    <connection from="e33_32" to="e32_31" fromLane="1" toLane="1" via=":n32_0_1" dir="s" state="M"/>
    <connection from="e33_32" to="e32_22" fromLane="1" toLane="1" via=":n32_2_0" dir="l" state="m"/>

    <connection from=":n00_0" to="e00_01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n00_0" to="e00_01" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":n00_2" to="e00_10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n00_2" to="e00_10" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":n01_0" to="e01_00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n01_1" to="e01_02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n01_2" to="e01_11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n01_3" to="e01_00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_3" to="e01_00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n01_5" to="e01_02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_5" to="e01_02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n01_7" to="e01_11" fromLane="0" toLane="1" via=":n01_8_0" dir="l" state="m"/>
    <connection from=":n01_8" to="e01_11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n02_0" to="e02_01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n02_1" to="e02_03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n02_2" to="e02_12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n02_3" to="e02_01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_3" to="e02_01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n02_5" to="e02_03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_5" to="e02_03" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n02_7" to="e02_12" fromLane="0" toLane="1" via=":n02_8_0" dir="l" state="m"/>
    <connection from=":n02_8" to="e02_12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n03_0" to="e03_02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n03_0" to="e03_02" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":n03_2" to="e03_13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n03_2" to="e03_13" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":n10_0" to="e10_00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_0" to="e10_00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n10_2" to="e10_11" fromLane="0" toLane="1" via=":n10_8_0" dir="l" state="m"/>
    <connection from=":n10_8" to="e10_11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n10_3" to="e10_20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n10_4" to="e10_00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n10_5" to="e10_11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n10_6" to="e10_20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_6" to="e10_20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n11_0" to="e11_10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_1" to="e11_01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_1" to="e11_01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n11_3" to="e11_12" fromLane="0" toLane="1" via=":n11_16_0" dir="l" state="m"/>
    <connection from=":n11_16" to="e11_12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n11_4" to="e11_21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_5" to="e11_10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_5" to="e11_10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n11_7" to="e11_01" fromLane="0" toLane="1" via=":n11_17_0" dir="l" state="m"/>
    <connection from=":n11_17" to="e11_01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n11_8" to="e11_12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_9" to="e11_21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_9" to="e11_21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n11_11" to="e11_10" fromLane="0" toLane="1" via=":n11_18_0" dir="l" state="m"/>
    <connection from=":n11_18" to="e11_10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n11_12" to="e11_01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n11_13" to="e11_12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_13" to="e11_12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n11_15" to="e11_21" fromLane="0" toLane="1" via=":n11_19_0" dir="l" state="m"/>
    <connection from=":n11_19" to="e11_21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n12_0" to="e12_11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n12_1" to="e12_02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_1" to="e12_02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n12_3" to="e12_13" fromLane="0" toLane="1" via=":n12_16_0" dir="l" state="m"/>
    <connection from=":n12_16" to="e12_13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n12_4" to="e12_22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n12_5" to="e12_11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_5" to="e12_11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n12_7" to="e12_02" fromLane="0" toLane="1" via=":n12_17_0" dir="l" state="m"/>
    <connection from=":n12_17" to="e12_02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n12_8" to="e12_13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n12_9" to="e12_22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_9" to="e12_22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n12_11" to="e12_11" fromLane="0" toLane="1" via=":n12_18_0" dir="l" state="m"/>
    <connection from=":n12_18" to="e12_11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n12_12" to="e12_02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n12_13" to="e12_13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_13" to="e12_13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n12_15" to="e12_22" fromLane="0" toLane="1" via=":n12_19_0" dir="l" state="m"/>
    <connection from=":n12_19" to="e12_22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n13_0" to="e13_12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_1" to="e13_03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_1" to="e13_03" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n13_3" to="e13_23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_3" to="e13_23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n13_5" to="e13_12" fromLane="0" toLane="1" via=":n13_8_0" dir="l" state="m"/>
    <connection from=":n13_8" to="e13_12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n13_6" to="e13_03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n13_7" to="e13_23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n20_0" to="e20_10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_0" to="e20_10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n20_2" to="e20_21" fromLane="0" toLane="1" via=":n20_8_0" dir="l" state="m"/>
    <connection from=":n20_8" to="e20_21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n20_3" to="e20_30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n20_4" to="e20_10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n20_5" to="e20_21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n20_6" to="e20_30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_6" to="e20_30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n21_0" to="e21_20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_1" to="e21_11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_1" to="e21_11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n21_3" to="e21_22" fromLane="0" toLane="1" via=":n21_16_0" dir="l" state="m"/>
    <connection from=":n21_16" to="e21_22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n21_4" to="e21_31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_5" to="e21_20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_5" to="e21_20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n21_7" to="e21_11" fromLane="0" toLane="1" via=":n21_17_0" dir="l" state="m"/>
    <connection from=":n21_17" to="e21_11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n21_8" to="e21_22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_9" to="e21_31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_9" to="e21_31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n21_11" to="e21_20" fromLane="0" toLane="1" via=":n21_18_0" dir="l" state="m"/>
    <connection from=":n21_18" to="e21_20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n21_12" to="e21_11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n21_13" to="e21_22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_13" to="e21_22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n21_15" to="e21_31" fromLane="0" toLane="1" via=":n21_19_0" dir="l" state="m"/>
    <connection from=":n21_19" to="e21_31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n22_0" to="e22_21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n22_1" to="e22_12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_1" to="e22_12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n22_3" to="e22_23" fromLane="0" toLane="1" via=":n22_16_0" dir="l" state="m"/>
    <connection from=":n22_16" to="e22_23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n22_4" to="e22_32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n22_5" to="e22_21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_5" to="e22_21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n22_7" to="e22_12" fromLane="0" toLane="1" via=":n22_17_0" dir="l" state="m"/>
    <connection from=":n22_17" to="e22_12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n22_8" to="e22_23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n22_9" to="e22_32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_9" to="e22_32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n22_11" to="e22_21" fromLane="0" toLane="1" via=":n22_18_0" dir="l" state="m"/>
    <connection from=":n22_18" to="e22_21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n22_12" to="e22_12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n22_13" to="e22_23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_13" to="e22_23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n22_15" to="e22_32" fromLane="0" toLane="1" via=":n22_19_0" dir="l" state="m"/>
    <connection from=":n22_19" to="e22_32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n23_0" to="e23_22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_1" to="e23_13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_1" to="e23_13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n23_3" to="e23_33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_3" to="e23_33" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n23_5" to="e23_22" fromLane="0" toLane="1" via=":n23_8_0" dir="l" state="m"/>
    <connection from=":n23_8" to="e23_22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n23_6" to="e23_13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n23_7" to="e23_33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n30_0" to="e30_20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n30_0" to="e30_20" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":n30_2" to="e30_31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n30_2" to="e30_31" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":n31_0" to="e31_30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_0" to="e31_30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n31_2" to="e31_21" fromLane="0" toLane="1" via=":n31_8_0" dir="l" state="m"/>
    <connection from=":n31_8" to="e31_21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n31_3" to="e31_32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n31_4" to="e31_30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n31_5" to="e31_21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n31_6" to="e31_32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_6" to="e31_32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n32_0" to="e32_31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_0" to="e32_31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n32_2" to="e32_22" fromLane="0" toLane="1" via=":n32_8_0" dir="l" state="m"/>
    <connection from=":n32_8" to="e32_22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n32_3" to="e32_33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n32_4" to="e32_31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n32_5" to="e32_22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n32_6" to="e32_33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_6" to="e32_33" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n33_0" to="e33_32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n33_0" to="e33_32" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":n33_2" to="e33_23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n33_2" to="e33_23" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
