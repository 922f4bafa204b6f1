// series.csv of the run directory (RUN DIRECTORY CONTRACT, fsirun -> valvemetrics):
//   t_s,P_LV_mmHg,P_Ao_mmHg,P_Wk_mmHg,Q_inlet_ml_per_s,Q_outlet_ml_per_s,Q_valve_ml_per_s[,more]
// one row per `interval_steps` steps. Each row goes to the kernel with one write(2) as soon
// as it is appended (a SIGKILL loses nothing already appended; a crash mid-row leaves a
// partial last line, which resume drops); sync() fsyncs, called at checkpoint time, so a
// power loss loses at most the rows since the last checkpoint.
// On --resume the rows after the checkpoint's time are removed (rewritten atomically) and
// appending continues; the header must match this run's columns.
#pragma once

#include <string>
#include <vector>

namespace hv::fsi::aortic {

// The contract's first seven columns.
const std::vector<std::string>& series_contract_columns();

class SeriesCsv {
 public:
  // Fresh run: creates/truncates `path` with the header. extra_columns follow the seven.
  SeriesCsv(const std::string& path, const std::vector<std::string>& extra_columns,
            long interval_steps = 1);
  // Resume: keeps the header and the rows with t_s <= resume_t_s (+1e-9 s); a missing file
  // starts afresh. A header that differs from this run's throws hv::InputError.
  static SeriesCsv resume(const std::string& path, const std::vector<std::string>& extra_columns,
                          long interval_steps, double resume_t_s);
  ~SeriesCsv();
  SeriesCsv(SeriesCsv&& o) noexcept;
  SeriesCsv(const SeriesCsv&) = delete;
  SeriesCsv& operator=(const SeriesCsv&) = delete;
  SeriesCsv& operator=(SeriesCsv&&) = delete;

  const std::vector<std::string>& columns() const { return columns_; }
  long interval_steps() const { return interval_; }
  bool due(long step) const { return interval_ > 0 && step % interval_ == 0; }

  // One row; values.size() == columns().size(). Written immediately (see above).
  void append(const std::vector<double>& values);
  // fsync the file (checkpoint time).
  void sync();
  long rows_written() const { return rows_; }

 private:
  SeriesCsv() = default;
  void open_append(const std::string& path);
  std::string path_;
  std::vector<std::string> columns_;
  long interval_ = 1;
  int fd_ = -1;
  long rows_ = 0;
};

}  // namespace hv::fsi::aortic
