// `erosim sweep` (src/erosim/sweep, issue 16) end to end through the executable: the same rows give
// the same summaries by --jobs 1, --jobs 2 and under mpirun; a killed sweep resumes with only the
// unfinished rows; a failing row does not stop the others; bad sweep files stop before any row
// runs. The rows are the two-sphere impact (a quarter of a second each). The main-effect ranking is
// checked on the physics: after a binary collision the kinetic energy is e^2 times the energy
// before, whatever the stiffness, so the restitution ranks first.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../cases/cli_test_util.hpp"
#include "erosim/core/json.hpp"
#include "erosim/sweep/sweep.hpp"

namespace fs = std::filesystem;
using erosim::test::q;
using erosim::test::run_erosim;
using erosim::test::slurp;
using erosim::test::test_scratch_dir;
using erosim::test::write_file;

namespace {

const std::string kBase = std::string(EROSIM_SOURCE_DIR) + "/cases/dem/two_spheres.toml";

std::string product_sweep() {
  return "[sweep]\ncase = \"" + kBase + R"("
results = ["kinetic_energy_j"]
[[parameter]]
key = "contact.damping"
values = ["hertz_mindlin"]
[[parameter]]
key = "material[0].restitution"
values = [0.5, 0.7, 0.9]
[[parameter]]
key = "material[0].youngs_modulus_pa"
values = [2e10, 3e10, 4.8e10]
)";
}

fs::path sweep_file(const fs::path& dir, const std::string& text) {
  return write_file(dir / "sweep.toml", text);
}

erosim::test::CliResult sweep(const fs::path& file, const fs::path& out, const std::string& extra = "") {
  return run_erosim("sweep " + q(file) + " -o " + q(out) + " --no-plots " + extra);
}

/// A row's summary without what depends on the run's timing.
std::string stable_summary(const fs::path& f) {
  erosim::core::Json j = erosim::core::Json::parse(slurp(f));
  erosim::core::Json out = erosim::core::Json::object();
  for (const auto& [k, v] : j.as_object())
    // (the provenance names the row's own folder, its start and its wall times)
    if (k != "wall_time_s" && k != "particle_steps_per_second" && k != "provenance") out[k] = v;
  return out.dump();
}

/// sweep.csv without its last column (the wall time).
std::string table_without_times(const fs::path& f) {
  std::ifstream in(f);
  std::string line, all;
  while (std::getline(in, line)) all += line.substr(0, line.rfind(',')) + "\n";
  return all;
}

/// `PREFIX erosim ARGS` (mpirun ..., timeout ...): exit code and stderr.
erosim::test::CliResult run_prefixed(const std::string& prefix, const std::string& args) {
  const fs::path d = erosim::test::process_scratch_dir("erosim_sweep_cli", true);
  std::string cmd = prefix;
  cmd += "'";
  cmd += EROSIM_BINARY;
  cmd += "' ";
  cmd += args;
  cmd += " >'" + (d / "stdout").string() + "' 2>'" + (d / "stderr").string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(d / "stdout"), slurp(d / "stderr")};
}

bool mpirun_available() {
  return std::system("command -v mpirun >/dev/null 2>&1") == 0;
}

TEST(Sweep, JobsOneAndTwoAndMpiGiveTheSameRows) {
  const fs::path dir = test_scratch_dir("erosim_sweep_modes");
  const fs::path file = sweep_file(dir, product_sweep());
  const auto a = sweep(file, dir / "jobs1", "--jobs 1 --threads 1");
  ASSERT_EQ(a.code, 0) << a.err;
  const auto b = sweep(file, dir / "jobs2", "--jobs 2 --threads 1");
  ASSERT_EQ(b.code, 0) << b.err;
  std::vector<fs::path> outs{dir / "jobs1", dir / "jobs2"};
  if (erosim::sweep::mpi_available() && mpirun_available()) {
    const auto c = run_prefixed("mpirun --allow-run-as-root --oversubscribe -np 3 ",
                                "sweep " + q(file) + " -o " + q(dir / "mpi3") + " --no-plots --threads 1");
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_NE(c.err.find("MPI worker ranks"), std::string::npos) << c.err;
    outs.push_back(dir / "mpi3");
  } else {
    GTEST_LOG_(INFO) << "mpirun or an MPI build is missing: the MPI part of this test is skipped";
  }
  for (int k = 1; k <= 9; ++k) {
    const std::string row = fmt::format("r{}/summary.json", k);
    for (std::size_t o = 1; o < outs.size(); ++o)
      EXPECT_EQ(stable_summary(outs[0] / row), stable_summary(outs[o] / row)) << outs[o] << " " << row;
  }
  for (std::size_t o = 1; o < outs.size(); ++o)
    EXPECT_EQ(table_without_times(outs[0] / "sweep.csv"), table_without_times(outs[o] / "sweep.csv"));
  // The physics of the table: KE after = e^2 KE before (KE before = m v^2 = 1.1729 J for the two
  // 20 mm glass spheres at 10 m/s each), within 2 % (the Hertz-Mindlin dashpot's restitution).
  const auto j = erosim::core::Json::parse(slurp(outs[0] / "r1" / "summary.json"));
  const double m = 2800 * 4.0 / 3.0 * M_PI * 1e-6, ke0 = m * 100;
  EXPECT_NEAR(j.find("kinetic_energy_j")->as_double() / ke0, 0.25, 0.02 * 0.25);
  // The ranking: restitution first.
  const auto s = erosim::core::Json::parse(slurp(outs[0] / "summary.json"));
  EXPECT_EQ(s.find("sensitivity.kinetic_energy_j[0].parameter")->as_string(), "material[0].restitution");
}

TEST(Sweep, AKilledSweepResumesWithTheUnfinishedRowsOnly) {
  const fs::path dir = test_scratch_dir("erosim_sweep_resume");
  // rows of 20 000 steps (about 0.3 s each), so that the kill comes part-way
  const fs::path file =
      sweep_file(dir, product_sweep() + "[[parameter]]\nkey = \"time.end_s\"\nvalues = [4e-4]\n");
  const auto whole = sweep(file, dir / "whole", "--threads 1");
  ASSERT_EQ(whole.code, 0) << whole.err;
  // SIGKILL part-way (the rows take about 0.3 s each), then run again into the same folder.
  run_prefixed("timeout -s KILL 1.2 ",
               "sweep " + q(file) + " -o " + q(dir / "cut") + " --no-plots --threads 1");
  ASSERT_FALSE(fs::exists(dir / "cut" / "summary.json")) << "the sweep was not killed part-way";
  int done_before = 0;
  for (int k = 1; k <= 9; ++k)
    done_before += fs::exists(dir / "cut" / fmt::format("r{}", k) / "summary.json");
  const auto again = sweep(file, dir / "cut", "--threads 1");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("(" + std::to_string(done_before) + " done before)"), std::string::npos)
      << again.err;
  EXPECT_EQ(table_without_times(dir / "whole" / "sweep.csv"), table_without_times(dir / "cut" / "sweep.csv"));
}

TEST(Sweep, AFailingRowIsReportedAndTheOthersFinish) {
  const fs::path dir = test_scratch_dir("erosim_sweep_failing");
  write_file(dir / "rows.csv", "id,material[0].restitution\nlow,0.5\nbad,1.5\nhigh,0.9\n");
  const fs::path file = sweep_file(
      dir, "[sweep]\ncase = \"" + kBase + "\"\nresults = [\"kinetic_energy_j\"]\ntable = \"rows.csv\"\n");
  const auto r = sweep(file, dir / "out", "--threads 1");
  EXPECT_EQ(r.code, 1) << r.err;
  const std::string table = slurp(dir / "out" / "sweep.csv");
  EXPECT_NE(table.find("low,0.5,"), std::string::npos) << table;
  EXPECT_NE(table.find(",done,"), std::string::npos) << table;
  // the row's status is the error's first line, naming the key and the range
  EXPECT_NE(table.find("bad,1.5,,failed: error: "), std::string::npos) << table;
  EXPECT_NE(table.find("restitution"), std::string::npos) << table;
  EXPECT_TRUE(fs::exists(dir / "out" / "high" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "bad" / "summary.json"));
}

struct BadSweep {
  std::string name, sweep, table, expect;
};

TEST(Sweep, BadSweepFilesStopBeforeAnyRowRuns) {
  const std::string head = "[sweep]\ncase = \"" + kBase + "\"\nresults = [\"kinetic_energy_j\"]\n";
  const std::vector<BadSweep> bad{
      {"unknown key", head + "[[parameter]]\nkey = \"material[0].restitutoin\"\nvalues = [0.5]\n", "",
       "restitutoin"},
      {"wrong type", head + "table = \"rows.csv\"\n", "id,material[0].restitution\na,0.5\nb,soft\n",
       "rows.csv:3"},
      {"empty table", head + "table = \"rows.csv\"\n", "id,material[0].restitution\n", "no rows"},
      {"duplicate ids", head + "table = \"rows.csv\"\n", "id,material[0].restitution\na,0.5\na,0.6\n",
       "rows.csv:3"},
      {"no rows at all", head, "", "parameter"},
      {"unknown sweep key",
       head + "jobs = 2\n[[parameter]]\nkey = \"material[0].restitution\"\nvalues = [0.5]\n", "",
       "sweep.jobs"},
  };
  for (const auto& b : bad) {
    const fs::path dir = test_scratch_dir("erosim_sweep_bad");
    if (!b.table.empty()) write_file(dir / "rows.csv", b.table);
    const fs::path file = sweep_file(dir, b.sweep);
    const auto r = sweep(file, dir / "out");
    EXPECT_EQ(r.code, 2) << b.name << ": " << r.err;
    EXPECT_NE(r.err.find(b.expect), std::string::npos) << b.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "logs")) << b.name << ": a row was started";
  }
}

TEST(Sweep, PrintSlurmWritesTheJobArray) {
  const fs::path dir = test_scratch_dir("erosim_sweep_slurm");
  const fs::path file = sweep_file(dir, product_sweep());
  const auto r = run_erosim("sweep " + q(file) + " -o " + q(dir / "out") + " --print-slurm --threads 4");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string s = slurp(dir / "out" / "sweep.slurm");
  EXPECT_NE(s.find("#SBATCH --array=0-8"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --cpus-per-task=4"), std::string::npos) << s;
  EXPECT_NE(s.find("--row \"$SLURM_ARRAY_TASK_ID\""), std::string::npos) << s;
  EXPECT_TRUE(fs::exists(dir / "out" / "sweep_collect.slurm"));
  // One array task, then the collection: the row's summary and a table with it done.
  const auto one = run_erosim("sweep " + q(file) + " -o " + q(dir / "out") + " --row 4 --threads 1");
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "r5" / "summary.json"));
  const auto col = run_erosim("sweep " + q(file) + " -o " + q(dir / "out") + " --collect --no-plots");
  EXPECT_EQ(col.code, 1) << "8 rows pending: " << col.err;
  const std::string table = slurp(dir / "out" / "sweep.csv");
  EXPECT_NE(table.find("r5,hertz_mindlin,0.7,3e+10,"), std::string::npos) << table;
  EXPECT_NE(table.find("r1,hertz_mindlin,0.5,2e+10,,pending,"), std::string::npos) << table;
}

// The main effect on synthetic outcomes: y = 10 a + b over a 2 x 2 design.
TEST(SweepMainEffects, RangeOfTheMeansOverTheMeanMagnitude) {
  using namespace erosim::sweep;
  SweepSpec spec;
  spec.parameters = {"a", "b"};
  std::vector<RowOutcome> o;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      spec.rows.push_back({"r", {std::to_string(a + 1), std::to_string(b + 1)}, 0});
      RowOutcome r;
      r.status = RowOutcome::Status::done;
      r.summary = erosim::core::Json::object();
      r.summary["y"] = 10.0 * (a + 1) + (b + 1);
      o.push_back(r);
    }
  // y: 11 12 21 22, mean 16.5; means over a: 11.5 / 21.5 (range 10), over b: 16 / 17 (range 1)
  const auto e = main_effects(spec, o, "y");
  EXPECT_NEAR(e[0], 10 / 16.5, 1e-12);
  EXPECT_NEAR(e[1], 1 / 16.5, 1e-12);
  o[3].status = RowOutcome::Status::failed;  // a failed row is left out
  const auto f = main_effects(spec, o, "y");
  EXPECT_NEAR(f[1], (16 - 12.0) / (44 / 3.0), 1e-12);  // b: mean of {11, 21} = 16 vs {12}
}

}  // namespace

// Every sweep shipped in cases/sweeps reads: its keys, its table and every row against its base case
// (read_sweep checks them all before a row runs), so an example that has gone stale fails here.
TEST(SweepFile, EveryShippedSweepReadsAgainstItsBaseCase) {
  const fs::path dir = fs::path(EROSIM_SOURCE_DIR) / "cases" / "sweeps";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".toml") continue;
    ++n;
    try {
      const auto spec = erosim::sweep::read_sweep(e.path());
      EXPECT_FALSE(spec.rows.empty()) << e.path();
    } catch (const std::exception& ex) {
      ADD_FAILURE() << e.path() << ": " << ex.what();
    }
  }
  EXPECT_GE(n, 9);
}
