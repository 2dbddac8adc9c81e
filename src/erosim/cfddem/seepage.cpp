#include "erosim/cfddem/seepage.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace erosim::cfddem {

double kozeny_carman_permeability(double d, double n) {
  return d * d * n * n * n / (180.0 * (1 - n) * (1 - n));
}

double ergun_pressure_gradient(double v, double d, double n, double rho, double mu) {
  const double n3 = n * n * n;
  return 150.0 * mu * (1 - n) * (1 - n) * v / (n3 * d * d) +
         1.75 * rho * (1 - n) * v * std::abs(v) / (n3 * d);
}

double sauter_diameter(const dem::Particles& p, double z_lo, double z_hi) {
  double s3 = 0, s2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i].z < z_lo || p.x[i].z > z_hi) continue;
    const double d = 2 * p.radius[i];
    s3 += d * d * d;
    s2 += d * d;
  }
  return s2 > 0 ? s3 / s2 : 0.0;
}

namespace {
/// Volume of the part of a sphere (centre height c, radius r) below the plane z = h.
double below(double c, double r, double h) {
  const double t = std::clamp(h - (c - r), 0.0, 2 * r);  // height of the cap below h
  return std::numbers::pi * t * t * (3 * r - t) / 3.0;
}
}  // namespace

double slice_porosity(const dem::Particles& p, double radius, double z_lo, double z_hi) {
  if (!(z_hi > z_lo) || !(radius > 0)) return 1.0;
  double vs = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    vs += below(p.x[i].z, p.radius[i], z_hi) - below(p.x[i].z, p.radius[i], z_lo);
  return 1.0 - vs / (std::numbers::pi * radius * radius * (z_hi - z_lo));
}

double patch_flow_rate(const cfd::IncompressibleFlow& flow, const std::string& patch) {
  const mesh::Mesh& m = flow.fv().mesh();
  const int k = m.find_patch(patch);
  if (k < 0) throw std::invalid_argument("patch_flow_rate: no patch " + patch);
  const auto& pt = m.patches()[static_cast<std::size_t>(k)];
  double q = 0;
  for (mesh::label f = pt.start; f < pt.end(); ++f) q += flow.phi[static_cast<std::size_t>(f)];
  return q;
}

LayerPressure::LayerPressure(const mesh::Mesh& m, int layers, double height)
    : layers_(layers), dz_(height / layers) {
  if (layers < 1 || !(height > 0)) throw std::invalid_argument("LayerPressure: layers >= 1 and height > 0");
  const auto n = static_cast<std::size_t>(m.n_cells());
  layer_of_.resize(n);
  volume_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const double z = m.cell_centres()[c].z;
    layer_of_[c] = std::clamp(static_cast<int>(std::floor(z / dz_)), 0, layers - 1);
    volume_[c] = m.cell_volumes()[c];
  }
}

std::vector<double> LayerPressure::layer_means(const std::vector<double>& p_cells) const {
  std::vector<double> sum(static_cast<std::size_t>(layers_), 0.0),
      vol(static_cast<std::size_t>(layers_), 0.0);
  for (std::size_t c = 0; c < layer_of_.size(); ++c) {
    sum[static_cast<std::size_t>(layer_of_[c])] += volume_[c] * p_cells[c];
    vol[static_cast<std::size_t>(layer_of_[c])] += volume_[c];
  }
  for (std::size_t k = 0; k < sum.size(); ++k) sum[k] = vol[k] > 0 ? sum[k] / vol[k] : 0.0;
  return sum;
}

std::vector<double> LayerPressure::centres() const {
  std::vector<double> z(static_cast<std::size_t>(layers_));
  for (int k = 0; k < layers_; ++k) z[static_cast<std::size_t>(k)] = (k + 0.5) * dz_;
  return z;
}

double LayerPressure::linear(const std::vector<double>& means, double z) const {
  const double s = z / dz_ - 0.5;  // in layer-centre units
  if (s <= 0) return means.front();
  if (s >= layers_ - 1) return means.back();
  const auto k = static_cast<std::size_t>(std::floor(s));
  const double a = s - static_cast<double>(k);
  return (1 - a) * means[k] + a * means[k + 1];
}

double LayerPressure::at(const std::vector<double>& means, double z) const {
  // the mean of z - dz/2 and z + dz/2: exact for a linear profile, and it cancels the odd-even
  // (checkerboard) mode of the collocated pressure, which alternates layer by layer
  return 0.5 * (linear(means, z - 0.5 * dz_) + linear(means, z + 0.5 * dz_));
}

}  // namespace erosim::cfddem
