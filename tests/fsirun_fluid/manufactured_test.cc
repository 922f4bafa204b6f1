// Manufactured solution in a periodic box (2-D in x-y, two periodic cells in z), built from
// the stream function  psi = a(t) sin x sin 2y + b cos y,  a = cos t, b = 1/2:
//   u = psi_y = 2a sin x cos 2y - b sin y,   v = -psi_x = -a cos x sin 2y,   p = sin t cos x cos y,
// with the body force  f = rho (u_t + u . grad u) + grad p - mu Lap u  evaluated at t^{n+1/2}.
// Two modes of different wavenumber make (u . grad) u a non-gradient field, so the velocity
// error is not hidden in the pressure (unlike Taylor-Green). Observed order 1.8-2.2 in L2 and
// max for u and p on the pair 64/128 (validation.md; slow test), dt = 0.08 h, t_end = 1 s, mu =
// 0.04.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fluid_test_util.h"

namespace hv::fsi {
namespace {

struct Exact {
  double rho, mu, b = 0.5;
  double a(double t) const { return std::cos(t); }
  double da(double t) const { return -std::sin(t); }
  double u(double x, double y, double t) const {
    return 2 * a(t) * std::sin(x) * std::cos(2 * y) - b * std::sin(y);
  }
  double v(double x, double y, double t) const { return -a(t) * std::cos(x) * std::sin(2 * y); }
  double p(double x, double y, double t) const { return std::sin(t) * std::cos(x) * std::cos(y); }
  // f_x = rho (u_t + u u_x + v u_y) + p_x - mu Lap u
  double fx(double x, double y, double t) const {
    const double A = a(t);
    const double ux = 2 * A * std::cos(x) * std::cos(2 * y),
                 uy = -4 * A * std::sin(x) * std::sin(2 * y) - b * std::cos(y);
    const double ut = 2 * da(t) * std::sin(x) * std::cos(2 * y);
    const double lap = -10 * A * std::sin(x) * std::cos(2 * y) + b * std::sin(y);
    const double px = -std::sin(t) * std::sin(x) * std::cos(y);
    return rho * (ut + u(x, y, t) * ux + v(x, y, t) * uy) + px - mu * lap;
  }
  // f_y = rho (v_t + u v_x + v v_y) + p_y - mu Lap v
  double fy(double x, double y, double t) const {
    const double A = a(t);
    const double vx = A * std::sin(x) * std::sin(2 * y),
                 vy = -2 * A * std::cos(x) * std::cos(2 * y);
    const double vt = -da(t) * std::cos(x) * std::sin(2 * y);
    const double lap = 5 * A * std::cos(x) * std::sin(2 * y);
    const double py = -std::sin(t) * std::cos(x) * std::sin(y);
    return rho * (vt + u(x, y, t) * vx + v(x, y, t) * vy) + py - mu * lap;
  }
};

struct Errors {
  double u_l2, u_max, p_l2, p_max;
};

Errors run(int n, double dt_over_h = 0.08, double t_end = 1.0) {
  using namespace test;
  std::array<FaceCondition, 6> faces{periodic(), periodic(), periodic(),
                                     periodic(), periodic(), periodic()};
  const double h = 2 * M_PI / n;
  const MacGrid g = make_grid({n, n, 2}, h, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  FluidProperties fp;
  NavierStokes ns(g, bc, fp);
  const Exact ex{fp.rho, fp.mu};
  auto& u = ns.mutable_state().u;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        auto xu = g.face_position(0, i, j, k), xv = g.face_position(1, i, j, k);
        u.c[0][g.face_index(0, i, j, k)] = ex.u(xu[0], xu[1], 0);
        u.c[1][g.face_index(1, i, j, k)] = ex.v(xv[0], xv[1], 0);
      }
  const int steps = int(std::ceil(t_end / (dt_over_h * h)));
  const double dt = t_end / steps;
  FaceField f;
  f.resize(g);
  for (int s = 0; s < steps; ++s) {
    const double th = (s + 0.5) * dt;  // f^{n+1/2}
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          auto xu = g.face_position(0, i, j, k), xv = g.face_position(1, i, j, k);
          f.c[0][g.face_index(0, i, j, k)] = ex.fx(xu[0], xu[1], th);
          f.c[1][g.face_index(1, i, j, k)] = ex.fy(xv[0], xv[1], th);
        }
    ns.advance(f, dt);
  }
  const double t = ns.time();
  Errors e{0, 0, 0, 0};
  double su = 0;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        auto xu = g.face_position(0, i, j, k), xv = g.face_position(1, i, j, k);
        const double eu = ns.velocity().c[0][g.face_index(0, i, j, k)] - ex.u(xu[0], xu[1], t);
        const double ev = ns.velocity().c[1][g.face_index(1, i, j, k)] - ex.v(xv[0], xv[1], t);
        su += eu * eu + ev * ev;
        e.u_max = std::max({e.u_max, std::abs(eu), std::abs(ev)});
      }
  e.u_l2 = std::sqrt(su / (4.0 * n * n));
  const auto& p = ns.pressure();
  std::vector<double> ep(p.size());
  double em = 0;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        auto x = g.cell_centre(i, j, k);
        const size_t c = g.cell_index(i, j, k);
        ep[c] = p[c] - ex.p(x[0], x[1], t - 0.5 * dt);  // p^{n+1/2}
        em += ep[c];
      }
  em /= ep.size();  // p is defined up to a constant
  double sp = 0;
  for (double v : ep) sp += (v - em) * (v - em), e.p_max = std::max(e.p_max, std::abs(v - em));
  e.p_l2 = std::sqrt(sp / ep.size());
  return e;
}

void check_orders(const std::vector<int>& ns, bool upper_bound) {
  std::vector<Errors> e;
  for (int n : ns) e.push_back(run(n));
  for (size_t r = 0; r < e.size(); ++r)
    std::cout << "n=" << ns[r] << "  u L2 " << e[r].u_l2 << "  u max " << e[r].u_max << "  p L2 "
              << e[r].p_l2 << "  p max " << e[r].p_max << "\n";
  for (size_t r = 0; r + 1 < e.size(); ++r) {
    const double o[4] = {
        std::log2(e[r].u_l2 / e[r + 1].u_l2), std::log2(e[r].u_max / e[r + 1].u_max),
        std::log2(e[r].p_l2 / e[r + 1].p_l2), std::log2(e[r].p_max / e[r + 1].p_max)};
    std::cout << "order " << ns[r] << "->" << ns[r + 1] << ": u L2 " << o[0] << ", u max " << o[1]
              << ", p L2 " << o[2] << ", p max " << o[3] << "\n";
    if (r + 2 == e.size())
      for (double v : o) {
        EXPECT_GE(v, 1.8);
        if (upper_bound) {
          EXPECT_LE(v, 2.2);
        }
      }
  }
}

#ifdef HV_MMS_FINE
// Full window on the asymptotic pair 64/128 (measured: u 1.98/2.03, p 2.16/2.13).
TEST(FluidManufacturedFine, SecondOrderInUAndP) { check_orders({32, 64, 128}, true); }
#else
// Default set: 16/32/64 is still pre-asymptotic for p (measured 2.29/2.22 on 32->64), so
// the short test asserts the lower bound; the slow one the whole window.
TEST(FluidManufactured, AtLeastSecondOrderInUAndP) { check_orders({16, 32, 64}, false); }
#endif

}  // namespace
}  // namespace hv::fsi
