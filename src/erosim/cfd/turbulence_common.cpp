#include "erosim/cfd/turbulence_common.hpp"

#include <algorithm>

namespace erosim::cfd::turbulence_detail {

void set_value(FvMatrix<double>& M, label cell, double value) {
  const Mesh& m = M.fv().mesh();
  const label ni = M.fv().n_internal();
  for (label f : m.cell_faces(cell)) {
    if (f >= ni) continue;
    const label P = m.owner()[f], N = m.neighbour()[f];
    if (P == cell) {
      M.source[N] -= M.lower[f] * value;  // row N, column P
    } else {
      M.source[P] -= M.upper[f] * value;  // row P, column N
    }
    M.upper[f] = 0, M.lower[f] = 0;
  }
  M.source[cell] = M.diag_of(cell, 0) * value;
}

void bound(ScalarField& psi, double lo) {
  const Mesh& m = psi.fv().mesh();
  const label ni = psi.fv().n_internal();
  std::vector<double> out = psi.cells;
  for (label c = 0; c < psi.fv().n_cells(); ++c) {
    if (psi.cells[c] > 0) {
      out[c] = std::max(psi.cells[c], lo);
      continue;
    }
    double s = 0;
    int n = 0;
    for (label f : m.cell_faces(c)) {
      if (f >= ni) continue;
      const label o = m.owner()[f] == c ? m.neighbour()[f] : m.owner()[f];
      s += std::max(psi.cells[o], lo), ++n;
    }
    out[c] = std::max(n > 0 ? s / n : lo, lo);
  }
  psi.cells = std::move(out);
  psi.correct_boundary();
}

StrainInvariants strain_invariants(const std::array<std::vector<Vec3>, 3>& g) {
  const std::size_t nc = g[0].size();
  StrainInvariants r{std::vector<double>(nc), std::vector<double>(nc), std::vector<double>(nc)};
  for (std::size_t c = 0; c < nc; ++c) {
    double S[3][3], s2 = 0, o2 = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        // d u_i / d x_j = g[i][c][j]
        S[i][j] = 0.5 * (g[i][c][j] + g[j][c][i]);
        const double w = 0.5 * (g[i][c][j] - g[j][c][i]);
        s2 += S[i][j] * S[i][j], o2 += w * w;
      }
    const double tr = (S[0][0] + S[1][1] + S[2][2]) / 3;
    for (int i = 0; i < 3; ++i) S[i][i] -= tr;
    double sss = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) sss += S[i][j] * S[j][k] * S[k][i];
    r.S2[c] = s2, r.O2[c] = o2, r.SSS[c] = sss;
  }
  return r;
}

std::vector<char> wall_cells(const FvMesh& fv) {
  std::vector<char> w(fv.n_cells(), 0);
  for (label f = fv.n_internal(); f < fv.n_faces(); ++f)
    if (fv.type(f) == PatchType::wall) w[fv.mesh().owner()[f]] = 1;
  return w;
}

}  // namespace erosim::cfd::turbulence_detail
