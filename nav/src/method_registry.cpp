#include "sumonav/nav/method_registry.hpp"

#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"

namespace sumonav::nav {

std::string_view scheme_id(Scheme s) noexcept { return s == Scheme::lc2d ? "lc2d" : "tc3d"; }

namespace {

// A filter's ring holds the records of one epoch: it is emptied before the filter takes the
// next (every update a filter makes is a GNSS one; the rings hold an epoch's worth).
Lc2dFilter::RecordRing& records_of(Lc2dFilter& f) { return f.records(); }
Lc2dFilter::RecordRing& records_of(Lc2dKfPci& f) { return f.kf().records(); }
Tc3dFilter::RecordRing& records_of(Tc3dFilter& f) { return f.records(); }
Tc3dFilter::RecordRing& records_of(Tc3dKfPci& f) { return f.filter().records(); }
Lc2dFilter::RecordRing& records_of(Lc2dKfOracle& f) { return f.kf().records(); }
Tc3dFilter::RecordRing& records_of(Tc3dKfOracle& f) { return f.filter().records(); }
const Lc2dFilter::RecordRing& records_of(const Lc2dKfOracle& f) { return f.kf().records(); }
const Tc3dFilter::RecordRing& records_of(const Tc3dKfOracle& f) { return f.filter().records(); }
const Lc2dFilter::RecordRing& records_of(const Lc2dFilter& f) { return f.records(); }
const Lc2dFilter::RecordRing& records_of(const Lc2dKfPci& f) { return f.kf().records(); }
const Tc3dFilter::RecordRing& records_of(const Tc3dFilter& f) { return f.records(); }
const Tc3dFilter::RecordRing& records_of(const Tc3dKfPci& f) { return f.filter().records(); }

template <class Filter>
std::optional<std::vector<PciOutageDiagnostics>> pci_of(const Filter&) {
  return std::nullopt;
}
std::optional<std::vector<PciOutageDiagnostics>> pci_of(const Tc3dKfPci& f) { return f.outage_diagnostics(); }
PciOutageDiagnostics diagnostics_of(const LcPciOutageReport& r) {
  PciOutageDiagnostics d;
  d.start_s = r.start_s;
  d.models_attempted = 1;
  d.models_fitted = r.fitted ? 1 : 0;
  d.cascades = r.cascades;
  d.training_samples = r.training_samples;
  d.training_span_s = r.training_span_s;
  d.target_rms = r.target_rms_rad;
  d.vaf_pct = r.fitted ? r.fit_vaf_pct : std::nan("");  // a failed fit may leave its VAF
  d.inputs_clamped = r.inputs_clamped;
  d.corrections_applied = r.predictions;
  d.corrections_guarded = r.corrections_guarded;
  d.max_abs_correction = r.max_abs_correction_rad;
  d.models_gated = r.gated ? 1 : 0;
  d.validation_ratio = r.validation_ratio;
  d.reason = r.reason;
  d.training_emptied_s = r.training_emptied_s;
  return d;
}
std::vector<PciOutageDiagnostics> diagnostics_of(const std::vector<LcPciOutageReport>& reports) {
  std::vector<PciOutageDiagnostics> out;
  out.reserve(reports.size());
  for (const LcPciOutageReport& r : reports) out.push_back(diagnostics_of(r));
  return out;
}
std::optional<std::vector<PciOutageDiagnostics>> pci_of(const Lc2dKfPci& f) {
  return diagnostics_of(f.outage_reports());
}

template <class Filter>
void keep_of(Filter&, const PciOutageRetention&) {}
void keep_of(Tc3dKfPci& f, const PciOutageRetention& r) { f.set_retention(r); }
void keep_of(Lc2dKfPci& f, const PciOutageRetention& r) { f.set_retention(r); }

// Only the oracles read the truth (the TC one reads its labels off the observations).
template <class Filter>
void truth_to(Filter&, const TruthSample&) {}
void truth_to(Lc2dKfOracle& f, const TruthSample& t) { f.on_truth(t.t_s, t.azimuth_rad); }

template <class Ring>
void hand_over(const Ring& ring, UpdateSink& into) {
  for (std::size_t i = 0; i < ring.size(); ++i) into.on_update(ring[i]);
}

// One filter behind the NavMethod interface; kTight: it takes observations (TC), else fixes.
template <class Filter, bool kTight>
class FilterMethod final : public NavMethod {
 public:
  template <class... Configs>
  explicit FilterMethod(const Configs&... configs) : f_(configs...) {}
  void start(const NavSolution& s, double speed_mps, const GnssFix& fix) override {
    if constexpr (kTight) {
      f_.initialize(s, speed_mps, fix.clock_bias_m, fix.clock_drift_mps);
    } else {
      f_.initialize(s, speed_mps);
    }
  }
  void imu(const ImuSample& m) override { f_.on_imu(m); }
  void odometer(const OdoSample& m) override { f_.on_odometer(m); }
  void gnss(const GnssEpoch& e) override {
    records_of(f_).clear();
    const std::uint64_t lost = records_of(f_).overwritten();
    if constexpr (kTight) {
      f_.on_gnss(e);
    } else {
      f_.on_gnss_fix(e.t_s, e.fix);
    }
    // Counts that silently miss records would misreport the filter's consistency.
    if (records_of(f_).overwritten() != lost) {
      throw FilterError("epoch at " + format_number(e.t_s) + " s: more update records than the filter's ring holds (" +
                        std::to_string(records_of(f_).capacity()) + ") in one epoch");
    }
  }
  NavSolution solution() const override { return f_.solution(); }
  void updates(UpdateSink& into) const override { hand_over(records_of(f_), into); }
  std::optional<std::vector<PciOutageDiagnostics>> pci_outages() const override { return pci_of(f_); }
  void keep_pci_outages(const PciOutageRetention& r) override { keep_of(f_, r); }
  void truth(const TruthSample& t) override { truth_to(f_, t); }
  const Filter& filter() const noexcept { return f_; }

 private:
  Filter f_;
};

using LcKf = FilterMethod<Lc2dFilter, false>;
using LcKfPci = FilterMethod<Lc2dKfPci, false>;
using TcKf = FilterMethod<Tc3dFilter, true>;
using TcKfPci = FilterMethod<Tc3dKfPci, true>;
using LcOracle = FilterMethod<Lc2dKfOracle, false>;
using TcOracle = FilterMethod<Tc3dKfOracle, true>;

// The LC KF when LC KF-PCI runs too: Lc2dKfPci runs that very filter (its KF solution is the
// KF's, bit for bit), so the KF reads it; the KF-PCI method, fed by the session, drives both.
class LcKfView final : public NavMethod {
 public:
  explicit LcKfView(const LcKfPci& host) : host_(host) {}
  void start(const NavSolution&, double, const GnssFix&) override {}
  void imu(const ImuSample&) override {}
  void odometer(const OdoSample&) override {}
  void gnss(const GnssEpoch&) override {}
  NavSolution solution() const override { return host_.filter().kf_solution(); }
  void updates(UpdateSink& into) const override { host_.updates(into); }

 private:
  const LcKfPci& host_;
};

std::vector<MethodRow> built_in_rows() {
  std::vector<MethodRow> rows;
  rows.push_back(
      {Scheme::lc2d, "kf", "the loosely coupled 2D RISS/GNSS Kalman filter (seed section 7)",
       [](const MethodSettings& s) { return std::make_unique<LcKf>(s.lc2d_filter); }, "kf-pci",
       [](const NavMethod& host) { return std::make_unique<LcKfView>(dynamic_cast<const LcKfPci&>(host)); }});
  rows.push_back({Scheme::lc2d,
                  "kf-pci",
                  "the LC KF with PCI azimuth corrections through outages (seed section 8)",
                  [](const MethodSettings& s) { return std::make_unique<LcKfPci>(s.lc2d_filter, s.lc2d_pci); },
                  "",
                  {}});
  rows.push_back({Scheme::tc3d,
                  "kf",
                  "the tightly coupled 3D RISS/GNSS Kalman filter (seed sections 6-7)",
                  [](const MethodSettings& s) { return std::make_unique<TcKf>(s.tc3d.filter); },
                  "",
                  {}});
  rows.push_back({Scheme::tc3d,
                  "kf-pci",
                  "the TC KF with PCI pseudorange corrections in partial outages (seed section 9)",
                  [](const MethodSettings& s) { return std::make_unique<TcKfPci>(s.tc3d); },
                  "",
                  {}});
  rows.push_back({Scheme::lc2d,
                  "kf-oracle",
                  "oracle: the LC KF-PCI's ceiling, its outage mechanization held at the true azimuth",
                  [](const MethodSettings& s) { return std::make_unique<LcOracle>(s.lc2d_filter); },
                  "",
                  {},
                  true});
  rows.push_back({Scheme::tc3d,
                  "kf-oracle",
                  "oracle: the TC KF-PCI's ceiling, the kept pseudoranges corrected by their true errors",
                  [](const MethodSettings& s) { return std::make_unique<TcOracle>(s.tc3d.filter); },
                  "",
                  {},
                  true});
  return rows;
}

// A deque: sessions keep pointers to rows, and push_back leaves the others where they are.
std::deque<MethodRow>& registry() {
  static std::deque<MethodRow> rows = [] {
    std::vector<MethodRow> built_in = built_in_rows();
    return std::deque<MethodRow>(std::make_move_iterator(built_in.begin()), std::make_move_iterator(built_in.end()));
  }();
  return rows;
}

}  // namespace

const std::deque<MethodRow>& MethodRegistry::rows() { return registry(); }

const MethodRow* MethodRegistry::find(Scheme scheme, std::string_view id) {
  for (const MethodRow& r : registry()) {
    if (r.scheme == scheme && r.id == id) return &r;
  }
  return nullptr;
}

std::vector<std::string> MethodRegistry::ids() {
  std::vector<std::string> out;
  for (const MethodRow& r : registry()) {
    bool seen = false;
    for (const std::string& id : out) seen = seen || id == r.id;
    if (!seen) out.push_back(r.id);
  }
  return out;
}

void MethodRegistry::add(MethodRow row) {
  const std::string where = "method '" + row.id + "' (" + std::string(scheme_id(row.scheme)) + ")";
  if (!is_method_id(row.id)) throw ConfigError(where, "a method id is lower-case words joined by '-'");
  if (!row.make) throw ConfigError(where, "has no factory");
  if (find(row.scheme, row.id) != nullptr) throw ConfigError(where, "is registered already");
  if (!row.reads_from.empty() && (find(row.scheme, row.reads_from) == nullptr || !row.view)) {
    throw ConfigError(where, "reads from '" + row.reads_from + "', which is not registered, or has no view");
  }
  // The truth reaches only methods whose name says they are oracles.
  if (row.oracle != (row.id.find("oracle") != std::string::npos)) {
    throw ConfigError(where, row.oracle ? "is an oracle: its id must contain 'oracle'"
                                        : "is not an oracle: its id must not contain 'oracle'");
  }
  registry().push_back(std::move(row));
}

}  // namespace sumonav::nav
