#include "sumonav/sensors/config_field.hpp"

#include <cmath>
#include <sstream>

namespace sumonav::sensors {

void check_user_value(const std::string& key, const std::string& unit, double min_user, double max_user, bool integer,
                      double user_value, const std::string& where) {
  std::ostringstream msg;
  msg.precision(10);
  if (!std::isfinite(user_value)) {
    msg << key << " must be a finite number, got " << user_value;
    throw ConfigError(where, msg.str());
  }
  if (integer && std::floor(user_value) != user_value) {
    msg << key << " must be a whole number, got " << user_value;
    throw ConfigError(where, msg.str());
  }
  if (user_value < min_user || user_value > max_user) {
    msg << key << " = " << user_value << " " << unit << " is outside [" << min_user << ", " << max_user << "] " << unit;
    throw ConfigError(where, msg.str());
  }
}

}  // namespace sumonav::sensors
