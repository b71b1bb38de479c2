#include "truth_csv.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/sensor_csv.hpp"

namespace sumonav::cli {

nlohmann::json write_truth(const sim::TruthTrajectory& truth, double rate_hz, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("cannot create '" + path + "'");
  sensors::TruthCsvWriter csv(out);
  nlohmann::json coords = nlohmann::json::array();
  const double dt = 1.0 / rate_hz;
  const auto count = static_cast<long long>(std::floor((truth.end_s() - truth.start_s()) / dt + 1e-9)) + 1;
  const long long per_second = std::max(1LL, std::llround(rate_hz));
  for (long long k = 0; k < count; ++k) {
    const TruthSample s = truth.at(truth.start_s() + static_cast<double>(k) * dt);
    csv.write(s);
    if (k % per_second == 0 || k == count - 1) {
      coords.push_back({units::rad_to_deg(s.position.lon_rad), units::rad_to_deg(s.position.lat_rad)});
    }
  }
  out.flush();
  if (!out) throw Error("cannot write '" + path + "' (disk full?)");
  return coords;
}

}  // namespace sumonav::cli
