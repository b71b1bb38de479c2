// Integration test: our RINEX 3.04 observation and navigation writers feed RTKLIB's rnx2rtkp
// (Debian package rtklib, installed by scripts/bootstrap.sh), whose single-point solution must
// land within a few metres of the truth. The pseudoranges are synthesized here with exactly
// the models rnx2rtkp's single-point mode applies when asked for a standard receiver's
// corrections (broadcast orbit and clock with TGD, Klobuchar, Saastamoinen with 70 %
// humidity), so the agreement is expected to be far better than the 3 m bound; the measured
// figure is printed and quoted in docs/gnss.md.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "rtklib_run.hpp"
#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/atmosphere.hpp"
#include "sumonav/sensors/gnss_pvt.hpp"
#include "sumonav/sensors/nominal_constellation.hpp"
#include "sumonav/sensors/rinex_nav.hpp"
#include "sumonav/sensors/rinex_nav_writer.hpp"
#include "sumonav/sensors/rinex_obs_writer.hpp"
#include "sumonav/sensors/tracking_noise.hpp"

namespace sumonav::sensors {
namespace {

const std::string kData = SUMONAV_GNSS_DATA_DIR;
constexpr double kC = units::kSpeedOfLight;
constexpr double kMask_deg = 10.0;
constexpr double kReceiverClock_s = 1e-4;
constexpr double kHumidity = 0.7;  // RTKLIB's REL_HUMI for its Saastamoinen model

// Open-sky observations of a static receiver at truth position r_rx, receiver clock fast by
// kReceiverClock_s, at receiver time t_tag (whole seconds).
std::vector<RinexObservation> synthesize(const RinexNav& nav, const Geodetic& site, const GpsTime& t_tag) {
  const Eigen::Vector3d r_rx = geodetic_to_ecef(site);
  const Eigen::Matrix3d c_en = rot_ecef_to_enu(site.lat_rad, site.lon_rad);
  const GpsTime t_rx = t_tag.plus(-kReceiverClock_s);  // true receive time
  const double lambda = kC / kGpsL1Hz;
  std::vector<RinexObservation> out;
  for (int prn = 1; prn <= 32; ++prn) {
    const KeplerEphemeris* eph = nearest_ephemeris(nav.gps, prn, t_rx);
    if (eph == nullptr || eph->health != 0.0 || std::abs(t_rx.minus(eph->toe)) > 7200.0) continue;
    // Light time: tau = |R(w_e tau) r_sat(t_rx - tau) - r_rx| / c.
    double tau = 0.075;
    Eigen::Vector3d r_sat = Eigen::Vector3d::Zero();
    for (int k = 0; k < 10; ++k) {
      r_sat = sagnac_rotate(kepler_satellite_position(*eph, t_rx.plus(-tau)), tau);
      tau = (r_sat - r_rx).norm() / kC;
    }
    const GpsTime t_tx = t_rx.plus(-tau);
    const Eigen::Vector3d los_enu = c_en * (r_sat - r_rx).normalized();
    const double el = std::asin(los_enu.z());
    if (el < units::deg_to_rad(kMask_deg)) continue;
    const double az = std::atan2(los_enu.x(), los_enu.y());
    const double range = (r_sat - r_rx).norm();
    const double iono = nav.has_klobuchar ? klobuchar_delay_l1_m(nav.ion_alpha, nav.ion_beta, site.lat_rad,
                                                                 site.lon_rad, az, el, t_tag.tow_s)
                                          : 0.0;
    const double tropo = saastamoinen_delay_m(site.lat_rad, site.h_m, el, kHumidity);
    const double dt_sv = kepler_clock_correction_l1(*eph, t_tx);
    RinexObservation o;
    o.prn = prn;
    o.pseudorange_m = range + kC * kReceiverClock_s - kC * dt_sv + iono + tropo;
    // Range rate from the satellite velocity (static receiver), minus the satellite clock
    // drift; RINEX Doppler is positive for an approaching satellite.
    const Eigen::Vector3d v_sat = sagnac_rotate(kepler_satellite_velocity(*eph, t_tx), tau);
    const double rate = v_sat.dot((r_sat - r_rx).normalized()) - kC * kepler_clock_drift(*eph, t_tx);
    o.doppler_hz = -rate / lambda;
    o.cn0_dbhz = 45.0;
    out.push_back(o);
  }
  return out;
}

struct RunResult {
  int epochs = 0;
  int min_satellites = 1000;
  double worst_error_m = 0.0;
};

// Writes obs and nav into a fresh folder, runs rnx2rtkp single-point, returns the errors.
RunResult run_rtklib(const RinexNav& nav, const Geodetic& site, const GpsTime& start, int seconds,
                     const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("sumonav_rtklib_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Eigen::Vector3d r_true = geodetic_to_ecef(site);
  RunResult result;
  {
    std::ofstream obs(dir / "rover.obs");
    RinexObsHeader h;
    h.marker_name = "KINGSTON";
    h.approx_position_ecef_m = r_true + Eigen::Vector3d(120.0, -80.0, 60.0);  // only approximate
    h.time_of_first_obs = start;
    h.leap_seconds = 18;
    RinexObsWriter writer(obs, h);
    for (int k = 0; k < seconds; ++k) {
      const auto sats = synthesize(nav, site, start.plus(k));
      result.min_satellites = std::min(result.min_satellites, static_cast<int>(sats.size()));
      writer.write_epoch(start.plus(k), sats);
    }
    std::ofstream nav_out(dir / "rover.nav");
    RinexNavWriteOptions o;
    o.leap_seconds = 18;
    write_rinex3_nav(nav_out, nav, o);
  }
  for (const test::RtklibSolution& s : test::run_rnx2rtkp(dir, "-sys G -m " + std::to_string(kMask_deg - 1.0))) {
    EXPECT_EQ(s.quality, 5) << "5 = single-point solution, at " << s.tow_s << " s";
    result.worst_error_m = std::max(result.worst_error_m, (s.r_ecef_m - r_true).norm());
    ++result.epochs;
  }
  // Kept for inspection when the solution is off.
  if (result.worst_error_m < 3.0 && result.epochs > 0) std::filesystem::remove_all(dir);
  return result;
}

const Geodetic kKingston{units::deg_to_rad(44.23), units::deg_to_rad(-76.49), 100.0};

TEST(RtklibRoundTrip, BroadcastEphemeridesFromBrdc) {
  const std::string nav_path = kData + "/brdc1190.21n";
  if (!std::filesystem::exists(nav_path)) GTEST_SKIP() << "sumonav-skip: reference data absent: " << kData;
  if (!test::have_rnx2rtkp())
    GTEST_SKIP() << "sumonav-skip: rnx2rtkp not on PATH (Debian package rtklib; scripts/bootstrap.sh installs it)";
  const RinexNav nav = read_rinex_nav(nav_path);
  const GpsTime start = gps_from_calendar({2021, 4, 29, 22, 10, 0.0});
  const RunResult r = run_rtklib(nav, kKingston, start, 60, "brdc");
  std::cout << "rnx2rtkp single point from our RINEX (brdc1190.21n orbits): " << r.epochs
            << " epochs, >= " << r.min_satellites << " satellites, worst 3D error " << 1e3 * r.worst_error_m << " mm\n";
  EXPECT_EQ(r.epochs, 60);
  EXPECT_GE(r.min_satellites, 5);
  EXPECT_LT(r.worst_error_m, 3.0);  // the bound
  EXPECT_LT(r.worst_error_m, 0.05) << "the models here are RTKLIB's; a larger error means a format or model mismatch";
}

TEST(RtklibRoundTrip, NominalConstellationWrittenAsNavFile) {
  if (!test::have_rnx2rtkp())
    GTEST_SKIP() << "sumonav-skip: rnx2rtkp not on PATH (Debian package rtklib; scripts/bootstrap.sh installs it)";
  const GpsTime start = gps_from_utc({2024, 6, 16, 14, 0, 0.0});
  RinexNav nav;
  nav.gps = nominal_gps_constellation(start);
  // Klobuchar coefficients of a typical broadcast magnitude (a made-up set), so that the
  // ionosphere term is exercised too.
  nav.has_klobuchar = true;
  nav.ion_alpha = {1.1176e-08, 7.4506e-09, -5.9605e-08, -5.9605e-08};
  nav.ion_beta = {9.0112e+04, 1.6384e+04, -1.9661e+05, -6.5536e+04};
  const RunResult r = run_rtklib(nav, kKingston, GpsTime{start.week, std::round(start.tow_s)}, 60, "nominal");
  std::cout << "rnx2rtkp single point from our RINEX (nominal constellation): " << r.epochs
            << " epochs, >= " << r.min_satellites << " satellites, worst 3D error " << 1e3 * r.worst_error_m << " mm\n";
  EXPECT_EQ(r.epochs, 60);
  EXPECT_GE(r.min_satellites, 6);
  EXPECT_LT(r.worst_error_m, 3.0);  // the bound
  EXPECT_LT(r.worst_error_m, 0.05) << "the models here are RTKLIB's; a larger error means a format or model mismatch";
}

}  // namespace
}  // namespace sumonav::sensors
