// Geometry helpers against closed-form answers.
#include "common/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

using hv::Mat3;
using hv::Vec3;

constexpr double kPi = 3.14159265358979323846;

void expect_rotation(const Mat3& R, double tol = 1e-13) {
  EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), tol);
  EXPECT_NEAR(R.determinant(), 1.0, tol);  // right-handed, not a reflection
}

void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_LT((a - b).norm(), tol) << "a = " << a.transpose() << ", b = " << b.transpose();
}

TEST(Geometry, AxisRotationsAreRightHanded) {
  const double q = 0.5 * kPi;
  expect_vec_near(hv::rotation_z(q) * Vec3::UnitX(), Vec3::UnitY(), 1e-15);
  expect_vec_near(hv::rotation_x(q) * Vec3::UnitY(), Vec3::UnitZ(), 1e-15);
  expect_vec_near(hv::rotation_y(q) * Vec3::UnitZ(), Vec3::UnitX(), 1e-15);
  for (double a : {0.0, 0.3, -1.7, 2.9}) {
    expect_rotation(hv::rotation_x(a));
    expect_rotation(hv::rotation_y(a));
    expect_rotation(hv::rotation_z(a));
  }
  // R_z(a) in closed form.
  const double a = 0.37;
  Mat3 Rz;
  Rz << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  EXPECT_LT((hv::rotation_z(a) - Rz).norm(), 1e-15);
}

TEST(Geometry, AxisAngleMatchesCoordinateRotationsAndKeepsAxis) {
  EXPECT_LT((hv::rotation_axis_angle(Vec3(0, 0, 2), 0.8) - hv::rotation_z(0.8)).norm(), 1e-15);
  EXPECT_LT((hv::rotation_axis_angle(-Vec3::UnitX(), 0.8) - hv::rotation_x(-0.8)).norm(), 1e-15);
  const Vec3 axis = Vec3(1, 2, 3).normalized();
  const Mat3 R = hv::rotation_axis_angle(axis, 1.1);
  expect_rotation(R);
  expect_vec_near(R * axis, axis, 1e-15);
  // Rotation angle from the trace: tr R = 1 + 2 cos(angle).
  EXPECT_NEAR(std::acos(0.5 * (R.trace() - 1.0)), 1.1, 1e-14);
  EXPECT_THROW(hv::rotation_axis_angle(Vec3::Zero(), 1.0), std::invalid_argument);
}

TEST(Geometry, RotationBetweenIncludingAntiparallel) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a = Vec3(g(rng), g(rng), g(rng)).normalized();
    const Vec3 b = Vec3(g(rng), g(rng), g(rng)).normalized();
    const Mat3 R = hv::rotation_between(a, b);
    expect_rotation(R, 1e-12);
    expect_vec_near(R * a, b, 1e-12);
    // Smallest rotation: the axis a x b is left fixed, angle = acos(a.b).
    const Vec3 n = a.cross(b).normalized();
    expect_vec_near(R * n, n, 1e-12);
    EXPECT_NEAR(std::acos(std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0)), std::acos(a.dot(b)),
                1e-7);
  }
  // Parallel: identity.
  EXPECT_LT((hv::rotation_between(Vec3::UnitY(), 3 * Vec3::UnitY()) - Mat3::Identity()).norm(),
            1e-15);
  // Antiparallel along each axis and along a generic direction.
  for (const Vec3& a : {Vec3(Vec3::UnitX()), Vec3(Vec3::UnitY()), Vec3(Vec3::UnitZ()),
                        Vec3(Vec3(0.3, -0.4, 0.866).normalized())}) {
    const Mat3 R = hv::rotation_between(a, -a);
    expect_rotation(R, 1e-14);
    expect_vec_near(R * a, -a, 1e-14);
    EXPECT_NEAR(R.trace(), -1.0, 1e-14);  // angle pi
  }
}

TEST(Geometry, RigidTransformInverseAndComposeRoundTrip) {
  hv::RigidTransform A, B;
  A.R = hv::rotation_axis_angle(Vec3(1, -1, 2), 0.9);
  A.t = Vec3(0.5, -2.0, 3.25);
  B.R = hv::rotation_x(-0.4) * hv::rotation_z(1.3);
  B.t = Vec3(-1.0, 0.1, 0.7);
  const Vec3 x(0.3, 0.2, -0.9);
  expect_vec_near(A.inverse().apply(A.apply(x)), x, 1e-14);
  expect_vec_near(A.apply(A.inverse().apply(x)), x, 1e-14);
  expect_vec_near((A * B).apply(x), A.apply(B.apply(x)), 1e-14);
  const hv::RigidTransform I = A * A.inverse();
  EXPECT_LT((I.R - Mat3::Identity()).norm(), 1e-14);
  EXPECT_LT(I.t.norm(), 1e-14);
  // (A B)^-1 = B^-1 A^-1.
  const hv::RigidTransform C = (A * B).inverse(), D = B.inverse() * A.inverse();
  EXPECT_LT((C.R - D.R).norm(), 1e-14);
  EXPECT_LT((C.t - D.t).norm(), 1e-14);
  // Directions are rotated, not translated.
  EXPECT_EQ(A.apply_direction(x), A.R * x);
}

TEST(Geometry, FromFrameMapsLocalAxes) {
  const Vec3 centre(1.0, -2.0, 0.5);
  const Vec3 normal = Vec3(0.2, 0.3, 1.0);
  const Vec3 reference(1.0, 0.0, 0.4);  // not orthogonal to the normal: gets projected
  const auto T = hv::RigidTransform::from_frame(centre, 5.0 * normal, reference);
  expect_rotation(T.R);
  const Vec3 n = normal.normalized();
  const Vec3 r = (reference - reference.dot(n) * n).normalized();
  expect_vec_near(T.apply(Vec3::Zero()), centre, 1e-15);
  expect_vec_near(T.apply_direction(Vec3::UnitZ()), n, 1e-15);
  expect_vec_near(T.apply_direction(Vec3::UnitX()), r, 1e-15);
  expect_vec_near(T.apply_direction(Vec3::UnitY()), n.cross(r), 1e-15);
  EXPECT_THROW(hv::RigidTransform::from_frame(centre, normal, 2.0 * normal), std::invalid_argument);
}

TEST(Geometry, CentroidAndNewellNormalOfTiltedRing) {
  // A circle of radius 1.2 about c in the plane orthogonal to n, ordered counter-clockwise
  // about n: Newell's normal is +n; reversed order gives -n.
  const Vec3 c(0.4, -0.3, 2.0);
  const auto T = hv::RigidTransform::from_frame(c, Vec3(1, 1, 1), Vec3(1, 0, 0));
  std::vector<Vec3> ring;
  const int m = 48;
  for (int i = 0; i < m; ++i) {
    const double th = 2 * kPi * i / m;
    ring.push_back(T.apply(1.2 * Vec3(std::cos(th), std::sin(th), 0.0)));
  }
  expect_vec_near(hv::centroid(ring), c, 1e-14);
  expect_vec_near(hv::ring_normal(ring), Vec3(1, 1, 1).normalized(), 1e-14);
  std::vector<Vec3> rev(ring.rbegin(), ring.rend());
  expect_vec_near(hv::ring_normal(rev), -Vec3(1, 1, 1).normalized(), 1e-14);
  // Area of the inscribed regular 48-gon: (m/2) r^2 sin(2 pi/m).
  EXPECT_NEAR(hv::polygon_area(ring), 0.5 * m * 1.44 * std::sin(2 * kPi / m), 1e-13);
  EXPECT_THROW(hv::ring_normal({Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)}),
               std::invalid_argument);
}

TEST(Geometry, PolygonAreaRegularNgonAndTiltedSquare) {
  for (int n : {3, 4, 5, 7, 100}) {
    std::vector<Vec3> p;
    for (int i = 0; i < n; ++i)
      p.emplace_back(2.0 * std::cos(2 * kPi * i / n), 2.0 * std::sin(2 * kPi * i / n), 0.0);
    EXPECT_NEAR(hv::polygon_area(p), 0.5 * n * 4.0 * std::sin(2 * kPi / n), 1e-13) << n;
  }
  // Unit-side square tilted 30 degrees about x, shifted far from the origin, clockwise order.
  const Mat3 R = hv::rotation_x(kPi / 6);
  const Vec3 off(100, 200, -50);
  std::vector<Vec3> sq = {R * Vec3(0, 0, 0) + off, R * Vec3(0, 1.5, 0) + off,
                          R * Vec3(1.5, 1.5, 0) + off, R * Vec3(1.5, 0, 0) + off};
  EXPECT_NEAR(hv::polygon_area(sq), 2.25, 1e-11);
  // An L-shaped (concave) hexagon: 2x2 square minus 1x1 corner = 3.
  std::vector<Vec3> L = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  EXPECT_NEAR(hv::polygon_area(L), 3.0, 1e-14);
}

TEST(Geometry, PointInConcavePolygon) {
  // A "U": outer square [0,3]^2 with the notch [1,2] x [1,3] cut from the top.
  const std::vector<std::array<double, 2>> U = {{0, 0}, {3, 0}, {3, 3}, {2, 3},
                                                {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_TRUE(hv::point_in_polygon_2d(0.5, 0.5, U));
  EXPECT_TRUE(hv::point_in_polygon_2d(0.5, 2.5, U));   // left arm
  EXPECT_TRUE(hv::point_in_polygon_2d(2.5, 2.5, U));   // right arm
  EXPECT_TRUE(hv::point_in_polygon_2d(1.5, 0.5, U));   // base under the notch
  EXPECT_FALSE(hv::point_in_polygon_2d(1.5, 2.0, U));  // inside the notch
  EXPECT_FALSE(hv::point_in_polygon_2d(1.5, 1.5, U));
  EXPECT_FALSE(hv::point_in_polygon_2d(-0.1, 0.5, U));
  EXPECT_FALSE(hv::point_in_polygon_2d(3.1, 2.5, U));
  EXPECT_FALSE(hv::point_in_polygon_2d(1.5, 3.5, U));
  EXPECT_FALSE(hv::point_in_polygon_2d(0.5, 0.5, {}));
}

}  // namespace
