<?xml version="1.0" encoding="UTF-8"?>
<!-- Test demand for the grid: two probe vehicles through the signalised centre, background flows. -->
<routes>
  <vType id="car" accel="2.6" decel="4.5" sigma="0.5" length="4.8" minGap="2.5" maxSpeed="33.3"/>
  <route id="probe_loop" edges="e00_01 e01_11 e11_12 e12_22 e22_21 e21_20 e20_10 e10_00 e00_01 e01_11 e11_12 e12_22 e22_21 e21_20 e20_10 e10_00 e00_01 e01_11 e11_12 e12_22 e22_21 e21_20 e20_10 e10_00 e00_01 e01_11 e11_12 e12_22 e22_21 e21_20 e20_10 e10_00 e00_01 e01_11 e11_12 e12_22 e22_21 e21_20 e20_10 e10_00 e00_01 e01_11 e11_12 e12_22 e22_21 e21_20 e20_10 e10_00"/>
  <vehicle id="probe" type="car" route="probe_loop" depart="0" departSpeed="0" departLane="best"/>
  <flow id="bg_we" type="car" begin="0" end="900" period="7" from="e10_11" to="e12_13" departLane="best"/>
  <flow id="bg_sn" type="car" begin="0" end="900" period="9" from="e01_11" to="e21_31" departLane="best"/>
  <flow id="bg_ew" type="car" begin="3" end="900" period="8" from="e23_22" to="e21_20" departLane="best"/>
  <vehicle id="probe2" type="car" depart="5" departLane="best">
    <route edges="e00_10 e10_20 e20_30 e30_31 e31_32 e32_33 e33_23 e23_13 e13_03 e03_02 e02_01 e01_00"/>
  </vehicle>
</routes>
