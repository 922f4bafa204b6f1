// series.csv of a run directory (RUN DIRECTORY CONTRACT): a header row whose names carry
// their units (t_s, P_LV_mmHg, ..., Q_outlet_ml_per_s), then one row of numbers per output
// step. Columns are looked up by name, so extra columns may follow.
#pragma once

#include <string>
#include <vector>

namespace hv::metrics {

struct Series {
  std::string file;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[c][row]

  size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  bool has(const std::string& name) const;
  // Throws InputError "file: no column 'name'" when absent.
  const std::vector<double>& column(const std::string& name) const;
};

// Reads and checks the file: same number of fields on every row, every field a finite
// number, at least two rows, time strictly increasing in the first column. Failures throw
// hv::InputError "file:line: what".
Series read_series_csv(const std::string& path);

}  // namespace hv::metrics
