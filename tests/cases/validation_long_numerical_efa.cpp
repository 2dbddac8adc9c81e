// The numerical EFA against the dissertation (issue 13; docs/validation.md §9 "Numerical EFA"):
// the 5 mm sand of Table 5-1, cases/numerical_efa/sand_5mm.toml as shipped (eight velocities of
// 2 s, the velocities two at a time in child processes), against §5.1.2: v_c = 0.75 m/s (within
// 20 %) and tau_c = 5.1 Pa (within 30 %, issue 13's tolerances). About 10 minutes on 2 idle cores
// (bench/numerical_efa.sh), longer on a loaded machine. The record: docs/validation.md §9
// "Numerical EFA: the 5 mm sand of Table 5-1". And the cohesion trend of §5.1.6 on the same sand
// (cases/numerical_efa/sand_5mm_cohesive.toml, three cohesions, about 12 minutes on 2 cores).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_test_util.hpp"
#include "numerical_efa_validation_util.hpp"

namespace fs = std::filesystem;
using erosim::test::kTwoVelocitiesAtATime;
using erosim::test::run_numerical_efa_case;
using erosim::test::test_scratch_dir;

TEST(ValidationNumericalEfa, Sand5mmCriticalVelocityAndShearOfTable51) {
  auto s = run_numerical_efa_case("sand_5mm.toml", test_scratch_dir("erosim_validation_nefa") / "sand_5mm",
                                  kTwoVelocitiesAtATime);
  ASSERT_TRUE(s.find("runs"));
  const double vc = s["critical_velocity"]["value"].as_double();
  const double tc = s["critical_shear_stress"]["value"].as_double();
  std::printf("5 mm sand: v_c %.3g m/s (%s), tau_c %.3g Pa, category %s, porosity %.3f\n", vc,
              s["critical_velocity"]["method"].as_string().c_str(), tc, s["category"].as_string().c_str(),
              s["sample_porosity"].as_double());
  // §5.1.2: v_c 0.75 m/s within 20 %, tau_c 5.1 Pa within 30 % (issue 13's tolerances)
  EXPECT_NEAR(vc / 0.75, 1.0, 0.20) << "v_c " << vc << " m/s";
  EXPECT_NEAR(tc / 5.1, 1.0, 0.30) << "tau_c " << tc << " Pa";
  // the rate of one grain in 2 s is far above 0.1 mm/hr: the value is the onset, and says so
  EXPECT_TRUE(s["critical_velocity"]["resolution_limited"].as_bool());
}

// §5.1.2, Table 5-1: the 2 mm sand, v_c 0.40 m/s (within 20 %) and tau_c 0.9 Pa (within 30 %).
// cases/numerical_efa/sand_2mm.toml as shipped: 4 183 grains, about 14 minutes on 2 cores.
TEST(ValidationNumericalEfa, Sand2mmCriticalVelocityAndShearOfTable51) {
  auto s = run_numerical_efa_case("sand_2mm.toml", test_scratch_dir("erosim_validation_nefa") / "sand_2mm",
                                  kTwoVelocitiesAtATime);
  ASSERT_FALSE(s["critical_velocity"]["value"].is_null());
  const double vc = s["critical_velocity"]["value"].as_double();
  const double tc = s["critical_shear_stress"]["value"].as_double();
  std::printf("2 mm sand: v_c %.3g m/s, tau_c %.3g Pa, category %s, porosity %.3f\n", vc, tc,
              s["category"].as_string().c_str(), s["sample_porosity"].as_double());
  EXPECT_NEAR(vc / 0.40, 1.0, 0.20) << "v_c " << vc << " m/s";
  EXPECT_NEAR(tc / 0.9, 1.0, 0.30) << "tau_c " << tc << " Pa";
  EXPECT_TRUE(s["critical_velocity"]["resolution_limited"].as_bool());
}

// §5.1.2, Table 5-1: the 1 mm sand, v_c 0.25 m/s (within 20 %) and tau_c 0.3 Pa (within 30 %).
// cases/numerical_efa/sand_1mm.toml at its four lowest velocities (21 302 grains; the recorded run
// was stopped after them for machine time, and each velocity runs on its own from the sample, so
// these four are its runs): about 50 minutes on 2 cores.
TEST(ValidationNumericalEfa, Sand1mmCriticalVelocityAndShearOfTable51) {
  auto s = run_numerical_efa_case(
      "sand_1mm.toml", test_scratch_dir("erosim_validation_nefa") / "sand_1mm",
      kTwoVelocitiesAtATime + " --set 'numerical_efa.velocities_m_per_s=[0.15, 0.2, 0.25, 0.3]'");
  ASSERT_TRUE(s.find("critical_velocity.value"));
  ASSERT_FALSE(s["critical_velocity"]["value"].is_null());
  const double vc = s["critical_velocity"]["value"].as_double();
  const double tc = s["critical_shear_stress"]["value"].as_double();
  std::printf("1 mm sand: v_c %.4g m/s, tau_c %.3g Pa, porosity %.3f\n", vc, tc,
              s["sample_porosity"].as_double());
  EXPECT_NEAR(vc / 0.25, 1.0, 0.20) << "v_c " << vc << " m/s";
  EXPECT_NEAR(tc / 0.3, 1.0, 0.30) << "tau_c " << tc << " Pa";
}

namespace {

/// The summary of the cohesive 5 mm sand's EF (poured without its bonds) at work of cohesion `w`.
erosim::core::Json cohesive_ef(double w) {
  return run_numerical_efa_case(
      "sand_5mm_cohesive.toml",
      test_scratch_dir("erosim_validation_nefa_cohesion_trend") / std::string("w").append(std::to_string(w)),
      kTwoVelocitiesAtATime + " --set 'material[1].cohesion_work_j_per_m2=" + std::to_string(w) + "'");
}

}  // namespace

// §5.1.6: v_c and tau_c rise with the cohesion. c' = w / (2R) (eq. 5-1): 0, 60 Pa and 1 kPa for the
// 5 mm sand. (The dissertation's 5 kPa holds every grain up to 6 m/s here: the known miss of
// validation_numerical_efa_cohesion.cpp.)
TEST(ValidationNumericalEfa, CohesionRaisesTheCriticalVelocityAndShear) {
  double last_vc = 0, last_tc = 0;
  for (double w : {0.0, 0.3, 5.0}) {
    auto s = cohesive_ef(w);
    ASSERT_TRUE(s.find("critical_velocity.value")) << "w " << w << ": the run did not finish";
    ASSERT_FALSE(s["critical_velocity"]["value"].is_null()) << "w " << w << ": no erosion up to 6 m/s";
    const double vc = s["critical_velocity"]["value"].as_double();
    const double tc = s["critical_shear_stress"]["value"].as_double();
    std::printf("w %.2f J/m2 (c' %.0f Pa): v_c %.3g m/s, tau_c %.3g Pa, porosity %.3f\n", w, w / 0.005, vc,
                tc, s["sample_porosity"].as_double());
    EXPECT_GT(vc, last_vc) << "w " << w;
    EXPECT_GT(tc, last_tc) << "w " << w;
    if (w == 0.0) {
      EXPECT_NEAR(vc / 0.75, 1.0, 0.20) << "v_c without cohesion, §5.1.2";
    }
    last_vc = vc;
    last_tc = tc;
  }
}
