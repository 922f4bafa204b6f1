// One structure's markers as VTK PolyData for the lagrangian/<name>_<step>.vtp frames: the
// points in .vertex order, the marker velocities U_cm_per_s (cm/s) and the given segments
// (springs) as lines, so ParaView shows the structure and a reader can rebuild its surface.
#pragma once

#include <array>
#include <vector>

#include "common/vtk_xml.h"
#include "fsirun/ib/ib_method.h"

namespace hv::fsi::ib {

vtk::PolyData structure_polydata(const IBMethod& ib, size_t structure,
                                 const std::vector<std::array<long, 2>>& lines);

}  // namespace hv::fsi::ib
