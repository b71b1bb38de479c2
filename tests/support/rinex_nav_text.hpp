#pragma once
// RINEX 3 navigation files written by tests (RINEX 3.04 section 6, tables A6-A14): a header
// and records of each layout with plausible values, and the message the reader refuses a
// file with. Header-only; the including test links sumonav::sensors.

#include <cstdio>
#include <string>

#include "error_message.hpp"
#include "sumonav/sensors/rinex_nav.hpp"

namespace sumonav::test {

/// A D19.12 field as RINEX 3 writes it (19 characters).
inline std::string nav_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%19.12e", v);
  return buf;
}

/// A record's continuation line: 4 spaces and four fields.
inline std::string nav_row(double a, double b, double c, double d) {
  return "    " + nav_number(a) + nav_number(b) + nav_number(c) + nav_number(d) + "\n";
}

/// A header line: `content` in columns 1-60, then its label.
inline std::string nav_label_line(std::string content, const std::string& label) {
  content.resize(60, ' ');
  return content + label + "\n";
}

/// A mixed navigation header: RINEX VERSION / TYPE, `extra` lines, END OF HEADER.
inline std::string nav_header(const std::string& extra = "", const std::string& version = "3.04") {
  std::string first = "     " + version + "           N: GNSS NAV DATA    M: MIXED";
  first.resize(60, ' ');
  return first + "RINEX VERSION / TYPE\n" + extra + std::string(60, ' ') + "END OF HEADER\n";
}

/// A Keplerian record (the GPS/Galileo/BeiDou/QZSS layout, 8 lines) at 2023-03-14 00:00 with
/// plausible MEO values; `word` is the Galileo data sources (spare for the others), bgd_a and
/// bgd_b row 6's third and fourth fields.
inline std::string nav_kepler(const std::string& id, double week, double word = 0.0, double bgd_a = 1e-9,
                              double bgd_b = 2e-9) {
  return id + " 2023 03 14 00 00 00" + nav_number(-1.6e-5) + nav_number(3.7e-12) + nav_number(0.0) + "\n" +
         nav_row(32.0, 119.8, 2.9e-9, 2.1) + nav_row(5.7e-6, 2.5e-4, 8.6e-6, 5440.6) +
         nav_row(172800.0, 2.6e-8, 1.49, 2.0e-8) + nav_row(0.97, 160.6, 0.716, -5.5e-9) +
         nav_row(3.3e-11, word, week, 0.0) + nav_row(3.12, 0.0, bgd_a, bgd_b) + nav_row(173464.0, 0.0, 0.0, 0.0);
}

/// A GLONASS record at 2023-03-14 00:15 UTC, channel +1 (4 lines; `v305`: RINEX 3.05's fifth).
inline std::string nav_glonass(const std::string& id, bool v305 = false) {
  std::string r = id + " 2023 03 14 00 15 00" + nav_number(2.47e-5) + nav_number(0.0) + nav_number(172830.0) + "\n" +
                  nav_row(5763.75, -1.299, 0.0, 0.0) + nav_row(11834.3, 2.6938, -9.3e-10, 1.0) +
                  nav_row(21858.9, -1.1149, -2.79e-9, 0.0);
  if (v305) r += nav_row(0.0, 0.0, 0.0, 0.0);
  return r;
}

/// An SBAS record of S22 (4 lines), which the reader skips and counts.
inline std::string nav_sbas(const std::string& id = "S22") {
  return id + " 2023 03 14 00 00 48" + nav_number(0.0) + nav_number(0.0) + nav_number(172867.0) + "\n" +
         nav_row(-33893.9, 0, 0, 1) + nav_row(25080.2, 0, 0, 32767) + nav_row(0, 0, 0, 3);
}

/// The message of the DataError read_rinex_nav(path) throws ("" when it reads the file).
inline std::string rinex_nav_error(const std::string& path) {
  return data_error([&] { sensors::read_rinex_nav(path); });
}

}  // namespace sumonav::test
