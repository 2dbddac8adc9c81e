#pragma once
// Meshes shared by the CFD-DEM tests.
#include <vector>

#include "erosim/mesh/block_mesh.hpp"
#include "erosim/mesh/mesh.hpp"

namespace erosim::cfddem::test {

/// The box [0,lx] x [0,ly] x [0,lz] with nx x ny x nz hexahedra (grading along x), all walls.
inline mesh::Mesh box_mesh(double lx, double ly, double lz, int nx, int ny, int nz, double grading_x = 1.0) {
  mesh::BlockMesh2D bm;
  bm.add_patch("walls", mesh::PatchType::wall);
  bm.add_patch("bottom", mesh::PatchType::wall);
  bm.add_patch("top", mesh::PatchType::wall);
  bm.add_block(mesh::rect_block(0, lx, 0, ly, nx, ny, grading_x, 1.0, {"walls", "walls", "walls", "walls"}));
  std::vector<double> z(nz + 1);
  for (int k = 0; k <= nz; ++k) z[k] = lz * k / nz;
  return bm.extruded(z, "bottom", "top");
}

/// The same box sheared, x' = x + s y: parallelepiped cells, planar faces, not axis-aligned (the
/// locator's general path).
inline mesh::Mesh sheared_box_mesh(double lx, double ly, double lz, int nx, int ny, int nz, double s) {
  mesh::Mesh m = box_mesh(lx, ly, lz, nx, ny, nz);
  std::vector<mesh::Vec3> p = m.points();
  for (auto& x : p) x.x += s * x.y;
  m.move_points(std::move(p));
  return m;
}

}  // namespace erosim::cfddem::test
