// The seepage permeameter against the dissertation (issue 14; docs/validation.md §9 "Permeameter"):
// the clean-water permeability of a fixed sample against Ergun (about 40 s), and the single-size
// contact-erosion pairs of Fig. 5-56 (four runs, about 5 minutes on one core). The graded pairs
// and the twelve suffusion samples are in validation_long_permeameter.cpp.
#include <gtest/gtest.h>

#include <string>

#include "permeameter_validation_util.hpp"
#include "validation_util.hpp"

using erosim::test::run_permeameter_case;
using erosim::test::test_scratch_dir;

// Before any grain moves: the gradient through the sample is the prescribed head over its length
// (issue 14: exactly; 2 % for the layer-mean pressures of the collocated solver), and the pressure
// drop matches Ergun at the sample's porosity within 10 %. Gidaspow is Ergun per grain, so it must
// meet it; the dissertation's Di Felice is 12-14 % below (its closed form's offset, §9 "Fixed
// bed"): a known miss, recorded at 0.864 (docs/validation.md §9 Permeameter, "Permeability first").
TEST(ValidationPermeameter, PermeabilityOfAFixedSampleAgainstErgun) {
  const auto root = test_scratch_dir("erosim_validation_permeability");
  for (const std::string drag : {"gidaspow", "di_felice"}) {
    const auto r = run_permeameter_case("permeability_fixed.toml", root / drag,
                                        "--set coupling.drag='\"" + drag + "\"'");
    ASSERT_TRUE(r.summary.is_object()) << drag;
    const double i = r.number("final_hydraulic_gradient");
    const double i0 = r.number("final_nominal_gradient");
    const double ergun = r.number("pressure_drop_over_ergun");
    std::printf("%s: i %.4f against the nominal %.4f; dp / Ergun %.3f\n", drag.c_str(), i, i0, ergun);
    EXPECT_NEAR(i / i0, 1.0, 0.02) << drag;
    EXPECT_TRUE(r.conserved());
    if (drag == "gidaspow") {
      EXPECT_NEAR(ergun, 1.0, 0.10) << "Gidaspow against Ergun";
    } else {
      EXPECT_KNOWN_MISS((erosim::testing::KnownMiss{
                            "Di Felice drag: the fixed sample's pressure drop over Ergun", 0.10, -0.136,
                            -0.136, 0.0005, "docs/validation.md §9 Permeameter (permeability)"}),
                        ergun - 1);
    }
  }
}

// Fig. 5-56, single sizes (5 mm fines over a 15, 20 or 25 mm layer, the open protocol, the 1 %
// rule on the fines): D_c/D_f = 3 stays below 1 %; 4 is below 1 % at n = 0.40 and above at 0.44;
// 5 loses substantially (here: above 1 % and still losing at the end, as 4 at n = 0.44).
TEST(ValidationPermeameter, ContactErosionSingleSizesOfFig556) {
  const auto root = test_scratch_dir("erosim_validation_contact");
  struct Pair {
    std::string name, sets;
    bool stable;
  };
  const std::vector<Pair> pairs{
      {"Dc/Df 3", "--set 'layer[0].diameter_m=0.015' --set geometry.screen_aperture_m=0.008", true},
      {"Dc/Df 4, n 0.44", "", false},
      {"Dc/Df 4, n 0.40",
       "--set 'layer[0].porosity=0.40' --set 'layer[1].porosity=0.40' --set sample.deposition_friction=0.1",
       true},
      {"Dc/Df 5", "--set 'layer[0].diameter_m=0.025' --set geometry.screen_aperture_m=0.010", false},
  };
  int k = 0;
  for (const auto& p : pairs) {
    const auto r = run_permeameter_case("contact_5_20mm.toml", root / ("pair" + std::to_string(k++)), p.sets);
    ASSERT_TRUE(r.summary.is_object()) << p.name;
    std::printf("%s: loss %.2f %% of the fines, %s\n", p.name.c_str(), r.final_loss(), r.verdict().c_str());
    EXPECT_TRUE(r.conserved()) << p.name;
    if (p.stable) {
      EXPECT_LT(r.final_loss(), 1.0) << p.name;
      EXPECT_EQ(r.verdict(), "stable") << p.name;
    } else {
      EXPECT_GT(r.final_loss(), 1.0) << p.name;
      EXPECT_EQ(r.verdict(), "unstable") << p.name;
      EXPECT_GT(r.number("final_loss_rate_percent_per_s"), 0.0) << p.name << ": still losing";
    }
  }
}
