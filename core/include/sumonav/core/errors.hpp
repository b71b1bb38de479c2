#pragma once
// Typed errors thrown by library code. Library code never prints or exits: it throws one of
// these and apps/ maps them to exit codes (ConfigError and DataError are bad input, exit 2;
// any other Error is a runtime failure, exit 1).

#include <stdexcept>
#include <string>

namespace sumonav {

/// Base of every error the project throws on purpose.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A configuration value is invalid. `where` names its origin, e.g. "scenario.yaml:12:5" or
/// "--memory"; the message is prefixed with it.
class ConfigError : public Error {
 public:
  ConfigError(const std::string& where, const std::string& message)
      : Error(where.empty() ? message : where + ": " + message), where_(where) {}
  const std::string& where() const noexcept { return where_; }

 private:
  std::string where_;
};

/// Input data is unusable (a non-numeric cell, NaN, a record too short, ...). `where` names
/// the offending place, e.g. "drive.csv row 17 column 'gyro_z'"; the message carries the value.
class DataError : public Error {
 public:
  DataError(const std::string& where, const std::string& message)
      : Error(where.empty() ? message : where + ": " + message), where_(where) {}
  const std::string& where() const noexcept { return where_; }

 private:
  std::string where_;
};

}  // namespace sumonav
