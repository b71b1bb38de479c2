// ResultsStore: the incremental work store, one transaction per work unit.

#include <filesystem>
#include <optional>

#include "results_store_db.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/results/outage_statistics.hpp"
#include "sumonav/results/results_store.hpp"

namespace sumonav::results {

namespace {

std::string unit_name(int run, const std::string& vehicle) {
  return "unit (run " + std::to_string(run) + ", vehicle '" + vehicle + "')";
}

std::string study_value(const StudyKeys& study, const char* key) {
  const auto it = study.find(key);
  return it == study.end() ? std::string() : it->second;
}

/// A fingerprint short enough for a message (they are long hashes), whole when short.
std::string shortened(const std::string& fingerprint) {
  if (fingerprint.empty()) return "(none)";
  return fingerprint.size() <= 12 ? fingerprint : fingerprint.substr(0, 12) + "...";
}

/// The description fields only, which is all the store keeps of a header.
RunResults description_of(const RunResults& header) {
  RunResults d;
  d.scenario = header.scenario;
  d.scenario_file = header.scenario_file;
  d.seed = header.seed;
  d.start_utc = header.start_utc;
  d.gps_week = header.gps_week;
  d.gps_tow_s = header.gps_tow_s;
  d.duration_s = header.duration_s;
  d.imu_preset = header.imu_preset;
  d.pci_settings = header.pci_settings;
  d.error_sources = header.error_sources;
  d.schemes = header.schemes;
  d.methods = header.methods;
  d.runs = header.runs;
  d.traffic_seeds = header.traffic_seeds;
  return d;
}

}  // namespace

struct ResultsStore::Impl {
  Impl(const std::string& file) : path(file), db(file, file, store::Database::Mode::create) {}
  std::string path;
  store::Database db;
  RunResults header;
  StudyKeys study;
  std::optional<store::RowWriter> writer;

  /// Runs `body` in one write transaction; any throw rolls it back and propagates.
  template <class Body>
  void transaction(const char* begin, Body&& body) {
    db.exec(begin, "start a transaction");
    try {
      body();
      db.exec("COMMIT", "commit");
    } catch (...) {
      db.rollback_quietly();
      throw;
    }
  }

  void check_new(int run, const std::string& vehicle) {
    store::Statement st(db, "SELECT status FROM units WHERE run = ? AND vehicle = ?");
    st.integer(run).text(vehicle);
    if (st.next()) {
      const std::string status = st.text_at(0);
      throw DataError(path, unit_name(run, vehicle) + " is already stored (" + status + ")");
    }
  }
};

ResultsStore::ResultsStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ResultsStore::ResultsStore(ResultsStore&&) noexcept = default;
ResultsStore& ResultsStore::operator=(ResultsStore&&) noexcept = default;
ResultsStore::~ResultsStore() = default;

ResultsStore ResultsStore::open(const std::string& path, const RunResults& header, const StudyKeys& study,
                                const std::string& created_by) {
  const RunResults description = description_of(header);
  store::check_header(description);
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw Error("results store '" + path + "': cannot create it: '" + parent.string() +
                (fs::exists(parent, ec) ? "' is not a folder" : "' does not exist"));
  }
  if (fs::is_directory(path, ec)) throw Error("results store '" + path + "': is a folder");

  auto impl = std::make_unique<Impl>(path);
  store::Database& db = impl->db;
  // Rollback journal with a full sync at each commit (see the header for why not WAL), and
  // the file locked for as long as the store is open.
  db.exec("PRAGMA locking_mode = EXCLUSIVE; PRAGMA journal_mode = DELETE; PRAGMA synchronous = FULL", "configure");
  // BEGIN EXCLUSIVE in EXCLUSIVE locking mode keeps the file locked from here on, so that a
  // second process fails now rather than at its first unit.
  impl->transaction("BEGIN EXCLUSIVE", [&] {
    long long tables = 0;
    long long version = 0;
    {
      store::Statement st(db, "SELECT COUNT(*), (SELECT user_version FROM pragma_user_version) FROM sqlite_schema");
      while (st.next()) {
        tables = st.integer_at(0);
        version = st.integer_at(1);
      }
    }
    if (tables == 0) {
      store::create_schema(db);
      store::add_checksum_columns(db);
      store::RowWriter w(db, methods_run(description));
      w.header(description, created_by, true);
      w.study(study);
      impl->header = description;
      impl->study = study;
      return;
    }
    if (version != kResultsSchemaVersion) {
      throw ConfigError(path, "is not a work store of this sumonav (schema " + std::to_string(kResultsSchemaVersion) +
                                  "; the file has schema " + std::to_string(version) +
                                  "): choose another output or delete it");
    }
    const store::Contents c = store::load(db, false);
    const std::string mine = study_value(c.study, kStudyFingerprint);
    const std::string given = study_value(study, kStudyFingerprint);
    if (mine != given) {
      throw ConfigError(path, "belongs to a different study (fingerprint " + shortened(mine) + " in the file, " +
                                  shortened(given) +
                                  " given): resume it with the scenario and options that made it, "
                                  "or choose another output");
    }
    for (const char* key : {kStudyShardIndex, kStudyShardCount}) {
      const std::string a = study_value(c.study, key);
      const std::string b = study_value(study, key);
      if (!a.empty() && !b.empty() && a != b) {
        throw ConfigError(
            path, "holds another shard of the study (" + std::string(key) + " " + a + " in the file, " + b + " given)");
      }
    }
    if (!store::has_checksum_columns(db)) {
      throw ConfigError(path,
                        "is a work store without checksums (made by an older sumonav): choose another output or "
                        "delete it");
    }
    // Resuming: every blob of the committed units is checked before the study trusts them.
    store::verify_checksums(db);
    impl->header = c.header;
    impl->study = c.study;
  });
  impl->writer.emplace(db, methods_run(impl->header), true);
  return ResultsStore(std::move(impl));
}

std::set<std::pair<int, std::string>> ResultsStore::done_units() const {
  std::set<std::pair<int, std::string>> out;
  store::Statement st(impl_->db, "SELECT run, vehicle FROM units");
  while (st.next()) out.emplace(static_cast<int>(st.integer_at(0)), st.text_at(1));
  return out;
}

void ResultsStore::add_unit(const UnitRecord& unit) {
  const std::string& vehicle = unit.vehicle.vehicle;
  const std::string where = impl_->path + " " + unit_name(unit.run, vehicle);
  if (unit.vehicle.run != unit.run) {
    throw DataError(where, "its vehicle result says run " + std::to_string(unit.vehicle.run));
  }
  if (unit.vehicle.unit_order != -1 && unit.vehicle.unit_order != unit.unit_order) {
    throw DataError(where, "unit_order " + std::to_string(unit.unit_order) + ", but its vehicle result says " +
                               std::to_string(unit.vehicle.unit_order));
  }
  RunResults check = impl_->header;
  for (const OutageResult& o : unit.outages) {
    if (o.run != unit.run || o.vehicle != vehicle) {
      throw DataError(where, "outage " + std::to_string(o.id) + " belongs to " + unit_name(o.run, o.vehicle));
    }
    check.outages.push_back(o);
  }
  for (const Track& t : unit.tracks) {
    if (t.vehicle != vehicle) throw DataError(where, "a track belongs to vehicle '" + t.vehicle + "'");
  }
  scheme_statistics(check);  // outages of listed schemes, metrics of methods run only

  store::RowWriter& w = *impl_->writer;
  impl_->transaction("BEGIN IMMEDIATE", [&] {
    impl_->check_new(unit.run, vehicle);
    w.unit(unit.run, vehicle, unit.unit_order, true, unit.traffic_seed, "");
    w.vehicle(unit.vehicle);
    for (const OutageResult& o : unit.outages) w.outage(o);
    for (const Track& t : unit.tracks) w.track(unit.run, t);
    for (const SkyTrack& s : unit.sky) w.sky(unit.run, vehicle, s);
  });
}

void ResultsStore::add_failed(const FailedUnit& failed, std::int64_t unit_order) {
  if (failed.unit_order != -1 && failed.unit_order != unit_order) {
    throw DataError(
        impl_->path + " failed " + unit_name(failed.run, failed.vehicle),
        "unit_order " + std::to_string(unit_order) + ", but the failed unit says " + std::to_string(failed.unit_order));
  }
  impl_->transaction("BEGIN IMMEDIATE", [&] {
    impl_->check_new(failed.run, failed.vehicle);
    impl_->writer->unit(failed.run, failed.vehicle, unit_order, false, failed.traffic_seed, failed.reason);
  });
}

RunResults ResultsStore::read() const { return store::assemble(store::load(impl_->db)); }

const StudyKeys& ResultsStore::study() const noexcept { return impl_->study; }
const std::string& ResultsStore::path() const noexcept { return impl_->path; }

void ResultsStore::close() {
  if (!impl_) return;
  impl_->writer.reset();
  impl_->db.close();
  impl_.reset();
}

}  // namespace sumonav::results
