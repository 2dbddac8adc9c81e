// Quicksand (SPEC §8, dissertation §5.3.1 / Table 5-3) through the full coupled solver: a settled
// bed of 1000 free 2 mm sand grains, the inlet pressure below it raised, and the coordination number
// of the top layer against Terzaghi's critical gradient i_c = (G_s - 1)(1 - n).
//
// The hydraulic gradient is i = dP / (rho_f g H). With n = 1 - V_s / (A H) the critical gradient
// is i_c rho_f g H = (rho_p - rho_f) g V_s / A = W' / A, the bed's buoyant weight per area, so
// i / i_c = dP A / W' whatever H and n are taken to be: the runs below are scheduled in that ratio
// r = dP A / W' (and print i and i_c as well).
//
// Schedules:
//  * staircase (quasi-static): r held at each step for `hold` seconds; the state at the end of each
//    hold is what the bed does at that gradient. The result must not depend on the hold length.
//  * linear ramp of i from 0 to 1.4 in `ramp` seconds (the dissertation's Figure 5-51 protocol).
// Diagnostics at each sample (averaged over the last quarter of a hold): the fluid force on the
// grains (drag + pressure gradient, without the buoyancy) / W', the bottom-grid and side-wall
// support / W', the top-layer and bulk coordination, the bed height, the mean grain velocity, the
// porosity of the top layer.
// Run: build/tests/validation_cfddem --gtest_filter='ValidationCoupled.Quick*'
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "cfddem_test_util.hpp"
#include "erosim/cfd/operators.hpp"
#include "erosim/dem/packing.hpp"
#include "validation_util.hpp"

using namespace erosim;
using namespace erosim::cfddem;
using namespace erosim::cfddem::test;

namespace {

constexpr double g = 9.81, rho = 1000, mu = 1e-3, rho_p = 2650;

CoupledSettings water(double dt) {
  CoupledSettings s;
  s.fluid_time_step = dt;
  s.fluid = {rho, mu, {0, 0, -g}, false};
  s.drag = "di_felice";
  s.forces = {"pressure_gradient", "buoyancy"};
  return s;
}

/// Volume of the sphere (centre zc, radius r) between the planes z = a and z = b (a < b).
double sphere_slab_volume(double zc, double r, double a, double b) {
  const double lo = std::max(a, zc - r) - zc, hi = std::min(b, zc + r) - zc;
  if (hi <= lo) return 0;
  return pi * (r * r * (hi - lo) - (hi * hi * hi - lo * lo * lo) / 3);
}

/// The bed and its column. Default: the 2 mm bed of the fluidisation subsection. dissertation():
/// Table 5-3's grains (4.8-7.2 mm, mean 6 mm, s.d. 0.4 mm, 1079 grains, restitution 0.2, rolling
/// resistance 0.1, 10 mm cells, fluid step 1 ms) in a square column of the area of its
/// 50 mm cylinder (44.3 mm side), 118 mm of bed.
struct QuicksandBed {
  double d_mean = 2e-3, d_sd = 0, d_min = 2e-3, d_max = 2e-3;
  int grains = 1000;
  double side = 0.02, height = 0.08;  ///< column (m)
  int n_side = 4, n_height = 16;      ///< cells
  double dem_dt = 1e-5, fluid_dt = 5e-4, settle_time = 0.4;
  bool table_5_3_contacts = false;     ///< restitution 0.2 and rolling resistance 0.1 instead of 0.5 / 0
  double cylinder_diameter = 0;        ///< > 0: a vertical cylinder of this diameter instead of the square
  int core_cells = 2, ring_cells = 1;  ///< the cylinder's O-grid (cfddem/column.hpp)
  static QuicksandBed dissertation() {
    QuicksandBed b;
    b.d_mean = 6e-3, b.d_sd = 0.4e-3, b.d_min = 4.8e-3, b.d_max = 7.2e-3;
    b.grains = 1079;
    b.side = std::sqrt(pi / 4) * 0.05;  // the cylinder's cross-section
    b.height = 0.24;
    b.n_side = 4;  // 11 mm cells (Table 5-3: 10 mm)
    b.n_height = 24;
    // DEM step: 0.2 of the Rayleigh time of the smallest grain (4.8 mm: 43 us; Table 5-3: 42.7 us),
    // rounded down to divide the fluid step of Table 5-3
    b.dem_dt = 4e-5, b.fluid_dt = 1e-3, b.settle_time = 1.0;
    b.table_5_3_contacts = true;
    return b;
  }
  /// Table 5-3's bed in its own Ø50 mm cylinder: the O-grid of cases/cfddem/quicksand_table_5_3.toml
  /// (2 core and 1 ring cells, about 12 mm, above the 7.2 mm grains), 24 layers of 10 mm.
  static QuicksandBed dissertation_cylinder() {
    QuicksandBed b = dissertation();
    b.cylinder_diameter = 0.05;
    return b;
  }
};

struct QuicksandOptions {
  QuicksandBed bed;
  bool frictionless_walls = false;
  double ramp = 0;       ///< > 0: linear ramp of i from 0 to 1.4 in `ramp` s; 0: staircase in r
  double sample = 0.01;  ///< ramp: sampling interval (s)
  double r_first = 0.8, r_step = 0.02, r_last = 1.4;  ///< staircase in r = dP A / W'
  double hold = 0.2;                                  ///< s per staircase step
  double approach = 0.2;  ///< s of linear ramp from 0 to r_first before the first hold
  /// stop this many samples after the top layer has lost half its contacts
  int extra_after_collapse = 2;
};

struct QuicksandSample {
  double t = 0, r = 0, i = 0;
  double fluid = 0;   ///< fluid force on the grains (drag + pressure gradient) / W'
  double bottom = 0;  ///< force of the grains on the bottom grid / W'
  double sides = 0;   ///< downward force of the grains on the four side walls / W'
  double z_top = 0, z_bulk = 0, z_top_min = 0;
  double height = 0, vz = 0, n_top = 0;
  /// top layer: the pressure-gradient force from the cell gradient / V_p dP/H (the bed's mean
  /// gradient), and drag + pressure-gradient force / the layer's buoyant weight
  double pg_top = 0, force_top = 0;
};

struct QuicksandResult {
  double h = 0, n = 0, ic = 0, weight = 0, z0 = 0, n_top0 = 0;
  std::vector<QuicksandSample> samples;
  /// first sample with the top-layer coordination below 90 % / 50 % of its value at rest
  double onset_r = -1, collapse_r = -1;
  /// first sample where the bottom grid carries less than 2 % of W' (the bed lifted off it)
  double lift_r = -1;
};

/// Grain (and wall) materials: Table 5-3's restitution and rolling resistance when asked, and the
/// grain-wall pair without friction for frictionless walls.
dem::MaterialTable bed_materials(const QuicksandBed& bed, bool frictionless_walls) {
  dem::MaterialTable mt;
  dem::Material m;
  m.density = rho_p;
  m.youngs_modulus = 1e7;
  if (bed.table_5_3_contacts) m.restitution = 0.2, m.rolling_friction = 0.1;
  m.name = "grain";
  mt.add(m);
  m.name = "wall";
  mt.add(m);
  if (frictionless_walls) mt.set_override({.a = 0, .b = 1, .friction = 0.0});
  mt.finalize();
  return mt;
}

QuicksandResult quicksand(const QuicksandOptions& o) {
  const QuicksandBed& bed = o.bed;
  const double d = bed.d_mean;
  ColumnGeometry geo;
  geo.lx = geo.ly = bed.side;
  geo.lz = bed.height;
  geo.nx = geo.ny = bed.n_side;
  geo.nz = bed.n_height;
  if (bed.cylinder_diameter > 0) {
    geo.shape = ColumnGeometry::Shape::cylinder;
    geo.diameter = bed.cylinder_diameter;
    geo.core_cells = bed.core_cells, geo.ring_cells = bed.ring_cells;
  }
  // the grains rain from a cloud over the whole section, up to twice the column's height
  const auto cloud = geo.cylinder() ? dem::Region::cylinder({0, 0, 0}, 0.5 * geo.diameter, 0, 2 * geo.lz)
                                    : dem::Region::box({0, 0, 0}, {geo.lx, geo.ly, 2 * geo.lz});
  const double dt = bed.fluid_dt;
  CoupledColumn col = make_coupled_column(
      geo, 0.0, rho_p, water(dt), bed.dem_dt,
      [&](dem::Simulation& sim) {
        std::vector<double> radii(static_cast<std::size_t>(bed.grains), d / 2);
        if (bed.d_sd > 0) {
          // normal grain-size distribution cut at [d_min, d_max], largest first for the insertion
          std::mt19937_64 rng(5);
          std::normal_distribution<double> nd(bed.d_mean, bed.d_sd);
          for (auto& r : radii) {
            double x = nd(rng);
            while (x < bed.d_min || x > bed.d_max) x = nd(rng);
            r = x / 2;
          }
          std::sort(radii.begin(), radii.end(), std::greater<>());
        }
        if (bed.table_5_3_contacts) {
          sim.set_materials(bed_materials(bed, false));
          sim.contact_model().rolling = dem::RollingKind::force_proportional;  // eq. 2-64
        }
        dem::insert_without_overlap(sim, cloud, radii, 0, rho_p, 7);
        sim.setup();
        dem::SettleCriteria sc;
        sc.max_time = bed.settle_time;
        dem::settle(sim, sc);
        if (o.frictionless_walls) {
          // the walls get a material of their own and the grain-wall pair no friction: no side
          // friction carries part of the bed's weight (Janssen) in a column ten grains wide
          sim.set_materials(bed_materials(bed, true));
          for (auto& w : sim.walls()) w.material = 1;
          // the bed re-settles without the wall support before the coordination at rest is taken
          sc.min_time = sc.max_time = 0.1;
          dem::settle(sim, sc);
        }
      },
      1e7);
  const auto& p = col.sim->particles();
  const double area = geo.area(), vs = solid_volume_of(p);
  QuicksandResult res;
  res.h = bed_height(p);
  res.n = 1 - vs / (area * res.h);
  res.ic = (rho_p / rho - 1) * (1 - res.n);
  res.weight = vs * (rho_p - rho) * g;
  const double h = res.h, W = res.weight;
  const DiFelice drag_law;

  auto top_layer = [&](const dem::Particles& pp, double top) {
    return [&pp, top, d](std::size_t i) { return pp.x[i].z + pp.radius[i] > top - 2 * d; };
  };
  auto coordination = [&](double top, bool top_part) {
    const auto counts = col.sim->contact_counts();
    const auto in_top = top_layer(p, top);
    double sum = 0;
    int k = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (in_top(i) == top_part) sum += counts[i], ++k;
    return k > 0 ? sum / k : 0.0;
  };
  // porosity of the slab [top - 2 d, top] (the top layer)
  auto top_porosity = [&](double top) {
    double s = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      s += sphere_slab_volume(p.x[i].z, p.radius[i], top - 2 * d, top);
    return 1 - s / (area * 2 * d);
  };
  res.z0 = coordination(h, true);
  res.n_top0 = top_porosity(h);
  std::printf(
      "\nquicksand (%s walls, %s): %zu grains, bed %.2f mm, n %.3f (top layer %.3f), i_c = (G_s - 1)(1 - n) "
      "= "
      "%.3f, W' = %.4g N, top-layer coordination %.2f at rest\n",
      o.frictionless_walls ? "frictionless" : "frictional",
      o.ramp > 0 ? ("ramp 0 -> 1.4 in " + std::to_string(o.ramp) + " s").c_str()
                 : ("staircase, hold " + std::to_string(o.hold) + " s").c_str(),
      p.size(), h * 1e3, res.n, res.n_top0, res.ic, W, res.z0);
  std::printf(
      "| t (s) | r = dP A/W' | i | fluid force/W' | bottom/W' | sides/W' | top coord. | (min) | bulk coord. "
      "| "
      "bed height (mm) | mean v_z (mm/s) | n top | top: pg / V_p dP/H | top: fluid force / W'_top |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");

  const double buoyancy = rho * vs * g;
  QuicksandSample acc;
  int nacc = 0;
  double zmin = 1e9;
  auto accumulate = [&] {
    const auto& e = col.solver->exchange();
    acc.fluid += (e.drag_on_particles.z + e.other_on_particles.z - buoyancy) / W;
    const auto& walls = col.sim->walls();
    double side = 0, bottom = 0;
    for (const auto& w : walls) (w.name == "bottom" ? bottom : side) += -w.force.z;
    acc.bottom += bottom / W;
    acc.sides += side / W;
    double vz = 0;
    for (const auto& v : p.v) vz += v.z;
    acc.vz += vz / static_cast<double>(p.size());
    const double top = bed_height(p);
    const double zt = coordination(top, true);
    acc.z_top += zt;
    zmin = std::min(zmin, zt);
    ++nacc;
  };
  auto record = [&](double r) {
    QuicksandSample s;
    const double inv = 1.0 / std::max(nacc, 1);
    s.t = col.solver->time();
    s.r = r;
    s.i = r * res.ic;
    s.fluid = acc.fluid * inv, s.bottom = acc.bottom * inv, s.sides = acc.sides * inv, s.vz = acc.vz * inv;
    s.height = bed_height(p);
    s.z_top = coordination(s.height, true);  // at the end of the hold
    s.z_top_min = zmin;
    s.z_bulk = coordination(s.height, false);
    s.n_top = top_porosity(s.height);
    {
      // the top layer's share: pressure-gradient force from the solver's cell gradient (what the
      // coupled solver gives the grains, `cell` interpolation) and the drag at the superficial
      // velocity of the outlet flux (uniform in a still bed) with each grain's cell eps
      col.flow->p.correct_boundary();
      const auto gp = cfd::fvc::grad(col.flow->p);
      const auto& w = col.solver->weights();
      const auto& eps = col.solver->void_fraction();
      const mesh::Mesh& m = col.mesh;
      const int out = m.find_patch("outlet");
      const auto& pt = m.patches()[static_cast<std::size_t>(out)];
      double q = 0;
      for (mesh::label f = pt.start; f < pt.end(); ++f) q += col.flow->phi[f];
      const double u_sup = q / area;
      const double dp = r * W / area;
      double pg = 0, ref = 0, force = 0, weight = 0;
      const auto in_top = top_layer(p, s.height);
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (!in_top(i) || w.home[i] < 0) continue;
        const double vp = sphere_volume(2 * p.radius[i]), e = eps[static_cast<std::size_t>(w.home[i])];
        const double pgz = -vp * rho * gp[static_cast<std::size_t>(w.home[i])].z;
        pg += pgz;
        ref += vp * dp / h;
        const double slip = u_sup / e - p.v[i].z;
        force += pgz + drag_law.coefficient(std::abs(slip), e, 2 * p.radius[i], rho, mu) * slip;
        weight += vp * (rho_p - rho) * g;
      }
      s.pg_top = ref > 0 ? pg / ref : 0;
      s.force_top = weight > 0 ? force / weight : 0;
    }
    std::printf(
        "| %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f | %.2f | %.2f | %.2f | %.2f | %.3f | %.3f | %.3f "
        "|\n",
        s.t, s.r, s.i, s.fluid, s.bottom, s.sides, s.z_top, s.z_top_min, s.z_bulk, s.height * 1e3, s.vz * 1e3,
        s.n_top, s.pg_top, s.force_top);
    std::fflush(stdout);
    if (res.onset_r < 0 && s.z_top < 0.9 * res.z0) res.onset_r = r;
    if (res.collapse_r < 0 && s.z_top < 0.5 * res.z0) res.collapse_r = r;
    if (res.lift_r < 0 && s.bottom < 0.02) res.lift_r = r;
    res.samples.push_back(s);
    acc = {};
    nacc = 0;
    zmin = 1e9;
  };
  auto set_ratio = [&](double r) {
    col.flow->set_pressure_outlet("inlet", r * W / area / rho);
  };  // kinematic

  int after = 0;
  if (o.ramp > 0) {
    const double rate = 1.4 / res.ic / o.ramp;  // dr/dt
    const int steps = static_cast<int>(std::lround(o.ramp / dt));
    const int every = std::max(1, static_cast<int>(std::lround(o.sample / dt)));
    for (int k = 1; k <= steps; ++k) {
      const double r = rate * k * dt;
      set_ratio(r);
      col.solver->step();
      if (k % every > (3 * every) / 4 || k % every == 0) accumulate();
      if (k % every == 0) {
        record(r);
        if (res.collapse_r > 0 && ++after > o.extra_after_collapse) break;
      }
    }
  } else {
    const int approach = static_cast<int>(std::lround(o.approach / dt));
    for (int k = 1; k <= approach; ++k) {
      set_ratio(o.r_first * k / approach);
      col.solver->step();
    }
    const int hold = static_cast<int>(std::lround(o.hold / dt));
    const int nsteps = static_cast<int>(std::lround((o.r_last - o.r_first) / o.r_step));
    for (int s = 0; s <= nsteps; ++s) {
      const double r = o.r_first + s * o.r_step;
      set_ratio(r);
      for (int k = 1; k <= hold; ++k) {
        col.solver->step();
        if (k > (3 * hold) / 4) accumulate();
      }
      record(r);
      if (res.collapse_r > 0 && ++after > o.extra_after_collapse) break;
    }
  }
  std::printf(
      "bed lifted off the grid (bottom < 2 %% of W') at r = %.3f; top-layer onset (< 90 %% of rest) "
      "at r = %.3f (i = %.3f), collapse (< 50 %%) at r = %.3f (i = %.3f); i_c = %.3f\n",
      res.lift_r, res.onset_r, res.onset_r * res.ic, res.collapse_r, res.collapse_r * res.ic, res.ic);
  return res;
}

double env_or(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}

}  // namespace

// Investigation runs (not in the suite): QS_RAMP (s, 0 = staircase), QS_HOLD (s), QS_STEP, QS_FIRST,
// QS_FRICTIONLESS (0/1), QS_SAMPLE (s), QS_TABLE_5_3 (0/1: the dissertation's grains, QuicksandBed),
// QS_CYLINDER (0/1: those grains in the dissertation's Ø50 mm cylinder).
TEST(ValidationCoupled, DISABLED_QuicksandExplore) {
  QuicksandOptions o;
  o.ramp = env_or("QS_RAMP", 0);
  o.hold = env_or("QS_HOLD", 0.2);
  o.r_step = env_or("QS_STEP", 0.02);
  o.r_first = env_or("QS_FIRST", 0.8);
  o.sample = env_or("QS_SAMPLE", 0.01);
  o.frictionless_walls = env_or("QS_FRICTIONLESS", 0) != 0;
  if (env_or("QS_TABLE_5_3", 0) != 0) o.bed = QuicksandBed::dissertation();
  if (env_or("QS_CYLINDER", 0) != 0) o.bed = QuicksandBed::dissertation_cylinder();
  const auto r = quicksand(o);
  EXPECT_GT(r.collapse_r, 0);
}

// The suite's run: the quasi-static staircase (r = dP A / W' from 0.9 in steps of 0.02, each held
// 0.2 s; a 0.5 s hold gives the same threshold, docs/validation.md §9), with the side walls as in the
// dissertation's cylinder (grain-wall friction 0.5) and without friction (no Janssen support).
TEST(ValidationCoupled, QuicksandTopLayerLosesItsContactsAtTheCriticalGradient) {
  for (bool frictionless : {false, true}) {
    QuicksandOptions o;
    o.frictionless_walls = frictionless;
    o.r_first = 0.9;
    const auto res = quicksand(o);
    const char* walls = frictionless ? "frictionless walls" : "frictional walls";
    ASSERT_GT(res.onset_r, 0.0) << walls;
    ASSERT_GT(res.collapse_r, 0.0) << walls;
    // Below i_c the fluid force on the grains (drag + pressure gradient) is the pressure drop times
    // the area: the mixture momentum balance of a still bed with slip sides, where the fluid carries
    // no other load (model A: the fluid's eps grad p and the grains' (1 - eps) grad p add up to
    // grad p). 2 %: the bed still creeps a little at each step and the drag is averaged over the
    // DEM substeps.
    for (const auto& s : res.samples) {
      if (s.r < 0.99) {
        EXPECT_NEAR(s.fluid / s.r, 1.0, 0.02) << walls << " r = " << s.r;
      }
    }
    // SPEC §8 / Table 5-3: the top layer loses its contacts as i reaches i_c = (G_s - 1)(1 - n),
    // within 10 %. Terzaghi's balance is exact for a frictionless bed (the effective stress vanishes
    // at dP A = W'); side friction in a column ten grains wide adds the wall support it can mobilise
    // (about 5 % of W', measured), and the staircase resolves i to 2 % of i_c.
    EXPECT_GT(res.onset_r, 0.95) << walls
                                 << ": the top layer cannot open while the effective stress is positive";
    EXPECT_NEAR(res.onset_r, 1.0, 0.10) << walls;
    EXPECT_NEAR(res.collapse_r, 1.0, 0.10) << walls;
  }
}

// The dissertation's protocol (§5.3.1, Figure 5-51): a continuous ramp of i from 0 to 1.4, about
// 0.8 per second in i; here the 2 s ramp (dr/dt = 0.78 /s with r = i/i_c, 0.7 /s in i), the closest of
// the recorded ramps, with the frictional walls, sampled every 5 ms. SPEC §8's 10 % is not met under
// a ramp: the bed heaves later than the quasi-static limit (the ramp keeps raising dP while the heave
// develops). Recorded in docs/validation.md §9 "Coupled solver: quicksand" (ramp in 2 s: onset
// r = 1.108, +10.8 %; collapse 1.187, +18.7 %; printed to 0.1 %). The onset was a known miss until the
// status run of 2026-12-23 (docs/validation-status.md) found it within the 10 % (+9.66 %): the helper
// asked for a plain assertion, so it is one now. The collapse stays a known miss.
TEST(ValidationCoupled, QuicksandDissertationRampIsLate) {
  QuicksandOptions o;  // the recorded run: QS_RAMP=2 QS_SAMPLE=0.005 with the explore defaults
  o.ramp = 2;
  o.hold = 0.2;
  o.r_step = 0.02;
  o.r_first = 0.8;
  o.sample = 0.005;
  const auto res = quicksand(o);
  ASSERT_GT(res.onset_r, 0.0);
  ASSERT_GT(res.collapse_r, 0.0);
  const std::string src = "docs/validation.md §9 Coupled solver: quicksand (ramp in 2 s)";
  std::printf("quicksand 2 s ramp: top-layer onset %+.2f %% above i_c\n", 100 * (res.onset_r - 1));
  EXPECT_NEAR(res.onset_r, 1.0, 0.10) << "top-layer onset under the 2 s ramp (SPEC §8: 10 %)";
  EXPECT_KNOWN_MISS((erosim::testing::KnownMiss{"quicksand 2 s ramp: top-layer collapse vs i_c", 0.10, 0.187,
                                                0.187, 0.0005, src}),
                    res.collapse_r - 1);
}

// Table 5-3's bed (1079 grains of 4.8-7.2 mm) in the dissertation's own Ø50 mm cylinder (issue 14:
// "quicksand in a real cylinder with grain-wall friction"), the quasi-static staircase with 0.5 s
// holds. Without grain-wall friction Terzaghi's balance holds: the top layer opens within 10 % of
// i_c. With the friction of 0.5 a 118 mm bed in a 50 mm tube (H/D = 2.4) hangs on the wall
// (Janssen): the tube carries part of the bed, and the pressure must also overcome that support
// before the bed lifts. So the excess of the onset over i_c must be the wall support measured at
// the last step before the bed lifted, to within one step of the staircase. Recorded in
// docs/validation.md §9 "Coupled solver: quicksand" (about 2.5 min per wall case on one thread).
TEST(ValidationCoupled, QuicksandInTheDissertationsCylinder) {
  for (bool frictionless : {true, false}) {
    QuicksandOptions o;
    o.bed = QuicksandBed::dissertation_cylinder();
    o.frictionless_walls = frictionless;
    o.hold = 0.5;
    o.r_first = 0.9;
    const auto res = quicksand(o);
    const char* walls = frictionless ? "frictionless walls" : "grain-wall friction 0.5";
    ASSERT_GT(res.onset_r, 0.0) << walls;
    ASSERT_GT(res.collapse_r, 0.0) << walls;
    EXPECT_GT(res.onset_r, 0.95) << walls
                                 << ": the top layer cannot open while the effective stress is positive";
    if (frictionless) {
      EXPECT_NEAR(res.onset_r, 1.0, 0.10) << walls;
      EXPECT_NEAR(res.collapse_r, 1.0, 0.10) << walls;
      continue;
    }
    // the wall's downward pull on the bed (per W') at the last hold before the top layer opened
    double wall_support = 0;
    for (const auto& s : res.samples)
      if (s.r < res.onset_r) wall_support = -s.sides;
    std::printf("cylinder, wall friction 0.5: onset r = %.3f, wall support %.3f W' before it\n", res.onset_r,
                wall_support);
    EXPECT_GT(wall_support, 0.0);
    EXPECT_NEAR(res.onset_r - 1.0, wall_support, o.r_step) << "the excess over i_c is the wall's support";
  }
}
