// Grain feeds, the mass ledger and the plane flux meter (cfddem/grain_feed.hpp, issue 15): the
// inserted mass against rate x time to one grain, concentration = c Q (through a ramped inlet: c
// times the flow that passed), the number rate, no overlap, the backlog of a full region inserted later
// (never dropped), the fluid velocity as the initial velocity, the feed window, and the engine keeping the
// contact history of the grains already there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "../dem/dem_test_util.hpp"
#include "erosim/cfddem/grain_feed.hpp"
#include "erosim/dem/packing.hpp"

using erosim::cfddem::FeedRate;
using erosim::cfddem::GrainFeed;
using erosim::cfddem::GrainFeedSpec;
using erosim::cfddem::MassLedger;
using erosim::cfddem::PlaneMassFlux;
using erosim::dem::Region;
using erosim::dem::Simulation;
using erosim::dem::Vec3;
namespace dt = erosim::dem::test;

namespace {

const double pi = std::numbers::pi;
double grain_mass(double d, double rho = 2650) {
  return rho * pi / 6 * d * d * d;
}

Simulation empty_box(double box = 0.2) {
  auto s = dt::settings(dt::model("hertz", "none", "mindlin"), 1e-5, {0, 0, 0}, box);
  return Simulation(dt::table(dt::material(1e7, 0.3, 2650, 0.5, 0.5)), s);
}

GrainFeedSpec one_size(double d, FeedRate kind, double rate) {
  GrainFeedSpec s;
  s.region = Region::box({0, 0, 0}, {0.05, 0.05, 0.05});
  s.kind = kind;
  s.rate = rate;
  s.sizes = [d](double) { return d; };
  s.density = 2650;
  return s;
}

const auto still = [](const Vec3&) { return Vec3{}; };

}  // namespace

TEST(GrainFeed, InsertsTheMassRateTimesTheTimeToOneGrain) {
  auto sim = empty_box();
  const double d = 2e-3, rate = 0.01;  // kg/s: 90 grains of 2 mm per second
  GrainFeed feed(one_size(d, FeedRate::mass_rate, rate));
  for (int k = 1; k <= 100; ++k) feed.feed(sim, k * 1e-3, still);  // 0.1 s in steps of 1 ms
  const double m = grain_mass(d);
  EXPECT_LE(feed.inserted_mass(), rate * 0.1 + 1e-15);
  EXPECT_GT(feed.inserted_mass(), rate * 0.1 - m);  // what is owed is less than one grain
  EXPECT_EQ(feed.inserted_count(), sim.particles().size());
  EXPECT_EQ(feed.inserted_count(), static_cast<std::size_t>(std::floor(rate * 0.1 / m + 1e-9)));
  EXPECT_LT(feed.backlog_mass(), m);
}

TEST(GrainFeed, ConcentrationIsAMassRateOfTheVolumeFlow) {
  auto spec = one_size(1e-3, FeedRate::concentration, 5.0);  // 5 g/L = 5 kg/m^3
  spec.volume_flow = 0.1016 * 0.0508 * 1.0;                  // the EFA channel at 1 m/s
  GrainFeed feed(spec);
  EXPECT_DOUBLE_EQ(feed.mass_rate(), 5.0 * spec.volume_flow);
  // more solid than a feed can place (0.3 of the flow's volume) is refused, as is no flow at all
  spec.rate = 0.31 * 2650;
  EXPECT_THROW(GrainFeed{spec}, std::invalid_argument);
  spec.rate = 5.0;
  spec.volume_flow = 0;
  EXPECT_THROW(GrainFeed{spec}, std::invalid_argument);
}

TEST(GrainFeed, AConcentrationFollowsARampedInflow) {
  // an inlet ramped from rest over 0.1 s: the feed owes c times the flow that passed,
  // c Q (0.2 - 0.1 / 2), not c times the full flow for the whole 0.2 s
  auto sim = empty_box();
  const double d = 1e-3, c = 5.0, ramp = 0.1;
  auto spec = one_size(d, FeedRate::concentration, c);
  spec.volume_flow = 1e-3;  // m^3/s at the full inflow
  spec.volume_flow_at = [q = spec.volume_flow, ramp](double t) { return q * std::min(1.0, t / ramp); };
  GrainFeed feed(spec);
  EXPECT_DOUBLE_EQ(feed.mass_rate(), c * spec.volume_flow);       // quoted at the full inflow
  for (int k = 1; k <= 50; ++k) feed.feed(sim, k * 1e-3, still);  // halfway up the ramp
  const double m = grain_mass(d),
               at_half = c * spec.volume_flow * 0.05 * 0.05 / (2 * ramp);  // c Q t^2/(2 T_r)
  EXPECT_LE(feed.inserted_mass(), at_half + 1e-15);
  EXPECT_GT(feed.inserted_mass(), at_half - m);
  for (int k = 51; k <= 200; ++k) feed.feed(sim, k * 1e-3, still);
  const double owed = c * spec.volume_flow * (0.2 - 0.5 * ramp);
  EXPECT_LE(feed.inserted_mass(), owed + 1e-12);
  EXPECT_GT(feed.inserted_mass(), owed - m);
}

TEST(GrainFeed, NumberRateCountsGrains) {
  auto sim = empty_box();
  GrainFeed feed(one_size(3e-3, FeedRate::number_rate, 250.0));
  for (int k = 1; k <= 40; ++k) feed.feed(sim, k * 1e-3, still);
  EXPECT_EQ(feed.inserted_count(), 10u);  // 250/s x 0.04 s
}

TEST(GrainFeed, PlacesGrainsWithoutOverlapWithTheFluidVelocity) {
  auto sim = empty_box();
  // grains already in the region
  erosim::dem::insert_without_overlap(sim, Region::box({0, 0, 0}, {0.05, 0.05, 0.05}),
                                      std::vector<double>(200, 2e-3), 0, 2650, 11);
  const std::size_t before = sim.particles().size();
  GrainFeed feed(one_size(3e-3, FeedRate::number_rate, 5000.0));
  const auto flow = [](const Vec3& x) { return Vec3{1.0 + 10 * x.z, 0, 0}; };
  feed.feed(sim, 0.05, flow);
  const auto& p = sim.particles();
  ASSERT_EQ(p.size(), before + 250);
  for (std::size_t i = before; i < p.size(); ++i) {
    EXPECT_DOUBLE_EQ(p.v[i].x, 1.0 + 10 * p.x[i].z);
    EXPECT_TRUE(feed.owns(p.id[i]));
  }
  for (std::size_t i = 0; i < before; ++i) EXPECT_FALSE(feed.owns(p.id[i]));
  EXPECT_TRUE(erosim::dem::overlapping_pairs(p.x, p.radius).empty());
}

TEST(GrainFeed, KeepsWhatFoundNoPlaceAndInsertsItWhenRoomFreesUp) {
  auto sim = empty_box();
  auto spec = one_size(4e-3, FeedRate::number_rate, 1e6);
  spec.region = Region::box({0, 0, 0}, {0.01, 0.01, 0.01});  // room for a few 4 mm grains only
  GrainFeed feed(spec);
  feed.feed(sim, 1e-3, still);  // 1000 due
  const std::size_t first = feed.inserted_count();
  EXPECT_GT(first, 0u);
  EXPECT_LT(first, 40u);
  EXPECT_GT(feed.backlog_mass(), 900 * grain_mass(4e-3));
  EXPECT_DOUBLE_EQ(feed.max_backlog_mass(), feed.backlog_mass());
  // carry the grains out of the region: the backlog is placed next time, none is lost
  for (auto& x : sim.particles().x) x.x += 0.1;
  sim.invalidate_neighbours();
  feed.feed(sim, 1e-3, still);  // no time passed: only the backlog
  EXPECT_GT(feed.inserted_count(), first);
  EXPECT_NEAR(feed.inserted_mass() + feed.backlog_mass(), 1000 * grain_mass(4e-3), 1e-9);
}

TEST(GrainFeed, FeedsOnlyInItsWindow) {
  auto sim = empty_box();
  auto spec = one_size(2e-3, FeedRate::number_rate, 1000.0);
  spec.start_time = 0.01;
  spec.end_time = 0.03;
  GrainFeed feed(spec);
  for (int k = 1; k <= 50; ++k) feed.feed(sim, k * 1e-3, still);
  EXPECT_EQ(feed.inserted_count(), 20u);
}

TEST(GrainFeed, AGradingIsFedByMass) {
  auto sim = empty_box(1.0);
  auto spec = one_size(0, FeedRate::mass_rate, 1.0);
  spec.region = Region::box({0, 0, 0}, {0.3, 0.3, 0.3});
  spec.sizes = [](double u) { return 1e-3 + 3e-3 * u; };  // 1 to 4 mm, linear in mass
  GrainFeed feed(spec);
  feed.feed(sim, 0.2, still);
  const auto& p = sim.particles();
  ASSERT_GT(p.size(), 500u);
  double total = 0, finer = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    total += p.mass[i];
    if (2 * p.radius[i] <= 2.5e-3) finer += p.mass[i];
  }
  EXPECT_NEAR(finer / total, 0.5, 0.03);  // half the mass below D50 = 2.5 mm
}

TEST(MassLedger, ClosesToAGrainAndCountsExactly) {
  MassLedger l;
  l.initial = 1.0, l.inserted = 0.5, l.removed = 0.25, l.in_domain = 1.25;
  l.initial_count = 10, l.inserted_count = 5, l.removed_count = 3, l.in_domain_count = 12;
  EXPECT_TRUE(l.closes(1e-3));
  l.in_domain += 1e-3;  // one grain too many
  EXPECT_FALSE(l.closes(1e-3));
  l.in_domain -= 1e-3;
  l.in_domain_count = 11;
  EXPECT_FALSE(l.closes(1e-3));
}

TEST(PlaneMassFlux, NetMassAcrossThePlane) {
  erosim::dem::Particles p;
  p.add({-0.01, 0, 0}, 1e-3, 2650, 0);
  p.add({-0.02, 0, 0}, 1e-3, 2650, 0);
  p.add({0.03, 0, 0}, 1e-3, 2650, 0);  // starts downstream: no crossing
  PlaneMassFlux meter(0.0);
  const auto all = [](std::int64_t) { return true; };
  meter.update(p, all);
  EXPECT_EQ(meter.net_mass(), 0.0);
  p.x[0].x = 0.01;  // crosses
  meter.update(p, all);
  EXPECT_DOUBLE_EQ(meter.net_mass(), p.mass[0]);
  p.x[0].x = -0.01, p.x[1].x = 0.02;  // one back, one over
  meter.update(p, all);
  EXPECT_DOUBLE_EQ(meter.net_mass(), p.mass[1]);
  // only the grains asked for count
  p.x[2].x = -0.05;
  meter.update(p, [](std::int64_t id) { return id != 2; });
  EXPECT_DOUBLE_EQ(meter.net_mass(), p.mass[1]);
}

// The engine keeps the contact and wall history of the grains already there when grains are
// inserted (a feed inserts every fluid step; before, every insertion dropped every tangential
// spring of a settled sample): a heap with grains inserted far from it moves as the heap without.
TEST(GrainInsertion, LeavesTheGrainsAlreadyThereAsTheyWere) {
  auto make = [] {
    auto st = dt::settings(dt::model("hertz", "hertz_mindlin", "mindlin", "force_proportional"), 1e-5,
                           {0, 0, -9.81}, 0.5);
    Simulation s(dt::table(dt::material(1e7, 0.3, 2650, 0.5, 0.5, 0.1)), st);
    s.walls().push_back(erosim::dem::Wall::plane({0, 0, 0}, {0, 0, 1}, 0));
    erosim::dem::insert_without_overlap(s, Region::box({0, 0, 0}, {0.03, 0.03, 0.06}),
                                        std::vector<double>(120, 2e-3), 0, 2650, 5);
    s.setup();
    s.run(20000);  // 0.2 s: a heap at rest with static springs
    return s;
  };
  Simulation a = make(), b = make();
  // b gets grains far above the heap, touching nothing
  erosim::dem::insert_without_overlap(b, Region::box({0.2, 0.2, 0.3}, {0.25, 0.25, 0.35}),
                                      std::vector<double>(20, 2e-3), 0, 2650, 9);
  a.run(2000);
  b.run(2000);
  ASSERT_EQ(b.particles().size(), a.particles().size() + 20);
  std::map<std::int64_t, Vec3> xa;
  for (std::size_t i = 0; i < a.particles().size(); ++i) xa[a.particles().id[i]] = a.particles().x[i];
  std::size_t same = 0;
  for (std::size_t i = 0; i < b.particles().size(); ++i) {
    const auto it = xa.find(b.particles().id[i]);
    if (it == xa.end()) continue;
    EXPECT_NEAR(b.particles().x[i].x, it->second.x, 1e-9);
    EXPECT_NEAR(b.particles().x[i].z, it->second.z, 1e-9);
    ++same;
  }
  EXPECT_EQ(same, 120u);
}

TEST(GrainRemoval, TheMassOfGrainsThatLeaveTheDomainIsBooked) {
  auto sim = empty_box(0.1);
  sim.particles().add({0, 0, 0}, 1e-3, 2650, 0, {100, 0, 0});  // leaves in 1 ms
  sim.particles().add({0, 0.05, 0}, 2e-3, 2650, 0);
  sim.setup();
  sim.run(200);
  EXPECT_EQ(sim.removed_particles(), 1u);
  EXPECT_DOUBLE_EQ(sim.removed_mass(), grain_mass(2e-3));
}
