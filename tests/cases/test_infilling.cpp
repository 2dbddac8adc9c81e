// The pieces of the `infilling` case type (cases/infilling.hpp; issue 15 part 3): the receding
// hydrograph and its reading, its integration against a hand-computed integral, and the closure of
// the grain mass ledger the case keeps (feed_setup.hpp). Milliseconds.
#include <gtest/gtest.h>

#include <numbers>

#include "../dem/dem_test_util.hpp"
#include "erosim/cases/feed_setup.hpp"
#include "erosim/cases/infilling.hpp"
#include "erosim/core/config.hpp"
#include "erosim/core/error.hpp"
#include "erosim/dem/simulation.hpp"
#include "erosim/rigs/rig.hpp"

namespace {

namespace cases = erosim::cases;
namespace core = erosim::core;

std::string input_error(const std::string& toml) {
  try {
    core::Config c = core::Config::from_string(toml);
    cases::read_receding_hydrograph(c.root());
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// §5.2: "The hydrograph starts from 2 m/s and decreases to 0.5 m/s in 12 hours after the peak".
TEST(InfillingHydrograph, TheDefaultRecedesFrom2To05MPerSIn12Hours) {
  const auto h = cases::default_receding_hydrograph();
  ASSERT_GE(h.time_s.size(), 2u);
  EXPECT_DOUBLE_EQ(h.time_s.front(), 0.0);
  EXPECT_DOUBLE_EQ(h.time_s.back(), 12 * 3600.0);
  EXPECT_DOUBLE_EQ(h.velocity_m_per_s.front(), 2.0);
  EXPECT_DOUBLE_EQ(h.velocity_m_per_s.back(), 0.5);
  for (std::size_t i = 1; i < h.time_s.size(); ++i)
    EXPECT_LT(h.velocity_m_per_s[i], h.velocity_m_per_s[i - 1]);
}

TEST(InfillingHydrograph, ReadsHoursMinutesOrSeconds) {
  core::Config c =
      core::Config::from_string("[hydrograph]\ntime_min = [0, 30, 90]\nvelocity_m_per_s = [2, 1, 0.5]\n");
  const auto h = cases::read_receding_hydrograph(c.root());
  ASSERT_EQ(h.time_s.size(), 3u);
  EXPECT_DOUBLE_EQ(h.time_s[2], 5400.0);
  core::Config d =
      core::Config::from_string("[hydrograph]\ntime_h = [0, 1.5]\nvelocity_m_per_s = [2, 0.5]\n");
  EXPECT_DOUBLE_EQ(cases::read_receding_hydrograph(d.root()).time_s[1], 5400.0);
}

// issue 15: "a hydrograph whose times do not increase -> exit 2 with the key named"
TEST(InfillingHydrograph, BadInputNamesTheKey) {
  std::string e = input_error("[hydrograph]\ntime_h = [0, 6, 6]\nvelocity_m_per_s = [2, 1, 0.5]\n");
  EXPECT_NE(e.find("hydrograph.time_h"), std::string::npos) << e;
  EXPECT_NE(e.find("times that increase"), std::string::npos) << e;
  EXPECT_NE(e.find("6 after 6"), std::string::npos) << e;
  e = input_error("[hydrograph]\ntime_s = [0, 10, 5]\nvelocity_m_per_s = [2, 1, 0.5]\n");
  EXPECT_NE(e.find("hydrograph.time_s"), std::string::npos) << e;
  e = input_error("[hydrograph]\ntime_h = [0, 6]\nvelocity_m_per_s = [2, 1, 0.5]\n");
  EXPECT_NE(e.find("hydrograph.velocity_m_per_s"), std::string::npos) << e;
  e = input_error("[hydrograph]\ntime_h = [0, 6]\nvelocity_m_per_s = [2, 0]\n");
  EXPECT_NE(e.find("velocities > 0"), std::string::npos) << e;
  e = input_error("[hydrograph]\nvelocity_m_per_s = [2, 1]\n");
  EXPECT_NE(e.find("hydrograph.time_h"), std::string::npos) << e;
}

// By hand: rates 3, 2, 1, 0.5 kg/s at 0, 2, 6, 12 h. The trapezoids: 2 h x 2.5 + 4 h x 1.5 + 6 h x
// 0.75 = 5 + 6 + 4.5 = 15.5 kg/s h = 55 800 kg; the time at each node: 1, 3, 5, 3 h, and
// 3 x 1 + 2 x 3 + 1 x 5 + 0.5 x 3 = 15.5 kg/s h alike.
TEST(InfillingHydrograph, IntegrationIsTheHandComputedTrapezoid) {
  const std::vector<double> t{0, 2 * 3600.0, 6 * 3600.0, 12 * 3600.0}, rate{3, 2, 1, 0.5};
  const auto w = cases::node_durations(t);
  ASSERT_EQ(w.size(), 4u);
  EXPECT_DOUBLE_EQ(w[0], 3600.0);
  EXPECT_DOUBLE_EQ(w[1], 3 * 3600.0);
  EXPECT_DOUBLE_EQ(w[2], 5 * 3600.0);
  EXPECT_DOUBLE_EQ(w[3], 3 * 3600.0);
  const auto m = cases::cumulative_mass(t, rate);
  EXPECT_DOUBLE_EQ(m[0], 0.0);
  EXPECT_DOUBLE_EQ(m[1], 5 * 3600.0);
  EXPECT_DOUBLE_EQ(m[2], 11 * 3600.0);
  EXPECT_DOUBLE_EQ(m[3], 55800.0);
  double sum = 0;
  for (std::size_t i = 0; i < t.size(); ++i) sum += rate[i] * w[i];
  EXPECT_NEAR(sum, 55800.0, 1e-9);
}

// The ledger every coupled run keeps (cases/feed_setup.hpp; the infilling case's since it took the
// coupled cases' ledger): in the domain + removed = initial, with grains leaving between updates, and
// the escapes of the bed's preparation not booked to the run. A restored checkpoint keeps their
// count but not their mass; counted, they made the grain counts disagree by one per escape.
TEST(InfillingLedger, BooksOnlyTheRunsOwnEscapes) {
  namespace dt = erosim::dem::test;
  auto s = dt::settings(dt::model("hertz", "none", "none"), 1e-5, {0, 0, 0}, 0.05);
  s.warn_on_escape = false;
  const auto materials = dt::table(dt::material(1e7, 0.3, 2650));
  erosim::dem::Simulation prep(materials, s);
  for (int i = 0; i < 10; ++i) prep.particles().add({0.008 * (i - 5), 0, 0}, 1e-3, 2650, 0);
  prep.particles().add({0.049, 0, 0}, 1e-3, 2650, 0, {100, 0, 0});  // leaves at once
  prep.setup();
  for (int k = 0; k < 100; ++k) prep.step();
  ASSERT_EQ(prep.removed_particles(), 1u);
  erosim::dem::Simulation run(materials, s);
  run.restore(prep.checkpoint());
  ASSERT_EQ(run.removed_particles(), 1u);  // the count comes with the checkpoint, the mass does not
  ASSERT_DOUBLE_EQ(run.removed_mass(), 0.0);

  const auto c = erosim::core::Config::from_string("[geometry]\nkind = \"infill_channel\"\n");
  const auto rig = erosim::rigs::make_coupled_rig(c.root());
  const cases::CoupledFeeds feeds({}, *rig, 1.0, materials, run);
  auto l = feeds.ledger(run);
  EXPECT_EQ(l.initial_count, 10u);
  EXPECT_EQ(l.removed_count, 0u);
  EXPECT_TRUE(l.closes(feeds.smallest_grain_mass()));
  const double one = run.particles().mass[0];
  run.particles().v[0] = {0, 0, 100};  // this one leaves during the run (upwards, past no grain)
  for (int k = 0; k < 100; ++k) run.step();
  l = feeds.ledger(run);
  EXPECT_EQ(l.removed_count, 1u);
  EXPECT_NEAR(l.removed, one, 1e-18);
  EXPECT_EQ(l.in_domain_count + l.removed_count, l.initial_count);
  EXPECT_LE(std::abs(l.imbalance()), 1e-18);
  EXPECT_TRUE(l.closes(feeds.smallest_grain_mass()));
}
