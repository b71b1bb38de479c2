#pragma once
// Generic error-state Kalman filter core (seed section 7: closed loop, errors fed back to the
// mechanization after every update). Header-only, templated on the state size N; every object
// is fixed-size, so predict, update and discretize never touch the heap (a test checks it).
// The reference discretisations (Van Loan, Taylor series) are in kalman_discretisation_expm.hpp.
//
// Conventions (docs/kalman.md has the equations):
//   * x is the additive error-state correction: truth ~= nominal (+) x. The owner corrects its
//     nominal state with take_error(), which also zeroes x (closed loop).
//   * h (or H) is the Jacobian of the measurement with respect to x; the innovation handed to
//     an update is z - h(nominal). The filter fuses the residual nu = innovation - H x, which
//     equals the innovation whenever x was fed back (x == 0), and records that nu.
//   * Covariance updates use the Joseph form, evaluated as two rank-M corrections (O(N^2 M)),
//     followed by explicit symmetrisation. P is never repaired: a non-positive or non-finite
//     diagonal (optionally: a failed Cholesky factorisation) after predict or update throws
//     FilterError.
//   * Strong exception guarantee: whatever predict/update throws, x, P and the sink are left
//     as they were before the call.
//   * Non-finite inputs (phi, qd, h, innovation, r) throw DataError naming the measurement.
//   * Every update returns one UpdateRecord and hands it to the attached sink, if any.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "sumonav/core/chi_square.hpp"
#include "sumonav/core/errors.hpp"

namespace sumonav::nav {

/// The filter's numerics broke down (covariance lost positive definiteness, innovation
/// variance not positive). A runtime failure, not bad input: apps/ maps it to exit code 1.
class FilterError : public Error {
 public:
  explicit FilterError(const std::string& message) : Error(message) {}
};

/// Largest measurement dimension one (vector) update may have; bounds the record size.
inline constexpr int kMaxUpdateDof = 6;

// ---------------------------------------------------------------------------------------------
// Gating
// ---------------------------------------------------------------------------------------------

/// Innovation gate: an update is rejected when NIS > threshold. Build it once per measurement
/// type (the quantile is not cheap) and pass it to every update of that type.
struct GateConfig {
  /// NIS threshold (dimensionless); +inf disables the gate.
  double threshold = std::numeric_limits<double>::infinity();
  /// Degrees of freedom the threshold was computed for; 0 = any (disabled or custom).
  int dof = 0;
  /// P(chi-square(dof) <= threshold), in (0, 1); 0 when disabled or custom.
  double probability = 0.0;

  /// Gate at the chi-square quantile: accepts a consistent innovation with probability
  /// `probability` (e.g. 0.999). Throws ConfigError for probability outside (0, 1) or
  /// dof outside [1, kMaxUpdateDof].
  static GateConfig chi_square(double probability, int dof) {
    if (!(probability > 0.0 && probability < 1.0)) {
      throw ConfigError("gate.probability", "must be in (0, 1), got " + std::to_string(probability));
    }
    if (dof < 1 || dof > kMaxUpdateDof) {
      throw ConfigError("gate.dof",
                        "must be in [1, " + std::to_string(kMaxUpdateDof) + "], got " + std::to_string(dof));
    }
    GateConfig g;
    g.threshold = chi_square_quantile_upper(1.0 - probability, static_cast<double>(dof));
    g.dof = dof;
    g.probability = probability;
    return g;
  }

  /// Every finite innovation is fused.
  static GateConfig disabled() { return GateConfig{}; }

  bool enabled() const noexcept { return std::isfinite(threshold); }
};

// ---------------------------------------------------------------------------------------------
// Update records and sinks
// ---------------------------------------------------------------------------------------------

/// One record per measurement update, fused or rejected (PX4 EKF2's innovation/test-ratio
/// record). For a vector update of M components, innovation[i] and variance[i] (i < dof) are
/// the per-component residual and the diagonal of S; nis is over all M dof. Entries at
/// i >= dof are zero.
struct UpdateRecord {
  std::string_view tag;                            ///< measurement name; must have static storage (a string literal)
  int index = -1;                                  ///< sub-identifier chosen by the owner (e.g. PRN), -1 if none
  int group = -1;                                  ///< owner's second sub-identifier (e.g. system index), -1 if none
  double t_s = 0.0;                                ///< filter time at the update [s] (see ErrorStateKf::set_time)
  int dof = 0;                                     ///< number of measurement components M
  std::array<double, kMaxUpdateDof> innovation{};  ///< nu = innovation - H x [measurement unit]
  std::array<double, kMaxUpdateDof> variance{};    ///< diag(S), S = H P H^T + R [unit^2]
  double nis = 0.0;                                ///< nu^T S^-1 nu [-]
  double threshold = 0.0;                          ///< gate threshold used [-]; +inf when the gate was disabled
  double test_ratio = 0.0;                         ///< nis / threshold (> 1 means rejected); 0 when disabled
  bool fused = false;                              ///< true: state and covariance were updated; false: rejected
  bool reset = false;  ///< a restart of the filter's covariance from a fix (dof 0), not a measurement update
};
static_assert(std::is_trivially_copyable_v<UpdateRecord>, "records are copied into rings");

/// Receives every update record. Implementations must not throw and should not allocate per
/// record (the filter promises an allocation-free update path only with such a sink;
/// UpdateRecordRing allocates only while its storage grows, and not once reserved).
class UpdateSink {
 public:
  virtual ~UpdateSink() = default;
  virtual void on_update(const UpdateRecord& record) noexcept = 0;

 protected:
  UpdateSink() = default;
  UpdateSink(const UpdateSink&) = default;
  UpdateSink& operator=(const UpdateSink&) = default;
};

/// Ring of the most recent records, at most Capacity; the oldest is overwritten when full (the
/// owner drains it often enough, e.g. once per GNSS epoch, or reads `overwritten()`). Its
/// storage grows to the most records it has held at once (never beyond Capacity) and stays
/// there, so a filter's ring costs what its epochs need (a GPS-only TC epoch: two records per
/// satellite, not the 128 four systems may take) and, once grown, records without allocating;
/// reserve() grows it ahead. Growing is the only allocation; its failure terminates (a sink
/// does not throw).
template <std::size_t Capacity>
class UpdateRecordRing final : public UpdateSink {
  static_assert(Capacity > 0, "ring capacity must be positive");

 public:
  UpdateRecordRing() = default;
  UpdateRecordRing(const UpdateRecordRing&) = default;
  UpdateRecordRing& operator=(const UpdateRecordRing&) = default;
  // A moved-from ring is empty (and counts nothing), not a size over no storage.
  UpdateRecordRing(UpdateRecordRing&& o) noexcept
      : buffer_(std::move(o.buffer_)),
        first_(std::exchange(o.first_, 0)),
        size_(std::exchange(o.size_, 0)),
        total_(std::exchange(o.total_, 0)),
        overwritten_(std::exchange(o.overwritten_, 0)) {}
  UpdateRecordRing& operator=(UpdateRecordRing&& o) noexcept {
    if (this == &o) return *this;  // a vector moved into itself may be left empty
    buffer_ = std::move(o.buffer_);
    first_ = std::exchange(o.first_, 0);
    size_ = std::exchange(o.size_, 0);
    total_ = std::exchange(o.total_, 0);
    overwritten_ = std::exchange(o.overwritten_, 0);
    return *this;
  }
  ~UpdateRecordRing() override = default;

  void on_update(const UpdateRecord& record) noexcept override {
    if (size_ == buffer_.size() && size_ < Capacity) grow(size_ + 1);
    buffer_[(first_ + size_) % buffer_.size()] = record;
    if (size_ < Capacity) {
      ++size_;
    } else {
      first_ = (first_ + 1) % Capacity;
      ++overwritten_;
    }
    ++total_;
  }
  std::size_t size() const noexcept { return size_; }
  static constexpr std::size_t capacity() noexcept { return Capacity; }
  bool empty() const noexcept { return size_ == 0; }
  /// i-th oldest record held, i < size().
  const UpdateRecord& operator[](std::size_t i) const noexcept { return buffer_[(first_ + i) % buffer_.size()]; }
  /// The newest record; size() must be > 0.
  const UpdateRecord& back() const noexcept { return (*this)[size_ - 1]; }
  /// Removes and returns the oldest record; size() must be > 0.
  UpdateRecord pop_front() noexcept {
    const UpdateRecord r = buffer_[first_];
    first_ = (first_ + 1) % buffer_.size();
    --size_;
    return r;
  }
  void clear() noexcept { first_ = size_ = 0; }
  /// Grows the storage to hold at least min(records, Capacity) records without allocating
  /// again (at least doubling it when it grows, never beyond Capacity).
  void reserve(std::size_t records) {
    if (records > buffer_.size()) grow(records);
  }
  /// Records the storage holds before it grows again (<= Capacity).
  std::size_t allocated() const noexcept { return buffer_.size(); }
  /// Records ever received / lost to overwriting, since construction.
  std::uint64_t total() const noexcept { return total_; }
  std::uint64_t overwritten() const noexcept { return overwritten_; }

 private:
  // Oldest first at index 0, then at least doubled (bounded by Capacity).
  void grow(std::size_t records) {
    const std::size_t target = std::min(Capacity, std::max({records, 2 * buffer_.size(), std::size_t{4}}));
    if (target <= buffer_.size()) return;
    std::rotate(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(first_), buffer_.end());
    first_ = 0;
    buffer_.reserve(target);  // exactly: resize alone may take more than Capacity
    buffer_.resize(target);
  }

  std::vector<UpdateRecord> buffer_;
  std::size_t first_ = 0;
  std::size_t size_ = 0;
  std::uint64_t total_ = 0;
  std::uint64_t overwritten_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Discretisation of the continuous error model  dx/dt = F x + G w,  E[w w^T] = Q delta(t)
// ---------------------------------------------------------------------------------------------

template <int N>
struct Discrete {
  Eigen::Matrix<double, N, N> phi;  ///< transition matrix over dt
  Eigen::Matrix<double, N, N> qd;   ///< discrete process noise covariance over dt
};

namespace detail {

/// True when every entry is finite. An infinite or NaN entry times 0 is NaN, which no sum loses,
/// so one packet-wise sum tests the whole matrix without a branch per entry (the filters test
/// 10 x 10 matrices at 10 Hz; Eigen 3.4's allFinite(), an unrolled all() of the comparisons,
/// measured no faster than the entry-by-entry loop in the fleet benchmark's profile).
template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  return !std::isnan((m.array() * 0.0).sum());
}

template <typename Derived>
void require_finite(const Eigen::MatrixBase<Derived>& m, std::string_view what, std::string_view where) {
  if (all_finite(m)) return;  // the loop below only finds the entry to name
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!std::isfinite(m(i, j))) {
        std::ostringstream os;
        os.precision(17);
        os << what << "(" << i << ", " << j << ") is not finite: " << m(i, j);
        throw DataError(std::string(where), os.str());
      }
    }
  }
}

inline void require_finite(double v, std::string_view what, std::string_view where) {
  if (!std::isfinite(v)) {
    std::ostringstream os;
    os.precision(17);
    os << what << " is not finite: " << v;
    throw DataError(std::string(where), os.str());
  }
}

/// P <- (P + P^T) / 2, exactly symmetric afterwards.
template <int N>
void symmetrize(Eigen::Matrix<double, N, N>& p) noexcept {
  for (int j = 0; j < N; ++j) {
    for (int i = j + 1; i < N; ++i) {
      const double m = 0.5 * (p(i, j) + p(j, i));
      p(i, j) = m;
      p(j, i) = m;
    }
  }
}

template <int N>
void check_inputs(const Eigen::Matrix<double, N, N>& f, const Eigen::Matrix<double, N, N>& qc, double dt) {
  require_finite(f, "F", "discretize");
  require_finite(qc, "G Q G^T", "discretize");
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw DataError("discretize", "dt must be finite and > 0, got " + std::to_string(dt));
  }
}

}  // namespace detail

/// Cheap first-order discretisation: phi = I + F dt, qd = Qc dt (local errors O(dt^2) in
/// both). With `trapezoidal`, qd = (phi Qc phi^T + Qc) dt / 2 instead (local error O(dt^3)).
/// docs/kalman.md quantifies both against Van Loan.
template <int N>
Discrete<N> discretize_first_order(const Eigen::Matrix<double, N, N>& f, const Eigen::Matrix<double, N, N>& qc,
                                   double dt, bool trapezoidal) {
  detail::check_inputs<N>(f, qc, dt);
  using Mat = Eigen::Matrix<double, N, N>;
  Discrete<N> d;
  d.phi = Mat::Identity() + f * dt;
  if (trapezoidal) {
    const Mat tmp = d.phi.lazyProduct(qc);
    d.qd = tmp.lazyProduct(d.phi.transpose());
    d.qd += qc;
    d.qd *= 0.5 * dt;
  } else {
    d.qd = qc * dt;
  }
  detail::symmetrize<N>(d.qd);
  return d;
}

// ---------------------------------------------------------------------------------------------
// The filter
// ---------------------------------------------------------------------------------------------

/// How thoroughly P is checked after each predict and fused update.
enum class CovarianceCheck {
  diagonal,  ///< every P(i, i) finite and > 0, every entry finite: O(N^2), the default
  cholesky,  ///< additionally a Cholesky factorisation must succeed (P numerically SPD): O(N^3)
};

template <int N>
class ErrorStateKf {
  static_assert(N >= 1 && N <= 64, "state size out of the range this core is meant for");

 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  using Row = Eigen::Matrix<double, 1, N>;
  static constexpr int kSize = N;

  /// x = 0, P = p0 (validated: finite, positive diagonal, symmetrised), time t0_s.
  explicit ErrorStateKf(const Mat& p0, double t0_s = 0.0) { reset(p0, t0_s); }

  /// Restarts the filter: x = 0, P = p0, time t0_s. Throws DataError for a non-finite p0 and
  /// FilterError for a non-positive diagonal or an asymmetric p0 (relative 1e-9).
  void reset(const Mat& p0, double t0_s = 0.0) {
    detail::require_finite(p0, "P0", "ErrorStateKf::reset");
    const double scale = p0.cwiseAbs().maxCoeff();
    if ((p0 - p0.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) {
      throw FilterError("ErrorStateKf::reset: P0 is not symmetric");
    }
    Mat p_new = p0;
    detail::symmetrize<N>(p_new);
    check_covariance(p_new, "reset");
    x_.setZero();
    p_ = p_new;
    t_s_ = t0_s;
  }

  /// Stamps subsequent update records [s]; the owner advances it with its mechanization.
  void set_time(double t_s) noexcept { t_s_ = t_s; }
  double time_s() const noexcept { return t_s_; }

  /// Selects the covariance check (default diagonal). A failed check throws FilterError.
  void set_covariance_check(CovarianceCheck check) noexcept { check_ = check; }
  CovarianceCheck covariance_check() const noexcept { return check_; }

  /// Attaches (or, with nullptr, detaches) the record sink; not owned, must outlive its use.
  void set_sink(UpdateSink* sink) noexcept { sink_ = sink; }

  const Vec& x() const noexcept { return x_; }
  const Mat& P() const noexcept { return p_; }

  /// Time update: x = phi x, P = phi P phi^T + qd, symmetrised. Throws DataError for
  /// non-finite phi or qd, FilterError when P loses a positive finite diagonal.
  void predict(const Mat& phi, const Mat& qd) {
    detail::require_finite(phi, "phi", "ErrorStateKf::predict");
    detail::require_finite(qd, "qd", "ErrorStateKf::predict");
    // Coefficient-based (lazy) products: for the filters' N <= 16, Eigen's blocked GEMM spends
    // more in packing than in arithmetic (perf: 35 % of the TC filter's time).
    const Mat tmp = phi.lazyProduct(p_);
    Mat p_new = tmp.lazyProduct(phi.transpose());
    p_new += qd;
    detail::symmetrize<N>(p_new);
    check_covariance(p_new, "predict");
    const Vec x_new = phi * x_;
    x_ = x_new;
    p_ = p_new;
  }

  void predict(const Discrete<N>& d) { predict(d.phi, d.qd); }

  /// Scalar measurement update. `innovation` = z - h(nominal); `r` > 0 its noise variance.
  /// Fused unless the gate rejects it; a rejected update leaves x and P bit-identical.
  UpdateRecord update_scalar(const Row& h, double innovation, double r, const GateConfig& gate, std::string_view tag,
                             int index = -1, int group = -1) {
    detail::require_finite(h, "h", tag);
    detail::require_finite(innovation, "innovation", tag);
    detail::require_finite(r, "r", tag);
    if (!(r > 0.0)) throw DataError(std::string(tag), "r must be > 0, got " + std::to_string(r));
    check_gate_dof(gate, 1, tag);

    const Vec ph = p_ * h.transpose();  // P h^T
    const double s = h.dot(ph) + r;
    if (!(s > 0.0) || !std::isfinite(s)) {
      throw FilterError(std::string(tag) + ": innovation variance S = " + std::to_string(s) + " is not positive");
    }
    const double nu = innovation - h.dot(x_);
    UpdateRecord rec = make_record(tag, index, 1, gate);
    rec.group = group;
    rec.innovation[0] = nu;
    rec.variance[0] = s;
    rec.nis = nu * nu / s;
    finish_gate(rec, gate);
    if (rec.fused) {
      const Vec k = ph / s;
      // Joseph form, P = (I - k h) P (I - k h)^T + k r k^T, as two rank-1 corrections:
      //   B = (I - k h) P = P - k (h P);   P = B (I - k h)^T + r k k^T = B - (B h^T) k^T + r k k^T
      Mat b = p_;
      b.noalias() -= k * ph.transpose();  // h P = (P h^T)^T, P symmetric
      const Vec bh = b * h.transpose();
      Mat p_new = b;
      p_new.noalias() -= bh * k.transpose();
      p_new.noalias() += (r * k) * k.transpose();
      detail::symmetrize<N>(p_new);
      check_covariance(p_new, tag);
      x_ += k * nu;
      p_ = p_new;
    }
    emit(rec);
    return rec;
  }

  /// Vector update of M components (1 <= M <= kMaxUpdateDof): S = H P H^T + R (Cholesky),
  /// K = P H^T S^-1, NIS = nu^T S^-1 nu over M dof; one record with per-component values.
  template <int M>
  UpdateRecord update(const Eigen::Matrix<double, M, N>& h, const Eigen::Matrix<double, M, 1>& innovation,
                      const Eigen::Matrix<double, M, M>& r, const GateConfig& gate, std::string_view tag,
                      int index = -1, int group = -1) {
    static_assert(M >= 1 && M <= kMaxUpdateDof, "measurement size out of range");
    using MatM = Eigen::Matrix<double, M, M>;
    using MatMN = Eigen::Matrix<double, M, N>;
    using VecM = Eigen::Matrix<double, M, 1>;
    detail::require_finite(h, "H", tag);
    detail::require_finite(innovation, "innovation", tag);
    detail::require_finite(r, "R", tag);
    check_gate_dof(gate, M, tag);
    for (int i = 0; i < M; ++i) {
      if (!(r(i, i) > 0.0)) {
        throw DataError(std::string(tag), "R(" + std::to_string(i) + ", " + std::to_string(i) + ") must be > 0, got " +
                                              std::to_string(r(i, i)));
      }
    }

    const MatMN hp = h * p_;  // H P
    MatM s;
    s.noalias() = hp * h.transpose();
    s += r;
    const Eigen::LLT<MatM> llt(s);
    if (llt.info() != Eigen::Success) {
      throw FilterError(std::string(tag) + ": innovation covariance S is not positive definite");
    }
    const VecM nu = innovation - h * x_;
    UpdateRecord rec = make_record(tag, index, M, gate);
    rec.group = group;
    for (int i = 0; i < M; ++i) {
      rec.innovation[static_cast<std::size_t>(i)] = nu(i);
      rec.variance[static_cast<std::size_t>(i)] = s(i, i);
    }
    const VecM w = llt.matrixL().solve(nu);
    rec.nis = w.squaredNorm();
    finish_gate(rec, gate);
    if (rec.fused) {
      const MatMN kt = llt.solve(hp);  // K^T = S^-1 H P  (S, P symmetric)
      // Joseph form as two rank-M corrections (see update_scalar).
      Mat b = p_;
      b.noalias() -= kt.transpose() * hp;
      const MatMN hbt = h * b.transpose();  // (B H^T)^T
      Mat p_new = b;
      p_new.noalias() -= hbt.transpose() * kt;
      const MatMN rkt = r * kt;
      p_new.noalias() += kt.transpose() * rkt;
      detail::symmetrize<N>(p_new);
      check_covariance(p_new, tag);
      x_.noalias() += kt.transpose() * nu;
      p_ = p_new;
    }
    emit(rec);
    return rec;
  }

  /// Closed-loop feedback (seed section 7): returns the error estimate and zeroes it. The
  /// owner applies it to its nominal state; P is unchanged (additive reset, Jacobian I).
  Vec take_error() noexcept {
    const Vec e = x_;
    x_.setZero();
    return e;
  }

 private:
  void check_covariance(const Mat& p, std::string_view where) const {
    for (int i = 0; i < N; ++i) {
      const double d = p(i, i);
      if (!(d > 0.0) || !std::isfinite(d)) {
        std::ostringstream os;
        os.precision(17);
        os << "covariance lost positive definiteness after " << where << ": P(" << i << ", " << i << ") = " << d;
        throw FilterError(os.str());
      }
    }
    if (!detail::all_finite(p)) {  // the loop only finds the entry to name
      for (int j = 0; j < N; ++j) {
        for (int i = 0; i < N; ++i) {
          if (!std::isfinite(p(i, j))) {
            std::ostringstream os;
            os.precision(17);
            os << "covariance not finite after " << where << ": P(" << i << ", " << j << ") = " << p(i, j);
            throw FilterError(os.str());
          }
        }
      }
    }
    if (check_ == CovarianceCheck::cholesky && Eigen::LLT<Mat>(p).info() != Eigen::Success) {
      throw FilterError("covariance lost positive definiteness after " + std::string(where) +
                        ": Cholesky factorisation failed");
    }
  }

  static void check_gate_dof(const GateConfig& gate, int m, std::string_view tag) {
    if (gate.dof != 0 && gate.dof != m) {
      throw ConfigError(std::string(tag), "gate built for " + std::to_string(gate.dof) + " dof used on a " +
                                              std::to_string(m) + "-component update");
    }
  }

  UpdateRecord make_record(std::string_view tag, int index, int dof, const GateConfig& gate) const noexcept {
    UpdateRecord rec;
    rec.tag = tag;
    rec.index = index;
    rec.t_s = t_s_;
    rec.dof = dof;
    rec.threshold = gate.threshold;
    return rec;
  }

  static void finish_gate(UpdateRecord& rec, const GateConfig& gate) noexcept {
    if (gate.enabled()) {
      rec.test_ratio = rec.nis / gate.threshold;
      rec.fused = rec.nis <= gate.threshold;
    } else {
      rec.test_ratio = 0.0;
      rec.fused = true;
    }
  }

  void emit(const UpdateRecord& rec) noexcept {
    if (sink_ != nullptr) sink_->on_update(rec);
  }

  Vec x_ = Vec::Zero();
  Mat p_ = Mat::Identity();
  double t_s_ = 0.0;
  UpdateSink* sink_ = nullptr;
  CovarianceCheck check_ = CovarianceCheck::diagonal;
};

}  // namespace sumonav::nav
