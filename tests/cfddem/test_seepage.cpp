// The permeameter's seepage measures (cfddem/seepage.hpp): closed forms of Ergun and
// Kozeny-Carman, the porosity of a slice with exact cap volumes, and the layer pressure that
// reads a linear profile exactly through a checkerboard.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "erosim/cfddem/column.hpp"
#include "erosim/cfddem/seepage.hpp"

namespace erosim::cfddem {
namespace {

TEST(Seepage, ErgunAndKozenyCarmanClosedForms) {
  // Ergun (1952): 150 mu (1-n)^2 v / (n^3 d^2) + 1.75 rho (1-n) v^2 / (n^3 d), by hand for
  // d = 1 mm, n = 0.4, v = 1 cm/s, water: 150e-3 x 0.36 x 0.01 / (0.064 x 1e-6) = 8437.5 and
  // 1.75 x 1000 x 0.6 x 1e-4 / (0.064 x 1e-3) = 1640.625 Pa/m
  EXPECT_NEAR(ergun_pressure_gradient(0.01, 1e-3, 0.4, 1000, 1e-3), 8437.5 + 1640.625, 1e-9);
  // Kozeny-Carman: d^2 n^3 / (180 (1-n)^2) = 1e-6 x 0.064 / (180 x 0.36)
  EXPECT_NEAR(kozeny_carman_permeability(1e-3, 0.4), 1e-6 * 0.064 / 64.8, 1e-20);
}

TEST(Seepage, SlicePorosityCountsCapsExactly) {
  dem::Particles p;
  p.add({0, 0, 0.5}, 0.1, 2650, 0);
  const double R = 1.0, v = std::numbers::pi * R * R;
  // the whole sphere inside [0, 1]
  EXPECT_NEAR(slice_porosity(p, R, 0.0, 1.0), 1 - 4.0 / 3 * std::numbers::pi * 1e-3 / v, 1e-14);
  // the upper half in [0.5, 1]: half the sphere over half the height
  EXPECT_NEAR(slice_porosity(p, R, 0.5, 1.0), 1 - 2.0 / 3 * std::numbers::pi * 1e-3 / (0.5 * v), 1e-14);
  // a cap of height 0.05 in [0.55, 1]: pi t^2 (3r - t) / 3
  const double cap = std::numbers::pi * 0.05 * 0.05 * (0.3 - 0.05) / 3;
  EXPECT_NEAR(slice_porosity(p, R, 0.55, 1.0), 1 - cap / (0.45 * v), 1e-14);
}

TEST(Seepage, LayerPressureReadsALinearProfileThroughACheckerboard) {
  ColumnGeometry g;
  g.lx = g.ly = 0.02;
  g.lz = 0.1;
  g.nx = g.ny = 2;
  g.nz = 10;
  const mesh::Mesh m = make_column_mesh(g);
  const LayerPressure lp(m, 10, 0.1);
  std::vector<double> p(static_cast<std::size_t>(m.n_cells()));
  for (std::size_t c = 0; c < p.size(); ++c) {
    const double z = m.cell_centres()[c].z;
    const int layer = static_cast<int>(z / 0.01);
    p[c] = 100 * z + (layer % 2 ? 3.0 : -3.0);  // linear + odd-even mode
  }
  const auto means = lp.layer_means(p);
  ASSERT_EQ(means.size(), 10u);
  for (double z : {0.02, 0.037, 0.05, 0.081}) EXPECT_NEAR(lp.at(means, z), 100 * z, 1e-9) << z;
}

}  // namespace
}  // namespace erosim::cfddem
