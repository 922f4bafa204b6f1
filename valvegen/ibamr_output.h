// Thickened leaflet structure, meter ring and scaffold in IBAMR's formats (valvegen-spec.md §6).
//
// Leaflets: `layers` copies X_c = X - c ds_e n_hat (c = 0..layers-1, ds_e = thickness/(layers-1),
// n_hat from the pressure stencil, pointing to the aortic side, so copies lie toward the
// ventricle/lumen). Per copy: vertex block k outer / j inner, bc points become targets
// (k_target/layers), exponential springs circ (fn 2: kappa k_u/layers, rest R_u) then radial
// (fn 3: k_v/layers, R_v), skipped between two bc points; a spring of current length L with
// n = floor(L/ds) >= 2 is split into n pieces (n-1 new vertices, rest R/n each, same kappa).
// After copy 0 the commissure bc band is widened twice (rows k >= 1). Copy 0 is followed by the
// meter ring (j_max targets at radius r in z = 0, linear hoop springs k_rel/len/layers).
// Cross-layer linear springs kappa_cross/layers, rest ds_e, between (c, j, k) and (c+1, j, k).
// Scaffold: tight cylinder shell r..r + (n_r-1) ds from z = 0 to z_max(th) = 0.2 +
// (h_total-0.2)|cos th|^3, every point a target, linear springs to the next theta, r, z neighbour.
//
// §11 quirks: the scaffold z spacing 1.75 ds of the MATLAB code is FIXED to ds (the
// z_max_scalar factor only stretched the vertical spacing); N_theta is rounded, not floored,
// to avoid 383 vs 384; the neumann-reset growth of is_bc to 3 N_each rows is not reproduced.
#pragma once

#include <vector>

#include "common/structure_io.h"
#include "valvegen/reference_config.h"
#include "valvegen/valve_case.h"
#include "valvegen/valve_mesh.h"

namespace hv::valvegen {

struct OutputCounts {
  long leaflet_vertices = 0;  // total in <name>.vertex
  std::vector<long> layer_offset;
  std::vector<long> split_vertices;  // per layer
  long ring_offset = 0, ring_count = 0;
  long split_links = 0;
  long scaffold_vertices = 0;
  int scaffold_layers = 0;
};

struct ValveStructures {
  Structure leaflets;
  Structure scaffold;
  OutputCounts counts;
  // Per grid point of each layer (layer-major, then node id): mean stretch / tension (dyn) of its
  // circumferential and radial links, for the .vtp.
  std::vector<double> stretch_circ, stretch_rad, tension_circ, tension_rad;
};

// mesh: relaxed positions, bc = annulus + commissure columns (free edge free).
ValveStructures build_structures(const ValveCase& c, const ValveMesh& mesh,
                                 const ReferenceConfig& ref);

// Applies x -> R x + t to every vertex of both structures.
void place(ValveStructures& s, const Placement& p);

}  // namespace hv::valvegen
