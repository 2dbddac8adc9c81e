#pragma once
// Measuring the erosion of a grain sample in a coupled run (the numerical EFA, SPEC §9; dissertation
// §4.2.3): which grains have left the sample, the eroded volume against time, and the erosion rate
// with its resolution and counting uncertainty.
//
// The rule (docs/guide/numerical-efa.md): a grain of the sample counts as eroded, once and for
// good, when
//   - its centre rises above the original surface (the floor, z = top of the sample box) by more
//     than `lift_diameters` of its own diameters, or
//   - its centre passes the sample's downstream edge by more than `downstream_diameters` diameters
//     (carried off along the floor), or its upstream edge likewise, or
//   - it left the DEM domain (out of the outlet: removed by the engine).
// A grain that settles back is still counted: in the EFA a grain lifted off the sample is carried
// away by the 0.3-6 m/s flow.
//
// The erosion rate: the eroded bulk depth z(t) = V_eroded(t) / ((1 - n) A), with n the sample's
// porosity and A its plan area, fitted by least squares over the steady window t >= t_start after
// the start-up transient: zdot = dz/dt (SPEC §9: zdot = eroded volume / ((1 - n) A t)).
//   - resolution: one mean grain over the window, V_g / ((1 - n) A T); a rate below it cannot be
//     told from zero by this run;
//   - counting uncertainty: the eroded grains are Poisson counts, sigma_N = sqrt(N), so
//     sigma_zdot = zdot / sqrt(N) (N grains eroded in the window);
//   - no grain in the window: zdot is below the resolution, reported as an upper bound of 1.84
//     grains over the window (the 84 % one-sided Poisson upper limit for a zero count, Gehrels 1986,
//     ApJ 303:336, Table 1, the 1-sigma equivalent), never as zero erosion.
#include <cstdint>
#include <vector>

#include "erosim/dem/particles.hpp"
#include "erosim/dem/vec3.hpp"

namespace erosim::cfddem {

struct ErosionRule {
  double lift_diameters = 1.0;        ///< above the original surface by more than this many diameters
  double downstream_diameters = 1.0;  ///< beyond the sample's edge along the flow (x) by this many
};

/// The grains of a sample and which of them have eroded.
class ErodedLedger {
 public:
  ErodedLedger() = default;
  /// The sample: every grain of `p` whose centre lies in the box [lo, hi]; `surface` is the height
  /// of the original surface (the floor) the lift is measured from.
  ErodedLedger(const dem::Particles& p, const dem::Vec3& lo, const dem::Vec3& hi, double surface,
               ErosionRule rule);

  /// Marks the grains that now meet the rule (or are gone from `p`); returns how many were newly eroded.
  std::size_t update(const dem::Particles& p);

  std::size_t sample_grains() const { return sample_count_; }
  std::size_t eroded_grains() const { return eroded_count_; }
  double eroded_volume() const { return eroded_volume_; }  ///< m^3 of solid
  double eroded_mass(double density) const { return density * eroded_volume_; }
  double sample_volume() const { return sample_volume_; }  ///< m^3 of solid
  double mean_grain_volume() const;                        ///< m^3
  /// Whether the grain with this id belongs to the sample and has not eroded.
  bool in_sample(std::int64_t id) const;
  bool is_eroded(std::int64_t id) const;

 private:
  dem::Vec3 lo_, hi_;
  double surface_ = 0;
  ErosionRule rule_;
  std::vector<signed char> state_;  ///< by id: -1 not in the sample, 0 in it, 1 eroded
  std::vector<double> volume_;      ///< by id
  std::size_t sample_count_ = 0, eroded_count_ = 0;
  double eroded_volume_ = 0, sample_volume_ = 0;
  std::vector<unsigned char> seen_;  ///< scratch: ids present in the last update
};

/// The eroded record of one run: time, eroded grains and eroded solid volume.
struct ErosionSample {
  double time_s = 0;
  std::size_t eroded_grains = 0;
  double eroded_volume_m3 = 0;
};

struct ErosionRate {
  double rate_mm_per_hr = 0;         ///< least-squares slope of the eroded depth over the window
  double uncertainty_mm_per_hr = 0;  ///< Poisson: rate / sqrt(N); with N = 0 the upper bound
  double resolution_mm_per_hr = 0;   ///< one mean grain over the window
  std::size_t grains_in_window = 0;  ///< N
  double window_s = 0;               ///< T
  bool below_resolution = false;     ///< N = 0: rate_mm_per_hr is 0 and the bound is upper_bound
  double upper_bound_mm_per_hr = 0;  ///< with N = 0: 1.84 grains over T
  double window_start_s = 0, window_end_s = 0;
  bool receded = false;             ///< the window ends where the eroded depth passed max_depth_m
  bool receded_in_startup = false;  ///< ... already before t_start: the window starts at 0
};

/// Fit of the erosion rate over the samples with time_s >= t_start (at least two of them; else the
/// window is empty and everything is zero), for a sample of porosity n and plan area A (m^2).
///
/// A stationary sample is an EFA sample only while its surface is about flush with the floor: the
/// EFA's piston keeps it there, while the simulated sample recedes as it erodes and the flow over
/// the pit shelters it. So the window also ends at the first sample where the eroded depth exceeds
/// `max_depth_m` (> 0; infinite: no limit). When that happens before t_start (fast erosion: the
/// surface receded during the start-up), the window is [0, that time] instead, flagged.
ErosionRate fit_erosion_rate(const std::vector<ErosionSample>& history, double t_start, double porosity,
                             double area_m2, double mean_grain_volume_m3, double max_depth_m);

/// The mean erosion rate of the run, the dissertation's (§4.2.3: "after running each step, the mass
/// loss is converted to mm/hour"): the eroded depth at the end over the run time, zdot =
/// V / ((1 - n) A T). A stationary sample armours - its loosest surface grains go first and the
/// rate decays - so the run mean, not a late window, is what an EFA step of that length measures.
/// The run ends early where the surface has receded by `max_depth_m` (see fit_erosion_rate).
/// Resolution, uncertainty and the below-resolution bound as for the fit, over [0, T].
ErosionRate mean_erosion_rate(const std::vector<ErosionSample>& history, double porosity, double area_m2,
                              double mean_grain_volume_m3, double max_depth_m);

/// Incipient motion (dissertation §4.3, Fig. 4-33): the first grains of a set (the sample's surface
/// layer) to depart, a grain departing when its streamwise velocity first exceeds `departure_speed`
/// (0.1 m/s, §4.3.1). Each step the tracker keeps the last `before` positions of every watched grain
/// (a ring buffer, no allocation), so a departing grain's track starts before its departure; after
/// it, `after` more positions are kept. The fluid force at departure is kept with it.
class DepartureTracker {
 public:
  struct Track {
    std::int64_t id = 0;
    double departure_time = 0;
    dem::Vec3 drag_at_departure, force_at_departure;  ///< N (drag; all fluid forces)
    double diameter = 0;
    std::vector<double> t, x, z;  ///< the track (s, m, m)
  };
  DepartureTracker() = default;
  DepartureTracker(std::vector<std::int64_t> ids, std::size_t max_tracks, double departure_speed, int before,
                   int after);
  /// One step: positions and velocities of `p`, the fluid forces by storage index.
  void step(double t, const dem::Particles& p, const std::vector<dem::Vec3>& drag,
            const std::vector<dem::Vec3>& force);
  /// The tracks of the departed grains, in order of departure (complete or cut by the end of the run).
  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  std::vector<std::int64_t> slot_;  ///< by id: its ring slot, -1 not watched
  std::vector<std::int64_t> ids_;
  std::vector<double> ring_t_, ring_x_, ring_z_;
  std::vector<int> fill_;       ///< positions in each ring so far
  std::vector<int> remaining_;  ///< by slot: after-departure positions still to record, -1 not departed
  std::vector<std::size_t> track_of_;  ///< by slot: its index in tracks_
  int head_ = 0, before_ = 0, after_ = 0;
  std::size_t max_tracks_ = 0;
  double speed_ = 0.1;
  std::vector<Track> tracks_;
};

/// Porosity of a box [lo, hi] filled with grains: 1 - (solid volume inside the box) / (box volume),
/// each sphere's volume clipped to the box by slicing along z (exact for the top and bottom faces,
/// the usual case of a sample flush with a floor; the sides count a grain by its centre).
double box_porosity(const dem::Particles& p, const dem::Vec3& lo, const dem::Vec3& hi);

}  // namespace erosim::cfddem
