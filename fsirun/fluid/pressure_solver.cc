#include "fsirun/fluid/pressure_solver.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "common/errors.h"
#include "fsirun/fluid/deterministic_sum.h"

namespace hv::fsi {

namespace {

// Cell index of the boundary cell (a, b) of face f (a, b along the tangential axes).
inline size_t boundary_cell(const MacGrid& g, int f, int a, int b) {
  const int axis = f / 2, side = f % 2;
  const auto ta = tangential_axes(axis);
  std::array<int, 3> idx{};
  idx[axis] = side ? g.n[axis] - 1 : 0;
  idx[ta[0]] = a;
  idx[ta[1]] = b;
  return g.cell_index(idx[0], idx[1], idx[2]);
}

AxisBc axis_bc(bool lo_dirichlet, bool hi_dirichlet) {
  if (lo_dirichlet) return hi_dirichlet ? AxisBc::kDirichletDirichlet : AxisBc::kDirichletNeumann;
  return hi_dirichlet ? AxisBc::kNeumannDirichlet : AxisBc::kNeumannNeumann;
}

// row[i] *= si[i] (an AVX2 clone is picked at load time).
__attribute__((target_clones("avx2", "default"))) void scale_row(double* row, const double* si,
                                                                 int nx) {
  for (int i = 0; i < nx; ++i) row[i] *= si[i];
}

// row[i] -= coef[p] vec[p][i] si[i], one plane p at a time (each loop vectorises; an AVX2
// clone is picked at load time).
__attribute__((target_clones("avx2", "default"))) void correct_row(double* row, const double* si,
                                                                   const double* const* vec,
                                                                   const double* coef, int np,
                                                                   int nx) {
  if (np == 2) {  // two openings (the aortic case): one pass, the same operations per value
    const double c0 = coef[0], c1 = coef[1];
    const double *v0 = vec[0], *v1 = vec[1];
    for (int i = 0; i < nx; ++i) {
      const double r = row[i] - c0 * v0[i] * si[i];
      row[i] = r - c1 * v1[i] * si[i];
    }
    return;
  }
  for (int p = 0; p < np; ++p) {
    const double cp = coef[p];
    const double* v = vec[p];
    for (int i = 0; i < nx; ++i) row[i] -= cp * v[i] * si[i];
  }
}

// C = A B with A column-major (m x k, leading dimension m), B(q, j) = b[q * bq + j * bj] and C
// column-major (m x n): each C(., j) accumulated as axpys over q in increasing order (the sum
// of each C(i, j) in the order of a plain dot product, so the values do not depend on the
// clone), zero B(q, j) skipped (adding 0 * A(i, q) to a sum started at +0 changes nothing).
// The axpy over the column vectorises; an AVX2 clone is picked at load time.
__attribute__((target_clones("avx2", "default"))) void small_gemm(const double* a, int m, int k,
                                                                  const double* b, long bq, long bj,
                                                                  int n, double* c) {
  for (int j = 0; j < n; ++j) {
    double* cj = c + size_t(j) * size_t(m);
    std::fill(cj, cj + m, 0.0);
    for (int q = 0; q < k; ++q) {
      const double bv = b[q * bq + j * bj];
      if (bv == 0.0) continue;
      const double* aq = a + size_t(q) * size_t(m);
      for (int i = 0; i < m; ++i) cj[i] += aq[i] * bv;
    }
  }
}

}  // namespace

PressureSolver::PressureSolver(const MacGrid& g, const BoxBoundary& bc, PressureSolverOptions opt)
    : g_(g), opt_(opt) {
  std::array<AxisBc, 3> pre{};
  bool any_dirichlet_cell = false;
  for (int axis = 0; axis < 3; ++axis) {
    if (g.periodic[axis]) {
      pre[axis] = AxisBc::kPeriodic;
      continue;
    }
    std::array<bool, 2> dir{};
    for (int side = 0; side < 2; ++side) {
      const int f = face_id(axis, side);
      const FaceKind k = bc.kind(f);
      if (k == FaceKind::kMixed) iterative_ = true;
      dir[side] = k == FaceKind::kTraction || (k == FaceKind::kMixed && !opt.mixed_as_wall);
      const auto& cls = bc.cell_class(f);
      dirichlet_[f].resize(cls.size());
      for (size_t c = 0; c < cls.size(); ++c) {
        dirichlet_[f][c] = cls[c] >= 0;
        any_dirichlet_cell = any_dirichlet_cell || cls[c] >= 0;
      }
    }
    pre[axis] = axis_bc(dir[0], dir[1]);
  }
  singular_ = !any_dirichlet_cell;
  bool want_cap = false;
  if (iterative_ && opt.method != MixedFaceMethod::kPcg) {
    // The capacitance form needs A0 = the operator with mixed faces as walls, nonsingular.
    std::array<AxisBc, 3> walls = pre;
    bool a0_singular = true;
    size_t k = 0;
    for (int axis = 0; axis < 3; ++axis) {
      if (g.periodic[axis]) continue;
      std::array<bool, 2> dir{};
      for (int side = 0; side < 2; ++side) {
        const int f = face_id(axis, side);
        dir[side] = bc.kind(f) == FaceKind::kTraction;
        if (bc.kind(f) == FaceKind::kMixed)
          for (unsigned char v : dirichlet_[f]) k += v;
      }
      walls[axis] = axis_bc(dir[0], dir[1]);
      a0_singular = a0_singular && !dir[0] && !dir[1];
    }
    want_cap = !a0_singular &&
               (opt.method == MixedFaceMethod::kCapacitance || int(k) <= opt.max_capacitance_cells);
    if (opt.method == MixedFaceMethod::kCapacitance && a0_singular)
      throw std::invalid_argument(
          "capacitance pressure solve needs a traction face (A0 is singular)");
    if (want_cap) pre = walls;
  }
  precond_ = std::make_unique<TransformPoisson>(g.n, g.h, pre,
                                                /*regularize_zero_mode=*/iterative_ && !want_cap,
                                                opt.planner_measure, opt.type4_transform);
  const size_t n = g.n_cells();
  b_.resize(n);
  if (want_cap) {
    capacitance_ = true;
    iterative_ = false;
    build_capacitance();
    return;
  }
  if (iterative_) {
    res_.resize(n);
    z_.resize(n);
    dir_.resize(n);
    q_.resize(n);
  }
}

// C = D^{-1} + P^T A0^{-1} P, column j from one transform solve of the unit vector at cell j.
void PressureSolver::build_capacitance() {
  const auto t0 = std::chrono::steady_clock::now();
  for (int f = 0; f < 6; ++f) {
    if (dirichlet_[f].empty()) continue;
    if (precond_->bc()[f / 2] == AxisBc::kPeriodic) continue;
    // Only mixed faces differ from A0 (traction faces are Dirichlet in A0 already).
    const AxisBc ab = precond_->bc()[f / 2];
    const bool a0_dirichlet =
        (f % 2 == 0) ? (ab == AxisBc::kDirichletDirichlet || ab == AxisBc::kDirichletNeumann)
                     : (ab == AxisBc::kDirichletDirichlet || ab == AxisBc::kNeumannDirichlet);
    if (a0_dirichlet) continue;
    const auto ta = tangential_axes(f / 2);
    const int na = g_.n[ta[0]], nb = g_.n[ta[1]];
    for (int bb = 0; bb < nb; ++bb)
      for (int a = 0; a < na; ++a)
        if (dirichlet_[f][a + na * bb]) {
          cap_face_rows_[f].push_back(cap_cells_.size());
          cap_cells_.push_back(boundary_cell(g_, f, a, bb));
        }
  }
  const size_t k = cap_cells_.size();
  Eigen::MatrixXd C(k, k);
  if (opt_.capacitance_by_transforms) {
    // Reference path (tests): column j = one 3-D transform solve of the unit vector at cell j.
    const size_t n = g_.n_cells();
    std::vector<double> e(n, 0.0), col(n);
    for (size_t j = 0; j < k; ++j) {
      e[cap_cells_[j]] = 1.0;
      precond_->solve(e.data(), col.data());
      e[cap_cells_[j]] = 0.0;
      for (size_t i = 0; i < k; ++i) C(i, j) = col[cap_cells_[i]];
    }
  } else {
    capacitance_by_eigenvectors(C);
  }
  C = 0.5 * (C + C.transpose());           // symmetric to round-off; make it exact
  const double d_inv = 0.5 * g_.h * g_.h;  // D^{-1}, D = 2/h^2
  for (size_t i = 0; i < k; ++i) C(i, i) += d_inv;
  {
    // Kept as C^{-1} (its packed lower triangle): one symmetric product per step reads half
    // of what the two triangular solves with the Cholesky factor read.
    const Eigen::LLT<Eigen::MatrixXd> llt(C);
    if (llt.info() != Eigen::Success)
      throw hv::ConvergenceError("capacitance matrix is not positive definite");
    cap_inv_ = SymmetricPacked(llt.solve(Eigen::MatrixXd::Identity(long(k), long(k))));
  }
  cap_z_.resize(long(k));
  cap_rhs_.resize(long(k));
  setup_spectral_correction();
  setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// G = P^T A0^{-1} P from the separable eigen-decomposition, A0^{-1} = sum_m psi_m psi_m^T /
// lambda_m: for a column cell j and the cells q of one boundary plane (normal axis a at
// index i_a, tangential axes b < c),
//   G_qj = sum_{kb,kc} psi_kb(q_b) psi_kc(q_c) P_j(kb, kc),
//   P_j(kb, kc) = psi_kb(j_b) psi_kc(j_c) sum_ka psi_ka(i_a) psi_ka(j_a) / (lambda_ka + lambda_kb +
//   lambda_kc),
// about n + n_b n_c (n_c + ...) operations per column instead of a 3-D transform solve.
void PressureSolver::capacitance_by_eigenvectors(Eigen::MatrixXd& C) const {
  const auto& n = g_.n;
  std::array<std::vector<double>, 3> psi, lam;
  for (int a = 0; a < 3; ++a) psi[a] = precond_->eigenvectors(a), lam[a] = precond_->eigenvalues(a);
  // 1 / lambda over all modes (x fastest); A0 is nonsingular here.
  std::vector<double> inv(g_.n_cells());
  for (int kz = 0; kz < n[2]; ++kz)
    for (int ky = 0; ky < n[1]; ++ky)
      for (int kx = 0; kx < n[0]; ++kx)
        inv[g_.cell_index(kx, ky, kz)] = 1.0 / (lam[0][kx] + lam[1][ky] + lam[2][kz]);
  auto cell_of = [&](size_t c) {
    const int i = int(c % n[0]), j = int((c / n[0]) % n[1]), kk = int(c / (size_t(n[0]) * n[1]));
    return std::array<int, 3>{i, j, kk};
  };
  // Group the capacitance cells by boundary plane (axis, index).
  struct Plane {
    int axis, index;
    std::vector<size_t> rows;  // positions in cap_cells_
  };
  std::vector<Plane> planes;
  for (const auto& [f, rows] : cap_face_rows_)
    planes.push_back({f / 2, f % 2 ? n[f / 2] - 1 : 0, rows});
  const bool par = use_threads(cap_cells_.size() * g_.n_cells());
  for (const Plane& pl : planes) {
    const int a = pl.axis;
    const auto ta = tangential_axes(a);
    const int b = ta[0], c = ta[1], nb = n[b], nc = n[c], na = n[a];
    const double* pa = psi[a].data();
    const double* pb = psi[b].data();
    const double* pc = psi[c].data();
    // Distinct c indices of the plane's cells.
    std::vector<int> cs;
    for (size_t r : pl.rows) cs.push_back(cell_of(cap_cells_[r])[c]);
    std::sort(cs.begin(), cs.end());
    cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
    std::vector<int> cpos(nc, -1);
    for (size_t t = 0; t < cs.size(); ++t) cpos[cs[t]] = int(t);
#pragma omp parallel for schedule(static) if (par)
    for (size_t j = 0; j < cap_cells_.size(); ++j) {
      const auto q = cell_of(cap_cells_[j]);
      std::vector<double> w(na), P(size_t(nb) * nc, 0.0), R(size_t(nb) * cs.size(), 0.0);
      for (int ka = 0; ka < na; ++ka)
        w[ka] = pa[size_t(ka) * na + pl.index] * pa[size_t(ka) * na + q[a]];
      for (int kz = 0; kz < n[2]; ++kz)
        for (int ky = 0; ky < n[1]; ++ky) {
          const double* row = inv.data() + g_.cell_index(0, ky, kz);
          for (int kx = 0; kx < n[0]; ++kx) {
            const int kk[3] = {kx, ky, kz};
            P[size_t(kk[c]) * nb + kk[b]] += w[kk[a]] * row[kx];
          }
        }
      for (int kc = 0; kc < nc; ++kc)
        for (int kb = 0; kb < nb; ++kb)
          P[size_t(kc) * nb + kb] *= pb[size_t(kb) * nb + q[b]] * pc[size_t(kc) * nc + q[c]];
      for (size_t t = 0; t < cs.size(); ++t)
        for (int kc = 0; kc < nc; ++kc) {
          const double pcv = pc[size_t(kc) * nc + cs[t]];
          const double* Pr = P.data() + size_t(kc) * nb;
          double* Rr = R.data() + t * nb;
          for (int kb = 0; kb < nb; ++kb) Rr[kb] += pcv * Pr[kb];
        }
      for (size_t r : pl.rows) {
        const auto qi = cell_of(cap_cells_[r]);
        const double* Rr = R.data() + size_t(cpos[qi[c]]) * nb;
        double v = 0.0;
        for (int kb = 0; kb < nb; ++kb) v += pb[size_t(kb) * nb + qi[b]] * Rr[kb];
        C(long(r), long(j)) = v;
      }
    }
  }
}

// The dense 1-D transforms of each capacitance plane, restricted to the openings' bounding box.
void PressureSolver::setup_spectral_correction() {
  const auto& n = g_.n;
  std::array<std::vector<double>, 3> F, B;  // per axis, n x n row-major
  for (int a = 0; a < 3; ++a) {
    F[a] = precond_->transform_matrix(a, /*forward=*/true);
    B[a] = precond_->transform_matrix(a, /*forward=*/false);
  }
  for (const auto& [f, rows] : cap_face_rows_) {
    CapPlane pl;
    pl.axis = f / 2;
    pl.index = f % 2 ? n[pl.axis] - 1 : 0;
    const auto ta = tangential_axes(pl.axis);
    pl.b = ta[0];
    pl.c = ta[1];
    const int na = n[pl.axis], nb = n[pl.b], nc = n[pl.c];
    // Tangential coordinates of the plane's capacitance cells and their bounding box.
    int b_lo = nb, b_hi = -1, c_lo = nc, c_hi = -1;
    std::vector<std::array<int, 2>> q;
    for (size_t r : rows) {
      const size_t cell = cap_cells_[r];
      const std::array<int, 3> ijk{int(cell % n[0]), int((cell / n[0]) % n[1]),
                                   int(cell / (size_t(n[0]) * n[1]))};
      q.push_back({ijk[pl.b], ijk[pl.c]});
      b_lo = std::min(b_lo, ijk[pl.b]);
      b_hi = std::max(b_hi, ijk[pl.b]);
      c_lo = std::min(c_lo, ijk[pl.c]);
      c_hi = std::max(c_hi, ijk[pl.c]);
    }
    pl.b0 = b_lo;
    pl.c0 = c_lo;
    pl.mb = b_hi - b_lo + 1;
    pl.mc = c_hi - c_lo + 1;
    pl.rows = rows;
    for (const auto& qq : q) pl.cell.push_back({qq[0] - pl.b0, qq[1] - pl.c0});
    pl.back_row.resize(na);
    pl.fwd_col.resize(na);
    for (int k = 0; k < na; ++k) {
      pl.back_row[k] = B[pl.axis][size_t(pl.index) * na + k];
      pl.fwd_col[k] = F[pl.axis][size_t(k) * na + pl.index];
    }
    // Rows first.. of B_t (m x n_t) and columns first.. of F_t (n_t x m) of tangential axis t.
    auto restrict_to_box = [&](int t, int first, int m, Eigen::MatrixXd& Bt, Eigen::MatrixXd& Ft) {
      const int nt = n[t];
      Bt.resize(m, nt);
      Ft.resize(nt, m);
      for (int i = 0; i < m; ++i)
        for (int k = 0; k < nt; ++k) {
          Bt(i, k) = B[t][size_t(first + i) * nt + k];
          Ft(k, i) = F[t][size_t(k) * nt + first + i];
        }
    };
    restrict_to_box(pl.b, pl.b0, pl.mb, pl.Bb, pl.Fb);
    restrict_to_box(pl.c, pl.c0, pl.mc, pl.Bc, pl.Fc);
    pl.R.setZero(nb, nc);
    pl.Zhat.setZero(nb, nc);
    pl.Y.setZero(pl.mb, pl.mc);
    pl.Z.setZero(pl.mb, pl.mc);
    cap_planes_.push_back(std::move(pl));
  }
  if (cap_planes_.size() > 6) throw std::logic_error("capacitance: more than six planes");
  cap_work_.resize(size_t(std::max(n[0], std::max(n[1], n[2]))) *
                   std::max(n[0], std::max(n[1], n[2])));
}

// phi = A0^{-1} (b_ - P z), z = C^{-1} P^T A0^{-1} b_ with one forward and one backward transform
// (header). Every sum runs in a fixed order whatever the thread count.
// Steps 1 (the planes normal to y: R(kx, kz) sums over every slice) and 2 of solve_capacitance:
// Y = B_b R B_c^T per plane, and y = P^T A0^{-1} b on the opening cells into cap_rhs_.
void PressureSolver::capacitance_plane_values(bool par) {
  const int nx = g_.n[0], ny = g_.n[1], nz = g_.n[2];
  const double* yh = precond_->spectrum();
  for (CapPlane& pl : cap_planes_) {
    if (pl.axis == 1) {  // R(kx, kz)
      double* R = pl.R.data();
      const double* w = pl.back_row.data();
#pragma omp parallel for schedule(static) if (par)
      for (int kz = 0; kz < nz; ++kz) {
        double* out = R + size_t(kz) * nx;
        std::fill(out, out + nx, 0.0);
        for (int ky = 0; ky < ny; ++ky) {
          const double* row = yh + (size_t(kz) * ny + ky) * nx;
          for (int i = 0; i < nx; ++i) out[i] += w[ky] * row[i];
        }
      }
    }
    // 2. Y = B_b R B_c^T on the box (T = R B_c^T first: n_b x m_c in cap_work_).
    const int nb = int(pl.R.rows()), nc = int(pl.R.cols());
    double* T = cap_work_.data();
    small_gemm(pl.R.data(), nb, nc, pl.Bc.data(), pl.mc, 1, pl.mc, T);  // B(kc, j) = Bc(j, kc)
    small_gemm(pl.Bb.data(), pl.mb, nb, T, 1, nb, pl.mc, pl.Y.data());
    for (size_t t = 0; t < pl.rows.size(); ++t)
      cap_rhs_[long(pl.rows[t])] = pl.Y(pl.cell[t][0], pl.cell[t][1]);
  }
}

// Step 4 of solve_capacitance: Zhat = F_b Z F_c^T per plane.
void PressureSolver::capacitance_plane_corrections() {
  // Z: z on the plane's cells.
  for (CapPlane& pl : cap_planes_) {
    pl.Z.setZero();
    for (size_t t = 0; t < pl.rows.size(); ++t)
      pl.Z(pl.cell[t][0], pl.cell[t][1]) = cap_z_[long(pl.rows[t])];
    const int nb = int(pl.R.rows()), nc = int(pl.R.cols());
    double* T = cap_work_.data();  // T = F_b Z: n_b x m_c
    small_gemm(pl.Fb.data(), nb, pl.mb, pl.Z.data(), 1, pl.mb, pl.mc, T);
    small_gemm(T, nb, pl.mc, pl.Fc.data(), nc, 1, nc, pl.Zhat.data());  // B(j, kc) = Fc(kc, j)
  }
}

void PressureSolver::solve_capacitance(double* phi) {
  const size_t k = cap_cells_.size();
  if (opt_.capacitance_two_solves) {
    precond_->solve(b_.data(), phi);
    for (size_t i = 0; i < k; ++i) cap_rhs_[long(i)] = phi[cap_cells_[i]];
    cap_inv_.multiply(cap_rhs_.data(), cap_z_.data());
    for (size_t i = 0; i < k; ++i) b_[cap_cells_[i]] -= cap_z_[long(i)];
    precond_->solve(b_.data(), phi);
    return;
  }
  const int nx = g_.n[0], ny = g_.n[1], nz = g_.n[2];
  const bool par = use_threads(g_.n_cells());
  // 1. R = sum_a B_a(I, k_a) yhat(k_a, ., .) per plane. Planes normal to x or z take their
  // values at y index j from the y slice j; planes normal to y sum over all slices.
  // The division by the eigenvalues (the last step of forward_scaled) is done here, slice by
  // slice, on rows about to be read anyway.
  const double* sinv = precond_->scaled_inverse();  // s / lambda
  auto reduce_slice = [&](int j, double* yh) {
    for (int kz = 0; kz < nz; ++kz) {
      const size_t r = (size_t(kz) * ny + j) * nx;
      scale_row(yh + r, sinv + r, nx);
    }
    for (CapPlane& pl : cap_planes_) {
      double* R = pl.R.data();  // column-major n_b x n_c
      const double* w = pl.back_row.data();
      if (pl.axis == 0) {  // R(ky, kz): one dot product per x row
        for (int kz = 0; kz < nz; ++kz)
          R[size_t(kz) * ny + j] = lane_dot(w, yh + (size_t(kz) * ny + j) * nx, size_t(nx));
      } else if (pl.axis == 2) {  // R(kx, ky)
        double* out = R + size_t(j) * nx;
        std::fill(out, out + nx, 0.0);
        for (int kz = 0; kz < nz; ++kz) {
          const double* row = yh + (size_t(kz) * ny + j) * nx;
          for (int i = 0; i < nx; ++i) out[i] += w[kz] * row[i];
        }
      }
    }
  };
  // (Fusing these sums into the forward transform's z pass measured slower: the x-z slices
  // it hands over are strided; the backward correction below is fused, plane by plane.)
  const bool fused = precond_->uses_type4() && !opt_.capacitance_unfused;
  precond_->forward_unscaled(b_.data());
#pragma omp parallel for schedule(static) if (par)
  for (int j = 0; j < ny; ++j) reduce_slice(j, precond_->spectrum());
  capacitance_plane_values(par);
  double* yh = precond_->spectrum();
  // 3. z = C^{-1} P^T y.
  cap_inv_.multiply(cap_rhs_.data(), cap_z_.data());
  capacitance_plane_corrections();
  // 5. yhat -= s Lambda^{-1} sum_planes F_a(k_a, I) Zhat(k_b, k_c) (plane by plane, fused into
  // the backward transform where it can be); then phi = B yhat.
  const int np = int(cap_planes_.size());
  auto correct_plane = [&](int kz, double* spec) {
    for (int ky = 0; ky < ny; ++ky) {
      // Per plane the row's correction is coef * vec[kx].
      const double* vec[6];
      double coef[6];
      for (int p = 0; p < np; ++p) {
        const CapPlane& pl = cap_planes_[p];
        if (pl.axis == 0) {
          vec[p] = pl.fwd_col.data();
          coef[p] = pl.Zhat(ky, kz);
        } else if (pl.axis == 1) {
          vec[p] = pl.Zhat.data() + size_t(kz) * nx;
          coef[p] = pl.fwd_col[ky];
        } else {
          vec[p] = pl.Zhat.data() + size_t(ky) * nx;
          coef[p] = pl.fwd_col[kz];
        }
      }
      const size_t r = (size_t(kz) * ny + ky) * nx;
      correct_row(spec + r, sinv + r, vec, coef, np, nx);
    }
  };
  if (fused) {
    precond_->backward_fused(phi, correct_plane);
  } else {
#pragma omp parallel for schedule(static) if (par)
    for (int kz = 0; kz < nz; ++kz) correct_plane(kz, yh);
    precond_->backward(phi);
  }
}

std::string PressureSolver::description() const {
  if (capacitance_)
    return "transform + capacitance matrix (" + std::to_string(cap_cells_.size()) +
           " opening cells, setup " + std::to_string(setup_seconds_) + " s)";
  return iterative_ ? "transform-preconditioned CG" : "direct transform";
}

// y = A x = -L x: the 7-point stencil with a missing neighbour replaced by the centre value
// (homogeneous Neumann), plus 2 x / h^2 at boundary cells where phi is Dirichlet
// (ghost = -x_0 instead of +x_0).
void PressureSolver::apply(const double* x, double* y) const {
  const bool par = use_threads(g_.n_cells());
  const int nx = g_.n[0], ny = g_.n[1], nz = g_.n[2];
  const double ih2 = 1.0 / (g_.h * g_.h);
  const bool px = g_.periodic[0], py = g_.periodic[1], pz = g_.periodic[2];
#pragma omp parallel for schedule(static) if (par)
  for (int k = 0; k < nz; ++k) {
    const int km = k > 0 ? k - 1 : (pz ? nz - 1 : k), kp = k < nz - 1 ? k + 1 : (pz ? 0 : k);
    for (int j = 0; j < ny; ++j) {
      const int jm = j > 0 ? j - 1 : (py ? ny - 1 : j), jp = j < ny - 1 ? j + 1 : (py ? 0 : j);
      const double* c = x + g_.cell_index(0, j, k);
      const double* s = x + g_.cell_index(0, jm, k);
      const double* n = x + g_.cell_index(0, jp, k);
      const double* b = x + g_.cell_index(0, j, km);
      const double* t = x + g_.cell_index(0, j, kp);
      double* out = y + g_.cell_index(0, j, k);
      if (nx == 1) {
        out[0] = (4.0 * c[0] - s[0] - n[0] - b[0] - t[0]) * ih2;
        continue;
      }
      {
        const double w = px ? c[nx - 1] : c[0];
        out[0] = (6.0 * c[0] - w - c[1] - s[0] - n[0] - b[0] - t[0]) * ih2;
      }
      for (int i = 1; i < nx - 1; ++i)
        out[i] = (6.0 * c[i] - c[i - 1] - c[i + 1] - s[i] - n[i] - b[i] - t[i]) * ih2;
      {
        const int i = nx - 1;
        const double e = px ? c[0] : c[i];
        out[i] = (6.0 * c[i] - c[i - 1] - e - s[i] - n[i] - b[i] - t[i]) * ih2;
      }
    }
  }
  for (int f = 0; f < 6; ++f) {
    if (dirichlet_[f].empty()) continue;
    const auto ta = tangential_axes(f / 2);
    const int na = g_.n[ta[0]], nb = g_.n[ta[1]];
    const unsigned char* d = dirichlet_[f].data();
#pragma omp parallel for schedule(static) if (par)
    for (int bb = 0; bb < nb; ++bb)
      for (int a = 0; a < na; ++a)
        if (d[a + na * bb]) {
          const size_t c = boundary_cell(g_, f, a, bb);
          y[c] += 2.0 * ih2 * x[c];
        }
  }
}

PressureSolveReport PressureSolver::solve(const CellField& r, CellField& phi,
                                          const BoxBoundary& bc) {
  const size_t n = g_.n_cells();
#pragma omp parallel for schedule(static) if (use_threads(n))
  for (size_t c = 0; c < n; ++c) b_[c] = -r[c];
  return solve_negated(phi, bc);
}

PressureSolveReport PressureSolver::solve_negated(CellField& phi, const BoxBoundary& bc) {
  const bool par = use_threads(g_.n_cells());
  const auto t0 = std::chrono::steady_clock::now();
  PressureSolveReport rep;
  const size_t n = g_.n_cells();
  const double ih2 = 1.0 / (g_.h * g_.h);
  // b = -r + 2 p_b / h^2 at Dirichlet boundary cells (the inhomogeneous part of the ghost).
  for (int f = 0; f < 6; ++f) {
    if (dirichlet_[f].empty()) continue;
    const auto ta = tangential_axes(f / 2);
    const int na = g_.n[ta[0]], nb = g_.n[ta[1]];
    for (int bb = 0; bb < nb; ++bb)
      for (int a = 0; a < na; ++a)
        if (dirichlet_[f][a + na * bb])
          b_[boundary_cell(g_, f, a, bb)] += 2.0 * ih2 * bc.boundary_pressure(f, a, bb);
  }
  if (singular_) {
    // Compatibility: remove the mean (round-off of sum(div u*) = net boundary inflow = 0).
    const double mean = deterministic_sum(b_.data(), n) / double(n);
#pragma omp parallel for schedule(static) if (par)
    for (size_t c = 0; c < n; ++c) b_[c] -= mean;
  }
  if (capacitance_) {
    solve_capacitance(phi.data());
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
  }
  if (!iterative_) {
    precond_->solve(b_.data(), phi.data());
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
  }
  // PCG on A phi = b, M = transform solve.
  const double bnorm = std::sqrt(deterministic_dot(b_.data(), b_.data(), n));
  apply(phi.data(), q_.data());
#pragma omp parallel for schedule(static) if (par)
  for (size_t c = 0; c < n; ++c) res_[c] = b_[c] - q_[c];
  double rnorm = std::sqrt(deterministic_dot(res_.data(), res_.data(), n));
  const double target = opt_.rel_tolerance * bnorm;
  if (bnorm == 0.0) {
    std::fill(phi.begin(), phi.end(), 0.0);
    rnorm = 0.0;
  }
  double rz = 0.0;
  int it = 0;
  while (rnorm > target && it < opt_.max_iterations) {
    precond_->solve(res_.data(), z_.data());
    const double rz_new = deterministic_dot(res_.data(), z_.data(), n);
    const double beta = it == 0 ? 0.0 : rz_new / rz;
    rz = rz_new;
#pragma omp parallel for schedule(static) if (par)
    for (size_t c = 0; c < n; ++c) dir_[c] = z_[c] + beta * dir_[c];
    apply(dir_.data(), q_.data());
    const double alpha = rz / deterministic_dot(dir_.data(), q_.data(), n);
#pragma omp parallel for schedule(static) if (par)
    for (size_t c = 0; c < n; ++c) {
      phi[c] += alpha * dir_[c];
      res_[c] -= alpha * q_[c];
    }
    rnorm = std::sqrt(deterministic_dot(res_.data(), res_.data(), n));
    ++it;
  }
  rep.iterations = it;
  rep.rel_residual = bnorm > 0 ? rnorm / bnorm : 0.0;
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (rnorm > target)
    throw hv::ConvergenceError(
        "pressure PCG: relative residual " + std::to_string(rep.rel_residual) + " after " +
        std::to_string(it) + " iterations (tolerance " + std::to_string(opt_.rel_tolerance) + ")");
  return rep;
}

}  // namespace hv::fsi
