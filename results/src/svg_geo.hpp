#pragma once
// Latitude/longitude on a flat SVG map (internal to results): the bounds of what is drawn and
// an equirectangular projection around their centre, scaled by the WGS84 radii of curvature
// there, so that distances near the centre (and a scale bar) are right to well under a
// percent over a city. Used by the run report's map and the canyon page.

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "sumonav/core/earth.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::results::svg {

struct GeoBounds {
  double lat_min = std::numeric_limits<double>::infinity(), lat_max = -std::numeric_limits<double>::infinity();
  double lon_min = std::numeric_limits<double>::infinity(), lon_max = -std::numeric_limits<double>::infinity();
  /// Widens the bounds to a point [deg]; non-finite points are ignored.
  void add(double lat, double lon) {
    if (!std::isfinite(lat) || !std::isfinite(lon)) return;
    lat_min = std::min(lat_min, lat);
    lat_max = std::max(lat_max, lat);
    lon_min = std::min(lon_min, lon);
    lon_max = std::max(lon_max, lon);
  }
  bool empty() const { return !(lat_max >= lat_min); }
  bool overlaps(const GeoBounds& o) const {
    return !empty() && !o.empty() && o.lat_min <= lat_max && o.lat_max >= lat_min && o.lon_min <= lon_max &&
           o.lon_max >= lon_min;
  }
};

struct MapProjection {
  double lat0_deg = 0.0, lon0_deg = 0.0;
  double m_per_deg_lat = 1.0, m_per_deg_lon = 1.0;
  double px_per_m = 1.0;      ///< set by the figure from its size
  double cx = 0.0, cy = 0.0;  ///< pixel position of the centre, set by the figure
  /// SVG x, y (y down) of a point [deg].
  std::pair<double, double> operator()(double lat_deg, double lon_deg) const {
    return {cx + (lon_deg - lon0_deg) * m_per_deg_lon * px_per_m, cy - (lat_deg - lat0_deg) * m_per_deg_lat * px_per_m};
  }
  /// Centred on non-empty bounds, with their metres per degree; scale and pixel centre unset.
  static MapProjection centred_on(const GeoBounds& b) {
    MapProjection p;
    p.lat0_deg = 0.5 * (b.lat_min + b.lat_max);
    p.lon0_deg = 0.5 * (b.lon_min + b.lon_max);
    const double lat0 = units::deg_to_rad(p.lat0_deg);
    p.m_per_deg_lat = earth::r_meridian(lat0) * units::deg_to_rad(1.0);
    p.m_per_deg_lon = earth::r_normal(lat0) * std::cos(lat0) * units::deg_to_rad(1.0);
    return p;
  }
};

}  // namespace sumonav::results::svg
