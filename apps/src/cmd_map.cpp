// sumonav map generate: a synthetic urban canyon (street grid, buildings, demand) as a
// geo-referenced SUMO scenario. The maps library writes the XML; this file parses the options,
// runs netconvert on the plain nodes and edges, checks the net's geo-reference and prints.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <optional>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/maps/canyon_generator.hpp"
#include "sumonav/maps/net_location.hpp"
#include "sumonav/sim/external_tool.hpp"

namespace sumonav::cli {
namespace {

constexpr const char* kGenerateCommand = "sumonav map generate";

// ---- option parsing -------------------------------------------------------------------------

double parse_double(const std::string& text, const std::string& option) {
  const std::optional<double> v = parse_finite_number(text);
  if (!v) throw ConfigError(option, "expected a number, got '" + text + "'");
  return *v;
}

double number_option(const cxxopts::ParseResult& a, const std::string& name) {
  return parse_double(a[name].as<std::string>(), "--" + name);
}

int positive_count(const std::string& text, const std::string& option, const std::string& full) {
  const std::optional<long long> parsed = parse_integer(text);
  const long long v = parsed.value_or(0);
  if (v < 1 || v > std::numeric_limits<int>::max()) {
    throw ConfigError(option,
                      "expected NxM with positive integers N (blocks east) and M (blocks "
                      "north), e.g. 3x4, got '" +
                          full + "'");
  }
  return static_cast<int>(v);
}

void parse_blocks(const std::string& text, maps::CanyonConfig& c) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos) {
    throw ConfigError("--blocks",
                      "expected NxM with positive integers N (blocks east) and M "
                      "(blocks north), e.g. 3x4, got '" +
                          text + "'");
  }
  c.blocks_east = positive_count(text.substr(0, x), "--blocks", text);
  c.blocks_north = positive_count(text.substr(x + 1), "--blocks", text);
}

Geodetic parse_origin(const std::string& text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) {
    throw ConfigError("--origin", "expected LAT,LON in degrees, e.g. 44.2312,-76.4860, got '" + text + "'");
  }
  const double lat_deg = parse_double(text.substr(0, comma), "--origin latitude");
  const double lon_deg = parse_double(text.substr(comma + 1), "--origin longitude");
  return Geodetic{units::deg_to_rad(lat_deg), units::deg_to_rad(lon_deg), 0.0};
}

maps::CanyonConfig config_from(const cxxopts::ParseResult& a) {
  maps::CanyonConfig c;
  parse_blocks(required(a, "blocks", kGenerateCommand), c);
  // Heights: either --height-mean and --height-sd, or --aspect-ratio (H/W) with an optional
  // --height-sd (default 0.2 x the mean).
  const bool by_ratio = a.count("aspect-ratio") > 0;
  if (by_ratio && a.count("height-mean") > 0) {
    throw UsageError(kGenerateCommand,
                     "--aspect-ratio and --height-mean are mutually exclusive: "
                     "--aspect-ratio R sets the mean height to R x --street-width");
  }
  std::vector<const char*> needed = {"block-size", "street-width", "seed"};
  if (!by_ratio) needed.insert(needed.end(), {"height-mean", "height-sd"});
  for (const char* name : needed) {
    required(a, name, kGenerateCommand);  // a missing one is a usage error naming it
  }
  c.block_size_m = number_option(a, "block-size");
  c.street_width_m = number_option(a, "street-width");
  if (by_ratio) {
    std::optional<double> sd;
    if (a.count("height-sd") > 0) sd = number_option(a, "height-sd");
    maps::set_aspect_ratio(c, number_option(a, "aspect-ratio"), sd);
  } else {
    c.height_mean_m = number_option(a, "height-mean");
    c.height_sd_m = number_option(a, "height-sd");
  }
  c.seed = static_cast<std::uint64_t>(int_in_range(a, "seed", 0, INT64_MAX));
  c.origin = parse_origin(a["origin"].as<std::string>());
  c.lanes_per_direction = static_cast<int>(int_in_range(a, "lanes", 1, 6));
  const double speed_kmh = number_option(a, "speed-kmh");
  if (!(speed_kmh > 0.0 && speed_kmh <= 200.0)) {
    throw ConfigError("--speed-kmh", "must be in (0, 200] km/h, got " + a["speed-kmh"].as<std::string>());
  }
  c.speed_limit_mps = speed_kmh / 3.6;
  c.equipped_vehicles = static_cast<int>(int_in_range(a, "vehicles", 0, 10000));
  c.background_vehicles = static_cast<int>(int_in_range(a, "background", 0, 100000));
  c.duration_s = number_option(a, "duration");
  c.equipped_drive_s = number_option(a, "equipped-drive");
  maps::validate(c);
  return c;
}

// ---- running netconvert ---------------------------------------------------------------------

// netconvert reads the lon/lat nodes and projects them to UTM, so the net carries its own
// geo-reference (<location> with the PROJ string). It runs inside the staging folder with
// relative names so the net's header names the files, not a temporary path. Without SUMO_HOME
// it cannot find SUMO's schemas and would try to fetch them, so validation is off then.
std::string run_netconvert(const std::string& folder) {
  std::vector<std::string> args = {"netconvert", "--node-files", maps::kNodesFile, "--edge-files", maps::kEdgesFile,
                                   "--proj.utm", "true",         "--output-file",  maps::kNetFile};
  const char* sumo_home = std::getenv("SUMO_HOME");
  if (sumo_home == nullptr || *sumo_home == '\0') {
    args.insert(args.end(), {"--xml-validation", "never"});
  }
  const sim::ToolRun run = sim::run_tool(args, folder);
  if (run.exit_status != 0) {
    const std::string how = run.exit_status > 0 ? "exit code " + std::to_string(run.exit_status)
                                                : "signal " + std::to_string(-run.exit_status);
    throw Error("netconvert failed (" + how + "): " + sim::trimmed_output(run.stderr_text));
  }
  return sim::trimmed_output(run.stderr_text);
}

// ---- the command ----------------------------------------------------------------------------

struct HeightStats {
  double mean = 0.0, sd = 0.0, min = 0.0, max = 0.0;
};

HeightStats height_stats(const std::vector<maps::Building>& b) {
  HeightStats s;
  if (b.empty()) return s;
  s.min = s.max = b.front().height_m;
  for (const maps::Building& x : b) {
    s.mean += x.height_m;
    s.min = std::min(s.min, x.height_m);
    s.max = std::max(s.max, x.height_m);
  }
  s.mean /= static_cast<double>(b.size());
  for (const maps::Building& x : b) s.sd += (x.height_m - s.mean) * (x.height_m - s.mean);
  s.sd = b.size() > 1 ? std::sqrt(s.sd / static_cast<double>(b.size() - 1)) : 0.0;
  return s;
}

void print_summary(const maps::CanyonLayout& g, const maps::NetLocation& loc, const std::string& folder,
                   double seconds) {
  const maps::CanyonConfig& c = g.config;
  std::size_t lights = 0;
  for (const maps::GridNode& n : g.nodes) lights += n.traffic_light ? 1 : 0;
  const HeightStats h = height_stats(g.buildings);
  const int lots = maps::lots_per_side(c);
  char line[512];
  std::snprintf(line, sizeof line,
                "canyon: %dx%d blocks of %g m, streets %g m face to face (pitch %g m), %d lane(s) "
                "per direction at %g km/h\n",
                c.blocks_east, c.blocks_north, c.block_size_m, c.street_width_m, g.street_pitch_m,
                c.lanes_per_direction, c.speed_limit_mps * 3.6);
  std::cout << line;
  std::snprintf(line, sizeof line,
                "  %zu junctions (%zu with traffic lights), %zu edges; %zu buildings (%dx%d lots "
                "per block), height mean %.2f m, sd %.2f m, range %.2f..%.2f m\n",
                g.nodes.size(), lights, g.edges.size(), g.buildings.size(), lots, lots, h.mean, h.sd, h.min, h.max);
  std::cout << line;
  std::snprintf(line, sizeof line,
                "  aspect ratio H/W: requested mean %.3f, realised %.3f (mean height / street width)\n",
                c.height_mean_m / c.street_width_m, h.mean / c.street_width_m);
  std::cout << line;
  std::snprintf(line, sizeof line, "  demand: %d equipped + %d background vehicles over %g s; seed %llu\n",
                c.equipped_vehicles, c.background_vehicles, c.duration_s, static_cast<unsigned long long>(c.seed));
  std::cout << line;
  std::cout << "  net: UTM zone " << loc.utm_zone << " (" << loc.proj_parameter << ")\n";
  std::snprintf(line, sizeof line, "wrote %s in %.2f s; run: sumo -c %s/%s\n", folder.c_str(), seconds, folder.c_str(),
                maps::kSumoConfigFile);
  std::cout << line;
}

void add_generate_options(cxxopts::Options& o) {
  const maps::CanyonConfig d;
  // clang-format off
  o.add_options()
    ("out", "output folder (must not exist, or be empty)", cxxopts::value<std::string>())
    ("blocks", "NxM: N blocks east by M blocks north", cxxopts::value<std::string>())
    ("block-size", "side of a block's built square, face to face [m]", cxxopts::value<std::string>())
    ("street-width", "building face to building face across a street [m]; at least "
     "2 x lanes x 3.2 m + 2 x 1.5 m", cxxopts::value<std::string>())
    ("height-mean", "mean building height [m] (>= 3)", cxxopts::value<std::string>())
    ("aspect-ratio", "canyon aspect ratio R = H/W, building height over street width (e.g. 0.5 "
     "open, 1 moderate, 2 deep, 3 very deep): mean height R x STREET-WIDTH; instead of "
     "--height-mean", cxxopts::value<std::string>())
    ("height-sd", "standard deviation of building heights [m] (>= 0); with --aspect-ratio "
     "default 0.2 x the mean", cxxopts::value<std::string>())
    ("seed", "seed of the buildings and the demand", cxxopts::value<std::string>())
    ("origin", "LAT,LON of the grid centre [deg WGS84]",
     cxxopts::value<std::string>()->default_value(format_number(maps::kKingstonLat_deg) + "," +
                                                  format_number(maps::kKingstonLon_deg)))
    ("lanes", "lanes per direction (1..6)",
     cxxopts::value<std::string>()->default_value(std::to_string(d.lanes_per_direction)))
    ("speed-kmh", "speed limit [km/h]", cxxopts::value<std::string>()->default_value("50"))
    ("vehicles", "equipped test vehicles (the ones sumonav fits with sensors)",
     cxxopts::value<std::string>()->default_value(std::to_string(d.equipped_vehicles)))
    ("background", "background vehicles",
     cxxopts::value<std::string>()->default_value(std::to_string(d.background_vehicles)))
    ("duration", "scenario length [s]: departures in [0, duration], SUMO end time",
     cxxopts::value<std::string>()->default_value(format_number(d.duration_s)))
    ("equipped-drive", "equipped drive [s]: 0 = to the end, departures 2 s apart; D > 0 = walks "
     "for D s, departures spread over [0, duration - D]",
     cxxopts::value<std::string>()->default_value(format_number(d.equipped_drive_s)))
    ("h,help", "show this help");
  // clang-format on
}

// Everything but the net, which netconvert makes from the nodes and edges written here.
void write_canyon_files(const StagedDirectory& dir, const maps::CanyonLayout& layout) {
  const maps::CanyonFiles files = maps::render_canyon_files(layout);
  write_file_atomically(dir.file(maps::kNodesFile), files.nodes_xml);
  write_file_atomically(dir.file(maps::kEdgesFile), files.edges_xml);
  write_file_atomically(dir.file(maps::kBuildingsFile), files.buildings_xml);
  write_file_atomically(dir.file(maps::kRoutesFile), files.routes_xml);
  write_file_atomically(dir.file(maps::kSumoConfigFile), files.sumo_config);
}

// The net's geo-reference, checked to cover the layout's junctions.
maps::NetLocation checked_net_location(const maps::CanyonLayout& layout, const std::string& net_path) {
  // A DataError here means netconvert misread our own files: a failure of this run, not input;
  // named by the net's file name, not by the staging folder that is gone when it is read.
  const auto unusable = [](const DataError& e) {
    const std::string what = e.what();
    const std::string reason = e.where().empty() ? what : what.substr(e.where().size() + 2);
    return Error(std::string("netconvert produced an unusable net: ") + maps::kNetFile + ": " + reason);
  };
  maps::NetLocation loc;
  try {
    loc = maps::read_net_location(net_path);
  } catch (const DataError& e) {
    throw unusable(e);
  }
  double lon_min = 1e9, lat_min = 1e9, lon_max = -1e9, lat_max = -1e9;
  for (const maps::GridNode& n : layout.nodes) {
    lon_min = std::min(lon_min, units::rad_to_deg(n.lon_rad));
    lon_max = std::max(lon_max, units::rad_to_deg(n.lon_rad));
    lat_min = std::min(lat_min, units::rad_to_deg(n.lat_rad));
    lat_max = std::max(lat_max, units::rad_to_deg(n.lat_rad));
  }
  try {
    maps::check_utm_location(loc, lon_min, lat_min, lon_max, lat_max, 1e-6, "");
  } catch (const DataError& e) {
    throw unusable(e);
  }
  return loc;
}

void print_netconvert_warnings(const std::string& warnings) {
  for (std::size_t b = 0; b < warnings.size();) {
    const std::size_t e = std::min(warnings.find('\n', b), warnings.size());
    std::cerr << "netconvert: " << warnings.substr(b, e - b) << "\n";
    b = e + 1;
  }
}

int map_generate(const std::vector<std::string>& args) {
  cxxopts::Options o(kGenerateCommand,
                     "Generate a synthetic urban canyon as a geo-referenced SUMO scenario: a grid of NxM "
                     "square blocks of BLOCK-SIZE metres with two-way streets and traffic lights, buildings "
                     "filling every block up to the street corridors (so that building faces across a street "
                     "are STREET-WIDTH apart) on lots with heights drawn from normal(HEIGHT-MEAN, HEIGHT-SD) "
                     "truncated at >= 3 m (or with HEIGHT-MEAN = ASPECT-RATIO x STREET-WIDTH), and seeded demand. "
                     "Writes canyon.nod.xml, canyon.edg.xml, "
                     "canyon.net.xml (netconvert, UTM), buildings.poly.xml, routes.rou.xml and canyon.sumocfg "
                     "into a new folder. See docs/canyon_generator.md.");
  add_generate_options(o);
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::string out = required(a, "out", kGenerateCommand);
  const maps::CanyonConfig config = config_from(a);
  StagedDirectory dir(out, "--out");

  const maps::CanyonLayout layout = maps::generate_canyon(config);
  write_canyon_files(dir, layout);
  const std::string warnings = run_netconvert(dir.file(""));
  const maps::NetLocation loc = checked_net_location(layout, dir.file(maps::kNetFile));
  dir.commit();

  print_netconvert_warnings(warnings);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_summary(layout, loc, dir.final_path(), seconds);
  return 0;
}

}  // namespace

int run_map(const std::vector<std::string>& args) {
  const std::string usage = "usage: sumonav map generate [options]   (sumonav map generate --help for options)";
  if (args.size() < 2 || args[1] == "-h" || args[1] == "--help") {
    if (args.size() < 2) throw UsageError("sumonav map", "missing subcommand\n" + usage);
    std::cout << usage << "\n"
              << "  generate  synthetic urban canyon: street grid, buildings and demand as a "
                 "geo-referenced SUMO scenario\n";
    return 0;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[1] == "generate") {
    rest[0] = kGenerateCommand;
    return map_generate(rest);
  }
  throw UsageError("sumonav map", "unknown subcommand '" + args[1] + "'\n" + usage);
}

}  // namespace sumonav::cli
