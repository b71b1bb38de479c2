#include "sumonav/results/outage_statistics.hpp"

#include <algorithm>
#include <map>

#include "sumonav/core/errors.hpp"

namespace sumonav::results {

const char* method_key(Method m) noexcept { return m == Method::kf ? "kf" : "kf_pci"; }

const char* method_label(Method m) noexcept { return m == Method::kf ? "KF" : "KF-PCI"; }

MethodsRun methods_run(const RunResults& run) {
  MethodsRun out;
  for (const std::string& name : run.methods) {
    bool* flag = nullptr;
    if (name == "kf") flag = &out.kf;
    if (name == "kf_pci") flag = &out.kf_pci;
    if (flag == nullptr) {
      throw DataError("RunResults.methods", "unknown method '" + name + "' (expected kf or kf_pci)");
    }
    if (*flag) throw DataError("RunResults.methods", "method '" + name + "' is listed twice");
    *flag = true;
  }
  return out;
}

const MethodOutageMetrics* metrics_of(const OutageResult& outage, Method m) noexcept {
  const std::optional<MethodOutageMetrics>& slot = m == Method::kf ? outage.kf : outage.kf_pci;
  return slot ? &*slot : nullptr;
}

bool has_statistics(const MethodOutageMetrics* metrics) noexcept {
  return metrics != nullptr && metrics->samples > 0 && std::isfinite(metrics->rms_2d_m);
}

bool is_scored(const OutageResult& outage, const MethodsRun& methods) noexcept {
  if (!methods.kf && !methods.kf_pci) return false;
  for (const Method m : kMethods) {
    if (methods.has(m) && !has_statistics(metrics_of(outage, m))) return false;
  }
  return true;
}

double improvement_pct(double kf_m, double kf_pci_m) noexcept {
  if (!std::isfinite(kf_m) || !std::isfinite(kf_pci_m) || !(kf_m > 0.0)) return std::nan("");
  return 100.0 * (kf_m - kf_pci_m) / kf_m;
}

GroupAverage average_outages(const std::vector<const OutageResult*>& outages, const MethodsRun& methods) {
  GroupAverage avg;
  avg.outages = static_cast<int>(outages.size());
  double sum_kf = 0.0;
  double sum_kf_pci = 0.0;
  for (const OutageResult* o : outages) {
    if (!is_scored(*o, methods)) continue;
    ++avg.outages_scored;
    if (methods.kf) sum_kf += o->kf->rms_2d_m;
    if (methods.kf_pci) sum_kf_pci += o->kf_pci->rms_2d_m;
  }
  if (avg.outages_scored > 0) {
    const double n = static_cast<double>(avg.outages_scored);
    if (methods.kf) avg.kf_rms_2d_m = sum_kf / n;
    if (methods.kf_pci) avg.kf_pci_rms_2d_m = sum_kf_pci / n;
  }
  avg.improvement_pct = improvement_pct(avg.kf_rms_2d_m, avg.kf_pci_rms_2d_m);
  return avg;
}

namespace {

std::string outage_place(const OutageResult& o) {
  return "outage " + std::to_string(o.id) + " of vehicle '" + o.vehicle + "' (scheme '" + o.scheme + "')";
}

SchemeStatistics statistics_of(const std::string& scheme, std::vector<const OutageResult*> outages,
                               const MethodsRun& methods) {
  SchemeStatistics s;
  s.scheme = scheme;
  s.outages = std::move(outages);
  s.average = average_outages(s.outages, methods);

  // Ordered maps keep the group order fixed; the members keep RunResults order.
  std::map<int, std::vector<const OutageResult*>, std::greater<>> by_sats;
  std::map<double, std::vector<const OutageResult*>> by_duration;
  for (const OutageResult* o : s.outages) {
    by_sats[o->visible_sats].push_back(o);
    by_duration[o->duration_s].push_back(o);
  }
  for (const auto& [sats, members] : by_sats) {
    VisibleSatsGroup g;
    g.visible_sats = sats;
    for (const OutageResult* o : members) g.durations_s.push_back(o->duration_s);
    std::sort(g.durations_s.begin(), g.durations_s.end());
    g.durations_s.erase(std::unique(g.durations_s.begin(), g.durations_s.end()), g.durations_s.end());
    g.average = average_outages(members, methods);
    s.by_visible_sats.push_back(std::move(g));
  }
  for (const auto& [duration, members] : by_duration) {
    s.by_duration_s.push_back({duration, average_outages(members, methods)});
  }
  return s;
}

}  // namespace

std::vector<SchemeStatistics> scheme_statistics(const RunResults& run) {
  const MethodsRun methods = methods_run(run);
  std::vector<std::vector<const OutageResult*>> members(run.schemes.size());
  for (std::size_t i = 0; i < run.schemes.size(); ++i) {
    if (run.schemes[i].empty()) throw DataError("RunResults.schemes", "empty scheme name");
    if (std::find(run.schemes.begin(), run.schemes.begin() + static_cast<std::ptrdiff_t>(i), run.schemes[i]) !=
        run.schemes.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw DataError("RunResults.schemes", "scheme '" + run.schemes[i] + "' is listed twice");
    }
  }
  for (const OutageResult& o : run.outages) {
    const auto it = std::find(run.schemes.begin(), run.schemes.end(), o.scheme);
    if (it == run.schemes.end()) {
      throw DataError(outage_place(o), "scheme '" + o.scheme + "' is not in RunResults.schemes");
    }
    if (!std::isfinite(o.duration_s)) {
      throw DataError(outage_place(o), "duration_s is not finite");
    }
    for (const Method m : kMethods) {
      if (!methods.has(m) && metrics_of(o, m) != nullptr) {
        throw DataError(outage_place(o), std::string("carries ") + method_key(m) +
                                             " metrics but RunResults.methods does not list " + method_key(m));
      }
    }
    members[static_cast<std::size_t>(it - run.schemes.begin())].push_back(&o);
  }
  std::vector<SchemeStatistics> out;
  out.reserve(run.schemes.size());
  for (std::size_t i = 0; i < run.schemes.size(); ++i) {
    out.push_back(statistics_of(run.schemes[i], std::move(members[i]), methods));
  }
  return out;
}

}  // namespace sumonav::results
