#pragma once
// The pair contact kernel: one inline function template per slot combination (contact.hpp gives
// the equations and their sources). Used by the particle-particle and particle-wall loops alike:
// for walls R* = R and M* = m (dissertation §2.7.7, infinite wall radius and mass).
#include <cmath>
#include <numbers>

#include "erosim/dem/contact.hpp"
#include "erosim/dem/material.hpp"

namespace erosim::dem {

/// Geometry and kinematics of one contact, from i's side; n points from j (or the wall) to i.
struct ContactInput {
  Vec3 n;         ///< unit normal, j -> i
  double delta;   ///< overlap, > 0 when the surfaces interpenetrate
  double r_star;  ///< effective radius
  double m_star;  ///< effective mass
  double i_star;  ///< effective moment of inertia 1/(1/I_i + 1/I_j), for the rolling limiter
  double i_roll;  ///< rolling inertia 1/(1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2)) (Ai et al. 2011)
  double r_min;   ///< smaller radius (linear cohesion)
  Vec3 v_rel;     ///< velocity of i's surface point relative to j's at the contact
  Vec3 w_rel;     ///< w_i - w_j
};

/// Result: force on i (j gets the opposite), the tangential force (torques -a n x F_t) and the
/// rolling torque on i (j gets the opposite).
struct ContactOutput {
  Vec3 force;
  Vec3 f_tangential;
  Vec3 rolling_torque;
};

/// Largest negative overlap at which a contact can still carry force (JKR necks); 0 otherwise.
inline double contact_reach(const ContactModel& m, double r_star, const PairCoefficients& pc) {
  if (m.cohesion != CohesionKind::jkr || pc.cohesion_work <= 0) return 0.0;
  return -jkr_separation_overlap(r_star, pc.e_star, pc.cohesion_work);
}

/// Evaluate one contact. Returns false (and clears the history) when there is no contact.
/// Always inlined into the pair and wall loops: the input stays in registers and the quantities a
/// slot combination does not read (i_roll without EPSD, r_min without linear cohesion) are never
/// computed.
template <NormalKind N, RollingKind R, CohesionKind C>
[[gnu::always_inline]] inline bool contact_force(const ContactModel& m, const PairCoefficients& pc,
                                                 const ContactInput& in, ContactHistory& h, double dt,
                                                 ContactOutput& out) {
  const double delta = in.delta;
  double reach = 0.0;  // JKR necks hold down to delta_c < 0 once formed
  if constexpr (C == CohesionKind::jkr) {
    if (h.touching && pc.cohesion_work > 0)
      reach = jkr_separation_overlap(in.r_star, pc.e_star, pc.cohesion_work);
  }
  if (delta <= reach) {
    h = ContactHistory{};
    return false;
  }
  h.touching = 1;
  const Vec3& n = in.n;
  const double dpos = delta > 0 ? delta : 0.0;

  // Normal stiffness and elastic force (eq. 2-49, or a linear spring)
  double kn, f_el, contact_radius;
  if constexpr (N == NormalKind::hertz) {
    contact_radius = std::sqrt(dpos * in.r_star);
    kn = (4.0 / 3.0) * pc.e_star * contact_radius;
    f_el = kn * dpos;
  } else {
    contact_radius = std::sqrt(dpos * in.r_star);
    kn = m.linear_stiffness;
    f_el = kn * dpos;
  }
  // Cohesion
  double f_coh = 0.0;    // attractive part subtracted from the normal force
  double f_base = f_el;  // load the Coulomb and rolling limits scale with
  if constexpr (C == CohesionKind::linear) {
    f_coh = m.cohesion_factor * std::numbers::pi * pc.cohesion_work * in.r_min;
  } else if constexpr (C == CohesionKind::dmt) {
    const double f_po = 2.0 * std::numbers::pi * pc.cohesion_work * in.r_star;  // eq. 2-62
    f_coh = f_po;
    f_base = f_el + f_po;  // |F_dmt + 2 F_po| (LAMMPS GRANULAR convention)
  } else if constexpr (C == CohesionKind::jkr) {
    if (pc.cohesion_work > 0) {
      const double a = jkr_contact_radius(delta, in.r_star, pc.e_star, pc.cohesion_work);
      const double f_jkr = jkr_force(a, in.r_star, pc.e_star, pc.cohesion_work);  // eq. 2-60
      const double f_po = 1.5 * std::numbers::pi * pc.cohesion_work * in.r_star;
      f_coh = f_el - f_jkr;  // so that f_el - f_coh = F_JKR
      f_base = std::abs(f_jkr + 2.0 * f_po);
      if constexpr (N == NormalKind::hertz) contact_radius = a;
    }
  }

  // Damping (eqs. 2-50, 2-54; Tsuji et al. 1992); the choice is loop-invariant, so predicted.
  double eta_n = 0.0;
  if (kn > 0) {
    switch (m.damping) {
      case DampingKind::hertz_mindlin:
        eta_n = (N == NormalKind::hertz ? std::sqrt(5.0 * kn * in.m_star) : 2.0 * std::sqrt(kn * in.m_star)) *
                pc.damping_ratio;
        break;
      case DampingKind::tsuji:
        // Tsuji et al. (1992) write eta = alpha sqrt(m k) with m the mass of one of two equal
        // spheres, i.e. m = 2 M*; the alpha(e) fit reproduces the input restitution only so.
        eta_n = pc.tsuji_alpha * std::sqrt(2.0 * in.m_star * kn);
        break;
      case DampingKind::none:
        break;
    }
  }
  const double vn = dot(in.v_rel, n);
  const double fn = f_el - f_coh - eta_n * vn;
  out.force = n * fn;

  // Tangential stiffness: Mindlin K_t = 8 G* a (a = sqrt(delta R*), eq. 2-52)
  const double kt =
      N == NormalKind::hertz ? 8.0 * pc.g_star * contact_radius : m.tangential_stiffness_ratio * kn;
  out.f_tangential = Vec3{};
  if (m.tangential == TangentialKind::mindlin) {
    const Vec3 vt = in.v_rel - n * vn;
    // keep the stored spring in the current tangent plane, with its length (LAMMPS GRANULAR)
    const double s2_old = norm2(h.shear);
    Vec3 xi = h.shear - n * dot(h.shear, n);
    if (s2_old > 0) {
      const double s2_new = norm2(xi);
      if (s2_new > 0) xi *= std::sqrt(s2_old / s2_new);
    }
    xi += vt * dt;
    const double eta_t = kn > 0 ? eta_n * std::sqrt(kt / kn) : 0.0;  // eq. 2-53
    Vec3 ft = -(xi * kt) - vt * eta_t;
    const double ft_max = pc.friction * f_base;  // eq. 2-51
    const double ft2 = norm2(ft);
    if (ft2 > ft_max * ft_max) {
      const double ft_mag = std::sqrt(ft2);
      ft *= ft_max / ft_mag;
      xi = kt > 0 ? -(ft + vt * eta_t) * (1.0 / kt) : Vec3{};  // spring rescaled on slip
    }
    h.shear = xi;
    out.f_tangential = ft;
    out.force += ft;
  }

  // Rolling resistance
  out.rolling_torque = Vec3{};
  if constexpr (R != RollingKind::none) {
    const Vec3 wr = in.w_rel - n * dot(in.w_rel, n);  // relative rolling, twisting removed
    const double wr_mag = norm(wr);
    if constexpr (R == RollingKind::epsd) {
      // EPSD2 (LIGGGHTS; Ai et al. 2011 model C without the viscous part): k_r = 2.25 K_t mu_r^2 R*^2
      const double kr = 2.25 * kt * pc.rolling_friction * pc.rolling_friction * in.r_star * in.r_star;
      Vec3 mr = h.roll - n * dot(h.roll, n);
      mr -= wr * (kr * dt);
      const double mmax = pc.rolling_friction * in.r_star * f_base;
      const double m2 = norm2(mr);
      const bool plastic = m2 >= mmax * mmax;
      if (plastic && m2 > 0) mr *= mmax / std::sqrt(m2);
      h.roll = mr;
      out.rolling_torque = mr;
      // viscous part while the spring is elastic: C_r = 2 eta_r sqrt(I_r k_r) (Ai et al. 2011 eq. 14)
      if (!plastic) out.rolling_torque -= wr * (2.0 * m.rolling_damping_ratio * std::sqrt(in.i_roll * kr));
    } else if (wr_mag > 0) {
      double mag =
          R == RollingKind::force_proportional ? pc.rolling_friction * in.r_star * f_base : m.rolling_torque;
      // never reverse the relative rolling within one step (avoids chatter at rest)
      const double cap = in.i_star * wr_mag / dt;
      if (mag > cap) mag = cap;
      out.rolling_torque = wr * (-mag / wr_mag);
    }
  }
  return true;
}

/// Call f.template operator()<N, R, C>() for the model's slot combination: the dispatch point.
template <class F>
decltype(auto) dispatch_contact(const ContactModel& m, F&& f) {
  auto by_cohesion = [&]<NormalKind N, RollingKind R>() -> decltype(auto) {
    switch (m.cohesion) {
      case CohesionKind::linear:
        return f.template operator()<N, R, CohesionKind::linear>();
      case CohesionKind::jkr:
        return f.template operator()<N, R, CohesionKind::jkr>();
      case CohesionKind::dmt:
        return f.template operator()<N, R, CohesionKind::dmt>();
      default:
        return f.template operator()<N, R, CohesionKind::none>();
    }
  };
  auto by_rolling = [&]<NormalKind N>() -> decltype(auto) {
    switch (m.rolling) {
      case RollingKind::force_proportional:
        return by_cohesion.template operator()<N, RollingKind::force_proportional>();
      case RollingKind::constant_torque:
        return by_cohesion.template operator()<N, RollingKind::constant_torque>();
      case RollingKind::epsd:
        return by_cohesion.template operator()<N, RollingKind::epsd>();
      default:
        return by_cohesion.template operator()<N, RollingKind::none>();
    }
  };
  if (m.normal == NormalKind::linear) return by_rolling.template operator()<NormalKind::linear>();
  return by_rolling.template operator()<NormalKind::hertz>();
}

}  // namespace erosim::dem
