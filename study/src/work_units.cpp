#include "sumonav/study/work_units.hpp"

#include "sumonav/core/file_io.hpp"

namespace sumonav::study {

std::vector<int> runs_of_traffic(const scenarios::MonteCarloSettings& mc, int g) {
  std::vector<int> runs;
  for (int r = g; r < mc.runs; r += mc.traffic_seeds) runs.push_back(r);
  return runs;
}

bool UnitPlanner::shard_drives(std::int64_t start_index, const std::vector<int>& group_runs) const {
  for (const int r : group_runs) {
    if ((start_index * runs_ + r) % shard_.count == shard_.index) return true;
  }
  return false;
}

std::vector<int> UnitPlanner::runs_to_drive(const std::string& vehicle, std::int64_t start_index,
                                            const std::vector<int>& group_runs,
                                            const std::set<std::pair<int, std::string>>& done) const {
  std::vector<int> runs;
  for (const int r : group_runs) {
    if ((start_index * runs_ + r) % shard_.count != shard_.index) continue;
    if (done.count({r, vehicle})) continue;
    runs.push_back(r);
  }
  return runs;
}

std::vector<UnitKey> UnitPlanner::units_of(const std::string& vehicle, std::int64_t position, std::int64_t start_index,
                                           const std::vector<int>& group_runs, std::uint64_t traffic_seed,
                                           const std::set<std::pair<int, std::string>>& done) {
  std::vector<UnitKey> mine;
  for (const int r : group_runs) {
    std::string stem;
    if (nav_files_)
      stem = (runs_ > 1 ? "r" + std::to_string(r) + "_" : "") + unique_file_name(used_stems_[r], "", vehicle, "");
    const std::int64_t number = start_index * runs_ + r;
    if (number % shard_.count != shard_.index) continue;
    if (done.count({r, vehicle})) continue;
    mine.push_back(UnitKey{r, unit_order(r, position), traffic_seed, std::move(stem)});
  }
  return mine;
}

}  // namespace sumonav::study
