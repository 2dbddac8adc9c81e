#include "erosim/cfddem/column.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "erosim/mesh/block_mesh.hpp"

namespace erosim::cfddem {

mesh::Mesh make_column_mesh(const ColumnGeometry& g) {
  mesh::BlockMesh2D bm;
  bm.add_patch("sides", g.slip_sides ? mesh::PatchType::symmetry : mesh::PatchType::wall);
  bm.add_patch("inlet", mesh::PatchType::patch);
  bm.add_patch("outlet", mesh::PatchType::patch);
  bm.add_block(
      mesh::rect_block(0, g.lx, 0, g.ly, g.nx, g.ny, 1.0, 1.0, {"sides", "sides", "sides", "sides"}));
  std::vector<double> z(static_cast<std::size_t>(g.nz) + 1);
  for (int k = 0; k <= g.nz; ++k) z[static_cast<std::size_t>(k)] = g.lz * k / g.nz;
  return bm.extruded(z, "inlet", "outlet");
}

std::vector<dem::Wall> column_walls(const ColumnGeometry& g, int material) {
  std::vector<dem::Wall> w;
  auto add = [&](const char* name, dem::Vec3 p, dem::Vec3 n) {
    w.push_back(dem::Wall::plane(p, n, material));
    w.back().name = name;
  };
  add("x_min", {0, 0, 0}, {1, 0, 0});
  add("x_max", {g.lx, 0, 0}, {-1, 0, 0});
  add("y_min", {0, 0, 0}, {0, 1, 0});
  add("y_max", {0, g.ly, 0}, {0, -1, 0});
  add("bottom", {0, 0, 0}, {0, 0, 1});
  return w;
}

dem::Domain column_domain(const ColumnGeometry& g, double headroom) {
  dem::Domain d;
  const double pad = 0.05 * std::max(g.lx, g.ly);
  d.lo = {-pad, -pad, -pad};
  d.hi = {g.lx + pad, g.ly + pad, g.lz + headroom};
  return d;
}

double patch_mean_pressure(const cfd::IncompressibleFlow& flow, const std::string& patch, double rho) {
  const mesh::Mesh& m = flow.fv().mesh();
  const int k = m.find_patch(patch);
  if (k < 0) throw std::invalid_argument("patch_mean_pressure: no patch " + patch);
  const auto& pt = m.patches()[static_cast<std::size_t>(k)];
  double sum = 0, area = 0;
  for (mesh::label f = pt.start; f < pt.end(); ++f) {
    const double a = m.face_mag_areas()[f];
    sum += a * flow.p.face_value(f);
    area += a;
  }
  return area > 0 ? rho * sum / area : 0.0;
}

double bed_height(const dem::Particles& p) {
  if (p.size() == 0) return 0;
  std::vector<double> top(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) top[i] = p.x[i].z + p.radius[i];
  const auto k = static_cast<std::size_t>(std::floor(0.99 * static_cast<double>(p.size() - 1)));
  std::nth_element(top.begin(), top.begin() + static_cast<std::ptrdiff_t>(k), top.end());
  return top[k];
}

double mean_particle_speed(const dem::Particles& p) {
  if (p.size() == 0) return 0;
  double s = 0;
  for (const auto& v : p.v) s += core::norm(v);
  return s / static_cast<double>(p.size());
}

double solid_volume_of(const dem::Particles& p) {
  double s = 0;
  for (double r : p.radius) s += 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
  return s;
}

}  // namespace erosim::cfddem
