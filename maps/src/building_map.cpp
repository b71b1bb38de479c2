// The building map's index (facades on a uniform grid, CSR cell lists) and its ray queries:
// point in building, line of sight and first obstruction. The reflection search is in
// building_reflection.cpp.

#include "sumonav/maps/building_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/maps/footprint_ring.hpp"

namespace sumonav::maps {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Facades and building boxes are registered in every cell they come within this distance of,
// so a ray meeting a wall exactly on a cell border or corner finds it from either side.
constexpr double kRegisterSlack_m = 1e-6;
constexpr double kGridPad_m = 1.0;
constexpr double kMinArea_m2 = 1e-6;

// Whether the segment p0 -> p0 + e meets the box [x0, x1] x [y0, y1] grown by `slack` on every
// side (the caller has already checked the bounding boxes overlap): the remaining separating
// axis is the segment's normal, so the grown box's corners must not all lie on one side.
bool segment_meets_box(double px, double py, double ex, double ey, double x0, double y0, double x1, double y1,
                       double slack) {
  bool left = false;
  bool right = false;
  for (const double cx : {x0 - slack, x1 + slack}) {
    for (const double cy : {y0 - slack, y1 + slack}) {
      const double side = ex * (cy - py) - ey * (cx - px);
      left = left || side >= 0.0;
      right = right || side <= 0.0;
    }
  }
  return left && right;
}

}  // namespace

BuildingMap::BuildingMap(std::vector<ExtrudedBuilding> buildings, const BuildingMapConfig& config)
    : buildings_(std::move(buildings)), cell_m_(config.cell_size_m) {
  if (!std::isfinite(cell_m_) || !(cell_m_ > 0.0)) {
    throw ConfigError("cell_size_m", "grid cell size " + format_number(cell_m_) + " m is not a positive number");
  }
  if (buildings_.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw DataError("building map", "too many buildings (" + std::to_string(buildings_.size()) + ")");
  }
  double xmin = kInf;
  double ymin = kInf;
  double xmax = -kInf;
  double ymax = -kInf;
  building_box_.reserve(buildings_.size());
  for (std::size_t bi = 0; bi < buildings_.size(); ++bi) {
    ExtrudedBuilding& b = buildings_[bi];
    if (!std::isfinite(b.height_m) || !(b.height_m > 0.0)) {
      throw DataError("building '" + b.id + "'", "height " + format_number(b.height_m) + " m is not a positive number");
    }
    if (!std::isfinite(b.base_m) || b.base_m < 0.0 || !(b.base_m < b.height_m)) {
      throw DataError("building '" + b.id + "'", "base " + format_number(b.base_m) +
                                                     " m is not a number >= 0 below the height " +
                                                     format_number(b.height_m) + " m");
    }
    for (const Eigen::Vector2d& p : b.footprint_xy_m) {
      if (!p.allFinite()) throw DataError("building '" + b.id + "'", "footprint has a non-finite coordinate");
    }
    b.footprint_xy_m = open_ring(b.footprint_xy_m);
    const std::size_t n = b.footprint_xy_m.size();
    if (n < 3) throw DataError("building '" + b.id + "'", "footprint has fewer than 3 distinct vertices");
    const double area = ring_signed_area(b.footprint_xy_m);
    if (std::abs(area) < kMinArea_m2) {
      throw DataError("building '" + b.id + "'", "footprint area " + format_number(area) + " m^2 is zero");
    }
    // Counter-clockwise rings have their interior on the left of each edge, so the outward
    // normal is the edge turned clockwise; clockwise rings the other way.
    const double turn = area > 0.0 ? 1.0 : -1.0;
    Eigen::Vector4d box(kInf, kInf, -kInf, -kInf);
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d& p0 = b.footprint_xy_m[k];
      const Eigen::Vector2d& p1 = b.footprint_xy_m[(k + 1) % n];
      Facade f;
      f.x0_m = p0.x();
      f.y0_m = p0.y();
      f.ex_m = p1.x() - p0.x();
      f.ey_m = p1.y() - p0.y();
      const double len = std::hypot(f.ex_m, f.ey_m);
      f.nx = turn * f.ey_m / len;
      f.ny = -turn * f.ex_m / len;
      f.height_m = b.height_m;
      f.base_m = b.base_m;
      f.inv_length2 = 1.0 / (len * len);
      f.building = static_cast<std::uint32_t>(bi);
      f.edge = static_cast<std::uint32_t>(k);
      facades_.push_back(f);
      box = Eigen::Vector4d(std::min(box[0], p0.x()), std::min(box[1], p0.y()), std::max(box[2], p0.x()),
                            std::max(box[3], p0.y()));
    }
    building_box_.push_back(box);
    xmin = std::min(xmin, box[0]);
    ymin = std::min(ymin, box[1]);
    xmax = std::max(xmax, box[2]);
    ymax = std::max(ymax, box[3]);
    max_height_m_ = std::max(max_height_m_, b.height_m);
  }
  if (facades_.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw DataError("building map", "too many facades (" + std::to_string(facades_.size()) + ")");
  }
  if (buildings_.empty()) return;  // nx_ = ny_ = 0: every ray is clear

  grid_x0_m_ = xmin - kGridPad_m;
  grid_y0_m_ = ymin - kGridPad_m;
  const double width = xmax - xmin + 2.0 * kGridPad_m;
  const double depth = ymax - ymin + 2.0 * kGridPad_m;
  const auto cells_along = [this](double extent) { return static_cast<std::size_t>(std::ceil(extent / cell_m_)); };
  // A huge extent with small cells would need more memory than the index is worth.
  while (static_cast<double>(cells_along(width)) * static_cast<double>(cells_along(depth)) >
         static_cast<double>(kMaxGridCells)) {
    cell_m_ *= 1.25;
  }
  nx_ = std::max<std::size_t>(1, cells_along(width));
  ny_ = std::max<std::size_t>(1, cells_along(depth));

  const auto cell_range = [this](double lo, double hi, double origin, std::size_t n_cells) {
    const double a = std::floor((lo - kRegisterSlack_m - origin) / cell_m_);
    const double b = std::floor((hi + kRegisterSlack_m - origin) / cell_m_);
    const double top = static_cast<double>(n_cells - 1);
    return std::pair<std::size_t, std::size_t>(static_cast<std::size_t>(std::clamp(a, 0.0, top)),
                                               static_cast<std::size_t>(std::clamp(b, 0.0, top)));
  };
  // Calls visit(cell) for each cell facade f comes within kRegisterSlack_m of.
  const auto for_cells_of_facade = [&](const Facade& f, auto&& visit) {
    const auto [i0, i1] =
        cell_range(std::min(f.x0_m, f.x0_m + f.ex_m), std::max(f.x0_m, f.x0_m + f.ex_m), grid_x0_m_, nx_);
    const auto [j0, j1] =
        cell_range(std::min(f.y0_m, f.y0_m + f.ey_m), std::max(f.y0_m, f.y0_m + f.ey_m), grid_y0_m_, ny_);
    for (std::size_t j = j0; j <= j1; ++j) {
      for (std::size_t i = i0; i <= i1; ++i) {
        const double cx0 = grid_x0_m_ + static_cast<double>(i) * cell_m_;
        const double cy0 = grid_y0_m_ + static_cast<double>(j) * cell_m_;
        if (segment_meets_box(f.x0_m, f.y0_m, f.ex_m, f.ey_m, cx0, cy0, cx0 + cell_m_, cy0 + cell_m_,
                              kRegisterSlack_m)) {
          visit(j * nx_ + i);
        }
      }
    }
  };
  const auto for_cells_of_building = [&](std::size_t bi, auto&& visit) {
    const Eigen::Vector4d& box = building_box_[bi];
    const auto [i0, i1] = cell_range(box[0], box[2], grid_x0_m_, nx_);
    const auto [j0, j1] = cell_range(box[1], box[3], grid_y0_m_, ny_);
    for (std::size_t j = j0; j <= j1; ++j) {
      for (std::size_t i = i0; i <= i1; ++i) visit(j * nx_ + i);
    }
  };

  // CSR in two passes: count per cell, prefix-sum, fill. Items of a cell come out in
  // ascending facade (building) order, which the tie-breaking of the queries relies on.
  const std::size_t n_cells = nx_ * ny_;
  facade_offsets_.assign(n_cells + 1, 0);
  cell_max_height_m_.assign(n_cells, 0.0);
  for (Facade& f : facades_) {
    for_cells_of_facade(f, [&](std::size_t c) {
      ++f.cells;
      ++facade_offsets_[c + 1];
      cell_max_height_m_[c] = std::max(cell_max_height_m_[c], f.height_m);
    });
  }
  for (std::size_t c = 0; c < n_cells; ++c) facade_offsets_[c + 1] += facade_offsets_[c];
  facade_items_.resize(facade_offsets_[n_cells]);
  {
    std::vector<std::uint32_t> fill(facade_offsets_.begin(), facade_offsets_.end() - 1);
    for (std::size_t fi = 0; fi < facades_.size(); ++fi) {
      for_cells_of_facade(facades_[fi],
                          [&](std::size_t c) { facade_items_[fill[c]++] = static_cast<std::uint32_t>(fi); });
    }
  }
  building_offsets_.assign(n_cells + 1, 0);
  for (std::size_t bi = 0; bi < buildings_.size(); ++bi) {
    for_cells_of_building(bi, [&](std::size_t c) { ++building_offsets_[c + 1]; });
  }
  for (std::size_t c = 0; c < n_cells; ++c) building_offsets_[c + 1] += building_offsets_[c];
  building_items_.resize(building_offsets_[n_cells]);
  {
    std::vector<std::uint32_t> fill(building_offsets_.begin(), building_offsets_.end() - 1);
    for (std::size_t bi = 0; bi < buildings_.size(); ++bi) {
      for_cells_of_building(bi, [&](std::size_t c) { building_items_[fill[c]++] = static_cast<std::uint32_t>(bi); });
    }
  }
}

std::optional<std::size_t> BuildingMap::building_at(double x_m, double y_m) const {
  if (nx_ == 0) return std::nullopt;
  const double fi = std::floor((x_m - grid_x0_m_) / cell_m_);
  const double fj = std::floor((y_m - grid_y0_m_) / cell_m_);
  if (!(fi >= 0.0 && fj >= 0.0 && fi < static_cast<double>(nx_) && fj < static_cast<double>(ny_))) {
    return std::nullopt;
  }
  const std::size_t c = static_cast<std::size_t>(fj) * nx_ + static_cast<std::size_t>(fi);
  for (std::uint32_t k = building_offsets_[c]; k < building_offsets_[c + 1]; ++k) {
    const std::uint32_t bi = building_items_[k];
    const Eigen::Vector4d& box = building_box_[bi];
    if (x_m < box[0] || x_m > box[2] || y_m < box[1] || y_m > box[3]) continue;
    if (ring_contains(buildings_[bi].footprint_xy_m, x_m, y_m)) return bi;
  }
  return std::nullopt;
}

bool BuildingMap::inside_building(double x_m, double y_m, double z_m) const {
  if (nx_ == 0) return false;
  const double fi = std::floor((x_m - grid_x0_m_) / cell_m_);
  const double fj = std::floor((y_m - grid_y0_m_) / cell_m_);
  if (!(fi >= 0.0 && fj >= 0.0 && fi < static_cast<double>(nx_) && fj < static_cast<double>(ny_))) {
    return false;
  }
  const std::size_t c = static_cast<std::size_t>(fj) * nx_ + static_cast<std::size_t>(fi);
  // Every candidate, not the first: a low building may overlap a tall one.
  for (std::uint32_t k = building_offsets_[c]; k < building_offsets_[c + 1]; ++k) {
    const std::uint32_t bi = building_items_[k];
    const Eigen::Vector4d& box = building_box_[bi];
    if (z_m >= buildings_[bi].height_m || z_m < buildings_[bi].base_m) continue;
    if (x_m < box[0] || x_m > box[2] || y_m < box[1] || y_m > box[3]) continue;
    if (ring_contains(buildings_[bi].footprint_xy_m, x_m, y_m)) return true;
  }
  return false;
}

void BuildingMap::check_query(const Eigen::Vector3d& antenna_xyz_m, const Eigen::Vector3d& dir) {
  if (!antenna_xyz_m.allFinite() || !dir.allFinite()) {
    throw DataError("building map query",
                    "antenna " + format_number(antenna_xyz_m.x()) + "," + format_number(antenna_xyz_m.y()) + "," +
                        format_number(antenna_xyz_m.z()) + " m or direction " + format_number(dir.x()) + "," +
                        format_number(dir.y()) + "," + format_number(dir.z()) + " is not finite");
  }
}

double BuildingMap::horizon_s(const Ray& ray) const { return (max_height_m_ - ray.oz) / ray.tan_el; }

bool BuildingMap::underside_hit(const Ray& ray, std::size_t building, double s_begin, double s_end,
                                double& s_hit) const {
  const ExtrudedBuilding& b = buildings_[building];
  if (!(ray.oz < b.base_m)) return false;
  const double s = (b.base_m - ray.oz) / ray.tan_el;  // where the ray reaches the base's height
  if (!(s > s_begin && s <= s_end)) return false;
  const double x = ray.ox + s * ray.vx;
  const double y = ray.oy + s * ray.vy;
  const Eigen::Vector4d& box = building_box_[building];
  if (x < box[0] || x > box[2] || y < box[1] || y > box[3] || !ring_contains(b.footprint_xy_m, x, y)) return false;
  s_hit = s;
  return true;
}

std::optional<std::pair<std::size_t, double>> BuildingMap::underside_above(const Ray& ray, double s_end) const {
  std::optional<std::pair<std::size_t, double>> best;
  const double fi = std::floor((ray.ox - grid_x0_m_) / cell_m_);
  const double fj = std::floor((ray.oy - grid_y0_m_) / cell_m_);
  if (!(fi >= 0.0 && fj >= 0.0 && fi < static_cast<double>(nx_) && fj < static_cast<double>(ny_))) return best;
  const std::size_t c = static_cast<std::size_t>(fj) * nx_ + static_cast<std::size_t>(fi);
  for (std::uint32_t k = building_offsets_[c]; k < building_offsets_[c + 1]; ++k) {
    const std::uint32_t bi = building_items_[k];
    const ExtrudedBuilding& b = buildings_[bi];
    if (!(ray.oz < b.base_m) || !ring_contains(b.footprint_xy_m, ray.ox, ray.oy)) continue;
    double s = 0.0;
    if (underside_hit(ray, bi, 0.0, s_end, s) && (!best || s < best->second)) best = std::make_pair(bi, s);
  }
  return best;
}

bool BuildingMap::ray_blocked(const Ray& ray, double s_begin, double s_end, std::size_t skip, Blockage* first) const {
  if (nx_ == 0 || !(s_end > s_begin)) return false;
  // Clip the horizontal ray to the grid's box (slabs).
  double t0 = s_begin;
  double t1 = s_end;
  const double gx1 = grid_x0_m_ + static_cast<double>(nx_) * cell_m_;
  const double gy1 = grid_y0_m_ + static_cast<double>(ny_) * cell_m_;
  const auto slab = [&](double o, double v, double lo, double hi) {
    if (v == 0.0) return o >= lo && o <= hi;
    double a = (lo - o) / v;
    double b = (hi - o) / v;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    return t0 <= t1;
  };
  if (!slab(ray.ox, ray.vx, grid_x0_m_, gx1) || !slab(ray.oy, ray.vy, grid_y0_m_, gy1)) return false;

  // Amanatides-Woo walk over the cells the ray's horizontal projection crosses in [t0, t1].
  const double top_i = static_cast<double>(nx_ - 1);
  const double top_j = static_cast<double>(ny_ - 1);
  std::size_t i =
      static_cast<std::size_t>(std::clamp(std::floor((ray.ox + t0 * ray.vx - grid_x0_m_) / cell_m_), 0.0, top_i));
  std::size_t j =
      static_cast<std::size_t>(std::clamp(std::floor((ray.oy + t0 * ray.vy - grid_y0_m_) / cell_m_), 0.0, top_j));
  const auto next_boundary = [this](std::size_t cell, double v, double origin, double o) {
    if (v == 0.0) return kInf;
    const double edge = origin + static_cast<double>(v > 0.0 ? cell + 1 : cell) * cell_m_;
    return (edge - o) / v;
  };
  double t_next_x = next_boundary(i, ray.vx, grid_x0_m_, ray.ox);
  double t_next_y = next_boundary(j, ray.vy, grid_y0_m_, ray.oy);
  const double dt_x = ray.vx == 0.0 ? kInf : cell_m_ / std::abs(ray.vx);
  const double dt_y = ray.vy == 0.0 ? kInf : cell_m_ / std::abs(ray.vy);

  double best_s = kInf;
  std::size_t best_f = kNoIndex;
  std::size_t best_b = kNoIndex;
  double t_cell = t0;
  while (true) {
    const std::size_t c = j * nx_ + i;
    const double t_exit = std::min({t_next_x, t_next_y, t1});
    // The ray rises, so where it enters a cell it is at its lowest there.
    if (cell_max_height_m_[c] > ray.oz + t_cell * ray.tan_el) {
      for (std::uint32_t k = facade_offsets_[c]; k < facade_offsets_[c + 1]; ++k) {
        const std::uint32_t fi = facade_items_[k];
        if (fi == skip) continue;
        const Facade& f = facades_[fi];
        const double denom = ray.vx * f.ey_m - ray.vy * f.ex_m;  // v x e
        if (denom == 0.0) continue;                              // parallel: a ray along a wall only grazes it
        const double wx = f.x0_m - ray.ox;
        const double wy = f.y0_m - ray.oy;
        const double inv = 1.0 / denom;
        const double u = (wx * ray.vy - wy * ray.vx) * inv;  // (w x v) / (v x e)
        if (u < 0.0 || u > 1.0) continue;
        const double s = (wx * f.ey_m - wy * f.ex_m) * inv;  // (w x e) / (v x e)
        if (!(s > s_begin && s <= s_end)) continue;
        const double z = ray.oz + s * ray.tan_el;
        if (!(z < f.height_m)) continue;  // over the roof
        double s_hit = s;
        std::size_t hit_f = fi;
        if (z < f.base_m) {
          // Under a raised building's wall: blocked only if the ray rises into its underside.
          if (!underside_hit(ray, f.building, s_begin, s_end, s_hit)) continue;
          hit_f = kNoIndex;
        }
        if (first == nullptr) return true;
        if (s_hit < best_s || (s_hit == best_s && best_f != kNoIndex && (hit_f == kNoIndex || hit_f < best_f))) {
          best_s = s_hit;
          best_f = hit_f;
          best_b = f.building;
        }
      }
    }
    // Nothing unvisited can be nearer than a crossing found at or before this cell's exit.
    if (best_b != kNoIndex && best_s <= t_exit) break;
    if (t_exit >= t1) break;
    if (t_next_x < t_next_y) {
      if (ray.vx > 0.0 ? i + 1 >= nx_ : i == 0) break;
      i = ray.vx > 0.0 ? i + 1 : i - 1;
      t_cell = t_next_x;
      t_next_x += dt_x;
    } else {
      if (ray.vy > 0.0 ? j + 1 >= ny_ : j == 0) break;
      j = ray.vy > 0.0 ? j + 1 : j - 1;
      t_cell = t_next_y;
      t_next_y += dt_y;
    }
  }
  if (best_b == kNoIndex) return false;
  first->building = best_b;
  first->facade = best_f;
  first->distance_m = best_s * std::sqrt(1.0 + ray.tan_el * ray.tan_el);
  first->point_xyz_m =
      Eigen::Vector3d(ray.ox + best_s * ray.vx, ray.oy + best_s * ray.vy, ray.oz + best_s * ray.tan_el);
  return true;
}

bool BuildingMap::line_of_sight(const Eigen::Vector3d& antenna_xyz_m, const Eigen::Vector3d& dir) const {
  check_query(antenna_xyz_m, dir);
  if (!(dir.z() > 0.0)) return false;
  if (inside_building(antenna_xyz_m.x(), antenna_xyz_m.y(), antenna_xyz_m.z())) return false;
  const double h = std::sqrt(dir.x() * dir.x() + dir.y() * dir.y());
  if (!(h > 1e-12 * dir.z())) {  // straight up: clear unless under a raised building
    return !underside_above(Ray{antenna_xyz_m.x(), antenna_xyz_m.y(), antenna_xyz_m.z(), 0.0, 0.0, 1.0}, kInf);
  }
  const Ray ray{antenna_xyz_m.x(), antenna_xyz_m.y(), antenna_xyz_m.z(), dir.x() / h, dir.y() / h, dir.z() / h};
  if (underside_above(ray, horizon_s(ray))) return false;
  return !ray_blocked(ray, 0.0, horizon_s(ray), kNoIndex, nullptr);
}

std::optional<Blockage> BuildingMap::first_blockage(const Eigen::Vector3d& antenna_xyz_m,
                                                    const Eigen::Vector3d& dir) const {
  check_query(antenna_xyz_m, dir);
  Blockage b;
  b.point_xyz_m = antenna_xyz_m;
  if (!(dir.z() > 0.0)) {
    b.building = kNoIndex;
    b.facade = kNoIndex;
    return b;
  }
  if (nx_ == 0) return std::nullopt;
  const double fi = std::floor((antenna_xyz_m.x() - grid_x0_m_) / cell_m_);
  const double fj = std::floor((antenna_xyz_m.y() - grid_y0_m_) / cell_m_);
  if (fi >= 0.0 && fj >= 0.0 && fi < static_cast<double>(nx_) && fj < static_cast<double>(ny_)) {
    const std::size_t c = static_cast<std::size_t>(fj) * nx_ + static_cast<std::size_t>(fi);
    for (std::uint32_t k = building_offsets_[c]; k < building_offsets_[c + 1]; ++k) {
      const std::uint32_t bi = building_items_[k];
      const Eigen::Vector4d& box = building_box_[bi];
      if (antenna_xyz_m.z() >= buildings_[bi].height_m || antenna_xyz_m.z() < buildings_[bi].base_m) continue;
      if (antenna_xyz_m.x() < box[0] || antenna_xyz_m.x() > box[2] || antenna_xyz_m.y() < box[1] ||
          antenna_xyz_m.y() > box[3]) {
        continue;
      }
      if (ring_contains(buildings_[bi].footprint_xy_m, antenna_xyz_m.x(), antenna_xyz_m.y())) {
        b.building = bi;
        b.facade = kNoIndex;
        return b;
      }
    }
  }
  const double h = std::sqrt(dir.x() * dir.x() + dir.y() * dir.y());
  if (!(h > 1e-12 * dir.z())) {  // straight up: only an underside above the antenna stops it
    const Ray up{antenna_xyz_m.x(), antenna_xyz_m.y(), antenna_xyz_m.z(), 0.0, 0.0, 1.0};
    const auto under = underside_above(up, kInf);
    if (!under) return std::nullopt;
    b.building = under->first;
    b.facade = kNoIndex;
    b.distance_m = under->second;
    b.point_xyz_m.z() += under->second;
    return b;
  }
  const Ray ray{antenna_xyz_m.x(), antenna_xyz_m.y(), antenna_xyz_m.z(), dir.x() / h, dir.y() / h, dir.z() / h};
  // Under a raised building the nearest blocker may be its underside, met before any wall.
  const auto under = underside_above(ray, horizon_s(ray));
  if (ray_blocked(ray, 0.0, under ? under->second : horizon_s(ray), kNoIndex, &b)) return b;
  if (!under) return std::nullopt;
  b.building = under->first;
  b.facade = kNoIndex;
  b.distance_m = under->second * std::sqrt(1.0 + ray.tan_el * ray.tan_el);
  b.point_xyz_m = Eigen::Vector3d(ray.ox + under->second * ray.vx, ray.oy + under->second * ray.vy,
                                  ray.oz + under->second * ray.tan_el);
  return b;
}

}  // namespace sumonav::maps
