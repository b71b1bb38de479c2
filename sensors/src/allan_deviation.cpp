#include "sumonav/sensors/allan_deviation.hpp"

#include <cmath>
#include <string>

#include "sumonav/core/errors.hpp"

namespace sumonav::sensors {
namespace {

// Running sum S[k] = sum_{i<k} (rate[i] - mean). Removing the mean first keeps S small, so the
// second differences S[i+2m] - 2 S[i+m] + S[i] do not lose digits to a large constant input
// (an accelerometer reading 1 g).
std::vector<double> centred_running_sum(std::span<const double> rate) {
  double mean = 0.0;
  for (std::size_t i = 0; i < rate.size(); ++i) {
    if (!std::isfinite(rate[i])) {
      throw DataError("allan_deviation", "sample " + std::to_string(i) + " is not finite");
    }
    mean += rate[i];
  }
  mean /= static_cast<double>(rate.size());
  std::vector<double> s(rate.size() + 1, 0.0);
  for (std::size_t i = 0; i < rate.size(); ++i) s[i + 1] = s[i] + (rate[i] - mean);
  return s;
}

AllanPoint point_from_sum(const std::vector<double>& s, double dt_s, std::size_t m) {
  const std::size_t n = s.size() - 1;
  if (m == 0) throw ConfigError("allan_deviation", "cluster size must be >= 1");
  if (2 * m > n) {
    throw DataError("allan_deviation", "cluster size " + std::to_string(m) + " needs at least " +
                                           std::to_string(2 * m) + " samples, have " + std::to_string(n));
  }
  const std::size_t terms = n - 2 * m + 1;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < terms; ++i) {
    const double d = s[i + 2 * m] - 2.0 * s[i + m] + s[i];
    sum_sq += d * d;
  }
  // AVAR = sum (mean of cluster 2 - mean of cluster 1)^2 / (2 terms); a cluster mean is S/m.
  const double md = static_cast<double>(m);
  const double avar = sum_sq / (2.0 * md * md * static_cast<double>(terms));
  return AllanPoint{md * dt_s, m, std::sqrt(avar), terms};
}

void check(std::span<const double> rate, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw ConfigError("allan_deviation", "sample interval must be > 0 s, got " + std::to_string(dt_s));
  }
  if (rate.empty()) throw DataError("allan_deviation", "empty series");
}

}  // namespace

std::vector<std::size_t> octave_clusters(std::size_t n_samples, std::size_t max_cluster) {
  std::vector<std::size_t> out;
  for (std::size_t m = 1; 2 * m <= n_samples && (max_cluster == 0 || m <= max_cluster); m *= 2) {
    out.push_back(m);
  }
  return out;
}

AllanPoint allan_deviation(std::span<const double> rate, double dt_s, std::size_t m) {
  check(rate, dt_s);
  return point_from_sum(centred_running_sum(rate), dt_s, m);
}

std::vector<AllanPoint> allan_deviation(std::span<const double> rate, double dt_s,
                                        std::span<const std::size_t> clusters) {
  check(rate, dt_s);
  const std::vector<double> s = centred_running_sum(rate);
  std::vector<AllanPoint> out;
  out.reserve(clusters.size());
  for (const std::size_t m : clusters) out.push_back(point_from_sum(s, dt_s, m));
  return out;
}

}  // namespace sumonav::sensors
