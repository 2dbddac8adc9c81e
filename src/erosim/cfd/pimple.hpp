#pragma once
// Transient incompressible flow by PIMPLE (OpenFOAM pimpleFoam: outer SIMPLE-like correctors with
// relaxation around PISO pressure correctors, Issa 1986), as IncompressibleFlow::step():
//
//   for each outer corrector (the last one "final": no relaxation, final solver tolerance)
//     UEqn = ddt(alpha U) + div(phi U) - div(alpha nu_eff grad U) - div(alpha nu_eff dev2(T(grad U)))
//            + Sp(momentum_sp) U - momentum_su,              UEqn.relax(alpha_u)
//     momentum predictor: solve UEqn == -alpha grad p
//     for each PISO corrector
//       rAU = 1/A, HbyA = H/A
//       phiHbyA = alpha_f (HbyA_f . S) + alpha_f rAU_f ddtCorr        (Rhie-Chow, time consistent)
//       for each non-orthogonal corrector
//         div(alpha_f^2 rAU_f grad p) = div(phiHbyA) + ddt(alpha)
//       phi = phiHbyA - alpha_f^2 rAU_f |S| snGrad p,  p relaxed by alpha_p (not on the final)
//       U = HbyA - rAU alpha grad p
//     turbulence correct() on the final outer corrector (OpenFOAM turbOnFinalIterOnly)
//
// Time derivative: Euler implicit (first order) or backward (second order, three levels with
// variable-step coefficients as OpenFOAM backwardDdtScheme; the first step is Euler):
//   ddt(psi) = (c psi - c0 psi^n + c00 psi^{n-1}) / dt, c = 1 + dt/(dt+dt0),
//   c00 = dt^2 / (dt0 (dt + dt0)), c0 = c + c00.
// ddtCorr (OpenFOAM ddtCorr with ddtCouplingCoeff = 1 - min(|phi^n - U^n_f . S| / |phi^n|, 1)) makes
// the face flux of a converged step independent of the time step.
//
// Time step: fixed (PimpleControls::dt) or from the Courant number (OpenFOAM setDeltaT:
// dt_new = min(dt * min(Co_max/Co, 1 + 0.1 Co_max/Co, 1.2), max_dt)).
//
// CFD-DEM (volume-averaged equations, "model A"/set II of Zhou et al. 2010 with the pressure
// gradient multiplied by alpha): IncompressibleFlow::alpha (fluid fraction, null = 1),
// momentum_sp / momentum_su (semi-implicit particle forces), see simple.hpp. The solved velocity
// is the interstitial one; phi is the superficial flux. alpha uniform in space and time cancels
// from every equation (tests/cfd/test_pimple.cpp checks it).
#include <vector>

#include "erosim/cfd/simple.hpp"

namespace erosim::cfd {

enum class TimeScheme { euler, backward };

struct PimpleControls {
  double dt = 1e-3;               ///< time step (s); with adjust_time_step the first one
  bool adjust_time_step = false;  ///< dt from max_courant (OpenFOAM adjustTimeStep)
  double max_courant = 1.0;
  double max_dt = 1e300;
  TimeScheme time_scheme = TimeScheme::euler;
  int outer_correctors = 1;  ///< nOuterCorrectors (1 = PISO)
  int correctors = 2;        ///< nCorrectors: pressure corrections per outer corrector
  int non_orthogonal_correctors = 0;
  bool momentum_predictor = true;
  /// PIMPLEC (OpenFOAM `consistent yes`): 1/(A - H1) instead of 1/A in the pressure equation.
  /// Not verified: on the channel start-up at diffusion numbers nu dt/dy^2 ~ 5 it diverged like plain
  /// PISO; there use outer correctors with alpha_u 0.7 / alpha_p 0.3 and outer_tolerance
  /// (docs/validation.md "Transient solver").
  bool consistent = false;
  double alpha_u = 1.0;  ///< relaxation of U on the non-final outer correctors
  double alpha_p = 1.0;  ///< relaxation of p on the non-final outer correctors
  /// Leave the outer loop early (the next corrector becomes the final one) when every initial
  /// residual of an outer corrector is below this (OpenFOAM residualControl); 0: always all.
  double outer_tolerance = 0.0;
  Convection convection = Convection::linear_upwind;
  Gradient gradient = Gradient::gauss;
  bool transposed_stress = true;  ///< with a turbulence model, as in SimpleControls
  bool ddt_correction = true;
  SolverControls u_solver{"pbicgstab", "diagonal", 1e-10, 0.0, 500};
  SolverControls p_solver{"pcg", "gamg", 1e-9, 0.01, 2000};
  SolverControls p_final_solver{"pcg", "gamg", 1e-9, 0.0, 2000};  ///< last corrector of the final outer
};

struct PimpleStepResult {
  double time = 0;     ///< at the end of the step (s)
  double dt = 0;       ///< the step taken (s)
  double courant = 0;  ///< largest cell Courant number of the step
  int outer_iterations = 0;
  ResidualRecord first;  ///< initial residuals of the first outer corrector
  ResidualRecord last;   ///< of the last one
};

struct TransientResult {
  int steps = 0;
  double time = 0;
  std::vector<PimpleStepResult> history;
};

}  // namespace erosim::cfd
