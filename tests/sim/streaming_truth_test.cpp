// The streaming truth against the whole-track truth on the same tracks, its retained memory
// over long drives, and its input errors.

#include "sumonav/sim/streaming_truth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "kingston_tracks.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::sim {
namespace {

const Geodetic kKingston{units::deg_to_rad(44.2312), units::deg_to_rad(-76.4860), 80.0};

// A closed polyline loop with sharp corners (as SUMO's junction polylines have), a 25 m/s
// straight, stops with waits at two corners and slow turns at the others, and a rolling
// height profile; driven with bounded acceleration at `step_s`.
VehicleTrack loop_drive(double duration_s, double step_s) {
  const std::array<Eigen::Vector2d, 5> corner = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1200, 0),
                                                 Eigen::Vector2d(1200, 300), Eigen::Vector2d(600, 450),
                                                 Eigen::Vector2d(0, 300)};
  const std::array<double, 5> limit = {25.0, 12.0, 15.0, 14.0, 12.0};  // on the leg from corner i
  const std::array<double, 5> wait = {30.0, 0.0, 10.0, 0.0, 0.0};      // at corner i
  const LocalEnuFrame frame(kKingston);
  VehicleTrack t;
  t.vehicle_id = "loop";
  std::size_t leg = 0;
  double along = 0.0, v = 0.0, waited = 0.0, s_total = 0.0;
  const auto steps = static_cast<std::size_t>(std::floor(duration_s / step_s + 1e-9));
  for (std::size_t k = 0; k <= steps; ++k) {
    const Eigen::Vector2d a = corner[leg];
    const Eigen::Vector2d b = corner[(leg + 1) % corner.size()];
    const double length = (b - a).norm();
    const Eigen::Vector2d dir = (b - a) / length;
    const Eigen::Vector2d xy = a + along * dir;
    VehicleState s;
    s.t_s = static_cast<double>(k) * step_s;
    s.vehicle_id = t.vehicle_id;
    s.position = frame.to_geodetic(Eigen::Vector3d(xy.x(), xy.y(), 5.0 * std::sin(2.0 * units::kPi * s_total / 800.0)));
    s.heading_rad = std::atan2(dir.x(), dir.y());
    s.speed_mps = v;
    t.states.push_back(s);
    // Next step: stop for the corners with a wait, slow to 6 m/s for the others.
    const std::size_t next = (leg + 1) % corner.size();
    const double to_go = length - along;
    if (to_go <= 0.0) {  // waiting at a stop corner
      if (waited < wait[next]) {
        waited += step_s;
      } else {
        leg = next;
        along = 0.0;
        waited = 0.0;
      }
      v = 0.0;
      continue;
    }
    const double v_corner = wait[next] > 0.0 ? 0.0 : 6.0;
    const double v_target = std::min(limit[leg], std::sqrt(v_corner * v_corner + 2.0 * 3.0 * to_go));
    v = std::max(0.5, std::clamp(v_target, std::max(0.0, v - 4.0 * step_s), v + 2.0 * step_s));
    const double move = v * step_s;
    if (move < to_go) {
      along += move;
      s_total += move;
    } else if (wait[next] > 0.0) {
      along = length;
      s_total += to_go;
    } else {
      leg = next;
      along = move - to_go;
      s_total += move;
    }
  }
  return t;
}

struct Differences {
  double position_m = 0.0;
  double attitude_rad = 0.0;
  double velocity_mps = 0.0;
  double specific_force_mps2 = 0.0;
  double angular_rate_radps = 0.0;
  std::size_t samples = 0;
  double max_lag_s = 0.0;  // latest state time minus sample time at emission
  double median_lag_s = 0.0;
};

double angle_difference(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * units::kPi)); }

// Streams the track and holds every emitted sample against the whole-track truth's samples.
Differences compare(const VehicleTrack& track, const std::vector<TruthSample>& expected, double lookahead_m) {
  StreamingTruth streaming(track.vehicle_id, TruthConfig{}, lookahead_m);
  std::vector<TruthSample> got;
  std::vector<double> lags;
  for (const VehicleState& s : track.states) {
    const std::size_t before = got.size();
    streaming.push(s, got);
    for (std::size_t i = before; i < got.size(); ++i) lags.push_back(s.t_s - got[i].t_s);
  }
  streaming.finish(got);
  EXPECT_EQ(got.size(), expected.size());
  Differences d;
  d.samples = std::min(got.size(), expected.size());
  for (std::size_t i = 0; i < d.samples; ++i) {
    const TruthSample& a = got[i];
    const TruthSample& b = expected[i];
    EXPECT_EQ(a.t_s, b.t_s);
    d.position_m = std::max(d.position_m, LocalEnuFrame(b.position).to_enu(a.position).norm());
    d.attitude_rad =
        std::max({d.attitude_rad, angle_difference(a.roll_rad, b.roll_rad), angle_difference(a.pitch_rad, b.pitch_rad),
                  angle_difference(a.azimuth_rad, b.azimuth_rad)});
    d.velocity_mps = std::max(d.velocity_mps, (a.v_enu - b.v_enu).norm());
    d.specific_force_mps2 = std::max(d.specific_force_mps2, (a.f_b - b.f_b).norm());
    d.angular_rate_radps = std::max(d.angular_rate_radps, (a.w_ib_b - b.w_ib_b).norm());
  }
  if (!lags.empty()) {
    d.max_lag_s = *std::max_element(lags.begin(), lags.end());
    std::nth_element(lags.begin(), lags.begin() + static_cast<std::ptrdiff_t>(lags.size() / 2), lags.end());
    d.median_lag_s = lags[lags.size() / 2];
  }
  return d;
}

Differences compare(const VehicleTrack& track, double lookahead_m) {
  return compare(track, TruthTrajectory(track, TruthConfig{}).sample_all(), lookahead_m);
}

void print(const std::string& name, double lookahead_m, const Differences& d) {
  std::cout << std::defaultfloat << std::setprecision(3) << "[ STREAMING ] " << name << " L = " << lookahead_m
            << " m: position " << d.position_m << " m, attitude " << d.attitude_rad << " rad, velocity "
            << d.velocity_mps << " m/s, specific force " << d.specific_force_mps2 << " m/s^2, angular rate "
            << d.angular_rate_radps << " rad/s; lag median " << d.median_lag_s << " s, max " << d.max_lag_s << " s\n";
}

// The look-ahead distances [m] listed in SUMONAV_LOOKAHEAD_SWEEP (comma-separated), none
// when unset.
std::vector<double> lookahead_sweep_m() {
  std::vector<double> out;
  const char* list = std::getenv("SUMONAV_LOOKAHEAD_SWEEP");
  if (list == nullptr) return out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stod(item));
  return out;
}

TEST(StreamingTruth, MatchesTheWholeTrackTruthOnALoopWithCornersAndStops) {
  const VehicleTrack track = loop_drive(900.0, 0.1);
  const Differences d = compare(track, StreamingTruth::kDefaultLookaheadM);
  print("loop", StreamingTruth::kDefaultLookaheadM, d);
  EXPECT_EQ(d.samples, 90001u);
  EXPECT_LE(d.position_m, 0.01);
  EXPECT_LE(d.attitude_rad, 1e-3);
  // A short look-ahead must show the fit's end effect: the comparison can fail.
  const Differences short_lookahead = compare(track, 4.0);
  print("loop", 4.0, short_lookahead);
  EXPECT_GT(short_lookahead.position_m, 0.01);
}

TEST(StreamingTruth, EqualsTheWholeTrackTruthAtStandstill) {
  VehicleTrack track = loop_drive(5.0, 0.1);
  for (VehicleState& s : track.states) s.position = track.states.front().position;
  const Differences d = compare(track, StreamingTruth::kDefaultLookaheadM);
  EXPECT_EQ(d.samples, 501u);
  EXPECT_LE(d.position_m, 1e-9);
  EXPECT_LE(d.specific_force_mps2, 1e-12);
}

TEST(StreamingTruth, RetainedStateIsFlatInDriveLength) {
  std::map<double, std::size_t> peak_bytes;
  for (const double duration : {600.0, 2400.0, 7200.0}) {
    const VehicleTrack track = loop_drive(duration, 0.1);
    StreamingTruth streaming(track.vehicle_id, TruthConfig{});
    std::vector<TruthSample> out;
    std::size_t emitted = 0, peak = 0;
    for (const VehicleState& s : track.states) {
      streaming.push(s, out);
      emitted += out.size();
      out.clear();
      peak = std::max(peak, streaming.footprint().bytes);
    }
    streaming.finish(out);
    emitted += out.size();
    EXPECT_EQ(streaming.footprint().bytes, 0u);
    EXPECT_EQ(emitted, static_cast<std::size_t>(std::llround(duration * 100.0)) + 1);
    peak_bytes[duration] = peak;
    std::cout << std::setprecision(6) << "[ STREAMING ] loop of " << duration << " s: peak retained " << peak
              << " B (whole track: " << track.states.size() * sizeof(VehicleState) << " B of states)\n";
  }
  EXPECT_LE(peak_bytes[7200.0], peak_bytes[600.0] + peak_bytes[600.0] / 10);
  EXPECT_LE(peak_bytes[7200.0], 32u * 1024u);
}

// Pushes the first states of the loop with state `bad` replaced by `edit`; expects a
// DataError naming the vehicle and the state.
void expect_rejected(std::size_t bad, const std::function<void(VehicleState&)>& edit, const std::string& what) {
  VehicleTrack track = loop_drive(10.0, 0.1);
  edit(track.states[bad]);
  StreamingTruth streaming("loop", TruthConfig{});
  std::vector<TruthSample> out;
  try {
    for (std::size_t k = 0; k <= bad; ++k) streaming.push(track.states[k], out);
    FAIL() << "accepted " << what;
  } catch (const DataError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'loop'"), std::string::npos) << message;
    EXPECT_NE(message.find("state " + std::to_string(bad)), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(StreamingTruth, RejectsNonFiniteUnequalAndOutOfOrderStates) {
  expect_rejected(
      7, [](VehicleState& s) { s.t_s = std::nan(""); }, "non-finite time");
  expect_rejected(
      7, [](VehicleState& s) { s.position.lat_rad = std::nan(""); }, "non-finite position");
  expect_rejected(
      7, [](VehicleState& s) { s.heading_rad = INFINITY; }, "non-finite position");
  expect_rejected(
      7, [](VehicleState& s) { s.t_s += 0.05; }, "not equally spaced");
  expect_rejected(
      7, [](VehicleState& s) { s.t_s -= 0.2; }, "not in increasing time order");
  expect_rejected(
      1, [](VehicleState& s) { s.t_s = 0.0; }, "not in increasing time order");
  StreamingTruth one("loop", TruthConfig{});
  std::vector<TruthSample> out;
  one.push(loop_drive(1.0, 0.1).states.front(), out);
  EXPECT_THROW(one.finish(out), DataError);
  EXPECT_THROW(StreamingTruth("loop", TruthConfig{}, -1.0), ConfigError);
}

// The Kingston map's test routes driven by SUMO with the full background traffic (as
// KingstonDrives.TruthIsSelfConsistentAndSmoothOnEveryTestRoute): the look-ahead sweep of
// docs/truth.md, and the default's bounds.
TEST(KingstonDrives, StreamingTruthMatchesTheWholeTrackTruth) {
  const std::vector<std::string>& routes = test::kingston_test_routes();
  std::map<std::string, VehicleTrack> tracks = test::kingston_test_tracks();
  ASSERT_EQ(tracks.size(), routes.size());
  double worst_shorter = 0.0;  // of the shorter look-ahead: largest difference over its bound
  for (const std::string& id : routes) {
    const std::vector<TruthSample> expected = TruthTrajectory(tracks[id], TruthConfig{}).sample_all();
    // The default meets both bounds; one path knot less (42 m) does not: the smallest.
    const Differences d = compare(tracks[id], expected, StreamingTruth::kDefaultLookaheadM);
    print(id, StreamingTruth::kDefaultLookaheadM, d);
    EXPECT_LE(d.position_m, 0.01) << id;
    EXPECT_LE(d.attitude_rad, 1e-3) << id;
    const Differences shorter = compare(tracks[id], expected, StreamingTruth::kDefaultLookaheadM - 2.0);
    print(id, StreamingTruth::kDefaultLookaheadM - 2.0, shorter);
    worst_shorter = std::max({worst_shorter, shorter.position_m / 0.01, shorter.attitude_rad / 1e-3});
    // docs/truth.md's sweep: SUMONAV_LOOKAHEAD_SWEEP="30,40,..." [m] prints these too.
    for (const double lookahead_m : lookahead_sweep_m())
      print(id, lookahead_m, compare(tracks[id], expected, lookahead_m));
  }
  EXPECT_GT(worst_shorter, 1.0);
}

}  // namespace
}  // namespace sumonav::sim
