// Box boundary conditions of the fluid solver, one per face (faces ordered -x, +x, -y, +y,
// -z, +z; face_id(axis, side)), fsi-spec.md §2.1 / §4.3.
//
//   kPeriodic  both faces of an axis.
//   kVelocity  u_n = g (prescribed normal velocity, 0 = no penetration), u_t = 0.
//   kTraction  normal traction -p = -p_b (the pressure is Dirichlet p = p_b at the face), u_t = 0.
//              The boundary normal-velocity DOF is an unknown of the projection.
//   kMixed     traction inside opening polygons (each with its own p_b, settable every step),
//              wall (u_n = 0) elsewhere; u_t = 0 on the whole face.
//
// Opening membership is decided once per boundary cell by the even-odd test
// (hv::point_in_polygon_2d) on the cell centre's coordinates along the face's two tangential
// axes, in increasing axis order: (y, z) on x faces, (x, z) on y faces, (x, y) on z faces.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "fsirun/fluid/mac_grid.h"

namespace hv::fsi {

struct Opening {
  std::string name;
  std::vector<std::array<double, 2>> polygon;  // tangential coordinates (cm), see above
  double pressure = 0.0;                       // p_b, dyn/cm^2
};

struct FaceCondition {
  FaceKind kind = FaceKind::kVelocity;
  double normal_velocity = 0.0;   // kVelocity: g (cm/s, along +e_axis)
  double pressure = 0.0;          // kTraction: p_b (dyn/cm^2)
  std::vector<Opening> openings;  // kMixed
};

// The two tangential axes of a face normal to `axis`, in increasing order.
inline std::array<int, 2> tangential_axes(int axis) {
  return axis == 0   ? std::array<int, 2>{1, 2}
         : axis == 1 ? std::array<int, 2>{0, 2}
                     : std::array<int, 2>{0, 1};
}

class BoxBoundary {
 public:
  BoxBoundary() = default;
  // Validates periodic pairing and builds the opening map of mixed faces. Throws
  // std::invalid_argument on an inconsistent set (periodic on one side only, a mixed face
  // with no boundary cell in any opening).
  BoxBoundary(const MacGrid& g, std::array<FaceCondition, 6> faces);

  const FaceCondition& face(int f) const { return faces_[f]; }
  FaceKind kind(int f) const { return faces_[f].kind; }
  // Settable every step (the aortic case sets P_LV and P_Ao).
  void set_face_pressure(int f, double p) { faces_[f].pressure = p; }
  void set_opening_pressure(int f, int opening, double p) {
    faces_[f].openings.at(opening).pressure = p;
  }
  void set_normal_velocity(int f, double g) { faces_[f].normal_velocity = g; }

  // Per boundary cell of face f: -1 wall, otherwise the opening index (kMixed faces), or 0 for
  // a whole-face traction face; -1 everywhere on velocity faces. Indexed by
  // (t1 index) + n[t0]... i.e. a + n[ta[0]] * b with a, b the cell indices along the two
  // tangential axes.
  const std::vector<int>& cell_class(int f) const { return cell_class_[f]; }
  // True where the pressure is Dirichlet at this boundary cell (traction face or opening).
  bool pressure_dirichlet(int f, int a, int b) const {
    return cell_class_[f].empty() ? false : cell_class_[f][a + stride_[f] * b] >= 0;
  }
  // p_b at the boundary cell (only meaningful where pressure_dirichlet).
  double boundary_pressure(int f, int a, int b) const {
    const int c = cell_class_[f][a + stride_[f] * b];
    return faces_[f].kind == FaceKind::kMixed ? faces_[f].openings[c].pressure : faces_[f].pressure;
  }
  int stride(int f) const { return stride_[f]; }
  // Number of boundary cells of face f inside opening o.
  int opening_cells(int f, int o) const;
  bool any_dirichlet() const;

 private:
  std::array<FaceCondition, 6> faces_{};
  std::array<std::vector<int>, 6> cell_class_{};
  std::array<int, 6> stride_{};
};

}  // namespace hv::fsi
