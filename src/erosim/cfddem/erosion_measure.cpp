#include "erosim/cfddem/erosion_measure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace erosim::cfddem {

namespace {
double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}
/// Volume of the sphere of radius r centred at height zc between the planes z = a and z = b (a < b):
/// the integral of pi (r^2 - (z - zc)^2) dz over the overlap.
double sphere_slab_volume(double r, double zc, double a, double b) {
  const double lo = std::max(a, zc - r) - zc, hi = std::min(b, zc + r) - zc;
  if (hi <= lo) return 0;
  const auto F = [r](double s) { return r * r * s - s * s * s / 3.0; };
  return std::numbers::pi * (F(hi) - F(lo));
}
constexpr double to_mm_per_hr = 1e3 * 3600.0;  // m/s -> mm/hr
}  // namespace

ErodedLedger::ErodedLedger(const dem::Particles& p, const dem::Vec3& lo, const dem::Vec3& hi, double surface,
                           ErosionRule rule)
    : lo_(lo), hi_(hi), surface_(surface), rule_(rule) {
  std::int64_t max_id = -1;
  for (auto id : p.id) max_id = std::max(max_id, id);
  state_.assign(static_cast<std::size_t>(max_id + 1), -1);
  volume_.assign(state_.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& x = p.x[i];
    if (x.x < lo.x || x.x > hi.x || x.y < lo.y || x.y > hi.y || x.z < lo.z || x.z > hi.z) continue;
    const auto id = static_cast<std::size_t>(p.id[i]);
    state_[id] = 0;
    volume_[id] = sphere_volume(p.radius[i]);
    ++sample_count_;
    sample_volume_ += volume_[id];
  }
}

std::size_t ErodedLedger::update(const dem::Particles& p) {
  std::size_t fresh = 0;
  auto erode = [&](std::size_t id) {
    state_[id] = 1;
    ++eroded_count_;
    eroded_volume_ += volume_[id];
    ++fresh;
  };
  seen_.assign(state_.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto id = p.id[i];
    if (id < 0 || static_cast<std::size_t>(id) >= state_.size()) continue;  // inserted later
    const auto k = static_cast<std::size_t>(id);
    seen_[k] = 1;
    if (state_[k] != 0) continue;
    const double d = 2 * p.radius[i];
    const auto& x = p.x[i];
    const bool lifted = x.z > surface_ + rule_.lift_diameters * d;
    const bool carried =
        x.x > hi_.x + rule_.downstream_diameters * d || x.x < lo_.x - rule_.downstream_diameters * d;
    if (lifted || carried) erode(k);
  }
  // grains of the sample no longer in the simulation left through the outlet
  for (std::size_t k = 0; k < state_.size(); ++k)
    if (state_[k] == 0 && !seen_[k]) erode(k);
  return fresh;
}

double ErodedLedger::mean_grain_volume() const {
  return sample_count_ ? sample_volume_ / static_cast<double>(sample_count_) : 0.0;
}

bool ErodedLedger::in_sample(std::int64_t id) const {
  return id >= 0 && static_cast<std::size_t>(id) < state_.size() && state_[static_cast<std::size_t>(id)] == 0;
}
bool ErodedLedger::is_eroded(std::int64_t id) const {
  return id >= 0 && static_cast<std::size_t>(id) < state_.size() && state_[static_cast<std::size_t>(id)] == 1;
}

namespace {
/// One past the first sample whose eroded depth V / bulk exceeds `max_depth` (the history's size
/// when none does); `receded` says whether one did.
std::size_t depth_limit_end(const std::vector<ErosionSample>& history, double bulk, double max_depth,
                            bool& receded) {
  for (std::size_t i = 0; i < history.size(); ++i)
    if (history[i].eroded_volume_m3 / bulk > max_depth) {
      receded = true;
      return i + 1;
    }
  return history.size();
}

/// The window [a, b] of a rate: its span, the grains eroded in it (N), the resolution (one mean
/// grain over the span) and, with N = 0, the below-resolution bound of 1.84 grains (Gehrels 1986,
/// the 84 % upper limit of a zero count). Returns whether a rate can be given (N > 0).
bool count_window(ErosionRate& r, const ErosionSample& a, const ErosionSample& b, double bulk,
                  double mean_grain_volume) {
  r.window_start_s = a.time_s;
  r.window_end_s = b.time_s;
  r.window_s = b.time_s - a.time_s;
  if (!(r.window_s > 0)) return false;
  r.grains_in_window = b.eroded_grains - a.eroded_grains;
  r.resolution_mm_per_hr = mean_grain_volume / bulk / r.window_s * to_mm_per_hr;
  if (r.grains_in_window > 0) return true;
  r.below_resolution = true;
  r.upper_bound_mm_per_hr = 1.84 * r.resolution_mm_per_hr;
  r.uncertainty_mm_per_hr = r.upper_bound_mm_per_hr;
  return false;
}

/// The rate (mm/hr) and its Poisson uncertainty, rate / sqrt(N).
void set_rate(ErosionRate& r, double rate_mm_per_hr) {
  r.rate_mm_per_hr = rate_mm_per_hr;
  r.uncertainty_mm_per_hr = rate_mm_per_hr / std::sqrt(static_cast<double>(r.grains_in_window));
}
}  // namespace

ErosionRate fit_erosion_rate(const std::vector<ErosionSample>& history, double t_start, double porosity,
                             double area_m2, double mean_grain_volume_m3, double max_depth_m) {
  ErosionRate r;
  if (!(area_m2 > 0) || !(porosity < 1)) return r;
  const double bulk = (1 - porosity) * area_m2;  // m^3 of solid per m of eroded depth
  // the window ends at the first sample past the depth limit (inclusive)
  const std::size_t end = depth_limit_end(history, bulk, max_depth_m, r.receded);
  if (r.receded && history[end - 1].time_s <= t_start) {
    r.receded_in_startup = true;
    t_start = 0;
  }
  std::vector<const ErosionSample*> w;
  for (std::size_t i = 0; i < end; ++i)
    if (history[i].time_s >= t_start) w.push_back(&history[i]);
  if (w.size() < 2 || !count_window(r, *w.front(), *w.back(), bulk, mean_grain_volume_m3)) return r;
  // least-squares slope of z(t) = V(t) / bulk
  double st = 0, sz = 0;
  for (const auto* s : w) st += s->time_s, sz += s->eroded_volume_m3 / bulk;
  const double n = static_cast<double>(w.size()), tm = st / n, zm = sz / n;
  double num = 0, den = 0;
  for (const auto* s : w) {
    const double dt = s->time_s - tm;
    num += dt * (s->eroded_volume_m3 / bulk - zm);
    den += dt * dt;
  }
  set_rate(r, den > 0 ? std::max(0.0, num / den) * to_mm_per_hr : 0.0);
  return r;
}

ErosionRate mean_erosion_rate(const std::vector<ErosionSample>& history, double porosity, double area_m2,
                              double mean_grain_volume_m3, double max_depth_m) {
  ErosionRate r;
  if (history.size() < 2 || !(area_m2 > 0) || !(porosity < 1)) return r;
  const double bulk = (1 - porosity) * area_m2;
  const std::size_t end = depth_limit_end(history, bulk, max_depth_m, r.receded);
  const auto& a = history.front();
  const auto& b = history[r.receded ? end - 1 : history.size() - 1];
  if (!count_window(r, a, b, bulk, mean_grain_volume_m3)) return r;
  set_rate(r, (b.eroded_volume_m3 - a.eroded_volume_m3) / bulk / r.window_s * to_mm_per_hr);
  return r;
}

DepartureTracker::DepartureTracker(std::vector<std::int64_t> ids, std::size_t max_tracks,
                                   double departure_speed, int before, int after)
    : ids_(std::move(ids)),
      before_(std::max(1, before)),
      after_(after),
      max_tracks_(max_tracks),
      speed_(departure_speed) {
  std::int64_t max_id = -1;
  for (auto id : ids_) max_id = std::max(max_id, id);
  slot_.assign(static_cast<std::size_t>(max_id + 1), -1);
  for (std::size_t k = 0; k < ids_.size(); ++k)
    slot_[static_cast<std::size_t>(ids_[k])] = static_cast<std::int64_t>(k);
  const std::size_t n = ids_.size() * static_cast<std::size_t>(before_);
  ring_t_.assign(n, 0.0), ring_x_.assign(n, 0.0), ring_z_.assign(n, 0.0);
  fill_.assign(ids_.size(), 0);
  remaining_.assign(ids_.size(), -1);
  track_of_.assign(ids_.size(), 0);
}

void DepartureTracker::step(double t, const dem::Particles& p, const std::vector<dem::Vec3>& drag,
                            const std::vector<dem::Vec3>& force) {
  const auto b = static_cast<std::size_t>(before_);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto id = p.id[i];
    if (id < 0 || static_cast<std::size_t>(id) >= slot_.size() || slot_[static_cast<std::size_t>(id)] < 0)
      continue;
    const auto k = static_cast<std::size_t>(slot_[static_cast<std::size_t>(id)]);
    if (remaining_[k] > 0) {  // departed: its track goes on
      auto& tr = tracks_[track_of_[k]];
      tr.t.push_back(t), tr.x.push_back(p.x[i].x), tr.z.push_back(p.x[i].z);
      --remaining_[k];
      continue;
    }
    if (remaining_[k] == 0) continue;  // track complete
    const std::size_t at = k * b + static_cast<std::size_t>(head_);
    ring_t_[at] = t, ring_x_[at] = p.x[i].x, ring_z_[at] = p.x[i].z;
    fill_[k] = std::min(fill_[k] + 1, before_);
    if (p.v[i].x <= speed_ || tracks_.size() >= max_tracks_) continue;
    // departs now: the ring (oldest first) is the track's start
    Track tr;
    tr.id = id;
    tr.departure_time = t;
    tr.drag_at_departure = drag[i];
    tr.force_at_departure = force[i];
    tr.diameter = 2 * p.radius[i];
    for (int j = fill_[k] - 1; j >= 0; --j) {
      const std::size_t q = k * b + static_cast<std::size_t>((head_ - j + before_) % before_);
      tr.t.push_back(ring_t_[q]), tr.x.push_back(ring_x_[q]), tr.z.push_back(ring_z_[q]);
    }
    track_of_[k] = tracks_.size();
    tracks_.push_back(std::move(tr));
    remaining_[k] = after_;
  }
  head_ = (head_ + 1) % before_;
}

double box_porosity(const dem::Particles& p, const dem::Vec3& lo, const dem::Vec3& hi) {
  const double box = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
  if (!(box > 0)) return 1.0;
  double solid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& x = p.x[i];
    if (x.x < lo.x || x.x > hi.x || x.y < lo.y || x.y > hi.y) continue;
    solid += sphere_slab_volume(p.radius[i], x.z, lo.z, hi.z);
  }
  return 1.0 - solid / box;
}

}  // namespace erosim::cfddem
