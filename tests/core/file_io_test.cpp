#include "sumonav/core/file_io.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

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

// Every byte value, over several of read_file's 64 KiB chunks and not a multiple of one.
std::string all_bytes(std::size_t n) {
  std::string text(n, '\0');
  for (std::size_t i = 0; i < n; ++i) text[i] = static_cast<char>((i * 7 + i / 256) % 256);
  return text;
}

TEST(FileIo, ReadFileReturnsEveryByteOfRegularEmptyAndSizelessFiles) {
  const fs::path dir = scratch("read");
  fs::create_directories(dir);
  const std::string text = all_bytes(3 * 65536 + 4321);
  write_file_atomically((dir / "binary").string(), text);
  EXPECT_EQ(read_file((dir / "binary").string()), text);
  write_file_atomically((dir / "empty").string(), "");
  EXPECT_EQ(read_file((dir / "empty").string()), "");
  // /proc files report size 0 and still have content.
  EXPECT_EQ(read_file("/proc/self/status").rfind("Name:", 0), 0u);
  // A pipe has no size at all: read to its end. (A reader that gave up early would make the
  // writer's write fail, not kill the test: SIGPIPE is ignored meanwhile.)
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto previous = std::signal(SIGPIPE, SIG_IGN);
  std::size_t written = 0;
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    if (fd < 0) return;
    while (written < text.size()) {
      const ::ssize_t n = ::write(fd, text.data() + written, text.size() - written);
      if (n <= 0) break;
      written += static_cast<std::size_t>(n);
    }
    ::close(fd);
  });
  std::string piped;
  EXPECT_NO_THROW(piped = read_file(fifo));
  writer.join();
  std::signal(SIGPIPE, previous);
  EXPECT_EQ(written, text.size());
  EXPECT_EQ(piped, text);
  const auto message = [](const std::string& path) {
    try {
      read_file(path);
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(dir.string()), dir.string() + ": is a folder, not a file");
  EXPECT_EQ(message((dir / "missing").string()).find((dir / "missing").string() + ": cannot open file"), 0u);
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
