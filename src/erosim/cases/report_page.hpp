#pragma once
// The pieces the run report and the sweep report share (report.cpp, report_sweep.cpp): the page
// frame and style, quantities and units from the key names, JSON values as tables, the plots
// of a folder as inline SVG, CSV files as tables with a link, the warnings of log.txt.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "erosim/core/json.hpp"

namespace erosim::cases::report_detail {

/// A summary key read as a quantity: "final_max_depth_mm" -> {"final max depth", "mm"}.
struct Quantity {
  std::string label, unit;
};
Quantity quantity_of(const std::string& key);

/// A JSON value as text for a person: numbers to 4 significant digits, yes/no, lists shortened.
std::string value_text(const core::Json& v);

/// The value with its unit ("7.94 mm", "III", "yes").
std::string value_with_unit(const core::Json& v, const std::string& unit);

/// The CSS class of a verdict's badge: good (stable, converged), bad (unstable, not converged),
/// mid (transitional), or plain.
std::string verdict_class(const core::Json& v);

/// The start of the page (doctype, head with the style, the title block) and its end.
std::string page_start(const std::string& title, const std::string& subtitle,
                       const std::vector<std::pair<std::string, std::string>>& contents);
std::string page_end(const std::string& generated_by_html);

/// A table of (label, value, unit) rows.
std::string quantity_table(const std::vector<std::vector<std::string>>& rows,
                           const std::vector<std::string>& header);

/// The whole of a JSON object as nested tables (arrays of objects as one table).
std::string json_html(const core::Json& v, int depth = 0);

/// The plots of `dir` among `files` (paths relative to `dir`): each SVG inline, a PNG without an
/// SVG as an image, each with its title and links to the PNG and the gnuplot script. `prefix`
/// keeps the SVG ids of the page apart. Empty when there are none.
std::string plots_html(const std::filesystem::path& dir, const std::vector<std::string>& files,
                       const std::string& prefix);

/// The CSV file `rel` of `dir` as a table (long files: evenly spaced rows, the last included) with
/// a link to the file. `caption` goes above it.
std::string csv_html(const std::filesystem::path& dir, const std::string& rel, const std::string& caption,
                     std::size_t max_rows = 30);

/// The warnings in a log.txt, each once, in the order first given.
std::vector<std::string> log_warnings(const std::filesystem::path& log);

/// The provenance table of summary.json's `provenance` (and the case's own wall times).
std::string provenance_html(const core::Json& summary);

/// A relative path as a URL in the page (each segment percent-encoded where it needs it).
std::string url_of(const std::string& rel);

/// Read a whole file ("" when it cannot be read).
std::string read_all(const std::filesystem::path& file);

}  // namespace erosim::cases::report_detail
