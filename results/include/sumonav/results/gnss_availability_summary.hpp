#pragma once
// summary.json's GNSS availability of a multi-system run (docs/results.md "GNSS
// availability"): per drive and over the fleet, for each system alone and combined, the LC
// fix share, the TC aiding share, the satellites received and the PDOP (VehicleResult::
// gnss_availability). Shares 0..1, PDOP dimensionless.

#include <nlohmann/json.hpp>
#include <vector>

#include "sumonav/results/run_results.hpp"

namespace sumonav::results {

/// Over every drive that has availability rows (all runs and vehicles, scored or not): per
/// system, in the drives' order, the epochs, LC fix, TC aiding and PDOP epochs summed, the
/// satellites received averaged over all epochs and the PDOP over all epochs with one; the
/// median PDOP is the median of the drives' median PDOPs (each drive keeps its own median
/// only). Empty when no drive has rows. Throws DataError when two drives list different
/// systems.
std::vector<GnssAvailability> fleet_gnss_availability(const RunResults& run);

/// Rows as summary.json writes them: [{system, epochs, lc_fix_share, tc_aiding_share,
/// mean_received, pdop_epochs, mean_pdop, median_pdop}], null for a value that does not exist.
nlohmann::json gnss_availability_json(const std::vector<GnssAvailability>& rows);

}  // namespace sumonav::results
