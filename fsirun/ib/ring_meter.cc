#include "fsirun/ib/ring_meter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hv::fsi::ib {

RingMeter::RingMeter(const MacGrid& grid, const GhostRules& rules, double spacing, Kernel kernel)
    : spacing_(spacing), kernel_(kernel), transfer_(grid, rules) {
  if (!(spacing > 0.0)) throw std::invalid_argument("ring meter: spacing must be positive");
}

double RingMeter::flux(const FaceField& u, const std::vector<Eigen::Vector3d>& X, const std::vector<size_t>& loop,
                       const Eigen::Vector3d& orient_along) {
  const size_t n = loop.size();
  if (n < 3) throw std::invalid_argument("ring meter: a loop needs at least 3 points");
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t i : loop) c += X.at(i);
  c /= double(n);
  pts_.clear();
  dA_.clear();
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (size_t e = 0; e < n; ++e) {
    const Eigen::Vector3d& a = X[loop[e]];
    const Eigen::Vector3d& b = X[loop[(e + 1) % n]];
    // triangle (c, a, b) in barycentric steps of 1/m along (a - c) and (b - c)
    const double edge = std::max({(a - c).norm(), (b - c).norm(), (b - a).norm()});
    const int m = std::max(1, int(std::ceil(edge / spacing_)));
    const Eigen::Vector3d ea = (a - c) / m, eb = (b - c) / m;
    const Eigen::Vector3d dA = 0.5 * ea.cross(eb);  // every sub-triangle has this vector area
    for (int i = 0; i < m; ++i)
      for (int j = 0; i + j < m; ++j) {
        const Eigen::Vector3d p = c + double(i) * ea + double(j) * eb;
        pts_.push_back(p + (ea + eb) / 3.0);  // upright sub-triangle (p, p+ea, p+eb)
        dA_.push_back(dA);
        if (i + j + 1 < m) {
          pts_.push_back(p + (2.0 * ea + 2.0 * eb) / 3.0);  // inverted (p+ea, p+ea+eb, p+eb)
          dA_.push_back(dA);
        }
      }
    total += double(m) * double(m) * dA;
  }
  area_ = total.norm();
  const double sign = total.dot(orient_along) < 0.0 ? -1.0 : 1.0;
  if (kernels_.size() != pts_.size()) kernels_.assign(pts_.size(), kernel_);
  transfer_.prepare(pts_, kernels_);
  transfer_.interpolate(u, U_);
  double q = 0.0;
  for (size_t k = 0; k < pts_.size(); ++k) q += U_[k].dot(dA_[k]);
  return sign * q;
}

}  // namespace hv::fsi::ib
