#include "sumonav/sim/vehicle_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sumonav/core/errors.hpp"
#include "vehicle_nav.hpp"

namespace sumonav::sim {
namespace {

double path_length_m(const std::vector<DriveProfileSample>& p) {
  double d = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    d += 0.5 * (p[i].speed_mps + p[i - 1].speed_mps) * (p[i].t_s - p[i - 1].t_s);
  }
  return d;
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
  VehicleNav nav(track.vehicle_id, std::move(outages), suite, config);
  synthesize_sensors(truth, track, suite, nav.sinks());
  nav.finish(run);
  return run;
}

}  // namespace sumonav::sim
