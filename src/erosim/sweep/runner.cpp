// Where the rows of a sweep run: child processes on this machine, MPI ranks, or Slurm array tasks.
// A row is always a child process `erosim run ...` started without a shell (fork and execve, the
// arguments as they are: no quoting, nothing a value or a folder name could inject), with its
// console in OUTDIR/logs/<id>.txt: a row that crashes or exhausts its memory fails alone.
#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "erosim/core/error.hpp"
#include "erosim/core/files.hpp"
#include "erosim/core/log.hpp"
#include "erosim/core/output.hpp"
#include "erosim/sweep/sweep.hpp"

#ifdef EROSIM_HAVE_MPI
#include <mpi.h>
#endif

extern char** environ;

namespace erosim::sweep {

namespace fs = std::filesystem;

std::string args_text(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += a + "\n";
  return s;
}

namespace {

/// One row to run: what a worker needs (it does not need the sweep file).
struct RowJob {
  std::size_t index = 0;
  std::string id;
  std::vector<std::string> args;  ///< `erosim run ...` without --threads
  fs::path outdir;
};

RowJob job_of(const SweepSpec& spec, std::size_t k, const fs::path& outdir) {
  return {k, spec.rows[k].id, spec.run_arguments(k, outdir, 0), outdir};
}

/// Start `exe args... --threads T` with OMP_NUM_THREADS = T, its output into `log`. Returns the pid.
/// The child dies with the sweep (PR_SET_PDEATHSIG): a killed sweep leaves no row running on, and
/// the unfinished row runs again when the sweep is resumed.
pid_t spawn_row(const fs::path& exe, const RowJob& job, int threads, const fs::path& log) {
  std::vector<std::string> args = job.args;
  args.insert(args.begin(), exe.string());
  args.push_back("--threads");
  args.push_back(std::to_string(threads));
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  std::vector<std::string> env_store;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0) env_store.emplace_back(*e);
  env_store.push_back("OMP_NUM_THREADS=" + std::to_string(threads));
  std::vector<char*> envp;
  for (auto& e : env_store) envp.push_back(e.data());
  envp.push_back(nullptr);

  const pid_t parent = getpid();
  const std::string log_path = log.string(), exe_path = exe.string();
  const pid_t pid = fork();
  if (pid < 0)
    throw std::runtime_error(fmt::format("cannot start a row: fork failed: {}", std::strerror(errno)));
  if (pid == 0) {
    // In the child, only async-signal-safe calls until exec.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the sweep died before the prctl
    const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) dup2(fd, 1), dup2(fd, 2), close(fd);
    const int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, 0), close(null_fd);
    execve(exe_path.c_str(), argv.data(), envp.data());
    _exit(127);
  }
  return pid;
}

/// The first line of the row's error as the erosim executable printed it.
std::string first_error_line(const fs::path& log, int status) {
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("error: ", 0) == 0 || line.rfind("numerical failure: ", 0) == 0) return line;
  if (WIFSIGNALED(status)) return fmt::format("killed by signal {}", WTERMSIG(status));
  return fmt::format("exit code {} (see {})", WIFEXITED(status) ? WEXITSTATUS(status) : -1, log.string());
}

/// Before a row starts: its arguments on record, any old status gone.
void prepare(const RowJob& job) {
  const fs::path logs = job.outdir / "logs";
  fs::create_directories(logs);
  core::write_file_atomic(logs / (job.id + ".args"), args_text(job.args));
  fs::remove(logs / (job.id + ".status"));
}

/// After a row: "done" or "failed" and the error's first line.
void record(const RowJob& job, int status) {
  const fs::path logs = job.outdir / "logs";
  const bool ok =
      WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(job.outdir / job.id / "summary.json");
  const std::string text =
      ok ? "done\n" : "failed\n" + first_error_line(logs / (job.id + ".txt"), status) + "\n";
  core::write_file_atomic(logs / (job.id + ".status"), text);
}

/// Run one job to its end in this process's child.
void run_job(const fs::path& exe, const RowJob& job, int threads) {
  prepare(job);
  const pid_t pid = spawn_row(exe, job, threads, job.outdir / "logs" / (job.id + ".txt"));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  record(job, status);
}

int cores() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

std::vector<RowOutcome> all_outcomes(const SweepSpec& spec, const fs::path& outdir) {
  std::vector<RowOutcome> o;
  for (std::size_t k = 0; k < spec.rows.size(); ++k) o.push_back(read_outcome(spec, k, outdir));
  return o;
}

/// One sweep at a time in a folder (the rows' own runs lock their folders); a sweep being run is
/// not finished, so its old summary.json goes.
core::DirectoryLock start_sweep(const fs::path& outdir) {
  core::create_output_directory(outdir);
  core::DirectoryLock lock(outdir, "-o");
  fs::create_directories(outdir / "logs");
  fs::remove(outdir / "summary.json");
  fs::remove(outdir / "report.html");  // written after summary.json, gone with it
  return lock;
}

}  // namespace

std::vector<RowOutcome> run_local(const SweepSpec& spec, const RunOptions& opt) {
  const core::DirectoryLock lock = start_sweep(opt.outdir);
  std::vector<RowOutcome> outcomes = all_outcomes(spec, opt.outdir);
  std::deque<std::size_t> queue;
  for (std::size_t k = 0; k < outcomes.size(); ++k)
    if (outcomes[k].status != RowOutcome::Status::done) queue.push_back(k);
  const int jobs = std::max(1, opt.jobs);
  const int threads = opt.threads > 0 ? opt.threads : std::max(1, cores() / jobs);
  core::log_info("sweep: {} rows ({} done before), {} at a time with {} thread(s) each", spec.rows.size(),
                 spec.rows.size() - queue.size(), jobs, threads);
  write_table(spec, outcomes, opt.outdir);
  const core::Stopwatch clock;
  std::map<pid_t, RowJob> running;
  int finished = 0;
  while (!queue.empty() || !running.empty()) {
    while (!queue.empty() && static_cast<int>(running.size()) < jobs) {
      RowJob job = job_of(spec, queue.front(), opt.outdir);
      queue.pop_front();
      prepare(job);
      const pid_t pid = spawn_row(opt.executable, job, threads, opt.outdir / "logs" / (job.id + ".txt"));
      running.emplace(pid, std::move(job));
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(fmt::format("sweep: waitpid failed: {}", std::strerror(errno)));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    record(it->second, status);
    outcomes[it->second.index] = read_outcome(spec, it->second.index, opt.outdir);
    const RowOutcome& o = outcomes[it->second.index];
    ++finished;
    if (o.status == RowOutcome::Status::failed)
      core::log_warning("sweep: row {} failed: {}", it->second.id, o.message);
    running.erase(it);
    write_table(spec, outcomes, opt.outdir);
    core::log_info("sweep: {}", progress_line(outcomes, finished, clock.seconds()));
  }
  return outcomes;
}

RowOutcome run_single(const SweepSpec& spec, const std::string& row, const RunOptions& opt) {
  std::size_t k = spec.rows.size();
  for (std::size_t i = 0; i < spec.rows.size(); ++i)
    if (spec.rows[i].id == row || std::to_string(i) == row) k = i;
  if (k == spec.rows.size()) {
    core::InputLocation loc;
    loc.key = "--row";
    throw core::InputError(
        loc, "'" + row + "'",
        fmt::format("a row index 0..{} or a row id of {}", spec.rows.size() - 1, spec.rows_file()));
  }
  fs::create_directories(opt.outdir / "logs");
  RowOutcome o = read_outcome(spec, k, opt.outdir);
  if (o.status == RowOutcome::Status::done) return o;
  run_job(opt.executable, job_of(spec, k, opt.outdir), opt.threads > 0 ? opt.threads : cores());
  return read_outcome(spec, k, opt.outdir);
}

// ---------------------------------------------------------------------------------------------
// MPI: rank 0 hands out rows; each worker runs one at a time as a child process and reports back.

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

#ifdef EROSIM_HAVE_MPI

bool mpi_available() {
  return true;
}

namespace {

constexpr int tag_ready = 1, tag_done = 2, tag_work = 3, tag_stop = 4;

std::string pack(const RowJob& j) {
  std::string s = std::to_string(j.index) + '\x1f' + j.id + '\x1f' + j.outdir.string();
  for (const auto& a : j.args) s += '\x1f' + a;
  return s;
}

RowJob unpack(const std::string& s) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s)
    if (c == '\x1f')
      parts.push_back(cur), cur.clear();
    else
      cur += c;
  parts.push_back(cur);
  RowJob j;
  j.index = std::stoul(parts.at(0));
  j.id = parts.at(1);
  j.outdir = parts.at(2);
  j.args.assign(parts.begin() + 3, parts.end());
  return j;
}

/// Threads per row on a worker: the cores of its node shared by the ranks there.
int worker_threads(int given) {
  if (given > 0) return given;
  int local = 1;
  if (const char* s = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) local = std::max(1, std::atoi(s));
  return std::max(1, cores() / local);
}

void worker(const RunOptions& opt) {
  const int threads = worker_threads(opt.threads);
  std::uint64_t ready = 0;
  MPI_Send(&ready, 1, MPI_UINT64_T, 0, tag_ready, MPI_COMM_WORLD);
  for (;;) {
    MPI_Status st;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    int n = 0;
    MPI_Get_count(&st, MPI_CHAR, &n);
    std::string buf(static_cast<std::size_t>(n), '\0');
    MPI_Recv(buf.data(), n, MPI_CHAR, 0, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (st.MPI_TAG == tag_stop) return;
    const RowJob job = unpack(buf);
    run_job(opt.executable, job, threads);
    std::uint64_t k = job.index;
    MPI_Send(&k, 1, MPI_UINT64_T, 0, tag_done, MPI_COMM_WORLD);
  }
}

}  // namespace

std::vector<RowOutcome> run_mpi(const SweepSpec& spec, const RunOptions& opt) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size == 1) return run_local(spec, opt);
  if (rank != 0) {
    worker(opt);
    return {};
  }
  const core::DirectoryLock lock = start_sweep(opt.outdir);
  std::vector<RowOutcome> outcomes = all_outcomes(spec, opt.outdir);
  std::deque<std::size_t> queue;
  for (std::size_t k = 0; k < outcomes.size(); ++k)
    if (outcomes[k].status != RowOutcome::Status::done) queue.push_back(k);
  core::log_info("sweep: {} rows ({} done before) on {} MPI worker ranks", spec.rows.size(),
                 spec.rows.size() - queue.size(), size - 1);
  write_table(spec, outcomes, opt.outdir);
  const core::Stopwatch clock;
  int active = size - 1, finished = 0;
  while (active > 0) {
    std::uint64_t k = 0;
    MPI_Status st;
    MPI_Recv(&k, 1, MPI_UINT64_T, MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    if (st.MPI_TAG == tag_done) {
      outcomes[k] = read_outcome(spec, k, opt.outdir);
      ++finished;
      if (outcomes[k].status == RowOutcome::Status::failed)
        core::log_warning("sweep: row {} failed: {}", spec.rows[k].id, outcomes[k].message);
      write_table(spec, outcomes, opt.outdir);
      core::log_info("sweep: {}", progress_line(outcomes, finished, clock.seconds()));
    }
    if (!queue.empty()) {
      const std::string msg = pack(job_of(spec, queue.front(), opt.outdir));
      queue.pop_front();
      MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, st.MPI_SOURCE, tag_work, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_CHAR, st.MPI_SOURCE, tag_stop, MPI_COMM_WORLD);
      --active;
    }
  }
  return outcomes;
}

#else

bool mpi_available() {
  return false;
}

std::vector<RowOutcome> run_mpi(const SweepSpec& spec, const RunOptions& opt) {
  core::log_warning("sweep: this erosim was built without MPI; running the rows on this machine");
  return run_local(spec, opt);
}

#endif

// ---------------------------------------------------------------------------------------------
// Slurm

fs::path write_slurm_script(const SweepSpec& spec, const RunOptions& opt) {
  fs::create_directories(opt.outdir / "logs");
  const fs::path out = fs::absolute(opt.outdir);
  const int threads = opt.threads > 0 ? opt.threads : 1;
  const std::string exe = fs::absolute(opt.executable).string();
  const std::string sweep = fs::absolute(spec.file).string();
  auto q = [](const std::string& s) {  // single-quoted for the shell
    std::string r = "'";
    for (char c : s) r += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return r + "'";
  };
  std::string s = "#!/bin/bash\n";
  s += fmt::format("# erosim sweep {}: one array task per row ({} rows). Submit, then collect:\n", sweep,
                   spec.rows.size());
  s += "#   jid=$(sbatch --parsable sweep.slurm)\n";
  s += "#   sbatch --dependency=afterany:$jid sweep_collect.slurm\n";
  s += "#SBATCH --job-name=erosim-sweep\n";
  s += fmt::format("#SBATCH --array=0-{}\n", spec.rows.size() - 1);
  s += "#SBATCH --ntasks=1\n";
  s += fmt::format("#SBATCH --cpus-per-task={}\n", threads);
  s += fmt::format("#SBATCH --output={}/logs/slurm-%A_%a.out\n", out.string());
  s += "set -euo pipefail\n";
  s += "export OMP_NUM_THREADS=$SLURM_CPUS_PER_TASK\n";
  s += fmt::format("{} sweep {} -o {} --row \"$SLURM_ARRAY_TASK_ID\" --threads \"$SLURM_CPUS_PER_TASK\"\n",
                   q(exe), q(sweep), q(out.string()));
  const fs::path file = opt.outdir / "sweep.slurm";
  core::write_file_atomic(file, s);
  std::string c = "#!/bin/bash\n# Gathers sweep.csv and the sensitivity report once the array has run.\n";
  c += "#SBATCH --job-name=erosim-sweep-collect\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  c += fmt::format("#SBATCH --output={}/logs/slurm-collect-%j.out\n", out.string());
  c += fmt::format("set -euo pipefail\n{} sweep {} -o {} --collect\n", q(exe), q(sweep), q(out.string()));
  core::write_file_atomic(opt.outdir / "sweep_collect.slurm", c);
  return file;
}

}  // namespace erosim::sweep
