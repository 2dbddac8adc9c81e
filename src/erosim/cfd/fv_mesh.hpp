#pragma once
// Finite-volume view of a mesh::Mesh: per-boundary-face patch types, unit normals and the wedge
// transforms, and the sparsity pattern of the cell matrices (shared by every equation).
#include <Eigen/Sparse>
#include <cstdint>
#include <vector>

#include "erosim/mesh/mesh.hpp"

namespace erosim::cfd {

using mesh::label;
using mesh::Mesh;
using mesh::PatchType;
using mesh::Tensor;
using mesh::Vec3;

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

class FvMesh {
 public:
  explicit FvMesh(const Mesh& mesh);
  /// Recompute the face data after mesh::Mesh::move_points (mesh morphing).
  void update();
  /// Number of update() calls: caches of geometric results (IncompressibleFlow::grad_U) compare it.
  unsigned long revision() const { return revision_; }

  const Mesh& mesh() const { return *mesh_; }
  label n_cells() const { return mesh_->n_cells(); }
  label n_faces() const { return mesh_->n_faces(); }
  label n_internal() const { return mesh_->n_internal_faces(); }
  label n_boundary() const { return n_faces() - n_internal(); }

  /// Patch index and type of boundary face f (f >= n_internal()).
  int patch(label f) const { return bpatch_[f - n_internal()]; }
  PatchType type(label f) const { return btype_[f - n_internal()]; }
  /// Unit normal of face f.
  const Vec3& normal(label f) const { return nhat_[f]; }
  /// Wedge faces: rotation from the cell's plane to its mirror image across the face (full) and to
  /// the face plane (half); identity on other faces (OpenFOAM wedgeFvPatch cellT / faceT).
  const Tensor& wedge_full(label f) const { return wfull_[f - n_internal()]; }
  const Tensor& wedge_half(label f) const { return whalf_[f - n_internal()]; }
  /// Non-orthogonal correction vector k = n - d delta (OpenFOAM nonOrthCorrectionVectors, over-
  /// relaxed approach: |S| snGrad = |S| delta (phi_N - phi_P) + |S| k . grad(phi)_f).
  const Vec3& correction(label f) const { return kcorr_[f]; }
  /// Solution directions (components solved); 2D meshes skip the empty/wedge normal direction.
  const std::array<bool, 3>& directions() const { return mesh_->solution_directions(); }

  /// Sparsity pattern (CSR, row-major) with the value positions of the diagonal and of each
  /// internal face's (owner, neighbour) and (neighbour, owner) entries.
  const SparseMatrix& pattern() const { return pattern_; }
  int diag_pos(label c) const { return diag_pos_[c]; }
  int upper_pos(label f) const { return upper_pos_[f]; }  ///< row owner, column neighbour
  int lower_pos(label f) const { return lower_pos_[f]; }  ///< row neighbour, column owner
  /// Different for every FvMesh constructed in the process (a copy keeps it, with the same
  /// pattern): a matrix kept on one mesh's pattern (LinearSolver::system) is never used for another.
  std::uint64_t pattern_id() const { return pattern_id_; }

 private:
  const Mesh* mesh_;
  std::vector<int> bpatch_;
  std::vector<PatchType> btype_;
  std::vector<Vec3> nhat_, kcorr_;
  std::vector<Tensor> wfull_, whalf_;
  SparseMatrix pattern_;
  std::vector<int> diag_pos_, upper_pos_, lower_pos_;
  unsigned long revision_ = 0;
  std::uint64_t pattern_id_ = 0;
};

}  // namespace erosim::cfd
