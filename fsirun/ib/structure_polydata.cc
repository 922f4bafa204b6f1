#include "fsirun/ib/structure_polydata.h"

namespace hv::fsi::ib {

vtk::PolyData structure_polydata(const IBMethod& ib, size_t structure,
                                 const std::vector<std::array<long, 2>>& lines) {
  const StructureRange& r = ib.structures()[structure];
  vtk::PolyData pd;
  pd.points.assign(ib.positions().begin() + long(r.begin), ib.positions().begin() + long(r.end));
  pd.lines = lines;
  std::vector<double> U;
  U.reserve(3 * r.size());
  for (size_t k = r.begin; k < r.end; ++k)
    for (int e = 0; e < 3; ++e) U.push_back(ib.velocities()[k][e]);
  pd.point_data.push_back({"U_cm_per_s", 3, std::move(U), true});
  return pd;
}

}  // namespace hv::fsi::ib
