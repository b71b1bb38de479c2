#pragma once
// A scenario file read as strict YAML (internal to the loader): yaml-cpp reads YAML 1.1 and is
// lenient where a scenario must not be, so the text is screened first, by the parser's own
// events: one document of at most kMaxYamlBytes, no NUL byte, no key given twice in a mapping
// (yaml-cpp keeps the first and drops the rest silently), only plain scalar keys, and aliases
// expanding to at most kMaxYamlNodes nodes (an alias bomb fits in a few lines).

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace sumonav::scenarios::detail {

inline constexpr std::size_t kMaxYamlBytes = 4u << 20;  ///< 4 MiB
inline constexpr long long kMaxYamlNodes = 1000000;     ///< nodes after alias expansion

/// Reads `path` and returns its one document. Throws ConfigError naming path:line:column and
/// what is wrong (a duplicate key with the first one's position too).
YAML::Node load_strict_yaml(const std::string& path);

}  // namespace sumonav::scenarios::detail
