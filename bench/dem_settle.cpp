// DEM settle benchmark (issue 5, bench/): N monodisperse 5 mm spheres (rho 2650, E 1e7 Pa, nu 0.3,
// e 0.5, mu 0.5, mu_r 0.1), Hertz-Mindlin with history and rolling friction, gravity, a box of 5
// walls whose footprint scales with N (0.1 x 0.05 m at N = 10k), dt = 4.45e-5 s, skin 1.25 mm: the
// same case as the LIGGGHTS input in bench/peers/settle.in. Settle, then time a fixed number of
// steps on each thread count and print particle-steps per second.
//
//   dem_settle [--n 10000] [--init init_N10000.data] [--settle 12000] [--steps 2000]
//              [--threads 1,2] [--rolling cdt|epsd] [--sort K] [--save-state F] [--load-state F]
// --warm W: untimed steps before the timed ones (default 200).
// --sort K: spatial sort every K neighbour-list builds (0: never; default: the engine's).
// --save-state writes the settled state (an engine checkpoint) to F; --load-state starts from such
// a file instead of settling (for repeated measurements: perf stat, profiles).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "erosim/dem/packing.hpp"
#include "erosim/dem/simulation.hpp"

using namespace erosim::dem;

namespace {

struct Options {
  std::size_t n = 10000;
  std::string init;
  long settle = 12000, steps = 2000, warm = 200;
  std::vector<int> threads{1, 2};
  std::string rolling = "cdt";
  std::string save_state, load_state;
  int sort = -1;  ///< spatial sort interval (rebuilds); -1: the engine's default
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--n")
      o.n = std::stoul(v);
    else if (k == "--init")
      o.init = v;
    else if (k == "--settle")
      o.settle = std::stol(v);
    else if (k == "--steps")
      o.steps = std::stol(v);
    else if (k == "--rolling")
      o.rolling = v;
    else if (k == "--warm")
      o.warm = std::stol(v);
    else if (k == "--sort")
      o.sort = std::stoi(v);
    else if (k == "--save-state")
      o.save_state = v;
    else if (k == "--load-state")
      o.load_state = v;
    else if (k == "--threads") {
      o.threads.clear();
      std::stringstream ss(v);
      std::string t;
      while (std::getline(ss, t, ',')) o.threads.push_back(std::stoi(t));
    } else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      std::exit(2);
    }
  }
  return o;
}

/// The LAMMPS data file of gen_init.py: "id type diameter density x y z" after "Atoms".
std::vector<Vec3> read_lammps_data(const std::string& file) {
  std::ifstream in(file);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", file.c_str());
    std::exit(2);
  }
  std::string line;
  while (std::getline(in, line) && line.rfind("Atoms", 0) != 0) {
  }
  std::vector<Vec3> x;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    long id, type;
    double d, rho;
    Vec3 p;
    if (ss >> id >> type >> d >> rho >> p.x >> p.y >> p.z) x.push_back(p);
  }
  return x;
}

/// FNV-1a over the bytes of x and v in id order: equal hashes = bitwise equal runs (any thread
/// count, any internal particle order).
std::uint64_t state_hash(const Particles& p) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](const Vec3& v) {
    const auto* b = reinterpret_cast<const unsigned char*>(&v);
    for (std::size_t k = 0; k < sizeof(Vec3); ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  for (std::size_t i : order) {
    add(p.x[i]);
    add(p.v[i]);
  }
  return h;
}

/// On-CPU nanoseconds of each thread of this process (Linux /proc/self/task/*/schedstat): the work
/// of each OpenMP thread even when the machine is shared (time-sliced threads); with
/// OMP_WAIT_POLICY=passive it excludes spinning at barriers.
std::map<std::string, double> thread_cpu_seconds() {
  std::map<std::string, double> t;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream in(e.path() / "schedstat");
    double ns = 0;
    if (in >> ns) t[e.path().filename().string()] = ns * 1e-9;
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const double f = std::sqrt(static_cast<double>(o.n) / 1e4);
  const double lx = 0.10 * f, ly = 0.05 * f, lz = 0.45, R = 0.0025, rho = 2650;

  MaterialTable mats;
  Material m;
  m.name = "grain";
  m.density = rho;
  m.youngs_modulus = 1e7;
  m.poisson_ratio = 0.3;
  m.restitution = 0.5;
  m.friction = 0.5;
  m.rolling_friction = 0.1;
  mats.add(m);
  mats.finalize();
  Settings s;
  s.gravity = {0, 0, -9.81};
  s.contact = make_contact_model("hertz", "hertz_mindlin", "mindlin", o.rolling, "none");
  s.time_step = 4.45e-5;
  s.skin = 0.00125;
  s.domain.lo = {0, 0, 0};
  s.domain.hi = {lx, ly, lz};
  if (o.sort >= 0) s.sort_interval = o.sort;
  Simulation sim(mats, s);
  if (!o.load_state.empty()) {
    // the particles come from the checkpoint
  } else if (!o.init.empty()) {
    for (const Vec3& x : read_lammps_data(o.init)) sim.particles().add(x, R, rho, 0);
  } else {
    // loose random cloud of solid fraction 0.3, as gen_init.py makes it
    const double hc = static_cast<double>(o.n) * 4.0 / 3.0 * 3.14159265358979 * R * R * R / (0.3 * lx * ly);
    insert_without_overlap(sim, Region::box({0, 0, 0}, {lx, ly, hc + R}), std::vector<double>(o.n, R), 0, rho,
                           12345, 1e-5);
  }
  sim.walls().push_back(Wall::plane({0, 0, 0}, {0, 0, 1}));
  sim.walls().push_back(Wall::plane({0, 0, 0}, {1, 0, 0}));
  sim.walls().push_back(Wall::plane({lx, 0, 0}, {-1, 0, 0}));
  sim.walls().push_back(Wall::plane({0, 0, 0}, {0, 1, 0}));
  sim.walls().push_back(Wall::plane({0, ly, 0}, {0, -1, 0}));
  long settle = o.settle;
  if (!o.load_state.empty()) {
    std::ifstream in(o.load_state, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "cannot read %s\n", o.load_state.c_str());
      return 2;
    }
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    sim.restore(data);
  }
  const std::size_t n = sim.particles().size();
  std::printf("erosim dem_settle: N = %zu, box %.4g x %.4g m, dt %.3g s, rolling %s\n", n, lx, ly,
              s.time_step, o.rolling.c_str());

  omp_set_num_threads(*std::max_element(o.threads.begin(), o.threads.end()));
  auto t0 = std::chrono::steady_clock::now();
  if (!o.load_state.empty()) {
    settle = 0;  // restored above
  } else {
    sim.setup();
    sim.run(o.settle);
  }
  if (!o.save_state.empty()) {
    std::ofstream out(o.save_state, std::ios::binary);
    out << sim.checkpoint();
  }
  const double ts = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double zsum = 0;
  for (const Vec3& x : sim.particles().x) zsum += x.z;
  const auto st = sim.contact_statistics();
  std::printf("settled %ld steps in %.2f s: KE %.4g J, mean z %.4f m, coordination %.3f, removed %zu\n",
              settle, ts, sim.particles().kinetic_energy(),
              zsum / static_cast<double>(sim.particles().size()), st.coordination_number,
              sim.removed_particles());
  std::printf("neighbour list: %zu pairs for %zu contacts and %zu wall contacts\n", sim.neighbours().pairs(),
              st.contacts, st.wall_contacts);

  for (int nt : o.threads) {
    Simulation run = sim;  // the same settled state for every thread count
    omp_set_num_threads(nt);
    run.run(o.warm);
    const auto builds0 = run.neighbour_builds();
    run.reset_phase_seconds();  // the phases of the timed steps alone
    const auto cpu0 = thread_cpu_seconds();
    auto t1 = std::chrono::steady_clock::now();
    run.run(o.steps);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    const auto cpu1 = thread_cpu_seconds();
    const double pss = static_cast<double>(run.particles().size()) * static_cast<double>(o.steps) / dt;
    std::printf("threads %d: %ld steps in %.3f s = %.4g particle-steps/s (%.4g per thread); %ld rebuilds\n",
                nt, o.steps, dt, pss, pss / nt, static_cast<long>(run.neighbour_builds() - builds0));
    std::printf("RESULT threads=%d particle_steps_per_second=%.6g\n", nt, pss);
    std::printf("  spatial sorts so far: %ld\n", static_cast<long>(run.particle_sorts()));
    std::printf("  state hash (positions and velocities in id order): %016llx\n",
                static_cast<unsigned long long>(state_hash(run.particles())));
    std::printf("  on-CPU seconds of the threads in the timed steps:");
    for (const auto& [tid, sec] : cpu1) {
      const auto it = cpu0.find(tid);
      const double d = sec - (it == cpu0.end() ? 0.0 : it->second);
      if (d > 1e-3) std::printf(" %.3f", d);
    }
    std::printf("\n");
    const auto& ph = run.phase_seconds();
    std::printf("  phases:");
    for (int k = 0; k < static_cast<int>(Phase::count); ++k)
      std::printf(" %s %.3f s", phase_name(static_cast<Phase>(k)), ph[k]);
    std::printf("\n");
  }
  return 0;
}
