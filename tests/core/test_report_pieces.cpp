// The core pieces of the run report and the console (issue 19): SHA-256 against the FIPS 180-2
// examples, the inline SVG (ids kept apart, no script), the detail level of the log, the console
// giving a warning once, and the progress line of an output time.
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>

#include "erosim/core/html.hpp"
#include "erosim/core/log.hpp"
#include "erosim/core/sha256.hpp"

using namespace erosim;

TEST(Sha256, FipsExamples) {
  // FIPS 180-2, appendix B: one block, two blocks, a million 'a'; and the empty message.
  EXPECT_EQ(core::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(core::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(core::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(core::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(InlineSvg, PrefixesIdsAndReferencesAndDropsScripts) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE svg>\n<svg viewBox=\"0 0 10 10\" onload=\"init(evt)\">"
      "<title>Gnuplot</title><defs><path id='gpPt0' d='M0,0'/><filter id=\"textbox\"/></defs>"
      "<use xlink:href='#gpPt0'/><g filter=\"url(#textbox)\"/><script>alert(1)</script></svg>";
  const std::string s = core::inline_svg(svg, "p3-", "plot", "scour & time");
  EXPECT_EQ(s.rfind("<svg class=\"plot\"", 0), 0u) << s;
  EXPECT_NE(s.find("id='p3-gpPt0'"), std::string::npos) << s;
  EXPECT_NE(s.find("href='#p3-gpPt0'"), std::string::npos) << s;
  EXPECT_NE(s.find("id=\"p3-textbox\""), std::string::npos) << s;
  EXPECT_NE(s.find("url(#p3-textbox)"), std::string::npos) << s;
  EXPECT_NE(s.find("<title>scour &amp; time</title>"), std::string::npos) << s;
  EXPECT_EQ(s.find("<script"), std::string::npos) << s;
  EXPECT_EQ(s.find("onload"), std::string::npos) << s;
  EXPECT_EQ(s.find("<?xml"), std::string::npos) << s;
  EXPECT_TRUE(core::inline_svg("not an svg", "p", "plot", "").empty());
}

TEST(HtmlEscape, Markup) {
  EXPECT_EQ(core::html_escape("a<b>&\"'"), "a&lt;b&gt;&amp;&quot;&#39;");
}

namespace {
/// std::cerr into a string while it lives.
struct CaptureCerr {
  std::stringstream text;
  std::streambuf* old = std::cerr.rdbuf(text.rdbuf());
  ~CaptureCerr() { std::cerr.rdbuf(old); }
};
}  // namespace

TEST(Log, DetailReachesTheConsoleOnlyWhenVerbose) {
  core::Logger& log = core::Logger::global();
  const core::LogLevel level = log.console_level();
  {
    CaptureCerr c;
    log.set_console_level(core::LogLevel::info);
    log.info("outer line");
    {
      core::LogDetail detail;
      log.info("inner line");
      log.warning("inner warning");
    }
    log.set_console_level(core::LogLevel::debug);
    {
      core::LogDetail detail;
      log.info("verbose inner line");
    }
    const std::string out = c.text.str();
    EXPECT_NE(out.find("outer line"), std::string::npos) << out;
    EXPECT_EQ(out.find("inner line\n"), out.find("verbose inner line\n") + 8) << out;  // only the -v one
    EXPECT_NE(out.find("warning: inner warning"), std::string::npos) << out;  // warnings are never detail
  }
  log.set_console_level(level);
}

TEST(Log, TheConsoleGivesAWarningOnce) {
  core::Logger& log = core::Logger::global();
  CaptureCerr c;
  const int before = log.repeated_warnings();
  for (int i = 0; i < 3; ++i) log.warning("the same warning of TheConsoleGivesAWarningOnce");
  log.warning("another warning of TheConsoleGivesAWarningOnce");
  const std::string out = c.text.str();
  EXPECT_EQ(out.find("the same warning"), out.rfind("the same warning")) << out;
  EXPECT_NE(out.find("another warning"), std::string::npos) << out;
  EXPECT_EQ(log.repeated_warnings() - before, 2);
}

TEST(Log, OutputProgressLine) {
  const core::OutputProgress p("scour", 0, 600, 12);
  const std::string start = p.line(0, "max depth 0.000 mm");
  EXPECT_NE(start.find("scour  t = 0 of 600 s (  0 %)  elapsed 12 s"), std::string::npos) << start;
  const std::string mid = p.line(60, "max depth 0.900 mm");
  EXPECT_NE(mid.find("t = 60 of 600 s ( 10 %)"), std::string::npos) << mid;
  EXPECT_NE(mid.find(" left  max depth 0.900 mm"), std::string::npos) << mid;
  const std::string end = p.line(600, "");
  EXPECT_NE(end.find("(100 %)"), std::string::npos) << end;
  EXPECT_NE(end.find("done"), std::string::npos) << end;
  EXPECT_EQ(core::format_duration(42.4), "42 s");
  EXPECT_EQ(core::format_duration(200), "3 min 20 s");
  EXPECT_EQ(core::format_duration(7500), "2 h 05 min");
}

TEST(Log, OutputProgressPrintsAtMostATenthOfTheRunApartAndTheEnd) {
  core::Logger& log = core::Logger::global();
  const core::LogLevel level = log.console_level();
  log.set_console_level(core::LogLevel::info);
  CaptureCerr c;
  core::OutputProgress p("DEM", 0, 1.0);
  for (int k = 1; k <= 100; ++k) p.update(0.01 * k, "KE 1 J");  // a hundred output times
  p.finish();                                                   // (the end was printed)
  core::OutputProgress early("pack", 0, 1.0);
  for (int k = 1; k <= 25; ++k) early.update(0.01 * k);  // settled at a quarter of the run
  early.finish();
  log.set_console_level(level);
  const std::string out = c.text.str();
  int dem = 0, pack = 0;
  for (std::size_t q = 0; (q = out.find("DEM  t = ", q)) != std::string::npos; ++q) ++dem;
  for (std::size_t q = 0; (q = out.find("pack  t = ", q)) != std::string::npos; ++q) ++pack;
  EXPECT_EQ(dem, 10) << out;  // 0.1, 0.2, ... 1.0
  EXPECT_NE(out.find("DEM  t = 1 of 1 s (100 %)"), std::string::npos) << out;
  EXPECT_EQ(pack, 3) << out;  // 0.1, 0.2 and the state it stopped at, 0.25
  EXPECT_NE(out.find("pack  t = 0.25 of 1 s ( 25 %)"), std::string::npos) << out;
}
