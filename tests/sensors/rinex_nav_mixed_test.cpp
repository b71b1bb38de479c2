// The RINEX 3 mixed navigation reader: every system's records, its header's time
// corrections and leap seconds, and the precise errors of bad files. Counts and values of the
// IGS/DLR merged file come from the file itself (../shared/data/gnss/, skipped when absent);
// the other cases are small files written here.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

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
  EXPECT_EQ(skipped[0], nav.path + ": 6 IRNSS/NavIC (I) navigation records skipped: the system is not modelled");
  EXPECT_EQ(skipped[1], nav.path + ": 6 SBAS (S) navigation records skipped: the system is not modelled");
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

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%19.12e", v);
  return buf;
}

std::string row(double a, double b, double c, double d) { return "    " + num(a) + num(b) + num(c) + num(d) + "\n"; }

std::string label_line(std::string content, const std::string& label) {
  content.resize(60, ' ');
  return content + label + "\n";
}

std::string header(const std::string& extra = "", const std::string& version = "3.04") {
  std::string first = "     " + version + "           N: GNSS NAV DATA    M: MIXED";
  first.resize(60, ' ');
  return first + "RINEX VERSION / TYPE\n" + extra + std::string(60, ' ') + "END OF HEADER\n";
}

// A Keplerian record (the GPS/Galileo/BeiDou/QZSS layout) with plausible MEO values; `word`
// is the Galileo data sources (spare for the others), bgd_a/bgd_b row 6's third and fourth.
std::string kepler(const std::string& id, double week, double word = 0.0, double bgd_a = 1e-9, double bgd_b = 2e-9) {
  return id + " 2023 03 14 00 00 00" + num(-1.6e-5) + num(3.7e-12) + num(0.0) + "\n" + row(32.0, 119.8, 2.9e-9, 2.1) +
         row(5.7e-6, 2.5e-4, 8.6e-6, 5440.6) + row(172800.0, 2.6e-8, 1.49, 2.0e-8) + row(0.97, 160.6, 0.716, -5.5e-9) +
         row(3.3e-11, word, week, 0.0) + row(3.12, 0.0, bgd_a, bgd_b) + row(173464.0, 0.0, 0.0, 0.0);
}

std::string glonass(const std::string& id, bool v305 = false) {
  std::string r = id + " 2023 03 14 00 15 00" + num(2.47e-5) + num(0.0) + num(172830.0) + "\n" +
                  row(5763.75, -1.299, 0.0, 0.0) + row(11834.3, 2.6938, -9.3e-10, 1.0) +
                  row(21858.9, -1.1149, -2.79e-9, 0.0);
  if (v305) r += row(0.0, 0.0, 0.0, 0.0);
  return r;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/sumonav_navmixed_" + name + ".rnx";
  std::ofstream(path) << text;
  return path;
}

std::string message_of(const std::string& path) {
  try {
    read_rinex_nav(path);
  } catch (const DataError& e) {
    return e.what();
  }
  return "no DataError";
}

// The data sources word tells I/NAV (bits 0, 2, 9) from F/NAV (bits 1, 8); each keeps the
// group delay of its E1 single-frequency user. A mixed file without GPS is read.
TEST(RinexNavMixed, GalileoInavAndFnavRecordsKeepTheirOwnGroupDelay) {
  const std::string path = write("gal", header() + kepler("E05", 2253, 517) + kepler("E05", 2253, 258));
  const RinexNav nav = read_rinex_nav(path);
  EXPECT_TRUE(nav.gps.empty());
  ASSERT_EQ(nav.galileo.size(), 1u);
  ASSERT_EQ(nav.galileo_fnav.size(), 1u);
  EXPECT_DOUBLE_EQ(nav.galileo.front().tgd_s, 2e-9);       // BGD(E5b,E1)
  EXPECT_DOUBLE_EQ(nav.galileo_fnav.front().tgd_s, 1e-9);  // BGD(E5a,E1)
  EXPECT_EQ(nav.galileo_fnav.front().system, GnssSystem::galileo);
  ASSERT_EQ(rinex_nav_skipped_lines(nav).size(), 1u);
  EXPECT_EQ(rinex_nav_skipped_lines(nav)[0],
            path + ": 1 Galileo F/NAV records not used: the E1 user takes the I/NAV records (BGD E5b/E1)");
  const std::string neither = write("gal0", header() + kepler("E05", 2253, 0));
  EXPECT_NE(message_of(neither).find(neither + ":8: data sources 0 name neither I/NAV nor F/NAV"), std::string::npos)
      << message_of(neither);
}

// BeiDou: BDT week + 1356, + 14 s; GLONASS: UTC + the header's leap seconds, or core's table
// when the header has none, or BDT - UTC + 14 s when the header's leap seconds are BDS's.
TEST(RinexNavMixed, SystemTimesGoToTheGpsScale) {
  const RinexNav a = read_rinex_nav(write("times", header() + kepler("C11", 897) + glonass("R07")));
  ASSERT_EQ(a.beidou.size(), 1u);
  EXPECT_EQ(a.beidou[0].toe.week, 2253);
  EXPECT_DOUBLE_EQ(a.beidou[0].toe.tow_s, 172814.0);
  EXPECT_DOUBLE_EQ(a.beidou[0].toc.tow_s, 172814.0);
  EXPECT_FALSE(a.has_leap_seconds);
  ASSERT_EQ(a.glonass.size(), 1u);
  EXPECT_DOUBLE_EQ(a.glonass[0].toe.tow_s, 172800.0 + 900.0 + 18.0);  // core's table: 18 s in 2023
  const std::string leap = label_line("    17", "LEAP SECONDS");
  const RinexNav b = read_rinex_nav(write("leap", header(leap) + glonass("R07")));
  EXPECT_DOUBLE_EQ(b.glonass[0].toe.tow_s, 172800.0 + 900.0 + 17.0);  // the header's word wins
  const std::string bds = label_line("     4                  BDS", "LEAP SECONDS");
  const RinexNav c = read_rinex_nav(write("leapbds", header(bds) + glonass("R07")));
  EXPECT_EQ(c.leap_seconds_s, 18);
  // RINEX 3.05 GLONASS records have a fifth line.
  const RinexNav d = read_rinex_nav(write("v305", header("", "3.05") + glonass("R07", true) + kepler("G03", 2253)));
  EXPECT_EQ(d.glonass.size(), 1u);
  EXPECT_EQ(d.gps.size(), 1u);
}

TEST(RinexNavMixed, BadRecordsNameTheFileAndLine) {
  struct Case {
    std::string name;
    std::string text;
    std::string says;  // after "path:"
  };
  std::string no_sqrt_a = kepler("E05", 2253, 517);
  no_sqrt_a.replace(no_sqrt_a.find(num(5440.6)), 19, std::string(19, ' '));
  std::string not_a_number = kepler("G05", 2253);
  not_a_number.replace(not_a_number.find(num(119.8)), 19, "      1.198x+02    ");
  const std::string sbas = "S22 2023 03 14 00 00 48" + num(0.0) + num(0.0) + num(172867.0) + "\n" +
                           row(-33893.9, 0, 0, 1) + row(25080.2, 0, 0, 32767) + row(0, 0, 0, 3);
  for (const Case& c : {
           Case{"letter", header() + kepler("G05", 2253) + kepler("X05", 2253),
                "11: unknown satellite system letter 'X'"},
           Case{"missing", header() + no_sqrt_a, "5: missing sqrt(A) (columns 62-80 are blank)"},
           Case{"nan", header() + not_a_number, "4: '      1.198x+02    ' is not a number"},
           Case{"eof", header() + glonass("R07").substr(0, 200),
                "3: navigation record cut short: the file ends after 3 of its 4 lines"},
           Case{"next", header() + kepler("C11", 897).substr(0, 4 * 81) + kepler("C12", 897),
                "7: navigation record of line 3 cut short: line 5 of its 8 lines starts a new record"},
           Case{"channel",
                header() +
                    [] {
                      std::string r = glonass("R07");
                      r.replace(r.find(num(1.0)), 19, num(15.0));
                      return r;
                    }(),
                "3: implausible GLONASS record (R7, frequency number 15"},
           Case{"sbas", header() + sbas,
                " holds no GPS, Galileo, BeiDou, GLONASS or QZSS navigation record (skipped: 1 S)"},
       }) {
    const std::string path = write(c.name, c.text);
    const std::string msg = message_of(path);
    EXPECT_NE(msg.find(path + ":" + c.says), std::string::npos) << c.name << ": " << msg;
  }
}

}  // namespace
}  // namespace sumonav::sensors
