#include "run_outputs.hpp"

#include <cstdio>
#include <filesystem>

#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/net_projection.hpp"
#include "sumonav/maps/road_shapes.hpp"
#include "sumonav/results/report_html.hpp"
#include "sumonav/results/results_store.hpp"
#include "sumonav/results/run_summary.hpp"
#include "sumonav/results/tracks_geojson.hpp"

namespace sumonav::cli {

nlohmann::json write_run_outputs(const std::string& folder, const results::RunResults& r,
                                 const std::map<std::string, std::string>& study, const OutputFlags& flags) {
  const auto file = [&folder](const char* name) { return (std::filesystem::path(folder) / name).string(); };
  const nlohmann::json summary = results::summarize(r);
  write_file_atomically(file("summary.json"), summary.dump(2) + "\n");
  write_file_atomically(file("outages.csv"), results::outages_csv(r));
  if (flags.sqlite) results::write_results_sqlite(file("results.sqlite"), r, kProgramVersion, study);
  if (flags.tracks) write_file_atomically(file("tracks.geojson"), results::tracks_geojson(r));
  if (flags.report) {
    results::ReportOptions options;
    options.paper_tables = flags.paper_tables;
    write_file_atomically(file("report.html"), results::report_html(r, summary, options));
  }
  return summary;
}

std::vector<results::RoadLine> scenario_road_lines(const scenarios::Scenario& s) {
  const std::string net_file =
      s.traffic.net_file.empty() ? maps::net_file_of_sumocfg(s.traffic.sumocfg) : s.traffic.net_file;
  const maps::NetProjection projection = maps::NetProjection::from_net_file(net_file, s.traffic.origin);
  std::vector<results::RoadLine> out;
  for (const maps::RoadShape& r : maps::read_road_shapes(net_file)) {
    results::RoadLine line;
    for (const Eigen::Vector2d& p : r.shape_m) {
      const Geodetic g = projection.to_geodetic(p.x(), p.y(), 0.0);
      line.lat_lon_deg.emplace_back(units::rad_to_deg(g.lat_rad), units::rad_to_deg(g.lon_rad));
    }
    out.push_back(std::move(line));
  }
  return out;
}

namespace {

std::string num(const nlohmann::json& v) {
  if (v.is_null()) return "-";
  char t[32];
  std::snprintf(t, sizeof t, "%.2f", v.get<double>());
  return t;
}

std::string interval(const nlohmann::json& stats) {
  if (!stats.is_object() || !stats.contains("ci95") || !stats["ci95"].is_array()) return "";
  return " [" + num(stats["ci95"][0]) + ", " + num(stats["ci95"][1]) + "]";
}

}  // namespace

void print_summary_tables(const nlohmann::json& summary) {
  const bool monte_carlo = summary.value("runs", 1) > 1;
  for (const auto& [scheme, sc] : summary["schemes"].items()) {
    std::printf(
        "%s: %d of %zu outages scored; average 2D RMS  KF %s m  KF-PCI "
        "%s m  improvement %s %%\n",
        scheme.c_str(), sc["average"]["outages_scored"].get<int>(), sc["outages"].size(),
        num(sc["average"]["kf"]).c_str(), num(sc["average"]["kf_pci"]).c_str(), num(sc["improvement_pct"]).c_str());
    if (monte_carlo && sc.contains("monte_carlo")) {
      const nlohmann::json& mc = sc["monte_carlo"];
      std::printf(
          "  %d runs, 95 %% CI of the mean RMS:  KF%s m  KF-PCI%s m  "
          "improvement%s %%\n",
          mc.value("runs", 0), interval(mc.value("kf", nlohmann::json())).c_str(),
          interval(mc.value("kf_pci", nlohmann::json())).c_str(),
          interval(mc.value("improvement_pct", nlohmann::json())).c_str());
    }
    if (sc["by_visible_sats"].size() > 1) {
      for (const auto& g : sc["by_visible_sats"]) {
        std::printf("  %d satellites: KF %s m  KF-PCI %s m  improvement %s %%\n", g["visible_sats"].get<int>(),
                    num(g["average"]["kf"]).c_str(), num(g["average"]["kf_pci"]).c_str(),
                    num(g["improvement_pct"]).c_str());
      }
    }
  }
  const nlohmann::json failed = summary.value("failed_units", nlohmann::json::array());
  if (!failed.empty()) std::printf("%zu work units failed (summary.json: failed_units)\n", failed.size());
}

}  // namespace sumonav::cli
