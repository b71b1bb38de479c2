#include "sumonav/core/gps_time.hpp"

#include <gtest/gtest.h>

#include "sumonav/core/errors.hpp"

namespace sumonav {
namespace {

TEST(GpsTime, EpochIsWeekZero) {
  const GpsTime t = gps_from_utc(parse_utc_iso8601("1980-01-06T00:00:00Z", "test"));
  EXPECT_EQ(t.week, 0);
  EXPECT_EQ(t.tow_s, 0.0);
}

TEST(GpsTime, LeapSecondsFollowTheTable) {
  EXPECT_EQ(gps_minus_utc_s(parse_utc_iso8601("2016-12-31T23:59:59Z", "t")), 17);
  EXPECT_EQ(gps_minus_utc_s(parse_utc_iso8601("2017-01-01T00:00:00Z", "t")), 18);
  EXPECT_EQ(gps_minus_utc_s(parse_utc_iso8601("1981-06-30T12:00:00Z", "t")), 0);
  EXPECT_EQ(gps_minus_utc_s(parse_utc_iso8601("2026-12-13T00:00:00Z", "t")), 18);
}

// A real leap second (2016-12-31T23:59:60Z) is a valid UTC time, one GPS second after
// 23:59:59 and one before 00:00:00 (GPS week 1930, TOW 17 s at 2017-01-01T00:00:00Z, IS-GPS-200's
// count); 23:59:60 on a day without one, or 23:59:61, is not.
TEST(GpsTime, ARealLeapSecondIsAValidUtcTime) {
  const GpsTime before = gps_from_utc(parse_utc_iso8601("2016-12-31T23:59:59Z", "t"));
  const GpsTime leap = gps_from_utc(parse_utc_iso8601("2016-12-31T23:59:60Z", "t"));
  const GpsTime after = gps_from_utc(parse_utc_iso8601("2017-01-01T00:00:00Z", "t"));
  EXPECT_DOUBLE_EQ(leap.minus(before), 1.0);
  EXPECT_DOUBLE_EQ(after.minus(leap), 1.0);
  EXPECT_EQ(after.week, 1930);
  EXPECT_DOUBLE_EQ(after.tow_s, 18.0);
  EXPECT_NO_THROW(parse_utc_iso8601("2015-06-30T23:59:60.5Z", "t"));
  EXPECT_THROW(parse_utc_iso8601("2016-12-30T23:59:60Z", "t"), ConfigError);
  EXPECT_THROW(parse_utc_iso8601("2016-12-31T23:58:60Z", "t"), ConfigError);
  EXPECT_THROW(parse_utc_iso8601("2016-12-31T23:59:61Z", "t"), ConfigError);
}

// External vector: the Android raw log in ../shared/data/gnss/device_gnss.csv records
// utcTimeMillis 1619735725999 (2021-04-29T22:35:25.999Z) with ArrivalTimeNanosSinceGpsEpoch
// 1.3037709439996923e18 ns, i.e. GPS week 2155, TOW 426943.9996923 s.
TEST(GpsTime, MatchesAndroidLogEpoch) {
  const GpsTime t = gps_from_utc(parse_utc_iso8601("2021-04-29T22:35:25.999Z", "t"));
  EXPECT_EQ(t.week, 2155);
  EXPECT_NEAR(t.tow_s, 426943.9996923, 1e-3);
  EXPECT_NEAR(t.week * kSecondsPerWeek + t.tow_s, 1303770943.9996923, 1e-3);
}

TEST(GpsTime, PlusAndMinusCrossWeeks) {
  const GpsTime t{2000, 604799.5};
  const GpsTime u = t.plus(1.0);
  EXPECT_EQ(u.week, 2001);
  EXPECT_DOUBLE_EQ(u.tow_s, 0.5);
  EXPECT_DOUBLE_EQ(u.minus(t), 1.0);
  const GpsTime v = t.plus(-604800.0 * 3);
  EXPECT_EQ(v.week, 1997);
  EXPECT_DOUBLE_EQ(v.tow_s, 604799.5);
}

TEST(GpsTime, RejectsMalformedAndInvalidTimes) {
  EXPECT_THROW(parse_utc_iso8601("2021-06-16 14:00:00", "scenario.yaml:3:13"), ConfigError);
  EXPECT_THROW(parse_utc_iso8601("2021-02-30T00:00:00Z", "x"), ConfigError);
  EXPECT_THROW(parse_utc_iso8601("2021-06-16T24:00:00Z", "x"), ConfigError);
  EXPECT_THROW(parse_utc_iso8601("2021-06-16T14:00:00Zjunk", "x"), ConfigError);
  EXPECT_THROW(gps_from_utc(parse_utc_iso8601("1979-12-31T00:00:00Z", "x")), ConfigError);
  try {
    parse_utc_iso8601("yesterday", "scenario.yaml:3:13");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario.yaml:3:13"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("yesterday"), std::string::npos);
  }
}

TEST(GpsTime, DaysFromCivil) {
  EXPECT_EQ(days_from_civil(1970, 1, 1), 0);
  EXPECT_EQ(days_from_civil(2000, 3, 1), 11017);
  EXPECT_EQ(days_from_civil(1969, 12, 31), -1);
}

}  // namespace
}  // namespace sumonav
