#include "tools/valvemetrics/lumen_plane_slice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hv::metrics {

LumenPlaneSlice::LumenPlaneSlice(const CellGrid& g, const std::vector<double>& lumen,
                                 const Plane& plane, double ds_fraction, LumenRule rule)
    : grid_(g) {
  if (long(lumen.size()) != g.cells()) throw std::invalid_argument("lumen size != cell count");
  const Eigen::Vector3d n = plane.normal.normalized();
  // In-plane orthonormal basis (e1, e2).
  Eigen::Vector3d a = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = (a - a.dot(n) * n).normalized();
  const Eigen::Vector3d e2 = n.cross(e1);
  const double ds = ds_fraction * std::min({g.h[0], g.h[1], g.h[2]});

  // Bounding box of the lumen's cell centres; the plane's part inside it lies within the
  // (s, t) range of the box corners projected onto the plane.
  Eigen::Vector3d bmin = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d bmax = -bmin;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        if (lumen[g.index(i, j, k)] > 0.5) {
          Eigen::Vector3d c(g.lo[0] + (i + 0.5) * g.h[0], g.lo[1] + (j + 0.5) * g.h[1],
                            g.lo[2] + (k + 0.5) * g.h[2]);
          bmin = bmin.cwiseMin(c);
          bmax = bmax.cwiseMax(c);
        }
  if (!(bmin.x() <= bmax.x())) return;  // no lumen at all: empty slice
  const Eigen::Vector3d hv(g.h[0], g.h[1], g.h[2]);
  bmin -= hv;  // a kept hexahedron reaches one spacing beyond a lumen node
  bmax += hv;
  double smin = 1e300, smax = -1e300, tmin = 1e300, tmax = -1e300;
  for (int c = 0; c < 8; ++c) {
    Eigen::Vector3d p((c & 1) ? bmax.x() : bmin.x(), (c & 2) ? bmax.y() : bmin.y(),
                      (c & 4) ? bmax.z() : bmin.z());
    double s = (p - plane.origin).dot(e1), t = (p - plane.origin).dot(e2);
    smin = std::min(smin, s), smax = std::max(smax, s);
    tmin = std::min(tmin, t), tmax = std::max(tmax, t);
  }
  // Lattice anchored at the plane origin (s, t = (m + 1/2) ds).
  const long m0 = long(std::floor(smin / ds)), m1 = long(std::ceil(smax / ds));
  const long q0 = long(std::floor(tmin / ds)), q1 = long(std::ceil(tmax / ds));
  for (long q = q0; q <= q1; ++q)
    for (long m = m0; m <= m1; ++m) {
      const Eigen::Vector3d p = plane.origin + (m + 0.5) * ds * e1 + (q + 0.5) * ds * e2;
      if ((p.array() < bmin.array()).any() || (p.array() > bmax.array()).any()) continue;
      // Hexahedron of cell centres: node (i0, j0, k0) and fraction f in [0, 1).
      int i0[3];
      std::array<double, 3> f;
      bool inside = true;
      for (int d = 0; d < 3; ++d) {
        double u = (p[d] - g.lo[d]) / g.h[d] - 0.5;
        double fl = std::floor(u);
        i0[d] = int(fl);
        f[d] = u - fl;
        if (i0[d] < 0 || i0[d] + 1 > g.n[d] - 1) inside = false;
      }
      if (!inside) continue;
      int n_lumen = 0;
      for (int c = 0; c < 8; ++c)
        n_lumen +=
            lumen[g.index(i0[0] + (c & 1), i0[1] + ((c >> 1) & 1), i0[2] + ((c >> 2) & 1))] > 0.5;
      bool keep = rule == LumenRule::kAny ? n_lumen > 0 : n_lumen == 8;
      if (keep) weights_.push_back({g.index(i0[0], i0[1], i0[2]), f});
    }
  area_cm2_ = double(weights_.size()) * ds * ds;
}

double LumenPlaneSlice::mean(const std::vector<double>& v) const {
  if (long(v.size()) != grid_.cells()) throw std::invalid_argument("field size != cell count");
  if (weights_.empty()) return std::numeric_limits<double>::quiet_NaN();
  const long sx = 1, sy = grid_.n[0], sz = long(grid_.n[0]) * grid_.n[1];
  double sum = 0;
  for (const Sample& s : weights_) {
    const double fx = s.f[0], fy = s.f[1], fz = s.f[2];
    const double* c = v.data() + s.corner;
    // Trilinear interpolation between the 8 cell centres.
    double c00 = c[0] * (1 - fx) + c[sx] * fx;
    double c10 = c[sy] * (1 - fx) + c[sy + sx] * fx;
    double c01 = c[sz] * (1 - fx) + c[sz + sx] * fx;
    double c11 = c[sz + sy] * (1 - fx) + c[sz + sy + sx] * fx;
    sum += (c00 * (1 - fy) + c10 * fy) * (1 - fz) + (c01 * (1 - fy) + c11 * fy) * fz;
  }
  return sum / double(weights_.size());
}

}  // namespace hv::metrics
