#pragma once
// The satellites of one scenario, epoch by epoch, computed once and shared by every receiver:
// broadcast positions, velocities, accelerations and clocks at a reference time just before
// each epoch (receivers extrapolate to their own transmit times), and the space-segment errors
// that are the same for every receiver in the region (signal-in-space range error,
// ionosphere scale, troposphere wet residual), from the scenario's "gnss-space" RNG stream.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/gps_time.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/sensors/gnss_config.hpp"
#include "sumonav/sensors/glonass_ephemeris.hpp"
#include "sumonav/sensors/kepler_ephemeris.hpp"

namespace sumonav::sensors {

/// Broadcast navigation data the receiver uses: ephemerides per system and Klobuchar
/// coefficients. All times on the GPS time scale.
struct GnssConstellation {
  std::vector<KeplerEphemeris> gps;
  std::vector<KeplerEphemeris> galileo;
  std::vector<KeplerEphemeris> beidou;
  std::vector<KeplerEphemeris> qzss;
  std::vector<GlonassEphemeris> glonass;
  std::array<double, 4> ion_alpha{};
  std::array<double, 4> ion_beta{};
  std::string source;  ///< "nominal-gps", a file name, ...
  /// What the source held that the constellation leaves out (rinex_nav_skipped_lines), for
  /// the warnings the commands print.
  std::vector<std::string> skipped;
};

/// Klobuchar coefficients used when a constellation source carries none (the nominal
/// constellation, a YUMA almanac): those broadcast on 2021-04-29 (brdc1190.21n, a quiet
/// mid-latitude day; docs/gnss.md).
std::array<double, 4> default_ion_alpha();
std::array<double, 4> default_ion_beta();

/// One satellite at one epoch's reference time.
struct SatelliteState {
  GnssSystem system = GnssSystem::gps;
  int prn = 0;                                       ///< PRN, or the GLONASS slot
  int frequency_channel = 0;                         ///< GLONASS FDMA channel k; 0 for the CDMA systems
  Eigen::Vector3d r_ecef = Eigen::Vector3d::Zero();  ///< broadcast position, ECEF of t_ref [m]
  Eigen::Vector3d v_ecef = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d a_ecef = Eigen::Vector3d::Zero();  ///< [m/s^2]
  double clock_s = 0.0;      ///< dt_sv of the simulated signal at t_ref (relativistic term and group delay in) [s]
  double clock_drift = 0.0;  ///< [s/s]
  double sis_error_m = 0.0;  ///< true minus broadcast range (orbit and clock) [m]
  double iono_scale = 0.0;   ///< true ionosphere = Klobuchar max(0, 1 + iono_scale)
};

/// The satellites at one epoch. Receive time t = t_ref + kReferenceLead_s.
struct SkyEpoch {
  double t_s = 0.0;                        ///< scenario time of reception [s]
  GpsTime t_gps;                           ///< the same in GPS time
  std::vector<SatelliteState> satellites;  ///< ascending (system, prn)
};

/// Offset between an epoch and the time its satellite states refer to: the typical signal
/// travel time, so receivers extrapolate by only a few ms.
inline constexpr double kReferenceLead_s = 0.075;

class SatelliteSky {
 public:
  /// Epochs k = 0, 1, ... at t_s = k / config.rate_hz up to duration_s, starting at GPS time
  /// `start`, for every system the constellation holds. Only satellites above -5 deg at
  /// `region` in at least one epoch are kept (a region a few hundred km across sees no
  /// other). A satellite without an ephemeris within its system's age limit of an epoch (4 h
  /// for the Keplerian systems, 30 min for GLONASS) is left out of that epoch, as a receiver
  /// would leave it. Throws DataError when no satellite has an ephemeris for the scenario's
  /// time span.
  SatelliteSky(const GnssConstellation& constellation, const GnssConfig& config, const GpsTime& start,
               double duration_s, const Geodetic& region, RngStream rng);

  std::size_t epochs() const noexcept { return epochs_.size(); }
  const SkyEpoch& epoch(std::size_t k) const { return epochs_.at(k); }
  double rate_hz() const noexcept { return rate_hz_; }
  const std::array<double, 4>& ion_alpha() const noexcept { return alpha_; }
  const std::array<double, 4>& ion_beta() const noexcept { return beta_; }
  /// Wet zenith delay the receiver's troposphere model misses, for the whole run [m].
  double tropo_wet_residual_m() const noexcept { return tropo_wet_residual_m_; }
  /// Fractional day of year of the start (Niell mapping's season).
  double day_of_year() const noexcept { return day_of_year_; }

 private:
  std::vector<SkyEpoch> epochs_;
  double rate_hz_ = 1.0;
  std::array<double, 4> alpha_{};
  std::array<double, 4> beta_{};
  double tropo_wet_residual_m_ = 0.0;
  double day_of_year_ = 1.0;
};

}  // namespace sumonav::sensors
