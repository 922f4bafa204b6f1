#include "fsirun/fluid/convection.h"

#include <algorithm>

#include "fsirun/fluid/deterministic_sum.h"

namespace hv::fsi {

namespace {

// c dq/dx with the scheme's difference (q at the DOF, stride s along the axis). The upwind
// choice c (c > 0 ? dp : dm) is written max(c, 0) dp + min(c, 0) dm (the same value for
// finite fields) so that the row loop has no branch and vectorises.
template <ConvectionScheme S>
[[gnu::always_inline]] inline double upwind(double c, const double* q, long s, double inv6h) {
  if constexpr (S == ConvectionScheme::kUpwindBiased3) {
    const double dp = 2.0 * q[s] + 3.0 * q[0] - 6.0 * q[-s] + q[-2 * s];
    const double dm = -2.0 * q[-s] - 3.0 * q[0] + 6.0 * q[s] - q[2 * s];
    return (std::max(c, 0.0) * dp + std::min(c, 0.0) * dm) * inv6h;
  } else if constexpr (S == ConvectionScheme::kUpwind2) {
    const double dp = 3.0 * q[0] - 4.0 * q[-s] + q[-2 * s];
    const double dm = -3.0 * q[0] + 4.0 * q[s] - q[2 * s];
    return (std::max(c, 0.0) * dp + std::min(c, 0.0) * dm) * (3.0 * inv6h);
  } else {
    return c * (q[s] - q[-s]) * (3.0 * inv6h);
  }
}

}  // namespace

// One row (k, j) of component d: o[i] = -rho N_d at DOF (i, j, k).
template <ConvectionScheme S>
[[gnu::always_inline]] inline void convective_row_t(const PaddedField& pad, double rho,
                                                    double inv6h, int d, int j, int k, long i0,
                                                    long i1, double* o) {
  const PaddedComponent& q = pad.c[d];
  const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
  const PaddedComponent& q1 = pad.c[e1];
  const PaddedComponent& q2 = pad.c[e2];
  const long s[3] = {1, q.sy(), q.sz()};
  const long s1[3] = {1, q1.sy(), q1.sz()};
  const long s2[3] = {1, q2.sy(), q2.sz()};
  // Loop-invariant strides in locals (so the row loop vectorises).
  const long sd = s[d], se1 = s[e1], se2 = s[e2];
  const long t1d = s1[d], t1e = s1[e1], t2d = s2[d], t2e = s2[e2];
  const double* qc = q.v.data() + q.at(0, j, k);
  // u_e at (d-cell -1, e-face 0) relative to the DOF; +e_d steps to d-cell 0, +e_e to e-face +1.
  const double* p1 = q1.v.data() + q1.at(0, j, k) - t1d;
  const double* p2 = q2.v.data() + q2.at(0, j, k) - t2d;
  const long n0 = q.m[0];
  i0 = std::clamp(i0, 0L, n0), i1 = std::clamp(i1, i0, n0);
#pragma GCC ivdep
  for (long i = i0; i < i1; ++i) {  // o does not alias the padded inputs
    const double u1 = 0.25 * (p1[i] + p1[i + t1d] + p1[i + t1e] + p1[i + t1d + t1e]);
    const double u2 = 0.25 * (p2[i] + p2[i + t2d] + p2[i + t2e] + p2[i + t2d + t2e]);
    // N_d = u_d dq/dx_d + u_e1 dq/dx_e1 + u_e2 dq/dx_e2
    o[i] = -rho * (upwind<S>(qc[i], qc + i, sd, inv6h) + upwind<S>(u1, qc + i, se1, inv6h) +
                   upwind<S>(u2, qc + i, se2, inv6h));
  }
}

// An AVX2 clone is picked at load time where the CPU has it (the row loop runs 4 wide); no
// FMA contraction in either clone, so both give the same numbers.
__attribute__((target_clones("avx2", "default"))) void convective_row(
    const MacGrid& g, const PaddedField& pad, double rho, int d, int j, int k, double* out_row,
    ConvectionScheme scheme, long i0, long i1) {
  const double inv6h = 1.0 / (6.0 * g.h);
  switch (scheme) {
    case ConvectionScheme::kUpwindBiased3:
      convective_row_t<ConvectionScheme::kUpwindBiased3>(pad, rho, inv6h, d, j, k, i0, i1, out_row);
      break;
    case ConvectionScheme::kUpwind2:
      convective_row_t<ConvectionScheme::kUpwind2>(pad, rho, inv6h, d, j, k, i0, i1, out_row);
      break;
    case ConvectionScheme::kCentred2:
      convective_row_t<ConvectionScheme::kCentred2>(pad, rho, inv6h, d, j, k, i0, i1, out_row);
      break;
  }
}

void convective_term(const MacGrid& g, const PaddedField& pad, double rho, FaceField& out_field,
                     ConvectionScheme scheme) {
  const bool par = use_threads(g.n_cells());
  for (int d = 0; d < 3; ++d) {
    const auto m = pad.c[d].m;
    double* out = out_field.c[d].data();
#pragma omp parallel for schedule(static) if (par)
    for (int k = 0; k < m[2]; ++k)
      for (int j = 0; j < m[1]; ++j)
        convective_row(g, pad, rho, d, j, k, out + (size_t(k) * m[1] + j) * m[0], scheme, 0, m[0]);
  }
}

}  // namespace hv::fsi
