#include "fsirun/fluid/viscous.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "fsirun/fluid/deterministic_sum.h"

namespace hv::fsi {

namespace {

struct RowArgs {
  const double* c = nullptr;      // padded u^n row (x fastest)
  double* o = nullptr;            // in: -rho N^n; out: u*
  double* ho = nullptr;           // H^{n-1} in, H^n out
  const double* f = nullptr;      // body force row or null
  const double* kappa = nullptr;  // damping row or null
  const double* pp = nullptr;     // pressure-consistent damping: G_i = (pp[i] - pm[i]) / h
  const double* pm = nullptr;
  long sy = 0, sz = 0;
  double mu_h2 = 0, rdt = 0, inv_rdt = 0, inv_h = 0, fc = 0, c_new = 0, c_old = 0;
};

// Crank-Nicolson right-hand side: rho/dt u^n + (mu/2) L u^n + fc + f + AB2(-rho N); the
// history holds -rho N only.
template <bool kF>
[[gnu::always_inline]] inline void crank_nicolson_row_t(const RowArgs& r, long i0, long i1) {
  const double* c = r.c;
  double* o = r.o;
  double* ho = r.ho;
  const double half_mu_h2 = 0.5 * r.mu_h2;
#pragma GCC ivdep
  for (long i = i0; i < i1; ++i) {
    const double lap =
        c[i - 1] + c[i + 1] + c[i - r.sy] + c[i + r.sy] + c[i - r.sz] + c[i + r.sz] - 6.0 * c[i];
    const double hn = o[i];  // -rho N^n
    double f = 0.0;
    if constexpr (kF) f = r.f[i];
    o[i] = r.rdt * c[i] + half_mu_h2 * lap + r.fc + f + r.c_new * hn + r.c_old * ho[i];
    ho[i] = hn;
  }
}

// Faces [i0, i1) of one row; kG: damped faces use G (the pressure-consistent form), else G = 0
// (plain implicit damping, rhs / (rdt + kappa)); kF / kK: a body force / damping row exists.
// Branch-free, so the row loop vectorises.
template <bool kG, bool kF, bool kK>
[[gnu::always_inline]] inline void momentum_row_t(const RowArgs& r, long i0, long i1) {
  const double* c = r.c;
  double* o = r.o;
  double* ho = r.ho;
#pragma GCC ivdep
  for (long i = i0; i < i1; ++i) {  // the outputs alias none of the inputs
    const double lap =
        c[i - 1] + c[i + 1] + c[i - r.sy] + c[i + r.sy] + c[i - r.sz] + c[i + r.sz] - 6.0 * c[i];
    const double hn = o[i] + r.mu_h2 * lap;  // H^n
    double f = 0.0;
    if constexpr (kF) f = r.f[i];
    const double rhs = r.rdt * c[i] + r.fc + f + r.c_new * hn + r.c_old * ho[i];
    ho[i] = hn;
    double kap = 0.0;
    if constexpr (kK) kap = r.kappa[i];
    const double plain = rhs / (r.rdt + kap);
    if constexpr (kG) {
      const double G = (r.pp[i] - r.pm[i]) * r.inv_h;
      const double damped = (rhs - G) / (r.rdt + kap) + G * r.inv_rdt;
      o[i] = kap > 0.0 ? damped : plain;
    } else {
      o[i] = plain;
    }
  }
}

template <bool kG>
[[gnu::always_inline]] inline void momentum_row(const RowArgs& r, long i0, long i1) {
  if (r.f) {
    if (r.kappa)
      momentum_row_t<kG, true, true>(r, i0, i1);
    else
      momentum_row_t<false, true, false>(r, i0, i1);
  } else {
    if (r.kappa)
      momentum_row_t<kG, false, true>(r, i0, i1);
    else
      momentum_row_t<false, false, false>(r, i0, i1);
  }
}

// The faces [i0, i1) of a row in the Darcy region (darcy_region.h): H^n = 0, so u* comes from
// u^n, f, G and kappa alone, and the history is neither read nor written there (NavierStokes
// stores the 0 where a DOF leaves the region). kC: the row's common kappa kc instead of the
// kappa row (the same numbers: both multiply by the rounded 1 / (rho/dt + kappa)).
template <bool kG, bool kF, bool kC>
[[gnu::always_inline]] inline void darcy_row_t(const RowArgs& r, double kc, long i0, long i1) {
  const double* c = r.c;
  double* o = r.o;
  const double inv_c = 1.0 / (r.rdt + kc);
#pragma GCC ivdep
  for (long i = i0; i < i1; ++i) {
    double f = 0.0;
    if constexpr (kF) f = r.f[i];
    const double rhs = r.rdt * c[i] + r.fc + f;
    double inv = inv_c;
    if constexpr (!kC) inv = 1.0 / (r.rdt + r.kappa[i]);
    if constexpr (kG) {
      const double G = (r.pp[i] - r.pm[i]) * r.inv_h;
      o[i] = (rhs - G) * inv + G * r.inv_rdt;
    } else {
      o[i] = rhs * inv;
    }
  }
}

// Faces [a, b) of a row whose faces [dr.first, dr.last) take the whole momentum balance and
// the others the Darcy one (darcy_row_t; those have kappa > 0).
template <bool kG>
[[gnu::always_inline]] inline void momentum_segment(const RowArgs& r, long a, long b,
                                                    const DarcyRow& dr) {
  auto darcy = [&r, &dr](long x0, long x1) {
    const bool common = !std::isnan(dr.kappa);
    if (r.f) {
      if (common)
        darcy_row_t<kG, true, true>(r, dr.kappa, x0, x1);
      else
        darcy_row_t<kG, true, false>(r, 0.0, x0, x1);
    } else {
      if (common)
        darcy_row_t<kG, false, true>(r, dr.kappa, x0, x1);
      else
        darcy_row_t<kG, false, false>(r, 0.0, x0, x1);
    }
  };
  const long lo = std::max(a, long(dr.first)), hi = std::min(b, long(dr.last));
  if (lo >= hi) {
    darcy(a, b);
    return;
  }
  if (a < lo) darcy(a, lo);
  momentum_row<kG>(r, lo, hi);
  if (hi < b) darcy(hi, b);
}

// One k plane of component d: every row j. An AVX2 clone is picked at load time where the
// CPU has it (the row loops run 4 wide); neither clone contracts to FMA, so both give the
// same numbers. There is no x86-64-v4 (AVX-512) clone: this pass ran slower with it.
// The damped rows (kG) vectorise only with -fno-trapping-math (fsirun/CMakeLists.txt).
struct PlaneArgs {
  const MacGrid* g = nullptr;
  const PaddedField* pad = nullptr;
  const MomentumArgs* a = nullptr;
  int d = 0;
  const double* kd = nullptr;  // damping of component d or null
  const double* fd = nullptr;  // body force of component d or null
  int f_z_lo = 0, f_z_hi = 0;  // its planes outside [f_z_lo, f_z_hi] are zero (FaceField)
  double fc = 0;
  double* hd = nullptr;   // H^{n-1} in, H^n out
  double* out = nullptr;  // u*
  double mu_h2 = 0, rdt = 0, inv_rdt = 0, inv_h = 0, c_new = 0, c_old = 0;
};

__attribute__((target_clones("avx2", "default"))) void momentum_plane(const PlaneArgs& pa, int k) {
  const MacGrid& g = *pa.g;
  const MomentumArgs& a = *pa.a;
  const int d = pa.d;
  const int nx = g.n[0], ny = g.n[1];
  const int nd = g.n[d];
  const bool per = g.periodic[d];
  const long cs = d == 0 ? 1 : d == 1 ? long(nx) : long(nx) * ny;  // cell stride along d
  const PaddedComponent& q = pa.pad->c[d];
  const auto m = q.m;
  for (int j = 0; j < m[1]; ++j) {
    RowArgs r;
    r.c = q.v.data() + q.at(0, j, k);
    const size_t row = (size_t(k) * m[1] + j) * m[0];
    r.o = pa.out + row;
    // The faces outside [dr.first, dr.last) are in the Darcy region.
    const DarcyRow dr =
        a.darcy_rows[d] ? a.darcy_rows[d][size_t(k) * m[1] + j] : DarcyRow{0, m[0], 0.0};
    if (a.fused_convection && dr.first < dr.last)  // (no call for a row all in the region)
      convective_row(g, *pa.pad, a.rho, d, j, k, r.o, a.convection, dr.first, dr.last);
    r.ho = pa.hd + row;
    r.f = pa.fd && k >= pa.f_z_lo && k <= pa.f_z_hi ? pa.fd + row : nullptr;  // + 0 either way
    r.kappa = pa.kd ? pa.kd + row : nullptr;
    r.sy = q.sy(), r.sz = q.sz();
    r.mu_h2 = pa.mu_h2, r.rdt = pa.rdt, r.inv_rdt = pa.inv_rdt, r.inv_h = pa.inv_h, r.fc = pa.fc;
    r.c_new = pa.c_new, r.c_old = pa.c_old;
    const long n0 = m[0];
    if (a.crank_nicolson) {  // kappa is empty here (NavierStokes refuses the combination)
      if (r.f)
        crank_nicolson_row_t<true>(r, 0, n0);
      else
        crank_nicolson_row_t<false>(r, 0, n0);
      continue;
    }
    if (!pa.kd || !a.p_prev) {
      if (pa.kd)
        momentum_segment<false>(r, 0, n0, dr);
      else
        momentum_row<false>(r, 0, n0);  // no damping: no Darcy region
      continue;
    }
    // G = grad p^n at the row's faces: (pp[i] - pm[i]) / h on interior faces (periodic
    // wrap), 0 on boundary DOFs.
    if (d == 0) {
      const double* prow = a.p_prev + (size_t(k) * ny + j) * nx;
      r.pp = prow;
      r.pm = prow - 1;
      if (per) {  // face 0 wraps to cell nx - 1
        RowArgs w = r;
        w.pm = prow + (nx - 1);
        momentum_segment<true>(w, 0, 1, dr);
      } else {
        momentum_segment<false>(r, 0, 1, dr);
      }
      momentum_segment<true>(r, 1, nx, dr);
      if (n0 > nx) momentum_segment<false>(r, nx, n0, dr);
    } else {
      const int id = d == 1 ? j : k;
      if ((id > 0 && id < nd) || (per && id == 0)) {
        r.pp = a.p_prev + (size_t(k) * ny + j) * nx;  // the cell above face (j or k)
        r.pm = id == 0 ? r.pp + size_t(cs) * size_t(nd - 1) : r.pp - cs;
        momentum_segment<true>(r, 0, n0, dr);
      } else {
        momentum_segment<false>(r, 0, n0, dr);
      }
    }
  }
}

}  // namespace

void viscous_ab2_and_damping(const MacGrid& g, const PaddedField& pad, const FaceField& f,
                             const std::array<std::vector<double>, 3>& kappa, const MomentumArgs& a,
                             FaceField& h_old, FaceField& work, MomentumPlaneHook* hook) {
  const bool par = use_threads(g.n_cells());
  std::array<PlaneArgs, 3> pas;
  int nk_max = 0;
  for (int d = 0; d < 3; ++d) {
    PlaneArgs& pa = pas[d];
    pa.g = &g;
    pa.pad = &pad;
    pa.a = &a;
    pa.mu_h2 = a.mu / (g.h * g.h);
    pa.rdt = a.rho / a.dt;
    pa.c_new = a.first_step ? 1.0 : 1.5, pa.c_old = a.first_step ? 0.0 : -0.5;
    pa.inv_h = 1.0 / g.h, pa.inv_rdt = 1.0 / pa.rdt;
    pa.d = d;
    pa.kd = kappa[d].empty() ? nullptr : kappa[d].data();
    pa.fd = f.c[d].empty() ? nullptr : f.c[d].data();
    pa.f_z_lo = f.support_z_lo, pa.f_z_hi = f.support_z_hi;
    pa.fc = a.f_const[d];
    pa.hd = h_old.c[d].data();
    pa.out = work.c[d].data();
    nk_max = std::max(nk_max, pad.c[d].m[2]);
  }
  // Plane k of all three components together: each component's convection reads the other
  // two near plane k, and the damped faces read p^n there, so those planes come from cache
  // (one pass per component read each padded component and p three times from memory). The
  // rows are independent, so the order changes no value.
  if (!hook) {
#pragma omp parallel for schedule(static) if (par)
    for (int k = 0; k < nk_max; ++k)
      for (int d = 0; d < 3; ++d)
        if (k < pad.c[d].m[2]) momentum_plane(pas[d], k);
    return;
  }
#pragma omp parallel if (par)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int k0 = int(long(nk_max) * t / nt), k1 = int(long(nk_max) * (t + 1) / nt);
    for (int k = k0; k < k1; ++k) {
      for (int d = 0; d < 3; ++d)
        if (k < pad.c[d].m[2]) momentum_plane(pas[d], k);
      hook->plane_done(k, k0);
    }
#pragma omp barrier
    if (k1 > k0) hook->chunk_done(k0, k1);
  }
}

}  // namespace hv::fsi
