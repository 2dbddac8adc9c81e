#pragma once
// Helpers of the end-to-end tests in tests/cases: run the erosim executable (EROSIM_BINARY) through
// the shell and capture its exit code and output, make scratch directories, read and write files.
// (Named run_erosim, not erosim: a function `erosim` would clash with the namespace of that name.)
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace erosim::test {

/// Exit code (-1: erosim did not exit normally), stdout and stderr of one erosim invocation.
struct CliResult {
  int code = -1;
  std::string out, err;
};

/// The whole content of a file ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Write `text` to `p` (replacing it); returns `p`.
inline std::filesystem::path write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

/// A numeric CSV file: its header line into `header`, the data rows as numbers.
inline std::vector<std::vector<double>> read_csv_rows(const std::filesystem::path& csv, std::string& header) {
  std::ifstream f(csv);
  std::getline(f, header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(f, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

/// `d`, emptied: removed if it exists, then created.
inline std::filesystem::path fresh_dir(const std::filesystem::path& d) {
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// The scratch directory `<temp>/<prefix>_<pid>` of this test process, created if missing. With
/// `remove_at_exit` it is removed when the process exits.
inline std::filesystem::path process_scratch_dir(const std::string& prefix, bool remove_at_exit = false) {
  // Directories to remove at exit; a static of an inline function is one object in the whole program.
  struct RemoveAtExit {
    std::set<std::filesystem::path> dirs;
    ~RemoveAtExit() {
      std::error_code ec;
      for (const auto& d : dirs) std::filesystem::remove_all(d, ec);
    }
  };
  static RemoveAtExit cleanup;
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  if (remove_at_exit) cleanup.dirs.insert(d);
  return d;
}

/// A fresh directory for the running GoogleTest test: `<temp>/<prefix>_<pid>_<test name>`, emptied.
inline std::filesystem::path test_scratch_dir(const std::string& prefix) {
  return fresh_dir(std::filesystem::temp_directory_path() /
                   (prefix + "_" + std::to_string(::getpid()) + "_" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name()));
}

/// A path as one shell word, in single quotes (appended piecewise: GCC 12 warns falsely, -Wrestrict,
/// on "'" + std::string). For paths without a single quote (the scratch folders).
inline std::string q(const std::filesystem::path& p) {
  std::string s;
  s += '\'';
  s += p.string();
  s += '\'';
  return s;
}

/// Run `erosim <args>` (args as shell words, quoted by the caller), in `cwd` when given. Its stdout and
/// stderr go through files in a scratch directory of this process, outside every test's directories.
inline CliResult run_erosim(const std::string& args, const std::filesystem::path& cwd = {}) {
  const std::filesystem::path d = process_scratch_dir("erosim_cli_output", true);
  const std::string out = (d / "stdout").string(), err = (d / "stderr").string();
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "'" + std::string(...).
  std::string cmd;
  if (!cwd.empty()) {
    cmd += "cd '";
    cmd += cwd.string();
    cmd += "' && ";
  }
  cmd += "'";
  cmd += EROSIM_BINARY;
  cmd += "' ";
  cmd += args;
  cmd += " >'";
  cmd += out;
  cmd += "' 2>'";
  cmd += err;
  cmd += "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

/// A case run by the end-to-end tests: erosim's result, the test's scratch folder and the output folder.
struct CaseRun {
  CliResult cli;
  std::filesystem::path dir, out;
};

/// Write `toml` as case.toml into a fresh scratch folder of the running test (`prefix`), with an
/// optional `extra_file` holding `extra_text` beside it, and run `erosim run case.toml -o out <args>`.
inline CaseRun run_case_in_scratch(const std::string& prefix, const std::string& toml,
                                   const std::string& args, const std::string& extra_file = {},
                                   const std::string& extra_text = {}) {
  const std::filesystem::path dir = test_scratch_dir(prefix);
  if (!extra_file.empty()) write_file(dir / extra_file, extra_text);
  const std::filesystem::path file = write_file(dir / "case.toml", toml);
  const std::filesystem::path out = dir / "out";
  return {run_erosim("run " + q(file) + " -o " + q(out) + " " + args), dir, out};
}

}  // namespace erosim::test
