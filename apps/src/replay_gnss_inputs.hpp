#pragma once
// The GNSS side of `sumonav replay`: the observation log in either format, the receiver's
// latency against the IMU clock, and the antenna's lever arm (docs/formats.md, "RINEX
// observation files"; README, replay).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sumonav/core/gps_time.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/sensors/rinex_nav.hpp"
#include "sumonav/sensors/sensor_log_reader.hpp"

namespace sumonav::cli {

/// --gnss-obs: sumonav's observation CSV, or a RINEX 3 observation file (told apart by its
/// first line, whatever the name: .obs, .rnx, .21o). A RINEX file needs `nav` (its satellites'
/// orbits) and `t0` (--t0 in GPS time, replay_time_origin.hpp: places its GPS-time epochs on
/// the logs' t_s): UsageError naming `command` when either is missing. `systems` (--systems;
/// empty: all) are the systems whose observations are read.
sensors::ObsLog read_replay_obs(const std::string& path, const sensors::RinexNav* nav, const std::optional<GpsTime>& t0,
                                const std::vector<GnssSystem>& systems, const std::string& command);

/// --systems "gps,galileo": the systems, in kAllGnssSystems order; UsageError naming
/// `command` for a name that is not one (gps, galileo, beidou, glonass, qzss) or is repeated.
std::vector<GnssSystem> parse_replay_systems(const std::string& text, const std::string& command);

/// The checks of --systems against the files: ConfigError when a listed system has no records
/// in `nav` (when given), or no observation in `obs` (read with `systems`) from `obs_path`.
void check_replay_systems(const std::vector<GnssSystem>& systems, const sensors::RinexNav* nav,
                          const sensors::ObsLog& obs, const std::string& obs_path);

/// The systems with observations in `obs`, in kAllGnssSystems order (summary.json
/// gnss_systems).
std::vector<GnssSystem> systems_observed(const sensors::ObsLog& obs);

/// --gnss-latency: the receiver's time tags are late by latency_s against the IMU clock (a
/// measurement stamped t was taken at t - latency_s), so every fix and epoch moves to t -
/// latency_s; the GPS times the satellites are computed at stay the receiver's.
void apply_gnss_latency(double latency_s, sensors::FixLog* fixes, sensors::ObsLog* obs);

/// --lever-arm "x,y,z": IMU to antenna in the body frame (x right, y forward, z up) [m].
/// ConfigError naming --lever-arm for anything else than three finite numbers.
Eigen::Vector3d parse_lever_arm(const std::string& text);

}  // namespace sumonav::cli
