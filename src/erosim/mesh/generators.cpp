#include "erosim/mesh/generators.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace erosim::mesh {

MeshControls MeshControls::from_section(const core::Section& m) {
  MeshControls c;
  if (auto v = m.maybe_double("first_cell_mm")) {
    if (!(*v > 0)) throw m.error("first_cell_mm", fmt::format("{}", *v), "a positive height in mm");
    c.first_cell_m = *v * 1e-3;
  } else {
    c.target_y_plus = m.get_positive_or("target_y_plus", 1.0);
  }
  c.growth = m.get_in_range_or("growth", 1.0, 2.0, 1.15);
  c.refinement = m.get_in_range_or("refinement", 0.25, 16.0, 1.0);
  c.wedge_angle_deg = m.get_in_range_or("wedge_angle_deg", 0.5, 10.0, 5.0);
  return c;
}

double estimate_friction_factor(double re, double rel_roughness) {
  if (re < 2300) return 64.0 / std::max(re, 1e-12);
  // Haaland (1983), explicit approximation of Colebrook-White within about 2 %.
  const double x = std::pow(rel_roughness / 3.7, 1.11) + 6.9 / re;
  const double inv = -1.8 * std::log10(x);
  return 1.0 / (inv * inv);
}

double estimate_friction_velocity(double velocity, double length, double nu, double ks) {
  const double f = estimate_friction_factor(std::abs(velocity) * length / nu, ks / length);
  return std::abs(velocity) * std::sqrt(f / 8.0);
}

double first_cell_height(const MeshControls& c, double velocity, double length, double nu, double ks) {
  if (c.first_cell_m) return *c.first_cell_m;
  const double ut = estimate_friction_velocity(velocity, length, nu, ks);
  return 2.0 * c.target_y_plus * nu / ut;
}

BlockMesh2D StructuredLayout::build(const std::vector<std::pair<std::string, PatchType>>& patches) const {
  const int rows = static_cast<int>(x.size()) - 1;
  const int cols = static_cast<int>(y.front().size()) - 1;
  if (rows < 1 || cols < 1 || static_cast<int>(y.size()) != rows + 1 || static_cast<int>(nx.size()) != rows ||
      static_cast<int>(ny.size()) != cols || static_cast<int>(gx.size()) != rows ||
      static_cast<int>(gy.size()) != cols)
    throw std::invalid_argument("StructuredLayout: inconsistent sizes");
  BlockMesh2D bm;
  for (const auto& [name, type] : patches) bm.add_patch(name, type);
  auto fluid = [&](int i, int j) { return i >= 0 && j >= 0 && i < rows && j < cols && !solid(i, j); };
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      if (!fluid(i, j)) continue;
      Block2D b;
      b.corners = {Point2{x[i], y[i][j]}, Point2{x[i + 1], y[i + 1][j]}, Point2{x[i + 1], y[i + 1][j + 1]},
                   Point2{x[i], y[i][j + 1]}};
      b.nx = nx[i], b.ny = ny[j], b.grading_x = gx[i], b.grading_y = gy[j];
      const int ni[4] = {i, i + 1, i, i - 1}, nj[4] = {j - 1, j, j + 1, j};
      for (int s = 0; s < 4; ++s) b.sides[s] = fluid(ni[s], nj[s]) ? std::string() : patch(i, j, s);
      bm.add_block(b);
    }
  return bm;
}

namespace {
int scaled(double n, double f, int min = 1) {
  return std::max(min, static_cast<int>(std::lround(n * f)));
}

// Expansion ratio in +direction for `n` cells over `len` with the cell `first` at the low end
// (at_low) or at the high end.
double grade(int n, double len, double first, bool at_low) {
  if (first <= 0 || first * n >= len) return 1.0;
  const double e = expansion_for_first_cell(n, len, first);
  return at_low ? e : 1.0 / e;
}

// Cells for a run of `len` graded from `first` at one end: growth at most `growth` per cell and
// the largest (last) cell at most `max_cell`.
int cells_for_graded_run(double len, double first, double growth, double max_cell, int min_cells) {
  int n = cells_for_first_cell(len, first, growth, min_cells);
  while (n < 100000 && first * n < len && first * expansion_for_first_cell(n, len, first) > max_cell) ++n;
  return n;
}

void require_less(const core::Section& g, const char* key_small, double small, const char* key_big,
                  double big, const char* what) {
  if (!(small < big))
    throw g.error(key_small, fmt::format("{} mm", small * 1e3),
                  fmt::format("less than {} ({} mm): {}", key_big, big * 1e3, what));
}
}  // namespace

PipeGeometry PipeGeometry::from_section(const core::Section& g) {
  PipeGeometry p;
  p.diameter = g.get_positive_or("diameter_mm", p.diameter * 1e3) * 1e-3;
  p.length = g.get_positive_or("length_mm", p.length * 1e3) * 1e-3;
  return p;
}

Mesh make_pipe_mesh(const PipeGeometry& g, const MeshControls& c, double first_cell, int radial_cells,
                    int axial_cells) {
  const double R = 0.5 * g.diameter;
  const int nr = radial_cells > 0
                     ? radial_cells
                     : std::max(scaled(20, c.refinement),
                                first_cell > 0 ? cells_for_first_cell(R, first_cell, c.growth) : 0);
  const int nx = axial_cells > 0 ? axial_cells : scaled(4.0 * g.length / g.diameter, c.refinement, 4);
  BlockMesh2D bm;
  bm.add_patch("inlet", PatchType::patch);
  bm.add_patch("outlet", PatchType::patch);
  bm.add_patch("soil", PatchType::wall);
  bm.add_patch("axis", PatchType::symmetry);
  bm.add_block(rect_block(0, g.length, 0, R, nx, nr, 1.0, grade(nr, R, first_cell, false),
                          {"axis", "outlet", "soil", "inlet"}));
  return bm.wedge(c.wedge_angle_deg * std::numbers::pi / 180.0);
}

ChannelGeometry ChannelGeometry::from_section(const core::Section& g) {
  ChannelGeometry ch;
  ch.height = g.get_positive_or("height_mm", ch.height * 1e3) * 1e-3;
  ch.length = g.get_positive_or("length_mm", ch.length * 1e3) * 1e-3;
  return ch;
}

Mesh make_channel_mesh(const ChannelGeometry& g, const MeshControls& c, double first_cell, int cross_cells,
                       int axial_cells) {
  const double h = 0.5 * g.height;
  const int nh = cross_cells > 0
                     ? std::max(1, cross_cells / 2)
                     : std::max(scaled(10, c.refinement),
                                first_cell > 0 ? cells_for_first_cell(h, first_cell, c.growth) : 0);
  const int nx = axial_cells > 0 ? axial_cells : scaled(4.0 * g.length / g.height, c.refinement, 4);
  BlockMesh2D bm;
  bm.add_patch("inlet", PatchType::patch);
  bm.add_patch("outlet", PatchType::patch);
  bm.add_patch("soil", PatchType::wall);
  bm.add_block(rect_block(0, g.length, 0, h, nx, nh, 1.0, grade(nh, h, first_cell, true),
                          {"soil", "outlet", "", "inlet"}));
  bm.add_block(rect_block(0, g.length, h, g.height, nx, nh, 1.0, grade(nh, h, first_cell, false),
                          {"", "outlet", "soil", "inlet"}));
  return bm.planar(std::min(g.height, g.length) / std::max(1, nh));
}

HetGeometry HetGeometry::from_section(const core::Section& g) {
  HetGeometry h;
  h.hole_diameter = g.get_positive_or("hole_diameter_mm", h.hole_diameter * 1e3) * 1e-3;
  h.specimen_diameter = g.get_positive_or("specimen_diameter_mm", h.specimen_diameter * 1e3) * 1e-3;
  h.specimen_length = g.get_positive_or("specimen_length_mm", h.specimen_length * 1e3) * 1e-3;
  h.chamber_length = g.get_positive_or("chamber_length_mm", h.chamber_length * 1e3) * 1e-3;
  require_less(g, "hole_diameter_mm", h.hole_diameter, "specimen_diameter_mm", h.specimen_diameter,
               "the hole must fit in the specimen");
  return h;
}

Mesh make_het_mesh(const HetGeometry& g, const MeshControls& c, double first_cell) {
  const double f = c.refinement;
  const double rh = 0.5 * g.hole_diameter, Rc = 0.5 * g.specimen_diameter, Ls = g.specimen_length,
               Lc = g.chamber_length;
  const double ax_first = rh / 20 / f;  // axial size at the hole entry and exit
  const int n_hole_r = std::max(scaled(16, f), cells_for_first_cell(rh, first_cell, c.growth));
  const int n_ch_r = std::max(scaled(30, f), cells_for_first_cell(Rc - rh, first_cell, c.growth));
  const int n_ax_ch = std::max(scaled(20, f), cells_for_first_cell(Lc, ax_first, c.growth));
  const int n_ax_hole =
      std::max(scaled(40, f), cells_for_first_cell(0.5 * Ls, ax_first, std::min(c.growth, 1.05)));
  StructuredLayout L;
  L.x = {-Lc, 0.0, 0.5 * Ls, Ls, Ls + Lc};
  L.y.assign(5, {0.0, rh, Rc});
  L.nx = {n_ax_ch, n_ax_hole, n_ax_hole, n_ax_ch};
  L.gx = {grade(n_ax_ch, Lc, ax_first, false), grade(n_ax_hole, 0.5 * Ls, ax_first, true),
          grade(n_ax_hole, 0.5 * Ls, ax_first, false), grade(n_ax_ch, Lc, ax_first, true)};
  L.ny = {n_hole_r, n_ch_r};
  L.gy = {grade(n_hole_r, rh, first_cell, false), grade(n_ch_r, Rc - rh, first_cell, true)};
  L.solid = [](int i, int j) { return j == 1 && (i == 1 || i == 2); };
  L.patch = [](int i, int j, int s) -> std::string {
    if (s == 0) return "axis";
    if (s == 3 && i == 0) return "inlet";
    if (s == 1 && i == 3) return "outlet";
    if (s == 2 && j == 1) return "chamber";
    if (s == 2 && j == 0) return "soil";  // hole wall (the block above is the specimen)
    return "specimen_ends";
  };
  const BlockMesh2D bm = L.build({{"inlet", PatchType::patch},
                                  {"outlet", PatchType::patch},
                                  {"soil", PatchType::wall},
                                  {"specimen_ends", PatchType::wall},
                                  {"chamber", PatchType::wall},
                                  {"axis", PatchType::symmetry}});
  return bm.wedge(c.wedge_angle_deg * std::numbers::pi / 180.0);
}

namespace {
/// Sorted distinct values of v (within tol).
std::vector<double> distinct(std::vector<double> v, double tol) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x > out.back() + tol) out.push_back(x);
  return out;
}
/// Piecewise-linear map through the node pairs (from[i] -> to[i]), from increasing.
double map_nodes(const std::vector<double>& from, const std::vector<double>& to, double x) {
  if (x <= from.front()) return to.front() + (x - from.front());
  if (x >= from.back()) return to.back() + (x - from.back());
  const auto it = std::upper_bound(from.begin(), from.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - from.begin()) - 1;
  const double w = (x - from[i]) / (from[i + 1] - from[i]);
  return to[i] + w * (to[i + 1] - to[i]);
}
}  // namespace

std::vector<Vec3> het_points_for_hole(const HetGeometry& g, const Mesh& original,
                                      const std::function<double(double)>& hole_radius) {
  const double rh = 0.5 * g.hole_diameter, Rc = 0.5 * g.specimen_diameter, Ls = g.specimen_length;
  const double tol = 1e-9 * Rc;
  // The radial nodes of the hole column (every row has the same ones: the layout's columns are
  // straight lines r = const) and its wall-cell height.
  std::vector<double> r_all;
  for (const Vec3& p : original.points())
    if (const double r = std::hypot(p.y, p.z); r <= rh + tol) r_all.push_back(r);
  const std::vector<double> nodes = distinct(r_all, tol);
  if (nodes.size() < 2 || std::abs(nodes.back() - rh) > 1e3 * tol)
    throw std::invalid_argument("het_points_for_hole: `original` is not the HET mesh of this geometry");
  const int n = static_cast<int>(nodes.size()) - 1;
  const double first = nodes[n] - nodes[n - 1];
  // New nodes per hole radius (cached: the rows share radii only at the ends, but the chambers do).
  auto graded = [&](double R) {
    std::vector<double> to(nodes.size());
    const double ratio = first * n >= R ? 1.0 : 1.0 / expansion_for_first_cell(n, R, first);
    const std::vector<double> t = graded_positions(n, ratio);
    for (std::size_t i = 0; i < to.size(); ++i) to[i] = t[i] * R;
    return to;
  };
  std::vector<Vec3> pts = original.points();
  double last_R = -1;
  std::vector<double> to;
  for (Vec3& p : pts) {
    const double r = std::hypot(p.y, p.z);
    const double R = hole_radius(std::clamp(p.x, 0.0, Ls));
    if (!std::isfinite(R) || !(R > 0) || !(R < Rc))
      throw std::invalid_argument(fmt::format(
          "het_points_for_hole: hole radius {} m at x = {} m (expected between 0 and {} m)", R, p.x, Rc));
    double rn;
    if (r <= rh + tol) {
      if (R != last_R) to = graded(R), last_R = R;
      rn = map_nodes(nodes, to, r);
    } else {
      rn = R + (r - rh) * (Rc - R) / (Rc - rh);  // chamber column (and the specimen faces)
    }
    if (r > 0) p.y *= rn / r, p.z *= rn / r;
  }
  return pts;
}

Mesh make_het_mesh(const HetGeometry& g, const MeshControls& c, double first_cell,
                   const std::function<double(double)>& hole_radius) {
  Mesh m = make_het_mesh(g, c, first_cell);
  m.move_points(het_points_for_hole(g, m, hole_radius));
  return m;
}

JetGeometry JetGeometry::from_section(const core::Section& g) {
  JetGeometry j;
  auto get = [&](const char* key, double& v) { v = g.get_positive_or(key, v * 1e3) * 1e-3; };
  get("nozzle_diameter_mm", j.nozzle_diameter);
  get("nozzle_height_mm", j.nozzle_height);
  get("supply_diameter_mm", j.supply_diameter);
  get("tank_diameter_mm", j.tank_diameter);
  get("tank_height_mm", j.tank_height);
  get("specimen_diameter_mm", j.specimen_diameter);
  get("nozzle_length_mm", j.nozzle_length);
  get("contraction_length_mm", j.contraction_length);
  get("wall_thickness_mm", j.wall_thickness);
  require_less(g, "nozzle_diameter_mm", j.nozzle_diameter, "supply_diameter_mm", j.supply_diameter,
               "the supply pipe narrows to the nozzle");
  require_less(g, "supply_diameter_mm", j.supply_diameter + 2 * j.wall_thickness, "specimen_diameter_mm",
               j.specimen_diameter, "the supply pipe (with its wall) must be narrower than the specimen");
  require_less(g, "specimen_diameter_mm", j.specimen_diameter, "tank_diameter_mm", j.tank_diameter,
               "the specimen must fit in the tank");
  const double top = j.nozzle_height + j.nozzle_length + j.contraction_length;
  if (!(top < j.tank_height))
    throw g.error("tank_height_mm", fmt::format("{} mm", j.tank_height * 1e3),
                  fmt::format("more than nozzle_height_mm + nozzle_length_mm + contraction_length_mm = {} mm",
                              top * 1e3));
  return j;
}

Mesh make_jet_mesh(const JetGeometry& g, const MeshControls& c, double first_cell) {
  const double f = c.refinement;
  const double ra = 0.5 * g.nozzle_diameter, rb = ra + g.wall_thickness, Rs = 0.5 * g.supply_diameter,
               Rso = Rs + g.wall_thickness, rs = 0.5 * g.specimen_diameter, R = 0.5 * g.tank_diameter;
  const double h = g.nozzle_height, x2 = h + g.nozzle_length, x3 = x2 + g.contraction_length,
               H = g.tank_height;
  const double a = std::min(0.003, h / 3);  // wall-graded layer over the specimen
  const int n0 = std::max(scaled(12, f), cells_for_first_cell(a, first_cell, c.growth));
  const double dx1 = g.nozzle_diameter / 14 / f;  // jet column cells (peer: 0.45 mm for d = 6.4 mm)
  const int n1 = std::max(4, static_cast<int>(std::ceil((h - a) / dx1)));
  const int n2 = std::max(4, static_cast<int>(std::ceil(g.nozzle_length / (g.nozzle_diameter / 10) * f)));
  const int n3 = std::max(4, static_cast<int>(std::ceil(g.contraction_length / 0.002 * f)));
  const int n4 = scaled(50, f, 4);
  const int m0 = scaled(16, f, 4), m1 = scaled(5, f, 2);
  const double dr1 = g.wall_thickness / m1;
  const int m2 = std::max(scaled(40, f), cells_for_first_cell(rs - rb, dr1 / f, std::min(c.growth, 1.04)));
  const int m3 = scaled(30, f, 4);
  StructuredLayout L;
  L.x = {0.0, a, h, x2, x3, H};
  const std::vector<double> narrow{0.0, ra, rb, rs, R}, wide{0.0, Rs, Rso, rs, R};
  L.y = {narrow, narrow, narrow, narrow, wide, wide};
  L.nx = {n0, n1, n2, n3, n4};
  L.gx = {grade(n0, a, first_cell, true), 1.0, 1.0, 1.0, grade(n4, H - x3, dx1 * 1.5, true)};
  L.ny = {m0, m1, m2, m3};
  L.gy = {1.0, 1.0, grade(m2, rs - rb, dr1 / f, true), grade(m3, R - rs, 1.5e-3 / f, true)};
  L.solid = [](int i, int j) { return j == 1 && i >= 2; };
  L.patch = [](int i, int j, int s) -> std::string {
    if (s == 0 && j == 0) return "axis";
    if (s == 3 && i == 0) return j <= 2 ? "soil" : "floor";
    if (s == 2 && j == 3) return "tank";
    if (s == 1 && i == 4) return j == 0 ? "inlet" : "outlet";
    return "nozzle";
  };
  const BlockMesh2D bm = L.build({{"inlet", PatchType::patch},
                                  {"outlet", PatchType::patch},
                                  {"soil", PatchType::wall},
                                  {"floor", PatchType::wall},
                                  {"nozzle", PatchType::wall},
                                  {"tank", PatchType::wall},
                                  {"axis", PatchType::symmetry}});
  return bm.wedge(c.wedge_angle_deg * std::numbers::pi / 180.0);
}

std::vector<Vec3> jet_points_for_soil(const JetGeometry& g, const Mesh& original,
                                      const std::function<double(double)>& soil_depth) {
  const double rs = 0.5 * g.specimen_diameter, h = g.nozzle_height, a = std::min(0.003, h / 3);
  const double tol = 1e-9 * rs;
  std::vector<Vec3> pts = original.points();
  for (Vec3& p : pts) {
    const double r = std::hypot(p.y, p.z);
    if (r >= rs - tol || p.x >= h) continue;
    const double d = soil_depth(r);
    if (!std::isfinite(d) || d < 0)
      throw std::invalid_argument(fmt::format("jet_points_for_soil: depth {} m at r = {} m", d, r));
    const double w = p.x <= a ? 1.0 : (h - p.x) / (h - a);
    p.x -= d * w;
  }
  return pts;
}

Mesh make_jet_mesh(const JetGeometry& g, const MeshControls& c, double first_cell,
                   const std::function<double(double)>& soil_depth) {
  Mesh m = make_jet_mesh(g, c, first_cell);
  m.move_points(jet_points_for_soil(g, m, soil_depth));
  return m;
}

EfaGeometry EfaGeometry::from_section(const core::Section& g) {
  EfaGeometry e;
  auto get = [&](const char* key, double& v) { v = g.get_positive_or(key, v * 1e3) * 1e-3; };
  get("channel_width_mm", e.channel_width);
  get("channel_height_mm", e.channel_height);
  get("channel_length_mm", e.channel_length);
  get("sample_diameter_mm", e.sample_diameter);
  e.sample_position = 2.0 / 3.0 * e.channel_length;
  get("sample_position_mm", e.sample_position);
  require_less(g, "sample_diameter_mm", e.sample_diameter, "channel_width_mm", e.channel_width,
               "the sample must fit across the channel bottom");
  // The 3D mesh squares the sample off with the channel width, so the sample centre keeps half
  // the width from both ends (the 2D section alone would need only the sample radius).
  const double r = 0.5 * e.channel_width;
  if (!(e.sample_position - r > 0 && e.sample_position + r < e.channel_length))
    throw g.error(
        "sample_position_mm", fmt::format("{} mm", e.sample_position * 1e3),
        fmt::format("between channel_width_mm / 2 = {} mm and channel_length_mm - {} mm = {} mm: the "
                    "sample holder must lie inside the channel",
                    r * 1e3, r * 1e3, (e.channel_length - r) * 1e3));
  return e;
}

Mesh make_efa2d_mesh(const EfaGeometry& g, const MeshControls& c, double first_cell) {
  const double f = c.refinement;
  const double H = g.channel_height, h = 0.5 * H, L = g.channel_length;
  const double x1 = g.sample_position - 0.5 * g.sample_diameter,
               x2 = g.sample_position + 0.5 * g.sample_diameter;
  const double ax = g.sample_diameter / 40 / f;  // axial cells over the sample (its edges are the peaks)
  const double ax_growth = std::min(c.growth, 1.05);
  const int nh = std::max(scaled(10, f), cells_for_first_cell(h, first_cell, c.growth));
  auto n_run = [&](double len) {  // up-/downstream runs: no cell longer than the plane channel's H/4
    return cells_for_graded_run(len, ax, ax_growth, 0.25 * H / f, 4);
  };
  const int n0 = n_run(x1), n1 = std::max(scaled(40, f), 4), n2 = n_run(L - x2);
  StructuredLayout S;
  S.x = {0.0, x1, x2, L};
  S.y.assign(4, {0.0, h, H});
  S.nx = {n0, n1, n2};
  S.gx = {grade(n0, x1, ax, false), 1.0, grade(n2, L - x2, ax, true)};
  S.ny = {nh, nh};
  S.gy = {grade(nh, h, first_cell, true), grade(nh, h, first_cell, false)};
  S.patch = [](int i, int, int s) -> std::string {
    if (s == 0) return i == 1 ? "soil" : "bottom";
    if (s == 2) return "top";
    return s == 3 ? "inlet" : "outlet";
  };
  const BlockMesh2D bm = S.build({{"inlet", PatchType::patch},
                                  {"outlet", PatchType::patch},
                                  {"soil", PatchType::wall},
                                  {"bottom", PatchType::wall},
                                  {"top", PatchType::wall}});
  return bm.planar(std::min(H, L) / std::max(1, nh));
}

Mesh make_efa3d_mesh(const EfaGeometry& g, const MeshControls& c, double first_cell) {
  const double f = c.refinement;
  const double W = g.channel_width, H = g.channel_height, L = g.channel_length, h = 0.5 * H;
  const double xc = g.sample_position, yc = 0.5 * W, R = 0.5 * g.sample_diameter;
  // O-grid in the plan: core square of half-side a, chord square (corners on the circle) of
  // half-side rc, outer square of half-side b = W/2 reaching both side walls.
  const double a = 0.5 * R, rc = R / std::sqrt(2.0), b = yc;
  const int nt = scaled(32, f, 4);  // cells along each quarter of the circle
  const double dt = 2 * rc / nt;    // their size on the chord
  const int n_ring = std::max(2, static_cast<int>(std::ceil((rc - a) / dt))),
            n_out = std::max(2, static_cast<int>(std::ceil((b - rc) / dt)));
  auto n_run = [&](double len) {
    return cells_for_graded_run(len, dt, std::min(c.growth, 1.05), 0.25 * H / f, 4);
  };
  const double x0 = xc - b, x1 = xc + b;
  const int nu = n_run(x0), nd = n_run(L - x1);
  BlockMesh2D bm;
  bm.add_patch("inlet", PatchType::patch);
  bm.add_patch("outlet", PatchType::patch);
  bm.add_patch("soil", PatchType::wall);
  bm.add_patch("bottom", PatchType::wall);
  bm.add_patch("top", PatchType::wall);
  bm.add_patch("sides", PatchType::wall);
  auto at = [&](double u, double v) { return Point2{xc + u, yc + v}; };
  auto quad = [&](Point2 p0, Point2 p1, Point2 p2, Point2 p3, int nx, int ny,
                  std::array<std::string, 4> sides) {
    Block2D blk;
    blk.corners = {p0, p1, p2, p3};
    blk.nx = nx, blk.ny = ny, blk.sides = std::move(sides);
    bm.add_block(blk);
  };
  quad(at(-a, -a), at(a, -a), at(a, a), at(-a, a), nt, nt, {});
  // The four sides of the O-grid, each a ring block (core to chord) and an outer block (chord to
  // the width's square): the +x side rotated by k x 90 deg; radial = block x, tangential = block y.
  const double rot[4][4] = {{1, 0, 0, 1}, {0, -1, 1, 0}, {-1, 0, 0, -1}, {0, 1, -1, 0}};
  for (int k = 0; k < 4; ++k) {
    auto P = [&](double u, double v) {
      return at(rot[k][0] * u + rot[k][1] * v, rot[k][2] * u + rot[k][3] * v);
    };
    quad(P(a, -a), P(rc, -rc), P(rc, rc), P(a, a), n_ring, nt, {});
    // The outer sides of the +y and -y blocks are the side walls; of +x and -x they join the runs.
    quad(P(rc, -rc), P(b, -b), P(b, b), P(rc, rc), n_out, nt, {"", k % 2 == 1 ? "sides" : "", "", ""});
  }
  bm.add_block(
      rect_block(0, x0, 0, W, nu, nt, grade(nu, x0, dt, false), 1.0, {"sides", "", "sides", "inlet"}));
  bm.add_block(
      rect_block(x1, L, 0, W, nd, nt, grade(nd, L - x1, dt, true), 1.0, {"sides", "outlet", "sides", ""}));
  // Height: graded towards the bottom and the top wall.
  const int nh = std::max(scaled(10, f), cells_for_first_cell(h, first_cell, c.growth));
  std::vector<double> z;
  for (double t : graded_positions(nh, grade(nh, h, first_cell, true))) z.push_back(t * h);
  for (double t : graded_positions(nh, grade(nh, h, first_cell, false)))
    if (t > 0) z.push_back(h + t * h);
  Mesh m = bm.extruded(
      z,
      [&](Point2 q) -> std::string {
        return std::max(std::abs(q.x - xc), std::abs(q.y - yc)) < rc ? "soil" : "bottom";
      },
      "top");
  // Bend the chord square onto the circle: along each ray from the centre the square radius
  // s = max(|u|, |v|) maps piecewise linearly, so that s = a and s = b stay and s = rc lands on R.
  std::vector<Vec3> pts = m.points();
  for (Vec3& p : pts) {
    const double u = p.x - xc, v = p.y - yc, s = std::max(std::abs(u), std::abs(v));
    if (s <= a || s >= b) continue;
    const double e = std::hypot(u, v) / s;  // Euclidean length along the ray per unit of s
    const double rho =
        s < rc ? a * e + (R - a * e) * (s - a) / (rc - a) : R + (b * e - R) * (s - rc) / (b - rc);
    const double scale = rho / (e * s);
    p.x = xc + u * scale, p.y = yc + v * scale;
  }
  m.move_points(std::move(pts));
  return m;
}

BetGeometry BetGeometry::from_section(const core::Section& g) {
  BetGeometry b;
  auto get = [&](const char* key, double& v) { v = g.get_positive_or(key, v * 1e3) * 1e-3; };
  get("borehole_diameter_mm", b.borehole_diameter);
  get("rod_inner_diameter_mm", b.rod_inner_diameter);
  get("rod_outer_diameter_mm", b.rod_outer_diameter);
  get("gap_mm", b.gap);
  get("depth_mm", b.depth);
  require_less(g, "rod_inner_diameter_mm", b.rod_inner_diameter, "rod_outer_diameter_mm",
               b.rod_outer_diameter, "the rod wall needs a thickness");
  require_less(g, "rod_outer_diameter_mm", b.rod_outer_diameter, "borehole_diameter_mm", b.borehole_diameter,
               "the rods must fit in the borehole with an annulus for the return flow");
  return b;
}

Mesh make_bet_mesh(const BetGeometry& g, const MeshControls& c, double first_cell) {
  const double f = c.refinement;
  const double ri = 0.5 * g.rod_inner_diameter, ro = 0.5 * g.rod_outer_diameter,
               Rb = 0.5 * g.borehole_diameter;
  const double rm = 0.5 * (ri + ro), ram = 0.5 * (ro + Rb), hg = 0.5 * g.gap, top = g.gap + g.depth;
  // The rods are steel, not soil: their walls only need to resolve the turning flow, so their
  // cells are no finer than a 50th of the rod wall (the soil side and bottom get first_cell).
  const double rod_first = std::max(first_cell, (ro - ri) / 50 / f);
  auto n_for = [&](double base, double len, double first, double growth) {
    return std::max(scaled(base, f, 2), cells_for_first_cell(len, first, growth));
  };
  // Radial columns: bore | under the rod wall (two, graded to its corners) | annulus (two,
  // graded to the rod and to the borehole side).
  const int m0 = n_for(16, ri, rod_first, c.growth), m1 = n_for(8, rm - ri, rod_first, c.growth),
            m2 = n_for(8, ro - rm, rod_first, c.growth), m3 = n_for(10, ram - ro, rod_first, c.growth),
            m4 = n_for(10, Rb - ram, first_cell, c.growth);
  // Axial rows: gap (two, graded to the bottom and to the rod tip) | rods up to the top, graded
  // from the tip more gently and no cell longer than half the annulus width (the side stress
  // decays over some 0.3 m, SPEC §5.4).
  const int n0 = n_for(15, hg, first_cell, c.growth), n1 = n_for(15, hg, rod_first, c.growth),
            n2 = std::max(scaled(2, f), cells_for_graded_run(g.depth, rod_first, std::min(c.growth, 1.05),
                                                             0.5 * (Rb - ro) / f, 2));
  StructuredLayout S;
  S.x = {0.0, hg, g.gap, top};
  S.y.assign(4, {0.0, ri, rm, ro, ram, Rb});
  S.nx = {n0, n1, n2};
  S.gx = {grade(n0, hg, first_cell, true), grade(n1, hg, rod_first, false),
          grade(n2, g.depth, rod_first, true)};
  S.ny = {m0, m1, m2, m3, m4};
  S.gy = {grade(m0, ri, rod_first, false), grade(m1, rm - ri, rod_first, true),
          grade(m2, ro - rm, rod_first, false), grade(m3, ram - ro, rod_first, true),
          grade(m4, Rb - ram, first_cell, false)};
  S.solid = [](int i, int j) { return i == 2 && (j == 1 || j == 2); };
  S.patch = [](int i, int j, int s) -> std::string {
    if (s == 0 && j == 0) return "axis";
    if (s == 3 && i == 0) return "soil";  // borehole bottom
    if (s == 2 && j == 4) return "soil";  // borehole side
    if (s == 1 && i == 2) return j == 0 ? "inlet" : "outlet";
    return "rods";
  };
  const BlockMesh2D bm = S.build({{"inlet", PatchType::patch},
                                  {"outlet", PatchType::patch},
                                  {"soil", PatchType::wall},
                                  {"rods", PatchType::wall},
                                  {"axis", PatchType::symmetry}});
  return bm.wedge(c.wedge_angle_deg * std::numbers::pi / 180.0);
}

namespace {
/// A section curve (x, r) sampled densely from a function and parametrised by its arc length.
class SampledCurve {
 public:
  /// A polyline as it is.
  explicit SampledCurve(std::vector<std::array<double, 2>> pts) : pts_(std::move(pts)) {
    if (pts_.size() < 2)
      throw std::invalid_argument("bet_points_for_soil: a corner polyline of fewer than 2 points");
    s_.assign(pts_.size(), 0.0);
    for (std::size_t k = 1; k < pts_.size(); ++k)
      s_[k] = s_[k - 1] + std::hypot(pts_[k][0] - pts_[k - 1][0], pts_[k][1] - pts_[k - 1][1]);
  }
  /// n + 1 samples of p(t), t in [0, 1].
  template <class F>
  SampledCurve(int n, F p) {
    pts_.reserve(static_cast<std::size_t>(n) + 1);
    s_.reserve(static_cast<std::size_t>(n) + 1);
    for (int k = 0; k <= n; ++k) {
      pts_.push_back(p(static_cast<double>(k) / n));
      s_.push_back(k ? s_.back() + std::hypot(pts_[k][0] - pts_[k - 1][0], pts_[k][1] - pts_[k - 1][1])
                     : 0.0);
    }
  }
  double length() const { return s_.back(); }
  /// The point at the fraction f of the arc length (0: start, 1: end).
  std::array<double, 2> at(double f) const {
    const double s = std::clamp(f, 0.0, 1.0) * s_.back();
    if (!(s_.back() > 0)) return pts_.front();
    const auto it = std::upper_bound(s_.begin(), s_.end(), s);
    if (it == s_.end()) return pts_.back();
    const std::size_t i = static_cast<std::size_t>(it - s_.begin()) - 1;
    const double w = s_[i + 1] > s_[i] ? (s - s_[i]) / (s_[i + 1] - s_[i]) : 0.0;
    return {pts_[i][0] + w * (pts_[i + 1][0] - pts_[i][0]), pts_[i][1] + w * (pts_[i + 1][1] - pts_[i][1])};
  }

 private:
  std::vector<std::array<double, 2>> pts_;
  std::vector<double> s_;
};
}  // namespace

std::vector<Vec3> bet_points_for_soil(const BetGeometry& g, const Mesh& original, const BetSoilShape& shape) {
  const double ro = 0.5 * g.rod_outer_diameter, Rb = 0.5 * g.borehole_diameter;
  const double ram = 0.5 * (ro + Rb), hg = 0.5 * g.gap, top = g.gap + g.depth;
  const double w = Rb - ram;             // corner block width (side column)
  const double aB = hg / 3, aS = w / 3;  // wall layers carried unchanged
  const double tol = 1e-9 * Rb;
  const double dc = shape.corner_depth, ec = shape.corner_enlargement;
  auto bad = [](const char* what, double v, const char* where, double at) {
    return std::invalid_argument(fmt::format(
        "bet_points_for_soil: {} {} m at {} = {} m (expected a finite value)", what, v, where, at));
  };
  if (!std::isfinite(dc)) throw bad("corner depth", dc, "the corner, r", Rb + ec);
  if (!std::isfinite(ec)) throw bad("corner enlargement", ec, "the corner, x", -dc);
  if (!(-dc < hg - aB) || !(Rb + ec > ram + aS))
    throw std::invalid_argument(
        fmt::format("bet_points_for_soil: the corner at (x, r) = ({}, {}) m is out of the corner block's "
                    "reach (x < {} m, "
                    "r > {} m)",
                    -dc, Rb + ec, hg - aB, ram + aS));
  auto depth = [&](double r) {
    const double d = shape.depth(r);
    if (!std::isfinite(d)) throw bad("bottom depth", d, "r", r);
    return d;
  };
  auto enlargement = [&](double x) {
    const double e = shape.enlargement(x);
    if (!std::isfinite(e)) throw bad("side enlargement", e, "x", x);
    return e;
  };
  // The corner block's soil: the bottom from r = ram to the corner, the side from the corner to
  // x = hg, each sampled finely (the profiles are piecewise linear between the loop's boundary
  // points; 2000 samples put the sampling error far below the volume correction's tolerance).
  const double rc = Rb + ec, xc = -dc;
  const bool polylines = !shape.corner_bottom.empty() || !shape.corner_side.empty();
  const SampledCurve bottom =
      polylines ? SampledCurve(shape.corner_bottom) : SampledCurve(2000, [&](double t) {
        const double r = ram + t * (rc - ram);
        return std::array<double, 2>{t < 1 ? -depth(r) : xc, r};
      });
  const SampledCurve side = polylines ? SampledCurve(shape.corner_side) : SampledCurve(2000, [&](double t) {
    const double x = xc + t * (hg - xc);
    return std::array<double, 2>{x, t > 0 ? Rb + enlargement(x) : rc};
  });
  const double d_ram = depth(ram), e_hg = enlargement(hg);
  // Where along the corner block's two arcs its boundary points go: the original fractions
  // ((r - ram) / w on the bottom, x / hg on the side), or, with a corner spacing, the same number
  // of points graded geometrically from that spacing at the corner (uniform if it is too coarse
  // for the count).
  std::vector<double> r_nodes, x_nodes;
  for (const Vec3& p : original.points()) {
    const double r = std::hypot(p.y, p.z);
    if (r >= ram - tol && r <= Rb + tol) r_nodes.push_back((r - ram) / w);
    if (p.x >= -tol && p.x <= hg + tol) x_nodes.push_back(p.x / hg);
  }
  r_nodes = distinct(std::move(r_nodes), 1e-12);
  x_nodes = distinct(std::move(x_nodes), 1e-12);
  std::vector<double> r_to = r_nodes, x_to = x_nodes;
  auto graded_from_corner = [&](std::size_t n_points, double length) {
    const int n = static_cast<int>(n_points) - 1;
    const double s = shape.corner_spacing;
    const double ratio = s * n >= length ? 1.0 : expansion_for_first_cell(n, length, s);
    return graded_positions(n, ratio);  // from the corner
  };
  if (shape.corner_spacing > 0 && r_nodes.size() >= 2 && x_nodes.size() >= 2) {
    const std::vector<double> tb = graded_from_corner(r_nodes.size(), bottom.length());
    for (std::size_t k = 0; k < r_to.size(); ++k) r_to[k] = 1 - tb[r_to.size() - 1 - k];
    x_to = graded_from_corner(x_nodes.size(), side.length());
  }
  auto wB = [&](double x) { return x <= aB ? 1.0 : std::max(0.0, (hg - x) / (hg - aB)); };
  auto wS = [&](double u) { return u <= aS ? 1.0 : std::max(0.0, (w - u) / (w - aS)); };

  std::vector<Vec3> pts = original.points();
  for (Vec3& p : pts) {
    const double r0 = std::hypot(p.y, p.z), x0 = p.x;
    double x = x0, r = r0;
    if (x0 <= hg + tol && r0 <= ram + tol) {
      // under the bore and the rods: the JET's construction (columns of constant r)
      x = x0 - depth(r0) * wB(x0);
    } else if (x0 >= hg - tol && r0 >= ram - tol && x0 <= top + tol) {
      // up the side: the HET's (rows of constant x)
      r = r0 + enlargement(x0) * wS(Rb - r0);
    } else if (x0 < hg && r0 > ram) {
      // the corner block: original distances from the side (u) and from the bottom (v)
      const double u = std::max(0.0, Rb - r0), v = std::max(0.0, x0);
      const auto B = bottom.at(map_nodes(r_nodes, r_to, (r0 - ram) / w));  // this column's bottom point
      const auto S = side.at(map_nodes(x_nodes, x_to, v / hg));            // this row's side point
      // Q_B: the column displaced with its bottom point (along the layer) and its top point (x = hg,
      // moved along r by the side's construction) above it
      const double wb = wB(v), top_dr = e_hg * wS(u);
      const double qbx = x0 + wb * B[0], qbr = r0 + wb * (B[1] - r0) + (1 - wb) * top_dr;
      // Q_S: the row displaced with its side point and its inner point (r = ram, moved along x by
      // the bottom's construction) inside it
      const double ws = wS(u), in_dx = -d_ram * wB(v);
      const double qsx = x0 + ws * (S[0] - x0) + (1 - ws) * in_dx, qsr = r0 + ws * (S[1] - Rb);
      const double A = std::pow(v * (1 - u / w), 2), Bq = std::pow(u * (1 - v / hg), 2);
      const double omega = A + Bq > 0 ? A / (A + Bq) : 0.5;
      x = (1 - omega) * qbx + omega * qsx;
      r = (1 - omega) * qbr + omega * qsr;
    }
    p.x = x;
    if (r0 > 0) p.y *= r / r0, p.z *= r / r0;
  }
  return pts;
}

Mesh make_bet_mesh(const BetGeometry& g, const MeshControls& c, double first_cell,
                   const BetSoilShape& shape) {
  Mesh m = make_bet_mesh(g, c, first_cell);
  m.move_points(bet_points_for_soil(g, m, shape));
  return m;
}

BetSoilFaces split_bet_soil(const Mesh& m) {
  const int p = m.find_patch("soil");
  if (p < 0) throw std::invalid_argument("split_bet_soil: the mesh has no `soil` patch");
  BetSoilFaces out;
  const Patch& soil = m.patches()[p];
  for (label f = soil.start; f < soil.end(); ++f) {
    const Vec3& S = m.face_areas()[f];
    const Vec3& C = m.face_centres()[f];
    const double rc = std::hypot(C.y, C.z);
    const double radial = rc > 0 ? (S.y * C.y + S.z * C.z) / rc : 0.0;
    (std::abs(S.x) > std::abs(radial) ? out.bottom : out.side).push_back(f);
  }
  return out;
}

}  // namespace erosim::mesh
