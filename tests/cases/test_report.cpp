// report.html (issue 19) end to end through the executable: a calculator's report holds its
// verdicts, its plots inline, its tables linked to files that exist, its data file with the
// checksum `sha256sum` gives, and no script and no address off the machine; `erosim report`
// writes it again; a failed run and an unfinished folder have none; a sweep's report links each
// row to the row's own report.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include "cli_test_util.hpp"
#include "erosim/core/json.hpp"

namespace fs = std::filesystem;
using erosim::test::q;
using erosim::test::run_erosim;
using erosim::test::slurp;
using erosim::test::test_scratch_dir;
using erosim::test::write_file;

namespace {

const std::string kSource = EROSIM_SOURCE_DIR;

/// The targets of the page's href and src attributes.
std::vector<std::string> links_of(const std::string& html) {
  std::vector<std::string> out;
  static const std::regex attr(R"re(\b(?:href|src)="([^"]*)")re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), attr); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

/// `sha256sum FILE`'s hash (an independent implementation), "" when it cannot run.
std::string sha256sum(const fs::path& file) {
  const std::string cmd = "sha256sum " + q(file);
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "";
  char buf[128] = {};
  const std::size_t n = fread(buf, 1, 64, p);
  pclose(p);
  return std::string(buf, n);
}

/// Every link of the page is either a #fragment naming an id of the page or a file of its folder.
void expect_links_resolve(const fs::path& dir, const std::string& html) {
  for (const auto& l : links_of(html)) {
    EXPECT_EQ(l.find("://"), std::string::npos) << "an address off the machine: " << l;
    if (l.empty()) continue;
    if (l[0] == '#') {
      EXPECT_NE(html.find("id=\"" + l.substr(1) + "\""), std::string::npos) << l;
      continue;
    }
    EXPECT_TRUE(fs::exists(dir / l)) << dir / l;
  }
}

}  // namespace

TEST(Report, CalculatorPageIsSelfContainedWithVerdictsPlotsTablesAndChecksums) {
  const fs::path dir = test_scratch_dir("erosim_report_calc");
  const fs::path out = dir / "stability";
  const auto r = run_erosim("run " + q(kSource + "/cases/gsd/stability_G1S3.toml") + " -o " + q(out));
  ASSERT_EQ(r.code, 0) << r.err;
  // the console ends with the headline and the report's path
  EXPECT_NE(r.out.find("Kezdi (1979)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("report: " + (out / "report.html").string() + "\n"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(out / "report.html"));
  const std::string html = slurp(out / "report.html");

  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);  // the style is inline
  EXPECT_NE(html.find("<style>"), std::string::npos);
  // the verdicts of the six criteria (Table 5-6's G1S3: Kezdi says unstable, Istomina stable)
  EXPECT_NE(html.find("Kezdi (1979):<b>unstable</b>"), std::string::npos);
  EXPECT_NE(html.find("Istomina (1957):<b>stable</b>"), std::string::npos);
  // every plot inline, none as a file the page would need
  const std::regex plot("<svg class=\"plot\"");
  const auto svgs =
      std::distance(std::sregex_iterator(html.begin(), html.end(), plot), std::sregex_iterator());
  EXPECT_EQ(svgs, 3);  // grain size, Kezdi, Kenney & Lau
  EXPECT_EQ(html.find("<img"), std::string::npos);
  // the key table with its link, and every link resolves in the folder
  EXPECT_NE(html.find("<a href=\"criteria.csv\">criteria.csv</a>"), std::string::npos);
  expect_links_resolve(out, html);
  // the data file by name with the checksum sha256sum gives
  const std::string sum = sha256sum(kSource + "/cases/gsd/G1S3.csv");
  ASSERT_EQ(sum.size(), 64u);
  EXPECT_NE(html.find(sum), std::string::npos);
  // the provenance in summary.json: the command line, the data files
  const auto s = erosim::core::Json::parse(slurp(out / "summary.json"));
  ASSERT_NE(s.find("provenance.command_line"), nullptr);
  EXPECT_NE(s.find("provenance.command_line")->as_string().find("stability_G1S3.toml"), std::string::npos);
  EXPECT_NE(html.find("stability_G1S3.toml"), std::string::npos);
  EXPECT_NE(html.find("id=\"provenance\""), std::string::npos);
}

TEST(Report, ReportCommandWritesItAgainAndNeedsAFinishedRun) {
  const fs::path dir = test_scratch_dir("erosim_report_again");
  const fs::path out = dir / "critical";
  ASSERT_EQ(run_erosim("run " + q(kSource + "/cases/critical/sand_2mm.toml") + " -o " + q(out)).code, 0);
  const std::string first = slurp(out / "report.html");
  fs::remove(out / "report.html");
  const auto r = run_erosim("report " + q(out));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "report: " + (out / "report.html").string() + "\n");
  EXPECT_EQ(slurp(out / "report.html"), first);  // from the same folder, the same page

  // no summary.json: no report (exit 2, saying why)
  fs::create_directories(dir / "empty");
  const auto e = run_erosim("report " + q(dir / "empty"));
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find("no summary.json"), std::string::npos) << e.err;
  EXPECT_FALSE(fs::exists(dir / "empty" / "report.html"));
}

TEST(Report, AFailedRunLeavesNoReport) {
  const fs::path dir = test_scratch_dir("erosim_report_failed");
  const fs::path out = dir / "run";
  ASSERT_EQ(run_erosim("run " + q(kSource + "/cases/critical/sand_2mm.toml") + " -o " + q(out)).code, 0);
  ASSERT_TRUE(fs::exists(out / "report.html"));
  // a run that fails after it started in that folder (the flow stops short of converging): neither
  // the summary nor the report of the earlier run is left
  const auto r = run_erosim("run " + q(kSource + "/cases/flow/channel.toml") + " -o " + q(out) +
                            " --set solver.max_iterations=3 --set mesh.refinement=0.25 --no-plots");
  ASSERT_EQ(r.code, 3) << r.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "report.html"));
}

TEST(Report, SweepPageLinksEachRowToItsReport) {
  const fs::path dir = test_scratch_dir("erosim_report_sweep");
  const fs::path file = write_file(dir / "d50.toml", "[sweep]\ncase = \"" + kSource +
                                                         "/cases/critical/sand_2mm.toml\"\n"
                                                         "results = [\"critical_velocity_m_per_s\"]\n"
                                                         "[[parameter]]\nkey = \"critical.d50_mm\"\n"
                                                         "values = [0.5, 2.0, 8.0]\n");
  const fs::path out = dir / "out";
  const auto r = run_erosim("sweep " + q(file) + " -o " + q(out) + " --threads 1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("report: " + (out / "report.html").string()), std::string::npos) << r.out;
  const std::string html = slurp(out / "report.html");
  int rows = 0;
  for (const auto& l : links_of(html))
    if (l.size() > 12 && l.compare(l.size() - 12, 12, "/report.html") == 0) {
      ++rows;
      EXPECT_TRUE(fs::exists(out / l)) << l;
    }
  EXPECT_EQ(rows, 3);
  EXPECT_NE(html.find("<a href=\"sweep.csv\">"), std::string::npos);
  EXPECT_NE(html.find("<svg class=\"plot\""), std::string::npos);  // critical velocity against d50
  EXPECT_EQ(html.find("<script"), std::string::npos);
  expect_links_resolve(out, html);
  // and `erosim report` knows a sweep folder
  fs::remove(out / "report.html");
  ASSERT_EQ(run_erosim("report " + q(out)).code, 0);
  EXPECT_EQ(slurp(out / "report.html"), html);
}
