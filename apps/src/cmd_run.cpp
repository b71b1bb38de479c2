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
#include <set>

#include "cli_study.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "mpi_study.hpp"
#include "source_options.hpp"
#include "summary_tables.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/scenarios/scenario.hpp"

namespace sumonav::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signals{0};

// A first Ctrl-C (or SIGTERM) asks the study to stop after the drives running
// now; a second one ends the process at once (the store keeps every unit
// committed before).
extern "C" void on_stop_signal(int) {
  if (g_signals.fetch_add(1) >= 1) ::_exit(130);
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
  }
  ~StopSignals() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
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

}  // namespace

int run_run(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav run",
                     "Run a scenario end to end: SUMO -> truth -> sensors -> KF and KF-PCI -> per-outage "
                     "errors; writes summary.json, outages.csv, results.sqlite, tracks.geojson and report.html. "
                     "With --runs, a Monte Carlo study; started again with the same --out, an interrupted "
                     "study resumes.");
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
  add_source_options(o);
  o.parse_positional({"input"});
  o.positional_help("SCENARIO");
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string cmd = "sumonav run";
  study::StudyOptions opt;
  opt.input = required(a, "input", cmd);
  opt.threads = static_cast<int>(int_in_range(a, "threads", 1, 256));
  if (a.count("vehicles")) opt.vehicles = parse_name_list(a["vehicles"].as<std::string>(), "vehicles", cmd);
  opt.source = source_choice(a, cmd);
  const bool quiet = a.count("quiet") > 0;
  if (a.count("shard")) std::tie(opt.shard_index, opt.shard_count) = parse_shard(a["shard"].as<std::string>(), cmd);
  const bool mpi = a.count("mpi") > 0;
  if (mpi && a.count("shard")) throw UsageError(cmd, "give --mpi or --shard, not both (the ranks are the shards)");
  if (mpi && !a.count("out")) throw UsageError(cmd, "--mpi needs --out (every rank must write to the same folder)");
  if (mpi && !mpi_available()) throw UsageError(cmd, "--mpi: this sumonav was built without MPI (see docs/cluster.md)");
  std::optional<std::uint64_t> seed;
  if (a.count("seed")) seed = static_cast<std::uint64_t>(int_in_range(a, "seed", 0, INT64_MAX));
  std::optional<int> runs;
  if (a.count("runs")) runs = static_cast<int>(int_in_range(a, "runs", 1, 1'000'000));
  std::optional<int> traffic_seeds;
  if (a.count("traffic-seeds")) traffic_seeds = static_cast<int>(int_in_range(a, "traffic-seeds", 1, 1'000'000));
  if (a.count("out")) check_writable_folder(a["out"].as<std::string>(), "--out");

  scenarios::Scenario s = scenarios::load_scenario(opt.input);
  if (seed) s.seed = *seed;
  if (runs) {
    s.monte_carlo.runs = *runs;
    if (!traffic_seeds) s.monte_carlo.traffic_seeds = std::min(s.monte_carlo.traffic_seeds, *runs);
  }
  if (traffic_seeds) s.monte_carlo.traffic_seeds = *traffic_seeds;
  if (s.monte_carlo.traffic_seeds > s.monte_carlo.runs) {
    throw UsageError(cmd, "--traffic-seeds (" + std::to_string(s.monte_carlo.traffic_seeds) +
                              ") cannot exceed the runs (" + std::to_string(s.monte_carlo.runs) + ")");
  }
  if (a.count("out")) {
    opt.out = a["out"].as<std::string>();
  } else {
    const std::filesystem::path parent =
        s.outputs.dir.empty() ? std::filesystem::path("results/runs") : std::filesystem::path(s.outputs.dir);
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) {
      throw ConfigError(s.outputs.dir.empty() ? std::string("results/runs") : s.source + ": outputs.dir",
                        "cannot create the run folder's parent '" + parent.string() + "': " + ec.message());
    }
    std::set<std::string> none;
    opt.out = (parent / unique_file_name(none, "", s.name + "-" + utc_timestamp(), "")).string();
    check_writable_folder(opt.out, "outputs.dir");
  }

  g_stop.store(false);
  g_signals.store(0);
  const StopSignals signals;
  if (mpi && s.outputs.nav_csv) {
    throw UsageError(cmd, "--mpi gathers results.sqlite only, not nav_*.csv: turn outputs.nav_csv off, or use "
                          "--shard I/N and sumonav merge, which copies them");
  }
  if (mpi && !s.outputs.sqlite) throw UsageError(cmd, "--mpi gathers the ranks' results.sqlite: outputs.sqlite must be on");
  if (mpi) return run_study_mpi(s, opt, quiet, g_stop);
  const study::StudyOutcome r = run_cli_study(s, opt, quiet, g_stop);
  if (r.interrupted) {
    std::string again = "sumonav run " + shell_quoted(opt.input) + " --out " + shell_quoted(opt.out);
    for (std::size_t i = 1; i < args.size(); ++i) {
      if (args[i] == "--out" || args[i] == opt.input || (i > 1 && args[i - 1] == "--out") ||
          args[i].rfind("--out=", 0) == 0) {
        continue;
      }
      again += " " + shell_quoted(args[i]);
    }
    std::cerr << "\ninterrupted: " << r.units_stored << " work units are stored in " << r.partial
              << "\nto resume, run the same command again with the same --out:\n  " << again << "\n";
    return 130;
  }
  const nlohmann::json& summary = r.summary;
  print_summary_tables(summary);
  if (r.units_resumed > 0) std::cout << "resumed: " << r.units_resumed << " work units came from the earlier session\n";
  std::cout << summary["vehicles"].size() << " drives in " << r.final_path << "\n";
  if (s.outputs.report)
    std::cout << "report: " << (std::filesystem::path(r.final_path) / "report.html").string() << "\n";
  return 0;
}

}  // namespace sumonav::cli
