#pragma once
// report.html: the page an engineer sends with a run (issue 19). One self-contained file per run
// folder and per sweep folder - inline CSS, the plots as inline SVG, no network, no script - made
// from what the finished folder holds: summary.json (results, inputs, provenance), the resolved
// case files, log.txt (the warnings), plots/ and the CSV files (each table links to its file).
//
// It is written after summary.json, so the output contract holds: a folder with a summary.json is
// a finished run; report.html is there only beside one (OutputDir::open removes both, and a run
// that fails writes neither). `erosim report OUTDIR` writes it again, like `erosim plot`.
#include <filesystem>
#include <string>
#include <vector>

#include "erosim/core/json.hpp"

namespace erosim::cases {

/// The provenance of a run for summary.json: erosim version and commit, the command line, the
/// machine, the threads, the start and end (UTC), the wall time of each phase (`phases`: name ->
/// seconds) and the data files the inputs name, each with its size and SHA-256 (`inputs`: the
/// resolved inputs, as summary.json holds them).
core::Json run_provenance(const core::Json& inputs, const core::Json& phases, int threads,
                          const std::string& started_utc);

/// The current time as ISO 8601 UTC ("2026-12-23T20:15:04Z").
std::string utc_now();

/// Write OUTDIR/report.html of the finished run or sweep in `outdir` (a sweep when its summary.json
/// says case_type "sweep"). Returns the path. Throws core::InputError when `outdir` holds no
/// summary.json (an unfinished or failed run has no report).
std::filesystem::path write_report(const std::filesystem::path& outdir);

/// write_report at the end of a run: a failure to write the report is a warning, never a failed
/// run (the results are complete in summary.json). Returns whether it was written.
bool write_report_after_run(const std::filesystem::path& outdir);

/// `erosim report OUTDIR`: write the report again; prints its path. Returns the exit code.
int regenerate_report(const std::filesystem::path& outdir);

/// The headline results of a summary, as a person reads them: (quantity in words, value with its
/// unit). The case type's key results when it has a list of them, else its first scalar results.
/// Verdicts (categories, stable/unstable, converged) come first.
std::vector<std::pair<std::string, std::string>> headline(const core::Json& summary);

/// The lines the console prints at the end of a run: the headline and where the report is.
std::vector<std::string> end_of_run_lines(const core::Json& summary, const std::filesystem::path& outdir);

}  // namespace erosim::cases
