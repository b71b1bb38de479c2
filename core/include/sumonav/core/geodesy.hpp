#pragma once
// Geodetic conversions on WGS84, all through GeographicLib (never hand-written).
// Angles in rad, lengths in m. Local level frame is ENU.

#include <Eigen/Core>
#include <memory>

namespace sumonav {

/// Geodetic WGS84 position: latitude and longitude [rad], ellipsoidal height [m].
struct Geodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double h_m = 0.0;
};

/// ECEF position [m] of a geodetic point.
Eigen::Vector3d geodetic_to_ecef(const Geodetic& p);

/// Geodetic position of an ECEF point [m] (exact inverse, GeographicLib::Geocentric).
Geodetic ecef_to_geodetic(const Eigen::Vector3d& r_ecef);

/// Rotation taking ECEF vector components to ENU at (lat_rad, lon_rad): v_enu = C * v_ecef.
Eigen::Matrix3d rot_ecef_to_enu(double lat_rad, double lon_rad);

/// A local tangent-plane ENU frame fixed at an origin; converts both ways exactly
/// (GeographicLib::LocalCartesian), so maps and trajectories can work in metres.
class LocalEnuFrame {
 public:
  explicit LocalEnuFrame(const Geodetic& origin);
  ~LocalEnuFrame();
  LocalEnuFrame(const LocalEnuFrame& other);
  LocalEnuFrame& operator=(const LocalEnuFrame& other);

  const Geodetic& origin() const noexcept { return origin_; }
  /// ENU coordinates [m] of a geodetic point relative to the origin.
  Eigen::Vector3d to_enu(const Geodetic& p) const;
  /// Geodetic point at ENU coordinates [m] relative to the origin.
  Geodetic to_geodetic(const Eigen::Vector3d& r_enu) const;

 private:
  struct Impl;
  Geodetic origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sumonav
