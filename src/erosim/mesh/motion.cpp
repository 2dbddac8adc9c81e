// Mesh motion for the scour loop (motion.hpp): point normals, the constrained displacement solve,
// volume-preserving boundary smoothing and the represented / swept volumes.
#include "erosim/mesh/motion.hpp"

#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <queue>
#include <span>
#include <stdexcept>

#include "erosim/core/error.hpp"
#include "erosim/core/log.hpp"

namespace erosim::mesh {

namespace {

constexpr double pi = std::numbers::pi;

enum class Layout { planar, wedge, full };

bool is_front_back(PatchType t) {
  return t == PatchType::empty || t == PatchType::wedge;
}

// Union-find for grouping the front and back copies of a 2D section node.
struct DisjointSets {
  std::vector<label> parent;
  explicit DisjointSets(label n) : parent(static_cast<std::size_t>(n)) {
    std::iota(parent.begin(), parent.end(), label{0});
  }
  label find(label a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(label a, label b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// The space the motion is solved in. 3D meshes: the points themselves. Planar 2D and wedge meshes:
// the 2D section, (p[a], p[b], 0) for planar (a, b the in-plane axes) and (x, r, 0) for wedges
// (x the axis, r = sqrt(y^2 + z^2)); the front and back points with the same section position are
// one node. Section vectors carry 0 in their third component.
struct SectionMap {
  Layout layout = Layout::full;
  int a = 0, b = 1, c = 2;  // planar: in-plane axes a, b, empty axis c
  double extent = 0, tol = 0;
  label n_nodes = 0;
  std::vector<label> node_of_point;
  std::vector<label> points_per_node;
  std::vector<Vec3> node_pos;   // reference section positions
  std::vector<double> azimuth;  // wedge: per point, atan2(z, y)
  std::vector<char> on_axis;    // wedge: per node, r = 0

  explicit SectionMap(const Mesh& m) {
    const auto& pts = m.points();
    for (const Vec3& p : pts) extent = std::max({extent, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    tol = 1e-9 * std::max(extent, 1e-300);
    const label np = m.n_points();
    bool has_empty = false;
    for (const Patch& p : m.patches()) has_empty |= (p.type == PatchType::empty && p.size > 0);
    if (m.axisymmetric()) {
      const Vec3 ax = *m.wedge_axis();
      if (std::abs(ax.x) < 1 - 1e-9)
        throw std::invalid_argument("mesh motion: wedge meshes must have the x axis as their symmetry axis");
      layout = Layout::wedge;
    } else if (has_empty) {
      layout = Layout::planar;
      const auto& dirs = m.solution_directions();
      int k = 0;
      for (int i = 0; i < 3; ++i) (dirs[i] ? (k++ == 0 ? a : b) : c) = i;
      if (k != 2)
        throw std::invalid_argument("mesh motion: planar 2D mesh without exactly one empty direction");
    }
    std::vector<Vec3> sec(static_cast<std::size_t>(np));
    if (layout == Layout::wedge) azimuth.resize(static_cast<std::size_t>(np));
    for (label p = 0; p < np; ++p) {
      const Vec3& q = pts[p];
      if (layout == Layout::wedge) {
        sec[p] = {q.x, std::hypot(q.y, q.z), 0.0};
        azimuth[p] = std::atan2(q.z, q.y);
      } else if (layout == Layout::planar) {
        sec[p] = {q[a], q[b], 0.0};
      } else {
        sec[p] = q;
      }
    }
    node_of_point.resize(static_cast<std::size_t>(np));
    if (layout == Layout::full) {
      std::iota(node_of_point.begin(), node_of_point.end(), label{0});
      n_nodes = np;
      node_pos = sec;
    } else {
      // Front and back copies are joined by the mesh edges along the thickness: edges whose two
      // points share the section position.
      DisjointSets ds(np);
      for (label f = 0; f < m.n_faces(); ++f) {
        const auto fp = m.face(f);
        for (std::size_t k = 0; k < fp.size(); ++k) {
          const label p = fp[k], q = fp[(k + 1) % fp.size()];
          if (norm(sec[p] - sec[q]) <= tol) ds.unite(p, q);
        }
      }
      std::vector<label> id(static_cast<std::size_t>(np), -1);
      for (label p = 0; p < np; ++p) {
        const label r = ds.find(p);
        if (id[r] < 0) {
          id[r] = n_nodes++;
          node_pos.push_back(sec[r]);
        }
        node_of_point[p] = id[r];
      }
    }
    points_per_node.assign(static_cast<std::size_t>(n_nodes), 0);
    for (label p = 0; p < np; ++p) ++points_per_node[node_of_point[p]];
    if (layout == Layout::wedge) {
      on_axis.assign(static_cast<std::size_t>(n_nodes), 0);
      for (label n = 0; n < n_nodes; ++n) on_axis[n] = node_pos[n].y <= tol;
    }
  }

  int dim() const { return layout == Layout::full ? 3 : 2; }

  /// Boundary face that bounds the section (not a front/back face of a 2D mesh).
  bool section_boundary(const Mesh& m, int patch) const {
    return layout == Layout::full || !is_front_back(m.patches()[patch].type);
  }

  /// A 3D vector at point p in section components.
  Vec3 to_section(label p, const Vec3& v) const {
    switch (layout) {
      case Layout::wedge:
        if (on_axis[node_of_point[p]]) return {v.x, 0, 0};
        return {v.x, v.y * std::cos(azimuth[p]) + v.z * std::sin(azimuth[p]), 0};
      case Layout::planar:
        return {v[a], v[b], 0};
      case Layout::full:
        break;
    }
    return v;
  }
  /// A section vector as the 3D vector at point p (in p's own azimuthal plane for wedges).
  Vec3 from_section(label p, const Vec3& s) const {
    switch (layout) {
      case Layout::wedge:
        if (on_axis[node_of_point[p]]) return {s.x, 0, 0};
        return {s.x, s.y * std::cos(azimuth[p]), s.y * std::sin(azimuth[p])};
      case Layout::planar: {
        Vec3 v;
        v[a] = s.x;
        v[b] = s.y;
        return v;
      }
      case Layout::full:
        break;
    }
    return s;
  }
  /// Point p of the reference mesh (section position node_pos) moved by the section displacement d.
  Vec3 moved(label p, const Vec3& p0, const Vec3& d) const {
    switch (layout) {
      case Layout::wedge: {
        const label n = node_of_point[p];
        if (on_axis[n]) return {p0.x + d.x, p0.y, p0.z};
        // Scale (y, z) by r / r0: keeps the azimuth, and the point exactly where it was for d = 0.
        const double f = (node_pos[n].y + d.y) / node_pos[n].y;
        return {p0.x + d.x, p0.y * f, p0.z * f};
      }
      case Layout::planar: {
        Vec3 q = p0;
        q[a] += d.x;
        q[b] += d.y;
        return q;
      }
      case Layout::full:
        break;
    }
    return p0 + d;
  }
  /// Unit normal of face f in section components (wedge: in the face centre's azimuthal plane).
  Vec3 face_normal(const Mesh& m, label f) const {
    const Vec3 n = normalized(m.face_areas()[f]);
    if (layout == Layout::wedge) {
      const Vec3& cf = m.face_centres()[f];
      const double phi = std::atan2(cf.z, cf.y);
      return normalized(Vec3{n.x, n.y * std::cos(phi) + n.z * std::sin(phi), 0});
    }
    if (layout == Layout::planar) return normalized(Vec3{n[a], n[b], 0});
    return n;
  }
  /// Distinct nodes of face f, in face order.
  void face_nodes(const Mesh& m, label f, std::vector<label>& out) const {
    out.clear();
    for (label p : m.face(f)) {
      const label n = node_of_point[p];
      if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    }
  }
};

std::vector<int> patch_ids(const Mesh& m, const std::vector<std::string>& patches, const char* where) {
  std::vector<int> ids;
  for (const auto& name : patches) {
    const int id = m.find_patch(name);
    if (id < 0) {
      std::vector<std::string> names;
      for (const Patch& p : m.patches()) names.push_back(p.name);
      throw std::invalid_argument(
          fmt::format("{}: no patch '{}' in the mesh (patches: {})", where, name, core::join(names)));
    }
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  }
  return ids;
}

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = norm2(ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * ab));
}

// Distance from p to a boundary element of the section: a segment (2 nodes) or a polygon split
// into triangles about its point average.
double distance_to_element(const Vec3& p, const std::vector<Vec3>& nodes, std::span<const label> e) {
  if (e.size() == 1) return norm(p - nodes[e[0]]);
  if (e.size() == 2) return distance_to_segment(p, nodes[e[0]], nodes[e[1]]);
  Vec3 c;
  for (label n : e) c += nodes[n];
  c /= static_cast<double>(e.size());
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < e.size(); ++k)
    d = std::min(d, norm(p - closest_on_triangle(p, c, nodes[e[k]], nodes[e[(k + 1) % e.size()]])));
  return d;
}

Tensor projector(const std::vector<Vec3>& basis) {
  Tensor P = Tensor::identity();
  for (const Vec3& q : basis)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) P(i, j) -= q[i] * q[j];
  return P;
}

// ---------------------------------------------------------------------------------------------
// The displacement solve. Unknown: the section displacement u_i of every free node, constrained to
// the range of its projector P_i (all directions for interior nodes, the patch plane for sliding
// nodes). u minimises E = 1/2 sum_edges w_ij |u_i - u_j|^2 with the moving and fixed nodes held,
// i.e. P_i sum_j w_ij (u_j - u_i) = 0: symmetric positive definite on the constrained space
// (projected CG; the Jacobi preconditioner 1 / sum_j w_ij commutes with P_i, so the preconditioned
// operator stays symmetric on that space).
class DisplacementSolver final : public MeshMotionSolver {
 public:
  DisplacementSolver(const Mesh& m, const MeshMotionOptions& o, bool inverse_distance)
      : map_(m), opt_(o), inverse_distance_(inverse_distance), reference_(m.points()) {
    if (!(o.tolerance > 0)) throw std::invalid_argument("mesh motion: tolerance must be > 0");
    if (o.max_iterations < 1) throw std::invalid_argument("mesh motion: max_iterations must be >= 1");
    if (inverse_distance && !(o.distance_exponent > 0))
      throw std::invalid_argument("mesh motion: distance_exponent must be > 0");
    if (o.moving_patches.empty()) throw std::invalid_argument("mesh motion: no moving patches given");
    const std::vector<int> moving = patch_ids(m, o.moving_patches, "mesh motion");
    const label nn = map_.n_nodes;
    const auto nsz = static_cast<std::size_t>(nn);

    // Moving points and nodes.
    moving_point_.assign(static_cast<std::size_t>(m.n_points()), 0);
    moving_node_.assign(nsz, 0);
    std::vector<label> elem_offsets{0}, elem_nodes, tmp;
    for (int id : moving) {
      const Patch& p = m.patches()[id];
      for (label f = p.start; f < p.end(); ++f)
        for (label q : m.face(f)) moving_point_[q] = 1, moving_node_[map_.node_of_point[q]] = 1;
    }
    // Sliding patches: given, or those sharing a point with a moving patch; the others are held.
    const int n_patches = static_cast<int>(m.patches().size());
    std::vector<char> sliding(static_cast<std::size_t>(n_patches), 0);
    if (o.sliding_patches) {
      for (int id : patch_ids(m, *o.sliding_patches, "mesh motion (sliding patches)")) sliding[id] = 1;
    } else {
      for (int pid = 0; pid < n_patches; ++pid) {
        const Patch& p = m.patches()[pid];
        for (label f = p.start; f < p.end() && !sliding[pid]; ++f)
          for (label q : m.face(f)) sliding[pid] |= moving_point_[q];
      }
    }
    // Distance patches (inverse_distance): given, or the moving patches and the held walls. The
    // held walls matter at their convex corners in the fluid (the JET nozzle tip, the BET rod
    // tip): far from the soil, plain inverse-distance puts the stretching there (docs/validation.md).
    std::vector<int> distance_ids;
    if (o.distance_patches) {
      distance_ids = patch_ids(m, *o.distance_patches, "mesh motion (distance patches)");
    } else {
      distance_ids = moving;
      for (int pid = 0; pid < n_patches; ++pid)
        if (!sliding[pid] && m.patches()[pid].type == PatchType::wall &&
            std::find(moving.begin(), moving.end(), pid) == moving.end())
          distance_ids.push_back(pid);
    }
    for (int id : distance_ids) {
      const Patch& p = m.patches()[id];
      if (!map_.section_boundary(m, id)) continue;
      for (label f = p.start; f < p.end(); ++f) {
        map_.face_nodes(m, f, tmp);
        elem_nodes.insert(elem_nodes.end(), tmp.begin(), tmp.end());
        elem_offsets.push_back(static_cast<label>(elem_nodes.size()));
      }
    }

    // Constraint directions per node from the faces of the sliding patches: the normals clustered
    // (> 10 deg apart = a corner) and orthonormalised; the nodes of the other patches are held.
    const double cos_cluster = std::cos(10 * pi / 180), min_residual = std::sin(5 * pi / 180);
    std::vector<std::vector<Vec3>> clusters(nsz);
    std::vector<char> held(nsz, 0);
    for (int pid = 0; pid < n_patches; ++pid) {
      const Patch& p = m.patches()[pid];
      if (!map_.section_boundary(m, pid) || std::find(moving.begin(), moving.end(), pid) != moving.end())
        continue;
      if (!sliding[pid]) {
        for (label f = p.start; f < p.end(); ++f)
          for (label q : m.face(f)) held[map_.node_of_point[q]] = 1;
        continue;
      }
      for (label f = p.start; f < p.end(); ++f) {
        const Vec3 n = map_.face_normal(m, f) * m.face_mag_areas()[f];
        map_.face_nodes(m, f, tmp);
        for (label node : tmp) {
          auto& cl = clusters[node];
          auto it = std::find_if(cl.begin(), cl.end(), [&](const Vec3& s) {
            return dot(normalized(s), normalized(n)) > cos_cluster;
          });
          if (it == cl.end())
            cl.push_back(n);
          else
            *it += n;
        }
      }
    }
    free_.assign(nsz, 0);
    proj_.assign(nsz, Tensor::identity());
    for (label n = 0; n < nn; ++n) {
      std::vector<Vec3> basis;
      if (map_.dim() == 2) basis.push_back({0, 0, 1});
      if (map_.layout == Layout::wedge && map_.on_axis[n]) basis.push_back({0, 1, 0});
      for (const Vec3& s : clusters[n]) {
        Vec3 v = normalized(s);
        for (const Vec3& q : basis) v -= dot(v, q) * q;
        if (norm(v) > min_residual) basis.push_back(normalized(v));
      }
      const bool all = held[n] || basis.size() >= 3;
      proj_[n] = all ? Tensor{} : projector(basis);
      free_[n] = !moving_node_[n] && !all;
    }

    // Distance of each node to the distance patches (inverse_distance): a meshWave-like front
    // (OpenFOAM's wallDist method): each node inherits its neighbour's nearest boundary element and
    // keeps the exact distance to it when smaller, processed in order of distance.
    build_graph(m);
    std::vector<double> dist(nsz, std::numeric_limits<double>::infinity());
    std::vector<label> nearest(nsz, -1);
    if (inverse_distance_) {
      using Item = std::pair<double, label>;
      std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
      for (label e = 0; e + 1 < static_cast<label>(elem_offsets.size()); ++e)
        for (label k = elem_offsets[e]; k < elem_offsets[e + 1]; ++k) {
          const label n = elem_nodes[k];
          if (dist[n] > 0) dist[n] = 0, nearest[n] = e, queue.push({0.0, n});
        }
      const auto element = [&](label e) {
        return std::span<const label>(elem_nodes.data() + elem_offsets[e],
                                      static_cast<std::size_t>(elem_offsets[e + 1] - elem_offsets[e]));
      };
      while (!queue.empty()) {
        const auto [d, n] = queue.top();
        queue.pop();
        if (d > dist[n]) continue;
        for (label k = adj_offsets_[n]; k < adj_offsets_[n + 1]; ++k) {
          const label j = adj_[k];
          const double dj = distance_to_element(map_.node_pos[j], map_.node_pos, element(nearest[n]));
          if (dj < dist[j] * (1 - 1e-12)) dist[j] = dj, nearest[j] = nearest[n], queue.push({dj, j});
        }
      }
      // Edge distance: from the midpoint to the nearer of the two end nodes' elements.
      const double l_min = 1e-9 * map_.extent;
      for (label i = 0; i < nn; ++i)
        for (label k = adj_offsets_[i]; k < adj_offsets_[i + 1]; ++k) {
          const label j = adj_[k];
          const Vec3 mid = 0.5 * (map_.node_pos[i] + map_.node_pos[j]);
          double l = std::numeric_limits<double>::infinity();
          if (nearest[i] >= 0) l = distance_to_element(mid, map_.node_pos, element(nearest[i]));
          if (nearest[j] >= 0) l = std::min(l, distance_to_element(mid, map_.node_pos, element(nearest[j])));
          if (!std::isfinite(l)) l = map_.extent;  // not connected to the moving boundary
          adj_w_[k] *= std::pow(std::max(l, l_min) / map_.extent, -o.distance_exponent);
        }
    }
    diag_.assign(nsz, 0.0);
    for (label i = 0; i < nn; ++i)
      for (label k = adj_offsets_[i]; k < adj_offsets_[i + 1]; ++k) diag_[i] += adj_w_[k];

    direct_ = o.linear_solver == MotionLinearSolver::direct ||
              (o.linear_solver == MotionLinearSolver::automatic && map_.dim() == 2);
    if (direct_) factorise();

    u_.assign(nsz, Vec3{});
    r_.assign(nsz, Vec3{});
    z_.assign(nsz, Vec3{});
    p_.assign(nsz, Vec3{});
    q_.assign(nsz, Vec3{});
    count_.assign(nsz, 0);
  }

  std::string name() const override { return inverse_distance_ ? "inverse_distance" : "laplacian"; }
  MotionStats last_stats() const override { return stats_; }

  std::vector<Vec3> solve(const BoundaryDisplacement& prescribed) override {
    if (prescribed.points.size() != prescribed.displacement.size())
      throw std::invalid_argument("mesh motion: prescribed points and displacements differ in size");
    const label nn = map_.n_nodes;
    // Prescribed node displacements: the mean over the node's given points, projected onto the
    // planes of the fixed patches through the node (corners slide along the fixed wall).
    for (label n = 0; n < nn; ++n)
      if (!free_[n]) u_[n] = Vec3{}, count_[n] = 0;
    for (std::size_t k = 0; k < prescribed.points.size(); ++k) {
      const label p = prescribed.points[k];
      if (p < 0 || p >= static_cast<label>(reference_.size()) || !moving_point_[p])
        throw std::invalid_argument(
            fmt::format("mesh motion: prescribed point {} is not a point of the moving patches ({})", p,
                        core::join(opt_.moving_patches)));
      const label n = map_.node_of_point[p];
      u_[n] += map_.to_section(p, prescribed.displacement[k]);
      ++count_[n];
    }
    for (label n = 0; n < nn; ++n)
      if (moving_node_[n] && count_[n] > 0) u_[n] = proj_[n] * (u_[n] / count_[n]);

    // b = the residual with the free nodes at zero: its (preconditioned) norm is the scale.
    double bnorm2 = 0;
    for (label i = 0; i < nn; ++i) {
      if (!free_[i]) continue;
      Vec3 s;
      for (label k = adj_offsets_[i]; k < adj_offsets_[i + 1]; ++k)
        if (!free_[adj_[k]]) s += adj_w_[k] * u_[adj_[k]];
      s = proj_[i] * s;
      bnorm2 += norm2(s) / diag_[i];
    }
    stats_ = {};
    if (bnorm2 > 0 && direct_) {
      direct_solve();
    } else if (bnorm2 > 0) {
      double scale = 0;  // the largest prescribed displacement
      for (label i = 0; i < nn; ++i)
        if (!free_[i]) scale = std::max(scale, norm(u_[i]));
      pcg(scale);
    } else {
      for (label i = 0; i < nn; ++i)
        if (free_[i]) u_[i] = Vec3{};
    }
    std::vector<Vec3> out(reference_.size());
    for (std::size_t p = 0; p < reference_.size(); ++p) {
      const auto pl = static_cast<label>(p);
      out[p] = map_.moved(pl, reference_[p], u_[map_.node_of_point[pl]]);
    }
    return out;
  }

 private:
  void build_graph(const Mesh& m) {
    const label nn = map_.n_nodes;
    std::vector<std::pair<label, label>> edges;
    for (label f = 0; f < m.n_faces(); ++f) {
      const auto fp = m.face(f);
      for (std::size_t k = 0; k < fp.size(); ++k) {
        const label a = map_.node_of_point[fp[k]], b = map_.node_of_point[fp[(k + 1) % fp.size()]];
        if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    adj_offsets_.assign(static_cast<std::size_t>(nn) + 1, 0);
    for (const auto& [a, b] : edges) ++adj_offsets_[a + 1], ++adj_offsets_[b + 1];
    for (label n = 0; n < nn; ++n) adj_offsets_[n + 1] += adj_offsets_[n];
    adj_.assign(static_cast<std::size_t>(adj_offsets_[nn]), 0);
    adj_w_.assign(adj_.size(), 0.0);
    std::vector<label> fill(adj_offsets_.begin(), adj_offsets_.end() - 1);
    for (const auto& [a, b] : edges) {
      // w = 1 / |e|^2 in units of the mesh extent (the scale drops out of the solve).
      const double l2 = norm2(map_.node_pos[a] - map_.node_pos[b]) / (map_.extent * map_.extent);
      const double w = 1.0 / std::max(l2, 1e-300);
      adj_[fill[a]] = b, adj_w_[fill[a]++] = w;
      adj_[fill[b]] = a, adj_w_[fill[b]++] = w;
    }
  }

  // Direct path: the system in the reduced coordinates x_ia (u_i = sum_a x_ia t_ia, t_ia an
  // orthonormal basis of the range of P_i), A_ia,jb = t_ia . t_jb (delta_ij sum_k w_ik - w_ij),
  // factorised once (sparse LDL^T with AMD ordering: the matrix never changes, only the
  // right-hand side does), so every solve is two triangular substitutions, exact to round-off.
  void factorise() {
    const label nn = map_.n_nodes;
    dof_offsets_.assign(static_cast<std::size_t>(nn) + 1, 0);
    basis_.assign(static_cast<std::size_t>(nn), {});
    for (label i = 0; i < nn; ++i) {
      auto& b = basis_[i];
      b.clear();
      if (free_[i])
        for (int a = 0; a < 3; ++a) {
          Vec3 e;
          e[a] = 1;
          Vec3 v = proj_[i] * e;
          for (const Vec3& q : b) v -= dot(v, q) * q;
          if (norm(v) > 1e-6) b.push_back(normalized(v));
        }
      dof_offsets_[i + 1] = dof_offsets_[i] + static_cast<label>(b.size());
    }
    const label n = dof_offsets_[nn];
    std::vector<Eigen::Triplet<double>> t;
    for (label i = 0; i < nn; ++i) {
      if (!free_[i]) continue;
      const auto& bi = basis_[i];
      for (std::size_t a = 0; a < bi.size(); ++a) {
        const label row = dof_offsets_[i] + static_cast<label>(a);
        t.emplace_back(row, row, diag_[i]);
        for (label k = adj_offsets_[i]; k < adj_offsets_[i + 1]; ++k) {
          const label j = adj_[k];
          if (!free_[j]) continue;
          for (std::size_t c = 0; c < basis_[j].size(); ++c) {
            const double v = -adj_w_[k] * dot(bi[a], basis_[j][c]);
            if (v != 0) t.emplace_back(row, dof_offsets_[j] + static_cast<label>(c), v);
          }
        }
      }
    }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    // Symmetric diagonal scaling (Jacobi): the weights span many decades; the factorisation is
    // insensitive to it in exact arithmetic but the scaled matrix keeps the pivots near 1.
    scale_.resize(n);
    for (label r = 0; r < n; ++r) scale_[r] = 1.0 / std::sqrt(A.coeff(r, r));
    A = scale_.asDiagonal() * A * scale_.asDiagonal();
    ldlt_.compute(A);
    if (ldlt_.info() != Eigen::Success)
      throw core::NumericalError(fmt::format(
          "mesh motion ({}): the displacement matrix could not be factorised ({} unknowns)", name(), n));
    rhs_.resize(n);
    x_.resize(n);
    tmp_.resize(n);
  }

  void direct_solve() {
    const label nn = map_.n_nodes;
    for (label i = 0; i < nn; ++i) {
      if (!free_[i]) continue;
      Vec3 s;
      for (label k = adj_offsets_[i]; k < adj_offsets_[i + 1]; ++k)
        if (!free_[adj_[k]]) s += adj_w_[k] * u_[adj_[k]];
      for (std::size_t a = 0; a < basis_[i].size(); ++a) {
        const label row = dof_offsets_[i] + static_cast<label>(a);
        rhs_[row] = scale_[row] * dot(basis_[i][a], s);
      }
    }
    // x = P^T L^-T D^-1 L^-1 P b, in place in preallocated vectors.
    tmp_.noalias() = ldlt_.permutationP() * rhs_;
    ldlt_.matrixL().solveInPlace(tmp_);
    tmp_.array() /= ldlt_.vectorD().array();
    ldlt_.matrixU().solveInPlace(tmp_);
    x_.noalias() = ldlt_.permutationPinv() * tmp_;
    for (label i = 0; i < nn; ++i) {
      if (!free_[i]) continue;
      Vec3 u;
      for (std::size_t a = 0; a < basis_[i].size(); ++a) {
        const label row = dof_offsets_[i] + static_cast<label>(a);
        u += (scale_[row] * x_[row]) * basis_[i][a];
      }
      if (!std::isfinite(norm2(u)))
        throw core::NumericalError(fmt::format("mesh motion ({}): non-finite displacement", name()));
      u_[i] = u;
    }
    stats_.iterations = 0;
    stats_.residual = 0;
    stats_.converged = true;
  }

  // (A x)_i = P_i sum_j w_ij (x_i - x_j) over free j (x = 0 on the held nodes).
  void apply(const std::vector<Vec3>& x, std::vector<Vec3>& y) const {
    const label nn = map_.n_nodes;
    for (label i = 0; i < nn; ++i) {
      if (!free_[i]) {
        y[i] = Vec3{};
        continue;
      }
      Vec3 s = diag_[i] * x[i];
      for (label k = adj_offsets_[i]; k < adj_offsets_[i + 1]; ++k)
        if (free_[adj_[k]]) s -= adj_w_[k] * x[adj_[k]];
      y[i] = proj_[i] * s;
    }
  }

  // Converged when the largest Jacobi correction |r_i| / sum_j w_ij (the displacement change a
  // point would make to balance its neighbours) is below tolerance x the largest prescribed
  // displacement: a length, unlike the energy norm of the residual, which the stiff near-wall
  // rows dominate (1e-8 in that norm left errors of 2 % of the displacement in the far field).
  void pcg(double scale) {
    const label nn = map_.n_nodes;
    // r = b - A u = P_i sum_j w_ij (u_j - u_i), from the warm start (projected onto its space).
    double rz = 0, res = 0;
    for (label i = 0; i < nn; ++i) {
      if (!free_[i]) {
        r_[i] = z_[i] = p_[i] = Vec3{};
        continue;
      }
      u_[i] = proj_[i] * u_[i];
      Vec3 s;
      for (label k = adj_offsets_[i]; k < adj_offsets_[i + 1]; ++k) s += adj_w_[k] * (u_[adj_[k]] - u_[i]);
      r_[i] = proj_[i] * s;
      z_[i] = r_[i] / diag_[i];
      p_[i] = z_[i];
      rz += dot(r_[i], z_[i]);
      res = std::max(res, norm(z_[i]));
    }
    const double target = opt_.tolerance * scale;
    int it = 0;
    while (res > target && it < opt_.max_iterations) {
      apply(p_, q_);
      double pq = 0;
      for (label i = 0; i < nn; ++i) pq += dot(p_[i], q_[i]);
      if (!(pq > 0)) break;  // exact solution reached in this Krylov space
      const double alpha = rz / pq;
      double rz_new = 0;
      res = 0;
      for (label i = 0; i < nn; ++i) {
        if (!free_[i]) continue;
        u_[i] += alpha * p_[i];
        r_[i] -= alpha * q_[i];
        z_[i] = r_[i] / diag_[i];
        rz_new += dot(r_[i], z_[i]);
        res = std::max(res, norm(z_[i]));
      }
      const double beta = rz_new / rz;
      rz = rz_new;
      for (label i = 0; i < nn; ++i)
        if (free_[i]) p_[i] = z_[i] + beta * p_[i];
      ++it;
      if (!std::isfinite(res))
        throw core::NumericalError(
            fmt::format("mesh motion ({}): the displacement solve diverged at iteration {}", name(), it));
    }
    stats_.iterations = it;
    stats_.residual = res / scale;
    stats_.converged = res <= target;
    if (!stats_.converged)
      core::Logger::global().warn_once(
          "mesh_motion_convergence",
          fmt::format("mesh motion ({}): relative residual {:.3g} after {} iterations (tolerance {:.3g}); "
                      "raise max_iterations",
                      name(), stats_.residual, it, opt_.tolerance));
  }

  SectionMap map_;
  MeshMotionOptions opt_;
  bool inverse_distance_;
  std::vector<Vec3> reference_;
  std::vector<char> moving_point_, moving_node_, free_;
  std::vector<Tensor> proj_;
  std::vector<label> adj_offsets_, adj_;
  std::vector<double> adj_w_, diag_;
  std::vector<Vec3> u_, r_, z_, p_, q_;
  std::vector<int> count_;
  MotionStats stats_;
  // direct path
  bool direct_ = false;
  std::vector<label> dof_offsets_;
  std::vector<std::vector<Vec3>> basis_;
  Eigen::VectorXd scale_, rhs_, x_, tmp_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
};

// The boundary of `patches` as section elements: node weights c (boundary_point_weights) and the
// node pairs along the boundary with their kappa = r / ds (planar, 3D: 1 / ds).
struct BoundaryGraph {
  std::vector<double> c;  // per node (0 off the boundary)
  std::vector<std::pair<label, label>> edges;
  std::vector<double> kappa;
};

BoundaryGraph boundary_graph(const Mesh& m, const SectionMap& map, const std::vector<int>& ids) {
  BoundaryGraph g;
  g.c.assign(static_cast<std::size_t>(map.n_nodes), 0.0);
  std::vector<label> nodes;
  for (int id : ids) {
    const Patch& p = m.patches()[id];
    if (!map.section_boundary(m, id)) continue;
    for (label f = p.start; f < p.end(); ++f) {
      map.face_nodes(m, f, nodes);
      if (map.layout == Layout::full) {
        const double share = m.face_mag_areas()[f] / static_cast<double>(nodes.size());
        for (label n : nodes) g.c[n] += share;
      } else if (nodes.size() == 2) {
        const label i = nodes[0], j = nodes[1];
        const double ds = norm(map.node_pos[i] - map.node_pos[j]);
        if (map.layout == Layout::wedge) {
          // integral over the segment of 2 pi r d ds with r, d linear: 2 pi ds (2 r_i + r_j) / 6 per d_i.
          const double ri = map.node_pos[i].y, rj = map.node_pos[j].y;
          g.c[i] += 2 * pi * ds * (2 * ri + rj) / 6;
          g.c[j] += 2 * pi * ds * (2 * rj + ri) / 6;
        } else {
          g.c[i] += 0.5 * ds, g.c[j] += 0.5 * ds;
        }
      }
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        const label i = nodes[k], j = nodes[(k + 1) % nodes.size()];
        if (nodes.size() == 2 && k == 1) break;
        g.edges.emplace_back(std::min(i, j), std::max(i, j));
      }
    }
  }
  std::sort(g.edges.begin(), g.edges.end());
  g.edges.erase(std::unique(g.edges.begin(), g.edges.end()), g.edges.end());
  for (const auto& [i, j] : g.edges) {
    const double ds = std::max(norm(map.node_pos[i] - map.node_pos[j]), 1e-300);
    const double r = map.layout == Layout::wedge ? 0.5 * (map.node_pos[i].y + map.node_pos[j].y) : 1.0;
    g.kappa.push_back(r / ds);
  }
  return g;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
std::vector<label> patch_points(const Mesh& m, const std::vector<std::string>& patches) {
  std::vector<label> pts;
  for (int id : patch_ids(m, patches, "patch_points")) {
    const Patch& p = m.patches()[id];
    for (label f = p.start; f < p.end(); ++f)
      for (label q : m.face(f)) pts.push_back(q);
  }
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  return pts;
}

std::vector<Vec3> boundary_point_normals(const Mesh& m, const std::vector<std::string>& patches,
                                         const std::vector<label>& points) {
  const SectionMap map(m);
  std::vector<Vec3> sum(static_cast<std::size_t>(map.n_nodes));
  std::vector<char> touched(static_cast<std::size_t>(m.n_points()), 0);
  std::vector<label> nodes;
  for (int id : patch_ids(m, patches, "boundary_point_normals")) {
    const Patch& p = m.patches()[id];
    for (label f = p.start; f < p.end(); ++f) {
      // Area-weighted unit normals, accumulated per section node in (axial, radial) components
      // for wedges (the face's own azimuthal plane), so every point gets its plane's normal.
      const Vec3 n = map.face_normal(m, f) * m.face_mag_areas()[f];
      map.face_nodes(m, f, nodes);
      for (label node : nodes) sum[node] += n;
      for (label q : m.face(f)) touched[q] = 1;
    }
  }
  std::vector<Vec3> out;
  out.reserve(points.size());
  for (label q : points) {
    if (q < 0 || q >= m.n_points() || !touched[q])
      throw std::invalid_argument(
          fmt::format("boundary_point_normals: point {} is on no face of {}", q, core::join(patches)));
    Vec3 s = sum[map.node_of_point[q]];
    if (map.layout == Layout::wedge && map.on_axis[map.node_of_point[q]]) s.y = 0;  // stays on the axis
    out.push_back(normalized(map.from_section(q, normalized(s))));
  }
  return out;
}

std::vector<double> boundary_point_weights(const Mesh& m, const std::vector<std::string>& patches,
                                           const std::vector<label>& points) {
  const SectionMap map(m);
  const BoundaryGraph g = boundary_graph(m, map, patch_ids(m, patches, "boundary_point_weights"));
  std::vector<double> out;
  out.reserve(points.size());
  for (label q : points) {
    if (q < 0 || q >= m.n_points())
      throw std::invalid_argument(fmt::format("boundary_point_weights: no point {}", q));
    const label n = map.node_of_point[q];
    out.push_back(g.c[n] / map.points_per_node[n]);
  }
  return out;
}

std::vector<double> smooth_boundary_displacement(const Mesh& m, const std::vector<std::string>& patches,
                                                 const std::vector<label>& points,
                                                 const std::vector<double>& normal_displacement, int passes,
                                                 double strength) {
  if (points.size() != normal_displacement.size())
    throw std::invalid_argument("smooth_boundary_displacement: points and displacements differ in size");
  if (!(strength >= 0 && strength <= 1))
    throw std::invalid_argument("smooth_boundary_displacement: strength must be in [0, 1]");
  const SectionMap map(m);
  const BoundaryGraph g = boundary_graph(m, map, patch_ids(m, patches, "smooth_boundary_displacement"));
  const auto nsz = static_cast<std::size_t>(map.n_nodes);
  std::vector<double> d(nsz, 0.0);
  std::vector<int> given(nsz, 0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const label q = points[k];
    if (q < 0 || q >= m.n_points())
      throw std::invalid_argument(fmt::format("smooth_boundary_displacement: no point {}", q));
    d[map.node_of_point[q]] += normal_displacement[k];
    ++given[map.node_of_point[q]];
  }
  for (std::size_t n = 0; n < nsz; ++n)
    if (given[n] > 0) d[n] /= given[n];
  // Edges between given nodes of positive weight; K_i = sum_j kappa_ij over them.
  std::vector<std::pair<label, label>> edges;
  std::vector<double> kappa, K(nsz, 0.0);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const auto [i, j] = g.edges[e];
    if (!given[i] || !given[j] || !(g.c[i] > 0) || !(g.c[j] > 0)) continue;
    edges.push_back(g.edges[e]);
    kappa.push_back(g.kappa[e]);
    K[i] += g.kappa[e], K[j] += g.kappa[e];
  }
  std::vector<double> k(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [i, j] = edges[e];
    k[e] = strength * kappa[e] * std::min(g.c[i] / K[i], g.c[j] / K[j]);
  }
  std::vector<double> flux(nsz);
  for (int pass = 0; pass < passes; ++pass) {
    std::fill(flux.begin(), flux.end(), 0.0);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const auto [i, j] = edges[e];
      const double f = k[e] * (d[j] - d[i]);
      flux[i] += f, flux[j] -= f;
    }
    for (std::size_t n = 0; n < nsz; ++n)
      if (given[n] && g.c[n] > 0) d[n] += flux[n] / g.c[n];
  }
  std::vector<double> out;
  out.reserve(points.size());
  for (label q : points) out.push_back(d[map.node_of_point[q]]);
  return out;
}

double mesh_thickness(const Mesh& m) {
  if (m.axisymmetric() || m.dimensions() == 3) return 0.0;
  const auto& dirs = m.solution_directions();
  int c = 2;
  for (int i = 0; i < 3; ++i)
    if (!dirs[i]) c = i;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& p : m.points()) lo = std::min(lo, p[c]), hi = std::max(hi, p[c]);
  return m.n_points() > 0 ? hi - lo : 0.0;
}

double full_volume(const Mesh& m) {
  if (m.axisymmetric()) return m.total_volume() * 2 * pi / std::sin(m.wedge_angle());
  if (m.dimensions() == 2) {
    const double t = mesh_thickness(m);
    if (!(t > 0)) throw std::invalid_argument("full_volume: planar 2D mesh of zero thickness");
    return m.total_volume() / t;
  }
  return m.total_volume();
}

double swept_volume(const Mesh& before, const Mesh& after) {
  if (before.n_cells() != after.n_cells() || before.n_points() != after.n_points() ||
      before.n_faces() != after.n_faces())
    throw std::invalid_argument("swept_volume: the meshes differ in topology");
  return full_volume(after) - full_volume(before);
}

const MeshMotionRegistry& mesh_motion_solvers() {
  static const MeshMotionRegistry reg = [] {
    MeshMotionRegistry r("mesh motion solver");
    const std::vector<core::ParamSpec> common{
        {"tolerance", "-", "1e-8", "> 0",
         "3D (conjugate gradients): largest Jacobi displacement correction over the largest prescribed "
         "displacement (2D sections are solved directly)"},
        {"max_iterations", "-", "2000", ">= 1",
         "3D: conjugate-gradient iterations per solve (warm-started)"}};
    r.add({.name = "laplacian",
           .doc = "Displacement Laplacian on the point-edge graph, sum_j w_ij (d_j - d_i) = 0 with w_ij = "
                  "1/|e_ij|^2 (reference lengths; stiffens small cells), for the total displacement from "
                  "the original mesh. Moving patches prescribed, other patches slide in their planes, "
                  "corners of a moving and a fixed patch slide along the fixed one; 2D and wedge meshes "
                  "are solved in their section.",
           .params = common,
           .reference = "Jasak & Tukovic (2006) Trans. FAMENA 30(2):1 (automatic mesh motion, Laplacian "
                        "of the point displacement); Tezduyar et al. (1992) Comput. Methods Appl. Mech. "
                        "Eng. 94:353 (Jacobian-based stiffening)"},
          [](const Mesh& m, const MeshMotionOptions& o) {
            return std::make_unique<DisplacementSolver>(m, o, false);
          });
    auto id_params = common;
    id_params.push_back({"distance_exponent", "-", "2", "> 0",
                         "diffusivity 1/l^exponent, l the distance to the moving boundary"});
    r.add(
        {.name = "inverse_distance",
         .doc = "As laplacian with the diffusivity 1/l^2, l the distance of the edge midpoint to the moving "
                "patches (OpenFOAM's inverseDistance, quadratic): the cells next to the soil move almost "
                "rigidly and keep their height (y+), the stretching goes to the bulk. The default for "
                "scour.",
         .params = id_params,
         .reference = "Jasak & Tukovic (2006) Trans. FAMENA 30(2):1; OpenFOAM "
                      "inverseDistanceDiffusivity (displacementLaplacian)"},
        [](const Mesh& m, const MeshMotionOptions& o) {
          return std::make_unique<DisplacementSolver>(m, o, true);
        });
    return r;
  }();
  return reg;
}

}  // namespace erosim::mesh
