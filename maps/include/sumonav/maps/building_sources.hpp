#pragma once
// One entry point for every building footprint format sumonav reads, chosen by the file
// name's extension (any case):
//   .geojson, .json  -> GeoJSON FeatureCollection (building_geojson.hpp)
//   .xml             -> SUMO polygon / additional file: the canyon generator's
//                       buildings.poly.xml, polyconvert's output from OpenStreetMap, netedit's
//                       saved polygons (building_polygons.hpp)
// Both apply the same height rules and return the same report (docs/buildings.md).

#include <string>

#include "sumonav/maps/building_polygons.hpp"

namespace sumonav::maps {

enum class BuildingFormat { sumo_polygons, geojson };

/// The format of `path` by its extension. Throws DataError naming the path and the supported
/// extensions for any other name.
BuildingFormat building_format_of(const std::string& path);

/// Reads buildings from `path` in the format its extension names. The projection in
/// `options` is required for GeoJSON and for geo="1" polygon shapes.
BuildingFile read_buildings(const std::string& path, const BuildingReadOptions& options = {});

}  // namespace sumonav::maps
