#include "erosim/dem/packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <unordered_map>

namespace erosim::dem {

Region Region::box(Vec3 lo, Vec3 hi) {
  Region r;
  r.shape = Shape::box;
  r.lo = lo;
  r.hi = hi;
  return r;
}

Region Region::cylinder(Vec3 centre, double radius, double z_lo, double z_hi) {
  Region r;
  r.shape = Shape::cylinder;
  r.centre = centre;
  r.radius = radius;
  r.lo = {centre.x - radius, centre.y - radius, z_lo};
  r.hi = {centre.x + radius, centre.y + radius, z_hi};
  return r;
}

bool Region::holds(const Vec3& x, double r) const {
  if (x.z - r < lo.z || x.z + r > hi.z) return false;
  if (shape == Shape::box) return x.x - r >= lo.x && x.x + r <= hi.x && x.y - r >= lo.y && x.y + r <= hi.y;
  const double dx = x.x - centre.x, dy = x.y - centre.y;
  return std::sqrt(dx * dx + dy * dy) + r <= radius;
}

double Region::volume() const {
  if (shape == Shape::box) return (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
  return std::numbers::pi * radius * radius * (hi.z - lo.z);
}

std::vector<double> sample_diameters_by_mass(const MassInverseCdf& inverse_cdf, std::size_t count,
                                             std::uint64_t seed, int bins) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  // representative diameter per mass slice, and grains per unit mass in it (~ 1/d^3)
  std::vector<double> d(static_cast<std::size_t>(bins)), per_mass(d.size());
  double total_per_mass = 0;
  for (int k = 0; k < bins; ++k) {
    d[k] = inverse_cdf((k + 0.5) / bins);
    per_mass[k] = 1.0 / (d[k] * d[k] * d[k]);
    total_per_mass += per_mass[k];
  }
  // slice k holds a share per_mass[k]/total of the grains (equal mass per slice)
  std::vector<double> out;
  out.reserve(count);
  double carry = 0;
  for (int k = 0; k < bins && out.size() < count; ++k) {
    const double want = static_cast<double>(count) * per_mass[k] / total_per_mass + carry;
    auto nk = static_cast<std::size_t>(std::floor(want + 1e-9));
    if (k == bins - 1) nk = count - out.size();
    nk = std::min(nk, count - out.size());
    carry = want - static_cast<double>(nk);
    for (std::size_t q = 0; q < nk; ++q) out.push_back(inverse_cdf((k + U(rng)) / bins));
  }
  while (out.size() < count) out.push_back(d.back());
  std::sort(out.begin(), out.end(), std::greater<>());
  return out;
}

std::size_t insert_without_overlap(Simulation& sim, const Region& region, const std::vector<double>& radii,
                                   int material, double density, std::uint64_t seed, double gap,
                                   int attempts) {
  Particles& p = sim.particles();
  if (radii.empty()) return 0;
  const double rmax = std::max(*std::max_element(radii.begin(), radii.end()),
                               p.size() ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0);
  const double cs = 2 * rmax + gap;
  // hash grid of the spheres placed so far (and the existing ones)
  auto key = [&](const Vec3& x) {
    const auto ix = static_cast<std::int64_t>(std::floor(x.x / cs));
    const auto iy = static_cast<std::int64_t>(std::floor(x.y / cs));
    const auto iz = static_cast<std::int64_t>(std::floor(x.z / cs));
    return std::array<std::int64_t, 3>{ix, iy, iz};
  };
  auto hash = [](const std::array<std::int64_t, 3>& k) {
    return static_cast<std::uint64_t>(k[0] * 73856093LL) ^ static_cast<std::uint64_t>(k[1] * 19349663LL) ^
           static_cast<std::uint64_t>(k[2] * 83492791LL);
  };
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
  auto add_to_grid = [&](std::size_t i) { grid[hash(key(p.x[i]))].push_back(static_cast<std::uint32_t>(i)); };
  for (std::size_t i = 0; i < p.size(); ++i) add_to_grid(i);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::size_t placed = 0;
  for (double r : radii) {
    bool ok = false;
    Vec3 x;
    for (int a = 0; a < attempts && !ok; ++a) {
      if (region.shape == Region::Shape::box) {
        x = {region.lo.x + r + (region.hi.x - region.lo.x - 2 * r) * U(rng),
             region.lo.y + r + (region.hi.y - region.lo.y - 2 * r) * U(rng),
             region.lo.z + r + (region.hi.z - region.lo.z - 2 * r) * U(rng)};
      } else {
        const double rr = (region.radius - r) * std::sqrt(U(rng)), ph = 2 * std::numbers::pi * U(rng);
        x = {region.centre.x + rr * std::cos(ph), region.centre.y + rr * std::sin(ph),
             region.lo.z + r + (region.hi.z - region.lo.z - 2 * r) * U(rng)};
      }
      if (!region.holds(x, r)) continue;
      ok = true;
      const auto k = key(x);
      for (int dz = -1; dz <= 1 && ok; ++dz)
        for (int dy = -1; dy <= 1 && ok; ++dy)
          for (int dx = -1; dx <= 1 && ok; ++dx) {
            auto it = grid.find(hash({k[0] + dx, k[1] + dy, k[2] + dz}));
            if (it == grid.end()) continue;
            for (std::uint32_t j : it->second) {
              const double s = r + p.radius[j] + gap;
              if (norm2(x - p.x[j]) < s * s) {
                ok = false;
                break;
              }
            }
          }
    }
    if (!ok) break;
    add_to_grid(p.add(x, r, density, material));
    ++placed;
  }
  sim.invalidate_neighbours();
  return placed;
}

namespace {
// Volume of the sphere (c, r) inside the box [lo, hi].
double sphere_box_volume(const Vec3& c, double r, const Vec3& lo, const Vec3& hi) {
  bool inside = true;
  for (int k = 0; k < 3; ++k) {
    if (c[k] + r <= lo[k] || c[k] - r >= hi[k]) return 0.0;
    if (c[k] - r < lo[k] || c[k] + r > hi[k]) inside = false;
  }
  if (inside) return 4.0 / 3.0 * std::numbers::pi * r * r * r;
  // midpoint rule over (x, z); chord in y clipped exactly
  constexpr int n = 32;
  const double x0 = std::max(c.x - r, lo.x), x1 = std::min(c.x + r, hi.x);
  const double z0 = std::max(c.z - r, lo.z), z1 = std::min(c.z + r, hi.z);
  const double hx = (x1 - x0) / n, hz = (z1 - z0) / n;
  double v = 0;
  for (int a = 0; a < n; ++a) {
    const double x = x0 + (a + 0.5) * hx;
    for (int b = 0; b < n; ++b) {
      const double z = z0 + (b + 0.5) * hz;
      const double h2 = r * r - (x - c.x) * (x - c.x) - (z - c.z) * (z - c.z);
      if (h2 <= 0) continue;
      const double h = std::sqrt(h2);
      const double y0 = std::max(c.y - h, lo.y), y1 = std::min(c.y + h, hi.y);
      if (y1 > y0) v += (y1 - y0);
    }
  }
  return v * hx * hz;
}
}  // namespace

double porosity_in_box(const Particles& p, const Vec3& lo, const Vec3& hi) {
  const double vol = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
  if (!(vol > 0)) return 1.0;
  double solid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) solid += sphere_box_volume(p.x[i], p.radius[i], lo, hi);
  return 1.0 - solid / vol;
}

double coordination_number_in_box(const Simulation& sim, const Vec3& lo, const Vec3& hi) {
  const auto counts = sim.contact_counts();
  const Particles& p = sim.particles();
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.x[i];
    if (x.x < lo.x || x.x > hi.x || x.y < lo.y || x.y > hi.y || x.z < lo.z || x.z > hi.z) continue;
    sum += counts[i];
    ++n;
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

std::vector<double> sample_diameters_for_volume(const MassInverseCdf& inverse_cdf, double solid_volume,
                                                std::uint64_t seed, int bins) {
  if (!(solid_volume > 0)) return {};
  auto volume = [](const std::vector<double>& d) {
    double v = 0;
    for (double x : d) v += std::numbers::pi / 6 * x * x * x;
    return v;
  };
  std::size_t n = 2000;
  for (int pass = 0; pass < 3; ++pass) {
    const auto trial = sample_diameters_by_mass(inverse_cdf, n, seed, bins);
    const double mean = volume(trial) / static_cast<double>(trial.size());
    const auto want = static_cast<std::size_t>(std::max(1.0, std::round(solid_volume / mean)));
    if (want == n) return trial;
    n = want;
  }
  return sample_diameters_by_mass(inverse_cdf, n, seed, bins);
}

std::vector<PackedLayer> pack_layers(Simulation& sim, const std::vector<PackLayer>& layers,
                                     const std::function<Region(double z_lo, double z_hi)>& region_of,
                                     double floor_z, double cloud_fraction, std::uint64_t seed,
                                     const SettleCriteria& criteria, Sink* sink) {
  std::vector<PackedLayer> out;
  double top = floor_z;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const PackLayer& L = layers[k];
    PackedLayer r;
    r.z_bottom = top;
    if (L.radii.empty()) {
      r.z_top = top;
      out.push_back(r);
      continue;
    }
    double rmax = 0, vs = 0;
    for (double x : L.radii) rmax = std::max(rmax, x), vs += 4.0 / 3.0 * std::numbers::pi * x * x * x;
    const Region probe = region_of(0, 1);
    const double area = probe.volume();  // per metre of height
    const double z0 = top + (k == 0 ? 0.0 : 2 * rmax);
    const double h = vs / (cloud_fraction * area) + 2 * rmax;
    r.first_id = sim.particles().next_id();
    r.placed = insert_without_overlap(sim, region_of(z0, z0 + h), L.radii, L.material, L.density,
                                      seed + 7919 * k, 1e-6);
    r.end_id = sim.particles().next_id();
    if (!sim.is_set_up())
      sim.setup();
    else
      sim.invalidate_neighbours();
    r.settled = settle(sim, criteria, [&](const SettleResult&) {
      if (sink) sink->apply(sim);
    });
    // the settled top of this layer: the 99th percentile of its grains' tops
    std::vector<double> z;
    const Particles& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.id[i] >= r.first_id && p.id[i] < r.end_id) z.push_back(p.x[i].z + p.radius[i]);
    std::sort(z.begin(), z.end());
    r.z_top = z.empty() ? top : z[static_cast<std::size_t>(0.99 * static_cast<double>(z.size() - 1))];
    top = std::max(top, r.z_top);
    out.push_back(r);
  }
  return out;
}

SettleResult settle(Simulation& sim, const SettleCriteria& c,
                    const std::function<void(const SettleResult&)>& on_check) {
  SettleResult r;
  const double t0 = sim.time();
  const double g = norm(sim.settings().gravity);
  for (;;) {
    const double t_next = sim.time() + c.check_interval;
    while (sim.time() < t_next - 0.5 * sim.time_step()) sim.step();
    const Particles& p = sim.particles();
    double ref = 0;
    for (std::size_t i = 0; i < p.size(); ++i) ref += p.mass[i] * g * 2 * p.radius[i];
    r.kinetic_energy = p.kinetic_energy();
    r.ke_ratio = ref > 0 ? r.kinetic_energy / ref : 0.0;
    r.time = sim.time() - t0;
    r.at_rest = r.ke_ratio <= c.ke_ratio && r.time >= c.min_time;
    if (on_check) on_check(r);
    if (r.at_rest || r.time >= c.max_time) return r;
  }
}

std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const std::vector<Vec3>& x,
                                                                   const std::vector<double>& r,
                                                                   std::size_t limit) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  const std::size_t n = x.size();
  if (n < 2) return out;
  double rmax = 0;
  Vec3 lo = x[0], hi = x[0];
  for (std::size_t i = 0; i < n; ++i) {
    rmax = std::max(rmax, r[i]);
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[i][k]), hi[k] = std::max(hi[k], x[i][k]);
  }
  // Cells of two largest radii: an overlapping pair lies in the same or a neighbouring cell. The
  // count per direction is capped so a sparse cloud (or a far outlier) does not need a huge grid:
  // the cells are hashed.
  const double h = std::max(2 * rmax, 1e-300);
  auto cell = [&](const Vec3& p, int k) { return static_cast<std::int64_t>(std::floor((p[k] - lo[k]) / h)); };
  auto key = [](std::int64_t a, std::int64_t b, std::int64_t c) {
    return (static_cast<std::uint64_t>(a) * 73856093u) ^ (static_cast<std::uint64_t>(b) * 19349663u) ^
           (static_cast<std::uint64_t>(c) * 83492791u);
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  grid.reserve(n);
  for (std::size_t i = 0; i < n; ++i) grid[key(cell(x[i], 0), cell(x[i], 1), cell(x[i], 2))].push_back(i);
  for (std::size_t i = 0; i < n && out.size() < limit; ++i) {
    const std::int64_t cx = cell(x[i], 0), cy = cell(x[i], 1), cz = cell(x[i], 2);
    for (std::int64_t a = cx - 1; a <= cx + 1; ++a)
      for (std::int64_t b = cy - 1; b <= cy + 1; ++b)
        for (std::int64_t c = cz - 1; c <= cz + 1; ++c) {
          const auto it = grid.find(key(a, b, c));
          if (it == grid.end()) continue;
          for (std::size_t j : it->second) {
            if (j <= i) continue;
            // a hash collision can bring a far cell's grains: the distance test sorts them out
            const double s = r[i] + r[j];
            if (norm2(x[i] - x[j]) < s * s * (1 - 1e-12)) out.emplace_back(i, j);
          }
        }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (out.size() > limit) out.resize(limit);
  return out;
}

}  // namespace erosim::dem
