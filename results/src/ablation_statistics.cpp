#include <map>
#include <tuple>

#include "sumonav/core/errors.hpp"
#include "sumonav/results/ablation.hpp"
#include "sumonav/results/outage_statistics.hpp"
#include "sumonav/results/run_summary.hpp"

namespace sumonav::results {
namespace {

using nlohmann::json;

// An outage is the same across groups when run, vehicle, id and satellites kept agree (the
// scheme is the slice's).
using OutageKey = std::tuple<int, std::string, int, int>;

OutageKey key_of(const OutageResult& o) { return {o.run, o.vehicle, o.id, o.visible_sats}; }

// The RMS errors of `methods` on the scored outages of a slice, by outage, in the given order.
struct SliceValues {
  std::vector<const OutageResult*> outages;  // the slice's outages, scored or not
  std::map<OutageKey, std::vector<double>> rms_m;
  std::vector<OutageKey> order;  // of the scored ones, as met
};

SliceValues slice_values(const SchemeStatistics& stats, int visible_sats, const std::vector<std::string>& methods) {
  SliceValues v;
  for (const OutageResult* o : stats.outages) {
    if (visible_sats >= 0 && o->visible_sats != visible_sats) continue;
    v.outages.push_back(o);
    const std::vector<const MethodOutageMetrics*> m = scored_metrics(*o, methods);
    if (m.empty()) continue;
    std::vector<double> rms;
    for (const MethodOutageMetrics* x : m) rms.push_back(x->rms_2d_m);
    v.order.push_back(key_of(*o));
    v.rms_m.emplace(v.order.back(), std::move(rms));
  }
  return v;
}

// Per-outage a[k] - b[k] over the outages scored in both (in a's order).
SampleStatistics paired_difference(const SliceValues& a, std::size_t ka, const SliceValues& b, std::size_t kb) {
  std::vector<double> d;
  for (const OutageKey& k : a.order) {
    const auto it = b.rms_m.find(k);
    if (it == b.rms_m.end()) continue;
    d.push_back(a.rms_m.at(k)[ka] - it->second[kb]);
  }
  return sample_statistics(d);
}

std::size_t index_of(const std::vector<std::string>& v, std::string_view id) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] == id) return i;
  }
  return v.size();
}

std::size_t group_index(const std::vector<AblationGroup>& groups, const std::string& name) {
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (groups[i].name == name) return i;
  }
  throw DataError("ablation", "no group '" + name + "' among the groups");
}

}  // namespace

AblationTable ablation_table(const std::vector<std::string>& sources, const std::vector<AblationGroup>& groups,
                             const std::vector<const RunResults*>& results) {
  if (groups.size() != results.size() || groups.empty()) {
    throw DataError("ablation", std::to_string(groups.size()) + " groups but " + std::to_string(results.size()) +
                                    " results: each group needs its results");
  }
  AblationTable t;
  t.sources = sources;
  t.groups = groups;
  t.methods = methods_run(*results.front());
  const std::vector<std::string> compared = compared_methods(t.methods);
  const std::size_t base = index_of(t.methods, kBaselineMethod);
  std::vector<std::vector<SchemeStatistics>> stats;
  for (std::size_t g = 0; g < results.size(); ++g) {
    if (methods_run(*results[g]) != t.methods || results[g]->schemes != results.front()->schemes) {
      throw DataError("ablation", "group '" + groups[g].name + "' ran other schemes or methods than group '" +
                                      groups.front().name + "'");
    }
    stats.push_back(scheme_statistics(*results[g]));
  }
  const std::size_t all = group_index(groups, "all");
  const std::size_t none = group_index(groups, "none");
  for (std::size_t s = 0; s < stats.front().size(); ++s) {
    std::vector<int> slices{-1};
    if (stats[all][s].by_visible_sats.size() > 1) {
      for (const VisibleSatsGroup& vg : stats[all][s].by_visible_sats) slices.push_back(vg.visible_sats);
    }
    for (const int sats : slices) {
      AblationSlice slice;
      slice.scheme = stats[all][s].scheme;
      slice.visible_sats = sats;
      std::vector<SliceValues> values;
      for (std::size_t g = 0; g < groups.size(); ++g) values.push_back(slice_values(stats[g][s], sats, t.methods));
      for (std::size_t g = 0; g < groups.size(); ++g) {
        AblationRow row;
        row.group = groups[g].name;
        const MonteCarloGroup mc = monte_carlo_group(values[g].outages, t.methods);
        row.outages_scored = mc.outages_scored;
        row.methods = mc.methods;
        for (const std::string& id : compared) {
          row.minus_baseline_m.push_back(base < t.methods.size()
                                             ? paired_difference(values[g], index_of(t.methods, id), values[g], base)
                                             : SampleStatistics{});
        }
        if (base < t.methods.size() && groups[g].kind == "only") {
          row.effect_reference = "none";
          row.baseline_effect_m = paired_difference(values[g], base, values[none], base);
        } else if (base < t.methods.size() && groups[g].kind == "without") {
          row.effect_reference = "all";
          row.baseline_effect_m = paired_difference(values[all], base, values[g], base);
        }
        slice.rows.push_back(std::move(row));
      }
      t.slices.push_back(std::move(slice));
    }
  }
  return t;
}

nlohmann::json ablation_summary(const AblationTable& table, const std::string& scenario, const RunResults& any_group,
                                const std::string& program) {
  json groups = json::array();
  for (const AblationGroup& g : table.groups) {
    groups.push_back({{"name", g.name},
                      {"kind", g.kind},
                      {"source", g.source.empty() ? json(nullptr) : json(g.source)},
                      {"on", g.on},
                      {"folder", g.folder}});
  }
  const std::vector<std::string> compared = compared_methods(table.methods);
  json slices = json::array();
  for (const AblationSlice& s : table.slices) {
    json rows = json::array();
    for (const AblationRow& r : s.rows) {
      json methods = json::object();
      json improvement = json::object();
      json minus = json::object();
      for (const MethodStatistics& m : r.methods) {
        methods[m.method] = sample_statistics_json(m.rms_2d_m);
        if (m.method != kBaselineMethod) improvement[m.method] = paired_improvement_json(m.improvement);
      }
      for (std::size_t k = 0; k < compared.size(); ++k) {
        minus[compared[k]] = sample_statistics_json(r.minus_baseline_m[k]);
      }
      json row = {{"group", r.group},
                  {"outages_scored", r.outages_scored},
                  {"rms_2d_m", std::move(methods)},
                  {"improvement_pct", std::move(improvement)},
                  {"minus_kf_m", std::move(minus)}};
      if (!r.effect_reference.empty()) {
        row["kf_effect_m"] = sample_statistics_json(r.baseline_effect_m);
        row["kf_effect_reference"] = r.effect_reference;
      }
      rows.push_back(std::move(row));
    }
    slices.push_back({{"scheme", s.scheme},
                      {"visible_sats", s.visible_sats < 0 ? json(nullptr) : json(s.visible_sats)},
                      {"rows", std::move(rows)}});
  }
  return {{"study", "ablation"},
          {"created_by", program},
          {"scenario", scenario},
          {"scenario_file", any_group.scenario_file},
          {"seed", any_group.seed},
          {"runs", any_group.runs},
          {"traffic_seeds", any_group.traffic_seeds},
          {"imu_preset", any_group.imu_preset},
          {"pci_settings", any_group.pci_settings},
          {"error_sources", any_group.error_sources},
          {"methods", table.methods},
          {"scheme_order", any_group.schemes},
          {"sources", table.sources},
          {"groups", std::move(groups)},
          {"ablation", std::move(slices)}};
}

}  // namespace sumonav::results
