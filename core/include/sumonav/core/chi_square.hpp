#pragma once
// Chi-square distribution: survival function and quantile, for significance tests (PCI
// cascade acceptance, Kalman-filter innovation gating, confidence bounds).

namespace sumonav {

/// Regularised upper incomplete gamma Q(a, x) = Gamma(a, x) / Gamma(a), a > 0, x >= 0.
double regularized_gamma_q(double a, double x);

/// P(X > x) for X ~ chi-square with dof > 0 degrees of freedom.
double chi_square_sf(double x, double dof);

/// The x with P(X > x) = tail for X ~ chi-square(dof); tail in (0, 1). Accurate to about
/// 1e-10 relative. Throws std::invalid_argument for tail outside (0, 1) or dof <= 0.
double chi_square_quantile_upper(double tail, double dof);

}  // namespace sumonav
