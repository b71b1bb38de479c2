#include "sumonav/sensors/tracking_noise.hpp"

#include <cmath>

#include "sumonav/core/units.hpp"

namespace sumonav::sensors {

double dll_sigma_m(double cn0_dbhz, double bandwidth_hz, double spacing_chips, double integration_s) {
  const double cn0 = std::pow(10.0, cn0_dbhz / 10.0);
  const double chips = std::sqrt(bandwidth_hz * spacing_chips / (2.0 * cn0) *
                                 (1.0 + 2.0 / (integration_s * cn0 * (2.0 - spacing_chips))));
  return chips * kGpsCaChipM;
}

double fll_sigma_mps(double cn0_dbhz, double bandwidth_hz, double integration_s) {
  const double cn0 = std::pow(10.0, cn0_dbhz / 10.0);
  const double hz =
      std::sqrt(4.0 * bandwidth_hz / cn0 * (1.0 + 1.0 / (integration_s * cn0))) / (2.0 * units::kPi * integration_s);
  return hz * kGpsL1WavelengthM;
}

}  // namespace sumonav::sensors
