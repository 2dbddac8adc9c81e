#pragma once
// Mesh motion for the scour loop (SPEC §6): the erodible boundary points are displaced (along their
// normals, into the soil) and the interior points follow so the mesh stays valid; same topology, so
// the flow fields carry over cell by cell.
//
//  * boundary_point_normals: the area-weighted average of the unit normals of the patch faces around
//    each point, pointing out of the fluid (into the soil).
//  * MeshMotionSolver (registry `mesh_motion_solvers()`, case key [mesh_motion] model):
//      `laplacian`         div(grad d) = 0 on the point graph, uniform diffusivity;
//      `inverse_distance`  diffusivity 1/l^2, l the distance to the moving boundary (OpenFOAM's
//                          inverseDistance): cells near the soil move nearly rigidly, so the wall
//                          cells keep their height and the stretching goes to the bulk.
//    Each solves for the TOTAL displacement from the reference (original) mesh, so the result is
//    path-independent and a long run does not accumulate smoothing errors.
//  * constraints: points of the moving patches get their prescribed displacement; points of fixed
//    walls and of every other boundary SLIDE along their patch (the normal component of the
//    displacement removed: the HET's specimen ends shrink as the hole widens, the JET floor ring
//    follows the crater edge); points on wedge/empty front and back faces stay in their plane
//    (2D meshes are solved on the front plane and mapped to the back); points on the axis stay on it.
//  * smooth_boundary_displacement: volume-preserving smoothing of the boundary displacement
//    along the patch (keeps the eroding front free of saw-teeth).
#include <memory>
#include <string>
#include <vector>

#include "erosim/core/registry.hpp"
#include "erosim/mesh/mesh.hpp"

namespace erosim::mesh {

/// Ids of the points on the faces of `patches` (sorted, unique).
std::vector<label> patch_points(const Mesh& m, const std::vector<std::string>& patches);

/// Unit normal per point of `points` (same order): the area-weighted mean of the outward normals of
/// the faces of `patches` that use the point. For wedge meshes the normals lie in the point's
/// (axial, radial) plane.
std::vector<Vec3> boundary_point_normals(const Mesh& m, const std::vector<std::string>& patches,
                                         const std::vector<label>& points);

/// Prescribed motion: the displacement of each moving boundary point from the reference mesh.
struct BoundaryDisplacement {
  std::vector<label> points;
  std::vector<Vec3> displacement;  ///< total, from the reference points
};

class MeshMotionSolver {
 public:
  virtual ~MeshMotionSolver() = default;
  virtual std::string name() const = 0;
  /// Points of the mesh displaced from `reference` (the original mesh) by the prescribed boundary
  /// displacement, interior points from the solve, other boundary points sliding on their patches.
  virtual std::vector<Vec3> solve(const BoundaryDisplacement& prescribed) = 0;
};

struct MeshMotionOptions {
  double tolerance = 1e-8;     ///< relative residual of the displacement solve
  int max_iterations = 2000;
  std::vector<std::string> moving_patches;  ///< the erodible patches ("soil")
};

using MeshMotionRegistry = core::Registry<MeshMotionSolver, const Mesh&, const MeshMotionOptions&>;
/// `laplacian`, `inverse_distance`.
const MeshMotionRegistry& mesh_motion_solvers();

/// Smooth a displacement field given on a boundary curve/surface without changing the swept
/// volume to first order: `passes` of Laplacian smoothing of the normal displacement along the
/// patch, each followed by rescaling so sum(area_i d_i) is unchanged. Returns the smoothed values.
std::vector<double> smooth_boundary_displacement(const Mesh& m, const std::vector<std::string>& patches,
                                                 const std::vector<label>& points,
                                                 const std::vector<double>& normal_displacement, int passes,
                                                 double strength = 0.5);

}  // namespace erosim::mesh
