#pragma once
// The fluidisation / seepage column shared by the `cfddem` case type, the validation and the bench:
// a box [0,lx] x [0,ly] x [0,lz] of nx x ny x nz hexahedra with the patches
//   inlet (z = 0), outlet (z = lz), sides (the four side faces; wall = no-slip, or symmetry = slip),
// the matching DEM walls (particles and fluid share the wall geometry: planes on the four sides and
// the bottom, the bottom plane being the grid that holds the bed while the fluid passes), and the
// measurements of cfddem_history.csv.
#include <string>
#include <vector>

#include "erosim/cfd/simple.hpp"
#include "erosim/dem/simulation.hpp"
#include "erosim/mesh/mesh.hpp"

namespace erosim::cfddem {

struct ColumnGeometry {
  double lx = 0.02, ly = 0.02, lz = 0.06;  ///< m
  int nx = 4, ny = 4, nz = 12;
  bool slip_sides = true;  ///< sides as symmetry planes (true) or no-slip walls
};

/// The hex mesh of the column (patches inlet, outlet, sides).
mesh::Mesh make_column_mesh(const ColumnGeometry& g);
/// The DEM walls: four side planes and the bottom, normals into the column, material `material`.
std::vector<dem::Wall> column_walls(const ColumnGeometry& g, int material = 0);
/// A DEM domain holding the column with room above it (`headroom` m).
dem::Domain column_domain(const ColumnGeometry& g, double headroom);

/// Area-weighted mean of the kinematic pressure on a patch times rho (Pa).
double patch_mean_pressure(const cfd::IncompressibleFlow& flow, const std::string& patch, double rho);

/// Bed height: the 99th percentile of z_i + r_i above z = 0 (robust to a few grains thrown up).
double bed_height(const dem::Particles& p);
/// Mean particle speed (m/s).
double mean_particle_speed(const dem::Particles& p);
/// Bed (solid) volume of the grains (m^3).
double solid_volume_of(const dem::Particles& p);

}  // namespace erosim::cfddem
