#pragma once
// Cell-centred fields with boundary conditions (OpenFOAM's volField + fvPatchField, reduced):
// values in the cells and one value per boundary face, and per patch a boundary condition:
//   fixed_value    psi_b given (velocity inlet with a profile, no-slip wall, pressure outlet);
//   zero_gradient  psi_b = psi_P (outlet velocity, wall pressure);
//   symmetry       scalars: zero gradient; vectors: psi_b = psi_P - (psi_P . n) n;
//   wedge          scalars: zero gradient; vectors: psi_P rotated into the wedge plane
//                  (OpenFOAM wedgeFvPatchField; this is what makes the hoop-stress term);
//   empty          front/back of a 2D mesh: no contribution at all.
// A generic patch can also be inlet-outlet (OpenFOAM inletOutlet): zero gradient on faces with
// outflow, a fixed inflow value on faces with backflow (phi < 0), switched per face by
// update_inlet_outlet(phi); bc_of_face reports the current choice.
// The patch type of the mesh fixes symmetry / wedge / empty; wall and generic patches take
// fixed_value or zero_gradient.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "erosim/cfd/fv_mesh.hpp"

namespace erosim::cfd {

enum class BcType { fixed_value, zero_gradient, symmetry, wedge, empty };

// ---- value traits: double (scalar) and Vec3 (vector) share the code ----
template <class T>
struct Traits;
template <>
struct Traits<double> {
  static constexpr int n = 1;
  static double get(double v, int) { return v; }
  static void set(double& v, int, double x) { v = x; }
  static double zero() { return 0.0; }
};
template <>
struct Traits<Vec3> {
  static constexpr int n = 3;
  static double get(const Vec3& v, int c) { return v[c]; }
  static void set(Vec3& v, int c, double x) { v[c] = x; }
  static Vec3 zero() { return {}; }
};

template <class T>
class Field {
  const FvMesh* fv_;
  std::string name_;
  std::vector<BcType> bc_;

 public:
  Field(const FvMesh& fv, std::string name, T initial = Traits<T>::zero())
      : fv_(&fv), name_(std::move(name)), cells(fv.n_cells(), initial), boundary(fv.n_boundary(), initial) {
    const auto& patches = fv.mesh().patches();
    bc_.resize(patches.size(), BcType::zero_gradient);
    for (std::size_t p = 0; p < patches.size(); ++p) {
      switch (patches[p].type) {
        case PatchType::symmetry:
          bc_[p] = BcType::symmetry;
          break;
        case PatchType::wedge:
          bc_[p] = BcType::wedge;
          break;
        case PatchType::empty:
          bc_[p] = BcType::empty;
          break;
        default:
          break;
      }
    }
    correct_boundary();
  }

  const FvMesh& fv() const { return *fv_; }
  const std::string& name() const { return name_; }
  BcType bc(int patch) const { return bc_[patch]; }
  BcType bc_of_face(label f) const {
    return !backflow_.empty() && backflow_[f - fv_->n_internal()] ? BcType::fixed_value : bc_[fv_->patch(f)];
  }

  /// Inlet-outlet on patch `name`: zero gradient where the flux leaves, `inflow` where it enters.
  void set_inlet_outlet(const std::string& patch, const T& inflow) {
    const int p = checked_patch(patch, BcType::zero_gradient);
    bc_[p] = BcType::zero_gradient;
    if (inflow_.empty()) inflow_.assign(boundary.size(), Traits<T>::zero()), io_.assign(bc_.size(), 0);
    io_[p] = 1;
    const auto& P = fv_->mesh().patches()[p];
    for (label f = P.start; f < P.end(); ++f) inflow_[f - fv_->n_internal()] = inflow;
    backflow_.assign(boundary.size(), 0);
    correct_boundary();
  }
  /// Switch the inlet-outlet faces by the sign of the face flux phi (all faces, outward positive).
  void update_inlet_outlet(const std::vector<double>& phi) {
    if (inflow_.empty()) return;
    const label ni = fv_->n_internal();
    const auto& patches = fv_->mesh().patches();
    for (std::size_t p = 0; p < patches.size(); ++p) {
      if (!io_[p]) continue;
      for (label f = patches[p].start; f < patches[p].end(); ++f) {
        const bool in = phi[f] < 0;
        backflow_[f - ni] = in;
        boundary[f - ni] = in ? inflow_[f - ni] : cells[fv_->mesh().owner()[f]];
      }
    }
  }

  /// Fixed value on patch `name`, uniform or as a function of the face centre (a profile).
  void set_fixed(const std::string& patch, const T& value) {
    set_fixed(patch, [&](const Vec3&) { return value; });
  }
  void set_fixed(const std::string& patch, const std::function<T(const Vec3&)>& profile) {
    const int p = checked_patch(patch, BcType::fixed_value);
    bc_[p] = BcType::fixed_value;
    const auto& P = fv_->mesh().patches()[p];
    for (label f = P.start; f < P.end(); ++f)
      boundary[f - fv_->n_internal()] = profile(fv_->mesh().face_centres()[f]);
  }
  void set_zero_gradient(const std::string& patch) {
    bc_[checked_patch(patch, BcType::zero_gradient)] = BcType::zero_gradient;
    correct_boundary();
  }

  /// Boundary value of face f (f >= n_internal).
  const T& face_value(label f) const { return boundary[f - fv_->n_internal()]; }

  /// Refresh the boundary values that follow the cells (all but fixed_value).
  void correct_boundary() {
    const FvMesh& fv = *fv_;
    const Mesh& m = fv.mesh();
    const label ni = fv.n_internal();
    const auto& own = m.owner();
    // Patch by patch: the condition is chosen once per patch (per face on inlet-outlet patches).
    const auto& patches = m.patches();
    for (std::size_t p = 0; p < patches.size(); ++p) {
      const label f0 = patches[p].start, f1 = patches[p].end();
      const bool io = !io_.empty() && io_[p];
      switch (bc_[p]) {
        case BcType::fixed_value:
          break;
        case BcType::zero_gradient:
        case BcType::empty:
          for (label f = f0; f < f1; ++f)
            if (!io || !backflow_[f - ni]) boundary[f - ni] = cells[own[f]];
          break;
        case BcType::symmetry:
          for (label f = f0; f < f1; ++f) boundary[f - ni] = reflect_half(cells[own[f]], fv.normal(f));
          break;
        case BcType::wedge:
          for (label f = f0; f < f1; ++f) boundary[f - ni] = rotate(fv.wedge_half(f), cells[own[f]]);
          break;
      }
    }
  }

  /// Boundary normal gradient of component `cmpt` as a ψ_P + b, the cross-component part of
  /// symmetry/wedge explicit from the current cell value (OpenFOAM basicSymmetry / wedge snGrad).
  void sn_grad_coeffs(label f, int cmpt, double& a, double& b) const {
    const double delta = fv_->mesh().delta_coeffs()[f];
    const T& c = cells[fv_->mesh().owner()[f]];
    a = b = 0;
    switch (bc_of_face(f)) {
      case BcType::fixed_value:
        a = -delta, b = delta * Traits<T>::get(face_value(f), cmpt);
        break;
      case BcType::zero_gradient:
      case BcType::empty:
        break;
      case BcType::symmetry:
        if constexpr (Traits<T>::n == 3) {
          // snGrad = -delta (U.n) n
          const Vec3& n = fv_->normal(f);
          a = -delta * n[cmpt] * n[cmpt];
          b = -delta * n[cmpt] * (dot(c, n) - c[cmpt] * n[cmpt]);
        }
        break;
      case BcType::wedge:
        if constexpr (Traits<T>::n == 3) {
          // snGrad = delta/2 (T U - U), T the rotation onto the mirror cell (OpenFOAM wedge).
          const Tensor& t = fv_->wedge_full(f);
          a = 0.5 * delta * (t(cmpt, cmpt) - 1.0);
          double off = 0;
          for (int d = 0; d < 3; ++d)
            if (d != cmpt) off += t(cmpt, d) * c[d];
          b = 0.5 * delta * off;
        }
        break;
    }
  }

  std::vector<T> cells;
  std::vector<T> boundary;

 private:
  int checked_patch(const std::string& patch, BcType) const {
    const int p = fv_->mesh().find_patch(patch);
    if (p < 0) throw std::invalid_argument("field '" + name_ + "': no patch '" + patch + "'");
    const PatchType t = fv_->mesh().patches()[p].type;
    if (t == PatchType::empty || t == PatchType::wedge || t == PatchType::symmetry)
      throw std::invalid_argument("field '" + name_ + "': patch '" + patch + "' is " +
                                  std::string(mesh::to_string(t)) + "; its condition is fixed by the type");
    return p;
  }
  // Inlet-outlet patches: flag per patch, inflow value and current backflow flag per boundary face
  // (all empty without such a patch).
  std::vector<char> io_, backflow_;
  std::vector<T> inflow_;

  static T reflect_half(const T& v, const Vec3& n) {
    if constexpr (Traits<T>::n == 3)
      return v - dot(v, n) * n;
    else
      return v;
  }
  static T rotate(const Tensor& t, const T& v) {
    if constexpr (Traits<T>::n == 3)
      return t * v;
    else
      return v;
  }
};

using ScalarField = Field<double>;
using VectorField = Field<Vec3>;

/// One component of a vector field as a scalar field with the matching boundary values.
inline ScalarField component(const VectorField& u, int c) {
  ScalarField s(u.fv(), u.name() + "xyz"[c]);
  for (std::size_t i = 0; i < u.cells.size(); ++i) s.cells[i] = u.cells[i][c];
  for (std::size_t i = 0; i < u.boundary.size(); ++i) s.boundary[i] = u.boundary[i][c];
  return s;
}

}  // namespace erosim::cfd
