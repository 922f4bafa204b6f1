#include "fsirun/run/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "common/errors.h"

namespace hv::fsi {

namespace fs = std::filesystem;

namespace {

// What fsirun writes into a run folder (removed by --overwrite).
const char* const kOutputs[] = {"config.yaml", "series.csv",     "run.log",     "run_info.yaml",
                                "fields.pvd",  "lagrangian.pvd", "fftw.wisdom", "fields",
                                "lagrangian",  "checkpoints"};

std::string holder(const std::string& lock_path) {
  std::ifstream f(lock_path);
  std::string line;
  std::getline(f, line);
  return line.empty() ? std::string("another process") : line;
}

}  // namespace

bool RunFolder::holds_run(const std::string& dir) {
  std::error_code ec;
  for (const char* f : {"config.yaml", "series.csv", "run.log", "checkpoints"})
    if (fs::exists(fs::path(dir) / f, ec)) return true;
  return false;
}

RunFolder RunFolder::claim(const std::string& dir, bool resume, bool overwrite) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(dir + ": cannot create the output folder (" + ec.message() + ")");
  const std::string lock_path = (fs::path(dir) / ".fsirun.lock").string();
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw OutputError(dir + ": cannot write in the output folder (" + std::strerror(errno) + ")");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd);
    if (e == EWOULDBLOCK)
      throw InputError(dir + ": another fsirun is writing this folder (" + holder(lock_path) +
                       "); one writer per run folder");
    throw OutputError(dir + ": cannot lock the output folder (" + std::strerror(e) + ")");
  }
  RunFolder held(fd);
  const bool earlier = holds_run(dir);
  if (resume && !earlier) throw InputError(dir + ": --resume: this folder holds no earlier run");
  if (earlier && !resume && !overwrite)
    throw InputError(
        dir + ": holds an earlier run: continue it with --resume or replace it with --overwrite");
  if (overwrite && !resume)
    for (const char* f : kOutputs) {
      fs::remove_all(fs::path(dir) / f, ec);
      if (ec)
        throw OutputError(dir + "/" + f + ": --overwrite: cannot remove (" + ec.message() + ")");
    }
  // The holder's identity for a refused second writer and for the sweep status.
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  std::ostringstream who;
  who << "pid " << ::getpid() << " on " << host << "\n";
  const std::string s = who.str();
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, s.data(), s.size(), 0) != ssize_t(s.size()))
    throw OutputError(dir + ": cannot write the lock file (" + std::strerror(errno) + ")");
  return held;
}

RunFolder::~RunFolder() {
  if (fd_ < 0) return;
  if (::ftruncate(fd_, 0) != 0) {
  }              // no holder any more (a killed run leaves its pid, which the status finds dead)
  ::close(fd_);  // releases the flock
}

}  // namespace hv::fsi
