#pragma once
// CSV tables with a unit-bearing header (`size_mm,percent_passing`). Every error names the file,
// the row (1-based line number in the file) and the column.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "erosim/core/error.hpp"

namespace erosim::core {

/// The cells of one CSV line, each trimmed of blanks. A cell in double quotes (RFC 4180, as
/// spreadsheets and CsvWriter write a cell holding a comma) is one cell, with "" read as a quote.
std::vector<std::string> split_csv_line(std::string_view line);

/// A numeric CSV table read from a file.
class CsvTable {
 public:
  /// Read `file`. Blank lines and lines starting with '#' are skipped. Every cell must be a number,
  /// except in columns listed in `text_columns`.
  static CsvTable read(const std::filesystem::path& file, const std::vector<std::string>& text_columns = {});
  /// Parse CSV text (tests); `name` is used in messages.
  static CsvTable parse(std::string_view text, std::string name,
                        const std::vector<std::string>& text_columns = {});

  const std::vector<std::string>& columns() const { return columns_; }
  bool has_column(std::string_view name) const;
  std::size_t rows() const { return values_.empty() ? 0 : values_.front().size(); }

  /// The numeric column `name`; a missing column is an InputError listing the ones present.
  const std::vector<double>& column(std::string_view name) const;
  /// The first of `names` that exists (alternative spellings, e.g. rate in mm/hr or m/s).
  const std::vector<double>& column_any(const std::vector<std::string>& names) const;
  const std::vector<std::string>& text_column(std::string_view name) const;

  /// Line number in the file of data row `row` (0-based), for messages from later checks.
  int line_of(std::size_t row) const { return lines_.at(row); }
  const std::string& name() const { return name_; }

  /// An InputError at data row `row`, column `column`.
  InputError error_at(std::size_t row, std::string_view column, std::string found,
                      std::string expected) const;

  /// Check a column is strictly increasing (or non-decreasing) and report the offending row.
  void require_increasing(std::string_view column, bool strict = true) const;
  void require_non_decreasing(std::string_view column) const { require_increasing(column, false); }
  void require_in_range(std::string_view column, double lo, double hi) const;
  void require_positive(std::string_view column) const;

 private:
  std::size_t index_of(std::string_view name) const;
  std::string name_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> values_;      // per column
  std::vector<std::vector<std::string>> texts_;  // per column (text columns only filled)
  std::vector<int> lines_;
};

/// Writes a CSV file atomically: rows go to a temporary file renamed into place by close()
/// (or the destructor), so a crashed run never leaves a truncated table looking complete.
class CsvWriter {
 public:
  CsvWriter(std::filesystem::path file, std::vector<std::string> header);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void row(const std::vector<double>& values);
  /// A row with text cells (already formatted). A cell holding a comma, a quote or a line break is
  /// written quoted (RFC 4180).
  void row_text(const std::vector<std::string>& cells);
  void close();

 private:
  std::filesystem::path file_;
  std::size_t width_;
  std::string buffer_;
  bool closed_ = false;
};

/// A history CSV written as the run goes: every row is appended to the file and flush() puts them on
/// disk (each output time), so a killed run leaves the rows up to its last output. A resumed run
/// (`resume_time` >= 0) keeps the rows of the file up to that time (its first column, time_s) and
/// continues it; the rows a killed run wrote after its checkpoint are dropped.
class CsvAppender {
 public:
  CsvAppender(std::filesystem::path file, std::vector<std::string> header, double resume_time = -1);
  void row(const std::vector<double>& values);
  void flush();
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::size_t width_;
  std::string pending_;
};

/// Shortest round-trip text for a number in CSV/JSON/TOML ("0.1", "1e-05").
std::string format_number(double v);

}  // namespace erosim::core
