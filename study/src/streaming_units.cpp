#include "streaming_units.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <utility>

#include "sumonav/core/errors.hpp"

namespace sumonav::study {

StreamingUnits::StreamingUnits(int threads, RunsOf runs_of, MakeDrive make_drive, Finished finished, int batch_steps)
    : threads_(std::max(1, threads)),
      runs_of_(std::move(runs_of)),
      make_drive_(std::move(make_drive)),
      finished_(std::move(finished)),
      batch_steps_(std::max(1, batch_steps)) {}

void StreamingUnits::state(std::int64_t start_index, const std::string& track_id, const VehicleState& s) {
  auto it = tracks_.find(start_index);
  if (it == tracks_.end()) {
    if (not_here_.count(start_index)) return;
    Track t;
    t.id = track_id;
    for (const int run : runs_of_(start_index, track_id)) {
      Drive d;
      d.run = run;
      d.drive = make_drive_(track_id, run);
      t.drives.push_back(std::move(d));
    }
    // A track no run drives here is not followed at all.
    if (t.drives.empty()) {
      not_here_.insert(start_index);
      return;
    }
    it = tracks_.emplace(start_index, std::move(t)).first;
  }
  // A track takes one state a step: reserved once per batch, its states take no more (a very
  // long batch, which only a test asks for, grows past kBatchSteps as a vector does).
  if (it->second.pending.capacity() == 0) {
    it->second.pending.reserve(static_cast<std::size_t>(std::min(batch_steps_, kBatchSteps)));
  }
  it->second.pending.push_back(s);
}

void StreamingUnits::dropped(std::int64_t start_index) {
  tracks_.erase(start_index);
  not_here_.erase(start_index);
}

void StreamingUnits::hand_over(std::int64_t start_index, std::vector<UnitKey> keys) {
  not_here_.erase(start_index);
  if (keys.empty()) {
    tracks_.erase(start_index);
    return;
  }
  const auto it = tracks_.find(start_index);
  if (it == tracks_.end()) {
    throw Error("streaming units: track " + std::to_string(start_index) + " handed over without drives");
  }
  it->second.ended = true;
  it->second.keys = std::move(keys);
  ended_.push_back(start_index);
}

void StreamingUnits::after_step() {
  if (++steps_ % batch_steps_ == 0) flush();
}

// Feeds the track's pending states to each of its drives and ends them once handed over. A
// drive's DataError fails that unit only; anything else propagates.
void StreamingUnits::advance(Track& t) {
  for (Drive& d : t.drives) {
    if (!d.failure.empty()) continue;
    try {
      for (const VehicleState& s : t.pending) d.drive->push(s);
      if (t.ended) {
        d.result = d.drive->finish();
        d.drive.reset();
      }
    } catch (const DataError& e) {
      d.failure = e.what();
      d.drive.reset();
    }
  }
  t.pending.clear();
  t.pending.shrink_to_fit();
}

void StreamingUnits::flush() {
  std::vector<Track*> work;
  for (auto& [index, t] : tracks_) {
    if (!t.pending.empty() || t.ended) work.push_back(&t);
  }
  std::vector<std::exception_ptr> errors(work.size());
  std::atomic<std::size_t> next{0};
  const auto run = [&] {
    for (std::size_t k = next.fetch_add(1); k < work.size(); k = next.fetch_add(1)) {
      try {
        advance(*work[k]);
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  const std::size_t helpers =
      std::min(static_cast<std::size_t>(threads_ - 1), work.size() > 1 ? work.size() - 1 : std::size_t{0});
  {
    // Joined however the scope is left (a thread that cannot start throws here).
    struct Joined {
      std::vector<std::thread> threads;
      ~Joined() {
        for (std::thread& th : threads) th.join();
      }
    } pool;
    for (std::size_t k = 0; k < helpers; ++k) pool.threads.emplace_back(run);
    run();
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  const std::vector<std::int64_t> ended = std::move(ended_);
  ended_.clear();
  for (const std::int64_t index : ended) {
    Track& t = tracks_.at(index);
    for (const UnitKey& key : t.keys) {
      const auto d =
          std::find_if(t.drives.begin(), t.drives.end(), [&key](const Drive& x) { return x.run == key.run; });
      if (d == t.drives.end()) {
        throw Error("streaming units: no drive of run " + std::to_string(key.run) + " for track '" + t.id + "'");
      }
      finished_(key, t.id, std::move(d->result), d->failure);
    }
    tracks_.erase(index);
  }
}

}  // namespace sumonav::study
