#pragma once
// The text a study's fingerprint is taken of (internal to the study library): the program
// version, the scenario file's text and every option that changes the results.

#include <string>

#include "sumonav/scenarios/scenario.hpp"
#include "sumonav/study/study.hpp"

namespace sumonav::study {

std::string study_identity_text(const scenarios::Scenario& s, const StudyOptions& o, const std::string& scenario_text);

}  // namespace sumonav::study
