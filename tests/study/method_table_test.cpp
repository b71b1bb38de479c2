// Navigation methods as data: a method registered here, in the test, and nowhere else (a
// dead-reckoning LC filter that stops fusing GNSS once started) runs in a study named in the
// scenario's method list, and reaches summary.json, outages.csv, results.sqlite and the
// report under its own id, beside the built-in methods whose numbers it leaves unchanged.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "grid_study.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/nav/lc2d_filter.hpp"
#include "sumonav/nav/method_registry.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/study/study.hpp"

namespace sumonav::study {
namespace {

namespace fs = std::filesystem;

using test::grid_scenario;

// The LC KF started like every method, then left to dead-reckon: no GNSS is fused after the
// start, so its error grows from the start instead of from each outage's start.
class DeadReckoning final : public nav::NavMethod {
 public:
  explicit DeadReckoning(const nav::Lc2dConfig& c) : f_(c) {}
  void start(const NavSolution& s, double speed_mps, const GnssFix&) override { f_.initialize(s, speed_mps); }
  void imu(const ImuSample& m) override { f_.on_imu(m); }
  void odometer(const OdoSample& m) override { f_.on_odometer(m); }
  void gnss(const GnssEpoch&) override {}
  NavSolution solution() const override { return f_.solution(); }
  // Not an oracle: the session must never hand it the truth.
  void truth(const TruthSample&) override { ++truth_calls; }
  static inline std::atomic<int> truth_calls{0};

 private:
  nav::Lc2dFilter f_;
};

// A reader of another method's filter (MethodRow::view): it reports its host's solution.
class Mirror final : public nav::NavMethod {
 public:
  explicit Mirror(const nav::NavMethod& host) : host_(host) {}
  void start(const NavSolution&, double, const GnssFix&) override {}
  void imu(const ImuSample&) override {}
  void odometer(const OdoSample&) override {}
  void gnss(const GnssEpoch&) override {}
  NavSolution solution() const override { return host_.solution(); }
  void updates(nav::UpdateSink& into) const override { host_.updates(into); }
  std::optional<std::vector<nav::PciOutageDiagnostics>> pci_outages() const override { return host_.pci_outages(); }

 private:
  const nav::NavMethod& host_;
};

void register_test_method() {
  if (nav::MethodRegistry::find(nav::Scheme::lc2d, "kf-pci-mirror") == nullptr) {
    // Registered after its host, kf-pci: the session must keep the host's address while it
    // moves the host into place (a reader before its host is the built-in kf's case).
    nav::MethodRegistry::add({nav::Scheme::lc2d, "kf-pci-mirror", "test only: kf-pci's solution, read from it",
                              [](const nav::MethodSettings&) -> std::unique_ptr<nav::NavMethod> {
                                throw ConfigError("kf-pci-mirror", "runs only beside kf-pci");
                              },
                              "kf-pci", [](const nav::NavMethod& host) { return std::make_unique<Mirror>(host); }});
  }
  if (nav::MethodRegistry::find(nav::Scheme::lc2d, "kf-dr") != nullptr) return;
  nav::MethodRegistry::add({nav::Scheme::lc2d,
                            "kf-dr",
                            "test only: the LC KF without GNSS after its start",
                            [](const nav::MethodSettings& s) { return std::make_unique<DeadReckoning>(s.lc2d_filter); },
                            "",
                            {}});
}

class MethodTable : public test::ScratchFolderTest {
 protected:
  void SetUp() override {
    register_test_method();
    ScratchFolderTest::SetUp();
  }

  StudyOutcome run(const std::string& name, const std::string& methods) const {
    const std::string path =
        write(name + ".yaml", grid_scenario(name, "nav:\n  schemes: [lc2d]\n  methods: [" + methods +
                                                      "]\noutputs: {tracks: true, report: true}\n"));
    StudyOptions o;
    o.input = path;
    o.out = (dir_ / name).string();
    const std::atomic<bool> stop{false};
    return run_study(scenarios::load_scenario(path), o, {}, stop);
  }
};

TEST_F(MethodTable, ARegisteredMethodRunsAndReachesEveryOutputUnderItsId) {
  const StudyOutcome with = run("with", "kf, kf-dr");
  const nlohmann::json& lc = with.summary["schemes"]["lc2d"];
  ASSERT_EQ(lc["outages"].size(), 1u);
  const nlohmann::json& outage = lc["outages"][0];
  ASSERT_TRUE(outage.contains("kf-dr")) << outage.dump();
  EXPECT_GT(outage["kf-dr"]["samples"].get<int>(), 0);
  // Dead reckoning since the start is worse than a KF aided until the outage.
  EXPECT_GT(outage["kf-dr"]["rms_2d_m"].get<double>(), outage["kf"]["rms_2d_m"].get<double>());
  EXPECT_TRUE(lc["improvement_pct"].contains("kf-dr")) << lc["improvement_pct"].dump();

  const std::string csv = read_file((fs::path(with.final_path) / "outages.csv").string());
  EXPECT_NE(csv.find(",kf-dr,"), std::string::npos) << csv;
  const std::string html = read_file((fs::path(with.final_path) / "report.html").string());
  EXPECT_NE(html.find("KF-DR"), std::string::npos);
  const std::string tracks = read_file((fs::path(with.final_path) / "tracks.geojson").string());
  EXPECT_NE(tracks.find("\"kf-dr\""), std::string::npos);

  // The KF ran on the same sensor streams: its numbers are those of a study without kf-dr.
  const StudyOutcome without = run("without", "kf");
  EXPECT_EQ(without.summary["schemes"]["lc2d"]["outages"][0]["kf"], outage["kf"]);
}

TEST_F(MethodTable, TheTruthReachesOnlyOraclesAndOnlyOraclesSayOracle) {
  DeadReckoning::truth_calls = 0;
  const StudyOutcome r = run("oracle", "kf, kf-dr, kf-oracle");
  const nlohmann::json& outage = r.summary["schemes"]["lc2d"]["outages"][0];
  ASSERT_TRUE(outage.contains("kf-oracle")) << outage.dump();
  EXPECT_GT(outage["kf-oracle"]["samples"].get<int>(), 0);
  EXPECT_EQ(DeadReckoning::truth_calls, 0);
  const auto make = [](const nav::MethodSettings& s) { return std::make_unique<DeadReckoning>(s.lc2d_filter); };
  EXPECT_THROW(nav::MethodRegistry::add({nav::Scheme::lc2d, "kf-oracle-like", "", make, "", {}, false}), ConfigError);
  EXPECT_THROW(nav::MethodRegistry::add({nav::Scheme::lc2d, "kf-cheat", "", make, "", {}, true}), ConfigError);
  EXPECT_EQ(nav::MethodRegistry::find(nav::Scheme::lc2d, "kf-cheat"), nullptr);
}

TEST_F(MethodTable, AReaderRegisteredAfterItsHostReadsItsSolution) {
  const StudyOutcome r = run("mirror", "kf-pci, kf-pci-mirror");
  const nlohmann::json& outage = r.summary["schemes"]["lc2d"]["outages"][0];
  ASSERT_TRUE(outage.contains("kf-pci-mirror")) << outage.dump();
  EXPECT_GT(outage["kf-pci"]["samples"].get<int>(), 0);
  EXPECT_EQ(outage["kf-pci-mirror"], outage["kf-pci"]);
}

// kf-dr has no tc3d implementation: with both schemes listed the scenario is refused, rather
// than leaving the tc3d outages without the method's numbers (and so unscored).
TEST_F(MethodTable, AMethodAListedSchemeDoesNotHaveIsRefused) {
  const std::string path =
      write("both.yaml", grid_scenario("both", "nav:\n  schemes: [lc2d, tc3d]\n  methods: [kf, kf-dr]\n", false));
  try {
    (void)scenarios::load_scenario(path);
    ADD_FAILURE() << "the scenario was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("method 'kf-dr' has no tc3d implementation"), std::string::npos) << e.what();
  }
}

TEST_F(MethodTable, MethodsRunInRegistryOrderWhateverTheScenariosOrder) {
  const StudyOutcome a = run("a", "kf-dr, kf-pci, kf");
  EXPECT_EQ(a.summary["methods"], nlohmann::json::array({"kf", "kf-pci", "kf-dr"}));
}

TEST(MethodRegistry, RefusesMalformedDuplicateAndDanglingRows) {
  const auto make = [](const nav::MethodSettings& s) -> std::unique_ptr<nav::NavMethod> {
    return std::make_unique<DeadReckoning>(s.lc2d_filter);
  };
  EXPECT_THROW(nav::MethodRegistry::add({nav::Scheme::lc2d, "KF_2", "", make, "", {}}), ConfigError);
  EXPECT_THROW(nav::MethodRegistry::add({nav::Scheme::lc2d, "kf", "", make, "", {}}), ConfigError);
  EXPECT_THROW(nav::MethodRegistry::add({nav::Scheme::lc2d, "kf-x", "", {}, "", {}}), ConfigError);
  EXPECT_THROW(nav::MethodRegistry::add({nav::Scheme::lc2d, "kf-y", "", make, "kf-none", {}}), ConfigError);
  EXPECT_TRUE(nav::is_method_id("kf-oracle-azimuth"));
  EXPECT_FALSE(nav::is_method_id("kf--pci"));
  EXPECT_FALSE(nav::is_method_id("-kf"));
  EXPECT_FALSE(nav::is_method_id("kf_pci"));
}

}  // namespace
}  // namespace sumonav::study
