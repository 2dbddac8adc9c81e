// The transient solver (PIMPLE): temporal order of Euler and backward on the start-up of plane
// Poiseuille flow against the exact time integral of the spatially discrete problem; the steady
// limit against SIMPLE; the CFD-DEM hooks (a uniform momentum source with a semi-implicit sink,
// a uniform fluid fraction).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "erosim/cfd/pimple.hpp"
#include "flow_cases.hpp"

using namespace erosim;
using namespace erosim::cfd;
using erosim::cfd::testing::duct_section;

namespace {

constexpr double H = 1.0, L = 1.0, nu = 1.0, G = 1.0;  // diffusion time H^2/nu = 1 s

PimpleControls tight(double dt, TimeScheme scheme) {
  PimpleControls c;
  c.dt = dt;
  c.time_scheme = scheme;
  // Outer correctors with relaxation until the step has converged (residual control): the step is
  // then the fully implicit Euler / backward step and its error the scheme's alone. (Plain PISO
  // with 1-2 correctors is unstable here: the diffusion number nu dt/dy^2 reaches 5, where
  // dropping the neighbours' velocity corrections overshoots the pressure.)
  c.outer_correctors = 200;
  c.outer_tolerance = 1e-11;
  c.alpha_u = 0.7, c.alpha_p = 0.3;
  c.correctors = 1;
  c.u_solver = {"pbicgstab", "dilu", 1e-15, 0.0, 1000};
  c.p_solver = {"pcg", "dic", 1e-15, 0.0, 2000};
  c.p_final_solver = c.p_solver;
  return c;
}

// Start-up of plane Poiseuille flow: channel 0 < y < H at rest, driven from t = 0 by the kinematic
// pressure difference G L between inlet and outlet (zero-gradient velocity: fully developed, u(y, t)).
struct Startup {
  mesh::Mesh m;
  std::unique_ptr<FvMesh> fv;
  std::unique_ptr<IncompressibleFlow> flow;
  Startup(int ny) : m(duct_section(L, H, 2, ny, false).planar(H / ny)) {
    fv = std::make_unique<FvMesh>(m);
    flow = std::make_unique<IncompressibleFlow>(*fv, nu);
    flow->set_pressure_outlet("inlet", G * L);
    flow->set_pressure_outlet("outlet", 0.0);
  }
};

// Exact solution in time of the spatially discrete problem (the finite-volume scheme across the
// channel: du_j/dt = G + nu (u_{j+1} - 2 u_j + u_{j-1})/dy^2, wall cells with the half-cell
// distance dy/2), u(t) = u_s + exp(t A)(u_0 - u_s), by the eigen-decomposition of the symmetric A:
// the temporal error of the solver is then measured alone, without the spatial one.
Eigen::VectorXd semi_discrete(int ny, double t) {
  const double dy = H / ny;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(ny, ny);
  for (int j = 0; j < ny; ++j) {
    A(j, j) = -2;
    if (j > 0) A(j, j - 1) = 1;
    if (j < ny - 1) A(j, j + 1) = 1;
  }
  A(0, 0) = A(ny - 1, ny - 1) = -3;  // wall at dy/2: -(1 + 2)
  A *= nu / (dy * dy);
  const Eigen::VectorXd us = A.ldlt().solve(Eigen::VectorXd::Constant(ny, -G));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
  const Eigen::VectorXd e = (es.eigenvalues() * t).array().exp();
  return us + es.eigenvectors() * e.asDiagonal() * es.eigenvectors().transpose() * (-us);
}

// Max |u - u_ref| over the cells, over U_b = G H^2/(12 nu), at t_end.
double startup_error(int ny, double dt, double t_end, TimeScheme scheme) {
  Startup s(ny);
  s.flow->solve_transient(tight(dt, scheme), t_end);
  const Eigen::VectorXd ref = semi_discrete(ny, s.flow->time);
  const double Ub = G * H * H / (12 * nu);
  double err = 0;
  for (label c = 0; c < s.fv->n_cells(); ++c) {
    const int j = static_cast<int>(std::floor(s.m.cell_centres()[c].y / (H / ny)));
    err = std::max(err, std::abs(s.flow->U.cells[c].x - ref[j]) / Ub);
  }
  return err;
}

// Stokes' first problem in a channel (series solution, e.g. Pozrikidis, Introduction to
// Theoretical and Computational Fluid Dynamics, 2nd ed., §6.16):
//   u = G/(2 nu) y (H - y) - sum_{n odd} 4 G H^2/(nu pi^3 n^3) sin(n pi y/H) exp(-n^2 pi^2 nu t/H^2)
double series(double y, double t) {
  double u = G / (2 * nu) * y * (H - y);
  for (int n = 1; n < 400; n += 2)
    u -= 4 * G * H * H / (nu * std::pow(std::numbers::pi, 3) * n * n * n) *
         std::sin(n * std::numbers::pi * y / H) *
         std::exp(-n * n * std::numbers::pi * std::numbers::pi * nu * t / (H * H));
  return u;
}

}  // namespace

TEST(PimpleStartup, TemporalOrderEulerOneBackwardTwo) {
  const int ny = 32;
  const double t_end = 0.05;  // the slowest mode has decayed to exp(-pi^2 0.05) = 0.61
  for (const TimeScheme scheme : {TimeScheme::euler, TimeScheme::backward}) {
    const char* name = scheme == TimeScheme::euler ? "Euler" : "backward";
    const double e1 = startup_error(ny, t_end / 10, t_end, scheme);
    const double e2 = startup_error(ny, t_end / 20, t_end, scheme);
    const double e3 = startup_error(ny, t_end / 40, t_end, scheme);
    const double o1 = std::log2(e1 / e2), o2 = std::log2(e2 / e3);
    std::printf("PIMPLE %s: error %.4e (dt %.4g) %.4e %.4e  observed order %.3f %.3f\n", name, e1, t_end / 10,
                e2, e3, o1, o2);
    // Asymptotic orders 1 and 2; at these steps the next term of the error expansion shifts the
    // observed order by a few per cent, hence +-0.1 on the finest pair.
    const double expected = scheme == TimeScheme::euler ? 1.0 : 2.0;
    EXPECT_NEAR(o2, expected, 0.1) << name;
  }
  // The spatial error at ny = 32 against the series solution, for the record (second order in
  // space: about 1e-3 of U_b, the steady Poiseuille test's value).
  Startup s(ny);
  s.flow->solve_transient(tight(t_end / 40, TimeScheme::backward), t_end);
  double err = 0;
  for (label c = 0; c < s.fv->n_cells(); ++c)
    err = std::max(err, std::abs(s.flow->U.cells[c].x - series(s.m.cell_centres()[c].y, t_end)));
  const double Ub = G * H * H / (12 * nu);
  std::printf("PIMPLE backward dt %.4g, ny %d: max |u - series| / U_b = %.3e\n", t_end / 40, ny, err / Ub);
  EXPECT_LT(err / Ub, 5e-3);
}

TEST(PimpleSteady, LimitEqualsSimple) {
  const int ny = 16;
  Startup a(ny), b(ny);
  SimpleControls sc;
  sc.tolerance = 1e-10;
  sc.max_iterations = 5000;
  sc.p_solver.tolerance = sc.u_solver.tolerance = 1e-14;
  ASSERT_TRUE(a.flow->solve_steady(sc).converged);
  // Large steps (dt = 0.05 diffusion times) to t = 3: the slowest mode decays as exp(-pi^2 t) ~ 1e-13.
  b.flow->solve_transient(tight(0.05, TimeScheme::euler), 3.0);
  const double Ub = G * H * H / (12 * nu);
  double diff = 0;
  for (label c = 0; c < a.fv->n_cells(); ++c)
    diff = std::max(diff, norm(a.flow->U.cells[c] - b.flow->U.cells[c]) / Ub);
  std::printf("PIMPLE steady limit vs SIMPLE: max |dU| / U_b = %.3e\n", diff);
  // The same discrete steady equations: the difference is the SIMPLE convergence tolerance.
  EXPECT_LT(diff, 1e-6);
}

namespace {
// A slab between two slip (symmetry) walls, open at both ends with the same fixed pressure: a
// uniform body force accelerates the whole fluid uniformly (no walls resisting, no pressure
// gradient), the closest to a periodic box the boundary conditions allow.
struct Slab {
  mesh::Mesh m;
  std::unique_ptr<FvMesh> fv;
  std::unique_ptr<IncompressibleFlow> flow;
  Slab() {
    mesh::BlockMesh2D bm;
    bm.add_patch("inlet", mesh::PatchType::patch);
    bm.add_patch("outlet", mesh::PatchType::patch);
    bm.add_patch("slip", mesh::PatchType::symmetry);
    bm.add_block(mesh::rect_block(0, 1, 0, 0.5, 8, 4, 1, 1, {"slip", "outlet", "slip", "inlet"}));
    m = bm.planar(0.1);
    fv = std::make_unique<FvMesh>(m);
    flow = std::make_unique<IncompressibleFlow>(*fv, 1e-3);
    flow->set_pressure_outlet("inlet", 0.0);
    flow->set_pressure_outlet("outlet", 0.0);
  }
};
}  // namespace

TEST(PimpleHooks, UniformSourceWithImplicitSinkGivesTheExactAcceleration) {
  Slab s;
  const label nc = s.fv->n_cells();
  const Vec3 su{2.0, 0.0, 0.0};
  const double sp = 0.5, dt = 0.01;
  s.flow->momentum_su.assign(nc, su);
  s.flow->momentum_sp.assign(nc, sp);
  PimpleControls c = tight(dt, TimeScheme::euler);
  c.outer_correctors = 1, c.correctors = 2;  // plain PISO: no pressure gradient to split here
  // Euler on dU/dt = Su - Sp U: U^{n+1} = (U^n + dt Su) / (1 + dt Sp), exactly (the scheme's own
  // closed form), and U -> Su/Sp (1 - exp(-Sp t)) as dt -> 0.
  double u = 0;
  for (int n = 0; n < 100; ++n) {
    s.flow->step(c);
    u = (u + dt * su.x) / (1 + dt * sp);
  }
  double worst = 0;
  for (label i = 0; i < nc; ++i) worst = std::max(worst, norm(s.flow->U.cells[i] - Vec3{u, 0, 0}));
  EXPECT_LT(worst, 1e-10 * u);
  const double t = s.flow->time, exact = su.x / sp * (1 - std::exp(-sp * t));
  // Euler's global error at t = 1 s: about dt Sp t / 2 of the value (first order).
  EXPECT_NEAR(u / exact, 1.0, dt * sp);
  std::printf("uniform source: U %.8f after %.2f s (scheme closed form %.8f, continuous %.8f)\n",
              s.flow->U.cells[0].x, t, u, exact);
}

TEST(PimpleHooks, UniformFluidFractionGivesTheSameVelocity) {
  const int ny = 16;
  Startup a(ny), b(ny);
  ScalarField eps(*b.fv, "alpha", 0.4);
  b.flow->alpha = &eps;
  const PimpleControls c = tight(0.005, TimeScheme::backward);
  a.flow->solve_transient(c, 0.05);
  b.flow->solve_transient(c, 0.05);
  double du = 0, dphi = 0, umax = 0, phimax = 0;
  for (label i = 0; i < a.fv->n_cells(); ++i)
    du = std::max(du, norm(a.flow->U.cells[i] - b.flow->U.cells[i])),
    umax = std::max(umax, norm(a.flow->U.cells[i]));
  for (label f = 0; f < a.fv->n_faces(); ++f)
    dphi = std::max(dphi, std::abs(0.4 * a.flow->phi[f] - b.flow->phi[f])),
    phimax = std::max(phimax, std::abs(a.flow->phi[f]));
  // alpha uniform cancels from every term: the interstitial velocity is unchanged and the
  // (superficial) flux scales with alpha, to the linear solvers' tolerance.
  EXPECT_LT(du, 1e-9 * umax);
  EXPECT_LT(dphi, 1e-9 * phimax);
}
