// Mean pressure over a plane slice of the lumen (fsi-spec.md §5.2).
//
// The reference (ParaView) turns the cell data into point data on the lattice of cell
// centres, keeps every hexahedron of that lattice with at least one lumen node, cuts the kept
// set with the whole (infinite) plane and integrates the trilinearly interpolated pressure:
//     p_mean = (1/A) * integral_slice p dA,   A = integral_slice 1 dA.
// Here the plane is sampled on a square 2-D lattice of spacing ds (a fraction of h); a sample
// counts when the cell-centre hexahedron containing it is kept (any of its 8 nodes lumen,
// the reference's rule; "all" is available), its value is the trilinear interpolation of the
// 8 node values, and every sample carries the area ds^2. Both integrals are midpoint sums of
// the same kept region, so a pressure linear in space is averaged exactly (trilinear
// interpolation reproduces it) and the error of the area is O(ds) at the region's edge only.
// The sample set depends only on the lumen mask and the plane, so it is built once and
// reused for every frame (the reference also takes A once, from the first frame).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace hv::metrics {

struct Plane {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

// Uniform cell grid: cell (i,j,k) has centre lo + (i+1/2, j+1/2, k+1/2) * h; x fastest.
struct CellGrid {
  std::array<int, 3> n{0, 0, 0};
  std::array<double, 3> lo{0, 0, 0};
  std::array<double, 3> h{1, 1, 1};
  long cells() const { return long(n[0]) * n[1] * n[2]; }
  long index(int i, int j, int k) const { return (long(k) * n[1] + j) * n[0] + i; }
};

enum class LumenRule { kAny, kAll };

class LumenPlaneSlice {
 public:
  // lumen: one value per cell, > 0.5 inside. ds_fraction: lattice spacing / min(h).
  LumenPlaneSlice(const CellGrid& grid, const std::vector<double>& lumen, const Plane& plane,
                  double ds_fraction = 0.25, LumenRule rule = LumenRule::kAny);

  size_t samples() const { return weights_.size(); }
  double area_cm2() const { return area_cm2_; }
  // Area-weighted mean of a cell field over the slice (same units as the field).
  double mean(const std::vector<double>& cell_field) const;

 private:
  struct Sample {
    long corner;              // index of the (i0, j0, k0) node of the hexahedron
    std::array<double, 3> f;  // fractional position inside it
  };
  CellGrid grid_;
  std::vector<Sample> weights_;
  double area_cm2_ = 0;
};

}  // namespace hv::metrics
