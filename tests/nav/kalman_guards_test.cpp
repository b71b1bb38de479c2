// Input guards of the Kalman filter core: non-finite input and lost positive definiteness
// throw and leave the filter untouched (nav/include/sumonav/nav/kalman.hpp).

#include "kalman_test_common.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "sumonav/core/errors.hpp"
#include "sumonav/nav/kalman.hpp"
#include "sumonav/nav/kalman_discretisation_expm.hpp"

namespace sumonav::nav {
namespace {

using test::Mat2;
using test::Row2;
using test::Vec2;

template <typename F>
std::string data_error(F&& f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  return "no DataError";
}

TEST(KalmanGuards, NonFiniteInputsThrowDataErrorAndLeaveTheFilterUntouched) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ErrorStateKf<2> kf(Mat2::Identity());
  const Mat2 p = kf.P();
  const GateConfig g = GateConfig::disabled();
  std::string m = data_error([&] { (void)kf.update_scalar(Row2(1, 0), nan, 1.0, g, "gnss_pos"); });
  EXPECT_NE(m.find("gnss_pos"), std::string::npos) << m;
  EXPECT_NE(m.find("innovation"), std::string::npos) << m;
  m = data_error([&] { (void)kf.update_scalar(Row2(inf, 0), 1.0, 1.0, g, "z"); });
  EXPECT_NE(m.find("h(0, 0)"), std::string::npos) << m;
  m = data_error([&] { (void)kf.update_scalar(Row2(1, 0), 1.0, nan, g, "z"); });
  EXPECT_NE(m.find("r is not finite"), std::string::npos) << m;
  m = data_error([&] { (void)kf.update_scalar(Row2(1, 0), 1.0, -1.0, g, "z"); });
  EXPECT_NE(m.find("r must be > 0"), std::string::npos) << m;
  m = data_error([&] { (void)kf.update<2>(Mat2::Identity(), Vec2(0, nan), Mat2::Identity(), g, "pv"); });
  EXPECT_NE(m.find("innovation(1, 0)"), std::string::npos) << m;
  Mat2 bad = Mat2::Identity();
  bad(1, 0) = nan;
  m = data_error([&] { kf.predict(bad, Mat2::Identity()); });
  EXPECT_NE(m.find("phi(1, 0)"), std::string::npos) << m;
  m = data_error([&] { kf.predict(Mat2::Identity(), bad); });
  EXPECT_NE(m.find("qd(1, 0)"), std::string::npos) << m;
  m = data_error([&] { (void)discretize_van_loan<2>(bad, Mat2::Identity(), 0.1); });
  EXPECT_NE(m.find("F(1, 0)"), std::string::npos) << m;
  m = data_error([&] { (void)discretize_first_order<2>(Mat2::Identity(), Mat2::Identity(), nan, false); });
  EXPECT_NE(m.find("dt"), std::string::npos) << m;
  EXPECT_THROW(ErrorStateKf<2>{bad}, DataError);
  EXPECT_EQ(kf.P(), p);
  EXPECT_EQ(kf.x(), Vec2::Zero());
}

TEST(KalmanGuards, LossOfPositiveDefinitenessThrowsAndIsNeverRepaired) {
  ErrorStateKf<2> kf(Mat2::Identity());
  Mat2 qd = Mat2::Zero();
  qd(1, 1) = -2.0;  // drives P(1, 1) to -1
  try {
    kf.predict(Mat2::Identity(), qd);
    ADD_FAILURE() << "no FilterError";
  } catch (const FilterError& e) {
    EXPECT_NE(std::string(e.what()).find("P(1, 1) = -1"), std::string::npos) << e.what();
  }
  EXPECT_EQ(kf.P(), Mat2::Identity());  // untouched: neither repaired nor half-updated
  // Positive diagonal but indefinite (eigenvalues 3 and -1): only the Cholesky check sees it.
  const Mat2 coupling = (Mat2() << 0.0, 2.0, 2.0, 0.0).finished();
  ErrorStateKf<2> diag_only(Mat2::Identity());
  EXPECT_NO_THROW(diag_only.predict(Mat2::Identity(), coupling));
  ErrorStateKf<2> chol(Mat2::Identity());
  chol.set_covariance_check(CovarianceCheck::cholesky);
  EXPECT_THROW(chol.predict(Mat2::Identity(), coupling), FilterError);
  EXPECT_EQ(chol.P(), Mat2::Identity());
  EXPECT_THROW(ErrorStateKf<2>(Mat2::Zero()), FilterError);
  EXPECT_THROW(ErrorStateKf<2>((Mat2() << 1.0, 0.5, 0.4, 1.0).finished()), FilterError);
}

}  // namespace
}  // namespace sumonav::nav
