<?xml version="1.0" encoding="UTF-8"?>
<!-- 4x4 grid, 150 m blocks, around Kingston downtown (lon/lat). -->
<nodes>
  <node id="n00" x="-76.4860000" y="44.2312000" type="priority"/>
  <node id="n01" x="-76.4841195" y="44.2312000" type="priority"/>
  <node id="n02" x="-76.4822389" y="44.2312000" type="priority"/>
  <node id="n03" x="-76.4803584" y="44.2312000" type="priority"/>
  <node id="n10" x="-76.4860000" y="44.2325497" type="priority"/>
  <node id="n11" x="-76.4841195" y="44.2325497" type="traffic_light"/>
  <node id="n12" x="-76.4822389" y="44.2325497" type="traffic_light"/>
  <node id="n13" x="-76.4803584" y="44.2325497" type="priority"/>
  <node id="n20" x="-76.4860000" y="44.2338995" type="priority"/>
  <node id="n21" x="-76.4841195" y="44.2338995" type="traffic_light"/>
  <node id="n22" x="-76.4822389" y="44.2338995" type="traffic_light"/>
  <node id="n23" x="-76.4803584" y="44.2338995" type="priority"/>
  <node id="n30" x="-76.4860000" y="44.2352492" type="priority"/>
  <node id="n31" x="-76.4841195" y="44.2352492" type="priority"/>
  <node id="n32" x="-76.4822389" y="44.2352492" type="priority"/>
  <node id="n33" x="-76.4803584" y="44.2352492" type="priority"/>
</nodes>
