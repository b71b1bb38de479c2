#pragma once
// Known nonlinear systems (sums of LN cascades) and test inputs, for the demo, the tests and
// the benchmarks: records whose true structure is known, so identification can be scored.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sumonav/core/rng.hpp"

namespace sumonav::pci {

/// One true branch: y += sum_d poly[d] * v(n)^d, v(n) = sum_j fir[j] x_channel(n - j).
struct LnBranch {
  int channel = 0;
  std::vector<double> fir;
  std::vector<double> poly;
};

/// A sum of LN branches. Samples before the record start count as zero input.
struct LnSystem {
  std::vector<LnBranch> branches;
  /// Output of the system for input x (rows = samples, one column per channel).
  Eigen::VectorXd simulate(const Eigen::MatrixXd& x) const;
};

enum class InputKind {
  white_gaussian,         ///< i.i.d. N(0, 1)
  coloured_non_gaussian,  ///< skewed i.i.d. (centred exponential) through an AR(1), pole 0.8
};

/// rows x channels input drawn from `rng`, each channel independent.
Eigen::MatrixXd make_input(Eigen::Index rows, int channels, InputKind kind, RngStream& rng);

/// FIR taps h(j) = gain * exp(-j / decay) * cos(2 pi j / period), j = 0 .. length - 1.
std::vector<double> damped_fir(int length, double gain, double decay, double period);

/// The demo and test system: three LN branches on one input (memory 16 samples): a cubic, a
/// quadratic and a linear path with different dynamics.
LnSystem three_branch_system();

/// Normalised mean-square error sum (y - y_hat)^2 / sum (y - mean y)^2.
double nmse(const Eigen::VectorXd& y, const Eigen::VectorXd& y_hat);

}  // namespace sumonav::pci
