#include <gtest/gtest.h>

#include <limits>

#include "pci_test_support.hpp"
#include "sumonav/core/errors.hpp"

namespace sumonav::pci {
namespace {

std::string data_error(const Record& r, const FitConfig& c) {
  try {
    (void)fit(r, c);
  } catch (const DataError& e) {
    return e.what();
  }
  return "no DataError";
}

Record noise_record(Eigen::Index rows) {
  RngStream rng(101);
  Record r;
  r.x = make_input(rows, 1, InputKind::white_gaussian, rng);
  r.y = make_input(rows, 1, InputKind::white_gaussian, rng).col(0);
  r.input_names = {"gyro_z"};
  r.output_name = "az_err";
  return r;
}

TEST(PciErrors, ConstantInputIsRejected) {
  Record r = noise_record(500);
  r.x.setConstant(2.5);
  const std::string msg = data_error(r, FitConfig{});
  EXPECT_NE(msg.find("'gyro_z'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("constant"), std::string::npos) << msg;
}

TEST(PciErrors, ZeroOutputIsRejected) {
  Record r = noise_record(500);
  r.y.setZero();
  const std::string msg = data_error(r, FitConfig{});
  EXPECT_NE(msg.find("identically zero"), std::string::npos) << msg;
}

TEST(PciErrors, TooShortRecordAndTooLargeDegreeAreRejected) {
  FitConfig c;
  c.max_lag = 20;
  std::string msg = data_error(noise_record(21), c);
  EXPECT_NE(msg.find("too few rows"), std::string::npos) << msg;
  c.degree = 5;
  msg = data_error(noise_record(24), c);  // T - R = 3 < D
  EXPECT_NE(msg.find("D = 5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("T - R = 3"), std::string::npos) << msg;
}

TEST(PciErrors, NonFiniteValuesAreRejectedWithTheirRow) {
  Record r = noise_record(500);
  r.x(123, 0) = std::numeric_limits<double>::infinity();
  std::string msg = data_error(r, FitConfig{});
  EXPECT_NE(msg.find("row 123"), std::string::npos) << msg;
  r = noise_record(500);
  r.y(7) = std::numeric_limits<double>::quiet_NaN();
  msg = data_error(r, FitConfig{});
  EXPECT_NE(msg.find("row 7"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'az_err'"), std::string::npos) << msg;
}

TEST(PciErrors, InvalidConfigIsAConfigError) {
  const Record r = noise_record(500);
  FitConfig c;
  c.max_order = 4;
  EXPECT_THROW((void)fit(r, c), ConfigError);
  c = FitConfig{};
  c.degree = 0;
  EXPECT_THROW((void)fit(r, c), ConfigError);
  c = FitConfig{};
  c.alpha = 1.5;
  EXPECT_THROW((void)fit(r, c), ConfigError);
  c = FitConfig{};
  c.max_lag = -1;
  EXPECT_THROW((void)fit(r, c), ConfigError);
}

TEST(PciErrors, MismatchedRecordIsRejected) {
  Record r = noise_record(500);
  r.y.conservativeResize(400);
  EXPECT_NE(data_error(r, FitConfig{}).find("output has 400"), std::string::npos);
  r = noise_record(500);
  r.input_names = {"a", "b"};
  EXPECT_NE(data_error(r, FitConfig{}).find("2 input names"), std::string::npos);
}

}  // namespace
}  // namespace sumonav::pci
