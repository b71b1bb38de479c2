#pragma once
// How each satellite's signal reaches an antenna among the buildings: the receiver's view of
// maps::BuildingMap. Works in the network's x/y frame (where the footprints are): a
// satellite's ENU azimuth is turned into a grid azimuth with the meridian convergence at the
// antenna, the antenna stands antenna_height_m above the ground the buildings stand on, and
// a blocked satellite is looked up for a single facade reflection (docs/buildings.md).

#include <Eigen/Core>
#include <span>

#include "sumonav/core/geodesy.hpp"
#include "sumonav/maps/building_map.hpp"
#include "sumonav/maps/net_projection.hpp"

namespace sumonav::sensors {

/// The antenna at one epoch, in the network frame.
struct CanyonAntenna {
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();   ///< network x/y [m]
  Eigen::Vector3d xyz_m = Eigen::Vector3d::Zero();  ///< with z = height above ground [m]
  double convergence_rad = 0.0;                     ///< grid north minus true north
  bool inside_building = false;
};

/// What the buildings do to one satellite's signal.
struct SignalGeometry {
  enum class Kind { los, nlos, blocked } kind = Kind::los;
  double extra_delay_m = 0.0;                                   ///< NLOS path excess [m]
  Eigen::Vector3d facade_normal_enu = Eigen::Vector3d::Zero();  ///< reflecting wall, NLOS only
};

class CanyonVisibility {
 public:
  /// `buildings` may be null (open sky everywhere; the projection still places zones).
  CanyonVisibility(const maps::NetProjection& projection, const maps::BuildingMap* buildings);

  CanyonAntenna locate(const Geodetic& antenna, double antenna_height_m) const;

  /// The signal from azimuth (clockwise from true north) and elevation [rad]; with `reflect`
  /// a blocked direct path is replaced by the earliest usable facade reflection within
  /// max_reflection_m.
  SignalGeometry trace(const CanyonAntenna& antenna, double azimuth_rad, double elevation_rad, bool reflect,
                       double max_reflection_m) const;

  /// trace() for several satellites seen from one antenna: out[k] is exactly
  /// trace(antenna, azimuth_rad[k], elevation_rad[k], reflect, max_reflection_m). The blocked
  /// ones' reflections are searched together (maps::BuildingMap::reflections), which is what
  /// makes a multi-constellation epoch affordable. Throws DataError when the spans' sizes differ.
  void trace_all(const CanyonAntenna& antenna, std::span<const double> azimuth_rad,
                 std::span<const double> elevation_rad, bool reflect, double max_reflection_m,
                 std::span<SignalGeometry> out) const;

  bool has_buildings() const noexcept { return buildings_ != nullptr; }

 private:
  /// The unit direction toward a satellite in the network frame at this antenna.
  static Eigen::Vector3d grid_direction(const CanyonAntenna& antenna, double azimuth_rad, double elevation_rad);
  /// The NLOS geometry of a reflection found for a satellite.
  static SignalGeometry nlos_geometry(const CanyonAntenna& antenna, const maps::Reflection& r);

  const maps::NetProjection* projection_;
  const maps::BuildingMap* buildings_;
};

}  // namespace sumonav::sensors
