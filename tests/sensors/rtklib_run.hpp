#pragma once
// RTKLIB's rnx2rtkp (Debian package rtklib, installed by scripts/bootstrap.sh) on the RINEX
// files a test wrote, for the tests that check our exports against it: a single-point run
// with a standard receiver's corrections and its .pos solutions.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sumonav::test {

/// Whether rnx2rtkp is on PATH.
inline bool have_rnx2rtkp() { return std::system("command -v rnx2rtkp > /dev/null 2>&1") == 0; }

/// One line of an rnx2rtkp .pos file with out-timeform=tow and ECEF output (-e).
struct RtklibSolution {
  double week = 0.0;
  double tow_s = 0.0;
  Eigen::Vector3d r_ecef_m = Eigen::Vector3d::Zero();
  int quality = 0;     ///< 5: single point
  int satellites = 0;  ///< ns
};

/// Runs rnx2rtkp in `dir` on rover.obs and rover.nav: single point (-p 0), ECEF output (-e),
/// then `args` (systems, mask, ...); the options file single.conf it writes there selects the
/// broadcast Klobuchar and the Saastamoinen models of a standard single-frequency receiver
/// (rnx2rtkp's own defaults switch both off: its trace shows ionocorr/tropcorr opt=0), times
/// as GPS time of week, and `conf` lines more. Output: out.pos (and its .stat and .trace for
/// the args that ask for them), rnx2rtkp.log. A nonzero exit or a solution line that does not
/// parse fails the calling test. Returns the solutions in file order.
inline std::vector<RtklibSolution> run_rnx2rtkp(const std::filesystem::path& dir, const std::string& args,
                                                const std::string& conf = "") {
  std::ofstream(dir / "single.conf") << "pos1-posmode       =single\n"
                                        "pos1-ionoopt       =brdc\n"
                                        "pos1-tropopt       =saas\n"
                                        "out-timeform       =tow\n"
                                     << conf;
  const std::string command = "cd '" + dir.string() + "' && rnx2rtkp -k single.conf -p 0 -e " + args +
                              " -o out.pos rover.obs rover.nav > rnx2rtkp.log 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::vector<RtklibSolution> out;
  std::ifstream pos(dir / "out.pos");
  for (std::string line; std::getline(pos, line);) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream in(line);
    RtklibSolution s;
    in >> s.week >> s.tow_s >> s.r_ecef_m.x() >> s.r_ecef_m.y() >> s.r_ecef_m.z() >> s.quality >> s.satellites;
    if (!in) {
      ADD_FAILURE() << "unparsed solution line: " << line;
      continue;
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace sumonav::test
