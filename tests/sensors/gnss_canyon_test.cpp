// The receiver among buildings: a hand-made north-south street 20 m wide between two 30 m
// tall, 1 km long buildings, antenna 1.5 m above the road in the middle. For a satellite at
// azimuth A and elevation E, with t = tan(E) / |sin(A)| (rise per metre across the street):
//  - the near wall (10 m away, on the satellite's side) blocks the direct path when
//    1.5 + 10 t < 30;
//  - the far wall reflects it (image method) when the reflection point, 1.5 + 10 t high,
//    is under its roof and the reflected ray clears the near roof 20 m on: 1.5 + 30 t > 30;
//    the excess path is then 2 * 10 * cos(E) |sin(A)|.
// Every satellite of the real (nominal) sky over 20 minutes is checked against that.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/building_map.hpp"
#include "sumonav/maps/net_projection.hpp"
#include "sumonav/sensors/gnss_receiver.hpp"
#include "sumonav/sensors/nominal_constellation.hpp"
#include "sumonav/sensors/tracking_noise.hpp"

namespace sumonav::sensors {
namespace {

using units::deg_to_rad;

const Geodetic kOrigin{deg_to_rad(44.2312), deg_to_rad(-76.4860), 80.0};

maps::BuildingMap street() {
  std::vector<maps::ExtrudedBuilding> b;
  b.push_back({"west", {{-40.0, -500.0}, {-10.0, -500.0}, {-10.0, 500.0}, {-40.0, 500.0}}, 30.0});
  b.push_back({"east", {{10.0, -500.0}, {40.0, -500.0}, {40.0, 500.0}, {10.0, 500.0}}, 30.0});
  return maps::BuildingMap(std::move(b));
}

TEST(GnssCanyon, StreetBlocksAndReflectsAsTheGeometrySays) {
  const maps::NetProjection projection = maps::NetProjection::from_location("0.00,0.00", "!", "test", kOrigin);
  const maps::BuildingMap map = street();
  const CanyonVisibility canyon(projection, &map);
  GnssConfig cfg;
  cfg.mask_rad = deg_to_rad(5.0);
  cfg.tracking_threshold_dbhz = 0.0;  // keep every NLOS signal, however weak
  const GpsTime start = gps_from_utc(UtcTime{2021, 6, 16, 14, 0, 0.0});
  GnssConstellation c;
  c.gps = nominal_gps_constellation(start);
  c.ion_alpha = default_ion_alpha();
  c.ion_beta = default_ion_beta();
  const SatelliteSky sky(c, cfg, start, 1200.0, kOrigin, RngStream(1));
  GnssReceiver rx(cfg, sky, &canyon, nullptr, RngStream(2));
  int los = 0;
  int nlos = 0;
  int blocked = 0;
  for (std::size_t k = 0; k < sky.epochs(); k += 60) {
    TruthSample truth;
    truth.t_s = sky.epoch(k).t_s;
    truth.position = projection.to_geodetic(0.0, 0.0, kOrigin.h_m);
    const GnssEpoch ep = rx.observe(k, truth, "");
    const auto expect = [&](int prn, double az, double el, const char* got, double delay) {
      const double s = std::abs(std::sin(az));
      const double t = std::tan(el) / std::max(s, 1e-12);
      const double horizontal_to_far_wall = 10.0 / std::max(s, 1e-12);
      if (std::abs(1.5 + 10.0 * t - 30.0) < 1e-6 || std::abs(1.5 + 30.0 * t - 30.0) < 1e-6) return;
      std::string want = "los";
      if (1.5 + 10.0 * t < 30.0) {
        want = (1.5 + 30.0 * t > 30.0 && horizontal_to_far_wall <= cfg.max_reflection_distance_m) ? "nlos" : "blocked";
      }
      EXPECT_EQ(want, got) << "PRN " << prn << " az " << units::rad_to_deg(az) << " el " << units::rad_to_deg(el);
      if (want == "nlos") {
        EXPECT_NEAR(delay, 20.0 * std::cos(el) * s, 1e-6) << "PRN " << prn;
      }
    };
    for (const GnssSatObservation& o : ep.observations) {
      expect(o.prn, o.azimuth_rad, o.elevation_rad, o.path == SignalPath::los ? "los" : "nlos", o.nlos_delay_m);
      if (o.path == SignalPath::nlos) {
        ++nlos;
        EXPECT_LT(o.cn0_dbhz, cfg.cn0_zenith_dbhz - cfg.reflection_loss_db + 4.0 * cfg.cn0_noise_db);
      } else {
        ++los;
      }
    }
    for (const GnssSatMissing& m : ep.missing) {
      if (m.reason == NotReceivedReason::below_mask) continue;
      ASSERT_EQ(m.reason, NotReceivedReason::blocked);
      expect(m.prn, m.azimuth_rad, m.elevation_rad, "blocked", 0.0);
      ++blocked;
    }
  }
  // The sky must have exercised all three cases.
  EXPECT_GT(los, 10);
  EXPECT_GT(nlos, 3);
  EXPECT_GT(blocked, 3);
}

// The NLOS excess path is part of the true error, and only the drop mode loses the signal.
TEST(GnssCanyon, NlosDelayIsInTheTrueErrorAndDropLosesIt) {
  const maps::NetProjection projection = maps::NetProjection::from_location("0.00,0.00", "!", "test", kOrigin);
  const maps::BuildingMap map = street();
  const CanyonVisibility canyon(projection, &map);
  GnssConfig cfg;
  cfg.tracking_threshold_dbhz = 0.0;
  cfg.mp_sigma_zenith_m = cfg.mp_sigma_horizon_m = 0.0;
  cfg.orbit_clock_sigma_m = cfg.iono_scale_sigma = cfg.tropo_zenith_residual_m = 0.0;
  cfg.dll_bandwidth_hz = 0.01;  // leaves centimetres of code noise
  const GpsTime start = gps_from_utc(UtcTime{2021, 6, 16, 14, 0, 0.0});
  GnssConstellation c;
  c.gps = nominal_gps_constellation(start);
  c.ion_alpha = default_ion_alpha();
  c.ion_beta = default_ion_beta();
  const SatelliteSky sky(c, cfg, start, 600.0, kOrigin, RngStream(1));
  GnssReceiver reflect(cfg, sky, &canyon, nullptr, RngStream(2));
  GnssConfig drop_cfg = cfg;
  drop_cfg.nlos = NlosMode::drop;
  GnssReceiver drop(drop_cfg, sky, &canyon, nullptr, RngStream(2));
  int nlos = 0;
  for (std::size_t k = 0; k < sky.epochs(); k += 30) {
    TruthSample truth;
    truth.t_s = sky.epoch(k).t_s;
    truth.position = projection.to_geodetic(0.0, 0.0, kOrigin.h_m);
    const GnssEpoch a = reflect.observe(k, truth, "");
    const GnssEpoch b = drop.observe(k, truth, "");
    for (const GnssSatObservation& o : a.observations) {
      if (o.path != SignalPath::nlos) continue;
      ++nlos;
      EXPECT_GT(o.nlos_delay_m, 0.0);
      const double noise =
          dll_sigma_m(o.cn0_dbhz, cfg.dll_bandwidth_hz, cfg.correlator_spacing_chips, cfg.coherent_integration_s);
      EXPECT_NEAR(o.true_error_m, o.nlos_delay_m, 5.0 * noise);
      for (const GnssSatObservation& q : b.observations) {
        EXPECT_NE(q.prn, o.prn);
      }
    }
  }
  EXPECT_GT(nlos, 0);
}

// A city of 8 x 8 blocks of 2-6 buildings each, turned 0-40 deg, 6-60 m tall: enough walls
// that an epoch's blocked satellites often reflect, in one batch or alone.
maps::BuildingMap city(RngStream& rng) {
  std::vector<maps::ExtrudedBuilding> b;
  for (int bx = 0; bx < 8; ++bx) {
    for (int by = 0; by < 8; ++by) {
      const double cx = -280.0 + 80.0 * bx;
      const double cy = -280.0 + 80.0 * by;
      const int n = 2 + static_cast<int>(rng.uniform(0.0, 5.0));
      for (int k = 0; k < n; ++k) {
        const double ox = cx + rng.uniform(-18.0, 18.0);
        const double oy = cy + rng.uniform(-18.0, 18.0);
        const double w = rng.uniform(6.0, 22.0);
        const double d = rng.uniform(6.0, 22.0);
        const double turn = deg_to_rad(rng.uniform(0.0, 40.0));
        std::vector<Eigen::Vector2d> ring;
        for (const auto& [u, v] : {std::pair{-w, -d}, std::pair{w, -d}, std::pair{w, d}, std::pair{-w, d}}) {
          ring.emplace_back(ox + 0.5 * (u * std::cos(turn) - v * std::sin(turn)),
                            oy + 0.5 * (u * std::sin(turn) + v * std::cos(turn)));
        }
        b.push_back({"b" + std::to_string(b.size()), ring, rng.uniform(6.0, 60.0)});
      }
    }
  }
  return maps::BuildingMap(std::move(b));
}

TEST(GnssCanyon, TraceAllEqualsTraceOneByOne) {
  const maps::NetProjection projection = maps::NetProjection::from_location("0.00,0.00", "!", "test", kOrigin);
  RngStream rng(8128);
  const maps::BuildingMap map = city(rng);
  const CanyonVisibility canyon(projection, &map);
  int mismatches = 0;
  int nlos = 0;
  int blocked = 0;
  for (int k = 0; k < 300; ++k) {
    // Street points between the blocks, and some anywhere (indoors, in the open).
    const double x = k % 4 == 0 ? rng.uniform(-330.0, 330.0) : -320.0 + 80.0 * std::floor(rng.uniform(0.0, 8.0)) + 40.0;
    const double y = rng.uniform(-330.0, 330.0);
    const CanyonAntenna antenna = canyon.locate(projection.to_geodetic(x, y, 80.0), 1.5);
    const std::size_t n = 1 + static_cast<std::size_t>(rng.uniform(0.0, 50.0));
    std::vector<double> az(n);
    std::vector<double> el(n);
    for (std::size_t q = 0; q < n; ++q) {
      az[q] = rng.uniform(0.0, 2.0 * units::kPi);
      el[q] = deg_to_rad(rng.uniform(-2.0, 88.0));
    }
    for (const bool reflect : {true, false}) {
      std::vector<SignalGeometry> all(n);
      canyon.trace_all(antenna, az, el, reflect, 150.0, all);
      for (std::size_t q = 0; q < n; ++q) {
        const SignalGeometry one = canyon.trace(antenna, az[q], el[q], reflect, 150.0);
        if (one.kind != all[q].kind || one.extra_delay_m != all[q].extra_delay_m ||
            one.facade_normal_enu != all[q].facade_normal_enu) {
          ++mismatches;
        }
        nlos += one.kind == SignalGeometry::Kind::nlos ? 1 : 0;
        blocked += one.kind == SignalGeometry::Kind::blocked ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  // Both outcomes often enough for the comparison to mean something.
  EXPECT_GT(nlos, 300);
  EXPECT_GT(blocked, 300);
  std::vector<SignalGeometry> two(2);
  const std::vector<double> one_angle{0.5};
  EXPECT_THROW(canyon.trace_all(CanyonAntenna{}, one_angle, one_angle, true, 150.0, two), DataError);
}

}  // namespace
}  // namespace sumonav::sensors
