// The acceptance for the multi-GNSS exports (issue 18, item 6): a vehicle simulated
// with GPS, Galileo, BeiDou and GLONASS, in open sky and in a downtown street (the hand-made
// 20 m wide street between two 30 m tall blocks of gnss_canyon_test.cpp), is exported as a
// RINEX 3.04 observation file and a mixed navigation file; RTKLIB's rnx2rtkp (all systems
// enabled, single point, broadcast Klobuchar and Saastamoinen as a standard receiver) must
// accept them, use satellites of every system, and give solutions whose median distance to
// the truth is within 1.5x of our receiver's own fix's. The medians are compared, not the
// values, so that the test holds whatever clock model the receiver's fix uses.
//
// Orbits: the broadcast records of BRDM00DLR_S_20230730000_01D_MN.rnx that read_rinex_nav
// gives, completed to full constellations (multignss_sky.hpp); the test prints how many
// records came from the file.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <type_traits>

#include "sumonav/core/geodesy.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/building_map.hpp"
#include "sumonav/maps/net_projection.hpp"
#include "sumonav/sensors/gnss_receiver.hpp"
#include "sumonav/sensors/nominal_constellation.hpp"
#include "sumonav/sensors/rinex_nav.hpp"
#include "sumonav/sensors/rinex_nav_writer.hpp"
#include "sumonav/sensors/rinex_obs_writer.hpp"
#include "multignss_sky.hpp"
#include "rtklib_run.hpp"

namespace sumonav::sensors {
namespace {

using units::deg_to_rad;

const std::string kData = SUMONAV_GNSS_DATA_DIR;
const Geodetic kOrigin{deg_to_rad(44.2312), deg_to_rad(-76.4860), 80.0};
constexpr double kDuration_s = 300.0;  // at most 15 min: the stand-in GLONASS records' validity
constexpr double kSpeed_mps = 2.5;     // north along the street, from 375 m south of the origin

maps::BuildingMap street() {
  std::vector<maps::ExtrudedBuilding> b;
  b.push_back({"west", {{-40.0, -500.0}, {-10.0, -500.0}, {-10.0, 500.0}, {-40.0, 500.0}}, 30.0});
  b.push_back({"east", {{10.0, -500.0}, {40.0, -500.0}, {40.0, 500.0}, {10.0, 500.0}}, 30.0});
  return maps::BuildingMap(std::move(b));
}

struct Outcome {
  std::vector<double> our_errors_m;     // 3D, at the epochs with our fix
  std::vector<double> rtklib_errors_m;  // 3D, at the epochs rnx2rtkp solved
  std::map<char, int> rtklib_used;      // satellite-epochs RTKLIB used, per system letter
  std::map<char, int> observed;         // satellite-epochs in the file, per system letter
  std::vector<std::string> rtklib_warnings;
  int epochs = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Simulates the drive (canyon may be null: open sky), writes the files into a fresh folder
// and runs rnx2rtkp on them.
Outcome drive(const GnssConstellation& c, const CanyonVisibility* canyon, const maps::NetProjection& projection,
              const GpsTime& start, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("sumonav_rtklib_multi_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  GnssConfig cfg;
  cfg.systems = {GnssSystem::gps, GnssSystem::galileo, GnssSystem::beidou, GnssSystem::glonass};
  const SatelliteSky sky(c, cfg, start, kDuration_s, kOrigin, RngStream(11));
  GnssReceiver rx(cfg, sky, canyon, nullptr, RngStream(12));
  Outcome out;
  std::map<long long, Eigen::Vector3d> truth_at_ms;  // by GPS time of week [ms]
  {
    std::ofstream obs(dir / "rover.obs");
    RinexObsHeader h;
    h.marker_name = "STREET";
    h.approx_position_ecef_m = geodetic_to_ecef(kOrigin);
    h.time_of_first_obs = start;
    h.leap_seconds = 18;
    h.systems = cfg.systems;
    for (const GlonassEphemeris& e : c.glonass) h.glonass_channels[e.slot] = e.frequency_channel;
    RinexObsWriter writer(obs, h);
    for (std::size_t k = 0; k < sky.epochs(); ++k) {
      TruthSample truth;
      truth.t_s = sky.epoch(k).t_s;
      truth.position = projection.to_geodetic(0.0, -375.0 + kSpeed_mps * truth.t_s, kOrigin.h_m);
      truth.v_enu = Eigen::Vector3d(0.0, kSpeed_mps, 0.0);
      const GnssEpoch e = rx.observe(k, truth, "");
      const Eigen::Vector3d r_true = geodetic_to_ecef(truth.position);
      const GpsTime t = start.plus(truth.t_s);
      truth_at_ms[std::llround(t.tow_s * 1e3)] = r_true;
      if (e.fix.valid) out.our_errors_m.push_back((geodetic_to_ecef(e.fix.position) - r_true).norm());
      std::vector<RinexObservation> ro;
      for (const GnssSatObservation& o : e.observations) {
        // The slot's channel from its records, as `sumonav sensors` takes it.
        const int channel = o.system == GnssSystem::glonass ? h.glonass_channels.at(o.prn) : 0;
        ro.push_back({o.system, o.prn, o.pseudorange_m, rinex_doppler_hz(o.system, channel, o.pseudorange_rate_mps),
                      o.cn0_dbhz, channel});
        ++out.observed[rinex_system_letter(o.system)];
      }
      writer.write_epoch(t, ro);
      ++out.epochs;
    }
    std::ofstream nav_out(dir / "rover.nav");
    RinexNav nav;
    nav.gps = c.gps;
    nav.galileo = c.galileo;
    nav.beidou = c.beidou;
    nav.glonass = c.glonass;
    nav.has_klobuchar = true;
    nav.ion_alpha = c.ion_alpha;
    nav.ion_beta = c.ion_beta;
    RinexNavWriteOptions o;
    o.leap_seconds = 18;
    write_rinex3_nav(nav_out, nav, o);
  }
  for (const sumonav::test::RtklibSolution& s :
       sumonav::test::run_rnx2rtkp(dir, "-sys G,R,E,C -m 9 -y 2 -x 2", "pos1-navsys =15\n")) {
    const auto it = truth_at_ms.find(std::llround(s.tow_s * 1e3));
    if (it == truth_at_ms.end()) {
      ADD_FAILURE() << "a solution at an unknown epoch: " << s.tow_s << " s";
      continue;
    }
    EXPECT_EQ(s.quality, 5) << "5 = single-point solution, at " << s.tow_s << " s";
    out.rtklib_errors_m.push_back((s.r_ecef_m - it->second).norm());
  }
  // $SAT,week,tow,sat,frq,az,el,resp,resc,...: single point mode leaves vsat 0, but a
  // satellite in the solution has its pseudorange residual resp, an excluded one 0.
  std::ifstream stat(dir / "out.pos.stat");
  for (std::string line; std::getline(stat, line);) {
    if (line.rfind("$SAT,", 0) != 0) continue;
    std::vector<std::string> f;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) f.push_back(cell);
    if (f.size() > 7 && std::stod(f[7]) != 0.0) ++out.rtklib_used[f[3][0]];
  }
  // The trace's level 1 and 2 lines are RTKLIB's errors and warnings (a record or an
  // observation it cannot read, an invalid frequency number, ...); epochs it cannot solve
  // ("point pos error") are counted by the solutions instead.
  std::ifstream trace(dir / "out.pos.trace");
  for (std::string line; std::getline(trace, line);) {
    if ((line.rfind("1 ", 0) == 0 || line.rfind("2 ", 0) == 0) && line.find("point pos error") == std::string::npos) {
      out.rtklib_warnings.push_back(line);
    }
  }
  return out;
}

void report(const std::string& where, const Outcome& o, const std::string& origin) {
  std::cout << "rnx2rtkp on our multi-GNSS RINEX, " << where << " (" << o.epochs << " epochs;" << origin
            << "): our fix at " << o.our_errors_m.size() << " epochs, median 3D error " << median(o.our_errors_m)
            << " m; rnx2rtkp at " << o.rtklib_errors_m.size() << " epochs, median " << median(o.rtklib_errors_m)
            << " m; satellite-epochs in the file / used by rnx2rtkp:";
  for (const auto& [letter, n] : o.observed) {
    const auto used = o.rtklib_used.find(letter);
    std::cout << " " << letter << " " << n << "/" << (used == o.rtklib_used.end() ? 0 : used->second);
  }
  std::cout << "\n";
}

void check(const Outcome& o, double min_solved_share) {
  ASSERT_FALSE(o.our_errors_m.empty());
  ASSERT_FALSE(o.rtklib_errors_m.empty()) << "rnx2rtkp gave no solution";
  EXPECT_TRUE(o.rtklib_warnings.empty()) << o.rtklib_warnings.size()
                                         << " warnings, the first: " << o.rtklib_warnings.front();
  EXPECT_GE(static_cast<double>(o.rtklib_errors_m.size()),
            min_solved_share * static_cast<double>(o.our_errors_m.size()));
  EXPECT_LE(median(o.rtklib_errors_m), 1.5 * median(o.our_errors_m)) << "the issue's bound";
  for (const char letter : {'G', 'E', 'C', 'R'}) {
    ASSERT_GT(o.observed.count(letter), 0u) << letter << " not in the observation file";
    const auto used = o.rtklib_used.find(letter);
    EXPECT_TRUE(used != o.rtklib_used.end() && used->second > o.observed.at(letter) / 2)
        << "rnx2rtkp used few of the " << letter << " observations";
  }
}

class RtklibMultiGnss : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string nav_path = kData + "/BRDM00DLR_S_20230730000_01D_MN.rnx";
    if (!std::filesystem::exists(nav_path)) GTEST_SKIP() << "sumonav-skip: reference data absent: " << nav_path;
    if (!sumonav::test::have_rnx2rtkp())
      GTEST_SKIP() << "sumonav-skip: rnx2rtkp not on PATH (Debian package rtklib; scripts/bootstrap.sh installs it)";
    start_ = gps_from_calendar({2023, 3, 14, 1, 0, 0.0});
    sky_ = test::multi_gnss_sky(read_rinex_nav(nav_path), start_);
  }
  GpsTime start_;
  test::MultiGnssSky sky_;
  const maps::NetProjection projection_ = maps::NetProjection::from_location("0.00,0.00", "!", "test", kOrigin);
};

TEST_F(RtklibMultiGnss, OpenSkyMedianWithinOneAndAHalfOfOurFix) {
  const Outcome o = drive(sky_.constellation, nullptr, projection_, start_, "open");
  report("open sky", o, sky_.origin);
  check(o, 0.95);
  // Kept for inspection when the test fails.
  if (!HasFailure()) std::filesystem::remove_all(std::filesystem::temp_directory_path() / "sumonav_rtklib_multi_open");
}

TEST_F(RtklibMultiGnss, DowntownMedianWithinOneAndAHalfOfOurFix) {
  const maps::BuildingMap map = street();
  const CanyonVisibility canyon(projection_, &map);
  const Outcome o = drive(sky_.constellation, &canyon, projection_, start_, "downtown");
  report("downtown street", o, sky_.origin);
  check(o, 0.5);
  if (!HasFailure()) {
    std::filesystem::remove_all(std::filesystem::temp_directory_path() / "sumonav_rtklib_multi_downtown");
  }
}

}  // namespace
}  // namespace sumonav::sensors
