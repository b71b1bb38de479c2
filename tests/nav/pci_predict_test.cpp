#include <gtest/gtest.h>

#include "pci_test_support.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/nav/pci/pci_model.hpp"

namespace sumonav::pci {
namespace {

void expect_streaming_equals_batch(const Model& m, const Eigen::MatrixXd& x) {
  const Eigen::VectorXd batch = predict(m, x);
  StreamingPredictor s(m);
  for (Eigen::Index n = 0; n < x.rows(); ++n) {
    const std::optional<double> y = s.push(x.row(n).transpose());
    if (n < m.max_lag) {
      EXPECT_FALSE(y.has_value()) << n;
    } else {
      ASSERT_TRUE(y.has_value()) << n;
      ASSERT_EQ(*y, batch[n - m.max_lag]) << "row " << n;  // exactly, not approximately
    }
  }
}

TEST(PciPredict, StreamingEqualsBatchExactly) {
  RngStream rng(81);
  const Record train = test::make_record(three_branch_system(), 3000, 1, InputKind::coloured_non_gaussian, rng);
  FitConfig c;
  c.max_lag = 20;
  const FitResult r = fit(train, c);
  ASSERT_GT(r.model.cascades.size(), 1u);
  RngStream rng2(82);
  expect_streaming_equals_batch(r.model, make_input(2000, 1, InputKind::coloured_non_gaussian, rng2));
}

TEST(PciPredict, StreamingEqualsBatchExactlyForMultiInputJointModel) {
  LnSystem sys;
  sys.branches.push_back({0, damped_fir(6, 1.0, 2.0, 9.0), {0.0, 1.0, 0.5}});
  sys.branches.push_back({1, damped_fir(6, 1.0, 3.0, 4.0), {0.0, 0.5, 0.0, 0.2}});
  RngStream rng(83);
  const Record train = test::make_record(sys, 3000, 2, InputKind::white_gaussian, rng);
  FitConfig c;
  c.max_lag = 8;
  c.refit = Refit::joint;
  c.linear_element = LinearElement::all_inputs;
  const FitResult r = fit(train, c);
  ASSERT_FALSE(r.model.cascades.empty());
  EXPECT_NE(r.model.constant, 0.0);
  RngStream rng2(84);
  expect_streaming_equals_batch(r.model, make_input(1500, 2, InputKind::white_gaussian, rng2));
}

TEST(PciPredict, ResetForgetsHistory) {
  RngStream rng(85);
  const Record train = test::make_record(three_branch_system(), 2000, 1, InputKind::white_gaussian, rng);
  FitConfig c;
  c.max_lag = 5;
  StreamingPredictor s(fit(train, c).model);
  Eigen::VectorXd v(1);
  v << 0.5;
  for (int i = 0; i < 6; ++i) (void)s.push(v);
  ASSERT_TRUE(s.push(v).has_value());
  s.reset();
  EXPECT_FALSE(s.push(v).has_value());
}

TEST(PciPredict, RejectsWrongShapesAndNonFiniteInput) {
  RngStream rng(86);
  const Record train = test::make_record(three_branch_system(), 2000, 1, InputKind::white_gaussian, rng);
  FitConfig c;
  c.max_lag = 5;
  const Model m = fit(train, c).model;
  EXPECT_THROW(predict(m, Eigen::MatrixXd::Zero(100, 2)), DataError);
  EXPECT_THROW(predict(m, Eigen::MatrixXd::Zero(5, 1)), DataError);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(100, 1);
  bad(50, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(predict(m, bad), DataError);
  StreamingPredictor s(m);
  EXPECT_THROW(s.push(Eigen::VectorXd::Zero(2)), DataError);
}

}  // namespace
}  // namespace sumonav::pci
