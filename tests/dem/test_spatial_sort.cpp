// Spatial sorting of the particles (Settings::sort_interval): the reorder keeps ids and the contact
// history (with the sign change of the tangential spring when a pair changes owner), and runs stay
// bitwise independent of the thread count and of a checkpoint/restart in between.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "dem_test_util.hpp"
#include "erosim/dem/packing.hpp"

namespace erosim::dem::test {
namespace {

Settings sorting_every_build(Settings s) {
  s.sort_interval = 1;
  s.sort_min_particles = 0;
  return s;
}

Simulation poured(int n) {
  const Material m = material(1e7, 0.3, 2650, 0.5, 0.5, 0.1);
  Settings st =
      sorting_every_build(settings(model("hertz", "hertz_mindlin", "mindlin", "epsd"), 0, {0, 0, -9.81}));
  st.time_step = 0;
  st.domain.lo = {0, 0, 0};
  st.domain.hi = {0.04, 0.04, 0.2};
  Simulation s(table(m), st);
  insert_without_overlap(s, Region::box({0, 0, 0}, {0.04, 0.04, 0.2}), std::vector<double>(n, 0.0025), 0, 2650,
                         11);
  s.walls().push_back(Wall::plane({0, 0, 0}, {0, 0, 1}));
  s.walls().push_back(Wall::plane({0, 0, 0}, {1, 0, 0}));
  s.walls().push_back(Wall::plane({0.04, 0, 0}, {-1, 0, 0}));
  s.walls().push_back(Wall::plane({0, 0, 0}, {0, 1, 0}));
  s.walls().push_back(Wall::plane({0, 0.04, 0}, {0, -1, 0}));
  return s;
}

// Sorting is deterministic (a stable counting sort by cell at fixed build counts), so a sorted run
// is still bitwise the same on 1 and 2 threads, ids included.
TEST(SpatialSort, ThreadCountIndependent) {
  std::vector<Vec3> x[2];
  std::vector<std::int64_t> id[2];
  std::int64_t sorts = 0;
  for (int k = 0; k < 2; ++k) {
    omp_set_num_threads(k + 1);
    Simulation s = poured(700);
    s.setup();
    s.run(300);
    x[k] = s.particles().x;
    id[k] = s.particles().id;
    sorts = s.particle_sorts();
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_GT(sorts, 1);
  ASSERT_EQ(id[0], id[1]);
  std::vector<char> seen(700, 0);  // ids are a permutation of the inserted ones
  for (std::int64_t i : id[0]) {
    ASSERT_TRUE(i >= 0 && i < 700);
    seen[static_cast<std::size_t>(i)] = 1;
  }
  for (char c : seen) EXPECT_EQ(c, 1);
  for (std::size_t i = 0; i < x[0].size(); ++i) ASSERT_EQ(std::memcmp(&x[0][i], &x[1][i], sizeof(Vec3)), 0) << i;
}

// The sort is part of the state a checkpoint carries (the arrays are stored in sorted order and the
// sort happens at fixed build counts): a restart continues bitwise.
TEST(SpatialSort, RestartContinuesBitwise) {
  Simulation whole = poured(400);
  whole.setup();
  whole.run(800);
  Simulation first = poured(400);
  first.setup();
  first.run(400);
  ASSERT_GT(first.particle_sorts(), 0);
  Simulation resumed = poured(400);
  resumed.restore(first.checkpoint());
  resumed.run(400);
  EXPECT_GT(resumed.particle_sorts(), 0);  // sorted again after the restart
  EXPECT_EQ(whole.checkpoint(), resumed.checkpoint());
}

// Two touching spheres side by side in x slide past each other in y with spin; sphere 0 crosses
// a cell boundary in y, so the sort (every build, and a build every step with a vanishing skin)
// swaps their order in mid-contact and the pair changes owner: the tangential spring and the EPSD
// torque must change sign with it. The run must agree with an unsorted one to rounding (the
// summation order differs; a lost or wrongly signed spring changes the result in the first digit).
TEST(SpatialSort, HistorySurvivesAChangeOfOwner) {
  Vec3 v[2][2], w[2][2];
  std::int64_t sorts[2];
  for (int k = 0; k < 2; ++k) {
    const Material m = material(1e7, 0.3, 2650, 0.7, 0.3, 0.05);
    Settings st = settings(model("hertz", "hertz_mindlin", "mindlin", "epsd"), 1e-6, {}, 0.0201);
    st.skin = 1e-9;
    if (k == 1) st = sorting_every_build(st);
    Simulation s(table(m), st);
    // 8 cells of 5.025 mm from -0.0201 m: sphere 0 starts just below the boundary at y = 0, in x
    // cell 3, sphere 1 in x cell 4; once sphere 0 is in y cell 4 (about step 110, in contact) it
    // sorts after sphere 1
    s.particles().add({-0.00249, -2e-5, 0.001}, 0.0025, 2650, 0, {0.01, 0.2, 0}, {0, 0, 30});
    s.particles().add({0.00249, -2e-5, 0.001}, 0.0025, 2650, 0, {-0.01, -0.05, 0}, {5, 0, 0});
    s.setup();
    s.run(500);
    EXPECT_EQ(s.contact_statistics().contacts, 1u);  // still touching: the spring matters
    const Particles& p = s.particles();
    for (std::size_t i = 0; i < 2; ++i) {
      v[k][p.id[i]] = p.v[i];
      w[k][p.id[i]] = p.w[i];
    }
    sorts[k] = s.particle_sorts();
  }
  EXPECT_EQ(sorts[0], 0);
  EXPECT_GT(sorts[1], 0);
  for (int i = 0; i < 2; ++i)
    for (int c = 0; c < 3; ++c) {
      // rounding differences only: relative 1e-9 of the velocity scale (0.2 m/s, 30 rad/s)
      EXPECT_NEAR(v[0][i][c], v[1][i][c], 2e-10) << "particle " << i << " v" << c;
      EXPECT_NEAR(w[0][i][c], w[1][i][c], 3e-8) << "particle " << i << " w" << c;
    }
}

}  // namespace
}  // namespace erosim::dem::test
