// sumonav replay: the navigation filters on recorded drive logs (our own `sumonav sensors`
// output or a user's drive in the same formats), with GNSS outages introduced in
// post-processing as the seed's experiments did, scored against a truth file when given.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli_support.hpp"
#include "commands.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/gnss_config.hpp"
#include "sumonav/sensors/gnss_fix.hpp"
#include "sumonav/sensors/rinex_nav.hpp"
#include "sumonav/sensors/sensor_log_reader.hpp"
#include "sumonav/sim/nav_session.hpp"

namespace sumonav::cli {
namespace {

using units::rad_to_deg;

struct OutageSpec {
  double start_s = 0.0;
  double duration_s = 0.0;
  int visible = 0;
};

OutageSpec parse_outage(const std::string& text) {
  const std::string where = "--outage " + text;
  std::vector<double> parts;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t colon = std::min(text.find(':', at), text.size());
    const std::string piece = text.substr(at, colon - at);
    char* end = nullptr;
    const double v = std::strtod(piece.c_str(), &end);
    if (piece.empty() || end != piece.c_str() + piece.size() || !std::isfinite(v)) {
      throw ConfigError(where, "expected START:DURATION[:VISIBLE] in seconds, got '" + piece + "'");
    }
    parts.push_back(v);
    at = colon + 1;
  }
  if (parts.size() < 2 || parts.size() > 3) throw ConfigError(where, "expected START:DURATION[:VISIBLE]");
  OutageSpec o{parts[0], parts[1], parts.size() == 3 ? static_cast<int>(parts[2]) : 0};
  if (o.start_s < 0.0) throw ConfigError(where, "START must be >= 0 s");
  if (!(o.duration_s > 0.0)) throw ConfigError(where, "DURATION must be > 0 s");
  if (parts.size() == 3 && (parts[2] < 0.0 || parts[2] != std::floor(parts[2]) || parts[2] > 99.0)) {
    throw ConfigError(where, "VISIBLE must be a whole number of satellites in 0..99");
  }
  return o;
}

// The truth at t_s, linear between the log's samples (nullopt outside it).
std::optional<TruthSample> truth_at(const sensors::TruthLog& truth, double t_s, std::size_t& cursor) {
  const std::vector<TruthSample>& v = truth.samples;
  if (v.empty() || t_s < v.front().t_s || t_s > v.back().t_s) return std::nullopt;
  while (cursor + 1 < v.size() && v[cursor + 1].t_s < t_s) ++cursor;
  if (cursor + 1 >= v.size()) return v.back();
  const TruthSample& p = v[cursor];
  const TruthSample& q = v[cursor + 1];
  const double f = (t_s - p.t_s) / (q.t_s - p.t_s);
  if (f == 0.0) return p;
  TruthSample t = p;
  t.t_s = t_s;
  t.position = ecef_to_geodetic((1.0 - f) * geodetic_to_ecef(p.position) + f * geodetic_to_ecef(q.position));
  t.v_enu = (1.0 - f) * p.v_enu + f * q.v_enu;
  return t;
}

constexpr const char* kNavHeader =
    "t_s,lat_deg,lon_deg,h_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,azimuth_deg,outage,err_2d_m\n";

}  // namespace

int run_replay(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav replay",
                     "Run the navigation filters on drive logs (the formats `sumonav sensors` writes, "
                     "docs/formats.md), with GNSS outages introduced in post-processing; with --truth, "
                     "score every outage.");
  o.add_options()
    ("imu", "IMU log (t_s, w_*_radps, f_*_mps2)", cxxopts::value<std::string>())
    ("odo", "odometer log (t_s, speed_mps)", cxxopts::value<std::string>())
    ("gnss-fix", "receiver fixes (gnss_fix_<id>.csv); loosely coupled only", cxxopts::value<std::string>())
    ("gnss-obs", "GNSS observations (gnss_obs_<id>.csv)", cxxopts::value<std::string>())
    ("nav", "RINEX navigation file for --gnss-obs (satellite orbits and clocks)", cxxopts::value<std::string>())
    ("truth", "truth trajectory (truth_<id>.csv) to score against", cxxopts::value<std::string>())
    ("scheme", "lc2d or tc3d", cxxopts::value<std::string>())
    ("method", "kf, kf-pci or both", cxxopts::value<std::string>()->default_value("both"))
    ("outage", "START:DURATION[:VISIBLE] [s]: keep only VISIBLE satellites (default 0); repeatable",
     cxxopts::value<std::vector<std::string>>())
    ("rate", "output rate [Hz]", cxxopts::value<std::string>()->default_value("10"))
    ("out", "output folder (must not exist, or be empty)", cxxopts::value<std::string>())
    ("h,help", "show this help");
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string cmd = "sumonav replay";
  const std::string imu_path = required(a, "imu", cmd);
  const std::string odo_path = required(a, "odo", cmd);
  const std::string out = required(a, "out", cmd);
  const std::string scheme = required(a, "scheme", cmd);
  const std::string method = a["method"].as<std::string>();
  if (scheme != "lc2d" && scheme != "tc3d") throw UsageError(cmd, "--scheme must be lc2d or tc3d, got '" + scheme + "'");
  if (method != "kf" && method != "kf-pci" && method != "both") {
    throw UsageError(cmd, "--method must be kf, kf-pci or both, got '" + method + "'");
  }
  if (a.count("gnss-fix") == a.count("gnss-obs")) throw UsageError(cmd, "give one of --gnss-fix and --gnss-obs");
  if (scheme == "tc3d" && !a.count("gnss-obs")) throw UsageError(cmd, "--scheme tc3d needs --gnss-obs");
  const double rate_hz = double_in_range(a, "rate", 0.1, 1000.0);
  std::vector<OutageSpec> outages;
  if (a.count("outage")) {
    for (const std::string& s : a["outage"].as<std::vector<std::string>>()) outages.push_back(parse_outage(s));
  }
  std::vector<OutageSpec> sorted = outages;
  std::sort(sorted.begin(), sorted.end(), [](const OutageSpec& x, const OutageSpec& y) { return x.start_s < y.start_s; });
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i].start_s < sorted[i - 1].start_s + sorted[i - 1].duration_s) {
      throw ConfigError("--outage", "windows overlap: the one at " + format_number(sorted[i].start_s) +
                                        " s starts before the one at " + format_number(sorted[i - 1].start_s) +
                                        " s ends");
    }
  }
  if (a.count("gnss-fix")) {
    for (const OutageSpec& w : outages) {
      if (w.visible >= 4) {
        throw UsageError(cmd, "an outage keeping " + std::to_string(w.visible) +
                                  " satellites does nothing to a fix log (--gnss-fix has no satellites): "
                                  "use VISIBLE < 4, or --gnss-obs");
      }
    }
  }
  check_writable_folder(out, "--out");

  const sensors::ImuLog imu = sensors::read_imu_log(imu_path);
  const sensors::OdoLog odo = sensors::read_odo_log(odo_path);
  std::optional<sensors::FixLog> fixes;
  std::optional<sensors::ObsLog> obs;
  std::optional<sensors::RinexNav> nav_file;
  if (a.count("nav")) nav_file = sensors::read_rinex_nav(a["nav"].as<std::string>());
  if (a.count("gnss-fix")) fixes = sensors::read_fix_log(a["gnss-fix"].as<std::string>());
  if (a.count("gnss-obs")) obs = sensors::read_obs_log(a["gnss-obs"].as<std::string>(), nav_file ? &*nav_file : nullptr);
  std::optional<sensors::TruthLog> truth;
  if (a.count("truth")) truth = sensors::read_truth_log(a["truth"].as<std::string>());
  for (const std::vector<std::string>* w : {&imu.warnings, &odo.warnings}) {
    for (const std::string& line : *w) std::cerr << "warning: " << line << "\n";
  }
  if (fixes) for (const std::string& line : fixes->warnings) std::cerr << "warning: " << line << "\n";
  if (obs) for (const std::string& line : obs->warnings) std::cerr << "warning: " << line << "\n";

  sim::NavSessionConfig config;
  config.lc2d = scheme == "lc2d";
  config.tc3d = scheme == "tc3d";
  config.kf = method != "kf-pci";
  config.kf_pci = method != "kf";
  config.output_rate_hz = rate_hz;
  config.imu_step_s = imu.step_s;
  config.max_pdop = sensors::GnssConfig{}.max_pdop;
  std::vector<sim::NavOutage> nav_outages;
  for (const OutageSpec& w : outages) nav_outages.push_back({w.start_s, w.duration_s, {w.visible}});
  sim::NavSession session(config, nav_outages, imu_path);

  std::vector<std::string> names;
  if (config.kf) names.emplace_back("kf");
  if (config.kf_pci) names.emplace_back("kf-pci");
  StagedDirectory dir(out, "--out");
  std::vector<std::ofstream> files;
  for (const std::string& m : names) {
    const std::string path = dir.file("nav_" + scheme + "_" + m + ".csv");
    files.emplace_back(path, std::ios::binary);
    if (!files.back()) throw Error("cannot create '" + path + "'");
    files.back() << kNavHeader;
  }
  // Error while GNSS is available, per method (outside every outage).
  std::vector<double> aided_sum2(names.size(), 0.0);
  std::vector<long long> aided_n(names.size(), 0);
  std::string line;
  session.set_row_sink([&](const sim::NavRow& r) {
    const std::size_t k = r.method == "kf" || names.size() == 1 ? 0 : 1;
    const NavSolution& n = *r.solution;
    line.clear();
    for (const double v : {n.t_s, rad_to_deg(n.position.lat_rad), rad_to_deg(n.position.lon_rad), n.position.h_m,
                           n.v_enu.x(), n.v_enu.y(), n.v_enu.z(), rad_to_deg(n.roll_rad), rad_to_deg(n.pitch_rad),
                           rad_to_deg(n.azimuth_rad), static_cast<double>(r.outage)}) {
      line += format_number(v);
      line += ',';
    }
    if (!std::isnan(r.err_2d_m)) {
      line += format_number(r.err_2d_m);
      if (r.outage == 0) {
        aided_sum2[k] += r.err_2d_m * r.err_2d_m;
        ++aided_n[k];
      }
    }
    line += '\n';
    files[k] << line;
  });

  std::size_t odo_next = 0;
  std::size_t gnss_next = 0;
  std::size_t truth_cursor = 0;
  const std::size_t gnss_count = obs ? obs->epochs.size() : fixes->fixes.size();
  const auto gnss_time = [&](std::size_t i) { return obs ? obs->epochs[i].t_s : fixes->fixes[i].t_s; };
  for (const ImuSample& m : imu.samples) {
    while (odo_next < odo.samples.size() && odo.samples[odo_next].t_s <= m.t_s + 1e-9) {
      session.on_odometer(odo.samples[odo_next++]);
    }
    while (gnss_next < gnss_count && gnss_time(gnss_next) <= m.t_s + 1e-6) {
      if (obs) {
        session.on_gnss(obs->epochs[gnss_next]);
      } else {
        GnssEpoch e;
        e.t_s = fixes->fixes[gnss_next].t_s;
        e.fix = fixes->fixes[gnss_next].fix;
        session.on_gnss(e, false);
      }
      ++gnss_next;
    }
    const std::optional<TruthSample> t = truth ? truth_at(*truth, m.t_s, truth_cursor) : std::nullopt;
    session.on_imu(m, t ? &*t : nullptr);
  }
  if (!session.started()) {
    throw DataError(obs ? a["gnss-obs"].as<std::string>() : a["gnss-fix"].as<std::string>(),
                    "no valid fix with the vehicle moving (>= 3 m/s) outside the outages: nothing to start from");
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    files[k].flush();
    if (!files[k]) throw Error("cannot write '" + dir.file("nav_" + scheme + "_" + names[k] + ".csv") + "' (disk full?)");
  }

  nlohmann::json summary = {{"scheme", scheme}, {"methods", names}, {"start_s", session.start_s()}, {"imu", imu_path}};
  if (truth) {
    const std::vector<results::OutageResult> scored = session.outage_results();
    std::string csv = "outage,start_s,duration_s,visible_sats,method,rms_2d_m,max_2d_m,end_2d_m,samples\n";
    nlohmann::json list = nlohmann::json::array();
    std::printf("%-3s %8s %6s %4s", "id", "start_s", "dur_s", "vis");
    for (const std::string& m : names) std::printf("  %-7s rms/max/end [m]     ", m.c_str());
    std::printf("\n");
    for (const results::OutageResult& x : scored) {
      nlohmann::json item = {{"id", x.id}, {"start_s", x.start_s}, {"duration_s", x.duration_s}, {"visible_sats", x.visible_sats}};
      std::printf("%-3d %8.1f %6.1f %4d", x.id, x.start_s, x.duration_s, x.visible_sats);
      for (const std::string& m : names) {
        const results::MethodOutageMetrics& sc = m == "kf" ? *x.kf : *x.kf_pci;
        // An outage the run or the truth does not cover has no statistics (null, not 0).
        const auto stat = [&](double v) { return sc.samples > 0 ? nlohmann::json(v) : nlohmann::json(nullptr); };
        item[m == "kf" ? "kf" : "kf_pci"] = {{"rms_2d_m", stat(sc.rms_2d_m)}, {"max_2d_m", stat(sc.max_2d_m)},
                                             {"end_2d_m", stat(sc.end_2d_m)}, {"samples", sc.samples}};
        csv += std::to_string(x.id) + "," + format_number(x.start_s) + "," + format_number(x.duration_s) + "," +
               std::to_string(x.visible_sats) + "," + m + "," +
               (sc.samples > 0 ? format_number(sc.rms_2d_m) + "," + format_number(sc.max_2d_m) + "," +
                                     format_number(sc.end_2d_m)
                               : std::string(",,")) +
               "," + std::to_string(sc.samples) + "\n";
        std::printf("  %7.2f / %7.2f / %7.2f", sc.rms_2d_m, sc.max_2d_m, sc.end_2d_m);
      }
      std::printf("\n");
      list.push_back(item);
    }
    summary["outages"] = list;
    for (std::size_t k = 0; k < names.size(); ++k) {
      summary["gnss_available_rms_2d_m"][names[k]] =
          aided_n[k] > 0 ? nlohmann::json(std::sqrt(aided_sum2[k] / static_cast<double>(aided_n[k]))) : nlohmann::json(nullptr);
    }
    write_file_atomically(dir.file("outages.csv"), csv);
  }
  const long long epochs_in_gaps = session.epochs_skipped_in_imu_gaps();
  summary["gnss_epochs_skipped_in_imu_gaps"] = epochs_in_gaps;
  if (epochs_in_gaps > 0) {
    std::cerr << "warning: " << epochs_in_gaps << " GNSS epochs fell into IMU gaps and were not used\n";
  }
  write_file_atomically(dir.file("summary.json"), summary.dump(2) + "\n");
  dir.commit();
  std::cout << "navigation solutions (" << scheme << ", " << method << ") in " << dir.final_path() << "\n";
  return 0;
}

}  // namespace sumonav::cli
