// Checkpoint/restart of a Simulation: the raw bytes of every state array, so a restored run
// continues bitwise. Layout: magic "EROSIMDEMCK1", then sized blocks (u64 count + raw data).
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "erosim/dem/simulation.hpp"

namespace erosim::dem {
namespace {

constexpr char kMagic[] = "EROSIMDEMCK1";

class Writer {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void array(const std::vector<T>& v) {
    value<std::uint64_t>(v.size());
    if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), sizeof(T) * v.size());
  }
  std::string out;
};

class Reader {
 public:
  explicit Reader(std::string_view d) : data(d) {}
  template <class T>
  T value() {
    T v;
    need(sizeof(T));
    std::memcpy(&v, data.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  template <class T>
  void array(std::vector<T>& v) {
    const auto n = value<std::uint64_t>();
    if (n > data.size()) throw std::invalid_argument("checkpoint is truncated or corrupt");
    need(sizeof(T) * n);
    v.resize(n);
    if (n) std::memcpy(v.data(), data.data() + pos, sizeof(T) * n);
    pos += sizeof(T) * n;
  }
  /// Steps over an array written by Writer::array<T>; returns its length.
  template <class T>
  std::uint64_t skip_array() {
    const auto n = value<std::uint64_t>();
    if (n > data.size()) throw std::invalid_argument("checkpoint is truncated or corrupt");
    need(sizeof(T) * n);
    pos += sizeof(T) * n;
    return n;
  }
  void need(std::size_t n) const {
    if (pos + n > data.size()) throw std::invalid_argument("checkpoint is truncated");
  }
  std::string_view data;
  std::size_t pos = 0;
};

}  // namespace

std::string Simulation::checkpoint(const std::vector<double>& extra) const {
  Writer w;
  w.out.append(kMagic, sizeof(kMagic) - 1);
  w.value<std::uint64_t>(walls_.size());
  w.value<std::int32_t>(materials_.size());
  w.value(dt_);
  w.value(time_);
  w.value(steps_);
  w.value(builds_);
  w.value<std::uint64_t>(removed_);
  w.value(skin_);
  w.value(reach_);
  w.value(max_radius_);
  w.value(settings_.domain.lo);
  w.value(settings_.domain.hi);
  w.value(settings_.domain.periodic);
  w.value(p_.next_id());
  w.array(p_.id);
  w.array(p_.x);
  w.array(p_.v);
  w.array(p_.w);
  w.array(p_.f);
  w.array(p_.t);
  w.array(p_.radius);
  w.array(p_.mass);
  w.array(p_.inertia);
  w.array(p_.inv_mass);
  w.array(p_.inv_inertia);
  w.array(p_.material);
  w.array(p_.flags);
  w.array(nl_.offset);
  w.array(nl_.partner);
  w.array(nl_.history);
  w.array(nl_.rev_offset);
  w.array(nl_.rev_pair);
  w.array(wall_history_);
  w.array(x_at_build_);
  std::vector<Vec3> wall_force;
  for (const Wall& x : walls_) wall_force.push_back(x.force);
  w.array(wall_force);
  w.array(extra);
  return w.out;
}

bool Simulation::is_checkpoint(std::string_view head) {
  return head.substr(0, sizeof(kMagic) - 1) == std::string_view(kMagic, sizeof(kMagic) - 1);
}

Simulation::CheckpointContents Simulation::checkpoint_contents(std::string_view data) {
  if (!is_checkpoint(data))
    throw std::invalid_argument("not an erosim DEM checkpoint (no EROSIMDEMCK1 header)");
  // the layout of checkpoint(), stepped over
  Reader r(data);
  r.pos = sizeof(kMagic) - 1;
  CheckpointContents c;
  c.walls = r.value<std::uint64_t>();
  c.materials = r.value<std::int32_t>();
  // dt, time, steps, builds, removed, skin, reach, max_radius; the domain; the next id
  const std::size_t scalars = 5 * sizeof(double) + 2 * sizeof(std::int64_t) + sizeof(std::uint64_t) +
                              2 * sizeof(Vec3) + sizeof(std::array<bool, 3>) + sizeof(std::int64_t);
  r.need(scalars);
  r.pos += scalars;
  using P = Particles;
  c.particles = r.skip_array<decltype(P{}.id)::value_type>();
  r.skip_array<Vec3>();    // x
  r.skip_array<Vec3>();    // v
  r.skip_array<Vec3>();    // w
  r.skip_array<Vec3>();    // f
  r.skip_array<Vec3>();    // t
  r.skip_array<double>();  // radius
  r.skip_array<double>();  // mass
  r.skip_array<double>();  // inertia
  r.skip_array<double>();  // inv_mass
  r.skip_array<double>();  // inv_inertia
  r.skip_array<decltype(P{}.material)::value_type>();
  r.skip_array<decltype(P{}.flags)::value_type>();
  r.skip_array<decltype(NeighbourList{}.offset)::value_type>();
  r.skip_array<decltype(NeighbourList{}.partner)::value_type>();
  r.skip_array<decltype(NeighbourList{}.history)::value_type>();
  r.skip_array<decltype(NeighbourList{}.rev_offset)::value_type>();
  r.skip_array<decltype(NeighbourList{}.rev_pair)::value_type>();
  r.skip_array<ContactHistory>();  // wall history
  r.skip_array<Vec3>();            // x_at_build
  r.skip_array<Vec3>();            // wall forces
  c.extra = r.skip_array<double>();
  if (r.pos != data.size()) throw std::invalid_argument("checkpoint has trailing data (corrupt)");
  return c;
}

std::vector<double> Simulation::restore(std::string_view data) {
  if (data.substr(0, sizeof(kMagic) - 1) != std::string_view(kMagic, sizeof(kMagic) - 1))
    throw std::invalid_argument("not an erosim DEM checkpoint (no EROSIMDEMCK1 header)");
  Reader r(data);
  r.pos = sizeof(kMagic) - 1;
  const auto nw = r.value<std::uint64_t>();
  const auto nm = r.value<std::int32_t>();
  if (nw != walls_.size() || nm != materials_.size())
    throw std::invalid_argument("checkpoint has " + std::to_string(nw) + " walls and " + std::to_string(nm) +
                                " materials, the case " + std::to_string(walls_.size()) + " and " +
                                std::to_string(materials_.size()) + ": written by a different case");
  dt_ = r.value<double>();
  time_ = r.value<double>();
  steps_ = r.value<std::int64_t>();
  builds_ = r.value<std::int64_t>();
  removed_ = r.value<std::uint64_t>();
  skin_ = r.value<double>();
  reach_ = r.value<double>();
  max_radius_ = r.value<double>();
  settings_.domain.lo = r.value<Vec3>();
  settings_.domain.hi = r.value<Vec3>();
  settings_.domain.periodic = r.value<std::array<bool, 3>>();
  p_ = Particles{};
  p_.set_next_id(r.value<std::int64_t>());
  r.array(p_.id);
  r.array(p_.x);
  r.array(p_.v);
  r.array(p_.w);
  r.array(p_.f);
  r.array(p_.t);
  r.array(p_.radius);
  r.array(p_.mass);
  r.array(p_.inertia);
  r.array(p_.inv_mass);
  r.array(p_.inv_inertia);
  r.array(p_.material);
  r.array(p_.flags);
  r.array(nl_.offset);
  r.array(nl_.partner);
  r.array(nl_.history);
  r.array(nl_.rev_offset);
  r.array(nl_.rev_pair);
  r.array(wall_history_);
  r.array(x_at_build_);
  std::vector<Vec3> wall_force;
  r.array(wall_force);
  std::vector<double> extra;
  r.array(extra);
  const std::size_t n = p_.size();
  for (auto* a : {&p_.v, &p_.w, &p_.f, &p_.t, &x_at_build_})
    if (a->size() != n) throw std::invalid_argument("checkpoint is corrupt (array sizes differ)");
  if (p_.id.size() != n || p_.radius.size() != n || p_.mass.size() != n || p_.inertia.size() != n ||
      p_.inv_mass.size() != n || p_.inv_inertia.size() != n || p_.material.size() != n ||
      p_.flags.size() != n || nl_.offset.size() != n + 1 || nl_.rev_offset.size() != n + 1 ||
      nl_.history.size() != nl_.partner.size() || nl_.rev_pair.size() != nl_.partner.size() ||
      wall_history_.size() != walls_.size() * n || wall_force.size() != walls_.size())
    throw std::invalid_argument("checkpoint is corrupt (array sizes differ)");
  for (int m : p_.material)
    if (m < 0 || m >= materials_.size())
      throw std::invalid_argument("checkpoint material index out of range");
  for (std::size_t k = 0; k < walls_.size(); ++k) walls_[k].force = wall_force[k];
  wall_point_.resize(walls_.size());
  for (std::size_t k = 0; k < walls_.size(); ++k)
    wall_point_[k] = walls_[k].point + walls_[k].velocity * time_;
  refresh_wall_reach();
  build_wall_candidates(false);  // (derived data: not in the checkpoint)
  pair_result_.assign(nl_.pairs(), PairResult{});
  pair_acting_.assign(nl_.pairs(), 0);
  max_disp2_ = 0;
  stale_ = false;
  setup_done_ = true;
  return extra;
}

}  // namespace erosim::dem
