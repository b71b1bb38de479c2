// Streaming drives (truth.streaming) in the study: the same files for any thread count, with
// the recording replayed or followed as it is made, and after an interruption and its resume;
// the whole-track study's results within the streaming truth's error; what a streaming drive
// refuses.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "error_message.hpp"
#include "grid_study.hpp"
#include "recording_hooks.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sim/streaming_drive.hpp"
#include "sumonav/study/scenario_world.hpp"
#include "sumonav/study/study.hpp"
#include "sumonav/study/study_pipeline.hpp"
#include "sumonav/study/traffic_input.hpp"
#include "sumonav/study/work_units.hpp"
#include "streaming_units.hpp"

namespace sumonav::study {
namespace {

namespace fs = std::filesystem;

class StreamingStudy : public test::ScratchFolderTest {
 protected:
  // The probe and 6 vehicles of the background flows, one outage, LC and TC with KF and KF-PCI.
  std::string write_fleet(const std::string& name, bool streaming, const std::string& extra = "",
                          const std::string& outages = "  - {start_s: 100, duration_s: 30, visible: 0}\n") const {
    return write(name + ".yaml",
                 "name: fleet\nseed: 7\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 200\n"
                 "traffic:\n  sumocfg: " +
                     test::kGrid + "\n  equipped: {vehicles: [probe], random: 6}\n" +
                     (streaming ? "truth: {streaming: true}\n" : "") + "outages:\n" + outages +
                     "nav:\n  schemes: [lc2d, tc3d]\n  methods: [kf, kf-pci]\n"
                     "outputs: {report: false, tracks: false}\n" +
                     extra);
  }

  StudyOptions options(const std::string& scenario, const std::string& out_name, int threads = 1) const {
    StudyOptions o;
    o.input = scenario;
    o.out = (dir_ / out_name).string();
    o.threads = threads;
    return o;
  }

  static void expect_same_files(const std::string& a, const std::string& b) {
    for (const char* f : {"summary.json", "outages.csv", "results.sqlite"}) {
      EXPECT_EQ(read_file((fs::path(a) / f).string()), read_file((fs::path(b) / f).string())) << f << " " << b;
    }
  }
};

TEST_F(StreamingStudy, SameFilesForAnyThreadCountReplayedOrFollowed) {
  const std::string path = write_fleet("fleet", true, "monte_carlo: {runs: 2}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const std::atomic<bool> never{false};
  const StudyOutcome one = run_study(s, options(path, "t1"), {}, never);
  ASSERT_FALSE(one.interrupted);
  ASSERT_GE(one.units_stored, 10u);
  for (const int threads : {2, 3}) {
    const StudyOutcome replayed =
        run_study(s, options(path, "replayed-" + std::to_string(threads), threads), {}, never);
    expect_same_files(one.final_path, replayed.final_path);
    StudyHooks hooks;
    hooks.record_traffic = [](const RecordingRequest& q, const std::atomic<bool>&, const std::function<void(double)>&) {
      return test::record_and_pass_on(q, {});
    };
    const StudyOutcome followed =
        run_study(s, options(path, "followed-" + std::to_string(threads), threads), hooks, never);
    EXPECT_EQ(followed.units_stored, one.units_stored);
    expect_same_files(one.final_path, followed.final_path);
  }
}

TEST_F(StreamingStudy, AnInterruptedStudyResumesToTheSameFiles) {
  const std::string path = write_fleet("fleet", true, "monte_carlo: {runs: 2, traffic_seeds: 2}\n");
  const scenarios::Scenario s = scenarios::load_scenario(path);
  const std::atomic<bool> never{false};
  const StudyOutcome whole = run_study(s, options(path, "whole"), {}, never);
  // Stopped during the second traffic, once units of the first are stored.
  const StudyOptions o = options(path, "resumed", 2);
  std::atomic<bool> stop{false};
  const StudyOutcome first = run_study(s, o, test::stop_in_second_traffic(s, stop), stop);
  ASSERT_TRUE(first.interrupted);
  ASSERT_GE(first.units_stored, 1u);
  ASSERT_LT(first.units_stored, whole.units_stored);
  const StudyOutcome second = run_study(s, o, {}, never);
  EXPECT_FALSE(second.interrupted);
  EXPECT_EQ(second.units_resumed, first.units_stored);
  EXPECT_EQ(second.units_stored, whole.units_stored);
  expect_same_files(whole.final_path, o.out);
}

std::map<std::string, nlohmann::json> by_vehicle(const nlohmann::json& summary) {
  std::map<std::string, nlohmann::json> out;
  for (const nlohmann::json& v : summary["vehicles"]) out[v["vehicle"].get<std::string>()] = v;
  return out;
}

// outages.csv rows keyed by (scheme, vehicle, outage, method) -> rms_2d_m ("" when none).
std::map<std::string, std::string> outage_rms(const std::string& csv) {
  std::map<std::string, std::string> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    std::string f;
    while (std::getline(h, f, ',')) header.push_back(f);
  }
  std::size_t rms = 0;
  while (rms < header.size() && header[rms] != "rms_2d_m") ++rms;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream r(line);
    std::string x;
    while (std::getline(r, x, ',')) f.push_back(x);
    f.resize(header.size());
    out[f[1] + "/" + f[2] + "/" + f[3] + "/" + f[8]] = f[rms];
  }
  return out;
}

// The study of `outages` run with whole-track drives and with streaming drives at `lookahead`
// ("" for the default): every drive has the same span, epochs, fixes and navigation start;
// returns the largest difference of the drives' distances and of the outage errors (rms_2d_m)
// relative to the whole-track one, and the number of outage errors compared.
struct Agreement {
  double distance_m = 0.0;
  double rms_abs_m = 0.0;
  double rms_rel = 0.0;
  std::size_t scored = 0;
};

class StreamingAgreement : public StreamingStudy {
 protected:
  Agreement compare(const std::string& lookahead) const {
    const std::atomic<bool> never{false};
    for (const char* out : {"whole", "streaming"}) fs::remove_all(dir_ / out);
    const std::string outages =
        "  - {start_s: 30, duration_s: 20, visible: 0}\n  - {start_s: 75, duration_s: 20, visible: 0}\n"
        "  - {start_s: 120, duration_s: 20, visible: 0}\n  - {start_s: 165, duration_s: 20, visible: 0}\n";
    std::string streaming_yaml = write_fleet("streaming", true, "", outages);
    if (!lookahead.empty()) {
      std::string text = read_file(streaming_yaml);
      const std::string from = "truth: {streaming: true}";
      text.replace(text.find(from), from.size(), "truth: {streaming: true, lookahead_m: " + lookahead + "}");
      streaming_yaml = write("streaming.yaml", text);
    }
    const std::string whole_yaml = write_fleet("whole", false, "", outages);
    const StudyOutcome a = run_study(scenarios::load_scenario(whole_yaml), options(whole_yaml, "whole"), {}, never);
    const StudyOutcome b =
        run_study(scenarios::load_scenario(streaming_yaml), options(streaming_yaml, "streaming"), {}, never);
    const auto va = by_vehicle(nlohmann::json::parse(read_file((fs::path(a.final_path) / "summary.json").string())));
    const auto vb = by_vehicle(nlohmann::json::parse(read_file((fs::path(b.final_path) / "summary.json").string())));
    Agreement g;
    EXPECT_EQ(va.size(), vb.size());
    EXPECT_GE(va.size(), 5u);
    for (const auto& [id, x] : va) {
      const nlohmann::json& y = vb.at(id);
      for (const char* f : {"start_s", "end_s", "gnss_epochs", "fixes", "skipped_reason"}) {
        EXPECT_EQ(x[f], y[f]) << id << " " << f;
      }
      if (x.contains("nav_start_s")) {
        EXPECT_EQ(x["nav_start_s"], y["nav_start_s"]) << id;
      }
      g.distance_m = std::max(g.distance_m, std::abs(x["distance_m"].get<double>() - y["distance_m"].get<double>()));
    }
    const auto ra = outage_rms(read_file((fs::path(a.final_path) / "outages.csv").string()));
    const auto rb = outage_rms(read_file((fs::path(b.final_path) / "outages.csv").string()));
    EXPECT_EQ(ra.size(), rb.size());
    for (const auto& [key, x] : ra) {
      const std::string& y = rb.at(key);
      EXPECT_EQ(x.empty(), y.empty()) << key;
      if (x.empty() || y.empty()) continue;
      ++g.scored;
      const double d = std::abs(std::stod(x) - std::stod(y));
      g.rms_abs_m = std::max(g.rms_abs_m, d);
      g.rms_rel = std::max(g.rms_rel, d / std::stod(x));
    }
    std::cout << std::defaultfloat << std::setprecision(3) << "look-ahead "
              << (lookahead.empty() ? "default" : lookahead) << " m: " << g.scored
              << " outage errors, largest difference " << g.rms_abs_m << " m (" << 100.0 * g.rms_rel
              << " %), distances " << g.distance_m << " m\n";
    return g;
  }
};

// With a look-ahead long enough for the streaming fit to equal the whole-track fit (200 m:
// 1e-9 m on these drives), the streaming drives give the whole-track results: the same
// sensors, streams, order and filters.
TEST_F(StreamingAgreement, ALongLookAheadGivesTheWholeTrackResults) {
  const Agreement g = compare("200");
  EXPECT_GE(g.scored, 30u);
  EXPECT_LT(g.rms_abs_m, 1e-6);
  EXPECT_LT(g.distance_m, 1e-6);
}

// At the default look-ahead the outage errors are the whole-track ones within 0.2 % (the probe's
// turns are where the truths differ most; at StreamingTruth's 44 m they differ by up to 23 %).
TEST_F(StreamingAgreement, TheDefaultLookAheadGivesTheWholeTrackResultsWithinAFewMillimetres) {
  const Agreement g = compare("");
  EXPECT_GE(g.scored, 30u);
  EXPECT_LT(g.rms_abs_m, 0.003);
  EXPECT_LT(g.rms_rel, 0.002);
  EXPECT_LT(g.distance_m, 0.05);
  // SUMONAV_STREAMING_SWEEP=44,60,80,120,200 prints the same comparison at each look-ahead
  // (docs/truth.md, "Streaming drives").
  if (const char* sweep = std::getenv("SUMONAV_STREAMING_SWEEP")) {
    std::istringstream list(sweep);
    for (std::string l; std::getline(list, l, ',');) compare(l);
  }
}

// The drives' results do not depend on the batch size, so not on where the batches fall.
TEST_F(StreamingStudy, ResultsDoNotDependOnTheBatchSize) {
  const scenarios::Scenario s = scenarios::load_scenario(write_fleet("fleet", true));
  const ScenarioWorld world(s, {});
  const sim::SensorSuite suite = world.suite(s);
  const sim::PipelineConfig pipeline = pipeline_config(s);
  const TrafficInput in = traffic_input(s, {});
  std::vector<std::vector<std::string>> by_batch;
  for (const int batch : {1, 7, 50, 1000000}) {
    std::vector<std::string> got;
    StreamingUnits units(
        2, [](std::int64_t, const std::string&) { return std::vector<int>{0}; },
        [&](const std::string& id, int) {
          return std::make_unique<sim::StreamingDrive>(id, suite, pipeline, s.truth, s.truth_lookahead_m);
        },
        [&](const UnitKey& key, const std::string& id, sim::VehicleRun&& run, const std::string& failure) {
          std::ostringstream o;
          o << std::setprecision(17) << key.order << " " << id << " " << failure << " " << run.vehicle.gnss_epochs
            << " " << run.vehicle.fixes << " " << run.vehicle.distance_m;
          for (const results::OutageResult& x : run.outages) {
            for (const auto& m : x.methods) o << " " << m.rms_2d_m << " " << m.end_2d_m;
          }
          got.push_back(o.str());
        },
        batch);
    std::int64_t position = 0;
    run_traffic(
        in, {}, s.source,
        [&](sim::VehicleTrack&& t) {
          units.hand_over(t.start_index, {UnitKey{0, position++, 0, ""}});
        },
        [&](double) { units.after_step(); }, {},
        {[&](std::int64_t k, const std::string& id, const VehicleState& st) { units.state(k, id, st); },
         [&](std::int64_t k) { units.dropped(k); }});
    units.flush();
    by_batch.push_back(got);
  }
  ASSERT_GE(by_batch.front().size(), 5u);
  for (std::size_t b = 1; b < by_batch.size(); ++b) EXPECT_EQ(by_batch[b], by_batch.front()) << b;
}

// A drive that throws a DataError (here: an unequal step) ends as a failed unit at its hand-over,
// naming the vehicle; a dropped track (one state) delivers nothing; the others are unaffected.
TEST_F(StreamingStudy, AFailingDriveIsAFailedUnitAndADroppedTrackDeliversNothing) {
  const scenarios::Scenario s = scenarios::load_scenario(write_fleet("fleet", true));
  const ScenarioWorld world(s, {});
  const sim::SensorSuite suite = world.suite(s);
  const sim::PipelineConfig pipeline = pipeline_config(s);
  std::vector<std::string> delivered;
  StreamingUnits units(
      2,
      [](std::int64_t, const std::string&) {
        return std::vector<int>{0, 1};
      },
      [&](const std::string& id, int) {
        return std::make_unique<sim::StreamingDrive>(id, suite, pipeline, s.truth, s.truth_lookahead_m);
      },
      [&](const UnitKey& key, const std::string& id, sim::VehicleRun&& run, const std::string& failure) {
        delivered.push_back(std::to_string(key.run) + " " + id + " " + run.vehicle.vehicle + " | " + failure);
      },
      3);
  const auto state = [](const std::string& id, double t_s) {
    VehicleState v;
    v.vehicle_id = id;
    v.t_s = t_s;
    v.position = Geodetic{0.7720, -1.3349, 80.0};
    v.edge_id = "e";
    return v;
  };
  for (const double t : {0.1, 0.2, 0.35, 0.45}) units.state(0, "bad", state("bad", t));
  units.state(1, "once", state("once", 0.1));
  units.dropped(1);
  for (int k = 0; k < 5; ++k) units.after_step();
  units.hand_over(0, {UnitKey{1, 4, 0, ""}, UnitKey{0, 3, 0, ""}});
  units.flush();
  ASSERT_EQ(delivered.size(), 2u);
  for (const std::string& d : delivered) {
    EXPECT_NE(d.find(" bad  | "), std::string::npos) << d;
    EXPECT_NE(d.find("vehicle 'bad'"), std::string::npos) << d;
  }
  // In the order of the keys handed over.
  EXPECT_EQ(delivered[0].substr(0, 2), "1 ");
  EXPECT_EQ(delivered[1].substr(0, 2), "0 ");
}

// The runs a shard starts drives for when a track begins are the runs units_of hands it at the
// track's end, stored units left out, for any shard of any count.
TEST(StreamingUnitPlan, RunsToDriveAreTheRunsOfTheUnitsHandedOver) {
  std::map<int, std::set<std::string>> stems;
  const std::set<std::pair<int, std::string>> done = {{1, "a"}, {3, "a"}, {2, "b"}};
  std::size_t units = 0;
  for (int count = 1; count <= 3; ++count) {
    for (int index = 0; index < count; ++index) {
      UnitPlanner planner(5, ShardChoice{index, count}, false, stems);
      for (const std::vector<int>& group : {std::vector<int>{0, 2, 4}, std::vector<int>{1, 3}}) {
        for (std::int64_t start = 0; start < 10; ++start) {
          for (const char* vehicle : {"a", "b"}) {
            const std::vector<int> runs = planner.runs_to_drive(vehicle, start, group, done);
            std::vector<int> handed;
            for (const UnitKey& k : planner.units_of(vehicle, start, start, group, 7, done)) handed.push_back(k.run);
            EXPECT_EQ(runs, handed) << vehicle << " start " << start << " shard " << index << "/" << count;
            units += runs.size();
          }
        }
      }
    }
  }
  // Every (run, vehicle, start) not stored, once per shard count: 3 counts x (5 runs x 10
  // starts x 2 vehicles - the 3 stored pairs x 10 starts).
  EXPECT_EQ(units, 3u * (5u * 10u * 2u - 3u * 10u));
}

TEST_F(StreamingStudy, ADriveRefusesAutoOutagesAndAStartOffTheImuGrid) {
  const scenarios::Scenario s = scenarios::load_scenario(write_fleet("fleet", true));
  const ScenarioWorld world(s, {});
  const sim::SensorSuite suite = world.suite(s);
  sim::PipelineConfig with_auto = pipeline_config(s);
  with_auto.auto_outages.push_back(sim::AutoOutages{});
  EXPECT_THROW(sim::StreamingDrive("probe", suite, with_auto, s.truth), ConfigError);

  // The probe's states 5 ms later: the truth's 100 Hz samples miss every whole second.
  std::vector<VehicleState> states;
  run_traffic(traffic_input(s, {"probe"}), {}, s.source, [&](sim::VehicleTrack&& t) {
    if (t.vehicle_id == "probe") states = t.states;
  });
  ASSERT_GT(states.size(), 100u);
  const sim::PipelineConfig config = pipeline_config(s);
  sim::StreamingDrive drive("probe", suite, config, s.truth);
  const std::string what = sumonav::test::data_error([&] {
    for (VehicleState st : states) {
      st.t_s += 0.005;
      drive.push(st);
    }
  });
  EXPECT_NE(what.find("vehicle 'probe'"), std::string::npos) << what;
  EXPECT_NE(what.find("falls between the truth's samples"), std::string::npos) << what;
}

}  // namespace
}  // namespace sumonav::study
