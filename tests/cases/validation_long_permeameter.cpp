// The seepage permeameter against the dissertation, the long runs (issue 14; docs/validation.md §9
// "Permeameter"): the five graded contact-erosion pairs of Table 5-5 / Fig. 5-60 (about 22 minutes
// on 2 cores) and the twelve suffusion samples of Table 5-6 / Fig. 5-66 with the tally of the
// geometric criteria (the example sweep, about 30 minutes on 2 cores). Label validation-long.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <thread>
#include <vector>

#include "permeameter_validation_util.hpp"
#include "validation_util.hpp"

namespace fs = std::filesystem;
using erosim::test::PermeameterRun;
using erosim::test::q;
using erosim::test::run_erosim;
using erosim::test::run_permeameter_case;
using erosim::test::test_scratch_dir;

// Table 5-5 / Fig. 5-60 (2-10 mm fines over a graded coarse layer, the 1 % rule on the fines):
//  * 10-50 mm (D15F/D85B 2.49) loses less than 1 %;
//  * 20-50 mm (3.07 and 3.20) loses more than 1 %, "with the rate falling to about zero after
//    about 1 s": here, the loss after 1 s adds less than the 1 % threshold itself;
//  * 30-50 mm (4.24) and 40-50 mm (5.34) are progressive: the loss after 1 s adds more than 1 %.
TEST(ValidationPermeameter, ContactErosionGradedPairsOfTable55) {
  const auto root = test_scratch_dir("erosim_validation_graded");
  enum class Form { stable, levelling_off, progressive };
  struct Pair {
    std::string file;
    Form form;
  };
  const std::vector<Pair> pairs{{"contact_graded_10-50mm.toml", Form::stable},
                                {"contact_graded_20-50mm_n0.407.toml", Form::levelling_off},
                                {"contact_graded_20-50mm_n0.421.toml", Form::levelling_off},
                                {"contact_graded_30-50mm.toml", Form::progressive},
                                {"contact_graded_40-50mm.toml", Form::progressive}};
  // two at a time, one thread each (the runs do not depend on the thread count)
  std::vector<PermeameterRun> runs(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); k += 2) {
    std::vector<std::thread> pool;
    for (std::size_t j = k; j < std::min(k + 2, pairs.size()); ++j)
      pool.emplace_back([&, j] { runs[j] = run_permeameter_case(pairs[j].file, root / std::to_string(j)); });
    for (auto& t : pool) t.join();
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto& r = runs[k];
    const std::string& name = pairs[k].file;
    ASSERT_TRUE(r.summary.is_object()) << name;
    const double late = r.final_loss() - r.loss_at(1.0);
    std::printf("%s: loss %.2f %% of the fines at 1.5 s, %.2f %% of it after 1 s, %s\n", name.c_str(),
                r.final_loss(), late, r.verdict().c_str());
    EXPECT_TRUE(r.conserved()) << name;
    switch (pairs[k].form) {
      case Form::stable:
        EXPECT_LT(r.final_loss(), 1.0) << name;
        break;
      case Form::levelling_off:
        EXPECT_GT(r.final_loss(), 1.0) << name;
        EXPECT_LT(late, 1.0) << name << ": the rate falls to about zero after 1 s";
        break;
      case Form::progressive:
        EXPECT_GT(r.final_loss(), 1.0) << name;
        EXPECT_GT(late, 1.0) << name << ": progressive";
        break;
    }
  }
}

namespace {

/// criterion -> verdict, from a row's criteria.csv (criterion, quantity, value, verdict, ...).
std::map<std::string, std::string> criteria_verdicts(const fs::path& csv) {
  const auto t =
      erosim::core::CsvTable::read(csv, {"criterion", "quantity", "verdict", "simulated", "agrees"});
  std::map<std::string, std::string> out;
  for (std::size_t i = 0; i < t.rows(); ++i) out[t.text_column("criterion")[i]] = t.text_column("verdict")[i];
  return out;
}

}  // namespace

// Fig. 5-66 and Tables 5-8 to 5-12, on the reduced samples of cases/sweeps/suffusion_samples.toml
// (D 0.15 m, L 0.10 m, the open protocol, the 2 % rule on the sample's mass). The dissertation's
// simulations: G1S3, G2S3, G3S3, G1S4, G2S4, G3S4 and G3S2 above 2 %; G1S1, G2S1, G3S1, G1S2, G2S2
// below; only G1S1 and G1S2 below 1 %. Met by nine of the twelve. G1S3 and G2S3 stay below 2 % and
// G3S2 far below, and four samples besides G1S1 and G1S2 lose less than 1 %: known misses, because
// the fines percolate out of the coarse skeletons while the sample is packed (recorded in
// docs/validation.md §9 "All twelve suffusion samples"). Then the criteria: against the
// dissertation's simulated verdicts, erosim's own criteria must give the dissertation's counts
// (Tables 5-8 to 5-12: Istomina 5/12, Kezdi 9/12, Kenney & Lau 11/12, Li & Fannin 11/12, Burenkova
// 10/12; Burenkova gives 9, a known miss: the D15 of the built G1S3 curve).
TEST(ValidationPermeameter, SuffusionTwelveSamplesOfFig566) {
  const auto out = test_scratch_dir("erosim_validation_suffusion") / "sweep";
  const std::string sweep = std::string(EROSIM_SOURCE_DIR) + "/cases/sweeps/suffusion_samples.toml";
  const auto r = run_erosim("sweep " + q(sweep) + " -o " + q(out) + " --jobs 2 --threads 1 --no-plots");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::map<std::string, bool> unstable{
      {"G1S1", false}, {"G2S1", false}, {"G3S1", false}, {"G1S2", false}, {"G2S2", false}, {"G1S3", true},
      {"G2S3", true},  {"G3S3", true},  {"G1S4", true},  {"G2S4", true},  {"G3S4", true},  {"G3S2", true}};
  const std::string src = "docs/validation.md §9 Permeameter (all twelve suffusion samples)";
  // the recorded losses (% of the sample) of the samples that miss a threshold of the dissertation
  const std::map<std::string, double> below_two{{"G1S3", 1.6466}, {"G2S3", 1.7537}, {"G3S2", 0.2441}};
  const std::map<std::string, double> below_one{{"G2S1", 0.1278}, {"G2S2", 0.2904}, {"G3S1", 0.0453}};
  std::map<std::string, int> agree;
  for (const auto& [id, diss_unstable] : unstable) {
    erosim::test::PermeameterRun row;
    row.out = out / id;
    row.summary = erosim::core::Json::parse(erosim::test::slurp(row.out / "summary.json"));
    const double loss = row.final_loss();
    std::printf("%s: loss %.3f %% of the sample, %s (dissertation: %s)\n", id.c_str(), loss,
                row.verdict().c_str(), diss_unstable ? "unstable" : "stable");
    EXPECT_TRUE(row.conserved()) << id;
    if (below_two.count(id)) {
      EXPECT_KNOWN_MISS(
          (erosim::testing::KnownMiss{id + ": loss against Fig. 5-66's 2 %", 0.0, below_two.at(id) / 2 - 1,
                                      below_two.at(id) / 2 - 1, 0.00005, src}),
          loss / 2 - 1);
    } else {
      EXPECT_EQ(row.verdict(), diss_unstable ? "unstable" : "stable") << id;
      if (diss_unstable) {
        EXPECT_GT(row.number("final_loss_rate_percent_per_s"), 0.0) << id << ": still growing";
      }
    }
    if (!diss_unstable && id != "G1S1" && id != "G1S2") {
      // the dissertation: only G1S1 and G1S2 below 1 %
      EXPECT_KNOWN_MISS(
          (erosim::testing::KnownMiss{id + ": loss against 1 % (only G1S1 and G1S2 below it)", 0.0,
                                      below_one.at(id) - 1, below_one.at(id) - 1, 0.00005, src}),
          loss - 1);
    }
    if (id == "G1S1" || id == "G1S2") {
      EXPECT_LT(loss, 1.0) << id;
    }
    for (const auto& [criterion, verdict] : criteria_verdicts(row.out / "criteria.csv"))
      agree[criterion] += (verdict == "unstable") == diss_unstable;
  }
  EXPECT_EQ(agree["istomina"], 5);
  EXPECT_EQ(agree["kezdi"], 9);
  EXPECT_EQ(agree["kenney_lau"], 11);
  EXPECT_EQ(agree["li_fannin"], 11);
  EXPECT_KNOWN_MISS((erosim::testing::KnownMiss{"Burenkova's agreements with the dissertation's simulations",
                                                0.0, -1, -1, 0, src, 1, " of 12"}),
                    agree["burenkova"] - 10);
}
