#include "fsirun/damping.h"

namespace hv::fsi {

DampingField damping_from_mask(const MacGrid& g, double kappa,
                               const std::function<double(const Eigen::Vector3d&)>& mask) {
  DampingField k;
  for (int d = 0; d < 3; ++d) {
    const auto m = g.face_dims(d);
    k[d].assign(g.n_faces(d), 0.0);
    for (int kk = 0; kk < m[2]; ++kk)
      for (int j = 0; j < m[1]; ++j)
        for (int i = 0; i < m[0]; ++i) k[d][g.face_index(d, i, j, kk)] = kappa * mask(g.face_position(d, i, j, kk));
  }
  return k;
}

DampingField damping_outside_cylinder(const MacGrid& g, int axis, const Eigen::Vector3d& centre, double radius,
                                      double kappa) {
  return damping_from_mask(g, kappa, [&](const Eigen::Vector3d& x) {
    Eigen::Vector3d r = x - centre;
    r[axis] = 0.0;
    return r.norm() > radius ? 1.0 : 0.0;
  });
}

}  // namespace hv::fsi
