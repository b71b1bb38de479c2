#include "pci_joint_basis.hpp"

namespace sumonav::pci::detail {

void JointBasis::add(const Eigen::VectorXd& raw, int cascade, int degree, Eigen::VectorXd& residual) {
  // Relative size below which the new direction is numerically in the span already.
  constexpr double kDropRatio = 1e-8;
  const std::size_t m = q_.size();
  Eigen::VectorXd v = raw;
  Eigen::VectorXd r = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m) + 1);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < m; ++i) {
      const double h = q_[i].dot(v);
      v.noalias() -= h * q_[i];
      r[static_cast<Eigen::Index>(i)] += h;
    }
  }
  const double norm_v = v.norm();
  if (!(norm_v > kDropRatio * raw.norm())) {
    columns_.push_back({cascade, degree, -1});
    return;
  }
  v /= norm_v;
  r[static_cast<Eigen::Index>(m)] = norm_v;
  const double proj = v.dot(residual);
  residual.noalias() -= proj * v;
  q_.push_back(std::move(v));
  r_.push_back(std::move(r));
  qty_.push_back(proj);
  columns_.push_back({cascade, degree, static_cast<int>(m)});
}

std::vector<JointBasis::Coefficient> JointBasis::coefficients() const {
  // raw_l = sum_{i<=l} r_l[i] q_i and target ~ sum_i qty_i q_i, so R b = qty: back-substitute.
  const std::size_t m = q_.size();
  std::vector<double> b(m, 0.0);
  for (std::size_t kk = m; kk-- > 0;) {
    double s = qty_[kk];
    for (std::size_t l = kk + 1; l < m; ++l) s -= r_[l][static_cast<Eigen::Index>(kk)] * b[l];
    b[kk] = s / r_[kk][static_cast<Eigen::Index>(kk)];
  }
  std::vector<Coefficient> out;
  out.reserve(columns_.size());
  for (const Column& c : columns_) {
    out.push_back({c.cascade, c.degree, c.kept < 0 ? 0.0 : b[static_cast<std::size_t>(c.kept)]});
  }
  return out;
}

}  // namespace sumonav::pci::detail
