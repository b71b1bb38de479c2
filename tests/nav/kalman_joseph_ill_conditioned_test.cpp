// The Joseph-form covariance update of the Kalman filter core on an ill-conditioned vector
// update, against the exact posterior in extended precision (nav/include/sumonav/nav/kalman.hpp).

#include "kalman_test_common.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "sumonav/nav/kalman.hpp"

namespace sumonav::nav {
namespace {

using test::Mat2;
using test::max_abs;
using test::Vec2;

// Ill-conditioned vector update (Grewal & Andrews): P = I, H = [[1, 1], [1, 1 + d]],
// R = d^2 I. The exact posterior (extended precision, information form) has eigenvalues
// ~ d^2 / 4 and 0.8; the Joseph form reproduces the small one to 1 %.
TEST(KalmanJoseph, IllConditionedVectorUpdateIsAccurate) {
  for (const double delta : {1e-4, 1e-6}) {
    const Mat2 p = Mat2::Identity();
    const Mat2 h = (Mat2() << 1.0, 1.0, 1.0, 1.0 + delta).finished();
    const Mat2 r = Mat2::Identity() * delta * delta;
    using MatL = Eigen::Matrix<long double, 2, 2>;
    const MatL hl = h.cast<long double>();
    const MatL info = MatL::Identity() + hl.transpose() * (r.cast<long double>().inverse()) * hl;
    const MatL exact = info.inverse();
    const Mat2 exact_d = exact.cast<double>();
    const double exact_min_eig = Eigen::SelfAdjointEigenSolver<Mat2>(exact_d).eigenvalues()(0);

    ErrorStateKf<2> kf(p);
    kf.set_covariance_check(CovarianceCheck::cholesky);
    const UpdateRecord rec = kf.update<2>(h, Vec2::Zero(), r, GateConfig::disabled(), "ill");
    ASSERT_TRUE(rec.fused);
    const Mat2 joseph = kf.P();
    const double joseph_min_eig = Eigen::SelfAdjointEigenSolver<Mat2>(joseph).eigenvalues()(0);
    EXPECT_EQ(joseph(0, 1), joseph(1, 0));
    EXPECT_GT(joseph_min_eig, 0.0);
    EXPECT_NEAR(joseph_min_eig, exact_min_eig, 1e-2 * exact_min_eig) << "delta " << delta;
    EXPECT_LT(max_abs(joseph - exact_d), 1e-6);
  }
}

}  // namespace
}  // namespace sumonav::nav
