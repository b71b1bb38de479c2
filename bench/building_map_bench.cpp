// BuildingMap cost on Kingston's downtown (docs/buildings.md): loading the building file, one
// line-of-sight test, one reflection search for a blocked satellite, and a 12-satellite GNSS
// epoch (line of sight for each, reflection search for each blocked one, one by one and
// together). Antennas stand at
// 1.5 m on the lane centrelines of the net inside the densest square kilometre.
// Run: build/bench/building_map_bench [--benchmark_filter=Epoch]

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/building_map.hpp"
#include "sumonav/maps/building_polygons.hpp"
#include "kingston_downtown.hpp"

namespace {

using namespace sumonav;
using maps::BuildingMap;
using maps::kDefaultReflectionRange_m;
using maps::Reflection;

const std::string kDir = SUMONAV_KINGSTON_DIR;
constexpr double kAntennaHeight_m = 1.5;

const maps::BuildingFile& kingston_buildings() {
  static const maps::BuildingFile file = maps::read_building_polygons(kDir + "/buildings.poly.xml");
  return file;
}

const BuildingMap& kingston_map(double cell_m) {
  static std::vector<std::pair<double, std::unique_ptr<BuildingMap>>> maps_by_cell;
  for (const auto& [c, m] : maps_by_cell) {
    if (c == cell_m) return *m;
  }
  maps_by_cell.emplace_back(
      cell_m, std::make_unique<BuildingMap>(kingston_buildings().buildings, maps::BuildingMapConfig{cell_m}));
  return *maps_by_cell.back().second;
}

const std::vector<Eigen::Vector3d>& antennas() {
  static const std::vector<Eigen::Vector3d> points =
      bench::downtown_antennas(kDir + "/kingston.net.xml", kingston_map(15.0), kAntennaHeight_m);
  return points;
}

// 12 satellites over the sky, elevations 10-85 deg; the constellation turns by 37 deg in
// azimuth from one epoch to the next so that epochs see the streets from every side.
constexpr std::array<double, 12> kElevation_deg{10, 15, 20, 25, 30, 35, 45, 50, 60, 65, 75, 85};
Eigen::Vector3d satellite(std::size_t epoch, std::size_t k) {
  const double az = units::deg_to_rad(30.0 * static_cast<double>(k) + 37.0 * static_cast<double>(epoch));
  const double el = units::deg_to_rad(kElevation_deg[k]);
  return {std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el)};
}
constexpr std::size_t kEpochsPerAntenna = 10;

void BM_LoadKingston(benchmark::State& state) {
  for (auto _ : state) {
    const maps::BuildingFile file = maps::read_building_polygons(kDir + "/buildings.poly.xml");
    const BuildingMap map(file.buildings, maps::BuildingMapConfig{15.0});
    benchmark::DoNotOptimize(map.facade_count());
  }
  state.counters["buildings"] = static_cast<double>(kingston_buildings().buildings.size());
}
BENCHMARK(BM_LoadKingston)->Unit(benchmark::kMillisecond);

void BM_IndexKingston(benchmark::State& state) {
  const auto& buildings = kingston_buildings().buildings;
  for (auto _ : state) {
    const BuildingMap map(buildings, maps::BuildingMapConfig{15.0});
    benchmark::DoNotOptimize(map.facade_count());
  }
}
BENCHMARK(BM_IndexKingston)->Unit(benchmark::kMillisecond);

void BM_LineOfSight(benchmark::State& state) {
  const BuildingMap& map = kingston_map(static_cast<double>(state.range(0)));
  const auto& ants = antennas();
  std::size_t n = 0;
  std::size_t visible = 0;
  for (auto _ : state) {
    const std::size_t a = (n / 12) % ants.size();
    const bool los = map.line_of_sight(ants[a], satellite(n / 12 / ants.size(), n % 12));
    visible += los ? 1u : 0u;
    benchmark::DoNotOptimize(los);
    ++n;
  }
  state.counters["visible_fraction"] = static_cast<double>(visible) / static_cast<double>(n);
}
BENCHMARK(BM_LineOfSight)->Arg(10)->Arg(15)->Arg(20)->Unit(benchmark::kMicrosecond);

// Reflection searches for blocked satellites only (what the receiver model asks for).
void BM_ReflectionOfBlocked(benchmark::State& state) {
  const BuildingMap& map = kingston_map(static_cast<double>(state.range(0)));
  const auto& ants = antennas();
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> blocked;
  for (std::size_t e = 0; e < kEpochsPerAntenna && blocked.size() < 20000; ++e) {
    for (const Eigen::Vector3d& a : ants) {
      for (std::size_t k = 0; k < 12; ++k) {
        if (!map.line_of_sight(a, satellite(e, k))) blocked.emplace_back(a, satellite(e, k));
      }
    }
  }
  std::size_t n = 0;
  std::size_t found = 0;
  for (auto _ : state) {
    const auto& [a, d] = blocked[n % blocked.size()];
    const auto r = map.reflection(a, d);
    found += r ? 1u : 0u;
    benchmark::DoNotOptimize(r);
    ++n;
  }
  state.counters["reflected_fraction"] = static_cast<double>(found) / static_cast<double>(n);
}
BENCHMARK(BM_ReflectionOfBlocked)->Arg(10)->Arg(15)->Arg(20)->Unit(benchmark::kMicrosecond);

// One GNSS epoch: 12 line-of-sight tests and a reflection search for each blocked satellite.
void BM_Epoch12(benchmark::State& state) {
  const BuildingMap& map = kingston_map(static_cast<double>(state.range(0)));
  const auto& ants = antennas();
  std::size_t n = 0;
  std::size_t blocked = 0;
  std::size_t reflected = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& a = ants[n % ants.size()];
    const std::size_t epoch = n / ants.size();
    for (std::size_t k = 0; k < 12; ++k) {
      const Eigen::Vector3d d = satellite(epoch, k);
      if (map.line_of_sight(a, d)) continue;
      ++blocked;
      const auto r = map.reflection(a, d);
      reflected += r ? 1u : 0u;
      benchmark::DoNotOptimize(r);
    }
    ++n;
  }
  state.counters["antennas"] = static_cast<double>(ants.size());
  state.counters["blocked_per_epoch"] = static_cast<double>(blocked) / static_cast<double>(n);
  state.counters["nlos_per_epoch"] = static_cast<double>(reflected) / static_cast<double>(n);
  state.counters["us_per_satellite"] = benchmark::Counter(static_cast<double>(n) * 12.0 * 1e-6,
                                                          benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Epoch12)->Arg(10)->Arg(15)->Arg(20)->Unit(benchmark::kMicrosecond);

// The same epochs with the blocked satellites' reflections searched together
// (BuildingMap::reflections, what the receiver does): the same results, one window walk.
void BM_Epoch12Batched(benchmark::State& state) {
  const BuildingMap& map = kingston_map(static_cast<double>(state.range(0)));
  const auto& ants = antennas();
  std::size_t n = 0;
  std::size_t blocked = 0;
  std::size_t reflected = 0;
  std::vector<Eigen::Vector3d> dirs;
  std::vector<std::optional<Reflection>> found;
  for (auto _ : state) {
    const Eigen::Vector3d& a = ants[n % ants.size()];
    const std::size_t epoch = n / ants.size();
    dirs.clear();
    for (std::size_t k = 0; k < 12; ++k) {
      const Eigen::Vector3d d = satellite(epoch, k);
      if (!map.line_of_sight(a, d)) dirs.push_back(d);
    }
    found.assign(dirs.size(), std::nullopt);
    map.reflections(a, dirs, kDefaultReflectionRange_m, found);
    blocked += dirs.size();
    for (const std::optional<Reflection>& r : found) reflected += r ? 1u : 0u;
    benchmark::DoNotOptimize(found.data());
    ++n;
  }
  state.counters["blocked_per_epoch"] = static_cast<double>(blocked) / static_cast<double>(n);
  state.counters["nlos_per_epoch"] = static_cast<double>(reflected) / static_cast<double>(n);
}
BENCHMARK(BM_Epoch12Batched)->Arg(10)->Arg(15)->Arg(20)->Unit(benchmark::kMicrosecond);

}  // namespace
