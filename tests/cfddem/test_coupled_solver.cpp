// The coupled CFD-DEM step (coupled_solver.hpp): momentum conservation through the whole step, the
// coupling interval check, eps in the flow, and the phase timers. Small systems (seconds).
#include <gtest/gtest.h>

#include <cmath>

#include "cfddem_test_util.hpp"
#include "erosim/core/error.hpp"

using namespace erosim;
using namespace erosim::cfddem;
using namespace erosim::cfddem::test;

namespace {

CoupledSettings water(double fluid_dt) {
  CoupledSettings s;
  s.fluid_time_step = fluid_dt;
  s.fluid = {1000, 1e-3, {0, 0, -9.81}, false};
  s.drag = "di_felice";
  s.forces = {"pressure_gradient", "buoyancy", "virtual_mass"};
  s.void_fraction.model = VoidFractionModel::divided;
  return s;
}

ColumnGeometry small_column() {
  ColumnGeometry g;
  g.lx = g.ly = 0.008;
  g.lz = 0.016;
  g.nx = g.ny = 2;
  g.nz = 4;
  return g;
}

}  // namespace

// What the grains receive from the fluid (averaged over the DEM substeps, forces returned to the
// fluid) equals minus the source the fluid gets, to round-off, for free grains moving under drag,
// contacts and gravity: the closed form is exact conservation (Newton's third law between phases).
TEST(CoupledSolver, MomentumConservedThroughTheWholeStep) {
  const auto g = small_column();
  auto col = make_coupled_column(
      g, 0.02, 2650, water(1e-3), 1e-4,
      [&](dem::Simulation& sim) { add_lattice(sim, g, 1e-3, 1.4e-3, 4, 2650, false); },
      5e4);  // soft grains: the 0.1 ms DEM step is within the stability limit
  ASSERT_EQ(col.solver->substeps(), 10);
  for (int k = 0; k < 5; ++k) {
    col.solver->step();
    const auto& e = col.solver->exchange();
    const double scale = core::norm(e.to_fluid_from_particles);
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(core::norm(e.to_fluid_from_particles + e.fluid_source), 1e-12 * scale) << "step " << k;
  }
  EXPECT_NEAR(col.solver->time(), 5e-3, 1e-12);
  EXPECT_NEAR(col.sim->time(), 5e-3, 1e-12);
  // every phase was timed
  for (double t : col.solver->timers().seconds) EXPECT_GE(t, 0.0);
  EXPECT_GT(col.solver->timers().total(), 0.0);
}

// The fluid sees eps: the solid volume of the cells equals the grains' volume (eq. 2-39 with no
// relaxation at the start), and the flow's alpha points at it.
TEST(CoupledSolver, FlowSeesTheVoidFraction) {
  const auto g = small_column();
  auto col = make_coupled_column(g, 0.0, 2650, water(1e-3), 1e-3, [&](dem::Simulation& sim) {
    add_lattice(sim, g, 1e-3, 1e-3, 4, 2650, true);
  });
  ASSERT_EQ(col.flow->alpha != nullptr, true);
  double solid = 0;
  for (label c = 0; c < col.mesh.n_cells(); ++c)
    solid += (1 - col.solver->void_fraction()[c]) * col.mesh.cell_volumes()[c];
  EXPECT_NEAR(solid / solid_volume_of(col.sim->particles()), 1.0, 1e-12);
}

TEST(CoupledSolver, DemStepMustDivideTheFluidStep) {
  const auto g = small_column();
  EXPECT_THROW(
      make_coupled_column(g, 0.0, 2650, water(1e-3), 3e-4,
                          [&](dem::Simulation& sim) { add_lattice(sim, g, 1e-3, 2e-3, 1, 2650, false); }),
      core::InputError);
}

// A fixed bed at steady state: the fluid force on all grains (drag + pressure gradient) balances
// the pressure drop times the cross-section (the momentum balance of the fluid, slip sides).
TEST(CoupledSolver, FixedBedForceBalancesThePressureDrop) {
  const auto g = small_column();
  auto s = water(2e-3);
  s.forces = {"pressure_gradient", "buoyancy"};
  auto col = make_coupled_column(
      g, 0.003, 2650, s, 2e-3, [&](dem::Simulation& sim) { add_lattice(sim, g, 1e-3, 1e-3, 8, 2650, true); });
  for (int k = 0; k < 40; ++k) col.solver->step();
  const double dp =
      patch_mean_pressure(*col.flow, "inlet", 1000) - patch_mean_pressure(*col.flow, "outlet", 1000);
  const auto& e = col.solver->exchange();
  // other_on_particles includes buoyancy (-rho V g, +z): take it out, it is not a flow force.
  const double buoy = 1000 * 9.81 * solid_volume_of(col.sim->particles());
  const double fz = e.drag_on_particles.z + e.other_on_particles.z - buoy;
  // 2 %: the pressure gradient at the grains is a cell gradient; at steady state the balance is exact
  // only for the integral of eps grad p against its discrete cell values.
  EXPECT_NEAR(fz / (dp * g.lx * g.ly), 1.0, 0.02);
}
