// Gating, update records and closed-loop feedback of the Kalman filter core
// (nav/include/sumonav/nav/kalman.hpp).

#include "kalman_test_common.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sumonav/core/chi_square.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/nav/kalman.hpp"

namespace sumonav::nav {
namespace {

using test::Mat2;
using test::Row2;
using test::Vec2;

TEST(KalmanGating, OutsideTheChiSquareBoundIsRejectedInsideIsFused) {
  const Mat2 p0 = (Mat2() << 4.0, 0.5, 0.5, 1.0).finished();
  const Row2 h(1.0, 0.0);
  const double r = 5.0;
  const double s = 4.0 + r;
  const GateConfig gate = GateConfig::chi_square(0.999, 1);
  const double bound = chi_square_quantile_upper(0.001, 1.0);  // 10.83
  ASSERT_NEAR(gate.threshold, bound, 1e-12);
  UpdateRecordRing<8> ring;

  ErrorStateKf<2> kf(p0, 12.5);
  kf.set_sink(&ring);
  const Vec2 x_before = kf.x();
  const Mat2 p_before = kf.P();
  const double nu_out = std::sqrt(1.01 * bound * s);
  const UpdateRecord rej = kf.update_scalar(h, nu_out, r, gate, "gnss_pos", 7);
  EXPECT_FALSE(rej.fused);
  EXPECT_NEAR(rej.nis, 1.01 * bound, 1e-12);
  EXPECT_NEAR(rej.test_ratio, 1.01, 1e-12);
  EXPECT_EQ(rej.variance[0], s);
  EXPECT_EQ(rej.innovation[0], nu_out);
  EXPECT_EQ(rej.tag, "gnss_pos");
  EXPECT_EQ(rej.index, 7);
  EXPECT_EQ(rej.t_s, 12.5);
  EXPECT_EQ(kf.x(), x_before);  // bit-identical
  EXPECT_EQ(kf.P(), p_before);

  const double nu_in = std::sqrt(0.99 * bound * s);
  const UpdateRecord acc = kf.update_scalar(h, nu_in, r, gate, "gnss_pos");
  EXPECT_TRUE(acc.fused);
  EXPECT_NEAR(acc.test_ratio, 0.99, 1e-12);
  EXPECT_NEAR(kf.x()(0), 4.0 / s * nu_in, 1e-12);
  EXPECT_NEAR(kf.x()(1), 0.5 / s * nu_in, 1e-12);
  EXPECT_NEAR(kf.P()(0, 0), 4.0 - 16.0 / s, 1e-12);

  // Disabled gate fuses anything finite; the ring holds all three records in order.
  ErrorStateKf<2> kf2(p0);
  kf2.set_sink(&ring);
  const UpdateRecord big = kf2.update_scalar(h, 1e6, r, GateConfig::disabled(), "gnss_pos");
  EXPECT_TRUE(big.fused);
  EXPECT_EQ(big.test_ratio, 0.0);
  ASSERT_EQ(ring.size(), 3U);
  EXPECT_FALSE(ring[0].fused);
  EXPECT_TRUE(ring[1].fused);
  EXPECT_EQ(ring[2].innovation[0], 1e6);
}

TEST(KalmanGating, VectorGateUsesMDegreesOfFreedom) {
  const Mat2 p0 = Mat2::Identity();
  const Mat2 h = Mat2::Identity();
  const Mat2 r = Mat2::Identity();
  const GateConfig gate = GateConfig::chi_square(0.99, 2);
  const double bound = chi_square_quantile_upper(0.01, 2.0);  // 9.21
  ErrorStateKf<2> kf(p0);
  // S = 2 I: NIS = (a^2 + b^2) / 2.
  const double c = std::sqrt(bound);  // NIS = bound / 2 + bound / 2 = bound (on the edge)
  const UpdateRecord rej = kf.update<2>(h, Vec2(1.01 * c, c), r, gate, "pv");
  EXPECT_FALSE(rej.fused);
  EXPECT_EQ(rej.dof, 2);
  EXPECT_EQ(rej.variance[1], 2.0);
  EXPECT_EQ(kf.P(), p0);
  const UpdateRecord acc = kf.update<2>(h, Vec2(0.99 * c, c * 0.99), r, gate, "pv");
  EXPECT_TRUE(acc.fused);
  EXPECT_NEAR(acc.nis, 0.99 * 0.99 * bound, 1e-12);
  EXPECT_NEAR(kf.P()(0, 0), 0.5, 1e-15);
  // A gate built for 1 dof on a 2-component update is a configuration error.
  EXPECT_THROW((void)kf.update<2>(h, Vec2::Zero(), r, GateConfig::chi_square(0.99, 1), "pv"), ConfigError);
  EXPECT_THROW((void)GateConfig::chi_square(1.0, 1), ConfigError);
  EXPECT_THROW((void)GateConfig::chi_square(0.99, 0), ConfigError);
}

TEST(KalmanRecords, RingOverwritesOldestAndCounts) {
  UpdateRecordRing<2> ring;
  ErrorStateKf<1> kf(Eigen::Matrix<double, 1, 1>::Constant(1.0));
  kf.set_sink(&ring);
  const Eigen::Matrix<double, 1, 1> h = Eigen::Matrix<double, 1, 1>::Constant(1.0);
  for (int i = 0; i < 5; ++i) {
    kf.set_time(i);
    (void)kf.update_scalar(h, 0.1, 1.0, GateConfig::disabled(), "z", i);
  }
  EXPECT_EQ(ring.size(), 2U);
  EXPECT_EQ(ring.total(), 5U);
  EXPECT_EQ(ring.overwritten(), 3U);
  EXPECT_EQ(ring[0].index, 3);
  EXPECT_EQ(ring.back().t_s, 4.0);
  const UpdateRecord first = ring.pop_front();
  EXPECT_EQ(first.index, 3);
  EXPECT_EQ(ring.size(), 1U);
}

TEST(KalmanFeedback, TakeErrorReturnsAndZeroesTheEstimate) {
  ErrorStateKf<2> kf(Mat2::Identity());
  (void)kf.update_scalar(Row2(1.0, 0.0), 2.0, 1.0, GateConfig::disabled(), "p");
  const Mat2 p = kf.P();
  const Vec2 e = kf.take_error();
  EXPECT_NEAR(e(0), 1.0, 1e-15);
  EXPECT_EQ(kf.x(), Vec2::Zero());
  EXPECT_EQ(kf.P(), p);
  // Without feedback, a second identical measurement only sees the residual nu - H x.
  ErrorStateKf<2> open(Mat2::Identity());
  (void)open.update_scalar(Row2(1.0, 0.0), 2.0, 1.0, GateConfig::disabled(), "p");
  const UpdateRecord rec = open.update_scalar(Row2(1.0, 0.0), 2.0, 1.0, GateConfig::disabled(), "p");
  EXPECT_NEAR(rec.innovation[0], 1.0, 1e-15);
}

}  // namespace
}  // namespace sumonav::nav
