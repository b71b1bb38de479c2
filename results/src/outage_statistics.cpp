#include "sumonav/results/outage_statistics.hpp"

#include <algorithm>
#include <array>
#include <map>

#include "sumonav/core/errors.hpp"

namespace sumonav::results {

namespace {

// Words a method id cannot be: "truth" names the truth tracks, and the others are keys that
// summary.json puts beside the per-method keys in one object.
std::string outage_place(const OutageResult& o) {
  return "outage " + std::to_string(o.id) + " of vehicle '" + o.vehicle + "' (scheme '" + o.scheme + "')";
}

std::ptrdiff_t position_of(const std::vector<std::string>& methods, const std::string& id) {
  return std::find(methods.begin(), methods.end(), id) - methods.begin();
}

// An outage's metrics must name methods the run lists, each once, in the run's order, so that
// every writer can take them as they come.
void check_outage_methods(const OutageResult& o, const std::vector<std::string>& methods) {
  std::ptrdiff_t previous = -1;
  for (const MethodOutageMetrics& m : o.methods) {
    const std::ptrdiff_t at = position_of(methods, m.method);
    if (at == static_cast<std::ptrdiff_t>(methods.size())) {
      throw DataError(outage_place(o),
                      "carries metrics of method '" + m.method + "', which RunResults.methods does not list");
    }
    if (at == previous) throw DataError(outage_place(o), "carries metrics of method '" + m.method + "' twice");
    if (at < previous) {
      throw DataError(outage_place(o), "carries metrics of method '" + m.method + "' out of RunResults.methods order");
    }
    previous = at;
  }
}

}  // namespace

std::vector<std::string> methods_run(const RunResults& run) {
  if (run.methods.empty()) throw DataError("RunResults.methods", "no method is listed");
  for (std::size_t i = 0; i < run.methods.size(); ++i) {
    const std::string& id = run.methods[i];
    if (!is_method_id(id)) {
      throw DataError("RunResults.methods", "'" + id +
                                                "' is not a method id (lower-case words of letters and digits joined "
                                                "by '-', e.g. kf-pci; not truth, id, run, runs, vehicle or outages)");
    }
    if (position_of(run.methods, id) != static_cast<std::ptrdiff_t>(i)) {
      throw DataError("RunResults.methods", "method '" + id + "' is listed twice");
    }
  }
  return run.methods;
}

std::vector<std::string> compared_methods(const std::vector<std::string>& methods) {
  std::vector<std::string> out;
  for (const std::string& id : methods) {
    if (id != kBaselineMethod) out.push_back(id);
  }
  return out;
}

bool has_statistics(const MethodOutageMetrics* metrics) noexcept {
  return metrics != nullptr && metrics->samples > 0 && std::isfinite(metrics->rms_2d_m);
}

bool is_scored(const OutageResult& outage, const std::vector<std::string>& methods) noexcept {
  if (methods.empty()) return false;
  return std::all_of(methods.begin(), methods.end(),
                     [&](const std::string& id) { return has_statistics(outage.metrics(id)); });
}

std::vector<const MethodOutageMetrics*> scored_metrics(const OutageResult& outage,
                                                       const std::vector<std::string>& methods) {
  std::vector<const MethodOutageMetrics*> out;
  if (!is_scored(outage, methods)) return out;
  for (const std::string& id : methods) out.push_back(outage.metrics(id));
  return out;
}

double improvement_pct(double baseline_m, double other_m) noexcept {
  if (!std::isfinite(baseline_m) || !std::isfinite(other_m) || !(baseline_m > 0.0)) return std::nan("");
  return 100.0 * (baseline_m - other_m) / baseline_m;
}

const MethodAverage* GroupAverage::method(std::string_view id) const noexcept {
  for (const MethodAverage& m : methods) {
    if (m.method == id) return &m;
  }
  return nullptr;
}

GroupAverage average_outages(const std::vector<const OutageResult*>& outages, const std::vector<std::string>& methods) {
  GroupAverage avg;
  avg.outages = static_cast<int>(outages.size());
  std::vector<double> sums(methods.size(), 0.0);
  for (const OutageResult* o : outages) {
    const std::vector<const MethodOutageMetrics*> scored = scored_metrics(*o, methods);
    if (scored.empty()) continue;
    ++avg.outages_scored;
    for (std::size_t k = 0; k < methods.size(); ++k) sums[k] += scored[k]->rms_2d_m;
  }
  for (std::size_t k = 0; k < methods.size(); ++k) {
    MethodAverage m;
    m.method = methods[k];
    if (avg.outages_scored > 0) m.rms_2d_m = sums[k] / static_cast<double>(avg.outages_scored);
    avg.methods.push_back(std::move(m));
  }
  const MethodAverage* baseline = avg.method(kBaselineMethod);
  for (MethodAverage& m : avg.methods) {
    if (baseline != nullptr && m.method != kBaselineMethod) {
      m.improvement_pct = improvement_pct(baseline->rms_2d_m, m.rms_2d_m);
    }
  }
  return avg;
}

namespace {

SchemeStatistics statistics_of(const std::string& scheme, std::vector<const OutageResult*> outages,
                               const std::vector<std::string>& methods) {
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

void check_schemes(const std::vector<std::string>& schemes) {
  for (std::size_t i = 0; i < schemes.size(); ++i) {
    if (schemes[i].empty()) throw DataError("RunResults.schemes", "empty scheme name");
    if (position_of(schemes, schemes[i]) != static_cast<std::ptrdiff_t>(i)) {
      throw DataError("RunResults.schemes", "scheme '" + schemes[i] + "' is listed twice");
    }
  }
}

}  // namespace

std::vector<SchemeStatistics> scheme_statistics(const RunResults& run) {
  const std::vector<std::string> methods = methods_run(run);
  check_schemes(run.schemes);
  std::vector<std::vector<const OutageResult*>> members(run.schemes.size());
  for (const OutageResult& o : run.outages) {
    const std::size_t scheme = static_cast<std::size_t>(position_of(run.schemes, o.scheme));
    if (scheme == run.schemes.size()) {
      throw DataError(outage_place(o), "scheme '" + o.scheme + "' is not in RunResults.schemes");
    }
    if (!std::isfinite(o.duration_s)) throw DataError(outage_place(o), "duration_s is not finite");
    check_outage_methods(o, methods);
    members[scheme].push_back(&o);
  }
  std::vector<SchemeStatistics> out;
  out.reserve(run.schemes.size());
  for (std::size_t i = 0; i < run.schemes.size(); ++i) {
    out.push_back(statistics_of(run.schemes[i], std::move(members[i]), methods));
  }
  return out;
}

}  // namespace sumonav::results
