// The vessel of the aortic case: surface, openings on box faces, the inside/outside mask for
// the damping outside the vessel, and (optionally) layered wall target points.
//
// (a) Mask: the reference's flood fill (fsi-spec.md §2.5 (3)). A node lattice x_lo + i dx
//     (N_d = int((hi - lo)/dx) + 1 nodes per axis, linear index i + j N_x + k N_x N_y);
//     every lattice cell containing a surface point is marked with its 8 corner nodes (the
//     2x2x2 block); a 26-connected flood fill from the outlet ring's centroid fills the
//     unmarked nodes it reaches (the lumen); the rest is "outside". A position X is
//     outside if the node floor((X - lo)/dx) is. The reference marks the surface VERTICES
//     (0.25 mm apart on a 0.5 mm lattice); here every triangle is sampled at <= dx/2 so a
//     coarse user mesh cannot leave holes in the marked shell.
// (b) Openings: a ring whose points share one coordinate (within 1e-2 cm) lying within one
//     grid spacing of a box face becomes a polygon on that face, in the face's tangential
//     coordinates in increasing axis order ((y, z) on x faces, (x, y) on z faces), as the
//     fluid solver's hv::fsi::Opening expects.
// (c) Wall targets: the surface vertices plus layers offset outward along the area-weighted
//     vertex normals, every point a target (kappa, eta) — the reference's wall model.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/surface_mesh.h"
#include "common/vessel_manifest.h"
#include "fsirun/fluid/mac_grid.h"

namespace hv {
class ParamMap;
struct Structure;
}  // namespace hv

namespace hv::fsi::aortic {

using Eigen::Vector3d;

// The `vessel:` section of a run file.
struct VesselParams {
  std::string manifest;               // path to vessel.yaml (resolved against the run file)
  std::string manifest_key;           // "file:line:col: vessel.manifest", for messages
  std::string mask = "side_of_mesh";  // flood_fill | side_of_mesh (CGAL, capped surface) | none;
                                      // default side_of_mesh with wall: damping, flood_fill (the
                                      // reference's) with wall: targets
  bool damp_outside = true;
  std::string wall = "damping";  // damping (mask only) | targets (+ layered targets)
  // Damping outside the vessel, in units of the reference's kappa0 = 0.25 rho/dt. With the
  // pressure-consistent damping (fsirun/fluid/viscous.h) a steady damped region obeys Darcy's
  // kappa u = -grad p, so the outside mask is a wall whose leak falls like 1/kappa. Default:
  // 1 (the reference) with wall: targets, 1000 with wall: damping (the mask is the wall).
  double outside_kappa_factor = 1.0;
  int target_layers = 3;
  double target_layer_spacing_cm = 0.025;
  double target_kappa = 116459.09;  // dyn/cm per point (2 x 58229.54577, fsi-spec §3.3)
  double target_eta = 0.0;
  static VesselParams from_params(hv::ParamMap& m);
};

struct RingOpening {
  int axis = 0, side = 1;                      // box face
  double offset_cm = 0;                        // ring coordinate minus the face coordinate
  std::vector<std::array<double, 2>> polygon;  // tangential coordinates, increasing axis order
  Vector3d centroid = Vector3d::Zero();
  double area_cm2 = 0;
  bool contains(double a, double b) const;
};
// Throws hv::InputError (label names the ring file) if the ring is not on a box face.
RingOpening ring_opening(const std::vector<Vector3d>& ring, const MacGrid& g,
                         const std::string& label);

struct LatticeMask {
  std::array<int, 3> n{0, 0, 0};  // nodes per axis
  std::array<double, 3> lo{0, 0, 0};
  double dx = 1;
  std::vector<uint8_t> outside;  // 1 outside the vessel, 0 lumen or wall shell... see below
  std::vector<uint8_t> marked;   // the surface shell (outside == 0 there only if reached)
  // How a position finds its node: false, the node floor((x - lo)/dx) (the reference's flood
  // fill, whose 2x2x2 marking is built for that lookup); true, the nearest node
  // round((x - lo)/dx) (the side-of-mesh mask, whose nodes include every face DOF and cell
  // centre, so each position gets the side of the surface it lies on itself).
  bool nearest = false;
  size_t index(int i, int j, int k) const {
    return size_t(i) + size_t(n[0]) * (size_t(j) + size_t(n[1]) * k);
  }
  // 1 where the position's node is outside; positions off the lattice count as outside (the
  // reference gives such DOFs mask 0 only beyond the linear index range).
  bool outside_at(const Vector3d& x) const;
  long count_outside() const;
};

// The flood-fill mask on the grid's lattice (dx = h, lo = the box corner).
LatticeMask flood_fill_mask(const TriangleMesh& wall_cm, const Vector3d& seed, const MacGrid& g);

// Cell-centred lumen flag (1 inside, 0 outside) for the "lumen" output field.
std::vector<uint8_t> lumen_cells(const LatticeMask& m, const MacGrid& g);

// Layered wall targets (model (c)); the structure is named `name`.
hv::Structure wall_targets(const TriangleMesh& wall_cm, const VesselParams& p,
                           const std::string& name);

// Everything the run needs, loaded and checked against the grid.
struct Vessel {
  VesselManifest manifest;
  TriangleMesh wall;  // cm, box coordinates
  std::vector<Vector3d> inlet_ring, outlet_ring;
  RingOpening inlet, outlet;
  LatticeMask mask;         // empty (n = 0) when mask: none
  double mask_seconds = 0;  // wall time of the mask construction
};
Vessel load_vessel(const VesselParams& p, const MacGrid& g);

}  // namespace hv::fsi::aortic
