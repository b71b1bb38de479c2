#pragma once
// Shared helpers of the PCI tests: records from known systems.

#include <cmath>

#include "sumonav/core/rng.hpp"
#include "sumonav/nav/pci/pci_fit.hpp"
#include "sumonav/nav/pci/pci_synthetic.hpp"

namespace sumonav::pci::test {

inline Record make_record(const LnSystem& system, Eigen::Index rows, int channels, InputKind kind, RngStream& rng) {
  Record r;
  r.x = make_input(rows, channels, kind, rng);
  r.y = system.simulate(r.x);
  for (int p = 0; p < channels; ++p) r.input_names.push_back("x" + std::to_string(p));
  return r;
}

/// One LN cascade on one input (memory 10 samples, a cubic): the simplest system to identify.
inline LnSystem single_cascade() {
  LnSystem s;
  s.branches.push_back({0, damped_fir(10, 1.0, 3.0, 9.0), {0.1, 1.0, -0.3, 0.25}});
  return s;
}

/// NMSE of a model on a record, over the rows with a full history.
inline double validation_nmse(const Model& m, const Record& r) {
  const Eigen::VectorXd y_hat = predict(m, r.x);
  return nmse(r.y.tail(y_hat.size()), y_hat);
}

/// Cosine similarity of two vectors of possibly different length (shorter one zero-padded).
inline double cosine(const Eigen::VectorXd& a, const std::vector<double>& b) {
  double dot = 0.0, na = 0.0, nb = 0.0;
  for (Eigen::Index j = 0; j < a.size(); ++j) {
    const double bj = static_cast<std::size_t>(j) < b.size() ? b[static_cast<std::size_t>(j)] : 0.0;
    dot += a[j] * bj;
    na += a[j] * a[j];
    nb += bj * bj;
  }
  return dot / std::sqrt(na * nb);
}

}  // namespace sumonav::pci::test
