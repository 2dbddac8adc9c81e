// Case type `cfddem`: two-way coupled CFD-DEM in a column (SPEC §8, issue 6; docs/guide/cfddem.md):
// a box of hexahedra or a vertical cylinder (the O-grid of cfddem/column.hpp) with a velocity inlet
// (constant or a velocity history) or a prescribed pressure history at the bottom, a pressure
// outlet at the top and slip or no-slip sides; grains inserted and settled (`pack`) or read from a
// particles.csv; the coupled step of cfddem/coupled_solver.hpp.
//
// Tables: [cfddem] times, [fluid], [coupling], [void_fraction], [mesh], [inlet], [outlet],
// [[material]] (the first, or [particles] material), [particles], [[region]], [output].
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <span>

#include "erosim/cases/case_type.hpp"
#include "erosim/cfd/fv_mesh.hpp"
#include "erosim/cfd/simple.hpp"
#include "erosim/cfd/turbulence.hpp"
#include "erosim/cfddem/column.hpp"
#include "erosim/cfddem/coupled_solver.hpp"
#include "erosim/core/csv.hpp"
#include "erosim/core/log.hpp"
#include "erosim/core/process.hpp"
#include "erosim/core/vtk.hpp"
#include "erosim/dem/packing.hpp"
#include "erosim/mesh/io.hpp"
#include "erosim/rigs/rig.hpp"

namespace erosim::cases {
namespace {

using dem::Vec3;

/// Run `check`, a check of the cfddem library, whose InputError names only the key path: rethrown
/// located in `s` (the case file and line, or the --set), so that the message names the file too.
template <class F>
decltype(auto) located(const core::Section& s, F&& check) {
  try {
    return check();
  } catch (const core::InputError& e) {
    if (!e.where().file.empty()) throw;
    std::string key = e.where().key;
    const std::string prefix = s.path() + ".";
    if (key.rfind(prefix, 0) == 0) key.erase(0, prefix.size());
    throw s.error(key, e.found(), e.expected(), e.hint());
  }
}

struct Region {
  std::string name;
  Vec3 lo, hi;
};

/// Piecewise-linear history (time_s and a value: pressure_pa or velocity_m_per_s), held constant
/// beyond its ends.
struct PressureHistory {
  std::vector<double> t, p;
  double at(double time) const {
    if (time <= t.front()) return p.front();
    if (time >= t.back()) return p.back();
    const auto k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin());
    const double a = (time - t[k - 1]) / (t[k] - t[k - 1]);
    return p[k - 1] + a * (p[k] - p[k - 1]);
  }
};

class CfdDemCase final : public CaseType {
 public:
  void configure(const core::Section& root) override {
    const core::Section c = root.section("cfddem");
    end_time_ = c.get_positive("end_time_s");
    settings_.fluid_time_step = c.get_positive("fluid_time_step_s");
    // A fluid step longer than the run would overshoot the end time by a whole step.
    if (settings_.fluid_time_step > end_time_)
      throw c.error("fluid_time_step_s", fmt::format("{} s", settings_.fluid_time_step),
                    fmt::format("a fluid step no longer than end_time_s = {} s", end_time_));
    dem_dt_ = c.get_positive("dem_time_step_s");
    output_interval_ = c.get_positive_or("output_interval_s", end_time_ / 20);
    // The coupling interval: a whole number of DEM steps per fluid step (error with the nearest).
    substeps_ = located(c, [&] {
      return cfddem::coupling_substeps(settings_.fluid_time_step, dem_dt_, c.key_path("dem_time_step_s"));
    });

    const core::Section f = root.section_or_empty("fluid");
    settings_.fluid.density = f.get_positive_or("density_kg_per_m3", 1000.0);
    settings_.fluid.viscosity = f.get_positive_or("viscosity_pa_s", 1e-3);
    // any registered model (cfd/turbulence.hpp); coupled as CFDEM does it (coupled_solver.cpp)
    settings_.turbulence = f.get_model_or("turbulence", cfd::turbulence_models(), "laminar");
    settings_.fluid.pressure_includes_hydrostatic = f.get_bool_or("pressure_includes_hydrostatic", false);
    const core::Section g = root.section_or_empty("gravity");
    settings_.fluid.gravity = Vec3::from(g.get_vec3_or("vector_m_per_s2", {0, 0, -9.81}));
    if (!(dem::norm(settings_.fluid.gravity) <= 1e5))
      throw g.error("vector_m_per_s2", fmt::format("|g| = {:.4g} m/s2", dem::norm(settings_.fluid.gravity)),
                    "a gravity of at most 1e5 m/s2 (10 000 g)");

    const core::Section cp = root.section_or_empty("coupling");
    settings_.drag = cp.get_model_or("drag", cfddem::drag_models(), "di_felice");
    settings_.forces = cp.has("forces") ? cp.get_strings("forces")
                                        : std::vector<std::string>{"pressure_gradient", "buoyancy"};
    settings_.force_options.virtual_mass_coefficient =
        cp.get_non_negative_or("virtual_mass_coefficient", 0.5);
    settings_.interpolation = cp.get_choice_or("interpolation", {"cell", "weighted"}, "cell") == "cell"
                                  ? cfddem::Interpolation::cell
                                  : cfddem::Interpolation::weighted;
    located(cp, [&] { cfddem::check_force_list(settings_.forces, settings_.fluid, cp.key_path("forces")); });
    settings_.key = cp.key_path("drag");

    const core::Section v = root.section_or_empty("void_fraction");
    auto& vo = settings_.void_fraction;
    vo.model = cfddem::void_fraction_model_from_string(
        v.get_choice_or("model", cfddem::void_fraction_model_names(), "divided"));
    vo.shells = static_cast<int>(v.get_int_in_range_or("shells", 1, 100, 2));
    vo.directions = static_cast<int>(v.get_int_in_range_or("directions", 1, 1000, 16));
    vo.kernel = v.get_choice_or("kernel", {"gaussian", "polynomial"}, "gaussian") == "gaussian"
                    ? cfddem::KernelShape::gaussian
                    : cfddem::KernelShape::polynomial;
    settings_.relaxation = v.get_in_range_or("relaxation", 1e-6, 1.0, 0.5);
    settings_.limits.cap = v.get_in_range_or("cap", 0.0, 1.0, 0.35);
    settings_.limits.floor = v.get_in_range_or("floor", 0.0, 1.0, 0.2);
    if (settings_.limits.floor > settings_.limits.cap)
      throw v.error("floor", fmt::format("{}", settings_.limits.floor),
                    fmt::format("<= cap ({})", settings_.limits.cap));

    // The apparatus: the rig of [geometry] kind ("column": its keys are in [mesh]).
    rig_ = rigs::make_coupled_rig(root);

    const core::Section in = root.section_or_empty("inlet");
    const int given = static_cast<int>(in.has("pressure_history")) +
                      static_cast<int>(in.has("velocity_m_per_s")) +
                      static_cast<int>(in.has("velocity_history"));
    if (given > 1)
      throw in.error(in.has("pressure_history") ? "pressure_history" : "velocity_history",
                     "more than one of pressure_history, velocity_m_per_s, velocity_history",
                     "one of them: a velocity inlet (constant or a history) or a prescribed pressure");
    if (auto file = in.maybe_file("pressure_history")) {
      const auto t = core::CsvTable::read(*file);
      t.require_increasing("time_s");
      history_ = PressureHistory{t.column("time_s"), t.column("pressure_pa")};
      if (history_->t.empty())
        throw in.error("pressure_history", "an empty table", "rows time_s,pressure_pa");
    } else if (auto vfile = in.maybe_file("velocity_history")) {
      // superficial inlet velocity (+z) against time after settling, e.g. the CFDEM Ergun test's ramp
      const auto t = core::CsvTable::read(*vfile);
      t.require_increasing("time_s");
      velocity_history_ = PressureHistory{t.column("time_s"), t.column("velocity_m_per_s")};
      if (velocity_history_->t.empty())
        throw in.error("velocity_history", "an empty table", "rows time_s,velocity_m_per_s");
      inlet_velocity_ = velocity_history_->at(0.0);
    } else {
      inlet_velocity_ = in.get_double_or("velocity_m_per_s", 0.0);
    }
    outlet_pressure_ = root.section_or_empty("outlet").get_double_or("pressure_pa", 0.0);

    // Initial and inlet turbulence (asked for only with a turbulence model): k = 1.5 (I U)^2 from
    // the inlet's superficial velocity (the largest of a history), eps = C_mu^{3/4} k^{3/2} / l with
    // l = 0.07 x the column width (the developed-duct length scale, l = 0.07 D_h).
    if (settings_.turbulence != "laminar") {
      settings_.turbulence_intensity = f.get_in_range_or("turbulence_intensity", 1e-6, 1.0, 0.05);
      settings_.turbulence_length = f.get_positive_or("turbulence_length_m", 0.07 * rig_->width());
      double u_ref = std::abs(inlet_velocity_);
      if (velocity_history_)
        for (double u : velocity_history_->p) u_ref = std::max(u_ref, std::abs(u));
      settings_.turbulence_velocity =
          u_ref > 0 ? f.get_positive_or("turbulence_velocity_m_per_s", u_ref)
                    : f.get_positive("turbulence_velocity_m_per_s");  // pressure inlet or no flow: say it
    }

    const auto mats = root.sections("material");
    if (mats.empty()) throw root.error("material", "no [[material]] table", "at least one [[material]]");
    const core::Section ps = root.section("particles");
    const std::string want = ps.get_string_or("material", mats[0].get_string("name"));
    bool found = false;
    for (const auto& mt : mats) {
      dem::Material x;
      x.name = mt.get_string("name");
      x.density = mt.get_positive("density_kg_per_m3");
      x.youngs_modulus = mt.get_positive("youngs_modulus_pa");
      x.poisson_ratio = mt.get_in_range_or("poisson_ratio", -0.99, 0.49, 0.3);
      x.restitution = mt.get_in_range_or("restitution", 0.0, 1.0, 0.5);
      x.friction = mt.get_non_negative_or("friction", 0.5);
      x.rolling_friction = mt.get_non_negative_or("rolling_friction", 0.0);
      if (x.name == want) material_ = x, found = true;
    }
    if (!found) throw ps.error("material", "'" + want + "'", "the name of a [[material]]");

    source_ = ps.get_choice("source", {"pack", "csv"});
    double dmax = 0;
    if (source_ == "pack") {
      count_ = ps.get_int_in_range("count", 1, 10'000'000);
      diameter_ = ps.get_positive("diameter_m");
      seed_ = static_cast<std::uint64_t>(ps.get_int_in_range_or("seed", 0, std::int64_t{1} << 62, 1));
      settle_time_ = ps.get_non_negative_or("settle_time_s", 0.3);
      // the loose cloud the grains are inserted into: the column's cross-section (a cylinder:
      // insert_radius_m about the axis) up to insert_height_m
      insert_height_ = ps.get_positive_or("insert_height_m", 2 * rig_->height());
      insert_region_ = rig_->insertion_region(ps, insert_height_);
      dmax = diameter_;
    } else {
      const auto file = ps.get_file("file");
      const auto t = core::CsvTable::read(file);
      t.require_positive("radius_m");
      const auto &x = t.column("x_m"), &y = t.column("y_m"), &z = t.column("z_m"), &r = t.column("radius_m");
      for (std::size_t i = 0; i < x.size(); ++i) {
        csv_x_.push_back({x[i], y[i], z[i]});
        csv_r_.push_back(r[i]);
        dmax = std::max(dmax, 2 * r[i]);
      }
      if (csv_x_.empty()) throw ps.error("file", "no particles", "rows x_m,y_m,z_m,radius_m");
      // Overlapping grains start with spurious contact forces (the dem case type rejects them too).
      if (const auto bad = dem::overlapping_pairs(csv_x_, csv_r_, 5); !bad.empty()) {
        std::string rows;
        for (std::size_t k = 0; k < bad.size(); ++k)
          rows += fmt::format("{}lines {} and {}", k ? ", " : "", t.line_of(bad[k].first),
                              t.line_of(bad[k].second));
        throw ps.error("file",
                       fmt::format("{}: overlapping grains on {}{}", file.string(), rows,
                                   bad.size() == 5 ? ", ..." : ""),
                       "grains that do not overlap at the start");
      }
    }
    if (vo.model == cfddem::VoidFractionModel::smoothed)
      vo.bandwidth = 1e-3 * v.get_positive_or("bandwidth_mm", 3e3 * dmax);
    else
      v.get_positive_or("bandwidth_mm", 3e3 * dmax);  // asked for, so the key is known
    // Cells smaller than the grains without the smoothing kernel: error with the ratio and the fix.
    // Before building the mesh: about 6 kB per cell for the coupled PIMPLE, the void fraction and
    // the maps (measured: 200 MB at configure for 128 000 cells), 1 kB per grain.
    core::check_memory_estimate(
        static_cast<double>(rig_->cell_count()) * 6e3 +
            (source_ == "pack" ? static_cast<double>(count_) : static_cast<double>(csv_x_.size())) * 1e3,
        fmt::format("the {} of {} cells", rig_->name(), rig_->cell_count()), "mesh.cells", "fewer cells");
    mesh_ = rig_->make_mesh();
    // (the check appends .model or .bandwidth_mm to the table's path)
    located(v, [&] { cfddem::check_resolution(mesh_, dmax, vo, v.path()); });
    const double width = rig_->width();
    if (2 * dmax >= width)
      throw ps.error(source_ == "pack" ? "diameter_m" : "file", fmt::format("grains of {:.4g} m", dmax),
                     fmt::format("grains smaller than half the column width {:.4g} m", width));

    for (const auto& r : root.sections("region")) {
      Region x{r.get_string("name"), Vec3::from(r.get_vec3("lo_m")), Vec3::from(r.get_vec3("hi_m"))};
      regions_.push_back(x);
    }
    const core::Section o = root.section_or_empty("output");
    write_vtk_ = o.get_bool_or("vtk", true);
    threads_ = static_cast<int>(o.get_int_in_range_or("threads", 0, 4096, 0));
  }

  core::Json run(RunContext& ctx) override {
    omp_set_num_threads(threads_ > 0 ? threads_ : std::max(1, ctx.threads));
    const core::Stopwatch clock;
    const double rho = settings_.fluid.density;

    // ---- DEM: materials, shared walls, grains ----
    dem::MaterialTable mt;
    mt.add(material_);
    mt.finalize();
    dem::Settings ds;
    ds.gravity = settings_.fluid.gravity;
    ds.time_step = dem_dt_;
    ds.domain = rig_->dem_domain(rig_->height());
    dem::Simulation sim(mt, ds);
    for (const auto& w : rig_->dem_walls()) sim.walls().push_back(w);
    if (source_ == "pack") {
      const std::vector<double> radii(static_cast<std::size_t>(count_), diameter_ / 2);
      // A loose cloud over the whole column height, then settling under gravity without flow.
      const auto placed =
          dem::insert_without_overlap(sim, *insert_region_, radii, 0, material_.density, seed_);
      if (placed < radii.size())
        core::log_warning("cfddem: placed {} of {} grains (the column is too small for the cloud)", placed,
                          radii.size());
    } else {
      for (std::size_t i = 0; i < csv_x_.size(); ++i)
        sim.particles().add(csv_x_[i], csv_r_[i], material_.density, 0);
    }
    try {
      sim.setup();
    } catch (const std::invalid_argument& e) {
      throw core::InputError({.key = "cfddem.dem_time_step_s"}, e.what(),
                             "a DEM step within the stability limit");
    }
    if (source_ == "pack" && settle_time_ > 0) {
      const core::Stopwatch settle_clock;
      dem::SettleCriteria sc;
      sc.max_time = settle_time_;
      const auto r = dem::settle(sim, sc);
      core::log_info("cfddem: settled {} grains for {:.3g} s (KE ratio {:.3g}) in {:.1f} s",
                     sim.particles().size(), r.time, r.ke_ratio, settle_clock.seconds());
    }
    const double t0 = sim.time();

    // ---- fluid ----
    const cfd::FvMesh fv(mesh_);
    cfd::IncompressibleFlow flow(fv, settings_.fluid.viscosity / rho);
    if (history_)
      flow.set_pressure_outlet("inlet", history_->at(0.0) / rho);  // fixed pressure, U zero gradient
    else
      flow.set_velocity_inlet("inlet", {0, 0, inlet_velocity_});
    flow.set_pressure_outlet("outlet", outlet_pressure_ / rho);

    auto cs = settings_;
    cs.clear_fluid_patches = {"inlet"};  // the inlet prescribes the superficial velocity
    cfddem::CoupledSolver solver(mesh_, flow, sim, cs);
    core::log_info(
        "cfddem: {} cells, {} grains, fluid step {:.4g} s, {} DEM steps of {:.4g} s per fluid step",
        mesh_.n_cells(), sim.particles().size(), settings_.fluid_time_step, solver.substeps(), dem_dt_);

    // ---- outputs ----
    std::unique_ptr<core::CsvWriter> history;
    std::unique_ptr<core::PvdSeries> fluid_pvd, particle_pvd;
    std::filesystem::path vtk_dir;
    if (ctx.out) {
      std::vector<std::string> cols{"time_s",
                                    "pressure_drop_pa",
                                    "bed_height_m",
                                    "mean_particle_velocity_m_per_s",
                                    "coordination_number",
                                    "inlet_pressure_pa",
                                    "momentum_imbalance_n"};
      for (const auto& r : regions_) cols.push_back("count_" + r.name);
      history = std::make_unique<core::CsvWriter>(ctx.out->path("cfddem_history.csv"), cols);
      if (write_vtk_) {
        vtk_dir = ctx.out->vtk_dir();
        fluid_pvd = std::make_unique<core::PvdSeries>(vtk_dir / "fluid.pvd");
        particle_pvd = std::make_unique<core::PvdSeries>(vtk_dir / "particles.pvd");
      }
    }
    double dp = 0, height = 0, speed = 0, coordination = 0, worst_imbalance = 0;
    int frame = 0;
    auto write_output = [&](double t) {
      const auto& p = sim.particles();
      dp = cfddem::patch_mean_pressure(flow, "inlet", rho) - cfddem::patch_mean_pressure(flow, "outlet", rho);
      height = cfddem::bed_height(p);
      speed = cfddem::mean_particle_speed(p);
      coordination = sim.contact_statistics().coordination_number;
      const auto& e = solver.exchange();
      const double imbalance = core::norm(e.to_fluid_from_particles + e.fluid_source);
      if (!ctx.out) return;
      std::vector<double> row{
          t, dp, height, speed, coordination, cfddem::patch_mean_pressure(flow, "inlet", rho), imbalance};
      for (const auto& r : regions_) {
        std::size_t n = 0;
        for (const auto& x : p.x)
          n += x.x >= r.lo.x && x.x <= r.hi.x && x.y >= r.lo.y && x.y <= r.hi.y && x.z >= r.lo.z &&
               x.z <= r.hi.z;
        row.push_back(static_cast<double>(n));
      }
      history->row(row);
      if (!fluid_pvd) return;
      const auto flat = [](const std::vector<Vec3>& a) {
        return std::span<const double>(reinterpret_cast<const double*>(a.data()), 3 * a.size());
      };
      const auto p_pa = solver.pressure_pa();
      const auto ff = vtk_dir / fmt::format("fluid_{:05d}.vtu", frame);
      std::vector<mesh::CellField> cf{{"void_fraction", solver.void_fraction(), 1},
                                      {"velocity", flat(flow.U.cells), 3},
                                      {"pressure_pa", p_pa, 1}};
      if (const auto* tm = solver.turbulence()) {
        cf.push_back({"nu_t", flow.nu_t, 1});
        if (const auto* k = tm->turbulent_kinetic_energy()) cf.push_back({"k", k->cells, 1});
      }
      mesh::write_mesh_vtu(ff, mesh_, cf);
      fluid_pvd->add(t, ff);
      const auto pf = vtk_dir / fmt::format("particles_{:05d}.vtp", frame);
      std::vector<core::VtkField> fields;
      fields.push_back(core::VtkField::integer("id", p.id));
      fields.push_back(core::VtkField::scalar("radius", p.radius));
      fields.push_back(core::VtkField::vector("velocity", core::VtkVec3::interleaved(flat(p.v))));
      fields.push_back(core::VtkField::vector("force", core::VtkVec3::interleaved(flat(p.f))));
      core::VtkOptions opt;
      opt.encoding = p.size() > 2000 ? core::VtkEncoding::appended_raw : core::VtkEncoding::ascii;
      opt.time = t;
      core::write_vtp_points(pf, core::VtkVec3::interleaved(flat(p.x)), fields, opt);
      particle_pvd->add(t, pf);
      ++frame;
    };

    // ---- the coupled run ----
    write_output(0.0);
    core::OutputProgress progress("CFD-DEM", 0.0, end_time_);  // a line per output time (issue 19)
    const double dtf = settings_.fluid_time_step;
    double next_output = output_interval_;
    const auto n_steps = static_cast<std::int64_t>(std::llround(end_time_ / dtf));
    for (std::int64_t k = 1; k <= n_steps; ++k) {
      const double t_end = static_cast<double>(k) * dtf;
      // Seepage tests: the prescribed pressure at the end of the step (implicit in time).
      if (history_) flow.set_pressure_outlet("inlet", history_->at(t_end) / rho);
      if (velocity_history_) flow.set_velocity_inlet("inlet", {0, 0, velocity_history_->at(t_end)});
      solver.step();
      const auto& e = solver.exchange();
      worst_imbalance = std::max(worst_imbalance, core::norm(e.to_fluid_from_particles + e.fluid_source));
      if (t_end >= next_output - 0.5 * dtf || k == n_steps) {
        write_output(t_end);
        next_output += output_interval_;
        progress.update(t_end, fmt::format("dP {:.4g} Pa, bed {:.4g} m", dp, height));
      }
    }
    progress.finish();
    const double wall = clock.seconds();
    core::log_info("cfddem: phase profile: {}", solver.timers().profile());

    core::Json r = core::Json::object();
    r["pressure_drop_pa"] = dp;
    r["bed_height_m"] = height;
    r["mean_particle_velocity_m_per_s"] = speed;
    r["coordination_number"] = coordination;
    r["turbulence_model"] = settings_.turbulence;
    if (const auto* tm = solver.turbulence()) {
      r["max_nu_t_m2_per_s"] = *std::max_element(flow.nu_t.begin(), flow.nu_t.end());
      if (const auto* k = tm->turbulent_kinetic_energy())
        r["max_k_m2_per_s2"] = *std::max_element(k->cells.begin(), k->cells.end());
    }
    r["particles"] = sim.particles().size();
    r["fluid_steps"] = n_steps;
    r["dem_steps_per_fluid_step"] = solver.substeps();
    r["settling_time_s"] = t0;
    r["max_momentum_imbalance_n"] = worst_imbalance;
    r["min_void_fraction"] = *std::min_element(solver.void_fraction().begin(), solver.void_fraction().end());
    core::Json prof = core::Json::object();
    for (int k = 0; k < static_cast<int>(cfddem::CouplingPhase::count); ++k)
      prof[std::string(cfddem::phase_name(static_cast<cfddem::CouplingPhase>(k))) + "_s"] =
          solver.timers().seconds[static_cast<std::size_t>(k)];
    r["phase_wall_time"] = prof;
    r["wall_time_s"] = wall;
    if (ctx.out) {
      history->close();
      ctx.out->record(ctx.out->path("cfddem_history.csv"));
      if (fluid_pvd) {
        ctx.out->record(fluid_pvd->file());
        ctx.out->record(particle_pvd->file());
      }
    }
    return r;
  }

 private:
  cfddem::CoupledSettings settings_;
  std::shared_ptr<const rigs::CoupledRig> rig_;
  mesh::Mesh mesh_;
  std::optional<dem::Region> insert_region_;
  double end_time_ = 0, dem_dt_ = 0, output_interval_ = 0;
  int substeps_ = 1;
  double inlet_velocity_ = 0, outlet_pressure_ = 0;
  std::optional<PressureHistory> history_, velocity_history_;
  dem::Material material_;
  std::string source_;
  std::int64_t count_ = 0;
  double diameter_ = 0, settle_time_ = 0, insert_height_ = 0;
  std::uint64_t seed_ = 1;
  std::vector<Vec3> csv_x_;
  std::vector<double> csv_r_;
  std::vector<Region> regions_;
  bool write_vtk_ = true;
  int threads_ = 0;
};

}  // namespace

void register_cfddem_case(CaseRegistry& r) {
  r.add(
      {.name = "cfddem",
       .doc = "two-way coupled CFD-DEM column: volume-averaged PIMPLE flow with the void fraction, drag and "
              "other interphase forces, DEM grains (fluidisation, seepage)",
       .params = {{"cfddem.end_time_s", "s", "", "> 0", "simulated time after settling"},
                  {"cfddem.fluid_time_step_s", "s", "", "> 0", "fluid step"},
                  {"cfddem.dem_time_step_s", "s", "", "divides the fluid step", "DEM step"},
                  {"mesh.shape", "-", "\"box\"", "box|cylinder", "column shape"},
                  {"mesh.size_m", "m", "", "> 0", "box column [lx, ly, lz]"},
                  {"mesh.cells", "-", "", ">= 1", "box cells [nx, ny, nz]"},
                  {"mesh.diameter_m", "m", "", "> 0", "cylinder diameter (axis x = y = 0)"},
                  {"mesh.height_m", "m", "", "> 0", "cylinder height"},
                  {"mesh.core_cells", "-", "8", ">= 1", "cylinder O-grid: core cells per side"},
                  {"mesh.ring_cells", "-", "4", ">= 1", "cylinder O-grid: cells core to wall"},
                  {"mesh.layers", "-", "24", ">= 1", "cylinder: cells along the axis"},
                  {"inlet.velocity_m_per_s", "m/s", "0", "", "superficial inlet velocity (+z)"},
                  {"inlet.velocity_history", "-", "none", "", "CSV time_s,velocity_m_per_s at the inlet"},
                  {"inlet.pressure_history", "-", "none", "", "CSV time_s,pressure_pa at the inlet"},
                  {"fluid.turbulence", "-", "\"laminar\"", "a turbulence model",
                   "fluid RANS model (laminar, k_epsilon, realizable_k_epsilon, k_omega_sst), CFDEM-style"},
                  {"fluid.turbulence_intensity", "-", "0.05", "(0, 1]", "inlet/initial I: k = 1.5 (I U)^2"},
                  {"fluid.turbulence_length_m", "m", "0.07 x width", "> 0", "eps = C_mu^0.75 k^1.5 / l"},
                  {"fluid.turbulence_velocity_m_per_s", "m/s", "inlet velocity", "> 0", "U of the initial k"},
                  {"particles.insert_height_m", "m", "2 x height", "> 0", "top of the insertion cloud"},
                  {"particles.insert_radius_m", "m", "radius", "<= radius", "cylinder: insertion radius"},
                  {"coupling.drag", "-", "\"di_felice\"", "", "drag model"},
                  {"void_fraction.model", "-", "\"divided\"", "centre|divided|smoothed", "void fraction"},
                  {"particles.source", "-", "", "pack|csv", "grains"}},
       .reference = "dissertation §2.7.3-2.7.6; Zhou et al. (2010); SPEC §8"},
      [] { return std::make_unique<CfdDemCase>(); });
}

}  // namespace erosim::cases
