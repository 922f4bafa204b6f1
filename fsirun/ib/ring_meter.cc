#include "fsirun/ib/ring_meter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hv::fsi::ib {

RingMeter::RingMeter(const MacGrid& grid, const GhostRules& rules, double spacing, Kernel kernel)
    : spacing_(spacing), kernel_(kernel), transfer_(grid, rules) {
  if (!(spacing > 0.0)) throw std::invalid_argument("ring meter: spacing must be positive");
}

double RingMeter::flux(const FaceField& u, const std::vector<Eigen::Vector3d>& X,
                       const std::vector<size_t>& loop, const Eigen::Vector3d& orient_along) {
  const size_t n = loop.size();
  if (n < 3) throw std::invalid_argument("ring meter: a loop needs at least 3 points");
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t i : loop) c += X.at(i);
  c /= double(n);
  pts_.clear();
  dA_.clear();
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  // Radial levels s_0 = 0 < s_1 < ... < s_m = 1 (m from the longest centroid-to-loop distance);
  // each loop edge is cut into pieces no longer than the spacing. The band s in [s_i, s_i+1] of
  // the wedge (c, a, b) has vector area (s_i+1^2 - s_i^2)/2 (a - c) x (b - c) and its centroid
  // at c + (2/3)(s_i+1^3 - s_i^3)/(s_i+1^2 - s_i^2) ((a + b)/2 - c): one sample there is exact
  // for a linear velocity.
  double rmax = 0.0;
  for (size_t i : loop) rmax = std::max(rmax, (X[i] - c).norm());
  const int m = std::max(1, int(std::ceil(rmax / spacing_)));
  for (size_t e = 0; e < n; ++e) {
    const Eigen::Vector3d& a0 = X[loop[e]];
    const Eigen::Vector3d& b0 = X[loop[(e + 1) % n]];
    const int k = std::max(1, int(std::ceil((b0 - a0).norm() / spacing_)));
    for (int q = 0; q < k; ++q) {
      const Eigen::Vector3d a = a0 + (b0 - a0) * (double(q) / k);
      const Eigen::Vector3d b = a0 + (b0 - a0) * (double(q + 1) / k);
      const Eigen::Vector3d wedge = (a - c).cross(b - c);
      const Eigen::Vector3d mid = 0.5 * (a + b) - c;
      for (int i = 0; i < m; ++i) {
        const double s0 = double(i) / m, s1 = double(i + 1) / m;
        const double s2 = s1 * s1 - s0 * s0;
        pts_.push_back(c + (2.0 / 3.0) * (s1 * s1 * s1 - s0 * s0 * s0) / s2 * mid);
        dA_.push_back(0.5 * s2 * wedge);
      }
      total += 0.5 * wedge;
    }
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
