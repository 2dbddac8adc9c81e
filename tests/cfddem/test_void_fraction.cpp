// Void fraction on hex meshes: point location, exact conservation of the solid volume (all models,
// grains across cell faces, touching walls, outside the mesh), relaxation (eq. 2-39), limits and
// the resolution check.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cfddem_test_util.hpp"
#include "erosim/cfddem/void_fraction.hpp"
#include "erosim/core/error.hpp"
#include "erosim/mesh/generators.hpp"

using namespace erosim;
using namespace erosim::cfddem;
using erosim::cfddem::test::box_mesh;
using erosim::cfddem::test::sheared_box_mesh;

namespace {
constexpr double kPi = 3.14159265358979323846;
double vol(double r) {
  return 4.0 / 3.0 * kPi * r * r * r;
}

// Grains of radius 2 mm in a 4 x 3 x 5 cm box of 1 cm cells: random, on cell faces, edges and
// corners, touching the walls, and outside.
struct Cloud {
  std::vector<Vec3> x;
  std::vector<double> r;
  std::size_t outside = 0;
};
Cloud make_cloud() {
  Cloud c;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> ux(0.002, 0.038), uy(0.002, 0.028), uz(0.002, 0.048);
  for (int i = 0; i < 200; ++i) {
    c.x.push_back({ux(gen), uy(gen), uz(gen)});
    c.r.push_back(0.002);
  }
  // On a cell face, an edge, a corner of 8 cells, touching and crossing the walls.
  for (const Vec3& p :
       {Vec3{0.02, 0.015, 0.025}, Vec3{0.02, 0.01, 0.025}, Vec3{0.01, 0.01, 0.01}, Vec3{0.002, 0.015, 0.025},
        Vec3{0.001, 0.001, 0.001}, Vec3{0.039, 0.029, 0.0495}, Vec3{0.0, 0.015, 0.025}}) {
    c.x.push_back(p);
    c.r.push_back(0.002);
  }
  // Outside the mesh (centre beyond the walls).
  for (const Vec3& p : {Vec3{-0.001, 0.015, 0.025}, Vec3{0.02, 0.0305, 0.025}, Vec3{0.02, 0.015, 0.06}}) {
    c.x.push_back(p);
    c.r.push_back(0.002);
    ++c.outside;
  }
  return c;
}

void expect_conservative(const mesh::Mesh& m, const CellLocator& loc, const Cloud& c,
                         VoidFractionOptions opt) {
  const CouplingWeights w = coupling_weights(loc, c.x, c.r, opt);
  EXPECT_EQ(w.outside.size(), c.outside) << to_string(opt.model);
  double expected = 0;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    if (w.home[i] >= 0) expected += vol(c.r[i]);
  double outside_volume = 0;
  for (std::size_t i : w.outside) outside_volume += vol(c.r[i]);
  EXPECT_NEAR(w.outside_volume, outside_volume, 1e-20);
  const auto eps = void_fraction(m, solid_volume(m, w, c.r));
  double solid = 0;
  for (mesh::label k = 0; k < m.n_cells(); ++k) solid += (1 - eps[k]) * m.cell_volumes()[k];
  // Exact up to round-off: weights sum to 1 per particle by construction.
  EXPECT_NEAR(solid / expected, 1.0, 1e-12) << to_string(opt.model);
  for (std::size_t i = 0; i < w.particles(); ++i) {
    double s = 0;
    for (auto k = w.offset[i]; k < w.offset[i + 1]; ++k) {
      EXPECT_GT(w.weight[k], 0.0);
      s += w.weight[k];
    }
    if (w.home[i] >= 0) {
      EXPECT_NEAR(s, 1.0, 1e-14);
    }
  }
}
}  // namespace

TEST(CellLocator, StructuredBoxAndGeneralPathAgreeWithBruteForce) {
  const mesh::Mesh box = box_mesh(0.04, 0.03, 0.05, 4, 3, 5, 3.0);  // graded in x: still a tensor grid
  const mesh::Mesh sheared = sheared_box_mesh(0.04, 0.03, 0.05, 4, 3, 5, 0.4);
  const CellLocator lb(box), ls(sheared);
  EXPECT_TRUE(lb.structured());
  EXPECT_FALSE(ls.structured());
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-0.01, 0.06);
  for (const auto* loc : {&lb, &ls}) {
    const mesh::Mesh& m = loc->mesh();
    for (int t = 0; t < 2000; ++t) {
      const Vec3 x{u(gen), u(gen), u(gen)};
      const label c = loc->locate(x);
      label brute = -1;
      for (label k = 0; k < m.n_cells() && brute < 0; ++k)
        if (loc->contains(k, x)) brute = k;
      if (brute < 0) {
        EXPECT_EQ(c, -1);
      } else {
        ASSERT_GE(c, 0);
        EXPECT_TRUE(loc->contains(c, x));
      }
    }
    // Every cell centre is found in its own cell.
    for (label k = 0; k < m.n_cells(); ++k) EXPECT_EQ(loc->locate(m.cell_centres()[k]), k);
  }
}

// The structured locator tests containment on the cell's box; it must be the face-plane test of the
// general path (outward face normals, the same tolerance), for points and for spheres.
TEST(CellLocator, BoxTestsOfAStructuredMeshAreTheFacePlaneTests) {
  const mesh::Mesh m = box_mesh(0.04, 0.03, 0.05, 4, 3, 5, 3.0);
  const CellLocator loc(m);
  ASSERT_TRUE(loc.structured());
  const double tol = 1e-10 * std::cbrt(m.total_volume() / m.n_cells());
  // signed distance of x beyond face f of cell c (outward positive)
  const auto beyond = [&](label c, label f, const Vec3& x) {
    Vec3 a = m.face_areas()[f];
    if (m.owner()[f] != c) a = -a;
    return core::dot(x - m.face_centres()[f], a) / m.face_mag_areas()[f];
  };
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-0.005, 0.055), ur(0.0005, 0.006);
  int inside = 0, spheres_inside = 0;
  for (int t = 0; t < 3000; ++t) {
    const Vec3 x{u(gen), u(gen), u(gen)};
    const double r = ur(gen);
    const label home = loc.locate(x);
    for (label c : {label{0}, label{m.n_cells() / 2}, home}) {
      if (c < 0) continue;
      bool planes = true, sphere = true;
      for (label f : m.cell_faces(c)) {
        planes = planes && beyond(c, f, x) <= tol;
        sphere = sphere && beyond(c, f, x) <= -r;
      }
      EXPECT_EQ(loc.contains(c, x), planes) << "cell " << c << " x " << x.x << " " << x.y << " " << x.z;
      EXPECT_EQ(loc.sphere_inside(c, x, r), sphere) << "cell " << c << " r " << r;
      inside += planes;
      spheres_inside += sphere;
    }
  }
  EXPECT_GT(inside, 500);  // both answers were tested
  EXPECT_GT(spheres_inside, 50);
}

TEST(VoidFraction, ConservativeForEveryModel) {
  const mesh::Mesh m = box_mesh(0.04, 0.03, 0.05, 4, 3, 5);
  const CellLocator loc(m);
  const Cloud c = make_cloud();
  VoidFractionOptions opt;
  for (auto model : {VoidFractionModel::centre, VoidFractionModel::divided, VoidFractionModel::smoothed}) {
    opt.model = model;
    opt.bandwidth = 0.012;
    expect_conservative(m, loc, c, opt);
  }
  opt.model = VoidFractionModel::smoothed;
  opt.kernel = KernelShape::polynomial;
  expect_conservative(m, loc, c, opt);
  // The general locator path (sheared cells) as well.
  const mesh::Mesh s = sheared_box_mesh(0.04, 0.03, 0.05, 4, 3, 5, 0.0);
  std::vector<Vec3> p = s.points();
  for (auto& x : p) x.z += 0.1 * x.x;  // shear in z: not a box any more
  mesh::Mesh sh = s;
  sh.move_points(p);
  const CellLocator lsh(sh);
  EXPECT_FALSE(lsh.structured());
  Cloud cs = make_cloud();
  for (auto& x : cs.x) x.z += 0.1 * x.x;
  opt.model = VoidFractionModel::divided;
  expect_conservative(sh, lsh, cs, opt);
}

TEST(VoidFraction, SphereInsideOneCellAndSplitByAFace) {
  const mesh::Mesh m = box_mesh(0.02, 0.01, 0.02, 2, 1, 2);
  const CellLocator loc(m);
  VoidFractionOptions opt;  // divided
  const double r = 0.002;
  // Wholly inside a cell: eps = 1 - V_p / V_c exactly.
  auto w = coupling_weights(loc, {{0.005, 0.005, 0.005}}, {r}, opt);
  auto eps = void_fraction(m, solid_volume(m, w, {r}));
  const label c = loc.locate({0.005, 0.005, 0.005});
  EXPECT_NEAR(eps[c], 1 - vol(r) / 1e-6, 1e-15);
  // Centred on the z = 0.01 face: the sub-points are symmetric in z, half on each side.
  w = coupling_weights(loc, {{0.005, 0.005, 0.01}}, {r}, opt);
  ASSERT_EQ(w.offset[1] - w.offset[0], 2u);
  EXPECT_NEAR(w.weight[0], 0.5, 1e-15);
  EXPECT_NEAR(w.weight[1], 0.5, 1e-15);
}

TEST(VoidFraction, DividedSubPointsFillTheBall) {
  const auto p = divided_sub_points(4, 50);
  ASSERT_EQ(p.size(), 200u);
  Vec3 mean;
  double r2 = 0;
  for (const Vec3& q : p) {
    EXPECT_LE(core::norm(q), 1.0);
    mean += q / 200.0;
    r2 += core::norm2(q) / 200.0;
  }
  EXPECT_LT(core::norm(mean), 0.02);
  // Uniform ball: <|x|^2> = 3/5; the median-radius points of 4 equal-volume shells give 0.602.
  EXPECT_NEAR(r2, 0.6, 0.01);
}

TEST(VoidFraction, SmoothedKernelIsSymmetric) {
  const mesh::Mesh m = box_mesh(0.05, 0.05, 0.05, 5, 5, 5);
  const CellLocator loc(m);
  VoidFractionOptions opt;
  opt.model = VoidFractionModel::smoothed;
  opt.bandwidth = 0.0105;  // reaches the 6 face neighbours' centres only
  const auto w = coupling_weights(loc, {{0.025, 0.025, 0.025}}, {0.002}, opt);
  ASSERT_EQ(w.offset[1], 7u);
  double centre_w = 0, side = -1;
  for (std::uint32_t k = 0; k < 7; ++k) {
    if (core::norm(m.cell_centres()[w.cell[k]] - Vec3{0.025, 0.025, 0.025}) < 1e-9) {
      centre_w = w.weight[k];
    } else {
      if (side < 0) side = w.weight[k];
      EXPECT_NEAR(w.weight[k], side, 1e-15);
    }
  }
  // Gaussian sigma = h/3 at r = 0.01/0.0105 h: K = exp(-0.5 (3 x 0.952381)^2).
  const double k1 = std::exp(-0.5 * std::pow(3 * 0.01 / 0.0105, 2));
  EXPECT_NEAR(side / centre_w, k1, 1e-12);
}

TEST(VoidFraction, RelaxationIsEquation239) {
  std::vector<double> old{0.9, 0.5}, fresh{0.6, 0.7};
  relax_void_fraction(old, fresh, 0.3);
  // phi = 0.3 phi_new + 0.7 phi_old: 0.3*0.4 + 0.7*0.1 = 0.19; 0.3*0.3 + 0.7*0.5 = 0.44.
  EXPECT_NEAR(old[0], 0.81, 1e-15);
  EXPECT_NEAR(old[1], 0.56, 1e-15);
  EXPECT_THROW(relax_void_fraction(old, fresh, 0.0), std::invalid_argument);
}

TEST(VoidFraction, CapAndFloorWithTheCellsNamed) {
  const mesh::Mesh m = box_mesh(0.02, 0.01, 0.01, 2, 1, 1);
  std::vector<double> eps{0.3, 0.9};
  const auto rep = limit_void_fraction(m, eps, {0.2, 0.35});
  EXPECT_EQ(rep.capped, 1u);
  EXPECT_EQ(eps[0], 0.35);
  EXPECT_EQ(eps[1], 0.9);
  std::vector<double> bad{0.1, 0.9};
  try {
    limit_void_fraction(m, bad, {0.2, 0.35}, "t = 0.5 s");
    FAIL();
  } catch (const core::NumericalError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cell 0 at (0.005, 0.005, 0.005) m: eps = 0.1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("t = 0.5 s"), std::string::npos);
    EXPECT_EQ(msg.find("cell 1 "), std::string::npos);
  }
}

TEST(VoidFraction, CellsSmallerThanGrainsNeedTheKernel) {
  const mesh::Mesh m = box_mesh(0.01, 0.01, 0.01, 20, 20, 20);  // 0.5 mm cells
  VoidFractionOptions opt;
  try {
    check_resolution(m, 1e-3, opt, "void_fraction");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().key, "void_fraction.model");
    EXPECT_NE(e.found().find("ratio 0.5"), std::string::npos) << e.found();
    EXPECT_NE(e.hint().find("smoothed"), std::string::npos);
  }
  opt.model = VoidFractionModel::smoothed;
  opt.bandwidth = 3e-3;
  EXPECT_NO_THROW(check_resolution(m, 1e-3, opt, "void_fraction"));
  opt.bandwidth = 0.5e-3;
  EXPECT_THROW(check_resolution(m, 1e-3, opt, "void_fraction"), core::InputError);
  opt.model = VoidFractionModel::divided;
  EXPECT_NO_THROW(check_resolution(box_mesh(0.01, 0.01, 0.01, 5, 5, 5), 1e-3, opt, "void_fraction"));
}

TEST(VoidFraction, InterpolationUsesTheSameWeights) {
  const mesh::Mesh m = box_mesh(0.04, 0.03, 0.05, 4, 3, 5);
  const CellLocator loc(m);
  std::vector<Vec3> u(m.n_cells());
  for (label c = 0; c < m.n_cells(); ++c) u[c] = Vec3{1, 2, 3} * static_cast<double>(c);
  VoidFractionOptions opt;
  const std::vector<Vec3> x{{0.005, 0.005, 0.005}, {0.02, 0.015, 0.025}, {-1, 0, 0}};
  const auto w = coupling_weights(loc, x, {0.002, 0.002, 0.002}, opt);
  const auto uc = interpolate(w, u, Interpolation::cell, Vec3{9, 9, 9});
  const auto uw = interpolate(w, u, Interpolation::weighted);
  EXPECT_EQ(uc[0].x, u[w.home[0]].x);
  EXPECT_EQ(uw[0].x, u[w.home[0]].x);  // wholly inside its cell
  double s = 0;
  for (auto k = w.offset[1]; k < w.offset[2]; ++k) s += w.weight[k] * u[w.cell[k]].y;
  EXPECT_NEAR(uw[1].y, s, 1e-12);
  EXPECT_EQ(uc[2].x, 9.0);  // outside
}

TEST(VoidFraction, EfaThreeDimensionalMeshGeneralPath) {
  // The EFA channel in 3D (O-grid around the sample disc): not a tensor grid, so the bin search
  // and the face-plane test locate the grains.
  mesh::MeshControls mc;
  mc.refinement = 0.25;
  const mesh::EfaGeometry g;
  const mesh::Mesh m = mesh::make_efa3d_mesh(g, mc, 1e-3);
  const CellLocator loc(m);
  EXPECT_FALSE(loc.structured());
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> ux(g.sample_position - 0.05, g.sample_position + 0.05),
      uy(-0.002, g.channel_width + 0.002), uz(-0.001, 0.01);
  Cloud c;
  for (int i = 0; i < 300; ++i) {
    c.x.push_back({ux(gen), uy(gen), uz(gen)});
    c.r.push_back(0.001);
  }
  for (std::size_t i = 0; i < 50; ++i) {  // brute force on a sixth of them
    const label found = loc.locate(c.x[i]);
    label brute = -1;
    for (label k = 0; k < m.n_cells() && brute < 0; ++k)
      if (loc.contains(k, c.x[i])) brute = k;
    EXPECT_EQ(found < 0, brute < 0) << i;
    if (found >= 0) {
      EXPECT_TRUE(loc.contains(found, c.x[i]));
    }
  }
  for (const Vec3& x : c.x) {
    const bool inside = x.y >= 0 && x.y <= g.channel_width && x.z >= 0;
    c.outside += inside ? 0 : 1;
  }
  VoidFractionOptions opt;
  expect_conservative(m, loc, c, opt);
  opt.model = VoidFractionModel::smoothed;
  opt.bandwidth = 0.004;
  expect_conservative(m, loc, c, opt);
}
