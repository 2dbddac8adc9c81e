// The permeameter's DEM pieces (issue 14): the screen (a wall with an aperture), the sink with its
// ledger, and layered packing.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "dem_test_util.hpp"
#include "erosim/dem/packing.hpp"
#include "erosim/dem/sink.hpp"

namespace erosim::dem::test {
namespace {

Settings falling(double dt) {
  Settings st = settings(model("hertz", "hertz_mindlin", "mindlin"), dt, {0, 0, -9.81}, 1.0);
  st.allow_large_time_step = false;
  return st;
}

// A screen of aperture a holds a grain of diameter 1.5 a (it comes to rest on the plane, its centre
// one radius above it up to the Hertz overlap) and lets grains of diameter 0.5 a and exactly a fall
// through as if it were not there (free fall: z = z0 - g t^2 / 2).
TEST(Screen, HoldsLargerGrainsAndPassesFinerOnes) {
  const double a = 4e-3;
  Simulation s(table(material(1e7, 0.3, 2650, 0.2, 0.5)), falling(2e-6));
  s.walls().push_back(Wall::screen({0, 0, 0}, {0, 0, 1}, a));
  const double z0 = 0.01;
  s.particles().add({0, 0, z0}, 0.75 * a, 2650, 0);     // coarse: held
  s.particles().add({0.02, 0, z0}, 0.25 * a, 2650, 0);  // fine: passes
  s.particles().add({-0.02, 0, z0}, 0.5 * a, 2650, 0);  // d = aperture: passes
  s.setup();
  const double t = 0.2;
  s.run(static_cast<std::int64_t>(std::llround(t / 2e-6)));
  const auto& p = s.particles();
  const double free_fall = z0 - 0.5 * 9.81 * s.time() * s.time();
  EXPECT_NEAR(p.x[1].z, free_fall, 1e-6);
  EXPECT_NEAR(p.x[2].z, free_fall, 1e-6);
  EXPECT_NEAR(p.x[0].z, 0.75 * a, 0.02 * 0.75 * a);  // resting on the screen
  EXPECT_LT(std::abs(p.v[0].z), 0.05);
  EXPECT_THROW(Wall::screen({0, 0, 0}, {0, 0, 1}, 0.0), std::invalid_argument);
}

// The sink takes the grains below its level, records id, diameter, mass and time, and the count is
// conserved: grains left + grains in the ledger = grains at the start.
TEST(Sink, TakesGrainsBelowTheLevelAndKeepsALedger) {
  Simulation s(table(material(1e7, 0.3, 2650, 0.2, 0.5)), falling(2e-6));
  for (int k = 0; k < 10; ++k) s.particles().add({0.01 * k, 0, 0.002 * k}, 1e-3 + 1e-4 * k, 2650, 0);
  const std::size_t n0 = s.particles().size();
  s.setup();
  Sink sink(-0.01);
  double expected_mass = 0;
  std::size_t left = n0;
  for (int step = 0; step < 200; ++step) {
    s.run(250);  // 0.5 ms
    sink.apply(s);
    ASSERT_EQ(s.particles().size() + sink.count(), n0);
    for (std::size_t i = 0; i < s.particles().size(); ++i) EXPECT_GE(s.particles().x[i].z, -0.01);
    left = s.particles().size();
  }
  EXPECT_EQ(left, 0u);  // all fell 0.01 + 0.018 m within 0.1 s
  for (const auto& r : sink.ledger()) {
    expected_mass += sphere_mass(2650, 0.5 * r.diameter);
    EXPECT_LT(r.x.z, -0.01);
    // a grain released at rest from z0 crosses the level at sqrt(2 (z0 - level) / g); the ledger
    // time is the first check after that (0.5 ms apart)
    const double z0 = 0.002 * static_cast<double>(r.id);
    const double t_cross = std::sqrt(2 * (z0 + 0.01) / 9.81);
    EXPECT_GE(r.time, t_cross - 1e-9);
    EXPECT_LE(r.time, t_cross + 0.5e-3 + 1e-9);
  }
  EXPECT_NEAR(sink.mass(), expected_mass, 1e-12 * expected_mass);
  double fine = 0;  // radii 1.0, 1.1 and 1.2 mm: diameters <= 2.5 mm
  for (int k = 0; k < 3; ++k) fine += sphere_mass(2650, 1e-3 + 1e-4 * k);
  EXPECT_NEAR(sink.mass_finer_than(2.5e-3, 1.0), fine, 1e-12 * fine);
  EXPECT_EQ(sink.mass_finer_than(1.0, 0.0), 0.0);
}

// Removing grains keeps the contact history of the others: after the sink has taken a grain that
// fell through the screen and a few grains of the resting packing, every remaining touching pair
// has the tangential spring it had before, and the run goes on without a jump in the overlaps.
TEST(Sink, RemovalKeepsTheOthersContactHistory) {
  Settings st = falling(1e-5);
  st.domain.lo = {-0.1, -0.1, -1.0};
  st.domain.hi = {0.1, 0.1, 0.3};
  Simulation s(table(material(1e7, 0.3, 2650, 0.2, 0.5, 0.1)), st);
  s.walls().push_back(Wall::screen({0, 0, 0}, {0, 0, 1}, 3e-3));  // holds the 4 mm grains
  s.walls().push_back(Wall::cylinder({0.015, 0.015, 0}, {0, 0, 1}, 0.015, -1, 1, true));
  insert_without_overlap(s, Region::cylinder({0.015, 0.015, 0}, 0.015, 0, 0.08),
                         std::vector<double>(150, 2e-3), 0, 2650, 3);
  s.particles().add({0.015, 0.015, -0.05}, 1e-3, 2650, 0);  // a 2 mm grain below the screen: falls
  s.setup();
  s.run(25000);  // 0.25 s
  using Key = std::pair<std::int64_t, std::int64_t>;
  auto springs = [](const Simulation& sim) {
    std::map<Key, Vec3> m;
    const auto& nl = sim.neighbours();
    const auto& id = sim.particles().id;
    for (std::size_t i = 0; i + 1 < nl.offset.size(); ++i)
      for (std::uint32_t q = nl.offset[i]; q < nl.offset[i + 1]; ++q)
        if (nl.history[q].touching) m[{id[i], id[nl.partner[q]]}] = nl.history[q].shear;
    return m;
  };
  const auto before = springs(s);
  // the sink takes the grain below the screen, remove_particles the grains above z = 8 mm
  std::set<std::int64_t> gone;
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    if (s.particles().x[i].z < -0.1 || s.particles().x[i].z > 0.008) gone.insert(s.particles().id[i]);
  Sink sink(-0.1);
  sink.apply(s);
  EXPECT_EQ(sink.count(), 1u);
  EXPECT_EQ(sink.ledger()[0].id, 150);
  std::vector<char> keep2(s.particles().size(), 1);
  for (std::size_t i = 0; i < keep2.size(); ++i) keep2[i] = !gone.count(s.particles().id[i]);
  s.remove_particles(keep2);
  EXPECT_EQ(s.particles().size(), 151 - gone.size());
  EXPECT_GT(gone.size(), 5u);
  const auto after = springs(s);
  std::size_t kept = 0;
  for (const auto& [k, xi] : before) {
    if (gone.count(k.first) || gone.count(k.second)) continue;
    ++kept;
    const auto it = after.find(k);
    ASSERT_NE(it, after.end()) << k.first << "-" << k.second;
    EXPECT_EQ(it->second.x, xi.x);
    EXPECT_EQ(it->second.y, xi.y);
  }
  EXPECT_EQ(after.size(), kept);
  EXPECT_GT(kept, 50u);
  const double overlap = s.contact_statistics().max_overlap_ratio;
  s.run(100);
  EXPECT_LT(s.contact_statistics().max_overlap_ratio, 2 * overlap + 1e-3);
}

// Two layers, coarse then fine: every layer is placed, each settles on the one below (its top is
// higher), and the fine layer lies above the coarse one (mean heights).
TEST(Packing, TwoLayersFinesOverCoarse) {
  Settings st = falling(2e-5);
  st.domain.lo = {-0.01, -0.01, -0.01};
  st.domain.hi = {0.05, 0.05, 0.6};
  Simulation s(table(material(1e7, 0.3, 2650, 0.2, 0.5, 0.1)), st);
  s.walls().push_back(Wall::plane({0, 0, 0}, {0, 0, 1}));
  s.walls().push_back(Wall::plane({0, 0, 0}, {1, 0, 0}));
  s.walls().push_back(Wall::plane({0.04, 0, 0}, {-1, 0, 0}));
  s.walls().push_back(Wall::plane({0, 0, 0}, {0, 1, 0}));
  s.walls().push_back(Wall::plane({0, 0.04, 0}, {0, -1, 0}));
  std::vector<PackLayer> layers{{std::vector<double>(60, 4e-3), 0, 2650},
                                {std::vector<double>(300, 2e-3), 0, 2650}};
  SettleCriteria c;
  c.max_time = 0.6;
  c.ke_ratio = 1e-4;
  const auto out = pack_layers(
      s, layers,
      [](double lo, double hi) {
        return Region::box({0, 0, lo}, {0.04, 0.04, hi});
      },
      0.0, 0.3, 5, c);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].placed, 60u);
  EXPECT_EQ(out[1].placed, 300u);
  EXPECT_GT(out[1].z_top, out[0].z_top);
  double zc = 0, zf = 0;
  const auto& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i) (p.radius[i] > 3e-3 ? zc : zf) += p.x[i].z;
  EXPECT_GT(zf / 300, zc / 60);
  EXPECT_EQ(p.size(), 360u);
}

// The grains drawn for a solid volume fill it to within one largest grain.
TEST(Packing, DiametersForAVolume) {
  auto inv = [](double u) { return 2e-3 + 4e-3 * u; };
  const double v = 1e-4;
  const auto d = sample_diameters_for_volume(inv, v, 9);
  double vs = 0;
  for (double x : d) vs += std::numbers::pi / 6 * x * x * x;
  EXPECT_NEAR(vs, v, 2 * std::numbers::pi / 6 * 6e-3 * 6e-3 * 6e-3);
  const auto e = sample_diameters_for_volume([](double) { return 5e-3; }, v, 9);
  EXPECT_EQ(e.size(), static_cast<std::size_t>(std::round(v / (std::numbers::pi / 6 * 1.25e-7))));
}

}  // namespace
}  // namespace erosim::dem::test
