// `sumonav run --runs N` on the test grid: one row per (run, vehicle, outage, scheme, method);
// run 0 equals a single run; identical files for 1 and 2 threads; a study killed (SIGKILL) or
// interrupted (SIGINT) and started again ends with the files of an uninterrupted one; a SUMO
// worker that aborts costs only its traffic's units; shards merged and MPI ranks give the
// single-process files; bad options exit 2.

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "run_command.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

const std::string kGrid = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";

std::string scenario(const std::string& name, const std::string& extra) {
  return "name: " + name +
         "\nseed: 7\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 300\n"
         "traffic:\n  sumocfg: " +
         kGrid +
         "\n  equipped: {vehicles: [probe, probe2]}\n"
         "outages:\n  - {start_s: 100, duration_s: 30, visible: [3, 0]}\n  - {start_s: 200, duration_s: 40, visible: "
         "3}\n"
         "nav:\n  schemes: [lc2d, tc3d]\n  methods: [kf, kf-pci]\n" +
         extra;
}

// The files a finished study must reproduce bit for bit.
const char* const kStudyFiles[] = {"summary.json", "outages.csv", "results.sqlite", "tracks.geojson", "report.html"};

long long stored_units(const std::string& db_path) {
  sqlite3* db = nullptr;
  long long n = -1;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_busy_timeout(db, 2000);
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT count(*) FROM units", -1, &st, nullptr) == SQLITE_OK &&
        sqlite3_step(st) == SQLITE_ROW) {
      n = sqlite3_column_int64(st, 0);
    }
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  return n;
}

// Waits until `file` exists (or the process ended). The work store is locked while the study
// runs, so the tests watch the second traffic's recording: it appears once the first
// traffic's units are all stored, before any unit of the second is.
bool wait_for_file(pid_t pid, const std::string& file) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < until) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    if (fs::exists(file)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

class MonteCarloCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::path(::testing::TempDir()) / ("sumonav_mc_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    write_file_atomically(path("mc.yaml"), scenario("grid-mc", "monte_carlo: {runs: 3, traffic_seeds: 2}\n"));
    const test::CommandResult r = test::sumonav("run " + path("mc.yaml") + " --quiet --out " + path("mc"));
    ASSERT_EQ(r.code, 0) << r.output;
    summary_ = nlohmann::json::parse(read_file(path("mc/summary.json")));
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static std::string path(const std::string& name) { return (root_ / name).string(); }
  // An uninterrupted study long enough (10 runs) to be stopped part way.
  static const std::vector<std::string>& long_study() {
    static const std::vector<std::string> args = {"--runs", "10", "--traffic-seeds", "2"};
    if (!fs::exists(path("long"))) {
      const test::CommandResult r =
          test::sumonav("run " + path("mc.yaml") + " --quiet --runs 10 --traffic-seeds 2 --out " + path("long"));
      EXPECT_EQ(r.code, 0) << r.output;
    }
    return args;
  }
  static void expect_same_files(const std::string& a, const std::string& b) {
    for (const char* f : kStudyFiles) {
      EXPECT_EQ(read_file(path(a + "/" + f)), read_file(path(b + "/" + f))) << a << " vs " << b << ": " << f;
    }
  }
  static fs::path root_;
  static nlohmann::json summary_;
};
fs::path MonteCarloCli::root_;
nlohmann::json MonteCarloCli::summary_;

TEST_F(MonteCarloCli, OneRowPerRunVehicleOutageSchemeAndMethod) {
  EXPECT_EQ(summary_["runs"], 3);
  ASSERT_EQ(summary_["traffic_seeds"].size(), 2u);
  EXPECT_EQ(summary_["failed_units"].size(), 0u);
  // 3 runs x 2 vehicles.
  EXPECT_EQ(summary_["vehicles"].size(), 6u);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path("mc/results.sqlite").c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db,
                               "SELECT run, count(*), count(DISTINCT vehicle), count(DISTINCT scheme), "
                               "count(DISTINCT method) FROM outage_metrics GROUP BY run ORDER BY run",
                               -1, &st, nullptr),
            SQLITE_OK);
  int runs = 0;
  while (sqlite3_step(st) == SQLITE_ROW) {
    EXPECT_EQ(sqlite3_column_int(st, 0), runs);
    // 2 vehicles x 2 schemes x (outage 1 at 3 and 0 satellites + outage 2) x 2 methods.
    EXPECT_EQ(sqlite3_column_int(st, 1), 2 * 2 * 3 * 2);
    EXPECT_EQ(sqlite3_column_int(st, 2), 2);
    EXPECT_EQ(sqlite3_column_int(st, 3), 2);
    EXPECT_EQ(sqlite3_column_int(st, 4), 2);
    ++runs;
  }
  EXPECT_EQ(runs, 3);
  sqlite3_finalize(st);
  // Runs have their own sensor noise: run 0 and run 2 share the traffic but not the errors.
  ASSERT_EQ(sqlite3_prepare_v2(db,
                               "SELECT a.rms_2d_m, b.rms_2d_m FROM outage_metrics a JOIN outage_metrics b "
                               "ON a.vehicle = b.vehicle AND a.scheme = b.scheme AND a.outage = b.outage AND "
                               "a.visible_sats = b.visible_sats AND a.method = b.method "
                               "WHERE a.run = 0 AND b.run = 2 AND a.vehicle = 'probe'",
                               -1, &st, nullptr),
            SQLITE_OK);
  int pairs = 0;
  while (sqlite3_step(st) == SQLITE_ROW) {
    EXPECT_NE(sqlite3_column_double(st, 0), sqlite3_column_double(st, 1));
    ++pairs;
  }
  EXPECT_EQ(pairs, 2 * 3 * 2);
  sqlite3_finalize(st);
  sqlite3_close(db);
}

TEST_F(MonteCarloCli, SummaryGivesConfidenceIntervalsPerScheme) {
  for (const char* scheme : {"lc2d", "tc3d"}) {
    const nlohmann::json& mc = summary_["schemes"][scheme]["monte_carlo"];
    ASSERT_TRUE(mc.is_object()) << scheme;
    const nlohmann::json& kf = mc["kf"];
    // 3 runs x (probe's 3 outage variants + probe2's 2: it arrives before the second outage).
    EXPECT_EQ(kf["n"], 15) << scheme;
    const double lo = kf["ci95"][0].get<double>();
    const double hi = kf["ci95"][1].get<double>();
    EXPECT_LT(lo, kf["mean"].get<double>());
    EXPECT_GT(hi, kf["mean"].get<double>());
    EXPECT_TRUE(mc["improvement_pct"]["kf-pci"]["ci95"].is_array());
  }
}

TEST_F(MonteCarloCli, RunZeroEqualsASingleRun) {
  write_file_atomically(path("single.yaml"), scenario("grid-mc", ""));
  const test::CommandResult r = test::sumonav("run " + path("single.yaml") + " --quiet --out " + path("single"));
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json one = nlohmann::json::parse(read_file(path("single/summary.json")));
  for (const char* scheme : {"lc2d", "tc3d"}) {
    const nlohmann::json& a = one["schemes"][scheme]["outages"];
    std::vector<nlohmann::json> run0;
    for (const nlohmann::json& o : summary_["schemes"][scheme]["outages"]) {
      if (o["run"] == 0) run0.push_back(o);
    }
    ASSERT_EQ(run0.size(), a.size()) << scheme;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(run0[i]["kf"]["rms_2d_m"], a[i]["kf"]["rms_2d_m"]) << scheme << " " << i;
      EXPECT_EQ(run0[i]["kf-pci"]["rms_2d_m"], a[i]["kf-pci"]["rms_2d_m"]) << scheme << " " << i;
    }
  }
}

TEST_F(MonteCarloCli, TwoAndThreeThreadsGiveTheSameFiles) {
  for (const char* threads : {"2", "3"}) {
    const std::string out = std::string("mc-t") + threads;
    const test::CommandResult r =
        test::sumonav("run " + path("mc.yaml") + " --quiet --threads " + threads + " --out " + path(out));
    ASSERT_EQ(r.code, 0) << r.output;
    expect_same_files("mc", out);
  }
}

TEST_F(MonteCarloCli, KilledStudyResumesToTheSameFiles) {
  const std::string out = path("killed");
  const std::string db = out + ".partial/work.sqlite";
  std::vector<std::string> args = {"run", path("mc.yaml"), "--quiet", "--out", out};
  for (const std::string& a : long_study()) args.push_back(a);
  const pid_t pid = test::spawn_sumonav(args, path("killed.log"));
  const std::string second =
      out + ".partial/traffic/seed-" + std::to_string(summary_["traffic_seeds"][1].get<long long>()) + ".trec";
  ASSERT_TRUE(wait_for_file(pid, second)) << read_file(path("killed.log"));
  ::kill(pid, SIGKILL);
  EXPECT_EQ(test::wait_exit(pid), 128 + SIGKILL);
  const long long before = stored_units(db);
  // Runs 0, 2, 4, 6, 8 (the first traffic) x 2 vehicles are in; the second traffic's are not all.
  EXPECT_GE(before, 10);
  EXPECT_LT(before, 20) << "the study ended before it was killed; the test proves nothing";
  EXPECT_FALSE(fs::exists(out));
  const test::CommandResult again =
      test::sumonav("run " + path("mc.yaml") + " --runs 10 --traffic-seeds 2 --out " + out);
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("resuming"), std::string::npos) << again.output;
  EXPECT_FALSE(fs::exists(out + ".partial"));
  expect_same_files("long", "killed");
}

TEST_F(MonteCarloCli, CtrlCStopsCleanlyAndSaysHowToResume) {
  const std::string out = path("interrupted");
  const std::string db = out + ".partial/work.sqlite";
  std::vector<std::string> args = {"run", path("mc.yaml"), "--out", out};
  for (const std::string& a : long_study()) args.push_back(a);
  const pid_t pid = test::spawn_sumonav(args, path("interrupted.log"));
  const std::string second =
      out + ".partial/traffic/seed-" + std::to_string(summary_["traffic_seeds"][1].get<long long>()) + ".trec";
  ASSERT_TRUE(wait_for_file(pid, second)) << read_file(path("interrupted.log"));
  ::kill(pid, SIGINT);
  EXPECT_EQ(test::wait_exit(pid), 130);
  const std::string log = read_file(path("interrupted.log"));
  EXPECT_NE(log.find("interrupted"), std::string::npos) << log;
  EXPECT_NE(log.find("to resume, run the same command again"), std::string::npos) << log;
  EXPECT_NE(log.find("--out " + out), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_LT(stored_units(db), 20) << "the study ended before it was interrupted";
  const test::CommandResult again =
      test::sumonav("run " + path("mc.yaml") + " --quiet --runs 10 --traffic-seeds 2 --out " + out);
  ASSERT_EQ(again.code, 0) << again.output;
  expect_same_files("long", "interrupted");
}

// SUMO aborting (a failed assertion) on a traffic is bad input: exit 2 with SUMO's message,
// no run folder; it would abort again, so nothing invites a resume.
TEST_F(MonteCarloCli, AnAbortingSumoWorkerIsBadInputWithSumosMessage) {
  const nlohmann::json& seeds = summary_["traffic_seeds"];
  const std::string bad = std::to_string(seeds[1].get<long long>());
  const test::CommandResult r = test::sumonav("run " + path("mc.yaml") + " --quiet --out " + path("aborted"),
                                              "SUMONAV_FAULT_ABORT_TRAFFIC_SEED=" + bad);
  ASSERT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("traffic seed " + bad + ": the SUMO worker was killed by signal 6"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(path("aborted")));
}

// A worker killed from outside (the OOM killer, a user) may succeed next time: exit 1, the work
// folder kept, the resume command printed, and the same command ends with the files of an
// uninterrupted study.
TEST_F(MonteCarloCli, AKilledSumoWorkerExitsOneAndTheSameCommandResumes) {
  const nlohmann::json& seeds = summary_["traffic_seeds"];
  const std::string bad = std::to_string(seeds[1].get<long long>());
  const std::string cmd = "run " + path("mc.yaml") + " --quiet --out " + path("killed-worker");
  const test::CommandResult r = test::sumonav(cmd, "SUMONAV_FAULT_KILL_TRAFFIC_SEED=" + bad);
  ASSERT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("traffic seed " + bad + ": the SUMO worker was killed by signal 9"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("run the same command again with the same --out to resume"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_regular_file(path("killed-worker.partial/study.json")));
  EXPECT_FALSE(fs::exists(path("killed-worker")));
  const test::CommandResult again = test::sumonav(cmd);
  ASSERT_EQ(again.code, 0) << again.output;
  expect_same_files("mc", "killed-worker");
  EXPECT_FALSE(fs::exists(path("killed-worker.partial")));
}

// The study drives the vehicles whose track has ended while SUMO goes on: a worker killed late
// in its traffic (at 250 s of 300) leaves none of that traffic's units in the store, and the
// same command resumes to the uninterrupted files.
TEST_F(MonteCarloCli, AWorkerKilledLateLeavesNoneOfItsTrafficsUnits) {
  const nlohmann::json& seeds = summary_["traffic_seeds"];
  const std::string bad = std::to_string(seeds[1].get<long long>());
  const std::string cmd = "run " + path("mc.yaml") + " --quiet --out " + path("killed-late");
  const test::CommandResult r =
      test::sumonav(cmd, "SUMONAV_FAULT_KILL_TRAFFIC_SEED=" + bad + " SUMONAV_FAULT_AFTER_S=250");
  ASSERT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("traffic seed " + bad + ": the SUMO worker was killed by signal 9"), std::string::npos)
      << r.output;
  // Runs 0 and 2 drive in the first traffic, run 1 in the second.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path("killed-late.partial/work.sqlite").c_str(), &db, SQLITE_OPEN_READONLY, nullptr),
            SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT run, count(*) FROM units GROUP BY run ORDER BY run", -1, &st, nullptr),
            SQLITE_OK);
  std::vector<std::pair<int, int>> units;
  while (sqlite3_step(st) == SQLITE_ROW) units.emplace_back(sqlite3_column_int(st, 0), sqlite3_column_int(st, 1));
  sqlite3_finalize(st);
  sqlite3_close(db);
  EXPECT_EQ(units, (std::vector<std::pair<int, int>>{{0, 2}, {2, 2}}));
  EXPECT_FALSE(fs::exists(path("killed-late")));
  const test::CommandResult again = test::sumonav(cmd);
  ASSERT_EQ(again.code, 0) << again.output;
  expect_same_files("mc", "killed-late");
}

TEST_F(MonteCarloCli, ShardsMergeIntoTheSingleProcessFiles) {
  for (const char* shard : {"0/2", "1/2"}) {
    const std::string name = std::string("shard") + shard[0];
    const test::CommandResult r =
        test::sumonav("run " + path("mc.yaml") + " --quiet --shard " + shard + " --out " + path(name));
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const nlohmann::json half = nlohmann::json::parse(read_file(path("shard0/summary.json")));
  EXPECT_LT(half["vehicles"].size(), 6u);
  EXPECT_GT(half["vehicles"].size(), 0u);
  const test::CommandResult m =
      test::sumonav("merge --quiet --out " + path("merged") + " " + path("shard1") + " " + path("shard0"));
  ASSERT_EQ(m.code, 0) << m.output;
  expect_same_files("mc", "merged");
  const test::CommandResult missing = test::sumonav("merge --out " + path("merged-bad") + " " + path("shard1"));
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("shard"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(path("merged-bad")));
}

// With nav_csv on, the shards' navigation files are named as in one process and merge copies
// them; --mpi, which would leave them on the ranks, refuses them.
TEST_F(MonteCarloCli, ShardsKeepTheNavigationFilesOfOneProcess) {
  write_file_atomically(path("nav.yaml"), scenario("grid-mc", "monte_carlo: {runs: 2}\noutputs: {nav_csv: true}\n"));
  ASSERT_EQ(test::sumonav("run " + path("nav.yaml") + " --quiet --out " + path("nav-one")).code, 0);
  for (const char* shard : {"0/2", "1/2"}) {
    const test::CommandResult r = test::sumonav("run " + path("nav.yaml") + " --quiet --shard " + shard + " --out " +
                                                path(std::string("nav-shard") + shard[0]));
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const test::CommandResult m =
      test::sumonav("merge --quiet --out " + path("nav-merged") + " " + path("nav-shard0") + " " + path("nav-shard1"));
  ASSERT_EQ(m.code, 0) << m.output;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(path("nav-one"))) {
    const std::string name = e.path().filename().string();
    if (name.rfind("nav_", 0) != 0) continue;
    names.push_back(name);
    EXPECT_EQ(read_file(e.path().string()), read_file(path("nav-merged/" + name))) << name;
  }
  // 2 runs x 2 vehicles x 2 schemes x 2 methods x 2 satellite variants.
  EXPECT_EQ(names.size(), 32u);
  EXPECT_TRUE(fs::exists(path("nav-one/nav_r1_probe_lc2d_kf_variant0.csv")));
  std::size_t merged = 0;
  for (const auto& e : fs::directory_iterator(path("nav-merged")))
    merged += e.path().filename().string().rfind("nav_", 0) == 0;
  EXPECT_EQ(merged, names.size());
  const test::CommandResult mpi = test::sumonav("run " + path("nav.yaml") + " --quiet --mpi --out " + path("nav-mpi"));
  EXPECT_EQ(mpi.code, 2) << mpi.output;
}

TEST_F(MonteCarloCli, TwoMpiRanksOnLoopbackGiveTheSingleProcessFiles) {
  const bool require = std::getenv("SUMONAV_REQUIRE_MPI") != nullptr;
  const test::CommandResult has = test::shell("command -v mpirun");
  if (has.code != 0) {
    if (require) FAIL() << "mpirun not found and SUMONAV_REQUIRE_MPI is set";
    GTEST_SKIP() << "sumonav-skip: mpirun not installed";
  }
  const test::CommandResult r = test::shell(
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,tcp "
      "OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo OMPI_MCA_plm=isolated "
      "OMPI_MCA_rmaps_base_oversubscribe=1 mpirun --oversubscribe -np 2 " +
      std::string(SUMONAV_BINARY) + " run " + path("mc.yaml") + " --quiet --mpi --out " + path("mpi"));
  if (r.output.find("built without MPI") != std::string::npos && !require) GTEST_SKIP() << "sumonav-skip: " << r.output;
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_files("mc", "mpi");
  EXPECT_FALSE(fs::exists(path("mpi.ranks")));
}

// A recording (--replay) or SUMO over TraCI (--launch) gives one traffic, recorded in-process
// for TraCI: the same numbers as the supervised embedded SUMO.
TEST_F(MonteCarloCli, RecordedAndTraciTrafficGiveTheEmbeddedNumbers) {
  const std::string one_traffic = " --quiet --runs 2 --traffic-seeds 1 --out ";
  const test::CommandResult embedded = test::sumonav("run " + path("mc.yaml") + one_traffic + path("embedded"));
  ASSERT_EQ(embedded.code, 0) << embedded.output;
  const test::CommandResult rec = test::sumonav("record " + path("mc.yaml") + " --out " + path("mc.trec"));
  ASSERT_EQ(rec.code, 0) << rec.output;
  const test::CommandResult replayed =
      test::sumonav("run " + path("mc.yaml") + " --replay " + path("mc.trec") + one_traffic + path("replayed"));
  ASSERT_EQ(replayed.code, 0) << replayed.output;
  const test::CommandResult traci =
      test::sumonav("run " + path("mc.yaml") + " --launch sumo" + one_traffic + path("traci"));
  ASSERT_EQ(traci.code, 0) << traci.output;
  for (const char* f : {"summary.json", "outages.csv"}) {
    EXPECT_EQ(read_file(path("embedded/") + f), read_file(path("replayed/") + f)) << f;
    EXPECT_EQ(read_file(path("embedded/") + f), read_file(path("traci/") + f)) << f;
  }
  const test::CommandResult two_seeds =
      test::sumonav("run " + path("mc.yaml") + " --replay " + path("mc.trec") + " --quiet --out " + path("two-seeds"));
  EXPECT_EQ(two_seeds.code, 2) << two_seeds.output;
  EXPECT_NE(two_seeds.output.find("give one traffic"), std::string::npos) << two_seeds.output;
}

TEST_F(MonteCarloCli, AnotherStudysWorkFolderIsRefused) {
  const std::string out = path("other");
  fs::create_directories(out + ".partial");
  write_file_atomically(out + ".partial/study.json",
                        R"({"fingerprint": "0123456789abcdef", "shard_index": 0, "shard_count": 1})");
  const test::CommandResult r = test::sumonav("run " + path("mc.yaml") + " --quiet --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("holds the work of another study"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(MonteCarloCli, BadOptionsExitTwo) {
  // The last is found by the SUMO worker (a named vehicle never departs): bad input, not a crash.
  for (const char* bad : {"--shard 2/2", "--shard x", "--runs 0", "--runs 2 --traffic-seeds 3", "--mpi --shard 0/2",
                          "--vehicles nobody"}) {
    const test::CommandResult r =
        test::sumonav("run " + path("mc.yaml") + " --quiet " + bad + " --out " + path("bad-options"));
    EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
    EXPECT_FALSE(fs::exists(path("bad-options"))) << bad;
    EXPECT_FALSE(fs::exists(path("bad-options.partial"))) << bad;
  }
}

}  // namespace
}  // namespace sumonav
