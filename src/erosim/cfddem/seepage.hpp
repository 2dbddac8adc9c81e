#pragma once
// Seepage through a packed sample (the permeameter, issue 14; dissertation §5.3.2 eq. 5-2):
// the measured flow rate, the pressure at a height of the sample, and the closed-form references
// the clean-water flow through a fixed sample is checked against.
//
//   hydraulic gradient   i = Δp / (ρ_f g L)                       (eq. 5-2, Δp the excess pressure)
//   Darcy velocity       v = Q / A                                 (superficial)
//   permeability         k = μ v L / Δp  (m²),  conductivity K = v / i = k ρ_f g / μ  (m/s)
//   Kozeny–Carman        k = d² n³ / (180 (1 − n)²)                (Carman 1937; Bear 1972 eq. 5.10.18)
//   Ergun (1952)         Δp / L = 150 μ (1 − n)² v / (n³ d²) + 1.75 ρ_f (1 − n) v² / (n³ d)
// with d the surface-volume (Sauter) mean diameter of a graded sample, d32 = Σ d³ / Σ d².
#include <string>
#include <vector>

#include "erosim/cfd/simple.hpp"
#include "erosim/dem/particles.hpp"

namespace erosim::cfddem {

/// Kozeny–Carman intrinsic permeability (m²) of spheres of diameter d (m) at porosity n.
double kozeny_carman_permeability(double d, double n);
/// Ergun pressure gradient (Pa/m) at Darcy velocity v (m/s).
double ergun_pressure_gradient(double v, double d, double n, double rho, double mu);
/// Sauter mean diameter Σ d³ / Σ d² (m) of the grains with centre z in [z_lo, z_hi]; 0 if none.
double sauter_diameter(const dem::Particles& p, double z_lo, double z_hi);
/// Porosity of a horizontal slice [z_lo, z_hi] of a vertical cylinder of radius R about the z axis:
/// 1 − (solid volume inside the slice) / (π R² (z_hi − z_lo)); spheres cut by the slice planes are
/// counted with their exact cap volumes (the cylinder wall cuts none: grains lie inside it).
double slice_porosity(const dem::Particles& p, double radius, double z_lo, double z_hi);

/// Volumetric flow rate (m³/s) out through `patch`: the sum of the face fluxes phi (outward
/// positive; in the coupled solver phi is the superficial flux ε u · S).
double patch_flow_rate(const cfd::IncompressibleFlow& flow, const std::string& patch);

/// Mean pressure over horizontal layers of cells: the pressure "at a height" of a column mesh
/// whose cells are stacked in `layers` equal layers from z = 0 to `height`.
class LayerPressure {
 public:
  LayerPressure(const mesh::Mesh& m, int layers, double height);
  /// `p_cells` (Pa) per cell; returns the layer means (Pa).
  std::vector<double> layer_means(const std::vector<double>& p_cells) const;
  /// The heights of the layer centres (m), bottom up.
  std::vector<double> centres() const;
  /// Pressure (Pa) at height z from the layer means: linear between the layer centres (held beyond
  /// the first and last), averaged over z - dz/2 and z + dz/2 so that the odd-even (checkerboard)
  /// mode of the collocated pressure cancels (docs/validation.md §9 "Coupled solver: fixed bed").
  double at(const std::vector<double>& means, double z) const;

 private:
  double linear(const std::vector<double>& means, double z) const;
  std::vector<int> layer_of_;
  std::vector<double> volume_;
  int layers_;
  double dz_;
};

}  // namespace erosim::cfddem
