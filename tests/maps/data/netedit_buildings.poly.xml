<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-made: the older <polygons> root that SUMO's GUI and netedit also write. -->
<polygons xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,100.00,100.00" origBoundary="0.00,0.00,100.00,100.00" projParameter="!"/>
    <poly id="a" type="building" color="255,230,230" fill="true" layer="-1" shape="0,0 10,0 10,10 0,10">
        <param key="height" value="12m"/>
    </poly>
    <poly id="b" type="building" color="255,230,230" fill="true" layer="-1" shape="20,0 30,0 30,10 20,10">
        <param key="height" value="33'"/>
    </poly>
</polygons>
