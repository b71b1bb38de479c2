// Input guards of the Kalman filter core: non-finite input and lost positive definiteness
// throw and leave the filter untouched (nav/include/sumonav/nav/kalman.hpp).

#include "kalman_test_common.hpp"

#include <gtest/gtest.h>

#include <cmath>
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

// The one-sum finiteness test agrees with an entry-by-entry std::isfinite wherever the bad
// entry sits, whatever its kind, beside entries at the ends of the double range (whose sum
// overflows, but not their products with 0), and names the entry through require_finite.
TEST(KalmanGuards, TheWholeMatrixFinitenessTestFindsEveryNonFiniteEntry) {
  using Mat10 = Eigen::Matrix<double, 10, 10>;
  const double big = std::numeric_limits<double>::max();
  Mat10 m;
  for (int k = 0; k < 100; ++k) m(k % 10, k / 10) = (k % 3 == 0 ? big : k % 3 == 1 ? -5e-324 : 0.5 * big);
  EXPECT_TRUE(detail::all_finite(m));
  EXPECT_FALSE(std::isfinite(m.sum()));  // the entries' own sum overflows
  EXPECT_TRUE(detail::all_finite(Eigen::Matrix<double, 0, 0>()));
  for (const double bad : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN()}) {
    for (int k = 0; k < 100; ++k) {
      Mat10 b = m;
      b(k % 10, k / 10) = bad;
      ASSERT_FALSE(detail::all_finite(b)) << "entry " << k << " = " << bad;
      const std::string msg = data_error([&] { detail::require_finite(b, "phi", "here"); });
      ASSERT_NE(msg.find("phi(" + std::to_string(k % 10) + ", " + std::to_string(k / 10) + ")"), std::string::npos)
          << msg;
    }
  }
  Eigen::Matrix<double, 1, 7> row = Eigen::Matrix<double, 1, 7>::Constant(1.0);
  row(6) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(detail::all_finite(row));
  EXPECT_TRUE(detail::all_finite(row.head<6>()));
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

// A predict whose diagonal stays finite and positive while an off-diagonal entry overflows:
// phi = diag(1e150, 1e160) on P = [1e-300 1e10; 1e10 1e-320] gives P(0, 0) = P(1, 1) = 1 and
// P(1, 0) = 1e170 * 1e150 = inf, which only the whole-matrix test after the diagonal sees.
TEST(KalmanGuards, AnOverflowingOffDiagonalCovarianceEntryIsNamed) {
  const Mat2 p0 = (Mat2() << 1e-300, 1e10, 1e10, 1e-320).finished();
  ErrorStateKf<2> kf(p0);
  const Mat2 phi = (Mat2() << 1e150, 0.0, 0.0, 1e160).finished();
  try {
    kf.predict(phi, Mat2::Zero());
    ADD_FAILURE() << "no FilterError";
  } catch (const FilterError& e) {
    EXPECT_NE(std::string(e.what()).find("covariance not finite after predict: P(1, 0) = inf"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(kf.P(), p0);
}

}  // namespace
}  // namespace sumonav::nav
