#pragma once
// The outputs this process has begun and not finished: staging folders, temp files, SUMO's
// logs. A library never handles signals; the front end's interrupt handler asks this register
// to remove them, so that Ctrl-C or SIGTERM of any command leaves nothing half-written.

#include <string>
#include <vector>

namespace sumonav::pending_outputs {

/// Registers `path` (a file or a folder tree) as being written by this process. Thread-safe.
void add(const std::string& path);

/// Unregisters one registration of `path` (it was finished, moved into place or removed).
void remove(const std::string& path);

/// Removes every registered path from disk (best effort, whole trees) and returns them.
/// Meant for the last moments of an interrupted process: from then on discarding() is true.
std::vector<std::string> discard_all();

/// The same, unless the register is held at this moment (by the thread that is failing):
/// then nothing is removed. For a handler of a fatal signal.
std::vector<std::string> discard_all_if_free();

/// True once discard_all has begun: the process is ending for an interrupt, and no other path
/// of it should exit (its exit code and message are the interrupt's).
bool discarding() noexcept;

/// Registers a path for the lifetime of a scope.
class Guard {
 public:
  explicit Guard(std::string path) : path_(std::move(path)) { add(path_); }
  ~Guard() { remove(path_); }
  Guard(const Guard&) = delete;
  Guard& operator=(const Guard&) = delete;

 private:
  std::string path_;
};

}  // namespace sumonav::pending_outputs
