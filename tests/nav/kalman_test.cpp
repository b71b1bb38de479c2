// Tests of the generic error-state Kalman filter core (nav/include/sumonav/nav/kalman.hpp).

// Allocation checks: every Eigen heap allocation in this translation unit is counted (Eigen's
// own run-time no-malloc check, with eigen_assert routed to a counter), and so is every
// operator new of the whole program. Both must come before any Eigen include.
#include <cstddef>
namespace kf_test {
inline int eigen_assert_failures = 0;
}
#define eigen_assert(x)                                   \
  do {                                                    \
    if (!(x)) ++::kf_test::eigen_assert_failures;         \
  } while (false)
#define EIGEN_RUNTIME_NO_MALLOC

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "sumonav/core/chi_square.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/nav/kalman.hpp"
#include "sumonav/nav/kalman_discretisation_expm.hpp"

namespace kf_test {
inline std::size_t new_calls = 0;
}

// GCC's -Wmismatched-new-delete cannot see that these replacements pair malloc with free.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++kf_test::new_calls;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace sumonav::nav {
namespace {

using kf_test::eigen_assert_failures;
using kf_test::new_calls;

using Mat2 = Eigen::Matrix<double, 2, 2>;
using Vec2 = Eigen::Matrix<double, 2, 1>;
using Row2 = Eigen::Matrix<double, 1, 2>;

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// Double integrator with white acceleration of PSD q: the closed forms of Van Loan's integrals.
Mat2 double_integrator_f() { return (Mat2() << 0.0, 1.0, 0.0, 0.0).finished(); }
Mat2 double_integrator_qc(double q) { return (Mat2() << 0.0, 0.0, 0.0, q).finished(); }
Mat2 double_integrator_phi(double dt) { return (Mat2() << 1.0, dt, 0.0, 1.0).finished(); }
Mat2 double_integrator_qd(double q, double dt) {
  return (Mat2() << q * dt * dt * dt / 3.0, q * dt * dt / 2.0, q * dt * dt / 2.0, q * dt)
      .finished();
}

// Structure-preserving doubling algorithm (Chu, Fan & Lin 2005) for the filter's discrete
// algebraic Riccati equation  P = A P A^T - A P H^T (H P H^T + R)^-1 H P A^T + Q  (prior
// covariance), written as the dual control DARE with A -> A^T, B -> H^T. Independent of the
// filter code: no gain, no Joseph form, quadratic convergence.
template <int N, int M>
Eigen::Matrix<double, N, N> dare_sda(const Eigen::Matrix<double, N, N>& a,
                                     const Eigen::Matrix<double, M, N>& h,
                                     const Eigen::Matrix<double, M, M>& r,
                                     const Eigen::Matrix<double, N, N>& q) {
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

// ------------------------------------------------------------------------------------------
// Steady state vs the Riccati equation
// ------------------------------------------------------------------------------------------

TEST(KalmanSteadyState, ConstantVelocityTrackerMatchesDareSolution) {
  const double dt = 0.1;
  const double q = 0.5;    // white-acceleration PSD [m^2/s^3]
  const double r = 4.0;    // position variance [m^2]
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
  const Mat2 x = dare_sda<2, 1>(double_integrator_phi(dt), h,
                                Eigen::Matrix<double, 1, 1>::Constant(r),
                                double_integrator_qd(q, dt));
  // The SDA solution solves the DARE itself (residual), and the filter converged to it.
  const Mat2 s_inv_term = x * h.transpose() * (1.0 / (h * x * h.transpose() + Eigen::Matrix<double, 1, 1>::Constant(r))(0)) * h * x;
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
        -(lambda * lambda + 8.0 * lambda - (lambda + 4.0) * std::sqrt(lambda * lambda + 8.0 * lambda)) /
        8.0;
    const double beta = 2.0 * (2.0 - alpha) - 4.0 * std::sqrt(1.0 - alpha);
    const double p11 = alpha * sv * sv;
    const double p12 = beta * sv * sv / dt;
    const double p22 = beta * (alpha - beta / 2.0) / (1.0 - alpha) * sv * sv / (dt * dt);
    EXPECT_NEAR(kf.P()(0, 0), p11, 1e-9 * p11) << "dt " << dt;
    EXPECT_NEAR(kf.P()(0, 1), p12, 1e-9 * p12) << "dt " << dt;
    EXPECT_NEAR(kf.P()(1, 1), p22, 1e-9 * p22) << "dt " << dt;
  }
}

// ------------------------------------------------------------------------------------------
// Joseph form
// ------------------------------------------------------------------------------------------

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
  std::printf("[ figures  ] %d near-singular cases (%d excluded): simple form indefinite %d, "
              "asymmetric %d; Joseph failures %d\n",
              cases, excluded, simple_indefinite, simple_asymmetric, joseph_failures);
  EXPECT_LE(excluded, cases / 100);
  EXPECT_GE(simple_indefinite, cases / 100);
  EXPECT_GE(simple_asymmetric, cases / 2);
  EXPECT_EQ(joseph_failures, 0);
}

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

// ------------------------------------------------------------------------------------------
// Discretisation
// ------------------------------------------------------------------------------------------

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
    qd << std::pow(t, 5) / 20, std::pow(t, 4) / 8, std::pow(t, 3) / 6, std::pow(t, 4) / 8,
        std::pow(t, 3) / 3, t * t / 2, std::pow(t, 3) / 6, t * t / 2, t;
    qd *= 1.5;
    Mat3 phi;
    phi << 1, t, t * t / 2, 0, 1, t, 0, 0, 1;
    EXPECT_LT(max_abs(d.phi - phi), 1e-12);
    EXPECT_LT(max_abs(d.qd - qd), 1e-12);
  }
}

using Mat13 = Eigen::Matrix<double, 13, 13>;

// A 13-state model with navigation-like structure: kinematic couplings, Gauss-Markov sensor
// errors, small random cross terms (seeded). Norm of F ~ 1.5 [1/s].
void model13(Mat13& f, Mat13& qc) {
  RngStream rng(1307);
  f.setZero();
  for (int i = 0; i < 13; ++i) {
    for (int j = 0; j < 13; ++j) f(i, j) = 0.05 * rng.normal();
  }
  for (int i = 0; i < 3; ++i) f(i, i + 3) = 1.0;                 // position <- velocity
  for (int i = 7; i < 13; ++i) f(i, i) = -1.0 / (2.0 + i);       // Gauss-Markov states
  Eigen::Matrix<double, 13, 13> g;
  for (int i = 0; i < 13; ++i) {
    for (int j = 0; j < 13; ++j) g(i, j) = 0.1 * rng.normal();
  }
  qc = g * g.transpose();
  for (int i = 0; i < 13; ++i) qc(i, i) += 0.01 * (1.0 + i);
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
  std::printf("[ figures  ] 13-state, dt 0.1 s: relative Frobenius error phi %.3e, qd %.3e, "
              "qd trapezoidal %.3e\n", e_phi[0], e_qd[0], e_qd_trap[0]);
  // Relative errors: phi O(dt^2) (ratio 4), qd O(dt) (ratio 2) plain, O(dt^2) (ratio 4) trapezoidal.
  EXPECT_NEAR(e_phi[0] / e_phi[1], 4.0, 0.4);
  EXPECT_NEAR(e_qd[0] / e_qd[1], 2.0, 0.2);
  EXPECT_NEAR(e_qd_trap[0] / e_qd_trap[1], 4.0, 0.4);
  EXPECT_LT(e_qd_trap[0], e_qd[0]);
}

// ------------------------------------------------------------------------------------------
// Statistical consistency (NEES / NIS)
// ------------------------------------------------------------------------------------------

using Mat3 = Eigen::Matrix<double, 3, 3>;
using Vec3 = Eigen::Matrix<double, 3, 1>;

struct ConsistencyResult {
  std::vector<double> nees_sum;      // per check epoch, summed over runs (dof 3 * runs)
  std::vector<double> nis_vec_sum;   // per vector-update epoch (dof 2 * runs)
  std::vector<double> nis_scal_sum;  // per scalar-update pair epoch (dof 2 * runs: 2 scalars)
};

// States: position [m], velocity [m/s], Gauss-Markov sensor bias [m]. Truth follows the
// filter's own model exactly. 10 Hz prediction, 1 Hz GNSS-like measurement of (p + b, v):
// even seconds as one 2-vector update, odd seconds as two sequential scalar updates without
// feedback in between (exercises nu = innovation - H x). Closed loop: after each epoch the
// owner feeds take_error() back into its nominal state.
ConsistencyResult run_consistency(int runs, double filter_q_scale) {
  const double dt = 0.1;
  const double tau = 20.0;
  Mat3 f = Mat3::Zero();
  f(0, 1) = 1.0;
  f(2, 2) = -1.0 / tau;
  Mat3 qc = Mat3::Zero();
  qc(1, 1) = 0.04;                       // white acceleration PSD
  qc(2, 2) = 2.0 * 1.5 * 1.5 / tau;      // bias sigma 1.5 m
  const Discrete<3> truth_model = discretize_van_loan<3>(f, qc, dt);
  const Discrete<3> filter_model = discretize_van_loan<3>(f, qc * filter_q_scale, dt);
  const Mat3 qd_chol = Eigen::LLT<Mat3>(truth_model.qd).matrixL();
  const Vec3 p0_sd(5.0, 1.0, 1.5);
  const Mat3 p0 = p0_sd.cwiseAbs2().asDiagonal();
  Eigen::Matrix<double, 2, 3> h;
  h << 1.0, 0.0, 1.0, 0.0, 1.0, 0.0;
  const Vec2 r_sd(2.0, 0.1);
  const Mat2 r = r_sd.cwiseAbs2().asDiagonal();
  const GateConfig gate = GateConfig::disabled();  // consistency must not be helped by gating

  const int steps = 1000;  // 100 s
  const std::vector<int> check_steps = {10, 50, 200, 500, 1000};
  ConsistencyResult out;
  out.nees_sum.assign(check_steps.size(), 0.0);
  out.nis_vec_sum.assign(50, 0.0);
  out.nis_scal_sum.assign(50, 0.0);
  for (int run = 0; run < runs; ++run) {
    RngStream rng = RngStream::derive(77, static_cast<std::uint64_t>(run), 0, "kf-consistency");
    Vec3 truth;
    for (int i = 0; i < 3; ++i) truth(i) = p0_sd(i) * rng.normal();
    Vec3 nominal = Vec3::Zero();
    ErrorStateKf<3> kf(p0);
    std::size_t check = 0;
    int vec_epoch = 0;
    int scal_epoch = 0;
    for (int k = 1; k <= steps; ++k) {
      Vec3 w;
      for (int i = 0; i < 3; ++i) w(i) = rng.normal();
      const Vec3 truth_next = truth_model.phi * truth + qd_chol * w;
      truth = truth_next;
      const Vec3 nominal_next = filter_model.phi * nominal;
      nominal = nominal_next;
      kf.set_time(k * dt);
      kf.predict(filter_model);
      if (k % 10 == 0) {
        const Vec2 z = h * truth + Vec2(r_sd(0) * rng.normal(), r_sd(1) * rng.normal());
        const Vec2 innovation = z - h * nominal;
        if ((k / 10) % 2 == 0) {
          const UpdateRecord rec = kf.update<2>(h, innovation, r, gate, "pv");
          out.nis_vec_sum[static_cast<std::size_t>(vec_epoch++)] += rec.nis;
        } else {
          const UpdateRecord a = kf.update_scalar(h.row(0), innovation(0), r(0, 0), gate, "p");
          const UpdateRecord b = kf.update_scalar(h.row(1), innovation(1), r(1, 1), gate, "v");
          out.nis_scal_sum[static_cast<std::size_t>(scal_epoch++)] += a.nis + b.nis;
        }
        nominal += kf.take_error();
        EXPECT_EQ(kf.x().squaredNorm(), 0.0);
      }
      if (check < check_steps.size() && k == check_steps[check]) {
        const Vec3 e = truth - nominal;
        out.nees_sum[check++] += e.dot(Eigen::LLT<Mat3>(kf.P()).solve(e));
      }
    }
  }
  return out;
}

struct Interval {
  double lo, hi;
};
Interval chi2_interval95(double dof) {
  return {chi_square_quantile_upper(0.975, dof), chi_square_quantile_upper(0.025, dof)};
}

TEST(KalmanConsistency, NeesAndNisInsideChiSquareBoundsOver200Runs) {
  const int runs = 200;
  const ConsistencyResult res = run_consistency(runs, 1.0);
  const Interval nees = chi2_interval95(3.0 * runs);
  for (std::size_t i = 0; i < res.nees_sum.size(); ++i) {
    EXPECT_GT(res.nees_sum[i], nees.lo) << "check " << i;
    EXPECT_LT(res.nees_sum[i], nees.hi) << "check " << i;
  }
  std::printf("[ figures  ] average NEES per run at checks: %.3f %.3f %.3f %.3f %.3f "
              "(3 dof, 95%% band [%.3f, %.3f])\n",
              res.nees_sum[0] / runs, res.nees_sum[1] / runs, res.nees_sum[2] / runs,
              res.nees_sum[3] / runs, res.nees_sum[4] / runs, nees.lo / runs, nees.hi / runs);
  // NIS: each epoch's sum over runs ~ chi2(2 runs). 100 epochs tested at 95 %; allow the few
  // expected excursions (binomial(100, 0.05): P(> 12) < 0.003), and check the pooled total.
  const Interval nis = chi2_interval95(2.0 * runs);
  int outside = 0;
  double total = 0.0;
  for (const std::vector<double>* v : {&res.nis_vec_sum, &res.nis_scal_sum}) {
    for (const double s : *v) {
      outside += (s < nis.lo || s > nis.hi) ? 1 : 0;
      total += s;
    }
  }
  EXPECT_LE(outside, 12);
  const Interval pooled = chi2_interval95(2.0 * runs * 100.0);
  EXPECT_GT(total, pooled.lo);
  EXPECT_LT(total, pooled.hi);
  std::printf("[ figures  ] NIS: %d of 100 epochs outside the 95%% band; pooled average "
              "%.4f per 2 dof (band [%.4f, %.4f])\n",
              outside, total / (runs * 100.0), pooled.lo / (runs * 100.0),
              pooled.hi / (runs * 100.0));
}

// Power of the test above: an overconfident filter (Q / 10) and a pessimistic one (Q x 10)
// are both detected.
TEST(KalmanConsistency, MisTunedFiltersAreDetected) {
  const int runs = 200;
  const Interval nees = chi2_interval95(3.0 * runs);
  const ConsistencyResult over = run_consistency(runs, 0.1);
  const ConsistencyResult under = run_consistency(runs, 10.0);
  EXPECT_GT(over.nees_sum.back(), nees.hi);
  EXPECT_LT(under.nees_sum.back(), nees.lo);
}

// ------------------------------------------------------------------------------------------
// Gating, records, feedback
// ------------------------------------------------------------------------------------------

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
  EXPECT_THROW((void)kf.update<2>(h, Vec2::Zero(), r, GateConfig::chi_square(0.99, 1), "pv"),
               ConfigError);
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

// ------------------------------------------------------------------------------------------
// Guards
// ------------------------------------------------------------------------------------------

template <typename F>
std::string data_error(F&& f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  return "no DataError";
}

TEST(KalmanGuards, NonFiniteInputsThrowDataErrorAndLeaveTheFilterUntouched) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ErrorStateKf<2> kf(Mat2::Identity());
  const Mat2 p = kf.P();
  const GateConfig g = GateConfig::disabled();
  std::string m = data_error([&] { (void)kf.update_scalar(Row2(1, 0), nan, 1.0, g, "gnss_pos"); });
  EXPECT_NE(m.find("gnss_pos"), std::string::npos) << m;
  EXPECT_NE(m.find("innovation"), std::string::npos) << m;
  m = data_error([&] { (void)kf.update_scalar(Row2(inf, 0), 1.0, 1.0, g, "z"); });
  EXPECT_NE(m.find("h(0, 0)"), std::string::npos) << m;
  m = data_error([&] { (void)kf.update_scalar(Row2(1, 0), 1.0, nan, g, "z"); });
  EXPECT_NE(m.find("r is not finite"), std::string::npos) << m;
  m = data_error([&] { (void)kf.update_scalar(Row2(1, 0), 1.0, -1.0, g, "z"); });
  EXPECT_NE(m.find("r must be > 0"), std::string::npos) << m;
  m = data_error([&] { (void)kf.update<2>(Mat2::Identity(), Vec2(0, nan), Mat2::Identity(), g, "pv"); });
  EXPECT_NE(m.find("innovation(1, 0)"), std::string::npos) << m;
  Mat2 bad = Mat2::Identity();
  bad(1, 0) = nan;
  m = data_error([&] { kf.predict(bad, Mat2::Identity()); });
  EXPECT_NE(m.find("phi(1, 0)"), std::string::npos) << m;
  m = data_error([&] { kf.predict(Mat2::Identity(), bad); });
  EXPECT_NE(m.find("qd(1, 0)"), std::string::npos) << m;
  m = data_error([&] { (void)discretize_van_loan<2>(bad, Mat2::Identity(), 0.1); });
  EXPECT_NE(m.find("F(1, 0)"), std::string::npos) << m;
  m = data_error([&] { (void)discretize_first_order<2>(Mat2::Identity(), Mat2::Identity(), nan, false); });
  EXPECT_NE(m.find("dt"), std::string::npos) << m;
  EXPECT_THROW(ErrorStateKf<2>{bad}, DataError);
  EXPECT_EQ(kf.P(), p);
  EXPECT_EQ(kf.x(), Vec2::Zero());
}

TEST(KalmanGuards, LossOfPositiveDefinitenessThrowsAndIsNeverRepaired) {
  ErrorStateKf<2> kf(Mat2::Identity());
  Mat2 qd = Mat2::Zero();
  qd(1, 1) = -2.0;  // drives P(1, 1) to -1
  try {
    kf.predict(Mat2::Identity(), qd);
    ADD_FAILURE() << "no FilterError";
  } catch (const FilterError& e) {
    EXPECT_NE(std::string(e.what()).find("P(1, 1) = -1"), std::string::npos) << e.what();
  }
  EXPECT_EQ(kf.P(), Mat2::Identity());  // untouched: neither repaired nor half-updated
  // Positive diagonal but indefinite (eigenvalues 3 and -1): only the Cholesky check sees it.
  const Mat2 coupling = (Mat2() << 0.0, 2.0, 2.0, 0.0).finished();
  ErrorStateKf<2> diag_only(Mat2::Identity());
  EXPECT_NO_THROW(diag_only.predict(Mat2::Identity(), coupling));
  ErrorStateKf<2> chol(Mat2::Identity());
  chol.set_covariance_check(CovarianceCheck::cholesky);
  EXPECT_THROW(chol.predict(Mat2::Identity(), coupling), FilterError);
  EXPECT_EQ(chol.P(), Mat2::Identity());
  EXPECT_THROW(ErrorStateKf<2>(Mat2::Zero()), FilterError);
  EXPECT_THROW(ErrorStateKf<2>((Mat2() << 1.0, 0.5, 0.4, 1.0).finished()), FilterError);
}

// ------------------------------------------------------------------------------------------
// Allocation-free hot path
// ------------------------------------------------------------------------------------------

TEST(KalmanAllocation, PredictUpdateAndDiscretizeNeverAllocate) {
  Mat13 f, qc;
  model13(f, qc);
  ErrorStateKf<13> kf(Mat13::Identity());
  UpdateRecordRing<64> ring;
  kf.set_sink(&ring);
  const GateConfig gate1 = GateConfig::chi_square(0.999, 1);
  const GateConfig gate3 = GateConfig::chi_square(0.999, 3);
  Eigen::Matrix<double, 1, 13> h = Eigen::Matrix<double, 1, 13>::Zero();
  h(0) = 1.0;
  h(6) = 1.0;
  Eigen::Matrix<double, 3, 13> h3 = Eigen::Matrix<double, 3, 13>::Zero();
  h3(0, 0) = h3(1, 1) = h3(2, 2) = 1.0;
  const Eigen::Matrix<double, 3, 3> r3 = Eigen::Matrix<double, 3, 3>::Identity();

  // The detectors work: a dynamic Eigen matrix and a std::vector are both seen.
  Eigen::internal::set_is_malloc_allowed(false);
  const int eigen_before_probe = eigen_assert_failures;
  const std::size_t new_before_probe = new_calls;
  {
    Eigen::MatrixXd dyn(13, 13);
    dyn.setZero();
    std::vector<double> v(3);
    EXPECT_EQ(v.size(), 3U);
  }
  EXPECT_GT(eigen_assert_failures, eigen_before_probe);
  EXPECT_GT(new_calls, new_before_probe);

  const int eigen_before = eigen_assert_failures;
  const std::size_t new_before = new_calls;
  double sink = 0.0;
  for (int k = 0; k < 20; ++k) {
    const Discrete<13> vl = discretize_van_loan<13>(f, qc, 0.1);
    const Discrete<13> fo = discretize_first_order<13>(f, qc, 0.1, true);
    const TaylorDiscrete<13> ty = discretize_taylor<13>(f, qc, 0.1, 3);
    sink += fo.qd(0, 0) + ty.qd(0, 0);
    kf.predict(vl);
    const UpdateRecord a = kf.update_scalar(h, 0.5, 2.0, gate1, "pr", k);
    const UpdateRecord b = kf.update<3>(h3, Eigen::Matrix<double, 3, 1>::Constant(0.1), r3, gate3, "pos");
    sink += a.nis + b.nis;
    sink += kf.take_error()(0);
  }
  const int eigen_after = eigen_assert_failures;
  const std::size_t new_after = new_calls;
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(eigen_after, eigen_before);
  EXPECT_EQ(new_after, new_before);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(ring.total(), 40U);
}

}  // namespace
}  // namespace sumonav::nav
