#include "sumonav/results/results_store.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/results/outage_statistics.hpp"

namespace sumonav::results {

namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE runs (
  scenario TEXT NOT NULL,
  scenario_file TEXT NOT NULL,
  seed INTEGER NOT NULL,
  start_utc TEXT NOT NULL,
  gps_week INTEGER NOT NULL,
  gps_tow_s REAL,
  duration_s REAL,
  imu_preset TEXT NOT NULL,
  schemes TEXT NOT NULL,
  methods TEXT NOT NULL,
  created_by TEXT NOT NULL
);
CREATE TABLE vehicles (
  id INTEGER PRIMARY KEY,
  run INTEGER NOT NULL DEFAULT 0,
  vehicle TEXT NOT NULL,
  start_s REAL,
  end_s REAL,
  nav_start_s REAL,
  gnss_epochs INTEGER NOT NULL,
  fixes INTEGER NOT NULL,
  distance_m REAL,
  skipped_reason TEXT NOT NULL,
  UNIQUE (run, vehicle)
);
CREATE TABLE outages (
  id INTEGER PRIMARY KEY,
  run INTEGER NOT NULL DEFAULT 0,
  scheme TEXT NOT NULL,
  vehicle TEXT NOT NULL,
  outage INTEGER NOT NULL,
  start_s REAL,
  duration_s REAL,
  visible_sats INTEGER NOT NULL,
  placed_by TEXT NOT NULL,
  mean_speed_mps REAL,
  UNIQUE (run, scheme, vehicle, outage, visible_sats)
);
CREATE TABLE metrics (
  outage_row INTEGER NOT NULL REFERENCES outages(id),
  run INTEGER NOT NULL DEFAULT 0,
  method TEXT NOT NULL,
  rms_2d_m REAL,
  max_2d_m REAL,
  end_2d_m REAL,
  samples INTEGER NOT NULL,
  PRIMARY KEY (outage_row, method)
);
CREATE VIEW outage_metrics AS
  SELECT o.run, o.scheme, o.vehicle, o.outage, o.start_s, o.duration_s, o.visible_sats, o.placed_by,
         o.mean_speed_mps, m.method, m.rms_2d_m, m.max_2d_m, m.end_2d_m, m.samples
  FROM outages o JOIN metrics m ON m.outage_row = o.id;
)sql";

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i == 0 ? "" : ",") + items[i];
  return out;
}

// One open database; every failure becomes an Error naming the file the caller asked for.
class Database {
 public:
  Database(const std::string& file, std::string shown_path) : shown_(std::move(shown_path)) {
    const int rc = sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    if (rc != SQLITE_OK) {
      const std::string msg = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
      sqlite3_close(db_);
      db_ = nullptr;
      throw Error("cannot create SQLite database '" + shown_ + "': " + msg);
    }
  }
  ~Database() { sqlite3_close(db_); }
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(const char* sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string msg = err != nullptr ? err : sqlite3_errmsg(db_);
      sqlite3_free(err);
      throw Error("cannot write SQLite database '" + shown_ + "': " + msg);
    }
  }
  [[noreturn]] void fail() const {
    throw Error("cannot write SQLite database '" + shown_ + "': " + sqlite3_errmsg(db_));
  }
  void check(int rc) const {
    if (rc != SQLITE_OK) fail();
  }
  sqlite3* handle() const noexcept { return db_; }
  sqlite3_int64 last_row() const noexcept { return sqlite3_last_insert_rowid(db_); }
  /// Closes explicitly so that a failure to close (the final write) is reported.
  void close() {
    if (sqlite3_close(db_) != SQLITE_OK) fail();
    db_ = nullptr;
  }

 private:
  sqlite3* db_ = nullptr;
  std::string shown_;
};

// A prepared INSERT: bind the parameters in order with add(), then insert().
class Insert {
 public:
  Insert(Database& db, const char* sql) : db_(db) {
    db_.check(sqlite3_prepare_v2(db_.handle(), sql, -1, &stmt_, nullptr));
  }
  ~Insert() { sqlite3_finalize(stmt_); }
  Insert(const Insert&) = delete;
  Insert& operator=(const Insert&) = delete;

  Insert& add(const std::string& s) {
    db_.check(sqlite3_bind_text(stmt_, next(), s.c_str(), static_cast<int>(s.size()), SQLITE_TRANSIENT));
    return *this;
  }
  Insert& add(long long v) {
    db_.check(sqlite3_bind_int64(stmt_, next(), static_cast<sqlite3_int64>(v)));
    return *this;
  }
  Insert& add(int v) { return add(static_cast<long long>(v)); }
  /// NULL for NaN and infinities, which have no SQL value.
  Insert& add(double v) {
    const int i = next();
    db_.check(std::isfinite(v) ? sqlite3_bind_double(stmt_, i, v) : sqlite3_bind_null(stmt_, i));
    return *this;
  }
  void insert() {
    if (sqlite3_step(stmt_) != SQLITE_DONE) db_.fail();
    db_.check(sqlite3_reset(stmt_));
    db_.check(sqlite3_clear_bindings(stmt_));
    index_ = 0;
  }

 private:
  int next() { return ++index_; }
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
  int index_ = 0;
};

void write_tables(Database& db, const RunResults& run, const std::string& created_by, const MethodsRun& methods) {
  db.exec("BEGIN");
  db.exec(kSchema);
  db.exec(("PRAGMA user_version = " + std::to_string(kResultsSchemaVersion)).c_str());
  {
    Insert ins(db,
               "INSERT INTO runs (scenario, scenario_file, seed, start_utc, gps_week, gps_tow_s, duration_s, "
               "imu_preset, schemes, methods, created_by) VALUES (?,?,?,?,?,?,?,?,?,?,?)");
    // Two's complement keeps every 64-bit seed exactly (documented in the header).
    const auto seed = static_cast<long long>(static_cast<std::int64_t>(run.seed));
    ins.add(run.scenario).add(run.scenario_file).add(seed).add(run.start_utc).add(run.gps_week);
    ins.add(run.gps_tow_s).add(run.duration_s).add(run.imu_preset).add(join(run.schemes)).add(join(run.methods));
    ins.add(created_by).insert();
  }
  {
    Insert ins(db,
               "INSERT INTO vehicles (run, vehicle, start_s, end_s, nav_start_s, gnss_epochs, fixes, distance_m, "
               "skipped_reason) VALUES (0,?,?,?,?,?,?,?,?)");
    for (const VehicleResult& v : run.vehicles) {
      ins.add(v.vehicle).add(v.start_s).add(v.end_s).add(v.nav_start_s).add(v.gnss_epochs).add(v.fixes);
      ins.add(v.distance_m).add(v.skipped_reason).insert();
    }
  }
  Insert outage(db,
                "INSERT INTO outages (run, scheme, vehicle, outage, start_s, duration_s, visible_sats, placed_by, "
                "mean_speed_mps) VALUES (0,?,?,?,?,?,?,?,?)");
  Insert metric(db,
                "INSERT INTO metrics (outage_row, run, method, rms_2d_m, max_2d_m, end_2d_m, samples) "
                "VALUES (?,0,?,?,?,?,?)");
  for (const OutageResult& o : run.outages) {
    outage.add(o.scheme).add(o.vehicle).add(o.id).add(o.start_s).add(o.duration_s).add(o.visible_sats);
    outage.add(o.placed_by).add(o.mean_speed_mps).insert();
    const long long row = db.last_row();
    for (const Method m : kMethods) {
      if (!methods.has(m)) continue;
      const MethodOutageMetrics* mm = metrics_of(o, m);
      const MethodOutageMetrics none;
      const MethodOutageMetrics& v = mm != nullptr ? *mm : none;
      metric.add(row).add(std::string(method_key(m))).add(v.rms_2d_m).add(v.max_2d_m).add(v.end_2d_m);
      metric.add(v.samples).insert();
    }
  }
  db.exec("COMMIT");
}

void remove_quietly(const std::string& file) {
  std::error_code ec;
  std::filesystem::remove(file, ec);
  std::filesystem::remove(file + "-journal", ec);
}

}  // namespace

void write_results_sqlite(const std::string& path, const RunResults& run, const std::string& created_by) {
  // Checked before anything touches the disk, so bad results leave no file behind.
  const MethodsRun methods = methods_run(run);
  scheme_statistics(run);

  // A name no other writer uses, created with the usual permissions (mkstemp's are 0600).
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw Error("cannot create '" + path + "': cannot create a temporary file beside it: " + std::strerror(errno));
  }
  ::close(fd);  // SQLite takes an empty file for a new database.
  try {
    Database db(tmp, path);
    write_tables(db, run, created_by, methods);
    db.close();
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    remove_quietly(tmp);
    throw Error("cannot move '" + tmp + "' to '" + path + "': " + std::strerror(err));
  }
}

}  // namespace sumonav::results
