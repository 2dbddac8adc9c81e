#include "erosim/geotech/erosion_function.hpp"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "erosim/core/csv.hpp"
#include "erosim/core/log.hpp"

namespace erosim::geotech {

using core::format_number;

double ErosionFunction::critical_shear_stress_pa() const {
  return basis() == ErosionBasis::shear_stress ? critical_value() : std::numeric_limits<double>::quiet_NaN();
}
double ErosionFunction::critical_velocity_m_per_s() const {
  return basis() == ErosionBasis::velocity ? critical_value() : std::numeric_limits<double>::quiet_NaN();
}

void require_shear_stress_basis(const ErosionFunction& f, const core::Section& section) {
  if (f.basis() != ErosionBasis::shear_stress)
    throw section.error(
        "model", "a velocity-based erosion function (" + f.describe() + ")",
        "an erosion function of shear stress (shear_stress_pa)",
        "the scour computation needs ż(τ): give the EF table as shear_stress_pa,rate_mm_per_hr");
}

// ---- linear -------------------------------------------------------------------------------------

LinearErosionFunction::LinearErosionFunction(double erodibility_mm_per_hr_per_pa,
                                             double critical_shear_stress_pa)
    : k_m_per_s_per_pa_(mm_per_hr_to_m_per_s(erodibility_mm_per_hr_per_pa)),
      tau_c_(critical_shear_stress_pa) {
  if (!(erodibility_mm_per_hr_per_pa >= 0) || !(critical_shear_stress_pa >= 0))
    throw std::invalid_argument("linear erosion function: k_d and tau_c must be >= 0");
}

std::string LinearErosionFunction::describe() const {
  return "linear: rate = " + format_number(erodibility_mm_per_hr_per_pa()) + " mm/hr/Pa * (tau - " +
         format_number(tau_c_) + " Pa)+";
}

// ---- power law (eq. 2-10) -----------------------------------------------------------------------

PowerLawErosionFunction::PowerLawErosionFunction(double critical, double alpha, double factor,
                                                 ErosionBasis basis, std::string name)
    : x_c_(critical),
      alpha_(alpha),
      factor_(factor),
      rate_at_critical_m_per_s_(mm_per_hr_to_m_per_s(critical_rate_mm_per_hr) * factor),
      basis_(basis),
      name_(std::move(name)) {
  if (!(critical > 0) || !(alpha >= 0) || !(factor > 0))
    throw std::invalid_argument("power-law erosion function: need critical > 0, alpha >= 0, factor > 0");
}

double PowerLawErosionFunction::rate_m_per_s(double x) const {
  if (!(x >= x_c_)) return 0.0;
  return rate_at_critical_m_per_s_ * std::pow(x / x_c_, alpha_);
}

std::string PowerLawErosionFunction::describe() const {
  const std::string var = basis_ == ErosionBasis::shear_stress ? "tau" : "v";
  std::string s = name_ + ": rate = 0.1 mm/hr";
  if (factor_ != 1.0) s += " * " + format_number(factor_);
  return s + " * (" + var + " / " + format_number(x_c_) + " " + basis_unit(basis_) + ")^" +
         format_number(alpha_) + " for " + var + " >= " + format_number(x_c_) + " " + basis_unit(basis_);
}

// ---- table --------------------------------------------------------------------------------------

TableErosionFunction::TableErosionFunction(std::vector<double> x, std::vector<double> rate_mm_per_hr,
                                           double critical, ErosionBasis basis, std::string source)
    : x_(std::move(x)), rate_(std::move(rate_mm_per_hr)), basis_(basis), source_(std::move(source)) {
  if (x_.size() != rate_.size()) throw std::invalid_argument("EF table: columns of different length");
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (!(x_[i] > 0) || !std::isfinite(x_[i])) throw std::invalid_argument("EF table: abscissa must be > 0");
    if (i && !(x_[i] > x_[i - 1])) throw std::invalid_argument("EF table: abscissa must increase");
    if (!(rate_[i] >= 0) || !std::isfinite(rate_[i]))
      throw std::invalid_argument("EF table: rates must be >= 0");
    if (i && rate_[i] < rate_[i - 1]) throw std::invalid_argument("EF table: rates must never decrease");
    if (rate_[i] > 0) {
      lx_.push_back(std::log(x_[i]));
      lr_.push_back(std::log(mm_per_hr_to_m_per_s(rate_[i])));
    }
  }
  if (lx_.size() < 2) throw std::invalid_argument("EF table: need at least two points with a rate > 0");
  for (std::size_t i = 0; i + 1 < lx_.size(); ++i)
    slope_.push_back((lr_[i + 1] - lr_[i]) / (lx_[i + 1] - lx_[i]));
  // SPEC §4.1: the critical value is given, or the first point with ż > 0.
  x_c_ = critical >= 0 ? critical : std::exp(lx_.front());
}

double TableErosionFunction::rate_m_per_s(double x) const {
  if (!(x >= x_c_) || !(x > 0)) return 0.0;
  const double lx = std::log(x);
  const std::size_t n = lx_.size();
  if (lx <= lx_.front()) {
    // Only reached when a given critical value lies below the first eroding point: the first
    // segment's log-log slope carried down to it.
    return std::exp(lr_.front() + slope_.front() * (lx - lx_.front()));
  }
  if (lx > lx_.back()) {
    if (!warned_.exchange(true, std::memory_order_relaxed))
      core::Logger::global().warn_once(
          "ef-table-extrapolation:" + source_,
          "erosion function table " + (source_.empty() ? std::string("(in memory)") : source_) + ": " +
              basis_column(basis_) + " = " + format_number(x) + " is beyond the last point (" +
              format_number(x_.back()) + "); extrapolating with the last log-log slope " +
              format_number(slope_.back()));
    return std::exp(lr_.back() + slope_.back() * (lx - lx_.back()));
  }
  // First eroding point with log x >= lx; the segment is [i-1, i].
  const std::size_t i = static_cast<std::size_t>(std::lower_bound(lx_.begin(), lx_.end(), lx) - lx_.begin());
  const std::size_t k = std::min(std::max<std::size_t>(i, 1), n - 1) - 1;
  return std::exp(lr_[k] + slope_[k] * (lx - lx_[k]));
}

std::string TableErosionFunction::describe() const {
  const std::string file = std::filesystem::path(source_).filename().string();
  return "table: " + std::to_string(x_.size()) + " points" + (source_.empty() ? "" : " from " + file) +
         ", log-log interpolation, critical " + basis_column(basis_) + " " + format_number(x_c_);
}

// ---- expression ---------------------------------------------------------------------------------
//
// muParser is not thread-safe: one mu::Parser must not Eval() from several threads at once, and the
// scour loop evaluates the erosion function from OpenMP threads. Rather than a parser per thread,
// the formula is tabulated once at construction on `grid_points` log-spaced stresses between
// tau_min_pa and tau_max_pa (1e-3 .. 1e5 Pa: relative spacing 0.45 %) and interpolated linearly
// in τ between the nodes; the parser is never called afterwards. Linear interpolation reproduces a
// formula linear in τ to rounding; for a smooth curved formula the relative error is about
// (0.0045)²/8 · |τ² f''/f| (6e-6 for ż ∝ τ²), far below the scatter of any erosion test. It is also
// the fastest choice (no interpreter in the hot loop). The critical value and the rate there are
// evaluated with the parser itself, so the onset of erosion is exact.

namespace {
struct Formula {
  mu::Parser parser;
  double tau = 0;
  explicit Formula(const std::string& expression) {
    parser.DefineVar("tau", &tau);
    parser.SetExpr(expression);
  }
  double operator()(double t) {
    tau = t;
    return parser.Eval();
  }
};
}  // namespace

ExpressionErosionFunction::ExpressionErosionFunction(std::string expression, double critical)
    : expression_(std::move(expression)) {
  try {
    Formula f(expression_);
    const auto eval = [&](double t) {
      const double v = f(t);
      if (!std::isfinite(v))
        throw std::invalid_argument(
            "the formula gives " + format_number(v) + " at tau = " + format_number(t) +
            " Pa (write it so it is defined for every stress, e.g. max(tau - 2, 0)^1.4, "
            "or give critical_shear_stress_pa: it is not evaluated below that)");
      return std::max(v, 0.0);  // a negative result means no erosion
    };
    f(1.0);  // muParser parses lazily: syntax errors surface on the first evaluation
    tau_.resize(grid_points);
    rate_.resize(grid_points);
    log_tau_min_ = std::log(tau_min_pa);
    const double dlog = (std::log(tau_max_pa) - log_tau_min_) / static_cast<double>(grid_points - 1);
    inv_dlog_ = 1.0 / dlog;
    for (std::size_t i = 0; i < grid_points; ++i) {
      tau_[i] = i + 1 == grid_points ? tau_max_pa : std::exp(log_tau_min_ + dlog * static_cast<double>(i));
      // Below a given τc the formula is never used (and may be undefined there, e.g. (tau - 2)^1.4).
      rate_[i] = critical >= 0 && tau_[i] < critical ? 0.0 : eval(tau_[i]);
      if (i && rate_[i] < rate_[i - 1] * (1.0 - 1e-12))
        throw std::invalid_argument("the formula decreases from " + format_number(rate_[i - 1]) +
                                    " mm/hr at tau = " + format_number(tau_[i - 1]) + " Pa to " +
                                    format_number(rate_[i]) + " mm/hr at tau = " + format_number(tau_[i]) +
                                    " Pa (an erosion rate never decreases with stress)");
    }
    if (critical >= 0) {
      tau_c_ = critical;
    } else if (rate_.front() >= critical_rate_mm_per_hr) {
      tau_c_ = 0.0;  // erodes at any stress
    } else {
      // τc by the 0.1 mm/hr convention: bracket on the grid, then bisect with the formula itself.
      const auto it =
          std::find_if(rate_.begin(), rate_.end(), [](double r) { return r >= critical_rate_mm_per_hr; });
      if (it == rate_.end())
        throw std::invalid_argument(
            "the formula stays below 0.1 mm/hr up to tau = " + format_number(tau_max_pa) +
            " Pa, so it has no critical shear stress by the 0.1 mm/hr convention; give "
            "critical_shear_stress_pa");
      const std::size_t j = static_cast<std::size_t>(it - rate_.begin());
      double lo = tau_[j - 1], hi = tau_[j];
      for (int iter = 0; iter < 200 && hi - lo > 1e-14 * hi; ++iter) {
        const double mid = 0.5 * (lo + hi);
        (eval(mid) >= critical_rate_mm_per_hr ? hi : lo) = mid;
      }
      tau_c_ = hi;
    }
    rate_c_ = mm_per_hr_to_m_per_s(eval(std::max(tau_c_, 0.0)));
  } catch (const mu::Parser::exception_type& e) {
    throw std::invalid_argument(e.GetMsg());
  }
  for (double& r : rate_) r = mm_per_hr_to_m_per_s(r);
}

double ExpressionErosionFunction::rate_m_per_s(double tau) const {
  if (!(tau >= tau_c_)) return 0.0;
  if (tau <= tau_.front()) return std::max(rate_.front(), rate_c_);
  const std::size_t n = tau_.size();
  if (tau >= tau_.back()) {
    if (tau > tau_.back() && !warned_.exchange(true, std::memory_order_relaxed))
      core::Logger::global().warn_once("ef-expression-extrapolation:" + expression_,
                                       "erosion function '" + expression_ + "': tau = " + format_number(tau) +
                                           " Pa is beyond the tabulated range (" + format_number(tau_max_pa) +
                                           " Pa); extrapolating linearly");
    const double s = (rate_[n - 1] - rate_[n - 2]) / (tau_[n - 1] - tau_[n - 2]);
    return rate_[n - 1] + s * (tau - tau_[n - 1]);
  }
  std::size_t i = static_cast<std::size_t>((std::log(tau) - log_tau_min_) * inv_dlog_);
  i = std::min(i, n - 2);
  // Guard the rounding of the index against the stored nodes.
  while (i > 0 && tau < tau_[i]) --i;
  while (i + 2 < n && tau >= tau_[i + 1]) ++i;
  double t0 = tau_[i], r0 = rate_[i];
  if (tau_c_ > t0) {  // the cell holding the onset: interpolate from the exact value at τc
    t0 = tau_c_;
    r0 = rate_c_;
  }
  const double t1 = tau_[i + 1], r1 = rate_[i + 1];
  return std::max(r0 + (r1 - r0) * (tau - t0) / (t1 - t0), r0);
}

std::string ExpressionErosionFunction::describe() const {
  return "expression: rate_mm_per_hr = " + expression_ + " for tau >= " + format_number(tau_c_) + " Pa";
}

// ---- registry -----------------------------------------------------------------------------------

namespace {

std::unique_ptr<ErosionFunction> make_linear(const core::Section& s) {
  const bool has_kd = s.has("erodibility_mm_per_hr_per_pa");
  const bool has_ce = s.has("erosion_coefficient_s_per_m");
  if (has_kd && has_ce)
    throw s.error("erosion_coefficient_s_per_m",
                  "both erodibility_mm_per_hr_per_pa and erosion_coefficient_s_per_m",
                  "one of them: k_d in mm/hr/Pa, or Wan & Fell's C_e in s/m with dry_density_kg_per_m3");
  const double tau_c = s.get_non_negative("critical_shear_stress_pa");
  double kd = 0;
  if (has_ce) {
    // Wan & Fell (2004), eq. 2-5: ṁ = C_e (τ − τc) in kg/s/m², and ż = ṁ / ρ_d.
    const double ce = s.get_non_negative("erosion_coefficient_s_per_m");
    const double rho_d = s.get_positive("dry_density_kg_per_m3");
    kd = m_per_s_to_mm_per_hr(ce / rho_d);
  } else {
    if (!has_kd)
      throw s.error("erodibility_mm_per_hr_per_pa", "no erodibility",
                    "erodibility_mm_per_hr_per_pa (k_d), or erosion_coefficient_s_per_m (C_e) with "
                    "dry_density_kg_per_m3");
    kd = s.get_non_negative("erodibility_mm_per_hr_per_pa");
  }
  return std::make_unique<LinearErosionFunction>(kd, tau_c);
}

std::unique_ptr<ErosionFunction> make_power_law(const core::Section& s) {
  const double tau_c = s.get_positive("critical_shear_stress_pa");
  const double alpha = s.get_non_negative("alpha");
  // Eq. 2-10's normal-stress term: all three keys or none.
  const char* keys[] = {"normal_stress_pa", "critical_normal_stress_pa", "beta"};
  int given = 0;
  for (const char* k : keys) given += s.has(k) ? 1 : 0;
  double factor = 1.0;
  if (given > 0) {
    for (const char* k : keys)
      if (!s.has(k))
        throw s.error(
            k, "no " + std::string(k),
            "normal_stress_pa, critical_normal_stress_pa and beta together (eq. 2-10's normal-stress term)");
    const double sigma = s.get_positive("normal_stress_pa");
    const double sigma_c = s.get_positive("critical_normal_stress_pa");
    const double beta = s.get_double("beta");
    factor = std::pow(sigma / sigma_c, beta);
  }
  return std::make_unique<PowerLawErosionFunction>(tau_c, alpha, factor);
}

/// The table's CSV: `file`, or the erosion_function.csv of a finished `numerical_efa` output
/// folder (the pipeline grain sample -> EF -> scour, SPEC §9).
std::filesystem::path table_file(const core::Section& s) {
  if (!s.has("numerical_efa")) return s.get_file("file");
  if (s.has("file")) throw s.error("file", "both file and numerical_efa", "one of them");
  const auto dir = s.get_directory("numerical_efa");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(dir / "summary.json", ec) ||
      !std::filesystem::is_regular_file(dir / "erosion_function.csv", ec))
    throw s.error("numerical_efa", dir.string() + " (no summary.json and erosion_function.csv in it)",
                  "the output folder of a finished numerical_efa run");
  return dir / "erosion_function.csv";
}

std::unique_ptr<ErosionFunction> make_table(const core::Section& s) {
  const std::filesystem::path file = table_file(s);
  const core::CsvTable t = core::CsvTable::read(file);
  ErosionBasis basis;
  if (s.has("basis")) {
    basis = s.get_choice("basis", {"shear_stress", "velocity"}) == "velocity" ? ErosionBasis::velocity
                                                                              : ErosionBasis::shear_stress;
  } else if (t.has_column("shear_stress_pa")) {
    basis = ErosionBasis::shear_stress;
  } else if (t.has_column("velocity_m_per_s")) {
    basis = ErosionBasis::velocity;
  } else {
    throw s.error("file", "columns " + core::join(t.columns()) + " in " + file.string(),
                  "a CSV with columns shear_stress_pa,rate_mm_per_hr (or velocity_m_per_s,rate_mm_per_hr)");
  }
  const std::string xcol = basis_column(basis);
  const std::string crit_key =
      basis == ErosionBasis::shear_stress ? "critical_shear_stress_pa" : "critical_velocity_m_per_s";
  const std::string other_key =
      basis == ErosionBasis::shear_stress ? "critical_velocity_m_per_s" : "critical_shear_stress_pa";
  if (s.has(other_key))
    throw s.error(other_key, other_key, crit_key + " (this table is a function of " + xcol + ")");
  const auto& x = t.column(xcol);
  const auto& r = t.column("rate_mm_per_hr");
  t.require_positive(xcol);
  t.require_increasing(xcol);
  for (std::size_t i = 0; i < r.size(); ++i)
    if (!(r[i] >= 0) || !std::isfinite(r[i]))
      throw t.error_at(i, "rate_mm_per_hr", format_number(r[i]), "a rate >= 0");
  t.require_non_decreasing("rate_mm_per_hr");
  const auto eroding = std::count_if(r.begin(), r.end(), [](double v) { return v > 0; });
  if (eroding < 2)
    throw s.error("file", std::to_string(eroding) + " point(s) with rate_mm_per_hr > 0 in " + file.string(),
                  "at least two eroding points to interpolate between");
  double critical = -1.0;
  if (s.has(crit_key)) critical = s.get_non_negative(crit_key);
  return std::make_unique<TableErosionFunction>(x, r, critical, basis, file.string());
}

std::unique_ptr<ErosionFunction> make_expression(const core::Section& s) {
  const std::string expr = s.get_string("expression");
  double critical = -1.0;
  if (s.has("critical_shear_stress_pa")) critical = s.get_non_negative("critical_shear_stress_pa");
  try {
    return std::make_unique<ExpressionErosionFunction>(expr, critical);
  } catch (const std::invalid_argument& e) {
    throw s.error(
        "expression", "'" + expr + "': " + e.what(),
        "a muParser formula in tau (Pa) giving the erosion rate in mm/hr, e.g. \"max(tau - 5, 0)\"");
  }
}

std::unique_ptr<ErosionFunction> make_category(const core::Section& s) {
  std::string text;
  try {
    text = s.get_string("category");
  } catch (const core::InputError&) {
    text = std::to_string(s.get_int_in_range("category", 1, 6));
  }
  const int k = parse_category(text);
  if (k == 0) throw s.error("category", "'" + text + "'", "one of I, II, III, IV, V, VI (or 1..6)");
  const ErosionBasis basis =
      s.get_choice_or("basis", {"shear_stress", "velocity"}, "shear_stress") == "velocity"
          ? ErosionBasis::velocity
          : ErosionBasis::shear_stress;
  const CategoryCurve c = category_curve(erosion_chart(basis), k);
  return std::make_unique<PowerLawErosionFunction>(c.critical, c.slope, 1.0, basis,
                                                   "category " + category_roman(k));
}

ErosionFunctionRegistry build_forms() {
  using core::ParamSpec;
  ErosionFunctionRegistry r("erosion function");
  r.add(
      {.name = "table",
       .aliases = {"efa"},
       .doc = "measured points (tau, rate) from a CSV, log-log interpolation; 0 below the critical value; "
              "last log-log slope beyond the last point (warns once)",
       .params = {{"file", "-", "", "CSV",
                   "columns shear_stress_pa,rate_mm_per_hr (or velocity_m_per_s,rate_mm_per_hr)"},
                  {"numerical_efa", "-", "", "folder",
                   "instead of file: a finished numerical_efa output folder"},
                  {"basis", "-", "from the columns", "shear_stress|velocity", "which column is the abscissa"},
                  {"critical_shear_stress_pa", "Pa", "first point with rate > 0", ">= 0", "onset of erosion"},
                  {"critical_velocity_m_per_s", "m/s", "first point with rate > 0", ">= 0",
                   "onset of erosion (velocity tables)"}},
       .reference = "Briaud et al. (2001), EFA; SPEC §4.1"},
      make_table);
  r.add({.name = "linear",
         .aliases = {"linear_excess_stress"},
         .doc = "rate = k_d (tau - tau_c)+ ; or Wan & Fell's m = C_e (tau - tau_c), rate = m / rho_d",
         .params = {{"erodibility_mm_per_hr_per_pa", "mm/hr/Pa", "required unless C_e", ">= 0",
                     "k_d (or give C_e and rho_d)"},
                    {"critical_shear_stress_pa", "Pa", "", ">= 0", "tau_c"},
                    {"erosion_coefficient_s_per_m", "s/m", "optional", ">= 0",
                     "C_e of the HET (instead of k_d)"},
                    {"dry_density_kg_per_m3", "kg/m^3", "with C_e", "> 0", "rho_d, with C_e"}},
         .reference = "Hanson & Cook (2004); Wan & Fell (2004), dissertation eq. 2-5"},
        make_linear);
  r.add({.name = "power_law",
         .doc = "rate = 0.1 mm/hr (tau/tau_c)^alpha [(sigma/sigma_c)^beta] for tau >= tau_c, 0 below",
         .params = {{"critical_shear_stress_pa", "Pa", "", "> 0", "tau_c, the stress at 0.1 mm/hr"},
                    {"alpha", "-", "", ">= 0", "shear-stress exponent"},
                    {"normal_stress_pa", "Pa", "optional", "> 0", "sigma (with sigma_c and beta)"},
                    {"critical_normal_stress_pa", "Pa", "with sigma", "> 0",
                     "sigma_c, normal stress at 0.1 mm/hr"},
                    {"beta", "-", "with sigma", "any", "normal-stress exponent"}},
         .reference = "dissertation eq. 2-10 (after Shafii et al. 2016)"},
        make_power_law);
  r.add({.name = "expression",
         .doc = "a muParser formula in tau (Pa) giving mm/hr, e.g. max(tau - 5, 0); tabulated 1e-3..1e5 Pa",
         .params = {{"expression", "mm/hr", "", "formula in tau", "erosion rate; negative values count as 0"},
                    {"critical_shear_stress_pa", "Pa", "stress at 0.1 mm/hr", ">= 0", "rate is 0 below it"}},
         .reference = "muParser (Berg); SPEC §4.1"},
        make_expression);
  r.add(
      {.name = "category",
       .aliases = {"briaud_category"},
       .doc =
           "representative curve of Briaud's erosion category I..VI: the line through the middle of the band",
       .params = {{"category", "-", "", "I..VI", "erosion category"},
                  {"basis", "-", "\"shear_stress\"", "shear_stress|velocity", "which chart"}},
       .reference = "Briaud (2008); Briaud (2013); NCHRP Report 915 (2019)"},
      make_category);
  return r;
}

}  // namespace

const ErosionFunctionRegistry& erosion_function_forms() {
  static const ErosionFunctionRegistry forms = build_forms();
  return forms;
}

std::unique_ptr<ErosionFunction> make_erosion_function(const core::Section& section) {
  const std::string model = section.get_model("model", erosion_function_forms());
  return erosion_function_forms().create(model, section);
}

}  // namespace erosim::geotech
