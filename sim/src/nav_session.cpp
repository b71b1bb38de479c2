#include "sumonav/sim/nav_session.hpp"

#include <algorithm>
#include <cmath>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/gnss_fix.hpp"

namespace sumonav::sim {
namespace {

// Odometer samples replayed into the filters at their start: the TC differentiator's window.
constexpr std::size_t kOdoKeptBeforeStart = static_cast<std::size_t>(nav::OdometerDifferentiator::kMaxWindow);

// The methods share one interface so that LC and TC, KF and KF-PCI are fed alike.
class Method {
 public:
  virtual ~Method() = default;
  virtual void start(const NavSolution& s, double speed, const GnssFix& fix) = 0;
  virtual void imu(const ImuSample& m) = 0;
  virtual void odometer(const OdoSample& m) = 0;
  virtual void gnss(const GnssEpoch& e) = 0;
  virtual NavSolution solution() const = 0;
};

// The sessions keep no update records (the per-outage scores are what a study keeps); the
// filters' rings are drained at every epoch.
nav::Lc2dFilter::RecordRing& records_of(nav::Lc2dFilter& f) { return f.records(); }
nav::Lc2dFilter::RecordRing& records_of(nav::Lc2dKfPci& f) { return f.kf().records(); }
nav::Tc3dFilter::RecordRing& records_of(nav::Tc3dFilter& f) { return f.records(); }
nav::Tc3dFilter::RecordRing& records_of(nav::Tc3dKfPci& f) { return f.filter().records(); }

/// One filter behind the Method interface; kTight: it takes observations (TC), else fixes.
template <class Filter, bool kTight>
class FilterMethod final : public Method {
 public:
  template <class... Configs>
  explicit FilterMethod(const Configs&... configs) : f_(configs...) {}
  void start(const NavSolution& s, double speed, const GnssFix& fix) override {
    if constexpr (kTight) {
      f_.initialize(s, speed, fix.clock_bias_m, fix.clock_drift_mps);
    } else {
      f_.initialize(s, speed);
    }
  }
  void imu(const ImuSample& m) override { f_.on_imu(m); }
  void odometer(const OdoSample& m) override { f_.on_odometer(m); }
  void gnss(const GnssEpoch& e) override {
    if constexpr (kTight) {
      f_.on_gnss(e);
    } else {
      f_.on_gnss_fix(e.t_s, e.fix);
    }
    records_of(f_).clear();
  }
  NavSolution solution() const override { return f_.solution(); }
  const Filter& filter() const noexcept { return f_; }

 private:
  Filter f_;
};

using LcKf = FilterMethod<nav::Lc2dFilter, false>;
using LcKfPci = FilterMethod<nav::Lc2dKfPci, false>;

// The LC KF when KF-PCI runs too: Lc2dKfPci already runs that very filter (its KF solution is
// the KF's, bit for bit), so the KF output reads it instead of running a second copy. The
// KF-PCI method, fed by the session, drives both.
class LcKfView final : public Method {
 public:
  explicit LcKfView(const LcKfPci& source) : source_(source) {}
  void start(const NavSolution&, double, const GnssFix&) override {}
  void imu(const ImuSample&) override {}
  void odometer(const OdoSample&) override {}
  void gnss(const GnssEpoch&) override {}
  NavSolution solution() const override { return source_.filter().kf_solution(); }

 private:
  const LcKfPci& source_;
};
using TcKf = FilterMethod<nav::Tc3dFilter, true>;
using TcKfPci = FilterMethod<nav::Tc3dKfPci, true>;

std::vector<sensors::OutageWindow> windows_of(const std::vector<NavOutage>& outages) {
  std::vector<sensors::OutageWindow> w;
  for (const NavOutage& o : outages) w.push_back({o.start_s, o.duration_s, o.visible.front(), o.selection});
  return w;
}

double horizontal_error_m(const NavSolution& n, const Eigen::Vector3d& r_true_ecef) {
  const Eigen::Matrix3d c = rot_ecef_to_enu(n.position.lat_rad, n.position.lon_rad);
  const Eigen::Vector3d d = c * (geodetic_to_ecef(n.position) - r_true_ecef);
  return std::hypot(d.x(), d.y());
}

results::TrackPoint track_point(double t_s, const Geodetic& g, int outage) {
  return {t_s, units::rad_to_deg(g.lat_rad), units::rad_to_deg(g.lon_rad), outage};
}

}  // namespace

struct NavSession::Filter {
  std::string scheme;
  std::string method;
  std::unique_ptr<Method> m;
  bool tight = false;
  std::vector<results::MethodOutageMetrics> scores;  // per outage
  std::vector<double> sum2;
  results::Track track;
};

struct NavSession::Variant {
  int index = 0;
  std::vector<Filter> filters;
};

NavSession::NavSession(const NavSessionConfig& config, std::vector<NavOutage> outages, std::string vehicle)
    : config_(config), outages_(std::move(outages)), vehicle_(std::move(vehicle)) {
  std::sort(outages_.begin(), outages_.end(), [](const NavOutage& a, const NavOutage& b) { return a.start_s < b.start_s; });
  for (std::size_t i = 0; i < outages_.size(); ++i) {
    const NavOutage& o = outages_[i];
    if (o.visible.empty() || !(o.duration_s > 0.0)) {
      throw ConfigError(vehicle_, "the outage at " + format_number(o.start_s) + " s needs a positive duration (got " +
                                      format_number(o.duration_s) + " s) and at least one satellite count");
    }
    for (const int k : o.visible) {
      if (k < 0) throw ConfigError(vehicle_, "the outage at " + format_number(o.start_s) + " s keeps " + std::to_string(k) + " satellites");
    }
    if (i > 0 && o.start_s < outages_[i - 1].start_s + outages_[i - 1].duration_s) {
      throw ConfigError(vehicle_, "the outage at " + format_number(o.start_s) + " s starts before the one at " +
                                      format_number(outages_[i - 1].start_s) + " s ends");
    }
    variants_ = std::max(variants_, static_cast<int>(o.visible.size()));
  }
  if (!(config_.output_rate_hz > 0.0) || !(config_.imu_step_s > 0.0)) {
    throw ConfigError(vehicle_, "the output rate (" + format_number(config_.output_rate_hz) + " Hz) and the IMU interval (" +
                                    format_number(config_.imu_step_s) + " s) must be positive");
  }
  if (!(config_.lc2d || config_.tc3d) || !(config_.kf || config_.kf_pci)) {
    throw ConfigError(vehicle_, "no scheme or no method to run");
  }
  ranks_ = sensors::OutageSchedule(windows_of(outages_), {}, config_.seed, vehicle_);
  for (int k = 0; k < variants_; ++k) {
    auto v = std::make_unique<Variant>();
    v->index = k;
    for (const char* scheme : {"lc2d", "tc3d"}) {
      const bool lc = std::string(scheme) == "lc2d";
      if (lc ? !config_.lc2d : !config_.tc3d) continue;
      std::unique_ptr<LcKfPci> lc_pci;
      if (lc && config_.kf_pci) lc_pci = std::make_unique<LcKfPci>(config_.lc2d_filter, config_.lc2d_pci);
      for (const char* method : {"kf", "kf_pci"}) {
        const bool pci = std::string(method) == "kf_pci";
        if (pci ? !config_.kf_pci : !config_.kf) continue;
        Filter f;
        f.scheme = scheme;
        f.method = method;
        f.tight = !lc;
        if (lc && pci) {
          f.m = std::move(lc_pci);
        } else if (lc) {
          f.m = lc_pci ? std::unique_ptr<Method>(std::make_unique<LcKfView>(*lc_pci))
                       : std::unique_ptr<Method>(std::make_unique<LcKf>(config_.lc2d_filter));
        } else {
          f.m = pci ? std::unique_ptr<Method>(std::make_unique<TcKfPci>(config_.tc3d_pci))
                    : std::unique_ptr<Method>(std::make_unique<TcKf>(config_.tc3d_pci.filter));
        }
        f.scores.resize(outages_.size());
        f.sum2.assign(outages_.size(), 0.0);
        f.track = {vehicle_, scheme, method, visible_of(0, k), {}};
        v->filters.push_back(std::move(f));
      }
    }
    variant_states_.push_back(std::move(v));
  }
  speed_sum_.assign(outages_.size(), 0.0);
  speed_n_.assign(outages_.size(), 0);
  truth_track_ = {vehicle_, "", "truth", -1, {}};
}

NavSession::~NavSession() = default;

int NavSession::visible_of(std::size_t outage, int variant) const {
  if (outage >= outages_.size()) return -1;
  const std::vector<int>& v = outages_[outage].visible;
  return v[std::min(static_cast<std::size_t>(variant), v.size() - 1)];
}

int NavSession::outage_at(double t_s) const noexcept {
  for (std::size_t i = 0; i < outages_.size(); ++i) {
    if (t_s >= outages_[i].start_s && t_s < outages_[i].start_s + outages_[i].duration_s) return static_cast<int>(i);
  }
  return -1;
}

void NavSession::on_odometer(const OdoSample& m) {
  if (!started_) {
    odo_before_start_.push_back(m);
    if (odo_before_start_.size() > kOdoKeptBeforeStart) odo_before_start_.erase(odo_before_start_.begin());
    return;
  }
  for (auto& v : variant_states_) {
    for (Filter& f : v->filters) f.m->odometer(m);
  }
}

void NavSession::on_gnss(const GnssEpoch& e, bool has_observations) { pending_.emplace_back(e, has_observations); }

void NavSession::on_imu(const ImuSample& m, const TruthSample* truth) {
  if (started_) {
    for (auto& v : variant_states_) {
      for (Filter& f : v->filters) f.m->imu(m);
    }
  }
  const double previous_imu_t_s = last_imu_t_s_;
  last_imu_t_s_ = m.t_s;
  // An IMU interval longer than 1.5 nominal steps is a gap in the stream.
  const bool gap = m.t_s - previous_imu_t_s > 1.5 * config_.imu_step_s + 1e-9;
  while (!pending_.empty() && pending_.front().first.t_s <= m.t_s + 1e-6) {
    const auto [e, has_obs] = std::move(pending_.front());
    pending_.pop_front();
    ++gnss_epochs_;
    // An epoch inside a gap of the IMU stream would be fused at the wrong time: dropped and
    // counted. (An epoch between two regular IMU samples is fused at the later one.)
    if (gap && e.t_s > previous_imu_t_s + 1e-6 && m.t_s - e.t_s > 0.5 * config_.imu_step_s + 1e-6) {
      ++epochs_in_gaps_;
      continue;
    }
    fuse(e, has_obs);
  }
  if (started_) output(m.t_s, truth);
}

void NavSession::start(const GnssEpoch& e) {
  const GnssFix& f0 = e.fix;
  NavSolution s;
  s.t_s = e.t_s;
  s.position = f0.position;
  s.v_enu = f0.v_enu;
  s.azimuth_rad = std::atan2(f0.v_enu.x(), f0.v_enu.y());
  if (s.azimuth_rad < 0.0) s.azimuth_rad += 2.0 * units::kPi;
  const double speed = std::hypot(f0.v_enu.x(), f0.v_enu.y());
  for (auto& v : variant_states_) {
    for (Filter& f : v->filters) {
      f.m->start(s, speed, f0);
      for (const OdoSample& o : odo_before_start_) f.m->odometer(o);
    }
  }
  odo_before_start_.clear();
  started_ = true;
  start_s_ = e.t_s;
  out_index_ = 0;
  track_index_ = 0;
}

void NavSession::fuse(const GnssEpoch& e, bool has_observations) {
  // The unrestricted epoch: what the receiver tracked, its fix recomputed from the
  // observations (as a user's observation log has no fix of its own).
  GnssEpoch all = e;
  if (has_observations) {
    all.fix = sensors::receiver_fix(all.observations, last_fix_ecef_, config_.max_pdop);
  }
  if (all.fix.valid) ++fixes_;
  const int outage = outage_at(e.t_s);
  const Eigen::Vector3d seed_ecef = last_fix_ecef_;
  if (has_observations && all.fix.valid) last_fix_ecef_ = geodetic_to_ecef(all.fix.position);
  if (!started_) {
    // The filters start at the first fix outside the outages with the vehicle moving, so that
    // the GNSS velocity gives the azimuth; that epoch initialises them and is not fused.
    const GnssFix& f = all.fix;
    if (outage < 0 && f.valid && f.velocity_valid && std::hypot(f.v_enu.x(), f.v_enu.y()) >= config_.start_speed_mps) {
      start(all);
    }
    return;
  }
  if (outage < 0) {
    for (auto& v : variant_states_) {
      for (Filter& f : v->filters) f.m->gnss(all);
    }
    return;
  }
  const NavOutage& o = outages_[static_cast<std::size_t>(outage)];
  int previous_visible = -1;
  GnssEpoch limited;
  for (auto& v : variant_states_) {
    const int keep = visible_of(static_cast<std::size_t>(outage), v->index);
    if (keep != previous_visible) {
      limited = all;
      if (has_observations) {
        std::vector<GnssSatObservation>& obs = limited.observations;
        if (static_cast<int>(obs.size()) > keep) {
          if (o.selection == sensors::OutageSelection::highest_elevation) {
            std::stable_sort(obs.begin(), obs.end(), [](const GnssSatObservation& a, const GnssSatObservation& b) {
              return a.elevation_rad > b.elevation_rad;
            });
          } else {
            std::stable_sort(obs.begin(), obs.end(), [&](const GnssSatObservation& a, const GnssSatObservation& b) {
              return ranks_.random_rank(outage, a.prn) < ranks_.random_rank(outage, b.prn);
            });
          }
          for (std::size_t i = static_cast<std::size_t>(keep); i < obs.size(); ++i) {
            limited.missing.push_back({obs[i].system, obs[i].prn, obs[i].elevation_rad, obs[i].azimuth_rad,
                                       NotReceivedReason::outage});
          }
          obs.resize(static_cast<std::size_t>(keep));
          std::sort(obs.begin(), obs.end(), [](const GnssSatObservation& a, const GnssSatObservation& b) {
            return a.prn < b.prn;
          });
        }
        limited.fix = sensors::receiver_fix(obs, seed_ecef, config_.max_pdop);
      } else if (keep < 4) {
        limited.fix.valid = false;
        limited.fix.velocity_valid = false;
      }
      previous_visible = keep;
    }
    for (Filter& f : v->filters) f.m->gnss(limited);
  }
}

void NavSession::output(double t_s, const TruthSample* truth) {
  const double step = 1.0 / config_.output_rate_hz;
  const bool track_due = config_.track_rate_hz > 0.0 &&
                         t_s + 1e-9 >= start_s_ + static_cast<double>(track_index_) / config_.track_rate_hz;
  if (track_due) {
    track_index_ = static_cast<long long>(std::floor((t_s - start_s_) * config_.track_rate_hz + 1e-6)) + 1;
  }
  if (t_s + 1e-9 < start_s_ + static_cast<double>(out_index_) * step && !track_due) return;
  const bool scored = t_s + 1e-9 >= start_s_ + static_cast<double>(out_index_) * step;
  if (scored) out_index_ = static_cast<long long>(std::floor((t_s - start_s_) / step + 1e-6)) + 1;
  const int outage = outage_at(t_s);
  std::optional<Eigen::Vector3d> r_true;
  if (truth != nullptr) r_true = geodetic_to_ecef(truth->position);
  if (scored && truth != nullptr && outage >= 0) {
    speed_sum_[static_cast<std::size_t>(outage)] += std::hypot(truth->v_enu.x(), truth->v_enu.y());
    ++speed_n_[static_cast<std::size_t>(outage)];
  }
  if (track_due && truth != nullptr) truth_track_.points.push_back(track_point(t_s, truth->position, outage + 1));
  for (auto& v : variant_states_) {
    for (Filter& f : v->filters) {
      const NavSolution n = f.m->solution();
      const double err = r_true ? horizontal_error_m(n, *r_true) : std::nan("");
      if (track_due && v->index == 0) f.track.points.push_back(track_point(t_s, n.position, outage + 1));
      if (!scored) continue;
      if (r_true && outage >= 0) {
        const auto i = static_cast<std::size_t>(outage);
        results::MethodOutageMetrics& sc = f.scores[i];
        f.sum2[i] += err * err;
        sc.max_2d_m = sc.samples == 0 ? err : std::max(sc.max_2d_m, err);
        sc.end_2d_m = err;
        ++sc.samples;
        sc.rms_2d_m = std::sqrt(f.sum2[i] / sc.samples);
        // Slot k holds the error at the first scored instant at or after k s into the outage;
        // seconds without one (an output rate below 1 Hz, an IMU gap) hold NaN.
        const auto k = static_cast<std::size_t>(std::floor(t_s - outages_[i].start_s + 1e-6));
        while (sc.error_1hz_m.size() < k) sc.error_1hz_m.push_back(std::nan(""));
        if (sc.error_1hz_m.size() == k) sc.error_1hz_m.push_back(err);
      }
      if (row_sink_) row_sink_({f.scheme, f.method, v->index, variants_, &n, outage + 1, err});
    }
  }
}

std::vector<results::OutageResult> NavSession::outage_results() const {
  std::vector<results::OutageResult> out;
  for (const char* scheme : {"lc2d", "tc3d"}) {
    for (std::size_t i = 0; i < outages_.size(); ++i) {
      std::vector<int> seen;
      for (const auto& v : variant_states_) {
        const int vis = visible_of(i, v->index);
        if (std::find(seen.begin(), seen.end(), vis) != seen.end()) continue;
        results::OutageResult r;
        bool any = false;
        for (const Filter& f : v->filters) {
          if (f.scheme != scheme) continue;
          any = true;
          (f.method == "kf" ? r.kf : r.kf_pci) = f.scores[i];
        }
        if (!any) break;
        seen.push_back(vis);
        r.id = static_cast<int>(i) + 1;
        r.vehicle = vehicle_;
        r.scheme = scheme;
        r.start_s = outages_[i].start_s;
        r.duration_s = outages_[i].duration_s;
        r.visible_sats = vis;
        r.placed_by = outages_[i].placed_by;
        const auto expected = static_cast<int>(std::floor(outages_[i].duration_s * config_.output_rate_hz + 1e-6));
        for (std::optional<results::MethodOutageMetrics>* m : {&r.kf, &r.kf_pci}) {
          if (*m && (*m)->samples > 0 && (*m)->samples + 1 < expected) {
            (*m)->rms_2d_m = (*m)->max_2d_m = (*m)->end_2d_m = std::nan("");
          }
        }
        if (speed_n_[i] > 0) r.mean_speed_mps = speed_sum_[i] / speed_n_[i];
        out.push_back(std::move(r));
      }
    }
  }
  return out;
}

std::vector<results::Track> NavSession::tracks() const {
  std::vector<results::Track> out;
  if (config_.track_rate_hz <= 0.0) return out;
  out.push_back(truth_track_);
  for (const Filter& f : variant_states_.front()->filters) out.push_back(f.track);
  return out;
}

}  // namespace sumonav::sim
