// The Kalman filters' update records counted per outage (results::UpdateCounts), and the
// KF-PCI methods' PCI diagnostics per outage, in a study of the test grid's probe: one outage
// at 100 s for 30 s, complete (0 satellites) and partial (2 kept), under both schemes. The
// counts are checked against the epochs that fell into each interval: one GNSS epoch per
// second, an LC epoch giving a position and a velocity update, a TC epoch a pseudorange and a
// rate update per satellite.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <nlohmann/json.hpp>

#include "grid_study.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/study/study.hpp"

namespace sumonav::study {
namespace {

using nlohmann::json;

class UpdateCountsTest : public test::ScratchFolderTest {
 protected:
  json run_summary() const {
    const std::string path =
        write("counts.yaml", test::grid_scenario("update-counts",
                                                 "nav:\n  schemes: [lc2d, tc3d]\n  methods: [kf, kf-pci]\n"
                                                 "outputs: {report: false, tracks: false}\n",
                                                 false) +
                                 "outages:\n  - {start_s: 100, duration_s: 30, visible: [0, 2]}\n");
    StudyOptions o;
    o.input = path;
    o.out = (dir_ / "out").string();
    const std::atomic<bool> stop{false};
    return run_study(scenarios::load_scenario(path), o, {}, stop).summary;
  }
};

int updates(const json& c) { return c.at("fused").get<int>() + c.at("rejected").get<int>(); }

TEST_F(UpdateCountsTest, EachOutageCountsTheUpdatesThatLedIntoItAndThoseInsideIt) {
  const json s = run_summary();
  const double nav_start_s = s.at("vehicles")[0].at("nav_start_s").get<double>();
  ASSERT_LT(nav_start_s, 80.0);
  // Epochs at whole seconds after the start epoch (not fused) and before the outage.
  const auto epochs_before = static_cast<int>(std::ceil(100.0 - nav_start_s - 1e-9)) - 1;

  const json& lc = s.at("schemes").at("lc2d").at("outages");
  ASSERT_EQ(lc.size(), 2u);
  // LC: 2 satellites give no fix either, so both variants ran the same filter.
  EXPECT_EQ(lc[0].at("kf").at("updates"), lc[1].at("kf").at("updates"));
  const json& lc_kf = lc[0].at("kf").at("updates");
  const json& before = lc_kf.at("before");
  EXPECT_LE(updates(before), 2 * epochs_before);
  EXPECT_GE(updates(before), 2 * epochs_before - 4) << before.dump();
  EXPECT_EQ(updates(lc_kf.at("during")), 0);
  EXPECT_EQ(lc_kf.at("during").at("nis_per_dof"), nullptr);
  // A NIS per dof for a filter whose model matches the simulated receiver to within a factor.
  const double nis = before.at("nis_per_dof").get<double>();
  EXPECT_GT(nis, 0.1);
  EXPECT_LT(nis, 10.0);
  // LC KF-PCI corrects the KF's output, not its filter: the same records.
  EXPECT_EQ(lc[0].at("kf-pci").at("updates"), lc_kf);

  const json& tc = s.at("schemes").at("tc3d").at("outages");
  ASSERT_EQ(tc.size(), 2u);  // 2 satellites kept, then 0 (descending)
  ASSERT_EQ(tc[0].at("visible_sats"), 2);
  ASSERT_EQ(tc[1].at("visible_sats"), 0);
  for (const char* m : {"kf", "kf-pci"}) {
    const json& partial = tc[0].at(m).at("updates");
    const json& complete = tc[1].at(m).at("updates");
    // The same filter up to the outage in both variants.
    EXPECT_EQ(partial.at("before"), complete.at("before")) << m;
    EXPECT_GT(updates(partial.at("before")), 8 * epochs_before) << m;  // at least 4 satellites
    EXPECT_EQ(updates(complete.at("during")), 0) << m;
    // Two satellites, a pseudorange and a rate each, in each of the 30 epochs.
    EXPECT_EQ(updates(partial.at("during")), 2 * 2 * 30) << m << partial.dump();
    EXPECT_TRUE(partial.at("during").at("nis_per_dof").is_number()) << m;
  }
  // Added up per scheme and method (over both LC variants).
  const json& lc_sum = s.at("schemes").at("lc2d").at("updates").at("kf").at("before");
  EXPECT_EQ(lc_sum.at("fused"), 2 * before.at("fused").get<int>());
  EXPECT_EQ(lc_sum.at("nis_per_dof"), before.at("nis_per_dof"));
  const json& tc_sum = s.at("schemes").at("tc3d").at("updates").at("kf").at("during");
  EXPECT_EQ(updates(tc_sum), 2 * 2 * 30);
}

// What the PCI did, per outage, reaches the summary for the PCI methods only.
TEST_F(UpdateCountsTest, PciDiagnosticsOfEachKfPciOutage) {
  const json s = run_summary();
  const json& lc = s.at("schemes").at("lc2d").at("outages")[0];
  EXPECT_FALSE(lc.at("kf").contains("pci"));
  const json& lp = lc.at("kf-pci").at("pci");
  EXPECT_EQ(lp.at("models_attempted"), 1);
  // The 1 Hz epochs since the start went into the window (fewer below 3 m/s).
  EXPECT_GT(lp.at("training_samples").get<int>(), 0);
  EXPECT_LE(lp.at("training_samples").get<int>(), 100);
  if (lp.at("models_fitted") == 1) {
    EXPECT_EQ(lp.at("corrections_applied").get<int>() + lp.at("corrections_guarded").get<int>(), 30);
  }
  const json& tc = s.at("schemes").at("tc3d").at("outages");
  const json& partial = tc[0].at("kf-pci").at("pci");
  EXPECT_EQ(partial.at("models_attempted"), 2);  // the two satellites kept
  EXPECT_LE(partial.at("corrections_applied").get<int>() + partial.at("corrections_guarded").get<int>(),
            2 * 30 * partial.at("models_fitted").get<int>());
  // No satellite kept: the TC PCI does not act.
  EXPECT_EQ(tc[1].at("kf-pci").at("pci").at("models_attempted"), 0);
  EXPECT_FALSE(tc[1].at("kf").contains("pci"));
}

}  // namespace
}  // namespace sumonav::study
