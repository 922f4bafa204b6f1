// Small geometry helpers: rotations, rigid transforms, frames from point rings.
#include "common/geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hv {

Mat3 rotation_x(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitX()).toRotationMatrix(); }

Mat3 rotation_y(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix(); }

Mat3 rotation_z(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix(); }

Mat3 rotation_axis_angle(const Vec3& axis, double angle) {
  const double n = axis.norm();
  if (!(n > 0.0)) throw std::invalid_argument("rotation_axis_angle: zero-length axis");
  return Eigen::AngleAxisd(angle, axis / n).toRotationMatrix();
}

// Smallest rotation a -> b: axis a x b, angle atan2(|a x b|, a.b). For b = -a the axis is
// any unit vector orthogonal to a and the angle pi (R = 2 u u^T - I).
Mat3 rotation_between(const Vec3& a_in, const Vec3& b_in) {
  const double na = a_in.norm(), nb = b_in.norm();
  if (!(na > 0.0) || !(nb > 0.0))
    throw std::invalid_argument("rotation_between: zero-length vector");
  const Vec3 a = a_in / na, b = b_in / nb;
  const Vec3 axis = a.cross(b);
  const double s = axis.norm();
  const double c = a.dot(b);
  if (s < 1e-12) {
    if (c > 0.0) return Mat3::Identity();
    // Antiparallel: rotate by pi about an axis orthogonal to a, built from the coordinate axis
    // least aligned with a (best conditioned).
    Eigen::Index k = 0;
    a.cwiseAbs().minCoeff(&k);
    const Vec3 e = Vec3::Unit(k);
    const Vec3 u = (e - e.dot(a) * a).normalized();
    return 2.0 * u * u.transpose() - Mat3::Identity();
  }
  return Eigen::AngleAxisd(std::atan2(s, c), axis / s).toRotationMatrix();
}

// Inverse of x -> R x + t is x -> R^T x - R^T t (R orthonormal).
RigidTransform RigidTransform::inverse() const {
  RigidTransform inv;
  inv.R = R.transpose();
  inv.t = -(inv.R * t);
  return inv;
}

// a(b(x)) = Ra (Rb x + tb) + ta.
RigidTransform operator*(const RigidTransform& a, const RigidTransform& b) {
  RigidTransform c;
  c.R = a.R * b.R;
  c.t = a.R * b.t + a.t;
  return c;
}

// Columns of R are the images of e_x, e_y, e_z: (r, n x r, n) with r the reference projected
// orthogonal to n (Gram-Schmidt), so the frame is right-handed.
RigidTransform RigidTransform::from_frame(const Vec3& centre, const Vec3& normal,
                                          const Vec3& reference) {
  const double nn = normal.norm();
  if (!(nn > 0.0)) throw std::invalid_argument("from_frame: zero-length normal");
  const Vec3 n = normal / nn;
  const Vec3 rp = reference - reference.dot(n) * n;
  const double nr = rp.norm();
  if (!(nr > 1e-12 * std::max(1.0, reference.norm())))
    throw std::invalid_argument("from_frame: reference direction parallel to the normal");
  const Vec3 r = rp / nr;
  RigidTransform T;
  T.R.col(0) = r;
  T.R.col(1) = n.cross(r);
  T.R.col(2) = n;
  T.t = centre;
  return T;
}

Vec3 centroid(const std::vector<Vec3>& pts) {
  if (pts.empty()) throw std::invalid_argument("centroid: no points");
  Vec3 s = Vec3::Zero();
  for (const Vec3& p : pts) s += p;
  return s / double(pts.size());
}

// Newell: n = sum_i (p_i - c) x (p_{i+1} - c), which is 2 x the vector area of the ring.
// Subtracting the centroid c first keeps the sum accurate far from the origin.
static Vec3 newell_vector_area2(const std::vector<Vec3>& ring) {
  const Vec3 c = centroid(ring);
  Vec3 n = Vec3::Zero();
  const size_t m = ring.size();
  for (size_t i = 0; i < m; ++i) n += (ring[i] - c).cross(ring[(i + 1) % m] - c);
  return n;
}

Vec3 ring_normal(const std::vector<Vec3>& ring) {
  if (ring.size() < 3) throw std::invalid_argument("ring_normal: fewer than 3 points");
  const Vec3 n = newell_vector_area2(ring);
  const double len = n.norm();
  if (!(len > 0.0)) throw std::invalid_argument("ring_normal: degenerate (collinear) ring");
  return n / len;
}

// Area of a planar polygon = |sum_i p_i x p_{i+1}| / 2.
double polygon_area(const std::vector<Vec3>& poly) {
  if (poly.size() < 3) return 0.0;
  return 0.5 * newell_vector_area2(poly).norm();
}

// W. R. Franklin's pnpoly: a horizontal ray from (x, y) toward +x; toggle on every edge it crosses.
bool point_in_polygon_2d(double x, double y, const std::vector<std::array<double, 2>>& poly) {
  bool inside = false;
  const size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const double xi = poly[i][0], yi = poly[i][1], xj = poly[j][0], yj = poly[j][1];
    if (((yi > y) != (yj > y)) && (x < (xj - xi) * (y - yi) / (yj - yi) + xi)) inside = !inside;
  }
  return inside;
}

}  // namespace hv
