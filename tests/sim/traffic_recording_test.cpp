#include "sumonav/sim/traffic_recording.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/sim/sumo_simulation.hpp"
#include "traffic_step_equality.hpp"

namespace sumonav::sim {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("sumonav_rec_" + std::to_string(::getpid()) + "_" + name)).string();
}

TEST(TrafficRecording, ReplayEqualsLiveRunBitForBit) {
  const std::string path = temp_path("grid.bin");
  std::vector<TrafficStep> live;
  std::size_t vehicle_steps = 0;
  {
    SumoConfig c;
    c.sumocfg = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";
    c.end_s = 300.0;
    SumoSimulation sim(c);
    TrafficRecorder rec(path, sim.step_length_s(), sim.projection());
    TrafficStep s;
    while (sim.step(s)) {
      rec.record(s);
      vehicle_steps += s.vehicles.size();
      live.push_back(s);
    }
    rec.finish();
  }
  TrafficReplay replay(path);
  EXPECT_EQ(replay.step_length_s(), 0.1);
  TrafficStep s;
  for (const TrafficStep& expected : live) {
    ASSERT_TRUE(replay.step(s));
    test::expect_same_step(expected, s);
  }
  EXPECT_FALSE(replay.step(s));
  const auto bytes = fs::file_size(path);
  RecordProperty("bytes_per_vehicle_step",
                 std::to_string(static_cast<double>(bytes) / static_cast<double>(vehicle_steps)));
  EXPECT_LT(static_cast<double>(bytes) / static_cast<double>(vehicle_steps), 20.0);
  fs::remove(path);
}

TEST(TrafficRecording, UnfinishedRecordingLeavesNothing) {
  const std::string path = temp_path("unfinished.bin");
  {
    TrafficRecorder rec(path, 0.1, maps::NetProjection::from_location("0,0", "+proj=utm +zone=18", "t"));
    TrafficStep s;
    s.t_s = 0.1;
    rec.record(s);
  }
  EXPECT_FALSE(fs::exists(path));
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path())) {
    EXPECT_EQ(e.path().filename().string().find("sumonav_rec_" + std::to_string(::getpid()) + "_unfinished"),
              std::string::npos);
  }
}

TEST(TrafficRecording, DamagedFilesAreDataErrors) {
  const std::string path = temp_path("bad.bin");
  write_file_atomically(path, "not a recording");
  EXPECT_THROW(TrafficReplay r(path), DataError);
  // A truncated recording: the header survives, the steps do not.
  {
    TrafficRecorder rec(path, 0.1, maps::NetProjection::from_location("0,0", "+proj=utm +zone=18", "t"));
    TrafficStep s;
    s.t_s = 0.1;
    VehicleState v;
    v.vehicle_id = "a";
    v.edge_id = "e";
    s.vehicles.push_back(v);
    rec.record(s);
    rec.finish();
  }
  std::string data = read_file(path);
  data.resize(data.size() - 4);
  write_file_atomically(path, data);
  TrafficReplay r(path);
  TrafficStep s;
  try {
    while (r.step(s)) {
    }
    FAIL() << "truncation not detected";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("damaged traffic recording"), std::string::npos);
  }
  // A count far beyond the file's size is damage, not an allocation failure.
  {
    TrafficRecorder rec(path, 0.1, maps::NetProjection::from_location("0,0", "+proj=utm +zone=18", "t"));
    TrafficStep empty;
    empty.t_s = 0.1;
    rec.record(empty);
    rec.finish();
  }
  data = read_file(path);
  // ... 03 <t> 00 00 00 | 04 01: replace the state count (third 00) by 2^58.
  data.replace(data.size() - 3, 1, std::string("\x80\x80\x80\x80\x80\x80\x80\x80\x04", 9));
  write_file_atomically(path, data);
  TrafficReplay huge(path);
  EXPECT_THROW(while (huge.step(s)){}, DataError);
  fs::remove(path);
  EXPECT_THROW(TrafficReplay r2(path), DataError);
}

}  // namespace
}  // namespace sumonav::sim
