#include "sumonav/study/study.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string_view>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/gps_time.hpp"
#include "sumonav/core/version.hpp"
#include "sumonav/nav/method_registry.hpp"
#include "sumonav/results/nav_csv.hpp"
#include "sumonav/results/results_store.hpp"
#include "sumonav/results/run_folder_files.hpp"
#include "sumonav/sim/drive_pool.hpp"
#include "sumonav/sim/streaming_drive.hpp"
#include "sumonav/sim/traffic_recording.hpp"
#include "sumonav/sim/vehicle_pipeline.hpp"
#include "streaming_units.hpp"
#include "study_identity.hpp"
#include "sumonav/study/ablation_study.hpp"
#include "sumonav/study/scenario_world.hpp"
#include "sumonav/study/study_pipeline.hpp"
#include "sumonav/study/work_folder.hpp"
#include "sumonav/study/work_units.hpp"

namespace sumonav::study {

namespace fs = std::filesystem;

double progress_span_s(const scenarios::Scenario& s) {
  const double groups = s.study.ablation.empty() ? 1.0 : static_cast<double>(ablation_groups(s.study.ablation).size());
  return s.duration_s * s.monte_carlo.traffic_seeds * 2.0 * groups;
}

namespace {

std::string comma_joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& i : items) out += (out.empty() ? "" : ",") + i;
  return out;
}

}  // namespace

std::string study_identity_text(const scenarios::Scenario& s, const StudyOptions& o, const std::string& scenario_text) {
  return std::string(kProgramVersion) + "\n" + scenario_text + "\nseed=" + std::to_string(s.seed) +
         "\nruns=" + std::to_string(s.monte_carlo.runs) +
         "\ntraffic_seeds=" + std::to_string(s.monte_carlo.traffic_seeds) + "\nvehicles=" + comma_joined(o.vehicles) +
         "\nreplay=" + o.source.replay + "\ntraci=" + std::to_string(o.source.traci_port) +
         "\nlaunch=" + o.source.launch + (o.variant.empty() ? "" : "\nvariant=" + o.variant);
}

namespace {

struct Interrupted {};

// A drive's outcome, to be stored: its results or why it failed.
struct FinishedUnit {
  std::int64_t order = 0;
  std::uint64_t traffic_seed = 0;
  results::UnitRecord unit;
  std::optional<results::FailedUnit> failed;
};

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

void check_study_options(const scenarios::Scenario& s, const StudyOptions& o) {
  const int groups = s.monte_carlo.traffic_seeds;
  const bool external_traffic = !o.source.replay.empty() || o.source.traci_port > 0;
  if (external_traffic && groups > 1) {
    throw ConfigError(s.source + ": monte_carlo.traffic_seeds",
                      std::to_string(groups) +
                          " traffic seeds need SUMO to run here; --replay and "
                          "--traci-port give one traffic");
  }
  if (o.shard_count > 1 && !s.study.ablation.empty()) {
    throw ConfigError(s.source + ": study.ablation",
                      "an ablation runs its groups in one process: --shard and --mpi cannot split it (run it "
                      "with --threads instead)");
  }
  if (o.shard_count > 1 && !s.outputs.sqlite) {
    throw ConfigError(s.source + ": outputs.sqlite",
                      "is false, but a shard's results reach the merge through its results.sqlite");
  }
}

results::RunResults results_header(const scenarios::Scenario& s) {
  results::RunResults header;
  header.scenario = s.name;
  header.scenario_file = s.source;
  header.seed = s.seed;
  header.start_utc = format_utc_iso8601(s.start_utc);
  header.gps_week = s.start_gps.week;
  header.gps_tow_s = s.start_gps.tow_s;
  header.duration_s = s.duration_s;
  header.imu_preset = s.sensors.imu_preset;
  header.pci_settings = sim::pci_settings_text(s.nav);
  if (s.sensors.errors) {
    for (const sensors::ErrorSource e : *s.sensors.errors) {
      header.error_sources += (header.error_sources.empty() ? "" : ", ") + std::string(sensors::error_source_name(e));
    }
    if (header.error_sources.empty()) header.error_sources = "none";
  }
  for (const nav::Scheme scheme : s.nav.schemes) header.schemes.emplace_back(nav::scheme_id(scheme));
  header.methods = sim::method_ids(s.nav, s.source + ": nav.methods");
  header.runs = s.monte_carlo.runs;
  for (int g = 0; g < s.monte_carlo.traffic_seeds; ++g) {
    header.traffic_seeds.push_back(s.traffic.seed + static_cast<std::uint64_t>(g));
  }
  return header;
}

std::map<std::string, std::string> study_keys(const scenarios::Scenario& s, const StudyOptions& o,
                                              const StudyIdentity& me, const std::string& scenario_text) {
  std::error_code abs_ec;
  return {{"fingerprint", me.fingerprint},
          {"shard_index", std::to_string(o.shard_index)},
          {"shard_count", std::to_string(o.shard_count)},
          {"runs", std::to_string(s.monte_carlo.runs)},
          {"traffic_seeds", std::to_string(s.monte_carlo.traffic_seeds)},
          {"scenario_path", fs::absolute(o.input, abs_ec).string()},
          {"scenario_yaml", scenario_text},
          {"paper_tables", s.outputs.paper_tables ? "1" : "0"},
          {"outputs", std::string(s.outputs.sqlite ? "sqlite," : "") + (s.outputs.tracks ? "tracks," : "") +
                          (s.outputs.report ? "report" : "")}};
}

// One study from its work folder to its run folder. The steps, in order: claim the work
// folder, build the world, open the store, then per traffic seed obtain its recording and
// replay it into work units on the pool, and finally write the run folder and publish it.
class StudyRun {
 public:
  StudyRun(const scenarios::Scenario& s, const StudyOptions& o, const StudyHooks& hooks, const std::atomic<bool>& stop,
           std::size_t& stored)
      : s_(s), o_(o), hooks_(hooks), stop_(stop), stored_(stored), in_(traffic_input(s, o.vehicles)) {}

  StudyOutcome run() {
    check_study_options(s_, o_);
    claim_work_folder_and_scenario();
    build_world();
    open_store();
    start_pool();
    bool interrupted_recording = false;
    for (int g = 0; g < s_.monte_carlo.traffic_seeds && !stop_.load() && !failed_.load(); ++g) {
      if (!run_traffic_seed(g)) {
        // A recorder may report an interruption it saw before `stop` was set; a unit that
        // failed to be stored (a full disk) ends the loop the same way, but is no interruption.
        interrupted_recording = !failed_.load();
        break;
      }
    }
    if (stop_.load() || interrupted_recording) return interrupted();
    pool_->finish();  // rethrows the failure of a unit that could not be stored
    pool_.reset();
    outcome_.units_stored = stored_;
    write_and_publish();
    return outcome_;
  }

  /// After a failure: stops the drives (those running finish; the queued are dropped) and
  /// closes the store, so that nothing of this process writes in the work folder any more.
  void stop_workers() noexcept {
    pool_.reset();
    store_.reset();
  }

  /// Removes the work folder when this study began it (bad input found before anything of
  /// value was stored); another process's or an earlier session's folder is never removed.
  /// Call stop_workers() first.
  void abandon() const {
    if (claim_) claim_->abandon();
  }

 private:
  void claim_work_folder_and_scenario() {
    scenario_text_ = read_file(o_.input);
    me_ = StudyIdentity{fingerprint_of(study_identity_text(s_, o_, scenario_text_)), o_.shard_index, o_.shard_count};
    outcome_.partial = partial_folder(o_.out);
    claim_ = std::make_unique<WorkFolderClaim>(outcome_.partial, me_);
    refuse_published_out(o_.out);
    if (!claim_->swept().empty()) {
      info("resuming " + outcome_.partial + ": removed " + std::to_string(claim_->swept().size()) +
           " temp files an interrupted process left");
    }
    write_file_atomically((fs::path(outcome_.partial) / "scenario.yaml").string(), scenario_text_);
  }

  void build_world() {
    world_ = std::make_unique<ScenarioWorld>(s_, std::vector<sensors::Outage>{});
    if (!world_->building_summary().empty()) info(world_->building_summary());
    suite_ = world_->suite(s_);
    pipeline_ = pipeline_config(s_);
  }

  void open_store() {
    study_keys_ = study_keys(s_, o_, me_, scenario_text_);
    store_ = std::make_unique<results::ResultsStore>(results::ResultsStore::open(
        (fs::path(outcome_.partial) / "work.sqlite").string(), results_header(s_), study_keys_));
    done_ = store_->done_units();
    outcome_.units_resumed = done_.size();
    stored_ = done_.size();
    if (!done_.empty()) {
      info("resuming " + outcome_.partial + ": " + std::to_string(done_.size()) + " work units already stored");
    }
  }

  void start_pool() {
    pool_ = std::make_unique<sim::DrivePool>(o_.threads, [this](const sim::VehicleTrack& track, std::size_t index) {
      run_unit(track, index);
      return sim::VehicleRun{};
    });
  }

  // One drive on the pool: its results, or the DataError that made it a failed unit, are
  // committed in one transaction.
  void run_unit(const sim::VehicleTrack& track, std::size_t index) {
    UnitKey key;
    {
      const std::lock_guard<std::mutex> lock(unit_keys_mutex_);
      key = unit_keys_.at(index);
    }
    results::UnitRecord unit;
    std::string failure;
    try {
      drive(track, key, unit);
    } catch (const DataError& e) {
      // What the models and filters throw for a drive they cannot handle. Anything else (an
      // unwritable file, memory) stops the study and leaves the unit to the resume.
      failure = e.what();
    } catch (...) {
      failed_.store(true);
      throw;
    }
    deliver(finished_unit(key, track.vehicle_id, std::move(unit), failure));
  }

  // A unit's results, or its failure (`failure` not empty), keyed for the store.
  static FinishedUnit finished_unit(const UnitKey& key, const std::string& vehicle, results::UnitRecord unit,
                                    const std::string& failure) {
    FinishedUnit done;
    done.order = key.order;
    done.traffic_seed = key.traffic_seed;
    if (failure.empty()) {
      unit.run = key.run;
      unit.unit_order = key.order;
      unit.traffic_seed = key.traffic_seed;
      unit.vehicle.run = key.run;
      unit.vehicle.unit_order = key.order;
      for (results::OutageResult& x : unit.outages) x.run = key.run;
      done.unit = std::move(unit);
    } else {
      results::FailedUnit f;
      f.run = key.run;
      f.unit_order = key.order;
      f.vehicle = vehicle;
      f.traffic_seed = key.traffic_seed;
      f.reason = failure;
      done.failed = std::move(f);
    }
    return done;
  }

  // Stores a finished unit, or holds it while its traffic's recording is still followed.
  void deliver(FinishedUnit done) {
    const std::lock_guard<std::mutex> lock(store_mutex_);
    if (following_ == done.traffic_seed) {
      // Its traffic is still being recorded: stored once the recording is complete.
      held_.push_back(std::move(done));
      return;
    }
    commit(done);
  }

  // Stores one finished unit (store_mutex_ held).
  void commit(const FinishedUnit& done) {
    const FlagOnThrow flag(failed_);
    if (done.failed) {
      store_->add_failed(*done.failed, done.order);
    } else {
      store_->add_unit(done.unit);
    }
    ++stored_;
  }

  // The recording of the traffic followed is complete: its units finished so far are stored,
  // and those to come are stored as they finish.
  void confirm_followed_traffic() {
    const std::lock_guard<std::mutex> lock(store_mutex_);
    following_.reset();
    for (const FinishedUnit& done : held_) commit(done);
    held_.clear();
  }

  sim::SensorSuite run_suite(int run) const {
    sim::SensorSuite suite = suite_;
    suite.run = static_cast<std::uint64_t>(run);
    return suite;
  }

  sim::PipelineConfig run_pipeline(int run) const {
    sim::PipelineConfig c = pipeline_;
    // The report draws run 0 only: later runs keep neither tracks nor sky. A streaming drive
    // keeps the sky (which grows with the drive) only for the report's sky plot.
    c.keep_sky = run == 0 && (!s_.truth_streaming || s_.outputs.report);
    if (run != 0) c.nav.track_rate_hz = 0.0;
    return c;
  }

  // A streaming drive (truth.streaming) of track `track_id` in `run`.
  std::unique_ptr<sim::StreamingDrive> streaming_drive(const std::string& track_id, int run) const {
    return std::make_unique<sim::StreamingDrive>(track_id, run_suite(run), run_pipeline(run), in_.truth,
                                                 s_.truth_lookahead_m);
  }

  static results::UnitRecord unit_record(sim::VehicleRun&& v) {
    results::UnitRecord unit;
    unit.vehicle = std::move(v.vehicle);
    unit.outages = std::move(v.outages);
    unit.tracks = std::move(v.tracks);
    unit.sky = std::move(v.sky);
    return unit;
  }

  void drive(const sim::VehicleTrack& track, const UnitKey& key, results::UnitRecord& unit) const {
    const sim::TruthTrajectory truth(track, in_.truth);
    const sim::SensorSuite suite = run_suite(key.run);
    sim::PipelineConfig c = run_pipeline(key.run);
    std::unique_ptr<results::NavCsvWriter> files;
    if (s_.outputs.nav_csv) {
      files = std::make_unique<results::NavCsvWriter>(outcome_.partial, key.stem);
      c.rows = [&files](const results::NavRow& r) { files->write(r); };
    }
    sim::VehicleRun v = sim::run_vehicle(truth, track, suite, c);
    if (files) files->close();
    unit = unit_record(std::move(v));
  }

  // Progress through traffic seed g: its SUMO time recorded plus its time replayed, each up to
  // the duration (recording and replay overlap when the recording is followed).
  void report_progress(int g) {
    if (!hooks_.progress) return;
    const std::lock_guard<std::mutex> lock(store_mutex_);
    hooks_.progress(2.0 * s_.duration_s * g + recorded_s_ + replayed_s_, stored_);
  }

  // Records (or finds) traffic seed g's recording and replays it; false ends the loop (an
  // interruption).
  bool run_traffic_seed(int g) {
    const std::uint64_t traffic_seed = s_.traffic.seed + static_cast<std::uint64_t>(g);
    const fs::path traffic_dir =
        o_.shared_traffic.empty() ? fs::path(outcome_.partial) / "traffic" : fs::path(o_.shared_traffic);
    TrafficInput in_g = in_;
    in_g.sumo.seed = traffic_seed;
    recorded_s_ = 0.0;
    replayed_s_ = 0.0;
    std::string recording = o_.source.replay;
    if (recording.empty()) {
      recording = (traffic_dir / ("seed-" + std::to_string(traffic_seed) + ".trec")).string();
      try {
        if (!fs::is_regular_file(recording)) {
          // SUMO in the recorder hook's process: its traffic is consumed as it is recorded.
          if (!o_.source.over_traci() && hooks_.record_traffic) return follow_recording(in_g, g, recording);
          if (!succeeded(record(in_g, g, recording, {}), traffic_seed)) return false;
        }
        recorded_s_ = s_.duration_s;
        return replay_into_units(in_g, g, traffic_seed, recording);
      } catch (const sim::UnusableRecording& e) {
        // The study's own recording, which it makes again when the file is gone.
        const std::string what = e.what();
        throw sim::UnusableRecording(e.where(), what.substr(std::min(what.size(), e.where().size() + 2)) +
                                                    " (this study's own recording: delete it and run the same "
                                                    "command again, which records it anew and resumes)");
      }
    }
    recorded_s_ = s_.duration_s;
    return replay_into_units(in_g, g, traffic_seed, recording);
  }

  // False for an interruption; throws for a traffic that failed.
  bool succeeded(const RecordingOutcome& r, std::uint64_t traffic_seed) const {
    if (r.interrupted || stop_.load()) return false;
    if (r.bad_input) throw DataError(o_.input, "traffic seed " + std::to_string(traffic_seed) + ": " + r.reason);
    if (r.retryable) throw Error("traffic seed " + std::to_string(traffic_seed) + ": " + r.reason);
    return true;
  }

  RecordingOutcome record(const TrafficInput& in_g, int g, const std::string& recording,
                          const std::function<void(std::string_view)>& on_recorded) {
    const auto on_time = [this, g](double t_s) {
      recorded_s_ = t_s - s_.traffic.begin_s;
      report_progress(g);
    };
    // TraCI's SUMO is a process of its own already; embedded SUMO goes to the recorder hook.
    if (!o_.source.over_traci() && hooks_.record_traffic) {
      RecordingRequest request{o_.input, s_.seed, in_g.sumo.seed, o_.vehicles, recording, on_recorded};
      return hooks_.record_traffic(request, stop_, on_time);
    }
    RecordingOutcome r;
    try {
      record_traffic(in_g, o_.source, o_.input, recording, [&](double t_s) {
        if (stop_.load()) throw Interrupted{};
        on_time(t_s);
      });
    } catch (const Interrupted&) {
      r.interrupted = true;
    } catch (const std::exception&) {
      // Over TraCI a Ctrl-C reaches the launched SUMO too; its broken connection is the interruption.
      if (!o_.source.over_traci() || !stop_.load()) throw;
      r.interrupted = true;
    }
    return r;
  }

  // Turns each equipped track of traffic seed g into one work unit per run of this traffic that
  // belongs to this shard and is not stored yet, and submits them to the pool.
  class UnitFeed {
   public:
    UnitFeed(StudyRun& study, int g, std::uint64_t traffic_seed, std::string recording)
        : study_(study),
          group_runs_(runs_of_traffic(study.s_.monte_carlo, g)),
          traffic_seed_(traffic_seed),
          recording_(std::move(recording)),
          planner_(study.s_.monte_carlo.runs, ShardChoice{study.o_.shard_index, study.o_.shard_count},
                   study.s_.outputs.nav_csv, study.used_stems_) {
      if (!study.s_.truth_streaming) return;
      streaming_ = std::make_unique<StreamingUnits>(
          study.o_.threads,
          [this](std::int64_t start_index, const std::string& id) {
            return planner_.runs_to_drive(id, start_index, group_runs_, study_.done_);
          },
          [this](const std::string& id, int run) { return study_.streaming_drive(id, run); },
          [this](const UnitKey& key, const std::string& id, sim::VehicleRun&& run, const std::string& failure) {
            study_.deliver(finished_unit(key, id, unit_record(std::move(run)), failure));
          });
    }

    void operator()(sim::VehicleTrack&& track) {
      if (study_.stop_.load() || study_.failed_.load()) throw Interrupted{};
      if (position_ >= kMaxPosition) {
        throw DataError(recording_, "more than " + std::to_string(kMaxPosition) + " equipped tracks in one traffic");
      }
      std::vector<UnitKey> mine =
          planner_.units_of(track.vehicle_id, position_, track.start_index, group_runs_, traffic_seed_, study_.done_);
      if (streaming_) {
        streaming_->hand_over(track.start_index, std::move(mine));
        ++position_;
        return;
      }
      for (std::size_t k = 0; k < mine.size(); ++k) {
        {
          const std::lock_guard<std::mutex> lock(study_.unit_keys_mutex_);
          study_.unit_keys_.push_back(std::move(mine[k]));
        }
        if (k + 1 == mine.size()) {
          study_.pool_->submit(std::move(track));
        } else {
          sim::VehicleTrack copy = track;
          study_.pool_->submit(std::move(copy));
        }
      }
      ++position_;
    }

    // Streaming drives take the kept tracks' states as they arrive.
    sim::TrackCollector::StateStream states() {
      if (!streaming_) return {};
      return {[this](std::int64_t start_index, const std::string& id, const VehicleState& s) {
                streaming_->state(start_index, id, s);
              },
              [this](std::int64_t start_index) { streaming_->dropped(start_index); }};
    }

    // The traffic's per-step hook, which also advances the streaming drives a batch at a time.
    std::function<void(double t_s)> on_step(std::function<void(double t_s)> progress) {
      return [this, progress = std::move(progress)](double t_s) {
        progress(t_s);
        if (streaming_) streaming_->after_step();
      };
    }

    // The traffic ended: the streaming drives still buffered run and end.
    void finish() {
      if (streaming_) streaming_->flush();
    }

    // With shards, the tracks no run of this shard drives are followed without their states.
    sim::TrackCollector::Keep keep() const {
      if (study_.o_.shard_count <= 1) return {};
      return [this](std::int64_t start_index) { return planner_.shard_drives(start_index, group_runs_); };
    }

   private:
    StudyRun& study_;
    const std::vector<int> group_runs_;
    const std::uint64_t traffic_seed_;
    const std::string recording_;
    UnitPlanner planner_;
    std::int64_t position_ = 0;
    std::unique_ptr<StreamingUnits> streaming_;
  };

  // What the replay of traffic seed g reports of each step.
  std::function<void(double t_s)> replay_progress(int g) {
    return [this, g](double t_s) {
      if (stop_.load() || failed_.load()) throw Interrupted{};
      replayed_s_ = t_s - s_.traffic.begin_s;
      report_progress(g);
    };
  }

  // Replays the recording of traffic seed g into work units.
  bool replay_into_units(const TrafficInput& in_g, int g, std::uint64_t traffic_seed, const std::string& recording) {
    UnitFeed feed(*this, g, traffic_seed, recording);
    try {
      run_traffic(in_g, SourceChoice{recording, 0, "localhost", ""}, o_.input, std::ref(feed),
                  feed.on_step(replay_progress(g)), feed.keep(), feed.states());
      feed.finish();
    } catch (const Interrupted&) {
      return false;
    }
    return true;
  }

  // Records traffic seed g through the recorder hook and turns its steps into work units as
  // the recorder passes them on, the drives running while SUMO goes on; the rest is read from
  // the recording once it is complete. The units of this traffic are held (not stored) until
  // then: a recording that fails, or an interruption, leaves none of them in the store.
  bool follow_recording(const TrafficInput& in_g, int g, const std::string& recording) {
    const std::uint64_t traffic_seed = in_g.sumo.seed;
    UnitFeed feed(*this, g, traffic_seed, recording);
    TrafficTracks tracks(in_g, o_.input, std::ref(feed), feed.on_step(replay_progress(g)), feed.keep(), feed.states());
    sim::TrafficStream stream(recording);
    stream.select([&tracks](const std::string& id) { return tracks.equips(id); });
    const auto consume = [&](std::string_view bytes) {
      stream.append(bytes);
      sim::TrafficStep step;
      // Steps past the end are still decoded: their blocks are checked.
      while (stream.next(step)) tracks.add(step);
    };
    {
      const std::lock_guard<std::mutex> lock(store_mutex_);
      following_ = traffic_seed;
    }
    try {
      if (!succeeded(record(in_g, g, recording, consume), traffic_seed)) return false;
      recorded_s_ = s_.duration_s;
      consume_file_from(recording, stream.bytes(), consume);
      stream.finish();
      tracks.finish();
      feed.finish();
    } catch (const Interrupted&) {
      return false;
    }
    confirm_followed_traffic();
    return true;
  }

  // Passes the bytes of `path` from byte `offset` on to `consume` a MiB at a time (the rest of a
  // recording the drives have not caught up with: its size grows with the traffic, so it is not
  // read whole); UnusableRecording when the file is shorter (it is not the file its recorder
  // passed on).
  static void consume_file_from(const std::string& path, std::uint64_t offset,
                                const std::function<void(std::string_view)>& consume) {
    std::ifstream f(path, std::ios::binary);
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!f || ec) throw DataError(path, "cannot read the traffic recording");
    if (size < offset) {
      throw sim::UnusableRecording(path, "the file has " + std::to_string(size) + " bytes, fewer than the " +
                                             std::to_string(offset) + " its recorder passed on");
    }
    f.seekg(static_cast<std::streamoff>(offset));
    std::string chunk(std::size_t{1} << 20, '\0');
    for (std::uintmax_t left = size - offset; left > 0;) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uintmax_t>(left, chunk.size()));
      f.read(chunk.data(), static_cast<std::streamsize>(n));
      if (!f) throw DataError(path, "cannot read the traffic recording");
      consume(std::string_view(chunk.data(), n));
      left -= n;
    }
  }

  StudyOutcome interrupted() {
    outcome_.interrupted = true;
    // Dropping the pool drops what is queued; drives already running finish and commit, except
    // those of a traffic still being followed, which are held and dropped with it.
    pool_.reset();
    outcome_.units_stored = stored_;
    return outcome_;
  }

  void write_and_publish() {
    results::RunResults r = store_->read();
    store_->close();
    throw_if_nothing_succeeded(r);
    warn_unscored(r);
    if (s_.outputs.report) {
      r.roads = scenario_road_lines(s_);
      r.buildings = scenario_building_outlines(s_);
    }
    results::RunFolderFiles files;
    files.sqlite = s_.outputs.sqlite;
    files.tracks = s_.outputs.tracks;
    files.report = s_.outputs.report;
    files.paper_tables = s_.outputs.paper_tables;
    outcome_.summary = results::write_run_folder_files(outcome_.partial, r, study_keys_, files, kProgramVersion);
    publish_run_folder(outcome_.partial, o_.out);
    outcome_.final_path = o_.out;
  }

  // A study none of whose drives was scored has no result to publish; with shards, another
  // shard's drives may have been.
  void throw_if_nothing_succeeded(const results::RunResults& r) const {
    if (o_.shard_count > 1) return;
    const results::VehicleResult* first_unscored = nullptr;
    for (const results::VehicleResult& v : r.vehicles) {
      if (v.skipped_reason.empty()) return;
      if (first_unscored == nullptr) first_unscored = &v;
    }
    const std::string where = " (the work is in " + outcome_.partial + ")";
    if (!r.failed_units.empty()) {
      const results::FailedUnit& f = r.failed_units.front();
      throw DataError(o_.input, "no work unit succeeded: " + std::to_string(r.failed_units.size()) +
                                    " failed, the first (run " + std::to_string(f.run) + ", vehicle '" + f.vehicle +
                                    "'): " + f.reason + where);
    }
    if (first_unscored != nullptr) {
      throw DataError(o_.input, "no drive could be scored: " + std::to_string(r.vehicles.size()) +
                                    " drives, the first (run " + std::to_string(first_unscored->run) +
                                    "): " + first_unscored->skipped_reason + where);
    }
    throw DataError(o_.input, "no equipped vehicle drove in the traffic: nothing to score");
  }

  void warn_unscored(const results::RunResults& r) {
    std::size_t skipped = 0;
    for (const results::VehicleResult& v : r.vehicles) {
      if (v.skipped_reason.empty()) continue;
      ++skipped;
      if (s_.monte_carlo.runs == 1) warning("not scored: " + v.skipped_reason);
    }
    if (s_.monte_carlo.runs > 1 && skipped > 0) {
      warning(std::to_string(skipped) + " drives not scored (summary.json: vehicles[].skipped_reason)");
    }
  }

  void info(const std::string& line) const {
    if (hooks_.info) hooks_.info(line);
  }
  void warning(const std::string& line) const {
    if (hooks_.warning) hooks_.warning(line);
  }

  // Destroyed last: the folder stays locked until the pool and the store are gone.
  std::unique_ptr<WorkFolderClaim> claim_;
  const scenarios::Scenario& s_;
  const StudyOptions& o_;
  const StudyHooks& hooks_;
  const std::atomic<bool>& stop_;
  std::size_t& stored_;
  const TrafficInput in_;
  std::string scenario_text_;
  StudyIdentity me_;
  StudyOutcome outcome_;
  std::unique_ptr<ScenarioWorld> world_;
  sim::SensorSuite suite_;
  sim::PipelineConfig pipeline_;
  std::map<std::string, std::string> study_keys_;
  std::unique_ptr<results::ResultsStore> store_;
  std::set<std::pair<int, std::string>> done_;
  std::mutex unit_keys_mutex_;
  std::vector<UnitKey> unit_keys_;
  std::mutex store_mutex_;
  std::atomic<bool> failed_{false};
  std::map<int, std::set<std::string>> used_stems_;
  // The traffic seed whose recording is being followed, and its units finished meanwhile
  // (store_mutex_).
  std::optional<std::uint64_t> following_;
  std::vector<FinishedUnit> held_;
  double recorded_s_ = 0.0;
  double replayed_s_ = 0.0;
  std::unique_ptr<sim::DrivePool> pool_;
};

}  // namespace

StudyOutcome run_study(const scenarios::Scenario& s, const StudyOptions& o, const StudyHooks& hooks,
                       const std::atomic<bool>& stop) {
  if (!s.study.ablation.empty()) {
    check_study_options(s, o);
    return run_ablation_study(s, o, hooks, stop);
  }
  std::size_t stored = 0;
  StudyRun run(s, o, hooks, stop, stored);
  try {
    return run.run();
  } catch (const ConfigError&) {
    // Bad input: a new study could never finish, so it leaves nothing behind.
    run.stop_workers();
    run.abandon();
    throw;
  } catch (const DataError&) {
    // Unusable data found before any unit was stored is bad input too; after, the stored units
    // are kept for the user to see (and to resume once the data is fixed).
    run.stop_workers();
    if (stored == 0) run.abandon();
    throw;
  }
  // Any other failure (disk full, a SUMO worker killed) keeps the work folder: the same
  // command resumes.
}

}  // namespace sumonav::study
