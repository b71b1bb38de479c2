#include "sumonav/core/earth.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sumonav/core/units.hpp"

namespace sumonav::earth {
namespace {

constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
const double kE2 = kF * (2.0 - kF);

// Radii of curvature in closed form (NIMA TR8350.2 section 4).
TEST(Earth, RadiiOfCurvatureMatchClosedForm) {
  EXPECT_NEAR(r_meridian(0.0), kA * (1.0 - kE2), 1e-6);
  EXPECT_NEAR(r_normal(0.0), kA, 1e-6);
  const double polar = kA / std::sqrt(1.0 - kE2);
  EXPECT_NEAR(r_meridian(units::kPi / 2), polar, 1e-6);
  EXPECT_NEAR(r_normal(units::kPi / 2), polar, 1e-6);
  const double lat = units::deg_to_rad(44.2312);  // Kingston, Ontario
  const double w = std::sqrt(1.0 - kE2 * std::sin(lat) * std::sin(lat));
  EXPECT_NEAR(r_meridian(lat), kA * (1.0 - kE2) / (w * w * w), 1e-6);
  EXPECT_NEAR(r_normal(lat), kA / w, 1e-6);
}

// WGS84 normal gravity at the ellipsoid: equator 9.7803253359, pole 9.8321849378 m/s^2.
TEST(Earth, NormalGravityMatchesWgs84Constants) {
  EXPECT_NEAR(gravity_enu(0.0, 0.0).z(), -9.7803253359, 1e-9);
  EXPECT_NEAR(gravity_enu(units::kPi / 2, 0.0).z(), -9.8321849378, 1e-9);
  EXPECT_EQ(gravity_enu(0.7, 0.0).x(), 0.0);
  // Free-air gradient about 3.086e-6 s^-2 near the surface.
  const double dg = gravity_enu(0.7, 1000.0).z() - gravity_enu(0.7, 0.0).z();
  EXPECT_NEAR(dg, 3.086e-3, 0.01e-3);
}

TEST(Earth, EarthRateAndTransportRate) {
  const double lat = 0.77;
  const Eigen::Vector3d w = w_ie_enu(lat);
  EXPECT_DOUBLE_EQ(w.x(), 0.0);
  EXPECT_NEAR(w.norm(), kOmegaIe, 1e-18);
  EXPECT_NEAR(w.z(), kOmegaIe * std::sin(lat), 1e-18);
  const Eigen::Vector3d v(10.0, 20.0, 0.0);
  const Eigen::Vector3d rho = w_en_enu(v, lat, 100.0);
  EXPECT_NEAR(rho.x(), -20.0 / (r_meridian(lat) + 100.0), 1e-18);
  EXPECT_NEAR(rho.y(), 10.0 / (r_normal(lat) + 100.0), 1e-18);
  EXPECT_NEAR(rho.z(), 10.0 * std::tan(lat) / (r_normal(lat) + 100.0), 1e-18);
}

}  // namespace
}  // namespace sumonav::earth
