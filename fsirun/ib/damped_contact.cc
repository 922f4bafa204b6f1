#include "fsirun/ib/damped_contact.h"

#include <algorithm>

namespace hv::fsi::ib {

std::vector<double> damped_kernel_weight(const MacGrid& grid, const GhostRules& rules,
                                         const std::vector<Eigen::Vector3d>& X,
                                         const std::vector<Kernel>& kernel, const DampingField& k,
                                         double rho, double dt, double kappa_dt_min) {
  FaceField damped;
  damped.resize(grid);
  const double kappa_min = kappa_dt_min * rho / dt;
  for (int d = 0; d < 3; ++d)
    for (size_t i = 0; i < k[d].size() && i < damped.c[d].size(); ++i)
      damped.c[d][i] = k[d][i] >= kappa_min ? 1.0 : 0.0;
  SpreadInterpolate transfer(grid, rules);
  transfer.prepare(X, kernel);
  std::vector<Eigen::Vector3d> W;
  transfer.interpolate(damped, W);
  std::vector<double> w(X.size());
  for (size_t q = 0; q < X.size(); ++q) w[q] = (W[q].x() + W[q].y() + W[q].z()) / 3.0;
  return w;
}

std::vector<LeafletContact> leaflet_damped_contact(const std::vector<double>& w, size_t begin,
                                                   const hv::ValveManifest& vm) {
  std::vector<LeafletContact> out(size_t(std::max(vm.n_leaflets, 0)));
  const int ne = vm.n_each();
  for (int c = 0; c < vm.n_leaflets; ++c) {
    LeafletContact& lc = out[size_t(c)];
    double sum = 0.0;
    for (int l = 0; l < vm.layers && l < int(vm.layer_offset.size()); ++l)
      for (int k = vm.k_max / 2; k < vm.k_max; ++k)
        for (int j = c * ne; j < (c + 1) * ne - 1; ++j) {  // the commissure column excluded
          const size_t q = begin + size_t(vm.vertex(l, j, k));
          if (q >= w.size()) continue;
          sum += w[q];
          lc.max = std::max(lc.max, w[q]);
          lc.held += w[q] > 0.01;
          ++lc.markers;
        }
    lc.mean = lc.markers ? sum / double(lc.markers) : 0.0;
  }
  return out;
}

}  // namespace hv::fsi::ib
