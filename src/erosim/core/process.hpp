#pragma once
// Running another program (gnuplot) without a shell: the arguments go to execvp as they are, so no
// file or folder name can be read as shell syntax (issue 17: an output folder named 'o$(touch x)'
// ran the command through std::system).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace erosim::core {

/// The program `name` on PATH (an executable regular file), or nothing.
std::optional<std::filesystem::path> find_on_path(std::string_view name);

/// Run argv[0] (a path when it has a slash, else looked up on PATH) with argv[1..] in the working directory `cwd` (empty: this
/// one), its standard output and error into the files `out` and `err` (empty: discarded), standard
/// input from /dev/null. Returns its exit code; -1 when it could not be started or was killed.
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& cwd = {},
                const std::filesystem::path& out = {}, const std::filesystem::path& err = {});

/// This process's command line (/proc/self/cmdline), each argument quoted for a POSIX shell where
/// it needs it, so it can be pasted back: the provenance of a run (issue 19). Empty when unknown.
std::string command_line();

/// This machine's host name ("" when unknown).
std::string host_name();

/// The machine's memory (bytes, MemTotal of /proc/meminfo; 0 when unknown).
std::size_t machine_memory_bytes();

/// A run's memory estimate against the machine: above 90 % of its memory a core::InputError naming
/// `key` (what the estimate comes from, and how to lower it); above 50 % a warning. `what` says
/// what was counted ("68 395 cells").
void check_memory_estimate(double bytes, const std::string& what, const std::string& key,
                           const std::string& advice);

}  // namespace erosim::core
