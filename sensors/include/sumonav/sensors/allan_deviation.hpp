#pragma once
// Overlapping Allan deviation of a uniformly sampled rate series (IEEE Std 952-1997 annex C;
// Riley, NIST SP 1065, eq. 11), the standard way to read white noise (ARW/VRW: slope -1/2,
// value at tau = 1 s), bias instability (the flat floor) and rate random walk (slope +1/2) off
// an inertial sensor's stationary record. Each cluster time costs O(N) through one running sum.
// Rates are in any unit u; the deviation is in u.

#include <cstddef>
#include <span>
#include <vector>

namespace sumonav::sensors {

struct AllanPoint {
  double tau_s = 0.0;       ///< cluster time m * dt [s]
  std::size_t cluster = 0;  ///< m, samples per cluster
  double deviation = 0.0;   ///< overlapping Allan deviation [u]
  std::size_t terms = 0;    ///< number of overlapping second differences, N - 2m + 1
};

/// Cluster sizes 1, 2, 4, ... up to the largest power of two m with 2m <= n_samples (and
/// m <= max_cluster when max_cluster > 0).
std::vector<std::size_t> octave_clusters(std::size_t n_samples, std::size_t max_cluster = 0);

/// Overlapping Allan deviation of `rate` (sampled every dt_s > 0) at cluster size m >= 1,
/// 2m <= rate.size(). Throws DataError for an empty or too short series or a non-finite value,
/// ConfigError for dt_s <= 0 or m == 0.
AllanPoint allan_deviation(std::span<const double> rate, double dt_s, std::size_t m);

/// The same at every cluster size of `clusters` (one running sum shared by all).
std::vector<AllanPoint> allan_deviation(std::span<const double> rate, double dt_s,
                                        std::span<const std::size_t> clusters);

}  // namespace sumonav::sensors
