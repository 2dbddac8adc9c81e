#include "erosim/cfd/pimple.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "erosim/core/error.hpp"

namespace erosim::cfd {

double IncompressibleFlow::courant_number(double dt) const {
  const FvMesh& fv = *fv_;
  const Mesh& m = fv.mesh();
  std::vector<double> sum(fv.n_cells(), 0.0);
  for (label f = 0; f < fv.n_faces(); ++f) {
    sum[m.owner()[f]] += std::abs(phi[f]);
    if (f < fv.n_internal()) sum[m.neighbour()[f]] += std::abs(phi[f]);
  }
  double co = 0;
  for (label c = 0; c < fv.n_cells(); ++c)
    co = std::max(co, 0.5 * sum[c] / (m.cell_volumes()[c] * (alpha ? alpha->cells[c] : 1.0)) * dt);
  return co;
}

PimpleStepResult IncompressibleFlow::step(const PimpleControls& c) {
  const FvMesh& fv = *fv_;
  const Mesh& m = fv.mesh();
  const label nc = fv.n_cells(), ni = fv.n_internal(), nf = fv.n_faces();
  const auto& V = m.cell_volumes();
  auto solver_for = [](std::unique_ptr<LinearSolver>& s, std::string& key, const SolverControls& sc) {
    const std::string k = fmt::format("{}/{}/{}/{}/{}", sc.method, sc.preconditioner, sc.tolerance,
                                      sc.rel_tol, sc.max_iterations);
    if (!s || k != key) s = make_linear_solver(sc), key = k;
    return s.get();
  };
  LinearSolver* u_solver = solver_for(u_solver_, u_key_, c.u_solver);
  LinearSolver* p_solver = solver_for(p_solver_, p_key_, c.p_solver);
  LinearSolver* p_final = solver_for(p_final_solver_, p_final_key_, c.p_final_solver);
  U.update_inlet_outlet(phi);  // inlet-outlet patches by the sign of the current flux

  // ---- fluid fraction on cells and faces (1 without the hook) ----
  std::vector<double> a(nc, 1.0), af(nf, 1.0);
  if (alpha) {
    a = alpha->cells;
    af = fvc::interpolate(*alpha);
  }
  update_boundary_flux();
  for (label f = ni; f < nf; ++f) phi[f] *= af[f];

  // ---- first step: the flux from the initial velocity (pimpleFoam createPhi) ----
  if (old_.steps == 0) {
    bool zero = true;
    for (label f = 0; f < ni && zero; ++f) zero = phi[f] == 0.0;
    if (zero) {
      const std::vector<double> fl = fvc::flux(U);
      for (label f = 0; f < ni; ++f) phi[f] = af[f] * fl[f];
    }
    old_.alpha_last = a;
  }

  // ---- time step ----
  double dt = std::min(c.dt, c.max_dt);
  if (c.adjust_time_step) {
    const double co_per_dt = courant_number(1.0);
    if (old_.steps > 0) {
      const double co = co_per_dt * old_.dt;
      const double fmax = c.max_courant / std::max(co, 1e-300);
      dt = std::min(std::min({fmax, 1.0 + 0.1 * fmax, 1.2}) * old_.dt, c.max_dt);
    } else if (co_per_dt > 0) {
      dt = std::min(dt, c.max_courant / co_per_dt);
    }
  }
  if (!(dt > 0) || !std::isfinite(dt))
    throw core::NumericalError(fmt::format("PIMPLE at t = {:.6g} s: time step {} is not positive", time, dt));

  // ---- shift the time levels ----
  old_.U0 = std::move(old_.U);
  old_.phi0 = std::move(old_.phi);
  old_.alpha0 = std::move(old_.alpha);
  old_.U = U.cells;
  old_.phi = phi;
  old_.alpha = old_.alpha_last;
  old_.dt0 = old_.dt;
  old_.dt = dt;
  const bool three_levels = c.time_scheme == TimeScheme::backward && old_.steps >= 1;
  ++old_.steps;
  time += dt;

  // ddt coefficients: ddt(psi) = (c1 psi - c0 psi^n + c00 psi^{n-1}).
  double c1 = 1 / dt, c0 = 1 / dt, c00 = 0;
  if (three_levels) {
    const double dt0 = old_.dt0;
    const double ct = 1 + dt / (dt + dt0), ct00 = dt * dt / (dt0 * (dt + dt0));
    c1 = ct / dt, c0 = (ct + ct00) / dt, c00 = ct00 / dt;
  }
  const std::vector<double>& ao = old_.alpha;
  const std::vector<double>& aoo = three_levels ? old_.alpha0 : old_.alpha;
  std::vector<double> dadt(nc, 0.0);
  if (alpha)
    for (label i = 0; i < nc; ++i) dadt[i] = c1 * a[i] - c0 * ao[i] + c00 * aoo[i];
  std::vector<double> af2(nf);
  for (label f = 0; f < nf; ++f) af2[f] = af[f] * af[f];

  // ddtCorr pieces that do not change within the step: the old fluxes minus the flux of the old
  // velocities (interstitial), with OpenFOAM's coupling coefficient.
  std::vector<double> ddt_flux(ni, 0.0);
  if (c.ddt_correction) {
    const std::vector<double> afo = fvc::interpolate(ao, fv);
    auto level = [&](const std::vector<Vec3>& Ul, const std::vector<double>& phil,
                     const std::vector<double>& afl, std::vector<double>& out) {
      for (label f = 0; f < ni; ++f) {
        const double w = m.weights()[f];
        const double Uf = dot(w * Ul[m.owner()[f]] + (1 - w) * Ul[m.neighbour()[f]], m.face_areas()[f]);
        const double ph = phil[f] / afl[f];
        const double coeff = 1.0 - std::min(std::abs(ph - Uf) / (std::abs(ph) + 1e-300), 1.0);
        out[f] = coeff * (ph - Uf);
      }
    };
    std::vector<double> d0(ni);
    level(old_.U, old_.phi, afo, d0);
    for (label f = 0; f < ni; ++f) ddt_flux[f] = c0 * d0[f];
    if (three_levels) {
      const std::vector<double> afoo = fvc::interpolate(aoo, fv);
      level(old_.U0, old_.phi0, afoo, d0);
      for (label f = 0; f < ni; ++f) ddt_flux[f] -= c00 * d0[f];
    }
  }

  PimpleStepResult out;
  out.dt = dt;
  const bool turbulent = has_turbulence();
  bool final_next = c.outer_correctors <= 1;
  for (int outer = 1; outer <= std::max(1, c.outer_correctors); ++outer) {
    const bool final = final_next || outer == c.outer_correctors;
    ResidualRecord rec;
    rec.iteration = outer;
    const std::vector<double> p_prev = p.cells;

    // ---- momentum ----
    std::vector<double> nu_eff = nu_eff_faces();
    for (label f = 0; f < nf; ++f) nu_eff[f] *= af[f];
    FvMatrix<Vec3> UEqn = fvm::div(phi, U, c.convection, c.gradient) - fvm::laplacian(nu_eff, U);
    for (label i = 0; i < nc; ++i) {
      UEqn.diag[i] += c1 * a[i] * V[i];
      Vec3 s = c0 * ao[i] * old_.U[i];
      if (three_levels) s -= c00 * aoo[i] * old_.U0[i];
      UEqn.source[i] += V[i] * s;
      if (!momentum_sp.empty()) UEqn.diag[i] += momentum_sp[i] * V[i];
      if (!momentum_su.empty()) UEqn.source[i] += V[i] * momentum_su[i];
    }
    if (c.transposed_stress && turbulent) UEqn == transposed_stress(nu_eff_faces(), &af);
    UEqn.relax(final ? 1.0 : c.alpha_u);
    if (c.momentum_predictor) {
      const std::vector<Vec3> gradp = fvc::grad(p, c.gradient);
      FvMatrix<Vec3> eq = UEqn;
      std::vector<Vec3> mgp(nc);
      for (label i = 0; i < nc; ++i) mgp[i] = -a[i] * gradp[i];
      eq == mgp;
      const auto perf = eq.solve(*u_solver);
      rec.ux = perf[0].initial_residual, rec.uy = perf[1].initial_residual, rec.uz = perf[2].initial_residual;
      rec.u_iterations = perf[0].iterations + perf[1].iterations + perf[2].iterations;
      check_finite("U", old_.steps);
    }

    // ---- PISO pressure correctors ----
    std::vector<double> rAU = UEqn.A();
    for (double& v : rAU) v = 1.0 / v;
    const std::vector<double> rAUf = fvc::interpolate(rAU, fv);
    // PIMPLEC (consistent): rAtU = 1/(1/rAU - H1) in the pressure equation and the velocity
    // correction, the neighbours' share of the correction no longer dropped (as SIMPLEC).
    std::vector<double> rAtU = rAU, rAtUf = rAUf;
    if (c.consistent) {
      const std::vector<double> H1 = UEqn.H1();
      for (label i = 0; i < nc; ++i) rAtU[i] = 1.0 / (1.0 / rAU[i] - H1[i]);
      rAtUf = fvc::interpolate(rAtU, fv);
    }
    std::vector<double> gamma(nf);
    for (label f = 0; f < nf; ++f) gamma[f] = af2[f] * rAtUf[f];
    const int n_corr = std::max(1, c.correctors);
    for (int corr = 1; corr <= n_corr; ++corr) {
      std::vector<Vec3> HbyA = UEqn.H();
      for (label i = 0; i < nc; ++i) HbyA[i] *= rAU[i];
      std::vector<Vec3> gp_old;
      if (c.consistent) {
        gp_old = fvc::grad(p, c.gradient);
        for (label i = 0; i < nc; ++i) HbyA[i] -= ((rAU[i] - rAtU[i]) * a[i]) * gp_old[i];
      }
      VectorField HbyAf(fv, "HbyA");
      HbyAf.cells = HbyA;
      for (label f = ni; f < nf; ++f)
        HbyAf.boundary[f - ni] =
            U.bc_of_face(f) == BcType::fixed_value ? U.face_value(f) : HbyA[m.owner()[f]];
      std::vector<double> phiHbyA = fvc::flux(HbyAf);
      for (label f = 0; f < ni; ++f) phiHbyA[f] = af[f] * (phiHbyA[f] + rAUf[f] * ddt_flux[f]);
      for (label f = ni; f < nf; ++f)
        phiHbyA[f] = af[f] * (U.bc_of_face(f) == BcType::fixed_value ? dot(U.face_value(f), m.face_areas()[f])
                                                                     : phiHbyA[f]);
      if (c.consistent) {
        // snGrad p with its non-orthogonal part, as in SIMPLEC (simple.cpp): the pressure
        // Laplacian carries that part with rAtU.
        bool non_orth = false;
        for (label f = 0; f < ni && !non_orth; ++f) non_orth = norm2(fv.correction(f)) > 1e-20;
        std::vector<Vec3> gpc;
        if (non_orth) gpc = fvc::grad(p);
        for (label f = 0; f < ni; ++f) {
          const label P = m.owner()[f], N = m.neighbour()[f];
          double sn = (p.cells[N] - p.cells[P]) * m.delta_coeffs()[f];
          if (non_orth) {
            const double w = m.weights()[f];
            sn += dot(fv.correction(f), w * gpc[P] + (1 - w) * gpc[N]);
          }
          phiHbyA[f] += af2[f] * (rAtUf[f] - rAUf[f]) * m.face_mag_areas()[f] * sn;
        }
        for (label f = ni; f < nf; ++f)
          if (p.bc_of_face(f) == BcType::fixed_value && U.bc_of_face(f) != BcType::fixed_value) {
            const double sn = (p.face_value(f) - p.cells[m.owner()[f]]) * m.delta_coeffs()[f];
            phiHbyA[f] += af2[f] * (rAtUf[f] - rAUf[f]) * m.face_mag_areas()[f] * sn;
          }
      }
      std::vector<double> rhs = fvc::div(fv, phiHbyA);
      if (alpha)
        for (label i = 0; i < nc; ++i) rhs[i] += dadt[i];
      FvMatrix<double> pEqn(p);
      for (int no = 0; no <= c.non_orthogonal_correctors; ++no) {
        pEqn = fvm::laplacian(gamma, p, true);
        pEqn == rhs;
        if (!p_fixed_somewhere_) pEqn.set_reference(0, 0.0);
        const bool last = final && corr == n_corr && no == c.non_orthogonal_correctors;
        const auto perf = pEqn.solve(last ? *p_final : *p_solver);
        if (corr == 1 && no == 0) rec.p = perf[0].initial_residual;
        rec.p_iterations += perf[0].iterations;
        check_finite("p", old_.steps);
      }
      correct_flux(pEqn, phiHbyA, gamma);
      if (!final && c.alpha_p < 1.0) {
        for (label i = 0; i < nc; ++i) p.cells[i] = p_prev[i] + c.alpha_p * (p.cells[i] - p_prev[i]);
        p.correct_boundary();
      }
      const std::vector<Vec3> gp = fvc::grad(p, c.gradient);
      for (label i = 0; i < nc; ++i) {
        U.cells[i] = HbyA[i] - (rAtU[i] * a[i]) * gp[i];
        for (int k = 0; k < 3; ++k)
          if (!fv.directions()[k]) U.cells[i][k] = 0;
      }
      U.correct_boundary();
      check_finite("U", old_.steps);
    }
    if (turbulent && final) rec.turbulence = turbulence_correct_();

    // Continuity error: sum |div phi + ddt(alpha)| V relative to the boundary throughput (or
    // the total |phi| in a closed domain).
    const std::vector<double> d = fvc::div(fv, phi);
    double err = 0, scale = 0;
    for (label i = 0; i < nc; ++i) err += std::abs(d[i] + dadt[i]) * V[i];
    for (label f = ni; f < nf; ++f) scale += std::abs(phi[f]);
    if (scale <= 0)
      for (label f = 0; f < ni; ++f) scale += std::abs(phi[f]);
    rec.continuity = err / std::max(scale, 1e-300);

    if (outer == 1) out.first = rec;
    out.last = rec;
    out.outer_iterations = outer;
    if (final) break;
    if (c.outer_tolerance > 0 && std::max({rec.ux, rec.uy, rec.uz, rec.p}) < c.outer_tolerance)
      final_next = true;
  }
  old_.alpha_last = a;
  out.time = time;
  out.courant = courant_number(dt);
  return out;
}

TransientResult IncompressibleFlow::solve_transient(
    const PimpleControls& c, double end_time, const std::function<void(const PimpleStepResult&)>& monitor) {
  TransientResult r;
  // Land on end_time: a fixed step is shortened for the last step only when it overshoots by more
  // than round-off.
  while (time < end_time * (1 - 1e-12)) {
    PimpleControls cs = c;
    const double left = end_time - time;
    if (!c.adjust_time_step && c.dt > left * (1 + 1e-9)) cs.dt = left;
    if (c.adjust_time_step) cs.max_dt = std::min(c.max_dt, left);
    const PimpleStepResult s = step(cs);
    r.history.push_back(s);
    ++r.steps;
    if (monitor) monitor(s);
    const double worst = std::max({s.last.ux, s.last.uy, s.last.uz, s.last.p});
    if (!std::isfinite(worst) || worst > 1e10)
      throw core::NumericalError(fmt::format(
          "PIMPLE at t = {:.6g} s: residuals blew up (Ux {:.3g}, Uy {:.3g}, p {:.3g}). Likely cause: the "
          "time "
          "step is too large (Courant number {:.3g}); set a smaller dt or adjust_time_step with max_courant.",
          time, s.last.ux, s.last.uy, s.last.p, s.courant));
  }
  r.time = time;
  return r;
}

}  // namespace erosim::cfd
