// Crash-safe file writes: write to a temporary name in the same folder, fsync, rename.
// A reader never sees a half-written file, and a crash leaves the old file (or none).
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace hv {

// Writes `path` atomically; `fill` writes the content. Throws std::runtime_error on I/O failure.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& fill);
void write_file_atomic(const std::string& path, const std::string& content);

// Low-level form: open(), write through stream(), commit(). Destruction without commit()
// removes the temporary file.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ostream& stream();
  void commit();  // flush, fsync, rename over `path`, fsync the folder

 private:
  struct Impl;
  Impl* impl_;
};

// mkdir -p; throws std::runtime_error on failure.
void make_directories(const std::string& dir);

// Before long work whose result goes into `dir`: creates it (mkdir -p), proves that a file can
// be created there and that the file system has at least `bytes_needed` free. Throws
// OutputError naming the folder and the cause (EACCES, EROFS, ENOSPC, ...), so the tool exits
// with 5 at once instead of after its computation.
void require_writable_folder(const std::string& dir, double bytes_needed = 0.0);

}  // namespace hv
