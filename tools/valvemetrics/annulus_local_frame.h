// The rigid map from box coordinates to the valve's local frame (fsi-spec.md §5.3 step 2):
//     x_local = R^T (x - centre),   R = [e1 e2 n],
// n the unit annulus normal (ventricle -> aorta), e1 the reference direction made orthogonal
// to n, e2 = n x e1. The annulus plane becomes z = 0 and the reference direction +x. There is
// no scaling: the inversion of the orifice computation is through the circle of radius 1 cm.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <stdexcept>

namespace hv::metrics {

struct AnnulusLocalFrame {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Rt = Eigen::Matrix3d::Identity();  // rows e1, e2, n

  AnnulusLocalFrame() = default;
  AnnulusLocalFrame(const Eigen::Vector3d& c, const Eigen::Vector3d& normal,
                    const Eigen::Vector3d& reference)
      : centre(c) {
    if (!(normal.norm() > 0)) throw std::invalid_argument("annulus normal has zero length");
    Eigen::Vector3d n = normal.normalized();
    Eigen::Vector3d e1 = reference - reference.dot(n) * n;
    if (!(e1.norm() > 1e-12 * reference.norm()) || !(e1.norm() > 0))
      throw std::invalid_argument("annulus reference direction is parallel to the normal");
    e1.normalize();
    Eigen::Vector3d e2 = n.cross(e1);
    Rt.row(0) = e1.transpose();
    Rt.row(1) = e2.transpose();
    Rt.row(2) = n.transpose();
  }
  Eigen::Vector3d to_local(const Eigen::Vector3d& x) const { return Rt * (x - centre); }
};

}  // namespace hv::metrics
