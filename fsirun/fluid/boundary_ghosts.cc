#include "fsirun/fluid/boundary_ghosts.h"

#include <algorithm>
#include <cstring>

#include "fsirun/fluid/deterministic_sum.h"

namespace hv::fsi {

namespace {
// The prescribed normal velocity of face (axis, side) when it is a velocity face, else 0 (the
// wall part of a mixed face).
double wall_normal_velocity(const BoxBoundary& bc, int axis, int side) {
  const int f = face_id(axis, side);
  return bc.kind(f) == FaceKind::kVelocity ? bc.face(f).normal_velocity : 0.0;
}

// The ranges of the two other axes of `axis` in fill_ghosts(): earlier axes over the padded
// range, later ones over the interior (m: the extents of the component).
void line_ranges(int axis, const std::array<int, 3>& m, int& o1, int& o2, int& lo1, int& hi1,
                 int& lo2, int& hi2) {
  o1 = (axis + 1) % 3, o2 = (axis + 2) % 3;
  if (o1 > o2) std::swap(o1, o2);
  lo1 = o1 < axis ? -kGhost : 0, hi1 = o1 < axis ? m[o1] + kGhost : m[o1];
  lo2 = o2 < axis ? -kGhost : 0, hi2 = o2 < axis ? m[o2] + kGhost : m[o2];
}
}  // namespace

void PaddedField::resize(const MacGrid& g) {
  for (int d = 0; d < 3; ++d) {
    auto& pc = c[d];
    pc.m = g.face_dims(d);
    for (int a = 0; a < 3; ++a) pc.p[a] = pc.m[a] + 2 * kGhost;
    pc.v.assign(size_t(pc.p[0]) * pc.p[1] * pc.p[2], 0.0);
  }
}

GhostRule ghost_rule_at(const MacGrid& g, const BoxBoundary& bc, int d, int axis, int side, int a,
                        int b) {
  if (g.periodic[axis]) return GhostRule::kPeriodic;
  if (d != axis) return GhostRule::kOdd;
  const int f = face_id(axis, side);
  switch (bc.kind(f)) {
    case FaceKind::kTraction:
      return GhostRule::kEven;
    case FaceKind::kMixed: {
      const auto ta = tangential_axes(axis);
      a = std::clamp(a, 0, g.n[ta[0]] - 1);
      b = std::clamp(b, 0, g.n[ta[1]] - 1);
      return bc.cell_class(f)[a + bc.stride(f) * b] >= 0 ? GhostRule::kEven : GhostRule::kOdd;
    }
    default:
      return GhostRule::kOdd;
  }
}

namespace {

// Fills the ghosts of one line q[-G..m+G-1] (stride s) along `axis` of component d.
inline void fill_line(double* q, long s, int m, bool periodic, bool normal, GhostRule lo,
                      GhostRule hi, double g_lo, double g_hi) {
  if (periodic) {
    for (int gg = 1; gg <= kGhost; ++gg) {
      q[-gg * s] = q[(m - gg) * s];
      q[(m - 1 + gg) * s] = q[(gg - 1) * s];
    }
    return;
  }
  if (!normal) {  // tangential: zero on the face halfway between cell -1 and 0
    for (int gg = 1; gg <= kGhost; ++gg) {
      q[-gg * s] = -q[(gg - 1) * s];
      q[(m - 1 + gg) * s] = -q[(m - gg) * s];
    }
    return;
  }
  const int top = m - 1;  // boundary DOF index of the upper face
  for (int gg = 1; gg <= kGhost; ++gg) {
    q[-gg * s] = lo == GhostRule::kEven ? q[gg * s] : 2.0 * g_lo - q[gg * s];
    q[(top + gg) * s] = hi == GhostRule::kEven ? q[(top - gg) * s] : 2.0 * g_hi - q[(top - gg) * s];
  }
}

}  // namespace

void fill_ghosts(const MacGrid& g, const BoxBoundary& bc, const FaceField& u, PaddedField& pad) {
  const bool par = use_threads(g.n_cells());
  for (int d = 0; d < 3; ++d) {
    PaddedComponent& pc = pad.c[d];
    const auto m = pc.m;
    const std::vector<double>& src = u.c[d];
    double* base = pc.v.data();
#pragma omp parallel for schedule(static) if (par)
    for (int k = 0; k < m[2]; ++k)
      for (int j = 0; j < m[1]; ++j)
        std::memcpy(base + pc.at(0, j, k), src.data() + (size_t(k) * m[1] + j) * m[0],
                    sizeof(double) * m[0]);
    const long stride[3] = {1, pc.sy(), pc.sz()};
    for (int axis = 0; axis < 3; ++axis) {
      // The two other axes: earlier ones over the padded range, later ones over the interior.
      int o1, o2, lo1, hi1, lo2, hi2;
      line_ranges(axis, m, o1, o2, lo1, hi1, lo2, hi2);
      const bool normal = d == axis;
      const double g_lo = wall_normal_velocity(bc, axis, 0);
      const double g_hi = wall_normal_velocity(bc, axis, 1);
#pragma omp parallel for schedule(static) if (par)
      for (int i2 = lo2; i2 < hi2; ++i2)
        for (int i1 = lo1; i1 < hi1; ++i1) {
          std::array<int, 3> idx{};
          idx[axis] = 0;
          idx[o1] = i1;
          idx[o2] = i2;
          double* q = base + pc.at(idx[0], idx[1], idx[2]);
          // Tangential cell indices of this line, in the face's (ta[0], ta[1]) order = (o1, o2).
          const GhostRule lo = ghost_rule_at(g, bc, d, axis, 0, i1, i2);
          const GhostRule hi = ghost_rule_at(g, bc, d, axis, 1, i1, i2);
          fill_line(q, stride[axis], m[axis], g.periodic[axis], normal, lo, hi, g_lo, g_hi);
        }
    }
  }
}

GhostFill::GhostFill(const MacGrid& g, const BoxBoundary& bc) : g_(g) {
  for (int d = 0; d < 3; ++d) {
    const auto m = g.face_dims(d);
    int o1, o2, lo1, hi1, lo2, hi2;
    line_ranges(d, m, o1, o2, lo1, hi1, lo2, hi2);
    lo1_[d] = lo1, n1_[d] = hi1 - lo1, lo2_[d] = lo2, n2_[d] = hi2 - lo2;
    if (g.periodic[d]) continue;
    for (int side = 0; side < 2; ++side) {
      auto& e = even_[d][side];
      e.resize(size_t(n1_[d]) * size_t(n2_[d]));
      for (int i2 = lo2; i2 < hi2; ++i2)
        for (int i1 = lo1; i1 < hi1; ++i1)
          e[size_t(i2 - lo2) * size_t(n1_[d]) + size_t(i1 - lo1)] =
              ghost_rule_at(g, bc, d, d, side, i1, i2) == GhostRule::kEven;
    }
  }
}

void GhostFill::fill(const BoxBoundary& bc, const FaceField& u, PaddedField& pad,
                     bool copy_interior) const {
  const bool par = use_threads(g_.n_cells());
  for (int d = 0; d < 3; ++d) {
    PaddedComponent& pc = pad.c[d];
    const auto m = pc.m;
    double* base = pc.v.data();
    const std::vector<double>& src = u.c[d];
#pragma omp parallel for schedule(static) if (par)
    for (int k = 0; k < m[2]; ++k) {
      if (copy_interior)
        for (int j = 0; j < m[1]; ++j)
          std::memcpy(base + pc.at(0, j, k), src.data() + (size_t(k) * m[1] + j) * m[0],
                      sizeof(double) * m[0]);
      fill_plane(bc, d, k, pad);
    }
    fill_z(bc, d, pad);
  }
}

std::array<double, 6> GhostFill::wall_velocities(const BoxBoundary& bc) {
  std::array<double, 6> v{};
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      v[size_t(face_id(axis, side))] = wall_normal_velocity(bc, axis, side);
  return v;
}

void GhostFill::fill_plane(const BoxBoundary& bc, int d, int k, PaddedField& pad) const {
  const MacGrid& g = g_;
  PaddedComponent& pc = pad.c[d];
  const auto m = pc.m;
  double* base = pc.v.data();
  // x: the two ends of every row (j, k) of the plane.
  {
    const int n = m[0];
    const bool per = g.periodic[0], normal = d == 0;
    const double g_lo = wall_normal_velocity(bc, 0, 0);
    const double g_hi = wall_normal_velocity(bc, 0, 1);
    for (int j = 0; j < m[1]; ++j) {
      double* q = base + pc.at(0, j, k);
      if (per) {
        for (int gg = 1; gg <= kGhost; ++gg) q[-gg] = q[n - gg], q[n - 1 + gg] = q[gg - 1];
      } else if (!normal) {
        for (int gg = 1; gg <= kGhost; ++gg) q[-gg] = -q[gg - 1], q[n - 1 + gg] = -q[n - gg];
      } else {
        const size_t line = size_t(k) * size_t(m[1]) + size_t(j);
        const bool elo = even_[0][0][line], ehi = even_[0][1][line];
        const int top = n - 1;
        for (int gg = 1; gg <= kGhost; ++gg) {
          q[-gg] = elo ? q[gg] : 2.0 * g_lo - q[gg];
          q[top + gg] = ehi ? q[top - gg] : 2.0 * g_hi - q[top - gg];
        }
      }
    }
  }
  // y: whole ghost rows of the plane (x over the padded range), each from one interior row.
  fill_rows(bc, d, 1, k, pad);
}

void GhostFill::fill_z(const BoxBoundary& bc, int d, PaddedField& pad) const {
  const bool par = use_threads(g_.n_cells());
  const auto m = pad.c[d].m;
#pragma omp parallel for schedule(static) if (par)
  for (int o = -kGhost; o < m[1] + kGhost; ++o) fill_rows(bc, d, 2, o, pad);
}

// The ghost rows beyond both faces of `axis` (1: y, 2: z) at index o along the other axis (z
// for the y ghosts over the interior, y for the z ghosts over the padded range); the rule
// table's line (i1 = x, i2 = o).
void GhostFill::fill_rows(const BoxBoundary& bc, int d, int axis, int o, PaddedField& pad) const {
  const MacGrid& g = g_;
  PaddedComponent& pc = pad.c[d];
  const auto m = pc.m;
  double* base = pc.v.data();
  const long px = pc.p[0];
  const int n = m[axis];
  const bool per = g.periodic[axis], normal = d == axis;
  const double g_lo = wall_normal_velocity(bc, axis, 0);
  const double g_hi = wall_normal_velocity(bc, axis, 1);
  const long s = axis == 1 ? pc.sy() : pc.sz();
  const int o_lo = axis == 1 ? 0 : -kGhost;
  const unsigned char* elo = normal && !per ? even_[d][0].data() : nullptr;
  const unsigned char* ehi = normal && !per ? even_[d][1].data() : nullptr;
  const size_t n1 = size_t(n1_[d]);
  // x = -kGhost of the row at index 0 along axis and o along the other
  double* q0 = base + (axis == 1 ? pc.at(-kGhost, 0, o) : pc.at(-kGhost, o, 0));
  const size_t line0 = size_t(o - o_lo) * n1;
  for (int gg = 1; gg <= kGhost; ++gg) {
    double* dlo = q0 - gg * s;
    double* dhi = q0 + (n - 1 + gg) * s;
    if (per) {
      const double* slo = q0 + (n - gg) * s;
      const double* shi = q0 + (gg - 1) * s;
      for (long i = 0; i < px; ++i) dlo[i] = slo[i], dhi[i] = shi[i];
    } else if (!normal) {
      const double* slo = q0 + (gg - 1) * s;
      const double* shi = q0 + (n - gg) * s;
      for (long i = 0; i < px; ++i) dlo[i] = -slo[i], dhi[i] = -shi[i];
    } else {
      const int top = n - 1;
      const double* slo = q0 + gg * s;
      const double* shi = q0 + (top - gg) * s;
      for (long i = 0; i < px; ++i) {
        dlo[i] = elo[line0 + size_t(i)] ? slo[i] : 2.0 * g_lo - slo[i];
        dhi[i] = ehi[line0 + size_t(i)] ? shi[i] : 2.0 * g_hi - shi[i];
      }
    }
  }
}

}  // namespace hv::fsi
