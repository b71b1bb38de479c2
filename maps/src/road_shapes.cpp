// Edge centre lines of a SUMO network (road_shapes.hpp), read with the strict tag scanner.

#include "sumonav/maps/road_shapes.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "xml_scanner.hpp"

namespace sumonav::maps {
namespace {

using detail::XmlAttribute;
using detail::XmlScanner;
using detail::XmlTag;

bool parse_number(std::string_view text, double& out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && !text.empty() && std::isfinite(out);
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// "x,y x,y,z ..." -> points; `what` names the element in errors.
std::vector<Eigen::Vector2d> parse_shape(const XmlScanner& xml, const XmlAttribute& shape, const std::string& what) {
  std::vector<Eigen::Vector2d> out;
  const std::string& s = shape.value;
  std::size_t k = 0;
  while (k < s.size()) {
    while (k < s.size() && is_space(s[k])) ++k;
    if (k >= s.size()) break;
    std::size_t e = k;
    while (e < s.size() && !is_space(s[e])) ++e;
    const std::string_view token(s.data() + k, e - k);
    const std::size_t c1 = token.find(',');
    const std::size_t c2 = c1 == std::string_view::npos ? c1 : token.find(',', c1 + 1);
    const std::size_t c3 = c2 == std::string_view::npos ? c2 : token.find(',', c2 + 1);
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    const bool ok = c1 != std::string_view::npos && c3 == std::string_view::npos &&
                    parse_number(token.substr(0, c1), x) &&
                    parse_number(token.substr(c1 + 1, c2 == std::string_view::npos ? c2 : c2 - c1 - 1), y) &&
                    (c2 == std::string_view::npos || parse_number(token.substr(c2 + 1), z));
    if (!ok) {
      throw DataError(xml.where(shape.line), what + " shape point '" + std::string(token) +
                                                 "' is not \"x,y\" or \"x,y,z\" with finite numbers");
    }
    out.emplace_back(x, y);
    k = e;
  }
  if (out.size() < 2) throw DataError(xml.where(shape.line), what + " shape has fewer than two points");
  return out;
}

// An edge being read: its id, line, and shape once known.
struct PendingEdge {
  RoadShape road;
  std::size_t line = 0;
  bool has_shape = false;
};

void finish(const XmlScanner& xml, PendingEdge& edge, std::vector<RoadShape>& out) {
  if (!edge.has_shape) {
    throw DataError(xml.where(edge.line), "edge '" + edge.road.edge_id + "' has neither a shape nor a lane");
  }
  out.push_back(std::move(edge.road));
}

}  // namespace

std::vector<RoadShape> read_road_shapes(const std::string& net_file) {
  const std::string text = read_file(net_file);
  XmlScanner xml(text, net_file);
  std::vector<RoadShape> out;
  std::optional<PendingEdge> edge;  // the normal edge whose element is open
  XmlTag tag;
  while (xml.next(tag)) {
    if (tag.name == "edge" && tag.kind != XmlTag::Kind::end) {
      const XmlAttribute* id = tag.find("id");
      if (id == nullptr || id->value.empty()) throw DataError(xml.where(tag.line), "<edge> without an id");
      if (id->value.front() == ':') continue;  // internal (junction) edge
      PendingEdge e;
      e.road.edge_id = id->value;
      e.line = tag.line;
      if (const XmlAttribute* shape = tag.find("shape")) {
        e.road.shape_m = parse_shape(xml, *shape, "edge '" + id->value + "'");
        e.has_shape = true;
      }
      if (tag.kind == XmlTag::Kind::empty) {
        finish(xml, e, out);
      } else {
        edge = std::move(e);
      }
    } else if (tag.name == "edge" && tag.kind == XmlTag::Kind::end) {
      if (edge) finish(xml, *edge, out);
      edge.reset();
    } else if (tag.name == "lane" && tag.kind != XmlTag::Kind::end && edge && !edge->has_shape) {
      const XmlAttribute* shape = tag.find("shape");
      const XmlAttribute* lane_id = tag.find("id");
      const std::string what = "lane '" + (lane_id != nullptr ? lane_id->value : std::string("?")) + "' of edge '" +
                               edge->road.edge_id + "'";
      if (shape == nullptr) throw DataError(xml.where(tag.line), what + " has no shape");
      edge->road.shape_m = parse_shape(xml, *shape, what);
      edge->has_shape = true;
    }
  }
  return out;
}

}  // namespace sumonav::maps
