#pragma once
// What the hostile-input suites share: one case is a command on inputs written for it, with
// the exit code it must give, the words its message must contain (the file, row, key or
// option at fault) and the promise that nothing is left at the requested output or beside it
// (the case's folder holds exactly what its setup wrote, and its private TMPDIR is empty,
// so SUMO's logs and temp files are covered too).

#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "sumonav/core/file_io.hpp"

namespace sumonav::hostile {

namespace fs = std::filesystem;

inline const std::string kGrid = std::string(SUMONAV_SIM_DATA_DIR) + "/grid/grid.sumocfg";
inline const std::string kGridDir = std::string(SUMONAV_SIM_DATA_DIR) + "/grid";

/// A scenario of the test grid's probe: `traffic_extra` goes into the traffic section (after
/// sumocfg and equipped), `rest` after it.
inline std::string grid_scenario(const std::string& name, const std::string& rest = "",
                                 const std::string& traffic_extra = "", const std::string& sumocfg = kGrid) {
  return "name: " + name +
         "\nseed: 7\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 120\ntraffic:\n  sumocfg: " + sumocfg +
         "\n  equipped: {vehicles: [probe]}\n" + traffic_extra +
         "outages:\n  - {start_s: 60, duration_s: 20, visible: 0}\nnav: {schemes: [lc2d], methods: [kf]}\n"
         "outputs: {report: false}\n" +
         rest;
}

/// The grid's network and configuration with its demand replaced by `routes` (the text of a
/// route file; `additional`, when not empty, becomes an additional file). Returns the
/// .sumocfg's path.
inline std::string grid_with_routes(const fs::path& dir, const std::string& routes,
                                    const std::string& additional = "") {
  fs::copy_file(kGridDir + "/grid.net.xml", dir / "grid.net.xml", fs::copy_options::overwrite_existing);
  write_file_atomically((dir / "demand.rou.xml").string(), routes);
  std::string extra;
  if (!additional.empty()) {
    write_file_atomically((dir / "types.add.xml").string(), additional);
    extra = "<additional-files value=\"types.add.xml\"/>";
  }
  const std::string cfg = (dir / "demand.sumocfg").string();
  write_file_atomically(cfg,
                        "<configuration><input><net-file value=\"grid.net.xml\"/><route-files "
                        "value=\"demand.rou.xml\"/>" +
                            extra +
                            "</input><time><step-length value=\"0.1\"/><end value=\"60\"/></time></configuration>\n");
  return cfg;
}

/// The grid's demand with `attribute` on the probe vehicle (departSpeed='nan', ...).
inline std::string probe_routes(const std::string& attribute, const std::string& type = "car") {
  return "<routes>\n  <vType id=\"car\" accel=\"2.6\" decel=\"4.5\" sigma=\"0.5\" length=\"4.8\"/>\n"
         "  <route id=\"r\" edges=\"e00_01 e01_11 e11_12 e12_22\"/>\n"
         "  <vehicle id=\"probe\" type=\"" +
         type + "\" route=\"r\" depart=\"0\" " + attribute + "/>\n</routes>\n";
}

struct Case {
  Case(std::string name_, std::function<void(const fs::path&)> setup_, std::string args_, int code_,
       std::vector<std::string> says_, std::vector<std::string> creates_ = {}, std::string env_ = "")
      : name(std::move(name_)),
        setup(std::move(setup_)),
        args(std::move(args_)),
        code(code_),
        says(std::move(says_)),
        creates(std::move(creates_)),
        env(std::move(env_)) {}

  std::string name;  ///< a gtest name: letters, digits, underscores
  /// Writes the case's inputs into its folder (may be empty).
  std::function<void(const fs::path& dir)> setup;
  /// The command line after `sumonav`; "{d}" is replaced by the case's folder, "{f}" by the
  /// shared fixtures' folder.
  std::string args;
  int code = 2;
  /// Words the output must contain (same replacements).
  std::vector<std::string> says;
  /// Files or folders the command must have created (relative to the case's folder): for the
  /// cases that must succeed.
  std::vector<std::string> creates;
  std::string env;  ///< e.g. "SUMONAV_FAULT_ABORT_TRAFFIC_SEED=1"
};

inline std::string replaced(std::string text, const std::string& dir, const std::string& fixtures) {
  for (std::size_t at = text.find("{d}"); at != std::string::npos; at = text.find("{d}", at + dir.size())) {
    text.replace(at, 3, dir);
  }
  for (std::size_t at = text.find("{f}"); at != std::string::npos; at = text.find("{f}", at + fixtures.size())) {
    text.replace(at, 3, fixtures);
  }
  return text;
}

inline std::set<std::string> tree_of(const fs::path& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    out.insert(fs::relative(it->path(), dir).string());
  }
  return out;
}

/// Builds the fixtures once per build of the binary, shared by every process of the suite
/// (ctest runs each case in a process of its own): `make` fills the folder, under a lock.
inline std::string shared_fixtures(const std::string& tag, const std::function<void(const fs::path&)>& make) {
  struct stat st {};
  ::stat(SUMONAV_BINARY, &st);
  const fs::path dir = fs::temp_directory_path() / ("sumonav-hostile-" + tag + "-" + std::to_string(st.st_mtime) + "-" +
                                                    std::to_string(st.st_size));
  const std::string lock = dir.string() + ".lock";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0666);
  ::flock(fd, LOCK_EX);
  if (!fs::exists(dir / "complete")) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    make(dir);
    write_file_atomically((dir / "complete").string(), "");
  }
  ::flock(fd, LOCK_UN);
  ::close(fd);
  return dir.string();
}

/// Runs one case and checks its promises.
inline void run_case(const Case& c, const std::string& fixtures) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path root = fs::temp_directory_path() / ("sumonav-hostile-" + std::to_string(::getpid()));
  std::string name = info->name();
  for (char& ch : name) {
    if (ch == '/') ch = '_';
  }
  const fs::path dir = root / name;
  const fs::path tmp = root / (name + ".tmp");
  fs::remove_all(dir);
  fs::remove_all(tmp);
  fs::create_directories(dir);
  fs::create_directories(tmp);
  if (c.setup) c.setup(dir);
  const std::set<std::string> before = tree_of(dir);
  const std::string args = replaced(c.args, dir.string(), fixtures);
  const test::CommandResult r =
      test::sumonav(args, "TMPDIR=" + tmp.string() + (c.env.empty() ? "" : " " + c.env) + " ");
  EXPECT_EQ(r.code, c.code) << "sumonav " << args << "\n" << r.output;
  for (const std::string& word : c.says) {
    const std::string w = replaced(word, dir.string(), fixtures);
    EXPECT_NE(r.output.find(w), std::string::npos) << "missing '" << w << "' in:\n" << r.output;
  }
  std::set<std::string> after = tree_of(dir);
  for (const std::string& made : c.creates) {
    EXPECT_TRUE(fs::exists(dir / made)) << made << " was not created";
    for (auto it = after.begin(); it != after.end();) {
      it = (*it == made || it->rfind(made + "/", 0) == 0) ? after.erase(it) : std::next(it);
    }
  }
  std::string extra;
  for (const std::string& f : after) {
    if (before.count(f) == 0) extra += " " + f;
  }
  EXPECT_TRUE(extra.empty()) << "left behind in " << dir << ":" << extra << "\n" << r.output;
  std::string stray;
  for (const std::string& f : tree_of(tmp)) stray += " " + f;
  EXPECT_TRUE(stray.empty()) << "left in TMPDIR:" << stray;
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(dir);
    fs::remove_all(tmp);
    std::error_code ec;
    fs::remove(root, ec);  // when no other case of this process left its folder
  }
}

/// What gtest prints for a case's parameter: its name.
inline void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

/// gtest's name for a case.
struct CaseName {
  std::string operator()(const ::testing::TestParamInfo<Case>& p) const { return p.param.name; }
};

}  // namespace sumonav::hostile
