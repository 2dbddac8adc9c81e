#include "erosim/cfddem/forces.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "erosim/core/error.hpp"

namespace erosim::cfddem {

namespace {

// C_d Re / 24 of Schiller-Naumann: the ratio of the drag to Stokes drag, finite at Re -> 0.
double schiller_naumann_ratio(double re) {
  if (re <= 1000.0) return 1.0 + 0.15 * std::pow(re, 0.687);
  return 0.44 * re / 24.0;
}

}  // namespace

double schiller_naumann_cd(double re) {
  return 24.0 / re * schiller_naumann_ratio(re);
}

double dallavalle_cd(double re) {
  const double a = 0.63 + 4.8 / std::sqrt(re);
  return a * a;
}

double di_felice_chi(double re) {
  if (re <= 0) return 3.7;  // log10 Re -> -inf: the exponential vanishes
  const double t = 1.5 - std::log10(re);
  return 3.7 - 0.65 * std::exp(-0.5 * t * t);
}

double beetstra_f(double phi, double re) {
  const double e = 1.0 - phi;
  const double f0 = 10.0 * phi / (e * e) + e * e * (1.0 + 1.5 * std::sqrt(phi));
  // Inertial part; -> 0 as Re^(1.157 + 2 phi) for Re -> 0 (skip it where the powers underflow).
  if (re < 1e-12) return f0;
  const double f1 = 0.413 * re / (24.0 * e * e) * (1.0 / e + 3.0 * phi * e + 8.4 * std::pow(re, -0.343)) /
                    (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -0.5 * (1.0 + 4.0 * phi)));
  return f0 + f1;
}

double SchillerNaumann::coefficient(double slip_speed, double, double d, double rho, double mu) const {
  // beta = 1/2 C_d rho (pi d^2/4) |u_s| = 3 pi mu d (C_d Re / 24), Re = rho |u_s| d / mu.
  const double re = rho * slip_speed * d / mu;
  return 3.0 * pi * mu * d * schiller_naumann_ratio(re);
}

double DiFelice::coefficient(double slip_speed, double eps, double d, double rho, double mu) const {
  // 1/2 C_d0 rho (pi d^2/4) eps^2 |u_s| eps^-chi with C_d0 |u_s| = (mu/(rho eps d)) (0.63 sqrt(Re) + 4.8)^2.
  const double re = particle_reynolds(slip_speed, eps, d, rho, mu);
  const double a = 0.63 * std::sqrt(re) + 4.8;
  return pi * mu * d / 8.0 * std::pow(eps, 1.0 - di_felice_chi(re)) * a * a;
}

double Gidaspow::coefficient(double slip_speed, double eps, double d, double rho, double mu) const {
  if (eps < switch_void_fraction) {
    // Ergun: beta_vol = 150 (1-eps)^2 mu / (eps d^2) + 1.75 (1-eps) rho |u_s| / d; times V_p/(1-eps).
    return sphere_volume(d) * (150.0 * (1.0 - eps) * mu / (eps * d * d) + 1.75 * rho * slip_speed / d);
  }
  // Wen-Yu: beta_vol = 3/4 C_d eps (1-eps) rho |u_s| / d eps^-2.65, C_d at Re = rho eps |u_s| d / mu.
  const double re = particle_reynolds(slip_speed, eps, d, rho, mu);
  return 3.0 * pi * mu * d * schiller_naumann_ratio(re) * std::pow(eps, -2.65);
}

double Beetstra::coefficient(double slip_speed, double eps, double d, double rho, double mu) const {
  const double re = particle_reynolds(slip_speed, eps, d, rho, mu);
  return 3.0 * pi * mu * d * eps * beetstra_f(1.0 - eps, re);
}

const DragModelRegistry& drag_models() {
  static const DragModelRegistry reg = [] {
    DragModelRegistry r("drag model");
    r.add({.name = "schiller_naumann",
           .doc = "single sphere: C_d = 24/Re (1 + 0.15 Re^0.687) (Re <= 1000), 0.44 above; no void-fraction "
                  "dependence (dilute flows)",
           .params = {},
           .reference = "Schiller & Naumann (1933) Z. Ver. Dtsch. Ing. 77:318; dissertation eq. 2-34"},
          [] { return std::make_unique<SchillerNaumann>(); });
    r.add({.name = "di_felice",
           .doc = "C_d0 = (0.63 + 4.8/sqrt(Re))^2 times the voidage function eps^(2-chi), chi = 3.7 - 0.65 "
                  "exp(-(1.5 - log10 Re)^2/2); Re superficial",
           .params = {},
           .reference = "Di Felice (1994) Int. J. Multiphase Flow 20:153; dissertation eqs. 2-36/2-37"},
          [] { return std::make_unique<DiFelice>(); });
    r.add(
        {.name = "gidaspow",
         .doc = "dense beds: Ergun (1952) for eps < 0.8, Wen & Yu (1966) (Schiller-Naumann C_d times "
                "eps^-2.65) above",
         .params = {},
         .reference = "Gidaspow (1994) Multiphase Flow and Fluidization, Academic Press; Ergun (1952) Chem. "
                      "Eng. Prog. 48:89; Wen & Yu (1966) Chem. Eng. Prog. Symp. Ser. 62:100"},
        [] { return std::make_unique<Gidaspow>(); });
    r.add(
        {.name = "beetstra",
         .doc = "lattice-Boltzmann fit for monodisperse arrays, 0 < phi < 0.6, Re < 1000: F = 10 phi/eps^2 + "
                "eps^2 (1 + 1.5 sqrt(phi)) + inertial term",
         .params = {},
         .reference = "Beetstra, van der Hoef & Kuipers (2007) AIChE J. 53:489, eq. 20"},
        [] { return std::make_unique<Beetstra>(); });
    return r;
  }();
  return reg;
}

// ---- other forces ----

Vec3 PressureGradientForce::force(const ParticleFluidState& s, const FluidProperties&) const {
  return -sphere_volume(s.diameter) * s.pressure_gradient;
}

Vec3 BuoyancyForce::force(const ParticleFluidState& s, const FluidProperties& f) const {
  if (f.pressure_includes_hydrostatic) return {};  // carried by -V_p grad p
  return -f.density * sphere_volume(s.diameter) * f.gravity;
}

Vec3 VirtualMassForce::force(const ParticleFluidState& s, const FluidProperties& f) const {
  return c_vm_ * f.density * sphere_volume(s.diameter) * (s.fluid_acceleration - s.acceleration);
}

Vec3 SaffmanLift::force(const ParticleFluidState& s, const FluidProperties& f) const {
  const double w = core::norm(s.fluid_vorticity);
  if (w <= 0) return {};
  const Vec3 slip = s.fluid_velocity - s.velocity;
  return 1.615 * s.diameter * s.diameter * std::sqrt(f.density * f.viscosity / w) *
         core::cross(slip, s.fluid_vorticity);
}

Vec3 MagnusLift::force(const ParticleFluidState& s, const FluidProperties& f) const {
  const Vec3 slip = s.fluid_velocity - s.velocity;
  const Vec3 omega = s.angular_velocity - 0.5 * s.fluid_vorticity;
  const double d = s.diameter;
  return pi / 8.0 * d * d * d * f.density * core::cross(slip, omega);
}

const InterphaseForceRegistry& interphase_forces() {
  static const InterphaseForceRegistry reg = [] {
    InterphaseForceRegistry r("interphase force");
    r.add({.name = "pressure_gradient",
           .doc = "-V_p grad p of the fluid solver's pressure; not returned to the fluid (its share is eps "
                  "grad p)",
           .params = {},
           .reference = "dissertation eq. 2-27"},
          [](const ForceOptions&) { return std::make_unique<PressureGradientForce>(); });
    r.add({.name = "buoyancy",
           .doc = "-rho_f V_p g, for a pressure without its hydrostatic part (erosim's solver); with "
                  "pressure_includes_hydrostatic it is rejected (gravity would count twice)",
           .params = {},
           .reference = "Archimedes; Zhou et al. (2010) J. Fluid Mech. 661:482"},
          [](const ForceOptions&) { return std::make_unique<BuoyancyForce>(); });
    r.add(
        {.name = "virtual_mass",
         .doc = "C_vm rho_f V_p (Du_f/Dt - du_p/dt), explicit",
         .params = {{"virtual_mass_coefficient", "-", "0.5", ">= 0", "C_vm (0.5: isolated sphere)"}},
         .reference = "Crowe, Sommerfeld & Tsuji (1998) Multiphase Flows with Droplets and Particles"},
        [](const ForceOptions& o) { return std::make_unique<VirtualMassForce>(o.virtual_mass_coefficient); });
    r.add({.name = "saffman_lift",
           .doc = "shear lift 1.615 d^2 sqrt(rho_f mu / |w|) (u_s x w), w = curl u_f",
           .params = {},
           .reference = "Saffman (1965) J. Fluid Mech. 22:385; (1968) corrigendum 31:624"},
          [](const ForceOptions&) { return std::make_unique<SaffmanLift>(); });
    r.add({.name = "magnus_lift",
           .doc = "rotation lift (pi/8) d^3 rho_f (u_s x Omega), Omega = omega_p - curl(u_f)/2",
           .params = {},
           .reference = "Rubinow & Keller (1961) J. Fluid Mech. 11:447"},
          [](const ForceOptions&) { return std::make_unique<MagnusLift>(); });
    return r;
  }();
  return reg;
}

void check_force_list(const std::vector<std::string>& names, const FluidProperties& fluid,
                      const std::string& key) {
  const auto& reg = interphase_forces();
  std::set<std::string> seen;
  for (const auto& n : names) {
    const auto* e = reg.find(n);
    if (!e)
      throw core::InputError({.key = key}, "'" + n + "'", "one of: " + core::join(reg.names()),
                             reg.unknown_message(n));
    if (!seen.insert(e->info.name).second)
      throw core::InputError({.key = key}, "'" + n + "' twice", "each force at most once");
  }
  if (fluid.pressure_includes_hydrostatic && seen.count("buoyancy"))
    throw core::InputError(
        {.key = key}, "'buoyancy' with a pressure that includes the hydrostatic part",
        "buoyancy only when the pressure excludes rho_f g x",
        "-V_p grad p already carries the buoyancy; remove 'buoyancy' (gravity would be counted twice)");
}

std::vector<core::ModelInfo> interphase_model_infos() {
  std::vector<core::ModelInfo> v = drag_models().infos();
  for (auto& m : interphase_forces().infos()) v.push_back(std::move(m));
  return v;
}

std::unique_ptr<DragModel> make_drag_model(std::string_view name, const std::string& key) {
  const auto& reg = drag_models();
  if (!reg.find(name))
    throw core::InputError({.key = key}, "'" + std::string(name) + "'", "one of: " + core::join(reg.names()),
                           reg.unknown_message(name));
  return reg.create(name);
}

ForceSet::ForceSet(std::string_view drag, const std::vector<std::string>& forces, const ForceOptions& options,
                   const FluidProperties& fluid, const std::string& key)
    : drag_(make_drag_model(drag, key + ".drag")), fluid_(fluid) {
  check_force_list(forces, fluid, key + ".forces");
  for (const auto& n : forces) forces_.push_back(interphase_forces().create(n, options));
}

void ForceSet::evaluate(const std::vector<ParticleFluidState>& states, Result& out) const {
  const std::size_t n = states.size();
  out.beta.resize(n);
  out.on_particle.resize(n);
  out.to_fluid.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ParticleFluidState& s = states[i];
    const Vec3 slip = s.fluid_velocity - s.velocity;
    const double beta =
        drag_->coefficient(core::norm(slip), s.void_fraction, s.diameter, fluid_.density, fluid_.viscosity);
    Vec3 all = beta * slip, back = all;
    for (const auto& f : forces_) {
      const Vec3 fi = f->force(s, fluid_);
      all += fi;
      if (f->returned_to_fluid()) back += fi;
    }
    out.beta[i] = beta;
    out.on_particle[i] = all;
    out.to_fluid[i] = back;
  }
}

}  // namespace erosim::cfddem
