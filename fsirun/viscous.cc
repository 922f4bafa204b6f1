#include "fsirun/deterministic_sum.h"
#include "fsirun/viscous.h"

namespace hv::fsi {

void viscous_ab2_and_damping(const MacGrid& g, const PaddedField& pad, const FaceField& f,
                             const std::array<std::vector<double>, 3>& kappa, const MomentumArgs& a, FaceField& h_old,
                             FaceField& work) {
  const bool par = use_threads(g.n_cells());
  const double mu_h2 = a.mu / (g.h * g.h);
  const double rdt = a.rho / a.dt;
  const double c_new = a.first_step ? 1.0 : 1.5, c_old = a.first_step ? 0.0 : -0.5;
  const double inv_h = 1.0 / g.h, inv_rdt = 1.0 / rdt;
  const int nx = g.n[0], ny = g.n[1];
  for (int d = 0; d < 3; ++d) {
    const int nd = g.n[d];
    const bool per = g.periodic[d];
    const long cs = d == 0 ? 1 : d == 1 ? long(nx) : long(nx) * ny;  // cell stride along d
    const PaddedComponent& q = pad.c[d];
    const long sy = q.sy(), sz = q.sz();
    const auto m = q.m;
    const double* kd = kappa[d].empty() ? nullptr : kappa[d].data();
    const double* fd = f.c[d].empty() ? nullptr : f.c[d].data();
    const double fc = a.f_const[d];
    double* hd = h_old.c[d].data();
    double* out = work.c[d].data();
#pragma omp parallel for schedule(static) if (par)
    for (int k = 0; k < m[2]; ++k)
      for (int j = 0; j < m[1]; ++j) {
        const double* c = q.v.data() + q.at(0, j, k);
        const size_t row = (size_t(k) * m[1] + j) * m[0];
        double* o = out + row;
        double* ho = hd + row;
        const double* fr = fd ? fd + row : nullptr;
        const double* kr = kd ? kd + row : nullptr;
        for (int i = 0; i < m[0]; ++i) {
          const double lap = c[i - 1] + c[i + 1] + c[i - sy] + c[i + sy] + c[i - sz] + c[i + sz] - 6.0 * c[i];
          const double hn = o[i] + mu_h2 * lap;  // H^n
          const double rhs = rdt * c[i] + fc + (fr ? fr[i] : 0.0) + c_new * hn + c_old * ho[i];
          ho[i] = hn;
          const double kap = kr ? kr[i] : 0.0;
          if (kap > 0.0 && a.p_prev) {
            // G = grad p^n at this face (interior faces; periodic wrap), 0 on boundary DOFs
            const int idx[3] = {i, j, k};
            const int id = idx[d];
            double G = 0.0;
            if ((id > 0 && id < nd) || (per && id == 0)) {
              const size_t cp = (size_t(k) * ny + j) * nx + i;  // the cell above the face
              const size_t cm = id == 0 ? cp + size_t(cs) * size_t(nd - 1) : cp - size_t(cs);
              G = (a.p_prev[cp] - a.p_prev[cm]) * inv_h;
            }
            o[i] = (rhs - G) / (rdt + kap) + G * inv_rdt;
          } else {
            o[i] = rhs / (rdt + kap);
          }
        }
      }
  }
}

}  // namespace hv::fsi
