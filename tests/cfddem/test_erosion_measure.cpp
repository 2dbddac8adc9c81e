// The numerical EFA's erosion measurement (cfddem/erosion_measure.hpp): the eroded-grain rule, the
// rate fit with its resolution and Poisson uncertainty, and the clipped box porosity, against
// hand-worked values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "erosim/cfddem/erosion_measure.hpp"

using erosim::cfddem::box_porosity;
using erosim::cfddem::ErodedLedger;
using erosim::cfddem::ErosionRule;
using erosim::cfddem::ErosionSample;
using erosim::cfddem::fit_erosion_rate;
using erosim::dem::Particles;
using erosim::dem::Vec3;

namespace {
const double pi = std::numbers::pi;
double ball(double r) {
  return 4.0 / 3.0 * pi * r * r * r;
}
/// A sample of four 2 mm grains in the box [0, 0.01]^2 x [-0.01, 0] and one grain outside it.
Particles four_grains() {
  Particles p;
  for (int k = 0; k < 4; ++k) p.add({0.002 + 0.002 * k, 0.005, -0.001}, 0.001, 2650, 0);
  p.add({0.05, 0.005, 0.01}, 0.001, 2650, 0);  // a feed grain, not of the sample
  return p;
}
}  // namespace

TEST(ErodedLedger, CountsOnlyTheSampleAndEachGrainOnce) {
  Particles p = four_grains();
  ErodedLedger ledger(p, {0, 0, -0.01}, {0.01, 0.01, 0}, 0.0, ErosionRule{1.0, 1.0});
  EXPECT_EQ(ledger.sample_grains(), 4u);
  EXPECT_EQ(ledger.update(p), 0u);
  // lifted by 1.5 D above the surface: eroded; then it falls back and stays counted
  p.x[0].z = 0.003;
  EXPECT_EQ(ledger.update(p), 1u);
  p.x[0].z = -0.001;
  EXPECT_EQ(ledger.update(p), 0u);
  EXPECT_EQ(ledger.eroded_grains(), 1u);
  // lifted by only 0.9 D: not eroded
  p.x[1].z = 0.0018;
  EXPECT_EQ(ledger.update(p), 0u);
  // carried 1.5 D beyond the downstream edge along the floor
  p.x[2].x = 0.013;
  EXPECT_EQ(ledger.update(p), 1u);
  // the feed grain flies off: not of the sample, never counted
  p.x[4].z = 0.04;
  EXPECT_EQ(ledger.update(p), 0u);
  EXPECT_EQ(ledger.eroded_grains(), 2u);
  EXPECT_NEAR(ledger.eroded_volume(), 2 * ball(0.001), 1e-18);
  EXPECT_NEAR(ledger.eroded_mass(2650), 2650 * 2 * ball(0.001), 1e-15);
}

TEST(ErodedLedger, AGrainGoneFromTheSimulationLeftThroughTheOutlet) {
  Particles p = four_grains();
  ErodedLedger ledger(p, {0, 0, -0.01}, {0.01, 0.01, 0}, 0.0, ErosionRule{});
  std::vector<char> keep{1, 1, 0, 1, 1};  // grain 2 removed by the engine
  p.compact(keep);
  EXPECT_EQ(ledger.update(p), 1u);
  EXPECT_TRUE(ledger.is_eroded(2));
  EXPECT_FALSE(ledger.in_sample(2));
  EXPECT_TRUE(ledger.in_sample(3));
}

TEST(ErosionRate, SlopeOfTheEroddedDepthInMillimetresPerHour) {
  // Steady erosion of one grain of volume Vg every 0.1 s after a 0.2 s start-up: the depth rate is
  // Vg / ((1 - n) A) per 0.1 s.
  const double vg = 1e-9, n = 0.4, area = 1e-3;
  std::vector<ErosionSample> h;
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.1 * k;
    const std::size_t grains = k < 2 ? 0 : static_cast<std::size_t>(k - 2);
    h.push_back({t, grains, vg * static_cast<double>(grains)});
  }
  const auto r = fit_erosion_rate(h, 0.2, n, area, vg, 1.0);
  const double expected = vg / ((1 - n) * area) / 0.1 * 1e3 * 3600;  // mm/hr
  EXPECT_NEAR(r.rate_mm_per_hr, expected, 1e-9 * expected);
  EXPECT_EQ(r.grains_in_window, 8u);
  EXPECT_NEAR(r.window_s, 0.8, 1e-12);
  // one grain over the 0.8 s window
  EXPECT_NEAR(r.resolution_mm_per_hr, vg / ((1 - n) * area) / 0.8 * 1e3 * 3600, 1e-9 * expected);
  EXPECT_NEAR(r.uncertainty_mm_per_hr, expected / std::sqrt(8.0), 1e-9 * expected);
  EXPECT_FALSE(r.below_resolution);
}

TEST(ErosionRate, NoGrainInTheWindowIsBelowTheResolutionNotZeroErosion) {
  const double vg = 1e-9, n = 0.4, area = 1e-3;
  // two grains left during the start-up, none afterwards
  std::vector<ErosionSample> h{{0.0, 0, 0}, {0.1, 2, 2 * vg}, {0.5, 2, 2 * vg}, {1.0, 2, 2 * vg}};
  const auto r = fit_erosion_rate(h, 0.2, n, area, vg, 1.0);
  EXPECT_TRUE(r.below_resolution);
  EXPECT_EQ(r.rate_mm_per_hr, 0.0);
  const double one = vg / ((1 - n) * area) / 0.5 * 1e3 * 3600;
  EXPECT_NEAR(r.resolution_mm_per_hr, one, 1e-9 * one);
  EXPECT_NEAR(r.upper_bound_mm_per_hr, 1.84 * one, 1e-9 * one);  // Gehrels (1986), 84 % upper limit of 0
}

TEST(ErosionRate, FewerThanTwoSamplesInTheWindowGiveNoRate) {
  std::vector<ErosionSample> h{{0.0, 0, 0}, {1.0, 3, 3e-9}};
  const auto r = fit_erosion_rate(h, 0.5, 0.4, 1e-3, 1e-9, 1.0);
  EXPECT_EQ(r.window_s, 0.0);
  EXPECT_EQ(r.rate_mm_per_hr, 0.0);
}

TEST(ErosionRate, TheWindowEndsWhereTheSurfaceHasRecededByTheDepthLimit) {
  // one grain per 0.1 s from t = 0; depth per grain d1 = Vg / ((1 - n) A); limit 3.5 d1: the
  // window ends at the 4th grain (t = 0.4 s), the first sample past the limit
  const double vg = 1e-9, n = 0.4, area = 1e-3, d1 = vg / ((1 - n) * area);
  std::vector<ErosionSample> h;
  for (int k = 0; k <= 10; ++k) h.push_back({0.1 * k, static_cast<std::size_t>(k), vg * k});
  auto r = fit_erosion_rate(h, 0.15, n, area, vg, 3.5 * d1);
  EXPECT_TRUE(r.receded);
  EXPECT_FALSE(r.receded_in_startup);
  EXPECT_NEAR(r.window_start_s, 0.2, 1e-12);
  EXPECT_NEAR(r.window_end_s, 0.4, 1e-12);
  EXPECT_NEAR(r.rate_mm_per_hr, d1 / 0.1 * 3.6e6, 1e-9 * d1 / 0.1 * 3.6e6);
  // the limit passed during the start-up: the window is [0, 0.2 s]
  r = fit_erosion_rate(h, 0.5, n, area, vg, 1.5 * d1);
  EXPECT_TRUE(r.receded_in_startup);
  EXPECT_NEAR(r.window_start_s, 0.0, 1e-12);
  EXPECT_NEAR(r.window_end_s, 0.2, 1e-12);
  EXPECT_EQ(r.grains_in_window, 2u);
  EXPECT_NEAR(r.rate_mm_per_hr, d1 / 0.1 * 3.6e6, 1e-9 * d1 / 0.1 * 3.6e6);
}

TEST(ErosionRate, TheRunMeanIsTheMassLossOverTheRunTime) {
  // an armouring sample: 6 grains in the first 0.2 s, then 1 more by 1 s
  const double vg = 1e-9, n = 0.4, area = 1e-3, d1 = vg / ((1 - n) * area);
  std::vector<ErosionSample> h{
      {0.0, 0, 0}, {0.1, 4, 4 * vg}, {0.2, 6, 6 * vg}, {0.6, 6, 6 * vg}, {1.0, 7, 7 * vg}};
  auto r = erosim::cfddem::mean_erosion_rate(h, n, area, vg, 1.0);
  EXPECT_NEAR(r.rate_mm_per_hr, 7 * d1 / 1.0 * 3.6e6, 1e-9 * 7 * d1 * 3.6e6);
  EXPECT_EQ(r.grains_in_window, 7u);
  EXPECT_NEAR(r.uncertainty_mm_per_hr, r.rate_mm_per_hr / std::sqrt(7.0), 1e-12 * r.rate_mm_per_hr);
  EXPECT_NEAR(r.resolution_mm_per_hr, d1 * 3.6e6, 1e-9 * d1 * 3.6e6);
  // past the depth limit of 5 grains at t = 0.2 s: the mean over [0, 0.2 s]
  r = erosim::cfddem::mean_erosion_rate(h, n, area, vg, 5 * d1);
  EXPECT_TRUE(r.receded);
  EXPECT_NEAR(r.window_end_s, 0.2, 1e-12);
  EXPECT_NEAR(r.rate_mm_per_hr, 6 * d1 / 0.2 * 3.6e6, 1e-9 * 6 * d1 / 0.2 * 3.6e6);
  // nothing eroded: below the resolution, with the 1.84-grain bound
  std::vector<ErosionSample> none{{0.0, 0, 0}, {0.5, 0, 0}, {2.0, 0, 0}};
  r = erosim::cfddem::mean_erosion_rate(none, n, area, vg, 1.0);
  EXPECT_TRUE(r.below_resolution);
  EXPECT_NEAR(r.upper_bound_mm_per_hr, 1.84 * d1 / 2.0 * 3.6e6, 1e-9 * d1 * 3.6e6);
}

TEST(BoxPorosity, SpheresCutByTheTopFaceCountOnlyTheirPartInside) {
  // one sphere of radius r centred on the top face: half of it is inside
  Particles p;
  const double r = 0.002;
  p.add({0.005, 0.005, 0.0}, r, 2650, 0);
  const double box = 0.01 * 0.01 * 0.01;
  EXPECT_NEAR(box_porosity(p, {0, 0, -0.01}, {0.01, 0.01, 0}), 1 - 0.5 * ball(r) / box, 1e-12);
  // wholly inside
  p.x[0].z = -0.005;
  EXPECT_NEAR(box_porosity(p, {0, 0, -0.01}, {0.01, 0.01, 0}), 1 - ball(r) / box, 1e-12);
  // a cap of height h = r/2 inside: pi h^2 (3 r - h) / 3
  p.x[0].z = 0.001;
  const double h = 0.001;
  EXPECT_NEAR(box_porosity(p, {0, 0, -0.01}, {0.01, 0.01, 0}), 1 - pi * h * h * (3 * r - h) / 3 / box, 1e-12);
}

TEST(DepartureTracker, KeepsTheTrackBeforeAndAfterTheFirstDepartures) {
  using erosim::cfddem::DepartureTracker;
  Particles p;
  p.add({0, 0, 0}, 0.001, 2650, 0);
  p.add({0.01, 0, 0}, 0.001, 2650, 0);
  p.add({0.02, 0, 0}, 0.001, 2650, 0);  // not watched
  DepartureTracker tr({0, 1}, 1, 0.1, 3, 2);
  const std::vector<Vec3> drag(3, Vec3{1e-4, 0, 0}), force(3, Vec3{2e-4, 0, 5e-5});
  for (int s = 0; s < 10; ++s) {
    const double t = 0.001 * s;
    // grain 0 starts at 0.2 m/s at step 5, grain 2 (not watched) always fast, grain 1 at step 6
    p.v[0].x = s >= 5 ? 0.2 : 0.0;
    p.v[1].x = s >= 6 ? 0.2 : 0.0;
    p.v[2].x = 1.0;
    for (auto& x : p.x) x.x += 1e-4;
    tr.step(t, p, drag, force);
  }
  ASSERT_EQ(tr.tracks().size(), 1u);  // at most one track asked for: grain 1 is not kept
  const auto& k = tr.tracks()[0];
  EXPECT_EQ(k.id, 0);
  EXPECT_NEAR(k.departure_time, 0.005, 1e-12);
  EXPECT_EQ(k.drag_at_departure.x, 1e-4);
  EXPECT_EQ(k.force_at_departure.z, 5e-5);
  // 3 positions up to and including the departure step, then 2 after it
  ASSERT_EQ(k.t.size(), 5u);
  EXPECT_NEAR(k.t.front(), 0.003, 1e-12);
  EXPECT_NEAR(k.t.back(), 0.007, 1e-12);
  for (std::size_t j = 1; j < k.t.size(); ++j) EXPECT_GT(k.x[j], k.x[j - 1]);
}
