// The libsumo adapter: the only translation unit of sumonav that includes libsumo.

#include "sumonav/sim/sumo_simulation.hpp"

#include <libsumo/libsumo.h>
#include <unistd.h>

#include <atomic>
#include <functional>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sim/route_validation.hpp"
#include "sumonav/sim/traffic_recording.hpp"

namespace sumonav::sim {
namespace {

std::atomic<bool> g_simulation_alive{false};

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

std::string read_log(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

std::string format_seconds(double s) {
  std::ostringstream ss;
  ss.precision(17);
  ss << s;
  return ss.str();
}

template <typename T>
const T& result_as(const libsumo::TraCIResults& results, int var, const std::string& id) {
  const auto it = results.find(var);
  const T* value = it == results.end() ? nullptr : dynamic_cast<const T*>(it->second.get());
  if (value == nullptr) {
    throw Error("SUMO subscription of vehicle '" + id + "' lacks variable " + std::to_string(var));
  }
  return *value;
}

}  // namespace

std::vector<std::string> sumo_arguments(const SumoConfig& c, const std::string& error_log) {
  std::vector<std::string> a;
  if (!c.sumocfg.empty()) {
    a.insert(a.end(), {"-c", c.sumocfg});
  }
  if (!c.net_file.empty()) a.insert(a.end(), {"--net-file", c.net_file});
  if (!c.route_files.empty()) a.insert(a.end(), {"--route-files", join(c.route_files)});
  if (!c.additional_files.empty()) a.insert(a.end(), {"--additional-files", join(c.additional_files)});
  a.insert(a.end(), {"--step-length", format_seconds(c.step_s), "--begin", format_seconds(c.begin_s),
                     "--lanechange.duration", format_seconds(c.lanechange_duration_s), "--seed",
                     std::to_string(c.seed), "--no-step-log", "true", "--duration-log.disable",
                     "true"});
  if (c.end_s >= 0.0) a.insert(a.end(), {"--end", format_seconds(c.end_s)});
  if (!error_log.empty()) {
    // SUMO's informational messages go to a file beside the error log: only apps/ prints.
    a.insert(a.end(), {"--error-log", error_log, "--message-log", error_log + ".messages"});
  }
  a.insert(a.end(), c.extra_args.begin(), c.extra_args.end());
  return a;
}

struct SumoSimulation::Impl {
  SumoConfig config;
  std::string error_log;
  NetProjection projection = NetProjection::from_location("0,0", "!", "", Geodetic{});
  std::unordered_set<std::string> selected;
  std::function<bool(const std::string&)> selector;
  // With a selection, only the selected vehicles in the network, in departure order.
  std::vector<std::string> tracked;
  bool finished = false;

  bool selecting() const { return !selected.empty() || static_cast<bool>(selector); }
  bool wanted(const std::string& id) const {
    if (!selected.empty() && selected.count(id) > 0) return true;
    return selector && selector(id);
  }
  void update_tracked(const std::vector<std::string>& departed, const std::vector<std::string>& arrived) {
    for (const std::string& id : departed) {
      if (wanted(id)) tracked.push_back(id);
    }
    if (!arrived.empty()) {
      const std::unordered_set<std::string> gone(arrived.begin(), arrived.end());
      std::erase_if(tracked, [&](const std::string& id) { return gone.count(id) > 0; });
    }
  }

  std::string sumo_message(const std::string& fallback) const {
    const std::string log = read_log(error_log);
    return log.empty() ? fallback : log;
  }

  void read_states(double t, TrafficStep& out) {
    const std::vector<std::string> ids = selecting() ? tracked : libsumo::Vehicle::getIDList();
    out.vehicles.reserve(ids.size());
    for (const std::string& id : ids) {
      VehicleState s;
      s.t_s = t;
      s.vehicle_id = id;
      if (config.extraction == StateExtraction::getters) {
        const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition3D(id);
        s.x_m = p.x;
        s.y_m = p.y;
        s.z_m = p.z;
        s.speed_mps = libsumo::Vehicle::getSpeed(id);
        s.accel_mps2 = libsumo::Vehicle::getAcceleration(id);
        s.heading_rad = units::deg_to_rad(libsumo::Vehicle::getAngle(id));
        s.slope_rad = units::deg_to_rad(libsumo::Vehicle::getSlope(id));
        s.edge_id = libsumo::Vehicle::getRoadID(id);
        if (s.edge_id.empty()) continue;  // teleporting: not on the road this step
        s.lane_index = libsumo::Vehicle::getLaneIndex(id);
      } else {
        const libsumo::TraCIResults r = libsumo::Vehicle::getSubscriptionResults(id);
        const libsumo::TraCIPosition& pos = result_as<libsumo::TraCIPosition>(r, libsumo::VAR_POSITION3D, id);
        s.x_m = pos.x;
        s.y_m = pos.y;
        s.z_m = pos.z;
        s.speed_mps = result_as<libsumo::TraCIDouble>(r, libsumo::VAR_SPEED, id).value;
        s.accel_mps2 = result_as<libsumo::TraCIDouble>(r, libsumo::VAR_ACCELERATION, id).value;
        s.heading_rad = units::deg_to_rad(result_as<libsumo::TraCIDouble>(r, libsumo::VAR_ANGLE, id).value);
        s.slope_rad = units::deg_to_rad(result_as<libsumo::TraCIDouble>(r, libsumo::VAR_SLOPE, id).value);
        s.edge_id = result_as<libsumo::TraCIString>(r, libsumo::VAR_ROAD_ID, id).value;
        if (s.edge_id.empty()) continue;
        s.lane_index = result_as<libsumo::TraCIInt>(r, libsumo::VAR_LANE_INDEX, id).value;
      }
      // Deliver states at the recording resolution, so that a replay equals the live run.
      quantize(s, projection);
      out.vehicles.push_back(std::move(s));
    }
  }

  void subscribe(const std::vector<std::string>& departed) {
    for (const std::string& id : departed) {
      if (selecting() && !wanted(id)) continue;
      libsumo::Vehicle::subscribe(id, {libsumo::VAR_POSITION3D, libsumo::VAR_SPEED,
                                       libsumo::VAR_ACCELERATION, libsumo::VAR_ANGLE,
                                       libsumo::VAR_SLOPE, libsumo::VAR_ROAD_ID,
                                       libsumo::VAR_LANE_INDEX});
    }
  }
};

SumoSimulation::SumoSimulation(const SumoConfig& config) : impl_(std::make_unique<Impl>()) {
  if (config.sumocfg.empty() && config.net_file.empty()) {
    throw ConfigError("traffic", "no SUMO input: give a .sumocfg or a network file");
  }
  if (!(config.step_s > 0.0 && config.step_s <= 1.0)) {
    throw ConfigError("traffic.step_s", "step length must be in (0, 1] s, got " + format_seconds(config.step_s));
  }
  if (g_simulation_alive.exchange(true)) {
    throw ConfigError("traffic", "a SUMO simulation is already running in this process; libsumo "
                                 "allows one at a time (replay a recording, or use another process)");
  }
  impl_->config = config;
  impl_->selected.insert(config.only_vehicles.begin(), config.only_vehicles.end());
  impl_->error_log = (std::filesystem::temp_directory_path() /
                      ("sumonav-sumo-" + std::to_string(::getpid()) + ".log")).string();
  std::filesystem::remove(impl_->error_log);
  try {
    const std::string net =
        config.net_file.empty() ? net_file_of_sumocfg(config.sumocfg) : config.net_file;
    impl_->projection = NetProjection::from_net_file(net, config.origin);
    std::vector<std::string> routes = config.route_files;
    if (!config.sumocfg.empty()) {
      for (const std::string& r : route_files_of_sumocfg(config.sumocfg)) routes.push_back(r);
    }
    for (const std::string& r : routes) validate_route_file(r);
    libsumo::Simulation::load(sumo_arguments(config, impl_->error_log));
  } catch (const libsumo::TraCIException& e) {
    const std::string msg = impl_->sumo_message(e.what());
    std::filesystem::remove(impl_->error_log);
    std::filesystem::remove(impl_->error_log + ".messages");
    g_simulation_alive = false;
    throw DataError("SUMO", msg);
  } catch (...) {
    std::filesystem::remove(impl_->error_log);
    std::filesystem::remove(impl_->error_log + ".messages");
    g_simulation_alive = false;
    throw;
  }
}

SumoSimulation::~SumoSimulation() {
  try {
    if (libsumo::Simulation::isLoaded()) libsumo::Simulation::close();
  } catch (const std::exception&) {
    // Closing a simulation that failed mid-run can throw again; nothing is left to save.
  }
  std::error_code ec;
  std::filesystem::remove(impl_->error_log, ec);
  std::filesystem::remove(impl_->error_log + ".messages", ec);
  g_simulation_alive = false;
}

bool SumoSimulation::step(TrafficStep& out) {
  out.vehicles.clear();
  out.departed.clear();
  out.arrived.clear();
  if (impl_->finished) return false;
  try {
    libsumo::Simulation::step();
    out.t_s = libsumo::Simulation::getTime();
    out.departed = libsumo::Simulation::getDepartedIDList();
    out.arrived = libsumo::Simulation::getArrivedIDList();
    if (impl_->config.extraction == StateExtraction::subscriptions) impl_->subscribe(out.departed);
    if (impl_->selecting()) impl_->update_tracked(out.departed, out.arrived);
    impl_->read_states(out.t_s, out);
    const bool past_end = impl_->config.end_s >= 0.0 && out.t_s >= impl_->config.end_s - 1e-9;
    if (past_end || libsumo::Simulation::getMinExpectedNumber() <= 0) impl_->finished = true;
  } catch (const libsumo::TraCIException& e) {
    throw Error("SUMO failed at t = " + format_seconds(out.t_s) + " s: " + impl_->sumo_message(e.what()));
  }
  return true;
}

int SumoSimulation::bare_step() {
  libsumo::Simulation::step();
  // Keep the bookkeeping of departures (selection, subscriptions; about 1 us), so that
  // stepping may alternate between step() and bare_step().
  const bool subscribing = impl_->config.extraction == StateExtraction::subscriptions;
  if (impl_->selecting() || subscribing) {
    const std::vector<std::string> departed = libsumo::Simulation::getDepartedIDList();
    if (subscribing) impl_->subscribe(departed);
    if (impl_->selecting()) impl_->update_tracked(departed, libsumo::Simulation::getArrivedIDList());
  }
  return libsumo::Vehicle::getIDCount();
}

void SumoSimulation::select(std::function<bool(const std::string&)> selector) {
  impl_->selector = std::move(selector);
}

int SumoSimulation::vehicles_in_network() const { return libsumo::Vehicle::getIDCount(); }

double SumoSimulation::time_s() const { return libsumo::Simulation::getTime(); }

Geodetic SumoSimulation::sumo_geo(double x_m, double y_m) const {
  const libsumo::TraCIPosition p = libsumo::Simulation::convertGeo(x_m, y_m, false);
  return {units::deg_to_rad(p.y), units::deg_to_rad(p.x), 0.0};
}
double SumoSimulation::step_length_s() const { return impl_->config.step_s; }
const NetProjection& SumoSimulation::projection() const { return impl_->projection; }

}  // namespace sumonav::sim
