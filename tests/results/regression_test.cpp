// Regression baselines: the metrics read back from a results.sqlite written from the
// hand-made RunResults (synthetic_results.hpp, whose averages are computed by hand there), the
// baseline file written and read back bit for bit, the isclose tolerance at its edges, and the
// comparison's rows for changed, null, missing and extra values; bad files are DataErrors
// naming the path and the field.

#include "sumonav/results/regression.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

#include "error_message.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/results/results_store.hpp"
#include "synthetic_results.hpp"
#include "temp_dir.hpp"

namespace sumonav::results {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

class Regression : public ::testing::Test {
 protected:
  Regression() : dir_("regression") {
    write_results_sqlite(dir_.file("results.sqlite"), test::synthetic_results(), "sumonav test");
  }
  std::vector<OutageMetric> metrics() const { return read_outage_metrics(dir_.file("results.sqlite")); }
  Baseline baseline() const { return make_baseline("synthetic", 42, "sumonav test", metrics()); }
  // The metric of `key` in a list of metrics or a baseline (const or not).
  template <typename Metrics>
  static auto& find_in(Metrics& metrics, const std::string& key) {
    const auto it =
        std::find_if(metrics.begin(), metrics.end(), [&](const OutageMetric& m) { return key_text(m.key) == key; });
    if (it == metrics.end()) throw std::runtime_error("no metric " + key);
    return *it;
  }
  static const OutageMetric& find(const Baseline& b, const std::string& key) { return find_in(b.metrics, key); }
  static OutageMetric& find(Baseline& b, const std::string& key) { return find_in(b.metrics, key); }
  static std::vector<ComparisonRow> failing(const Comparison& c) {
    std::vector<ComparisonRow> out;
    for (const ComparisonRow& r : c.rows) {
      if (!r.ok()) out.push_back(r);
    }
    return out;
  }
  test::TempDir dir_;
};

TEST_F(Regression, ReadsEveryRowOfTheOutageMetricsView) {
  const std::vector<OutageMetric> m = metrics();
  ASSERT_EQ(m.size(), 20u);  // ten outages x two methods
  const Baseline b = baseline();
  // lc2d veh1 #1: KF RMS 20, max 1.5 x 20, end 1.25 x 20, 120 samples.
  const OutageMetric& kf = find(b, "0/lc2d/veh1/o1/0sat/kf");
  EXPECT_EQ(kf.rms_2d_m, 20.0);
  EXPECT_EQ(kf.max_2d_m, 30.0);
  EXPECT_EQ(kf.end_2d_m, 25.0);
  EXPECT_EQ(kf.samples, 120);
  // The odd vehicle's first KF outage has no statistics: NULL in SQL, NaN here.
  const OutageMetric& none = find(b, std::string("0/lc2d/") + test::kOddVehicle + "/o1/0sat/kf");
  EXPECT_TRUE(std::isnan(none.rms_2d_m));
  EXPECT_TRUE(std::isnan(none.max_2d_m));
  EXPECT_TRUE(std::isnan(none.end_2d_m));
  EXPECT_EQ(none.samples, 0);
  const OutageMetric& tc = find(b, "0/tc3d/veh1/o2/2sat/kf-pci");
  EXPECT_EQ(tc.rms_2d_m, 8.0);
  EXPECT_EQ(tc.samples, 60);
}

TEST_F(Regression, SchemeAveragesEqualTheHandComputedOnes) {
  const Baseline b = baseline();
  ASSERT_EQ(b.averages.size(), 2u);
  const SchemeAverages& lc = b.averages[0];
  EXPECT_EQ(lc.scheme, "lc2d");
  EXPECT_EQ(lc.outages, 4);
  EXPECT_EQ(lc.outages_scored, 3);  // the odd vehicle's #1 has no KF statistics
  ASSERT_EQ(lc.methods.size(), 2u);
  EXPECT_EQ(lc.methods[0].method, "kf");
  EXPECT_DOUBLE_EQ(lc.methods[0].rms_2d_m, 62.0 / 3.0);
  EXPECT_TRUE(std::isnan(lc.methods[0].improvement_pct));  // the baseline is not compared with itself
  EXPECT_EQ(lc.methods[1].method, "kf-pci");
  EXPECT_DOUBLE_EQ(lc.methods[1].rms_2d_m, 34.0 / 3.0);
  EXPECT_DOUBLE_EQ(lc.methods[1].improvement_pct, 100.0 * 28.0 / 62.0);
  const SchemeAverages& tc = b.averages[1];
  EXPECT_EQ(tc.scheme, "tc3d");
  EXPECT_EQ(tc.outages, 6);
  EXPECT_EQ(tc.outages_scored, 6);
  EXPECT_DOUBLE_EQ(tc.methods[0].rms_2d_m, 68.0 / 6.0);
  EXPECT_DOUBLE_EQ(tc.methods[1].rms_2d_m, 57.0 / 6.0);
  EXPECT_DOUBLE_EQ(tc.methods[1].improvement_pct, 100.0 * 11.0 / 68.0);
}

TEST_F(Regression, OnlyKfRunGivesTheKfAverageAlone) {
  std::vector<OutageMetric> kf_only;
  for (const OutageMetric& m : metrics()) {
    if (m.key.method == "kf") kf_only.push_back(m);
  }
  const std::vector<SchemeAverages> a = scheme_averages(kf_only);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(a[0].methods.size(), 1u);
  EXPECT_DOUBLE_EQ(a[0].methods[0].rms_2d_m, 62.0 / 3.0);
  EXPECT_TRUE(std::isnan(a[0].methods[0].improvement_pct));
  const nlohmann::json j = nlohmann::json::parse(baseline_json(make_baseline("s", 1, "t", kf_only)));
  EXPECT_EQ(j["averages"][0]["improvement_pct"], nlohmann::json::object());
}

TEST_F(Regression, AThirdMethodIsKeyedAveragedAndComparedByItsId) {
  write_results_sqlite(dir_.file("three.sqlite"), test::synthetic_three_method_results(), "sumonav test");
  const std::vector<OutageMetric> m = read_outage_metrics(dir_.file("three.sqlite"));
  ASSERT_EQ(m.size(), 30u);
  const Baseline b = make_baseline("synthetic", 42, "t", m);
  EXPECT_EQ(key_text(b.metrics.back().key), "0/tc3d/veh1/o2/3sat/kf-test");
  const SchemeAverages& lc = b.averages[0];
  ASSERT_EQ(lc.methods.size(), 3u);
  EXPECT_EQ(lc.outages_scored, 3);
  EXPECT_EQ(lc.methods[2].method, "kf-test");
  EXPECT_DOUBLE_EQ(lc.methods[2].rms_2d_m, 17.0 / 3.0);
  EXPECT_DOUBLE_EQ(lc.methods[2].improvement_pct, 100.0 * 45.0 / 62.0);
  const std::string text = baseline_json(b);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["averages"][0]["rms_2d_m"].size(), 3u);
  EXPECT_EQ(j["averages"][0]["improvement_pct"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["averages"][1]["improvement_pct"]["kf-test"].get<double>(), 100.0 * 79.0 / 136.0);
  EXPECT_EQ(baseline_json(parse_baseline(text, "x.json")), text);

  // Against a baseline of the two methods: the third's keys and averages are extra.
  const Comparison c = compare_baselines(baseline(), b, Tolerance{});
  EXPECT_EQ(c.extra, 10u + 2u);  // ten metric keys, two schemes' kf-test averages
  EXPECT_EQ(c.missing, 0u);
  EXPECT_EQ(c.differing, 0u);  // the other methods' numbers do not move
  EXPECT_EQ(failing(c).back().key, "tc3d/average/kf-test");
  EXPECT_EQ(failing(c).back().metric, "*");
}

TEST_F(Regression, BaselineFileReadsBackBitForBit) {
  Baseline b = baseline();
  // Values whose shortest exact text is long, tiny or huge.
  find(b, "0/lc2d/veh1/o1/0sat/kf").rms_2d_m = 0.1 + 0.2;
  find(b, "0/lc2d/veh1/o2/0sat/kf").max_2d_m = 1.0 / 3.0;
  find(b, "0/tc3d/veh1/o1/3sat/kf").end_2d_m = 4.9406564584124654e-324;
  find(b, "0/tc3d/veh1/o1/2sat/kf").end_2d_m = 1.7976931348623157e308;
  b.seed = std::numeric_limits<std::uint64_t>::max();
  const std::string text = baseline_json(b);
  const Baseline back = parse_baseline(text, "x.json");
  EXPECT_EQ(back.scenario, "synthetic");
  EXPECT_EQ(back.seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(back.created_by, "sumonav test");
  ASSERT_EQ(back.metrics.size(), b.metrics.size());
  for (std::size_t i = 0; i < b.metrics.size(); ++i) {
    EXPECT_EQ(key_text(back.metrics[i].key), key_text(b.metrics[i].key));
    for (const auto field : {&OutageMetric::rms_2d_m, &OutageMetric::max_2d_m, &OutageMetric::end_2d_m}) {
      const double x = b.metrics[i].*field;
      const double y = back.metrics[i].*field;
      EXPECT_TRUE(std::isnan(x) ? std::isnan(y) : same_bits(x, y))
          << key_text(b.metrics[i].key) << " " << x << " " << y;
    }
    EXPECT_EQ(back.metrics[i].samples, b.metrics[i].samples);
  }
  ASSERT_EQ(back.averages.size(), 2u);
  EXPECT_TRUE(same_bits(back.averages[0].methods[0].rms_2d_m, 62.0 / 3.0));
  EXPECT_TRUE(same_bits(back.averages[1].methods[1].improvement_pct, b.averages[1].methods[1].improvement_pct));
  // Written again, the text is the same.
  EXPECT_EQ(baseline_json(back), text);
  // NaN is null; the fields come in the documented order.
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["format"], "sumonav-baseline");
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(j["averages"][0]["rms_2d_m"], nlohmann::json({{"kf", 62.0 / 3.0}, {"kf-pci", 34.0 / 3.0}}));
  EXPECT_EQ(j["averages"][0]["improvement_pct"].size(), 1u);
  EXPECT_LT(text.find("\"outages_scored\""), text.find("\"rms_2d_m\": {"));
  EXPECT_LT(text.find("\"rms_2d_m\": {"), text.find("\"improvement_pct\": {"));
  EXPECT_LT(text.find("\"format\""), text.find("\"version\""));
  EXPECT_LT(text.find("\"created_by\""), text.find("\"metrics\""));
  EXPECT_LT(text.find("\"metrics\""), text.find("\"averages\""));
  std::size_t nulls = 0;
  for (const nlohmann::json& m : j["metrics"]) {
    if (m["rms_2d_m"].is_null()) ++nulls;
  }
  EXPECT_EQ(nulls, 1u);
}

TEST_F(Regression, MetricsAreSortedWhateverTheInputOrder) {
  std::vector<OutageMetric> m = metrics();
  std::reverse(m.begin(), m.end());
  const std::string reversed = baseline_json(make_baseline("synthetic", 42, "sumonav test", m));
  std::rotate(m.begin(), m.begin() + 7, m.end());
  EXPECT_EQ(baseline_json(make_baseline("synthetic", 42, "sumonav test", m)), reversed);
  const Baseline b = parse_baseline(reversed, "x.json");
  EXPECT_EQ(key_text(b.metrics.front().key), std::string("0/lc2d/") + test::kOddVehicle + "/o1/0sat/kf");
  EXPECT_EQ(key_text(b.metrics.back().key), "0/tc3d/veh1/o2/3sat/kf-pci");
}

TEST_F(Regression, DuplicateKeyIsADataError) {
  std::vector<OutageMetric> m = metrics();
  m.push_back(m.front());
  EXPECT_THROW(make_baseline("synthetic", 42, "t", m), DataError);
}

TEST(RegressionTolerance, IsCloseSemanticsAtTheEdges) {
  const Tolerance t;  // rtol 1e-6, atol 1e-6
  // |cur - base| <= 1e-6 + 1e-6 * 100 = 1.01e-4
  EXPECT_TRUE(within_tolerance(100.0, 100.0 + 1.00e-4, t));
  EXPECT_TRUE(within_tolerance(100.0, 100.0 - 1.00e-4, t));
  EXPECT_FALSE(within_tolerance(100.0, 100.0 + 1.02e-4, t));
  // At zero only atol remains.
  EXPECT_TRUE(within_tolerance(0.0, 0.9e-6, t));
  EXPECT_FALSE(within_tolerance(0.0, 1.1e-6, t));
  // rtol scales with the baseline, not the current value (numpy.isclose).
  const Tolerance rel{0.5, 0.0};
  EXPECT_TRUE(within_tolerance(2.0, 3.0, rel));
  EXPECT_FALSE(within_tolerance(3.0, 1.4, rel));
  EXPECT_TRUE(within_tolerance(5.0, 5.0, Tolerance{0.0, 0.0}));
  EXPECT_FALSE(within_tolerance(5.0, std::nextafter(5.0, 6.0), Tolerance{0.0, 0.0}));
  // Null equals only null.
  const double nan = std::nan("");
  EXPECT_TRUE(within_tolerance(nan, nan, t));
  EXPECT_FALSE(within_tolerance(nan, 0.0, t));
  EXPECT_FALSE(within_tolerance(0.0, nan, t));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(within_tolerance(inf, inf, t));
  EXPECT_FALSE(within_tolerance(inf, -inf, t));
  EXPECT_FALSE(within_tolerance(1e300, inf, t));
}

TEST_F(Regression, IdenticalBaselinesPassWithEveryValueCompared) {
  const Comparison c = compare_baselines(baseline(), baseline(), Tolerance{});
  EXPECT_TRUE(c.passed());
  // 20 metric keys x 4 values + 2 schemes x 5 averages.
  EXPECT_EQ(c.compared, 90u);
  EXPECT_EQ(c.rows.size(), 90u);
  EXPECT_EQ(c.differing, 0u);
  EXPECT_EQ(c.rows.front().metric, "rms_2d_m");
  EXPECT_EQ(c.rows.back().key, "tc3d/average/kf-pci");
  EXPECT_EQ(c.rows.back().metric, "improvement_pct");
}

TEST_F(Regression, AChangedValueFailsWithItsDiffsAndMovesItsSchemeAverage) {
  const Baseline base = baseline();
  std::vector<OutageMetric> m = metrics();
  find_in(m, "0/lc2d/veh1/o1/0sat/kf").rms_2d_m = 20.001;
  const Comparison c = compare_baselines(base, make_baseline("synthetic", 42, "t", m), Tolerance{});
  EXPECT_FALSE(c.passed());
  EXPECT_EQ(c.differing, 3u);
  const std::vector<ComparisonRow> f = failing(c);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].key, "0/lc2d/veh1/o1/0sat/kf");
  EXPECT_EQ(f[0].metric, "rms_2d_m");
  EXPECT_EQ(f[0].baseline, 20.0);
  EXPECT_EQ(f[0].current, 20.001);
  EXPECT_NEAR(f[0].abs_diff, 1e-3, 1e-12);
  EXPECT_NEAR(f[0].rel_diff, 5e-5, 1e-12);
  EXPECT_EQ(f[0].status, ComparisonRow::Status::differs);
  // The KF mean over the three scored lc2d outages moves by 1e-3 / 3.
  EXPECT_EQ(f[1].key, "lc2d/average/kf");
  EXPECT_EQ(f[1].metric, "rms_2d_m");
  EXPECT_NEAR(f[1].abs_diff, 1e-3 / 3.0, 1e-12);
  // And KF-PCI's improvement 100 (kf - kf-pci) / kf [%]: from 2800 / 62 to 2800.1 / 62.001.
  EXPECT_EQ(f[2].key, "lc2d/average/kf-pci");
  EXPECT_EQ(f[2].metric, "improvement_pct");
  EXPECT_NEAR(f[2].current - f[2].baseline, 100.0 * 28.001 / 62.001 - 100.0 * 28.0 / 62.0, 1e-9);
  // A looser tolerance lets all three through: 1e-3 <= 1e-4 * 20 + 0, 8.8e-4 % <= 1e-4 * 45 %.
  EXPECT_TRUE(compare_baselines(base, make_baseline("synthetic", 42, "t", m), Tolerance{1e-4, 0.0}).passed());
}

TEST_F(Regression, SamplesAreComparedExactlyAndNullOnlyEqualsNull) {
  const Baseline base = baseline();
  Baseline cur = baseline();
  find(cur, "0/tc3d/veh1/o1/1sat/kf").samples = 61;
  // A value where the baseline had none, and none where it had one.
  find(cur, std::string("0/lc2d/") + test::kOddVehicle + "/o1/0sat/kf").rms_2d_m = 1.0;
  find(cur, "0/lc2d/veh1/o2/0sat/kf-pci").end_2d_m = std::nan("");
  const Comparison c = compare_baselines(base, cur, Tolerance{1.0, 1e9});
  const std::vector<ComparisonRow> f = failing(c);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].metric, "rms_2d_m");
  EXPECT_TRUE(std::isnan(f[0].baseline));
  EXPECT_EQ(f[0].current, 1.0);
  EXPECT_TRUE(std::isnan(f[0].abs_diff));
  EXPECT_EQ(f[1].key, "0/lc2d/veh1/o2/0sat/kf-pci");
  EXPECT_EQ(f[1].metric, "end_2d_m");
  EXPECT_EQ(f[1].baseline, 18.75);
  EXPECT_EQ(f[2].key, "0/tc3d/veh1/o1/1sat/kf");
  EXPECT_EQ(f[2].metric, "samples");
  EXPECT_EQ(f[2].abs_diff, 1.0);
}

TEST_F(Regression, MissingAndExtraKeysFail) {
  const Baseline base = baseline();
  std::vector<OutageMetric> m = metrics();
  m.erase(std::remove_if(m.begin(), m.end(),
                         [](const OutageMetric& x) { return key_text(x.key) == "0/tc3d/veh1/o2/3sat/kf"; }),
          m.end());
  OutageMetric extra = find_in(m, "0/lc2d/veh1/o1/0sat/kf");
  extra.key.vehicle = "veh9";
  m.push_back(extra);
  const Comparison c = compare_baselines(base, make_baseline("synthetic", 42, "t", m), Tolerance{1.0, 1e9});
  EXPECT_FALSE(c.passed());
  EXPECT_EQ(c.missing, 1u);
  EXPECT_EQ(c.extra, 1u);
  const std::vector<ComparisonRow> f = failing(c);
  // The wide tolerance absorbs the means, not the counts.
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].key, "0/lc2d/veh9/o1/0sat/kf");
  EXPECT_EQ(f[0].status, ComparisonRow::Status::extra);
  EXPECT_EQ(f[0].metric, "*");
  EXPECT_EQ(f[1].key, "0/tc3d/veh1/o2/3sat/kf");
  EXPECT_EQ(f[1].status, ComparisonRow::Status::missing);
  EXPECT_EQ(f[2].key, "lc2d/average");
  EXPECT_EQ(f[2].metric, "outages");
  EXPECT_EQ(f[2].baseline, 4.0);
  EXPECT_EQ(f[2].current, 5.0);
  // tc3d veh1 #2 with 3 satellites keeps its KF-PCI row but lost the KF's: no longer scored.
  EXPECT_EQ(f[3].key, "tc3d/average");
  EXPECT_EQ(f[3].metric, "outages_scored");
  EXPECT_EQ(f[3].baseline, 6.0);
  EXPECT_EQ(f[3].current, 5.0);
  // A scheme missing altogether.
  Baseline lc_only = base;
  lc_only.averages.pop_back();
  const Comparison s = compare_baselines(base, lc_only, Tolerance{});
  EXPECT_EQ(s.missing, 1u);
  EXPECT_EQ(failing(s).back().key, "tc3d/average");
}

TEST(RegressionTolerance, NegativeOrNonFiniteIsAConfigError) {
  const Baseline b;
  EXPECT_THROW(compare_baselines(b, b, Tolerance{-1e-6, 1e-6}), ConfigError);
  EXPECT_THROW(compare_baselines(b, b, Tolerance{1e-6, std::nan("")}), ConfigError);
  EXPECT_NO_THROW(compare_baselines(b, b, Tolerance{0.0, 0.0}));
}

using test::data_error;

TEST_F(Regression, BadBaselineFilesAreDataErrorsNamingThePathAndField) {
  const nlohmann::json good = nlohmann::json::parse(baseline_json(baseline()));
  const auto with = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return data_error([&] { parse_baseline(j.dump(), "b.json"); });
  };
  EXPECT_EQ(with([](nlohmann::json&) {}), "");
  EXPECT_NE(
      with([](nlohmann::json& j) { j["format"] = "other"; }).find("b.json: format: expected \"sumonav-baseline\""),
      std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) { j["version"] = 3; }).find("b.json: version 3 is not supported"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) { j["version"] = 1; }).find("b.json: version 1 was written before method ids"),
            std::string::npos);
  EXPECT_NE(
      with([](nlohmann::json& j) { j["metrics"][3].erase("samples"); }).find("b.json: metrics[3].samples: missing"),
      std::string::npos);
  EXPECT_NE(
      with([](nlohmann::json& j) { j["metrics"][0]["samples"] = -1; }).find("metrics[0].samples: must be an integer"),
      std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) { j["metrics"][0]["samples"] = 1.5; }).find("metrics[0].samples"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) {
              j["metrics"][1]["rms_2d_m"] = "1";
            }).find("metrics[1].rms_2d_m: must be a number or null"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) { j["metrics"][2]["rms"] = 1; }).find("metrics[2]: unknown field 'rms'"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) { j["metrics"].push_back(j["metrics"][0]); }).find("listed twice"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) { j["averages"][0].erase("rms_2d_m"); }).find("averages[0].rms_2d_m: missing"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) { j["averages"][0]["kf_rms_2d_m"] = 1; }).find("unknown field 'kf_rms_2d_m'"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) {
              j["averages"][0]["rms_2d_m"]["kf_pci"] = 1;
            }).find("averages[0].rms_2d_m: 'kf_pci' is not a method id"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) {
              j["averages"][0]["rms_2d_m"]["kf"] = "1";
            }).find("averages[0].rms_2d_m.kf: must be a number or null"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) {
              j["averages"][0]["improvement_pct"].erase("kf-pci");
            }).find("averages[0].improvement_pct.kf-pci: missing"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) {
              j["averages"][0]["improvement_pct"]["kf"] = 0;
            }).find("averages[0].improvement_pct: holds a method that is the baseline"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) {
              j["averages"][0]["improvement_pct"] = 3.5;
            }).find("averages[0].improvement_pct: must be an object keyed by method id"),
            std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) { j["seed"] = -3; }).find("seed: must be an integer >= 0"), std::string::npos);
  EXPECT_NE(with([](nlohmann::json& j) { j.erase("averages"); }).find("averages: missing"), std::string::npos);
  EXPECT_NE(data_error([] { parse_baseline("{\"format\": ", "b.json"); }).find("b.json: not a JSON file"),
            std::string::npos);
  EXPECT_NE(data_error([] { parse_baseline("[1, 2]", "b.json"); }).find("b.json: must be an object"),
            std::string::npos);
}

TEST_F(Regression, MissingFilesAreDataErrorsNamingThePath) {
  const std::string missing = dir_.file("nope.json");
  EXPECT_EQ(data_error([&] { read_baseline(missing); }), missing + ": no such baseline file");
  EXPECT_EQ(data_error([&] { read_baseline(dir_.path().string()); }),
            dir_.path().string() + ": is a folder, not a baseline file");
  write_file_atomically(dir_.file("b.json"), baseline_json(baseline()));
  EXPECT_EQ(read_baseline(dir_.file("b.json")).metrics.size(), 20u);

  EXPECT_EQ(data_error([&] { read_outage_metrics(dir_.file("none.sqlite")); }),
            dir_.file("none.sqlite") + ": no such file");
  write_file_atomically(dir_.file("text.sqlite"),
                        "not a database, just text that is long enough to have a header....\n");
  EXPECT_NE(data_error([&] { read_outage_metrics(dir_.file("text.sqlite")); }).find(dir_.file("text.sqlite") + ": "),
            std::string::npos);
  // A database without the view (a baseline JSON is not one either).
  EXPECT_NE(data_error([&] { read_outage_metrics(dir_.file("b.json")); }).find(dir_.file("b.json")), std::string::npos);
}

}  // namespace
}  // namespace sumonav::results
