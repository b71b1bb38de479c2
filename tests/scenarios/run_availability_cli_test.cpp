// `sumonav run` with GPS and Galileo on the test grid (with a zone keeping 5 satellites and a
// tunnel): summary.json's GNSS availability per drive and over the fleet against the figures
// recomputed here from the same drives' observation logs (`sumonav sensors`), with this file's
// own least-squares PDOP; the combined fix share at least each system's; the report's section;
// a GPS-only run without any of it. `sumonav validate` names the TC filter's inter-system bias
// tuning (derived from the receiver, or the scenario's key) and rejects a bad key with its line.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "run_command.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

const std::string kGrid = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";
constexpr double kMaxPdop = 25.0;  // the receiver's default PDOP mask
constexpr double kPi = 3.14159265358979323846;

// With `window`, a study outage at 150 s (the run's filters lose the GNSS, its receiver does
// not; `sumonav sensors` would apply it inside the receiver, so its logs go without).
std::string scenario(const std::string& systems, const std::string& nav, bool window = true) {
  return "name: grid-systems\nseed: 11\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 300\n"
         "traffic:\n  sumocfg: " +
         kGrid +
         "\n  equipped: {vehicles: [probe, probe2]}\n"
         "gnss:\n  systems: " +
         systems + "\noutages:\n" + std::string(window ? "  - {start_s: 150, duration_s: 20, visible: 0}\n" : "") +
         "  - {zone: tunnel, edges: [e11_12, e20_30], visible: 0}\n"
         "  - {zone: plaza, polygon: [[-20, -20], [120, -20], [120, 120], [-20, 120]], visible: 5}\n"
         "nav:\n  schemes: [lc2d, tc3d]\n  methods: [kf]\n" +
         nav;
}

// One received satellite: its RINEX system letter, azimuth and elevation [rad].
struct Sat {
  std::string system;
  double az = 0.0;
  double el = 0.0;
};

// PDOP with one clock column per system present; NaN with fewer than 3 + systems satellites.
double pdop(const std::vector<Sat>& sats) {
  std::vector<std::string> clocks;
  for (const Sat& s : sats) {
    if (std::find(clocks.begin(), clocks.end(), s.system) == clocks.end()) clocks.push_back(s.system);
  }
  const int n = 3 + static_cast<int>(clocks.size());
  if (static_cast<int>(sats.size()) < n) return std::nan("");
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(sats.size()), n);
  for (std::size_t i = 0; i < sats.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    g(r, 0) = -std::cos(sats[i].el) * std::sin(sats[i].az);
    g(r, 1) = -std::cos(sats[i].el) * std::cos(sats[i].az);
    g(r, 2) = -std::sin(sats[i].el);
    g(r, 3 + (std::find(clocks.begin(), clocks.end(), sats[i].system) - clocks.begin())) = 1.0;
  }
  const Eigen::MatrixXd q = (g.transpose() * g).inverse();
  return std::sqrt(q(0, 0) + q(1, 1) + q(2, 2));
}

// What the test recomputes for one system alone or combined.
struct Tally {
  long long epochs = 0, lc = 0, tc = 0;
  double received = 0.0;
  std::vector<double> pdops;
  void add(const std::vector<Sat>& sats) {
    ++epochs;
    received += static_cast<double>(sats.size());
    tc += sats.empty() ? 0 : 1;
    const double p = pdop(sats);
    if (std::isfinite(p)) pdops.push_back(p);
    lc += std::isfinite(p) && p <= kMaxPdop ? 1 : 0;
  }
  double mean_pdop() const {
    double s = 0.0;
    for (const double p : pdops) s += p;
    return s / static_cast<double>(pdops.size());
  }
  double median_pdop() const {
    std::vector<double> v = pdops;
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  }
};

// Per system name ("gps", "galileo") and "combined", from one vehicle's gnss_obs CSV.
std::map<std::string, Tally> recompute(const std::string& csv_path) {
  const CsvFile csv = CsvFile::read(csv_path);
  const std::size_t t_col = csv.column_index("t_s"), sys_col = csv.column_index("system"),
                    label_col = csv.column_index("label"), az_col = csv.column_index("azimuth_deg"),
                    el_col = csv.column_index("elevation_deg");
  std::map<std::string, std::vector<Sat>> epoch_sats;  // by t_s text: every epoch has rows
  std::vector<std::string> order;
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    const std::string& t = csv.cell(r, t_col);
    if (!epoch_sats.count(t)) order.push_back(t);
    std::vector<Sat>& sats = epoch_sats[t];
    const std::string& label = csv.cell(r, label_col);
    if (label != "los" && label != "nlos") continue;
    sats.push_back({csv.cell(r, sys_col), *parse_finite_number(csv.cell(r, az_col)) * kPi / 180.0,
                    *parse_finite_number(csv.cell(r, el_col)) * kPi / 180.0});
  }
  std::map<std::string, Tally> out;
  for (const std::string& t : order) {
    const std::vector<Sat>& sats = epoch_sats[t];
    out["combined"].add(sats);
    // The log names systems by their RINEX letter.
    const std::array<std::pair<std::string, std::string>, 2> systems = {{{"gps", "G"}, {"galileo", "E"}}};
    for (const auto& [name, letter] : systems) {
      std::vector<Sat> one;
      for (const Sat& s : sats) {
        if (s.system == letter) one.push_back(s);
      }
      out[name].add(one);
    }
  }
  return out;
}

class RunAvailability : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::path(::testing::TempDir()) / ("sumonav_run_avail_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    write_file_atomically(path("two.yaml"), scenario("[gps, galileo]", ""));
    const test::CommandResult r = test::sumonav("run " + path("two.yaml") + " --quiet --out " + path("run"));
    ASSERT_EQ(r.code, 0) << r.output;
    write_file_atomically(path("logs.yaml"), scenario("[gps, galileo]", "", false));
    const test::CommandResult s = test::sumonav("sensors " + path("logs.yaml") + " --out " + path("logs"));
    ASSERT_EQ(s.code, 0) << s.output;
    summary_ = nlohmann::json::parse(read_file(path("run/summary.json")));
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static std::string path(const std::string& name) { return (root_ / name).string(); }
  static fs::path root_;
  static nlohmann::json summary_;
};
fs::path RunAvailability::root_;
nlohmann::json RunAvailability::summary_;

void expect_row(const nlohmann::json& row, const Tally& t, const std::string& what) {
  EXPECT_EQ(row.at("epochs").get<long long>(), t.epochs) << what;
  const auto n = static_cast<double>(t.epochs);
  EXPECT_DOUBLE_EQ(row.at("lc_fix_share").get<double>(), static_cast<double>(t.lc) / n) << what;
  EXPECT_DOUBLE_EQ(row.at("tc_aiding_share").get<double>(), static_cast<double>(t.tc) / n) << what;
  EXPECT_NEAR(row.at("mean_received").get<double>(), t.received / n, 1e-12) << what;
  ASSERT_EQ(row.at("pdop_epochs").get<long long>(), static_cast<long long>(t.pdops.size())) << what;
  if (t.pdops.empty()) {
    EXPECT_TRUE(row.at("mean_pdop").is_null()) << what;
    return;
  }
  // Directions go through the CSV in degrees: PDOP to a relative 1e-9.
  EXPECT_NEAR(row.at("mean_pdop").get<double>(), t.mean_pdop(), 1e-9 * t.mean_pdop()) << what;
  EXPECT_NEAR(row.at("median_pdop").get<double>(), t.median_pdop(), 1e-9 * t.median_pdop()) << what;
}

TEST_F(RunAvailability, PerDriveFiguresEqualThoseOfItsObservationLog) {
  ASSERT_EQ(summary_.at("vehicles").size(), 2u);
  for (const nlohmann::json& v : summary_.at("vehicles")) {
    const std::string id = v.at("vehicle").get<std::string>();
    const std::map<std::string, Tally> mine = recompute(path("logs/gnss_obs_" + id + ".csv"));
    const nlohmann::json& rows = v.at("gnss_availability");
    ASSERT_EQ(rows.size(), 3u) << id;
    const std::array<std::string, 3> names = {"gps", "galileo", "combined"};
    for (std::size_t i = 0; i < names.size(); ++i) {
      ASSERT_EQ(rows[i].at("system"), names[i]) << id;
      expect_row(rows[i], mine.at(names[i]), id + " " + names[i]);
    }
    // The zones bite: the tunnel leaves epochs without any satellite, the plaza cuts systems.
    EXPECT_LT(rows[2].at("tc_aiding_share").get<double>(), 1.0) << id;
    EXPECT_GT(rows[2].at("lc_fix_share").get<double>(), 0.5) << id;
  }
}

TEST_F(RunAvailability, FleetSumsTheDrivesAndCombinedFixesAtLeastAsOftenAsEachSystem) {
  const nlohmann::json& fleet = summary_.at("gnss_availability");
  ASSERT_EQ(fleet.size(), 3u);
  long long epochs = 0, lc = 0;
  for (const nlohmann::json& v : summary_.at("vehicles")) {
    const Tally t = recompute(path("logs/gnss_obs_" + v.at("vehicle").get<std::string>() + ".csv")).at("combined");
    epochs += t.epochs;
    lc += t.lc;
  }
  EXPECT_EQ(fleet[2].at("system"), "combined");
  EXPECT_EQ(fleet[2].at("epochs").get<long long>(), epochs);
  EXPECT_DOUBLE_EQ(fleet[2].at("lc_fix_share").get<double>(), static_cast<double>(lc) / static_cast<double>(epochs));
  const std::array<const nlohmann::json*, 3> tables = {&fleet, &summary_.at("vehicles")[0].at("gnss_availability"),
                                                       &summary_.at("vehicles")[1].at("gnss_availability")};
  for (const nlohmann::json* rows : tables) {
    const double combined = (*rows)[2].at("lc_fix_share").get<double>();
    EXPECT_GE(combined, (*rows)[0].at("lc_fix_share").get<double>());
    EXPECT_GE(combined, (*rows)[1].at("lc_fix_share").get<double>());
    EXPECT_GE((*rows)[2].at("tc_aiding_share").get<double>(), (*rows)[0].at("tc_aiding_share").get<double>());
  }
  const std::string report = read_file(path("run/report.html"));
  EXPECT_NE(report.find("id=\"gnss-availability\""), std::string::npos);
  EXPECT_NE(report.find("Galileo"), std::string::npos);
}

TEST_F(RunAvailability, GpsAloneHasNoAvailabilityKeys) {
  write_file_atomically(path("gps.yaml"), scenario("[gps]", ""));
  const test::CommandResult r = test::sumonav("run " + path("gps.yaml") + " --quiet --out " + path("gps"));
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(read_file(path("gps/summary.json")));
  EXPECT_FALSE(s.contains("gnss_availability"));
  for (const nlohmann::json& v : s.at("vehicles")) EXPECT_FALSE(v.contains("gnss_availability"));
  EXPECT_EQ(read_file(path("gps/report.html")).find("gnss-availability"), std::string::npos);
}

TEST_F(RunAvailability, ValidateNamesTheInterSystemBiasTuning) {
  write_file_atomically(path("isb10.yaml"),
                        "name: g\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 300\n"
                        "traffic:\n  sumocfg: " +
                            kGrid +
                            "\n  equipped: {vehicles: [probe]}\n"
                            "gnss:\n  systems: [gps, galileo, beidou]\n"
                            "  inter_system_bias_sigma_ns: 10\n"
                            "nav:\n  schemes: [tc3d]\n");
  const test::CommandResult derived = test::sumonav("validate " + path("isb10.yaml"));
  ASSERT_EQ(derived.code, 0) << derived.output;
  // c x 10 ns.
  EXPECT_NE(derived.output.find("2 inter-system bias states, initial sigma 2.99792458 m (c x the receiver's "
                                "inter_system_bias_sigma_ns 10), random walk 1e-05 m^2/s"),
            std::string::npos)
      << derived.output;
  write_file_atomically(path("isbkey.yaml"), scenario("[gps, galileo]",
                                                      "  tc3d:\n    initial: {isb_sigma_m: 12.5}\n"
                                                      "    clock: {isb_psd_m2ps: 0}\n"));
  const test::CommandResult set = test::sumonav("validate " + path("isbkey.yaml"));
  ASSERT_EQ(set.code, 0) << set.output;
  EXPECT_NE(set.output.find("initial sigma 12.5 m (nav.tc3d.initial.isb_sigma_m), random walk 0 m^2/s"),
            std::string::npos)
      << set.output;
  // Line 18: the tc3d section's `initial` (after 13 lines of scenario and nav's first 4).
  write_file_atomically(path("isbbad.yaml"), scenario("[gps, galileo]", "  tc3d:\n    initial: {isb_sigma_m: -1}\n"));
  const test::CommandResult bad = test::sumonav("validate " + path("isbbad.yaml"));
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("isbbad.yaml:18"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("isb_sigma_m"), std::string::npos) << bad.output;
  // GPS alone has no inter-system bias state to tune.
  write_file_atomically(path("isbgps.yaml"), scenario("[gps]", ""));
  const test::CommandResult gps = test::sumonav("validate " + path("isbgps.yaml"));
  ASSERT_EQ(gps.code, 0) << gps.output;
  EXPECT_EQ(gps.output.find("inter-system bias"), std::string::npos) << gps.output;
}

}  // namespace
}  // namespace sumonav
