// The particle -> fluid momentum source: momentum conservation to round-off, the implicit/explicit
// split, and the coupling interval checks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cfddem_test_util.hpp"
#include "erosim/cfddem/coupling.hpp"
#include "erosim/cfddem/forces.hpp"
#include "erosim/core/error.hpp"

using namespace erosim;
using namespace erosim::cfddem;
using erosim::cfddem::test::box_mesh;

TEST(MomentumSource, ConservesMomentumToRoundOff) {
  const mesh::Mesh m = box_mesh(0.04, 0.03, 0.05, 4, 3, 5);
  const CellLocator loc(m);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> ux(-0.002, 0.042), uy(0.0, 0.03), uz(0.0, 0.05), uv(-0.1, 0.1);
  std::vector<Vec3> x, vp;
  std::vector<double> r;
  for (int i = 0; i < 300; ++i) {
    x.push_back({ux(gen), uy(gen), uz(gen)});  // a few outside in x
    vp.push_back({uv(gen), uv(gen), uv(gen)});
    r.push_back(0.0015);
  }
  std::vector<Vec3> u(m.n_cells());
  for (auto& v : u) v = {uv(gen), uv(gen), 0.5 + uv(gen)};
  for (auto model : {VoidFractionModel::divided, VoidFractionModel::smoothed}) {
    VoidFractionOptions opt;
    opt.model = model;
    opt.bandwidth = 0.015;
    const CouplingWeights w = coupling_weights(loc, x, r, opt);
    ASSERT_GT(w.outside.size(), 0u);
    const auto eps_c = void_fraction(m, solid_volume(m, w, r));
    const auto uf = interpolate(w, u, Interpolation::weighted);
    const auto ep = interpolate(w, eps_c, Interpolation::weighted, 1.0);
    auto drag = drag_models().create("di_felice");
    std::vector<double> beta(x.size());
    std::vector<Vec3> f(x.size());
    Vec3 total_on_particles;
    double scale = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      beta[i] = drag->coefficient(core::norm(uf[i] - vp[i]), ep[i], 2 * r[i], 1000, 1e-3);
      f[i] = beta[i] * (uf[i] - vp[i]) + Vec3{1e-7, 0, 0};  // + a non-drag force returned to the fluid
      if (w.home[i] >= 0) {
        total_on_particles += f[i];
        scale += core::norm(f[i]) + beta[i] * core::norm(uf[i]);
      }
    }
    const MomentumSource s = momentum_source(m, w, beta, f, u);
    const Vec3 t = total_source(m, s, u);
    // Round-off only: a few ulps of the summed magnitudes.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(t[k], -total_on_particles[k], 1e-13 * scale) << k;
    // The implicit coefficients carry all of the particles' beta.
    double kv = 0, bsum = 0;
    for (label c = 0; c < m.n_cells(); ++c) {
      EXPECT_GE(s.implicit_coefficient[c], 0.0);
      kv += s.implicit_coefficient[c] * m.cell_volumes()[c];
    }
    for (std::size_t i = 0; i < x.size(); ++i)
      if (w.home[i] >= 0) bsum += beta[i];
    EXPECT_NEAR(kv / bsum, 1.0, 1e-13);
  }
}

TEST(MomentumSource, ImplicitPartActsOnTheVelocityChange) {
  // One particle at rest wholly inside one cell: S = -K (u - u_0) - beta u_0 / V_c, i.e. for the
  // new velocity u the drag on the fluid is beta u / V_c: fully implicit drag.
  const mesh::Mesh m = box_mesh(0.01, 0.01, 0.01, 1, 1, 1);
  const CellLocator loc(m);
  const auto w = coupling_weights(loc, {{0.005, 0.005, 0.005}}, {0.001}, VoidFractionOptions{});
  const double beta = 2e-4;
  const std::vector<Vec3> u0{{0.1, 0, 0}};
  const MomentumSource s = momentum_source(m, w, {beta}, {beta * u0[0]}, u0);
  EXPECT_NEAR(s.implicit_coefficient[0], beta / 1e-6, 1e-9);
  const Vec3 u1{0.3, 0, 0};
  const Vec3 src = s.explicit_part[0] - s.implicit_coefficient[0] * u1;
  EXPECT_NEAR(src.x, -beta * u1.x / 1e-6, 1e-9);
}

TEST(CouplingInterval, WholeNumberOfDemStepsPerFluidStep) {
  EXPECT_EQ(coupling_substeps(1e-3, 1e-5, "cfddem.dem_time_step_s"), 100);
  EXPECT_EQ(coupling_substeps(1e-3, 1e-3, "cfddem.dem_time_step_s"), 1);
  // Table 5-3: 1e-3 / 4.27e-5 = 23.42 DEM steps: not a divisor.
  try {
    coupling_substeps(1e-3, 4.27e-5, "cfddem.dem_time_step_s");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().key, "cfddem.dem_time_step_s");
    EXPECT_NE(e.found().find("23.4"), std::string::npos) << e.found();
    EXPECT_NE(e.hint().find("4.16667e-05 s (24 steps)"), std::string::npos) << e.hint();
  }
  EXPECT_THROW(coupling_substeps(1e-5, 1e-3, "k"), core::InputError);
  EXPECT_THROW(coupling_substeps(0, 1e-3, "k"), core::InputError);
}

TEST(CouplingTimers, ProfileNamesEveryPhase) {
  CouplingTimers t;
  t[CouplingPhase::fluid] = 3;
  t[CouplingPhase::dem] = 1;
  EXPECT_DOUBLE_EQ(t.total(), 4.0);
  const std::string p = t.profile();
  for (const char* n : {"fluid 3 s (75 %)", "forces", "dem 1 s (25 %)", "void_fraction", "source"})
    EXPECT_NE(p.find(n), std::string::npos) << p;
}

TEST(HalfImplicitDrag, FinalHalfKickSeesTheDragAtTheNewVelocity) {
  const double beta = 3e-4, m = 1.4e-6, dt = 1e-3;  // h beta / m = 0.107
  const Vec3 uf{0.01, 0, 0.2}, v{-0.05, 0.02, 0.1}, fo{0, 0, -1.4e-5};
  const Vec3 drag = half_implicit_drag(beta, uf, v, fo, 1 / m, dt);
  const Vec3 v_new = v + (0.5 * dt / m) * (fo + drag);  // the engine's final half-kick
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(drag[k], beta * (uf[k] - v_new[k]), 1e-18) << k;
  // At the equilibrium velocity (F_other + beta (u_f - v) = 0) it is the explicit drag.
  const Vec3 veq = uf + fo / beta;
  const Vec3 d_eq = half_implicit_drag(beta, uf, veq, fo, 1 / m, dt);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d_eq[k], beta * (uf[k] - veq[k]), 1e-18) << k;
}
