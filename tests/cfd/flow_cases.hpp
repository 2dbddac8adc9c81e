#pragma once
// Shared set-ups of the verification flows (tests and validation runs).
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "erosim/cfd/simple.hpp"
#include "erosim/cfd/turbulence.hpp"
#include "erosim/mesh/block_mesh.hpp"

namespace erosim::cfd::testing {

/// `grading`: last / first cell height across (blockMesh simpleGrading; < 1 refines towards y = H).
inline mesh::BlockMesh2D duct_section(double L, double H, int nx, int ny, bool axis, double grading = 1) {
  mesh::BlockMesh2D bm;
  bm.add_patch("inlet", mesh::PatchType::patch);
  bm.add_patch("outlet", mesh::PatchType::patch);
  bm.add_patch("wall", mesh::PatchType::wall);
  bm.add_patch("axis", mesh::PatchType::symmetry);
  bm.add_block(
      mesh::rect_block(0, L, 0, H, nx, ny, 1, grading, {axis ? "axis" : "wall", "outlet", "wall", "inlet"}));
  return bm;
}

/// SIMPLEC (alpha_U 0.9, alpha_p 1) to 1e-6 with upwind convection, for fully developed duct flows
/// (pipe, channel): the converged convection term is zero whatever the scheme, and upwind keeps the
/// transient from rest stable on coarse meshes (linear upwind diverges with <= 10 radial cells).
inline SimpleControls developed_flow_controls(int max_iterations) {
  SimpleControls c;
  c.consistent = true, c.alpha_u = 0.9, c.alpha_p = 1.0, c.tolerance = 1e-6;
  c.max_iterations = max_iterations;
  c.convection = Convection::upwind;
  return c;
}

struct ProfileError {
  double l2 = 0;          ///< volume-weighted RMS of u_x - u_exact, over the bulk velocity
  double max = 0;         ///< max |u_x - u_exact| / U_b
  double flow_ratio = 0;  ///< computed / exact flow rate
  int iterations = 0;
  bool converged = false;
};

/// Fully developed laminar flow driven by the pressure difference G L between inlet and outlet
/// (both fixed pressure, zero-gradient velocity: consistent with du/dx = 0, so the discrete
/// solution differs from the exact one only by the discretisation across the duct):
///   plane channel (height H):  u = G / (2 nu) y (H - y),            Ub = G H^2 / (12 nu)
///   pipe (wall at R_w):        u = G / (4 nu) (R_w^2 - r^2),        Ub = G R_w^2 / (8 nu)
/// The wedge's flat wall face lies at R_w = R cos(theta/2) from the axis in the mid-plane, and
/// every radial distance of the wedge is the 2D one times cos(theta/2): the discrete problem is
/// the axisymmetric one of radius R_w, so the exact solution is taken with R_w.
inline ProfileError poiseuille(bool pipe, int ny, int nx, double nu, double G, const SimpleControls& c) {
  const double H = 1.0, L = 1.0;
  const mesh::BlockMesh2D bm = duct_section(L, H, nx, ny, pipe);
  const double theta = 5.0 * std::numbers::pi / 180;
  const mesh::Mesh m = pipe ? bm.wedge(theta) : bm.planar(H / ny);
  FvMesh fv(m);
  IncompressibleFlow flow(fv, nu);
  const double Rw = H * std::cos(0.5 * theta);
  auto exact = [&](double y) { return pipe ? G / (4 * nu) * (Rw * Rw - y * y) : G / (2 * nu) * y * (H - y); };
  const double Ub = pipe ? G * Rw * Rw / (8 * nu) : G * H * H / (12 * nu);
  flow.set_pressure_outlet("inlet", G * L);
  flow.set_pressure_outlet("outlet", 0.0);
  const SimpleResult r = flow.solve_steady(c);
  ProfileError e;
  e.iterations = r.iterations, e.converged = r.converged;
  double vol = 0;
  for (label i = 0; i < fv.n_cells(); ++i) {
    const Vec3 x = m.cell_centres()[i];
    const double d = (flow.U.cells[i].x - exact(x.y)) / Ub;
    const double V = m.cell_volumes()[i];
    e.l2 += d * d * V, vol += V;
    e.max = std::max(e.max, std::abs(d));
  }
  e.l2 = std::sqrt(e.l2 / vol);
  // Flow rate through the outlet against the exact one (Ub times the outlet area).
  const auto& P = m.patches()[m.find_patch("outlet")];
  double q = 0, area = 0;
  for (label f = P.start; f < P.end(); ++f) q += flow.phi[f], area += m.face_mag_areas()[f];
  e.flow_ratio = q / (Ub * area);
  return e;
}

/// Colebrook-White (1939): 1/sqrt(f) = -2 log10(k_s/(3.7 D) + 2.51/(Re sqrt(f))), solved by fixed-point
/// iteration (the same formula as geotech::friction_factor_colebrook; cfd does not link geotech).
inline double colebrook(double re, double rr) {
  double x = 8.0;  // 1/sqrt(f)
  for (int i = 0; i < 200; ++i) x = -2.0 * std::log10(rr / 3.7 + 2.51 * x / re);
  return 1.0 / (x * x);
}

struct PipeFriction {
  double reynolds = 0;        ///< U_b D / nu
  double friction = 0;        ///< 8 tau_w / (rho U_b^2), tau_w the wall treatment's mean
  double friction_force = 0;  ///< the same from the force balance tau_w = G R / 2
  double y_plus = 0;          ///< mean y+ of the wall cells
  double centre_ratio = 0;    ///< centreline velocity / U_b
  double k_wall_ratio = 0;    ///< k of the wall cells / (u_tau^2 / sqrt(C_mu)) (1 in equilibrium)
  double nu_t_max = 0;        ///< max nu_t / (u_tau R)
  int iterations = 0;
  bool converged = false;
};

/// Fully developed turbulent pipe flow (axisymmetric wedge, radius R): a short segment driven by
/// the kinematic pressure drop G L between inlet and outlet, zero-gradient velocity, k and epsilon
/// at both ends (as the Poiseuille set-up), `ny` uniform radial cells.
inline PipeFriction turbulent_pipe(double R, double G, double nu, int ny, const TurbulenceOptions& o,
                                   const SimpleControls& c, double U_guess,
                                   const std::function<void(const ResidualRecord&)>& monitor = {},
                                   double grading = 1) {
  const double L = 0.2 * R;
  const mesh::BlockMesh2D bm = duct_section(L, R, 2, ny, true, grading);
  const double theta = 5.0 * std::numbers::pi / 180;
  const mesh::Mesh m = bm.wedge(theta);
  FvMesh fv(m);
  IncompressibleFlow flow(fv, nu);
  flow.set_pressure_outlet("inlet", G * L);
  flow.set_pressure_outlet("outlet", 0.0);
  for (auto& u : flow.U.cells) u = Vec3{U_guess, 0, 0};
  flow.U.correct_boundary();
  KEpsilon ke(flow, o);
  ke.initialise(U_guess, 0.05, 0.07 * R);
  const SimpleResult r = flow.solve_steady(c, monitor);
  PipeFriction out;
  out.iterations = r.iterations, out.converged = r.converged;
  const auto& P = m.patches()[m.find_patch("outlet")];
  double q = 0, area = 0;
  for (label f = P.start; f < P.end(); ++f) q += flow.phi[f], area += m.face_mag_areas()[f];
  const double Ub = q / area;
  const double Rw = R * std::cos(0.5 * theta);
  const auto& W = m.patches()[m.find_patch("wall")];
  double tau = 0, yp = 0, aw = 0;
  for (label f = W.start; f < W.end(); ++f) {
    const double a = m.face_mag_areas()[f];
    tau += norm(ke.wall_shear_stress(f, 1.0)) * a, yp += ke.y_plus(f) * a, aw += a;
  }
  tau /= aw, yp /= aw;
  out.reynolds = Ub * 2 * Rw / nu;
  out.friction = 8 * tau / (Ub * Ub);
  out.friction_force = 8 * (G * Rw / 2) / (Ub * Ub);
  out.y_plus = yp;
  const double ut2 = G * Rw / 2;
  double kw = 0, umax = 0;
  int nw = 0;
  for (label f = W.start; f < W.end(); ++f) kw += ke.k.cells[m.owner()[f]], ++nw;
  for (label i = 0; i < fv.n_cells(); ++i) {
    umax = std::max(umax, flow.U.cells[i].x);
    out.nu_t_max = std::max(out.nu_t_max, flow.nu_t[i] / (std::sqrt(ut2) * Rw));
  }
  out.k_wall_ratio = kw / nw / (ut2 / std::sqrt(KEpsilon::Cmu));
  out.centre_ratio = umax / Ub;
  return out;
}

/// The same at a target Reynolds number and relative roughness k_s/D (pipe D = 1 m, nu = 1e-5):
/// the pressure gradient from Colebrook's f, G = 2 u_tau^2 / R with u_tau = U_b sqrt(f/8).
inline PipeFriction turbulent_pipe_at(double re, double rr, int ny, const SimpleControls& c,
                                      TurbulenceOptions o = {},
                                      const std::function<void(const ResidualRecord&)>& monitor = {},
                                      double grading = 1) {
  const double R = 0.5, nu = 1e-5, Ub = re * nu / (2 * R);
  const double ut2 = Ub * Ub * colebrook(re, rr) / 8;
  o.roughness_height = rr * 2 * R;
  return turbulent_pipe(R, 2 * ut2 / R, nu, ny, o, c, Ub, monitor, grading);
}

/// turbulent_pipe with any registered model (by registry name), initialised from 5 % intensity and
/// the length scale 0.07 R. k_wall_ratio uses the model's k (0 if it has none).
inline PipeFriction turbulent_pipe_model(const std::string& model, double R, double G, double nu, int ny,
                                         const TurbulenceOptions& o, const SimpleControls& c, double U_guess,
                                         const std::function<void(const ResidualRecord&)>& monitor = {},
                                         double grading = 1) {
  const double L = 0.2 * R;
  const mesh::BlockMesh2D bm = duct_section(L, R, 2, ny, true, grading);
  const double theta = 5.0 * std::numbers::pi / 180;
  const mesh::Mesh m = bm.wedge(theta);
  FvMesh fv(m);
  IncompressibleFlow flow(fv, nu);
  flow.set_pressure_outlet("inlet", G * L);
  flow.set_pressure_outlet("outlet", 0.0);
  for (auto& u : flow.U.cells) u = Vec3{U_guess, 0, 0};
  flow.U.correct_boundary();
  const auto turb = turbulence_models().find(model)->make(flow, o);
  turb->initialise(U_guess, 0.05, 0.07 * R);
  const SimpleResult r = flow.solve_steady(c, monitor);
  PipeFriction out;
  out.iterations = r.iterations, out.converged = r.converged;
  const auto& P = m.patches()[m.find_patch("outlet")];
  double q = 0, area = 0;
  for (label f = P.start; f < P.end(); ++f) q += flow.phi[f], area += m.face_mag_areas()[f];
  const double Ub = q / area;
  const double Rw = R * std::cos(0.5 * theta);
  const auto& W = m.patches()[m.find_patch("wall")];
  double tau = 0, yp = 0, aw = 0, kw = 0;
  int nw = 0;
  for (label f = W.start; f < W.end(); ++f) {
    const double a = m.face_mag_areas()[f];
    tau += norm(turb->wall_shear_stress(f, 1.0)) * a, yp += turb->y_plus(f) * a, aw += a;
    if (const ScalarField* k = turb->turbulent_kinetic_energy()) kw += k->cells[m.owner()[f]], ++nw;
  }
  tau /= aw, yp /= aw;
  out.reynolds = Ub * 2 * Rw / nu;
  out.friction = 8 * tau / (Ub * Ub);
  out.friction_force = 8 * (G * Rw / 2) / (Ub * Ub);
  out.y_plus = yp;
  const double ut2 = G * Rw / 2;
  double umax = 0;
  for (label i = 0; i < fv.n_cells(); ++i) {
    umax = std::max(umax, flow.U.cells[i].x);
    out.nu_t_max = std::max(out.nu_t_max, flow.nu_t[i] / (std::sqrt(ut2) * Rw));
  }
  out.k_wall_ratio = nw > 0 ? kw / nw / (ut2 / std::sqrt(0.09)) : 0.0;
  out.centre_ratio = umax / Ub;
  return out;
}

/// turbulent_pipe_at with any registered model.
inline PipeFriction turbulent_pipe_model_at(const std::string& model, double re, double rr, int ny,
                                            const SimpleControls& c, TurbulenceOptions o = {},
                                            const std::function<void(const ResidualRecord&)>& monitor = {},
                                            double grading = 1) {
  const double R = 0.5, nu = 1e-5, Ub = re * nu / (2 * R);
  const double ut2 = Ub * Ub * colebrook(re, rr) / 8;
  o.roughness_height = rr * 2 * R;
  return turbulent_pipe_model(model, R, 2 * ut2 / R, nu, ny, o, c, Ub, monitor, grading);
}

struct ChannelFlow {
  double re_tau = 0;         ///< u_tau h / nu with u_tau from the force balance
  double ub_plus = 0;        ///< U_b / u_tau, u_tau^2 = G h (imposed)
  double cf = 0;             ///< tau_w / (rho U_b^2 / 2) with tau_w the wall treatment's mean
  double cf_force = 0;       ///< the same from the force balance, 2 / U_b+^2
  double uc_plus = 0;        ///< centreline velocity / u_tau
  double y_plus = 0;         ///< mean y+ of the wall cells
  std::vector<double> y, u;  ///< profile: wall distance and velocity of the cells (one column)
  int iterations = 0;
  bool converged = false;
};

/// Fully developed plane turbulent channel, half-height h (2D planar: the wall at y = h, symmetry
/// at y = 0), a short segment (2 cells) driven by the kinematic pressure drop G L with fixed
/// pressures at both ends and zero-gradient U, k, eps/omega (as turbulent_pipe). With the
/// imposed u_tau = sqrt(G h): Re_tau = u_tau h / nu. `grading` < 1 refines towards the wall.
inline ChannelFlow turbulent_channel(const std::string& model, double re_tau, int ny, const SimpleControls& c,
                                     TurbulenceOptions o = {}, double grading = 1,
                                     double ub_plus_guess = 18) {
  const double h = 1.0, ut = 1.0, nu = ut * h / re_tau, G = ut * ut / h, L = 0.2 * h;
  const mesh::BlockMesh2D bm = duct_section(L, h, 2, ny, true, grading);
  const mesh::Mesh m = bm.planar(h / ny);
  FvMesh fv(m);
  IncompressibleFlow flow(fv, nu);
  flow.set_pressure_outlet("inlet", G * L);
  flow.set_pressure_outlet("outlet", 0.0);
  const double U_guess = ub_plus_guess * ut;
  for (auto& u : flow.U.cells) u = Vec3{U_guess, 0, 0};
  flow.U.correct_boundary();
  const auto turb = turbulence_models().find(model)->make(flow, o);
  turb->initialise(U_guess, 0.05, 0.07 * 2 * h);
  const SimpleResult r = flow.solve_steady(c);
  ChannelFlow out;
  out.iterations = r.iterations, out.converged = r.converged;
  const auto& P = m.patches()[m.find_patch("outlet")];
  double q = 0, area = 0;
  for (label f = P.start; f < P.end(); ++f) q += flow.phi[f], area += m.face_mag_areas()[f];
  const double Ub = q / area;
  const auto& W = m.patches()[m.find_patch("wall")];
  double tau = 0, yp = 0, aw = 0;
  for (label f = W.start; f < W.end(); ++f) {
    const double a = m.face_mag_areas()[f];
    tau += norm(turb->wall_shear_stress(f, 1.0)) * a, yp += turb->y_plus(f) * a, aw += a;
  }
  tau /= aw, yp /= aw;
  out.re_tau = re_tau;
  out.ub_plus = Ub / ut;
  out.cf = tau / (0.5 * Ub * Ub);
  out.cf_force = ut * ut / (0.5 * Ub * Ub);
  out.y_plus = yp;
  double umax = 0;
  for (label i = 0; i < fv.n_cells(); ++i) {
    umax = std::max(umax, flow.U.cells[i].x);
    if (m.cell_centres()[i].x < L / 2)
      out.y.push_back(h - m.cell_centres()[i].y), out.u.push_back(flow.U.cells[i].x);
  }
  out.uc_plus = umax / ut;
  return out;
}

}  // namespace erosim::cfd::testing
