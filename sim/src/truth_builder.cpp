#include "sumonav/sim/truth_builder.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sumonav/core/earth.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "truth_kinematics.hpp"
#include "uniform_bspline.hpp"

namespace sumonav::sim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

}  // namespace

struct TruthTrajectory::Impl {
  std::string id;
  TruthConfig config;
  double t0 = 0.0;
  double t1 = 0.0;
  LocalEnuFrame frame{Geodetic{}};
  Matrix3d c_0_e = Matrix3d::Identity();  // tangent-frame components -> ECEF
  bool stationary = false;
  Vector3d fixed_position = Vector3d::Zero();
  Vector3d fixed_direction = Vector3d::UnitY();
  detail::UniformCubicBSpline path;                   // r(s), 3 components
  detail::UniformCubicBSpline speed;                  // v(t) = sigma'(t)
  std::unique_ptr<detail::BSplineIntegral> distance;  // sigma(t)
  std::vector<double> sumo_s;
  std::vector<Vector3d> sumo_p;

  // The Earth-model terms of the truth vary slowly along a drive: they are evaluated exactly
  // (GeographicLib) at knots every kEarthKnotS and interpolated in between: geodetic position
  // by cubic Hermite with the exact rates at both knots (error below 0.1 mm at city dynamics),
  // gravity and radii of curvature linearly (error below 1e-9 m/s^2 and 1e-6 m).
  std::vector<detail::EarthKnot> knots;

  void build_knots();
  detail::EarthAt earth_at(double t) const;

  void motion(double t, double& sigma, double& sigma_dot, double& sigma_ddot) const {
    if (stationary) {
      sigma = sigma_dot = sigma_ddot = 0.0;
      return;
    }
    double v = 0.0, dv = 0.0, d2v = 0.0;
    speed.evaluate1(t, 0, v, dv, d2v);
    sigma = (*distance)(t);
    // Exact zeros while waiting: every overlapping coefficient is zero there.
    sigma_dot = v;
    sigma_ddot = dv;
  }

  void geometry(double s, Vector3d& r, Vector3d& r1, Vector3d& r2) const {
    if (stationary) {
      r = fixed_position;
      r1 = fixed_direction;
      r2.setZero();
      return;
    }
    path.evaluate3(s, r.data(), r1.data(), r2.data());
  }
};

TruthTrajectory::TruthTrajectory(const VehicleTrack& track, const TruthConfig& config)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.id = track.vehicle_id;
  m.config = config;
  const std::string where = "truth for vehicle '" + track.vehicle_id + "'";
  const std::size_t n = track.states.size();
  if (n < 2) throw DataError(where, "needs at least two traffic states, got " + std::to_string(n));
  if (!(config.rate_hz > 0.0) || !(config.speed_knot_s > 0.0) || !(config.path_knot_m > 0.0) ||
      !(config.path_smoothing > 0.0)) {
    throw ConfigError("truth", "rate, knot spacings and smoothing must be > 0");
  }
  const double step = track.states[1].t_s - track.states[0].t_s;
  if (!(step > 0.0)) throw DataError(where, "states are not in increasing time order");
  for (std::size_t k = 0; k < n; ++k) {
    const VehicleState& s = track.states[k];
    if (!std::isfinite(s.t_s)) {
      throw DataError(where, "non-finite time in state " + std::to_string(k));
    }
    if (k > 0 && !(std::abs(s.t_s - track.states[k - 1].t_s - step) <= 1e-6)) {
      throw DataError(where, "states are not equally spaced: step " + std::to_string(step) + " s, but state " +
                                 std::to_string(k) + " comes after " + std::to_string(s.t_s - track.states[k - 1].t_s) +
                                 " s");
    }
    if (!std::isfinite(s.position.lat_rad) || !std::isfinite(s.position.lon_rad) || !std::isfinite(s.position.h_m) ||
        !std::isfinite(s.heading_rad)) {
      throw DataError(where, "non-finite position at t = " + std::to_string(s.t_s) + " s");
    }
  }
  m.t0 = track.states.front().t_s;
  m.t1 = track.states.back().t_s;

  Geodetic origin = track.states.front().position;
  origin.h_m += config.height_offset_m;
  m.frame = LocalEnuFrame(origin);
  m.c_0_e = rot_ecef_to_enu(origin.lat_rad, origin.lon_rad).transpose();

  // Positions in the tangent frame and travelled distance along them.
  std::vector<double> s_at(n, 0.0);
  std::vector<Vector3d> p(n);
  for (std::size_t k = 0; k < n; ++k) {
    Geodetic g = track.states[k].position;
    g.h_m += config.height_offset_m;
    p[k] = m.frame.to_enu(g);
    if (k > 0) s_at[k] = s_at[k - 1] + (p[k] - p[k - 1]).norm();
  }
  m.sumo_s = s_at;
  m.sumo_p = p;
  const double total = s_at.back();
  if (total < detail::kStationaryDistanceM) {
    m.stationary = true;
    m.fixed_position = p.front();
    const double a = track.states.front().heading_rad;
    m.fixed_direction = Vector3d(std::sin(a), std::cos(a), 0.0);
    m.build_knots();
    return;
  }

  // Path: one point per distinct travelled distance (waiting adds none).
  std::vector<double> xs;
  std::vector<double> ts;
  std::vector<Vector3d> ys;
  for (std::size_t k = 0; k < n; ++k) {
    if (k == 0 || s_at[k] > xs.back() + 1e-9) {
      xs.push_back(s_at[k]);
      ts.push_back(track.states[k].t_s);
      ys.push_back(p[k]);
    }
  }
  Eigen::MatrixXd ymat(static_cast<Eigen::Index>(ys.size()), 3);
  for (std::size_t i = 0; i < ys.size(); ++i) ymat.row(static_cast<Eigen::Index>(i)) = ys[i].transpose();
  // Pad the range by one knot each side so the ends are interior.
  xs.push_back(-config.path_knot_m);
  ymat.conservativeResize(ymat.rows() + 2, 3);
  const Vector3d first_dir = (ys[std::min<std::size_t>(1, ys.size() - 1)] - ys[0]).normalized();
  const Vector3d last_dir = (ys.back() - ys[ys.size() >= 2 ? ys.size() - 2 : 0]).normalized();
  ymat.row(ymat.rows() - 2) = (ys.front() - config.path_knot_m * first_dir).transpose();
  xs.push_back(total + config.path_knot_m);
  ymat.row(ymat.rows() - 1) = (ys.back() + config.path_knot_m * last_dir).transpose();
  // Each point stands for the stretch of road around it, so the fit is the same whether SUMO
  // drove it fast (sparse points) or slowly (dense points).
  std::vector<double> weights(xs.size(), 1.0);
  const std::size_t real = ys.size();
  for (std::size_t i = 0; i < real; ++i) {
    const double before = i > 0 ? xs[i] - xs[i - 1] : 0.0;
    const double after = i + 1 < real ? xs[i + 1] - xs[i] : 0.0;
    weights[i] = detail::path_point_weight(before, after, config.path_knot_m);
  }
  // Lateral acceleration is v^2 times curvature, so the corners SUMO's polylines have must be
  // rounded more where the vehicle drives fast: the penalty grows as (v / v_ref)^2 above
  // v_ref.
  const double lo = *std::min_element(xs.begin(), xs.end());
  const auto rows = static_cast<std::size_t>(std::ceil((total + 2.0 * config.path_knot_m) / config.path_knot_m)) + 1;
  std::vector<double> penalty(rows, 1.0);
  for (std::size_t j = 0; j < rows; ++j) {
    const double s_row = lo + static_cast<double>(j) * config.path_knot_m;
    const auto it = std::lower_bound(xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(real), s_row);
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - xs.begin()), real - 1);
    const std::size_t a = i > 0 ? i - 1 : 0;
    const std::size_t b = std::min(i + 1, real - 1);
    const double v = b > a ? (xs[b] - xs[a]) / (ts[b] - ts[a]) : 0.0;
    penalty[j] = detail::path_penalty_scale(v, config);
  }
  m.path = detail::fit_pspline(xs, ymat, config.path_knot_m, config.path_smoothing, weights, penalty);

  // Along-track speed: distance travelled in windows of one knot spacing, as coefficients.
  const double h = config.speed_knot_s;
  const double v_first = (s_at[1] - s_at[0]) / step;
  const double v_last = (s_at[n - 1] - s_at[n - 2]) / step;
  const auto s_of_t = [&](double t) {
    if (t <= m.t0) return v_first * (t - m.t0);
    if (t >= m.t1) return total + v_last * (t - m.t1);
    const double u = (t - m.t0) / step;
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(u), n - 2);
    const double f = u - static_cast<double>(k);
    return s_at[k] + f * (s_at[k + 1] - s_at[k]);
  };
  const double x0 = m.t0 - 2.0 * h;
  // Cover the last Earth knot (up to one knot spacing past t1) with room to spare.
  const double x_end = m.t1 + detail::kEarthKnotS + 2.0 * h;
  const auto intervals = static_cast<Eigen::Index>(std::ceil((x_end - x0) / h)) + 2;
  Eigen::MatrixXd coef(intervals + 3, 1);
  for (Eigen::Index j = 0; j < coef.rows(); ++j) {
    const double centre = x0 + static_cast<double>(j - 1) * h;
    const double d = s_of_t(centre + 0.5 * h) - s_of_t(centre - 0.5 * h);
    coef(j, 0) = detail::speed_coefficient(d, h);
  }
  m.speed = detail::UniformCubicBSpline(x0, h, std::move(coef));
  m.distance = std::make_unique<detail::BSplineIntegral>(m.speed, m.t0, 0.0);
  m.build_knots();
}

void TruthTrajectory::Impl::build_knots() {
  const auto count = static_cast<std::size_t>(std::ceil((t1 - t0) / detail::kEarthKnotS)) + 2;
  knots.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double t = t0 + static_cast<double>(k) * detail::kEarthKnotS;
    double sigma = 0.0, sigma_dot = 0.0, sigma_ddot = 0.0;
    motion(t, sigma, sigma_dot, sigma_ddot);
    Vector3d r, r1, r2;
    geometry(sigma, r, r1, r2);
    knots[k] = detail::make_earth_knot(frame, c_0_e, r, r1, sigma_dot);
  }
}

detail::EarthAt TruthTrajectory::Impl::earth_at(double t) const {
  const double u = std::max(0.0, (t - t0) / detail::kEarthKnotS);
  const std::size_t k = std::min(static_cast<std::size_t>(u), knots.size() - 2);
  return detail::interpolate_earth(knots[k], knots[k + 1], u - static_cast<double>(k));
}

TruthTrajectory::~TruthTrajectory() = default;
TruthTrajectory::TruthTrajectory(TruthTrajectory&&) noexcept = default;
TruthTrajectory& TruthTrajectory::operator=(TruthTrajectory&&) noexcept = default;

double TruthTrajectory::start_s() const noexcept { return impl_->t0; }
double TruthTrajectory::end_s() const noexcept { return impl_->t1; }
const std::string& TruthTrajectory::vehicle_id() const noexcept { return impl_->id; }

TruthSample TruthTrajectory::at(double t_s) const {
  const Impl& m = *impl_;
  if (!(t_s >= m.t0 - 1e-9 && t_s <= m.t1 + 1e-9)) {
    throw DataError("truth for vehicle '" + m.id + "'", "time " + std::to_string(t_s) +
                                                            " s is outside the trajectory [" + std::to_string(m.t0) +
                                                            ", " + std::to_string(m.t1) + "] s");
  }
  double sigma = 0.0;
  detail::CurvePoint c;
  m.motion(t_s, sigma, c.sigma_dot, c.sigma_ddot);
  Vector3d r;
  m.geometry(sigma, r, c.r1, c.r2);
  return detail::kinematic_sample(t_s, c, m.earth_at(t_s), m.c_0_e);
}

std::vector<TruthSample> TruthTrajectory::sample_all() const {
  const double dt = 1.0 / impl_->config.rate_hz;
  const auto count = static_cast<std::size_t>(std::floor((impl_->t1 - impl_->t0) / dt + 1e-9)) + 1;
  std::vector<TruthSample> out;
  out.reserve(count);
  for (std::size_t k = 0; k < count; ++k) out.push_back(at(impl_->t0 + static_cast<double>(k) * dt));
  return out;
}

TruthExtremes TruthTrajectory::extremes() const {
  TruthExtremes e;
  const Impl& m = *impl_;
  const double dt = 1.0 / m.config.rate_hz;
  for (double t = m.t0; t <= m.t1 + 1e-9; t += dt) {
    double sigma = 0.0, sd = 0.0, sdd = 0.0;
    m.motion(t, sigma, sd, sdd);
    Vector3d r, r1, r2;
    m.geometry(sigma, r, r1, r2);
    const Vector3d fwd = r1.normalized();
    const Vector3d acc = r2 * (sd * sd) + r1 * sdd;
    const double along = acc.dot(fwd);
    const Vector3d horiz_fwd = Vector3d(fwd.x(), fwd.y(), 0.0).normalized();
    const Vector3d right(horiz_fwd.y(), -horiz_fwd.x(), 0.0);
    // Yaw rate: heading change of the horizontal tangent per unit time.
    const double dx = r1.x();
    const double dy = r1.y();
    const double yaw_rate = std::abs((dy * r2.x() - dx * r2.y()) / (dx * dx + dy * dy)) * sd;
    e.max_speed_mps = std::max(e.max_speed_mps, r1.norm() * sd);
    e.max_longitudinal_accel_mps2 = std::max(e.max_longitudinal_accel_mps2, std::abs(along));
    e.max_lateral_accel_mps2 = std::max(e.max_lateral_accel_mps2, std::abs(acc.dot(right)));
    e.max_yaw_rate_radps = std::max(e.max_yaw_rate_radps, yaw_rate);
  }
  if (!m.stationary) {
    for (std::size_t k = 0; k < m.sumo_s.size(); ++k) {
      Vector3d r, r1, r2;
      m.geometry(m.sumo_s[k], r, r1, r2);
      e.max_path_deviation_m = std::max(e.max_path_deviation_m, (r - m.sumo_p[k]).norm());
    }
  }
  return e;
}

}  // namespace sumonav::sim
