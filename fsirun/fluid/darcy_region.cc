#include "fsirun/fluid/darcy_region.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace hv::fsi {

namespace {

// In place: a[x] = max of a over the cells within r of x along `axis` (a 0/1 field of extents m,
// x fastest). Per line, the distance to the nearest set cell on either side.
void dilate_axis(std::vector<uint8_t>& a, const std::array<int, 3>& m, int axis, int r) {
  auto stride = [&m](int e) { return e == 0 ? 1L : e == 1 ? long(m[0]) : long(m[0]) * m[1]; };
  const int ea = (axis + 1) % 3, eb = (axis + 2) % 3;
  const long s = stride(axis), sa = stride(ea), sb = stride(eb);
  const int n = m[axis];
  constexpr int kFar = 1 << 28;
#pragma omp parallel if (size_t(m[0]) * m[1] * m[2] > 200000)
  {
    std::vector<uint8_t> line(static_cast<size_t>(n)), out(static_cast<size_t>(n));
#pragma omp for schedule(static)
    for (int ib = 0; ib < m[eb]; ++ib)
      for (int ia = 0; ia < m[ea]; ++ia) {
        uint8_t* p = a.data() + ia * sa + ib * sb;
        for (int i = 0; i < n; ++i) line[size_t(i)] = p[i * s];
        int last = -kFar;
        for (int i = 0; i < n; ++i) {
          if (line[size_t(i)]) last = i;
          out[size_t(i)] = i - last <= r;
        }
        last = kFar;
        for (int i = n - 1; i >= 0; --i) {
          if (line[size_t(i)]) last = i;
          if (last - i <= r) out[size_t(i)] = 1;
        }
        for (int i = 0; i < n; ++i) p[i * s] = out[size_t(i)];
      }
  }
}

}  // namespace

DarcyRegion darcy_region(const MacGrid& g, const DampingField& kappa, double dt, double rho,
                         double kappa_dt_min, int margin,
                         const std::array<std::vector<size_t>, 3>& variable) {
  DarcyRegion r;
  for (int d = 0; d < 3; ++d) {
    const auto m = g.face_dims(d);
    const size_t n = size_t(m[0]) * m[1] * m[2];
    r.total_dofs += long(n);
    if (kappa[d].empty()) continue;
    // whole = 1 where the DOF is not strongly damped, then dilated by the margin.
    std::vector<uint8_t> whole(n);
    const double kmin = kappa_dt_min * rho / dt;
    for (size_t i = 0; i < n; ++i) whole[i] = !(kappa[d][i] >= kmin);
    for (size_t i : variable[d]) whole.at(i) = 1;
    for (int axis = 0; axis < 3; ++axis) dilate_axis(whole, m, axis, margin);
    auto& rows = r.rows[d];
    rows.assign(size_t(m[1]) * m[2], DarcyRow{});
    for (size_t row = 0; row < rows.size(); ++row) {
      const uint8_t* w = whole.data() + row * size_t(m[0]);
      const double* kr = kappa[d].data() + row * size_t(m[0]);
      DarcyRow& dr = rows[row];
      dr.first = 0, dr.last = m[0];
      while (dr.first < dr.last && !w[dr.first]) ++dr.first;
      while (dr.last > dr.first && !w[dr.last - 1]) --dr.last;
      // The common kappa of the region's DOFs [0, first) and [last, m_x), NaN if none.
      const int i0 = dr.first > 0 ? 0 : dr.last;
      dr.kappa = i0 < m[0] ? kr[i0] : std::numeric_limits<double>::quiet_NaN();
      auto scan = [&](int a, int b) {
        for (int i = a; i < b; ++i)
          if (kr[i] != dr.kappa) dr.kappa = std::numeric_limits<double>::quiet_NaN();
      };
      scan(0, dr.first);
      scan(dr.last, m[0]);
      r.darcy_dofs += m[0] - (dr.last - dr.first);
    }
  }
  return r;
}

}  // namespace hv::fsi
