// GNSS availability of received satellites: PDOP, the fix rule, their tally over epochs
// (gnss_availability.hpp).

#include "sumonav/sensors/gnss_availability.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sumonav/core/errors.hpp"
#include "sumonav/sensors/gnss_pvt.hpp"

namespace sumonav::sensors {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Three coordinates and at most one clock per system.
constexpr int kMaxUnknowns = 3 + static_cast<int>(kGnssSystemCount);
using NormalMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxUnknowns, kMaxUnknowns>;

double fraction(long long part, long long whole) {
  return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : kNaN;
}

}  // namespace

double pdop_of(const std::vector<double>& azimuth_rad, const std::vector<double>& elevation_rad) {
  if (azimuth_rad.size() != elevation_rad.size()) {
    throw DataError("pdop_of", std::to_string(azimuth_rad.size()) + " azimuths but " +
                                   std::to_string(elevation_rad.size()) + " elevations");
  }
  if (azimuth_rad.size() < 4) return kNaN;
  Eigen::Matrix4d n = Eigen::Matrix4d::Zero();
  for (std::size_t i = 0; i < azimuth_rad.size(); ++i) {
    const double ce = std::cos(elevation_rad[i]);
    const Eigen::Vector4d g(-ce * std::sin(azimuth_rad[i]), -ce * std::cos(azimuth_rad[i]), -std::sin(elevation_rad[i]),
                            1.0);
    n += g * g.transpose();
  }
  // G^T G is symmetric positive semi-definite: invert it through its eigen decomposition.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(n);
  if (eig.info() != Eigen::Success) return kNaN;
  const Eigen::Vector4d lambda = eig.eigenvalues();  // ascending
  if (!(lambda(3) > 0.0) || lambda(0) / lambda(3) < 1e-12) return kNaN;
  const Eigen::Matrix4d q = eig.eigenvectors() * lambda.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
  return std::sqrt(q(0, 0) + q(1, 1) + q(2, 2));
}

double pdop_of(const std::vector<double>& azimuth_rad, const std::vector<double>& elevation_rad,
               const std::vector<GnssSystem>& systems) {
  if (systems.size() != azimuth_rad.size() || elevation_rad.size() != azimuth_rad.size()) {
    throw DataError("pdop_of", std::to_string(azimuth_rad.size()) + " azimuths, " +
                                   std::to_string(elevation_rad.size()) + " elevations and " +
                                   std::to_string(systems.size()) + " systems");
  }
  // Clock columns in order of first appearance; a single system is pdop_of's 4 x 4 case.
  std::vector<GnssSystem> clocks;
  for (const GnssSystem g : systems) {
    if (std::find(clocks.begin(), clocks.end(), g) == clocks.end()) clocks.push_back(g);
  }
  if (clocks.size() <= 1) return pdop_of(azimuth_rad, elevation_rad);
  const int unknowns = 3 + static_cast<int>(clocks.size());
  if (static_cast<int>(azimuth_rad.size()) < satellites_needed_for_fix(static_cast<int>(clocks.size()))) return kNaN;
  NormalMatrix n = NormalMatrix::Zero(unknowns, unknowns);
  for (std::size_t i = 0; i < azimuth_rad.size(); ++i) {
    const double ce = std::cos(elevation_rad[i]);
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxUnknowns, 1> g =
        Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxUnknowns, 1>::Zero(unknowns);
    g(0) = -ce * std::sin(azimuth_rad[i]);
    g(1) = -ce * std::cos(azimuth_rad[i]);
    g(2) = -std::sin(elevation_rad[i]);
    g(3 + static_cast<int>(std::find(clocks.begin(), clocks.end(), systems[i]) - clocks.begin())) = 1.0;
    n += g * g.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<NormalMatrix> eig(n);
  if (eig.info() != Eigen::Success) return kNaN;
  const Eigen::SelfAdjointEigenSolver<NormalMatrix>::RealVectorType& lambda = eig.eigenvalues();  // ascending
  if (!(lambda(unknowns - 1) > 0.0) || lambda(0) / lambda(unknowns - 1) < 1e-12) return kNaN;
  const NormalMatrix q = eig.eigenvectors() * lambda.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
  return std::sqrt(q(0, 0) + q(1, 1) + q(2, 2));
}

EpochAvailability epoch_availability(const std::vector<ReceivedDirection>& received, double max_pdop) {
  EpochAvailability e;
  std::vector<double> az;
  std::vector<double> el;
  std::vector<GnssSystem> sys;
  PerSystem<std::vector<double>> az_of{};
  PerSystem<std::vector<double>> el_of{};
  for (const ReceivedDirection& s : received) {
    az.push_back(s.azimuth_rad);
    el.push_back(s.elevation_rad);
    sys.push_back(s.system);
    const std::size_t k = system_index(s.system);
    if (e.received_by_system[k]++ == 0) ++e.systems_received;
    az_of[k].push_back(s.azimuth_rad);
    el_of[k].push_back(s.elevation_rad);
  }
  const int count = static_cast<int>(received.size());
  e.pdop = pdop_of(az, el, sys);
  e.tc_aiding = count >= 1;
  e.lc_fix = count >= satellites_needed_for_fix(e.systems_received) && std::isfinite(e.pdop) && e.pdop <= max_pdop;
  for (std::size_t k = 0; k < kGnssSystemCount; ++k) {
    e.pdop_by_system[k] = pdop_of(az_of[k], el_of[k]);
    e.lc_fix_by_system[k] = e.received_by_system[k] >= satellites_needed_for_fix(1) &&
                            std::isfinite(e.pdop_by_system[k]) && e.pdop_by_system[k] <= max_pdop;
  }
  return e;
}

EpochAvailability epoch_availability(const GnssEpoch& epoch, double max_pdop) {
  std::vector<ReceivedDirection> received;
  received.reserve(epoch.observations.size());
  for (const GnssSatObservation& o : epoch.observations) received.push_back({o.system, o.azimuth_rad, o.elevation_rad});
  return epoch_availability(received, max_pdop);
}

double AvailabilityShare::mean_received() const noexcept {
  return epochs > 0 ? received_sum / static_cast<double>(epochs) : kNaN;
}
double AvailabilityShare::lc_fix_fraction() const noexcept { return fraction(lc_fix_epochs, epochs); }
double AvailabilityShare::tc_aiding_fraction() const noexcept { return fraction(tc_aiding_epochs, epochs); }

double AvailabilityShare::mean_pdop() const noexcept {
  if (pdops.empty()) return kNaN;
  double sum = 0.0;
  for (const double p : pdops) sum += p;
  return sum / static_cast<double>(pdops.size());
}

double AvailabilityShare::median_pdop() const {
  if (pdops.empty()) return kNaN;
  std::vector<double> v = pdops;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

void AvailabilityTally::add(const EpochAvailability& e) {
  int received = 0;
  for (std::size_t k = 0; k < kGnssSystemCount; ++k) {
    AvailabilityShare& s = by_system_[k];
    ++s.epochs;
    s.lc_fix_epochs += e.lc_fix_by_system[k] ? 1 : 0;
    s.tc_aiding_epochs += e.received_by_system[k] >= 1 ? 1 : 0;
    s.received_sum += e.received_by_system[k];
    if (std::isfinite(e.pdop_by_system[k])) s.pdops.push_back(e.pdop_by_system[k]);
    received += e.received_by_system[k];
  }
  ++combined_.epochs;
  combined_.lc_fix_epochs += e.lc_fix ? 1 : 0;
  combined_.tc_aiding_epochs += e.tc_aiding ? 1 : 0;
  combined_.received_sum += received;
  if (std::isfinite(e.pdop)) combined_.pdops.push_back(e.pdop);
}

}  // namespace sumonav::sensors
