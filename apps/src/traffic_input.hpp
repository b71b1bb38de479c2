#pragma once
// What `sumonav truth` and `sumonav record` run: a scenario file or a bare .sumocfg, with the
// command line's overrides applied.

#include <string>
#include <vector>

#include "sumonav/scenarios/scenario.hpp"

namespace sumonav::cli {

struct TrafficInput {
  sim::SumoConfig sumo;
  scenarios::Equipped equipped;   ///< empty: every vehicle
  sim::TruthConfig truth;
  std::uint64_t seed = 42;
  std::string name;
};

/// Reads `path` (.yaml/.yml scenario, or .sumocfg). `vehicles` (if not empty) replaces the
/// equipped set; `duration_s` (> 0) replaces the duration. Throws ConfigError / DataError.
TrafficInput traffic_input(const std::string& path, const std::vector<std::string>& vehicles,
                           double duration_s);

}  // namespace sumonav::cli
