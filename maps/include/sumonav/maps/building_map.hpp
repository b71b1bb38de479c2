#pragma once
// The building map of an urban canyon: footprints extruded from a bottom height (0: the flat
// ground; above it for a deck, a bridge or an overhang, OSM's min_height) to a roof height,
// prisms indexed on a uniform grid over their facades, with the ray queries GNSS visibility
// needs: line of sight from an antenna to a far-field satellite, the first obstruction, and the
// single specular facade reflection that lets a blocked satellite arrive NLOS (image method).
// See docs/buildings.md.
//
// Frame: the net frame of the SUMO network the buildings belong to: x east-ish, y north-ish
// (grid axes of the projection), z up; metres. A satellite's ENU azimuth A becomes the grid
// azimuth A - gamma with gamma = NetProjection::grid_convergence_rad(x, y).
// Directions are vectors toward the satellite (far field: the satellite is at infinity, all
// its rays are parallel); they need not be normalised, but must point above the horizon.
//
// Queries are const, allocate nothing and are safe to call from several threads at once.
// Results are deterministic: ties are broken by the lower facade (or building) index.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace sumonav::maps {

/// One building: a footprint ring in net x/y [m] (counter-clockwise or clockwise; the closing
/// vertex may be repeated or not) extruded from `base_m` to `height_m` [m] above the ground.
/// A ray passing below `base_m` (under an overhang) is not blocked by it.
struct ExtrudedBuilding {
  std::string id;
  std::vector<Eigen::Vector2d> footprint_xy_m;
  double height_m = 0.0;  ///< top of the walls (flat roof) [m], > base_m
  double base_m = 0.0;    ///< bottom of the walls [m], >= 0 (0: standing on the ground)
};

struct BuildingMapConfig {
  /// Side of a grid cell [m]. Smaller cells mean fewer facades per cell visited and more
  /// cells per ray; 10-20 m suits city blocks (docs/buildings.md has the measured trade-off).
  /// Grown automatically (see BuildingMap::cell_size_m) if the grid would exceed
  /// kMaxGridCells cells.
  double cell_size_m = 15.0;
};

inline constexpr std::size_t kMaxGridCells = std::size_t{1} << 24;
/// Default horizontal reach [m] of the reflection search, antenna to reflection point.
inline constexpr double kDefaultReflectionRange_m = 150.0;

/// One vertical wall: footprint edge `edge` (vertex edge -> edge+1, cyclic, of the footprint
/// as stored by the map) of building `building`, from `base_m` to `height_m`.
struct Facade {
  double x0_m = 0.0;         ///< start vertex x [m]
  double y0_m = 0.0;         ///< start vertex y [m]
  double ex_m = 0.0;         ///< edge vector to the end vertex, x [m]
  double ey_m = 0.0;         ///< edge vector to the end vertex, y [m]
  double nx = 0.0;           ///< outward unit normal (away from the footprint's interior), x
  double ny = 0.0;           ///< outward unit normal, y
  double height_m = 0.0;     ///< top [m]
  double base_m = 0.0;       ///< bottom [m]
  double inv_length2 = 0.0;  ///< 1 / |edge|^2 [1/m^2]
  std::uint32_t building = 0;
  std::uint32_t edge = 0;
  std::uint32_t cells = 0;  ///< grid cells it is listed in (BuildingMap's index)
};

/// What stops a ray first.
struct Blockage {
  std::size_t building = 0;  ///< index into BuildingMap::buildings()
  /// Index into BuildingMap::facade(); kNoIndex when the antenna is inside `building` or the
  /// ray meets the underside of a raised building (distance_m > 0 then).
  std::size_t facade = 0;
  double distance_m = 0.0;                                ///< along the (3D) ray from its start to the wall [m]
  Eigen::Vector3d point_xyz_m = Eigen::Vector3d::Zero();  ///< where the ray meets the wall
};
inline constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);

/// A single specular reflection off a vertical facade (image method, far-field satellite).
struct Reflection {
  std::size_t building = 0;                               ///< index into BuildingMap::buildings()
  std::size_t edge = 0;                                   ///< footprint edge of that building (vertex edge -> edge+1)
  std::size_t facade = 0;                                 ///< index into BuildingMap::facade()
  Eigen::Vector3d point_xyz_m = Eigen::Vector3d::Zero();  ///< reflection point P on the wall
  /// Unit vector from the antenna toward P: the reflected signal arrives from there,
  /// d' = d - 2 (d.n) n.
  Eigen::Vector3d arrival_dir = Eigen::Vector3d::Zero();
  Eigen::Vector2d normal_xy = Eigen::Vector2d::Zero();  ///< the wall's outward unit normal n
  double incidence_angle_rad = 0.0;                     ///< acos(d.n): 0 at normal incidence, pi/2 grazing
  /// Reflected minus direct path length [m]: 2 D (d.n), D = distance antenna -> wall plane.
  double extra_delay_m = 0.0;
  double distance_m = 0.0;  ///< |P - antenna| [m]
};

class BuildingMap {
 public:
  /// Every query throws DataError for a non-finite antenna position or direction.
  ///
  /// Indexes `buildings`. Throws DataError naming the building id when a footprint has fewer
  /// than 3 distinct vertices, a non-finite coordinate, an area below 1e-6 m^2, or a height
  /// that is not finite and > 0. (The file reader drops and reports zero-area footprints
  /// before they get here), or a base that is not finite, >= 0 and below the height.
  /// Throws ConfigError when cell_size_m is not finite and > 0.
  explicit BuildingMap(std::vector<ExtrudedBuilding> buildings, const BuildingMapConfig& config = {});

  /// The buildings, with footprints as stored: the closing vertex removed.
  const std::vector<ExtrudedBuilding>& buildings() const noexcept { return buildings_; }
  std::size_t facade_count() const noexcept { return facades_.size(); }
  const Facade& facade(std::size_t index) const { return facades_.at(index); }
  /// Grid cell side in use [m] (the configured one unless the grid had to be coarsened).
  double cell_size_m() const noexcept { return cell_m_; }
  std::size_t grid_cells_x() const noexcept { return nx_; }
  std::size_t grid_cells_y() const noexcept { return ny_; }
  /// Tallest building [m] (0 for an empty map).
  double max_height_m() const noexcept { return max_height_m_; }

  /// Index of the lowest-index building whose footprint contains (x, y) [m] (even-odd rule;
  /// a point exactly on a wall may go either way), or nullopt.
  std::optional<std::size_t> building_at(double x_m, double y_m) const;
  /// True when (x, y, z) [m] is inside a building: within a footprint, at or above its base
  /// and below its roof. An antenna there receives nothing.
  bool inside_building(double x_m, double y_m, double z_m = 0.0) const;

  /// True when nothing stands between the antenna (net x/y/z [m], z above ground) and a
  /// satellite in direction `dir` (toward the satellite): the antenna is not inside a
  /// building and no facade is crossed at or above its base and below its roof. A ray exactly
  /// grazing a roof edge is clear; one grazing a raised base is blocked. False for dir at or below the horizon (dir.z <= 0).
  bool line_of_sight(const Eigen::Vector3d& antenna_xyz_m, const Eigen::Vector3d& dir) const;
  /// The first obstruction along that ray, or nullopt when the line of sight is clear.
  /// At or below the horizon the blocker is the Earth: building = facade = kNoIndex,
  /// distance 0.
  std::optional<Blockage> first_blockage(const Eigen::Vector3d& antenna_xyz_m, const Eigen::Vector3d& dir) const;

  /// The single facade reflection by which a plane wave from direction `dir` reaches the
  /// antenna, or nullopt. A facade with outward normal n qualifies when the antenna is in
  /// front of it (distance D to its plane > 0) and so is the satellite (d.n > 0); the
  /// reflection point P = A + (D / d.n) d' lies on the facade segment, at or above its base
  /// and strictly below its roof, at most `max_distance_m` [m] from the antenna horizontally; and both legs, A -> P
  /// and P -> satellite (along d), are unobstructed. Among those, the one with the smallest
  /// extra delay 2 D (d.n) wins (the earliest echo, the one a receiver's correlator would
  /// track), ties to the lower facade index. The direct path is not looked at: call this for
  /// blocked satellites (or for multipath on visible ones). nullopt when the antenna is
  /// inside a building or dir is at or below the horizon.
  std::optional<Reflection> reflection(const Eigen::Vector3d& antenna_xyz_m, const Eigen::Vector3d& dir,
                                       double max_distance_m = kDefaultReflectionRange_m) const;
  /// reflection() for several directions from one antenna: out[k] is exactly
  /// reflection(antenna_xyz_m, dirs[k], max_distance_m), bit for bit. One walk over the search
  /// window's cells serves up to kBatchDirections directions at once (a facade's distance to
  /// the antenna is computed once for all of them), so an epoch's blocked satellites cost
  /// little more than its lowest one. Throws DataError as reflection() does (for the first
  /// offending direction) and when out.size() != dirs.size().
  void reflections(const Eigen::Vector3d& antenna_xyz_m, std::span<const Eigen::Vector3d> dirs, double max_distance_m,
                   std::span<std::optional<Reflection>> out) const;
  static constexpr std::size_t kBatchDirections = 32;

 private:
  /// One direction's reflection search (building_reflection.cpp).
  struct ReflectionSearch;
  /// Sets up the search for unit-normalisable `dir` from an antenna that is below the tallest
  /// roof and outside every building; false when no facade can be lit from there.
  bool start_search(const Eigen::Vector3d& antenna_xyz_m, const Eigen::Vector3d& dir, double max_distance_m,
                    ReflectionSearch& search) const;
  /// Tests the kept candidates' legs, earliest first: the first whose both legs are clear.
  std::optional<Reflection> resolve(const Eigen::Vector3d& antenna_xyz_m, const ReflectionSearch& search) const;
  /// Whether a reflection search is pointless from this antenna: below the ground, at or above
  /// the tallest roof, or inside a building.
  bool no_reflection_from(const Eigen::Vector3d& antenna_xyz_m, double max_distance_m) const;
  /// Walks the window [i0, i1] x [j0, j1]: for each cell (i, j) that holds a facade and whose
  /// row comes within sqrt(reach2) [m] of the antenna, seeing = cell_filter(near2, rise)
  /// (near2 the squared horizontal distance from the antenna to the cell [m^2], rise its
  /// tallest wall above the antenna [m]); when seeing > 0, visit(facade, index, wall_m, near_m,
  /// seeing) for each of its facades the antenna stands in front of (wall_m > 0 [m] from its
  /// plane). With kNearestOnly, a facade is visited only from the cell of its point nearest the
  /// antenna, near_m [m] away (once, however many cells it crosses); without, from every cell
  /// it crosses, with near_m = 0. Defined where it is used.
  template <bool kNearestOnly, class CellFilter, class Visit>
  void for_window_facades(const Eigen::Vector3d& antenna_xyz_m, std::size_t i0, std::size_t i1, std::size_t j0,
                          std::size_t j1, double reach2, CellFilter&& cell_filter, Visit&& visit) const;
  /// A horizontal ray o + s v (|v| = 1, s = horizontal distance [m]) rising as
  /// z = oz + s tan_el.
  struct Ray {
    double ox, oy, oz, vx, vy, tan_el;
  };
  /// Whether a facade other than `skip` is crossed below its roof at s in (s_begin, s_end].
  /// With `first` set, finds the nearest such crossing and writes it there.
  bool ray_blocked(const Ray& ray, double s_begin, double s_end, std::size_t skip, Blockage* first) const;
  /// Horizontal distance beyond which the ray is above every roof (may be <= 0).
  double horizon_s(const Ray& ray) const;
  /// Whether the ray, below a raised building's base at its start, reaches the base's height at
  /// some s in (s_begin, s_end] within the footprint (it enters through the underside); the
  /// s is written to `s_hit`.
  bool underside_hit(const Ray& ray, std::size_t building, double s_begin, double s_end, double& s_hit) const;
  /// The nearest underside met by a ray starting below a raised building's footprint, as
  /// (building, s), s in (0, s_end]; nullopt when there is none.
  std::optional<std::pair<std::size_t, double>> underside_above(const Ray& ray, double s_end) const;
  /// Throws DataError when the antenna position or the direction is not finite.
  static void check_query(const Eigen::Vector3d& antenna_xyz_m, const Eigen::Vector3d& dir);

  std::vector<ExtrudedBuilding> buildings_;
  std::vector<Facade> facades_;
  std::vector<Eigen::Vector4d> building_box_;  // xmin, ymin, xmax, ymax [m]
  // Uniform grid: cell (i, j) covers [x0 + i c, x0 + (i+1) c) x [y0 + j c, ...), index j nx + i.
  double grid_x0_m_ = 0.0;
  double grid_y0_m_ = 0.0;
  double cell_m_ = 15.0;
  std::size_t nx_ = 0;
  std::size_t ny_ = 0;
  double max_height_m_ = 0.0;
  // CSR lists: facades crossing each cell (within 1e-6 m), buildings whose box overlaps it.
  std::vector<std::uint32_t> facade_offsets_;
  std::vector<std::uint32_t> facade_items_;
  std::vector<double> cell_max_height_m_;
  std::vector<std::uint32_t> building_offsets_;
  std::vector<std::uint32_t> building_items_;
};

}  // namespace sumonav::maps
