#pragma once
// Broadcast atmosphere models of a single-frequency receiver: the GPS Klobuchar ionosphere
// (IS-GPS-200 20.3.3.5.2.5) and the Saastamoinen troposphere with a standard atmosphere.
// Angles in rad, heights in m, delays in m.

#include <array>

namespace sumonav::sensors {

/// L1 ionospheric delay [m] of the Klobuchar model for a receiver at geodetic latitude and
/// longitude [rad] seeing a satellite at azimuth and elevation [rad], at GPS time of week
/// [s]. alpha, beta: the broadcast coefficients (s, s/semicircle^k). 0 below the horizon.
double klobuchar_delay_l1_m(const std::array<double, 4>& alpha, const std::array<double, 4>& beta, double lat_rad,
                            double lon_rad, double azimuth_rad, double elevation_rad, double gps_tow_s);

/// Tropospheric delay [m], Saastamoinen (1972) with the standard atmosphere of RTKLIB's
/// tropmodel: P = 1013.25 (1 - 2.2557e-5 h)^5.2568 hPa, T = 15 - 6.5e-3 h + 273.16 K, water
/// vapour from the relative humidity (0..1), zenith delay mapped by 1/cos(zenith). 0 for a
/// height outside [-100, 10000] m or a satellite at or below the horizon.
double saastamoinen_delay_m(double lat_rad, double h_m, double elevation_rad, double humidity);

/// Niell (1996) mapping functions: slant/zenith delay ratios.
struct NiellMapping {
  double dry = 1.0;  ///< hydrostatic, with Niell's height correction
  double wet = 1.0;
};

/// Niell mapping at fractional day of year `day_of_year` (1.0 = 1 January 00:00; the seasonal
/// term is shifted half a year in the southern hemisphere), geodetic latitude [rad], height
/// [m] and elevation [rad]. Both are 0 at or below the horizon.
NiellMapping niell_mapping(double day_of_year, double lat_rad, double h_m, double elevation_rad);

}  // namespace sumonav::sensors
