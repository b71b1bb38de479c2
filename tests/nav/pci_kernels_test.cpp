#include "pci_kernels.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include "pci_joint_basis.hpp"
#include "sumonav/core/rng.hpp"

namespace sumonav::pci::detail {
namespace {

Eigen::VectorXd gaussian(Eigen::Index n, std::uint64_t seed) {
  RngStream rng(seed);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = rng.normal();
  return v;
}

TEST(PciKernels, CorrelateAndConvolveMatchDirectSums) {
  const int r = 7;
  const Eigen::Index n = 3000;
  const Eigen::VectorXd x = gaussian(n + r, 1);
  const Eigen::VectorXd w = gaussian(n, 2);
  Eigen::VectorXd phi(r + 1);
  correlate(w.data(), x.data(), r, n, phi.data());
  for (int j = 0; j <= r; ++j) {
    double s = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) s += w[i] * x[r + i - j];
    EXPECT_NEAR(phi[j], s / static_cast<double>(n), 1e-14);
  }
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  convolve_add(phi.data(), x.data(), r, n, u.data());
  for (Eigen::Index i = 0; i < n; i += 97) {
    double s = 0.0;
    for (int j = 0; j <= r; ++j) s += phi[j] * x[r + i - j];
    EXPECT_NEAR(u[i], s, 1e-13);
  }
}

TEST(PciKernels, PolynomialFitRecoversExactPolynomial) {
  const Eigen::Index n = 5000;
  const Eigen::VectorXd u = gaussian(n, 3);
  const Eigen::VectorXd target = (0.3 - 1.2 * u.array() + 0.5 * u.array().square() + 0.1 * u.array().cube()).matrix();
  PolyWorkspace ws;
  ws.resize(n, 3);
  Eigen::VectorXd residual;
  const PolyFit fit = fit_polynomial(u, target, 3, ws, residual);
  EXPECT_EQ(fit.degree_used, 3);
  EXPECT_NEAR(fit.mono[0], 0.3, 1e-12);
  EXPECT_NEAR(fit.mono[1], -1.2, 1e-12);
  EXPECT_NEAR(fit.mono[2], 0.5, 1e-12);
  EXPECT_NEAR(fit.mono[3], 0.1, 1e-12);
  EXPECT_LT(residual.norm(), 1e-10);
}

TEST(PciKernels, PolynomialFitEqualsHouseholderLeastSquares) {
  const Eigen::Index n = 4000;
  const int degree = 6;
  const Eigen::VectorXd u = gaussian(n, 4);
  const Eigen::VectorXd target = (u.array().sin() + 0.2 * gaussian(n, 5).array()).matrix();
  PolyWorkspace ws;
  ws.resize(n, degree);
  Eigen::VectorXd residual;
  const PolyFit fit = fit_polynomial(u, target, degree, ws, residual);
  Eigen::MatrixXd vander(n, degree + 1);
  for (int d = 0; d <= degree; ++d) vander.col(d) = u.array().pow(d).matrix();
  const Eigen::VectorXd ref = vander.householderQr().solve(target);
  for (int d = 0; d <= degree; ++d) EXPECT_NEAR(fit.mono[d], ref[d], 1e-9) << "degree " << d;
  EXPECT_NEAR(residual.norm(), (target - vander * ref).norm(), 1e-9);
}

TEST(PciKernels, PolynomialFitOfTwoValuedInputStopsAtDegreeOne) {
  const Eigen::Index n = 1000;
  Eigen::VectorXd u(n);
  for (Eigen::Index i = 0; i < n; ++i) u[i] = (i % 3 == 0) ? 1.0 : -1.0;
  const Eigen::VectorXd target = (2.0 + 3.0 * u.array()).matrix();
  PolyWorkspace ws;
  ws.resize(n, 4);
  Eigen::VectorXd residual;
  const PolyFit fit = fit_polynomial(u, target, 4, ws, residual);
  EXPECT_EQ(fit.degree_used, 1);
  EXPECT_TRUE(fit.mono.allFinite());
  EXPECT_NEAR(fit.mono[0], 2.0, 1e-12);
  EXPECT_NEAR(fit.mono[1], 3.0, 1e-12);
  EXPECT_EQ(fit.mono[2], 0.0);
}

TEST(PciJointBasis, CoefficientsEqualDirectLeastSquaresAndDropDependentColumns) {
  const Eigen::Index n = 3000;
  const Eigen::VectorXd a = gaussian(n, 6);
  const Eigen::VectorXd b = gaussian(n, 7);
  const Eigen::VectorXd y = (1.0 + 2.0 * a.array() - 0.5 * b.array() + 0.1 * gaussian(n, 8).array()).matrix();
  JointBasis basis;
  Eigen::VectorXd residual = y;
  basis.add(Eigen::VectorXd::Ones(n), -1, 0, residual);
  basis.add(a, 0, 1, residual);
  basis.add(2.0 * a, 1, 1, residual);  // dependent: dropped
  basis.add(b, 1, 2, residual);
  Eigen::MatrixXd m(n, 3);
  m << Eigen::VectorXd::Ones(n), a, b;
  const Eigen::VectorXd ref = m.colPivHouseholderQr().solve(y);
  const auto coef = basis.coefficients();
  ASSERT_EQ(coef.size(), 4u);
  EXPECT_NEAR(coef[0].value, ref[0], 1e-12);
  EXPECT_NEAR(coef[1].value, ref[1], 1e-12);
  EXPECT_EQ(coef[2].value, 0.0);
  EXPECT_NEAR(coef[3].value, ref[2], 1e-12);
  EXPECT_NEAR(residual.norm(), (y - m * ref).norm(), 1e-10);
}

}  // namespace
}  // namespace sumonav::pci::detail
