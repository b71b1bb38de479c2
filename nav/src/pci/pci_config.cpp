#include "sumonav/nav/pci/pci_config.hpp"

#include <cmath>

#include "sumonav/core/errors.hpp"

namespace sumonav::pci {
namespace {

void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw ConfigError("pci." + field, message);
}

}  // namespace

void validate(const FitConfig& c) {
  require(c.max_lag >= 0 && c.max_lag <= 100000, "max_lag",
          "maximum lag R must be in 0..100000, got " + std::to_string(c.max_lag));
  require(c.degree >= 1 && c.degree <= 12, "degree",
          "polynomial degree D must be in 1..12 (higher degrees are numerically meaningless "
          "on unit-mean-square data), got " +
              std::to_string(c.degree));
  require(c.max_order >= 1 && c.max_order <= 3, "max_order",
          "cross-correlation order must be 1, 2 or 3, got " + std::to_string(c.max_order));
  require(c.max_cascades >= 1, "max_cascades", "must be >= 1, got " + std::to_string(c.max_cascades));
  require(c.max_candidates >= 1, "max_candidates", "must be >= 1, got " + std::to_string(c.max_candidates));
  require(c.max_consecutive_rejections >= 1, "max_consecutive_rejections",
          "must be >= 1, got " + std::to_string(c.max_consecutive_rejections));
  require(std::isfinite(c.min_nmse) && c.min_nmse >= 0.0 && c.min_nmse < 1.0, "min_nmse",
          "must be in [0, 1), got " + std::to_string(c.min_nmse));
  require(std::isfinite(c.paper_factor) && c.paper_factor > 0.0, "paper_factor",
          "must be > 0, got " + std::to_string(c.paper_factor));
  require(std::isfinite(c.alpha) && c.alpha > 0.0 && c.alpha < 1.0, "alpha",
          "must be in (0, 1), got " + std::to_string(c.alpha));
}

std::string to_string(LinearElement v) { return v == LinearElement::per_input ? "per-input" : "all-inputs"; }
std::string to_string(Acceptance v) { return v == Acceptance::paper ? "paper" : "chi-square"; }
std::string to_string(Refit v) { return v == Refit::none ? "none" : "joint"; }

LinearElement parse_linear_element(const std::string& text, const std::string& where) {
  if (text == "per-input") return LinearElement::per_input;
  if (text == "all-inputs") return LinearElement::all_inputs;
  throw ConfigError(where, "unknown linear element '" + text + "'; use per-input or all-inputs");
}

Acceptance parse_acceptance(const std::string& text, const std::string& where) {
  if (text == "paper") return Acceptance::paper;
  if (text == "chi-square") return Acceptance::chi_square;
  throw ConfigError(where, "unknown acceptance test '" + text + "'; use chi-square or paper");
}

Refit parse_refit(const std::string& text, const std::string& where) {
  if (text == "none") return Refit::none;
  if (text == "joint") return Refit::joint;
  throw ConfigError(where, "unknown refit '" + text + "'; use none or joint");
}

}  // namespace sumonav::pci
