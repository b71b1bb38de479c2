// The truth reaches only methods named oracle: the same drive navigated twice, the second time
// with its truth perturbed, gives every other method's solutions bit for bit, while the oracle's
// change (the perturbation reaches what may read it).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lc_test_support.hpp"
#include "sumonav/sim/nav_session.hpp"

namespace sumonav::sim {
namespace {

using nav::test::SensorStream;

TruthSample truth_sample(const nav::test::TruthPoint& p, double azimuth_offset_rad, double east_offset_m) {
  TruthSample t;
  t.t_s = p.t_s;
  t.position = p.position;
  const double r = earth::r_normal(p.position.lat_rad) * std::cos(p.position.lat_rad);
  t.position.lon_rad += east_offset_m / r;
  t.v_enu = p.v_enu;
  t.azimuth_rad = p.azimuth_rad + azimuth_offset_rad;
  t.w_ib_b = p.w_ib_b;
  t.f_b = p.f_b;
  t.forward_speed_mps = p.input.odo_speed_mps;
  return t;
}

using Rows = std::map<std::string, std::vector<NavSolution>>;  // by method

Rows navigate(const SensorStream& s, const nav::test::Drive& d, double azimuth_offset_rad, double east_offset_m,
              nav::LcPciTarget target) {
  NavSessionConfig c;
  c.schemes = {nav::Scheme::lc2d};
  c.methods = {"kf", "kf-pci", "kf-oracle"};
  c.filters.lc2d_pci.target = target;
  c.filters.lc2d_pci.pseudo_outage.horizon_s = 120.0;
  c.output_rate_hz = 1.0;
  c.imu_step_s = d.dt_s;
  std::vector<sensors::Outage> outages(2);
  outages[0].start_s = 330.0;
  outages[1].start_s = 600.0;
  for (sensors::Outage& o : outages) {
    o.duration_s = 120.0;
    o.visible = {0};
  }
  NavSession session(c, outages, "isolation");
  Rows rows;
  session.set_row_sink([&](const NavRow& r) { rows[std::string(r.method)].push_back(*r.solution); });
  const std::size_t odo_every = 10;
  const std::size_t gnss_every = 100;
  for (std::size_t k = 0; k < s.imu.size(); ++k) {
    if (k % odo_every == 0) session.on_odometer(s.odo[k / odo_every]);
    const TruthSample t = truth_sample(d.points[k], azimuth_offset_rad, east_offset_m);
    session.on_imu(s.imu[k], &t);
    if (k > 0 && k % gnss_every == 0) {
      GnssEpoch e;
      e.t_s = s.imu[k].t_s;
      e.fix = s.gnss[k / gnss_every];
      session.on_gnss(e, false);
    }
  }
  return rows;
}

bool same(const NavSolution& a, const NavSolution& b) {
  return a.t_s == b.t_s && a.position.lat_rad == b.position.lat_rad && a.position.lon_rad == b.position.lon_rad &&
         a.azimuth_rad == b.azimuth_rad && a.v_enu == b.v_enu;
}

class TruthIsolation : public ::testing::TestWithParam<nav::LcPciTarget> {};

TEST_P(TruthIsolation, PerturbedTruthChangesOnlyTheOracle) {
  const nav::test::Drive d = nav::test::make_drive(800.0);
  nav::test::SensorErrorModel e;
  e.enabled = true;
  e.gyro_bias_const_sigma = 5e-3;
  e.gyro_bias_sigma0 = 1e-3;
  e.gyro_bias_gm_sigma = 1e-3;
  e.gyro_arw = 5e-4;
  e.odo_white = 0.1;
  e.gnss_pos_sigma = 2.5;
  e.gnss_vel_sigma = 0.1;
  const SensorStream s = nav::test::make_stream(d, e, 11);
  const Rows plain = navigate(s, d, 0.0, 0.0, GetParam());
  const Rows perturbed = navigate(s, d, 0.05, 30.0, GetParam());
  for (const std::string method : {"kf", "kf-pci"}) {
    ASSERT_EQ(plain.at(method).size(), perturbed.at(method).size()) << method;
    ASSERT_GT(plain.at(method).size(), 500u) << method;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < plain.at(method).size(); ++i) {
      if (!same(plain.at(method)[i], perturbed.at(method)[i])) ++differ;
    }
    EXPECT_EQ(differ, 0u) << method << " read the truth";
  }
  std::size_t oracle_differ = 0;
  for (std::size_t i = 0; i < plain.at("kf-oracle").size(); ++i) {
    if (!same(plain.at("kf-oracle")[i], perturbed.at("kf-oracle")[i])) ++oracle_differ;
  }
  EXPECT_GT(oracle_differ, 100u);  // the outage epochs: the oracle reads the perturbed azimuth
}

INSTANTIATE_TEST_SUITE_P(Targets, TruthIsolation,
                         ::testing::Values(nav::LcPciTarget::posterior_residual, nav::LcPciTarget::prior_residual,
                                           nav::LcPciTarget::pseudo_outage),
                         [](const ::testing::TestParamInfo<nav::LcPciTarget>& i) { return nav::to_string(i.param); });

}  // namespace
}  // namespace sumonav::sim
