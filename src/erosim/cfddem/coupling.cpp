#include "erosim/cfddem/coupling.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "erosim/core/error.hpp"

namespace erosim::cfddem {

MomentumSource momentum_source(const mesh::Mesh& m, const CouplingWeights& w, const std::vector<double>& beta,
                               const std::vector<Vec3>& force_to_fluid, const std::vector<Vec3>& u) {
  if (beta.size() != w.particles() || force_to_fluid.size() != w.particles())
    throw std::invalid_argument("momentum_source: beta/force sizes differ from the particles");
  if (u.size() != static_cast<std::size_t>(m.n_cells()))
    throw std::invalid_argument("momentum_source: velocity field size differs from the cells");
  MomentumSource s;
  s.implicit_coefficient.assign(m.n_cells(), 0.0);
  std::vector<Vec3> force_sum(m.n_cells());
  // Accumulate the per-cell sums first and divide by V_c once, so sum_c V_c S_c reproduces
  // -sum_i F_i with only the round-off of the additions.
  for (std::size_t i = 0; i < w.particles(); ++i) {
    for (std::uint32_t k = w.offset[i]; k < w.offset[i + 1]; ++k) {
      const label c = w.cell[k];
      s.implicit_coefficient[c] += w.weight[k] * beta[i];
      force_sum[c] += w.weight[k] * force_to_fluid[i];
    }
  }
  s.explicit_part.resize(m.n_cells());
  for (label c = 0; c < m.n_cells(); ++c) {
    const double v = m.cell_volumes()[c];
    s.implicit_coefficient[c] /= v;
    // E_c = K_c u_c - sum F / V_c: the implicit part -K_c u_c cancels at the velocity the forces
    // were evaluated with and only acts on the change of u_c during the fluid solve.
    s.explicit_part[c] = s.implicit_coefficient[c] * u[c] - force_sum[c] / v;
  }
  return s;
}

Vec3 total_source(const mesh::Mesh& m, const MomentumSource& s, const std::vector<Vec3>& u) {
  Vec3 t;
  for (label c = 0; c < m.n_cells(); ++c)
    t += m.cell_volumes()[c] * (s.explicit_part[c] - s.implicit_coefficient[c] * u[c]);
  return t;
}

int coupling_substeps(double fluid_dt, double dem_dt, const std::string& key) {
  if (!(fluid_dt > 0) || !(dem_dt > 0))
    throw core::InputError({.key = key},
                           fmt::format("fluid step {:.6g} s, DEM step {:.6g} s", fluid_dt, dem_dt),
                           "both time steps > 0");
  const double ratio = fluid_dt / dem_dt;
  if (ratio < 1 - 1e-9)
    throw core::InputError(
        {.key = key}, fmt::format("DEM step {:.6g} s longer than the fluid step {:.6g} s", dem_dt, fluid_dt),
        "a DEM step that divides the fluid step (N >= 1 DEM steps per fluid step)");
  const double n = std::round(ratio);
  if (std::abs(ratio - n) > 1e-9 * ratio) {
    const double lo = std::floor(ratio), hi = std::ceil(ratio);
    throw core::InputError(
        {.key = key},
        fmt::format("fluid step / DEM step = {:.6g} s / {:.6g} s = {:.6g}", fluid_dt, dem_dt, ratio),
        "a whole number of DEM steps per fluid step",
        fmt::format("use a DEM step of {:.6g} s ({} steps) or {:.6g} s ({} steps)", fluid_dt / hi,
                    static_cast<long>(hi), fluid_dt / lo, static_cast<long>(lo)));
  }
  if (n > 2e9)
    throw core::InputError({.key = key}, fmt::format("{:.6g} DEM steps per fluid step", n), "< 2e9");
  return static_cast<int>(n);
}

const char* phase_name(CouplingPhase p) {
  switch (p) {
    case CouplingPhase::fluid:
      return "fluid";
    case CouplingPhase::forces:
      return "forces";
    case CouplingPhase::dem:
      return "dem";
    case CouplingPhase::void_fraction:
      return "void_fraction";
    case CouplingPhase::source:
      return "source";
    case CouplingPhase::count:
      break;
  }
  return "?";
}

double CouplingTimers::total() const {
  double t = 0;
  for (double s : seconds) t += s;
  return t;
}

std::string CouplingTimers::profile() const {
  const double t = total();
  std::string out;
  for (int k = 0; k < static_cast<int>(CouplingPhase::count); ++k) {
    if (!out.empty()) out += ", ";
    out += fmt::format("{} {:.3g} s ({:.0f} %)", phase_name(static_cast<CouplingPhase>(k)), seconds[k],
                       t > 0 ? 100.0 * seconds[k] / t : 0.0);
  }
  return out;
}

}  // namespace erosim::cfddem
