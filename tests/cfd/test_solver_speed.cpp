// The linear solvers (PCG + DIC/diagonal, PBiCGStab + DILU/diagonal) against a direct solve on
// finite-volume-like matrices: a symmetric anisotropic 2D Laplacian (the pressure equation on
// stretched cells) and a non-symmetric convection-diffusion matrix (momentum); and the
// determinism of the threaded reductions (same thread count, same bits).
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/SparseLU>
#include <cmath>
#include <vector>

#include "erosim/cfd/linear_solver.hpp"
#include "erosim/cfd/operators.hpp"
#include "erosim/cfd/simple.hpp"
#include "flow_cases.hpp"

using namespace erosim::cfd;

namespace {

// n x n grid, 5-point stencil; x spacing 1, y spacing 1/aspect (stretched cells); convection
// `peclet` (upwind) along x; a Dirichlet row pin at the left column keeps it non-singular.
SparseMatrix grid_matrix(int n, double aspect, double peclet) {
  std::vector<Eigen::Triplet<double, int>> t;
  auto id = [n](int i, int j) { return j * n + i; };
  const double ax = 1.0, ay = aspect * aspect;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int r = id(i, j);
      double d = 0;
      auto link = [&](int ii, int jj, double a) {
        if (ii < 0 || jj < 0 || ii >= n || jj >= n) return;
        t.emplace_back(r, id(ii, jj), -a);
        d += a;
      };
      link(i - 1, j, ax + peclet);
      link(i + 1, j, ax);
      link(i, j - 1, ay);
      link(i, j + 1, ay);
      if (i == 0) d += 2 * ax;  // Dirichlet wall at the left
      t.emplace_back(r, r, d + peclet * (i == 0 ? 1.0 : 0.0));
    }
  SparseMatrix A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

double solve_error(const SparseMatrix& A, const std::string& method, const std::string& precond,
                   SolverPerformance* out = nullptr) {
  const int N = static_cast<int>(A.rows());
  Eigen::VectorXd xe(N);
  for (int i = 0; i < N; ++i) xe[i] = std::sin(0.37 * i) + 0.01 * i;
  const Eigen::VectorXd b = A * xe;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(N);
  SolverControls c{method, precond, 1e-13, 0.0, 20000};
  const auto perf = make_linear_solver(c)->solve(A, b, x);
  if (out) *out = perf;
  return (x - xe).lpNorm<Eigen::Infinity>() / xe.lpNorm<Eigen::Infinity>();
}

}  // namespace

TEST(LinearSolver, PcgDicSolvesAnisotropicLaplacian) {
  const SparseMatrix A = grid_matrix(60, 30.0, 0.0);
  SolverPerformance pd, pj, pa;
  // Tolerance 1e-13 on the normalised residual: the error is bounded by the condition number
  // (~1e6 for aspect 30) times that, so 1e-6 relative.
  EXPECT_LT(solve_error(A, "pcg", "dic", &pd), 1e-6);
  EXPECT_LT(solve_error(A, "pcg", "diagonal", &pj), 1e-6);
  EXPECT_LT(solve_error(A, "pcg", "gamg", &pa), 1e-6);
  EXPECT_TRUE(pd.converged);
  EXPECT_TRUE(pa.converged);
  // DIC must pay for itself: fewer iterations than Jacobi.
  EXPECT_LT(pd.iterations, pj.iterations);
  std::printf("pcg: GAMG %d iterations, DIC %d, diagonal %d\n", pa.iterations, pd.iterations, pj.iterations);
}

TEST(LinearSolver, BicgstabSolvesConvectionDiffusion) {
  const SparseMatrix A = grid_matrix(50, 3.0, 5.0);
  SolverPerformance pd, pj;
  EXPECT_LT(solve_error(A, "pbicgstab", "dilu", &pd), 1e-8);
  EXPECT_LT(solve_error(A, "pbicgstab", "diagonal", &pj), 1e-8);
  EXPECT_TRUE(pd.converged);
  EXPECT_LE(pd.iterations, pj.iterations);
  std::printf("pbicgstab: DILU %d iterations, diagonal %d\n", pd.iterations, pj.iterations);
}

TEST(LinearSolver, RelativeToleranceStopsEarly) {
  const SparseMatrix A = grid_matrix(40, 10.0, 0.0);
  const int N = static_cast<int>(A.rows());
  Eigen::VectorXd b = Eigen::VectorXd::Ones(N), x = Eigen::VectorXd::Zero(N);
  SolverControls c{"pcg", "dic", 1e-14, 0.1, 1000};
  // OpenFOAM normalises every residual of a solve by the factor of the initial guess.
  const double factor = norm_factor(A, b, x);
  const auto perf = make_linear_solver(c)->solve(A, b, x);
  EXPECT_LE(perf.final_residual, 0.1 * perf.initial_residual);
  // The recursively updated residual of CG equals the true one to round-off.
  EXPECT_NEAR(perf.final_residual, normalised_residual(A, b, x, factor), 1e-9 * perf.initial_residual);
}

TEST(LinearSolver, ThreadedResultIsReproducible) {
  const SparseMatrix A =
      grid_matrix(70, 5.0, 1.0);  // 4900 rows (one block; 1 vs 2 threads: test_threads.cpp)
  const int N = static_cast<int>(A.rows());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(N, -1.0, 2.0);
  auto run = [&] {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(N);
    SolverControls c{"pbicgstab", "dilu", 1e-10, 0.0, 10};
    make_linear_solver(c)->solve(A, b, x);
    return x;
  };
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);
  const Eigen::VectorXd x1 = run(), x2 = run();
  omp_set_num_threads(threads);
  EXPECT_EQ((x1 - x2).lpNorm<Eigen::Infinity>(), 0.0);  // bitwise: fixed-order reductions
}

// IncompressibleFlow::grad_U caches the Gauss gradient of U for the momentum equation and the
// turbulence model; it must equal a fresh fvc::grad(U) to the bit whenever U, its boundary values
// or the mesh changed (the cache is a speed-up only, docs/validation.md §7 "Solver speed").
TEST(GradientCache, EqualsFreshGradientAfterEveryChange) {
  Mesh m = erosim::cfd::testing::duct_section(1.0, 0.5, 8, 6, true).wedge(5.0 * std::numbers::pi / 180);
  FvMesh fv(m);
  IncompressibleFlow flow(fv, 1e-3);
  auto same = [&] {
    const auto fresh = fvc::grad(flow.U);
    const auto& cached = flow.grad_U();
    double diff = 0;
    for (int k = 0; k < 3; ++k)
      for (std::size_t c = 0; c < fresh[k].size(); ++c)
        diff = std::max(diff, norm(fresh[k][c] - cached[k][c]));
    return diff;
  };
  for (label c = 0; c < fv.n_cells(); ++c) {
    const Vec3 x = m.cell_centres()[c];
    flow.U.cells[c] = Vec3{x.x * x.y, x.y * x.y, 0};
  }
  flow.U.correct_boundary();
  EXPECT_EQ(same(), 0.0);
  flow.U.cells[3].x += 1.0;  // a cell value
  EXPECT_EQ(same(), 0.0);
  flow.set_velocity_inlet("inlet", Vec3{2, 0, 0});  // boundary values only
  EXPECT_EQ(same(), 0.0);
  std::vector<Vec3> pts = m.points();  // the mesh (scour morphing)
  for (Vec3& q : pts) q.y *= 1.0 + 0.1 * q.x;
  m.move_points(pts);
  fv.update();
  EXPECT_EQ(same(), 0.0);
}
