// A synthetic stand-in for the valve's Lagrangian workload (valvegen-spec.md counts): 3 layers
// of j_max = N columns by k_max = N/6 + 1 rows (N = 192: 19,008 markers; N = 384: 74,880),
// a leaflet-like surface of revolution in the coarse box, with circumferential fibres (fn 2),
// radial fibres (fn 3), cross-layer links (fn 0) and the annulus row held by targets.
// Only the counts, spacings and connectivity matter for timing.
#pragma once

#include <cmath>

#include "common/structure_io.h"

namespace hv::fsi::ib::testing {

inline hv::Structure synthetic_valve(int N, const Eigen::Vector3d& centre,
                                     double radius_cm = 1.25) {
  const int jmax = N, kmax = N / 6 + 1, layers = 3;
  const double height = 1.2, thickness = 0.044;
  hv::Structure s;
  s.name = "synthetic_valve_" + std::to_string(N);
  auto vid = [&](int l, int j, int k) { return l * jmax * kmax + k * jmax + j; };
  for (int l = 0; l < layers; ++l)
    for (int k = 0; k < kmax; ++k)
      for (int j = 0; j < jmax; ++j) {
        const double th = 2.0 * M_PI * (j + 1) / N, t = double(k) / (kmax - 1);
        // two leaflets closing toward the centre line, commissures at theta = 0, pi
        const double r =
            radius_cm * (1.0 - 0.85 * t * std::fabs(std::sin(th))) - thickness * l / (layers - 1);
        s.vertices.push_back(centre +
                             Eigen::Vector3d(r * std::cos(th), r * std::sin(th), height * t));
      }
  auto add = [&](int a, int b, int fn, double kappa, double prestretch) {
    hv::Spring sp;
    sp.i = std::min(a, b);
    sp.j = std::max(a, b);
    sp.fn = fn;
    sp.kappa = kappa;
    sp.rest = (s.vertices[b] - s.vertices[a]).norm() / prestretch;
    s.springs.push_back(sp);
  };
  for (int l = 0; l < layers; ++l)
    for (int k = 0; k < kmax; ++k)
      for (int j = 0; j < jmax; ++j) {
        add(vid(l, j, k), vid(l, (j + 1) % jmax, k), 2, 0.5, 1.15);            // circumferential
        if (k + 1 < kmax) add(vid(l, j, k), vid(l, j, k + 1), 3, 0.2, 1.54);   // radial
        if (l + 1 < layers) add(vid(l, j, k), vid(l + 1, j, k), 0, 1e3, 1.0);  // cross-layer
      }
  for (int l = 0; l < layers; ++l)
    for (int j = 0; j < jmax; ++j) s.targets.push_back({vid(l, j, 0), 58229.54577, 0.0});
  return s;
}

}  // namespace hv::fsi::ib::testing
