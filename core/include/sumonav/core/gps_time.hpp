#pragma once
// Time scales: UTC calendar time as scenarios write it, and GPS time (week, time of week) as
// the GNSS models use it. GPS time does not have leap seconds: GPS = UTC + (leap seconds since
// 1980-01-06), from the table in gps_time.cpp (18 s since 2017-01-01).

#include <cstdint>
#include <string>
#include <string_view>

namespace sumonav {

/// UTC calendar time; second may carry a fraction.
struct UtcTime {
  int year = 1980;
  int month = 1;        ///< 1..12
  int day = 6;          ///< 1..31
  int hour = 0;         ///< 0..23
  int minute = 0;       ///< 0..59
  double second = 0.0;  ///< [0, 60)
};

/// GPS time as full week number since 1980-01-06 and seconds into the week [0, 604800).
struct GpsTime {
  int week = 0;
  double tow_s = 0.0;

  /// This time shifted by dt_s seconds, renormalised into [0, 604800).
  GpsTime plus(double dt_s) const;
  /// this - other in seconds.
  double minus(const GpsTime& other) const;
};

inline constexpr double kSecondsPerWeek = 604800.0;

/// Parses "YYYY-MM-DDTHH:MM:SS[.fff]Z" (UTC). Throws ConfigError naming `where` and the text.
UtcTime parse_utc_iso8601(std::string_view text, const std::string& where);

/// Formats as "YYYY-MM-DDTHH:MM:SS.sssZ" (milliseconds).
std::string format_utc_iso8601(const UtcTime& t);

/// GPS - UTC [s] in force at t (leap seconds since the GPS epoch). Throws ConfigError for a
/// date before 1980-01-06.
int gps_minus_utc_s(const UtcTime& t);

/// GPS time of a calendar date and time already in the GPS time scale (as RINEX navigation
/// epochs are): no leap seconds applied. The calendar fields are not checked.
GpsTime gps_from_calendar(const UtcTime& calendar_in_gps_scale);

/// GPS time of a UTC instant. Throws ConfigError for a date before 1980-01-06 or an invalid
/// calendar date.
GpsTime gps_from_utc(const UtcTime& t);

/// Days since 1970-01-01 of a proleptic Gregorian date (negative before).
std::int64_t days_from_civil(int year, int month, int day) noexcept;

}  // namespace sumonav
