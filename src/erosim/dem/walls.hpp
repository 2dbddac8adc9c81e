#pragma once
// Walls: infinite planes, finite cylinders (particles inside or outside) and triangulated surfaces
// (STL; one contact per particle and mesh, at the nearest point), each with a prescribed
// translational velocity (a piston). A wall contact uses the particle-wall form of the contact law:
// R* = R, M* = m (dissertation §2.7.7).
//
// A wall with an aperture > 0 is a screen (a permeameter's mesh, issue 14): it touches only grains
// whose diameter exceeds the aperture; finer grains pass through it as if it were not there. This
// is the size-exclusion idealisation of a square mesh (a grain passes when d <= the opening), not
// a resolved mesh geometry.
#include <limits>
#include <memory>
#include <string>

#include "erosim/dem/stl.hpp"
#include "erosim/dem/vec3.hpp"

namespace erosim::dem {

struct Wall {
  enum class Type { plane, cylinder, mesh };
  Type type = Type::plane;
  std::string name;
  Vec3 point;            ///< plane: a point on it; cylinder: a point on the axis (position at t = 0)
  Vec3 normal{0, 0, 1};  ///< plane: unit normal pointing to the particles' side; cylinder: unit axis
  double radius = 0;     ///< cylinder radius (m)
  double axial_min = -std::numeric_limits<double>::infinity();  ///< cylinder extent along the axis
  double axial_max = std::numeric_limits<double>::infinity();   ///< from `point` (m)
  bool inside = true;  ///< cylinder: particles inside the tube (a container) or outside (a pile)
  Vec3 velocity;       ///< prescribed translation (m/s)
  int material = 0;
  /// Screen: grains of diameter <= aperture (m) pass without contact; 0: a solid wall.
  double aperture = 0;

  std::shared_ptr<const TriangleMesh> mesh;  ///< mesh: triangles at t = 0 (they move with `point`)

  Vec3 force;  ///< force the particles exert on the wall, last step (N)

  static Wall plane(Vec3 p, Vec3 n, int mat = 0);
  /// A plane screen: holds grains larger than `aperture` (m, > 0), lets the others through.
  static Wall screen(Vec3 p, Vec3 n, double aperture, int mat = 0);
  static Wall cylinder(Vec3 p, Vec3 axis, double r, double s0, double s1, bool inside, int mat = 0);
  /// A triangulated surface; `point` starts at the origin and carries the translation.
  static Wall triangles(TriangleMesh m, int mat = 0);
};

/// Overlap of a sphere (centre x, radius r) with wall `w` whose reference point is now `p`.
/// Returns false when the gap exceeds `reach` (>= 0: how far a cohesive neck holds); n points
/// from the wall to the sphere, delta = r - distance (negative inside the reach).
inline bool wall_overlap(const Wall& w, const Vec3& p, const Vec3& x, double r, double reach, Vec3& n,
                         double& delta) {
  if (w.aperture > 0 && 2 * r <= w.aperture) return false;  // a screen lets the grain through
  if (w.type == Wall::Type::plane) {
    const double d = dot(x - p, w.normal);
    if (d >= r + reach) return false;
    n = w.normal;
    delta = r - d;
    return true;
  }
  if (w.type == Wall::Type::mesh) return mesh_overlap(*w.mesh, x - (p - w.point), r, reach, n, delta);
  const Vec3 rel = x - p;
  const double s = dot(rel, w.normal);
  if (s < w.axial_min || s > w.axial_max) return false;
  const Vec3 radial = rel - w.normal * s;
  const double rho = norm(radial);
  if (rho <= 0) return false;  // on the axis: direction undefined
  const Vec3 e = radial * (1.0 / rho);
  if (w.inside) {
    const double gap = w.radius - rho;
    if (gap >= r + reach) return false;
    n = -e;
    delta = r - gap;
  } else {
    const double gap = rho - w.radius;
    if (gap >= r + reach) return false;
    n = e;
    delta = r - gap;
  }
  return true;
}

}  // namespace erosim::dem
