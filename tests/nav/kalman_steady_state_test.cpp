// The Kalman filter core in steady state against the Riccati equation and the alpha-beta
// filter's closed form (nav/include/sumonav/nav/kalman.hpp).

#include "kalman_test_common.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "sumonav/nav/kalman.hpp"
#include "sumonav/nav/kalman_discretisation_expm.hpp"

namespace sumonav::nav {
namespace {

using test::double_integrator_f;
using test::double_integrator_phi;
using test::double_integrator_qc;
using test::double_integrator_qd;
using test::Mat2;
using test::max_abs;
using test::Row2;
using test::Vec2;

// Structure-preserving doubling algorithm (Chu, Fan & Lin 2005) for the filter's discrete
// algebraic Riccati equation  P = A P A^T - A P H^T (H P H^T + R)^-1 H P A^T + Q  (prior
// covariance), written as the dual control DARE with A -> A^T, B -> H^T. Independent of the
// filter code: no gain, no Joseph form, quadratic convergence.
template <int N, int M>
Eigen::Matrix<double, N, N> dare_sda(const Eigen::Matrix<double, N, N>& a, const Eigen::Matrix<double, M, N>& h,
                                     const Eigen::Matrix<double, M, M>& r, const Eigen::Matrix<double, N, N>& q) {
  using Mat = Eigen::Matrix<double, N, N>;
  Mat ak = a.transpose();
  Mat gk = h.transpose() * r.inverse() * h;
  Mat hk = q;
  for (int it = 0; it < 60; ++it) {
    const Mat w = Mat::Identity() + gk * hk;
    const Eigen::PartialPivLU<Mat> lu(w);
    const Mat winv_a = lu.solve(ak);
    const Mat winv_g = lu.solve(gk);
    const Mat a_next = ak * winv_a;
    const Mat g_next = gk + ak * winv_g * ak.transpose();
    const Mat h_next = hk + ak.transpose() * hk * winv_a;
    const double change = (h_next - hk).norm() / h_next.norm();
    ak = a_next;
    gk = g_next;
    hk = h_next;
    if (change < 1e-15) break;
  }
  return hk;
}

TEST(KalmanSteadyState, ConstantVelocityTrackerMatchesDareSolution) {
  const double dt = 0.1;
  const double q = 0.5;  // white-acceleration PSD [m^2/s^3]
  const double r = 4.0;  // position variance [m^2]
  const Discrete<2> d = discretize_van_loan<2>(double_integrator_f(), double_integrator_qc(q), dt);
  const Row2 h(1.0, 0.0);
  ErrorStateKf<2> kf(Mat2::Identity() * 100.0);
  const GateConfig gate = GateConfig::disabled();
  Mat2 prior = Mat2::Zero();
  for (int k = 0; k < 3000; ++k) {
    kf.predict(d);
    prior = kf.P();
    (void)kf.update_scalar(h, 0.0, r, gate, "pos");
  }
  const Mat2 x = dare_sda<2, 1>(double_integrator_phi(dt), h, Eigen::Matrix<double, 1, 1>::Constant(r),
                                double_integrator_qd(q, dt));
  // The SDA solution solves the DARE itself (residual), and the filter converged to it.
  const Mat2 s_inv_term =
      x * h.transpose() * (1.0 / (h * x * h.transpose() + Eigen::Matrix<double, 1, 1>::Constant(r))(0)) * h * x;
  const Mat2 phi = double_integrator_phi(dt);
  const Mat2 residual = phi * (x - s_inv_term) * phi.transpose() + double_integrator_qd(q, dt) - x;
  EXPECT_LT(max_abs(residual), 1e-12 * max_abs(x));
  EXPECT_LT(max_abs(prior - x), 1e-9 * max_abs(x)) << "filter\n" << prior << "\nDARE\n" << x;
}

// Piecewise-constant white acceleration (variance sa^2 per step): the alpha-beta filter's
// closed form (Kalata 1984; Bar-Shalom, Li & Kirubarajan 2001, sec. 6.5) for the posterior.
TEST(KalmanSteadyState, AlphaBetaClosedFormPosterior) {
  for (const double dt : {0.1, 1.0}) {
    const double sa = 0.7;  // [m/s^2]
    const double sv = 2.0;  // [m]
    const Mat2 phi = double_integrator_phi(dt);
    const Vec2 g(dt * dt / 2.0, dt);
    const Mat2 qd = sa * sa * g * g.transpose();
    ErrorStateKf<2> kf(Mat2::Identity() * 1e4);
    for (int k = 0; k < 5000; ++k) {
      kf.predict(phi, qd);
      (void)kf.update_scalar(Row2(1.0, 0.0), 0.0, sv * sv, GateConfig::disabled(), "pos");
    }
    const double lambda = sa * dt * dt / sv;
    const double alpha =
        -(lambda * lambda + 8.0 * lambda - (lambda + 4.0) * std::sqrt(lambda * lambda + 8.0 * lambda)) / 8.0;
    const double beta = 2.0 * (2.0 - alpha) - 4.0 * std::sqrt(1.0 - alpha);
    const double p11 = alpha * sv * sv;
    const double p12 = beta * sv * sv / dt;
    const double p22 = beta * (alpha - beta / 2.0) / (1.0 - alpha) * sv * sv / (dt * dt);
    EXPECT_NEAR(kf.P()(0, 0), p11, 1e-9 * p11) << "dt " << dt;
    EXPECT_NEAR(kf.P()(0, 1), p12, 1e-9 * p12) << "dt " << dt;
    EXPECT_NEAR(kf.P()(1, 1), p22, 1e-9 * p22) << "dt " << dt;
  }
}

}  // namespace
}  // namespace sumonav::nav
