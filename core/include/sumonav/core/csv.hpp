#pragma once
// Numeric CSV records: a header row, comma-separated cells. Only the columns and rows a caller
// asks for are converted, so a log may carry text columns it does not use. Every problem is a
// DataError naming the file, the 0-based data row (and file line) and the column.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sumonav {

/// Half-open range of 0-based data rows [begin, end).
struct RowRange {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t size() const noexcept { return end - begin; }
};

/// A CSV file read into memory, converted on demand.
class CsvFile {
 public:
  /// Reads `path`. A UTF-8 byte order mark at the start of the file is skipped. Throws
  /// DataError if it cannot be opened, is empty, has an empty or duplicate header name, or a
  /// row whose number of cells differs from the header's.
  static CsvFile read(const std::string& path);

  const std::string& path() const noexcept { return path_; }
  const std::vector<std::string>& columns() const noexcept { return header_; }
  std::size_t rows() const noexcept { return rows_.size(); }

  /// Index of a column. Throws DataError naming the column and listing the available ones.
  std::size_t column_index(const std::string& name) const;

  /// All rows, or the given range checked against the file (DataError when empty or past the
  /// end).
  RowRange all_rows() const noexcept { return {0, rows_.size()}; }
  RowRange check_range(const RowRange& range) const;

  /// The raw text of one cell (0-based data row, column index from column_index()).
  const std::string& cell(std::size_t row, std::size_t column) const { return rows_.at(row).at(column); }

  /// The named columns over `range` as a (rows x columns) matrix. Throws DataError for a
  /// non-numeric, NaN or infinite cell, naming its row and column.
  Eigen::MatrixXd numeric(const std::vector<std::string>& names, const RowRange& range) const;

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<std::size_t> lines_;  // 1-based file line of each data row
};

/// Shortest text that reads back to exactly `value` ("nan"/"inf" are never produced for finite
/// values; non-finite values print as nan, inf, -inf).
std::string format_number(double value);

/// Splits one CSV line on commas and trims blanks and a trailing '\r' from every cell; a cell
/// that starts with a double quote is read as csv_quoted writes it (commas inside, "" for ").
std::vector<std::string> split_csv_line(const std::string& line);

/// A CSV field as RFC 4180 writes it: unchanged, or in double quotes (quotes doubled) when it
/// holds a comma, a double quote or a line break.
std::string csv_quoted(const std::string& text);

/// The number `text` spells in full (decimal or exponent form, as std::from_chars reads it; no
/// blanks, no trailing characters), or nullopt, also for nan and inf.
std::optional<double> parse_finite_number(std::string_view text);
/// The integer `text` spells in full, or nullopt (also out of range).
std::optional<long long> parse_integer(std::string_view text);

}  // namespace sumonav
