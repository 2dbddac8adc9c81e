#pragma once
// Spheres as structure-of-arrays: one array per property (SPEC §3, LAMMPS's per-atom arrays), so the
// hot loops stream only what they use.
#include <cstdint>
#include <vector>

#include "erosim/dem/vec3.hpp"

namespace erosim::dem {

enum ParticleFlag : std::uint32_t {
  fixed_motion = 1u << 0,  ///< moves with its prescribed velocity; contact forces do not act on it
};

struct Particles {
  std::vector<std::int64_t> id;  ///< stable identity (output, restart); index order may change
  std::vector<Vec3> x;           ///< position (m)
  std::vector<Vec3> v;           ///< velocity (m/s)
  std::vector<Vec3> w;           ///< angular velocity (rad/s)
  std::vector<Vec3> f;           ///< force (N), from the last force evaluation
  std::vector<Vec3> t;           ///< torque (N m)
  std::vector<double> radius;    ///< m
  std::vector<double> mass;      ///< kg
  std::vector<double> inertia;   ///< kg m^2, solid sphere 2/5 m r^2
  std::vector<double> inv_mass, inv_inertia;
  std::vector<int> material;
  std::vector<std::uint32_t> flags;

  std::size_t size() const { return x.size(); }
  /// Add a solid sphere of `density`; returns its index. id < 0: next free id.
  std::size_t add(const Vec3& pos, double r, double density, int mat, const Vec3& vel = {},
                  const Vec3& omega = {}, std::int64_t pid = -1, std::uint32_t flag = 0);
  /// Remove the particles whose keep[i] is false, preserving the order of the rest.
  void compact(const std::vector<char>& keep);
  /// Reorder: the particle at new index k is the one at old index order[k] (a permutation).
  void permute(const std::vector<std::uint32_t>& order);
  void reserve(std::size_t n);

  double kinetic_energy() const;                     ///< translational + rotational (J)
  std::int64_t next_id() const { return next_id_; }  ///< the id add() gives next (checkpoints)
  void set_next_id(std::int64_t k) { next_id_ = k; }

 private:
  std::int64_t next_id_ = 0;
};

}  // namespace erosim::dem
