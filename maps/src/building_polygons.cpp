// Reading SUMO polygon files into buildings. The rules are in building_polygons.hpp; this file
// applies them element by element over the tag stream of xml_scanner.

#include "sumonav/maps/building_polygons.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <optional>
#include <string_view>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/footprint_ring.hpp"
#include "sumonav/maps/net_projection.hpp"
#include "sumo_shape.hpp"
#include "sumonav/maps/xml_scanner.hpp"

namespace sumonav::maps {
namespace {

// Below this a footprint encloses nothing a ray could hit sensibly (1 cm x 0.1 mm).
constexpr double kMinFootprintArea_m2 = 1e-6;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c + 32 : c); });
  return s;
}

// A <poly> being read: its start tag and the params seen so far.
struct PendingPoly {
  XmlTag tag;
  const XmlAttribute* height = nullptr;
  const XmlAttribute* levels = nullptr;
  std::vector<XmlAttribute> params;  // owns the attributes the pointers above refer to
};

std::vector<Eigen::Vector2d> parse_shape(const XmlScanner& xml, const XmlAttribute& shape, const std::string& id,
                                         bool geo, const NetProjection* projection) {
  if (geo && projection == nullptr) {
    throw DataError(xml.where(shape.line), "poly '" + id +
                                               "' has a geo shape (lon,lat); reading "
                                               "it needs the network's projection");
  }
  std::vector<Eigen::Vector2d> ring;
  for (const detail::ShapePoint& p : detail::parse_shape_points(xml, shape, "poly '" + id + "'")) {
    if (geo) {  // lon,lat
      try {
        ring.push_back(projection->to_net(Geodetic{units::deg_to_rad(p.b), units::deg_to_rad(p.a), 0.0}));
      } catch (const std::exception& failure) {  // e.g. GeographicLib: too far from the UTM zone
        throw DataError(xml.where(shape.line), "poly '" + id + "' shape point '" + std::string(p.token) +
                                                   "' (lon,lat) cannot be projected into the net: " + failure.what());
      }
    } else {
      ring.emplace_back(p.a, p.b);
    }
  }
  return ring;
}

// A poly's height or levels param as a HeightTag, located at the value's line.
std::optional<HeightTag> tag_of(const XmlScanner& xml, const XmlAttribute* param) {
  if (param == nullptr) return std::nullopt;
  return HeightTag{param->name, param->value, xml.where(param->line)};
}

void finish_poly(const XmlScanner& xml, const PendingPoly& poly, const BuildingReadOptions& options,
                 BuildingFile& out) {
  BuildingLoadReport& report = out.report;
  ++report.polys_read;
  const XmlAttribute* id_attr = poly.tag.find("id");
  if (id_attr == nullptr) throw DataError(xml.where(poly.tag.line), "<poly> without an id");
  const std::string& id = id_attr->value;
  const XmlAttribute* type = poly.tag.find("type");
  const bool typed_building = type != nullptr && lower(type->value).find("building") != std::string::npos;
  if (!typed_building && poly.height == nullptr) {
    ++report.skipped_not_building;
    return;
  }
  const XmlAttribute* shape = poly.tag.find("shape");
  if (shape == nullptr) throw DataError(xml.where(poly.tag.line), "poly '" + id + "' has no shape");
  const XmlAttribute* geo_attr = poly.tag.find("geo");
  const bool geo = geo_attr != nullptr && (geo_attr->value == "1" || lower(geo_attr->value) == "true");
  add_building(out, id, parse_shape(xml, *shape, id, geo, options.projection), tag_of(xml, poly.height),
               tag_of(xml, poly.levels), options);
}

// Trims spaces and tabs on both ends.
std::string_view trim(std::string_view t) {
  while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
  while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
  return t;
}

// Reads a leading unsigned decimal number (an optional '+' first) and removes it from `t`.
bool take_number(std::string_view& t, double& out) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty() || t.front() == '-') return false;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  if (ec != std::errc() || !std::isfinite(out)) return false;
  t.remove_prefix(static_cast<std::size_t>(ptr - t.data()));
  return true;
}

constexpr double kFoot_m = 0.3048;
constexpr double kInch_m = 0.0254;

}  // namespace

std::optional<double> parse_height_m(std::string_view text) {
  std::string_view t = trim(text);
  double v = 0.0;
  if (!take_number(t, v)) return std::nullopt;
  const std::string unit = lower(std::string(trim(t)));
  double metres = 0.0;
  if (unit.empty() || unit == "m" || unit == "meter" || unit == "meters" || unit == "metre" || unit == "metres") {
    metres = v;
  } else if (unit == "ft" || unit == "feet" || unit == "'") {
    metres = v * kFoot_m;
  } else if (unit.front() == '\'' && unit.back() == '"' && unit.size() >= 3) {
    // feet'inches" as OSM writes imperial heights, e.g. 12'6"
    std::string_view inches(unit);
    inches.remove_prefix(1);
    inches.remove_suffix(1);
    inches = trim(inches);
    double in = 0.0;
    if (!take_number(inches, in) || !inches.empty()) return std::nullopt;
    metres = v * kFoot_m + in * kInch_m;
  } else {
    return std::nullopt;
  }
  if (!(metres > 0.0) || !std::isfinite(metres)) return std::nullopt;
  return metres;
}

std::optional<double> parse_levels(std::string_view text) {
  std::string_view t = trim(text);
  double v = 0.0;
  if (!take_number(t, v) || !t.empty() || !(v > 0.0)) return std::nullopt;
  return v;
}

void validate(const BuildingReadOptions& options) {
  if (!(options.level_height_m > 0.0) || !std::isfinite(options.level_height_m)) {
    throw ConfigError("level_height_m",
                      "must be a positive number of metres, got " + std::to_string(options.level_height_m));
  }
  if (!(options.default_height_m > 0.0) || !std::isfinite(options.default_height_m)) {
    throw ConfigError("default_height_m",
                      "must be a positive number of metres, got " + std::to_string(options.default_height_m));
  }
}

void add_building(BuildingFile& out, std::string id, const std::vector<Eigen::Vector2d>& ring,
                  const std::optional<HeightTag>& height, const std::optional<HeightTag>& levels,
                  const BuildingReadOptions& options) {
  BuildingLoadReport& report = out.report;
  const auto unusable = [&](const HeightTag& tag, const char* rule) {
    if (options.unusable_height_is_error) {
      throw DataError(tag.where, "building '" + id + "' " + tag.key + "=\"" + tag.value + "\" is not " + rule);
    }
    report.unusable_height.push_back(UnusableHeight{id, tag.key, tag.value, tag.where});
  };
  ExtrudedBuilding b;
  b.footprint_xy_m = open_ring(ring);
  std::optional<double> h;
  if (height) {
    h = parse_height_m(height->value);
    if (!h) unusable(*height, "a positive length (\"12\", \"12.5 m\", \"40 ft\")");
  }
  if (!h && levels) {
    const std::optional<double> n = parse_levels(levels->value);
    if (n) {
      h = *n * options.level_height_m;
      report.height_from_levels.push_back(id);
    } else {
      unusable(*levels, "a positive number of storeys");
    }
  }
  if (!h) {
    h = options.default_height_m;
    report.missing_height.push_back(id);
  }
  b.height_m = *h;
  if (b.footprint_xy_m.size() < 3 || std::abs(ring_signed_area(b.footprint_xy_m)) < kMinFootprintArea_m2) {
    report.zero_area.push_back(std::move(id));
    return;
  }
  if (ring_self_intersects(b.footprint_xy_m)) report.self_intersecting.push_back(id);
  b.id = std::move(id);
  out.buildings.push_back(std::move(b));
  ++report.buildings_kept;
}

BuildingFile parse_building_polygons(const std::string& xml_text, const std::string& source,
                                     const BuildingReadOptions& options) {
  validate(options);
  BuildingFile out;
  out.report.source = source;
  XmlScanner xml(xml_text, source);
  XmlTag tag;
  bool in_poly = false;
  PendingPoly poly;
  while (xml.next(tag)) {
    if (tag.name == "poly" && tag.kind != XmlTag::Kind::end) {
      if (in_poly) throw DataError(xml.where(tag.line), "<poly> nested in another <poly>");
      poly = PendingPoly{};
      poly.tag = tag;
      if (tag.kind == XmlTag::Kind::empty) {
        finish_poly(xml, poly, options, out);
      } else {
        in_poly = true;
        poly.params.reserve(8);
      }
    } else if (tag.name == "poly") {
      // Params are collected first, then the pointers taken: the vector no longer moves.
      // "building:levels" (the OSM key) takes precedence over "levels".
      const XmlAttribute* osm_levels = nullptr;
      const XmlAttribute* levels = nullptr;
      for (const XmlAttribute& p : poly.params) {
        if (p.name == "height") poly.height = &p;
        if (p.name == "building:levels") osm_levels = &p;
        if (p.name == "levels") levels = &p;
      }
      poly.levels = osm_levels != nullptr ? osm_levels : levels;
      finish_poly(xml, poly, options, out);
      in_poly = false;
    } else if (in_poly && tag.name == "param" && tag.kind != XmlTag::Kind::end) {
      const XmlAttribute* key = tag.find("key");
      const XmlAttribute* value = tag.find("value");
      if (key == nullptr || value == nullptr) {
        throw DataError(xml.where(tag.line), "<param> needs key and value attributes");
      }
      // Stored under the key's name, at the value's line.
      poly.params.push_back(XmlAttribute{key->value, value->value, value->line});
    }
  }
  return out;
}

BuildingFile read_building_polygons(const std::string& path, const BuildingReadOptions& options) {
  return parse_building_polygons(read_file(path), path, options);
}

}  // namespace sumonav::maps
