#include "sumonav/sim/track_collector.hpp"

#include <algorithm>
#include <cmath>

#include "sumonav/core/rng.hpp"
#include "sumonav/core/seed_tree.hpp"

namespace sumonav::sim {

bool equipped_by_draw(std::uint64_t seed, const std::string& id) { return seeds::equip(seed, id).uniform() < 0.5; }

TrackCollector::TrackCollector(std::vector<std::string> named, int random, std::uint64_t seed, Sink sink)
    : named_(named.begin(), named.end()),
      random_left_(random),
      all_(named.empty() && random == 0),
      seed_(seed),
      sink_(std::move(sink)) {}

bool TrackCollector::equips(const std::string& id) {
  const auto it = decided_.find(id);
  if (it != decided_.end()) return it->second;
  bool yes = all_ || named_.count(id) > 0;
  if (!yes && random_left_ > 0 && equipped_by_draw(seed_, id)) {
    yes = true;
    --random_left_;
  }
  if (named_.count(id)) seen_named_.insert(id);
  decided_.emplace(id, yes);
  return yes;
}

void TrackCollector::complete(const std::string& key) {
  auto it = running_.find(key);
  if (it == running_.end()) return;
  Running done = std::move(it->second);
  running_.erase(it);
  order_.erase(std::find(order_.begin(), order_.end(), key));
  ++completed_;
  if (done.states >= 2) {
    sink_(std::move(done.track));
  } else if (done.kept && stream_.dropped) {
    stream_.dropped(done.track.start_index);
  }
}

void TrackCollector::add(const TrafficStep& step) {
  // Decide in departure order, as a live SUMO selector does, so that a replay (whose states
  // come in another order) equips the same "random" vehicles.
  for (const std::string& id : step.departed) equips(id);
  std::vector<std::string> present;
  for (const VehicleState& s : step.vehicles) {
    if (!equips(s.vehicle_id)) continue;
    present.push_back(s.vehicle_id);
    auto it = running_.find(s.vehicle_id);
    if (it != running_.end() && it->second.states > 0) {
      const double gap = s.t_s - it->second.last_t_s;
      if (step_s_ == 0.0) step_s_ = gap;
      if (std::abs(gap - step_s_) > 1e-6) {
        complete(s.vehicle_id);
        it = running_.end();
      }
    }
    if (it == running_.end()) {
      const int segment = ++segments_[s.vehicle_id];
      Running r;
      r.track.vehicle_id = segment == 1 ? s.vehicle_id : s.vehicle_id + "#" + std::to_string(segment);
      r.track.start_index = started_++;
      r.kept = !keep_ || keep_(r.track.start_index);
      it = running_.emplace(s.vehicle_id, std::move(r)).first;
      order_.push_back(s.vehicle_id);
    }
    Running& r = it->second;
    ++r.states;
    r.last_t_s = s.t_s;
    if (!r.kept) continue;
    if (stream_.state) {
      stream_.state(r.track.start_index, r.track.vehicle_id, s);
    } else {
      r.track.states.push_back(s);
    }
  }
  for (const std::string& id : step.arrived) complete(id);
  // A tracked vehicle absent from this step (left without arriving) ends its track.
  std::sort(present.begin(), present.end());
  const std::vector<std::string> running = order_;
  for (const std::string& id : running) {
    if (!std::binary_search(present.begin(), present.end(), id)) complete(id);
  }
}

void TrackCollector::finish() {
  const std::vector<std::string> running = order_;
  for (const std::string& id : running) complete(id);
}

std::vector<std::string> TrackCollector::missing_named() const {
  std::vector<std::string> out;
  for (const std::string& n : named_) {
    if (!seen_named_.count(n)) out.push_back(n);
  }
  return out;
}

}  // namespace sumonav::sim
