#pragma once
// The traffic-source options shared by the traffic-driven commands (truth, record, sensors,
// run): --replay, --traci-port, --traci-host and --launch.

#include <cxxopts.hpp>
#include <string>

#include "sumonav/study/traffic_input.hpp"

namespace sumonav::cli {

/// Adds --replay, --traci-port, --traci-host and --launch.
void add_source_options(cxxopts::Options& o);
/// Reads them; UsageError when more than one source is given.
study::SourceChoice source_choice(const cxxopts::ParseResult& a, const std::string& command);

}  // namespace sumonav::cli
