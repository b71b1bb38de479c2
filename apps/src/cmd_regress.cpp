// sumonav regress: runs a scenario (sumonav run, into a temporary folder unless --out is
// given), reads its per-outage metrics from results.sqlite and compares them with a baseline
// file under a tolerance; prints the values outside it (every value with --verbose) and a
// one-line summary. Exit 0 within tolerance, 1 outside it or with missing or extra metrics, 2
// for bad input (no baseline, an unreadable one, bad options). --update rewrites the baseline
// from the run instead (docs/regress.md).

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "sumonav/core/pending_outputs.hpp"
#include "sumonav/study/work_folder.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/version.hpp"
#include "sumonav/results/regression.hpp"
#include "sumonav/scenarios/scenario.hpp"

namespace sumonav::cli {
namespace {

// A folder under the system's temporary directory, removed with everything in it on scope exit.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "sumonav-regress-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw Error("cannot create a temporary folder from '" + pattern + "': " + std::strerror(errno));
    }
    path_ = pattern;
    pending_outputs::add(path_);  // an interrupt removes it too
  }
  ~TemporaryFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
    pending_outputs::remove(path_);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

// Sends the process's standard output to /dev/null while it lives (the run's own tables and
// its "N vehicles in <folder>" line); standard error is untouched.
class SilencedStdout {
 public:
  SilencedStdout() {
    std::cout.flush();
    std::fflush(stdout);
    saved_ = ::dup(STDOUT_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDOUT_FILENO);
    if (null >= 0) ::close(null);
  }
  ~SilencedStdout() {
    std::cout.flush();
    std::fflush(stdout);
    if (saved_ >= 0) {
      ::dup2(saved_, STDOUT_FILENO);
      ::close(saved_);
    }
  }
  SilencedStdout(const SilencedStdout&) = delete;
  SilencedStdout& operator=(const SilencedStdout&) = delete;

 private:
  int saved_ = -1;
};

// A value as printed: "-" on the side that lacks the key, "present" on the other side of a
// whole missing or extra key, "null" for no value.
std::string value_text(const results::ComparisonRow& r, bool baseline_side) {
  using Status = results::ComparisonRow::Status;
  if (r.status == (baseline_side ? Status::extra : Status::missing)) return "-";
  if (r.status == Status::missing || r.status == Status::extra) return "present";
  const double v = baseline_side ? r.baseline : r.current;
  if (std::isnan(v)) return "null";
  char t[40];
  std::snprintf(t, sizeof t, "%.10g", v);
  return t;
}

std::string diff_text(double v) {
  if (std::isnan(v)) return "-";
  char t[40];
  std::snprintf(t, sizeof t, "%.3g", v);
  return t;
}

const char* status_text(results::ComparisonRow::Status s) {
  switch (s) {
    case results::ComparisonRow::Status::ok:
      return "ok";
    case results::ComparisonRow::Status::differs:
      return "DIFFERS";
    case results::ComparisonRow::Status::missing:
      return "MISSING";
    case results::ComparisonRow::Status::extra:
      return "EXTRA";
  }
  return "?";
}

void print_table(const results::Comparison& c, bool all) {
  std::vector<std::vector<std::string>> cells = {
      {"key", "metric", "baseline", "current", "abs diff", "rel diff", "status"}};
  for (const results::ComparisonRow& r : c.rows) {
    if (r.ok() && !all) continue;
    cells.push_back({r.key, r.metric, value_text(r, true), value_text(r, false), diff_text(r.abs_diff),
                     diff_text(r.rel_diff), status_text(r.status)});
  }
  std::vector<std::size_t> width(cells.front().size(), 0);
  for (const auto& row : cells) {
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  for (const auto& row : cells) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      // Text columns left-aligned, numbers right-aligned.
      const bool left = i < 2 || i + 1 == row.size();
      const std::string pad(width[i] - row[i].size(), ' ');
      line += (i == 0 ? "" : "  ") + (left ? row[i] + (i + 1 == row.size() ? "" : pad) : pad + row[i]);
    }
    std::cout << line << "\n";
  }
}

// What the command line asks for.
struct RegressOptions {
  std::string input;
  std::string baseline_path;
  results::Tolerance tolerance;
  bool update = false;
  bool verbose = false;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> out;
  // --seed, --threads and --runs as given, for `sumonav run` to check and use.
  std::vector<std::string> run_args;
};

void add_regress_options(cxxopts::Options& o) {
  // clang-format off
  o.add_options()
    ("input", "scenario (.yaml)", cxxopts::value<std::string>())
    ("baseline", "baseline file (.json, docs/regress.md)", cxxopts::value<std::string>())
    ("rtol", "relative tolerance (of |baseline|)", cxxopts::value<std::string>()->default_value("1e-6"))
    ("atol", "absolute tolerance [m for errors, % for improvements]", cxxopts::value<std::string>()->default_value("1e-6"))
    ("update", "write the run's metrics to the baseline file (atomically) instead of comparing; exit 0")
    ("out", "keep the run in this folder (must not exist, or be empty); default: a temporary folder, removed "
     "afterwards", cxxopts::value<std::string>())
    ("seed", "passed to sumonav run (the baseline records the seed; it must match)", cxxopts::value<std::string>())
    ("threads", "passed to sumonav run", cxxopts::value<std::string>())
    ("runs", "passed to sumonav run", cxxopts::value<std::string>())
    ("verbose", "print every compared value, and the run's own output")
    ("h,help", "show this help");
  // clang-format on
  o.parse_positional({"input"});
  o.positional_help("SCENARIO --baseline FILE.json");
}

RegressOptions regress_options(const cxxopts::ParseResult& a, const std::string& cmd) {
  RegressOptions r;
  r.input = required_argument(a, "input", "SCENARIO", cmd);
  r.baseline_path = required(a, "baseline", cmd);
  r.tolerance.rtol = double_in_range(a, "rtol", 0.0, 1e9);
  r.tolerance.atol = double_in_range(a, "atol", 0.0, 1e9);
  r.update = a.count("update") > 0;
  r.verbose = a.count("verbose") > 0;
  if (a.count("seed")) r.seed = static_cast<std::uint64_t>(int_in_range(a, "seed", 0, INT64_MAX));
  if (a.count("out")) r.out = a["out"].as<std::string>();
  for (const char* pass : {"seed", "threads", "runs"}) {
    if (a.count(pass)) {
      r.run_args.push_back(std::string("--") + pass);
      r.run_args.push_back(a[pass].as<std::string>());
    }
  }
  return r;
}

// The baseline (empty with --update) and the scenario, checked against each other.
struct RegressInputs {
  results::Baseline baseline;
  scenarios::Scenario s;
  std::uint64_t run_seed = 0;
};

// Everything that can be checked before the run is: a bad baseline never costs a run.
RegressInputs read_inputs(const RegressOptions& r) {
  RegressInputs in;
  if (r.update) {
    check_writable_target(r.baseline_path, "--baseline");
  } else {
    in.baseline = results::read_baseline(r.baseline_path);
  }
  in.s = scenarios::load_scenario(r.input);
  print_warnings(in.s.gnss.constellation.skipped);
  if (!in.s.outputs.sqlite) {
    throw ConfigError(r.input, "outputs.sqlite is false, but regress reads the run's results.sqlite");
  }
  in.run_seed = r.seed ? *r.seed : in.s.seed;
  if (!r.update) {
    if (in.baseline.scenario != in.s.name) {
      throw ConfigError(r.baseline_path, "a baseline of scenario '" + in.baseline.scenario + "', not of '" + in.s.name +
                                             "' (" + r.input + ")");
    }
    if (in.baseline.seed != in.run_seed) {
      throw ConfigError(r.baseline_path, "made with seed " + std::to_string(in.baseline.seed) +
                                             ", but this run uses seed " + std::to_string(in.run_seed) +
                                             " (pass --seed " + std::to_string(in.baseline.seed) + ", or --update)");
    }
  }
  if (r.out) check_writable_folder(*r.out, "--out");
  return in;
}

// `sumonav run` into `out`; its exit code.
int run_scenario(const RegressOptions& r, const std::string& out) {
  std::vector<std::string> run_args = {"sumonav run", r.input, "--out", out, "--quiet"};
  run_args.insert(run_args.end(), r.run_args.begin(), r.run_args.end());
  std::optional<SilencedStdout> silence;
  if (!r.verbose) silence.emplace();
  const int code = run_run(run_args, false);
  if (code == 0 || code == 2) return code;
  if (!r.out) {
    std::cerr << "the run in the temporary folder " << out << " is removed: nothing to resume; run the same command to "
              << "start again\n";
  } else if (std::filesystem::is_directory(study::partial_folder(out))) {
    std::cerr << "to resume, run the same sumonav regress command again (same --out)\n";
  }
  return code;
}

// The run's metrics in the baseline's form.
results::Baseline run_metrics(const RegressInputs& in, const std::string& out) {
  const std::string sqlite = (std::filesystem::path(out) / "results.sqlite").string();
  try {
    return results::make_baseline(in.s.name, in.run_seed, kProgramVersion, results::read_outage_metrics(sqlite));
  } catch (const DataError& e) {
    // The run's own output is unusable: a runtime failure (exit 1), not bad input.
    throw Error(std::string("the run's results: ") + e.what());
  }
}

void write_baseline(const RegressOptions& r, const RegressInputs& in, const results::Baseline& current) {
  write_file_atomically(r.baseline_path, results::baseline_json(current));
  std::cout << "wrote " << r.baseline_path << ": " << current.metrics.size() << " metrics and "
            << current.averages.size() << " scheme averages of scenario " << in.s.name << " (seed " << in.run_seed
            << ")\n";
}

// The table (when asked for or failed) and the summary line; the exit code.
int report_comparison(const RegressOptions& r, const RegressInputs& in, const results::Baseline& current) {
  const results::Comparison c = results::compare_baselines(in.baseline, current, r.tolerance);
  if (r.verbose || !c.passed()) print_table(c, r.verbose);
  char tol[80];
  std::snprintf(tol, sizeof tol, "rtol %g, atol %g", r.tolerance.rtol, r.tolerance.atol);
  if (c.passed()) {
    std::cout << in.s.name << ": " << c.compared << " values within tolerance (" << tol << ") of " << r.baseline_path
              << ": ok\n";
    return 0;
  }
  std::cout << in.s.name << ": " << c.differing << " of " << c.compared << " values outside tolerance (" << tol << "), "
            << c.missing << " missing and " << c.extra << " extra keys against " << r.baseline_path << ": FAILED\n";
  return 1;
}

}  // namespace

int run_regress(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav regress",
                     "Run a scenario and compare its per-outage metrics (RMS, max and end 2D error, samples; "
                     "per-scheme averages) with a baseline file. A value passes when |current - baseline| <= "
                     "atol + rtol |baseline|; samples and outage counts must be equal; null equals only null. "
                     "Exit 0 within tolerance, 1 outside it or with missing or extra metrics, 2 bad input.");
  add_regress_options(o);
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string cmd = "sumonav regress";
  const RegressOptions r = regress_options(a, cmd);
  const RegressInputs in = read_inputs(r);

  std::optional<TemporaryFolder> temporary;
  std::string out;
  if (r.out) {
    out = *r.out;
  } else {
    temporary.emplace();
    out = (std::filesystem::path(temporary->path()) / "run").string();
  }
  if (const int code = run_scenario(r, out); code != 0) return code;
  const results::Baseline current = run_metrics(in, out);
  if (r.update) {
    write_baseline(r, in, current);
    return 0;
  }
  return report_comparison(r, in, current);
}

}  // namespace sumonav::cli
