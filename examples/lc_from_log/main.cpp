// lc_from_log: sumonav's loosely coupled 2D RISS/GNSS Kalman filter on a drive log, from a
// program of your own built against the installed libraries (README.md).
//
//   lc_from_log IMU_CSV ODO_CSV GNSS_FIX_CSV
//
// The logs are in the formats `sumonav sensors` writes (docs/formats.md "Sensor files"); a
// real drive converted to them works the same. The filter starts at the first valid fix with
// a GNSS velocity above 3 m/s (its azimuth comes from that velocity). Invalid fixes are GNSS
// outages: the filter coasts on the IMU and odometer, and at the first valid fix after each
// outage the program prints how far the filter is from it (the drift the outage caused).
// Exit codes as the sumonav CLI's: 0 ok, 1 runtime failure, 2 bad input or usage.

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/nav/lc2d_filter.hpp"
#include "sumonav/sensors/sensor_log_reader.hpp"

namespace {

constexpr double kStartSpeedMps = 3.0;

// Horizontal distance [m] between two geodetic points (ENU at `b`).
double horizontal_distance_m(const sumonav::Geodetic& a, const sumonav::Geodetic& b) {
  const Eigen::Vector3d d = sumonav::LocalEnuFrame(b).to_enu(a);
  return std::hypot(d.x(), d.y());
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
}

int run(const std::string& imu_path, const std::string& odo_path, const std::string& fix_path) {
  const sumonav::sensors::ImuLog imu = sumonav::sensors::read_imu_log(imu_path);
  const sumonav::sensors::OdoLog odo = sumonav::sensors::read_odo_log(odo_path);
  const sumonav::sensors::FixLog fixes = sumonav::sensors::read_fix_log(fix_path);
  print_warnings(imu.warnings);
  print_warnings(odo.warnings);
  print_warnings(fixes.warnings);
  std::printf("read %zu IMU samples, %zu odometer samples, %zu GNSS fixes\n", imu.samples.size(), odo.samples.size(),
              fixes.fixes.size());

  sumonav::nav::Lc2dFilter filter{sumonav::nav::Lc2dConfig{}};
  std::optional<sumonav::OdoSample> odo_before_start;
  double outage_start_s = std::numeric_limits<double>::quiet_NaN();
  std::size_t next_odo = 0;
  std::size_t next_fix = 0;
  // Time order as the filter requires: an odometer sample before the IMU sample of the same
  // time, a fix after the IMU sample it falls on.
  for (const sumonav::ImuSample& m : imu.samples) {
    for (; next_odo < odo.samples.size() && odo.samples[next_odo].t_s <= m.t_s; ++next_odo) {
      if (filter.initialized()) {
        filter.on_odometer(odo.samples[next_odo]);
      } else {
        odo_before_start = odo.samples[next_odo];
      }
    }
    if (filter.initialized()) filter.on_imu(m);
    for (; next_fix < fixes.fixes.size() && fixes.fixes[next_fix].t_s <= m.t_s + 1e-6; ++next_fix) {
      const sumonav::sensors::TimedFix& f = fixes.fixes[next_fix];
      const double speed_mps = std::hypot(f.fix.v_enu.x(), f.fix.v_enu.y());
      if (!filter.initialized()) {
        if (!f.fix.valid || !f.fix.velocity_valid || speed_mps < kStartSpeedMps) continue;
        sumonav::NavSolution start;
        start.t_s = f.t_s;
        start.position = f.fix.position;
        start.v_enu = f.fix.v_enu;
        start.azimuth_rad = std::atan2(f.fix.v_enu.x(), f.fix.v_enu.y());
        if (start.azimuth_rad < 0.0) start.azimuth_rad += 2.0 * sumonav::units::kPi;
        filter.initialize(start, speed_mps);
        if (odo_before_start) filter.on_odometer(*odo_before_start);
        std::printf("started at t = %.2f s\n", f.t_s);
        continue;
      }
      if (!f.fix.valid && std::isnan(outage_start_s)) outage_start_s = f.t_s;
      if (f.fix.valid && !std::isnan(outage_start_s)) {
        std::printf("outage %.2f-%.2f s: %.2f m from the first fix after it\n", outage_start_s, f.t_s,
                    horizontal_distance_m(filter.solution().position, f.fix.position));
        outage_start_s = std::numeric_limits<double>::quiet_NaN();
      }
      filter.on_gnss_fix(f.t_s, f.fix);
    }
  }
  if (!filter.initialized()) {
    std::cerr << "error: no valid fix with a GNSS velocity above " << kStartSpeedMps << " m/s to start from\n";
    return 2;
  }
  const sumonav::NavSolution end = filter.solution();
  std::printf("final t = %.2f s: lat %.7f deg, lon %.7f deg, azimuth %.2f deg\n", end.t_s,
              sumonav::units::rad_to_deg(end.position.lat_rad), sumonav::units::rad_to_deg(end.position.lon_rad),
              sumonav::units::rad_to_deg(end.azimuth_rad));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: lc_from_log IMU_CSV ODO_CSV GNSS_FIX_CSV\n";
    return 2;
  }
  try {
    return run(argv[1], argv[2], argv[3]);
  } catch (const sumonav::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const sumonav::DataError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
