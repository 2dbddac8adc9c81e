#pragma once
// The DEM engine: particles, walls, contact law, neighbour search and the time step.
//
// The step is a fixed skeleton of timed phases (LAMMPS src/verlet.cpp, shared/STYLE.md):
//   initial_integrate();          // v += dt/2 F/m, x += dt v, w += dt/2 T/I; walls move
//   if (neighbours_stale()) rebuild_neighbours();   // linked cells + Verlet skin
//   pair_forces();                // per particle i: gravity + walls + the pairs it owns (j > i),
//                                 // summed in list order; each pair's part for j into per-pair storage
//   wall_forces_and_reduce();     // per particle: + the parts of the pairs where it is j, in pair order
//                                 // (and, without a post_force hook, the final half-kick right away)
//   post_force();                 // hook for coupling (CFD-DEM interphase forces)
//   final_integrate();            // v += dt/2 F/m, w += dt/2 T/I
// Pair forces are computed into per-pair slots and summed per particle in list order, so results
// do not depend on the number of OpenMP threads at all (stronger than per-thread-count determinism).
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "erosim/dem/contact.hpp"
#include "erosim/dem/material.hpp"
#include "erosim/dem/particles.hpp"
#include "erosim/dem/walls.hpp"

namespace erosim::dem {

/// The simulated box: particles leaving it through a non-periodic side are removed (with a
/// warning); periodic sides wrap.
struct Domain {
  Vec3 lo{-1, -1, -1}, hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
};

struct Settings {
  Vec3 gravity{0, 0, -9.81};
  ContactModel contact;
  double time_step = 0;            ///< s; 0: rayleigh_fraction x Rayleigh time
  double rayleigh_fraction = 0.2;  ///< of the Rayleigh time (SPEC §7: <= 20 %)
  bool allow_large_time_step = false;
  double skin = 0;  ///< Verlet skin (m); 0: half the smallest radius
  Domain domain;
  /// Spatial sort (LAMMPS atom_modify sort): every this many neighbour-list builds the particles
  /// are reordered by linked cell, so that neighbours are near in memory; 0: never. The particle
  /// ids stay; indices change. Systems smaller than `sort_min_particles` are never sorted (they
  /// fit in cache, and small runs keep their input order).
  int sort_interval = 10;
  std::size_t sort_min_particles = 1024;
  /// Sort also while a post_force hook is installed. Off by default: a hook (CFD-DEM coupling)
  /// may hold per-particle data by index across steps; one that re-maps it when
  /// Simulation::particle_sorts() changes can turn this on.
  bool sort_with_post_force = false;
  /// Warn when particles leave the domain. A rig whose outlet grains are meant to leave by (the
  /// EFA channel, a feed's outflow) turns it off and books them in its mass ledger instead.
  bool warn_on_escape = true;
};

/// Timed phases: pair = the pair loop with gravity and walls (pair_forces()), wall_reduce = the
/// reduction of the transposed pairs (wall_forces_and_reduce()).
enum class Phase : int { integrate = 0, neighbour, pair, wall_reduce, post_force, count };
const char* phase_name(Phase p);

/// Half neighbour list in CSR form with the contact history of each pair, plus its transpose
/// (for each particle the pairs where it is the second member) for the per-particle reduction.
struct NeighbourList {
  std::vector<std::uint32_t> offset;   ///< size n+1: pairs of i are [offset[i], offset[i+1])
  std::vector<std::uint32_t> partner;  ///< j > i
  std::vector<ContactHistory> history;
  std::vector<std::uint32_t> rev_offset, rev_pair;
  std::size_t pairs() const { return partner.size(); }
};

struct ContactStatistics {
  double coordination_number = 0;  ///< mean particle-particle contacts per particle
  double max_overlap_ratio = 0;    ///< max overlap / smaller radius over all contacts
  std::size_t contacts = 0;        ///< particle-particle contacts
  std::size_t wall_contacts = 0;
};

class Simulation {
 public:
  Simulation(MaterialTable materials, Settings settings);

  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  std::vector<Wall>& walls() { return walls_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const MaterialTable& materials() const { return materials_; }
  const Settings& settings() const { return settings_; }
  ContactModel& contact_model() { return settings_.contact; }
  /// Replace the material table (same materials, changed coefficients: e.g. friction during
  /// deposition to target a porosity). Contact history is kept.
  void set_materials(MaterialTable t) {
    materials_ = std::move(t);
    materials_.finalize();
  }

  /// The smallest Rayleigh time of the particles: T_R = pi R sqrt(rho/G)/(0.1631 nu + 0.8766).
  double rayleigh_time() const;
  /// The largest admissible step: 0.2 T_R for Hertz (SPEC §7); for a linear spring 0.2 of the
  /// contact duration pi sqrt(m*/k) of the lightest pair.
  double stability_limit() const;

  /// Choose the time step, check it, build neighbour lists, evaluate the first forces. Throws
  /// std::invalid_argument when the given time step exceeds the limit (and large steps are not
  /// allowed); the case layer turns that into an InputError.
  void setup();
  bool is_set_up() const { return setup_done_; }
  void step();
  void run(std::int64_t n) {
    for (std::int64_t k = 0; k < n; ++k) step();
  }

  double time() const { return time_; }
  double time_step() const { return dt_; }
  std::int64_t steps() const { return steps_; }
  std::int64_t neighbour_builds() const { return builds_; }
  /// Spatial sorts done so far: each one permuted the particle indices (ids are kept). Callers that
  /// keep per-particle data across steps by index must re-map it (through `particles().id`)
  /// whenever this changes.
  std::int64_t particle_sorts() const { return sorts_; }
  std::size_t removed_particles() const { return removed_; }
  /// Mass (kg) of the particles that left the domain (removed_particles()) in this process: a
  /// checkpoint keeps the count, not the mass, so a restored run books its escapes from the restore.
  double removed_mass() const { return removed_mass_; }
  const std::array<double, static_cast<int>(Phase::count)>& phase_seconds() const { return timers_; }
  void reset_phase_seconds() { timers_ = {}; }

  ContactStatistics contact_statistics() const;
  /// Particle-particle contacts of each particle.
  std::vector<int> contact_counts() const;
  const NeighbourList& neighbours() const { return nl_; }

  /// Called after the contact forces, before the final half-kick (coupling forces go here). While
  /// it is set the particles are not sorted unless Settings::sort_with_post_force.
  std::function<void(Simulation&)> post_force;
  /// The parallel form of post_force: called inside the engine's reduction pass by each thread with
  /// its particle range [begin, end), after the forces of those particles are complete and before
  /// their final half-kick (same arithmetic as post_force, no extra parallel region or sweep). It
  /// must read and write only the particles of its range (and per-particle data of its own), so the
  /// result does not depend on the number of threads. The particles are sorted as without a hook:
  /// a hook keeping data across steps must find its particles by `particles().id`. Used when
  /// post_force is not set.
  std::function<void(Simulation&, std::size_t begin, std::size_t end)> post_force_range;

  /// The whole dynamic state as bytes: particles (with the last forces), time, step count, the
  /// neighbour list with its contact history, the wall contact history and the rebuild reference,
  /// plus `extra` values of the caller (output schedule, phase flags). Restored into a Simulation
  /// built with the same materials, settings and walls, the run continues bitwise as if never
  /// interrupted (same thread count; the engine is thread-count independent anyway).
  std::string checkpoint(const std::vector<double>& extra = {}) const;
  /// Restore a checkpoint in place of setup(); returns its `extra` values. Throws
  /// std::invalid_argument when the data is not a checkpoint or does not fit this system.
  std::vector<double> restore(std::string_view data);
  /// Whether `head` (the first bytes of a file; 12 suffice) begins as a checkpoint does: a case
  /// checks the file it is given before the run starts, restore() checks the rest.
  static bool is_checkpoint(std::string_view head);
  /// What a checkpoint holds, read without a system to restore it into: a case compares it with
  /// its own before the run starts (and before its output folder is touched).
  struct CheckpointContents {
    std::uint64_t walls = 0;
    std::int32_t materials = 0;
    std::uint64_t particles = 0;
    std::uint64_t extra = 0;  ///< the number of `extra` values (the case's own state)
  };
  /// Throws std::invalid_argument when `data` is not a whole checkpoint.
  static CheckpointContents checkpoint_contents(std::string_view data);

  /// Remove the particles whose keep[i] is false (a sink, dem/sink.hpp), carrying the contact
  /// history of the others over; the neighbour list is rebuilt on the next step. Not counted in
  /// removed_particles() (that counts escapes from the domain). Call between steps.
  void remove_particles(const std::vector<char>& keep);

  /// Positions moved outside the engine (insertion, restart): rebuild on the next step.
  void invalidate_neighbours() { stale_ = true; }
  /// Change the Verlet skin (m, > 0) of a set-up or restored run: the list is rebuilt with it on the
  /// next step. A thinner skin lists fewer pairs that do not touch and rebuilds more often.
  void set_skin(double skin) {
    settings_.skin = skin;
    skin_ = skin;
    stale_ = true;
  }
  double skin() const { return skin_; }

 private:
  void initial_integrate();
  bool neighbours_stale() const;
  void rebuild_neighbours();
  void sort_particles(const std::vector<std::uint32_t>& cell_of);
  void transpose(NeighbourList& nl, int nthreads);
  void build_wall_candidates(bool at_build);
  void refresh_wall_reach();
  const std::vector<long>& thread_ranges(int nt);
  void pair_forces();
  void wall_forces_and_reduce(bool and_final_integrate = false, bool with_range_hook = false);
  void final_integrate();
  void remove_escaped();
  void compact_particles(const std::vector<char>& keep);
  Vec3 min_image(Vec3 d) const;

  MaterialTable materials_;
  Settings settings_;
  Particles p_;
  std::vector<Wall> walls_;
  std::vector<Vec3> wall_point_;              ///< current reference point of each wall
  std::vector<ContactHistory> wall_history_;  ///< [particle * walls + wall]

  NeighbourList nl_, spare_list_;
  /// Per-pair part of the second member j, read back by the reduction through the transpose (the
  /// owner's part is summed in the pair loop itself): the force on i (j gets minus it) and j's torque.
  struct PairResult {
    Vec3 force, torque_j;
  };
  std::vector<PairResult> pair_result_;
  /// 1 where the pair carried a force at the last evaluation: only those slots of pair_result_ are
  /// written and read back (most listed pairs do not touch; a byte each instead of 48).
  std::vector<std::uint8_t> pair_acting_;
  std::vector<Vec3> x_at_build_;
  /// Static plane and cylinder walls within reach + skin of each particle at the last build (bit k:
  /// wall k < 64); the other walls (moving, meshes) are in always_walls_ and checked every step.
  std::vector<std::uint64_t> wall_mask_;
  std::uint64_t always_walls_ = ~std::uint64_t{0};
  /// The candidate walls as they were when the masks were made: a wall changed since (moved,
  /// turned, given a velocity, a larger cohesive reach) is checked for every particle again.
  struct WallAtBuild {
    Vec3 point, normal, velocity;
    double reach = 0;
    Wall::Type type = Wall::Type::plane;
    double radius = 0, axial_min = 0, axial_max = 0;
    bool inside = true;
  };
  static bool same_shape(const WallAtBuild& b, const Wall& w) {
    return b.type == w.type && b.radius == w.radius && b.axial_min == w.axial_min &&
           b.axial_max == w.axial_max && b.inside == w.inside;
  }
  std::vector<WallAtBuild> wall_at_build_;
  std::vector<double> wall_reach_;
  /// Wall forces summed per fixed block of particles, then over blocks in order (thread-count
  /// independent).
  std::vector<Vec3> wall_part_;
  // rebuild buffers, kept between rebuilds
  std::vector<std::uint32_t> cell_start_, cell_particles_, cell_of_, count_, fill_;
  std::vector<std::vector<std::uint32_t>> thread_pairs_, rev_count_;
  std::vector<std::size_t> thread_first_, thread_last_;
  std::int64_t sorts_ = 0;
  /// Particle ranges of the threads, the same in every loop of the step (each thread keeps its
  /// particles and pairs in its own cache), cut at block boundaries with equal work (pairs +
  /// particles). Remade after each build or a change of the thread count.
  std::vector<long> ranges_;
  int ranges_threads_ = 0;
  std::int64_t ranges_builds_ = -1;
  double skin_ = 0, reach_ = 0, max_radius_ = 0;
  double dt_ = 0, time_ = 0;
  std::int64_t steps_ = 0, builds_ = 0;
  std::size_t removed_ = 0;
  double removed_mass_ = 0;
  bool stale_ = true, setup_done_ = false;
  double max_disp2_ = 0;
  std::array<double, static_cast<int>(Phase::count)> timers_{};
};

}  // namespace erosim::dem
