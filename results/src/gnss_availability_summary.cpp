// The fleet's GNSS availability and its JSON (gnss_availability_summary.hpp).

#include "sumonav/results/gnss_availability_summary.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sumonav/core/errors.hpp"
#include "sumonav/results/monte_carlo_statistics.hpp"

namespace sumonav::results {
namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json share_json(long long part, long long whole) {
  return whole > 0 ? nlohmann::json(static_cast<double>(part) / static_cast<double>(whole)) : nlohmann::json(nullptr);
}

double median_of(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return quantile_type7(v, 0.5);
}

}  // namespace

std::vector<GnssAvailability> fleet_gnss_availability(const RunResults& run) {
  std::vector<GnssAvailability> fleet;
  std::vector<double> received_sum;
  std::vector<double> pdop_sum;
  std::vector<std::vector<double>> medians;
  for (const VehicleResult& v : run.vehicles) {
    if (v.gnss_availability.empty()) continue;
    if (fleet.empty()) {
      for (const GnssAvailability& a : v.gnss_availability) fleet.push_back({a.system, 0, 0, 0, 0.0, 0, 0.0, 0.0});
      received_sum.assign(fleet.size(), 0.0);
      pdop_sum.assign(fleet.size(), 0.0);
      medians.assign(fleet.size(), {});
    }
    if (v.gnss_availability.size() != fleet.size()) {
      throw DataError("gnss availability", "vehicle '" + v.vehicle + "' of run " + std::to_string(v.run) + " has " +
                                               std::to_string(v.gnss_availability.size()) + " rows, not " +
                                               std::to_string(fleet.size()));
    }
    for (std::size_t i = 0; i < fleet.size(); ++i) {
      const GnssAvailability& a = v.gnss_availability[i];
      if (a.system != fleet[i].system) {
        throw DataError("gnss availability", "vehicle '" + v.vehicle + "' of run " + std::to_string(v.run) +
                                                 " lists '" + a.system + "' where another lists '" + fleet[i].system +
                                                 "'");
      }
      fleet[i].epochs += a.epochs;
      fleet[i].lc_fix_epochs += a.lc_fix_epochs;
      fleet[i].tc_aiding_epochs += a.tc_aiding_epochs;
      fleet[i].pdop_epochs += a.pdop_epochs;
      if (a.epochs > 0) received_sum[i] += a.mean_received * static_cast<double>(a.epochs);
      if (a.pdop_epochs > 0) pdop_sum[i] += a.mean_pdop * static_cast<double>(a.pdop_epochs);
      if (std::isfinite(a.median_pdop)) medians[i].push_back(a.median_pdop);
    }
  }
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    GnssAvailability& f = fleet[i];
    f.mean_received = f.epochs > 0 ? received_sum[i] / static_cast<double>(f.epochs) : std::nan("");
    f.mean_pdop = f.pdop_epochs > 0 ? pdop_sum[i] / static_cast<double>(f.pdop_epochs) : std::nan("");
    f.median_pdop = median_of(medians[i]);
  }
  return fleet;
}

nlohmann::json gnss_availability_json(const std::vector<GnssAvailability>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const GnssAvailability& a : rows) {
    out.push_back({{"system", a.system},
                   {"epochs", a.epochs},
                   {"lc_fix_share", share_json(a.lc_fix_epochs, a.epochs)},
                   {"tc_aiding_share", share_json(a.tc_aiding_epochs, a.epochs)},
                   {"mean_received", number_or_null(a.mean_received)},
                   {"pdop_epochs", a.pdop_epochs},
                   {"mean_pdop", number_or_null(a.mean_pdop)},
                   {"median_pdop", number_or_null(a.median_pdop)}});
  }
  return out;
}

}  // namespace sumonav::results
