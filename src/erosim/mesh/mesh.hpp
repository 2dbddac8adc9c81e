#pragma once
// Polyhedral, face-based mesh (OpenFOAM's polyMesh layout, SPEC §3):
//  - points; faces as ordered point lists; owner and neighbour cell of every face;
//  - internal faces first, in upper-triangular order (sorted by owner, then by neighbour), each
//    face oriented so its area vector points from owner to neighbour (owner < neighbour);
//  - then boundary faces grouped by named patches (contiguous ranges), area vectors pointing out.
// 2D planar meshes are one cell thick with `empty` front/back patches; 2D axisymmetric meshes are a
// one-cell wedge of small angle about the x axis with `wedge` front/back patches (OpenFOAM's wedge
// convention; cells touching the axis are prisms, the degenerate axis faces do not exist); 3D
// meshes use neither. All three go through the same code.
//
// Geometry follows OpenFOAM (primitiveMeshFaceCentresAndAreas.C, primitiveMeshCellCentresAndVols.C):
// a polygon is split into triangles about its point average; the face centre is the area-weighted
// mean of the triangle centres and the area vector the sum of the triangle area vectors. A cell is
// split into pyramids on its faces about the mean of its face centres; the volume is the sum of the
// pyramid volumes and the centroid their volume-weighted mean.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "erosim/mesh/vec3.hpp"

namespace erosim::mesh {

using label = std::int32_t;

/// Patch types (the OpenFOAM names): wall (no-slip, wall functions, wall distance), patch (inlet,
/// outlet, generic), symmetry (symmetry plane), wedge (front/back of an axisymmetric wedge),
/// empty (front/back of a 2D planar mesh: no flux, no gradient contribution).
enum class PatchType { wall, patch, symmetry, wedge, empty };

std::string_view to_string(PatchType type);
/// "wall", "patch", "symmetry" (also "symmetryPlane"), "wedge", "empty"; nullopt otherwise.
std::optional<PatchType> patch_type_from_string(std::string_view name);

struct Patch {
  std::string name;
  PatchType type = PatchType::patch;
  label start = 0;  ///< first face
  label size = 0;   ///< number of faces
  label end() const { return start + size; }
};

class Mesh {
 public:
  Mesh() = default;
  /// `faces[f]` lists the points of face f; `neighbour` holds the internal faces only (its size is
  /// the number of internal faces); patches cover the remaining faces in order. The layout
  /// (ordering, owner < neighbour, patch ranges) is checked: violations are std::invalid_argument.
  Mesh(std::vector<Vec3> points, const std::vector<std::vector<label>>& faces, std::vector<label> owner,
       std::vector<label> neighbour, std::vector<Patch> patches);

  label n_points() const { return static_cast<label>(points_.size()); }
  label n_faces() const { return static_cast<label>(owner_.size()); }
  label n_internal_faces() const { return static_cast<label>(neighbour_.size()); }
  label n_cells() const { return n_cells_; }

  const std::vector<Vec3>& points() const { return points_; }
  std::span<const label> face(label f) const {
    return {face_points_.data() + face_offsets_[f], face_points_.data() + face_offsets_[f + 1]};
  }
  const std::vector<label>& owner() const { return owner_; }
  const std::vector<label>& neighbour() const { return neighbour_; }
  bool is_internal(label f) const { return f < n_internal_faces(); }
  /// Faces of cell c (internal and boundary).
  std::span<const label> cell_faces(label c) const {
    return {cell_faces_.data() + cell_face_offsets_[c], cell_faces_.data() + cell_face_offsets_[c + 1]};
  }

  const std::vector<Patch>& patches() const { return patches_; }
  /// Index of the patch named `name`, or -1.
  int find_patch(std::string_view name) const;
  /// Patch index of boundary face f (f >= n_internal_faces()).
  int patch_of_face(label f) const;

  // ---- geometry (computed on construction and by move_points) ----
  const std::vector<double>& cell_volumes() const { return volumes_; }
  const std::vector<Vec3>& cell_centres() const { return cell_centres_; }
  const std::vector<Vec3>& face_centres() const { return face_centres_; }
  /// Area vectors S_f (|S_f| = area, owner -> neighbour / outward).
  const std::vector<Vec3>& face_areas() const { return face_areas_; }
  const std::vector<double>& face_mag_areas() const { return mag_areas_; }
  /// Linear interpolation weight of the owner: phi_f = w phi_P + (1 - w) phi_N (1 on boundary
  /// faces). OpenFOAM's surfaceInterpolation::makeWeights: w = |S.(C_N - C_f)| / (|S.(C_f - C_P)| +
  /// |S.(C_N - C_f)|).
  const std::vector<double>& weights() const { return weights_; }
  /// d = C_N - C_P on internal faces, C_f - C_P on boundary faces.
  const std::vector<Vec3>& deltas() const { return deltas_; }
  /// 1 / (n.d), limited as OpenFOAM does to 1 / max(n.d, 0.05 |d|).
  const std::vector<double>& delta_coeffs() const { return delta_coeffs_; }
  /// Distance from each cell centre to the nearest wall face (exact point-to-polygon distance;
  /// +infinity when the mesh has no wall patch). Computed on first use.
  const std::vector<double>& wall_distance() const;
  /// Total volume of the mesh.
  double total_volume() const;

  /// Directions in which the solution varies (false for the normal of `empty` or `wedge` patches).
  const std::array<bool, 3>& solution_directions() const { return solution_directions_; }
  /// Number of geometric dimensions (3, or 2 for planar and axisymmetric meshes).
  int dimensions() const;
  bool axisymmetric() const { return wedge_axis_.has_value(); }
  /// Unit direction of the symmetry axis of a wedge mesh.
  const std::optional<Vec3>& wedge_axis() const { return wedge_axis_; }
  /// Wedge angle (rad) of an axisymmetric mesh, 0 otherwise.
  double wedge_angle() const { return wedge_angle_; }

  /// Move the points (mesh morphing; same topology) and recompute the geometry.
  void move_points(std::vector<Vec3> points);

 private:
  void compute_geometry();
  void detect_2d();

  std::vector<Vec3> points_;
  std::vector<label> face_offsets_{0}, face_points_;
  std::vector<label> owner_, neighbour_;
  std::vector<Patch> patches_;
  label n_cells_ = 0;
  std::vector<label> cell_face_offsets_{0}, cell_faces_;

  std::vector<double> volumes_, mag_areas_, weights_, delta_coeffs_;
  std::vector<Vec3> cell_centres_, face_centres_, face_areas_, deltas_;
  mutable std::vector<double> wall_distance_;
  std::array<bool, 3> solution_directions_{true, true, true};
  std::optional<Vec3> wedge_axis_;
  double wedge_angle_ = 0;
};

/// Closest point on the triangle abc to p (Ericson 2005, Real-Time Collision Detection, §5.1.5):
/// used for exact point-to-polygon wall distances (mesh) and distances to the moving boundary
/// (motion).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// One cell given by its faces, each an ordered point list whose normal points out of the cell.
/// Repeated consecutive points are removed; faces left with fewer than 3 points are dropped (the
/// collapsed faces of wedge cells on the axis).
using CellShape = std::vector<std::vector<label>>;

/// Points of the 8-vertex hex in OpenFOAM/VTK order (0-3 bottom counter-clockwise seen from above,
/// 4-7 top) as CellShape (6 faces, outward). Repeated points make prisms and pyramids.
CellShape hex_cell(const std::array<label, 8>& v);

/// Assemble a Mesh from cells: faces shared by two cells become internal faces (owner = lower cell
/// id, oriented as the owner sees it), the others boundary faces, each assigned a patch index by
/// `boundary_patch(points of the face)`; -1 is a programmer error (std::logic_error naming the face
/// centre). Faces are ordered as Mesh requires.
template <class F>
Mesh assemble_mesh(std::vector<Vec3> points, const std::vector<CellShape>& cells, std::vector<Patch> patches,
                   F&& boundary_patch);

namespace detail {
struct AssembledFaces {
  std::vector<std::vector<label>> faces;
  std::vector<label> owner, neighbour;
  std::vector<std::vector<label>> boundary;  // face points
  std::vector<label> boundary_owner;
};
AssembledFaces match_faces(const std::vector<CellShape>& cells);
Mesh finish_assembly(std::vector<Vec3> points, AssembledFaces&& a, const std::vector<int>& boundary_patch,
                     std::vector<Patch> patches);
}  // namespace detail

template <class F>
Mesh assemble_mesh(std::vector<Vec3> points, const std::vector<CellShape>& cells, std::vector<Patch> patches,
                   F&& boundary_patch) {
  detail::AssembledFaces a = detail::match_faces(cells);
  std::vector<int> bp(a.boundary.size());
  for (std::size_t i = 0; i < a.boundary.size(); ++i) bp[i] = boundary_patch(a.boundary[i]);
  return detail::finish_assembly(std::move(points), std::move(a), bp, std::move(patches));
}

}  // namespace erosim::mesh
