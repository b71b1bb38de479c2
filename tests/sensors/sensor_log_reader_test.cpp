#include "sumonav/sensors/sensor_log_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <sstream>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/sensor_csv.hpp"

namespace sumonav::sensors {
namespace {

namespace fs = std::filesystem;

class LogReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("sumonav_logs_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    write_file_atomically(p, text);
    return p;
  }
  std::string error_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const DataError& e) {
      return e.what();
    }
    return "no DataError";
  }
  fs::path dir_;
};

// What the writer writes, the reader reads back exactly (shortest round-trip formatting).
TEST_F(LogReader, ImuWriterOutputReadsBackExactly) {
  std::ostringstream out;
  ImuCsvWriter w(out);
  std::vector<ImuSample> in;
  for (int i = 0; i < 50; ++i) {
    ImuSample s;
    s.t_s = 10.0 + 0.01 * i;
    s.w_ib_b = Eigen::Vector3d(1e-5 * i, -0.3 + 1e-3 * i, 0.1 / (i + 1));
    s.f_b = Eigen::Vector3d(0.01 * i, 0.2, 9.80665 - 1e-4 * i);
    if (i % 2 == 0) s.temp_c = -5.0 + 0.14 * i;  // the others report none: an empty cell
    w.write(s, ImuTrueError{});
    in.push_back(s);
  }
  const ImuLog log = read_imu_log(write("imu.csv", out.str()));
  ASSERT_EQ(log.samples.size(), in.size());
  EXPECT_NEAR(log.step_s, 0.01, 1e-12);
  EXPECT_TRUE(log.warnings.empty());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(log.samples[i].t_s, in[i].t_s);
    EXPECT_EQ(log.samples[i].w_ib_b, in[i].w_ib_b);
    EXPECT_EQ(log.samples[i].f_b, in[i].f_b);
    if (std::isnan(in[i].temp_c)) {
      EXPECT_TRUE(std::isnan(log.samples[i].temp_c)) << i;
    } else {
      EXPECT_EQ(log.samples[i].temp_c, in[i].temp_c) << i;
    }
  }
}

// The truth file as `sumonav truth` writes it reads back to the same samples: times, heights and
// velocities exactly, angles through the degree columns to within a rounding of each.
TEST_F(LogReader, TruthWriterOutputReadsBack) {
  std::ostringstream out;
  TruthCsvWriter w(out);
  std::vector<TruthSample> in;
  for (int i = 0; i < 20; ++i) {
    TruthSample s;
    s.t_s = 5.0 + 0.1 * i;
    s.position = {units::deg_to_rad(44.2312 + 1e-5 * i), units::deg_to_rad(-76.486 - 2e-5 * i), 80.0 + 0.01 * i};
    s.v_enu = Eigen::Vector3d(3.0 + 0.1 * i, -1.5, 0.02 * i);
    s.roll_rad = 0.001 * i;
    s.pitch_rad = -0.002 * i;
    s.azimuth_rad = 0.3 * i - 2.0;
    s.w_ib_b = Eigen::Vector3d(1e-4, 2e-4, 0.05);
    s.f_b = Eigen::Vector3d(0.1, 0.2, 9.8);
    s.forward_speed_mps = 3.4;
    w.write(s);
    in.push_back(s);
  }
  // Every column in its place (the reader takes only position, velocity and attitude).
  const auto deg = [](double rad) { return format_number(units::rad_to_deg(rad)); };
  std::ostringstream one;
  TruthCsvWriter one_writer(one);
  TruthSample exact;
  exact.t_s = 1.5;
  exact.position = {units::deg_to_rad(45.0), units::deg_to_rad(-90.0), 80.25};
  exact.v_enu = Eigen::Vector3d(1.0, 2.0, 3.0);
  exact.roll_rad = units::deg_to_rad(4.0);
  exact.pitch_rad = units::deg_to_rad(5.0);
  exact.azimuth_rad = units::deg_to_rad(6.0);
  exact.w_ib_b = Eigen::Vector3d(0.125, 0.25, 0.5);
  exact.f_b = Eigen::Vector3d(-1.0, -2.0, 9.75);
  exact.forward_speed_mps = 7.5;
  one_writer.write(exact);
  EXPECT_EQ(one.str(),
            "t_s,lat_deg,lon_deg,h_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,azimuth_deg,"
            "w_ib_x_radps,w_ib_y_radps,w_ib_z_radps,f_x_mps2,f_y_mps2,f_z_mps2,forward_speed_mps\n"
            "1.5," +
                deg(exact.position.lat_rad) + "," + deg(exact.position.lon_rad) + ",80.25,1,2,3," +
                deg(exact.roll_rad) + "," + deg(exact.pitch_rad) + "," + deg(exact.azimuth_rad) +
                ",0.125,0.25,0.5,-1,-2,9.75,7.5\n");
  const TruthLog log = read_truth_log(write("truth.csv", out.str()));
  ASSERT_EQ(log.samples.size(), in.size());
  EXPECT_NEAR(log.step_s, 0.1, 1e-12);
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(log.samples[i].t_s, in[i].t_s);
    EXPECT_EQ(log.samples[i].position.h_m, in[i].position.h_m);
    EXPECT_EQ(log.samples[i].v_enu, in[i].v_enu);
    EXPECT_NEAR(log.samples[i].position.lat_rad, in[i].position.lat_rad, 1e-15);
    EXPECT_NEAR(log.samples[i].position.lon_rad, in[i].position.lon_rad, 1e-15);
    EXPECT_NEAR(log.samples[i].azimuth_rad, in[i].azimuth_rad, 2e-15);
    EXPECT_NEAR(log.samples[i].pitch_rad, in[i].pitch_rad, 1e-16);
    EXPECT_NEAR(log.samples[i].roll_rad, in[i].roll_rad, 1e-16);
  }
}

TEST_F(LogReader, BadLogsNameRowAndColumn) {
  const std::string head = "t_s,w_x_radps,w_y_radps,w_z_radps,f_x_mps2,f_y_mps2,f_z_mps2\n";
  const std::string backwards = write("b.csv", head + "0,0,0,0,0,0,9.8\n0.01,0,0,0,0,0,9.8\n0.005,0,0,0,0,0,9.8\n");
  std::string msg = error_of([&] { read_imu_log(backwards); });
  EXPECT_NE(msg.find("data row 2, column 't_s'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not follow"), std::string::npos) << msg;
  const std::string nan = write("n.csv", head + "0,0,0,0,0,0,9.8\n0.01,0,nan,0,0,0,9.8\n");
  msg = error_of([&] { read_imu_log(nan); });
  EXPECT_NE(msg.find("column 'w_y_radps'"), std::string::npos) << msg;
  const std::string missing = write("m.csv", "t_s,w_x_radps\n0,0\n0.01,0\n");
  msg = error_of([&] { read_imu_log(missing); });
  EXPECT_NE(msg.find("w_y_radps"), std::string::npos) << msg;
  std::string rows;
  for (int i = 0; i < 20; ++i) rows += std::to_string(0.01 * i) + ",0,0,0,0,0,9.8\n";
  const std::string gap = write("g.csv", head + rows + "0.5,0,0,0,0,0,9.8\n5,0,0,0,0,0,9.8\n");
  msg = error_of([&] { read_imu_log(gap); });
  EXPECT_NE(msg.find("data row 21"), std::string::npos) << msg;
  EXPECT_NE(msg.find("gap of 4.5 s"), std::string::npos) << msg;
  // The temperature reading: optional, but a number within a MEMS unit's range when given.
  const std::string hot = write("t.csv",
                                "t_s,w_x_radps,w_y_radps,w_z_radps,f_x_mps2,f_y_mps2,f_z_mps2,temp_c\n"
                                "0,0,0,0,0,0,9.8,21\n0.01,0,0,0,0,0,9.8,400\n");
  msg = error_of([&] { read_imu_log(hot); });
  EXPECT_NE(msg.find("data row 1, column 'temp_c'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("400 degC"), std::string::npos) << msg;
  EXPECT_TRUE(std::isnan(read_imu_log(write("c.csv", head + rows)).samples[0].temp_c));  // no column: none
}

TEST_F(LogReader, ShortGapsAreToleratedWithAWarning) {
  std::string text = "t_s,speed_mps\n";
  for (int i = 0; i < 30; ++i) text += std::to_string(0.1 * i) + ",5\n";
  text += "3.5,5\n3.6,5\n";
  const OdoLog log = read_odo_log(write("o.csv", text));
  EXPECT_EQ(log.samples.size(), 32u);
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_NE(log.warnings[0].find("data row 30"), std::string::npos) << log.warnings[0];
}

TEST_F(LogReader, FixLogKeepsInvalidRowsWithEmptyCells) {
  const std::string text =
      "t_s,valid,satellites,lat_deg,lon_deg,h_m,v_east_mps,v_north_mps,v_up_mps,pdop\n"
      "1,1,7,44.23,-76.49,90,1.5,-2,0.1,1.8\n"
      "2,0,3,,,,,,,\n"
      "3,1,5,44.2301,-76.4899,91,1.4,-2.1,0,2.5\n";
  const FixLog log = read_fix_log(write("f.csv", text));
  ASSERT_EQ(log.fixes.size(), 3u);
  EXPECT_TRUE(log.fixes[0].fix.valid);
  EXPECT_NEAR(log.fixes[0].fix.position.lat_rad, units::deg_to_rad(44.23), 1e-15);
  EXPECT_EQ(log.fixes[0].fix.v_enu, Eigen::Vector3d(1.5, -2.0, 0.1));
  EXPECT_EQ(log.fixes[0].fix.pdop, 1.8);
  EXPECT_FALSE(log.fixes[1].fix.valid);
  EXPECT_EQ(log.fixes[1].fix.satellites_used, 3);
  const std::string bad = write("bad.csv",
                                "t_s,valid,lat_deg,lon_deg,h_m,v_east_mps,v_north_mps,v_up_mps\n"
                                "1,1,44,-76,90,0,0,0\n2,1,,-76,90,0,0,0\n");
  const std::string msg = error_of([&] { read_fix_log(bad); });
  EXPECT_NE(msg.find("column 'lat_deg'"), std::string::npos) << msg;
}

}  // namespace
}  // namespace sumonav::sensors
