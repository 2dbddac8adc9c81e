// Engine mechanics: thread-count independence, contact history across neighbour-list rebuilds,
// periodic boundaries, cylinder walls, moving walls, time-step checks.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "dem_test_util.hpp"
#include "erosim/dem/packing.hpp"

namespace erosim::dem::test {
namespace {

Simulation poured_box(int n) {
  const Material m = material(1e7, 0.3, 2650, 0.5, 0.5, 0.1);
  Settings st = settings(model("hertz", "hertz_mindlin", "mindlin", "force_proportional"), 0, {0, 0, -9.81});
  st.time_step = 0;
  st.domain.lo = {0, 0, 0};
  st.domain.hi = {0.04, 0.04, 0.2};
  Simulation s(table(m), st);
  insert_without_overlap(s, Region::box({0, 0, 0}, {0.04, 0.04, 0.2}), std::vector<double>(n, 0.0025), 0,
                         2650, 7);
  s.walls().push_back(Wall::plane({0, 0, 0}, {0, 0, 1}));
  s.walls().push_back(Wall::plane({0, 0, 0}, {1, 0, 0}));
  s.walls().push_back(Wall::plane({0.04, 0, 0}, {-1, 0, 0}));
  s.walls().push_back(Wall::plane({0, 0, 0}, {0, 1, 0}));
  s.walls().push_back(Wall::plane({0, 0.04, 0}, {0, -1, 0}));
  return s;
}

// Pair forces go to per-pair slots and are summed per particle in list order, so the result is
// bitwise the same on any number of threads.
TEST(Engine, ResultsIndependentOfThreadCount) {
  std::vector<Vec3> x[2];
  for (int k = 0; k < 2; ++k) {
    omp_set_num_threads(k + 1);
    Simulation s = poured_box(700);
    s.setup();
    s.run(400);
    x[k] = s.particles().x;
  }
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(x[0].size(), x[1].size());
  for (std::size_t i = 0; i < x[0].size(); ++i) {
    ASSERT_EQ(x[0][i].x, x[1][i].x) << i;
    ASSERT_EQ(x[0][i].z, x[1][i].z) << i;
  }
}

// The transpose of the half list (built in parallel, one range of pairs per thread) holds for each
// particle j exactly the pairs (i, j), in increasing pair order, whatever the number of threads.
TEST(Engine, TransposedListHoldsEachPartnersPairsInPairOrder) {
  for (int k = 1; k <= 3; ++k) {
    omp_set_num_threads(k);
    Simulation s = poured_box(700);
    s.setup();
    s.run(200);  // some rebuilds, with contact history carried
    const NeighbourList& nl = s.neighbours();
    const std::size_t n = s.particles().size();
    ASSERT_EQ(nl.rev_offset.size(), n + 1);
    ASSERT_EQ(nl.rev_pair.size(), nl.pairs());
    ASSERT_GT(nl.pairs(), 100u);  // a loose cloud still has pairs in its list
    std::vector<std::vector<std::uint32_t>> expected(n);
    for (std::uint32_t q = 0; q < nl.pairs(); ++q) expected[nl.partner[q]].push_back(q);
    for (std::size_t j = 0; j < n; ++j) {
      const std::vector<std::uint32_t> got(nl.rev_pair.begin() + nl.rev_offset[j],
                                           nl.rev_pair.begin() + nl.rev_offset[j + 1]);
      ASSERT_EQ(got, expected[j]) << "particle " << j << " on " << k << " threads";
    }
  }
  omp_set_num_threads(omp_get_num_procs());
}

// Rebuilding the list every step (vanishing skin) must not change a frictional, spinning
// collision at all: the tangential and rolling history are carried over.
TEST(Engine, ContactHistorySurvivesRebuilds) {
  Vec3 v[2], w[2];
  std::int64_t builds[2];
  for (int k = 0; k < 2; ++k) {
    const Material m = material(1e7, 0.3, 2650, 0.7, 0.3, 0.05);
    Settings st = settings(model("hertz", "hertz_mindlin", "mindlin", "epsd"), 1e-6);
    st.skin = k == 0 ? 2e-3 : 1e-9;
    Simulation s(table(m), st);
    s.particles().add({-0.0026, 0, 0}, 0.0025, 2650, 0, {0.3, 0.2, 0}, {0, 0, 40});
    s.particles().add({0.0026, 0.001, 0}, 0.0025, 2650, 0, {-0.3, 0, 0}, {10, 0, 0});
    s.setup();
    s.run(3000);
    v[k] = s.particles().v[0];
    w[k] = s.particles().w[0];
    builds[k] = s.neighbour_builds();
  }
  EXPECT_GT(builds[1], 1000);
  EXPECT_LT(builds[0], 10);
  EXPECT_EQ(v[0].x, v[1].x);
  EXPECT_EQ(v[0].y, v[1].y);
  EXPECT_EQ(w[0].z, w[1].z);
}

// Two spheres moving apart towards the periodic faces meet across them; elastic and frictionless,
// they swap momenta (equal masses), i.e. each reverses.
TEST(Engine, PeriodicBoundary) {
  const Material m = material(1e7, 0.3, 2650, 1.0);
  Settings st = settings(model(), 1e-6, {}, 0.02);
  st.domain.periodic = {true, false, false};
  Simulation s(table(m), st);
  const double r = 0.0025;
  s.particles().add({-0.02 + 1.2 * r, 0, 0}, r, 2650, 0, {-0.5, 0, 0});
  s.particles().add({0.02 - 1.2 * r, 0, 0}, r, 2650, 0, {0.5, 0, 0});
  s.setup();
  s.run(5000);
  EXPECT_NEAR(s.particles().v[0].x, 0.5, 1e-6);
  EXPECT_NEAR(s.particles().v[1].x, -0.5, 1e-6);
  EXPECT_EQ(s.removed_particles(), 0u);
}

// Elastic normal impacts on curved walls reverse the radial velocity.
TEST(Engine, CylinderWallsInsideAndOutside) {
  const Material m = material(1e7, 0.3, 2650, 1.0);
  for (bool inside : {true, false}) {
    Simulation s(table(m), settings(model(), 1e-6));
    const double R = 0.05, r = 0.0025;
    const double x0 = inside ? R - 1.5 * r : R + 1.5 * r;
    const double v0 = inside ? 0.4 : -0.4;
    s.particles().add({x0, 0, 0.01}, r, 2650, 0, {v0, 0, 0});
    s.walls().push_back(Wall::cylinder({0, 0, 0}, {0, 0, 1}, R, 0, 0.1, inside));
    s.setup();
    s.run(8000);
    EXPECT_NEAR(s.particles().v[0].x / -v0, 1.0, 1e-6) << inside;
  }
}

// A piston (rigid wall of infinite mass) moving at V hits a sphere at rest: elastic, the sphere
// leaves at 2 V.
TEST(Engine, MovingWallPiston) {
  const Material m = material(1e7, 0.3, 2650, 1.0);
  Simulation s(table_with_rigid_wall(m), settings(model(), 1e-6));
  const double r = 0.0025, V = 0.2;
  s.particles().add({0, 0, r + 1e-4}, r, 2650, 0);
  Wall w = Wall::plane({0, 0, 0}, {0, 0, 1}, 1);
  w.velocity = {0, 0, V};
  s.walls().push_back(w);
  s.setup();
  s.run(4000);
  EXPECT_NEAR(s.particles().v[0].z / (2 * V), 1.0, 1e-6);
}

TEST(Engine, TimeStepFromRayleighAndLimit) {
  // peer case numbers: R 2.5 mm, rho 2650, E 1e7, nu 0.3 -> T_R = 2.2275e-4 s (bench/peers/settle.in)
  const Material m = material(1e7, 0.3, 2650, 0.5);
  Settings st = settings(model(), 0);
  st.allow_large_time_step = false;
  Simulation s(table(m), st);
  s.particles().add({0, 0, 0}, 0.0025, 2650, 0);
  s.setup();
  EXPECT_NEAR(s.rayleigh_time(), 2.2275e-4, 0.0005e-4);
  EXPECT_NEAR(s.time_step(), 0.2 * s.rayleigh_time(), 1e-15);
  Settings big = st;
  big.time_step = 1e-4;
  Simulation s2(table(m), big);
  s2.particles().add({0, 0, 0}, 0.0025, 2650, 0);
  EXPECT_THROW(s2.setup(), std::invalid_argument);
}

// Sampling by mass: a two-size mixture of equal masses gives number fractions ~ 1/d^3.
TEST(Packing, SamplingByMassFollowsTheCurve) {
  auto inv = [](double u) { return u < 0.5 ? 0.001 : 0.002; };
  const auto d = sample_diameters_by_mass(inv, 9000, 3);
  double m_small = 0, m_large = 0;
  for (double x : d) (x < 0.0015 ? m_small : m_large) += x * x * x;
  // one grain per slice of rounding: 200 slices among 9000 grains
  EXPECT_NEAR(m_small / (m_small + m_large), 0.5, 0.01);
}

TEST(Packing, PorosityOfKnownArrangement) {
  // simple cubic lattice of touching spheres: porosity 1 - pi/6 (exact), in a box of whole cells
  Particles p;
  const double r = 0.5;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) p.add({i + 0.5, j + 0.5, k + 0.5}, r, 1.0, 0);
  EXPECT_NEAR(porosity_in_box(p, {1, 1, 1}, {5, 5, 5}), 1 - std::numbers::pi / 6, 2e-4);
  // cut through sphere centres: same by symmetry; here every sphere is cut, the worst case of the
  // midpoint quadrature (~1e-3 of the solid volume)
  EXPECT_NEAR(porosity_in_box(p, {1.5, 1.5, 1.5}, {4.5, 4.5, 4.5}), 1 - std::numbers::pi / 6, 6e-4);
}

}  // namespace
}  // namespace erosim::dem::test
