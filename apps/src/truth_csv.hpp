#pragma once
// Samples a truth trajectory into `truth_<id>.csv` (its format: sensors/sensor_csv.hpp, beside
// its reader) for `sumonav truth` and `sumonav sensors --with-truth`.

#include <nlohmann/json.hpp>
#include <string>

#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::cli {

/// Writes the truth at `rate_hz` from its start to its end, streaming, and returns its 1 Hz
/// track as GeoJSON coordinates [[lon, lat], ...]. Throws Error when the file cannot be
/// written.
nlohmann::json write_truth(const sim::TruthTrajectory& truth, double rate_hz, const std::string& path);

}  // namespace sumonav::cli
