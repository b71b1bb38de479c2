#include "sumonav/sim/drive_pool.hpp"

#include <algorithm>

namespace sumonav::sim {

DrivePool::DrivePool(int threads, Work work) : work_(std::move(work)), threads_(std::max(1, threads)) {
  if (threads_ > 1) {
    for (int i = 0; i < threads_; ++i) workers_.emplace_back([this] { worker(); });
  }
}

DrivePool::~DrivePool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    if (!finished_) queue_.clear();
  }
  has_work_.notify_all();
  for (std::thread& t : workers_) {
    if (t.joinable()) t.join();
  }
}

void DrivePool::submit(VehicleTrack&& track) {
  std::size_t index = 0;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    index = submitted_++;
    runs_.emplace_back();
    errors_.emplace_back();
    if (threads_ > 1) {
      has_room_.wait(lock, [&] { return queue_.size() < 2 * static_cast<std::size_t>(threads_); });
      queue_.emplace_back(index, std::move(track));
      has_work_.notify_one();
      return;
    }
  }
  std::optional<VehicleRun> run;
  std::exception_ptr error;
  try {
    run = work_(track, index);
  } catch (...) {
    error = std::current_exception();
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  runs_[index] = std::move(run);
  errors_[index] = error;
  ++done_;
}

void DrivePool::worker() {
  for (;;) {
    std::pair<std::size_t, VehicleTrack> item;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      has_work_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      item = std::move(queue_.front());
      queue_.erase(queue_.begin());
      has_room_.notify_one();
    }
    std::optional<VehicleRun> run;
    std::exception_ptr error;
    try {
      run = work_(item.second, item.first);
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    runs_[item.first] = std::move(run);
    errors_[item.first] = error;
    ++done_;
    has_room_.notify_all();
  }
}

std::vector<VehicleRun> DrivePool::finish() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    has_room_.wait(lock, [&] { return done_ == submitted_; });
    finished_ = true;
  }
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
  std::vector<VehicleRun> out;
  out.reserve(runs_.size());
  for (std::optional<VehicleRun>& r : runs_) out.push_back(std::move(*r));
  return out;
}

std::size_t DrivePool::done() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

}  // namespace sumonav::sim
