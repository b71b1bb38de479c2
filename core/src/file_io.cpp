#include "sumonav/core/file_io.hpp"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <signal.h>
#include <unistd.h>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/pending_outputs.hpp"

namespace sumonav {

namespace fs = std::filesystem;

void check_writable_target(const std::string& path, const std::string& option) {
  if (path.empty()) throw ConfigError(option, "output path is empty");
  if (path.back() == '/')
    throw ConfigError(option, "'" + path + "' ends in '/': a file name is expected, not a folder");
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw ConfigError(option, "cannot write '" + path + "': directory '" + dir.string() + "' does not exist");
  }
  if (fs::is_directory(target, ec)) {
    throw ConfigError(option, "cannot write '" + path + "': it is a directory");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw ConfigError(option, "cannot write '" + path + "': directory '" + dir.string() + "' is not writable");
  }
}

void check_writable_folder(const std::string& given, const std::string& option) {
  if (given.empty()) throw ConfigError(option, "output path is empty");
  std::string path = given;
  while (path.size() > 1 && path.back() == '/') path.pop_back();  // "new/" names the folder "new"
  const fs::path target(path);
  std::error_code ec;
  if (fs::exists(target, ec)) {
    if (!fs::is_directory(target, ec)) throw ConfigError(option, "cannot write '" + path + "': it is a file");
    if (!fs::is_empty(target, ec)) {
      throw ConfigError(option, "'" + path + "' exists and is not empty: choose another folder");
    }
  }
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) {
    throw ConfigError(option, "cannot write '" + path + "': directory '" + dir.string() + "' does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw ConfigError(option, "cannot write '" + path + "': directory '" + dir.string() + "' is not writable");
  }
}

void write_file_atomically(const std::string& path, std::string_view content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const pending_outputs::Guard pending(tmp);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) {
    throw Error("cannot create '" + tmp + "': " + std::strerror(errno));
  }
  const std::size_t written = std::fwrite(content.data(), 1, content.size(), f);
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const int saved_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (written != content.size() || !flushed || !closed) {
    std::remove(tmp.c_str());
    throw Error("cannot write '" + path + "': " + std::strerror(saved_errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(tmp.c_str());
    throw Error("cannot move '" + tmp + "' to '" + path + "': " + std::strerror(rename_errno));
  }
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw DataError(path, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path, "cannot open file (does it exist and is it readable?)");
  // One buffer of the file's size: copying the stream into a string stream held up to three
  // times the file at once (the stream's doubling buffer, then its copy), 51 MB for an 18 MB net.
  const auto read_error = [&path] { return DataError(path, "cannot read file (an input/output error)"); };
  std::string text;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size >= 0) {
    if (!in.seekg(0, std::ios::beg)) throw read_error();
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), static_cast<std::streamsize>(size));
    if (in.bad()) throw read_error();
    text.resize(static_cast<std::size_t>(in.gcount()));
    // The usual end: all of it read, nothing after (no growth, so no copy of the buffer).
    if (in && in.peek() == std::char_traits<char>::eof()) {
      if (in.bad()) throw read_error();
      return text;
    }
  }
  // Not seekable (a pipe), sized 0 with content (/proc), or grown while being read: on to the
  // end, a chunk at a time.
  in.clear();
  std::size_t have = text.size();
  do {
    text.resize(have + kReadChunkBytes);
    in.read(text.data() + have, static_cast<std::streamsize>(kReadChunkBytes));
    have += static_cast<std::size_t>(in.gcount());
  } while (in);
  if (in.bad()) throw read_error();
  text.resize(have);
  return text;
}

}  // namespace sumonav

namespace sumonav {
namespace {

// "<final>.partial-<pid>" folders of processes that no longer exist (killed with SIGKILL, which
// no handler sees) are removed before a new attempt at the same output.
void remove_abandoned_staging(const std::string& final_path) {
  const fs::path target(final_path);
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = target.filename().string() + ".partial-";
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.find_first_not_of("0123456789") != std::string::npos || pid_text.size() > 9) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid <= 0 || (::kill(pid, 0) != 0 && errno == ESRCH)) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
}

}  // namespace

StagedDirectory::StagedDirectory(std::string final_path, const std::string& option) : final_(std::move(final_path)) {
  if (final_.empty()) throw ConfigError(option, "output folder path is empty");
  while (final_.size() > 1 && final_.back() == '/') final_.pop_back();
  const fs::path target(final_);
  std::error_code ec;
  if (fs::exists(target, ec)) {
    if (!fs::is_directory(target, ec) || !fs::is_empty(target, ec)) {
      throw ConfigError(option, "output folder '" + final_ + "' already exists and is not empty; choose another --out");
    }
  }
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) {
    fs::create_directories(parent, ec);
    if (ec) {
      throw ConfigError(option, "cannot create folder '" + parent.string() + "': " + ec.message());
    }
  }
  if (::access(parent.c_str(), W_OK) != 0) {
    throw ConfigError(option, "folder '" + parent.string() + "' is not writable");
  }
  remove_abandoned_staging(final_);
  staging_ = final_ + ".partial-" + std::to_string(::getpid());
  fs::remove_all(staging_, ec);
  pending_outputs::add(staging_);
  fs::create_directory(staging_, ec);
  if (ec) {
    pending_outputs::remove(staging_);
    throw Error("cannot create folder '" + staging_ + "': " + ec.message());
  }
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
    pending_outputs::remove(staging_);
  }
}

std::string StagedDirectory::file(const std::string& name) const { return (fs::path(staging_) / name).string(); }

void StagedDirectory::commit() {
  std::error_code ec;
  if (fs::is_directory(final_, ec)) fs::remove(final_, ec);  // empty, checked at construction
  fs::rename(staging_, final_, ec);
  if (ec) throw Error("cannot move '" + staging_ + "' to '" + final_ + "': " + ec.message());
  committed_ = true;
  pending_outputs::remove(staging_);
}

std::string unique_file_name(std::set<std::string>& used, const std::string& prefix, const std::string& id,
                             const std::string& suffix) {
  std::string safe = id;
  for (char& c : safe) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '#')) c = '_';
  }
  std::string name = prefix + safe + suffix;
  for (int n = 2; !used.insert(name).second; ++n) name = prefix + safe + "~" + std::to_string(n) + suffix;
  return name;
}

}  // namespace sumonav
