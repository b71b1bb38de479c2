#include "sumonav/sensors/atmosphere.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/gps_time.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::sensors {
namespace {

using units::deg_to_rad;

// External vectors transcribed from RTKLIB's unit tests (../shared/data/gnss/
// rtklib_t_atmos_vectors.csv), whose Klobuchar coefficients are given in its header comment.
TEST(Atmosphere, KlobucharAndSaastamoinenMatchRtklibVectors) {
  const std::string path = std::string(SUMONAV_GNSS_DATA_DIR) + "/rtklib_t_atmos_vectors.csv";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "sumonav-skip: reference data absent: " << path;
  const std::array<double, 4> alpha{0.2e-7, -0.8e-8, -0.5e-7, 0.1e-6};
  const std::array<double, 4> beta{0.2e6, 0.2e6, -0.1e6, -0.1e7};
  std::ifstream in(path);
  std::string line;
  int klobuchar = 0;
  int saastamoinen = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() < 9 || (f[0] != "klobuchar" && f[0] != "saastamoinen")) continue;
    const double lat = deg_to_rad(std::stod(f[2]));
    const double lon = deg_to_rad(std::stod(f[3]));
    const double h = std::stod(f[4]);
    const double az = deg_to_rad(std::stod(f[5]));
    const double el = deg_to_rad(std::stod(f[6]));
    const double expected = std::stod(f[8]);
    if (f[0] == "klobuchar") {
      // The epoch is GPS time: "YYYY-MM-DD hh:mm:ss" read without leap seconds.
      UtcTime t;
      std::sscanf(f[1].c_str(), "%d-%d-%d %d:%d:%lf", &t.year, &t.month, &t.day, &t.hour, &t.minute, &t.second);
      const double tow = gps_from_calendar(t).tow_s;
      EXPECT_NEAR(klobuchar_delay_l1_m(alpha, beta, lat, lon, az, el, tow), expected, 1e-8) << line;
      ++klobuchar;
    } else {
      EXPECT_NEAR(saastamoinen_delay_m(lat, h, el, std::stod(f[7])), expected, 1e-8) << line;
      ++saastamoinen;
    }
  }
  EXPECT_EQ(klobuchar, 8);
  EXPECT_EQ(saastamoinen, 6);
}

// The Niell rows of the same file: dry and wet mapping at the given UTC epoch.
TEST(Atmosphere, NiellMappingMatchesRtklibVectors) {
  const std::string path = std::string(SUMONAV_GNSS_DATA_DIR) + "/rtklib_t_atmos_vectors.csv";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "sumonav-skip: reference data absent: " << path;
  std::ifstream in(path);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() < 9 || f[0] != "niell_map") continue;
    UtcTime t;
    std::sscanf(f[1].c_str(), "%d-%d-%d %d:%d:%lf", &t.year, &t.month, &t.day, &t.hour, &t.minute, &t.second);
    const double day_of_year =
        static_cast<double>(days_from_civil(t.year, t.month, t.day) - days_from_civil(t.year, 1, 1)) + 1.0 +
        (t.hour * 3600.0 + t.minute * 60.0 + t.second) / 86400.0;
    const NiellMapping m =
        niell_mapping(day_of_year, deg_to_rad(std::stod(f[2])), std::stod(f[4]), deg_to_rad(std::stod(f[6])));
    const std::size_t semi = f[8].find(';');
    EXPECT_NEAR(m.dry, std::stod(f[8].substr(0, semi)), 1e-12) << line;
    EXPECT_NEAR(m.wet, std::stod(f[8].substr(semi + 1)), 1e-12) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 7);
}

}  // namespace
}  // namespace sumonav::sensors
