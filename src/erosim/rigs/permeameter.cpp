// Coupled rig `permeameter`: the seepage cell of the contact-erosion and suffusion tests
// (dissertation §5.3.2-5.3.3, Figs 5-52/5-53; issue 14). A vertical cylinder of diameter D about the
// z axis, the fluid mesh from z = 0 to drain + sample + headwater:
//
//   z = 0 .. drain_height_m              the drain below the screen (clear water; the sink sits
//                                         here, one aperture below the screen)
//   z = drain .. drain + sample_height_m the sample, resting on the screen at z = drain
//   above                                 headwater (clear water) up to the top patch
//
// The screen is a DEM plane with an aperture (dem/walls.hpp): it holds grains larger than the
// aperture and lets the smaller ones through, the way a permeameter's mesh does; the fluid does not
// see it. The grains share the cylinder wall with the fluid (the O-grid of cfddem/column.hpp, whose
// polygon has the circle's area). Keys in [geometry] (the apparatus) and [mesh] (the cells).
#include <fmt/format.h>

#include <cmath>

#include "erosim/cfddem/column.hpp"
#include "erosim/rigs/rig.hpp"

namespace erosim::rigs {
namespace {

struct PermeameterGeometry {
  cfddem::ColumnGeometry column;
  double drain = 0, sample = 0, headwater = 0, aperture = 0, sink_depth = 0;
};

PermeameterGeometry read_permeameter(const core::Section& root) {
  const core::Section g = root.section_or_empty("geometry");
  const core::Section m = root.section_or_empty("mesh");
  PermeameterGeometry p;
  auto& c = p.column;
  c.shape = cfddem::ColumnGeometry::Shape::cylinder;
  // Defaults: the dimensions docs/guide/permeameter.md derives from the dissertation's grain
  // counts and its eq. 5-2 gradient (D = 0.16 m, L = 0.2 m), not its stated 5 x 11.8 cm.
  c.diameter = g.get_positive_or("diameter_m", 0.16);
  p.sample = g.get_positive_or("sample_height_m", 0.2);
  p.aperture = g.get_positive("screen_aperture_m");
  p.drain = g.get_positive_or("drain_height_m", 3 * p.aperture);
  p.headwater = g.get_positive_or("headwater_height_m", 0.25 * p.sample);
  // the sink: grains whose centre is one aperture below the screen have passed it for good
  p.sink_depth = g.get_positive_or("sink_depth_m", p.aperture);
  if (p.sink_depth >= p.drain)
    throw g.error(g.has("sink_depth_m") ? "sink_depth_m" : "drain_height_m",
                  fmt::format("sink {:.4g} m below the screen, drain {:.4g} m deep", p.sink_depth, p.drain),
                  "a drain deeper than the sink depth (the sink must lie inside the fluid mesh)");
  if (2 * p.aperture >= c.diameter)
    throw g.error("screen_aperture_m", fmt::format("{:.4g} m", p.aperture),
                  fmt::format("an aperture below half the diameter {:.4g} m", c.diameter));
  c.lz = p.drain + p.sample + p.headwater;
  auto cells = [&](const char* key, std::int64_t def) {
    const auto n = m.get_int_or(key, def);
    if (n < 1 || n > 1000) throw m.error(key, std::to_string(n), "a whole number 1..1000");
    return static_cast<int>(n);
  };
  c.core_cells = cells("core_cells", 4);
  c.ring_cells = cells("ring_cells", 2);
  // layers about as tall as the core cells are wide (D / (2 core_cells))
  const double width = c.diameter / (2.0 * c.core_cells);
  c.nz = cells("layers", std::max<std::int64_t>(1, std::llround(c.lz / width)));
  c.slip_sides = m.get_choice_or("sides", {"slip", "wall"}, "slip") == "slip";
  return p;
}

class PermeameterRig final : public SeepageRig {
 public:
  explicit PermeameterRig(const core::Section& root) : g_(read_permeameter(root)) {}
  std::string name() const override { return "permeameter"; }

  mesh::Mesh make_mesh() const override { return cfddem::make_column_mesh(g_.column); }
  std::vector<dem::Wall> dem_walls(int material) const override {
    // the tube, long enough for the loose clouds of the packing above the mesh, and the screen
    std::vector<dem::Wall> w;
    const double lz = g_.column.lz;
    w.push_back(
        dem::Wall::cylinder({0, 0, 0}, {0, 0, 1}, 0.5 * g_.column.diameter, -lz, 50 * lz, true, material));
    w.back().name = "cylinder";
    w.push_back(dem::Wall::screen({0, 0, g_.drain}, {0, 0, 1}, g_.aperture, material));
    w.back().name = "screen";
    return w;
  }
  dem::Domain dem_domain(double headroom) const override {
    return cfddem::column_domain(g_.column, headroom);
  }
  double width() const override { return g_.column.diameter; }
  double height() const override { return g_.column.lz; }
  std::size_t cell_count() const override {
    const auto c = static_cast<std::size_t>(g_.column.core_cells),
               r = static_cast<std::size_t>(g_.column.ring_cells);
    return (c * c + 4 * c * r) * static_cast<std::size_t>(g_.column.nz);
  }
  dem::Region insertion_region(const core::Section&, double height) const override {
    return dem::Region::cylinder({0, 0, 0}, 0.5 * g_.column.diameter, g_.drain, g_.drain + height);
  }

  double diameter() const override { return g_.column.diameter; }
  double screen_level() const override { return g_.drain; }
  double screen_aperture() const override { return g_.aperture; }
  double sample_height() const override { return g_.sample; }
  double sink_level() const override { return g_.drain - g_.sink_depth; }
  // (the column mesh's patch names: `outlet` on top, `inlet` at z = 0)
  std::string top_patch() const override { return "outlet"; }
  std::string bottom_patch() const override { return "inlet"; }
  int layers() const override { return g_.column.nz; }

 private:
  PermeameterGeometry g_;
};

}  // namespace

void register_permeameter_rig(CoupledRigRegistry& r) {
  r.add(
      {.name = "permeameter",
       .doc = "seepage permeameter: a vertical cylinder (O-grid) with the sample on a screen that holds "
              "grains larger than its aperture, a drain below it with the sink, headwater above",
       .params =
           {{"geometry.diameter_m", "m", "0.16", "> 0", "cylinder diameter"},
            {"geometry.sample_height_m", "m", "0.2", "> 0", "room for the sample above the screen (L)"},
            {"geometry.screen_aperture_m", "m", "", "> 0, < D/2", "screen opening: grains of d <= it pass"},
            {"geometry.drain_height_m", "m", "3 x aperture", "> sink depth", "clear water below the screen"},
            {"geometry.headwater_height_m", "m", "0.25 x sample", "> 0", "clear water above the sample"},
            {"geometry.sink_depth_m", "m", "aperture", "< drain",
             "grains this far below the screen are taken"},
            {"mesh.core_cells", "-", "4", "whole, [1, 1000]", "O-grid: core cells per side"},
            {"mesh.ring_cells", "-", "2", "whole, [1, 1000]", "O-grid: cells core to wall"},
            {"mesh.layers", "-", "height / core cell width", "whole, [1, 1000]", "cells along the axis"},
            {"mesh.sides", "-", "\"slip\"", "slip|wall", "cylinder wall for the fluid"}},
       .reference = "dissertation §5.3.2-5.3.3 (Figs 5-52, 5-53), eq. 5-2; issue 14"},
      [](const core::Section& root) { return std::make_unique<PermeameterRig>(root); });
}

}  // namespace erosim::rigs
