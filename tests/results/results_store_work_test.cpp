// ResultsStore, the incremental work store: units added in any order read back in study
// order, resuming, refusing another study or a duplicate unit, the lock, the blobs' checksums
// (a damaged or older store refused), kill -9 at any moment, and a full disk (a file-size
// limit in a child process).

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "results_store_study.hpp"
#include "sumonav/core/crc32c.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/results/results_store.hpp"
#include "temp_dir.hpp"

namespace sumonav::results {
namespace {

using Units = std::set<std::pair<int, std::string>>;

std::size_t entries(const std::filesystem::path& dir) {
  return static_cast<std::size_t>(
      std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()));
}

/// The message of the Error `f` throws, "no error" when it throws none.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

/// Adds the study's units in a scrambled order, the failed ones in between.
void add_scrambled(ResultsStore& store) {
  const std::vector<UnitRecord> units = test::study_units();
  ASSERT_EQ(units.size(), 8u);
  const std::vector<std::size_t> order = {5, 0, 7, 2, 6, 1, 4, 3};
  store.add_failed(test::study_failed_traffic(), test::study_failed_traffic().unit_order);
  for (std::size_t k = 0; k < order.size(); ++k) {
    store.add_unit(units[order[k]]);
    if (k == 3) store.add_failed(test::study_failed_vehicle(), test::study_failed_vehicle().unit_order);
  }
}

Units all_study_units() {
  Units out;
  for (const UnitRecord& u : test::study_units()) out.emplace(u.run, u.vehicle.vehicle);
  out.emplace(2, test::kOddVehicle);
  out.emplace(3, "");
  return out;
}

TEST(ResultsStoreWork, ReadsUnitsAddedInAnyOrderInStudyOrder) {
  const test::TempDir dir("work-order");
  const std::string path = dir.file("work.sqlite");
  {
    ResultsStore store = ResultsStore::open(path, test::study_header(), test::study_keys(), "sumonav 0.2.0");
    EXPECT_TRUE(store.done_units().empty());
    add_scrambled(store);
    EXPECT_EQ(store.done_units(), all_study_units());
    EXPECT_EQ(store.study(), test::study_keys());
    EXPECT_EQ(store.path(), path);
    const RunResults back = store.read();
    test::expect_same_results(back, test::study_results());

    // Finishing the study gives the very bytes of writing its results directly.
    write_results_sqlite(dir.file("finished.sqlite"), back, "sumonav 0.2.0", store.study());
    write_results_sqlite(dir.file("direct.sqlite"), test::study_results(), "sumonav 0.2.0", test::study_keys());
    EXPECT_EQ(test::file_bytes(dir.file("finished.sqlite")), test::file_bytes(dir.file("direct.sqlite")));
    store.close();
  }
  EXPECT_EQ(entries(dir.path()), 3u);  // no journal left beside the store
  // The store keeps what a finished file cannot: every unit's own seed, every sky.
  EXPECT_EQ(test::sql_text(path, "SELECT traffic_seed FROM units WHERE run = 1 AND vehicle = 'veh1'"),
            std::to_string(static_cast<std::int64_t>(test::kSeedA)));
  EXPECT_EQ(test::sql_text(path, "SELECT traffic_seed FROM units WHERE run = 2 AND vehicle = 'veh1'"), "7");
  EXPECT_EQ(test::sql_text(path, "SELECT COUNT(*) FROM sky"), "4");
  EXPECT_EQ(test::sql_text(path, "SELECT traffic_seeds FROM runs"), "18364758544493064720,7");
  EXPECT_EQ(test::sql_text(path, "SELECT created_by FROM runs"), "sumonav 0.2.0");
  EXPECT_EQ(test::sql_text(path, "PRAGMA journal_mode"), "delete");
  EXPECT_EQ(test::sql_text(path, "PRAGMA integrity_check"), "ok");
  // read_results_sqlite reads a store as well.
  test::expect_same_results(read_results_sqlite(path).results, test::study_results());
}

TEST(ResultsStoreWork, AThirdMethodReadsBackInTheStudysMethodOrder) {
  const test::TempDir dir("work-third");
  const std::string path = dir.file("work.sqlite");
  {
    ResultsStore store = ResultsStore::open(path, test::study_header(true), test::study_keys());
    for (const UnitRecord& u : test::study_units(true)) store.add_unit(u);
    store.add_failed(test::study_failed_vehicle(), test::study_failed_vehicle().unit_order);
    store.add_failed(test::study_failed_traffic(), test::study_failed_traffic().unit_order);
  }
  ResultsStore reopened = ResultsStore::open(path, test::study_header(true), test::study_keys());
  test::expect_same_results(reopened.read(), test::study_results(true));
  // A unit whose outages carry a method the study does not run is refused whole.
  UnitRecord stranger = test::study_units(true)[0];
  stranger.run = 3;
  stranger.vehicle.run = 3;
  for (OutageResult& o : stranger.outages) o.run = 3;
  stranger.outages[0].methods[1].method = "kf-other";
  EXPECT_NE(error_of([&] { reopened.add_unit(stranger); }).find("method 'kf-other'"), std::string::npos);
  EXPECT_EQ(reopened.done_units().count({3, "veh1"}), 0u);
}

TEST(ResultsStoreWork, ListsTheUnitsSeedsWhenOpenedWithout) {
  const test::TempDir dir("work-seeds");
  RunResults header = test::study_header();
  header.traffic_seeds.clear();
  ResultsStore store = ResultsStore::open(dir.file("work.sqlite"), header, test::study_keys());
  add_scrambled(store);  // seed B's units come first
  EXPECT_EQ(store.read().traffic_seeds, (std::vector<std::uint64_t>{test::kSeedA, test::kSeedB}));
  store.close();  // the file is locked while open
  EXPECT_EQ(test::sql_text(dir.file("work.sqlite"), "SELECT traffic_seeds IS NULL FROM runs"), "1");
}

TEST(ResultsStoreWork, ResumesTheSameStudy) {
  const test::TempDir dir("work-resume");
  const std::string path = dir.file("work.sqlite");
  const std::vector<UnitRecord> units = test::study_units();
  {
    ResultsStore store = ResultsStore::open(path, test::study_header(), test::study_keys());
    for (std::size_t i = 0; i < 4; ++i) store.add_unit(units[i]);
    store.add_failed(test::study_failed_traffic(), test::study_failed_traffic().unit_order);
  }  // closed by the destructor
  RunResults other_header = test::study_header();
  other_header.scenario = "ignored: the stored header stays";
  ResultsStore store = ResultsStore::open(path, other_header, test::study_keys());
  EXPECT_EQ(store.done_units(), (Units{{0, "veh1"}, {0, test::kOddVehicle}, {0, "v,3"}, {1, "veh1"}, {3, ""}}));
  for (std::size_t i = 4; i < units.size(); ++i) store.add_unit(units[i]);
  store.add_failed(test::study_failed_vehicle(), test::study_failed_vehicle().unit_order);
  test::expect_same_results(store.read(), test::study_results());
}

TEST(ResultsStoreWork, RefusesAnotherStudysFile) {
  const test::TempDir dir("work-other");
  const std::string path = dir.file("work.sqlite");
  {
    ResultsStore store = ResultsStore::open(path, test::study_header(), test::study_keys(1, 3));
    store.add_unit(test::study_units()[0]);
  }
  const std::string other =
      error_of([&] { ResultsStore::open(path, test::study_header(), test::study_keys(1, 3, "ffff0000aaaa5555bbbb")); });
  EXPECT_EQ(other, path +
                       ": belongs to a different study (fingerprint a1b2c3d4e5f6... in the file, ffff0000aaaa... "
                       "given): resume it with the scenario and options that made it, or choose another output");
  EXPECT_THROW(ResultsStore::open(path, test::study_header(), test::study_keys(1, 3, "x")), ConfigError);
  EXPECT_EQ(error_of([&] { ResultsStore::open(path, test::study_header(), test::study_keys(2, 3)); }),
            path + ": holds another shard of the study (shard_index 1 in the file, 2 given)");

  const std::string v1 = dir.file("v1.sqlite");
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(v1.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE runs (scenario TEXT); PRAGMA user_version = 1", nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
  }
  EXPECT_EQ(error_of([&] { ResultsStore::open(v1, test::study_header(), test::study_keys()); }),
            v1 + ": is not a work store of this sumonav (schema 4; the file has schema 1): choose another output or "
                 "delete it");
  EXPECT_THROW(ResultsStore::open(v1, test::study_header(), test::study_keys()), ConfigError);
  // Unchanged by the refusals.
  EXPECT_EQ(test::sql_text(v1, "PRAGMA user_version"), "1");
  EXPECT_EQ(test::sql_text(path, "SELECT COUNT(*) FROM units"), "1");
}

TEST(ResultsStoreWork, RefusesDuplicateAndInconsistentUnits) {
  const test::TempDir dir("work-dup");
  const std::string path = dir.file("work.sqlite");
  ResultsStore store = ResultsStore::open(path, test::study_header(), test::study_keys());
  const UnitRecord unit = test::study_units()[1];  // run 0, the odd vehicle
  store.add_unit(unit);
  EXPECT_EQ(error_of([&] { store.add_unit(unit); }),
            path + ": unit (run 0, vehicle 'a<b&\"c\"') is already stored (done)");
  EXPECT_THROW(store.add_unit(unit), DataError);
  FailedUnit f;
  f.vehicle = unit.vehicle.vehicle;
  EXPECT_THROW(store.add_failed(f, 99), DataError);

  UnitRecord wrong_run = test::study_units()[0];
  wrong_run.outages[2].run = 5;
  EXPECT_EQ(error_of([&] { store.add_unit(wrong_run); }),
            path + " unit (run 0, vehicle 'veh1'): outage 1 belongs to unit (run 5, vehicle 'veh1')");
  UnitRecord wrong_order = test::study_units()[0];
  wrong_order.vehicle.unit_order = 12;
  EXPECT_EQ(error_of([&] { store.add_unit(wrong_order); }),
            path + " unit (run 0, vehicle 'veh1'): unit_order 0, but its vehicle result says 12");
  UnitRecord wrong_scheme = test::study_units()[0];
  wrong_scheme.outages[0].scheme = "nope";
  EXPECT_THROW(store.add_unit(wrong_scheme), DataError);
  UnitRecord wrong_track = test::study_units()[0];
  wrong_track.tracks[1].vehicle = "someone";
  EXPECT_THROW(store.add_unit(wrong_track), DataError);
  // A UNIQUE violation half-way through the unit rolls the whole unit back.
  UnitRecord twice = test::study_units()[0];
  twice.outages.push_back(twice.outages[0]);
  const std::string unique = error_of([&] { store.add_unit(twice); });
  EXPECT_NE(unique.find("UNIQUE constraint failed"), std::string::npos) << unique;
  EXPECT_NE(unique.find("'" + path + "'"), std::string::npos) << unique;

  EXPECT_EQ(store.done_units(), (Units{{0, test::kOddVehicle}}));
  const RunResults back = store.read();
  EXPECT_EQ(back.vehicles.size(), 1u);
  EXPECT_EQ(back.outages.size(), 5u);
  EXPECT_EQ(back.tracks.size(), 3u);
}

TEST(ResultsStoreWork, LocksTheFileWhileOpen) {
  const test::TempDir dir("work-lock");
  const std::string path = dir.file("work.sqlite");
  {
    ResultsStore store = ResultsStore::open(path, test::study_header(), test::study_keys());
    const std::string busy = error_of([&] { ResultsStore::open(path, test::study_header(), test::study_keys()); });
    EXPECT_NE(busy.find("results database '" + path + "': in use by another process"), std::string::npos) << busy;
    store.add_unit(test::study_units()[0]);
  }
  ResultsStore again = ResultsStore::open(path, test::study_header(), test::study_keys());
  EXPECT_EQ(again.done_units(), (Units{{0, "veh1"}}));
}

TEST(ResultsStoreWork, NamesTheFileWhenItCannotBeCreated) {
  const test::TempDir dir("work-missing");
  const std::string missing = dir.file("no/such/work.sqlite");
  EXPECT_EQ(error_of([&] { ResultsStore::open(missing, test::study_header(), test::study_keys()); }),
            "results store '" + missing + "': cannot create it: '" + dir.file("no/such") + "' does not exist");
  const std::string file = dir.file("plain");
  { std::ofstream(file) << "x"; }
  const std::string under_file = file + "/work.sqlite";
  EXPECT_EQ(error_of([&] { ResultsStore::open(under_file, test::study_header(), test::study_keys()); }),
            "results store '" + under_file + "': cannot create it: '" + file + "' is not a folder");
  const std::string folder = dir.file("folder");
  std::filesystem::create_directory(folder);
  EXPECT_EQ(error_of([&] { ResultsStore::open(folder, test::study_header(), test::study_keys()); }),
            "results store '" + folder + "': is a folder");
}

// ---------------------------------------------------------------------------------------------
// Damage between sessions (issue 20): the blobs carry checksums in the work store only.

/// Runs `sql` on the file at `path` from outside the store, as the sqlite3 shell would; returns
/// SQLite's error, "" when it succeeds.
std::string sql_exec(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  std::string error;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) {
    error = sqlite3_errmsg(db);
  } else {
    char* message = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) error = message;
    sqlite3_free(message);
  }
  sqlite3_close(db);
  return error;
}

/// Flips bit `bit` of byte `byte` of `column` in row `rowid` of `table` with an UPDATE, keeping
/// the value's type (BLOB or TEXT); returns SQLite's error, "" when it succeeds.
std::string flip_bit(const std::string& path, const std::string& table, const std::string& column, long long rowid,
                     std::size_t byte, int bit) {
  sqlite3* db = nullptr;
  std::string error;
  sqlite3_stmt* get = nullptr;
  sqlite3_stmt* put = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK ||
      sqlite3_prepare_v2(db, ("SELECT " + column + " FROM " + table + " WHERE rowid = ?").c_str(), -1, &get, nullptr) !=
          SQLITE_OK ||
      sqlite3_prepare_v2(db, ("UPDATE " + table + " SET " + column + " = ? WHERE rowid = ?").c_str(), -1, &put,
                         nullptr) != SQLITE_OK) {
    error = sqlite3_errmsg(db);
  } else {
    sqlite3_bind_int64(get, 1, rowid);
    if (sqlite3_step(get) != SQLITE_ROW) {
      error = "no row " + std::to_string(rowid);
    } else {
      const bool text = sqlite3_column_type(get, 0) == SQLITE_TEXT;
      const auto* p = static_cast<const char*>(sqlite3_column_blob(get, 0));
      std::string value(p, static_cast<std::size_t>(sqlite3_column_bytes(get, 0)));
      value.at(byte) = static_cast<char>(value.at(byte) ^ (1 << bit));
      const int n = static_cast<int>(value.size());
      if (text) {
        sqlite3_bind_text(put, 1, value.data(), n, SQLITE_TRANSIENT);
      } else {
        sqlite3_bind_blob(put, 1, value.data(), n, SQLITE_TRANSIENT);
      }
      sqlite3_bind_int64(put, 2, rowid);
      if (sqlite3_step(put) != SQLITE_DONE) error = sqlite3_errmsg(db);
    }
  }
  sqlite3_finalize(get);
  sqlite3_finalize(put);
  sqlite3_close(db);
  return error;
}

constexpr const char* kDamaged =
    ": the work store is damaged; delete it and run the study again, which runs its units anew";

/// A work store holding the study's units, closed.
void make_store(const std::string& path) {
  ResultsStore store = ResultsStore::open(path, test::study_header(), test::study_keys());
  add_scrambled(store);
}

TEST(ResultsStoreWork, ChecksumsLiveInTheWorkStoreOnly) {
  const test::TempDir dir("work-checksums");
  const std::string path = dir.file("work.sqlite");
  make_store(path);
  const std::string finished = dir.file("results.sqlite");
  write_results_sqlite(finished, read_results_sqlite(path).results, "sumonav", test::study_keys());
  for (const std::string table : {"error_series", "tracks", "sky"}) {
    const std::string sql =
        "SELECT group_concat(name) FROM pragma_table_info('" + table + "') WHERE name LIKE '%crc32c'";
    EXPECT_EQ(test::sql_text(path, sql), table == "error_series" ? "error_1hz_m_crc32c" : "points_crc32c");
    EXPECT_EQ(test::sql_text(finished, sql), "<null>") << table;
    EXPECT_EQ(test::sql_text(path, "SELECT COUNT(*) FROM " + table + " WHERE " +
                                       (table == "error_series" ? "error_1hz_m_crc32c" : "points_crc32c") + " IS NULL"),
              "0");
  }
  // The CRC-32C of the key and the payload, each integer in 8 bytes little-endian and each
  // text or blob after its length in 8 bytes: an empty series (its length 0 only) of outage
  // row r, method m.
  const std::string row = test::sql_text(path, "SELECT outage_row FROM error_series WHERE length(error_1hz_m) = 0");
  ASSERT_NE(row, "<no row>");
  const std::string method =
      test::sql_text(path, "SELECT method FROM error_series WHERE length(error_1hz_m) = 0 AND outage_row = " + row);
  std::string key;
  const auto put_integer = [&key](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) key.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  put_integer(std::stoull(row));
  put_integer(method.size());
  key += method;
  put_integer(0);
  EXPECT_EQ(test::sql_text(path, "SELECT error_1hz_m_crc32c FROM error_series WHERE outage_row = " + row +
                                     " AND method = '" + method + "'"),
            std::to_string(crc32c(key)));
  // A finished file is read without checks (it has none) as before.
  test::expect_same_results(read_results_sqlite(finished).results, test::study_results());
}

// One bit flipped by an UPDATE in an error series, a track's points or a sky's points of a
// committed unit: the resume (open) and every reader refuse the file, naming the table, the
// row and its unit, and leave it untouched.
TEST(ResultsStoreWork, ADamagedBlobIsRefusedOnResumeNamingTheTableRowAndUnit) {
  const test::TempDir dir("work-damaged");
  const std::string good = dir.file("good.sqlite");
  make_store(good);
  struct Damage {
    std::string table;
    std::string column;
    std::string pick;      // the rowid of the row to damage
    std::string describe;  // its naming in the error, after "'<file>' <table> row "
  };
  const std::vector<Damage> damages = {
      {"error_series", "error_1hz_m",
       "SELECT rowid FROM error_series WHERE length(error_1hz_m) > 8 ORDER BY outage_row DESC, method LIMIT 1",
       "SELECT e.outage_row || ' (method ''' || e.method || ''', run ' || o.run || ', vehicle ''' || o.vehicle || "
       "''')' FROM error_series e JOIN outages o ON o.id = e.outage_row WHERE e.rowid = "},
      {"tracks", "points", "SELECT id FROM tracks WHERE length(points) > 28 ORDER BY id DESC LIMIT 1",
       "SELECT id || ' (run ' || run || ', vehicle ''' || vehicle || ''')' FROM tracks WHERE id = "},
      {"sky", "points", "SELECT rowid FROM sky ORDER BY rowid DESC LIMIT 1",
       "SELECT rowid || ' (run ' || run || ', vehicle ''' || vehicle || ''', PRN ' || prn || ')' FROM sky WHERE "
       "rowid = "},
  };
  for (const Damage& d : damages) {
    const std::string path = dir.file(d.table + ".sqlite");
    std::filesystem::copy_file(good, path);
    const std::string row = test::sql_text(path, d.pick);
    ASSERT_EQ(flip_bit(path, d.table, d.column, std::stoll(row), 9, 2), "") << d.table;
    const std::string expected = "'" + path + "' " + d.table + " row " + test::sql_text(path, d.describe + row) +
                                 ": checksum mismatch" + kDamaged;
    const std::string before = test::file_bytes(path);
    EXPECT_EQ(error_of([&] { ResultsStore::open(path, test::study_header(), test::study_keys()); }), expected);
    EXPECT_THROW(ResultsStore::open(path, test::study_header(), test::study_keys()), DataError);
    EXPECT_EQ(test::file_bytes(path), before) << d.table;  // refused, not touched
    EXPECT_EQ(error_of([&] { read_results_sqlite(path); }), expected);
    EXPECT_EQ(error_of([&] { merge_results_stores(dir.file("merged.sqlite"), {path}, "sumonav"); }), expected);
    // Flipped back, the store resumes.
    ASSERT_EQ(flip_bit(path, d.table, d.column, std::stoll(row), 9, 2), "");
    EXPECT_EQ(ResultsStore::open(path, test::study_header(), test::study_keys()).done_units(), all_study_units());
  }
}

// The checksum covers the row's key too: a key edited is damage as well; so is a payload
// emptied, or a checksum gone.
TEST(ResultsStoreWork, AnEditedKeyOrAMissingChecksumIsRefused) {
  const test::TempDir dir("work-keys");
  const std::string good = dir.file("good.sqlite");
  make_store(good);
  const std::string path = dir.file("work.sqlite");
  const auto fresh_copy = [&] {
    std::filesystem::remove(path);
    std::filesystem::copy_file(good, path);
  };
  fresh_copy();
  ASSERT_EQ(sql_exec(path, "UPDATE tracks SET visible_sats = visible_sats + 1 WHERE id = 1"), "");
  const std::string unit =
      test::sql_text(path, "SELECT 'run ' || run || ', vehicle ''' || vehicle || '''' FROM tracks WHERE id = 1");
  EXPECT_EQ(error_of([&] { ResultsStore::open(path, test::study_header(), test::study_keys()); }),
            "'" + path + "' tracks row 1 (" + unit + "): checksum mismatch" + kDamaged);

  fresh_copy();
  ASSERT_EQ(sql_exec(path, "UPDATE error_series SET error_1hz_m = X'' WHERE length(error_1hz_m) > 0"), "");
  EXPECT_NE(error_of([&] {
              ResultsStore::open(path, test::study_header(), test::study_keys());
            }).find("): checksum mismatch" + std::string(kDamaged)),
            std::string::npos);

  fresh_copy();
  ASSERT_EQ(sql_exec(path, "UPDATE sky SET points_crc32c = NULL WHERE rowid = 1"), "");
  const std::string sky_unit = test::sql_text(
      path, "SELECT 'run ' || run || ', vehicle ''' || vehicle || ''', PRN ' || prn FROM sky WHERE rowid = 1");
  EXPECT_EQ(error_of([&] { read_results_sqlite(path); }),
            "'" + path + "' sky row 1 (" + sky_unit + "): no checksum" + kDamaged);
}

// A work store made before the checksums (a finished file stands for one: the same schema
// without them) is not resumed.
TEST(ResultsStoreWork, AStoreWithoutChecksumsIsNotResumed) {
  const test::TempDir dir("work-old");
  const std::string path = dir.file("work.sqlite");
  write_results_sqlite(path, test::study_results(), "sumonav", test::study_keys());
  EXPECT_EQ(
      error_of([&] { ResultsStore::open(path, test::study_header(), test::study_keys()); }),
      path + ": is a work store without checksums (made by an older sumonav): choose another output or delete it");
  EXPECT_THROW(ResultsStore::open(path, test::study_header(), test::study_keys()), ConfigError);
  ASSERT_EQ(sql_exec(path, "ALTER TABLE tracks ADD COLUMN points_crc32c INTEGER"), "");
  EXPECT_EQ(error_of([&] { read_results_sqlite(path); }),
            path + ": has 1 of the work store's 3 checksum columns" + kDamaged);
}

// ---------------------------------------------------------------------------------------------
// Crashes and full disks, in child processes.

/// Unit k of an endless study: run k, a vehicle with two lc2d outages whose 1000 s error
/// series make each unit span several pages; from unit 5 on, 17 MB of tracks (not read back:
/// they are not run 0's) make its transaction last long enough to be killed in.
UnitRecord big_unit(int k, bool heavy = false) {
  UnitRecord u;
  u.run = k;
  u.unit_order = k;
  u.traffic_seed = 1000 + static_cast<std::uint64_t>(k);
  u.vehicle.run = k;
  u.vehicle.vehicle = "veh";
  u.vehicle.distance_m = 100.0 + k;
  u.vehicle.gnss_epochs = k;
  for (int id = 1; id <= 2; ++id) {
    OutageResult o = test::outage("lc2d", "veh", id, 100.0 * id, 1000, 0, "explicit", 10.0 + k, 5.0 + k);
    o.run = k;
    u.outages.push_back(std::move(o));
  }
  if (heavy && k >= 5) {
    // Built once: generating them would take longer than storing them.
    static const std::vector<Track> tracks = [] {
      std::vector<Track> out;
      for (int t = 0; t < 40; ++t) out.push_back(test::track("veh", "lc2d", "kf", 0, 15000, {}, 1e-4 * t));
      return out;
    }();
    u.tracks = tracks;
  }
  return u;
}

/// The RunResults of a store holding big_unit(0 .. n-1).
RunResults big_results(int n) {
  RunResults r = test::study_header();
  r.traffic_seeds.clear();
  for (int k = 0; k < n; ++k) {
    UnitRecord u = big_unit(k);
    u.vehicle.unit_order = k;
    r.vehicles.push_back(u.vehicle);
    r.outages.insert(r.outages.end(), u.outages.begin(), u.outages.end());
    r.traffic_seeds.push_back(u.traffic_seed);
  }
  return r;
}

RunResults big_header() {
  RunResults h = test::study_header();
  h.traffic_seeds.clear();
  return h;
}

/// Reads everything from `fd` until the writer closes it.
std::string read_all(int fd) {
  std::string out;
  char buf[512];
  ssize_t n = 0;
  while ((n = ::read(fd, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  return out;
}

void write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

TEST(ResultsStoreWork, KeepsEveryCommittedUnitThroughKill9) {
  const test::TempDir dir("work-kill");
  const std::string path = dir.file("work.sqlite");
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(fds[0]);
    try {
      big_unit(5, true);  // builds the heavy tracks before the first commit
      ResultsStore store = ResultsStore::open(path, big_header(), test::study_keys());
      for (int k = 0;; ++k) {
        store.add_unit(big_unit(k, true));
        const char committed = 'c';
        if (::write(fds[1], &committed, 1) != 1) ::_exit(4);
      }
    } catch (...) {
      ::_exit(3);
    }
  }
  ::close(fds[1]);
  // The child adds units until killed, after 5 commits.
  int commits = 0;
  char c = 0;
  while (commits < 5 && ::read(fds[0], &c, 1) == 1) ++commits;
  ASSERT_EQ(commits, 5) << "the child stopped early";
  // Then killed as soon as the file grows again: inside the transaction of a heavy unit,
  // while SQLite writes its pages.
  std::error_code ec;
  const auto committed_size = std::filesystem::file_size(path, ec);
  for (int wait = 0; wait < 20000 && std::filesystem::file_size(path, ec) <= committed_size; ++wait) ::usleep(500);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  commits += static_cast<int>(read_all(fds[0]).size());  // commits signalled before the kill
  ::close(fds[0]);
  // Whether the kill interrupted a transaction (a journal with a live header), for the record:
  // both cases must recover.
  const std::string journal = test::file_bytes(path + "-journal");
  RecordProperty("interrupted_transaction", journal.size() >= 4 && journal.compare(0, 4, std::string(4, '\0')) != 0);

  int stored = 0;
  {
    ResultsStore store = ResultsStore::open(path, big_header(), test::study_keys());
    const Units done = store.done_units();
    stored = static_cast<int>(done.size());
    // Every signalled commit is there; at most the one committed between its write and the
    // signal beyond.
    EXPECT_GE(stored, commits);
    EXPECT_LE(stored, commits + 1);
    for (int k = 0; k < stored; ++k) EXPECT_EQ(done.count({k, "veh"}), 1u) << k;
    test::expect_same_results(store.read(), big_results(stored));
    // The store goes on.
    store.add_unit(big_unit(stored));
    EXPECT_EQ(store.read().vehicles.size(), static_cast<std::size_t>(stored + 1));
  }
  EXPECT_EQ(test::sql_text(path, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(test::sql_text(path, "SELECT COUNT(*) FROM outages"), std::to_string(2 * (stored + 1)));
  // The interrupted heavy unit left none of its 40 tracks behind.
  EXPECT_EQ(test::sql_text(path, "SELECT COUNT(*) FROM tracks"), std::to_string(40 * std::max(0, stored - 5)));
}

/// Runs `body` in a child process limited to files of `limit_bytes` (SIGXFSZ ignored, so
/// that writes past it fail with EFBIG, as on a full disk) and returns what it wrote to the pipe.
template <class Body>
std::string in_child_with_file_limit(rlim_t limit_bytes, Body&& body) {
  int fds[2];
  if (::pipe(fds) != 0) return "<pipe failed>";
  const pid_t pid = ::fork();
  if (pid < 0) return "<fork failed>";
  if (pid == 0) {
    ::close(fds[0]);
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{limit_bytes, limit_bytes};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(5);
    write_all(fds[1], body());
    ::_exit(0);
  }
  ::close(fds[1]);
  const std::string out = read_all(fds[0]);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return "<child failed: status " + std::to_string(status) + ">";
  return out;
}

TEST(ResultsStoreWork, SaysDiskFullAndKeepsTheCommittedUnits) {
  const test::TempDir dir("work-full");
  const std::string path = dir.file("work.sqlite");
  // Not a multiple of the page size, so that one write ends part-way (SQLITE_FULL) or the
  // next starts at the limit (EFBIG): both must read "disk full".
  const std::string out = in_child_with_file_limit(200001, [&]() -> std::string {
    int added = 0;
    try {
      ResultsStore store = ResultsStore::open(path, big_header(), test::study_keys());
      for (; added < 100; ++added) store.add_unit(big_unit(added));
    } catch (const Error& e) {
      return std::to_string(added) + "\n" + e.what();
    }
    return "no error after " + std::to_string(added) + " units";
  });
  const std::size_t nl = out.find('\n');
  ASSERT_NE(nl, std::string::npos) << out;
  const int added = std::stoi(out.substr(0, nl));
  const std::string message = out.substr(nl + 1);
  EXPECT_GE(added, 2) << message;
  EXPECT_NE(message.find("results database '" + path + "': disk full"), std::string::npos) << message;

  ResultsStore store = ResultsStore::open(path, big_header(), test::study_keys());
  EXPECT_EQ(store.done_units().size(), static_cast<std::size_t>(added));
  test::expect_same_results(store.read(), big_results(added));
  store.close();
  EXPECT_EQ(test::sql_text(path, "PRAGMA integrity_check"), "ok");
}

TEST(ResultsStoreWork, WriteSaysDiskFullAndLeavesTheTargetAlone) {
  const test::TempDir dir("write-full");
  const std::string path = dir.file("results.sqlite");
  { std::ofstream(path) << "previous"; }
  const std::string message = in_child_with_file_limit(20001, [&]() -> std::string {
    return error_of([&] { write_results_sqlite(path, test::study_results(), "sumonav", test::study_keys()); });
  });
  EXPECT_NE(message.find("results database '" + path + "': disk full"), std::string::npos) << message;
  EXPECT_EQ(test::file_bytes(path), "previous");
  EXPECT_EQ(entries(dir.path()), 1u);  // no temporary file left
}

}  // namespace
}  // namespace sumonav::results
