#pragma once
// Navigation methods as data. Every (scheme, method) a study or a replay can run is one row of
// the registry: its id (the one spelling used by the scenario YAML, the CLI, file names, JSON
// keys and results.sqlite), a line for people, and the factory of its filter behind the one
// interface a navigation session feeds. Adding a method is its filter in nav/ plus one row
// (built_in_rows() in method_registry.cpp), or, from a test or a user's program, one call to
// MethodRegistry::add() before any session starts.
//
// Methods run in registry order, whatever order a scenario lists them in, so that outputs do
// not depend on how a list was written.

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sumonav/core/method_id.hpp"
#include "sumonav/core/types.hpp"
#include "sumonav/nav/kalman.hpp"
#include "sumonav/nav/kf_oracles.hpp"
#include "sumonav/nav/lc2d_kf_pci.hpp"
#include "sumonav/nav/pci_outage_diagnostics.hpp"
#include "sumonav/nav/tc3d_kf_pci.hpp"

namespace sumonav::nav {

/// The integration schemes: loosely coupled 2D RISS/GNSS (receiver fixes) and tightly coupled
/// 3D RISS/GNSS (pseudoranges and rates).
enum class Scheme { lc2d, tc3d };

/// "lc2d" or "tc3d".
std::string_view scheme_id(Scheme s) noexcept;

/// What every method's factory may read: the filters' and their PCI aiding's settings.
struct MethodSettings {
  Lc2dConfig lc2d_filter;
  PciAidingConfig lc2d_pci;
  Tc3dKfPciConfig tc3d;  ///< the TC KF-PCI; its `filter` is the TC KF's configuration too
};

/// A navigation method running on one vehicle, as a session feeds it: start once, then IMU,
/// odometer and GNSS in time order; the solution is read at output instants.
class NavMethod {
 public:
  virtual ~NavMethod() = default;
  /// Starts from `start` at `speed_mps`; `fix` is the starting epoch's fix (a tightly coupled
  /// method takes its receiver clock bias and drift).
  virtual void start(const NavSolution& start, double speed_mps, const GnssFix& fix) = 0;
  virtual void imu(const ImuSample& m) = 0;
  virtual void odometer(const OdoSample& m) = 0;
  /// One GNSS epoch: a loosely coupled method fuses its fix, a tightly coupled one its
  /// observations.
  virtual void gnss(const GnssEpoch& e) = 0;
  virtual NavSolution solution() const = 0;
  /// Hands `into` the Kalman update records (fused, rejected, resets) of the latest gnss()
  /// call, oldest first. A method reading another's filter (MethodRow::view) hands that
  /// filter's, so the session reads them once every method has had the epoch. The default:
  /// none (a method without measurement updates).
  virtual void updates(UpdateSink& into) const { static_cast<void>(into); }
  /// The truth at the time of the IMU sample that follows. Only oracle methods
  /// (MethodRow::oracle) are given it; the default ignores it.
  virtual void truth(const TruthSample& t) { static_cast<void>(t); }
  /// What the method's PCI did in each outage it saw since start(), oldest first; nullopt
  /// for a method without PCI (the default).
  virtual std::optional<std::vector<PciOutageDiagnostics>> pci_outages() const { return std::nullopt; }
  /// Which outages' entries pci_outages() keeps once they have ended (the default keeps all;
  /// a method without PCI ignores it).
  virtual void keep_pci_outages(const PciOutageRetention& retention) { static_cast<void>(retention); }
};

/// One registry row.
struct MethodRow {
  Scheme scheme = Scheme::lc2d;
  std::string id;       ///< lower-case words joined by '-' ("kf", "kf-pci")
  std::string summary;  ///< one line for people (help texts, docs)
  /// Makes the method's filter. Throws ConfigError for settings it cannot run with.
  std::function<std::unique_ptr<NavMethod>(const MethodSettings&)> make;
  /// Optional: when method `reads_from` (same scheme) runs too, its filter already computes
  /// this method's solution bit for bit, and `view` makes this method a reader of it instead
  /// of a second copy of the filter.
  std::string reads_from;
  std::function<std::unique_ptr<NavMethod>(const NavMethod& host)> view;
  /// An oracle reads the truth (NavMethod::truth and the observations' true-error labels): a
  /// ceiling, not a method a receiver could run. Its id, and only an oracle's, contains
  /// "oracle".
  bool oracle = false;
};

class MethodRegistry {
 public:
  /// Every row, built-in ones first, in the order methods run. Rows never move: a pointer
  /// from find() stays valid when rows are added.
  static const std::deque<MethodRow>& rows();
  /// The row of (scheme, id), or nullptr.
  static const MethodRow* find(Scheme scheme, std::string_view id);
  /// The distinct method ids over all schemes, in registry order.
  static std::vector<std::string> ids();
  /// Adds a row. Not thread-safe: call it before any session starts. Throws ConfigError for a
  /// malformed id, a row without a factory, a (scheme, id) already registered, a
  /// `reads_from` that names no registered row of the scheme, or an id that says "oracle"
  /// while the row is not one (or the reverse).
  static void add(MethodRow row);
};

/// Whether `id` is a well-formed method id (core/method_id.hpp).
using sumonav::is_method_id;

}  // namespace sumonav::nav
