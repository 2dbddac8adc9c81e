#include "erosim/core/process.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "erosim/core/error.hpp"
#include "erosim/core/log.hpp"

namespace erosim::core {

namespace fs = std::filesystem;

std::optional<fs::path> find_on_path(std::string_view name) {
  if (name.empty() || name.find('/') != std::string_view::npos) return std::nullopt;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / std::string(name);
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0) return p;
  }
  return std::nullopt;
}

int run_program(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& out,
                const fs::path& err) {
  if (argv.empty()) return -1;
  // a name with a slash is a path (as execvp takes it); a bare name is looked up on PATH
  const auto exe =
      argv[0].find('/') != std::string::npos ? std::optional<fs::path>(argv[0]) : find_on_path(argv[0]);
  if (!exe) return -1;
  // Everything the child needs is prepared before fork: after it only async-signal-safe calls.
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  for (auto& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  const std::string exe_s = exe->string(), cwd_s = cwd.string();
  const std::string out_s = out.empty() ? "/dev/null" : out.string();
  const std::string err_s = err.empty() ? "/dev/null" : err.string();
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    // the files first: their paths are relative to the caller's directory
    const int in = ::open("/dev/null", O_RDONLY);
    const int o = ::open(out_s.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err_s.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || o < 0 || e < 0) ::_exit(126);
    if (!cwd_s.empty() && ::chdir(cwd_s.c_str()) != 0) ::_exit(126);
    ::dup2(in, 0), ::dup2(o, 1), ::dup2(e, 2);
    ::close(in), ::close(o), ::close(e);
    ::execv(exe_s.c_str(), cargv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string out;
  std::size_t start = 0;
  while (start < all.size()) {
    std::size_t end = all.find('\0', start);
    if (end == std::string::npos) end = all.size();
    const std::string arg = all.substr(start, end - start);
    start = end + 1;
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789-_./=:,+@%") == std::string::npos;
    if (!out.empty()) out += ' ';
    if (plain) {
      out += arg;
    } else {
      out += '\'';
      for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
      out += '\'';
    }
  }
  return out;
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "";
  return buf;
}

std::size_t machine_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string name;
  std::size_t kb = 0;
  std::string unit;
  while (in >> name >> kb >> unit)
    if (name == "MemTotal:") return kb * 1024;
  return 0;
}

void check_memory_estimate(double bytes, const std::string& what, const std::string& key,
                           const std::string& advice) {
  const double total = static_cast<double>(machine_memory_bytes());
  if (total <= 0) return;
  const double gib = 1024.0 * 1024.0 * 1024.0;
  if (bytes > 0.9 * total) {
    InputLocation loc;
    loc.key = key;
    throw InputError(loc, fmt::format("{}: about {:.1f} GiB of memory", what, bytes / gib),
                     fmt::format("a run that fits into this machine's {:.1f} GiB", total / gib), advice);
  }
  if (bytes > 0.5 * total)
    log_warning("{}: about {:.1f} GiB of memory, more than half of this machine's {:.1f} GiB ({})", what,
                bytes / gib, total / gib, key);
}

}  // namespace erosim::core
