#include "gps_calendar.hpp"

#include <cmath>
#include <cstdint>

namespace sumonav::sensors::detail {
namespace {

constexpr std::int64_t kGpsEpochDays = 3657;  // 1980-01-06 minus 1970-01-01
constexpr double kSecondsPerDay = 86400.0;

// Calendar date of a day count since 1970-01-01: year from the mean Gregorian year, then
// corrected by days_from_civil (the one calendar formula of the project) until it brackets.
void civil_from_days(std::int64_t days, int& year, int& month, int& day) {
  year = 1970 + static_cast<int>(std::floor(static_cast<double>(days) / 365.2425));
  while (days_from_civil(year, 1, 1) > days) --year;
  while (days_from_civil(year + 1, 1, 1) <= days) ++year;
  month = 12;
  while (days_from_civil(year, month, 1) > days) --month;
  day = static_cast<int>(days - days_from_civil(year, month, 1)) + 1;
}

}  // namespace

UtcTime calendar_from_gps(const GpsTime& t) {
  const GpsTime n = GpsTime{t.week, 0.0}.plus(t.tow_s);  // tow in [0, 604800)
  const double day_in_week = std::floor(n.tow_s / kSecondsPerDay);
  double sod = n.tow_s - day_in_week * kSecondsPerDay;
  const std::int64_t days =
      kGpsEpochDays + 7 * static_cast<std::int64_t>(n.week) + static_cast<std::int64_t>(day_in_week);
  UtcTime c;
  civil_from_days(days, c.year, c.month, c.day);
  c.hour = static_cast<int>(std::floor(sod / 3600.0));
  sod -= 3600.0 * c.hour;
  c.minute = static_cast<int>(std::floor(sod / 60.0));
  c.second = sod - 60.0 * c.minute;
  return c;
}

UtcTime utc_from_gps(const GpsTime& t) {
  // GPS - UTC depends on the UTC date; two passes settle it except inside a leap second.
  int leap = gps_minus_utc_s(calendar_from_gps(t));
  UtcTime utc = calendar_from_gps(t.plus(-leap));
  const int again = gps_minus_utc_s(utc);
  if (again != leap) utc = calendar_from_gps(t.plus(-again));
  return utc;
}

}  // namespace sumonav::sensors::detail
