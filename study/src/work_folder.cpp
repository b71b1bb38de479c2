#include "sumonav/study/work_folder.hpp"

#include <cstdint>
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
    return;
  }
  throw ConfigError(partial, "holds the work of another study (fingerprint " + j.value("fingerprint", "?") +
                                 ", shard " + std::to_string(j.value("shard_index", -1)) + "/" +
                                 std::to_string(j.value("shard_count", -1)) + "; this one is " + me.fingerprint +
                                 ", shard " + std::to_string(me.shard_index) + "/" + std::to_string(me.shard_count) +
                                 "): the scenario, seed, runs, vehicles or source "
                                 "differ; remove it or choose another --out");
}

}  // namespace

void claim_work_folder(const std::string& partial, const StudyIdentity& me) {
  const std::string path = (fs::path(partial) / "study.json").string();
  // Another study's folder is refused before anything in it is touched.
  if (fs::exists(path)) check_identity(partial, path, me);
  std::error_code ec;
  fs::create_directories(fs::path(partial) / "traffic", ec);
  if (ec) throw ConfigError(partial, "cannot create the study's work folder: " + ec.message());
  if (fs::exists(path)) return;
  const nlohmann::json j = {
      {"fingerprint", me.fingerprint}, {"shard_index", me.shard_index}, {"shard_count", me.shard_count}};
  write_file_atomically(path, j.dump(2) + "\n");
}

void publish_run_folder(const std::string& partial, const std::string& out) {
  std::error_code ec;
  if (fs::is_directory(out)) fs::remove(out, ec);  // an existing empty folder (checked before)
  fs::rename(partial, out, ec);
  if (ec) throw Error("cannot move '" + partial + "' to '" + out + "': " + ec.message());
  const fs::path final_dir(out);
  for (const char* name : {"work.sqlite", "work.sqlite-journal", "study.json"}) {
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
