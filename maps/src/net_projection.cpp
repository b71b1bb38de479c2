#include "sumonav/maps/net_projection.hpp"

#include <GeographicLib/UTMUPS.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/maps/net_location.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::maps {

std::optional<std::string> xml_attribute(const std::string& text, const std::string& tag, const std::string& name) {
  std::size_t pos = 0;
  const std::string open = "<" + tag;
  while ((pos = text.find(open, pos)) != std::string::npos) {
    const std::size_t after = pos + open.size();
    if (after < text.size() && (text[after] == ' ' || text[after] == '\t' || text[after] == '\n' ||
                                text[after] == '\r' || text[after] == '/' || text[after] == '>')) {
      break;
    }
    pos = after;
  }
  if (pos == std::string::npos) return std::nullopt;
  const std::size_t end = text.find('>', pos);
  const std::string element = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
  const std::string key = " " + name + "=\"";
  std::size_t k = element.find(key);
  if (k == std::string::npos) {
    // Attributes may also be separated by newlines or tabs.
    for (const char sep : {'\n', '\t', '\r'}) {
      k = element.find(std::string(1, sep) + name + "=\"");
      if (k != std::string::npos) break;
    }
    if (k == std::string::npos) return std::nullopt;
  }
  const std::size_t v0 = k + key.size();
  const std::size_t v1 = element.find('"', v0);
  if (v1 == std::string::npos) return std::nullopt;
  return element.substr(v0, v1 - v0);
}

namespace {

std::string read_head(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path, "cannot open file (does it exist and is it readable?)");
  std::string text(max_bytes, '\0');
  in.read(text.data(), static_cast<std::streamsize>(max_bytes));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

}  // namespace

NetProjection NetProjection::from_location(const std::string& net_offset, const std::string& proj,
                                           const std::string& source, const std::optional<Geodetic>& origin) {
  NetProjection p;
  p.proj_ = proj;
  double ox = 0.0;
  double oy = 0.0;
  if (std::sscanf(net_offset.c_str(), "%lf,%lf", &ox, &oy) != 2) {
    throw DataError(source, "netOffset '" + net_offset + "' is not 'x,y'");
  }
  p.offset_ = {ox, oy};
  if (proj == "!" || proj.empty()) {
    if (!origin) {
      throw DataError(source,
                      "the network has no geo-reference (projParameter \"!\"); give the "
                      "scenario an origin (lat/lon) to place it");
    }
    p.plane_origin_ = *origin;
    p.plane_.emplace(*origin);
    return p;
  }
  std::istringstream words(proj);
  std::string w;
  bool utm = false;
  while (words >> w) {
    if (w == "+proj=utm") utm = true;
    if (w.rfind("+zone=", 0) == 0) p.zone_ = std::atoi(w.c_str() + 6);
    if (w == "+south") p.north_ = false;
  }
  if (!utm || p.zone_ < 1 || p.zone_ > 60) {
    throw DataError(source, "unsupported network projection '" + proj +
                                "': sumonav reads UTM networks (netconvert --proj.utm) and "
                                "unprojected ones");
  }
  return p;
}

NetProjection NetProjection::from_net_file(const std::string& net_path, const std::optional<Geodetic>& origin) {
  const NetLocation loc = read_net_location(net_path);
  return from_location(format_number(loc.net_offset_x_m) + "," + format_number(loc.net_offset_y_m), loc.proj_parameter,
                       net_path, origin);
}

Geodetic NetProjection::to_geodetic(double x_m, double y_m, double z_m) const {
  const double e = x_m - offset_.x();
  const double n = y_m - offset_.y();
  if (zone_ == 0) {
    return plane_->to_geodetic(Eigen::Vector3d(e, n, z_m));
  }
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  GeographicLib::UTMUPS::Reverse(zone_, north_, e, n, lat_deg, lon_deg);
  return {units::deg_to_rad(lat_deg), units::deg_to_rad(lon_deg), z_m};
}

Eigen::Vector2d NetProjection::to_net(const Geodetic& p) const {
  if (zone_ == 0) {
    const Eigen::Vector3d enu = plane_->to_enu(p);
    return {enu.x() + offset_.x(), enu.y() + offset_.y()};
  }
  int zone = 0;
  bool north = true;
  double e = 0.0;
  double n = 0.0;
  GeographicLib::UTMUPS::Forward(units::rad_to_deg(p.lat_rad), units::rad_to_deg(p.lon_rad), zone, north, e, n, zone_);
  return {e + offset_.x(), n + offset_.y()};
}

double NetProjection::grid_convergence_rad(double x_m, double y_m) const {
  if (zone_ == 0) return 0.0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double gamma_deg = 0.0;
  double k = 0.0;
  GeographicLib::UTMUPS::Reverse(zone_, north_, x_m - offset_.x(), y_m - offset_.y(), lat_deg, lon_deg, gamma_deg, k);
  return units::deg_to_rad(gamma_deg);
}

double NetProjection::grid_scale(double x_m, double y_m) const {
  if (zone_ == 0) return 1.0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double gamma_deg = 0.0;
  double k = 0.0;
  GeographicLib::UTMUPS::Reverse(zone_, north_, x_m - offset_.x(), y_m - offset_.y(), lat_deg, lon_deg, gamma_deg, k);
  return k;
}

std::string net_file_of_sumocfg(const std::string& sumocfg_path) {
  const std::string text = read_head(sumocfg_path, 1 << 20);
  const auto net = xml_attribute(text, "net-file", "value");
  if (!net || net->empty()) {
    throw DataError(sumocfg_path, "no <net-file value=\"...\"/> in this SUMO configuration");
  }
  // SUMO allows a comma-separated list; the first is the network.
  const std::string first = net->substr(0, net->find(','));
  const std::filesystem::path p(first);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(sumocfg_path).parent_path() / p).lexically_normal().string();
}

}  // namespace sumonav::maps
