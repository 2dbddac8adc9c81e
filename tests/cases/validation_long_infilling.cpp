// The CFD-DEM infilling against the dissertation's trends (issue 15 part 3; dissertation §5.2.1,
// §5.2.2, §5.2.9.2, §6.5.2; docs/validation.md §9 "Infilling by CFD-DEM"). The reduced channel
// cases/infilling/reduced_trends.toml (a 40 mm channel, an 80 mm bed, a 20 mm hole at 30 deg, three
// hydrograph velocities of 0.3 s). Two tests:
//   D50TrendShallowHoleAndLedgers: 2 mm sand, 5 mm sand, and the 2 mm bed before a shallow 10 mm hole
//   (0.3 m in the field); about 4 minutes of CPU on one core (9 min wall at load 6-7);
//   FrictionRollingResistanceCohesionAndPorosityTrends: the 2 mm bed with mu, mu_r, cohesion and the
//   packing changed one at a time (below); five runs, about 15 minutes of CPU.
//
//   - §6.5.2: "By increasing the mean grain size of particles, the mass of infilling (kg) and percent
//     of infilling to the hole volume decreases": asserted (the direction; "the percent of infilling
//     can reach about one third" gives no tolerance, so our ratio is recorded, not asserted);
//   - §5.2.9.2: "in shallow depth (h = 0.3 m), the mass of infilling is zero": a known miss (our
//     shallow hole holds grains at the end of its 0.3 s peak run), kept against its record;
//   - issue 15: every run's mass ledger closes to one grain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "cli_test_util.hpp"
#include "erosim/core/json.hpp"
#include "validation_util.hpp"

namespace fs = std::filesystem;
using erosim::core::Json;
using erosim::test::q;
using erosim::test::run_erosim;
using erosim::test::slurp;

namespace {

void print(const char* name, Json s) {
  std::printf(
      "%s: porosity %.3f, model %.4g kg, field %.4g kg (%.4g %% of the hole); analytic %.4g kg (%.4g %%)\n",
      name, s["bed_porosity"].as_double(), s["model_infill_mass_kg"].as_double(),
      s["infill_mass_kg"].as_double(), s["infill_percent"].as_double(),
      s["analytic"]["infill_mass_kg"].as_double(), s["analytic"]["infill_percent"].as_double());
  for (auto r : s["runs"].as_array())
    std::printf("  v %.3g m/s: %g grains into the hole, %.4g kg\n", r["velocity_m_per_s"].as_double(),
                r["grains_entering"].as_double(), r["mass_entering_kg"].as_double());
}

/// `erosim run` of the reduced channel with `sets` into dir/name, one thread; its summary, or none
/// (with the failure recorded) when the run failed.
std::optional<Json> run_reduced(const fs::path& dir, const std::string& name, const std::string& sets) {
  const std::string base = q(std::string(EROSIM_SOURCE_DIR) + "/cases/infilling/reduced_trends.toml");
  const fs::path out = dir / name;
  const auto r = run_erosim("run " + base + " -o " + q(out) + " --threads 1 --no-plots " + sets);
  EXPECT_EQ(r.code, 0) << name << ": " << r.err;
  if (r.code != 0) return std::nullopt;
  return Json::parse(slurp(out / "summary.json"));
}

}  // namespace

// One test (ctest runs each test in its own process): the three runs, then every check.
TEST(ValidationInfilling, D50TrendShallowHoleAndLedgers) {
  const fs::path dir = erosim::test::test_scratch_dir("erosim_validation_infilling");
  auto run = [&](const std::string& name, const std::string& sets) { return run_reduced(dir, name, sets); };
  const auto sand_2mm = run("sand_2mm", "");
  ASSERT_TRUE(sand_2mm);
  const auto sand_5mm = run("sand_5mm", "--set sample.diameter_m=0.005");
  // the same 2 mm bed before a 10 mm hole (the checkpoint's walls are replaced by the case's)
  const auto shallow =
      run("shallow", "--set geometry.hole_depth_mm=10 --set 'infilling.sample_checkpoint=\"" +
                         (dir / "sand_2mm" / "sample_checkpoint.bin").string() + "\"'");
  ASSERT_TRUE(sand_5mm && shallow);

  // §6.5.2: mass and percentage fall from 2 to 5 mm
  Json a = *sand_2mm, b = *sand_5mm;
  print("2 mm", a);
  print("5 mm", b);
  const double mass_ratio = b["infill_mass_kg"].as_double() / a["infill_mass_kg"].as_double();
  const double percent_ratio = b["infill_percent"].as_double() / a["infill_percent"].as_double();
  std::printf(
      "5 mm / 2 mm: mass %.3f, percentage %.3f (dissertation: falls, the percentage 'about one third')\n",
      mass_ratio, percent_ratio);
  EXPECT_LT(mass_ratio, 1.0);
  EXPECT_LT(percent_ratio, 1.0);
  // the analytical model (eq. 2-22, M = rho_d b D50 integral V dt) rises with D50: the opposite
  // trend, recorded beside ours in docs/validation.md
  EXPECT_GT(b["analytic"]["infill_mass_kg"].as_double(), a["analytic"]["infill_mass_kg"].as_double());

  // §5.2.9.2: "in shallow depth (h = 0.3 m), the mass of infilling is zero". The deviation: the
  // grains in the shallow hole at the end of the peak (2 m/s) run, against 0; the reference's zero
  // is met by no grain (half a grain of tolerance)
  Json s = *shallow;
  print("shallow 10 mm", s);
  auto runs = s["runs"].as_array();
  const double grains = runs[0]["grains_entering"].as_double();
  EXPECT_KNOWN_MISS((erosim::testing::KnownMiss{.what = "grains in the 10 mm hole after the 2 m/s run vs 0",
                                                .tolerance = 0.5,
                                                .recorded_lo = 718,
                                                .recorded_hi = 718,
                                                .rounding = 0.5,
                                                .source = "docs/validation.md §9 Infilling by CFD-DEM",
                                                .scale = 1,
                                                .unit = " grains"}),
                    grains);

  // issue 15: the ledger closes to one grain at every output of every run
  for (Json r : {a, b, s}) {
    EXPECT_LE(r["mass_ledger"]["imbalance_kg"].as_double(), r["mass_ledger"]["one_grain_kg"].as_double());
    EXPECT_TRUE(r["mass_ledger"]["closes_to_one_grain"].as_bool());
  }
}

// §5.2.3–5.2.6 and §6.5.2 on the same reduced channel: "with the increase of rolling resistance and
// static friction coefficients, the mass of infilling and the percent of infilling to the hole
// volume decreases"; cohesion has a "significant effect on decreasing the mass of infilling"; "an
// increase of porosity ... leads to the increase of mass of infilling and its percent". Five runs
// of the 2 mm bed, each changing one thing against the base (Table 5-1: mu 0.5, mu_r 0.1, no
// cohesion, poured at mu 0.5):
//   - rolling resistance mu_r 0.3;
//   - sliding friction mu 0.8, poured at 0.5 (so that the bed's packing is the base's);
//   - linear cohesion c' = w / (2R) = 100 Pa (eq. 5-1; w = 0.2 J/m^2 for R = 1 mm), the low end of
//     §5.1.6's 0-5 kPa;
//   - a denser bed: poured at mu 0.1 (§5.2.5's porosity trend, from below).
// The reference gives directions, not magnitudes: each is asserted as a direction of the mass and of
// the percentage, and our ratio and its Poisson counting uncertainty are printed for the record.
TEST(ValidationInfilling, FrictionRollingResistanceCohesionAndPorosityTrends) {
  const fs::path dir = erosim::test::test_scratch_dir("erosim_validation_infilling_trends");
  auto run = [&](const std::string& name, const std::string& sets) { return run_reduced(dir, name, sets); };
  const auto ref = run("base", "");
  const auto rolling = run("rolling_0.3", "--set 'material[1].rolling_friction=0.3'");
  const auto friction =
      run("friction_0.8", "--set 'material[1].friction=0.8' --set sample.deposition_friction=0.5");
  const auto cohesion = run("cohesion_100pa",
                            "--set 'contact.cohesion=\"linear\"' "
                            "--set 'material[1].cohesion_work_j_per_m2=0.2'");
  const auto dense = run("dense", "--set sample.deposition_friction=0.1");
  ASSERT_TRUE(ref && rolling && friction && cohesion && dense);
  Json b = *ref;
  print("base (mu 0.5, mu_r 0.1)", b);
  // the grains caught over the three runs: the Poisson uncertainty of a ratio of two counts
  auto grains = [](Json s) {
    double n = 0;
    for (auto r : s["runs"].as_array()) n += std::max(0.0, r["grains_entering"].as_double());
    return n;
  };
  const double nb = grains(b);
  struct Trend {
    const char* name;
    Json s;
    bool falls;  // the reference: the mass and the percentage fall against the base
  };
  for (const Trend& t : {Trend{"mu_r 0.3", *rolling, true}, Trend{"mu 0.8 (poured at 0.5)", *friction, true},
                         Trend{"cohesion c' = 100 Pa", *cohesion, true},
                         Trend{"denser bed (poured at mu 0.1)", *dense, true}}) {
    Json s = t.s;
    print(t.name, s);
    const double mass = s["infill_mass_kg"].as_double() / b["infill_mass_kg"].as_double();
    const double percent = s["infill_percent"].as_double() / b["infill_percent"].as_double();
    const double n = grains(s);
    const double sigma = n > 0 && nb > 0 ? mass * std::sqrt(1 / n + 1 / nb) : 0;
    std::printf("%s / base: mass %.3f (+- %.3f counting), percentage %.3f; porosity %.3f against %.3f\n",
                t.name, mass, sigma, percent, s["bed_porosity"].as_double(), b["bed_porosity"].as_double());
    EXPECT_EQ(mass < 1.0, t.falls) << t.name << ": mass ratio " << mass;
    EXPECT_EQ(percent < 1.0, t.falls) << t.name << ": percentage ratio " << percent;
    EXPECT_TRUE(s["mass_ledger"]["closes_to_one_grain"].as_bool()) << t.name;
  }
}
