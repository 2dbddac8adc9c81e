// The realizable k-epsilon and the k-omega SST: closed-form pieces (realizable C_mu, the rough-wall
// omega) and fully developed turbulent pipe and channel flow against Colebrook and the DNS of Moser,
// Kim & Mansour (1999). Longer sweeps: validation_turbulence_models.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "flow_cases.hpp"

using namespace erosim::cfd;
using erosim::cfd::testing::colebrook;
using erosim::cfd::testing::turbulent_channel;
using erosim::cfd::testing::turbulent_pipe_model_at;

TEST(TurbulenceRegistry, AllModelsOfSpec) {
  const auto& r = turbulence_models();
  for (const char* n : {"laminar", "k_epsilon", "realizable_k_epsilon", "k_omega_sst"}) {
    ASSERT_NE(r.find(n), nullptr) << n;
  }
  EXPECT_NE(r.unknown_message("k_omega").find("k_omega_sst"), std::string::npos);
}

// Shih et al. (1995): with zero strain C_mu = 1/A0 = 0.25; in simple shear (W = 0, A_s = sqrt(6)
// cos(pi/6) = 3/sqrt(2), U* = dU/dy) C_mu = 1/(A0 + 3/sqrt(2) (dU/dy) k/eps). In the equilibrium log
// layer (dU/dy) k/eps = 1/sqrt(0.09) = 3.33 and C_mu = 0.0906, the standard model's 0.09.
TEST(RealizableKEpsilon, CmuClosedForms) {
  EXPECT_DOUBLE_EQ(RealizableKEpsilon::realizable_cmu(0, 0, 0, 1.0), 0.25);
  const double s = 2.0;  // dU/dy: S_12 = s/2 -> S_ij S_ij = s^2/2, W_ij W_ij = s^2/2
  const double ke = 1.0 / (s * std::sqrt(0.09));
  EXPECT_NEAR(RealizableKEpsilon::realizable_cmu(s * s / 2, s * s / 2, 0, ke),
              1.0 / (4.0 + 3.0 / std::sqrt(2.0) / std::sqrt(0.09)), 1e-12);
  EXPECT_NEAR(RealizableKEpsilon::realizable_cmu(s * s / 2, s * s / 2, 0, ke), 0.09, 0.001);
  // Axisymmetric strain, W = 1/sqrt(6) (S = diag(2, -1, -1) a): phi = 0, A_s = sqrt(6).
  const double a = 0.5, S2 = 6 * a * a, SSS = 6 * a * a * a;
  EXPECT_NEAR(RealizableKEpsilon::realizable_cmu(S2, 0, SSS, 1.0),
              1.0 / (4.0 + std::sqrt(6.0) * std::sqrt(S2)), 1e-12);
}

// The wall-cell omega: smooth walls reduce to OpenFOAM's omegaWallFunction limits, the viscous
// 6 nu/(beta1 y^2) deep in the sublayer and the log-law u_tau/(sqrt(C_mu) kappa y) far out; rough walls
// take Wilcox's (1988) omega_w = u_tau^2 S_R/nu at the wall.
TEST(KOmegaSSTWall, OmegaLimits) {
  const double nu = 1e-6, ut = 0.05, kap = 0.41, E = 9.8;
  const double y1 = 0.01 * nu / ut;  // y+ 0.01
  EXPECT_NEAR(KOmegaSST::wall_omega(y1, ut, nu, kap, E, 1.0, 0.0) / (6 * nu / (0.075 * y1 * y1)), 1.0, 1e-3);
  const double y2 = 1000 * nu / ut;  // y+ 1000: viscous part 80/1e6 of the log part
  EXPECT_NEAR(KOmegaSST::wall_omega(y2, ut, nu, kap, E, 1.0, 0.0) / (ut / (0.3 * kap * y2)), 1.0, 1e-3);
  // Wilcox's S_R: continuous at k_s+ = 25.
  EXPECT_DOUBLE_EQ(KOmegaSST::wilcox_SR(25.0), 4.0);
  EXPECT_DOUBLE_EQ(KOmegaSST::wilcox_SR(10.0), 25.0);
  EXPECT_DOUBLE_EQ(KOmegaSST::wilcox_SR(200.0), 0.5);
  // Rough wall, fully rough k_s+ = 200 (f_r from the roughness function), y -> 0: the viscous branch
  // is Wilcox's omega_w (0.5 u_tau^2/nu), the log branch u_tau/(sqrt(C_mu) kappa d0), d0+ = (f_r-1)/E.
  const double ksp = 200, fr = roughness_factor(ksp, 0.327), y0 = 1e-6 * nu / ut;
  const double w_vis = 0.5 * ut * ut / nu, w_log = ut / (0.3 * kap * nu * (fr - 1) / (E * ut));
  EXPECT_NEAR(KOmegaSST::wall_omega(y0, ut, nu, kap, E, fr, ksp) / std::hypot(w_vis, w_log), 1.0, 1e-4);
}

namespace {
SimpleControls pipe_controls() {
  return erosim::cfd::testing::developed_flow_controls(4000);
}

void pipe_case(const char* model, double re, double rr, int ny, double grading, double y_plus_lo,
               double y_plus_hi) {
  const auto r = turbulent_pipe_model_at(model, re, rr, ny, pipe_controls(), {}, {}, grading);
  const double fc = colebrook(r.reynolds, rr);
  std::printf(
      "%s pipe Re %.3g k_s/D %.0e ny %d grading %g: f %.5f (force %.5f) Colebrook %.5f dev %+.2f %% "
      "y+ %.2f it %d\n",
      model, r.reynolds, rr, ny, grading, r.friction, r.friction_force, fc, 100 * (r.friction / fc - 1),
      r.y_plus, r.iterations);
  EXPECT_TRUE(r.converged);
  // Colebrook's formula matches the pipe data (Nikuradse, Moody) to a few per cent; 5 % is the
  // issue's tolerance. The wall treatment's shear balances the pressure drop to 1 %.
  EXPECT_NEAR(r.friction / fc, 1.0, 0.05);
  EXPECT_NEAR(r.friction / r.friction_force, 1.0, 0.01);
  EXPECT_GT(r.y_plus, y_plus_lo);
  EXPECT_LT(r.y_plus, y_plus_hi);
}
}  // namespace

// Realizable k-epsilon: the lower log layer at Re 3e4 (y+ 40). At Re >= 1e5 the model comes out 5-8 %
// below Colebrook on these meshes (docs/validation.md §7, validation_turbulence_models.cpp): that is
// recorded there, not asserted here.
TEST(RealizableKEpsilonPipe, SmoothLowReynolds) {
  pipe_case("realizable_k_epsilon", 3e4, 0, 10, 1, 30, 60);
}
// SST: wall cell in the log layer (smooth, and rough in the transitional k_s+ ~ 70 and fully rough
// k_s+ ~ 470 ranges of the roughness function), and wall-resolved with the first cell at y+ ~ 0.4.
TEST(KOmegaSSTPipe, SmoothLogLayer) {
  pipe_case("k_omega_sst", 1e5, 0, 20, 1, 30, 100);
}
TEST(KOmegaSSTPipe, RoughTransitional) {
  pipe_case("k_omega_sst", 1e5, 1e-2, 16, 1, 30, 300);
}
TEST(KOmegaSSTPipe, RoughFullyRough) {
  pipe_case("k_omega_sst", 1e5, 5e-2, 8, 1, 100, 500);
}
TEST(KOmegaSSTPipe, WallResolved) {
  pipe_case("k_omega_sst", 1e5, 0, 80, 0.005, 0.2, 1);
}

// Plane channel at Re_tau = 590 against the DNS of Moser, Kim & Mansour (1999): Re_tau = 587, bulk
// Reynolds number 2 h U_b/nu ~ 21 950, so U_b+ = 18.7 and C_f = 2/U_b+^2 = 5.72e-3. The issue's
// tolerance: U_b and C_f within 5 %. Wall-resolved, first cell at y+ ~ 0.4 (60 cells graded 50:1).
TEST(TurbulentChannel, MoserKimMansour590) {
  const double ub_dns = 18.7, cf_dns = 2 / (ub_dns * ub_dns);
  for (const char* model : {"k_epsilon", "realizable_k_epsilon", "k_omega_sst"}) {
    const auto r = turbulent_channel(model, 590, 60, pipe_controls(), {}, 0.02);
    std::printf(
        "%s channel Re_tau 590: U_b+ %.3f (DNS %.1f, %+.2f %%)  C_f %.4e (%+.2f %%)  y+ %.2f  it %d\n", model,
        r.ub_plus, ub_dns, 100 * (r.ub_plus / ub_dns - 1), r.cf, 100 * (r.cf / cf_dns - 1), r.y_plus,
        r.iterations);
    EXPECT_TRUE(r.converged) << model;
    EXPECT_NEAR(r.ub_plus / ub_dns, 1.0, 0.05) << model;
    EXPECT_NEAR(r.cf / cf_dns, 1.0, 0.05) << model;
    EXPECT_NEAR(r.cf / r.cf_force, 1.0, 0.01) << model;  // wall treatment's shear = force balance
    EXPECT_LT(r.y_plus, 1.0);
  }
}
