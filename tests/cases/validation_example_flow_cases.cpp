// Every example flow case shipped in cases/flow/ converges as shipped: `erosim run` exits 0 and
// summary.json says converged (residuals below the case's tolerance and the mass and momentum
// balances closed, cfd/balance.hpp). The case files are listed from the folder, so a new example is
// checked without editing this test. (cases/flow/bet.toml ended unconverged, exit 3, for as long as
// the BET rig defaulted to SIMPLE: its pressure residual cycles near 7e-4; docs/validation.md §7
// "BET: SIMPLEC by default".) One thread; a few minutes in all.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "../cases/cli_test_util.hpp"
#include "erosim/core/json.hpp"

namespace fs = std::filesystem;
using namespace erosim::test;

namespace {

std::vector<fs::path> example_flow_cases() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(EROSIM_SOURCE_DIR) / "cases" / "flow"))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST(ExampleFlowCases, EveryShippedFlowCaseConverges) {
  const auto files = example_flow_cases();
  ASSERT_GE(files.size(), 6u) << "cases/flow/ holds the examples";
  const fs::path scratch = process_scratch_dir("erosim_example_flow", true);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const fs::path out = fresh_dir(scratch / file.stem());
    const CliResult r =
        run_erosim("-q run " + q(file) + " --threads 1 --no-plots -o " + q(out) + " --set output.vtk=false");
    EXPECT_EQ(r.code, 0) << file.filename().string() << " did not converge as shipped:\n" << r.err;
    if (r.code != 0) continue;
    auto s = erosim::core::Json::parse(slurp(out / "summary.json"));
    EXPECT_TRUE(s["converged"].as_bool()) << file.filename().string();
    std::printf("%s: converged in %ld iterations\n", file.filename().string().c_str(),
                static_cast<long>(s["iterations"].as_double()));
  }
}
