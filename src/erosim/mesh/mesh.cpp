#include "erosim/mesh/mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace erosim::mesh {

std::string_view to_string(PatchType type) {
  switch (type) {
    case PatchType::wall:
      return "wall";
    case PatchType::patch:
      return "patch";
    case PatchType::symmetry:
      return "symmetry";
    case PatchType::wedge:
      return "wedge";
    case PatchType::empty:
      return "empty";
  }
  return "patch";
}

std::optional<PatchType> patch_type_from_string(std::string_view name) {
  if (name == "wall") return PatchType::wall;
  if (name == "patch") return PatchType::patch;
  if (name == "symmetry" || name == "symmetryPlane") return PatchType::symmetry;
  if (name == "wedge") return PatchType::wedge;
  if (name == "empty") return PatchType::empty;
  return std::nullopt;
}

Mesh::Mesh(std::vector<Vec3> points, const std::vector<std::vector<label>>& faces, std::vector<label> owner,
           std::vector<label> neighbour, std::vector<Patch> patches)
    : points_(std::move(points)),
      owner_(std::move(owner)),
      neighbour_(std::move(neighbour)),
      patches_(std::move(patches)) {
  const label nf = static_cast<label>(faces.size());
  if (static_cast<label>(owner_.size()) != nf)
    throw std::invalid_argument(fmt::format("Mesh: {} faces but {} owners", nf, owner_.size()));
  if (neighbour_.size() > owner_.size()) throw std::invalid_argument("Mesh: more neighbours than faces");
  face_offsets_.reserve(faces.size() + 1);
  for (label f = 0; f < nf; ++f) {
    if (faces[f].size() < 3)
      throw std::invalid_argument(fmt::format("Mesh: face {} has fewer than 3 points", f));
    for (label p : faces[f]) {
      if (p < 0 || p >= n_points())
        throw std::invalid_argument(fmt::format("Mesh: face {} point {} out of range", f, p));
      face_points_.push_back(p);
    }
    face_offsets_.push_back(static_cast<label>(face_points_.size()));
  }
  label max_cell = -1;
  for (label c : owner_) max_cell = std::max(max_cell, c);
  for (label c : neighbour_) max_cell = std::max(max_cell, c);
  n_cells_ = max_cell + 1;
  // Upper-triangular order of the internal faces.
  for (label f = 0; f < n_internal_faces(); ++f) {
    if (owner_[f] >= neighbour_[f])
      throw std::invalid_argument(
          fmt::format("Mesh: internal face {} has owner {} >= neighbour {}", f, owner_[f], neighbour_[f]));
    if (f > 0 &&
        (owner_[f] < owner_[f - 1] || (owner_[f] == owner_[f - 1] && neighbour_[f] <= neighbour_[f - 1])))
      throw std::invalid_argument(fmt::format("Mesh: internal face {} breaks the upper-triangular order", f));
  }
  label next = n_internal_faces();
  for (const Patch& p : patches_) {
    if (p.start != next)
      throw std::invalid_argument(
          fmt::format("Mesh: patch '{}' starts at face {}, expected {}", p.name, p.start, next));
    next += p.size;
  }
  if (next != nf)
    throw std::invalid_argument(fmt::format("Mesh: patches end at face {}, mesh has {}", next, nf));
  // Cell -> faces addressing.
  std::vector<label> count(n_cells_ + 1, 0);
  for (label f = 0; f < nf; ++f) {
    ++count[owner_[f] + 1];
    if (f < n_internal_faces()) ++count[neighbour_[f] + 1];
  }
  std::partial_sum(count.begin(), count.end(), count.begin());
  cell_face_offsets_ = count;
  cell_faces_.assign(count.back(), 0);
  std::vector<label> fill(count.begin(), count.end() - 1);
  for (label f = 0; f < nf; ++f) {
    cell_faces_[fill[owner_[f]]++] = f;
    if (f < n_internal_faces()) cell_faces_[fill[neighbour_[f]]++] = f;
  }
  for (label c = 0; c < n_cells_; ++c)
    if (cell_face_offsets_[c + 1] - cell_face_offsets_[c] < 4)
      throw std::invalid_argument(fmt::format("Mesh: cell {} has fewer than 4 faces", c));
  compute_geometry();
  detect_2d();
}

int Mesh::find_patch(std::string_view name) const {
  for (std::size_t i = 0; i < patches_.size(); ++i)
    if (patches_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Mesh::patch_of_face(label f) const {
  for (std::size_t i = 0; i < patches_.size(); ++i)
    if (f >= patches_[i].start && f < patches_[i].end()) return static_cast<int>(i);
  return -1;
}

int Mesh::dimensions() const {
  return static_cast<int>(std::count(solution_directions_.begin(), solution_directions_.end(), true));
}

double Mesh::total_volume() const {
  return std::accumulate(volumes_.begin(), volumes_.end(), 0.0);
}

void Mesh::move_points(std::vector<Vec3> points) {
  if (points.size() != points_.size()) throw std::invalid_argument("Mesh::move_points: point count changed");
  points_ = std::move(points);
  wall_distance_.clear();
  compute_geometry();
}

void Mesh::compute_geometry() {
  const label nf = n_faces();
  face_centres_.assign(nf, {});
  face_areas_.assign(nf, {});
  mag_areas_.assign(nf, 0.0);
#pragma omp parallel for schedule(static) if (nf > 4096)
  for (label f = 0; f < nf; ++f) {
    const auto fp = face(f);
    const std::size_t n = fp.size();
    if (n == 3) {
      const Vec3 &a = points_[fp[0]], &b = points_[fp[1]], &c = points_[fp[2]];
      face_centres_[f] = (a + b + c) / 3.0;
      face_areas_[f] = 0.5 * cross(b - a, c - a);
    } else {
      Vec3 est;
      for (label p : fp) est += points_[p];
      est /= static_cast<double>(n);
      Vec3 sum_n, sum_ac;
      double sum_a = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec3& p0 = points_[fp[i]];
        const Vec3& p1 = points_[fp[(i + 1) % n]];
        const Vec3 c = p0 + p1 + est;
        const Vec3 tn = cross(p1 - p0, est - p0);
        const double a = norm(tn);
        sum_n += tn;
        sum_a += a;
        sum_ac += a * c;
      }
      face_centres_[f] = sum_a > 0 ? sum_ac / (3.0 * sum_a) : est;
      face_areas_[f] = 0.5 * sum_n;
    }
    mag_areas_[f] = norm(face_areas_[f]);
  }
  const label nc = n_cells_;
  volumes_.assign(nc, 0.0);
  cell_centres_.assign(nc, {});
#pragma omp parallel for schedule(static) if (nc > 4096)
  for (label c = 0; c < nc; ++c) {
    const auto cf = cell_faces(c);
    Vec3 est;
    for (label f : cf) est += face_centres_[f];
    est /= static_cast<double>(cf.size());
    double v3 = 0;
    Vec3 vc;
    for (label f : cf) {
      const double sign = owner_[f] == c ? 1.0 : -1.0;
      // Volume of the pyramid on face f with apex est, times 3.
      const double pv = sign * dot(face_areas_[f], face_centres_[f] - est);
      v3 += pv;
      vc += pv * (0.75 * face_centres_[f] + 0.25 * est);
    }
    volumes_[c] = v3 / 3.0;
    cell_centres_[c] = std::abs(v3) > 1e-300 ? vc / v3 : est;
  }
  weights_.assign(nf, 1.0);
  deltas_.assign(nf, {});
  delta_coeffs_.assign(nf, 0.0);
#pragma omp parallel for schedule(static) if (nf > 4096)
  for (label f = 0; f < nf; ++f) {
    const Vec3& cp = cell_centres_[owner_[f]];
    const Vec3 nhat = mag_areas_[f] > 0 ? face_areas_[f] / mag_areas_[f] : Vec3{};
    Vec3 d;
    if (f < n_internal_faces()) {
      const Vec3& cn = cell_centres_[neighbour_[f]];
      const double sd_own = std::abs(dot(face_areas_[f], face_centres_[f] - cp));
      const double sd_nei = std::abs(dot(face_areas_[f], cn - face_centres_[f]));
      weights_[f] = sd_own + sd_nei > 0 ? sd_nei / (sd_own + sd_nei) : 0.5;
      d = cn - cp;
    } else {
      d = face_centres_[f] - cp;
    }
    deltas_[f] = d;
    delta_coeffs_[f] = 1.0 / std::max(dot(nhat, d), 0.05 * norm(d) + 1e-300);
  }
}

void Mesh::detect_2d() {
  solution_directions_ = {true, true, true};
  wedge_axis_.reset();
  wedge_angle_ = 0;
  for (const Patch& p : patches_) {
    if (p.size == 0 || (p.type != PatchType::empty && p.type != PatchType::wedge)) continue;
    Vec3 sum;
    for (label f = p.start; f < p.end(); ++f) {
      const Vec3& s = face_areas_[f];
      sum += Vec3{std::abs(s.x), std::abs(s.y), std::abs(s.z)};
    }
    int dir = 0;
    for (int i = 1; i < 3; ++i)
      if (sum[i] > sum[dir]) dir = i;
    solution_directions_[dir] = false;
  }
  // Wedge axis: perpendicular to the normals of the two wedge planes; angle from their normals
  // (front n = (0, -sin a/2, cos a/2), back n = (0, -sin a/2, -cos a/2): n1.n2 = -cos a).
  std::vector<Vec3> normals;
  for (const Patch& p : patches_)
    if (p.type == PatchType::wedge && p.size > 0) normals.push_back(normalized(face_areas_[p.start]));
  if (normals.size() >= 2) {
    const Vec3 a = cross(normals[0], normals[1]);
    if (norm(a) > 1e-12) {
      wedge_axis_ = normalized(a);
      wedge_angle_ = std::acos(std::clamp(-dot(normals[0], normals[1]), -1.0, 1.0));
    }
  }
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

const std::vector<double>& Mesh::wall_distance() const {
  if (!wall_distance_.empty() || n_cells_ == 0) return wall_distance_;
  std::vector<label> wall_faces;
  for (const Patch& p : patches_)
    if (p.type == PatchType::wall)
      for (label f = p.start; f < p.end(); ++f) wall_faces.push_back(f);
  std::vector<double> radius(wall_faces.size());
  for (std::size_t i = 0; i < wall_faces.size(); ++i) {
    double r = 0;
    for (label p : face(wall_faces[i])) r = std::max(r, norm(points_[p] - face_centres_[wall_faces[i]]));
    radius[i] = r;
  }
  std::vector<double> dist(n_cells_, std::numeric_limits<double>::infinity());
#pragma omp parallel for schedule(dynamic, 256) if (n_cells_ > 512)
  for (label c = 0; c < n_cells_; ++c) {
    const Vec3& x = cell_centres_[c];
    double best = std::numeric_limits<double>::infinity();
    // Cheap upper bound first (distance to the face centre), then exact distances where the
    // bounding sphere of the face can beat the best so far.
    for (std::size_t i = 0; i < wall_faces.size(); ++i)
      best = std::min(best, norm(x - face_centres_[wall_faces[i]]));
    for (std::size_t i = 0; i < wall_faces.size(); ++i) {
      const label f = wall_faces[i];
      const Vec3& cf = face_centres_[f];
      if (norm(x - cf) - radius[i] >= best) continue;
      const auto fp = face(f);
      for (std::size_t k = 0; k < fp.size(); ++k) {
        const Vec3 q = closest_on_triangle(x, points_[fp[k]], points_[fp[(k + 1) % fp.size()]], cf);
        best = std::min(best, norm(x - q));
      }
    }
    dist[c] = best;
  }
  wall_distance_ = std::move(dist);
  return wall_distance_;
}

CellShape hex_cell(const std::array<label, 8>& v) {
  // OpenFOAM hex model (cellModels): faces with outward normals.
  return {{v[0], v[4], v[7], v[3]}, {v[1], v[2], v[6], v[5]}, {v[0], v[1], v[5], v[4]},
          {v[3], v[7], v[6], v[2]}, {v[0], v[3], v[2], v[1]}, {v[4], v[5], v[6], v[7]}};
}

namespace detail {

namespace {
struct KeyHash {
  std::size_t operator()(const std::vector<label>& k) const noexcept {
    std::size_t h = k.size();
    for (label v : k) h ^= std::hash<label>{}(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    return h;
  }
};
}  // namespace

AssembledFaces match_faces(const std::vector<CellShape>& cells) {
  struct Seen {
    label cell;
    std::vector<label> pts;
    bool matched = false;
  };
  std::unordered_map<std::vector<label>, std::size_t, KeyHash> index;
  std::vector<Seen> seen;
  AssembledFaces out;
  for (label c = 0; c < static_cast<label>(cells.size()); ++c) {
    for (const auto& raw : cells[c]) {
      std::vector<label> pts;
      for (label p : raw)
        if (pts.empty() || pts.back() != p) pts.push_back(p);
      while (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
      if (pts.size() < 3) continue;  // collapsed face (wedge axis)
      std::vector<label> key = pts;
      std::sort(key.begin(), key.end());
      auto [it, inserted] = index.try_emplace(std::move(key), seen.size());
      if (inserted) {
        seen.push_back({c, std::move(pts)});
      } else {
        Seen& s = seen[it->second];
        if (s.matched || s.cell == c)
          throw std::logic_error(
              fmt::format("assemble_mesh: face shared by more than two cells (cell {})", c));
        s.matched = true;
        // Owner is the lower cell id; its (outward) orientation points to the neighbour.
        out.faces.push_back(s.pts);
        out.owner.push_back(std::min(s.cell, c));
        out.neighbour.push_back(std::max(s.cell, c));
        if (c < s.cell) out.faces.back() = pts;
      }
    }
  }
  for (Seen& s : seen)
    if (!s.matched) {
      out.boundary.push_back(std::move(s.pts));
      out.boundary_owner.push_back(s.cell);
    }
  return out;
}

Mesh finish_assembly(std::vector<Vec3> points, AssembledFaces&& a, const std::vector<int>& boundary_patch,
                     std::vector<Patch> patches) {
  std::vector<std::size_t> order(a.owner.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return a.owner[i] != a.owner[j] ? a.owner[i] < a.owner[j] : a.neighbour[i] < a.neighbour[j];
  });
  std::vector<std::vector<label>> faces;
  std::vector<label> owner, neighbour;
  faces.reserve(a.owner.size() + a.boundary.size());
  for (std::size_t i : order) {
    faces.push_back(std::move(a.faces[i]));
    owner.push_back(a.owner[i]);
    neighbour.push_back(a.neighbour[i]);
  }
  for (std::size_t i = 0; i < a.boundary.size(); ++i)
    if (boundary_patch[i] < 0 || boundary_patch[i] >= static_cast<int>(patches.size())) {
      Vec3 c;
      for (label p : a.boundary[i]) c += points[p];
      c /= static_cast<double>(a.boundary[i].size());
      throw std::logic_error(
          fmt::format("assemble_mesh: boundary face at ({:.6g}, {:.6g}, {:.6g}) of cell {} has no patch", c.x,
                      c.y, c.z, a.boundary_owner[i]));
    }
  label start = static_cast<label>(owner.size());
  for (std::size_t p = 0; p < patches.size(); ++p) {
    patches[p].start = start;
    patches[p].size = 0;
    for (std::size_t i = 0; i < a.boundary.size(); ++i)
      if (boundary_patch[i] == static_cast<int>(p)) {
        faces.push_back(a.boundary[i]);
        owner.push_back(a.boundary_owner[i]);
        ++patches[p].size;
      }
    start += patches[p].size;
  }
  return Mesh(std::move(points), faces, std::move(owner), std::move(neighbour), std::move(patches));
}

}  // namespace detail
}  // namespace erosim::mesh
