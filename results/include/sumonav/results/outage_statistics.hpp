#pragma once
// Averages of the per-outage errors, shared by summary.json, results.sqlite and the report so
// that every output shows the same numbers. Errors are in metres, durations in seconds,
// improvements in percent.
//
// An outage counts towards an average ("is scored") only when every method the run scored
// has statistics for it (at least one sample and a finite RMS): comparing KF with KF-PCI over
// different sets of outages would flatter whichever method missed the hard ones. Sums run in
// the order of RunResults::outages, so the same results always give bit-identical averages.

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "sumonav/results/run_results.hpp"

namespace sumonav::results {

/// The two methods a run can score, in the fixed order every writer uses.
enum class Method { kf, kf_pci };
inline constexpr std::array<Method, 2> kMethods = {Method::kf, Method::kf_pci};

/// The method's name in files and keys: "kf" or "kf_pci".
const char* method_key(Method m) noexcept;
/// The method's name for people: "KF" or "KF-PCI".
const char* method_label(Method m) noexcept;

/// Which methods a run scored.
struct MethodsRun {
  bool kf = false;
  bool kf_pci = false;
  bool has(Method m) const noexcept { return m == Method::kf ? kf : kf_pci; }
  bool both() const noexcept { return kf && kf_pci; }
};

/// The methods listed in RunResults::methods. Throws DataError for a name other than "kf" or
/// "kf_pci", or a name listed twice.
MethodsRun methods_run(const RunResults& run);

/// One outage's metrics for method `m`, or nullptr when the outage carries none.
const MethodOutageMetrics* metrics_of(const OutageResult& outage, Method m) noexcept;

/// True when `metrics` exists, has at least one sample and a finite RMS.
bool has_statistics(const MethodOutageMetrics* metrics) noexcept;

/// True when every method in `methods` has statistics for `outage` (and at least one ran).
bool is_scored(const OutageResult& outage, const MethodsRun& methods) noexcept;

/// 100 (kf - kf_pci) / kf [%]; NaN unless both are finite and kf > 0.
double improvement_pct(double kf_m, double kf_pci_m) noexcept;

/// Mean RMS 2D error of each method over the scored outages of a group.
struct GroupAverage {
  int outages = 0;         ///< outages in the group
  int outages_scored = 0;  ///< of which scored (the count behind both means)
  double kf_rms_2d_m = std::nan("");      ///< NaN when the KF did not run or nothing was scored
  double kf_pci_rms_2d_m = std::nan("");  ///< NaN when KF-PCI did not run or nothing was scored
  double improvement_pct = std::nan("");  ///< NaN unless both means exist (see improvement_pct())
};

/// Averages a group of outages, summing in the order given.
GroupAverage average_outages(const std::vector<const OutageResult*>& outages, const MethodsRun& methods);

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
  std::vector<const OutageResult*> outages;      ///< in RunResults::outages order
  GroupAverage average;                          ///< over all of the scheme's outages
  std::vector<VisibleSatsGroup> by_visible_sats;  ///< descending satellite count
  std::vector<DurationGroup> by_duration_s;       ///< ascending duration
};

/// One entry per scheme, in RunResults::schemes order (schemes without outages included).
/// Throws DataError when a scheme is listed twice, an outage names a scheme that is not
/// listed, or an outage carries metrics of a method the run does not list.
std::vector<SchemeStatistics> scheme_statistics(const RunResults& run);

}  // namespace sumonav::results
