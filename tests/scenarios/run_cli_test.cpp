// `sumonav run` end to end on the test grid: SUMO -> truth -> sensors -> LC and TC, KF and
// KF-PCI -> per-outage scores, with the run folder's files checked; a zero-noise variant
// near zero error; determinism over seeds and threads; a run equals `sensors` + `replay` of
// its own logs; bad scenarios leave no folder behind.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

const std::string kGrid = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";

// Every IMU and odometer error off (the odometer keeps a fine encoder's quantisation).
constexpr const char* kPerfectSensors = R"(sensors:
  imu:
    preset: adi-mems
    gyro: {turn_on_bias_deg_h: 0, bias_instability_deg_h: 0, bias_gm_sigma_deg_h: 0, arw_deg_rt_h: 0,
           rrw_deg_h_rt_h: 0, scale_factor_ppm: 0, nonlinearity_ppm_fs: 0, asymmetry_ppm: 0,
           misalignment_mrad: 0, bias_temp_coeff_deg_h_k: 0, scale_factor_temp_coeff_ppm_k: 0,
           quantisation_deg_h: 0, g_sensitivity_deg_h_g: 0}
    accel: {turn_on_bias_mg: 0, bias_instability_mg: 0, bias_gm_sigma_mg: 0, vrw_mps_rt_h: 0,
            rrw_mg_rt_h: 0, scale_factor_ppm: 0, nonlinearity_ppm_fs: 0, asymmetry_ppm: 0,
            misalignment_mrad: 0, bias_temp_coeff_mg_k: 0, scale_factor_temp_coeff_ppm_k: 0,
            quantisation_mg: 0}
  odometer: {ticks_per_rev: 100000, scale_factor_ppm: 0, scale_factor_drift_ppm: 0, noise_mps: 0, slip_max: 0}
gnss:
  errors: false
)";

std::string scenario(const std::string& name, const std::string& extra, const std::string& schemes = "[lc2d, tc3d]") {
  return "name: " + name +
         "\nseed: 7\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 420\n"
         "traffic:\n  sumocfg: " +
         kGrid +
         "\n  equipped: {vehicles: [probe, probe2]}\n"
         "outages:\n  - {start_s: 150, duration_s: 30, visible: [3, 0]}\n  - {start_s: 300, duration_s: 40, visible: "
         "[3, 0]}\n"
         "nav:\n  schemes: " +
         schemes + "\n  methods: [kf, kf-pci]\n" + extra;
}

class RunCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::path(::testing::TempDir()) / ("sumonav_run_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    write_file_atomically(path("grid.yaml"), scenario("grid-run", ""));
    const test::CommandResult r = test::sumonav("run " + path("grid.yaml") + " --quiet --out " + path("run"));
    ASSERT_EQ(r.code, 0) << r.output;
    summary_ = nlohmann::json::parse(read_file(path("run/summary.json")));
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static std::string path(const std::string& name) { return (root_ / name).string(); }
  static fs::path root_;
  static nlohmann::json summary_;
};
fs::path RunCli::root_;
nlohmann::json RunCli::summary_;

TEST_F(RunCli, WritesEveryOutputFile) {
  for (const char* f :
       {"summary.json", "outages.csv", "results.sqlite", "tracks.geojson", "report.html", "scenario.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(path("run/") + f)) << f;
  }
  // No staging folder is left beside the run.
  for (const auto& e : fs::directory_iterator(root_)) {
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  }
}

TEST_F(RunCli, SummaryScoresEveryOutageOfEverySchemeWithSaneValues) {
  EXPECT_EQ(summary_["scenario"], "grid-run");
  EXPECT_EQ(summary_["seed"], 7);
  for (const char* scheme : {"lc2d", "tc3d"}) {
    const nlohmann::json& s = summary_["schemes"][scheme];
    // Two vehicles x two outages x two satellite counts.
    ASSERT_EQ(s["outages"].size(), 8u) << scheme;
    for (const nlohmann::json& o : s["outages"]) {
      EXPECT_TRUE(o["id"] == 1 || o["id"] == 2);
      EXPECT_TRUE(o["vehicle"] == "probe" || o["vehicle"] == "probe2");
      EXPECT_TRUE(o["visible_sats"] == 3 || o["visible_sats"] == 0);
      EXPECT_DOUBLE_EQ(o["duration_s"].get<double>(), o["id"] == 1 ? 30.0 : 40.0);
      for (const char* m : {"kf", "kf-pci"}) {
        if (o["vehicle"] == "probe2") {
          // probe2 arrives at 142 s, before either outage: nothing to score, null not 0.
          EXPECT_TRUE(o[m]["rms_2d_m"].is_null()) << o.dump();
          EXPECT_EQ(o[m]["samples"], 0);
          continue;
        }
        const double rms = o[m]["rms_2d_m"].get<double>();
        EXPECT_GT(rms, 0.0) << scheme << " " << m;
        EXPECT_LT(rms, 60.0) << scheme << " " << m;
        EXPECT_LE(rms, o[m]["max_2d_m"].get<double>() + 1e-12);
        EXPECT_GE(o[m]["samples"].get<int>(), 290);  // 10 Hz over >= 30 s
      }
    }
    EXPECT_TRUE(std::isfinite(s["improvement_pct"]["kf-pci"].get<double>()));
    ASSERT_EQ(s["by_visible_sats"].size(), 2u);
    EXPECT_EQ(s["by_visible_sats"][0]["visible_sats"], 3);
    EXPECT_EQ(s["by_visible_sats"][1]["visible_sats"], 0);
  }
  // Zero satellites: the tightly coupled KF-PCI has nothing to correct and equals the KF.
  for (const nlohmann::json& o : summary_["schemes"]["tc3d"]["outages"]) {
    if (o["visible_sats"] == 0 && o["vehicle"] == "probe") {
      EXPECT_DOUBLE_EQ(o["kf"]["rms_2d_m"].get<double>(), o["kf-pci"]["rms_2d_m"].get<double>());
    }
  }
  // Three satellites are no burden to the tightly coupled filter: over 30-40 s on this grid
  // its dead reckoning is already good (about 0.9 m either way over 10 runs), so they do not
  // beat it, but they must not cost more than a quarter on top.
  const nlohmann::json& g = summary_["schemes"]["tc3d"]["by_visible_sats"];
  EXPECT_LT(g[0]["average"]["kf"].get<double>(), 1.25 * g[1]["average"]["kf"].get<double>());
}

TEST_F(RunCli, ReportHoldsEveryFigureAndRendersInChromium) {
  const std::string html = read_file(path("run/report.html"));
  for (const char* id : {"fig-map-lc2d", "fig-error-lc2d", "fig-bars-lc2d", "fig-sats-lc2d", "fig-map-tc3d",
                         "fig-error-tc3d", "fig-bars-tc3d", "fig-sats-tc3d", "fig-sky"}) {
    EXPECT_NE(html.find(std::string("figure id=\"") + id + "\""), std::string::npos) << id;
  }
  // Self-contained: nothing is fetched (the SVG namespace URI is a name, not a fetch).
  for (const char* fetch : {"src=\"http", "href=\"http", "url(http", "@import"}) {
    EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
  }
  if (test::shell("command -v chromium").code != 0) {
    const char* need = std::getenv("SUMONAV_REQUIRE_BROWSER");
    if (need != nullptr && std::string(need) == "1") FAIL() << "SUMONAV_REQUIRE_BROWSER=1 but chromium is missing";
    GTEST_SKIP() << "sumonav-skip: chromium is not installed (scripts/bootstrap.sh installs it)";
  }
  // The page's own script sets the title to report-ok once every figure has content and a
  // size, and to report-error on an empty figure or any script error.
  const test::CommandResult r = test::shell(
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-background-networking --no-first-run "
      "--user-data-dir=" +
      path("chromium-profile") +
      " --window-size=1200,3000 --virtual-time-budget=10000 "
      "--dump-dom file://" +
      path("run/report.html"));
  EXPECT_NE(r.output.find("<title>report-ok</title>"), std::string::npos) << r.output.substr(0, 2000);
}

TEST_F(RunCli, OutagesCsvHasOneRowPerOutageAndMethod) {
  const CsvFile o = CsvFile::read(path("run/outages.csv"));
  EXPECT_EQ(o.rows(), 2u * 8u * 2u);
}

TEST_F(RunCli, ZeroNoiseSensorsGiveNearZeroError) {
  write_file_atomically(path("perfect.yaml"), scenario("grid-perfect", kPerfectSensors));
  const test::CommandResult r = test::sumonav("run " + path("perfect.yaml") + " --quiet --out " + path("perfect"));
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(read_file(path("perfect/summary.json")));
  for (const char* scheme : {"lc2d", "tc3d"}) {
    for (const nlohmann::json& o : s["schemes"][scheme]["outages"]) {
      if (o["vehicle"] == "probe2") continue;
      // What remains is the filters' own modelling: the held 10 Hz odometer speed lags the
      // stop-and-go grid drive (LC, ~1 m over 40 s; docs/lc2d.md), the TC clock and geometry
      // (with an error-free IMU the tuning derived from it leaves almost no process noise, and
      // the TC filter follows the kept satellites' pseudoranges: ~1 m in the partial outages).
      const double bound_m = 1.5;
      for (const char* m : {"kf", "kf-pci"}) {
        EXPECT_LT(o[m]["rms_2d_m"].get<double>(), bound_m) << scheme << " " << m << " " << o.dump();
      }
    }
  }
}

// The error-source ablation through the CLI: its table on stdout, the groups' run folders, the
// ablation's own summary; sharding it is bad input.
TEST_F(RunCli, AnAblationPrintsItsTableAndWritesEveryGroup) {
  write_file_atomically(
      path("ablation.yaml"),
      scenario("grid-ablation", "outputs: {tracks: false}\nstudy: {ablation: [turn_on, arw]}\n", "[lc2d]"));
  const test::CommandResult r = test::sumonav("run " + path("ablation.yaml") + " --quiet --out " + path("ablation"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("lc2d, every outage: mean RMS 2D error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("only-turn_on"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("4 groups"), std::string::npos) << r.output;
  for (const char* g : {"all", "none", "only-turn_on", "only-arw"}) {
    EXPECT_TRUE(fs::is_regular_file(path("ablation/groups/") + g + "/report.html")) << g;
  }
  EXPECT_TRUE(fs::is_regular_file(path("ablation/report.html")));
  const nlohmann::json s = nlohmann::json::parse(read_file(path("ablation/summary.json")));
  EXPECT_EQ(s["study"], "ablation");
  EXPECT_EQ(s["ablation"][0]["rows"].size(), 4u);
  const test::CommandResult sharded =
      test::sumonav("run " + path("ablation.yaml") + " --quiet --shard 0/2 --out " + path("ablation-shard"));
  EXPECT_EQ(sharded.code, 2) << sharded.output;
  EXPECT_NE(sharded.output.find("study.ablation"), std::string::npos) << sharded.output;
  EXPECT_FALSE(fs::exists(path("ablation-shard")));
  EXPECT_FALSE(fs::exists(path("ablation-shard.partial")));
}

TEST_F(RunCli, SameSeedSameFilesWhateverTheThreadsAndAnotherSeedOtherNumbers) {
  const test::CommandResult two =
      test::sumonav("run " + path("grid.yaml") + " --quiet --threads 2 --out " + path("two"));
  ASSERT_EQ(two.code, 0) << two.output;
  for (const char* f : {"summary.json", "outages.csv", "tracks.geojson", "report.html"}) {
    EXPECT_EQ(read_file(path("run/") + f), read_file(path("two/") + f)) << f;
  }
  const test::CommandResult other =
      test::sumonav("run " + path("grid.yaml") + " --quiet --seed 8 --out " + path("seed8"));
  ASSERT_EQ(other.code, 0) << other.output;
  EXPECT_NE(read_file(path("run/outages.csv")), read_file(path("seed8/outages.csv")));
}

// The run streams the sensors into the filters; `sensors` + `replay` goes through files (with
// the log's own satellite states; --nav would recompute them from the RINEX file). Both feed
// the same navigation session, so the scores agree (the truth is interpolated from its CSV).
TEST_F(RunCli, RunEqualsSensorsThenReplayOfItsLogs) {
  write_file_atomically(path("one.yaml"),
                        "name: grid-one\nseed: 7\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 420\n"
                        "traffic:\n  sumocfg: " +
                            kGrid +
                            "\n  equipped: {vehicles: [probe]}\n"
                            "outages:\n  - {start_s: 150, duration_s: 30, visible: 2}\n"
                            "nav:\n  schemes: [lc2d, tc3d]\n  methods: [kf, kf-pci]\n");
  ASSERT_EQ(test::sumonav("run " + path("one.yaml") + " --quiet --out " + path("one")).code, 0);
  write_file_atomically(path("logs.yaml"),
                        "name: grid-one\nseed: 7\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 420\n"
                        "traffic:\n  sumocfg: " +
                            kGrid + "\n  equipped: {vehicles: [probe]}\n");
  const test::CommandResult s = test::sumonav("sensors " + path("logs.yaml") + " --with-truth --out " + path("logs"));
  ASSERT_EQ(s.code, 0) << s.output;
  const std::string logs = path("logs/");
  const std::string common = "replay --imu " + logs + "imu_probe.csv --odo " + logs + "odo_probe.csv --truth " + logs +
                             "truth_probe.csv --outage 150:30:2 --gnss-obs " + logs + "gnss_obs_probe.csv";
  const nlohmann::json run = nlohmann::json::parse(read_file(path("one/summary.json")));
  for (const char* scheme : {"lc2d", "tc3d"}) {
    const test::CommandResult r =
        test::sumonav(common + " --scheme " + scheme + " --out " + path(std::string("replay-") + scheme));
    ASSERT_EQ(r.code, 0) << r.output;
    const nlohmann::json rep =
        nlohmann::json::parse(read_file(path(std::string("replay-") + scheme + "/summary.json")));
    ASSERT_EQ(rep["schemes"][scheme]["outages"].size(), 1u);
    const nlohmann::json& a = run["schemes"][scheme]["outages"][0];
    const nlohmann::json& b = rep["schemes"][scheme]["outages"][0];
    for (const char* m : {"kf", "kf-pci"}) {
      for (const char* k : {"rms_2d_m", "max_2d_m", "end_2d_m"}) {
        EXPECT_NEAR(a[m][k].get<double>(), b[m][k].get<double>(), 1e-6) << scheme << " " << m << " " << k;
      }
      EXPECT_EQ(a[m]["samples"], b[m]["samples"]);
    }
  }
}

// Navigation files requested while a vehicle's drive is too short for its auto outages: that
// vehicle is skipped (reported), the run goes on, and it may write into an existing empty
// folder. (The bugs: the nav-file set-up placed the outages outside the pipeline's skip and
// failed the run; --out refused an empty folder.)
TEST_F(RunCli, NavFilesWithAVehicleTooShortForItsOutagesAndAnEmptyOutFolder) {
  write_file_atomically(
      path("navcsv.yaml"),
      "name: grid-navcsv\nseed: 7\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 420\n"
      "traffic:\n  sumocfg: " +
          kGrid +
          "\n  equipped: {vehicles: [probe, probe2]}\n"
          "outages:\n  - auto: {count: 2, duration_s: 30, min_gap_s: 30, earliest_s: 100, visible: [3, 0]}\n"
          "nav:\n  schemes: [lc2d]\n  methods: [kf]\noutputs: {nav_csv: true}\n");
  fs::create_directories(path("empty"));
  const test::CommandResult r = test::sumonav("run " + path("navcsv.yaml") + " --quiet --out " + path("empty"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("not scored: vehicle 'probe2'"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_regular_file(path("empty/nav_probe_lc2d_kf_variant0.csv")));
  EXPECT_TRUE(fs::is_regular_file(path("empty/nav_probe_lc2d_kf_variant1.csv")));
  EXPECT_FALSE(fs::exists(path("empty/nav_probe2_lc2d_kf_variant0.csv")));
}

// IMU samples that do not fall on the GNSS epochs' whole seconds (here 7 ms after them): every
// epoch is fused at the next IMU sample. (The bug: an epoch more than half an IMU step before
// the next sample was taken for one inside an IMU gap and dropped, so no filter ever started.)
TEST_F(RunCli, ReplayFusesEveryEpochWhenTheImuClockIsOffset) {
  write_file_atomically(path("offset.yaml"),
                        "name: grid-offset\nseed: 7\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 300\n"
                        "traffic:\n  sumocfg: " +
                            kGrid + "\n  equipped: {vehicles: [probe]}\n");
  ASSERT_EQ(test::sumonav("sensors " + path("offset.yaml") + " --with-truth --out " + path("offset")).code, 0);
  const std::vector<std::string> lines = [&] {
    std::vector<std::string> v;
    std::string text = read_file(path("offset/imu_probe.csv"));
    for (std::size_t at = 0; at < text.size();) {
      const std::size_t end = text.find('\n', at);
      v.push_back(text.substr(at, end - at));
      at = end + 1;
    }
    return v;
  }();
  std::string shifted = lines.front() + "\n";
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t comma = lines[i].find(',');
    shifted += format_number(std::stod(lines[i].substr(0, comma)) + 0.007) + lines[i].substr(comma) + "\n";
  }
  write_file_atomically(path("offset/imu_shifted.csv"), shifted);
  const std::string logs = path("offset/");
  const test::CommandResult r =
      test::sumonav("replay --imu " + logs + "imu_shifted.csv --odo " + logs + "odo_probe.csv --truth " + logs +
                    "truth_probe.csv --gnss-fix " + logs +
                    "gnss_fix_probe.csv --scheme lc2d --method kf --outage 150:30:0 --out " + path("offset-replay"));
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(read_file(path("offset-replay/summary.json")));
  EXPECT_EQ(s["gnss_epochs_skipped_in_imu_gaps"], 0);
  EXPECT_LT(s["schemes"]["lc2d"]["outages"][0]["kf"]["rms_2d_m"].get<double>(), 60.0);
}

TEST_F(RunCli, BadScenarioExitsTwoAndLeavesNoFolder) {
  write_file_atomically(path("bad.yaml"), scenario("grid-bad", "", "[lc2d, tc4d]"));
  const test::CommandResult r = test::sumonav("run " + path("bad.yaml") + " --quiet --out " + path("bad"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("tc4d"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("bad")));
  const test::CommandResult taken = test::sumonav("run " + path("grid.yaml") + " --quiet --out " + path("run"));
  EXPECT_EQ(taken.code, 2) << taken.output;  // an existing, non-empty run folder is never overwritten
}

}  // namespace
}  // namespace sumonav
