#pragma once
// Mesh motion for the scour loop (SPEC §6): the erodible boundary points are displaced (along their
// normals, into the soil) and the interior points follow so the mesh stays valid; same topology, so
// the flow fields carry over cell by cell.
//
// Changes to the lead's first draft (all source-compatible): MeshMotionSolver gained last_stats();
// MeshMotionOptions gained linear_solver, distance_exponent, sliding_patches, distance_patches; new
// free functions boundary_point_weights, swept_volume, full_volume, mesh_thickness.
// smooth_boundary_displacement is conservative by construction (flux form) instead of "smooth then
// rescale" - same signature.
//
//  * boundary_point_normals: the area-weighted average of the unit normals of the patch faces around
//    each point, pointing out of the fluid (into the soil). Wedge meshes: averaged as (axial, radial)
//    components and rebuilt in each point's own azimuthal plane; points on the axis get a purely
//    axial normal.
//  * MeshMotionSolver (registry `mesh_motion_solvers()`, case key [mesh_motion] model):
//      `laplacian`         sum_j w_ij (d_j - d_i) = 0 on the point-edge graph, w_ij = 1 / |e_ij|^2
//                          (reference lengths);
//      `inverse_distance`  w_ij = 1 / (|e_ij|^2 l_ij^2), l_ij the distance of the edge midpoint to
//                          the moving boundary and the held walls (OpenFOAM's inverseDistance
//                          diffusivity, quadratic): cells near the soil move nearly rigidly, so the
//                          wall cells keep their height and the stretching goes to the bulk.
//    The 1/|e|^2 edge weight is the finite-volume Laplacian weight (face area / distance) divided by
//    the nodal control volume on an orthogonal grid: the same ratio between directions as the FV
//    Laplacian, plus a stiffening of small cells (Jacobian-based stiffening with exponent 1,
//    Tezduyar et al. 1992), which keeps thin boundary-layer cells from being crushed.
//    Each solves for the TOTAL displacement from the reference (original) mesh, so the result is
//    path-independent and a long run does not accumulate smoothing errors. Planar 2D and wedge
//    meshes are solved in their 2D section (x, y) / (x, r); the front and back points of a section
//    node get the same in-plane displacement (wedge: rotated to each point's azimuth; the azimuth is
//    kept, so front/back stay on their wedge planes and axis points on the axis).
//  * constraints: points of the moving patches get their prescribed displacement; points of the
//    boundary patches that touch a moving patch (share a point with it: the HET's specimen ends,
//    the JET floor, the BET outlet annulus) SLIDE along them (the normal component of the
//    displacement removed; planar patches keep their plane: the specimen ends shrink as the hole
//    widens); wedge points on the axis slide along the axis; the points of the other patches are
//    held (MeshMotionOptions::sliding_patches overrides the automatic choice). Where two
//    non-parallel constraining patches meet (> 10 deg between their normals) a point is held in a
//    2D section and slides along their common edge in 3D (held where three meet).
//    Why not let every patch slide: a sliding wall that ends at a held corner lets its points be
//    dragged past the corner (the JET nozzle's inner wall slides down out of the nozzle as the
//    exit plane follows the crater, folding the cells at the nozzle tip); walls far from the soil
//    have no reason to move.
//    Corners: a point of a moving patch that also lies on a sliding patch (the JET soil edge at the
//    specimen rim, the HET hole corner at the specimen ends) gets the prescribed displacement
//    PROJECTED onto that patch's plane, so the corner stays on the fixed wall and slides along it
//    instead of tearing off it or cutting into it; on a held patch it stays put.
//  * Linear solver: 2D sections are factorised once (sparse LDL^T), so each solve is exact and
//    costs milliseconds; 3D uses warm-started Jacobi-preconditioned conjugate gradients.
//  * smooth_boundary_displacement: volume-preserving smoothing of the boundary displacement
//    along the patch (keeps the eroding front free of saw-teeth).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "erosim/core/registry.hpp"
#include "erosim/mesh/mesh.hpp"

namespace erosim::mesh {

/// Ids of the points on the faces of `patches` (sorted, unique). Unknown patch: std::invalid_argument.
std::vector<label> patch_points(const Mesh& m, const std::vector<std::string>& patches);

/// Unit normal per point of `points` (same order): the area-weighted mean of the outward normals of
/// the faces of `patches` that use the point. For wedge meshes the normals lie in the point's
/// (axial, radial) plane. A point on no face of `patches`: std::invalid_argument.
std::vector<Vec3> boundary_point_normals(const Mesh& m, const std::vector<std::string>& patches,
                                         const std::vector<label>& points);

/// Prescribed motion: the displacement of each moving boundary point from the reference mesh.
/// Points of the moving patches not listed stay where they are. For 2D meshes the front and back
/// points of a section node are averaged (give both, or either).
struct BoundaryDisplacement {
  std::vector<label> points;
  std::vector<Vec3> displacement;  ///< total, from the reference points
};

/// Convergence of the last solve.
struct MotionStats {
  int iterations = 0;
  double residual = 0;  ///< largest Jacobi correction / largest prescribed displacement
  bool converged = true;
};

class MeshMotionSolver {
 public:
  virtual ~MeshMotionSolver() = default;
  virtual std::string name() const = 0;
  /// Points of the mesh displaced from `reference` (the original mesh) by the prescribed boundary
  /// displacement, interior points from the solve, other boundary points sliding on their patches.
  /// Warm-started from the previous solution; no allocation except the returned vector.
  /// Point ids out of range or not on a moving patch: std::invalid_argument; a diverging solve
  /// (non-finite residual): core::NumericalError. Not reaching the tolerance in max_iterations is a
  /// warning (the displacement is still smooth), reported in last_stats().
  virtual std::vector<Vec3> solve(const BoundaryDisplacement& prescribed) = 0;
  virtual MotionStats last_stats() const { return {}; }
};

/// How the displacement system is solved. `direct`: sparse LDL^T factorised once at construction,
/// every solve two triangular substitutions (exact to round-off; memory grows fast in 3D);
/// `cg`: Jacobi-preconditioned conjugate gradients, warm-started from the previous solution;
/// `automatic`: direct for 2D sections (planar and wedge), cg for 3D.
enum class MotionLinearSolver { automatic, direct, cg };

struct MeshMotionOptions {
  /// Convergence: the largest Jacobi correction |r_i| / sum_j w_ij of the displacement solve
  /// below tolerance x the largest prescribed displacement.
  double tolerance = 1e-8;
  int max_iterations = 2000;  ///< cg only
  MotionLinearSolver linear_solver = MotionLinearSolver::automatic;
  std::vector<std::string> moving_patches;  ///< the erodible patches ("soil")
  double distance_exponent = 2.0;           ///< inverse_distance: diffusivity 1 / l^exponent
  /// Patches whose points slide along them; unset: those that share a point with a moving patch.
  /// The other patches (except front/back and the wedge axis) are held.
  std::optional<std::vector<std::string>> sliding_patches;
  /// inverse_distance: the patches l is measured to (OpenFOAM's inverseDistance patch list);
  /// unset: the moving patches and the held walls (type wall, not sliding): their cells are
  /// stiffened too, so the stretching does not pile up at convex corners of fixed walls in the
  /// fluid (the JET nozzle tip, the BET rod tip; docs/validation.md §7 "Mesh motion").
  std::optional<std::vector<std::string>> distance_patches;
};

using MeshMotionRegistry = core::Registry<MeshMotionSolver, const Mesh&, const MeshMotionOptions&>;
/// `laplacian`, `inverse_distance`.
const MeshMotionRegistry& mesh_motion_solvers();

/// Swept-volume weight of each of `points` on the surface `patches` (same order): V = sum_i c_i d_i
/// is the volume swept (to first order) by the normal displacement d_i interpolated linearly along
/// the boundary. Planar 2D: c_i = sum over its boundary segments of ds/2 (m^2: per metre of depth);
/// wedge: c_i = 2 pi sum ds (2 r_i + r_j) / 6 (the exact integral of 2 pi r d ds for linear r, d;
/// m^2, the full axisymmetric body); 3D: face area / number of face points. Front and back points
/// of a 2D section node share the node's weight (each gets half).
std::vector<double> boundary_point_weights(const Mesh& m, const std::vector<std::string>& patches,
                                           const std::vector<label>& points);

/// Smooth a displacement field given on a boundary curve/surface without changing the swept
/// volume: `passes` of explicit diffusion of the normal displacement along the patch in flux form,
///   d_i <- d_i + (1/c_i) sum_j k_ij (d_j - d_i),  k_ij = k_ji,
/// so sum_i c_i d_i (boundary_point_weights) is unchanged to round-off; k_ij = strength *
/// kappa_ij * min(c_i / K_i, c_j / K_j) with kappa_ij = r_ij / ds_ij (r = 1 for planar / 3D) and
/// K_i = sum_j kappa_ij, which keeps every update a convex combination (monotone, stable) for
/// strength <= 1. A smooth field changes by O(h^2 d''). Returns the smoothed values (same order as
/// `points`; front/back points of a 2D node get the same value).
std::vector<double> smooth_boundary_displacement(const Mesh& m, const std::vector<std::string>& patches,
                                                 const std::vector<label>& points,
                                                 const std::vector<double>& normal_displacement, int passes,
                                                 double strength = 0.5);

/// Thickness of a planar 2D mesh (its extent along the empty direction); 0 for other meshes.
double mesh_thickness(const Mesh& m);

/// The volume the mesh represents: 3D meshes their volume (m^3); wedge meshes the full
/// axisymmetric body, total_volume * 2 pi / sin(theta) (m^3; the flat-faced wedge of angle theta
/// holds sin(theta) * integral(r dA) of the section, the body 2 pi * integral(r dA) by Pappus);
/// planar 2D meshes the section area, total_volume / thickness (m^2: m^3 per metre of depth).
double full_volume(const Mesh& m);

/// Fluid volume gained from `before` to `after` (same topology): the eroded soil volume when only
/// the soil patches moved and the other boundaries slid in their planes. Units as full_volume.
/// Different topology: std::invalid_argument.
double swept_volume(const Mesh& before, const Mesh& after);

}  // namespace erosim::mesh
