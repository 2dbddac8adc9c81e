// Inlet-outlet velocity patches (OpenFOAM inletOutlet): zero gradient where the flux leaves the
// domain, the fixed inflow value where it enters, switched per face by the sign of phi.
#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "erosim/cfd/operators.hpp"
#include "erosim/cfd/simple.hpp"
#include "flow_cases.hpp"

using namespace erosim::cfd;

TEST(InletOutlet, SwitchesEachFaceBySignOfFlux) {
  const erosim::mesh::Mesh m = erosim::cfd::testing::duct_section(1.0, 0.5, 4, 6, false).planar(0.1);
  FvMesh fv(m);
  VectorField U(fv, "U", Vec3{1.0, 0.5, 0.0});
  const Vec3 inflow{-0.2, 0.0, 0.0};
  U.set_inlet_outlet("outlet", inflow);
  const auto& P = m.patches()[m.find_patch("outlet")];
  ASSERT_EQ(P.size, 6);
  std::vector<double> phi(m.n_faces(), 1.0);
  for (int k = 0; k < P.size; k += 2) phi[P.start + k] = -1.0;  // backflow on every other face
  U.update_inlet_outlet(phi);
  for (int k = 0; k < P.size; ++k) {
    const auto f = P.start + k;
    const Vec3 owner = U.cells[m.owner()[f]];
    if (k % 2 == 0) {
      EXPECT_EQ(U.bc_of_face(f), BcType::fixed_value);
      EXPECT_EQ(U.face_value(f).x, inflow.x);
      // snGrad = delta (U_b - U_P): fixed-value coefficients
      double a, b;
      U.sn_grad_coeffs(f, 0, a, b);
      EXPECT_DOUBLE_EQ(a, -m.delta_coeffs()[f]);
      EXPECT_DOUBLE_EQ(b, m.delta_coeffs()[f] * inflow.x);
    } else {
      EXPECT_EQ(U.bc_of_face(f), BcType::zero_gradient);
      EXPECT_EQ(U.face_value(f).x, owner.x);
      EXPECT_EQ(U.face_value(f).y, owner.y);
    }
  }
  // All outflow again: zero gradient everywhere, the boundary follows the cells.
  std::fill(phi.begin(), phi.end(), 1.0);
  U.update_inlet_outlet(phi);
  for (int k = 0; k < P.size; ++k) {
    EXPECT_EQ(U.bc_of_face(P.start + k), BcType::zero_gradient);
    EXPECT_EQ(U.face_value(P.start + k).x, 1.0);
  }
}

// A channel with outflow everywhere at the outlet: inlet-outlet is the zero-gradient outlet, so
// the SIMPLE iterations give the same bits with either condition.
TEST(InletOutlet, EqualsZeroGradientWithoutBackflow) {
  const erosim::mesh::Mesh m = erosim::cfd::testing::duct_section(0.2, 0.01, 20, 8, true).wedge(0.1);
  auto run = [&](bool io) {
    FvMesh fv(m);
    IncompressibleFlow flow(fv, 1e-3);
    flow.set_velocity_inlet("inlet", Vec3{0.1, 0, 0});
    flow.set_pressure_outlet("outlet", 0.0);
    if (io) flow.U.set_inlet_outlet("outlet", Vec3{});
    SimpleControls c;
    c.max_iterations = 20;
    c.tolerance = 0;
    flow.solve_steady(c);
    return flow.U.cells;
  };
  const auto zg = run(false), io = run(true);
  for (std::size_t i = 0; i < zg.size(); ++i) {
    ASSERT_EQ(zg[i].x, io[i].x) << i;
    ASSERT_EQ(zg[i].y, io[i].y) << i;
  }
}
