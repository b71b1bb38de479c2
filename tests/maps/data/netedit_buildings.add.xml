<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14 05:40:00 by Eclipse SUMO netedit Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/neteditConfiguration.xsd">

    <input>
        <sumo-net-file value="tiny.net.xml"/>
        <additional-files value="tiny.poly.xml"/>
    </input>

</configuration>
-->
<!-- Hand-made in the layout netedit 1.15 saves additionals with (tests/maps/building_sources_test.cpp):
     an edited building (shape moved, height param changed), a new one drawn in netedit
     (named colour, lineWidth, no params), one in lon/lat (geo), a POI and a non-building. -->

<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <!-- Shapes -->
    <poly id="201" type="building" color="255,230,230" fill="1" layer="-1.00" shape="40.93,60.60 90.00,59.87 90.00,104.30 40.93,105.03 40.93,60.60">
        <param key="building" value="yes"/>
        <param key="height" value="18.5"/>
    </poly>
    <poly id="poly_0" type="building" color="red" fill="1" layer="0.00" lineWidth="1.00" shape="100.00,10.00 120.00,10.00 120.00,30.00 100.00,30.00"/>
    <poly id="poly_1" type="building.office" color="0,0,255" fill="0" layer="0.00" angle="0.00" imgFile="" name="new office" geo="1" shape="-76.48700000,44.23200000 -76.48650000,44.23200000 -76.48650000,44.23240000 -76.48700000,44.23240000 -76.48700000,44.23200000">
        <param key="building:levels" value="7"/>
    </poly>
    <poly id="park" type="leisure" color="0,200,0" fill="1" layer="-3.00" shape="0.00,200.00 50.00,200.00 50.00,250.00"/>
    <poi id="poi_0" type="shop" color="yellow" layer="0.00" x="60.00" y="70.00"/>
</additional>
