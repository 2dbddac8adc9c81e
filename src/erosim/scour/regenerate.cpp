#include "erosim/scour/regenerate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "erosim/mesh/quality.hpp"

namespace erosim::scour {

std::function<double(double)> profile_function(std::vector<std::array<double, 2>> sv,
                                               const std::string& what) {
  if (sv.size() < 2) throw std::invalid_argument(what + ": fewer than two boundary points");
  // The chain must be monotone in s (either direction): a profile that turns back is an overhang
  // that a function of s cannot describe.
  const bool up = sv.back()[0] > sv.front()[0];
  for (std::size_t i = 1; i < sv.size(); ++i)
    if ((sv[i][0] > sv[i - 1][0]) != up)
      throw std::invalid_argument(fmt::format(
          "{}: the boundary is not single-valued (turns back at {:.4g} mm)", what, sv[i][0] * 1e3));
  if (!up) std::reverse(sv.begin(), sv.end());
  auto data = std::make_shared<std::vector<std::array<double, 2>>>(std::move(sv));
  return [data](double s) {
    const auto& d = *data;
    if (s <= d.front()[0]) return d.front()[1];
    if (s >= d.back()[0]) return d.back()[1];
    const auto it = std::upper_bound(d.begin(), d.end(), s,
                                     [](double v, const std::array<double, 2>& p) { return v < p[0]; });
    const std::size_t i = static_cast<std::size_t>(it - d.begin()) - 1;
    const double w = (s - d[i][0]) / (d[i + 1][0] - d[i][0]);
    return d[i][1] + w * (d[i + 1][1] - d[i][1]);
  };
}

Regenerate jet_regenerator(const mesh::JetGeometry& g, const mesh::Mesh& original) {
  auto m0 = std::make_shared<mesh::Mesh>(original);
  return [g, m0](const SectionBoundary& b, double scale) {
    const double rs = 0.5 * g.specimen_diameter;
    std::vector<std::array<double, 2>> sv;
    sv.reserve(b.size());
    for (const auto& p : b) sv.push_back({p[1], std::max(0.0, -p[0])});
    const auto depth = profile_function(std::move(sv), "JET regeneration");
    return mesh::jet_points_for_soil(g, *m0, [&](double r) { return r >= rs ? 0.0 : scale * depth(r); });
  };
}

Regenerate het_regenerator(const mesh::HetGeometry& g, const mesh::Mesh& original) {
  auto m0 = std::make_shared<mesh::Mesh>(original);
  return [g, m0](const SectionBoundary& b, double scale) {
    const double rh = 0.5 * g.hole_diameter;
    std::vector<std::array<double, 2>> sv(b.begin(), b.end());
    const auto radius = profile_function(std::move(sv), "HET regeneration");
    return mesh::het_points_for_hole(g, *m0, [&](double x) { return rh + scale * (radius(x) - rh); });
  };
}

Regenerate bet_regenerator(const mesh::BetGeometry& g, const mesh::Mesh& original, double corner_spacing) {
  auto m0 = std::make_shared<mesh::Mesh>(original);
  // The original chain in the section, axis first: the bottom's points by radius (x = 0), then the
  // side's by height (r = Rb), the corner once.
  const double Rb = 0.5 * g.borehole_diameter, tol = 1e-9 * Rb;
  const int soil = original.find_patch("soil");
  if (soil < 0) throw std::invalid_argument("bet_regenerator: the mesh has no `soil` patch");
  std::vector<double> radii, heights;
  const auto& P = original.patches()[soil];
  for (mesh::label f = P.start; f < P.end(); ++f)
    for (mesh::label p : original.face(f)) {
      const mesh::Vec3& x = original.points()[p];
      const double r = std::hypot(x.y, x.z);
      if (std::abs(x.x) <= tol) radii.push_back(r);
      if (std::abs(r - Rb) <= tol && x.x > tol) heights.push_back(x.x);
    }
  auto distinct = [&](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    std::vector<double> out;
    for (double a : v)
      if (out.empty() || a > out.back() + tol) out.push_back(a);
    return out;
  };
  radii = distinct(std::move(radii));
  heights = distinct(std::move(heights));
  if (radii.size() < 2 || heights.empty() || std::abs(radii.back() - Rb) > tol)
    throw std::invalid_argument("bet_regenerator: `original` is not the BET mesh of this geometry");
  auto b0 = std::make_shared<SectionBoundary>();
  for (double r : radii) b0->push_back({0.0, r});
  for (double x : heights) b0->push_back({x, Rb});
  const double ram = 0.5 * (0.5 * g.rod_outer_diameter + Rb), hg = 0.5 * g.gap;  // the corner block
  return [g, m0, b0, Rb, ram, hg, corner_spacing](const SectionBoundary& b_in, double scale) {
    if (b_in.size() != b0->size())
      throw std::invalid_argument(
          fmt::format("BET regeneration: {} boundary points, the BET mesh has {}", b_in.size(), b0->size()));
    SectionBoundary b = b_in;
    if (b.front()[1] > b.back()[1]) std::reverse(b.begin(), b.end());  // axis first
    for (std::size_t k = 0; k < b.size(); ++k)
      for (int c = 0; c < 2; ++c) b[k][c] = (*b0)[k][c] + scale * (b[k][c] - (*b0)[k][c]);
    // the corner: the farthest point along the corner's diagonal (-x, +r) among the points of the
    // original corner block (bottom r > ram, side x < hg)
    std::size_t corner = b.size();
    for (std::size_t k = 1; k + 1 < b.size(); ++k) {
      const auto& o = (*b0)[k];
      if (!(o[1] > ram && o[0] < hg)) continue;
      if (corner == b.size() || b[k][1] - b[k][0] > b[corner][1] - b[corner][0]) corner = k;
    }
    if (corner == b.size())
      throw std::invalid_argument("BET regeneration: no corner between the bottom and the side");
    // The bottom as depth(r) out to the first point past r = ram and the side as enlargement(x)
    // down to the last point below x = hg (single-valued there); in between, the corner block's
    // soil as the polylines of the chain (any shape: a tooth at the corner may undercut).
    std::size_t ka = 0;
    while (ka < corner && b[ka][1] < ram) ++ka;
    std::size_t kd = b.size() - 1;
    while (kd > corner && b[kd][0] >= hg) --kd;
    if (ka == 0 || ka > corner || kd < corner || kd + 1 >= b.size())
      throw std::invalid_argument(
          "BET regeneration: the corner block's soil cannot be found on the boundary");
    auto crossing = [&](std::size_t k0, std::size_t k1, int c, double v) {
      const double w = (v - b[k0][c]) / (b[k1][c] - b[k0][c]);
      return std::array<double, 2>{b[k0][0] + w * (b[k1][0] - b[k0][0]),
                                   b[k0][1] + w * (b[k1][1] - b[k0][1])};
    };
    std::vector<std::array<double, 2>> bottom, side;
    for (std::size_t k = 0; k <= ka; ++k) bottom.push_back({b[k][1], -b[k][0]});
    for (std::size_t k = kd; k < b.size(); ++k) side.push_back({b[k][0], b[k][1] - Rb});
    mesh::BetSoilShape shape;
    shape.corner_depth = -b[corner][0];
    shape.corner_enlargement = b[corner][1] - Rb;
    shape.depth = profile_function(std::move(bottom), "BET regeneration (bottom)");
    shape.enlargement = profile_function(std::move(side), "BET regeneration (side)");
    shape.corner_bottom.push_back(crossing(ka - 1, ka, 1, ram));
    for (std::size_t k = ka; k <= corner; ++k) shape.corner_bottom.push_back(b[k]);
    for (std::size_t k = corner; k <= kd; ++k) shape.corner_side.push_back(b[k]);
    shape.corner_side.push_back(crossing(kd, kd + 1, 0, hg));
    shape.corner_spacing = corner_spacing;
    std::vector<mesh::Vec3> pts = mesh::bet_points_for_soil(g, *m0, shape);
    // A corner the construction cannot fan out (a tooth of soil left by a lagging corner point,
    // steep enough that the wall layers' offsets cross the boundary) gives folded cells: refuse
    // it like an overhang, so the loop redistributes the boundary instead of stopping.
    mesh::Mesh trial = *m0;
    trial.move_points(pts);
    if (const mesh::MeshQuality q = mesh::check_mesh(trial); !q.ok())
      throw std::invalid_argument(
          fmt::format("BET regeneration: the corner's cells fold (cell {} at ({:.4g}, {:.4g}) mm: {})",
                      q.bad_cells.front().cell, q.bad_cells.front().centre.x * 1e3,
                      std::hypot(q.bad_cells.front().centre.y, q.bad_cells.front().centre.z) * 1e3,
                      q.bad_cells.front().reason));
    return pts;
  };
}

}  // namespace erosim::scour
