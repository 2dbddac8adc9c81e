// Case type `erosion_function` (SPEC §4.1): evaluate an erosion function, classify a measured one
// on Briaud's erosion-category chart, and draw both on the chart.
//
//   [erosion_function]  model = "linear" | "table" | ... plus the model's keys
//   [evaluate]          shear_stress_pa = [...]                       (velocity_m_per_s for velocity EFs)
//                       or shear_stress_range_pa = [lo, hi] with points = 31 (log-spaced)
//   [classify]          file = "efa.csv"   (rate_mm_per_hr with shear_stress_pa and/or velocity_m_per_s)
#include <algorithm>
#include <cmath>
#include <optional>

#include "erosim/cases/calculators.hpp"
#include "erosim/cases/case_util.hpp"
#include "erosim/core/csv.hpp"
#include "erosim/core/log.hpp"
#include "erosim/core/plot.hpp"
#include "erosim/geotech/erosion_category.hpp"
#include "erosim/geotech/erosion_function.hpp"

namespace erosim::cases {
namespace {

using geotech::ErosionBasis;
using geotech::ErosionChart;

std::string range_key(ErosionBasis b) {
  return b == ErosionBasis::shear_stress ? "shear_stress_range_pa" : "velocity_range_m_per_s";
}
ErosionBasis other(ErosionBasis b) {
  return b == ErosionBasis::shear_stress ? ErosionBasis::velocity : ErosionBasis::shear_stress;
}
std::string axis_label(ErosionBasis b) {
  return b == ErosionBasis::shear_stress ? "shear stress {/Symbol t} (Pa)" : "mean flow velocity v (m/s)";
}

// Literal text in gnuplot's enhanced mode (titles are enhanced text: '_' would start a subscript).
std::string gp_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~') out += '\\';
    out += c;
  }
  return out;
}

std::vector<double> log_space(double lo, double hi, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i)
    v[i] = n == 1 ? lo : lo * std::pow(hi / lo, static_cast<double>(i) / static_cast<double>(n - 1));
  return v;
}

/// Measured points to classify, on one or both charts.
struct Measured {
  std::filesystem::path file;
  std::vector<double> rate_mm_per_hr;
  std::optional<std::vector<double>> stress, velocity;
  const std::vector<double>* x(ErosionBasis b) const {
    const auto& o = b == ErosionBasis::shear_stress ? stress : velocity;
    return o ? &*o : nullptr;
  }
};

Measured read_measured(const core::Section& s) {
  Measured m;
  m.file = s.get_file("file");
  const core::CsvTable t = core::CsvTable::read(m.file);
  m.rate_mm_per_hr = t.column("rate_mm_per_hr");
  for (std::size_t i = 0; i < m.rate_mm_per_hr.size(); ++i)
    if (!(m.rate_mm_per_hr[i] >= 0) || !std::isfinite(m.rate_mm_per_hr[i]))
      throw t.error_at(i, "rate_mm_per_hr", core::format_number(m.rate_mm_per_hr[i]), "a rate >= 0");
  for (ErosionBasis b : {ErosionBasis::shear_stress, ErosionBasis::velocity}) {
    const std::string col = geotech::basis_column(b);
    if (!t.has_column(col)) continue;
    t.require_positive(col);
    (b == ErosionBasis::shear_stress ? m.stress : m.velocity) = t.column(col);
  }
  if (!m.stress && !m.velocity)
    throw s.error("file", "columns " + core::join(t.columns()) + " in " + m.file.string(),
                  "a CSV with rate_mm_per_hr and shear_stress_pa and/or velocity_m_per_s");
  if (m.rate_mm_per_hr.empty())
    throw s.error("file", "no data rows in " + m.file.string(), "at least one point");
  return m;
}

core::Json roman_array(const std::vector<int>& categories) {
  core::Json a = core::Json::array();
  for (int k : categories) a.push_back(geotech::category_roman(k));
  return a;
}

core::PlotSpec chart_plot(const ErosionChart& chart, const std::string& title) {
  return erosion_chart_plot(chart, title);
}

/// [erosion_function] + [evaluate] + [classify]
class ErosionFunctionCase final : public CaseType {
 public:
  void configure(const core::Section& root) override {
    const core::Section ef = root.section("erosion_function");
    ef_ = geotech::make_erosion_function(ef);
    model_ = ef.get_string("model");
    const ErosionBasis b = ef_->basis();
    const std::string col = geotech::basis_column(b);

    const core::Section ev = root.section_or_empty("evaluate");
    for (const std::string& wrong : {geotech::basis_column(other(b)), range_key(other(b))})
      if (ev.has(wrong))
        throw ev.error(wrong, wrong,
                       col + " or " + range_key(b) + " (this erosion function is a function of " + col + ")");
    if (ev.has(col) && ev.has(range_key(b)))
      throw ev.error(range_key(b), "both " + col + " and " + range_key(b), "one of them");
    if (ev.has(col)) {
      x_ = ev.get_doubles(col);
      if (x_.empty()) throw ev.error(col, "an empty list", "at least one value");
      for (double v : x_)
        if (!(v >= 0) || !std::isfinite(v)) throw ev.error(col, core::format_number(v), "values >= 0");
    } else {
      double lo = 0, hi = 0;
      if (ev.has(range_key(b))) {
        const auto r = ev.get_doubles(range_key(b));
        if (r.size() != 2 || !(r[0] > 0) || !(r[1] > r[0]))
          throw ev.error(range_key(b),
                         "[" + core::join([&] {
                           std::vector<std::string> t;
                           for (double v : r) t.push_back(core::format_number(v));
                           return t;
                         }()) +
                             "]",
                         "[low, high] with 0 < low < high");
        lo = r[0];
        hi = r[1];
      } else {
        std::tie(lo, hi) = default_range();
      }
      const auto n = ev.get_int_in_range_or("points", 2, 100000, 31);
      x_ = log_space(lo, hi, static_cast<std::size_t>(n));
    }
    if (auto c = root.maybe_section("classify")) measured_ = read_measured(*c);
  }

  core::Json run(RunContext& ctx) override {
    const ErosionBasis b = ef_->basis();
    const std::string col = geotech::basis_column(b);
    std::vector<double> rates;
    rates.reserve(x_.size());
    for (double x : x_) rates.push_back(ef_->rate_mm_per_hr(x));

    core::Json r = core::Json::object();
    r["model"] = model_;
    r["erosion_function"] = ef_->describe();
    r["basis"] = geotech::basis_name(b);
    if (b == ErosionBasis::shear_stress)
      r["critical_shear_stress_pa"] = ef_->critical_shear_stress_pa();
    else
      r["critical_velocity_m_per_s"] = ef_->critical_velocity_m_per_s();
    r[col] = x_;
    r["rates_mm_per_hr"] = rates;

    // Classification: the measured points when given, else the evaluated erosion function.
    std::vector<std::pair<ErosionBasis, geotech::Classification>> classes;
    if (measured_) {
      for (ErosionBasis cb : {b, other(b)})
        if (const auto* mx = measured_->x(cb))
          classes.emplace_back(cb,
                               geotech::classify(geotech::erosion_chart(cb), *mx, measured_->rate_mm_per_hr));
    } else {
      classes.emplace_back(b, geotech::classify(geotech::erosion_chart(b), x_, rates));
    }
    const auto& [main_basis, main] = classes.front();
    r["classified"] = measured_ ? "measured" : "erosion_function";
    r["category_chart"] = geotech::basis_name(main_basis);
    r["category"] = geotech::category_roman(main.overall);
    r["category_description"] = geotech::category_description(main.overall);
    r["categories"] = roman_array(main.categories);
    for (const auto& [cb, c] : classes)
      r["category_" + geotech::basis_name(cb)] = geotech::category_roman(c.overall);
    if (main.overall == 0)
      core::log_warning("no classified point erodes (all rates are 0): no erosion category can be given");

    if (ctx.out) {
      write_csv(*ctx.out, "erosion_function.csv", {col, "rate_mm_per_hr"}, [&](core::CsvWriter& w) {
        for (std::size_t i = 0; i < x_.size(); ++i) w.row({x_[i], rates[i]});
      });
      write_classification(ctx, classes, rates);
      if (ctx.plots) plot(ctx);
    }
    return r;
  }

 private:
  // Default evaluation range: a measured table's own range; otherwise from half the critical value
  // up to where the chart ends (three decades of stress, or the whole velocity axis).
  std::pair<double, double> default_range() const {
    if (const auto* t = dynamic_cast<const geotech::TableErosionFunction*>(ef_.get()))
      return {t->x().front(), t->x().back()};
    const ErosionChart& chart = geotech::erosion_chart(ef_->basis());
    const double c = ef_->critical_value();
    double lo = c > 0 ? 0.5 * c : chart.x_min;
    double hi = ef_->basis() == ErosionBasis::shear_stress ? (c > 0 ? 1000.0 * c : 1000.0) : chart.x_max;
    hi = std::min(hi, chart.x_max);
    if (!(hi > lo)) hi = 10.0 * lo;
    return {lo, hi};
  }

  void write_classification(RunContext& ctx,
                            const std::vector<std::pair<ErosionBasis, geotech::Classification>>& classes,
                            const std::vector<double>& rates) const {
    std::vector<std::string> header;
    std::vector<const std::vector<double>*> xs;
    const std::vector<double>* rr = measured_ ? &measured_->rate_mm_per_hr : &rates;
    for (ErosionBasis cb : {ErosionBasis::shear_stress, ErosionBasis::velocity}) {
      const std::vector<double>* x = measured_ ? measured_->x(cb) : (cb == ef_->basis() ? &x_ : nullptr);
      if (!x) continue;
      header.push_back(geotech::basis_column(cb));
      xs.push_back(x);
    }
    header.push_back("rate_mm_per_hr");
    for (const auto& [cb, c] : classes) header.push_back("category_" + geotech::basis_name(cb));
    write_csv(*ctx.out, "classification.csv", header, [&](core::CsvWriter& w) {
      for (std::size_t i = 0; i < rr->size(); ++i) {
        std::vector<std::string> cells;
        for (const auto* x : xs) cells.push_back(core::format_number((*x)[i]));
        cells.push_back(core::format_number((*rr)[i]));
        for (const auto& [cb, c] : classes) cells.push_back(geotech::category_roman(c.categories[i]));
        w.row_text(cells);
      }
    });
  }

  void plot(RunContext& ctx) const {
    const ErosionBasis b = ef_->basis();
    const ErosionChart& chart = geotech::erosion_chart(b);
    core::PlotSpec p = chart_plot(chart, "Erosion function on Briaud's erosion-category chart");
    // The function as a dense curve over the evaluated range (eroding part only: log axes).
    const double lo = *std::min_element(x_.begin(), x_.end()), hi = *std::max_element(x_.begin(), x_.end());
    core::PlotSeries curve{
        .title = gp_text(ef_->describe()), .style = "lines", .options = "lw 2.5 lc rgb 'black'"};
    if (lo > 0 && hi > lo)
      for (double x : log_space(lo, hi, 300)) {
        const double z = ef_->rate_mm_per_hr(x);
        if (z > 0) {
          curve.x.push_back(x);
          curve.y.push_back(z);
        }
      }
    if (!curve.x.empty()) p.series.push_back(std::move(curve));
    const auto measured_series = [this](ErosionBasis cb) {
      core::PlotSeries s{.title = gp_text("measured (" + measured_->file.filename().string() + ")"),
                         .style = "points",
                         .options = "pt 7 ps 1.3 lc rgb '#1f3a93'"};
      const auto& mx = *measured_->x(cb);
      for (std::size_t i = 0; i < mx.size(); ++i)
        if (measured_->rate_mm_per_hr[i] > 0) {
          s.x.push_back(mx[i]);
          s.y.push_back(measured_->rate_mm_per_hr[i]);
        }
      return s;
    };
    if (measured_ && measured_->x(b)) p.series.push_back(measured_series(b));
    save_plot(ctx, p, "erosion_function");
    // A measured EF given on the other abscissa too: its own chart.
    if (measured_ && measured_->x(other(b))) {
      core::PlotSpec q =
          chart_plot(geotech::erosion_chart(other(b)), "Measured erosion function on Briaud's chart");
      q.series.push_back(measured_series(other(b)));
      save_plot(ctx, q, "classification_" + geotech::basis_name(other(b)));
    }
  }

  std::unique_ptr<geotech::ErosionFunction> ef_;
  std::string model_;
  std::vector<double> x_;
  std::optional<Measured> measured_;
};

}  // namespace

void register_erosion_function_cases(CaseRegistry& r) {
  r.add({.name = "erosion_function",
         .aliases = {"ef"},
         .doc = "evaluate an erosion function and classify a measured one on Briaud's erosion-category chart",
         .params = {{"erosion_function.model", "-", "", "table|linear|power_law|expression|category",
                     "erosion-function form, plus its keys (erosim describe <form>)"},
                    {"evaluate.shear_stress_pa", "Pa", "optional", "list >= 0",
                     "stresses to evaluate at (velocity_m_per_s for velocity EFs)"},
                    {"evaluate.shear_stress_range_pa", "Pa", "from the critical value", "[lo, hi]",
                     "log-spaced range instead of a list (velocity_range_m_per_s)"},
                    {"evaluate.points", "-", "31", "[2, 100000]", "number of points in the range"},
                    {"classify.file", "-", "optional", "CSV",
                     "measured EF: rate_mm_per_hr with shear_stress_pa and/or velocity_m_per_s"}},
         .reference = "Briaud (2008); Briaud (2013); NCHRP Report 915 (2019); dissertation §2.4"},
        [] { return std::make_unique<ErosionFunctionCase>(); });
}

// The erosion-category chart with its six shaded, labelled bands (SPEC §2: "erosion function on the
// erosion-category chart").
core::PlotSpec erosion_chart_plot(const geotech::ErosionChart& chart, const std::string& title) {
  core::PlotSpec p;
  p.title = title;
  p.xlabel = axis_label(chart.basis);
  p.ylabel = "erosion rate (mm/hr)";
  p.logx = p.logy = true;
  p.xrange = std::pair{chart.x_min, chart.x_max};
  p.yrange = std::pair{chart.rate_min_mm_per_hr, chart.rate_max_mm_per_hr};
  p.key = "below";
  static const char* colours[] = {"#d7301f", "#fc8d59", "#fdcc8a", "#d9f0a3", "#78c679", "#2b8cbe"};
  p.commands.push_back("set format x '10^{%L}'\nset format y '10^{%L}'");
  for (int k = 1; k <= geotech::erosion_category_count; ++k) {
    const auto poly = geotech::category_polygon(chart, k);
    if (poly.size() < 3) continue;
    std::string cmd = "set object " + std::to_string(k) + " polygon from ";
    double lx = 0, ly = 0;
    for (std::size_t i = 0; i <= poly.size(); ++i) {
      const auto& q = poly[i % poly.size()];
      if (i) cmd += " to ";
      cmd += core::format_number(q[0]) + "," + core::format_number(q[1]);
      if (i < poly.size()) {
        lx += std::log10(q[0]);
        ly += std::log10(q[1]);
      }
    }
    cmd += " fc rgb '" + std::string(colours[k - 1]) +
           "' fillstyle transparent solid 0.45 border lc rgb '#808080' behind";
    p.commands.push_back(cmd);
    const double n = static_cast<double>(poly.size());
    p.commands.push_back("set label " + std::to_string(k) + " '" + geotech::category_roman(k) + "' at " +
                         core::format_number(std::pow(10.0, lx / n)) + "," +
                         core::format_number(std::pow(10.0, ly / n)) + " center font ',16' front");
  }
  return p;
}

}  // namespace erosim::cases
