// The Joseph-form covariance update of the Kalman filter core keeps near-singular posteriors
// symmetric and positive definite where the simple form fails (nav/include/sumonav/nav/kalman.hpp).

#include "kalman_test_common.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cstdio>

#include "sumonav/core/rng.hpp"
#include "sumonav/nav/kalman.hpp"

namespace sumonav::nav {
namespace {

using test::Mat2;
using test::Row2;
using test::Vec2;

// A family of 2000 seeded near-singular cases: P with condition number 1e12 (random
// eigenvectors), a random h, r = 1e-14 h P h^T (a measurement far more precise than the
// prior). With the same gain k = P h^T / S, the simple form (I - k h) P loses exact symmetry
// nearly always and positive definiteness in some cases; the filter's Joseph form is exactly
// symmetric and passes a Cholesky factorisation in every case whose exact posterior
// (extended precision) is representable as SPD in double, i.e. has condition number < 1e14.
// Cases beyond that (posterior singular to working precision) are counted and excluded: no
// covariance form can keep them SPD; square-root filtering would be needed (open point).
TEST(KalmanJoseph, StaysSpdWhereTheSimpleFormFails) {
  RngStream rng(5);
  int excluded = 0;
  int simple_indefinite = 0;
  int simple_asymmetric = 0;
  int joseph_failures = 0;
  const int cases = 2000;
  for (int c = 0; c < cases; ++c) {
    Mat2 a;
    for (int i = 0; i < 4; ++i) a(i / 2, i % 2) = rng.normal();
    const Mat2 q = Eigen::HouseholderQR<Mat2>(a).householderQ();
    const Mat2 p_raw = q * Vec2(1.0, 1e-12).asDiagonal() * q.transpose();
    const Mat2 p = 0.5 * (p_raw + p_raw.transpose());
    const Row2 h(rng.normal(), rng.normal());
    const double r = 1e-14 * (h * p * h.transpose())(0);

    using MatL = Eigen::Matrix<long double, 2, 2>;
    using VecL = Eigen::Matrix<long double, 2, 1>;
    const MatL pl = p.cast<long double>();
    const VecL phl = pl * h.transpose().cast<long double>();
    const MatL exact = pl - phl * phl.transpose() / (h.cast<long double>() * phl + static_cast<long double>(r));
    const VecL ev = Eigen::SelfAdjointEigenSolver<MatL>(exact).eigenvalues();
    if (!(ev(0) > 1e-14L * ev(1))) {
      ++excluded;
      continue;
    }

    const Vec2 k = p * h.transpose() / ((h * p * h.transpose())(0) + r);
    const Mat2 simple = (Mat2::Identity() - k * h) * p;
    simple_asymmetric += simple(0, 1) != simple(1, 0) ? 1 : 0;
    const Mat2 simple_sym = 0.5 * (simple + simple.transpose());
    simple_indefinite += Eigen::LLT<Mat2>(simple_sym).info() != Eigen::Success ? 1 : 0;

    ErrorStateKf<2> kf(p);
    kf.set_covariance_check(CovarianceCheck::cholesky);
    try {
      (void)kf.update_scalar(h, 0.0, r, GateConfig::disabled(), "precise");
      joseph_failures += kf.P()(0, 1) != kf.P()(1, 0) ? 1 : 0;
    } catch (const FilterError&) {
      ++joseph_failures;
    }
  }
  std::printf(
      "[ figures  ] %d near-singular cases (%d excluded): simple form indefinite %d, "
      "asymmetric %d; Joseph failures %d\n",
      cases, excluded, simple_indefinite, simple_asymmetric, joseph_failures);
  EXPECT_LE(excluded, cases / 100);
  EXPECT_GE(simple_indefinite, cases / 100);
  EXPECT_GE(simple_asymmetric, cases / 2);
  EXPECT_EQ(joseph_failures, 0);
}

}  // namespace
}  // namespace sumonav::nav
