#pragma once
// Shared by the permeameter's validation tests (validation_permeameter.cpp, label validation, and
// validation_long_permeameter.cpp, label validation-long): one shipped case file run through the
// erosim executable, and what its summary.json and history say.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cli_test_util.hpp"
#include "erosim/core/csv.hpp"
#include "erosim/core/json.hpp"

namespace erosim::test {

struct PermeameterRun {
  core::Json summary;
  std::filesystem::path out;
  /// The normalised mass loss (% of the case's basis) at time t (s), from permeameter_history.csv.
  double loss_at(double t, const std::string& column = "mass_loss_percent_of_fines") const {
    const auto h = core::CsvTable::read(out / "permeameter_history.csv");
    const auto& time = h.column("time_s");
    const auto& loss = h.column(column);
    for (std::size_t i = 0; i < time.size(); ++i)
      if (time[i] >= t - 1e-9) return loss[i];
    return loss.back();
  }
  /// A number of summary.json (NaN when it is not there).
  double number(const std::string& key) const {
    const core::Json* v = summary.find(key);
    return v && v->is_number() ? v->as_double() : std::nan("");
  }
  double final_loss() const { return number("final_mass_loss_percent"); }
  std::string verdict() const {
    const core::Json* v = summary.find("verdict");
    return v && v->is_string() ? v->as_string() : "";
  }
  bool conserved() const {
    const core::Json* v = summary.find("mass_conserved_at_every_output");
    return v && v->is_bool() && v->as_bool();
  }
};

/// Runs cases/permeameter/<file> with the --set overrides `sets` into `out` (one thread).
inline PermeameterRun run_permeameter_case(const std::string& file, const std::filesystem::path& out,
                                           const std::string& sets = {}) {
  const std::string cases = std::string(EROSIM_SOURCE_DIR) + "/cases/permeameter/";
  const auto r = run_erosim("run " + q(cases + file) + " -o " + q(out) + " --threads 1 --no-plots " + sets);
  EXPECT_EQ(r.code, 0) << file << " " << sets << "\n" << r.err;
  PermeameterRun run;
  run.out = out;
  if (r.code == 0) run.summary = core::Json::parse(slurp(out / "summary.json"));
  return run;
}

}  // namespace erosim::test
