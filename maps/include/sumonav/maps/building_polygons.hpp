#pragma once
// Reading buildings from a SUMO polygon (additional) file:
//
//   <poly id="b1" type="building" shape="x,y x,y ..." [geo="1"]>
//       <param key="height" value="12.5"/>
//   </poly>
//
// It is what the canyon generator writes, what netedit saves (an <additional> or <polygons>
// root; color, fill, layer, lineWidth, imgFile, angle ... attributes are ignored) and what
// polyconvert writes from OpenStreetMap: with `--all-attributes` every OSM tag of a way
// becomes a <param> (height="12.5", height="20 m", building:levels="4"); with
// `--osm.keep-full-type` the type is "building.yes", "building.apartments", ...
//
// Rules (docs/buildings.md), shared with the GeoJSON reader (building_geojson.hpp):
//  - A <poly> is a building when its type contains "building" (any case) or when it has a
//    "height" param; other polys are skipped and counted.
//  - Shape: space-separated "x,y" (or "x,y,z", z ignored) in net coordinates [m]; with
//    geo="1"/"true" they are "lon,lat" [deg] and are projected with the net's NetProjection,
//    which the caller must then pass. The ring may be closed (last = first) or not.
//  - Height [m]: param "height" (a length: "12", "12.5 m", "12m", "40 ft", "12'6\""); else
//    param "building:levels" or "levels" (a positive number) times level_height_m; else
//    default_height_m (reported as missing). A height or levels value that does not parse, or
//    is not positive, is reported in `unusable_height` with its id and text, and the next rule
//    applies (or, with unusable_height_is_error, it is a DataError with "file:line").
//  - Footprints of zero area (< 1e-6 m^2, or fewer than 3 distinct vertices) are dropped and
//    reported; self-intersecting ones are kept (their walls still block) and reported.
//  - Malformed XML, a bad number in a shape, a poly without id or shape: DataError with
//    "file:line".

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sumonav/maps/building_map.hpp"

namespace sumonav::maps {

class NetProjection;

struct BuildingReadOptions {
  double level_height_m = 3.0;     ///< storey height for "levels" params [m]
  double default_height_m = 10.0;  ///< height of a building without height or levels [m]
  /// Needed for geo="1" shapes (lon,lat) and for GeoJSON; must outlive the call.
  const NetProjection* projection = nullptr;
  /// When true, a height or levels value that cannot be used is a DataError instead of a
  /// report entry.
  bool unusable_height_is_error = false;
};

/// A height or levels value the reader could not use.
struct UnusableHeight {
  std::string id;     ///< building id
  std::string key;    ///< "height", "building:levels" or "levels"
  std::string value;  ///< the text as found
  std::string where;  ///< "file:line" (XML) or "file: feature N" (GeoJSON)
};

/// What the reader found, for the caller to show or act on (nothing is printed).
struct BuildingLoadReport {
  std::string source;                           ///< file name (or the label given)
  std::size_t polys_read = 0;                   ///< <poly> elements, or GeoJSON features, in the file
  std::size_t buildings_kept = 0;               ///< buildings returned
  std::size_t skipped_not_building = 0;         ///< polys neither typed building nor with a height
  std::vector<std::string> height_from_levels;  ///< ids whose height came from levels
  std::vector<std::string> missing_height;      ///< ids given default_height_m
  std::vector<std::string> zero_area;           ///< ids dropped: zero-area footprint
  std::vector<std::string> self_intersecting;   ///< ids kept with a self-intersecting ring
  std::vector<UnusableHeight> unusable_height;  ///< values that did not parse or were <= 0
  std::vector<std::string> holes_ignored;       ///< GeoJSON ids whose inner rings were dropped
};

struct BuildingFile {
  std::vector<ExtrudedBuilding> buildings;
  BuildingLoadReport report;
};

/// Reads a polygon file. Throws DataError naming the path when it cannot be read.
BuildingFile read_building_polygons(const std::string& path, const BuildingReadOptions& options = {});
/// Parses polygon-file text; `source` names it in errors and in the report.
BuildingFile parse_building_polygons(const std::string& xml_text, const std::string& source,
                                     const BuildingReadOptions& options = {});

/// A length as OSM tags write it, in metres: "12", "12.5", "+12", "12 m", "12m", "12 metres",
/// "40 ft", "40'", "12'6\"" (feet and inches). nullopt when the text is anything else
/// (e.g. "12,5", "tall", "3;4") or the length is not finite and positive.
std::optional<double> parse_height_m(std::string_view text);
/// A storey count: a finite positive number ("4", "4.5"); nullopt otherwise.
std::optional<double> parse_levels(std::string_view text);

/// One raw tag value of a footprint, for apply_height_rules.
struct HeightTag {
  std::string key;
  std::string value;
  std::string where;  ///< location for the report and errors
};

/// The rules every reader shares: resolves the height from the `height` and `levels` tags
/// (either may be absent), drops a zero-area ring, flags a self-intersecting one, and adds the
/// building (ring in net x/y [m], closing vertex optional) and the report entries to `out`.
/// Validates nothing about the options (the readers do that once).
void add_building(BuildingFile& out, std::string id, const std::vector<Eigen::Vector2d>& ring,
                  const std::optional<HeightTag>& height, const std::optional<HeightTag>& levels,
                  const BuildingReadOptions& options);
/// Throws ConfigError unless the level and default heights are finite and positive.
void validate(const BuildingReadOptions& options);

}  // namespace sumonav::maps
