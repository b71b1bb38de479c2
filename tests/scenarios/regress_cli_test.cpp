// `sumonav regress` end to end: the shipped CI scenario against its shipped baseline (the CI
// gate: exit 0), a baseline with one value moved beyond tolerance and one metric removed
// (exit 1, a table naming both), --update writing a baseline that then passes, and bad input
// (no baseline, a broken one, another seed, a bad --rtol) exiting 2 before anything runs.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

const std::string kRepo = SUMONAV_REPO_DIR;
const std::string kScenario = kRepo + "/scenarios/ci-regress.yaml";
const std::string kBaseline = kRepo + "/baselines/ci-regress.json";

// A baseline metric's key as regress prints it: run/scheme/vehicle/o<outage>/<sats>sat/method.
std::string key_of(const nlohmann::json& m) {
  return std::to_string(m["run"].get<int>()) + "/" + m["scheme"].get<std::string>() + "/" +
         m["vehicle"].get<std::string>() + "/o" + std::to_string(m["outage"].get<int>()) + "/" +
         std::to_string(m["visible_sats"].get<int>()) + "sat/" + m["method"].get<std::string>();
}

// The printed line starting with `key` and a column gap, or "" when there is none.
std::string row_of(const std::string& output, const std::string& key) {
  for (std::size_t at = 0; at < output.size();) {
    const std::size_t end = std::min(output.find('\n', at), output.size());
    const std::string line = output.substr(at, end - at);
    if (line.rfind(key + "  ", 0) == 0) return line;
    at = end + 1;
  }
  return "";
}

class RegressCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::path(::testing::TempDir()) / ("sumonav_regress_cli_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static std::string path(const std::string& name) { return (root_ / name).string(); }
  static fs::path root_;
};
fs::path RegressCli::root_;

// The CI gate (README: bash scripts/test.sh runs it through ctest).
TEST_F(RegressCli, ShippedScenarioMatchesItsShippedBaseline) {
  // The run goes to a temporary folder under TMPDIR, removed afterwards.
  fs::create_directories(path("tmp"));
  const auto t0 = std::chrono::steady_clock::now();
  const test::CommandResult r =
      test::sumonav("regress " + kScenario + " --baseline " + kBaseline, "TMPDIR=" + path("tmp"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("values within tolerance (rtol 1e-06, atol 1e-06) of " + kBaseline + ": ok"),
            std::string::npos)
      << r.output;
  // Only the summary line when everything passes; the run's own output is not shown.
  EXPECT_EQ(r.output.find("DIFFERS"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("drives in"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(path("tmp")));
  RecordProperty("regress_seconds", std::to_string(seconds));
  std::cout << "sumonav regress of the CI scenario took " << seconds << " s\n";
}

TEST_F(RegressCli, APerturbedBaselineFailsWithATableNamingTheMetric) {
  nlohmann::json b = nlohmann::json::parse(read_file(kBaseline));
  ASSERT_GE(b["metrics"].size(), 4u);
  // Move the first scored RMS by 1 % (far beyond 1e-6), and drop another key.
  std::string moved;
  for (nlohmann::json& m : b["metrics"]) {
    if (m["rms_2d_m"].is_number()) {
      m["rms_2d_m"] = m["rms_2d_m"].get<double>() * 1.01;
      moved = key_of(m);
      break;
    }
  }
  ASSERT_FALSE(moved.empty());
  const std::string dropped = key_of(b["metrics"].back());
  b["metrics"].erase(b["metrics"].size() - 1);
  write_file_atomically(path("perturbed.json"), b.dump(2));
  const test::CommandResult r = test::sumonav("regress " + kScenario + " --baseline " + path("perturbed.json"));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("key"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("status"), std::string::npos) << r.output;
  // The moved value's row: key, metric, status.
  const std::string line = row_of(r.output, moved);
  EXPECT_NE(line.find("rms_2d_m"), std::string::npos) << moved << "\n" << r.output;
  EXPECT_NE(line.find("DIFFERS"), std::string::npos) << line;
  // The dropped key is in the run but not in the baseline.
  EXPECT_NE(row_of(r.output, dropped).find("EXTRA"), std::string::npos) << dropped << "\n" << r.output;
  EXPECT_NE(r.output.find("1 extra keys"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": FAILED"), std::string::npos) << r.output;
  // Rows within tolerance are left out unless --verbose.
  EXPECT_EQ(r.output.find("  ok\n"), std::string::npos) << r.output;
  // A tolerance of 2 % lets the moved value through; the extra key still fails.
  const test::CommandResult loose =
      test::sumonav("regress " + kScenario + " --baseline " + path("perturbed.json") + " --rtol 0.02");
  EXPECT_EQ(loose.code, 1) << loose.output;
  EXPECT_EQ(loose.output.find("DIFFERS"), std::string::npos) << loose.output;
  EXPECT_NE(loose.output.find("0 of "), std::string::npos) << loose.output;
}

TEST_F(RegressCli, UpdateWritesABaselineThatThenPasses) {
  const std::string file = path("new.json");
  const test::CommandResult u =
      test::sumonav("regress " + kScenario + " --baseline " + file + " --update --out " + path("kept"));
  ASSERT_EQ(u.code, 0) << u.output;
  EXPECT_NE(u.output.find("wrote " + file), std::string::npos) << u.output;
  // --out keeps the run folder.
  EXPECT_TRUE(fs::is_regular_file(path("kept/results.sqlite")));
  const nlohmann::json b = nlohmann::json::parse(read_file(file));
  EXPECT_EQ(b["format"], "sumonav-baseline");
  EXPECT_EQ(b["version"], 2);
  EXPECT_EQ(b["scenario"], "ci-regress");
  // The same metric keys as the shipped baseline.
  const nlohmann::json shipped = nlohmann::json::parse(read_file(kBaseline));
  ASSERT_EQ(b["metrics"].size(), shipped["metrics"].size());
  for (std::size_t i = 0; i < b["metrics"].size(); ++i) {
    for (const char* k : {"run", "scheme", "vehicle", "outage", "visible_sats", "method", "samples"}) {
      EXPECT_EQ(b["metrics"][i][k], shipped["metrics"][i][k]) << i << " " << k;
    }
  }
  const test::CommandResult r = test::sumonav("regress " + kScenario + " --baseline " + file + " --verbose");
  EXPECT_EQ(r.code, 0) << r.output;
  // --verbose lists every value.
  EXPECT_NE(r.output.find("samples"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lc2d/average"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tc3d/average"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": ok"), std::string::npos) << r.output;
}

// Bad input is found before the run: each exits 2 at once with the path or option named.
TEST_F(RegressCli, BadInputExitsTwoNamingThePathOrOption) {
  const test::CommandResult missing = test::sumonav("regress " + kScenario + " --baseline " + path("none.json"));
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find(path("none.json") + ": no such baseline file"), std::string::npos) << missing.output;

  write_file_atomically(path("broken.json"), "{\"format\": \"sumonav-baseline\", ");
  const test::CommandResult broken = test::sumonav("regress " + kScenario + " --baseline " + path("broken.json"));
  EXPECT_EQ(broken.code, 2) << broken.output;
  EXPECT_NE(broken.output.find(path("broken.json") + ": not a JSON file"), std::string::npos) << broken.output;

  nlohmann::json b = nlohmann::json::parse(read_file(kBaseline));
  b["metrics"][0].erase("samples");
  write_file_atomically(path("nosamples.json"), b.dump());
  const test::CommandResult field = test::sumonav("regress " + kScenario + " --baseline " + path("nosamples.json"));
  EXPECT_EQ(field.code, 2) << field.output;
  EXPECT_NE(field.output.find(path("nosamples.json") + ": metrics[0].samples: missing"), std::string::npos)
      << field.output;

  const test::CommandResult seed = test::sumonav("regress " + kScenario + " --baseline " + kBaseline + " --seed 9");
  EXPECT_EQ(seed.code, 2) << seed.output;
  EXPECT_NE(seed.output.find("but this run uses seed 9"), std::string::npos) << seed.output;

  const test::CommandResult rtol = test::sumonav("regress " + kScenario + " --baseline " + kBaseline + " --rtol -1");
  EXPECT_EQ(rtol.code, 2) << rtol.output;
  EXPECT_NE(rtol.output.find("--rtol"), std::string::npos) << rtol.output;
  const test::CommandResult atol = test::sumonav("regress " + kScenario + " --baseline " + kBaseline + " --atol abc");
  EXPECT_EQ(atol.code, 2) << atol.output;
  EXPECT_NE(atol.output.find("--atol"), std::string::npos) << atol.output;

  const test::CommandResult no_baseline = test::sumonav("regress " + kScenario);
  EXPECT_EQ(no_baseline.code, 2) << no_baseline.output;
  EXPECT_NE(no_baseline.output.find("baseline"), std::string::npos) << no_baseline.output;

  // --update into a folder that does not exist.
  const test::CommandResult target =
      test::sumonav("regress " + kScenario + " --baseline " + path("no/such/dir/b.json") + " --update");
  EXPECT_EQ(target.code, 2) << target.output;
  EXPECT_NE(target.output.find("--baseline"), std::string::npos) << target.output;
  EXPECT_FALSE(fs::exists(path("no")));
}

}  // namespace
}  // namespace sumonav
