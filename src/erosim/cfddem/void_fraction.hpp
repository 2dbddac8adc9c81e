#pragma once
// Particle -> cell mapping of the CFD-DEM coupling (SPEC §8, dissertation §2.7.6): where each
// particle is, how its volume is spread over the cells (the coupling weights), the fluid (void)
// fraction eps of each cell, its under-relaxation (eq. 2-39) and limits, and the interpolation of
// fluid fields back to the particles with the same weights.
//
// Weights: for particle i a short list of (cell c, w_ic) with sum_c w_ic = 1. The solid volume of
// cell c is sum_i w_ic V_i, so sum_c (1 - eps_c) V_c = sum_i V_i exactly (to round-off) whatever
// the model, near walls and cell faces too; the momentum source (coupling.hpp) and the
// interpolation use the same w_ic, so what a particle feels and what the fluid gets back are
// consistent. Models:
//   centre    the whole volume in the cell holding the centre (cells >> grains).
//   divided   the sphere cut into equal-volume sub-volumes (`shells` equal-volume radial shells x
//             `directions` equal-area directions, Fibonacci lattice; default 2 x 16 = 32 >= the 29
//             points of CFDEM's divided model), each sub-point located in its cell; sub-points
//             outside the mesh (a grain touching a wall) are dropped and the rest renormalised,
//             so the grain's whole volume stays in the fluid domain.
//   smoothed  a kernel over the cell centres within `bandwidth` of the centre, w_ic ~ K(r/h) V_c,
//             normalised per particle: Gaussian (sigma = h/3, cut at h) or the polynomial
//             (1 - r^2/h^2)^3; for cells comparable to or smaller than the grains (the kernel
//             spreads the grain over several cells, as diffusion-based averaging does: Sun & Xiao
//             2015, Int. J. Multiphase Flow 72:233). No centre within h: the holding cell.
// A particle whose centre is outside the mesh contributes nothing; it is counted and listed.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "erosim/core/vec3.hpp"
#include "erosim/mesh/mesh.hpp"

namespace erosim::cfddem {

using core::Vec3;
using mesh::label;

/// Point location in a mesh of convex cells (hexahedra from mesh::BlockMesh2D::extruded,
/// make_efa3d_mesh, ...). Fast path for an axis-aligned tensor-product box mesh (binary search on
/// the three coordinate lines); otherwise a uniform bin grid over the cell bounding boxes and an
/// inside-all-face-planes test (exact for planar faces; warped hex faces are treated as the plane
/// through their centre).
class CellLocator {
 public:
  explicit CellLocator(const mesh::Mesh& m);

  /// The cell holding x, or -1 outside the mesh. A point on a shared face goes to one of the two.
  label locate(const Vec3& x) const;
  /// Whether cell c holds x (planes of its faces, tolerance 1e-10 of the cell size).
  bool contains(label c, const Vec3& x) const;
  /// Whether the sphere (x, r) lies inside cell c (on the inner side of every face plane by r).
  bool sphere_inside(label c, const Vec3& x, double r) const;
  /// Cells whose centre lies within distance r of x (appended to `out`, which is cleared first).
  void cells_within(const Vec3& x, double r, std::vector<label>& out) const;

  bool structured() const { return structured_; }
  const mesh::Mesh& mesh() const { return *mesh_; }
  const Vec3& lo() const { return lo_; }
  const Vec3& hi() const { return hi_; }

 private:
  void build_bins();
  bool try_structured();
  /// Whether x lies no farther than `margin` beyond every face plane of cell c (outward positive):
  /// contains() with the tolerance, sphere_inside() with -r.
  bool within_face_planes(label c, const Vec3& x, double margin) const;
  std::array<int, 3> bin_of(const Vec3& x) const;

  const mesh::Mesh* mesh_;
  Vec3 lo_, hi_;
  double tol_ = 0;
  // structured fast path
  bool structured_ = false;
  std::array<std::vector<double>, 3> lines_;
  std::vector<label> ijk_cell_;
  /// the box of each cell (structured meshes): containment without the face loop
  std::vector<Vec3> cell_lo_, cell_hi_;
  // bins (bounding boxes of cells, and cell centres)
  std::array<int, 3> nb_{1, 1, 1};
  Vec3 bin_size_;
  std::vector<std::uint32_t> box_start_, box_cells_, centre_start_, centre_cells_;
};

enum class VoidFractionModel { centre, divided, smoothed };
enum class KernelShape { gaussian, polynomial };

/// "centre", "divided", "smoothed" (nullopt-like: throws std::invalid_argument otherwise).
VoidFractionModel void_fraction_model_from_string(std::string_view s);
std::string_view to_string(VoidFractionModel m);
std::vector<std::string> void_fraction_model_names();

struct VoidFractionOptions {
  VoidFractionModel model = VoidFractionModel::divided;
  int shells = 2;       ///< divided: equal-volume radial shells
  int directions = 16;  ///< divided: sub-points per shell
  KernelShape kernel = KernelShape::gaussian;
  double bandwidth = 0;  ///< smoothed: kernel support radius h (m)
};

/// Per-particle cells and weights (CSR): cells of particle i are [offset[i], offset[i+1]).
struct CouplingWeights {
  std::vector<std::uint32_t> offset{0};
  std::vector<label> cell;
  std::vector<double> weight;
  std::vector<label> home;           ///< cell holding the centre, -1 outside the mesh
  std::vector<std::size_t> outside;  ///< particles whose centre is outside the mesh
  double outside_volume = 0;         ///< their total volume (m^3)

  std::size_t particles() const { return home.size(); }
};

/// The weights of every particle (centres x, radii r) under `opt`.
CouplingWeights coupling_weights(const CellLocator& loc, const std::vector<Vec3>& x,
                                 const std::vector<double>& r, const VoidFractionOptions& opt);

/// Unit-sphere sub-point offsets of the divided model (|p| <= 1, equal volume weights).
std::vector<Vec3> divided_sub_points(int shells, int directions);

/// Solid volume of each cell, sum_i w_ic (4/3 pi r_i^3) (m^3).
std::vector<double> solid_volume(const mesh::Mesh& m, const CouplingWeights& w, const std::vector<double>& r);
/// Raw fluid fraction 1 - solid/V_c (may fall below 0 when grains overfill a cell).
std::vector<double> void_fraction(const mesh::Mesh& m, const std::vector<double>& solid);

/// Eq. 2-39 on the solid fraction phi = 1 - eps: phi = alpha phi_new + (1 - alpha) phi_old,
/// written back into `eps_old` (alpha in (0, 1]; 1 = no relaxation).
void relax_void_fraction(std::vector<double>& eps_old, const std::vector<double>& eps_new, double alpha);

struct VoidFractionLimits {
  double floor = 0.2;  ///< eps below this in any cell: NumericalError listing the cells
  double cap = 0.35;   ///< eps in [floor, cap) is raised to cap (phi capped at 1 - cap, eq. 2-39's phi_max)
};
struct LimitReport {
  std::size_t capped = 0;  ///< cells raised to the cap
  double min_raw = 1;      ///< smallest eps before limiting
};
/// Apply the limits in place; throws core::NumericalError naming the cells (index, centre, eps)
/// below the floor, with the likely causes, at `where` (e.g. "t = 0.125 s").
LimitReport limit_void_fraction(const mesh::Mesh& m, std::vector<double>& eps, const VoidFractionLimits& lim,
                                const std::string& where = {});

/// Cells smaller than the grains without a smoothing kernel: core::InputError at `key` naming the
/// ratio (smallest cube-root cell volume / largest diameter, limit `min_ratio`) and the fix. A
/// smoothed kernel narrower than the largest grain is rejected too.
void check_resolution(const mesh::Mesh& m, double max_diameter, const VoidFractionOptions& opt,
                      const std::string& key, double min_ratio = 1.0);

/// Interpolation of a cell field to the particles.
enum class Interpolation { cell, weighted };
/// cell: the value of the holding cell; weighted: sum_c w_ic phi_c (the coupling weights, consistent
/// with the source). Particles outside the mesh get `outside_value`.
template <class T>
std::vector<T> interpolate(const CouplingWeights& w, const std::vector<T>& cells, Interpolation how,
                           const T& outside_value = T{}) {
  std::vector<T> out(w.particles(), outside_value);
  for (std::size_t i = 0; i < w.particles(); ++i) {
    if (w.home[i] < 0) continue;
    if (how == Interpolation::cell) {
      out[i] = cells[w.home[i]];
      continue;
    }
    T s{};
    for (std::uint32_t k = w.offset[i]; k < w.offset[i + 1]; ++k) s += w.weight[k] * cells[w.cell[k]];
    out[i] = s;
  }
  return out;
}

}  // namespace erosim::cfddem
