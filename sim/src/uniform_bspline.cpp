#include "uniform_bspline.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "sumonav/core/errors.hpp"

namespace sumonav::sim::detail {
// Cubic B-spline basis on one interval, local t in [0, 1], and its derivatives.
void cubic_basis(double t, double b[4], double db[4], double d2b[4]) {
  const double u = 1.0 - t;
  b[0] = u * u * u / 6.0;
  b[1] = (3.0 * t * t * t - 6.0 * t * t + 4.0) / 6.0;
  b[2] = (-3.0 * t * t * t + 3.0 * t * t + 3.0 * t + 1.0) / 6.0;
  b[3] = t * t * t / 6.0;
  db[0] = -u * u / 2.0;
  db[1] = (3.0 * t * t - 4.0 * t) / 2.0;
  db[2] = (-3.0 * t * t + 2.0 * t + 1.0) / 2.0;
  db[3] = t * t / 2.0;
  d2b[0] = u;
  d2b[1] = 3.0 * t - 2.0;
  d2b[2] = -3.0 * t + 1.0;
  d2b[3] = t;
}

// Integral of each basis function over [0, t].
void cubic_basis_integral(double t, double ib[4]) {
  const double u = 1.0 - t;
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double t4 = t3 * t;
  ib[0] = (1.0 - u * u * u * u) / 24.0;
  ib[1] = (0.75 * t4 - 2.0 * t3 + 4.0 * t) / 6.0;
  ib[2] = (-0.75 * t4 + t3 + 1.5 * t2 + t) / 6.0;
  ib[3] = t4 / 24.0;
}

double cubic_interval_integral(double c0, double c1, double c2, double c3) {
  return (c0 + 11.0 * c1 + 11.0 * c2 + c3) / 24.0;
}

UniformCubicBSpline::UniformCubicBSpline(double x0, double h, Eigen::MatrixXd coef)
    : x0_(x0), h_(h), coef_(std::move(coef)) {}

Eigen::Index UniformCubicBSpline::locate(double x, double& t) const {
  const Eigen::Index intervals = coef_.rows() - 3;
  const double u = (x - x0_) / h_;
  Eigen::Index i = static_cast<Eigen::Index>(std::floor(u));
  i = std::clamp<Eigen::Index>(i, 0, intervals - 1);
  t = u - static_cast<double>(i);
  return i;
}

void UniformCubicBSpline::evaluate(double x, Eigen::Ref<Eigen::MatrixXd> out) const {
  double t = 0.0;
  const Eigen::Index i = locate(x, t);
  double b[4], db[4], d2b[4];
  cubic_basis(t, b, db, d2b);
  const double inv_h = 1.0 / h_;
  out.setZero();
  for (int k = 0; k < 4; ++k) {
    out.row(0) += b[k] * coef_.row(i + k);
    out.row(1) += (db[k] * inv_h) * coef_.row(i + k);
    out.row(2) += (d2b[k] * inv_h * inv_h) * coef_.row(i + k);
  }
}

void UniformCubicBSpline::evaluate3(double x, double f[3], double df[3], double d2f[3]) const {
  double t = 0.0;
  const Eigen::Index i = locate(x, t);
  double b[4], db[4], d2b[4];
  cubic_basis(t, b, db, d2b);
  const double inv_h = 1.0 / h_;
  const Eigen::Index m = coef_.rows();
  const double* c = coef_.data();
  for (Eigen::Index col = 0; col < 3; ++col) {
    const double* cc = c + col * m + i;
    f[col] = b[0] * cc[0] + b[1] * cc[1] + b[2] * cc[2] + b[3] * cc[3];
    df[col] = (db[0] * cc[0] + db[1] * cc[1] + db[2] * cc[2] + db[3] * cc[3]) * inv_h;
    d2f[col] = (d2b[0] * cc[0] + d2b[1] * cc[1] + d2b[2] * cc[2] + d2b[3] * cc[3]) * inv_h * inv_h;
  }
}

void UniformCubicBSpline::evaluate1(double x, int col, double& f, double& df, double& d2f) const {
  double t = 0.0;
  const Eigen::Index i = locate(x, t);
  double b[4], db[4], d2b[4];
  cubic_basis(t, b, db, d2b);
  const double inv_h = 1.0 / h_;
  f = df = d2f = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double c = coef_(i + k, col);
    f += b[k] * c;
    df += db[k] * c;
    d2f += d2b[k] * c;
  }
  df *= inv_h;
  d2f *= inv_h * inv_h;
}

UniformCubicBSpline fit_pspline(const std::vector<double>& x, const Eigen::MatrixXd& y, double h, double lambda,
                                const std::vector<double>& weights, const std::vector<double>& penalty_scale) {
  if (x.empty() || static_cast<Eigen::Index>(x.size()) != y.rows()) {
    throw DataError("spline fit", "no points, or point count differs from values");
  }
  const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
  const double lo = *lo_it;
  const double hi = *hi_it;
  const Eigen::Index intervals = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::ceil((hi - lo) / h)));
  const Eigen::Index m = intervals + 3;
  const UniformCubicBSpline layout(lo, h, Eigen::MatrixXd::Zero(m, 1));
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, y.cols());
  Eigen::MatrixXd diag_blocks = Eigen::MatrixXd::Zero(m, 7);  // band of B^T B, offsets -3..3
  for (std::size_t p = 0; p < x.size(); ++p) {
    const double u = (x[p] - lo) / h;
    Eigen::Index i = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::floor(u)), 0, intervals - 1);
    const double t = u - static_cast<double>(i);
    double b[4], db[4], d2b[4];
    cubic_basis(t, b, db, d2b);
    const double w = weights.empty() ? 1.0 : weights[p];
    for (int a = 0; a < 4; ++a) {
      rhs.row(i + a) += (w * b[a]) * y.row(static_cast<Eigen::Index>(p));
      for (int c = 0; c < 4; ++c) diag_blocks(i + a, 3 + c - a) += w * b[a] * b[c];
    }
  }
  for (Eigen::Index r = 0; r < m; ++r) {
    for (int off = -3; off <= 3; ++off) {
      const Eigen::Index c = r + off;
      if (c >= 0 && c < m && diag_blocks(r, 3 + off) != 0.0) entries.emplace_back(r, c, diag_blocks(r, 3 + off));
    }
  }
  // Second-difference penalty D^T D: rows (1, -2, 1).
  for (Eigen::Index j = 0; j + 2 < m; ++j) {
    const double d[3] = {1.0, -2.0, 1.0};
    const double lj =
        lambda *
        (static_cast<std::size_t>(j) < penalty_scale.size() ? penalty_scale[static_cast<std::size_t>(j)] : 1.0);
    for (int a = 0; a < 3; ++a) {
      for (int c = 0; c < 3; ++c) entries.emplace_back(j + a, j + c, lj * d[a] * d[c]);
    }
  }
  Eigen::SparseMatrix<double> normal(m, m);
  normal.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success) {
    throw DataError("spline fit", "the smoothing system is singular (lambda must be > 0)");
  }
  Eigen::MatrixXd coef = solver.solve(rhs);
  return {lo, h, std::move(coef)};
}

BSplineIntegral::BSplineIntegral(const UniformCubicBSpline& f, double x_start, double value_at_start) : f_(&f) {
  const Eigen::Index m = f.coefficients().rows();
  const Eigen::Index intervals = m - 3;
  at_knot_.assign(static_cast<std::size_t>(intervals + 1), 0.0);
  const Eigen::VectorXd c = f.coefficients().col(0);
  for (Eigen::Index i = 0; i < intervals; ++i) {
    const double whole = cubic_interval_integral(c[i], c[i + 1], c[i + 2], c[i + 3]);
    at_knot_[static_cast<std::size_t>(i + 1)] = at_knot_[static_cast<std::size_t>(i)] + f.spacing() * whole;
  }
  const double offset = value_at_start - (*this)(x_start);
  for (double& v : at_knot_) v += offset;
}

double BSplineIntegral::operator()(double x) const {
  const Eigen::Index intervals = f_->coefficients().rows() - 3;
  const double u = std::clamp((x - f_->x0()) / f_->spacing(), 0.0, static_cast<double>(intervals));
  Eigen::Index i = std::min<Eigen::Index>(static_cast<Eigen::Index>(std::floor(u)), intervals - 1);
  const double t = u - static_cast<double>(i);
  double ib[4];
  cubic_basis_integral(t, ib);
  const Eigen::MatrixXd& c = f_->coefficients();
  double partial = 0.0;
  for (int k = 0; k < 4; ++k) partial += ib[k] * c(i + k, 0);
  return at_knot_[static_cast<std::size_t>(i)] + f_->spacing() * partial;
}

}  // namespace sumonav::sim::detail
