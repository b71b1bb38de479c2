#include "pci_kernels.hpp"

#include <algorithm>

namespace sumonav::pci::detail {

void correlate(const double* w, const double* x, int max_lag, Eigen::Index n, double* out) {
  const Eigen::Map<const Eigen::VectorXd> wm(w, n);
  const double inv_n = 1.0 / static_cast<double>(n);
  for (int j = 0; j <= max_lag; ++j) {
    const Eigen::Map<const Eigen::VectorXd> xm(x + max_lag - j, n);
    out[j] = wm.dot(xm) * inv_n;
  }
}

void convolve_add(const double* g, const double* x, int max_lag, Eigen::Index n, double* u) {
  // Blocks of outputs small enough to stay in L1 while every tap passes over them.
  constexpr Eigen::Index kBlock = 1024;
  for (Eigen::Index b = 0; b < n; b += kBlock) {
    const Eigen::Index len = std::min(kBlock, n - b);
    double* __restrict ub = u + b;
    for (int j = 0; j <= max_lag; ++j) {
      const double gj = g[j];
      if (gj == 0.0) continue;
      const double* __restrict xb = x + max_lag - j + b;
      for (Eigen::Index i = 0; i < len; ++i) ub[i] += gj * xb[i];
    }
  }
}

void PolyWorkspace::resize(Eigen::Index n, int degree) {
  p.resize(n, degree + 1);
  raw.resize(n);
  basis.resize(degree + 1, degree + 1);
}

PolyFit fit_polynomial(const Eigen::VectorXd& u, const Eigen::VectorXd& target, int degree,
                       PolyWorkspace& ws, Eigen::VectorXd& residual) {
  // A new orthogonal component smaller than this fraction of the vector it came from is
  // treated as zero (rank deficiency), as in rank-revealing Gram-Schmidt.
  constexpr double kDropRatio = 1e-12;
  const Eigen::Index n = u.size();
  const double nd = static_cast<double>(n);
  ws.basis.setZero();
  PolyFit fit;
  fit.mono = Eigen::VectorXd::Zero(degree + 1);

  // Degree 0: p_0 = 1.
  residual = target;
  const double c0 = residual.sum() / nd;
  residual.array() -= c0;
  ws.basis(0, 0) = 1.0;
  fit.mono[0] = c0;

  // Degree 1: p_1 = u - mean(u).
  const double alpha0 = u.sum() / nd;
  ws.p.col(0).setOnes();
  ws.p.col(1) = u.array() - alpha0;
  ws.basis(0, 1) = -alpha0;
  ws.basis(1, 1) = 1.0;
  double norm_prev = nd;
  double norm_raw = u.squaredNorm();

  for (int d = 1; d <= degree; ++d) {
    const double norm_d = ws.p.col(d).squaredNorm();
    if (!(norm_d > kDropRatio * norm_raw)) break;
    const double c = residual.dot(ws.p.col(d)) / norm_d;
    residual.noalias() -= c * ws.p.col(d);
    fit.mono.head(d + 1) += c * ws.basis.col(d).head(d + 1);
    fit.degree_used = d;
    if (d == degree) break;
    // p_{d+1} = (u - alpha_d) p_d - beta_d p_{d-1}
    ws.raw = u.cwiseProduct(ws.p.col(d));
    const double alpha = ws.raw.dot(ws.p.col(d)) / norm_d;
    const double beta = norm_d / norm_prev;
    norm_raw = ws.raw.squaredNorm();
    ws.p.col(d + 1) = ws.raw - alpha * ws.p.col(d) - beta * ws.p.col(d - 1);
    ws.basis.col(d + 1).setZero();
    ws.basis.col(d + 1).segment(1, d + 1) = ws.basis.col(d).head(d + 1);
    ws.basis.col(d + 1).head(d + 1) -= alpha * ws.basis.col(d).head(d + 1);
    ws.basis.col(d + 1).head(d) -= beta * ws.basis.col(d - 1).head(d);
    norm_prev = norm_d;
  }
  return fit;
}

}  // namespace sumonav::pci::detail
