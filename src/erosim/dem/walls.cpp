#include "erosim/dem/walls.hpp"

#include <stdexcept>

namespace erosim::dem {

Wall Wall::plane(Vec3 p, Vec3 n, int mat) {
  const double l = norm(n);
  if (!(l > 0)) throw std::invalid_argument("wall plane normal must be non-zero");
  Wall w;
  w.type = Type::plane;
  w.point = p;
  w.normal = n * (1.0 / l);
  w.material = mat;
  return w;
}

Wall Wall::screen(Vec3 p, Vec3 n, double aperture, int mat) {
  if (!(aperture > 0)) throw std::invalid_argument("screen aperture must be > 0");
  Wall w = plane(p, n, mat);
  w.aperture = aperture;
  return w;
}

Wall Wall::cylinder(Vec3 p, Vec3 axis, double r, double s0, double s1, bool inside, int mat) {
  const double l = norm(axis);
  if (!(l > 0)) throw std::invalid_argument("wall cylinder axis must be non-zero");
  Wall w;
  w.type = Type::cylinder;
  w.point = p;
  w.normal = axis * (1.0 / l);
  w.radius = r;
  w.axial_min = s0;
  w.axial_max = s1;
  w.inside = inside;
  w.material = mat;
  return w;
}

Wall Wall::triangles(TriangleMesh m, int mat) {
  if (m.triangles.empty()) throw std::invalid_argument("wall mesh has no triangles");
  Wall w;
  w.type = Type::mesh;
  w.point = {0, 0, 0};
  w.mesh = std::make_shared<const TriangleMesh>(std::move(m));
  w.material = mat;
  return w;
}

}  // namespace erosim::dem
