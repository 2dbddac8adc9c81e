#pragma once
// Steady RANS flow in one of the erosion-test geometries (SPEC §5.3), set up from a case file:
// the mesh from the generator of [geometry] kind, the boundary conditions the test implies, the
// turbulence model of [turbulence], the roughness of the soil from [boundary.soil]. This is what the
// `flow` case type runs once and the scour loop (src/erosim/scour) runs on every morphological step,
// after moving the mesh points, warm-started from the previous solution.
//
// Case-file tables read here (every key recorded, so unknown keys are rejected by the caller):
//   [geometry] kind = "pipe" | "channel" | "efa" | "efa3d" | "het" | "jet" | "bet", dimensions (_mm)
//   [fluid]    density_kg_per_m3 (1000), kinematic_viscosity_m2_per_s (1e-6)
//   [flow]     the driving quantity: bulk_velocity_m_per_s (pipe, channel, efa),
//              hole_velocity_m_per_s (het), nozzle_velocity_m_per_s (jet), flow_rate_m3_per_s (bet;
//              any geometry: converted with the inlet area), or pressure_drop_pa (pipe, channel, het)
//   [turbulence] model (default per geometry), intensity, length_scale_mm, roughness_constant
//   [boundary.soil] roughness_height_mm (k_s of the soil patch, default 0);
//   [boundary.walls] roughness_height_mm (k_s of every other wall: nozzle, tank, rods, chambers,
//              the EFA's steel floor; default 0, smooth).
//   [mesh]     MeshControls (first_cell_mm / target_y_plus, growth, refinement, wedge_angle_deg)
//   [solver]   max_iterations (3000), tolerance (1e-4), consistent (SIMPLEC), alpha_u, alpha_p,
//              convection ("linear_upwind" | "upwind"), allow_unconverged (false); defaults: ducts
//              (pipe, channel, EFA) SIMPLEC 0.9/1 with upwind, JET SIMPLEC 0.9/1 with
//              linear-upwind ([turbulence] alpha 0.9, DILU for the momentum) for the first solve,
//              SIMPLE 0.7/0.3 if that diverges and for the warm re-solves (simple_fallback),
//              HET/BET SIMPLE 0.7/0.3 with linear-upwind (see geometry_flow.cpp)
//
// Boundary conditions: ducts (pipe, channel, EFA) a fully developed inlet profile (1/7 power law
// turbulent, parabola laminar) scaled to the bulk velocity, or a fixed inlet pressure for a
// pressure drop; HET uniform inlet over the upstream chamber (+x); JET uniform inlet at the top of
// the supply pipe with U0 (d/D_supply)^2 (-x); BET uniform inlet at the top of the rod bore (-x),
// out through the annulus. Outlets: fixed pressure 0, zero-gradient velocity. Walls no-slip with
// the model's wall treatment. k_epsilon: inlet and initial k = 1.5 (I U)^2, eps = C_mu^0.75
// k^1.5 / l (inlet with the inlet velocity, interior with the reference velocity).
#include <memory>
#include <string>
#include <vector>

#include "erosim/cfd/simple.hpp"
#include "erosim/cfd/turbulence.hpp"
#include "erosim/core/config.hpp"
#include "erosim/mesh/generators.hpp"

namespace erosim::cfd {

enum class GeometryKind { pipe, channel, efa, efa3d, het, jet, bet };
std::string_view to_string(GeometryKind k);

/// Everything read from the case file, in SI. Built by from_config, which throws core::InputError
/// for every bad value (unknown kind with the valid names, inconsistent dimensions such as a nozzle
/// wider than the supply pipe or rods wider than the borehole, non-positive viscosity or velocity).
struct GeometryFlowSetup {
  GeometryKind kind = GeometryKind::jet;
  // one of these is used, by kind
  mesh::PipeGeometry pipe;
  mesh::ChannelGeometry channel;
  mesh::EfaGeometry efa;
  mesh::HetGeometry het;
  mesh::JetGeometry jet;
  mesh::BetGeometry bet;
  mesh::MeshControls mesh_controls;

  double density = 1000.0;  ///< kg/m^3
  double nu = 1e-6;         ///< m^2/s
  /// Mean velocity through the inlet (m/s) after converting the driving quantity; for a pressure
  /// drop the estimate used to size the mesh and initialise the flow.
  double inlet_velocity = 0.0;
  double pressure_drop = 0.0;       ///< Pa, > 0 when the flow is pressure driven
  double reference_velocity = 0.0;  ///< the velocity the Reynolds number is built on (nozzle, hole, bulk)
  double reference_length = 0.0;    ///< the length of that Reynolds number (nozzle, hole, hydraulic diameter)

  std::string turbulence_model;  ///< registry name
  TurbulenceOptions turbulence;  ///< roughness_height = wall_roughness, patch_roughness {soil}
  double soil_roughness = 0.0;   ///< k_s of the soil patch (m)
  double wall_roughness = 0.0;   ///< k_s of the other walls (m)
  double intensity = 0.05;       ///< inlet turbulence intensity
  double length_scale = 0.0;     ///< inlet turbulence length scale (m); 0 = 0.07 x inlet size

  SimpleControls controls;
  bool allow_unconverged = false;
  /// Cold start: this many iterations with the relaxation factors times startup_relaxation
  /// ([solver] startup_iterations: 30 for the JET with SIMPLEC, 100 for JET (SIMPLE), HET, BET,
  /// 0 for ducts; startup_relaxation 0.7).
  int startup_iterations = 0;
  double startup_relaxation = 0.7;
  /// JET with the SIMPLEC default ([solver] consistent not given): SIMPLEC runs the first solve
  /// only; if it diverges, that solve is repeated from the fields it started from with
  /// `fallback_controls` (SIMPLE, alpha_U 0.7, alpha_p 0.3 unless given, Jacobi momentum solver)
  /// and turbulence relaxation `fallback_turbulence_alpha` (0.7 unless given); later (warm) solves
  /// use those in any case.
  bool simple_fallback = false;
  SimpleControls fallback_controls;
  double fallback_turbulence_alpha = 0.7;
  int fallback_startup_iterations = 100;  ///< the fallback's start-up (100 unless given)

  /// Reads [geometry], [fluid], [flow], [turbulence], [boundary], [mesh], [solver] of `root`.
  static GeometryFlowSetup from_config(const core::Section& root);
};

/// One face of the soil boundary with its wall shear stress.
struct SoilShearPoint {
  mesh::label face = -1;
  double position = 0;      ///< m: radial distance (JET, BET bottom), height above the bottom
                            ///< (BET side), distance along the boundary from its upstream end otherwise
  double shear_stress = 0;  ///< Pa, signed: positive in the main flow direction along the boundary
                            ///< (radially outwards for the JET and the BET bottom, up the BET side,
                            ///< downstream otherwise); negative in recirculation
  Vec3 shear_vector;        ///< Pa, the traction the fluid exerts on the soil
  double area = 0;          ///< m^2, face area (of the wedge face for axisymmetric meshes)
};

/// A soil boundary profile: one list for most geometries, two for the BET ("bottom", "side").
struct SoilShearProfile {
  std::string name;                    ///< "soil", or "bottom" / "side" for the BET
  std::vector<SoilShearPoint> points;  ///< ordered by position
  double peak() const;                 ///< max shear_stress (signed, so the largest positive value)
  double peak_position() const;        ///< position of the peak (m)
  double mean() const;                 ///< area-weighted mean of shear_stress over the faces
};

struct GeometryFlowResult {
  SimpleResult solve;
  double wall_time_s = 0;
  double friction_factor = 0;  ///< pipe and channel: 8 tau_mean / (rho U_b^2); 0 otherwise
  double reynolds = 0;         ///< reference_velocity reference_length / nu
};

class GeometryFlow {
 public:
  /// Builds the mesh, the fields and the turbulence model; checks the mesh (inverted cells named).
  explicit GeometryFlow(const GeometryFlowSetup& setup);
  ~GeometryFlow();

  const GeometryFlowSetup& setup() const { return setup_; }
  const mesh::Mesh& mesh() const { return *mesh_; }
  IncompressibleFlow& flow() { return *flow_; }
  const IncompressibleFlow& flow() const { return *flow_; }
  TurbulenceModel& turbulence() { return *turbulence_; }

  /// Solve to convergence from the current fields (a warm start after the first call). Divergence
  /// throws core::NumericalError with the iteration, field and cell; non-convergence is reported in
  /// the result (the caller decides with setup().allow_unconverged). `monitor` sees each iteration.
  GeometryFlowResult solve(const std::function<void(const ResidualRecord&)>& monitor = {});

  /// Move the mesh points (same topology; the scour loop) and update every geometric quantity the
  /// solver caches (FvMesh, wall distance, turbulence wall data). Fields are kept cell by cell.
  void move_points(std::vector<Vec3> points);

  /// Wall shear stress along the soil boundary (the BET: "bottom" then "side").
  std::vector<SoilShearProfile> soil_shear() const;
  /// Ids of the faces of the `soil` patch, in patch order.
  std::vector<mesh::label> soil_faces() const;
  /// Wall shear stress magnitude on every boundary face (0 off walls), for VTK.
  std::vector<double> boundary_shear_magnitude() const;

  /// VTK of the cell fields (U, p, nu_t, k/epsilon or omega when present) on the current mesh.
  void write_vtk(const std::string& path) const;

 private:
  GeometryFlowSetup setup_;
  std::unique_ptr<mesh::Mesh> mesh_;
  std::unique_ptr<FvMesh> fv_;
  std::unique_ptr<IncompressibleFlow> flow_;
  std::unique_ptr<TurbulenceModel> turbulence_;
  bool solved_once_ = false;
  GeometryFlowResult solve_once(const std::function<void(const ResidualRecord&)>& monitor);
};

/// The mesh the setup describes (generators.hpp), without a flow.
mesh::Mesh make_geometry_mesh(const GeometryFlowSetup& setup);

}  // namespace erosim::cfd
