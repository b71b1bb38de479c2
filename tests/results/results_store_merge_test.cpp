// merge_results_stores: the shards of a study, with their units interleaved within runs,
// merge into the bytes of a single-process run; inputs that are not the shards of one study
// are refused with the odd file or the missing and duplicate shards named.

#include <gtest/gtest.h>

#include "sumonav/core/file_io.hpp"

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "results_store_study.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/results/results_store.hpp"
#include "temp_dir.hpp"

namespace sumonav::results {
namespace {

using Unit = std::variant<UnitRecord, FailedUnit>;

/// Every unit of the study, done and failed, in unit order.
std::vector<Unit> every_unit(bool third = false) {
  std::vector<Unit> out;
  for (const UnitRecord& u : test::study_units(third)) out.emplace_back(u);
  out.emplace(out.begin() + 7, test::study_failed_vehicle());  // run 2, position 3
  out.emplace_back(test::study_failed_traffic());
  return out;
}

/// A shard as `sumonav run --shard` leaves it: its work store (units added last first) and
/// its finished results.sqlite. Returns the finished file.
std::string make_shard(const test::TempDir& dir, const std::string& name, const std::vector<Unit>& units,
                       const StudyKeys& study, bool third = false) {
  std::filesystem::create_directory(dir.file(name));
  ResultsStore store = ResultsStore::open(dir.file(name + "/work.sqlite"), test::study_header(third), study);
  for (auto it = units.rbegin(); it != units.rend(); ++it) {
    if (const auto* done = std::get_if<UnitRecord>(&*it)) {
      store.add_unit(*done);
    } else {
      const FailedUnit& f = std::get<FailedUnit>(*it);
      store.add_failed(f, f.unit_order);
    }
  }
  const std::string finished = dir.file(name + "/results.sqlite");
  write_results_sqlite(finished, store.read(), "sumonav 0.2.0", store.study());
  return finished;
}

/// The study split over `count` shards, unit i going to shard i % count.
std::vector<std::string> make_shards(const test::TempDir& dir, int count, bool third = false) {
  const std::vector<Unit> units = every_unit(third);
  std::vector<std::string> files;
  for (int s = 0; s < count; ++s) {
    std::vector<Unit> mine;
    for (std::size_t i = 0; i < units.size(); ++i) {
      if (static_cast<int>(i % static_cast<std::size_t>(count)) == s) mine.push_back(units[i]);
    }
    files.push_back(make_shard(dir, "shard" + std::to_string(s), mine, test::study_keys(s, count), third));
  }
  return files;
}

template <class F>
std::string data_error_of(F&& f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  return "no DataError";
}

class ResultsStoreMerge : public ::testing::TestWithParam<int> {};

TEST_P(ResultsStoreMerge, GivesTheBytesOfASingleProcessRun) {
  const int count = GetParam();
  const test::TempDir dir("merge-" + std::to_string(count));
  write_results_sqlite(dir.file("single.sqlite"), test::study_results(), "sumonav 0.2.0", test::study_keys(0, 1));
  const std::string single = test::file_bytes(dir.file("single.sqlite"));

  std::vector<std::string> shards = make_shards(dir, count);
  std::reverse(shards.begin(), shards.end());  // the inputs' order does not matter
  const MergedStores merged = merge_results_stores(dir.file("merged.sqlite"), shards, "sumonav 0.2.0");
  EXPECT_EQ(test::file_bytes(dir.file("merged.sqlite")), single);
  test::expect_same_results(merged.results, test::study_results());
  EXPECT_EQ(merged.study, test::study_keys(0, 1));
  EXPECT_EQ(merged.study.at("shard_index"), "0");
  EXPECT_EQ(merged.study.at("shard_count"), "1");

  // The shards' work stores merge into the same bytes.
  std::vector<std::string> stores;
  for (int s = 0; s < count; ++s) stores.push_back(dir.file("shard" + std::to_string(s) + "/work.sqlite"));
  merge_results_stores(dir.file("merged-stores.sqlite"), stores, "sumonav 0.2.0");
  EXPECT_EQ(test::file_bytes(dir.file("merged-stores.sqlite")), single);
}

INSTANTIATE_TEST_SUITE_P(Shards, ResultsStoreMerge, ::testing::Values(2, 3));

TEST(ResultsStoreMergeThirdMethod, MergesIntoTheBytesOfASingleProcessRun) {
  const test::TempDir dir("merge-third");
  write_results_sqlite(dir.file("single.sqlite"), test::study_results(true), "sumonav 0.2.0", test::study_keys(0, 1));
  const MergedStores merged =
      merge_results_stores(dir.file("merged.sqlite"), make_shards(dir, 2, true), "sumonav 0.2.0");
  EXPECT_EQ(test::file_bytes(dir.file("merged.sqlite")), test::file_bytes(dir.file("single.sqlite")));
  test::expect_same_results(merged.results, test::study_results(true));
  EXPECT_EQ(merged.results.methods, (std::vector<std::string>{"kf", "kf-test", "kf-pci"}));
}

TEST(ResultsStoreMergeErrors, NamesAShardRunningOtherMethods) {
  const test::TempDir dir("merge-methods");
  const std::vector<Unit> units = every_unit();
  std::vector<Unit> first(units.begin(), units.begin() + 5);
  std::vector<Unit> second;
  for (std::size_t i = 5; i < units.size(); ++i) {
    const auto* done = std::get_if<UnitRecord>(&units[i]);
    second.push_back(done != nullptr ? Unit(test::with_test_method(*done)) : units[i]);
  }
  const std::string a = make_shard(dir, "a", first, test::study_keys(0, 2));
  const std::string b = make_shard(dir, "b", second, test::study_keys(1, 2), true);
  EXPECT_EQ(data_error_of([&] {
              merge_results_stores(dir.file("m.sqlite"), {a, b}, "x");
            }),
            b + ": its methods differs from " + a + "'s");
}

// The inputs are named, not the (internal) file being written.
TEST(ResultsStoreMergeErrors, NamesMissingAndDuplicateShards) {
  const test::TempDir dir("merge-missing");
  const std::vector<std::string> shards = make_shards(dir, 3);
  const std::string out = dir.file("merged.sqlite");
  EXPECT_EQ(data_error_of([&] {
              merge_results_stores(out, {shards[0], shards[2]}, "sumonav");
            }),
            shards[0] + ", " + shards[2] + ": the inputs are not the 3 shards of one study: missing shard(s) 1");
  EXPECT_EQ(data_error_of([&] {
              merge_results_stores(out, {shards[1], shards[0], shards[1]}, "sumonav");
            }),
            shards[1] + ", " + shards[0] + ", " + shards[1] +
                ": the inputs are not the 3 shards of one study: missing shard(s) 2; duplicate shard 1 in " +
                shards[1] + " " + shards[1]);
  EXPECT_EQ(data_error_of([&] { merge_results_stores(out, {}, "sumonav"); }),
            "merge: no shard store to merge into " + out);
  EXPECT_FALSE(std::filesystem::exists(out));
}

// A shard that is no SQLite file is bad input naming it (it was a runtime failure, exit 1).
TEST(ResultsStoreMergeErrors, NamesAShardThatIsNoDatabase) {
  const test::TempDir dir("merge-not-sqlite");
  const std::vector<std::string> shards = make_shards(dir, 2);
  write_file_atomically(shards[1], "not a database\n");
  const std::string message = data_error_of([&] {
    merge_results_stores(dir.file("merged.sqlite"), {shards[0], shards[1]}, "sumonav");
  });
  EXPECT_EQ(message.rfind(shards[1] + ": not a readable sumonav results database: ", 0), 0u) << message;
  EXPECT_NE(message.find("file is not a database"), std::string::npos) << message;
}

TEST(ResultsStoreMergeErrors, NamesTheFileOfAnotherStudy) {
  const test::TempDir dir("merge-other");
  const std::vector<Unit> units = every_unit();
  const std::string a = make_shard(dir, "a", {units[0]}, test::study_keys(0, 2));
  const std::string b = make_shard(dir, "b", {units[1]}, test::study_keys(1, 2, "0123456789abcdef"));
  const std::string c = make_shard(dir, "c", {units[1]}, test::study_keys(1, 3));
  StudyKeys odd_key = test::study_keys(1, 2);
  odd_key["scenario_yaml"] = "name: another\n";
  const std::string d = make_shard(dir, "d", {units[1]}, odd_key);
  const std::string out = dir.file("merged.sqlite");
  EXPECT_EQ(data_error_of([&] {
              merge_results_stores(out, {a, b}, "sumonav");
            }),
            b +
                ": belongs to a different study (fingerprint '0123456789abcdef', not "
                "'a1b2c3d4e5f60718293a4b5c6d7e8f90' as " +
                a + ")");
  EXPECT_EQ(data_error_of([&] {
              merge_results_stores(out, {a, c}, "sumonav");
            }),
            c + ": has shard_count 3, " + a + " has 2");
  EXPECT_EQ(data_error_of([&] {
              merge_results_stores(out, {a, d}, "sumonav");
            }),
            d + ": study key 'scenario_yaml' differs from " + a + "'s");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(ResultsStoreMergeErrors, NamesAUnitInTwoShards) {
  const test::TempDir dir("merge-dup");
  const std::vector<Unit> units = every_unit();
  const std::string a = make_shard(dir, "a", {units[0], units[2]}, test::study_keys(0, 2));
  const std::string b = make_shard(dir, "b", {units[1], units[2]}, test::study_keys(1, 2));
  const std::string out = dir.file("merged.sqlite");
  EXPECT_EQ(data_error_of([&] {
              merge_results_stores(out, {a, b}, "sumonav");
            }),
            b + ": unit (run 0, vehicle 'v,3') is also in " + a);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace sumonav::results
