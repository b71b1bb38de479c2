#pragma once
// Reading building footprints from GeoJSON (RFC 7946): a FeatureCollection whose features
// are Polygon or MultiPolygon geometries in WGS84 [lon, lat] (degrees; a third coordinate,
// the altitude, is ignored), projected to the net's x/y with the scenario's NetProjection:
//
//   {"type": "FeatureCollection", "features": [
//     {"type": "Feature", "properties": {"id": "b1", "height": 12.5},
//      "geometry": {"type": "Polygon", "coordinates": [[[-76.487, 44.23], ...]]}}]}
//
// Rules (docs/buildings.md), the same as the SUMO polygon reader's (building_polygons.hpp):
//  - id: properties "id", else the feature's "id" (string or number), else "feature-<N>"
//    with N the feature's index in "features" (0-based).
//  - Height [m]: properties "height" (a number, or a string such as "12 m", "40 ft"); else
//    "building:levels" or "levels" times level_height_m; else default_height_m. null counts
//    as absent. A value that does not parse or is not positive is reported in
//    `unusable_height` and the next rule applies (DataError with unusable_height_is_error).
//  - Polygon: the first ring is the footprint; inner rings (courtyards) are dropped and the
//    id reported in `holes_ignored`. Rings may be closed (GeoJSON's rule) or open.
//  - MultiPolygon: one building per polygon, ids "<id>#<k>" (k = 0, 1, ...), or "<id>" when
//    it has a single polygon.
//  - Zero-area footprints dropped, self-intersecting ones kept; both reported by id.
//  - DataError "file: features[N]" (or "file:line:column" for invalid JSON) for anything
//    malformed: not JSON, not a FeatureCollection, a feature that is not a Feature, a geometry
//    other than Polygon/MultiPolygon (or null), a position that is not 2 or 3 finite numbers
//    with lon in [-180, 180] and lat in [-90, 90], a "height" or "id" of the wrong JSON type,
//    a "crs" other than WGS84 (CRS84 / EPSG:4326). Reading needs options.projection.

#include <string>

#include "sumonav/maps/building_polygons.hpp"

namespace sumonav::maps {

/// Reads a GeoJSON file. Throws DataError naming the path when it cannot be read.
BuildingFile read_building_geojson(const std::string& path, const BuildingReadOptions& options);
/// Parses GeoJSON text; `source` names it in errors and in the report.
BuildingFile parse_building_geojson(const std::string& json_text, const std::string& source,
                                    const BuildingReadOptions& options);

}  // namespace sumonav::maps
