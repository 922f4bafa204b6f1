// Spreading f = S F and interpolation U = J u between Lagrangian markers and the staggered
// (MAC) velocity faces (fsi-spec.md §4.2, §4.4):
//     f_d(x_ijk) += sum_k F_k,d delta_h(x_ijk - X_k)                (dyn -> dyn/cm^3)
//     U_k,d       = sum_ijk u_d(x_ijk) delta_h(x_ijk - X_k) h^3
// each component d on its own face positions (face coordinate along d, cell centres along
// the other axes; fsirun/fluid/mac_grid.h), delta_h(x) = prod_e phi(x_e/h)/h^3.
//
// Physical boundaries: kernel weight that lands beyond a box face is folded back by the ghost
// rule of that component and face (FluidInterface::ghost_rule):
//   periodic  index wraps;
//   odd       (Dirichlet) u_ghost = -u_mirror (+ 2 u_boundary for the normal component, whose
//             boundary face is a DOF);
//   even      (normal component on a traction face) u_ghost = +u_mirror.
// Interpolation uses the ghost fill, spreading its transpose, so <J u, F> = <u, S F> h^3
// holds to round-off for any u (boundary DOFs included). One rule per (component, face): on a
// mixed face (openings in a wall) the solver reports the opening's rule for the whole face,
// since the seam (FluidInterface::ghost_rule) has no position argument.
//
// Determinism: prepare() buckets the markers by tile (the z cells grouped into slabs at least
// 5 cells thick, the y and x cells into blocks of kTile) with a stable counting sort, slab
// first (for cache reuse: one tile's markers share a small block of faces). Markers of slabs of one
// parity never touch the same face, so spread() runs the even slabs in parallel, then the odd
// ones; within a slab markers are summed in sorted order. Each face value is thus summed in
// one fixed order: the result is bit-identical for any thread count. Interpolation is one
// independent sum per marker.
//
// prepare() keeps a copy of the positions and kernels in the sorted order; spread() and
// interpolate() make the weights (two 1-D stencils per axis: the cell-centred and the face
// positions) from it a block of kBlock markers at a time, into a per-thread buffer that stays
// in cache, and use them there (stored for all markers, 288 bytes each, they would go
// through memory: 11 MB written and read twice per coarse step). Nothing is allocated after
// the first prepare() for a given marker count and thread count.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "fsirun/fluid/fluid_interface.h"
#include "fsirun/fluid/mac_grid.h"
#include "fsirun/ib/kernels.h"

namespace hv::fsi::ib {

// Ghost rules of every component d, axis e, side (0 lower, 1 upper).
using GhostRules = std::array<std::array<std::array<GhostRule, 2>, 3>, 3>;

// Rules read from a fluid solver (periodic axes report kPeriodic).
GhostRules ghost_rules_of(const FluidInterface& fluid);

class SpreadInterpolate {
 public:
  // Throws std::invalid_argument when a bounded axis has fewer than 4 cells or a rule on a
  // bounded axis is kPeriodic (or a periodic axis has a non-periodic rule).
  SpreadInterpolate(const MacGrid& grid, const GhostRules& rules);

  // Stencils and the bucket order of markers X[0..n) with kernel[k] per marker. Throws
  // std::out_of_range naming the first marker outside the box (a bounded axis) or with a
  // non-finite coordinate.
  void prepare(const std::vector<Eigen::Vector3d>& X, const std::vector<Kernel>& kernel);

  // U = J u at positions X near the prepared ones (the midpoint step's X^{n+1}, a fraction of
  // a cell from X^{n+1/2}), in the marker order of the last prepare() (no tile sort: an
  // interpolation's value does not depend on the order, only its cache reuse does): X's
  // stencils are made a block of markers at a time in a per-thread buffer (in cache) and used
  // there, not stored. The values of prepare(X, kernel) and interpolate(u, U). The prepared
  // stencils stay those of the last prepare(); spread() and interpolate*() keep using them.
  // Throws as prepare() does; a different marker count falls back to prepare().
  void interpolate_at(const std::vector<Eigen::Vector3d>& X, const std::vector<Kernel>& kernel,
                      const FaceField& u, std::vector<Eigen::Vector3d>& U);

  // f += S F for the prepared markers (f must be sized for the grid).
  void spread(const std::vector<Eigen::Vector3d>& F, FaceField& f) const;
  // Zeroes f where the spread() calls since the last clear may have written (the box of faces
  // the markers' stencils reach, folding included; the whole of a periodic axis), for an f
  // that is zero elsewhere: a field only this object spreads into.
  void clear_last_spread(FaceField& f) const;
  // The z planes (face z index, [lo, hi]; lo > hi: none) that the spread() calls since the
  // last clear_last_spread() may have written.
  void last_spread_z_range(int& lo, int& hi) const {
    lo = spread_reach_.lo[2], hi = spread_reach_.hi[2];
  }
  // U = J u for the prepared markers (U resized to the marker count if needed).
  void interpolate(const FaceField& u, std::vector<Eigen::Vector3d>& U) const;
  // U = J (a u + b v): the combination is formed in the box of faces the prepared markers'
  // stencils reach (a workspace field, allocated on the first call), then interpolated once.
  void interpolate_combination(double a, const FaceField& u, double b, const FaceField& v,
                               std::vector<Eigen::Vector3d>& U);

  const MacGrid& grid() const { return grid_; }
  int n_slabs() const { return n_slabs_; }
  size_t n_markers() const { return order_.size(); }

 private:
  // 1-D stencils of one marker: st[e][0] at cell centres, st[e][1] at faces along axis e.
  struct MarkerStencils {
    Stencil1D st[3][2];
  };
  // Folding data of component d along axis e.
  struct AxisRule {
    int m = 0;  // DOFs along the axis
    bool periodic = false;
    bool node = false;  // e == d: DOFs on the faces (boundary faces are DOFs)
    GhostRule lo = GhostRule::kOdd, hi = GhostRule::kOdd;
  };
  // A stencil after folding: up to 2 entries per kernel point.
  struct Folded {
    int n = 0;
    int idx[2 * kMaxStencil];
    double w[2 * kMaxStencil];
  };
  static void fold(const Stencil1D& s, const AxisRule& a, Folded& out);

  void spread_marker(const MarkerStencils& ms, const Eigen::Vector3d& F, FaceField& f) const;
  // Spread the forces of the markers order[q] with the stencils st[q], q < m (AVX2 and
  // x86-64-v4 clones, as the interpolation's).
  void spread_range(const std::vector<Eigen::Vector3d>& F, FaceField& f, const MarkerStencils* st,
                    const uint32_t* order, size_t m) const;
  // Interpolation at the markers order[p] with the stencils st[p], p in [p0, p1).
  void interpolate_range(const FaceField& u, std::vector<Eigen::Vector3d>& U,
                         const MarkerStencils* st, const uint32_t* order, size_t p0,
                         size_t p1) const;
  void interpolate_range_ib4(const FaceField& u, std::vector<Eigen::Vector3d>& U,
                             const MarkerStencils* st, const uint32_t* order, size_t p0,
                             size_t p1) const;  // every marker IB_4
  template <int W>
  void interpolate_markers(const FaceField& u, std::vector<Eigen::Vector3d>& U,
                           const MarkerStencils* st, const uint32_t* order, size_t p0,
                           size_t p1) const;
  void check_inside(const std::vector<Eigen::Vector3d>& X) const;  // throw_outside for the first
  // interpolate() and interpolate_at(): the stencils of marker order_[p] from X[at[p]] and
  // kernel[at[p]], made and used a block at a time.
  void interpolate_blocks(const std::vector<Eigen::Vector3d>& X, const std::vector<Kernel>& kernel,
                          const uint32_t* at, const FaceField& u,
                          std::vector<Eigen::Vector3d>& U) const;
  // Face index ranges [lo[e], hi[e]] along each axis e that the prepared markers' stencils can
  // touch (folding included; the whole axis where it is periodic; hi is clamped to a
  // component's last face by the user); empty() when there are no markers.
  struct Reach {
    int lo[3] = {0, 0, 0};
    int hi[3] = {-1, -1, -1};
    bool empty() const { return hi[0] < lo[0] || hi[1] < lo[1] || hi[2] < lo[2]; }
  };
  Reach marker_reach() const;
  bool inside_box(const Eigen::Vector3d& x) const;  // finite, and within every bounded axis
  // All six stencils W wide and every component's block free of ghost points: spread() and
  // interpolate() take the three blocks unrolled, without the per-component tests.
  template <int W>
  bool interior(const MarkerStencils& ms) const;
  // Every x row of the three IB_5 blocks has 8 faces from its first (8-wide vector rows).
  bool wide_rows(const MarkerStencils& ms) const;
  // kBlock stencils per thread of the coming parallel region (resized where the thread count
  // grew), and this thread's (by omp_get_thread_num(): spread() and the interpolations are not
  // to be called from inside a parallel region of the caller's, where two callers would share
  // one buffer).
  void tile_markers_periodic(const std::vector<Eigen::Vector3d>& X, double inv_h, bool& bad,
                             size_t& first_bad, int& x_lo, int& x_hi, int& y_lo, int& y_hi);
  void sort_by_tile(const std::vector<Eigen::Vector3d>& X, const std::vector<Kernel>& kernel);
  void size_block_buffers() const;
  MarkerStencils* thread_block_buffer() const;
  // The stencils of the markers order[p], p in [p0, p1), into out[p - p0].
  static void stencils_range(const MacGrid& g, const std::vector<Eigen::Vector3d>& X,
                             const std::vector<Kernel>& kernel, const uint32_t* order,
                             MarkerStencils* out, size_t p0, size_t p1);
  [[noreturn]] static void throw_outside(const std::vector<Eigen::Vector3d>& X, size_t k);
  bool all_ib4_ = false;  // every prepared marker IB_4 (interpolate_range_ib4)

  MacGrid grid_;
  AxisRule rule_[3][3];                 // [component d][axis e]
  static constexpr int kSlabWidth = 5;  // z cells per slab (the last takes the rest)
  int n_slabs_ = 1;
  std::vector<int> slab_of_z_;  // cell z index -> slab
  // The prepared markers' x and y cells: min, max.
  int cell_lo_[2] = {0, 0};
  int cell_hi_[2] = {-1, -1};
  mutable Reach spread_reach_;  // where the spread() calls since the last clear_last_spread() wrote
  FaceField combination_;       // interpolate_combination's a u + b v
  std::vector<Eigen::Vector3d> X_sorted_;  // the prepared positions in the sorted order
  std::vector<Kernel> kernel_sorted_;      // and their kernels
  std::vector<uint32_t> identity_;         // 0, 1, ..., n - 1 (stencils_range of the sorted copy)
  mutable std::vector<MarkerStencils> block_stencils_;  // kBlock per thread, made and used in cache
  static constexpr size_t kBlock = 256;  // markers per call of an interpolation clone
  static constexpr int kTile = 4;        // y and x cells per tile
  int n_tiles_y_ = 1, n_tiles_x_ = 1;
  std::vector<uint32_t> order_;       // markers sorted by tile (slab, y tile, x tile)
  std::vector<uint32_t> slab_begin_;  // order_ range of slab s: [slab_begin_[s], slab_begin_[s+1])
  std::vector<uint32_t> tile_count_;  // counting-sort workspace, tiles + 1
  std::vector<uint32_t> tile_of_;     // per marker
};

}  // namespace hv::fsi::ib
