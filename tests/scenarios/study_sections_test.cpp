// The scenario's study sections (outages windows with visible lists, auto outages, nav,
// outputs): each key read and converted, and a table of bad scenarios through
// `sumonav validate`, each exiting 2 with file:line:column and the key.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "scenario_yaml_fixture.hpp"
#include "sumonav/sim/streaming_drive.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sim/filter_tuning.hpp"

namespace sumonav::scenarios {
namespace {

namespace fs = std::filesystem;

using fixture::kingston_sumocfg;

// Lines 1-6; a test's YAML follows from line 7.
std::string base(const std::string& duration = "1000") { return fixture::scenario_start("study", duration); }

class StudySections : public fixture::ScenarioYamlTest {
 protected:
  StudySections() : ScenarioYamlTest("sumonav_study_") {}
};

TEST_F(StudySections, ReadsEveryKeyOfOutagesNavAndOutputs) {
  const Scenario s = load_scenario(write(
      base("2000") +
      "sensors:\n  imu: {preset: adi-mems, rate_hz: 100}\n"
      "gnss: {rate_hz: 2}\n"
      "outages:\n"
      "  - {start_s: 900, duration_s: 60, visible: [3, 2, 1, 0], selection: random}\n"
      "  - {start_s: 300, duration_s: 120, visible: 0}\n"
      "  - {auto: {count: 4, duration_s: 60, min_gap_s: 30, earliest_s: 200, where: [high_speed, stops],"
      " visible: [2, 0], selection: random}}\n"
      "  - {auto: {count: 1}}\n"
      "  - {zone: plaza, polygon: [[0, 0], [10, 0], [10, 10]], visible: 1}\n"
      "nav:\n"
      "  schemes: [tc3d, lc2d]\n"
      "  methods: [kf-pci]\n"
      "  output_rate_hz: 20\n"
      "  start_speed_mps: 2.5\n"
      "  pci: {memory: 7, degree: 2, order: 3, max_cascades: 5, max_candidates: 50, max_rejections: 9,\n"
      "        window_s: 200, min_training_s: 30, min_speed_mps: 1.5, inputs: [kf_azimuth_correction, gyro_rate],\n"
      "        refit: periodic, refit_period_s: 45, acceptance: paper, paper_factor: 6}\n"
      "  tc3d_pci: {memory: 3, degree: 2, order: 1, max_cascades: 4, max_candidates: 40, max_rejections: 11,\n"
      "             acceptance: chi-square, alpha: 0.01,\n"
      "             window_s: 250, min_samples: 20, gap_reset_s: 3, inputs: [elevation, predicted_range],\n"
      "             max_abs_correction_m: 25}\n"
      "outputs: {dir: out/runs, report: false, sqlite: no, tracks: true, track_rate_hz: 0.5, nav_csv: true}\n"));
  // Explicit outages, sorted by start.
  ASSERT_EQ(s.outages.size(), 2u);
  EXPECT_EQ(s.outages[0].start_s, 300.0);
  EXPECT_EQ(s.outages[0].duration_s, 120.0);
  EXPECT_EQ(s.outages[0].visible, (std::vector<int>{0}));
  EXPECT_EQ(s.outages[0].selection, sensors::OutageSelection::highest_elevation);
  EXPECT_EQ(s.outages[1].start_s, 900.0);
  EXPECT_EQ(s.outages[1].visible, (std::vector<int>{3, 2, 1, 0}));
  EXPECT_EQ(s.outages[1].selection, sensors::OutageSelection::random);
  // Auto outages, given and defaulted.
  ASSERT_EQ(s.auto_outages.size(), 2u);
  const AutoOutages& a = s.auto_outages[0];
  EXPECT_EQ(a.count, 4);
  EXPECT_EQ(a.duration_s, 60.0);
  EXPECT_EQ(a.min_gap_s, 30.0);
  EXPECT_EQ(a.earliest_s, 200.0);
  EXPECT_EQ(a.where, (std::vector<DriveCondition>{DriveCondition::high_speed, DriveCondition::stops}));
  EXPECT_EQ(a.visible, (std::vector<int>{2, 0}));
  EXPECT_EQ(a.selection, sensors::OutageSelection::random);
  const AutoOutages defaults;
  EXPECT_EQ(s.auto_outages[1].count, 1);
  EXPECT_EQ(s.auto_outages[1].duration_s, defaults.duration_s);
  EXPECT_EQ(s.auto_outages[1].min_gap_s, defaults.min_gap_s);
  EXPECT_EQ(s.auto_outages[1].earliest_s, defaults.earliest_s);
  EXPECT_TRUE(s.auto_outages[1].where.empty());
  EXPECT_EQ(s.auto_outages[1].visible, (std::vector<int>{0}));
  // Zones still go to the receiver.
  ASSERT_EQ(s.outage_zones.size(), 1u);
  EXPECT_EQ(s.outage_zones[0].name, "plaza");
  EXPECT_EQ(s.outage_zones[0].visible, 1);
  // nav
  EXPECT_EQ(s.nav.schemes, (std::vector<nav::Scheme>{nav::Scheme::tc3d, nav::Scheme::lc2d}));
  EXPECT_EQ(s.nav.methods, (std::vector<std::string>{"kf-pci"}));
  EXPECT_EQ(s.nav.output_rate_hz, 20.0);
  EXPECT_EQ(s.nav.start_speed_mps, 2.5);
  const nav::PciAidingConfig& lc = s.nav.filters.lc2d_pci;
  EXPECT_EQ(lc.fit.max_lag, 7);
  EXPECT_EQ(lc.fit.degree, 2);
  EXPECT_EQ(lc.fit.max_order, 3);
  EXPECT_EQ(lc.fit.max_cascades, 5);
  EXPECT_EQ(lc.fit.max_candidates, 50);
  EXPECT_EQ(lc.fit.max_consecutive_rejections, 9);
  EXPECT_EQ(lc.window_s, 200.0);
  EXPECT_EQ(lc.min_training_s, 30.0);
  EXPECT_EQ(lc.min_speed_mps, 1.5);
  EXPECT_EQ(lc.inputs,
            (std::vector<nav::LcPciInput>{nav::LcPciInput::kf_azimuth_correction, nav::LcPciInput::gyro_rate}));
  EXPECT_EQ(lc.refit, nav::LcPciRefit::periodic);
  EXPECT_EQ(lc.refit_period_s, 45.0);
  EXPECT_EQ(lc.fit.acceptance, pci::Acceptance::paper);
  EXPECT_EQ(lc.fit.paper_factor, 6.0);
  EXPECT_EQ(lc.sample_interval_s, 0.5);  // follows gnss.rate_hz
  const nav::Tc3dKfPciConfig& tc = s.nav.filters.tc3d;
  EXPECT_EQ(tc.fit.max_lag, 3);
  EXPECT_EQ(tc.fit.degree, 2);
  EXPECT_EQ(tc.fit.max_order, 1);
  EXPECT_EQ(tc.fit.max_cascades, 4);
  EXPECT_EQ(tc.fit.max_candidates, 40);
  EXPECT_EQ(tc.fit.max_consecutive_rejections, 11);
  EXPECT_EQ(tc.fit.acceptance, pci::Acceptance::chi_square);
  EXPECT_EQ(tc.fit.alpha, 0.01);
  EXPECT_EQ(tc.window_s, 250.0);
  EXPECT_EQ(tc.min_samples, 20);
  EXPECT_EQ(tc.gap_reset_s, 3.0);
  EXPECT_EQ(tc.inputs, nav::kPciInputElevation | nav::kPciInputPredictedRange);
  EXPECT_EQ(tc.max_abs_correction_m, 25.0);
  // outputs; the folder is the scenario's folder's, and need not exist.
  EXPECT_EQ(s.outputs.dir, (dir_ / "out" / "runs").lexically_normal().string());
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  EXPECT_FALSE(s.outputs.report);
  EXPECT_FALSE(s.outputs.sqlite);
  EXPECT_TRUE(s.outputs.tracks);
  EXPECT_EQ(s.outputs.track_rate_hz, 0.5);
  EXPECT_TRUE(s.outputs.nav_csv);
}

TEST_F(StudySections, DefaultsWithoutTheSections) {
  const Scenario s = load_scenario(write(base()));
  const NavSettings nav_defaults;
  const OutputSettings out_defaults;
  EXPECT_TRUE(s.outages.empty());
  EXPECT_TRUE(s.auto_outages.empty());
  EXPECT_EQ(s.nav.schemes, nav_defaults.schemes);
  EXPECT_EQ(s.nav.methods, nav_defaults.methods);
  EXPECT_EQ(s.nav.output_rate_hz, nav_defaults.output_rate_hz);
  EXPECT_EQ(s.nav.filters.lc2d_pci.fit.max_lag, nav_defaults.filters.lc2d_pci.fit.max_lag);
  EXPECT_EQ(s.outputs.dir, out_defaults.dir);
  EXPECT_EQ(s.outputs.report, out_defaults.report);
  EXPECT_EQ(s.outputs.nav_csv, out_defaults.nav_csv);
  // A single scheme or method may be given as a bare name.
  const Scenario one = load_scenario(write(base() + "nav: {schemes: tc3d, methods: kf}\n"));
  EXPECT_EQ(one.nav.schemes, (std::vector<nav::Scheme>{nav::Scheme::tc3d}));
  EXPECT_EQ(one.nav.methods, (std::vector<std::string>{"kf"}));
  EXPECT_EQ(s.monte_carlo.runs, 1);
  EXPECT_EQ(s.monte_carlo.traffic_seeds, 1);
}

TEST_F(StudySections, FilterTuningFollowsTheSensorsAndNavOverridesSingleKeys) {
  // No nav section: the filters' terms come from the IMU and odometer configured.
  const Scenario adi = load_scenario(write(base()));
  EXPECT_EQ(adi.nav.filters.lc2d_filter.gyro_bias_initial_sigma_radps,
            sim::lc2d_tuning(adi.sensors.imu, adi.sensors.odometer).gyro_bias_initial_sigma_radps);
  const Scenario hg = load_scenario(write(base() + "sensors: {imu: {preset: hg1700}}\n"));
  EXPECT_LT(hg.nav.filters.lc2d_filter.gyro_bias_initial_sigma_radps,
            0.01 * adi.nav.filters.lc2d_filter.gyro_bias_initial_sigma_radps);
  EXPECT_EQ(hg.nav.filters.tc3d.filter.gyro_arw_radps_sqrthz,
            sim::tc3d_tuning(hg.sensors.imu, hg.sensors.odometer).gyro_arw_radps_sqrthz);
  // Overrides, in user units, over that tuning; the rest stays derived.
  const Scenario o = load_scenario(
      write(base() + "nav:\n  lc2d:\n    gyro_bias_model: gauss_markov\n    gyro: {bias_gm_sigma_deg_h: 72, "
                     "bias_gm_tau_s: 600}\n  tc3d: {gnss: {elevation_mask_deg: 15}, odometer: {diff_window: 5}}\n"));
  const nav::Lc2dConfig& lc = o.nav.filters.lc2d_filter;
  EXPECT_EQ(lc.gyro_bias_model, nav::GyroBiasModel::gauss_markov);
  EXPECT_NEAR(lc.gyro_bias_gm_sigma_radps, 72.0 * units::kDegToRad / 3600.0, 1e-15);
  EXPECT_EQ(lc.gyro_bias_gm_tau_s, 600.0);
  EXPECT_EQ(lc.gyro_arw_radpsqrts, adi.nav.filters.lc2d_filter.gyro_arw_radpsqrts);
  EXPECT_NEAR(o.nav.filters.tc3d.filter.elevation_mask_rad, 15.0 * units::kDegToRad, 1e-15);
  EXPECT_EQ(o.nav.filters.tc3d.filter.odo_diff_window, 5);
  // Bad keys and values name the place and the key.
  const std::string model = error_of(base() + "nav:\n  lc2d: {gyro_bias_model: decaying}\n");
  EXPECT_NE(model.find("s.yaml:8:27"), std::string::npos) << model;
  EXPECT_NE(model.find("unknown key 'decaying' in the gyro bias models"), std::string::npos) << model;
  const std::string key = error_of(base() + "nav:\n  lc2d: {gyro: {arw_deg_rt: 1}}\n");
  EXPECT_NE(key.find("did you mean 'gyro.arw_deg_rt_h'"), std::string::npos) << key;
  const std::string range = error_of(base() + "nav:\n  tc3d: {gnss: {elevation_mask_deg: 95}}\n");
  EXPECT_NE(range.find("gnss.elevation_mask_deg"), std::string::npos) << range;
  const std::string integer = error_of(base() + "nav:\n  lc2d: {reset: {after_rejections: 2.5}}\n");
  EXPECT_NE(integer.find("reset.after_rejections"), std::string::npos) << integer;
}

TEST_F(StudySections, ReadsMonteCarlo) {
  const Scenario s = load_scenario(write(base() + "monte_carlo: {runs: 200, traffic_seeds: 5}\n"));
  EXPECT_EQ(s.monte_carlo.runs, 200);
  EXPECT_EQ(s.monte_carlo.traffic_seeds, 5);
  const Scenario runs_only = load_scenario(write(base() + "monte_carlo:\n  runs: 3\n"));
  EXPECT_EQ(runs_only.monte_carlo.runs, 3);
  EXPECT_EQ(runs_only.monte_carlo.traffic_seeds, 1);
}

TEST_F(StudySections, ReadsTheAblationAndNamesWhatIsWrongWithIt) {
  const Scenario s = load_scenario(write(base() + "study:\n  ablation: [turn_on, gnss, odometer]\n"));
  EXPECT_EQ(s.study.ablation,
            (std::vector<sensors::ErrorSource>{sensors::ErrorSource::turn_on, sensors::ErrorSource::gnss,
                                               sensors::ErrorSource::odometer}));
  EXPECT_TRUE(load_scenario(write(base())).study.ablation.empty());
  const std::string unknown = error_of(base() + "study:\n  ablation: [turn_on, turn-on]\n");
  EXPECT_NE(unknown.find("s.yaml:8:23"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean 'turn_on'"), std::string::npos) << unknown;
  const std::string twice = error_of(base() + "study:\n  ablation: [arw, vrw, arw]\n");
  EXPECT_NE(twice.find("lists 'arw' twice"), std::string::npos) << twice;
  const std::string one = error_of(base() + "study:\n  ablation: [arw]\n");
  EXPECT_NE(one.find("at least two error sources"), std::string::npos) << one;
  EXPECT_NE(one.find("bias_instability, arw, vrw"), std::string::npos) << one;  // the known names
  const std::string key = error_of(base() + "study:\n  ablations: [arw, vrw]\n");
  EXPECT_NE(key.find("did you mean 'ablation'"), std::string::npos) << key;
}

TEST_F(StudySections, ReadsTruthStreamingAndRefusesWhatAStreamingDriveCannotDo) {
  const Scenario s = load_scenario(write(base() + "truth: {streaming: true, lookahead_m: 60}\n"
                                                  "outages:\n  - {start_s: 100, duration_s: 60, visible: 0}\n"));
  EXPECT_TRUE(s.truth_streaming);
  EXPECT_EQ(s.truth_lookahead_m, 60.0);
  const Scenario off = load_scenario(write(base()));
  EXPECT_FALSE(off.truth_streaming);
  EXPECT_EQ(off.truth_lookahead_m, sim::StreamingDrive::kDefaultLookaheadM);
  const std::string with_auto =
      error_of(base() + "truth: {streaming: true}\noutages:\n  - {auto: {count: 1, duration_s: 60}}\n");
  EXPECT_NE(with_auto.find("s.yaml:9:"), std::string::npos) << with_auto;
  EXPECT_NE(with_auto.find("auto-placed outages"), std::string::npos) << with_auto;
  const std::string with_nav_csv = error_of(base() + "truth: {streaming: true}\noutputs: {nav_csv: true}\n");
  EXPECT_NE(with_nav_csv.find("s.yaml:7:"), std::string::npos) << with_nav_csv;
  EXPECT_NE(with_nav_csv.find("outputs.nav_csv"), std::string::npos) << with_nav_csv;
  const std::string with_ablation = error_of(base() + "truth: {streaming: true}\nstudy: {ablation: [arw, vrw]}\n");
  EXPECT_NE(with_ablation.find("study.ablation"), std::string::npos) << with_ablation;
  const std::string bad = error_of(base() + "truth: {streaming: yes-please}\n");
  EXPECT_NE(bad.find("streaming"), std::string::npos) << bad;
  const std::string off_grid = error_of(base() + "truth: {streaming: true}\ngnss: {rate_hz: 3}\n");
  EXPECT_NE(off_grid.find("s.yaml:7:"), std::string::npos) << off_grid;
  EXPECT_NE(off_grid.find("GNSS interval (0.333333"), std::string::npos) << off_grid;
  EXPECT_NE(error_of(base() + "truth: {streaming: true}\nsensors: {imu: {preset: adi-mems, rate_hz: 64}}\n")
                .find("whole numbers of IMU intervals"),
            std::string::npos);
  const std::string far = error_of(base() + "truth: {streaming: true, lookahead_m: 5000}\n");
  EXPECT_NE(far.find("lookahead_m"), std::string::npos) << far;
}

TEST_F(StudySections, AdjacentWindowsAndAnAutoSpecThatJustFitsAreAccepted) {
  // [100, 160) then [160, 220): touching, not overlapping.
  const Scenario s =
      load_scenario(write(base() + "outages:\n"
                                   "  - {start_s: 160, duration_s: 60, visible: 0}\n"
                                   "  - {start_s: 100, duration_s: 60, visible: 0}\n"
                                   // 300 + 4 x 100 + 3 x 100 = 1000 = duration_s
                                   "  - {auto: {count: 4, duration_s: 100, min_gap_s: 100, earliest_s: 300}}\n"));
  ASSERT_EQ(s.outages.size(), 2u);
  EXPECT_EQ(s.outages[0].start_s, 100.0);
  EXPECT_EQ(s.outages[1].start_s, 160.0);
}

TEST_F(StudySections, NavValidateErrorsComeBackAtTheScenarioKey) {
  // min_training_s > window_s is PciAidingConfig's cross-field check.
  const std::string lc = error_of(base() + "nav:\n  pci:\n    window_s: 100\n    min_training_s: 200\n");
  EXPECT_NE(lc.find("s.yaml:10:21"), std::string::npos) << lc;
  EXPECT_NE(lc.find("nav.pci.min_training_s"), std::string::npos) << lc;
  // The TC KF-PCI needs min_samples >= memory + degree + 2, in the scenario's names.
  const std::string tc = error_of(base() + "nav:\n  tc3d_pci:\n    memory: 100\n");
  EXPECT_NE(tc.find("s.yaml:9:5"), std::string::npos) << tc;
  EXPECT_NE(tc.find("nav.tc3d_pci.min_samples"), std::string::npos) << tc;
  EXPECT_NE(tc.find("memory + degree + 2"), std::string::npos) << tc;
  const std::string dup = error_of(base() + "nav:\n  methods: [kf, kf]\n");
  EXPECT_NE(dup.find("s.yaml:8:17"), std::string::npos) << dup;
  EXPECT_NE(dup.find("lists 'kf' twice"), std::string::npos) << dup;
  const std::string input = error_of(base() + "nav:\n  pci: {inputs: [gyro_rat]}\n");
  EXPECT_NE(input.find("did you mean 'gyro_rate'"), std::string::npos) << input;
  const std::string acceptance = error_of(base() + "nav:\n  tc3d_pci: {acceptance: chi_square}\n");
  EXPECT_NE(acceptance.find("did you mean 'chi-square'"), std::string::npos) << acceptance;
  const std::string refit = error_of(base() + "nav:\n  pci: {refit: sometimes}\n");
  EXPECT_NE(refit.find("unknown key 'sometimes' in nav.pci.refit"), std::string::npos) << refit;
  const std::string empty = error_of(base() + "nav:\n  schemes: []\n");
  EXPECT_NE(empty.find("'schemes' must not be empty"), std::string::npos) << empty;
}

// The KF-PCI targets' keys: the LC target with its pseudo-outage block (horizon defaulted to
// the longest outage scheduled), the hold-out gate, the TC target, and sensors.errors.
TEST_F(StudySections, ReadsTheKfPciTargetsAndTheErrorSourcesThatAct) {
  const Scenario s = load_scenario(
      write(base() +
            "outages:\n  - {start_s: 100, duration_s: 60, visible: 0}\n"
            "  - {auto: {count: 2, duration_s: 90, min_gap_s: 60, earliest_s: 300}}\n"
            "nav:\n  pci:\n    target: pseudo_outage\n    pseudo_outage: {every_s: 5, reference: course}\n"
            "    inputs: [time_since_outage, bias_integral, heading_change, abs_heading_change, imu_temperature,\n"
            "             temperature_change, temperature_integral]\n"
            "    validation_s: 45\n    validation_max_ratio: 0.6\n"
            "  tc3d_pci: {target: prior_residual}\n"));
  const nav::PciAidingConfig& lc = s.nav.filters.lc2d_pci;
  EXPECT_EQ(lc.target, nav::LcPciTarget::pseudo_outage);
  EXPECT_EQ(lc.pseudo_outage.every_s, 5.0);
  EXPECT_EQ(lc.pseudo_outage.horizon_s, 90.0);  // the longest outage
  EXPECT_EQ(lc.pseudo_outage.reference, nav::PseudoOutageReference::course);
  EXPECT_EQ(lc.inputs.size(), 7u);
  EXPECT_EQ(lc.inputs.back(), nav::LcPciInput::temperature_integral);
  EXPECT_EQ(lc.validation_s, 45.0);
  EXPECT_EQ(lc.validation_max_ratio, 0.6);
  EXPECT_EQ(s.nav.filters.tc3d.target, nav::Tc3dPciTarget::prior_residual);
  EXPECT_FALSE(s.sensors.errors.has_value());
  const Scenario given =
      load_scenario(write(base() + "nav:\n  pci: {target: pseudo_outage, pseudo_outage: {horizon_s: 30}}\n"));
  EXPECT_EQ(given.nav.filters.lc2d_pci.pseudo_outage.horizon_s, 30.0);

  const Scenario only = load_scenario(write(base() + "sensors:\n  errors: [temperature, gnss]\n"));
  ASSERT_TRUE(only.sensors.errors.has_value());
  EXPECT_TRUE(only.sensors.imu.errors.temperature);
  EXPECT_FALSE(only.sensors.imu.errors.arw);
  EXPECT_FALSE(only.sensors.imu.errors.turn_on);
  EXPECT_FALSE(only.sensors.odometer.errors_enabled);
  EXPECT_TRUE(only.gnss.receiver.errors_enabled);
  // The filters keep the tuning of the sensors configured.
  EXPECT_EQ(only.nav.filters.lc2d_filter.gyro_arw_radpsqrts,
            sim::lc2d_tuning(only.sensors.imu, only.sensors.odometer).gyro_arw_radpsqrts);

  const std::string no_horizon = error_of(base() + "nav:\n  pci: {target: pseudo_outage}\n");
  EXPECT_NE(no_horizon.find("horizon_s"), std::string::npos) << no_horizon;
  EXPECT_NE(no_horizon.find("no outage length to take it from"), std::string::npos) << no_horizon;
  const std::string target = error_of(base() + "nav:\n  pci: {target: pseudo}\n");
  EXPECT_NE(target.find("unknown key 'pseudo' in nav.pci.target"), std::string::npos) << target;
  const std::string twice = error_of(base() + "sensors:\n  errors: [arw, arw]\n");
  EXPECT_NE(twice.find("lists 'arw' twice"), std::string::npos) << twice;
  const std::string source = error_of(base() + "sensors:\n  errors: [temprature]\n");
  EXPECT_NE(source.find("did you mean 'temperature'"), std::string::npos) << source;
  const std::string both = error_of(base() + "sensors:\n  errors: [arw]\ngnss:\n  errors: true\n");
  EXPECT_NE(both.find("give the GNSS errors in one place"), std::string::npos) << both;
}

// `sumonav sensors` applies one satellite count per window inside the receiver; study
// variants and auto outages are for `sumonav run`.
TEST_F(StudySections, SensorsRefusesStudyVariantsAndAutoOutages) {
  const std::string grid = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";
  const std::string head = "name: g\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 200\ntraffic:\n  sumocfg: " + grid +
                           "\n  equipped: {vehicles: [probe2]}\n";
  const std::string out = (dir_ / "out").string();
  test::CommandResult r = test::sumonav(
      "sensors " + write(head + "outages:\n  - {start_s: 10, duration_s: 20, visible: [2, 0]}\n") + " --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("s.yaml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sumonav run"), std::string::npos) << r.output;
  r = test::sumonav("sensors " + write(head + "outages:\n  - {auto: {count: 1, duration_s: 10, earliest_s: 0}}\n") +
                    " --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("sumonav run"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(StudySections, ValidatePrintsTheResolvedScenario) {
  const test::CommandResult r =
      test::sumonav("validate " + write(base() + "outages:\n"
                                                 "  - {start_s: 100, duration_s: 60, visible: [3, 0]}\n"
                                                 "  - {auto: {count: 2, duration_s: 60, where: [turns]}}\n"
                                                 "nav: {schemes: [lc2d, tc3d], methods: [kf, kf-pci]}\n"
                                                 "outputs: {nav_csv: true}\n"));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* expected :
       {"scenario 'study'", "1000 s", "kingston.sumocfg", "rmc-downtown-loop", "schemes lc2d, tc3d",
        "methods kf, kf-pci", "1 explicit, 1 auto entry", "visible [3, 0]", "auto: 2 x 60 s", "turns", "nav csv yes"}) {
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
  }
}

struct BadScenario {
  const char* name;
  std::string yaml;      ///< the whole file
  std::string location;  ///< "s.yaml:L:C" expected in the message
  std::string message;   ///< a piece of the message (the key and the problem)
};

class StudySectionsBad : public StudySections, public ::testing::WithParamInterface<BadScenario> {};

TEST_P(StudySectionsBad, ValidateExitsTwoWithLocationAndKey) {
  const BadScenario& b = GetParam();
  const test::CommandResult r = test::sumonav("validate " + write(b.yaml));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(b.location + ":"), std::string::npos) << "expected " << b.location << " in\n" << r.output;
  EXPECT_NE(r.output.find(b.message), std::string::npos) << "expected '" << b.message << "' in\n" << r.output;
}

// The same files through `sumonav run`: exit 2 with the same message, and no run folder (not
// even an empty or staging one) beside the scenario.
TEST_P(StudySectionsBad, RunExitsTwoAndLeavesNoFolder) {
  const BadScenario& b = GetParam();
  const std::string out = (dir_ / "run").string();
  const test::CommandResult r = test::sumonav("run " + write(b.yaml) + " --quiet --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(b.message), std::string::npos) << "expected '" << b.message << "' in\n" << r.output;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir_)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"s.yaml"}) << "the run left files behind";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

INSTANTIATE_TEST_SUITE_P(
    Table, StudySectionsBad,
    ::testing::Values(
        BadScenario{"BrokenYaml", base() + "outages: [{start_s: 10\n", "s.yaml:8:1", "not valid YAML"},
        BadScenario{"UnknownTopLevelKey", base() + "navv: {schemes: [lc2d]}\n", "s.yaml:7:1",
                    "unknown key 'navv' in the scenario; did you mean 'nav'?"},
        BadScenario{"UnknownNestedKey", base() + "nav:\n  pci:\n    memroy: 7\n", "s.yaml:9:5",
                    "unknown key 'memroy' in nav.pci; did you mean 'memory'?"},
        BadScenario{"TextForANumber", base() + "nav:\n  output_rate_hz: fast\n", "s.yaml:8:19",
                    "'output_rate_hz' must be a number, got 'fast'"},
        BadScenario{"NegativeDuration", base("-5"), "s.yaml:3:13", "'duration_s' must be in"},
        BadScenario{"OutagePastTheEnd", base() + "outages:\n  - {start_s: 950, duration_s: 100, visible: 0}\n",
                    "s.yaml:8:32", "lasting 100 s ends after the scenario's duration_s = 1000 s"},
        BadScenario{"OverlappingOutages",
                    base() + "outages:\n  - {start_s: 100, duration_s: 60, visible: 0}\n"
                             "  - {start_s: 140, duration_s: 60, visible: 0}\n",
                    "s.yaml:9:5", "the outage window at 140 s overlaps the window at 100 s lasting 60 s ("},
        BadScenario{"VisibleAboveTheConstellation",
                    base() + "outages:\n  - {start_s: 10, duration_s: 20, visible: [3, 40]}\n", "s.yaml:8:48",
                    "'visible' = 40 is more than the constellation's"},
        BadScenario{"RepeatedVisibleCount", base() + "outages:\n  - {start_s: 10, duration_s: 20, visible: [2, 2]}\n",
                    "s.yaml:8:48", "'visible' lists 2 twice"},
        BadScenario{"MissingNetFile", replaced(base(), "  sumocfg: " + kingston_sumocfg(), "  net: no-such.net.xml"),
                    "s.yaml:5:8", "'net': file 'no-such.net.xml'"},
        BadScenario{"UnknownImuPreset", base() + "sensors:\n  imu: {preset: adi-mem}\n", "s.yaml:8:17",
                    "unknown key 'adi-mem' in the IMU presets; did you mean 'adi-mems'?"},
        BadScenario{"UnknownScheme", base() + "nav:\n  schemes: [lc2d, tc2d]\n", "s.yaml:8:19",
                    "unknown key 'tc2d' in nav.schemes; did you mean"},
        BadScenario{"UnknownAutoCondition",
                    base() + "outages:\n  - auto:\n      count: 2\n      where: [high_speed, stop]\n", "s.yaml:10:27",
                    "unknown key 'stop' in the drive conditions of 'where'; did you mean 'stops'?"},
        BadScenario{"AutoOutagesThatDoNotFit",
                    base() + "outages:\n  - {auto: {count: 8, duration_s: 120, min_gap_s: 60, earliest_s: 300}}\n",
                    "s.yaml:8:20",
                    "8 auto outages of 120 s, 60 s apart, from earliest_s = 300 s need 1680 s, more than the "
                    "scenario's duration_s = 1000 s: at most 4 fit"},
        BadScenario{"AutoCountOutOfRange", base() + "outages:\n  - {auto: {count: 0}}\n", "s.yaml:8:20",
                    "'count' must be in 1..1000"},
        BadScenario{"OutputRateAboveTheImuRate",
                    base() + "sensors:\n  imu: {rate_hz: 50}\nnav:\n  output_rate_hz: 100\n", "s.yaml:10:19",
                    "'output_rate_hz' = 100 Hz is above the IMU rate of 50 Hz"},
        BadScenario{"ImuRateBelowTheDefaultOutputRate", base() + "sensors:\n  imu: {rate_hz: 5}\n", "s.yaml:8:18",
                    "the IMU rate of 5 Hz is below the default nav.output_rate_hz of 10 Hz"},
        BadScenario{"TrackRateOutOfRange", base() + "outputs: {track_rate_hz: 500}\n", "s.yaml:7:26",
                    "'track_rate_hz' must be in [0.01, 100]"},
        BadScenario{"TextForABoolean", base() + "outputs:\n  report: maybe\n", "s.yaml:8:11",
                    "'report' must be true or false, got 'maybe'"},
        BadScenario{"NoRuns", base() + "monte_carlo: {runs: 0}\n", "s.yaml:7:21", "'runs' must be in 1..1000000"},
        BadScenario{"MoreTrafficSeedsThanRuns", base() + "monte_carlo: {runs: 2, traffic_seeds: 3}\n", "s.yaml:7:39",
                    "traffic_seeds (3) cannot exceed runs (2)"},
        BadScenario{"UnknownMonteCarloKey", base() + "monte_carlo: {rnus: 2}\n", "s.yaml:7:15", "did you mean 'runs'"}),
    [](const ::testing::TestParamInfo<BadScenario>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace sumonav::scenarios
