#include "vehicle_nav.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/seed_tree.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/sensor_csv.hpp"

namespace sumonav::sim {
namespace {

NavSessionConfig session_config(const std::string& vehicle, const SensorSuite& suite, const PipelineConfig& config) {
  NavSessionConfig nav = config.nav;
  nav.imu_step_s = 1.0 / suite.imu.rate_hz;
  nav.seed = seeds::outage_selection(suite.seed, suite.run, vehicle);
  return nav;
}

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

void SkyRecorder::add(const GnssEpoch& e) {
  if (e.t_s + 1e-9 < next_s_) return;
  next_s_ = (std::floor(e.t_s / interval_s_ + 1e-9) + 1.0) * interval_s_;
  for (const GnssSatObservation& o : e.observations) {
    point(o.system, o.prn, e.t_s, o.azimuth_rad, o.elevation_rad, sensors::label_name(o.path));
  }
  for (const GnssSatMissing& m : e.missing) {
    point(m.system, m.prn, e.t_s, m.azimuth_rad, m.elevation_rad, sensors::label_name(m.reason));
  }
}

std::vector<results::SkyTrack> SkyRecorder::tracks() const {
  std::vector<results::SkyTrack> out;
  for (const auto& [key, points] : by_satellite_) out.push_back({key.second, points, key.first});
  return out;
}

void SkyRecorder::point(GnssSystem system, int prn, double t_s, double az_rad, double el_rad, const char* label) {
  by_satellite_[{system, prn}].push_back({t_s, units::rad_to_deg(az_rad), units::rad_to_deg(el_rad), label});
}

VehicleNav::VehicleNav(const std::string& vehicle, std::vector<sensors::Outage> outages, const SensorSuite& suite,
                       const PipelineConfig& config)
    : suite_(suite),
      config_(config),
      vehicle_(vehicle),
      start_speed_mps_(config.nav.start_speed_mps),
      session_(session_config(vehicle, suite, config), std::move(outages), vehicle),
      sky_(config.sky_interval_s),
      // The report's availability per system: multi-system receivers only (GPS-only outputs
      // keep their content).
      multi_system_(suite.gnss.systems.size() > 1) {
  if (config.rows) session_.set_row_sink(config.rows);
  sinks_.imu = [this](const TruthSample& t, const ImuSample& m, const sensors::ImuTrueError&) {
    session_.on_imu(m, &t);
  };
  sinks_.odometer = [this](const OdoSample& m, const sensors::OdoTrueError&) { session_.on_odometer(m); };
  sinks_.gnss = [this](const TruthSample&, const GnssEpoch& e) {
    session_.on_gnss(e);
    if (config_.keep_sky) sky_.add(e);
    if (multi_system_) availability_.add(sensors::epoch_availability(e, suite_.gnss.max_pdop));
  };
}

void VehicleNav::finish(VehicleRun& run) const {
  results::VehicleResult& v = run.vehicle;
  if (multi_system_) v.gnss_availability = availability_rows(availability_, suite_.gnss.systems);
  v.gnss_epochs = session_.gnss_epochs();
  v.fixes = session_.fixes();
  v.gnss_epochs_in_imu_gaps = session_.epochs_skipped_in_imu_gaps();
  if (!session_.started()) {
    v.skipped_reason = "vehicle '" + vehicle_ +
                       "': no valid fix with the vehicle moving (>= " + format_number(start_speed_mps_) +
                       " m/s) outside the outages: the filters never started";
    return;
  }
  v.nav_start_s = session_.start_s();
  run.outages = session_.outage_results();
  run.tracks = session_.tracks();
  if (config_.keep_sky) run.sky = sky_.tracks();
}

}  // namespace sumonav::sim
