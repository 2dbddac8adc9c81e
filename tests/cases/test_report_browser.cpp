// The demo's console and report, and the reports in a real browser (issue 19). The demo prints one
// scour line per output time and ends with the report's path; its page holds the JET scour plots,
// the depth against time, the calculators' headlines linked to their reports. Then the demo's
// report and two of its calculators' reports are opened from file URLs in headless Chromium with
// the network off (tests/cases/report_browser.py drives it over the DevTools protocol). They load
// with no console error and no request off the machine, every image and SVG renders with a size,
// every link into the folder resolves; a screenshot of each page is left in the scratch folder for
// a person to look at. The driver is shown to catch each of those faults on a page made to have them.
//
// The browser: $EROSIM_BROWSER, else chromium-headless-shell or chromium on PATH (Debian's
// packages; scripts/install-deps.sh installs chromium-headless-shell). Without one the test fails
// saying so, unless EROSIM_SKIP_BROWSER_TEST=1 says this machine has none on purpose: then the
// browser part skips (the console and page checks still run).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test_util.hpp"

namespace fs = std::filesystem;
using erosim::test::q;
using erosim::test::run_erosim;
using erosim::test::slurp;

namespace {

bool executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::optional<fs::path> find_browser() {
  if (const char* b = std::getenv("EROSIM_BROWSER"); b && *b) return fs::path(b);
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  std::vector<std::string> found;
  while (std::getline(dirs, dir, ':'))
    for (const char* name : {"chromium-headless-shell", "chromium"})
      if (!dir.empty() && executable(fs::path(dir) / name)) found.push_back((fs::path(dir) / name).string());
  // the headless shell first: it is made for this
  for (const auto& f : found)
    if (fs::path(f).filename() == "chromium-headless-shell") return fs::path(f);
  if (!found.empty()) return fs::path(found.front());
  return std::nullopt;
}

}  // namespace

TEST(ReportBrowser, DemoAndCalculatorReportsRenderOfflineWithoutErrors) {
  // The demo, its JET scour shortened (a coarser mesh, 30 s): the same pages, in seconds.
  // (kept after the test: the screenshots are for a person)
  const fs::path dir = erosim::test::fresh_dir(erosim::test::process_scratch_dir("erosim_report_browser"));
  const fs::path demo = dir / "demo-output";
  const auto r = run_erosim("demo -o " + q(demo) +
                            " --set time.end_s=30 --set output.interval_s=10 --set mesh.refinement=0.5"
                            " --set output.vtk=false");
  ASSERT_EQ(r.code, 0) << r.err;

  // The console: one scour line per output time (10, 20, 30 s), no step lines, the report last.
  int progress_lines = 0;
  for (std::size_t p = 0; (p = r.err.find("scour  t = ", p)) != std::string::npos; ++p) ++progress_lines;
  EXPECT_EQ(progress_lines, 3) << r.err;
  EXPECT_EQ(r.err.find("scour step"), std::string::npos) << r.err;
  const std::string last = "report: " + (demo / "report.html").string() + "\n";
  ASSERT_GE(r.out.size(), last.size());
  EXPECT_EQ(r.out.substr(r.out.size() - last.size()), last) << r.out;

  // The demo's page: the JET scour plots, its depth against time, the calculators' headlines
  // linked to their reports, the smooth-soil limitation.
  const std::string html = slurp(demo / "report.html");
  int plots = 0;
  for (std::size_t p = 0; (p = html.find("<svg class=\"plot\"", p)) != std::string::npos; ++p) ++plots;
  EXPECT_EQ(plots, 3) << "scour against time, shear and profiles";
  EXPECT_NE(html.find("<a href=\"scour_history.csv\">scour_history.csv</a>"), std::string::npos);
  EXPECT_NE(html.find("max depth (mm)"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"calculators/stability/report.html\">"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"calculators/jet/report.html\">"), std::string::npos);
  EXPECT_NE(html.find("equilibrium depth "), std::string::npos);  // the JET interpretation's headline
  EXPECT_NE(html.find("smooth soil: the dissertation"), std::string::npos);

  const std::optional<fs::path> browser = find_browser();
  if (!browser) {
    const char* skip = std::getenv("EROSIM_SKIP_BROWSER_TEST");
    if (skip && std::string(skip) == "1")
      GTEST_SKIP()
          << "no headless browser (chromium-headless-shell or chromium) and EROSIM_SKIP_BROWSER_TEST=1: "
             "the reports are not checked in a browser";
    FAIL() << "no headless browser on PATH: install chromium-headless-shell (scripts/install-deps.sh does), "
              "point EROSIM_BROWSER at one, or set EROSIM_SKIP_BROWSER_TEST=1 to skip this test";
  }
  ASSERT_TRUE(executable("/usr/bin/python3")) << "the browser driver runs on /usr/bin/python3";

  const fs::path shots = dir / "screenshots";
  const fs::path log = dir / "browser.txt";
  const std::string driver = "/usr/bin/python3 " +
                             q(std::string(EROSIM_SOURCE_DIR) + "/tests/cases/report_browser.py") +
                             " --browser " + q(*browser) + " --screenshots " + q(shots);
  std::string cmd = driver;
  // (appended piecewise: GCC 12 warns falsely, -Wrestrict, on " " + std::string)
  for (const char* page :
       {"report.html", "calculators/stability/report.html", "calculators/jet/report.html"}) {
    cmd += ' ';
    cmd += q(demo / page);
  }
  cmd += " >";
  cmd += q(log);
  cmd += " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string out = slurp(log);
  ASSERT_TRUE(WIFEXITED(status)) << out;
  EXPECT_EQ(WEXITSTATUS(status), 0) << out;
  // each page counted its plots and its CSV links (the driver prints them), and left its screenshot
  EXPECT_NE(out.find("demo-output/report.html: {"), std::string::npos) << out;
  EXPECT_EQ(out.find("\"svgs\": 0"), std::string::npos) << out;
  EXPECT_EQ(out.find("\"csv_links\": 0"), std::string::npos) << out;
  for (const char* png : {"demo-output_report.png", "stability_report.png", "jet_report.png"})
    EXPECT_GT(fs::exists(shots / png) ? fs::file_size(shots / png) : 0u, 10000u) << shots / png;
  std::cout << "screenshots of the reports: " << shots.string() << "\n";

  // The driver itself catches what it checks for: a page with each fault fails with each named.
  const fs::path bad = dir / "bad";
  fs::create_directories(bad);
  erosim::test::write_file(bad / "report.html",
                           "<!DOCTYPE html><html><body><img src=\"https://example.com/x.png\">"
                           "<img src=\"missing.png\"><svg width=\"0\" height=\"0\"><rect/></svg>"
                           "<a href=\"nothere.csv\">csv</a><a href=\"#nope\">x</a>"
                           "<script>console.error('boom')</script></body></html>");
  std::string bad_cmd = driver;
  bad_cmd += ' ';
  bad_cmd += q(bad / "report.html");
  bad_cmd += " >";
  bad_cmd += q(dir / "bad.txt");
  bad_cmd += " 2>&1";
  const int bad_status = std::system(bad_cmd.c_str());
  const std::string said = slurp(dir / "bad.txt");
  EXPECT_TRUE(WIFEXITED(bad_status) && WEXITSTATUS(bad_status) == 1) << said;
  for (const char* fault :
       {"asked the network for https://example.com/x.png", "console error: boom", "image not rendered",
        "SVG not rendered", "#nope names no element", "nothere.csv"})
    EXPECT_NE(said.find(fault), std::string::npos) << fault << "\n" << said;
}
