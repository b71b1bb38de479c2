#include "sumonav/core/geodesy.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav {
namespace {

using units::deg_to_rad;
using units::rad_to_deg;

// RTKLIB t_coord.c ecef2pos cases, read from ../shared/data/gnss (tolerances 1e-7 deg, 1e-4 m).
TEST(Geodesy, EcefToGeodeticMatchesRtklibVectors) {
  const std::string path = std::string(SUMONAV_GNSS_DATA_DIR) + "/rtklib_t_atmos_vectors.csv";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "sumonav-skip: reference data absent: " << path;
  std::ifstream in(path);
  std::string line;
  int cases = 0;
  while (std::getline(in, line)) {
    if (line.rfind("ecef2pos,", 0) != 0) continue;
    const std::vector<std::string> f = split_csv_line(line);
    ASSERT_EQ(f.size(), 5u) << line;
    std::vector<double> xyz;
    std::stringstream ss(f[1]);
    std::string part;
    while (std::getline(ss, part, ';')) xyz.push_back(std::stod(part));
    ASSERT_EQ(xyz.size(), 3u);
    const Geodetic g = ecef_to_geodetic(Eigen::Vector3d(xyz[0], xyz[1], xyz[2]));
    EXPECT_NEAR(rad_to_deg(g.lat_rad), std::stod(f[2]), 1e-7) << line;
    EXPECT_NEAR(rad_to_deg(g.lon_rad), std::stod(f[3]), 1e-7) << line;
    EXPECT_NEAR(g.h_m, std::stod(f[4]), 1e-4) << line;
    ++cases;
  }
  EXPECT_EQ(cases, 2);
}

TEST(Geodesy, EcefRoundTripAndEquatorCase) {
  const Eigen::Vector3d r = geodetic_to_ecef({0.0, 0.0, 0.0});
  EXPECT_NEAR(r.x(), 6378137.0, 1e-9);
  EXPECT_NEAR(r.y(), 0.0, 1e-9);
  EXPECT_NEAR(r.z(), 0.0, 1e-9);
  const Geodetic p{deg_to_rad(44.2312), deg_to_rad(-76.4860), 93.0};
  const Geodetic q = ecef_to_geodetic(geodetic_to_ecef(p));
  EXPECT_NEAR(q.lat_rad, p.lat_rad, 1e-14);
  EXPECT_NEAR(q.lon_rad, p.lon_rad, 1e-14);
  EXPECT_NEAR(q.h_m, p.h_m, 1e-8);
}

TEST(Geodesy, EcefToEnuRotationIsOrthonormalWithUpAlongNormal) {
  const double lat = 0.77;
  const double lon = -1.33;
  const Eigen::Matrix3d c = rot_ecef_to_enu(lat, lon);
  EXPECT_LT((c * c.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(c.determinant(), 1.0, 1e-15);
  // A point 1 m up the ellipsoid normal is (0, 0, 1) in ENU.
  const Eigen::Vector3d d = geodetic_to_ecef({lat, lon, 1.0}) - geodetic_to_ecef({lat, lon, 0.0});
  const Eigen::Vector3d enu = c * d;
  EXPECT_NEAR(enu.x(), 0.0, 1e-9);
  EXPECT_NEAR(enu.y(), 0.0, 1e-9);
  EXPECT_NEAR(enu.z(), 1.0, 1e-9);
}

TEST(Geodesy, LocalEnuFrameRoundTripsAndMeasuresMetres) {
  const Geodetic origin{deg_to_rad(44.2312), deg_to_rad(-76.4860), 90.0};
  const LocalEnuFrame frame(origin);
  const Eigen::Vector3d r(1234.5, -987.25, 12.0);
  const Eigen::Vector3d back = frame.to_enu(frame.to_geodetic(r));
  EXPECT_LT((back - r).norm(), 1e-8);
  // 1 km north: latitude changes by 1000 / (M + h) rad to first order.
  const Geodetic n = frame.to_geodetic(Eigen::Vector3d(0.0, 1000.0, 0.0));
  const double e2 = 6.69437999014e-3;
  const double s = std::sin(origin.lat_rad);
  const double m = 6378137.0 * (1.0 - e2) / std::pow(1.0 - e2 * s * s, 1.5);
  // Second-order terms (curvature change along the arc) are ~5e-7 of the first.
  EXPECT_NEAR(n.lat_rad - origin.lat_rad, 1000.0 / (m + 90.0), 1e-9);
  const LocalEnuFrame copy = frame;
  EXPECT_LT((copy.to_enu(frame.to_geodetic(r)) - r).norm(), 1e-8);
}

}  // namespace
}  // namespace sumonav
