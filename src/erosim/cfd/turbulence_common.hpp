#pragma once
// Pieces shared by the turbulence models' equations (internal to src/erosim/cfd/turbulence*.cpp).
#include <array>
#include <vector>

#include "erosim/cfd/operators.hpp"

namespace erosim::cfd::turbulence_detail {

/// Fix psi in `cell` to `value` (OpenFOAM fvMatrix::setValues): the row becomes diag psi = diag
/// value and the column's coefficients move to the neighbours' sources.
void set_value(FvMatrix<double>& M, label cell, double value);

/// OpenFOAM bound(): a non-positive value is replaced by the mean of its neighbours (bounded below
/// by lo), any value below lo is raised to lo. Replacing by lo alone would make nu_t = C_mu k^2/eps
/// (or k/omega) explode where the dissipation variable undershoots.
void bound(ScalarField& psi, double lo);

/// Velocity-gradient invariants per cell, g[j][c][i] = d u_j / d x_i (fvc::grad of a vector):
///   S2 = S_ij S_ij (S = symm grad U), O2 = W_ij W_ij (W = skew grad U),
///   SSS = S_ij S_jk S_ki of the deviatoric S (realizable C_mu).
struct StrainInvariants {
  std::vector<double> S2, O2, SSS;
};
StrainInvariants strain_invariants(const std::array<std::vector<Vec3>, 3>& g);

/// Mark the cells that own a wall face.
std::vector<char> wall_cells(const FvMesh& fv);

}  // namespace erosim::cfd::turbulence_detail
