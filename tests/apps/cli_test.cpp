// The sumonav binary end to end: exit codes, messages and files, as a user sees them.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/nav/pci/pci_json.hpp"

namespace sumonav {
namespace {

namespace fs = std::filesystem;

using test::CommandResult;

CommandResult run(const std::string& args) { return test::sumonav(args); }

// --version is project(VERSION) of the top-level CMakeLists.txt, handed to this test by CMake.
TEST(CliVersion, IsTheProjectVersion) {
  const CommandResult r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.output, std::string("sumonav ") + SUMONAV_PROJECT_VERSION + "\n");
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sumonav_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(path(name)) << content;
    return path(name);
  }
  // A record of y = x(n) + 0.5 x(n-1)^2 with white input, plus a text column the fit ignores.
  std::string record(const std::string& name, int rows) const {
    RngStream rng(5);
    std::string text = "t,note,x,y\n";
    double prev = 0.0;
    for (int n = 0; n < rows; ++n) {
      const double x = rng.normal();
      text += std::to_string(n) + ",ok," + format_number(x) + "," + format_number(x + 0.5 * prev * prev) + "\n";
      prev = x;
    }
    return write(name, text);
  }
  fs::path dir_;
};

TEST_F(Cli, HelpAndUsage) {
  CommandResult r = run("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("pci fit"), std::string::npos);
  EXPECT_EQ(run("pci fit --help").code, 0);
  EXPECT_EQ(run("pci predict --help").code, 0);
  EXPECT_EQ(run("demo --help").code, 0);
  r = run("");
  EXPECT_EQ(r.code, 2);
  r = run("frobnicate");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown command 'frobnicate'"), std::string::npos) << r.output;
  r = run("pci fit --data x.csv --bogus 3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bogus"), std::string::npos) << r.output;
  r = run("pci fit --data x.csv --input x --output y");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("missing required option --model"), std::string::npos) << r.output;
}

TEST_F(Cli, FitThenPredictRoundTrip) {
  const std::string data = record("rec.csv", 3000);
  const std::string model = path("m.json");
  CommandResult r =
      run("pci fit --data " + data + " --input x --output y --memory 4 --degree 2 --refit joint --model " + model);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("cascades accepted"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(model));
  const std::string pred = path("pred.csv");
  r = run("pci predict --model " + model + " --data " + data + " --rows 100:600 --out " + pred);
  ASSERT_EQ(r.code, 0) << r.output;
  const CsvFile p = CsvFile::read(pred);
  ASSERT_EQ(p.columns(), (std::vector<std::string>{"row", "x", "y_hat"}));
  EXPECT_EQ(p.rows(), 500u - 4u);
  const Eigen::MatrixXd v = p.numeric({"row", "y_hat"}, p.all_rows());
  EXPECT_EQ(v(0, 0), 104.0);
  // The CSV holds exactly what the library computes with the saved model.
  const CsvFile src = CsvFile::read(data);
  const Eigen::VectorXd lib = pci::predict(pci::load_model(model), src.numeric({"x"}, {100, 600}));
  ASSERT_EQ(lib.size(), v.rows());
  for (Eigen::Index i = 0; i < lib.size(); ++i) ASSERT_EQ(lib[i], v(i, 1)) << "row " << i;
  // The system is inside the model class: predictions follow the truth.
  const Eigen::MatrixXd y = src.numeric({"y"}, {104, 600});
  EXPECT_LT((y.col(0) - v.col(1)).norm() / y.col(0).norm(), 1e-2);
}

TEST_F(Cli, FitJsonReportListsCandidates) {
  const std::string data = record("rec.csv", 1000);
  const CommandResult r =
      run("pci fit --data " + data + " --input x --output y --memory 3 --model " + path("m.json") + " --json");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"candidates\""), std::string::npos);
  EXPECT_NE(r.output.find("\"vaf_pct\""), std::string::npos);
}

TEST_F(Cli, BadInputExitsTwoWithPreciseMessageAndWritesNothing) {
  const std::string data = record("rec.csv", 200);
  const std::string model = path("m.json");
  struct Case {
    std::string args;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"--data " + path("missing.csv") + " --input x --output y", "cannot open file"},
      {"--data " + data + " --input speed --output y", "available columns: t, note, x, y"},
      {"--data " + data + " --input note --output y", "'ok' is not a number"},
      {"--data " + data + " --input x --output y --memory 250", "too few rows"},
      {"--data " + data + " --input x --output y --memory 10 --rows 0:14 --degree 5", "D = 5"},
      {"--data " + data + " --input x --output y --rows 50:50", "is empty"},
      {"--data " + data + " --input x --output y --rows 0:900", "past the last data row"},
      {"--data " + data + " --input x --output y --degree 0", "--degree"},
      {"--data " + data + " --input x --output y --order 4", "--order"},
      {"--data " + data + " --input x --output y --memory abc", "expected an integer"},
      {"--data " + data + " --input x --output y --acceptance loose", "unknown acceptance"},
      {"--data " + write("nan.csv", "x,y\n1,2\nnan,3\n") + " --input x --output y",
       "data row 1 (line 3), column 'x': 'nan' is not a finite number"},
      {"--data " + write("const.csv", "x,y\n1,2\n1,3\n1,4\n1,5\n") + " --input x --output y --memory 1 --degree 1",
       "constant"},
      {"--data " + write("zero.csv", "x,y\n1,0\n2,0\n3,0\n4,0\n") + " --input x --output y --memory 1 --degree 1",
       "identically zero"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run("pci fit " + c.args + " --model " + model);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(model)) << c.args;
  }
  const CommandResult r = run("pci fit --data " + data + " --input x --output y --model /nonexistent-dir/m.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
}

TEST_F(Cli, PredictRejectsBadModelAndShortRange) {
  const std::string data = record("rec.csv", 300);
  const std::string out = path("p.csv");
  CommandResult r =
      run("pci predict --model " + write("bad.json", "{\"format\": 3}") + " --data " + data + " --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("'format'"), std::string::npos) << r.output;
  const std::string model = path("m.json");
  ASSERT_EQ(run("pci fit --data " + data + " --input x --output y --memory 6 --model " + model).code, 0);
  r = run("pci predict --model " + model + " --data " + data + " --rows 0:5 --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("needs at least 7"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, DemoWritesCompleteFolder) {
  const std::string out = path("demo");
  const CommandResult r = run("demo --samples 3000 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("validation NMSE"), std::string::npos);
  for (const char* f : {"train.csv", "validation.csv", "model_paper.json", "model_joint.json", "report_paper.json",
                        "report_joint.json", "validation_predictions.csv"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  }
  // An existing non-empty folder is refused, and left as it was.
  const CommandResult again = run("demo --samples 3000 --out " + out);
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("not empty"), std::string::npos) << again.output;
}

}  // namespace
}  // namespace sumonav
