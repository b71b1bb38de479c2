#pragma once
// Configuration of Parallel Cascade Identification (seed section 4; Korenberg 1991).
// Lags and lengths are in samples of the record.

#include <cstdint>
#include <string>

namespace sumonav::pci {

/// How a cascade's dynamic linear element sees a multi-input record.
enum class LinearElement : std::uint8_t {
  per_input,   ///< each cascade filters one input channel (drawn per candidate)
  all_inputs,  ///< each cascade filters every channel and sums (captures cross terms)
};

/// Test that decides whether a candidate cascade joins the model.
enum class Acceptance : std::uint8_t {
  /// Seed eq. 11 as printed: mean(z^2) > factor / (T - R + 1) * mean(y_{k-1}^2), factor 4.
  /// This treats the candidate as one fixed regressor; it accepts candidates fitted to pure
  /// noise (see docs/pci.md).
  paper,
  /// Eq. 11 generalised to the parameters actually fitted to the residual: the statistic
  /// (T - R + 1) mean(z^2) / mean(y_{k-1}^2) is compared with the chi-square quantile for
  /// nu = (R + 1) * channels + D degrees of freedom at tail alpha / max_candidates (Bonferroni
  /// over all candidates that may be tried), so pure noise is accepted with probability below
  /// alpha over the whole fit.
  chi_square,
};

/// Joint refit of the static nonlinearities.
enum class Refit : std::uint8_t {
  none,   ///< the paper's algorithm: each cascade's polynomial is fitted once, to its residual
  joint,  ///< after each acceptance, all accepted polynomials are refitted together by least
          ///< squares (incremental orthogonalisation), which speeds convergence on sums of
          ///< cascades driven by coloured input
};

/// Everything PCI needs besides the record. Defaults are the ones documented in docs/pci.md.
struct FitConfig {
  int max_lag = 20;                      ///< R [samples]; linear elements see x(n) .. x(n - R), memory R + 1
  int degree = 3;                        ///< D, polynomial degree of each static nonlinearity, 1..12
  int max_order = 2;                     ///< highest cross-correlation order for impulse responses, 1..3
  int max_cascades = 20;                 ///< stop 1: cascades accepted
  int max_candidates = 200;              ///< stop 2: candidates tried, accepted or rejected
  double min_nmse = 1e-12;               ///< stop 3: residual mean square / output variance
  int max_consecutive_rejections = 100;  ///< stop 4: no candidate reduces the MSE significantly
  Acceptance acceptance = Acceptance::chi_square;
  double paper_factor = 4.0;  ///< factor of eq. 11 under Acceptance::paper
  double alpha = 0.05;        ///< family-wise false-acceptance level under chi_square
  LinearElement linear_element = LinearElement::per_input;
  Refit refit = Refit::none;
  std::uint64_t seed = 1;  ///< drives the random lags A, A1, A2, channels and signs
};

/// Throws ConfigError naming the offending field and value.
void validate(const FitConfig& config);

std::string to_string(LinearElement v);
std::string to_string(Acceptance v);
std::string to_string(Refit v);
/// Parse the names above; throw ConfigError naming `where` and the accepted names.
LinearElement parse_linear_element(const std::string& text, const std::string& where);
Acceptance parse_acceptance(const std::string& text, const std::string& where);
Refit parse_refit(const std::string& text, const std::string& where);

}  // namespace sumonav::pci
