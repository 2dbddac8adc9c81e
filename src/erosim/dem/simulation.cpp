#include "erosim/dem/simulation.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "erosim/core/log.hpp"
#include "erosim/dem/contact_kernel.hpp"

namespace erosim::dem {

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::integrate:
      return "integrate";
    case Phase::neighbour:
      return "neighbour";
    case Phase::pair:
      return "pair_and_wall_forces";
    case Phase::wall_reduce:
      return "reduce";
    case Phase::post_force:
      return "post_force";
    default:
      return "?";
  }
}

namespace {
using Clock = std::chrono::steady_clock;
// Below this many particles a parallel region costs more than it saves.
constexpr long parallel_threshold = 512;
// Particles per block of the pair loop: the unit of the OpenMP schedule and of the wall-force
// partial sums (summed in block order, so wall forces do not depend on the thread count either).
constexpr long wall_block = 128;

bool same(const Vec3& a, const Vec3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

/// Times one phase of the step skeleton into its accumulator.
class PhaseTimer {
 public:
  explicit PhaseTimer(double& acc) : acc_(acc), start_(Clock::now()) {}
  ~PhaseTimer() { acc_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& acc_;
  Clock::time_point start_;
};
}  // namespace

Simulation::Simulation(MaterialTable materials, Settings settings)
    : materials_(std::move(materials)), settings_(std::move(settings)) {
  if (materials_.stride() != materials_.size()) materials_.finalize();
}

double Simulation::rayleigh_time() const {
  // the smallest over the particles (dem/material.hpp rayleigh_time)
  double tr = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p_.size(); ++i) {
    tr = std::min(tr, dem::rayleigh_time(materials_[p_.material[i]], p_.radius[i]));
  }
  return tr;
}

double Simulation::stability_limit() const {
  if (settings_.contact.normal == NormalKind::linear) {
    double mmin = std::numeric_limits<double>::infinity();
    for (double m : p_.mass) mmin = std::min(mmin, m);
    return 0.2 * std::numbers::pi * std::sqrt(0.5 * mmin / settings_.contact.linear_stiffness);
  }
  return 0.2 * rayleigh_time();
}

void Simulation::setup() {
  for (int m : p_.material)
    if (m < 0 || m >= materials_.size()) throw std::invalid_argument("particle material index out of range");
  for (const Wall& w : walls_)
    if (w.material < 0 || w.material >= materials_.size())
      throw std::invalid_argument("wall material index out of range");
  const double limit = stability_limit();
  if (settings_.time_step > 0) {
    dt_ = settings_.time_step;
  } else {
    if (!std::isfinite(limit)) throw std::invalid_argument("no particles: give the time step explicitly");
    dt_ = settings_.rayleigh_fraction *
          (settings_.contact.normal == NormalKind::linear ? limit / 0.2 : rayleigh_time());
  }
  if (dt_ > limit * (1.0 + 1e-9)) {
    const std::string msg =
        fmt::format("time step {:.4g} s exceeds the stability limit {:.4g} s (0.2 x Rayleigh time {:.4g} s)",
                    dt_, limit, rayleigh_time());
    if (!settings_.allow_large_time_step) throw std::invalid_argument(msg);
    core::log_warning("{} (allowed by allow_large_time_step)", msg);
  }
  double rsum = 0;
  max_radius_ = 0;
  for (double r : p_.radius) {
    rsum += r;
    max_radius_ = std::max(max_radius_, r);
  }
  const double rmean = p_.size() ? rsum / static_cast<double>(p_.size()) : 1e-3;
  skin_ = settings_.skin > 0 ? settings_.skin : 0.5 * rmean;
  reach_ = 0;
  for (const auto& pc : materials_.table())
    reach_ = std::max(reach_, contact_reach(settings_.contact, max_radius_, pc));
  wall_point_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w)
    wall_point_[w] = walls_[w].point + walls_[w].velocity * time_;
  wall_history_.assign(walls_.size() * p_.size(), ContactHistory{});
  setup_done_ = true;
  stale_ = true;
  rebuild_neighbours();
  pair_forces();
  wall_forces_and_reduce();
  if (post_force)
    post_force(*this);
  else if (post_force_range)
    post_force_range(*this, 0, p_.size());
}

void Simulation::step() {
  if (!setup_done_) setup();
  auto& T = timers_;
  {
    PhaseTimer t(T[static_cast<int>(Phase::integrate)]);
    initial_integrate();
  }
  {
    PhaseTimer t(T[static_cast<int>(Phase::neighbour)]);
    if (neighbours_stale()) rebuild_neighbours();
  }
  {
    PhaseTimer t(T[static_cast<int>(Phase::pair)]);
    pair_forces();
  }
  {
    // without a post_force hook the final half-kick of each particle follows its reduction in the
    // same pass (the same arithmetic: one parallel region and one sweep over the arrays fewer)
    // (a post_force_range hook runs inside this pass, between the reduction and the kick)
    PhaseTimer t(T[static_cast<int>(Phase::wall_reduce)]);
    wall_forces_and_reduce(!post_force, !post_force && post_force_range);
  }
  if (post_force) {
    {
      PhaseTimer t(T[static_cast<int>(Phase::post_force)]);
      post_force(*this);
    }
    PhaseTimer t(T[static_cast<int>(Phase::integrate)]);
    final_integrate();
  }
  time_ += dt_;
  ++steps_;
}

void Simulation::initial_integrate() {
  const double dt = dt_, dtf = 0.5 * dt_;
  const long n = static_cast<long>(p_.size());
  if (x_at_build_.size() != p_.size()) {  // particles added since the last build: rebuild anyway
    x_at_build_.resize(p_.size(), Vec3{});
    stale_ = true;
  }
  Vec3* x = p_.x.data();
  Vec3* v = p_.v.data();
  Vec3* w = p_.w.data();
  const Vec3* f = p_.f.data();
  const Vec3* t = p_.t.data();
  const double* im = p_.inv_mass.data();
  const double* ii = p_.inv_inertia.data();
  const std::uint32_t* fl = p_.flags.data();
  const Vec3* x0 = x_at_build_.data();
  double md = 0;
  const int nt = n > parallel_threshold ? omp_get_max_threads() : 1;
  const long* rg = thread_ranges(nt).data();
#pragma omp parallel num_threads(nt) reduction(max : md) if (nt > 1)
  for (int th = omp_get_thread_num(); th < nt; th += omp_get_num_threads())
    for (long i = rg[th]; i < rg[th + 1]; ++i) {
      if (!(fl[i] & fixed_motion)) {
        v[i] += f[i] * (dtf * im[i]);
        w[i] += t[i] * (dtf * ii[i]);
      }
      x[i] += v[i] * dt;
      md = std::max(md, norm2(x[i] - x0[i]));
    }
  max_disp2_ = md;
  for (std::size_t k = 0; k < walls_.size(); ++k)
    wall_point_[k] = walls_[k].point + walls_[k].velocity * (time_ + dt_);
}

void Simulation::final_integrate() {
  const double dtf = 0.5 * dt_;
  const long n = static_cast<long>(p_.size());
  Vec3* v = p_.v.data();
  Vec3* w = p_.w.data();
  const Vec3* f = p_.f.data();
  const Vec3* t = p_.t.data();
  const double* im = p_.inv_mass.data();
  const double* ii = p_.inv_inertia.data();
  const std::uint32_t* fl = p_.flags.data();
  const int nt = n > parallel_threshold ? omp_get_max_threads() : 1;
  const long* rg = thread_ranges(nt).data();
#pragma omp parallel num_threads(nt) if (nt > 1)
  for (int th = omp_get_thread_num(); th < nt; th += omp_get_num_threads())
    for (long i = rg[th]; i < rg[th + 1]; ++i) {
      if (fl[i] & fixed_motion) continue;
      v[i] += f[i] * (dtf * im[i]);
      w[i] += t[i] * (dtf * ii[i]);
    }
}

bool Simulation::neighbours_stale() const {
  // Verlet criterion: no pair can have come into range while no particle moved half the skin.
  return stale_ || max_disp2_ > 0.25 * skin_ * skin_;
}

Vec3 Simulation::min_image(Vec3 d) const {
  const Domain& D = settings_.domain;
  for (int k = 0; k < 3; ++k) {
    if (!D.periodic[k]) continue;
    const double L = D.hi[k] - D.lo[k];
    d[k] -= L * std::nearbyint(d[k] / L);
  }
  return d;
}

void Simulation::remove_escaped() {
  const Domain& D = settings_.domain;
  const std::size_t n = p_.size();
  std::vector<char> keep(n, 1);
  std::size_t gone = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3& x = p_.x[i];
    for (int k = 0; k < 3; ++k) {
      const double L = D.hi[k] - D.lo[k];
      if (D.periodic[k]) {
        if (x[k] < D.lo[k] || x[k] >= D.hi[k]) x[k] -= L * std::floor((x[k] - D.lo[k]) / L);
      } else if (x[k] < D.lo[k] || x[k] > D.hi[k]) {
        keep[i] = 0;
      }
    }
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) keep[i] = 0;
    if (!keep[i]) ++gone;
  }
  if (!gone) return;
  removed_ += gone;
  for (std::size_t i = 0; i < n; ++i)
    if (!keep[i]) removed_mass_ += p_.mass[i];
  if (settings_.warn_on_escape)
    core::log_warning("{} particle(s) left the domain at t = {:.6g} s and were removed ({} in total)", gone,
                      time_, removed_);
  compact_particles(keep);
}

void Simulation::remove_particles(const std::vector<char>& keep) {
  if (keep.size() != p_.size())
    throw std::invalid_argument(
        fmt::format("remove_particles: {} flags for {} particles", keep.size(), p_.size()));
  std::size_t gone = 0;
  for (char k : keep) gone += !k;
  if (gone == 0) return;
  if (x_at_build_.size() == keep.size()) {  // the displacement reference follows its particles
    std::size_t k = 0;
    for (std::size_t i = 0; i < keep.size(); ++i)
      if (keep[i]) x_at_build_[k++] = x_at_build_[i];
    x_at_build_.resize(k);
  }
  compact_particles(keep);
  // (the next step rebuilds the neighbour list from the compacted one, as after an escape)
  stale_ = true;
}

void Simulation::compact_particles(const std::vector<char>& keep) {
  const std::size_t n = p_.size();
  // old index -> new index, to carry the contact history over
  std::vector<std::int64_t> map(n, -1);
  std::int64_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) map[i] = k++;
  const std::size_t nn = static_cast<std::size_t>(k);
  if (nl_.offset.size() == n + 1) {
    NeighbourList r;
    r.offset.assign(nn + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      for (std::uint32_t q = nl_.offset[i]; q < nl_.offset[i + 1]; ++q) {
        const std::int64_t j = map[nl_.partner[q]];
        if (j < 0) continue;
        r.partner.push_back(static_cast<std::uint32_t>(j));
        r.history.push_back(nl_.history[q]);
      }
      r.offset[map[i] + 1] = static_cast<std::uint32_t>(r.partner.size());
    }
    for (std::size_t i = 0; i < nn; ++i) r.offset[i + 1] = std::max(r.offset[i + 1], r.offset[i]);
    nl_ = std::move(r);
  }
  std::vector<ContactHistory> wh(walls_.size() * nn);
  for (std::size_t w = 0; w < walls_.size(); ++w)
    for (std::size_t i = 0; i < n; ++i)
      if (keep[i]) wh[map[i] * walls_.size() + w] = wall_history_[i * walls_.size() + w];
  wall_history_ = std::move(wh);
  p_.compact(keep);
}

void Simulation::sort_particles(const std::vector<std::uint32_t>& cell_of) {
  // Counting sort by linked cell, stable (ties keep their index order): deterministic and the same
  // on any thread count. order[new] = old.
  const std::size_t n = p_.size();
  const std::size_t ncell = cell_start_.size() - 1;
  std::vector<std::uint32_t> start(ncell + 1, 0), order(n), inv(n);
  for (std::size_t i = 0; i < n; ++i) ++start[cell_of[i] + 1];
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  for (std::size_t i = 0; i < n; ++i) order[start[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  bool identity = true;
  for (std::size_t k = 0; k < n && identity; ++k) identity = order[k] == k;
  if (identity) return;
  for (std::size_t k = 0; k < n; ++k) inv[order[k]] = static_cast<std::uint32_t>(k);
  p_.permute(order);
  {
    std::vector<std::uint32_t> c(n);
    for (std::size_t k = 0; k < n; ++k) c[k] = cell_of[order[k]];
    cell_of_.swap(c);
  }
  const std::size_t nw = walls_.size();
  if (nw) {
    std::vector<ContactHistory> wh(wall_history_.size());
    for (std::size_t k = 0; k < n; ++k)
      std::copy_n(wall_history_.begin() + static_cast<std::ptrdiff_t>(order[k] * nw), nw,
                  wh.begin() + static_cast<std::ptrdiff_t>(k * nw));
    wall_history_.swap(wh);
  }
  // The old list in the new indices, for the history carry-over of the rebuild. Only touching pairs
  // carry history (the others' is clear). When the owner changes (new i > new j) the pair is seen
  // from the other side: the tangential spring and the EPSD torque, stored for i, change sign.
  if (nl_.offset.size() == n + 1) {
    struct Carried {
      std::uint32_t i, j;
      ContactHistory h;
    };
    std::vector<Carried> c;
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t q = nl_.offset[i]; q < nl_.offset[i + 1]; ++q) {
        if (!nl_.history[q].touching) continue;
        Carried e{inv[i], inv[nl_.partner[q]], nl_.history[q]};
        if (e.i > e.j) {
          std::swap(e.i, e.j);
          e.h.shear = -e.h.shear;
          e.h.roll = -e.h.roll;
        }
        c.push_back(e);
      }
    std::sort(c.begin(), c.end(),
              [](const Carried& a, const Carried& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); });
    NeighbourList r;
    r.offset.assign(n + 1, 0);
    r.partner.resize(c.size());
    r.history.resize(c.size());
    for (std::size_t k = 0; k < c.size(); ++k) {
      ++r.offset[c[k].i + 1];
      r.partner[k] = c[k].j;
      r.history[k] = c[k].h;
    }
    for (std::size_t i = 0; i < n; ++i) r.offset[i + 1] += r.offset[i];
    nl_ = std::move(r);
  }
  ++sorts_;
}

void Simulation::build_wall_candidates(bool at_build) {
  // A static plane or cylinder wall (the sides of a bed) is checked only for the particles within reach +
  // skin of it at the build: no particle moves more than skin/2 before the next build (the margin
  // is the full skin). After a restore the build positions are gone, so the margin from the current
  // positions is twice the skin (skin/2 already moved + skin/2 still to go, doubled).
  const std::size_t nw = walls_.size(), n = p_.size();
  wall_at_build_.resize(nw);
  always_walls_ = nw > 64 ? ~std::uint64_t{0} : 0;
  for (std::size_t k = 0; k < nw; ++k) {
    const Wall& w = walls_[k];
    wall_at_build_[k] = WallAtBuild{w.point,  w.normal,    w.velocity,  wall_reach_[k], w.type,
                                    w.radius, w.axial_min, w.axial_max, w.inside};
    if (k < 64 && !(w.type != Wall::Type::mesh && same(w.velocity, Vec3{})))
      always_walls_ |= std::uint64_t{1} << k;
  }
  wall_mask_.assign(n, 0);
  if (nw > 64) return;
  const double margin = at_build ? skin_ : 2.0 * skin_;
  const Vec3* x = p_.x.data();
  const double* rad = p_.radius.data();
  std::uint64_t* mask = wall_mask_.data();
  const long nl = static_cast<long>(n);
#pragma omp parallel for schedule(static) if (nl > parallel_threshold)
  for (long il = 0; il < nl; ++il) {
    const std::size_t i = static_cast<std::size_t>(il);
    std::uint64_t m = 0;
    for (std::size_t k = 0; k < nw; ++k) {
      if (always_walls_ & (std::uint64_t{1} << k)) continue;
      const Wall& wk = walls_[k];
      const Vec3 rel = x[i] - wall_point_[k];
      double d;  // distance from the wall surface on the particles' side
      if (wk.type == Wall::Type::plane) {
        d = dot(rel, wk.normal);
      } else {
        // static cylinder: the radial gap; beyond its ends (by more than the margin) no contact
        const double ax = dot(rel, wk.normal);
        const double rho = norm(rel - wk.normal * ax);
        d = wk.inside ? wk.radius - rho : rho - wk.radius;
        if (ax < wk.axial_min - margin || ax > wk.axial_max + margin)
          d = std::numeric_limits<double>::infinity();
      }
      if (d < rad[i] + wall_reach_[k] + margin) m |= std::uint64_t{1} << k;
    }
    mask[i] = m;
  }
}

void Simulation::rebuild_neighbours() {
  const std::size_t n_listed = nl_.offset.empty() ? 0 : nl_.offset.size() - 1;
  if (p_.size() > n_listed && n_listed > 0 && wall_history_.size() == walls_.size() * n_listed) {
    // particles appended since the last build (a feed, dem/packing insert_without_overlap): they
    // start with empty histories; the others keep their contact and wall histories (the spring of
    // a sample's static friction), as if the new ones had been there without touching anything
    wall_history_.resize(walls_.size() * p_.size(), ContactHistory{});
    nl_.offset.resize(p_.size() + 1, nl_.offset.back());
  } else if (wall_history_.size() != walls_.size() * p_.size()) {
    // the particles changed in another way (set up or restored elsewhere): start every history empty
    wall_history_.assign(walls_.size() * p_.size(), ContactHistory{});
    nl_ = NeighbourList{};
  }
  remove_escaped();
  const std::size_t n = p_.size();
  const long nl_count = static_cast<long>(n);
  const bool par = nl_count > parallel_threshold;
  const Domain& D = settings_.domain;
  for (double r : p_.radius) max_radius_ = std::max(max_radius_, r);
  const double cutoff_max = 2.0 * max_radius_ + skin_ + reach_;

  // Linked cells: cell edge >= the largest interaction range, grid not larger than ~8 cells/particle.
  Vec3 L = D.hi - D.lo;
  for (int k = 0; k < 3; ++k)
    if (D.periodic[k] && L[k] < 2.0 * cutoff_max)
      throw std::invalid_argument(
          fmt::format("periodic length {:.4g} m in direction {} is shorter than twice the "
                      "interaction range {:.4g} m",
                      L[k], "xyz"[k], cutoff_max));
  double cs = cutoff_max;
  const double max_cells = 8.0 * static_cast<double>(n) + 1000.0;
  const double vol = std::max(L.x, cs) * std::max(L.y, cs) * std::max(L.z, cs);
  cs = std::max(cs, std::cbrt(vol / max_cells));
  std::array<int, 3> nc{};
  Vec3 cl;
  for (int k = 0; k < 3; ++k) {
    nc[k] = std::max(1, static_cast<int>(std::floor(L[k] / cs)));
    cl[k] = L[k] / nc[k];
    if (!(cl[k] > 0)) cl[k] = cs;
  }
  const std::size_t ncell = static_cast<std::size_t>(nc[0]) * nc[1] * nc[2];
  auto cell_coord = [&](const Vec3& x, int k) {
    int c = static_cast<int>(std::floor((x[k] - D.lo[k]) / cl[k]));
    return std::clamp(c, 0, nc[k] - 1);
  };
  cell_of_.resize(n);
  {
    const Vec3* x = p_.x.data();
    std::uint32_t* co = cell_of_.data();
#pragma omp parallel for schedule(static) if (par)
    for (long il = 0; il < nl_count; ++il) {
      const Vec3& xi = x[il];
      co[il] = static_cast<std::uint32_t>(
          (static_cast<std::size_t>(cell_coord(xi, 2)) * nc[1] + cell_coord(xi, 1)) * nc[0] +
          cell_coord(xi, 0));
    }
  }
  cell_start_.assign(ncell + 1, 0);
  // Spatial sort at fixed build counts (deterministic, and restored with builds_ by a checkpoint).
  if (settings_.sort_interval > 0 && n >= settings_.sort_min_particles &&
      builds_ % settings_.sort_interval == 0 && (!post_force || settings_.sort_with_post_force))
    sort_particles(cell_of_);
  // Bin the particles (a counting sort of the indices by cell; after a spatial sort the identity).
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_particles_.resize(n);
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) cell_particles_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);

  // Half list (j > i) from the 27-cell stencil, gathered per thread in index order.
  const bool any_periodic = D.periodic[0] || D.periodic[1] || D.periodic[2];
  count_.assign(n + 1, 0);
  const int nthreads = omp_get_max_threads();
  thread_pairs_.resize(static_cast<std::size_t>(nthreads));
  thread_first_.assign(static_cast<std::size_t>(nthreads), n);
  thread_last_.assign(static_cast<std::size_t>(nthreads), 0);
  const double skin_reach = skin_ + reach_;
  bool wraps_onto_itself = false;
  for (int k = 0; k < 3; ++k) wraps_onto_itself = wraps_onto_itself || (D.periodic[k] && nc[k] < 3);
#pragma omp parallel if (par)
  {
    const int tid = omp_get_thread_num();
    auto& out = thread_pairs_[static_cast<std::size_t>(tid)];
    out.clear();
    std::size_t first = n, last = 0;
    std::vector<std::uint32_t> mine;
    std::array<std::size_t, 27> cells{};
#pragma omp for schedule(static)
    for (long il = 0; il < nl_count; ++il) {
      const std::size_t i = static_cast<std::size_t>(il);
      first = std::min(first, i);
      last = std::max(last, i + 1);
      const Vec3 xi = p_.x[i];
      const double ri = p_.radius[i];
      const int cx = cell_coord(xi, 0), cy = cell_coord(xi, 1), cz = cell_coord(xi, 2);
      int nstencil = 0;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            int c3[3] = {cx + dx, cy + dy, cz + dz};
            bool ok = true;
            for (int k = 0; k < 3; ++k) {
              if (c3[k] < 0 || c3[k] >= nc[k]) {
                if (D.periodic[k])
                  c3[k] = (c3[k] + nc[k]) % nc[k];
                else
                  ok = false;
              }
            }
            if (!ok) continue;
            const std::size_t c = (static_cast<std::size_t>(c3[2]) * nc[1] + c3[1]) * nc[0] + c3[0];
            // (a periodic direction of one or two cells maps several offsets onto one cell)
            if (!wraps_onto_itself ||
                std::find(cells.begin(), cells.begin() + nstencil, c) == cells.begin() + nstencil)
              cells[static_cast<std::size_t>(nstencil++)] = c;
          }
      mine.clear();
      for (int s = 0; s < nstencil; ++s) {
        const std::size_t c = cells[static_cast<std::size_t>(s)];
        for (std::uint32_t q = cell_start_[c]; q < cell_start_[c + 1]; ++q) {
          const std::uint32_t j = cell_particles_[q];
          if (j <= i) continue;
          Vec3 d = xi - p_.x[j];
          if (any_periodic) d = min_image(d);
          const double rc = ri + p_.radius[j] + skin_reach;
          if (norm2(d) < rc * rc) mine.push_back(j);
        }
      }
      std::sort(mine.begin(), mine.end());
      count_[i + 1] = static_cast<std::uint32_t>(mine.size());
      out.insert(out.end(), mine.begin(), mine.end());
    }
    thread_first_[static_cast<std::size_t>(tid)] = first;
    thread_last_[static_cast<std::size_t>(tid)] = last;
  }
  NeighbourList& nl = spare_list_;  // the list before last: its storage is reused
  nl.offset.resize(n + 1);
  nl.offset[0] = 0;
  for (std::size_t i = 0; i < n; ++i) nl.offset[i + 1] = nl.offset[i] + count_[i + 1];
  nl.partner.resize(nl.offset[n]);
  nl.history.resize(nl.partner.size());  // every entry is written below (carried over or cleared)
#pragma omp parallel for schedule(static, 1) if (par)
  for (int t = 0; t < nthreads; ++t) {
    const auto ts = static_cast<std::size_t>(t);
    if (thread_first_[ts] < thread_last_[ts])
      std::copy(thread_pairs_[ts].begin(), thread_pairs_[ts].end(),
                nl.partner.begin() + nl.offset[thread_first_[ts]]);
  }

  // Carry the contact history over (both lists are sorted by partner within each particle); a new
  // pair starts with a clear history. One parallel pass writes every entry.
  const bool have_old = nl_.offset.size() == n + 1;
#pragma omp parallel for schedule(static) if (par)
  for (long il = 0; il < nl_count; ++il) {
    const std::size_t i = static_cast<std::size_t>(il);
    std::uint32_t a = have_old ? nl_.offset[i] : 0, ae = have_old ? nl_.offset[i + 1] : 0;
    for (std::uint32_t b = nl.offset[i]; b < nl.offset[i + 1]; ++b) {
      while (a < ae && nl_.partner[a] < nl.partner[b]) ++a;
      nl.history[b] = a < ae && nl_.partner[a] == nl.partner[b] ? nl_.history[a] : ContactHistory{};
    }
  }
  transpose(nl, par ? nthreads : 1);
  // The old list becomes the spare: no reallocation while the size is steady.
  std::swap(nl_, spare_list_);
  pair_result_.resize(nl_.pairs());
  pair_acting_.assign(nl_.pairs(), 0);
  x_at_build_ = p_.x;
  refresh_wall_reach();
  build_wall_candidates(true);
  max_disp2_ = 0;
  stale_ = false;
  ++builds_;
}

void Simulation::transpose(NeighbourList& nl, int nthreads) {
  // For each particle j the pairs (i, j) in increasing pair order (the fixed summation order of the
  // reduction). The pairs are cut into one contiguous range per thread; each thread counts its
  // range's partners, the counts become each thread's first slot per j (thread order = pair order),
  // and each thread fills its slots in pair order: the serial counting sort's result, in parallel.
  const std::size_t n = nl.offset.size() - 1, np = nl.partner.size();
  const auto nt = static_cast<std::size_t>(std::max(1, nthreads));
  rev_count_.resize(nt);
  const std::uint32_t* partner = nl.partner.data();
  const auto chunk = [&](std::size_t t) { return std::pair{np * t / nt, np * (t + 1) / nt}; };
  nl.rev_offset.resize(n + 1);
  nl.rev_pair.resize(np);
  const int threads = static_cast<int>(nt);
#pragma omp parallel num_threads(threads) if (nt > 1)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    for (std::size_t tt = t; tt < nt; tt += static_cast<std::size_t>(omp_get_num_threads())) {
      auto& c = rev_count_[tt];
      c.assign(n, 0);
      const auto [q0, q1] = chunk(tt);
      for (std::size_t q = q0; q < q1; ++q) ++c[partner[q]];
    }
#pragma omp barrier
#pragma omp single
    {
      nl.rev_offset[0] = 0;
      for (std::size_t j = 0; j < n; ++j) {
        std::uint32_t slot = nl.rev_offset[j];
        for (std::size_t tt = 0; tt < nt; ++tt) {
          const std::uint32_t k = rev_count_[tt][j];
          rev_count_[tt][j] = slot;
          slot += k;
        }
        nl.rev_offset[j + 1] = slot;
      }
    }
    for (std::size_t tt = t; tt < nt; tt += static_cast<std::size_t>(omp_get_num_threads())) {
      auto& c = rev_count_[tt];
      const auto [q0, q1] = chunk(tt);
      for (std::size_t q = q0; q < q1; ++q) nl.rev_pair[c[partner[q]]++] = static_cast<std::uint32_t>(q);
    }
  }
}

void Simulation::refresh_wall_reach() {
  const std::size_t nw = walls_.size();
  wall_reach_.assign(nw, 0.0);
  for (std::size_t k = 0; k < nw; ++k)
    for (int m = 0; m < materials_.size(); ++m)
      wall_reach_[k] = std::max(wall_reach_[k], contact_reach(settings_.contact, max_radius_,
                                                              materials_.pair(m, walls_[k].material)));
}

const std::vector<long>& Simulation::thread_ranges(int nt) {
  const long n = static_cast<long>(p_.size());
  if (ranges_threads_ == nt && ranges_builds_ == builds_ &&
      ranges_.size() == static_cast<std::size_t>(nt) + 1 && ranges_.back() == n)
    return ranges_;
  // Work of a block of particles: 3 per particle (integration, the transposed pairs), 5 per
  // candidate wall, 1 per listed pair and 4 more per touching pair (the contact law); from the list
  // of the last build.
  const bool have_list = nl_.offset.size() == p_.size() + 1 && nl_.history.size() == nl_.partner.size();
  const long nblock = (n + wall_block - 1) / wall_block;
  std::vector<double> cum(static_cast<std::size_t>(nblock) + 1, 0.0);
  // the blocks' work in parallel (a pass over every listed pair), summed in block order below
#pragma omp parallel for schedule(static) num_threads(nt) if (nt > 1)
  for (long b = 0; b < nblock; ++b) {
    const long i0 = b * wall_block, i1 = std::min(n, i0 + wall_block);
    double wk = 3.0 * static_cast<double>(i1 - i0);
    if (wall_mask_.size() == p_.size())  // candidate walls: ~ a touching pair each
      for (long i = i0; i < i1; ++i) wk += 5.0 * std::popcount(wall_mask_[static_cast<std::size_t>(i)]);
    if (have_list)
      for (std::uint32_t q = nl_.offset[static_cast<std::size_t>(i0)];
           q < nl_.offset[static_cast<std::size_t>(i1)]; ++q)
        wk += nl_.history[q].touching ? 5.0 : 1.0;
    cum[static_cast<std::size_t>(b) + 1] = wk;
  }
  for (long b = 0; b < nblock; ++b) cum[static_cast<std::size_t>(b) + 1] += cum[static_cast<std::size_t>(b)];
  ranges_.assign(static_cast<std::size_t>(nt) + 1, n);
  ranges_[0] = 0;
  long b = 0;
  for (int t = 1; t < nt; ++t) {
    const double target = cum.back() * t / nt;
    while (b < nblock && cum[static_cast<std::size_t>(b)] < target) ++b;
    ranges_[static_cast<std::size_t>(t)] =
        std::max(ranges_[static_cast<std::size_t>(t) - 1], std::min(n, b * wall_block));
  }
  ranges_threads_ = nt;
  ranges_builds_ = builds_;
  return ranges_;
}

void Simulation::pair_forces() {
  // One pass over the particles: for i, gravity, its walls (in wall order) and the pairs it owns
  // (in list order) are summed at once; of each pair only the part of the partner j is stored, for
  // the reduction. The summation order per particle is that of the two-pass form (gravity, walls,
  // own pairs, then the transposed pairs), fixed by the list, so the result does not depend on the
  // number of threads.
  const ContactModel& model = settings_.contact;
  const bool any_periodic =
      settings_.domain.periodic[0] || settings_.domain.periodic[1] || settings_.domain.periodic[2];
  const std::size_t nw = walls_.size();
  refresh_wall_reach();
  // walls changed since the masks were made are checked for every particle
  std::uint64_t always = always_walls_;
  if (wall_at_build_.size() != nw || wall_mask_.size() != p_.size()) {
    always = ~std::uint64_t{0};
  } else {
    for (std::size_t k = 0; k < nw && k < 64; ++k) {
      const WallAtBuild& b = wall_at_build_[k];
      const Wall& w = walls_[k];
      if (!(w.type != Wall::Type::mesh && same(b.point, w.point) && same(b.normal, w.normal) &&
            same(b.velocity, w.velocity) && same_shape(b, w) && wall_reach_[k] <= b.reach))
        always |= std::uint64_t{1} << k;
    }
  }
  const long n = static_cast<long>(p_.size());
  const long nblock = (n + wall_block - 1) / wall_block;
  wall_part_.assign(static_cast<std::size_t>(nblock) * nw, Vec3{});
  dispatch_contact(model, [&]<NormalKind N, RollingKind R, CohesionKind C>() {
    const Vec3* x = p_.x.data();
    const Vec3* v = p_.v.data();
    const Vec3* w = p_.w.data();
    const double* rad = p_.radius.data();
    const double* mass = p_.mass.data();
    const double* inr = p_.inertia.data();
    const int* mat = p_.material.data();
    Vec3* fo = p_.f.data();
    Vec3* to = p_.t.data();
    const std::uint32_t* off = nl_.offset.data();
    const std::uint32_t* partner = nl_.partner.data();
    ContactHistory* hist = nl_.history.data();
    ContactHistory* whist = wall_history_.data();
    const std::uint64_t* wmask = wall_mask_.data();
    const bool all_walls = always == ~std::uint64_t{0};
    PairResult* pr = pair_result_.data();
    std::uint8_t* acting = pair_acting_.data();
    Vec3* wpart = wall_part_.data();
    const PairCoefficients* tab = materials_.table().data();
    const int stride = materials_.stride();
    const Vec3 g = settings_.gravity;
    const double dt = dt_;
    // locals of the parallel region (firstprivate below): not reloaded through the shared frame
    // after every store to the pair and history arrays
    const bool periodic = any_periodic;
    const std::size_t nwall = nw;
    const long np = n;
    const std::uint64_t always_on = always;
    const Wall* wl = walls_.data();
    const Vec3* wpt = wall_point_.data();
    const double* wreach = wall_reach_.data();
    const int nt = n > parallel_threshold ? omp_get_max_threads() : 1;
    const long* rg = thread_ranges(nt).data();
#pragma omp parallel num_threads(nt) if (nt > 1)                                                        \
    firstprivate(x, v, w, rad, mass, inr, mat, fo, to, off, partner, hist, whist, wmask, all_walls, pr, \
                 acting, wpart, tab, stride, g, dt, periodic, nwall, np, always_on, wl, wpt, wreach, rg, nt)
    for (int th = omp_get_thread_num(); th < nt; th += omp_get_num_threads())
      for (long b = rg[th] / wall_block; b < (rg[th + 1] + wall_block - 1) / wall_block; ++b) {
        Vec3* part = wpart + static_cast<std::size_t>(b) * nwall;
        const long iend = std::min(np, (b + 1) * wall_block);
        for (long il = b * wall_block; il < iend; ++il) {
          const std::size_t i = static_cast<std::size_t>(il);
          const Vec3 xi = x[i], vi = v[i], wi = w[i];
          const double ri = rad[i], mi = mass[i], Ii = inr[i];
          const PairCoefficients* row = tab + mat[i] * stride;
          Vec3 F = g * mi, T;
          // walls, in wall order
          std::uint64_t todo = all_walls ? 0 : (wmask[i] | always_on);
          for (std::size_t k = 0; all_walls ? k < nwall : todo != 0; ++k) {
            if (!all_walls) {
              k = static_cast<std::size_t>(std::countr_zero(todo));
              todo &= todo - 1;
              if (k >= nwall) break;
            }
            ContactHistory& h = whist[i * nwall + k];
            const Wall& wall = wl[k];
            Vec3 nrm;
            double delta;
            if (!wall_overlap(wall, wpt[k], xi, ri, h.touching ? wreach[k] : 0.0, nrm, delta)) {
              if (h.touching) h = ContactHistory{};  // (untouched histories are already clear: no store)
              continue;
            }
            ContactInput in;
            in.n = nrm;
            in.delta = delta;
            const double a = ri - delta;  // lever arm to the wall surface
            in.v_rel = vi + cross(wi, nrm * (-a)) - wall.velocity;
            in.w_rel = wi;
            in.r_star = ri;
            in.m_star = mi;
            in.i_star = Ii;
            in.i_roll = Ii + mi * ri * ri;
            in.r_min = ri;
            ContactOutput o;
            if (!contact_force<N, R, C>(model, row[wall.material], in, h, dt, o)) continue;
            F += o.force;
            T += cross(nrm, o.f_tangential) * (-a) + o.rolling_torque;
            part[k] -= o.force;
          }
          // the pairs i owns, in list order
          for (std::uint32_t q = off[i]; q < off[i + 1]; ++q) {
            const std::uint32_t j = partner[q];
            Vec3 d = xi - x[j];
            if (periodic) d = min_image(d);
            const double r2 = norm2(d);
            const double rj = rad[j];
            const double rs = ri + rj;
            ContactHistory& h = hist[q];
            if (r2 >= rs * rs && !h.touching) {
              acting[q] = 0;
              continue;
            }
            const double dist = std::sqrt(r2);
            ContactInput in;
            in.delta = rs - dist;
            in.n = d * (1.0 / dist);
            const double ai = ri - 0.5 * in.delta, aj = rj - 0.5 * in.delta;
            in.v_rel = (vi + cross(wi, in.n * (-ai))) - (v[j] + cross(w[j], in.n * aj));
            in.w_rel = wi - w[j];
            in.r_star = ri * rj / rs;
            const double mj = mass[j], Ij = inr[j];
            in.m_star = mi * mj / (mi + mj);
            in.i_star = Ii * Ij / (Ii + Ij);
            const double Ir_i = Ii + mi * ri * ri, Ir_j = Ij + mj * rj * rj;
            in.i_roll = Ir_i * Ir_j / (Ir_i + Ir_j);
            in.r_min = std::min(ri, rj);
            ContactOutput o;
            if (!contact_force<N, R, C>(model, row[mat[j]], in, h, dt, o)) {
              acting[q] = 0;
              continue;
            }
            const Vec3 c = cross(in.n, o.f_tangential);
            F += o.force;
            T += c * (-ai) + o.rolling_torque;
            pr[q] = PairResult{o.force, c * (-aj) - o.rolling_torque};
            acting[q] = 1;
          }
          fo[i] = F;
          to[i] = T;
        }
      }
  });
}

void Simulation::wall_forces_and_reduce(bool and_final_integrate, bool with_range_hook) {
  // The transposed part: the pairs where i is the second member, in increasing pair order.
  const long n = static_cast<long>(p_.size());
  const std::uint32_t* roff = nl_.rev_offset.data();
  const std::uint32_t* rpair = nl_.rev_pair.data();
  const PairResult* pr = pair_result_.data();
  const std::uint8_t* acting = pair_acting_.data();
  Vec3* fo = p_.f.data();
  Vec3* to = p_.t.data();
  const bool kick = and_final_integrate;
  const double dtf = 0.5 * dt_;
  Vec3* vel = p_.v.data();
  Vec3* om = p_.w.data();
  const double* im = p_.inv_mass.data();
  const double* ii = p_.inv_inertia.data();
  const std::uint32_t* fl = p_.flags.data();
  const int nt = n > parallel_threshold ? omp_get_max_threads() : 1;
  const long* rg = thread_ranges(nt).data();
  const auto* hook = with_range_hook ? &post_force_range : nullptr;
#pragma omp parallel num_threads(nt) if (nt > 1)
  for (int th = omp_get_thread_num(); th < nt; th += omp_get_num_threads()) {
    // with a range hook the kick waits for it: reduce the range, hook, then kick the range
    const bool kick_now = kick && !hook;
    for (long il = rg[th]; il < rg[th + 1]; ++il) {
      const std::size_t i = static_cast<std::size_t>(il);
      Vec3 F = fo[i], T = to[i];
      for (std::uint32_t r = roff[i]; r < roff[i + 1]; ++r) {
        const std::uint32_t q = rpair[r];
        if (!acting[q]) continue;  // (a pair without force adds zeros)
        const PairResult& pq = pr[q];
        F -= pq.force;
        T += pq.torque_j;
      }
      fo[i] = F;
      to[i] = T;
      if (kick_now && !(fl[i] & fixed_motion)) {  // final_integrate() for particle i
        vel[i] += F * (dtf * im[i]);
        om[i] += T * (dtf * ii[i]);
      }
    }
    if (!hook) continue;
    (*hook)(*this, static_cast<std::size_t>(rg[th]), static_cast<std::size_t>(rg[th + 1]));
    if (kick)
      for (long il = rg[th]; il < rg[th + 1]; ++il) {
        const std::size_t i = static_cast<std::size_t>(il);
        if (fl[i] & fixed_motion) continue;
        vel[i] += fo[i] * (dtf * im[i]);
        om[i] += to[i] * (dtf * ii[i]);
      }
  }
  const std::size_t nw = walls_.size();
  const std::size_t nblock = nw ? wall_part_.size() / nw : 0;
  for (std::size_t k = 0; k < nw; ++k) {
    Vec3 s;
    for (std::size_t b = 0; b < nblock; ++b) s += wall_part_[b * nw + k];
    walls_[k].force = s;
  }
}

std::vector<int> Simulation::contact_counts() const {
  std::vector<int> c(p_.size(), 0);
  for (std::size_t i = 0; i + 1 < nl_.offset.size(); ++i)
    for (std::uint32_t q = nl_.offset[i]; q < nl_.offset[i + 1]; ++q)
      if (nl_.history[q].touching) {
        ++c[i];
        ++c[nl_.partner[q]];
      }
  return c;
}

ContactStatistics Simulation::contact_statistics() const {
  ContactStatistics s;
  const std::size_t n = p_.size();
  if (nl_.offset.size() != n + 1) return s;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t q = nl_.offset[i]; q < nl_.offset[i + 1]; ++q) {
      if (!nl_.history[q].touching) continue;
      const std::uint32_t j = nl_.partner[q];
      ++s.contacts;
      const double d = norm(min_image(p_.x[i] - p_.x[j]));
      const double delta = p_.radius[i] + p_.radius[j] - d;
      s.max_overlap_ratio = std::max(s.max_overlap_ratio, delta / std::min(p_.radius[i], p_.radius[j]));
    }
  }
  for (std::size_t k = 0; k < walls_.size(); ++k)
    for (std::size_t i = 0; i < n && i * walls_.size() + k < wall_history_.size(); ++i) {
      if (!wall_history_[i * walls_.size() + k].touching) continue;
      ++s.wall_contacts;
      Vec3 nrm;
      double delta;
      if (wall_overlap(walls_[k], wall_point_[k], p_.x[i], p_.radius[i], 0.0, nrm, delta))
        s.max_overlap_ratio = std::max(s.max_overlap_ratio, delta / p_.radius[i]);
    }
  s.coordination_number = n ? 2.0 * static_cast<double>(s.contacts) / static_cast<double>(n) : 0.0;
  return s;
}

}  // namespace erosim::dem
