// The hostile-input suite, continued: drive logs given to `sumonav replay` and traffic
// recordings given to `--replay`, each case on a copy of a clean log with one defect, asserting
// the exit code, the file and row (or option) in the message, and that nothing is left behind.

#include <string>
#include <vector>

#include "hostile_cli.hpp"
#include "sumonav/core/csv.hpp"

namespace sumonav::hostile {
namespace {

// Clean logs of the grid's probe2 (200 s, `sumonav sensors --with-truth`) and a recording of
// the grid, built once per build of the binary.
std::string fixtures() {
  static const std::string dir = shared_fixtures("logs", [](const fs::path& d) {
    const std::string yaml = (d / "s.yaml").string();
    write_file_atomically(yaml,
                          "name: grid-replay\nseed: 3\nstart_time: 2021-06-16T14:00:00Z\nduration_s: 200\n"
                          "traffic:\n  sumocfg: " +
                              kGrid + "\n  equipped: {vehicles: [probe2]}\n");
    const test::CommandResult s = test::sumonav("sensors " + yaml + " --with-truth --out " + (d / "logs").string());
    ASSERT_EQ(s.code, 0) << s.output;
    const test::CommandResult r =
        test::sumonav("record " + kGrid + " --duration 60 --out " + (d / "grid.trec").string());
    ASSERT_EQ(r.code, 0) << r.output;
  });
  return dir;
}

// Copies log `name` of the fixtures into the case's folder with data row `row` (0-based)
// passed through `edit` (its cells), or the whole text through `edit_text`.
std::function<void(const fs::path&)> log_with(const std::string& name, std::size_t row,
                                              std::function<void(std::vector<std::string>&)> edit) {
  return [name, row, edit](const fs::path& d) {
    const std::string text = read_file(fixtures() + "/logs/" + name);
    std::string out;
    std::size_t line = 0;
    std::size_t at = 0;
    while (at < text.size()) {
      const std::size_t eol = text.find('\n', at);
      std::string l = text.substr(at, eol - at);
      if (line == row + 1) {
        std::vector<std::string> cells = split_csv_line(l);
        edit(cells);
        l.clear();
        for (std::size_t i = 0; i < cells.size(); ++i) l += (i ? "," : "") + cells[i];
      }
      out += l + "\n";
      ++line;
      at = eol == std::string::npos ? text.size() : eol + 1;
    }
    write_file_atomically((d / name).string(), out);
  };
}

std::function<void(const fs::path&)> text_of(const std::string& name,
                                             std::function<std::string(const std::string&)> edit) {
  return [name, edit](const fs::path& d) {
    write_file_atomically((d / name).string(), edit(read_file(fixtures() + "/logs/" + name)));
  };
}

// replay of the fixtures' probe2 with `imu`, `odo` and `fix` taken from the case's folder when
// given as "{d}/..." and from the fixtures otherwise.
std::string replay(const std::string& imu = "{f}/logs/imu_probe2.csv",
                   const std::string& odo = "{f}/logs/odo_probe2.csv",
                   const std::string& fix = "{f}/logs/gnss_fix_probe2.csv",
                   const std::string& truth = "{f}/logs/truth_probe2.csv",
                   const std::string& extra = " --outage 60:20") {
  return "replay --scheme lc2d --imu " + imu + " --odo " + odo + " --gnss-fix " + fix + " --truth " + truth + extra +
         " --out {d}/out";
}

std::vector<Case> log_cases() {
  const auto cell = [](std::size_t column, std::string value) {
    return [column, value](std::vector<std::string>& c) { c.at(column) = value; };
  };
  return {
      {"log_imu_nan_gyro",
       log_with("imu_probe2.csv", 10, cell(3, "nan")),
       replay("{d}/imu_probe2.csv"),
       2,
       {"imu_probe2.csv", "w_z_radps"}},
      {"log_imu_huge_gyro",
       log_with("imu_probe2.csv", 10, cell(3, "1e308")),
       replay("{d}/imu_probe2.csv"),
       2,
       {"imu_probe2.csv", "w_z_radps", "1e+308"}},
      {"log_imu_huge_accel",
       log_with("imu_probe2.csv", 10, cell(4, "-1e9")),
       replay("{d}/imu_probe2.csv"),
       2,
       {"imu_probe2.csv", "f_x_mps2"}},
      {"log_imu_time_backwards",
       log_with("imu_probe2.csv", 10, cell(0, "1.0")),
       replay("{d}/imu_probe2.csv"),
       2,
       {"imu_probe2.csv", "t_s"}},
      {"log_imu_time_not_a_number",
       log_with("imu_probe2.csv", 10, cell(0, "noon")),
       replay("{d}/imu_probe2.csv"),
       2,
       {"imu_probe2.csv", "noon"}},
      {"log_imu_missing_column",
       text_of("imu_probe2.csv",
               [](const std::string& t) {
                 std::string s = t;
                 s.replace(s.find("w_z_radps"), 9, "w_q_radps");
                 return s;
               }),
       replay("{d}/imu_probe2.csv"),
       2,
       {"imu_probe2.csv", "w_z_radps"}},
      {"log_imu_empty",
       [](const fs::path& d) { write_file_atomically((d / "imu.csv").string(), ""); },
       replay("{d}/imu.csv"),
       2,
       {"imu.csv"}},
      {"log_imu_is_a_folder",
       [](const fs::path& d) { fs::create_directories(d / "imu.csv"); },
       replay("{d}/imu.csv"),
       2,
       {"imu.csv", "folder"}},
      {"log_imu_missing", {}, replay("{d}/none.csv"), 2, {"none.csv"}},
      {"log_imu_utf8_bom_is_read",
       text_of("imu_probe2.csv", [](const std::string& t) { return "\xEF\xBB\xBF" + t; }),
       replay("{d}/imu_probe2.csv"),
       0,
       {},
       {"out"}},
      {"log_odo_huge_speed",
       log_with("odo_probe2.csv", 5, cell(1, "1e9")),
       replay("{f}/logs/imu_probe2.csv", "{d}/odo_probe2.csv"),
       2,
       {"odo_probe2.csv", "speed_mps"}},
      {"log_fix_latitude_beyond_the_pole",
       log_with("gnss_fix_probe2.csv", 5, cell(5, "95")),
       replay("{f}/logs/imu_probe2.csv", "{f}/logs/odo_probe2.csv", "{d}/gnss_fix_probe2.csv"),
       2,
       {"gnss_fix_probe2.csv", "lat_deg"}},
      {"log_fix_negative_sigma",
       log_with("gnss_fix_probe2.csv", 5, cell(18, "-1")),
       replay("{f}/logs/imu_probe2.csv", "{f}/logs/odo_probe2.csv", "{d}/gnss_fix_probe2.csv"),
       2,
       {"gnss_fix_probe2.csv", "sigma_east_m"}},
      {"log_truth_that_does_not_overlap",
       text_of("truth_probe2.csv",
               [](const std::string& t) {
                 // Every time stamp moved a day later.
                 std::string out;
                 std::size_t at = t.find('\n') + 1;
                 out = t.substr(0, at);
                 while (at < t.size()) {
                   const std::size_t comma = t.find(',', at);
                   const std::size_t eol = t.find('\n', at);
                   out += std::to_string(std::stod(t.substr(at, comma - at)) + 86400.0) + t.substr(comma, eol - comma) +
                          "\n";
                   at = eol + 1;
                 }
                 return out;
               }),
       replay("{f}/logs/imu_probe2.csv", "{f}/logs/odo_probe2.csv", "{f}/logs/gnss_fix_probe2.csv",
              "{d}/truth_probe2.csv"),
       2,
       {"truth_probe2.csv"}},
      {"log_outage_beyond_the_logs", {}, replay() + " --outage 9999:30", 2, {"--outage", "9999"}},
      {"log_outage_over_the_filters_start",
       {},
       replay("{f}/logs/imu_probe2.csv", "{f}/logs/odo_probe2.csv", "{f}/logs/gnss_fix_probe2.csv",
              "{f}/logs/truth_probe2.csv", " --outage 0:400"),
       2,
       {"--outage", "0:400"}},
      {"log_outage_keeping_99_satellites",
       {},
       replay() + " --outage 100:20:99",
       2,
       {"an outage keeping 99 satellites does nothing to a fix log"}},
      {"log_outage_malformed", {}, replay() + " --outage 100", 2, {"--outage"}},
      {"log_bad_scheme",
       {},
       "replay --scheme lc9d --imu {f}/logs/imu_probe2.csv --odo {f}/logs/odo_probe2.csv --out {d}/out",
       2,
       {"lc9d"}},
      {"log_method_twice", {}, replay() + " --method kf,kf", 2, {"--method names 'kf' twice"}},
      {"log_observation_file_as_navigation",
       {},
       "replay --scheme tc3d --imu {f}/logs/imu_probe2.csv --odo {f}/logs/odo_probe2.csv --gnss-obs "
       "{f}/logs/gnss_obs_probe2.csv --nav {f}/logs/gnss_probe2.obs --out {d}/out",
       2,
       {"gnss_probe2.obs"}},
      {"log_out_not_empty",
       [](const fs::path& d) {
         fs::create_directories(d / "out");
         write_file_atomically((d / "out" / "keep.txt").string(), "x");
       },
       replay(),
       2,
       {"out", "not empty"}},
      {"recording_not_a_recording",
       [](const fs::path& d) { write_file_atomically((d / "x.trec").string(), "hello\n"); },
       "truth " + kGrid + " --vehicles probe --replay {d}/x.trec --out {d}/out",
       2,
       {"x.trec"}},
      {"recording_truncated",
       [](const fs::path& d) {
         const std::string r = read_file(fixtures() + "/grid.trec");
         write_file_atomically((d / "x.trec").string(), r.substr(0, r.size() / 2));
       },
       "truth " + kGrid + " --vehicles probe --replay {d}/x.trec --out {d}/out",
       2,
       {"x.trec"}},
      {"recording_one_bit_flipped",
       [](const fs::path& d) {
         std::string r = read_file(fixtures() + "/grid.trec");
         r[r.size() / 2] = static_cast<char>(r[r.size() / 2] ^ 0x10);
         write_file_atomically((d / "x.trec").string(), r);
       },
       "truth " + kGrid + " --vehicles probe --replay {d}/x.trec --out {d}/out",
       2,
       {"x.trec", "checksum mismatch: the recording is damaged"}},
      {"recording_missing",
       {},
       "truth " + kGrid + " --vehicles probe --replay {d}/none.trec --out {d}/out",
       2,
       {"none.trec"}},
  };
}

class HostileLogs : public ::testing::TestWithParam<Case> {};
TEST_P(HostileLogs, Case) { run_case(GetParam(), fixtures()); }
INSTANTIATE_TEST_SUITE_P(Replay, HostileLogs, ::testing::ValuesIn(log_cases()), CaseName());

}  // namespace
}  // namespace sumonav::hostile
