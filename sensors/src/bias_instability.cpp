#include "sumonav/sensors/bias_instability.hpp"

#include <algorithm>
#include <cmath>

namespace sumonav::sensors {
namespace {

constexpr double kPeakTauRatio = 1.89;  // a GM's Allan deviation peaks at tau = 1.89 T
constexpr double kBandWidening = 3.0;   // first/last term this far beyond the band's ends
constexpr int kBandProbes = 64;         // log-spaced cluster times that fix the normalisation

}  // namespace

double gauss_markov_allan_variance(double sigma, double tau_corr_s, double tau_s) {
  const double x = tau_s / tau_corr_s;
  if (x < 1.0) {
    // The closed form below loses digits to cancellation for small x; its Taylor series,
    // AVAR = sigma^2 sum_{n>=3} (-1)^(n+1) (2^n - 4) / n! x^(n-2), does not (2/3 x - x^2/2 + ...).
    double sum = 0.0;
    double pow2 = 8.0;
    double coeff = x / 6.0;  // x^(n-2) / n! at n = 3
    double sign = 1.0;
    for (int n = 3; n <= 24; ++n) {
      sum += sign * (pow2 - 4.0) * coeff;
      pow2 *= 2.0;
      coeff *= x / static_cast<double>(n + 1);
      sign = -sign;
    }
    return sigma * sigma * sum;
  }
  // AVAR = (q^2 T^2 / tau) [1 - (T / 2 tau) (3 - 4 e^-x + e^-2x)] with q^2 = 2 sigma^2 / T.
  const double e = std::exp(-x);
  return 2.0 * sigma * sigma / x * (1.0 - (3.0 - 4.0 * e + e * e) / (2.0 * x));
}

double flicker_allan_variance(const FlickerTerms& terms, double tau_s) {
  double avar = 0.0;
  for (int k = 0; k < terms.count; ++k) {
    const GaussMarkovTerm& t = terms.terms[static_cast<std::size_t>(k)];
    avar += gauss_markov_allan_variance(t.sigma, t.tau_s, tau_s);
  }
  return avar;
}

FlickerTerms flicker_terms(double floor, double tau_min_s, double tau_max_s) {
  FlickerTerms out;
  if (floor == 0.0) return out;
  const double lo = tau_min_s / kBandWidening;
  const double hi = tau_max_s * kBandWidening;
  const double decades = std::log10(hi / lo);
  out.count = std::min(kMaxFlickerTerms, static_cast<int>(std::ceil(decades - 1e-9)) + 1);
  for (int k = 0; k < out.count; ++k) {
    const double frac = static_cast<double>(k) / static_cast<double>(out.count - 1);
    out.terms[static_cast<std::size_t>(k)] = GaussMarkovTerm{1.0, lo * std::pow(hi / lo, frac) / kPeakTauRatio};
  }
  double adev_min = 0.0;
  double adev_max = 0.0;
  for (int p = 0; p < kBandProbes; ++p) {
    const double frac = static_cast<double>(p) / static_cast<double>(kBandProbes - 1);
    const double tau = tau_min_s * std::pow(tau_max_s / tau_min_s, frac);
    const double adev = std::sqrt(flicker_allan_variance(out, tau));
    adev_min = p == 0 ? adev : std::min(adev_min, adev);
    adev_max = p == 0 ? adev : std::max(adev_max, adev);
  }
  const double sigma = floor / std::sqrt(adev_min * adev_max);
  for (int k = 0; k < out.count; ++k) out.terms[static_cast<std::size_t>(k)].sigma = sigma;
  return out;
}

}  // namespace sumonav::sensors
