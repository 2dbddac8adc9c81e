#pragma once
// Parametric block-structured meshes of the erosion-test geometries (SPEC §5.3). Dimensions are
// read from the case file's [geometry] table in mm (keys as SPEC §5.3 names them, defaults from
// it) and stored in SI; [mesh] controls resolution. Every generator names the soil boundary
// `soil` (for the pipe and the channel the walls are the soil).
//
// Axisymmetric geometries (pipe, HET, JET, BET) are one-cell wedges about the x axis (x along the
// axis, y the radius); the channel and the EFA section are planar 2D meshes (x along the flow, y
// across); the 3D EFA is hexahedral (x along the flow, y across the width, z up).
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "erosim/core/config.hpp"
#include "erosim/mesh/block_mesh.hpp"
#include "erosim/mesh/mesh.hpp"

namespace erosim::mesh {

/// Resolution controls, [mesh] table:
///   first_cell_mm   height of the wall cells (given), or
///   target_y_plus   y+ of the first cell centre (default 1), from which the height is computed
///                   with the friction velocity estimated by a friction law (see first_cell_height);
///   growth          largest cell-to-cell expansion away from walls (default 1.15);
///   refinement      multiplies every cell count (default 1; 2 = twice as many cells per direction);
///   wedge_angle_deg wedge angle of axisymmetric meshes (default 5, as OpenFOAM recommends).
struct MeshControls {
  std::optional<double> first_cell_m;
  double target_y_plus = 1.0;
  double growth = 1.15;
  double refinement = 1.0;
  double wedge_angle_deg = 5.0;
  static MeshControls from_section(const core::Section& mesh);
};

/// Darcy friction factor for the first-cell estimate: 64/Re below Re = 2300, Haaland (1983)
/// 1/sqrt(f) = -1.8 log10[(eps/D / 3.7)^1.11 + 6.9/Re] above.
double estimate_friction_factor(double reynolds, double relative_roughness);
/// u_tau = U sqrt(f/8) with f from estimate_friction_factor(U L / nu, ks / L) (tau = f rho U^2 / 8).
double estimate_friction_velocity(double velocity, double length, double nu, double ks = 0.0);
/// Wall-cell height: the given one, or 2 y+ nu / u_tau (the cell centre at y+ of the target).
double first_cell_height(const MeshControls& c, double velocity, double length, double nu, double ks = 0.0);

/// Rows x columns of blocks in the (x, y) section. Column boundaries may move from one row
/// boundary to the next (y[i][j] at x[i]), which makes tapered blocks (a nozzle contraction).
/// `solid(i, j)` removes a block; `patch(i, j, side)` names a block side on the boundary (side 0:
/// y low, 1: x high, 2: y high, 3: x low).
struct StructuredLayout {
  std::vector<double> x;               ///< row boundaries, increasing
  std::vector<std::vector<double>> y;  ///< y[i] column boundaries at x[i], increasing in j
  std::vector<int> nx, ny;             ///< cells per row / column
  std::vector<double> gx, gy;          ///< simpleGrading per row / column
  std::function<bool(int, int)> solid = [](int, int) { return false; };
  std::function<std::string(int, int, int)> patch;
  BlockMesh2D build(const std::vector<std::pair<std::string, PatchType>>& patches) const;
};

// ---------------------------------------------------------------------------------------------
struct PipeGeometry {        ///< [geometry] kind = "pipe"
  double diameter = 0.1016;  ///< diameter_mm
  double length = 2.0;       ///< length_mm
  static PipeGeometry from_section(const core::Section& g);
};
/// Axisymmetric pipe: inlet x = 0, outlet x = length, wall `soil` at r = D/2. `axial_cells` 0 =
/// choose from the length (cells of about D/4 refined by the controls).
Mesh make_pipe_mesh(const PipeGeometry& g, const MeshControls& c, double first_cell, int radial_cells = 0,
                    int axial_cells = 0);

struct ChannelGeometry {   ///< [geometry] kind = "channel"
  double height = 0.0508;  ///< height_mm
  double length = 1.2;     ///< length_mm
  static ChannelGeometry from_section(const core::Section& g);
};
/// Plane channel (2D): inlet x = 0, outlet x = length, walls `soil` at y = 0 and y = H; cells
/// graded towards both walls (two blocks).
Mesh make_channel_mesh(const ChannelGeometry& g, const MeshControls& c, double first_cell,
                       int cross_cells = 0, int axial_cells = 0);

struct HetGeometry {                  ///< [geometry] kind = "het" (Wan & Fell hole erosion test; SPEC §5.3)
  double hole_diameter = 0.006;       ///< hole_diameter_mm
  double specimen_diameter = 0.1016;  ///< specimen_diameter_mm
  double specimen_length = 0.1164;    ///< specimen_length_mm
  double chamber_length = 0.05;       ///< chamber_length_mm: up- and downstream flow chambers
  static HetGeometry from_section(const core::Section& g);
};
/// HET: upstream chamber (inlet at its upstream end, full chamber diameter), the hole (wall
/// `soil`), downstream chamber (outlet); specimen end faces `specimen_ends`, chamber walls `chamber`.
/// x = 0 at the hole entry.
Mesh make_het_mesh(const HetGeometry& g, const MeshControls& c, double first_cell);
/// HET regenerated for an eroded hole (the scour loop's block-mesh regeneration, SPEC §6): the mesh
/// of the three-argument overload with the hole wall at r = hole_radius(x) for 0 <= x <= L (the
/// hole ends, and with them the chambers' column boundary, at hole_radius(0) and hole_radius(L)).
/// Same topology and point numbering as the flat mesh; see het_points_for_hole.
Mesh make_het_mesh(const HetGeometry& g, const MeshControls& c, double first_cell,
                   const std::function<double(double)>& hole_radius);
/// The points of `original` (a make_het_mesh of `g`, hole of the original diameter) with the hole
/// radius at x set to hole_radius(x) (> 0, < specimen radius): in the hole's radial column the
/// nodes are re-graded over the new radius with the original wall-cell height (the same number of
/// cells, geometric progression to the wall), in the chambers' outer column they are stretched
/// linearly between the hole edge and the chamber wall. Rows of constant x stay.
/// std::invalid_argument for a radius out of range.
std::vector<Vec3> het_points_for_hole(const HetGeometry& g, const Mesh& original,
                                      const std::function<double(double)>& hole_radius);

struct JetGeometry {  ///< [geometry] kind = "jet" (laboratory JET, Hanson & Hunt 2007; SPEC §5.3)
  double nozzle_diameter = 0.0064;    ///< nozzle_diameter_mm
  double nozzle_height = 0.033;       ///< nozzle_height_mm: nozzle exit to specimen surface
  double supply_diameter = 0.05;      ///< supply_diameter_mm
  double tank_diameter = 0.3048;      ///< tank_diameter_mm
  double tank_height = 0.3048;        ///< tank_height_mm
  double specimen_diameter = 0.1016;  ///< specimen_diameter_mm
  double nozzle_length = 0.0192;      ///< nozzle_length_mm: straight part above the exit (3 d)
  double contraction_length = 0.04;   ///< contraction_length_mm: cone from the supply pipe
  double wall_thickness = 0.001;      ///< wall_thickness_mm of the nozzle and supply pipe
  static JetGeometry from_section(const core::Section& g);
};
/// JET: x = 0 at the specimen surface (soil: r < specimen radius; `floor` beyond), the jet points
/// in -x. Inlet at the top of the supply pipe, outlet the annular top of the tank outside it,
/// `tank` side wall, `nozzle` the nozzle and pipe walls.
Mesh make_jet_mesh(const JetGeometry& g, const MeshControls& c, double first_cell);
/// JET regenerated for an eroded crater (the scour loop's block-mesh regeneration, SPEC §6): the
/// mesh of the three-argument overload with the soil at x = -soil_depth(r) for r < specimen radius
/// (depth >= 0 into the soil; 0 at the specimen edge). Same topology and point numbering as the
/// flat mesh; see jet_points_for_soil.
Mesh make_jet_mesh(const JetGeometry& g, const MeshControls& c, double first_cell,
                   const std::function<double(double)>& soil_depth);
/// The points of `original` (a make_jet_mesh of `g`, flat soil) with the soil at x = -depth(r):
/// every point under the nozzle exit (x < nozzle height, r < specimen radius) moves along -x by
/// depth(r) w(x), w = 1 in the wall-graded layer over the soil (0 <= x <= a, a = min(3 mm, h/3): the
/// layer, its first-cell height and its grading are carried down unchanged) and falling linearly
/// to 0 at the nozzle exit (the jet column is stretched). Columns of constant r stay, so no cell can
/// fold for any depth >= 0; the wall layer is measured along x, i.e. thinner by the cosine of the
/// crater slope normal to the wall. std::invalid_argument for a negative or non-finite depth.
std::vector<Vec3> jet_points_for_soil(const JetGeometry& g, const Mesh& original,
                                      const std::function<double(double)>& soil_depth);

struct EfaGeometry {  ///< [geometry] kind = "efa" (Briaud's Erosion Function Apparatus; SPEC §5.3)
  double channel_width = 0.1016;    ///< channel_width_mm (3D; the 2D section only checks it)
  double channel_height = 0.0508;   ///< channel_height_mm
  double channel_length = 1.2;      ///< channel_length_mm
  double sample_diameter = 0.0762;  ///< sample_diameter_mm
  /// sample_position_mm: inlet to the sample centre; default 2/3 of the length (800 mm of 1.2 m:
  /// about 15 channel heights of development ahead of the sample, 7 behind it).
  double sample_position = 0.8;
  static EfaGeometry from_section(const core::Section& g);
};
/// EFA centre-plane section (2D planar, one cell thick): inlet x = 0, outlet x = length, `top`
/// wall y = H, bottom wall y = 0 made of `bottom` (steel, up- and downstream of the sample) and
/// `soil` (the sample's diameter, centred at sample_position). Cells graded towards both walls
/// and, along x, towards the sample edges.
Mesh make_efa2d_mesh(const EfaGeometry& g, const MeshControls& c, double first_cell);
/// EFA in 3D (hexahedra): x along the flow, y across the width (0..W), z up (0..H). The sample
/// is a disc of the bottom wall (z = 0) centred at (sample_position, W/2), meshed by an O-grid
/// (a square core, a ring out to the circle, a ring out to the square of the channel width);
/// patches inlet, outlet, soil (the disc, a polygon of 4 x 32 x refinement chords inscribed
/// in the circle), bottom (rest of the bottom), top, sides (y = 0 and y = W).
Mesh make_efa3d_mesh(const EfaGeometry& g, const MeshControls& c, double first_cell);

struct BetGeometry {                 ///< [geometry] kind = "bet" (Briaud's Borehole Erosion Test; SPEC §5.3)
  double borehole_diameter = 0.1;    ///< borehole_diameter_mm
  double rod_inner_diameter = 0.04;  ///< rod_inner_diameter_mm
  double rod_outer_diameter = 0.07;  ///< rod_outer_diameter_mm (15 mm wall)
  double gap = 0.025;                ///< gap_mm: rod tip to borehole bottom (SPEC: 25, 75, 150)
  double depth = 0.5;                ///< depth_mm: modelled borehole (and rods) above the rod tip
  static BetGeometry from_section(const core::Section& g);
};
/// BET: x = 0 at the borehole bottom, x up the borehole (flow enters in -x). Inlet at the top of
/// the rod bore (x = gap + depth, r < rod inner radius), outlet the annulus top (rod outer
/// radius < r < borehole radius); `rods` the rod tip and rod walls; `soil` the borehole bottom
/// (x = 0) and side (r = borehole radius), one patch - split it with split_bet_soil.
Mesh make_bet_mesh(const BetGeometry& g, const MeshControls& c, double first_cell);

/// The eroded BET soil boundary in the section (the scour loop's block-mesh regeneration, SPEC §6):
/// the bottom at x = -depth(r) from the axis out to the corner, the side at r = Rb + enlargement(x)
/// from the corner up to the top (Rb the borehole radius), joined at the corner (where the bottom
/// meets the side) at x = -corner_depth, r = Rb + corner_enlargement. depth is called for
/// 0 <= r <= Rb + corner_enlargement, enlargement for -corner_depth <= x <= gap + depth; both
/// should meet the corner values at the corner.
struct BetSoilShape {
  double corner_depth = 0;                    ///< m below the original bottom
  double corner_enlargement = 0;              ///< m beyond the borehole radius
  std::function<double(double)> depth;        ///< bottom depth (m) at radius r
  std::function<double(double)> enlargement;  ///< side (radius) enlargement (m) at height x
  /// Spacing (m) of the boundary points next to the corner along the eroded boundary: 0 keeps the
  /// original mesh's distribution (the bottom's and the side's wall grading meet at the corner,
  /// points a first cell apart); > 0 grades the corner block's bottom and side points
  /// geometrically from this spacing at the corner (the cells' heights off the walls stay).
  double corner_spacing = 0;
  /// Optional: the corner block's soil as polylines (x, r), the bottom from r = ram (the middle of
  /// the annulus) to the corner and the side from the corner to x = hg (half the gap), used instead
  /// of depth and enlargement there (which are then called only for r <= ram and x >= hg): the
  /// corner's boundary need not be single-valued in r or x (a tooth of soil left by a lagging corner
  /// point undercuts). Both or neither; they must meet at the corner.
  std::vector<std::array<double, 2>> corner_bottom, corner_side;
};
/// BET regenerated for an eroded borehole: the mesh of the three-argument overload with the soil
/// moved to `shape`. Same topology and point numbering as the original mesh; see
/// bet_points_for_soil.
Mesh make_bet_mesh(const BetGeometry& g, const MeshControls& c, double first_cell, const BetSoilShape& shape);
/// The points of `original` (a make_bet_mesh of `g`, original borehole) with the soil moved to
/// `shape`. Away from the corner block (gap row 0 x side column 4) the construction is the JET's
/// and the HET's: under the rods and the bore (r <= ram, ram the middle of the annulus) the bottom
/// row's points move along -x by depth(r) w(x), w = 1 in the wall layer x <= hg/3 (hg half the gap:
/// the layer, its first cell and grading carried down unchanged) falling linearly to 0 at x = hg; up
/// the side (x >= hg) the side column's points move along r by enlargement(x) w(Rb - r), w = 1 in
/// the layer Rb - r <= (Rb - ram)/3, 0 at r = ram. In the corner block the boundary points are laid
/// along the eroded curve at the original (graded) fractions of its arc length, between the bottom
/// at r = ram and the corner and between the corner and the side at x = hg (or graded from
/// corner_spacing at the corner, with the same counts); each interior point is a
/// blend (1 - omega) Q_B + omega Q_S of the bottom-layer construction Q_B (displaced with the bottom
/// point of its column, along x) and the side-layer one Q_S (with the side point of its row, along
/// r), omega = A / (A + B), A = (v (1 - u/w))^2, B = (u (1 - v/hg))^2 (u, v the original distances
/// from the side and the bottom, w = Rb - ram): omega is 0 on the bottom and on the block's inner
/// edge, 1 on the side and on its top edge, and v^2 / (u^2 + v^2) near the corner, where the
/// rounded corner (an angle of ~180 deg on the fluid side instead of 90) is fanned out: the corner
/// cell becomes a triangle with its apex a wall cell off the boundary, and every cell keeps a
/// positive volume for corner angles up to and beyond 180 deg (the cell heights near the corner
/// being the wall cells along x and r, i.e. ~cos 45 deg of them normal to a 45 deg wall).
/// Unchanged shape: the original points. Depth and enlargement may be negative near the corner
/// (the corner chosen on the side above the original bottom, or on the bottom inside the original
/// side). std::invalid_argument for a non-finite depth or enlargement, or a corner outside the
/// corner block's reach.
std::vector<Vec3> bet_points_for_soil(const BetGeometry& g, const Mesh& original, const BetSoilShape& shape);

/// The faces of the BET's `soil` patch split into the borehole bottom and side by the direction
/// of their area vectors (bottom: more axial than radial), so it still works after the scour
/// morphing has moved the boundary. Face ids in patch order.
struct BetSoilFaces {
  std::vector<label> bottom, side;
};
BetSoilFaces split_bet_soil(const Mesh& m);

}  // namespace erosim::mesh
