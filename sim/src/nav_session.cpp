#include "sumonav/sim/nav_session.hpp"

#include <algorithm>
#include <cmath>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/seed_tree.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/gnss_fix.hpp"
#include "sumonav/sensors/gnss_pvt.hpp"

namespace sumonav::sim {
namespace {

// Odometer samples replayed into the filters at their start: the TC differentiator's window.
constexpr std::size_t kOdoKeptBeforeStart = static_cast<std::size_t>(nav::OdometerDifferentiator::kMaxWindow);

double horizontal_error_m(const NavSolution& n, const Eigen::Vector3d& r_true_ecef) {
  const Eigen::Matrix3d c = rot_ecef_to_enu(n.position.lat_rad, n.position.lon_rad);
  const Eigen::Vector3d d = c * (geodetic_to_ecef(n.position) - r_true_ecef);
  return std::hypot(d.x(), d.y());
}

std::string join_ids(const std::vector<std::string>& ids) {
  std::string out;
  for (const std::string& id : ids) out += (out.empty() ? "" : ", ") + id;
  return out;
}

results::TrackPoint track_point(double t_s, const Geodetic& g, int outage) {
  return {t_s, units::rad_to_deg(g.lat_rad), units::rad_to_deg(g.lon_rad), outage};
}

// Counts update records into one interval's tally.
class UpdateTally final : public nav::UpdateSink {
 public:
  explicit UpdateTally(results::UpdateCounts& counts) : counts_(counts) {}
  void on_update(const nav::UpdateRecord& r) noexcept override {
    if (r.reset) {
      ++counts_.resets;
    } else if (!r.fused) {
      ++counts_.rejected;
    } else {
      ++counts_.fused;
      counts_.nis_sum += r.nis;
      counts_.nis_dof += r.dof;
    }
  }

 private:
  results::UpdateCounts& counts_;
};

// A PCI method's diagnostics of the outage it saw begin inside `o` (none: it did not act).
std::optional<results::PciOutageMetrics> pci_in(const nav::NavMethod& m, const sensors::Outage& o) {
  const std::optional<std::vector<nav::PciOutageDiagnostics>> all = m.pci_outages();
  if (!all) return std::nullopt;
  results::PciOutageMetrics p;
  // The rule the methods' retention keeps entries by (NavSession's constructor).
  const nav::PciOutageRetention in_outage({{o.start_s, o.duration_s}});
  for (const nav::PciOutageDiagnostics& d : *all) {
    if (!in_outage.keeps(d.start_s)) continue;
    p.models_attempted = d.models_attempted;
    p.models_fitted = d.models_fitted;
    p.cascades = d.cascades;
    p.training_samples = d.training_samples;
    p.training_span_s = d.training_span_s;
    p.target_rms = d.target_rms;
    p.vaf_pct = d.vaf_pct;
    p.inputs_clamped = d.inputs_clamped;
    p.corrections_applied = d.corrections_applied;
    p.corrections_guarded = d.corrections_guarded;
    p.max_abs_correction = d.max_abs_correction;
    p.models_gated = d.models_gated;
    p.validation_ratio = d.validation_ratio;
    p.reason = d.reason;
    p.training_emptied_s = d.training_emptied_s;
    break;
  }
  return p;
}

// The output instants an outage holds at `rate_hz`; one fewer still has statistics.
int expected_instants(const sensors::Outage& o, double rate_hz) {
  return static_cast<int>(std::floor(o.duration_s * rate_hz + 1e-6));
}

// Seconds for people: to the microsecond (a log's 139.79999999999998 reads 139.8).
std::string seconds_text(double t_s) { return format_number(std::round(t_s * 1e6) / 1e6); }

std::string window_text(const sensors::Outage& o) {
  return seconds_text(o.start_s) + " .. " + seconds_text(o.start_s + o.duration_s) + " s";
}

}  // namespace

std::string pci_settings_text(const NavSettings& n) {
  if (!n.runs("kf-pci")) return "";
  std::string out;
  if (n.runs(nav::Scheme::lc2d)) {
    const nav::PciAidingConfig& pc = n.filters.lc2d_pci;
    out += "lc2d: target " + nav::to_string(pc.target);
    if (pc.target == nav::LcPciTarget::pseudo_outage) {
      out += " (every " + format_number(pc.pseudo_outage.every_s) + " s for " +
             format_number(pc.pseudo_outage.horizon_s) + " s, reference " + nav::to_string(pc.pseudo_outage.reference) +
             ")";
    }
    out += ", inputs";
    for (std::size_t i = 0; i < pc.inputs.size(); ++i) out += (i == 0 ? " " : ", ") + nav::to_string(pc.inputs[i]);
    out += ", memory " + std::to_string(pc.fit.max_lag) + ", window " + format_number(pc.window_s) + " s";
    if (pc.validation_s > 0.0) {
      out += ", hold-out gate " + format_number(pc.validation_s) +
             " s, ratio <= " + format_number(pc.validation_max_ratio);
    }
  }
  if (n.runs(nav::Scheme::tc3d)) {
    out += std::string(out.empty() ? "" : "; ") + "tc3d: target " + nav::to_string(n.filters.tc3d.target);
  }
  return out;
}

bool NavSettings::runs(nav::Scheme s) const noexcept {
  return std::find(schemes.begin(), schemes.end(), s) != schemes.end();
}

bool NavSettings::runs(std::string_view method) const noexcept {
  return std::find(methods.begin(), methods.end(), method) != methods.end();
}

std::vector<const nav::MethodRow*> method_rows(const NavSettings& n, const std::string& where) {
  const std::vector<std::string> ids = nav::MethodRegistry::ids();
  for (const std::string& id : n.methods) {
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) {
      throw ConfigError(where, "no navigation method '" + id + "' (methods: " + join_ids(ids) + ")");
    }
  }
  // Every method on every scheme, each scheme's methods in the registry's id order: the
  // results compare methods within a scheme and list them once for the run.
  std::vector<const nav::MethodRow*> rows;
  for (const nav::Scheme scheme : {nav::Scheme::lc2d, nav::Scheme::tc3d}) {
    if (!n.runs(scheme)) continue;
    for (const std::string& id : ids) {
      if (!n.runs(std::string_view(id))) continue;
      const nav::MethodRow* row = nav::MethodRegistry::find(scheme, id);
      if (row == nullptr) {
        throw ConfigError(where, "method '" + id + "' has no " + std::string(nav::scheme_id(scheme)) +
                                     " implementation; list only schemes every listed method runs on");
      }
      rows.push_back(row);
    }
  }
  if (rows.empty()) throw ConfigError(where, "no scheme or no method to run");
  return rows;
}

std::vector<std::string> method_ids(const NavSettings& n, const std::string& where) {
  const std::vector<const nav::MethodRow*> rows = method_rows(n, where);
  std::vector<std::string> ids;
  for (const std::string& id : nav::MethodRegistry::ids()) {
    if (std::any_of(rows.begin(), rows.end(), [&](const nav::MethodRow* r) { return r->id == id; })) ids.push_back(id);
  }
  return ids;
}

struct NavSession::Filter {
  std::string scheme;
  std::string method;
  bool oracle = false;  // given the truth
  std::unique_ptr<nav::NavMethod> m;
  std::vector<results::MethodOutageMetrics> scores;  // per outage
  std::vector<double> sum2;
  results::Track track;
};

struct NavSession::Variant {
  int index = 0;
  std::vector<Filter> filters;
  // Per outage: the systems whose satellites the outage kept at some epoch (bit system_index).
  std::vector<unsigned> systems_kept;
};

namespace {

// "gps+galileo": the systems of `mask` (bit system_index) in output order; "none" for none.
std::string system_names(unsigned mask) {
  std::string out;
  for (const GnssSystem s : kAllGnssSystems) {
    if ((mask & (1u << system_index(s))) == 0u) continue;
    if (!out.empty()) out += '+';
    out += system_name(s);
  }
  return out.empty() ? "none" : out;
}

}  // namespace

NavSession::NavSession(const NavSessionConfig& config, std::vector<sensors::Outage> outages, std::string vehicle)
    : config_(config), outages_(std::move(outages)), vehicle_(std::move(vehicle)) {
  std::sort(outages_.begin(), outages_.end(),
            [](const sensors::Outage& a, const sensors::Outage& b) { return a.start_s < b.start_s; });
  for (std::size_t i = 0; i < outages_.size(); ++i) {
    const sensors::Outage& o = outages_[i];
    if (o.visible.empty() || !(o.duration_s > 0.0)) {
      throw ConfigError(vehicle_, "the outage at " + format_number(o.start_s) + " s needs a positive duration (got " +
                                      format_number(o.duration_s) + " s) and at least one satellite count");
    }
    for (const int k : o.visible) {
      if (k < 0)
        throw ConfigError(
            vehicle_, "the outage at " + format_number(o.start_s) + " s keeps " + std::to_string(k) + " satellites");
    }
    if (i > 0 && o.start_s < outages_[i - 1].start_s + outages_[i - 1].duration_s) {
      throw ConfigError(vehicle_, "the outage at " + format_number(o.start_s) + " s starts before the one at " +
                                      format_number(outages_[i - 1].start_s) + " s ends");
    }
    variants_ = std::max(variants_, static_cast<int>(o.visible.size()));
  }
  if (!(config_.output_rate_hz > 0.0) || !(config_.imu_step_s > 0.0)) {
    throw ConfigError(vehicle_, "the output rate (" + format_number(config_.output_rate_hz) +
                                    " Hz) and the IMU interval (" + format_number(config_.imu_step_s) +
                                    " s) must be positive");
  }
  const std::vector<const nav::MethodRow*> rows = method_rows(config_, vehicle_);
  std::vector<nav::PciOutageRetention::Window> windows;
  for (const sensors::Outage& o : outages_) windows.push_back({o.start_s, o.duration_s});
  const nav::PciOutageRetention retention(std::move(windows));
  for (int k = 0; k < variants_; ++k) {
    auto v = std::make_unique<Variant>();
    v->index = k;
    // A method that reads another's filter (MethodRow::reads_from) is made once that one is:
    // the hosts first, then every method in registry order.
    std::vector<std::unique_ptr<nav::NavMethod>> made(rows.size());
    // The hosts' addresses, which stay put when the hosts move into their filters below (a
    // reader may come after its host in registry order).
    std::vector<const nav::NavMethod*> hosts(rows.size(), nullptr);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const bool is_host = std::any_of(rows.begin(), rows.end(), [&](const nav::MethodRow* o) {
        return o->scheme == rows[r]->scheme && o->reads_from == rows[r]->id;
      });
      if (is_host) made[r] = rows[r]->make(config_.filters);
      hosts[r] = made[r].get();
    }
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const nav::MethodRow& row = *rows[r];
      Filter f;
      f.scheme = std::string(nav::scheme_id(row.scheme));
      f.method = row.id;
      f.oracle = row.oracle;
      if (!made[r]) {
        const auto host = std::find_if(rows.begin(), rows.end(), [&](const nav::MethodRow* o) {
          return o->scheme == row.scheme && o->id == row.reads_from;
        });
        f.m = host != rows.end() ? row.view(*hosts[static_cast<std::size_t>(host - rows.begin())])
                                 : row.make(config_.filters);
      } else {
        f.m = std::move(made[r]);
      }
      // Only the PCI entries of outages begun in a study outage are reported (pci_in).
      f.m->keep_pci_outages(retention);
      f.scores.resize(outages_.size());
      for (results::MethodOutageMetrics& sc : f.scores) sc.method = row.id;
      f.sum2.assign(outages_.size(), 0.0);
      f.track = {vehicle_, f.scheme, row.id, visible_of(0, k), {}};
      v->filters.push_back(std::move(f));
    }
    v->systems_kept.assign(outages_.size(), 0u);
    variant_states_.push_back(std::move(v));
  }
  speed_sum_.assign(outages_.size(), 0.0);
  speed_n_.assign(outages_.size(), 0);
  instants_.assign(outages_.size(), 0);
  imu_gap_s_.assign(outages_.size(), 0.0);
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
      for (Filter& f : v->filters) {
        if (f.oracle && truth != nullptr) f.m->truth(*truth);
        f.m->imu(m);
      }
    }
  }
  const double previous_imu_t_s = last_imu_t_s_;
  last_imu_t_s_ = m.t_s;
  // An IMU interval longer than 1.5 nominal steps is a gap in the stream. The time before the
  // first sample is none: an epoch within half an interval of it is taken at it (as between
  // two samples), an earlier one is before the IMU stream and not used.
  const bool first = previous_imu_t_s <= -1e299;
  if (first) first_imu_t_s_ = m.t_s;
  const bool gap = !first && m.t_s - previous_imu_t_s > 1.5 * config_.imu_step_s + 1e-9;
  if (gap) {
    for (std::size_t i = 0; i < outages_.size(); ++i) {
      const double from = std::max(previous_imu_t_s, outages_[i].start_s);
      const double to = std::min(m.t_s, outages_[i].start_s + outages_[i].duration_s);
      if (to > from) imu_gap_s_[i] += to - from;
    }
  }
  while (!pending_.empty() && pending_.front().first.t_s <= m.t_s + 1e-6) {
    const auto [e, has_obs] = std::move(pending_.front());
    pending_.pop_front();
    ++gnss_epochs_;
    const bool late = m.t_s - e.t_s > 0.5 * config_.imu_step_s + 1e-6;
    if (first && late) {
      ++epochs_before_imu_;
      continue;
    }
    // An epoch inside a gap of the IMU stream would be fused at the wrong time: dropped and
    // counted. (An epoch between two regular IMU samples is fused at the later one.)
    if (gap && e.t_s > previous_imu_t_s + 1e-6 && late) {
      if (epochs_in_gaps_ == 0) first_gap_epoch_t_s_ = e.t_s;
      last_gap_epoch_t_s_ = e.t_s;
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
  for (const GnssSatObservation& o : all.observations) multi_system_ = multi_system_ || o.system != GnssSystem::gps;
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
      count_updates(*v, e.t_s);
    }
    return;
  }
  const sensors::Outage& o = outages_[static_cast<std::size_t>(outage)];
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
              return seeds::outage_rank(config_.seed, outage, a.system, a.prn) <
                     seeds::outage_rank(config_.seed, outage, b.system, b.prn);
            });
          }
          for (std::size_t i = static_cast<std::size_t>(keep); i < obs.size(); ++i) {
            limited.missing.push_back(
                {obs[i].system, obs[i].prn, obs[i].elevation_rad, obs[i].azimuth_rad, NotReceivedReason::outage});
          }
          obs.resize(static_cast<std::size_t>(keep));
          // Back in the receiver's order, (system, PRN): the kept satellites cross systems.
          std::sort(obs.begin(), obs.end(), [](const GnssSatObservation& a, const GnssSatObservation& b) {
            return std::make_pair(a.system, a.prn) < std::make_pair(b.system, b.prn);
          });
        }
        limited.fix = sensors::receiver_fix(obs, seed_ecef, config_.max_pdop);
      } else if (keep < sensors::satellites_needed_for_fix(all.fix.systems_used)) {
        limited.fix.valid = false;
        limited.fix.velocity_valid = false;
      }
      previous_visible = keep;
    }
    for (const GnssSatObservation& kept : limited.observations) {
      v->systems_kept[static_cast<std::size_t>(outage)] |= 1u << system_index(kept.system);
    }
    for (Filter& f : v->filters) f.m->gnss(limited);
    count_updates(*v, e.t_s);
  }
}

void NavSession::count_updates(Variant& v, double t_s) {
  // An epoch inside an outage counts for it; one between outages, for the next one; one after
  // the last outage, for none.
  const int inside = outage_at(t_s);
  const auto next =
      std::find_if(outages_.begin(), outages_.end(), [t_s](const sensors::Outage& o) { return o.start_s > t_s; });
  const auto i = inside >= 0 ? static_cast<std::size_t>(inside) : static_cast<std::size_t>(next - outages_.begin());
  if (i == outages_.size()) return;
  for (Filter& f : v.filters) {
    results::MethodOutageMetrics& sc = f.scores[i];
    UpdateTally tally(inside >= 0 ? sc.updates_during : sc.updates_before);
    f.m->updates(tally);
  }
}

void NavSession::output(double t_s, const TruthSample* truth) {
  const double step = 1.0 / config_.output_rate_hz;
  const bool track_due =
      config_.track_rate_hz > 0.0 && t_s + 1e-9 >= start_s_ + static_cast<double>(track_index_) / config_.track_rate_hz;
  if (track_due) {
    track_index_ = static_cast<long long>(std::floor((t_s - start_s_) * config_.track_rate_hz + 1e-6)) + 1;
  }
  if (t_s + 1e-9 < start_s_ + static_cast<double>(out_index_) * step && !track_due) return;
  const bool scored = t_s + 1e-9 >= start_s_ + static_cast<double>(out_index_) * step;
  if (scored) out_index_ = static_cast<long long>(std::floor((t_s - start_s_) / step + 1e-6)) + 1;
  const int outage = outage_at(t_s);
  // The errors are wanted at scored instants inside an outage and for the rows; elsewhere (most
  // of a drive) no error is computed, and no solution either unless a track point is due.
  const bool errors_wanted = scored && (outage >= 0 || static_cast<bool>(row_sink_));
  std::optional<Eigen::Vector3d> r_true;
  if (truth != nullptr) {
    if (errors_wanted) r_true = geodetic_to_ecef(truth->position);
    if (std::isnan(truth_first_t_s_)) truth_first_t_s_ = t_s;
    truth_last_t_s_ = t_s;
  }
  if (scored && outage >= 0) ++instants_[static_cast<std::size_t>(outage)];
  if (scored && truth != nullptr && outage >= 0) {
    speed_sum_[static_cast<std::size_t>(outage)] += std::hypot(truth->v_enu.x(), truth->v_enu.y());
    ++speed_n_[static_cast<std::size_t>(outage)];
  }
  if (track_due && truth != nullptr) truth_track_.points.push_back(track_point(t_s, truth->position, outage + 1));
  for (auto& v : variant_states_) {
    const bool track_point_due = track_due && v->index == 0;
    if (!errors_wanted && !track_point_due) continue;
    for (Filter& f : v->filters) {
      const NavSolution n = f.m->solution();
      if (track_point_due) f.track.points.push_back(track_point(t_s, n.position, outage + 1));
      if (!errors_wanted) continue;
      const double err = r_true ? horizontal_error_m(n, *r_true) : std::nan("");
      if (r_true && outage >= 0) {
        const auto i = static_cast<std::size_t>(outage);
        results::MethodOutageMetrics& sc = f.scores[i];
        f.sum2[i] += err * err;
        sc.max_2d_m = sc.samples == 0 ? err : std::max(sc.max_2d_m, err);
        sc.end_2d_m = err;
        if (sc.samples == 0) sc.start_2d_m = err;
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
        for (const Filter& f : v->filters) {
          if (f.scheme != scheme) continue;
          r.methods.push_back(f.scores[i]);
          r.methods.back().pci = pci_in(*f.m, outages_[i]);
        }
        if (r.methods.empty()) break;
        seen.push_back(vis);
        r.id = static_cast<int>(i) + 1;
        r.vehicle = vehicle_;
        r.scheme = scheme;
        r.start_s = outages_[i].start_s;
        r.duration_s = outages_[i].duration_s;
        r.visible_sats = vis;
        if (multi_system_) r.systems_remaining = system_names(v->systems_kept[i]);
        r.placed_by = outages_[i].placed_by;
        const int expected = expected_instants(outages_[i], config_.output_rate_hz);
        for (results::MethodOutageMetrics& m : r.methods) {
          if (m.samples > 0 && m.samples + 1 < expected) {
            m.rms_2d_m = m.max_2d_m = m.end_2d_m = m.start_2d_m = std::nan("");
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

double NavSession::last_imu_t_s() const noexcept {
  return last_imu_t_s_ <= -1e299 ? std::numeric_limits<double>::quiet_NaN() : last_imu_t_s_;
}

std::string NavSession::unscored_reason(std::size_t i) const {
  if (i >= outages_.size() || std::isnan(truth_first_t_s_)) return "";
  const sensors::Outage& o = outages_[i];
  const double end_s = o.start_s + o.duration_s;
  const int expected = expected_instants(o, config_.output_rate_hz);
  const int scored = speed_n_[i];
  if (scored > 0 && scored + 1 >= expected) return "";
  if (!started_)
    return "the filters never started (no fix at >= " + format_number(config_.start_speed_mps) +
           " m/s outside the outages)";
  if (start_s_ > o.start_s) {
    return "it begins before the filters start (at " + seconds_text(start_s_) +
           " s): a part of an outage is not comparable with whole ones";
  }
  const std::string counted = std::to_string(scored) + " of its " + std::to_string(expected) + " output instants";
  if (last_imu_t_s_ < end_s - 1.0 / config_.output_rate_hz) {
    return "the IMU data ends inside it (last sample at " + seconds_text(last_imu_t_s_) + " s): " + counted +
           " were scored";
  }
  if (instants_[i] > scored) {
    return "the truth is missing at " + std::to_string(instants_[i] - scored) + " of its output instants (truth seen " +
           seconds_text(truth_first_t_s_) + " .. " + seconds_text(truth_last_t_s_) + " s): " + counted + " were scored";
  }
  if (imu_gap_s_[i] > 0.0) {
    return "IMU samples are missing inside it (gaps of " + seconds_text(imu_gap_s_[i]) + " s in all): " + counted +
           " were scored";
  }
  return "only " + counted + " were scored";
}

std::vector<NavNotice> NavSession::notices() const {
  std::vector<NavNotice> out;
  const long long after = epochs_after_imu();
  if (epochs_before_imu_ > 0 || after > 0) {
    std::string detail;
    if (epochs_before_imu_ > 0) {
      detail = std::to_string(epochs_before_imu_) + " GNSS epochs before the IMU log starts (t < " +
               seconds_text(first_imu_t_s_) + " s)";
    }
    if (after > 0) {
      detail += std::string(detail.empty() ? "" : " and ") + std::to_string(after) +
                " GNSS epochs after it ends (t > " + seconds_text(last_imu_t_s_) + " s)";
    }
    out.push_back({"GNSS epochs outside the IMU log", detail + " were not used",
                   epochs_before_imu_ > 0 ? first_imu_t_s_ : last_imu_t_s_});
  }
  if (epochs_in_gaps_ > 0) {
    out.push_back({"GNSS epochs in IMU gaps",
                   std::to_string(epochs_in_gaps_) +
                       " GNSS epochs fell into gaps of the IMU stream (t = " + seconds_text(first_gap_epoch_t_s_) +
                       " .. " + seconds_text(last_gap_epoch_t_s_) + " s) and were not used",
                   first_gap_epoch_t_s_});
  }
  for (std::size_t i = 0; i < outages_.size(); ++i) {
    const std::string why = unscored_reason(i);
    if (why.empty()) continue;
    out.push_back({"outage not scored",
                   "outage " + std::to_string(i + 1) + " (" + window_text(outages_[i]) + ") has no statistics: " + why,
                   outages_[i].start_s});
  }
  for (const results::OutageResult& r : outage_results()) {
    const std::size_t i = static_cast<std::size_t>(r.id - 1);
    if (!started_ || start_s_ > outages_[i].start_s) continue;
    for (const results::MethodOutageMetrics& m : r.methods) {
      if (!m.pci || m.pci->models_fitted > 0) continue;
      std::string detail = "outage " + std::to_string(r.id) + " (" + window_text(outages_[i]) + ", " +
                           std::to_string(r.visible_sats) + " satellites kept): " + pci_idle_reason(r.scheme, *m.pci);
      out.push_back({r.scheme + " " + m.method + " made no PCI correction in an outage (it equals kf there)",
                     std::move(detail), outages_[i].start_s});
    }
  }
  return out;
}

std::string NavSession::pci_idle_reason(const std::string& scheme, const results::PciOutageMetrics& p) const {
  if (scheme == "tc3d") {
    if (p.models_attempted == 0 && p.reason.empty()) {
      return "the TC KF-PCI corrects the pseudoranges kept in a partial outage (1 to 3 usable satellites); "
             "this one has none or at least 4";
    }
    return p.reason;
  }
  if (p.models_attempted == 0 && p.reason.empty()) return "its PCI did not see the outage begin";
  const nav::PciAidingConfig& c = config_.filters.lc2d_pci;
  // What the training had, beside what the settings ask of it at this GNSS rate.
  return p.reason + " (training: " + std::to_string(p.training_samples) + " samples over " +
         seconds_text(std::isfinite(p.training_span_s) ? p.training_span_s : 0.0) + " s, GNSS every " +
         seconds_text(c.sample_interval_s) + " s; nav.pci: min_training_s " + format_number(c.min_training_s) +
         " s, memory " + std::to_string(c.fit.max_lag) + ", degree " + std::to_string(c.fit.degree) + ", window_s " +
         format_number(c.window_s) + " s)";
}

}  // namespace sumonav::sim
