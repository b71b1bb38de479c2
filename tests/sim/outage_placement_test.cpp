// Auto-placed study outages on analytic 1 Hz drive profiles: each condition lands on the
// stretch built for it, spacing / earliest / explicit windows are respected, a drive too
// short says how many fit, and the same input gives the same windows.

#include "sumonav/sim/outage_placement.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::sim {
namespace {

using C = DriveCondition;

// 3000 s at 10 m/s with a slight curvature (0.01 rad/s), except:
//   600-799 s slow (3 m/s), 1000-1299 s fast (25 m/s), 1500-1599 s a turn (8 m/s, 0.3 rad/s),
//   2000-2099 s stopped, 2400-2599 s dead straight (yaw rate 0).
std::vector<DriveProfileSample> study_drive() {
  std::vector<DriveProfileSample> p;
  for (int i = 0; i < 3000; ++i) {
    DriveProfileSample s;
    s.t_s = i;
    s.speed_mps = 10.0;
    s.yaw_rate_radps = 0.01;
    if (i >= 600 && i < 800) s.speed_mps = 3.0;
    if (i >= 1000 && i < 1300) s.speed_mps = 25.0;
    if (i >= 1500 && i < 1600) {
      s.speed_mps = 8.0;
      s.yaw_rate_radps = -0.3;  // a left turn: the magnitude counts
    }
    if (i >= 2000 && i < 2100) {
      s.speed_mps = 0.0;
      s.yaw_rate_radps = 0.0;
    }
    if (i >= 2400 && i < 2600) s.yaw_rate_radps = 0.0;
    p.push_back(s);
  }
  return p;
}

AutoOutages spec(int count, std::vector<C> where, double duration_s = 60.0, double gap_s = 60.0,
                 double earliest_s = 300.0) {
  AutoOutages a;
  a.count = count;
  a.where = std::move(where);
  a.duration_s = duration_s;
  a.min_gap_s = gap_s;
  a.earliest_s = earliest_s;
  return a;
}

double first_start(const std::vector<DriveProfileSample>& p, C c) {
  const std::vector<PlacedOutage> o = place_outages(p, 0.0, spec(1, {c}), {}, "v");
  EXPECT_EQ(o.size(), 1u);
  EXPECT_EQ(o.front().placed_by, drive_condition_name(c));
  EXPECT_EQ(o.front().duration_s, 60.0);
  return o.front().start_s;
}

TEST(OutagePlacement, ConditionNamesAreTheScenarioSpelling) {
  EXPECT_STREQ(drive_condition_name(C::high_speed), "high_speed");
  EXPECT_STREQ(drive_condition_name(C::slow_speed), "slow_speed");
  EXPECT_STREQ(drive_condition_name(C::turns), "turns");
  EXPECT_STREQ(drive_condition_name(C::straights), "straights");
  EXPECT_STREQ(drive_condition_name(C::stops), "stops");
}

// Every window inside a stretch scores the same; the earliest start wins the tie.
TEST(OutagePlacement, EachConditionLandsOnItsStretchAtTheEarliestStart) {
  const std::vector<DriveProfileSample> p = study_drive();
  EXPECT_EQ(first_start(p, C::high_speed), 1000.0);
  EXPECT_EQ(first_start(p, C::turns), 1500.0);
  EXPECT_EQ(first_start(p, C::stops), 2000.0);
  // Slowest while moving: the 3 m/s stretch, not the stop (which scores 0 m/s but stands).
  EXPECT_EQ(first_start(p, C::slow_speed), 600.0);
  // Straightest while moving: the zero-yaw stretch, not the stop (also zero yaw).
  EXPECT_EQ(first_start(p, C::straights), 2400.0);
}

TEST(OutagePlacement, CyclesThroughWhereAndSortsByStart) {
  const std::vector<PlacedOutage> o = place_outages(
      study_drive(), 0.0, spec(5, {C::stops, C::high_speed, C::straights, C::turns, C::slow_speed}), {}, "v");
  ASSERT_EQ(o.size(), 5u);
  const double starts[] = {600.0, 1000.0, 1500.0, 2000.0, 2400.0};
  const char* by[] = {"slow_speed", "high_speed", "turns", "stops", "straights"};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(o[i].start_s, starts[i]) << i;
    EXPECT_EQ(o[i].placed_by, by[i]) << i;
  }
}

TEST(OutagePlacement, KeepsTheMinimumGapBetweenOutages) {
  const std::vector<PlacedOutage> o = place_outages(study_drive(), 0.0, spec(3, {C::high_speed}, 60.0, 60.0), {}, "v");
  ASSERT_EQ(o.size(), 3u);
  // The fast stretch holds three 60 s windows 60 s apart: 1000, 1120, 1240.
  EXPECT_EQ(o[0].start_s, 1000.0);
  EXPECT_EQ(o[1].start_s, 1120.0);
  EXPECT_EQ(o[2].start_s, 1240.0);
  for (std::size_t i = 1; i < o.size(); ++i) EXPECT_GE(o[i].start_s - (o[i - 1].start_s + o[i - 1].duration_s), 60.0);
}

TEST(OutagePlacement, StartsNoEarlierThanNavigationStartPlusEarliest) {
  // Navigation from 900 s, training 300 s: the fast stretch is usable from 1200 s only.
  const std::vector<PlacedOutage> o = place_outages(study_drive(), 900.0, spec(1, {C::high_speed}), {}, "v");
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].start_s, 1200.0);
  // With no window of the stretch after 1240 s, later outages go elsewhere, but never before 1200 s.
  const std::vector<PlacedOutage> many =
      place_outages(study_drive(), 900.0, spec(4, {C::high_speed, C::slow_speed}), {}, "v");
  for (const PlacedOutage& w : many) EXPECT_GE(w.start_s, 1200.0);
}

TEST(OutagePlacement, AvoidsTheExplicitOutagesWithTheGap) {
  // An explicit outage over [990, 1100): 60 s of gap puts the next start at 1160 s or later.
  const std::vector<PlacedOutage> o =
      place_outages(study_drive(), 0.0, spec(1, {C::high_speed}), {{990.0, 1100.0}}, "v");
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].start_s, 1160.0);
  // A stop fully covered by an explicit outage cannot be used: the best partly stopped window
  // that keeps the gap is taken instead.
  const std::vector<PlacedOutage> s = place_outages(study_drive(), 0.0, spec(1, {C::stops}), {{1900.0, 2200.0}}, "v");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].start_s + 60.0 + 60.0 <= 1900.0 || s[0].start_s >= 2200.0 + 60.0) << s[0].start_s;
}

TEST(OutagePlacement, NeverStrandsTheOutagesStillToPlace) {
  // 0-199 s; two 90 s outages only fit as [s, s + 90) and [s + 90 or later, ...) with s <= 19.
  // The fast stretch 50-139 s would take the first at 50 s and leave no room for the second.
  std::vector<DriveProfileSample> p;
  for (int i = 0; i < 200; ++i) p.push_back({static_cast<double>(i), i >= 50 && i < 140 ? 20.0 : 5.0, 0.0});
  const std::vector<PlacedOutage> o = place_outages(p, 0.0, spec(2, {C::high_speed}, 90.0, 0.0, 0.0), {}, "v");
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].start_s, 19.0);  // the best start that leaves room (59 fast samples)
  EXPECT_EQ(o[1].start_s, 109.0);
}

TEST(OutagePlacement, ADriveTooShortSaysHowManyFit) {
  std::vector<DriveProfileSample> p = study_drive();
  p.resize(1000);  // 0-999 s: from 300 s, 120 s windows 60 s apart start at 300, 480, 660, 840
  try {
    (void)place_outages(p, 0.0, spec(8, {C::high_speed}, 120.0, 60.0, 300.0), {}, "rmc-downtown-loop");
    FAIL() << "no DataError";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("rmc-downtown-loop"), std::string::npos) << m;
    EXPECT_NE(m.find("holds at most 4"), std::string::npos) << m;
    EXPECT_NE(m.find("8 auto outages of 120 s"), std::string::npos) << m;
  }
  // Exactly four fit.
  EXPECT_EQ(place_outages(p, 0.0, spec(4, {C::high_speed}, 120.0, 60.0, 300.0), {}, "v").size(), 4u);
  EXPECT_THROW((void)place_outages({}, 0.0, spec(1, {}), {}, "v"), DataError);
}

TEST(OutagePlacement, WithoutConditionsSpreadsEvenly) {
  std::vector<DriveProfileSample> p;
  for (int i = 0; i <= 1300; ++i) p.push_back({static_cast<double>(i), 10.0, 0.0});
  // Usable span 300-1300 s: four shares of 250 s, each outage centred in its share.
  const std::vector<PlacedOutage> o = place_outages(p, 0.0, spec(4, {}, 50.0, 60.0, 300.0), {}, "v");
  ASSERT_EQ(o.size(), 4u);
  for (std::size_t i = 0; i < o.size(); ++i) {
    EXPECT_EQ(o[i].placed_by, "spread");
    EXPECT_NEAR(o[i].start_s + 25.0, 300.0 + 250.0 * (static_cast<double>(i) + 0.5), 1.0) << i;
  }
}

TEST(OutagePlacement, SameInputSameWindows) {
  const AutoOutages a = spec(6, {C::high_speed, C::turns, C::stops}, 90.0, 45.0, 120.0);
  const std::vector<PlacedOutage> x = place_outages(study_drive(), 10.0, a, {{1400.0, 1450.0}}, "v");
  const std::vector<PlacedOutage> y = place_outages(study_drive(), 10.0, a, {{1400.0, 1450.0}}, "v");
  ASSERT_EQ(x.size(), 6u);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(x[i].start_s, y[i].start_s);
    EXPECT_EQ(x[i].placed_by, y[i].placed_by);
    if (i > 0) {
      EXPECT_GE(x[i].start_s, x[i - 1].start_s + 90.0 + 45.0);
    }
    EXPECT_TRUE(x[i].start_s + 90.0 + 45.0 <= 1400.0 || x[i].start_s >= 1450.0 + 45.0) << x[i].start_s;
  }
}

// drive_profile on a truth circle: whole seconds, speed v, yaw rate v / r.
TEST(OutagePlacement, DriveProfileSamplesTheTruthAtWholeSeconds) {
  const Geodetic origin{units::deg_to_rad(44.2312), units::deg_to_rad(-76.4860), 80.0};
  const LocalEnuFrame frame(origin);
  const double r = 60.0;
  const double v = 12.0;
  VehicleTrack t;
  t.vehicle_id = "circle";
  for (int k = 0; k <= 1200; ++k) {
    const double time = 0.4 + 0.1 * k;  // 0.4 .. 120.4 s
    const double a = v * time / r;
    VehicleState s;
    s.t_s = time;
    s.vehicle_id = "circle";
    s.position = frame.to_geodetic(Eigen::Vector3d(-r * std::cos(a), r * std::sin(a), 0.0));
    s.heading_rad = a;
    s.speed_mps = v;
    t.states.push_back(s);
  }
  const TruthTrajectory truth(t, TruthConfig{});
  const std::vector<DriveProfileSample> p = drive_profile(truth);
  ASSERT_EQ(p.size(), 120u);  // 1 .. 120 s
  EXPECT_EQ(p.front().t_s, 1.0);
  EXPECT_EQ(p.back().t_s, 120.0);
  for (std::size_t i = 10; i < 110; ++i) {
    EXPECT_EQ(p[i].t_s, static_cast<double>(i + 1));
    EXPECT_NEAR(p[i].speed_mps, v, 0.02 * v) << i;
    EXPECT_NEAR(p[i].yaw_rate_radps, v / r, 0.02 * v / r) << i;  // clockwise: azimuth increases
  }
}

}  // namespace
}  // namespace sumonav::sim
