// results.sqlite read back through the SQLite C API.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "sumonav/core/errors.hpp"
#include "sumonav/results/results_store.hpp"
#include "synthetic_results.hpp"
#include "temp_dir.hpp"

namespace sumonav::results {
namespace {

class Db {
 public:
  explicit Db(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << "cannot open " << path;
    }
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  /// The first column of the first row of `sql`; NaN for NULL or no row.
  double number(const std::string& sql) const {
    sqlite3_stmt* st = prepare(sql);
    double v = std::nan("");
    if (sqlite3_step(st) == SQLITE_ROW && sqlite3_column_type(st, 0) != SQLITE_NULL) v = sqlite3_column_double(st, 0);
    sqlite3_finalize(st);
    return v;
  }
  long long integer(const std::string& sql) const {
    sqlite3_stmt* st = prepare(sql);
    long long v = -999;
    if (sqlite3_step(st) == SQLITE_ROW) v = sqlite3_column_int64(st, 0);
    sqlite3_finalize(st);
    return v;
  }
  std::string text(const std::string& sql) const {
    sqlite3_stmt* st = prepare(sql);
    std::string v = "<no row>";
    if (sqlite3_step(st) == SQLITE_ROW) {
      const unsigned char* t = sqlite3_column_text(st, 0);
      v = t != nullptr ? reinterpret_cast<const char*>(t) : "<null>";
    }
    sqlite3_finalize(st);
    return v;
  }

 private:
  sqlite3_stmt* prepare(const std::string& sql) const {
    sqlite3_stmt* st = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr), SQLITE_OK) << sql << ": " << sqlite3_errmsg(db_);
    return st;
  }
  sqlite3* db_ = nullptr;
};

std::size_t entries(const std::filesystem::path& dir) {
  return static_cast<std::size_t>(
      std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()));
}

TEST(ResultsStore, WritesEveryTable) {
  const test::TempDir dir("store");
  const std::string path = dir.file("results.sqlite");
  write_results_sqlite(path, test::synthetic_results(), "sumonav 0.1.0");
  EXPECT_EQ(entries(dir.path()), 1u);  // no temporary or journal file left

  const Db db(path);
  EXPECT_EQ(db.integer("PRAGMA user_version"), kResultsSchemaVersion);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM runs"), 1);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM vehicles"), 2);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM outages"), 10);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM metrics"), 20);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM outage_metrics"), 20);

  EXPECT_EQ(db.text("SELECT scenario FROM runs"), "synthetic <test> & co");
  EXPECT_EQ(db.text("SELECT scenario_file FROM runs"), "scenarios/synthetic.yaml");
  EXPECT_EQ(db.integer("SELECT seed FROM runs"), 42);
  EXPECT_EQ(db.text("SELECT start_utc FROM runs"), "2021-06-16T14:00:00Z");
  EXPECT_EQ(db.integer("SELECT gps_week FROM runs"), 2162);
  EXPECT_EQ(db.number("SELECT duration_s FROM runs"), 600.0);
  EXPECT_EQ(db.text("SELECT imu_preset FROM runs"), "adi-mems");
  EXPECT_EQ(db.text("SELECT schemes FROM runs"), "lc2d,tc3d");
  EXPECT_EQ(db.text("SELECT methods FROM runs"), "kf,kf_pci");
  EXPECT_EQ(db.text("SELECT created_by FROM runs"), "sumonav 0.1.0");

  EXPECT_EQ(db.number("SELECT nav_start_s FROM vehicles WHERE vehicle = 'veh1'"), 5.0);
  EXPECT_TRUE(std::isnan(db.number("SELECT nav_start_s FROM vehicles WHERE vehicle = 'a<b&\"c\"'")));
  EXPECT_EQ(db.integer("SELECT fixes FROM vehicles WHERE vehicle = 'a<b&\"c\"'"), 590);
  EXPECT_EQ(db.number("SELECT distance_m FROM vehicles WHERE vehicle = 'veh1'"), 5432.1);

  EXPECT_EQ(db.number("SELECT mean_speed_mps FROM outages WHERE scheme = 'lc2d' AND vehicle = 'veh1' AND outage = 2"),
            12.0);
  EXPECT_EQ(db.text("SELECT placed_by FROM outages WHERE scheme = 'lc2d' AND vehicle = 'veh1' AND outage = 2"),
            "high_speed");
  EXPECT_EQ(db.number("SELECT rms_2d_m FROM outage_metrics WHERE scheme = 'lc2d' AND vehicle = 'veh1' AND outage = 1 "
                      "AND method = 'kf'"),
            20.0);
  EXPECT_EQ(db.number("SELECT end_2d_m FROM outage_metrics WHERE scheme = 'tc3d' AND outage = 1 AND visible_sats = 2 "
                      "AND method = 'kf_pci'"),
            11.25);
  EXPECT_EQ(db.integer("SELECT samples FROM outage_metrics WHERE scheme = 'tc3d' AND outage = 2 AND visible_sats = 3 "
                       "AND method = 'kf'"),
            60);
  // NaN statistics are NULL with 0 samples.
  const std::string odd = "scheme = 'lc2d' AND vehicle = 'a<b&\"c\"' AND outage = 1";
  EXPECT_TRUE(std::isnan(db.number("SELECT rms_2d_m FROM outage_metrics WHERE " + odd + " AND method = 'kf'")));
  EXPECT_EQ(db.integer("SELECT samples FROM outage_metrics WHERE " + odd + " AND method = 'kf'"), 0);
  EXPECT_TRUE(std::isnan(db.number("SELECT mean_speed_mps FROM outages WHERE " + odd)));
  // metrics rows point at their outage rows.
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM metrics m LEFT JOIN outages o ON o.id = m.outage_row WHERE o.id IS NULL"),
            0);
  // The run index defaults to 0 everywhere, ready for Monte Carlo studies.
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM vehicles WHERE run <> 0"), 0);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM outages WHERE run <> 0"), 0);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM metrics WHERE run <> 0"), 0);
  EXPECT_NEAR(db.number("SELECT AVG(rms_2d_m) FROM outage_metrics WHERE scheme = 'tc3d' AND visible_sats = 3 AND "
                        "method = 'kf_pci'"),
              4.5, 1e-12);
}

TEST(ResultsStore, KeepsEverySeedBit) {
  const test::TempDir dir("store-seed");
  RunResults r = test::synthetic_results();
  r.seed = 0xFFFFFFFFFFFFFFF0ULL;
  write_results_sqlite(dir.file("r.sqlite"), r, "sumonav");
  const Db db(dir.file("r.sqlite"));
  EXPECT_EQ(static_cast<std::uint64_t>(db.integer("SELECT seed FROM runs")), r.seed);
}

TEST(ResultsStore, SecondWriteReplacesTheFile) {
  const test::TempDir dir("store-twice");
  const std::string path = dir.file("results.sqlite");
  write_results_sqlite(path, test::synthetic_results(), "sumonav 0.1.0");
  RunResults second = test::synthetic_results();
  second.scenario = "second";
  second.outages.resize(4);
  write_results_sqlite(path, second, "sumonav 0.1.0");
  const Db db(path);
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM runs"), 1);
  EXPECT_EQ(db.text("SELECT scenario FROM runs"), "second");
  EXPECT_EQ(db.integer("SELECT COUNT(*) FROM outages"), 4);
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(ResultsStore, FailuresLeaveTheTargetAlone) {
  const test::TempDir dir("store-fail");
  const std::string missing = dir.file("no/such/dir/results.sqlite");
  try {
    write_results_sqlite(missing, test::synthetic_results(), "sumonav");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }

  const std::string folder = dir.file("a-folder");
  std::filesystem::create_directory(folder);
  try {
    write_results_sqlite(folder, test::synthetic_results(), "sumonav");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(folder), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_directory(folder));

  // Inconsistent results: the existing file keeps its content, nothing else appears.
  const std::string path = dir.file("results.sqlite");
  { std::ofstream(path) << "previous"; }
  RunResults bad = test::synthetic_results();
  bad.outages[0].scheme = "nope";
  EXPECT_THROW(write_results_sqlite(path, bad, "sumonav"), DataError);
  // A duplicate outage breaks a UNIQUE constraint inside the transaction.
  RunResults dup = test::synthetic_results();
  dup.outages.push_back(dup.outages[0]);
  try {
    write_results_sqlite(path, dup, "sumonav");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("UNIQUE"), std::string::npos) << e.what();
  }
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "previous");
  EXPECT_EQ(entries(dir.path()), 2u);  // the folder and the untouched file
}

}  // namespace
}  // namespace sumonav::results
