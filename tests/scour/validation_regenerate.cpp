// Regeneration of the block mesh on the JET's default wall-resolved mesh (issue 4): first cell for
// y+ = 1 (as make_geometry_mesh sizes it for the SPEC JET), `inverse_distance` motion, 10 minutes of
// a prescribed wall-jet stress, so only the moving-boundary machinery is tested (seconds to a
// minute; label validation). Without regeneration the thin prism cells at the axis fold after a few
// millimetres of crater (docs/validation.md §8); with it the run goes through.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "erosim/core/error.hpp"
#include "erosim/geotech/erosion_function.hpp"
#include "erosim/mesh/motion.hpp"
#include "erosim/mesh/quality.hpp"
#include "erosim/scour/scour_loop.hpp"

using namespace erosim;

namespace {
// A wall-jet stress: zero at the stagnation point, peak tau_p at r_p, decaying outwards
// (the shape of the first CFD solve of cases/scour/jet.toml: ~69 Pa at r ~ 5.7 mm on this mesh).
double wall_jet(const mesh::Vec3& x) {
  const double tau_p = 69.0, r_p = 0.0057;
  const double s = std::hypot(x.y, x.z) / r_p;
  return tau_p * s * std::exp(1 - s);
}

struct Outcome {
  double depth = 0, balance = 0;
  int regenerations = 0, remeshes = 0;
  long steps = 0;
  std::string error;
};

// Runs the loop to `end` and collects the outcome; a NumericalError (the run stopped) is recorded.
Outcome run_to(scour::PrescribedShearSource& src, const geotech::ErosionFunction& ef,
               const scour::ScourSettings& s, double end) {
  scour::ScourLoop loop(src, ef, s);
  loop.start();
  Outcome r;
  try {
    while (loop.time() < end) loop.step(end);
  } catch (const core::NumericalError& e) {
    r.error = e.what();
  }
  EXPECT_TRUE(mesh::check_mesh(src.mesh()).ok());
  r.depth = loop.max_scour();
  r.balance = loop.eroded_volume() / loop.rate_area_integral();
  r.regenerations = loop.regenerations();
  r.remeshes = loop.remeshes();
  r.steps = loop.steps();
  return r;
}

// Records a run's outcome as test properties and prints it.
void record(const char* label, const Outcome& r) {
  ::testing::Test::RecordProperty("depth_mm", std::to_string(r.depth * 1e3));
  ::testing::Test::RecordProperty("steps", std::to_string(r.steps));
  ::testing::Test::RecordProperty("regenerations", std::to_string(r.regenerations));
  ::testing::Test::RecordProperty("remeshes", std::to_string(r.remeshes));
  ::testing::Test::RecordProperty("mass_balance", std::to_string(r.balance));
  std::printf("%s: depth %.4f mm, %ld steps, %d regenerations, %d remeshes, balance %.5f\n", label,
              r.depth * 1e3, r.steps, r.regenerations, r.remeshes, r.balance);
}

Outcome run(bool regenerate, double end) {
  const mesh::JetGeometry g;
  mesh::MeshControls c;  // defaults: target y+ = 1, growth 1.15, refinement 1
  const double first = mesh::first_cell_height(c, 3.2, g.nozzle_diameter, 1e-6);
  scour::PrescribedShearSource src(mesh::make_jet_mesh(g, c, first), {"soil"}, wall_jet);
  const geotech::LinearErosionFunction ef(1.0, 5.0);
  scour::ScourSettings s;  // the case's defaults: fraction 0.2, inverse_distance, smoothing 3 passes
  s.smoothing_passes = 3;
  if (regenerate) s.regenerate = scour::jet_regenerator(g, src.mesh());
  return run_to(src, ef, s, end);
}
}  // namespace

TEST(ScourRegenerateValidation, JetDefaultMeshTenMinutes) {
  omp_set_num_threads(1);
  const double end = 600;
  const Outcome r = run(true, end);
  EXPECT_EQ(r.error, "");
  // The trench bottom is where the stress peaks and the surface is level: it sinks at the peak
  // rate (69 - 5) mm/hr, 10.67 mm in 10 minutes; 2 %: vertex averaging of the face rates over the
  // peak and the explicit step.
  const double expected = (69.0 - 5.0) / 3.6e6 * end;
  EXPECT_NEAR(r.depth, expected, 0.02 * expected);
  EXPECT_GE(r.regenerations, 1);
  EXPECT_NEAR(r.balance, 1.0, 0.01);  // issue 4: 1 %
  record("with regeneration", r);
  // the same without regeneration (redistribution only): record where it stops
  const Outcome n = run(false, end);
  std::printf("without: depth %.4f mm, %ld steps, %d remeshes, stopped: %s\n", n.depth * 1e3, n.steps,
              n.remeshes, n.error.c_str());
  RecordProperty("without_regeneration", n.error.empty() ? "ran through" : n.error);
}

// ---- the BET (scour::bet_regenerator) ----
namespace {
// A BET-like stress with the corner's recirculation: on the bottom 65 exp(-((r - 31 mm)/12 mm)^2)
// Pa (the peak under the annulus's inner half, as the first CFD solve of cases/scour/bet.toml has
// it), on the side 60 (h/13 mm) exp(1 - h/13 mm) Pa (peak 13 mm above the bottom), both low at the
// corner (8 Pa and 0). (This stress alone does not fold the y+ ~ 1 mesh's corner cells - the CFD
// run's corner does, docs/validation.md §8 - so the test regenerates by boundary motion.)
double bet_corner_stress(const mesh::Vec3& x) {
  const double r = std::hypot(x.y, x.z);
  if (x.x <= 0 && r <= 0.05) return 65.0 * std::exp(-std::pow((r - 0.031) / 0.012, 2));
  const double h = std::max(0.0, x.x) / 0.013;
  return 60.0 * h * std::exp(1 - h);
}

Outcome run_bet(bool regenerate, double end) {
  const mesh::BetGeometry g;
  mesh::MeshControls c;  // defaults: target y+ = 1, growth 1.15, refinement 1
  // the rod bore's velocity 5.68e-3 m^3/s / (pi ri^2) = 4.52 m/s over its diameter 40 mm, as the
  // CFD set-up sizes the BET mesh (cfd::make_geometry_mesh)
  const double ub = 5.68e-3 / (std::numbers::pi * 0.02 * 0.02);
  const double first = mesh::first_cell_height(c, ub, 0.04, 1e-6);
  scour::PrescribedShearSource src(mesh::make_bet_mesh(g, c, first), {"soil"}, bet_corner_stress);
  const geotech::LinearErosionFunction ef(1.0, 5.0);
  scour::ScourSettings s;  // the `laplacian` motion of cases/scour/bet.toml
  s.motion_model = "laplacian";
  s.smoothing_passes = 3;  // (10 passes, as the case has, flatten the stress peak's crater by 3 %)
  if (regenerate) {
    s.regenerate = scour::bet_regenerator(g, src.mesh());
    s.regenerate_move = 1e-3;  // a regeneration after every 1 mm of boundary motion
  }
  return run_to(src, ef, s, end);
}
}  // namespace

TEST(ScourRegenerateValidation, BetDefaultMeshTenMinutes) {
  omp_set_num_threads(1);
  const double end = 600;
  const Outcome r = run_bet(true, end);
  EXPECT_EQ(r.error, "");
  // The bottom under the stress peak (r = 31 mm) is level and sinks at (65 - 5) mm/hr: 10 mm in
  // 10 minutes; 2 %: vertex averaging over the peak and the explicit step.
  const double expected = (65.0 - 5.0) / 3.6e6 * end;
  EXPECT_NEAR(r.depth, expected, 0.02 * expected);
  EXPECT_GE(r.regenerations, 8);      // 10 mm / 1 mm, less the steps that pass 1 mm in one go
  EXPECT_NEAR(r.balance, 1.0, 0.01);  // issue 4: 1 %
  record("BET with regeneration", r);
  const Outcome off = run_bet(false, end);
  std::printf("BET without regeneration: depth %.4f mm, %ld steps, %d remeshes%s%s\n", off.depth * 1e3,
              off.steps, off.remeshes, off.error.empty() ? "" : ", stopped: ", off.error.c_str());
}
