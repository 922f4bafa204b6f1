// Immersed-boundary verification with the Navier-Stokes solver (validation.md):
//  - pressurized membrane: a circular cylinder of springs in a thin periodic slab holds a
//    pressure jump equal to its line tension over the radius, K/R (IBAMR's unit-box example:
//    L = 1, mu = 0.01, rho = 1, K = 1, N = 64, R = 0.25, IB_4: jump 4);
//  - ellipse relaxation: an ellipse with a b = R^2 oscillates toward the circle of radius R;
//    the enclosed area drifts, and the drift per unit time shrinks as h is refined.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "common/geometry.h"
#include "common/structure_io.h"
#include "fsirun/fluid/boundary_conditions.h"
#include "fsirun/fluid/navier_stokes.h"
#include "fsirun/ib/ib_method.h"

namespace hv::fsi::ib {
namespace {

struct Slab {
  MacGrid grid;
  std::unique_ptr<NavierStokes> fluid;
};

// Periodic unit box in x, y; nz = 4 cells in z (periodic): a 2-D problem in 3-D.
Slab periodic_slab(int N, double mu) {
  Slab s;
  s.grid.n = {N, N, 4};
  s.grid.h = 1.0 / N;
  s.grid.periodic = {true, true, true};
  std::array<FaceCondition, 6> faces;
  for (auto& f : faces) f.kind = FaceKind::kPeriodic;
  BoxBoundary bc(s.grid, faces);
  FluidProperties props;
  props.rho = 1.0;
  props.mu = mu;
  s.fluid = std::make_unique<NavierStokes>(s.grid, bc, props);
  return s;
}

// Closed rings of M markers (semi-axes a, b about the box centre) on layers spaced h/2 in z,
// neighbours joined by zero-rest-length springs of stiffness kappa_s (dyn/cm): the tension is
// T = kappa_s |D|, a line tension T/dz (dyn/cm).
hv::Structure elliptic_cylinder(const MacGrid& g, int M, double a, double b, double kappa_s,
                                int& layers) {
  hv::Structure s;
  s.name = "membrane";
  const double Lz = g.n[2] * g.h;
  layers = int(std::lround(Lz / (0.5 * g.h)));
  for (int l = 0; l < layers; ++l)
    for (int m = 0; m < M; ++m) {
      const double t = 2.0 * M_PI * m / M;
      s.vertices.push_back(
          Vec3(0.5 + a * std::cos(t), 0.5 + b * std::sin(t), (l + 0.5) * Lz / layers));
    }
  for (int l = 0; l < layers; ++l)
    for (int m = 0; m < M; ++m) {
      hv::Spring sp;
      sp.i = l * M + m;
      sp.j = l * M + (m + 1) % M;
      if (sp.i > sp.j) std::swap(sp.i, sp.j);
      sp.kappa = kappa_s;
      sp.rest = 0.0;
      sp.fn = 0;
      s.springs.push_back(sp);
    }
  return s;
}

// Mean enclosed area of the rings (polygon area per layer).
double mean_ring_area(const std::vector<Vec3>& X, int M, int layers) {
  double A = 0.0;
  for (int l = 0; l < layers; ++l) {
    std::vector<Vec3> ring(X.begin() + l * M, X.begin() + (l + 1) * M);
    A += hv::polygon_area(ring);
  }
  return A / layers;
}

TEST(Membrane, PressureJumpEqualsTensionOverRadius) {
  const int N = 64;
  const double R = 0.25, K = 1.0;  // line tension K (dyn/cm)
  Slab s = periodic_slab(N, 0.01);
  const int M = int(std::lround(2 * M_PI * R / (0.5 * s.grid.h)));  // spacing ~ h/2
  int layers = 0;
  const double dz = 0.5 * s.grid.h;
  const double chord = 2 * R * std::sin(M_PI / M);
  // T = kappa_s * chord = K dz  (tension per layer = line tension x layer spacing)
  hv::Structure st = elliptic_cylinder(s.grid, M, R, R, K * dz / chord, layers);
  ASSERT_NEAR(layers * dz, s.grid.n[2] * s.grid.h, 1e-12);
  IBMethod ib(s.grid, ghost_rules_of(*s.fluid));
  StructureOptions opt;
  opt.name = "membrane";
  opt.kernel = Kernel::kIB4;
  ib.add_structure(st, opt);
  const double dt = 0.001;
  for (int n = 0; n < 50; ++n) ib.step(*s.fluid, dt);
  // Mean pressure well inside (r < R - 4h) minus well outside (r > R + 4h), cell centres.
  const auto& p = s.fluid->pressure();
  double pin = 0, pout = 0;
  long nin = 0, nout = 0;
  for (int k = 0; k < s.grid.n[2]; ++k)
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i) {
        const Vec3 x = s.grid.cell_centre(i, j, k);
        const double r = std::hypot(x[0] - 0.5, x[1] - 0.5);
        const double v = p[s.grid.cell_index(i, j, k)];
        if (r < R - 4 * s.grid.h) pin += v, ++nin;
        if (r > R + 4 * s.grid.h) pout += v, ++nout;
      }
  const double jump = pin / nin - pout / nout;
  const double Rnow = std::sqrt(mean_ring_area(ib.positions(), M, layers) / M_PI);
  std::printf(
      "membrane N=%d M=%d IB_4: pressure jump %.5f, K/R = %.5f (R %.5f now), rel err %.3e; "
      "max |u| %.2e\n",
      N, M, jump, K / R, Rnow, std::fabs(jump - K / R) / (K / R), s.fluid->max_velocity());
  std::printf("%s", ib.timing_table().c_str());
  // A polygon of M chords has a slightly smaller perimeter than the circle: the discrete
  // Laplace law for the polygon is jump = T M sin(pi/M)... = K/R to O(1/M^2); the remaining
  // error is the smeared interface (O(h)).
  EXPECT_NEAR(jump, K / R, 0.02 * K / R);
}

// Relative area drift per unit time of an ellipse (a b = R^2) relaxing over t_end.
double ellipse_area_drift(int N, double t_end, double* area_ratio_out) {
  const double R = 0.25, a = 1.25 * R, b = R / 1.25;
  Slab s = periodic_slab(N, 0.01);
  const int M = int(std::lround(2 * M_PI * R / (0.5 * s.grid.h)));
  int layers = 0;
  const double dz = 0.5 * s.grid.h;
  const double chord = 2 * R * std::sin(M_PI / M);
  hv::Structure st = elliptic_cylinder(s.grid, M, a, b, 1.0 * dz / chord, layers);
  IBMethod ib(s.grid, ghost_rules_of(*s.fluid));
  StructureOptions opt;
  opt.name = "membrane";
  opt.kernel = Kernel::kIB4;
  ib.add_structure(st, opt);
  const double A0 = mean_ring_area(ib.positions(), M, layers);
  const double dt = 0.064 / N;  // dt ~ h: the same number of steps per unit time per h
  const int steps = int(std::lround(t_end / dt));
  double xmax_min = 1e9, xmax_max = 0;
  for (int n = 0; n < steps; ++n) {
    ib.step(*s.fluid, dt);
    double xm = 0;
    for (int m = 0; m < 1; ++m) xm = ib.positions()[0][0] - 0.5;  // semi-axis along x of layer 0
    xmax_min = std::min(xmax_min, xm);
    xmax_max = std::max(xmax_max, xm);
  }
  const double A1 = mean_ring_area(ib.positions(), M, layers);
  if (area_ratio_out) *area_ratio_out = A1 / A0;
  std::printf(
      "ellipse N=%d M=%d: %d steps dt %.2e, x semi-axis range [%.4f, %.4f] (R = %.4f), "
      "area %.6e -> %.6e, drift %.3e per unit time\n",
      N, M, steps, dt, xmax_min, xmax_max, R, A0, A1, (A1 - A0) / A0 / t_end);
  return (A1 - A0) / A0 / t_end;
}

void check_drift_shrinks(int N) {
  const double t_end = 0.5;  // about half an oscillation period
  double r1 = 0, r2 = 0;
  const double d1 = ellipse_area_drift(N, t_end, &r1);
  const double d2 = ellipse_area_drift(2 * N, t_end, &r2);
  std::printf("area drift per unit time: h=1/%d %.3e, h=1/%d %.3e, ratio %.2f (order %.2f)\n", N,
              d1, 2 * N, d2, d1 / d2, std::log2(std::fabs(d1 / d2)));
  EXPECT_LT(std::fabs(d2), std::fabs(d1));
  EXPECT_LT(std::fabs(d2), 0.05);  // a few percent per unit time at most on the finer grid
}

TEST(Membrane, EllipseAreaDriftShrinksWithH) { check_drift_shrinks(16); }
// Label slow (ctest fsirun_ib_membrane_slow): h = 1/32 and 1/64.
TEST(Membrane, DISABLED_EllipseAreaDriftShrinksWithHFine) { check_drift_shrinks(32); }

// The whole coupled step (IB + Navier-Stokes): the same thread count reproduces the run bit
// for bit; 1 and 2 threads agree to round-off.
std::vector<Vec3> ellipse_positions_after(int threads, int steps) {
  omp_set_num_threads(threads);
  Slab s = periodic_slab(32, 0.01);
  int layers = 0;
  const int M = 101;
  hv::Structure st = elliptic_cylinder(s.grid, M, 0.3125, 0.2, 0.5, layers);
  IBMethod ib(s.grid, ghost_rules_of(*s.fluid));
  StructureOptions opt;
  opt.name = "membrane";
  opt.kernel = Kernel::kIB5;
  ib.add_structure(st, opt);
  for (int n = 0; n < steps; ++n) ib.step(*s.fluid, 0.002);
  omp_set_num_threads(2);
  return ib.positions();
}

TEST(Determinism, CoupledStepSameThreadsBitIdenticalOneVsTwoRoundOff) {
  const auto a = ellipse_positions_after(2, 30), b = ellipse_positions_after(2, 30);
  const auto c = ellipse_positions_after(1, 30);
  double d12 = 0.0, moved = 0.0;
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k], b[k]) << "marker " << k;
    d12 = std::max(d12, (a[k] - c[k]).norm());
  }
  const auto x0 = ellipse_positions_after(1, 0);
  for (size_t k = 0; k < a.size(); ++k) moved = std::max(moved, (a[k] - x0[k]).norm());
  std::printf(
      "coupled step, 30 steps: max |X(2 threads) - X(1 thread)| = %.2e cm (markers moved up to "
      "%.2e cm)\n",
      d12, moved);
  EXPECT_LT(d12, 1e-13);
}

// A target point under a constant load in Navier-Stokes flow settles where the target spring
// carries the load: kappa (X - X_target) = F. In a closed box (no-slip walls) the fluid comes
// to rest, so the net force on it, F + kappa (X_target - X), must vanish. (In a periodic box
// the momentum given to the mean flow during the transient decays only slowly.)
TEST(TargetPoint, TetheredPointSettlesInNavierStokesFlow) {
  const int N = 16;
  Slab s;
  s.grid.n = {N, N, 8};
  s.grid.h = 1.0 / N;
  std::array<FaceCondition, 6> faces;
  for (auto& f : faces) f.kind = FaceKind::kVelocity;
  BoxBoundary bc(s.grid, faces);
  FluidProperties props;
  props.mu = 0.1;
  s.fluid = std::make_unique<NavierStokes>(s.grid, bc, props);
  hv::Structure st;
  st.name = "point";
  const Vec3 anchor(0.47, 0.52, 0.26);
  st.vertices = {anchor};
  const double kappa = 10.0;
  st.targets = {{0, kappa, 0.0}};
  IBMethod ib(s.grid, ghost_rules_of(*s.fluid));
  StructureOptions opt;
  opt.name = "point";
  opt.kernel = Kernel::kIB5;
  ib.add_structure(st, opt);
  const Vec3 load(2e-3, -1e-3, 0.5e-3);
  ib.set_external_force({load});
  for (int n = 0; n < 400; ++n) ib.step(*s.fluid, 0.003);
  const Vec3 disp = ib.positions()[0] - anchor;
  const double err = (kappa * disp - load).norm() / load.norm();
  std::printf(
      "NS tethered point: kappa*disp = (%.4e, %.4e, %.4e), load (%.1e, %.1e, %.1e), rel err %.2e, "
      "|U| %.2e\n",
      kappa * disp[0], kappa * disp[1], kappa * disp[2], load[0], load[1], load[2], err,
      ib.velocities()[0].norm());
  EXPECT_LT(err, 1e-6);
}

}  // namespace
}  // namespace hv::fsi::ib
