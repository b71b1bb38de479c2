#pragma once
// The satellite side of an observation log, computed from a navigation file as a receiver
// does: broadcast position, velocity and clock at the transmit time, then elevation, azimuth,
// Klobuchar and Saastamoinen delays at the epoch's own least-squares position. Shared by the
// CSV (read_obs_log) and RINEX (read_rinex_obs_log) readers (internal to sensors/).

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sumonav/core/gps_time.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/sensors/log_warnings.hpp"
#include "sumonav/sensors/rinex_nav.hpp"

namespace sumonav::sensors::detail {

/// The sigma of a log without rates: the rate carries no information (the filters weigh it
/// to nothing) [m/s].
inline constexpr double kNoRateSigma_mps = 1e6;

class ObsFromNav {
 public:
  /// `path`: the observation file, for the unhealthy satellites' warnings.
  ObsFromNav(const RinexNav& nav, std::string path) : nav_(nav), path_(std::move(path)) {}

  /// Whether observations of `system` are computed: GPS always (a GPS satellite without an
  /// ephemeris is a warning), the other systems when the navigation file has records of them.
  bool has_records(GnssSystem system) const noexcept;
  /// The FDMA channel of GLONASS `slot` in its record nearest to t (nullopt when there is none).
  std::optional<int> glonass_channel(int slot, const GpsTime& t) const;
  /// Broadcast state of o (system, prn, pseudorange_m set) received at t_rx into o: transmit
  /// time t_rx - p / c, corrected by the satellite clock; the system's record nearest in time
  /// (Keplerian within 4 h, GLONASS within 30 min, integrated per the ICD). False when the
  /// satellite is excluded: unhealthy (counted, see finish) or without an ephemeris (a warning
  /// at t_s and `row` of the file).
  bool satellite(GnssSatObservation& o, const GpsTime& t_rx, double t_s, std::size_t row, LogWarnings& warnings);
  /// Elevation, azimuth and model delays of every observation of `epoch` (received at t_rx)
  /// at the epoch's own fix (the last one where fewer than four satellites); before any fix
  /// the epoch's observations are dropped (a warning at `row`).
  void complete_epoch(GnssEpoch& epoch, const GpsTime& t_rx, std::size_t row, LogWarnings& warnings);
  /// One warning per satellite excluded as unhealthy.
  void finish(std::vector<std::string>& warnings) const;

 private:
  const RinexNav& nav_;
  std::string path_;
  Eigen::Vector3d last_fix_ecef_ = Eigen::Vector3d::Zero();
  std::map<std::pair<GnssSystem, int>, long long> unhealthy_;  // observations excluded, per satellite
};

/// Sigmas an observation lacks (NaN): 1 m / sin(el) and 0.1 m/s / sin(el), el floored at
/// asin 0.1.
void default_sigmas(GnssEpoch& epoch);

}  // namespace sumonav::sensors::detail
