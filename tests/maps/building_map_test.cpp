// BuildingMap: line of sight and single reflections against a hand-made canyon with analytic
// answers, the grid walk against brute force over every wall of Kingston's real building file,
// and the polygon reader's rules, report and errors.

#include "sumonav/maps/building_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/building_polygons.hpp"
#include "sumonav/maps/canyon_generator.hpp"
#include "sumonav/maps/net_projection.hpp"

namespace sumonav::maps {
namespace {

using units::deg_to_rad;

const std::string kKingstonBuildings = std::string(SUMONAV_MAPS_DIR) + "/kingston/buildings.poly.xml";

// Unit vector toward a satellite at grid azimuth az (clockwise from +y) and elevation el [rad].
Eigen::Vector3d sky(double az_rad, double el_rad) {
  return {std::cos(el_rad) * std::sin(az_rad), std::cos(el_rad) * std::cos(az_rad), std::sin(el_rad)};
}

ExtrudedBuilding box(const std::string& id, double x0, double y0, double x1, double y1, double h) {
  // Counter-clockwise from the south-west corner: edges 0 south, 1 east, 2 north, 3 west.
  return {id, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, h};
}

// A north-south street 20 m wide (building faces at x = -10 and x = +10), 1 km long, and an
// antenna in its middle at 1.5 m.
struct Canyon {
  double west_h = 30.0;
  double east_h = 30.0;
  double east_y0 = -500.0;
  double east_y1 = 500.0;
  bool kiosk = false;  // a 10 m box at x 4..6, y -1..1 in the street
  double cell_m = 15.0;

  BuildingMap map() const {
    std::vector<ExtrudedBuilding> b{box("west", -40.0, -500.0, -10.0, 500.0, west_h),
                                    box("east", 10.0, east_y0, 40.0, east_y1, east_h)};
    if (kiosk) b.push_back(box("kiosk", 4.0, -1.0, 6.0, 1.0, 10.0));
    return BuildingMap(std::move(b), BuildingMapConfig{cell_m});
  }
};
const Eigen::Vector3d kAntenna(0.0, 0.0, 1.5);
const double kEast = deg_to_rad(90.0);
const double kWest = deg_to_rad(270.0);

TEST(BuildingMapCanyon, LineOfSightAcrossAndAlongTheStreet) {
  for (const double cell : {15.0, 2.0, 50.0}) {
    Canyon c;
    c.cell_m = cell;
    const BuildingMap m = c.map();
    // Across the street the wall is 10 m away: at 30 deg the ray meets it at 1.5 + 5.77 m.
    EXPECT_FALSE(m.line_of_sight(kAntenna, sky(kEast, deg_to_rad(30.0)))) << cell;
    EXPECT_FALSE(m.line_of_sight(kAntenna, sky(kWest, deg_to_rad(30.0)))) << cell;
    // At 70 deg it meets it at 1.5 + 27.47 m, still below the 30 m roof (the boundary is
    // 70.67 deg); at 75 deg it clears it, and so does 70 deg 45 deg off the street's normal
    // (the wall is then 14.1 m away horizontally).
    EXPECT_FALSE(m.line_of_sight(kAntenna, sky(kEast, deg_to_rad(70.0)))) << cell;
    EXPECT_TRUE(m.line_of_sight(kAntenna, sky(kEast, deg_to_rad(75.0)))) << cell;
    EXPECT_TRUE(m.line_of_sight(kAntenna, sky(deg_to_rad(45.0), deg_to_rad(70.0)))) << cell;
    // Along the street the walls are parallel to the ray: visible down to the horizon.
    EXPECT_TRUE(m.line_of_sight(kAntenna, sky(0.0, deg_to_rad(5.0)))) << cell;
    EXPECT_TRUE(m.line_of_sight(kAntenna, sky(deg_to_rad(180.0), deg_to_rad(10.0)))) << cell;
    EXPECT_TRUE(m.line_of_sight(kAntenna, Eigen::Vector3d(0.0, 0.0, 1.0))) << cell;
    EXPECT_FALSE(m.line_of_sight(kAntenna, sky(0.0, 0.0))) << cell;  // the horizon
    // The issue's numbers hold for an antenna in a lane 3 m west of the centre line: the
    // east wall is 13 m away, so 30 deg meets it at 9.0 m and 70 deg passes 37.2 m over it.
    const Eigen::Vector3d in_lane(-3.0, 0.0, 1.5);
    EXPECT_FALSE(m.line_of_sight(in_lane, sky(kEast, deg_to_rad(30.0)))) << cell;
    EXPECT_TRUE(m.line_of_sight(in_lane, sky(kEast, deg_to_rad(70.0)))) << cell;
  }
}

TEST(BuildingMapCanyon, BoundaryElevationIsTheRoofEdge) {
  const BuildingMap m = Canyon{}.map();
  const double boundary = std::atan(28.5 / 10.0);
  for (const double az : {kEast, kWest}) {
    EXPECT_TRUE(m.line_of_sight(kAntenna, sky(az, boundary + 1e-9)));
    EXPECT_FALSE(m.line_of_sight(kAntenna, sky(az, boundary - 1e-9)));
  }
}

TEST(BuildingMapCanyon, FirstBlockageIsTheNearWall) {
  const BuildingMap m = Canyon{}.map();
  const double el = deg_to_rad(30.0);
  const std::optional<Blockage> b = m.first_blockage(kAntenna, sky(kEast, el));
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(m.buildings()[b->building].id, "east");
  EXPECT_EQ(m.facade(b->facade).edge, 3u);  // the west face of the east building
  EXPECT_NEAR(b->distance_m, 10.0 / std::cos(el), 1e-9);
  EXPECT_NEAR(b->point_xyz_m.x(), 10.0, 1e-9);
  EXPECT_NEAR(b->point_xyz_m.y(), 0.0, 1e-9);
  EXPECT_NEAR(b->point_xyz_m.z(), 1.5 + 10.0 * std::tan(el), 1e-9);
  EXPECT_FALSE(m.first_blockage(kAntenna, sky(kEast, deg_to_rad(80.0))).has_value());
  // Below the horizon the Earth blocks.
  const std::optional<Blockage> earth = m.first_blockage(kAntenna, sky(kEast, -0.1));
  ASSERT_TRUE(earth.has_value());
  EXPECT_EQ(earth->building, kNoIndex);
}

// A wall crossed early in the walk may be met far away: a long diagonal building passes
// through the antenna's cell but the ray meets it only at x = 22.5, behind a box at x = 16
// that lies in the next cell. The nearer one must be reported.
TEST(BuildingMapCanyon, FirstBlockageIsTheNearestAcrossCells) {
  const BuildingMap m({ExtrudedBuilding{"diagonal", {{5.0, 8.5}, {45.0, 0.5}, {45.0, 1.0}, {5.0, 9.0}}, 20.0},
                       box("box", 16.0, 4.0, 18.0, 6.0, 20.0)},
                      BuildingMapConfig{10.0});
  const Eigen::Vector3d a(4.5, 5.0, 1.5);
  const double el = deg_to_rad(5.0);
  const std::optional<Blockage> b = m.first_blockage(a, sky(kEast, el));
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(m.buildings()[b->building].id, "box");
  EXPECT_NEAR(b->distance_m, 11.5 / std::cos(el), 1e-9);
}

TEST(BuildingMapCanyon, InsideABuildingThereIsNoSignal) {
  const BuildingMap m = Canyon{}.map();
  EXPECT_EQ(m.building_at(20.0, 0.0), std::optional<std::size_t>(1));
  EXPECT_FALSE(m.building_at(0.0, 0.0).has_value());
  EXPECT_FALSE(m.building_at(1e6, 0.0).has_value());
  EXPECT_TRUE(m.inside_building(20.0, 0.0, 1.5));
  EXPECT_FALSE(m.inside_building(20.0, 0.0, 30.5));  // on the roof
  const Eigen::Vector3d indoors(20.0, 0.0, 1.5);
  // Straight up and at a slope that would leave through the roof: still nothing indoors.
  EXPECT_FALSE(m.line_of_sight(indoors, Eigen::Vector3d(0.0, 0.0, 1.0)));
  EXPECT_FALSE(m.line_of_sight(indoors, sky(kEast, deg_to_rad(80.0))));
  const std::optional<Blockage> b = m.first_blockage(indoors, sky(kEast, deg_to_rad(80.0)));
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->building, 1u);
  EXPECT_EQ(b->facade, kNoIndex);
  EXPECT_FALSE(m.reflection(indoors, sky(kWest, deg_to_rad(60.0))).has_value());
  // On the roof the sky is open.
  EXPECT_TRUE(m.line_of_sight(Eigen::Vector3d(20.0, 0.0, 31.0), sky(kWest, deg_to_rad(20.0))));
}

// Satellite west of the street, alpha off the street's normal toward north, elevation el:
// d = (-cos el cos a, cos el sin a, sin el). The east building's west face (x = 10, outward
// normal n = (-1, 0)) is D = 10 m from the antenna and d.n = cos el cos a, so
//   extra delay = 2 D (d.n) = 2 D cos(el) cos(a),
//   P = A + (D / d.n) d' with d' = (cos el cos a, cos el sin a, sin el)
//     = (10, D tan a, 1.5 + D tan el / cos a).
TEST(BuildingMapCanyon, ReflectionMatchesTheImageMethod) {
  const BuildingMap m = Canyon{}.map();
  for (const double alpha_deg : {0.0, 10.0, -25.0}) {
    for (const double el_deg : {50.0, 60.0, 68.0}) {
      const double a = deg_to_rad(alpha_deg);
      const double el = deg_to_rad(el_deg);
      const Eigen::Vector3d d = sky(kWest + a, el);
      ASSERT_FALSE(m.line_of_sight(kAntenna, d));
      const std::optional<Reflection> r = m.reflection(kAntenna, d);
      ASSERT_TRUE(r.has_value()) << alpha_deg << " " << el_deg;
      EXPECT_EQ(m.buildings()[r->building].id, "east");
      EXPECT_EQ(r->edge, 3u);
      EXPECT_NEAR(r->extra_delay_m, 2.0 * 10.0 * std::cos(el) * std::cos(a), 1e-9);
      EXPECT_NEAR(r->point_xyz_m.x(), 10.0, 1e-9);
      EXPECT_NEAR(r->point_xyz_m.y(), 10.0 * std::tan(a), 1e-9);
      EXPECT_NEAR(r->point_xyz_m.z(), 1.5 + 10.0 * std::tan(el) / std::cos(a), 1e-9);
      EXPECT_NEAR(r->incidence_angle_rad, std::acos(std::cos(el) * std::cos(a)), 1e-9);
      EXPECT_NEAR(r->normal_xy.x(), -1.0, 1e-15);
      const Eigen::Vector3d arrival(std::cos(el) * std::cos(a), std::cos(el) * std::sin(a), std::sin(el));
      EXPECT_NEAR((r->arrival_dir - arrival).norm(), 0.0, 1e-12);
      // The same delay from the plane wave's phase: reaching P, then travelling to A.
      const Eigen::Vector3d ap = r->point_xyz_m - kAntenna;
      EXPECT_NEAR(r->extra_delay_m, ap.norm() - ap.dot(d), 1e-9);
      EXPECT_NEAR(r->distance_m, ap.norm(), 1e-9);
    }
  }
}

TEST(BuildingMapCanyon, ReflectionAboveTheRoofIsRejected) {
  // At 60 deg, alpha 10 deg, P is at z = 1.5 + 17.32 / cos(10 deg) = 19.09 m.
  const Eigen::Vector3d d = sky(kWest + deg_to_rad(10.0), deg_to_rad(60.0));
  Canyon c;
  c.east_h = 19.0;
  EXPECT_FALSE(c.map().reflection(kAntenna, d).has_value());
  c.east_h = 19.2;
  EXPECT_TRUE(c.map().reflection(kAntenna, d).has_value());
}

TEST(BuildingMapCanyon, ReflectionOffTheFacadeIsRejected) {
  // East building only 10 m long (y -5..5): P at y = 10 tan(alpha) is on it for 10 deg
  // (1.76 m), off it for 40 deg (8.39 m).
  Canyon c;
  c.east_y0 = -5.0;
  c.east_y1 = 5.0;
  const BuildingMap m = c.map();
  EXPECT_TRUE(m.reflection(kAntenna, sky(kWest + deg_to_rad(10.0), deg_to_rad(60.0))).has_value());
  const Eigen::Vector3d d40 = sky(kWest + deg_to_rad(40.0), deg_to_rad(60.0));
  ASSERT_FALSE(m.line_of_sight(kAntenna, d40));
  EXPECT_FALSE(m.reflection(kAntenna, d40).has_value());
}

TEST(BuildingMapCanyon, ReflectionWithABlockedLegIsRejected) {
  const Eigen::Vector3d d = sky(kWest + deg_to_rad(10.0), deg_to_rad(60.0));
  Canyon c;
  c.west_h = 40.0;
  // Leg P -> satellite clears the 40 m west roof (it crosses x = -10 at 54 m)...
  ASSERT_TRUE(c.map().reflection(kAntenna, d).has_value());
  // ...but not a 60 m one.
  c.west_h = 60.0;
  EXPECT_FALSE(c.map().reflection(kAntenna, d).has_value());
  // Leg A -> P crosses x = 4 at 8.5 m, below the 10 m kiosk. The kiosk's own west face would
  // reflect, but its leg to the satellite crosses x = -10 at 33 m, under the 40 m roof.
  c.west_h = 40.0;
  c.kiosk = true;
  EXPECT_FALSE(c.map().reflection(kAntenna, d).has_value());
  // With a 30 m west roof the kiosk's reflection is valid, and it is the shorter echo.
  c.west_h = 30.0;
  const BuildingMap m = c.map();
  const std::optional<Reflection> r = m.reflection(kAntenna, d);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(m.buildings()[r->building].id, "kiosk");
  EXPECT_NEAR(r->extra_delay_m, 2.0 * 4.0 * std::cos(deg_to_rad(60.0)) * std::cos(deg_to_rad(10.0)), 1e-9);
}

TEST(BuildingMapCanyon, ReflectionRangeAndDirectionLimits) {
  const BuildingMap m = Canyon{}.map();
  const Eigen::Vector3d d = sky(kWest + deg_to_rad(10.0), deg_to_rad(60.0));
  // P is hypot(10, 1.76) = 10.15 m away horizontally.
  EXPECT_FALSE(m.reflection(kAntenna, d, 10.1).has_value());
  EXPECT_TRUE(m.reflection(kAntenna, d, 10.2).has_value());
  EXPECT_FALSE(m.reflection(kAntenna, Eigen::Vector3d(0.0, 0.0, 1.0)).has_value());
  EXPECT_FALSE(m.reflection(kAntenna, sky(kWest, -0.2)).has_value());
  // Along the street no wall faces the satellite.
  EXPECT_FALSE(m.reflection(kAntenna, sky(0.0, deg_to_rad(20.0))).has_value());
  // Directions need not be unit vectors.
  const std::optional<Reflection> r = m.reflection(kAntenna, 7.0 * d);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->extra_delay_m, 20.0 * std::cos(deg_to_rad(60.0)) * std::cos(deg_to_rad(10.0)), 1e-9);
}

// At a corner two walls reflect a satellite in the south-west: the east building's west face
// (D = 10 m) and the north building's south face (D = 15 m), both with d.n = cos(45) sin(45)
// = 0.5; the south-west block hides the direct path. The smaller delay, 2 x 10 x 0.5 = 10 m,
// wins; with the east roof below its reflection point (1.5 + 14.14 m) the other one, 15 m.
TEST(BuildingMapCanyon, SmallestDelayWinsAmongValidReflections) {
  const Eigen::Vector3d d = sky(deg_to_rad(225.0), deg_to_rad(45.0));
  for (const double east_h : {30.0, 15.0}) {
    const BuildingMap m({box("east", 10.0, -50.0, 40.0, 50.0, east_h), box("north", -50.0, 15.0, 5.0, 45.0, 30.0),
                         box("south-west", -40.0, -40.0, -10.0, -10.0, 30.0)});
    ASSERT_FALSE(m.line_of_sight(kAntenna, d));
    const std::optional<Reflection> r = m.reflection(kAntenna, d);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(m.buildings()[r->building].id, east_h > 20.0 ? "east" : "north");
    EXPECT_NEAR(r->extra_delay_m, east_h > 20.0 ? 10.0 : 15.0, 1e-9);
  }
}

TEST(BuildingMapConstruction, RejectsBadBuildingsAndConfig) {
  EXPECT_THROW(BuildingMap({box("b", 0.0, 0.0, 1.0, 1.0, 0.0)}), DataError);
  EXPECT_THROW(BuildingMap({box("b", 0.0, 0.0, 1.0, 1.0, std::nan(""))}), DataError);
  EXPECT_THROW(BuildingMap({ExtrudedBuilding{"b", {{0.0, 0.0}, {1.0, 0.0}, {0.0, 0.0}}, 5.0}}), DataError);
  EXPECT_THROW(BuildingMap({ExtrudedBuilding{"b", {{0.0, 0.0}, {1.0, 1.0}, {2.0, 2.0}}, 5.0}}), DataError);
  EXPECT_THROW(BuildingMap({box("b", 0.0, 0.0, 1.0, 1.0, 3.0)}, BuildingMapConfig{0.0}), ConfigError);
  // Clockwise rings and closed rings give the same outward normals.
  const BuildingMap cw({ExtrudedBuilding{"b", {{0.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, {1.0, 0.0}, {0.0, 0.0}}, 5.0}});
  ASSERT_EQ(cw.facade_count(), 4u);
  EXPECT_EQ(cw.buildings()[0].footprint_xy_m.size(), 4u);
  EXPECT_NEAR(cw.facade(0).nx, -1.0, 1e-15);  // edge (0,0) -> (0,1) is the west face
  const BuildingMap one({box("b", 0.0, 0.0, 1.0, 1.0, 3.0)});
  const double nan = std::nan("");
  EXPECT_THROW((void)one.line_of_sight(Eigen::Vector3d(nan, 0.0, 1.0), sky(0.0, 0.5)), DataError);
  EXPECT_THROW((void)one.first_blockage(kAntenna, Eigen::Vector3d(nan, 0.0, 1.0)), DataError);
  EXPECT_THROW((void)one.reflection(kAntenna, Eigen::Vector3d(1.0, nan, 1.0)), DataError);
  const BuildingMap empty(std::vector<ExtrudedBuilding>{});
  EXPECT_TRUE(empty.line_of_sight(kAntenna, sky(0.0, 0.1)));
  EXPECT_FALSE(empty.reflection(kAntenna, sky(0.0, 0.1)).has_value());
}

// ---- brute force over every wall of a real map ----

struct Wall {
  Eigen::Vector2d p0, p1, n;
  double h;
  std::size_t building, edge;
};

// Walls straight from the footprints, with outward normals from the ring's orientation:
// nothing of the index is used.
std::vector<Wall> walls_of(const std::vector<ExtrudedBuilding>& buildings) {
  std::vector<Wall> w;
  for (std::size_t b = 0; b < buildings.size(); ++b) {
    const auto& r = buildings[b].footprint_xy_m;
    double area2 = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Eigen::Vector2d& a = r[k];
      const Eigen::Vector2d& c = r[(k + 1) % r.size()];
      area2 += a.x() * c.y() - c.x() * a.y();
    }
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Eigen::Vector2d e = r[(k + 1) % r.size()] - r[k];
      Eigen::Vector2d n(e.y(), -e.x());
      if (area2 < 0.0) n = -n;
      w.push_back({r[k], r[(k + 1) % r.size()], n.normalized(), buildings[b].height_m, b, k});
    }
  }
  return w;
}

bool brute_inside(const std::vector<ExtrudedBuilding>& buildings, const Eigen::Vector3d& a) {
  for (const ExtrudedBuilding& b : buildings) {
    if (a.z() >= b.height_m) continue;
    int winding = 0;
    const auto& r = b.footprint_xy_m;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Eigen::Vector2d& p = r[k];
      const Eigen::Vector2d& q = r[(k + 1) % r.size()];
      const double side = (q.x() - p.x()) * (a.y() - p.y()) - (a.x() - p.x()) * (q.y() - p.y());
      if (p.y() <= a.y() && q.y() > a.y() && side > 0) ++winding;
      if (p.y() > a.y() && q.y() <= a.y() && side < 0) --winding;
    }
    if (winding != 0) return true;
  }
  return false;
}

// Nearest wall (index into walls, horizontal distance) crossed below its roof by the ray
// from o along d (d.z > 0) at horizontal distance in (s0, s1], skipping wall `skip`.
std::optional<std::pair<std::size_t, double>> brute_hit(const std::vector<Wall>& walls, const Eigen::Vector3d& o,
                                                        const Eigen::Vector3d& d, double s0, double s1,
                                                        std::size_t skip) {
  const double h = std::hypot(d.x(), d.y());
  const Eigen::Vector2d v(d.x() / h, d.y() / h);
  const double slope = d.z() / h;
  std::optional<std::pair<std::size_t, double>> best;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    if (k == skip) continue;
    const Eigen::Vector2d e = walls[k].p1 - walls[k].p0;
    const Eigen::Vector2d w = walls[k].p0 - o.head<2>();
    const double den = v.x() * e.y() - v.y() * e.x();
    if (den == 0.0) continue;
    const double s = (w.x() * e.y() - w.y() * e.x()) / den;
    const double u = (w.x() * v.y() - w.y() * v.x()) / den;
    if (u < 0.0 || u > 1.0 || !(s > s0 && s <= s1)) continue;
    if (!(o.z() + s * slope < walls[k].h)) continue;
    if (!best || s < best->second) best = std::pair{k, s};
  }
  return best;
}

struct BruteReflection {
  std::size_t wall;
  double delay;
  int valid;  // how many walls give a valid reflection
};

std::optional<BruteReflection> brute_reflection(const std::vector<Wall>& walls, const Eigen::Vector3d& a,
                                                const Eigen::Vector3d& d, double range) {
  std::optional<BruteReflection> best;
  int valid = 0;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Wall& w = walls[k];
    const double dn = d.x() * w.n.x() + d.y() * w.n.y();
    const double dist = (a.head<2>() - w.p0).dot(w.n);
    if (dn <= 0.0 || dist <= 0.0) continue;
    const Eigen::Vector3d n3(w.n.x(), w.n.y(), 0.0);
    const Eigen::Vector3d dp = d - 2.0 * dn * n3;
    const Eigen::Vector3d p = a + (dist / dn) * dp;
    const Eigen::Vector2d e = w.p1 - w.p0;
    const double u = (p.head<2>() - w.p0).dot(e) / e.squaredNorm();
    if (u < 0.0 || u > 1.0 || !(p.z() < w.h) || (p - a).head<2>().norm() > range) continue;
    const double delay = 2.0 * dist * dn;
    if (brute_hit(walls, a, dp, 0.0, (p - a).head<2>().norm() - 1e-9, k)) continue;
    if (brute_hit(walls, p, d, 1e-9, inf, k)) continue;
    ++valid;
    if (!best || delay < best->delay) best = BruteReflection{k, delay, 0};
  }
  if (best) best->valid = valid;
  return best;
}

class KingstonMap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { file_ = new BuildingFile(read_building_polygons(kKingstonBuildings)); }
  static void TearDownTestSuite() {
    delete file_;
    file_ = nullptr;
  }
  static BuildingFile* file_;
};
BuildingFile* KingstonMap::file_ = nullptr;

// Antenna positions: half in the dense downtown, half anywhere on the map; some indoors.
Eigen::Vector3d random_antenna(RngStream& rng) {
  if (rng.coin()) return {rng.uniform(8300.0, 9300.0), rng.uniform(300.0, 1300.0), rng.uniform(0.5, 3.0)};
  return {rng.uniform(0.0, 12900.0), rng.uniform(0.0, 6250.0), rng.uniform(0.5, 3.0)};
}
Eigen::Vector3d random_direction(RngStream& rng) {
  return sky(rng.uniform(0.0, 2.0 * units::kPi), deg_to_rad(rng.uniform(3.0, 85.0)));
}

TEST_F(KingstonMap, FileLoadsCleanly) {
  const std::string text = read_file(kKingstonBuildings);
  std::size_t polys = 0;
  for (std::size_t at = text.find("<poly "); at != std::string::npos; at = text.find("<poly ", at + 1)) ++polys;
  EXPECT_EQ(file_->report.polys_read, polys);
  EXPECT_EQ(file_->buildings.size(), polys);
  EXPECT_TRUE(file_->report.zero_area.empty());
  EXPECT_TRUE(file_->report.missing_height.empty());
  EXPECT_TRUE(file_->report.self_intersecting.empty());
}

TEST_F(KingstonMap, LineOfSightEqualsBruteForceOverAllWalls) {
  const std::vector<Wall> walls = walls_of(file_->buildings);
  for (const double cell : {15.0, 4.0}) {
    const BuildingMap m(file_->buildings, BuildingMapConfig{cell});
    RngStream rng(20240611);
    int mismatches = 0;
    int blocked = 0;
    int indoor = 0;
    const int rays = 3000;
    for (int k = 0; k < rays; ++k) {
      const Eigen::Vector3d a = random_antenna(rng);
      const Eigen::Vector3d d = random_direction(rng);
      const bool inside = brute_inside(file_->buildings, a);
      const auto hit = brute_hit(walls, a, d, 0.0, std::numeric_limits<double>::infinity(), walls.size());
      const bool expected = !inside && !hit;
      blocked += expected ? 0 : 1;
      indoor += inside ? 1 : 0;
      if (m.line_of_sight(a, d) != expected || m.inside_building(a.x(), a.y(), a.z()) != inside) ++mismatches;
      const std::optional<Blockage> b = m.first_blockage(a, d);
      if (b.has_value() == expected) ++mismatches;
      if (b && !inside && hit) {
        const Wall& w = walls[hit->first];
        const double dist = hit->second / std::hypot(d.x(), d.y());
        if (b->building != w.building || m.facade(b->facade).edge != w.edge || std::abs(b->distance_m - dist) > 1e-9) {
          ++mismatches;
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << "cell " << cell;
    // The sample must exercise both outcomes and the indoor case to mean anything.
    EXPECT_GT(blocked, rays / 10);
    EXPECT_LT(blocked, rays - rays / 10);
    EXPECT_GT(indoor, 10);
  }
}

TEST_F(KingstonMap, ReflectionEqualsBruteForceOverAllWalls) {
  const std::vector<Wall> walls = walls_of(file_->buildings);
  const BuildingMap m(file_->buildings);
  RngStream rng(77);
  int mismatches = 0;
  int found = 0;
  int several = 0;
  int tried = 0;
  while (tried < 400) {
    Eigen::Vector3d a(rng.uniform(8300.0, 9300.0), rng.uniform(300.0, 1300.0), 1.5);
    if (brute_inside(file_->buildings, a)) continue;
    ++tried;
    const Eigen::Vector3d d = random_direction(rng);
    const std::optional<BruteReflection> expected = brute_reflection(walls, a, d, kDefaultReflectionRange_m);
    const std::optional<Reflection> r = m.reflection(a, d);
    if (r.has_value() != expected.has_value()) {
      ++mismatches;
      continue;
    }
    if (!r) continue;
    ++found;
    several += expected->valid > 1 ? 1 : 0;
    const Wall& w = walls[expected->wall];
    if (r->building != w.building || r->edge != w.edge || std::abs(r->extra_delay_m - expected->delay) > 1e-9) {
      ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0);
  // Enough reflections to mean something. (Random street points rarely have two valid
  // walls: parallel faces shadow each other; the smallest-delay rule has its own test.)
  EXPECT_GT(found, 40) << found;
  RecordProperty("reflections", found);
  RecordProperty("with_several_valid_walls", several);
}

// Every field of two reflections, compared exactly: the batch must be the same computation.
bool same_reflection(const std::optional<Reflection>& a, const std::optional<Reflection>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return a->building == b->building && a->edge == b->edge && a->facade == b->facade &&
         a->point_xyz_m == b->point_xyz_m && a->arrival_dir == b->arrival_dir && a->normal_xy == b->normal_xy &&
         a->incidence_angle_rad == b->incidence_angle_rad && a->extra_delay_m == b->extra_delay_m &&
         a->distance_m == b->distance_m;
}

TEST_F(KingstonMap, ReflectionsOfManyDirectionsEqualOneByOne) {
  for (const double cell : {15.0, 4.0}) {
    const BuildingMap m(file_->buildings, BuildingMapConfig{cell});
    RngStream rng(4242);
    int mismatches = 0;
    int found = 0;
    int antennas_with_one = 0;
    for (int k = 0; k < 150; ++k) {
      Eigen::Vector3d a = random_antenna(rng);
      if (k % 10 == 0) a.z() = m.max_height_m() + 0.5;  // above every roof: nothing
      // Up to twice the batch, so a second walk happens; some directions cannot reflect.
      const std::size_t n = 1 + static_cast<std::size_t>(rng.uniform(0.0, 2.0 * BuildingMap::kBatchDirections));
      std::vector<Eigen::Vector3d> dirs;
      for (std::size_t q = 0; q < n; ++q) {
        const double pick = rng.uniform(0.0, 1.0);
        const double az = rng.uniform(0.0, 2.0 * units::kPi);
        if (pick < 0.03) {
          dirs.emplace_back(0.0, 0.0, 2.0);  // the zenith
        } else if (pick < 0.06) {
          dirs.emplace_back(1.0, 0.5, -0.1);  // below the horizon
        } else if (pick < 0.10) {
          dirs.push_back(sky(az, deg_to_rad(rng.uniform(0.01, 3.0))));  // grazing
        } else if (pick < 0.14) {
          dirs.push_back(sky(az, deg_to_rad(rng.uniform(85.0, 89.99))));  // near the zenith
        } else if (pick < 0.20 && !dirs.empty()) {
          // The elevation of the one before (a tie in the batch's order), another azimuth.
          dirs.push_back(sky(az, std::asin(dirs.back().normalized().z())));
        } else {
          dirs.push_back(random_direction(rng) * rng.uniform(0.5, 3.0));  // not normalised
        }
      }
      const double range_m = k % 3 == 0 ? 60.0 : kDefaultReflectionRange_m;
      std::vector<std::optional<Reflection>> batch(n);
      m.reflections(a, dirs, range_m, batch);
      int here = 0;
      for (std::size_t q = 0; q < n; ++q) {
        const std::optional<Reflection> one = m.reflection(a, dirs[q], range_m);
        if (!same_reflection(one, batch[q])) ++mismatches;
        here += one ? 1 : 0;
      }
      found += here;
      antennas_with_one += here > 0 ? 1 : 0;
    }
    EXPECT_EQ(mismatches, 0) << "cell " << cell;
    EXPECT_GT(found, 200) << "cell " << cell;
    EXPECT_GT(antennas_with_one, 30) << "cell " << cell;
  }
}

// More valid facades than a pass keeps, the earliest 16 failing their legs: the search must go
// on to a second pass, alone and in a batch. A fan of 20 short walls south of the antenna, each
// turned to reflect a satellite in the north (30 deg) from 8-55 m away, and a long building
// north of the antenna whose height stops the sky legs of the 16 earliest echoes: a leg from a
// later (further) reflection point meets it higher up.
TEST(BuildingMapReflection, SecondPassFindsTheSeventeenthEcho) {
  const Eigen::Vector3d a(0.0, 0.0, 1.5);
  const double el = deg_to_rad(30.0);
  const Eigen::Vector3d d = sky(0.0, el);
  const double tan_el = std::tan(el);
  std::vector<ExtrudedBuilding> buildings;
  std::vector<double> height_north;  // where each echo's sky leg meets y = 30 m
  for (int k = 0; k < 20; ++k) {
    const double phi = deg_to_rad((k % 2 == 0 ? 1.0 : -1.0) * (1.0 + 1.2 * k));
    const double r = 8.0 + 2.5 * k;
    const Eigen::Vector2d p(-r * std::sin(2.0 * phi), -r * std::cos(2.0 * phi));  // the reflection point
    const Eigen::Vector2d n(std::sin(phi), std::cos(phi));                        // the face's normal
    const Eigen::Vector2d t(n.y(), -n.x());                                       // along the face
    const double half = 0.4;
    const double depth = 0.2;
    // Counter-clockwise: the face (p - half t -> p + half t) then the back.
    buildings.push_back({"w" + std::to_string(k),
                         {p + half * t, p - half * t, p - half * t - depth * n, p + half * t - depth * n},
                         a.z() + r * tan_el + 1.0});
    height_north.push_back(a.z() + (30.0 - p.y() + r) * tan_el);
  }
  std::vector<double> sorted = height_north;
  std::sort(sorted.begin(), sorted.end());
  buildings.push_back(box("north", -200.0, 30.0, 200.0, 40.0, 0.5 * (sorted[15] + sorted[16])));
  const std::vector<Wall> walls = walls_of(buildings);
  const BuildingMap m(buildings);

  const std::optional<BruteReflection> expected = brute_reflection(walls, a, d, kDefaultReflectionRange_m);
  ASSERT_TRUE(expected.has_value());
  // The winner comes after 16 geometric candidates (on their walls, below their roofs, in
  // reach), all of which fail a leg.
  int earlier = 0;
  for (const Wall& w : walls) {
    const double dn = d.x() * w.n.x() + d.y() * w.n.y();
    const double dist = (a.head<2>() - w.p0).dot(w.n);
    if (dn <= 0.0 || dist <= 0.0) continue;
    const Eigen::Vector3d dp = d - 2.0 * dn * Eigen::Vector3d(w.n.x(), w.n.y(), 0.0);
    const Eigen::Vector3d p = a + (dist / dn) * dp;
    const Eigen::Vector2d e = w.p1 - w.p0;
    const double u = (p.head<2>() - w.p0).dot(e) / e.squaredNorm();
    if (u < 0.0 || u > 1.0 || !(p.z() < w.h)) continue;
    earlier += 2.0 * dist * dn < expected->delay ? 1 : 0;
  }
  EXPECT_GE(earlier, 16);
  const std::optional<Reflection> one = m.reflection(a, d);
  ASSERT_TRUE(one.has_value());
  const Wall& w = walls[expected->wall];
  EXPECT_EQ(one->building, w.building);
  EXPECT_EQ(one->edge, w.edge);
  EXPECT_NEAR(one->extra_delay_m, expected->delay, 1e-9);
  // In a batch too (with a second direction, so the shared walk runs), whatever its size.
  for (const std::size_t others : {1U, 7U}) {
    std::vector<Eigen::Vector3d> dirs{d};
    for (std::size_t q = 0; q < others; ++q) {
      const double fq = static_cast<double>(q);
      dirs.push_back(sky(deg_to_rad(40.0 * fq + 10.0), deg_to_rad(20.0 + 5.0 * fq)));
    }
    std::vector<std::optional<Reflection>> batch(dirs.size());
    m.reflections(a, dirs, kDefaultReflectionRange_m, batch);
    EXPECT_TRUE(same_reflection(batch[0], one)) << others;
    for (std::size_t q = 1; q < dirs.size(); ++q) EXPECT_TRUE(same_reflection(batch[q], m.reflection(a, dirs[q])));
  }
}

TEST_F(KingstonMap, ReflectionsRejectMismatchedSpansAndBadDirections) {
  const BuildingMap m(file_->buildings);
  const Eigen::Vector3d a(8800.0, 800.0, 1.5);
  const std::vector<Eigen::Vector3d> dirs{sky(1.0, 0.3), sky(2.0, 0.4)};
  std::vector<std::optional<Reflection>> out(1);
  EXPECT_THROW(m.reflections(a, dirs, kDefaultReflectionRange_m, out), DataError);
  out.resize(2);
  const std::vector<Eigen::Vector3d> bad{sky(1.0, 0.3), {std::nan(""), 0.0, 1.0}};
  EXPECT_THROW(m.reflections(a, bad, kDefaultReflectionRange_m, out), DataError);
  EXPECT_NO_THROW(m.reflections(a, std::span<const Eigen::Vector3d>{}, kDefaultReflectionRange_m,
                                std::span<std::optional<Reflection>>{}));
}

// ---- the polygon reader ----

const char* kSmallPolyFile = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- hand-made: one of each case the reader reports -->
<additional>
    <poly id="ok" type="building" shape="0,0 10,0 10,10 0,10 0,0">
        <param key="height" value="12.5"/>
    </poly>
    <poly id="by-levels" type="Building.Residential" shape="20,0 30,0 30,10 20,10">
        <param key="levels" value="4"/>
    </poly>
    <poly id="by-osm-levels" type="BUILDING" shape="40,0 50,0 50,10 40,10 40,0">
        <param key="levels" value="9"/>
        <param key="building:levels" value="2"/>
    </poly>
    <poly id="no-height" type="building" shape="60,0 70,0 70,10 60,10 60,0"/>
    <poly id="flat" type="building" shape="80,0 85,0 90,0 80,0">
        <param key="height" value="6"/>
    </poly>
    <poly id="bow-tie" type="building" shape="100,0 110,10 110,0 100,20 100,0">
        <param key="height" value="8"/>
    </poly>
    <poly id="lake" type="water" shape="0,50 10,50 10,60"/>
    <poly id="tank" type="industrial" shape="0,80,3 10,80,3 10,90,3">
        <param key="height" value="7.25"/>
    </poly>
</additional>
)";

TEST(BuildingPolygons, SmallFileRulesAndReport) {
  BuildingReadOptions o;
  o.level_height_m = 3.0;
  o.default_height_m = 9.0;
  const BuildingFile f = parse_building_polygons(kSmallPolyFile, "small.poly.xml", o);
  const BuildingLoadReport& r = f.report;
  EXPECT_EQ(r.source, "small.poly.xml");
  EXPECT_EQ(r.polys_read, 8u);
  EXPECT_EQ(r.skipped_not_building, 1u);  // the lake
  EXPECT_EQ(r.buildings_kept, 6u);
  ASSERT_EQ(f.buildings.size(), 6u);
  EXPECT_EQ(r.zero_area, std::vector<std::string>{"flat"});
  EXPECT_EQ(r.self_intersecting, std::vector<std::string>{"bow-tie"});
  EXPECT_EQ(r.missing_height, std::vector<std::string>{"no-height"});
  EXPECT_EQ(r.height_from_levels, (std::vector<std::string>{"by-levels", "by-osm-levels"}));
  const auto height = [&](const std::string& id) {
    for (const ExtrudedBuilding& b : f.buildings) {
      if (b.id == id) return b.height_m;
    }
    return -1.0;
  };
  EXPECT_EQ(height("ok"), 12.5);
  EXPECT_EQ(height("by-levels"), 4 * 3.0);
  EXPECT_EQ(height("by-osm-levels"), 2 * 3.0);  // building:levels wins over levels
  EXPECT_EQ(height("no-height"), 9.0);
  EXPECT_EQ(height("tank"), 7.25);                      // kept for its height although not typed a building
  EXPECT_EQ(f.buildings[0].footprint_xy_m.size(), 4u);  // closing vertex dropped
  EXPECT_EQ(f.buildings[1].footprint_xy_m.size(), 4u);  // open ring as given
  EXPECT_EQ(f.buildings.back().footprint_xy_m[1], Eigen::Vector2d(10.0, 80.0));  // z ignored
  // The kept buildings index without complaint, the bow-tie included.
  EXPECT_NO_THROW(BuildingMap m(f.buildings));
}

// The line in "source:line" where a DataError says it happened.
std::string where_of(const std::string& text, bool strict_heights = false) {
  BuildingReadOptions o;
  o.unusable_height_is_error = strict_heights;
  try {
    parse_building_polygons(text, "t.xml", o);
  } catch (const DataError& e) {
    return e.where() + " | " + e.what();
  }
  return "no error";
}

TEST(BuildingPolygons, ErrorsNameTheLine) {
  const std::string head = "<additional>\n  <poly id=\"a\" type=\"building\"\n";
  // Bad shape number on line 3 (the attribute's line, not the tag's).
  std::string w = where_of(head + "    shape=\"0,0 1,x 1,1\">\n  </poly>\n</additional>\n");
  EXPECT_EQ(w.substr(0, w.find(" | ")), "t.xml:3") << w;
  EXPECT_NE(w.find("'1,x'"), std::string::npos) << w;
  w = where_of(head + "    shape=\"0,0 1,0 1,1 nan,2\"/>\n</additional>\n");
  EXPECT_EQ(w.substr(0, w.find(" | ")), "t.xml:3") << w;
  // Unusable heights are reported (building_sources_test.cpp); strict, they are errors.
  const std::string tall =
      head + "    shape=\"0,0 1,0 1,1\">\n    <param key=\"height\" value=\"tall\"/>\n  </poly>\n</additional>\n";
  EXPECT_EQ(where_of(tall), "no error");
  w = where_of(tall, true);
  EXPECT_EQ(w.substr(0, w.find(" | ")), "t.xml:4") << w;
  EXPECT_NE(w.find("tall"), std::string::npos) << w;
  w = where_of(
      head + "    shape=\"0,0 1,0 1,1\">\n    <param key=\"height\" value=\"-3\"/>\n  </poly>\n</additional>\n", true);
  EXPECT_EQ(w.substr(0, w.find(" | ")), "t.xml:4") << w;
  // Malformed XML.
  w = where_of(head + "    shape=\"0,0 1,0 1,1\">\n</additional>\n");  // </poly> missing
  EXPECT_EQ(w.substr(0, w.find(" | ")), "t.xml:4") << w;
  w = where_of("<additional>\n<poly id=a shape=\"0,0 1,0 1,1\"/>\n</additional>\n");
  EXPECT_EQ(w.substr(0, w.find(" | ")), "t.xml:2") << w;
  w = where_of("<additional>\n\n<poly id=\"a\" shape=\"0,0 1,0 1,1\"\n");
  EXPECT_EQ(w.substr(0, w.find(" | ")), "t.xml:3") << w;
  w = where_of("<additional>\n<!-- never closed\n");
  EXPECT_EQ(w.substr(0, w.find(" | ")), "t.xml:2") << w;
  w = where_of("<additional>\n<poly id=\"a&bogus;\" shape=\"0,0 1,0 1,1\"/>\n</additional>\n");
  EXPECT_EQ(w.substr(0, w.find(" | ")), "t.xml:2") << w;
  w = where_of("<additional>\n<poly type=\"building\" shape=\"0,0 1,0 1,1\"/>\n</additional>\n");
  EXPECT_NE(w.find("without an id"), std::string::npos) << w;
  EXPECT_THROW(read_building_polygons("/nonexistent/buildings.poly.xml"), DataError);
  EXPECT_EQ(where_of("<additional>\n<poly id=\"a&amp;b\" type=\"x\" shape=\"\"/>\n</additional>\n"), "no error");
}

TEST(BuildingPolygons, GeoShapesNeedAndUseTheProjection) {
  // The canyon generator writes lon/lat shapes (geo="1"); placed on a plane at its origin,
  // they come back as the layout's own east/north footprints.
  CanyonConfig config;
  config.blocks_east = 2;
  config.blocks_north = 2;
  const CanyonLayout layout = generate_canyon(config);
  const std::string xml = render_canyon_files(layout).buildings_xml;
  EXPECT_THROW(parse_building_polygons(xml, "canyon"), DataError);
  const NetProjection plane = NetProjection::from_location("0,0", "!", "canyon", config.origin);
  BuildingReadOptions o;
  o.projection = &plane;
  const BuildingFile f = parse_building_polygons(xml, "canyon", o);
  ASSERT_EQ(f.buildings.size(), layout.buildings.size());
  double worst = 0.0;
  for (std::size_t b = 0; b < layout.buildings.size(); ++b) {
    ASSERT_EQ(f.buildings[b].footprint_xy_m.size(), 4u);
    EXPECT_NEAR(f.buildings[b].height_m, layout.buildings[b].height_m, 1e-9);
    for (std::size_t k = 0; k < 4; ++k) {
      const Point2& p = layout.buildings[b].footprint[k];
      worst = std::max(worst, (f.buildings[b].footprint_xy_m[k] - Eigen::Vector2d(p.east_m, p.north_m)).norm());
    }
  }
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace sumonav::maps
