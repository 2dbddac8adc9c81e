// CFD-DEM validation that needs no fluid solver (docs/validation.md §9):
//  1. a single sphere settling in a quiescent fluid (u_f = 0, eps = 1), integrated by the DEM
//     engine with the drag and buoyancy added in dem::Simulation::post_force: terminal velocity
//     against the standard drag curve of Brown & Lawler (2003), Re_t 0.1-1000, per drag model, and
//     SPEC §8's 1 mm sphere in mu = 0.04 Pa s;
//  2. hindered settling: the equilibrium superficial velocity of each dense model at eps 0.4-0.95
//     against Richardson & Zaki (1954) with Rowe's (1987) exponent (closed form);
//  3. fixed bed: pressure drop from the per-particle drag against Ergun (1952) below fluidisation,
//     and the minimum fluidisation velocity from "pressure drop = buoyant weight" against Ergun and
//     Wen & Yu's (1966) correlation (closed form).
// Tables go to stdout (the numbers of docs/validation.md §9):
//   build/tests/validation_cfddem
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "erosim/cfddem/coupling.hpp"
#include "erosim/cfddem/forces.hpp"
#include "erosim/dem/simulation.hpp"

using namespace erosim;
using namespace erosim::cfddem;

namespace {

constexpr double g = 9.81;

/// Brown & Lawler (2003), J. Environ. Eng. 129:222, eq. 19: C_D = 24/Re (1 + 0.150 Re^0.681)
/// + 0.407/(1 + 8710/Re) for Re < 2e5 (rms deviation 4.3 % in C_D from their corrected data).
double brown_lawler_cd(double re) {
  return 24.0 / re * (1.0 + 0.150 * std::pow(re, 0.681)) + 0.407 / (1.0 + 8710.0 / re);
}

/// Root of an increasing f on (lo, hi) by bisection in log space.
double solve_increasing(const std::function<double(double)>& f, double lo, double hi) {
  for (int k = 0; k < 200; ++k) {
    const double mid = std::sqrt(lo * hi);
    (f(mid) > 0 ? hi : lo) = mid;
  }
  return std::sqrt(lo * hi);
}

struct Fluid {
  double rho, mu;
};

/// Terminal velocity on the reference curve: 1/2 C_D rho A u^2 = (rho_p - rho_f) V g.
double reference_terminal(double d, double rho_p, const Fluid& f) {
  const double w = (rho_p - f.rho) * sphere_volume(d) * g;
  return solve_increasing(
      [&](double u) {
        const double re = f.rho * u * d / f.mu;
        return 0.5 * brown_lawler_cd(re) * f.rho * pi * d * d / 4 * u * u - w;
      },
      1e-12, 1e3);
}

/// The drag model's own equilibrium in a suspension of fluid fraction eps: the interstitial slip
/// with F_d = eps (rho_p - rho_f) g V_p (model A: the pressure gradient carries the rest of the
/// mixture weight; forces.hpp), returned as the superficial velocity U = eps u_s.
double model_superficial(const DragModel& m, double eps, double d, double rho_p, const Fluid& f) {
  const double w = eps * (rho_p - f.rho) * sphere_volume(d) * g;
  const double us =
      solve_increasing([&](double u) { return m.coefficient(u, eps, d, f.rho, f.mu) * u - w; }, 1e-14, 1e3);
  return eps * us;
}

/// A single sphere falling from rest in still fluid in the DEM engine: gravity from the engine,
/// drag beta (0 - v) and buoyancy -rho_f V g (the fluid's p excludes the hydrostatic part, u_f = 0,
/// grad p = 0) in post_force. Returns |v_z| after n_tau relaxation times.
double settle_in_dem(const DragModel& model, double d, double rho_p, const Fluid& f, double u_est,
                     double n_tau, double* change = nullptr, double dt_over_tau = 1.0 / 200,
                     bool implicit = false) {
  dem::Material mat;
  mat.density = rho_p;
  mat.youngs_modulus = 1e-6;  // no contacts here; a soft material keeps the Rayleigh limit above dt
  dem::MaterialTable mt;
  mt.add(mat);
  mt.finalize();
  dem::Settings s;
  s.gravity = {0, 0, -g};
  const double tau = rho_p * u_est / ((rho_p - f.rho) * g);  // m u_t / (buoyant weight)
  s.time_step = tau * dt_over_tau;
  // A box just big enough for the fall (the engine's linked cells span the domain).
  const double fall = 2.0 * n_tau * tau * u_est + 10 * d;
  s.domain.lo = {-5 * d, -5 * d, -fall};
  s.domain.hi = {5 * d, 5 * d, 5 * d};
  dem::Simulation sim(mt, s);
  sim.particles().add({0, 0, 0}, d / 2, rho_p, 0);
  FluidProperties fluid{f.rho, f.mu, s.gravity, false};
  const BuoyancyForce buoyancy;
  sim.post_force = [&](dem::Simulation& sm) {
    auto& p = sm.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      ParticleFluidState st;
      st.diameter = 2 * p.radius[i];
      st.velocity = p.v[i];
      const Vec3 slip = st.fluid_velocity - st.velocity;
      const double beta = model.coefficient(core::norm(slip), 1.0, st.diameter, f.rho, f.mu);
      p.f[i] += buoyancy.force(st, fluid);
      p.f[i] += implicit ? half_implicit_drag(beta, st.fluid_velocity, p.v[i], p.f[i], p.inv_mass[i],
                                              sm.time_step())
                         : beta * slip;
    }
  };
  sim.setup();
  const auto steps = static_cast<std::int64_t>(n_tau / dt_over_tau);
  const std::int64_t window = std::min<std::int64_t>(2000, steps / 4);
  sim.run(steps - window);
  if (sim.particles().size() == 0) return std::numeric_limits<double>::infinity();  // diverged, left the box
  const double before = std::abs(sim.particles().v[0].z);
  sim.run(window);
  if (sim.particles().size() == 0) return std::numeric_limits<double>::infinity();
  const double after = std::abs(sim.particles().v[0].z);
  if (change) *change = std::abs(after - before) / after;
  return after;
}

// Rowe (1987), Chem. Eng. Sci. 42:2795: n = (4.7 + 0.41 Re_t^0.75) / (1 + 0.175 Re_t^0.75).
double rowe_n(double re_t) {
  const double a = std::pow(re_t, 0.75);
  return (4.7 + 0.41 * a) / (1 + 0.175 * a);
}

const char* kModels[] = {"schiller_naumann", "di_felice", "gidaspow", "beetstra"};

}  // namespace

TEST(ValidationCfdDem, SingleSphereTerminalVelocity) {
  const double rho_p = 2650;
  const Fluid water{1000, 1e-3};
  std::printf(
      "\n| Re_t (ref) | d (mm) | mu (Pa s) | u_t ref (m/s) | model | u_t DEM (m/s) | dev. | Re_t |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  struct Case {
    double re, mu;
  };
  // Diameters from the Archimedes number of the target Re on the reference curve:
  // Ar = 3/4 C_D Re^2 = rho_f (rho_p - rho_f) g d^3 / mu^2. The last case is SPEC §8's 1 mm sphere
  // in mu = 0.04 Pa s (Re_t = 0.51).
  std::vector<std::pair<double, Fluid>> cases;
  for (double re : {0.1, 1.0, 10.0, 100.0, 1000.0}) {
    const double ar = 0.75 * brown_lawler_cd(re) * re * re;
    const double d = std::cbrt(ar * water.mu * water.mu / (water.rho * (rho_p - water.rho) * g));
    cases.push_back({d, water});
  }
  cases.push_back({1e-3, Fluid{1000, 0.04}});
  for (const auto& [d, f] : cases) {
    const double ut = reference_terminal(d, rho_p, f);
    const double re_ref = f.rho * ut * d / f.mu;
    for (const char* name : kModels) {
      const auto m = drag_models().create(name);
      double change = 0;
      const double u = settle_in_dem(*m, d, rho_p, f, ut, 40, &change);
      const double dev = u / ut - 1;
      std::printf("| %.3g | %.4g | %.3g | %.5g | %s | %.5g | %+.1f %% | %.3g |\n", re_ref, d * 1e3, f.mu, ut,
                  name, u, 100 * dev, f.rho * u * d / f.mu);
      EXPECT_LT(change, 1e-6) << "not yet terminal";
      // The DEM run reaches the model's own closed-form equilibrium (integrator check).
      const double own = model_superficial(*m, 1.0, d, rho_p, f);
      EXPECT_NEAR(u / own, 1.0, 1e-6) << name;
      // Against the standard curve: Schiller-Naumann and Wen-Yu (gidaspow at eps = 1) follow it
      // within 7 % in C_D up to Re 1000 (Clift, Grace & Weber 1978, Table 5.1: -4 %/+5 % for
      // Re < 800) and Brown & Lawler scatter 4.3 %; u_t ~ C_D^(-1/2..-1): 7 % on u_t.
      if (std::string(name) == "schiller_naumann" || std::string(name) == "gidaspow") {
        EXPECT_LT(std::abs(dev), 0.07) << name << " Re " << re_ref;
      }
    }
  }
}

TEST(ValidationCfdDem, StiffDragWithTheHalfImplicitKick) {
  // SPEC §8's 1 mm sphere in mu = 0.04 Pa s with a DEM step of 10 relaxation times
  // (tau = m u_t / buoyant weight = 3.4 ms, dt = 34 ms): the explicit drag in post_force
  // diverges (the sphere leaves the box: inf), the half-implicit kick (half_implicit_drag) lands on
  // the equilibrium.
  const Fluid f{1000, 0.04};
  const double d = 1e-3, rho_p = 2650, ut = reference_terminal(d, rho_p, f);
  std::printf("\n| model | dt/tau | explicit u/u_eq | half-implicit u/u_eq |\n|---|---|---|---|\n");
  for (const char* name : kModels) {
    const auto m = drag_models().create(name);
    const double own = model_superficial(*m, 1.0, d, rho_p, f);
    const double ue = settle_in_dem(*m, d, rho_p, f, ut, 2000, nullptr, 10.0, false);
    const double ui = settle_in_dem(*m, d, rho_p, f, ut, 2000, nullptr, 10.0, true);
    std::printf("| %s | 10 | %.3g | %.8f |\n", name, ue / own, ui / own);
    EXPECT_NEAR(ui / own, 1.0, 1e-6) << name;
    EXPECT_FALSE(std::abs(ue / own - 1) < 0.01) << name << ": explicit drag expected unstable at dt = 10 tau";
  }
}

TEST(ValidationCfdDem, HinderedSettlingAgainstRichardsonZaki) {
  const double rho_p = 2650;
  const Fluid water{1000, 1e-3};
  std::printf(
      "\n| model | Re_t | n (Rowe) | eps | U/u_t model | eps^n | dev. |\n|---|---|---|---|---|---|---|\n");
  for (double re_target : {0.1, 10.0, 500.0}) {
    const double ar = 0.75 * brown_lawler_cd(re_target) * re_target * re_target;
    const double d = std::cbrt(ar * water.mu * water.mu / (water.rho * (rho_p - water.rho) * g));
    for (const char* name : kModels) {
      const auto m = drag_models().create(name);
      const double ut = model_superficial(*m, 1.0, d, rho_p, water);
      const double re_t = water.rho * ut * d / water.mu;
      const double n = rowe_n(re_t);
      for (double eps : {0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95}) {
        const double ratio = model_superficial(*m, eps, d, rho_p, water) / ut;
        const double rz = std::pow(eps, n);
        std::printf("| %s | %.3g | %.3f | %.2f | %.4g | %.4g | %+.0f %% |\n", name, re_t, n, eps, ratio, rz,
                    100 * (ratio / rz - 1));
        // Di Felice's voidage function reproduces Richardson-Zaki in the two limits, where
        // n = chi + 1 (viscous, chi -> 3.7: n = 4.7 against 4.65) and n = (chi + 1)/2 (inertial:
        // 2.35 against 2.39); 10 % there (the spread of the published n: Rowe's 4.7/2.34 against
        // Garside & Al-Dibouni's 5.1/2.7 moves eps^n by 10-20 % at eps = 0.5). The intermediate
        // regime (Re_t ~ 10) is reported, not asserted: there the model's chi dips to 3.05-3.1
        // and the models part (docs/validation.md §9).
        if (std::string(name) == "di_felice" && (re_t < 0.2 || re_t > 300)) {
          EXPECT_NEAR(ratio / rz, 1.0, 0.10) << eps << " " << re_t;
        }
      }
    }
  }
}

TEST(ValidationCfdDem, FixedBedErgunAndMinimumFluidisation) {
  struct Bed {
    const char* what;
    double d, rho_p, eps;
    Fluid f;
  };
  // eps_mf = 0.40 for three beds: Wen & Yu's constants (1/(phi_s eps^3) ~ 14) correspond to
  // eps_mf ~ 0.38-0.42 for spheres; one looser bed (0.45) for the eps dependence of dP.
  const Bed beds[] = {{"1 mm sand in water", 1e-3, 2650, 0.40, {1000, 1e-3}},
                      {"1 mm sand in water, loose", 1e-3, 2650, 0.45, {1000, 1e-3}},
                      {"0.2 mm sand in water", 0.2e-3, 2650, 0.40, {1000, 1e-3}},
                      {"0.5 mm glass in air", 0.5e-3, 2500, 0.40, {1.2, 1.8e-5}}};
  std::printf("\n| bed | model | U/U_mf,Ergun | dP/L model (Pa/m) | dP/L Ergun (Pa/m) | dev. |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::vector<std::string> umf_rows;
  for (const Bed& b : beds) {
    const double e = b.eps, d = b.d, mu = b.f.mu, rho = b.f.rho;
    const auto ergun = [&](double U) {  // Ergun (1952), Pa/m
      return 150 * mu * (1 - e) * (1 - e) * U / (e * e * e * d * d) +
             1.75 * rho * (1 - e) * U * U / (e * e * e * d);
    };
    const double weight = (1 - e) * (b.rho_p - rho) * g;  // buoyant weight per bed volume, Pa/m
    const double umf_ergun = solve_increasing([&](double U) { return ergun(U) - weight; }, 1e-12, 1e2);
    // Wen & Yu (1966): Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7 (their data: +-34 % on U_mf).
    const double ar = rho * (b.rho_p - rho) * g * d * d * d / (mu * mu);
    const double umf_wy = (std::sqrt(33.7 * 33.7 + 0.0408 * ar) - 33.7) * mu / (rho * d);
    for (const char* name : kModels) {
      const auto m = drag_models().create(name);
      // Particles at rest: n F_d = eps (-dp/dx), so dP/L = (1 - eps) F_d / (eps V_p) at u_s = U/eps;
      // the same as the total drag on the bed divided by its cross-section and height.
      const auto dpdl = [&](double U) {
        const double us = U / e;
        return (1 - e) * m->coefficient(us, e, d, rho, mu) * us / (e * sphere_volume(d));
      };
      for (double frac : {0.25, 0.5, 1.0}) {
        const double U = frac * umf_ergun;
        std::printf("| %s | %s | %.2f | %.5g | %.5g | %+.1f %% |\n", b.what, name, frac, dpdl(U), ergun(U),
                    100 * (dpdl(U) / ergun(U) - 1));
        // Gidaspow's dense branch is Ergun's equation (an implementation check, round-off).
        if (std::string(name) == "gidaspow") {
          EXPECT_NEAR(dpdl(U) / ergun(U), 1.0, 1e-9);
        }
        // The other dense laws against Ergun: within the spread of the accepted fixed-bed laws
        // (Carman-Kozeny's 180 against Ergun's 150 in the viscous term: 20 %) plus 5 %.
        if (std::string(name) == "di_felice" || std::string(name) == "beetstra") {
          EXPECT_NEAR(dpdl(U) / ergun(U), 1.0, 0.25) << b.what << " " << name;
        }
      }
      const double umf = solve_increasing([&](double U) { return dpdl(U) - weight; }, 1e-12, 1e2);
      char row[256];
      std::snprintf(row, sizeof row, "| %s | %s | %.4g | %.4g | %+.0f %% | %.4g | %+.0f %% |", b.what, name,
                    umf * 1e3, umf_ergun * 1e3, 100 * (umf / umf_ergun - 1), umf_wy * 1e3,
                    100 * (umf / umf_wy - 1));
      umf_rows.push_back(row);
      // The bed's minimum fluidisation is the hindered-settling equilibrium at eps_mf.
      EXPECT_NEAR(umf / model_superficial(*m, e, d, b.rho_p, b.f), 1.0, 1e-8);
      if (std::string(name) != "schiller_naumann") {
        EXPECT_NEAR(umf / umf_ergun, 1.0, 0.25) << b.what << " " << name;  // as for dP above
      }
    }
  }
  std::printf(
      "\n| bed | model | U_mf model (mm/s) | U_mf Ergun (mm/s) | dev. | U_mf Wen-Yu (mm/s) | dev. |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& r : umf_rows) std::printf("%s\n", r.c_str());
}
