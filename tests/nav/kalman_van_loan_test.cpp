// The Van Loan discretisation against the closed forms of the double and triple integrators and
// the Gauss-Markov process, and its semigroup property at 13 states
// (nav/include/sumonav/nav/kalman_discretisation_expm.hpp).

#include "kalman_test_common.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "sumonav/nav/kalman.hpp"
#include "sumonav/nav/kalman_discretisation_expm.hpp"

namespace sumonav::nav {
namespace {

using test::double_integrator_f;
using test::double_integrator_phi;
using test::double_integrator_qc;
using test::double_integrator_qd;
using test::Mat13;
using test::max_abs;
using test::model13;

TEST(KalmanDiscretize, VanLoanMatchesDoubleIntegratorClosedForm) {
  for (const double q : {1.0, 2.5}) {
    for (const double dt : {0.001, 0.01, 0.1, 1.0}) {
      const Discrete<2> d = discretize_van_loan<2>(double_integrator_f(), double_integrator_qc(q), dt);
      EXPECT_LT(max_abs(d.phi - double_integrator_phi(dt)), 1e-12) << "dt " << dt;
      EXPECT_LT(max_abs(d.qd - double_integrator_qd(q, dt)), 1e-12) << "dt " << dt;
    }
  }
}

TEST(KalmanDiscretize, VanLoanMatchesGaussMarkovAndTripleIntegratorClosedForms) {
  // First-order Gauss-Markov, correlation time tau: phi = e^{-dt/tau}, qd = q tau/2 (1 - e^{-2dt/tau}).
  for (const double dt : {0.01, 0.1, 1.0, 10.0}) {
    const double tau = 3.0;
    const double q = 0.2;
    const Discrete<1> d = discretize_van_loan<1>(Eigen::Matrix<double, 1, 1>::Constant(-1.0 / tau),
                                                 Eigen::Matrix<double, 1, 1>::Constant(q), dt);
    EXPECT_NEAR(d.phi(0), std::exp(-dt / tau), 1e-12);
    EXPECT_NEAR(d.qd(0), q * tau / 2.0 * (1.0 - std::exp(-2.0 * dt / tau)), 1e-12);
  }
  // Triple integrator with white jerk: qd = q [[t^5/20, t^4/8, t^3/6], [., t^3/3, t^2/2], [., ., t]].
  using Mat3 = Eigen::Matrix<double, 3, 3>;
  Mat3 f = Mat3::Zero();
  f(0, 1) = 1.0;
  f(1, 2) = 1.0;
  Mat3 qc = Mat3::Zero();
  qc(2, 2) = 1.5;
  for (const double t : {0.1, 1.0}) {
    const Discrete<3> d = discretize_van_loan<3>(f, qc, t);
    Mat3 qd;
    qd << std::pow(t, 5) / 20, std::pow(t, 4) / 8, std::pow(t, 3) / 6, std::pow(t, 4) / 8, std::pow(t, 3) / 3,
        t * t / 2, std::pow(t, 3) / 6, t * t / 2, t;
    qd *= 1.5;
    Mat3 phi;
    phi << 1, t, t * t / 2, 0, 1, t, 0, 0, 1;
    EXPECT_LT(max_abs(d.phi - phi), 1e-12);
    EXPECT_LT(max_abs(d.qd - qd), 1e-12);
  }
}

TEST(KalmanDiscretize, VanLoanSatisfiesTheSemigroupPropertyFor13States) {
  Mat13 f, qc;
  model13(f, qc);
  for (const double dt : {0.01, 0.1, 1.0}) {
    const Discrete<13> one = discretize_van_loan<13>(f, qc, dt);
    const Discrete<13> two = discretize_van_loan<13>(f, qc, 2.0 * dt);
    const Mat13 phi2 = one.phi * one.phi;
    const Mat13 qd2 = one.phi * one.qd * one.phi.transpose() + one.qd;
    EXPECT_LT(max_abs(two.phi - phi2), 1e-12 * max_abs(phi2)) << "dt " << dt;
    EXPECT_LT(max_abs(two.qd - qd2), 1e-12 * max_abs(qd2)) << "dt " << dt;
    EXPECT_EQ(Eigen::LLT<Mat13>(one.qd).info(), Eigen::Success);
  }
}

}  // namespace
}  // namespace sumonav::nav
