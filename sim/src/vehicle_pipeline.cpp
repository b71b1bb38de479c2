#include "sumonav/sim/vehicle_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/core/seed_tree.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/gnss_availability.hpp"
#include "sumonav/sensors/sensor_csv.hpp"

namespace sumonav::sim {
namespace {

double path_length_m(const std::vector<DriveProfileSample>& p) {
  double d = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    d += 0.5 * (p[i].speed_mps + p[i - 1].speed_mps) * (p[i].t_s - p[i - 1].t_s);
  }
  return d;
}

// The satellites' paths across the sky, sampled every `interval_s`, labelled as received.
class SkyRecorder {
 public:
  explicit SkyRecorder(double interval_s) : interval_s_(interval_s) {}
  void add(const GnssEpoch& e) {
    if (e.t_s + 1e-9 < next_s_) return;
    next_s_ = (std::floor(e.t_s / interval_s_ + 1e-9) + 1.0) * interval_s_;
    for (const GnssSatObservation& o : e.observations) {
      point(o.system, o.prn, e.t_s, o.azimuth_rad, o.elevation_rad, sensors::label_name(o.path));
    }
    for (const GnssSatMissing& m : e.missing) {
      point(m.system, m.prn, e.t_s, m.azimuth_rad, m.elevation_rad, sensors::label_name(m.reason));
    }
  }
  std::vector<results::SkyTrack> tracks() const {
    std::vector<results::SkyTrack> out;
    for (const auto& [key, points] : by_satellite_) out.push_back({key.second, points, key.first});
    return out;
  }

 private:
  void point(GnssSystem system, int prn, double t_s, double az_rad, double el_rad, const char* label) {
    by_satellite_[{system, prn}].push_back({t_s, units::rad_to_deg(az_rad), units::rad_to_deg(el_rad), label});
  }
  double interval_s_;
  double next_s_ = -1e300;
  std::map<std::pair<GnssSystem, int>, std::vector<results::SkyPoint>> by_satellite_;
};

// One row of VehicleResult::gnss_availability.
results::GnssAvailability availability_row(std::string system, const sensors::AvailabilityShare& s) {
  return {std::move(system),  s.epochs,          s.lc_fix_epochs,
          s.tc_aiding_epochs, s.mean_received(), static_cast<long long>(s.pdops.size()),
          s.mean_pdop(),      s.median_pdop()};
}

// Each of the receiver's systems alone, in its order, then all combined.
std::vector<results::GnssAvailability> availability_rows(const sensors::AvailabilityTally& tally,
                                                         const std::vector<GnssSystem>& systems) {
  std::vector<results::GnssAvailability> rows;
  for (const GnssSystem g : systems) rows.push_back(availability_row(std::string(system_name(g)), tally.system(g)));
  rows.push_back(availability_row("combined", tally.combined()));
  return rows;
}

}  // namespace

std::vector<sensors::Outage> vehicle_outages(const std::vector<DriveProfileSample>& profile, double truth_start_s,
                                             const PipelineConfig& config, const std::string& vehicle) {
  std::vector<sensors::Outage> out;
  std::vector<std::pair<double, double>> taken;
  for (const sensors::Outage& o : config.explicit_outages) {
    out.push_back(o);
    taken.emplace_back(o.start_s, o.start_s + o.duration_s);
  }
  if (!config.auto_outages.empty()) {
    double nav_start_s = truth_start_s;
    for (const DriveProfileSample& p : profile) {
      if (p.speed_mps >= config.nav.start_speed_mps) {
        nav_start_s = p.t_s;
        break;
      }
    }
    for (const AutoOutages& spec : config.auto_outages) {
      for (const PlacedOutage& p : place_outages(profile, nav_start_s, spec, taken, vehicle)) {
        out.push_back(
            {p.start_s, p.duration_s, spec.visible, spec.selection, sensors::OutageActs::navigation, p.placed_by});
        taken.emplace_back(p.start_s, p.start_s + p.duration_s);
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const sensors::Outage& a, const sensors::Outage& b) { return a.start_s < b.start_s; });
  return out;
}

VehicleRun run_vehicle(const TruthTrajectory& truth, const VehicleTrack& track, const SensorSuite& suite,
                       const PipelineConfig& config) {
  VehicleRun run;
  results::VehicleResult& v = run.vehicle;
  v.vehicle = track.vehicle_id;
  v.start_s = truth.start_s();
  v.end_s = truth.end_s();
  const std::vector<DriveProfileSample> profile = drive_profile(truth);
  v.distance_m = path_length_m(profile);
  std::vector<sensors::Outage> outages;
  try {
    outages = vehicle_outages(profile, truth.start_s(), config, track.vehicle_id);
  } catch (const DataError& e) {
    v.skipped_reason = e.what();
    return run;
  }
  NavSessionConfig nav = config.nav;
  nav.imu_step_s = 1.0 / suite.imu.rate_hz;
  nav.seed = seeds::outage_selection(suite.seed, suite.run, track.vehicle_id);
  NavSession session(nav, std::move(outages), track.vehicle_id);
  if (config.rows) session.set_row_sink(config.rows);
  SkyRecorder sky(config.sky_interval_s);
  // The report's availability per system: multi-system receivers only (GPS-only outputs keep
  // their content).
  const bool multi_system = suite.gnss.systems.size() > 1;
  sensors::AvailabilityTally availability;
  SensorSinks sinks;
  sinks.imu = [&](const TruthSample& t, const ImuSample& m, const sensors::ImuTrueError&) { session.on_imu(m, &t); };
  sinks.odometer = [&](const OdoSample& m, const sensors::OdoTrueError&) { session.on_odometer(m); };
  sinks.gnss = [&](const TruthSample&, const GnssEpoch& e) {
    session.on_gnss(e);
    if (config.keep_sky) sky.add(e);
    if (multi_system) availability.add(sensors::epoch_availability(e, suite.gnss.max_pdop));
  };
  synthesize_sensors(truth, track, suite, sinks);
  if (multi_system) v.gnss_availability = availability_rows(availability, suite.gnss.systems);
  v.gnss_epochs = session.gnss_epochs();
  v.fixes = session.fixes();
  v.gnss_epochs_in_imu_gaps = session.epochs_skipped_in_imu_gaps();
  if (!session.started()) {
    v.skipped_reason = "vehicle '" + track.vehicle_id +
                       "': no valid fix with the vehicle moving (>= " + format_number(nav.start_speed_mps) +
                       " m/s) outside the outages: the filters never started";
    return run;
  }
  v.nav_start_s = session.start_s();
  run.outages = session.outage_results();
  run.tracks = session.tracks();
  if (config.keep_sky) run.sky = sky.tracks();
  return run;
}

}  // namespace sumonav::sim
