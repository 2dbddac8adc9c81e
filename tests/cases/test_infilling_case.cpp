// End-to-end tests of the `infilling` case type (issue 15 part 3) through the erosim executable: the
// output contract of a tiny run (a 30 mm channel, 4 mm grains, two velocities of 0.05 s: about a
// second), the mass ledger closing to one grain at every output, the hydrograph integral and the
// field scaling as the summary reports them, and the bad input of the issue (exit 2, the key named).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "cli_test_util.hpp"
#include "erosim/core/json.hpp"

namespace fs = std::filesystem;
using erosim::test::read_csv_rows;
using erosim::test::slurp;

namespace {

const std::string kMaterials = R"(
[[material]]
name = "wall"
density_kg_per_m3 = 7850
youngs_modulus_pa = 1e9
[[material]]
name = "sand"
density_kg_per_m3 = 2650
youngs_modulus_pa = 1e6
rolling_friction = 0.1
)";

/// A tiny infilling channel: 30 mm wide, a 30 mm bed of 4 mm grains, a 10 mm hole at 45 deg.
const std::string kTwoVelocities = "time_h = [0, 12]\nvelocity_m_per_s = [2.0, 0.5]\n";

std::string tiny(const std::string& hydrograph = kTwoVelocities, const std::string& geometry_extra = {},
                 const std::string& infilling_extra = {}) {
  return "[case]\ntype = \"infilling\"\n"
         "[infilling]\nrun_time_s = 0.05\nfluid_time_step_s = 1e-3\ndem_time_step_s = 5e-5\n" +
         infilling_extra + "[hydrograph]\n" + hydrograph +
         "[geometry]\nkind = \"infill_channel\"\nchannel_width_mm = 30\nchannel_height_mm = 20\n"
         "upstream_length_mm = 20\nbed_length_mm = 30\nbed_depth_mm = 10\ngap_length_mm = 10\n"
         "hole_depth_mm = 10\nhole_slope_deg = 45\nhole_length_mm = 40\ndownstream_length_mm = 20\n"
         "cell_mm = 10\n" +
         geometry_extra + "[sample]\ndiameter_m = 0.004\nmaterial = \"sand\"\nsettle_time_s = 0.1\n" +
         kMaterials;
}

erosim::test::CaseRun run_case(const std::string& body, const std::string& extra_file = {},
                               const std::string& extra_text = {}) {
  return erosim::test::run_case_in_scratch("erosim_infilling", body, "--no-plots --threads 1", extra_file,
                                           extra_text);
}

}  // namespace

TEST(InfillingCase, WritesTheRunsTheHydrographAndAClosedLedger) {
  const auto r = run_case(tiny());
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  auto s = erosim::core::Json::parse(slurp(r.out / "summary.json"));
  EXPECT_GT(s["bed_grains"].as_double(), 10);
  ASSERT_EQ(s["runs"].as_array().size(), 2u);
  for (const char* f : {"infill_runs.csv", "infill_hydrograph.csv", "mass_ledger.csv",
                        "sample_checkpoint.bin", "vtk/particles_v01.vtp", "vtk/fluid_v02.vtu"})
    EXPECT_TRUE(fs::exists(r.out / f)) << f;
  // the ledger (issue 15): in the domain + removed = initial + inserted, to one grain, at every output
  auto ml = s["mass_ledger"];
  const double grain = ml["one_grain_kg"].as_double();
  EXPECT_GT(grain, 0);
  EXPECT_DOUBLE_EQ(ml["inserted_kg"].as_double(), 0.0);
  EXPECT_LE(ml["imbalance_kg"].as_double(), grain);
  EXPECT_NEAR(ml["in_domain_kg"].as_double() + ml["removed_kg"].as_double(), ml["initial_kg"].as_double(),
              grain);
  std::string header;
  const auto rows = read_csv_rows(r.out / "mass_ledger.csv", header);
  EXPECT_EQ(
      header,
      "velocity_m_per_s,time_s,initial_kg,inserted_kg,removed_kg,in_domain_kg,imbalance_kg,hole_mass_kg");
  ASSERT_GT(rows.size(), 4u);
  for (const auto& row : rows) {
    EXPECT_LE(std::abs(row[2] + row[3] - row[4] - row[5]), grain);
    EXPECT_GE(row[7], 0.0);
  }
  // the analytical model beside it, for the same field hole
  EXPECT_TRUE(s["analytic"].find("infill_mass_kg"));
  EXPECT_GT(s["hole"]["field_volume_m3"].as_double(), 0);
}

// A feed in the infilling channel (issue 15: the coupled cases' feeds and ledger): 200 grains/s of
// 4 mm at the inlet, 10 per run of 0.05 s, each run's ledger closing with them.
TEST(InfillingCase, AFeedAtTheInletIsBookedInEveryRunsLedger) {
  const auto r = run_case(tiny() +
                          "[[feed]]\nat = \"inlet\"\nnumber_rate_per_s = 200\ndiameter_m = 0.004\n"
                          "material = \"sand\"\n");
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  auto s = erosim::core::Json::parse(slurp(r.out / "summary.json"));
  double inserted = 0;
  for (auto run : s["runs"].as_array()) {
    EXPECT_EQ(run["inserted_grains"].as_double(), 10);
    erosim::core::Json feed = run["feed"]["feeds"].as_array().at(0);
    EXPECT_EQ(feed["inserted_grains"].as_double(), 10);
    inserted += run["inserted_kg"].as_double();
  }
  auto ml = s["mass_ledger"];
  EXPECT_NEAR(ml["inserted_kg"].as_double(), inserted, 1e-15);
  EXPECT_NEAR(inserted, 20 * 2650 * std::numbers::pi / 6 * std::pow(0.004, 3), 1e-12);
  EXPECT_TRUE(ml["closes_to_one_grain"].as_bool());
  std::string header;
  for (const auto& row : read_csv_rows(r.out / "mass_ledger.csv", header))
    EXPECT_LE(std::abs(row[2] + row[3] - row[4] - row[5]), ml["one_grain_kg"].as_double());
}

// The summary's integral is the runs' rates times the time the hydrograph spends at each velocity
// (here 6 h each), and the field mass is the model's times the mass scale (30 x 101.6 / 30 mm).
TEST(InfillingCase, TheHydrographIntegralAndTheFieldScale) {
  const auto r = run_case(tiny());
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  auto s = erosim::core::Json::parse(slurp(r.out / "summary.json"));
  auto runs = s["runs"].as_array();
  const double expected =
      6 * 3600 * (runs[0]["rate_kg_per_s"].as_double() + runs[1]["rate_kg_per_s"].as_double());
  EXPECT_NEAR(s["model_infill_mass_kg"].as_double(), expected, 1e-9 * (1 + expected));
  const double scale = 30 * 101.6 / 30;
  EXPECT_NEAR(s["mass_scale"].as_double(), scale, 1e-12);
  EXPECT_NEAR(s["infill_mass_kg"].as_double(), scale * expected, 1e-9 * (1 + scale * expected));
  // the rate is the mass entering the hole over the run
  for (auto run : runs)
    EXPECT_NEAR(run["rate_kg_per_s"].as_double() * 0.05, run["mass_entering_kg"].as_double(), 1e-15);
}

TEST(InfillingCase, AHydrographCsvWithUnitsInItsColumnNames) {
  const auto r =
      run_case(tiny("file = \"hydro.csv\"\n"), "hydro.csv", "time_min,velocity_m_per_s\n0,1.5\n720,0.5\n");
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  auto s = erosim::core::Json::parse(slurp(r.out / "summary.json"));
  auto runs = s["runs"].as_array();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_DOUBLE_EQ(runs[0]["velocity_m_per_s"].as_double(), 1.5);
}

TEST(InfillingCase, BadInputNamesTheKey) {
  struct Bad {
    std::string body, key, expected, file, text;
  };
  const std::vector<Bad> bad{
      {tiny("time_h = [0, 12, 6]\nvelocity_m_per_s = [2, 1, 0.5]\n"), "hydrograph.time_h",
       "times that increase"},
      {tiny("file = \"hydro.csv\"\n"), "time_h", "times that increase", "hydro.csv",
       "time_h,velocity_m_per_s\n0,2\n6,1\n3,0.5\n"},
      {tiny("time_h = [0, 12]\nvelocity_m_per_s = [2, -1]\n"), "hydrograph.velocity_m_per_s", "> 0"},
      {tiny(kTwoVelocities, "hole_length_mm = 15\n").replace(tiny().find("hole_length_mm = 40\n"), 20, ""),
       "geometry.hole_length_mm", "flat bottom"},
      {tiny(kTwoVelocities, {}, "startup_s = 0.1\n"), "infilling.startup_s", "less than run_time_s"},
      {tiny().replace(tiny().find("\"infill_channel\""), 16, "\"efa_channel\""), "geometry.kind",
       "scour hole"},
      {tiny().replace(tiny().find("diameter_m = 0.004"), 18, "diameter_m = 0.012"), "sample.diameter_m",
       "smaller than the recess"},
  };
  for (const auto& b : bad) {
    const auto r = run_case(b.body, b.file, b.text);
    EXPECT_EQ(r.cli.code, 2) << b.key << "\n" << r.cli.err;
    EXPECT_NE(r.cli.err.find(b.key), std::string::npos) << r.cli.err;
    EXPECT_NE(r.cli.err.find(b.expected), std::string::npos) << r.cli.err;
    EXPECT_FALSE(fs::exists(r.out / "summary.json"));
  }
}

// The velocities as child processes (jobs = 2) give the runs one process gives (each run is one
// thread either way, from the same bed checkpoint), with the hydrograph as arrays or as a file.
TEST(InfillingCase, VelocitiesInChildProcessesMatchTheSerialRuns) {
  const auto serial = erosim::test::run_case_in_scratch(
      "erosim_infilling", tiny(kTwoVelocities, {}, "jobs = 1\n"), "--no-plots --threads 1");
  ASSERT_EQ(serial.cli.code, 0) << serial.cli.err;
  auto a = erosim::core::Json::parse(slurp(serial.out / "summary.json"));
  const std::string ledger = slurp(serial.out / "mass_ledger.csv");
  for (const std::string& hydrograph : {kTwoVelocities, std::string("file = \"hydro.csv\"\n")}) {
    const auto parallel = erosim::test::run_case_in_scratch(
        "erosim_infilling", tiny(hydrograph, {}, "jobs = 2\n"), "--no-plots --threads 2", "hydro.csv",
        "time_h,velocity_m_per_s\n0,2.0\n12,0.5\n");
    ASSERT_EQ(parallel.cli.code, 0) << parallel.cli.err;
    EXPECT_TRUE(fs::exists(parallel.out / "velocities" / "v02" / "summary.json"));
    auto b = erosim::core::Json::parse(slurp(parallel.out / "summary.json"));
    auto ra = a["runs"].as_array(), rb = b["runs"].as_array();
    ASSERT_EQ(ra.size(), rb.size());
    for (std::size_t k = 0; k < ra.size(); ++k)
      for (const char* key : {"velocity_m_per_s", "hole_mass_end_kg", "grains_entering", "removed_kg"})
        EXPECT_EQ(ra[k][key].as_double(), rb[k][key].as_double()) << key << " of run " << k;
    EXPECT_EQ(a["model_infill_mass_kg"].as_double(), b["model_infill_mass_kg"].as_double());
    EXPECT_EQ(a["mass_ledger"]["initial_kg"].as_double(), b["mass_ledger"]["initial_kg"].as_double());
    EXPECT_EQ(slurp(parallel.out / "mass_ledger.csv"), ledger);
  }
}
