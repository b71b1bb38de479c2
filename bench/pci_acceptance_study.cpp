// Reproducible study behind the acceptance and refit figures in docs/pci.md:
//  1. false acceptances on outputs that are pure noise, for both acceptance tests;
//  2. validation NMSE on the three-branch system for acceptance x refit, with and without
//     output noise.
// Run: build/bench/pci_acceptance_study

#include <cmath>
#include <cstdio>

#include "sumonav/core/rng.hpp"
#include "sumonav/nav/pci/pci_fit.hpp"
#include "sumonav/nav/pci/pci_synthetic.hpp"

namespace {

using namespace sumonav;

const char* name(pci::Acceptance a) { return a == pci::Acceptance::paper ? "paper" : "chi-square"; }

void noise_study() {
  std::printf(
      "1. Output independent of the input (white noise, 3000 samples, R = 20, D = 3, 200 "
      "candidates, 100 records)\n");
  for (const pci::Acceptance acc : {pci::Acceptance::chi_square, pci::Acceptance::paper}) {
    int fits_with_any = 0;
    int accepted = 0;
    int tried = 0;
    for (std::uint64_t seed = 1; seed <= 100; ++seed) {
      RngStream rng(seed * 7919);
      pci::Record r;
      r.x = pci::make_input(3000, 1, pci::InputKind::white_gaussian, rng);
      r.y.resize(3000);
      for (Eigen::Index n = 0; n < 3000; ++n) r.y[n] = rng.normal();
      pci::FitConfig c;
      c.max_lag = 20;
      c.degree = 3;
      c.seed = seed;
      c.max_consecutive_rejections = 1000000;
      c.acceptance = acc;
      const pci::FitResult f = pci::fit(r, c);
      fits_with_any += f.report.cascades_accepted > 0 ? 1 : 0;
      accepted += f.report.cascades_accepted;
      tried += f.report.candidates_tried;
    }
    std::printf(
        "   acceptance %-10s: records with a cascade %3d/100, cascades accepted %4d of %5d "
        "candidates\n",
        name(acc), fits_with_any, accepted, tried);
  }
}

void system_study() {
  std::printf(
      "2. Three LN branches, coloured skewed input, 8000 training + 8000 validation "
      "samples, R = 20, D = 3, <= 30 cascades, <= 600 candidates\n");
  for (const double noise : {0.0, 0.1}) {
    RngStream rng_train(21);
    RngStream rng_val(22);
    RngStream rng_noise(23);
    const pci::LnSystem sys = pci::three_branch_system();
    pci::Record train;
    train.x = pci::make_input(8000, 1, pci::InputKind::coloured_non_gaussian, rng_train);
    train.y = sys.simulate(train.x);
    const double sd = std::sqrt((train.y.array() - train.y.mean()).square().mean());
    for (Eigen::Index n = 0; n < train.y.size(); ++n) train.y[n] += noise * sd * rng_noise.normal();
    const Eigen::MatrixXd x_val = pci::make_input(8000, 1, pci::InputKind::coloured_non_gaussian, rng_val);
    const Eigen::VectorXd y_val = sys.simulate(x_val);
    for (const pci::Acceptance acc : {pci::Acceptance::chi_square, pci::Acceptance::paper}) {
      for (const pci::Refit refit : {pci::Refit::none, pci::Refit::joint}) {
        pci::FitConfig c;
        c.max_lag = 20;
        c.degree = 3;
        c.max_cascades = 30;
        c.max_candidates = 600;
        c.seed = 5;
        c.acceptance = acc;
        c.refit = refit;
        const pci::FitResult f = pci::fit(train, c);
        const Eigen::VectorXd y_hat = pci::predict(f.model, x_val);
        std::printf(
            "   output noise %3.0f %%  acceptance %-10s refit %-5s: cascades %2d, candidates "
            "%3d, training NMSE %.3e, validation NMSE (noise-free truth) %.3e\n",
            100.0 * noise, name(acc), pci::to_string(refit).c_str(), f.report.cascades_accepted,
            f.report.candidates_tried, f.report.mse.back() / f.report.output_variance,
            pci::nmse(y_val.tail(y_hat.size()), y_hat));
      }
    }
  }
}

}  // namespace

int main() {
  noise_study();
  system_study();
  return 0;
}
