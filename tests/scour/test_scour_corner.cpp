// Volume conservation at a corner where an eroding face meets a fixed wall at a shallow angle
// (issue 4: the HET entry funnel meets the fixed specimen face at a few tens of degrees). The
// section is a kinked channel: a fixed wall along y = H for 0 <= x <= a, then the erodible face
// rising at theta to it up to x = L, closed by fixed walls. With a uniform rate every point of the
// straight erodible face recedes by the same normal distance d, so the face stays straight and the
// region it sweeps is a trapezoid (planar) or a conical frustum (wedge) whose ends lie on the fixed
// walls: the mesh's volume change equals rate x (mean face area over the step) x dt, exactly in the
// plane (a trapezoid); in the wedge the flat faces and cells stand for the revolved surface through
// the loop's volume and area factors, which agree to O(d / R) per step (1.4e-4 seen here), so 1e-3
// (the brief's bound, 10 x under the 1 %) holds for both.
// The corner rule that only projected the corner's normal onto the wall moved the rim end by
// d sin^2(theta) along the face normal and lost cos^2(theta) of half a boundary face's erosion at
// this corner and sin^2(theta) at the far one (90 degrees - theta): 1/16 with 8 faces (-6.2 %
// measured with that rule, 2026-12-15): the failure this test guards against.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <string>

#include "erosim/geotech/erosion_function.hpp"
#include "erosim/mesh/block_mesh.hpp"
#include "erosim/mesh/quality.hpp"
#include "erosim/scour/scour_loop.hpp"

using namespace erosim;

namespace {

constexpr double L = 0.02, a = 0.008, H = 0.004, y0 = 0.002;  // m

/// The kinked section: block A under the fixed wall, block B under the erodible face rising at
/// `theta` from the wall's line; y from y0 (a fixed bottom, off the axis for the wedge).
mesh::BlockMesh2D kinked_section(double theta) {
  mesh::BlockMesh2D b;
  b.add_patch("soil", mesh::PatchType::wall);
  b.add_patch("fixed", mesh::PatchType::wall);
  const double top = H + (L - a) * std::tan(theta);
  mesh::Block2D A;
  A.corners = {{{0, y0}, {a, y0}, {a, H}, {0, H}}};
  A.nx = 6;
  A.ny = 6;
  A.sides = {"fixed", "", "fixed", "fixed"};
  mesh::Block2D B;
  B.corners = {{{a, y0}, {L, y0}, {L, top}, {a, H}}};
  B.nx = 8;
  B.ny = 6;
  B.sides = {"fixed", "fixed", "soil", ""};
  b.add_block(A);
  b.add_block(B);
  return b;
}

/// Runs the loop at a uniform 1000 mm/hr in 20 steps (the face recedes 0.1 mm) and returns the
/// eroded volume over the integral of rate x area.
double volume_ratio(mesh::Mesh m) {
  omp_set_num_threads(1);
  const geotech::LinearErosionFunction ef(1.0, 5.0);  // zdot = 1 mm/hr/Pa (tau - 5 Pa)
  scour::PrescribedShearSource src(std::move(m), {"soil"}, [](const mesh::Vec3&) { return 1005.0; });
  scour::ScourSettings s;
  s.max_move_fraction = 0.1;
  s.max_step_s = 0.018;  // 20 steps over the 0.36 s
  scour::ScourLoop loop(src, ef, s);
  loop.start();
  const double zdot = 1000.0 / 3.6e6;         // m/s
  const double end = 0.05 * (H - y0) / zdot;  // the face recedes by 5 % of the channel
  while (loop.time() < end) loop.step(end);
  EXPECT_TRUE(mesh::check_mesh(src.mesh()).ok());
  EXPECT_GT(loop.steps(), 5);  // several adaptive steps, the stretched corner move included
  // every point of the face (the corners too, measured along the initial normal) recedes zdot t;
  // 1e-4: the wedge's section mapping of the normals (3e-5 seen), exact in the plane
  EXPECT_NEAR(loop.max_scour(), zdot * end, 1e-4 * zdot * end);
  ::testing::Test::RecordProperty("steps", std::to_string(loop.steps()));
  return loop.eroded_volume() / loop.rate_area_integral();
}

}  // namespace

TEST(ScourCorner, ShallowCornerConservesVolumePlanar) {
  for (double deg : {20.0, 35.0}) {
    const double ratio = volume_ratio(kinked_section(deg * std::numbers::pi / 180).planar(1e-3));
    // the trapezoid is exact in the plane: what is left is round-off
    EXPECT_NEAR(ratio, 1.0, 1e-3) << "theta = " << deg << " degrees";
  }
}

TEST(ScourCorner, ShallowCornerConservesVolumeWedge) {
  // The same section revolved about the x axis (y is the radius): the corners are rings.
  const double ratio =
      volume_ratio(kinked_section(20 * std::numbers::pi / 180).wedge(5 * std::numbers::pi / 180));
  EXPECT_NEAR(ratio, 1.0, 1e-3);
}
