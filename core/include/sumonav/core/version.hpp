#pragma once
// The program's name and version, as results.sqlite and a study's fingerprint record them.

namespace sumonav {

inline constexpr const char* kProgramVersion = "sumonav 0.1.0";

}  // namespace sumonav
