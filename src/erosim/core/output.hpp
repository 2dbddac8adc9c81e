#pragma once
// The output directory contract of every `erosim run` (SPEC §2):
//   summary.json (written last, atomically) · case.resolved.toml · *.csv · vtk/ · plots/ · log.txt
//   and, after summary.json, report.html (cases/report.hpp): made from the finished folder, it is
//   there only beside a summary.json; a run that fails leaves neither.
// OutputDir::open() locks the directory (one run at a time: a second run into a busy folder stops
// with a message instead of mixing its files into the first one's) and removes a stale
// summary.json, so a directory from an earlier run never looks finished while a new run is writing
// into it or after the new run failed. Input is validated before a directory is opened: a run
// that fails on its input leaves an earlier finished run in that folder as it was.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "erosim/core/json.hpp"

namespace erosim::core {

/// An exclusive lock on a directory (flock on DIR/.erosim.lock, released by the kernel when the
/// process ends, killed or not). `what` names the holder in the message ("run", "sweep").
class DirectoryLock {
 public:
  /// Throws core::InputError (key `key`) when another process holds the lock.
  DirectoryLock(const std::filesystem::path& dir, const std::string& key);
  ~DirectoryLock();
  DirectoryLock(DirectoryLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  DirectoryLock& operator=(DirectoryLock&&) = delete;

 private:
  int fd_ = -1;
};

/// Create `dir` (and its parents); core::InputError naming `key` when that is impossible.
void create_output_directory(const std::filesystem::path& dir, const std::string& key = "-o");

class OutputDir {
 public:
  /// Create (or reuse) `dir`, lock it, remove any summary.json and report.html, attach log.txt to the
  /// global logger.
  /// Runs may nest (the demo runs sub-cases): closing a nested OutputDir gives the log back.
  static OutputDir open(const std::filesystem::path& dir);
  ~OutputDir();
  OutputDir(OutputDir&&) noexcept;
  OutputDir& operator=(OutputDir&&) = delete;
  OutputDir(const OutputDir&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path path(const std::string& name) const { return dir_ / name; }
  std::filesystem::path vtk_dir() const;    ///< dir/vtk (created)
  std::filesystem::path plots_dir() const;  ///< dir/plots (created)

  /// Note a file this run wrote (listed in summary.json under "files").
  void record(const std::filesystem::path& file);
  const std::vector<std::string>& files() const { return files_; }

  /// Write summary.json atomically; call once, last.
  void write_summary(const Json& summary);

 private:
  OutputDir(std::filesystem::path dir, DirectoryLock lock) : dir_(std::move(dir)), lock_(std::move(lock)) {}
  std::filesystem::path dir_;
  DirectoryLock lock_;
  std::filesystem::path previous_log_;  // restored (appended to) when a nested run's OutputDir closes
  std::vector<std::string> files_;
  bool owns_log_ = true;
};

}  // namespace erosim::core
