// Tension coefficient fields of the loaded design problem (valvegen-spec.md §2.1).
//   tension_base = p_physical / pressure_tension_ratio       (dyn per unit parameter length)
//   alpha = alpha_rel tension_base (circ), beta = beta_rel tension_base (radial)
//   c_rad(k) = dec_base c_rad_dec
//   c_circ(k) = dec_base [(1 - w) c_circ_dec_annulus + w c_circ_dec], w = k/(k_max - 1)
// A link uses the coefficients of its owner node (§1.1).
#pragma once

#include <vector>

#include "valvegen/links.h"
#include "valvegen/valve_mesh.h"

namespace hv::valvegen {

struct DesignCoefficients {
  double p_physical = 60.0 * 1333.22368;  // dyn/cm^2, the design pressure magnitude
  double pressure_tension_ratio = 0.00477;
  double alpha_rel = 1.6;
  double beta_rel = 0.055;
  double dec_base = 20.0;
  double c_circ_dec = 2.9;
  double c_rad_dec = 1.3;
  double c_circ_dec_annulus = 1.8;
  double tension_base() const { return p_physical / pressure_tension_ratio; }
};

DecreasingTension design_law_of(const ValveMesh& mesh, const Link& link,
                                const DesignCoefficients& c);
std::vector<DecreasingTension> design_laws(const ValveMesh& mesh, const std::vector<Link>& links,
                                           const DesignCoefficients& c);

}  // namespace hv::valvegen
