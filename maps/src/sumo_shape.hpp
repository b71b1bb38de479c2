#pragma once
// The `shape` attribute of SUMO XML files ("x,y x,y,z ...", z ignored), shared by the road
// and building readers (internal to maps).

#include <string>
#include <string_view>
#include <vector>

#include "sumonav/maps/xml_scanner.hpp"

namespace sumonav::maps::detail {

/// One point of a shape: its two coordinates as written (x,y, or lon,lat for geo shapes) and
/// its text, which points into the attribute's value (for messages about that point).
struct ShapePoint {
  double a = 0.0;
  double b = 0.0;
  std::string_view token;
};

/// The points of `shape`. Throws DataError at the attribute's line, naming `what` (e.g.
/// "poly 'b1'") and the point, for anything but "a,b" or "a,b,c" with finite numbers.
std::vector<ShapePoint> parse_shape_points(const XmlScanner& xml, const XmlAttribute& shape, const std::string& what);

}  // namespace sumonav::maps::detail
