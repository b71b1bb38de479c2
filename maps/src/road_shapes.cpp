// Edge centre lines of a SUMO network (road_shapes.hpp), read with the strict tag scanner.

#include "sumonav/maps/road_shapes.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumo_shape.hpp"
#include "sumonav/maps/xml_scanner.hpp"

namespace sumonav::maps {
namespace {

// "x,y x,y,z ..." -> points; `what` names the element in errors.
std::vector<Eigen::Vector2d> parse_shape(const XmlScanner& xml, const XmlAttribute& shape, const std::string& what) {
  std::vector<Eigen::Vector2d> out;
  for (const detail::ShapePoint& p : detail::parse_shape_points(xml, shape, what)) out.emplace_back(p.a, p.b);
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
