#pragma once
// Regeneration of the block mesh from the current soil boundary (SPEC §6: "when quality degrades,
// the block mesh is regenerated from the current boundary and the solution mapped"; issue 4).
//
// The motion solver carries the interior along with the boundary from a reference mesh; far from
// it (a crater several nozzle diameters deep, a hole 2.5 times its initial diameter) thin cells get
// sheared or folded. Regeneration builds the geometry's block mesh again, from its generator, with
// the soil boundary where the erosion has put it:
//   JET: the soil profile depth(r) (the chain of soil points sorted by radius), fed to
//        mesh::jet_points_for_soil: the wall-graded layer under the nozzle is carried down onto the
//        crater with the same first-cell height and grading, the jet column stretched;
//   HET: the hole radius R(x) along the hole, fed to mesh::het_points_for_hole: the hole's radial
//        column re-graded over R(x) with the same wall-cell height, the chambers' outer column
//        stretched between the hole edge and the chamber wall;
//   BET: the bottom depth(r) and the side enlargement(x), the chain split at the original corner
//        point (where the bottom meets the side), fed to mesh::bet_points_for_soil: the bottom and
//        side wall layers carried along with their first cells, the corner block's points laid
//        along the rounded corner and fanned out around it (see there).
// The regenerated mesh has the topology and the point numbering of the original one (the generator
// is the same with the same counts), so the erodible points, faces and the history keep their
// identity; the cells are rebuilt, and the flow is mapped onto them (ShearSource::remap_points).
// Between regenerations the motion solver works from the last regenerated mesh as its reference.
//
// The boundary is represented by its points (piecewise linear between them), so a regenerated
// boundary through the old points at the generator's own positions (original radii / axial
// positions) cuts the chords slightly differently: the loop scales the profile's displacement from
// the original boundary by a factor s (close to 1) so the regenerated mesh holds exactly the volume
// of the moved one (the eroded volume is continuous across a regeneration; ScourLoop::step).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "erosim/mesh/generators.hpp"

namespace erosim::scour {

/// Section coordinates (axial x, radial r) of the erodible chain points, in chain order.
using SectionBoundary = std::vector<std::array<double, 2>>;

/// New points of the source's mesh (same topology) for the given current boundary with its
/// displacement from the original boundary multiplied by `scale`. std::invalid_argument when the
/// boundary cannot be represented by the generator (a profile that is not single-valued: an
/// overhang) - the loop then falls back to redistributing the boundary.
using Regenerate = std::function<std::vector<mesh::Vec3>(const SectionBoundary& boundary, double scale)>;

/// The JET: depth(r) from the boundary (sorted by r, strictly increasing along the chain),
/// depth 0 at and beyond the specimen edge. `original` is the flat mesh (copied).
Regenerate jet_regenerator(const mesh::JetGeometry& g, const mesh::Mesh& original);
/// The HET: R(x) from the boundary (sorted by x). `original` the HET mesh of the original hole.
Regenerate het_regenerator(const mesh::HetGeometry& g, const mesh::Mesh& original);
/// The BET: the chain runs from the axis along the bottom to the corner and up the side (either
/// direction); its points are those of `original` (the BET mesh of the original borehole), so each
/// has its original position. The displacement from the original boundary is scaled point by
/// point, then split into depth(r) and enlargement(x) at the corner: the chain point farthest
/// along the corner's diagonal (largest r - x), which is the original corner point while the
/// corner erodes evenly, and the foot of the tooth when the corner point lags (the corner's
/// recirculation: the bottom and the side erode past it and leave a tooth of soil whose tip
/// undercuts; split at the tip the bottom would turn back). The corner block's boundary points
/// keep the original distribution along the arcs (corner_spacing 0), or are graded from
/// `corner_spacing` (m) at the corner (mesh::BetSoilShape): coarser points there lengthen the step
/// (limited by the boundary's shortest faces) but flatten the corner's fan of cells (0.1 mm on the
/// y+ ~ 1 mesh: non-orthogonality 85 deg against 66, tests/mesh/test_generators_bet.cpp).
Regenerate bet_regenerator(const mesh::BetGeometry& g, const mesh::Mesh& original,
                           double corner_spacing = 0.0);

/// A piecewise-linear function through (s_i, v_i) with s strictly increasing after sorting the
/// pairs (equal s within 1e-12 of the span: std::invalid_argument, an overhang); constant beyond
/// the ends.
std::function<double(double)> profile_function(std::vector<std::array<double, 2>> sv,
                                               const std::string& what);

}  // namespace erosim::scour
