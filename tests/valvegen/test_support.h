// Helpers shared by the valvegen tests: the §10 case table and a loaded design solve.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "valvegen/design_law.h"
#include "valvegen/equilibrium.h"
#include "valvegen/newton_solver.h"
#include "valvegen/valve_mesh.h"

namespace hv::valvegen::testing {

struct PaperCase {
  std::string name;
  double c_circ_dec, c_rad_dec, c_circ_dec_annulus, a_min;  // a_min < 0: no clamp
  double title_free_edge_cm, title_radial_height_cm;
  // The title's free edge as a multiple of the annulus diameter d = 2.5 cm where it gives one
  // (0: none). Both figures are rounded and they need not agree: "3.9 (1.6d)" for the less-bowl
  // variant is 3.9 cm or 4.0 cm.
  double title_free_edge_d;
};

inline void PrintTo(const PaperCase& c, std::ostream* os) { *os << c.name; }

inline const std::vector<PaperCase>& paper_cases() {
  static const std::vector<PaperCase> cases = {
      {"bicuspid_1.1d", 2.0, 1.08, 1.8, 0.1, 2.7, 1.6, 1.08},
      {"bicuspid_1.2d", 2.28, 1.17, 1.8, -1, 3.0, 1.69, 0},
      {"bicuspid_1.3d", 2.5, 1.2, 1.8, 0.1, 3.3, 1.7, 1.32},
      {"bicuspid_1.4d", 2.7, 1.22, 1.8, -1, 3.5, 1.67, 0},
      {"bicuspid_1.5d", 2.8, 1.28, 1.8, 0.1, 3.75, 1.7, 0},
      {"bicuspid_1.57d", 2.9, 1.3, 1.8, -1, 3.9, 1.7, 1.57},
      {"bicuspid_1.7d", 2.94, 1.21, 2.15, 0.1, 4.2, 1.7, 1.68},
      {"bicuspid_1.8d", 2.98, 1.12, 2.5, -1, 4.5, 1.7, 0},
      {"bicuspid_less_bowl", 3.5, 3.0, 1.08, 0.1, 3.9, 1.65, 1.6},
      {"bicuspid_less_height", 3.2, 1.22, 1.8, 0.1, 4.0, 1.4, 1.6},
      {"bicuspid_less_bowl_height", 3.95, 2.5, 1.08, 0.1, 4.0, 1.4, 1.6},
  };
  return cases;
}

inline DesignCoefficients coeffs_of(const PaperCase& c) {
  DesignCoefficients d;
  d.c_circ_dec = c.c_circ_dec;
  d.c_rad_dec = c.c_rad_dec;
  d.c_circ_dec_annulus = c.c_circ_dec_annulus;
  return d;
}

}  // namespace hv::valvegen::testing
