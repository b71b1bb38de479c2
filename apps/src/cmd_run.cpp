// sumonav run: a scenario end to end. SUMO drives the fleet, every equipped
// vehicle gets its truth, sensors and navigation (every requested scheme x
// method on the same sensor stream), each study outage is scored against the
// truth, and the run folder receives summary.json, outages.csv, results.sqlite,
// tracks.geojson and report.html (docs/results.md). With
// --runs (monte_carlo:) it is a Monte Carlo study of runs x vehicles, resumable
// after Ctrl-C or kill -9, split over shards or MPI ranks (docs/monte-carlo.md,
// docs/cluster.md).

#include <signal.h>

#include <atomic>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>

#include "cli_study.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "mpi_study.hpp"
#include "source_options.hpp"
#include "summary_tables.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/study/work_folder.hpp"

namespace sumonav::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signals{0};
std::atomic<int> g_first_signal{0};

// 128 + the signal, the shell's convention: 130 after Ctrl-C, 143 after SIGTERM, 129 after
// SIGHUP (a closed terminal).
int interrupted_exit_code() {
  const int sig = g_first_signal.load();
  return 128 + (sig == SIGTERM || sig == SIGHUP ? sig : SIGINT);
}

// A first Ctrl-C (or SIGTERM, SIGHUP) asks the study to stop after the drives running
// now; a second one ends the process at once (the store keeps every unit
// committed before).
extern "C" void on_stop_signal(int sig) {
  if (g_signals.fetch_add(1) >= 1) ::_exit(128 + sig);
  g_first_signal.store(sig);
  g_stop.store(true);
}

// Installs the handlers for the lifetime of one study.
class StopSignals {
 public:
  StopSignals() {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    // Restarted system calls: a Ctrl-C must not break the TraCI socket or a file write.
    sa.sa_flags = SA_RESTART;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGINT, &sa, &old_int_);
    ::sigaction(SIGTERM, &sa, &old_term_);
    ::sigaction(SIGHUP, &sa, &old_hup_);
  }
  ~StopSignals() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
    ::sigaction(SIGHUP, &old_hup_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  struct sigaction old_hup_ {};
};

// "I/N" with 0 <= I < N.
std::pair<int, int> parse_shard(const std::string& text, const std::string& cmd) {
  const std::size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t used_i = 0;
      std::size_t used_n = 0;
      const int i = std::stoi(text.substr(0, slash), &used_i);
      const int n = std::stoi(text.substr(slash + 1), &used_n);
      if (used_i == slash && used_n == text.size() - slash - 1 && n >= 1 && i >= 0 && i < n) return {i, n};
    }
  } catch (const std::exception&) {
  }
  throw UsageError(cmd, "--shard expects I/N with 0 <= I < N (e.g. 0/4), not '" + text + "'");
}

std::string shell_quoted(const std::string& s) {
  if (s.find_first_of(" '\"$\\") == std::string::npos) return s;
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// What the command line asks for.
struct RunOptions {
  study::StudyOptions study;  // its out is set once the scenario is read (outputs.dir)
  std::optional<std::string> out;
  bool quiet = false;
  bool mpi = false;
  std::optional<std::uint64_t> seed;
  std::optional<int> runs;
  std::optional<int> traffic_seeds;
};

void add_run_options(cxxopts::Options& o) {
  // clang-format off
  o.add_options()
    ("input", "scenario (.yaml)", cxxopts::value<std::string>())
    ("out", "run folder (must not exist, or be empty); default results/runs/<scenario>-<UTC time>",
     cxxopts::value<std::string>())
    ("seed", "study seed (sensor noise, random selections) instead of the scenario's; the traffic keeps "
     "its own", cxxopts::value<std::string>())
    ("runs", "Monte Carlo runs (each with its own sensor seeds) instead of monte_carlo.runs",
     cxxopts::value<std::string>())
    ("traffic-seeds", "distinct SUMO seeds over the runs instead of monte_carlo.traffic_seeds",
     cxxopts::value<std::string>())
    ("shard", "run only shard I of N of the work units (Slurm job arrays); combine with sumonav merge",
     cxxopts::value<std::string>())
    ("mpi", "under mpirun: split the work units over the ranks and merge them on rank 0 (needs --out)")
    ("threads", "drives run on this many threads (SUMO keeps its own process)",
     cxxopts::value<std::string>()->default_value("1"))
    ("vehicles", "study these vehicles (comma-separated ids) instead of the scenario's", cxxopts::value<std::string>())
    ("quiet", "no progress on stderr")
    ("h,help", "show this help");
  // clang-format on
  add_source_options(o);
  o.parse_positional({"input"});
  o.positional_help("SCENARIO");
}

RunOptions run_options(const cxxopts::ParseResult& a, const std::string& cmd) {
  RunOptions r;
  study::StudyOptions& opt = r.study;
  opt.input = required_argument(a, "input", "SCENARIO", cmd);
  opt.threads = static_cast<int>(int_in_range(a, "threads", 1, 256));
  if (a.count("vehicles")) opt.vehicles = parse_name_list(a["vehicles"].as<std::string>(), "vehicles", cmd);
  opt.source = source_choice(a, cmd);
  r.quiet = a.count("quiet") > 0;
  if (a.count("shard")) std::tie(opt.shard_index, opt.shard_count) = parse_shard(a["shard"].as<std::string>(), cmd);
  r.mpi = a.count("mpi") > 0;
  if (r.mpi && a.count("shard")) throw UsageError(cmd, "give --mpi or --shard, not both (the ranks are the shards)");
  if (r.mpi && !a.count("out")) throw UsageError(cmd, "--mpi needs --out (every rank must write to the same folder)");
  if (r.mpi && !mpi_available())
    throw UsageError(cmd, "--mpi: this sumonav was built without MPI (see docs/cluster.md)");
  if (a.count("seed")) r.seed = static_cast<std::uint64_t>(int_in_range(a, "seed", 0, INT64_MAX));
  if (a.count("runs")) r.runs = static_cast<int>(int_in_range(a, "runs", 1, 1'000'000));
  if (a.count("traffic-seeds")) r.traffic_seeds = static_cast<int>(int_in_range(a, "traffic-seeds", 1, 1'000'000));
  if (a.count("out")) {
    r.out = a["out"].as<std::string>();
    check_writable_folder(*r.out, "--out");
  }
  return r;
}

// The command line's seed and Monte Carlo counts over the scenario's.
void apply_overrides(scenarios::Scenario& s, const RunOptions& r, const std::string& cmd) {
  if (r.seed) s.seed = *r.seed;
  if (r.runs) {
    s.monte_carlo.runs = *r.runs;
    if (!r.traffic_seeds) s.monte_carlo.traffic_seeds = std::min(s.monte_carlo.traffic_seeds, *r.runs);
  }
  if (r.traffic_seeds) s.monte_carlo.traffic_seeds = *r.traffic_seeds;
  if (s.monte_carlo.traffic_seeds > s.monte_carlo.runs) {
    throw UsageError(cmd, "--traffic-seeds (" + std::to_string(s.monte_carlo.traffic_seeds) +
                              ") cannot exceed the runs (" + std::to_string(s.monte_carlo.runs) + ")");
  }
}

// A new folder under outputs.dir (default results/runs), named by the scenario and the time.
std::string default_run_folder(const scenarios::Scenario& s) {
  const std::filesystem::path parent =
      s.outputs.dir.empty() ? std::filesystem::path("results/runs") : std::filesystem::path(s.outputs.dir);
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) {
    throw ConfigError(s.outputs.dir.empty() ? std::string("results/runs") : s.source + ": outputs.dir",
                      "cannot create the run folder's parent '" + parent.string() + "': " + ec.message());
  }
  std::set<std::string> none;
  const std::string out = (parent / unique_file_name(none, "", s.name + "-" + utc_timestamp(), "")).string();
  check_writable_folder(out, "outputs.dir");
  return out;
}

void check_mpi_outputs(const scenarios::Scenario& s, const std::string& cmd) {
  if (s.outputs.nav_csv) {
    throw UsageError(cmd,
                     "--mpi gathers results.sqlite only, not nav_*.csv: turn outputs.nav_csv off, or use "
                     "--shard I/N and sumonav merge, which copies them");
  }
  if (!s.outputs.sqlite) throw UsageError(cmd, "--mpi gathers the ranks' results.sqlite: outputs.sqlite must be on");
}

// The command line again with --out made explicit: a resumed study must find the same work
// folder, which a default (timestamped) folder name would not.
std::string resume_command(const study::StudyOptions& opt, const std::vector<std::string>& args) {
  std::string again = "sumonav run " + shell_quoted(opt.input) + " --out " + shell_quoted(opt.out);
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--out" || args[i] == opt.input || (i > 1 && args[i - 1] == "--out") ||
        args[i].rfind("--out=", 0) == 0) {
      continue;
    }
    again += " " + shell_quoted(args[i]);
  }
  return again;
}

void print_interrupted(const study::StudyOutcome& outcome, const std::string& again) {
  std::cerr << "\ninterrupted: " << outcome.units_stored << " work units are stored in " << outcome.partial
            << "\nto resume, run the same command again with the same --out:\n  " << again << "\n";
}

void print_outcome(const scenarios::Scenario& s, const study::StudyOutcome& outcome) {
  const nlohmann::json& summary = outcome.summary;
  const bool ablation = summary.contains("ablation");
  if (ablation) {
    print_ablation_tables(summary);
  } else {
    print_summary_tables(summary);
  }
  if (outcome.units_resumed > 0) {
    std::cout << "resumed: " << outcome.units_resumed << " work units came from the earlier session\n";
  }
  if (ablation) {
    std::cout << summary["groups"].size() << " groups, " << outcome.units_stored << " drives in all, in "
              << outcome.final_path << "\n";
  } else {
    std::cout << summary["vehicles"].size() << " drives in " << outcome.final_path << "\n";
  }
  if (s.outputs.report)
    std::cout << "report: " << (std::filesystem::path(outcome.final_path) / "report.html").string() << "\n";
}

}  // namespace

int run_run(const std::vector<std::string>& args, bool resume_hint) {
  cxxopts::Options o("sumonav run",
                     "Run a scenario end to end: SUMO -> truth -> sensors -> KF and KF-PCI -> per-outage "
                     "errors; writes summary.json, outages.csv, results.sqlite, tracks.geojson and report.html. "
                     "With --runs, a Monte Carlo study; started again with the same --out, an interrupted "
                     "study resumes.");
  add_run_options(o);
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string cmd = "sumonav run";
  RunOptions r = run_options(a, cmd);

  scenarios::Scenario s = scenarios::load_scenario(r.study.input);
  print_warnings(s.gnss.constellation.skipped);
  apply_overrides(s, r, cmd);
  r.study.out = r.out ? *r.out : default_run_folder(s);

  g_stop.store(false);
  g_signals.store(0);
  g_first_signal.store(0);
  const StopSignals signals;
  if (r.mpi) {
    check_mpi_outputs(s, cmd);
    return run_study_mpi(s, r.study, r.quiet, g_stop);
  }
  study::StudyOutcome outcome;
  try {
    outcome = run_cli_study(s, r.study, r.quiet, g_stop);
  } catch (const ConfigError&) {
    throw;
  } catch (const DataError&) {
    throw;
  } catch (const std::exception& e) {
    // A failure that may pass (a full disk, a killed SUMO worker): the work folder stays.
    const std::string partial = study::partial_folder(r.study.out);
    std::cerr << "sumonav: failed: " << e.what() << "\n";
    if (resume_hint && std::filesystem::is_directory(partial)) {
      std::cerr << "the work done is kept in " << partial
                << "; once the cause is fixed, run the same command again with the same --out to resume:\n  "
                << resume_command(r.study, args) << "\n";
    }
    return 1;
  }
  if (outcome.interrupted) {
    if (resume_hint) {
      print_interrupted(outcome, resume_command(r.study, args));
    } else {
      std::cerr << "\ninterrupted: " << outcome.units_stored << " work units are stored in " << outcome.partial << "\n";
    }
    return interrupted_exit_code();
  }
  print_outcome(s, outcome);
  return 0;
}

}  // namespace sumonav::cli
