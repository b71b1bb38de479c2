// The canyon's street grid and buildings in the local ENU plane, and their lon/lat.

#include "sumonav/maps/canyon_generator.hpp"

#include <cmath>

#include "sumonav/core/rng.hpp"
#include "sumonav/core/seed_tree.hpp"

namespace sumonav::maps {
namespace {

std::string node_id(int i, int j) { return "J" + std::to_string(i) + "_" + std::to_string(j); }

// Street centreline coordinate k (0..blocks) along one axis; the grid is centred on the origin.
double centreline_m(int k, int blocks, double pitch_m) { return (k - 0.5 * blocks) * pitch_m; }

void build_grid(CanyonLayout& g) {
  const CanyonConfig& c = g.config;
  const LocalEnuFrame frame(Geodetic{c.origin.lat_rad, c.origin.lon_rad, 0.0});
  const int ni = c.blocks_east + 1;
  const int nj = c.blocks_north + 1;
  g.nodes.reserve(static_cast<std::size_t>(ni * nj));
  for (int j = 0; j < nj; ++j) {
    for (int i = 0; i < ni; ++i) {
      GridNode n;
      n.id = node_id(i, j);
      n.i = i;
      n.j = j;
      n.east_m = centreline_m(i, c.blocks_east, g.street_pitch_m);
      n.north_m = centreline_m(j, c.blocks_north, g.street_pitch_m);
      // Up = 0 in the tangent plane: the grid is flat there, and SUMO gets lon/lat only.
      const Geodetic p = frame.to_geodetic(Eigen::Vector3d(n.east_m, n.north_m, 0.0));
      n.lat_rad = p.lat_rad;
      n.lon_rad = p.lon_rad;
      n.degree = (i > 0) + (i < ni - 1) + (j > 0) + (j < nj - 1);
      n.traffic_light = n.degree >= 3;
      g.nodes.push_back(std::move(n));
    }
  }
  const auto index = [ni](int i, int j) { return static_cast<std::size_t>(j * ni + i); };
  g.out_edges.assign(g.nodes.size(), {});
  // Per node: east, north, west, south neighbour, so every node lists its streets in the same
  // order and the seeded route choices do not depend on container details.
  constexpr std::array<std::array<int, 2>, 4> kSteps{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};
  for (int j = 0; j < nj; ++j) {
    for (int i = 0; i < ni; ++i) {
      for (const auto& s : kSteps) {
        const int ti = i + s[0];
        const int tj = j + s[1];
        if (ti < 0 || ti >= ni || tj < 0 || tj >= nj) continue;
        GridEdge e;
        e.from = index(i, j);
        e.to = index(ti, tj);
        e.id = g.nodes[e.from].id + "-" + g.nodes[e.to].id;
        e.length_m = g.street_pitch_m;
        g.out_edges[e.from].push_back(g.edges.size());
        g.edges.push_back(std::move(e));
      }
    }
  }
}

// Heights are normal(mean, sd) truncated below at kMinBuildingHeight_m by rejection (not
// clamping, which would pile lots onto exactly 3 m). validate() keeps mean >= 3 m, so at least
// half of the draws are accepted.
double draw_height_m(RngStream& rng, double mean_m, double sd_m) {
  double h = rng.normal(mean_m, sd_m);
  while (h < kMinBuildingHeight_m) h = rng.normal(mean_m, sd_m);
  // The file holds centimetres; keep the layout equal to what is written.
  return std::round(h * 100.0) / 100.0;
}

// Lot boundaries along one side of a block, from face_lo to face_hi: k lots with gaps. The
// outer faces are the block faces themselves, so the face-to-face street width is exact.
std::vector<std::array<double, 2>> lot_spans(double face_lo, double face_hi, int k, double gap) {
  const double lot = (face_hi - face_lo - (k - 1) * gap) / k;
  std::vector<std::array<double, 2>> spans;
  spans.reserve(static_cast<std::size_t>(k));
  for (int a = 0; a < k; ++a) {
    const double lo = a == 0 ? face_lo : face_lo + a * (lot + gap);
    const double hi = a == k - 1 ? face_hi : face_lo + a * (lot + gap) + lot;
    spans.push_back({lo, hi});
  }
  return spans;
}

void build_buildings(CanyonLayout& g) {
  const CanyonConfig& c = g.config;
  RngStream rng = seeds::canyon_buildings(c.seed);
  const int k = lots_per_side(c);
  const double half_w = 0.5 * c.street_width_m;
  g.buildings.reserve(static_cast<std::size_t>(c.blocks_east * c.blocks_north * k * k));
  for (int bj = 0; bj < c.blocks_north; ++bj) {
    const double south = centreline_m(bj, c.blocks_north, g.street_pitch_m) + half_w;
    const double north = centreline_m(bj + 1, c.blocks_north, g.street_pitch_m) - half_w;
    const auto rows = lot_spans(south, north, k, c.lot_gap_m);
    for (int bi = 0; bi < c.blocks_east; ++bi) {
      const double west = centreline_m(bi, c.blocks_east, g.street_pitch_m) + half_w;
      const double east = centreline_m(bi + 1, c.blocks_east, g.street_pitch_m) - half_w;
      const auto cols = lot_spans(west, east, k, c.lot_gap_m);
      for (std::size_t b = 0; b < rows.size(); ++b) {
        for (std::size_t a = 0; a < cols.size(); ++a) {
          Building bl;
          bl.id =
              "b" + std::to_string(bi) + "_" + std::to_string(bj) + "_" + std::to_string(a) + "_" + std::to_string(b);
          bl.block_i = bi;
          bl.block_j = bj;
          const auto [x0, x1] = cols[a];
          const auto [y0, y1] = rows[b];
          bl.footprint = {Point2{x0, y0}, Point2{x1, y0}, Point2{x1, y1}, Point2{x0, y1}};
          bl.height_m = draw_height_m(rng, c.height_mean_m, c.height_sd_m);
          g.buildings.push_back(std::move(bl));
        }
      }
    }
  }
}

}  // namespace

CanyonLayout generate_canyon(const CanyonConfig& config) {
  validate(config);
  CanyonLayout g;
  g.config = config;
  g.street_pitch_m = config.block_size_m + config.street_width_m;
  build_grid(g);
  build_buildings(g);
  g.vehicles = generate_demand(g);
  validate_layout(g);
  return g;
}

}  // namespace sumonav::maps
