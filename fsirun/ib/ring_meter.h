// Flow meter through a closed loop of markers (an IBAMR `.inst` meter, fsi-spec.md §2.4): the
// flux of u through the surface the loop spans, Q = sum u(x_q) . dA_q.
//
// The surface is the fan of wedges (centroid, X_i, X_{i+1}) over the loop (edges longer than
// `spacing` cut into pieces), each cut into m radial bands (m = max centroid distance /
// spacing); one sample per band at its centroid, weighted by its vector area (exact for a
// velocity linear over each band). About n m samples for n loop points. u at the samples is
// interpolated with the IB kernel (fsirun/ib/spread_interpolate.h), so the meter sees the same
// velocity the markers do. The loop moves with the markers: the web is rebuilt at every call,
// without allocating after the first call for a given loop. The sign follows the loop's orientation
// (right-hand rule); `orient_along` flips it so that a positive flux is along that direction.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "fsirun/fluid/fluid_interface.h"
#include "fsirun/ib/spread_interpolate.h"

namespace hv::fsi::ib {

class RingMeter {
 public:
  // spacing: target sub-triangle edge (cm), e.g. the grid spacing.
  RingMeter(const MacGrid& grid, const GhostRules& rules, double spacing,
            Kernel kernel = Kernel::kIB4);

  // Flux (cm^3/s) of u through the loop X[loop[0]], X[loop[1]], ... (closed implicitly).
  // Throws std::invalid_argument for fewer than 3 loop points; std::out_of_range (from the
  // transfer) when a sample lies outside the box.
  double flux(const FaceField& u, const std::vector<Eigen::Vector3d>& X,
              const std::vector<size_t>& loop, const Eigen::Vector3d& orient_along);

  // Samples of the last flux() call.
  size_t samples() const { return pts_.size(); }
  // Area (cm^2) of the spanned surface, |sum dA|, from the last call.
  double area_cm2() const { return area_; }

 private:
  double spacing_;
  Kernel kernel_;
  SpreadInterpolate transfer_;
  std::vector<Eigen::Vector3d> pts_, dA_, U_;
  std::vector<Kernel> kernels_;
  double area_ = 0.0;
};

}  // namespace hv::fsi::ib
