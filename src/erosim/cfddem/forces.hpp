#pragma once
// Interphase (fluid -> particle) force models of the CFD-DEM coupling (SPEC §8, dissertation
// §2.7.3-2.7.4), behind two registries:
//   drag_models()        "drag model":        schiller_naumann, di_felice, gidaspow, beetstra
//   interphase_forces()  "interphase force":  pressure_gradient, buoyancy, virtual_mass,
//                                             saffman_lift, magnus_lift
//
// Conventions (all SI):
//  * u_f is the interstitial (true) fluid velocity at the particle, u_p the particle velocity,
//    u_s = u_f - u_p the slip, eps the fluid (void) fraction at the particle, U = eps |u_s| the
//    superficial slip velocity.
//  * Re_p = rho_f eps |u_s| d / mu (superficial) for the hindered models; Schiller-Naumann, a
//    single-particle law, uses Re_p = rho_f |u_s| d / mu (dissertation eq. 2-35).
//  * Every drag law is written as the force on one particle F_d = beta (u_f - u_p) with the
//    per-particle coefficient beta (kg/s) >= 0, finite as |u_s| -> 0 (the Stokes limit), so the
//    fluid solver can treat the drag semi-implicitly (coupling.hpp).
//  * Drag here EXCLUDES the pressure-gradient (and buoyancy) force: the particle feels
//    F_d - V_p grad p, and the fluid momentum equation carries eps grad p (the "model A" / "set II"
//    formulation of Zhou, Kuang, Chu & Yu 2010, J. Fluid Mech. 661:482, also CFDEM's default).
//    In a homogeneous fixed or fluidised bed this gives n F_d = eps (-dp/dx): the force balance of a
//    suspended grain is F_d = eps (rho_p - rho_f) g V_p. The dense laws below are written in that
//    convention (Gidaspow's beta reproduces Ergun's pressure drop exactly; Beetstra's F is
//    normalised that way; Di Felice's eps^(-chi) then gives Richardson-Zaki's n = chi + 1 at low
//    and (chi + 1)/2 at high Re, docs/validation.md §9).
//
// Gravity and buoyancy (counted once): the DEM integrator adds m_p g. Whether the fluid pressure
// carries the hydrostatic part decides buoyancy:
//  * p EXCLUDES the hydrostatic part (the incompressible solver without a gravity term, or a
//    piezometric p_rgh; erosim's cfd solver is of this kind): the pressure-gradient force
//    -V_p grad p has no buoyancy in it, so `buoyancy` = -rho_f V_p g is added explicitly.
//  * p INCLUDES it (the fluid equation has rho_f g and grad p_hydro = rho_f g): -V_p grad p already
//    is the buoyancy, and listing `buoyancy` as well would count gravity twice; check_force_list()
//    rejects that combination.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "erosim/core/registry.hpp"
#include "erosim/core/vec3.hpp"

namespace erosim::cfddem {

using core::Vec3;

inline constexpr double pi = 3.14159265358979323846;

/// Volume of a sphere of diameter d.
inline double sphere_volume(double d) {
  return pi * d * d * d / 6.0;
}

// ---------------------------------------------------------------------------------------------
// Drag
// ---------------------------------------------------------------------------------------------

/// Superficial particle Reynolds number rho eps |u_s| d / mu.
inline double particle_reynolds(double slip_speed, double eps, double d, double rho, double mu) {
  return rho * eps * slip_speed * d / mu;
}

/// Schiller & Naumann (1933) drag coefficient, dissertation eq. 2-34: 24/Re (1 + 0.15 Re^0.687)
/// for Re <= 1000, 0.44 above (Newton regime).
double schiller_naumann_cd(double re);
/// Di Felice's (1994) single-particle coefficient (0.63 + 4.8/sqrt(Re))^2 (Dallavalle 1948).
double dallavalle_cd(double re);
/// Di Felice's exponent chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2), eq. 2-37 (3.7 at Re -> 0).
double di_felice_chi(double re);
/// Beetstra, van der Hoef & Kuipers (2007) dimensionless drag F(phi, Re) = F_d / (3 pi mu d U),
/// U = eps |u_s| the superficial slip, phi = 1 - eps, Re the superficial Reynolds number.
double beetstra_f(double phi, double re);

class DragModel {
 public:
  virtual ~DragModel() = default;
  virtual std::string name() const = 0;
  /// beta (kg/s) of F_d = beta (u_f - u_p) for slip speed |u_s| (m/s), fluid fraction eps,
  /// diameter d (m), fluid density rho (kg/m^3) and dynamic viscosity mu (Pa s).
  virtual double coefficient(double slip_speed, double eps, double d, double rho, double mu) const = 0;
  /// The drag force on the particle.
  Vec3 force(const Vec3& slip, double eps, double d, double rho, double mu) const {
    return coefficient(core::norm(slip), eps, d, rho, mu) * slip;
  }
};

/// F_d = 1/2 C_d rho A |u_s| u_s (eq. 2-31) with eq. 2-34 and Re = rho |u_s| d / mu; no eps.
/// beta = 3 pi mu d (C_d Re / 24).
class SchillerNaumann final : public DragModel {
 public:
  std::string name() const override { return "schiller_naumann"; }
  double coefficient(double slip_speed, double eps, double d, double rho, double mu) const override;
};

/// Di Felice (1994), eqs. 2-36/2-37: F_d = 1/2 C_d0 rho (pi d^2/4) eps^2 |u_s| u_s eps^(-chi),
/// C_d0 = (0.63 + 4.8/sqrt(Re))^2, Re superficial; beta = (pi mu d / 8) eps^(1-chi) (0.63 sqrt(Re) + 4.8)^2.
class DiFelice final : public DragModel {
 public:
  std::string name() const override { return "di_felice"; }
  double coefficient(double slip_speed, double eps, double d, double rho, double mu) const override;
};

/// Gidaspow (1994): Ergun (1952) for eps < 0.8, Wen & Yu (1966) above. Per particle
/// (beta_vol V_p / (1 - eps)):
///   eps < 0.8:  beta = V_p [150 (1 - eps) mu / (eps d^2) + 1.75 rho |u_s| / d]
///   eps >= 0.8: beta = 3 pi mu d (C_d Re/24) eps^(-2.65), C_d of eq. 2-34 at the superficial Re.
class Gidaspow final : public DragModel {
 public:
  static constexpr double switch_void_fraction = 0.8;
  std::string name() const override { return "gidaspow"; }
  double coefficient(double slip_speed, double eps, double d, double rho, double mu) const override;
};

/// Beetstra, van der Hoef & Kuipers (2007), lattice-Boltzmann fit for monodisperse arrays:
/// F_d = 3 pi mu d eps |u_s| F(phi, Re), i.e. beta = 3 pi mu d eps F.
class Beetstra final : public DragModel {
 public:
  std::string name() const override { return "beetstra"; }
  double coefficient(double slip_speed, double eps, double d, double rho, double mu) const override;
};

using DragModelRegistry = core::Registry<DragModel>;
const DragModelRegistry& drag_models();

// ---------------------------------------------------------------------------------------------
// Other interphase forces
// ---------------------------------------------------------------------------------------------

/// The fluid and how its pressure is defined (see the header comment on buoyancy).
struct FluidProperties {
  double density = 1000;      ///< rho_f, kg/m^3
  double viscosity = 1e-3;    ///< mu, Pa s
  Vec3 gravity{0, 0, -9.81};  ///< m/s^2
  /// true: grad p includes rho_f g (hydrostatic); false: p excludes it (erosim's cfd solver).
  bool pressure_includes_hydrostatic = false;
};

/// One particle and the fluid interpolated to it.
struct ParticleFluidState {
  double diameter = 0;       ///< m
  Vec3 velocity;             ///< u_p, m/s
  Vec3 angular_velocity;     ///< omega_p, rad/s
  Vec3 acceleration;         ///< du_p/dt (last step), m/s^2
  Vec3 fluid_velocity;       ///< u_f interstitial, m/s
  Vec3 pressure_gradient;    ///< grad p of the solver's pressure, Pa/m
  Vec3 fluid_vorticity;      ///< curl u_f, 1/s
  Vec3 fluid_acceleration;   ///< Du_f/Dt, m/s^2
  double void_fraction = 1;  ///< eps at the particle
};

struct ForceOptions {
  double virtual_mass_coefficient = 0.5;  ///< C_vm; 0.5 for an isolated sphere (potential flow)
};

class InterphaseForce {
 public:
  virtual ~InterphaseForce() = default;
  virtual std::string name() const = 0;
  virtual Vec3 force(const ParticleFluidState& s, const FluidProperties& f) const = 0;
  /// Whether the reaction goes into the fluid momentum source. The pressure-gradient and buoyancy
  /// forces do not: in the eps grad p formulation the fluid's share of the pressure force is the
  /// eps grad p term itself (Zhou et al. 2010, model A).
  virtual bool returned_to_fluid() const { return true; }
};

/// F_p = -V_p grad p (eq. 2-27).
class PressureGradientForce final : public InterphaseForce {
 public:
  std::string name() const override { return "pressure_gradient"; }
  Vec3 force(const ParticleFluidState& s, const FluidProperties& f) const override;
  bool returned_to_fluid() const override { return false; }
};

/// -rho_f V_p g when the pressure excludes the hydrostatic part, zero when it includes it.
class BuoyancyForce final : public InterphaseForce {
 public:
  std::string name() const override { return "buoyancy"; }
  Vec3 force(const ParticleFluidState& s, const FluidProperties& f) const override;
  bool returned_to_fluid() const override { return false; }
};

/// F_vm = C_vm rho_f V_p (Du_f/Dt - du_p/dt) (Crowe, Sommerfeld & Tsuji 1998, eq. 4.74); explicit,
/// with the particle acceleration of the previous step.
class VirtualMassForce final : public InterphaseForce {
 public:
  explicit VirtualMassForce(double c_vm) : c_vm_(c_vm) {}
  std::string name() const override { return "virtual_mass"; }
  Vec3 force(const ParticleFluidState& s, const FluidProperties& f) const override;

 private:
  double c_vm_;
};

/// Saffman (1965, 1968) shear lift: F = 1.615 d^2 sqrt(rho_f mu / |w|) (u_s x w), w = curl u_f
/// (6.46 mu a^2 |u_s| sqrt(G/nu) written with the diameter). Valid for Re_s << Re_G^(1/2) << 1.
class SaffmanLift final : public InterphaseForce {
 public:
  std::string name() const override { return "saffman_lift"; }
  Vec3 force(const ParticleFluidState& s, const FluidProperties& f) const override;
};

/// Magnus (rotation) lift, Rubinow & Keller (1961): F = pi a^3 rho_f Omega x (u_p - u_f)
/// = (pi/8) d^3 rho_f (u_s x Omega), Omega = omega_p - curl(u_f)/2 (rotation relative to the fluid).
class MagnusLift final : public InterphaseForce {
 public:
  std::string name() const override { return "magnus_lift"; }
  Vec3 force(const ParticleFluidState& s, const FluidProperties& f) const override;
};

using InterphaseForceRegistry = core::Registry<InterphaseForce, const ForceOptions&>;
const InterphaseForceRegistry& interphase_forces();

/// Check a list of non-drag force names (case key `key`): unknown names (valid ones listed),
/// duplicates, and gravity counted twice (buoyancy with a pressure that includes the hydrostatic
/// part). Throws core::InputError.
void check_force_list(const std::vector<std::string>& names, const FluidProperties& fluid,
                      const std::string& key);

/// The ModelInfo of both registries, for `erosim describe`.
std::vector<core::ModelInfo> interphase_model_infos();

/// The drag model called `name`; core::InputError at `key` listing the valid names otherwise.
std::unique_ptr<DragModel> make_drag_model(std::string_view name, const std::string& key);

/// One drag law plus the other forces of a run, evaluated for all particles: what the [forces]
/// phase of the coupled step does (coupling.hpp).
class ForceSet {
 public:
  /// Checks the names (make_drag_model, check_force_list) at `key` ("coupling").
  ForceSet(std::string_view drag, const std::vector<std::string>& forces, const ForceOptions& options,
           const FluidProperties& fluid, const std::string& key);

  struct Result {
    std::vector<double> beta;       ///< drag coefficient of each particle (kg/s)
    std::vector<Vec3> on_particle;  ///< drag + every force (N)
    std::vector<Vec3> to_fluid;     ///< drag + the forces returned to the fluid (N): momentum_source's F_i
  };
  void evaluate(const std::vector<ParticleFluidState>& states, Result& out) const;

  const DragModel& drag() const { return *drag_; }
  const FluidProperties& fluid() const { return fluid_; }

 private:
  std::unique_ptr<DragModel> drag_;
  std::vector<std::unique_ptr<InterphaseForce>> forces_;
  FluidProperties fluid_;
};

}  // namespace erosim::cfddem
