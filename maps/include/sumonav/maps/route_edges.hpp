#pragma once
// The edge lists of named routes in SUMO route files: `<route id=... edges=...>` (top level),
// and vehicles or flows (`<vehicle id=...>`, `<flow id=...>`) with an inline
// `<route edges=...>` or a `route="id"` reference. For tools that need a route's geometry
// without running SUMO (`sumonav canyon --route`). Trips (origin/destination only) carry no
// edges and are not listed.

#include <cstddef>
#include <string>
#include <vector>

namespace sumonav::maps {

struct NamedRoute {
  enum class Kind { route, vehicle, flow };
  Kind kind = Kind::route;
  std::string id;
  std::vector<std::string> edges;  ///< in driving order, at least one
  std::string file;
  std::size_t line = 0;  ///< of the element that named it
};

/// Every named route, vehicle and flow with edges in `route_files`, in file order. A vehicle
/// or flow referring to a route by id gets that route's edges (the route may be in any of
/// the files). Throws DataError "file:line" when a file cannot be read or is malformed XML, a
/// <route> has no (or an empty) `edges`, a top-level <route> has no id, or a `route="..."`
/// reference names no route of the files.
std::vector<NamedRoute> read_named_routes(const std::vector<std::string>& route_files);

/// The edges of the route, vehicle or flow `id` (a vehicle's or flow's own id is looked up
/// first, then a route's). Throws DataError naming `where` and listing up to five known ids
/// closest to `id` ("did you mean") when none has it.
const NamedRoute& find_named_route(const std::vector<NamedRoute>& routes, const std::string& id,
                                   const std::string& where);

/// Up to `count` of `candidates` closest to `id`: those containing `id` first, then by edit
/// distance (ties in the given order), leaving out those not containing `id` that are more than
/// 2 edits worse than the closest candidate.
std::vector<std::string> closest_names(const std::vector<std::string>& candidates, const std::string& id,
                                       std::size_t count);

}  // namespace sumonav::maps
