// One writer per run folder. Before a run writes anything it claims its output folder:
//   - an advisory lock (flock) on DIR/.fsirun.lock, held until the process ends; a second
//     fsirun on the same folder is refused (exit 2) with the holder's pid and host from the
//     lock file (the sweep status reads them too);
//   - a folder that holds an earlier run (config.yaml, series.csv, run.log or checkpoints/) is
//     refused unless the run continues it (--resume) or replaces it (--overwrite, which removes
//     only fsirun's own outputs, never other files).
#pragma once

#include <string>

namespace hv::fsi {

class RunFolder {
 public:
  // Throws hv::InputError (exit 2) for a held folder, an earlier run without --resume or
  // --overwrite and --resume on a folder with no earlier run; hv::OutputError (exit 5) for a
  // folder that cannot be created, written or locked (with the cause, e.g. EACCES).
  static RunFolder claim(const std::string& dir, bool resume, bool overwrite);
  RunFolder(RunFolder&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;
  ~RunFolder();

  // True when the folder holds an earlier run's outputs.
  static bool holds_run(const std::string& dir);

 private:
  explicit RunFolder(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace hv::fsi
