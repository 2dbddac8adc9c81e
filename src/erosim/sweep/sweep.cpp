#include "erosim/sweep/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "erosim/cases/case_type.hpp"
#include "erosim/cases/case_util.hpp"
#include "erosim/cases/report.hpp"
#include "erosim/core/config.hpp"
#include "erosim/core/csv.hpp"
#include "erosim/core/error.hpp"
#include "erosim/core/files.hpp"
#include "erosim/core/log.hpp"
#include "erosim/core/plot.hpp"
#include "erosim/core/registry.hpp"
#include "erosim/geotech/erosion_category.hpp"

namespace erosim::sweep {

namespace fs = std::filesystem;

namespace {

/// Names a row id may not take: the sweep's own files and folders in OUTDIR.
const std::set<std::string>& reserved_ids() {
  static const std::set<std::string> r{"plots", "logs", ".", ".."};
  return r;
}

bool valid_id(const std::string& id) {
  if (id.empty() || id.size() > 100 || reserved_ids().count(id)) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

/// TOML literal of a CSV cell: a number or a boolean as written, anything else a quoted string.
std::string toml_literal(const std::string& cell) {
  const std::string t = trim(cell);
  if (t == "true" || t == "false") return t;
  char* end = nullptr;
  std::strtod(t.c_str(), &end);
  if (!t.empty() && end == t.c_str() + t.size() && t.find_first_of("xX") == std::string::npos) return t;
  std::string q = "\"";
  for (char c : t) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

/// The header of a CSV file (the first line that is neither blank nor a comment).
std::vector<std::string> csv_header(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(t);
    std::string c;
    while (std::getline(ss, c, ',')) cols.push_back(trim(c));
    return cols;
  }
  return {};
}

/// Is this InputError about the sweep's value itself: an unknown key, or a value of the wrong type?
bool is_key_or_type_error(const core::InputError& e) {
  const std::string& f = e.found();
  const std::string& x = e.expected();
  if (f.rfind("an unknown key", 0) == 0) return true;
  // the expectations of the typed getters (core/config.cpp), not of the range checks ("a number in
  // [0, 1]")
  static const std::set<std::string> types{"a number",
                                           "an integer",
                                           "true or false",
                                           "a string",
                                           "a string in quotes",
                                           "an array of numbers",
                                           "an array of numbers, e.g. [1.0, 2.0]",
                                           "an array of strings",
                                           "an array of strings, e.g. [\"a\", \"b\"]",
                                           "3 numbers [x, y, z]"};
  return types.count(x) > 0;
}

/// Check every row against the base case: configure the case with the row's values.
void check_rows(const SweepSpec& spec) {
  // The rows' own warnings come when they run (in their logs), not once per row here.
  struct QuietConsole {
    core::LogLevel was = core::Logger::global().console_level();
    QuietConsole() { core::Logger::global().set_console_level(core::LogLevel::error); }
    ~QuietConsole() { core::Logger::global().set_console_level(was); }
  } quiet;
  for (const SweepRow& row : spec.rows) {
    core::Config c = core::Config::from_file(spec.base_case);
    for (std::size_t p = 0; p < spec.parameters.size(); ++p)
      c.apply_override(spec.parameters[p] + "=" + row.values[p]);
    try {
      cases::configure_case(c);
    } catch (const core::InputError& e) {
      const auto it = std::find(spec.parameters.begin(), spec.parameters.end(), e.where().key);
      if (it == spec.parameters.end()) {
        // Not a swept key: the base case itself is wrong (or a value changed what it asks for).
        throw core::InputError(e.where(), e.found() + " (with the values of row '" + row.id + "')",
                               e.expected(), e.hint());
      }
      if (!is_key_or_type_error(e)) continue;  // a range the case rejects: the row fails when it runs
      core::InputLocation loc;
      loc.file = spec.rows_file();
      loc.line = row.line;
      loc.key = *it;
      throw core::InputError(
          loc, "row '" + row.id + "': " + e.found(), e.expected(),
          e.hint().empty() ? "a key and value of the base case " + spec.base_case.string() : e.hint());
    }
  }
}

void read_table(SweepSpec& spec, const core::Section& sw) {
  const std::vector<std::string> header = csv_header(spec.table);
  const core::CsvTable t = core::CsvTable::read(spec.table, header);
  if (t.rows() == 0)
    throw sw.error("table", spec.table.string() + " (no rows)", "a CSV with one row per run");
  const bool has_id = t.has_column("id");
  std::set<std::string> seen_keys;
  for (const auto& c : t.columns()) {
    if (c == "id") continue;
    if (!seen_keys.insert(c).second)
      throw t.error_at(0, c, "the column '" + c + "' twice", "one column per case key");
    spec.parameters.push_back(c);
  }
  if (spec.parameters.empty())
    throw sw.error("table", spec.table.string() + " (only an id column)", "columns named after case keys");
  const int width = static_cast<int>(std::to_string(t.rows()).size());
  std::map<std::string, int> ids;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    SweepRow row;
    row.line = t.line_of(r);
    row.id = has_id ? trim(t.text_column("id")[r]) : fmt::format("r{:0{}}", r + 1, width);
    if (!valid_id(row.id))
      throw t.error_at(r, "id", "'" + row.id + "'",
                       "a folder name of letters, digits, '_', '-' and '.' (not plots or logs)");
    if (auto [it, fresh] = ids.emplace(row.id, row.line); !fresh)
      throw t.error_at(r, "id", "'" + row.id + "' again (first on line " + std::to_string(it->second) + ")",
                       "a different id for every row");
    for (const auto& p : spec.parameters) {
      const std::string cell = trim(t.text_column(p)[r]);
      if (cell.empty()) throw t.error_at(r, p, "an empty cell", "a value for every parameter");
      row.values.push_back(toml_literal(cell));
    }
    spec.rows.push_back(std::move(row));
  }
}

void read_product(SweepSpec& spec, const core::Section& root) {
  const auto params = root.sections("parameter");
  if (params.empty())
    throw root.error("parameter", "no [[parameter]] tables and no [sweep] table",
                     "[[parameter]] key = \"case.key\", values = [...], or [sweep] table = \"rows.csv\"");
  std::vector<std::vector<std::string>> values;
  for (const auto& p : params) {
    const std::string key = p.get_string("key");
    if (std::find(spec.parameters.begin(), spec.parameters.end(), key) != spec.parameters.end())
      throw p.error("key", "'" + key + "' again", "each case key in one [[parameter]]");
    std::vector<std::string> v;
    try {
      for (double x : p.get_doubles("values")) v.push_back(core::format_number(x));
    } catch (const core::InputError&) {
      for (const auto& s : p.get_strings("values")) v.push_back(toml_literal(s));  // names, files
    }
    if (v.empty()) throw p.error("values", "an empty list", "at least one value");
    spec.parameters.push_back(key);
    values.push_back(std::move(v));
  }
  std::size_t n = 1;
  for (const auto& v : values) n *= v.size();
  if (n > 100000) throw root.error("parameter", fmt::format("{} rows", n), "at most 100000 rows");
  const int width = static_cast<int>(std::to_string(n).size());
  for (std::size_t k = 0; k < n; ++k) {
    SweepRow row;
    row.id = fmt::format("r{:0{}}", k + 1, width);
    std::size_t rest = k;
    row.values.resize(values.size());
    for (std::size_t p = values.size(); p-- > 0;) {  // the last parameter varies fastest
      row.values[p] = values[p][rest % values[p].size()];
      rest /= values[p].size();
    }
    spec.rows.push_back(std::move(row));
  }
}

}  // namespace

std::string SweepSpec::rows_file() const {
  return (table.empty() ? file : table).string();
}

std::vector<std::string> SweepSpec::run_arguments(std::size_t k, const fs::path& outdir, int threads) const {
  std::vector<std::string> a{"run", base_case.string(), "-o", (outdir / rows[k].id).string()};
  if (!row_plots) a.push_back("--no-plots");
  for (std::size_t p = 0; p < parameters.size(); ++p) {
    a.push_back("--set");
    a.push_back(parameters[p] + "=" + rows[k].values[p]);
  }
  if (threads > 0) {
    a.push_back("--threads");
    a.push_back(std::to_string(threads));
  }
  return a;
}

SweepSpec read_sweep(const fs::path& file) {
  core::Config cfg = core::Config::from_file(file);
  const core::Section root = cfg.root();
  const core::Section sw = root.section("sweep");
  SweepSpec spec;
  spec.file = file;
  spec.base_case = fs::absolute(sw.get_file("case"));
  spec.results = sw.has("results") ? sw.get_strings("results") : std::vector<std::string>{};
  spec.row_plots = sw.get_bool_or("row_plots", false);
  const bool has_product = root.has("parameter");
  if (auto t = sw.maybe_file("table")) {
    if (has_product)
      throw sw.error("table", "both a table and [[parameter]] lists",
                     "one of them: the rows or their product");
    spec.table = fs::absolute(*t);
    read_table(spec, sw);
  } else {
    read_product(spec, root);
  }
  cfg.reject_unknown();
  check_rows(spec);
  return spec;
}

// ---------------------------------------------------------------------------------------------
// Outcomes, on disk: OUTDIR/<id>/summary.json (done), OUTDIR/logs/<id>.args (the run's arguments
// without the thread count), OUTDIR/logs/<id>.status ("done" or "failed" and the error's first line),
// OUTDIR/logs/<id>.txt (the run's console).

namespace {

std::string read_text(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string args_text(const std::vector<std::string>& args);  // runner.cpp

RowOutcome read_outcome(const SweepSpec& spec, std::size_t k, const fs::path& outdir) {
  RowOutcome o;
  const std::string& id = spec.rows[k].id;
  const fs::path logs = outdir / "logs";
  const fs::path args_file = logs / (id + ".args");
  const std::string want = args_text(spec.run_arguments(k, outdir, 0));
  const bool same_args = fs::exists(args_file) && read_text(args_file) == want;
  const fs::path summary = outdir / id / "summary.json";
  if (fs::exists(summary)) {
    if (!same_args) {
      core::InputLocation loc;
      loc.file = spec.rows_file();
      loc.line = spec.rows[k].line;
      loc.key = id;
      throw core::InputError(loc, (outdir / id).string() + " holds a finished run with other parameters",
                             "a new output directory for a changed sweep (or remove that folder)");
    }
    o.status = RowOutcome::Status::done;
    o.summary = core::Json::parse(read_text(summary));
    if (const core::Json* w = o.summary.find("wall_time_s"); w && w->is_number())
      o.wall_time_s = w->as_double();
    return o;
  }
  const fs::path status = logs / (id + ".status");
  if (same_args && fs::exists(status)) {
    std::istringstream in(read_text(status));
    std::string word, message;
    std::getline(in, word);
    std::getline(in, message);
    if (word == "failed") {
      o.status = RowOutcome::Status::failed;
      o.message = message;
    }
  }
  return o;
}

// ---------------------------------------------------------------------------------------------
// Report

namespace {

/// A summary value as CSV text: numbers shortest round-trip, strings and booleans as they are
/// (commas and quotes replaced so the cell stays one cell).
std::string cell_text(const core::Json* v) {
  if (!v || v->is_null()) return "";
  if (v->is_number()) return core::format_number(v->as_double());
  if (v->is_bool()) return v->as_bool() ? "true" : "false";
  std::string s = v->is_string() ? v->as_string() : v->dump(-1);
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '"') c = c == ',' ? ';' : ' ';
  return s;
}

std::string unquote(const std::string& literal) {
  if (literal.size() >= 2 && literal.front() == '"' && literal.back() == '"')
    return literal.substr(1, literal.size() - 2);
  return literal;
}

std::string status_text(const RowOutcome& o) {
  switch (o.status) {
    case RowOutcome::Status::done:
      return "done";
    case RowOutcome::Status::failed: {
      std::string m = o.message;
      for (char& c : m)
        if (c == ',' || c == '"' || c == '\n') c = c == ',' ? ';' : ' ';
      return "failed: " + m;
    }
    default:
      return "pending";
  }
}

bool numeric(const std::string& literal, double& x) {
  char* end = nullptr;
  x = std::strtod(literal.c_str(), &end);
  return !literal.empty() && end == literal.c_str() + literal.size();
}

}  // namespace

void write_table(const SweepSpec& spec, const std::vector<RowOutcome>& outcomes, const fs::path& outdir) {
  std::vector<std::string> header{"id"};
  for (const auto& p : spec.parameters) header.push_back(p);
  for (const auto& r : spec.results) header.push_back(r);
  header.push_back("status");
  header.push_back("wall_time_s");
  core::CsvWriter w(outdir / "sweep.csv", header);
  for (std::size_t k = 0; k < spec.rows.size(); ++k) {
    std::vector<std::string> cells{spec.rows[k].id};
    for (const auto& v : spec.rows[k].values) cells.push_back(unquote(v));
    const RowOutcome& o = outcomes[k];
    for (const auto& r : spec.results)
      cells.push_back(o.status == RowOutcome::Status::done ? cell_text(o.summary.find(r)) : "");
    cells.push_back(status_text(o));
    cells.push_back(o.status == RowOutcome::Status::pending ? "" : core::format_number(o.wall_time_s));
    w.row_text(cells);
  }
  w.close();
}

std::vector<double> main_effects(const SweepSpec& spec, const std::vector<RowOutcome>& outcomes,
                                 const std::string& result) {
  std::vector<double> effects(spec.parameters.size(), 0.0);
  double magnitude = 0;
  int n = 0;
  std::vector<double> y(spec.rows.size(), NAN);
  for (std::size_t k = 0; k < spec.rows.size(); ++k) {
    if (outcomes[k].status != RowOutcome::Status::done) continue;
    const core::Json* v = outcomes[k].summary.find(result);
    if (!v || !v->is_number()) continue;
    y[k] = v->as_double();
    magnitude += std::abs(y[k]), ++n;
  }
  if (n == 0 || magnitude == 0) return effects;
  magnitude /= n;
  for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
    // the mean of the result at each value of the parameter (a main effect)
    std::map<std::string, std::pair<double, int>> by_value;
    for (std::size_t k = 0; k < spec.rows.size(); ++k)
      if (std::isfinite(y[k])) {
        auto& s = by_value[spec.rows[k].values[p]];
        s.first += y[k], ++s.second;
      }
    if (by_value.size() < 2) continue;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& [value, s] : by_value) {
      const double mean = s.first / s.second;
      lo = std::min(lo, mean), hi = std::max(hi, mean);
    }
    effects[p] = (hi - lo) / magnitude;
  }
  return effects;
}

namespace {
/// The rows' erosion functions (numerical_efa.csv of every finished numerical_efa row, the resolved
/// rates) on the velocity and the shear-stress chart; returns the PNGs written.
std::vector<std::string> plot_erosion_function_family(const SweepSpec& spec,
                                                      const std::vector<RowOutcome>& outcomes,
                                                      const fs::path& outdir) {
  std::vector<std::string> written;
  for (const bool by_v : {true, false}) {
    const auto basis = by_v ? geotech::ErosionBasis::velocity : geotech::ErosionBasis::shear_stress;
    core::PlotSpec p = cases::erosion_chart_plot(
        geotech::erosion_chart(basis), by_v ? "Erosion functions of the sweep (numerical EFA)"
                                            : "Erosion functions of the sweep (numerical EFA, Moody shear)");
    for (std::size_t k = 0; k < spec.rows.size(); ++k) {
      const core::Json* type = outcomes[k].summary.find("case_type");
      if (outcomes[k].status != RowOutcome::Status::done || !type || type->as_string() != "numerical_efa")
        continue;
      const fs::path csv = outdir / spec.rows[k].id / "numerical_efa.csv";
      if (!fs::exists(csv)) continue;
      const auto t = core::CsvTable::read(csv, {"status"});
      std::string label;
      for (std::size_t q = 0; q < spec.parameters.size(); ++q)
        label += (q ? ", " : "") + spec.parameters[q] + " = " + spec.rows[k].values[q];
      std::replace(label.begin(), label.end(), '_', ' ');
      core::PlotSeries s{label, {}, {}, "linespoints", "pt 7 ps 1.1 lw 1.5"};
      const auto& x = t.column(by_v ? "velocity_m_per_s" : "shear_stress_moody_pa");
      const auto& z = t.column("rate_mm_per_hr");
      const auto& status = t.text_column("status");
      for (std::size_t i = 0; i < t.rows(); ++i)
        if (status[i] == "measured" && z[i] > 0) s.x.push_back(x[i]), s.y.push_back(z[i]);
      if (!s.x.empty()) p.series.push_back(std::move(s));
    }
    if (p.series.empty()) continue;
    const std::string stem = by_v ? "erosion_functions_velocity" : "erosion_functions_shear";
    if (core::render_plot(p, outdir / "plots" / stem)) written.push_back("plots/" + stem + ".png");
  }
  return written;
}
}  // namespace

core::Json write_report(const SweepSpec& spec, const std::vector<RowOutcome>& outcomes,
                        const fs::path& outdir, bool plots) {
  write_table(spec, outcomes, outdir);
  core::Json files = core::Json::array();
  files.push_back("sweep.csv");

  // Sensitivity: for each result, the parameters ranked by their main effect.
  core::Json ranking = core::Json::object();
  {
    core::CsvWriter w(outdir / "sensitivity.csv", {"result", "parameter", "main_effect", "rank"});
    for (const auto& r : spec.results) {
      const std::vector<double> e = main_effects(spec, outcomes, r);
      std::vector<std::size_t> order(e.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return e[a] > e[b]; });
      core::Json ranked = core::Json::array();
      for (std::size_t rank = 0; rank < order.size(); ++rank) {
        const std::size_t p = order[rank];
        w.row_text({r, spec.parameters[p], core::format_number(e[p]), std::to_string(rank + 1)});
        core::Json item = core::Json::object();
        item["parameter"] = spec.parameters[p];
        item["main_effect"] = e[p];
        ranked.push_back(item);
      }
      ranking[r] = ranked;
    }
    w.close();
    files.push_back("sensitivity.csv");
  }

  // Each result against each numeric parameter, one point per finished row.
  if (plots && core::plotting_available()) {
    fs::create_directories(outdir / "plots");
    for (const auto& r : spec.results)
      for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
        core::PlotSeries s{"rows", {}, {}, "points", "pt 7 ps 1.2"};
        for (std::size_t k = 0; k < spec.rows.size(); ++k) {
          double x = 0;
          const core::Json* v = outcomes[k].summary.find(r);
          if (outcomes[k].status != RowOutcome::Status::done || !v || !v->is_number() ||
              !numeric(spec.rows[k].values[p], x))
            continue;
          s.x.push_back(x), s.y.push_back(v->as_double());
        }
        if (s.x.empty()) continue;
        core::PlotSpec q;
        q.title = fmt::format("{} against {}", r, spec.parameters[p]);
        q.xlabel = spec.parameters[p];
        q.ylabel = r;
        std::replace(q.title.begin(), q.title.end(), '_', ' ');  // gnuplot takes '_' for a subscript
        std::replace(q.xlabel.begin(), q.xlabel.end(), '_', ' ');
        std::replace(q.ylabel.begin(), q.ylabel.end(), '_', ' ');
        q.series.push_back(s);
        std::string stem = r + "_vs_" + spec.parameters[p];
        for (char& c : stem)
          if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
        if (core::render_plot(q, outdir / "plots" / stem)) files.push_back("plots/" + stem + ".png");
      }
  }

  // A numerical-EFA sweep (§5.1.2-5.1.6, Figs 5-2..5-15): the family of erosion functions, one per
  // row, on Briaud's category charts.
  if (plots && core::plotting_available())
    for (const auto& stem : plot_erosion_function_family(spec, outcomes, outdir)) files.push_back(stem);

  core::Json summary = core::Json::object();
  summary["case_type"] = "sweep";
  summary["sweep_file"] = spec.file.string();
  summary["base_case"] = spec.base_case.string();
  int done = 0, failed = 0, pending = 0;
  for (const auto& o : outcomes)
    (o.status == RowOutcome::Status::done     ? done
     : o.status == RowOutcome::Status::failed ? failed
                                              : pending)++;
  summary["rows"] = static_cast<double>(spec.rows.size());
  summary["done"] = done;
  summary["failed"] = failed;
  summary["pending"] = pending;
  core::Json params = core::Json::array();
  for (const auto& p : spec.parameters) params.push_back(p);
  summary["parameters"] = params;
  summary["sensitivity"] = ranking;
  files.push_back("summary.json");
  summary["files"] = files;
  summary["erosim_version"] = EROSIM_VERSION;
  summary["provenance"] = cases::run_provenance(core::Json::object(), core::Json::object(), 0, "");
  if (pending == 0) {
    core::write_file_atomic(outdir / "summary.json", summary.dump() + "\n");
    cases::write_report_after_run(outdir);  // after the summary, like a run's
  } else {
    std::error_code ec;
    fs::remove(outdir / "report.html", ec);  // an unfinished sweep has no report
  }
  return summary;
}

std::string progress_line(const std::vector<RowOutcome>& outcomes, int finished_here, double elapsed_s) {
  int done = 0, failed = 0, left = 0;
  for (const auto& o : outcomes)
    (o.status == RowOutcome::Status::done ? done : o.status == RowOutcome::Status::failed ? failed : left)++;
  std::string s = fmt::format("{}/{} done, {} failed, {} left", done, outcomes.size(), failed, left);
  if (left > 0 && finished_here > 0 && elapsed_s > 0) {
    // the rows this run has finished set the pace (with as many at once as it runs)
    const double eta = elapsed_s / finished_here * left;
    s += eta < 90 ? fmt::format("; about {:.0f} s to go", eta)
                  : fmt::format("; about {:.0f} min to go", eta / 60);
  }
  return s;
}

}  // namespace erosim::sweep
