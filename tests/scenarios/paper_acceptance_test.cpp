// The paper scenarios as small Monte Carlo studies (3 runs each: the reduced form of the
// 10-run figures docs/lc2d.md and docs/tc3d.md quote, scripts/lc2d_bias_study.sh): the LC KF
// with its bias model derived from the sensors stays within 15 m on average (83.6 m with the
// older decaying bias), LC KF-PCI is no worse than KF by more than 5 % (its output guard), and
// the TC KF-PCI with 3 satellites is no worse than KF by more than 5 % (its linear, memoryless
// default), and each KF-PCI stays below its ceiling (kf-oracle). Each study takes 10-20 s here.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

nlohmann::json study(const std::string& scenario) {
  const fs::path out = fs::path(::testing::TempDir()) / ("sumonav_paper_" + scenario + std::to_string(::getpid()));
  fs::remove_all(out);
  const test::CommandResult r = test::sumonav("run " + std::string(SUMONAV_SCENARIOS_DIR) + "/" + scenario +
                                              ".yaml --runs 3 --threads 2 --quiet --out " + out.string());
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
    // Below its ceiling: the kept pseudoranges corrected by their true errors (25 % over 10 runs).
    EXPECT_GE(g["improvement_pct"]["kf-oracle"]["value"].get<double>(), 10.0) << g.dump();
    EXPECT_GT(g["improvement_pct"]["kf-oracle"]["value"].get<double>(),
              g["improvement_pct"]["kf-pci"]["value"].get<double>())
        << g.dump();
  }
  EXPECT_TRUE(seen);
}

}  // namespace
}  // namespace sumonav
