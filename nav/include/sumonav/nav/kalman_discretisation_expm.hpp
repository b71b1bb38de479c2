#pragma once
// Matrix-exponential discretisation of the continuous error model dx/dt = F x + G w,
// E[w w^T] = Q delta(t), for the Kalman filter core (kalman.hpp): exact to rounding (Van Loan)
// or as a truncated Taylor series with error bounds. The filters propagate with the first-order
// form in kalman.hpp; these are the references that tests and benchmarks compare it against
// (docs/kalman.md). They live apart so that the filters' translation units do not parse Eigen's
// MatrixFunctions module (about 20,000 preprocessed lines each).

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <limits>
#include <string>

#include "sumonav/core/errors.hpp"
#include "sumonav/nav/kalman.hpp"

namespace sumonav::nav {

/// Van Loan (1978): with C = [[-F, Qc], [0, F^T]] dt (2N x 2N) and E = exp(C) =
/// [[E11, E12], [0, E22]]: phi = E22^T, qd = phi E12 (then symmetrised). The exponential is
/// Eigen's scaling-and-squaring Pade approximant (Higham 2005; backward error <= unit
/// roundoff in exact arithmetic on the scaled matrix). Fixed-size, allocation-free.
/// `qc` = G Q G^T [state unit^2 / s]; dt > 0 [s]. Throws DataError for non-finite input.
template <int N>
Discrete<N> discretize_van_loan(const Eigen::Matrix<double, N, N>& f, const Eigen::Matrix<double, N, N>& qc,
                                double dt) {
  detail::check_inputs<N>(f, qc, dt);
  Eigen::Matrix<double, 2 * N, 2 * N> c;
  c.template topLeftCorner<N, N>() = -f * dt;
  c.template topRightCorner<N, N>() = qc * dt;
  c.template bottomLeftCorner<N, N>().setZero();
  c.template bottomRightCorner<N, N>() = f.transpose() * dt;
  const Eigen::Matrix<double, 2 * N, 2 * N> e = c.exp();
  Discrete<N> d;
  d.phi = e.template bottomRightCorner<N, N>().transpose();
  d.qd.noalias() = d.phi * e.template topRightCorner<N, N>();
  detail::symmetrize<N>(d.qd);
  return d;
}

/// Truncated Taylor series of order K >= 1 (K terms beyond the identity / first term):
///   phi = sum_{k=0..K} (F dt)^k / k!,
///   qd  = sum_{k=0..K-1} L^k(Qc) dt^{k+1} / (k+1)!,  L(X) = F X + X F^T.
/// Bounds on the truncation error in the Frobenius norm, with a = ||F||_F dt, b = 2a
/// (valid while a < K + 2 resp. b < K + 2; +inf otherwise):
///   ||phi - phi_K|| <= a^{K+1} / (K+1)! / (1 - a / (K+2))           (for ||.|| of the tail)
///   ||qd - qd_K||   <= ||Qc||_F dt b^K / (K+1)! / (1 - b / (K+2))
/// The bounds are returned in phi_error_bound / qd_error_bound. Cost: 3K N x N products.
template <int N>
struct TaylorDiscrete : Discrete<N> {
  double phi_error_bound = 0.0;  ///< Frobenius-norm bound on the phi truncation error
  double qd_error_bound = 0.0;   ///< Frobenius-norm bound on the qd truncation error
};

template <int N>
TaylorDiscrete<N> discretize_taylor(const Eigen::Matrix<double, N, N>& f, const Eigen::Matrix<double, N, N>& qc,
                                    double dt, int order) {
  detail::check_inputs<N>(f, qc, dt);
  if (order < 1 || order > 20) {
    throw ConfigError("discretize_taylor", "order must be in [1, 20], got " + std::to_string(order));
  }
  using Mat = Eigen::Matrix<double, N, N>;
  const Mat fdt = f * dt;
  TaylorDiscrete<N> d;
  Mat term_phi = Mat::Identity();
  d.phi = Mat::Identity();
  Mat lk = qc * dt;  // L^k(Qc) dt^{k+1} / (k+1)!, built recursively
  d.qd = lk;
  Mat tmp;
  for (int k = 1; k <= order; ++k) {
    tmp.noalias() = term_phi * fdt;
    term_phi = tmp / static_cast<double>(k);
    d.phi += term_phi;
    if (k < order) {
      tmp.noalias() = fdt * lk;
      tmp.noalias() += lk * fdt.transpose();
      lk = tmp / static_cast<double>(k + 1);
      d.qd += lk;
    }
  }
  detail::symmetrize<N>(d.qd);
  const double kd = static_cast<double>(order);
  const double a = fdt.norm();
  const double b = 2.0 * a;
  double fact = 1.0;  // (K+1)!
  for (int k = 2; k <= order + 1; ++k) fact *= static_cast<double>(k);
  const double inf = std::numeric_limits<double>::infinity();
  d.phi_error_bound = a < kd + 2.0 ? std::pow(a, kd + 1.0) / fact / (1.0 - a / (kd + 2.0)) : inf;
  d.qd_error_bound = b < kd + 2.0 ? qc.norm() * dt * std::pow(b, kd) / fact / (1.0 - b / (kd + 2.0)) : inf;
  return d;
}

}  // namespace sumonav::nav
