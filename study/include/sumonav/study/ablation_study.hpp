#pragma once
// The error-source ablation as a study mode (scenario `study: {ablation: [sources]}`,
// docs/monte-carlo.md "Error-source ablation"): one ordinary study per group of the listed
// sources switched on - "all", "none", "only-<source>" for each, and "without-<source>" for
// each (left out for two sources, where they repeat the "only" groups) - on one shared
// recording of the traffic and on common random numbers (sensors/error_sources.hpp), then the
// table comparing them (results/ablation.hpp).
//
// The ablation's folder: summary.json (the table), report.html (unless outputs.report is
// off), scenario.yaml, and groups/<group>/, each a complete run folder (results.sqlite always,
// since the table is read back from it). Work in progress lives in "<out>.partial" like any
// study's; an interrupted ablation resumes group by group, and within a group unit by unit.

#include <atomic>
#include <string>
#include <vector>

#include "sumonav/results/ablation.hpp"
#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/sensors/error_sources.hpp"
#include "sumonav/study/study.hpp"

namespace sumonav::study {

/// The groups of an ablation of `sources` (at least two, distinct), in the order they run:
/// all, none, only-<s> for each s, then without-<s> for each s when there are more than two.
/// `folder` is "groups/<name>". Throws ConfigError for fewer than two sources.
std::vector<results::AblationGroup> ablation_groups(const std::vector<sensors::ErrorSource>& sources);

/// The scenario of one group: `s` with the ablated sources not in group.on switched off, no
/// ablation of its own, and results.sqlite on.
scenarios::Scenario group_scenario(const scenarios::Scenario& s, const results::AblationGroup& group);

/// Runs (or resumes) the ablation of `s` into o.out; run_study() calls it. The outcome's
/// summary is the ablation's summary.json and units_stored counts the units of every group.
/// Throws like run_study().
StudyOutcome run_ablation_study(const scenarios::Scenario& s, const StudyOptions& o, const StudyHooks& hooks,
                                const std::atomic<bool>& stop);

}  // namespace sumonav::study
