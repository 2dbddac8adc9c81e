#include "erosim/dem/particles.hpp"

#include <algorithm>
#include <numbers>

namespace erosim::dem {

std::size_t Particles::add(const Vec3& pos, double r, double density, int mat, const Vec3& vel,
                           const Vec3& omega, std::int64_t pid, std::uint32_t flag) {
  const double m = density * (4.0 / 3.0) * std::numbers::pi * r * r * r;
  const double I = 0.4 * m * r * r;
  if (pid < 0) pid = next_id_;
  next_id_ = std::max(next_id_, pid + 1);
  id.push_back(pid);
  x.push_back(pos);
  v.push_back(vel);
  w.push_back(omega);
  f.push_back({});
  t.push_back({});
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(I);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / I);
  material.push_back(mat);
  flags.push_back(flag);
  return size() - 1;
}

namespace {
template <class T>
void compact_one(std::vector<T>& a, const std::vector<char>& keep) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (keep[i]) a[k++] = a[i];
  a.resize(k);
}
template <class T>
void permute_one(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& tmp) {
  tmp.resize(a.size());
  const long n = static_cast<long>(a.size());
#pragma omp parallel for schedule(static) if (n > 4096)
  for (long k = 0; k < n; ++k) tmp[static_cast<std::size_t>(k)] = a[order[static_cast<std::size_t>(k)]];
  a.swap(tmp);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  std::vector<Vec3> tv;
  std::vector<double> td;
  permute_one(x, order, tv);
  permute_one(v, order, tv);
  permute_one(w, order, tv);
  permute_one(f, order, tv);
  permute_one(t, order, tv);
  permute_one(radius, order, td);
  permute_one(mass, order, td);
  permute_one(inertia, order, td);
  permute_one(inv_mass, order, td);
  permute_one(inv_inertia, order, td);
  std::vector<std::int64_t> ti;
  permute_one(id, order, ti);
  std::vector<int> tm;
  permute_one(material, order, tm);
  std::vector<std::uint32_t> tf;
  permute_one(flags, order, tf);
}

void Particles::compact(const std::vector<char>& keep) {
  compact_one(id, keep);
  compact_one(x, keep);
  compact_one(v, keep);
  compact_one(w, keep);
  compact_one(f, keep);
  compact_one(t, keep);
  compact_one(radius, keep);
  compact_one(mass, keep);
  compact_one(inertia, keep);
  compact_one(inv_mass, keep);
  compact_one(inv_inertia, keep);
  compact_one(material, keep);
  compact_one(flags, keep);
}

void Particles::reserve(std::size_t n) {
  id.reserve(n);
  x.reserve(n);
  v.reserve(n);
  w.reserve(n);
  f.reserve(n);
  t.reserve(n);
  radius.reserve(n);
  mass.reserve(n);
  inertia.reserve(n);
  inv_mass.reserve(n);
  inv_inertia.reserve(n);
  material.reserve(n);
  flags.reserve(n);
}

double Particles::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < size(); ++i) e += 0.5 * (mass[i] * norm2(v[i]) + inertia[i] * norm2(w[i]));
  return e;
}

}  // namespace erosim::dem
