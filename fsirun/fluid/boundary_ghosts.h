// Ghost-padded copies of the face velocity (kGhost layers on every side), filled from the box
// conditions so the convection and viscous stencils need no boundary branches
// (fsi-spec.md §4.3):
//   periodic axis                     wrap
//   normal component, wall (u_n = g)  odd about the boundary DOF:  u_{-m} = 2 g - u_{m}
//   normal component, traction        even (zero normal derivative, = div-free ghost cell):
//                                      u_{-m} = u_{m}
//   tangential component (all faces)  odd about the face:  u_{-1/2-m} = -u_{1/2+m}  (u_t = 0)
// Axes are filled in order x, y, z, each over the already padded range of the earlier axes,
// so edge and corner ghosts are consistent.
#pragma once

#include <array>
#include <vector>

#include "fsirun/fluid/boundary_conditions.h"
#include "fsirun/fluid/fluid_interface.h"
#include "fsirun/fluid/mac_grid.h"

namespace hv::fsi {

inline constexpr int kGhost = 2;

struct PaddedComponent {
  std::array<int, 3> m{};  // unpadded extents (MacGrid::face_dims)
  std::array<int, 3> p{};  // padded extents m + 2 kGhost
  std::vector<double> v;
  long sy() const { return p[0]; }
  long sz() const { return long(p[0]) * p[1]; }
  // Flat index of the unpadded (i, j, k); valid for -kGhost <= i < m + kGhost.
  long at(int i, int j, int k) const {
    return (long(k + kGhost) * p[1] + (j + kGhost)) * p[0] + (i + kGhost);
  }
};

struct PaddedField {
  std::array<PaddedComponent, 3> c;
  void resize(const MacGrid& g);
};

// Ghost rule of component d beyond face (axis, side) at the boundary line whose tangential
// cell indices are (a, b) (clamped into range), for mixed faces: kEven inside an opening.
GhostRule ghost_rule_at(const MacGrid& g, const BoxBoundary& bc, int d, int axis, int side, int a,
                        int b);

// Copies u into the interior of pad and fills all ghosts, line by line (the reference form;
// GhostFill below gives the same values faster).
void fill_ghosts(const MacGrid& g, const BoxBoundary& bc, const FaceField& u, PaddedField& pad);

// The same fill with the ghost rule of every boundary line tabulated once (the rules depend on
// the face kinds and the openings' cells, not on the opening pressures), and the ghost layers
// filled row by row: the same values as fill_ghosts() (the ghost rows of an axis are read only
// from interior rows, so the order within an axis does not matter; the axes keep their order).
class GhostFill {
 public:
  GhostFill(const MacGrid& g, const BoxBoundary& bc);
  // The normal velocities of velocity faces are read from bc at each call.
  // copy_interior = false when pad's interior already holds u (only the ghosts are filled).
  void fill(const BoxBoundary& bc, const FaceField& u, PaddedField& pad, bool copy_interior) const;
  // fill()'s pieces, for a caller that writes pad's interior itself plane by plane
  // (NavierStokes::project): fill_plane(d, k) once the rows of plane k of component d are in
  // pad (the x ghosts of its rows, then its y ghost rows), fill_z(d) once all planes are (the
  // z ghost planes). fill() is these in this order, so they give its values.
  void fill_plane(const BoxBoundary& bc, int d, int k, PaddedField& pad) const;
  void fill_z(const BoxBoundary& bc, int d, PaddedField& pad) const;
  // The normal velocities the ghosts depend on (per face id; 0 where not a velocity face).
  static std::array<double, 6> wall_velocities(const BoxBoundary& bc);

 private:
  MacGrid g_;
  // even_[d][side]: for the normal component d along axis d, 1 where the ghost line (i1, i2)
  // is the mirror (kEven), 0 where it is odd about the boundary DOF; i1 fastest, over the
  // ranges fill_ghosts() uses (earlier axes padded, later ones interior).
  std::array<std::array<std::vector<unsigned char>, 2>, 3> even_;
  std::array<int, 3> lo1_{}, n1_{}, lo2_{}, n2_{};  // per axis: first index and count of i1, i2
  void fill_rows(const BoxBoundary& bc, int d, int axis, int o, PaddedField& pad) const;
};

}  // namespace hv::fsi
