#include "erosim/scour/shear_source.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include "erosim/cfd/turbulence.hpp"
#include "erosim/core/log.hpp"
#include "erosim/mesh/io.hpp"

namespace erosim::scour {

double ShearProfile::peak() const {
  double p = 0;
  for (std::size_t i = 0; i < shear_stress.size(); ++i)
    p = i ? std::max(p, shear_stress[i]) : shear_stress[i];
  return p;
}

std::vector<std::string> wall_patch_names(const mesh::Mesh& m) {
  std::vector<std::string> out;
  for (const auto& p : m.patches())
    if (p.type == mesh::PatchType::wall) out.push_back(p.name);
  return out;
}

std::string first_missing_patch(const mesh::Mesh& m, const std::vector<std::string>& patches) {
  for (const auto& name : patches) {
    const int p = m.find_patch(name);
    if (p < 0 || m.patches()[p].type != mesh::PatchType::wall) return name;
  }
  return {};
}

void ShearSource::select_faces(const std::vector<std::string>& patches) {
  patches_ = patches;
  faces_.clear();
  const mesh::Mesh& m = mesh();
  for (const auto& name : patches) {
    const int p = m.find_patch(name);
    if (p < 0) continue;  // the caller reports it (first_missing_patch) with the valid names
    for (label f = m.patches()[p].start; f < m.patches()[p].end(); ++f) faces_.push_back(f);
  }
}

void ShearSource::write_vtk(const std::filesystem::path& file) const {
  mesh::write_mesh_vtu(file, mesh());
}

// ---------------------------------------------------------------------------------------------
// cfd

CfdShearSource::CfdShearSource(const cfd::GeometryFlowSetup& setup, const std::vector<std::string>& patches)
    : flow_(setup) {
  select_faces(patches);
}

ShearResult CfdShearSource::compute() {
  // The cold first solve can take minutes: a progress line (the warm ones are reported per step).
  std::unique_ptr<core::Progress> progress;
  if (!solved_once_)
    progress = std::make_unique<core::Progress>("flow (first solve)", flow_.setup().controls.max_iterations);
  const cfd::GeometryFlowResult r = flow_.solve([&](const cfd::ResidualRecord& rec) {
    if (progress)
      progress->update(rec.iteration,
                       fmt::format("residual p {:.2e} U {:.2e}", rec.p, std::max({rec.ux, rec.uy, rec.uz})));
  });
  if (progress) progress->finish(fmt::format("{} iterations", r.solve.iterations));
  solved_once_ = true;
  ShearResult out;
  out.iterations = r.solve.iterations;
  out.converged = r.solve.converged;
  out.wall_time_s = r.wall_time_s;
  std::unordered_map<label, double> signed_tau;
  for (const auto& prof : flow_.soil_shear()) {
    ShearProfile p;
    p.name = prof.name;
    for (const auto& pt : prof.points) {
      p.faces.push_back(pt.face);
      p.position.push_back(pt.position);
      p.shear_stress.push_back(pt.shear_stress);
      signed_tau[pt.face] = pt.shear_stress;
    }
    out.profiles.push_back(std::move(p));
  }
  // Erodible walls other than `soil` have no signed direction defined: their magnitude.
  const double rho = flow_.setup().density;
  out.shear_stress.reserve(faces_.size());
  for (label f : faces_) {
    auto it = signed_tau.find(f);
    out.shear_stress.push_back(it != signed_tau.end() ? it->second
                                                      : norm(flow_.turbulence().wall_shear_stress(f, rho)));
  }
  return out;
}

namespace {
template <class T>
void put(std::vector<double>& s, const std::vector<T>& v) {
  s.push_back(static_cast<double>(v.size()));
  for (const T& x : v) {
    if constexpr (std::is_same_v<T, double>)
      s.push_back(x);
    else
      s.insert(s.end(), {x.x, x.y, x.z});
  }
}
template <class T>
void get(const std::vector<double>& s, std::size_t& i, std::vector<T>& v, const char* what) {
  if (i >= s.size() || static_cast<std::size_t>(s[i]) != v.size())
    throw std::invalid_argument(
        fmt::format("checkpoint flow field '{}' has another size than this case's", what));
  ++i;
  constexpr std::size_t n = std::is_same_v<T, double> ? 1 : 3;
  if (i + n * v.size() > s.size()) throw std::invalid_argument("checkpoint flow state truncated");
  for (T& x : v) {
    if constexpr (std::is_same_v<T, double>)
      x = s[i++];
    else {
      x = {s[i], s[i + 1], s[i + 2]};
      i += 3;
    }
  }
}
}  // namespace

std::vector<double> CfdShearSource::state() const {
  // Everything the warm start reads: velocity, pressure, fluxes, turbulent viscosity and the
  // turbulence fields (u_tau of the wall functions is recomputed by every correct()).
  auto& flow = const_cast<cfd::GeometryFlow&>(flow_);
  const auto& f = flow.flow();
  std::vector<double> s;
  put(s, f.U.cells);
  put(s, f.U.boundary);
  put(s, f.p.cells);
  put(s, f.p.boundary);
  put(s, f.phi);
  put(s, f.nu_t);
  put(s, f.nu_t_boundary);
  if (const auto* ke = dynamic_cast<const cfd::KEpsilon*>(&flow.turbulence())) {
    put(s, ke->k.cells);
    put(s, ke->k.boundary);
    put(s, ke->epsilon.cells);
    put(s, ke->epsilon.boundary);
  }
  return s;
}

void CfdShearSource::restore(const std::vector<double>& s) {
  auto& f = flow_.flow();
  std::size_t i = 0;
  get(s, i, f.U.cells, "U");
  get(s, i, f.U.boundary, "U (boundary)");
  get(s, i, f.p.cells, "p");
  get(s, i, f.p.boundary, "p (boundary)");
  get(s, i, f.phi, "phi");
  get(s, i, f.nu_t, "nu_t");
  get(s, i, f.nu_t_boundary, "nu_t (boundary)");
  if (auto* ke = dynamic_cast<cfd::KEpsilon*>(&flow_.turbulence())) {
    get(s, i, ke->k.cells, "k");
    get(s, i, ke->k.boundary, "k (boundary)");
    get(s, i, ke->epsilon.cells, "epsilon");
    get(s, i, ke->epsilon.boundary, "epsilon (boundary)");
  }
  if (i != s.size()) throw std::invalid_argument("checkpoint flow state of another turbulence model");
}

// ---------------------------------------------------------------------------------------------
// analytic_het

namespace {
double mean_point_radius(const mesh::Mesh& m, label f) {
  // The wedge's soil faces have their points at the hole radius on the front and back planes.
  double r = 0;
  const auto pts = m.face(f);
  for (label p : pts) r += std::hypot(m.points()[p].y, m.points()[p].z);
  return r / static_cast<double>(pts.size());
}
}  // namespace

AnalyticHetShearSource::AnalyticHetShearSource(const mesh::HetGeometry& g, const mesh::MeshControls& c,
                                               double first_cell, double pressure_drop_pa,
                                               const std::vector<std::string>& patches)
    : mesh_(mesh::make_het_mesh(g, c, first_cell)), dp_(pressure_drop_pa), length_(g.specimen_length) {
  select_faces(patches);
}

ShearResult AnalyticHetShearSource::compute() {
  // Bonelli & Brivois (2008) eq. 3: the pressure drop over the hole balances the wall friction,
  // pi R^2 dp = 2 pi R L tau  ->  tau = R dp / (2 L).
  ShearResult out;
  ShearProfile p;
  p.name = "soil";
  for (label f : faces_) {
    const double tau = mean_point_radius(mesh_, f) * dp_ / (2 * length_);
    out.shear_stress.push_back(tau);
    p.faces.push_back(f);
    p.position.push_back(mesh_.face_centres()[f].x);
    p.shear_stress.push_back(tau);
  }
  std::vector<std::size_t> order(p.faces.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return p.position[a] < p.position[b]; });
  ShearProfile sorted{p.name, {}, {}, {}};
  for (auto k : order) {
    sorted.faces.push_back(p.faces[k]);
    sorted.position.push_back(p.position[k]);
    sorted.shear_stress.push_back(p.shear_stress[k]);
  }
  out.profiles.push_back(std::move(sorted));
  return out;
}

// ---------------------------------------------------------------------------------------------
// prescribed

PrescribedShearSource::PrescribedShearSource(mesh::Mesh m, const std::vector<std::string>& patches,
                                             std::function<double(const Vec3&)> shear)
    : mesh_(std::move(m)), shear_(std::move(shear)) {
  select_faces(patches);
}

ShearResult PrescribedShearSource::compute() {
  ShearResult out;
  ShearProfile p;
  p.name = "soil";
  for (label f : faces_) {
    const Vec3 c = mesh_.face_centres()[f];
    const double tau = shear_(c);
    out.shear_stress.push_back(tau);
    p.faces.push_back(f);
    p.position.push_back(std::hypot(c.y, c.z));
    p.shear_stress.push_back(tau);
  }
  out.profiles.push_back(std::move(p));
  return out;
}

}  // namespace erosim::scour
