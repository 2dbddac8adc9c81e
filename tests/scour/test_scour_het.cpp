// The scour loop against the closed form of the hole erosion test (Bonelli & Brivois 2008): a hole
// of radius R under a constant pressure drop dp over the length L carries tau = R dp / (2 L); with
// zdot = k (tau - tau_c) the radius obeys dR/dt = (k dp / 2L)(R - R*), R* = 2 L tau_c / dp, so
//   R(t)/R0 = 1 + (1 - tau_c/tau0)(exp(t/t_er) - 1),  t_er = 2 L / (k dp),  tau0 = R0 dp / (2L).
// The analytic_het shear source gives exactly that stress on the HET mesh, so the only errors are
// the explicit (Euler) morphological step and the mesh: the step error is first order in dt, which
// the convergence test measures.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "erosim/geotech/erosion_function.hpp"
#include "erosim/scour/scour_loop.hpp"

using namespace erosim;

namespace {

constexpr double pi = std::numbers::pi;

struct HetCase {
  mesh::HetGeometry g;  // SPEC §5.3 defaults: hole 6 mm, specimen 101.6 x 116.4 mm
  mesh::MeshControls c;
  double tau0 = 20.0;                            // Pa at the start
  double k_mm_per_hr_per_pa = 1.0, tau_c = 5.0;  // the dissertation's medium erodibility (§3.3)
  HetCase() {
    c.refinement = 0.5;
    c.growth = 1.2;
  }
  double R0() const { return 0.5 * g.hole_diameter; }
  double dp() const { return 2 * g.specimen_length * tau0 / R0(); }
  double k() const { return geotech::mm_per_hr_to_m_per_s(k_mm_per_hr_per_pa); }  // m/s/Pa
  double t_er() const { return 2 * g.specimen_length / (k() * dp()); }
  double closed_form_R(double t) const {
    return R0() * (1 + (1 - tau_c / tau0) * (std::exp(t / t_er()) - 1));
  }
};

struct RunResult {
  double mean_diameter = 0, eroded = 0, rate_area = 0;
  long steps = 0;
  std::vector<mesh::Vec3> points;
};

/// Mean diameter from the eroded volume: pi R^2 L = pi R0^2 L + V (volume-equivalent mean).
double mean_diameter(const HetCase& h, double eroded) {
  return 2 * std::sqrt(h.R0() * h.R0() + eroded / (pi * h.g.specimen_length));
}

RunResult run_het(const HetCase& h, double fraction, double end,
                  const std::string& motion = "inverse_distance", double split_at = 0) {
  const geotech::LinearErosionFunction ef(h.k_mm_per_hr_per_pa, h.tau_c);
  scour::ScourSettings s;
  s.max_move_fraction = fraction;
  s.motion_model = motion;
  scour::AnalyticHetShearSource src(h.g, h.c, 0.3e-3, h.dp(), {"soil"});
  scour::ScourLoop loop(src, ef, s);
  loop.start();
  if (split_at > 0) {
    while (loop.time() < split_at) loop.step(split_at);
    // restart: a new source and loop from the checkpoint, as `--resume` does
    const std::string cp = loop.checkpoint({1.0, 2.0});
    scour::AnalyticHetShearSource src2(h.g, h.c, 0.3e-3, h.dp(), {"soil"});
    scour::ScourLoop loop2(src2, ef, s);
    const auto extra = loop2.restore(cp);
    EXPECT_EQ(extra, (std::vector<double>{1.0, 2.0}));
    while (loop2.time() < end) loop2.step(end);
    return {mean_diameter(h, loop2.eroded_volume()), loop2.eroded_volume(), loop2.rate_area_integral(),
            loop2.steps(), src2.mesh().points()};
  }
  if (split_at < 0)  // the same output time as the restarted run stops at
    while (loop.time() < -split_at) loop.step(-split_at);
  while (loop.time() < end) loop.step(end);
  return {mean_diameter(h, loop.eroded_volume()), loop.eroded_volume(), loop.rate_area_integral(),
          loop.steps(), src.mesh().points()};
}

}  // namespace

TEST(ScourHet, ClosedFormAndFirstOrderInTheStep) {
  omp_set_num_threads(1);  // small meshes: threads only spin on a shared machine
  // 6 mm -> 15 mm: R/R0 = 2.5 at t = t_er ln 3 (tau_c/tau0 = 1/4), the large deformation.
  const HetCase h;
  const double end = h.t_er() * std::log(3.0);
  const double D_exact = 2 * h.closed_form_R(end);
  ASSERT_NEAR(D_exact, 0.015, 1e-9);
  std::vector<double> err;
  for (double f : {0.4, 0.2, 0.1}) {
    const RunResult r = run_het(h, f, end);
    err.push_back(r.mean_diameter / D_exact - 1);
    // mass balance: the volume the boundary swept = the time integral of rate x area (issue: 1 %)
    EXPECT_NEAR(r.eroded / r.rate_area, 1.0, 0.01) << "fraction " << f;
    RecordProperty("fraction_" + std::to_string(f), std::to_string(r.mean_diameter * 1e3) + " mm, " +
                                                        std::to_string(r.steps) + " steps, mass balance " +
                                                        std::to_string(r.eroded / r.rate_area - 1));
  }
  // The explicit step lags the exponential growth: every error negative, halving the step halves it.
  for (double e : err) EXPECT_LT(e, 0.0);
  const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
  RecordProperty("exact_mm", std::to_string(D_exact * 1e3));
  RecordProperty("errors",
                 std::to_string(err[0]) + " " + std::to_string(err[1]) + " " + std::to_string(err[2]));
  RecordProperty("orders", std::to_string(p1) + " " + std::to_string(p2));
  EXPECT_NEAR(p1, 1.0, 0.25);
  EXPECT_NEAR(p2, 1.0, 0.25);
  // Richardson-extrapolated to dt -> 0 the diameter is the closed form within the mesh's
  // representation of the hole (exact for a uniformly moved cylinder): 0.2 %.
  const double extrapolated = 2 * err[2] - err[1];
  EXPECT_NEAR(extrapolated, 0.0, 2e-3);
  // The finest run within 1 % of the closed form.
  EXPECT_NEAR(err[2], 0.0, 0.01);
}

TEST(ScourHet, RestartGivesTheSameResult) {
  omp_set_num_threads(1);
  // Stop at a third of the run, restore into a new source and loop, continue: the points agree with
  // the uninterrupted run within the motion solver's tolerance (1e-8 relative, warm start lost).
  const HetCase h;
  const double end = 0.5 * h.t_er();
  const RunResult a = run_het(h, 0.4, end, "inverse_distance", -end / 3);
  const RunResult b = run_het(h, 0.4, end, "inverse_distance", end / 3);
  EXPECT_EQ(a.steps, b.steps);
  ASSERT_EQ(a.points.size(), b.points.size());
  double dmax = 0;
  for (std::size_t i = 0; i < a.points.size(); ++i) dmax = std::max(dmax, norm(a.points[i] - b.points[i]));
  EXPECT_LT(dmax, 1e-9);  // m: 1e-6 of the 1 mm displacement
  EXPECT_NEAR(a.mean_diameter, b.mean_diameter, 1e-9);
}

// The case checks a checkpoint file's header before the run (is_checkpoint) and restore() reads
// it: every version restore() reads must pass that check. ESCOUR02 (before the flow-solve counters)
// was read by restore() but refused by is_checkpoint, so `initial.checkpoint` of such a file
// failed as "not a scour checkpoint".
TEST(ScourCheckpoint, EveryVersionRestoreReadsIsRecognised) {
  const HetCase h;
  const geotech::LinearErosionFunction ef(h.k_mm_per_hr_per_pa, h.tau_c);
  scour::AnalyticHetShearSource src(h.g, h.c, 0.3e-3, h.dp(), {"soil"});
  scour::ScourLoop loop(src, ef, scour::ScourSettings{});
  loop.start();
  const std::string cp = loop.checkpoint({});
  EXPECT_TRUE(scour::ScourLoop::is_checkpoint(cp));
  for (const char* v : {"ESCOUR01", "ESCOUR02", "ESCOUR03"})
    EXPECT_TRUE(scour::ScourLoop::is_checkpoint(std::string(v) + "rest")) << v;
  for (const char* v : {"ESCOUR04", "ESCOUR0", "", "EDEM0001"})
    EXPECT_FALSE(scour::ScourLoop::is_checkpoint(v)) << v;
}
