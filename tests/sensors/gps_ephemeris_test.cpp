#include "sumonav/sensors/kepler_ephemeris.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "rinex_nav_text.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/nominal_constellation.hpp"
#include "sumonav/sensors/rinex_nav.hpp"
#include "sumonav/sensors/rinex_nav_writer.hpp"

namespace sumonav::sensors {
namespace {

const std::string kData = SUMONAV_GNSS_DATA_DIR;

// External vectors: Google's satellite positions and clocks for the GPS L1 rows of a real
// Android log (../shared/data/gnss/device_gnss.csv), from the broadcast ephemerides of that
// day (brdc1190.21n). Issue target: 0.01 m for both.
TEST(KeplerEphemeris, MatchesAndroidLogSatellitePositionsAndClocks) {
  const std::string nav_path = kData + "/brdc1190.21n";
  const std::string log_path = kData + "/device_gnss.csv";
  if (!std::filesystem::exists(nav_path) || !std::filesystem::exists(log_path)) {
    GTEST_SKIP() << "sumonav-skip: reference data absent: " << kData;
  }
  const RinexNav nav = read_rinex_nav(nav_path);
  ASSERT_EQ(nav.version_major, 2);
  ASSERT_GT(nav.gps.size(), 100u);
  const CsvFile log = CsvFile::read(log_path);
  const std::size_t signal = log.column_index("SignalType");
  double worst_pos = 0.0;
  double worst_clock = 0.0;
  double worst_vel = 0.0;
  double worst_drift = 0.0;
  int rows = 0;
  for (std::size_t row = 0; row < log.rows(); ++row) {
    if (log.cell(row, signal) != "GPS_L1") continue;
    const Eigen::MatrixXd m =
        log.numeric({"Svid", "ReceivedSvTimeNanosSinceGpsEpoch", "SvPositionXEcefMeters", "SvPositionYEcefMeters",
                     "SvPositionZEcefMeters", "SvClockBiasMeters", "SvVelocityXEcefMetersPerSecond",
                     "SvVelocityYEcefMetersPerSecond", "SvVelocityZEcefMetersPerSecond", "SvClockDriftMetersPerSecond"},
                    {row, row + 1});
    const int prn = static_cast<int>(m(0, 0));
    const double t_sv_s = m(0, 1) * 1e-9;
    const double weeks = std::floor(t_sv_s / kSecondsPerWeek);
    const GpsTime t_sv{static_cast<int>(weeks), t_sv_s - weeks * kSecondsPerWeek};
    const KeplerEphemeris* eph = nearest_ephemeris(nav.gps, prn, t_sv);
    ASSERT_NE(eph, nullptr) << "PRN " << prn;
    // IS-GPS-200 20.3.3.3.3.1: t = t_sv - dt_sv, dt_sv evaluated at t (one iteration suffices).
    double dt_sv = kepler_clock_correction_l1(*eph, t_sv);
    dt_sv = kepler_clock_correction_l1(*eph, t_sv.plus(-dt_sv));
    const Eigen::Vector3d r_sat = kepler_satellite_position(*eph, t_sv.plus(-dt_sv));
    const Eigen::Vector3d expected(m(0, 2), m(0, 3), m(0, 4));
    worst_pos = std::max(worst_pos, (r_sat - expected).norm());
    worst_clock = std::max(worst_clock, std::abs(units::kSpeedOfLight * dt_sv - m(0, 5)));
    const Eigen::Vector3d v_sat = kepler_satellite_velocity(*eph, t_sv.plus(-dt_sv));
    worst_vel = std::max(worst_vel, (v_sat - Eigen::Vector3d(m(0, 6), m(0, 7), m(0, 8))).norm());
    worst_drift =
        std::max(worst_drift, std::abs(units::kSpeedOfLight * kepler_clock_drift(*eph, t_sv.plus(-dt_sv)) - m(0, 9)));
    ++rows;
  }
  std::cout << "[ GNSS     ] " << rows << " GPS L1 rows: satellite position within " << worst_pos << " m, clock within "
            << worst_clock << " m, velocity within " << worst_vel << " m/s, clock drift within " << worst_drift
            << " m/s\n";
  EXPECT_GT(rows, 10);
  EXPECT_LT(worst_pos, 0.01);
  EXPECT_LT(worst_clock, 0.01);
  EXPECT_LT(worst_vel, 2e-3);  // measured 0.9 mm/s
  EXPECT_LT(worst_drift, 1e-3);
}

TEST(RinexNav, ReadsMixedRinex3GpsRecordsAndKlobuchar) {
  const std::string path = kData + "/BRDM00DLR_S_20230730000_01D_MN.rnx";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "sumonav-skip: reference data absent: " << path;
  const RinexNav nav = read_rinex_nav(path);
  EXPECT_EQ(nav.version_major, 3);
  ASSERT_TRUE(nav.has_klobuchar);
  EXPECT_DOUBLE_EQ(nav.ion_alpha[0], 2.6077e-08);
  EXPECT_DOUBLE_EQ(nav.ion_beta[3], 1.3107e+05);
  ASSERT_FALSE(nav.gps.empty());
  // The file's first GPS record (G01, 2023-03-14 00:00:00).
  const KeplerEphemeris& g = nav.gps.front();
  EXPECT_EQ(g.prn, 1);
  EXPECT_DOUBLE_EQ(g.af0_s, 2.030883915722e-04);
  EXPECT_DOUBLE_EQ(g.sqrt_a, 5.153655818939e+03);
  EXPECT_EQ(g.toe.week, 2253);
  EXPECT_DOUBLE_EQ(g.toe.tow_s, 1.728e5);
  EXPECT_EQ(g.toc.week, 2253);
  EXPECT_DOUBLE_EQ(g.toc.tow_s, 2 * 86400.0);  // Tuesday 00:00
  for (const KeplerEphemeris& e : nav.gps) EXPECT_GE(e.prn, 1);
}

TEST(RinexNav, RejectsMissingAndForeignFiles) {
  EXPECT_THROW(read_rinex_nav("/nonexistent.nav"), DataError);
  const std::string path = ::testing::TempDir() + "/not_rinex.txt";
  { std::ofstream(path) << "hello\n"; }
  EXPECT_THROW(read_rinex_nav(path), DataError);
}

// The header's file type decides (the bug: a RINEX observation file was accepted as
// navigation); a navigation file must hold at least one record of a system it reads; the SV
// health flag is kept for its users (read_obs_log excludes the satellite).
TEST(RinexNav, RefusesOtherFileTypesAndKeepsTheHealthFlag) {
  RinexNav nominal;
  nominal.gps = nominal_gps_constellation(GpsTime{2162, 309600.0}, NominalSlots::baseline24);
  nominal.gps[3].health = 1.0;
  std::ostringstream text;
  write_rinex3_nav(text, nominal);
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "/sumonav_good.nav";
  { std::ofstream(good) << text.str(); }
  const RinexNav back = read_rinex_nav(good);
  EXPECT_EQ(back.path, good);
  ASSERT_EQ(back.gps.size(), nominal.gps.size());
  EXPECT_EQ(back.gps[3].health, 1.0);
  EXPECT_EQ(back.gps[2].health, 0.0);
  struct Case {
    std::string type_line;
    std::string says;
  };
  for (const Case& c : {Case{"     3.04           OBSERVATION DATA    G: GPS", "an observation file"},
                        Case{"     2.11           M: METEOROLOGICAL DATA", "a meteorological file"},
                        Case{"     2.11           G: GLONASS NAV DATA", "a GLONASS navigation file"}}) {
    std::string other = text.str();
    other.replace(0, 60, c.type_line + std::string(60 - c.type_line.size(), ' '));
    const std::string path = dir + "/sumonav_other.rnx";
    { std::ofstream(path) << other; }
    const std::string msg = test::rinex_nav_error(path);
    EXPECT_NE(msg.find(path + ":1: RINEX VERSION / TYPE says this is " + c.says), std::string::npos) << msg;
  }
  const std::string empty = dir + "/sumonav_empty.nav";
  { std::ofstream(empty) << text.str().substr(0, text.str().find("END OF HEADER") + 14); }
  EXPECT_NE(test::rinex_nav_error(empty).find("holds no GPS, Galileo, BeiDou, GLONASS or QZSS navigation record"),
            std::string::npos)
      << test::rinex_nav_error(empty);
}

}  // namespace
}  // namespace sumonav::sensors
