// Orifice area by inversion + alpha shape (fsi-spec.md §5.3) on point sets whose answer is a
// known polygon: a ring of radius R gives the inscribed n-gon (-> pi R^2), an annulus of
// leaflet-like rings gives the inner ring's n-gon, staggered rings are bracketed by the first two
// rings.
#include "tools/valvemetrics/orifice_area.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tools/valvemetrics/annulus_local_frame.h"

namespace hv::metrics {
namespace {

double ngon(int n, double a, double b) { return 0.5 * n * a * b * std::sin(2 * M_PI / n); }

TEST(OrificeArea, RingOfKnownRadiusGivesTheDisc) {
  for (int n : {64, 384}) {
    const double R = 0.8;
    std::vector<Eigen::Vector2d> ring;
    for (int j = 0; j < n; ++j)
      ring.emplace_back(R * std::cos(2 * M_PI * j / n), R * std::sin(2 * M_PI * j / n));
    OrificeArea o = orifice_area(ring);
    EXPECT_NEAR(o.area_cm2, ngon(n, R, R), 1e-12);
    EXPECT_NEAR(o.area_cm2, M_PI * R * R, M_PI * R * R * 2 * M_PI * M_PI / (3.0 * n * n));
    EXPECT_EQ(o.loops, 1u);
    EXPECT_EQ(o.boundary_points.size(), size_t(n));
  }
}

// Rings from the opening (scale 1) out to the annulus radius, n columns, `layers` copies;
// stagger shifts every other ring by half a column. Without stagger every cell between two
// circular rings is an isosceles trapezoid, hence cyclic: its two Delaunay triangles share one
// alpha and enter the shape together, so the critical shape's rim is exactly the inner ring.
std::vector<Eigen::Vector2d> leaflets(int n, int rings, double ax, double by, double R_out,
                                      int layers, bool stagger = false) {
  std::vector<Eigen::Vector2d> pts;
  for (int l = 0; l < layers; ++l)
    for (int k = 0; k < rings; ++k)
      for (int j = 0; j < n; ++j) {
        double s = double(k) / (rings - 1),
               th = 2 * M_PI * (j + (stagger ? 0.5 * (k % 2) : 0.0)) / n;
        Eigen::Vector2d inner(ax * std::cos(th), by * std::sin(th));
        Eigen::Vector2d outer(R_out * std::cos(th), R_out * std::sin(th));
        pts.push_back((1 - s) * inner + s * outer);
      }
  return pts;
}

TEST(OrificeArea, OpenLeafletsGiveTheInnerRim) {
  const int n = 96;
  auto pts = leaflets(n, 12, 0.55, 0.55, 1.25, 3);  // 3 coincident layers (merged)
  OrificeArea o = orifice_area(pts);
  EXPECT_NEAR(o.area_cm2, ngon(n, 0.55, 0.55), 1e-10);
  EXPECT_EQ(o.loops, 1u);
}

// Where the rim cells are not cyclic (staggered rings) the critical
// alpha shape may cut notches into the rim: the polygon then passes through some points of the
// second ring, so the area lies between the inner ring's n-gon and the second ring's polygon.
double second_ring_area(const std::vector<Eigen::Vector2d>& pts, int n) {
  std::vector<Eigen::Vector2d> r1(pts.begin() + n, pts.begin() + 2 * n);
  return polygon_area_2d(r1);
}

TEST(OrificeArea, StaggeredRingsAreBracketed) {
  const int n = 96;
  auto pts = leaflets(n, 12, 0.55, 0.55, 1.25, 1, true);
  OrificeArea o = orifice_area(pts);
  EXPECT_GE(o.area_cm2, ngon(n, 0.55, 0.55) - 1e-12);
  EXPECT_LE(o.area_cm2, second_ring_area(pts, n) + 1e-12);
}

TEST(OrificeArea, LayersCoincidentInProjection) {
  // Three layers offset only along the axis, placed by a rotation and mapped back: their
  // projections agree up to round-off. Without merging, sliver triangles have no computable
  // circumcentre (CGAL asserts in debug builds; NaN alphas hung the critical-alpha search).
  const Eigen::Vector3d c(0.3, -0.2, 0.1), n = Eigen::Vector3d(0.25, -0.1, 1.0).normalized(),
                                           ref(1.0, 0.2, 0.0);
  const Eigen::Vector3d e1 = (ref - ref.dot(n) * n).normalized(), e2 = n.cross(e1);
  Eigen::Matrix3d R;
  R.col(0) = e1, R.col(1) = e2, R.col(2) = n;
  const AnnulusLocalFrame f(c, n, ref);
  std::vector<Eigen::Vector2d> pts;
  for (int l = 0; l < 3; ++l)
    for (int k = 0; k < 7; ++k)
      for (int j = 0; j < 24; ++j) {
        double th = 2 * M_PI * (j + 1) / 24, r = 1.25 - k * 0.12;
        Eigen::Vector3d p = f.to_local(
            c + R * Eigen::Vector3d(r * std::cos(th), r * std::sin(th), 0.2 * k - 0.022 * l));
        pts.emplace_back(p.x(), p.y());
      }
  OrificeArea o = orifice_area(pts);
  EXPECT_EQ(o.loops, 1u);
  EXPECT_NEAR(o.area_cm2, ngon(24, 0.53, 0.53), 1e-9);
  EXPECT_GT(o.merged_duplicates, 0u);
}

TEST(OrificeArea, PointsOnTheAxisAreSkipped) {
  std::vector<Eigen::Vector2d> ring;
  for (int j = 0; j < 32; ++j)
    ring.emplace_back(std::cos(2 * M_PI * j / 32), std::sin(2 * M_PI * j / 32));
  ring.emplace_back(0.0, 0.0);
  OrificeArea o = orifice_area(ring);
  EXPECT_EQ(o.skipped_on_axis, 1u);
  EXPECT_NEAR(o.area_cm2, ngon(32, 1, 1), 1e-12);
}

TEST(OrificeArea, TooFewPoints) {
  EXPECT_THROW(orifice_area({{1, 0}, {0, 1}}), std::runtime_error);
}

}  // namespace
}  // namespace hv::metrics
