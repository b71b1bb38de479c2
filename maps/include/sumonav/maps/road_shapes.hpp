#pragma once
// The road geometry of a SUMO network: every normal edge's centre line in the network's x/y,
// for maps of a run (the report's road layer) and the canyon tool.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sumonav::maps {

struct RoadShape {
  std::string edge_id;
  /// The edge's `shape` attribute when it has one, else the shape of its first lane; network
  /// x/y [m], at least two points, in driving order.
  std::vector<Eigen::Vector2d> shape_m;
};

/// The shapes of every non-internal <edge> of a .net.xml (ids not starting with ':'), in file
/// order. Throws DataError "file:line" when the file cannot be read or is malformed XML, or an
/// edge has no id, no shape and no lane, or a shape point is not "x,y" / "x,y,z" with finite
/// numbers, or a shape has fewer than two points.
std::vector<RoadShape> read_road_shapes(const std::string& net_file);

}  // namespace sumonav::maps
