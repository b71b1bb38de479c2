#include "replay_gnss_inputs.hpp"

#include <algorithm>
#include <vector>

#include "cli_support.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/nav/lever_arm.hpp"
#include "sumonav/sensors/log_columns.hpp"
#include "sumonav/sensors/rinex_obs_reader.hpp"

namespace sumonav::cli {

sensors::ObsLog read_replay_obs(const std::string& path, const sensors::RinexNav* nav, const std::optional<GpsTime>& t0,
                                const std::vector<GnssSystem>& systems, const std::string& command) {
  sensors::LogReadOptions options;
  options.systems = systems;
  if (!sensors::is_rinex_obs(path)) return sensors::read_obs_log(path, nav, options);
  if (nav == nullptr) {
    throw UsageError(command, "--gnss-obs " + path +
                                  " is a RINEX observation file: give its navigation file (--nav) for the "
                                  "satellites' orbits and clocks");
  }
  if (!t0) {
    throw UsageError(command, "--gnss-obs " + path +
                                  " is a RINEX observation file (epochs in GPS time): give --t0, the UTC time at "
                                  "t_s = 0 of the other logs");
  }
  return sensors::read_rinex_obs_log(path, *nav, *t0, options);
}

std::vector<GnssSystem> parse_replay_systems(const std::string& text, const std::string& command) {
  std::vector<GnssSystem> listed;
  for (const std::string& name : parse_name_list(text, "systems", command)) {
    const std::optional<GnssSystem> s = system_from_name(name);
    if (!s) {
      throw UsageError(command, "--systems: no system '" + name + "' (systems: gps, galileo, beidou, glonass, qzss)");
    }
    listed.push_back(*s);
  }
  std::vector<GnssSystem> out;
  for (const GnssSystem s : kAllGnssSystems) {
    if (std::find(listed.begin(), listed.end(), s) != listed.end()) out.push_back(s);
  }
  return out;
}

namespace {

std::size_t records_of(const sensors::RinexNav& nav, GnssSystem s) {
  switch (s) {
    case GnssSystem::gps:
      return nav.gps.size();
    case GnssSystem::galileo:
      return nav.galileo.size();
    case GnssSystem::beidou:
      return nav.beidou.size();
    case GnssSystem::glonass:
      return nav.glonass.size();
    case GnssSystem::qzss:
      return nav.qzss.size();
  }
  return 0;
}

}  // namespace

void check_replay_systems(const std::vector<GnssSystem>& systems, const sensors::RinexNav* nav,
                          const sensors::ObsLog& obs, const std::string& obs_path) {
  const std::vector<GnssSystem> observed = systems_observed(obs);
  for (const GnssSystem s : systems) {
    const std::string name(system_name(s));
    if (nav != nullptr && records_of(*nav, s) == 0) {
      const std::string fnav = s == GnssSystem::galileo && !nav->galileo_fnav.empty()
                                   ? " (its " + std::to_string(nav->galileo_fnav.size()) +
                                         " F/NAV records are not used: the E1 signal takes I/NAV's)"
                                   : "";
      throw ConfigError("--systems", "lists " + name + ", but the navigation file " + nav->path + " has no " + name +
                                         " records" + fnav);
    }
    if (std::find(observed.begin(), observed.end(), s) == observed.end()) {
      throw ConfigError("--systems", "lists " + name + ", but " + obs_path + " has no " + name +
                                         " observation that is used (none with a pseudorange" +
                                         (nav != nullptr ? " and a healthy ephemeris" : "") + ")");
    }
  }
}

std::vector<GnssSystem> systems_observed(const sensors::ObsLog& obs) {
  std::vector<GnssSystem> out;
  for (const GnssSystem s : kAllGnssSystems) {
    const bool seen = std::any_of(obs.epochs.begin(), obs.epochs.end(), [s](const GnssEpoch& e) {
      return std::any_of(e.observations.begin(), e.observations.end(),
                         [s](const GnssSatObservation& o) { return o.system == s; });
    });
    if (seen) out.push_back(s);
  }
  return out;
}

void apply_gnss_latency(double latency_s, sensors::FixLog* fixes, sensors::ObsLog* obs) {
  if (latency_s == 0.0) return;
  if (fixes != nullptr) {
    for (sensors::TimedFix& f : fixes->fixes) f.t_s -= latency_s;
  }
  if (obs != nullptr) {
    for (GnssEpoch& e : obs->epochs) e.t_s -= latency_s;
  }
}

Eigen::Vector3d parse_lever_arm(const std::string& text) {
  std::vector<double> v;
  for (const std::string& piece : sensors::split_commas(text)) {
    const std::optional<double> x = parse_finite_number(piece);
    if (!x) throw ConfigError("--lever-arm " + text, "expected x,y,z in metres (three numbers), got '" + text + "'");
    v.push_back(*x);
  }
  if (v.size() != 3) throw ConfigError("--lever-arm " + text, "expected x,y,z in metres (three numbers)");
  const Eigen::Vector3d l_b(v[0], v[1], v[2]);
  nav::validate_lever_arm(l_b, "--lever-arm");
  return l_b;
}

}  // namespace sumonav::cli
