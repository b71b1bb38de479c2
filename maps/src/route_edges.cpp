// Named routes of SUMO route files (route_edges.hpp), read with the strict tag scanner.

#include "sumonav/maps/route_edges.hpp"

#include <algorithm>
#include <limits>
#include <tuple>
#include <map>
#include <optional>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/maps/xml_scanner.hpp"

namespace sumonav::maps {
namespace {

std::vector<std::string> split_edges(const std::string& text) {
  std::vector<std::string> out;
  std::size_t k = 0;
  while (k < text.size()) {
    while (k < text.size() && (text[k] == ' ' || text[k] == '\t' || text[k] == '\n' || text[k] == '\r')) ++k;
    std::size_t e = k;
    while (e < text.size() && text[e] != ' ' && text[e] != '\t' && text[e] != '\n' && text[e] != '\r') ++e;
    if (e > k) out.push_back(text.substr(k, e - k));
    k = e;
  }
  return out;
}

std::vector<std::string> route_edges_of(const XmlScanner& xml, const XmlTag& tag, const std::string& what) {
  const XmlAttribute* edges = tag.find("edges");
  if (edges == nullptr) throw DataError(xml.where(tag.line), what + " has no 'edges' attribute");
  std::vector<std::string> out = split_edges(edges->value);
  if (out.empty()) throw DataError(xml.where(edges->line), what + " has an empty 'edges' list");
  return out;
}

// A vehicle or flow being read.
struct Pending {
  NamedRoute route;
  bool has_edges = false;
  std::string reference;  // route="..."
  std::size_t reference_line = 0;
};

struct Reference {
  std::size_t index;  // into the output
  std::string route;
  std::string where;
};

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::vector<NamedRoute> read_named_routes(const std::vector<std::string>& route_files) {
  std::vector<NamedRoute> out;
  std::vector<Reference> references;
  std::map<std::string, std::size_t> route_index;  // top-level route id -> out index
  for (const std::string& file : route_files) {
    const std::string text = read_file(file);
    XmlScanner xml(text, file);
    std::optional<Pending> open;  // the vehicle or flow whose element is open
    XmlTag tag;
    const auto finish = [&](Pending& p) {
      if (p.has_edges) {
        out.push_back(std::move(p.route));
      } else if (!p.reference.empty()) {
        references.push_back({out.size(), p.reference, xml.where(p.reference_line)});
        out.push_back(std::move(p.route));
      }
      // Neither: a vehicle SUMO routes by other means; nothing to list.
    };
    while (xml.next(tag)) {
      const bool opening = tag.kind != XmlTag::Kind::end;
      if ((tag.name == "vehicle" || tag.name == "flow") && opening) {
        const XmlAttribute* id = tag.find("id");
        if (id == nullptr || id->value.empty())
          throw DataError(xml.where(tag.line), "<" + tag.name + "> without an id");
        Pending p;
        p.route.kind = tag.name == "vehicle" ? NamedRoute::Kind::vehicle : NamedRoute::Kind::flow;
        p.route.id = id->value;
        p.route.file = file;
        p.route.line = tag.line;
        if (const XmlAttribute* r = tag.find("route")) {
          p.reference = r->value;
          p.reference_line = r->line;
        }
        if (tag.kind == XmlTag::Kind::empty) {
          finish(p);
        } else {
          open = std::move(p);
        }
      } else if ((tag.name == "vehicle" || tag.name == "flow") && !opening) {
        if (open) finish(*open);
        open.reset();
      } else if (tag.name == "route" && opening) {
        if (open) {
          if (!open->has_edges) {
            open->route.edges = route_edges_of(xml, tag, "route of '" + open->route.id + "'");
            open->has_edges = true;
          }
          continue;
        }
        const XmlAttribute* id = tag.find("id");
        if (id == nullptr || id->value.empty()) throw DataError(xml.where(tag.line), "<route> without an id");
        NamedRoute r;
        r.kind = NamedRoute::Kind::route;
        r.id = id->value;
        r.edges = route_edges_of(xml, tag, "route '" + id->value + "'");
        r.file = file;
        r.line = tag.line;
        route_index.emplace(r.id, out.size());
        out.push_back(std::move(r));
      }
    }
  }
  for (const Reference& ref : references) {
    const auto it = route_index.find(ref.route);
    if (it == route_index.end()) {
      throw DataError(ref.where, "'" + out[ref.index].id + "' uses route '" + ref.route +
                                     "', which none of the route files defines");
    }
    out[ref.index].edges = out[it->second].edges;
  }
  return out;
}

const NamedRoute& find_named_route(const std::vector<NamedRoute>& routes, const std::string& id,
                                   const std::string& where) {
  for (const NamedRoute& r : routes) {
    if (r.kind != NamedRoute::Kind::route && r.id == id) return r;
  }
  for (const NamedRoute& r : routes) {
    if (r.id == id) return r;
  }
  std::vector<std::string> names;
  for (const NamedRoute& r : routes) {
    if (std::find(names.begin(), names.end(), r.id) == names.end()) names.push_back(r.id);
  }
  std::string message =
      "no route, vehicle or flow '" + id + "' in the route files (" + std::to_string(names.size()) + " known)";
  const std::vector<std::string> near = closest_names(names, id, 5);
  if (!near.empty()) {
    message += "; did you mean";
    for (std::size_t i = 0; i < near.size(); ++i) message += (i == 0 ? " '" : ", '") + near[i] + "'";
    message += "?";
  }
  throw DataError(where, message);
}

std::vector<std::string> closest_names(const std::vector<std::string>& candidates, const std::string& id,
                                       std::size_t count) {
  // (0 when the candidate contains id, else 1; distance; position).
  std::vector<std::tuple<int, std::size_t, std::size_t>> scored;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const int contains = !id.empty() && candidates[i].find(id) != std::string::npos ? 0 : 1;
    scored.emplace_back(contains, edit_distance(candidates[i], id), i);
  }
  std::stable_sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  std::size_t best = std::numeric_limits<std::size_t>::max();
  for (const auto& [contains, distance, i] : scored) best = std::min(best, distance);
  for (const auto& [contains, distance, i] : scored) {
    if (out.size() >= count) break;
    if (contains == 1 && distance > best + 2) break;  // far worse than the closest: not a suggestion
    out.push_back(candidates[i]);
  }
  return out;
}

}  // namespace sumonav::maps
