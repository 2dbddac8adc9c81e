// Interphase force models against their formulas: hand calculations of the published equations
// (values worked out separately and quoted in the comments), the limits (Stokes, Newton) and the
// void-fraction dependence.
#include <gtest/gtest.h>

#include <cmath>

#include "erosim/cfddem/forces.hpp"
#include "erosim/core/error.hpp"

using namespace erosim;
using namespace erosim::cfddem;

namespace {
constexpr double d = 1e-3, rho = 1000, mu = 1e-3;
const double area = pi * d * d / 4, vp = pi * d * d * d / 6;
const double stokes = 3 * pi * mu * d;  // beta of Stokes drag

std::unique_ptr<DragModel> drag(const char* name) {
  return drag_models().create(name);
}
}  // namespace

TEST(Drag, RegistryListsTheFourModels) {
  const auto n = drag_models().names();
  EXPECT_EQ(n, (std::vector<std::string>{"schiller_naumann", "di_felice", "gidaspow", "beetstra"}));
  EXPECT_THROW(drag_models().create("difelice"), std::out_of_range);
  EXPECT_NE(drag_models().unknown_message("difelice").find("did you mean 'di_felice'"), std::string::npos);
  for (const auto& info : interphase_model_infos()) EXPECT_FALSE(info.reference.empty()) << info.name;
}

TEST(Drag, SchillerNaumannFormula) {
  // Eq. 2-34 by hand: Re = 1 -> C_d = 24 x 1.15 = 27.6; Re = 100 -> 100^0.687 = 23.659,
  // C_d = 0.24 x 4.5489 = 1.09173, F = 1/2 C_d rho A u^2 = 4.28722e-6 N at u = 0.1 m/s.
  EXPECT_NEAR(schiller_naumann_cd(1.0), 27.6, 1e-12);
  EXPECT_NEAR(schiller_naumann_cd(100.0), 1.091731, 1e-6);
  auto sn = drag("schiller_naumann");
  const Vec3 f = sn->force({0, 0, 0.1}, 1.0, d, rho, mu);
  EXPECT_NEAR(f.z, 4.287218e-6, 1e-11);
  EXPECT_EQ(f.x, 0.0);
  // Single-particle law: no void-fraction dependence.
  EXPECT_DOUBLE_EQ(sn->coefficient(0.1, 0.5, d, rho, mu), sn->coefficient(0.1, 1.0, d, rho, mu));
}

TEST(Drag, SchillerNaumannLimits) {
  auto sn = drag("schiller_naumann");
  // Stokes: beta -> 3 pi mu d; at Re = 1e-4 (u = 1e-7 m/s) the correction 0.15 Re^0.687 is 2.7e-4.
  EXPECT_NEAR(sn->coefficient(1e-7, 1.0, d, rho, mu) / stokes, 1.0, 3e-4);
  EXPECT_NEAR(sn->coefficient(0.0, 1.0, d, rho, mu), stokes, 1e-18);
  // Newton regime: C_d = 0.44 exactly above Re = 1000.
  const double u = 10.0;  // Re = 1e4
  EXPECT_NEAR(sn->coefficient(u, 1.0, d, rho, mu) * u / (0.5 * rho * area * u * u), 0.44, 1e-12);
  // Eq. 2-34's branches nearly meet at Re = 1000: 0.024 (1 + 0.15 x 115.08) = 0.4383 vs 0.44.
  EXPECT_NEAR(schiller_naumann_cd(1000.0), 0.4383, 1e-4);
}

TEST(Drag, DiFeliceFormulaAndVoidageFunction) {
  // Re = 100: C_d0 = (0.63 + 0.48)^2 = 1.2321; chi = 3.7 - 0.65 exp(-0.125) = 3.126377.
  EXPECT_NEAR(dallavalle_cd(100.0), 1.2321, 1e-12);
  EXPECT_NEAR(di_felice_chi(100.0), 3.126377, 1e-6);
  EXPECT_NEAR(di_felice_chi(0.0), 3.7, 1e-15);
  EXPECT_NEAR(di_felice_chi(std::pow(10.0, 1.5)), 3.05, 1e-12);  // minimum at log10 Re = 1.5
  auto df = drag("di_felice");
  // eps = 1, u = 0.1 m/s: F = 1/2 C_d0 rho A u^2 = 4.838445e-6 N.
  EXPECT_NEAR(df->force({0.1, 0, 0}, 1.0, d, rho, mu).x, 4.838445e-6, 1e-11);
  // eps = 0.5 at the same superficial velocity (u_s = 0.2, Re = 100): times eps^-chi = 8.732393,
  // F = 4.225121e-5 N.
  EXPECT_NEAR(df->force({0.2, 0, 0}, 0.5, d, rho, mu).x, 4.225121e-5, 1e-10);
  // Low-Re limit: (pi mu d / 8) 4.8^2 eps^(1-3.7) = 0.96 x Stokes at eps = 1.
  EXPECT_NEAR(df->coefficient(0.0, 1.0, d, rho, mu) / stokes, 0.96, 1e-12);
  EXPECT_NEAR(df->coefficient(0.0, 0.6, d, rho, mu) / stokes, 0.96 * std::pow(0.6, -2.7), 1e-12);
}

TEST(Drag, GidaspowIsErgunBelowTheSwitchAndWenYuAbove) {
  auto g = drag("gidaspow");
  // Ergun at eps = 0.5, U = 0.01 m/s (u_s = 0.02): 3000 + 700 = 3700 Pa/m; per particle
  // F_d = eps V_p/(1-eps) dp/dx = 1.937315e-6 N (n F_d = eps dp/dx).
  EXPECT_NEAR(g->force({0, 0.02, 0}, 0.5, d, rho, mu).y, 1.937315e-6, 1e-12);
  // Wen-Yu at eps = 0.9, u_s = 0.05 (Re = 45, C_d = 1.626904): 3/4 C_d eps (1-eps) rho u_s^2/d
  // eps^-2.65 V_p/(1-eps) = 1.900473e-6 N.
  EXPECT_NEAR(g->force({0, 0, 0.05}, 0.9, d, rho, mu).z, 1.900473e-6, 1e-12);
  // eps = 1: Wen-Yu is Schiller-Naumann.
  auto sn = drag("schiller_naumann");
  for (double u : {1e-3, 0.05, 0.5, 5.0})
    EXPECT_NEAR(g->coefficient(u, 1.0, d, rho, mu) / sn->coefficient(u, 1.0, d, rho, mu), 1.0, 1e-12);
}

TEST(Drag, BeetstraFormula) {
  // phi -> 0, Re -> 0: Stokes (F = 1).
  EXPECT_NEAR(beetstra_f(0.0, 0.0), 1.0, 1e-15);
  // phi = 0.4, Re -> 0: 10 (0.4)/0.36 + 0.36 (1 + 1.5 sqrt 0.4) = 11.812637.
  EXPECT_NEAR(beetstra_f(0.4, 0.0), 11.812637, 1e-6);
  // phi = 0.3, Re = 50 (hand evaluation of eq. 20): 13.760306.
  EXPECT_NEAR(beetstra_f(0.3, 50.0), 13.760306, 1e-6);
  auto b = drag("beetstra");
  // Re = rho eps u_s d / mu = 50 at eps = 0.7: u_s = 50/700 m/s; beta = 3 pi mu d eps F.
  const double us = 50.0 / 700.0;
  EXPECT_NEAR(b->coefficient(us, 0.7, d, rho, mu) / (stokes * 0.7 * 13.760306), 1.0,
              1e-7);  // 8 digits quoted
}

TEST(Drag, DenseModelsIncreaseWithSolidFraction) {
  // At fixed superficial velocity every hindered law rises as eps falls (the eps dependence).
  for (const char* name : {"di_felice", "gidaspow", "beetstra"}) {
    auto m = drag(name);
    double last = 0;
    for (double eps : {0.95, 0.85, 0.75, 0.6, 0.45}) {
      const double us = 0.01 / eps;
      const double f = m->coefficient(us, eps, d, rho, mu) * us;
      EXPECT_GT(f, last) << name << " eps " << eps;
      last = f;
    }
  }
}

TEST(InterphaseForces, PressureBuoyancyAndVirtualMass) {
  FluidProperties fl;
  ParticleFluidState s;
  s.diameter = d;
  const double g = 9.81;
  // Hydrostatic pressure gradient: -V_p grad p = rho V_p g upwards.
  s.pressure_gradient = {0, 0, -rho * g};
  auto pg = interphase_forces().create("pressure_gradient", ForceOptions{});
  EXPECT_NEAR(pg->force(s, fl).z, rho * vp * g, 1e-18);
  EXPECT_FALSE(pg->returned_to_fluid());
  auto b = interphase_forces().create("buoyancy", ForceOptions{});
  EXPECT_NEAR(b->force(s, fl).z, rho * vp * g, 1e-18);  // p without the hydrostatic part
  fl.pressure_includes_hydrostatic = true;
  EXPECT_EQ(b->force(s, fl).z, 0.0);  // then -V_p grad p carries it
  fl.pressure_includes_hydrostatic = false;
  // Virtual mass: particle accelerating downwards at g in still fluid -> C_vm rho V_p g upwards.
  s.acceleration = {0, 0, -g};
  auto vm = interphase_forces().create("virtual_mass", ForceOptions{0.5});
  EXPECT_NEAR(vm->force(s, fl).z, 0.5 * rho * vp * g, 1e-18);
}

TEST(InterphaseForces, SaffmanAndMagnusLift) {
  FluidProperties fl;
  ParticleFluidState s;
  s.diameter = d;
  // Linear shear u = G y e_x, curl u = (0, 0, -G); particle lagging by U: Saffman's
  // 6.46 mu a^2 U sqrt(G/nu) = 1.615 d^2 U sqrt(rho mu G), towards the faster fluid (+y).
  const double G = 20, U = 0.01;
  s.fluid_velocity = {U, 0, 0};
  s.fluid_vorticity = {0, 0, -G};
  auto sa = interphase_forces().create("saffman_lift", ForceOptions{});
  const Vec3 f = sa->force(s, fl);
  EXPECT_NEAR(f.y, 6.46 * mu * (d / 2) * (d / 2) * U * std::sqrt(G * rho / mu), 1e-15);
  EXPECT_NEAR(f.x, 0.0, 1e-20);
  // Magnus: particle moving +x at U in still fluid with backspin omega = -W e_y: lift +z,
  // pi a^3 rho W U (Rubinow & Keller 1961).
  ParticleFluidState m;
  m.diameter = d;
  m.velocity = {U, 0, 0};
  const double W = 100;
  m.angular_velocity = {0, -W, 0};
  auto ma = interphase_forces().create("magnus_lift", ForceOptions{});
  EXPECT_NEAR(ma->force(m, fl).z, pi * std::pow(d / 2, 3) * rho * W * U, 1e-18);
}

TEST(InterphaseForces, ForceListChecks) {
  FluidProperties fl;
  EXPECT_NO_THROW(check_force_list({"pressure_gradient", "buoyancy", "virtual_mass"}, fl, "coupling.forces"));
  try {
    check_force_list({"pressure_gradient", "lift"}, fl, "coupling.forces");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().key, "coupling.forces");
    EXPECT_NE(e.expected().find("saffman_lift"), std::string::npos);  // valid names listed
    EXPECT_NE(e.expected().find("magnus_lift"), std::string::npos);
  }
  EXPECT_THROW(check_force_list({"buoyancy", "buoyancy"}, fl, "coupling.forces"), core::InputError);
  fl.pressure_includes_hydrostatic = true;
  try {
    check_force_list({"pressure_gradient", "buoyancy"}, fl, "coupling.forces");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(e.hint().find("twice"), std::string::npos);
  }
}

TEST(InterphaseForces, ForceSetSplitsWhatGoesBackToTheFluid) {
  FluidProperties fl;
  try {
    ForceSet bad("difelice", {}, ForceOptions{}, fl, "coupling");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where().key, "coupling.drag");
    EXPECT_NE(e.expected().find("di_felice"), std::string::npos);
  }
  const ForceSet set("schiller_naumann", {"pressure_gradient", "buoyancy", "virtual_mass"}, ForceOptions{},
                     fl, "coupling");
  // A grain held at rest in fluid moving up at u, with a dynamic pressure gradient: Stokes drag and
  // -V_p grad p on the grain; only the drag (and virtual mass, zero here) goes back to the fluid.
  ParticleFluidState s;
  s.diameter = d;
  s.fluid_velocity = {0, 0, 1e-4};  // Re = 0.1
  s.pressure_gradient = {0, 0, -50};
  ForceSet::Result r;
  set.evaluate({s}, r);
  const double drag_z = stokes * (1 + 0.15 * std::pow(0.1, 0.687)) * 1e-4;
  EXPECT_NEAR(r.beta[0] * 1e-4, drag_z, 1e-15);
  EXPECT_NEAR(r.to_fluid[0].z, drag_z, 1e-15);
  EXPECT_NEAR(r.on_particle[0].z, drag_z + 50 * vp + rho * vp * 9.81, 1e-15);
}
