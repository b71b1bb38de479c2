#pragma once
// Regression baselines of a scenario's per-outage metrics (docs/regress.md): the metrics read
// from a run's results.sqlite, a baseline JSON file holding them, and their comparison value
// by value under a tolerance. Errors in metres, improvements in percent.
//
// Baseline file (UTF-8 JSON, numbers written as the shortest text that reads back exactly,
// NaN written as null):
//
//   {"format": "sumonav-baseline", "version": 2,
//    "scenario": "ci-regress", "seed": 42, "created_by": "sumonav 0.1.0",
//    "metrics": [{"run": 0, "scheme": "lc2d", "vehicle": "probe", "outage": 1, "visible_sats": 3,
//                 "method": "kf", "rms_2d_m": 1.5, "max_2d_m": 2.5, "end_2d_m": 2.0,
//                 "samples": 300}, ...],
//    "averages": [{"scheme": "lc2d", "outages": 4, "outages_scored": 2,
//                  "rms_2d_m": {"kf": 1.5, "kf-pci": 1.2}, "improvement_pct": {"kf-pci": 20.0}},
//                 ...]}
//
// `metrics` is sorted by (run, scheme, vehicle, outage, visible_sats, method), ascending, text
// compared byte by byte; `averages` by scheme, each keyed by method id: `rms_2d_m` one per
// method of the scheme's metrics, `improvement_pct` one per such method but kBaselineMethod.
// A metric's key is those six fields; no key may appear twice. Version 1 (before method ids:
// "kf_pci", "kf_rms_2d_m", ...) is refused with a message saying to regenerate the file.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sumonav/results/outage_statistics.hpp"

namespace sumonav::results {

/// What identifies one method's errors over one outage: a row of the outage_metrics view.
struct MetricKey {
  int run = 0;         ///< Monte Carlo run (0 for a single run)
  std::string scheme;  ///< "lc2d" or "tc3d"
  std::string vehicle;
  int outage = 0;  ///< 1-based id in the vehicle's outage list
  int visible_sats = 0;
  std::string method;  ///< the method's id ("kf", "kf-pci", ...)
};

/// The compared values of one key. NaN stands for "no value" (SQL NULL, JSON null).
struct OutageMetric {
  MetricKey key;
  double rms_2d_m = std::nan("");
  double max_2d_m = std::nan("");
  double end_2d_m = std::nan("");
  long long samples = 0;  ///< output instants inside the outage (compared exactly)
};

/// A scheme's averages over its outages, as summary.json computes them (outage_statistics.hpp:
/// an outage counts when every method present for the scheme has statistics for it).
struct SchemeAverages {
  std::string scheme;
  long long outages = 0;         ///< (run, vehicle, outage, visible_sats) groups (exact)
  long long outages_scored = 0;  ///< of which scored (exact)
  /// One per method of the scheme's metrics, by id (byte order): its mean RMS 2D error [m]
  /// (NaN when nothing was scored) and, but for kBaselineMethod, its improvement over the
  /// baseline [%] (NaN unless both means exist).
  std::vector<MethodAverage> methods;
};

/// The content of a baseline file.
struct Baseline {
  std::string scenario;                  ///< the scenario's name
  std::uint64_t seed = 0;                ///< the study seed the run used
  std::string created_by;                ///< the writing program and version, e.g. "sumonav 0.1.0"
  std::vector<OutageMetric> metrics;     ///< sorted (see the file comment)
  std::vector<SchemeAverages> averages;  ///< sorted by scheme
};

/// Every row of the outage_metrics view of a results.sqlite (results_store.hpp), opened read
/// only, in no particular order (make_baseline() sorts). Reads only the view's run, scheme,
/// vehicle, outage, visible_sats, method, rms_2d_m, max_2d_m, end_2d_m and samples columns.
/// Throws DataError naming `path` when the file is missing, is not an SQLite database, lacks
/// the view, or holds a value of the wrong type (SQLite's message included).
std::vector<OutageMetric> read_outage_metrics(const std::string& path);

/// The averages of each scheme present in `metrics`, sorted by scheme. Throws DataError naming
/// the key when a method is not a method id (is_method_id()).
std::vector<SchemeAverages> scheme_averages(const std::vector<OutageMetric>& metrics);

/// A baseline of `metrics`: sorted, with their averages. Throws DataError when a key appears
/// twice (naming it) or scheme_averages() does.
Baseline make_baseline(const std::string& scenario, std::uint64_t seed, const std::string& created_by,
                       std::vector<OutageMetric> metrics);

/// The baseline file's text (two-space indented JSON ending in a newline).
std::string baseline_json(const Baseline& baseline);

/// Parses a baseline file's text; `where` (the path) prefixes every message. Throws DataError
/// for text that is not JSON, a wrong "format" or an unsupported "version", a missing field or
/// one of the wrong type (naming metrics[i].field), a negative sample count, or a key listed
/// twice. Unknown fields are errors too, so that a misspelt field never goes unnoticed.
Baseline parse_baseline(const std::string& text, const std::string& where);

/// Reads and parses the baseline file at `path`. Throws DataError naming `path` when it does
/// not exist, cannot be read, or does not parse (see parse_baseline()).
Baseline read_baseline(const std::string& path);

/// How far a current value may stray from its baseline: it passes when
/// |current - baseline| <= atol + rtol * |baseline| (numpy.isclose). Both must be >= 0.
struct Tolerance {
  double rtol = 1e-6;  ///< relative, of the baseline's magnitude [-]
  double atol = 1e-6;  ///< absolute, in the value's unit (m for errors, % for improvements)
};

/// Whether `current` passes against `baseline`. NaN (no value) passes only against NaN; an
/// infinite value only against the same infinity.
bool within_tolerance(double baseline, double current, const Tolerance& tolerance) noexcept;

/// One compared value.
struct ComparisonRow {
  enum class Status {
    ok,       ///< within tolerance (or equal, for exact fields)
    differs,  ///< outside tolerance
    missing,  ///< the baseline has the key, the current run does not
    extra,    ///< the current run has a key the baseline lacks
  };
  /// "run/scheme/vehicle/o<outage>/<visible_sats>sat/method", e.g. "0/lc2d/probe/o1/3sat/kf",
  /// "<scheme>/average" for a scheme's outage counts, or "<scheme>/average/<method>" for one
  /// method's averages.
  std::string key;
  /// "rms_2d_m", "max_2d_m", "end_2d_m", "samples"; of "<scheme>/average" "outages" and
  /// "outages_scored"; of "<scheme>/average/<method>" "rms_2d_m" and (but for the baseline)
  /// "improvement_pct"; "*" for a whole missing or extra key.
  std::string metric;
  double baseline = std::nan("");  ///< NaN when absent or null
  double current = std::nan("");   ///< NaN when absent or null
  double abs_diff = std::nan("");  ///< |current - baseline|; NaN unless both are finite
  double rel_diff = std::nan("");  ///< abs_diff / |baseline|; NaN unless baseline is finite and non-zero
  Status status = Status::ok;
  bool ok() const noexcept { return status == Status::ok; }
};

/// Every value of two baselines compared.
struct Comparison {
  /// The metrics by baseline key order (a current-only key where it sorts), each key's
  /// values in the order rms_2d_m, max_2d_m, end_2d_m, samples; then the averages by scheme:
  /// its counts, then each method's (by id) rms_2d_m and improvement_pct.
  std::vector<ComparisonRow> rows;
  std::size_t compared = 0;   ///< values present on both sides
  std::size_t differing = 0;  ///< of which outside tolerance
  std::size_t missing = 0;    ///< keys only in the baseline (metric keys, scheme and method averages)
  std::size_t extra = 0;      ///< keys only in the current run
  /// True when every value is within tolerance and no key is missing or extra.
  bool passed() const noexcept { return differing == 0 && missing == 0 && extra == 0; }
};

/// Compares `current` against `baseline` (the scenario, seed and created_by fields are not
/// compared). Error metrics and averages use `tolerance`; samples, outages and
/// outages_scored must be equal. Throws ConfigError naming "rtol" or "atol" when a
/// tolerance is negative or not finite.
Comparison compare_baselines(const Baseline& baseline, const Baseline& current, const Tolerance& tolerance);

/// The text of a comparison key (ComparisonRow::key) for a metric key.
std::string key_text(const MetricKey& key);

}  // namespace sumonav::results
