#pragma once
// The finite-volume equation of one field (OpenFOAM fvMatrix): in every cell P
//   (diag_P + diag_bc_P[c]) psi_P[c] + sum_N a_PN psi_N[c] = source_P[c]
// for each solved component c. The coefficients of the neighbours (upper: row owner, column
// neighbour; lower: row neighbour, column owner, one pair per internal face) and the scalar part of
// the diagonal are shared by all components; boundary conditions that differ per component
// (symmetry, wedge) add to diag_bc. Operators in operators.hpp build matrices; + and - combine
// them; `== s` moves an explicit source (per unit volume) to the right-hand side.
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "erosim/cfd/field.hpp"
#include "erosim/cfd/linear_solver.hpp"

namespace erosim::cfd {

template <class T>
class FvMatrix {
  Field<T>* psi_;

 public:
  explicit FvMatrix(Field<T>& psi)
      : psi_(&psi),
        diag(psi.fv().n_cells(), 0.0),
        diag_bc(psi.fv().n_cells(), Traits<T>::zero()),
        upper(psi.fv().n_internal(), 0.0),
        lower(psi.fv().n_internal(), 0.0),
        source(psi.fv().n_cells(), Traits<T>::zero()) {}

  Field<T>& psi() const { return *psi_; }
  const FvMesh& fv() const { return psi_->fv(); }

  FvMatrix& operator+=(const FvMatrix& o) {
    for (std::size_t i = 0; i < diag.size(); ++i)
      diag[i] += o.diag[i], diag_bc[i] += o.diag_bc[i], source[i] += o.source[i];
    for (std::size_t i = 0; i < upper.size(); ++i) upper[i] += o.upper[i], lower[i] += o.lower[i];
    return *this;
  }
  FvMatrix& operator-=(const FvMatrix& o) {
    for (std::size_t i = 0; i < diag.size(); ++i)
      diag[i] -= o.diag[i], diag_bc[i] -= o.diag_bc[i], source[i] -= o.source[i];
    for (std::size_t i = 0; i < upper.size(); ++i) upper[i] -= o.upper[i], lower[i] -= o.lower[i];
    return *this;
  }
  FvMatrix operator-() const {
    FvMatrix m(*psi_);
    m -= *this;
    return m;
  }
  /// Add the explicit source s (per unit volume) to the right-hand side: M == s.
  FvMatrix& operator==(const std::vector<T>& s) {
    const auto& V = fv().mesh().cell_volumes();
    for (std::size_t i = 0; i < source.size(); ++i) source[i] += V[i] * s[i];
    return *this;
  }

  /// Diagonal of component c.
  double diag_of(label c, int cmpt) const { return diag[c] + Traits<T>::get(diag_bc[c], cmpt); }
  /// Mean diagonal over the solved components (OpenFOAM fvMatrix::D with cmptAv(internalCoeffs)).
  double mean_diag(label c) const {
    double s = 0;
    int n = 0;
    for (int k = 0; k < Traits<T>::n; ++k)
      if (solved(k)) s += diag_of(c, k), ++n;
    return s / std::max(1, n);
  }
  bool solved(int cmpt) const { return Traits<T>::n == 1 || fv().directions()[cmpt]; }

  /// A = D / V (OpenFOAM fvMatrix::A).
  std::vector<double> A() const {
    std::vector<double> a(diag.size());
    const auto& V = fv().mesh().cell_volumes();
    for (std::size_t c = 0; c < a.size(); ++c) a[c] = mean_diag(static_cast<label>(c)) / V[c];
    return a;
  }
  /// H = (b - sum_N a_N psi_N - (D_c - D) psi_P) / V (OpenFOAM fvMatrix::H): psi = H / A at a
  /// converged solution.
  std::vector<T> H() const {
    const Mesh& m = fv().mesh();
    std::vector<T> h(source);
    const auto& x = psi_->cells;
    for (label f = 0; f < fv().n_internal(); ++f) {
      const label P = m.owner()[f], N = m.neighbour()[f];
      h[P] -= upper[f] * x[N];
      h[N] -= lower[f] * x[P];
    }
    for (std::size_t c = 0; c < h.size(); ++c) {
      const double D = mean_diag(static_cast<label>(c));
      for (int k = 0; k < Traits<T>::n; ++k) {
        double v =
            Traits<T>::get(h[c], k) - (diag_of(static_cast<label>(c), k) - D) * Traits<T>::get(x[c], k);
        if (!solved(k)) v = 0;
        Traits<T>::set(h[c], k, v / m.cell_volumes()[c]);
      }
    }
    return h;
  }
  /// H1 = -sum_N a_N / V (OpenFOAM fvMatrix::H1), for SIMPLEC.
  std::vector<double> H1() const {
    const Mesh& m = fv().mesh();
    std::vector<double> h(diag.size(), 0.0);
    for (label f = 0; f < fv().n_internal(); ++f)
      h[m.owner()[f]] -= upper[f], h[m.neighbour()[f]] -= lower[f];
    for (std::size_t c = 0; c < h.size(); ++c) h[c] /= m.cell_volumes()[c];
    return h;
  }

  /// Implicit under-relaxation (Patankar; OpenFOAM fvMatrix::relax): the diagonal is made at
  /// least as large as the sum of the neighbour magnitudes, divided by alpha, and the difference
  /// times the current psi goes to the source, so a converged solution is unchanged.
  void relax(double alpha) {
    if (alpha >= 1.0) return;
    const Mesh& m = fv().mesh();
    std::vector<double> sum_off(diag.size(), 0.0);
    for (label f = 0; f < fv().n_internal(); ++f)
      sum_off[m.owner()[f]] += std::abs(upper[f]), sum_off[m.neighbour()[f]] += std::abs(lower[f]);
    for (std::size_t c = 0; c < diag.size(); ++c)
      for (int k = 0; k < Traits<T>::n; ++k) {
        const double D = diag_of(static_cast<label>(c), k);
        const double Dr = std::max(std::abs(D), sum_off[c]) / alpha;
        Traits<T>::set(diag_bc[c], k, Traits<T>::get(diag_bc[c], k) + Dr - D);
        Traits<T>::set(source[c], k,
                       Traits<T>::get(source[c], k) + (Dr - D) * Traits<T>::get(psi_->cells[c], k));
      }
  }

  /// Fix the value in one cell (a pressure level without a fixed-value boundary; OpenFOAM
  /// fvMatrix::setReference).
  void set_reference(label cell, double value) {
    source[cell] += diag[cell] * value;
    diag[cell] += diag[cell];
  }

  /// Build the sparse matrix of component `cmpt`.
  void matrix(int cmpt, SparseMatrix& A) const {
    const FvMesh& f = fv();
    A = f.pattern();
    double* v = A.valuePtr();
    for (label c = 0; c < f.n_cells(); ++c) v[f.diag_pos(c)] = diag_of(c, cmpt);
    for (label i = 0; i < f.n_internal(); ++i) v[f.upper_pos(i)] = upper[i], v[f.lower_pos(i)] = lower[i];
  }

  /// Residual of the current psi (normalised as OpenFOAM does; the components of a vector by
  /// the largest normalisation factor among them), per component; 0 for unsolved ones.
  T residual() const {
    T r = Traits<T>::zero();
    LinearSolver::System S;
    double factor = 0;
    for (int k = 0; k < Traits<T>::n; ++k)
      if (solved(k)) fill(S, k, 1.0), factor = std::max(factor, norm_factor(S.A, S.b, S.x));
    for (int k = 0; k < Traits<T>::n; ++k)
      if (solved(k)) {
        fill(S, k, 1.0);
        Traits<T>::set(r, k, normalised_residual(S.A, S.b, S.x, factor));
      }
    return r;
  }

  /// Solve for psi (each solved component), then refresh its boundary values. Returns the
  /// performance of each component (unsolved components report zero). The components of a vector
  /// are independent systems: on meshes of `concurrent_cells` or more they are solved on separate
  /// threads, each with its own solver (solver.sibling(k)) and workspace. Each system's solve is
  /// the same sequence of operations either way, so the result does not depend on the threads.
  std::vector<SolverPerformance> solve(const LinearSolver& solver) {
    constexpr int nk = Traits<T>::n;
    std::vector<SolverPerformance> perf(nk);
    const label n = fv().n_cells();
    std::array<int, nk> ks{};
    int nsolve = 0;
    for (int k = 0; k < nk; ++k)
      if (solved(k))
        ks[static_cast<std::size_t>(nsolve++)] = k;
      else
        for (auto& v : psi_->cells) Traits<T>::set(v, k, 0.0);
    if (nsolve == 0) return perf;
    // Laplacians are negative definite in this sign convention: CG wants them positive. The
    // normalisation factor is invariant under the sign change (it is made of absolute values).
    const bool negate = n > 0 && diag_of(0, ks[0]) < 0;
    std::array<const LinearSolver*, nk> solvers{};
    std::array<LinearSolver::System*, nk> ws{};
    for (int j = 0; j < nsolve; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      solvers[jj] = &solver.sibling(j);
      ws[jj] = &solvers[jj]->system();
      fill(*ws[jj], ks[jj], negate ? -1.0 : 1.0);
    }
    // As many threads as components, but never more than the caller allows (omp_set_num_threads).
    const int threads = std::min(nsolve, omp_get_max_threads());
    const bool concurrent = threads > 1 && n >= concurrent_cells;
    // The components of a vector share the largest normalisation factor among them.
    std::array<double, nk> factors{};
    if (nk > 1) {
#pragma omp parallel for schedule(static, 1) num_threads(threads) if (concurrent)
      for (int j = 0; j < nsolve; ++j) {
        const auto jj = static_cast<std::size_t>(j);
        factors[jj] = norm_factor(ws[jj]->A, ws[jj]->b, ws[jj]->x);
      }
    }
    const double factor = *std::max_element(factors.begin(), factors.begin() + nsolve);
#pragma omp parallel for schedule(static, 1) num_threads(threads) if (concurrent)
    for (int j = 0; j < nsolve; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      perf[static_cast<std::size_t>(ks[jj])] = solvers[jj]->solve(ws[jj]->A, ws[jj]->b, ws[jj]->x, factor);
    }
    for (int j = 0; j < nsolve; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      for (label c = 0; c < n; ++c) Traits<T>::set(psi_->cells[c], ks[jj], ws[jj]->x[c]);
    }
    psi_->correct_boundary();
    return perf;
  }
  /// Cells from which the components of a vector are solved concurrently (below, one thread
  /// waking another costs more than half a small solve).
  static constexpr label concurrent_cells = 4096;

 private:
  // Component k of this equation, times `sign`, into S: the matrix (on the mesh pattern, copied only
  // when S was last used for another mesh), the right-hand side and the current psi as the start.
  void fill(LinearSolver::System& S, int k, double sign) const {
    const FvMesh& f = fv();
    const label n = f.n_cells();
    if (S.pattern_id != f.pattern_id()) {
      S.A = f.pattern();
      S.b.resize(n), S.x.resize(n);
      S.pattern_id = f.pattern_id();
    }
    double* v = S.A.valuePtr();
    for (label i = 0; i < f.n_internal(); ++i)
      v[f.upper_pos(i)] = sign * upper[i], v[f.lower_pos(i)] = sign * lower[i];
    const auto& x = psi_->cells;
    for (label c = 0; c < n; ++c) {
      v[f.diag_pos(c)] = sign * diag_of(c, k);
      S.b[c] = sign * Traits<T>::get(source[c], k);
      S.x[c] = Traits<T>::get(x[c], k);
    }
  }

 public:
  std::vector<double> diag;
  std::vector<T> diag_bc;
  std::vector<double> upper, lower;
  std::vector<T> source;
};

template <class T>
FvMatrix<T> operator+(FvMatrix<T> a, const FvMatrix<T>& b) {
  return a += b;
}
template <class T>
FvMatrix<T> operator-(FvMatrix<T> a, const FvMatrix<T>& b) {
  return a -= b;
}

}  // namespace erosim::cfd
