// Choosing the building reader by file extension.

#include "sumonav/maps/building_sources.hpp"

#include <algorithm>

#include "sumonav/core/errors.hpp"
#include "sumonav/maps/building_geojson.hpp"

namespace sumonav::maps {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

BuildingFormat building_format_of(const std::string& path) {
  std::string name = path;
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c); });
  if (ends_with(name, ".geojson") || ends_with(name, ".json")) return BuildingFormat::geojson;
  if (ends_with(name, ".xml")) return BuildingFormat::sumo_polygons;
  throw DataError(path,
                  "unknown building file type: expected a SUMO polygon file (.xml, e.g. "
                  "buildings.poly.xml) or GeoJSON (.geojson or .json)");
}

BuildingFile read_buildings(const std::string& path, const BuildingReadOptions& options) {
  switch (building_format_of(path)) {
    case BuildingFormat::geojson:
      return read_building_geojson(path, options);
    case BuildingFormat::sumo_polygons:
      break;
  }
  return read_building_polygons(path, options);
}

}  // namespace sumonav::maps
