#pragma once
// Fleet Monte Carlo statistics of the per-outage RMS 2D errors (metres) of every method run and
// of each method's improvement over kBaselineMethod (percent), shared by summary.json's
// `monte_carlo` objects and the report's Monte Carlo section; docs/monte-carlo.md defines every
// number.
//
// A sample is the set of scored outages (outage_statistics.hpp's rule: every method run has
// statistics for the outage) of a scheme, or of one of its duration or satellite-count groups,
// pooled over all runs and vehicles. Outages are treated as independent draws; outages of the
// same vehicle in the same run share its sensor errors, so the intervals are somewhat too
// narrow when that correlation matters (docs/monte-carlo.md). Sums run in RunResults::outages
// order, so identical inputs give bit-identical statistics.

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "sumonav/results/outage_statistics.hpp"
#include "sumonav/results/run_results.hpp"

namespace sumonav::results {

/// The standard normal quantile: the z with P(Z <= z) = p, p in (0, 1). Acklam's rational
/// approximation refined by Halley steps on std::erfc (about 1e-16 relative). Throws
/// DataError for p outside (0, 1).
double normal_quantile(double p);

/// P(T <= t) for Student's t with `dof` > 0 degrees of freedom (any real dof; +inf gives the
/// normal), from the regularised incomplete beta function by its continued fraction:
/// P(T > t) = I_x(dof/2, 1/2) / 2 with x = dof / (dof + t^2), t >= 0. Throws DataError for dof
/// not positive or t NaN.
double student_t_cdf(double t, double dof);

/// The t with P(T <= t) = p for Student's t with `dof` > 0 degrees of freedom: closed forms
/// for dof 1 and 2, otherwise safeguarded Newton iteration on the upper tail of
/// student_t_cdf(), and for dof above 1e4 (where the continued fraction starts to lose digits
/// and the expansion has become exact to rounding) the Cornish-Fisher expansion about
/// normal_quantile() through its 1/dof^4 term; +inf gives normal_quantile(). Against
/// 30-digit references (mpmath) the relative error is below 2e-14 for dof from 1 to 3e6 and
/// p from 1e-10 to 1 - 1e-8. Throws DataError for p outside (0, 1) or dof not positive.
double student_t_quantile(double p, double dof);

/// The p-quantile of ascending `sorted` values by linear interpolation between order statistics
/// (Hyndman & Fan type 7, R's and NumPy's default): h = (n - 1) p, x[floor h] +
/// (h - floor h) (x[floor h + 1] - x[floor h]), 0-based. NaN for no value. Throws DataError
/// for p outside [0, 1].
double quantile_type7(const std::vector<double>& sorted, double p);

/// Distribution of one method's per-outage values (RMS 2D errors, metres).
struct SampleStatistics {
  int n = 0;
  double mean = std::nan("");
  double median = std::nan("");  ///< quantile_type7(0.5)
  double p95 = std::nan("");     ///< quantile_type7(0.95)
  double sd = std::nan("");      ///< sample standard deviation (divisor n - 1); NaN for n < 2
  /// 95 % confidence interval of the mean: mean -+ t_{0.975, n-1} sd / sqrt(n); NaN for n < 2.
  double ci95_lo = std::nan("");
  double ci95_hi = std::nan("");
};

/// Statistics of `values`, summed in the order given (two passes: mean, then squared
/// deviations). Throws DataError for a value that is not finite.
SampleStatistics sample_statistics(const std::vector<double>& values);

/// The paired improvement of a method over the baseline (the KF) over the outages scored by
/// both.
struct PairedImprovement {
  int n = 0;                        ///< outage pairs
  double value_pct = std::nan("");  ///< 100 (mean_kf - mean_other) / mean_kf
  double se_pct = std::nan("");     ///< its delta-method standard error; NaN for n < 2
  /// The 95 % Fieller interval; NaN for n < 2 or when it is unbounded (the KF mean is not
  /// significantly above 0).
  double ci95_lo = std::nan("");
  double ci95_hi = std::nan("");
};

/// improvement_pct() of the two means, with R = mean_other / mean_kf = 1 - value / 100 and
/// the means' sample (co)variances v_xx, v_yy, v_xy (divisor (n - 1) n):
///  - se: the delta method, 100 sqrt(v_yy - 2 R v_xy + R^2 v_xx) / mean_kf;
///  - the interval: Fieller's, the ratios r with (mean_other - r mean_kf)^2 <=
///    t_{0.975,n-1}^2 (v_yy - 2 r v_xy + r^2 v_xx), mapped to 100 (1 - r). It is the exact
///    pivot of the same linearisation the delta method uses, asymmetric about the value as a
///    ratio's interval should be; its coverage is the nominal one for skewed per-outage errors
///    down to a handful of outages, where the symmetric delta interval falls short
///    (docs/monte-carlo.md, tests/results/monte_carlo_statistics_test.cpp).
/// Deterministic: no resampling. The value is NaN when mean_kf is not positive (as
/// improvement_pct()). Throws DataError for vectors of different lengths or values that are
/// not finite.
PairedImprovement paired_improvement(const std::vector<double>& kf_m, const std::vector<double>& other_m);

/// One method's statistics over a group's scored outages.
struct MethodStatistics {
  std::string method;         ///< its id
  SampleStatistics rms_2d_m;  ///< of the per-outage RMS 2D errors
  /// Over kBaselineMethod; n 0 and NaN for the baseline itself and when the baseline did not run.
  PairedImprovement improvement;
};

/// The statistics of one group of outages.
struct MonteCarloGroup {
  int outages = 0;                        ///< outages in the group
  int outages_scored = 0;                 ///< of which scored: the sample behind every number below
  std::vector<MethodStatistics> methods;  ///< one per method run, in RunResults::methods order

  /// The statistics of method `id`, or nullptr when it did not run.
  const MethodStatistics* method(std::string_view id) const noexcept;
};

/// The statistics of the scored outages among `outages`, taken in the order given.
MonteCarloGroup monte_carlo_group(const std::vector<const OutageResult*>& outages,
                                  const std::vector<std::string>& methods);

struct MonteCarloDurationGroup {
  double duration_s = 0.0;
  MonteCarloGroup stats;
};

struct MonteCarloSatsGroup {
  int visible_sats = 0;
  MonteCarloGroup stats;
};

/// One run's averages (GroupAverage over that run's outages of the scheme).
struct MonteCarloRun {
  int run = 0;
  GroupAverage average;
};

/// Everything for one scheme; groups are ordered like SchemeStatistics' (ascending duration,
/// descending satellite count), runs ascending, listing only runs with outages of the scheme.
struct MonteCarloStatistics {
  std::string scheme;
  int runs = 1;  ///< RunResults::runs
  MonteCarloGroup all;
  std::vector<MonteCarloDurationGroup> by_duration_s;
  std::vector<MonteCarloSatsGroup> by_visible_sats;
  std::vector<MonteCarloRun> by_run;
};

/// Throws DataError when RunResults::runs < 1 or a vehicle, outage or failed unit carries a run
/// outside [0, runs) (runs are numbered from 0).
void check_run_numbers(const RunResults& run);

/// One entry per scheme, in RunResults::schemes order. Throws DataError like
/// scheme_statistics() and check_run_numbers().
std::vector<MonteCarloStatistics> monte_carlo_statistics(const RunResults& run);

/// The same for one scheme whose SchemeStatistics are already at hand (no run checks).
MonteCarloStatistics monte_carlo_statistics(const SchemeStatistics& stats, const std::vector<std::string>& methods,
                                            int runs);

/// Error growth against time into the outage for one method: slot k is second k into the
/// outage (MethodOutageMetrics::error_1hz_m[k]), over the scored outages given that have a
/// finite value there. Slots run to the longest series; a slot without any value is NaN
/// with count 0.
struct DriftProfile {
  std::vector<int> count;      ///< outages with a value at slot k
  std::vector<double> mean_m;  ///< their mean [m] (summed in the order given)
  std::vector<double> p95_m;   ///< their quantile_type7(0.95) [m]
};

/// The drift profile of method `id` over the scored outages among `outages`. Empty when `id`
/// is not among `methods`.
DriftProfile drift_profile(const std::vector<const OutageResult*>& outages, const std::string& id,
                           const std::vector<std::string>& methods);

}  // namespace sumonav::results
