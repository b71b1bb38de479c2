#pragma once
// The per-vehicle pipeline settings a scenario asks for: the navigation session (schemes,
// methods, filter settings, output and track rates) and the study outages.

#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sim/vehicle_pipeline.hpp"

namespace sumonav::study {

sim::PipelineConfig pipeline_config(const scenarios::Scenario& s);

}  // namespace sumonav::study
