#include "pci_kernels.hpp"

#include <algorithm>

namespace sumonav::pci::detail {

void correlate(const double* w, const double* x, int max_lag, Eigen::Index n, double* out) {
  // Four lags at a time, so each w[i] is loaded once for four products; the simd reduction
  // fixes one summation order per build, so results stay deterministic.
  const double inv_n = 1.0 / static_cast<double>(n);
  int j = 0;
  for (; j + 3 <= max_lag; j += 4) {
    const double* x0 = x + max_lag - j;
    const double* x1 = x0 - 1;
    const double* x2 = x0 - 2;
    const double* x3 = x0 - 3;
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
#pragma omp simd reduction(+ : a0, a1, a2, a3)
    for (Eigen::Index i = 0; i < n; ++i) {
      const double wi = w[i];
      a0 += wi * x0[i];
      a1 += wi * x1[i];
      a2 += wi * x2[i];
      a3 += wi * x3[i];
    }
    out[j] = a0 * inv_n;
    out[j + 1] = a1 * inv_n;
    out[j + 2] = a2 * inv_n;
    out[j + 3] = a3 * inv_n;
  }
  for (; j <= max_lag; ++j) {
    const double* xj = x + max_lag - j;
    double a = 0.0;
#pragma omp simd reduction(+ : a)
    for (Eigen::Index i = 0; i < n; ++i) a += w[i] * xj[i];
    out[j] = a * inv_n;
  }
}

void convolve_add(const double* g, const double* x, int max_lag, Eigen::Index n, double* u) {
  // Blocks of outputs small enough to stay in L1 while every tap passes over them, four taps
  // per pass so each output is loaded and stored once per four taps.
  constexpr Eigen::Index kBlock = 1024;
  for (Eigen::Index b = 0; b < n; b += kBlock) {
    const Eigen::Index len = std::min(kBlock, n - b);
    double* __restrict ub = u + b;
    int j = 0;
    for (; j + 3 <= max_lag; j += 4) {
      const double g0 = g[j], g1 = g[j + 1], g2 = g[j + 2], g3 = g[j + 3];
      const double* __restrict x0 = x + max_lag - j + b;
      const double* __restrict x1 = x0 - 1;
      const double* __restrict x2 = x0 - 2;
      const double* __restrict x3 = x0 - 3;
#pragma omp simd
      for (Eigen::Index i = 0; i < len; ++i) {
        ub[i] += ((g0 * x0[i] + g1 * x1[i]) + (g2 * x2[i] + g3 * x3[i]));
      }
    }
    for (; j <= max_lag; ++j) {
      const double gj = g[j];
      const double* __restrict xj = x + max_lag - j + b;
#pragma omp simd
      for (Eigen::Index i = 0; i < len; ++i) ub[i] += gj * xj[i];
    }
  }
}

void PolyWorkspace::resize(Eigen::Index n, int degree) {
  p.resize(n, degree + 1);
  raw.resize(n);
  basis.resize(degree + 1, degree + 1);
}

PolyFit fit_polynomial(const Eigen::VectorXd& u, const Eigen::VectorXd& target, int degree, PolyWorkspace& ws,
                       Eigen::VectorXd& residual) {
  // A new orthogonal component smaller than this fraction of the vector it came from is
  // treated as zero (rank deficiency), as in rank-revealing Gram-Schmidt.
  constexpr double kDropRatio = 1e-12;
  const Eigen::Index n = u.size();
  const double nd = static_cast<double>(n);
  const double* __restrict uu = u.data();
  ws.basis.setZero();
  PolyFit fit;
  fit.mono = Eigen::VectorXd::Zero(degree + 1);

  // Degree 0: p_0 = 1, so the coefficient is the mean of the target.
  residual.resize(n);
  double* __restrict r = residual.data();
  const double* __restrict t = target.data();
  double sum_t = 0.0;
  double sum_u = 0.0;
  double sum_uu = 0.0;
#pragma omp simd reduction(+ : sum_t, sum_u, sum_uu)
  for (Eigen::Index i = 0; i < n; ++i) {
    sum_t += t[i];
    sum_u += uu[i];
    sum_uu += uu[i] * uu[i];
  }
  const double c0 = sum_t / nd;
  ws.basis(0, 0) = 1.0;
  fit.mono[0] = c0;

  // Degree 1: p_1 = u - mean(u); with it, its squared norm and its product with the residual.
  const double alpha0 = sum_u / nd;
  double* __restrict p1 = ws.p.col(1).data();
  double norm_d = 0.0;
  double rp_d = 0.0;
#pragma omp simd reduction(+ : norm_d, rp_d)
  for (Eigen::Index i = 0; i < n; ++i) {
    r[i] = t[i] - c0;
    p1[i] = uu[i] - alpha0;
    norm_d += p1[i] * p1[i];
    rp_d += r[i] * p1[i];
  }
  ws.basis(0, 1) = -alpha0;
  ws.basis(1, 1) = 1.0;
  double norm_prev = nd;
  double norm_raw = sum_uu;

  // Degree d: take c_d = <r, p_d> / <p_d, p_d> and build p_{d+1} = (u - alpha_d) p_d -
  // beta_d p_{d-1} (Stieltjes), two fused passes a degree.
  for (int d = 1; d <= degree; ++d) {
    if (!(norm_d > kDropRatio * norm_raw)) break;
    const double c = rp_d / norm_d;
    double* __restrict pd = ws.p.col(d).data();
    double* __restrict raw = ws.raw.data();
    fit.mono.head(d + 1) += c * ws.basis.col(d).head(d + 1);
    fit.degree_used = d;
    if (d == degree) {
#pragma omp simd
      for (Eigen::Index i = 0; i < n; ++i) r[i] -= c * pd[i];
      break;
    }
    double raw_p = 0.0;
    double raw_raw = 0.0;
#pragma omp simd reduction(+ : raw_p, raw_raw)
    for (Eigen::Index i = 0; i < n; ++i) {
      r[i] -= c * pd[i];
      raw[i] = uu[i] * pd[i];
      raw_p += raw[i] * pd[i];
      raw_raw += raw[i] * raw[i];
    }
    const double alpha = raw_p / norm_d;
    const double beta = norm_d / norm_prev;
    // p_0 = 1 is not stored: handle d = 1 (p_{d-1} = 1) separately.
    double* __restrict pn = ws.p.col(d + 1).data();
    double norm_next = 0.0;
    double rp_next = 0.0;
    if (d == 1) {
#pragma omp simd reduction(+ : norm_next, rp_next)
      for (Eigen::Index i = 0; i < n; ++i) {
        pn[i] = raw[i] - alpha * pd[i] - beta;
        norm_next += pn[i] * pn[i];
        rp_next += r[i] * pn[i];
      }
    } else {
      const double* __restrict pp = ws.p.col(d - 1).data();
#pragma omp simd reduction(+ : norm_next, rp_next)
      for (Eigen::Index i = 0; i < n; ++i) {
        pn[i] = raw[i] - alpha * pd[i] - beta * pp[i];
        norm_next += pn[i] * pn[i];
        rp_next += r[i] * pn[i];
      }
    }
    ws.basis.col(d + 1).setZero();
    ws.basis.col(d + 1).segment(1, d + 1) = ws.basis.col(d).head(d + 1);
    ws.basis.col(d + 1).head(d + 1) -= alpha * ws.basis.col(d).head(d + 1);
    ws.basis.col(d + 1).head(d) -= beta * ws.basis.col(d - 1).head(d);
    norm_prev = norm_d;
    norm_d = norm_next;
    rp_d = rp_next;
    norm_raw = raw_raw;
  }
  return fit;
}

}  // namespace sumonav::pci::detail
