#include "source_options.hpp"

#include "cli_support.hpp"

namespace sumonav::cli {

void add_source_options(cxxopts::Options& o) {
  // clang-format off
  o.add_options()
    ("replay", "take the traffic from this recording (sumonav record) instead of running SUMO",
     cxxopts::value<std::string>())
    ("traci-port", "read a SUMO or sumo-gui already running with --remote-port P (TraCI) instead "
     "of embedding SUMO; it must run the same scenario", cxxopts::value<std::string>())
    ("traci-host", "host of --traci-port (loopback)", cxxopts::value<std::string>()->default_value("localhost"))
    ("launch", "start this SUMO binary (e.g. sumo-gui, to watch the fleet) and read it over TraCI",
     cxxopts::value<std::string>());
  // clang-format on
}

study::SourceChoice source_choice(const cxxopts::ParseResult& a, const std::string& command) {
  study::SourceChoice choice;
  if (a.count("replay")) choice.replay = a["replay"].as<std::string>();
  if (a.count("traci-port")) choice.traci_port = static_cast<int>(int_in_range(a, "traci-port", 1, 65535));
  choice.traci_host = a["traci-host"].as<std::string>();
  if (a.count("launch")) choice.launch = a["launch"].as<std::string>();
  if ((choice.replay.empty() ? 0 : 1) + (choice.traci_port > 0 ? 1 : 0) + (choice.launch.empty() ? 0 : 1) > 1) {
    throw UsageError(command, "give at most one of --replay, --traci-port and --launch");
  }
  return choice;
}

}  // namespace sumonav::cli
