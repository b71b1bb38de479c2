#pragma once
// The geo-reference of a SUMO network: its <location> element. A net's x/y are projected
// coordinates [m] plus netOffset; projParameter is the PROJ string of that projection and
// origBoundary the extent of the input in its original (here lon/lat degree) coordinates.

#include <array>
#include <string>

namespace sumonav::maps {

struct NetLocation {
  double net_offset_x_m = 0.0;
  double net_offset_y_m = 0.0;
  std::array<double, 4> conv_boundary_m{};    ///< xmin, ymin, xmax, ymax in net coordinates
  std::array<double, 4> orig_boundary_deg{};  ///< lon_min, lat_min, lon_max, lat_max
  std::string proj_parameter;                 ///< e.g. "+proj=utm +zone=18 +ellps=WGS84 ..."
  int utm_zone = 0;                           ///< 0 when the projection is not UTM
};

/// Parses the first <location .../> of a net file's text. Throws DataError naming `where` when
/// the element or one of its four attributes is missing or malformed.
NetLocation parse_net_location(const std::string& net_xml, const std::string& where);

/// The first <location .../> of the net file at `path`, as parse_net_location finds it in the
/// whole text, read a chunk at a time only up to the end of that element: a city's net (tens of
/// MB) is not held in memory for its geo-reference, wherever the element stands. Throws
/// DataError naming `path` when the file cannot be read, and as parse_net_location.
NetLocation read_net_location(const std::string& path);

/// Throws DataError naming `where` unless the net is UTM-projected (a "+proj=utm" PROJ string
/// with a zone) and its origBoundary equals [lon_min, lon_max] x [lat_min, lat_max] [deg]
/// within `tolerance_deg` (SUMO writes origBoundary with 6 decimals), i.e. netconvert read the
/// node coordinates as lon/lat.
void check_utm_location(const NetLocation& location, double lon_min_deg, double lat_min_deg, double lon_max_deg,
                        double lat_max_deg, double tolerance_deg, const std::string& where);

}  // namespace sumonav::maps
