#include "sumonav/core/geodesy.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>

#include "sumonav/core/units.hpp"

namespace sumonav {

using units::deg_to_rad;
using units::rad_to_deg;

Eigen::Vector3d geodetic_to_ecef(const Geodetic& p) {
  Eigen::Vector3d r;
  GeographicLib::Geocentric::WGS84().Forward(rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad), p.h_m, r.x(), r.y(), r.z());
  return r;
}

Geodetic ecef_to_geodetic(const Eigen::Vector3d& r_ecef) {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double h_m = 0.0;
  GeographicLib::Geocentric::WGS84().Reverse(r_ecef.x(), r_ecef.y(), r_ecef.z(), lat_deg, lon_deg, h_m);
  return {deg_to_rad(lat_deg), deg_to_rad(lon_deg), h_m};
}

Eigen::Matrix3d rot_ecef_to_enu(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad);
  const double cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad);
  const double co = std::cos(lon_rad);
  Eigen::Matrix3d c;
  c << -so, co, 0.0, -sl * co, -sl * so, cl, cl * co, cl * so, sl;
  return c;
}

struct LocalEnuFrame::Impl {
  GeographicLib::LocalCartesian lc;
};

LocalEnuFrame::LocalEnuFrame(const Geodetic& origin)
    : origin_(origin),
      impl_(std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(
          rad_to_deg(origin.lat_rad), rad_to_deg(origin.lon_rad), origin.h_m, GeographicLib::Geocentric::WGS84())})) {}

LocalEnuFrame::~LocalEnuFrame() = default;

LocalEnuFrame::LocalEnuFrame(const LocalEnuFrame& other)
    : origin_(other.origin_), impl_(std::make_unique<Impl>(*other.impl_)) {}

LocalEnuFrame& LocalEnuFrame::operator=(const LocalEnuFrame& other) {
  if (this != &other) {
    origin_ = other.origin_;
    impl_ = std::make_unique<Impl>(*other.impl_);
  }
  return *this;
}

Eigen::Vector3d LocalEnuFrame::to_enu(const Geodetic& p) const {
  Eigen::Vector3d r;
  impl_->lc.Forward(rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad), p.h_m, r.x(), r.y(), r.z());
  return r;
}

Geodetic LocalEnuFrame::to_geodetic(const Eigen::Vector3d& r_enu) const {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double h_m = 0.0;
  impl_->lc.Reverse(r_enu.x(), r_enu.y(), r_enu.z(), lat_deg, lon_deg, h_m);
  return {deg_to_rad(lat_deg), deg_to_rad(lon_deg), h_m};
}

}  // namespace sumonav
