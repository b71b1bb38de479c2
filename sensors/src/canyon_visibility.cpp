#include "sumonav/sensors/canyon_visibility.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "sumonav/core/errors.hpp"

namespace sumonav::sensors {

CanyonVisibility::CanyonVisibility(const maps::NetProjection& projection, const maps::BuildingMap* buildings)
    : projection_(&projection), buildings_(buildings) {}

CanyonAntenna CanyonVisibility::locate(const Geodetic& antenna, double antenna_height_m) const {
  CanyonAntenna a;
  a.xy_m = projection_->to_net(antenna);
  a.xyz_m = {a.xy_m.x(), a.xy_m.y(), antenna_height_m};
  a.convergence_rad = projection_->grid_convergence_rad(a.xy_m.x(), a.xy_m.y());
  a.inside_building = buildings_ != nullptr && buildings_->inside_building(a.xy_m.x(), a.xy_m.y(), antenna_height_m);
  return a;
}

Eigen::Vector3d CanyonVisibility::grid_direction(const CanyonAntenna& antenna, double azimuth_rad,
                                                 double elevation_rad) {
  // The projection is conformal, so elevations carry over; its scale (k - 1 < 4e-4 in UTM)
  // changes horizontal distances by that fraction only, which the ray test neglects.
  const double grid_azimuth = azimuth_rad - antenna.convergence_rad;
  const double ce = std::cos(elevation_rad);
  return {ce * std::sin(grid_azimuth), ce * std::cos(grid_azimuth), std::sin(elevation_rad)};
}

SignalGeometry CanyonVisibility::nlos_geometry(const CanyonAntenna& antenna, const maps::Reflection& r) {
  SignalGeometry g;
  g.kind = SignalGeometry::Kind::nlos;
  g.extra_delay_m = r.extra_delay_m;
  // The wall's normal from grid to true azimuth.
  const double normal_grid_azimuth = std::atan2(r.normal_xy.x(), r.normal_xy.y());
  const double normal_azimuth = normal_grid_azimuth + antenna.convergence_rad;
  g.facade_normal_enu = {std::sin(normal_azimuth), std::cos(normal_azimuth), 0.0};
  return g;
}

SignalGeometry CanyonVisibility::trace(const CanyonAntenna& antenna, double azimuth_rad, double elevation_rad,
                                       bool reflect, double max_reflection_m) const {
  SignalGeometry g;
  if (buildings_ == nullptr) return g;
  const Eigen::Vector3d dir = grid_direction(antenna, azimuth_rad, elevation_rad);
  if (buildings_->line_of_sight(antenna.xyz_m, dir)) return g;
  g.kind = SignalGeometry::Kind::blocked;
  if (!reflect) return g;
  const std::optional<maps::Reflection> r = buildings_->reflection(antenna.xyz_m, dir, max_reflection_m);
  return r ? nlos_geometry(antenna, *r) : g;
}

void CanyonVisibility::trace_all(const CanyonAntenna& antenna, std::span<const double> azimuth_rad,
                                 std::span<const double> elevation_rad, bool reflect, double max_reflection_m,
                                 std::span<SignalGeometry> out) const {
  if (azimuth_rad.size() != elevation_rad.size() || out.size() != azimuth_rad.size()) {
    throw DataError("canyon visibility", std::to_string(azimuth_rad.size()) + " azimuths, " +
                                             std::to_string(elevation_rad.size()) + " elevations and room for " +
                                             std::to_string(out.size()) + " signals");
  }
  for (SignalGeometry& g : out) g = SignalGeometry{};
  if (buildings_ == nullptr) return;
  std::vector<Eigen::Vector3d> blocked_dirs;
  std::vector<std::size_t> blocked;
  blocked_dirs.reserve(out.size());
  blocked.reserve(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Eigen::Vector3d dir = grid_direction(antenna, azimuth_rad[k], elevation_rad[k]);
    if (buildings_->line_of_sight(antenna.xyz_m, dir)) continue;
    out[k].kind = SignalGeometry::Kind::blocked;
    blocked_dirs.push_back(dir);
    blocked.push_back(k);
  }
  if (!reflect || blocked.empty()) return;
  std::vector<std::optional<maps::Reflection>> found(blocked.size());
  buildings_->reflections(antenna.xyz_m, blocked_dirs, max_reflection_m, found);
  for (std::size_t m = 0; m < blocked.size(); ++m) {
    if (found[m]) out[blocked[m]] = nlos_geometry(antenna, *found[m]);
  }
}

}  // namespace sumonav::sensors
