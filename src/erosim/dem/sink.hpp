#pragma once
// A sink: grains whose centre has gone below a level are removed from the simulation and entered
// in a ledger (id, diameter, mass, time, position), so that a permeameter can count the mass that
// passed its screen (issue 14; dissertation §5.3.2: "normalized mass loss"). The ledger keeps mass
// conservation checkable: grains in the simulation + grains in the ledger = grains at the start.
#include <cstdint>
#include <vector>

#include "erosim/dem/simulation.hpp"

namespace erosim::dem {

struct SinkRecord {
  std::int64_t id = 0;
  double time = 0;      ///< s, simulation time when the sink took the grain
  double diameter = 0;  ///< m
  double mass = 0;      ///< kg
  Vec3 x;               ///< position when taken (m)
};

class Sink {
 public:
  /// Grains with centre z (or the coordinate along `axis`, 0..2) below `level` (m) are taken.
  explicit Sink(double level, int axis = 2);

  /// Remove the grains below the level from `sim` (between steps) and record them; returns how
  /// many were taken.
  std::size_t apply(Simulation& sim);

  double level() const { return level_; }
  const std::vector<SinkRecord>& ledger() const { return ledger_; }
  std::size_t count() const { return ledger_.size(); }
  /// Mass taken so far (kg).
  double mass() const { return mass_; }
  /// Mass taken of grains with diameter <= d (m), and at or before time t (s).
  double mass_finer_than(double d, double t) const;

 private:
  double level_;
  int axis_;
  double mass_ = 0;
  std::vector<SinkRecord> ledger_;
};

}  // namespace erosim::dem
