// Gating, update records and closed-loop feedback of the Kalman filter core
// (nav/include/sumonav/nav/kalman.hpp).

#include "kalman_test_common.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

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

// The ring's storage grows to the most records held at once, never beyond its capacity, and
// keeps the oldest-first order across growth after pop_front moved its start.
TEST(KalmanRecords, RingGrowsToWhatItHoldsAndKeepsItsOrder) {
  UpdateRecordRing<16> ring;
  EXPECT_EQ(ring.allocated(), 0U);
  UpdateRecord r;
  for (int i = 0; i < 3; ++i) {
    r.index = i;
    ring.on_update(r);
  }
  EXPECT_EQ(ring.allocated(), 4U);
  EXPECT_EQ(ring.pop_front().index, 0);
  EXPECT_EQ(ring.pop_front().index, 1);
  // Starts at slot 2 of 4; the next three wrap, the fourth makes it grow.
  for (int i = 3; i < 7; ++i) {
    r.index = i;
    ring.on_update(r);
  }
  EXPECT_EQ(ring.allocated(), 8U);
  ASSERT_EQ(ring.size(), 5U);
  for (std::size_t k = 0; k < ring.size(); ++k) EXPECT_EQ(ring[k].index, static_cast<int>(k) + 2);
  for (int i = 7; i < 40; ++i) {
    r.index = i;
    ring.on_update(r);
  }
  EXPECT_EQ(ring.allocated(), 16U);
  EXPECT_EQ(ring.size(), 16U);
  EXPECT_EQ(ring.overwritten(), 40U - 2U - 16U);
  EXPECT_EQ(ring[0].index, 24);
  EXPECT_EQ(ring.back().index, 39);
  ring.clear();
  r.index = 99;
  ring.on_update(r);
  EXPECT_EQ(ring.allocated(), 16U);
  EXPECT_EQ(ring[0].index, 99);
  UpdateRecordRing<16> reserved;
  reserved.reserve(100);
  EXPECT_EQ(reserved.allocated(), 16U);
}

// reserve() on a wrapped, partly filled ring keeps the order and grows only when asked for
// more; a copy holds the same records; a moved-from ring is empty and takes records again.
TEST(KalmanRecords, RingReserveCopyAndMoveKeepItsRecords) {
  UpdateRecordRing<12> ring;
  UpdateRecord r;
  for (int i = 0; i < 4; ++i) {
    r.index = i;
    ring.on_update(r);
  }
  (void)ring.pop_front();
  (void)ring.pop_front();
  r.index = 4;
  ring.on_update(r);  // slot 0 of 4: wrapped, 3 held
  ring.reserve(3);
  EXPECT_EQ(ring.allocated(), 4U);
  ring.reserve(10);
  EXPECT_EQ(ring.allocated(), 10U);
  ring.reserve(10);
  EXPECT_EQ(ring.allocated(), 10U);
  ASSERT_EQ(ring.size(), 3U);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(ring[k].index, static_cast<int>(k) + 2);
  for (int i = 5; i < 20; ++i) {  // grows to 12 (not 20), then overwrites
    r.index = i;
    ring.on_update(r);
  }
  EXPECT_EQ(ring.allocated(), 12U);
  EXPECT_EQ(ring[0].index, 8);
  const UpdateRecordRing<12> copy = ring;
  ASSERT_EQ(copy.size(), ring.size());
  for (std::size_t k = 0; k < copy.size(); ++k) EXPECT_EQ(copy[k].index, ring[k].index);
  EXPECT_EQ(copy.overwritten(), ring.overwritten());
  UpdateRecordRing<12> moved = std::move(ring);
  EXPECT_EQ(moved.size(), 12U);
  EXPECT_EQ(moved.back().index, 19);
  EXPECT_EQ(ring.size(), 0U);  // NOLINT(bugprone-use-after-move): the moved-from state is specified
  r.index = 42;
  ring.on_update(r);
  ASSERT_EQ(ring.size(), 1U);
  EXPECT_EQ(ring[0].index, 42);
  // Moved into itself (through a reference, as generic code would): unchanged, not emptied.
  UpdateRecordRing<12>& same = moved;
  moved = std::move(same);
  ASSERT_EQ(moved.size(), 12U);
  EXPECT_EQ(moved.allocated(), 12U);
  EXPECT_EQ(moved.back().index, 19);
  EXPECT_EQ(moved[0].index, 8);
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
