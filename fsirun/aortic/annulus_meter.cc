#include "fsirun/aortic/annulus_meter.h"

#include <cmath>

namespace hv::fsi {

double PlaneMeter::flux(const FaceField& u, double h) const {
  if (axis < 0) return std::nan("");
  double q = 0.0;
  for (size_t i : dofs) q += u.c[axis][i];  // fixed order: deterministic
  return sign * q * h * h;
}

PlaneMeter annulus_meter(const MacGrid& g, const Eigen::Vector3d& centre,
                         const Eigen::Vector3d& normal, double radius) {
  PlaneMeter m;
  int a = 0;
  normal.cwiseAbs().maxCoeff(&a);
  if (std::abs(std::abs(normal[a]) - 1.0) > 1e-9) return m;  // not axis aligned
  m.axis = a;
  m.sign = normal[a] > 0 ? 1.0 : -1.0;
  const auto dims = g.face_dims(a);
  const int plane = int(std::lround((centre[a] - g.lo[a]) / g.h));
  if (plane < 0 || plane >= dims[a]) return PlaneMeter{};
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const int idx[3] = {i, j, k};
        if (idx[a] != plane) continue;
        const auto x = g.face_position(a, i, j, k);
        Eigen::Vector3d r(x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]);
        r[a] = 0.0;
        if (r.norm() <= radius) m.dofs.push_back(g.face_index(a, i, j, k));
      }
  return m;
}

}  // namespace hv::fsi
