// report.html rendered by headless Chromium: a screenshot that is a real PNG of some size,
// and the page's own check (its inline script sets the title to "report-ok" once every figure
// has content and a size, "report-error: ..." otherwise or on any script error).
//
// Without a chromium binary the test skips, unless SUMONAV_REQUIRE_BROWSER=1 makes it fail.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "run_command.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/results/ablation.hpp"
#include "sumonav/results/report_html.hpp"
#include "sumonav/results/run_summary.hpp"
#include "synthetic_results.hpp"
#include "temp_dir.hpp"

namespace sumonav::results {
namespace {

std::string find_browser() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const test::CommandResult r = test::shell(std::string("command -v ") + name);
    if (r.code == 0 && !r.output.empty()) return r.output.substr(0, r.output.find('\n'));
  }
  return "";
}

bool browser_required() {
  const char* v = std::getenv("SUMONAV_REQUIRE_BROWSER");
  return v != nullptr && std::string(v) == "1";
}

// Flags for a headless run that touches no network and no profile outside `profile`.
std::string browser_command(const std::string& browser, const test::TempDir& dir, const std::string& what) {
  return "timeout 120 " + browser +
         " --headless --no-sandbox --disable-gpu --disable-background-networking --disable-extensions"
         " --disable-sync --no-first-run --no-default-browser-check --mute-audio --hide-scrollbars"
         " --user-data-dir=" +
         dir.file("profile") + " --window-size=1200,3000 --virtual-time-budget=10000 " + what;
}

class ReportInBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    browser_ = find_browser();
    if (browser_.empty()) {
      if (browser_required()) FAIL() << "SUMONAV_REQUIRE_BROWSER=1 but no chromium binary is on PATH";
      GTEST_SKIP() << "sumonav-skip: chromium is not installed (scripts/bootstrap.sh installs it); set "
                      "SUMONAV_REQUIRE_BROWSER=1 to make this a failure";
    }
  }
  std::string browser_;
};

void write_report(const RunResults& r, const std::string& path) {
  write_file_atomically(path, report_html(r, summarize(r), {true}));
}

std::string title_of(const std::string& dom) {
  std::smatch m;
  return std::regex_search(dom, m, std::regex("<title>([^<]*)</title>")) ? m[1].str() : "<no title>";
}

TEST_F(ReportInBrowser, ScreenshotIsANonTrivialPng) {
  const test::TempDir dir("report-png");
  const std::string page = dir.file("report.html");
  write_report(test::synthetic_results(), page);
  const std::string png = dir.file("report.png");
  const test::CommandResult r = test::shell(browser_command(browser_, dir, "--screenshot=" + png + " file://" + page));
  ASSERT_TRUE(std::filesystem::exists(png)) << "exit " << r.code << "\n" << r.output;
  EXPECT_GT(std::filesystem::file_size(png), 50u * 1024u) << "a blank page compresses to a few KB";
  std::ifstream in(png, std::ios::binary);
  std::string signature(8, '\0');
  in.read(signature.data(), 8);
  EXPECT_EQ(signature, std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST_F(ReportInBrowser, PageCheckReportsOk) {
  const test::TempDir dir("report-dom");
  const std::string page = dir.file("report.html");
  write_report(test::synthetic_results(), page);
  const test::CommandResult r = test::shell(browser_command(browser_, dir, "--dump-dom file://" + page));
  EXPECT_EQ(title_of(r.output), "report-ok") << "exit " << r.code << "\n" << r.output.substr(0, 2000);
}

// The error-source ablation's page (results/ablation.hpp) carries the same check.
TEST_F(ReportInBrowser, AblationPageCheckReportsOk) {
  const test::TempDir dir("ablation-dom");
  RunResults none = test::synthetic_results();
  for (OutageResult& o : none.outages) test::method(o, "kf").rms_2d_m *= 0.5;
  const RunResults all = test::synthetic_results();
  const std::vector<AblationGroup> groups = {{"all", "all", "", {"a", "b"}, "groups/all"},
                                             {"none", "none", "", {}, "groups/none"},
                                             {"only-a", "only", "a", {"a"}, "groups/only-a"},
                                             {"only-b", "only", "b", {"b"}, "groups/only-b"}};
  const AblationTable t = ablation_table({"a", "b"}, groups, {&all, &none, &all, &none});
  const std::string page = dir.file("report.html");
  write_file_atomically(page, ablation_report_html(t, all.scenario, all, true));
  const test::CommandResult r = test::shell(browser_command(browser_, dir, "--dump-dom file://" + page));
  EXPECT_EQ(title_of(r.output), "report-ok") << "exit " << r.code << "\n" << r.output.substr(0, 2000);
}

TEST_F(ReportInBrowser, PageCheckCatchesAnEmptyFigure) {
  // The check itself must be able to fail: an empty <svg> inside a figure is reported.
  const test::TempDir dir("report-bad");
  const RunResults run = test::synthetic_results();
  std::string html = report_html(run, summarize(run));
  const std::string marker = "</body>";
  html.insert(html.find(marker), "<figure id=\"fig-broken\"><svg width=\"10\" height=\"10\"></svg></figure>");
  const std::string page = dir.file("report.html");
  write_file_atomically(page, html);
  const test::CommandResult r = test::shell(browser_command(browser_, dir, "--dump-dom file://" + page));
  const std::string title = title_of(r.output);
  EXPECT_EQ(title.rfind("report-error: ", 0), 0u) << title;
  EXPECT_NE(title.find("fig-broken"), std::string::npos) << title;
}

}  // namespace
}  // namespace sumonav::results
