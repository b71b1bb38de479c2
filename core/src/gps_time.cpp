#include "sumonav/core/gps_time.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include "sumonav/core/errors.hpp"

namespace sumonav {
namespace {

// Dates (UTC, 00:00) from which GPS - UTC took the value beside them (IERS Bulletin C).
struct LeapStep {
  int year, month, day, gps_minus_utc;
};
constexpr std::array<LeapStep, 18> kLeapSteps{{
    {1981, 7, 1, 1},
    {1982, 7, 1, 2},
    {1983, 7, 1, 3},
    {1985, 7, 1, 4},
    {1988, 1, 1, 5},
    {1990, 1, 1, 6},
    {1991, 1, 1, 7},
    {1992, 7, 1, 8},
    {1993, 7, 1, 9},
    {1994, 7, 1, 10},
    {1996, 1, 1, 11},
    {1997, 7, 1, 12},
    {1999, 1, 1, 13},
    {2006, 1, 1, 14},
    {2009, 1, 1, 15},
    {2012, 7, 1, 16},
    {2015, 7, 1, 17},
    {2017, 1, 1, 18},
}};

constexpr std::int64_t kGpsEpochDays = 3657;  // 1980-01-06 minus 1970-01-01

bool is_leap_year(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int days_in_month(int y, int m) {
  constexpr std::array<int, 12> kDays{31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && is_leap_year(y) ? 29 : kDays[static_cast<std::size_t>(m - 1)];
}

// True when UTC day (y, m, d) ended with a leap second: GPS - UTC grew on the next day.
bool ends_with_leap_second(int y, int m, int d) {
  const std::int64_t next = days_from_civil(y, m, d) + 1;
  for (const LeapStep& step : kLeapSteps) {
    if (days_from_civil(step.year, step.month, step.day) == next) return true;
  }
  return false;
}

void check_calendar(const UtcTime& t, const std::string& where) {
  const bool date_ok = t.month >= 1 && t.month <= 12 && t.day >= 1 && t.day <= days_in_month(t.year, t.month);
  // 23:59:60 exists on the days that ended with a leap second (IERS Bulletin C).
  const double second_end =
      date_ok && t.hour == 23 && t.minute == 59 && ends_with_leap_second(t.year, t.month, t.day) ? 61.0 : 60.0;
  const bool ok = date_ok && t.hour >= 0 && t.hour <= 23 && t.minute >= 0 && t.minute <= 59 && t.second >= 0.0 &&
                  t.second < second_end;
  if (!ok) throw ConfigError(where, "invalid UTC date/time " + format_utc_iso8601(t));
}

}  // namespace

std::int64_t days_from_civil(int year, int month, int day) noexcept {
  // Proleptic Gregorian calendar, counted in 400-year eras starting on March 1.
  const std::int64_t y = static_cast<std::int64_t>(year) - (month <= 2 ? 1 : 0);
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t yoe = y - era * 400;
  const std::int64_t mp = (month + 9) % 12;
  const std::int64_t doy = (153 * mp + 2) / 5 + day - 1;
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

GpsTime GpsTime::plus(double dt_s) const {
  double tow = tow_s + dt_s;
  const double weeks = std::floor(tow / kSecondsPerWeek);
  tow -= weeks * kSecondsPerWeek;
  return {week + static_cast<int>(weeks), tow};
}

double GpsTime::minus(const GpsTime& other) const {
  return static_cast<double>(week - other.week) * kSecondsPerWeek + (tow_s - other.tow_s);
}

UtcTime parse_utc_iso8601(std::string_view text, const std::string& where) {
  UtcTime t;
  const std::string s(text);
  int consumed = 0;
  char zulu = '\0';
  const int n = std::sscanf(s.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%c%n", &t.year, &t.month, &t.day, &t.hour, &t.minute,
                            &t.second, &zulu, &consumed);
  if (n != 7 || zulu != 'Z' || static_cast<std::size_t>(consumed) != s.size()) {
    throw ConfigError(where, "expected a UTC time like 2021-06-16T14:00:00Z, got '" + s + "'");
  }
  check_calendar(t, where);
  return t;
}

std::string format_utc_iso8601(const UtcTime& t) {
  std::array<char, 48> buf{};
  std::snprintf(buf.data(), buf.size(), "%04d-%02d-%02dT%02d:%02d:%06.3fZ", t.year, t.month, t.day, t.hour, t.minute,
                t.second);
  return buf.data();
}

int gps_minus_utc_s(const UtcTime& t) {
  const std::int64_t day = days_from_civil(t.year, t.month, t.day);
  if (day < kGpsEpochDays) {
    throw ConfigError("", "UTC time " + format_utc_iso8601(t) + " is before the GPS epoch 1980-01-06");
  }
  int offset = 0;
  for (const LeapStep& step : kLeapSteps) {
    if (day >= days_from_civil(step.year, step.month, step.day)) offset = step.gps_minus_utc;
  }
  return offset;
}

GpsTime gps_from_calendar(const UtcTime& t) {
  const std::int64_t days = days_from_civil(t.year, t.month, t.day) - kGpsEpochDays;
  const double tow = static_cast<double>(days % 7) * 86400.0 + t.hour * 3600.0 + t.minute * 60.0 + t.second;
  return GpsTime{static_cast<int>(days / 7), 0.0}.plus(tow);
}

GpsTime gps_from_utc(const UtcTime& t) {
  check_calendar(t, "");
  return gps_from_calendar(t).plus(gps_minus_utc_s(t));
}

}  // namespace sumonav
