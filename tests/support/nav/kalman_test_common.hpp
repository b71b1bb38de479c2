#pragma once
// Shared by the kalman_*_test.cpp files of nav_kf_tests (the error-state Kalman filter core,
// nav/include/sumonav/nav/kalman.hpp): the allocation counters and a few closed-form models.
//
// Allocation checks: every Eigen heap allocation is counted (Eigen's own run-time no-malloc
// check, with eigen_assert routed to a counter), and so is every operator new of the whole
// program (replaced in kalman_allocation_test.cpp). Eigen must see the same eigen_assert and
// EIGEN_RUNTIME_NO_MALLOC in every translation unit of the program (its inline functions would
// otherwise differ between them), so every file of the suite includes this header first.
#ifdef EIGEN_CORE_H
#error "kalman_test_common.hpp must be included before any Eigen header"
#endif

#include <cstddef>
namespace kf_test {
inline int eigen_assert_failures = 0;
inline std::size_t new_calls = 0;
}  // namespace kf_test
#define eigen_assert(x)                           \
  do {                                            \
    if (!(x)) ++::kf_test::eigen_assert_failures; \
  } while (false)
#define EIGEN_RUNTIME_NO_MALLOC

#include <Eigen/Core>

#include "sumonav/core/rng.hpp"

namespace sumonav::nav::test {

using Mat2 = Eigen::Matrix<double, 2, 2>;
using Vec2 = Eigen::Matrix<double, 2, 1>;
using Row2 = Eigen::Matrix<double, 1, 2>;

inline double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// Double integrator with white acceleration of PSD q: the closed forms of Van Loan's integrals.
inline Mat2 double_integrator_f() { return (Mat2() << 0.0, 1.0, 0.0, 0.0).finished(); }
inline Mat2 double_integrator_qc(double q) { return (Mat2() << 0.0, 0.0, 0.0, q).finished(); }
inline Mat2 double_integrator_phi(double dt) { return (Mat2() << 1.0, dt, 0.0, 1.0).finished(); }
inline Mat2 double_integrator_qd(double q, double dt) {
  return (Mat2() << q * dt * dt * dt / 3.0, q * dt * dt / 2.0, q * dt * dt / 2.0, q * dt).finished();
}

using Mat13 = Eigen::Matrix<double, 13, 13>;

// A 13-state model with navigation-like structure: kinematic couplings, Gauss-Markov sensor
// errors, small random cross terms (seeded). Norm of F ~ 1.5 [1/s].
inline void model13(Mat13& f, Mat13& qc) {
  RngStream rng(1307);
  f.setZero();
  for (int i = 0; i < 13; ++i) {
    for (int j = 0; j < 13; ++j) f(i, j) = 0.05 * rng.normal();
  }
  for (int i = 0; i < 3; ++i) f(i, i + 3) = 1.0;            // position <- velocity
  for (int i = 7; i < 13; ++i) f(i, i) = -1.0 / (2.0 + i);  // Gauss-Markov states
  Eigen::Matrix<double, 13, 13> g;
  for (int i = 0; i < 13; ++i) {
    for (int j = 0; j < 13; ++j) g(i, j) = 0.1 * rng.normal();
  }
  qc = g * g.transpose();
  for (int i = 0; i < 13; ++i) qc(i, i) += 0.01 * (1.0 + i);
}

}  // namespace sumonav::nav::test
