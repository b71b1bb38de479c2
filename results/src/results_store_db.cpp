#include "results_store_db.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include <nlohmann/json.hpp>

#include "sumonav/core/crc32c.hpp"
#include "sumonav/core/errors.hpp"

namespace sumonav::results::store {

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
  pci_settings TEXT NOT NULL,
  error_sources TEXT NOT NULL,
  schemes TEXT NOT NULL,
  methods TEXT NOT NULL,
  created_by TEXT NOT NULL,
  runs INTEGER NOT NULL,
  traffic_seeds TEXT
);
CREATE TABLE study (
  key TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
CREATE TABLE units (
  run INTEGER NOT NULL,
  vehicle TEXT NOT NULL,
  unit_order INTEGER NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('done', 'failed')),
  traffic_seed INTEGER,
  reason TEXT NOT NULL,
  PRIMARY KEY (run, vehicle)
);
CREATE INDEX units_by_order ON units (unit_order);
CREATE TABLE vehicles (
  id INTEGER PRIMARY KEY,
  run INTEGER NOT NULL DEFAULT 0,
  vehicle TEXT NOT NULL,
  start_s REAL,
  end_s REAL,
  nav_start_s REAL,
  gnss_epochs INTEGER NOT NULL,
  fixes INTEGER NOT NULL,
  gnss_epochs_in_imu_gaps INTEGER NOT NULL,
  distance_m REAL,
  skipped_reason TEXT NOT NULL,
  UNIQUE (run, vehicle),
  FOREIGN KEY (run, vehicle) REFERENCES units (run, vehicle)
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
  UNIQUE (run, scheme, vehicle, outage, visible_sats),
  FOREIGN KEY (run, vehicle) REFERENCES units (run, vehicle)
);
CREATE TABLE metrics (
  outage_row INTEGER NOT NULL REFERENCES outages (id),
  run INTEGER NOT NULL DEFAULT 0,
  method TEXT NOT NULL,
  rms_2d_m REAL,
  max_2d_m REAL,
  end_2d_m REAL,
  start_2d_m REAL,
  samples INTEGER NOT NULL,
  before_fused INTEGER NOT NULL,
  before_rejected INTEGER NOT NULL,
  before_resets INTEGER NOT NULL,
  before_nis_sum REAL,
  before_nis_dof INTEGER NOT NULL,
  during_fused INTEGER NOT NULL,
  during_rejected INTEGER NOT NULL,
  during_resets INTEGER NOT NULL,
  during_nis_sum REAL,
  during_nis_dof INTEGER NOT NULL,
  PRIMARY KEY (outage_row, method)
);
CREATE TABLE error_series (
  outage_row INTEGER NOT NULL,
  method TEXT NOT NULL,
  error_1hz_m BLOB NOT NULL,
  PRIMARY KEY (outage_row, method),
  FOREIGN KEY (outage_row, method) REFERENCES metrics (outage_row, method)
);
CREATE TABLE pci_outages (
  outage_row INTEGER NOT NULL,
  method TEXT NOT NULL,
  models_attempted INTEGER NOT NULL,
  models_fitted INTEGER NOT NULL,
  cascades INTEGER NOT NULL,
  training_samples INTEGER NOT NULL,
  training_span_s REAL,
  target_rms REAL,
  vaf_pct REAL,
  inputs_clamped INTEGER NOT NULL,
  corrections_applied INTEGER NOT NULL,
  corrections_guarded INTEGER NOT NULL,
  max_abs_correction REAL,
  models_gated INTEGER NOT NULL,
  validation_ratio REAL,
  reason TEXT NOT NULL,
  training_emptied_s REAL,
  PRIMARY KEY (outage_row, method),
  FOREIGN KEY (outage_row, method) REFERENCES metrics (outage_row, method)
);
CREATE TABLE tracks (
  id INTEGER PRIMARY KEY,
  run INTEGER NOT NULL,
  vehicle TEXT NOT NULL,
  scheme TEXT NOT NULL,
  method TEXT NOT NULL,
  visible_sats INTEGER NOT NULL,
  points BLOB NOT NULL,
  FOREIGN KEY (run, vehicle) REFERENCES units (run, vehicle)
);
CREATE TABLE sky (
  run INTEGER NOT NULL,
  vehicle TEXT NOT NULL,
  prn INTEGER NOT NULL,
  points TEXT NOT NULL,
  PRIMARY KEY (run, vehicle, prn),
  FOREIGN KEY (run, vehicle) REFERENCES units (run, vehicle)
);
CREATE VIEW outage_metrics AS
  SELECT o.run, o.scheme, o.vehicle, o.outage, o.start_s, o.duration_s, o.visible_sats, o.placed_by,
         o.mean_speed_mps, m.method, m.rms_2d_m, m.max_2d_m, m.end_2d_m, m.start_2d_m, m.samples,
         m.before_fused, m.before_rejected, m.before_resets,
         CASE WHEN m.before_nis_dof > 0 THEN m.before_nis_sum / m.before_nis_dof END AS before_nis_per_dof,
         m.during_fused, m.during_rejected, m.during_resets,
         CASE WHEN m.during_nis_dof > 0 THEN m.during_nis_sum / m.during_nis_dof END AS during_nis_per_dof
  FROM outages o JOIN metrics m ON m.outage_row = o.id;
)sql";

constexpr std::size_t kTrackPointBytes = 28;  // 3 binary64 + 1 int32

// The systems an outage's kept satellites came from (OutageResult::systems_remaining), for the
// outages of multi-system drives; absent from a file without one.
constexpr const char* kOutageSystemsTable = R"sql(CREATE TABLE IF NOT EXISTS outage_systems (
  outage_row INTEGER PRIMARY KEY REFERENCES outages (id),
  systems_remaining TEXT NOT NULL
))sql";

// Each system's and the combined GNSS availability of multi-system drives
// (VehicleResult::gnss_availability, in its order: `position`); absent from a file without one.
constexpr const char* kGnssAvailabilityTable = R"sql(CREATE TABLE IF NOT EXISTS gnss_availability (
  run INTEGER NOT NULL,
  vehicle TEXT NOT NULL,
  position INTEGER NOT NULL,
  system TEXT NOT NULL,
  epochs INTEGER NOT NULL,
  lc_fix_epochs INTEGER NOT NULL,
  tc_aiding_epochs INTEGER NOT NULL,
  mean_received REAL,
  pdop_epochs INTEGER NOT NULL,
  mean_pdop REAL,
  median_pdop REAL,
  PRIMARY KEY (run, vehicle, position),
  FOREIGN KEY (run, vehicle) REFERENCES units (run, vehicle)
))sql";

bool has_table(Database& db, const char* name) {
  Statement tables(db, "SELECT COUNT(*) FROM sqlite_schema WHERE type = 'table' AND name = ?");
  tables.text(name);
  bool present = false;
  while (tables.next()) present = tables.integer_at(0) > 0;
  return present;
}

void put_f64(std::vector<unsigned char>& out, double v) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<unsigned char>(bits >> (8 * i)));
}
void put_i32(std::vector<unsigned char>& out, int v) {
  const auto bits = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(bits >> (8 * i)));
}
double get_f64(const unsigned char* p) {
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return std::bit_cast<double>(bits);
}
int get_i32(const unsigned char* p) {
  std::uint32_t bits = 0;
  for (int i = 0; i < 4; ++i) bits |= static_cast<std::uint32_t>(p[i]) << (8 * i);
  return static_cast<int>(static_cast<std::int32_t>(bits));
}

std::vector<unsigned char> encode_series(const std::vector<double>& values) {
  std::vector<unsigned char> out;
  out.reserve(values.size() * 8);
  for (const double v : values) put_f64(out, v);
  return out;
}

std::vector<unsigned char> encode_track(const std::vector<TrackPoint>& points) {
  std::vector<unsigned char> out;
  out.reserve(points.size() * kTrackPointBytes);
  for (const TrackPoint& p : points) {
    put_f64(out, p.t_s);
    put_f64(out, p.lat_deg);
    put_f64(out, p.lon_deg);
    put_i32(out, p.outage);
  }
  return out;
}

std::string encode_sky(const std::vector<SkyPoint>& points, int prn) {
  nlohmann::json out = nlohmann::json::array();
  for (const SkyPoint& p : points) {
    out.push_back(nlohmann::json::array({p.t_s, p.azimuth_deg, p.elevation_deg, p.label}));
  }
  try {
    return out.dump();
  } catch (const nlohmann::json::exception& e) {
    throw DataError("sky of PRN " + std::to_string(prn), std::string("a label is not valid UTF-8: ") + e.what());
  }
}

std::string where_row(const Database& db, const char* table, long long row) {
  return "'" + db.shown() + "' " + table + " row " + std::to_string(row);
}

std::vector<double> decode_series(const std::vector<unsigned char>& bytes, const std::string& where) {
  if (bytes.size() % 8 != 0) {
    throw DataError(where,
                    "error_1hz_m blob of " + std::to_string(bytes.size()) + " bytes is not a whole number of doubles");
  }
  std::vector<double> out(bytes.size() / 8);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = get_f64(bytes.data() + 8 * i);
  return out;
}

std::vector<TrackPoint> decode_track(const std::vector<unsigned char>& bytes, const std::string& where) {
  if (bytes.size() % kTrackPointBytes != 0) {
    throw DataError(where, "points blob of " + std::to_string(bytes.size()) + " bytes is not a whole number of " +
                               std::to_string(kTrackPointBytes) + "-byte points");
  }
  std::vector<TrackPoint> out(bytes.size() / kTrackPointBytes);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const unsigned char* p = bytes.data() + kTrackPointBytes * i;
    out[i].t_s = get_f64(p);
    out[i].lat_deg = get_f64(p + 8);
    out[i].lon_deg = get_f64(p + 16);
    out[i].outage = get_i32(p + 24);
  }
  return out;
}

double json_number(const nlohmann::json& v, const std::string& where) {
  if (v.is_null()) return std::nan("");
  if (!v.is_number()) throw DataError(where, "sky point value " + v.dump() + " is not a number");
  return v.get<double>();
}

std::vector<SkyPoint> decode_sky(const std::string& text, const std::string& where) {
  nlohmann::json in;
  try {
    in = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw DataError(where, std::string("sky points are not JSON: ") + e.what());
  }
  if (!in.is_array()) throw DataError(where, "sky points are not a JSON array");
  std::vector<SkyPoint> out;
  out.reserve(in.size());
  for (const nlohmann::json& p : in) {
    if (!p.is_array() || p.size() != 4 || !p[3].is_string()) {
      throw DataError(where, "sky point " + p.dump() + " is not [t_s, azimuth_deg, elevation_deg, label]");
    }
    SkyPoint s;
    s.t_s = json_number(p[0], where);
    s.azimuth_deg = json_number(p[1], where);
    s.elevation_deg = json_number(p[2], where);
    s.label = p[3].get<std::string>();
    out.push_back(std::move(s));
  }
  return out;
}

int to_int(long long v, const std::string& where, const std::string& column) {
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    throw DataError(where, column + " " + std::to_string(v) + " does not fit an int");
  }
  return static_cast<int>(v);
}

long long pragma_value(Database& db, const char* pragma) {
  Statement st(db, pragma);
  long long v = 0;
  while (st.next()) v = st.integer_at(0);
  return v;
}

// The work store's checksum columns, one per payload column; finished files have none.
struct ChecksumColumn {
  const char* table;
  const char* column;
};
constexpr ChecksumColumn kChecksumColumns[] = {
    {"error_series", "error_1hz_m_crc32c"}, {"tracks", "points_crc32c"}, {"sky", "points_crc32c"}};

constexpr const char* kDamagedStore =
    ": the work store is damaged; delete it and run the study again, which runs its units anew";

/// CRC-32C of a row's key and payload: integers as 8 bytes little-endian (two's complement),
/// texts and blobs as their length in 8 bytes little-endian, then their bytes.
class RowChecksum {
 public:
  RowChecksum& integer(long long v) {
    unsigned char bytes[8];
    const auto bits = static_cast<std::uint64_t>(v);
    for (std::size_t i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(bits >> (8 * i));
    crc_ = crc32c(bytes, sizeof bytes, crc_);
    return *this;
  }
  RowChecksum& bytes(const void* data, std::size_t size) {
    integer(static_cast<long long>(size));
    crc_ = crc32c(data, size, crc_);
    return *this;
  }
  RowChecksum& text(const std::string& s) { return bytes(s.data(), s.size()); }
  RowChecksum& blob(const std::vector<unsigned char>& b) { return bytes(b.data(), b.size()); }
  long long value() const noexcept { return crc_; }

 private:
  std::uint32_t crc_ = 0;
};

long long series_checksum(long long outage_row, const std::string& method, const std::vector<unsigned char>& blob) {
  return RowChecksum().integer(outage_row).text(method).blob(blob).value();
}
long long track_checksum(long long run, const std::string& vehicle, const std::string& scheme,
                         const std::string& method, long long visible_sats, const std::vector<unsigned char>& blob) {
  return RowChecksum().integer(run).text(vehicle).text(scheme).text(method).integer(visible_sats).blob(blob).value();
}
long long sky_checksum(long long run, const std::string& vehicle, long long prn, const std::string& points) {
  return RowChecksum().integer(run).text(vehicle).integer(prn).text(points).value();
}

/// DataError naming where() unless column `col` of the current row holds `computed`.
template <class Where>
void expect_checksum(const Statement& st, int col, long long computed, Where&& where) {
  if (st.is_null(col)) throw DataError(where(), std::string("no checksum") + kDamagedStore);
  if (st.integer_at(col) != computed) throw DataError(where(), std::string("checksum mismatch") + kDamagedStore);
}

std::string unit_part(long long run, const std::string& vehicle) {
  return "run " + std::to_string(run) + ", vehicle '" + vehicle + "'";
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Database::Database(const std::string& file, std::string shown, Mode mode) : shown_(std::move(shown)) {
  const int flags = mode == Mode::create ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READWRITE;
  const int rc = sqlite3_open_v2(file.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw Error("results database '" + shown_ + "': cannot open: " + msg +
                (mode == Mode::create ? " (does its folder exist and is it writable?)" : ""));
  }
  sqlite3_extended_result_codes(db_, 1);
  // Declared foreign keys are a check on this module's own writers; SQLite ignores them
  // unless asked, and the pragma is a no-op inside a transaction, hence here.
  exec("PRAGMA foreign_keys = ON", "configure");
}

Database::~Database() { sqlite3_close(db_); }

void Database::exec(const std::string& sql, const char* action) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    sqlite3_free(err);
    fail(action);
  }
}

Error Database::error(const char* action) const {
  const int code = sqlite3_errcode(db_);
  const int primary = code & 0xff;
  const int sys = sqlite3_system_errno(db_);
  const std::string prefix = "results database '" + shown_ + "': ";
  const std::string detail = std::string("cannot ") + action + ": " + sqlite3_errmsg(db_);
  // SQLite's unix layer reports ENOSPC as SQLITE_FULL but a quota (EDQUOT) or the file-size
  // limit (EFBIG) as a failed write, and the errno is often lost by then: a failed write is
  // most likely one of those.
  if (primary == SQLITE_FULL || code == SQLITE_IOERR_WRITE || sys == ENOSPC || sys == EDQUOT || sys == EFBIG) {
    return Error(prefix + "disk full (or a quota or file-size limit reached, or the disk failed): " + detail +
                 "; free some space and run again (a work store resumes where it stopped)");
  }
  if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED) {
    return Error(prefix + "in use by another process (it is locked while a study writes it): " + detail);
  }
  if (primary == SQLITE_READONLY || primary == SQLITE_CANTOPEN || primary == SQLITE_PERM || sys == EACCES ||
      sys == EROFS) {
    return Error(prefix + "cannot be written there: " + detail);
  }
  return Error(prefix + detail);
}

void Database::rollback_quietly() noexcept {
  if (db_ != nullptr && sqlite3_get_autocommit(db_) == 0) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

void Database::close() {
  if (db_ == nullptr) return;
  // SQLITE_BUSY here means a statement of this module is still open, not another process.
  if (sqlite3_close(db_) != SQLITE_OK) {
    throw Error("results database '" + shown_ + "': cannot close: " + sqlite3_errmsg(db_));
  }
  db_ = nullptr;
}

// ---------------------------------------------------------------------------------------------

Statement::Statement(Database& db, const char* sql) : db_(db) {
  db_.check(sqlite3_prepare_v2(db_.handle(), sql, -1, &stmt_, nullptr), "prepare a statement");
}
Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement& Statement::text(const std::string& s) {
  db_.check(sqlite3_bind_text(stmt_, ++index_, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT), "bind");
  return *this;
}
Statement& Statement::integer(long long v) {
  db_.check(sqlite3_bind_int64(stmt_, ++index_, static_cast<sqlite3_int64>(v)), "bind");
  return *this;
}
Statement& Statement::real(double v) {
  ++index_;
  db_.check(std::isfinite(v) ? sqlite3_bind_double(stmt_, index_, v) : sqlite3_bind_null(stmt_, index_), "bind");
  return *this;
}
Statement& Statement::null() {
  db_.check(sqlite3_bind_null(stmt_, ++index_), "bind");
  return *this;
}
Statement& Statement::blob(const std::vector<unsigned char>& bytes) {
  // A non-null pointer even for no byte: a null one would bind NULL, not an empty blob.
  static const unsigned char kNone = 0;
  const void* data = bytes.empty() ? &kNone : bytes.data();
  db_.check(sqlite3_bind_blob(stmt_, ++index_, data, static_cast<int>(bytes.size()), SQLITE_TRANSIENT), "bind");
  return *this;
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
  index_ = 0;
}

void Statement::run() {
  if (sqlite3_step(stmt_) != SQLITE_DONE) {
    // Taken before the reset, which would replace the step's error.
    const Error e = db_.error("write");
    reset();
    throw e;
  }
  reset();
}

bool Statement::next() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) {
    reset();
    return false;
  }
  const Error e = db_.error("read");
  reset();
  throw e;
}

bool Statement::is_null(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
long long Statement::integer_at(int col) const { return static_cast<long long>(sqlite3_column_int64(stmt_, col)); }
double Statement::real_at(int col) const { return is_null(col) ? std::nan("") : sqlite3_column_double(stmt_, col); }
std::string Statement::text_at(int col) const {
  const unsigned char* t = sqlite3_column_text(stmt_, col);
  const int n = sqlite3_column_bytes(stmt_, col);
  return t != nullptr ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(n)) : std::string();
}
std::vector<unsigned char> Statement::blob_at(int col) const {
  const auto* p = static_cast<const unsigned char*>(sqlite3_column_blob(stmt_, col));
  const int n = sqlite3_column_bytes(stmt_, col);
  return p != nullptr ? std::vector<unsigned char>(p, p + n) : std::vector<unsigned char>();
}

// ---------------------------------------------------------------------------------------------

void create_schema(Database& db) {
  db.exec(kSchema, "create the schema");
  db.exec("PRAGMA user_version = " + std::to_string(kResultsSchemaVersion) +
              "; PRAGMA application_id = " + std::to_string(kResultsApplicationId),
          "create the schema");
}

void add_checksum_columns(Database& db) {
  for (const ChecksumColumn& c : kChecksumColumns) {
    db.exec(std::string("ALTER TABLE ") + c.table + " ADD COLUMN " + c.column + " INTEGER", "create the schema");
  }
}

bool has_checksum_columns(Database& db) {
  std::size_t found = 0;
  for (const ChecksumColumn& c : kChecksumColumns) {
    Statement st(db, "SELECT COUNT(*) FROM pragma_table_info(?) WHERE name = ?");
    st.text(c.table).text(c.column);
    while (st.next()) found += st.integer_at(0) > 0 ? 1u : 0u;
  }
  if (found != 0 && found != std::size(kChecksumColumns)) {
    throw DataError(db.shown(), "has " + std::to_string(found) + " of the work store's " +
                                    std::to_string(std::size(kChecksumColumns)) + " checksum columns" + kDamagedStore);
  }
  return found != 0;
}

void verify_checksums(Database& db) {
  {
    Statement st(db,
                 "SELECT e.outage_row, e.method, e.error_1hz_m, e.error_1hz_m_crc32c, o.run, o.vehicle "
                 "FROM error_series e LEFT JOIN outages o ON o.id = e.outage_row ORDER BY e.outage_row, e.method");
    while (st.next()) {
      const std::string method = st.text_at(1);
      expect_checksum(st, 3, series_checksum(st.integer_at(0), method, st.blob_at(2)), [&] {
        const std::string unit = st.is_null(4) ? "no outages row" : unit_part(st.integer_at(4), st.text_at(5));
        return where_row(db, "error_series", st.integer_at(0)) + " (method '" + method + "', " + unit + ")";
      });
    }
  }
  {
    Statement st(
        db, "SELECT id, run, vehicle, scheme, method, visible_sats, points, points_crc32c FROM tracks ORDER BY id");
    while (st.next()) {
      const std::string vehicle = st.text_at(2);
      expect_checksum(
          st, 7,
          track_checksum(st.integer_at(1), vehicle, st.text_at(3), st.text_at(4), st.integer_at(5), st.blob_at(6)),
          [&] {
            return where_row(db, "tracks", st.integer_at(0)) + " (" + unit_part(st.integer_at(1), vehicle) + ")";
          });
    }
  }
  {
    Statement st(db, "SELECT rowid, run, vehicle, prn, points, points_crc32c FROM sky ORDER BY rowid");
    while (st.next()) {
      const std::string vehicle = st.text_at(2);
      expect_checksum(st, 5, sky_checksum(st.integer_at(1), vehicle, st.integer_at(3), st.text_at(4)), [&] {
        return where_row(db, "sky", st.integer_at(0)) + " (" + unit_part(st.integer_at(1), vehicle) + ", PRN " +
               std::to_string(st.integer_at(3)) + ")";
      });
    }
  }
}

long long seed_to_sql(std::uint64_t seed) noexcept { return static_cast<long long>(static_cast<std::int64_t>(seed)); }
std::uint64_t seed_from_sql(long long v) noexcept { return static_cast<std::uint64_t>(static_cast<std::int64_t>(v)); }

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i == 0 ? "" : ",") + items[i];
  return out;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::size_t from = 0;
  while (true) {
    const std::size_t comma = text.find(',', from);
    out.push_back(text.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

void check_header(const RunResults& header) {
  RunResults description;
  description.schemes = header.schemes;
  description.methods = header.methods;
  scheme_statistics(description);
  for (const std::string& s : header.schemes) {
    if (s.find(',') != std::string::npos) throw DataError("RunResults::schemes", "scheme '" + s + "' contains a comma");
  }
}

void sort_units(std::vector<StoredUnit>& units) {
  std::sort(units.begin(), units.end(), [](const StoredUnit& a, const StoredUnit& b) {
    return std::tie(a.unit_order, a.run, a.vehicle) < std::tie(b.unit_order, b.run, b.vehicle);
  });
}

std::vector<std::uint64_t> seeds_in_order_of_use(const std::vector<StoredUnit>& units) {
  std::vector<std::uint64_t> out;
  for (const StoredUnit& u : units) {
    if (u.traffic_seed && std::find(out.begin(), out.end(), *u.traffic_seed) == out.end()) {
      out.push_back(*u.traffic_seed);
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------

RowWriter::RowWriter(Database& db, std::vector<std::string> methods, bool checksums)
    : db_(db),
      methods_(std::move(methods)),
      checksums_(checksums),
      unit_(db, "INSERT INTO units (run, vehicle, unit_order, status, traffic_seed, reason) VALUES (?,?,?,?,?,?)"),
      vehicle_(db,
               "INSERT INTO vehicles (run, vehicle, start_s, end_s, nav_start_s, gnss_epochs, fixes, "
               "gnss_epochs_in_imu_gaps, distance_m, skipped_reason) VALUES (?,?,?,?,?,?,?,?,?,?)"),
      outage_(db,
              "INSERT INTO outages (run, scheme, vehicle, outage, start_s, duration_s, visible_sats, placed_by, "
              "mean_speed_mps) VALUES (?,?,?,?,?,?,?,?,?)"),
      metric_(db,
              "INSERT INTO metrics (outage_row, run, method, rms_2d_m, max_2d_m, end_2d_m, start_2d_m, samples, "
              "before_fused, "
              "before_rejected, before_resets, before_nis_sum, before_nis_dof, during_fused, during_rejected, "
              "during_resets, during_nis_sum, during_nis_dof) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)"),
      series_(db, checksums ? "INSERT INTO error_series (outage_row, method, error_1hz_m, error_1hz_m_crc32c) "
                              "VALUES (?,?,?,?)"
                            : "INSERT INTO error_series (outage_row, method, error_1hz_m) VALUES (?,?,?)"),
      pci_(db,
           "INSERT INTO pci_outages (outage_row, method, models_attempted, models_fitted, cascades, "
           "training_samples, training_span_s, target_rms, vaf_pct, inputs_clamped, corrections_applied, "
           "corrections_guarded, max_abs_correction, models_gated, validation_ratio, reason, "
           "training_emptied_s) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)"),
      track_(db, checksums ? "INSERT INTO tracks (run, vehicle, scheme, method, visible_sats, points, points_crc32c) "
                             "VALUES (?,?,?,?,?,?,?)"
                           : "INSERT INTO tracks (run, vehicle, scheme, method, visible_sats, points) "
                             "VALUES (?,?,?,?,?,?)"),
      sky_(db, checksums ? "INSERT INTO sky (run, vehicle, prn, points, points_crc32c) VALUES (?,?,?,?,?)"
                         : "INSERT INTO sky (run, vehicle, prn, points) VALUES (?,?,?,?)") {}

void RowWriter::header(const RunResults& h, const std::string& created_by, bool null_without_seeds) {
  Statement st(db_,
               "INSERT INTO runs (scenario, scenario_file, seed, start_utc, gps_week, gps_tow_s, duration_s, "
               "imu_preset, pci_settings, error_sources, schemes, methods, created_by, runs, traffic_seeds) "
               "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  st.text(h.scenario).text(h.scenario_file).integer(seed_to_sql(h.seed)).text(h.start_utc).integer(h.gps_week);
  st.real(h.gps_tow_s).real(h.duration_s).text(h.imu_preset).text(h.pci_settings).text(h.error_sources);
  st.text(join(h.schemes));
  st.text(join(h.methods));
  st.text(created_by).integer(h.runs);
  if (!null_without_seeds || !h.traffic_seeds.empty()) {
    std::string seeds;
    for (std::size_t i = 0; i < h.traffic_seeds.size(); ++i) {
      seeds += (i == 0 ? "" : ",") + std::to_string(h.traffic_seeds[i]);
    }
    st.text(seeds);
  } else {
    st.null();
  }
  st.run();
}

void RowWriter::study(const StudyKeys& keys) {
  Statement st(db_, "INSERT INTO study (key, value) VALUES (?,?)");
  for (const auto& [key, value] : keys) st.text(key).text(value).run();
}

void RowWriter::unit(int run, const std::string& vehicle, std::int64_t unit_order, bool done,
                     std::optional<std::uint64_t> traffic_seed, const std::string& reason) {
  unit_.integer(run).text(vehicle).integer(unit_order).text(done ? "done" : "failed");
  if (traffic_seed) {
    unit_.integer(seed_to_sql(*traffic_seed));
  } else {
    unit_.null();
  }
  unit_.text(reason).run();
}

void RowWriter::vehicle(const VehicleResult& v) {
  vehicle_.integer(v.run).text(v.vehicle).real(v.start_s).real(v.end_s).real(v.nav_start_s).integer(v.gnss_epochs);
  vehicle_.integer(v.fixes).integer(v.gnss_epochs_in_imu_gaps).real(v.distance_m).text(v.skipped_reason).run();
  if (v.gnss_availability.empty()) return;
  // Multi-system drives only, as outage_systems: a GPS-only study's file keeps its schema.
  db_.exec(kGnssAvailabilityTable, "create the gnss_availability table");
  Statement row(
      db_,
      "INSERT INTO gnss_availability (run, vehicle, position, system, epochs, lc_fix_epochs, tc_aiding_epochs, "
      "mean_received, pdop_epochs, mean_pdop, median_pdop) VALUES (?,?,?,?,?,?,?,?,?,?,?)");
  for (std::size_t i = 0; i < v.gnss_availability.size(); ++i) {
    const GnssAvailability& a = v.gnss_availability[i];
    row.integer(v.run).text(v.vehicle).integer(static_cast<long long>(i)).text(a.system).integer(a.epochs);
    row.integer(a.lc_fix_epochs).integer(a.tc_aiding_epochs).real(a.mean_received).integer(a.pdop_epochs);
    row.real(a.mean_pdop).real(a.median_pdop).run();
  }
}

void RowWriter::outage(const OutageResult& o) {
  outage_.integer(o.run).text(o.scheme).text(o.vehicle).integer(o.id).real(o.start_s).real(o.duration_s);
  outage_.integer(o.visible_sats).text(o.placed_by).real(o.mean_speed_mps).run();
  const long long row = db_.last_row();
  if (!o.systems_remaining.empty()) {
    // Multi-system drives only: the table is made by the first such outage, so that a GPS-only
    // study's file keeps the schema it had.
    db_.exec(kOutageSystemsTable, "create the outage_systems table");
    Statement(db_, "INSERT INTO outage_systems (outage_row, systems_remaining) VALUES (?,?)")
        .integer(row)
        .text(o.systems_remaining)
        .run();
  }
  const MethodOutageMetrics none;
  for (const std::string& id : methods_) {
    const MethodOutageMetrics* mm = o.metrics(id);
    const MethodOutageMetrics& v = mm != nullptr ? *mm : none;
    metric_.integer(row).integer(o.run).text(id).real(v.rms_2d_m).real(v.max_2d_m).real(v.end_2d_m).real(v.start_2d_m);
    metric_.integer(v.samples);
    for (const UpdateCounts* c : {&v.updates_before, &v.updates_during}) {
      metric_.integer(c->fused).integer(c->rejected).integer(c->resets).real(c->nis_sum).integer(c->nis_dof);
    }
    metric_.run();
    const std::vector<unsigned char> series = encode_series(v.error_1hz_m);
    series_.integer(row).text(id).blob(series);
    if (checksums_) series_.integer(series_checksum(row, id, series));
    series_.run();
    if (v.pci) {
      const PciOutageMetrics& p = *v.pci;
      pci_.integer(row).text(id).integer(p.models_attempted).integer(p.models_fitted).integer(p.cascades);
      pci_.integer(p.training_samples).real(p.training_span_s).real(p.target_rms).real(p.vaf_pct);
      pci_.integer(p.inputs_clamped).integer(p.corrections_applied).integer(p.corrections_guarded);
      pci_.real(p.max_abs_correction).integer(p.models_gated).real(p.validation_ratio).text(p.reason);
      pci_.real(p.training_emptied_s).run();
    }
  }
}

void RowWriter::track(int run, const Track& t) {
  const std::vector<unsigned char> points = encode_track(t.points);
  track_.integer(run).text(t.vehicle).text(t.scheme).text(t.method).integer(t.visible_sats).blob(points);
  if (checksums_) track_.integer(track_checksum(run, t.vehicle, t.scheme, t.method, t.visible_sats, points));
  track_.run();
}

void RowWriter::sky(int run, const std::string& vehicle, const SkyTrack& s) {
  const int key = sky_track_key(s.system, s.prn);
  const std::string points = encode_sky(s.points, key);
  sky_.integer(run).text(vehicle).integer(key).text(points);
  if (checksums_) sky_.integer(sky_checksum(run, vehicle, key, points));
  sky_.run();
}

// ---------------------------------------------------------------------------------------------

namespace {

void load_description(Database& db, Contents& c) {
  const std::string& shown = db.shown();
  const long long version = pragma_value(db, "PRAGMA user_version");
  if (version != kResultsSchemaVersion) {
    if (version >= 1 && version < kResultsSchemaVersion) {
      throw DataError(shown, "written by an older sumonav (schema " + std::to_string(version) + "); re-run the study");
    }
    if (version > kResultsSchemaVersion) {
      throw DataError(shown, "written by a newer sumonav (schema " + std::to_string(version) + ")");
    }
    throw DataError(shown, "not a sumonav results file (PRAGMA user_version " + std::to_string(version) + ")");
  }
  const long long app = pragma_value(db, "PRAGMA application_id");
  if (app != kResultsApplicationId) {
    throw DataError(shown, "not a sumonav results file (PRAGMA application_id " + std::to_string(app) + ")");
  }

  {
    Statement st(db,
                 "SELECT scenario, scenario_file, seed, start_utc, gps_week, gps_tow_s, duration_s, imu_preset, "
                 "schemes, methods, created_by, runs, traffic_seeds, pci_settings, error_sources FROM runs");
    int rows = 0;
    while (st.next()) {
      ++rows;
      RunResults& h = c.header;
      h.scenario = st.text_at(0);
      h.scenario_file = st.text_at(1);
      h.seed = seed_from_sql(st.integer_at(2));
      h.start_utc = st.text_at(3);
      h.gps_week = to_int(st.integer_at(4), shown + " runs", "gps_week");
      h.gps_tow_s = st.real_at(5);
      h.duration_s = st.real_at(6);
      h.imu_preset = st.text_at(7);
      h.pci_settings = st.text_at(13);
      h.error_sources = st.text_at(14);
      h.schemes = split(st.text_at(8));
      h.methods = split(st.text_at(9));
      c.created_by = st.text_at(10);
      h.runs = to_int(st.integer_at(11), shown + " runs", "runs");
      c.traffic_seeds_stored = !st.is_null(12);
      for (const std::string& s : split(st.text_at(12))) {
        std::size_t used = 0;
        unsigned long long v = 0;
        try {
          v = std::stoull(s, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != s.size() || s.empty() || s[0] == '-') {
          throw DataError(shown + " runs.traffic_seeds", "'" + s + "' is not an unsigned 64-bit seed");
        }
        h.traffic_seeds.push_back(static_cast<std::uint64_t>(v));
      }
    }
    if (rows != 1) throw DataError(shown, "table runs has " + std::to_string(rows) + " rows, not 1");
  }
  try {
    check_header(c.header);
  } catch (const DataError& e) {
    throw DataError(shown + " runs", e.what());
  }
  {
    Statement st(db, "SELECT key, value FROM study ORDER BY key");
    while (st.next()) c.study[st.text_at(0)] = st.text_at(1);
  }
}

// SQL returns the metrics by method text; OutageResult::methods goes in the study's order.
void insert_in_study_order(OutageResult& o, MethodOutageMetrics m, const std::vector<std::string>& methods,
                           const std::string& where) {
  const auto rank = [&](const std::string& id) {
    return std::find(methods.begin(), methods.end(), id) - methods.begin();
  };
  if (rank(m.method) == static_cast<std::ptrdiff_t>(methods.size())) {
    throw DataError(where, "method '" + m.method + "' is not among the study's methods '" + join(methods) + "'");
  }
  const auto after = std::find_if(o.methods.begin(), o.methods.end(),
                                  [&](const MethodOutageMetrics& x) { return rank(x.method) > rank(m.method); });
  o.methods.insert(after, std::move(m));
}

Contents load_in_transaction(Database& db, bool with_units) {
  const std::string& shown = db.shown();
  Contents c;
  load_description(db, c);
  if (!with_units) return c;
  if (has_checksum_columns(db)) verify_checksums(db);
  {
    Statement st(db,
                 "SELECT run, vehicle, unit_order, status, traffic_seed, reason FROM units "
                 "ORDER BY unit_order, run, vehicle");
    while (st.next()) {
      StoredUnit u;
      u.run = to_int(st.integer_at(0), shown + " units", "run");
      u.vehicle = st.text_at(1);
      u.unit_order = st.integer_at(2);
      u.done = st.text_at(3) == "done";
      if (!st.is_null(4)) u.traffic_seed = seed_from_sql(st.integer_at(4));
      u.reason = st.text_at(5);
      c.units.push_back(std::move(u));
    }
  }
  // SQLite's ORDER BY on TEXT is bytewise, like std::string's operator<, so the units are
  // already in sort_units() order; sorting again keeps that a property of this code alone.
  sort_units(c.units);
  std::map<std::pair<int, std::string>, std::size_t> unit_of;
  for (std::size_t i = 0; i < c.units.size(); ++i) unit_of[{c.units[i].run, c.units[i].vehicle}] = i;
  const auto find_unit = [&](int run, const std::string& vehicle, const std::string& where) -> StoredUnit& {
    const auto it = unit_of.find({run, vehicle});
    if (it == unit_of.end() || !c.units[it->second].done) {
      throw DataError(where, "vehicle '" + vehicle + "' of run " + std::to_string(run) + " has no done unit");
    }
    return c.units[it->second];
  };

  std::vector<bool> has_vehicle(c.units.size(), false);
  {
    Statement st(db,
                 "SELECT id, run, vehicle, start_s, end_s, nav_start_s, gnss_epochs, fixes, gnss_epochs_in_imu_gaps, "
                 "distance_m, skipped_reason FROM vehicles ORDER BY id");
    while (st.next()) {
      const std::string where = where_row(db, "vehicles", st.integer_at(0));
      VehicleResult v;
      v.run = to_int(st.integer_at(1), where, "run");
      v.vehicle = st.text_at(2);
      v.start_s = st.real_at(3);
      v.end_s = st.real_at(4);
      v.nav_start_s = st.real_at(5);
      v.gnss_epochs = st.integer_at(6);
      v.fixes = st.integer_at(7);
      v.gnss_epochs_in_imu_gaps = st.integer_at(8);
      v.distance_m = st.real_at(9);
      v.skipped_reason = st.text_at(10);
      StoredUnit& u = find_unit(v.run, v.vehicle, where);
      v.unit_order = u.unit_order;
      has_vehicle[static_cast<std::size_t>(&u - c.units.data())] = true;
      u.result = std::move(v);
    }
  }
  for (std::size_t i = 0; i < c.units.size(); ++i) {
    if (c.units[i].done && !has_vehicle[i]) {
      throw DataError(shown, "done unit of vehicle '" + c.units[i].vehicle + "' in run " +
                                 std::to_string(c.units[i].run) + " has no vehicles row");
    }
  }

  if (has_table(db, "gnss_availability")) {
    Statement st(db,
                 "SELECT run, vehicle, system, epochs, lc_fix_epochs, tc_aiding_epochs, mean_received, pdop_epochs, "
                 "mean_pdop, median_pdop FROM gnss_availability ORDER BY run, vehicle, position");
    while (st.next()) {
      const std::string where = "'" + db.shown() + "' gnss_availability of vehicle '" + st.text_at(1) + "'";
      StoredUnit& u = find_unit(to_int(st.integer_at(0), where, "run"), st.text_at(1), where);
      u.result.gnss_availability.push_back({st.text_at(2), st.integer_at(3), st.integer_at(4), st.integer_at(5),
                                            st.real_at(6), st.integer_at(7), st.real_at(8), st.real_at(9)});
    }
  }

  std::map<long long, std::pair<std::size_t, std::size_t>> outage_of;  // row -> (unit, index)
  {
    Statement st(db,
                 "SELECT id, run, scheme, vehicle, outage, start_s, duration_s, visible_sats, placed_by, "
                 "mean_speed_mps FROM outages ORDER BY id");
    while (st.next()) {
      const long long row = st.integer_at(0);
      const std::string where = where_row(db, "outages", row);
      OutageResult o;
      o.run = to_int(st.integer_at(1), where, "run");
      o.scheme = st.text_at(2);
      o.vehicle = st.text_at(3);
      o.id = to_int(st.integer_at(4), where, "outage");
      o.start_s = st.real_at(5);
      o.duration_s = st.real_at(6);
      o.visible_sats = to_int(st.integer_at(7), where, "visible_sats");
      o.placed_by = st.text_at(8);
      o.mean_speed_mps = st.real_at(9);
      StoredUnit& u = find_unit(o.run, o.vehicle, where);
      outage_of[row] = {static_cast<std::size_t>(&u - c.units.data()), u.outages.size()};
      u.outages.push_back(std::move(o));
    }
  }
  const auto outage_at = [&](long long row, const std::string& where) -> OutageResult& {
    const auto it = outage_of.find(row);
    if (it == outage_of.end()) throw DataError(where, "outage_row " + std::to_string(row) + " has no outages row");
    return c.units[it->second.first].outages[it->second.second];
  };
  // The metrics of `method` in the outage of `row`, which a per-method table's row belongs to.
  const auto metrics_at = [&](long long row, const std::string& method, const std::string& where,
                              const char* what) -> MethodOutageMetrics& {
    OutageResult& o = outage_at(row, where);
    const auto m = std::find_if(o.methods.begin(), o.methods.end(),
                                [&](const MethodOutageMetrics& x) { return x.method == method; });
    if (m == o.methods.end())
      throw DataError(where, std::string(what) + " of method '" + method + "' without a metrics row");
    return *m;
  };
  {
    Statement st(db,
                 "SELECT outage_row, method, rms_2d_m, max_2d_m, end_2d_m, start_2d_m, samples, before_fused, "
                 "before_rejected, "
                 "before_resets, before_nis_sum, before_nis_dof, during_fused, during_rejected, during_resets, "
                 "during_nis_sum, during_nis_dof FROM metrics ORDER BY outage_row, method");
    while (st.next()) {
      const std::string where = where_row(db, "metrics", st.integer_at(0));
      MethodOutageMetrics m;
      m.method = st.text_at(1);
      m.rms_2d_m = st.real_at(2);
      m.max_2d_m = st.real_at(3);
      m.end_2d_m = st.real_at(4);
      m.start_2d_m = st.real_at(5);
      m.samples = to_int(st.integer_at(6), where, "samples");
      int col = 7;
      for (UpdateCounts* counts : {&m.updates_before, &m.updates_during}) {
        const std::string phase = counts == &m.updates_before ? "before_" : "during_";
        counts->fused = to_int(st.integer_at(col++), where, phase + "fused");
        counts->rejected = to_int(st.integer_at(col++), where, phase + "rejected");
        counts->resets = to_int(st.integer_at(col++), where, phase + "resets");
        counts->nis_sum = st.real_at(col++);
        counts->nis_dof = to_int(st.integer_at(col++), where, phase + "nis_dof");
      }
      insert_in_study_order(outage_at(st.integer_at(0), where), std::move(m), c.header.methods, where);
    }
  }
  {
    if (has_table(db, "outage_systems")) {
      Statement st(db, "SELECT outage_row, systems_remaining FROM outage_systems ORDER BY outage_row");
      while (st.next()) {
        outage_at(st.integer_at(0), where_row(db, "outage_systems", st.integer_at(0))).systems_remaining =
            st.text_at(1);
      }
    }
  }
  {
    Statement st(db, "SELECT outage_row, method, error_1hz_m FROM error_series ORDER BY outage_row, method");
    while (st.next()) {
      const std::string where = where_row(db, "error_series", st.integer_at(0));
      metrics_at(st.integer_at(0), st.text_at(1), where, "error series").error_1hz_m =
          decode_series(st.blob_at(2), where);
    }
  }
  {
    Statement st(db,
                 "SELECT outage_row, method, models_attempted, models_fitted, cascades, training_samples, "
                 "training_span_s, target_rms, vaf_pct, inputs_clamped, corrections_applied, corrections_guarded, "
                 "max_abs_correction, models_gated, validation_ratio, reason, training_emptied_s FROM pci_outages "
                 "ORDER BY outage_row, method");
    while (st.next()) {
      const std::string where = where_row(db, "pci_outages", st.integer_at(0));
      MethodOutageMetrics& m = metrics_at(st.integer_at(0), st.text_at(1), where, "PCI row");
      PciOutageMetrics p;
      p.models_attempted = to_int(st.integer_at(2), where, "models_attempted");
      p.models_fitted = to_int(st.integer_at(3), where, "models_fitted");
      p.cascades = to_int(st.integer_at(4), where, "cascades");
      p.training_samples = to_int(st.integer_at(5), where, "training_samples");
      p.training_span_s = st.real_at(6);
      p.target_rms = st.real_at(7);
      p.vaf_pct = st.real_at(8);
      p.inputs_clamped = to_int(st.integer_at(9), where, "inputs_clamped");
      p.corrections_applied = to_int(st.integer_at(10), where, "corrections_applied");
      p.corrections_guarded = to_int(st.integer_at(11), where, "corrections_guarded");
      p.max_abs_correction = st.real_at(12);
      p.models_gated = to_int(st.integer_at(13), where, "models_gated");
      p.validation_ratio = st.real_at(14);
      p.reason = st.text_at(15);
      p.training_emptied_s = st.real_at(16);
      m.pci = p;
    }
  }
  {
    Statement st(db, "SELECT id, run, vehicle, scheme, method, visible_sats, points FROM tracks ORDER BY id");
    while (st.next()) {
      const std::string where = where_row(db, "tracks", st.integer_at(0));
      Track t;
      const int run = to_int(st.integer_at(1), where, "run");
      t.vehicle = st.text_at(2);
      t.scheme = st.text_at(3);
      t.method = st.text_at(4);
      t.visible_sats = to_int(st.integer_at(5), where, "visible_sats");
      t.points = decode_track(st.blob_at(6), where);
      find_unit(run, t.vehicle, where).tracks.push_back(std::move(t));
    }
  }
  {
    Statement st(db, "SELECT rowid, run, vehicle, prn, points FROM sky ORDER BY rowid");
    while (st.next()) {
      const std::string where = where_row(db, "sky", st.integer_at(0));
      const int run = to_int(st.integer_at(1), where, "run");
      const std::string vehicle = st.text_at(2);
      SkyTrack s = sky_track_from_key(to_int(st.integer_at(3), where, "prn"), where);
      s.points = decode_sky(st.text_at(4), where);
      find_unit(run, vehicle, where).sky.push_back(std::move(s));
    }
  }
  return c;
}

}  // namespace

Contents load(Database& db, bool with_units) {
  // One read transaction, so that every table is read from the same committed state.
  const bool own = sqlite3_get_autocommit(db.handle()) != 0;
  if (own) db.exec("BEGIN", "read");
  try {
    Contents c = load_in_transaction(db, with_units);
    if (own) db.exec("COMMIT", "read");
    return c;
  } catch (...) {
    if (own) db.rollback_quietly();
    throw;
  }
}

// ---------------------------------------------------------------------------------------------

RunResults assemble(const Contents& c) {
  RunResults r = c.header;
  r.vehicles.clear();
  r.outages.clear();
  r.failed_units.clear();
  r.tracks.clear();
  r.sky.clear();
  r.sky_vehicle.clear();
  r.roads.clear();
  if (!c.traffic_seeds_stored) r.traffic_seeds = seeds_in_order_of_use(c.units);

  struct Key {
    std::size_t scheme, unit;
    int id, minus_visible;
    const OutageResult* outage;
  };
  std::vector<Key> keys;
  for (std::size_t i = 0; i < c.units.size(); ++i) {
    const StoredUnit& u = c.units[i];
    if (!u.done) {
      r.failed_units.push_back({u.run, u.unit_order, u.vehicle, u.traffic_seed.value_or(0), u.reason});
      continue;
    }
    r.vehicles.push_back(u.result);
    if (u.run == 0) r.tracks.insert(r.tracks.end(), u.tracks.begin(), u.tracks.end());
    for (const OutageResult& o : u.outages) {
      const auto s = std::find(r.schemes.begin(), r.schemes.end(), o.scheme);
      if (s == r.schemes.end()) {
        throw DataError(
            "outage " + std::to_string(o.id) + " of vehicle '" + o.vehicle + "' in run " + std::to_string(o.run),
            "scheme '" + o.scheme + "' is not among the study's schemes '" + join(r.schemes) + "'");
      }
      keys.push_back({static_cast<std::size_t>(s - r.schemes.begin()), i, o.id, -o.visible_sats, &o});
    }
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return std::tie(a.scheme, a.unit, a.id, a.minus_visible) < std::tie(b.scheme, b.unit, b.id, b.minus_visible);
  });
  r.outages.reserve(keys.size());
  for (const Key& k : keys) r.outages.push_back(*k.outage);

  const auto scored = [](const StoredUnit& u) {
    return std::any_of(u.outages.begin(), u.outages.end(), [](const OutageResult& o) {
      return std::any_of(o.methods.begin(), o.methods.end(),
                         [](const MethodOutageMetrics& m) { return std::isfinite(m.rms_2d_m); });
    });
  };
  for (const bool need_scored : {true, false}) {
    const auto it = std::find_if(c.units.begin(), c.units.end(), [&](const StoredUnit& u) {
      return u.done && u.run == 0 && !u.sky.empty() && (!need_scored || scored(u));
    });
    if (it != c.units.end()) {
      r.sky_vehicle = it->vehicle;
      r.sky = it->sky;
      break;
    }
  }
  return r;
}

}  // namespace sumonav::results::store
