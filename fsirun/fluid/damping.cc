#include "fsirun/fluid/damping.h"

#include <algorithm>
#include <cmath>

namespace hv::fsi {

DampingField damping_from_mask(const MacGrid& g, double kappa,
                               const std::function<double(const Eigen::Vector3d&)>& mask) {
  DampingField k;
  for (int d = 0; d < 3; ++d) {
    const auto m = g.face_dims(d);
    k[d].assign(g.n_faces(d), 0.0);
    for (int kk = 0; kk < m[2]; ++kk)
      for (int j = 0; j < m[1]; ++j)
        for (int i = 0; i < m[0]; ++i)
          k[d][g.face_index(d, i, j, kk)] = kappa * mask(g.face_position(d, i, j, kk));
  }
  return k;
}

DampingField damping_outside_cylinder(const MacGrid& g, int axis, const Eigen::Vector3d& centre,
                                      double radius, double kappa) {
  return damping_from_mask(g, kappa, [&](const Eigen::Vector3d& x) {
    Eigen::Vector3d r = x - centre;
    r[axis] = 0.0;
    return r.norm() > radius ? 1.0 : 0.0;
  });
}

size_t hold_near_points(const MacGrid& g, const std::vector<Eigen::Vector3d>& points, double radius,
                        double kappa, DampingField& k) {
  size_t raised = 0;
  const double r2 = radius * radius;
  for (int d = 0; d < 3; ++d) {
    if (k[d].empty()) k[d].assign(g.n_faces(d), 0.0);
    const auto m = g.face_dims(d);
    // DOF (i, j, k) of component d sits at lo + h (idx + 1/2), except idx along d: lo + h idx.
    for (const Eigen::Vector3d& x : points) {
      std::array<int, 3> a, b;
      for (int e = 0; e < 3; ++e) {
        const double shift = e == d ? 0.0 : 0.5;
        a[e] = int(std::ceil((x[e] - radius - g.lo[e]) / g.h - shift));
        b[e] = int(std::floor((x[e] + radius - g.lo[e]) / g.h - shift));
        if (!g.periodic[e]) {
          a[e] = std::max(a[e], 0);
          b[e] = std::min(b[e], m[e] - 1);
        } else if (b[e] - a[e] + 1 > m[e]) {
          b[e] = a[e] + m[e] - 1;  // a radius wider than the box: each DOF once
        }
      }
      for (int kk = a[2]; kk <= b[2]; ++kk)
        for (int j = a[1]; j <= b[1]; ++j)
          for (int i = a[0]; i <= b[0]; ++i) {
            const int idx[3] = {i, j, kk};
            double dist2 = 0.0;
            int w[3];
            for (int e = 0; e < 3; ++e) {
              const double shift = e == d ? 0.0 : 0.5;
              const double xe = g.lo[e] + g.h * (idx[e] + shift);
              dist2 += (xe - x[e]) * (xe - x[e]);
              w[e] = g.periodic[e] ? ((idx[e] % m[e]) + m[e]) % m[e] : idx[e];
            }
            if (dist2 > r2) continue;
            double& kv = k[d][g.face_index(d, w[0], w[1], w[2])];
            if (kv < kappa) {
              kv = kappa;
              ++raised;
            }
          }
    }
  }
  return raised;
}

}  // namespace hv::fsi
