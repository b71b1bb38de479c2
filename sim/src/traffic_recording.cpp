#include "sumonav/sim/traffic_recording.hpp"

#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav::sim {
namespace {

constexpr char kMagic[8] = {'S', 'N', 'T', 'R', 'A', 'F', '0', '1'};
constexpr std::uint32_t kVersion = 1;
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

void quantize(VehicleState& state, const maps::NetProjection& projection) {
  std::int64_t q[7];
  fields(state, q);
  assign(state, q);
  state.position = projection.to_geodetic(state.x_m, state.y_m, state.z_m);
}

TrafficRecorder::TrafficRecorder(const std::string& path, double step_s, const maps::NetProjection& projection)
    : path_(path), tmp_(path + ".tmp." + std::to_string(::getpid())) {
  check_writable_target(path, "--out");
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw Error("cannot create '" + tmp_ + "'");
  std::string header(kMagic, sizeof kMagic);
  for (int i = 0; i < 4; ++i) header.push_back(static_cast<char>((kVersion >> (8 * i)) & 0xff));
  put_f64(header, step_s);
  put_string(header, format_number(projection.net_offset().x()) + "," + format_number(projection.net_offset().y()));
  put_string(header, projection.proj_parameter());
  const Geodetic& o = projection.plane_origin();
  put_f64(header, o.lat_rad);
  put_f64(header, o.lon_rad);
  put_f64(header, o.h_m);
  write_bytes(header);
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
  write_bytes(names);
  write_bytes(body);
  ++steps_;
}

void TrafficRecorder::finish() {
  std::string end;
  end.push_back(static_cast<char>(kTagEnd));
  put_uvarint(end, steps_);
  write_bytes(end);
  out_.flush();
  out_.close();
  if (!out_) throw Error("cannot write '" + tmp_ + "'");
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    throw Error("cannot move '" + tmp_ + "' to '" + path_ + "': " + std::strerror(errno));
  }
  finished_ = true;
}

struct TrafficReplay::Impl {
  std::string path;
  std::string data;
  std::size_t pos = 0;
  std::vector<std::string> vehicles;
  std::vector<std::string> edges;
  std::unordered_map<std::uint64_t, std::array<std::int64_t, 7>> last;
  bool ended = false;
  std::uint64_t steps = 0;
  double last_t = -std::numeric_limits<double>::infinity();

  [[noreturn]] void damaged(const std::string& what) const {
    throw DataError(path, "damaged traffic recording at byte " + std::to_string(pos) + ": " + what);
  }
  std::uint8_t byte() {
    if (pos >= data.size()) damaged("unexpected end of file (truncated recording?)");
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
    if (n > data.size() - pos) damaged("string runs past the end");
    std::string s = data.substr(pos, n);
    pos += n;
    return s;
  }
  const std::string& name(const std::vector<std::string>& table, std::uint64_t i) {
    if (i >= table.size()) damaged("reference to undefined name " + std::to_string(i));
    return table[i];
  }
};

TrafficReplay::TrafficReplay(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.data = read_file(path);
  if (m.data.size() < sizeof kMagic || std::memcmp(m.data.data(), kMagic, sizeof kMagic) != 0) {
    throw DataError(path, "not a sumonav traffic recording (bad magic)");
  }
  m.pos = sizeof kMagic;
  std::uint32_t version = 0;
  for (int i = 0; i < 4; ++i) version |= static_cast<std::uint32_t>(m.byte()) << (8 * i);
  if (version != kVersion) {
    throw DataError(path, "traffic recording version " + std::to_string(version) +
                              " is not supported (this build reads " + std::to_string(kVersion) + ")");
  }
  step_s_ = m.f64();
  if (!(std::isfinite(step_s_) && step_s_ > 0.0)) m.damaged("step length is not a positive number");
  const std::string offset = m.string();
  const std::string proj = m.string();
  Geodetic origin;
  origin.lat_rad = m.f64();
  origin.lon_rad = m.f64();
  origin.h_m = m.f64();
  projection_ = std::make_unique<maps::NetProjection>(maps::NetProjection::from_location(offset, proj, path, origin));
}

TrafficReplay::~TrafficReplay() = default;

bool TrafficReplay::step(TrafficStep& out) {
  Impl& m = *impl_;
  out.vehicles.clear();
  out.departed.clear();
  out.arrived.clear();
  while (!m.ended) {
    const std::uint8_t tag = m.byte();
    if (tag == kTagVehicle || tag == kTagEdge) {
      std::vector<std::string>& table = tag == kTagVehicle ? m.vehicles : m.edges;
      const std::uint64_t index = m.uvarint();
      if (index != table.size()) m.damaged("name table out of order");
      table.push_back(m.string());
      continue;
    }
    if (tag == kTagEnd) {
      if (m.uvarint() != m.steps) m.damaged("step count does not match");
      m.ended = true;
      return false;
    }
    if (tag != kTagStep) m.damaged("unknown record type " + std::to_string(tag));
    out.t_s = m.f64();
    if (!std::isfinite(out.t_s) || out.t_s <= m.last_t) m.damaged("step times must be finite and increase");
    m.last_t = out.t_s;
    for (std::vector<std::string>* list : {&out.departed, &out.arrived}) {
      const std::uint64_t n = m.uvarint();
      if (n > m.data.size() - m.pos) m.damaged("count " + std::to_string(n) + " exceeds the file");
      for (std::uint64_t i = 0; i < n; ++i) list->push_back(m.name(m.vehicles, m.uvarint()));
    }
    const std::uint64_t n = m.uvarint();
    // A state takes at least 10 bytes.
    if (n > (m.data.size() - m.pos) / 10) m.damaged("state count " + std::to_string(n) + " exceeds the file");
    out.vehicles.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::uint64_t v = m.uvarint();
      VehicleState s;
      s.t_s = out.t_s;
      s.vehicle_id = m.name(m.vehicles, v);
      auto& last = m.last.try_emplace(v, std::array<std::int64_t, 7>{}).first->second;
      std::int64_t q[7];
      for (int k = 0; k < 7; ++k) {
        // Wrapping (unsigned) addition: garbage deltas must not be undefined behaviour.
        auto& value = last[static_cast<std::size_t>(k)];
        value = static_cast<std::int64_t>(static_cast<std::uint64_t>(value) + static_cast<std::uint64_t>(m.svarint()));
        q[k] = value;
      }
      assign(s, q);
      s.edge_id = m.name(m.edges, m.uvarint());
      s.lane_index = static_cast<int>(m.svarint());
      s.position = projection_->to_geodetic(s.x_m, s.y_m, s.z_m);
      out.vehicles.push_back(std::move(s));
    }
    ++m.steps;
    return true;
  }
  return false;
}

}  // namespace sumonav::sim
