// Convergence of the moving boundary in the morphological step and the mesh (issue 4: halving both
// changes the final scour by < 3 %), on the JET crater of test_scour_motion.cpp with the prescribed
// stress tau(r) = 5 + 95 exp(-(r/10 mm)^2) Pa: the crater volume and depth from the coarse mesh and
// step against the mesh refined twice and the step halved. Long (validation label).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "erosim/geotech/erosion_function.hpp"
#include "erosim/scour/scour_loop.hpp"

using namespace erosim;

namespace {
struct Crater {
  double depth, volume;
  long steps;
};

Crater run(double refinement, double fraction) {
  mesh::JetGeometry g;
  mesh::MeshControls c;
  c.refinement = refinement;
  c.growth = 1.25;
  const geotech::LinearErosionFunction ef(1.0, 5.0);
  scour::PrescribedShearSource src(mesh::make_jet_mesh(g, c, 0.2e-3), {"soil"}, [](const mesh::Vec3& x) {
    const double r = std::hypot(x.y, x.z) / 0.010;
    return 5.0 + 95.0 * std::exp(-r * r);
  });
  scour::ScourSettings s;
  s.max_move_fraction = fraction;
  scour::ScourLoop loop(src, ef, s);
  loop.start();
  const double end = 750;
  while (loop.time() < end) loop.step(end);
  return {loop.max_scour(), loop.eroded_volume(), loop.steps()};
}
}  // namespace

TEST(ScourValidation, JetCraterConvergesInStepAndMesh) {
  omp_set_num_threads(2);
  const Crater a = run(0.5, 0.5), b = run(1.0, 0.25);
  RecordProperty("coarse", std::to_string(a.depth * 1e3) + " mm, " + std::to_string(a.volume * 1e6) +
                               " cm3, " + std::to_string(a.steps) + " steps");
  RecordProperty("fine", std::to_string(b.depth * 1e3) + " mm, " + std::to_string(b.volume * 1e6) + " cm3, " +
                             std::to_string(b.steps) + " steps");
  EXPECT_NEAR(a.depth / b.depth, 1.0, 0.03);
  EXPECT_NEAR(a.volume / b.volume, 1.0, 0.03);
}
