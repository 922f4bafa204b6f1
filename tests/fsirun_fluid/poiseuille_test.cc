// Pressure-driven flows between traction faces (p = dp at -x, 0 at +x), mu = 0.04, rho = 1.
//
// Plane channel (walls on y, periodic z): Q per width = H^3 dp / (12 mu L). On the MAC grid
// with the wall halfway between a cell centre and its ghost (u_ghost = -u_0) the discrete
// steady profile is the exact parabola plus the constant c = G h^2 / (8 mu) (the parabola
// solves the interior 3-point equation exactly; the ghost condition -u_0 = u(-h/2) fixes c),
// and the midpoint sum of the parabola exceeds its integral by G H h^2 / (24 mu), so
//   Q_h / Q - 1 = (1/8 + 1/24) h^2 H (12 / H^3) = 2 (h/H)^2   exactly.
//
// Hagen-Poiseuille pipe: a square box (walls on y, z) whose fluid outside radius R is held by
// implicit Brinkman damping kappa = 0.25 rho/dt (fsi-spec.md §2.5): Q vs pi R^4 dp / (8 mu L);
// the effective radius R_eff = (8 mu L Q / (pi dp))^(1/4) must approach R as h shrinks.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid_test_util.h"
#include "fsirun/fluid/damping.h"

namespace hv::fsi {
namespace {

// Runs to steady state; returns the outward flux through +x (ml/s).
double run_to_steady(NavierStokes& ns, double dt, double t_end) {
  const int steps = int(std::ceil(t_end / dt));
  for (int s = 0; s < steps; ++s) ns.advance(dt);
  return ns.face_flux(face_id(0, 1));
}

TEST(FluidPoiseuille, PlaneChannelFlux) {
  using namespace test;
  const double H = 0.2, dp = 1.0, mu = 0.04;
  for (int ny : {8, 16}) {
    const double h = H / ny;
    std::array<FaceCondition, 6> faces{traction(dp), traction(0), wall(),
                                       wall(),       periodic(),  periodic()};
    const MacGrid g = make_grid({4, ny, 2}, h, {0, 0, 0}, faces);
    BoxBoundary bc(g, faces);
    NavierStokes ns(g, bc, FluidProperties{1.0, mu});
    const double L = 4 * h, width = 2 * h;
    const double dt = 0.08 * h * h / (mu / 1.0);
    // Start from the exact parabola; the O(h^2) discrete offset relaxes with the slowest mode
    // exp(-pi^2 nu t / H^2): t_end = 14 H^2 / (pi^2 nu) leaves e^-14 of it.
    const double G = dp / L;
    auto& u = ns.mutable_state().u;
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i <= 4; ++i) {
          const double y = g.face_position(0, i, j, k)[1];
          u.c[0][g.face_index(0, i, j, k)] = G / (2 * mu) * y * (H - y);
        }
    const double q = run_to_steady(ns, dt, 14 * H * H / (M_PI * M_PI * mu)) / width;
    const double q_exact = H * H * H * dp / (12 * mu * L);
    const double rel = q / q_exact - 1;
    const double predicted = 2.0 * (h / H) * (h / H);  // discrete excess, see the header
    std::cout << "channel ny=" << ny << ": Q/width " << q << " vs H^3 dp/(12 mu L) " << q_exact
              << ", rel. error " << rel << " (predicted 2 (h/H)^2 = " << predicted << ")\n";
    EXPECT_NEAR(rel, predicted, 1e-6);
    EXPECT_LT(ns.max_divergence() * h / ns.max_velocity(), 1e-12);
  }
}

double pipe_effective_radius(int n, double* rel_flux_error) {
  using namespace test;
  const double R = 0.1, side = 0.25, dp = 1.0, mu = 0.04;
  const double h = side / n;
  std::array<FaceCondition, 6> faces{traction(dp), traction(0), wall(), wall(), wall(), wall()};
  const MacGrid g = make_grid({4, n, n}, h, {0, -side / 2, -side / 2}, faces);
  BoxBoundary bc(g, faces);
  NavierStokes ns(g, bc, FluidProperties{1.0, mu});
  const double dt = 0.08 * h * h / mu;
  const DampingField k =
      damping_outside_cylinder(g, 0, Eigen::Vector3d::Zero(), R, reference_kappa(1.0, dt));
  for (int d = 0; d < 3; ++d) ns.set_damping(d, k[d]);
  const double L = 4 * h;
  // Start from the exact profile G (R^2 - r^2) / (4 mu) inside R; the slowest pipe mode
  // decays as exp(-j01^2 nu t / R^2), j01 = 2.405: t_end = 14 R^2 / (j01^2 nu).
  auto& u = ns.mutable_state().u;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i <= 4; ++i) {
        const auto x = g.face_position(0, i, j, k);
        const double r2 = x[1] * x[1] + x[2] * x[2];
        u.c[0][g.face_index(0, i, j, k)] = r2 < R * R ? dp / L / (4 * mu) * (R * R - r2) : 0.0;
      }
  const double q = run_to_steady(ns, dt, 14 * R * R / (2.405 * 2.405 * mu));
  const double q_exact = M_PI * std::pow(R, 4) * dp / (8 * mu * L);
  *rel_flux_error = q / q_exact - 1;
  return std::pow(8 * mu * L * q / (M_PI * dp), 0.25);
}

TEST(FluidPoiseuille, PipeWithBrinkmanWall) {
  const double R = 0.1;
  double e16, e32;
  const double r16 = pipe_effective_radius(16, &e16), r32 = pipe_effective_radius(32, &e32);
  const double h16 = 0.25 / 16, h32 = 0.25 / 32;
  std::cout << "pipe n=16 (h=" << h16 << "): R_eff " << r16 << " (R_eff-R)/h " << (r16 - R) / h16
            << ", Q rel. error " << e16 << "\n";
  std::cout << "pipe n=32 (h=" << h32 << "): R_eff " << r32 << " (R_eff-R)/h " << (r32 - R) / h32
            << ", Q rel. error " << e32 << "\n";
  // The masked staircase and the damping layer put the wall within O(h) of R; the error in
  // R must shrink under refinement.
  EXPECT_LT(std::abs(r16 - R), h16);
  EXPECT_LT(std::abs(r32 - R), h32);
  EXPECT_LT(std::abs(r32 - R), std::abs(r16 - R));
}

}  // namespace
}  // namespace hv::fsi
