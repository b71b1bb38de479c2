#include "sumonav/core/csv.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "sumonav/core/errors.hpp"

namespace sumonav {
namespace {

class CsvTest : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& content) {
    const std::string path =
        (std::filesystem::temp_directory_path() / ("sumonav_csv_" + std::to_string(::getpid()) + "_" + name)).string();
    std::ofstream(path) << content;
    paths_.push_back(path);
    return path;
  }
  void TearDown() override {
    for (const auto& p : paths_) std::filesystem::remove(p);
  }
  static std::string message_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const DataError& e) {
      return e.what();
    }
    return "no DataError";
  }
  std::vector<std::string> paths_;
};

TEST_F(CsvTest, ReadsSelectedColumnsAndRows) {
  const CsvFile f = CsvFile::read(write("ok.csv", "t, a ,b\r\n0,1.5,x\n1,-2e3,y\n\n2,3,z\n"));
  EXPECT_EQ(f.rows(), 3u);
  ASSERT_EQ(f.columns().size(), 3u);
  EXPECT_EQ(f.columns()[1], "a");
  const Eigen::MatrixXd m = f.numeric({"a", "t"}, {1, 3});
  ASSERT_EQ(m.rows(), 2);
  EXPECT_EQ(m(0, 0), -2000.0);
  EXPECT_EQ(m(1, 0), 3.0);
  EXPECT_EQ(m(1, 1), 2.0);
}

// A spreadsheet's UTF-8 byte order mark is not part of the first column's name (the bug: an
// invisible mismatch, "no column 't_s'; available columns: t_s, ..."). Only at the file's start.
TEST_F(CsvTest, SkipsAUtf8ByteOrderMarkAtTheStart) {
  const CsvFile f = CsvFile::read(write("bom.csv", "\xEF\xBB\xBFt_s,a\n0,1\n1,2\n"));
  ASSERT_EQ(f.columns().size(), 2u);
  EXPECT_EQ(f.columns()[0], "t_s");
  EXPECT_EQ(f.numeric({"t_s"}, f.all_rows())(1, 0), 1.0);
  const CsvFile later = CsvFile::read(write("bom2.csv",
                                            "t_s,a\n\xEF\xBB\xBF"
                                            "0,1\n"));
  EXPECT_NE(message_of([&] { later.numeric({"t_s"}, later.all_rows()); }).find("is not a number"), std::string::npos);
}

TEST_F(CsvTest, NamesRowAndColumnOfNonNumericCell) {
  const CsvFile f = CsvFile::read(write("bad.csv", "a,b\n1,2\n3,abc\n"));
  const std::string msg = message_of([&] { f.numeric({"a", "b"}, f.all_rows()); });
  EXPECT_NE(msg.find("data row 1 (line 3)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("column 'b'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'abc' is not a number"), std::string::npos) << msg;
}

TEST_F(CsvTest, RejectsNanInfAndEmptyCells) {
  const CsvFile f = CsvFile::read(write("nan.csv", "a,b,c\n1,nan,\n2,inf,1\n"));
  EXPECT_NE(message_of([&] { f.numeric({"b"}, {0, 1}); }).find("not a finite number"), std::string::npos);
  EXPECT_NE(message_of([&] { f.numeric({"b"}, {1, 2}); }).find("not a finite number"), std::string::npos);
  EXPECT_NE(message_of([&] { f.numeric({"c"}, {0, 1}); }).find("empty"), std::string::npos);
}

TEST_F(CsvTest, UnknownColumnListsAvailableOnes) {
  const CsvFile f = CsvFile::read(write("cols.csv", "speed,gyro_z\n1,2\n"));
  const std::string msg = message_of([&] { f.column_index("gyro"); });
  EXPECT_NE(msg.find("no column 'gyro'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("available columns: speed, gyro_z"), std::string::npos) << msg;
}

TEST_F(CsvTest, RejectsStructuralProblems) {
  EXPECT_THROW(CsvFile::read("/nonexistent/sumonav.csv"), DataError);
  EXPECT_THROW(CsvFile::read(write("empty.csv", "")), DataError);
  EXPECT_THROW(CsvFile::read(write("dup.csv", "a,a\n1,2\n")), DataError);
  EXPECT_THROW(CsvFile::read(write("blankhdr.csv", "a,,c\n1,2,3\n")), DataError);
  const std::string msg = message_of([&] { CsvFile::read(write("ragged.csv", "a,b\n1,2\n3\n")); });
  EXPECT_NE(msg.find("line 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("has 1 cells, the header has 2"), std::string::npos) << msg;
}

TEST_F(CsvTest, RangesAreChecked) {
  const CsvFile f = CsvFile::read(write("range.csv", "a\n1\n2\n"));
  EXPECT_THROW(f.check_range({1, 1}), DataError);
  EXPECT_THROW(f.check_range({0, 3}), DataError);
  EXPECT_NO_THROW(f.check_range({0, 2}));
}

TEST(FormatNumber, RoundTripsExactly) {
  for (const double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 0.0}) {
    EXPECT_EQ(std::stod(format_number(v)), v);
  }
  EXPECT_EQ(format_number(0.1), "0.1");
}

// RFC 4180: quote a field holding a comma, a quote or a line break, doubling its quotes.
TEST(CsvQuoted, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csv_quoted("edge_1"), "edge_1");
  EXPECT_EQ(csv_quoted(""), "");
  EXPECT_EQ(csv_quoted("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_quoted("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_quoted("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_quoted("cr\r"), "\"cr\r\"");
}

// What csv_quoted writes, split_csv_line reads back (outages.csv quotes vehicle ids and the
// PCI's reasons).
TEST(CsvQuoted, SplitReadsQuotedCellsBack) {
  const std::vector<std::string> texts = {"plain", "a,b", "say \"hi\"", "", "x, \"y\", z"};
  std::string line;
  for (const std::string& t : texts) line += (line.empty() ? "" : ",") + csv_quoted(t);
  EXPECT_EQ(split_csv_line(line), texts);
  EXPECT_EQ(split_csv_line(" \"a,b\" , c\r"), (std::vector<std::string>{"a,b", "c"}));
}

TEST(ParseNumber, WholeTextFiniteOnly) {
  EXPECT_EQ(parse_finite_number("25"), 25.0);
  EXPECT_EQ(parse_finite_number("-1.5e3"), -1500.0);
  EXPECT_EQ(parse_finite_number("0.1"), 0.1);
  for (const char* bad : {"", " 1", "1 ", "1x", "nan", "inf", "-inf", "1e999", "+1", "0x10", ","}) {
    EXPECT_FALSE(parse_finite_number(bad).has_value()) << "'" << bad << "'";
  }
  EXPECT_EQ(parse_integer("-42"), -42);
  EXPECT_EQ(parse_integer("9223372036854775807"), 9223372036854775807LL);
  for (const char* bad : {"", "1.0", "9223372036854775808", "12a", " 3"}) {
    EXPECT_FALSE(parse_integer(bad).has_value()) << "'" << bad << "'";
  }
}

}  // namespace
}  // namespace sumonav
