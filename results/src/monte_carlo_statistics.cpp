#include "sumonav/results/monte_carlo_statistics.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <map>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/csv.hpp"

namespace sumonav::results {

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string text(double v) { return format_number(v); }

// Acklam's rational approximation of the lower-tail normal quantile, p in (0, 0.5]; relative
// error below 1.15e-9 (refined afterwards).
double acklam_lower(double p) {
  static constexpr std::array<double, 6> a = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                                              1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr std::array<double, 5> b = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                              6.680131188771972e+01, -1.328068155288572e+01};
  static constexpr std::array<double, 6> c = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                              -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr std::array<double, 4> d = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                              3.754408661907416e+00};
  if (p < 0.02425) {
    const double q = std::sqrt(-2.0 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  const double q = p - 0.5;
  const double r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

// The continued fraction of the regularised incomplete beta function (modified Lentz), which
// converges quickly for x < (a + 1) / (a + b + 2), in O(sqrt(max(a, b))) terms at worst.
double beta_continued_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  constexpr double eps = 1e-16;
  constexpr int max_terms = 200000;
  const double qab = a + b;
  const double qap = a + 1.0;
  const double qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= max_terms; ++m) {
    const double md = static_cast<double>(m);
    const double m2 = 2.0 * md;
    double aa = md * (b - md) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + md) * (qab + md) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < eps) return h;
  }
  throw Error("incomplete beta function: the continued fraction did not converge for a = " + text(a) +
              ", b = " + text(b) + ", x = " + text(x));
}

// ln Gamma(a + 1/2) - ln Gamma(a). For large a the difference of two lgamma values of about
// a ln a would lose digits, so there the asymptotic series of the difference is summed instead
// (its first omitted term, 31 / (18432 a^9), is below 1e-18 for a >= 50).
double log_gamma_half_ratio(double a) {
  if (a < 50.0) return std::lgamma(a + 0.5) - std::lgamma(a);
  const double x = 1.0 / a;
  const double x2 = x * x;
  return 0.5 * std::log(a) + x * (-1.0 / 8.0 + x2 * (1.0 / 192.0 + x2 * (-1.0 / 640.0 + x2 * (17.0 / 14336.0))));
}

// I_x(a, b) from x, y = 1 - x (given separately so that neither loses digits to cancellation),
// their logarithms and ln B(a, b).
double incomplete_beta(double a, double b, double x, double y, double log_x, double log_y, double log_beta) {
  if (x <= 0.0) return 0.0;
  if (y <= 0.0) return 1.0;
  const double front = std::exp(a * log_x + b * log_y - log_beta);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, y) / b;
}

// P(T > t) for t >= 0: I_x(dof/2, 1/2) / 2 with x = dof / (dof + t^2).
double t_upper_tail(double t, double dof) {
  if (std::isinf(t)) return 0.0;
  const double r = t * t / dof;
  const double x = 1.0 / (1.0 + r);
  const double y = r / (1.0 + r);
  const double log_x = -std::log1p(r);
  const double log_y = std::log(r) - std::log1p(r);
  // ln B(dof/2, 1/2) = ln Gamma(1/2) - (ln Gamma(dof/2 + 1/2) - ln Gamma(dof/2)).
  const double log_beta = 0.5 * std::log(kPi) - log_gamma_half_ratio(0.5 * dof);
  return 0.5 * incomplete_beta(0.5 * dof, 0.5, x, y, log_x, log_y, log_beta);
}

double t_density(double t, double dof) {
  const double log_norm = log_gamma_half_ratio(0.5 * dof) - 0.5 * std::log(dof * kPi);
  return std::exp(log_norm - 0.5 * (dof + 1.0) * std::log1p(t * t / dof));
}

// Abramowitz & Stegun 26.7.5: t from the normal quantile z > 0, through the 1/dof^4 term.
double cornish_fisher(double z, double dof) {
  const double z2 = z * z;
  const double g1 = (z2 + 1.0) * z / 4.0;
  const double g2 = ((5.0 * z2 + 16.0) * z2 + 3.0) * z / 96.0;
  const double g3 = (((3.0 * z2 + 19.0) * z2 + 17.0) * z2 - 15.0) * z / 384.0;
  const double g4 = ((((79.0 * z2 + 776.0) * z2 + 1482.0) * z2 - 1920.0) * z2 - 945.0) * z / 92160.0;
  return z + (g1 + (g2 + (g3 + g4 / dof) / dof) / dof) / dof;
}

// The t > 0 with P(T > t) = q, q in (0, 0.5): Newton steps on the convex, decreasing tail,
// bisecting whenever a step leaves the bracket that the tail's sign has established.
double t_upper_quantile(double q, double dof) {
  double lo = 0.0;
  double hi = kInf;
  double t = std::max(cornish_fisher(-normal_quantile(q), dof), 1e-3);
  if (!std::isfinite(t)) t = 1.0;
  for (int iteration = 0; iteration < 400; ++iteration) {
    const double g = t_upper_tail(t, dof) - q;
    if (g == 0.0) return t;
    if (g > 0.0) {
      lo = t;
    } else {
      hi = t;
    }
    double next = t + g / t_density(t, dof);
    if (!(next > lo && next < hi)) next = std::isinf(hi) ? 2.0 * std::max(t, 1.0) : 0.5 * (lo + hi);
    if (std::fabs(next - t) <= 1e-14 * t) return next;
    t = next;
  }
  throw Error("student_t_quantile: no convergence for tail " + text(q) + ", dof " + text(dof));
}

void check_finite(const std::vector<double>& values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw DataError(std::string(what) + " value " + std::to_string(i), "not finite: " + text(values[i]));
    }
  }
}

double t975(int n) { return student_t_quantile(0.975, static_cast<double>(n - 1)); }

}  // namespace

double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw DataError("normal_quantile", "p = " + text(p) + " is not in (0, 1)");
  // The lower tail keeps its relative precision; 1 - p is exact for p >= 0.5 (Sterbenz).
  if (p > 0.5) return -normal_quantile(1.0 - p);
  double x = acklam_lower(p);
  // Halley steps on P(Z <= x) - p until the correction is negligible (one or two in practice).
  for (int step = 0; step < 8; ++step) {
    const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
    const double u = e * std::sqrt(2.0 * kPi) * std::exp(0.5 * x * x);
    const double dx = u / (1.0 + 0.5 * x * u);
    x -= dx;
    if (!(std::fabs(dx) > 1e-15 * std::fabs(x))) break;
  }
  return x;
}

double student_t_cdf(double t, double dof) {
  if (!(dof > 0.0)) throw DataError("student_t_cdf", "dof = " + text(dof) + " is not positive");
  if (std::isnan(t)) throw DataError("student_t_cdf", "t is NaN");
  if (std::isinf(dof)) return 0.5 * std::erfc(-t / std::sqrt(2.0));
  const double upper = t_upper_tail(std::fabs(t), dof);
  return t >= 0.0 ? 1.0 - upper : upper;
}

double student_t_quantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0)) throw DataError("student_t_quantile", "p = " + text(p) + " is not in (0, 1)");
  if (!(dof > 0.0)) throw DataError("student_t_quantile", "dof = " + text(dof) + " is not positive");
  if (p == 0.5) return 0.0;
  if (std::isinf(dof)) return normal_quantile(p);
  const double q = p < 0.5 ? p : 1.0 - p;  // upper-tail probability of |t|
  const double sign = p < 0.5 ? -1.0 : 1.0;
  double t = 0.0;
  if (dof == 1.0) {
    t = 1.0 / std::tan(kPi * q);  // Cauchy
  } else if (dof == 2.0) {
    t = (1.0 - 2.0 * q) / std::sqrt(2.0 * q * (1.0 - q));
  } else if (dof > 1e4) {
    t = cornish_fisher(-normal_quantile(q), dof);
  } else {
    t = t_upper_quantile(q, dof);
  }
  return sign * t;
}

double quantile_type7(const std::vector<double>& sorted, double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw DataError("quantile_type7", "p = " + text(p) + " is not in [0, 1]");
  if (sorted.empty()) return std::nan("");
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const double lo = std::floor(h);
  const std::size_t i = static_cast<std::size_t>(lo);
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (h - lo) * (sorted[i + 1] - sorted[i]);
}

SampleStatistics sample_statistics(const std::vector<double>& values) {
  check_finite(values, "sample");
  SampleStatistics s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  s.median = quantile_type7(sorted, 0.5);
  s.p95 = quantile_type7(sorted, 0.95);
  if (s.n < 2) return s;
  // Two passes: the deviations from the mean, not sum(x^2) - n mean^2, which cancels.
  double ss = 0.0;
  for (const double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  const double half = t975(s.n) * s.sd / std::sqrt(static_cast<double>(s.n));
  s.ci95_lo = s.mean - half;
  s.ci95_hi = s.mean + half;
  return s;
}

PairedImprovement paired_improvement(const std::vector<double>& kf_m, const std::vector<double>& other_m) {
  if (kf_m.size() != other_m.size()) {
    throw DataError("paired_improvement", std::to_string(kf_m.size()) + " baseline values but " +
                                              std::to_string(other_m.size()) + " values of the compared method");
  }
  check_finite(kf_m, "baseline");
  check_finite(other_m, "compared method");
  PairedImprovement out;
  out.n = static_cast<int>(kf_m.size());
  if (out.n == 0) return out;
  const double n = static_cast<double>(out.n);
  double sum_kf = 0.0;
  double sum_pci = 0.0;
  for (std::size_t i = 0; i < kf_m.size(); ++i) {
    sum_kf += kf_m[i];
    sum_pci += other_m[i];
  }
  const double mean_kf = sum_kf / n;
  const double mean_pci = sum_pci / n;
  out.value_pct = improvement_pct(mean_kf, mean_pci);
  if (!std::isfinite(out.value_pct) || out.n < 2) return out;
  double sxx = 0.0;
  double syy = 0.0;
  double sxy = 0.0;
  for (std::size_t i = 0; i < kf_m.size(); ++i) {
    const double dx = kf_m[i] - mean_kf;
    const double dy = other_m[i] - mean_pci;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  // Sample (co)variances of the means: divisor (n - 1) n.
  const double vxx = sxx / ((n - 1.0) * n);
  const double vyy = syy / ((n - 1.0) * n);
  const double vxy = sxy / ((n - 1.0) * n);
  const double ratio = mean_pci / mean_kf;
  // Delta method: var(R) ~ (vyy - 2 R vxy + R^2 vxx) / mean_kf^2.
  out.se_pct = 100.0 * std::sqrt(std::max(vyy - 2.0 * ratio * vxy + ratio * ratio * vxx, 0.0)) / mean_kf;
  // Fieller: the r with (mean_pci - r mean_kf)^2 <= t^2 (vyy - 2 r vxy + r^2 vxx), a quadratic
  // a r^2 - 2 b r + c <= 0 that brackets R when the KF mean differs from 0 significantly (a > 0);
  // otherwise the set is unbounded and no interval is given.
  const double t = t975(out.n);
  const double t2 = t * t;
  const double a = mean_kf * mean_kf - t2 * vxx;
  const double b = mean_kf * mean_pci - t2 * vxy;
  const double c = mean_pci * mean_pci - t2 * vyy;
  if (!(a > 0.0)) return out;
  const double root = std::sqrt(std::max(b * b - a * c, 0.0));
  const double r_lo = (b - root) / a;
  const double r_hi = (b + root) / a;
  out.ci95_lo = 100.0 * (1.0 - r_hi);
  out.ci95_hi = 100.0 * (1.0 - r_lo);
  return out;
}

const MethodStatistics* MonteCarloGroup::method(std::string_view id) const noexcept {
  for (const MethodStatistics& m : methods) {
    if (m.method == id) return &m;
  }
  return nullptr;
}

MonteCarloGroup monte_carlo_group(const std::vector<const OutageResult*>& outages,
                                  const std::vector<std::string>& methods) {
  MonteCarloGroup g;
  g.outages = static_cast<int>(outages.size());
  std::vector<std::vector<double>> rms(methods.size());
  for (const OutageResult* o : outages) {
    const std::vector<const MethodOutageMetrics*> scored = scored_metrics(*o, methods);
    if (scored.empty()) continue;
    ++g.outages_scored;
    for (std::size_t k = 0; k < methods.size(); ++k) rms[k].push_back(scored[k]->rms_2d_m);
  }
  const auto baseline = std::find(methods.begin(), methods.end(), kBaselineMethod);
  for (std::size_t k = 0; k < methods.size(); ++k) {
    MethodStatistics m;
    m.method = methods[k];
    m.rms_2d_m = sample_statistics(rms[k]);
    if (baseline != methods.end() && methods[k] != kBaselineMethod) {
      m.improvement = paired_improvement(rms[static_cast<std::size_t>(baseline - methods.begin())], rms[k]);
    }
    g.methods.push_back(std::move(m));
  }
  return g;
}

MonteCarloStatistics monte_carlo_statistics(const SchemeStatistics& stats, const std::vector<std::string>& methods,
                                            int runs) {
  MonteCarloStatistics s;
  s.scheme = stats.scheme;
  s.runs = runs;
  s.all = monte_carlo_group(stats.outages, methods);
  // Ordered maps fix the group order; members keep RunResults order.
  std::map<double, std::vector<const OutageResult*>> by_duration;
  std::map<int, std::vector<const OutageResult*>, std::greater<>> by_sats;
  std::map<int, std::vector<const OutageResult*>> by_run;
  for (const OutageResult* o : stats.outages) {
    by_duration[o->duration_s].push_back(o);
    by_sats[o->visible_sats].push_back(o);
    by_run[o->run].push_back(o);
  }
  for (const auto& [duration, members] : by_duration) {
    s.by_duration_s.push_back({duration, monte_carlo_group(members, methods)});
  }
  for (const auto& [sats, members] : by_sats) s.by_visible_sats.push_back({sats, monte_carlo_group(members, methods)});
  for (const auto& [r, members] : by_run) s.by_run.push_back({r, average_outages(members, methods)});
  return s;
}

void check_run_numbers(const RunResults& run) {
  if (run.runs < 1) throw DataError("RunResults.runs", std::to_string(run.runs) + " is not a positive run count");
  const auto check_run = [&](int r, const std::string& what) {
    if (r < 0 || r >= run.runs) {
      throw DataError(what, "run " + std::to_string(r) + " is outside [0, " + std::to_string(run.runs) +
                                ") (RunResults.runs = " + std::to_string(run.runs) + ")");
    }
  };
  for (const VehicleResult& v : run.vehicles) check_run(v.run, "vehicle '" + v.vehicle + "'");
  for (const OutageResult& o : run.outages) {
    check_run(o.run, "outage " + std::to_string(o.id) + " of vehicle '" + o.vehicle + "' (scheme '" + o.scheme + "')");
  }
  for (const FailedUnit& f : run.failed_units) check_run(f.run, "failed unit of vehicle '" + f.vehicle + "'");
}

std::vector<MonteCarloStatistics> monte_carlo_statistics(const RunResults& run) {
  const std::vector<std::string> methods = methods_run(run);
  const std::vector<SchemeStatistics> schemes = scheme_statistics(run);
  check_run_numbers(run);
  std::vector<MonteCarloStatistics> out;
  out.reserve(schemes.size());
  for (const SchemeStatistics& s : schemes) out.push_back(monte_carlo_statistics(s, methods, run.runs));
  return out;
}

DriftProfile drift_profile(const std::vector<const OutageResult*>& outages, const std::string& id,
                           const std::vector<std::string>& methods) {
  DriftProfile d;
  const auto which = static_cast<std::size_t>(std::find(methods.begin(), methods.end(), id) - methods.begin());
  if (which == methods.size()) return d;
  std::vector<const std::vector<double>*> series;
  std::size_t slots = 0;
  for (const OutageResult* o : outages) {
    const std::vector<const MethodOutageMetrics*> scored = scored_metrics(*o, methods);
    if (scored.empty()) continue;
    const MethodOutageMetrics* mm = scored[which];
    series.push_back(&mm->error_1hz_m);
    slots = std::max(slots, mm->error_1hz_m.size());
  }
  d.count.assign(slots, 0);
  d.mean_m.assign(slots, std::nan(""));
  d.p95_m.assign(slots, std::nan(""));
  std::vector<double> values;
  for (std::size_t k = 0; k < slots; ++k) {
    values.clear();
    for (const std::vector<double>* s : series) {
      if (k < s->size() && std::isfinite((*s)[k])) values.push_back((*s)[k]);
    }
    if (values.empty()) continue;
    double sum = 0.0;
    for (const double v : values) sum += v;
    d.count[k] = static_cast<int>(values.size());
    d.mean_m[k] = sum / static_cast<double>(values.size());
    std::sort(values.begin(), values.end());
    d.p95_m[k] = quantile_type7(values, 0.95);
  }
  return d;
}

}  // namespace sumonav::results
