// Rig `bet`: the Borehole Erosion Test (dissertation §3.1, SPEC §5.3): water pumped down the bore
// of the drill rods turns at the bottom of the borehole and rises through the annulus between the
// rods and the borehole wall (axisymmetric wedge, x up from the borehole bottom). The soil is the
// bottom and the side: two profiles, "bottom" (radius) and "side" (height above the bottom), and
// two scour measures, the bottom's depth and the side's diameter enlargement.
#include <cmath>
#include <numbers>
#include <set>

#include "erosim/rigs/geometry_params.hpp"
#include "erosim/rigs/rig.hpp"
#include "erosim/rigs/rig_util.hpp"

namespace erosim::rigs {
namespace {

/// The bottom's largest depth and the side's diameter enlargement (mm); the points are classified
/// on the original mesh (the corner point belongs to both).
class BetMeter final : public ScourMeter {
 public:
  explicit BetMeter(const scour::ScourLoop& loop) {
    const auto& pts = loop.points();
    const mesh::Mesh& m = loop.source().mesh();
    const mesh::BetSoilFaces parts = mesh::split_bet_soil(m);
    std::set<label> bottom, side;
    for (auto f : parts.bottom)
      for (auto p : m.face(f)) bottom.insert(p);
    for (auto f : parts.side)
      for (auto p : m.face(f)) side.insert(p);
    is_bottom_.assign(pts.size(), 0);
    is_side_.assign(pts.size(), 0);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      is_bottom_[k] = bottom.count(pts[k]) > 0;
      is_side_[k] = side.count(pts[k]) > 0;
    }
  }
  std::vector<double> measure(const scour::ScourLoop& loop) const override {
    return {loop.max_scour([&](std::size_t k) { return is_bottom_[k] != 0; }) * 1e3,
            2 * loop.max_scour([&](std::size_t k) { return is_side_[k] != 0; }) * 1e3};
  }

 private:
  std::vector<char> is_bottom_, is_side_;
};

class BetRig final : public FlowRig {
 public:
  explicit BetRig(const core::Section& root)
      : g_(mesh::BetGeometry::from_section(root.section("geometry"))) {}
  std::string name() const override { return "bet"; }

  FlowScales scales() const override {
    const double a = std::numbers::pi * std::pow(0.5 * g_.rod_inner_diameter, 2);
    return {a, a, g_.rod_inner_diameter, g_.rod_inner_diameter};
  }
  FlowDrive drive() const override { return {"", 5.68e-3, false}; }  // flow_rate_m3_per_s, SPEC §5.4
  // SIMPLEC (alpha_U 0.9, alpha_p 1) with linear-upwind (the turn at the bottom is not
  // grid-aligned), 100 start-up iterations. SIMPLE (0.7 / 0.3), the default until issue 18, never
  // converges the 5.68e-3 m3/s example (cases/flow/bet.toml): from iteration ~1000 its pressure
  // residual cycles with period 6 between 2.5e-4 and 8.1e-4 (Ux 1e-6, balances closed to 3e-14
  // and 1.5e-5), so the case ended unconverged at 3000 iterations (exit 3). SIMPLEC converges it to
  // 1e-4 in 791 iterations, peaks within 0.15 % of the stalled SIMPLE run's (docs/validation.md §7,
  // "BET: SIMPLEC by default"). The scour cases keep SIMPLE ([solver] consistent = false).
  SolverDefaults solver_defaults() const override {
    return {true, false, cfd::Convection::linear_upwind, 100, 100};
  }

  mesh::Mesh make_mesh(const mesh::MeshControls& c, double first_cell) const override {
    return mesh::make_bet_mesh(g_, c, first_cell);
  }
  void set_boundary_conditions(cfd::IncompressibleFlow& fl, const cfd::GeometryFlowSetup& s) const override {
    // Uniform inlet at the top of the rod bore, down (-x); out through the annulus.
    fl.set_velocity_inlet("inlet", Vec3{-s.inlet_velocity, 0, 0});
    fl.set_pressure_outlet("outlet", 0.0);
    for (auto& u : fl.U.cells) u = Vec3{};  // at rest
  }
  std::vector<cfd::SoilProfileLayout> soil_layout(const mesh::Mesh& m) const override {
    const mesh::BetSoilFaces parts = mesh::split_bet_soil(m);
    const auto& Cf = m.face_centres();
    cfd::SoilProfileLayout bottom{"bottom", {}, {}, {}}, side{"side", {}, {}, {}};
    for (label f : parts.bottom) {
      bottom.faces.push_back(f);
      bottom.position.push_back(radius(Cf[f]));
      bottom.direction.push_back(radial_direction(Cf[f]));
    }
    for (label f : parts.side) {
      side.faces.push_back(f);
      side.position.push_back(Cf[f].x);
      side.direction.push_back(Vec3{1, 0, 0});  // up the side
    }
    return {bottom, side};
  }
  std::string position_label() const override {
    return "radius (bottom) / height above the bottom (side) (mm)";
  }
  std::vector<ProfileLabels> profile_labels() const override {
    return {
        {"bottom", "bottom (radius)", "BET bottom: shear stress", "distance from the axis (mm)"},
        {"side", "side (height above the bottom)", "BET side: shear stress", "height above the bottom (mm)"}};
  }

  std::vector<MeasureColumn> scour_columns() const override {
    return {{"max_depth_mm", true, ""}, {"max_enlargement_mm", true, "side: max diameter enlargement"}};
  }
  std::unique_ptr<ScourMeter> scour_meter(const scour::ScourLoop& loop) const override {
    return std::make_unique<BetMeter>(loop);
  }
  ScourPlotLabels scour_plot_labels() const override {
    return {"scour (mm)", true, "height above the original bottom (mm)"};
  }
  scour::Regenerate regenerator(const mesh::Mesh& original) const override {
    return scour::bet_regenerator(g_, original);
  }

 private:
  mesh::BetGeometry g_;
};

}  // namespace

void register_bet_rig(FlowRigRegistry& r) {
  auto params = bet_geometry_params();
  params.push_back({"flow.flow_rate_m3_per_s", "m3/s", "5.68e-3", "> 0", "pumped flow rate"});
  r.add({.name = "bet",
         .doc = "Borehole Erosion Test: flow down the drill rods, turning at the borehole bottom and up the "
                "annulus (axisymmetric wedge); soil profiles `bottom` and `side`, block-mesh regeneration",
         .params = params,
         .reference = "dissertation §3.1-3.3; Briaud et al. (2017); SPEC §5.3-5.4"},
        [](const core::Section& root) { return std::make_unique<BetRig>(root); });
}

}  // namespace erosim::rigs
