// Mean pressure over lumen plane slices: a pressure linear along the vessel axis gives the
// exact gradient (trilinear interpolation reproduces linear fields), for an axis along z and
// for a tilted axis with oblique planes (fsi-spec.md §5.2).
#include "tools/valvemetrics/lumen_plane_slice.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hv::metrics {
namespace {

CellGrid grid() {
  CellGrid g;
  g.n = {40, 40, 60};
  g.lo = {-2.0, -2.0, -3.0};
  g.h = {0.1, 0.1, 0.1};
  return g;
}

Eigen::Vector3d centre(const CellGrid& g, int i, int j, int k) {
  return {g.lo[0] + (i + 0.5) * g.h[0], g.lo[1] + (j + 0.5) * g.h[1], g.lo[2] + (k + 0.5) * g.h[2]};
}

// Lumen: cylinder of radius R about the axis a through the origin; p = p0 + b (x . a).
void fields(const CellGrid& g, const Eigen::Vector3d& a, double R, double p0, double b,
            std::vector<double>& lumen, std::vector<double>& p) {
  lumen.assign(g.cells(), 0.0);
  p.assign(g.cells(), 0.0);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        Eigen::Vector3d x = centre(g, i, j, k);
        double s = x.dot(a);
        lumen[g.index(i, j, k)] = (x - s * a).norm() < R ? 1.0 : 0.0;
        p[g.index(i, j, k)] = p0 + b * s;
      }
}

TEST(LumenPlaneSlice, LinearPressureAlongTheAxisGivesTheExactGradient) {
  CellGrid g = grid();
  const Eigen::Vector3d a = Eigen::Vector3d::UnitZ();
  const double R = 1.2, p0 = 1.0e4, b = -2000.0;  // dyn/cm^2, dyn/cm^3
  std::vector<double> lumen, p;
  fields(g, a, R, p0, b, lumen, p);
  LumenPlaneSlice lvot(g, lumen, {Eigen::Vector3d(0.03, -0.02, -1.0), a});
  LumenPlaneSlice stj(g, lumen, {Eigen::Vector3d(0.0, 0.0, 1.5), a});
  ASSERT_GT(lvot.samples(), 1000u);
  EXPECT_NEAR(lvot.mean(p), p0 + b * -1.0, 1e-8 * p0);
  EXPECT_NEAR(stj.mean(p), p0 + b * 1.5, 1e-8 * p0);
  EXPECT_NEAR(lvot.mean(p) - stj.mean(p), b * (-1.0 - 1.5), 1e-8 * p0);
  // Area: the "any node in the lumen" rule widens the disc by less than one diagonal cell.
  const double h = g.h[0];
  EXPECT_GT(lvot.area_cm2(), M_PI * R * R);
  EXPECT_LT(lvot.area_cm2(), M_PI * (R + std::sqrt(2.0) * h) * (R + std::sqrt(2.0) * h));
  LumenPlaneSlice all(g, lumen, {Eigen::Vector3d(0, 0, -1.0), a}, 0.25, LumenRule::kAll);
  EXPECT_LT(all.area_cm2(), M_PI * R * R);
  EXPECT_GT(all.area_cm2(), M_PI * (R - std::sqrt(2.0) * h) * (R - std::sqrt(2.0) * h));
}

TEST(LumenPlaneSlice, TiltedAxisAndObliquePlanes) {
  CellGrid g = grid();
  const Eigen::Vector3d a = Eigen::Vector3d(0.3, 0.1, 1.0).normalized();
  const double R = 0.9, p0 = 5.0e3, b = 3000.0;
  std::vector<double> lumen, p;
  fields(g, a, R, p0, b, lumen, p);
  for (double s : {-1.7, -0.4, 0.8, 1.9}) {
    LumenPlaneSlice slice(g, lumen, {s * a, a}, 0.2);
    ASSERT_GT(slice.samples(), 500u);
    EXPECT_NEAR(slice.mean(p), p0 + b * s, 1e-8 * p0) << "s = " << s;
    const double h = g.h[0];
    EXPECT_GT(slice.area_cm2(), M_PI * R * R) << "s = " << s;
    EXPECT_LT(slice.area_cm2(), M_PI * (R + std::sqrt(3.0) * h) * (R + std::sqrt(3.0) * h))
        << "s = " << s;
  }
}

TEST(LumenPlaneSlice, ConstantFieldAndEmptySlice) {
  CellGrid g = grid();
  std::vector<double> lumen, p;
  fields(g, Eigen::Vector3d::UnitZ(), 1.0, 7.0, 0.0, lumen, p);
  LumenPlaneSlice s(g, lumen, {Eigen::Vector3d(0, 0, 0.33), Eigen::Vector3d(0.2, 0, 1)});
  EXPECT_NEAR(s.mean(p), 7.0, 1e-12);
  // A plane outside the box meets no kept hexahedron.
  LumenPlaneSlice none(g, lumen, {Eigen::Vector3d(0, 0, 9.0), Eigen::Vector3d::UnitZ()});
  EXPECT_EQ(none.samples(), 0u);
  EXPECT_TRUE(std::isnan(none.mean(p)));
}

}  // namespace
}  // namespace hv::metrics
