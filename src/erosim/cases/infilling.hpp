#pragma once
// The pieces of the `infilling` case type (dissertation §5.2; issue 15 part 3) that are tested on
// their own: the receding hydrograph and its integration. (Its mass ledger is the coupled cases'
// own, feed_setup.hpp.)
#include <vector>

#include "erosim/core/config.hpp"

namespace erosim::cases {

/// A receding hydrograph: velocities at strictly increasing times (s), piecewise linear between them.
struct RecedingHydrograph {
  std::vector<double> time_s, velocity_m_per_s;
};

/// The default of §5.2 (Fig. 5-37): "starts from 2 m/s and decreases to 0.5 m/s in 12 hours after the
/// peak flood velocity", taken as a linear recession sampled every 2 h (7 velocities).
RecedingHydrograph default_receding_hydrograph();

/// The [hydrograph] table: `time_h` (or time_s, time_min) and `velocity_m_per_s` arrays, or `file`, a
/// CSV with the unit in the column names (time_h|time_min|time_s, velocity_m_per_s). Absent: the
/// default. Times must increase strictly (an InputError naming the key, the first offending pair),
/// velocities > 0, at least two rows.
RecedingHydrograph read_receding_hydrograph(const core::Section& root);

/// The time the hydrograph spends at each of its nodes (s): half of each adjacent interval, so that
/// sum_i rate_i w_i is the trapezoid rule of a rate known at the nodes (exact for a rate linear in
/// time between them).
std::vector<double> node_durations(const std::vector<double>& time_s);

/// The cumulative mass (kg) at each node of the rate (kg/s) known at the nodes: the trapezoid rule,
/// 0 at the first node; its last value is sum_i rate_i node_durations_i.
std::vector<double> cumulative_mass(const std::vector<double>& time_s, const std::vector<double>& rate);

}  // namespace erosim::cases
