// Statistical consistency of the Kalman filter core: NEES and NIS inside chi-square bounds over
// Monte Carlo runs, and mis-tuned filters detected (nav/include/sumonav/nav/kalman.hpp).

#include "kalman_test_common.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "sumonav/core/chi_square.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/nav/kalman.hpp"
#include "sumonav/nav/kalman_discretisation_expm.hpp"

namespace sumonav::nav {
namespace {

using test::Mat2;
using test::Vec2;

using Mat3 = Eigen::Matrix<double, 3, 3>;
using Vec3 = Eigen::Matrix<double, 3, 1>;

struct ConsistencyResult {
  std::vector<double> nees_sum;      // per check epoch, summed over runs (dof 3 * runs)
  std::vector<double> nis_vec_sum;   // per vector-update epoch (dof 2 * runs)
  std::vector<double> nis_scal_sum;  // per scalar-update pair epoch (dof 2 * runs: 2 scalars)
};

// States: position [m], velocity [m/s], Gauss-Markov sensor bias [m]. Truth follows the
// filter's own model exactly. 10 Hz prediction, 1 Hz GNSS-like measurement of (p + b, v):
// even seconds as one 2-vector update, odd seconds as two sequential scalar updates without
// feedback in between (exercises nu = innovation - H x). Closed loop: after each epoch the
// owner feeds take_error() back into its nominal state.
ConsistencyResult run_consistency(int runs, double filter_q_scale) {
  const double dt = 0.1;
  const double tau = 20.0;
  Mat3 f = Mat3::Zero();
  f(0, 1) = 1.0;
  f(2, 2) = -1.0 / tau;
  Mat3 qc = Mat3::Zero();
  qc(1, 1) = 0.04;                   // white acceleration PSD
  qc(2, 2) = 2.0 * 1.5 * 1.5 / tau;  // bias sigma 1.5 m
  const Discrete<3> truth_model = discretize_van_loan<3>(f, qc, dt);
  const Discrete<3> filter_model = discretize_van_loan<3>(f, qc * filter_q_scale, dt);
  const Mat3 qd_chol = Eigen::LLT<Mat3>(truth_model.qd).matrixL();
  const Vec3 p0_sd(5.0, 1.0, 1.5);
  const Mat3 p0 = p0_sd.cwiseAbs2().asDiagonal();
  Eigen::Matrix<double, 2, 3> h;
  h << 1.0, 0.0, 1.0, 0.0, 1.0, 0.0;
  const Vec2 r_sd(2.0, 0.1);
  const Mat2 r = r_sd.cwiseAbs2().asDiagonal();
  const GateConfig gate = GateConfig::disabled();  // consistency must not be helped by gating

  const int steps = 1000;  // 100 s
  const std::vector<int> check_steps = {10, 50, 200, 500, 1000};
  ConsistencyResult out;
  out.nees_sum.assign(check_steps.size(), 0.0);
  out.nis_vec_sum.assign(50, 0.0);
  out.nis_scal_sum.assign(50, 0.0);
  for (int run = 0; run < runs; ++run) {
    RngStream rng = RngStream::derive(77, static_cast<std::uint64_t>(run), 0, "kf-consistency");
    Vec3 truth;
    for (int i = 0; i < 3; ++i) truth(i) = p0_sd(i) * rng.normal();
    Vec3 nominal = Vec3::Zero();
    ErrorStateKf<3> kf(p0);
    std::size_t check = 0;
    int vec_epoch = 0;
    int scal_epoch = 0;
    for (int k = 1; k <= steps; ++k) {
      Vec3 w;
      for (int i = 0; i < 3; ++i) w(i) = rng.normal();
      const Vec3 truth_next = truth_model.phi * truth + qd_chol * w;
      truth = truth_next;
      const Vec3 nominal_next = filter_model.phi * nominal;
      nominal = nominal_next;
      kf.set_time(k * dt);
      kf.predict(filter_model);
      if (k % 10 == 0) {
        const Vec2 z = h * truth + Vec2(r_sd(0) * rng.normal(), r_sd(1) * rng.normal());
        const Vec2 innovation = z - h * nominal;
        if ((k / 10) % 2 == 0) {
          const UpdateRecord rec = kf.update<2>(h, innovation, r, gate, "pv");
          out.nis_vec_sum[static_cast<std::size_t>(vec_epoch++)] += rec.nis;
        } else {
          const UpdateRecord a = kf.update_scalar(h.row(0), innovation(0), r(0, 0), gate, "p");
          const UpdateRecord b = kf.update_scalar(h.row(1), innovation(1), r(1, 1), gate, "v");
          out.nis_scal_sum[static_cast<std::size_t>(scal_epoch++)] += a.nis + b.nis;
        }
        nominal += kf.take_error();
        EXPECT_EQ(kf.x().squaredNorm(), 0.0);
      }
      if (check < check_steps.size() && k == check_steps[check]) {
        const Vec3 e = truth - nominal;
        out.nees_sum[check++] += e.dot(Eigen::LLT<Mat3>(kf.P()).solve(e));
      }
    }
  }
  return out;
}

struct Interval {
  double lo, hi;
};
Interval chi2_interval95(double dof) {
  return {chi_square_quantile_upper(0.975, dof), chi_square_quantile_upper(0.025, dof)};
}

TEST(KalmanConsistency, NeesAndNisInsideChiSquareBoundsOver200Runs) {
  const int runs = 200;
  const ConsistencyResult res = run_consistency(runs, 1.0);
  const Interval nees = chi2_interval95(3.0 * runs);
  for (std::size_t i = 0; i < res.nees_sum.size(); ++i) {
    EXPECT_GT(res.nees_sum[i], nees.lo) << "check " << i;
    EXPECT_LT(res.nees_sum[i], nees.hi) << "check " << i;
  }
  std::printf(
      "[ figures  ] average NEES per run at checks: %.3f %.3f %.3f %.3f %.3f "
      "(3 dof, 95%% band [%.3f, %.3f])\n",
      res.nees_sum[0] / runs, res.nees_sum[1] / runs, res.nees_sum[2] / runs, res.nees_sum[3] / runs,
      res.nees_sum[4] / runs, nees.lo / runs, nees.hi / runs);
  // NIS: each epoch's sum over runs ~ chi2(2 runs). 100 epochs tested at 95 %; allow the few
  // expected excursions (binomial(100, 0.05): P(> 12) < 0.003), and check the pooled total.
  const Interval nis = chi2_interval95(2.0 * runs);
  int outside = 0;
  double total = 0.0;
  for (const std::vector<double>* v : {&res.nis_vec_sum, &res.nis_scal_sum}) {
    for (const double s : *v) {
      outside += (s < nis.lo || s > nis.hi) ? 1 : 0;
      total += s;
    }
  }
  EXPECT_LE(outside, 12);
  const Interval pooled = chi2_interval95(2.0 * runs * 100.0);
  EXPECT_GT(total, pooled.lo);
  EXPECT_LT(total, pooled.hi);
  std::printf(
      "[ figures  ] NIS: %d of 100 epochs outside the 95%% band; pooled average "
      "%.4f per 2 dof (band [%.4f, %.4f])\n",
      outside, total / (runs * 100.0), pooled.lo / (runs * 100.0), pooled.hi / (runs * 100.0));
}

// Power of the test above: an overconfident filter (Q / 10) and a pessimistic one (Q x 10)
// are both detected.
TEST(KalmanConsistency, MisTunedFiltersAreDetected) {
  const int runs = 200;
  const Interval nees = chi2_interval95(3.0 * runs);
  const ConsistencyResult over = run_consistency(runs, 0.1);
  const ConsistencyResult under = run_consistency(runs, 10.0);
  EXPECT_GT(over.nees_sum.back(), nees.hi);
  EXPECT_LT(under.nees_sum.back(), nees.lo);
}

}  // namespace
}  // namespace sumonav::nav
