#include "sumonav/study/ablation_study.hpp"

#include <filesystem>

#include "study_identity.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/version.hpp"
#include "sumonav/results/results_store.hpp"
#include "sumonav/study/work_folder.hpp"

namespace sumonav::study {

namespace fs = std::filesystem;

namespace {

std::string source_list(const std::vector<sensors::ErrorSource>& sources) {
  std::string s;
  for (const sensors::ErrorSource e : sources) s += (s.empty() ? "" : ",") + std::string(sensors::error_source_name(e));
  return s;
}

sensors::SensorConfigs configs_of(scenarios::Scenario& s) {
  return {&s.sensors.imu, &s.sensors.odometer, &s.gnss.receiver};
}

// A listed source the scenario itself switches off would make "all" and "without-x" the same.
void check_sources_on(const scenarios::Scenario& s) {
  sensors::ImuConfig imu = s.sensors.imu;
  sensors::OdometerConfig odometer = s.sensors.odometer;
  sensors::GnssConfig gnss = s.gnss.receiver;
  for (const sensors::ErrorSource e : s.study.ablation) {
    if (!sensors::error_source_on(e, {&imu, &odometer, &gnss})) {
      throw ConfigError(s.source + ": study.ablation",
                        "lists '" + std::string(sensors::error_source_name(e)) +
                            "', which the scenario switches off already" +
                            (e == sensors::ErrorSource::gnss ? std::string(" (gnss.errors: false)") : std::string()) +
                            ": every group would lack it");
    }
  }
}

}  // namespace

std::vector<results::AblationGroup> ablation_groups(const std::vector<sensors::ErrorSource>& sources) {
  if (sources.size() < 2) {
    throw ConfigError("study.ablation",
                      "an ablation needs at least two error sources, not " + std::to_string(sources.size()));
  }
  std::vector<std::string> names;
  for (const sensors::ErrorSource e : sources) names.emplace_back(sensors::error_source_name(e));
  std::vector<results::AblationGroup> g;
  g.push_back({"all", "all", "", names, ""});
  g.push_back({"none", "none", "", {}, ""});
  for (const std::string& n : names) g.push_back({"only-" + n, "only", n, {n}, ""});
  if (names.size() > 2) {
    for (const std::string& n : names) {
      std::vector<std::string> on;
      for (const std::string& m : names) {
        if (m != n) on.push_back(m);
      }
      g.push_back({"without-" + n, "without", n, on, ""});
    }
  }
  for (results::AblationGroup& x : g) x.folder = "groups/" + x.name;
  return g;
}

scenarios::Scenario group_scenario(const scenarios::Scenario& s, const results::AblationGroup& group) {
  scenarios::Scenario g = s;
  for (const sensors::ErrorSource e : s.study.ablation) {
    const std::string name(sensors::error_source_name(e));
    bool on = false;
    for (const std::string& x : group.on) on = on || x == name;
    if (!on) sensors::set_error_source(e, false, configs_of(g));
  }
  g.study.ablation.clear();
  g.outputs.sqlite = true;
  g.name = s.name + " [" + group.name + "]";  // what the group's summary, report and store say
  return g;
}

StudyOutcome run_ablation_study(const scenarios::Scenario& s, const StudyOptions& o, const StudyHooks& hooks,
                                const std::atomic<bool>& stop) {
  check_sources_on(s);
  const std::vector<results::AblationGroup> groups = ablation_groups(s.study.ablation);
  StudyOutcome outcome;
  outcome.partial = partial_folder(o.out);
  const fs::path groups_dir = fs::path(outcome.partial) / "groups";
  // A new ablation that fails on bad input before any group stored a unit leaves nothing; once
  // one has, or on a failure that may pass, its work stays for the resume, as a plain study's does.
  const auto nothing_stored = [&groups_dir] {
    std::error_code ec;
    return !fs::exists(groups_dir, ec) || fs::is_empty(groups_dir, ec);
  };
  const std::string scenario_text = read_file(o.input);
  StudyOptions top = o;
  top.variant = "ablation of " + source_list(s.study.ablation);
  const WorkFolderClaim claim(outcome.partial, {fingerprint_of(study_identity_text(s, top, scenario_text)), 0, 1});
  try {
    refuse_published_out(o.out);
    write_file_atomically((fs::path(outcome.partial) / "scenario.yaml").string(), scenario_text);
    fs::create_directories(groups_dir);

    scenarios::Scenario one = s;
    one.study.ablation.clear();
    const double span_s = progress_span_s(one);
    std::size_t stored = 0;  // units of the groups done so far, this session's and earlier ones
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const results::AblationGroup& group = groups[k];
      const fs::path final_dir = fs::path(outcome.partial) / group.folder;
      if (fs::is_regular_file(final_dir / "results.sqlite")) {  // finished in an earlier session
        const results::RunResults done = results::read_results_sqlite((final_dir / "results.sqlite").string()).results;
        const std::size_t units = done.vehicles.size() + done.failed_units.size();
        stored += units;
        outcome.units_resumed += units;
        continue;
      }
      if (hooks.info) {
        hooks.info("ablation group " + std::to_string(k + 1) + " of " + std::to_string(groups.size()) + ": " +
                   group.name);
      }
      StudyOptions go = o;
      go.out = final_dir.string();
      go.shared_traffic = (fs::path(outcome.partial) / "traffic").string();
      go.variant = "ablation group " + group.name;
      StudyHooks gh = hooks;
      if (hooks.progress) {
        gh.progress = [&hooks, k, span_s, &stored](double position_s, std::size_t units) {
          hooks.progress(span_s * static_cast<double>(k) + position_s, stored + units);
        };
      }
      if (hooks.warning) gh.warning = [&hooks, &group](const std::string& w) { hooks.warning(group.name + ": " + w); };
      const StudyOutcome r = run_study(group_scenario(s, group), go, gh, stop);
      outcome.units_resumed += r.units_resumed;
      if (r.interrupted) {
        outcome.interrupted = true;
        outcome.units_stored = stored + r.units_stored;
        return outcome;
      }
      stored += r.units_stored;
    }

    std::vector<results::StoredResults> read;
    std::vector<const results::RunResults*> results;
    read.reserve(groups.size());
    for (const results::AblationGroup& group : groups) {
      read.push_back(
          results::read_results_sqlite((fs::path(outcome.partial) / group.folder / "results.sqlite").string()));
      results.push_back(&read.back().results);
    }
    outcome.units_stored = stored;
    std::vector<std::string> names;
    for (const sensors::ErrorSource e : s.study.ablation) names.emplace_back(sensors::error_source_name(e));
    const results::AblationTable table = results::ablation_table(names, groups, results);
    outcome.summary = results::ablation_summary(table, s.name, *results.front(), kProgramVersion);
    write_file_atomically((fs::path(outcome.partial) / "summary.json").string(), outcome.summary.dump(2) + "\n");
    if (s.outputs.report) {
      write_file_atomically((fs::path(outcome.partial) / "report.html").string(),
                            results::ablation_report_html(table, s.name, *results.front(), true));
    }
    publish_run_folder(outcome.partial, o.out);
    outcome.final_path = o.out;
    return outcome;
  } catch (const ConfigError&) {
    if (nothing_stored()) claim.abandon();
    throw;
  } catch (const DataError&) {
    if (nothing_stored()) claim.abandon();
    throw;
  }
}

}  // namespace sumonav::study
