#pragma once
// Packings: grains sampled by mass from a grain-size distribution (or one size), inserted without
// overlap by random sequential addition, settled under gravity until the kinetic energy has died
// out; porosity in a measurement region away from the walls and the coordination number.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "erosim/dem/simulation.hpp"
#include "erosim/dem/sink.hpp"

namespace erosim::dem {

/// An axis-aligned box, or a vertical (z) cylinder of `radius` about (centre.x, centre.y) from
/// lo.z to hi.z.
struct Region {
  enum class Shape { box, cylinder };
  Shape shape = Shape::box;
  Vec3 lo, hi;
  Vec3 centre;
  double radius = 0;

  static Region box(Vec3 lo, Vec3 hi);
  static Region cylinder(Vec3 centre, double radius, double z_lo, double z_hi);
  /// Does a sphere of radius r at x lie entirely inside?
  bool holds(const Vec3& x, double r) const;
  double volume() const;
};

/// Diameter (m) below which a mass fraction u in [0, 1] of the grains lies.
using MassInverseCdf = std::function<double(double u)>;

/// Diameters of `count` grains whose mass is distributed as `inverse_cdf` says: the mass axis is
/// cut into `bins` equal slices, each slice gets grains of its size (jittered within the slice)
/// in proportion mass / grain mass, remainders carried to the next slice, so the sample's
/// grading by mass matches the curve to within one grain per slice. Returned largest first.
std::vector<double> sample_diameters_by_mass(const MassInverseCdf& inverse_cdf, std::size_t count,
                                             std::uint64_t seed, int bins = 200);

/// Diameters, largest first, of grains graded as `inverse_cdf` says whose solid volume is
/// `solid_volume` (m^3) to within about one grain: the count is found from the mean grain volume
/// of a trial sample (sample_diameters_by_mass), then corrected once. Used to fill a layer of
/// volume V at a target porosity n: solid_volume = (1 - n) V.
std::vector<double> sample_diameters_for_volume(const MassInverseCdf& inverse_cdf, double solid_volume,
                                                std::uint64_t seed, int bins = 200);

/// Random sequential addition of spheres (radii in the order given) into `region`, avoiding each
/// other and the existing particles of `sim`, at least `gap` apart. Adds them to sim.particles()
/// with `material` and `density`; returns how many were placed (stops at the first sphere that
/// found no place in `attempts` tries).
std::size_t insert_without_overlap(Simulation& sim, const Region& region, const std::vector<double>& radii,
                                   int material, double density, std::uint64_t seed, double gap = 0.0,
                                   int attempts = 20000);

/// Volume of the spheres inside the box [lo, hi] divided by its volume, subtracted from 1.
/// Spheres cut by the box are integrated numerically (32 x 32 midpoint slices, chord exact: about
/// 1e-3 relative error on a cut sphere's volume, which is a small share of the solid in a box of
/// many grain diameters).
double porosity_in_box(const Particles& p, const Vec3& lo, const Vec3& hi);

/// The pairs (i < j) of spheres that overlap (|x_i - x_j| < r_i + r_j, to 1e-12 relative), found
/// with a uniform grid of cells two largest radii wide: O(N) for a packing, where the all-pairs
/// loop took 35 s at 120 000 grains (issue 17). At most `limit` pairs are returned.
std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const std::vector<Vec3>& x,
                                                                   const std::vector<double>& r,
                                                                   std::size_t limit = 100);

/// Mean number of particle contacts per particle, over the particles whose centre is in [lo, hi].
double coordination_number_in_box(const Simulation& sim, const Vec3& lo, const Vec3& hi);

struct SettleCriteria {
  /// at rest when KE <= ke_ratio * sum(m_i |g| d_i) (mean speed of about sqrt(2 ke_ratio g d))
  double ke_ratio = 1e-6;
  double max_time = 5.0;         ///< s of simulated time
  double min_time = 0.0;         ///< s, settle at least this long
  double check_interval = 0.01;  ///< s
};
struct SettleResult {
  bool at_rest = false;
  double time = 0;  ///< simulated settling time (s)
  double kinetic_energy = 0;
  double ke_ratio = 0;
};
/// Step until the kinetic-energy criterion holds (or max_time). `on_check` is called at each check.
SettleResult settle(Simulation& sim, const SettleCriteria& c,
                    const std::function<void(const SettleResult&)>& on_check = {});

/// One layer of a layered packing: its grains (radii), material and density, and the thickness it
/// is meant to fill (m; the cloud the grains rain from is sized from their solid volume).
struct PackLayer {
  std::vector<double> radii;
  int material = 0;
  double density = 0;
};
/// What pack_layers did with one layer.
struct PackedLayer {
  std::size_t placed = 0;  ///< grains inserted (fewer than asked when the cloud was too full)
  double z_bottom = 0;     ///< m: the bed top before this layer (the first: `floor_z`)
  double z_top = 0;        ///< m: the 99th percentile of z_i + r_i of this layer's grains after settling
  SettleResult settled;
  std::int64_t first_id = 0, end_id = 0;  ///< ids [first_id, end_id) of this layer's grains
};
/// Layered packing by sequential deposition (e.g. fines over coarse for contact erosion): layer k
/// is inserted without overlap into a loose cloud of solid fraction `cloud_fraction` that starts
/// one largest grain above the settled top of the layers below (the first at `floor_z`), then
/// settled under gravity with `criteria`. `region_of(z_lo, z_hi)` gives the container's plan
/// shape over that height (a box or a cylinder). The cloud must fit below the domain top. `sim`
/// is set up (Simulation::setup) after the first layer's insertion if it was not yet. With a
/// `sink`, grains that fall below its level while settling (through a screen) are taken at each
/// settling check.
std::vector<PackedLayer> pack_layers(Simulation& sim, const std::vector<PackLayer>& layers,
                                     const std::function<Region(double z_lo, double z_hi)>& region_of,
                                     double floor_z, double cloud_fraction, std::uint64_t seed,
                                     const SettleCriteria& criteria, Sink* sink = nullptr);

}  // namespace erosim::dem
