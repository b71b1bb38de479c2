#include "sumonav/sensors/atmosphere.hpp"

#include <algorithm>
#include <cmath>

#include "sumonav/core/units.hpp"

namespace sumonav::sensors {

using units::kPi;

double klobuchar_delay_l1_m(const std::array<double, 4>& alpha, const std::array<double, 4>& beta, double lat_rad,
                            double lon_rad, double azimuth_rad, double elevation_rad, double gps_tow_s) {
  if (elevation_rad <= 0.0) return 0.0;
  // The model works in semicircles.
  const double el = elevation_rad / kPi;
  const double psi = 0.0137 / (el + 0.11) - 0.022;  // Earth-centred angle to the pierce point
  double phi_i = std::clamp(lat_rad / kPi + psi * std::cos(azimuth_rad), -0.416, 0.416);
  const double lambda_i = lon_rad / kPi + psi * std::sin(azimuth_rad) / std::cos(phi_i * kPi);
  const double phi_m = phi_i + 0.064 * std::cos((lambda_i - 1.617) * kPi);  // geomagnetic
  double t = 43200.0 * lambda_i + gps_tow_s;                                // local time at the pierce point
  t -= std::floor(t / 86400.0) * 86400.0;
  const double slant = 1.0 + 16.0 * std::pow(0.53 - el, 3.0);
  const double amp = std::max(0.0, alpha[0] + phi_m * (alpha[1] + phi_m * (alpha[2] + phi_m * alpha[3])));
  const double per = std::max(72000.0, beta[0] + phi_m * (beta[1] + phi_m * (beta[2] + phi_m * beta[3])));
  const double x = 2.0 * kPi * (t - 50400.0) / per;
  const double delay_s = std::abs(x) < 1.57 ? 5e-9 + amp * (1.0 - x * x / 2.0 + x * x * x * x / 24.0) : 5e-9;
  return units::kSpeedOfLight * slant * delay_s;
}

double saastamoinen_delay_m(double lat_rad, double h_m, double elevation_rad, double humidity) {
  if (h_m < -100.0 || h_m > 1e4 || elevation_rad <= 0.0) return 0.0;
  const double h = std::max(0.0, h_m);
  const double pressure_hpa = 1013.25 * std::pow(1.0 - 2.2557e-5 * h, 5.2568);
  const double temp_k = 15.0 - 6.5e-3 * h + 273.16;
  const double e_hpa = 6.108 * humidity * std::exp((17.15 * temp_k - 4684.0) / (temp_k - 38.45));
  const double cos_z = std::cos(kPi / 2.0 - elevation_rad);
  const double dry = 0.0022768 * pressure_hpa / (1.0 - 0.00266 * std::cos(2.0 * lat_rad) - 0.00028 * h / 1e3) / cos_z;
  const double wet = 0.002277 * (1255.0 / temp_k + 0.05) * e_hpa / cos_z;
  return dry + wet;
}

namespace {

// Niell (1996), Table 3: coefficients at latitudes 15, 30, 45, 60 and 75 degrees.
struct Abc {
  double a, b, c;
};
constexpr std::array<Abc, 5> kDryAverage{{{1.2769934e-3, 2.9153695e-3, 62.610505e-3},
                                          {1.2683230e-3, 2.9152299e-3, 62.837393e-3},
                                          {1.2465397e-3, 2.9288445e-3, 63.721774e-3},
                                          {1.2196049e-3, 2.9022565e-3, 63.824265e-3},
                                          {1.2045996e-3, 2.9024912e-3, 64.258455e-3}}};
constexpr std::array<Abc, 5> kDryAmplitude{{{0.0, 0.0, 0.0},
                                            {1.2709626e-5, 2.1414979e-5, 9.0128400e-5},
                                            {2.6523662e-5, 3.0160779e-5, 4.3497037e-5},
                                            {3.4000452e-5, 7.2562722e-5, 84.795348e-5},
                                            {4.1202191e-5, 11.723375e-5, 170.37206e-5}}};
constexpr std::array<Abc, 5> kWet{{{5.8021897e-4, 1.4275268e-3, 4.3472961e-2},
                                   {5.6794847e-4, 1.5138625e-3, 4.6729510e-2},
                                   {5.8118019e-4, 1.4572752e-3, 4.3908931e-2},
                                   {5.9727542e-4, 1.5007428e-3, 4.4626982e-2},
                                   {6.1641693e-4, 1.7599082e-3, 5.4736038e-2}}};
constexpr Abc kHeight{2.53e-5, 5.49e-3, 1.14e-3};

// Linear in latitude between the table rows, constant beyond 15 and 75 degrees.
Abc interpolate(const std::array<Abc, 5>& table, double abs_lat_deg) {
  const int i = static_cast<int>(abs_lat_deg / 15.0);
  if (i < 1) return table[0];
  if (i > 4) return table[4];
  const double f = abs_lat_deg / 15.0 - i;
  const Abc& lo = table[static_cast<std::size_t>(i - 1)];
  const Abc& hi = table[static_cast<std::size_t>(i)];
  return {lo.a + f * (hi.a - lo.a), lo.b + f * (hi.b - lo.b), lo.c + f * (hi.c - lo.c)};
}

// Marini's continued fraction, normalised to 1 at zenith.
double marini(double sin_el, const Abc& k) {
  return (1.0 + k.a / (1.0 + k.b / (1.0 + k.c))) / (sin_el + k.a / (sin_el + k.b / (sin_el + k.c)));
}

}  // namespace

NiellMapping niell_mapping(double day_of_year, double lat_rad, double h_m, double elevation_rad) {
  if (elevation_rad <= 0.0) return {0.0, 0.0};
  const double sin_el = std::sin(elevation_rad);
  const double season = (day_of_year - 28.0) / 365.25 + (lat_rad < 0.0 ? 0.5 : 0.0);
  const double cos_season = std::cos(2.0 * kPi * season);
  const double abs_lat_deg = std::abs(units::rad_to_deg(lat_rad));
  const Abc avg = interpolate(kDryAverage, abs_lat_deg);
  const Abc amp = interpolate(kDryAmplitude, abs_lat_deg);
  const Abc dry{avg.a - amp.a * cos_season, avg.b - amp.b * cos_season, avg.c - amp.c * cos_season};
  const double height_correction = (1.0 / sin_el - marini(sin_el, kHeight)) * h_m / 1e3;
  return {marini(sin_el, dry) + height_correction, marini(sin_el, interpolate(kWet, abs_lat_deg))};
}

}  // namespace sumonav::sensors
