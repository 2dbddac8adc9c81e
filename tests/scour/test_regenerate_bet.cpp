// Regeneration of the BET block mesh during a scour run (issue 4, scour::bet_regenerator): a
// prescribed stress that erodes the bottom and the side so the corner rounds, run through
// several regenerations, with the depth and the mass balance checked.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "erosim/geotech/erosion_function.hpp"
#include "erosim/mesh/quality.hpp"
#include "erosim/scour/scour_loop.hpp"

using namespace erosim;

namespace {
// tau = 5 + 60 (1 - 0.3 (r/Rb)^2) Pa on the bottom (x <= 0) and 5 + 42 exp(-x / 50 mm) Pa up the
// side: with zdot = 1 mm/hr/Pa (tau - 5 Pa) the axis sinks at 60 mm/hr, the corner erodes at
// 42 mm/hr on both sides, the side less and less far up.
double bet_stress(const mesh::Vec3& p) {
  const double r = std::hypot(p.y, p.z) / 0.05;
  return p.x <= 0 ? 5.0 + 60.0 * (1 - 0.3 * r * r) : 5.0 + 42.0 * std::exp(-p.x / 0.05);
}
}  // namespace

TEST(ScourRegenerateBet, CornerRoundsThroughRegenerations) {
  omp_set_num_threads(1);
  const mesh::BetGeometry g;
  mesh::MeshControls c;
  c.refinement = 0.5;
  // 0.1 mm wall cells, graded to the bottom and the side, keep the run to some 60 steps (the step
  // is limited by the wall cells); with 0.05 and 0.01 mm it runs the same way (120 and 567 steps)
  scour::PrescribedShearSource src(mesh::make_bet_mesh(g, c, 0.1e-3), {"soil"}, bet_stress);
  const geotech::LinearErosionFunction ef(1.0, 5.0);
  scour::ScourSettings s;
  s.max_move_fraction = 0.5;
  s.regenerate = scour::bet_regenerator(g, src.mesh());
  s.regenerate_move = 1e-3;
  scour::ScourLoop loop(src, ef, s);
  loop.start();
  const double end = 360;  // 6 mm at the axis
  double last = 0;
  while (loop.time() < end) {
    loop.step(end);
    ASSERT_TRUE(mesh::check_mesh(src.mesh()).ok()) << "t = " << loop.time();
    EXPECT_GE(loop.eroded_volume(), last - 1e-15);  // continuous across regenerations
    last = loop.eroded_volume();
  }
  EXPECT_GE(loop.regenerations(), 4);  // 6 mm / 1 mm, less what the corner's slower rate takes
  // the axis point sinks at the rate there (a level bottom: no normal averaging to lose); 2 %: the
  // explicit steps and the vertex averaging, as for the JET crater
  double axis_depth = 0;
  for (const auto& p : src.mesh().points())
    if (std::hypot(p.y, p.z) < 1e-12) axis_depth = std::max(axis_depth, -p.x);
  const double expected = 60.0 / 3.6e6 * end;
  EXPECT_NEAR(axis_depth, expected, 0.02 * expected);
  // mass balance within 1 % (issue 4); the volume correction keeps every regeneration exact
  EXPECT_NEAR(loop.eroded_volume() / loop.rate_area_integral(), 1.0, 0.01);
  EXPECT_LT(loop.regeneration_volume_change(), 0.01 * loop.eroded_volume());
  RecordProperty("regenerations", std::to_string(loop.regenerations()));
  RecordProperty("steps", std::to_string(loop.steps()));
  RecordProperty("axis_depth_mm", std::to_string(axis_depth * 1e3));
  RecordProperty("mass_balance", std::to_string(loop.eroded_volume() / loop.rate_area_integral()));
}
