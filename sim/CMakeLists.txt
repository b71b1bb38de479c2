# SUMO adapter (the only code that includes libsumo), truth builder and fleet runner: code
# arrives with the SUMO issue.
sumonav_module(sim DEPS sumonav::core sumonav::maps sumonav::sensors sumonav::nav sumonav::results)
