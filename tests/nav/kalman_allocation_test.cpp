// The Kalman filter core's hot path (predict, update, discretise) never allocates
// (nav/include/sumonav/nav/kalman.hpp, kalman_discretisation_expm.hpp).

#include "kalman_test_common.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include "sumonav/nav/kalman.hpp"
#include "sumonav/nav/kalman_discretisation_expm.hpp"

// GCC's -Wmismatched-new-delete cannot see that these replacements pair malloc with free.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++kf_test::new_calls;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace sumonav::nav {
namespace {

using kf_test::eigen_assert_failures;
using kf_test::new_calls;
using test::Mat13;
using test::model13;

TEST(KalmanAllocation, PredictUpdateAndDiscretizeNeverAllocate) {
  Mat13 f, qc;
  model13(f, qc);
  ErrorStateKf<13> kf(Mat13::Identity());
  UpdateRecordRing<64> ring;
  ring.reserve(64);  // a ring grows to what it holds; reserved, it records without allocating
  kf.set_sink(&ring);
  const GateConfig gate1 = GateConfig::chi_square(0.999, 1);
  const GateConfig gate3 = GateConfig::chi_square(0.999, 3);
  Eigen::Matrix<double, 1, 13> h = Eigen::Matrix<double, 1, 13>::Zero();
  h(0) = 1.0;
  h(6) = 1.0;
  Eigen::Matrix<double, 3, 13> h3 = Eigen::Matrix<double, 3, 13>::Zero();
  h3(0, 0) = h3(1, 1) = h3(2, 2) = 1.0;
  const Eigen::Matrix<double, 3, 3> r3 = Eigen::Matrix<double, 3, 3>::Identity();

  // The detectors work: a dynamic Eigen matrix and a std::vector are both seen.
  Eigen::internal::set_is_malloc_allowed(false);
  const int eigen_before_probe = eigen_assert_failures;
  const std::size_t new_before_probe = new_calls;
  {
    Eigen::MatrixXd dyn(13, 13);
    dyn.setZero();
    std::vector<double> v(3);
    EXPECT_EQ(v.size(), 3U);
  }
  EXPECT_GT(eigen_assert_failures, eigen_before_probe);
  EXPECT_GT(new_calls, new_before_probe);

  const int eigen_before = eigen_assert_failures;
  const std::size_t new_before = new_calls;
  double sink = 0.0;
  for (int k = 0; k < 20; ++k) {
    const Discrete<13> vl = discretize_van_loan<13>(f, qc, 0.1);
    const Discrete<13> fo = discretize_first_order<13>(f, qc, 0.1, true);
    const TaylorDiscrete<13> ty = discretize_taylor<13>(f, qc, 0.1, 3);
    sink += fo.qd(0, 0) + ty.qd(0, 0);
    kf.predict(vl);
    const UpdateRecord a = kf.update_scalar(h, 0.5, 2.0, gate1, "pr", k);
    const UpdateRecord b = kf.update<3>(h3, Eigen::Matrix<double, 3, 1>::Constant(0.1), r3, gate3, "pos");
    sink += a.nis + b.nis;
    sink += kf.take_error()(0);
  }
  const int eigen_after = eigen_assert_failures;
  const std::size_t new_after = new_calls;
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(eigen_after, eigen_before);
  EXPECT_EQ(new_after, new_before);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(ring.total(), 40U);
}

}  // namespace
}  // namespace sumonav::nav
