// The moving boundary with prescribed shear stress (no flow): a JET crater several nozzle diameters
// deep (large deformation, issue 4), the mass balance on a non-uniform front, the stop with step and
// time when the mesh cannot be kept valid, and the erosion-function check.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "erosim/core/error.hpp"
#include "erosim/geotech/erosion_function.hpp"
#include "erosim/mesh/quality.hpp"
#include "erosim/scour/scour_loop.hpp"

using namespace erosim;

namespace {

mesh::Mesh coarse_jet_mesh() {
  mesh::JetGeometry g;  // SPEC §5.3 laboratory JET: nozzle 6.4 mm, specimen 101.6 mm
  mesh::MeshControls c;
  c.refinement = 0.5;
  c.growth = 1.25;
  return mesh::make_jet_mesh(g, c, 0.2e-3);
}

}  // namespace

TEST(ScourMotion, JetCraterThreeNozzleDiametersDeep) {
  omp_set_num_threads(1);
  // tau(r) = 5 Pa + 95 Pa exp(-(r / 10 mm)^2) on the face centre's radius: with zdot = 1 mm/hr/Pa
  // (tau - 5 Pa) the axis erodes at 95 mm/hr, the edge (r = 50.8 mm) not at all. 12.5 minutes
  // -> about 19.8 mm on the axis if the boundary moved straight down, i.e. 3 nozzle diameters.
  const geotech::LinearErosionFunction ef(1.0, 5.0);
  scour::PrescribedShearSource src(coarse_jet_mesh(), {"soil"}, [](const mesh::Vec3& x) {
    const double r = std::hypot(x.y, x.z) / 0.010;
    return 5.0 + 95.0 * std::exp(-r * r);
  });
  scour::ScourSettings s;
  s.max_move_fraction = 0.5;
  scour::ScourLoop loop(src, ef, s);
  loop.start();
  const double end = 750;
  while (loop.time() < end) loop.step(end);
  // The axis point moves along -x at the axis rate (its normal stays axial by symmetry).
  const double depth = loop.max_scour();
  EXPECT_GT(depth, 3 * 6.4e-3);
  EXPECT_NEAR(depth, 95.0 / 3.6e6 * end, 0.02 * 95.0 / 3.6e6 * end);  // 2 %: explicit steps, vertex averaging
  EXPECT_TRUE(mesh::check_mesh(src.mesh()).ok());
  // mass balance within 1 % (issue 4) on a strongly non-uniform, tilting front
  EXPECT_NEAR(loop.eroded_volume() / loop.rate_area_integral(), 1.0, 0.01);
  RecordProperty("depth_mm", std::to_string(depth * 1e3));
  RecordProperty("steps", std::to_string(loop.steps()));
  RecordProperty("remeshes", std::to_string(loop.remeshes()));
}

TEST(ScourMotion, InvalidMeshStopsWithStepAndTime) {
  omp_set_num_threads(1);
  // A narrow spike of erosion (one band of faces eroding 1000 x faster) with no remeshing and a
  // strict quality limit: the run stops with a NumericalError naming the step and the time.
  const geotech::LinearErosionFunction ef(1.0, 5.0);
  scour::PrescribedShearSource src(coarse_jet_mesh(), {"soil"}, [](const mesh::Vec3& x) {
    const double r = std::hypot(x.y, x.z);
    return r > 0.02 && r < 0.021 ? 5000.0 : 0.0;
  });
  scour::ScourSettings s;
  s.max_move_fraction = 1.0;
  s.smoothing_passes = 0;
  s.remesh = false;
  s.remesh_non_orthogonality_deg = 45;
  scour::ScourLoop loop(src, ef, s);
  loop.start();
  try {
    for (int i = 0; i < 200; ++i) loop.step(1e6);
    FAIL() << "the mesh stayed valid";
  } catch (const core::NumericalError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("scour step"), std::string::npos) << w;
    EXPECT_NE(w.find("t = "), std::string::npos) << w;
  }
}

namespace {
/// A form that no registered model is (they clamp at 0): negative below 10 Pa.
class NegativeBelow10 final : public geotech::ErosionFunction {
 public:
  std::string name() const override { return "test"; }
  std::string describe() const override { return "tau - 10"; }
  double rate_m_per_s(double tau) const override { return geotech::mm_per_hr_to_m_per_s(tau - 10); }
  double critical_value() const override { return 10; }
};
class Decreasing final : public geotech::ErosionFunction {
 public:
  std::string name() const override { return "test"; }
  std::string describe() const override { return "100 / (1 + tau)"; }
  double rate_m_per_s(double tau) const override { return geotech::mm_per_hr_to_m_per_s(100 / (1 + tau)); }
  double critical_value() const override { return 0; }
};
}  // namespace

TEST(ScourMotion, ErosionFunctionCheck) {
  EXPECT_NE(scour::check_erosion_function(NegativeBelow10()).find("negative"), std::string::npos);
  EXPECT_NE(scour::check_erosion_function(Decreasing()).find("decreases"), std::string::npos);
  EXPECT_EQ(scour::check_erosion_function(geotech::LinearErosionFunction(1.0, 5.0)), "");
}
