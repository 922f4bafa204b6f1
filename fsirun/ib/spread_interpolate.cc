#include "fsirun/ib/spread_interpolate.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace hv::fsi::ib {

namespace {
// Below this many markers a parallel region costs more than it saves (~100-200 ns of kernel
// work per marker against microseconds per fork/join on a loaded machine).
constexpr size_t kParallelMin = 4096;
// Markers ahead whose X, F or U (read or written in the marker file's order, through order_)
// the range loops prefetch: the sorted order scatters them over ~1 MB.
constexpr size_t kPrefetchAhead = 16;

// Four doubles as one vector value (GCC vector extension: a ymm register in the AVX2 and
// x86-64-v4 clones, two SSE2 registers in the default one), read and written unaligned through
// memcpy. Written out because the compiler keeps these loops scalar otherwise (it cannot rule
// out a store into the field landing on the stencil weights). No contraction to FMA in any
// clone, so every clone gives the same numbers.
typedef double V4 __attribute__((vector_size(32)));
typedef long long I4 __attribute__((vector_size(32)));  // lane indices of __builtin_shuffle
// Eight doubles: a 5-wide x row of an IB_5 block as one vector (one zmm register in the
// x86-64-v4 clone, two ymm in the AVX2 one); lanes 5-7 are read but not summed.
typedef double V8 __attribute__((vector_size(64)));
}  // namespace

GhostRules ghost_rules_of(const FluidInterface& fluid) {
  GhostRules r;
  for (int d = 0; d < 3; ++d)
    for (int e = 0; e < 3; ++e)
      for (int side = 0; side < 2; ++side) r[d][e][side] = fluid.ghost_rule(d, e, side);
  return r;
}

SpreadInterpolate::SpreadInterpolate(const MacGrid& grid, const GhostRules& rules) : grid_(grid) {
  for (int e = 0; e < 3; ++e) {
    if (grid.n[e] < 1) throw std::invalid_argument("IB transfer: empty grid axis");
    if (!grid.periodic[e] && grid.n[e] < 4)
      throw std::invalid_argument("IB transfer: a bounded axis needs at least 4 cells");
  }
  if (!(grid.h > 0.0)) throw std::invalid_argument("IB transfer: grid spacing must be positive");
  for (int d = 0; d < 3; ++d) {
    const auto m = grid.face_dims(d);
    for (int e = 0; e < 3; ++e) {
      AxisRule& a = rule_[d][e];
      a.m = m[e];
      a.periodic = grid.periodic[e];
      a.node = (e == d);
      a.lo = rules[d][e][0];
      a.hi = rules[d][e][1];
      const bool lo_p = a.lo == GhostRule::kPeriodic, hi_p = a.hi == GhostRule::kPeriodic;
      if (a.periodic != lo_p || a.periodic != hi_p)
        throw std::invalid_argument("IB transfer: ghost rule of component " + std::to_string(d) +
                                    " on axis " + std::to_string(e) +
                                    " disagrees with the grid's periodicity");
    }
  }
  // Slabs of >= 5 cells along z: markers of two slabs of one parity never share a face.
  const int nz = grid.n[2];
  n_slabs_ = std::max(1, nz / kSlabWidth);
  if (grid.periodic[2] && n_slabs_ > 1 && n_slabs_ % 2 == 1) --n_slabs_;  // wrap: last slab odd
  slab_of_z_.resize(nz);
  for (int k = 0; k < nz; ++k) slab_of_z_[k] = std::min(k / kSlabWidth, n_slabs_ - 1);
  n_tiles_y_ = (grid.n[1] + kTile - 1) / kTile;
  n_tiles_x_ = (grid.n[0] + kTile - 1) / kTile;
  tile_count_.assign(size_t(n_slabs_) * n_tiles_y_ * n_tiles_x_ + 1, 0);
  slab_begin_.assign(n_slabs_ + 1, 0);
}

[[gnu::always_inline]] inline bool SpreadInterpolate::inside_box(const Eigen::Vector3d& x) const {
  const auto hi = grid_.hi();
  for (int e = 0; e < 3; ++e)
    if (!std::isfinite(x[e]) || (!grid_.periodic[e] && (x[e] < grid_.lo[e] || x[e] > hi[e])))
      return false;
  return true;
}

void SpreadInterpolate::prepare(const std::vector<Eigen::Vector3d>& X,
                                const std::vector<Kernel>& kernel) {
  const size_t n = X.size();
  if (kernel.size() != n) throw std::invalid_argument("IB transfer: one kernel per marker");
  if (order_.size() != n) {
    order_.resize(n);
    tile_of_.resize(n);
    X_sorted_.resize(n);
    kernel_sorted_.resize(n);
    identity_.resize(n);
    for (size_t p = 0; p < n; ++p) identity_[p] = uint32_t(p);
  }
  const double inv_h = 1.0 / grid_.h;
  // 1. The tile of each marker (and the box check).
  bool bad = false;
  size_t first_bad = n;
  int x_lo = grid_.n[0], x_hi = -1, y_lo = grid_.n[1], y_hi = -1;
  if (!grid_.periodic[0] && !grid_.periodic[1] && !grid_.periodic[2]) {
    // Every axis bounded (the aortic box): branch-free, with the grid's numbers in private
    // locals (a store into tile_of_, uint32_t, may alias its ints). Inside the box
    // (x - lo) / h >= 0, so the truncation is the floor; a marker outside gets a clamped tile
    // and sets `bad` (NaN fails both tests), and the rescan below names the first one.
    const auto hi = grid_.hi();
    const double lo0 = grid_.lo[0], lo1 = grid_.lo[1], lo2 = grid_.lo[2];
    const double hi0 = hi[0], hi1 = hi[1], hi2 = hi[2];
    // the last cell, as a double: the clamp comes before the conversion, which is thus
    // defined for any x (NaN -> 0)
    const double last0 = grid_.n[0] - 1, last1 = grid_.n[1] - 1, last2 = grid_.n[2] - 1;
    const uint32_t last_slab = uint32_t(n_slabs_ - 1);
    const uint32_t tiles_y = uint32_t(n_tiles_y_), tiles_x = uint32_t(n_tiles_x_);
    uint32_t* tile_of = tile_of_.data();
    const Eigen::Vector3d* xs = X.data();
    // clang-format off
#pragma omp parallel for schedule(static) reduction(|| : bad) reduction(min : x_lo, y_lo) \
    reduction(max : x_hi, y_hi) if (n > kParallelMin) \
    firstprivate(lo0, lo1, lo2, hi0, hi1, hi2, last0, last1, last2, last_slab, tiles_y, tiles_x, tile_of, xs, inv_h)
    // clang-format on
    for (size_t k = 0; k < n; ++k) {
      const double x0 = xs[k][0], x1 = xs[k][1], x2 = xs[k][2];
      const bool in =
          (x0 >= lo0) & (x0 <= hi0) & (x1 >= lo1) & (x1 <= hi1) & (x2 >= lo2) & (x2 <= hi2);
      bad |= !in;
      const int c0 = int(std::min(std::max(0.0, (x0 - lo0) * inv_h), last0));
      const int c1 = int(std::min(std::max(0.0, (x1 - lo1) * inv_h), last1));
      const int c2 = int(std::min(std::max(0.0, (x2 - lo2) * inv_h), last2));
      x_lo = std::min(x_lo, c0), x_hi = std::max(x_hi, c0);
      y_lo = std::min(y_lo, c1), y_hi = std::max(y_hi, c1);
      const uint32_t slab = std::min(uint32_t(c2) / uint32_t(kSlabWidth), last_slab);  // slab_of_z_
      tile_of[k] = (slab * tiles_y + uint32_t(c1) / kTile) * tiles_x + uint32_t(c0) / kTile;
    }
    if (bad)
      for (size_t k = 0; k < n && first_bad == n; ++k)
        if (!inside_box(X[k])) first_bad = k;
  } else {
    tile_markers_periodic(X, inv_h, bad, first_bad, x_lo, x_hi, y_lo, y_hi);
  }
  if (bad) throw_outside(X, first_bad);
  cell_lo_[0] = x_lo, cell_hi_[0] = x_hi, cell_lo_[1] = y_lo, cell_hi_[1] = y_hi;
  sort_by_tile(X, kernel);
  size_block_buffers();
}

// Step 1 of prepare() where an axis is periodic: the cell of each marker wraps there.
void SpreadInterpolate::tile_markers_periodic(const std::vector<Eigen::Vector3d>& X, double inv_h,
                                              bool& bad_out, size_t& first_bad_out, int& x_lo_out,
                                              int& x_hi_out, int& y_lo_out, int& y_hi_out) {
  const size_t n = X.size();
  // (locals: the reductions are on them)
  bool bad = bad_out;
  size_t first_bad = first_bad_out;
  int x_lo = x_lo_out, x_hi = x_hi_out, y_lo = y_lo_out, y_hi = y_hi_out;
  // clang-format off
#pragma omp parallel for schedule(static) reduction(|| : bad) reduction(min : x_lo, y_lo) \
  reduction(max : x_hi, y_hi) if (n > kParallelMin)
  // clang-format on
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d& x = X[k];
    if (!inside_box(x)) {
      bad = true;
      tile_of_[k] = 0;
#pragma omp critical(hv_ib_first_bad)
      first_bad = std::min(first_bad, k);
      continue;
    }
    int cell[3];
    for (int e = 0; e < 3; ++e) {
      int c = int(std::floor((x[e] - grid_.lo[e]) * inv_h));
      if (grid_.periodic[e]) {
        c %= grid_.n[e];
        if (c < 0) c += grid_.n[e];
      } else {
        c = std::clamp(c, 0, grid_.n[e] - 1);
      }
      cell[e] = c;
    }
    x_lo = std::min(x_lo, cell[0]), x_hi = std::max(x_hi, cell[0]);
    y_lo = std::min(y_lo, cell[1]), y_hi = std::max(y_hi, cell[1]);
    tile_of_[k] =
        (uint32_t(slab_of_z_[cell[2]]) * uint32_t(n_tiles_y_) + uint32_t(cell[1] / kTile)) *
            uint32_t(n_tiles_x_) +
        uint32_t(cell[0] / kTile);
  }
  bad_out = bad, first_bad_out = first_bad;
  x_lo_out = x_lo, x_hi_out = x_hi, y_lo_out = y_lo, y_hi_out = y_hi;
}

// Steps 2 and 3 of prepare(), from tile_of_.
void SpreadInterpolate::sort_by_tile(const std::vector<Eigen::Vector3d>& X,
                                     const std::vector<Kernel>& kernel) {
  const size_t n = X.size();
  // 2. Stable counting sort by tile: order_ is sorted by (slab, y tile, x tile), ties by marker
  // index; a tile's markers touch one small block of faces (cache reuse).
  std::fill(tile_count_.begin(), tile_count_.end(), 0u);
  for (size_t k = 0; k < n; ++k) ++tile_count_[tile_of_[k] + 1];
  for (size_t c = 1; c < tile_count_.size(); ++c) tile_count_[c] += tile_count_[c - 1];
  const size_t tiles_per_slab = size_t(n_tiles_y_) * n_tiles_x_;
  for (int s = 0; s < n_slabs_; ++s) slab_begin_[s] = tile_count_[size_t(s) * tiles_per_slab];
  slab_begin_[n_slabs_] = uint32_t(n);
  for (size_t k = 0; k < n; ++k) order_[tile_count_[tile_of_[k]]++] = uint32_t(k);
  // 3. The positions and kernels in the sorted order (a copy: spread() and interpolate() make
  // the stencils from it, a block at a time).
  for (size_t p = 0; p < n; ++p) {
    if (p + kPrefetchAhead < n) __builtin_prefetch(X[order_[p + kPrefetchAhead]].data());
    X_sorted_[p] = X[order_[p]];
    kernel_sorted_[p] = kernel[order_[p]];
  }
  all_ib4_ = n > 0 && std::all_of(kernel.begin(), kernel.end(),  // stops at the first IB_5
                                  [](Kernel k) { return k == Kernel::kIB4; });
}

void SpreadInterpolate::size_block_buffers() const {
  const size_t threads = size_t(std::max(1, omp_get_max_threads()));
  if (block_stencils_.size() < threads * kBlock) block_stencils_.resize(threads * kBlock);
}

SpreadInterpolate::MarkerStencils* SpreadInterpolate::thread_block_buffer() const {
  return block_stencils_.data() + size_t(omp_get_thread_num()) * kBlock;
}

void SpreadInterpolate::check_inside(const std::vector<Eigen::Vector3d>& X) const {
  const size_t n = X.size();
  bool bad = false;
  size_t first_bad = n;
#pragma omp parallel for schedule(static) reduction(|| : bad) if (n > kParallelMin)
  for (size_t k = 0; k < n; ++k)
    if (!inside_box(X[k])) {
      bad = true;
#pragma omp critical(hv_ib_first_bad)
      first_bad = std::min(first_bad, k);
    }
  if (bad) throw_outside(X, first_bad);
}

// Per block of kBlock markers in the sorted order: their stencils at X into the thread's
// buffer (72 KB, in L2), then the interpolation with them: stencils stored for all markers
// (288 bytes each, 11 MB on the coarse case) would be written and read back through memory.
void SpreadInterpolate::interpolate_at(const std::vector<Eigen::Vector3d>& X,
                                       const std::vector<Kernel>& kernel, const FaceField& u,
                                       std::vector<Eigen::Vector3d>& U) {
  const size_t n = X.size();
  if (kernel.size() != n) throw std::invalid_argument("IB transfer: one kernel per marker");
  if (n != order_.size()) {  // no order to keep
    prepare(X, kernel);
    interpolate(u, U);
    return;
  }
  check_inside(X);
  interpolate_blocks(X, kernel, order_.data(), u, U);  // X in the marker file's order
}

// U = J u for the markers order_[p], their stencils made from X[at[p]], kernel[at[p]] a block
// at a time into the thread's buffer.
void SpreadInterpolate::interpolate_blocks(const std::vector<Eigen::Vector3d>& X,
                                           const std::vector<Kernel>& kernel, const uint32_t* at,
                                           const FaceField& u,
                                           std::vector<Eigen::Vector3d>& U) const {
  const size_t n = order_.size();
  if (U.size() != n) U.resize(n);
  size_block_buffers();
  const long nb = long((n + kBlock - 1) / kBlock);
  const bool ib4 = all_ib4_;  // the kernels are those of the last prepare()
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (long b = 0; b < nb; ++b) {
    const size_t p0 = size_t(b) * kBlock, p1 = std::min(n, p0 + kBlock);
    MarkerStencils* buf = thread_block_buffer();
    stencils_range(grid_, X, kernel, at, buf, p0, p1);
    if (ib4)
      interpolate_range_ib4(u, U, buf, order_.data() + p0, 0, p1 - p0);
    else
      interpolate_range(u, U, buf, order_.data() + p0, 0, p1 - p0);
  }
}

void SpreadInterpolate::throw_outside(const std::vector<Eigen::Vector3d>& X, size_t k) {
  std::ostringstream os;
  os << "marker " << k << " at (" << X[k].transpose() << ") is outside the fluid box or not finite";
  throw std::out_of_range(os.str());
}

// x86-64-v4 (AVX-512) and AVX2 clones are picked at load time where the CPU has them (the
// batched square roots and polynomials run 8 or 4 wide): the same numbers, since no clone
// contracts to FMA (-ffp-contract=off for this file, fsirun/CMakeLists.txt).
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void
SpreadInterpolate::stencils_range(const MacGrid& g, const std::vector<Eigen::Vector3d>& X,
                                  const std::vector<Kernel>& kernel, const uint32_t* order,
                                  MarkerStencils* out_st, size_t p0, size_t p1) {
  const double inv_h = 1.0 / g.h;
  auto ib5_group = [&](size_t p) {  // markers p .. p + kBatch - 1 all IB_5
    if (p + kBatch > p1) return false;
    for (int i = 0; i < kBatch; ++i)
      if (kernel[order[p + size_t(i)]] != Kernel::kIB5) return false;
    return true;
  };
  for (size_t p = p0; p < p1;) {
    if (ib5_group(p)) {
      // kBatch IB_5 markers: each of the six 1-D stencils (axis e; cell centres or faces) for
      // all of them at once, so every vector lane holds a marker (vsqrtpd in the clones).
      if (p + kBatch + kPrefetchAhead < p1)
        for (int i = 0; i < kBatch; i += 2)
          __builtin_prefetch(X[order[p + kPrefetchAhead + size_t(i)]].data());
      double sg[3][kBatch];  // grid coordinates of the faces along e
      for (int i = 0; i < kBatch; ++i) {
        const Eigen::Vector3d& x = X[order[p + size_t(i)]];
        for (int e = 0; e < 3; ++e) sg[e][i] = (x[e] - g.lo[e]) * inv_h;
      }
      for (int e = 0; e < 3; ++e)
        for (int face = 0; face < 2; ++face) {
          double sb[kBatch];
          double w[5][kBatch];
          int first[kBatch];
          for (int i = 0; i < kBatch; ++i) sb[i] = face ? sg[e][i] : sg[e][i] - 0.5;
          stencil_weights_ib5_batch(sb, w, first);
          // Lanes to markers: weights 0-3 of four markers by a 4 x 4 transpose (shuffles, one
          // vector store per marker instead of four).
          for (int i0 = 0; i0 < kBatch; i0 += 4) {
            V4 a, b, c, d;
            std::memcpy(&a, &w[0][i0], sizeof a);
            std::memcpy(&b, &w[1][i0], sizeof b);
            std::memcpy(&c, &w[2][i0], sizeof c);
            std::memcpy(&d, &w[3][i0], sizeof d);
            const V4 ab0 = __builtin_shuffle(a, b, I4{0, 4, 2, 6});  // a0 b0 a2 b2
            const V4 ab1 = __builtin_shuffle(a, b, I4{1, 5, 3, 7});  // a1 b1 a3 b3
            const V4 cd0 = __builtin_shuffle(c, d, I4{0, 4, 2, 6});
            const V4 cd1 = __builtin_shuffle(c, d, I4{1, 5, 3, 7});
            const V4 row[4] = {__builtin_shuffle(ab0, cd0, I4{0, 1, 4, 5}),
                               __builtin_shuffle(ab1, cd1, I4{0, 1, 4, 5}),
                               __builtin_shuffle(ab0, cd0, I4{2, 3, 6, 7}),
                               __builtin_shuffle(ab1, cd1, I4{2, 3, 6, 7})};
            for (int l = 0; l < 4; ++l) {
              Stencil1D& st = out_st[p - p0 + size_t(i0 + l)].st[e][face];
              st.first = first[i0 + l];
              st.width = 5;
              std::memcpy(st.w, &row[l], sizeof row[l]);
              st.w[4] = w[4][i0 + l];
            }
          }
        }
      p += kBatch;
      continue;
    }
    // One marker (an IB_4 one, or one of the last < kBatch): the same formulas, so the same
    // numbers as in a group.
    const uint32_t k = order[p];
    const Eigen::Vector3d& x = X[k];
    MarkerStencils& ms = out_st[p - p0];
    for (int e = 0; e < 3; ++e) {
      const double sg = (x[e] - g.lo[e]) * inv_h;
      stencil_weights(kernel[k], sg - 0.5, ms.st[e][0]);  // cell centres
      stencil_weights(kernel[k], sg, ms.st[e][1]);        // faces
    }
    ++p;
  }
}

void SpreadInterpolate::fold(const Stencil1D& s, const AxisRule& a, Folded& out) {
  out.n = 0;
  if (s.first >= 0 && s.first + s.width <= a.m) {  // interior: no ghost weight
    for (int q = 0; q < s.width; ++q) {
      out.idx[q] = s.first + q;
      out.w[q] = s.w[q];
    }
    out.n = s.width;
    return;
  }
  for (int q = 0; q < s.width; ++q) {
    int i = s.first + q;
    const double w = s.w[q];
    if (a.periodic) {
      i %= a.m;
      if (i < 0) i += a.m;
      out.idx[out.n] = i;
      out.w[out.n++] = w;
    } else if (i < 0 || i >= a.m) {
      const bool lower = i < 0;
      const GhostRule rule = lower ? a.lo : a.hi;
      // Mirror about the boundary face: node DOFs reflect about DOF 0 (or m-1), cell DOFs
      // about the face half a cell outside the first (last) centre.
      const int mirror =
          a.node ? (lower ? -i : 2 * (a.m - 1) - i) : (lower ? -1 - i : 2 * a.m - 1 - i);
      const double sign = rule == GhostRule::kEven ? 1.0 : -1.0;
      out.idx[out.n] = mirror;
      out.w[out.n++] = sign * w;
      if (a.node && rule == GhostRule::kOdd) {  // u_ghost = 2 u_boundary - u_mirror
        out.idx[out.n] = lower ? 0 : a.m - 1;
        out.w[out.n++] = 2.0 * w;
      }
    } else {
      out.idx[out.n] = i;
      out.w[out.n++] = w;
    }
  }
}

namespace {

inline bool inside(const Stencil1D& s, int m) { return s.first >= 0 && s.first + s.width <= m; }

// f[z][y][x] += F wz wy wx over a W^3 block (W = 4 or 5) with no ghost point (the common
// case): per row, x lanes 0-3 as one vector, lane 4 (W = 5) scalar; each face gets
// f + (F wz wy) wx, the scalar loop's value.
template <int W>
[[gnu::always_inline]] inline void spread_block(double* a, size_t mx, size_t my,
                                                const Stencil1D& sx, const Stencil1D& sy,
                                                const Stencil1D& sz, double Fd) {
  static_assert(W == 4 || W == 5);
  V4 wx;
  std::memcpy(&wx, sx.w, sizeof wx);
  const double wx4 = sx.w[W - 1];
  double wy[W], wz[W];
  for (int q = 0; q < W; ++q) wy[q] = sy.w[q], wz[q] = sz.w[q];
  const int x0 = sx.first, y0 = sy.first, z0 = sz.first;
  for (int c = 0; c < W; ++c) {
    const double wzc = Fd * wz[c];
    const size_t oz = size_t(z0 + c) * my;
    for (int b = 0; b < W; ++b) {
      const double wzy = wzc * wy[b];
      double* row = a + (oz + size_t(y0 + b)) * mx + x0;
      V4 r;
      std::memcpy(&r, row, sizeof r);
      r += wzy * wx;
      std::memcpy(row, &r, sizeof r);
      if constexpr (W == 5) row[4] += wzy * wx4;
    }
  }
}

// sum u wz wy wx over a W^3 block, in tensor order: per z layer c the W-wide x rows summed
// with their wy weights (t_c, x lanes 0-3 a vector, lane 4 scalar), then acc = sum_c wz t_c,
// then sum_q wx acc_q. The W layer sums are independent chains (a single running sum over
// all W^2 rows measured latency-bound). A fixed order, so deterministic.
template <int W>
[[gnu::always_inline]] inline double interpolate_block(const double* u, size_t mx, size_t my,
                                                       const Stencil1D& sx, const Stencil1D& sy,
                                                       const Stencil1D& sz) {
  static_assert(W == 4 || W == 5);
  V4 acc = {0.0, 0.0, 0.0, 0.0};
  double acc4 = 0.0;
  for (int c = 0; c < W; ++c) {
    const size_t oz = size_t(sz.first + c) * my;
    V4 t = {0.0, 0.0, 0.0, 0.0};
    double t4 = 0.0;
    for (int bb = 0; bb < W; ++bb) {
      const double* ur = u + (oz + size_t(sy.first + bb)) * mx + size_t(sx.first);
      V4 r;
      std::memcpy(&r, ur, sizeof r);
      t += sy.w[bb] * r;
      if constexpr (W == 5) t4 += sy.w[bb] * ur[4];
    }
    acc += sz.w[c] * t;
    if constexpr (W == 5) acc4 += sz.w[c] * t4;
  }
  double sum = 0.0;
  for (int q = 0; q < 4; ++q) sum += sx.w[q] * acc[q];
  if constexpr (W == 5) sum += sx.w[4] * acc4;
  return sum;
}

// interpolate_block<5> with each x row as one 8-wide vector (lanes 5-7 never summed): per lane
// the same operations in the same order, so the same value. The caller checks that every row
// has 8 faces from sx.first on (wide_rows).
[[gnu::always_inline]] inline double interpolate_block5_wide(const double* u, size_t mx, size_t my,
                                                             const Stencil1D& sx,
                                                             const Stencil1D& sy,
                                                             const Stencil1D& sz) {
  V8 acc = {};
  for (int c = 0; c < 5; ++c) {
    const size_t oz = size_t(sz.first + c) * my;
    V8 t = {};
    for (int bb = 0; bb < 5; ++bb) {
      const double* ur = u + (oz + size_t(sy.first + bb)) * mx + size_t(sx.first);
      V8 r;
      std::memcpy(&r, ur, sizeof r);
      t += sy.w[bb] * r;
    }
    acc += sz.w[c] * t;
  }
  double sum = 0.0;
  for (int q = 0; q < 5; ++q) sum += sx.w[q] * acc[q];
  return sum;
}

}  // namespace

// Every x row of the marker's three IB_5 blocks has 8 faces from its first one on (an 8-wide
// vector row stays inside the field's row).
[[gnu::always_inline]] inline bool SpreadInterpolate::wide_rows(const MarkerStencils& ms) const {
  return (ms.st[0][1].first + 8 <= rule_[0][0].m) & (ms.st[0][0].first + 8 <= rule_[1][0].m) &
         (ms.st[0][0].first + 8 <= rule_[2][0].m);
}

// Every one of the marker's six stencils is W wide and no component's block needs a ghost:
// the face blocks of all three components lie inside (their DOF counts are those of the
// cells, plus one along a bounded axis that is the component's own). The three blocks are
// then taken unrolled, without the ghost folding; the same block functions, so the same
// numbers.
template <int W>
[[gnu::always_inline]] inline bool SpreadInterpolate::interior(const MarkerStencils& ms) const {
  bool ok = true;
  for (int e = 0; e < 3; ++e) {
    const Stencil1D& c = ms.st[e][0];
    const Stencil1D& f = ms.st[e][1];
    ok &= (c.width == W) & (f.width == W) & (c.first >= 0) & (f.first >= 0) &
          (c.first + W <= rule_[(e + 1) % 3][e].m) & (f.first + W <= rule_[e][e].m);
  }
  return ok;
}

[[gnu::always_inline]] inline void SpreadInterpolate::spread_marker(const MarkerStencils& ms,
                                                                    const Eigen::Vector3d& F,
                                                                    FaceField& f) const {
  const double inv_h3 = 1.0 / (grid_.h * grid_.h * grid_.h);
  if (interior<5>(ms)) {  // the common case: IB_5, no ghost weight for any component
#pragma GCC unroll 3
    for (int d = 0; d < 3; ++d) {
      const double Fd = F[d] * inv_h3;
      if (Fd != 0.0)
        spread_block<5>(f.c[d].data(), size_t(rule_[d][0].m), size_t(rule_[d][1].m),
                        ms.st[0][d == 0], ms.st[1][d == 1], ms.st[2][d == 2], Fd);
    }
    return;
  }
  for (int d = 0; d < 3; ++d) {
    const double Fd = F[d] * inv_h3;  // F delta_h = F prod phi / h^3
    if (Fd == 0.0) continue;
    const Stencil1D& sx = ms.st[0][d == 0];
    const Stencil1D& sy = ms.st[1][d == 1];
    const Stencil1D& sz = ms.st[2][d == 2];
    if (inside(sx, rule_[d][0].m) && inside(sy, rule_[d][1].m) && inside(sz, rule_[d][2].m)) {
      const size_t mx = size_t(rule_[d][0].m), my = size_t(rule_[d][1].m);
      if (sx.width == 5)
        spread_block<5>(f.c[d].data(), mx, my, sx, sy, sz, Fd);
      else
        spread_block<4>(f.c[d].data(), mx, my, sx, sy, sz, Fd);
      continue;
    }
    Folded fx, fy, fz;
    fold(ms.st[0][d == 0], rule_[d][0], fx);
    fold(ms.st[1][d == 1], rule_[d][1], fy);
    fold(ms.st[2][d == 2], rule_[d][2], fz);
    const size_t mx = size_t(rule_[d][0].m), my = size_t(rule_[d][1].m);
    double* a = f.c[d].data();
    for (int c = 0; c < fz.n; ++c) {
      const double wz = Fd * fz.w[c];
      const size_t oz = size_t(fz.idx[c]) * my;
      for (int b = 0; b < fy.n; ++b) {
        const double wzy = wz * fy.w[b];
        double* row = a + (oz + size_t(fy.idx[b])) * mx;
        for (int q = 0; q < fx.n; ++q) row[fx.idx[q]] += wzy * fx.w[q];
      }
    }
  }
}

void SpreadInterpolate::spread(const std::vector<Eigen::Vector3d>& F, FaceField& f) const {
  if (F.size() != order_.size()) throw std::invalid_argument("IB spread: force count != markers");
  const Reach r = marker_reach();
  if (!r.empty()) {
    if (spread_reach_.empty()) {
      spread_reach_ = r;
    } else {
      for (int e = 0; e < 3; ++e)
        spread_reach_.lo[e] = std::min(spread_reach_.lo[e], r.lo[e]),
        spread_reach_.hi[e] = std::max(spread_reach_.hi[e], r.hi[e]);
    }
  }
  size_block_buffers();
  // Two colours of slabs; within a slab the sorted order. No two slabs of one colour touch a
  // common face, so each face is summed in the same order whatever the thread count.
  for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for schedule(dynamic, 1) if (order_.size() > kParallelMin)
    for (int s = colour; s < n_slabs_; s += 2) {
      MarkerStencils* buf = thread_block_buffer();
      for (size_t p0 = slab_begin_[s]; p0 < slab_begin_[s + 1]; p0 += kBlock) {
        const size_t p1 = std::min<size_t>(slab_begin_[s + 1], p0 + kBlock);
        stencils_range(grid_, X_sorted_, kernel_sorted_, identity_.data(), buf, p0, p1);
        spread_range(F, f, buf, order_.data() + p0, p1 - p0);
      }
    }
  }
}

// A marker of slab [z0, z1] (of cells [c0, c1] along x or y) reaches faces z0 - 2 .. z1 + 3;
// folded weight lands within 3 of a bounded face, inside that range.
SpreadInterpolate::Reach SpreadInterpolate::marker_reach() const {
  Reach r;
  const int nz = grid_.n[2];
  for (int s = 0; s < n_slabs_; ++s) {
    if (slab_begin_[s] == slab_begin_[s + 1]) continue;
    const int z0 = s * kSlabWidth, z1 = s + 1 == n_slabs_ ? nz - 1 : z0 + kSlabWidth - 1;
    const int l = grid_.periodic[2] ? 0 : std::max(0, z0 - 3);
    const int h = grid_.periodic[2] ? nz : std::min(nz, z1 + 4);
    if (r.hi[2] < r.lo[2])
      r.lo[2] = l, r.hi[2] = h;
    else
      r.lo[2] = std::min(r.lo[2], l), r.hi[2] = std::max(r.hi[2], h);
  }
  if (r.hi[2] < r.lo[2]) return Reach{};
  for (int e = 0; e < 2; ++e) {
    r.lo[e] = grid_.periodic[e] ? 0 : std::max(0, cell_lo_[e] - 3);
    r.hi[e] = grid_.periodic[e] ? grid_.n[e] : std::min(grid_.n[e], cell_hi_[e] + 4);
  }
  return r;
}

void SpreadInterpolate::clear_last_spread(FaceField& f) const {
  const Reach& r = spread_reach_;
  if (r.empty()) return;
  for (int d = 0; d < 3; ++d) {
    const auto m = grid_.face_dims(d);
    const int x1 = std::min(r.hi[0], m[0] - 1), y1 = std::min(r.hi[1], m[1] - 1),
              z1 = std::min(r.hi[2], m[2] - 1);
    double* a = f.c[d].data();
    for (int z = r.lo[2]; z <= z1; ++z)
      for (int y = r.lo[1]; y <= y1; ++y) {
        double* row = a + (size_t(z) * size_t(m[1]) + size_t(y)) * size_t(m[0]);
        std::fill(row + r.lo[0], row + x1 + 1, 0.0);
      }
  }
  spread_reach_ = Reach{};
}

void SpreadInterpolate::interpolate(const FaceField& u, std::vector<Eigen::Vector3d>& U) const {
  interpolate_blocks(X_sorted_, kernel_sorted_, identity_.data(), u, U);  // the sorted copy
}

// x86-64-v4 and AVX2 clones of each range function are picked at load time where the CPU has
// them; none contracts to FMA, so all give the same numbers.
// Sorted markers [p0, p1), the blocks of width W taken unrolled (the others component by
// component, folded where they reach a ghost).
template <int W>
[[gnu::always_inline]] inline void SpreadInterpolate::interpolate_markers(
    const FaceField& u, std::vector<Eigen::Vector3d>& U, const MarkerStencils* st,
    const uint32_t* order, size_t p0, size_t p1) const {
  for (size_t p = p0; p < p1; ++p) {
    if (p + kPrefetchAhead < p1) __builtin_prefetch(U[order[p + kPrefetchAhead]].data(), 1);
    const uint32_t k = order[p];
    const MarkerStencils& ms = st[p];
    Eigen::Vector3d Uk;
    if (interior<W>(ms)) {  // the common case: no ghost weight for any component
      if constexpr (W == 5) {
        if (wide_rows(ms)) {
#pragma GCC unroll 3
          for (int d = 0; d < 3; ++d)
            Uk[d] =
                interpolate_block5_wide(u.c[d].data(), size_t(rule_[d][0].m), size_t(rule_[d][1].m),
                                        ms.st[0][d == 0], ms.st[1][d == 1], ms.st[2][d == 2]);
          U[k] = Uk;
          continue;
        }
      }
#pragma GCC unroll 3
      for (int d = 0; d < 3; ++d)
        Uk[d] = interpolate_block<W>(u.c[d].data(), size_t(rule_[d][0].m), size_t(rule_[d][1].m),
                                     ms.st[0][d == 0], ms.st[1][d == 1], ms.st[2][d == 2]);
      U[k] = Uk;
      continue;
    }
    for (int d = 0; d < 3; ++d) {
      const Stencil1D& sx = ms.st[0][d == 0];
      const Stencil1D& sy = ms.st[1][d == 1];
      const Stencil1D& sz = ms.st[2][d == 2];
      const double* ud = u.c[d].data();
      const size_t mx = size_t(rule_[d][0].m), my = size_t(rule_[d][1].m);
      if (inside(sx, rule_[d][0].m) && inside(sy, rule_[d][1].m) && inside(sz, rule_[d][2].m)) {
        Uk[d] = sx.width == 5 ? interpolate_block<5>(ud, mx, my, sx, sy, sz)
                              : interpolate_block<4>(ud, mx, my, sx, sy, sz);
        continue;
      }
      Folded fx, fy, fz;
      fold(ms.st[0][d == 0], rule_[d][0], fx);
      fold(ms.st[1][d == 1], rule_[d][1], fy);
      fold(ms.st[2][d == 2], rule_[d][2], fz);
      double sum = 0.0;  // U_d = sum u phi phi phi  (h^3 delta_h = prod phi)
      for (int c = 0; c < fz.n; ++c) {
        const size_t oz = size_t(fz.idx[c]) * my;
        double s_z = 0.0;
        for (int bb = 0; bb < fy.n; ++bb) {
          const size_t row = (oz + size_t(fy.idx[bb])) * mx;
          double s_y = 0.0;
          for (int q = 0; q < fx.n; ++q) s_y += fx.w[q] * ud[row + size_t(fx.idx[q])];
          s_z += fy.w[bb] * s_y;
        }
        sum += fz.w[c] * s_z;
      }
      Uk[d] = sum;
    }
    U[k] = Uk;
  }
}

__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void
SpreadInterpolate::interpolate_range(const FaceField& u, std::vector<Eigen::Vector3d>& U,
                                     const MarkerStencils* st, const uint32_t* order, size_t p0,
                                     size_t p1) const {
  interpolate_markers<5>(u, U, st, order, p0, p1);
}

// Every marker IB_4 (the aortic run's valve-ring meter, 4,992 samples per step on the coarse
// case): its 4-wide blocks unrolled. A function of its own, so that interpolate_range()
// keeps one fast path (a second one there slows the IB_5 interpolation and spreading).
__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void
SpreadInterpolate::interpolate_range_ib4(const FaceField& u, std::vector<Eigen::Vector3d>& U,
                                         const MarkerStencils* st, const uint32_t* order, size_t p0,
                                         size_t p1) const {
  interpolate_markers<4>(u, U, st, order, p0, p1);
}

__attribute__((target_clones("arch=x86-64-v4", "avx2", "default"))) void
SpreadInterpolate::spread_range(const std::vector<Eigen::Vector3d>& F, FaceField& f,
                                const MarkerStencils* st, const uint32_t* order, size_t m) const {
  for (size_t q = 0; q < m; ++q) {
    if (q + kPrefetchAhead < m) __builtin_prefetch(F[order[q + kPrefetchAhead]].data());
    spread_marker(st[q], F[order[q]], f);
  }
}

void SpreadInterpolate::interpolate_combination(double a, const FaceField& u, double b,
                                                const FaceField& v,
                                                std::vector<Eigen::Vector3d>& U) {
  if (combination_.c[0].size() != u.c[0].size()) combination_.resize(grid_);
  // Formed only where the markers' stencils reach (the box of faces they can read).
  const Reach r = marker_reach();
  for (int d = 0; d < 3 && !r.empty(); ++d) {
    const auto m = grid_.face_dims(d);
    const int x0 = r.lo[0], x1 = std::min(r.hi[0], m[0] - 1), y0 = r.lo[1],
              y1 = std::min(r.hi[1], m[1] - 1), z0 = r.lo[2], z1 = std::min(r.hi[2], m[2] - 1);
    const double* ud = u.c[d].data();
    const double* vd = v.c[d].data();
    double* w = combination_.c[d].data();
    const size_t faces = size_t(z1 - z0 + 1) * size_t(y1 - y0 + 1) * size_t(x1 - x0 + 1);
#pragma omp parallel for schedule(static) if (faces > 65536)
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y) {
        const size_t row = (size_t(z) * size_t(m[1]) + size_t(y)) * size_t(m[0]);
        for (size_t i = row + size_t(x0); i <= row + size_t(x1); ++i) w[i] = a * ud[i] + b * vd[i];
      }
  }
  interpolate(combination_, U);
}

}  // namespace hv::fsi::ib
