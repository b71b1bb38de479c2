#include "sumonav/sensors/gps_ephemeris.hpp"

#include <cmath>

namespace sumonav::sensors {
namespace {

// t - ref [s] across week boundaries (IS-GPS-200 20.3.3.4.3: |tk| <= 302400 s).
double since(const GpsTime& t, const GpsTime& ref) { return t.minus(ref); }

double eccentric_anomaly(double mean_anomaly, double e) {
  double ek = mean_anomaly;
  for (int i = 0; i < 30; ++i) {
    const double next = mean_anomaly + e * std::sin(ek);
    if (std::abs(next - ek) < 1e-15) return next;
    ek = next;
  }
  return ek;
}

// Corrected mean motion n [rad/s] and eccentric anomaly E_k [rad] at t (Table 20-IV).
struct Anomaly {
  double n;
  double ek;
};

Anomaly anomaly_at(const GpsEphemeris& eph, const GpsTime& t) {
  const double a = eph.sqrt_a * eph.sqrt_a;
  const double n = std::sqrt(kGpsMu / (a * a * a)) + eph.delta_n_radps;
  return {n, eccentric_anomaly(eph.m0_rad + n * since(t, eph.toe), eph.e)};
}

}  // namespace

Eigen::Vector3d gps_satellite_position(const GpsEphemeris& eph, const GpsTime& t) {
  const double a = eph.sqrt_a * eph.sqrt_a;
  const double tk = since(t, eph.toe);
  const double ek = anomaly_at(eph, t).ek;
  const double nu = std::atan2(std::sqrt(1.0 - eph.e * eph.e) * std::sin(ek), std::cos(ek) - eph.e);
  const double phi = nu + eph.omega_rad;
  const double s2 = std::sin(2.0 * phi);
  const double c2 = std::cos(2.0 * phi);
  const double u = phi + eph.cus_rad * s2 + eph.cuc_rad * c2;
  const double r = a * (1.0 - eph.e * std::cos(ek)) + eph.crs_m * s2 + eph.crc_m * c2;
  const double i = eph.i0_rad + eph.cis_rad * s2 + eph.cic_rad * c2 + eph.idot_radps * tk;
  const double xp = r * std::cos(u);
  const double yp = r * std::sin(u);
  const double omega = eph.omega0_rad + (eph.omega_dot_radps - kGpsOmegaEDot) * tk - kGpsOmegaEDot * eph.toe.tow_s;
  return {xp * std::cos(omega) - yp * std::cos(i) * std::sin(omega),
          xp * std::sin(omega) + yp * std::cos(i) * std::cos(omega), yp * std::sin(i)};
}

double gps_clock_correction_l1(const GpsEphemeris& eph, const GpsTime& t) {
  const double dt = since(t, eph.toc);
  const double relativistic = kGpsRelativityF * eph.e * eph.sqrt_a * std::sin(anomaly_at(eph, t).ek);
  return eph.af0_s + eph.af1 * dt + eph.af2_per_s * dt * dt + relativistic - eph.tgd_s;
}

Eigen::Vector3d gps_satellite_velocity(const GpsEphemeris& eph, const GpsTime& t) {
  constexpr double kHalfStep = 1e-3;
  return (gps_satellite_position(eph, t.plus(kHalfStep)) - gps_satellite_position(eph, t.plus(-kHalfStep))) /
         (2.0 * kHalfStep);
}

double gps_clock_drift(const GpsEphemeris& eph, const GpsTime& t) {
  const double dt = since(t, eph.toc);
  const Anomaly an = anomaly_at(eph, t);
  const double ek_dot = an.n / (1.0 - eph.e * std::cos(an.ek));
  return eph.af1 + 2.0 * eph.af2_per_s * dt + kGpsRelativityF * eph.e * eph.sqrt_a * std::cos(an.ek) * ek_dot;
}

const GpsEphemeris* nearest_ephemeris(const std::vector<GpsEphemeris>& all, int prn, const GpsTime& t) {
  const GpsEphemeris* best = nullptr;
  double best_dt = 4.0 * 3600.0;
  for (const GpsEphemeris& e : all) {
    if (e.prn != prn) continue;
    const double dt = std::abs(t.minus(e.toe));
    if (dt <= best_dt) {
      best_dt = dt;
      best = &e;
    }
  }
  return best;
}

}  // namespace sumonav::sensors
