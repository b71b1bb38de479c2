// The drive pool between a traffic that produces tracks and the drives that consume them: the
// runs come back in submission order whichever side is faster, at most 2 x threads tracks wait
// (submit() blocks beyond that instead of piling them up), one thread drives inline, and the
// failure of the lowest-index drive is the one rethrown.

#include "sumonav/sim/drive_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace sumonav::sim {
namespace {

using namespace std::chrono_literals;

VehicleTrack track_named(std::size_t i) {
  VehicleTrack t;
  t.vehicle_id = "v" + std::to_string(i);
  return t;
}

// A run that says which track it drove.
VehicleRun run_of(const VehicleTrack& track) {
  VehicleRun r;
  r.vehicle.vehicle = track.vehicle_id;
  return r;
}

void expect_in_submission_order(const std::vector<VehicleRun>& runs, std::size_t n) {
  ASSERT_EQ(runs.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(runs[i].vehicle.vehicle, "v" + std::to_string(i));
}

TEST(DrivePool, AFastTrafficAndSlowDrivesGiveEveryRunInOrder) {
  for (const int threads : {1, 2, 3}) {
    DrivePool pool(threads, [](const VehicleTrack& t, std::size_t index) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1 + static_cast<int>(index % 3)));
      return run_of(t);
    });
    for (std::size_t i = 0; i < 40; ++i) pool.submit(track_named(i));
    expect_in_submission_order(pool.finish(), 40);
  }
}

TEST(DrivePool, ASlowTrafficAndFastDrivesGiveEveryRunInOrder) {
  for (const int threads : {1, 2, 3}) {
    DrivePool pool(threads, [](const VehicleTrack& t, std::size_t) { return run_of(t); });
    for (std::size_t i = 0; i < 20; ++i) {
      std::this_thread::sleep_for(2ms);
      pool.submit(track_named(i));
    }
    expect_in_submission_order(pool.finish(), 20);
  }
}

// With 2 threads busy, 4 more tracks wait; the 7th submit() blocks until a drive ends.
TEST(DrivePool, AtMostTwiceTheThreadsTracksWait) {
  std::mutex m;
  std::condition_variable cv;
  bool release = false;
  DrivePool pool(2, [&](const VehicleTrack& t, std::size_t) {
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return release; });
    return run_of(t);
  });
  std::atomic<std::size_t> submitted{0};
  std::thread traffic([&] {
    for (std::size_t i = 0; i < 10; ++i) {
      pool.submit(track_named(i));
      ++submitted;
    }
  });
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (submitted.load() < 6 && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(1ms);
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(submitted.load(), 6u);
  {
    const std::lock_guard<std::mutex> lock(m);
    release = true;
  }
  cv.notify_all();
  traffic.join();
  EXPECT_EQ(submitted.load(), 10u);
  expect_in_submission_order(pool.finish(), 10);
}

TEST(DrivePool, TheLowestIndexFailureIsRethrown) {
  for (const int threads : {1, 3}) {
    DrivePool pool(threads, [](const VehicleTrack& t, std::size_t index) {
      if (index == 7 || index == 12) throw std::runtime_error("drive " + std::to_string(index));
      return run_of(t);
    });
    for (std::size_t i = 0; i < 20; ++i) pool.submit(track_named(i));
    try {
      pool.finish();
      ADD_FAILURE() << "no failure rethrown";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "drive 7");
    }
  }
}

}  // namespace
}  // namespace sumonav::sim
