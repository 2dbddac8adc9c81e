// Realizable k-epsilon (Shih, Liou, Shabbir, Yang & Zhu 1995, Comput. Fluids 24:227; written as
// OpenFOAM's realizableKE.C). The k equation, the wall treatment and the two-layer zone are those of
// KEpsilonBase (turbulence.cpp).
#include <algorithm>
#include <cmath>

#include "erosim/cfd/turbulence.hpp"

namespace erosim::cfd {

using turbulence_detail::StrainInvariants;

RealizableKEpsilon::RealizableKEpsilon(IncompressibleFlow& flow, const TurbulenceOptions& options)
    : KEpsilonBase(flow, options, sigma_k, sigma_eps) {
  update_nu_t();
}

// Shih et al. (1995) eqs. 14-17: C_mu = 1/(A0 + A_s U* k/eps), A_s = sqrt(6) cos(phi),
// phi = acos(sqrt(6) W)/3, W = S_ij S_jk S_ki / S~^3 (S~ = sqrt(S_ij S_ij)), U* = sqrt(S_ij S_ij +
// W_ij W_ij) (rotation of the frame not included: steady, inertial frame).
// Pure shear: W = 0, A_s = sqrt(6) cos(pi/6) = 2.12, U* = dU/dy, so C_mu = 0.09 where (dU/dy) k/eps =
// 3.35, the log layer's 1/sqrt(0.09) = 3.33.
double RealizableKEpsilon::realizable_cmu(double S2, double O2, double SSS, double k_over_eps) {
  const double Stilde3 = std::pow(S2, 1.5);
  const double W = Stilde3 > 1e-300 ? SSS / Stilde3 : 0.0;
  const double phi = std::acos(std::clamp(std::sqrt(6.0) * W, -1.0, 1.0)) / 3.0;
  const double As = std::sqrt(6.0) * std::cos(phi);
  const double Us = std::sqrt(S2 + O2);
  return 1.0 / (A0 + As * Us * k_over_eps);
}

void RealizableKEpsilon::cmu(const StrainInvariants& inv, std::vector<double>& c) const {
  for (std::size_t i = 0; i < c.size(); ++i)
    c[i] = realizable_cmu(inv.S2[i], inv.O2[i], inv.SSS[i], k.cells[i] / std::max(epsilon.cells[i], eps_min));
}

// Shih et al. (1995) eq. 12: D eps/Dt = ... + C1 S eps - C2 eps^2/(k + sqrt(nu eps)),
// S = sqrt(2 S_ij S_ij), C1 = max(0.43, eta/(eta + 5)), eta = S k/eps. The production term does not
// involve G: in the wall cells (eps fixed) the wall treatment's G enters only the k equation.
void RealizableKEpsilon::epsilon_sources(const StrainInvariants& inv, const std::vector<double>&,
                                         std::vector<double>& su, std::vector<double>& sp) const {
  const double nu = flow_->nu();
  for (std::size_t c = 0; c < su.size(); ++c) {
    const double kc = std::max(k.cells[c], k_min), ec = std::max(epsilon.cells[c], eps_min);
    const double S = std::sqrt(2.0 * inv.S2[c]);
    const double eta = S * kc / ec;
    const double C1 = std::max(0.43, eta / (eta + 5.0));
    su[c] = C1 * S * ec;
    sp[c] = C2 * ec / (kc + std::sqrt(nu * ec));
  }
}

}  // namespace erosim::cfd
