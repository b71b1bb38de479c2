#include "sumonav/sim/streaming_truth.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/geodesy.hpp"
#include "truth_kinematics.hpp"
#include "uniform_bspline.hpp"

namespace sumonav::sim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// A sliding window over a sequence, indexed by absolute position.
template <class T>
class Window {
 public:
  std::size_t begin() const noexcept { return base_; }
  std::size_t end() const noexcept { return base_ + items_.size(); }
  std::size_t size() const noexcept { return items_.size(); }
  T& operator[](std::size_t i) { return items_[i - base_]; }
  const T& operator[](std::size_t i) const { return items_[i - base_]; }
  T& back() { return items_.back(); }
  void push_back(T v) { items_.push_back(std::move(v)); }
  void drop_before(std::size_t i) {
    while (base_ < i && !items_.empty()) {
      items_.pop_front();
      ++base_;
    }
  }
  void release() {
    base_ = end();
    std::deque<T>().swap(items_);
  }

 private:
  std::deque<T> items_;
  std::size_t base_ = 0;
};

struct TimeDistance {
  double t_s;
  double s_m;
};
struct PathPoint {
  double x_m;  // travelled distance
  double t_s;
  Vector3d p;  // tangent-frame position
};
// Lower band of one row r of the path's normal equations: n[k] = N(r, r - 3 + k), and its
// right-hand side.
struct NormalRow {
  double n[4] = {0.0, 0.0, 0.0, 0.0};
  Vector3d b = Vector3d::Zero();
};
// One row of the banded Cholesky factor: l[k] = L(r, r - 3 + k), and the forward-substituted
// right-hand side.
struct FactorRow {
  double l[4] = {0.0, 0.0, 0.0, 0.0};
  Vector3d y = Vector3d::Zero();
};

std::size_t floor_index(double u) { return u <= 0.0 ? 0 : static_cast<std::size_t>(std::floor(u)); }

}  // namespace

struct StreamingTruth::Impl {
  std::string id;
  std::string where;
  TruthConfig config;
  std::size_t lookahead_rows = 0;
  bool finished = false;

  std::size_t n_states = 0;
  double t0 = 0.0, step = 0.0, t_last = 0.0, v_first = 0.0, v_last = 0.0;
  std::optional<LocalEnuFrame> frame;
  Matrix3d c_0_e = Matrix3d::Identity();
  Vector3d p_last = Vector3d::Zero();
  double s_last = 0.0;
  Vector3d fixed_position = Vector3d::Zero();
  Vector3d fixed_direction = Vector3d::UnitY();
  bool stationary = false;
  Window<TimeDistance> states;

  // Speed spline v(t) and its running integral at the interval starts (before the offset).
  double h_s = 0.0, x0_s = 0.0;
  std::size_t speed_total = 0;  // coefficient count, known at finish
  Window<double> speed;
  Window<double> speed_at;
  std::optional<double> speed_offset;

  // Path P-spline: points, the normal equations' open rows, factor rows, committed coefficients.
  double lo = 0.0, h_p = 0.0;
  Window<PathPoint> points;
  std::size_t penalties_final = 0;
  Window<NormalRow> rows;
  Window<FactorRow> factors;
  Window<Vector3d> coef;
  std::size_t path_total = 0;  // coefficient count, known at finish
  std::size_t tail_total = 0;  // coefficient count of the fit of the points so far

  Window<detail::EarthKnot> knots;
  std::size_t knot_total = 0, sample_total = 0;  // known at finish
  std::size_t next_sample = 0;
  double sigma_emitted = 0.0;
  double t_emitted = 0.0;

  void check(const VehicleState& s) const;
  void take(const VehicleState& s);
  double s_of_t(double t) const;
  void grow_speed();
  void add_path_point(std::size_t index, double weight, std::vector<NormalRow>* tail, std::size_t tail_base);
  void add_penalty(std::size_t j, bool provisional, std::vector<NormalRow>* tail, std::size_t tail_base);
  NormalRow& row_for(std::size_t r, std::vector<NormalRow>* tail, std::size_t tail_base);
  FactorRow factor(const NormalRow& nr, std::size_t r, const std::vector<FactorRow>& tail, std::size_t tail_base) const;
  void grow_path();
  void solve_path(bool final);
  bool motion(double t, double& sigma, double& sigma_dot, double& sigma_ddot) const;
  bool geometry(double s, Vector3d& r, Vector3d& r1, Vector3d& r2) const;
  bool knot_ready(std::size_t k);
  void emit(const StreamingTruth::Sink& out);
  void trim();
};

void StreamingTruth::Impl::check(const VehicleState& s) const {
  const std::string k = std::to_string(n_states);
  if (finished) throw DataError(where, "state " + k + " came after the track was finished");
  if (!std::isfinite(s.t_s)) throw DataError(where, "non-finite time in state " + k);
  if (n_states == 1 && !(s.t_s > t0)) {
    throw DataError(where, "states are not in increasing time order: state 1 at t = " + std::to_string(s.t_s) +
                               " s is not after state 0 at " + std::to_string(t0) + " s");
  }
  if (n_states >= 2 && !(s.t_s > t_last)) {
    throw DataError(where, "states are not in increasing time order: state " + k + " at t = " + std::to_string(s.t_s) +
                               " s is not after state " + std::to_string(n_states - 1) + " at " +
                               std::to_string(t_last) + " s");
  }
  if (n_states >= 2 && !(std::abs(s.t_s - t_last - step) <= 1e-6)) {
    throw DataError(where, "states are not equally spaced: step " + std::to_string(step) + " s, but state " + k +
                               " comes after " + std::to_string(s.t_s - t_last) + " s");
  }
  if (!std::isfinite(s.position.lat_rad) || !std::isfinite(s.position.lon_rad) || !std::isfinite(s.position.h_m) ||
      !std::isfinite(s.heading_rad)) {
    throw DataError(where, "non-finite position in state " + k + " at t = " + std::to_string(s.t_s) + " s");
  }
}

void StreamingTruth::Impl::take(const VehicleState& s) {
  Geodetic g = s.position;
  g.h_m += config.height_offset_m;
  if (n_states == 0) {
    frame.emplace(g);
    c_0_e = rot_ecef_to_enu(g.lat_rad, g.lon_rad).transpose();
    t0 = s.t_s;
    x0_s = t0 - 2.0 * h_s;
    p_last = frame->to_enu(g);
    fixed_position = p_last;
    fixed_direction = Vector3d(std::sin(s.heading_rad), std::cos(s.heading_rad), 0.0);
    points.push_back(PathPoint{0.0, s.t_s, p_last});
    speed_at.push_back(0.0);
  } else {
    if (n_states == 1) step = s.t_s - t0;
    const Vector3d p = frame->to_enu(g);
    s_last = s_last + (p - p_last).norm();
    p_last = p;
    if (n_states == 1) v_first = s_last / step;
    if (s_last > points.back().x_m + 1e-9) points.push_back(PathPoint{s_last, s.t_s, p});
  }
  v_last = n_states >= 1 ? (s_last - (states.size() > 0 ? states.back().s_m : 0.0)) / step : 0.0;
  states.push_back(TimeDistance{s.t_s, s_last});
  t_last = s.t_s;
  ++n_states;
}

// The whole-track truth's travelled distance at t: linear between states, extrapolated with
// the first and (once finished) the last state's speed.
double StreamingTruth::Impl::s_of_t(double t) const {
  if (t <= t0) return v_first * (t - t0);
  if (finished && t >= t_last) return s_last + v_last * (t - t_last);
  const double u = (t - t0) / step;
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(u), n_states - 2);
  const double f = u - static_cast<double>(k);
  return states[k].s_m + f * (states[k + 1].s_m - states[k].s_m);
}

void StreamingTruth::Impl::grow_speed() {
  if (n_states < 2) return;
  while (!finished || speed.end() < speed_total) {
    const std::size_t j = speed.end();
    const double centre = x0_s + (static_cast<double>(j) - 1.0) * h_s;
    const double upper = centre + 0.5 * h_s;
    // Final once the states on both sides of the window's end have come.
    if (!finished && upper > t0 && !((upper - t0) / step <= static_cast<double>(n_states) - 1.5)) break;
    speed.push_back(detail::speed_coefficient(s_of_t(upper) - s_of_t(centre - 0.5 * h_s), h_s));
    if (j >= 3) {
      const std::size_t i = j - 3;
      const double whole = detail::cubic_interval_integral(speed[i], speed[i + 1], speed[i + 2], speed[i + 3]);
      speed_at.push_back(speed_at[i] + h_s * whole);
    }
    if (!speed_offset && j >= 6) {
      const double u = (t0 - x0_s) / h_s;
      const std::size_t i = floor_index(u);
      double ib[4];
      detail::cubic_basis_integral(u - static_cast<double>(i), ib);
      double partial = 0.0;
      for (std::size_t k = 0; k < 4; ++k) partial += ib[k] * speed[i + k];
      speed_offset = 0.0 - (speed_at[i] + h_s * partial);
    }
  }
  // States no later window reaches.
  const double next_lower = x0_s + (static_cast<double>(speed.end()) - 1.5) * h_s;
  if (next_lower > t0 && !finished) {
    const std::size_t k = floor_index((next_lower - t0) / step);
    states.drop_before(std::min(k > 0 ? k - 1 : 0, n_states - 2));
  }
}

NormalRow& StreamingTruth::Impl::row_for(std::size_t r, std::vector<NormalRow>* tail, std::size_t tail_base) {
  if (tail != nullptr) {
    if (tail->size() <= r - tail_base) tail->resize(r - tail_base + 1);
    return (*tail)[r - tail_base];
  }
  while (rows.end() <= r) rows.push_back(NormalRow{});
  return rows[r];
}

// Adds the weighted point to the normal equations (the rows it touches, as fit_pspline does):
// point `index`, or the whole-track fit's pads: the one before the start for index 0 with a
// negative weight, the one past the end (weight 1) for index points.end(). Into `tail` (rows
// from tail_base on) for the provisional end of the fit so far, else into the open rows.
void StreamingTruth::Impl::add_path_point(std::size_t index, double weight, std::vector<NormalRow>* tail,
                                          std::size_t tail_base) {
  double x = 0.0;
  Vector3d y;
  if (index == 0 && weight < 0.0) {  // the pad one knot before the start
    x = -h_p;
    const Vector3d first_dir = (points[1].p - points[0].p).normalized();
    y = points[0].p - h_p * first_dir;
    weight = 1.0;
  } else if (index == points.end()) {  // the pad one knot past the end
    x = s_last + h_p;
    const std::size_t n = points.end();
    const Vector3d last_dir = (points[n - 1].p - points[n - 2].p).normalized();
    y = points[n - 1].p + h_p * last_dir;
  } else {
    x = points[index].x_m;
    y = points[index].p;
  }
  const double u = (x - lo) / h_p;
  std::size_t i = floor_index(u);
  if (tail != nullptr) i = std::min(i, tail_total - 4);
  const double t = u - static_cast<double>(i);
  double b[4], db[4], d2b[4];
  detail::cubic_basis(t, b, db, d2b);
  for (std::size_t a = 0; a < 4; ++a) {
    NormalRow& row = row_for(i + a, tail, tail_base);
    row.b += (weight * b[a]) * y;
    for (std::size_t c = 0; c <= a; ++c) row.n[3 + c - a] += weight * b[a] * b[c];
  }
}

// Adds penalty row j (the second difference of coefficients j..j+2) scaled by the local
// speed, with the whole-track fit's end rule when provisional.
void StreamingTruth::Impl::add_penalty(std::size_t j, bool provisional, std::vector<NormalRow>* tail,
                                       std::size_t tail_base) {
  const double s_row = lo + static_cast<double>(j) * h_p;
  const std::size_t last = points.end() - 1;
  std::size_t i = points.begin();
  while (i < last && points[i].x_m < s_row) ++i;
  if (!provisional && !(points[i].x_m >= s_row && i < last)) return;
  const std::size_t a = i > 0 ? i - 1 : 0;
  const std::size_t bi = std::min(i + 1, last);
  const double v = bi > a ? (points[bi].x_m - points[a].x_m) / (points[bi].t_s - points[a].t_s) : 0.0;
  const double lj = config.path_smoothing * detail::path_penalty_scale(v, config);
  const double d[3] = {1.0, -2.0, 1.0};
  for (std::size_t r = 0; r < 3; ++r) {
    NormalRow& row = row_for(j + r, tail, tail_base);
    for (std::size_t c = 0; c <= r; ++c) row.n[3 + c - r] += lj * d[r] * d[c];
  }
  if (!provisional) ++penalties_final;
}

// Row r of the banded Cholesky factor and forward substitution, from the factor rows before
// it (rows from tail_base on in `tail`).
FactorRow StreamingTruth::Impl::factor(const NormalRow& nr, std::size_t r, const std::vector<FactorRow>& tail,
                                       std::size_t tail_base) const {
  const auto row = [&](std::size_t c) -> const FactorRow& { return c < tail_base ? factors[c] : tail[c - tail_base]; };
  FactorRow f;
  double diag = nr.n[3];
  Vector3d y = nr.b;
  for (std::size_t k = 0; k < 3; ++k) {
    if (r + k < 3) continue;
    const FactorRow& fc = row(r - 3 + k);
    double sum = nr.n[k];
    for (std::size_t m = 0; m < k; ++m) sum -= f.l[m] * fc.l[m + 3 - k];
    f.l[k] = sum / fc.l[3];
    diag -= f.l[k] * f.l[k];
    y -= f.l[k] * fc.y;
  }
  f.l[3] = std::sqrt(diag);
  f.y = y / f.l[3];
  return f;
}

void StreamingTruth::Impl::grow_path() {
  const std::size_t n = points.end();
  if (n < 2) return;
  while (true) {
    const std::size_t j = penalties_final;
    add_penalty(j, false, nullptr, 0);
    if (penalties_final == j) break;
  }
  // Rows every final point and penalty has reached, and no provisional one can.
  const std::size_t complete = std::min(penalties_final, floor_index((points[n - 1].x_m - lo) / h_p));
  bool advanced = false;
  while (rows.begin() < complete) {
    const std::size_t r = rows.begin();
    const FactorRow f = factor(row_for(r, nullptr, 0), r, {}, r);
    factors.push_back(f);
    rows.drop_before(r + 1);
    advanced = true;
  }
  if (advanced && rows.begin() > coef.end() + lookahead_rows) solve_path(false);
}

// Solves the fit of all points so far (with the whole-track fit's end rules) from the first
// uncommitted coefficient on and commits those at least `lookahead_rows` before the factored
// rows' end, or all of them when final.
void StreamingTruth::Impl::solve_path(bool final) {
  const double hi = s_last + h_p;
  const std::size_t total = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((hi - lo) / h_p))) + 3;
  if (final) path_total = total;
  tail_total = total;
  const std::size_t base = rows.begin();
  std::vector<NormalRow> open(total - base);
  for (std::size_t r = base; r < std::min(total, rows.end()); ++r) open[r - base] = rows[r];
  add_path_point(points.end() - 1,
                 detail::path_point_weight(points[points.end() - 1].x_m - points[points.end() - 2].x_m, 0.0, h_p),
                 &open, base);
  add_path_point(points.end(), 1.0, &open, base);
  for (std::size_t j = penalties_final; j + 2 < total; ++j) add_penalty(j, true, &open, base);
  std::vector<FactorRow> tail;
  tail.reserve(total - base);
  for (std::size_t r = base; r < total; ++r) tail.push_back(factor(open[r - base], r, tail, base));
  const auto row = [&](std::size_t c) -> const FactorRow& { return c < base ? factors[c] : tail[c - base]; };
  const std::size_t first = coef.end();
  std::vector<Vector3d> c(total - first, Vector3d::Zero());
  for (std::size_t j = total; j-- > first;) {
    Vector3d v = row(j).y;
    for (std::size_t k = 1; k <= 3 && j + k < total; ++k) v -= row(j + k).l[3 - k] * c[j + k - first];
    c[j - first] = v / row(j).l[3];
  }
  const std::size_t commit = final ? total : base - lookahead_rows;
  for (std::size_t j = first; j < commit; ++j) coef.push_back(c[j - first]);
  factors.drop_before(std::min(coef.end(), base) >= 3 ? std::min(coef.end(), base) - 3 : 0);
}

bool StreamingTruth::Impl::motion(double t, double& sigma, double& sigma_dot, double& sigma_ddot) const {
  if (stationary) {
    sigma = sigma_dot = sigma_ddot = 0.0;
    return true;
  }
  if (!speed_offset) return false;
  const double u = (t - x0_s) / h_s;
  std::size_t i = floor_index(u);
  if (speed_total > 0) i = std::min(i, speed_total - 4);
  if (i + 3 >= speed.end() || i < speed.begin() || i >= speed_at.end()) return false;
  const double tau = u - static_cast<double>(i);
  double b[4], db[4], d2b[4], ib[4];
  detail::cubic_basis(tau, b, db, d2b);
  detail::cubic_basis_integral(std::clamp(tau, 0.0, 1.0), ib);
  double v = 0.0, dv = 0.0, partial = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    v += b[k] * speed[i + k];
    dv += db[k] * speed[i + k];
    partial += ib[k] * speed[i + k];
  }
  sigma = (speed_at[i] + *speed_offset) + h_s * partial;
  sigma_dot = v;
  sigma_ddot = dv / h_s;
  return true;
}

bool StreamingTruth::Impl::geometry(double s, Vector3d& r, Vector3d& r1, Vector3d& r2) const {
  if (stationary) {
    r = fixed_position;
    r1 = fixed_direction;
    r2.setZero();
    return true;
  }
  if (!finished && s_last < detail::kStationaryDistanceM) return false;
  const double u = (s - lo) / h_p;
  std::size_t i = floor_index(u);
  if (path_total > 0) i = std::min(i, path_total - 4);
  if (i + 3 >= coef.end() || i < coef.begin()) return false;
  const double t = u - static_cast<double>(i);
  double b[4], db[4], d2b[4];
  detail::cubic_basis(t, b, db, d2b);
  const double inv_h = 1.0 / h_p;
  r.setZero();
  r1.setZero();
  r2.setZero();
  for (std::size_t k = 0; k < 4; ++k) {
    r += b[k] * coef[i + k];
    r1 += (db[k] * inv_h) * coef[i + k];
    r2 += (d2b[k] * inv_h * inv_h) * coef[i + k];
  }
  return true;
}

bool StreamingTruth::Impl::knot_ready(std::size_t k) {
  while (knots.end() <= k) {
    const double t = t0 + static_cast<double>(knots.end()) * detail::kEarthKnotS;
    double sigma = 0.0, sigma_dot = 0.0, sigma_ddot = 0.0;
    Vector3d r, r1, r2;
    if (!motion(t, sigma, sigma_dot, sigma_ddot) || !geometry(sigma, r, r1, r2)) return false;
    knots.push_back(detail::make_earth_knot(*frame, c_0_e, r, r1, sigma_dot));
  }
  return true;
}

void StreamingTruth::Impl::emit(const StreamingTruth::Sink& out) {
  const double dt = 1.0 / config.rate_hz;
  while (!finished || next_sample < sample_total) {
    const double t = t0 + static_cast<double>(next_sample) * dt;
    const double u = std::max(0.0, (t - t0) / detail::kEarthKnotS);
    std::size_t k = static_cast<std::size_t>(u);
    if (finished) k = std::min(k, knot_total - 2);
    if (!knot_ready(k + 1)) return;
    double sigma = 0.0;
    detail::CurvePoint c;
    Vector3d r;
    if (!motion(t, sigma, c.sigma_dot, c.sigma_ddot) || !geometry(sigma, r, c.r1, c.r2)) return;
    out(detail::kinematic_sample(t, c, detail::interpolate_earth(knots[k], knots[k + 1], u - static_cast<double>(k)),
                                 c_0_e));
    ++next_sample;
    sigma_emitted = sigma;
    t_emitted = t;
  }
}

// Drops what no later sample, knot or fit row reads: every later evaluation is after the
// last sample.
void StreamingTruth::Impl::trim() {
  if (next_sample > 0) {
    const std::size_t i_speed = floor_index((t_emitted - x0_s) / h_s);
    speed.drop_before(std::min(i_speed > 0 ? i_speed - 1 : 0, speed.end()));
    speed_at.drop_before(speed.begin());
    const std::size_t i_path = floor_index((sigma_emitted - lo) / h_p);
    coef.drop_before(std::min(i_path > 0 ? i_path - 1 : 0, coef.end()));
    const std::size_t k = floor_index((t_emitted - t0) / detail::kEarthKnotS);
    knots.drop_before(std::min(k > 0 ? k - 1 : 0, knots.end()));
  }
  const double s_row = lo + static_cast<double>(penalties_final) * h_p;
  std::size_t i = points.begin();
  while (i + 3 < points.end() && points[i + 1].x_m < s_row) ++i;
  points.drop_before(i > 0 ? i - 1 : 0);
}

StreamingTruth::StreamingTruth(std::string vehicle_id, const TruthConfig& config, double lookahead_m)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.id = std::move(vehicle_id);
  m.where = "streaming truth for vehicle '" + m.id + "'";
  m.config = config;
  if (!(config.rate_hz > 0.0) || !(config.speed_knot_s > 0.0) || !(config.path_knot_m > 0.0) ||
      !(config.path_smoothing > 0.0) || !(lookahead_m >= 0.0)) {
    throw ConfigError("truth", "rate, knot spacings and smoothing must be > 0 and the look-ahead >= 0");
  }
  m.lookahead_rows = static_cast<std::size_t>(std::ceil(lookahead_m / config.path_knot_m));
  m.h_s = config.speed_knot_s;
  m.h_p = config.path_knot_m;
  m.lo = -config.path_knot_m;
}

StreamingTruth::~StreamingTruth() = default;
StreamingTruth::StreamingTruth(StreamingTruth&&) noexcept = default;
StreamingTruth& StreamingTruth::operator=(StreamingTruth&&) noexcept = default;

const std::string& StreamingTruth::vehicle_id() const noexcept { return impl_->id; }

void StreamingTruth::push(const VehicleState& state, std::vector<TruthSample>& emitted) {
  push(state, [&emitted](const TruthSample& x) { emitted.push_back(x); });
}

void StreamingTruth::finish(std::vector<TruthSample>& emitted) {
  finish([&emitted](const TruthSample& x) { emitted.push_back(x); });
}

void StreamingTruth::push(const VehicleState& state, const Sink& emitted) {
  Impl& m = *impl_;
  m.check(state);
  const std::size_t points_before = m.points.end();
  m.take(state);
  m.grow_speed();
  if (m.points.end() > points_before && m.points.end() >= 2) {
    const std::size_t n = m.points.end();
    if (n == 2) m.add_path_point(0, -1.0, nullptr, 0);
    const std::size_t i = n - 2;
    const double before = i > 0 ? m.points[i].x_m - m.points[i - 1].x_m : 0.0;
    m.add_path_point(i, detail::path_point_weight(before, m.points[i + 1].x_m - m.points[i].x_m, m.h_p), nullptr, 0);
    m.grow_path();
  }
  m.emit(emitted);
  m.trim();
}

void StreamingTruth::finish(const Sink& emitted) {
  Impl& m = *impl_;
  if (m.finished) throw DataError(m.where, "finished twice");
  if (m.n_states < 2) {
    throw DataError(m.where, "needs at least two traffic states, got " + std::to_string(m.n_states));
  }
  m.finished = true;
  m.stationary = m.s_last < detail::kStationaryDistanceM;
  const double x_end = m.t_last + detail::kEarthKnotS + 2.0 * m.h_s;
  m.speed_total = static_cast<std::size_t>(std::ceil((x_end - m.x0_s) / m.h_s)) + 2 + 3;
  m.knot_total = static_cast<std::size_t>(std::ceil((m.t_last - m.t0) / detail::kEarthKnotS)) + 2;
  m.sample_total = static_cast<std::size_t>(std::floor((m.t_last - m.t0) / (1.0 / m.config.rate_hz) + 1e-9)) + 1;
  m.grow_speed();
  if (!m.stationary) m.solve_path(true);
  m.emit(emitted);
  m.states.release();
  m.speed.release();
  m.speed_at.release();
  m.points.release();
  m.rows.release();
  m.factors.release();
  m.coef.release();
  m.knots.release();
}

StreamingTruthFootprint StreamingTruth::footprint() const noexcept {
  const Impl& m = *impl_;
  StreamingTruthFootprint f;
  f.states = m.states.size();
  f.path_points = m.points.size();
  f.normal_rows = m.rows.size();
  f.factor_rows = m.factors.size();
  f.path_coefficients = m.coef.size();
  f.speed_coefficients = m.speed.size() + m.speed_at.size();
  f.earth_knots = m.knots.size();
  f.bytes = f.states * sizeof(TimeDistance) + f.path_points * sizeof(PathPoint) + f.normal_rows * sizeof(NormalRow) +
            f.factor_rows * sizeof(FactorRow) + f.path_coefficients * sizeof(Vector3d) +
            f.speed_coefficients * sizeof(double) + f.earth_knots * sizeof(detail::EarthKnot);
  return f;
}

}  // namespace sumonav::sim
