#include "sumonav/core/pending_outputs.hpp"

#include <atomic>
#include <filesystem>
#include <mutex>

namespace sumonav::pending_outputs {
namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

std::vector<std::string>& registry() {
  static std::vector<std::string> paths;
  return paths;
}

std::atomic<bool> g_discarding{false};

// With the register's mutex held.
std::vector<std::string> discard_locked() {
  std::vector<std::string> removed;
  for (const std::string& p : registry()) {
    std::error_code ec;
    // A writer still running may add a file between the listing and the removal of its
    // folder: a few passes catch it.
    for (int pass = 0; pass < 3 && std::filesystem::exists(std::filesystem::symlink_status(p, ec)); ++pass) {
      std::filesystem::remove_all(p, ec);
    }
    removed.push_back(p);
  }
  registry().clear();
  return removed;
}

}  // namespace

void add(const std::string& path) {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  registry().push_back(path);
}

void remove(const std::string& path) {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  std::vector<std::string>& r = registry();
  for (auto it = r.rbegin(); it != r.rend(); ++it) {
    if (*it == path) {
      r.erase(std::next(it).base());
      return;
    }
  }
}

std::vector<std::string> discard_all() {
  g_discarding.store(true);
  const std::lock_guard<std::mutex> lock(registry_mutex());
  return discard_locked();
}

std::vector<std::string> discard_all_if_free() {
  g_discarding.store(true);
  const std::unique_lock<std::mutex> lock(registry_mutex(), std::try_to_lock);
  if (!lock.owns_lock()) return {};
  return discard_locked();
}

bool discarding() noexcept { return g_discarding.load(); }

}  // namespace sumonav::pending_outputs
