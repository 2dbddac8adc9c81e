#include "erosim/cfd/wall_treatment.hpp"

#include <algorithm>
#include <cmath>

namespace erosim::cfd {

namespace {

// Spalding's tail (1/E)[f_r exp(k u+) - 1 - k u+ - (k u+)^2/2 - (k u+)^3/6] and its u+ derivative.
// With origin_shift the constant (fr - 1)/E = d0+ is moved to the left-hand side (y+ + d0+).
void spalding_tail(double up, double kappa, double E, double fr, double& t, double& dt,
                   bool origin_shift = false) {
  const double x = kappa * up;
  const double ex = fr * std::exp(x);
  t = (ex - 1 - x - x * x / 2 - x * x * x / 6 - (origin_shift ? fr - 1 : 0.0)) / E;
  dt = kappa * (ex - 1 - x - x * x / 2) / E;
}

}  // namespace

double spalding_u_tau(double U_t, double y, double nu, double kappa, double E, double fr, bool origin_shift) {
  if (U_t <= 0 || y <= 0) return 0.0;
  // With Re_y = U_t y / nu and y+ = Re_y / u+, Spalding's law is g(u+) = u+ + tail(u+) - Re_y/u+
  // = 0; g increases monotonically, g(0+) < 0 and g(sqrt(Re_y)) = tail >= 0: a bracketed root.
  const double re_y = U_t * y / nu;
  double lo = 0.0, hi = std::sqrt(re_y), up = hi;
  for (int it = 0; it < 100; ++it) {
    double t, dt;
    spalding_tail(up, kappa, E, fr, t, dt, origin_shift);
    const double g = up + t - re_y / up;
    if (g > 0)
      hi = up;
    else
      lo = up;
    const double dg = 1 + dt + re_y / (up * up);
    double next = up - g / dg;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - up) < 1e-12 * up) {
      up = next;
      break;
    }
    up = next;
  }
  return U_t / up;
}

double roughness_factor(double ks_plus, double Cs) {
  if (ks_plus < 2.25) return 1.0;
  if (ks_plus < 90.0)
    return std::pow((ks_plus - 2.25) / 87.75 + Cs * ks_plus, std::sin(0.4258 * (std::log(ks_plus) - 0.811)));
  return 1.0 + Cs * ks_plus;
}

double spalding_dudy_plus(double u_plus, double kappa, double E, double fr) {
  double t, dt;
  spalding_tail(u_plus, kappa, E, fr, t, dt);
  return 1.0 / (1.0 + dt);  // y+ = u+ + tail(u+)  ->  dy+/du+ = 1 + tail'
}

double WallLawConstants::roughness_of(const std::string& patch) const {
  for (const auto& [name, ks] : patch_roughness)
    if (name == patch) return ks;
  return roughness_height;
}

std::vector<WallFaceLaw> evaluate_wall_law(const IncompressibleFlow& fl, const WallLawConstants& c) {
  const FvMesh& fv = fl.fv();
  const Mesh& m = fv.mesh();
  const double nu = fl.nu(), kap = c.kappa, E = c.E;
  std::vector<double> ks_of_patch;
  for (const auto& P : m.patches()) ks_of_patch.push_back(c.roughness_of(P.name));
  std::vector<WallFaceLaw> out;
  for (label f = fv.n_internal(); f < fv.n_faces(); ++f) {
    if (fv.type(f) != PatchType::wall) continue;
    WallFaceLaw w;
    w.face = f, w.cell = m.owner()[f];
    w.y = 1.0 / m.delta_coeffs()[f];
    const Vec3 n = fv.normal(f);
    const Vec3 du = fl.U.cells[w.cell] - fl.U.face_value(f);
    w.U_t = norm(du - dot(du, n) * n);
    // k_s+ from the law's own u_tau (a fixed point, contracting since u_tau falls slowly with f_r):
    // taking u* from k_P instead couples f_r to the k equation and oscillates where f_r changes
    // quickly with k_s+ (the transitional range).
    const double ks = ks_of_patch[fv.patch(f)];
    double fr = 1.0, ut = spalding_u_tau(w.U_t, w.y, nu, kap, E, fr, c.origin_shift);
    if (ks > 0)
      for (int it = 0; it < 50; ++it) {
        const double fr_new = roughness_factor(ut * ks / nu, c.roughness_constant);
        const double ut_new = spalding_u_tau(w.U_t, w.y, nu, kap, E, fr_new, c.origin_shift);
        const bool done = std::abs(ut_new - ut) < 1e-10 * ut;
        fr = fr_new, ut = ut_new;
        if (done) break;
      }
    w.u_tau = ut, w.f_r = fr, w.ks_plus = ut * ks / nu;
    const double tau_w = ut * ut;
    w.nu_t_wall = w.U_t > 0 ? std::max(0.0, tau_w * w.y / w.U_t - nu) : 0.0;
    w.dudy_plus = ut > 0 ? spalding_dudy_plus(w.U_t / ut, kap, E, fr) : 1.0;
    // Production from the profile: G = tau_turb dU/dy, tau_turb = tau_w (1 - du+/dy+) and
    // dU/dy = (u_tau^2/nu) du+/dy+ -> u_tau^3/(kappa y) in the log layer, 0 in the sublayer.
    const double dUdy = tau_w / nu * w.dudy_plus;
    w.G = tau_w * (1.0 - w.dudy_plus) * dUdy;
    out.push_back(w);
  }
  return out;
}

}  // namespace erosim::cfd
