// The RINEX 3 mixed navigation reader: every system's records, its header's time
// corrections and leap seconds, and the precise errors of bad files. Counts and values of the
// IGS/DLR merged file come from the file itself (../shared/data/gnss/, skipped when absent);
// the other cases are small files written here.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rinex_nav_text.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/sensors/rinex_nav.hpp"

namespace sumonav::sensors {
namespace {

const std::string kMixed = std::string(SUMONAV_GNSS_DATA_DIR) + "/BRDM00DLR_S_20230730000_01D_MN.rnx";

TEST(RinexNavMixed, ReadsEverySystemOfTheIgsMergedFile) {
  if (!std::filesystem::exists(kMixed)) GTEST_SKIP() << "sumonav-skip: reference data absent: " << kMixed;
  const RinexNav nav = read_rinex_nav(kMixed);
  EXPECT_DOUBLE_EQ(nav.version, 3.04);
  EXPECT_EQ(nav.gps.size(), 6u);
  EXPECT_EQ(nav.galileo.size(), 6u);  // data sources 516 and 517: I/NAV
  EXPECT_EQ(nav.galileo_fnav.size(), 0u);
  EXPECT_EQ(nav.beidou.size(), 6u);
  EXPECT_EQ(nav.qzss.size(), 6u);
  EXPECT_EQ(nav.glonass.size(), 7u);
  EXPECT_EQ(nav.skipped_records.at('S'), 6);
  EXPECT_EQ(nav.skipped_records.at('I'), 6);
  EXPECT_EQ(nav.skipped_records.size(), 2u);
  // The callers' warnings: one line per system left out, none for F/NAV (the file has none).
  const std::vector<std::string> skipped = rinex_nav_skipped_lines(nav);
  ASSERT_EQ(skipped.size(), 2u);
  EXPECT_EQ(skipped[0], nav.path + ": 6 IRNSS/NavIC (I) records skipped (not modelled)");
  EXPECT_EQ(skipped[1], nav.path + ": 6 SBAS (S) records skipped (not modelled)");
  ASSERT_EQ(nav.time_corrections.size(), 10u);
  const TimeSystemCorrection& gagp = nav.time_corrections[1];
  EXPECT_EQ(gagp.type, "GAGP");
  EXPECT_DOUBLE_EQ(gagp.a0_s, 8.3527993411e-09);
  EXPECT_DOUBLE_EQ(gagp.a1, -6.217248938e-15);
  EXPECT_EQ(gagp.reference_tow_s, 259200);
  EXPECT_EQ(gagp.reference_week, 2253);
  EXPECT_EQ(nav.time_corrections[0].type, "BDUT");
  EXPECT_EQ(nav.time_corrections[0].reference_tow_s, 14);
  EXPECT_EQ(nav.time_corrections[9].type, "QZUT");
  // E01 2023-03-14 00:00:00: GST week continuous with GPS's, BGD(E5b,E1) for I/NAV.
  const KeplerEphemeris& e = nav.galileo.front();
  EXPECT_EQ(e.system, GnssSystem::galileo);
  EXPECT_EQ(e.prn, 1);
  EXPECT_DOUBLE_EQ(e.af0_s, -1.645967131481e-05);
  EXPECT_DOUBLE_EQ(e.iode, 32.0);
  EXPECT_DOUBLE_EQ(e.sqrt_a, 5.440623954773e+03);
  EXPECT_EQ(e.toe.week, 2253);
  EXPECT_DOUBLE_EQ(e.toe.tow_s, 172800.0);
  EXPECT_DOUBLE_EQ(e.toc.tow_s, 172800.0);
  EXPECT_DOUBLE_EQ(e.tgd_s, 2.328306436539e-10);
  EXPECT_DOUBLE_EQ(e.system_time_offset_s, 0.0);
  // J02: RINEX's Jnn number, GPS weeks.
  const KeplerEphemeris& j = nav.qzss.front();
  EXPECT_EQ(j.system, GnssSystem::qzss);
  EXPECT_EQ(j.prn, 2);
  EXPECT_DOUBLE_EQ(j.e, 7.465222640894e-02);
  EXPECT_EQ(j.toe.week, 2253);
  EXPECT_DOUBLE_EQ(j.health, 0.0);
  for (const KeplerEphemeris& c : nav.beidou) EXPECT_EQ(c.system, GnssSystem::beidou);
}

// --- small files written here ------------------------------------------------------------

using test::nav_glonass;
using test::nav_header;
using test::nav_kepler;
using test::nav_label_line;
using test::nav_number;

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/sumonav_navmixed_" + name + ".rnx";
  std::ofstream(path) << text;
  return path;
}

// The data sources word tells I/NAV (bits 0, 2, 9) from F/NAV (bits 1, 8); each keeps the
// group delay of its E1 single-frequency user. A mixed file without GPS is read.
TEST(RinexNavMixed, GalileoInavAndFnavRecordsKeepTheirOwnGroupDelay) {
  const std::string path = write("gal", nav_header() + nav_kepler("E05", 2253, 517) + nav_kepler("E05", 2253, 258));
  const RinexNav nav = read_rinex_nav(path);
  EXPECT_TRUE(nav.gps.empty());
  ASSERT_EQ(nav.galileo.size(), 1u);
  ASSERT_EQ(nav.galileo_fnav.size(), 1u);
  EXPECT_DOUBLE_EQ(nav.galileo.front().tgd_s, 2e-9);       // BGD(E5b,E1)
  EXPECT_DOUBLE_EQ(nav.galileo_fnav.front().tgd_s, 1e-9);  // BGD(E5a,E1)
  EXPECT_EQ(nav.galileo_fnav.front().system, GnssSystem::galileo);
  ASSERT_EQ(rinex_nav_skipped_lines(nav).size(), 1u);
  EXPECT_EQ(rinex_nav_skipped_lines(nav)[0],
            path +
                ": 1 Galileo F/NAV record read but not used (the simulated signal is E1, whose group delay is I/NAV's "
                "BGD(E5b,E1))");
  const std::string neither = write("gal0", nav_header() + nav_kepler("E05", 2253, 0));
  EXPECT_NE(test::rinex_nav_error(neither).find(neither + ":8: data sources 0 name neither I/NAV nor F/NAV"),
            std::string::npos)
      << test::rinex_nav_error(neither);
}

// BeiDou: BDT week + 1356, + 14 s; GLONASS: UTC + the header's leap seconds, or core's table
// when the header has none, or BDT - UTC + 14 s when the header's leap seconds are BDS's.
TEST(RinexNavMixed, SystemTimesGoToTheGpsScale) {
  const RinexNav a = read_rinex_nav(write("times", nav_header() + nav_kepler("C11", 897) + nav_glonass("R07")));
  ASSERT_EQ(a.beidou.size(), 1u);
  EXPECT_EQ(a.beidou[0].toe.week, 2253);
  EXPECT_DOUBLE_EQ(a.beidou[0].toe.tow_s, 172814.0);
  EXPECT_DOUBLE_EQ(a.beidou[0].toc.tow_s, 172814.0);
  EXPECT_FALSE(a.has_leap_seconds);
  ASSERT_EQ(a.glonass.size(), 1u);
  EXPECT_DOUBLE_EQ(a.glonass[0].toe.tow_s, 172800.0 + 900.0 + 18.0);  // core's table: 18 s in 2023
  const std::string leap = nav_label_line("    17", "LEAP SECONDS");
  const RinexNav b = read_rinex_nav(write("leap", nav_header(leap) + nav_glonass("R07")));
  EXPECT_DOUBLE_EQ(b.glonass[0].toe.tow_s, 172800.0 + 900.0 + 17.0);  // the header's word wins
  const std::string bds = nav_label_line("     4                  BDS", "LEAP SECONDS");
  const RinexNav c = read_rinex_nav(write("leapbds", nav_header(bds) + nav_glonass("R07")));
  EXPECT_EQ(c.leap_seconds_s, 18);
  // RINEX 3.05 GLONASS records have a fifth line.
  const RinexNav d =
      read_rinex_nav(write("v305", nav_header("", "3.05") + nav_glonass("R07", true) + nav_kepler("G03", 2253)));
  EXPECT_EQ(d.glonass.size(), 1u);
  EXPECT_EQ(d.gps.size(), 1u);
}

TEST(RinexNavMixed, BadRecordsNameTheFileAndLine) {
  struct Case {
    std::string name;
    std::string text;
    std::string says;  // after "path:"
  };
  std::string no_sqrt_a = nav_kepler("E05", 2253, 517);
  no_sqrt_a.replace(no_sqrt_a.find(nav_number(5440.6)), 19, std::string(19, ' '));
  std::string not_a_number = nav_kepler("G05", 2253);
  not_a_number.replace(not_a_number.find(nav_number(119.8)), 19, "      1.198x+02    ");
  for (const Case& c : {
           Case{"letter", nav_header() + nav_kepler("G05", 2253) + nav_kepler("X05", 2253),
                "11: unknown satellite system letter 'X'"},
           Case{"missing", nav_header() + no_sqrt_a, "5: missing sqrt(A) (columns 62-80 are blank)"},
           Case{"nan", nav_header() + not_a_number, "4: '      1.198x+02    ' is not a number"},
           Case{"eof", nav_header() + nav_glonass("R07").substr(0, 200),
                "3: navigation record cut short: the file ends after 3 of its 4 lines"},
           Case{"next", nav_header() + nav_kepler("C11", 897).substr(0, 4 * 81) + nav_kepler("C12", 897),
                "7: navigation record of line 3 cut short: line 5 of its 8 lines starts a new record"},
           Case{"channel",
                nav_header() +
                    [] {
                      std::string r = nav_glonass("R07");
                      r.replace(r.find(nav_number(1.0)), 19, nav_number(15.0));
                      return r;
                    }(),
                "3: implausible GLONASS record (R7, frequency number 15"},
           Case{"sbas", nav_header() + test::nav_sbas(),
                " holds no GPS, Galileo, BeiDou, GLONASS or QZSS navigation record (skipped: 1 S)"},
       }) {
    const std::string path = write(c.name, c.text);
    const std::string msg = test::rinex_nav_error(path);
    EXPECT_NE(msg.find(path + ":" + c.says), std::string::npos) << c.name << ": " << msg;
  }
}

}  // namespace
}  // namespace sumonav::sensors
