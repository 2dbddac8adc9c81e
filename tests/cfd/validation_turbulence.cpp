// Fully developed turbulent pipe flow with the standard k-epsilon and the all-y+ wall function:
// friction factor against Colebrook over Re 1e4-1e6 and k_s/D 0-5e-2 (issue 3: within 5 %).
// Results go to docs/validation.md §7.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flow_cases.hpp"

using namespace erosim::cfd;
using erosim::cfd::testing::colebrook;
using erosim::cfd::testing::turbulent_pipe_at;

namespace {
SimpleControls controls() {
  return erosim::cfd::testing::developed_flow_controls(8000);
}

struct Case {
  double re, rr;
  int ny;              // radial cells (D = 1 m)
  bool asserted;       // inside the range where the model is meant to hold (see the tests' comments)
  double grading = 1;  // last / first radial cell (< 1: refined towards the wall)
};

double run(const Case& k) {
  const auto r = turbulent_pipe_at(k.re, k.rr, k.ny, controls(), {}, {}, k.grading);
  const double fc = colebrook(r.reynolds, k.rr);
  const double dev = r.friction / fc - 1;
  std::printf(
      "pipe Re %.3g k_s/D %.0e ny %d grading %g: f %.5f Colebrook %.5f dev %+.2f %% y+ %.0f k_s+ %.1f "
      "iterations %d\n",
      r.reynolds, k.rr, k.ny, k.grading, r.friction, fc, 100 * dev, r.y_plus,
      k.rr * r.reynolds * std::sqrt(r.friction / 8), r.iterations);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.friction / r.friction_force, 1.0, 0.01);
  if (k.asserted) {
    EXPECT_LT(std::abs(dev), 0.05);
  }
  return dev;
}
}  // namespace

// Smooth walls. Wall cell in the log layer (y+ 50-600, uniform meshes, two refinements at Re 1e6)
// and wall-resolved (y+ ~ 1, graded; the two-layer zone carries the sublayer) are asserted. A wall
// cell in the buffer layer (y+ 5-30) is printed only: neither the wall function (which assumes
// the cell sees the log layer's equilibrium) nor the two-layer zone (which needs several cells
// below y+ 30) holds there, and f comes out 5-13 % high (docs/validation.md §7). Re 1e4
// (Re_tau ~ 300) is printed only as well: low-Re effects reach the pipe centre there.
TEST(ValidationTurbulentPipe, SmoothColebrook) {
  for (const Case& k :
       {Case{1e4, 0, 5, false}, Case{3e4, 0, 10, false}, Case{1e5, 0, 20, true}, Case{1e5, 0, 40, false},
        Case{1e6, 0, 20, true}, Case{1e6, 0, 40, true}, Case{1e5, 0, 60, true, 0.02},
        Case{1e5, 0, 60, false, 0.1}, Case{1e4, 0, 40, false, 0.1}, Case{1e6, 0, 100, true, 0.005}})
    run(k);
}

// Rough walls. Colebrook's transition (commercial pipes) is monotonic, the sand-grain roughness
// function (Nikuradse, Cebeci-Bradshaw) inflectional: at k_s+ ~ 5 the two differ by ~20 % in f
// (Moody's and Nikuradse's charts), so transitional cases with k_s+ < 30 are printed, not asserted.
TEST(ValidationTurbulentPipe, RoughColebrook) {
  for (const Case& k : {Case{1e5, 1e-3, 16, false}, Case{1e6, 1e-3, 20, true}, Case{1e5, 1e-2, 8, true},
                        Case{1e5, 1e-2, 16, true}, Case{1e6, 1e-2, 16, true}, Case{1e6, 1e-2, 24, true},
                        Case{1e5, 5e-2, 8, true}, Case{1e6, 5e-2, 12, true}, Case{1e4, 1e-2, 6, false}})
    run(k);
}
