#include "cli_study.hpp"

#include <iostream>

#include "run_progress.hpp"
#include "traffic_worker.hpp"

namespace sumonav::cli {

study::StudyOutcome run_cli_study(const scenarios::Scenario& s, const study::StudyOptions& o, bool quiet,
                                  const std::atomic<bool>& stop) {
  RunProgress progress(study::progress_span_s(s), quiet);
  study::StudyHooks hooks;
  hooks.record_traffic = record_traffic_supervised;
  hooks.progress = [&progress](double position_s, std::size_t stored) { progress.update(position_s, stored); };
  hooks.info = [quiet](const std::string& line) {
    if (!quiet) std::cerr << line << "\n";
  };
  // Warnings are not progress: --quiet keeps them.
  hooks.warning = [&progress](const std::string& line) {
    progress.break_line();
    std::cerr << "warning: " << line << "\n";
  };
  study::StudyOutcome outcome = study::run_study(s, o, hooks, stop);
  if (!outcome.interrupted) progress.finish(outcome.units_stored);
  return outcome;
}

}  // namespace sumonav::cli
