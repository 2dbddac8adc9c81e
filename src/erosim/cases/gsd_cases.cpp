// Case types `gsd`, `stability` and `filter` (SPEC §4.6; dissertation §2.2.7, §5.3.2–5.3.8).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "erosim/cases/calculators.hpp"
#include "erosim/cases/case_util.hpp"
#include "erosim/core/csv.hpp"
#include "erosim/core/plot.hpp"
#include "erosim/geotech/filter.hpp"
#include "erosim/geotech/gsd.hpp"
#include "erosim/geotech/stability.hpp"

namespace erosim::cases {
namespace {

using geotech::GrainSizeDistribution;

/// The key sizes reported and marked on the plots.
constexpr double key_percents[] = {10, 15, 30, 50, 60, 85, 90};

core::Json number_or_null(std::optional<double> v) {
  if (!v || !std::isfinite(*v)) return core::Json();
  return core::Json(*v);
}

std::optional<double> size_if_known(const GrainSizeDistribution& g, double p) {
  if (!g.has_size_at_percent(p)) return std::nullopt;
  return g.size_at_percent(p);
}

GrainSizeDistribution read_gsd(const core::Section& s, std::string_view key) {
  return GrainSizeDistribution::read_csv(s.get_file(key));
}

/// [<section>.gaps] max_h_percent, min_size_ratio (see geotech::GapRule).
geotech::GapRule read_gap_rule(const core::Section& s) {
  const core::Section g = s.section_or_empty("gaps");
  geotech::GapRule r;
  r.max_h_percent = g.get_in_range_or("max_h_percent", 0.0, 100.0, r.max_h_percent);
  r.min_size_ratio = g.get_in_range_or("min_size_ratio", 1.0, 1e6, r.min_size_ratio);
  return r;
}

/// Summary of a grading curve: D-values, C_u, C_c, fines, gaps.
core::Json gsd_summary(const GrainSizeDistribution& g, const geotech::GapRule& rule) {
  core::Json j = core::Json::object();
  j["file"] = g.source();
  j["points"] = g.sizes_mm().size();
  for (double p : key_percents) j[fmt::format("d{}_mm", p)] = number_or_null(size_if_known(g, p));
  const bool has_cu = g.has_size_at_percent(10) && g.has_size_at_percent(60);
  j["cu"] = number_or_null(has_cu ? std::optional<double>(g.cu()) : std::nullopt);
  j["cc"] =
      number_or_null(has_cu && g.has_size_at_percent(30) ? std::optional<double>(g.cc()) : std::nullopt);
  j["fines_percent"] = number_or_null(g.fines_percent());
  j["min_size_mm"] = number_or_null(size_if_known(g, 0));
  j["max_size_mm"] = number_or_null(size_if_known(g, 100));
  const auto gaps = g.gaps(rule);
  j["gap_graded"] = !gaps.empty();
  core::Json arr = core::Json::array();
  for (const auto& gap : gaps) {
    core::Json e = core::Json::object();
    e["lower_mm"] = gap.lower_mm;
    e["upper_mm"] = gap.upper_mm;
    e["gap_ratio"] = gap.ratio();
    e["percent_passing_lower"] = gap.percent_passing_lower;
    e["percent_passing_upper"] = gap.percent_passing_upper;
    arr.push_back(e);
  }
  j["gaps"] = arr;
  return j;
}

void write_points_csv(const GrainSizeDistribution& g, core::OutputDir& out, const std::string& name) {
  write_csv(out, name, {"size_mm", "percent_passing"}, [&](core::CsvWriter& w) {
    for (std::size_t i = 0; i < g.sizes_mm().size(); ++i) w.row({g.sizes_mm()[i], g.percents()[i]});
  });
}

std::string quoted(const std::string& s) {
  return "\"" + s + "\"";
}

/// Semi-log grading chart of one or more curves with their key sizes marked.
struct MarkedCurve {
  const GrainSizeDistribution* gsd;
  std::string title;
  std::vector<double> marks;  // percentages to mark
  std::string label_prefix;   // "" or "B " / "F "
};

void plot_grading(const std::vector<MarkedCurve>& curves, const std::string& title, core::OutputDir& out,
                  bool render) {
  core::PlotSpec spec;
  spec.title = title;
  spec.xlabel = "grain size d (mm)";
  spec.ylabel = "percent passing by mass (%)";
  spec.logx = true;
  spec.yrange = std::make_pair(0.0, 100.0);
  spec.key = "bottom right";
  double lo = 1e300, hi = 0;
  int colour = 1;
  for (const auto& c : curves) {
    const auto& d = c.gsd->sizes_mm();
    lo = std::min(lo, d.front());
    hi = std::max(hi, d.back());
    core::PlotSeries s{c.title, d, c.gsd->percents(), "linespoints",
                       fmt::format("lc {} lw 2 pt 7 ps 0.8", colour)};
    spec.series.push_back(s);
    core::PlotSeries m{
        c.label_prefix + "key sizes", {}, {}, "points", fmt::format("lc {} pt 9 ps 1.8", colour)};
    for (double p : c.marks) {
      if (!c.gsd->has_size_at_percent(p)) continue;
      const double dp = c.gsd->size_at_percent(p);
      m.x.push_back(dp);
      m.y.push_back(p);
      spec.commands.push_back(fmt::format("set label {} at {},{} offset 1.2,-0.8 tc lt {}",
                                          quoted(fmt::format("{}D{}", c.label_prefix, p)),
                                          core::format_number(dp), core::format_number(p), colour));
    }
    if (!m.x.empty()) spec.series.push_back(m);
    ++colour;
  }
  spec.xrange = std::make_pair(lo / 1.5, hi * 1.5);
  // Labelled 1-2-5 tics: a semi-log grading chart over one or two decades needs more than the decades.
  std::string tics;
  for (int e = -4; e <= 4; ++e)
    for (double m : {1.0, 2.0, 5.0}) {
      const double t = m * std::pow(10.0, e);
      if (t < lo / 1.5 || t > hi * 1.5) continue;
      tics += (tics.empty() ? "" : ", ") + quoted(core::format_number(t)) + " " + core::format_number(t);
    }
  if (!tics.empty()) spec.commands.push_back("set xtics (" + tics + ")");
  spec.commands.push_back("set mxtics 10");
  if (render) save_plot(out, spec, "grain_size");
}

// ---------------------------------------------------------------------------------------------
/// [gsd] file = "curve.csv"; [gsd.gaps] max_h_percent, min_size_ratio
class GsdCase final : public CaseType {
 public:
  void configure(const core::Section& root) override {
    const core::Section s = root.section("gsd");
    gsd_.emplace(read_gsd(s, "file"));
    rule_ = read_gap_rule(s);
  }
  core::Json run(RunContext& ctx) override {
    const GrainSizeDistribution& g = *gsd_;
    core::Json r = gsd_summary(g, rule_);
    if (ctx.out) {
      write_points_csv(g, *ctx.out, "gsd.csv");
      plot_grading({{&g, "grading curve", {10, 15, 30, 50, 60, 85, 90}, ""}}, "Grain-size distribution",
                   *ctx.out, ctx.plots);
    }
    return r;
  }

 private:
  std::optional<GrainSizeDistribution> gsd_;
  geotech::GapRule rule_;
};

// ---------------------------------------------------------------------------------------------
core::Json criterion_json(const geotech::CriterionResult& c) {
  core::Json j = core::Json::object();
  j["title"] = c.title;
  j["quantity"] = c.quantity;
  j["value"] = number_or_null(c.value);
  j["threshold"] = c.threshold;
  if (c.threshold_upper) j["threshold_upper"] = *c.threshold_upper;
  j["verdict"] = geotech::to_string(c.verdict);
  j["detail"] = c.detail;
  for (const auto& [k, v] : c.extras) j[k] = number_or_null(v);
  return j;
}

/// [stability] gsd = "curve.csv"; optional [stability.<criterion>] tables with the parameters.
class StabilityCase final : public CaseType {
 public:
  void configure(const core::Section& root) override {
    const core::Section s = root.section("stability");
    gsd_.emplace(read_gsd(s, "gsd"));
    rule_ = read_gap_rule(s);
    auto& p = params_;
    {
      const core::Section t = s.section_or_empty("istomina");
      p.istomina.stable_cu = t.get_positive_or("stable_cu", p.istomina.stable_cu);
      p.istomina.unstable_cu = t.get_positive_or("unstable_cu", p.istomina.unstable_cu);
      if (!(p.istomina.unstable_cu > p.istomina.stable_cu))
        throw t.error("unstable_cu", core::format_number(p.istomina.unstable_cu),
                      "a value above stable_cu = " + core::format_number(p.istomina.stable_cu));
    }
    p.kezdi.limit = s.section_or_empty("kezdi").get_positive_or("limit", p.kezdi.limit);
    {
      const core::Section t = s.section_or_empty("kenney_lau");
      p.kenney_lau.threshold = t.get_positive_or("threshold", p.kenney_lau.threshold);
      p.kenney_lau.f_max_widely_percent =
          t.get_in_range_or("f_max_widely_percent", 1.0, 100.0, p.kenney_lau.f_max_widely_percent);
      p.kenney_lau.f_max_narrowly_percent =
          t.get_in_range_or("f_max_narrowly_percent", 1.0, 100.0, p.kenney_lau.f_max_narrowly_percent);
      p.kenney_lau.narrowly_graded_cu =
          t.get_positive_or("narrowly_graded_cu", p.kenney_lau.narrowly_graded_cu);
    }
    {
      const core::Section t = s.section_or_empty("burenkova");
      p.burenkova.lower_coefficient = t.get_positive_or("lower_coefficient", p.burenkova.lower_coefficient);
      p.burenkova.upper_coefficient = t.get_positive_or("upper_coefficient", p.burenkova.upper_coefficient);
      if (!(p.burenkova.upper_coefficient > p.burenkova.lower_coefficient))
        throw t.error(
            "upper_coefficient", core::format_number(p.burenkova.upper_coefficient),
            "a value above lower_coefficient = " + core::format_number(p.burenkova.lower_coefficient));
    }
    {
      const core::Section t = s.section_or_empty("li_fannin");
      p.li_fannin.f_boundary_percent =
          t.get_in_range_or("f_boundary_percent", 1.0, 100.0, p.li_fannin.f_boundary_percent);
      p.li_fannin.h_min_percent = t.get_in_range_or("h_min_percent", 0.1, 100.0, p.li_fannin.h_min_percent);
      p.li_fannin.range = p.kenney_lau;
    }
    {
      const core::Section t = s.section_or_empty("wan_fell");
      p.wan_fell.y_limit = t.get_positive_or("y_limit", p.wan_fell.y_limit);
      p.wan_fell.x_limit = t.get_positive_or("x_limit", p.wan_fell.x_limit);
    }
  }

  core::Json run(RunContext& ctx) override {
    const GrainSizeDistribution& g = *gsd_;
    const auto results = geotech::all_criteria(g, params_);
    core::Json r = core::Json::object();
    r["gsd"] = gsd_summary(g, rule_);
    core::Json crit = core::Json::object();
    int stable = 0;
    for (const auto& c : results) {
      crit[c.name] = criterion_json(c);
      if (c.verdict == geotech::Verdict::stable) ++stable;
    }
    r["criteria"] = crit;
    r["stable_count"] = stable;
    r["criteria_count"] = static_cast<int>(results.size());
    if (ctx.out) write_outputs(g, results, *ctx.out, ctx.plots);
    return r;
  }

 private:
  void write_outputs(const GrainSizeDistribution& g, const std::vector<geotech::CriterionResult>& results,
                     core::OutputDir& out, bool render) const {
    write_points_csv(g, out, "gsd.csv");
    write_csv(out, "criteria.csv",
              {"criterion", "quantity", "value", "threshold", "threshold_upper", "verdict"},
              [&](core::CsvWriter& w) {
                for (const auto& c : results)
                  w.row_text({c.name, c.quantity, core::format_number(c.value),
                              core::format_number(c.threshold),
                              c.threshold_upper ? core::format_number(*c.threshold_upper) : "",
                              geotech::to_string(c.verdict)});
              });
    // The curves behind Kezdi's and Kenney & Lau's values (dissertation Figs 5-67 and 5-68).
    std::vector<double> kz_p, kz_r, kl_f, kl_hf;
    write_csv(out, "kezdi.csv",
              {"split_fine_percent", "split_size_mm", "d15_coarse_mm", "d85_fine_mm", "d15c_over_d85f"},
              [&](core::CsvWriter& w) {
                const double lo = std::max(g.percents().front() / 0.85, 0.5),
                             hi = std::min((g.percents().back() - 15.0) / 0.85, 99.5);
                for (double ps = lo; ps <= hi + 1e-9; ps += 0.5) {
                  const double d85f = g.size_at_percent(0.85 * ps),
                               d15c = g.size_at_percent(ps + 0.15 * (100 - ps));
                  w.row({ps, g.size_at_percent(ps), d15c, d85f, d15c / d85f});
                  kz_p.push_back(ps);
                  kz_r.push_back(d15c / d85f);
                }
              });
    write_csv(out, "kenney_lau.csv", {"d_mm", "f_percent", "h_percent", "h_over_f"}, [&](core::CsvWriter& w) {
      const double f_max = geotech::kenney_lau_f_max(g, params_.kenney_lau);
      for (double f = std::max(g.percents().front(), 0.5); f <= std::min(f_max, g.percents().back()) + 1e-9;
           f += 0.5) {
        const double d = g.size_at_percent(f), h = geotech::kenney_lau_h(g, d);
        w.row({d, f, h, h / f});
        kl_f.push_back(f);
        kl_hf.push_back(h / f);
      }
    });
    plot_grading({{&g, "grading curve", {10, 15, 60, 85, 90}, ""}},
                 "Grain-size distribution and the criteria's key sizes", out, render);
    const auto line_plot = [&](const std::string& stem_name, const core::PlotSpec& spec) {
      if (render) save_plot(out, spec, stem_name);
    };
    if (!kz_p.empty()) {
      core::PlotSpec spec;
      spec.title = "Kezdi (1979): D15 of the coarse part / D85 of the fine part";
      spec.xlabel = "fine part at the split (% of the mass)";
      spec.ylabel = "D15c / D85f";
      spec.yrange = std::make_pair(
          0.0, 1.2 * std::max(*std::max_element(kz_r.begin(), kz_r.end()), params_.kezdi.limit));
      spec.series.push_back({"this soil", kz_p, kz_r, "lines", "lw 2"});
      spec.series.push_back(
          {"limit", {0.0, 100.0}, {params_.kezdi.limit, params_.kezdi.limit}, "lines", "dt 2 lw 2"});
      spec.key = "top right";
      line_plot("kezdi", spec);
    }
    if (!kl_f.empty()) {
      core::PlotSpec spec;
      spec.title = "Kenney and Lau (1985): H/F along the finer part";
      spec.xlabel = "F: mass finer than d (%)";
      spec.ylabel = "H/F";
      // Linear, so that H/F = 0 (a gap) shows; the interesting region is near the limit.
      const double top = *std::max_element(kl_hf.begin(), kl_hf.end());
      spec.yrange =
          std::make_pair(0.0, std::max(3.0 * params_.kenney_lau.threshold, std::min(top * 1.1, 10.0)));
      spec.series.push_back({"this soil", kl_f, kl_hf, "lines", "lw 2"});
      spec.series.push_back({"limit",
                             {kl_f.front(), kl_f.back()},
                             {params_.kenney_lau.threshold, params_.kenney_lau.threshold},
                             "lines",
                             "dt 2 lw 2"});
      spec.key = "top right";
      line_plot("kenney_lau", spec);
    }
  }

  std::optional<GrainSizeDistribution> gsd_;
  geotech::GapRule rule_;
  geotech::StabilityParams params_;
};

// ---------------------------------------------------------------------------------------------
/// [filter] base = "base.csv", filter = "filter.csv", retention_limit, permeability_limit
class FilterCase final : public CaseType {
 public:
  void configure(const core::Section& root) override {
    const core::Section s = root.section("filter");
    base_.emplace(read_gsd(s, "base"));
    filter_.emplace(read_gsd(s, "filter"));
    params_.retention_limit = s.get_positive_or("retention_limit", params_.retention_limit);
    params_.permeability_limit = s.get_positive_or("permeability_limit", params_.permeability_limit);
  }
  core::Json run(RunContext& ctx) override {
    const auto f = geotech::terzaghi_filter(*base_, *filter_, params_);
    core::Json r = core::Json::object();
    core::Json b = core::Json::object();
    b["file"] = base_->source();
    b["d15_mm"] = f.base_d15_mm;
    b["d85_mm"] = f.base_d85_mm;
    r["base"] = b;
    core::Json fl = core::Json::object();
    fl["file"] = filter_->source();
    fl["d15_mm"] = f.filter_d15_mm;
    r["filter"] = fl;
    const auto check = [](const geotech::FilterCheck& c, const std::string& rule) {
      core::Json j = core::Json::object();
      j["ratio"] = c.ratio;
      j["limit"] = c.limit;
      j["verdict"] = c.verdict();
      j["rule"] = rule;
      return j;
    };
    r["retention"] = check(f.retention, "D15F/D85B <= " + core::format_number(f.retention.limit));
    r["permeability"] = check(f.permeability, "D15F/D15B >= " + core::format_number(f.permeability.limit));
    if (ctx.out) {
      write_points_csv(*base_, *ctx.out, "base.csv");
      write_points_csv(*filter_, *ctx.out, "filter.csv");
      plot_grading({{&*base_, "base soil", {15, 85}, "B "}, {&*filter_, "filter", {15}, "F "}},
                   "Terzaghi filter criteria: base soil and filter", *ctx.out, ctx.plots);
    }
    return r;
  }

 private:
  std::optional<GrainSizeDistribution> base_, filter_;
  geotech::FilterParams params_;
};

}  // namespace

void register_gsd_cases(CaseRegistry& r) {
  r.add({.name = "gsd",
         .doc = "grain-size distribution from sieve data: D10..D90, C_u, C_c, fines content, gaps",
         .params = {{"gsd.file", "-", "", "CSV size_mm,percent_passing",
                     "grading curve (percent passing by mass)"},
                    {"gsd.gaps.max_h_percent", "%", "10.0", "[0, 100]",
                     "flat: less mass than this in any d..4d band"},
                    {"gsd.gaps.min_size_ratio", "-", "1.5", ">= 1", "a gap spans at least this size ratio"}},
         .reference =
             "ASTM D2487 (C_u, C_c, 0.075 mm fines); Kenney & Lau (1985), Chang & Zhang (2013) for gaps"},
        [] { return std::make_unique<GsdCase>(); });
  r.add(
      {.name = "stability",
       .doc = "internal-stability criteria of a grading curve: Istomina, Kezdi, Kenney & Lau, Burenkova, Li "
              "& Fannin, "
              "Wan & Fell",
       .params = {{"stability.gsd", "-", "", "CSV size_mm,percent_passing", "grading curve"},
                  {"stability.istomina.stable_cu", "-", "10.0", "> 0", "C_u at or below: stable"},
                  {"stability.istomina.unstable_cu", "-", "20.0", "> stable_cu", "C_u at or above: unstable"},
                  {"stability.kezdi.limit", "-", "4.0", "> 0", "(D15c/D85f)_max at or below: stable"},
                  {"stability.kenney_lau.threshold", "-", "1.0", "> 0",
                   "(H/F)_min at or above: stable (1.3: 1985 boundary)"},
                  {"stability.kenney_lau.f_max_widely_percent", "%", "20.0", "[1, 100]",
                   "F range, widely graded"},
                  {"stability.kenney_lau.f_max_narrowly_percent", "%", "30.0", "[1, 100]",
                   "F range, narrowly graded"},
                  {"stability.kenney_lau.narrowly_graded_cu", "-", "3.0", "> 0",
                   "C_u at or below: narrowly graded"},
                  {"stability.burenkova.lower_coefficient", "-", "0.76", "> 0", "h' > 1 + a log10 h''"},
                  {"stability.burenkova.upper_coefficient", "-", "1.68", "> lower",
                   "h' < 1 + b log10 h'' (some sources: 1.86)"},
                  {"stability.li_fannin.f_boundary_percent", "%", "15.0", "[1, 100]",
                   "F below: H >= F; above: H >= h_min"},
                  {"stability.li_fannin.h_min_percent", "%", "15.0", "(0, 100]",
                   "H needed where F >= f_boundary"},
                  {"stability.wan_fell.y_limit", "-", "80.0", "> 0", "30/log(d90/d60) below: stable"},
                  {"stability.wan_fell.x_limit", "-", "22.0", "> 0", "else 15/log(d20/d5) above: stable"},
                  {"stability.gaps.max_h_percent", "%", "10.0", "[0, 100]", "gap detection (see gsd)"},
                  {"stability.gaps.min_size_ratio", "-", "1.5", ">= 1", "gap detection (see gsd)"}},
       .reference =
           "Istomina (1957); Kezdi (1979); Kenney & Lau (1985, 1986); Burenkova (1993); Li & Fannin (2008); "
           "Wan & Fell (2008); dissertation Tables 5-7 to 5-12"},
      [] { return std::make_unique<StabilityCase>(); });
  r.add(
      {.name = "filter",
       .doc = "Terzaghi filter criteria: retention D15F/D85B <= 4, permeability D15F/D15B >= 4",
       .params = {{"filter.base", "-", "", "CSV size_mm,percent_passing", "base soil grading curve"},
                  {"filter.filter", "-", "", "CSV size_mm,percent_passing", "filter grading curve"},
                  {"filter.retention_limit", "-", "4.0", "> 0", "D15F/D85B at or below: retention satisfied"},
                  {"filter.permeability_limit", "-", "4.0", "> 0",
                   "D15F/D15B at or above: permeability satisfied"}},
       .reference = "Terzaghi (1932, 1936) via Fannin (2008); USACE (1953); dissertation §5.3.2"},
      [] { return std::make_unique<FilterCase>(); });
}

}  // namespace erosim::cases
