// The BET block mesh regenerated for an eroded borehole (mesh::bet_points_for_soil, issue 4): the
// bottom lowered and the side widened, the corner rounded, every cell valid, the volume that of
// the prescribed boundary and the wall cells those of the original mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "erosim/mesh/generators.hpp"
#include "erosim/mesh/quality.hpp"

using namespace erosim;
using namespace erosim::mesh;

namespace {
constexpr double pi = std::numbers::pi;

// The default BET at its y+ ~ 1 wall cell (first_cell_height for the annulus, 4.5 m/s over the
// hydraulic diameter 30 mm: about 10 um), refinement 0.5 to keep the test fast; the corner block
// has the side's and the bottom's finest grading meeting at the corner, as on the case mesh.
struct Fixture {
  BetGeometry g;
  MeshControls c;
  double first = 0;
  Mesh m0;
  Fixture() {
    c.refinement = 0.5;
    first = first_cell_height(c, 4.5, 0.03, 1e-6);
    m0 = make_bet_mesh(g, c, first);
  }
};

/// int r dA over the section of the closed polygon (x, r) (Green: the line integral of r x dr;
/// exact for a polygon), made positive.
double section_moment(const std::vector<std::array<double, 2>>& poly) {
  double s = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const auto& a = poly[k];
    const auto& b = poly[(k + 1) % poly.size()];
    const double dr = b[1] - a[1], dx = b[0] - a[0];
    s += dr * (a[1] * a[0] + 0.5 * (a[1] * dx + a[0] * dr) + dr * dx / 3);
  }
  return std::abs(s);
}

/// The soil boundary of `shape` as a fine polygon closed along the top plane and the axis.
std::vector<std::array<double, 2>> soil_polygon(const BetGeometry& g, const BetSoilShape& shape, int n) {
  const double Rb = 0.5 * g.borehole_diameter, top = g.gap + g.depth;
  const double rc = Rb + shape.corner_enlargement, xc = -shape.corner_depth;
  std::vector<std::array<double, 2>> poly;
  for (int k = 0; k <= n; ++k) {
    const double r = rc * k / n;
    poly.push_back({k < n ? -shape.depth(r) : xc, r});
  }
  // the side in two parts: dense over the corner's first 50 mm, then up to the top
  for (int k = 1; k <= n; ++k) {
    const double x = xc + (0.05 - xc) * k / n;
    poly.push_back({x, Rb + shape.enlargement(x)});
  }
  for (int k = 1; k <= n; ++k) {
    const double x = 0.05 + (top - 0.05) * k / n;
    poly.push_back({x, Rb + shape.enlargement(x)});
  }
  poly.push_back({top, 0.0});
  return poly;
}

/// Largest distance between consecutive x of the points on the axis column near the bottom (the
/// first one: the bottom's wall cell there) and the side's wall cell in the row at height x.
double axis_wall_cell(const Mesh& m) {
  std::vector<double> xs;
  for (const auto& p : m.points())
    if (std::hypot(p.y, p.z) < 1e-12) xs.push_back(p.x);
  std::sort(xs.begin(), xs.end());
  return xs[1] - xs[0];
}
double side_wall_cell(const Mesh& m, double x) {
  std::vector<double> rs;
  for (const auto& p : m.points())
    if (std::abs(p.x - x) < 1e-12 && p.z >= 0) rs.push_back(std::hypot(p.y, p.z));
  std::sort(rs.begin(), rs.end());
  return rs.size() >= 2 ? rs[rs.size() - 1] - rs[rs.size() - 2] : 0.0;
}
}  // namespace

TEST(GeneratorsBet, UnchangedShapeGivesTheOriginalMesh) {
  const Fixture f;
  BetSoilShape none;
  none.depth = [](double) { return 0.0; };
  none.enlargement = [](double) { return 0.0; };
  const auto pts = bet_points_for_soil(f.g, f.m0, none);
  ASSERT_EQ(pts.size(), f.m0.points().size());
  for (std::size_t k = 0; k < pts.size(); ++k) EXPECT_LT(norm(pts[k] - f.m0.points()[k]), 1e-15) << k;
}

TEST(GeneratorsBet, UniformErosionRoundsTheCorner) {
  // Erosion by delta = 5 mm along the normal everywhere: the bottom 5 mm lower, the side 5 mm out
  // and the corner a quarter circle of radius delta about the original corner, the corner point at
  // its 45-degree point - a smooth boundary there (180 deg on the fluid side), the case the moved
  // y+ ~ 1 mesh fails on (docs/validation.md §8, BET). Pappus: the section's int r dA grows by
  // delta Rb^2 / 2 (bottom) + top ((Rb + delta)^2 - Rb^2) / 2 (side) + (pi delta^2 / 4)(Rb +
  // 4 delta / (3 pi)) (the quarter disc, centroid 4 delta / (3 pi) from its corner).
  const Fixture f;
  const double Rb = 0.5 * f.g.borehole_diameter, top = f.g.gap + f.g.depth, delta = 0.005;
  BetSoilShape s;
  s.corner_depth = s.corner_enlargement = delta / std::sqrt(2.0);
  s.depth = [&](double r) {
    return r <= Rb ? delta : std::sqrt(std::max(0.0, delta * delta - (r - Rb) * (r - Rb)));
  };
  s.enlargement = [&](double x) { return x >= 0 ? delta : std::sqrt(std::max(0.0, delta * delta - x * x)); };
  const Mesh m = make_bet_mesh(f.g, f.c, f.first, s);
  ASSERT_EQ(m.n_points(), f.m0.n_points());
  ASSERT_EQ(m.n_cells(), f.m0.n_cells());
  const MeshQuality q = check_mesh(m);
  EXPECT_TRUE(q.ok()) << q.report();
  RecordProperty("max_non_orthogonality_deg", std::to_string(q.max_non_orthogonality_deg));
  const double th = f.c.wedge_angle_deg * pi / 180;
  const double moment = delta * Rb * Rb / 2 + top * ((Rb + delta) * (Rb + delta) - Rb * Rb) / 2 +
                        pi * delta * delta / 4 * (Rb + 4 * delta / (3 * pi));
  // The mesh boundary is the chords between its points: on the quarter circle (radius 5 mm, the
  // points there at most ~1 mm apart) the segments cut off ~h^2/(12 R) of its area per length,
  // some 1e-4 of the added volume; 0.1 % is what issue 4 asks of the regeneration.
  const double dv = (m.total_volume() - f.m0.total_volume()) / std::sin(th);
  EXPECT_NEAR(dv / moment, 1.0, 1e-3);
  RecordProperty("volume_ratio", std::to_string(dv / moment));
  // The wall cells: the bottom's on the axis and the side's far up (the layers moved rigidly).
  EXPECT_NEAR(axis_wall_cell(m), axis_wall_cell(f.m0), 1e-12);
  const double x_side = 0.1;  // the original mesh's row nearest to 100 mm above the bottom
  double x_row = 0, best = 1;
  for (const auto& p : f.m0.points())
    if (std::abs(p.x - x_side) < best) best = std::abs(p.x - x_side), x_row = p.x;
  EXPECT_NEAR(side_wall_cell(m, x_row), side_wall_cell(f.m0, x_row), 1e-12);
  EXPECT_NEAR(side_wall_cell(f.m0, x_row), f.first, 1e-9);
  // The same with the corner block's boundary points graded from 0.1 mm at the corner (the
  // regenerator's choice): valid, the same volume, the same wall cells.
  s.corner_spacing = 1e-4;
  const Mesh mc = make_bet_mesh(f.g, f.c, f.first, s);
  const MeshQuality qc = check_mesh(mc);
  EXPECT_TRUE(qc.ok()) << qc.report();
  RecordProperty("max_non_orthogonality_deg_spaced", std::to_string(qc.max_non_orthogonality_deg));
  EXPECT_NEAR((mc.total_volume() - f.m0.total_volume()) / std::sin(th) / moment, 1.0, 1e-3);
  EXPECT_NEAR(axis_wall_cell(mc), axis_wall_cell(f.m0), 1e-12);
  EXPECT_NEAR(side_wall_cell(mc, x_row), f.first, 1e-9);
}

TEST(GeneratorsBet, BowlAndBulgeHoldTheirVolume) {
  // The bottom lowered by a smooth bowl (12 mm at the axis, 4 mm at the corner) and the side
  // widened by a smooth bulge (4 mm at the corner, largest 10 mm some 12 mm above it, back to 1 mm
  // far up), joined at the corner; the reference int r dA from a fine polygon of the same curves
  // (Green's theorem, 3 x 20000 segments: exact to ~1e-8).
  const Fixture f;
  const double Rb = 0.5 * f.g.borehole_diameter;
  BetSoilShape s;
  s.corner_depth = 0.004;
  s.corner_enlargement = 0.004;
  const double rc = Rb + s.corner_enlargement, xc = -s.corner_depth;
  s.depth = [&](double r) { return 0.004 + 0.008 * (1 - (r / rc) * (r / rc)); };
  s.enlargement = [&](double x) {
    const double t = (x - xc) / 0.012;
    return 0.001 + 0.003 * std::exp(-t) + 0.009 * t * std::exp(1 - t);
  };
  ASSERT_NEAR(s.enlargement(xc), s.corner_enlargement, 1e-15);
  const Mesh m = make_bet_mesh(f.g, f.c, f.first, s);
  const MeshQuality q = check_mesh(m);
  EXPECT_TRUE(q.ok()) << q.report();
  RecordProperty("max_non_orthogonality_deg", std::to_string(q.max_non_orthogonality_deg));
  BetSoilShape none;
  none.depth = [](double) { return 0.0; };
  none.enlargement = [](double) { return 0.0; };
  const double moment =
      section_moment(soil_polygon(f.g, s, 20000)) - section_moment(soil_polygon(f.g, none, 20000));
  const double th = f.c.wedge_angle_deg * pi / 180;
  const double dv = (m.total_volume() - f.m0.total_volume()) / std::sin(th);
  RecordProperty("volume_ratio", std::to_string(dv / moment));
  EXPECT_NEAR(dv / moment, 1.0, 1e-3);  // issue 4's 0.1 %; the chord error is ~1e-4 here too
  EXPECT_NEAR(axis_wall_cell(m), axis_wall_cell(f.m0), 1e-12);
  // an overhang-free shape but a corner beyond the corner block (above its wall layer) is refused
  BetSoilShape high = s;
  high.corner_depth = -0.01;
  EXPECT_THROW(bet_points_for_soil(f.g, f.m0, high), std::invalid_argument);
  BetSoilShape broken = s;
  broken.depth = [](double) { return std::nan(""); };
  EXPECT_THROW(bet_points_for_soil(f.g, f.m0, broken), std::invalid_argument);
}
