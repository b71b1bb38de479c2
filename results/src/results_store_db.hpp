#pragma once
// Internal to results_store*.cpp: the SQLite connection and statements with errors naming the
// file, the schema-3 text, the row writers shared by the work store and the whole-file writer,
// and the reader that loads a file into units (ordered by unit_order) and rebuilds RunResults.

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/results/outage_statistics.hpp"
#include "sumonav/results/results_store.hpp"
#include "sumonav/results/run_results.hpp"

namespace sumonav::results::store {

/// One open database; every failure becomes an Error naming `shown` (the path the caller
/// gave, not a temporary file) with SQLite's message, and saying "disk full" when it is.
class Database {
 public:
  enum class Mode { create, existing };  // existing: read-write, the file must exist
  Database(const std::string& file, std::string shown, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Runs `sql` (one or more statements); `action` says what for the error message.
  void exec(const std::string& sql, const char* action);
  /// The Error for the connection's last failure while doing `action`.
  Error error(const char* action) const;
  [[noreturn]] void fail(const char* action) const { throw error(action); }
  void check(int rc, const char* action) const {
    if (rc != SQLITE_OK) fail(action);
  }
  sqlite3* handle() const noexcept { return db_; }
  const std::string& shown() const noexcept { return shown_; }
  std::int64_t last_row() const noexcept { return sqlite3_last_insert_rowid(db_); }
  /// Rolls an open transaction back; failures are ignored (SQLite has then rolled back itself).
  void rollback_quietly() noexcept;
  /// Closes explicitly so that a failure to close (the final write) is reported.
  void close();

 private:
  sqlite3* db_ = nullptr;
  std::string shown_;
};

/// A prepared statement: bind parameters in order, then run() (no result) or next() (rows).
class Statement {
 public:
  Statement(Database& db, const char* sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& text(const std::string& s);
  Statement& integer(long long v);
  /// NULL for NaN and infinities, which have no SQL value.
  Statement& real(double v);
  Statement& null();
  Statement& blob(const std::vector<unsigned char>& bytes);

  /// Executes a statement returning no row, then resets it for the next bindings.
  void run();
  /// Steps to the next row: false at the end (the statement is then reset).
  bool next();

  bool is_null(int col) const;
  long long integer_at(int col) const;
  double real_at(int col) const;  ///< NaN for NULL
  std::string text_at(int col) const;
  std::vector<unsigned char> blob_at(int col) const;

 private:
  void reset();
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
  int index_ = 0;
};

/// The schema-3 tables, views and the two PRAGMAs of a fresh file.
void create_schema(Database& db);

/// Adds the work store's checksum columns to a fresh schema: error_series.error_1hz_m_crc32c,
/// tracks.points_crc32c and sky.points_crc32c, each the CRC-32C of the row's key and payload
/// (results_store.hpp). Finished files (write_results_sqlite) have none.
void add_checksum_columns(Database& db);
/// True when the file has the checksum columns (a work store), false when it has none (a
/// finished file); DataError when it has some only.
bool has_checksum_columns(Database& db);
/// Checks every checksum of a file that has them: DataError naming the file, the table, the
/// row and its unit (run, vehicle) for a mismatch or a missing checksum.
void verify_checksums(Database& db);

/// A seed's 64 bits as the signed integer SQLite stores, and back.
long long seed_to_sql(std::uint64_t seed) noexcept;
std::uint64_t seed_from_sql(long long v) noexcept;

std::string join(const std::vector<std::string>& items);
std::vector<std::string> split(const std::string& text);

/// DataError unless the description of `header` is consistent (methods, schemes).
void check_header(const RunResults& header);

/// One unit as stored: a done unit with its vehicle and what it produced, or a failed one.
struct StoredUnit {
  int run = 0;
  std::string vehicle;
  std::int64_t unit_order = 0;
  bool done = true;
  std::optional<std::uint64_t> traffic_seed;
  std::string reason;    ///< failed units only
  VehicleResult result;  ///< done units only
  std::vector<OutageResult> outages;
  std::vector<Track> tracks;
  std::vector<SkyTrack> sky;
};

/// A whole file: the description (RunResults without vehicles, outages, ...), its study keys
/// and its units sorted by (unit_order, run, vehicle).
struct Contents {
  RunResults header;
  bool traffic_seeds_stored = false;  ///< runs.traffic_seeds is not NULL
  std::string created_by;
  StudyKeys study;
  std::vector<StoredUnit> units;
};

/// Orders units by (unit_order, run, vehicle): the order of everything read back.
void sort_units(std::vector<StoredUnit>& units);

/// The distinct known traffic seeds of `units` (sorted) in order of first use.
std::vector<std::uint64_t> seeds_in_order_of_use(const std::vector<StoredUnit>& units);

/// Writes the rows of one study into a database whose schema exists, inside the caller's
/// transaction. Statements are prepared once and reused.
class RowWriter {
 public:
  /// `methods`: the ids of the methods run (methods_run()), the metrics rows of each outage;
  /// `checksums`: fill the work store's checksum columns (add_checksum_columns()).
  RowWriter(Database& db, std::vector<std::string> methods, bool checksums = false);

  /// The runs row; traffic_seeds NULL when `null_without_seeds` and the header lists none.
  void header(const RunResults& header, const std::string& created_by, bool null_without_seeds);
  void study(const StudyKeys& keys);
  void unit(int run, const std::string& vehicle, std::int64_t unit_order, bool done,
            std::optional<std::uint64_t> traffic_seed, const std::string& reason);
  void vehicle(const VehicleResult& v);
  /// The outage row, its metrics rows (one per method run) and their error series.
  void outage(const OutageResult& o);
  void track(int run, const Track& t);
  void sky(int run, const std::string& vehicle, const SkyTrack& s);

 private:
  Database& db_;
  std::vector<std::string> methods_;
  bool checksums_;
  Statement unit_;
  Statement vehicle_;
  Statement outage_;
  Statement metric_;
  Statement series_;
  Statement pci_;
  Statement track_;
  Statement sky_;
};

/// Loads a schema-3 file (its description and study keys only unless `with_units`; with them,
/// after verify_checksums() when the file has checksums). DataError naming `db.shown()` for
/// another schema, an inconsistent content or a damaged blob.
Contents load(Database& db, bool with_units = true);

/// RunResults from loaded contents (see ResultsStore::read()).
RunResults assemble(const Contents& contents);

}  // namespace sumonav::results::store
