// The .inst ring meter (fsirun/ib/ring_meter.h): flux through the surface a marker loop spans.
// Known answers: a uniform flow through a planar n-gon gives U . n times the n-gon's area; a
// flow linear across the disc (which IB_4 interpolates exactly away from boundaries and the
// midpoint rule integrates exactly) gives the same; a tilted loop sees only the normal part;
// reversing the loop or the orientation vector flips nothing but the loop's own sign rule.
#include "fsirun/ib/ring_meter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hv::fsi::ib {
namespace {

using Vec = Eigen::Vector3d;

MacGrid periodic_grid() {
  MacGrid g;
  g.n = {32, 32, 32};
  g.lo = {0.0, 0.0, 0.0};
  g.h = 0.1;
  g.periodic = {true, true, true};
  return g;
}

GhostRules periodic_rules() {
  GhostRules r;
  for (auto& d : r)
    for (auto& e : d) e = {GhostRule::kPeriodic, GhostRule::kPeriodic};
  return r;
}

// u_d(x) = a_d + b_d . x on every face of component d
FaceField affine_field(const MacGrid& g, const Vec& a, const Eigen::Matrix3d& b) {
  FaceField u;
  u.resize(g);
  for (int d = 0; d < 3; ++d) {
    const auto m = g.face_dims(d);
    for (int k = 0; k < m[2]; ++k)
      for (int j = 0; j < m[1]; ++j)
        for (int i = 0; i < m[0]; ++i) {
          const Vec x = g.face_position(d, i, j, k);
          u.c[d][g.face_index(d, i, j, k)] = a[d] + b.row(d).dot(x);
        }
  }
  return u;
}

std::vector<Vec> ring(const Vec& c, const Vec& e1, const Vec& e2, double r, int n) {
  std::vector<Vec> X;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    X.push_back(c + r * (std::cos(t) * e1 + std::sin(t) * e2));
  }
  return X;
}

std::vector<size_t> iota(size_t n) {
  std::vector<size_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

double ngon_area(double r, int n) { return 0.5 * n * r * r * std::sin(2 * M_PI / n); }

TEST(RingMeter, UniformFlowThroughAPlanarRing) {
  const MacGrid g = periodic_grid();
  RingMeter meter(g, periodic_rules(), g.h);
  const Vec U(3.0, -2.0, 50.0);
  const FaceField u = affine_field(g, U, Eigen::Matrix3d::Zero());
  const auto X = ring(Vec(1.6, 1.6, 1.6), Vec::UnitX(), Vec::UnitY(), 1.25, 192);
  const double q = meter.flux(u, X, iota(X.size()), Vec::UnitZ());
  EXPECT_NEAR(meter.area_cm2(), ngon_area(1.25, 192), 1e-12);
  EXPECT_NEAR(q, 50.0 * ngon_area(1.25, 192), 1e-9);
  EXPECT_EQ(meter.samples(), 192u * 13);  // n loop points x ceil(1.25 / 0.1) bands: cheap per step
  // orientation: along -z the same flow counts negative
  EXPECT_NEAR(meter.flux(u, X, iota(X.size()), -Vec::UnitZ()), -q, 1e-9);
}

TEST(RingMeter, LinearProfileAndTiltedRing) {
  const MacGrid g = periodic_grid();
  RingMeter meter(g, periodic_rules(), 0.5 * g.h);
  // u = (1, 2, 10 + 4 (x - 1.6) - 3 (y - 1.6)): the linear part integrates to 0 over the centred
  // n-gon
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
  b(2, 0) = 4.0;
  b(2, 1) = -3.0;
  const Vec a(1.0, 2.0, 10.0 - 4.0 * 1.6 + 3.0 * 1.6);
  const FaceField u = affine_field(g, a, b);
  const Vec c(1.6, 1.6, 1.6);
  const auto X = ring(c, Vec::UnitX(), Vec::UnitY(), 1.0, 64);
  EXPECT_NEAR(meter.flux(u, X, iota(X.size()), Vec::UnitZ()), 10.0 * ngon_area(1.0, 64), 1e-9);
  // a ring tilted 30 degrees about x: flux = (U . n) area with U the uniform flow (1, 2, 10)
  const double th = M_PI / 6;
  const Vec e2(0.0, std::cos(th), std::sin(th)), n = Vec::UnitX().cross(e2);
  const FaceField w = affine_field(g, Vec(1.0, 2.0, 10.0), Eigen::Matrix3d::Zero());
  const auto Y = ring(c, Vec::UnitX(), e2, 1.0, 64);
  EXPECT_NEAR(meter.flux(w, Y, iota(Y.size()), Vec::UnitZ()),
              Vec(1.0, 2.0, 10.0).dot(n) * ngon_area(1.0, 64), 1e-9);
}

TEST(RingMeter, RejectsDegenerateLoops) {
  const MacGrid g = periodic_grid();
  RingMeter meter(g, periodic_rules(), g.h);
  FaceField u;
  u.resize(g);
  const std::vector<Vec> X = {Vec(1, 1, 1), Vec(1.1, 1, 1)};
  EXPECT_THROW(meter.flux(u, X, {0, 1}, Vec::UnitZ()), std::invalid_argument);
}

}  // namespace
}  // namespace hv::fsi::ib
