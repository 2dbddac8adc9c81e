// bench/cfddem_bed: a fluidised bed through the coupled CFD-DEM solver (issue 6, "Speed"): N sand
// grains of 1 mm (default 10 000) settled in a column, water from below at twice the minimum
// fluidisation velocity, 0.5 s simulated; prints the wall time split by phase (fluid, forces, DEM,
// void fraction, source). Aim: under 2 minutes on 2 cores.
//   build/bench/cfddem_bed [grains] [simulated_s]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "erosim/cfd/fv_mesh.hpp"
#include "erosim/cfddem/column.hpp"
#include "erosim/cfddem/coupled_solver.hpp"
#include "erosim/core/log.hpp"
#include "erosim/dem/packing.hpp"

using namespace erosim;

int main(int argc, char** argv) {
  const std::size_t grains = argc > 1 ? static_cast<std::size_t>(std::atol(argv[1])) : 10000;
  const double sim_time = argc > 2 ? std::atof(argv[2]) : 0.5;
  const double d = 1e-3, rho = 1000, mu = 1e-3, rho_p = 2650, g = 9.81;
  // Cross-section for a settled bed about 20 grains deep (solid fraction 0.58), cells of 3 d.
  const double bed_volume = static_cast<double>(grains) * M_PI * d * d * d / 6 / 0.58;
  const double side = std::sqrt(bed_volume / (20 * d));
  cfddem::ColumnGeometry geo;
  geo.nx = geo.ny = std::max(2, static_cast<int>(side / (3 * d)));
  geo.lx = geo.ly = geo.nx * 3 * d;
  geo.nz = 24;
  geo.lz = geo.nz * 3 * d;
  const mesh::Mesh mesh = cfddem::make_column_mesh(geo);
  const cfd::FvMesh fv(mesh);
  cfd::IncompressibleFlow flow(fv, mu / rho);
  // Ergun U_mf at eps 0.42 for 1 mm sand in water (bisection), run at 2 U_mf.
  const double e = 0.42;
  auto ergun = [&](double U) {
    return 150 * mu * (1 - e) * (1 - e) * U / (e * e * e * d * d) +
           1.75 * rho * (1 - e) * U * U / (e * e * e * d);
  };
  double lo = 0, hi = 1;
  for (int k = 0; k < 100; ++k)
    (ergun(0.5 * (lo + hi)) > (1 - e) * (rho_p - rho) * g ? hi : lo) = 0.5 * (lo + hi);
  const double umf = 0.5 * (lo + hi);
  flow.set_velocity_inlet("inlet", {0, 0, 2 * umf});
  flow.set_pressure_outlet("outlet", 0.0);

  dem::Material mat;
  mat.density = rho_p;
  mat.youngs_modulus = 1e7;
  dem::MaterialTable mt;
  mt.add(mat);
  mt.finalize();
  dem::Settings ds;
  ds.gravity = {0, 0, -g};
  ds.time_step = 5e-6;  // 0.2 Rayleigh time of 1 mm grains at E 1e7 Pa is 8.9 us
  ds.domain = cfddem::column_domain(geo, geo.lz);
  dem::Simulation sim(mt, ds);
  for (const auto& w : cfddem::column_walls(geo)) sim.walls().push_back(w);
  const std::vector<double> radii(grains, d / 2);
  dem::insert_without_overlap(sim, dem::Region::box({0, 0, 0}, {geo.lx, geo.ly, 2 * geo.lz}), radii, 0, rho_p,
                              3);
  sim.setup();
  core::Stopwatch settle_clock;
  dem::SettleCriteria sc;
  sc.max_time = 0.3;
  dem::settle(sim, sc);
  std::printf(
      "cfddem_bed: %zu grains of 1 mm, %d x %d x %d cells, U = 2 U_mf = %.2f mm/s, settled in %.1f s\n",
      sim.particles().size(), geo.nx, geo.ny, geo.nz, 2e3 * umf, settle_clock.seconds());

  cfddem::CoupledSettings s;
  s.fluid_time_step = 5e-4;  // 100 DEM steps per fluid step
  s.fluid = {rho, mu, {0, 0, -g}, false};
  s.drag = "di_felice";
  s.clear_fluid_patches = {"inlet"};
  cfddem::CoupledSolver solver(mesh, flow, sim, s);
  core::Stopwatch clock;
  const auto steps = static_cast<long>(std::lround(sim_time / s.fluid_time_step));
  for (long k = 0; k < steps; ++k) solver.step();
  const double wall = clock.seconds();
  const double dp =
      cfddem::patch_mean_pressure(flow, "inlet", rho) - cfddem::patch_mean_pressure(flow, "outlet", rho);
  const double weight = cfddem::solid_volume_of(sim.particles()) * (rho_p - rho) * g / (geo.lx * geo.ly);
  std::printf("simulated %.3g s in %.1f s wall; dP %.1f Pa (buoyant weight %.1f Pa), bed height %.1f mm\n",
              sim_time, wall, dp, weight, 1e3 * cfddem::bed_height(sim.particles()));
  std::printf("phases: %s\n", solver.timers().profile().c_str());
  return 0;
}
