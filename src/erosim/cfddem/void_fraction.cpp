#include "erosim/cfddem/void_fraction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "erosim/core/error.hpp"

namespace erosim::cfddem {

namespace {

constexpr double pi_v = 3.14159265358979323846;

// Bounding box of cell c from the points of its faces.
std::pair<Vec3, Vec3> cell_box(const mesh::Mesh& m, label c) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (label f : m.cell_faces(c))
    for (label p : m.face(f)) {
      const Vec3& x = m.points()[p];
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], x[k]);
        hi[k] = std::max(hi[k], x[k]);
      }
    }
  return {lo, hi};
}

// Index of the value v in the sorted line (within tol), or -1.
int find_line(const std::vector<double>& line, double v, double tol) {
  auto it = std::lower_bound(line.begin(), line.end(), v - tol);
  if (it == line.end() || std::abs(*it - v) > tol) return -1;
  return static_cast<int>(it - line.begin());
}

}  // namespace

CellLocator::CellLocator(const mesh::Mesh& m) : mesh_(&m) {
  if (m.n_cells() == 0) throw std::invalid_argument("CellLocator: empty mesh");
  lo_ = {1e300, 1e300, 1e300};
  hi_ = {-1e300, -1e300, -1e300};
  for (const Vec3& p : m.points())
    for (int k = 0; k < 3; ++k) {
      lo_[k] = std::min(lo_[k], p[k]);
      hi_[k] = std::max(hi_[k], p[k]);
    }
  const double h = std::cbrt(m.total_volume() / m.n_cells());
  tol_ = 1e-10 * h;
  structured_ = try_structured();
  build_bins();
}

bool CellLocator::try_structured() {
  const mesh::Mesh& m = *mesh_;
  const double tol = 1e-9 * std::max({hi_.x - lo_.x, hi_.y - lo_.y, hi_.z - lo_.z});
  for (int k = 0; k < 3; ++k) {
    std::vector<double> v;
    v.reserve(m.points().size());
    for (const Vec3& p : m.points()) v.push_back(p[k]);
    std::sort(v.begin(), v.end());
    std::vector<double> u;
    for (double x : v)
      if (u.empty() || x - u.back() > tol) u.push_back(x);
    lines_[k] = std::move(u);
  }
  const std::size_t nx = lines_[0].size(), ny = lines_[1].size(), nz = lines_[2].size();
  if (nx < 2 || ny < 2 || nz < 2) return false;
  if (static_cast<std::size_t>(m.n_points()) != nx * ny * nz) return false;
  const std::size_t ncx = nx - 1, ncy = ny - 1, ncz = nz - 1;
  if (static_cast<std::size_t>(m.n_cells()) != ncx * ncy * ncz) return false;
  ijk_cell_.assign(ncx * ncy * ncz, -1);
  for (label c = 0; c < m.n_cells(); ++c) {
    const auto [blo, bhi] = cell_box(m, c);
    std::array<int, 3> idx{};
    for (int k = 0; k < 3; ++k) {
      const int a = find_line(lines_[k], blo[k], tol), b = find_line(lines_[k], bhi[k], tol);
      if (a < 0 || b != a + 1) return false;
      idx[k] = a;
    }
    const double box_volume = (bhi.x - blo.x) * (bhi.y - blo.y) * (bhi.z - blo.z);
    if (std::abs(box_volume - m.cell_volumes()[c]) > 1e-9 * box_volume) return false;  // not a box
    label& slot = ijk_cell_[(static_cast<std::size_t>(idx[2]) * ncy + idx[1]) * ncx + idx[0]];
    if (slot >= 0) return false;
    slot = c;
  }
  cell_lo_.resize(static_cast<std::size_t>(m.n_cells()));
  cell_hi_.resize(static_cast<std::size_t>(m.n_cells()));
  for (label c = 0; c < m.n_cells(); ++c)
    std::tie(cell_lo_[static_cast<std::size_t>(c)], cell_hi_[static_cast<std::size_t>(c)]) = cell_box(m, c);
  return true;
}

std::array<int, 3> CellLocator::bin_of(const Vec3& x) const {
  std::array<int, 3> b{};
  for (int k = 0; k < 3; ++k)
    b[k] = std::clamp(static_cast<int>(std::floor((x[k] - lo_[k]) / bin_size_[k])), 0, nb_[k] - 1);
  return b;
}

void CellLocator::build_bins() {
  const mesh::Mesh& m = *mesh_;
  const double h = std::cbrt(m.total_volume() / m.n_cells());
  for (int k = 0; k < 3; ++k) {
    const double ext = std::max(hi_[k] - lo_[k], 1e-300);
    nb_[k] = std::clamp(static_cast<int>(std::round(ext / h)), 1, 256);
    bin_size_[k] = ext / nb_[k];
  }
  const std::size_t nbins = static_cast<std::size_t>(nb_[0]) * nb_[1] * nb_[2];
  const auto flat = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * nb_[1] + j) * nb_[0] + i;
  };
  std::vector<std::array<int, 3>> blo(m.n_cells()), bhi(m.n_cells());
  box_start_.assign(nbins + 1, 0);
  centre_start_.assign(nbins + 1, 0);
  for (label c = 0; c < m.n_cells(); ++c) {
    const auto [a, b] = cell_box(m, c);
    blo[c] = bin_of(a - Vec3{tol_, tol_, tol_});
    bhi[c] = bin_of(b + Vec3{tol_, tol_, tol_});
    for (int k = blo[c][2]; k <= bhi[c][2]; ++k)
      for (int j = blo[c][1]; j <= bhi[c][1]; ++j)
        for (int i = blo[c][0]; i <= bhi[c][0]; ++i) ++box_start_[flat(i, j, k) + 1];
    const auto cb = bin_of(m.cell_centres()[c]);
    ++centre_start_[flat(cb[0], cb[1], cb[2]) + 1];
  }
  for (std::size_t b = 0; b < nbins; ++b) {
    box_start_[b + 1] += box_start_[b];
    centre_start_[b + 1] += centre_start_[b];
  }
  box_cells_.resize(box_start_.back());
  centre_cells_.resize(centre_start_.back());
  std::vector<std::uint32_t> fill_box(box_start_.begin(), box_start_.end() - 1);
  std::vector<std::uint32_t> fill_centre(centre_start_.begin(), centre_start_.end() - 1);
  for (label c = 0; c < m.n_cells(); ++c) {
    for (int k = blo[c][2]; k <= bhi[c][2]; ++k)
      for (int j = blo[c][1]; j <= bhi[c][1]; ++j)
        for (int i = blo[c][0]; i <= bhi[c][0]; ++i) box_cells_[fill_box[flat(i, j, k)]++] = c;
    const auto cb = bin_of(m.cell_centres()[c]);
    centre_cells_[fill_centre[flat(cb[0], cb[1], cb[2])]++] = c;
  }
}

bool CellLocator::within_face_planes(label c, const Vec3& x, double margin) const {
  if (structured_) {  // a box: the same planes, axis-aligned
    const Vec3 &a = cell_lo_[static_cast<std::size_t>(c)], &b = cell_hi_[static_cast<std::size_t>(c)];
    return a.x - x.x <= margin && x.x - b.x <= margin && a.y - x.y <= margin && x.y - b.y <= margin &&
           a.z - x.z <= margin && x.z - b.z <= margin;
  }
  const mesh::Mesh& m = *mesh_;
  for (label f : m.cell_faces(c)) {
    Vec3 s = m.face_areas()[f];
    if (m.owner()[f] != c) s = -s;
    if (core::dot(x - m.face_centres()[f], s) > margin * m.face_mag_areas()[f]) return false;
  }
  return true;
}

bool CellLocator::contains(label c, const Vec3& x) const {
  return within_face_planes(c, x, tol_);
}

bool CellLocator::sphere_inside(label c, const Vec3& x, double r) const {
  return within_face_planes(c, x, -r);
}

label CellLocator::locate(const Vec3& x) const {
  for (int k = 0; k < 3; ++k)
    if (x[k] < lo_[k] - tol_ || x[k] > hi_[k] + tol_) return -1;
  if (structured_) {
    std::array<std::size_t, 3> idx{};
    for (int k = 0; k < 3; ++k) {
      const auto& line = lines_[k];
      auto it = std::upper_bound(line.begin(), line.end(), x[k]);
      std::size_t i = it == line.begin() ? 0 : static_cast<std::size_t>(it - line.begin()) - 1;
      idx[k] = std::min(i, line.size() - 2);  // x on the upper end belongs to the last cell
    }
    const std::size_t ncx = lines_[0].size() - 1, ncy = lines_[1].size() - 1;
    return ijk_cell_[(idx[2] * ncy + idx[1]) * ncx + idx[0]];
  }
  const auto b = bin_of(x);
  const std::size_t flat = (static_cast<std::size_t>(b[2]) * nb_[1] + b[1]) * nb_[0] + b[0];
  for (std::uint32_t k = box_start_[flat]; k < box_start_[flat + 1]; ++k)
    if (contains(static_cast<label>(box_cells_[k]), x)) return static_cast<label>(box_cells_[k]);
  return -1;
}

void CellLocator::cells_within(const Vec3& x, double r, std::vector<label>& out) const {
  out.clear();
  const auto a = bin_of(x - Vec3{r, r, r}), b = bin_of(x + Vec3{r, r, r});
  const double r2 = r * r;
  for (int k = a[2]; k <= b[2]; ++k)
    for (int j = a[1]; j <= b[1]; ++j)
      for (int i = a[0]; i <= b[0]; ++i) {
        const std::size_t flat = (static_cast<std::size_t>(k) * nb_[1] + j) * nb_[0] + i;
        for (std::uint32_t q = centre_start_[flat]; q < centre_start_[flat + 1]; ++q) {
          const label c = static_cast<label>(centre_cells_[q]);
          if (core::norm2(mesh_->cell_centres()[c] - x) <= r2) out.push_back(c);
        }
      }
  std::sort(out.begin(), out.end());  // deterministic order independent of the bin layout
}

// ---- models ----

VoidFractionModel void_fraction_model_from_string(std::string_view s) {
  if (s == "centre" || s == "center") return VoidFractionModel::centre;
  if (s == "divided") return VoidFractionModel::divided;
  if (s == "smoothed") return VoidFractionModel::smoothed;
  throw std::invalid_argument("unknown void fraction model '" + std::string(s) +
                              "'; valid: centre, divided, smoothed");
}

std::string_view to_string(VoidFractionModel m) {
  switch (m) {
    case VoidFractionModel::centre:
      return "centre";
    case VoidFractionModel::divided:
      return "divided";
    case VoidFractionModel::smoothed:
      return "smoothed";
  }
  return "?";
}

std::vector<std::string> void_fraction_model_names() {
  return {"centre", "divided", "smoothed"};
}

std::vector<Vec3> divided_sub_points(int shells, int directions) {
  if (shells < 1 || directions < 1)
    throw std::invalid_argument("divided_sub_points: need >= 1 shell and direction");
  // Equal-volume shells, each cut into `directions` equal-area sectors (Fibonacci lattice,
  // z_j = 1 - (2j+1)/N covers equal areas by Archimedes' hat-box theorem); one point per
  // sub-volume at the shell's median radius, so every point stands for V/(shells*directions).
  const double golden = pi_v * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> p;
  p.reserve(static_cast<std::size_t>(shells) * directions);
  for (int k = 0; k < shells; ++k) {
    const double rho = std::cbrt((k + 0.5) / shells);
    for (int j = 0; j < directions; ++j) {
      const double z = 1.0 - (2.0 * j + 1.0) / directions;
      const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = golden * j + 0.5 * golden * k;  // shells rotated against each other
      p.push_back(Vec3{s * std::cos(phi), s * std::sin(phi), z} * rho);
    }
  }
  return p;
}

namespace {

double kernel(KernelShape k, double q) {  // q = r/h in [0, 1]
  if (q > 1) return 0;
  if (k == KernelShape::gaussian) {
    const double t = 3.0 * q;  // sigma = h/3
    return std::exp(-0.5 * t * t);
  }
  const double a = 1.0 - q * q;
  return a * a * a;
}

}  // namespace

CouplingWeights coupling_weights(const CellLocator& loc, const std::vector<Vec3>& x,
                                 const std::vector<double>& r, const VoidFractionOptions& opt) {
  if (x.size() != r.size())
    throw std::invalid_argument("coupling_weights: positions and radii differ in size");
  if (opt.model == VoidFractionModel::smoothed && !(opt.bandwidth > 0))
    throw std::invalid_argument("coupling_weights: smoothed void fraction needs a bandwidth > 0");
  const mesh::Mesh& m = loc.mesh();
  CouplingWeights w;
  w.home.resize(x.size(), -1);
  w.offset.reserve(x.size() + 1);
  const std::vector<Vec3> sub = opt.model == VoidFractionModel::divided
                                    ? divided_sub_points(opt.shells, opt.directions)
                                    : std::vector<Vec3>{};
  std::vector<std::pair<label, double>> acc;
  std::vector<label> near;
  const auto add = [&](label c, double v) {
    for (auto& [cc, vv] : acc)
      if (cc == c) {
        vv += v;
        return;
      }
    acc.emplace_back(c, v);
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    const label home = loc.locate(x[i]);
    w.home[i] = home;
    acc.clear();
    if (home < 0) {
      w.outside.push_back(i);
      w.outside_volume += 4.0 / 3.0 * pi_v * r[i] * r[i] * r[i];
    } else if (opt.model == VoidFractionModel::centre ||
               (opt.model == VoidFractionModel::divided && loc.sphere_inside(home, x[i], r[i]))) {
      acc.emplace_back(home, 1.0);
    } else if (opt.model == VoidFractionModel::divided) {
      for (const Vec3& p : sub) {
        const Vec3 y = x[i] + r[i] * p;
        const label c = loc.contains(home, y) ? home : loc.locate(y);
        if (c >= 0) add(c, 1.0);
      }
      if (acc.empty()) acc.emplace_back(home, 1.0);  // grain larger than the domain around it
    } else {
      loc.cells_within(x[i], opt.bandwidth, near);
      for (label c : near) {
        const double k =
            kernel(opt.kernel, std::sqrt(core::norm2(m.cell_centres()[c] - x[i])) / opt.bandwidth);
        if (k > 0) acc.emplace_back(c, k * m.cell_volumes()[c]);
      }
      if (acc.empty()) acc.emplace_back(home, 1.0);
    }
    double total = 0;
    for (const auto& a : acc) total += a.second;
    for (const auto& a : acc) {
      w.cell.push_back(a.first);
      w.weight.push_back(a.second / total);
    }
    w.offset.push_back(static_cast<std::uint32_t>(w.cell.size()));
  }
  return w;
}

std::vector<double> solid_volume(const mesh::Mesh& m, const CouplingWeights& w,
                                 const std::vector<double>& r) {
  std::vector<double> s(m.n_cells(), 0.0);
  for (std::size_t i = 0; i < w.particles(); ++i) {
    const double v = 4.0 / 3.0 * pi_v * r[i] * r[i] * r[i];
    for (std::uint32_t k = w.offset[i]; k < w.offset[i + 1]; ++k) s[w.cell[k]] += w.weight[k] * v;
  }
  return s;
}

std::vector<double> void_fraction(const mesh::Mesh& m, const std::vector<double>& solid) {
  std::vector<double> eps(m.n_cells());
  for (label c = 0; c < m.n_cells(); ++c) eps[c] = 1.0 - solid[c] / m.cell_volumes()[c];
  return eps;
}

void relax_void_fraction(std::vector<double>& eps_old, const std::vector<double>& eps_new, double alpha) {
  if (!(alpha > 0 && alpha <= 1)) throw std::invalid_argument("relax_void_fraction: alpha outside (0, 1]");
  if (eps_old.size() != eps_new.size()) throw std::invalid_argument("relax_void_fraction: sizes differ");
  // phi = alpha phi_new + (1 - alpha) phi_old with phi = 1 - eps (eq. 2-39).
  for (std::size_t c = 0; c < eps_old.size(); ++c)
    eps_old[c] = 1.0 - (alpha * (1.0 - eps_new[c]) + (1.0 - alpha) * (1.0 - eps_old[c]));
}

LimitReport limit_void_fraction(const mesh::Mesh& m, std::vector<double>& eps, const VoidFractionLimits& lim,
                                const std::string& where) {
  if (!(lim.floor >= 0 && lim.floor <= lim.cap && lim.cap < 1))
    throw std::invalid_argument("limit_void_fraction: need 0 <= floor <= cap < 1");
  LimitReport rep;
  std::vector<label> low;
  for (std::size_t c = 0; c < eps.size(); ++c) {
    rep.min_raw = std::min(rep.min_raw, eps[c]);
    if (eps[c] < lim.floor) low.push_back(static_cast<label>(c));
  }
  if (!low.empty()) {
    std::ostringstream os;
    os << "void fraction below the floor " << lim.floor << " in " << low.size() << " cell"
       << (low.size() > 1 ? "s" : "") << (where.empty() ? "" : " at " + where) << ":";
    const std::size_t shown = std::min<std::size_t>(low.size(), 10);
    for (std::size_t k = 0; k < shown; ++k) {
      const label c = low[k];
      const Vec3& x = m.cell_centres()[c];
      os << fmt::format("\n  cell {} at ({:.6g}, {:.6g}, {:.6g}) m: eps = {:.4g}", c, x.x, x.y, x.z, eps[c]);
    }
    if (low.size() > shown) os << "\n  ... and " << low.size() - shown << " more";
    os << "\nthe grains overfill these cells: use a coarser mesh or the smoothed void fraction, check the "
          "packing for large overlaps, or lower void_fraction.floor";
    throw core::NumericalError(os.str());
  }
  for (double& e : eps)
    if (e < lim.cap) {
      e = lim.cap;
      ++rep.capped;
    }
  return rep;
}

void check_resolution(const mesh::Mesh& m, double max_diameter, const VoidFractionOptions& opt,
                      const std::string& key, double min_ratio) {
  if (!(max_diameter > 0)) return;
  if (opt.model == VoidFractionModel::smoothed) {
    if (opt.bandwidth < max_diameter)
      throw core::InputError({.key = key + ".bandwidth_mm"}, fmt::format("{:.4g} mm", opt.bandwidth * 1e3),
                             fmt::format(">= the largest grain diameter {:.4g} mm", max_diameter * 1e3),
                             fmt::format("a kernel narrower than the grain does not smooth; take about 3 d "
                                         "= {:.4g} mm",
                                         3e3 * max_diameter));
    return;
  }
  label worst = 0;
  for (label c = 1; c < m.n_cells(); ++c)
    if (m.cell_volumes()[c] < m.cell_volumes()[worst]) worst = c;
  const double size = std::cbrt(m.cell_volumes()[worst]);
  const double ratio = size / max_diameter;
  if (ratio < min_ratio)
    throw core::InputError(
        {.key = key + ".model"},
        fmt::format(
            "'{}' void fraction with cells of {:.4g} mm (cube root of the volume of cell {}) for grains "
            "of {:.4g} mm: cell/grain ratio {:.3g}",
            to_string(opt.model), size * 1e3, worst, max_diameter * 1e3, ratio),
        fmt::format("cell size / largest grain diameter >= {:.3g}", min_ratio),
        fmt::format("set {}.model = \"smoothed\" with {}.bandwidth_mm of about {:.4g} (3 grain diameters), "
                    "or coarsen the mesh",
                    key, key, 3e3 * max_diameter));
}

}  // namespace erosim::cfddem
