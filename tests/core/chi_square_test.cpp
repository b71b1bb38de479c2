#include "sumonav/core/chi_square.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace sumonav {
namespace {

// Reference values: standard chi-square tables (Abramowitz & Stegun 26.4), to the digits shown.
TEST(ChiSquare, QuantilesMatchTables) {
  EXPECT_NEAR(chi_square_quantile_upper(0.05, 1), 3.841458820694124, 1e-9);
  EXPECT_NEAR(chi_square_quantile_upper(0.05, 10), 18.307038053275146, 1e-8);
  EXPECT_NEAR(chi_square_quantile_upper(0.01, 2), 9.210340371976184, 1e-8);
  EXPECT_NEAR(chi_square_quantile_upper(0.001, 6), 22.457744484825323, 1e-8);
  EXPECT_NEAR(chi_square_quantile_upper(0.5, 100), 99.33412923, 1e-6);
}

TEST(ChiSquare, SurvivalMatchesClosedForms) {
  // dof 2: sf(x) = exp(-x/2); dof 1 at x = 4: P(|Z| > 2) = 0.04550026389635842.
  EXPECT_NEAR(chi_square_sf(3.0, 2), std::exp(-1.5), 1e-14);
  EXPECT_NEAR(chi_square_sf(4.0, 1), 0.04550026389635842, 1e-13);
  EXPECT_EQ(chi_square_sf(0.0, 5), 1.0);
  EXPECT_NEAR(regularized_gamma_q(1.0, 2.0), std::exp(-2.0), 1e-14);
}

TEST(ChiSquare, RejectsBadArguments) {
  EXPECT_THROW(chi_square_quantile_upper(0.0, 3), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile_upper(1.0, 3), std::invalid_argument);
  EXPECT_THROW(chi_square_quantile_upper(0.1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace sumonav
