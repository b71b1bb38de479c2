// Single specular facade reflections by the image method (docs/buildings.md "Reflections").
//
// For a plane wave from unit direction d (toward the satellite) and a vertical wall with
// outward unit normal n (horizontal) at distance D > 0 in front of the antenna A, the image of
// A in the wall is A - 2 D n; the reflected ray reaches A from direction d' = d - 2 (d.n) n,
// off the point P = A + (D / d.n) d' on the wall plane, and travels 2 D (d.n) further than the
// direct ray. Because n is horizontal, d' keeps d's elevation: both legs rise at the same
// slope, which is what lets every leg reuse the line-of-sight walk.
//
// A search keeps the earliest candidates found in the cells of its window; reflections() runs
// several searches from one antenna over one walk of the union of their windows. The cell and
// facade tests only skip what the exact candidate test (ReflectionSearch::offer) would reject,
// and every valid candidate is offered, so each search keeps what it would keep alone.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "sumonav/core/errors.hpp"
#include "sumonav/maps/building_map.hpp"

namespace sumonav::maps {
namespace {

// Candidates are ray-tested in order of (extra delay, facade index); this many are kept per
// pass over the search window, and another pass picks up the next ones if all of them fail.
constexpr std::size_t kCandidatesPerPass = 16;
// Legs start and end on the reflecting wall; crossings this close to P [m] are P itself
// (e.g. the neighbouring facade at a corner).
constexpr double kLegSlack_m = 1e-9;
// Facades are pruned by their nearest point's distance and height with this margin [m], far
// above rounding, so only the exact tests reject a facade that lies near a limit.
constexpr double kPruneSlack_m = 1e-6;
// Batches of at least this many searches skip facades by their nearest point (see below).
constexpr std::size_t kNearestPruneFrom = 6;

struct Candidate {
  double delay_m;
  std::uint32_t facade;
  double distance_m;  // |P - A|
};

bool before(double delay_a, std::uint32_t facade_a, double delay_b, std::uint32_t facade_b) {
  return delay_a < delay_b || (delay_a == delay_b && facade_a < facade_b);
}

}  // namespace

struct BuildingMap::ReflectionSearch {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();  // unit vector toward the satellite
  double cos_el = 0.0;
  double tan_el = 0.0;
  double tan2_el = 0.0;
  double reach_m = 0.0;  // horizontal reach of the antenna-to-wall leg
  double reach2_m2 = 0.0;
  std::size_t i0 = 0;  // window of cells
  std::size_t i1 = 0;
  std::size_t j0 = 0;
  std::size_t j1 = 0;
  // The current pass: the earliest candidates after the floor (the last pass's latest).
  std::array<Candidate, kCandidatesPerPass> best;  // the first `count` are set
  std::size_t count = 0;
  bool overflow = false;
  bool first_pass = true;
  double floor_delay_m = -std::numeric_limits<double>::infinity();
  std::uint32_t floor_facade = 0;

  // A reflection point in a cell is at least sqrt(near2) away horizontally, hence at least
  // near tan_el above the antenna: cells whose walls are all lower (or out of reach) are
  // skipped. Compared squared: this runs for every cell of the window.
  bool sees_cell(double near2, double rise_m) const {
    return !(near2 > reach2_m2 || rise_m <= 0.0 || near2 * tan2_el >= rise_m * rise_m);
  }

  // Whether a facade whose nearest point is near_m [m] away horizontally and whose roof is
  // top_m [m] above the antenna can hold this search's reflection point (the slack keeps the
  // exact tests of offer() the only ones that decide).
  bool may_reach(double near_m, double top_m) const {
    // The margin grows with tan_el: near_m's rounding is multiplied by it.
    return near_m <= reach_m + kPruneSlack_m && near_m * tan_el < top_m + kPruneSlack_m * (1.0 + tan_el);
  }

  // Keeps facade fi among the pass's candidates if the reflection point lies on it, within
  // reach and below its roof. wall_m > 0: the antenna's distance in front of its plane.
  void offer(const Facade& f, std::uint32_t fi, double wall_m, const Eigen::Vector3d& a) {
    const double dn = d.x() * f.nx + d.y() * f.ny;
    if (!(dn > 0.0)) return;  // satellite behind the wall, or grazing it
    const double delay = 2.0 * wall_m * dn;
    if (!first_pass && !before(floor_delay_m, floor_facade, delay, fi)) return;  // an earlier pass's
    const double s = wall_m / dn;                                                // |P - A|
    const double pz = a.z() + s * d.z();
    if (s * cos_el > reach_m || !(pz < f.height_m) || pz < f.base_m) return;
    const double px = a.x() + s * (d.x() - 2.0 * dn * f.nx) - f.x0_m;
    const double py = a.y() + s * (d.y() - 2.0 * dn * f.ny) - f.y0_m;
    const double u = (px * f.ex_m + py * f.ey_m) * f.inv_length2;
    if (u < 0.0 || u > 1.0) return;  // P off the facade
    // Insert in order; a facade listed in several cells arrives more than once.
    std::size_t at = count;
    while (at > 0 && before(delay, fi, best[at - 1].delay_m, best[at - 1].facade)) --at;
    if (at > 0 && best[at - 1].facade == fi) return;
    if (at == kCandidatesPerPass) {  // later than all kept: for the next pass
      overflow = true;
      return;
    }
    if (count == kCandidatesPerPass) {  // the last kept one drops out
      overflow = true;
    } else {
      ++count;
    }
    for (std::size_t m = count - 1; m > at; --m) best[m] = best[m - 1];
    best[at] = Candidate{delay, fi, s};
  }

  // Starts the next pass after the candidates of this one, all of which failed.
  void next_pass() {
    floor_delay_m = best[count - 1].delay_m;
    floor_facade = best[count - 1].facade;
    first_pass = false;
    count = 0;
    overflow = false;
  }
};

bool BuildingMap::no_reflection_from(const Eigen::Vector3d& antenna_xyz_m, double max_distance_m) const {
  // P is above A (both legs rise), so it is below a roof only if A is.
  return nx_ == 0 || !(max_distance_m > 0.0) || antenna_xyz_m.z() >= max_height_m_ ||
         inside_building(antenna_xyz_m.x(), antenna_xyz_m.y(), antenna_xyz_m.z());
}

bool BuildingMap::start_search(const Eigen::Vector3d& antenna_xyz_m, const Eigen::Vector3d& dir, double max_distance_m,
                               ReflectionSearch& search) const {
  if (!(dir.z() > 0.0)) return false;
  search.count = 0;
  search.overflow = false;
  search.first_pass = true;
  search.d = dir.normalized();
  const Eigen::Vector3d& d = search.d;
  search.cos_el = std::sqrt(d.x() * d.x() + d.y() * d.y());
  if (!(search.cos_el > 1e-12)) return false;  // from the zenith no vertical wall is lit
  const double tan_el = d.z() / search.cos_el;
  search.tan_el = tan_el;
  search.tan2_el = tan_el * tan_el;
  // Horizontal reach: the configured range, and no further than where the leg A -> P rises
  // above the tallest roof.
  search.reach_m = std::min(max_distance_m, (max_height_m_ - antenna_xyz_m.z()) / tan_el);
  search.reach2_m2 = search.reach_m * search.reach_m;
  const auto cell_index = [this](double v, double origin, std::size_t n) {
    const double c = std::floor((v - origin) / cell_m_);
    return static_cast<std::size_t>(std::clamp(c, 0.0, static_cast<double>(n - 1)));
  };
  search.i0 = cell_index(antenna_xyz_m.x() - search.reach_m, grid_x0_m_, nx_);
  search.i1 = cell_index(antenna_xyz_m.x() + search.reach_m, grid_x0_m_, nx_);
  search.j0 = cell_index(antenna_xyz_m.y() - search.reach_m, grid_y0_m_, ny_);
  search.j1 = cell_index(antenna_xyz_m.y() + search.reach_m, grid_y0_m_, ny_);
  return true;
}

template <bool kNearestOnly, class CellFilter, class Visit>
void BuildingMap::for_window_facades(const Eigen::Vector3d& antenna_xyz_m, std::size_t i0, std::size_t i1,
                                     std::size_t j0, std::size_t j1, double reach2, CellFilter&& cell_filter,
                                     Visit&& visit) const {
  const double ax = antenna_xyz_m.x();
  const double ay = antenna_xyz_m.y();
  const auto column_of = [this](double x) {
    const double c = std::floor((x - grid_x0_m_) / cell_m_);
    return static_cast<std::size_t>(std::clamp(c, 0.0, static_cast<double>(nx_ - 1)));
  };
  for (std::size_t j = j0; j <= j1; ++j) {
    const double cy0 = grid_y0_m_ + static_cast<double>(j) * cell_m_;
    const double dy = std::max({cy0 - ay, 0.0, ay - (cy0 + cell_m_)});
    const double dy2 = dy * dy;
    if (dy2 > reach2) continue;
    // Only the cells of this row that come within the reach: a disc, not the whole square.
    const double half_m = std::sqrt(reach2 - dy2);
    const std::size_t row_i0 = std::max(i0, column_of(ax - half_m));
    const std::size_t row_i1 = std::min(i1, column_of(ax + half_m));
    for (std::size_t i = row_i0; i <= row_i1; ++i) {
      const std::size_t c = j * nx_ + i;
      if (facade_offsets_[c] == facade_offsets_[c + 1]) continue;
      const double cx0 = grid_x0_m_ + static_cast<double>(i) * cell_m_;
      const double dx = std::max({cx0 - ax, 0.0, ax - (cx0 + cell_m_)});
      const std::size_t seeing = cell_filter(dx * dx + dy2, cell_max_height_m_[c] - antenna_xyz_m.z());
      if (seeing == 0) continue;
      for (std::uint32_t k = facade_offsets_[c]; k < facade_offsets_[c + 1]; ++k) {
        const std::uint32_t fi = facade_items_[k];
        const Facade& f = facades_[fi];
        const double rx = ax - f.x0_m;
        const double ry = ay - f.y0_m;
        const double wall_m = rx * f.nx + ry * f.ny;
        if (!(wall_m > 0.0)) continue;  // the antenna is behind it
        if constexpr (!kNearestOnly) {
          visit(f, fi, wall_m, 0.0, seeing);
        } else {
          // The facade's point nearest the antenna, Q: no reflection point is nearer, and Q's
          // cell passes every test P's cell passes, so a facade listed in several cells is
          // looked at only from Q's.
          const double t = std::clamp((rx * f.ex_m + ry * f.ey_m) * f.inv_length2, 0.0, 1.0);
          const double qx = f.x0_m + t * f.ex_m;
          const double qy = f.y0_m + t * f.ey_m;
          // Q's cell is the one whose half-open square [x_i, x_i+1) x [y_j, y_j+1) holds it, its
          // sides computed as the next cell's are, so the squares tile the grid without a gap.
          if (f.cells > 1) {
            const double cx1 = grid_x0_m_ + static_cast<double>(i + 1) * cell_m_;
            const double cy1 = grid_y0_m_ + static_cast<double>(j + 1) * cell_m_;
            if (!(qx >= cx0 && qx < cx1 && qy >= cy0 && qy < cy1)) continue;
          }
          visit(f, fi, wall_m, std::sqrt((qx - ax) * (qx - ax) + (qy - ay) * (qy - ay)), seeing);
        }
      }
    }
  }
}

std::optional<Reflection> BuildingMap::resolve(const Eigen::Vector3d& antenna_xyz_m,
                                               const ReflectionSearch& search) const {
  const Eigen::Vector3d& d = search.d;
  const double cos_el = search.cos_el;
  const double tan_el = d.z() / cos_el;
  const double ax = antenna_xyz_m.x();
  const double ay = antenna_xyz_m.y();
  const double az = antenna_xyz_m.z();
  for (std::size_t m = 0; m < search.count; ++m) {
    const Candidate& cand = search.best[m];
    const Facade& f = facades_[cand.facade];
    const double dn = d.x() * f.nx + d.y() * f.ny;
    const double dpx = d.x() - 2.0 * dn * f.nx;
    const double dpy = d.y() - 2.0 * dn * f.ny;
    const double s_h = cand.distance_m * cos_el;
    // Leg A -> P, along d' (its horizontal part has length cos_el, like d's).
    const Ray to_wall{ax, ay, az, dpx / cos_el, dpy / cos_el, tan_el};
    if (ray_blocked(to_wall, 0.0, s_h - kLegSlack_m, cand.facade, nullptr) ||
        underside_above(to_wall, s_h - kLegSlack_m)) {
      continue;
    }
    // Leg P -> satellite, along d.
    const Eigen::Vector3d p(ax + cand.distance_m * dpx, ay + cand.distance_m * dpy, az + cand.distance_m * d.z());
    const Ray to_sky{p.x(), p.y(), p.z(), d.x() / cos_el, d.y() / cos_el, tan_el};
    if (ray_blocked(to_sky, kLegSlack_m, horizon_s(to_sky), cand.facade, nullptr)) continue;
    Reflection r;
    r.building = f.building;
    r.edge = f.edge;
    r.facade = cand.facade;
    r.point_xyz_m = p;
    r.arrival_dir = Eigen::Vector3d(dpx, dpy, d.z());
    r.normal_xy = Eigen::Vector2d(f.nx, f.ny);
    r.incidence_angle_rad = std::acos(std::min(1.0, dn));
    r.extra_delay_m = cand.delay_m;
    r.distance_m = cand.distance_m;
    return r;
  }
  return std::nullopt;
}

std::optional<Reflection> BuildingMap::reflection(const Eigen::Vector3d& antenna_xyz_m, const Eigen::Vector3d& dir,
                                                  double max_distance_m) const {
  check_query(antenna_xyz_m, dir);
  ReflectionSearch search;
  if (no_reflection_from(antenna_xyz_m, max_distance_m) || !start_search(antenna_xyz_m, dir, max_distance_m, search)) {
    return std::nullopt;
  }
  while (true) {
    for_window_facades<false>(
        antenna_xyz_m, search.i0, search.i1, search.j0, search.j1, search.reach2_m2,
        [&](double near2, double rise_m) -> std::size_t { return search.sees_cell(near2, rise_m) ? 1 : 0; },
        [&](const Facade& f, std::uint32_t fi, double wall_m, double, std::size_t) {
          search.offer(f, fi, wall_m, antenna_xyz_m);
        });
    std::optional<Reflection> r = resolve(antenna_xyz_m, search);
    if (r || !search.overflow) return r;
    search.next_pass();
  }
}

void BuildingMap::reflections(const Eigen::Vector3d& antenna_xyz_m, std::span<const Eigen::Vector3d> dirs,
                              double max_distance_m, std::span<std::optional<Reflection>> out) const {
  if (out.size() != dirs.size()) {
    throw DataError("building map query", std::to_string(dirs.size()) + " directions but room for " +
                                              std::to_string(out.size()) + " reflections");
  }
  for (const Eigen::Vector3d& dir : dirs) check_query(antenna_xyz_m, dir);
  std::fill(out.begin(), out.end(), std::nullopt);
  if (no_reflection_from(antenna_xyz_m, max_distance_m)) return;
  if (dirs.size() == 1) {  // nothing to share
    out[0] = reflection(antenna_xyz_m, dirs[0], max_distance_m);
    return;
  }
  std::array<ReflectionSearch, kBatchDirections> searches;
  std::array<std::size_t, kBatchDirections> which{};
  std::size_t next = 0;
  while (next < dirs.size()) {
    std::size_t n = 0;
    for (; next < dirs.size() && n < kBatchDirections; ++next) {
      if (start_search(antenna_xyz_m, dirs[next], max_distance_m, searches[n])) which[n++] = next;
    }
    if (n == 0) continue;
    // Lowest first: a search's window, reach and height test all widen as its elevation falls
    // (each is monotone in tan_el, also in floating point), so the searches that see a cell
    // are always the first p of this order, and the lowest one's window holds every other's.
    std::array<std::size_t, kBatchDirections> order{};
    for (std::size_t m = 0; m < n; ++m) order[m] = m;
    std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), [&](std::size_t a, std::size_t b) {
      return searches[a].tan2_el < searches[b].tan2_el || (searches[a].tan2_el == searches[b].tan2_el && a < b);
    });
    const ReflectionSearch& lowest = searches[order[0]];
    // The per-cell test of the searches, in that order and side by side: a cell is seen by
    // those that reach it and whose rays pass below its tallest roof there (sees_cell's test,
    // on arrays in that order).
    std::array<double, kBatchDirections> reach2{};
    std::array<double, kBatchDirections> tan2{};
    for (std::size_t m = 0; m < n; ++m) {
      reach2[m] = searches[order[m]].reach2_m2;
      tan2[m] = searches[order[m]].tan2_el;
    }
    const auto cell_filter = [&](double near2, double rise_m) {
      std::size_t seeing = 0;
      if (!(rise_m > 0.0)) return seeing;
      const double rise2 = rise_m * rise_m;
      while (seeing < n && near2 <= reach2[seeing] && near2 * tan2[seeing] < rise2) ++seeing;
      return seeing;
    };
    // Finding a facade's nearest point costs about what offering it to a few searches does,
    // so only a batch of many searches prunes by it.
    if (n >= kNearestPruneFrom) {
      for_window_facades<true>(
          antenna_xyz_m, lowest.i0, lowest.i1, lowest.j0, lowest.j1, lowest.reach2_m2, cell_filter,
          [&](const Facade& f, std::uint32_t fi, double wall_m, double near_m, std::size_t seeing) {
            const double top_m = f.height_m - antenna_xyz_m.z();
            for (std::size_t m = 0; m < seeing && searches[order[m]].may_reach(near_m, top_m); ++m) {
              searches[order[m]].offer(f, fi, wall_m, antenna_xyz_m);
            }
          });
    } else {
      for_window_facades<false>(antenna_xyz_m, lowest.i0, lowest.i1, lowest.j0, lowest.j1, lowest.reach2_m2,
                                cell_filter,
                                [&](const Facade& f, std::uint32_t fi, double wall_m, double, std::size_t seeing) {
                                  for (std::size_t m = 0; m < seeing; ++m)
                                    searches[order[m]].offer(f, fi, wall_m, antenna_xyz_m);
                                });
    }
    for (std::size_t m = 0; m < n; ++m) {
      std::optional<Reflection>& r = out[which[m]];
      r = resolve(antenna_xyz_m, searches[m]);
      // All kept candidates failed and more remain: the rare later passes, as reflection() runs them.
      if (!r && searches[m].overflow) r = reflection(antenna_xyz_m, dirs[which[m]], max_distance_m);
    }
  }
}

}  // namespace sumonav::maps
