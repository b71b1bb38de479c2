#include "study_runner.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_support.hpp"
#include "run_outputs.hpp"
#include "run_progress.hpp"
#include "scenario_environment.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/gps_time.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/results/results_store.hpp"
#include "sumonav/sim/drive_pool.hpp"
#include "sumonav/sim/sumo_traci_simulation.hpp"
#include "sumonav/sim/track_collector.hpp"
#include "sumonav/sim/traffic_recording.hpp"
#include "sumonav/sim/vehicle_pipeline.hpp"
#include "traffic_worker.hpp"

namespace sumonav::cli {

namespace fs = std::filesystem;

std::string partial_folder(const std::string& out) {
  std::string p = out;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return p + ".partial";
}

namespace {

// Units of one traffic: position p of the track in the replay, run r.
// unit_order sorts every output by (run, position); the unit number spreads the
// units over shards and MPI ranks.
constexpr int kPositionBits = 20;
constexpr std::int64_t kMaxPosition = (std::int64_t{1} << kPositionBits) - 1;

std::int64_t unit_order(int run, std::int64_t position) { return (std::int64_t{run} << kPositionBits) | position; }

struct Interrupted {};

// Raises `flag` when the scope is left by an exception (a unit that could not be stored):
// the traffic loop then stops feeding the pool, whose finish() rethrows the error.
class FlagOnThrow {
 public:
  explicit FlagOnThrow(std::atomic<bool>& flag) : flag_(flag), exceptions_(std::uncaught_exceptions()) {}
  ~FlagOnThrow() {
    if (std::uncaught_exceptions() > exceptions_) flag_.store(true);
  }
  FlagOnThrow(const FlagOnThrow&) = delete;
  FlagOnThrow& operator=(const FlagOnThrow&) = delete;

 private:
  std::atomic<bool>& flag_;
  int exceptions_;
};

// FNV-1a over the study's identity: a stable text fingerprint, the same in
// every process.
std::string fingerprint_of(const std::string& identity) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : identity) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& i : items) out += (out.empty() ? "" : ",") + i;
  return out;
}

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

// nav_[r<run>_]<vehicle>_<scheme>_<method>[_variant<k>].csv of one drive,
// opened as rows arrive.
class NavFiles {
 public:
  NavFiles(std::string folder, std::string stem) : folder_(std::move(folder)), stem_(std::move(stem)) {}
  void write(const sim::NavRow& r) {
    const std::string name = "nav_" + stem_ + "_" + std::string(r.scheme) + "_" + std::string(r.method) +
                             (r.variants > 1 ? "_variant" + std::to_string(r.visible_variant) : "") + ".csv";
    auto it = files_.find(name);
    if (it == files_.end()) {
      const std::string path = (fs::path(folder_) / name).string();
      it = files_.emplace(name, std::ofstream(path, std::ios::binary)).first;
      if (!it->second) throw Error("cannot create '" + path + "'");
      it->second << "t_s,lat_deg,lon_deg,h_m,v_east_mps,v_north_mps,v_up_mps,"
                    "roll_deg,pitch_deg,azimuth_deg,outage,err_2d_m\n";
    }
    const NavSolution& n = *r.solution;
    line_.clear();
    for (const double v :
         {n.t_s, units::rad_to_deg(n.position.lat_rad), units::rad_to_deg(n.position.lon_rad), n.position.h_m,
          n.v_enu.x(), n.v_enu.y(), n.v_enu.z(), units::rad_to_deg(n.roll_rad), units::rad_to_deg(n.pitch_rad),
          units::rad_to_deg(n.azimuth_rad), static_cast<double>(r.outage)}) {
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
      if (!f) throw Error("cannot write '" + (fs::path(folder_) / name).string() + "' (disk full?)");
    }
  }

 private:
  std::string folder_;
  std::string stem_;
  std::map<std::string, std::ofstream> files_;
  std::string line_;
};

// Records one traffic seed's run from SUMO over TraCI (already a process of its
// own) into `recording`, equipping as the replay will.
void record_over_traci(const TrafficInput& in, const SourceChoice& choice, const std::string& recording,
                       const std::atomic<bool>& stop, const std::function<void(double)>& on_time) {
  sim::TrackCollector collector(in.equipped.vehicles, in.equipped.random, in.seed, [](sim::VehicleTrack&&) {});
  std::unique_ptr<sim::SumoTraciSimulation> traci =
      choice.traci_port > 0 ? std::make_unique<sim::SumoTraciSimulation>(in.sumo, choice.traci_port, choice.traci_host)
                            : sim::SumoTraciSimulation::launch(in.sumo, choice.launch);
  traci->select([&collector](const std::string& id) { return collector.equips(id); });
  sim::TrafficRecorder rec(recording, traci->step_length_s(), traci->projection());
  sim::TrafficStep step;
  while (traci->step(step)) {
    if (stop.load()) throw Interrupted{};
    if (in.sumo.end_s >= 0.0 && step.t_s > in.sumo.end_s + 1e-9) break;
    rec.record(step);
    if (on_time) on_time(step.t_s);
  }
  rec.finish();
}

struct StudyFile {
  std::string fingerprint;
  int shard_index = 0;
  int shard_count = 1;
};

// The partial folder's own record of which study it holds, checked before
// anything is reused.
void claim_partial(const std::string& partial, const StudyFile& me) {
  const std::string path = (fs::path(partial) / "study.json").string();
  if (fs::exists(path)) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(read_file(path));
    } catch (const nlohmann::json::exception& e) {
      throw ConfigError(path,
                        std::string("damaged study record (") + e.what() + "); remove " + partial + " to start afresh");
    }
    if (j.value("fingerprint", "") != me.fingerprint || j.value("shard_index", -1) != me.shard_index ||
        j.value("shard_count", -1) != me.shard_count) {
      throw ConfigError(partial, "holds the work of another study (fingerprint " + j.value("fingerprint", "?") +
                                     ", shard " + std::to_string(j.value("shard_index", -1)) + "/" +
                                     std::to_string(j.value("shard_count", -1)) + "; this one is " + me.fingerprint +
                                     ", shard " + std::to_string(me.shard_index) + "/" +
                                     std::to_string(me.shard_count) +
                                     "): the scenario, seed, runs, vehicles or source "
                                     "differ; remove it or choose another --out");
    }
    return;
  }
  const nlohmann::json j = {
      {"fingerprint", me.fingerprint}, {"shard_index", me.shard_index}, {"shard_count", me.shard_count}};
  write_file_atomically(path, j.dump(2) + "\n");
}

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
}

}  // namespace

namespace {

StudyOutcome run_study_in(const scenarios::Scenario& s, const StudyOptions& o, const std::atomic<bool>& stop,
                          std::size_t& stored) {
  const int runs = s.monte_carlo.runs;
  const int groups = s.monte_carlo.traffic_seeds;
  const bool external_traffic = !o.source.replay.empty() || o.source.traci_port > 0;
  if (external_traffic && groups > 1) {
    throw ConfigError(s.source + ": monte_carlo.traffic_seeds",
                      std::to_string(groups) +
                          " traffic seeds need SUMO to run here; --replay and "
                          "--traci-port give one traffic");
  }
  if (o.shard_count > 1 && !s.outputs.sqlite) {
    throw ConfigError(s.source + ": outputs.sqlite",
                      "is false, but a shard's results reach the merge through its results.sqlite");
  }
  const TrafficInput in = traffic_input(s, o.vehicles);
  const std::string scenario_text = read_file(o.input);
  const std::string identity = std::string(kProgramVersion) + "\n" + scenario_text +
                               "\nseed=" + std::to_string(s.seed) + "\nruns=" + std::to_string(runs) +
                               "\ntraffic_seeds=" + std::to_string(groups) + "\nvehicles=" + join(o.vehicles) +
                               "\nreplay=" + o.source.replay + "\ntraci=" + std::to_string(o.source.traci_port) +
                               "\nlaunch=" + o.source.launch;
  const StudyFile me{fingerprint_of(identity), o.shard_index, o.shard_count};

  StudyOutcome outcome;
  outcome.partial = partial_folder(o.out);
  const fs::path partial(outcome.partial);
  const fs::path traffic_dir = partial / "traffic";
  // Another study's folder is refused before anything in it is touched.
  if (fs::exists(partial)) claim_partial(outcome.partial, me);
  {
    std::error_code ec;
    fs::create_directories(traffic_dir, ec);
    if (ec) throw ConfigError(outcome.partial, "cannot create the study's work folder: " + ec.message());
  }
  claim_partial(outcome.partial, me);
  write_file_atomically((partial / "scenario.yaml").string(), scenario_text);

  const ScenarioEnvironment env(s, {});
  if (!env.building_summary().empty() && !o.quiet) std::cerr << env.building_summary() << "\n";
  const sim::SensorSuite suite = env.suite(s);
  const sim::PipelineConfig config = pipeline_config(s);

  results::RunResults header;
  header.scenario = s.name;
  header.scenario_file = s.source;
  header.seed = s.seed;
  header.start_utc = format_utc_iso8601(s.start_utc);
  header.gps_week = s.start_gps.week;
  header.gps_tow_s = s.start_gps.tow_s;
  header.duration_s = s.duration_s;
  header.imu_preset = s.sensors.imu_preset;
  header.schemes = s.nav.scheme_order;
  if (s.nav.kf) header.methods.emplace_back("kf");
  if (s.nav.kf_pci) header.methods.emplace_back("kf_pci");
  header.runs = runs;
  for (int g = 0; g < groups; ++g) header.traffic_seeds.push_back(s.traffic.seed + static_cast<std::uint64_t>(g));
  std::error_code abs_ec;
  const std::map<std::string, std::string> study = {
      {"fingerprint", me.fingerprint},
      {"shard_index", std::to_string(o.shard_index)},
      {"shard_count", std::to_string(o.shard_count)},
      {"runs", std::to_string(runs)},
      {"traffic_seeds", std::to_string(groups)},
      {"scenario_path", fs::absolute(o.input, abs_ec).string()},
      {"scenario_yaml", scenario_text},
      {"paper_tables", s.name.rfind("paper-", 0) == 0 ? "1" : "0"},
      {"outputs", std::string(s.outputs.sqlite ? "sqlite," : "") + (s.outputs.tracks ? "tracks," : "") +
                      (s.outputs.report ? "report" : "")}};

  results::ResultsStore store = results::ResultsStore::open((partial / "work.sqlite").string(), header, study);
  const std::set<std::pair<int, std::string>> done = store.done_units();
  outcome.units_resumed = done.size();
  if (!o.quiet && !done.empty()) {
    std::cerr << "resuming " << outcome.partial << ": " << done.size() << " work units already stored\n";
  }

  struct UnitKey {
    int run = 0;
    std::int64_t order = 0;
    std::uint64_t traffic_seed = 0;
    std::string stem;
  };
  std::mutex keys_mutex;
  std::vector<UnitKey> keys;
  std::mutex store_mutex;
  std::atomic<bool> failed{false};
  stored = done.size();
  std::map<int, std::set<std::string>> used_stems;

  auto pool = std::make_unique<sim::DrivePool>(o.threads, [&](const sim::VehicleTrack& track, std::size_t index) {
    UnitKey key;
    {
      const std::lock_guard<std::mutex> lock(keys_mutex);
      key = keys.at(index);
    }
    results::UnitRecord unit;
    unit.run = key.run;
    unit.unit_order = key.order;
    unit.traffic_seed = key.traffic_seed;
    std::string failure;
    try {
      const sim::TruthTrajectory truth(track, in.truth);
      sim::SensorSuite run_suite = suite;
      run_suite.run = static_cast<std::uint64_t>(key.run);
      sim::PipelineConfig c = config;
      // The report draws run 0 only: later runs keep neither tracks nor
      // sky.
      c.keep_sky = key.run == 0;
      if (key.run != 0) c.nav.track_rate_hz = 0.0;
      std::unique_ptr<NavFiles> files;
      if (s.outputs.nav_csv) {
        files = std::make_unique<NavFiles>(outcome.partial, key.stem);
        c.rows = [&files](const sim::NavRow& r) { files->write(r); };
      }
      sim::VehicleRun v = sim::run_vehicle(truth, track, run_suite, c);
      if (files) files->close();
      unit.vehicle = std::move(v.vehicle);
      unit.outages = std::move(v.outages);
      unit.tracks = std::move(v.tracks);
      unit.sky = std::move(v.sky);
    } catch (const DataError& e) {
      // What the models and filters throw for a drive they cannot handle. Anything else (an
      // unwritable file, memory) stops the study and leaves the unit to the resume.
      failure = e.what();
    } catch (...) {
      failed.store(true);
      throw;
    }
    const std::lock_guard<std::mutex> lock(store_mutex);
    const FlagOnThrow flag(failed);
    if (failure.empty()) {
      unit.vehicle.run = key.run;
      unit.vehicle.unit_order = key.order;
      for (results::OutageResult& x : unit.outages) x.run = key.run;
      store.add_unit(unit);
    } else {
      results::FailedUnit f;
      f.run = key.run;
      f.unit_order = key.order;
      f.vehicle = track.vehicle_id;
      f.traffic_seed = key.traffic_seed;
      f.reason = failure;
      store.add_failed(f, key.order);
    }
    ++stored;
    return sim::VehicleRun{};
  });
  const auto submit = [&pool](sim::VehicleTrack&& t) { pool->submit(std::move(t)); };

  RunProgress progress(s.duration_s * groups * 2.0, o.quiet);
  for (int g = 0; g < groups && !stop.load() && !failed.load(); ++g) {
    const std::uint64_t traffic_seed = s.traffic.seed + static_cast<std::uint64_t>(g);
    std::vector<int> group_runs;
    for (int r = g; r < runs; r += groups) group_runs.push_back(r);
    const double phase0_s = 2.0 * s.duration_s * g;
    const auto traffic_progress = [&](double t_s) {
      const std::lock_guard<std::mutex> lock(store_mutex);
      progress.update(phase0_s + (t_s - s.traffic.begin_s), stored);
    };

    const std::string failed_marker = (traffic_dir / ("seed-" + std::to_string(traffic_seed) + ".failed")).string();
    if (fs::exists(failed_marker)) continue;

    TrafficInput in_g = in;
    in_g.sumo.seed = traffic_seed;
    std::string recording = o.source.replay;
    if (recording.empty()) {
      recording = (traffic_dir / ("seed-" + std::to_string(traffic_seed) + ".trec")).string();
      if (!fs::is_regular_file(recording)) {
        std::string reason;
        if (o.source.traci_port > 0 || !o.source.launch.empty()) {
          try {
            record_over_traci(in_g, o.source, recording, stop, traffic_progress);
          } catch (const Interrupted&) {
            break;
          } catch (const std::exception&) {
            // A Ctrl-C reaches a launched SUMO too; its broken connection is the interruption.
            if (stop.load()) break;
            throw;
          }
        } else {
          const WorkerOutcome w =
              record_traffic_supervised(o.input, s.seed, traffic_seed, o.vehicles, recording, stop, traffic_progress);
          if (w.interrupted || stop.load()) break;
          if (w.bad_input) throw DataError(o.input, "traffic seed " + std::to_string(traffic_seed) + ": " + w.reason);
          reason = w.reason;
        }
        if (!reason.empty()) {
          // Kept for the resume: a failed traffic is not run again (it would fail again).
          write_file_atomically(failed_marker, reason + "\n");
          const std::lock_guard<std::mutex> lock(store_mutex);
          for (const int r : group_runs) {
            // Every shard runs this traffic; the failure of run r is recorded
            // by one of them.
            if (done.count({r, std::string()}) || r % o.shard_count != o.shard_index) continue;
            results::FailedUnit f;
            f.run = r;
            f.unit_order = unit_order(r, kMaxPosition);
            f.traffic_seed = traffic_seed;
            f.reason = reason;
            store.add_failed(f, f.unit_order);
            ++stored;
          }
          std::cerr << "\nwarning: traffic seed " << traffic_seed << " failed: " << reason << "\n";
          continue;
        }
      }
    }

    std::int64_t position = 0;
    const double replay0_s = phase0_s + s.duration_s;
    try {
      run_traffic(
          in_g, SourceChoice{recording, 0, "localhost", ""}, o.input,
          [&](sim::VehicleTrack&& track) {
            if (stop.load() || failed.load()) throw Interrupted{};
            if (position >= kMaxPosition) {
              throw DataError(recording,
                              "more than " + std::to_string(kMaxPosition) + " equipped tracks in one traffic");
            }
            std::vector<std::pair<int, std::string>> mine;
            for (const int r : group_runs) {
              // Every track takes its file stem, run here or not, so that the names never
              // depend on the shard or on what an earlier session stored.
              std::string stem;
              if (s.outputs.nav_csv) {
                stem = (runs > 1 ? "r" + std::to_string(r) + "_" : "") +
                       unique_file_name(used_stems[r], "", track.vehicle_id, "");
              }
              const std::int64_t number = position * runs + r;
              if (number % o.shard_count != o.shard_index) continue;
              if (done.count({r, track.vehicle_id})) continue;
              mine.emplace_back(r, std::move(stem));
            }
            for (std::size_t k = 0; k < mine.size(); ++k) {
              const int r = mine[k].first;
              UnitKey key{r, unit_order(r, position), traffic_seed, std::move(mine[k].second)};
              {
                const std::lock_guard<std::mutex> lock(keys_mutex);
                keys.push_back(std::move(key));
              }
              if (k + 1 == mine.size()) {
                submit(std::move(track));
              } else {
                sim::VehicleTrack copy = track;
                submit(std::move(copy));
              }
            }
            ++position;
          },
          [&](double t_s) {
            if (stop.load() || failed.load()) throw Interrupted{};
            const std::lock_guard<std::mutex> lock(store_mutex);
            progress.update(replay0_s + (t_s - s.traffic.begin_s), stored);
          });
    } catch (const Interrupted&) {
      break;
    }
  }
  if (stop.load()) {
    outcome.interrupted = true;
    // Dropping the pool drops what is queued; drives already running finish and
    // commit.
    pool.reset();
    outcome.units_stored = stored;
    return outcome;
  }
  pool->finish();
  pool.reset();
  progress.finish(stored);
  outcome.units_stored = stored;

  results::RunResults r = store.read();
  store.close();
  std::size_t skipped = 0;
  for (const results::VehicleResult& v : r.vehicles) {
    if (v.skipped_reason.empty()) continue;
    ++skipped;
    // Warnings are not progress: --quiet keeps them.
    if (runs == 1) std::cerr << "warning: not scored: " << v.skipped_reason << "\n";
  }
  if (runs > 1 && skipped > 0) {
    std::cerr << "warning: " << skipped << " drives not scored (summary.json: vehicles[].skipped_reason)\n";
  }
  if (s.outputs.report) r.roads = scenario_road_lines(s);
  OutputFlags flags;
  flags.sqlite = s.outputs.sqlite;
  flags.tracks = s.outputs.tracks;
  flags.report = s.outputs.report;
  flags.paper_tables = s.name.rfind("paper-", 0) == 0;
  outcome.summary = write_run_outputs(outcome.partial, r, study, flags);

  // The folder moves into place first (a kill before that resumes from the store), then the
  // work store and the recordings go: the run folder keeps what docs/results.md lists.
  std::error_code ec;
  if (fs::is_directory(o.out)) fs::remove(o.out, ec);  // an existing empty folder (checked before)
  fs::rename(partial, o.out, ec);
  if (ec) throw Error("cannot move '" + outcome.partial + "' to '" + o.out + "': " + ec.message());
  const fs::path final_dir(o.out);
  for (const char* name : {"work.sqlite", "work.sqlite-journal", "study.json"}) {
    std::error_code ignored;
    fs::remove(final_dir / name, ignored);
  }
  remove_quietly(final_dir / "traffic");
  outcome.final_path = o.out;
  return outcome;
}

}  // namespace

StudyOutcome run_study(const scenarios::Scenario& s, const StudyOptions& o, const std::atomic<bool>& stop) {
  const fs::path partial(partial_folder(o.out));
  const bool fresh = !fs::exists(partial);
  std::size_t stored = 0;
  try {
    return run_study_in(s, o, stop, stored);
  } catch (const ConfigError&) {
    // Bad input: a new study could never finish, so it leaves nothing behind.
    if (fresh) remove_quietly(partial);
    throw;
  } catch (const DataError&) {
    if (fresh) remove_quietly(partial);
    throw;
  } catch (const std::exception&) {
    // A runtime failure (disk full, ...) keeps the stored units for the resume.
    if (fresh && stored == 0) remove_quietly(partial);
    throw;
  }
}

}  // namespace sumonav::cli
