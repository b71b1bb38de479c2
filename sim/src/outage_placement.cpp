// Auto-placed study outages on a vehicle's 1 Hz drive profile (outage_placement.hpp).
//
// Candidates are the windows starting at profile instants; each window's means come from
// prefix sums, so one scan of the candidates costs O(N). Outages are placed one at a time in
// the spec's order, each at the best free candidate for its condition (ties: the earliest
// start), but only where the outages still to place keep room: the number of windows that
// still fit is the earliest-first packing of the free candidates (optimal for windows of one
// length and one gap), so a placement never strands the next ones.

#include "sumonav/sim/outage_placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::sim {
namespace {

constexpr double kStandstillMps = 0.1;  // below: the vehicle stands [m/s]
constexpr double kMovingShare = 0.5;    // slow_speed and straights prefer windows moving this much
constexpr double kEps = 1e-9;           // [s]

using Interval = std::pair<double, double>;  // [start, end) [s]

struct Candidate {
  double start_s = 0.0;
  double mean_speed = 0.0;
  double mean_abs_yaw = 0.0;
  double stop_share = 0.0;
};

class Placer {
 public:
  Placer(const std::vector<DriveProfileSample>& profile, double lo_s, const AutoOutages& spec)
      : duration_s_(spec.duration_s), gap_s_(spec.min_gap_s) {
    const std::size_t n = profile.size();
    std::vector<double> speed(n + 1, 0.0);
    std::vector<double> yaw(n + 1, 0.0);
    std::vector<double> stopped(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      speed[i + 1] = speed[i] + profile[i].speed_mps;
      yaw[i + 1] = yaw[i] + std::abs(profile[i].yaw_rate_radps);
      stopped[i + 1] = stopped[i] + (profile[i].speed_mps < kStandstillMps ? 1.0 : 0.0);
    }
    if (n == 0) return;
    const double last_s = profile.back().t_s;
    std::size_t end = 0;  // first sample at or after the window's end
    for (std::size_t i = 0; i < n; ++i) {
      const double t = profile[i].t_s;
      if (t < lo_s - kEps) continue;
      if (t + duration_s_ > last_s + kEps) break;
      end = std::max(end, i + 1);
      while (end < n && profile[end].t_s < t + duration_s_ - kEps) ++end;
      const auto count = static_cast<double>(end - i);
      Candidate c;
      c.start_s = t;
      c.mean_speed = (speed[end] - speed[i]) / count;
      c.mean_abs_yaw = (yaw[end] - yaw[i]) / count;
      c.stop_share = (stopped[end] - stopped[i]) / count;
      candidates_.push_back(c);
    }
  }

  const std::vector<Candidate>& candidates() const noexcept { return candidates_; }

  // Whether a window starting at s keeps min_gap_s from every occupied interval.
  bool free(double s, const std::vector<Interval>& occupied) const {
    for (const Interval& o : occupied) {
      if (s >= o.second + gap_s_ - kEps) continue;
      if (s + duration_s_ + gap_s_ <= o.first + kEps) continue;
      return false;
    }
    return true;
  }

  // How many more windows fit beside `occupied` (earliest-first packing).
  int room(const std::vector<Interval>& occupied) const {
    int fit = 0;
    double next_s = -std::numeric_limits<double>::infinity();
    for (const Candidate& c : candidates_) {
      if (c.start_s < next_s - kEps || !free(c.start_s, occupied)) continue;
      ++fit;
      next_s = c.start_s + duration_s_ + gap_s_;
    }
    return fit;
  }

  double duration_s() const noexcept { return duration_s_; }

 private:
  double duration_s_;
  double gap_s_;
  std::vector<Candidate> candidates_;
};

// A candidate's rank for one placement: windows meeting the condition's precondition first,
// then the larger value.
struct Score {
  bool eligible = true;
  double value = 0.0;
};

bool better(const Score& a, const Score& b) {
  if (a.eligible != b.eligible) return a.eligible;
  return a.value > b.value + 1e-9 * std::max(1.0, std::abs(b.value));
}

Score score(const Candidate& c, const DriveCondition* condition, double spread_target_s) {
  if (condition == nullptr) return {true, -std::abs(c.start_s - spread_target_s)};
  const bool moving = 1.0 - c.stop_share >= kMovingShare - kEps;
  switch (*condition) {
    case DriveCondition::high_speed:
      return {true, c.mean_speed};
    case DriveCondition::slow_speed:
      return {moving, -c.mean_speed};
    case DriveCondition::turns:
      return {true, c.mean_abs_yaw};
    case DriveCondition::straights:
      return {moving, -c.mean_abs_yaw};
    case DriveCondition::stops:
      return {true, c.stop_share};
  }
  return {true, 0.0};
}

}  // namespace

const char* drive_condition_name(DriveCondition c) noexcept {
  switch (c) {
    case DriveCondition::high_speed:
      return "high_speed";
    case DriveCondition::slow_speed:
      return "slow_speed";
    case DriveCondition::turns:
      return "turns";
    case DriveCondition::straights:
      return "straights";
    case DriveCondition::stops:
      return "stops";
  }
  return "unknown";
}

std::vector<DriveProfileSample> drive_profile(const TruthTrajectory& truth) {
  constexpr double kHalfStep = 0.05;  // [s]
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  std::vector<DriveProfileSample> out;
  const double t0 = truth.start_s();
  const double t1 = truth.end_s();
  for (double t = std::ceil(t0 - kEps); t <= t1 + kEps; t += 1.0) {
    const double at = std::clamp(t, t0, t1);
    const TruthSample x = truth.at(at);
    DriveProfileSample p;
    p.t_s = t;
    p.speed_mps = std::hypot(x.v_enu.x(), x.v_enu.y());
    const double ta = std::max(t0, at - kHalfStep);
    const double tb = std::min(t1, at + kHalfStep);
    if (tb > ta) {
      p.yaw_rate_radps = std::remainder(truth.at(tb).azimuth_rad - truth.at(ta).azimuth_rad, kTwoPi) / (tb - ta);
    }
    out.push_back(p);
  }
  return out;
}

std::vector<PlacedOutage> place_outages(const std::vector<DriveProfileSample>& profile, double nav_start_s,
                                        const AutoOutages& spec, const std::vector<std::pair<double, double>>& taken,
                                        const std::string& where) {
  const std::string who = "vehicle '" + where + "'";
  if (spec.count <= 0) return {};
  if (!(std::isfinite(spec.duration_s) && spec.duration_s > 0.0) ||
      !(std::isfinite(spec.min_gap_s) && spec.min_gap_s >= 0.0) || !std::isfinite(spec.earliest_s) ||
      !std::isfinite(nav_start_s)) {
    throw DataError(who, "auto outages need a finite duration_s > 0, min_gap_s >= 0, earliest_s and navigation start");
  }
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const DriveProfileSample& p = profile[i];
    if (!std::isfinite(p.t_s) || !std::isfinite(p.speed_mps) || !std::isfinite(p.yaw_rate_radps) ||
        (i > 0 && !(p.t_s > profile[i - 1].t_s))) {
      throw DataError(who, "drive profile sample " + std::to_string(i) + " at t = " + format_number(p.t_s) +
                               " s is not finite or not after the one before");
    }
  }
  const double lo_s = nav_start_s + spec.earliest_s;
  const Placer placer(profile, lo_s, spec);
  std::vector<Interval> occupied(taken.begin(), taken.end());
  const int fit = placer.room(occupied);
  if (fit < spec.count) {
    const std::string span = profile.empty() ? std::string("an empty drive")
                                             : "the drive from " + format_number(profile.front().t_s) + " s to " +
                                                   format_number(profile.back().t_s) + " s";
    throw DataError(who, "cannot place " + std::to_string(spec.count) + " auto outages of " +
                             format_number(spec.duration_s) + " s, " + format_number(spec.min_gap_s) +
                             " s apart: " + span + " holds at most " + std::to_string(fit) + " from " +
                             format_number(lo_s) + " s (navigation start " + format_number(nav_start_s) +
                             " s + earliest_s " + format_number(spec.earliest_s) + " s)" +
                             (taken.empty() ? "" : " beside the explicit outages"));
  }

  const std::vector<Candidate>& cands = placer.candidates();
  const double span_lo = cands.front().start_s;
  const double span_hi = cands.back().start_s + spec.duration_s;
  std::vector<PlacedOutage> out;
  std::vector<char> excluded(cands.size(), 0);
  for (int k = 0; k < spec.count; ++k) {
    const DriveCondition* condition =
        spec.where.empty() ? nullptr : &spec.where[static_cast<std::size_t>(k) % spec.where.size()];
    // Spread: the middle of the k-th of count equal shares of the usable span.
    const double share = (span_hi - span_lo) / spec.count;
    const double spread_target_s = span_lo + (k + 0.5) * share - 0.5 * spec.duration_s;
    std::fill(excluded.begin(), excluded.end(), 0);
    while (true) {
      std::size_t best = cands.size();
      Score best_score;
      for (std::size_t i = 0; i < cands.size(); ++i) {
        if (excluded[i] != 0 || !placer.free(cands[i].start_s, occupied)) continue;
        const Score sc = score(cands[i], condition, spread_target_s);
        if (best == cands.size() || better(sc, best_score)) {
          best = i;
          best_score = sc;
        }
      }
      // room() >= count guarantees a candidate that leaves room for the rest.
      if (best == cands.size()) throw Error("place_outages: no candidate left for " + who + " (internal error)");
      occupied.emplace_back(cands[best].start_s, cands[best].start_s + spec.duration_s);
      if (placer.room(occupied) >= spec.count - k - 1) {
        out.push_back({cands[best].start_s, spec.duration_s,
                       condition == nullptr ? std::string("spread") : std::string(drive_condition_name(*condition))});
        break;
      }
      occupied.pop_back();
      excluded[best] = 1;
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const PlacedOutage& a, const PlacedOutage& b) { return a.start_s < b.start_s; });
  return out;
}

}  // namespace sumonav::sim
