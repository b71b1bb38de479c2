#include "sumonav/study/work_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav::study {

namespace fs = std::filesystem;

std::string partial_folder(const std::string& out) {
  std::string p = out;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return p + ".partial";
}

std::string fingerprint_of(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

namespace {

constexpr const char* kUnitDealing = "track-start";  // study.json's mark of a shard's dealing rule

void check_identity(const std::string& partial, const std::string& path, const StudyIdentity& me) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(path,
                      std::string("damaged study record (") + e.what() + "); remove " + partial + " to start afresh");
  }
  if (j.value("fingerprint", "") == me.fingerprint && j.value("shard_index", -1) == me.shard_index &&
      j.value("shard_count", -1) == me.shard_count) {
    // Shards deal units by track start order since 2026-12-24 (work_units.hpp); a shard folder
    // begun under the earlier dealing by hand-over position holds other units than this
    // process would add to it.
    if (me.shard_count > 1 && j.value("unit_dealing", "") != kUnitDealing) {
      throw ConfigError(partial,
                        "is a shard begun by an older sumonav, which dealt the work units by another rule; "
                        "finish it with that version, or remove it and run the shard again");
    }
    return;
  }
  throw ConfigError(partial, "holds the work of another study (fingerprint " + j.value("fingerprint", "?") +
                                 ", shard " + std::to_string(j.value("shard_index", -1)) + "/" +
                                 std::to_string(j.value("shard_count", -1)) + "; this one is " + me.fingerprint +
                                 ", shard " + std::to_string(me.shard_index) + "/" + std::to_string(me.shard_count) +
                                 "): the scenario, seed, runs, vehicles or source "
                                 "differ; remove it or choose another --out");
}

// "<name>.tmp.<pid>" or "<name>.tmp.<pid>.<n>" (write_file_atomically, the recorder, the
// results store), optionally with SQLite's "-journal": what a killed writer leaves behind.
bool is_temp_file_name(const std::string& name) {
  std::string n = name;
  const std::string journal = "-journal";
  if (n.size() > journal.size() && n.compare(n.size() - journal.size(), journal.size(), journal) == 0) {
    n.erase(n.size() - journal.size());
  }
  const std::size_t at = n.rfind(".tmp.");
  if (at == std::string::npos || at == 0) return false;
  const std::string tail = n.substr(at + 5);
  if (tail.empty() || tail.front() == '.' || tail.back() == '.') return false;
  int dots = 0;
  for (const char c : tail) {
    if (c == '.') {
      ++dots;
    } else if (c < '0' || c > '9') {
      return false;
    }
  }
  return dots <= 1;
}

std::vector<std::string> sweep_temp_files(const std::string& folder) {
  std::vector<std::string> found;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && is_temp_file_name(it->path().filename().string())) {
      found.push_back(it->path().string());
    }
  }
  for (const std::string& f : found) {
    std::error_code ignored;
    fs::remove(f, ignored);
  }
  return found;
}

// A folder that cannot be made or written: a full disk or an I/O error may pass (Error, exit
// 1); anything else (permissions, a file in the way) is bad input (ConfigError, exit 2).
[[noreturn]] void fail_on_folder(const std::string& where, const std::string& what, int err) {
  const std::string message = what + ": " + std::strerror(err);
  if (err == ENOSPC || err == EDQUOT || err == EIO || err == EFBIG) throw Error(where + ": " + message);
  throw ConfigError(where, message);
}

// Nothing but study.lock and an empty traffic/: what a claim leaves when its process dies
// before it writes study.json.
bool holds_only_claim_files(const std::string& folder) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name == "study.lock") continue;
    if (name == "traffic" && fs::is_directory(it->path(), ec) && fs::is_empty(it->path(), ec)) continue;
    return false;
  }
  return !ec;
}

// The pid the lock's holder wrote into it, for the message.
std::string holder_of(int fd) {
  char buffer[32] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  std::string pid = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "unknown" : pid;
}

}  // namespace

WorkFolderClaim::WorkFolderClaim(const std::string& partial, const StudyIdentity& me) : partial_(partial) {
  const bool made = ::mkdir(partial.c_str(), 0777) == 0;
  if (!made && errno != EEXIST) fail_on_folder(partial, "cannot create the study's work folder", errno);
  if (!fs::is_directory(partial)) throw ConfigError(partial, "exists and is not a folder: choose another --out");
  const std::string lock = (fs::path(partial) / "study.lock").string();
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (lock_fd_ < 0) fail_on_folder(lock, "cannot open the study's lock", errno);
  try {
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno == EWOULDBLOCK) {
        throw ConfigError(partial, "is in use by another sumonav process (pid " + holder_of(lock_fd_) +
                                       ") running a study in it: wait for it to end, or choose another --out");
      }
      throw ConfigError(lock, std::string("cannot lock the study's work folder: ") + std::strerror(errno));
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) < 0) {
      fail_on_folder(lock, "cannot write the study's lock", errno);
    }
    const std::string path = (fs::path(partial) / "study.json").string();
    // Another study's folder is refused before anything in it is touched.
    if (fs::exists(path)) {
      check_identity(partial, path, me);
      swept_ = sweep_temp_files(partial);
    } else {
      // Only a folder made here, or one holding nothing but what a claim makes (a process
      // killed before it wrote study.json), is this claim's to remove; a user's folder is not.
      began_ = made || holds_only_claim_files(partial);
    }
    std::error_code ec;
    fs::create_directories(fs::path(partial) / "traffic", ec);
    if (ec) fail_on_folder(partial, "cannot create the study's work folder", ec.value());
    if (began_) {
      nlohmann::json j = {
          {"fingerprint", me.fingerprint}, {"shard_index", me.shard_index}, {"shard_count", me.shard_count}};
      if (me.shard_count > 1) j["unit_dealing"] = kUnitDealing;
      write_file_atomically(path, j.dump(2) + "\n");
    }
  } catch (...) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw;
  }
}

WorkFolderClaim::~WorkFolderClaim() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void WorkFolderClaim::abandon() const noexcept {
  if (!began_) return;
  // Renamed away under the lock first: a process arriving meanwhile makes a folder of its own
  // instead of locking a study.lock this removal then deletes.
  const std::string doomed = partial_ + ".abandoned-" + std::to_string(::getpid());
  std::error_code ec;
  fs::rename(partial_, doomed, ec);
  remove_quietly(ec ? partial_ : doomed);
}

void refuse_published_out(const std::string& out) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (fs::is_directory(out, ec) && fs::is_empty(out, ec)) return;
  throw ConfigError(out,
                    "already exists and is not empty (another process may have finished a study into it): "
                    "choose another --out");
}

void publish_run_folder(const std::string& partial, const std::string& out) {
  std::error_code ec;
  if (fs::is_directory(out)) fs::remove(out, ec);  // an existing empty folder (checked before)
  fs::rename(partial, out, ec);
  if (ec) throw Error("cannot move '" + partial + "' to '" + out + "': " + ec.message());
  const fs::path final_dir(out);
  for (const char* name : {"work.sqlite", "work.sqlite-journal", "study.json", "study.lock"}) {
    std::error_code ignored;
    fs::remove(final_dir / name, ignored);
  }
  remove_quietly((final_dir / "traffic").string());
}

void remove_quietly(const std::string& path) {
  std::error_code ec;
  fs::remove_all(path, ec);
}

}  // namespace sumonav::study
