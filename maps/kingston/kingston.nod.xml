<?xml version="1.0" encoding="UTF-8"?>
<!-- Kingston, Ontario-like network, SUMO plain XML, WGS84 lon/lat (x=lon y=lat z=m).
     Laid out by tools/layout_plain.py; see README.md. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="on_qu" x="-76.4793242" y="44.2323138" type="traffic_light" tlType="static"/>
    <node id="on_pr" x="-76.4800000" y="44.2314000" type="traffic_light" tlType="static"/>
    <node id="on_br" x="-76.4806170" y="44.2305657" type="traffic_light" tlType="static"/>
    <node id="on_jo" x="-76.4812634" y="44.2296916" type="traffic_light" tlType="static"/>
    <node id="on_ea" x="-76.4824680" y="44.2280626" type="priority"/>
    <node id="ki_qu" x="-76.4805952" y="44.2327997" type="traffic_light" tlType="static"/>
    <node id="ki_pr" x="-76.4812709" y="44.2318859" type="traffic_light" tlType="static"/>
    <node id="ki_br" x="-76.4818879" y="44.2310515" type="traffic_light" tlType="static"/>
    <node id="ki_jo" x="-76.4825343" y="44.2301775" type="traffic_light" tlType="static"/>
    <node id="ki_ea" x="-76.4837389" y="44.2285485" type="traffic_light" tlType="static"/>
    <node id="ki_ws" x="-76.4844441" y="44.2275950" type="traffic_light" tlType="static"/>
    <node id="we_qu" x="-76.4818661" y="44.2332856" type="priority"/>
    <node id="we_pr" x="-76.4825418" y="44.2323718" type="traffic_light" tlType="static"/>
    <node id="we_br" x="-76.4831588" y="44.2315374" type="allway_stop"/>
    <node id="we_jo" x="-76.4838052" y="44.2306633" type="traffic_light" tlType="static"/>
    <node id="we_ea" x="-76.4850098" y="44.2290344" type="allway_stop"/>
    <node id="we_ws" x="-76.4857150" y="44.2280808" type="priority"/>
    <node id="ba_qu" x="-76.4831370" y="44.2337714" type="priority"/>
    <node id="ba_pr" x="-76.4838128" y="44.2328576" type="traffic_light" tlType="static"/>
    <node id="ba_br" x="-76.4844298" y="44.2320233" type="traffic_light" tlType="static"/>
    <node id="ba_jo" x="-76.4850762" y="44.2311492" type="traffic_light" tlType="static"/>
    <node id="ba_ea" x="-76.4862808" y="44.2295203" type="traffic_light" tlType="static"/>
    <node id="ba_ws" x="-76.4869859" y="44.2285667" type="priority"/>
    <node id="mo_qu" x="-76.4844079" y="44.2342573" type="priority" radius="12"/>
    <node id="mo_pr" x="-76.4850837" y="44.2333435" type="traffic_light" tlType="static"/>
    <node id="sy_br" x="-76.4857007" y="44.2325092" type="allway_stop"/>
    <node id="sy_jo" x="-76.4863471" y="44.2316351" type="traffic_light" tlType="static"/>
    <node id="sy_ea" x="-76.4875517" y="44.2300061" type="allway_stop"/>
    <node id="sy_ws" x="-76.4882568" y="44.2290526" type="priority"/>
    <node id="cl_qu" x="-76.4861762" y="44.2349333" type="priority"/>
    <node id="cl_pr" x="-76.4868519" y="44.2340195" type="traffic_light" tlType="static"/>
    <node id="cl_br" x="-76.4874689" y="44.2331852" type="allway_stop"/>
    <node id="cl_jo" x="-76.4881153" y="44.2323111" type="traffic_light" tlType="static"/>
    <node id="cl_ea" x="-76.4893199" y="44.2306821" type="allway_stop"/>
    <node id="cl_ws" x="-76.4900251" y="44.2297286" type="priority"/>
    <node id="di_qu" x="-76.4879444" y="44.2356093" type="traffic_light" tlType="static"/>
    <node id="di_pr" x="-76.4886202" y="44.2346955" type="traffic_light" tlType="static"/>
    <node id="di_br" x="-76.4892372" y="44.2338612" type="traffic_light" tlType="static"/>
    <node id="di_jo" x="-76.4898836" y="44.2329871" type="traffic_light" tlType="static"/>
    <node id="di_ea" x="-76.4910882" y="44.2313582" type="traffic_light" tlType="static"/>
    <node id="di_ws" x="-76.4917933" y="44.2304046" type="priority"/>
    <node id="on_bk" x="-76.4786191" y="44.2332673" type="traffic_light" tlType="static"/>
    <node id="al_pr" x="-76.4932618" y="44.2364700" type="traffic_light" tlType="static"/>
    <node id="al_jo" x="-76.4945252" y="44.2347616" type="traffic_light" tlType="static"/>
    <node id="al_kw" x="-76.5026000" y="44.2240000" type="traffic_light" tlType="static"/>
    <node id="po_kw" x="-76.5110000" y="44.2252000" type="traffic_light" tlType="static"/>
    <node id="sj_kw" x="-76.5215000" y="44.2285000" type="traffic_light" tlType="static"/>
    <node id="ga_fr" x="-76.5620000" y="44.2330000"/>
    <node id="fr_w" x="-76.5950000" y="44.2360000"/>
    <node id="po_jo" x="-76.5100000" y="44.2385000" type="traffic_light" tlType="static"/>
    <node id="sj_ba" x="-76.5175000" y="44.2405000" type="traffic_light" tlType="static"/>
    <node id="ce_ba" x="-76.5460000" y="44.2425000" type="traffic_light" tlType="static"/>
    <node id="ga_ba" x="-76.5640000" y="44.2445000" type="traffic_light" tlType="static"/>
    <node id="bt_w" x="-76.5950000" y="44.2440000"/>
    <node id="co_pr" x="-76.5045000" y="44.2397000" type="traffic_light" tlType="static"/>
    <node id="po_pr" x="-76.5090000" y="44.2410000" type="traffic_light" tlType="static"/>
    <node id="sj_pr" x="-76.5180000" y="44.2445000" type="traffic_light" tlType="static" radius="4"/>
    <node id="jc_pr" x="-76.5380000" y="44.2492000" type="traffic_light" tlType="static"/>
    <node id="ce_pr" x="-76.5510000" y="44.2520000" type="traffic_light" tlType="static" radius="12"/>
    <node id="ga_pr" x="-76.5670000" y="44.2555000" type="traffic_light" tlType="static"/>
    <node id="pr_w" x="-76.5960000" y="44.2580000"/>
    <node id="sj_jc" x="-76.5290000" y="44.2530000" type="traffic_light" tlType="static"/>
    <node id="dn_co" x="-76.4914000" y="44.2420000" type="traffic_light" tlType="static"/>
    <node id="di_jc" x="-76.4979000" y="44.2540000" type="traffic_light" tlType="static"/>
    <node id="mo_jc" x="-76.4850000" y="44.2555000" type="traffic_light" tlType="static"/>
    <node id="cw_a" x="-76.4770000" y="44.2334500"/>
    <node id="cw_b" x="-76.4764000" y="44.2334500"/>
    <node id="cw_e" x="-76.4722000" y="44.2331000"/>
    <node id="rmc_g" x="-76.4690000" y="44.2330000"/>
    <node id="h15_j" x="-76.4570000" y="44.2362000" type="traffic_light" tlType="static"/>
    <node id="h2_e" x="-76.4420000" y="44.2380000"/>
    <node id="rmc1" x="-76.4684000" y="44.2312000"/>
    <node id="rmc2" x="-76.4697000" y="44.2293000"/>
    <node id="rmc3" x="-76.4676000" y="44.2276000"/>
    <node id="rmc4" x="-76.4662000" y="44.2295000"/>
    <node id="h15a" x="-76.4540000" y="44.2480000"/>
    <node id="h15b" x="-76.4490000" y="44.2620000"/>
    <node id="w401" x="-76.5960000" y="44.2630240"/>
    <node id="e401" x="-76.4350000" y="44.2752600"/>
    <node id="crb_w" x="-76.4712000" y="44.2725088"/>
    <node id="crb_e" x="-76.4688000" y="44.2726912"/>
    <node id="gar_n" x="-76.5705000" y="44.2720000"/>
    <node id="gar_hww" x="-76.5777173" y="44.2644135"/>
    <node id="gar_hw" x="-76.5747300" y="44.2646405"/>
    <node id="gar_he" x="-76.5652700" y="44.2653595"/>
    <node id="gar_hee" x="-76.5622827" y="44.2655865"/>
    <node id="gar_rs" x="-76.5698909" y="44.2634721" type="traffic_light" tlType="static" radius="12"/>
    <node id="gar_rn" x="-76.5701091" y="44.2665279" type="traffic_light" tlType="static" radius="12"/>
    <node id="gar_bw" x="-76.5705601" y="44.2649574" z="7.00"/>
    <node id="gar_be" x="-76.5694399" y="44.2650426" z="7.00"/>
    <node id="gar_us" x="-76.5699872" y="44.2648202"/>
    <node id="gar_un" x="-76.5700128" y="44.2651798"/>
    <node id="sja_n" x="-76.5445000" y="44.2720000"/>
    <node id="sja_hww" x="-76.5517173" y="44.2663895"/>
    <node id="sja_hw" x="-76.5487300" y="44.2666165"/>
    <node id="sja_he" x="-76.5392700" y="44.2673355"/>
    <node id="sja_hee" x="-76.5362827" y="44.2675625"/>
    <node id="sja_rs" x="-76.5438481" y="44.2654500" type="traffic_light" tlType="static" radius="12"/>
    <node id="sja_rn" x="-76.5441519" y="44.2685020" type="traffic_light" tlType="static" radius="12"/>
    <node id="sja_bw" x="-76.5445601" y="44.2669334" z="7.00"/>
    <node id="sja_be" x="-76.5434399" y="44.2670186" z="7.00"/>
    <node id="sja_us" x="-76.5439821" y="44.2667965"/>
    <node id="sja_un" x="-76.5440179" y="44.2671555"/>
    <node id="div_n" x="-76.5062000" y="44.2750000"/>
    <node id="div_hww" x="-76.5122173" y="44.2693915"/>
    <node id="div_hw" x="-76.5092300" y="44.2696185"/>
    <node id="div_he" x="-76.4997700" y="44.2703375"/>
    <node id="div_hee" x="-76.4967827" y="44.2705645"/>
    <node id="div_rs" x="-76.5039968" y="44.2684915" type="traffic_light" tlType="static" radius="12"/>
    <node id="div_rn" x="-76.5050032" y="44.2714645" type="traffic_light" tlType="static" radius="12"/>
    <node id="div_bw" x="-76.5050601" y="44.2699354" z="7.00"/>
    <node id="div_be" x="-76.5039399" y="44.2700206" z="7.00"/>
    <node id="div_us" x="-76.5044408" y="44.2698031"/>
    <node id="div_un" x="-76.5045592" y="44.2701529"/>
    <node id="mon_n" x="-76.4857000" y="44.2770000"/>
    <node id="mon_hww" x="-76.4932173" y="44.2708355"/>
    <node id="mon_hw" x="-76.4902300" y="44.2710625"/>
    <node id="mon_he" x="-76.4807700" y="44.2717815"/>
    <node id="mon_hee" x="-76.4777827" y="44.2720085"/>
    <node id="mon_rs" x="-76.4854452" y="44.2698926" type="traffic_light" tlType="static" radius="12"/>
    <node id="mon_rn" x="-76.4855548" y="44.2729514" type="traffic_light" tlType="static" radius="12"/>
    <node id="mon_bw" x="-76.4860601" y="44.2713794" z="7.00"/>
    <node id="mon_be" x="-76.4849399" y="44.2714646" z="7.00"/>
    <node id="mon_us" x="-76.4854935" y="44.2712421"/>
    <node id="mon_un" x="-76.4855065" y="44.2716019"/>
    <node id="h15_n" x="-76.4440000" y="44.2810000"/>
    <node id="h15_hww" x="-76.4527173" y="44.2739135"/>
    <node id="h15_hw" x="-76.4497300" y="44.2741405"/>
    <node id="h15_he" x="-76.4402700" y="44.2748595"/>
    <node id="h15_hee" x="-76.4372827" y="44.2750865"/>
    <node id="h15_rs" x="-76.4452339" y="44.2729794" radius="12"/>
    <node id="h15_rn" x="-76.4447661" y="44.2760206" radius="12"/>
    <node id="h15_uw" x="-76.4452489" y="44.2744811"/>
    <node id="h15_ue" x="-76.4447511" y="44.2745189"/>
    <node id="h15_bs" x="-76.4450550" y="44.2741422" z="7.00"/>
    <node id="h15_bn" x="-76.4449450" y="44.2748578" z="7.00"/>
</nodes>
