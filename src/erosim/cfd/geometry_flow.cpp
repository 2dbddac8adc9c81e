#include "erosim/cfd/geometry_flow.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "erosim/core/error.hpp"
#include "erosim/core/log.hpp"
#include "erosim/mesh/io.hpp"
#include "erosim/mesh/quality.hpp"

namespace erosim::cfd {

namespace {

constexpr double pi = std::numbers::pi;

const std::vector<std::string>& kind_names() {
  static const std::vector<std::string> names{"pipe", "channel", "efa", "efa3d", "het", "jet", "bet"};
  return names;
}

GeometryKind kind_from(const std::string& s) {
  const auto& n = kind_names();
  return static_cast<GeometryKind>(std::find(n.begin(), n.end(), s) - n.begin());
}

bool is_duct(GeometryKind k) {
  return k == GeometryKind::pipe || k == GeometryKind::channel || k == GeometryKind::efa ||
         k == GeometryKind::efa3d;
}

/// Mean velocity of fully developed flow driven by `dp` over a length L of a duct of hydraulic
/// diameter D, with minor losses K (in velocity heads): dp = (f L/D + K) rho U^2 / 2 (Darcy-Weisbach),
/// f from mesh::estimate_friction_factor (64/Re laminar, Haaland turbulent); a damped fixed point.
double velocity_from_pressure_drop(double dp, double rho, double nu, double D, double L, double K) {
  double U = std::sqrt(2 * dp / (rho * (0.02 * L / D + K + 1e-12)));
  for (int i = 0; i < 200; ++i) {
    const double f = mesh::estimate_friction_factor(U * D / nu, 0.0);
    const double next = std::sqrt(2 * dp / (rho * (f * L / D + K)));
    if (std::abs(next - U) < 1e-10 * U) return next;
    U = 0.5 * (U + next);
  }
  return U;
}

/// Radial distance of a point from the x axis (the axis of every wedge mesh here).
double radius(const Vec3& x) {
  return std::hypot(x.y, x.z);
}

}  // namespace

std::string_view to_string(GeometryKind k) {
  return kind_names()[static_cast<std::size_t>(k)];
}

// ---------------------------------------------------------------------------------------------
// Profiles

double SoilShearProfile::peak() const {
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& p : points) best = std::max(best, p.shear_stress);
  return points.empty() ? 0.0 : best;
}

double SoilShearProfile::peak_position() const {
  double best = -std::numeric_limits<double>::infinity(), at = 0;
  for (const auto& p : points)
    if (p.shear_stress > best) best = p.shear_stress, at = p.position;
  return at;
}

double SoilShearProfile::mean() const {
  double s = 0, a = 0;
  for (const auto& p : points) s += p.shear_stress * p.area, a += p.area;
  return a > 0 ? s / a : 0.0;
}

// ---------------------------------------------------------------------------------------------
// Setup from the case file

GeometryFlowSetup GeometryFlowSetup::from_config(const core::Section& root) {
  GeometryFlowSetup s;
  const core::Section g = root.section("geometry");
  s.kind = kind_from(g.get_choice("kind", kind_names()));

  // Areas (full 360 deg for the axisymmetric ones): a_ref where the reference velocity is
  // defined, a_in the inlet; `inlet_size` the inlet's hydraulic diameter (turbulence length scale).
  double a_ref = 0, a_in = 0, inlet_size = 0;
  switch (s.kind) {
    case GeometryKind::pipe:
      s.pipe = mesh::PipeGeometry::from_section(g);
      a_ref = a_in = pi * std::pow(0.5 * s.pipe.diameter, 2);
      s.reference_length = inlet_size = s.pipe.diameter;
      break;
    case GeometryKind::channel:
      s.channel = mesh::ChannelGeometry::from_section(g);
      a_ref = a_in = s.channel.height * 1.0;                   // per metre of width
      s.reference_length = inlet_size = 2 * s.channel.height;  // hydraulic diameter of a plane channel
      break;
    case GeometryKind::efa:
    case GeometryKind::efa3d: {
      s.efa = mesh::EfaGeometry::from_section(g);
      const double W = s.efa.channel_width, H = s.efa.channel_height;
      a_ref = a_in = W * H;
      s.reference_length = inlet_size = 2 * W * H / (W + H);  // hydraulic diameter 4A/P
      break;
    }
    case GeometryKind::het:
      s.het = mesh::HetGeometry::from_section(g);
      a_ref = pi * std::pow(0.5 * s.het.hole_diameter, 2);
      a_in = pi * std::pow(0.5 * s.het.specimen_diameter, 2);
      s.reference_length = s.het.hole_diameter;
      inlet_size = s.het.specimen_diameter;
      break;
    case GeometryKind::jet:
      s.jet = mesh::JetGeometry::from_section(g);
      a_ref = pi * std::pow(0.5 * s.jet.nozzle_diameter, 2);
      a_in = pi * std::pow(0.5 * s.jet.supply_diameter, 2);
      s.reference_length = s.jet.nozzle_diameter;
      inlet_size = s.jet.supply_diameter;
      break;
    case GeometryKind::bet:
      s.bet = mesh::BetGeometry::from_section(g);
      a_ref = a_in = pi * std::pow(0.5 * s.bet.rod_inner_diameter, 2);
      s.reference_length = inlet_size = s.bet.rod_inner_diameter;
      break;
  }

  const core::Section fl = root.section_or_empty("fluid");
  s.density = fl.get_positive_or("density_kg_per_m3", 1000.0);
  s.nu = fl.get_positive_or("kinematic_viscosity_m2_per_s", 1e-6);

  // [flow]: exactly one driving quantity; which ones make sense depends on the geometry.
  const core::Section f = root.section_or_empty("flow");
  std::string velocity_key;
  double default_value = 0;
  bool pressure_ok = false;
  switch (s.kind) {
    case GeometryKind::pipe:
    case GeometryKind::channel:
      velocity_key = "bulk_velocity_m_per_s", default_value = 1.0, pressure_ok = true;
      break;
    case GeometryKind::efa:
    case GeometryKind::efa3d:
      velocity_key = "bulk_velocity_m_per_s", default_value = 1.0;
      break;
    case GeometryKind::het:
      velocity_key = "hole_velocity_m_per_s", default_value = 2.5, pressure_ok = true;
      break;
    case GeometryKind::jet:
      velocity_key = "nozzle_velocity_m_per_s", default_value = 4.0;
      break;
    case GeometryKind::bet:
      default_value = 5.68e-3;  // flow_rate_m3_per_s, SPEC §5.4
      break;
  }
  std::vector<std::string> valid;
  if (!velocity_key.empty()) valid.push_back(velocity_key);
  valid.push_back("flow_rate_m3_per_s");
  if (pressure_ok) valid.push_back("pressure_drop_pa");
  const std::vector<std::string> all{"bulk_velocity_m_per_s", "hole_velocity_m_per_s",
                                     "nozzle_velocity_m_per_s", "flow_rate_m3_per_s", "pressure_drop_pa"};
  std::vector<std::string> given;
  for (const auto& k : all)
    if (f.has(k)) {
      if (std::find(valid.begin(), valid.end(), k) == valid.end())
        throw f.error(k,
                      "a driving quantity the " + std::string(to_string(s.kind)) + " geometry does not take",
                      "one of: " + core::join(valid));
      given.push_back(k);
    }
  if (given.size() > 1)
    throw f.error(given[1], "both " + given[0] + " and " + given[1], "exactly one driving quantity");
  const std::string key = given.empty() ? valid.front() : given.front();
  const double value = f.get_positive_or(key, default_value);
  if (key == "flow_rate_m3_per_s") {
    s.reference_velocity = value / a_ref;
  } else if (key == "pressure_drop_pa") {
    s.pressure_drop = value;
    // The estimate that sizes the wall cells and starts the flow: Darcy-Weisbach over the duct
    // (HET: over the hole, with an entry loss 0.5 and an exit loss 1 velocity head).
    if (s.kind == GeometryKind::pipe)
      s.reference_velocity =
          velocity_from_pressure_drop(value, s.density, s.nu, s.pipe.diameter, s.pipe.length, 0.0);
    else if (s.kind == GeometryKind::channel)
      s.reference_velocity =
          velocity_from_pressure_drop(value, s.density, s.nu, 2 * s.channel.height, s.channel.length, 0.0);
    else
      s.reference_velocity = velocity_from_pressure_drop(value, s.density, s.nu, s.het.hole_diameter,
                                                         s.het.specimen_length, 1.5);
  } else {
    s.reference_velocity = value;
  }
  s.inlet_velocity = s.reference_velocity * a_ref / a_in;
  const double re = s.reference_velocity * s.reference_length / s.nu;

  // [turbulence]
  const core::Section t = root.section_or_empty("turbulence");
  s.turbulence_model = t.get_model_or("model", turbulence_models(), re < 2300 ? "laminar" : "k_epsilon");
  s.intensity = t.get_in_range_or("intensity", 1e-4, 0.5, 0.05);
  s.length_scale = t.get_positive_or("length_scale_mm", 0.07 * inlet_size * 1e3) * 1e-3;
  s.turbulence.roughness_constant = t.get_positive_or("roughness_constant", s.turbulence.roughness_constant);
  s.turbulence.production = read_production(t);  // Kato & Launder (1993) or the strain form

  // [boundary.soil] and [boundary.walls]: the soil's k_s on the `soil` patch, the other walls
  // (nozzle, tank, rods, chambers, the EFA's steel floor) smooth unless [boundary.walls] says
  // otherwise - the dissertation's RH is the roughness of the soil only (§3.2).
  const core::Section boundary = root.section_or_empty("boundary");
  s.soil_roughness = boundary.section_or_empty("soil").get_non_negative_or("roughness_height_mm", 0.0) * 1e-3;
  s.wall_roughness =
      boundary.section_or_empty("walls").get_non_negative_or("roughness_height_mm", 0.0) * 1e-3;
  s.turbulence.roughness_height = s.wall_roughness;
  s.turbulence.patch_roughness = {{"soil", s.soil_roughness}};

  s.mesh_controls = mesh::MeshControls::from_section(root.section_or_empty("mesh"));

  // [solver] defaults by geometry. Ducts (pipe, channel, EFA): SIMPLEC (OpenFOAM `consistent
  // yes`, alpha_U 0.9, alpha_p 1) with upwind convection: the flow is aligned with the grid and
  // developed, so the convection term and the scheme's error are nearly zero, and with SIMPLE /
  // linear-upwind the EFA's pressure residual stalled at 1e-2 and diverged near the sample's edge
  // after 100 iterations. JET: SIMPLEC with linear-upwind, the turbulence equations relaxed by 0.9
  // and the momentum solved with DILU-preconditioned BiCGStab: from rest to 1e-4 in 546 iterations
  // against SIMPLE 0.7/0.3's 1199 (SIMPLEC's divergence in the nozzle contraction was a missing
  // non-orthogonal term, fixed; docs/validation.md §7 "Solver speed"); the start-up below stays,
  // shortened to 30 iterations (without it SIMPLEC diverged at iteration 6-8 in the tank). HET, BET: SIMPLE
  // (alpha_U 0.7, alpha_p 0.3) with linear-upwind (the turns and the recirculations are not grid-aligned),
  // not re-tested with SIMPLEC.
  const core::Section so = root.section_or_empty("solver");
  SimpleControls& c = s.controls;
  const bool duct = is_duct(s.kind), jet = s.kind == GeometryKind::jet;
  // The JET's algorithm and relaxation defaults depend on whether the case chose them (below: the
  // SIMPLE fallback only when it did not), so they are not written into the resolved case: a run
  // resumed from its case.resolved.toml (erosim run --resume) must make the same choice.
  const auto bool_unrecorded = [&](const core::Section& sec, const char* name, bool fallback) {
    return jet ? (sec.has(name) ? sec.get_bool(name) : fallback) : sec.get_bool_or(name, fallback);
  };
  const auto relaxation_unrecorded = [&](const core::Section& sec, const char* name, double fallback) {
    return jet ? (sec.has(name) ? sec.get_in_range(name, 0.05, 1.0) : fallback)
               : sec.get_in_range_or(name, 0.05, 1.0, fallback);
  };
  c.consistent = bool_unrecorded(so, "consistent", duct || jet);
  // SIMPLEC's momentum matrix (alpha_U 0.9) is less diagonally dominant: BiCGStab needed 9-13
  // Jacobi-preconditioned iterations per component on the JET, 2 with DILU.
  if (jet && c.consistent) c.u_solver.preconditioner = "dilu";
  s.turbulence.alpha = relaxation_unrecorded(t, "alpha", jet && c.consistent ? 0.9 : s.turbulence.alpha);
  c.alpha_u = relaxation_unrecorded(so, "alpha_u", c.consistent ? 0.9 : 0.7);
  c.alpha_p = relaxation_unrecorded(so, "alpha_p", c.consistent ? 1.0 : 0.3);
  const std::string conv =
      so.get_choice_or("convection", {"linear_upwind", "upwind"}, duct ? "upwind" : "linear_upwind");
  c.convection = conv == "upwind" ? Convection::upwind : Convection::linear_upwind;
  const std::int64_t it = so.get_int_or("max_iterations", 3000);
  if (it < 1) throw so.error("max_iterations", fmt::format("{}", it), "at least 1 iteration");
  c.max_iterations = static_cast<int>(std::min<std::int64_t>(it, 10000000));
  c.tolerance = so.get_positive_or("tolerance", 1e-4);
  c.transposed_stress = so.get_bool_or("transposed_stress", c.transposed_stress);
  s.allow_unconverged = so.get_bool_or("allow_unconverged", false);
  // JET with SIMPLEC: 30 start-up iterations (the outlet is inlet-outlet, below). At 0.7 x the
  // factors the jet front hardly moves (peak soil shear 0.1 Pa after 100 iterations), so 100 of
  // them only delayed it: 546 -> 509 iterations on the default JET, 385 -> 346 on the scour demo's
  // mesh, 393 -> 326 at refinement 0.6, the same peaks (docs/validation.md §7 "Solver speed").
  // Without a start-up SIMPLEC diverged at iteration 6 (in the tank), with it or without the
  // inlet-outlet outlet.
  const int startup_default = duct ? 0 : (jet && c.consistent ? 30 : 100);
  s.startup_iterations = static_cast<int>(so.get_int_or("startup_iterations", startup_default));
  if (s.startup_iterations < 0)
    throw so.error("startup_iterations", fmt::format("{}", s.startup_iterations), ">= 0 iterations");
  s.startup_relaxation = so.get_in_range_or("startup_relaxation", 0.05, 1.0, 0.7);
  // SIMPLEC on the JET diverged on the refinement 1.5 mesh and with alpha_U 0.8 (the outlet's
  // backflow, docs/validation.md §7 "Solver speed"), where SIMPLE 0.7/0.3 converges: fall back.
  s.simple_fallback = jet && c.consistent && !so.has("consistent");
  if (s.simple_fallback) {
    SimpleControls& fb = s.fallback_controls;
    fb = c;
    fb.consistent = false;
    fb.alpha_u = so.has("alpha_u") ? c.alpha_u : 0.7;
    fb.alpha_p = so.has("alpha_p") ? c.alpha_p : 0.3;
    fb.u_solver.preconditioner = SimpleControls{}.u_solver.preconditioner;
    s.fallback_turbulence_alpha = t.has("alpha") ? s.turbulence.alpha : TurbulenceOptions{}.alpha;
    s.fallback_startup_iterations = so.has("startup_iterations") ? s.startup_iterations : 100;
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Mesh

mesh::Mesh make_geometry_mesh(const GeometryFlowSetup& s) {
  // Wall-cell height from the friction velocity of a duct at the reference velocity and length
  // (mesh::first_cell_height); the JET's wall jet and the BET's turning flow shear the soil about
  // as much (0.2-0.35 m/s friction velocities at the SPEC conditions), so the same estimate holds.
  double first = mesh::first_cell_height(s.mesh_controls, s.reference_velocity, s.reference_length, s.nu,
                                         std::max(s.soil_roughness, s.wall_roughness));
  // On a rough wall the sand-grain roughness function shifts the log law, valid above the grains
  // (y > k_s); the smooth wall's y+ ~ 1 cell (micrometres) lies inside the grains. Without a given
  // first_cell_mm the wall cell is therefore at least k_s high (centre at k_s / 2). (Wall cells of
  // a few micrometres under k_s = 3 mm also made the wall function return NaN.)
  if (!s.mesh_controls.first_cell_m && std::max(s.soil_roughness, s.wall_roughness) > 0)
    first = std::max(first, std::max(s.soil_roughness, s.wall_roughness));
  switch (s.kind) {
    case GeometryKind::pipe:
      return mesh::make_pipe_mesh(s.pipe, s.mesh_controls, first);
    case GeometryKind::channel:
      return mesh::make_channel_mesh(s.channel, s.mesh_controls, first);
    case GeometryKind::efa:
      return mesh::make_efa2d_mesh(s.efa, s.mesh_controls, first);
    case GeometryKind::efa3d:
      return mesh::make_efa3d_mesh(s.efa, s.mesh_controls, first);
    case GeometryKind::het:
      return mesh::make_het_mesh(s.het, s.mesh_controls, first);
    case GeometryKind::jet:
      return mesh::make_jet_mesh(s.jet, s.mesh_controls, first);
    case GeometryKind::bet:
      return mesh::make_bet_mesh(s.bet, s.mesh_controls, first);
  }
  throw std::logic_error("make_geometry_mesh: unknown kind");
}

// ---------------------------------------------------------------------------------------------
// The flow

GeometryFlow::GeometryFlow(const GeometryFlowSetup& setup) : setup_(setup) {
  mesh_ = std::make_unique<mesh::Mesh>(make_geometry_mesh(setup_));
  mesh::require_valid(mesh::check_mesh(*mesh_), fmt::format("{} mesh", to_string(setup_.kind)));
  fv_ = std::make_unique<FvMesh>(*mesh_);
  flow_ = std::make_unique<IncompressibleFlow>(*fv_, setup_.nu);
  IncompressibleFlow& fl = *flow_;
  const GeometryKind kind = setup_.kind;
  const bool laminar = setup_.turbulence_model == "laminar";

  // ---- boundary conditions ----
  // Inlet: ducts (pipe, channel, EFA) get a fully developed profile, so the whole length is
  // developed flow (an EFA's 1.2 m is 24 heights, too short to develop a uniform inlet fully):
  // the 1/7 power law across each wall-normal direction for turbulent flow (Schlichting), the
  // parabola for laminar flow, scaled so that the inlet flux is exactly U_b A. The HET, JET and BET
  // inlets are uniform: their chambers, supply pipe and rod bore lie upstream of a contraction or
  // a turn that sets the flow the soil sees.
  const double Ub = setup_.inlet_velocity;
  if (setup_.pressure_drop > 0) {
    fl.set_pressure_outlet("inlet", setup_.pressure_drop / setup_.density);  // kinematic pressure
  } else if (is_duct(kind)) {
    std::function<double(const Vec3&)> shape;
    auto law = [laminar](double eta) {  // eta: 0 at the wall, 1 at the centre
      eta = std::clamp(eta, 0.0, 1.0);
      return laminar ? eta * (2 - eta) : std::pow(eta, 1.0 / 7.0);
    };
    if (kind == GeometryKind::pipe) {
      const double R = 0.5 * setup_.pipe.diameter;
      shape = [=](const Vec3& x) { return law(1 - radius(x) / R); };
    } else if (kind == GeometryKind::channel) {
      const double h = 0.5 * setup_.channel.height;
      shape = [=](const Vec3& x) { return law(1 - std::abs(x.y - h) / h); };
    } else if (kind == GeometryKind::efa) {
      const double h = 0.5 * setup_.efa.channel_height;
      shape = [=](const Vec3& x) { return law(1 - std::abs(x.y - h) / h); };
    } else {
      const double h = 0.5 * setup_.efa.channel_height, w = 0.5 * setup_.efa.channel_width;
      shape = [=](const Vec3& x) { return law(1 - std::abs(x.y - w) / w) * law(1 - std::abs(x.z - h) / h); };
    }
    const auto& P = mesh_->patches()[mesh_->find_patch("inlet")];
    double q = 0, a = 0;
    for (label fc = P.start; fc < P.end(); ++fc) {
      const double area = mesh_->face_mag_areas()[fc];
      q += shape(mesh_->face_centres()[fc]) * area, a += area;
    }
    const double scale = Ub * a / q;
    fl.set_velocity_inlet("inlet", [=](const Vec3& x) { return Vec3{scale * shape(x), 0, 0}; });
  } else {
    // JET and BET: the flow enters in -x (down the supply pipe, down the rods); HET in +x.
    const double sign = kind == GeometryKind::het ? 1.0 : -1.0;
    fl.set_velocity_inlet("inlet", Vec3{sign * Ub, 0, 0});
  }
  fl.set_pressure_outlet("outlet", 0.0);
  // JET: the outlet (the top of the tank) lets water out freely but nothing in: where the flux
  // enters, U is fixed at rest (OpenFOAM inletOutlet). With a zero-gradient velocity there, inflow
  // at the outlet grew from 6e-5 to 1.2e-3 m^3/s in two iterations before SIMPLEC diverged there
  // (docs/validation.md §7). The converged JET has no inflow at the outlet: the same solution.
  if (kind == GeometryKind::jet) fl.U.set_inlet_outlet("outlet", Vec3{});

  // ---- initial fields: ducts and the HET hole start at their mean velocity, the tanks at rest ----
  const auto& C = mesh_->cell_centres();
  for (label c = 0; c < fv_->n_cells(); ++c) {
    Vec3 u{};
    if (is_duct(kind)) u = Vec3{Ub, 0, 0};
    if (kind == GeometryKind::het)
      u = Vec3{(C[c].x > 0 && C[c].x < setup_.het.specimen_length) ? setup_.reference_velocity : Ub, 0, 0};
    fl.U.cells[c] = u;
  }
  fl.U.correct_boundary();

  // ---- turbulence, by registry name ----
  turbulence_ = turbulence_models().create(setup_.turbulence_model, fl, setup_.turbulence);
  // Interior from the reference velocity (the jet / hole / bulk velocity), inlet from the inlet
  // velocity: k = 1.5 (I U)^2, eps = C_mu^{3/4} k^{3/2} / l, omega = k^{1/2} / (C_mu^{1/4} l).
  turbulence_->initialise(setup_.reference_velocity, setup_.intensity, setup_.length_scale);
  if (setup_.pressure_drop <= 0) {
    const double k_in = 1.5 * std::pow(setup_.intensity * Ub, 2);
    if (!fix_inflow_turbulence(*turbulence_, "inlet", k_in, setup_.length_scale) && !laminar) {
      core::Logger::global().warn_once(
          "geometry_flow_turbulence_inlet",
          fmt::format("turbulence model '{}': the inlet keeps the model's default (zero-gradient) turbulence",
                      setup_.turbulence_model));
    }
  }
  if (laminar && std::max(setup_.soil_roughness, setup_.wall_roughness) > 0)
    core::Logger::global().warn_once("geometry_flow_laminar_rough",
                                     "laminar flow: [boundary.soil] roughness_height_mm has no effect");
}

GeometryFlow::~GeometryFlow() = default;

GeometryFlowResult GeometryFlow::solve(const std::function<void(const ResidualRecord&)>& monitor) {
  // The starting state (the cold one, or the warm fields of the last solve), kept for a repeat.
  IncompressibleFlow& fl = *flow_;
  const auto U0 = fl.U.cells;
  const auto p0 = fl.p.cells;
  const auto phi0 = fl.phi;
  const auto nut0 = fl.nu_t;
  const auto nutb0 = fl.nu_t_boundary;
  const std::vector<ScalarField*> turb = turbulence_->transported_fields();
  std::vector<std::vector<double>> turb0;
  for (ScalarField* f : turb) turb0.push_back(f->cells);
  const bool was_solved = solved_once_;
  auto reset = [&] {
    fl.U.cells = U0, fl.p.cells = p0, fl.phi = phi0, fl.nu_t = nut0, fl.nu_t_boundary = nutb0;
    fl.U.correct_boundary(), fl.p.correct_boundary();
    for (std::size_t i = 0; i < turb.size(); ++i) turb[i]->cells = turb0[i], turb[i]->correct_boundary();
    solved_once_ = was_solved;
  };
  core::Stopwatch clock;
  if (setup_.simple_fallback) {
    GeometryFlowResult r;
    bool diverged = false;
    try {
      r = solve_once(monitor);
    } catch (const core::NumericalError& e) {
      diverged = true;
      core::log_warning(
          "{} flow: SIMPLEC diverged ({}); solving again from the same start with SIMPLE (alpha_U "
          "{}, alpha_p {}). Set [solver] consistent to choose the algorithm.",
          to_string(setup_.kind), e.what(), setup_.fallback_controls.alpha_u,
          setup_.fallback_controls.alpha_p);
    }
    // SIMPLEC is the cold solve's accelerator only: the warm re-solves of the scour loop (small
    // changes of the geometry) keep SIMPLE, as before; a warm SIMPLEC re-solve diverged at the
    // stagnation point of a deformed crater mesh in the scour demo.
    setup_.controls = setup_.fallback_controls;
    setup_.turbulence.alpha = setup_.fallback_turbulence_alpha;
    turbulence_->set_relaxation(setup_.fallback_turbulence_alpha);
    setup_.startup_iterations = setup_.fallback_startup_iterations;
    setup_.simple_fallback = false;
    if (!diverged) return r;
    reset();
  }
  // Above all a warm re-solve (the scour loop's moved or regenerated mesh, or the first solve of a
  // resumed run from the checkpoint's fields). With the set factors it diverged
  // at iteration 7 on the 40-minute JET: on a regenerated mesh whose first column of cells
  // leans along a needle of uneroded soil on the axis (85-89 deg non-orthogonality; docs/
  // validation.md §8 "The 40-minute JET"), from the converged fields of the previous geometry.
  // Repeat from those fields with SIMPLE, first-order upwind convection and smaller relaxation
  // (0.3/0.1 converged there in 255 iterations where 0.5/0.2 diverged at iteration 20); the set
  // controls come back for the next solve.
  const SimpleControls set = setup_.controls;
  const double set_alpha = setup_.turbulence.alpha;
  struct Stage {
    double alpha_u, alpha_p, alpha_t;
  };
  const Stage stages[] = {{0.5, 0.2, 0.5}, {0.3, 0.1, 0.5}};
  std::string first_error;
  try {
    GeometryFlowResult r = solve_once(monitor);
    r.wall_time_s = clock.seconds();
    return r;
  } catch (const core::NumericalError& e) {
    first_error = e.what();
  }
  std::string last_error = first_error;
  for (const Stage& st : stages) {
    if (!set.consistent && st.alpha_u >= set.alpha_u && st.alpha_p >= set.alpha_p &&
        set.convection == Convection::upwind)
      continue;  // not more robust than what just diverged
    core::log_warning(
        "{} flow: the warm re-solve diverged ({}); solving again from the fields it started with, with "
        "SIMPLE, upwind convection, alpha_U {}, alpha_p {}, turbulence alpha {}",
        to_string(setup_.kind), last_error, st.alpha_u, st.alpha_p, st.alpha_t);
    reset();
    SimpleControls c = set;
    c.consistent = false;
    c.convection = Convection::upwind;
    c.alpha_u = std::min(st.alpha_u, set.alpha_u);
    c.alpha_p = std::min(st.alpha_p, set.alpha_p);
    c.u_solver.preconditioner = SimpleControls{}.u_solver.preconditioner;
    setup_.controls = c;
    setup_.turbulence.alpha = std::min(st.alpha_t, set_alpha);
    turbulence_->set_relaxation(setup_.turbulence.alpha);
    bool ok = false;
    GeometryFlowResult r;
    try {
      r = solve_once(monitor);
      ok = true;
    } catch (const core::NumericalError& e) {
      last_error = e.what();
    }
    setup_.controls = set;
    setup_.turbulence.alpha = set_alpha;
    turbulence_->set_relaxation(set_alpha);
    if (ok) {
      r.wall_time_s = clock.seconds();
      return r;
    }
  }
  reset();
  throw core::NumericalError(fmt::format(
      "{} (and again from the same start with SIMPLE, upwind convection and alpha_U/alpha_p down to "
      "{}/{}: {})",
      first_error, stages[1].alpha_u, stages[1].alpha_p, last_error));
}

GeometryFlowResult GeometryFlow::solve_once(const std::function<void(const ResidualRecord&)>& monitor) {
  core::Stopwatch clock;
  GeometryFlowResult out;
  const double u_limit = 100.0 * std::max(setup_.reference_velocity, setup_.inlet_velocity);
  const ScalarField* k_field = turbulence_->turbulent_kinetic_energy();
  auto guard = [&](const ResidualRecord& r) {
    // Divergence is caught before the residuals overflow: a velocity 100 x the fastest the case
    // can have (no steady flow here accelerates the fluid beyond its nozzle / hole / bulk
    // velocity by more than a few times), or a non-finite turbulence quantity.
    const Mesh& m = *mesh_;
    auto fail = [&](const char* field, label c, double v) {
      const Vec3 x = m.cell_centres()[c];
      throw core::NumericalError(fmt::format(
          "{} flow diverged at SIMPLE iteration {}: field '{}' = {:.4g} in cell {} at ({:.4g}, {:.4g}, "
          "{:.4g}) mm. Try smaller [solver] alpha_u and alpha_p (SIMPLE: 0.5 and 0.2), consistent = false, "
          "convection = \"upwind\", or a finer/better [mesh] there.",
          to_string(setup_.kind), r.iteration, field, v, c, x.x * 1e3, x.y * 1e3, x.z * 1e3));
    };
    for (label c = 0; c < fv_->n_cells(); ++c) {
      const double u = norm(flow_->U.cells[c]);
      if (!(u < u_limit)) fail("U", c, u);
      if (!std::isfinite(flow_->nu_t[c])) fail("nu_t", c, flow_->nu_t[c]);
      if (k_field && !std::isfinite(k_field->cells[c])) fail("k", c, k_field->cells[c]);
    }
    const label ni = fv_->n_internal();
    for (label f = ni; f < fv_->n_faces(); ++f)
      if (!std::isfinite(flow_->nu_t_boundary[f - ni]))
        fail("nu_t (wall function)", m.owner()[f], flow_->nu_t_boundary[f - ni]);
    if (monitor) monitor(r);
  };
  // Cold start: the first `startup_iterations` run with the relaxation factors scaled by
  // startup_relaxation (alpha_U 0.7 -> 0.5, alpha_p 0.3 -> 0.2 by default), while the jet or the
  // turning flow establishes itself from rest; the JET at refinement 0.6 diverged in the tank
  // within 15 iterations without it. Warm starts (the scour loop) go straight to the set factors.
  int offset = 0;
  if (!solved_once_ && setup_.startup_iterations > 0) {
    SimpleControls start = setup_.controls;
    start.alpha_u *= setup_.startup_relaxation;
    start.alpha_p *= setup_.startup_relaxation;
    start.max_iterations = std::min(setup_.startup_iterations, setup_.controls.max_iterations);
    start.tolerance = 0;  // never "converged" during the start-up
    const SimpleResult first = flow_->solve_steady(start, guard);
    offset = first.iterations;
    out.solve.history = first.history;
  }
  solved_once_ = true;
  if (offset < setup_.controls.max_iterations) {
    SimpleControls rest = setup_.controls;
    rest.max_iterations -= offset;
    auto shifted = [&](const ResidualRecord& r) {
      ResidualRecord q = r;
      q.iteration += offset;
      guard(q);
    };
    SimpleResult second = flow_->solve_steady(rest, shifted);
    for (auto& h : second.history) h.iteration += offset;
    out.solve.history.insert(out.solve.history.end(), second.history.begin(), second.history.end());
    out.solve.iterations = offset + second.iterations;
    out.solve.converged = second.converged;
  } else {
    out.solve.iterations = offset;
  }
  out.wall_time_s = clock.seconds();
  out.reynolds = setup_.reference_velocity * setup_.reference_length / setup_.nu;

  if (setup_.kind == GeometryKind::pipe || setup_.kind == GeometryKind::channel) {
    // Bulk velocity from the outlet flux (it is the inlet's for a velocity inlet; the result for a
    // pressure drop), and the Darcy friction factor f = 8 tau / (rho U_b^2) from the mean
    // streamwise wall shear over the downstream half, away from the inlet's adjustment.
    const auto& P = mesh_->patches()[mesh_->find_patch("outlet")];
    double q = 0, a = 0;
    for (label fc = P.start; fc < P.end(); ++fc) q += flow_->phi[fc], a += mesh_->face_mag_areas()[fc];
    const double ub = q / a;
    const double L = setup_.kind == GeometryKind::pipe ? setup_.pipe.length : setup_.channel.length;
    double tau = 0, aw = 0;
    for (const auto& prof : soil_shear())
      for (const auto& pt : prof.points)
        if (mesh_->face_centres()[pt.face].x > 0.5 * L) tau += pt.shear_stress * pt.area, aw += pt.area;
    if (aw > 0 && ub > 0) out.friction_factor = 8 * (tau / aw) / (setup_.density * ub * ub);
    out.reynolds = ub * setup_.reference_length / setup_.nu;
  }
  return out;
}

void GeometryFlow::move_points(std::vector<Vec3> points) {
  // Mesh::move_points recomputes the geometry and clears the cached wall distance (recomputed on
  // next use by the two-layer zone); FvMesh::update refreshes normals, wedge transforms and the
  // non-orthogonal corrections. The turbulence models keep no geometry of their own (u_tau is
  // recomputed in every correct()); the fields stay cell by cell.
  mesh_->move_points(std::move(points));
  mesh::require_valid(mesh::check_mesh(*mesh_),
                      fmt::format("{} mesh after moving its points", to_string(setup_.kind)));
  fv_->update();
  // Fixed-value boundary values defined by position (inlet profiles) do not move: the inlet is
  // not soil. The wall-face fluxes stay zero; the others are recomputed by the solver.
}

std::vector<label> GeometryFlow::soil_faces() const {
  std::vector<label> out;
  const int p = mesh_->find_patch("soil");
  if (p < 0) return out;
  const auto& P = mesh_->patches()[p];
  for (label f = P.start; f < P.end(); ++f) out.push_back(f);
  return out;
}

std::vector<SoilShearProfile> GeometryFlow::soil_shear() const {
  const Mesh& m = *mesh_;
  auto point = [&](label f, double position, const Vec3& direction) {
    SoilShearPoint p;
    p.face = f;
    p.position = position;
    p.shear_vector = turbulence_->wall_shear_stress(f, setup_.density);
    p.shear_stress = dot(p.shear_vector, direction);
    p.area = m.face_mag_areas()[f];
    return p;
  };
  auto radial_dir = [](const Vec3& x) {
    const double r = radius(x);
    return r > 0 ? Vec3{0, x.y / r, x.z / r} : Vec3{0, 1, 0};
  };
  auto sorted = [](SoilShearProfile p) {
    std::stable_sort(p.points.begin(), p.points.end(), [](const SoilShearPoint& a, const SoilShearPoint& b) {
      return a.position < b.position;
    });
    return p;
  };
  std::vector<SoilShearProfile> out;
  const auto& Cf = m.face_centres();
  switch (setup_.kind) {
    case GeometryKind::jet: {
      SoilShearProfile p{"soil", {}};
      for (label f : soil_faces()) p.points.push_back(point(f, radius(Cf[f]), radial_dir(Cf[f])));
      out.push_back(sorted(std::move(p)));
      break;
    }
    case GeometryKind::bet: {
      const mesh::BetSoilFaces parts = mesh::split_bet_soil(m);
      SoilShearProfile bottom{"bottom", {}}, side{"side", {}};
      for (label f : parts.bottom) bottom.points.push_back(point(f, radius(Cf[f]), radial_dir(Cf[f])));
      for (label f : parts.side) side.points.push_back(point(f, Cf[f].x, Vec3{1, 0, 0}));
      out.push_back(sorted(std::move(bottom)));
      out.push_back(sorted(std::move(side)));
      break;
    }
    default: {
      // Downstream distance: from the inlet (pipe, channel), the hole entry (HET, x = 0 there) or
      // the sample's upstream edge (EFA). The channel's profile is its bottom wall (y < H/2; the
      // top wall mirrors it).
      double x0 = 0;
      if (setup_.kind == GeometryKind::efa || setup_.kind == GeometryKind::efa3d)
        x0 = setup_.efa.sample_position - 0.5 * setup_.efa.sample_diameter;
      SoilShearProfile p{"soil", {}};
      for (label f : soil_faces()) {
        if (setup_.kind == GeometryKind::channel && Cf[f].y > 0.5 * setup_.channel.height) continue;
        p.points.push_back(point(f, Cf[f].x - x0, Vec3{1, 0, 0}));
      }
      out.push_back(sorted(std::move(p)));
      break;
    }
  }
  return out;
}

std::vector<double> GeometryFlow::boundary_shear_magnitude() const {
  const label ni = fv_->n_internal();
  std::vector<double> out(fv_->n_boundary(), 0.0);
  for (label f = ni; f < fv_->n_faces(); ++f)
    if (fv_->type(f) == PatchType::wall)
      out[f - ni] = norm(turbulence_->wall_shear_stress(f, setup_.density));
  return out;
}

void GeometryFlow::write_vtk(const std::string& path) const {
  const label nc = fv_->n_cells(), ni = fv_->n_internal();
  std::vector<double> U(3 * static_cast<std::size_t>(nc)), p(nc), wall_shear(nc, 0.0), y_plus(nc, 0.0);
  for (label c = 0; c < nc; ++c) {
    for (int k = 0; k < 3; ++k) U[3 * c + k] = flow_->U.cells[c][k];
    p[c] = flow_->p.cells[c] * setup_.density;  // Pa (the solver's p is kinematic)
  }
  // Wall cells carry the shear stress magnitude and y+ of their wall face (the largest if several).
  const std::vector<double> tau = boundary_shear_magnitude();
  for (label f = ni; f < fv_->n_faces(); ++f) {
    if (fv_->type(f) != PatchType::wall) continue;
    const label c = mesh_->owner()[f];
    wall_shear[c] = std::max(wall_shear[c], tau[f - ni]);
    y_plus[c] = std::max(y_plus[c], turbulence_->y_plus(f));
  }
  std::vector<mesh::CellField> fields{{"U", U, 3},
                                      {"p", p, 1},
                                      {"nu_t", flow_->nu_t, 1},
                                      {"wall_shear_stress", wall_shear, 1},
                                      {"y_plus", y_plus, 1}};
  if (const auto* ke = dynamic_cast<const KEpsilonBase*>(turbulence_.get())) {
    fields.push_back({"k", ke->k.cells, 1});
    fields.push_back({"epsilon", ke->epsilon.cells, 1});
  } else if (const auto* kw = dynamic_cast<const KOmegaSST*>(turbulence_.get())) {
    fields.push_back({"k", kw->k.cells, 1});
    fields.push_back({"omega", kw->omega.cells, 1});
  }
  mesh::write_mesh_vtu(path, *mesh_, fields);
}

}  // namespace erosim::cfd
