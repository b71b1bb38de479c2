// The error-source ablation as a study mode: its groups, their scenarios, one recording shared
// by every group, the "all" group equal to the plain study (common random numbers), the
// table's paired effects against the groups' own results, and the resume group by group.

#include "sumonav/study/ablation_study.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "grid_study.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/results/results_store.hpp"
#include "sumonav/study/work_folder.hpp"

namespace sumonav::study {
namespace {

namespace fs = std::filesystem;
using sensors::ErrorSource;

TEST(AblationGroups, AllNoneEachAloneAndAllButEach) {
  const std::vector<results::AblationGroup> g =
      ablation_groups({ErrorSource::turn_on, ErrorSource::arw, ErrorSource::gnss});
  std::vector<std::string> names;
  for (const results::AblationGroup& x : g) names.push_back(x.name);
  EXPECT_EQ(names, (std::vector<std::string>{"all", "none", "only-turn_on", "only-arw", "only-gnss", "without-turn_on",
                                             "without-arw", "without-gnss"}));
  EXPECT_EQ(g[0].on, (std::vector<std::string>{"turn_on", "arw", "gnss"}));
  EXPECT_TRUE(g[1].on.empty());
  EXPECT_EQ(g[6].on, (std::vector<std::string>{"turn_on", "gnss"}));
  EXPECT_EQ(g[6].kind, "without");
  EXPECT_EQ(g[6].source, "arw");
  EXPECT_EQ(g[6].folder, "groups/without-arw");
  // Two sources: all-but-one is the other alone, so no "without" groups.
  EXPECT_EQ(ablation_groups({ErrorSource::turn_on, ErrorSource::arw}).size(), 4u);
  EXPECT_THROW(ablation_groups({ErrorSource::turn_on}), ConfigError);
}

TEST(AblationGroups, AGroupSwitchesOffOnlyTheAblatedSourcesItLacks) {
  scenarios::Scenario s;
  s.study.ablation = {ErrorSource::turn_on, ErrorSource::arw, ErrorSource::gnss};
  s.outputs.sqlite = false;
  const std::vector<results::AblationGroup> g = ablation_groups(s.study.ablation);
  const scenarios::Scenario only = group_scenario(s, g[2]);  // only-turn_on
  EXPECT_TRUE(only.sensors.imu.errors.turn_on);
  EXPECT_FALSE(only.sensors.imu.errors.arw);
  EXPECT_FALSE(only.gnss.receiver.errors_enabled);
  EXPECT_TRUE(only.sensors.imu.errors.vrw);  // not ablated: as the scenario has it
  EXPECT_TRUE(only.sensors.odometer.errors_enabled);
  EXPECT_TRUE(only.outputs.sqlite);
  EXPECT_TRUE(only.study.ablation.empty());
  const scenarios::Scenario all = group_scenario(s, g[0]);
  EXPECT_EQ(all.sensors.imu.errors, sensors::ImuErrorSwitches{});
}

class AblationStudyTest : public test::ScratchFolderTest {
 protected:
  std::string write_scenario(const std::string& study,
                             const std::string& monte_carlo = "monte_carlo: {runs: 3}\n") const {
    return write("ablation.yaml", test::grid_scenario("ablation-test",
                                                      "nav:\n  schemes: [lc2d]\n  methods: [kf, kf-pci]\n"
                                                      "outputs: {report: false, tracks: false}\n" +
                                                          monte_carlo + study));
  }
  StudyOptions options(const std::string& scenario, const std::string& out_name) const {
    StudyOptions o;
    o.input = scenario;
    o.out = (dir_ / out_name).string();
    o.threads = 2;
    return o;
  }
  // A recorder running SUMO here, counting its calls.
  StudyHooks counting_recorder(int& calls) const {
    StudyHooks h;
    h.record_traffic = [&calls](const RecordingRequest& q, const std::atomic<bool>&,
                                const std::function<void(double)>& on_time) {
      ++calls;
      TrafficInput in = traffic_input(scenarios::load_scenario(q.scenario_path), q.vehicles);
      in.seed = q.study_seed;
      in.sumo.seed = q.traffic_seed;
      record_traffic(in, {}, q.scenario_path, q.recording, on_time);
      return RecordingOutcome{};
    };
    return h;
  }
};

const nlohmann::json& row_of(const nlohmann::json& slice, const std::string& group) {
  for (const nlohmann::json& r : slice["rows"]) {
    if (r["group"] == group) return r;
  }
  throw Error("no row " + group);
}

TEST_F(AblationStudyTest, GroupsShareOneRecordingAndAllEqualsThePlainStudy) {
  const std::string path = write_scenario("study: {ablation: [turn_on, arw, gnss]}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  int calls = 0;
  const StudyHooks hooks = counting_recorder(calls);
  const std::atomic<bool> stop{false};
  const StudyOptions o = options(path, "ablation");
  const StudyOutcome r = run_study(s, o, hooks, stop);
  ASSERT_FALSE(r.interrupted);
  EXPECT_EQ(calls, 1);  // one traffic seed, recorded once for all eight groups
  EXPECT_EQ(r.units_stored, 8u * 3u);
  EXPECT_TRUE(fs::is_regular_file(fs::path(o.out) / "summary.json"));
  EXPECT_FALSE(fs::exists(fs::path(o.out) / "report.html"));  // outputs.report is off
  EXPECT_FALSE(fs::exists(fs::path(o.out) / "traffic"));
  EXPECT_FALSE(fs::exists(partial_folder(o.out)));
  for (const char* g : {"all", "none", "only-arw", "without-gnss"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::path(o.out) / "groups" / g / "results.sqlite")) << g;
  }

  // The plain study of the same scenario: the "all" group, outage for outage.
  scenarios::Scenario plain = s;
  plain.study.ablation.clear();
  const StudyOutcome p = run_study(plain, options(path, "plain"), hooks, stop);
  EXPECT_EQ(read_file((fs::path(o.out) / "groups" / "all" / "outages.csv").string()),
            read_file((fs::path(p.final_path) / "outages.csv").string()));

  // The table's paired effect of turn_on on the KF against the groups' own outages.
  const nlohmann::json& slice = r.summary["ablation"][0];
  EXPECT_EQ(slice["scheme"], "lc2d");
  ASSERT_EQ(slice["rows"].size(), 8u);
  const auto kf_of = [&](const std::string& group) {
    const results::StoredResults g =
        results::read_results_sqlite((fs::path(o.out) / "groups" / group / "results.sqlite").string());
    std::vector<double> v;
    for (const results::OutageResult& x : g.results.outages) v.push_back(x.metrics("kf")->rms_2d_m);
    return v;
  };
  const std::vector<double> only = kf_of("only-turn_on");
  const std::vector<double> none = kf_of("none");
  ASSERT_EQ(only.size(), 3u);
  ASSERT_EQ(none.size(), 3u);
  double mean = 0.0;
  for (std::size_t k = 0; k < only.size(); ++k) mean += (only[k] - none[k]) / 3.0;
  const nlohmann::json& row = row_of(slice, "only-turn_on");
  EXPECT_EQ(row["kf_effect_reference"], "none");
  EXPECT_NEAR(row["kf_effect_m"]["mean"].get<double>(), mean, 1e-9 * (1.0 + std::abs(mean)));
  EXPECT_EQ(row["kf_effect_m"]["n"], 3);
  EXPECT_FALSE(row_of(slice, "all").contains("kf_effect_m"));
  EXPECT_EQ(row_of(slice, "without-arw")["kf_effect_reference"], "all");
  // A group's mean is its own outages'.
  double all_m = 0.0;
  for (const double v : kf_of("all")) all_m += v / 3.0;
  EXPECT_NEAR(row_of(slice, "all")["rms_2d_m"]["kf"]["mean"].get<double>(), all_m, 1e-12 * all_m);
}

TEST_F(AblationStudyTest, AnInterruptedAblationResumesToTheSameTable) {
  const std::string path = write_scenario("study: {ablation: [turn_on, bias_instability]}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  int calls = 0;
  StudyHooks hooks = counting_recorder(calls);
  const std::atomic<bool> no_stop{false};
  const StudyOutcome whole = run_study(s, options(path, "whole"), hooks, no_stop);
  ASSERT_FALSE(whole.interrupted);

  // Stop inside the second group (the progress of a group spans progress_span_s(s) / groups).
  std::atomic<bool> stop{false};
  const double group_span = progress_span_s(s) / 4.0;
  StudyHooks stopping = hooks;
  stopping.progress = [&](double position_s, std::size_t) {
    if (position_s > group_span * 1.6) stop.store(true);
  };
  const StudyOptions o = options(path, "resumed");
  const StudyOutcome first = run_study(s, o, stopping, stop);
  ASSERT_TRUE(first.interrupted);
  EXPECT_TRUE(fs::is_regular_file(fs::path(partial_folder(o.out)) / "groups" / "all" / "results.sqlite"));
  EXPECT_FALSE(fs::exists(o.out));
  const StudyOutcome second = run_study(s, o, hooks, no_stop);
  ASSERT_FALSE(second.interrupted);
  EXPECT_EQ(second.summary["ablation"], whole.summary["ablation"]);
  EXPECT_EQ(second.units_stored, 4u * 3u);
  EXPECT_EQ(calls, 2);  // once per ablation: the resumed one found its recording
}

// A traffic seed whose recording fails for a reason that may pass stops the ablation with
// Error; its work stays, and the same call resumes every group to the uninterrupted result.
TEST_F(AblationStudyTest, ARetryableTrafficFailureKeepsTheWorkAndResumes) {
  const std::string path =
      write_scenario("study: {ablation: [turn_on, arw]}\n", "monte_carlo: {runs: 2, traffic_seeds: 2}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  int calls = 0;
  StudyHooks hooks = counting_recorder(calls);
  const auto record = hooks.record_traffic;
  bool fail = true;
  hooks.record_traffic = [&](const RecordingRequest& q, const std::atomic<bool>& stop,
                             const std::function<void(double)>& on_time) {
    if (fail && q.traffic_seed == s.traffic.seed + 1) {
      RecordingOutcome killed;
      killed.retryable = true;
      killed.reason = "the SUMO worker was killed by signal 9 (Killed)";
      return killed;
    }
    return record(q, stop, on_time);
  };
  const std::atomic<bool> stop{false};
  const StudyOptions o = options(path, "failed");
  EXPECT_THROW(run_study(s, o, hooks, stop), Error);
  EXPECT_TRUE(fs::is_directory(partial_folder(o.out)));
  EXPECT_FALSE(fs::exists(o.out));
  fail = false;
  const StudyOutcome r = run_study(s, o, hooks, stop);
  ASSERT_FALSE(r.interrupted);
  EXPECT_EQ(r.units_stored, 4u * 2u);
  for (const char* g : {"all", "none", "only-turn_on", "only-arw"}) {
    const results::StoredResults stored =
        results::read_results_sqlite((fs::path(o.out) / "groups" / g / "results.sqlite").string());
    EXPECT_EQ(stored.results.failed_units.size(), 0u) << g;
    EXPECT_EQ(stored.results.vehicles.size(), 2u) << g;
  }
}

TEST_F(AblationStudyTest, RefusesShardsAndASourceTheScenarioSwitchedOff) {
  const std::string path = write_scenario("study: {ablation: [turn_on, gnss]}\ngnss: {errors: false}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const std::atomic<bool> stop{false};
  StudyOptions o = options(path, "off");
  try {
    run_study(s, o, {}, stop);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'gnss', which the scenario switches off"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(partial_folder(o.out)));
  scenarios::Scenario on = s;
  on.gnss.receiver.errors_enabled = true;
  o.shard_count = 2;
  EXPECT_THROW(run_study(on, o, {}, stop), ConfigError);
}

}  // namespace
}  // namespace sumonav::study
