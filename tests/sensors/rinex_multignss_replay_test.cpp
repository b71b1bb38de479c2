// The replay path of a multi-GNSS RINEX file (issue 18, item 6): what the writer puts in for
// GPS, Galileo, BeiDou and GLONASS comes back through read_rinex_obs_log with a mixed
// navigation file: every system's pseudorange, its rate through the signal's own wavelength
// (GLONASS: the channel from the navigation record, else from GLONASS SLOT / FRQ #; a header
// that disagrees is warned of), and the satellites' broadcast states computed again from the
// records (Keplerian and GLONASS integration) as the receiver had them. BeiDou's B1I is read
// as C2I (3.04) and as C1I (3.02).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "multignss_sky.hpp"
#include "sumonav/core/gnss_system.hpp"
#include "sumonav/sensors/gnss_receiver.hpp"
#include "sumonav/sensors/rinex_obs_reader.hpp"
#include "sumonav/sensors/rinex_obs_writer.hpp"

namespace sumonav::sensors {
namespace {

namespace fs = std::filesystem;

const Geodetic kSite{units::deg_to_rad(44.2312), units::deg_to_rad(-76.4860), 80.0};

std::string temp_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(::testing::TempDir()) / ("rinex_multi_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Without the GLONASS SLOT / FRQ # lines (the header's own count of lines is not kept).
std::string without_glonass_slots(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.find("GLONASS SLOT / FRQ #") == std::string::npos) out += line + "\n";
  }
  return out;
}

struct Drive {
  std::vector<GnssEpoch> epochs;
  std::string rinex;
  RinexNav nav;
};

// A static receiver in open sky for 60 s, every system, written as RINEX 3.04.
Drive drive(const GpsTime& start) {
  const test::MultiGnssSky s = test::multi_gnss_sky(RinexNav{}, start);
  GnssConfig cfg;
  cfg.systems = {GnssSystem::gps, GnssSystem::galileo, GnssSystem::beidou, GnssSystem::glonass};
  const SatelliteSky sky(s.constellation, cfg, start, 60.0, kSite, RngStream(21));
  GnssReceiver rx(cfg, sky, nullptr, nullptr, RngStream(22));
  Drive d;
  std::ostringstream out;
  RinexObsHeader h;
  h.approx_position_ecef_m = geodetic_to_ecef(kSite);
  h.time_of_first_obs = start;
  h.systems = cfg.systems;
  for (const GlonassEphemeris& e : s.constellation.glonass) h.glonass_channels[e.slot] = e.frequency_channel;
  RinexObsWriter writer(out, h);
  for (std::size_t k = 0; k < sky.epochs(); ++k) {
    TruthSample truth;
    truth.t_s = sky.epoch(k).t_s;
    truth.position = kSite;
    const GnssEpoch e = rx.observe(k, truth, "");
    std::vector<RinexObservation> ro;
    for (const GnssSatObservation& o : e.observations) {
      const int channel = o.system == GnssSystem::glonass ? h.glonass_channels.at(o.prn) : 0;
      ro.push_back({o.system, o.prn, o.pseudorange_m, rinex_doppler_hz(o.system, channel, o.pseudorange_rate_mps),
                    o.cn0_dbhz, channel});
    }
    writer.write_epoch(start.plus(truth.t_s), ro);
    d.epochs.push_back(e);
  }
  d.rinex = out.str();
  d.nav.path = "in memory";
  d.nav.gps = s.constellation.gps;
  d.nav.galileo = s.constellation.galileo;
  d.nav.beidou = s.constellation.beidou;
  d.nav.glonass = s.constellation.glonass;
  d.nav.has_klobuchar = true;
  d.nav.ion_alpha = s.constellation.ion_alpha;
  d.nav.ion_beta = s.constellation.ion_beta;
  return d;
}

struct Agreement {
  std::map<GnssSystem, int> count;
  double pseudorange_m = 0.0;  // largest differences
  double rate_mps = 0.0;
  double position_m = 0.0;
  double clock_m = 0.0;
  int channel_mismatches = 0;
};

Agreement compare(const Drive& d, const ObsLog& log) {
  Agreement a;
  EXPECT_EQ(log.epochs.size(), d.epochs.size());
  for (std::size_t k = 0; k < std::min(log.epochs.size(), d.epochs.size()); ++k) {
    const std::vector<GnssSatObservation>& written = d.epochs[k].observations;
    EXPECT_EQ(log.epochs[k].observations.size(), written.size()) << "epoch " << k;
    for (const GnssSatObservation& r : log.epochs[k].observations) {
      const auto w = std::find_if(written.begin(), written.end(),
                                  [&](const GnssSatObservation& o) { return o.system == r.system && o.prn == r.prn; });
      if (w == written.end()) {
        ADD_FAILURE() << rinex_satellite_id(r.system, r.prn).data() << " read but not written";
        continue;
      }
      ++a.count[r.system];
      a.pseudorange_m = std::max(a.pseudorange_m, std::abs(r.pseudorange_m - w->pseudorange_m));
      a.rate_mps = std::max(a.rate_mps, std::abs(r.pseudorange_rate_mps - w->pseudorange_rate_mps));
      a.position_m = std::max(a.position_m, (r.r_sat_ecef - w->r_sat_ecef).norm());
      a.clock_m = std::max(a.clock_m, std::abs(r.sat_clock_m - w->sat_clock_m));
      if (r.system == GnssSystem::glonass) {
        const auto rec = std::find_if(d.nav.glonass.begin(), d.nav.glonass.end(),
                                      [&](const GlonassEphemeris& g) { return g.slot == r.prn; });
        if (rec == d.nav.glonass.end() || rec->frequency_channel != r.frequency_channel) ++a.channel_mismatches;
      }
    }
  }
  return a;
}

void expect_agreement(const Agreement& a, const std::string& what) {
  for (const GnssSystem s : {GnssSystem::gps, GnssSystem::galileo, GnssSystem::beidou, GnssSystem::glonass}) {
    EXPECT_GT(a.count.count(s) ? a.count.at(s) : 0, 60) << what << ": few " << system_name(s) << " observations";
  }
  EXPECT_LE(a.pseudorange_m, 0.5e-3 + 1e-9) << what << ": F14.3 rounding";
  // 0.0005 Hz of Doppler rounding times the longest wavelength (BeiDou B1I, c / 1561.098 MHz).
  EXPECT_LE(a.rate_mps, 0.5e-3 * 299792458.0 / 1561.098e6 + 1e-9) << what;
  // The receiver's transmit time is the true one, the reader's t_rx - p / c - dt_sv: they
  // differ by the receiver clock offset, which moves a satellite by v dt_r.
  EXPECT_LT(a.position_m, 1.0) << what;
  EXPECT_LT(a.clock_m, 1e-3) << what;
  EXPECT_EQ(a.channel_mismatches, 0) << what;
  std::cout << what << ": " << a.count.size() << " systems, largest differences: pseudorange " << a.pseudorange_m
            << " m, rate " << a.rate_mps << " m/s, satellite position " << a.position_m << " m, clock " << a.clock_m
            << " m\n";
}

TEST(RinexMultiGnssReplay, EverySystemComesBackWithItsStates) {
  const GpsTime start = gps_from_calendar({2023, 3, 14, 1, 0, 0.0});
  const Drive d = drive(start);
  EXPECT_NE(d.rinex.find("C    3 C2I D2I S2I"), std::string::npos);
  const std::string path = temp_file("all.rnx", d.rinex);
  const ObsLog log = read_rinex_obs_log(path, d.nav, start);
  expect_agreement(compare(d, log), "RINEX 3.04 with GLONASS SLOT / FRQ #");
  for (const std::string& w : log.warnings) ADD_FAILURE() << "unexpected warning: " << w;

  // The channels from the navigation records when the header has none.
  const std::string no_slots = temp_file("no_slots.rnx", without_glonass_slots(d.rinex));
  expect_agreement(compare(d, read_rinex_obs_log(no_slots, d.nav, start)), "without GLONASS SLOT / FRQ #");

  // RINEX 3.02 called BeiDou's B1I C1I.
  std::string v302 = replaced(d.rinex, "     3.04           OBSERVATION DATA", "     3.02           OBSERVATION DATA");
  v302 = replaced(v302, "C    3 C2I D2I S2I", "C    3 C1I D1I S1I");
  expect_agreement(compare(d, read_rinex_obs_log(temp_file("v302.rnx", v302), d.nav, start)), "RINEX 3.02, C1I");

  // Without BeiDou records its observations are skipped and counted, the others kept.
  RinexNav no_beidou = d.nav;
  no_beidou.beidou.clear();
  const ObsLog partial = read_rinex_obs_log(path, no_beidou, start);
  bool counted = false;
  for (const std::string& w : partial.warnings) {
    counted = counted || w.find("systems without navigation records skipped (C: ") != std::string::npos;
  }
  EXPECT_TRUE(counted);
  for (const GnssEpoch& e : partial.epochs) {
    for (const GnssSatObservation& o : e.observations) EXPECT_NE(o.system, GnssSystem::beidou);
  }
}

// A header channel that disagrees with the navigation record: the record's is used (as RTKLIB's
// sat2freq does), so the rates still come back through the right wavelength, and one warning
// names the slot, both channels and both files.
TEST(RinexMultiGnssReplay, TheNavigationRecordsChannelWinsOverTheHeadersWithAWarning) {
  const GpsTime start = gps_from_calendar({2023, 3, 14, 1, 0, 0.0});
  const Drive d = drive(start);
  // The first GLONASS satellite received, its header entry ("R07 -4") given another channel.
  int slot = 0;
  for (const GnssSatObservation& o : d.epochs.front().observations) {
    if (o.system == GnssSystem::glonass && slot == 0) slot = o.prn;
  }
  ASSERT_NE(slot, 0) << "no GLONASS satellite received";
  const auto record = std::find_if(d.nav.glonass.begin(), d.nav.glonass.end(),
                                   [&](const GlonassEphemeris& g) { return g.slot == slot; });
  ASSERT_NE(record, d.nav.glonass.end());
  const int k = record->frequency_channel;
  const int wrong = k <= 3 ? k + 3 : k - 3;
  const auto entry = [slot](int channel) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "R%02d %2d", slot, channel);
    return std::string(buf);
  };
  const std::string path = temp_file("wrong_slot.rnx", replaced(d.rinex, entry(k), entry(wrong)));
  ASSERT_EQ(parse_rinex_obs(path).header.glonass_channels.at(slot), wrong);
  const ObsLog log = read_rinex_obs_log(path, d.nav, start);
  expect_agreement(compare(d, log), "GLONASS SLOT / FRQ # disagreeing with the navigation record");
  const auto sign = [](int c) { return (c > 0 ? "+" : "") + std::to_string(c); };
  const std::string id = rinex_satellite_id(GnssSystem::glonass, slot).data();
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_EQ(log.warnings[0], path + ": GLONASS " + id + " has channel " + sign(wrong) +
                                 " in its GLONASS SLOT / FRQ # header line but " + sign(k) +
                                 " in the navigation record of in memory: the navigation record's channel is used "
                                 "(as RTKLIB does)");
}

TEST(RinexMultiGnssReplay, GlonassSlotLinesAreCheckedAndNamed) {
  const GpsTime start = gps_from_calendar({2023, 3, 14, 1, 0, 0.0});
  const Drive d = drive(start);
  const std::string bad = replaced(d.rinex, " 24 R01 -2 R02  3", " 24 R01 -2 X02  3");  // not a GLONASS satellite
  try {
    parse_rinex_obs(temp_file("bad_slot.rnx", bad));
    ADD_FAILURE() << "accepted";
  } catch (const DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("line "), std::string::npos) << m;
    EXPECT_NE(m.find("'X02' is not a GLONASS satellite"), std::string::npos) << m;
  }
  const RinexObsFile f = parse_rinex_obs(temp_file("slots.rnx", d.rinex));
  ASSERT_EQ(f.header.glonass_channels.size(), 24u);
  for (const GlonassEphemeris& e : d.nav.glonass) EXPECT_EQ(f.header.glonass_channels.at(e.slot), e.frequency_channel);
}

}  // namespace
}  // namespace sumonav::sensors
