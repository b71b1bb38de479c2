#pragma once
// Uniform cubic B-splines (internal to sim): evaluation with derivatives, the running integral,
// and a penalised least-squares fit (P-spline: Eilers & Marx 1996). Used by the truth builder
// for the path geometry r(s) and the along-track speed v(t).

#include <Eigen/Core>
#include <vector>

namespace sumonav::sim::detail {

/// The four cubic B-spline basis functions on one interval at local t in [0, 1] and their
/// first and second derivatives in t.
void cubic_basis(double t, double b[4], double db[4], double d2b[4]);
/// Integral of each basis function over [0, t] (in units of t).
void cubic_basis_integral(double t, double ib[4]);
/// Integral over one whole interval of the spline with coefficients c0..c3, in units of t.
double cubic_interval_integral(double c0, double c1, double c2, double c3);

/// Uniform cubic B-spline with knot spacing h whose first interval starts at x0: on interval i
/// (x in [x0 + i h, x0 + (i + 1) h], local t = (x - x0) / h - i) it is
/// f = sum_{k=0..3} c_{i+k} b_k(t); M coefficients span M - 3 intervals. Columns of `coef`
/// are independent components (e.g. east, north, up).
class UniformCubicBSpline {
 public:
  UniformCubicBSpline() = default;
  UniformCubicBSpline(double x0, double h, Eigen::MatrixXd coef);

  /// Value and first two derivatives at x (extrapolates past the ends with the end intervals'
  /// polynomials). Returns rows: 0 value, 1 first, 2 second derivative.
  void evaluate(double x, Eigen::Ref<Eigen::MatrixXd> out) const;
  /// Value, first and second derivative of the first three components at x (the hot path of
  /// the truth: a 3-D curve), without dynamic-size temporaries.
  void evaluate3(double x, double f[3], double df[3], double d2f[3]) const;
  /// Value, first and second derivative of component `col` at x.
  void evaluate1(double x, int col, double& f, double& df, double& d2f) const;

  double x0() const noexcept { return x0_; }
  double spacing() const noexcept { return h_; }
  double x_end() const noexcept { return x0_ + static_cast<double>(coef_.rows() - 3) * h_; }
  const Eigen::MatrixXd& coefficients() const noexcept { return coef_; }

 private:
  // Interval index (clamped) and local parameter in [0, 1] (beyond for extrapolation).
  Eigen::Index locate(double x, double& t) const;
  double x0_ = 0.0;
  double h_ = 1.0;
  Eigen::MatrixXd coef_;  // M x components
};

/// Least-squares P-spline through points (x_i, y_i) (y: one row per point, one column per
/// component) with knot spacing h over [x_min, x_max], minimising
///   sum_i |y_i - f(x_i)|^2 + lambda sum_j |second difference of c at j|^2.
/// lambda > 0 keeps the system regular where no point falls. `weights` (one per point, or
/// empty for all 1) scale each point's squared residual; `penalty_scale` (one per second
/// difference, i.e. coefficients - 2, or empty for all 1) scales lambda locally.
UniformCubicBSpline fit_pspline(const std::vector<double>& x, const Eigen::MatrixXd& y, double h, double lambda,
                                const std::vector<double>& weights = {}, const std::vector<double>& penalty_scale = {});

/// The running integral F(x) = F(x_start) + int_{x_start}^{x} f of a one-component spline,
/// exact (piecewise quartic), with F(x_start) = value_at_start.
class BSplineIntegral {
 public:
  BSplineIntegral(const UniformCubicBSpline& f, double x_start, double value_at_start);
  /// F(x) for x within the spline's range (clamped to it).
  double operator()(double x) const;

 private:
  const UniformCubicBSpline* f_ = nullptr;
  std::vector<double> at_knot_;  // F at the start of each interval
};

}  // namespace sumonav::sim::detail
