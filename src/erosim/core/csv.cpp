#include "erosim/core/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "erosim/core/files.hpp"
#include "erosim/core/registry.hpp"

namespace erosim::core {

namespace {
std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return std::string(s.substr(a, b - a));
}

/// A cell as a message shows it: control characters (a NUL would cut the message) as '?', and at
/// most 60 characters (a 2 MB cell is not echoed whole).
std::string shown(const std::string& cell) {
  std::string s;
  for (char c : cell.substr(0, 60)) s += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  if (cell.size() > 60) s += "... (" + std::to_string(cell.size()) + " characters)";
  return s;
}

/// The header's column names as a message lists them (each as shown()).
std::string shown_columns(const std::vector<std::string>& columns) {
  std::vector<std::string> s;
  for (const auto& c : columns) s.push_back(shown(c));
  return join(s);
}

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  return ec == std::errc() && p == e;
}
}  // namespace

std::vector<std::string> split_csv_line(std::string_view line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    const char c = i < line.size() ? line[i] : ',';
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else if (i == line.size()) {
        cells.push_back(trim(cell));  // an unclosed quote ends with the line
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  return cells;
}

CsvTable CsvTable::read(const std::filesystem::path& file, const std::vector<std::string>& text_columns) {
  return parse(read_text_file(file), file.string(), text_columns);
}

CsvTable CsvTable::parse(std::string_view text, std::string name,
                         const std::vector<std::string>& text_columns) {
  CsvTable t;
  t.name_ = std::move(name);
  // UTF-8 byte-order mark from spreadsheet exports: drop it before anything else, so that a
  // comment on the first line is still recognised as one.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  int line_no = 0;
  bool header_seen = false;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    const std::string stripped = trim(line);
    if (stripped.empty() || stripped[0] == '#') {
      if (nl == text.size()) break;
      continue;
    }
    auto cells = split_csv_line(line);
    if (!header_seen) {
      t.columns_ = cells;
      t.values_.assign(cells.size(), {});
      t.texts_.assign(cells.size(), {});
      header_seen = true;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (cells[c].empty()) {
          InputLocation loc{t.name_, line_no, 0, ""};
          throw InputError(loc, "an empty column name in the header",
                           "a header like size_mm,percent_passing");
        }
        // Two columns of one name: a lookup would take the first silently.
        for (std::size_t d = 0; d < c; ++d)
          if (cells[d] == cells[c]) {
            InputLocation loc{t.name_, line_no, static_cast<int>(c + 1), cells[c]};
            throw InputError(loc,
                             "the column '" + shown(cells[c]) + "' twice (columns " + std::to_string(d + 1) +
                                 " and " + std::to_string(c + 1) + ")",
                             "one column per name");
          }
      }
      continue;
    }
    if (cells.size() != t.columns_.size()) {
      InputLocation loc{t.name_, line_no, 0, ""};
      throw InputError(loc, std::to_string(cells.size()) + " cells",
                       std::to_string(t.columns_.size()) + " cells, one per header column (" +
                           shown_columns(t.columns_) + ")");
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const bool is_text =
          std::find(text_columns.begin(), text_columns.end(), t.columns_[c]) != text_columns.end();
      double v = std::nan("");
      if (is_text) {
        t.texts_[c].push_back(cells[c]);
      } else if (!parse_double(cells[c], v) || !std::isfinite(v)) {
        InputLocation loc{t.name_, line_no, static_cast<int>(c + 1), t.columns_[c]};
        throw InputError(loc, cells[c].empty() ? std::string("an empty cell") : "'" + shown(cells[c]) + "'",
                         "a number");
      }
      t.values_[c].push_back(v);
    }
    t.lines_.push_back(line_no);
    if (nl == text.size()) break;
  }
  if (!header_seen) {
    InputLocation loc{t.name_, 0, 0, ""};
    throw InputError(loc, "an empty file", "a header line with column names and units, then data rows");
  }
  return t;
}

bool CsvTable::has_column(std::string_view name) const {
  return std::find(columns_.begin(), columns_.end(), name) != columns_.end();
}

std::size_t CsvTable::index_of(std::string_view name) const {
  auto it = std::find(columns_.begin(), columns_.end(), name);
  if (it == columns_.end()) {
    InputLocation loc{name_, 1, 0, std::string(name)};
    std::string hint;
    if (auto n = nearest(name, columns_)) hint = "did you mean '" + shown(*n) + "'?";
    throw InputError(loc, "columns " + shown_columns(columns_), "a column named '" + std::string(name) + "'",
                     hint);
  }
  return static_cast<std::size_t>(it - columns_.begin());
}

const std::vector<double>& CsvTable::column(std::string_view name) const {
  return values_[index_of(name)];
}

const std::vector<double>& CsvTable::column_any(const std::vector<std::string>& names) const {
  for (const auto& n : names)
    if (has_column(n)) return column(n);
  InputLocation loc{name_, 1, 0, ""};
  throw InputError(loc, "columns " + shown_columns(columns_), "one of the columns " + join(names, " or "));
}

const std::vector<std::string>& CsvTable::text_column(std::string_view name) const {
  return texts_[index_of(name)];
}

InputError CsvTable::error_at(std::size_t row, std::string_view column, std::string found,
                              std::string expected) const {
  const int col = has_column(column) ? static_cast<int>(index_of(column) + 1) : 0;
  InputLocation loc{name_, row < lines_.size() ? lines_[row] : 0, col, std::string(column)};
  return InputError(loc, std::move(found), std::move(expected));
}

void CsvTable::require_increasing(std::string_view column, bool strict) const {
  const auto& v = this->column(column);
  for (std::size_t i = 1; i < v.size(); ++i) {
    const bool bad = strict ? !(v[i] > v[i - 1]) : v[i] < v[i - 1];
    if (bad)
      throw error_at(
          i, column, format_number(v[i]) + " after " + format_number(v[i - 1]),
          strict ? "values increasing down the column" : "values that never decrease down the column");
  }
}

void CsvTable::require_in_range(std::string_view column, double lo, double hi) const {
  const auto& v = this->column(column);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(v[i] >= lo && v[i] <= hi))
      throw error_at(i, column, format_number(v[i]),
                     "a value in [" + format_number(lo) + ", " + format_number(hi) + "]");
}

void CsvTable::require_positive(std::string_view column) const {
  const auto& v = this->column(column);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(v[i] > 0)) throw error_at(i, column, format_number(v[i]), "a positive value (> 0)");
}

std::string format_number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[32];
  for (int prec = 6; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// ------------------------------------------------------------------------------------------ writer

CsvWriter::CsvWriter(std::filesystem::path file, std::vector<std::string> header)
    : file_(std::move(file)), width_(header.size()) {
  buffer_ = join(header, ",") + "\n";
}

CsvWriter::~CsvWriter() {
  try {
    close();
  } catch (...) {
  }
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != width_) throw std::logic_error("CSV row width mismatch for " + file_.string());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) buffer_ += ',';
    buffer_ += format_number(values[i]);
  }
  buffer_ += '\n';
}

namespace {
/// A text cell as RFC 4180 writes it: in double quotes (with its own quotes doubled) when it holds
/// a comma, a quote or a line break, so that a spreadsheet reads it as one cell; as it is otherwise.
std::string csv_cell(const std::string& cell) {
  if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
  std::string q = "\"";
  for (char c : cell) {
    q += c;
    if (c == '"') q += '"';  // a quote inside is doubled
  }
  return q + "\"";
}
}  // namespace

void CsvWriter::row_text(const std::vector<std::string>& cells) {
  if (cells.size() != width_) throw std::logic_error("CSV row width mismatch for " + file_.string());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) buffer_ += ',';
    buffer_ += csv_cell(cells[i]);
  }
  buffer_ += "\n";
}

CsvAppender::CsvAppender(std::filesystem::path file, std::vector<std::string> header, double resume_time)
    : file_(std::move(file)), width_(header.size()) {
  const std::string head = join(header, ",") + "\n";
  std::string keep = head;
  std::error_code ec;
  if (resume_time >= 0 && std::filesystem::is_regular_file(file_, ec)) {
    const std::string old = read_text_file(file_);
    if (old.rfind(head, 0) == 0) {
      // the rows up to the checkpoint's time (to a relative 1e-9: the times were printed round-trip)
      std::size_t pos = head.size();
      while (pos < old.size()) {
        std::size_t nl = old.find('\n', pos);
        if (nl == std::string::npos) break;  // a row cut by the kill: dropped
        const std::string line = old.substr(pos, nl - pos);
        const double t = std::strtod(line.c_str(), nullptr);
        if (t > resume_time + 1e-9 * std::max(1.0, std::abs(resume_time))) break;
        keep += line + "\n";
        pos = nl + 1;
      }
    }
  }
  write_file_atomic(file_, keep);
}

void CsvAppender::row(const std::vector<double>& values) {
  if (values.size() != width_) throw std::logic_error("CSV row width mismatch for " + file_.string());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) pending_ += ',';
    pending_ += format_number(values[i]);
  }
  pending_ += "\n";
}

void CsvAppender::flush() {
  if (pending_.empty()) return;
  std::FILE* f = std::fopen(file_.c_str(), "ab");
  if (!f) throw std::runtime_error("cannot append to " + file_.string());
  const bool ok = std::fwrite(pending_.data(), 1, pending_.size(), f) == pending_.size();
  std::fclose(f);
  if (!ok) throw std::runtime_error("cannot append to " + file_.string());
  pending_.clear();
}

void CsvWriter::close() {
  if (closed_) return;
  closed_ = true;
  write_file_atomic(file_, buffer_);
}

}  // namespace erosim::core
