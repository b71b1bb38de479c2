#pragma once
// Where per-vehicle traffic states come from: a live SUMO run, a recording of one, or (later)
// a user's log. Consumers (truth building, recording) see only this interface.

#include <string>
#include <vector>

#include "sumonav/core/types.hpp"
#include "sumonav/maps/net_projection.hpp"

namespace sumonav::sim {

/// Everything one traffic step produced.
struct TrafficStep {
  /// SUMO's time of the states [s]: what its FCD output stamps them with, the time at which
  /// the step began (libsumo's getTime() after the step is one step later).
  double t_s = 0.0;
  std::vector<VehicleState> vehicles;  ///< every vehicle (or every selected one) in the net
  std::vector<std::string> departed;   ///< vehicles that entered during the step
  std::vector<std::string> arrived;    ///< vehicles that left during the step
};

class TrafficSource {
 public:
  virtual ~TrafficSource() = default;
  /// Advances one step and fills `out`. Returns false (leaving `out` empty) once the traffic
  /// has ended: no vehicle left or expected, or the end time reached.
  virtual bool step(TrafficStep& out) = 0;
  /// Step length [s].
  virtual double step_length_s() const = 0;
  /// The network's geo-reference.
  virtual const maps::NetProjection& projection() const = 0;
};

}  // namespace sumonav::sim
