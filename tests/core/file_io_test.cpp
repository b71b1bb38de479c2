#include "sumonav/core/file_io.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "sumonav/core/errors.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sumonav_io_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

TEST(FileIo, AtomicWriteReplacesContentAndLeavesNoTemporary) {
  const fs::path dir = scratch("atomic");
  fs::create_directories(dir);
  const std::string path = (dir / "a.json").string();
  write_file_atomically(path, "first");
  write_file_atomically(path, "second");
  EXPECT_EQ(read_file(path), "second");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}

TEST(FileIo, TargetChecksNameTheOption) {
  try {
    check_writable_target("/nonexistent-dir/x.json", "--model");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--model"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos);
  }
  EXPECT_THROW(write_file_atomically("/nonexistent-dir/x.json", "x"), Error);
  EXPECT_THROW(read_file("/nonexistent-dir/x.json"), DataError);
}

TEST(StagedDirectory, AppearsOnlyOnCommit) {
  const fs::path out = scratch("staged");
  {
    StagedDirectory d(out.string(), "--out");
    write_file_atomically(d.file("a.txt"), "a");
    EXPECT_FALSE(fs::exists(out));
    d.commit();
  }
  EXPECT_EQ(read_file((out / "a.txt").string()), "a");
  // A non-empty existing folder is refused.
  EXPECT_THROW(StagedDirectory(out.string(), "--out"), ConfigError);
  fs::remove_all(out);
}

TEST(StagedDirectory, FailureLeavesNothingBehind) {
  const fs::path out = scratch("failed");
  try {
    StagedDirectory d(out.string(), "--out");
    write_file_atomically(d.file("a.txt"), "a");
    throw std::runtime_error("simulated failure");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    EXPECT_EQ(e.path().filename().string().find(out.filename().string() + ".partial"), std::string::npos);
  }
}

}  // namespace
}  // namespace sumonav
