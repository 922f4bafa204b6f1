// Reference (rest) configuration and exponential-law stiffness (valvegen-spec.md §3), and the
// generation summary of §7.
//
// For each link with at least one interior endpoint, in the loaded state X*:
//   f* = du T(|Y - X|)                        (design link force, dyn)
//   R  = |Y - X| / (1 + eps)                  (eps = 0.15 circ, 0.54 radial)
//   kappa = f* / (exp(b eps) - 1)             (the exponential law returns f* at length |Y - X|)
// stored at the owner node. Links between two bc nodes get R = kappa = 0.
#pragma once

#include <vector>

#include "valvegen/design_law.h"
#include "valvegen/links.h"
#include "valvegen/valve_mesh.h"

namespace hv::valvegen {

struct ReferenceLaw {
  double strain_circ = 0.15;
  double strain_rad = 0.54;
  double b_circ = 57.456509400487398;
  double b_rad = 22.397200094241359;
};

struct ReferenceConfig {
  // Per owner node (k outer, j inner), 0 where the link does not exist / is bc-bc.
  std::vector<double> R_u, k_u, R_v, k_v;
  ReferenceLaw law;
  ExponentialLaw law_of(const Link& l) const {
    return l.dir == LinkDir::kCirc ? ExponentialLaw{k_u[l.a], R_u[l.a], law.b_circ}
                                   : ExponentialLaw{k_v[l.a], R_v[l.a], law.b_rad};
  }
};

// mesh: bc set of the loaded problem; X: the loaded solution.
ReferenceConfig build_reference(const ValveMesh& mesh, const std::vector<Vec3>& X,
                                const DesignCoefficients& design, const ReferenceLaw& law);

// §7 summary of leaflet 0 (the leaflet from the commissure at theta = 0).
struct DesignSummary {
  double free_edge_loaded_cm = 0, free_edge_rest_cm = 0;
  double radial_height_loaded_cm = 0, radial_height_rest_cm = 0;
};
// Free edge: the N_each circumferential links of row k_max-1 from column j_max-1 (commissure at
// theta = 0) to column N_each - 1. (The MATLAB rest sum takes owners 1..N_each, which shifts one
// link onto leaflet 2; by the pi symmetry the values agree, so the leaflet's own links are used.)
// Radial: the column at the leaflet centre, N_each/2 - 1 (0-based).
DesignSummary summarize(const ValveMesh& mesh, const std::vector<Vec3>& X,
                        const ReferenceConfig& ref, int leaflet = 0);

// Columns of leaflet l's free-edge links, in order from its first commissure: owners.
std::vector<int> free_edge_link_owners(const ValveMesh& mesh, int leaflet);

}  // namespace hv::valvegen
