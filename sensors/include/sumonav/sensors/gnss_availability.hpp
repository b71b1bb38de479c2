#pragma once
// GNSS availability from the satellites an antenna receives: at one epoch, whether a loosely
// coupled fix exists (satellites_needed_for_fix(systems received) satellites, three plus one
// receiver clock per system, and a PDOP <= max_pdop) and tightly coupled aiding (>= 1
// satellite), with the PDOP of one receiver clock per system; for all systems together and for
// each system alone (4 of its satellites and its own PDOP). Over epochs, the shares of both,
// the mean satellites received and the mean and median PDOP. One definition for
// `sumonav canyon`'s survey (canyon_survey.hpp, geometry) and `sumonav run`'s report (the
// receiver's own observations, docs/results.md "GNSS availability").
//
// Directions: ENU azimuth clockwise from true north and elevation [rad].

#include <array>
#include <cstddef>
#include <vector>

#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/types.hpp"

namespace sumonav::sensors {

/// Per-system figures, indexed by system_index.
template <class T>
using PerSystem = std::array<T, kGnssSystemCount>;

/// PDOP of satellites in the given directions (ENU azimuth, elevation [rad]) for the four
/// unknowns position and clock: sqrt(trace of the position block of (G^T G)^-1), rows of G
/// (-cos el sin az, -cos el cos az, -sin el, 1). NaN with fewer than four directions or a
/// singular geometry (reciprocal condition number of G^T G below 1e-12).
double pdop_of(const std::vector<double>& azimuth_rad, const std::vector<double>& elevation_rad);

/// PDOP with one receiver clock per distinct system among `systems` (one per direction): rows
/// of G (-cos el sin az, -cos el cos az, -sin el, then 1 in the column of the direction's
/// system), sqrt(trace of the position block of (G^T G)^-1). The same as pdop_of for a single
/// system; NaN with fewer directions than satellites_needed_for_fix(distinct systems) or a
/// singular geometry (as pdop_of). Throws DataError when the three lists differ in length.
double pdop_of(const std::vector<double>& azimuth_rad, const std::vector<double>& elevation_rad,
               const std::vector<GnssSystem>& systems);

/// One received satellite's direction.
struct ReceivedDirection {
  GnssSystem system = GnssSystem::gps;
  double azimuth_rad = 0.0;    ///< clockwise from true north
  double elevation_rad = 0.0;  ///< above the horizon
};

/// Availability at one epoch.
struct EpochAvailability {
  /// Of the received satellites, with one receiver clock per system received; NaN with fewer
  /// than satellites_needed_for_fix(systems_received).
  double pdop = 0.0;
  bool lc_fix = false;                  ///< received >= satellites_needed_for_fix(systems_received), pdop <= max_pdop
  bool tc_aiding = false;               ///< received >= 1
  int systems_received = 0;             ///< distinct systems among the received satellites
  PerSystem<int> received_by_system{};  ///< received satellites of each system
  PerSystem<double> pdop_by_system{};   ///< of each system's received satellites alone; NaN below 4
  PerSystem<bool> lc_fix_by_system{};   ///< each system alone: received >= 4 and its pdop <= max_pdop
};

/// The availability of one epoch's received satellites (any order). `max_pdop` > 0.
EpochAvailability epoch_availability(const std::vector<ReceivedDirection>& received, double max_pdop);
/// The availability of a receiver epoch's observations (the satellites it received).
EpochAvailability epoch_availability(const GnssEpoch& epoch, double max_pdop);

/// Epochs counted for all systems together or for one system alone.
struct AvailabilityShare {
  long long epochs = 0;
  long long lc_fix_epochs = 0;
  long long tc_aiding_epochs = 0;  ///< one system alone: epochs with >= 1 of its satellites
  double received_sum = 0.0;       ///< satellites received, summed over the epochs
  std::vector<double> pdops;       ///< the finite PDOPs, in epoch order

  double mean_received() const noexcept;       ///< NaN without an epoch
  double lc_fix_fraction() const noexcept;     ///< 0..1; NaN without an epoch
  double tc_aiding_fraction() const noexcept;  ///< 0..1; NaN without an epoch
  double mean_pdop() const noexcept;           ///< over the epochs with a finite PDOP; NaN when none
  /// Over the epochs with a finite PDOP (the mean of the middle two for an even count); NaN
  /// when none.
  double median_pdop() const;
};

/// Availability summed over epochs, combined and per system. Keeps each epoch's PDOPs for the
/// medians (8 bytes per epoch and system).
class AvailabilityTally {
 public:
  void add(const EpochAvailability& e);
  const AvailabilityShare& combined() const noexcept { return combined_; }
  const AvailabilityShare& system(GnssSystem s) const noexcept { return by_system_[system_index(s)]; }

 private:
  AvailabilityShare combined_;
  PerSystem<AvailabilityShare> by_system_{};
};

}  // namespace sumonav::sensors
