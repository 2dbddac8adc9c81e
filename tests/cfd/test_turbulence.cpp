// Turbulence models: the registry, the wall-function pieces against their closed forms, and the
// standard k-epsilon with the all-y+ wall function on fully developed turbulent pipe flow against
// Colebrook's friction factor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flow_cases.hpp"

using namespace erosim::cfd;
using erosim::cfd::testing::colebrook;
using erosim::cfd::testing::turbulent_pipe;

TEST(TurbulenceRegistry, NamesOfSpec) {
  const auto& r = turbulence_models();
  EXPECT_NE(r.find("laminar"), nullptr);
  EXPECT_NE(r.find("k_epsilon"), nullptr);
  EXPECT_EQ(r.find("k_epsilonn"), nullptr);
  EXPECT_NE(r.unknown_message("k_epsilonn").find("did you mean 'k_epsilon'"), std::string::npos);
}

TEST(WallFunction, SpaldingLimits) {
  const double nu = 1e-6, kappa = 0.41, E = 9.8;
  // Viscous sublayer: u+ = y+ -> u_tau^2 = nu U / y (to the size of the cubic-order tail, ~1e-3 at y+ 1).
  {
    const double ut = 0.05, y = 0.5 * nu / ut, U = ut * 0.5;  // y+ = 0.5
    EXPECT_NEAR(spalding_u_tau(U, y, nu, kappa, E), ut, 1e-3 * ut);
  }
  // Log layer (y+ = 500): u+ = ln(E y+)/kappa within the tail's e^{-kappa u+}-sized remainder.
  {
    const double ut = 0.05, yp = 500, y = yp * nu / ut, U = ut * std::log(E * yp) / kappa;
    EXPECT_NEAR(spalding_u_tau(U, y, nu, kappa, E), ut, 5e-3 * ut);
  }
}

TEST(WallFunction, RoughnessFunctionRegimes) {
  EXPECT_EQ(roughness_factor(1.0, 0.5), 1.0);  // hydraulically smooth
  // Fully rough: dB = ln(1 + 0.5 k_s+)/kappa.
  EXPECT_DOUBLE_EQ(roughness_factor(200.0, 0.5), 101.0);
  EXPECT_DOUBLE_EQ(roughness_factor(200.0, 0.327), 1.0 + 0.327 * 200.0);
  // Continuous at both ends of the transitional range (Cebeci-Bradshaw).
  EXPECT_NEAR(roughness_factor(2.2501, 0.5), 1.0, 1e-3);
  EXPECT_NEAR(roughness_factor(89.999, 0.5), 1.0 + 0.5 * 90, 0.5);
}

namespace {
SimpleControls pipe_controls() {
  return erosim::cfd::testing::developed_flow_controls(4000);
}
}  // namespace

// Re ~ 1e5, first cell centre in the log layer (y+ ~ 60). Colebrook's formula itself matches the
// pipe data (Nikuradse, Moody) to a few per cent; 5 % is the tolerance.
TEST(KEpsilonPipe, SmoothFrictionFactorAgainstColebrook) {
  const double R = 0.5, nu = 1e-5, G = 9e-3;  // u_tau^2 = G R / 2 -> Re ~ 1e5
  const auto r = turbulent_pipe(R, G, nu, 20, TurbulenceOptions{}, pipe_controls(), 1.0);
  const double fc = colebrook(r.reynolds, 0.0);
  std::printf(
      "smooth pipe: Re %.4g  f %.5f (force balance %.5f)  Colebrook %.5f  dev %+.2f %%  y+ %.1f  it %d  "
      "Uc/Ub %.3f  "
      "k_w/k_eq %.3f  nut_max/(u_tau R) %.4f\n",
      r.reynolds, r.friction, r.friction_force, fc, 100 * (r.friction / fc - 1), r.y_plus, r.iterations,
      r.centre_ratio, r.k_wall_ratio, r.nu_t_max);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.friction / fc, 1.0, 0.05);
  // The wall treatment's shear balances the pressure drop (discrete momentum balance).
  EXPECT_NEAR(r.friction / r.friction_force, 1.0, 0.01);
  EXPECT_GT(r.y_plus, 30);
  EXPECT_LT(r.y_plus, 100);
}

// k_s/D = 1e-2 at Re ~ 1e5: k_s+ ~ 70, the transitional range of the roughness function.
TEST(KEpsilonPipe, RoughFrictionFactorAgainstColebrook) {
  const double rr = 1e-2;
  const auto r = erosim::cfd::testing::turbulent_pipe_at(1e5, rr, 16, pipe_controls());
  const double fc = colebrook(r.reynolds, rr);
  std::printf(
      "rough pipe k_s/D %.0e: Re %.4g  f %.5f (force balance %.5f)  Colebrook %.5f  dev %+.2f %%  y+ %.1f  "
      "it %d\n",
      rr, r.reynolds, r.friction, r.friction_force, fc, 100 * (r.friction / fc - 1), r.y_plus, r.iterations);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.friction / fc, 1.0, 0.05);
  EXPECT_NEAR(r.friction / r.friction_force, 1.0, 0.01);
}

// Wall-resolved: first cell at y+ ~ 1.5 (60 cells graded 50:1 towards the wall). Spalding's law is
// linear there and the two-layer zone carries the viscous and buffer layers; same reference and
// tolerance as above.
TEST(KEpsilonPipe, WallResolvedFrictionFactorAgainstColebrook) {
  const auto r = erosim::cfd::testing::turbulent_pipe_at(1e5, 0.0, 60, pipe_controls(), {}, {}, 0.02);
  const double fc = colebrook(r.reynolds, 0.0);
  std::printf("wall-resolved pipe: Re %.4g  f %.5f  Colebrook %.5f  dev %+.2f %%  y+ %.2f  it %d\n",
              r.reynolds, r.friction, fc, 100 * (r.friction / fc - 1), r.y_plus, r.iterations);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.friction / fc, 1.0, 0.05);
  EXPECT_LT(r.y_plus, 3);
}
