// Fault injection into `sumonav run` (issue 20): the study killed with SIGKILL at five points
// (including its finalization), its SUMO worker killed at five moments, a full disk (the
// file-size limit) at three points, SIGTERM, and ten pairs of concurrent launches on one --out.
// After each, the final folder equals an uninterrupted run's files byte for byte (once the same
// command has been run again), or the command exits non-zero with its work folder intact.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "hostile_cli.hpp"
#include "sumonav/core/errors.hpp"

namespace sumonav::hostile {
namespace {

const char* const kStudyFiles[] = {"summary.json",   "outages.csv", "results.sqlite",
                                   "tracks.geojson", "report.html", "scenario.yaml"};

std::string study_yaml() {
  return "name: grid-faults\nseed: 7\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 200\ntraffic:\n  sumocfg: " +
         kGrid +
         "\n  equipped: {vehicles: [probe, probe2]}\noutages:\n  - {start_s: 100, duration_s: 30, visible: 0}\n"
         "nav: {schemes: [lc2d], methods: [kf, kf-pci]}\nmonte_carlo: {runs: 4, traffic_seeds: 2}\n";
}

class FaultInjection : public ::testing::Test {
 protected:
  void SetUp() override {
    // The uninterrupted study every trial must reproduce, shared by the suite's processes.
    fixtures_ = shared_fixtures("faults", [](const fs::path& d) {
      write_file_atomically((d / "s.yaml").string(), study_yaml());
      const test::CommandResult r =
          test::sumonav("run " + (d / "s.yaml").string() + " --quiet --out " + (d / "whole").string());
      ASSERT_EQ(r.code, 0) << r.output;
    });
    const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("sumonav-faults-" + std::to_string(::getpid()) + "-" + t->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  std::string scenario() const { return fixtures_ + "/s.yaml"; }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> run_args(const std::string& name) const {
    return {"run", scenario(), "--quiet", "--out", out(name)};
  }
  std::string command(const std::string& name) const { return "run " + scenario() + " --quiet --out " + out(name); }

  // The run folder `name` holds exactly the uninterrupted study's files, byte for byte, and no
  // work folder is left beside it.
  void expect_whole(const std::string& name) const {
    std::set<std::string> expected;
    for (const char* f : kStudyFiles) {
      expected.insert(f);
      EXPECT_EQ(read_file(out(name) + "/" + f), read_file(fixtures_ + "/whole/" + f)) << name << ": " << f;
    }
    EXPECT_EQ(tree_of(out(name)), expected) << name;
    EXPECT_FALSE(fs::exists(out(name) + ".partial")) << name;
  }

  // Runs the same command again; it must finish with the whole study's files.
  void resume_and_check(const std::string& name) const {
    const test::CommandResult again = test::sumonav(command(name));
    ASSERT_EQ(again.code, 0) << name << ": " << again.output;
    expect_whole(name);
  }

  std::string fixtures_;
  fs::path dir_;
};

// Polls until `ready` holds or the process ends; true when it held with the process alive.
bool wait_until(pid_t pid, const std::function<bool()>& ready) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < until) {
    if (ready()) return ::kill(pid, 0) == 0;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return false;
}

bool any_file(const fs::path& dir, const std::string& prefix) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename().string().rfind(prefix, 0) == 0) return true;
  }
  return false;
}

// The pid of `parent`'s child whose command line holds `word`, or 0.
pid_t child_with(pid_t parent, const std::string& word) {
  std::error_code ec;
  for (fs::directory_iterator it("/proc", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(it->path() / "stat");
    std::string pid_text, comm, state;
    long long ppid = 0;
    if (!(stat >> pid_text >> comm >> state >> ppid) || ppid != parent) continue;
    try {
      if (read_file((it->path() / "cmdline").string()).find(word) != std::string::npos) {
        return static_cast<pid_t>(std::stol(name));
      }
    } catch (const Error&) {
      // The process ended meanwhile.
    }
  }
  return 0;
}

TEST_F(FaultInjection, TheStudyKilledAtFivePointsResumesToTheSameFiles) {
  struct Point {
    const char* name;
    std::function<bool(const fs::path& partial)> reached;
  };
  const std::vector<Point> points = {
      {"claimed", [](const fs::path& p) { return fs::exists(p / "study.json"); }},
      {"first_recording", [](const fs::path& p) { return fs::exists(p / "traffic" / "seed-7.trec"); }},
      {"second_recording_begun", [](const fs::path& p) { return any_file(p / "traffic", "seed-8.trec.tmp."); }},
      {"second_recording", [](const fs::path& p) { return fs::exists(p / "traffic" / "seed-8.trec"); }},
      {"finalizing", [](const fs::path& p) { return fs::exists(p / "summary.json") || fs::exists(p / "outages.csv"); }},
  };
  int landed = 0;
  for (const Point& point : points) {
    const std::string name = std::string("killed-") + point.name;
    const fs::path partial = out(name) + ".partial";
    const pid_t pid = test::spawn_sumonav(run_args(name), out(name + ".log"));
    const bool alive = wait_until(pid, [&] { return point.reached(partial); });
    if (alive) ::kill(pid, SIGKILL);
    const int code = test::wait_exit(pid);
    if (alive && code == 128 + SIGKILL) {
      ++landed;
      EXPECT_FALSE(fs::exists(out(name))) << point.name << ": a killed study published its folder";
      EXPECT_TRUE(fs::is_regular_file(partial / "study.json")) << point.name;
    }
    resume_and_check(name);
  }
  // Polling may miss the short finalization; every other point is reached with the study alive.
  EXPECT_GE(landed, 4);
}

TEST_F(FaultInjection, ItsSumoWorkerKilledAtFiveMomentsExitsOneAndResumes) {
  int landed = 0;
  for (const int delay_ms : {0, 10, 30, 60, 120}) {
    const std::string name = "worker-" + std::to_string(delay_ms);
    const pid_t pid = test::spawn_sumonav(run_args(name), out(name + ".log"));
    pid_t worker = 0;
    wait_until(pid, [&] { return (worker = child_with(pid, "_traffic-worker")) != 0; });
    if (worker != 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
      ::kill(worker, SIGKILL);
    }
    const int code = test::wait_exit(pid);
    const std::string log = read_file(out(name + ".log"));
    // A worker that had finished its recording (a zombie) ignores the kill: the study then ends.
    if (code != 0) {
      EXPECT_EQ(code, 1) << log;
      EXPECT_NE(log.find("the SUMO worker was killed by signal 9"), std::string::npos) << log;
      EXPECT_NE(log.find("run the same command again with the same --out to resume"), std::string::npos) << log;
      EXPECT_TRUE(fs::is_regular_file(out(name) + ".partial/study.json"));
      EXPECT_FALSE(fs::exists(out(name)));
      ++landed;
      resume_and_check(name);
    } else {
      expect_whole(name);
    }
  }
  // On a fast machine a worker may finish its recording before the later kills.
  EXPECT_GE(landed, 2);
}

// RLIMIT_FSIZE makes every write beyond the size fail with EFBIG, as a full disk fails with
// ENOSPC (SIGXFSZ ignored, as the disk-full case raises no signal). Three points: the study's
// work store cannot be created (30 KB), the store fills up after some units (120 KB), and the
// SUMO worker's recording fails (the limit set on the worker alone, 20 KB).
TEST_F(FaultInjection, AFullDiskAtThreePointsExitsOneAndResumesOnceThereIsRoom) {
  struct Point {
    const char* name;
    rlim_t study_limit;
    rlim_t worker_limit;
    const char* says;
  };
  const rlim_t none = RLIM_INFINITY;
  const std::vector<Point> points = {
      {"store_created", 30'000, none, "work.sqlite': disk full (or a quota or file-size limit reached"},
      {"store_filled", 120'000, none, "work.sqlite': disk full (or a quota or file-size limit reached"},
      {"recording", none, 20'000, "the SUMO worker exited with status 1"},
  };
  for (const Point& point : points) {
    const std::string name = std::string("full-") + point.name;
    const rlim_t limit = point.study_limit;
    const pid_t pid = test::spawn_sumonav(run_args(name), out(name + ".log"), [limit] {
      ::signal(SIGXFSZ, SIG_IGN);
      const rlimit r{limit, limit};
      ::setrlimit(RLIMIT_FSIZE, &r);
    });
    if (point.worker_limit != none) {
      pid_t worker = 0;
      ASSERT_TRUE(wait_until(pid, [&] { return (worker = child_with(pid, "_traffic-worker")) != 0; }));
      const rlimit r{point.worker_limit, point.worker_limit};
      ASSERT_EQ(::prlimit(worker, RLIMIT_FSIZE, &r, nullptr), 0);
    }
    const int code = test::wait_exit(pid);
    const std::string log = read_file(out(name + ".log"));
    EXPECT_EQ(code, 1) << point.name << ": " << log;
    EXPECT_NE(log.find(point.says), std::string::npos) << point.name << ": " << log;
    EXPECT_NE(log.find("run the same command again with the same --out to resume"), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(out(name)));
    EXPECT_TRUE(fs::is_regular_file(out(name) + ".partial/study.json")) << log;
    resume_and_check(name);
  }
}

TEST_F(FaultInjection, SigtermStopsWithExit143AndResumes) {
  const std::string name = "terminated";
  const pid_t pid = test::spawn_sumonav(run_args(name), out(name + ".log"));
  ASSERT_TRUE(wait_until(pid, [&] { return fs::exists(out(name) + ".partial/traffic/seed-8.trec"); }));
  ::kill(pid, SIGTERM);
  const int code = test::wait_exit(pid);
  const std::string log = read_file(out(name + ".log"));
  if (code != 0) {  // the study may have ended before the signal arrived
    EXPECT_EQ(code, 143) << log;
    EXPECT_NE(log.find("to resume, run the same command again"), std::string::npos) << log;
  }
  resume_and_check(name);
}

// Ctrl-C or SIGTERM of a command that writes output: the staging folder, temp files and SUMO's
// logs are removed, a line says so, and the exit code is 128 + the signal. An abort while SUMO
// runs in the command is bad input (exit 2), with the same clean-up.
TEST_F(FaultInjection, InterruptedCommandsLeaveNothing) {
  const fs::path tmp = dir_ / "tmp";
  fs::create_directories(tmp);
  const std::string yaml = out("long.yaml");
  std::string text = study_yaml();
  text.replace(text.find("duration_s: 200"), 15, "duration_s: 900");
  write_file_atomically(yaml, text);
  struct Trial {
    std::vector<std::string> args;
    int sig;
    int code;
    std::string says;
  };
  // SIGABRT stands for libsumo failing an assertion, which it does on some inputs.
  const std::vector<Trial> trials = {
      {{"sensors", yaml, "--out", out("sensors-int")}, SIGINT, 130, "interrupted by SIGINT"},
      {{"sensors", yaml, "--out", out("sensors-term")}, SIGTERM, 143, "interrupted by SIGTERM"},
      {{"truth", yaml, "--out", out("truth-int")}, SIGINT, 130, "interrupted by SIGINT"},
      {{"truth", yaml, "--out", out("truth-term")}, SIGTERM, 143, "interrupted by SIGTERM"},
      {{"record", kGrid, "--out", out("rec.trec")}, SIGTERM, 143, "interrupted by SIGTERM"},
      {{"truth", yaml, "--out", out("truth-abort")}, SIGABRT, 2, "SUMO aborted (SIGABRT) on this input"},
      {{"sensors", yaml, "--out", out("sensors-abort")}, SIGABRT, 2, "SUMO aborted (SIGABRT) on this input"},
  };
  int landed = 0;
  for (const Trial& t : trials) {
    const std::set<std::string> before = tree_of(dir_);
    const std::string log = out("signal.log");
    const pid_t pid = test::spawn_sumonav(t.args, log, [&tmp] {
      ::setenv("TMPDIR", tmp.c_str(), 1);
      const rlimit no_core{0, 0};  // an abort's core file would be a leftover of the test's own
      ::setrlimit(RLIMIT_CORE, &no_core);
    });
    // Once SUMO runs (its log exists), the command is writing.
    const bool alive = wait_until(pid, [&] { return !tree_of(tmp).empty(); });
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (alive) ::kill(pid, t.sig);
    const int code = test::wait_exit(pid);
    const std::string said = read_file(log);
    fs::remove(log);
    if (code == 0) continue;  // finished before the signal
    ++landed;
    // An abort sent from outside lands inside a libsumo call (SUMO's abort: exit 2) or between
    // two (the command's own: SIGABRT's default after the clean-up).
    if (t.sig == SIGABRT && code == 128 + SIGABRT) {
      EXPECT_EQ(said.find(t.says), std::string::npos) << said;
    } else {
      EXPECT_EQ(code, t.code) << t.args[0] << ": " << said;
      EXPECT_NE(said.find(t.says), std::string::npos) << said;
    }
    std::string extra;
    for (const std::string& f : tree_of(dir_)) {
      if (before.count(f) == 0 && f != "signal.log") extra += " " + f;
    }
    EXPECT_TRUE(extra.empty()) << t.args[0] << " left:" << extra << "\n" << said;
  }
  EXPECT_GE(landed, 5);
}

// Two studies started at once on one --out: one works, the other refuses (the folder is in use,
// or already published) and removes nothing; the winner's folder is the whole study's.
TEST_F(FaultInjection, ConcurrentLaunchesOnOneOutNeverDestroyEachOther) {
  for (int trial = 0; trial < 10; ++trial) {
    const std::string name = "concurrent-" + std::to_string(trial);
    const pid_t a = test::spawn_sumonav(run_args(name), out(name + ".a.log"));
    const pid_t b = test::spawn_sumonav(run_args(name), out(name + ".b.log"));
    const int code_a = test::wait_exit(a);
    const int code_b = test::wait_exit(b);
    const std::string logs = read_file(out(name + ".a.log")) + read_file(out(name + ".b.log"));
    EXPECT_EQ(std::min(code_a, code_b), 0) << logs;
    EXPECT_EQ(std::max(code_a, code_b), 2) << logs;
    const bool refused = logs.find("is in use by another sumonav process") != std::string::npos ||
                         logs.find("already exists") != std::string::npos ||
                         logs.find("exists and is not empty") != std::string::npos;
    EXPECT_TRUE(refused) << logs;
    expect_whole(name);
  }
}

}  // namespace
}  // namespace sumonav::hostile
