#include "sumonav/core/csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <system_error>

#include "sumonav/core/errors.hpp"

namespace sumonav {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

}  // namespace

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t first = line.find_first_not_of(" \t", start);
    if (first != std::string::npos && line[first] == '"') {
      // A quoted field (RFC 4180, as csv_quoted writes it): commas inside, quotes doubled.
      std::string cell;
      std::size_t i = first + 1;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            cell += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        cell += line[i++];
      }
      const std::size_t comma = line.find(',', i);
      cells.push_back(cell + trim(line.substr(i, comma == std::string::npos ? comma : comma - i)));
      if (comma == std::string::npos) break;
      start = comma + 1;
      continue;
    }
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? comma : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

CsvFile CsvFile::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path, "cannot open file (does it exist and is it readable?)");
  CsvFile csv;
  csv.path_ = path;
  std::string line;
  std::size_t line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    // A UTF-8 byte order mark (spreadsheets write one) is not part of the first column's name.
    if (line_no == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (trim(line).empty()) continue;
    std::vector<std::string> cells = split_csv_line(line);
    if (!have_header) {
      std::set<std::string> seen;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (cells[c].empty()) {
          throw DataError(path + " line " + std::to_string(line_no),
                          "header cell " + std::to_string(c + 1) + " is empty");
        }
        if (!seen.insert(cells[c]).second) {
          throw DataError(path + " line " + std::to_string(line_no),
                          "duplicate column name '" + cells[c] + "' in the header");
        }
      }
      csv.header_ = std::move(cells);
      have_header = true;
      continue;
    }
    if (cells.size() != csv.header_.size()) {
      throw DataError(path + " line " + std::to_string(line_no),
                      "data row " + std::to_string(csv.rows_.size()) + " has " + std::to_string(cells.size()) +
                          " cells, the header has " + std::to_string(csv.header_.size()));
    }
    csv.rows_.push_back(std::move(cells));
    csv.lines_.push_back(line_no);
  }
  if (!have_header) throw DataError(path, "file is empty: expected a header row");
  return csv;
}

std::size_t CsvFile::column_index(const std::string& name) const {
  for (std::size_t c = 0; c < header_.size(); ++c) {
    if (header_[c] == name) return c;
  }
  std::string available;
  for (const std::string& h : header_) available += (available.empty() ? "" : ", ") + h;
  throw DataError(path_, "no column '" + name + "'; available columns: " + available);
}

RowRange CsvFile::check_range(const RowRange& range) const {
  if (range.begin >= range.end) {
    throw DataError(path_, "row range " + std::to_string(range.begin) + ":" + std::to_string(range.end) + " is empty");
  }
  if (range.end > rows_.size()) {
    throw DataError(path_, "row range " + std::to_string(range.begin) + ":" + std::to_string(range.end) +
                               " goes past the last data row (the file has " + std::to_string(rows_.size()) +
                               " data rows, 0:" + std::to_string(rows_.size()) + ")");
  }
  return range;
}

Eigen::MatrixXd CsvFile::numeric(const std::vector<std::string>& names, const RowRange& range) const {
  check_range(range);
  std::vector<std::size_t> cols;
  cols.reserve(names.size());
  for (const std::string& n : names) cols.push_back(column_index(n));
  Eigen::MatrixXd out(static_cast<Eigen::Index>(range.size()), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t r = range.begin; r < range.end; ++r) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const std::string& cell = rows_[r][cols[k]];
      double value = 0.0;
      const char* first = cell.data();
      const char* last = cell.data() + cell.size();
      const auto [ptr, ec] = std::from_chars(first, last, value);
      const auto where = [&] {
        return path_ + " data row " + std::to_string(r) + " (line " + std::to_string(lines_[r]) + "), column '" +
               names[k] + "'";
      };
      if (cell.empty()) throw DataError(where(), "cell is empty; expected a number");
      if (ec != std::errc() || ptr != last) {
        throw DataError(where(), "'" + cell + "' is not a number");
      }
      if (!std::isfinite(value)) throw DataError(where(), "'" + cell + "' is not a finite number");
      out(static_cast<Eigen::Index>(r - range.begin), static_cast<Eigen::Index>(k)) = value;
    }
  }
  return out;
}

std::string format_number(double value) {
  std::array<char, 64> buf{};
  const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return ec == std::errc() ? std::string(buf.data(), ptr) : std::string("nan");
}

std::string csv_quoted(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::optional<double> parse_finite_number(std::string_view text) {
  double v = 0.0;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), last, v);
  if (text.empty() || ec != std::errc() || ptr != last || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> parse_integer(std::string_view text) {
  long long v = 0;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), last, v);
  if (text.empty() || ec != std::errc() || ptr != last) return std::nullopt;
  return v;
}

}  // namespace sumonav
