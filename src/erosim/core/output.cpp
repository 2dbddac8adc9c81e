#include "erosim/core/output.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "erosim/core/error.hpp"
#include "erosim/core/files.hpp"
#include "erosim/core/log.hpp"

namespace erosim::core {

void create_output_directory(const std::filesystem::path& dir, const std::string& key) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    InputLocation loc;
    loc.key = key;
    throw InputError(
        loc, "'" + dir.string() + "'" + (ec ? " (" + ec.message() + ")" : std::string(" (not a folder)")),
        "an output folder that can be created and written");
  }
}

DirectoryLock::DirectoryLock(const std::filesystem::path& dir, const std::string& key) {
  const std::filesystem::path file = dir / ".erosim.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    InputLocation loc;
    loc.key = key;
    throw InputError(loc,
                     "'" + dir.string() + "' (cannot write " + file.filename().string() + ": " +
                         std::strerror(errno) + ")",
                     "an output folder that can be written");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char buf[64] = {};
    const auto n = ::pread(fd_, buf, sizeof buf - 1, 0);
    std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("?");
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    ::close(fd_);
    fd_ = -1;
    InputLocation loc;
    loc.key = key;
    throw InputError(loc, "'" + dir.string() + "', where another erosim is writing (process " + holder + ")",
                     "a folder no other run is using", "wait for that run to finish, or give another folder");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // the pid is only for the message of a second run
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

OutputDir OutputDir::open(const std::filesystem::path& dir) {
  create_output_directory(dir);
  DirectoryLock lock(dir, "-o");
  std::error_code ec;
  std::filesystem::remove(dir / "summary.json", ec);
  std::filesystem::remove(dir / "report.html", ec);  // the report of a finished run, like its summary
  OutputDir out(dir, std::move(lock));
  out.previous_log_ = Logger::global().file();
  Logger::global().attach_file(dir / "log.txt");
  return out;
}

OutputDir::OutputDir(OutputDir&& o) noexcept
    : dir_(std::move(o.dir_)),
      lock_(std::move(o.lock_)),
      previous_log_(std::move(o.previous_log_)),
      files_(std::move(o.files_)),
      owns_log_(o.owns_log_) {
  o.owns_log_ = false;
}

OutputDir::~OutputDir() {
  if (!owns_log_) return;
  if (previous_log_.empty())
    Logger::global().detach_file();
  else
    Logger::global().attach_file(previous_log_, true);
}

std::filesystem::path OutputDir::vtk_dir() const {
  auto p = dir_ / "vtk";
  std::filesystem::create_directories(p);
  return p;
}

std::filesystem::path OutputDir::plots_dir() const {
  auto p = dir_ / "plots";
  std::filesystem::create_directories(p);
  return p;
}

void OutputDir::record(const std::filesystem::path& file) {
  std::error_code ec;
  auto rel = std::filesystem::relative(file, dir_, ec);
  files_.push_back(ec ? file.string() : rel.string());
}

void OutputDir::write_summary(const Json& summary) {
  write_file_atomic(dir_ / "summary.json", summary.dump(2) + "\n");
}

}  // namespace erosim::core
