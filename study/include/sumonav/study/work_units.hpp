#pragma once
// The work units of a study and how they are spread. A unit is one (run, equipped vehicle)
// drive; the track at position p of a traffic's replay in run r has the study-wide sort key
// unit_order(r, p) = r * 2^20 + p, which orders every output. The track that started k-th in
// the traffic has, in run r, the unit number k * runs + r, which spreads the units over shards
// and MPI ranks (unit u belongs to shard u mod N): known when the track starts, so a shard
// keeps in memory only the tracks it will drive.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sumonav/scenarios/scenario.hpp"

namespace sumonav::study {

inline constexpr int kPositionBits = 20;
/// The largest track position in one traffic (and the position of a whole-traffic failure).
inline constexpr std::int64_t kMaxPosition = (std::int64_t{1} << kPositionBits) - 1;

/// The sort key of the unit of run `run` and track position `position`.
inline std::int64_t unit_order(int run, std::int64_t position) {
  return (std::int64_t{run} << kPositionBits) | position;
}

/// The runs that drive in traffic seed number g (run r drives in seed traffic.seed + r mod M).
std::vector<int> runs_of_traffic(const scenarios::MonteCarloSettings& mc, int g);

struct ShardChoice {
  int index = 0;
  int count = 1;
};

/// One work unit to run: which run, its sort key, its traffic, and its nav file stem.
struct UnitKey {
  int run = 0;
  std::int64_t order = 0;
  std::uint64_t traffic_seed = 0;
  std::string stem;  ///< nav_<stem>_... file names; "" without nav files
};

/// Turns a traffic's tracks into this shard's units. File stems are taken for every track of
/// every run, run here or not, so that the names never depend on the shard or on what an
/// earlier session stored.
class UnitPlanner {
 public:
  /// `used_stems` (per run) outlives the planner: stems stay unique across traffic seeds.
  UnitPlanner(int runs, ShardChoice shard, bool nav_files, std::map<int, std::set<std::string>>& used_stems)
      : runs_(runs), shard_(shard), nav_files_(nav_files), used_stems_(used_stems) {}

  /// The units of the track of `vehicle` at `position` (its hand-over order), started as
  /// track `start_index`, over `group_runs` that belong to this shard and are not in `done`
  /// (pairs of run and vehicle already stored).
  std::vector<UnitKey> units_of(const std::string& vehicle, std::int64_t position, std::int64_t start_index,
                                const std::vector<int>& group_runs, std::uint64_t traffic_seed,
                                const std::set<std::pair<int, std::string>>& done);
  /// The runs of `group_runs` whose units of the track of `vehicle` started as `start_index`
  /// belong to this shard and are not in `done`: the runs units_of will give it, known when
  /// the track starts (streaming drives).
  std::vector<int> runs_to_drive(const std::string& vehicle, std::int64_t start_index,
                                 const std::vector<int>& group_runs,
                                 const std::set<std::pair<int, std::string>>& done) const;
  /// Whether any run of `group_runs` of the track started as `start_index` belongs to this shard.
  bool shard_drives(std::int64_t start_index, const std::vector<int>& group_runs) const;

 private:
  int runs_;
  ShardChoice shard_;
  bool nav_files_;
  std::map<int, std::set<std::string>>& used_stems_;
};

}  // namespace sumonav::study
