#include "erosim/cases/report_page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>

#include "erosim/core/csv.hpp"
#include "erosim/core/html.hpp"

namespace erosim::cases::report_detail {

namespace fs = std::filesystem;
using core::html_escape;

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Quantity quantity_of(const std::string& key) {
  // The unit is the end of the key (SPEC §2: keys in snake_case with the unit in the name); the
  // longest matching suffix wins (`_mm_per_hr` before `_hr`).
  static const std::vector<std::pair<std::string, std::string>> units = {
      {"_mm_per_hr_per_pa", "mm/hr/Pa"},
      {"_cm3_per_n_s", "cm³/(N·s)"},
      {"_kg_per_s_m2", "kg/(s·m²)"},
      {"_mm_per_hr", "mm/hr"},
      {"_m2_per_s2", "m²/s²"},
      {"_m2_per_s", "m²/s"},
      {"_m3_per_s", "m³/s"},
      {"_m_per_s2", "m/s²"},
      {"_m_per_s", "m/s"},
      {"_kg_per_m3", "kg/m³"},
      {"_s_per_m", "s/m"},
      {"_pa_s", "Pa·s"},
      {"_percent", "%"},
      {"_pa", "Pa"},
      {"_mm", "mm"},
      {"_cm3", "cm³"},
      {"_m2", "m²"},
      {"_m", "m"},
      {"_s", "s"},
      {"_hz", "Hz"},
      {"_deg", "°"},
      {"_kg", "kg"},
      {"_j", "J"},
      {"_n", "N"},
  };
  Quantity q;
  std::string base = key;
  // a qualifier after the unit: peak_shear_stress_pa_first
  std::string qualifier;
  for (const auto& [word, text] : std::vector<std::pair<std::string, std::string>>{
           {"_first", " at the start"}, {"_last", " at the end"}})
    if (base.size() > word.size() + 2 && base.compare(base.size() - word.size(), word.size(), word) == 0) {
      base.resize(base.size() - word.size());
      qualifier = text;
      break;
    }
  for (const auto& [suffix, unit] : units)
    if (base.size() > suffix.size() &&
        base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0) {
      base.resize(base.size() - suffix.size());
      q.unit = unit;
      break;
    }
  std::replace(base.begin(), base.end(), '_', ' ');
  q.label = base + qualifier;
  return q;
}

std::string value_text(const core::Json& v) {
  if (v.is_null()) return "–";
  if (v.is_bool()) return v.as_bool() ? "yes" : "no";
  if (v.is_string()) return v.as_string();
  if (v.is_number()) {
    const double x = v.as_double();
    if (std::isfinite(x) && x == std::round(x) && std::abs(x) < 1e9) return fmt::format("{:.0f}", x);
    return fmt::format("{:.4g}", x);
  }
  if (v.is_array()) {
    std::string s;
    const auto& a = v.as_array();
    const std::size_t shown = std::min<std::size_t>(a.size(), 8);
    for (std::size_t i = 0; i < shown; ++i) s += (i ? ", " : "") + value_text(a[i]);
    if (a.size() > shown) s += fmt::format(", … ({} values)", a.size());
    return s;
  }
  return v.dump(-1);
}

std::string value_with_unit(const core::Json& v, const std::string& unit) {
  const std::string t = value_text(v);
  return unit.empty() || !v.is_number() ? t : t + " " + unit;
}

std::string verdict_class(const core::Json& v) {
  if (v.is_bool()) return v.as_bool() ? "good" : "bad";
  if (!v.is_string()) return "plain";
  const std::string& s = v.as_string();
  if (s.find("unstable") != std::string::npos || s.find("not ") != std::string::npos) return "bad";
  if (s.find("transitional") != std::string::npos) return "mid";
  if (s.find("stable") != std::string::npos) return "good";
  return "plain";
}

namespace {

const char* style = R"css(
:root { --ink: #1d2430; --muted: #5b6675; --rule: #d8dde4; --band: #f3f5f8; --accent: #1f5f99; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.45 system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif;
  color: var(--ink); background: #fff; }
header.top { padding: 1.4em 2em 1em; border-bottom: 3px solid var(--accent); background: var(--band); }
header.top h1 { margin: 0 0 .2em; font-size: 1.6em; }
header.top p { margin: 0; color: var(--muted); }
nav.contents { padding: .5em 2em; border-bottom: 1px solid var(--rule); font-size: .92em; }
nav.contents a { margin-right: 1.2em; color: var(--accent); text-decoration: none; }
main { padding: 0 2em 2em; max-width: 1200px; }
section { margin-top: 1.6em; }
h2 { font-size: 1.25em; border-bottom: 1px solid var(--rule); padding-bottom: .2em; }
h3 { font-size: 1.05em; margin: 1.2em 0 .4em; }
table { border-collapse: collapse; margin: .4em 0 .8em; font-size: .92em; }
th, td { border: 1px solid var(--rule); padding: .25em .6em; text-align: left; vertical-align: top; }
th { background: var(--band); font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.headline td.value { font-weight: 600; font-size: 1.05em; }
ul.verdicts { list-style: none; padding: 0; display: flex; flex-wrap: wrap; gap: .5em; }
ul.verdicts li { border: 1px solid var(--rule); border-radius: 4px; padding: .3em .7em; background: var(--band); }
ul.verdicts li b { margin-left: .3em; }
.good b { color: #1a7f37; } .bad b { color: #b42318; } .mid b { color: #9a6700; }
figure { margin: 1em 0 1.6em; max-width: 900px; }
figure svg.plot, figure img.plot { display: block; width: 100%; height: auto; border: 1px solid var(--rule); }
figcaption { color: var(--muted); font-size: .9em; margin-top: .3em; }
pre { background: var(--band); border: 1px solid var(--rule); padding: .8em; overflow-x: auto; font-size: .85em; }
.note { color: var(--muted); font-size: .9em; }
ul.warnings li { margin: .3em 0; }
ul.warnings li.warning::marker { color: #b42318; }
code, .mono { font-family: "DejaVu Sans Mono", monospace; font-size: .88em; }
details > summary { cursor: pointer; color: var(--accent); margin: .5em 0; }
footer { color: var(--muted); font-size: .85em; padding: 1em 2em; border-top: 1px solid var(--rule); }
@media print { nav.contents { display: none; } figure { break-inside: avoid; } }
)css";

}  // namespace

std::string page_start(const std::string& title, const std::string& subtitle,
                       const std::vector<std::pair<std::string, std::string>>& contents) {
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  s += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  s += "<title>" + html_escape(title) + "</title>\n<style>" + style + "</style>\n</head>\n<body>\n";
  s += "<header class=\"top\"><h1>" + html_escape(title) + "</h1><p>" + html_escape(subtitle) +
       "</p></header>\n";
  s += "<nav class=\"contents\">";
  for (const auto& [id, name] : contents) s += "<a href=\"#" + id + "\">" + html_escape(name) + "</a>";
  s += "</nav>\n<main>\n";
  return s;
}

std::string page_end(const std::string& generated_by_html) {
  return "</main>\n<footer>" + generated_by_html + "</footer>\n</body>\n</html>\n";
}

std::string quantity_table(const std::vector<std::vector<std::string>>& rows,
                           const std::vector<std::string>& header) {
  std::string s = "<table>\n<tr>";
  for (const auto& h : header) s += "<th>" + html_escape(h) + "</th>";
  s += "</tr>\n";
  for (const auto& r : rows) {
    s += "<tr>";
    for (const auto& c : r) s += "<td>" + html_escape(c) + "</td>";
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

namespace {

bool is_scalar(const core::Json& v) {
  return !v.is_object() && !v.is_array();
}

/// An array of objects whose members are scalars: one table, a row per element.
bool is_record_array(const core::Json& v) {
  if (!v.is_array() || v.as_array().empty()) return false;
  for (const auto& e : v.as_array()) {
    if (!e.is_object()) return false;
    for (const auto& [k, m] : e.as_object())
      if (!is_scalar(m) && !(m.is_array() && m.as_array().size() <= 8)) return false;
  }
  return true;
}

/// An object whose members are all objects of scalars (the criteria of a stability run): one
/// table, a row per member.
bool is_record_object(const core::Json& v) {
  if (!v.is_object() || v.as_object().size() < 2) return false;
  for (const auto& [k, e] : v.as_object()) {
    if (!e.is_object()) return false;
    for (const auto& [kk, m] : e.as_object())
      if (!is_scalar(m) && !(m.is_array() && m.as_array().size() <= 8)) return false;
  }
  return true;
}

std::string cell(const core::Json& v, const std::string& unit) {
  const bool num = v.is_number();
  return std::string(num ? "<td class=\"num\">" : "<td>") + html_escape(value_with_unit(v, unit)) + "</td>";
}

std::string records_table(const std::vector<std::pair<std::string, const core::Json*>>& records,
                          const std::string& first_column) {
  std::vector<std::string> columns;
  for (const auto& [name, r] : records)
    for (const auto& [k, m] : r->as_object())
      if (std::find(columns.begin(), columns.end(), k) == columns.end()) columns.push_back(k);
  std::string s = "<table>\n<tr>";
  if (!first_column.empty()) s += "<th>" + html_escape(first_column) + "</th>";
  for (const auto& c : columns) {
    const Quantity q = quantity_of(c);
    s += "<th>" + html_escape(q.label) + (q.unit.empty() ? "" : " (" + html_escape(q.unit) + ")") + "</th>";
  }
  s += "</tr>\n";
  const std::size_t shown = std::min<std::size_t>(records.size(), 60);
  for (std::size_t i = 0; i < shown; ++i) {
    s += "<tr>";
    if (!first_column.empty()) s += "<td>" + html_escape(records[i].first) + "</td>";
    for (const auto& c : columns) {
      const core::Json* m = records[i].second->find(c);
      s += m ? (m->is_number() ? "<td class=\"num\">" + html_escape(value_text(*m)) + "</td>"
                               : "<td>" + html_escape(value_text(*m)) + "</td>")
             : "<td></td>";
    }
    s += "</tr>\n";
  }
  s += "</table>\n";
  if (records.size() > shown)
    s += fmt::format("<p class=\"note\">{} of {} rows shown.</p>\n", shown, records.size());
  return s;
}

}  // namespace

std::string json_html(const core::Json& v, int depth) {
  if (is_scalar(v)) return "<p>" + html_escape(value_text(v)) + "</p>\n";
  if (is_record_array(v)) {
    std::vector<std::pair<std::string, const core::Json*>> rec;
    for (const auto& e : v.as_array()) rec.emplace_back("", &e);
    return records_table(rec, "");
  }
  if (is_record_object(v)) {
    std::vector<std::pair<std::string, const core::Json*>> rec;
    for (const auto& [k, e] : v.as_object()) rec.emplace_back(k, &e);
    return records_table(rec, "name");
  }
  if (v.is_array()) return "<p>" + html_escape(value_text(v)) + "</p>\n";
  // an object: its scalars in one table, then each nested member under its own heading
  std::string s;
  std::string table = "<table>\n<tr><th>quantity</th><th>value</th><th>unit</th></tr>\n";
  bool any = false;
  for (const auto& [k, m] : v.as_object()) {
    if (!is_scalar(m) && !(m.is_array() && !is_record_array(m))) continue;
    const Quantity q = quantity_of(k);
    table += "<tr><td>" + html_escape(q.label) + "</td>" + cell(m, "") + "<td>" + html_escape(q.unit) +
             "</td></tr>\n";
    any = true;
  }
  if (any) s += table + "</table>\n";
  for (const auto& [k, m] : v.as_object()) {
    if (is_scalar(m) || (m.is_array() && !is_record_array(m))) continue;
    const std::string h = depth < 2 ? "h4" : "h5";
    s += "<" + h + ">" + html_escape(quantity_of(k).label) + "</" + h + ">\n" + json_html(m, depth + 1);
  }
  return s;
}

std::string url_of(const std::string& rel) {
  std::string s;
  for (unsigned char c : rel) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~')
      s += static_cast<char>(c);
    else
      s += fmt::format("%{:02X}", c);
  }
  return s;
}

namespace {

/// The title of a plot from its gnuplot script (`set title '...'`), else its file name.
std::string plot_title(const fs::path& gp, const std::string& fallback) {
  std::ifstream in(gp);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("set title '", 0) == 0 && line.size() > 12) {
      // gnuplot's '' is a quote
      std::string t;
      for (std::size_t i = 11; i + 1 < line.size(); ++i) {
        t += line[i];
        if (line[i] == '\'' && line[i + 1] == '\'') ++i;
      }
      return t;
    }
  return fallback;
}

}  // namespace

std::string plots_html(const fs::path& dir, const std::vector<std::string>& files,
                       const std::string& prefix) {
  // the plots in the order the run recorded them, one figure per stem
  std::vector<std::string> stems;
  for (const auto& f : files) {
    const fs::path p(f);
    if (p.extension() != ".svg" && p.extension() != ".png") continue;
    const std::string stem = (p.parent_path() / p.stem()).string();
    if (std::find(stems.begin(), stems.end(), stem) == stems.end()) stems.push_back(stem);
  }
  std::string s;
  int n = 0;
  for (const auto& stem : stems) {
    const fs::path svg = dir / (stem + ".svg"), png = dir / (stem + ".png"), gp = dir / (stem + ".gp");
    const std::string title = plot_title(gp, fs::path(stem).filename().string());
    std::string figure;
    if (fs::is_regular_file(svg)) {
      figure = core::inline_svg(read_all(svg), fmt::format("{}{}-", prefix, n), "plot", title);
    }
    if (figure.empty() && fs::is_regular_file(png))
      figure =
          "<img class=\"plot\" src=\"" + url_of(stem + ".png") + "\" alt=\"" + html_escape(title) + "\">";
    if (figure.empty()) continue;
    ++n;
    s += "<figure>\n" + figure + "\n<figcaption>" + html_escape(title) + " — ";
    std::vector<std::string> links;
    if (fs::is_regular_file(png)) links.push_back("<a href=\"" + url_of(stem + ".png") + "\">PNG</a>");
    if (fs::is_regular_file(svg)) links.push_back("<a href=\"" + url_of(stem + ".svg") + "\">SVG</a>");
    if (fs::is_regular_file(gp))
      links.push_back("<a href=\"" + url_of(stem + ".gp") + "\">gnuplot script</a>");
    for (std::size_t i = 0; i < links.size(); ++i) s += (i ? " · " : "") + links[i];
    s += "</figcaption>\n</figure>\n";
  }
  return s;
}

namespace {

std::string number_cell(const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (!text.empty() && end == text.c_str() + text.size() && std::isfinite(x)) {
    const std::string t =
        x == std::round(x) && std::abs(x) < 1e9 ? fmt::format("{:.0f}", x) : fmt::format("{:.5g}", x);
    return "<td class=\"num\">" + t + "</td>";
  }
  return "<td>" + html_escape(text) + "</td>";
}

}  // namespace

std::string csv_html(const fs::path& dir, const std::string& rel, const std::string& caption,
                     std::size_t max_rows) {
  std::ifstream in(dir / rel);
  if (!in) return {};
  std::error_code ec;
  const auto bytes = fs::file_size(dir / rel, ec);
  if (!ec && bytes > 4'000'000)  // (a particle or trajectory file: the link alone, the page stays small)
    return "<h3>" + html_escape(caption) + "</h3>\n<p class=\"note\"><a href=\"" + url_of(rel) + "\">" +
           html_escape(rel) + "</a> · " + fmt::format("{:.1f} MB", static_cast<double>(bytes) / 1e6) +
           "</p>\n";
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty())
      header = core::split_csv_line(line);
    else
      rows.push_back(core::split_csv_line(line));
  }
  std::string s = "<h3>" + html_escape(caption) + "</h3>\n<p class=\"note\"><a href=\"" + url_of(rel) +
                  "\">" + html_escape(rel) + "</a>";
  std::vector<std::size_t> shown;
  const bool whole = rows.size() <= max_rows;
  if (whole) {
    for (std::size_t i = 0; i < rows.size(); ++i) shown.push_back(i);
    s += fmt::format(" · {} row{}", rows.size(), rows.size() == 1 ? "" : "s");
  } else {
    // evenly spaced rows from the first to the last
    for (std::size_t k = 0; k < max_rows; ++k) shown.push_back(k * (rows.size() - 1) / (max_rows - 1));
    shown.erase(std::unique(shown.begin(), shown.end()), shown.end());
    s += fmt::format(" · {} rows", rows.size());
  }
  s += "</p>\n";
  // a long table (a profile at every output time) folded: its plots show it better
  if (!whole) s += fmt::format("<details><summary>{} of its rows, evenly spaced</summary>\n", shown.size());
  s += "<table>\n<tr>";
  for (const auto& h : header) {
    const Quantity q = quantity_of(h);
    s += "<th>" + html_escape(q.label) + (q.unit.empty() ? "" : " (" + html_escape(q.unit) + ")") + "</th>";
  }
  s += "</tr>\n";
  for (std::size_t i : shown) {
    s += "<tr>";
    for (const auto& c : rows[i]) s += number_cell(c);
    s += "</tr>\n";
  }
  s += "</table>\n";
  return whole ? s : s + "</details>\n";
}

std::vector<std::string> log_warnings(const fs::path& log) {
  std::vector<std::string> out;
  std::ifstream in(log);
  std::string line;
  const std::string tag = " [warning] ";
  while (std::getline(in, line)) {
    const auto p = line.find(tag);
    if (p == std::string::npos) continue;
    std::string w = line.substr(p + tag.size());
    if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  }
  return out;
}

std::string provenance_html(const core::Json& summary) {
  std::vector<std::vector<std::string>> rows;
  auto add = [&](const std::string& what, const core::Json* v) {
    if (v && !v->is_null()) rows.push_back({what, value_text(*v)});
  };
  const core::Json* p = summary.find("provenance");
  add("erosim version", summary.find("erosim_version"));
  if (p) {
    add("commit", p->find("commit"));
    add("command line", p->find("command_line"));
    add("started (UTC)", p->find("started_utc"));
    add("finished (UTC)", p->find("finished_utc"));
    add("machine", p->find("host"));
    add("threads", p->find("threads"));
  }
  add("case file", summary.find("case_file"));
  std::string s = quantity_table(rows, {"", ""});
  // wall time per phase: the run's own phases, then those the case type reports
  std::vector<std::vector<std::string>> phases;
  if (p)
    if (const core::Json* ph = p->find("phases"); ph && ph->is_object())
      for (const auto& [k, v] : ph->as_object()) phases.push_back({k, value_with_unit(v, "s")});
  for (const char* key : {"flow_time_s", "motion_time_s", "output_time_s", "solve_time_s", "wall_time_s"}) {
    const core::Json* v = summary.find(key);
    if (!v) v = summary.find(std::string("scour.") + key);  // the demo's scour
    if (v && v->is_number()) phases.push_back({quantity_of(key).label, value_with_unit(*v, "s")});
  }
  if (!phases.empty()) s += "<h3>Wall time</h3>\n" + quantity_table(phases, {"phase", "wall time"});
  return s;
}

}  // namespace erosim::cases::report_detail
