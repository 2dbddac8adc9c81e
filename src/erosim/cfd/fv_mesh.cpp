#include "erosim/cfd/fv_mesh.hpp"

#include <atomic>
#include <cmath>

namespace erosim::cfd {

FvMesh::FvMesh(const Mesh& mesh) : mesh_(&mesh) {
  static std::atomic<std::uint64_t> constructed{0};
  pattern_id_ = ++constructed;
  const label nc = n_cells(), ni = n_internal();
  // Pattern: diagonal plus the two entries of every internal face.
  std::vector<Eigen::Triplet<double, int>> t;
  t.reserve(nc + 2 * ni);
  for (label c = 0; c < nc; ++c) t.emplace_back(c, c, 0.0);
  for (label f = 0; f < ni; ++f) {
    t.emplace_back(mesh.owner()[f], mesh.neighbour()[f], 0.0);
    t.emplace_back(mesh.neighbour()[f], mesh.owner()[f], 0.0);
  }
  pattern_.resize(nc, nc);
  pattern_.setFromTriplets(t.begin(), t.end());
  pattern_.makeCompressed();
  auto pos = [&](int r, int c) {
    const int* idx = pattern_.innerIndexPtr();
    const int b = pattern_.outerIndexPtr()[r], e = pattern_.outerIndexPtr()[r + 1];
    const int* it = std::lower_bound(idx + b, idx + e, c);
    return static_cast<int>(it - idx);
  };
  diag_pos_.resize(nc);
  for (label c = 0; c < nc; ++c) diag_pos_[c] = pos(c, c);
  upper_pos_.resize(ni), lower_pos_.resize(ni);
  for (label f = 0; f < ni; ++f) {
    upper_pos_[f] = pos(mesh.owner()[f], mesh.neighbour()[f]);
    lower_pos_[f] = pos(mesh.neighbour()[f], mesh.owner()[f]);
  }
  update();
}

void FvMesh::update() {
  ++revision_;
  const Mesh& m = *mesh_;
  const label nf = n_faces(), ni = n_internal(), nb = n_boundary();
  nhat_.resize(nf), kcorr_.resize(nf);
  for (label f = 0; f < nf; ++f) {
    nhat_[f] = m.face_areas()[f] / m.face_mag_areas()[f];
    kcorr_[f] = nhat_[f] - m.deltas()[f] * m.delta_coeffs()[f];
  }
  bpatch_.resize(nb), btype_.resize(nb);
  wfull_.assign(nb, Tensor::identity());
  whalf_.assign(nb, Tensor::identity());
  for (std::size_t p = 0; p < m.patches().size(); ++p) {
    const auto& patch = m.patches()[p];
    for (label f = patch.start; f < patch.end(); ++f) {
      bpatch_[f - ni] = static_cast<int>(p);
      btype_[f - ni] = patch.type;
      if (patch.type != PatchType::wedge || !m.wedge_axis()) continue;
      // Rotation about the axis (through the origin) taking the cell's radial direction to its
      // mirror image across the wedge plane.
      const Vec3 a = *m.wedge_axis();
      const Vec3 c = m.cell_centres()[m.owner()[f]];
      const Vec3 r = c - dot(c, a) * a;
      const Vec3 rm = r - 2 * dot(r, nhat_[f]) * nhat_[f];
      const double phi = std::atan2(dot(a, cross(r, rm)), dot(r, rm));
      wfull_[f - ni] = mesh::rotation(a, phi);
      whalf_[f - ni] = mesh::rotation(a, 0.5 * phi);
    }
  }
}

}  // namespace erosim::cfd
