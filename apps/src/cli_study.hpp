#pragma once
// The study as a CLI process runs it: SUMO in the supervised worker process, progress on
// stderr, information lines unless quiet, warnings always.

#include <atomic>

#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/study/study.hpp"

namespace sumonav::cli {

/// study::run_study with the CLI's hooks.
study::StudyOutcome run_cli_study(const scenarios::Scenario& s, const study::StudyOptions& o, bool quiet,
                                  const std::atomic<bool>& stop);

}  // namespace sumonav::cli
