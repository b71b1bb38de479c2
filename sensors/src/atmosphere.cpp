#include "sumonav/sensors/atmosphere.hpp"

#include <algorithm>
#include <cmath>

#include "sumonav/core/units.hpp"

namespace sumonav::sensors {

using units::kPi;

double klobuchar_delay_l1_m(const std::array<double, 4>& alpha, const std::array<double, 4>& beta,
                            double lat_rad, double lon_rad, double azimuth_rad, double elevation_rad,
                            double gps_tow_s) {
  if (elevation_rad <= 0.0) return 0.0;
  // The model works in semicircles.
  const double el = elevation_rad / kPi;
  const double psi = 0.0137 / (el + 0.11) - 0.022;  // Earth-centred angle to the pierce point
  double phi_i = std::clamp(lat_rad / kPi + psi * std::cos(azimuth_rad), -0.416, 0.416);
  const double lambda_i = lon_rad / kPi + psi * std::sin(azimuth_rad) / std::cos(phi_i * kPi);
  const double phi_m = phi_i + 0.064 * std::cos((lambda_i - 1.617) * kPi);  // geomagnetic
  double t = 43200.0 * lambda_i + gps_tow_s;  // local time at the pierce point
  t -= std::floor(t / 86400.0) * 86400.0;
  const double slant = 1.0 + 16.0 * std::pow(0.53 - el, 3.0);
  const double amp = std::max(0.0, alpha[0] + phi_m * (alpha[1] + phi_m * (alpha[2] + phi_m * alpha[3])));
  const double per = std::max(72000.0, beta[0] + phi_m * (beta[1] + phi_m * (beta[2] + phi_m * beta[3])));
  const double x = 2.0 * kPi * (t - 50400.0) / per;
  const double delay_s =
      std::abs(x) < 1.57 ? 5e-9 + amp * (1.0 - x * x / 2.0 + x * x * x * x / 24.0) : 5e-9;
  return units::kSpeedOfLight * slant * delay_s;
}

double saastamoinen_delay_m(double lat_rad, double h_m, double elevation_rad, double humidity) {
  if (h_m < -100.0 || h_m > 1e4 || elevation_rad <= 0.0) return 0.0;
  const double h = std::max(0.0, h_m);
  const double pressure_hpa = 1013.25 * std::pow(1.0 - 2.2557e-5 * h, 5.2568);
  const double temp_k = 15.0 - 6.5e-3 * h + 273.16;
  const double e_hpa = 6.108 * humidity * std::exp((17.15 * temp_k - 4684.0) / (temp_k - 38.45));
  const double cos_z = std::cos(kPi / 2.0 - elevation_rad);
  const double dry = 0.0022768 * pressure_hpa /
                     (1.0 - 0.00266 * std::cos(2.0 * lat_rad) - 0.00028 * h / 1e3) / cos_z;
  const double wet = 0.002277 * (1255.0 / temp_k + 0.05) * e_hpa / cos_z;
  return dry + wet;
}

}  // namespace sumonav::sensors
