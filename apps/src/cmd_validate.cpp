// sumonav validate: load a scenario (every check of the one loader) and every file a run would
// read (network, demand, additional, buildings, navigation data), and print what they resolve
// to, without running anything. A bad scenario exits 2 with file:line:column, a bad file with
// its file and line; nothing is called valid before every file has been read.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "building_report_text.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/gps_time.hpp"
#include "sumonav/scenarios/day_constellation.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/scenarios/scenario_files.hpp"
#include "sumonav/sim/filter_tuning.hpp"
#include "sumonav/study/ablation_study.hpp"

namespace sumonav::cli {
namespace {

std::string joined(const std::vector<std::string>& items, const std::string& sep = ", ") {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

std::string counts(const std::vector<int>& visible) {
  std::vector<std::string> parts;
  for (int v : visible) parts.push_back(std::to_string(v));
  return visible.size() == 1 ? parts.front() : "[" + joined(parts) + "]";
}

const char* yes_no(bool b) { return b ? "yes" : "no"; }

std::string selection_name(sensors::OutageSelection s) {
  return s == sensors::OutageSelection::random ? "random" : "highest";
}

// The TC filter's inter-system bias states, for a multi-system receiver and the tc3d scheme:
// the prior derived from the receiver's bias spread, or the scenario's own.
void print_isb_tuning(const scenarios::Scenario& s, std::ostream& out) {
  const bool tc3d = std::find(s.nav.schemes.begin(), s.nav.schemes.end(), nav::Scheme::tc3d) != s.nav.schemes.end();
  if (!tc3d || s.gnss.receiver.systems.size() < 2) return;
  const nav::Tc3dConfig& c = s.nav.filters.tc3d.filter;
  const bool derived = c.init_isb_sigma_m == sim::isb_sigma_m(s.gnss.receiver);
  // To a nanometre and a femtosecond: the unit conversions leave digits past the 16th.
  const auto rounded = [](double v, double per_unit) { return format_number(std::round(v * per_unit) / per_unit); };
  out << "  tc3d isb:  " << s.gnss.receiver.systems.size() - 1 << " inter-system bias states, initial sigma "
      << rounded(c.init_isb_sigma_m, 1e9) << " m "
      << (derived ? "(c x the receiver's inter_system_bias_sigma_ns " +
                        rounded(s.gnss.receiver.inter_system_bias_sigma_s * 1e9, 1e6) + ")"
                  : std::string("(nav.tc3d.initial.isb_sigma_m)"))
      << ", random walk " << format_number(c.isb_psd_m2ps) << " m^2/s\n";
}

void print_summary(const scenarios::Scenario& s, std::ostream& out) {
  out << "scenario '" << s.name << "' (" << s.source << ") is valid\n";
  out << "  time:      " << format_number(s.duration_s) << " s from " << format_utc_iso8601(s.start_utc)
      << " (GPS week " << s.start_gps.week << ", TOW " << format_number(s.start_gps.tow_s) << " s), seed " << s.seed
      << "\n";
  out << "  traffic:   " << (s.traffic.sumocfg.empty() ? "net " + s.traffic.net_file : "sumocfg " + s.traffic.sumocfg)
      << ", step " << format_number(s.traffic.step_s) << " s\n";
  out << "  equipped:  "
      << (s.equipped.vehicles.empty() ? std::string("no named vehicle") : joined(s.equipped.vehicles));
  if (s.equipped.random > 0) out << " + " << s.equipped.random << " drawn at random";
  out << "\n";
  out << "  sensors:   IMU " << s.sensors.imu_preset << " at " << format_number(s.sensors.imu.rate_hz)
      << " Hz, odometer at " << format_number(s.sensors.odometer.rate_hz) << " Hz, GNSS at "
      << format_number(s.gnss.receiver.rate_hz) << " Hz from " << s.gnss.constellation.source << "\n";
  out << "  systems:   ";
  for (std::size_t i = 0; i < s.gnss.receiver.systems.size(); ++i) {
    const GnssSystem g = s.gnss.receiver.systems[i];
    out << (i == 0 ? "" : ", ") << system_name(g) << ' '
        << scenarios::constellation_satellites(s.gnss.constellation, g);
  }
  out << " satellites\n";
  if (s.sensors.errors) {
    std::vector<std::string> acting;
    for (const sensors::ErrorSource e : *s.sensors.errors) acting.emplace_back(sensors::error_source_name(e));
    out << "  errors:    only " << (acting.empty() ? std::string("none") : joined(acting))
        << " act (the others drawn, then switched off; the filters keep the sensors' tuning)\n";
  }
  out << "  buildings: " << (s.buildings.empty() ? std::string("none") : s.buildings)
      << (s.buildings.empty() ? "" : (s.gnss.canyon ? " (canyon on)" : " (canyon off)")) << "\n";
  std::vector<std::string> schemes;
  for (const nav::Scheme scheme : s.nav.schemes) schemes.emplace_back(nav::scheme_id(scheme));
  out << "  nav:       schemes " << joined(schemes) << "; methods " << joined(sim::method_ids(s.nav, s.source))
      << "; output " << format_number(s.nav.output_rate_hz) << " Hz; start at " << format_number(s.nav.start_speed_mps)
      << " m/s\n";
  const std::string pci = sim::pci_settings_text(s.nav);
  if (!pci.empty()) out << "  kf-pci:    " << pci << "\n";
  print_isb_tuning(s, out);
  out << "  outages:   " << s.outages.size() << " explicit, " << s.auto_outages.size() << " auto "
      << (s.auto_outages.size() == 1 ? "entry" : "entries") << ", " << s.outage_zones.size() << " zone"
      << (s.outage_zones.size() == 1 ? "" : "s") << "\n";
  for (const sensors::Outage& o : s.outages) {
    out << "    " << format_number(o.start_s) << " s + " << format_number(o.duration_s) << " s, visible "
        << counts(o.visible) << " (" << selection_name(o.selection) << ")\n";
  }
  for (const scenarios::AutoOutages& a : s.auto_outages) {
    std::vector<std::string> where;
    for (scenarios::DriveCondition c : a.where) where.emplace_back(sim::drive_condition_name(c));
    out << "    auto: " << a.count << " x " << format_number(a.duration_s) << " s, " << format_number(a.min_gap_s)
        << " s apart, from " << format_number(a.earliest_s) << " s after the navigation start, at "
        << (where.empty() ? std::string("evenly spread") : joined(where)) << ", visible " << counts(a.visible) << " ("
        << selection_name(a.selection) << ")\n";
  }
  for (const sensors::OutageZone& z : s.outage_zones) {
    const std::string where = !z.edges.empty()       ? std::to_string(z.edges.size()) + " edges"
                              : !z.polygon_m.empty() ? std::to_string(z.polygon_m.size()) + "-point polygon"
                                                     : std::string("around its position");
    out << "    zone " << z.name << ": " << where << ", rule " << sensors::zone_rule_name(z.rule) << ", visible "
        << (z.visible == sensors::kNoVisibleLimit ? std::string("no limit") : std::to_string(z.visible)) << "\n";
  }
  const scenarios::OutputSettings& o = s.outputs;
  out << "  outputs:   " << (o.dir.empty() ? std::string("results/runs (default)") : o.dir) << "; report "
      << yes_no(o.report) << ", sqlite " << yes_no(o.sqlite) << ", tracks " << yes_no(o.tracks);
  if (o.tracks) out << " at " << format_number(o.track_rate_hz) << " Hz";
  out << ", nav csv " << yes_no(o.nav_csv) << "\n";
  if (!s.study.ablation.empty()) {
    std::vector<std::string> names;
    for (const sensors::ErrorSource e : s.study.ablation) names.emplace_back(sensors::error_source_name(e));
    out << "  study:     error-source ablation of " << joined(names) << " ("
        << study::ablation_groups(s.study.ablation).size() << " groups, each a study of the runs above)\n";
  }
}

std::string plural(std::size_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

void print_buildings(const std::string& path, const maps::BuildingLoadReport& r, std::ostream& out) {
  out << "    buildings  " << path << ": " << r.buildings_kept << " kept of " << plural(r.polys_read, "polygon") << " ("
      << r.skipped_not_building << " not buildings, " << r.zero_area.size() << " zero-area dropped); "
      << r.missing_height.size() << " without a height, " << r.height_from_levels.size() << " from levels, "
      << r.unusable_height.size() << " unusable heights, " << r.self_intersecting.size() << " self-intersecting, "
      << r.holes_ignored.size() << " with courtyards ignored\n";
}

void print_files(const scenarios::Scenario& s, const scenarios::ScenarioFiles& f, std::ostream& out) {
  out << "  files:\n";
  const scenarios::NetFileCheck& net = f.net;
  out << "    net        " << net.path << ": " << plural(net.edges, "edge") << " (" << net.passenger_edges
      << " for passenger cars, " << net.named_edges << " named), " << plural(net.junctions, "junction") << "\n";
  if (!f.sumocfg.empty()) out << "    sumocfg    " << f.sumocfg << "\n";
  for (const scenarios::SumoFileCheck& x : f.sumo_inputs) {
    const sim::SumoInputCounts& n = x.counts;
    if (x.kind == sim::SumoInput::routes) {
      out << "    routes     " << x.path << ": " << plural(n.routes, "route") << ", " << plural(n.vehicles, "vehicle")
          << ", " << plural(n.trips, "trip") << ", " << plural(n.flows, "flow");
    } else {
      out << "    additional " << x.path << ": " << plural(n.elements, "element");
    }
    out << (x.from_sumocfg ? " (from the sumocfg)" : "") << "\n";
  }
  if (f.buildings) {
    print_buildings(s.buildings, *f.buildings, out);
    out << building_rule_lines(*f.buildings, "      ");
  }
  if (f.nav) {
    out << "    navigation " << f.nav->path << ": " << plural(f.nav->satellites, "satellite") << ", "
        << plural(f.nav->ephemerides, "ephemeris record") << "\n";
    for (const std::string& line : s.gnss.constellation.skipped) out << "      warning: " << line << "\n";
  }
}

}  // namespace

int run_validate(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav validate",
                     "Check a scenario file (every error as file:line:column, exit code 2) and print what it "
                     "resolves to: time, traffic, equipped vehicles, sensors, navigation schemes and methods, "
                     "study outages and outputs; then loads every file a run reads (network, route and additional "
                     "files, the .sumocfg's lists, buildings, navigation data) and prints what each holds. Runs "
                     "nothing.");
  // clang-format off
  o.add_options()
    ("input", "scenario (.yaml)", cxxopts::value<std::string>())
    ("h,help", "show this help");
  // clang-format on
  o.parse_positional({"input"});
  o.positional_help("SCENARIO");
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string input = required_argument(a, "input", "SCENARIO", "sumonav validate");
  const scenarios::Scenario s = scenarios::load_scenario(input);
  const scenarios::ScenarioFiles files = scenarios::check_scenario_files(s);
  print_summary(s, std::cout);
  print_files(s, files, std::cout);
  return 0;
}

}  // namespace sumonav::cli
