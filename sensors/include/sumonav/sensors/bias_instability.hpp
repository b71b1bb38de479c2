#pragma once
// Bias instability (flicker, 1/f) approximated by a sum of first-order Gauss-Markov processes,
// and the closed-form Allan variances the IMU model's terms have, so that a stationary record
// can be checked against its configuration (docs/sensors.md, "Bias instability").
//
// Design: one GM process per decade of correlation time, spanning the requested flat band of
// cluster times widened by a factor 3 on each side (a GM's Allan deviation peaks at cluster time
// 1.89 T), all with the same variance, scaled so that the geometric mean of the sum's highest
// and lowest Allan deviation inside the band equals the requested floor. The sum then stays
// within +-3 % of the floor across the band (tested), rolls off as sqrt(tau) below it and as
// 1/sqrt(tau) above it.

#include <array>

namespace sumonav::sensors {

struct GaussMarkovTerm {
  double sigma = 0.0;  ///< stationary standard deviation [u]
  double tau_s = 0.0;  ///< correlation time [s]
};

/// At most this many terms (bands up to 1e5 wide, which validate() enforces, need 7).
inline constexpr int kMaxFlickerTerms = 8;

struct FlickerTerms {
  std::array<GaussMarkovTerm, kMaxFlickerTerms> terms{};
  int count = 0;
};

/// Widest accepted band tau_max / tau_min.
inline constexpr double kMaxFlickerBandRatio = 1e5;

/// Terms whose summed Allan deviation is `floor` [u] over cluster times [tau_min_s, tau_max_s]
/// (0 < tau_min_s <= tau_max_s <= 1e5 tau_min_s). No terms when floor == 0.
FlickerTerms flicker_terms(double floor, double tau_min_s, double tau_max_s);

/// Allan variance [u^2] at cluster time tau_s of a continuous first-order GM process of
/// stationary sigma and correlation time tau_corr_s (IEEE Std 952-1997 table; its deviation
/// peaks at 0.617 sigma at tau = 1.89 tau_corr).
double gauss_markov_allan_variance(double sigma, double tau_corr_s, double tau_s);

/// Allan variance [u^2] of the whole flicker approximation at cluster time tau_s.
double flicker_allan_variance(const FlickerTerms& terms, double tau_s);

}  // namespace sumonav::sensors
