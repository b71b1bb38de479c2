#pragma once
// A hand-made RunResults with round numbers, so every average the results layer computes can
// be checked against arithmetic done by hand (see the comments on each outage).

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sumonav/results/run_results.hpp"

namespace sumonav::test {

inline constexpr const char* kOddVehicle = "a<b&\"c\"";  // must be escaped everywhere

inline results::MethodOutageMetrics metrics(double rms, double max, double end, int samples, double slope = 0.1) {
  results::MethodOutageMetrics m;
  m.rms_2d_m = rms;
  m.max_2d_m = max;
  m.end_2d_m = end;
  m.samples = samples;
  for (int i = 0; i < samples; ++i) m.error_1hz_m.push_back(slope * i);
  if (samples > 0) m.start_2d_m = m.error_1hz_m.front();  // the error at 0 s into the outage
  return m;
}

inline results::MethodOutageMetrics unscored() {
  results::MethodOutageMetrics m;  // NaN statistics, no sample
  return m;
}

/// Metrics of method `id` with RMS `rms` over `samples` seconds (NaN: unscored), the maximum
/// and end errors 1.5 and 1.25 times the RMS and a 1 Hz series growing by rms / 40 per second.
inline results::MethodOutageMetrics method_metrics(const std::string& id, double rms, int samples) {
  results::MethodOutageMetrics m =
      std::isnan(rms) ? unscored() : metrics(rms, rms * 1.5, rms * 1.25, samples, rms / 40.0);
  m.method = id;
  return m;
}

/// The metrics of method `id` in `o`, to edit them; throws when `o` has none.
inline results::MethodOutageMetrics& method(results::OutageResult& o, const std::string& id) {
  for (results::MethodOutageMetrics& m : o.methods) {
    if (m.method == id) return m;
  }
  throw std::logic_error("outage has no metrics of " + id);
}

/// `r` as if method `id` had not run: gone from the methods, the outages and the tracks.
inline void remove_method(results::RunResults& r, const std::string& id) {
  r.methods.erase(std::remove(r.methods.begin(), r.methods.end(), id), r.methods.end());
  for (results::OutageResult& o : r.outages) {
    o.methods.erase(std::remove_if(o.methods.begin(), o.methods.end(),
                                   [&](const results::MethodOutageMetrics& m) { return m.method == id; }),
                    o.methods.end());
  }
  r.tracks.erase(
      std::remove_if(r.tracks.begin(), r.tracks.end(), [&](const results::Track& t) { return t.method == id; }),
      r.tracks.end());
}

inline results::OutageResult outage(const std::string& scheme, const std::string& vehicle, int id, double start,
                                    double duration, int visible, const std::string& placed_by, double kf_rms,
                                    double kf_pci_rms) {
  results::OutageResult o;
  o.id = id;
  o.vehicle = vehicle;
  o.scheme = scheme;
  o.start_s = start;
  o.duration_s = duration;
  o.visible_sats = visible;
  o.placed_by = placed_by;
  o.mean_speed_mps = 10.0 + id;
  const int n = static_cast<int>(duration);
  o.methods = {method_metrics("kf", kf_rms, n), method_metrics("kf-pci", kf_pci_rms, n)};
  return o;
}

/// A track around a circle near Kingston: `n` points at 1 s, outage ids from `windows`
/// ({first_index, last_index, id}).
struct Window {
  std::size_t first, last;
  int id;
};
inline results::Track track(const std::string& vehicle, const std::string& scheme, const std::string& method,
                            int visible, std::size_t n, const std::vector<Window>& windows, double offset_deg = 0.0) {
  results::Track t;
  t.vehicle = vehicle;
  t.scheme = scheme;
  t.method = method;
  t.visible_sats = visible;
  for (std::size_t i = 0; i < n; ++i) {
    results::TrackPoint p;
    p.t_s = static_cast<double>(i);
    const double a = 2.0 * 3.141592653589793 * static_cast<double>(i) / static_cast<double>(n);
    p.lat_deg = 44.23 + 0.01 * std::sin(a) + offset_deg;
    p.lon_deg = -76.49 + 0.014 * std::cos(a) + offset_deg;
    for (const Window& w : windows) {
      if (i >= w.first && i <= w.last) p.outage = w.id;
    }
    t.points.push_back(p);
  }
  return t;
}

/// lc2d (all outages with 0 satellites):
///   veh1 #1 120 s: KF 20, KF-PCI 10      veh1 #2 120 s: KF 30, KF-PCI 15
///   odd  #1  60 s: KF not scored, KF-PCI 8 (so the outage is left out of the averages)
///   odd  #2  60 s: KF 12, KF-PCI 9
///   average over 3 scored: KF 62/3, KF-PCI 34/3, improvement 100 * 28 / 62 %
/// tc3d (veh1, 60 s): #1 with 3/2/1/0 satellites: 7/4, 10/9, 16/16, 15/15;
///                    #2 with 3/2 satellites: 9/5, 11/8
///   by satellites: 3 -> 8 / 4.5 (43.75 %), 2 -> 10.5 / 8.5, 1 -> 16 / 16 (0 %), 0 -> 15 / 15
///   average: KF 68/6, KF-PCI 57/6
inline results::RunResults synthetic_results() {
  results::RunResults r;
  r.scenario = "synthetic <test> & co";
  r.scenario_file = "scenarios/synthetic.yaml";
  r.seed = 42;
  r.start_utc = "2021-06-16T14:00:00Z";
  r.gps_week = 2162;
  r.gps_tow_s = 309618.0;
  r.duration_s = 600.0;
  r.imu_preset = "adi-mems";
  r.pci_settings = "lc2d: target posterior_residual, inputs kf_azimuth_correction, memory 10, window 300 s";
  r.error_sources = "temperature";
  r.schemes = {"lc2d", "tc3d"};
  r.methods = {"kf", "kf-pci"};

  results::VehicleResult v1;
  v1.vehicle = "veh1";
  v1.start_s = 0.0;
  v1.end_s = 599.0;
  v1.nav_start_s = 5.0;
  v1.gnss_epochs = 600;
  v1.fixes = 590;
  v1.distance_m = 5432.1;
  results::VehicleResult v2 = v1;
  v2.vehicle = kOddVehicle;
  v2.nav_start_s = std::nan("");
  v2.skipped_reason = "";
  r.vehicles = {v1, v2};

  const double nan = std::nan("");
  r.outages = {
      outage("lc2d", "veh1", 1, 100, 120, 0, "explicit", 20, 10),
      outage("lc2d", "veh1", 2, 400, 120, 0, "high_speed", 30, 15),
      outage("lc2d", kOddVehicle, 1, 200, 60, 0, "turns", nan, 8),
      outage("lc2d", kOddVehicle, 2, 500, 60, 0, "stops", 12, 9),
      outage("tc3d", "veh1", 1, 100, 60, 3, "explicit", 7, 4),
      outage("tc3d", "veh1", 1, 100, 60, 2, "explicit", 10, 9),
      outage("tc3d", "veh1", 1, 100, 60, 1, "explicit", 16, 16),
      outage("tc3d", "veh1", 1, 100, 60, 0, "explicit", 15, 15),
      outage("tc3d", "veh1", 2, 400, 60, 3, "high_speed", 9, 5),
      outage("tc3d", "veh1", 2, 400, 60, 2, "high_speed", 11, 8),
  };
  r.outages[2].mean_speed_mps = nan;

  const std::vector<Window> w1 = {{100, 219, 1}, {400, 519, 2}};
  const std::vector<Window> w2 = {{200, 259, 1}, {500, 559, 2}};
  r.tracks = {track("veh1", "", "truth", -1, 600, w1),
              track("veh1", "lc2d", "kf", 0, 600, w1, 0.0004),
              track("veh1", "lc2d", "kf-pci", 0, 600, w1, 0.0002),
              track(kOddVehicle, "", "truth", -1, 600, w2, 0.003),
              track(kOddVehicle, "lc2d", "kf", 0, 600, w2, 0.0034),
              track(kOddVehicle, "lc2d", "kf-pci", 0, 600, w2, 0.0032),
              track("veh1", "tc3d", "kf", 3, 600, {{100, 159, 1}, {400, 459, 2}}, 0.0003),
              track("veh1", "tc3d", "kf-pci", 3, 600, {{100, 159, 1}, {400, 459, 2}}, 0.0001)};

  r.sky_vehicle = "veh1";
  for (int prn : {3, 17}) {
    results::SkyTrack s;
    s.prn = prn;
    for (int i = 0; i < 50; ++i) {
      results::SkyPoint p;
      p.t_s = 10.0 * i;
      p.azimuth_deg = 40.0 * prn / 3.0 + 2.0 * i;
      p.elevation_deg = 15.0 + i;
      p.label = i < 20 ? "los" : i < 35 ? "nlos" : "outage";
      s.points.push_back(p);
    }
    r.sky.push_back(s);
  }
  for (int k = 0; k < 3; ++k) {
    results::RoadLine road;
    for (int i = 0; i <= 10; ++i) road.lat_lon_deg.emplace_back(44.21 + 0.004 * i, -76.51 + 0.01 * k);
    r.roads.push_back(road);
  }
  return r;
}

/// A Monte Carlo study of 3 runs (traffic seeds 1001..1003) on synthetic_results()'s scene:
/// veh1 and the odd vehicle drive in runs 0 and 1, veh1 alone in run 2 (the odd vehicle's
/// unit failed). Outages (run: vehicle #id duration KF / KF-PCI RMS [m]):
///   lc2d, 0 satellites:
///     run 0: veh1 #1 60 s 10/5, veh1 #2 120 s 20/10, odd #1 60 s 12/7, odd #2 120 s 30/12
///     run 1: veh1 #1 60 s 14/6, veh1 #2 120 s 24/15, odd #1 60 s KF not scored / 8,
///            odd #2 120 s 26/13
///     run 2: veh1 #1 60 s 8/4, veh1 #2 120 s 40/20
///   60 s (4 scored): KF {10, 12, 14, 8}: mean 11, median 11, p95 13.7, s^2 20/3;
///                    KF-PCI {5, 7, 6, 4}: mean 5.5; ratio 0.5, d = {0, 1, -1, 0}
///   120 s (5): KF {20, 30, 24, 26, 40}: mean 28, median 26, p95 38, s^2 58;
///              KF-PCI {10, 12, 15, 13, 20}: mean 14; ratio 0.5, d = {0, -3, 3, 0, 0}
///   all (9): KF mean 184/9, median 20, p95 36, s^2 1006/9; KF-PCI mean 92/9, median 10,
///            p95 18, s^2 503/18; improvement 50 %, sum d^2 = 20
///   per run: KF 18 / 64/3 / 24, KF-PCI 8.5 / 34/3 / 12
///   tc3d, veh1 #1 60 s: run 0 with 3 / 0 satellites 6/4, 15/15; run 1 10/4, 17/16
///     3 sats: KF mean 8, KF-PCI 4, 50 %, d = {1, -1}; 0 sats: 16 / 15.5, 3.125 %;
///     all: KF 12, KF-PCI 9.75, 18.75 %
inline results::RunResults synthetic_monte_carlo_results() {
  results::RunResults r = synthetic_results();
  r.runs = 3;
  r.traffic_seeds = {1001, 1002, 1003};
  const results::VehicleResult v1 = r.vehicles[0];
  const results::VehicleResult v2 = r.vehicles[1];
  r.vehicles.clear();
  for (int run = 0; run < 3; ++run) {
    for (const results::VehicleResult& v : {v1, v2}) {
      if (run == 2 && v.vehicle == kOddVehicle) continue;
      results::VehicleResult x = v;
      x.run = run;
      x.distance_m = v.distance_m + 100.0 * run;
      r.vehicles.push_back(x);
    }
  }
  const double nan = std::nan("");
  struct Row {
    int run;
    const char* scheme;
    const char* vehicle;
    int id;
    double start, duration;
    int visible;
    double kf, kf_pci;
  };
  const std::vector<Row> rows = {
      {0, "lc2d", "veh1", 1, 100, 60, 0, 10, 5},       {0, "lc2d", "veh1", 2, 400, 120, 0, 20, 10},
      {0, "lc2d", kOddVehicle, 1, 200, 60, 0, 12, 7},  {0, "lc2d", kOddVehicle, 2, 500, 120, 0, 30, 12},
      {1, "lc2d", "veh1", 1, 100, 60, 0, 14, 6},       {1, "lc2d", "veh1", 2, 400, 120, 0, 24, 15},
      {1, "lc2d", kOddVehicle, 1, 200, 60, 0, nan, 8}, {1, "lc2d", kOddVehicle, 2, 500, 120, 0, 26, 13},
      {2, "lc2d", "veh1", 1, 100, 60, 0, 8, 4},        {2, "lc2d", "veh1", 2, 400, 120, 0, 40, 20},
      {0, "tc3d", "veh1", 1, 100, 60, 3, 6, 4},        {0, "tc3d", "veh1", 1, 100, 60, 0, 15, 15},
      {1, "tc3d", "veh1", 1, 100, 60, 3, 10, 4},       {1, "tc3d", "veh1", 1, 100, 60, 0, 17, 16},
  };
  r.outages.clear();
  for (const Row& row : rows) {
    results::OutageResult o = outage(row.scheme, row.vehicle, row.id, row.start, row.duration, row.visible,
                                     row.id == 1 ? "explicit" : "high_speed", row.kf, row.kf_pci);
    o.run = row.run;
    r.outages.push_back(std::move(o));
  }
  results::FailedUnit failed;
  failed.run = 2;
  failed.vehicle = kOddVehicle;
  failed.traffic_seed = 1003;
  failed.reason = "sensors threw: <bad \"fix\">, & more";
  r.failed_units = {failed};
  return r;
}

/// synthetic_results() with a third method, "kf-test", whose RMS is half KF-PCI's in every
/// outage (unscored where KF-PCI is), run after the other two, with a track beside each
/// lc2d KF-PCI track:
///   lc2d average over the same 3 scored outages: KF-TEST 17/3, improvement 100 * 45 / 62 %
///   tc3d by satellites: 3 -> 2.25 (71.875 %); average 57/12 (100 * 79 / 136 %)
inline results::RunResults synthetic_three_method_results() {
  results::RunResults r = synthetic_results();
  r.methods.push_back("kf-test");
  for (results::OutageResult& o : r.outages) {
    const results::MethodOutageMetrics& pci = method(o, "kf-pci");
    o.methods.push_back(method_metrics("kf-test", pci.rms_2d_m / 2.0, static_cast<int>(o.duration_s)));
  }
  std::vector<results::Track> tracks;
  for (const results::Track& t : r.tracks) {
    tracks.push_back(t);
    if (t.method != "kf-pci" || t.scheme != "lc2d") continue;
    tracks.push_back(t);
    tracks.back().method = "kf-test";
    for (results::TrackPoint& p : tracks.back().points) p.lat_deg += 0.0001;
  }
  r.tracks = std::move(tracks);
  return r;
}

}  // namespace sumonav::test
