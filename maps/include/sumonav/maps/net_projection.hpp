#pragma once
// The geo-reference of a SUMO network (its <location> element): converts network x/y/z [m]
// to WGS84 exactly as the network defines it. Supports UTM projections
// ("+proj=utm +zone=Z [+south]", what netconvert --proj.utm writes), through GeographicLib,
// and unprojected networks ("!"), which are placed on a local ENU plane around a given origin.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "sumonav/core/geodesy.hpp"

namespace sumonav::maps {

class NetProjection {
 public:
  /// Reads the <location> element of a .net.xml file. Throws DataError naming the file when
  /// it has none or its projection is not supported. `origin` places an unprojected ("!")
  /// network; without it such a network is an error.
  static NetProjection from_net_file(const std::string& net_path, const std::optional<Geodetic>& origin = std::nullopt);
  /// From the attribute values themselves (netOffset "x,y", projParameter).
  static NetProjection from_location(const std::string& net_offset, const std::string& proj, const std::string& source,
                                     const std::optional<Geodetic>& origin = std::nullopt);

  /// WGS84 position of network point (x, y) with height z [m] (z taken as ellipsoidal height).
  Geodetic to_geodetic(double x_m, double y_m, double z_m) const;
  /// Network x/y [m] of a WGS84 position (the inverse; height is not used).
  Eigen::Vector2d to_net(const Geodetic& p) const;

  /// Meridian convergence gamma [rad] at network point (x, y) [m]: the bearing of grid north
  /// (the net's +y axis) measured clockwise from true north (GeographicLib's gamma). A
  /// direction with true azimuth A (ENU, clockwise from north) has grid azimuth A - gamma in
  /// the net frame. About (lon - lon0) sin(lat), up to +-2.1 deg at a UTM zone edge at 44 N.
  /// 0 for an unprojected network: its plane's +y is true north at the origin; elsewhere the
  /// tangent plane's north drifts by about (x / R) tan(lat), 1.5e-4 rad per km at 44 N.
  double grid_convergence_rad(double x_m, double y_m) const;
  /// Point scale factor k [-] of the projection at network point (x, y) [m]: grid distance
  /// per true (ellipsoidal) distance; 0.9996 on the UTM central meridian. 1 when unprojected.
  double grid_scale(double x_m, double y_m) const;

  const std::string& proj_parameter() const noexcept { return proj_; }
  const Eigen::Vector2d& net_offset() const noexcept { return offset_; }
  bool projected() const noexcept { return zone_ > 0; }
  /// The origin used for an unprojected network.
  const Geodetic& plane_origin() const noexcept { return plane_origin_; }

 private:
  std::string proj_;
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();
  int zone_ = 0;  // 0: unprojected
  bool north_ = true;
  Geodetic plane_origin_;
  std::optional<LocalEnuFrame> plane_;  // set for an unprojected network
};

/// The network file a .sumocfg names (<net-file value=...>), resolved against the sumocfg's
/// folder. Throws DataError when the file has none.
std::string net_file_of_sumocfg(const std::string& sumocfg_path);

/// Value of attribute `name` in the first element `<tag ...>` of an XML text, or nullopt.
/// A deliberately small reader for the few flat elements sumonav needs from SUMO files.
std::optional<std::string> xml_attribute(const std::string& text, const std::string& tag, const std::string& name);

}  // namespace sumonav::maps
