#pragma once
// What the command line needs from the case layer besides running cases: the model catalogue
// (`erosim describe`, docs/reference.md), the built-in demo case and plot re-rendering.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "erosim/core/registry.hpp"

namespace erosim::cases {

/// Every registered model of every module, grouped by registry kind.
std::vector<core::ModelInfo> all_models();
/// The models of the module registries below the case layer (module_registries.cpp).
std::vector<core::ModelInfo> module_model_infos();

/// Print the list of models (name empty), one model's page, or the full Markdown reference.
/// Returns the exit code (2 for an unknown name).
int describe(std::ostream& os, const std::string& name, bool markdown);

/// The TOML of `erosim demo` (with `--set` overrides of its JET scour case) and the directory its
/// relative paths are taken from.
std::string demo_case_toml(const std::vector<std::string>& scour_overrides = {});
std::filesystem::path demo_data_dir();

/// Re-run gnuplot on every plots/*.gp of a finished run. Returns the exit code.
int rerender_plots(const std::filesystem::path& outdir);

}  // namespace erosim::cases
