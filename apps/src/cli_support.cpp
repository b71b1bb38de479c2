#include "cli_support.hpp"

#include <set>

#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>
#include <optional>

namespace sumonav::cli {

cxxopts::ParseResult parse(cxxopts::Options& options, const std::vector<std::string>& args) {
  std::vector<const char*> argv;
  argv.reserve(args.size());
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    options.allow_unrecognised_options();
    cxxopts::ParseResult result = options.parse(static_cast<int>(argv.size()), argv.data());
    if (!result.unmatched().empty()) {
      throw UsageError(args[0], "unexpected argument '" + result.unmatched().front() + "'");
    }
    return result;
  } catch (const cxxopts::exceptions::exception& e) {
    throw UsageError(args[0], e.what());
  }
}

void print_warnings(const std::vector<std::string>& lines) {
  for (const std::string& line : lines) std::cerr << "warning: " << line << "\n";
}

std::string required(const cxxopts::ParseResult& r, const std::string& name, const std::string& command) {
  if (r.count(name) == 0) throw UsageError(command, "missing required option --" + name);
  return r[name].as<std::string>();
}

std::string required_argument(const cxxopts::ParseResult& r, const std::string& name, const std::string& shown,
                              const std::string& command) {
  if (r.count(name) == 0) throw UsageError(command, "missing the " + shown + " argument: " + command + " " + shown);
  return r[name].as<std::string>();
}

namespace {

std::optional<std::size_t> parse_index(const std::string& s) {
  std::size_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

RowRange parse_row_range(const std::string& text, std::size_t rows) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    throw ConfigError("--rows", "expected A:B (0-based data rows, B excluded), got '" + text + "'");
  }
  const std::string a = text.substr(0, colon);
  const std::string b = text.substr(colon + 1);
  const std::optional<std::size_t> begin = a.empty() ? std::optional<std::size_t>(0) : parse_index(a);
  const std::optional<std::size_t> end = b.empty() ? std::optional<std::size_t>(rows) : parse_index(b);
  if (!begin || !end) {
    throw ConfigError("--rows", "expected A:B with non-negative integers, got '" + text + "'");
  }
  if (*begin >= *end) throw ConfigError("--rows", "row range '" + text + "' is empty");
  if (*end > rows) {
    throw ConfigError("--rows", "row range '" + text + "' goes past the last data row (the file has " +
                                    std::to_string(rows) + " data rows)");
  }
  return {*begin, *end};
}

std::vector<std::string> parse_name_list(const std::string& text, const std::string& option,
                                         const std::string& command) {
  std::vector<std::string> names = split_csv_line(text);
  std::set<std::string> seen;
  for (const std::string& n : names) {
    if (n.empty()) throw UsageError(command, "--" + option + " has an empty name in '" + text + "'");
    if (!seen.insert(n).second) throw UsageError(command, "--" + option + " names '" + n + "' twice in '" + text + "'");
  }
  return names;
}

long long int_in_range(const cxxopts::ParseResult& r, const std::string& name, long long lo, long long hi) {
  const std::string text = r[name].as<std::string>();
  const std::optional<long long> parsed = parse_integer(text);
  if (!parsed) {
    // Digits that do not fit a 64-bit integer are an integer out of range, not a non-integer.
    const std::size_t first = !text.empty() && (text[0] == '+' || text[0] == '-') ? 1 : 0;
    if (text.size() > first && text.find_first_not_of("0123456789", first) == std::string::npos) {
      throw ConfigError("--" + name, "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + text);
    }
    throw ConfigError("--" + name, "expected an integer, got '" + text + "'");
  }
  const long long v = *parsed;
  if (v < lo || v > hi) {
    throw ConfigError("--" + name, "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + text);
  }
  return v;
}

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
  return buf;
}

}  // namespace sumonav::cli

namespace sumonav::cli {
double double_in_range(const cxxopts::ParseResult& r, const std::string& name, double lo, double hi) {
  const std::string text = r[name].as<std::string>();
  const std::optional<double> parsed = parse_finite_number(text);
  const double v = parsed.value_or(std::nan(""));
  if (!(v >= lo && v <= hi)) {
    throw ConfigError(
        "--" + name, "expected a number in [" + format_number(lo) + ", " + format_number(hi) + "], got '" + text + "'");
  }
  return v;
}
}  // namespace sumonav::cli
