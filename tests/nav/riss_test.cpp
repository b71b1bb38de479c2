// RISS mechanization against analytic truth (riss_test_support.hpp builds exact inertial
// measurements from closed-form motions). Figures quoted in docs/riss.md come from here.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <sstream>
#include <string>

#include "riss_test_support.hpp"
#include "sumonav/core/earth.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/nav/riss.hpp"

// Counts heap allocations so that a test can check that the steps never allocate.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace sumonav::nav {
namespace {

using test::constant_motion;
using test::Motion;
using test::run_against_truth;
using test::RunErrors;
using units::deg_to_rad;
using units::kPi;

std::string sci(double x) {
  std::ostringstream os;
  os.precision(3);
  os << std::scientific << x;
  return os.str();
}

const Geodetic kKingston{deg_to_rad(44.2312), deg_to_rad(-76.4860), 75.0};

// (a) Stationary: w_z = w_ie sin(lat) (and the tilted projection in 3D), f = gravity only.
TEST(Riss2d, StationaryVehicleStaysPutAndKeepsAzimuth) {
  const Motion m = constant_motion(0.0, deg_to_rad(40.0), 0.0);
  test::TruthGenerator truth(m, kKingston, 0.01);
  const test::TruthPoint p0 = truth.current();
  EXPECT_NEAR(p0.input.w_z_radps, earth::kOmegaIe * std::sin(kKingston.lat_rad), 1e-18);
  const RunErrors e = run_against_truth(m, kKingston, 0.01, 60000, false);
  EXPECT_LT(e.max_horizontal_m, 1e-6);
  EXPECT_LT(e.max_azimuth_rad, 1e-9);
}

TEST(Riss3d, StationaryVehicleOnASlopeStaysPutAndRecoversTilt) {
  const Motion m = constant_motion(0.0, deg_to_rad(200.0), 0.0, deg_to_rad(3.0), deg_to_rad(-2.0));
  const RunErrors e = run_against_truth(m, kKingston, 0.01, 60000, true);
  EXPECT_LT(e.max_horizontal_m, 1e-6);
  EXPECT_LT(e.max_up_m, 1e-6);
  EXPECT_LT(e.max_azimuth_rad, 1e-9);
  // Exact up to rounding once the north component of normal gravity is modelled (a scalar-g
  // tilt would be off by g_north / g = 4e-8 rad at 75 m).
  EXPECT_LT(e.max_pitch_rad, 1e-9);
  EXPECT_LT(e.max_roll_rad, 1e-9);
}

// (b) Straight lines (rhumb lines) at 20 m/s for 600 s.
TEST(Riss2d, StraightLinesAtConstantSpeed) {
  for (const double az_deg : {0.0, 90.0, 45.0, 225.0, 300.0}) {
    const RunErrors e =
        run_against_truth(constant_motion(20.0, deg_to_rad(az_deg), 0.0), kKingston, 0.01, 60000, false);
    // The issue asks for < 1e-3 m; the measured floor (<= 2e-5 m, due east) is rounding:
    // each step adds a ~4e-8 rad increment to |lon| ~ 1.3 rad, up to 0.5 ulp = 0.5 nm off.
    EXPECT_LT(e.final_horizontal_m, 1e-4) << "azimuth " << az_deg;
    EXPECT_LT(e.max_azimuth_rad, 1e-9) << "azimuth " << az_deg;
    RecordProperty("line2d_final_m_az" + std::to_string(static_cast<int>(az_deg)), sci(e.final_horizontal_m));
  }
}

TEST(Riss3d, StraightLinesAtConstantSpeed) {
  for (const double az_deg : {0.0, 90.0, 45.0, 225.0}) {
    const RunErrors e = run_against_truth(constant_motion(20.0, deg_to_rad(az_deg), 0.0), kKingston, 0.01, 60000, true);
    EXPECT_LT(e.final_horizontal_m, 1e-4) << "azimuth " << az_deg;
    EXPECT_LT(e.max_up_m, 1e-6) << "azimuth " << az_deg;
    EXPECT_LT(e.max_azimuth_rad, 1e-9) << "azimuth " << az_deg;
    EXPECT_LT(e.max_pitch_rad, 1e-9) << "azimuth " << az_deg;
    EXPECT_LT(e.max_roll_rad, 1e-9) << "azimuth " << az_deg;
  }
}

// (c) Circle of radius v / omega. The trapezoidal rule turns every chord of the arc into
// dt cos(omega dt / 2) times the unit chord direction instead of 2 sin(omega dt / 2) / omega,
// i.e. it flies a circle of radius R (1 - (omega dt)^2 / 12) through the same start point
// and tangent: the error is R (omega dt)^2 / 12 |e^(i theta) - 1|, largest (v omega dt^2 / 6)
// at half laps, zero at whole laps, and it does not grow with the number of laps.
constexpr double kCircleSpeed = 10.0;
constexpr double kCircleRate = kPi / 16.0;  // 32 s per lap, radius 50.9 m, 1.96 m/s^2 lateral

double circle_bound_m(double dt_s) { return kCircleSpeed * kCircleRate * dt_s * dt_s / 6.0; }

TEST(Riss2d, CircleErrorMatchesTrapezoidTheoryAndDoesNotGrow) {
  // Left turn (A decreasing), 18.5 laps = 592 s at 100 Hz.
  const Motion m = constant_motion(kCircleSpeed, deg_to_rad(10.0), -kCircleRate);
  const RunErrors e = run_against_truth(m, kKingston, 0.01, 59200, false);
  const double bound = circle_bound_m(0.01);
  EXPECT_LT(e.max_horizontal_m, 1.1 * bound);
  EXPECT_GT(e.final_horizontal_m, 0.8 * bound);  // half lap: the theory's maximum
  EXPECT_LT(e.max_azimuth_rad, 1e-9);
  RecordProperty("circle2d_final_m", sci(e.final_horizontal_m));
  RecordProperty("circle2d_bound_m", sci(bound));
}

TEST(Riss2d, CircleErrorIsSecondOrderInDt) {
  const Motion m = constant_motion(kCircleSpeed, deg_to_rad(10.0), -kCircleRate);
  // 2.5 laps = 80 s, an integer number of steps for every dt.
  const double e1 = run_against_truth(m, kKingston, 0.02, 4000, false).final_horizontal_m;
  const double e2 = run_against_truth(m, kKingston, 0.01, 8000, false).final_horizontal_m;
  const double e4 = run_against_truth(m, kKingston, 0.005, 16000, false).final_horizontal_m;
  EXPECT_NEAR(e1 / e2, 4.0, 0.2);
  EXPECT_NEAR(e2 / e4, 4.0, 0.2);
  RecordProperty("circle2d_e_dt20ms", sci(e1));
  RecordProperty("circle2d_e_dt10ms", sci(e2));
  RecordProperty("circle2d_e_dt5ms", sci(e4));
}

TEST(Riss3d, CircleOnBankedRoadRecoversRollAndPosition) {
  // Right turn (A increasing) on a road banked 4 deg into the turn (right side down).
  const Motion m = constant_motion(kCircleSpeed, deg_to_rad(250.0), kCircleRate, 0.0, deg_to_rad(4.0));
  const RunErrors e = run_against_truth(m, kKingston, 0.01, 59200, true);
  EXPECT_LT(e.max_roll_rad, 1e-9);
  EXPECT_LT(e.max_pitch_rad, 1e-9);
  EXPECT_LT(e.max_azimuth_rad, 1e-9);
  EXPECT_LT(e.max_horizontal_m, 1.1 * circle_bound_m(0.01));
  EXPECT_LT(e.max_up_m, 1e-6);
}

// (d) Constant-slope climb: pitch exactly from f_y - a_odo, height from v sin p.
TEST(Riss3d, ConstantSlopeClimbRecoversPitchAndHeight) {
  const double pitch = deg_to_rad(5.0);
  const Motion m = constant_motion(15.0, deg_to_rad(60.0), 0.0, pitch);
  const RunErrors e = run_against_truth(m, kKingston, 0.01, 60000, true);  // climbs 784 m
  EXPECT_LT(e.max_pitch_rad, 1e-9);
  EXPECT_LT(e.max_roll_rad, 1e-9);
  EXPECT_LT(e.final_up_m, 1e-5);
  EXPECT_LT(e.final_horizontal_m, 1e-3);
  EXPECT_LT(e.max_velocity_mps, 1e-8);
}

Motion accelerating_climb() {
  Motion m = constant_motion(0.0, deg_to_rad(330.0), 0.0, deg_to_rad(4.0));
  m.speed = [](double t) { return 2.0 + 0.5 * t; };
  m.speed_dot = [](double) { return 0.5; };
  return m;
}

TEST(Riss3d, AcceleratingClimbNeedsTheOdometerAcceleration) {
  const RunErrors e = run_against_truth(accelerating_climb(), kKingston, 0.01, 4000, true);
  EXPECT_LT(e.max_pitch_rad, 1e-9);
  EXPECT_LT(e.final_up_m, 1e-4);
  EXPECT_LT(e.final_horizontal_m, 1e-4);

  // Without a_odo the pitch absorbs the acceleration: asin((g sin p + a)/g) - p ~ a / g.
  test::TruthGenerator truth(accelerating_climb(), kKingston, 0.01);
  RissInput u = truth.current().input;
  u.odo_accel_mps2 = 0.0;
  const Riss3dState s = riss3d_init(kKingston, 0.0, u);
  EXPECT_GT(s.pitch_rad - deg_to_rad(4.0), 0.045);
}

// (e) Roll: sign of the v w_z term and the bank.
TEST(Riss3d, RollFromTurnsAndBanks) {
  struct Case {
    double az_rate, roll_deg;
  };
  for (const Case c : {Case{0.15, 0.0}, Case{-0.15, 0.0}, Case{0.0, 3.0}, Case{-0.12, -5.0}, Case{0.12, 6.0}}) {
    const Motion m = constant_motion(15.0, deg_to_rad(20.0), c.az_rate, deg_to_rad(2.0), deg_to_rad(c.roll_deg));
    const RunErrors e = run_against_truth(m, kKingston, 0.01, 6000, true);
    EXPECT_LT(e.max_roll_rad, 1e-9) << c.az_rate << " " << c.roll_deg;
    EXPECT_LT(e.max_pitch_rad, 1e-9) << c.az_rate << " " << c.roll_deg;
    EXPECT_LT(e.max_azimuth_rad, 1e-9) << c.az_rate << " " << c.roll_deg;
    EXPECT_LT(e.max_horizontal_m, 1e-4) << c.az_rate << " " << c.roll_deg;
  }
}

// A winding, hilly road with varying speed (roll 0, where the 3D RISS model is exact):
// second-order convergence with time-varying inputs.
Motion winding_hilly_road() {
  constexpr double kTwoPi = 2.0 * kPi;
  Motion m;
  m.speed = [=](double t) { return 12.0 + 3.0 * std::sin(kTwoPi * t / 30.0); };
  m.speed_dot = [=](double t) { return 3.0 * kTwoPi / 30.0 * std::cos(kTwoPi * t / 30.0); };
  m.azimuth = [=](double t) { return 1.0 + 0.8 * std::sin(kTwoPi * t / 25.0); };
  m.azimuth_dot = [=](double t) { return 0.8 * kTwoPi / 25.0 * std::cos(kTwoPi * t / 25.0); };
  m.pitch = [=](double t) { return 0.06 * std::sin(kTwoPi * t / 40.0); };
  m.pitch_dot = [=](double t) { return 0.06 * kTwoPi / 40.0 * std::cos(kTwoPi * t / 40.0); };
  return m;
}

TEST(Riss3d, WindingHillyRoadIsSecondOrderInDt) {
  const Motion m = winding_hilly_road();
  const RunErrors e1 = run_against_truth(m, kKingston, 0.02, 6000, true);  // 120 s
  const RunErrors e2 = run_against_truth(m, kKingston, 0.01, 12000, true);
  const RunErrors e4 = run_against_truth(m, kKingston, 0.005, 24000, true);
  EXPECT_NEAR(e1.max_horizontal_m / e2.max_horizontal_m, 4.0, 0.4);
  EXPECT_NEAR(e2.max_horizontal_m / e4.max_horizontal_m, 4.0, 0.4);
  EXPECT_NEAR(e1.max_azimuth_rad / e2.max_azimuth_rad, 4.0, 0.4);
  EXPECT_LT(e2.max_horizontal_m, 1e-3);
  EXPECT_LT(e2.max_up_m, 1e-4);
  EXPECT_LT(e2.max_pitch_rad, 1e-9);
  RecordProperty("hilly3d_max_m_dt20ms", sci(e1.max_horizontal_m));
  RecordProperty("hilly3d_max_m_dt10ms", sci(e2.max_horizontal_m));
  RecordProperty("hilly3d_max_m_dt5ms", sci(e4.max_horizontal_m));
}

TEST(Riss2d, LeftTurnHasPositiveGyroAndDecreasingAzimuth) {
  RissInput u;
  u.odo_speed_mps = 0.0;
  u.w_z_radps = earth::kOmegaIe * std::sin(kKingston.lat_rad) + 0.1;
  Riss2dState s = riss2d_init(kKingston, 1.0, u);
  for (int k = 1; k <= 100; ++k) {
    u.t_s = 0.01 * k;
    s = riss2d_step(s, u);
  }
  EXPECT_NEAR(s.azimuth_rad, 0.9, 1e-12);
  EXPECT_NEAR(s.t_s, 1.0, 1e-12);
}

TEST(Riss2d, AzimuthStaysInZeroToTwoPi) {
  RissInput u;
  u.odo_speed_mps = 5.0;
  u.w_z_radps = 0.5;  // left turn through north
  Riss2dState s = riss2d_init(kKingston, 0.2, u);
  for (int k = 0; k < 2000; ++k) {
    s = riss2d_step(s, u, 0.01);
    ASSERT_GE(s.azimuth_rad, 0.0);
    ASSERT_LT(s.azimuth_rad, 2.0 * kPi);
  }
}

TEST(Riss, StoredRatesEqualThePublicRateFunctions) {
  const Motion m = winding_hilly_road();
  test::TruthGenerator truth(m, kKingston, 0.01);
  Riss2dState s2 = riss2d_init(kKingston, m.azimuth(0.0), truth.current().input);
  Riss3dState s3 = riss3d_init(kKingston, m.azimuth(0.0), truth.current().input);
  for (int k = 0; k < 500; ++k) {
    truth.advance();
    s2 = riss2d_step(s2, truth.current().input, 0.01);
    s3 = riss3d_step(s3, truth.current().input, 0.01);
  }
  const RissRates r2 = riss2d_rates(s2.position, s2.azimuth_rad, s2.speed_mps, s2.w_z_radps, s2.earth);
  EXPECT_NEAR(s2.rates.azimuth_rate_radps, r2.azimuth_rate_radps, 1e-15);
  EXPECT_NEAR(s2.rates.lat_rate_radps, r2.lat_rate_radps, 1e-20);
  EXPECT_NEAR(s2.rates.lon_rate_radps, r2.lon_rate_radps, 1e-20);
  const RissRates r3 =
      riss3d_rates(s3.position, s3.azimuth_rad, s3.pitch_rad, s3.roll_rad, s3.speed_mps, s3.w_z_radps, s3.earth);
  EXPECT_NEAR(s3.rates.azimuth_rate_radps, r3.azimuth_rate_radps, 1e-14);
  EXPECT_NEAR(s3.rates.lat_rate_radps, r3.lat_rate_radps, 1e-20);
  EXPECT_NEAR(s3.rates.lon_rate_radps, r3.lon_rate_radps, 1e-20);
  EXPECT_NEAR(s3.rates.h_rate_mps, r3.h_rate_mps, 1e-13);
  const double v = s3.speed_mps;
  EXPECT_NEAR(s3.v_enu.x(), v * std::sin(s3.azimuth_rad) * std::cos(s3.pitch_rad), 1e-12);
  EXPECT_NEAR(s3.v_enu.y(), v * std::cos(s3.azimuth_rad) * std::cos(s3.pitch_rad), 1e-12);
  EXPECT_NEAR(s3.v_enu.z(), v * std::sin(s3.pitch_rad), 1e-12);
}

TEST(Riss, ReevaluateRefreshesDerivedFieldsAfterACorrection) {
  RissInput u;
  u.odo_speed_mps = 12.0;
  u.w_z_radps = 0.02;
  u.f_y_mps2 = 0.3;
  u.f_x_mps2 = -0.1;
  Riss3dState s = riss3d_init(kKingston, 0.5, u);
  s.azimuth_rad = -0.25;       // a filter's correction, deliberately outside [0, 2pi)
  s.position.lat_rad += 2e-4;  // beyond the LocalEarth limits
  const Riss3dState r = riss3d_reevaluate(s);
  EXPECT_NEAR(r.azimuth_rad, 2.0 * kPi - 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(r.earth.lat_ref_rad, s.position.lat_rad);
  EXPECT_NEAR(r.v_enu.x(), 12.0 * std::sin(-0.25) * std::cos(r.pitch_rad), 1e-12);
  const RissRates expect =
      riss3d_rates(r.position, r.azimuth_rad, r.pitch_rad, r.roll_rad, r.speed_mps, r.w_z_radps, r.earth);
  EXPECT_EQ(r.rates.azimuth_rate_radps, expect.azimuth_rate_radps);
}

TEST(Riss, StepsDoNotAllocate) {
  const Motion m = winding_hilly_road();
  test::TruthGenerator truth(m, kKingston, 0.01);
  std::vector<RissInput> inputs;
  for (int k = 0; k < 1000; ++k) {
    truth.advance();
    inputs.push_back(truth.current().input);
  }
  RissInput u0;
  u0.odo_speed_mps = m.speed(0.0);
  Riss2dState s2 = riss2d_init(kKingston, 1.0, u0);
  Riss3dState s3 = riss3d_init(kKingston, 1.0, u0);
  OdometerDifferentiator odo(5);
  const long before = g_allocations.load();
  for (const RissInput& u : inputs) {
    s2 = riss2d_step(s2, u, 0.01);
    s3 = riss3d_step(s3, u, 0.01);
    odo.push(u.t_s, u.odo_speed_mps);
  }
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_GT(s2.t_s, 9.99);
}

TEST(Riss, BadInputThrowsDataError) {
  RissInput u;
  u.odo_speed_mps = 10.0;
  const Riss2dState s2 = riss2d_init(kKingston, 0.0, u);
  const Riss3dState s3 = riss3d_init(kKingston, 0.0, u);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(riss2d_step(s2, u, 0.0), DataError);
  EXPECT_THROW(riss2d_step(s2, u, -0.01), DataError);
  EXPECT_THROW(riss3d_step(s3, u, nan), DataError);
  RissInput bad = u;
  bad.w_z_radps = nan;
  EXPECT_THROW(riss2d_step(s2, bad, 0.01), DataError);
  EXPECT_THROW(riss3d_step(s3, bad, 0.01), DataError);
  bad = u;
  bad.odo_speed_mps = std::numeric_limits<double>::infinity();
  EXPECT_THROW(riss2d_step(s2, bad, 0.01), DataError);
  EXPECT_THROW(riss3d_step(s3, bad, 0.01), DataError);
  // A finite rate no vehicle turns at (the bug: lc2d integrated a 1e308 rad/s sample, tc3d only
  // refused it through the roll at speed): half a turn or more per step, at speed or standing.
  for (const double speed : {10.0, 0.0}) {
    bad = u;
    bad.odo_speed_mps = speed;
    bad.w_z_radps = 1e308;
    EXPECT_THROW(riss2d_step(s2, bad, 0.01), DataError) << speed;
    EXPECT_THROW(riss3d_step(s3, bad, 0.01), DataError) << speed;
    bad.w_z_radps = -kPi / 0.01;
    EXPECT_THROW(riss2d_step(s2, bad, 0.01), DataError) << speed;
    bad.w_z_radps = 0.99 * kPi / 0.01;  // just below half a turn: integrated
    EXPECT_NO_THROW(riss2d_step(s2, bad, 0.01)) << speed;
  }
  bad = u;
  bad.f_y_mps2 = 12.0;  // (f_y - a_odo) / g > 1
  EXPECT_THROW(riss3d_step(s3, bad, 0.01), DataError);
  bad = u;
  bad.f_x_mps2 = nan;
  EXPECT_THROW(riss3d_step(s3, bad, 0.01), DataError);
  bad = u;
  bad.odo_accel_mps2 = nan;
  EXPECT_THROW(riss3d_init(kKingston, 0.0, bad), DataError);
  EXPECT_THROW(riss2d_init(Geodetic{kPi / 2, 0.0, 0.0}, 0.0, u), DataError);
  EXPECT_THROW(riss3d_init(Geodetic{nan, 0.0, 0.0}, 0.0, u), DataError);
  try {
    riss2d_step(s2, u, -1.0);
    FAIL() << "no throw";
  } catch (const DataError& e) {
    EXPECT_EQ(e.where(), "riss2d_step");
    EXPECT_NE(std::string(e.what()).find("dt_s"), std::string::npos) << e.what();
  }
}

TEST(LocalEarth, LinearModelMatchesCoreModelWithinItsLimits) {
  const LocalEarth e = local_earth_at(kKingston.lat_rad, kKingston.h_m);
  for (const double dlat : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    for (const double dh : {-1.0, 0.0, 1.0}) {
      const double lat = kKingston.lat_rad + dlat * LocalEarth::kMaxLatOffsetRad;
      const double h = kKingston.h_m + dh * LocalEarth::kMaxHeightOffsetM;
      EXPECT_TRUE(e.near(lat, h));
      EXPECT_NEAR(e.r_meridian(lat) / earth::r_meridian(lat), 1.0, 1e-10);
      EXPECT_NEAR(e.r_normal(lat) / earth::r_normal(lat), 1.0, 1e-10);
      EXPECT_NEAR(e.gravity(lat, h), -earth::gravity_enu(lat, h).z(), 1e-8);
    }
  }
  EXPECT_FALSE(e.near(kKingston.lat_rad + 1.1 * LocalEarth::kMaxLatOffsetRad, kKingston.h_m));
  EXPECT_FALSE(e.near(kKingston.lat_rad, kKingston.h_m - 1.1 * LocalEarth::kMaxHeightOffsetM));
  EXPECT_FALSE(LocalEarth{}.near(0.0, 0.0));
  EXPECT_NEAR(e.dg_dh_ps2, -3.08e-6, 0.02e-6);
}

TEST(OdometerDifferentiator, ExactForLinearSpeedAndLagsHalfTheWindow) {
  OdometerDifferentiator d(5);
  EXPECT_FALSE(d.ready());
  EXPECT_EQ(d.acceleration_mps2(), 0.0);
  for (int k = 0; k < 20; ++k) {
    const double t = 0.1 * k;
    d.push(t, 3.0 + 0.7 * t);
    if (k >= 1) {
      EXPECT_TRUE(d.ready());
      EXPECT_NEAR(d.acceleration_mps2(), 0.7, 1e-12) << k;
      EXPECT_NEAR(d.speed_mps(t + 0.05), 3.0 + 0.7 * (t + 0.05), 1e-12);
    }
  }
  EXPECT_NEAR(d.delay_s(), 0.2, 1e-12);  // (5 - 1) / 2 intervals of 0.1 s
}

TEST(OdometerDifferentiator, ParabolaGivesTheDerivativeAtTheWindowCentre) {
  // v = c t^2 sampled irregularly-free at 10 Hz: the LS slope of a symmetric window is the
  // exact derivative 2 c t at the window's mean time.
  OdometerDifferentiator d(7);
  const double c = 0.3;
  for (int k = 0; k < 30; ++k) d.push(0.1 * k, c * 0.01 * k * k);
  const double t_mean = 2.9 - d.delay_s();
  EXPECT_NEAR(d.delay_s(), 0.3, 1e-12);
  EXPECT_NEAR(d.acceleration_mps2(), 2.0 * c * t_mean, 1e-12);
}

TEST(OdometerDifferentiator, WindowTwoIsTheBackwardDifferenceAndHandlesIrregularTimes) {
  OdometerDifferentiator d(2);
  d.push(1.0, 5.0);
  d.push(1.13, 5.26);
  EXPECT_NEAR(d.acceleration_mps2(), 2.0, 1e-12);
  d.push(1.20, 5.26);
  EXPECT_NEAR(d.acceleration_mps2(), 0.0, 1e-12);
  d.reset();
  EXPECT_FALSE(d.ready());
}

TEST(OdometerDifferentiator, RejectsBadConfigurationAndData) {
  EXPECT_THROW(OdometerDifferentiator(1), ConfigError);
  EXPECT_THROW(OdometerDifferentiator(OdometerDifferentiator::kMaxWindow + 1), ConfigError);
  OdometerDifferentiator d(3);
  d.push(0.0, 1.0);
  EXPECT_THROW(d.push(0.0, 1.0), DataError);
  EXPECT_THROW(d.push(-0.1, 1.0), DataError);
  EXPECT_THROW(d.push(0.1, std::numeric_limits<double>::quiet_NaN()), DataError);
  EXPECT_THROW(d.push(std::numeric_limits<double>::infinity(), 1.0), DataError);
}

}  // namespace
}  // namespace sumonav::nav
