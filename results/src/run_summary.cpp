#include "sumonav/results/run_summary.hpp"

#include <algorithm>
#include <cmath>

#include "html_text.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/results/gnss_availability_summary.hpp"
#include "sumonav/results/monte_carlo_statistics.hpp"
#include "sumonav/results/outage_statistics.hpp"

namespace sumonav::results {

namespace {

using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json counts_json(const UpdateCounts& c) {
  return {{"fused", c.fused},
          {"rejected", c.rejected},
          {"resets", c.resets},
          {"nis_per_dof", number_or_null(c.nis_per_dof())}};
}

json updates_json(const UpdateCounts& before, const UpdateCounts& during) {
  return {{"before", counts_json(before)}, {"during", counts_json(during)}};
}

json pci_json(const PciOutageMetrics& p) {
  return {{"models_attempted", p.models_attempted},
          {"models_fitted", p.models_fitted},
          {"cascades", p.cascades},
          {"training_samples", p.training_samples},
          {"training_span_s", number_or_null(p.training_span_s)},
          {"target_rms", number_or_null(p.target_rms)},
          {"vaf_pct", number_or_null(p.vaf_pct)},
          {"inputs_clamped", p.inputs_clamped},
          {"corrections_applied", p.corrections_applied},
          {"corrections_guarded", p.corrections_guarded},
          {"max_abs_correction", number_or_null(p.max_abs_correction)},
          {"models_gated", p.models_gated},
          {"validation_ratio", number_or_null(p.validation_ratio)},
          {"reason", p.reason},
          {"training_emptied_s", number_or_null(p.training_emptied_s)}};
}

json metrics_json(const MethodOutageMetrics* m) {
  if (m == nullptr) {
    return {{"rms_2d_m", nullptr},   {"max_2d_m", nullptr}, {"end_2d_m", nullptr},
            {"start_2d_m", nullptr}, {"samples", 0},        {"updates", updates_json({}, {})}};
  }
  json j = {{"rms_2d_m", number_or_null(m->rms_2d_m)},
            {"max_2d_m", number_or_null(m->max_2d_m)},
            {"end_2d_m", number_or_null(m->end_2d_m)},
            {"start_2d_m", number_or_null(m->start_2d_m)},
            {"samples", m->samples},
            {"updates", updates_json(m->updates_before, m->updates_during)}};
  if (m->pci) j["pci"] = pci_json(*m->pci);
  return j;
}

// Every outage's update counts added up per method (all runs, every satellite count).
json scheme_updates_json(const SchemeStatistics& s, const std::vector<std::string>& methods) {
  json j = json::object();
  for (const std::string& id : methods) {
    UpdateCounts before;
    UpdateCounts during;
    bool ran = false;
    for (const OutageResult* o : s.outages) {
      const MethodOutageMetrics* m = o->metrics(id);
      if (m == nullptr) continue;
      ran = true;
      before += m->updates_before;
      during += m->updates_during;
    }
    if (ran) j[id] = updates_json(before, during);
  }
  return j;
}

json average_json(const GroupAverage& a) {
  json j = {{"outages_scored", a.outages_scored}};
  for (const MethodAverage& m : a.methods) j[m.method] = number_or_null(m.rms_2d_m);
  return j;
}

// Keyed by each method compared with the baseline.
json improvement_json(const GroupAverage& a) {
  json j = json::object();
  for (const MethodAverage& m : a.methods) {
    if (m.method != kBaselineMethod) j[m.method] = number_or_null(m.improvement_pct);
  }
  return j;
}

json interval_json(double lo, double hi) { return json::array({number_or_null(lo), number_or_null(hi)}); }

// The members shared by the whole-scheme object and every group of `monte_carlo`.
json mc_group_json(const MonteCarloGroup& g) {
  json j = {{"outages", g.outages}, {"outages_scored", g.outages_scored}};
  json improvement = json::object();
  for (const MethodStatistics& m : g.methods) {
    j[m.method] = sample_statistics_json(m.rms_2d_m);
    if (m.method != kBaselineMethod) improvement[m.method] = paired_improvement_json(m.improvement);
  }
  j["improvement_pct"] = std::move(improvement);
  return j;
}

json monte_carlo_json(const MonteCarloStatistics& mc) {
  json j = mc_group_json(mc.all);
  j["runs"] = mc.runs;
  json by_duration = json::array();
  for (const MonteCarloDurationGroup& g : mc.by_duration_s) {
    json e = mc_group_json(g.stats);
    e["duration_s"] = g.duration_s;
    by_duration.push_back(std::move(e));
  }
  json by_sats = json::array();
  for (const MonteCarloSatsGroup& g : mc.by_visible_sats) {
    json e = mc_group_json(g.stats);
    e["visible_sats"] = g.visible_sats;
    by_sats.push_back(std::move(e));
  }
  json by_run = json::array();
  for (const MonteCarloRun& r : mc.by_run) {
    by_run.push_back({{"run", r.run},
                      {"outages", r.average.outages},
                      {"average", average_json(r.average)},
                      {"improvement_pct", improvement_json(r.average)}});
  }
  j["by_duration_s"] = std::move(by_duration);
  j["by_visible_sats"] = std::move(by_sats);
  j["by_run"] = std::move(by_run);
  return j;
}

json outage_json(const OutageResult& o, const std::vector<std::string>& methods) {
  json j = {{"run", o.run},
            {"id", o.id},
            {"vehicle", o.vehicle},
            {"start_s", number_or_null(o.start_s)},
            {"duration_s", number_or_null(o.duration_s)},
            {"visible_sats", o.visible_sats},
            {"placed_by", o.placed_by},
            {"mean_speed_mps", number_or_null(o.mean_speed_mps)}};
  // Only multi-system runs say which systems an outage kept (GPS-only summaries unchanged).
  if (!o.systems_remaining.empty()) j["systems_remaining"] = o.systems_remaining;
  for (const std::string& id : methods) j[id] = metrics_json(o.metrics(id));
  return j;
}

json scheme_json(const SchemeStatistics& s, const MonteCarloStatistics& mc, const std::vector<std::string>& methods) {
  json outages = json::array();
  for (const OutageResult* o : s.outages) outages.push_back(outage_json(*o, methods));
  json by_sats = json::array();
  for (const VisibleSatsGroup& g : s.by_visible_sats) {
    by_sats.push_back({{"visible_sats", g.visible_sats},
                       {"outages", g.average.outages},
                       {"durations_s", g.durations_s},
                       {"average", average_json(g.average)},
                       {"improvement_pct", improvement_json(g.average)}});
  }
  json by_duration = json::array();
  for (const DurationGroup& g : s.by_duration_s) {
    by_duration.push_back({{"duration_s", g.duration_s},
                           {"outages", g.average.outages},
                           {"average", average_json(g.average)},
                           {"improvement_pct", improvement_json(g.average)}});
  }
  return {{"outages", std::move(outages)},
          {"average", average_json(s.average)},
          {"improvement_pct", improvement_json(s.average)},
          {"updates", scheme_updates_json(s, methods)},
          {"by_visible_sats", std::move(by_sats)},
          {"by_duration_s", std::move(by_duration)},
          {"monte_carlo", monte_carlo_json(mc)}};
}

json vehicle_json(const VehicleResult& v) {
  json j = {{"run", v.run},
            {"vehicle", v.vehicle},
            {"start_s", number_or_null(v.start_s)},
            {"end_s", number_or_null(v.end_s)},
            {"nav_start_s", number_or_null(v.nav_start_s)},
            {"gnss_epochs", v.gnss_epochs},
            {"fixes", v.fixes},
            {"gnss_epochs_in_imu_gaps", v.gnss_epochs_in_imu_gaps},
            {"distance_m", number_or_null(v.distance_m)},
            {"skipped_reason", v.skipped_reason}};
  // Multi-system receivers only: a GPS-only summary keeps its keys.
  if (!v.gnss_availability.empty()) j["gnss_availability"] = gnss_availability_json(v.gnss_availability);
  return j;
}

std::string csv_number(double v) { return std::isfinite(v) ? format_number(v) : std::string(); }

std::string csv_counts(const UpdateCounts& c) {
  return std::to_string(c.fused) + ',' + std::to_string(c.rejected) + ',' + std::to_string(c.resets) + ',' +
         csv_number(c.nis_per_dof());
}

// Fifteen cells; empty for a method without PCI.
std::string csv_pci(const std::optional<PciOutageMetrics>& p) {
  if (!p) return ",,,,,,,,,,,,,,";
  return std::to_string(p->models_attempted) + ',' + std::to_string(p->models_fitted) + ',' +
         std::to_string(p->cascades) + ',' + std::to_string(p->training_samples) + ',' +
         csv_number(p->training_span_s) + ',' + csv_number(p->target_rms) + ',' + csv_number(p->vaf_pct) + ',' +
         std::to_string(p->inputs_clamped) + ',' + std::to_string(p->corrections_applied) + ',' +
         std::to_string(p->corrections_guarded) + ',' + csv_number(p->max_abs_correction) + ',' +
         std::to_string(p->models_gated) + ',' + csv_number(p->validation_ratio) + ',' + csv_quoted(p->reason) + ',' +
         csv_number(p->training_emptied_s);
}

std::string csv_metrics(const MethodOutageMetrics* m) {
  const MethodOutageMetrics none;
  const MethodOutageMetrics& v = m != nullptr ? *m : none;
  return csv_number(v.rms_2d_m) + ',' + csv_number(v.max_2d_m) + ',' + csv_number(v.end_2d_m) + ',' +
         csv_number(v.start_2d_m) + ',' + std::to_string(v.samples) + ',' + csv_counts(v.updates_before) + ',' +
         csv_counts(v.updates_during) + ',' + csv_pci(v.pci);
}

}  // namespace

nlohmann::json sample_statistics_json(const SampleStatistics& s) {
  return {{"n", s.n},
          {"mean", number_or_null(s.mean)},
          {"median", number_or_null(s.median)},
          {"p95", number_or_null(s.p95)},
          {"sd", number_or_null(s.sd)},
          {"ci95", interval_json(s.ci95_lo, s.ci95_hi)}};
}

nlohmann::json paired_improvement_json(const PairedImprovement& p) {
  return {{"n", p.n},
          {"value", number_or_null(p.value_pct)},
          {"se", number_or_null(p.se_pct)},
          {"ci95", interval_json(p.ci95_lo, p.ci95_hi)}};
}

std::string interval_text(const nlohmann::json& stats, int decimals, const std::string& missing) {
  const int n = stats.value("n", 2);
  if (n < 2) return "n = " + std::to_string(n);
  const nlohmann::json& ci = stats.at("ci95");
  if (ci.at(0).is_null() || ci.at(1).is_null()) return missing;
  return "[" + html::fixed(ci.at(0).get<double>(), decimals) + ", " + html::fixed(ci.at(1).get<double>(), decimals) +
         "]";
}

nlohmann::json summarize(const RunResults& run) {
  const std::vector<std::string> methods = methods_run(run);
  const std::vector<MonteCarloStatistics> mc = monte_carlo_statistics(run);  // checks the run numbers too
  const std::vector<SchemeStatistics> stats = scheme_statistics(run);
  json vehicles = json::array();
  for (const VehicleResult& v : run.vehicles) vehicles.push_back(vehicle_json(v));
  json schemes = json::object();
  for (std::size_t i = 0; i < stats.size(); ++i) schemes[stats[i].scheme] = scheme_json(stats[i], mc[i], methods);
  json failed = json::array();
  for (const FailedUnit& f : run.failed_units) {
    failed.push_back({{"run", f.run}, {"vehicle", f.vehicle}, {"traffic_seed", f.traffic_seed}, {"reason", f.reason}});
  }
  json out = {{"scenario", run.scenario},
              {"scenario_file", run.scenario_file},
              {"seed", run.seed},
              {"start_utc", run.start_utc},
              {"gps_week", run.gps_week},
              {"gps_tow_s", number_or_null(run.gps_tow_s)},
              {"duration_s", number_or_null(run.duration_s)},
              {"imu_preset", run.imu_preset},
              {"pci_settings", run.pci_settings},
              {"error_sources", run.error_sources},
              {"methods", run.methods},
              {"scheme_order", run.schemes},
              {"runs", run.runs},
              {"traffic_seeds", run.traffic_seeds},
              {"failed_units", std::move(failed)},
              {"vehicles", std::move(vehicles)},
              {"schemes", std::move(schemes)}};
  const std::vector<GnssAvailability> fleet = fleet_gnss_availability(run);
  if (!fleet.empty()) out["gnss_availability"] = gnss_availability_json(fleet);
  return out;
}

std::string outages_csv(const RunResults& run) {
  const std::vector<std::string> methods = methods_run(run);
  scheme_statistics(run);  // the same consistency checks as summarize()
  check_run_numbers(run);
  std::string csv =
      "run,scheme,vehicle,outage,start_s,duration_s,visible_sats,placed_by,method,rms_2d_m,max_2d_m,end_2d_m,"
      "start_2d_m,"
      "samples,before_fused,before_rejected,before_resets,before_nis_per_dof,during_fused,during_rejected,"
      "during_resets,during_nis_per_dof,pci_models_attempted,pci_models_fitted,pci_cascades,pci_training_samples,"
      "pci_training_span_s,pci_target_rms,pci_vaf_pct,pci_inputs_clamped,pci_corrections_applied,"
      "pci_corrections_guarded,pci_max_abs_correction,pci_models_gated,pci_validation_ratio,pci_reason,pci_training_"
      "emptied_s";
  // Multi-system runs: a last column with the systems each outage kept (GPS-only files unchanged).
  const bool with_systems = std::any_of(run.outages.begin(), run.outages.end(),
                                        [](const OutageResult& o) { return !o.systems_remaining.empty(); });
  csv += with_systems ? ",systems_remaining\n" : "\n";
  for (const OutageResult& o : run.outages) {
    const std::string head = std::to_string(o.run) + ',' + csv_quoted(o.scheme) + ',' + csv_quoted(o.vehicle) + ',' +
                             std::to_string(o.id) + ',' + csv_number(o.start_s) + ',' + csv_number(o.duration_s) + ',' +
                             std::to_string(o.visible_sats) + ',' + csv_quoted(o.placed_by) + ',';
    const std::string tail = with_systems ? ',' + csv_quoted(o.systems_remaining) : std::string();
    for (const std::string& id : methods) csv += head + id + ',' + csv_metrics(o.metrics(id)) + tail + '\n';
  }
  return csv;
}

}  // namespace sumonav::results
