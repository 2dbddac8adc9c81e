#include "erosim/core/log.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <iostream>

namespace erosim::core {

Logger& Logger::global() {
  static Logger logger;
  return logger;
}

void Logger::attach_file(const std::filesystem::path& file, bool append) {
  std::lock_guard lock(mutex_);
  file_.close();
  file_.open(file, append ? std::ios::app : std::ios::trunc);
  file_path_ = file;
}

void Logger::detach_file() {
  std::lock_guard lock(mutex_);
  file_.close();
  file_path_.clear();
}

namespace {
thread_local int detail_depth = 0;
}

LogDetail::LogDetail() {
  ++detail_depth;
}
LogDetail::~LogDetail() {
  --detail_depth;
}
bool LogDetail::active() {
  return detail_depth > 0;
}

void Logger::log(LogLevel level, std::string_view message) {
  static const char* names[] = {"debug", "info", "warning", "error"};
  // the log file names the message's own level; the console treats detail as debug
  const LogLevel console_as = level == LogLevel::info && LogDetail::active() ? LogLevel::debug : level;
  std::lock_guard lock(mutex_);
  if (file_.is_open()) {
    std::time_t now = std::time(nullptr);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    file_ << stamp << " [" << names[static_cast<int>(level)] << "] " << message << '\n';
    file_.flush();
  }
  if (console_as >= console_level_) {
    if (level == LogLevel::warning) {
      // a warning once: the same text again (a step that warns at every step) only in the file
      if (std::find(console_warnings_.begin(), console_warnings_.end(), message) != console_warnings_.end()) {
        ++repeated_warnings_;
        return;
      }
      console_warnings_.emplace_back(message);
    }
    if (level >= LogLevel::warning) std::cerr << names[static_cast<int>(level)] << ": ";
    std::cerr << message << '\n';
  }
}

void Logger::warn_once(std::string_view key, std::string_view message) {
  {
    std::lock_guard lock(mutex_);
    if (std::find(warned_.begin(), warned_.end(), key) != warned_.end()) return;
    warned_.emplace_back(key);
  }
  warning(message);
}

Progress::Progress(std::string label, double total, double plain_interval_s)
    : label_(std::move(label)),
      total_(total),
      plain_interval_s_(plain_interval_s),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() {
  if (!finished_ && tty_) std::cerr << '\n';
}

void Progress::update(double done, std::string_view detail) {
  if (Logger::global().console_level() > LogLevel::info) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (tty_ ? since < 0.2 : since < plain_interval_s_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double frac = total_ > 0 ? std::clamp(done / total_, 0.0, 1.0) : 0.0;
  const double eta = frac > 0 ? elapsed * (1 - frac) / frac : 0.0;
  std::string line = fmt::format("{}: {:5.1f}%  elapsed {:.0f} s  remaining ~{:.0f} s  {}", label_,
                                 100 * frac, elapsed, eta, detail);
  if (tty_)
    std::cerr << '\r' << line << "\x1b[K" << std::flush;
  else
    std::cerr << line << '\n';
}

void Progress::finish(std::string_view detail) {
  if (finished_) return;
  finished_ = true;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (Logger::global().console_level() > LogLevel::info) return;
  std::string line = fmt::format("{}: done in {:.1f} s  {}", label_, elapsed, detail);
  if (tty_)
    std::cerr << '\r' << line << "\x1b[K\n";
  else
    std::cerr << line << '\n';
}

}  // namespace erosim::core

namespace erosim::core {

std::string format_duration(double seconds) {
  if (!(seconds >= 0)) return "?";
  if (seconds > 1e8) return fmt::format("{:.2g} h", seconds / 3600);  // (an estimate early in a long run)
  if (seconds < 60) return fmt::format("{:.0f} s", seconds);
  const auto total = static_cast<long>(seconds + 0.5);
  if (total < 3600) return fmt::format("{} min {:02d} s", total / 60, static_cast<int>(total % 60));
  return fmt::format("{} h {:02d} min", total / 3600, static_cast<int>((total % 3600) / 60));
}

OutputProgress::OutputProgress(std::string label, double start_time_s, double end_time_s,
                               double elapsed_before_s)
    : label_(std::move(label)),
      start_(start_time_s),
      end_(end_time_s),
      before_(elapsed_before_s),
      clock_start_(std::chrono::steady_clock::now()) {}

void OutputProgress::update(double time_s, std::string_view measure) {
  last_time_ = time_s;
  last_measure_ = measure;
  // a line when the run reaches the next tenth of its span (and at its end)
  const double tenth = (end_ - start_) / 10;
  const double eps = 1e-4 * std::abs(end_ - start_);  // (DEM output times: within half a step)
  const bool at_end = time_s >= end_ - eps;
  if (!at_end && tenth > 0 && time_s < start_ + tenth * (tenths_printed_ + 1) - eps) return;
  if (tenth > 0) tenths_printed_ = std::floor((time_s - start_ + eps) / tenth);
  printed_ = true;
  last_printed_ = time_s;
  log_info("{}", line(time_s, measure));
}

void OutputProgress::finish() {
  if (!printed_ || last_printed_ != last_time_) {
    printed_ = true;
    last_printed_ = last_time_;
    log_info("{}", line(last_time_, last_measure_));
  }
}

std::string OutputProgress::line(double time_s, std::string_view measure) const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start_).count();
  const double span = end_ - start_;
  const double done = span > 0 ? std::clamp((time_s - start_) / span, 0.0, 1.0) : 1.0;
  const double percent = end_ > 0 ? 100 * std::clamp(time_s / end_, 0.0, 1.0) : 100.0;
  const std::string rest = done >= 1 - 1e-4 ? std::string("done")
                           : done > 0 ? fmt::format("~{} left", format_duration(elapsed * (1 - done) / done))
                                      : std::string();
  std::string s = fmt::format("{}  t = {:.6g} of {:.6g} s ({:3.0f} %)  elapsed {}{}{}", label_, time_s, end_,
                              percent, format_duration(before_ + elapsed), rest.empty() ? "" : ", ", rest);
  if (!measure.empty()) s += fmt::format("  {}", measure);
  return s;
}

}  // namespace erosim::core
