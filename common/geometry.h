// Small geometry helpers: rotations, rigid transforms, frames from point rings.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace hv {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Counter-clockwise rotation about the coordinate axes (right-hand rule).
Mat3 rotation_x(double angle);
Mat3 rotation_y(double angle);
Mat3 rotation_z(double angle);
// Rotation about a unit axis by angle (right-hand rule).
Mat3 rotation_axis_angle(const Vec3& axis, double angle);
// The smallest rotation taking unit vector a onto unit vector b (handles b = -a).
Mat3 rotation_between(const Vec3& a, const Vec3& b);

// x -> R x + t.
struct RigidTransform {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 apply(const Vec3& x) const { return R * x + t; }
  Vec3 apply_direction(const Vec3& v) const { return R * v; }
  RigidTransform inverse() const;
  // (a * b)(x) = a(b(x))
  friend RigidTransform operator*(const RigidTransform& a, const RigidTransform& b);
  static RigidTransform identity() { return {}; }
  // The transform taking the local frame (origin, e_z axis, e_x reference) to a frame with
  // the given centre, unit normal and reference direction (projected orthogonal to normal).
  static RigidTransform from_frame(const Vec3& centre, const Vec3& normal, const Vec3& reference);
};

// Centroid of points.
Vec3 centroid(const std::vector<Vec3>& pts);
// Unit normal of a closed ring by Newell's method (orientation follows the ring order).
Vec3 ring_normal(const std::vector<Vec3>& ring);
// Area of a planar polygon given in order (absolute value of the signed area), any orientation.
double polygon_area(const std::vector<Vec3>& poly);
// Even-odd ray-crossing point-in-polygon test in 2-D (W. R. Franklin's pnpoly).
bool point_in_polygon_2d(double x, double y, const std::vector<std::array<double, 2>>& poly);

}  // namespace hv
