#pragma once
// Procedural urban canyons: a regular street grid centred on a geodetic origin, buildings that
// fill every block up to the street corridors, and seeded SUMO demand on the grid. Everything
// is laid out in a local ENU tangent plane (east_m, north_m) and converted to WGS84 lon/lat
// with LocalEnuFrame, so the SUMO files carry their own geo-reference. Lengths in m, speeds in
// m/s, times in s, angles in rad (degrees only in the XML text). See docs/canyon_generator.md.
//
// Geometry definitions (the quantities a canyon study sweeps):
//  - street width W: distance between the building faces on the two sides of a street, i.e.
//    the width of the street corridor; it contains the carriageway (2 x lanes x 3.2 m) and a
//    sidewalk/setback on each side.
//  - block size B: side of the built square of a block, from its west face to its east face
//    (and south to north). Street centrelines are therefore B + W apart.
//  - canyon aspect ratio R = H / W, H the building height (heights are drawn per lot);
//    set_aspect_ratio() derives the mean height from it (sumonav map generate --aspect-ratio).
//
// This module writes XML text only; running netconvert is the caller's job (apps/).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::maps {

inline constexpr double kLaneWidth_m = 3.2;          ///< width of every lane written to SUMO
inline constexpr double kMinSidewalkWidth_m = 1.5;   ///< least room per side for a sidewalk
inline constexpr double kMinBuildingHeight_m = 3.0;  ///< one storey; the height truncation
inline constexpr double kMaxGridExtent_m = 20000.0;  ///< tangent-plane layout stays accurate
inline constexpr double kKingstonLat_deg = 44.2312;  ///< default origin: downtown Kingston, ON
inline constexpr double kKingstonLon_deg = -76.4860;

/// File names written into the output folder (the SUMO config refers to them by these names).
inline constexpr const char* kNodesFile = "canyon.nod.xml";
inline constexpr const char* kEdgesFile = "canyon.edg.xml";
inline constexpr const char* kNetFile = "canyon.net.xml";
inline constexpr const char* kBuildingsFile = "buildings.poly.xml";
inline constexpr const char* kRoutesFile = "routes.rou.xml";
inline constexpr const char* kSumoConfigFile = "canyon.sumocfg";

/// Everything that defines a canyon. Defaults are those of `sumonav map generate`.
struct CanyonConfig {
  int blocks_east = 3;           ///< N of --blocks NxM: blocks along east
  int blocks_north = 3;          ///< M of --blocks NxM: blocks along north
  double block_size_m = 80.0;    ///< B, built square of a block, face to face
  double street_width_m = 20.0;  ///< W, building face to building face across a street
  double height_mean_m = 20.0;   ///< mean of the (untruncated) normal height distribution
  double height_sd_m = 5.0;      ///< its standard deviation; 0 gives equal heights
  std::uint64_t seed = 1;        ///< buildings and demand streams derive from it
  Geodetic origin{units::deg_to_rad(kKingstonLat_deg), units::deg_to_rad(kKingstonLon_deg),
                  0.0};         ///< centre of the grid (lat/lon rad; height ignored)
  int lanes_per_direction = 1;  ///< lanes of each direction of every street
  double speed_limit_mps = 50.0 / 3.6;
  int equipped_vehicles = 4;     ///< test vehicles that sumonav equips with sensors
  int background_vehicles = 50;  ///< other traffic
  double duration_s = 600.0;     ///< scenario length: departures lie in [0, duration]
  /// Equipped drive [s]: 0 (default) gives every equipped vehicle a walk for the rest of the
  /// scenario and departures 2 s apart (fewer if they do not fit); D in (0, duration) gives walks
  /// for D s at the speed limit and departures spread evenly over [0, duration - D], so a fleet
  /// of short drives fills the whole scenario (a city-scale study's shape).
  double equipped_drive_s = 0.0;
  double lot_target_m = 25.0;  ///< wanted lot side; a block side holds round((B+g)/(L+g)) lots
  double lot_gap_m = 2.0;      ///< g, gap between neighbouring lots of one block
};

/// Throws ConfigError naming the `sumonav map generate` option of the offending field (the
/// command is how canyons are configured) with the value and the rule it breaks.
void validate(const CanyonConfig& config);

/// The equipped departures' window with equipped_drive_s > 0: (duration - drive) in whole
/// tenths of a second (rounded down, within 1e-6 s of a tenth counting as that tenth).
std::int64_t equipped_window_ds(const CanyonConfig& config);

inline constexpr double kAspectSdFraction = 0.2;  ///< default height sd per mean with R given
inline constexpr double kMaxAspectRatio = 20.0;   ///< largest accepted H / W

/// Sets the heights from a canyon aspect ratio R = H / W (building height over the street
/// width already in `config`, face to face): height_mean_m = R x street_width_m, and
/// height_sd_m = `sd_m` if given, else kAspectSdFraction x the mean. The mean is that of the
/// normal before its truncation at kMinBuildingHeight_m, so the realised mean exceeds it by
/// sd phi(alpha) / (1 - Phi(alpha)), alpha = (3 m - mean) / sd: below 0.01 m whenever the
/// mean is at least 3 m + 2.6 sd. Throws ConfigError("--aspect-ratio") for R not finite in
/// (0, kMaxAspectRatio] or a mean outside [3, 1000] m. Does not validate the rest.
void set_aspect_ratio(CanyonConfig& config, double ratio, std::optional<double> sd_m = std::nullopt);

/// Least street width [m] that holds the carriageway of `lanes_per_direction` lanes each way
/// plus a sidewalk on both sides.
double min_street_width_m(int lanes_per_direction);

/// A street-grid intersection. Index i runs east 0..N, j north 0..M.
struct GridNode {
  std::string id;
  int i = 0;
  int j = 0;
  double east_m = 0.0;
  double north_m = 0.0;
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  int degree = 0;              ///< number of streets meeting here (2 at corners)
  bool traffic_light = false;  ///< every node where three or four streets meet
};

/// One direction of one street between two neighbouring nodes.
struct GridEdge {
  std::string id;
  std::size_t from = 0;  ///< node index
  std::size_t to = 0;    ///< node index
  double length_m = 0.0;
};

/// Point in the local ENU plane.
struct Point2 {
  double east_m = 0.0;
  double north_m = 0.0;
};

/// A building on one lot: an axis-aligned rectangle, counter-clockwise from its south-west
/// corner, extruded to height_m.
struct Building {
  std::string id;
  int block_i = 0;  ///< block index east 0..N-1
  int block_j = 0;  ///< block index north 0..M-1
  std::array<Point2, 4> footprint{};
  double height_m = 0.0;  ///< rounded to 0.01 m, the resolution written to the file
};

enum class VehicleKind : std::uint8_t { equipped, background };

/// One vehicle of the demand; route is a list of edge indices.
struct DemandVehicle {
  std::string id;
  VehicleKind kind = VehicleKind::background;
  double depart_s = 0.0;  ///< multiple of 0.1 s
  std::vector<std::size_t> route;
};

/// The whole canyon in memory. Node index n = j * (N + 1) + i; vehicles sorted by departure.
struct CanyonLayout {
  CanyonConfig config;
  double street_pitch_m = 0.0;  ///< B + W, distance between neighbouring street centrelines
  std::vector<GridNode> nodes;
  std::vector<GridEdge> edges;
  std::vector<std::vector<std::size_t>> out_edges;  ///< per node, edge indices leaving it
  std::vector<Building> buildings;
  std::vector<DemandVehicle> vehicles;
};

/// Builds the grid, the buildings (stream derive(seed, 0, 0, "canyon-buildings")) and the
/// demand. Validates the config first (ConfigError) and the result (DataError).
CanyonLayout generate_canyon(const CanyonConfig& config);

/// The seeded demand of a grid (nodes and edges must be set). Each vehicle draws from its own
/// stream, so adding vehicles of one kind leaves the others unchanged.
std::vector<DemandVehicle> generate_demand(const CanyonLayout& grid);

/// Throws DataError unless every node and footprint coordinate is finite, every departure is
/// finite, in [0, duration] and not before the previous one, and every route is non-empty,
/// uses existing edges, and continues each edge from its end node without turning back.
void validate_layout(const CanyonLayout& layout);

/// Lots per block side for block size B (at least 1).
int lots_per_side(const CanyonConfig& config);

/// The text of every file sumonav writes (the net is netconvert's). Same layout, same bytes.
struct CanyonFiles {
  std::string nodes_xml;
  std::string edges_xml;
  std::string buildings_xml;
  std::string routes_xml;
  std::string sumo_config;
};

/// Validates the layout (DataError) and renders it. Coordinates are written as WGS84 lon/lat
/// in degrees with the shortest text that reads back to the same double.
CanyonFiles render_canyon_files(const CanyonLayout& layout);

}  // namespace sumonav::maps
