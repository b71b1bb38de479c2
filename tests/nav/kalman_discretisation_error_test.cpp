// The error of the cheaper discretisations against Van Loan: the Taylor series within its own
// bound, the first-order form quantified (nav/include/sumonav/nav/kalman.hpp,
// kalman_discretisation_expm.hpp).

#include "kalman_test_common.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdio>

#include "sumonav/nav/kalman.hpp"
#include "sumonav/nav/kalman_discretisation_expm.hpp"

namespace sumonav::nav {
namespace {

using test::double_integrator_f;
using test::double_integrator_phi;
using test::double_integrator_qc;
using test::double_integrator_qd;
using test::Mat13;
using test::Mat2;
using test::max_abs;
using test::model13;

TEST(KalmanDiscretize, TaylorSeriesErrorIsWithinItsBound) {
  Mat13 f, qc;
  model13(f, qc);
  for (const double dt : {0.01, 0.1}) {
    const Discrete<13> ref = discretize_van_loan<13>(f, qc, dt);
    for (const int order : {1, 2, 3, 4}) {
      const TaylorDiscrete<13> t = discretize_taylor<13>(f, qc, dt, order);
      const double e_phi = (t.phi - ref.phi).norm();
      const double e_qd = (t.qd - ref.qd).norm();
      EXPECT_LE(e_phi, t.phi_error_bound + 1e-15) << "dt " << dt << " order " << order;
      EXPECT_LE(e_qd, t.qd_error_bound + 1e-17) << "dt " << dt << " order " << order;
      // The bound is not vacuous: within four orders of magnitude of the error when the
      // error is above rounding.
      if (e_phi > 1e-13) {
        EXPECT_LT(t.phi_error_bound, 1e4 * e_phi);
      }
    }
  }
  // Order 1 is exactly the plain first-order method.
  const TaylorDiscrete<13> t1 = discretize_taylor<13>(f, qc, 0.1, 1);
  const Discrete<13> fo = discretize_first_order<13>(f, qc, 0.1, false);
  EXPECT_LT(max_abs(t1.phi - fo.phi), 1e-15);
  EXPECT_LT(max_abs(t1.qd - fo.qd), 1e-15);
}

// The cheap option's error, quantified: for the double integrator the differences are known
// in closed form; for the 13-state model the local error orders are measured (halving dt
// divides the error by 2^(order+1)).
TEST(KalmanDiscretize, FirstOrderErrorIsQuantified) {
  const double q = 1.0;
  const double dt = 0.1;
  const Discrete<2> plain = discretize_first_order<2>(double_integrator_f(), double_integrator_qc(q), dt, false);
  const Discrete<2> trap = discretize_first_order<2>(double_integrator_f(), double_integrator_qc(q), dt, true);
  const Mat2 exact = double_integrator_qd(q, dt);
  // phi = I + F dt is exact for a nilpotent F.
  EXPECT_LT(max_abs(plain.phi - double_integrator_phi(dt)), 1e-15);
  // Plain: misses q dt^3/3 and q dt^2/2. Trapezoidal: q dt^3/2 instead of q dt^3/3.
  EXPECT_NEAR(exact(0, 0) - plain.qd(0, 0), q * dt * dt * dt / 3.0, 1e-15);
  EXPECT_NEAR(exact(0, 1) - plain.qd(0, 1), q * dt * dt / 2.0, 1e-15);
  EXPECT_NEAR(trap.qd(0, 0) - exact(0, 0), q * dt * dt * dt / 6.0, 1e-15);
  EXPECT_NEAR(trap.qd(0, 1) - exact(0, 1), 0.0, 1e-15);

  Mat13 f, qc;
  model13(f, qc);
  std::array<double, 2> e_phi{}, e_qd{}, e_qd_trap{};
  for (std::size_t i = 0; i < 2; ++i) {
    const double h = i == 0 ? 0.1 : 0.05;
    const Discrete<13> ref = discretize_van_loan<13>(f, qc, h);
    const Discrete<13> p = discretize_first_order<13>(f, qc, h, false);
    const Discrete<13> t = discretize_first_order<13>(f, qc, h, true);
    e_phi[i] = (p.phi - ref.phi).norm() / ref.phi.norm();
    e_qd[i] = (p.qd - ref.qd).norm() / ref.qd.norm();
    e_qd_trap[i] = (t.qd - ref.qd).norm() / ref.qd.norm();
  }
  std::printf(
      "[ figures  ] 13-state, dt 0.1 s: relative Frobenius error phi %.3e, qd %.3e, "
      "qd trapezoidal %.3e\n",
      e_phi[0], e_qd[0], e_qd_trap[0]);
  // Relative errors: phi O(dt^2) (ratio 4), qd O(dt) (ratio 2) plain, O(dt^2) (ratio 4) trapezoidal.
  EXPECT_NEAR(e_phi[0] / e_phi[1], 4.0, 0.4);
  EXPECT_NEAR(e_qd[0] / e_qd[1], 2.0, 0.2);
  EXPECT_NEAR(e_qd_trap[0] / e_qd_trap[1], 4.0, 0.4);
  EXPECT_LT(e_qd_trap[0], e_qd[0]);
}

}  // namespace
}  // namespace sumonav::nav
