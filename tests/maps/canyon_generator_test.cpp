// The canyon generator against analytic truth: grid geometry, face-to-face street width,
// street corridors, footprints, height statistics, determinism and demand connectivity.

#include "sumonav/maps/canyon_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/building_map.hpp"

namespace sumonav::maps {
namespace {

CanyonConfig small_config() {
  CanyonConfig c;
  c.blocks_east = 3;
  c.blocks_north = 4;
  c.block_size_m = 80.0;
  c.street_width_m = 20.0;
  c.height_mean_m = 20.0;
  c.height_sd_m = 5.0;
  c.seed = 7;
  return c;
}

double area_m2(const std::array<Point2, 4>& p) {
  double twice = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point2& a = p[k];
    const Point2& b = p[(k + 1) % p.size()];
    twice += a.east_m * b.north_m - b.east_m * a.north_m;
  }
  return 0.5 * twice;
}

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.east_m - o.east_m) * (b.north_m - o.north_m) - (a.north_m - o.north_m) * (b.east_m - o.east_m);
}

bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = cross(c, d, a);
  const double d2 = cross(c, d, b);
  const double d3 = cross(a, b, c);
  const double d4 = cross(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

struct Box {
  double x0, y0, x1, y1;
};

Box box(const Building& b) {
  Box r{1e300, 1e300, -1e300, -1e300};
  for (const Point2& p : b.footprint) {
    r.x0 = std::min(r.x0, p.east_m);
    r.y0 = std::min(r.y0, p.north_m);
    r.x1 = std::max(r.x1, p.east_m);
    r.y1 = std::max(r.y1, p.north_m);
  }
  return r;
}

// All values of attribute `name` in `xml`, in document order.
std::vector<std::string> attributes(const std::string& xml, const std::string& name) {
  std::vector<std::string> out;
  const std::string key = " " + name + "=\"";
  for (std::size_t p = xml.find(key); p != std::string::npos; p = xml.find(key, p + 1)) {
    const std::size_t b = p + key.size();
    out.push_back(xml.substr(b, xml.find('"', b) - b));
  }
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t b = 0;
  for (std::size_t e = s.find(sep); e != std::string::npos; e = s.find(sep, b)) {
    out.push_back(s.substr(b, e - b));
    b = e + 1;
  }
  out.push_back(s.substr(b));
  return out;
}

TEST(CanyonGrid, NodeCountAndSpacingForThreeByFour) {
  const CanyonLayout g = generate_canyon(small_config());
  // (N + 1)(M + 1) nodes; 2 directions of N(M + 1) east-west and M(N + 1) north-south streets.
  ASSERT_EQ(g.nodes.size(), 4u * 5u);
  EXPECT_EQ(g.edges.size(), 2u * (3u * 5u + 4u * 4u));
  EXPECT_DOUBLE_EQ(g.street_pitch_m, 100.0);
  const LocalEnuFrame frame(g.config.origin);
  double sum_e = 0.0, sum_n = 0.0;
  int lights = 0;
  for (const GridNode& n : g.nodes) {
    EXPECT_NEAR(n.east_m, (n.i - 1.5) * 100.0, 1e-12) << n.id;
    EXPECT_NEAR(n.north_m, (n.j - 2.0) * 100.0, 1e-12) << n.id;
    sum_e += n.east_m;
    sum_n += n.north_m;
    lights += n.traffic_light ? 1 : 0;
    // The lon/lat the files get maps back onto the grid point.
    const Eigen::Vector3d r = frame.to_enu(Geodetic{n.lat_rad, n.lon_rad, 0.0});
    EXPECT_NEAR(r.x(), n.east_m, 1e-6) << n.id;
    EXPECT_NEAR(r.y(), n.north_m, 1e-6) << n.id;
  }
  EXPECT_NEAR(sum_e, 0.0, 1e-9);  // centred on the origin
  EXPECT_NEAR(sum_n, 0.0, 1e-9);
  EXPECT_EQ(lights, 20 - 4);  // every node but the four corners
  for (const GridEdge& e : g.edges) {
    const GridNode& a = g.nodes[e.from];
    const GridNode& b = g.nodes[e.to];
    EXPECT_NEAR(std::hypot(b.east_m - a.east_m, b.north_m - a.north_m), 100.0, 1e-9) << e.id;
    EXPECT_EQ(std::abs(a.i - b.i) + std::abs(a.j - b.j), 1) << e.id;
  }
  // Every street is two-way.
  std::set<std::pair<std::size_t, std::size_t>> directed;
  for (const GridEdge& e : g.edges) directed.insert({e.from, e.to});
  for (const GridEdge& e : g.edges) EXPECT_TRUE(directed.count({e.to, e.from})) << e.id;
}

TEST(CanyonBuildings, FaceToFaceStreetWidthEqualsRequested) {
  for (const double w : {9.4, 20.0, 37.3}) {
    for (const double b : {10.0, 55.5, 80.0}) {
      CanyonConfig c = small_config();
      c.street_width_m = w;
      c.block_size_m = b;
      const CanyonLayout g = generate_canyon(c);
      // Faces of each block: west, east, south, north extremes of its lots.
      std::map<std::pair<int, int>, Box> blocks;
      for (const Building& bl : g.buildings) {
        const Box x = box(bl);
        auto [it, fresh] = blocks.try_emplace({bl.block_i, bl.block_j}, x);
        if (!fresh) {
          it->second.x0 = std::min(it->second.x0, x.x0);
          it->second.y0 = std::min(it->second.y0, x.y0);
          it->second.x1 = std::max(it->second.x1, x.x1);
          it->second.y1 = std::max(it->second.y1, x.y1);
        }
      }
      ASSERT_EQ(blocks.size(), 12u);
      int measured = 0;
      for (const auto& [ij, bx] : blocks) {
        EXPECT_NEAR(bx.x1 - bx.x0, b, 1e-9);
        EXPECT_NEAR(bx.y1 - bx.y0, b, 1e-9);
        const auto east = blocks.find({ij.first + 1, ij.second});
        if (east != blocks.end()) {
          EXPECT_NEAR(east->second.x0 - bx.x1, w, 1e-6);
          ++measured;
        }
        const auto north = blocks.find({ij.first, ij.second + 1});
        if (north != blocks.end()) {
          EXPECT_NEAR(north->second.y0 - bx.y1, w, 1e-6);
          ++measured;
        }
      }
      EXPECT_EQ(measured, 2 * 4 + 3 * 3);  // facing block pairs across interior streets
      // Lot by lot as well: every lot on a block's east face has a partner on the next
      // block's west face, in the same row, W away (and likewise north).
      int pairs = 0;
      for (const Building& p : g.buildings) {
        const Box a = box(p);
        const Box& own = blocks.at({p.block_i, p.block_j});
        for (const Building& q : g.buildings) {
          const Box e = box(q);
          if (q.block_i == p.block_i + 1 && q.block_j == p.block_j && a.x1 == own.x1 &&
              e.x0 == blocks.at({q.block_i, q.block_j}).x0 && std::abs(e.y0 - a.y0) < 1e-9) {
            EXPECT_NEAR(e.x0 - a.x1, w, 1e-6) << p.id << " / " << q.id;
            ++pairs;
          }
          if (q.block_j == p.block_j + 1 && q.block_i == p.block_i && a.y1 == own.y1 &&
              e.y0 == blocks.at({q.block_i, q.block_j}).y0 && std::abs(e.x0 - a.x0) < 1e-9) {
            EXPECT_NEAR(e.y0 - a.y1, w, 1e-6) << p.id << " / " << q.id;
            ++pairs;
          }
        }
      }
      EXPECT_EQ(pairs, measured * lots_per_side(c));
    }
  }
}

TEST(CanyonBuildings, NoFootprintIntersectsAStreetCorridor) {
  CanyonConfig c = small_config();
  c.lanes_per_direction = 2;
  c.street_width_m = 16.0;
  const CanyonLayout g = generate_canyon(c);
  const double half = 0.5 * c.street_width_m;
  for (const Building& bl : g.buildings) {
    const Box x = box(bl);
    for (int i = 0; i <= c.blocks_east; ++i) {
      const double centre = (i - 0.5 * c.blocks_east) * g.street_pitch_m;
      const double overlap = std::min(x.x1, centre + half) - std::max(x.x0, centre - half);
      EXPECT_LE(overlap, 1e-9) << bl.id << " enters north-south street " << i;
    }
    for (int j = 0; j <= c.blocks_north; ++j) {
      const double centre = (j - 0.5 * c.blocks_north) * g.street_pitch_m;
      const double overlap = std::min(x.y1, centre + half) - std::max(x.y0, centre - half);
      EXPECT_LE(overlap, 1e-9) << bl.id << " enters east-west street " << j;
    }
  }
}

TEST(CanyonBuildings, FootprintsArePositiveSimpleDisjointLots) {
  const CanyonLayout g = generate_canyon(small_config());
  // B = 80 m, L = 25 m, g = 2 m: round(82 / 27) = 3 lots per side of (80 - 2 x 2) / 3 m.
  ASSERT_EQ(lots_per_side(g.config), 3);
  ASSERT_EQ(g.buildings.size(), 12u * 9u);
  const double lot = (80.0 - 2.0 * 2.0) / 3.0;
  for (const Building& b : g.buildings) {
    EXPECT_NEAR(area_m2(b.footprint), lot * lot, 1e-9) << b.id;  // > 0: counter-clockwise
    EXPECT_FALSE(segments_intersect(b.footprint[0], b.footprint[1], b.footprint[2], b.footprint[3])) << b.id;
    EXPECT_FALSE(segments_intersect(b.footprint[1], b.footprint[2], b.footprint[3], b.footprint[0])) << b.id;
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_GT(cross(b.footprint[k], b.footprint[(k + 1) % 4], b.footprint[(k + 2) % 4]), 0.0)
          << b.id << " is not convex at vertex " << k + 1;
    }
  }
  // Neighbouring lots of one block are the lot gap apart; no two footprints overlap.
  for (std::size_t p = 0; p < g.buildings.size(); ++p) {
    const Box a = box(g.buildings[p]);
    for (std::size_t q = p + 1; q < g.buildings.size(); ++q) {
      const Box b = box(g.buildings[q]);
      const double gap = std::max(std::max(b.x0 - a.x1, a.x0 - b.x1), std::max(b.y0 - a.y1, a.y0 - b.y1));
      EXPECT_GT(gap, 2.0 - 1e-9) << g.buildings[p].id << " / " << g.buildings[q].id;
    }
  }
}

TEST(CanyonBuildings, HeightMeanAndSdMatchRequestWithinStatisticalBounds) {
  CanyonConfig c;
  c.blocks_east = 40;
  c.blocks_north = 40;
  c.block_size_m = 60.0;  // round(62 / 27) = 2: 4 lots per block, 6400 buildings
  c.street_width_m = 20.0;
  c.height_mean_m = 20.0;
  c.height_sd_m = 5.0;  // truncation at 3 m is 3.4 sd away: P = 3e-4, negligible
  c.seed = 11;
  c.background_vehicles = 0;
  c.equipped_vehicles = 0;
  const CanyonLayout g = generate_canyon(c);
  ASSERT_EQ(g.buildings.size(), 6400u);
  double mean = 0.0;
  for (const Building& b : g.buildings) mean += b.height_m;
  mean /= 6400.0;
  double var = 0.0;
  for (const Building& b : g.buildings) var += (b.height_m - mean) * (b.height_m - mean);
  const double sd = std::sqrt(var / 6399.0);
  // 5 standard errors: sd / sqrt(n) for the mean, sd / sqrt(2 n) for the sd.
  EXPECT_NEAR(mean, 20.0, 5.0 * 5.0 / 80.0);
  EXPECT_NEAR(sd, 5.0, 5.0 * 5.0 / std::sqrt(12800.0));
}

TEST(CanyonBuildings, TruncatedHeightsFollowTheTruncatedNormal) {
  CanyonConfig c;
  c.blocks_east = 40;
  c.blocks_north = 40;
  c.block_size_m = 60.0;
  c.height_mean_m = 5.0;
  c.height_sd_m = 5.0;
  c.seed = 3;
  const CanyonLayout g = generate_canyon(c);
  const double n = static_cast<double>(g.buildings.size());
  double mean = 0.0, low = 1e300;
  for (const Building& b : g.buildings) {
    mean += b.height_m;
    low = std::min(low, b.height_m);
  }
  mean /= n;
  double var = 0.0;
  for (const Building& b : g.buildings) var += (b.height_m - mean) * (b.height_m - mean);
  const double sd = std::sqrt(var / (n - 1.0));
  EXPECT_GE(low, 3.0);
  // Normal(mu, s) truncated below at a: alpha = (a - mu) / s, lambda = phi(alpha) / (1 -
  // Phi(alpha)); mean mu + s lambda, variance s^2 (1 + alpha lambda - lambda^2).
  const double alpha = (3.0 - 5.0) / 5.0;
  const double phi = std::exp(-0.5 * alpha * alpha) / std::sqrt(2.0 * units::kPi);
  const double tail = 0.5 * std::erfc(alpha / std::sqrt(2.0));
  const double lambda = phi / tail;
  const double mean_t = 5.0 + 5.0 * lambda;                                     // 7.81 m
  const double sd_t = 5.0 * std::sqrt(1.0 + alpha * lambda - lambda * lambda);  // 3.39 m
  EXPECT_NEAR(mean, mean_t, 5.0 * sd_t / std::sqrt(n));
  EXPECT_NEAR(sd, sd_t, 5.0 * 1.2 * sd_t / std::sqrt(2.0 * n));  // skewed: allow 20 % more
}

TEST(CanyonBuildings, ZeroSdGivesEqualHeights) {
  CanyonConfig c = small_config();
  c.height_mean_m = 12.345;
  c.height_sd_m = 0.0;
  for (const Building& b : generate_canyon(c).buildings) EXPECT_DOUBLE_EQ(b.height_m, 12.35);
}

// ---- canyon aspect ratio R = H / W (sumonav map generate --aspect-ratio) ----

// Mean of normal(mu, s) truncated below at a (the generator's rejection sampling).
double truncated_mean(double mu, double s, double a) {
  if (s == 0.0) return mu;
  const double alpha = (a - mu) / s;
  const double phi = std::exp(-0.5 * alpha * alpha) / std::sqrt(2.0 * units::kPi);
  return mu + s * phi / (0.5 * std::erfc(alpha / std::sqrt(2.0)));
}

double mean_height(const CanyonLayout& g) {
  double sum = 0.0;
  for (const Building& b : g.buildings) sum += b.height_m;
  return sum / static_cast<double>(g.buildings.size());
}

TEST(CanyonAspectRatio, SetsMeanFromStreetWidthAndDefaultSd) {
  CanyonConfig c = small_config();
  c.street_width_m = 25.0;
  set_aspect_ratio(c, 1.5);
  EXPECT_DOUBLE_EQ(c.height_mean_m, 37.5);
  EXPECT_DOUBLE_EQ(c.height_sd_m, 0.2 * 37.5);
  set_aspect_ratio(c, 0.5, 1.25);  // an explicit --height-sd stays as given
  EXPECT_DOUBLE_EQ(c.height_mean_m, 12.5);
  EXPECT_DOUBLE_EQ(c.height_sd_m, 1.25);
  set_aspect_ratio(c, 2.0, 0.0);
  EXPECT_DOUBLE_EQ(c.height_sd_m, 0.0);
  const auto message = [](double ratio, double width) {
    CanyonConfig k = small_config();
    k.street_width_m = width;
    try {
      set_aspect_ratio(k, ratio);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(0.0, 20.0).find("--aspect-ratio: building height over street width must be in (0, 20], got 0"),
            std::string::npos)
      << message(0.0, 20.0);
  EXPECT_NE(message(-1.0, 20.0).find("--aspect-ratio"), std::string::npos);
  EXPECT_NE(message(21.0, 20.0).find("got 21"), std::string::npos);
  EXPECT_NE(message(std::nan(""), 20.0).find("--aspect-ratio"), std::string::npos);
  EXPECT_NE(message(0.1, 20.0).find("--aspect-ratio: 0.1 x street width 20 m gives a mean height of 2 m"),
            std::string::npos)
      << message(0.1, 20.0);
  EXPECT_NE(message(20.0, 60.0).find("1200 m"), std::string::npos);
  EXPECT_NE(message(1.0, -3.0).find("--street-width"), std::string::npos);
  EXPECT_EQ(message(0.15, 20.0), "no error");  // 3 m: the least mean
}

TEST(CanyonAspectRatio, RealisedMeanHeightOverWidthMatchesTarget) {
  // 20 x 20 blocks of 2 x 2 lots: 1600 buildings per ratio; W = 12 m (one lane each way).
  for (const double ratio : {0.25, 0.5, 1.0, 2.0, 3.0}) {
    CanyonConfig c;
    c.blocks_east = 20;
    c.blocks_north = 20;
    c.block_size_m = 60.0;
    c.street_width_m = 12.0;
    c.seed = 5;
    c.equipped_vehicles = 0;
    c.background_vehicles = 0;
    set_aspect_ratio(c, ratio);
    const CanyonLayout g = generate_canyon(c);
    ASSERT_EQ(g.buildings.size(), 1600u);
    const double mu = ratio * 12.0;
    const double sd = 0.2 * mu;
    // The truncation at 3 m lifts the mean of R = 0.25 (mu 3 m, alpha 0) by 0.8 sd = 0.48 m;
    // for R >= 0.5 (alpha <= -2.5) by less than 0.03 m. Rounding to 0.01 m adds < 0.005 m.
    const double expected = truncated_mean(mu, sd, kMinBuildingHeight_m) / 12.0;
    const double tolerance = (5.0 * sd / 40.0 + 0.005) / 12.0;  // 5 standard errors of the mean
    EXPECT_NEAR(mean_height(g) / c.street_width_m, expected, tolerance) << "R = " << ratio;
    if (ratio >= 0.5) {
      EXPECT_NEAR(expected, ratio, 0.03 / 12.0) << "R = " << ratio;
    }
    double low = 1e300;
    for (const Building& b : g.buildings) low = std::min(low, b.height_m);
    EXPECT_GE(low, kMinBuildingHeight_m);
  }
}

// Fraction of the sky above 15 deg elevation seen from an antenna at 1.5 m on the centre line
// of the interior streets, mid-block: equal-solid-angle directions (sin(el) uniform in
// [sin 15 deg, 1], azimuth every 5 deg) tested with BuildingMap::line_of_sight.
double open_sky_fraction(const CanyonLayout& g) {
  std::vector<ExtrudedBuilding> buildings;
  for (const Building& b : g.buildings) {
    ExtrudedBuilding e{b.id, {}, b.height_m};
    for (const Point2& p : b.footprint) e.footprint_xy_m.emplace_back(p.east_m, p.north_m);
    buildings.push_back(std::move(e));
  }
  const BuildingMap map(std::move(buildings));
  const double p = g.street_pitch_m;  // 3 x 3 blocks: interior streets at +-p/2, blocks mid at 0, +-p
  const std::vector<Eigen::Vector3d> antennas = {{-0.5 * p, 0.0, 1.5}, {0.5 * p, 0.0, 1.5}, {0.0, -0.5 * p, 1.5},
                                                 {0.0, 0.5 * p, 1.5},  {-0.5 * p, p, 1.5},  {p, 0.5 * p, 1.5}};
  const double u0 = std::sin(units::deg_to_rad(15.0));
  int visible = 0;
  int total = 0;
  for (const Eigen::Vector3d& a : antennas) {
    for (int k = 0; k < 30; ++k) {
      const double el = std::asin(u0 + (k + 0.5) / 30.0 * (1.0 - u0));
      for (int m = 0; m < 72; ++m) {
        const double az = units::deg_to_rad(5.0 * m + 2.5);
        const Eigen::Vector3d d(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
        visible += map.line_of_sight(a, d) ? 1 : 0;
        ++total;
      }
    }
  }
  return static_cast<double>(visible) / total;
}

// The same directions seen from the centre line of an infinitely long canyon with walls of
// height h at +-w/2: a direction at azimuth az from the street axis is blocked when
// tan(el) < (h - 1.5 m) |sin az| / (w / 2).
double infinite_canyon_open_fraction(double h_m, double w_m) {
  const double u0 = std::sin(units::deg_to_rad(15.0));
  int visible = 0;
  int total = 0;
  for (int k = 0; k < 30; ++k) {
    const double el = std::asin(u0 + (k + 0.5) / 30.0 * (1.0 - u0));
    for (int m = 0; m < 72; ++m) {
      const double az = units::deg_to_rad(5.0 * m + 2.5);
      visible += std::tan(el) >= (h_m - 1.5) * std::abs(std::sin(az)) / (0.5 * w_m) ? 1 : 0;
      ++total;
    }
  }
  return static_cast<double>(visible) / total;
}

TEST(CanyonAspectRatio, SweepRaisesHeightsAndClosesTheSky) {
  std::vector<double> means;
  std::vector<double> open;
  for (const double ratio : {0.5, 1.0, 2.0}) {
    CanyonConfig c = small_config();
    c.blocks_east = 3;
    c.blocks_north = 3;
    set_aspect_ratio(c, ratio);
    const CanyonLayout g = generate_canyon(c);
    means.push_back(mean_height(g));
    open.push_back(open_sky_fraction(g));
    RecordProperty("open_sky_R" + format_number(ratio), format_number(open.back()));
    // Mid-block, the finite blocks add sky down the cross streets (and heights vary by
    // 20 %): measured 0.740, 0.442, 0.236 against 0.709, 0.409, 0.209 for the infinite canyon.
    const double analytic = infinite_canyon_open_fraction(ratio * c.street_width_m, c.street_width_m);
    EXPECT_NEAR(open.back(), analytic + 0.03, 0.03) << "R = " << ratio << ": infinite canyon " << analytic;
  }
  EXPECT_LT(means[0], means[1]);
  EXPECT_LT(means[1], means[2]);
  EXPECT_GT(open[0], open[1]) << open[0] << " " << open[1];
  EXPECT_GT(open[1], open[2]) << open[1] << " " << open[2];
}

TEST(CanyonFilesTest, SameSeedSameBytesOtherSeedDifferent) {
  const CanyonFiles a = render_canyon_files(generate_canyon(small_config()));
  const CanyonFiles b = render_canyon_files(generate_canyon(small_config()));
  EXPECT_EQ(a.nodes_xml, b.nodes_xml);
  EXPECT_EQ(a.edges_xml, b.edges_xml);
  EXPECT_EQ(a.buildings_xml, b.buildings_xml);
  EXPECT_EQ(a.routes_xml, b.routes_xml);
  EXPECT_EQ(a.sumo_config, b.sumo_config);
  CanyonConfig other = small_config();
  other.seed = 8;
  const CanyonFiles c = render_canyon_files(generate_canyon(other));
  EXPECT_NE(a.buildings_xml, c.buildings_xml);
  EXPECT_NE(a.routes_xml, c.routes_xml);
  EXPECT_NE(attributes(a.buildings_xml, "value"), attributes(c.buildings_xml, "value"));
  EXPECT_EQ(attributes(a.nodes_xml, "x"), attributes(c.nodes_xml, "x"));  // geometry is not seeded
  for (const std::string* text : {&a.nodes_xml, &a.edges_xml, &a.buildings_xml, &a.routes_xml, &a.sumo_config}) {
    EXPECT_EQ(text->find("nan"), std::string::npos);
    EXPECT_EQ(text->find("inf"), std::string::npos);
  }
}

TEST(CanyonFilesTest, BuildingsFileHoldsFootprintsInLonLatAndHeights) {
  const CanyonLayout g = generate_canyon(small_config());
  const CanyonFiles f = render_canyon_files(g);
  const std::vector<std::string> shapes = attributes(f.buildings_xml, "shape");
  const std::vector<std::string> types = attributes(f.buildings_xml, "type");
  const std::vector<std::string> keys = attributes(f.buildings_xml, "key");
  const std::vector<std::string> heights = attributes(f.buildings_xml, "value");
  ASSERT_EQ(shapes.size(), g.buildings.size());
  ASSERT_EQ(heights.size(), g.buildings.size());
  const LocalEnuFrame frame(g.config.origin);
  for (std::size_t k = 0; k < g.buildings.size(); ++k) {
    EXPECT_EQ(types[k], "building");
    EXPECT_EQ(keys[k], "height");
    EXPECT_NEAR(std::stod(heights[k]), g.buildings[k].height_m, 1e-12);
    const std::vector<std::string> pts = split(shapes[k], ' ');
    ASSERT_EQ(pts.size(), 5u);  // closed ring
    EXPECT_EQ(pts.front(), pts.back());
    for (std::size_t v = 0; v < 4; ++v) {
      const std::vector<std::string> ll = split(pts[v], ',');
      ASSERT_EQ(ll.size(), 2u);
      const Eigen::Vector3d r =
          frame.to_enu(Geodetic{units::deg_to_rad(std::stod(ll[1])), units::deg_to_rad(std::stod(ll[0])), 0.0});
      EXPECT_NEAR(r.x(), g.buildings[k].footprint[v].east_m, 1e-6);
      EXPECT_NEAR(r.y(), g.buildings[k].footprint[v].north_m, 1e-6);
    }
  }
  EXPECT_NE(f.sumo_config.find("<step-length value=\"0.1\"/>"), std::string::npos);
  EXPECT_NE(f.sumo_config.find("<lanechange.duration value=\"3\"/>"), std::string::npos);
  EXPECT_EQ(attributes(f.edges_xml, "numLanes").front(), "1");
}

TEST(CanyonDemand, DeparturesSortedAndRoutesConnected) {
  CanyonConfig c = small_config();
  c.equipped_vehicles = 6;
  c.background_vehicles = 200;
  c.duration_s = 300.0;
  const CanyonLayout g = generate_canyon(c);
  ASSERT_EQ(g.vehicles.size(), 206u);
  int equipped = 0;
  double previous = 0.0;
  for (const DemandVehicle& v : g.vehicles) {
    EXPECT_GE(v.depart_s, previous) << v.id;
    EXPECT_LE(v.depart_s, 300.0) << v.id;
    EXPECT_NEAR(v.depart_s * 10.0, std::round(v.depart_s * 10.0), 1e-9) << v.id;
    previous = v.depart_s;
    ASSERT_FALSE(v.route.empty());
    for (std::size_t k = 1; k < v.route.size(); ++k) {
      const GridEdge& a = g.edges[v.route[k - 1]];
      const GridEdge& b = g.edges[v.route[k]];
      EXPECT_EQ(a.to, b.from) << v.id << " step " << k;
      EXPECT_NE(b.to, a.from) << v.id << " turns back at step " << k;
    }
    if (v.kind == VehicleKind::equipped) {
      ++equipped;
      // Long enough to keep driving for the whole scenario at the speed limit.
      EXPECT_GE(static_cast<double>(v.route.size()) * g.street_pitch_m, c.duration_s * c.speed_limit_mps);
    } else {
      EXPECT_GE(v.route.size(), 2u);
      EXPECT_LE(v.route.size(), 3u + 4u + 2u);
    }
  }
  EXPECT_EQ(equipped, 6);

  // The same checks on the written text: sorted departures, known edges, consecutive edges
  // meeting at a node ("A-B" then "B-C").
  const CanyonFiles f = render_canyon_files(g);
  const std::vector<std::string> ids = attributes(f.edges_xml, "id");
  const std::set<std::string> known(ids.begin(), ids.end());
  const std::vector<std::string> departs = attributes(f.routes_xml, "depart");
  const std::vector<std::string> routes = attributes(f.routes_xml, "edges");
  ASSERT_EQ(departs.size(), 206u);
  ASSERT_EQ(routes.size(), 206u);
  for (std::size_t k = 1; k < departs.size(); ++k) EXPECT_LE(std::stod(departs[k - 1]), std::stod(departs[k]));
  for (const std::string& r : routes) {
    const std::vector<std::string> edges = split(r, ' ');
    for (std::size_t k = 0; k < edges.size(); ++k) {
      ASSERT_TRUE(known.count(edges[k])) << edges[k];
      if (k == 0) continue;
      const std::string to = edges[k - 1].substr(edges[k - 1].find('-') + 1);
      const std::string from = edges[k].substr(0, edges[k].find('-'));
      EXPECT_EQ(to, from) << edges[k - 1] << " -> " << edges[k];
    }
  }
}

TEST(CanyonDemand, AddingBackgroundTrafficKeepsTheEquippedVehicles) {
  CanyonConfig c = small_config();
  const CanyonLayout a = generate_canyon(c);
  c.background_vehicles += 30;
  const CanyonLayout b = generate_canyon(c);
  const auto routes = [](const CanyonLayout& g) {
    std::map<std::string, std::vector<std::size_t>> m;
    for (const DemandVehicle& v : g.vehicles) m[v.id] = v.route;
    return m;
  };
  const auto ra = routes(a);
  const auto rb = routes(b);
  for (const auto& [id, r] : ra) EXPECT_EQ(rb.at(id), r) << id;
}

TEST(CanyonDemand, EquippedDriveSpreadsShortDrivesOverTheScenario) {
  CanyonConfig c = small_config();
  c.equipped_vehicles = 6;
  c.background_vehicles = 0;
  c.duration_s = 300.0;
  c.equipped_drive_s = 100.0;
  const CanyonLayout g = generate_canyon(c);
  ASSERT_EQ(g.vehicles.size(), 6u);
  // (300 - 100) s over 6 vehicles: 2000 / 6 = 333 tenths of a second apart.
  const double drive_m = 100.0 * c.speed_limit_mps;
  const auto edges = static_cast<std::size_t>(std::ceil(drive_m / g.street_pitch_m) + 1.0);
  for (std::size_t k = 0; k < g.vehicles.size(); ++k) {
    const DemandVehicle& v = g.vehicles[k];
    EXPECT_EQ(v.id, "equipped_" + std::to_string(k));
    EXPECT_NEAR(v.depart_s, 33.3 * static_cast<double>(k), 1e-9) << v.id;
    EXPECT_EQ(v.route.size(), edges) << v.id;
  }
  // The walks start as those of the whole-scenario drives (the same stream), only shorter.
  c.equipped_drive_s = 0.0;
  const CanyonLayout whole = generate_canyon(c);
  for (std::size_t k = 0; k < g.vehicles.size(); ++k) {
    EXPECT_NEAR(whole.vehicles[k].depart_s, 2.0 * static_cast<double>(k), 1e-9);
    ASSERT_GT(whole.vehicles[k].route.size(), edges);
    EXPECT_TRUE(std::equal(g.vehicles[k].route.begin(), g.vehicles[k].route.end(), whole.vehicles[k].route.begin()));
  }
  const CanyonFiles f = render_canyon_files(generate_canyon([&] {
    CanyonConfig d = c;
    d.equipped_drive_s = 100.0;
    return d;
  }()));
  EXPECT_NE(f.routes_xml.find("duration 300 s, equipped drive 100 s, seed 7"), std::string::npos);
  EXPECT_EQ(render_canyon_files(whole).routes_xml.find("equipped drive"), std::string::npos);
}

TEST(CanyonValidation, ConfigErrorsNameTheOption) {
  const auto message = [](const CanyonConfig& c) {
    try {
      validate(c);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CanyonConfig c = small_config();
  c.lanes_per_direction = 2;
  c.street_width_m = 15.7;  // 2 x 2 x 3.2 + 2 x 1.5 = 15.8
  EXPECT_NE(message(c).find("--street-width: 15.7 m is too narrow for 2 lane(s)"), std::string::npos) << message(c);
  EXPECT_NE(message(c).find("= 15.8 m"), std::string::npos) << message(c);
  c.street_width_m = 15.8;
  EXPECT_EQ(message(c), "no error");
  EXPECT_DOUBLE_EQ(min_street_width_m(1), 9.4);
  c = small_config();
  c.block_size_m = 0.0;
  EXPECT_NE(message(c).find("--block-size: must be a positive length"), std::string::npos);
  c = small_config();
  c.height_sd_m = -0.5;
  EXPECT_NE(message(c).find("--height-sd: must be in [0, 1000] m, got -0.5"), std::string::npos);
  c = small_config();
  c.height_mean_m = 2.0;
  EXPECT_NE(message(c).find("--height-mean"), std::string::npos);
  c = small_config();
  c.blocks_east = 0;
  EXPECT_NE(message(c).find("--blocks"), std::string::npos);
  c = small_config();
  c.street_width_m = std::nan("");
  EXPECT_NE(message(c).find("--street-width"), std::string::npos);
  c = small_config();
  c.equipped_drive_s = 600.0;
  EXPECT_NE(message(c).find("--equipped-drive: must be 0 (the whole scenario) or in (0, --duration 600) s, got 600"),
            std::string::npos)
      << message(c);
  c.equipped_drive_s = -1.0;
  EXPECT_NE(message(c).find("--equipped-drive"), std::string::npos);
  // 4 equipped departures (small_config) need 0.4 s: 599.7 s leaves 0.3 s.
  c.equipped_drive_s = 599.7;
  EXPECT_NE(message(c).find("--equipped-drive: leaves 0.3 s (--duration - --equipped-drive) for 4 equipped "
                            "departures; they need at least 0.1 s each"),
            std::string::npos)
      << message(c);
  c.equipped_drive_s = 599.6;  // 0.4 s, not 0.39999... s rounded down to 0.3
  EXPECT_EQ(message(c), "no error");
  EXPECT_EQ(equipped_window_ds(c), 4);
  c = small_config();
  c.blocks_east = 100;
  c.block_size_m = 400.0;
  EXPECT_NE(message(c).find("tangent-plane"), std::string::npos);
}

TEST(CanyonValidation, BrokenLayoutsAreDataErrors) {
  const CanyonLayout good = generate_canyon(small_config());
  const auto fails = [](const CanyonLayout& g, const std::string& expect) {
    try {
      render_canyon_files(g);
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "no DataError for " << expect;
  };
  CanyonLayout g = good;
  std::swap(g.vehicles[0].depart_s, g.vehicles[5].depart_s);
  fails(g, "before the previous vehicle");
  g = good;
  g.vehicles[1].route.push_back(g.vehicles[1].route.front());
  fails(g, "do not meet");
  g = good;
  g.vehicles[2].depart_s = std::nan("");
  fails(g, "routes.rou.xml vehicle '" + good.vehicles[2].id + "'");
  g = good;
  g.buildings[3].footprint[2].east_m = std::nan("");
  fails(g, "non-finite footprint vertex");
  g = good;
  g.nodes[4].lat_rad = std::nan("");
  fails(g, "non-finite coordinate");
  g = good;
  g.vehicles[0].route.clear();
  fails(g, "empty route");
}

}  // namespace
}  // namespace sumonav::maps
