#include "sumonav/sim/route_validation.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/maps/net_projection.hpp"

namespace sumonav::sim {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool non_finite_word(const std::string& value) {
  const std::string v = lower(value);
  return v == "nan" || v == "-nan" || v == "inf" || v == "-inf" || v == "+inf" || v == "infinity" || v == "-infinity";
}

}  // namespace

void validate_route_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataError(path, "cannot open route file (does it exist and is it readable?)");
  std::string line;
  int line_no = 0;
  double last_depart = -1e300;
  std::string last_id;
  bool in_comment = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = path + ":" + std::to_string(line_no);
    // What SUMO reads: the line without XML comments (which may span lines).
    std::string kept;
    for (std::size_t i = 0; i < line.size();) {
      if (in_comment) {
        const std::size_t close = line.find("-->", i);
        if (close == std::string::npos) break;
        in_comment = false;
        i = close + 3;
      } else {
        const std::size_t open = line.find("<!--", i);
        kept += line.substr(i, open == std::string::npos ? std::string::npos : open - i);
        if (open == std::string::npos) break;
        in_comment = true;
        i = open + 4;
      }
    }
    line = kept;
    // Every attribute value on the line.
    for (std::size_t q = line.find("=\""); q != std::string::npos; q = line.find("=\"", q + 2)) {
      const std::size_t end = line.find('"', q + 2);
      if (end == std::string::npos) break;
      const std::string value = line.substr(q + 2, end - q - 2);
      if (non_finite_word(value)) {
        std::size_t name_start = line.rfind(' ', q);
        name_start = name_start == std::string::npos ? 0 : name_start + 1;
        throw DataError(where, "attribute '" + line.substr(name_start, q - name_start) + "' is '" + value +
                                   "': SUMO would abort on a non-finite value");
      }
    }
    for (const char* tag : {"vehicle", "trip", "person", "flow"}) {
      const std::string open = std::string("<") + tag + " ";
      if (line.find(open) == std::string::npos) continue;
      const std::string key = std::string(tag) == "flow" ? "begin" : "depart";
      const auto value = maps::xml_attribute(line, tag, key);
      const auto id = maps::xml_attribute(line, tag, "id");
      if (!value) continue;
      double t = 0.0;
      const auto [ptr, ec] = std::from_chars(value->data(), value->data() + value->size(), t);
      if (ec != std::errc() || ptr != value->data() + value->size()) continue;  // "triggered", ...
      if (t < last_depart) {
        throw DataError(where, std::string(tag) + " '" + id.value_or("?") + "' departs at " + *value + " s, before '" +
                                   last_id +
                                   "' listed above it: SUMO needs route files "
                                   "sorted by departure time and would drop it with only a warning");
      }
      last_depart = t;
      last_id = id.value_or("?");
    }
  }
}

std::vector<std::string> route_files_of_sumocfg(const std::string& sumocfg_path) {
  const std::string text = read_file(sumocfg_path);
  const auto value = maps::xml_attribute(text, "route-files", "value");
  std::vector<std::string> out;
  if (!value) return out;
  std::size_t start = 0;
  while (start <= value->size()) {
    const std::size_t comma = value->find(',', start);
    std::string item = value->substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) {
      const std::filesystem::path p(item);
      out.push_back(p.is_absolute()
                        ? p.string()
                        : (std::filesystem::path(sumocfg_path).parent_path() / p).lexically_normal().string());
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace sumonav::sim
