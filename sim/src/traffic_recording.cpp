#include "sumonav/sim/traffic_recording.hpp"

#include <unistd.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "sumonav/core/crc32c.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav::sim {
namespace {

constexpr char kMagic[8] = {'S', 'N', 'T', 'R', 'A', 'F', '0', '1'};
// Format 2 wraps the records of format 1 in checksummed blocks; format 3 stamps the states on
// SUMO's clock (the FCD time), where format 2 was one step late.
constexpr std::uint32_t kVersion = 3;
constexpr std::size_t kPrefixBytes = sizeof kMagic + 4;  // magic, u32 version
constexpr std::size_t kBlockFrameBytes = 8;              // u32 length before, u32 CRC-32C after
// A step record takes at least 12 bytes (tag, f64 time, three counts); an end record at most 11.
constexpr std::uint32_t kMinStepPayload = 12;
constexpr std::uint8_t kTagVehicle = 1;
constexpr std::uint8_t kTagEdge = 2;
constexpr std::uint8_t kTagStep = 3;
constexpr std::uint8_t kTagEnd = 4;

// Resolution of each stored quantity, in its SI unit.
constexpr double kScale[7] = {1e3, 1e3, 1e3, 1e4, 1e4, 1e6, 1e6};  // x y z speed accel heading slope

void put_uvarint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>((v & 0x7f) | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}

void put_svarint(std::string& out, std::int64_t v) {
  put_uvarint(out, (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
}

void put_f64(std::string& out, double v) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
}

void put_string(std::string& out, const std::string& s) {
  put_uvarint(out, s.size());
  out += s;
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

std::uint32_t get_u32(const std::string& data, std::size_t pos) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(data[pos + static_cast<std::size_t>(i)])) << (8 * i);
  return v;
}

/// Decodes the unsigned varint at data[p, end) into `v` and moves `p` past it; false when it
/// does not end before `end` or is longer than 64 bits.
bool get_uvarint(const std::string& data, std::size_t& p, std::size_t end, std::uint64_t& v) {
  v = 0;
  for (int shift = 0; shift < 64 && p < end; shift += 7) {
    const auto b = static_cast<std::uint8_t>(data[p++]);
    v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
    if ((b & 0x80) == 0) return true;
  }
  return false;
}

/// `payload` framed as a block: its u32 length, the payload, then the CRC-32C of both.
std::string block(const std::string& payload) {
  if (payload.size() > std::numeric_limits<std::uint32_t>::max() - kBlockFrameBytes) {
    throw Error("a traffic recording block of " + std::to_string(payload.size()) + " bytes exceeds the format's 4 GiB");
  }
  std::string out;
  out.reserve(payload.size() + kBlockFrameBytes);
  put_u32(out, static_cast<std::uint32_t>(payload.size()));
  out += payload;
  put_u32(out, crc32c(out));
  return out;
}

std::int64_t quantum(double value, double scale) { return std::llround(value * scale); }

std::int64_t* fields(VehicleState& s, std::int64_t q[7]) {
  q[0] = quantum(s.x_m, kScale[0]);
  q[1] = quantum(s.y_m, kScale[1]);
  q[2] = quantum(s.z_m, kScale[2]);
  q[3] = quantum(s.speed_mps, kScale[3]);
  q[4] = quantum(s.accel_mps2, kScale[4]);
  q[5] = quantum(s.heading_rad, kScale[5]);
  q[6] = quantum(s.slope_rad, kScale[6]);
  return q;
}

void assign(VehicleState& s, const std::int64_t q[7]) {
  s.x_m = static_cast<double>(q[0]) / kScale[0];
  s.y_m = static_cast<double>(q[1]) / kScale[1];
  s.z_m = static_cast<double>(q[2]) / kScale[2];
  s.speed_mps = static_cast<double>(q[3]) / kScale[3];
  s.accel_mps2 = static_cast<double>(q[4]) / kScale[4];
  s.heading_rad = static_cast<double>(q[5]) / kScale[5];
  s.slope_rad = static_cast<double>(q[6]) / kScale[6];
}

}  // namespace

void quantize_planar(VehicleState& state) {
  std::int64_t q[7];
  fields(state, q);
  assign(state, q);
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  state.position = Geodetic{kNan, kNan, kNan};
}

void quantize(VehicleState& state, const maps::NetProjection& projection) {
  quantize_planar(state);
  state.position = projection.to_geodetic(state.x_m, state.y_m, state.z_m);
}

std::string TrafficRecorder::temp_path_of(const std::string& path, long pid) {
  return path + ".tmp." + std::to_string(pid);
}

TrafficRecorder::TrafficRecorder(const std::string& path, double step_s, const maps::NetProjection& projection)
    : path_(path), tmp_(temp_path_of(path, static_cast<long>(::getpid()))), pending_(tmp_) {
  check_writable_target(path, "--out");
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw Error("cannot create '" + tmp_ + "'");
  std::string prefix(kMagic, sizeof kMagic);
  put_u32(prefix, kVersion);
  std::string header;
  put_f64(header, step_s);
  put_string(header, format_number(projection.net_offset().x()) + "," + format_number(projection.net_offset().y()));
  put_string(header, projection.proj_parameter());
  const Geodetic& o = projection.plane_origin();
  put_f64(header, o.lat_rad);
  put_f64(header, o.lon_rad);
  put_f64(header, o.h_m);
  write_bytes(prefix + block(header));
}

TrafficRecorder::~TrafficRecorder() {
  if (!finished_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void TrafficRecorder::write_bytes(const std::string& bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw Error("cannot write '" + tmp_ + "' (disk full?)");
}

std::uint64_t TrafficRecorder::index_of(std::unordered_map<std::string, std::uint64_t>& table, const std::string& name,
                                        std::uint8_t tag, std::string& out) {
  const auto it = table.find(name);
  if (it != table.end()) return it->second;
  const std::uint64_t index = table.size();
  table.emplace(name, index);
  out.push_back(static_cast<char>(tag));
  put_uvarint(out, index);
  put_string(out, name);
  return index;
}

void TrafficRecorder::record(const TrafficStep& step) {
  std::string names;
  std::string body;
  body.push_back(static_cast<char>(kTagStep));
  put_f64(body, step.t_s);
  for (const std::vector<std::string>* list : {&step.departed, &step.arrived}) {
    put_uvarint(body, list->size());
    for (const std::string& id : *list) put_uvarint(body, index_of(vehicles_, id, kTagVehicle, names));
  }
  put_uvarint(body, step.vehicles.size());
  for (const VehicleState& s : step.vehicles) {
    const std::uint64_t v = index_of(vehicles_, s.vehicle_id, kTagVehicle, names);
    const std::uint64_t e = index_of(edges_, s.edge_id, kTagEdge, names);
    put_uvarint(body, v);
    VehicleState copy = s;
    std::int64_t q[7];
    fields(copy, q);
    Last& last = last_.try_emplace(v, Last{{0, 0, 0, 0, 0, 0, 0}}).first->second;
    for (int i = 0; i < 7; ++i) {
      put_svarint(body, q[i] - last.q[i]);
      last.q[i] = q[i];
    }
    put_uvarint(body, e);
    put_svarint(body, s.lane_index);
  }
  write_bytes(block(names + body));
  // A follower (the study consuming the traffic as it is produced) reads the temp file.
  out_.flush();
  if (!out_) throw Error("cannot write '" + tmp_ + "' (disk full?)");
  ++steps_;
}

void TrafficRecorder::finish() {
  std::string end;
  end.push_back(static_cast<char>(kTagEnd));
  put_uvarint(end, steps_);
  write_bytes(block(end));
  out_.flush();
  out_.close();
  if (!out_) throw Error("cannot write '" + tmp_ + "'");
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    throw Error("cannot move '" + tmp_ + "' to '" + path_ + "': " + std::strerror(errno));
  }
  finished_ = true;
}

namespace detail {

// The decoding shared by TrafficReplay (a whole file, checked before the first step) and
// TrafficStream (bytes as they arrive, each block checked when it is complete).
struct RecordingDecoder {
  std::string path;
  std::string data;
  std::uint64_t base = 0;       // the file offset of data[0] (a stream drops what it decoded)
  std::uint64_t appended = 0;   // bytes appended (a stream)
  std::size_t pos = 0;          // the next byte to decode
  std::size_t block_start = 0;  // where the current block starts (its length field)
  std::size_t block_end = 0;    // the end of the current block's payload
  std::uint64_t block = 0;      // the current block: 0 the header, k >= 1 step k (or the end record)
  std::vector<std::string> vehicles;
  std::vector<std::string> edges;
  std::unordered_map<std::uint64_t, std::array<std::int64_t, 7>> last;
  bool started = false;  // the prefix and the header are decoded
  bool ended = false;
  double last_t = -std::numeric_limits<double>::infinity();
  double step_s = 0.1;
  std::unique_ptr<maps::NetProjection> projection;
  VehicleSelector keep;
  std::vector<std::int8_t> kept;  // per vehicle index: -1 not asked yet, 0 skipped, 1 delivered
  // A replay reads its file a chunk at a time (data holds the bytes from `base` on).
  std::ifstream file;
  bool file_read = false;  // every byte of the file is in data or behind it

  /// Appends the file's next chunk to data; false when the file has no more bytes.
  bool read_chunk() {
    if (file_read) return false;
    constexpr std::size_t kChunk = std::size_t{1} << 20;
    const std::size_t had = data.size();
    data.resize(had + kChunk);
    file.read(data.data() + had, static_cast<std::streamsize>(kChunk));
    const auto got = static_cast<std::size_t>(file.gcount());
    data.resize(had + got);
    if (got < kChunk) {
      if (file.bad()) throw DataError(path, "cannot read the traffic recording");
      file_read = true;
    }
    return got > 0;
  }
  /// Drops the bytes before data[at] once they are the larger part of more than a MiB;
  /// returns where data[at] is afterwards.
  std::size_t drop_before(std::size_t at) {
    if (at <= (std::size_t{1} << 20) || at <= data.size() / 2) return at;
    data.erase(0, at);
    base += at;
    return 0;
  }
  /// Reads until block k at data[at] is complete and checked (checked_block): returns where
  /// the next block starts; throws at the file's end as checked_block(whole) does.
  std::size_t complete_block(std::uint64_t k, std::size_t at) {
    for (;;) {
      const std::size_t next = checked_block(k, at, file_read);
      if (next != 0) return next;
      read_chunk();
    }
  }

  std::string byte_at(std::size_t at) const { return "byte " + std::to_string(base + at); }
  /// "header", "step k" or "end record": the name of block k (0 the header), whose payload
  /// has `n` bytes, starting at data[at].
  std::string block_name(std::uint64_t k, std::uint32_t n, std::size_t at) const {
    const std::string name = k == 0 ? "header" : n < kMinStepPayload ? "end record" : "step " + std::to_string(k);
    return name + " (" + byte_at(at) + ")";
  }
  [[noreturn]] void refuse(const std::string& where, const std::string& what) const {
    throw UnusableRecording(path + " " + where, what + ": the recording is damaged; record it again");
  }
  [[noreturn]] void truncated(const std::string& where, const std::string& what) const {
    throw UnusableRecording(path + " " + where, what + ": the recording is truncated; record it again");
  }
  [[noreturn]] void damaged(const std::string& what) const {
    refuse((block == 0 ? std::string("header") : "step " + std::to_string(block)) + " (" + byte_at(block_start) + ")",
           "damaged traffic recording at " + byte_at(pos) + ": " + what);
  }

  /// Checks the magic and the format version (data holds at least their bytes or the file ends).
  void check_prefix() const {
    if (data.size() < sizeof kMagic || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) {
      throw UnusableRecording(path, "not a sumonav traffic recording (bad magic)");
    }
    if (data.size() < kPrefixBytes) truncated(byte_at(sizeof kMagic), "the file ends inside the version");
    const std::uint32_t version = get_u32(data, sizeof kMagic);
    if (version == 1) {
      throw UnusableRecording(path, "traffic recording of format 1, which has no checksums; this build reads format " +
                                        std::to_string(kVersion) + " only: record it again");
    }
    if (version == 2) {
      throw UnusableRecording(path,
                              "traffic recording of format 2, whose states are one SUMO step late against "
                              "SUMO's own clock (FCD); this build reads format " +
                                  std::to_string(kVersion) + " only: record it again");
    }
    if (version != kVersion) {
      throw UnusableRecording(path, "traffic recording format " + std::to_string(version) +
                                        " is not supported (this build reads " + std::to_string(kVersion) +
                                        "): record it again with this build");
    }
  }

  static bool is_end_record(std::uint64_t k, std::uint32_t n) { return k > 0 && n < kMinStepPayload; }

  /// Checks block k at data[at]: its length within the data, its CRC-32C, and for the end
  /// record its step count. Returns where the next block starts; 0 when the block is not
  /// complete yet (`whole` false) or throws that the file is truncated (`whole` true).
  std::size_t checked_block(std::uint64_t k, std::size_t at, bool whole) const {
    if (data.size() - at < 4) {
      if (!whole) return 0;
      truncated(block_name(k, kMinStepPayload, at), "the file ends inside its length");
    }
    const std::uint32_t n = get_u32(data, at);
    const std::size_t follow = data.size() - at - 4;
    if (std::size_t{n} + 4 > follow) {
      if (!whole) return 0;
      truncated(block_name(k, n, at), "the file ends inside this block (its length announces " + std::to_string(n) +
                                          " bytes and a 4-byte checksum; " + std::to_string(follow) + " follow)");
    }
    if (crc32c(data.data() + at, 4 + std::size_t{n}) != get_u32(data, at + 4 + n)) {
      refuse(block_name(k, n, at), "checksum mismatch");
    }
    if (is_end_record(k, n)) {
      std::uint64_t count = 0;
      std::size_t p = at + 5;
      if (n == 0 || static_cast<std::uint8_t>(data[at + 4]) != kTagEnd || !get_uvarint(data, p, at + 4 + n, count) ||
          p != at + 4 + n || count != k - 1) {
        refuse(block_name(k, n, at), "the end record does not count the " + std::to_string(k - 1) + " steps before it");
      }
    }
    return at + kBlockFrameBytes + n;
  }

  /// Enters the block at `pos` (checked); returns its payload's length.
  std::uint32_t enter_block() {
    block_start = pos;
    const std::uint32_t n = get_u32(data, pos);
    pos += 4;
    block_end = pos + n;
    return n;
  }
  /// Leaves the current block, whose payload must have been decoded whole.
  void leave_block() {
    if (pos != block_end) damaged("the block holds " + std::to_string(block_end - pos) + " bytes after its records");
    pos = block_end + 4;
    ++block;
  }

  std::uint8_t byte() {
    if (pos >= block_end) damaged("a record runs past the end of its block");
    return static_cast<std::uint8_t>(data[pos++]);
  }
  std::uint64_t uvarint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const std::uint8_t b = byte();
      v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if ((b & 0x80) == 0) return v;
    }
    damaged("integer too long");
  }
  std::int64_t svarint() {
    const std::uint64_t u = uvarint();
    return static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1);
  }
  double f64() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(byte()) << (8 * i);
    return std::bit_cast<double>(bits);
  }
  std::string string() {
    const std::uint64_t n = uvarint();
    if (n > block_end - pos) damaged("string runs past the end of its block");
    std::string s = data.substr(pos, n);
    pos += n;
    return s;
  }
  const std::string& name(const std::vector<std::string>& table, std::uint64_t i) {
    if (i >= table.size()) damaged("reference to undefined name " + std::to_string(i));
    return table[i];
  }
  /// Whether vehicle `v` (a valid index) is delivered.
  bool wanted(std::uint64_t v) {
    if (!keep) return true;
    if (kept.size() <= v) kept.resize(vehicles.size(), -1);
    std::int8_t& k = kept[v];
    if (k < 0) k = keep(vehicles[v]) ? 1 : 0;
    return k == 1;
  }

  /// Decodes the header block at kPrefixBytes (checked).
  void decode_header() {
    pos = kPrefixBytes;
    enter_block();
    step_s = f64();
    if (!(std::isfinite(step_s) && step_s > 0.0)) damaged("step length is not a positive number");
    const std::string offset = string();
    const std::string proj = string();
    Geodetic origin;
    origin.lat_rad = f64();
    origin.lon_rad = f64();
    origin.h_m = f64();
    leave_block();
    projection = std::make_unique<maps::NetProjection>(maps::NetProjection::from_location(offset, proj, path, origin));
    started = true;
  }

  /// Decodes the block at `pos` (checked): false for the end record, else its step into `out`.
  bool decode_block(TrafficStep& out) {
    if (enter_block() < kMinStepPayload) {
      // The end record, checked with its step count by checked_block().
      ended = true;
      pos = block_end + 4;
      return false;
    }
    std::uint8_t tag = byte();
    while (tag == kTagVehicle || tag == kTagEdge) {
      std::vector<std::string>& table = tag == kTagVehicle ? vehicles : edges;
      const std::uint64_t index = uvarint();
      if (index != table.size()) damaged("name table out of order");
      table.push_back(string());
      tag = byte();
    }
    if (tag != kTagStep) damaged("unknown record type " + std::to_string(tag));
    out.t_s = f64();
    if (!std::isfinite(out.t_s) || out.t_s <= last_t) damaged("step times must be finite and increase");
    last_t = out.t_s;
    for (std::vector<std::string>* list : {&out.departed, &out.arrived}) {
      const std::uint64_t n = uvarint();
      if (n > block_end - pos) damaged("count " + std::to_string(n) + " exceeds the block");
      for (std::uint64_t i = 0; i < n; ++i) {
        const std::uint64_t v = uvarint();
        list->push_back(name(vehicles, v));
        // Decided in departure order, as a live SUMO selector is asked.
        if (list == &out.departed) wanted(v);
      }
    }
    const std::uint64_t n = uvarint();
    // A state takes at least 10 bytes.
    if (n > (block_end - pos) / 10) damaged("state count " + std::to_string(n) + " exceeds the block");
    out.vehicles.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::uint64_t v = uvarint();
      name(vehicles, v);
      auto& previous = last.try_emplace(v, std::array<std::int64_t, 7>{}).first->second;
      std::int64_t q[7];
      for (int k = 0; k < 7; ++k) {
        // Wrapping (unsigned) addition: garbage deltas must not be undefined behaviour.
        auto& value = previous[static_cast<std::size_t>(k)];
        value = static_cast<std::int64_t>(static_cast<std::uint64_t>(value) + static_cast<std::uint64_t>(svarint()));
        q[k] = value;
      }
      const std::uint64_t e = uvarint();
      const std::string& edge = name(edges, e);
      const int lane = static_cast<int>(svarint());
      if (!wanted(v)) continue;
      VehicleState s;
      s.t_s = out.t_s;
      s.vehicle_id = vehicles[v];
      assign(s, q);
      s.edge_id = edge;
      s.lane_index = lane;
      s.position = projection->to_geodetic(s.x_m, s.y_m, s.z_m);
      out.vehicles.push_back(std::move(s));
    }
    leave_block();
    return true;
  }
};

}  // namespace detail

namespace {

void clear(TrafficStep& out) {
  out.vehicles.clear();
  out.departed.clear();
  out.arrived.clear();
}

}  // namespace

namespace {

// Reads the replay's file again from its first byte (the same open file both passes).
void rewind(detail::RecordingDecoder& m) {
  m.file.clear();
  m.file.seekg(0);
  if (!m.file) throw DataError(m.path, "cannot read the traffic recording");
  m.data.clear();
  m.base = 0;
  m.file_read = false;
  while (m.data.size() < kPrefixBytes && m.read_chunk()) {
  }
}

// verify_blocks over a file read a chunk at a time: the same checks and messages, with only
// a chunk or two in memory.
void verify_file(detail::RecordingDecoder& m) {
  std::size_t at = kPrefixBytes;
  for (std::uint64_t k = 0;; ++k) {
    while (at == m.data.size() && m.read_chunk()) {
    }
    if (at == m.data.size()) {
      const std::string after = k == 0 ? "the format" : k == 1 ? "the header" : "step " + std::to_string(k - 1);
      m.truncated(m.byte_at(at) + " (after " + after + ")", "the file ends without its end record");
    }
    const std::size_t next = m.complete_block(k, at);
    if (detail::RecordingDecoder::is_end_record(k, get_u32(m.data, at))) {
      // Whatever follows is counted, not kept.
      std::uint64_t after = m.data.size() - next;
      m.data.resize(next);
      while (m.read_chunk()) {
        after += m.data.size() - next;
        m.data.resize(next);
      }
      if (after != 0) m.refuse(m.byte_at(next), std::to_string(after) + " bytes after the end record");
      return;
    }
    at = m.drop_before(next);
  }
}

}  // namespace

TrafficReplay::TrafficReplay(const std::string& path) : impl_(std::make_unique<detail::RecordingDecoder>()) {
  detail::RecordingDecoder& m = *impl_;
  m.path = path;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw DataError(path, "is a folder, not a file");
  m.file.open(path, std::ios::binary);
  if (!m.file) throw DataError(path, "cannot open file (does it exist and is it readable?)");
  rewind(m);
  m.check_prefix();
  // Every block is checked before anything is decoded, then the file is read again.
  verify_file(m);
  rewind(m);
  m.complete_block(0, kPrefixBytes);
  m.decode_header();
}

TrafficReplay::~TrafficReplay() = default;

double TrafficReplay::step_length_s() const { return impl_->step_s; }

const maps::NetProjection& TrafficReplay::projection() const { return *impl_->projection; }

void TrafficReplay::select(VehicleSelector keep) { impl_->keep = std::move(keep); }

bool TrafficReplay::step(TrafficStep& out) {
  detail::RecordingDecoder& m = *impl_;
  clear(out);
  if (m.ended) return false;
  m.pos = m.drop_before(m.pos);
  m.complete_block(m.block, m.pos);
  return m.decode_block(out);
}

TrafficStream::TrafficStream(std::string name) : impl_(std::make_unique<detail::RecordingDecoder>()) {
  impl_->path = std::move(name);
}

TrafficStream::~TrafficStream() = default;

void TrafficStream::append(std::string_view bytes) {
  impl_->data.append(bytes);
  impl_->appended += bytes.size();
}

void TrafficStream::select(VehicleSelector keep) { impl_->keep = std::move(keep); }

std::uint64_t TrafficStream::bytes() const noexcept { return impl_->appended; }

bool TrafficStream::next(TrafficStep& out) {
  detail::RecordingDecoder& m = *impl_;
  clear(out);
  if (!m.started) {
    if (m.data.size() < kPrefixBytes) return false;
    m.check_prefix();
    if (m.checked_block(0, kPrefixBytes, false) == 0) return false;
    m.decode_header();
  }
  if (m.ended || m.checked_block(m.block, m.pos, false) == 0) return false;
  const bool step = m.decode_block(out);
  m.pos = m.drop_before(m.pos);
  return step;
}

void TrafficStream::finish() const {
  const detail::RecordingDecoder& m = *impl_;
  if (!m.started && m.data.size() < kPrefixBytes) m.check_prefix();
  if (!m.ended) {
    m.truncated("byte " + std::to_string(m.appended) + " (after " +
                    (!m.started     ? std::string("the format")
                     : m.block <= 1 ? std::string("the header")
                                    : "step " + std::to_string(m.block - 1)) +
                    ")",
                "the file ends without its end record");
  }
  if (m.pos != m.data.size()) {
    m.refuse(m.byte_at(m.pos), std::to_string(m.data.size() - m.pos) + " bytes after the end record");
  }
}

}  // namespace sumonav::sim
