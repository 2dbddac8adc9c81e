#pragma once
// The wall treatment shared by the turbulence models (k_epsilon, realizable_k_epsilon, k_omega_sst;
// the physics and the sources are in the header comment of turbulence.hpp):
//  * Spalding's (1961) all-y+ law of the wall, with the roughness factor f_r = exp(kappa dB) on the
//    exponential of its tail, solved for u_tau from the tangential slip of the wall cell;
//  * the Cebeci-Bradshaw (1977) roughness function dB(k_s+), with k_s+ from the law's own u_tau (a
//    fixed point);
//  * per wall face: u_tau, f_r, du+/dy+ at the cell centre, the wall-face nu_t that makes
//    nu_eff U_t / y = u_tau^2, and the wall-cell production tau_turb dU/dy.
// The models add their own wall-cell value of the dissipation variable (epsilon or omega).
#include <string>
#include <utility>
#include <vector>

#include "erosim/cfd/simple.hpp"

namespace erosim::cfd {

/// u_tau from Spalding's law for tangential slip U_t at distance y (kinematic viscosity nu) with the
/// log-law constant E and the roughness factor fr (1 smooth).
///   y+ = u+ + (1/E)[fr exp(k u+) - 1 - k u+ - (k u+)^2/2 - (k u+)^3/6]            (origin_shift false)
///   y+ + d0+ = the same,  d0+ = (fr - 1)/E                                          (origin_shift true)
/// The first has no solution with y+ < d0+ (a cell centre inside the roughness: y < z0 = C_s k_s/E
/// fully rough) and is what k_epsilon uses (wall cells above the roughness). The second measures the
/// log law from a virtual origin d0 below the wall, so u = 0 at the wall for any roughness and the
/// fully rough profile is u+ = ln((y + z0)/z0)/kappa (the atmospheric-surface-layer form); it is the
/// law of the k_omega_sst, whose wall-cell omega uses the same d0. Identical for smooth walls.
double spalding_u_tau(double U_t, double y, double nu, double kappa, double E, double fr = 1.0,
                      bool origin_shift = false);
/// The roughness factor f_r = exp(kappa dB) of the log law for k_s+ and C_s (Cebeci & Bradshaw 1977).
double roughness_factor(double ks_plus, double Cs);
/// du+/dy+ of Spalding's profile at u+ (1 in the sublayer, 1/(kappa y+) in the log layer).
double spalding_dudy_plus(double u_plus, double kappa, double E, double fr = 1.0);

struct WallLawConstants {
  double kappa = 0.41;
  double E = 9.8;
  double roughness_height = 0.0;      ///< k_s (m)
  double roughness_constant = 0.327;  ///< C_s
  bool origin_shift = false;          ///< see spalding_u_tau
  /// k_s of named wall patches (m), overriding roughness_height there: the soil of an erosion test
  /// is rough while the steel or acrylic walls around it are smooth (dissertation §3.2, RH sweeps).
  std::vector<std::pair<std::string, double>> patch_roughness;
  /// k_s of the patch named `patch`.
  double roughness_of(const std::string& patch) const;
};

/// The law of the wall evaluated on one wall face.
struct WallFaceLaw {
  label face = 0, cell = 0;  ///< boundary face and its owner (the wall cell)
  double y = 0;              ///< wall-normal distance of the cell centre, 1/delta_coeff
  double U_t = 0;            ///< tangential slip of the cell velocity relative to the wall
  double u_tau = 0;          ///< friction velocity
  double f_r = 1;            ///< roughness factor exp(kappa dB)
  double ks_plus = 0;        ///< u_tau k_s / nu
  double dudy_plus = 1;      ///< du+/dy+ at the cell centre
  double nu_t_wall = 0;      ///< wall-face nu_t: max(0, u_tau^2 y / U_t - nu)
  double G = 0;              ///< wall-cell production tau_w (1 - du+/dy+) dU/dy
};

/// Evaluate the law on every wall face of the flow's mesh (in face order).
std::vector<WallFaceLaw> evaluate_wall_law(const IncompressibleFlow& flow, const WallLawConstants& c);

}  // namespace erosim::cfd
