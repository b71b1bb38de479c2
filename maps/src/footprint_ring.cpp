#include "sumonav/maps/footprint_ring.hpp"

#include <algorithm>

namespace sumonav::maps {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Orientation of c relative to the directed line a -> b: +1 left, -1 right, 0 on it.
int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double v = cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}

bool on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= c.y() &&
         c.y() <= std::max(a.y(), b.y());
}

// Exact-predicate segment intersection (touching counts), the textbook orientation test.
bool segments_touch(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                    const Eigen::Vector2d& q2) {
  const int o1 = orientation(p1, p2, q1);
  const int o2 = orientation(p1, p2, q2);
  const int o3 = orientation(q1, q2, p1);
  const int o4 = orientation(q1, q2, p2);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(p1, p2, q1)) || (o2 == 0 && on_segment(p1, p2, q2)) ||
         (o3 == 0 && on_segment(q1, q2, p1)) || (o4 == 0 && on_segment(q1, q2, p2));
}

}  // namespace

std::vector<Eigen::Vector2d> open_ring(const std::vector<Eigen::Vector2d>& ring) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(ring.size());
  for (const Eigen::Vector2d& p : ring) {
    if (out.empty() || p != out.back()) out.push_back(p);
  }
  while (out.size() > 1 && out.back() == out.front()) out.pop_back();
  return out;
}

double ring_signed_area(const std::vector<Eigen::Vector2d>& ring) {
  const std::vector<Eigen::Vector2d> r = open_ring(ring);
  if (r.size() < 3) return 0.0;
  // Relative to the first vertex: net coordinates run to 1e4 m, products to 1e8 m^2, and the
  // shift keeps small footprints' areas from cancelling.
  double twice = 0.0;
  for (std::size_t k = 1; k + 1 < r.size(); ++k) twice += cross(r[k] - r[0], r[k + 1] - r[0]);
  return 0.5 * twice;
}

bool ring_self_intersects(const std::vector<Eigen::Vector2d>& ring) {
  const std::vector<Eigen::Vector2d> r = open_ring(ring);
  const std::size_t n = r.size();
  if (n < 4) return false;  // a triangle cannot cross itself
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      // Neighbouring edges share a vertex by construction; skip them.
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;
      if (segments_touch(r[i], r[(i + 1) % n], r[j], r[(j + 1) % n])) return true;
    }
  }
  return false;
}

bool ring_contains(const std::vector<Eigen::Vector2d>& ring, double x_m, double y_m) {
  bool inside = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = ring[i];
    const Eigen::Vector2d& b = ring[j];
    if ((a.y() > y_m) != (b.y() > y_m)) {
      const double x_cross = a.x() + (y_m - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (x_m < x_cross) inside = !inside;
    }
  }
  return inside;
}

}  // namespace sumonav::maps
