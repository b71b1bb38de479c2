// The `outages` list (study windows, auto-placed outages; zones go to sensor_sections.cpp)
// and the `outputs` section.

#include "study_sections.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sensor_sections.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"

namespace sumonav::scenarios::detail {
namespace {

sensors::OutageSelection selection_of(const YamlReader& rd, const YAML::Node& node) {
  const std::string sel = rd.text(node, "selection");
  if (sel == "highest") return sensors::OutageSelection::highest_elevation;
  if (sel == "random") return sensors::OutageSelection::random;
  rd.unknown_key(node, sel, "the outage selections", {"highest", "random"});
}

// `visible: N` or `visible: [N, ...]`: distinct counts, none above the constellation's size.
std::vector<int> visible_list(const YamlReader& rd, const YAML::Node& node, const Scenario& s) {
  std::vector<int> out;
  if (node.IsScalar()) return {visible_count(rd, node, s)};
  if (!node.IsSequence() || node.size() == 0) {
    rd.fail(node, "'visible' must be a satellite count or a non-empty list of counts, e.g. [3, 2, 1, 0]");
  }
  for (const auto& item : node) {
    const int v = visible_count(rd, item, s);
    if (std::find(out.begin(), out.end(), v) != out.end()) {
      rd.fail(item, "'visible' lists " + std::to_string(v) + " twice; each count is one variant of the study");
    }
    out.push_back(v);
  }
  return out;
}

const std::vector<std::string>& condition_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (DriveCondition c : {DriveCondition::high_speed, DriveCondition::slow_speed, DriveCondition::turns,
                             DriveCondition::straights, DriveCondition::stops}) {
      n.emplace_back(sim::drive_condition_name(c));
    }
    return n;
  }();
  return names;
}

sensors::Outage load_window(const YamlReader& rd, const YAML::Node& item, const Scenario& s) {
  rd.expect_keys(item, "an outage window", {"start_s", "duration_s", "visible", "selection"});
  for (const char* key : {"start_s", "duration_s", "visible"}) {
    if (!item[key]) rd.fail(item, std::string("an outage window needs '") + key + "'");
  }
  sensors::Outage w;
  w.start_s = rd.number(item["start_s"], "start_s", 0.0, s.duration_s);
  w.duration_s = rd.number(item["duration_s"], "duration_s", 1e-3, s.duration_s);
  if (w.start_s + w.duration_s > s.duration_s + 1e-9) {
    rd.fail(item["duration_s"], "the outage at " + format_number(w.start_s) + " s lasting " +
                                    format_number(w.duration_s) +
                                    " s ends after the scenario's duration_s = " + format_number(s.duration_s) + " s");
  }
  w.visible = visible_list(rd, item["visible"], s);
  if (item["selection"]) w.selection = selection_of(rd, item["selection"]);
  return w;
}

AutoOutages load_auto(const YamlReader& rd, const YAML::Node& item, const Scenario& s) {
  rd.expect_keys(item, "an auto outage entry", {"auto"});
  const YAML::Node a = item["auto"];
  rd.expect_keys(a, "outages.auto",
                 {"count", "duration_s", "min_gap_s", "earliest_s", "where", "visible", "selection"});
  if (!a["count"]) rd.fail(a, "outages.auto needs 'count' (how many outages to place, 1..1000)");
  AutoOutages o;
  o.count = static_cast<int>(rd.integer(a["count"], "count", 1, 1000));
  // The placement works on a 1 Hz profile of the drive: a window shorter than 1 s means nothing.
  if (a["duration_s"]) o.duration_s = rd.number(a["duration_s"], "duration_s", 1.0, s.duration_s);
  if (a["min_gap_s"]) o.min_gap_s = rd.number(a["min_gap_s"], "min_gap_s", 0.0, s.duration_s);
  if (a["earliest_s"]) o.earliest_s = rd.number(a["earliest_s"], "earliest_s", 0.0, s.duration_s);
  if (o.duration_s > s.duration_s) {
    rd.fail(a, "the default duration_s = " + format_number(o.duration_s) +
                   " s of an auto outage is longer than the scenario's " + format_number(s.duration_s) +
                   " s; give 'duration_s'");
  }
  if (const YAML::Node w = a["where"]) {
    const std::vector<std::string> names = rd.text_list(w, "where");
    const std::vector<std::string>& known = condition_names();
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto it = std::find(known.begin(), known.end(), names[i]);
      if (it == known.end())
        rd.unknown_key(w.IsSequence() ? w[i] : w, names[i], "the drive conditions of 'where'", known);
      o.where.push_back(static_cast<DriveCondition>(it - known.begin()));
    }
  }
  if (a["visible"]) o.visible = visible_list(rd, a["visible"], s);
  if (a["selection"]) o.selection = selection_of(rd, a["selection"]);
  // Even a drive lasting the whole scenario holds only so many: earliest_s, then count
  // windows separated by min_gap_s.
  const double needed = o.earliest_s + o.count * o.duration_s + (o.count - 1) * o.min_gap_s;
  if (needed > s.duration_s + 1e-9) {
    const double room = s.duration_s - o.earliest_s;
    const int fit = room < o.duration_s
                        ? 0
                        : static_cast<int>(std::floor((room + o.min_gap_s) / (o.duration_s + o.min_gap_s) + 1e-9));
    rd.fail(a["count"], std::to_string(o.count) + " auto outages of " + format_number(o.duration_s) + " s, " +
                            format_number(o.min_gap_s) + " s apart, from earliest_s = " + format_number(o.earliest_s) +
                            " s need " + format_number(needed) + " s, more than the scenario's duration_s = " +
                            format_number(s.duration_s) + " s: at most " + std::to_string(fit) + " fit");
  }
  return o;
}

}  // namespace

void load_outages(const YamlReader& rd, const YAML::Node& node, Scenario& s) {
  if (!node.IsSequence()) {
    rd.fail(node, "outages must be a list of windows {start_s, duration_s, visible}, {auto: {...}} entries or zones");
  }
  std::vector<std::string> net_edges;
  std::vector<std::pair<sensors::Outage, YAML::Node>> windows;
  for (const auto& item : node) {
    if (!item.IsMap()) rd.fail(item, "an outage must be a mapping");
    if (item["zone"]) {
      load_outage_zone(rd, item, s, net_edges);
    } else if (item["auto"]) {
      s.auto_outages.push_back(load_auto(rd, item, s));
    } else {
      windows.emplace_back(load_window(rd, item, s), item);
    }
  }
  std::stable_sort(windows.begin(), windows.end(),
                   [](const auto& a, const auto& b) { return a.first.start_s < b.first.start_s; });
  for (std::size_t i = 1; i < windows.size(); ++i) {
    const sensors::Outage& a = windows[i - 1].first;
    const sensors::Outage& b = windows[i].first;
    if (a.start_s + a.duration_s > b.start_s + 1e-9) {
      rd.fail(windows[i].second, "the outage window at " + format_number(b.start_s) + " s overlaps the window at " +
                                     format_number(a.start_s) + " s lasting " + format_number(a.duration_s) + " s (" +
                                     rd.where(windows[i - 1].second) + "); study windows must not overlap");
    }
  }
  for (auto& w : windows) s.outages.push_back(std::move(w.first));
}

void load_outputs(const YamlReader& rd, const YAML::Node& node, Scenario& s) {
  rd.expect_keys(node, "outputs", {"dir", "report", "sqlite", "tracks", "track_rate_hz", "nav_csv", "paper_tables"});
  OutputSettings& o = s.outputs;
  if (node["dir"]) o.dir = rd.resolved_path(node["dir"], "dir");
  if (node["report"]) o.report = rd.boolean(node["report"], "report");
  if (node["sqlite"]) o.sqlite = rd.boolean(node["sqlite"], "sqlite");
  if (node["tracks"]) o.tracks = rd.boolean(node["tracks"], "tracks");
  if (node["track_rate_hz"]) o.track_rate_hz = rd.number(node["track_rate_hz"], "track_rate_hz", 0.01, 100.0);
  if (node["nav_csv"]) o.nav_csv = rd.boolean(node["nav_csv"], "nav_csv");
  if (node["paper_tables"]) o.paper_tables = rd.boolean(node["paper_tables"], "paper_tables");
}

void load_monte_carlo(const YamlReader& rd, const YAML::Node& node, Scenario& s) {
  rd.expect_keys(node, "monte_carlo", {"runs", "traffic_seeds"});
  MonteCarloSettings& m = s.monte_carlo;
  if (node["runs"]) m.runs = static_cast<int>(rd.integer(node["runs"], "runs", 1, 1'000'000));
  if (node["traffic_seeds"]) {
    m.traffic_seeds = static_cast<int>(rd.integer(node["traffic_seeds"], "traffic_seeds", 1, 1'000'000));
    if (m.traffic_seeds > m.runs) {
      rd.fail(node["traffic_seeds"], "traffic_seeds (" + std::to_string(m.traffic_seeds) + ") cannot exceed runs (" +
                                         std::to_string(m.runs) + ")");
    }
  }
}

void load_study(const YamlReader& rd, const YAML::Node& node, Scenario& s) {
  rd.expect_keys(node, "study", {"ablation"});
  const YAML::Node a = node["ablation"];
  if (!a) return;
  std::vector<std::string> known;
  std::string listed;
  for (const sensors::ErrorSource e : sensors::error_sources()) {
    known.emplace_back(sensors::error_source_name(e));
    listed += (listed.empty() ? "" : ", ") + known.back();
  }
  if (!a.IsSequence() || a.size() < 2) {
    rd.fail(a,
            "'ablation' must list at least two error sources, e.g. [turn_on, bias_instability, arw]; known: " + listed);
  }
  std::vector<sensors::ErrorSource>& out = s.study.ablation;
  for (const auto& item : a) {
    const std::string name = rd.text(item, "ablation");
    const std::optional<sensors::ErrorSource> e = sensors::error_source_named(name);
    if (!e) rd.unknown_key(item, name, "the error sources", known);
    if (std::find(out.begin(), out.end(), *e) != out.end()) {
      rd.fail(item, "'ablation' lists '" + name + "' twice");
    }
    out.push_back(*e);
  }
}

}  // namespace sumonav::scenarios::detail
