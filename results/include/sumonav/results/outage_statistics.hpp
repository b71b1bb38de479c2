#pragma once
// Averages of the per-outage errors, shared by summary.json, results.sqlite and the report so
// that every output shows the same numbers. Errors are in metres, durations in seconds,
// improvements in percent.
//
// Methods are data: the ids of RunResults::methods ("kf", "kf-pci", "kf-oracle-azimuth", ...),
// lower-case words of letters and digits joined by '-', in the study's order, which every
// writer keeps. Each method other than kBaselineMethod is compared with it.
//
// An outage counts towards an average ("is scored") only when every method the run scored
// has statistics for it (at least one sample and a finite RMS): comparing methods over
// different sets of outages would flatter whichever method missed the hard ones. Sums run in
// the order of RunResults::outages, so the same results always give bit-identical averages.

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "sumonav/core/method_id.hpp"
#include "sumonav/results/run_results.hpp"

namespace sumonav::results {

/// The method id spelling and label (core/method_id.hpp), here too for the readers of results.
using sumonav::is_method_id;
using sumonav::method_label;

/// RunResults::methods, checked. Throws DataError naming the id when one is not a method id
/// (is_method_id()) or is listed twice, and when none is listed.
std::vector<std::string> methods_run(const RunResults& run);

/// The methods compared with kBaselineMethod: every one of `methods` but the baseline, in
/// order (whether or not the baseline ran).
std::vector<std::string> compared_methods(const std::vector<std::string>& methods);

/// True when `metrics` exists, has at least one sample and a finite RMS.
bool has_statistics(const MethodOutageMetrics* metrics) noexcept;

/// True when every method in `methods` has statistics for `outage` (and at least one ran).
bool is_scored(const OutageResult& outage, const std::vector<std::string>& methods) noexcept;

/// The metrics of each of `methods` for `outage`, in that order, when it is scored (so none is
/// null); empty when it is not.
std::vector<const MethodOutageMetrics*> scored_metrics(const OutageResult& outage,
                                                       const std::vector<std::string>& methods);

/// 100 (baseline - other) / baseline [%]; NaN unless both are finite and baseline > 0.
double improvement_pct(double baseline_m, double other_m) noexcept;

/// One method's mean RMS 2D error over the scored outages of a group.
struct MethodAverage {
  std::string method;              ///< its id
  double rms_2d_m = std::nan("");  ///< NaN when nothing was scored
  /// improvement_pct(the baseline's rms_2d_m, this rms_2d_m); NaN for the baseline itself
  /// and when the baseline did not run (see improvement_pct()).
  double improvement_pct = std::nan("");
};

/// The averages of a group of outages.
struct GroupAverage {
  int outages = 0;                     ///< outages in the group
  int outages_scored = 0;              ///< of which scored (the count behind every mean)
  std::vector<MethodAverage> methods;  ///< one per method run, in RunResults::methods order

  /// The average of method `id`, or nullptr when it did not run.
  const MethodAverage* method(std::string_view id) const noexcept;
};

/// Averages a group of outages, summing in the order given.
GroupAverage average_outages(const std::vector<const OutageResult*>& outages, const std::vector<std::string>& methods);

/// The outages that kept the same number of satellites (the rows of the paper's Table 3).
struct VisibleSatsGroup {
  int visible_sats = 0;
  std::vector<double> durations_s;  ///< the distinct outage durations in the group, ascending [s]
  GroupAverage average;
};

/// The outages of the same duration [s].
struct DurationGroup {
  double duration_s = 0.0;
  GroupAverage average;
};

/// Everything averaged for one scheme. The pointers point into the RunResults given to
/// scheme_statistics() and live as long as it does.
struct SchemeStatistics {
  std::string scheme;
  std::vector<const OutageResult*> outages;       ///< in RunResults::outages order
  GroupAverage average;                           ///< over all of the scheme's outages
  std::vector<VisibleSatsGroup> by_visible_sats;  ///< descending satellite count
  std::vector<DurationGroup> by_duration_s;       ///< ascending duration
};

/// One entry per scheme, in RunResults::schemes order (schemes without outages included).
/// Throws DataError as methods_run() does, and when a scheme is listed twice, an outage names
/// a scheme that is not listed, or an outage carries metrics of a method the run does not
/// list, of one method twice, or out of RunResults::methods order.
std::vector<SchemeStatistics> scheme_statistics(const RunResults& run);

}  // namespace sumonav::results
