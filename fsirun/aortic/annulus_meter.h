// The annulus-plane flow meter: the normal-component face DOFs on the grid face plane nearest
// the annulus centre, within the annulus radius,
//   Q = sign * sum u_n h^2   (ml/s; sign: + along the annulus normal).
// Defined only where the normal is a coordinate axis (else axis < 0 and Q is NaN).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "fsirun/fluid/mac_grid.h"

namespace hv::fsi {

struct PlaneMeter {
  int axis = -1;
  double sign = 1.0;
  std::vector<size_t> dofs;
  double flux(const FaceField& u, double h) const;
};

PlaneMeter annulus_meter(const MacGrid& g, const Eigen::Vector3d& centre,
                         const Eigen::Vector3d& normal, double radius);

}  // namespace hv::fsi
