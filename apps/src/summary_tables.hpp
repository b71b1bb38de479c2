#pragma once
// The console tables of a run's summary.json.

#include <nlohmann/json.hpp>

namespace sumonav::cli {

/// The console tables of a summary (per scheme: outages scored, average RMS, improvement; with
/// Monte Carlo runs, the 95 % confidence intervals).
void print_summary_tables(const nlohmann::json& summary);

/// The console table of an ablation's summary.json: per slice and group, every method's mean
/// error with its 95 % interval and the KF-PCI-style gains over the KF.
void print_ablation_tables(const nlohmann::json& summary);

}  // namespace sumonav::cli
