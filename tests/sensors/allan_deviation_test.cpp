#include "sumonav/sensors/allan_deviation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/rng.hpp"

namespace sumonav::sensors {
namespace {

// White noise of sample sigma s has Allan deviation s / sqrt(m) at cluster size m. The
// overlapping estimator of white FM has about 1.5 N / m equivalent degrees of freedom (Riley,
// NIST SP 1065, table 12); we use the smaller N / m, so the relative standard deviation of the
// estimate is at most 1 / sqrt(2 N / m), and assert within 4 of those.
TEST(AllanDeviation, WhiteNoiseMatchesSigmaOverSqrtTau) {
  const std::size_t n = 400000;
  const double dt = 0.01;
  const double sigma = 0.3;
  RngStream rng(7);
  std::vector<double> y(n);
  for (double& v : y) v = 5.0 + sigma * rng.normal();  // the constant must not matter
  const std::vector<std::size_t> clusters = octave_clusters(n, 2048);
  ASSERT_EQ(clusters.size(), 12u);
  const std::vector<AllanPoint> adev = allan_deviation(y, dt, clusters);
  for (const AllanPoint& p : adev) {
    const double expected = sigma / std::sqrt(static_cast<double>(p.cluster));
    const double rel_sd = 1.0 / std::sqrt(2.0 * static_cast<double>(n) / static_cast<double>(p.cluster));
    EXPECT_NEAR(p.deviation / expected, 1.0, 4.0 * rel_sd) << "m = " << p.cluster;
    EXPECT_DOUBLE_EQ(p.tau_s, dt * static_cast<double>(p.cluster));
    EXPECT_EQ(p.terms, n - 2 * p.cluster + 1);
  }
}

// A rate ramp y = c t has every second difference of cluster means equal to c tau, so the
// Allan deviation is exactly c tau / sqrt(2).
TEST(AllanDeviation, RampIsExactlyCTauOverSqrt2) {
  const double dt = 0.5;
  const double c = 0.02;
  std::vector<double> y(1000);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = c * dt * static_cast<double>(i);
  for (const std::size_t m : {1u, 3u, 10u, 100u, 500u}) {
    const AllanPoint p = allan_deviation(y, dt, m);
    EXPECT_NEAR(p.deviation, c * p.tau_s / std::sqrt(2.0), 1e-12 * c * p.tau_s) << m;
  }
}

TEST(AllanDeviation, OctaveClusters) {
  EXPECT_EQ(octave_clusters(8), (std::vector<std::size_t>{1, 2, 4}));
  EXPECT_EQ(octave_clusters(9), (std::vector<std::size_t>{1, 2, 4}));
  EXPECT_EQ(octave_clusters(1000, 16), (std::vector<std::size_t>{1, 2, 4, 8, 16}));
  EXPECT_TRUE(octave_clusters(1).empty());
}

TEST(AllanDeviation, RejectsBadInput) {
  const std::vector<double> y(10, 1.0);
  EXPECT_THROW(allan_deviation(y, 0.01, 6), DataError);  // needs 12 samples
  EXPECT_THROW(allan_deviation(y, 0.01, 0), ConfigError);
  EXPECT_THROW(allan_deviation(y, 0.0, 1), ConfigError);
  EXPECT_THROW(allan_deviation(std::vector<double>{}, 0.01, 1), DataError);
  std::vector<double> bad = y;
  bad[3] = std::nan("");
  EXPECT_THROW(allan_deviation(bad, 0.01, 1), DataError);
  EXPECT_NO_THROW(allan_deviation(y, 0.01, 5));
}

}  // namespace
}  // namespace sumonav::sensors
