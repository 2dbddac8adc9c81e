#include "erosim/scour/scour_loop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include "erosim/core/error.hpp"
#include "erosim/core/log.hpp"
#include "erosim/mesh/quality.hpp"
#include "erosim/scour/regenerate.hpp"

namespace erosim::scour {

namespace {

constexpr char checkpoint_magic[] = "ESCOUR03";
constexpr char checkpoint_magic_v2[] = "ESCOUR02";  // without the counters of the flow solves
constexpr char checkpoint_magic_v1[] = "ESCOUR01";  // before regeneration (no motion reference)

/// Unit direction normal to the section plane at x (wedge: the hoop direction; planar: the empty
/// direction); zero for 3D meshes.
Vec3 out_of_plane(const mesh::Mesh& m, const Vec3& x, int empty_dir) {
  if (m.axisymmetric()) {
    const double r = std::hypot(x.y, x.z);
    return r > 0 ? Vec3{0, -x.z / r, x.y / r} : Vec3{0, 0, 1};
  }
  if (empty_dir >= 0) {
    Vec3 d;
    d[empty_dir] = 1;
    return d;
  }
  return {};
}

double radius_of(const Vec3& x) {
  return std::hypot(x.y, x.z);
}

int empty_direction(const mesh::Mesh& m) {
  if (m.axisymmetric()) return -1;
  const auto& dirs = m.solution_directions();
  for (int k = 0; k < 3; ++k)
    if (!dirs[k]) return k;
  return -1;
}

/// Shortest edge of face f within the section plane (every edge for 3D meshes).
double in_plane_size(const mesh::Mesh& m, label f, int empty_dir) {
  const auto pts = m.face(f);
  double h = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 a = m.points()[pts[i]], b = m.points()[pts[(i + 1) % pts.size()]];
    const Vec3 e = b - a;
    const double l = norm(e);
    if (!(l > 0)) continue;
    const Vec3 d = out_of_plane(m, 0.5 * (a + b), empty_dir);
    if (std::abs(dot(e, d)) > 0.5 * l) continue;  // an edge across the wedge / slab
    h = std::min(h, l);
  }
  return std::isfinite(h) ? h : std::sqrt(m.face_mag_areas()[f]);
}

void append(std::string& s, const double* v, std::size_t n) {
  s.append(reinterpret_cast<const char*>(v), n * sizeof(double));
}
void append(std::string& s, double v) {
  append(s, &v, 1);
}

class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}
  double next() {
    if (pos_ + sizeof(double) > s_.size()) throw std::invalid_argument("checkpoint truncated");
    double v;
    std::memcpy(&v, s_.data() + pos_, sizeof(double));
    pos_ += sizeof(double);
    return v;
  }
  std::size_t count() {
    const double v = next();
    if (!(v >= 0) || v > 1e10) throw std::invalid_argument("checkpoint corrupt (bad length)");
    return static_cast<std::size_t>(v);
  }
  std::vector<double> vector() {
    std::vector<double> v(count());
    for (double& x : v) x = next();
    return v;
  }
  bool done() const { return pos_ == s_.size(); }
  void skip(std::size_t n) { pos_ += n; }

 private:
  const std::string& s_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string check_erosion_function(const geotech::ErosionFunction& f) {
  // The loop needs zdot(|tau|) >= 0 and non-decreasing (a stronger flow never erodes less).
  const int n = 801;
  // A table is checked over its points only: beyond them it extrapolates and warns once, and that
  // warning belongs to the run (when the stress really leaves the table), not to this check.
  double top_tau = 1e5;
  if (const auto* t = dynamic_cast<const geotech::TableErosionFunction*>(&f); t && !t->x().empty())
    top_tau = t->x().back();
  const double lo = std::log(1e-3), hi = std::log(top_tau);
  double prev = 0, prev_tau = 0, top = 0;
  for (int i = 0; i < n; ++i) {
    const double tau = std::min(std::exp(lo + (hi - lo) * i / (n - 1)), top_tau);
    const double r = f.rate_m_per_s(tau);
    if (!std::isfinite(r)) return fmt::format("a non-finite rate at tau = {:.4g} Pa", tau);
    if (r < 0)
      return fmt::format("a negative rate {:.4g} mm/hr at tau = {:.4g} Pa", geotech::m_per_s_to_mm_per_hr(r),
                         tau);
    top = std::max(top, r);
    if (i > 0 && r < prev - 1e-9 * top)
      return fmt::format("a rate that decreases from {:.4g} mm/hr at {:.4g} Pa to {:.4g} mm/hr at {:.4g} Pa",
                         geotech::m_per_s_to_mm_per_hr(prev), prev_tau, geotech::m_per_s_to_mm_per_hr(r),
                         tau);
    prev = r;
    prev_tau = tau;
  }
  return {};
}

ScourLoop::ScourLoop(ShearSource& source, const geotech::ErosionFunction& erosion, ScourSettings settings)
    : source_(&source),
      erosion_(&erosion),
      settings_(std::move(settings)),
      reference_(source.mesh()),
      motion_ref_(source.mesh()) {
  if (!first_missing_patch(reference_, source.patches()).empty())
    throw std::logic_error("ScourLoop: erodible patch not in the mesh (check first_missing_patch first)");
  settings_.motion.moving_patches = source.patches();
  motion_ = mesh::mesh_motion_solvers().create(settings_.motion_model, motion_ref_, settings_.motion);
  build_topology();
}

void ScourLoop::reset_motion_reference(const mesh::Mesh& m) {
  motion_ref_ = m;
  motion_ = mesh::mesh_motion_solvers().create(settings_.motion_model, motion_ref_, settings_.motion);
}

std::vector<Vec3> ScourLoop::regenerate(const mesh::Mesh& moved, long step, double t, std::string& why) {
  // The current boundary in the section, in chain order.
  const bool axi = moved.axisymmetric();
  const int empty_dir = empty_direction(moved);
  SectionBoundary b;
  b.reserve(chain_.size());
  for (std::size_t i : chain_) {
    const Vec3 x = moved.points()[points_[i]];
    if (axi)
      b.push_back({x.x, std::hypot(x.y, x.z)});
    else
      b.push_back({x[empty_dir == 0 ? 1 : 0], x[empty_dir == 2 ? 1 : 2]});
  }
  // Volume correction: V(s) - V0 is linear in the profile scale s for the JET (the points move
  // along x in proportion to the depth) and nearly so for the HET (R^2); secant iterations from
  // (0, V0) and (1, V(1)) to the moved mesh's volume.
  const double target = moved.total_volume();
  mesh::Mesh trial = moved;
  std::vector<Vec3> pts;
  double s0 = 0, v0 = volume0_, s1 = 1, v1 = 0, v_first = 0;
  try {
    for (int it = 0; it < 8; ++it) {
      pts = settings_.regenerate(b, s1);
      trial.move_points(pts);
      v1 = trial.total_volume();
      if (it == 0) v_first = v1;
      if (std::abs(v1 - target) <= 1e-12 * target || !(std::abs(v1 - v0) > 0)) break;
      const double s2 = s1 + (target - v1) * (s1 - s0) / (v1 - v0);
      s0 = s1, v0 = v1, s1 = s2;
    }
  } catch (const std::invalid_argument& e) {
    why = e.what();
    return {};
  }
  const mesh::MeshQuality q = mesh::check_mesh(trial);
  if (!q.ok()) {
    const auto& c = q.bad_cells.front();
    throw core::NumericalError(fmt::format(
        "scour step {} at t = {:.6g} s: the regenerated block mesh is not valid: cell {} at ({:.4g}, {:.4g}, "
        "{:.4g}) mm: {} (volume {:.3g} m^3). Lower [scour] max_move_fraction or refine the [mesh]",
        step, t, c.cell, c.centre.x * 1e3, c.centre.y * 1e3, c.centre.z * 1e3, c.reason, c.volume));
  }
  regen_non_orth_ = q.max_non_orthogonality_deg;
  regen_volume_change_ += std::abs(v_first - target) * volume_factor_;
  volume_offset_ += (target - v1) * volume_factor_;
  core::log_info(
      "scour step {} at t = {:.6g} s: block mesh regenerated (profile scale {:.6f}: volume {:+.3g} mm^3 "
      "before the correction, {:+.2g} mm^3 after)",
      step, t, s1, (v_first - target) * volume_factor_ * 1e9, (v1 - target) * volume_factor_ * 1e9);
  return pts;
}

ScourLoop::~ScourLoop() = default;

void ScourLoop::build_topology() {
  const mesh::Mesh& m = reference_;
  const auto& faces = source_->faces();
  local_.assign(m.n_points(), -1);
  for (label f : faces)
    for (label p : m.face(f)) local_[p] = 0;
  points_.clear();
  for (label p = 0; p < m.n_points(); ++p)
    if (local_[p] == 0) {
      local_[p] = static_cast<int>(points_.size());
      points_.push_back(p);
    }
  point_faces_.assign(points_.size(), {});
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (label p : m.face(faces[i])) point_faces_[local_[p]].push_back(i);

  // Fixed patches through erodible points: the normal of each (area-weighted over its faces at the
  // point, in the point's section plane), removed from the point's displacement.
  const int empty_dir = empty_direction(m);
  std::vector<std::map<int, Vec3>> acc(points_.size());
  for (int pi = 0; pi < static_cast<int>(m.patches().size()); ++pi) {
    const auto& P = m.patches()[pi];
    if (P.type == mesh::PatchType::wedge || P.type == mesh::PatchType::empty) continue;
    if (std::find(source_->patches().begin(), source_->patches().end(), P.name) != source_->patches().end())
      continue;
    for (label f = P.start; f < P.end(); ++f)
      for (label p : m.face(f))
        if (local_[p] >= 0) acc[local_[p]][pi] += m.face_areas()[f];
  }
  constraints_.assign(points_.size(), {});
  for (std::size_t k = 0; k < points_.size(); ++k)
    for (auto& [pi, s] : acc[k]) {
      const Vec3 d = out_of_plane(m, m.points()[points_[k]], empty_dir);
      Vec3 n = s - dot(s, d) * d;
      if (norm(n) > 0) constraints_[k].push_back(normalized(n));
    }

  n0_ = mesh::boundary_point_normals(m, source_->patches(), points_);
  total_.assign(points_.size(), Vec3{});
  volume0_ = m.total_volume();

  if (m.axisymmetric()) {
    const double theta = m.wedge_angle();
    volume_factor_ = 2 * std::numbers::pi / std::sin(theta);
    area_factor_ = std::numbers::pi / std::sin(0.5 * theta);
  } else if (empty_dir >= 0) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& x : m.points()) lo = std::min(lo, x[empty_dir]), hi = std::max(hi, x[empty_dir]);
    const double depth = settings_.planar_depth > 0 ? settings_.planar_depth : hi - lo;
    volume_factor_ = area_factor_ = depth / (hi - lo);
  }

  // The boundary curve in the section plane, ordered (profiles and redistribution).
  chain_.clear();
  chain_s0_.clear();
  if (m.dimensions() == 2) {
    double extent = 0;
    for (const auto& x : m.points()) extent = std::max({extent, std::abs(x.x), std::abs(x.y), std::abs(x.z)});
    const double tol = 1e-9 * extent;
    double plane = std::numeric_limits<double>::infinity();
    if (empty_dir >= 0)
      for (label p : points_) plane = std::min(plane, m.points()[p][empty_dir]);
    std::vector<char> in(points_.size(), 0);
    for (std::size_t k = 0; k < points_.size(); ++k) {
      const Vec3 x = m.points()[points_[k]];
      in[k] = m.axisymmetric() ? x.z >= -tol : x[empty_dir] <= plane + tol;
    }
    std::vector<std::vector<std::size_t>> adj(points_.size());
    for (label f : faces) {
      std::vector<std::size_t> s;
      for (label p : m.face(f))
        if (in[local_[p]]) s.push_back(static_cast<std::size_t>(local_[p]));
      if (s.size() != 2) continue;
      adj[s[0]].push_back(s[1]);
      adj[s[1]].push_back(s[0]);
    }
    std::size_t start = points_.size(), n_in = 0;
    bool branched = false;
    for (std::size_t k = 0; k < points_.size(); ++k) {
      if (!in[k]) continue;
      ++n_in;
      if (adj[k].size() > 2) branched = true;
      if (adj[k].size() == 1 && start == points_.size()) start = k;
    }
    if (!branched && start < points_.size()) {
      std::size_t prev = points_.size(), cur = start;
      while (true) {
        chain_.push_back(cur);
        std::size_t next = points_.size();
        for (std::size_t q : adj[cur])
          if (q != prev) next = q;
        if (next == points_.size()) break;
        prev = cur;
        cur = next;
      }
      if (chain_.size() != n_in) chain_.clear();  // several pieces: no single curve
    }
    double s = 0;
    for (std::size_t i = 0; i < chain_.size(); ++i) {
      if (i) s += norm(m.points()[points_[chain_[i]]] - m.points()[points_[chain_[i - 1]]]);
      chain_s0_.push_back(s);
    }
  }
}

void ScourLoop::start() {
  core::Stopwatch clock;
  shear_ = source_->compute();
  ++flow_solves_;
  flow_time_ += clock.seconds();
  if (shear_.shear_stress.size() != source_->faces().size())
    throw std::logic_error("ShearSource::compute: one value per erodible face expected");
}

std::vector<double> ScourLoop::face_rates() const {
  std::vector<double> z(shear_.shear_stress.size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = erosion_->rate_m_per_s(std::abs(shear_.shear_stress[i]));
  return z;
}

std::vector<Vec3> ScourLoop::solve_motion(const std::vector<Vec3>& total) {
  mesh::BoundaryDisplacement b;
  b.points = points_;
  b.displacement = total;
  return motion_->solve(b);
}

bool ScourLoop::needs_remesh(const mesh::Mesh& m, std::string& why) const {
  const mesh::MeshQuality q = mesh::check_mesh(m);
  if (!q.ok()) {
    const auto& c = q.bad_cells.front();
    why = fmt::format("cell {} at ({:.4g}, {:.4g}, {:.4g}) mm: {}", c.cell, c.centre.x * 1e3,
                      c.centre.y * 1e3, c.centre.z * 1e3, c.reason);
    return true;
  }
  // A regenerated mesh may itself pass the limit (the wall layer follows a steep crater wall or a
  // pillar of uneroded soil at the stagnation point): then only a further degradation of 5 degrees
  // calls for the next one (another regeneration of the same boundary would not do better).
  const double limit = std::max(settings_.remesh_non_orthogonality_deg, regen_non_orth_ + 5);
  if (q.max_non_orthogonality_deg > limit) {
    why = fmt::format("non-orthogonality {:.1f} deg at face {} (limit {:.0f})", q.max_non_orthogonality_deg,
                      q.max_non_orthogonality_face, limit);
    return true;
  }
  return false;
}

std::string ScourLoop::pillar_note() const {
  const mesh::Mesh& m = source_->mesh();
  if (!m.axisymmetric() || chain_.size() < 3) return {};
  const std::vector<double> s = point_scour();
  // (radius, scour) along the chain, from the axis outwards
  std::vector<std::pair<double, double>> rd;
  for (std::size_t i : chain_) rd.push_back({radius_of(m.points()[points_[i]]), s[i]});
  if (rd.back().first < rd.front().first) std::reverse(rd.begin(), rd.end());
  if (rd.front().first > 1e-9) return {};
  // The flank: outwards while the profile falls steeper than 45 degrees.
  std::size_t j = 0;
  while (j + 1 < rd.size() && rd[j + 1].second - rd[j].second > rd[j + 1].first - rd[j].first) ++j;
  const double h = rd[j].second - rd.front().second, w = 2 * rd[j].first;
  if (j == 0 || !(h > w)) return {};
  const double slope =
      std::atan2(rd[1].second - rd[0].second, rd[1].first - rd[0].first) * 180 / std::numbers::pi;
  return fmt::format(
      "a pillar of uneroded soil stands on the axis, {:.3g} mm high and {:.3g} mm wide at its foot (scour "
      "{:.3g} mm on the axis, {:.3g} mm at r = {:.3g} mm; its first face {:.1f} deg from horizontal); the "
      "cells along it reach {:.1f} deg non-orthogonality",
      h * 1e3, w * 1e3, rd.front().second * 1e3, rd[j].second * 1e3, rd[j].first * 1e3, slope,
      mesh::check_mesh(m).max_non_orthogonality_deg);
}

std::vector<Vec3> ScourLoop::redistribute(const std::vector<Vec3>& pts) const {
  // The boundary keeps its shape (the current polyline in the section) and gets back the
  // reference's spacing: every chain point is placed at its reference arc-length fraction.
  std::vector<Vec3> out = pts;
  if (chain_.size() < 3) return out;
  const mesh::Mesh& m = reference_;
  const bool axi = m.axisymmetric();
  const int empty_dir = empty_direction(m);
  auto section = [&](const Vec3& x) {  // (axial, radial) or the in-plane coordinates
    if (axi) return std::pair<double, double>{x.x, std::hypot(x.y, x.z)};
    const int a = empty_dir == 0 ? 1 : 0, b = empty_dir == 2 ? 1 : 2;
    return std::pair<double, double>{x[a], x[b]};
  };
  std::vector<std::pair<double, double>> cur;
  std::vector<double> s{0};
  for (std::size_t i = 0; i < chain_.size(); ++i) {
    cur.push_back(section(pts[points_[chain_[i]]]));
    if (i)
      s.push_back(s.back() + std::hypot(cur[i].first - cur[i - 1].first, cur[i].second - cur[i - 1].second));
  }
  const double L = s.back(), L0 = chain_s0_.back();
  if (!(L > 0) || !(L0 > 0)) return out;
  // New section coordinates per chain index (the ends stay).
  std::vector<std::pair<double, double>> target(chain_.size());
  std::size_t j = 0;
  for (std::size_t i = 0; i < chain_.size(); ++i) {
    const double si = chain_s0_[i] / L0 * L;
    while (j + 1 < s.size() - 1 && s[j + 1] < si) ++j;
    const double w = s[j + 1] > s[j] ? std::clamp((si - s[j]) / (s[j + 1] - s[j]), 0.0, 1.0) : 0.0;
    target[i] = {cur[j].first + w * (cur[j + 1].first - cur[j].first),
                 cur[j].second + w * (cur[j + 1].second - cur[j].second)};
  }
  target.front() = cur.front();
  target.back() = cur.back();
  // Every erodible point takes the target of the chain point with its reference section position.
  std::map<std::pair<long long, long long>, std::size_t> by_pos;
  double extent = 0;
  for (const auto& x : m.points()) extent = std::max({extent, std::abs(x.x), std::abs(x.y), std::abs(x.z)});
  const double q = 1e-7 * extent;
  auto key = [&](const std::pair<double, double>& a) {
    return std::pair<long long, long long>{std::llround(a.first / q), std::llround(a.second / q)};
  };
  for (std::size_t i = 0; i < chain_.size(); ++i) by_pos[key(section(m.points()[points_[chain_[i]]]))] = i;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const Vec3 x0 = m.points()[points_[k]];
    auto it = by_pos.find(key(section(x0)));
    if (it == by_pos.end()) continue;
    const auto [a, r] = target[it->second];
    Vec3& x = out[points_[k]];
    if (axi) {
      const double r0 = std::hypot(x0.y, x0.z);
      const double c = r0 > 0 ? x0.y / r0 : 1, sn = r0 > 0 ? x0.z / r0 : 0;
      x = {a, r * c, r * sn};
    } else {
      const int ia = empty_dir == 0 ? 1 : 0, ib = empty_dir == 2 ? 1 : 2;
      x[ia] = a;
      x[ib] = r;
    }
  }
  return out;
}

StepReport ScourLoop::step(double t_limit) {
  const mesh::Mesh& m = source_->mesh();
  const auto& faces = source_->faces();
  const auto& A = m.face_mag_areas();
  StepReport rep;

  // 1. erosion rate per face from |tau|, per vertex the area-weighted mean of its faces
  const std::vector<double> zf = face_rates();
  std::vector<double> zv(points_.size(), 0.0);
  for (std::size_t k = 0; k < points_.size(); ++k) {
    double s = 0, a = 0;
    for (std::size_t i : point_faces_[k]) s += A[faces[i]] * zf[i], a += A[faces[i]];
    zv[k] = a > 0 ? s / a : 0.0;
  }
  // 2. direction: the vertex normal into the soil, less its components along fixed patches.
  // A corner point (an erodible face meeting a fixed patch) may only slide in the fixed plane: with
  // P the projection onto that plane and n the vertex normal, the slide P n |P n|^-2 is the shortest
  // in-plane move whose component along n is 1, so the adjacent eroding face recedes by its
  // prescribed normal distance zdot dt and the boundary sweeps the volume counted in rate x area.
  // For one fixed plane |P n| = sin(theta), theta the angle between the face and the plane: the slide
  // is d / sin(theta) (the receded face line cut with the fixed plane) where the bare projection gave
  // d sin(theta), which lost 1 - sin^2(theta) of the face's erosion (issue 4: -3 % mass balance in the
  // HET, whose entry funnel meets the specimen face at a shallow angle). The stretch 1 / sin(theta) is
  // capped at max_corner_stretch (theta below ~6 degrees: a face lying almost in the fixed wall, whose
  // erosion into that wall cannot be followed); the step control below sees the stretched move.
  constexpr double max_corner_stretch = 10;
  const std::vector<Vec3> normals = mesh::boundary_point_normals(m, source_->patches(), points_);
  std::vector<Vec3> dir(points_.size());
  for (std::size_t k = 0; k < points_.size(); ++k) {
    Vec3 d = normals[k];
    for (int pass = 0; pass < 2; ++pass)
      for (const Vec3& c : constraints_[k]) d -= dot(d, c) * c;
    const double s = norm(d);  // sin(theta) for one fixed plane; 1 without constraints
    if (!constraints_[k].empty() && s > 0) d *= std::min(1 / (s * s), max_corner_stretch / s);
    dir[k] = d;
  }
  // 3. the morphological step: no vertex travels more than f h_v
  const int empty_dir = empty_direction(m);
  std::vector<double> h_face(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) h_face[i] = in_plane_size(m, faces[i], empty_dir);
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const double speed = zv[k] * norm(dir[k]);
    rep.max_rate = std::max(rep.max_rate, zv[k]);
    if (!(speed > 0)) continue;
    double h = std::numeric_limits<double>::infinity();
    for (std::size_t i : point_faces_[k]) h = std::min(h, h_face[i]);
    dt = std::min(dt, settings_.max_move_fraction * h / speed);
  }
  if (settings_.max_step_s > 0) dt = std::min(dt, settings_.max_step_s);
  const double remaining = t_limit - time_;
  if (!(remaining > 0)) throw std::logic_error("ScourLoop::step: t_limit not after the current time");
  if (dt >= remaining * (1 - 1e-12)) {
    dt = remaining;
  } else {
    // equal steps up to the output time, so it is hit exactly without a sliver step
    if (dt < settings_.min_step_s)
      throw StepControlError(
          "min_step_s",
          fmt::format(
              "scour step {} at t = {:.6g} s: the morphological step {:.4g} s that keeps every vertex within "
              "max_move_fraction = {:g} of its boundary cell is below [time] min_step_s = {:g} s",
              steps_ + 1, time_, dt, settings_.max_move_fraction, settings_.min_step_s));
    dt = remaining / std::ceil(remaining / dt);
  }
  if (steps_ + 1 > settings_.max_steps)
    throw StepControlError(
        "max_steps",
        fmt::format("scour: [time] max_steps = {} reached at t = {:.6g} s (step {:.4g} s); raise max_steps, "
                    "max_move_fraction or coarsen the boundary cells",
                    settings_.max_steps, time_, dt));

  // 4. normal displacement of the step, optionally smoothed (volume preserving), then moved
  std::vector<double> delta(points_.size());
  for (std::size_t k = 0; k < points_.size(); ++k) delta[k] = zv[k] * dt;
  if (settings_.smoothing_passes > 0)
    delta = mesh::smooth_boundary_displacement(m, source_->patches(), points_, delta,
                                               settings_.smoothing_passes, settings_.smoothing_strength);
  std::vector<Vec3> total = total_;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const Vec3 inc = delta[k] * dir[k];
    total[k] += inc;
    rep.max_move = std::max(rep.max_move, norm(inc));
  }

  // 5. interior points from the motion solver, quality check (remesh when needed)
  core::Stopwatch motion_clock;
  std::vector<Vec3> pts = solve_motion(total);
  mesh::Mesh trial = m;
  trial.move_points(pts);
  std::string why;
  bool bad = needs_remesh(trial, why);
  bool due = false;  // regeneration due by the displacement since the last one
  if (!bad && settings_.regenerate && settings_.regenerate_move > 0 && !chain_.empty())
    for (const Vec3& d : total)
      if (norm(d) > settings_.regenerate_move) {
        due = true;
        why = fmt::format("the boundary has moved {:.4g} mm since the last mesh", norm(d) * 1e3);
        break;
      }
  if ((bad || due) && settings_.remesh && settings_.regenerate && !chain_.empty()) {
    core::log_info("scour step {} at t = {:.6g} s: regenerating the block mesh ({})", steps_ + 1, time_ + dt,
                   why);
    std::string cannot;
    std::vector<Vec3> regen = regenerate(trial, steps_ + 1, time_ + dt, cannot);
    if (!regen.empty()) {
      pts = std::move(regen);
      trial.move_points(pts);
      reset_motion_reference(trial);
      std::fill(total.begin(), total.end(), Vec3{});
      ++regenerations_;
      rep.regenerated = true;
      bad = false;
    } else {
      core::log_info("scour step {}: no regeneration ({}); redistributing the boundary instead", steps_ + 1,
                     cannot);
    }
  }
  if (bad) {
    if (!settings_.remesh || chain_.empty())
      throw core::NumericalError(fmt::format(
          "scour step {} at t = {:.6g} s (dt {:.4g} s): the moved mesh is not valid: {}. Lower [scour] "
          "max_move_fraction, add [scour] smoothing_passes, or use [mesh_motion] model = "
          "\"inverse_distance\"",
          steps_ + 1, time_ + dt, dt, why));
    core::log_info("scour step {} at t = {:.6g} s: remeshing ({})", steps_ + 1, time_ + dt, why);
    const std::vector<Vec3> redistributed = redistribute(pts);
    for (std::size_t k = 0; k < points_.size(); ++k)
      total[k] = redistributed[points_[k]] - motion_ref_.points()[points_[k]];
    pts = solve_motion(total);
    trial.move_points(pts);
    const mesh::MeshQuality q = mesh::check_mesh(trial);
    if (!q.ok()) {
      const auto& c = q.bad_cells.front();
      throw core::NumericalError(fmt::format(
          "scour step {} at t = {:.6g} s: the mesh is not valid even after redistributing the boundary: cell "
          "{} at ({:.4g}, {:.4g}, {:.4g}) mm: {} (volume {:.3g} m^3). Lower [scour] max_move_fraction or "
          "refine the [mesh]",
          steps_ + 1, time_ + dt, c.cell, c.centre.x * 1e3, c.centre.y * 1e3, c.centre.z * 1e3, c.reason,
          c.volume));
    }
    ++remeshes_;
    rep.remeshed = true;
  }
  rep.motion_time_s = motion_clock.seconds();
  motion_time_ += rep.motion_time_s;

  // 6. mass balance: rate x area with the area at the middle of the step (trapezoid)
  double ra = 0;
  for (std::size_t i = 0; i < faces.size(); ++i)
    ra += zf[i] * 0.5 * (A[faces[i]] + trial.face_mag_areas()[faces[i]]);
  rate_area_ += dt * ra * area_factor_;

  total_ = std::move(total);
  if (rep.regenerated)
    source_->remap_points(std::move(pts));
  else
    source_->move_points(std::move(pts));
  time_ = dt == remaining ? t_limit : time_ + dt;
  ++steps_;

  // 7. the next shear, warm-started (or held until the boundary has moved flow_update_move)
  moved_since_flow_ += rep.max_move;
  rep.step = steps_;
  rep.time = time_;
  rep.dt = dt;
  // (a regenerated mesh always gets a fresh solve: its flow is a mapped one)
  if (time_ < t_limit && settings_.flow_update_move > 0 && moved_since_flow_ < settings_.flow_update_move &&
      !rep.regenerated)
    return rep;
  moved_since_flow_ = 0;
  core::Stopwatch flow_clock;
  try {
    shear_ = source_->compute();
  } catch (const core::NumericalError& e) {
    const std::string pillar = pillar_note();
    throw core::NumericalError(fmt::format(
        "scour step {} at t = {:.6g} s{}: the flow on the {} mesh failed: {}{}", steps_, time_,
        rep.regenerated ? " (just after a regeneration)" : "", rep.regenerated ? "regenerated" : "moved",
        e.what(), pillar.empty() ? "" : ". At this time " + pillar));
  }
  ++flow_solves_;
  rep.flow_solved = true;
  rep.flow_time_s = flow_clock.seconds();
  flow_time_ += rep.flow_time_s;
  if (!shear_.converged && !settings_.allow_unconverged)
    throw core::NumericalError(fmt::format(
        "scour step {} at t = {:.6g} s: the flow did not converge in {} iterations on the moved mesh; raise "
        "[solver] max_iterations, or set [solver] allow_unconverged = true to go on",
        steps_, time_, shear_.iterations));
  rep.flow_iterations = shear_.iterations;
  return rep;
}

std::vector<double> ScourLoop::point_scour() const {
  const auto& X = source_->mesh().points();
  const auto& X0 = reference_.points();
  std::vector<double> s(points_.size());
  for (std::size_t k = 0; k < points_.size(); ++k) s[k] = dot(X[points_[k]] - X0[points_[k]], n0_[k]);
  return s;
}

double ScourLoop::max_scour(const std::function<bool(std::size_t)>& use) const {
  const std::vector<double> s = point_scour();
  double best = 0;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (!use || use(k)) best = std::max(best, s[k]);
  return best;
}

double ScourLoop::eroded_volume() const {
  return (source_->mesh().total_volume() - volume0_) * volume_factor_ + volume_offset_;
}

double ScourLoop::erodible_area() const {
  double a = 0;
  for (label f : source_->faces()) a += source_->mesh().face_mag_areas()[f];
  return a * area_factor_;
}

std::string ScourLoop::checkpoint(const std::vector<double>& extra) const {
  std::string s(checkpoint_magic, 8);
  const mesh::Mesh& m = source_->mesh();
  append(s, static_cast<double>(m.n_points()));
  append(s, static_cast<double>(points_.size()));
  append(s, time_);
  append(s, static_cast<double>(steps_));
  append(s, static_cast<double>(remeshes_));
  append(s, rate_area_);
  append(s, static_cast<double>(regenerations_));
  append(s, volume_offset_);
  append(s, regen_volume_change_);
  // the run's counters, so that a resumed summary counts the whole run as `steps` does
  append(s, static_cast<double>(flow_solves_));
  append(s, flow_time_);
  append(s, motion_time_);
  for (const Vec3& x : m.points()) append(s, x.array().data(), 3);
  for (const Vec3& x : motion_ref_.points()) append(s, x.array().data(), 3);
  for (const Vec3& d : total_) append(s, d.array().data(), 3);
  append(s, static_cast<double>(shear_.shear_stress.size()));
  append(s, shear_.shear_stress.data(), shear_.shear_stress.size());
  // the profiles (for the case's outputs at this time)
  append(s, static_cast<double>(shear_.profiles.size()));
  for (const auto& p : shear_.profiles) {
    append(s, static_cast<double>(p.name.size()));
    for (char c : p.name) append(s, static_cast<double>(static_cast<unsigned char>(c)));
    append(s, static_cast<double>(p.faces.size()));
    for (std::size_t i = 0; i < p.faces.size(); ++i) {
      append(s, static_cast<double>(p.faces[i]));
      append(s, p.position[i]);
      append(s, p.shear_stress[i]);
    }
  }
  const std::vector<double> st = source_->state();
  append(s, static_cast<double>(st.size()));
  append(s, st.data(), st.size());
  append(s, static_cast<double>(extra.size()));
  append(s, extra.data(), extra.size());
  return s;
}

bool ScourLoop::is_checkpoint(std::string_view head) {
  // every version restore() reads
  return head.substr(0, 8) == std::string_view(checkpoint_magic, 8) ||
         head.substr(0, 8) == std::string_view(checkpoint_magic_v2, 8) ||
         head.substr(0, 8) == std::string_view(checkpoint_magic_v1, 8);
}

std::vector<double> ScourLoop::restore(const std::string& bytes) {
  const bool v1 = bytes.size() >= 8 && bytes.compare(0, 8, checkpoint_magic_v1) == 0;
  const bool v2 = bytes.size() >= 8 && bytes.compare(0, 8, checkpoint_magic_v2) == 0;
  if (!v1 && !v2 && (bytes.size() < 8 || bytes.compare(0, 8, checkpoint_magic) != 0))
    throw std::invalid_argument("not a scour checkpoint (no ESCOUR03 header)");
  const std::string body = bytes.substr(8);
  Reader r(body);
  const mesh::Mesh& m = source_->mesh();
  if (r.count() != static_cast<std::size_t>(m.n_points()) || r.count() != points_.size())
    throw std::invalid_argument("the checkpoint's mesh has another number of points than this case's");
  time_ = r.next();
  steps_ = static_cast<long>(r.next());
  remeshes_ = static_cast<int>(r.next());
  rate_area_ = r.next();
  if (!v1) {
    regenerations_ = static_cast<int>(r.next());
    volume_offset_ = r.next();
    regen_volume_change_ = r.next();
  }
  if (!v1 && !v2) {
    flow_solves_ = static_cast<long>(r.next());
    flow_time_ = r.next();
    motion_time_ = r.next();
  }
  std::vector<Vec3> pts(m.n_points());
  for (Vec3& x : pts) x = {r.next(), r.next(), r.next()};
  if (!v1) {
    std::vector<Vec3> ref(m.n_points());
    for (Vec3& x : ref) x = {r.next(), r.next(), r.next()};
    if (regenerations_ > 0) {
      mesh::Mesh mr = reference_;
      mr.move_points(std::move(ref));
      reset_motion_reference(mr);
      regen_non_orth_ = mesh::check_mesh(motion_ref_).max_non_orthogonality_deg;
    }
  }
  for (Vec3& d : total_) d = {r.next(), r.next(), r.next()};
  shear_ = ShearResult{};
  shear_.shear_stress = r.vector();
  if (shear_.shear_stress.size() != source_->faces().size())
    throw std::invalid_argument("the checkpoint has another number of erodible faces than this case's");
  const std::size_t np = r.count();
  for (std::size_t j = 0; j < np; ++j) {
    ShearProfile p;
    const std::size_t nn = r.count();
    for (std::size_t i = 0; i < nn; ++i) p.name.push_back(static_cast<char>(static_cast<int>(r.next())));
    const std::size_t nf = r.count();
    for (std::size_t i = 0; i < nf; ++i) {
      p.faces.push_back(static_cast<label>(r.next()));
      p.position.push_back(r.next());
      p.shear_stress.push_back(r.next());
    }
    shear_.profiles.push_back(std::move(p));
  }
  const std::vector<double> st = r.vector();
  std::vector<double> extra = r.vector();
  if (!r.done()) throw std::invalid_argument("checkpoint has trailing data");
  source_->move_points(std::move(pts));
  source_->restore(st);
  return extra;
}

}  // namespace erosim::scour
