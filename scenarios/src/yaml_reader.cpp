#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"

namespace sumonav::scenarios::detail {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1);
  std::vector<std::size_t> cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string YamlReader::where(const YAML::Node& node) const {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return file_;
  return file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void YamlReader::fail(const YAML::Node& node, const std::string& message) const {
  throw ConfigError(where(node), message);
}

void YamlReader::expect_keys(const YAML::Node& map, const std::string& what,
                             const std::vector<std::string>& allowed) const {
  if (!map.IsMap()) fail(map, what + " must be a mapping of keys to values");
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    unknown_key(kv.first, key, what, allowed);
  }
}

void YamlReader::unknown_key(const YAML::Node& key_node, const std::string& key, const std::string& what,
                             const std::vector<std::string>& allowed) const {
  std::string best;
  std::size_t best_d = 1000;
  for (const std::string& a : allowed) {
    const std::size_t d = edit_distance(key, a);
    if (d < best_d) {
      best_d = d;
      best = a;
    }
  }
  std::string msg = "unknown key '" + key + "' in " + what;
  if (best_d <= std::max<std::size_t>(2, key.size() / 2)) msg += "; did you mean '" + best + "'?";
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key_node, msg + " (known keys: " + list + ")");
}

double YamlReader::number(const YAML::Node& node, const std::string& key, double lo, double hi) const {
  double v = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v) || !std::isfinite(v)) {
    fail(node, "'" + key + "' must be a number, got '" + (node.IsScalar() ? node.Scalar() : "a collection") + "'");
  }
  if (v < lo || v > hi) {
    fail(node, "'" + key + "' must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " + node.Scalar());
  }
  return v;
}

long long YamlReader::integer(const YAML::Node& node, const std::string& key, long long lo, long long hi) const {
  if (!node.IsScalar()) fail(node, "'" + key + "' must be an integer, got a collection");
  // Decimal only: yaml-cpp reads YAML 1.1, where 010 is octal 8 and 0x2A hexadecimal.
  const std::string& t = node.Scalar();
  const std::size_t digits = (!t.empty() && (t[0] == '+' || t[0] == '-')) ? 1 : 0;
  const bool decimal = t.size() > digits && t.find_first_not_of("0123456789", digits) == std::string::npos;
  if (!decimal) fail(node, "'" + key + "' must be a decimal integer, got '" + t + "'");
  if (t.size() > digits + 1 && t[digits] == '0') {
    fail(node, "'" + key + "' must be a decimal integer without leading zeros, got '" + t +
                   "' (YAML 1.1 reads a leading 0 as octal)");
  }
  long long v = 0;
  if (!YAML::convert<long long>::decode(node, v)) {
    fail(node, "'" + key + "' must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + t);
  }
  if (v < lo || v > hi) {
    fail(node, "'" + key + "' must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + node.Scalar());
  }
  return v;
}

std::string YamlReader::text(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar() || node.Scalar().empty()) fail(node, "'" + key + "' must be a non-empty string");
  return node.Scalar();
}

std::vector<std::string> YamlReader::text_list(const YAML::Node& node, const std::string& key) const {
  if (node.IsScalar()) return {text(node, key)};
  if (!node.IsSequence()) fail(node, "'" + key + "' must be a string or a list of strings");
  std::vector<std::string> out;
  for (const auto& item : node) out.push_back(text(item, key));
  return out;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& key) const {
  bool v = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v)) {
    fail(node, "'" + key + "' must be true or false, got '" + (node.IsScalar() ? node.Scalar() : "a collection") + "'");
  }
  return v;
}

std::vector<long long> YamlReader::integer_list(const YAML::Node& node, const std::string& key, long long lo,
                                                long long hi) const {
  if (node.IsScalar()) return {integer(node, key, lo, hi)};
  if (!node.IsSequence() || node.size() == 0)
    fail(node, "'" + key + "' must be an integer or a non-empty list of integers");
  std::vector<long long> out;
  for (const auto& item : node) out.push_back(integer(item, key, lo, hi));
  return out;
}

std::string YamlReader::resolved_path(const YAML::Node& node, const std::string& key) const {
  std::filesystem::path p(text(node, key));
  if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
  return p.lexically_normal().string();
}

std::string YamlReader::existing_path(const YAML::Node& node, const std::string& key) const {
  const std::string value = text(node, key);
  std::filesystem::path p(value);
  if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    fail(node, "'" + key + "': file '" + value + "' (" + p.string() + ") does not exist");
  }
  return p.string();
}

}  // namespace sumonav::scenarios::detail
