#include "sumonav/sim/traffic_recording.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string_view>

#include "sumonav/core/crc32c.hpp"
#include "sumonav/core/errors.hpp"
#include "error_message.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/sim/sumo_simulation.hpp"
#include "traffic_step_equality.hpp"

namespace sumonav::sim {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("sumonav_rec_" + std::to_string(::getpid()) + "_" + name)).string();
}

/// Writes `bytes` to `path` in place (quicker than write_file_atomically, for many trials).
void overwrite(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// Records the test grid's traffic, every vehicle, until `end_s`; returns the live steps.
std::vector<TrafficStep> record_grid(const std::string& path, double end_s) {
  SumoConfig c;
  c.sumocfg = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";
  c.end_s = end_s;
  SumoSimulation sim(c);
  TrafficRecorder rec(path, sim.step_length_s(), sim.projection());
  std::vector<TrafficStep> live;
  TrafficStep s;
  while (sim.step(s)) {
    rec.record(s);
    live.push_back(s);
  }
  rec.finish();
  return live;
}

/// A recording of one step at t = 0.1 s holding `vehicles` (states all zero, edge "e").
std::string tiny_recording(const std::string& path, const std::vector<std::string>& vehicles) {
  TrafficRecorder rec(path, 0.1, maps::NetProjection::from_location("0,0", "+proj=utm +zone=18", "t"));
  TrafficStep s;
  s.t_s = 0.1;
  for (const std::string& id : vehicles) {
    VehicleState v;
    v.vehicle_id = id;
    v.edge_id = "e";
    s.vehicles.push_back(v);
  }
  rec.record(s);
  rec.finish();
  return read_file(path);
}

std::uint32_t u32_at(const std::string& data, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i)
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(data[at + i])) << (8 * i);
  return v;
}

/// One block of a format-2 file: where it starts (its length field) and its payload's length.
struct Block {
  std::size_t at = 0;
  std::uint32_t n = 0;
};

/// The blocks after the 12-byte prefix, walked by docs/formats.md's layout alone (no CRC check).
std::vector<Block> blocks_of(const std::string& data) {
  std::vector<Block> out;
  for (std::size_t at = 12; at + 8 <= data.size();) {
    const Block b{at, u32_at(data, at)};
    out.push_back(b);
    at += 8 + b.n;
  }
  return out;
}

/// `data` with block `b`'s payload replaced by `payload`, length and CRC-32C made to match.
std::string reframed(const std::string& data, const Block& b, const std::string& payload) {
  std::string frame;
  for (std::size_t i = 0; i < 4; ++i) frame.push_back(static_cast<char>((payload.size() >> (8 * i)) & 0xff));
  frame += payload;
  const std::uint32_t crc = crc32c(frame);
  for (std::size_t i = 0; i < 4; ++i) frame.push_back(static_cast<char>((crc >> (8 * i)) & 0xff));
  return data.substr(0, b.at) + frame + data.substr(b.at + 8 + b.n);
}

// `sumonav record` and the traffic worker only record the states, so they skip the geodetic
// conversion (skip_geodetic): the file is the same byte for byte, the states differ only in
// their position, left NaN, and a replay of the file converts x/y/z as before.
TEST(TrafficRecording, ARecordingWithoutGeodeticPositionsIsTheSameFile) {
  const std::string with_path = temp_path("geo.bin");
  const std::string without_path = temp_path("planar.bin");
  struct Removed {  // also when an assertion returns early
    std::vector<std::string> paths;
    ~Removed() {
      std::error_code ec;
      for (const std::string& p : paths) fs::remove(p, ec);
    }
  } removed{{with_path, without_path}};
  const std::vector<TrafficStep> with = record_grid(with_path, 120.0);
  SumoConfig c;
  c.sumocfg = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";
  c.end_s = 120.0;
  std::size_t states = 0;
  {
    SumoSimulation sim(c);
    sim.skip_geodetic();
    TrafficRecorder rec(without_path, sim.step_length_s(), sim.projection());
    TrafficStep s;
    std::size_t k = 0;
    while (sim.step(s)) {
      rec.record(s);
      ASSERT_LT(k, with.size());
      // Every field as the converting run's but the position, which is NaN.
      TrafficStep converted = with[k++];
      for (const VehicleState& v : s.vehicles) {
        ASSERT_TRUE(std::isnan(v.position.lat_rad) && std::isnan(v.position.lon_rad) && std::isnan(v.position.h_m));
        ++states;
      }
      TrafficStep planar = s;
      for (VehicleState& v : planar.vehicles) v.position = Geodetic{};
      for (VehicleState& v : converted.vehicles) v.position = Geodetic{};
      test::expect_same_step(converted, planar);
    }
    EXPECT_EQ(k, with.size());
    rec.finish();
  }
  EXPECT_GT(states, 1000u);
  EXPECT_EQ(read_file(without_path), read_file(with_path));
  TrafficReplay replay(without_path);
  TrafficStep r;
  for (const TrafficStep& live : with) {
    ASSERT_TRUE(replay.step(r));
    test::expect_same_step(live, r);
  }
}

TEST(TrafficRecording, ReplayEqualsLiveRunBitForBit) {
  const std::string path = temp_path("grid.bin");
  const std::vector<TrafficStep> live = record_grid(path, 300.0);
  std::size_t vehicle_steps = 0;
  for (const TrafficStep& s : live) vehicle_steps += s.vehicles.size();
  TrafficReplay replay(path);
  EXPECT_EQ(replay.step_length_s(), 0.1);
  TrafficStep s;
  for (const TrafficStep& expected : live) {
    ASSERT_TRUE(replay.step(s));
    test::expect_same_step(expected, s);
  }
  EXPECT_FALSE(replay.step(s));
  EXPECT_FALSE(replay.step(s));
  const auto bytes = fs::file_size(path);
  RecordProperty("bytes_per_vehicle_step",
                 std::to_string(static_cast<double>(bytes) / static_cast<double>(vehicle_steps)));
  EXPECT_LT(static_cast<double>(bytes) / static_cast<double>(vehicle_steps), 20.0);
  fs::remove(path);
}

// docs/formats.md: the prefix, then blocks of u32 length, payload, CRC-32C of both; a header
// block, one block per step, and an end record counting the steps; nothing after it.
TEST(TrafficRecording, FileIsChecksummedBlocksAsDocumented) {
  const std::string path = temp_path("layout.bin");
  const std::vector<TrafficStep> live = record_grid(path, 20.0);
  const std::string data = read_file(path);
  ASSERT_EQ(data.substr(0, 8), "SNTRAF01");
  EXPECT_EQ(u32_at(data, 8), 3u);
  const std::vector<Block> blocks = blocks_of(data);
  ASSERT_EQ(blocks.size(), live.size() + 2);
  for (const Block& b : blocks) {
    EXPECT_EQ(u32_at(data, b.at + 4 + b.n), crc32c(data.data() + b.at, 4 + std::size_t{b.n})) << "byte " << b.at;
  }
  EXPECT_EQ(blocks.back().at + 8 + blocks.back().n, data.size());
  // Step blocks end with a step record (tag 3) and start with it or with name records (1, 2).
  for (std::size_t k = 1; k + 1 < blocks.size(); ++k) {
    const auto tag = static_cast<unsigned char>(data[blocks[k].at + 4]);
    EXPECT_TRUE(tag == 1 || tag == 2 || tag == 3) << "step " << k;
  }
  const Block& end = blocks.back();
  ASSERT_EQ(live.size(), 200u);  // a two-byte count: 0xc8 0x01
  EXPECT_EQ(end.n, 3u);
  EXPECT_EQ(data.substr(end.at + 4, 3), "\x04\xc8\x01");
  fs::remove(path);
}

// Issue 20: of 20 single-bit flips in a recording of format 1, 4 passed silently. Every single
// bit of the first 10 s of the grid's traffic (header, vehicle and edge name records,
// departures, states, end record: about 66,000 bits) is flipped in turn: each is refused when the
// replay opens the file, before any state is handed out, naming the block and its first byte.
TEST(TrafficRecording, EveryBitFlipIsRefusedAtOpening) {
  const std::string path = temp_path("flip.bin");
  const std::vector<TrafficStep> live = record_grid(path, 10.0);
  std::size_t departures = 0;
  for (const TrafficStep& s : live) departures += s.departed.size();
  ASSERT_GE(departures, 3u);
  const std::string good = read_file(path);
  const std::vector<Block> blocks = blocks_of(good);
  ASSERT_EQ(blocks.size(), live.size() + 2);

  // What the error must name for a flip in byte `i` outside the length fields.
  std::vector<std::string> expected(good.size());
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const std::string name = k == 0 ? "header" : k + 1 == blocks.size() ? "end record" : "step " + std::to_string(k);
    for (std::size_t i = blocks[k].at; i < blocks[k].at + 8 + blocks[k].n; ++i) {
      expected[i] = path + " " + name + " (byte " + std::to_string(blocks[k].at) +
                    "): checksum mismatch: the recording is damaged; record it again";
    }
  }
  const auto started = std::chrono::steady_clock::now();
  std::size_t flips = 0;
  std::size_t refused = 0;
  std::size_t named = 0;
  // The byte is flipped in place (pwrite), which the next open reads from the page cache.
  const int fd = ::open(path.c_str(), O_WRONLY);
  ASSERT_GE(fd, 0);
  const auto put = [&](std::size_t i, char c) { ASSERT_EQ(::pwrite(fd, &c, 1, static_cast<off_t>(i)), 1); };
  for (std::size_t i = 0; i < good.size(); ++i) {
    const auto length = std::find_if(blocks.begin(), blocks.end(), [&](const Block& b) { return i - b.at < 4; });
    for (int bit = 0; bit < 8; ++bit) {
      put(i, static_cast<char>(good[i] ^ (1 << bit)));
      const std::string message = sumonav::test::data_error([&] { TrafficReplay r(path); });
      ++flips;
      if (message.empty()) continue;  // no DataError
      ++refused;
      if (i < 8) {
        named += message == path + ": not a sumonav traffic recording (bad magic)";
      } else if (i < 12) {
        named += message.find("record it again") != std::string::npos;
      } else if (length != blocks.end()) {
        // A length that now points elsewhere: the block's CRC, or the file's end, says so.
        named += message.find("(byte " + std::to_string(length->at) + "): ") != std::string::npos &&
                 message.find("record it again") != std::string::npos;
      } else {
        named += message == expected[i];
        EXPECT_EQ(message, expected[i]) << "byte " << i << " bit " << bit;
      }
    }
    put(i, good[i]);
  }
  ::close(fd);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  RecordProperty("bits_flipped", std::to_string(flips));
  RecordProperty("bits_refused", std::to_string(refused));
  RecordProperty("seconds", std::to_string(seconds));
  EXPECT_EQ(flips, 8 * good.size());
  EXPECT_EQ(refused, flips);
  EXPECT_EQ(named, flips);
  // The undamaged file still replays.
  ASSERT_EQ(read_file(path), good);
  TrafficReplay replay(path);
  TrafficStep s;
  for (const TrafficStep& expected_step : live) {
    ASSERT_TRUE(replay.step(s));
    test::expect_same_step(expected_step, s);
  }
  fs::remove(path);
}

// The replay reads its file a MiB at a time: a recording of several MiB, whose blocks straddle
// the chunks, replays bit for bit, and damage past the first chunks is named with its file
// offset as in a small file (a flipped bit, a truncation, bytes after the end record).
TEST(TrafficRecording, ARecordingOfSeveralMebibytesReplaysAndIsCheckedInChunks) {
  const std::string path = temp_path("large.bin");
  std::vector<TrafficStep> steps;
  {
    TrafficRecorder rec(path, 0.1, maps::NetProjection::from_location("0,0", "+proj=utm +zone=18", "t"));
    for (int k = 1; k <= 600; ++k) {
      TrafficStep s;
      s.t_s = 0.1 * k;
      for (int v = 0; v < 400; ++v) {
        VehicleState x;
        x.vehicle_id = "v" + std::to_string(v);
        x.edge_id = "e" + std::to_string((v + k / 50) % 37);
        x.t_s = s.t_s;
        // Positions and speeds that change every step, so no state repeats the last one.
        x.x_m = 3.0 * v + 0.1 * k;
        x.y_m = 2.0 * v - 0.07 * k;
        x.z_m = 0.01 * k;
        x.speed_mps = 0.001 * (v + k);
        x.heading_rad = 1e-4 * (v * k % 60000);
        s.vehicles.push_back(x);
      }
      rec.record(s);
    }
    rec.finish();
  }
  const std::string good = read_file(path);
  ASSERT_GT(good.size(), std::size_t{3} << 20);
  std::vector<TrafficStep> first_pass;
  {
    TrafficReplay replay(path);
    TrafficStep s;
    while (replay.step(s)) first_pass.push_back(s);
  }
  ASSERT_EQ(first_pass.size(), 600u);
  // The same steps as a stream given the whole file at once (TrafficStream's decoding).
  TrafficStream stream(path);
  stream.append(good);
  for (const TrafficStep& expected : first_pass) {
    TrafficStep s;
    ASSERT_TRUE(stream.next(s));
    test::expect_same_step(expected, s);
  }
  EXPECT_EQ(first_pass.back().vehicles.size(), 400u);
  EXPECT_EQ(first_pass.back().vehicles[399].vehicle_id, "v399");

  const std::vector<Block> blocks = blocks_of(good);
  ASSERT_EQ(blocks.size(), 602u);
  // A flipped bit in a step block past the third MiB.
  const auto late = std::find_if(blocks.begin(), blocks.end(), [](const Block& b) { return b.at > (3u << 20); });
  ASSERT_NE(late, blocks.end());
  const auto k = static_cast<std::size_t>(late - blocks.begin());
  std::string bad = good;
  bad[late->at + 20] = static_cast<char>(bad[late->at + 20] ^ 0x10);
  overwrite(path, bad);
  EXPECT_EQ(sumonav::test::data_error([&] { TrafficReplay r(path); }),
            path + " step " + std::to_string(k) + " (byte " + std::to_string(late->at) +
                "): checksum mismatch: the recording is damaged; record it again");
  // Cut inside that block.
  overwrite(path, good.substr(0, late->at + 10));
  const std::string cut = sumonav::test::data_error([&] { TrafficReplay r(path); });
  EXPECT_NE(cut.find("step " + std::to_string(k) + " (byte " + std::to_string(late->at) + "): the file ends inside "),
            std::string::npos)
      << cut;
  // Bytes after the end record, counted.
  overwrite(path, good + std::string(5000, 'x'));
  EXPECT_EQ(sumonav::test::data_error([&] { TrafficReplay r(path); }),
            path + " byte " + std::to_string(good.size()) +
                ": 5000 bytes after the end record: the recording is damaged; record it again");
  fs::remove(path);
}

TEST(TrafficRecording, EveryTruncationIsRefusedAtOpening) {
  const std::string path = temp_path("cut.bin");
  record_grid(path, 10.0);
  const std::string good = read_file(path);
  const std::vector<Block> blocks = blocks_of(good);
  // Cut in place from the end (ftruncate), shortest last.
  const int fd = ::open(path.c_str(), O_WRONLY);
  ASSERT_GE(fd, 0);
  for (std::size_t size = good.size(); size-- > 0;) {
    ASSERT_EQ(::ftruncate(fd, static_cast<off_t>(size)), 0);
    const std::string message = sumonav::test::data_error([&] { TrafficReplay r(path); });
    if (size < 8) {
      EXPECT_EQ(message, path + ": not a sumonav traffic recording (bad magic)") << size;
    } else {
      EXPECT_NE(message.find("the recording is truncated; record it again"), std::string::npos)
          << size << ": " << message;
    }
  }
  ::close(fd);
  // At a block boundary: the file ends without its end record, after the step before.
  const std::size_t cut = blocks[3].at;
  overwrite(path, good.substr(0, cut));
  EXPECT_EQ(sumonav::test::data_error([&] { TrafficReplay r(path); }),
            path + " byte " + std::to_string(cut) +
                " (after step 2): the file ends without its end record: the recording is truncated; record it again");
  // Inside one: the length runs past the end.
  overwrite(path, good.substr(0, cut + 10));
  EXPECT_EQ(sumonav::test::data_error([&] { TrafficReplay r(path); }),
            path + " step 3 (byte " + std::to_string(cut) +
                "): the file ends inside this block (its length announces " + std::to_string(blocks[3].n) +
                " bytes and a 4-byte checksum; 6 follow): the recording is truncated; record it again");
  // Inside a length.
  overwrite(path, good.substr(0, cut + 3));
  EXPECT_EQ(sumonav::test::data_error([&] { TrafficReplay r(path); }),
            path + " step 3 (byte " + std::to_string(cut) +
                "): the file ends inside its length: the recording is truncated; record it again");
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

TEST(TrafficRecording, ForeignOldAndOverlongFilesAreDataErrors) {
  const std::string path = temp_path("bad.bin");
  write_file_atomically(path, "not a recording");
  EXPECT_EQ(sumonav::test::data_error([&] { TrafficReplay r(path); }),
            path + ": not a sumonav traffic recording (bad magic)");
  // Format 1 (no checksums): recorded by an older sumonav.
  write_file_atomically(path, std::string("SNTRAF01\x01\0\0\0", 12) + std::string(40, '\0'));
  EXPECT_EQ(sumonav::test::data_error([&] { TrafficReplay r(path); }),
            path +
                ": traffic recording of format 1, which has no checksums; this build reads format 3 only: record "
                "it again");
  // Format 2: its states are stamped one SUMO step late.
  write_file_atomically(path, std::string("SNTRAF01\x02\0\0\0", 12) + std::string(40, '\0'));
  EXPECT_EQ(sumonav::test::data_error([&] { TrafficReplay r(path); }),
            path +
                ": traffic recording of format 2, whose states are one SUMO step late against SUMO's own clock "
                "(FCD); this build reads format 3 only: record it again");
  EXPECT_THROW(TrafficReplay r(path), UnusableRecording);
  write_file_atomically(path, std::string("SNTRAF01\x07\0\0\0", 12));
  EXPECT_EQ(
      sumonav::test::data_error([&] { TrafficReplay r(path); }),
      path + ": traffic recording format 7 is not supported (this build reads 3): record it again with this build");
  // Bytes after the end record.
  std::string data = tiny_recording(path, {"a"});
  write_file_atomically(path, data + "x");
  EXPECT_EQ(sumonav::test::data_error([&] { TrafficReplay r(path); }),
            path + " byte " + std::to_string(data.size()) +
                ": 1 bytes after the end record: the recording is damaged; record it again");
  fs::remove(path);
  EXPECT_NE(sumonav::test::data_error([&] { TrafficReplay r(path); }).find("cannot open file"), std::string::npos);
}

// A block whose checksum holds (a writer's bug, or a crafted file) is still decoded with care.
TEST(TrafficRecording, ABlockWithAValidChecksumButBadRecordsIsADataError) {
  const std::string path = temp_path("crafted.bin");
  const std::string data = tiny_recording(path, {});
  const std::vector<Block> blocks = blocks_of(data);
  ASSERT_EQ(blocks.size(), 3u);
  // The step block is 03 <t> 00 00 00: its state count (the last 00) becomes 2^58.
  std::string payload = data.substr(blocks[1].at + 4, blocks[1].n);
  ASSERT_EQ(payload.size(), 12u);
  payload.replace(11, 1, std::string("\x80\x80\x80\x80\x80\x80\x80\x80\x04", 9));
  write_file_atomically(path, reframed(data, blocks[1], payload));
  TrafficReplay huge(path);
  TrafficStep s;
  EXPECT_EQ(sumonav::test::data_error([&] { huge.step(s); }),
            path + " step 1 (byte " + std::to_string(blocks[1].at) +
                "): damaged traffic recording at byte 99: state count 288230376151711744 exceeds the block: the "
                "recording is damaged; record it again");
  // An end record counting other steps than the file holds.
  std::string end = data.substr(blocks[2].at + 4, blocks[2].n);
  end[1] = 5;
  write_file_atomically(path, reframed(data, blocks[2], end));
  EXPECT_EQ(sumonav::test::data_error([&] { TrafficReplay r(path); }),
            path + " end record (byte " + std::to_string(blocks[2].at) +
                "): the end record does not count the 1 steps before it: the recording is damaged; record it again");
  fs::remove(path);
}

// Every step of a finished replay, from `replay` (selected or not).
std::vector<TrafficStep> steps_of(TrafficReplay& replay) {
  std::vector<TrafficStep> out;
  TrafficStep s;
  while (replay.step(s)) out.push_back(s);
  return out;
}

// Feeds `bytes` to `stream` in pieces of 1, 7, 333 and 4096 bytes in turn, taking every step
// as soon as its block is complete.
std::vector<TrafficStep> streamed(TrafficStream& stream, const std::string& bytes) {
  std::vector<TrafficStep> out;
  const std::size_t pieces[] = {1, 7, 333, 4096};
  TrafficStep s;
  for (std::size_t at = 0, k = 0; at < bytes.size(); ++k) {
    const std::size_t n = std::min(pieces[k % 4], bytes.size() - at);
    stream.append(std::string_view(bytes).substr(at, n));
    at += n;
    while (stream.next(s)) out.push_back(s);
  }
  return out;
}

// The study follows a recording while its worker writes it: the bytes, in pieces that cut
// blocks anywhere, give the replay's steps bit for bit, each as soon as its block is there.
TEST(TrafficStream, PiecesOfTheFileGiveTheReplaysStepsBitForBit) {
  const std::string path = temp_path("stream.bin");
  const std::vector<TrafficStep> live = record_grid(path, 120.0);
  const std::string bytes = read_file(path);
  TrafficStream stream(path);
  const std::vector<TrafficStep> got = streamed(stream, bytes);
  EXPECT_EQ(stream.bytes(), bytes.size());
  EXPECT_NO_THROW(stream.finish());
  ASSERT_EQ(got.size(), live.size());
  for (std::size_t i = 0; i < live.size(); ++i) test::expect_same_step(live[i], got[i]);
  TrafficStep s;
  EXPECT_FALSE(stream.next(s));
  fs::remove(path);
}

// TrafficRecorder writes every step through to its temp file, so a reader of that file gets
// each step right after record() returned.
TEST(TrafficStream, FollowsTheRecordersTempFileStepByStep) {
  const std::string path = temp_path("follow.bin");
  SumoConfig c;
  c.sumocfg = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";
  c.end_s = 30.0;
  SumoSimulation sim(c);
  TrafficRecorder rec(path, sim.step_length_s(), sim.projection());
  std::ifstream temp(TrafficRecorder::temp_path_of(path, static_cast<long>(::getpid())), std::ios::binary);
  ASSERT_TRUE(temp.is_open());
  TrafficStream stream(path);
  const auto read_new = [&] {
    temp.clear();
    std::string chunk(1 << 16, '\0');
    temp.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    chunk.resize(static_cast<std::size_t>(temp.gcount()));
    stream.append(chunk);
  };
  TrafficStep live;
  TrafficStep got;
  std::size_t steps = 0;
  while (sim.step(live)) {
    rec.record(live);
    read_new();
    ASSERT_TRUE(stream.next(got)) << "t = " << live.t_s;
    test::expect_same_step(live, got);
    EXPECT_FALSE(stream.next(got));
    ++steps;
  }
  EXPECT_EQ(steps, 300u);
  rec.finish();
  read_new();
  EXPECT_FALSE(stream.next(got));
  EXPECT_NO_THROW(stream.finish());
  fs::remove(path);
}

// A selection asks once per vehicle, departed vehicles first in departure order, and gives
// exactly the chosen vehicles' states of the whole replay, bit for bit; a stream the same.
TEST(TrafficStream, ASelectionDeliversTheChosenVehiclesOnlyAskingOncePerVehicle) {
  const std::string path = temp_path("select.bin");
  record_grid(path, 200.0);
  TrafficReplay whole(path);
  const std::vector<TrafficStep> all = steps_of(whole);
  // The order in which a TrackCollector meets the vehicles: departures, then states.
  std::vector<std::string> first_seen;
  std::set<std::string> seen;
  for (const TrafficStep& s : all) {
    for (const std::string& id : s.departed) {
      if (seen.insert(id).second) first_seen.push_back(id);
    }
    for (const VehicleState& v : s.vehicles) {
      if (seen.insert(v.vehicle_id).second) first_seen.push_back(v.vehicle_id);
    }
  }
  ASSERT_GT(first_seen.size(), 20u);
  const auto chosen = [](const std::string& id) { return id == "probe" || id.back() == '3' || id.back() == '7'; };
  std::vector<std::string> asked;
  const auto keep = [&](const std::string& id) {
    asked.push_back(id);
    return chosen(id);
  };
  TrafficReplay selected(path);
  selected.select(keep);
  const std::vector<TrafficStep> some = steps_of(selected);
  EXPECT_EQ(asked, first_seen);
  asked.clear();
  TrafficStream stream(path);
  stream.select(keep);
  const std::vector<TrafficStep> some_streamed = streamed(stream, read_file(path));
  EXPECT_EQ(asked, first_seen);
  ASSERT_EQ(some.size(), all.size());
  ASSERT_EQ(some_streamed.size(), all.size());
  std::size_t kept = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    TrafficStep expected = all[i];
    std::erase_if(expected.vehicles, [&](const VehicleState& v) { return !chosen(v.vehicle_id); });
    kept += expected.vehicles.size();
    test::expect_same_step(expected, some[i]);
    test::expect_same_step(expected, some_streamed[i]);
  }
  EXPECT_GT(kept, all.size());
  fs::remove(path);
}

// What a stream cannot know before its bytes are complete, finish() says; damage inside a
// block is refused when the block is complete, as a replay refuses it at opening.
TEST(TrafficStream, ATruncatedDamagedOrOverlongStreamIsRefused) {
  const std::string path = temp_path("stream-bad.bin");
  record_grid(path, 10.0);
  const std::string good = read_file(path);
  const std::vector<Block> blocks = blocks_of(good);
  {
    TrafficStream cut(path);
    streamed(cut, good.substr(0, blocks[3].at + 10));
    EXPECT_EQ(sumonav::test::data_error([&] { cut.finish(); }),
              path + " byte " + std::to_string(blocks[3].at + 10) +
                  " (after step 2): the file ends without its end record: the recording is truncated; record it "
                  "again");
  }
  {
    TrafficStream empty(path);
    EXPECT_EQ(sumonav::test::data_error([&] { empty.finish(); }),
              path + ": not a sumonav traffic recording (bad magic)");
  }
  {
    std::string flipped = good;
    const std::size_t i = blocks[5].at + 9;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x04);
    TrafficStream damaged(path);
    EXPECT_EQ(sumonav::test::data_error([&] { streamed(damaged, flipped); }),
              path + " step 5 (byte " + std::to_string(blocks[5].at) +
                  "): checksum mismatch: the recording is damaged; record it again");
  }
  {
    TrafficStream overlong(path);
    streamed(overlong, good + "xy");
    EXPECT_EQ(sumonav::test::data_error([&] { overlong.finish(); }),
              path + " byte " + std::to_string(good.size()) +
                  ": 2 bytes after the end record: the recording is damaged; record it again");
  }
  {
    std::string foreign = good;
    foreign[0] = 'X';
    TrafficStream other(path);
    EXPECT_EQ(sumonav::test::data_error([&] { streamed(other, foreign); }),
              path + ": not a sumonav traffic recording (bad magic)");
  }
  fs::remove(path);
}

}  // namespace
}  // namespace sumonav::sim
