// How much of a structure the fluid's damping holds: the share of each marker's kernel weight
// that lies on strongly damped face DOFs,
//
//   w_k = (1/3) sum_d sum_ijk phi_h(x^d_ijk - X_k) [kappa^d_ijk dt / rho >= kappa_dt_min],
//
// i.e. J applied to the damped DOFs' indicator, averaged over the three components (w_k = 1:
// the whole stencil damped). A marker moves with U = J u: where part of its stencil lies in a
// region whose velocity the damping holds near zero (the outside of the vessel, 250 rho/dt),
// it moves with only the free part, and the force it spreads there is taken up by kappa. So a
// leaflet that lies within the kernel reach (2.5 h for IB_5) of the damped outside is held
// there. The aortic run reports this for the valve at its mount and warns when the upper
// halves of the leaflets (rows k >= k_max/2, never attached to the wall) are held.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "common/manifest.h"
#include "fsirun/fluid/damping.h"
#include "fsirun/ib/kernels.h"
#include "fsirun/ib/spread_interpolate.h"

namespace hv::fsi::ib {

// w_k for the markers X (kernel per marker) against the damping k, on the grid and ghost
// rules of the transfer. Throws std::out_of_range as SpreadInterpolate::prepare does.
std::vector<double> damped_kernel_weight(const MacGrid& grid, const GhostRules& rules,
                                         const std::vector<Eigen::Vector3d>& X,
                                         const std::vector<Kernel>& kernel, const DampingField& k,
                                         double rho, double dt, double kappa_dt_min = 1.0);

// Per leaflet of a valve, over its upper half (every layer, columns of the leaflet, rows
// k >= k_max/2: the belly and the free edge, never attached to the wall): the mean and the
// largest w and how many markers have w > 1 %. w holds the valve's markers from `begin`.
struct LeafletContact {
  double mean = 0.0, max = 0.0;
  size_t held = 0, markers = 0;
};
std::vector<LeafletContact> leaflet_damped_contact(const std::vector<double>& w, size_t begin,
                                                   const hv::ValveManifest& vm);

}  // namespace hv::fsi::ib
