// Idealized aortic root + ascending aorta as a swept tube (own frame: axis +z, the virtual
// basal ring / annulus at z = 0, the valve's reference direction +x).
//
// Centreline by arc length s (cm), s = 0 at the annulus:
//   [s_in, s_b0]  straight along +z: inlet extender (s_in = -inlet_extender), root, the
//                 sinotubular junction (STJ) at s = stj_height, ascending straight part;
//   [s_b0, s_b1]  optional bend of angle beta and radius R_b toward +x (about +y):
//                 c = (R_b (1 - cos phi), 0, s_b0 + R_b sin phi), phi = (s - s_b0)/R_b;
//   [s_b1, s_out] straight: distal ascending aorta, then the outlet extender.
// Cross-section at s: c(s) + r(s, theta) (cos theta N(s) + sin theta e_y), N the in-plane
// normal (e_x before the bend). The radius
//   r = r_root(s) + w_in(s) + b(s) l(theta)
//   r_root = D/2 below the annulus, D_asc/2 from the STJ on, and between them the smooth
//            truncated cone D/2 + (D_asc - D)/2 x^2 (3 - 2x), x = s / stj_height (an
//            anatomical root widens from the basal ring to the STJ by 1.1-1.3x)
//   w_in = W (1 - cos(pi sigma))/2, sigma = (s_in + L_taper - s)/L_taper in [0, 1]
//          (inlet widening, fsi-spec.md §3.3: +W at the box face, 0 at L_taper above it)
//   b    = bulge sin^2(pi s / stj_height) for 0 < s < stj_height (sinus of Valsalva)
//   l    = (1 - cos(n_lobes theta))/2   (zero at the commissures theta = 2 pi k/n_lobes,
//          so the commissure at theta = 0 lies along the valve's reference direction)
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/surface_mesh.h"

namespace hv {
class ParamMap;
}

namespace hv::aortagen {

struct AortaParams {
  double annulus_diameter_cm = 2.5;
  double stj_height_cm = 1.9;
  double ascending_diameter_cm = 2.5;
  int sinus_lobes = 3;               // 0 (no sinus), 2 or 3
  double sinus_bulge_cm = 0.3;       // radial bulge at the sinus centre
  double ascending_length_cm = 0.5;  // straight part from the STJ to the bend
  double bend_angle_deg = 90.0;      // 0: straight vessel
  double bend_radius_cm = 2.0;       // centreline radius of the bend
  double distal_length_cm = 4.0;     // straight part after the bend, before the outlet extender
  double inlet_extender_cm = 3.0;
  double inlet_taper_cm = 1.5;
  double inlet_widening_cm = 0.5;
  double outlet_extender_cm = 1.0;
  double lvot_offset_cm = -0.5;  // LVOT metric plane at this s (below the annulus)
  double spacing_cm = 0.05;      // target edge length
  // Placement in box coordinates: annulus centre, axis (own +z), reference (own +x).
  Eigen::Vector3d centre{0, 0, 0}, axis{0, 0, 1}, reference{1, 0, 0};

  // Reads the mapping `aorta:` (every key optional; units in the names; placement: {centre,
  // axis, reference}). Range errors name file:line:col and key.
  static AortaParams from_params(hv::ParamMap& m);
  // Geometric consistency (bend radius larger than the tube radius in the bend, ...);
  // throws hv::InputError with `label` as the file.
  void validate(const std::string& label) const;
};

struct Plane {
  Eigen::Vector3d origin, normal;
};

struct Aorta {
  TriangleMesh wall;    // open tube: boundary = the two rings
  TriangleMesh capped;  // closed, outward oriented (lumen for inside tests)
  std::vector<Eigen::Vector3d> inlet_ring, outlet_ring;  // in order, box coordinates
  std::vector<double> s_of_row;                          // arc length of each ring of vertices
  int n_theta = 0;                          // vertices per ring (vertex = row * n_theta + j)
  Plane lvot, stj, annulus, inlet, outlet;  // normals along the flow
  double length_cm = 0;                     // centreline length s_out - s_in
};

// Centreline point, unit tangent and in-plane normal at arc length s (own frame).
void centreline(const AortaParams& p, double s, Eigen::Vector3d& c, Eigen::Vector3d& T,
                Eigen::Vector3d& N);
double radius(const AortaParams& p, double s, double theta);

Aorta build_aorta(const AortaParams& p);

}  // namespace hv::aortagen
