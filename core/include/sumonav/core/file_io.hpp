#pragma once
// Writing result files so that a reader never sees half a file: content goes to a temporary
// file in the same directory, is flushed, and is renamed over the target in one step.

#include <cstddef>
#include <set>
#include <string>
#include <string_view>

namespace sumonav {

/// Checks that `path` can be created: its directory exists and is a directory. Throws
/// ConfigError naming `option` (e.g. "--model") and the path otherwise.
void check_writable_target(const std::string& path, const std::string& option);

/// The same for an output folder (what StagedDirectory will create): its parent exists and is
/// writable, and the folder itself does not exist or is an empty folder.
void check_writable_folder(const std::string& path, const std::string& option);

/// Writes `content` to `path` atomically (temporary file + rename). Throws Error with the path
/// and the system's reason when the directory is unwritable or the disk is full; the target is
/// then left as it was.
void write_file_atomically(const std::string& path, std::string_view content);

/// The whole content of a file, read into one buffer of its size (then on in chunks of
/// kReadChunkBytes for a pipe or a file without a size). Throws DataError naming the path when
/// it is a folder or cannot be opened or read.
std::string read_file(const std::string& path);

/// Bytes read at a time where a file's size is not known or not wanted whole [B].
inline constexpr std::size_t kReadChunkBytes = std::size_t{1} << 16;

/// "prefix<id>suffix" with characters a file name cannot carry replaced by '_', and "~2",
/// "~3", ... appended before the suffix when `used` already holds the name; records it in
/// `used`. Vehicle ids that differ only in such characters thus get distinct files.
std::string unique_file_name(std::set<std::string>& used, const std::string& prefix, const std::string& id,
                             const std::string& suffix);

}  // namespace sumonav

namespace sumonav {

/// An output folder that appears complete or not at all: files are written into a staging
/// folder beside the target, and commit() renames it into place. Destroying it uncommitted
/// removes the staging folder, so a failed run never leaves a half-written result.
class StagedDirectory {
 public:
  /// Throws ConfigError naming `option` when `final_path` exists and is not an empty folder,
  /// or its parent folder does not exist or is not writable.
  StagedDirectory(std::string final_path, const std::string& option);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /// Path of a file inside the staging folder.
  std::string file(const std::string& name) const;
  /// The staging folder itself.
  const std::string& staging_path() const noexcept { return staging_; }
  /// Moves the staging folder to the final path. Throws Error when the rename fails.
  void commit();
  const std::string& final_path() const noexcept { return final_; }

 private:
  std::string final_;
  std::string staging_;
  bool committed_ = false;
};

}  // namespace sumonav
