// Steady-solver profile (not a test): the laboratory JET (mesh::make_jet_mesh, default geometry and
// mesh controls, k-epsilon, 4 m/s at the nozzle) or a k-epsilon pipe, run for a fixed number of
// SIMPLE iterations (or to a tolerance), printing the time per iteration split by phase, cells per
// second and the residuals. Used to profile the solver (perf record ./flow_profile jet 100) and to
// measure the speed-up of assembly and linear solvers (docs/validation.md "Solver speed").
//
//   flow_profile [jet|pipe] [iterations] [refinement] [tolerance]
// OMP_NUM_THREADS sets the thread count.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numbers>
#include <string>

#include "erosim/cfd/simple.hpp"
#include "erosim/cfd/turbulence.hpp"
#include "erosim/mesh/generators.hpp"

using namespace erosim;
using namespace erosim::cfd;

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "jet";
  const int iterations = argc > 2 ? std::atoi(argv[2]) : 100;
  const double refinement = argc > 3 ? std::atof(argv[3]) : 1.0;
  const double tolerance = argc > 4 ? std::atof(argv[4]) : 0.0;
  const double nu = 1e-6;
  const int every = std::getenv("EVERY") ? std::atoi(std::getenv("EVERY")) : 50;

  mesh::Mesh m;
  double U0 = 4.0;
  if (which == "jet") {
    mesh::JetGeometry g;
    mesh::MeshControls mc;
    mc.refinement = refinement;
    const double y1 = mesh::first_cell_height(mc, U0, g.nozzle_diameter, nu);
    m = mesh::make_jet_mesh(g, mc, y1);
  } else {
    mesh::PipeGeometry g;
    mesh::MeshControls mc;
    mc.refinement = refinement;
    mc.target_y_plus = 50;
    U0 = 1.0;
    const double y1 = mesh::first_cell_height(mc, U0, g.diameter, nu);
    m = mesh::make_pipe_mesh(g, mc, y1);
  }
  FvMesh fv(m);
  IncompressibleFlow flow(fv, nu);
  double U_in = U0;
  if (which == "jet") {
    const mesh::JetGeometry g;
    U_in = U0 * std::pow(g.nozzle_diameter / g.supply_diameter, 2);
    flow.set_velocity_inlet("inlet", Vec3{-U_in, 0, 0});
  } else {
    flow.set_velocity_inlet("inlet", Vec3{U_in, 0, 0});
  }
  flow.set_pressure_outlet("outlet", 0.0);
  TurbulenceOptions o;
  KEpsilon ke(flow, o);
  // As GeometryFlow sets it up: interior from the reference velocity, inlet k and epsilon fixed.
  const double l = 0.07 * (which == "jet" ? 0.05 : 0.1016);
  ke.initialise(U0, 0.05, l);
  const double k_in = 1.5 * std::pow(0.05 * U_in, 2);
  ke.k.set_fixed("inlet", k_in);
  ke.epsilon.set_fixed("inlet", std::pow(KEpsilon::Cmu, 0.75) * std::pow(k_in, 1.5) / l);
  SimpleControls c;
  c.consistent = true;
  c.alpha_u = 0.9, c.alpha_p = 1.0;
  c.max_iterations = iterations;
  c.tolerance = tolerance > 0 ? tolerance : 1e-30;
  if (std::getenv("UPWIND")) c.convection = Convection::upwind;
  if (std::getenv("SIMPLE")) c.consistent = false, c.alpha_u = 0.7, c.alpha_p = 0.3;
  if (const char* e = std::getenv("ALPHA_U")) c.alpha_u = std::atof(e);
  if (const char* e = std::getenv("ALPHA_P")) c.alpha_p = std::atof(e);
  if (const char* e = std::getenv("P_PRECOND")) c.p_solver.preconditioner = e;
  if (const char* e = std::getenv("U_PRECOND")) c.u_solver.preconditioner = e;
  if (const char* e = std::getenv("P_RELTOL")) c.p_solver.rel_tol = std::atof(e);

  std::printf("%s: %d cells, %d faces, %d threads\n", which.c_str(), fv.n_cells(), fv.n_faces(),
              omp_get_max_threads());
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  const SimpleResult r = flow.solve_steady(c, [&](const ResidualRecord& rec) {
    if (rec.iteration % every == 0 || rec.iteration == 1)
      std::printf("  it %5d  Ux %.3e Uy %.3e p %.3e k-eps %.3e cont %.3e  (U %d, p %d linear iterations)\n",
                  rec.iteration, rec.ux, rec.uy, rec.p, rec.turbulence, rec.continuity, rec.u_iterations,
                  rec.p_iterations);
  });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // CPU time (all threads) as well: on a shared machine the wall time includes waiting for a core.
  const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::printf(
      "iterations %d  converged %d  wall %.3f s  cpu %.3f s  %.2f it/s (wall)  %.2f it/s (cpu)  %.3g "
      "cell-iterations/s (cpu)\n",
      r.iterations, r.converged ? 1 : 0, s, cpu, r.iterations / s, r.iterations / cpu,
      r.iterations * double(fv.n_cells()) / cpu);
  double umax = 0;
  for (const auto& u : flow.U.cells) umax = std::max(umax, norm(u));
  std::printf("max |U| %.4f m/s\n", umax);
  return 0;
}
