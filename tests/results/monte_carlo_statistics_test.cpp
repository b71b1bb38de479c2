// Monte Carlo statistics: Student t quantiles against table values and closed forms, sample
// statistics and the paired improvement against hand arithmetic, the improvement interval's
// coverage over many synthetic studies with a known ratio, and the grouping of a synthetic
// multi-run study (synthetic_results.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/results/monte_carlo_statistics.hpp"
#include "synthetic_results.hpp"

namespace sumonav::results {
namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;

TEST(StudentT, QuantilesMatchTableValues) {
  struct Case {
    double p, dof, t;
  };
  // R's qt() to 10 significant digits.
  const Case cases[] = {
      {0.975, 1, 12.706204736}, {0.975, 2, 4.302652730},  {0.975, 3, 3.182446305},    {0.975, 4, 2.776445105},
      {0.975, 5, 2.570581836},  {0.975, 7, 2.364624252},  {0.975, 8, 2.306004135},    {0.975, 10, 2.228138852},
      {0.975, 20, 2.085963447}, {0.975, 30, 2.042272456}, {0.975, 1000, 1.962339081}, {0.95, 10, 1.812461123},
      {0.995, 10, 3.169272673},
  };
  for (const Case& c : cases) {
    EXPECT_NEAR(student_t_quantile(c.p, c.dof), c.t, 1e-9) << "p " << c.p << " dof " << c.dof;
    EXPECT_NEAR(student_t_quantile(1.0 - c.p, c.dof), -c.t, 1e-9) << "p " << 1.0 - c.p << " dof " << c.dof;
  }
  EXPECT_EQ(student_t_quantile(0.5, 7.0), 0.0);
}

TEST(StudentT, CdfMatchesClosedFormsForThreeAndFourDof) {
  for (double t = -30.0; t <= 30.0; t += 0.37) {
    // Abramowitz & Stegun 26.7.3 / 26.7.4.
    const double u = t / std::sqrt(3.0);
    const double f3 = 0.5 + (u / (1.0 + u * u) + std::atan(u)) / kPi;
    const double s = t * t / 4.0;
    const double f4 = 0.5 + 0.375 * t / std::sqrt(1.0 + s) * (1.0 - t * t / (12.0 * (1.0 + s)));
    EXPECT_NEAR(student_t_cdf(t, 3.0), f3, 1e-14) << t;
    EXPECT_NEAR(student_t_cdf(t, 4.0), f4, 1e-14) << t;
  }
  // Cauchy and dof 2 closed forms, reached by the general CDF.
  EXPECT_NEAR(student_t_cdf(2.5, 1.0), 0.5 + std::atan(2.5) / kPi, 1e-14);
  EXPECT_NEAR(student_t_cdf(2.5, 2.0), 0.5 + 2.5 / (2.0 * std::sqrt(2.0 + 6.25)), 1e-14);
}

TEST(StudentT, QuantileInvertsTheCdfForRealDofAndTails) {
  for (const double dof : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 6.3, 17.0, 99.0, 1234.5, 1e4, 1.0001e4, 1e5, 9.9e5}) {
    for (const double p : {1e-12, 1e-6, 0.001, 0.025, 0.2, 0.49, 0.51, 0.8, 0.975, 0.999999}) {
      const double t = student_t_quantile(p, dof);
      const double q = std::min(p, 1.0 - p);
      const double tail = p < 0.5 ? student_t_cdf(t, dof) : 1.0 - student_t_cdf(t, dof);
      EXPECT_NEAR(tail / q, 1.0, 1e-9) << "p " << p << " dof " << dof;
    }
  }
}

TEST(StudentT, LargeDofJoinsTheNormal) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.995), 2.575829303548901, 1e-14);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-13);
  EXPECT_NEAR(student_t_quantile(0.975, std::numeric_limits<double>::infinity()), 1.959963984540054, 1e-14);
  // Either side of the switch to the Cornish-Fisher expansion at dof 1e4, and far beyond
  // (mpmath, 30 digits).
  EXPECT_NEAR(student_t_quantile(0.975, 1e4), 1.9602012398906263, 4e-14);
  EXPECT_NEAR(student_t_quantile(0.975, 1e4 + 1.0), 1.9602012161646411, 4e-14);
  EXPECT_NEAR(student_t_quantile(0.975, 1e6), 1.959966356814107, 4e-14);
  EXPECT_NEAR(student_t_quantile(0.975, 3e7), 1.959964063615765, 4e-14);
}

TEST(StudentT, RejectsBadArguments) {
  for (const double p : {0.0, 1.0, -0.1, std::nan("")}) EXPECT_THROW(student_t_quantile(p, 3.0), DataError) << p;
  EXPECT_THROW(student_t_quantile(0.9, 0.0), DataError);
  EXPECT_THROW(student_t_quantile(0.9, std::nan("")), DataError);
  EXPECT_THROW(student_t_cdf(std::nan(""), 3.0), DataError);
  EXPECT_THROW(student_t_cdf(1.0, -1.0), DataError);
  EXPECT_THROW(normal_quantile(1.0), DataError);
}

TEST(Quantile, Type7InterpolatesBetweenOrderStatistics) {
  const std::vector<double> x = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile_type7(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_type7(x, 0.5), 2.5);    // h = 1.5
  EXPECT_DOUBLE_EQ(quantile_type7(x, 0.95), 3.85);  // h = 2.85
  EXPECT_DOUBLE_EQ(quantile_type7(x, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile_type7({7.0}, 0.95), 7.0);
  EXPECT_TRUE(std::isnan(quantile_type7({}, 0.5)));
  EXPECT_THROW(quantile_type7(x, 1.5), DataError);
}

TEST(SampleStatistics, HandComputedSmallSample) {
  // Mean 5, squared deviations 9+1+1+1+0+0+4+16 = 32, s = sqrt(32/7); sorted, the median is
  // (4+5)/2 and the 95th percentile h = 6.65: 7 + 0.65 (9 - 7) = 8.3.
  const SampleStatistics s = sample_statistics({9, 4, 2, 4, 5, 4, 7, 5});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.median, 4.5);
  EXPECT_DOUBLE_EQ(s.p95, 8.3);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(32.0 / 7.0));
  const double half = 2.364624252 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);  // t_{0.975,7} from the table
  EXPECT_NEAR(s.ci95_lo, 5.0 - half, 1e-8);
  EXPECT_NEAR(s.ci95_hi, 5.0 + half, 1e-8);
}

TEST(SampleStatistics, OneValueHasNoSpreadAndNoneHasNothing) {
  const SampleStatistics one = sample_statistics({3.5});
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.mean, 3.5);
  EXPECT_EQ(one.median, 3.5);
  EXPECT_EQ(one.p95, 3.5);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_TRUE(std::isnan(one.ci95_lo));
  EXPECT_TRUE(std::isnan(one.ci95_hi));
  const SampleStatistics none = sample_statistics({});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_TRUE(std::isnan(none.p95));
  EXPECT_THROW(sample_statistics({1.0, std::nan("")}), DataError);
  EXPECT_THROW(sample_statistics({1.0, std::numeric_limits<double>::infinity()}), DataError);
}

TEST(PairedImprovement, HandComputedDeltaErrorAndFiellerInterval) {
  // Means 11 and 5.5: 50 %. R = 0.5, d = pci - R kf = {0, 1, -1, 0}, sum d^2 = 2, so the delta
  // method gives se = 100 sqrt(2 / (3 * 4)) / 11.
  const PairedImprovement p = paired_improvement({10, 12, 14, 8}, {5, 7, 6, 4});
  EXPECT_EQ(p.n, 4);
  EXPECT_DOUBLE_EQ(p.value_pct, 50.0);
  const double se = 100.0 * std::sqrt(1.0 / 6.0) / 11.0;
  EXPECT_NEAR(p.se_pct, se, 1e-12);
  // Fieller with v_xx = 20/12, v_yy = 5/12, v_xy = 8/12 and t_{0.975,3} = 3.182446305: the
  // roots of (121 - t^2 v_xx) r^2 - 2 (60.5 - t^2 v_xy) r + (30.25 - t^2 v_yy) (mpmath).
  EXPECT_NEAR(p.ci95_lo, 35.54337051769432, 1e-9);
  EXPECT_NEAR(p.ci95_hi, 61.214230094263805, 1e-9);
  // At both ends the pivot equals t^2 times its variance.
  const double t2 = 3.182446305 * 3.182446305;
  for (const double end : {p.ci95_lo, p.ci95_hi}) {
    const double r = 1.0 - end / 100.0;
    const double lhs = (5.5 - 11.0 * r) * (5.5 - 11.0 * r);
    const double rhs = t2 * (5.0 / 12.0 - 2.0 * r * 8.0 / 12.0 + r * r * 20.0 / 12.0);
    EXPECT_NEAR(lhs, rhs, 1e-7) << end;
  }

  const PairedImprovement one = paired_improvement({10}, {4});
  EXPECT_DOUBLE_EQ(one.value_pct, 60.0);
  EXPECT_TRUE(std::isnan(one.se_pct));
  EXPECT_TRUE(std::isnan(one.ci95_lo));
  const PairedImprovement zero = paired_improvement({0, 0}, {1, 2});
  EXPECT_TRUE(std::isnan(zero.value_pct));
  EXPECT_TRUE(std::isnan(zero.ci95_hi));
  EXPECT_TRUE(std::isnan(paired_improvement({}, {}).value_pct));
  EXPECT_THROW(paired_improvement({1, 2}, {1}), DataError);
  EXPECT_THROW(paired_improvement({1, std::nan("")}, {1, 2}), DataError);
}

// Many studies whose true improvement is known: the 95 % interval must cover it in 95 % of
// them. KF errors are log-normal (skewed like per-outage RMS errors); KF-PCI is the KF error
// times an independent log-normal factor of mean `ratio`, so E[pci] / E[kf] = ratio.
double coverage(int studies, int n, double sigma_kf, double sigma_factor, double ratio, std::uint64_t seed) {
  const double truth = 100.0 * (1.0 - ratio);
  int covered = 0;
  std::vector<double> kf(static_cast<std::size_t>(n));
  std::vector<double> pci(static_cast<std::size_t>(n));
  for (int s = 0; s < studies; ++s) {
    RngStream rng = RngStream::derive(seed, static_cast<std::uint64_t>(s), 0, "coverage");
    for (int i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      kf[k] = std::exp(3.0 + sigma_kf * rng.normal());
      pci[k] = kf[k] * ratio * std::exp(sigma_factor * rng.normal() - 0.5 * sigma_factor * sigma_factor);
    }
    const PairedImprovement p = paired_improvement(kf, pci);
    // An unbounded interval (NaN ends) covers everything.
    if (!(p.ci95_lo > truth) && !(p.ci95_hi < truth)) ++covered;
  }
  return static_cast<double>(covered) / static_cast<double>(studies);
}

TEST(PairedImprovement, IntervalCoversTheTrueImprovement) {
  // 4000 studies each: the binomial standard deviation of a coverage of 95 % is 0.34 %, so
  // 1.5 points is 4.4 sigma. For comparison, on the first three designs the symmetric
  // delta-method interval covers 93.2, 93.5 and 93.4 % and a 2000-resample percentile
  // bootstrap 92.8 % (n = 40) and 89.6 % (n = 12).
  EXPECT_NEAR(coverage(4000, 40, 0.6, 0.4, 0.5, 7), 0.95, 0.015);
  EXPECT_NEAR(coverage(4000, 200, 0.8, 0.6, 0.3, 8), 0.95, 0.015);
  EXPECT_NEAR(coverage(4000, 12, 0.3, 0.2, 0.8, 9), 0.95, 0.015);
  EXPECT_NEAR(coverage(4000, 8, 0.5, 0.4, 0.5, 10), 0.95, 0.015);
  // Five very skewed outages: often unbounded, so conservative, never short.
  EXPECT_GE(coverage(4000, 5, 1.0, 0.8, 0.5, 11), 0.95 - 0.015);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// One method's statistics of a group; throws (a test failure) when the method has none.
const MethodStatistics& method_of(const MonteCarloGroup& g, const std::string& id) {
  const MethodStatistics* m = g.method(id);
  if (m == nullptr) throw std::logic_error("no statistics of " + id);
  return *m;
}
const SampleStatistics& rms(const MonteCarloGroup& g, const std::string& id) { return method_of(g, id).rms_2d_m; }
const PairedImprovement& improvement(const MonteCarloGroup& g, const std::string& id = "kf-pci") {
  return method_of(g, id).improvement;
}

TEST(MonteCarloStatistics, PoolsScoredOutagesOverRunsAndVehicles) {
  const RunResults r = test::synthetic_monte_carlo_results();
  const std::vector<MonteCarloStatistics> all = monte_carlo_statistics(r);
  ASSERT_EQ(all.size(), 2u);
  const MonteCarloStatistics& lc = all[0];
  EXPECT_EQ(lc.scheme, "lc2d");
  EXPECT_EQ(lc.runs, 3);
  EXPECT_EQ(lc.all.outages, 10);
  EXPECT_EQ(lc.all.outages_scored, 9);
  EXPECT_EQ(rms(lc.all, "kf").n, 9);
  EXPECT_DOUBLE_EQ(rms(lc.all, "kf").mean, 184.0 / 9.0);
  EXPECT_DOUBLE_EQ(rms(lc.all, "kf").median, 20.0);
  EXPECT_DOUBLE_EQ(rms(lc.all, "kf").p95, 36.0);
  EXPECT_DOUBLE_EQ(rms(lc.all, "kf").sd, std::sqrt(1006.0 / 9.0));
  EXPECT_DOUBLE_EQ(rms(lc.all, "kf-pci").mean, 92.0 / 9.0);
  EXPECT_DOUBLE_EQ(rms(lc.all, "kf-pci").median, 10.0);
  EXPECT_DOUBLE_EQ(rms(lc.all, "kf-pci").p95, 18.0);
  EXPECT_DOUBLE_EQ(rms(lc.all, "kf-pci").sd, std::sqrt(503.0 / 18.0));
  EXPECT_DOUBLE_EQ(improvement(lc.all).value_pct, 50.0);
  EXPECT_NEAR(improvement(lc.all).se_pct, 100.0 * std::sqrt(20.0 / 72.0) / (184.0 / 9.0), 1e-12);
  EXPECT_NEAR(improvement(lc.all).ci95_lo, 43.088117786361027, 1e-9);  // Fieller (mpmath)
  EXPECT_NEAR(improvement(lc.all).ci95_hi, 56.072442119988904, 1e-9);

  ASSERT_EQ(lc.by_duration_s.size(), 2u);
  EXPECT_EQ(lc.by_duration_s[0].duration_s, 60.0);
  EXPECT_EQ(lc.by_duration_s[0].stats.outages, 5);
  EXPECT_EQ(lc.by_duration_s[0].stats.outages_scored, 4);
  EXPECT_DOUBLE_EQ(rms(lc.by_duration_s[0].stats, "kf").mean, 11.0);
  EXPECT_DOUBLE_EQ(rms(lc.by_duration_s[0].stats, "kf").median, 11.0);
  EXPECT_DOUBLE_EQ(rms(lc.by_duration_s[0].stats, "kf").p95, 13.7);
  EXPECT_DOUBLE_EQ(rms(lc.by_duration_s[0].stats, "kf").sd, std::sqrt(20.0 / 3.0));
  EXPECT_DOUBLE_EQ(rms(lc.by_duration_s[0].stats, "kf-pci").mean, 5.5);
  const MonteCarloGroup& g120 = lc.by_duration_s[1].stats;
  EXPECT_EQ(lc.by_duration_s[1].duration_s, 120.0);
  EXPECT_EQ(g120.outages_scored, 5);
  EXPECT_DOUBLE_EQ(rms(g120, "kf").mean, 28.0);
  EXPECT_DOUBLE_EQ(rms(g120, "kf").median, 26.0);
  EXPECT_DOUBLE_EQ(rms(g120, "kf").p95, 38.0);
  EXPECT_DOUBLE_EQ(rms(g120, "kf").sd, std::sqrt(58.0));
  const double half = 2.776445105 * std::sqrt(58.0) / std::sqrt(5.0);  // t_{0.975,4}
  EXPECT_NEAR(rms(g120, "kf").ci95_lo, 28.0 - half, 1e-8);
  EXPECT_NEAR(rms(g120, "kf").ci95_hi, 28.0 + half, 1e-8);
  EXPECT_DOUBLE_EQ(rms(g120, "kf-pci").mean, 14.0);
  EXPECT_NEAR(improvement(g120).se_pct, 100.0 * std::sqrt(18.0 / 20.0) / 28.0, 1e-12);
  EXPECT_NEAR(improvement(g120).ci95_lo, 38.957135134971335, 1e-9);
  EXPECT_NEAR(improvement(g120).ci95_hi, 59.04517251069838, 1e-9);

  ASSERT_EQ(lc.by_visible_sats.size(), 1u);
  EXPECT_EQ(lc.by_visible_sats[0].visible_sats, 0);
  EXPECT_EQ(lc.by_visible_sats[0].stats.outages_scored, 9);

  ASSERT_EQ(lc.by_run.size(), 3u);
  EXPECT_EQ(lc.by_run[0].run, 0);
  EXPECT_DOUBLE_EQ(lc.by_run[0].average.method("kf")->rms_2d_m, 18.0);
  EXPECT_DOUBLE_EQ(lc.by_run[0].average.method("kf-pci")->rms_2d_m, 8.5);
  EXPECT_EQ(lc.by_run[1].average.outages_scored, 3);
  EXPECT_DOUBLE_EQ(lc.by_run[1].average.method("kf")->rms_2d_m, 64.0 / 3.0);
  EXPECT_DOUBLE_EQ(lc.by_run[2].average.method("kf-pci")->rms_2d_m, 12.0);

  const MonteCarloStatistics& tc = all[1];
  ASSERT_EQ(tc.by_visible_sats.size(), 2u);
  EXPECT_EQ(tc.by_visible_sats[0].visible_sats, 3);
  const PairedImprovement& three = improvement(tc.by_visible_sats[0].stats);
  EXPECT_DOUBLE_EQ(three.value_pct, 50.0);
  EXPECT_DOUBLE_EQ(three.se_pct, 12.5);  // 100 sqrt(2 / 2) / 8
  // Two outages: 8^2 < t_{0.975,1}^2 v_xx = 161.4 * 4, the KF mean is not significantly above 0
  // at this level and Fieller's set is unbounded.
  EXPECT_TRUE(std::isnan(three.ci95_lo));
  EXPECT_TRUE(std::isnan(three.ci95_hi));
  EXPECT_DOUBLE_EQ(improvement(tc.by_visible_sats[1].stats).value_pct, 3.125);
  EXPECT_NEAR(improvement(tc.by_visible_sats[1].stats).ci95_lo, -177.70085567764676, 1e-8);
  EXPECT_NEAR(improvement(tc.by_visible_sats[1].stats).ci95_hi, 23.873244237860802, 1e-9);
  EXPECT_DOUBLE_EQ(rms(tc.all, "kf").mean, 12.0);
  EXPECT_DOUBLE_EQ(rms(tc.all, "kf-pci").mean, 9.75);
  EXPECT_DOUBLE_EQ(improvement(tc.all).value_pct, 18.75);
  ASSERT_EQ(tc.by_run.size(), 2u);  // run 2 has no tc3d outage
}

TEST(MonteCarloStatistics, MeansAgreeBitForBitWithTheSchemeAverages) {
  const RunResults r = test::synthetic_monte_carlo_results();
  const std::vector<SchemeStatistics> schemes = scheme_statistics(r);
  const std::vector<MonteCarloStatistics> mc = monte_carlo_statistics(r);
  for (std::size_t i = 0; i < schemes.size(); ++i) {
    EXPECT_TRUE(same_bits(rms(mc[i].all, "kf").mean, schemes[i].average.method("kf")->rms_2d_m));
    EXPECT_TRUE(same_bits(rms(mc[i].all, "kf-pci").mean, schemes[i].average.method("kf-pci")->rms_2d_m));
    EXPECT_TRUE(same_bits(improvement(mc[i].all).value_pct, schemes[i].average.method("kf-pci")->improvement_pct));
  }
}

TEST(MonteCarloStatistics, Deterministic) {
  const std::vector<MonteCarloStatistics> a = monte_carlo_statistics(test::synthetic_monte_carlo_results());
  const std::vector<MonteCarloStatistics> b = monte_carlo_statistics(test::synthetic_monte_carlo_results());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (const char* id : {"kf", "kf-pci"}) {
      const SampleStatistics& x = rms(a[i].all, id);
      const SampleStatistics& y = rms(b[i].all, id);
      for (const auto& [u, v] : {std::pair{x.mean, y.mean}, std::pair{x.sd, y.sd}, std::pair{x.p95, y.p95},
                                 std::pair{x.ci95_lo, y.ci95_lo}, std::pair{x.ci95_hi, y.ci95_hi}}) {
        EXPECT_TRUE(same_bits(u, v));
      }
    }
    EXPECT_TRUE(same_bits(improvement(a[i].all).ci95_lo, improvement(b[i].all).ci95_lo));
  }
}

TEST(MonteCarloStatistics, SingleMethodHasNoImprovement) {
  RunResults r = test::synthetic_monte_carlo_results();
  test::remove_method(r, "kf-pci");
  const MonteCarloStatistics lc = monte_carlo_statistics(r)[0];
  EXPECT_EQ(lc.all.outages_scored, 9);  // the KF scored 9 of 10
  ASSERT_EQ(lc.all.methods.size(), 1u);
  EXPECT_EQ(rms(lc.all, "kf").n, 9);
  EXPECT_EQ(lc.all.method("kf-pci"), nullptr);
  EXPECT_EQ(improvement(lc.all, "kf").n, 0);  // the baseline is not compared with itself
  EXPECT_TRUE(std::isnan(improvement(lc.all, "kf").value_pct));
}

TEST(MonteCarloStatistics, WithoutTheBaselineThereIsNoImprovement) {
  RunResults r = test::synthetic_monte_carlo_results();
  test::remove_method(r, "kf");
  const MonteCarloStatistics lc = monte_carlo_statistics(r)[0];
  EXPECT_EQ(lc.all.outages_scored, 10);
  EXPECT_DOUBLE_EQ(rms(lc.all, "kf-pci").mean, 100.0 / 10.0);
  EXPECT_EQ(improvement(lc.all).n, 0);
  EXPECT_TRUE(std::isnan(improvement(lc.all).value_pct));
}

TEST(MonteCarloStatistics, EveryMethodIsComparedWithTheBaselineAlone) {
  // A third method at half KF-PCI's errors: the KF-PCI numbers stay bit for bit, the third's
  // improvement is the paired one against the KF over the same 9 outages (KF mean 184/9, the
  // third's 46/9: 75 %).
  RunResults r = test::synthetic_monte_carlo_results();
  r.methods.push_back("kf-test");
  for (OutageResult& o : r.outages) {
    o.methods.push_back(test::method_metrics("kf-test", test::method(o, "kf-pci").rms_2d_m / 2.0, 10));
  }
  const MonteCarloStatistics two = monte_carlo_statistics(test::synthetic_monte_carlo_results())[0];
  const MonteCarloStatistics three = monte_carlo_statistics(r)[0];
  ASSERT_EQ(three.all.methods.size(), 3u);
  EXPECT_EQ(three.all.methods[2].method, "kf-test");
  EXPECT_TRUE(same_bits(rms(three.all, "kf-pci").mean, rms(two.all, "kf-pci").mean));
  EXPECT_TRUE(same_bits(improvement(three.all).ci95_lo, improvement(two.all).ci95_lo));
  EXPECT_DOUBLE_EQ(rms(three.all, "kf-test").mean, 46.0 / 9.0);
  EXPECT_EQ(improvement(three.all, "kf-test").n, 9);
  EXPECT_DOUBLE_EQ(improvement(three.all, "kf-test").value_pct, 75.0);
  // Half KF-PCI's errors, so half its ratio to the KF: Fieller's bounds are 50 + KF-PCI's / 2.
  EXPECT_NEAR(improvement(three.all, "kf-test").ci95_lo, 50.0 + 43.088117786361027 / 2.0, 1e-9);
  EXPECT_NEAR(improvement(three.all, "kf-test").ci95_hi, 50.0 + 56.072442119988904 / 2.0, 1e-9);
  const std::vector<double> kf = {10, 20, 12, 30, 14, 24, 26, 8, 40};
  const std::vector<double> third = {2.5, 5, 3.5, 6, 3, 7.5, 6.5, 2, 10};
  const PairedImprovement direct = paired_improvement(kf, third);
  EXPECT_TRUE(same_bits(improvement(three.all, "kf-test").ci95_lo, direct.ci95_lo));
  EXPECT_EQ(three.by_run[0].average.methods.size(), 3u);
}

TEST(MonteCarloStatistics, RejectsRunsOutsideTheStudy) {
  RunResults zero = test::synthetic_monte_carlo_results();
  zero.runs = 0;
  EXPECT_THROW(monte_carlo_statistics(zero), DataError);
  RunResults outage = test::synthetic_monte_carlo_results();
  outage.outages[3].run = 3;
  try {
    monte_carlo_statistics(outage);
    FAIL() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("run 3 is outside [0, 3)"), std::string::npos) << e.what();
  }
  RunResults vehicle = test::synthetic_monte_carlo_results();
  vehicle.vehicles[0].run = -1;
  EXPECT_THROW(monte_carlo_statistics(vehicle), DataError);
  RunResults failed = test::synthetic_monte_carlo_results();
  failed.failed_units[0].run = 7;
  EXPECT_THROW(monte_carlo_statistics(failed), DataError);
}

TEST(DriftProfile, MeanAndP95PerSecondOverScoredOutages) {
  const RunResults r = test::synthetic_monte_carlo_results();
  const std::vector<std::string> both = methods_run(r);
  // The 60 s lc2d outages; each series is k * rms / 40 at second k (synthetic_results.hpp).
  std::vector<const OutageResult*> g60;
  for (const OutageResult& o : r.outages) {
    if (o.scheme == "lc2d" && o.duration_s == 60.0) g60.push_back(&o);
  }
  ASSERT_EQ(g60.size(), 5u);  // one of them not scored by the KF: left out of both profiles
  const DriftProfile kf = drift_profile(g60, "kf", both);
  const DriftProfile pci = drift_profile(g60, "kf-pci", both);
  ASSERT_EQ(kf.mean_m.size(), 60u);
  ASSERT_EQ(pci.mean_m.size(), 60u);
  for (const std::size_t k : {0u, 1u, 30u, 59u}) {
    const double s = static_cast<double>(k) / 40.0;
    EXPECT_EQ(kf.count[k], 4);
    EXPECT_NEAR(kf.mean_m[k], 11.0 * s, 1e-12) << k;
    EXPECT_NEAR(kf.p95_m[k], 13.7 * s, 1e-12) << k;
    EXPECT_NEAR(pci.mean_m[k], 5.5 * s, 1e-12) << k;
    EXPECT_NEAR(pci.p95_m[k], 6.85 * s, 1e-12) << k;
  }

  // Mixed durations: the 120 s outages alone fill seconds 60..119; a NaN second is skipped.
  std::vector<const OutageResult*> lc;
  for (const OutageResult& o : r.outages) {
    if (o.scheme == "lc2d") lc.push_back(&o);
  }
  RunResults gap = r;
  test::method(gap.outages[1], "kf").error_1hz_m[10] = std::nan("");
  std::vector<const OutageResult*> lc_gap;
  for (const OutageResult& o : gap.outages) {
    if (o.scheme == "lc2d") lc_gap.push_back(&o);
  }
  const DriftProfile mixed = drift_profile(lc, "kf", both);
  ASSERT_EQ(mixed.count.size(), 120u);
  EXPECT_EQ(mixed.count[59], 9);
  EXPECT_EQ(mixed.count[60], 5);
  EXPECT_NEAR(mixed.mean_m[100], 28.0 * 100.0 / 40.0, 1e-12);
  EXPECT_EQ(drift_profile(lc_gap, "kf", both).count[10], 8);

  EXPECT_TRUE(drift_profile(g60, "kf-pci", {"kf"}).mean_m.empty());
}

}  // namespace
}  // namespace sumonav::results
