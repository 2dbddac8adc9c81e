// `erosim demo`: the showcase (issue 4). First the laboratory JET scour by mesh morphing of the
// dissertation's §3.3 (cases/scour/jet.toml: nozzle 3.2 m/s, smooth soil, the medium-erodibility erosion
// function zdot = 1 mm/hr/Pa (tau - 5 Pa)+, 10 minutes), with its outputs and plots at the top of
// OUTDIR; then the calculators on bundled data, each into OUTDIR/calculators/<step>/. The example
// case files of cases/ are compiled in (demo_data.hpp); the demo writes them to OUTDIR/inputs/ and
// runs them exactly as `erosim run` would.
#include <fmt/format.h>

#include <iostream>

#include "erosim/cases/calculators.hpp"
#include "erosim/cases/catalogue.hpp"
#include "erosim/cases/demo_data.hpp"
#include "erosim/core/files.hpp"
#include "erosim/core/log.hpp"

namespace erosim::cases {

std::string demo_case_toml(const std::vector<std::string>& scour_overrides) {
  std::string toml = R"([case]
type = "demo"
name = "JET scour by mesh morphing and the calculators"
)";
  if (!scour_overrides.empty()) {
    // `erosim demo --set key=value`: the overrides of the JET scour case, as TOML strings
    toml += "\n[demo]\nscour_set = [";
    for (std::size_t i = 0; i < scour_overrides.size(); ++i) {
      toml += i ? ", \"" : "\"";
      for (char c : scour_overrides[i])
        toml += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
      toml += "\"";
    }
    toml += "]\n";
  }
  return toml;
}

std::filesystem::path demo_data_dir() {
  return std::filesystem::current_path();
}

namespace {

struct DemoStep {
  const char* name;                   // output subdirectory
  const char* case_file;              // relative to cases/
  const char* what;                   // one line for the console
  std::vector<const char*> headline;  // summary keys shown on the console
};

const std::vector<DemoStep>& demo_steps() {
  static const std::vector<DemoStep> steps = {
      {"efa_moody",
       "interpret/efa_table31_smooth.toml",
       "EFA: Moody boundary shear at 1-6 m/s (Table 3-1)",
       {"points[0].shear_stress_pa", "points[1].shear_stress_pa", "points[2].shear_stress_pa"}},
      {"erosion_function",
       "erosion_function/table.toml",
       "Erosion function of an EFA record on the category chart",
       {"critical_shear_stress_pa", "category"}},
      {"jet",
       "interpret/jet.toml",
       "JET interpretation: Blaisdell and least squares",
       {"critical_shear_stress_pa", "erodibility_cm3_per_n_s", "equilibrium_depth_mm"}},
      {"critical",
       "critical/sand_2mm.toml",
       "Critical velocity, Shields and fall velocity of a 2 mm sand",
       {"critical_velocity_m_per_s", "critical_shear_stress_pa", "shields_critical_shear_stress_pa",
        "fall_velocity_m_per_s"}},
      {"stability",
       "gsd/stability_G1S3.toml",
       "Internal stability of a gap-graded sample (Table 5-6, G1S3)",
       {"criteria.istomina.verdict", "criteria.kezdi.verdict", "criteria.kenney_lau.verdict",
        "criteria.burenkova.verdict", "criteria.li_fannin.verdict", "criteria.wan_fell.verdict"}},
      {"infill",
       "infill/contraction_scour.toml",
       "Analytical infilling of a scour hole under a receding flood",
       {"flood_scour_depth_mm", "total_infill_mm", "observed_scour_depth_mm", "infill_percent"}},
      {"track",
       "track/grain_5mm.toml",
       "Video tracking of a 5 mm grain leaving an EFA sample",
       {"departure_time_s", "average_magnitude.vx_m_per_s", "average_magnitude.ax_m_per_s2"}},
  };
  return steps;
}

std::string brief_text(const core::Json& v) {
  if (v.is_string()) return v.as_string();
  if (v.is_number()) return fmt::format("{:.4g}", v.as_double());
  return v.dump(-1);
}

class DemoCase final : public CaseType {
 public:
  void configure(const core::Section& root) override {
    const core::Section d = root.section_or_empty("demo");
    if (d.has("scour_set")) scour_set_ = d.get_strings("scour_set");
    // the scour case with the overrides checked now, before any output is written
    for (const auto& f : demo_files())
      if (f.path == scour_case_file) {
        core::Config config = core::Config::from_string(f.content, std::string("demo ") + scour_case_file);
        for (const auto& o : scour_set_) config.apply_override(o);
        configure_case(config);
      }
  }

  core::Json run(RunContext& ctx) override {
    if (!ctx.out) throw std::logic_error("the demo writes files: it needs an output directory");
    const auto inputs = ctx.out->path("inputs");
    for (const auto& f : demo_files()) core::write_file_atomic(inputs / f.path, f.content);

    core::Json results = core::Json::object();
    results["demo"] = "JET scour by mesh morphing, then the calculators";
    results["scour"] = run_scour(ctx, inputs);
    core::Json steps = core::Json::object();
    for (const auto& step : demo_steps()) {
      std::cout << "\n== " << step.what << "  (" << step.name << "/)\n";
      core::Config config = core::Config::from_file(inputs / step.case_file);
      RunContext sub = ctx;
      sub.out = nullptr;
      const auto dir = ctx.out->path("calculators") / step.name;
      core::Json summary;
      {
        core::LogDetail detail;  // the step's start and end lines in its log.txt; its warnings here
        summary = run_case(config, dir, sub);
      }
      core::Json brief = core::Json::object();
      for (const auto& [k, v] : summary.as_object())
        if (k != "inputs" && k != "files" && k != "erosim_version") brief[k] = v;
      for (const char* key : step.headline)
        if (const core::Json* v = summary.find(key))
          std::cout << fmt::format("   {:<40} {}\n", key, brief_text(*v));
      steps[step.name] = brief;
      ctx.out->record(dir / "summary.json");
    }
    results["calculators"] = steps;
    return results;
  }

 private:
  /// The JET scour, run into the demo's own output directory (its CSV, VTK and plots at the top).
  core::Json run_scour(RunContext& ctx, const std::filesystem::path& inputs) const {
    std::cout
        << "\n== JET scour by mesh morphing: nozzle 3.2 m/s, smooth soil, zdot = 1 mm/hr/Pa (tau - 5 Pa)+, "
           "10 min\n";
    core::Config config = core::Config::from_file(inputs / scour_case_file);
    for (const auto& o : scour_set_) config.apply_override(o);
    std::unique_ptr<CaseType> scour = configure_case(config);
    core::write_file_atomic(ctx.out->path("scour.resolved.toml"), config.resolved_toml());
    ctx.out->record(ctx.out->path("scour.resolved.toml"));
    core::Json r = scour->run(ctx);
    for (const char* key : {"final_max_depth_mm", "peak_shear_stress_pa_first", "peak_shear_stress_pa_last",
                            "steps", "remeshes", "wall_time_s"})
      if (const core::Json* v = r.find(key)) std::cout << fmt::format("   {:<40} {}\n", key, brief_text(*v));
    std::cout << "   (dissertation §3.3, RH 3 mm: peak shear 56.1 Pa at 1 min, 35.6 Pa at 10 min)\n";
    return r;
  }

  static constexpr const char* scour_case_file = "scour/jet.toml";
  std::vector<std::string> scour_set_;  ///< `erosim demo --set`: overrides of the scour case
};

}  // namespace

void register_demo_case(CaseRegistry& r) {
  r.add({.name = "demo",
         .doc = "the built-in showcase (`erosim demo`): the JET scour by mesh morphing of the dissertation's "
                "§3.3, then the calculators on bundled example cases"},
        [] { return std::make_unique<DemoCase>(); });
}

}  // namespace erosim::cases
