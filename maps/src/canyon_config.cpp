// Validation of a canyon configuration: every rule a later stage relies on, checked once here
// so that the generator itself can assume sane numbers.

#include <cmath>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/maps/canyon_generator.hpp"

namespace sumonav::maps {
namespace {

std::string num(double v) { return format_number(v); }

void require(bool ok, const std::string& option, const std::string& message) {
  if (!ok) throw ConfigError(option, message);
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

double min_street_width_m(int lanes_per_direction) {
  // Rounded to micrometres so that a width typed as the documented sum (e.g. 15.8 m for two
  // lanes) is accepted despite binary rounding of 3.2 and 1.5.
  const double w = 2.0 * lanes_per_direction * kLaneWidth_m + 2.0 * kMinSidewalkWidth_m;
  return std::round(w * 1e6) / 1e6;
}

void set_aspect_ratio(CanyonConfig& c, double ratio, std::optional<double> sd_m) {
  require(std::isfinite(ratio) && ratio > 0.0 && ratio <= kMaxAspectRatio, "--aspect-ratio",
          "building height over street width must be in (0, " + num(kMaxAspectRatio) + "], got " + num(ratio));
  require(finite_positive(c.street_width_m), "--street-width",
          "must be a positive length in metres, got " + num(c.street_width_m));
  const double mean = ratio * c.street_width_m;
  require(mean >= kMinBuildingHeight_m && mean <= 1000.0, "--aspect-ratio",
          num(ratio) + " x street width " + num(c.street_width_m) + " m gives a mean height of " + num(mean) +
              " m; it must be in [" + num(kMinBuildingHeight_m) + ", 1000] m");
  c.height_mean_m = mean;
  c.height_sd_m = sd_m ? *sd_m : kAspectSdFraction * mean;
}

int lots_per_side(const CanyonConfig& c) {
  // A side of B metres holds k lots of width w with k - 1 gaps g: B = k w + (k - 1) g, so the
  // k closest to lots of the target width L is round((B + g) / (L + g)).
  const double k = std::round((c.block_size_m + c.lot_gap_m) / (c.lot_target_m + c.lot_gap_m));
  return k < 1.0 ? 1 : static_cast<int>(k);
}

void validate(const CanyonConfig& c) {
  require(
      c.blocks_east >= 1 && c.blocks_east <= 100 && c.blocks_north >= 1 && c.blocks_north <= 100, "--blocks",
      "each of N and M must be in 1..100, got " + std::to_string(c.blocks_east) + "x" + std::to_string(c.blocks_north));
  require(finite_positive(c.block_size_m), "--block-size",
          "must be a positive length in metres, got " + num(c.block_size_m));
  require(finite_positive(c.street_width_m), "--street-width",
          "must be a positive length in metres, got " + num(c.street_width_m));
  require(c.lanes_per_direction >= 1 && c.lanes_per_direction <= 6, "--lanes",
          "lanes per direction must be in 1..6, got " + std::to_string(c.lanes_per_direction));
  const double w_min = min_street_width_m(c.lanes_per_direction);
  require(c.street_width_m >= w_min, "--street-width",
          num(c.street_width_m) + " m is too narrow for " + std::to_string(c.lanes_per_direction) +
              " lane(s) per direction: face to face it must hold 2 x " + std::to_string(c.lanes_per_direction) + " x " +
              num(kLaneWidth_m) + " m of lanes plus 2 x " + num(kMinSidewalkWidth_m) +
              " m of sidewalk = " + num(w_min) + " m");
  const double pitch = c.block_size_m + c.street_width_m;
  const double extent = pitch * static_cast<double>(c.blocks_east > c.blocks_north ? c.blocks_east : c.blocks_north);
  require(extent <= kMaxGridExtent_m, "--blocks",
          "the grid spans " + num(extent) + " m (blocks x (block size + street width)); at most " +
              num(kMaxGridExtent_m) + " m keeps the tangent-plane layout accurate");
  require(std::isfinite(c.height_mean_m) && c.height_mean_m >= kMinBuildingHeight_m && c.height_mean_m <= 1000.0,
          "--height-mean",
          "must be in [" + num(kMinBuildingHeight_m) +
              ", 1000] m (heights are drawn from a "
              "normal distribution truncated below at " +
              num(kMinBuildingHeight_m) + " m), got " + num(c.height_mean_m));
  require(std::isfinite(c.height_sd_m) && c.height_sd_m >= 0.0 && c.height_sd_m <= 1000.0, "--height-sd",
          "must be in [0, 1000] m, got " + num(c.height_sd_m));
  require(std::isfinite(c.origin.lat_rad) && std::abs(c.origin.lat_rad) <= units::deg_to_rad(80.0), "--origin",
          "latitude must be within +-80 deg (UTM projection), got " + num(units::rad_to_deg(c.origin.lat_rad)));
  require(std::isfinite(c.origin.lon_rad) && std::abs(c.origin.lon_rad) <= units::kPi, "--origin",
          "longitude must be within +-180 deg, got " + num(units::rad_to_deg(c.origin.lon_rad)));
  require(std::isfinite(c.speed_limit_mps) && c.speed_limit_mps > 0.0 && c.speed_limit_mps <= 200.0 / 3.6,
          "--speed-kmh", "must be in (0, 200] km/h, got " + num(c.speed_limit_mps * 3.6));
  require(c.equipped_vehicles >= 0 && c.equipped_vehicles <= 10000, "--vehicles",
          "must be in 0..10000, got " + std::to_string(c.equipped_vehicles));
  require(c.background_vehicles >= 0 && c.background_vehicles <= 100000, "--background",
          "must be in 0..100000, got " + std::to_string(c.background_vehicles));
  require(std::isfinite(c.duration_s) && c.duration_s >= 1.0 && c.duration_s <= 86400.0, "--duration",
          "must be in [1, 86400] s, got " + num(c.duration_s));
  require(std::isfinite(c.equipped_drive_s) && c.equipped_drive_s >= 0.0 && c.equipped_drive_s < c.duration_s,
          "--equipped-drive",
          "must be 0 (the whole scenario) or in (0, --duration " + num(c.duration_s) + ") s, got " +
              num(c.equipped_drive_s));
  if (c.equipped_drive_s > 0.0 && c.equipped_vehicles > 0) {
    const std::int64_t window_ds = equipped_window_ds(c);
    require(window_ds >= c.equipped_vehicles, "--equipped-drive",
            "leaves " + num(static_cast<double>(window_ds) / 10.0) + " s (--duration - --equipped-drive) for " +
                std::to_string(c.equipped_vehicles) + " equipped departures; they need at least 0.1 s each");
  }
  require(finite_positive(c.lot_target_m), "lot target", "must be positive, got " + num(c.lot_target_m));
  require(std::isfinite(c.lot_gap_m) && c.lot_gap_m >= 0.0, "lot gap", "must be >= 0, got " + num(c.lot_gap_m));
  const int k = lots_per_side(c);
  const double lot = (c.block_size_m - (k - 1) * c.lot_gap_m) / k;
  require(lot > 0.0, "--block-size", "lots of " + num(lot) + " m do not fit; block size " + num(c.block_size_m) + " m");
}

}  // namespace sumonav::maps
