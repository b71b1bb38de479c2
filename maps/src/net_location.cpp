// Reading a SUMO net's <location> element. A full XML parser is not needed: netconvert writes
// the element on one line with double-quoted attributes, and this only locates four of them.

#include "sumonav/maps/net_location.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav::maps {
namespace {

std::string attribute(const std::string& element, const std::string& name, const std::string& where) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = element.find(key);
  if (at == std::string::npos) {
    throw DataError(where, "<location> has no " + name + " attribute");
  }
  const std::size_t begin = at + key.size();
  const std::size_t end = element.find('"', begin);
  if (end == std::string::npos) throw DataError(where, "<location> attribute " + name + " is not closed");
  return element.substr(begin, end - begin);
}

template <std::size_t N>
std::array<double, N> numbers(const std::string& text, const std::string& name, const std::string& where) {
  std::array<double, N> out{};
  const char* p = text.data();
  const char* const end = text.data() + text.size();
  for (std::size_t k = 0; k < N; ++k) {
    const auto [ptr, ec] = std::from_chars(p, end, out[k]);
    const bool last = k + 1 == N;
    if (ec != std::errc() || !std::isfinite(out[k]) || (last ? ptr != end : (ptr == end || *ptr != ','))) {
      throw DataError(
          where, "<location> " + name + "=\"" + text + "\" is not " + std::to_string(N) + " comma-separated numbers");
    }
    p = last ? ptr : ptr + 1;
  }
  return out;
}

}  // namespace

NetLocation parse_net_location(const std::string& net_xml, const std::string& where) {
  const std::size_t at = net_xml.find("<location ");
  if (at == std::string::npos) throw DataError(where, "no <location> element (net is not geo-referenced)");
  const std::size_t close = net_xml.find('>', at);
  if (close == std::string::npos) throw DataError(where, "<location> element is not closed");
  const std::string element = net_xml.substr(at, close - at);
  NetLocation loc;
  const auto offset = numbers<2>(attribute(element, "netOffset", where), "netOffset", where);
  loc.net_offset_x_m = offset[0];
  loc.net_offset_y_m = offset[1];
  loc.conv_boundary_m = numbers<4>(attribute(element, "convBoundary", where), "convBoundary", where);
  loc.orig_boundary_deg = numbers<4>(attribute(element, "origBoundary", where), "origBoundary", where);
  loc.proj_parameter = attribute(element, "projParameter", where);
  if (loc.proj_parameter.find("+proj=utm") != std::string::npos) {
    const std::size_t z = loc.proj_parameter.find("+zone=");
    if (z != std::string::npos) {
      const char* b = loc.proj_parameter.data() + z + 6;
      const char* e = loc.proj_parameter.data() + loc.proj_parameter.size();
      int zone = 0;
      const auto [ptr, ec] = std::from_chars(b, e, zone);
      if (ec == std::errc() && ptr != b && zone >= 1 && zone <= 60) loc.utm_zone = zone;
    }
  }
  return loc;
}

NetLocation read_net_location(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw DataError(path, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path, "cannot open file (does it exist and is it readable?)");
  const std::string key = "<location ";
  // Before the element: the last key.size() - 1 bytes read (a key split between two chunks);
  // once found: the text from the element's '<' on, until its '>' has been read.
  std::string window;
  bool found = false;
  std::size_t unsearched = 0;  // where the search for the element's '>' goes on
  std::string chunk(kReadChunkBytes, '\0');
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
    window.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (!found) {
      const std::size_t at = window.find(key);
      if (at == std::string::npos) {
        window.erase(0, window.size() - std::min(window.size(), key.size() - 1));
        continue;
      }
      window.erase(0, at);
      found = true;
    }
    if (window.find('>', unsearched) != std::string::npos) break;
    unsearched = window.size();
  }
  if (in.bad()) throw DataError(path, "cannot read file (an input/output error)");
  // Not found, or not closed before the end: the parser's own messages.
  return parse_net_location(found ? window : std::string(), path);
}

void check_utm_location(const NetLocation& loc, double lon_min_deg, double lat_min_deg, double lon_max_deg,
                        double lat_max_deg, double tolerance_deg, const std::string& where) {
  if (loc.utm_zone == 0) {
    throw DataError(where, "projection '" + loc.proj_parameter + "' is not UTM with a zone");
  }
  const auto& b = loc.orig_boundary_deg;
  const auto near = [tolerance_deg](double a, double e) { return std::abs(a - e) <= tolerance_deg; };
  const bool matches =
      near(b[0], lon_min_deg) && near(b[1], lat_min_deg) && near(b[2], lon_max_deg) && near(b[3], lat_max_deg);
  if (!matches) {
    throw DataError(where, "origBoundary " + format_number(b[0]) + "," + format_number(b[1]) + "," +
                               format_number(b[2]) + "," + format_number(b[3]) +
                               " does not match the extent of the generated nodes " + format_number(lon_min_deg) + "," +
                               format_number(lat_min_deg) + "," + format_number(lon_max_deg) + "," +
                               format_number(lat_max_deg) +
                               " (lon,lat deg): netconvert did not read them as geo-coordinates");
  }
}

}  // namespace sumonav::maps
