#include "sumonav/results/tracks_geojson.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"

namespace sumonav::results {

namespace {

void append_fixed7(std::string& out, double v) {
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, 7);
  out.append(buf.data(), res.ptr);
}

void append_position(std::string& out, const TrackPoint& p) {
  out += '[';
  append_fixed7(out, p.lon_deg);
  out += ',';
  append_fixed7(out, p.lat_deg);
  out += ']';
}

void check_point(const Track& track, const TrackPoint& p) {
  if (!std::isfinite(p.lat_deg) || !std::isfinite(p.lon_deg)) {
    throw DataError(
        "track of vehicle '" + track.vehicle + "' (" + track.method + ") at t = " + format_number(p.t_s) + " s",
        "latitude/longitude is not finite (" + format_number(p.lat_deg) + ", " + format_number(p.lon_deg) + ")");
  }
}

// `first` is the segment's own first point; `lead` (or -1) the shared point before it.
void append_feature(std::string& out, bool& comma, const Track& track, const nlohmann::json& base, std::ptrdiff_t lead,
                    std::size_t first, std::size_t end) {
  const std::vector<TrackPoint>& pts = track.points;
  nlohmann::json props = base;
  props["outage"] = pts[first].outage;
  props["in_outage"] = pts[first].outage != 0;
  props["start_s"] = pts[first].t_s;
  props["end_s"] = pts[end - 1].t_s;
  const std::size_t begin = lead >= 0 ? static_cast<std::size_t>(lead) : first;
  const bool single = end - begin == 1;
  if (comma) out += ',';
  comma = true;
  out += R"({"type":"Feature","geometry":{"type":")";
  out += single ? "Point" : "LineString";
  out += R"(","coordinates":)";
  if (single) {
    append_position(out, pts[begin]);
  } else {
    out += '[';
    for (std::size_t i = begin; i < end; ++i) {
      if (i > begin) out += ',';
      append_position(out, pts[i]);
    }
    out += ']';
  }
  out += R"(},"properties":)";
  out += props.dump();
  out += '}';
}

}  // namespace

std::string tracks_geojson(const RunResults& run) {
  std::string out = R"({"type":"FeatureCollection","features":[)";
  bool comma = false;
  for (const Track& track : run.tracks) {
    for (const TrackPoint& p : track.points) check_point(track, p);
    const bool truth = track.method == "truth";
    const nlohmann::json base = {
        {"vehicle", track.vehicle},
        {"scheme", truth || track.scheme.empty() ? nlohmann::json(nullptr) : nlohmann::json(track.scheme)},
        {"method", track.method},
        {"visible_sats",
         truth || track.visible_sats < 0 ? nlohmann::json(nullptr) : nlohmann::json(track.visible_sats)}};
    std::size_t first = 0;
    std::ptrdiff_t lead = -1;
    for (std::size_t i = 1; i <= track.points.size(); ++i) {
      if (i < track.points.size() && track.points[i].outage == track.points[first].outage) continue;
      append_feature(out, comma, track, base, lead, first, i);
      lead = static_cast<std::ptrdiff_t>(i) - 1;
      first = i;
    }
  }
  out += "]}\n";
  return out;
}

}  // namespace sumonav::results
