#pragma once
// Inner loops of PCI candidate evaluation (internal to nav/pci). Signals are standardised
// channel vectors of length T + 1; the N = T - R + 1 usable outputs are rows R .. T, stored
// from index 0.

#include <Eigen/Core>

namespace sumonav::pci::detail {

/// out[j] = (1/N) sum_i w[i] x[R + i - j] for j = 0 .. R: the cross-correlation of a weighted
/// residual w (length N) with input x (length N + R), seed eqs. 4-6.
void correlate(const double* w, const double* x, int max_lag, Eigen::Index n, double* out);

/// u[i] += sum_j g[j] x[R + i - j] for i = 0 .. N-1 (seed eq. 8), cache-blocked.
void convolve_add(const double* g, const double* x, int max_lag, Eigen::Index n, double* u);

/// Least-squares polynomial of degree <= D in u fitted to `target`, through polynomials
/// orthogonal on the samples of u (Stieltjes three-term recurrence; the residual is projected
/// degree by degree, modified-Gram-Schmidt style). Equivalent to a QR solve of the Vandermonde
/// system, never forms its normal equations. Degrees whose orthogonal component vanishes (u
/// takes too few distinct values) get coefficient 0.
struct PolyFit {
  Eigen::VectorXd mono;  ///< a_0 .. a_D, monomial coefficients in u
  int degree_used = 0;   ///< highest degree with a non-degenerate orthogonal polynomial
};

/// Workspace reused across candidates so the fit allocates nothing per candidate.
struct PolyWorkspace {
  Eigen::MatrixXd p;      ///< N x (D + 1) orthogonal polynomial values (column 0, p_0 = 1, unused)
  Eigen::VectorXd raw;    ///< N
  Eigen::MatrixXd basis;  ///< (D + 1) x (D + 1) monomial coefficients of each p_d
  void resize(Eigen::Index n, int degree);
};

/// Fits the polynomial; on return `residual` holds target - poly(u).
PolyFit fit_polynomial(const Eigen::VectorXd& u, const Eigen::VectorXd& target, int degree, PolyWorkspace& ws,
                       Eigen::VectorXd& residual);

}  // namespace sumonav::pci::detail
