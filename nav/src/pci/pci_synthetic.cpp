#include "sumonav/nav/pci/pci_synthetic.hpp"

#include <cmath>

#include "sumonav/core/units.hpp"

namespace sumonav::pci {

Eigen::VectorXd LnSystem::simulate(const Eigen::MatrixXd& x) const {
  const Eigen::Index rows = x.rows();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(rows);
  for (const LnBranch& b : branches) {
    for (Eigen::Index n = 0; n < rows; ++n) {
      double v = 0.0;
      for (std::size_t j = 0; j < b.fir.size() && static_cast<Eigen::Index>(j) <= n; ++j) {
        v += b.fir[j] * x(n - static_cast<Eigen::Index>(j), b.channel);
      }
      double z = 0.0;
      for (std::size_t d = b.poly.size(); d-- > 0;) z = b.poly[d] + v * z;
      y[n] += z;
    }
  }
  return y;
}

Eigen::MatrixXd make_input(Eigen::Index rows, int channels, InputKind kind, RngStream& rng) {
  Eigen::MatrixXd x(rows, channels);
  for (int p = 0; p < channels; ++p) {
    double state = 0.0;
    for (Eigen::Index n = 0; n < rows; ++n) {
      if (kind == InputKind::white_gaussian) {
        x(n, p) = rng.normal();
      } else {
        // Centred unit exponential: skewness 2, so the input is far from Gaussian.
        const double e = -std::log(1.0 - rng.uniform()) - 1.0;
        state = 0.8 * state + e;
        x(n, p) = state;
      }
    }
  }
  return x;
}

std::vector<double> damped_fir(int length, double gain, double decay, double period) {
  std::vector<double> h(static_cast<std::size_t>(length));
  for (int j = 0; j < length; ++j) {
    h[static_cast<std::size_t>(j)] = gain * std::exp(-j / decay) * std::cos(2.0 * units::kPi * j / period);
  }
  return h;
}

LnSystem three_branch_system() {
  LnSystem s;
  s.branches.push_back({0, damped_fir(16, 1.0, 4.0, 12.0), {0.0, 1.0, 0.0, 0.4}});
  s.branches.push_back({0, damped_fir(16, 0.6, 2.0, 5.0), {0.0, 0.0, 0.8}});
  s.branches.push_back({0, damped_fir(16, 0.5, 6.0, 30.0), {0.0, 0.5}});
  return s;
}

double nmse(const Eigen::VectorXd& y, const Eigen::VectorXd& y_hat) {
  const double mean = y.mean();
  const double den = (y.array() - mean).square().sum();
  return (y - y_hat).squaredNorm() / den;
}

}  // namespace sumonav::pci
