#pragma once
// The lifecycle of a study's folders. Work in progress lives in "<out>.partial": study.json
// (which study and shard it holds), study.lock (held by the process working in it),
// scenario.yaml, work.sqlite (the committed work units) and traffic/ (one recording per
// traffic seed). The run folder appears
// complete at the end, by one rename; the work files are removed after it. docs/monte-carlo.md
// describes the folder and the resume.

#include <string>
#include <vector>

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

/// An exclusive claim of a study's work folder, held until the claim is destroyed. Two
/// processes given the same --out at the same instant cannot both work in it: the claim takes
/// an advisory lock (flock) on `<partial>/study.lock` before it decides whether the folder is
/// new, and only the claim that began the study (found no study.json) may remove the folder.
class WorkFolderClaim {
 public:
  /// Creates `partial` (its parent must exist) and its traffic/ folder, locks it and writes
  /// study.json; or, when study.json exists, checks that it names the same study and shard
  /// and sweeps the temp files ("<name>.tmp.<pid>[.<n>]", with their journals) that killed
  /// processes left in the folder tree. Throws ConfigError for a folder another process holds
  /// (naming its pid), another study's folder (nothing in it is touched), a damaged
  /// study.json or a folder that cannot be created; Error when a full disk or an I/O error
  /// stops it.
  WorkFolderClaim(const std::string& partial, const StudyIdentity& me);
  ~WorkFolderClaim();
  WorkFolderClaim(const WorkFolderClaim&) = delete;
  WorkFolderClaim& operator=(const WorkFolderClaim&) = delete;

  /// True when this claim began the study: it made the folder (or found only what a killed
  /// claim leaves: study.lock, an empty traffic/). Only then may a failure remove the folder.
  bool began() const noexcept { return began_; }
  /// Removes the folder tree when this claim began it (renamed away first, under the lock);
  /// otherwise leaves it untouched. Call it only once nothing in this process writes there.
  void abandon() const noexcept;
  /// The temp files swept when the claim was taken (paths), for the resume's message.
  const std::vector<std::string>& swept() const noexcept { return swept_; }

 private:
  std::string partial_;
  int lock_fd_ = -1;
  bool began_ = false;
  std::vector<std::string> swept_;
};

/// Throws ConfigError when the run folder `out` exists and is not an empty folder: checked
/// again under the claim, since another process may have finished into it meanwhile.
void refuse_published_out(const std::string& out);

/// Moves the finished `partial` into place as `out` (replacing an existing empty folder), then
/// removes the work files (work.sqlite and its journal, study.json, study.lock, traffic/) from it: a kill
/// before the rename resumes from the store. Throws Error when the rename fails.
void publish_run_folder(const std::string& partial, const std::string& out);

/// Removes a folder tree, ignoring errors (best-effort clean-up of a study that failed).
void remove_quietly(const std::string& path);

}  // namespace sumonav::study
