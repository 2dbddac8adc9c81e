// CSV tables: header with units, skipped lines, and errors that name the file, the line and the column.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "erosim/core/csv.hpp"
#include "erosim/core/files.hpp"

namespace fs = std::filesystem;
using namespace erosim::core;

namespace {
template <class F>
InputError input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError({}, "", "");
}

fs::path temp_dir(const char* name) {
  fs::path d = fs::temp_directory_path() / ("erosim_test_csv_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(Csv, HeaderWithUnitsAndSkippedLines) {
  const CsvTable t = CsvTable::parse(
      "# sieve analysis\n"
      "size_mm, percent_passing\n"
      "\n"
      "0.075,12\n"
      "  # a comment inside the data\n"
      "0.425 , 40.5\n"
      "\r\n"
      "2.0,+100\r\n",
      "gsd.csv");
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"size_mm", "percent_passing"}));
  EXPECT_EQ(t.name(), "gsd.csv");
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.column("size_mm"), (std::vector<double>{0.075, 0.425, 2.0}));
  EXPECT_EQ(t.column("percent_passing"), (std::vector<double>{12, 40.5, 100}));
  // Row numbers are the lines of the file, for messages from later checks.
  EXPECT_EQ(t.line_of(0), 4);
  EXPECT_EQ(t.line_of(1), 6);
  EXPECT_EQ(t.line_of(2), 8);
  EXPECT_TRUE(t.has_column("size_mm"));
  EXPECT_FALSE(t.has_column("size"));
  EXPECT_EQ(t.column_any({"size_m", "size_mm"}), t.column("size_mm"));
}

TEST(Csv, NonNumericCellNamesRowAndColumn) {
  const InputError e =
      input_error([] { CsvTable::parse("size_mm,percent_passing\n1,10\n2,abc\n", "gsd.csv"); });
  EXPECT_EQ(e.where().file, "gsd.csv");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 2);
  EXPECT_EQ(e.where().key, "percent_passing");
  EXPECT_EQ(e.found(), "'abc'");
  EXPECT_EQ(e.expected(), "a number");
  const std::string msg = e.what();
  EXPECT_NE(msg.find("gsd.csv:3:2"), std::string::npos) << msg;
  // Empty cells and non-finite numbers are not data.
  EXPECT_EQ(input_error([] { CsvTable::parse("a,b\n1,\n", "t.csv"); }).found(), "an empty cell");
  EXPECT_THROW(CsvTable::parse("a\nnan\n", "t.csv"), InputError);
  EXPECT_THROW(CsvTable::parse("a\ninf\n", "t.csv"), InputError);
  EXPECT_THROW(CsvTable::parse("a\n1.5x\n", "t.csv"), InputError);
}

TEST(Csv, TextColumns) {
  const CsvTable u = CsvTable::parse("step,label\n1,first\n2,second\n", "t.csv", {"label"});
  EXPECT_EQ(u.text_column("label"), (std::vector<std::string>{"first", "second"}));
  EXPECT_EQ(u.column("step"), (std::vector<double>{1, 2}));
}

TEST(Csv, WrongCellCountNamesTheLine) {
  const InputError e = input_error([] { CsvTable::parse("a,b,c\n1,2,3\n4,5\n", "t.csv"); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.found(), "2 cells");
  EXPECT_NE(e.expected().find("3 cells"), std::string::npos);
  EXPECT_NE(e.expected().find("a, b, c"), std::string::npos);
  EXPECT_THROW(CsvTable::parse("a,,c\n1,2,3\n", "t.csv"), InputError);         // empty column name
  EXPECT_THROW(CsvTable::parse("# only a comment\n\n", "t.csv"), InputError);  // no header
}

TEST(Csv, MissingColumnListsThePresentOnes) {
  const CsvTable t = CsvTable::parse("size_mm,percent_passing\n1,10\n", "gsd.csv");
  const InputError e = input_error([&] { t.column("size_m"); });
  EXPECT_EQ(e.where().key, "size_m");
  EXPECT_NE(e.found().find("size_mm, percent_passing"), std::string::npos) << e.found();
  EXPECT_EQ(e.hint(), "did you mean 'size_mm'?");
  const InputError any = input_error([&] { t.column_any({"rate_mm_per_hr", "rate_m_per_s"}); });
  EXPECT_NE(any.expected().find("rate_mm_per_hr or rate_m_per_s"), std::string::npos);
  EXPECT_NE(any.found().find("size_mm"), std::string::npos);
}

TEST(Csv, RequireIncreasingNamesTheRow) {
  const CsvTable t = CsvTable::parse("# c\nsize_mm,p\n0.1,5\n0.2,5\n0.15,9\n", "gsd.csv");
  const InputError e = input_error([&] { t.require_increasing("size_mm"); });
  EXPECT_EQ(e.where().line, 5);  // the row with 0.15
  EXPECT_EQ(e.where().column, 1);
  EXPECT_EQ(e.where().key, "size_mm");
  EXPECT_NE(e.found().find("0.15 after 0.2"), std::string::npos) << e.found();
  EXPECT_NO_THROW(t.require_non_decreasing("p"));
  EXPECT_THROW(t.require_increasing("p"), InputError);  // 5 then 5 is not strictly increasing
  EXPECT_EQ(input_error([&] { t.require_in_range("p", 0, 8); }).where().line, 5);
  EXPECT_NO_THROW(t.require_positive("size_mm"));
  const CsvTable z = CsvTable::parse("v\n1\n0\n", "z.csv");
  EXPECT_EQ(input_error([&] { z.require_positive("v"); }).where().line, 3);
  const InputError at = z.error_at(1, "v", "0", "something else");
  EXPECT_EQ(at.where().line, 3);
  EXPECT_EQ(at.where().column, 1);
}

TEST(Csv, ByteOrderMarkFromSpreadsheets) {
  const CsvTable t = CsvTable::parse("\xEF\xBB\xBFsize_mm,p\n1,2\n", "excel.csv");
  EXPECT_EQ(t.columns()[0], "size_mm");
  EXPECT_EQ(t.column("size_mm"), std::vector<double>{1});
  // A BOM before a comment line: the comment is still a comment.
  const CsvTable c = CsvTable::parse("\xEF\xBB\xBF# exported\nsize_mm,p\n1,2\n", "excel.csv");
  EXPECT_EQ(c.columns()[0], "size_mm");
  EXPECT_EQ(c.line_of(0), 3);
}

TEST(Csv, ReadFromFileAndWriteAtomically) {
  const fs::path d = temp_dir("rw");
  {
    CsvWriter w(d / "out.csv", {"time_s", "depth_mm"});
    w.row({0.0, 0.1});
    w.row({1.0 / 3.0, 1e-7});
    w.row_text({"2", "n/a"});
    EXPECT_FALSE(fs::exists(d / "out.csv"));  // nothing visible before close
    EXPECT_THROW(w.row({1.0}), std::logic_error);
    w.close();
  }
  const std::string text = read_text_file(d / "out.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), "time_s,depth_mm");
  // Numbers are written in shortest round-trip form: reading them back gives the same doubles.
  const CsvTable t = CsvTable::parse(text.substr(0, text.rfind("2,n/a")), "out.csv");
  EXPECT_EQ(t.column("time_s")[1], 1.0 / 3.0);
  EXPECT_EQ(t.column("depth_mm")[1], 1e-7);
  EXPECT_EQ(CsvTable::read(d / "out.csv", {"depth_mm"}).text_column("depth_mm")[2], "n/a");
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename(), "out.csv");
  {
    CsvWriter w(d / "dtor.csv", {"a"});
    w.row({1});
  }  // the destructor closes
  EXPECT_TRUE(fs::exists(d / "dtor.csv"));
  EXPECT_THROW(CsvTable::read(d / "absent.csv"), InputError);
  fs::remove_all(d);
}

TEST(Csv, TextCellsWithACommaAreQuoted) {
  // a criterion's quantity such as "(D15,coarse / D85,fine)_max" is one cell to a spreadsheet
  const fs::path d = temp_dir("quote");
  {
    CsvWriter w(d / "c.csv", {"criterion", "quantity", "value"});
    w.row_text({"kezdi", "(D15,coarse / D85,fine)_max", "3.58"});
    w.row_text({"note", "a \"quoted\" word", "1"});
    w.row_text({"istomina", "C_u = D60/D10", "2.44"});
    w.close();
  }
  const std::string text = read_text_file(d / "c.csv");
  EXPECT_NE(text.find("kezdi,\"(D15,coarse / D85,fine)_max\",3.58\n"), std::string::npos) << text;
  EXPECT_NE(text.find("note,\"a \"\"quoted\"\" word\",1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("istomina,C_u = D60/D10,2.44\n"), std::string::npos) << text;  // nothing to quote
  // and read back as three cells a row
  const CsvTable t = CsvTable::read(d / "c.csv", {"criterion", "quantity"});
  EXPECT_EQ(t.text_column("quantity")[0], "(D15,coarse / D85,fine)_max");
  EXPECT_EQ(t.text_column("quantity")[1], "a \"quoted\" word");
  EXPECT_EQ(t.column("value")[0], 3.58);
  fs::remove_all(d);
}

TEST(Csv, FormatNumberRoundTrips) {
  for (double v : {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -2.5, 0.0, 123456789.0}) {
    const std::string s = format_number(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
  }
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(std::nan("")), "nan");
  EXPECT_EQ(format_number(-HUGE_VAL), "-inf");
}
