// The study without the binary: run_study on the test grid with SUMO embedded in the test
// process or recorded by an injected recorder; the work folder's lifecycle (claimed, refused
// when another study's or in use, published complete, nothing left after bad input); a failed
// traffic (retryable, or bad input); an interruption and its resume, and a resume refused for a
// damaged recording or work store; the work units spread over shards.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>
#include <unistd.h>

#include "error_message.hpp"
#include "grid_study.hpp"
#include "recording_hooks.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sim/traffic_recording.hpp"
#include "sumonav/study/study.hpp"
#include "sumonav/study/work_folder.hpp"
#include "sumonav/study/work_units.hpp"

namespace sumonav::study {
namespace {

namespace fs = std::filesystem;

using test::grid_scenario;
using test::record_and_pass_on;
using test::record_at_scratch_path;
using test::record_here;

std::size_t nav_files_in(const std::string& folder) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(folder)) n += e.path().filename().string().rfind("nav_", 0) == 0;
  return n;
}

long long units_of_run(const std::string& store, int run) {
  sqlite3* db = nullptr;
  long long n = -1;
  if (sqlite3_open_v2(store.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* st = nullptr;
    const std::string sql = "SELECT count(*) FROM units WHERE run = " + std::to_string(run);
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW) {
      n = sqlite3_column_int64(st, 0);
    }
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  return n;
}

class StudyTest : public test::ScratchFolderTest {
 protected:
  // A 200 s study of the grid's probe vehicle: one outage, LC with KF and KF-PCI.
  std::string write_scenario(const std::string& extra = "") const {
    return write("study.yaml", grid_scenario("study-test",
                                             "nav:\n  schemes: [lc2d]\n  methods: [kf, kf-pci]\n"
                                             "outputs: {report: false, tracks: false}\n" +
                                                 extra));
  }

  // Runs the study `o` of `s` until the first unit of its second traffic's run is stored, and
  // stops it there (its work folder stays for a resume).
  static void interrupt_after_first_unit(const scenarios::Scenario& s, const StudyOptions& o) {
    std::atomic<bool> stop{false};
    ASSERT_TRUE(run_study(s, o, test::stop_in_second_traffic(s, stop), stop).interrupted);
  }

  // The run folder of `o` holds the files of the uninterrupted study `whole`.
  static void expect_files_of(const StudyOutcome& whole, const StudyOptions& o) {
    for (const char* f : {"summary.json", "outages.csv", "results.sqlite"}) {
      EXPECT_EQ(read_file((fs::path(whole.final_path) / f).string()), read_file((fs::path(o.out) / f).string())) << f;
    }
  }

  // The probe and 6 vehicles of the background flows, whose crossings end long before the
  // traffic does; LC with KF; the navigation files on (a drive writes them as it runs).
  std::string write_fleet_scenario(const std::string& extra = "") const {
    return write("fleet.yaml",
                 "name: fleet\nseed: 7\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 200\n"
                 "traffic:\n  sumocfg: " +
                     test::kGrid +
                     "\n  equipped: {vehicles: [probe], random: 6}\n"
                     "outages:\n  - {start_s: 100, duration_s: 30, visible: 0}\n"
                     "nav:\n  schemes: [lc2d]\n  methods: [kf]\n"
                     "outputs: {report: false, tracks: false, nav_csv: true}\n" +
                     extra);
  }

  StudyOptions options(const std::string& scenario, const std::string& out_name) const {
    StudyOptions o;
    o.input = scenario;
    o.out = (dir_ / out_name).string();
    return o;
  }
};

TEST_F(StudyTest, EmbeddedSumoPublishesACompleteRunFolderAndRemovesTheWorkFiles) {
  const std::string path = write_scenario();
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const StudyOptions o = options(path, "run");
  std::vector<double> positions;
  StudyHooks hooks;
  hooks.progress = [&](double position_s, std::size_t) { positions.push_back(position_s); };
  const std::atomic<bool> stop{false};
  const StudyOutcome r = run_study(s, o, hooks, stop);

  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(r.final_path, o.out);
  EXPECT_EQ(r.units_stored, 1u);
  EXPECT_EQ(r.units_resumed, 0u);
  for (const char* f : {"summary.json", "outages.csv", "results.sqlite", "scenario.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::path(o.out) / f)) << f;
  }
  for (const char* f : {"work.sqlite", "study.json", "traffic"}) EXPECT_FALSE(fs::exists(fs::path(o.out) / f)) << f;
  EXPECT_FALSE(fs::exists(partial_folder(o.out)));
  ASSERT_EQ(r.summary["vehicles"].size(), 1u);
  EXPECT_EQ(r.summary["schemes"]["lc2d"]["outages"].size(), 1u);
  // The traffic is recorded (positions below the duration) and then replayed (above it).
  ASSERT_FALSE(positions.empty());
  EXPECT_LT(positions.front(), s.duration_s);
  EXPECT_GT(positions.back(), s.duration_s);
  EXPECT_LE(positions.back(), progress_span_s(s) + 1e-9);
}

TEST_F(StudyTest, InjectedRecorderIsAskedOncePerTrafficSeedWithTheStudysRequest) {
  const std::string path = write_scenario("monte_carlo: {runs: 3, traffic_seeds: 2}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  StudyOptions o = options(path, "run");
  std::vector<RecordingRequest> asked;
  StudyHooks hooks;
  hooks.record_traffic = [&](const RecordingRequest& q, const std::atomic<bool>&,
                             const std::function<void(double)>& on_time) {
    asked.push_back(q);
    return record_here(q, on_time);
  };
  const std::atomic<bool> stop{false};
  const StudyOutcome r = run_study(s, o, hooks, stop);
  ASSERT_EQ(asked.size(), 2u);
  EXPECT_EQ(asked[0].traffic_seed, s.traffic.seed);
  EXPECT_EQ(asked[1].traffic_seed, s.traffic.seed + 1);
  EXPECT_EQ(asked[0].study_seed, 7u);
  EXPECT_EQ(asked[0].scenario_path, path);
  EXPECT_EQ(fs::path(asked[0].recording).parent_path(), fs::path(partial_folder(o.out)) / "traffic");
  EXPECT_EQ(r.units_stored, 3u);  // 3 runs x 1 vehicle
  EXPECT_EQ(r.summary["runs"], 3);
}

// A recording that failed for a reason that may pass (the worker killed from outside, a full
// disk) stops the study with Error; its work stays, and the same call resumes to a full result.
TEST_F(StudyTest, ARetryableTrafficFailureKeepsTheWorkAndTheSameCallResumes) {
  const std::string path = write_scenario("monte_carlo: {runs: 2, traffic_seeds: 2}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const std::atomic<bool> stop{false};
  const StudyOutcome whole = run_study(s, options(path, "whole"), {}, stop);
  const StudyOptions o = options(path, "run");
  bool fail_second = true;
  StudyHooks hooks;
  hooks.record_traffic = [&](const RecordingRequest& q, const std::atomic<bool>&, const std::function<void(double)>&) {
    if (fail_second && q.traffic_seed == s.traffic.seed + 1) {
      RecordingOutcome killed;
      killed.retryable = true;
      killed.reason = "the SUMO worker was killed by signal 9 (Killed)";
      return killed;
    }
    return record_here(q);
  };
  try {
    run_study(s, o, hooks, stop);
    FAIL() << "expected an Error";
  } catch (const DataError& e) {
    FAIL() << "a retryable failure is not bad input: " << e.what();
  } catch (const ConfigError& e) {
    FAIL() << "a retryable failure is not bad input: " << e.what();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "traffic seed " + std::to_string(s.traffic.seed + 1) +
                                         ": the SUMO worker was killed by signal 9 (Killed)");
  }
  EXPECT_TRUE(fs::is_regular_file(fs::path(partial_folder(o.out)) / "study.json"));
  EXPECT_FALSE(fs::exists(o.out));
  fail_second = false;
  const StudyOutcome resumed = run_study(s, o, hooks, stop);
  ASSERT_FALSE(resumed.interrupted);
  EXPECT_EQ(resumed.summary["failed_units"].size(), 0u);
  EXPECT_EQ(resumed.summary["vehicles"], whole.summary["vehicles"]);
  EXPECT_FALSE(fs::exists(partial_folder(o.out)));
  EXPECT_FALSE(fs::exists(fs::path(o.out) / "study.lock"));
}

// SUMO aborting on a traffic (an assertion) is bad input: it would abort again.
TEST_F(StudyTest, ASumoAbortIsBadInputNamingTheTrafficSeed) {
  const std::string path = write_scenario("monte_carlo: {runs: 2, traffic_seeds: 2}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const StudyOptions o = options(path, "run");
  StudyHooks hooks;
  hooks.record_traffic = [&](const RecordingRequest& q, const std::atomic<bool>&, const std::function<void(double)>&) {
    RecordingOutcome aborted;
    aborted.bad_input = true;
    aborted.reason = "the SUMO worker was killed by signal 6 (Aborted): MSVehicle.cpp:5248 assertion";
    if (q.traffic_seed == s.traffic.seed + 1) return aborted;
    return record_here(q);
  };
  const std::atomic<bool> stop{false};
  const std::string msg = sumonav::test::data_error([&] { run_study(s, o, hooks, stop); });
  EXPECT_NE(msg.find("traffic seed " + std::to_string(s.traffic.seed + 1) + ": the SUMO worker"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("MSVehicle.cpp:5248"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(o.out));
}

// A study in which no drive was scored has nothing to publish and says why: here the recorder
// keeps only SUMO's first 0.3 s, too short a drive for the filters to start.
TEST_F(StudyTest, AStudyWithNoSuccessfulUnitNeverSucceeds) {
  const std::string path = write_scenario();
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const StudyOptions o = options(path, "run");
  StudyHooks hooks;
  hooks.record_traffic = [&](const RecordingRequest& q, const std::atomic<bool>&, const std::function<void(double)>&) {
    TrafficInput in = traffic_input(scenarios::load_scenario(q.scenario_path), q.vehicles);
    in.seed = q.study_seed;
    in.sumo.seed = q.traffic_seed;
    in.sumo.end_s = in.sumo.begin_s + 0.3;
    record_traffic(in, {}, q.scenario_path, q.recording);
    return RecordingOutcome{};
  };
  const std::atomic<bool> stop{false};
  const std::string msg = sumonav::test::data_error([&] { run_study(s, o, hooks, stop); });
  EXPECT_NE(msg.find("no drive could be scored: 1 drives, the first (run 0): vehicle 'probe': no "
                     "valid fix with the vehicle moving"),
            std::string::npos)
      << msg;
  EXPECT_FALSE(fs::exists(o.out));
}

TEST_F(StudyTest, BadInputFromTheRecorderLeavesNothingBehind) {
  const std::string path = write_scenario();
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const StudyOptions o = options(path, "run");
  StudyHooks hooks;
  hooks.record_traffic = [](const RecordingRequest&, const std::atomic<bool>&, const std::function<void(double)>&) {
    RecordingOutcome bad;
    bad.bad_input = true;
    bad.reason = "routes.xml:3: bad departSpeed";
    return bad;
  };
  const std::atomic<bool> stop{false};
  const std::string msg = sumonav::test::data_error([&] { run_study(s, o, hooks, stop); });
  EXPECT_NE(msg.find("bad departSpeed"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(partial_folder(o.out)));
  EXPECT_FALSE(fs::exists(o.out));
}

TEST_F(StudyTest, AnotherStudysWorkFolderIsRefusedAndLeftUntouched) {
  const std::string path = write_scenario();
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const StudyOptions o = options(path, "run");
  { const WorkFolderClaim other(partial_folder(o.out), StudyIdentity{"0123456789abcdef", 0, 1}); }
  const std::string marker = (fs::path(partial_folder(o.out)) / "traffic" / "keep.me").string();
  std::ofstream(marker) << "x";
  const std::atomic<bool> stop{false};
  EXPECT_THROW(run_study(s, o, {}, stop), ConfigError);
  EXPECT_TRUE(fs::is_regular_file(marker));
  EXPECT_FALSE(fs::exists(o.out));
}

// A shard folder begun by a sumonav that dealt units by hand-over position (its study.json has
// no unit_dealing) is refused: resuming it under the start-order dealing would store units
// another shard also stores, or none would store them.
TEST_F(StudyTest, AShardFolderOfTheOlderDealingIsRefused) {
  const std::string partial = (dir_ / "shard.partial").string();
  const StudyIdentity me{"0123456789abcdef", 1, 2};
  { const WorkFolderClaim first(partial, me); }
  { const WorkFolderClaim again(partial, me); }  // this version's own folder resumes
  const fs::path record = fs::path(partial) / "study.json";
  nlohmann::json j = nlohmann::json::parse(read_file(record.string()));
  EXPECT_EQ(j.value("unit_dealing", ""), "track-start");
  j.erase("unit_dealing");
  write_file_atomically(record.string(), j.dump(2) + "\n");
  try {
    const WorkFolderClaim old(partial, me);
    ADD_FAILURE() << "an older shard folder was resumed";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("is a shard begun by an older sumonav"), std::string::npos) << e.what();
  }
  // A single process deals as it always did: its record carries no mark and needs none.
  const std::string single = (dir_ / "single.partial").string();
  { const WorkFolderClaim first(single, StudyIdentity{"0123456789abcdef", 0, 1}); }
  EXPECT_FALSE(nlohmann::json::parse(read_file((fs::path(single) / "study.json").string())).contains("unit_dealing"));
  const WorkFolderClaim again(single, StudyIdentity{"0123456789abcdef", 0, 1});
}

// A `<out>.partial` that holds a user's files but no study.json is not this study's to remove,
// even when the study fails on bad input.
TEST_F(StudyTest, BadInputNeverRemovesAFolderItDidNotMake) {
  const std::string path = write_scenario();
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const StudyOptions o = options(path, "run");
  fs::create_directories(partial_folder(o.out));
  const std::string mine = (fs::path(partial_folder(o.out)) / "notes.txt").string();
  std::ofstream(mine) << "mine";
  StudyHooks hooks;
  hooks.record_traffic = [](const RecordingRequest&, const std::atomic<bool>&, const std::function<void(double)>&) {
    RecordingOutcome bad;
    bad.bad_input = true;
    bad.reason = "routes.xml:3: bad departSpeed";
    return bad;
  };
  const std::atomic<bool> stop{false};
  EXPECT_THROW(run_study(s, o, hooks, stop), DataError);
  EXPECT_TRUE(fs::is_regular_file(mine));
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().find(".abandoned-"), std::string::npos) << e.path();
  }
}

// Two claims of one folder at once (two studies given the same --out): the second is refused
// with the holder's pid and touches nothing, and never removes the folder it did not begin.
TEST_F(StudyTest, AWorkFolderInUseIsRefusedAndNeverRemovedByTheLoser) {
  const std::string partial = (dir_ / "busy.partial").string();
  const StudyIdentity me{"0123456789abcdef", 0, 1};
  const WorkFolderClaim first(partial, me);
  EXPECT_TRUE(first.began());
  try {
    const WorkFolderClaim second(partial, me);
    ADD_FAILURE() << "a second claim of a held folder succeeded";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(partial + ": is in use by another sumonav process (pid " +
                                         std::to_string(::getpid()) + ")"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_regular_file(fs::path(partial) / "study.json"));
}

// A resumed claim removes what killed writers left (temp files, their journals) and nothing
// else: SQLite's hot journal of the store must survive for its rollback.
TEST_F(StudyTest, AResumedClaimSweepsOnlyTempFiles) {
  const std::string partial = (dir_ / "swept.partial").string();
  const StudyIdentity me{"0123456789abcdef", 0, 1};
  { const WorkFolderClaim first(partial, me); }
  const fs::path p(partial);
  const std::vector<std::string> temp = {"study.json.tmp.4242", "results.sqlite.tmp.4242.0",
                                         "results.sqlite.tmp.4242.0-journal", "traffic/seed-7.trec.tmp.99"};
  const std::vector<std::string> kept = {
      "work.sqlite", "work.sqlite-journal",    "traffic/seed-7.trec", "notes.tmp.txt",
      "a.tmp.",      "traffic/seed-7.trec.log"};
  for (const std::string& f : temp) std::ofstream(p / f) << "x";
  for (const std::string& f : kept) std::ofstream(p / f) << "x";
  const WorkFolderClaim again(partial, me);
  EXPECT_FALSE(again.began());
  EXPECT_EQ(again.swept().size(), temp.size());
  for (const std::string& f : temp) EXPECT_FALSE(fs::exists(p / f)) << f;
  for (const std::string& f : kept) EXPECT_TRUE(fs::exists(p / f)) << f;
  again.abandon();  // not begun here: nothing is removed
  EXPECT_TRUE(fs::is_regular_file(p / "study.json"));
}

TEST_F(StudyTest, AnInterruptedStudyKeepsItsUnitsAndResumesToTheSameFiles) {
  const std::string path = write_scenario("monte_carlo: {runs: 2, traffic_seeds: 2}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const std::atomic<bool> never{false};
  const StudyOutcome whole = run_study(s, options(path, "whole"), {}, never);

  // Stopped during the second traffic's recording, once the first traffic's unit is stored (it
  // drives on the pool meanwhile; a unit still queued at the stop is dropped).
  const StudyOptions o = options(path, "resumed");
  std::atomic<bool> stop{false};
  const StudyOutcome first = run_study(s, o, test::stop_in_second_traffic(s, stop), stop);
  ASSERT_TRUE(first.interrupted);
  EXPECT_EQ(first.units_stored, 1u);
  EXPECT_TRUE(fs::is_regular_file(fs::path(partial_folder(o.out)) / "work.sqlite"));
  EXPECT_FALSE(fs::exists(o.out));

  const StudyOutcome second = run_study(s, o, {}, never);
  EXPECT_FALSE(second.interrupted);
  EXPECT_EQ(second.units_resumed, 1u);
  EXPECT_EQ(second.units_stored, 2u);
  expect_files_of(whole, o);
}

// Issue 20: a recording in the work folder damaged between sessions (one bit) stops the resume
// before any of its states is used, naming the file and the step; deleted, it is recorded
// anew and the study ends with an uninterrupted run's files.
TEST_F(StudyTest, ADamagedRecordingStopsTheResumeAndIsRecordedAnewOnceDeleted) {
  const std::string path = write_scenario("monte_carlo: {runs: 2, traffic_seeds: 2}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const std::atomic<bool> never{false};
  const StudyOutcome whole = run_study(s, options(path, "whole"), {}, never);

  const StudyOptions o = options(path, "resumed");
  interrupt_after_first_unit(s, o);
  const std::string recording =
      (fs::path(partial_folder(o.out)) / "traffic" / ("seed-" + std::to_string(s.traffic.seed) + ".trec")).string();
  std::string bytes = read_file(recording);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
  write_file_atomically(recording, bytes);

  try {
    run_study(s, o, {}, never);
    FAIL() << "the damaged recording was replayed";
  } catch (const sim::UnusableRecording& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(recording + " step ", 0), 0u) << what;
    EXPECT_NE(what.find("): checksum mismatch: the recording is damaged; record it again (this study's own "
                        "recording: delete it and run the same command again, which records it anew and resumes)"),
              std::string::npos)
        << what;
  }
  EXPECT_TRUE(fs::is_regular_file(fs::path(partial_folder(o.out)) / "work.sqlite"));
  EXPECT_FALSE(fs::exists(o.out));

  fs::remove(recording);
  const StudyOutcome resumed = run_study(s, o, {}, never);
  EXPECT_EQ(resumed.units_resumed, 1u);
  expect_files_of(whole, o);
}

// Issue 20: a blob of the work store damaged between sessions stops the resume, naming the
// file, the table, the row and its unit; deleted, the store is made anew and its units run
// again, to an uninterrupted run's files.
TEST_F(StudyTest, ADamagedWorkStoreStopsTheResumeAndIsRunAnewOnceDeleted) {
  const std::string path = write_scenario("monte_carlo: {runs: 2, traffic_seeds: 2}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const std::atomic<bool> never{false};
  const StudyOutcome whole = run_study(s, options(path, "whole"), {}, never);

  const StudyOptions o = options(path, "resumed");
  interrupt_after_first_unit(s, o);
  const std::string store = (fs::path(partial_folder(o.out)) / "work.sqlite").string();
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(store.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "UPDATE error_series SET error_1hz_m = zeroblob(length(error_1hz_m)) "
                         "WHERE rowid = (SELECT MIN(rowid) FROM error_series WHERE length(error_1hz_m) > 0)",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  EXPECT_EQ(sqlite3_changes(db), 1);
  sqlite3_close(db);

  try {
    run_study(s, o, {}, never);
    FAIL() << "the damaged store was resumed";
  } catch (const DataError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("'" + store + "' error_series row ", 0), 0u) << what;
    EXPECT_NE(what.find(", run 0, vehicle 'probe'): checksum mismatch: the work store is damaged; delete it and run "
                        "the study again, which runs its units anew"),
              std::string::npos)
        << what;
  }
  EXPECT_TRUE(fs::is_regular_file(store));
  EXPECT_FALSE(fs::exists(o.out));

  fs::remove(store);
  const StudyOutcome again = run_study(s, o, {}, never);
  EXPECT_EQ(again.units_resumed, 0u);
  expect_files_of(whole, o);
}

// A recorder that passes its bytes on (the CLI's worker): the vehicles whose drive has ended
// are driven while the recording goes on, none of the traffic's units is stored before the
// recording is complete, and the files are those of the study that records first and then
// replays, for 1, 2 and 3 threads.
TEST_F(StudyTest, AFollowedRecordingDrivesWhileItIsRecordedToTheSameFiles) {
  const std::string path = write_fleet_scenario();
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const std::atomic<bool> never{false};
  const StudyOutcome whole = run_study(s, options(path, "whole"), {}, never);
  ASSERT_GE(whole.units_stored, 5u);
  for (const int threads : {1, 2, 3}) {
    StudyOptions o = options(path, "followed-" + std::to_string(threads));
    o.threads = threads;
    bool passing = false;
    std::size_t stored_while_passing = 0;
    std::size_t nav_files_before_the_end = 0;
    StudyHooks hooks;
    hooks.progress = [&](double, std::size_t stored) {
      if (passing) stored_while_passing = std::max(stored_while_passing, stored);
    };
    hooks.record_traffic = [&](const RecordingRequest& q, const std::atomic<bool>&,
                               const std::function<void(double)>&) {
      EXPECT_TRUE(q.on_recorded);
      passing = true;
      return record_and_pass_on(q, [&](std::size_t passed, std::size_t total) {
        if (passed == total) {
          nav_files_before_the_end = nav_files_in(partial_folder(o.out));
          passing = false;
        }
      });
    };
    const StudyOutcome r = run_study(s, o, hooks, never);
    ASSERT_FALSE(r.interrupted);
    EXPECT_EQ(stored_while_passing, 0u) << threads;
    // One thread drives inline, as the bytes arrive: the drives of the crossings have run.
    if (threads == 1) {
      EXPECT_GE(nav_files_before_the_end, 3u);
    }
    EXPECT_EQ(r.units_stored, whole.units_stored);
    expect_files_of(whole, o);
    EXPECT_EQ(nav_files_in(o.out), nav_files_in(whole.final_path));
  }
}

// A followed recording that fails part way (the worker killed) leaves none of its traffic's
// units in the store, though some of its drives ran; the resume ends with the files of an
// uninterrupted study.
TEST_F(StudyTest, AFollowedRecordingThatFailsLeavesNoneOfItsUnits) {
  const std::string path = write_fleet_scenario("monte_carlo: {runs: 2, traffic_seeds: 2}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const std::atomic<bool> never{false};
  const StudyOutcome whole = run_study(s, options(path, "whole"), {}, never);
  const StudyOptions o = options(path, "failed");
  std::size_t nav_files_first = 0;
  std::size_t nav_files_second = 0;
  StudyHooks hooks;
  hooks.record_traffic = [&](const RecordingRequest& q, const std::atomic<bool>&, const std::function<void(double)>&) {
    if (q.traffic_seed != s.traffic.seed + 1) return record_and_pass_on(q, {});
    nav_files_first = nav_files_in(partial_folder(o.out));
    const std::string scratch = record_at_scratch_path(q);
    const std::string bytes = read_file(scratch);
    q.on_recorded(std::string_view(bytes).substr(0, bytes.size() - 100));
    nav_files_second = nav_files_in(partial_folder(o.out));
    fs::remove(scratch);
    RecordingOutcome killed;
    killed.retryable = true;
    killed.reason = "the SUMO worker was killed by signal 9 (Killed)";
    return killed;
  };
  EXPECT_THROW(run_study(s, o, hooks, never), Error);
  EXPECT_GT(nav_files_second, nav_files_first) << "no drive of the second traffic ran: the test proves nothing";
  const std::string store = (fs::path(partial_folder(o.out)) / "work.sqlite").string();
  const long long first_traffic_units = units_of_run(store, 0);
  EXPECT_GE(first_traffic_units, 5);
  EXPECT_EQ(units_of_run(store, 1), 0);
  hooks.record_traffic = [&](const RecordingRequest& q, const std::atomic<bool>&, const std::function<void(double)>&) {
    return record_and_pass_on(q, {});
  };
  const StudyOutcome resumed = run_study(s, o, hooks, never);
  EXPECT_EQ(resumed.units_resumed, static_cast<std::size_t>(first_traffic_units));
  expect_files_of(whole, o);
}

// Stopped while a followed recording is passed on: nothing of that traffic is stored, and
// the resume records it again to the files of an uninterrupted study.
TEST_F(StudyTest, AStudyStoppedWhileFollowingARecordingResumesToTheSameFiles) {
  const std::string path = write_fleet_scenario();
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const std::atomic<bool> never{false};
  const StudyOutcome whole = run_study(s, options(path, "whole"), {}, never);
  const StudyOptions o = options(path, "stopped");
  std::atomic<bool> stop{false};
  StudyHooks hooks;
  hooks.record_traffic = [&](const RecordingRequest& q, const std::atomic<bool>&, const std::function<void(double)>&) {
    return record_and_pass_on(q, [&](std::size_t passed, std::size_t total) {
      if (passed > total / 2) stop.store(true);
    });
  };
  try {
    const StudyOutcome first = run_study(s, o, hooks, stop);
    EXPECT_TRUE(first.interrupted);
    EXPECT_EQ(first.units_stored, 0u);
  } catch (...) {
    FAIL() << "a stop is no failure";
  }
  stop.store(false);
  const StudyOutcome second = run_study(s, o, hooks, never);
  EXPECT_EQ(second.units_resumed, 0u);
  expect_files_of(whole, o);
}

TEST(WorkUnits, ShardsPartitionTheUnitsAndAgreeOnFileStems) {
  scenarios::MonteCarloSettings mc;
  mc.runs = 5;
  mc.traffic_seeds = 2;
  EXPECT_EQ(runs_of_traffic(mc, 0), (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(runs_of_traffic(mc, 1), (std::vector<int>{1, 3}));
  const std::vector<std::string> vehicles = {"a", "b/c", "b_c", "d"};
  std::map<std::pair<int, std::int64_t>, std::string> seen;  // (run, order) -> stem
  for (int shard = 0; shard < 3; ++shard) {
    std::map<int, std::set<std::string>> stems;
    UnitPlanner planner(mc.runs, ShardChoice{shard, 3}, true, stems);
    for (int g = 0; g < 2; ++g) {
      for (std::size_t p = 0; p < vehicles.size(); ++p) {
        // Tracks are handed over in another order than they started: the order of the outputs
        // follows the hand-over (p), the shard the start (k).
        const auto start = static_cast<std::int64_t>(vehicles.size() - 1 - p);
        const std::vector<UnitKey> units = planner.units_of(vehicles[p], static_cast<std::int64_t>(p), start,
                                                            runs_of_traffic(mc, g), static_cast<unsigned>(100 + g), {});
        EXPECT_EQ(planner.shard_drives(start, runs_of_traffic(mc, g)), !units.empty()) << vehicles[p];
        for (const UnitKey& k : units) {
          EXPECT_EQ(k.order, unit_order(k.run, static_cast<std::int64_t>(p)));
          EXPECT_EQ((start * mc.runs + k.run) % 3, shard);
          EXPECT_TRUE(seen.emplace(std::make_pair(k.run, k.order), k.stem).second) << "unit in two shards";
        }
      }
    }
  }
  // Every (run, track) unit exactly once over the shards, with the same stem any shard would give.
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(mc.runs) * vehicles.size());
  EXPECT_EQ(seen.at({2, unit_order(2, 1)}), "r2_b_c");
  EXPECT_EQ(seen.at({2, unit_order(2, 2)}), "r2_b_c~2");
}

TEST(WorkUnits, StoredUnitsAreNotPlannedAgain) {
  std::map<int, std::set<std::string>> stems;
  UnitPlanner planner(2, ShardChoice{0, 1}, false, stems);
  const std::vector<UnitKey> keys = planner.units_of("veh", 0, 0, {0, 1}, 5, {{1, "veh"}});
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_EQ(keys[0].run, 0);
  EXPECT_EQ(keys[0].stem, "");
}

TEST(WorkFolder, PartialFolderDropsTrailingSlashesAndFingerprintIsStable) {
  EXPECT_EQ(partial_folder("out/run//"), "out/run.partial");
  // FNV-1a of the empty string and of "a" (the published test vectors).
  EXPECT_EQ(fingerprint_of(""), "cbf29ce484222325");
  EXPECT_EQ(fingerprint_of("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace sumonav::study
