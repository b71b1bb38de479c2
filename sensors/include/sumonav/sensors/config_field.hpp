#pragma once
// A generic, table-driven view of a plain config struct, so that a scenario loader can override
// any field by name without knowing the struct: list the keys (for "did you mean"), convert a
// number from the user's unit to SI, range-check it, set it, and read the resolved value back
// (in user units) for the run manifest. Units are converted here, once, at the boundary.

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sumonav/core/errors.hpp"

namespace sumonav::sensors {

/// One overridable field of a config struct `Config`.
template <class Config>
struct ConfigField {
  std::string key;                              ///< dotted key as written in a scenario, e.g. "gyro.arw_deg_rt_h"
  std::string unit;                             ///< user unit, e.g. "deg/sqrt(h)"; "1" for a plain number
  double to_si = 1.0;                           ///< SI value = user value * to_si
  double min_user = 0.0;                        ///< smallest accepted user value (inclusive)
  double max_user = 0.0;                        ///< largest accepted user value (inclusive)
  bool integer = false;                         ///< the user value must be a whole number
  std::function<double(const Config&)> get_si;  ///< reads the field, in SI
  std::function<void(Config&, double)> set_si;  ///< writes the field, in SI
  std::string doc;                              ///< one line: what the field is physically
};

/// A table row for the number that `ref` reaches in a Config (`ref` is any callable
/// double&(Config&) or int&(Config&), e.g. a captureless lambda returning c.gyro.range). An int
/// field takes whole numbers only. Reading goes through a copy, so the getter never needs a
/// mutable config.
template <class Config, class Ref>
ConfigField<Config> make_field(std::string key, std::string unit, double to_si, double min_user, double max_user,
                               Ref ref, std::string doc) {
  using Value = std::remove_cvref_t<decltype(ref(std::declval<Config&>()))>;
  static_assert(std::is_same_v<Value, double> || std::is_same_v<Value, int>, "a field is a double or an int");
  ConfigField<Config> f;
  f.key = std::move(key);
  f.unit = std::move(unit);
  f.to_si = to_si;
  f.min_user = min_user;
  f.max_user = max_user;
  f.integer = std::is_same_v<Value, int>;
  f.get_si = [ref](const Config& c) {
    Config copy = c;
    return static_cast<double>(ref(copy));
  };
  f.set_si = [ref](Config& c, double v) { ref(c) = static_cast<Value>(v); };
  f.doc = std::move(doc);
  return f;
}

/// Sets `field` of `config` from a user-unit value, after checking that it is finite, a whole
/// number where required, and inside [min_user, max_user]. Throws ConfigError(where, ...)
/// naming the key, the value and the accepted range.
template <class Config>
void set_user_value(const ConfigField<Config>& field, Config& config, double user_value, const std::string& where);

/// The field's current value in user units (for manifests and error messages).
template <class Config>
double get_user_value(const ConfigField<Config>& field, const Config& config) {
  return field.get_si(config) / field.to_si;
}

/// The field with this key, or nullptr when no field has it.
template <class Config>
const ConfigField<Config>* find_field(const std::vector<ConfigField<Config>>& fields, const std::string& key) {
  for (const ConfigField<Config>& f : fields) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

/// Throws ConfigError unless `user_value` is acceptable for `field` (see set_user_value).
void check_user_value(const std::string& key, const std::string& unit, double min_user, double max_user, bool integer,
                      double user_value, const std::string& where);

template <class Config>
void set_user_value(const ConfigField<Config>& field, Config& config, double user_value, const std::string& where) {
  check_user_value(field.key, field.unit, field.min_user, field.max_user, field.integer, user_value, where);
  field.set_si(config, user_value * field.to_si);
}

}  // namespace sumonav::sensors
