// What a run writes besides its state: the box-only series.csv, the fields (.vti), the .pvd
// collections of the aortic case, and the timing report at the end of run.log.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "common/vtk_xml.h"
#include "fsirun/fluid/navier_stokes.h"

namespace hv::fsi {

// A box-only run's series.csv: step, t, max |u|, kinetic energy, max |div u|, pressure
// iterations, then the outward flux (ml/s) of every bounded face and of each of its openings.
struct BoxSeries {
  std::string header, rows;
};
std::string box_series_header(const NavierStokes& ns);
std::string box_series_row(const NavierStokes& ns);

// The fields of a box-only run: p_dyn_per_cm2 and u_cm_per_s (cell-centred) per cell.
void write_box_fields(const std::string& path, const NavierStokes& ns, vtk::Encoding enc);
// The fields of the aortic case: p (dyn/cm^2), u (cm/s, cell-centred) and the lumen mask.
void write_case_fields(const std::string& path, const NavierStokes& ns,
                       const std::vector<uint8_t>& lumen, vtk::Encoding enc);

// "000123" for digits = 6: the step in file names.
std::string step_name(long step, int digits);

// A .pvd collection that can be saved in a checkpoint and rebuilt on resume. Files at the
// same time are numbered as parts 0, 1, ... (one per structure) so ParaView shows them all.
struct Frames {
  std::vector<std::pair<double, std::string>> list;
  void add(double t, const std::string& f) { list.emplace_back(t, f); }
  void write(const std::string& pvd) const;
  std::string serialize() const;
  void deserialize(const std::string& s);
};

// The timing report (ns per cell-step by stage) of `steps_s` seconds of stepping, `output_s`
// of them writing outputs: a box-only run's table, the aortic case's summary lines.
std::string box_times(const StageTimes& t, double steps_s, double output_s, size_t cells);
std::string case_times(const StageTimes& t, double steps_s, double output_s, size_t cells,
                       long steps);

}  // namespace hv::fsi
