#include "erosim/dem/sink.hpp"

#include <stdexcept>

namespace erosim::dem {

Sink::Sink(double level, int axis) : level_(level), axis_(axis) {
  if (axis < 0 || axis > 2) throw std::invalid_argument("sink axis must be 0, 1 or 2");
}

std::size_t Sink::apply(Simulation& sim) {
  const Particles& p = sim.particles();
  const std::size_t n = p.size();
  std::vector<char> keep(n, 1);
  std::size_t taken = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.x[i][axis_] < level_)) continue;
    keep[i] = 0;
    ++taken;
    ledger_.push_back({p.id[i], sim.time(), 2 * p.radius[i], p.mass[i], p.x[i]});
    mass_ += p.mass[i];
  }
  if (taken) sim.remove_particles(keep);
  return taken;
}

double Sink::mass_finer_than(double d, double t) const {
  double m = 0;
  for (const auto& r : ledger_)
    if (r.diameter <= d && r.time <= t) m += r.mass;
  return m;
}

}  // namespace erosim::dem
