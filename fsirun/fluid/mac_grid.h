// Uniform MAC (staggered) grid in a box: pressure at cell centres, velocity component d at
// the centres of the faces normal to e_d. Flat contiguous arrays, x fastest, one per
// component (structure of arrays).
//
// Sizes: cells n[0] x n[1] x n[2]. Component d has n[e] values along every e != d and, along
// d, n[d] + 1 faces on a bounded axis (both boundary faces are DOFs) or n[d] on a periodic
// axis (face 0 is also face n[d]).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace hv::fsi {

// Kind of condition on one box face (faces ordered -x, +x, -y, +y, -z, +z).
enum class FaceKind {
  kPeriodic,  // both faces of the axis
  kVelocity,  // no-slip / prescribed velocity (wall)
  kTraction,  // prescribed normal traction (pressure), zero tangential velocity
  kMixed,     // traction inside opening polygons, wall elsewhere (fsi-spec.md §2.1)
};

inline int face_id(int axis, int side) { return 2 * axis + side; }  // side 0 = lower, 1 = upper

struct MacGrid {
  std::array<int, 3> n{1, 1, 1};      // cells per direction
  std::array<double, 3> lo{0, 0, 0};  // lower corner, cm
  double h = 1.0;                     // uniform spacing, cm
  std::array<bool, 3> periodic{false, false, false};

  std::array<double, 3> hi() const {
    return {lo[0] + n[0] * h, lo[1] + n[1] * h, lo[2] + n[2] * h};
  }
  size_t n_cells() const { return size_t(n[0]) * n[1] * n[2]; }
  size_t cell_index(int i, int j, int k) const { return (size_t(k) * n[1] + j) * n[0] + i; }

  // Array extents of velocity component d.
  std::array<int, 3> face_dims(int d) const {
    std::array<int, 3> m = n;
    if (!periodic[d]) m[d] += 1;
    return m;
  }
  size_t n_faces(int d) const {
    auto m = face_dims(d);
    return size_t(m[0]) * m[1] * m[2];
  }
  size_t face_index(int d, int i, int j, int k) const {
    auto m = face_dims(d);
    return (size_t(k) * m[1] + j) * m[0] + i;
  }
  // Position of the DOF (i,j,k) of component d: the face coordinate along d, cell centres
  // along the other two axes.
  Eigen::Vector3d face_position(int d, int i, int j, int k) const {
    std::array<int, 3> idx{i, j, k};
    Eigen::Vector3d x;
    for (int e = 0; e < 3; ++e) x[e] = lo[e] + h * (idx[e] + (e == d ? 0.0 : 0.5));
    return x;
  }
  Eigen::Vector3d cell_centre(int i, int j, int k) const {
    return {lo[0] + h * (i + 0.5), lo[1] + h * (j + 0.5), lo[2] + h * (k + 0.5)};
  }
};

// Velocity on faces: one flat array per component, sized by MacGrid::n_faces(d).
struct FaceField {
  std::array<std::vector<double>, 3> c;
  // Face planes (z index k, every component) outside [support_z_lo, support_z_hi] hold +0: a
  // promise of whoever writes the field, so that a reader may skip them (the momentum pass
  // does for the IB force, which the IB method spreads into a few planes). Every plane by
  // default; resize() and fill() reset it.
  int support_z_lo = 0, support_z_hi = std::numeric_limits<int>::max();
  void resize(const MacGrid& g) {
    for (int d = 0; d < 3; ++d) c[d].assign(g.n_faces(d), 0.0);
    support_z_lo = 0, support_z_hi = std::numeric_limits<int>::max();
  }
  void fill(double v) {
    for (auto& a : c) std::fill(a.begin(), a.end(), v);
    support_z_lo = 0, support_z_hi = std::numeric_limits<int>::max();
  }
};

// Scalar at cell centres, sized by MacGrid::n_cells().
using CellField = std::vector<double>;

}  // namespace hv::fsi
