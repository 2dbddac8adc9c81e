// report.html of a sweep folder (issue 19): the rows of sweep.csv, each linked to its case's own
// report, the sensitivity ranking and the plots of each result against each parameter.
#include <fmt/format.h>

#include <fstream>

#include "erosim/cases/report_page.hpp"
#include "erosim/core/csv.hpp"
#include "erosim/core/html.hpp"

namespace erosim::cases {

namespace fs = std::filesystem;
using core::html_escape;
using namespace report_detail;

namespace {

/// sweep.csv with the id of each row linked to the row's report (where the row finished).
std::string rows_html(const fs::path& dir) {
  std::ifstream in(dir / "sweep.csv");
  std::string line;
  if (!std::getline(in, line)) return "<p class=\"note\">No sweep.csv in this folder.</p>\n";
  const std::vector<std::string> header = core::split_csv_line(line);
  std::string s =
      "<p class=\"note\">One row per case: <a href=\"sweep.csv\">sweep.csv</a>. Each id links to "
      "that case's own report.</p>\n<table>\n<tr>";
  for (const auto& h : header) {
    const Quantity q = quantity_of(h);
    s += "<th>" + html_escape(h == "id" ? h : q.label) +
         (q.unit.empty() ? "" : " (" + html_escape(q.unit) + ")") + "</th>";
  }
  s += "</tr>\n";
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = core::split_csv_line(line);
    s += "<tr>";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string& c = cells[i];
      if (i == 0) {
        const bool linked = fs::is_regular_file(dir / c / "report.html");
        s += "<td>" +
             (linked ? "<a href=\"" + url_of(c + "/report.html") + "\">" + html_escape(c) + "</a>"
                     : html_escape(c)) +
             "</td>";
        continue;
      }
      char* end = nullptr;
      const double x = std::strtod(c.c_str(), &end);
      const bool num = !c.empty() && end == c.c_str() + c.size();
      const std::string cls = i + 2 == cells.size() ? (c == "done"                 ? " class=\"good\""
                                                       : c.rfind("failed", 0) == 0 ? " class=\"bad\""
                                                                                   : "")
                              : num                 ? " class=\"num\""
                                                    : "";
      s += "<td" + cls + ">" + html_escape(num ? fmt::format("{:.5g}", x) : c) + "</td>";
    }
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

}  // namespace

std::string sweep_report_html(const fs::path& dir, const core::Json& summary) {
  std::vector<std::string> files;
  if (const core::Json* f = summary.find("files"); f && f->is_array())
    for (const auto& e : f->as_array())
      if (e.is_string()) files.push_back(e.as_string());
  const std::string sweep_file = summary.find("sweep_file") ? value_text(*summary.find("sweep_file")) : "";
  const std::string title = "Sweep " + fs::path(sweep_file).filename().string();
  std::string subtitle =
      "base case " + (summary.find("base_case") ? value_text(*summary.find("base_case")) : "");
  if (const core::Json* fin = summary.find("provenance.finished_utc"))
    subtitle += " · finished " + value_text(*fin);
  subtitle += " · erosim " EROSIM_VERSION;

  std::vector<std::vector<std::string>> head;
  for (const char* k : {"rows", "done", "failed", "pending"})
    if (const core::Json* v = summary.find(k)) head.push_back({k, value_text(*v)});
  std::string results = "<table class=\"headline\">\n";
  for (const auto& r : head)
    results +=
        "<tr><td>" + html_escape(r[0]) + "</td><td class=\"value\">" + html_escape(r[1]) + "</td></tr>\n";
  results += "</table>\n";
  // the parameter each result is most sensitive to
  if (const core::Json* sens = summary.find("sensitivity"); sens && sens->is_object()) {
    std::string items;
    for (const auto& [result, ranked] : sens->as_object())
      if (ranked.is_array() && !ranked.as_array().empty())
        if (const core::Json* p = ranked.as_array().front().find("parameter"))
          items += "<li>" + html_escape(quantity_of(result).label) + ": most sensitive to <code>" +
                   html_escape(value_text(*p)) + "</code> (main effect " +
                   html_escape(value_text(*ranked.as_array().front().find("main_effect"))) + ")</li>\n";
    if (!items.empty()) results += "<ul>\n" + items + "</ul>\n";
  }

  std::vector<std::string> plot_files;
  for (const auto& f : files)
    if (f.rfind("plots/", 0) == 0) plot_files.push_back(f);
  const std::string plots = plots_html(dir, plot_files, "s");
  const std::string sensitivity = csv_html(dir, "sensitivity.csv", "Main effects", 200) +
                                  "<p class=\"note\">The main effect of a parameter on a result is the range "
                                  "of the result's mean over the "
                                  "parameter's values, over the mean magnitude of the result.</p>\n";

  std::vector<std::pair<std::string, std::string>> contents{
      {"results", "Results"}, {"rows", "Cases"}, {"sensitivity", "Sensitivity"}};
  if (!plots.empty()) contents.emplace_back("plots", "Plots");
  contents.emplace_back("provenance", "Provenance");
  std::string s = page_start(title, subtitle, contents);
  s += "<section id=\"results\"><h2>Results</h2>\n" + results + "</section>\n";
  s += "<section id=\"rows\"><h2>Cases</h2>\n" + rows_html(dir) + "</section>\n";
  s += "<section id=\"sensitivity\"><h2>Sensitivity</h2>\n" + sensitivity + "</section>\n";
  if (!plots.empty()) s += "<section id=\"plots\"><h2>Plots</h2>\n" + plots + "</section>\n";
  std::string prov = provenance_html(summary);
  if (!sweep_file.empty())
    prov += "<p class=\"note\">Sweep file <span class=\"mono\">" + html_escape(sweep_file) + "</span>.</p>\n";
  s += "<section id=\"provenance\"><h2>Provenance</h2>\n" + prov + "</section>\n";
  s += page_end("Written by erosim " EROSIM_VERSION " from the files of this folder; <code>erosim report " +
                html_escape(dir.filename().string()) + "</code> writes it again.");
  return s;
}

}  // namespace erosim::cases
