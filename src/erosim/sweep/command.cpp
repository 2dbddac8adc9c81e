#include <fmt/format.h>

#include <iostream>

#include "erosim/core/error.hpp"
#include "erosim/core/log.hpp"
#include "erosim/sweep/sweep.hpp"

#ifdef EROSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace erosim::sweep {

namespace fs = std::filesystem;

namespace {

RunOptions run_options(const CommandOptions& c) {
  RunOptions o;
  o.outdir = c.outdir.empty() ? fs::path(c.sweep_file.stem().string() + "-output") : c.outdir;
  o.executable = fs::read_symlink("/proc/self/exe");
  o.jobs = c.jobs;
  o.threads = c.threads;
  return o;
}

int finish(const SweepSpec& spec, const std::vector<RowOutcome>& outcomes, const RunOptions& o, bool plots) {
  const core::Json s = write_report(spec, outcomes, o.outdir, plots);
  const auto failed = s.find("failed")->as_int(), pending = s.find("pending")->as_int();
  std::cout << fmt::format("sweep: {} rows, {} done, {} failed, {} pending; results in {}/sweep.csv\n",
                           spec.rows.size(), s.find("done")->as_int(), failed, pending, o.outdir.string());
  if (fs::exists(o.outdir / "report.html"))
    std::cout << "report: " << (o.outdir / "report.html").string() << "\n";
  return failed == 0 && pending == 0 ? 0 : 1;
}

void check_jobs(const CommandOptions& c) {
  if (c.jobs < 1 || c.jobs > 4096) {
    core::InputLocation loc;
    loc.key = "--jobs";
    throw core::InputError(loc, std::to_string(c.jobs), "1 to 4096 rows at once");
  }
  if (c.threads < 0 || c.threads > 4096) {
    core::InputLocation loc;
    loc.key = "--threads";
    throw core::InputError(loc, std::to_string(c.threads), "0 (cores / jobs) to 4096 threads per row");
  }
}

int run_serial_modes(const CommandOptions& c) {
  check_jobs(c);
  const SweepSpec spec = read_sweep(c.sweep_file);
  const RunOptions o = run_options(c);
  if (c.print_slurm) {
    const fs::path f = write_slurm_script(spec, o);
    std::cout << "wrote " << f.string() << " and " << (o.outdir / "sweep_collect.slurm").string()
              << "\n  jid=$(sbatch --parsable " << f.string() << ")\n  sbatch --dependency=afterany:$jid "
              << (o.outdir / "sweep_collect.slurm").string() << "\n";
    return 0;
  }
  if (!c.row.empty()) {
    const RowOutcome r = run_single(spec, c.row, o);
    return r.status == RowOutcome::Status::done ? 0 : 1;
  }
  if (c.collect) {
    std::vector<RowOutcome> outcomes;
    for (std::size_t k = 0; k < spec.rows.size(); ++k) outcomes.push_back(read_outcome(spec, k, o.outdir));
    return finish(spec, outcomes, o, c.plots);
  }
  return finish(spec, run_local(spec, o), o, c.plots);
}

}  // namespace

int run_command(const CommandOptions& c) {
#ifdef EROSIM_HAVE_MPI
  if (launched_by_mpirun() && c.row.empty() && !c.collect && !c.print_slurm) {
    MPI_Init(nullptr, nullptr);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    // Rank 0 reads and checks the sweep; the workers learn from it whether to go on.
    int code = 0;
    SweepSpec spec;
    std::string error;
    if (rank == 0) {
      try {
        check_jobs(c);
        spec = read_sweep(c.sweep_file);
      } catch (const core::InputError& e) {
        error = e.what();
        code = 2;
      }
    }
    MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (code != 0) {
      if (rank == 0) std::cerr << "error: " << error << "\n";
      MPI_Finalize();
      return code;
    }
    const RunOptions o = run_options(c);
    const std::vector<RowOutcome> outcomes = run_mpi(spec, o);
    if (rank == 0) code = finish(spec, outcomes, o, c.plots);
    MPI_Finalize();
    return code;
  }
#endif
  return run_serial_modes(c);
}

}  // namespace erosim::sweep
