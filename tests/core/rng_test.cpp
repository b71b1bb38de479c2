#include "sumonav/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace sumonav {
namespace {

// Reference outputs of SplitMix64 seeded 0 (Vigna's splitmix64.c).
TEST(SplitMix64, MatchesReferenceOutputs) {
  SplitMix64 sm(0);
  EXPECT_EQ(sm.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(sm.next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(sm.next(), 0x06c45d188009454fULL);
}

// xoshiro256** from SplitMix64(12345) state; values from an independent Python transcription
// of the reference C code (xoshiro256starstar.c), which gives 11520, 0, 1509978240,
// 1215971899390074240 for state {1, 2, 3, 4}.
TEST(RngStream, MatchesReferenceXoshiro256StarStar) {
  RngStream rng(12345);
  EXPECT_EQ(rng.next_u64(), 0xbe6a36374160d49bULL);
  EXPECT_EQ(rng.next_u64(), 0x214aaa0637a688c6ULL);
  EXPECT_EQ(rng.next_u64(), 0xf69d16de9954d388ULL);
  EXPECT_EQ(rng.next_u64(), 0x0c60048c4e96e033ULL);
}

TEST(PortableLog, WithinTwoUlpOfLibm) {
  RngStream rng(7);
  for (int i = 0; i < 200000; ++i) {
    const double x = std::exp(rng.uniform(-700.0, 700.0));
    const double ref = std::log(x);
    const double got = portable_log(x);
    const double ulp = std::nextafter(std::abs(ref), std::numeric_limits<double>::infinity()) - std::abs(ref);
    ASSERT_LE(std::abs(got - ref), 2.0 * ulp + 1e-300) << "x = " << x;
  }
  EXPECT_EQ(portable_log(1.0), 0.0);
  EXPECT_TRUE(std::isnan(portable_log(-1.0)));
  EXPECT_EQ(portable_log(0.0), -std::numeric_limits<double>::infinity());
  EXPECT_NEAR(portable_log(std::numeric_limits<double>::denorm_min()), -744.4400719213812, 1e-12);
}

TEST(RngStream, UniformInUnitIntervalWithRightMoments) {
  RngStream rng(1);
  const int n = 1000000;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  // Mean 1/2 (sd of the estimate 0.29/sqrt(n) = 2.9e-4), variance 1/12; 5-sigma bounds.
  EXPECT_NEAR(sum / n, 0.5, 5 * 2.9e-4);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12.0, 5 * 0.075 / std::sqrt(n));
}

TEST(RngStream, NormalHasStandardMoments) {
  RngStream rng(2);
  const int n = 1000000;
  double m1 = 0.0, m2 = 0.0, m3 = 0.0, m4 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    m1 += z;
    m2 += z * z;
    m3 += z * z * z;
    m4 += z * z * z * z;
  }
  m1 /= n;
  m2 /= n;
  m3 /= n;
  m4 /= n;
  // Standard errors: mean 1/sqrt(n), variance sqrt(2/n), skewness sqrt(6/n), kurtosis sqrt(24/n).
  const double s = 1.0 / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(m1, 0.0, 5 * s);
  EXPECT_NEAR(m2, 1.0, 5 * std::sqrt(2.0) * s);
  EXPECT_NEAR(m3, 0.0, 5 * std::sqrt(15.0) * s);
  EXPECT_NEAR(m4, 3.0, 5 * std::sqrt(96.0) * s);
}

TEST(RngStream, NormalTailProbabilityMatchesGaussian) {
  RngStream rng(3);
  const int n = 2000000;
  int beyond_3 = 0;
  for (int i = 0; i < n; ++i) beyond_3 += std::abs(rng.normal()) > 3.0 ? 1 : 0;
  const double p = 0.0026997960632601866;  // P(|Z| > 3)
  EXPECT_NEAR(static_cast<double>(beyond_3) / n, p, 5 * std::sqrt(p * (1 - p) / n));
}

TEST(RngStream, UniformIndexIsUnbiased) {
  RngStream rng(4);
  const std::uint64_t k = 7;
  const int n = 700000;
  std::vector<int> counts(k, 0);
  for (int i = 0; i < n; ++i) {
    const std::uint64_t v = rng.uniform_index(k);
    ASSERT_LT(v, k);
    ++counts[v];
  }
  double chi2 = 0.0;
  const double expected = static_cast<double>(n) / k;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 22.46);  // chi-square(6) upper 0.001 quantile
}

TEST(RngStream, SameKeySameStreamDistinctKeysDiffer) {
  RngStream a = RngStream::derive(42, 1, 3, "imu");
  RngStream b = RngStream::derive(42, 1, 3, "imu");
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
  const std::vector<RngStream> others = {RngStream::derive(43, 1, 3, "imu"), RngStream::derive(42, 2, 3, "imu"),
                                         RngStream::derive(42, 1, 4, "imu"), RngStream::derive(42, 1, 3, "odometer")};
  const std::uint64_t first = RngStream::derive(42, 1, 3, "imu").next_u64();
  for (RngStream o : others) EXPECT_NE(o.next_u64(), first);
}

TEST(HashName, IsFnv1a) {
  EXPECT_EQ(hash_name(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(hash_name("a"), 0xaf63dc4c8601ec8cULL);
}

}  // namespace
}  // namespace sumonav
