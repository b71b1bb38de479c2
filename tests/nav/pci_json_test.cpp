#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "pci_test_support.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/nav/pci/pci_json.hpp"

namespace sumonav::pci {
namespace {

Model sample_model(Refit refit) {
  RngStream rng(91);
  const Record train = test::make_record(three_branch_system(), 2000, 1, InputKind::coloured_non_gaussian, rng);
  FitConfig c;
  c.max_lag = 12;
  c.refit = refit;
  return fit(train, c).model;
}

TEST(PciJson, RoundTripIsExact) {
  for (const Refit refit : {Refit::none, Refit::joint}) {
    const Model m = sample_model(refit);
    const std::string text = model_to_json(m);
    const Model back = model_from_json(text, "memory");
    EXPECT_EQ(model_to_json(back), text);
    RngStream rng(92);
    const Eigen::MatrixXd x = make_input(500, 1, InputKind::white_gaussian, rng);
    const Eigen::VectorXd a = predict(m, x);
    const Eigen::VectorXd b = predict(back, x);
    for (Eigen::Index i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]);
  }
}

TEST(PciJson, SaveAndLoadThroughFile) {
  const Model m = sample_model(Refit::none);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("sumonav_model_" + std::to_string(::getpid()) + ".json")).string();
  save_model(m, path);
  EXPECT_EQ(model_to_json(load_model(path)), model_to_json(m));
  std::filesystem::remove(path);
  EXPECT_THROW(load_model(path), DataError);
}

std::string error_of(const std::string& text) {
  try {
    model_from_json(text, "m.json");
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PciJson, MalformedModelsNameTheField) {
  const std::string good = model_to_json(sample_model(Refit::none));
  EXPECT_NE(error_of("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(error_of("[]").find("JSON object"), std::string::npos);
  std::string wrong_format = good;
  wrong_format.replace(wrong_format.find("sumonav-pci-model"), 17, "something-else-xx");
  EXPECT_NE(error_of(wrong_format).find("'format'"), std::string::npos);
  std::string no_lag = good;
  no_lag.replace(no_lag.find("\"max_lag\""), 9, "\"max_lxg\"");
  EXPECT_NE(error_of(no_lag).find("'max_lag'"), std::string::npos);
  std::string bad_poly = good;
  const auto pos = bad_poly.find("\"poly\": [");
  ASSERT_NE(pos, std::string::npos);
  bad_poly.insert(pos + 9, "1.0, ");
  EXPECT_NE(error_of(bad_poly).find("cascades[0].poly"), std::string::npos) << error_of(bad_poly);
}

}  // namespace
}  // namespace sumonav::pci
