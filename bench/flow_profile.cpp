// Steady-solver profile (not a test): the laboratory JET (mesh::make_jet_mesh, default geometry and
// mesh controls, k-epsilon, 4 m/s at the nozzle) or a k-epsilon pipe, run for a fixed number of
// SIMPLE iterations (or to a tolerance), printing the time per iteration split by phase, cells per
// second and the residuals. Used to profile the solver (perf record ./flow_profile jet 100) and to
// measure the speed-up of assembly and linear solvers (docs/validation.md "Solver speed").
//
//   flow_profile [jet|pipe] [iterations] [refinement] [tolerance] [--warm]
// OMP_NUM_THREADS sets the thread count. Environment: SIMPLE=1 (SIMPLE 0.7/0.3 instead of SIMPLEC
// 0.9/1), ALPHA_U, ALPHA_P, UPWIND=1, SWITCH_AFTER=N (the first N iterations with SIMPLE 0.7/0.3,
// then the chosen controls: the cold-start strategy of SIMPLEC), TURB_ALPHA (k-epsilon
// under-relaxation, default 0.7), EVERY (print interval), DIAG=1 (one iteration, then the cells with
// the largest continuity error).
//
// --warm (JET): the scour loop's re-solve. The flow is first converged to `tolerance` (default
// 1e-4, GeometryFlow's) with SIMPLE 0.7/0.3, or read from WARM_STATE (a file this mode writes:
// repeat runs skip the cold solve); then the soil patch is dented by a Gaussian crater of depth
// DENT_MM (0.2 mm) and 1/e radius one nozzle diameter, moved with mesh_motion_solvers()
// "inverse_distance" as the scour loop does, and the flow re-solved from the old fields with the
// controls above (default SIMPLE 0.7/0.3; WARM_SIMPLEC=1: SIMPLEC 0.9/1). Prints the iterations
// and the CPU seconds of the re-solve, and the peak soil shear stress every EVERY iterations.
// COLD_TOL: tolerance of the cold solve (default: `tolerance`).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <numbers>
#include <string>

#include "erosim/cfd/simple.hpp"
#include "erosim/cfd/turbulence.hpp"
#include "erosim/mesh/generators.hpp"
#include "erosim/mesh/motion.hpp"

using namespace erosim;
using namespace erosim::cfd;

namespace {
// Raw dump of the fields a warm start reads (the scour loop's CfdShearSource::state, reduced).
template <class T>
void dump(std::fstream& f, std::vector<T>& v, bool write) {
  if (write)
    f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  else
    f.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
bool state_io(const std::string& file, IncompressibleFlow& flow, KEpsilon& ke, bool write) {
  std::fstream f(file, write ? std::ios::out | std::ios::binary : std::ios::in | std::ios::binary);
  if (!f) return false;
  dump(f, flow.U.cells, write), dump(f, flow.U.boundary, write), dump(f, flow.p.cells, write);
  dump(f, flow.p.boundary, write), dump(f, flow.phi, write), dump(f, flow.nu_t, write);
  dump(f, flow.nu_t_boundary, write), dump(f, ke.k.cells, write), dump(f, ke.k.boundary, write);
  dump(f, ke.epsilon.cells, write), dump(f, ke.epsilon.boundary, write);
  return static_cast<bool>(f);
}
double cpu_seconds() {
  return double(std::clock()) / CLOCKS_PER_SEC;
}
}  // namespace

int main(int argc, char** argv) {
  bool warm = false;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--warm") {
      warm = true;
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      break;
    }
  const std::string which = argc > 1 ? argv[1] : "jet";
  const int iterations = argc > 2 ? std::atoi(argv[2]) : 100;
  const double refinement = argc > 3 ? std::atof(argv[3]) : 1.0;
  const double tolerance = argc > 4 ? std::atof(argv[4]) : (warm ? 1e-4 : 0.0);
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
  if (const char* e = std::getenv("TURB_ALPHA")) o.alpha = std::atof(e);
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
  // Peak wall shear stress on the soil (Pa, water): what the scour loop takes from the flow.
  const int soil = m.find_patch("soil");
  auto peak_shear = [&] {
    double tmax = 0;
    if (soil >= 0)
      for (label f = m.patches()[soil].start; f < m.patches()[soil].end(); ++f)
        tmax = std::max(tmax, norm(flow.wall_shear_stress(f, 998.2)));
    return tmax;
  };
  auto print = [&](const ResidualRecord& rec) {
    if (rec.iteration % every == 0 || rec.iteration == 1)
      std::printf(
          "  it %5d  Ux %.3e Uy %.3e p %.3e k-eps %.3e cont %.3e  (U %d, p %d linear iterations)  "
          "peak tau %.5f Pa\n",
          rec.iteration, rec.ux, rec.uy, rec.p, rec.turbulence, rec.continuity, rec.u_iterations,
          rec.p_iterations, peak_shear());
  };
  // SWITCH_AFTER=N: N iterations of SIMPLE 0.7/0.3, then the controls c.
  const int switch_after = std::getenv("SWITCH_AFTER") ? std::atoi(std::getenv("SWITCH_AFTER")) : 0;
  auto run = [&](const SimpleControls& cc) {
    SimpleResult r;
    if (switch_after > 0) {
      SimpleControls s0 = cc;
      s0.consistent = false, s0.alpha_u = 0.7, s0.alpha_p = 0.3;
      s0.max_iterations = std::min(switch_after, cc.max_iterations);
      r = flow.solve_steady(s0, print);
      if (r.converged || r.iterations >= cc.max_iterations) return r;
    }
    SimpleControls s1 = cc;
    s1.max_iterations -= r.iterations;
    const int off = r.iterations;
    const SimpleResult r2 = flow.solve_steady(s1, [&](const ResidualRecord& rec) {
      ResidualRecord q = rec;
      q.iteration += off;
      print(q);
    });
    r.iterations += r2.iterations;
    r.converged = r2.converged;
    return r;
  };
  if (warm) {
    if (which != "jet") {
      std::fprintf(stderr, "--warm: jet only\n");
      return 2;
    }
    const char* state = std::getenv("WARM_STATE");
    if (!(state && state_io(state, flow, ke, false))) {
      SimpleControls cold = c;
      cold.consistent = false, cold.alpha_u = 0.7, cold.alpha_p = 0.3;
      cold.max_iterations = 20000;
      if (const char* e = std::getenv("COLD_TOL")) cold.tolerance = std::atof(e);
      const double t0c = cpu_seconds();
      const SimpleResult rc = flow.solve_steady(cold, print);
      std::printf("cold SIMPLE 0.7/0.3: iterations %d converged %d cpu %.2f s\n", rc.iterations,
                  rc.converged ? 1 : 0, cpu_seconds() - t0c);
      if (state) state_io(state, flow, ke, true);
    } else {
      std::printf("warm state read from %s\n", state);
    }
    std::printf("before the dent: peak soil shear %.5f Pa\n", peak_shear());
    // The crater: soil points displaced along their normals (into the soil) by a Gaussian dent.
    const double dent = (std::getenv("DENT_MM") ? std::atof(std::getenv("DENT_MM")) : 0.2) * 1e-3;
    const mesh::JetGeometry g;
    mesh::MeshMotionOptions mo;
    mo.moving_patches = {"soil"};
    auto motion = mesh::mesh_motion_solvers().create("inverse_distance", m, mo);
    mesh::BoundaryDisplacement bd;
    bd.points = mesh::patch_points(m, {"soil"});
    const std::vector<Vec3> nrm = mesh::boundary_point_normals(m, {"soil"}, bd.points);
    for (std::size_t i = 0; i < bd.points.size(); ++i) {
      const Vec3 x = m.points()[bd.points[i]];
      const double r2 = (x.y * x.y + x.z * x.z) / (g.nozzle_diameter * g.nozzle_diameter);
      bd.displacement.push_back(dent * std::exp(-r2) * nrm[i]);
    }
    m.move_points(motion->solve(bd));
    fv.update();
    if (std::getenv("WARM_SIMPLEC"))
      c.consistent = true, c.alpha_u = 0.9, c.alpha_p = 1.0;
    else
      c.consistent = false, c.alpha_u = 0.7, c.alpha_p = 0.3;
    if (const char* e = std::getenv("WARM_ALPHA_U")) c.alpha_u = std::atof(e);
    if (const char* e = std::getenv("WARM_ALPHA_P")) c.alpha_p = std::atof(e);
    std::printf("dent %.3g mm; re-solve with %s %.2f/%.2f to %.1e\n", dent * 1e3,
                c.consistent ? "SIMPLEC" : "SIMPLE", c.alpha_u, c.alpha_p, c.tolerance);
  }
  if (std::getenv("DIAG")) {
    // One iteration, then the cells with the largest continuity error |div phi| V.
    flow.iterate(c, 1);
    const std::vector<double> d = fvc::div(fv, flow.phi);
    std::vector<label> order(static_cast<std::size_t>(fv.n_cells()));
    for (label i = 0; i < fv.n_cells(); ++i) order[static_cast<std::size_t>(i)] = i;
    std::partial_sort(order.begin(), order.begin() + 8, order.end(), [&](label a, label b) {
      return std::abs(d[a]) * m.cell_volumes()[a] > std::abs(d[b]) * m.cell_volumes()[b];
    });
    double tot = 0;
    for (label i = 0; i < fv.n_cells(); ++i) tot += std::abs(d[i]) * m.cell_volumes()[i];
    std::printf("total |div phi| V %.4e\n", tot);
    for (int j = 0; j < 8; ++j) {
      const label i = order[static_cast<std::size_t>(j)];
      const Vec3 x = m.cell_centres()[i];
      std::printf("  cell %d at (%.4g, %.4g) mm: |div phi| V %.4e\n", i, x.x * 1e3, x.y * 1e3,
                  std::abs(d[i]) * m.cell_volumes()[i]);
    }
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  const SimpleResult r = run(c);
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
  std::printf("max |U| %.4f m/s  peak soil shear %.5f Pa\n", umax, peak_shear());
  return 0;
}
