#pragma once
// The kinematic truth of one vehicle (docs/truth.md) built as its SUMO states arrive, with a
// bounded look-ahead and bounded memory, for drives of any length.
//
// The curve is the whole-track TruthTrajectory's: the same path P-spline r(s), speed spline
// v(t), Earth knots and derived quantities, in the tangent frame at the vehicle's first
// position. Only the path fit is global; its banded normal equations are eliminated forward
// (banded Cholesky) as their rows become final, and a path coefficient is committed from the
// fit of all the points so far once the path has grown `lookahead_m` beyond it: the influence
// of later points on it decays geometrically with that distance (docs/truth.md, "Streaming").
// Everything else is local: the speed coefficients need the states up to 0.25 s past their
// window, the Earth knots 0.25 s. A sample at t is emitted once the path is committed beyond
// sigma(t) and the speed and Earth knots are final there; finish() emits the rest with the
// whole-track fit's end rules, so the last samples are the whole-track's exactly.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sumonav/core/types.hpp"
#include "sumonav/sim/truth_builder.hpp"

namespace sumonav::sim {

/// What a StreamingTruth holds at one moment, for the memory checks.
struct StreamingTruthFootprint {
  std::size_t states = 0;             ///< recent (time, travelled distance) pairs
  std::size_t path_points = 0;        ///< path points not yet out of every fit row
  std::size_t normal_rows = 0;        ///< unfactored rows of the path's normal equations
  std::size_t factor_rows = 0;        ///< factored rows kept for the back substitution
  std::size_t path_coefficients = 0;  ///< committed path coefficients still to be sampled
  std::size_t speed_coefficients = 0;
  std::size_t earth_knots = 0;
  std::size_t bytes = 0;  ///< approximate bytes of the above
};

class StreamingTruth {
 public:
  /// Default path look-ahead [m]: the smallest meeting 1 cm and 1e-3 rad against the
  /// whole-track truth on the Kingston test drives (docs/truth.md, "Streaming").
  static constexpr double kDefaultLookaheadM = 44.0;

  /// Throws ConfigError for a non-positive rate, knot spacing, smoothing or look-ahead.
  StreamingTruth(std::string vehicle_id, const TruthConfig& config, double lookahead_m = kDefaultLookaheadM);
  ~StreamingTruth();
  StreamingTruth(StreamingTruth&&) noexcept;
  StreamingTruth& operator=(StreamingTruth&&) noexcept;

  /// Takes the next SUMO state and appends to `emitted` every sample (at config.rate_hz from
  /// the first state's time) that became final. Throws DataError naming the vehicle and the
  /// state for a non-finite state, a state not after the previous one, or an unequal step,
  /// and after finish().
  void push(const VehicleState& state, std::vector<TruthSample>& emitted);
  /// Ends the track: appends the remaining samples up to the last state's time and releases
  /// everything. Throws DataError when fewer than two states came.
  void finish(std::vector<TruthSample>& emitted);

  /// Receives each sample as it becomes final, in time order.
  using Sink = std::function<void(const TruthSample&)>;
  /// push() and finish() handing each sample to `emitted` instead of a vector: nothing is
  /// buffered, however many samples a state makes final (a wait's come at once).
  void push(const VehicleState& state, const Sink& emitted);
  void finish(const Sink& emitted);

  const std::string& vehicle_id() const noexcept;
  StreamingTruthFootprint footprint() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sumonav::sim
