// sumonav run: a scenario end to end. SUMO drives the fleet, every equipped vehicle gets its
// truth, sensors and navigation (every requested scheme x method on the same sensor stream),
// each study outage is scored against the truth, and the run folder receives summary.json,
// outages.csv, results.sqlite, tracks.geojson and report.html (docs/results.md).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "cli_support.hpp"
#include "commands.hpp"
#include "run_progress.hpp"
#include "scenario_environment.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/road_shapes.hpp"
#include "sumonav/results/report_html.hpp"
#include "sumonav/results/results_store.hpp"
#include "sumonav/results/run_summary.hpp"
#include "sumonav/results/tracks_geojson.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sim/drive_pool.hpp"
#include "sumonav/sim/vehicle_pipeline.hpp"
#include "traffic_input.hpp"

namespace sumonav::cli {
namespace {

constexpr const char* kVersion = "sumonav 0.1.0";

sim::PipelineConfig pipeline_config(const scenarios::Scenario& s) {
  sim::PipelineConfig c;
  sim::NavSessionConfig& n = c.nav;
  n.lc2d = s.nav.lc2d;
  n.tc3d = s.nav.tc3d;
  n.kf = s.nav.kf;
  n.kf_pci = s.nav.kf_pci;
  n.lc2d_filter = s.nav.lc2d_filter;
  n.lc2d_pci = s.nav.lc2d_pci;
  n.tc3d_pci = s.nav.tc3d_config;
  n.output_rate_hz = s.nav.output_rate_hz;
  n.start_speed_mps = s.nav.start_speed_mps;
  n.max_pdop = s.gnss.receiver.max_pdop;
  n.track_rate_hz = s.outputs.tracks || s.outputs.report ? s.outputs.track_rate_hz : 0.0;
  n.seed = s.seed;
  for (const scenarios::StudyOutage& o : s.outages) {
    c.explicit_outages.push_back({o.start_s, o.duration_s, o.visible, o.selection, "explicit"});
  }
  c.auto_outages = s.auto_outages;
  return c;
}

// nav_<vehicle>_<scheme>_<method>[_variant<k>].csv of one drive, opened as rows arrive.
class NavFiles {
 public:
  NavFiles(const StagedDirectory& dir, std::string stem) : dir_(dir), stem_(std::move(stem)) {}
  void write(const sim::NavRow& r) {
    const std::string name = "nav_" + stem_ + "_" + std::string(r.scheme) + "_" + std::string(r.method) +
                             (r.variants > 1 ? "_variant" + std::to_string(r.visible_variant) : "") + ".csv";
    auto it = files_.find(name);
    if (it == files_.end()) {
      it = files_.emplace(name, std::ofstream(dir_.file(name), std::ios::binary)).first;
      if (!it->second) throw Error("cannot create '" + dir_.file(name) + "'");
      it->second << "t_s,lat_deg,lon_deg,h_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,azimuth_deg,outage,err_2d_m\n";
    }
    const NavSolution& n = *r.solution;
    line_.clear();
    for (const double v : {n.t_s, units::rad_to_deg(n.position.lat_rad), units::rad_to_deg(n.position.lon_rad),
                           n.position.h_m, n.v_enu.x(), n.v_enu.y(), n.v_enu.z(), units::rad_to_deg(n.roll_rad),
                           units::rad_to_deg(n.pitch_rad), units::rad_to_deg(n.azimuth_rad),
                           static_cast<double>(r.outage)}) {
      line_ += format_number(v);
      line_ += ',';
    }
    if (!std::isnan(r.err_2d_m)) line_ += format_number(r.err_2d_m);
    line_ += '\n';
    it->second << line_;
  }
  void close() {
    for (auto& [name, f] : files_) {
      f.flush();
      if (!f) throw Error("cannot write '" + dir_.file(name) + "' (disk full?)");
    }
  }

 private:
  const StagedDirectory& dir_;
  std::string stem_;
  std::map<std::string, std::ofstream> files_;
  std::string line_;
};

std::string iso_utc(const UtcTime& t) {
  char text[40];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%06.3fZ", t.year, t.month, t.day, t.hour, t.minute,
                t.second);
  return text;
}

std::vector<results::RoadLine> road_lines(const std::string& net_file, const maps::NetProjection& projection) {
  std::vector<results::RoadLine> out;
  for (const maps::RoadShape& r : maps::read_road_shapes(net_file)) {
    results::RoadLine line;
    for (const Eigen::Vector2d& p : r.shape_m) {
      const Geodetic g = projection.to_geodetic(p.x(), p.y(), 0.0);
      line.lat_lon_deg.emplace_back(units::rad_to_deg(g.lat_rad), units::rad_to_deg(g.lon_rad));
    }
    out.push_back(std::move(line));
  }
  return out;
}

void print_tables(const nlohmann::json& summary) {
  const auto num = [](const nlohmann::json& v) {
    char t[32];
    if (v.is_null()) return std::string("-");
    std::snprintf(t, sizeof t, "%.2f", v.get<double>());
    return std::string(t);
  };
  for (const auto& [scheme, sc] : summary["schemes"].items()) {
    std::printf("%s: %d of %zu outages scored; average 2D RMS  KF %s m  KF-PCI %s m  improvement %s %%\n",
                scheme.c_str(), sc["average"]["outages_scored"].get<int>(), sc["outages"].size(),
                num(sc["average"]["kf"]).c_str(), num(sc["average"]["kf_pci"]).c_str(), num(sc["improvement_pct"]).c_str());
    if (sc["by_visible_sats"].size() > 1) {
      for (const auto& g : sc["by_visible_sats"]) {
        std::printf("  %d satellites: KF %s m  KF-PCI %s m  improvement %s %%\n", g["visible_sats"].get<int>(),
                    num(g["average"]["kf"]).c_str(), num(g["average"]["kf_pci"]).c_str(),
                    num(g["improvement_pct"]).c_str());
      }
    }
  }
}

}  // namespace

int run_run(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav run",
                     "Run a scenario end to end: SUMO -> truth -> sensors -> KF and KF-PCI -> per-outage "
                     "errors; writes summary.json, outages.csv, results.sqlite, tracks.geojson and report.html.");
  o.add_options()
    ("input", "scenario (.yaml)", cxxopts::value<std::string>())
    ("out", "run folder (must not exist, or be empty); default results/runs/<scenario>-<UTC time>",
     cxxopts::value<std::string>())
    ("seed", "study seed (sensor noise, random selections) instead of the scenario's; the traffic keeps "
     "its own", cxxopts::value<std::string>())
    ("threads", "drives run on this many threads (SUMO keeps its own)", cxxopts::value<std::string>()->default_value("1"))
    ("vehicles", "study these vehicles (comma-separated ids) instead of the scenario's", cxxopts::value<std::string>())
    ("quiet", "no progress on stderr")
    ("h,help", "show this help");
  add_source_options(o);
  o.parse_positional({"input"});
  o.positional_help("SCENARIO");
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string cmd = "sumonav run";
  const std::string input = required(a, "input", cmd);
  const auto threads = static_cast<int>(int_in_range(a, "threads", 1, 256));
  std::vector<std::string> vehicles;
  if (a.count("vehicles")) vehicles = parse_name_list(a["vehicles"].as<std::string>(), "vehicles", cmd);
  const SourceChoice choice = source_choice(a, cmd);
  const bool quiet = a.count("quiet") > 0;
  std::optional<std::uint64_t> seed;
  if (a.count("seed")) seed = static_cast<std::uint64_t>(int_in_range(a, "seed", 0, INT64_MAX));
  if (a.count("out")) check_writable_folder(a["out"].as<std::string>(), "--out");

  scenarios::Scenario s = scenarios::load_scenario(input);
  if (seed) s.seed = *seed;
  std::string out;
  if (a.count("out")) {
    out = a["out"].as<std::string>();
  } else {
    const std::filesystem::path parent = s.outputs.dir.empty() ? std::filesystem::path("results/runs") : std::filesystem::path(s.outputs.dir);
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) {
      throw ConfigError(s.outputs.dir.empty() ? std::string("results/runs") : s.source + ": outputs.dir",
                        "cannot create the run folder's parent '" + parent.string() + "': " + ec.message());
    }
    std::set<std::string> none;
    out = (parent / unique_file_name(none, "", s.name + "-" + utc_timestamp(), "")).string();
    check_writable_folder(out, "outputs.dir");
  }
  const TrafficInput in = traffic_input(s, vehicles);
  const ScenarioEnvironment env(s, {});
  if (!env.building_summary().empty() && !quiet) std::cerr << env.building_summary() << "\n";
  const sim::SensorSuite suite = env.suite(s);
  const sim::PipelineConfig config = pipeline_config(s);

  StagedDirectory dir(out, "--out");
  write_file_atomically(dir.file("scenario.yaml"), read_file(input));
  // File stems are chosen on the traffic's thread in submission order, so that which vehicle
  // gets "~2" never depends on which worker runs first.
  std::mutex names_mutex;
  std::set<std::string> used;
  std::map<std::size_t, std::string> stems;
  std::size_t submitted = 0;
  sim::DrivePool pool(threads, [&](const sim::VehicleTrack& track, std::size_t index) {
    const sim::TruthTrajectory truth(track, in.truth);
    sim::PipelineConfig c = config;
    // Every drive keeps its sky (a few kB); the report draws the first scored one's.
    c.keep_sky = true;
    std::unique_ptr<NavFiles> files;
    if (s.outputs.nav_csv) {
      std::string stem;
      {
        const std::lock_guard<std::mutex> lock(names_mutex);
        stem = stems.at(index);
      }
      files = std::make_unique<NavFiles>(dir, stem);
      c.rows = [&files](const sim::NavRow& r) { files->write(r); };
    }
    sim::VehicleRun run = sim::run_vehicle(truth, track, suite, c);
    if (files) files->close();
    return run;
  });
  RunProgress progress(s.duration_s, quiet);
  run_traffic(in, choice, input,
              [&](sim::VehicleTrack&& t) {
                {
                  const std::lock_guard<std::mutex> lock(names_mutex);
                  stems[submitted++] = unique_file_name(used, "", t.vehicle_id, "");
                }
                pool.submit(std::move(t));
              },
              [&](double t_s) { progress.update(t_s - s.traffic.begin_s, pool.done()); });
  std::vector<sim::VehicleRun> runs = pool.finish();
  progress.finish(runs.size());

  results::RunResults r;
  r.scenario = s.name;
  r.scenario_file = s.source;
  r.seed = s.seed;
  r.start_utc = iso_utc(s.start_utc);
  r.gps_week = s.start_gps.week;
  r.gps_tow_s = s.start_gps.tow_s;
  r.duration_s = s.duration_s;
  r.imu_preset = s.sensors.imu_preset;
  r.schemes = s.nav.scheme_order;
  if (s.nav.kf) r.methods.emplace_back("kf");
  if (s.nav.kf_pci) r.methods.emplace_back("kf_pci");
  for (const std::string& scheme : r.schemes) {
    for (const sim::VehicleRun& v : runs) {
      for (const results::OutageResult& x : v.outages) {
        if (x.scheme == scheme) r.outages.push_back(x);
      }
    }
  }
  for (sim::VehicleRun& v : runs) {
    r.vehicles.push_back(v.vehicle);
    for (results::Track& t : v.tracks) r.tracks.push_back(std::move(t));
    if (!v.vehicle.skipped_reason.empty()) {
      std::cerr << "warning: not scored: " << v.vehicle.skipped_reason << "\n";
    }
  }
  // The sky drawn is that of the first vehicle with a scored outage (else the first with one).
  for (const bool need_scored : {true, false}) {
    for (sim::VehicleRun& v : runs) {
      const bool scored = std::any_of(v.outages.begin(), v.outages.end(), [](const results::OutageResult& x) {
        return (x.kf && std::isfinite(x.kf->rms_2d_m)) || (x.kf_pci && std::isfinite(x.kf_pci->rms_2d_m));
      });
      if (r.sky.empty() && !v.sky.empty() && (scored || !need_scored)) {
        r.sky_vehicle = v.vehicle.vehicle;
        r.sky = std::move(v.sky);
      }
    }
  }
  if (s.outputs.report) r.roads = road_lines(env.net_file(), env.projection());

  const nlohmann::json summary = results::summarize(r);
  write_file_atomically(dir.file("summary.json"), summary.dump(2) + "\n");
  write_file_atomically(dir.file("outages.csv"), results::outages_csv(r));
  if (s.outputs.sqlite) results::write_results_sqlite(dir.file("results.sqlite"), r, kVersion);
  if (s.outputs.tracks) write_file_atomically(dir.file("tracks.geojson"), results::tracks_geojson(r));
  if (s.outputs.report) {
    results::ReportOptions options;
    options.paper_tables = s.name.rfind("paper-", 0) == 0;
    write_file_atomically(dir.file("report.html"), results::report_html(r, summary, options));
  }
  dir.commit();
  print_tables(summary);
  std::cout << runs.size() << " vehicles in " << dir.final_path() << "\n";
  if (s.outputs.report) std::cout << "report: " << (std::filesystem::path(dir.final_path()) / "report.html").string() << "\n";
  return 0;
}

}  // namespace sumonav::cli
