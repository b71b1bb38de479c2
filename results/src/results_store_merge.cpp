// merge_results_stores: the work stores of a study's shards into one finished file.

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <map>

#include "results_store_db.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/results/results_store.hpp"

namespace sumonav::results {

namespace {

std::string study_value(const StudyKeys& study, const char* key) {
  const auto it = study.find(key);
  return it == study.end() ? std::string() : it->second;
}

/// A shard number from the study keys; DataError naming the file when absent or not a number.
long long shard_number(const StudyKeys& study, const char* key, const std::string& file) {
  const auto it = study.find(key);
  if (it == study.end()) throw DataError(file, std::string("has no study key '") + key + "'");
  std::size_t used = 0;
  long long v = -1;
  try {
    v = std::stoll(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != it->second.size() || v < 0) {
    throw DataError(file, std::string("study key '") + key + "' is '" + it->second + "', not a shard number");
  }
  return v;
}

bool same_number(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) || (std::isnan(a) && std::isnan(b));
}

/// The first description field in which two headers differ, "" when none.
std::string differing_field(const RunResults& a, const RunResults& b) {
  if (a.scenario != b.scenario) return "scenario";
  if (a.scenario_file != b.scenario_file) return "scenario_file";
  if (a.seed != b.seed) return "seed";
  if (a.start_utc != b.start_utc) return "start_utc";
  if (a.gps_week != b.gps_week) return "gps_week";
  if (!same_number(a.gps_tow_s, b.gps_tow_s)) return "gps_tow_s";
  if (!same_number(a.duration_s, b.duration_s)) return "duration_s";
  if (a.imu_preset != b.imu_preset) return "imu_preset";
  if (a.pci_settings != b.pci_settings) return "pci_settings";
  if (a.error_sources != b.error_sources) return "error_sources";
  if (a.schemes != b.schemes) return "schemes";
  if (a.methods != b.methods) return "methods";
  if (a.runs != b.runs) return "runs";
  if (a.traffic_seeds != b.traffic_seeds) return "traffic_seeds";
  return "";
}

std::string list(const std::vector<long long>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) out += (i == 0 ? "" : ", ") + std::to_string(values[i]);
  return out;
}

}  // namespace

StoredResults merge_results_stores(const std::string& out_path, const std::vector<std::string>& inputs,
                                   const std::string& created_by) {
  if (inputs.empty()) throw DataError("merge", "no shard store to merge into " + out_path);
  std::vector<store::Contents> shards;
  for (const std::string& file : inputs) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
      throw DataError(file, std::string("cannot read the shard's results database: ") +
                                (std::filesystem::exists(file, ec) ? "not a regular file" : "no such file"));
    }
    try {
      store::Database db(file, file, store::Database::Mode::existing);
      shards.push_back(store::load(db));
      db.close();
    } catch (const DataError&) {
      throw;
    } catch (const Error& e) {
      // A shard that cannot be read (not SQLite, damaged, another program's) is bad input;
      // only a full disk or a lock may pass, and those concern the output, not the inputs.
      throw DataError(file, std::string("not a readable sumonav results database: ") + e.what());
    }
  }

  const store::Contents& first = shards.front();
  const std::string fingerprint = study_value(first.study, kStudyFingerprint);
  const long long count = shard_number(first.study, kStudyShardCount, inputs.front());
  std::map<long long, std::vector<std::string>> files_of_shard;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const StudyKeys& study = shards[i].study;
    const std::string f = study_value(study, kStudyFingerprint);
    if (f != fingerprint) {
      throw DataError(inputs[i], "belongs to a different study (fingerprint '" + f + "', not '" + fingerprint +
                                     "' as " + inputs.front() + ")");
    }
    const long long c = shard_number(study, kStudyShardCount, inputs[i]);
    if (c != count) {
      throw DataError(inputs[i],
                      "has shard_count " + std::to_string(c) + ", " + inputs.front() + " has " + std::to_string(count));
    }
    files_of_shard[shard_number(study, kStudyShardIndex, inputs[i])].push_back(inputs[i]);
    for (const auto& [key, value] : study) {
      if (key == kStudyShardIndex || key == kStudyShardCount) continue;
      const auto other = first.study.find(key);
      if (other == first.study.end() || other->second != value) {
        throw DataError(inputs[i], "study key '" + key + "' differs from " + inputs.front() + "'s");
      }
    }
    for (const auto& [key, value] : first.study) {
      if (study.count(key) == 0) {
        throw DataError(inputs[i], "has no study key '" + key + "' (" + inputs.front() + " has)");
      }
    }
    std::string field = differing_field(shards[i].header, first.header);
    if (field.empty() && shards[i].traffic_seeds_stored != first.traffic_seeds_stored) field = "traffic_seeds";
    if (!field.empty()) throw DataError(inputs[i], "its " + field + " differs from " + inputs.front() + "'s");
  }
  std::vector<long long> missing;
  std::vector<long long> beyond;
  std::string duplicate;
  for (long long k = 0; k < count; ++k) {
    if (files_of_shard.count(k) == 0) missing.push_back(k);
  }
  for (const auto& [index, files] : files_of_shard) {
    if (index >= count) beyond.push_back(index);
    if (files.size() > 1) {
      duplicate += (duplicate.empty() ? "" : "; ") + std::string("shard ") + std::to_string(index) + " in";
      for (const std::string& f : files) duplicate += " " + f;
    }
  }
  if (!missing.empty() || !beyond.empty() || !duplicate.empty()) {
    std::string msg = "the inputs are not the " + std::to_string(count) + " shards of one study:";
    if (!missing.empty()) msg += " missing shard(s) " + list(missing) + ";";
    if (!beyond.empty()) msg += " shard index(es) " + list(beyond) + " beyond shard_count;";
    if (!duplicate.empty()) msg += " duplicate " + duplicate + ";";
    msg.pop_back();
    // The inputs are at fault, not the file being written.
    std::string given;
    for (const std::string& f : inputs) given += (given.empty() ? "" : ", ") + f;
    throw DataError(given, msg);
  }

  store::Contents merged;
  merged.header = first.header;
  merged.study = first.study;
  merged.study[kStudyShardIndex] = "0";
  merged.study[kStudyShardCount] = "1";
  std::map<std::pair<int, std::string>, std::size_t> input_of_unit;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    for (store::StoredUnit& u : shards[i].units) {
      const auto [it, fresh] = input_of_unit.emplace(std::pair{u.run, u.vehicle}, i);
      if (!fresh) {
        throw DataError(inputs[i], "unit (run " + std::to_string(u.run) + ", vehicle '" + u.vehicle + "') is also in " +
                                       inputs[it->second]);
      }
      merged.units.push_back(std::move(u));
    }
  }
  store::sort_units(merged.units);
  merged.traffic_seeds_stored = first.traffic_seeds_stored;

  StoredResults out{store::assemble(merged), merged.study};
  write_results_sqlite(out_path, out.results, created_by, out.study);
  return out;
}

}  // namespace sumonav::results
