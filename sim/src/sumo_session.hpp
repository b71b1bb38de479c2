#pragma once
// One SUMO session, shared by the embedded adapter (libsumo) and the TraCI adapter
// (libtraci): both libraries offer the same static Simulation and Vehicle members, so the
// session is a class template over them. Included only by sumo_simulation.cpp and
// sumo_traci_simulation.cpp, the adapter's translation units.

#include <libsumo/TraCIConstants.h>
#include <libsumo/TraCIDefs.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/pending_outputs.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sim/route_validation.hpp"
#include "sumonav/sim/sumo_simulation.hpp"
#include "sumonav/sim/traffic_recording.hpp"

namespace sumonav::sim::detail {

inline std::string read_log(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

inline std::string format_seconds(double s) {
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

template <class Simulation, class Vehicle>
class SumoSession {
 public:
  /// Checks the config, reads the network's projection and validates the demand files, all
  /// before SUMO sees them. The SUMO logs are sumonav-<log_tag>-<pid><log_suffix>.log; a
  /// suffix ("-<n>") keeps the logs of sessions alive at once in one process apart. Throws
  /// ConfigError / DataError.
  void prepare(const SumoConfig& c, const std::string& log_tag, const std::string& log_suffix = "") {
    if (c.sumocfg.empty() && c.net_file.empty()) {
      throw ConfigError("traffic", "no SUMO input: give a .sumocfg or a network file");
    }
    if (!(c.step_s > 0.0 && c.step_s <= 1.0)) {
      throw ConfigError("traffic.step_s", "step length must be in (0, 1] s, got " + format_seconds(c.step_s));
    }
    config = c;
    last_t = c.begin_s;
    selected.insert(c.only_vehicles.begin(), c.only_vehicles.end());
    remove_abandoned_logs(log_tag);
    error_log = (std::filesystem::temp_directory_path() /
                 ("sumonav-" + log_tag + "-" + std::to_string(::getpid()) + log_suffix + ".log"))
                    .string();
    remove_logs();
    pending_outputs::add(error_log);
    pending_outputs::add(error_log + ".messages");
    logs_registered = true;
    const std::string net = resolved_net_file(c);
    projection = maps::NetProjection::from_net_file(net, c.origin);
    std::vector<std::string> routes = c.route_files;
    std::vector<std::string> additional = c.additional_files;
    if (!c.sumocfg.empty()) {
      for (const std::string& r : route_files_of_sumocfg(c.sumocfg)) routes.push_back(r);
      for (const std::string& a : additional_files_of_sumocfg(c.sumocfg)) additional.push_back(a);
    }
    for (const std::string& r : routes) validate_sumo_input(r, SumoInput::routes);
    for (const std::string& a : additional) validate_sumo_input(a, SumoInput::additional);
  }

  void remove_logs() {
    std::error_code ec;
    std::filesystem::remove(error_log, ec);
    std::filesystem::remove(error_log + ".messages", ec);
    if (logs_registered) {
      pending_outputs::remove(error_log);
      pending_outputs::remove(error_log + ".messages");
      logs_registered = false;
    }
  }

  // The logs of sessions whose process died without removing them (an abort, SIGKILL).
  static void remove_abandoned_logs(const std::string& log_tag) {
    const std::string prefix = "sumonav-" + log_tag + "-";
    std::error_code ec;
    for (std::filesystem::directory_iterator it(std::filesystem::temp_directory_path(ec), ec), end; !ec && it != end;
         it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.compare(0, prefix.size(), prefix) != 0) continue;
      const std::size_t dot = name.find(".log", prefix.size());
      if (dot == std::string::npos) continue;
      const std::string tail = name.substr(dot);
      std::string pid_text = name.substr(prefix.size(), dot - prefix.size());
      const std::size_t dash = pid_text.find('-');  // a session suffix "-<n>" (see prepare)
      if (dash != std::string::npos) {
        const std::string session = pid_text.substr(dash + 1);
        if (session.empty() || session.find_first_not_of("0123456789") != std::string::npos) continue;
        pid_text.resize(dash);
      }
      if ((tail != ".log" && tail != ".log.messages") || pid_text.empty() || pid_text.size() > 9 ||
          pid_text.find_first_not_of("0123456789") != std::string::npos) {
        continue;
      }
      const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
      if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) {
        std::error_code ignored;
        std::filesystem::remove(it->path(), ignored);
      }
    }
  }

  /// SUMO's own words about what went wrong, or `fallback`.
  std::string sumo_message(const std::string& fallback) const {
    const std::string log = read_log(error_log);
    return log.empty() ? fallback : log;
  }

  bool step(TrafficStep& out) {
    out.vehicles.clear();
    out.departed.clear();
    out.arrived.clear();
    if (finished) return false;
    out.t_s = last_t;  // for the message should SUMO fail in this step
    try {
      // SUMO's clock: the step that starts at time t moves the vehicles to their states of time
      // t, which FCD output and sumo-gui label t; after it, getTime() already says t + step.
      const double t_state = Simulation::getTime();
      Simulation::step();
      out.t_s = t_state;
      out.departed = Simulation::getDepartedIDList();
      out.arrived = Simulation::getArrivedIDList();
      if (config.extraction == StateExtraction::subscriptions) subscribe(out.departed);
      if (selecting()) update_tracked(out.departed, out.arrived);
      read_states(out.t_s, out);
      last_t = Simulation::getTime();
      const bool past_end = config.end_s >= 0.0 && last_t >= config.end_s - 1e-9;
      if (past_end || Simulation::getMinExpectedNumber() <= 0) finished = true;
    } catch (const Error&) {
      throw;
    } catch (const libsumo::TraCIException& e) {
      // SUMO's own refusal of its input (a route it cannot use, an unknown vType): it would
      // fail the same way again, so it is bad input.
      throw DataError("SUMO", "failed at t = " + format_seconds(out.t_s) + " s: " + sumo_message(e.what()));
    } catch (const std::exception& e) {  // a lost TraCI connection (FatalTraCIError), memory
      throw Error("SUMO failed at t = " + format_seconds(out.t_s) + " s: " + sumo_message(e.what()));
    }
    return true;
  }

  int bare_step() {
    try {
      Simulation::step();
      last_t = Simulation::getTime();
      // Keep the bookkeeping of departures (selection, subscriptions; about 1 us), so that
      // stepping may alternate between step() and bare_step().
      const bool subscribing = config.extraction == StateExtraction::subscriptions;
      if (selecting() || subscribing) {
        const std::vector<std::string> departed = Simulation::getDepartedIDList();
        if (subscribing) subscribe(departed);
        if (selecting()) update_tracked(departed, Simulation::getArrivedIDList());
      }
      return Vehicle::getIDCount();
    } catch (const libsumo::TraCIException& e) {
      throw DataError("SUMO", "failed at t = " + format_seconds(last_t) + " s: " + sumo_message(e.what()));
    } catch (const std::exception& e) {
      throw Error("SUMO failed at t = " + format_seconds(last_t) + " s: " + sumo_message(e.what()));
    }
  }

  Geodetic sumo_geo(double x_m, double y_m) const {
    const libsumo::TraCIPosition p = Simulation::convertGeo(x_m, y_m, false);
    return {units::deg_to_rad(p.y), units::deg_to_rad(p.x), 0.0};
  }

  /// Takes SUMO's own step length (Simulation::getDeltaT() once loaded), which must be the
  /// configuration's: SUMO keeps its clock in milliseconds and rounds 0.1234 s to 0.123 s,
  /// while 0.1 s is 100 ms / 1000 exactly, so the same step agrees to the bit. Throws
  /// DataError naming `where` and both values.
  void adopt_server_step(const std::string& where) {
    const double server_step_s = Simulation::getDeltaT();
    if (std::abs(server_step_s - config.step_s) > 1e-9) {
      throw DataError(where, "SUMO steps at " + format_number(server_step_s) + " s, the sumonav configuration at " +
                                 format_number(config.step_s) +
                                 " s (the scenario's traffic.step_s, else the .sumocfg's step-length, else 0.1 s): "
                                 "make them agree");
    }
    step_s = server_step_s;
  }

  SumoConfig config;
  double step_s = 0.0;  // SUMO's own step length once loaded [s]
  std::string error_log;
  bool logs_registered = false;
  maps::NetProjection projection = maps::NetProjection::from_location("0,0", "!", "", Geodetic{});
  std::function<bool(const std::string&)> selector;
  bool geodetic = true;  // false: states are only recorded, their position is left NaN

 private:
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

  void read_states(double t, TrafficStep& out) {
    const std::vector<std::string> ids = selecting() ? tracked : Vehicle::getIDList();
    out.vehicles.reserve(ids.size());
    for (const std::string& id : ids) {
      VehicleState s;
      s.t_s = t;
      s.vehicle_id = id;
      if (config.extraction == StateExtraction::getters) {
        const libsumo::TraCIPosition p = Vehicle::getPosition3D(id);
        s.x_m = p.x;
        s.y_m = p.y;
        s.z_m = p.z;
        s.speed_mps = Vehicle::getSpeed(id);
        s.accel_mps2 = Vehicle::getAcceleration(id);
        s.heading_rad = units::deg_to_rad(Vehicle::getAngle(id));
        s.slope_rad = units::deg_to_rad(Vehicle::getSlope(id));
        s.edge_id = Vehicle::getRoadID(id);
        if (s.edge_id.empty()) continue;  // teleporting: not on the road this step
        s.lane_index = Vehicle::getLaneIndex(id);
      } else {
        const libsumo::TraCIResults r = Vehicle::getSubscriptionResults(id);
        const auto& pos = result_as<libsumo::TraCIPosition>(r, libsumo::VAR_POSITION3D, id);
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
      if (geodetic) {
        quantize(s, projection);
      } else {
        quantize_planar(s);
      }
      out.vehicles.push_back(std::move(s));
    }
  }

  void subscribe(const std::vector<std::string>& departed) {
    for (const std::string& id : departed) {
      if (selecting() && !wanted(id)) continue;
      Vehicle::subscribe(id, {libsumo::VAR_POSITION3D, libsumo::VAR_SPEED, libsumo::VAR_ACCELERATION,
                              libsumo::VAR_ANGLE, libsumo::VAR_SLOPE, libsumo::VAR_ROAD_ID, libsumo::VAR_LANE_INDEX});
    }
  }

  std::unordered_set<std::string> selected;
  std::vector<std::string> tracked;  // with a selection: the selected vehicles, in departure order
  bool finished = false;
  double last_t = 0.0;  // SUMO's time after the last step [s]: the next step's state time
};

}  // namespace sumonav::sim::detail
