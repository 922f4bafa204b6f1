#include "common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/errors.h"

namespace hv {

namespace {

std::string dir_of(const std::string& path) {
  auto p = path.find_last_of('/');
  if (p == std::string::npos) return ".";
  if (p == 0) return "/";
  return path.substr(0, p);
}

void fsync_path(const std::string& path, int flags) {
  int fd = ::open(path.c_str(), flags);
  if (fd < 0) return;  // best effort for folders on file systems that refuse
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

struct AtomicFile::Impl {
  std::string path, tmp;
  std::ofstream out;
  bool committed = false;
};

AtomicFile::AtomicFile(std::string path) : impl_(new Impl) {
  impl_->path = std::move(path);
  // Same folder, so the final rename cannot cross file systems; pid keeps writers apart.
  impl_->tmp = impl_->path + ".tmp." + std::to_string(::getpid());
  impl_->out.open(impl_->tmp, std::ios::binary | std::ios::trunc);
  if (!impl_->out) {
    std::string why = std::strerror(errno);
    delete impl_;
    impl_ = nullptr;
    throw OutputError("cannot create " + path + " (" + why + ")");
  }
}

AtomicFile::~AtomicFile() {
  if (!impl_) return;
  if (!impl_->committed) {
    impl_->out.close();
    ::unlink(impl_->tmp.c_str());
  }
  delete impl_;
}

std::ostream& AtomicFile::stream() { return impl_->out; }

void AtomicFile::commit() {
  impl_->out.flush();
  if (!impl_->out) {
    // The stream went bad at some write(2) during fill(); errno may since have changed, so a
    // full file system is recognised by its free space.
    int e = errno;
    struct statvfs fs {};
    if (::statvfs(dir_of(impl_->path).c_str(), &fs) == 0 && fs.f_bavail == 0) e = ENOSPC;
    throw OutputError("cannot write " + impl_->path + " (" +
                      (e ? std::strerror(e) : "write failed") + ")");
  }
  impl_->out.close();
  fsync_path(impl_->tmp, O_RDONLY);
  if (::rename(impl_->tmp.c_str(), impl_->path.c_str()) != 0) {
    std::string why = std::strerror(errno);
    ::unlink(impl_->tmp.c_str());
    throw OutputError("cannot rename " + impl_->tmp + " to " + impl_->path + " (" + why + ")");
  }
  impl_->committed = true;
  fsync_path(dir_of(impl_->path), O_RDONLY | O_DIRECTORY);
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  AtomicFile f(path);
  fill(f.stream());
  f.commit();
}

void write_file_atomic(const std::string& path, const std::string& content) {
  write_file_atomic(
      path, [&](std::ostream& o) { o.write(content.data(), std::streamsize(content.size())); });
}

void make_directories(const std::string& dir) {
  if (dir.empty()) return;
  std::string cur;
  std::stringstream ss(dir);
  std::string part;
  if (dir[0] == '/') cur.push_back('/');  // push_back: GCC 12 -Wrestrict false positive on "/"
  while (std::getline(ss, part, '/')) {
    if (part.empty()) continue;
    cur.append(part).push_back('/');
    if (::mkdir(cur.c_str(), 0755) != 0 && errno != EEXIST)
      throw OutputError("cannot create folder " + cur + " (" + std::strerror(errno) + ")");
  }
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw OutputError(dir + ": not a folder");
}

void require_writable_folder(const std::string& dir, double bytes_needed) {
  make_directories(dir);
  std::string probe = dir + "/.hv_write_probe.XXXXXX";
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) throw OutputError(dir + " (" + std::strerror(errno) + ")");
  ::close(fd);
  ::unlink(probe.c_str());
  struct statvfs fs {};
  if (bytes_needed > 0 && ::statvfs(dir.c_str(), &fs) == 0) {
    const double free_bytes = double(fs.f_bavail) * double(fs.f_frsize);
    if (free_bytes < bytes_needed) {
      char buf[160];
      std::snprintf(buf, sizeof buf, " (%s): the output needs about %.3g MB, %.3g MB are free",
                    std::strerror(ENOSPC), bytes_needed / 1e6, free_bytes / 1e6);
      throw OutputError(dir + buf);
    }
  }
}

}  // namespace hv
