#pragma once
// The lifecycle of a study's folders. Work in progress lives in "<out>.partial": study.json
// (which study and shard it holds), scenario.yaml, work.sqlite (the committed work units) and
// traffic/ (one recording per traffic seed, or a ".failed" marker). The run folder appears
// complete at the end, by one rename; the work files are removed after it. docs/monte-carlo.md
// describes the folder and the resume.

#include <string>

namespace sumonav::study {

/// The folder holding a study's work in progress: `out` (trailing slashes dropped) + ".partial".
std::string partial_folder(const std::string& out);

/// What a work folder holds: the study (a fingerprint of everything that decides its results)
/// and the shard of it.
struct StudyIdentity {
  std::string fingerprint;
  int shard_index = 0;
  int shard_count = 1;
};

/// A stable 16-hex-digit FNV-1a fingerprint of `text`, the same in every process.
std::string fingerprint_of(const std::string& text);

/// Claims `partial` for `me`: creates it and its traffic/ folder and writes study.json, or, when
/// it exists, checks that study.json names the same study and shard. Throws ConfigError for
/// another study's folder (nothing in it is touched), a damaged study.json or a folder that
/// cannot be created.
void claim_work_folder(const std::string& partial, const StudyIdentity& me);

/// Moves the finished `partial` into place as `out` (replacing an existing empty folder), then
/// removes the work files (work.sqlite and its journal, study.json, traffic/) from it: a kill
/// before the rename resumes from the store. Throws Error when the rename fails.
void publish_run_folder(const std::string& partial, const std::string& out);

/// Removes a folder tree, ignoring errors (best-effort clean-up of a study that failed).
void remove_quietly(const std::string& path);

}  // namespace sumonav::study
