# Road networks and buildings (BuildingMap, canyon generator): code arrives with the SUMO and
# urban-canyon issues. The target fixes the module's allowed dependencies now.
sumonav_module(maps DEPS sumonav::core)
