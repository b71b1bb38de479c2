#pragma once
// Typed access to a YAML document with file:line:column in every error (internal to the
// scenario loader).

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace sumonav::scenarios::detail {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  /// "file:line:column" of a node (1-based).
  std::string where(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;

  /// Checks that `map` is a mapping with only `allowed` keys; an unknown key fails with the
  /// closest allowed one.
  void expect_keys(const YAML::Node& map, const std::string& what, const std::vector<std::string>& allowed) const;
  /// Fails at `key_node`: `key` is not one of `allowed` in `what`, with the closest one.
  [[noreturn]] void unknown_key(const YAML::Node& key_node, const std::string& key, const std::string& what,
                                const std::vector<std::string>& allowed) const;

  double number(const YAML::Node& node, const std::string& key, double lo, double hi) const;
  long long integer(const YAML::Node& node, const std::string& key, long long lo, long long hi) const;
  std::string text(const YAML::Node& node, const std::string& key) const;
  std::vector<std::string> text_list(const YAML::Node& node, const std::string& key) const;
  /// true/false (also yes/no, on/off as YAML 1.1 spells them).
  bool boolean(const YAML::Node& node, const std::string& key) const;
  /// One integer or a list of integers, each in [lo, hi]; a list must be non-empty.
  std::vector<long long> integer_list(const YAML::Node& node, const std::string& key, long long lo, long long hi) const;
  /// A path relative to the YAML file's folder, which must exist.
  std::string existing_path(const YAML::Node& node, const std::string& key) const;
  /// A path relative to the YAML file's folder that need not exist (an output folder).
  std::string resolved_path(const YAML::Node& node, const std::string& key) const;

  const std::string& file() const noexcept { return file_; }

 private:
  std::string file_;
};

/// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace sumonav::scenarios::detail
