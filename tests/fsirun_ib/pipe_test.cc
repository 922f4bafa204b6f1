// Hagen-Poiseuille flow in a pipe whose wall is a single layer of target points
// (validation.md): a periodic pipe of radius R along z driven by a uniform body force
// G = dp/L (equivalent to a pressure drop dp over the period L), no-slip box walls in x, y.
// At steady state Q = pi R^4 G / (8 mu). The IB wall smears the radius by O(h): the
// effective radius R_eff = (8 mu Q / (pi G))^(1/4) and the flux error converge at first order.
#include <gtest/gtest.h>

#include <cmath>

#include "common/structure_io.h"
#include "fsirun/fluid/boundary_conditions.h"
#include "fsirun/fluid/navier_stokes.h"
#include "fsirun/ib/ib_method.h"

namespace hv::fsi::ib {
namespace {

struct PipeResult {
  double Q, Q_exact, R_eff, h;
};

// R/h = m; box (2R + 8h) wide, 4 cells long (periodic).
PipeResult run_pipe(int m) {
  const double R = 0.25, mu = 1.0, rho = 1.0, G = 1.0;
  const double h = R / m;
  const int nxy = 2 * m + 8;
  MacGrid g;
  g.n = {nxy, nxy, 4};
  g.h = h;
  g.lo = {-0.5 * nxy * h, -0.5 * nxy * h, 0.0};
  g.periodic = {false, false, true};
  std::array<FaceCondition, 6> faces;
  for (int f = 0; f < 4; ++f) faces[f].kind = FaceKind::kVelocity;
  faces[4].kind = faces[5].kind = FaceKind::kPeriodic;
  BoxBoundary bc(g, faces);
  FluidProperties props;
  props.rho = rho;
  props.mu = mu;
  props.stokes = true;  // steady Poiseuille flow has no convective acceleration
  NavierStokes fluid(g, bc, props);
  fluid.set_constant_force({0.0, 0.0, G});
  // Wall: rings of markers spaced ~h/2 around and along the pipe, all target points.
  hv::Structure s;
  s.name = "pipe_wall";
  const int M = int(std::lround(2 * M_PI * R / (0.5 * h)));
  const int layers = 2 * g.n[2];
  for (int l = 0; l < layers; ++l)
    for (int q = 0; q < M; ++q) {
      const double t = 2 * M_PI * q / M;
      s.vertices.push_back(Vec3(R * std::cos(t), R * std::sin(t), (l + 0.5) * g.n[2] * h / layers));
    }
  const double dt = 0.08 * h * h * rho / mu;  // viscous number 0.08 < 1/12
  // Stiff enough that the wall moves << h, soft enough for the explicit step:
  // omega^2 ~ 4 kappa / (rho h^3) per marker sheet at spacing h/2.
  const double kappa = 0.05 * rho * h * h * h / (dt * dt);
  for (size_t k = 0; k < s.vertices.size(); ++k) s.targets.push_back({int(k), kappa, 0.0});
  IBMethod ib(g, ghost_rules_of(fluid));
  StructureOptions opt;
  opt.name = s.name;
  opt.kernel = Kernel::kIB4;
  ib.add_structure(s, opt);
  // about 6 viscous times R^2 / nu
  const int steps = int(std::ceil(6.0 * R * R * rho / mu / dt));
  for (int n = 0; n < steps; ++n) ib.step(fluid, dt);
  // Flux through the face plane k = 0 inside r < R (u_z at face centres).
  double Q = 0.0;
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i < g.n[0]; ++i) {
      const Vec3 x = g.face_position(2, i, j, 0);
      if (std::hypot(x[0], x[1]) < R) Q += fluid.velocity().c[2][g.face_index(2, i, j, 0)] * h * h;
    }
  double wall_motion = 0.0;
  for (size_t k = 0; k < s.vertices.size(); ++k)
    wall_motion = std::max(wall_motion, (ib.positions()[k] - s.vertices[k]).norm());
  PipeResult r;
  r.h = h;
  r.Q = Q;
  r.Q_exact = M_PI * std::pow(R, 4) * G / (8 * mu);
  r.R_eff = std::pow(8 * mu * Q / (M_PI * G), 0.25);
  std::printf(
      "pipe R/h=%d: %d markers, %d steps: Q %.6e, pi R^4 G/(8 mu) %.6e, rel err %.3e, "
      "R_eff %.5f (R %.3f, (R_eff - R)/h %.3f), max wall motion %.2e h\n",
      m, int(s.vertices.size()), steps, Q, r.Q_exact, (Q - r.Q_exact) / r.Q_exact, r.R_eff, R,
      (r.R_eff - R) / h, wall_motion / h);
  return r;
}

void check_convergence(int m) {
  const PipeResult a = run_pipe(m), b = run_pipe(2 * m);
  const double ea = std::fabs(a.Q - a.Q_exact) / a.Q_exact,
               eb = std::fabs(b.Q - b.Q_exact) / b.Q_exact;
  std::printf("pipe flux error R/h=%d %.3e, R/h=%d %.3e: observed order %.2f; R_eff %.5f -> %.5f\n",
              m, ea, 2 * m, eb, std::log2(ea / eb), a.R_eff, b.R_eff);
  EXPECT_LT(eb, ea);
  EXPECT_GT(std::log2(ea / eb), 0.8);             // at least first order (O(h) smeared wall)
  EXPECT_LT(std::fabs(b.R_eff - 0.25), 2 * b.h);  // the wall sits within the kernel width
}

TEST(Pipe, HagenPoiseuilleFluxConvergesWithH) { check_convergence(4); }
// ctest fsirun_ib_pipe_fine (slow, about 16x the coarse pair): R/h = 8 and 16.
TEST(Pipe, DISABLED_HagenPoiseuilleFluxConvergesWithHFine) { check_convergence(8); }

}  // namespace
}  // namespace hv::fsi::ib
