// Seeded SUMO demand on the canyon grid, and the consistency check of a whole layout.
//
// Routes are random walks on the grid that never turn back on the street they came from, so
// consecutive edges always meet at a junction and a grid always offers a next edge (every node
// has at least two streets). Equipped vehicles get walks long enough to keep driving for the
// whole scenario (or for --equipped-drive) at the speed limit; background vehicles make short
// trips at random times.

#include <algorithm>
#include <cmath>
#include <set>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/core/seed_tree.hpp"
#include "sumonav/maps/canyon_generator.hpp"

namespace sumonav::maps {
namespace {

constexpr std::size_t kMaxRouteEdges = 20000;
constexpr std::int64_t kEquippedSpacing_ds = 20;  // 2 s between equipped departures

std::vector<std::size_t> random_walk(const CanyonLayout& g, RngStream& rng, std::size_t edges) {
  std::vector<std::size_t> route;
  route.reserve(edges);
  route.push_back(static_cast<std::size_t>(rng.uniform_index(g.edges.size())));
  std::vector<std::size_t> next;
  while (route.size() < edges) {
    const GridEdge& cur = g.edges[route.back()];
    next.clear();
    for (const std::size_t e : g.out_edges[cur.to]) {
      if (g.edges[e].to != cur.from) next.push_back(e);
    }
    if (next.empty()) break;  // unreachable on a grid; validate_layout would report it
    route.push_back(next[static_cast<std::size_t>(rng.uniform_index(next.size()))]);
  }
  return route;
}

}  // namespace

std::int64_t equipped_window_ds(const CanyonConfig& c) {
  return static_cast<std::int64_t>(std::floor((c.duration_s - c.equipped_drive_s) * 10.0 + 1e-5));
}

std::vector<DemandVehicle> generate_demand(const CanyonLayout& g) {
  const CanyonConfig& c = g.config;
  // Departures are whole tenths of a second, the simulation step, so no vehicle waits for
  // a step boundary and the text is exact.
  const auto duration_ds = static_cast<std::int64_t>(std::floor(c.duration_s * 10.0));
  struct Draft {
    std::int64_t depart_ds;
    DemandVehicle v;
  };
  std::vector<Draft> drafts;
  drafts.reserve(static_cast<std::size_t>(c.equipped_vehicles + c.background_vehicles));

  const bool whole_scenario = c.equipped_drive_s <= 0.0;
  std::int64_t spacing_ds = 0;
  if (c.equipped_vehicles > 0) {
    const std::int64_t window_ds = whole_scenario ? duration_ds : equipped_window_ds(c);
    spacing_ds = whole_scenario ? std::min<std::int64_t>(kEquippedSpacing_ds, duration_ds / c.equipped_vehicles)
                                : window_ds / c.equipped_vehicles;
  }
  const double drive_m = (whole_scenario ? c.duration_s : c.equipped_drive_s) * c.speed_limit_mps;
  const auto long_route = static_cast<std::size_t>(
      std::min(static_cast<double>(kMaxRouteEdges), std::ceil(drive_m / g.street_pitch_m) + 1.0));
  for (int k = 0; k < c.equipped_vehicles; ++k) {
    RngStream rng = seeds::canyon_equipped_route(c.seed, static_cast<std::uint64_t>(k));
    Draft d{k * spacing_ds, {}};
    d.v.id = "equipped_" + std::to_string(k);
    d.v.kind = VehicleKind::equipped;
    d.v.route = random_walk(g, rng, long_route);
    drafts.push_back(std::move(d));
  }
  const auto max_trip = static_cast<std::uint64_t>(c.blocks_east + c.blocks_north + 1);  // 2 .. N + M + 2 edges
  for (int k = 0; k < c.background_vehicles; ++k) {
    RngStream rng = seeds::canyon_background_trip(c.seed, static_cast<std::uint64_t>(k));
    Draft d{static_cast<std::int64_t>(rng.uniform_index(static_cast<std::uint64_t>(duration_ds) + 1)), {}};
    d.v.id = "background_" + std::to_string(k);
    d.v.kind = VehicleKind::background;
    d.v.route = random_walk(g, rng, 2 + static_cast<std::size_t>(rng.uniform_index(max_trip)));
    drafts.push_back(std::move(d));
  }
  // SUMO requires route files sorted by departure; stable so that ties keep equipped first.
  std::stable_sort(drafts.begin(), drafts.end(),
                   [](const Draft& a, const Draft& b) { return a.depart_ds < b.depart_ds; });
  std::vector<DemandVehicle> out;
  out.reserve(drafts.size());
  for (Draft& d : drafts) {
    d.v.depart_s = static_cast<double>(d.depart_ds) / 10.0;
    out.push_back(std::move(d.v));
  }
  return out;
}

void validate_layout(const CanyonLayout& g) {
  for (const GridNode& n : g.nodes) {
    if (!std::isfinite(n.east_m) || !std::isfinite(n.north_m) || !std::isfinite(n.lat_rad) ||
        !std::isfinite(n.lon_rad)) {
      throw DataError(std::string(kNodesFile) + " node '" + n.id + "'",
                      "non-finite coordinate (east " + format_number(n.east_m) + " m, north " +
                          format_number(n.north_m) + " m, lat " + format_number(n.lat_rad) + " rad, lon " +
                          format_number(n.lon_rad) + " rad)");
    }
  }
  for (const GridEdge& e : g.edges) {
    if (e.from >= g.nodes.size() || e.to >= g.nodes.size() || e.from == e.to) {
      throw DataError(std::string(kEdgesFile) + " edge '" + e.id + "'", "bad end nodes");
    }
  }
  for (const Building& b : g.buildings) {
    for (const Point2& p : b.footprint) {
      if (!std::isfinite(p.east_m) || !std::isfinite(p.north_m)) {
        throw DataError(std::string(kBuildingsFile) + " building '" + b.id + "'", "non-finite footprint vertex");
      }
    }
    if (!std::isfinite(b.height_m) || b.height_m < kMinBuildingHeight_m) {
      throw DataError(std::string(kBuildingsFile) + " building '" + b.id + "'",
                      "height " + format_number(b.height_m) +
                          " m is not a finite value >= " + format_number(kMinBuildingHeight_m) + " m");
    }
  }
  std::set<std::string> ids;
  double previous_s = 0.0;
  for (const DemandVehicle& v : g.vehicles) {
    const std::string where = std::string(kRoutesFile) + " vehicle '" + v.id + "'";
    if (!ids.insert(v.id).second) throw DataError(where, "duplicate vehicle id");
    if (!std::isfinite(v.depart_s) || v.depart_s < 0.0 || v.depart_s > g.config.duration_s) {
      throw DataError(where, "departure " + format_number(v.depart_s) + " s is outside [0, " +
                                 format_number(g.config.duration_s) + "] s");
    }
    if (v.depart_s < previous_s) {
      throw DataError(where, "departure " + format_number(v.depart_s) + " s is before the previous vehicle's " +
                                 format_number(previous_s) + " s (SUMO needs them sorted)");
    }
    previous_s = v.depart_s;
    if (v.route.empty()) throw DataError(where, "empty route");
    for (std::size_t k = 0; k < v.route.size(); ++k) {
      if (v.route[k] >= g.edges.size()) {
        throw DataError(where, "route edge " + std::to_string(k) + " has index " + std::to_string(v.route[k]) +
                                   ", the grid has " + std::to_string(g.edges.size()) + " edges");
      }
      if (k == 0) continue;
      const GridEdge& a = g.edges[v.route[k - 1]];
      const GridEdge& b = g.edges[v.route[k]];
      if (a.to != b.from) {
        throw DataError(where, "route edges '" + a.id + "' and '" + b.id + "' do not meet");
      }
      if (b.to == a.from) {
        throw DataError(where, "route turns back from '" + a.id + "' onto '" + b.id + "'");
      }
    }
  }
}

}  // namespace sumonav::maps
