// summary.json and outages.csv against averages computed by hand (synthetic_results.hpp).

#include <gtest/gtest.h>

#include <sstream>

#include "error_message.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/results/run_summary.hpp"
#include "synthetic_results.hpp"

namespace sumonav::results {
namespace {

using nlohmann::json;

json no_updates() {
  const json none = {{"fused", 0}, {"rejected", 0}, {"resets", 0}, {"nis_per_dof", nullptr}};
  return {{"before", none}, {"during", none}};
}

UpdateCounts counts(int fused, int rejected, int resets, double nis_sum, int nis_dof) {
  UpdateCounts c;
  c.fused = fused;
  c.rejected = rejected;
  c.resets = resets;
  c.nis_sum = nis_sum;
  c.nis_dof = nis_dof;
  return c;
}

TEST(RunSummary, DescribesTheRun) {
  const json s = summarize(test::synthetic_results());
  EXPECT_EQ(s.at("scenario"), "synthetic <test> & co");
  EXPECT_EQ(s.at("scenario_file"), "scenarios/synthetic.yaml");
  EXPECT_EQ(s.at("seed"), 42);
  EXPECT_EQ(s.at("start_utc"), "2021-06-16T14:00:00Z");
  EXPECT_EQ(s.at("gps_week"), 2162);
  EXPECT_EQ(s.at("gps_tow_s"), 309618.0);
  EXPECT_EQ(s.at("duration_s"), 600.0);
  EXPECT_EQ(s.at("imu_preset"), "adi-mems");
  EXPECT_EQ(s.at("pci_settings"),
            "lc2d: target posterior_residual, inputs kf_azimuth_correction, memory 10, window 300 s");
  EXPECT_EQ(s.at("error_sources"), "temperature");
  EXPECT_EQ(s.at("methods"), json({"kf", "kf-pci"}));
  EXPECT_EQ(s.at("scheme_order"), json({"lc2d", "tc3d"}));
  ASSERT_EQ(s.at("vehicles").size(), 2u);
  const json& v = s.at("vehicles")[1];
  EXPECT_EQ(v.at("vehicle"), test::kOddVehicle);
  EXPECT_TRUE(v.at("nav_start_s").is_null());
  EXPECT_EQ(v.at("gnss_epochs"), 600);
  EXPECT_EQ(v.at("fixes"), 590);
  EXPECT_EQ(v.at("distance_m"), 5432.1);
  EXPECT_EQ(v.at("skipped_reason"), "");
  EXPECT_EQ(s.at("vehicles")[0].at("nav_start_s"), 5.0);
  EXPECT_EQ(v.at("run"), 0);
  // A single run: one run, no traffic seed recorded, no failed unit.
  EXPECT_EQ(s.at("runs"), 1);
  EXPECT_EQ(s.at("traffic_seeds"), json::array());
  EXPECT_EQ(s.at("failed_units"), json::array());
}

TEST(RunSummary, SchemeAveragesOverOutagesScoredByBothMethods) {
  const json lc = summarize(test::synthetic_results()).at("schemes").at("lc2d");
  ASSERT_EQ(lc.at("outages").size(), 4u);
  const json& avg = lc.at("average");
  EXPECT_EQ(avg.at("outages_scored"), 3);  // outage 1 of the odd vehicle has no KF statistics
  EXPECT_DOUBLE_EQ(avg.at("kf").get<double>(), 62.0 / 3.0);
  EXPECT_DOUBLE_EQ(avg.at("kf-pci").get<double>(), 34.0 / 3.0);
  EXPECT_EQ(avg.size(), 3u);  // kf, kf-pci, outages_scored
  EXPECT_NEAR(lc.at("improvement_pct").at("kf-pci").get<double>(), 100.0 * 28.0 / 62.0, 1e-12);
  EXPECT_EQ(lc.at("improvement_pct").size(), 1u);  // the baseline is not compared with itself

  const json tc = summarize(test::synthetic_results()).at("schemes").at("tc3d");
  EXPECT_EQ(tc.at("average").at("outages_scored"), 6);
  EXPECT_DOUBLE_EQ(tc.at("average").at("kf").get<double>(), 68.0 / 6.0);
  EXPECT_DOUBLE_EQ(tc.at("average").at("kf-pci").get<double>(), 57.0 / 6.0);
  EXPECT_NEAR(tc.at("improvement_pct").at("kf-pci").get<double>(), 100.0 * 11.0 / 68.0, 1e-12);
}

TEST(RunSummary, OutageEntries) {
  const json lc = summarize(test::synthetic_results()).at("schemes").at("lc2d");
  const json& first = lc.at("outages")[0];
  EXPECT_EQ(first.at("run"), 0);
  EXPECT_EQ(first.at("id"), 1);
  EXPECT_EQ(first.at("vehicle"), "veh1");
  EXPECT_EQ(first.at("start_s"), 100.0);
  EXPECT_EQ(first.at("duration_s"), 120.0);
  EXPECT_EQ(first.at("visible_sats"), 0);
  EXPECT_EQ(first.at("placed_by"), "explicit");
  EXPECT_EQ(first.at("mean_speed_mps"), 11.0);
  EXPECT_EQ(first.at("kf"), json({{"rms_2d_m", 20.0},
                                  {"max_2d_m", 30.0},
                                  {"end_2d_m", 25.0},
                                  {"start_2d_m", 0.0},
                                  {"samples", 120},
                                  {"updates", no_updates()}}));
  EXPECT_EQ(first.at("kf-pci").at("rms_2d_m"), 10.0);
  EXPECT_FALSE(first.at("kf").contains("error_1hz_m"));

  // NaN statistics and speeds are null, not 0 and not NaN.
  const json& odd = lc.at("outages")[2];
  EXPECT_EQ(odd.at("vehicle"), test::kOddVehicle);
  EXPECT_TRUE(odd.at("mean_speed_mps").is_null());
  EXPECT_TRUE(odd.at("kf").at("rms_2d_m").is_null());
  EXPECT_TRUE(odd.at("kf").at("max_2d_m").is_null());
  EXPECT_TRUE(odd.at("kf").at("end_2d_m").is_null());
  EXPECT_EQ(odd.at("kf").at("samples"), 0);
  EXPECT_EQ(odd.at("kf-pci").at("rms_2d_m"), 8.0);
}

TEST(RunSummary, UpdateCountsPerOutageAndAddedUpPerScheme) {
  RunResults r = test::synthetic_results();
  // LC: 2-dof updates; 100 fused with NIS 300 in all before outage 1, 3 rejected, 1 reset.
  test::method(r.outages[0], "kf").updates_before = counts(100, 3, 1, 300.0, 200);
  test::method(r.outages[1], "kf").updates_before = counts(50, 1, 0, 50.0, 100);
  // TC, a partial outage: 1-dof updates inside it.
  test::method(r.outages[5], "kf-pci").updates_during = counts(40, 2, 0, 30.0, 40);
  const json s = summarize(r);
  const json& lc = s.at("schemes").at("lc2d");
  const json& before = lc.at("outages")[0].at("kf").at("updates").at("before");
  EXPECT_EQ(before, json({{"fused", 100}, {"rejected", 3}, {"resets", 1}, {"nis_per_dof", 1.5}}));
  EXPECT_EQ(lc.at("outages")[0].at("kf").at("updates").at("during").at("nis_per_dof"), nullptr);
  // Added up over the scheme's outages: (300 + 50) / (200 + 100).
  const json& sum = lc.at("updates").at("kf").at("before");
  EXPECT_EQ(sum.at("fused"), 150);
  EXPECT_EQ(sum.at("rejected"), 4);
  EXPECT_EQ(sum.at("resets"), 1);
  EXPECT_DOUBLE_EQ(sum.at("nis_per_dof").get<double>(), 350.0 / 300.0);
  EXPECT_EQ(lc.at("updates").at("kf-pci"), no_updates());
  const json& tc = s.at("schemes").at("tc3d");
  EXPECT_EQ(tc.at("updates").at("kf-pci").at("during"),
            json({{"fused", 40}, {"rejected", 2}, {"resets", 0}, {"nis_per_dof", 0.75}}));
  EXPECT_EQ(tc.at("outages")[1].at("kf-pci").at("updates").at("during").at("fused"), 40);

  const std::string csv = outages_csv(r);
  EXPECT_NE(
      csv.find("\n0,lc2d,veh1,1,100,120,0,explicit,kf,20,30,25,0,120,100,3,1,1.5,0,0,0," + std::string(15, ',') + "\n"),
      std::string::npos)
      << csv;
}

TEST(RunSummary, PciDiagnosticsOfAPciMethodOnly) {
  RunResults r = test::synthetic_results();
  PciOutageMetrics p;
  p.models_attempted = 3;
  p.models_fitted = 2;
  p.cascades = 5;
  p.training_samples = 600;
  p.training_span_s = 299.0;
  p.target_rms = 0.75;
  p.vaf_pct = 12.5;
  p.inputs_clamped = 40;
  p.corrections_applied = 100;
  p.corrections_guarded = 20;
  p.max_abs_correction = 1.25;
  p.models_gated = 1;
  p.validation_ratio = 0.5;
  p.reason = "hold-out gate, \"quoted\"";
  p.training_emptied_s = 812.0;
  test::method(r.outages[4], "kf-pci").pci = p;  // the first tc3d outage
  const json s = summarize(r);
  const json& o = s.at("schemes").at("tc3d").at("outages")[0];
  EXPECT_FALSE(o.at("kf").contains("pci"));
  EXPECT_EQ(o.at("kf-pci").at("pci"), json({{"models_attempted", 3},
                                            {"models_fitted", 2},
                                            {"cascades", 5},
                                            {"training_samples", 600},
                                            {"training_span_s", 299.0},
                                            {"target_rms", 0.75},
                                            {"vaf_pct", 12.5},
                                            {"inputs_clamped", 40},
                                            {"corrections_applied", 100},
                                            {"corrections_guarded", 20},
                                            {"max_abs_correction", 1.25},
                                            {"models_gated", 1},
                                            {"validation_ratio", 0.5},
                                            {"reason", "hold-out gate, \"quoted\""},
                                            {"training_emptied_s", 812.0}}));
  const std::string csv = outages_csv(r);
  EXPECT_NE(csv.find(",kf-pci,4,6,5,0,60,0,0,0,,0,0,0,,3,2,5,600,299,0.75,12.5,40,100,20,1.25,1,0.5,"
                     "\"hold-out gate, \"\"quoted\"\"\",812\n"),
            std::string::npos)
      << csv;
}

TEST(RunSummary, NoOneHertzSeriesInTheSummary) {
  const std::string text = summarize(test::synthetic_results()).dump();
  EXPECT_EQ(text.find("error_1hz"), std::string::npos);
  EXPECT_EQ(text.find("NaN"), std::string::npos);
}

TEST(RunSummary, GroupsByVisibleSatellitesDescending) {
  const json groups = summarize(test::synthetic_results()).at("schemes").at("tc3d").at("by_visible_sats");
  ASSERT_EQ(groups.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(groups[static_cast<std::size_t>(k)].at("visible_sats"), 3 - k);
  EXPECT_EQ(groups[0].at("outages"), 2);
  EXPECT_EQ(groups[0].at("durations_s"), json({60.0}));
  EXPECT_DOUBLE_EQ(groups[0].at("average").at("kf").get<double>(), 8.0);
  EXPECT_DOUBLE_EQ(groups[0].at("average").at("kf-pci").get<double>(), 4.5);
  EXPECT_DOUBLE_EQ(groups[0].at("improvement_pct").at("kf-pci").get<double>(), 43.75);
  EXPECT_DOUBLE_EQ(groups[1].at("average").at("kf").get<double>(), 10.5);
  EXPECT_DOUBLE_EQ(groups[1].at("average").at("kf-pci").get<double>(), 8.5);
  EXPECT_NEAR(groups[1].at("improvement_pct").at("kf-pci").get<double>(), 100.0 * 2.0 / 10.5, 1e-12);
  EXPECT_EQ(groups[2].at("outages"), 1);
  EXPECT_DOUBLE_EQ(groups[2].at("improvement_pct").at("kf-pci").get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(groups[3].at("average").at("kf").get<double>(), 15.0);

  const json lc = summarize(test::synthetic_results()).at("schemes").at("lc2d").at("by_visible_sats");
  ASSERT_EQ(lc.size(), 1u);
  EXPECT_EQ(lc[0].at("visible_sats"), 0);
  EXPECT_EQ(lc[0].at("outages"), 4);
  EXPECT_EQ(lc[0].at("durations_s"), json({60.0, 120.0}));
  EXPECT_EQ(lc[0].at("average").at("outages_scored"), 3);
}

TEST(RunSummary, GroupsByDurationAscending) {
  const json groups = summarize(test::synthetic_results()).at("schemes").at("lc2d").at("by_duration_s");
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].at("duration_s"), 60.0);
  EXPECT_EQ(groups[0].at("outages"), 2);
  EXPECT_EQ(groups[0].at("average").at("outages_scored"), 1);
  EXPECT_DOUBLE_EQ(groups[0].at("average").at("kf").get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(groups[0].at("improvement_pct").at("kf-pci").get<double>(), 25.0);
  EXPECT_EQ(groups[1].at("duration_s"), 120.0);
  EXPECT_DOUBLE_EQ(groups[1].at("average").at("kf").get<double>(), 25.0);
  EXPECT_DOUBLE_EQ(groups[1].at("average").at("kf-pci").get<double>(), 12.5);
  EXPECT_DOUBLE_EQ(groups[1].at("improvement_pct").at("kf-pci").get<double>(), 50.0);
}

TEST(RunSummary, MethodNotRunIsAbsentAndNothingIsComparedWithoutAnother) {
  RunResults r = test::synthetic_results();
  test::remove_method(r, "kf-pci");
  const json lc = summarize(r).at("schemes").at("lc2d");
  EXPECT_FALSE(lc.at("outages")[0].contains("kf-pci"));
  EXPECT_FALSE(lc.at("average").contains("kf-pci"));
  EXPECT_EQ(lc.at("improvement_pct"), json::object());
  // With the KF alone, every outage the KF scored counts (3 of 4: one has no KF sample).
  EXPECT_EQ(lc.at("average").at("outages_scored"), 3);
  EXPECT_DOUBLE_EQ(lc.at("average").at("kf").get<double>(), 62.0 / 3.0);
  EXPECT_EQ(lc.at("by_visible_sats")[0].at("improvement_pct"), json::object());
}

TEST(RunSummary, WithoutTheBaselineTheImprovementIsNull) {
  RunResults r = test::synthetic_results();
  test::remove_method(r, "kf");
  const json lc = summarize(r).at("schemes").at("lc2d");
  EXPECT_FALSE(lc.at("average").contains("kf"));
  EXPECT_EQ(lc.at("average").at("outages_scored"), 4);  // KF-PCI scored all four
  EXPECT_DOUBLE_EQ(lc.at("average").at("kf-pci").get<double>(), 42.0 / 4.0);
  EXPECT_TRUE(lc.at("improvement_pct").at("kf-pci").is_null());
  EXPECT_TRUE(lc.at("monte_carlo").at("improvement_pct").at("kf-pci").at("value").is_null());
}

TEST(RunSummary, NothingScoredGivesNulls) {
  RunResults r = test::synthetic_results();
  for (OutageResult& o : r.outages) test::method(o, "kf") = test::method_metrics("kf", std::nan(""), 0);
  const json tc = summarize(r).at("schemes").at("tc3d");
  EXPECT_EQ(tc.at("average").at("outages_scored"), 0);
  EXPECT_TRUE(tc.at("average").at("kf").is_null());
  EXPECT_TRUE(tc.at("average").at("kf-pci").is_null());
  EXPECT_TRUE(tc.at("improvement_pct").at("kf-pci").is_null());
}

TEST(RunSummary, SchemeWithoutOutagesIsListedEmpty) {
  RunResults r = test::synthetic_results();
  r.outages.resize(4);  // lc2d only
  const json tc = summarize(r).at("schemes").at("tc3d");
  EXPECT_TRUE(tc.at("outages").empty());
  EXPECT_TRUE(tc.at("by_visible_sats").empty());
  EXPECT_TRUE(tc.at("improvement_pct").at("kf-pci").is_null());
}

using test::data_error;

TEST(RunSummary, BadOrRepeatedMethodIdsAreDataErrorsNamingThem) {
  for (const char* bad : {"kf_pci", "KF", "kf-", "-kf", "kf--pci", "kf pci", "", "truth", "vehicle", "outages"}) {
    RunResults r = test::synthetic_results();
    r.methods = {"kf", bad};
    const std::string message = data_error([&] { summarize(r); });
    EXPECT_NE(message.find("'" + std::string(bad) + "' is not a method id"), std::string::npos) << message;
    EXPECT_NE(data_error([&] { outages_csv(r); }), "");
  }
  RunResults twice = test::synthetic_results();
  twice.methods = {"kf", "kf-pci", "kf"};
  EXPECT_NE(data_error([&] { summarize(twice); }).find("method 'kf' is listed twice"), std::string::npos);
  RunResults none = test::synthetic_results();
  none.methods.clear();
  EXPECT_NE(data_error([&] { summarize(none); }).find("no method"), std::string::npos);
  // Ids the format allows: digits, several words.
  RunResults fine = test::synthetic_three_method_results();
  fine.methods = {"kf", "kf-pci", "kf-oracle-azimuth2"};
  for (OutageResult& o : fine.outages) o.methods[2].method = "kf-oracle-azimuth2";
  for (Track& t : fine.tracks) {
    if (t.method == "kf-test") t.method = "kf-oracle-azimuth2";
  }
  EXPECT_NO_THROW(summarize(fine));
}

TEST(RunSummary, OutageMetricsMustFollowTheMethodsRun) {
  RunResults twice = test::synthetic_results();
  twice.outages[3].methods.push_back(twice.outages[3].methods[1]);
  EXPECT_NE(data_error([&] { summarize(twice); }).find("method 'kf-pci' twice"), std::string::npos);
  RunResults swapped = test::synthetic_results();
  std::swap(swapped.outages[3].methods[0], swapped.outages[3].methods[1]);
  EXPECT_NE(data_error([&] { summarize(swapped); }).find("out of RunResults.methods order"), std::string::npos);
  RunResults other = test::synthetic_results();
  other.outages[0].methods[1].method = "kf-other";
  EXPECT_NE(data_error([&] { outages_csv(other); }).find("'kf-other', which RunResults.methods does not list"),
            std::string::npos);
}

TEST(RunSummary, RejectsInconsistentResults) {
  RunResults scheme = test::synthetic_results();
  scheme.outages[0].scheme = "lc3d";
  try {
    summarize(scheme);
    FAIL() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("lc3d"), std::string::npos) << e.what();
  }
  RunResults not_run = test::synthetic_results();
  not_run.methods = {"kf"};
  EXPECT_THROW(summarize(not_run), DataError);  // outages still carry kf-pci metrics
  EXPECT_THROW(outages_csv(not_run), DataError);
}

TEST(RunSummary, Deterministic) {
  EXPECT_EQ(summarize(test::synthetic_results()).dump(2), summarize(test::synthetic_results()).dump(2));
  EXPECT_EQ(summarize(test::synthetic_monte_carlo_results()).dump(2),
            summarize(test::synthetic_monte_carlo_results()).dump(2));
}

// The keys of one `monte_carlo` group (the scheme's own object and each by_* entry).
void expect_group_keys(const json& g, const std::vector<std::string>& methods = {"kf", "kf-pci"}) {
  for (const char* key : {"outages", "outages_scored", "improvement_pct"}) {
    EXPECT_TRUE(g.contains(key)) << key << " in " << g.dump();
  }
  std::size_t compared = 0;
  for (const std::string& m : methods) {
    for (const char* key : {"n", "mean", "median", "p95", "sd", "ci95"}) {
      EXPECT_TRUE(g.at(m).contains(key)) << m << "." << key;
    }
    EXPECT_EQ(g.at(m).at("ci95").size(), 2u);
    if (m == "kf") continue;
    ++compared;
    const json& imp = g.at("improvement_pct").at(m);
    for (const char* key : {"value", "se", "ci95"}) EXPECT_TRUE(imp.contains(key)) << m << "." << key;
    EXPECT_EQ(imp.at("ci95").size(), 2u);
  }
  EXPECT_EQ(g.at("improvement_pct").size(), compared);
}

TEST(RunSummary, SingleRunHasMonteCarloStatisticsOfItsFleet) {
  const json lc = summarize(test::synthetic_results()).at("schemes").at("lc2d");
  const json& mc = lc.at("monte_carlo");
  expect_group_keys(mc);
  EXPECT_EQ(mc.at("runs"), 1);
  EXPECT_EQ(mc.at("outages"), 4);
  EXPECT_EQ(mc.at("outages_scored"), 3);
  // The same numbers as `average`, bit for bit: KF {20, 30, 12}, KF-PCI {10, 15, 9}.
  EXPECT_EQ(mc.at("kf").at("mean"), lc.at("average").at("kf"));
  EXPECT_EQ(mc.at("kf-pci").at("mean"), lc.at("average").at("kf-pci"));
  EXPECT_EQ(mc.at("improvement_pct").at("kf-pci").at("value"), lc.at("improvement_pct").at("kf-pci"));
  EXPECT_DOUBLE_EQ(mc.at("kf").at("median").get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(mc.at("kf").at("p95").get<double>(), 29.0);  // h = 1.9: 20 + 0.9 (30 - 20)
  EXPECT_DOUBLE_EQ(mc.at("kf").at("sd").get<double>(), std::sqrt((4.0 + 784.0 + 676.0) / 9.0 / 2.0));
  ASSERT_EQ(mc.at("by_run").size(), 1u);
  EXPECT_EQ(mc.at("by_run")[0].at("run"), 0);
}

TEST(RunSummary, MonteCarloStudyKeysAndNumbers) {
  const json s = summarize(test::synthetic_monte_carlo_results());
  EXPECT_EQ(s.at("runs"), 3);
  EXPECT_EQ(s.at("traffic_seeds"), json({1001, 1002, 1003}));
  ASSERT_EQ(s.at("failed_units").size(), 1u);
  EXPECT_EQ(s.at("failed_units")[0], json({{"run", 2},
                                           {"vehicle", test::kOddVehicle},
                                           {"traffic_seed", 1003},
                                           {"reason", "sensors threw: <bad \"fix\">, & more"}}));
  ASSERT_EQ(s.at("vehicles").size(), 5u);
  EXPECT_EQ(s.at("vehicles")[4].at("run"), 2);
  EXPECT_EQ(s.at("vehicles")[4].at("vehicle"), "veh1");

  const json& lc = s.at("schemes").at("lc2d");
  ASSERT_EQ(lc.at("outages").size(), 10u);
  EXPECT_EQ(lc.at("outages")[9].at("run"), 2);
  const json& mc = lc.at("monte_carlo");
  expect_group_keys(mc);
  EXPECT_EQ(mc.at("runs"), 3);
  EXPECT_EQ(mc.at("outages_scored"), 9);
  EXPECT_EQ(mc.at("kf").at("n"), 9);
  EXPECT_DOUBLE_EQ(mc.at("kf").at("mean").get<double>(), 184.0 / 9.0);
  EXPECT_DOUBLE_EQ(mc.at("kf").at("median").get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(mc.at("kf").at("p95").get<double>(), 36.0);
  EXPECT_DOUBLE_EQ(mc.at("kf").at("sd").get<double>(), std::sqrt(1006.0 / 9.0));
  const double half = 2.306004135 * std::sqrt(1006.0 / 9.0) / 3.0;  // t_{0.975,8} s / sqrt(9)
  EXPECT_NEAR(mc.at("kf").at("ci95")[0].get<double>(), 184.0 / 9.0 - half, 1e-8);
  EXPECT_NEAR(mc.at("kf").at("ci95")[1].get<double>(), 184.0 / 9.0 + half, 1e-8);
  EXPECT_DOUBLE_EQ(mc.at("kf-pci").at("p95").get<double>(), 18.0);
  EXPECT_DOUBLE_EQ(mc.at("improvement_pct").at("kf-pci").at("value").get<double>(), 50.0);
  EXPECT_NEAR(mc.at("improvement_pct").at("kf-pci").at("ci95")[0].get<double>(), 43.088117786361027, 1e-9);
  EXPECT_NEAR(mc.at("improvement_pct").at("kf-pci").at("ci95")[1].get<double>(), 56.072442119988904, 1e-9);
  // The existing average is the Monte Carlo mean.
  EXPECT_EQ(lc.at("average").at("kf"), mc.at("kf").at("mean"));

  const json& durations = mc.at("by_duration_s");
  ASSERT_EQ(durations.size(), 2u);
  expect_group_keys(durations[0]);
  EXPECT_EQ(durations[0].at("duration_s"), 60.0);
  EXPECT_EQ(durations[0].at("outages"), 5);
  EXPECT_EQ(durations[0].at("outages_scored"), 4);
  EXPECT_DOUBLE_EQ(durations[0].at("kf").at("p95").get<double>(), 13.7);
  EXPECT_EQ(durations[1].at("duration_s"), 120.0);
  EXPECT_DOUBLE_EQ(durations[1].at("kf").at("median").get<double>(), 26.0);
  const json& sats = mc.at("by_visible_sats");
  ASSERT_EQ(sats.size(), 1u);
  EXPECT_EQ(sats[0].at("visible_sats"), 0);
  const json& runs = mc.at("by_run");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[1].at("run"), 1);
  EXPECT_EQ(runs[1].at("outages"), 4);
  EXPECT_EQ(runs[1].at("average").at("outages_scored"), 3);
  EXPECT_DOUBLE_EQ(runs[1].at("average").at("kf").get<double>(), 64.0 / 3.0);
  EXPECT_DOUBLE_EQ(runs[2].at("improvement_pct").at("kf-pci").get<double>(), 50.0);

  // tc3d with 3 satellites: two outages, an unbounded interval is null; 1 value has no sd.
  const json& tc = s.at("schemes").at("tc3d").at("monte_carlo");
  ASSERT_EQ(tc.at("by_visible_sats").size(), 2u);
  const json& three = tc.at("by_visible_sats")[0];
  EXPECT_EQ(three.at("visible_sats"), 3);
  EXPECT_DOUBLE_EQ(three.at("improvement_pct").at("kf-pci").at("value").get<double>(), 50.0);
  EXPECT_EQ(three.at("improvement_pct").at("kf-pci").at("ci95"), json({nullptr, nullptr}));
  EXPECT_DOUBLE_EQ(three.at("improvement_pct").at("kf-pci").at("se").get<double>(), 12.5);
  EXPECT_EQ(s.dump().find("NaN"), std::string::npos);
}

TEST(RunSummary, MonteCarloWithOneMethodHasNoImprovement) {
  RunResults r = test::synthetic_monte_carlo_results();
  test::remove_method(r, "kf-pci");
  const json mc = summarize(r).at("schemes").at("lc2d").at("monte_carlo");
  expect_group_keys(mc, {"kf"});
  EXPECT_FALSE(mc.contains("kf-pci"));
  EXPECT_EQ(mc.at("improvement_pct"), json::object());
  EXPECT_EQ(mc.at("kf").at("n"), 9);
}

TEST(RunSummary, AThirdMethodHasItsKeysEverywhere) {
  const json s = summarize(test::synthetic_three_method_results());
  EXPECT_EQ(s.at("methods"), json({"kf", "kf-pci", "kf-test"}));
  const json& lc = s.at("schemes").at("lc2d");
  EXPECT_EQ(lc.at("outages")[0].at("kf-test"), json({{"rms_2d_m", 5.0},
                                                     {"max_2d_m", 7.5},
                                                     {"end_2d_m", 6.25},
                                                     {"start_2d_m", 0.0},
                                                     {"samples", 120},
                                                     {"updates", no_updates()}}));
  EXPECT_EQ(lc.at("average").at("outages_scored"), 3);
  EXPECT_DOUBLE_EQ(lc.at("average").at("kf").get<double>(), 62.0 / 3.0);  // unchanged by the third
  EXPECT_DOUBLE_EQ(lc.at("average").at("kf-test").get<double>(), 17.0 / 3.0);
  EXPECT_NEAR(lc.at("improvement_pct").at("kf-pci").get<double>(), 100.0 * 28.0 / 62.0, 1e-12);
  EXPECT_NEAR(lc.at("improvement_pct").at("kf-test").get<double>(), 100.0 * 45.0 / 62.0, 1e-12);
  EXPECT_EQ(lc.at("improvement_pct").size(), 2u);

  const json& tc = s.at("schemes").at("tc3d");
  EXPECT_DOUBLE_EQ(tc.at("average").at("kf-test").get<double>(), 57.0 / 12.0);
  EXPECT_NEAR(tc.at("improvement_pct").at("kf-test").get<double>(), 100.0 * 79.0 / 136.0, 1e-12);
  const json& three = tc.at("by_visible_sats")[0];
  EXPECT_DOUBLE_EQ(three.at("average").at("kf-test").get<double>(), 2.25);
  EXPECT_DOUBLE_EQ(three.at("improvement_pct").at("kf-test").get<double>(), 71.875);
  EXPECT_DOUBLE_EQ(tc.at("by_duration_s")[0].at("average").at("kf-test").get<double>(), 57.0 / 12.0);

  const json& mc = lc.at("monte_carlo");
  expect_group_keys(mc, {"kf", "kf-pci", "kf-test"});
  EXPECT_EQ(mc.at("kf-test").at("mean"), lc.at("average").at("kf-test"));
  EXPECT_EQ(mc.at("improvement_pct").at("kf-test").at("value"), lc.at("improvement_pct").at("kf-test"));
  expect_group_keys(mc.at("by_duration_s")[0], {"kf", "kf-pci", "kf-test"});
  EXPECT_EQ(mc.at("by_run")[0].at("improvement_pct").size(), 2u);
  EXPECT_EQ(s.dump().find("NaN"), std::string::npos);
}

TEST(RunSummary, RejectsRunNumbersOutsideTheStudy) {
  RunResults none = test::synthetic_monte_carlo_results();
  none.runs = 0;
  EXPECT_THROW(summarize(none), DataError);
  EXPECT_THROW(outages_csv(none), DataError);
  RunResults late = test::synthetic_monte_carlo_results();
  late.outages.back().run = 3;
  EXPECT_THROW(summarize(late), DataError);
  EXPECT_THROW(outages_csv(late), DataError);
}

// The update columns of a metrics row without any update record, then the PCI columns of a
// method without PCI (eleven empty cells).
const std::string kNoUpdates = ",0,0,0,,0,0,0," + std::string(15, ',');

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(OutagesCsv, OneRowPerOutageAndMethod) {
  RunResults r = test::synthetic_results();
  test::method(r.outages[1], "kf").max_2d_m = 0.1 + 0.2;  // needs all 17 significant digits
  const std::vector<std::string> rows = lines(outages_csv(r));
  ASSERT_EQ(rows.size(), 1u + 10u * 2u);
  EXPECT_EQ(
      rows[0],
      "run,scheme,vehicle,outage,start_s,duration_s,visible_sats,placed_by,method,rms_2d_m,max_2d_m,end_2d_m,"
      "start_2d_m,samples,before_fused,before_rejected,before_resets,before_nis_per_dof,during_fused,during_rejected,"
      "during_resets,during_nis_per_dof,pci_models_attempted,pci_models_fitted,pci_cascades,"
      "pci_training_samples,pci_training_span_s,pci_target_rms,pci_vaf_pct,pci_inputs_clamped,"
      "pci_corrections_applied,pci_corrections_guarded,pci_max_abs_correction,pci_models_gated,pci_validation_ratio,"
      "pci_reason,pci_training_emptied_s");
  EXPECT_EQ(rows[1], "0,lc2d,veh1,1,100,120,0,explicit,kf,20,30,25,0,120" + kNoUpdates);
  EXPECT_EQ(rows[2], "0,lc2d,veh1,1,100,120,0,explicit,kf-pci,10,15,12.5,0,120" + kNoUpdates);
  EXPECT_EQ(rows[3], "0,lc2d,veh1,2,400,120,0,high_speed,kf,30,0.30000000000000004,37.5,0,120" + kNoUpdates);
  // A quote in the vehicle id is doubled inside a quoted cell; NaN statistics are empty cells.
  EXPECT_EQ(rows[5], "0,lc2d,\"a<b&\"\"c\"\"\",1,200,60,0,turns,kf,,,,,0" + kNoUpdates);
  EXPECT_EQ(rows[6], "0,lc2d,\"a<b&\"\"c\"\"\",1,200,60,0,turns,kf-pci,8,12,10,0,60" + kNoUpdates);
  EXPECT_EQ(rows[9], "0,tc3d,veh1,1,100,60,3,explicit,kf,7,10.5,8.75,0,60" + kNoUpdates);
  EXPECT_EQ(rows[20], "0,tc3d,veh1,2,400,60,2,high_speed,kf-pci,8,12,10,0,60" + kNoUpdates);
}

TEST(OutagesCsv, OnlyTheMethodsRun) {
  RunResults r = test::synthetic_results();
  test::remove_method(r, "kf");
  const std::vector<std::string> rows = lines(outages_csv(r));
  ASSERT_EQ(rows.size(), 11u);
  EXPECT_EQ(rows[1], "0,lc2d,veh1,1,100,120,0,explicit,kf-pci,10,15,12.5,0,120" + kNoUpdates);
}

TEST(OutagesCsv, AThirdMethodHasItsRowsInTheMethodsOrder) {
  RunResults r = test::synthetic_three_method_results();
  // A method missing from an outage still has its row, without statistics.
  r.outages[9].methods.pop_back();
  const std::vector<std::string> rows = lines(outages_csv(r));
  ASSERT_EQ(rows.size(), 1u + 10u * 3u);
  EXPECT_EQ(rows[1], "0,lc2d,veh1,1,100,120,0,explicit,kf,20,30,25,0,120" + kNoUpdates);
  EXPECT_EQ(rows[2], "0,lc2d,veh1,1,100,120,0,explicit,kf-pci,10,15,12.5,0,120" + kNoUpdates);
  EXPECT_EQ(rows[3], "0,lc2d,veh1,1,100,120,0,explicit,kf-test,5,7.5,6.25,0,120" + kNoUpdates);
  EXPECT_EQ(rows[9], "0,lc2d,\"a<b&\"\"c\"\"\",1,200,60,0,turns,kf-test,4,6,5,0,60" + kNoUpdates);
  EXPECT_EQ(rows[30], "0,tc3d,veh1,2,400,60,2,high_speed,kf-test,,,,,0" + kNoUpdates);
}

TEST(OutagesCsv, EveryRowCarriesItsRun) {
  const std::vector<std::string> rows = lines(outages_csv(test::synthetic_monte_carlo_results()));
  ASSERT_EQ(rows.size(), 1u + 14u * 2u);
  EXPECT_EQ(rows[0].substr(0, 4), "run,");
  EXPECT_EQ(rows[1], "0,lc2d,veh1,1,100,60,0,explicit,kf,10,15,12.5,0,60" + kNoUpdates);
  EXPECT_EQ(rows[9], "1,lc2d,veh1,1,100,60,0,explicit,kf,14,21,17.5,0,60" + kNoUpdates);
  EXPECT_EQ(rows[13], "1,lc2d,\"a<b&\"\"c\"\"\",1,200,60,0,explicit,kf,,,,,0" + kNoUpdates);
  EXPECT_EQ(rows[20], "2,lc2d,veh1,2,400,120,0,high_speed,kf-pci,20,30,25,0,120" + kNoUpdates);
  EXPECT_EQ(rows[28], "1,tc3d,veh1,1,100,60,0,explicit,kf-pci,16,24,20,0,60" + kNoUpdates);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const char run = rows[i][0];
    EXPECT_TRUE(run == '0' || run == '1' || run == '2') << rows[i];
    EXPECT_EQ(rows[i][1], ',') << rows[i];
  }
}

}  // namespace
}  // namespace sumonav::results
