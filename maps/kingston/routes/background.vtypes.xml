<?xml version="1.0" encoding="UTF-8"?>
<!-- Vehicle type of the background traffic; input of routes/make_background.sh (duarouter
     copies it into background.rou.xml, so kingston.sumocfg does not load this file). -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="bg-car" vClass="passenger" length="4.50" minGap="2.50" accel="2.60" decel="4.50" emergencyDecel="9.00" sigma="0.50" tau="1.00" speedFactor="normc(1.00,0.10,0.80,1.20)" carFollowModel="Krauss" laneChangeModel="LC2013" color="0.75,0.75,0.75"/>
</routes>
