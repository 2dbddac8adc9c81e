#pragma once
// Run log and progress reporting. The log goes to log.txt in the output directory and, for
// messages at or above the console level, to stderr. A Progress line updates in place on a
// terminal and falls back to a plain line every few seconds otherwise (CI logs stay readable).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace erosim::core {

enum class LogLevel { debug = 0, info = 1, warning = 2, error = 3, quiet = 4 };

class Logger {
 public:
  /// The process-wide logger (console only until a file is attached).
  static Logger& global();

  /// Send the log to `file` (truncated, or appended to with `append`).
  void attach_file(const std::filesystem::path& file, bool append = false);
  void detach_file();
  /// The file the log goes to now (empty: console only).
  const std::filesystem::path& file() const { return file_path_; }
  void set_console_level(LogLevel level) { console_level_ = level; }
  LogLevel console_level() const { return console_level_; }

  void log(LogLevel level, std::string_view message);
  void debug(std::string_view m) { log(LogLevel::debug, m); }
  void info(std::string_view m) { log(LogLevel::info, m); }
  void warning(std::string_view m) { log(LogLevel::warning, m); }
  /// A warning printed only the first time `key` is seen (e.g. "extrapolating the EF table").
  void warn_once(std::string_view key, std::string_view message);
  /// Warnings the console left out because it had shown the same text before (each one is in the
  /// log file): the console gives a warning once (issue 19).
  int repeated_warnings() const { return repeated_warnings_; }

 private:
  std::mutex mutex_;
  std::ofstream file_;
  std::filesystem::path file_path_;
  LogLevel console_level_ = LogLevel::info;
  std::vector<std::string> warned_;
  std::vector<std::string> console_warnings_;
  int repeated_warnings_ = 0;
};

/// While one lives, this thread's info messages are detail: they go to the log file and reach the
/// console only with -v (debug). A loop puts one around its inner work - the scour loop's flow
/// solves report their balance at every solve - and reports its own progress outside it, so the
/// console shows one line per output time and log.txt keeps everything (issue 19).
class LogDetail {
 public:
  LogDetail();
  ~LogDetail();
  LogDetail(const LogDetail&) = delete;
  LogDetail& operator=(const LogDetail&) = delete;
  /// Is this thread inside a LogDetail?
  static bool active();
};

template <class... A>
void log_info(fmt::format_string<A...> f, A&&... a) {
  Logger::global().info(fmt::format(f, std::forward<A>(a)...));
}
template <class... A>
void log_warning(fmt::format_string<A...> f, A&&... a) {
  Logger::global().warning(fmt::format(f, std::forward<A>(a)...));
}
template <class... A>
void log_debug(fmt::format_string<A...> f, A&&... a) {
  Logger::global().debug(fmt::format(f, std::forward<A>(a)...));
}

/// Progress of a long loop: `Progress p("DEM", n_steps); ... p.update(step, "KE 1.2e-3 J");`
class Progress {
 public:
  Progress(std::string label, double total, double plain_interval_s = 5.0);
  ~Progress();
  void update(double done, std::string_view detail = {});
  void finish(std::string_view detail = {});

 private:
  std::string label_;
  double total_;
  double plain_interval_s_;
  bool tty_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

/// The progress line of a run at its output times (issue 19): simulated time of the end, percent
/// done, wall time elapsed and an estimate of the rest (from the pace so far, over the part of the
/// run this process does: a resumed run starts at its checkpoint), then the run's key measure.
///   OutputProgress p("DEM", 0, 2.0); ... at each output: p.update(t, "KE 1.2e-3 J"); ... p.finish();
/// update() prints a line at the output time that reaches the next tenth of the run and at the end
/// (a run that writes a hundred frames prints ten lines, one with ten frames each); finish() prints
/// the last state reached when the run stopped early (a packing that settled).
class OutputProgress {
 public:
  /// `elapsed_before_s`: wall time the run spent before the loop (the first flow solve), counted
  /// in the elapsed time but not in the pace.
  OutputProgress(std::string label, double start_time_s, double end_time_s, double elapsed_before_s = 0);
  std::string line(double time_s, std::string_view measure) const;
  void update(double time_s, std::string_view measure = {});
  void finish();

 private:
  std::string label_;
  double start_, end_, before_;
  bool printed_ = false;
  double last_printed_ = 0, last_time_ = 0, tenths_printed_ = 0;
  std::string last_measure_;
  std::chrono::steady_clock::time_point clock_start_;
};

/// A wall-clock duration for a person: "42 s", "3 min 20 s", "2 h 05 min".
std::string format_duration(double seconds);

/// Wall-clock stopwatch.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace erosim::core
