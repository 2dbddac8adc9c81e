// End-to-end tests of the `permeameter` case type (issue 14) through the erosim executable: the
// output contract (summary, histories, the ledger of passed grains, the criteria table, plots), mass
// conservation at every output, the prescribed top pressure and the nominal gradient of eq. 5-2,
// held grains (nothing passes), a one-layer GSD sample with the suffusion criteria beside the
// verdict, and the bad input of the issue (exit 2 with the key named). A 6 cm cylinder of a few
// hundred grains: a second or two each.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cli_test_util.hpp"
#include "erosim/core/json.hpp"

namespace fs = std::filesystem;
using erosim::test::read_csv_rows;
using erosim::test::run_erosim;
using erosim::test::slurp;
using erosim::test::test_scratch_dir;
using erosim::test::write_file;

namespace {

using erosim::test::CaseRun;

CaseRun run_case(const std::string& body, const std::string& extra_file = {},
                 const std::string& extra_text = {}) {
  return erosim::test::run_case_in_scratch("erosim_permeameter_case",
                                           "[case]\ntype = \"permeameter\"\nname = \"t\"\n" + body,
                                           "--threads 1", extra_file, extra_text);
}

const std::string kCommon = R"(
[[material]]
name = "grain"
density_kg_per_m3 = 2650
youngs_modulus_pa = 1e7
restitution = 0.2
friction = 0.5
rolling_friction = 0.1

[mesh]
core_cells = 2
ring_cells = 1

[output]
vtk = false

[sample]
settle_time_s = 0.12
settle_ke_ratio = 1e-3
)";

std::string geometry(double aperture = 0.006, double sample = 0.03) {
  return "[geometry]\nkind = \"permeameter\"\ndiameter_m = 0.06\nsample_height_m = " +
         std::to_string(sample) + "\nscreen_aperture_m = " + std::to_string(aperture) +
         "\nheadwater_height_m = 0.015\n";
}

std::string two_layers(double thickness = 0.01) {
  const std::string t = std::to_string(thickness);
  return "[[layer]]\ndiameter_m = 0.012\nthickness_m = " + t +
         "\nporosity = 0.42\n[[layer]]\ndiameter_m = 0.004\n" + "thickness_m = " + t + "\nporosity = 0.42\n";
}

std::string tiny(const std::string& top = "pressure_pa = 2000\nramp_time_s = 0.02\n",
                 const std::string& extra = {}, const std::string& layers = two_layers(),
                 const std::string& geo = geometry(), const std::string& sample = {}) {
  return "[permeameter]\nend_time_s = 0.04\nfluid_time_step_s = 1e-3\ndem_time_step_s = 2.5e-5\n"
         "output_interval_s = 0.005\n" +
         extra + geo + "[top]\n" + top + layers + kCommon + sample;
}

std::size_t column(const std::string& header, const std::string& name) {
  std::size_t k = 0, pos = 0;
  while (true) {
    const auto next = header.find(',', pos);
    if (header.substr(pos, next - pos) == name) return k;
    if (next == std::string::npos) return std::string::npos;
    pos = next + 1;
    ++k;
  }
}

}  // namespace

TEST(PermeameterCase, WritesTheOutputContractAndConservesGrains) {
  const CaseRun r = run_case(tiny());
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  auto s = erosim::core::Json::parse(slurp(r.out / "summary.json"));
  for (const char* k :
       {"verdict", "final_mass_loss_percent", "final_hydraulic_gradient", "final_darcy_velocity_m_per_s",
        "final_permeability_m2", "sample_porosity", "fines_content_percent", "layers", "criteria",
        "grains_at_start", "grains_passed", "phase_wall_time", "kozeny_carman_permeability_m2"})
    EXPECT_TRUE(s.find(k)) << k;
  EXPECT_TRUE(s["mass_conserved_at_every_output"].as_bool());
  EXPECT_EQ(s["layers"].size(), 2u);
  std::string header;
  const auto rows = read_csv_rows(r.out / "permeameter_history.csv", header);
  ASSERT_GE(rows.size(), 5u);
  const auto in = column(header, "grains_in_sample"), passed = column(header, "grains_passed"),
             esc = column(header, "grains_escaped"), start = column(header, "grains_at_start"),
             mass = column(header, "mass_passed_kg"), fines = column(header, "mass_loss_percent_of_fines"),
             ptop = column(header, "top_pressure_pa"), inom = column(header, "nominal_gradient");
  ASSERT_NE(fines, std::string::npos) << header;
  const double n0 = s["grains_at_start"].as_double();
  for (const auto& row : rows) {
    // grains in the sample + grains passed (+ any that escaped the domain) = grains at the start
    EXPECT_EQ(row[in] + row[passed] + row[esc], n0) << row[0];
    EXPECT_EQ(row[start], n0);
    EXPECT_NEAR(row[fines], 100 * row[mass] / s["fines_mass_kg"].as_double(), 1e-9);
  }
  // the ramp of [top]: 2000 Pa x t / 0.02 s, then held; eq. 5-2: i = P / (rho g L)
  const double L = s["sample_length_m"].as_double();
  for (const auto& row : rows) {
    const double p = 2000 * std::min(1.0, row[0] / 0.02);
    EXPECT_NEAR(row[ptop], p, 1e-9 * 2000);
    EXPECT_NEAR(row[inom], p / (1000 * 9.81 * L), 1e-9);
  }
  // the ledger: one row per passed grain, and their masses sum to the history's
  std::string lh;
  const auto ledger = read_csv_rows(r.out / "passed_grains.csv", lh);
  EXPECT_EQ(lh, "id,time_s,diameter_m,mass_kg");
  EXPECT_EQ(static_cast<double>(ledger.size()), rows.back()[passed]);
  double m = 0;
  for (const auto& row : ledger) m += row[3];
  EXPECT_NEAR(m, rows.back()[mass], 1e-12);
  // the ledger's times count from the start of the flow, as the history's (not from the start of
  // the packing): each history row's grains_passed is the ledger's rows up to its time
  ASSERT_FALSE(ledger.empty()) << "no grain passed: the ledger's times go untested";
  for (const auto& row : ledger) {
    EXPECT_GT(row[1], 0.0);
    EXPECT_LE(row[1], rows.back()[0] + 1e-9);
  }
  for (const auto& row : rows) {
    std::size_t up_to = 0;
    for (const auto& g : ledger) up_to += g[1] <= row[0] + 1e-9;
    EXPECT_EQ(static_cast<double>(up_to), row[passed]) << "t = " << row[0];
  }
  // two layers: Terzaghi's retention ratio D_c / D_f = 12 / 4 beside the simulated verdict
  ASSERT_EQ(s["criteria"].size(), 1u);
  EXPECT_EQ(s.find("criteria[0].criterion")->as_string(), "terzaghi_retention");
  EXPECT_NEAR(s.find("criteria[0].value")->as_double(), 3.0, 1e-12);
  EXPECT_TRUE(fs::exists(r.out / "criteria.csv"));
}

// Held grains: clean water through a fixed sample; nothing passes the screen, and water flows down;
// the VTK series are written.
TEST(PermeameterCase, FixedGrainsLoseNothing) {
  std::string body = tiny("pressure_pa = 1000\n", "fixed_grains = true\n");
  body.replace(body.find("vtk = false"), 11, "vtk = true\nvtk_frames = 2");
  const CaseRun r = run_case(body);
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  auto s = erosim::core::Json::parse(slurp(r.out / "summary.json"));
  EXPECT_EQ(s["grains_passed"].as_int(), 0);
  EXPECT_EQ(s["verdict"].as_string(), "stable");
  EXPECT_GT(s["final_darcy_velocity_m_per_s"].as_double(), 0.0);
  EXPECT_GT(s["final_permeability_m2"].as_double(), 0.0);
  // VTK of the grains and the fluid at the first and last output (SPEC §2)
  for (const char* f :
       {"particles.pvd", "fluid.pvd", "particles_00000.vtp", "particles_00001.vtp", "fluid_00001.vtu"})
    EXPECT_TRUE(fs::exists(r.out / "vtk" / f)) << f;
}

// A one-layer sample from a gap-graded GSD: the six suffusion criteria of `erosim stability` sit
// beside the simulated verdict, each marked as agreeing or not with it.
TEST(PermeameterCase, GsdSampleCarriesTheSuffusionCriteria) {
  const std::string gsd = "size_mm,percent_passing\n3,0\n4.5,20\n5,20\n9,20\n12,100\n";
  const std::string layer = "[[layer]]\ngsd = \"gap.csv\"\nthickness_m = 0.02\nporosity = 0.4\n";
  // packed on a closed screen: the sample keeps the grading's fines
  const CaseRun r = run_case(tiny("pressure_pa = 2000\nramp_time_s = 0.02\n", "loss_basis = \"sample\"\n",
                                  layer, geometry(0.0055), "closed_base_while_packing = true\n"),
                             "gap.csv", gsd);
  ASSERT_EQ(r.cli.code, 0) << r.cli.err;
  auto s = erosim::core::Json::parse(slurp(r.out / "summary.json"));
  EXPECT_EQ(s["threshold_percent"].as_double(), 2.0);  // the suffusion threshold, of the sample's mass
  const auto& c = s["criteria"].as_array();
  ASSERT_EQ(c.size(), 6u);
  const bool simulated = s["verdict"].as_string() == "stable";
  for (const auto& j : c) {
    const std::string v = j.find("verdict")->as_string();
    if (v == "transitional")
      EXPECT_TRUE(j.find("agrees")->is_null());
    else
      EXPECT_EQ(j.find("agrees")->as_bool(), (v == "stable") == simulated)
          << j.find("criterion")->as_string();
  }
  // fines: grains of d <= the aperture, about 20 % of the mass by the curve
  EXPECT_NEAR(s["fines_content_percent"].as_double(), 20.0, 8.0);
}

TEST(PermeameterCase, ScreenApertureLargerThanTheRetainedLayer) {
  const CaseRun r = run_case(tiny("pressure_pa = 2000\n", {}, two_layers(), geometry(0.013)));
  EXPECT_EQ(r.cli.code, 2);
  EXPECT_NE(r.cli.err.find("geometry.screen_aperture_m"), std::string::npos) << r.cli.err;
  EXPECT_FALSE(fs::exists(r.out / "summary.json"));
}

TEST(PermeameterCase, LayersThickerThanTheCylinder) {
  const CaseRun r = run_case(tiny("pressure_pa = 2000\n", {}, two_layers(0.02)));
  EXPECT_EQ(r.cli.code, 2);
  EXPECT_NE(r.cli.err.find("thickness_m"), std::string::npos) << r.cli.err;
  EXPECT_NE(r.cli.err.find("sample_height_m"), std::string::npos) << r.cli.err;
}

TEST(PermeameterCase, PressureHistoryTimesMustIncrease) {
  const CaseRun r = run_case(tiny("times_s = [0, 0.02, 0.01]\npressures_pa = [0, 1000, 2000]\n"));
  EXPECT_EQ(r.cli.code, 2);
  EXPECT_NE(r.cli.err.find("top.times_s"), std::string::npos) << r.cli.err;
  EXPECT_NE(r.cli.err.find("increasing"), std::string::npos) << r.cli.err;
}

TEST(PermeameterCase, OneDriveOnTop) {
  const CaseRun r = run_case(tiny("pressure_pa = 2000\nhead_m = 0.2\n"));
  EXPECT_EQ(r.cli.code, 2);
  EXPECT_NE(r.cli.err.find("top."), std::string::npos) << r.cli.err;
}
