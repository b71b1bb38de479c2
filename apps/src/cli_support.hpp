#pragma once
// Helpers shared by the sumonav subcommands: argument parsing and the usage error type.

#include <cstdint>
#include <cxxopts.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav::cli {

/// Bad command-line usage; exit code 2, message followed by a pointer to --help.
class UsageError : public Error {
 public:
  UsageError(const std::string& command, const std::string& message) : Error(message), command_(command) {}
  const std::string& command() const noexcept { return command_; }

 private:
  std::string command_;
};

/// Parses a subcommand's arguments (args[0] is the subcommand path, e.g. "sumonav pci fit").
/// Throws UsageError for unknown options, missing values and stray positional arguments.
cxxopts::ParseResult parse(cxxopts::Options& options, const std::vector<std::string>& args);

/// The value of a required option, or UsageError naming it.
std::string required(const cxxopts::ParseResult& r, const std::string& name, const std::string& command);

/// The value of a required positional argument (declared as option `name`), or UsageError
/// naming it as `shown` (e.g. "SCENARIO"), as the command's usage line does.
std::string required_argument(const cxxopts::ParseResult& r, const std::string& name, const std::string& shown,
                              const std::string& command);

/// Parses "A:B" (0-based data rows, half-open; either side may be empty: "A:" to the end,
/// ":B" from the start) against a file with `rows` data rows. Throws ConfigError naming
/// --rows.
RowRange parse_row_range(const std::string& text, std::size_t rows);

/// Splits "a,b,c" into names; throws UsageError for an empty or a repeated name.
std::vector<std::string> parse_name_list(const std::string& text, const std::string& option,
                                         const std::string& command);

/// An integer option value within [lo, hi]; throws ConfigError naming the option.
long long int_in_range(const cxxopts::ParseResult& r, const std::string& name, long long lo, long long hi);

/// Prints each of `lines` to stderr as "warning: <line>" (warnings are not progress: --quiet
/// keeps them).
void print_warnings(const std::vector<std::string>& lines);

/// Current UTC time as "YYYYMMDDTHHMMSSZ", for default output folder names.
std::string utc_timestamp();

}  // namespace sumonav::cli

namespace sumonav::cli {
/// A floating-point option value within [lo, hi]; throws ConfigError naming the option.
double double_in_range(const cxxopts::ParseResult& r, const std::string& name, double lo, double hi);
}  // namespace sumonav::cli
