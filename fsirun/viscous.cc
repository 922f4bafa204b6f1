#include "fsirun/viscous.h"

namespace hv::fsi {

void viscous_and_damping(const MacGrid& g, const PaddedField& pad, const std::array<std::vector<double>, 3>& kappa,
                         double rho, double mu, double dt, FaceField& u) {
  const double mu_h2 = mu / (g.h * g.h);
  const double rdt = rho / dt, inv_rdt = dt / rho;
  for (int d = 0; d < 3; ++d) {
    const PaddedComponent& q = pad.c[d];
    const long sy = q.sy(), sz = q.sz();
    const auto m = q.m;
    const double* kd = kappa[d].empty() ? nullptr : kappa[d].data();
    double* out = u.c[d].data();
#pragma omp parallel for schedule(static)
    for (int k = 0; k < m[2]; ++k)
      for (int j = 0; j < m[1]; ++j) {
        const double* c = q.v.data() + q.at(0, j, k);
        const size_t row = (size_t(k) * m[1] + j) * m[0];
        double* o = out + row;
        if (kd) {
          const double* kr = kd + row;
          for (int i = 0; i < m[0]; ++i) {
            const double lap = c[i - 1] + c[i + 1] + c[i - sy] + c[i + sy] + c[i - sz] + c[i + sz] - 6.0 * c[i];
            o[i] = (o[i] + mu_h2 * lap) / (rdt + kr[i]);
          }
        } else {
          for (int i = 0; i < m[0]; ++i) {
            const double lap = c[i - 1] + c[i + 1] + c[i - sy] + c[i + sy] + c[i - sz] + c[i + sz] - 6.0 * c[i];
            o[i] = (o[i] + mu_h2 * lap) * inv_rdt;
          }
        }
      }
  }
}

}  // namespace hv::fsi
