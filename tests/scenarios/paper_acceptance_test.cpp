// The paper scenarios as small Monte Carlo studies (3 runs each: the reduced form of the
// 10-run figures docs/lc2d.md and docs/tc3d.md quote, scripts/lc2d_bias_study.sh): the LC KF
// with its bias model derived from the sensors stays within 15 m on average (83.6 m with the
// older decaying bias), LC KF-PCI is no worse than KF by more than 5 % (its output guard), and
// the TC KF-PCI with 3 satellites is no worse than KF by more than 5 % (its linear, memoryless
// default), and each KF-PCI stays below its ceiling (kf-oracle). Each study takes 10-20 s here.
// The error-source ablation of paper-lc2d with the older decaying bias model (10 runs, as the
// figures it reproduces; about 40 s) brings back what each source alone did to that filter, and
// KF-PCI's output guard holds in the groups where the unguarded KF-PCI lost 140-155 %.
// kfpci-warmup and kfpci-negative-control, 5 runs each (about 25 s), pose the KF-PCI targets'
// two questions.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "run_command.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

nlohmann::json study(const std::string& scenario, int runs = 3) {
  const fs::path out = fs::path(::testing::TempDir()) /
                       ("sumonav_paper_" + fs::path(scenario).filename().string() + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string file =
      fs::path(scenario).is_absolute() ? scenario : std::string(SUMONAV_SCENARIOS_DIR) + "/" + scenario + ".yaml";
  const test::CommandResult r =
      test::sumonav("run " + file + " --runs " + std::to_string(runs) + " --threads 2 --quiet --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  nlohmann::json s = nlohmann::json::parse(read_file((out / "summary.json").string()));
  fs::remove_all(out);
  return s;
}

TEST(PaperAcceptance, LcKfWithTheDerivedBiasModelAndGuardedKfPci) {
  const nlohmann::json mc = study("paper-lc2d")["schemes"]["lc2d"]["monte_carlo"];
  ASSERT_EQ(mc["kf"]["n"], 24);  // 3 runs x 8 outages
  EXPECT_LE(mc["kf"]["mean"].get<double>(), 15.0);
  EXPECT_GE(mc["improvement_pct"]["kf-pci"]["value"].get<double>(), -5.0);
  // The ceiling: the outage mechanization held at the true azimuth (65 % [57, 72] over 10 runs).
  EXPECT_GE(mc["improvement_pct"]["kf-oracle"]["value"].get<double>(), 40.0);
  EXPECT_GT(mc["improvement_pct"]["kf-oracle"]["value"].get<double>(),
            mc["improvement_pct"]["kf-pci"]["value"].get<double>());
}

TEST(PaperAcceptance, TcKfPciWithThreeSatellitesNoWorseThanKf) {
  const nlohmann::json tc = study("paper-tc3d")["schemes"]["tc3d"]["monte_carlo"];
  bool seen = false;
  for (const nlohmann::json& g : tc["by_visible_sats"]) {
    if (g["visible_sats"] != 3) continue;
    seen = true;
    EXPECT_GE(g["improvement_pct"]["kf-pci"]["value"].get<double>(), -5.0) << g.dump();
    // Below its ceiling: the kept pseudoranges corrected by their true errors (34 % over 10 runs).
    EXPECT_GE(g["improvement_pct"]["kf-oracle"]["value"].get<double>(), 10.0) << g.dump();
    EXPECT_GT(g["improvement_pct"]["kf-oracle"]["value"].get<double>(),
              g["improvement_pct"]["kf-pci"]["value"].get<double>())
        << g.dump();
  }
  EXPECT_TRUE(seen);
}

// The KF-PCI targets' two questions in their reduced form (5 runs each; the 20-run figures of
// docs/lc2d.md, "KF-PCI targets": 53.5 % [46.6, 59.4] and -0.2 % [-0.6, 0.2]): on the cold
// start the pseudo-outage KF-PCI is far better than the KF and below its ceiling; on the
// negative control it changes nothing.
TEST(PaperAcceptance, PseudoOutageKfPciLearnsTheWarmUpAndNothingElse) {
  const nlohmann::json summary = study("kfpci-warmup", 5);
  // The target is named wherever the results are (summary.json, the report's facts).
  EXPECT_NE(summary["pci_settings"].get<std::string>().find("lc2d: target pseudo_outage"), std::string::npos)
      << summary["pci_settings"];
  EXPECT_EQ(summary["error_sources"], "temperature");
  const nlohmann::json& warm = summary["schemes"]["lc2d"]["monte_carlo"];
  ASSERT_EQ(warm["kf"]["n"], 40);
  EXPECT_GE(warm["improvement_pct"]["kf-pci"]["value"].get<double>(), 40.0) << warm["improvement_pct"].dump();
  EXPECT_GT(warm["improvement_pct"]["kf-oracle"]["value"].get<double>(),
            warm["improvement_pct"]["kf-pci"]["value"].get<double>());
  const nlohmann::json control = study("kfpci-negative-control", 5)["schemes"]["lc2d"]["monte_carlo"];
  const nlohmann::json& gain = control["improvement_pct"]["kf-pci"];
  const double lo = gain["ci95"][0].get<double>();
  const double hi = gain["ci95"][1].get<double>();
  EXPECT_TRUE((lo <= 0.0 && hi >= 0.0) || (lo >= -5.0 && hi <= 5.0)) << gain.dump();
}

// paper-lc2d with the LC filter of before the sensor-derived tuning (the decaying bias and its
// tuning, as scripts/ablation_study.sh sets it) and every error source ablated.
std::string decaying_ablation_scenario() {
  const fs::path dir = fs::path(SUMONAV_SCENARIOS_DIR);
  std::string text = read_file((dir / "paper-lc2d.yaml").string());
  for (std::size_t at = text.find("../maps/"); at != std::string::npos; at = text.find("../maps/", at)) {
    const std::string maps = (dir.parent_path() / "maps").string() + "/";
    text.replace(at, 8, maps);
    at += maps.size();
  }
  const std::string rate = "  output_rate_hz: 10\n";
  const std::size_t at = text.find(rate);
  EXPECT_NE(at, std::string::npos);
  text.insert(at + rate.size(),
              "  lc2d:\n    gyro_bias_model: gauss_markov\n"
              "    gyro: {bias_gm_sigma_deg_h: 72.19, bias_gm_tau_s: 600, bias_initial_sigma_deg_h: 1794.5, "
              "arw_deg_rt_h: 1.9939}\n    odometer: {speed_noise_mps: 0.1}\n");
  text +=
      "\nstudy:\n  ablation: [turn_on, bias_instability, arw, vrw, temperature, g_sensitivity, scale_factor, "
      "misalignment, quantisation, odometer, gnss]\n";
  const std::string path =
      (fs::path(::testing::TempDir()) / ("sumonav_ablation_" + std::to_string(::getpid()) + ".yaml")).string();
  write_file_atomically(path, text);
  return path;
}

TEST(PaperAcceptance, AblationWithTheDecayingBiasReproducesEachSourceAlone) {
  const std::string scenario = decaying_ablation_scenario();
  const nlohmann::json s = study(scenario, 10);
  fs::remove(scenario);
  ASSERT_TRUE(s.contains("ablation")) << s.dump().substr(0, 400);
  const nlohmann::json& slice = s["ablation"][0];
  const auto row = [&](const std::string& group) {
    for (const nlohmann::json& r : slice["rows"]) {
      if (r["group"] == group) return r;
    }
    ADD_FAILURE() << "no group " << group;
    return nlohmann::json();
  };
  const auto kf = [&](const std::string& group) { return row(group)["rms_2d_m"]["kf"]["mean"].get<double>(); };
  // The means an earlier study measured with this filter, each source alone (10 runs).
  for (const auto& [group, mean_m] : std::vector<std::pair<std::string, double>>{{"only-turn_on", 75.6},
                                                                                 {"only-temperature", 13.9},
                                                                                 {"only-bias_instability", 7.2},
                                                                                 {"only-g_sensitivity", 6.0},
                                                                                 {"only-arw", 5.2}}) {
    EXPECT_NEAR(kf(group), mean_m, 0.25 * mean_m) << group;
    // Every source alone adds to the error-free vehicle's error.
    EXPECT_GT(kf(group), kf("none")) << group;
  }
  // The output guard: where the unguarded KF-PCI lost 140 % (turn-on) and 155 % (g-sensitivity).
  for (const char* group : {"only-turn_on", "only-g_sensitivity", "all"}) {
    EXPECT_GE(row(group)["improvement_pct"]["kf-pci"]["value"].get<double>(), -5.0) << group;
  }
}

}  // namespace
}  // namespace sumonav
