#pragma once
// Pieces several case types share: input sections they read alike, and writing their files into the
// output directory (each file recorded for summary.json, SPEC §2).
#include <functional>
#include <string>
#include <vector>

#include "erosim/cases/case_type.hpp"
#include "erosim/core/config.hpp"
#include "erosim/core/csv.hpp"
#include "erosim/core/output.hpp"
#include "erosim/core/plot.hpp"
#include "erosim/geotech/erosion_category.hpp"
#include "erosim/geotech/settling.hpp"

namespace erosim::cases {

/// The grain and fluid keys of `critical` and `infill_analytic`: grain_density_kg_per_m3 (2650),
/// water_density_kg_per_m3 (1000), viscosity_pa_s (1.0e-3) or temperature_c, gravity_m_per_s2 (9.81).
geotech::GrainInFluid read_grain_in_fluid(const core::Section& s, double diameter_m);

/// fall_velocity_model (ferguson_church | soulsby | stokes) and grain_shape (Ferguson & Church's
/// constants, natural_sieve by default), as `critical` and `infill_analytic` read them.
struct FallVelocityChoice {
  std::string model, shape;
  double fall_velocity_m_per_s(const geotech::GrainInFluid& grain) const;
};
FallVelocityChoice read_fall_velocity_choice(const core::Section& s);

/// Write the CSV file `name` into the output directory: the header, then the rows `write_rows` adds;
/// the file is recorded for summary.json.
void write_csv(core::OutputDir& out, const std::string& name, std::vector<std::string> header,
               const std::function<void(core::CsvWriter&)>& write_rows);

/// Render `spec` as plots/<name>.png and .svg (with its gnuplot script plots/<name>.gp; no gnuplot:
/// the script only) and record the files written.
void save_plot(core::OutputDir& out, const core::PlotSpec& spec, const std::string& name);
/// The same when the run writes files and plots (ctx.out && ctx.plots), else nothing.
void save_plot(RunContext& ctx, const core::PlotSpec& spec, const std::string& name);

/// Briaud's erosion-category chart with its six shaded, labelled bands (SPEC §2: "erosion function
/// on the erosion-category chart"); the caller adds its series (erosion_function_cases.cpp).
core::PlotSpec erosion_chart_plot(const geotech::ErosionChart& chart, const std::string& title);

}  // namespace erosim::cases
