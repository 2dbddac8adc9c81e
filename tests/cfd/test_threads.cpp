// The flow solver gives bitwise the same result on one and on two threads (docs/validation.md §7
// "Solver speed": a thread-dependent block count once made the JET's SIMPLEC take another path on
// two threads and diverge). The linear solvers cut the rows into blocks by the row count alone; the
// components of the momentum equation are solved on separate threads from 4096 cells.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "erosim/cfd/linear_solver.hpp"
#include "erosim/cfd/simple.hpp"
#include "flow_cases.hpp"

using namespace erosim::cfd;

namespace {

// n x n five-point convection-diffusion matrix (upwind convection `peclet` along x, cells of
// aspect ratio `aspect`), a Dirichlet column at the left.
SparseMatrix grid(int n, double aspect, double peclet) {
  std::vector<Eigen::Triplet<double, int>> t;
  const double ay = aspect * aspect;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int r = j * n + i;
      double d = i == 0 ? 2.0 : 0.0;
      auto link = [&](int ii, int jj, double a) {
        if (ii < 0 || jj < 0 || ii >= n || jj >= n) return;
        t.emplace_back(r, jj * n + ii, -a);
        d += a;
      };
      link(i - 1, j, 1.0 + peclet);
      link(i + 1, j, 1.0);
      link(i, j - 1, ay);
      link(i, j + 1, ay);
      t.emplace_back(r, r, d);
    }
  SparseMatrix A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// Runs f with `threads` OpenMP threads and restores the previous count.
template <class F>
auto with_threads(int threads, F&& f) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  auto r = f();
  omp_set_num_threads(before);
  return r;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

// 200 x 200 = 40 000 rows: above the 32 768 rows from which the solvers cut the rows into blocks
// (two here) and thread them.
TEST(Threads, LinearSolversGiveTheSameBitsOnOneAndTwoThreads) {
  struct Case {
    const char* method;
    const char* precond;
    double peclet;
  };
  for (const Case& k : {Case{"pbicgstab", "dilu", 2.0}, Case{"pbicgstab", "diagonal", 2.0},
                        Case{"pcg", "dic", 0.0}, Case{"pcg", "gamg", 0.0}}) {
    const SparseMatrix A = grid(200, 3.0, k.peclet);
    const int N = static_cast<int>(A.rows());
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(N, -1.0, 2.0);
    auto run = [&] {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(N);
      make_linear_solver(SolverControls{k.method, k.precond, 1e-12, 0.0, 8})->solve(A, b, x);
      return std::vector<double>(x.data(), x.data() + N);
    };
    const auto one = with_threads(1, run), two = with_threads(2, run);
    EXPECT_TRUE(same_bits(one, two)) << k.method << " + " << k.precond;
  }
}

// SIMPLE iterations of a laminar pipe on 96 x 48 = 4608 cells (momentum components solved on two
// threads) give the same U, p and phi bits on one and two threads.
TEST(Threads, SimpleIterationsGiveTheSameBitsOnOneAndTwoThreads) {
  const erosim::mesh::Mesh m =
      erosim::cfd::testing::duct_section(0.2, 0.01, 96, 48, true).wedge(5.0 * std::numbers::pi / 180);
  auto run = [&] {
    FvMesh fv(m);
    IncompressibleFlow flow(fv, 1e-3);
    flow.set_velocity_inlet("inlet", Vec3{0.5, 0, 0});
    flow.set_pressure_outlet("outlet", 0.0);
    SimpleControls c;
    c.max_iterations = 5;
    c.tolerance = 0;
    flow.solve_steady(c);
    std::vector<double> out(flow.phi);
    for (const Vec3& u : flow.U.cells) out.insert(out.end(), {u.x, u.y, u.z});
    out.insert(out.end(), flow.p.cells.begin(), flow.p.cells.end());
    return out;
  };
  const auto one = with_threads(1, run), two = with_threads(2, run);
  ASSERT_GT(m.n_cells(), 4096);
  EXPECT_TRUE(same_bits(one, two));
}
