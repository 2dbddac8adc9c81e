// Mesh motion for the scour loop (src/erosim/mesh/motion.hpp): normals, the constrained displacement
// solve under large deformation (JET crater, HET hole widening, BET enlargement), boundary smoothing
// and the swept volume.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "erosim/mesh/generators.hpp"
#include "erosim/mesh/motion.hpp"
#include "erosim/mesh/quality.hpp"

using namespace erosim;
using namespace erosim::mesh;

namespace {
constexpr double pi = std::numbers::pi;

double radius(const Vec3& p) {
  return std::hypot(p.y, p.z);
}

// OpenFOAM's checkMesh limits (primitiveMeshCheck.C): non-orthogonality above 70 deg and internal
// skewness above 4 are reported as failures; the meshes must stay inside them after the motion.
constexpr double max_non_orthogonality_deg = 70.0;
constexpr double max_skewness = 4.0;

void print_quality(const std::string& what, const MeshQuality& before, const MeshQuality& after,
                   const MotionStats& s) {
  fmt::print(
      "[motion] {}: cells {}, non-orthogonality max {:.1f} -> {:.1f} deg (mean {:.1f} -> {:.1f}), "
      "skewness max {:.2f} -> {:.2f}, aspect ratio max {:.0f} -> {:.0f}, volume ratio max {:.2f} -> "
      "{:.2f}, bad cells {}, CG iterations {} (0: direct solve; residual {:.1e})\n",
      what, after.cells, before.max_non_orthogonality_deg, after.max_non_orthogonality_deg,
      before.mean_non_orthogonality_deg, after.mean_non_orthogonality_deg, before.max_skewness,
      after.max_skewness, before.max_aspect_ratio, after.max_aspect_ratio, before.max_volume_ratio,
      after.max_volume_ratio, after.bad_cell_count, s.iterations, s.residual);
}

// Height of the wall cell of every face of `patch`: distance from the owner's centre to the face
// plane (twice it is the cell height of a wall-graded hex).
std::vector<double> wall_cell_heights(const Mesh& m, const std::string& patch) {
  const Patch& p = m.patches()[m.find_patch(patch)];
  std::vector<double> h;
  for (label f = p.start; f < p.end(); ++f)
    h.push_back(
        std::abs(dot(m.face_centres()[f] - m.cell_centres()[m.owner()[f]], normalized(m.face_areas()[f]))));
  return h;
}

Mesh coarse_jet() {
  MeshControls c;
  c.refinement = 0.5;
  return make_jet_mesh(JetGeometry{}, c, 2e-5);
}

// JET crater d(r) = D (1 - (r/Rs)^2)^2 pushed into the soil (-x), D = 3 nozzle diameters.
BoundaryDisplacement jet_crater(const Mesh& m, double depth, double rs) {
  BoundaryDisplacement b;
  b.points = patch_points(m, {"soil"});
  for (label q : b.points) {
    const double u = std::min(radius(m.points()[q]) / rs, 1.0);
    b.displacement.push_back({-depth * (1 - u * u) * (1 - u * u), 0, 0});
  }
  return b;
}
}  // namespace

TEST(MeshMotion, RegistryHasBothSolvers) {
  const auto& reg = mesh_motion_solvers();
  ASSERT_NE(reg.find("laplacian"), nullptr);
  ASSERT_NE(reg.find("inverse_distance"), nullptr);
  EXPECT_FALSE(reg.find("inverse_distance")->info.doc.empty());
  EXPECT_EQ(reg.find("laplacian")->info.kind, "mesh motion solver");
}

TEST(MeshMotion, WedgeNormalsLieInTheirOwnPlane) {
  // Pipe wall at r = R: the outward normal of each wall point is its own radial direction
  // (0, cos phi, sin phi), to round-off, with no azimuthal component.
  const Mesh m = make_pipe_mesh(PipeGeometry{0.05, 0.3}, MeshControls{}, 1e-3);
  const auto pts = patch_points(m, {"soil"});
  const auto n = boundary_point_normals(m, {"soil"}, pts);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Vec3& p = m.points()[pts[k]];
    const Vec3 er{0, p.y / radius(p), p.z / radius(p)}, ephi{0, -er.z, er.y};
    EXPECT_NEAR(dot(n[k], er), 1.0, 1e-12);
    EXPECT_NEAR(dot(n[k], ephi), 0.0, 1e-12);
  }
  // JET soil (fluid above it, x > 0): normal -x everywhere, also on the axis point.
  const Mesh jet = coarse_jet();
  const auto sp = patch_points(jet, {"soil"});
  for (const Vec3& v : boundary_point_normals(jet, {"soil"}, sp)) EXPECT_NEAR(v.x, -1.0, 1e-12);
}

TEST(MeshMotion, PlanarAnd3DNormals) {
  const Mesh ch = make_channel_mesh(ChannelGeometry{0.05, 0.5}, MeshControls{}, 1e-3);
  const auto pts = patch_points(ch, {"soil"});
  const auto n = boundary_point_normals(ch, {"soil"}, pts);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    // Walls at y = 0 (normal -y) and y = H (normal +y); no component across the thickness.
    const double expect = ch.points()[pts[k]].y < 0.025 ? -1.0 : 1.0;
    EXPECT_NEAR(n[k].y, expect, 1e-12);
    EXPECT_NEAR(n[k].z, 0.0, 1e-12);
  }
  MeshControls c;
  c.refinement = 0.25;
  const Mesh efa = make_efa3d_mesh(EfaGeometry{}, c, 1e-3);
  const auto sp = patch_points(efa, {"soil"});
  for (const Vec3& v : boundary_point_normals(efa, {"soil"}, sp)) EXPECT_NEAR(v.z, -1.0, 1e-12);
  EXPECT_THROW(patch_points(efa, {"soyl"}), std::invalid_argument);
}

TEST(MeshMotion, FullVolumeOfWedgePlanarAnd3D) {
  // Pappus: the wedge of the pipe represents pi R^2 L exactly (flat faces, straight section edges).
  const Mesh pipe = make_pipe_mesh(PipeGeometry{0.05, 0.3}, MeshControls{}, 1e-3);
  EXPECT_NEAR(full_volume(pipe), pi * 0.025 * 0.025 * 0.3, 1e-12 * pi * 0.025 * 0.025 * 0.3);
  const Mesh ch = make_channel_mesh(ChannelGeometry{0.05, 0.5}, MeshControls{}, 1e-3);
  EXPECT_NEAR(full_volume(ch), 0.05 * 0.5, 1e-12);  // m^2: per metre of depth
  MeshControls c;
  c.refinement = 0.5;
  const EfaGeometry g;
  const Mesh efa = make_efa3d_mesh(g, c, 1e-3);
  const double v = g.channel_width * g.channel_height * g.channel_length;
  EXPECT_NEAR(full_volume(efa), v, 1e-10 * v);
  EXPECT_DOUBLE_EQ(mesh_thickness(efa), 0.0);
}

TEST(MeshMotion, JetCraterThreeNozzleDiametersDeep) {
  const JetGeometry g;
  Mesh m = coarse_jet();
  const Mesh reference = m;
  const double depth = 3 * g.nozzle_diameter, rs = 0.5 * g.specimen_diameter;
  MeshMotionOptions o;
  o.moving_patches = {"soil"};
  o.max_iterations = 20000;
  auto solver = mesh_motion_solvers().create("inverse_distance", m, o);
  const BoundaryDisplacement crater = jet_crater(m, depth, rs);
  const MeshQuality q0 = check_mesh(m);
  m.move_points(solver->solve(crater));
  const MeshQuality q = check_mesh(m);
  print_quality("JET crater 19.2 mm, inverse_distance", q0, q, solver->last_stats());
  ASSERT_TRUE(q.ok()) << q.report();
  EXPECT_LT(q.max_non_orthogonality_deg, max_non_orthogonality_deg);
  EXPECT_LT(q.max_skewness, max_skewness);
  EXPECT_TRUE(solver->last_stats().converged);

  // The soil points went where they were told; the wedge planes and the axis are kept.
  for (std::size_t k = 0; k < crater.points.size(); ++k) {
    const label p = crater.points[k];
    EXPECT_NEAR(norm(m.points()[p] - reference.points()[p] - crater.displacement[k]), 0.0, 1e-12);
  }
  for (label p = 0; p < m.n_points(); ++p) {
    const Vec3 &a = reference.points()[p], &b = m.points()[p];
    EXPECT_NEAR(std::atan2(b.z, b.y), std::atan2(a.z, a.y), 1e-12);
    if (radius(a) == 0) {
      EXPECT_EQ(radius(b), 0.0);
    }
  }
  // The floor beyond the specimen stays at x = 0 (it slides in its plane).
  for (label p : patch_points(m, {"floor"})) EXPECT_NEAR(m.points()[p].x, 0.0, 1e-12);

  // inverse_distance keeps the wall cells: the soil layer is translated almost rigidly along x, so
  // the cells' extent along their grid line (axial) is kept, and their height normal to the tilted
  // crater surface is that times cos(tilt) (a sheared column, tilt up to atan(1.54 D / Rs) = 30 deg
  // for this profile). Both within 5 % (a few % is what the first-cell y+ target can absorb).
  const auto h0 = wall_cell_heights(reference, "soil"), h1 = wall_cell_heights(m, "soil");
  const Patch& soil = m.patches()[m.find_patch("soil")];
  double worst = 0, worst_raw = 0;
  for (std::size_t k = 0; k < h0.size(); ++k) {
    const double cos_tilt = std::abs(normalized(m.face_areas()[soil.start + static_cast<label>(k)]).x);
    worst = std::max(worst, std::abs(h1[k] / (h0[k] * cos_tilt) - 1));
    worst_raw = std::max(worst_raw, std::abs(h1[k] / h0[k] - 1));
  }
  fmt::print(
      "[motion] JET wall cells: height along the grid line changes by {:.2f} % at most; normal "
      "height by {:.1f} % (cos of the surface tilt)\n",
      100 * worst, 100 * worst_raw);
  EXPECT_LT(worst, 0.05);

  // Swept volume against the closed form: int_0^Rs 2 pi r D (1 - r^2/Rs^2)^2 dr = pi Rs^2 D / 3.
  // The mesh interpolates the profile linearly between the soil points: O(h^2) below 1 %.
  const double v_exact = pi * rs * rs * depth / 3;
  const double v = swept_volume(reference, m);
  fmt::print("[motion] JET crater volume {:.4f} cm3 (closed form {:.4f} cm3)\n", v * 1e6, v_exact * 1e6);
  EXPECT_NEAR(v, v_exact, 0.01 * v_exact);
}

TEST(MeshMotion, HetHoleWidensFrom6To15mm) {
  const HetGeometry g;
  MeshControls c;
  c.refinement = 0.5;
  Mesh m = make_het_mesh(g, c, 2e-5);
  const Mesh reference = m;
  const double r0 = 0.5 * g.hole_diameter, r1 = 7.5e-3;
  MeshMotionOptions o;
  o.moving_patches = {"soil"};
  o.max_iterations = 20000;
  auto solver = mesh_motion_solvers().create("inverse_distance", m, o);
  BoundaryDisplacement b;
  b.points = patch_points(m, {"soil"});
  const auto n = boundary_point_normals(m, {"soil"}, b.points);
  for (const Vec3& v : n) b.displacement.push_back((r1 - r0) * v);  // along the normal, into the soil
  const MeshQuality q0 = check_mesh(m);
  m.move_points(solver->solve(b));
  const MeshQuality q = check_mesh(m);
  print_quality("HET hole 6 -> 15 mm, inverse_distance", q0, q, solver->last_stats());
  ASSERT_TRUE(q.ok()) << q.report();
  EXPECT_LT(q.max_non_orthogonality_deg, max_non_orthogonality_deg);
  EXPECT_LT(q.max_skewness, max_skewness);
  // The hole wall is at r1 everywhere, its ends included (the corners slide along the specimen
  // ends); the specimen-end points stay in their planes and moved outwards, less with distance.
  for (label p : b.points) EXPECT_NEAR(radius(m.points()[p]), r1, 1e-12);
  for (label p : patch_points(m, {"specimen_ends"})) {
    const Vec3 &a = reference.points()[p], &e = m.points()[p];
    EXPECT_NEAR(e.x, a.x, 1e-12);
    EXPECT_GE(radius(e), radius(a) - 1e-12);
  }
  // Swept volume: the cylinder pi (r1^2 - r0^2) L exactly (straight generatrix).
  const double v_exact = pi * (r1 * r1 - r0 * r0) * g.specimen_length;
  EXPECT_NEAR(swept_volume(reference, m), v_exact, 1e-9 * v_exact);
}

TEST(MeshMotion, BetBottomDown20mmSideOut15mm) {
  const BetGeometry g;
  MeshControls c;
  c.refinement = 0.5;
  Mesh m = make_bet_mesh(g, c, 2e-5);
  const Mesh reference = m;
  const double Rb = 0.5 * g.borehole_diameter, down = 0.02, out = 0.015, tol = 1e-9;
  MeshMotionOptions o;
  o.moving_patches = {"soil"};
  o.max_iterations = 20000;
  auto solver = mesh_motion_solvers().create("inverse_distance", m, o);
  // The borehole becomes a cylinder of radius Rb + 15 mm reaching 20 mm deeper. The boundary
  // points are mapped continuously onto the new shape: bottom points (x = 0) go down and are
  // spread radially, r -> r (Rb + out) / Rb; side points (r = Rb) go out and down by
  // down (1 - x/H), so the corner goes to the new corner and the outlet end stays. (Moving the
  // bottom straight down and the side straight out leaves one corner cell to fill the 20 x 15 mm
  // gap: valid, but 90 deg non-orthogonal - the scour loop moves points along continuous normals.)
  const double H = g.gap + g.depth;
  BoundaryDisplacement b;
  b.points = patch_points(m, {"soil"});
  for (label p : b.points) {
    const Vec3& q = m.points()[p];
    const double r = radius(q);
    const Vec3 er = r > 0 ? Vec3{0, q.y / r, q.z / r} : Vec3{};
    if (std::abs(q.x) < tol)
      b.displacement.push_back(-down * Vec3{1, 0, 0} + (out / Rb) * r * er);
    else
      b.displacement.push_back(-down * (1 - q.x / H) * Vec3{1, 0, 0} + out * er);
  }
  const MeshQuality q0 = check_mesh(m);
  m.move_points(solver->solve(b));
  const MeshQuality q = check_mesh(m);
  print_quality("BET bottom -20 mm, side +15 mm, inverse_distance", q0, q, solver->last_stats());
  fmt::print("where {} {}\n", reference.face_centres()[q.max_non_orthogonality_face].x * 1e3,
             radius(reference.face_centres()[q.max_non_orthogonality_face]) * 1e3);
  ASSERT_TRUE(q.ok()) << q.report();
  EXPECT_LT(q.max_non_orthogonality_deg, max_non_orthogonality_deg);
  EXPECT_LT(q.max_skewness, max_skewness);
  // The outlet annulus slides outwards in its plane; the rods are held.
  for (label p : patch_points(m, {"outlet"})) EXPECT_NEAR(m.points()[p].x, reference.points()[p].x, 1e-12);
  for (label p : patch_points(m, {"rods"})) EXPECT_LT(norm(m.points()[p] - reference.points()[p]), 1e-15);
  // Swept volume: pi [(Rb + out)^2 (H + down) - Rb^2 H], H = gap + depth (straight generatrix).
  const double v_exact = pi * ((Rb + out) * (Rb + out) * (H + down) - Rb * Rb * H);
  EXPECT_NEAR(swept_volume(reference, m), v_exact, 1e-9 * v_exact);
}

TEST(MeshMotion, WarmStartAndPathIndependence) {
  const JetGeometry g;
  Mesh m = coarse_jet();
  MeshMotionOptions o;
  o.moving_patches = {"soil"};
  o.max_iterations = 20000;
  o.linear_solver = MotionLinearSolver::cg;
  auto a = mesh_motion_solvers().create("inverse_distance", m, o);
  auto b = mesh_motion_solvers().create("inverse_distance", m, o);
  const double rs = 0.5 * g.specimen_diameter;
  const auto full = a->solve(jet_crater(m, 3 * g.nozzle_diameter, rs));
  const int cold = a->last_stats().iterations;
  // The same displacement again: the warm start is the solution.
  a->solve(jet_crater(m, 3 * g.nozzle_diameter, rs));
  EXPECT_LE(a->last_stats().iterations, 1);
  // Total displacement from the reference: reaching the crater in two steps gives the same points
  // as in one (to the solver tolerance: 1e-8 relative residual of a 19 mm displacement, times the
  // conditioning; 1e-7 m is 5e-6 of it).
  b->solve(jet_crater(m, 1.5 * g.nozzle_diameter, rs));
  const auto two = b->solve(jet_crater(m, 3 * g.nozzle_diameter, rs));
  EXPECT_LT(b->last_stats().iterations, cold);
  double diff = 0;
  for (std::size_t p = 0; p < full.size(); ++p) diff = std::max(diff, norm(full[p] - two[p]));
  EXPECT_LT(diff, 1e-7);
  // The direct solver gives the same points (the cg error is 1e-8 of the displacement times the
  // far-field amplification, below 1e-7 m here).
  o.linear_solver = MotionLinearSolver::direct;
  auto c = mesh_motion_solvers().create("inverse_distance", m, o);
  const auto direct = c->solve(jet_crater(m, 3 * g.nozzle_diameter, rs));
  diff = 0;
  for (std::size_t p = 0; p < full.size(); ++p) diff = std::max(diff, norm(full[p] - direct[p]));
  EXPECT_LT(diff, 1e-7);
  // A zero displacement gives the reference mesh.
  const auto zero = b->solve(BoundaryDisplacement{});
  for (label p = 0; p < m.n_points(); ++p) EXPECT_EQ(norm(zero[p] - m.points()[p]), 0.0);
}

TEST(MeshMotion, LaplacianAlsoKeepsTheHetValid) {
  MeshControls c;
  c.refinement = 0.5;
  Mesh m = make_het_mesh(HetGeometry{}, c, 2e-5);
  MeshMotionOptions o;
  o.moving_patches = {"soil"};
  o.max_iterations = 20000;
  auto solver = mesh_motion_solvers().create("laplacian", m, o);
  BoundaryDisplacement b;
  b.points = patch_points(m, {"soil"});
  for (const Vec3& v : boundary_point_normals(m, {"soil"}, b.points)) b.displacement.push_back(4.5e-3 * v);
  const MeshQuality q0 = check_mesh(m);
  m.move_points(solver->solve(b));
  const MeshQuality q = check_mesh(m);
  print_quality("HET hole 6 -> 15 mm, laplacian", q0, q, solver->last_stats());
  ASSERT_TRUE(q.ok()) << q.report();
  EXPECT_LT(q.max_non_orthogonality_deg, max_non_orthogonality_deg);
}

TEST(MeshMotion, PlanarEfaSampleScour) {
  // EFA section: the sample (soil, part of the bottom) scoured by d(x) = D sin^2(pi (x - x1) / Ds),
  // D = 10 mm (a fifth of the channel height). Front and back points move together; the bottom
  // slides along its plane.
  const EfaGeometry g;
  MeshControls c;
  c.refinement = 0.5;
  Mesh m = make_efa2d_mesh(g, c, 1e-4);
  const Mesh reference = m;
  const double D = 0.01, Ds = g.sample_diameter, x1 = g.sample_position - 0.5 * Ds;
  MeshMotionOptions o;
  o.moving_patches = {"soil"};
  o.max_iterations = 20000;
  auto solver = mesh_motion_solvers().create("inverse_distance", m, o);
  BoundaryDisplacement b;
  b.points = patch_points(m, {"soil"});
  for (label p : b.points) {
    const double s = std::sin(pi * (m.points()[p].x - x1) / Ds);
    b.displacement.push_back({0, -D * s * s, 0});
  }
  const MeshQuality q0 = check_mesh(m);
  m.move_points(solver->solve(b));
  const MeshQuality q = check_mesh(m);
  print_quality("EFA 2D sample -10 mm, inverse_distance", q0, q, solver->last_stats());
  ASSERT_TRUE(q.ok()) << q.report();
  EXPECT_LT(q.max_non_orthogonality_deg, max_non_orthogonality_deg);
  for (label p = 0; p < m.n_points(); ++p) EXPECT_EQ(m.points()[p].z, reference.points()[p].z);
  for (label p : patch_points(m, {"bottom"})) EXPECT_NEAR(m.points()[p].y, 0.0, 1e-15);
  // Front and back copies of a section node keep identical in-plane positions.
  for (label f = 0; f < m.n_faces(); ++f) {
    const auto fp = m.face(f);
    for (std::size_t k = 0; k < fp.size(); ++k) {
      const label a = fp[k], e = fp[(k + 1) % fp.size()];
      const Vec3 &ra = reference.points()[a], &re = reference.points()[e];
      if (ra.x == re.x && ra.y == re.y) {
        EXPECT_EQ(m.points()[a].x, m.points()[e].x);
        EXPECT_EQ(m.points()[a].y, m.points()[e].y);
      }
    }
  }
  // Per metre of depth: int D sin^2 = D Ds / 2 (linear interpolation between 20+ points: < 1 %).
  EXPECT_NEAR(swept_volume(reference, m), 0.5 * D * Ds, 0.01 * 0.5 * D * Ds);
}

TEST(MeshMotion, Efa3dSampleScour) {
  // 3D EFA: the sample disc pushed down by the bowl d = D (1 - (rho/R)^2)^2, D = 10 mm; the bottom
  // around it slides in its plane. Volume pi R^2 D / 3; the mesh has the 64-gon of the sample
  // (area 0.16 % short) and interpolates the bowl linearly on cells of about R/10: O((h/R)^2), 2 %.
  const EfaGeometry g;
  MeshControls c;
  c.refinement = 0.5;
  Mesh m = make_efa3d_mesh(g, c, 1e-3);
  const Mesh reference = m;
  const double D = 0.01, R = 0.5 * g.sample_diameter, yc = 0.5 * g.channel_width;
  MeshMotionOptions o;
  o.moving_patches = {"soil"};
  o.max_iterations = 20000;
  auto solver = mesh_motion_solvers().create("inverse_distance", m, o);
  BoundaryDisplacement b;
  b.points = patch_points(m, {"soil"});
  for (label p : b.points) {
    const Vec3& q = m.points()[p];
    const double u2 = std::min(1.0, (std::pow(q.x - g.sample_position, 2) + std::pow(q.y - yc, 2)) / (R * R));
    b.displacement.push_back({0, 0, -D * (1 - u2) * (1 - u2)});
  }
  const MeshQuality q0 = check_mesh(m);
  m.move_points(solver->solve(b));
  const MeshQuality q = check_mesh(m);
  print_quality("EFA 3D sample -10 mm, inverse_distance", q0, q, solver->last_stats());
  ASSERT_TRUE(q.ok()) << q.report();
  EXPECT_LT(q.max_non_orthogonality_deg, max_non_orthogonality_deg);
  for (label p : patch_points(m, {"bottom"})) EXPECT_NEAR(m.points()[p].z, 0.0, 1e-15);
  const double v_exact = pi * R * R * D / 3;
  EXPECT_NEAR(swept_volume(reference, m), v_exact, 0.02 * v_exact);
}

TEST(MeshMotion, BadInput) {
  const Mesh m = coarse_jet();
  MeshMotionOptions o;
  o.moving_patches = {"soyl"};
  EXPECT_THROW(mesh_motion_solvers().create("laplacian", m, o), std::invalid_argument);
  o.moving_patches = {"soil"};
  auto solver = mesh_motion_solvers().create("laplacian", m, o);
  BoundaryDisplacement b;
  b.points = {patch_points(m, {"tank"}).front()};  // not a soil point
  b.displacement = {{0, 0, 0}};
  EXPECT_THROW(solver->solve(b), std::invalid_argument);
  b.displacement.clear();
  EXPECT_THROW(solver->solve(b), std::invalid_argument);
  EXPECT_THROW(boundary_point_normals(m, {"soil"}, patch_points(m, {"tank"})), std::invalid_argument);
  EXPECT_THROW(swept_volume(m, make_het_mesh(HetGeometry{}, MeshControls{}, 1e-4)), std::invalid_argument);
}

TEST(BoundarySmoothing, SweptVolumeWeightsAreExact) {
  // JET soil, a disc of radius Rs at x = 0: sum c_i = pi Rs^2 (int 2 pi r dr over straight
  // segments is exact), and for an axial displacement d_i of the soil points the swept volume of
  // the moved mesh is sum c_i d_i exactly (the fluid gains the solid of revolution under the
  // piecewise-linear profile).
  const JetGeometry g;
  Mesh m = coarse_jet();
  const Mesh reference = m;
  const double rs = 0.5 * g.specimen_diameter;
  const auto pts = patch_points(m, {"soil"});
  const auto c = boundary_point_weights(m, {"soil"}, pts);
  EXPECT_NEAR(std::accumulate(c.begin(), c.end(), 0.0), pi * rs * rs, 1e-12 * pi * rs * rs);
  MeshMotionOptions o;
  o.moving_patches = {"soil"};
  o.max_iterations = 20000;
  auto solver = mesh_motion_solvers().create("inverse_distance", m, o);
  const auto crater = jet_crater(m, 0.01, rs);
  m.move_points(solver->solve(crater));
  double v = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) v += c[k] * -crater.displacement[k].x;
  EXPECT_NEAR(swept_volume(reference, m), v, 1e-10 * v);
}

TEST(BoundarySmoothing, SawToothIsRemovedVolumeKept) {
  for (int geo = 0; geo < 2; ++geo) {
    // geo 0: planar channel wall; geo 1: JET soil (wedge, radius-weighted volume).
    const Mesh m =
        geo == 0 ? make_channel_mesh(ChannelGeometry{0.05, 0.5}, MeshControls{}, 1e-3, 0, 100) : coarse_jet();
    std::vector<label> pts = patch_points(m, {"soil"});
    if (geo == 0)  // the lower wall only
      std::erase_if(pts, [&](label p) { return m.points()[p].y > 0.025; });
    // Saw-tooth on the nodes in order along the wall: +-20 % about 5 mm.
    std::vector<std::pair<double, label>> order;
    for (label p : pts) order.push_back({geo == 0 ? m.points()[p].x : radius(m.points()[p]), p});
    std::sort(order.begin(), order.end());
    std::vector<label> sorted;
    std::vector<double> d;
    int node = -1;
    double last = -1;
    for (const auto& [x, p] : order) {
      if (std::abs(x - last) > 1e-12) ++node, last = x;
      sorted.push_back(p);
      d.push_back(5e-3 * (1 + 0.2 * (node % 2 == 0 ? 1 : -1)));
    }
    const auto c = boundary_point_weights(m, {"soil"}, sorted);
    double v0 = 0;
    for (std::size_t k = 0; k < d.size(); ++k) v0 += c[k] * d[k];
    const auto s = smooth_boundary_displacement(m, {"soil"}, sorted, d, 4, 0.5);
    double v1 = 0, dev = 0;
    for (std::size_t k = 0; k < s.size(); ++k) v1 += c[k] * s[k], dev = std::max(dev, std::abs(s[k] - 5e-3));
    EXPECT_NEAR(v1, v0, 1e-12 * v0) << geo;
    // The +-1 mm teeth are gone to a small fraction (the (-1)^i mode is damped by |1 - 2 s| = 0 per
    // pass on uniform spacing; graded spacing leaves a little).
    EXPECT_LT(dev, 0.1e-3) << geo;
  }
}

TEST(BoundarySmoothing, SmoothDisplacementChangesAtSecondOrder) {
  // On uniform spacing h one pass changes d by (s/2) h^2 d'' (the three-point Laplacian), so a
  // smooth field changes at second order. d = D cos(2 pi x / L): d' = 0 at both ends.
  const double L = 0.5, D = 5e-3, s = 0.5;
  for (int n : {50, 100}) {
    const Mesh m = make_channel_mesh(ChannelGeometry{0.05, L}, MeshControls{}, 1e-3, 0, n);
    std::vector<label> pts = patch_points(m, {"soil"});
    std::erase_if(pts, [&](label p) { return m.points()[p].y > 0.025; });
    std::vector<double> d;
    for (label p : pts) d.push_back(D * std::cos(2 * pi * m.points()[p].x / L));
    const auto out = smooth_boundary_displacement(m, {"soil"}, pts, d, 1, s);
    const double h = L / n, k = 2 * pi / L;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double expected = -0.5 * s * h * h * k * k * d[i];  // (s/2) h^2 d''
      // Leading term; the next is (s/24) h^4 d^(4), a relative (kh)^2/12 < 1 % of it.
      EXPECT_NEAR(out[i] - d[i], expected, 0.01 * 0.5 * s * h * h * k * k * D + 1e-18) << n << " " << i;
    }
  }
}
