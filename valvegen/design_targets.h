// Design targets of a valve case: the optional `targets:` block of the case YAML (issue 8).
//
// Instead of hand-tuning the decreasing-tension coefficients (valvegen-spec.md §10), the user
// asks for the §7 outputs and an outer solve (ipopt_target_solve.h) finds the coefficients:
//
//   targets:
//     free_edge_rest_length: 1.5d        # or free_edge_rest_length_cm: 3.75 (not both)
//     radial_rest_height_cm: 1.7         # rest radial height at the leaflet centre
//     loaded_geometric_height_cm: 2.6    # optional, instead of radial_rest_height_cm: arc length
//                                        #   of the centre radial fibre in the loaded state
//     max_loaded_billow_cm: 0.3          # optional inequality: depth of the lowest loaded leaflet
//                                        #   point below the annulus nadir plane z = 0
//     free:                              # coefficients the solve may change, with bounds
//       c_circ_dec: [0.5, 6.0]           #   (absent: c_circ_dec and c_rad_dec in [0.5, 6])
//       c_rad_dec: [0.5, 6.0]
//       c_circ_dec_annulus: [0.5, 6.0]   #   only where asked
//     tolerance_cm: 0.005                # on every |achieved - asked|
//     max_iterations: 30                 # outer (Ipopt) iterations
//
// All lengths are cm; "1.5d" means 1.5 times the annulus diameter d = 2 r.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/params.h"

namespace hv::valvegen {

// The tension coefficients an outer solve may vary (valvegen-spec.md §2.1).
enum class TensionCoefficient { kCircDec = 0, kRadDec = 1, kCircDecAnnulus = 2 };
const char* coefficient_name(TensionCoefficient c);

struct FreeCoefficient {
  TensionCoefficient which = TensionCoefficient::kCircDec;
  double lo = 0.5, hi = 6.0;
};

struct DesignTargets {
  std::optional<double> free_edge_rest_cm;
  std::string free_edge_as_written;  // "1.5d" or "3.75 cm", for messages
  std::optional<double> radial_rest_height_cm;
  std::optional<double> loaded_geometric_height_cm;
  std::optional<double> max_loaded_billow_cm;  // inequality: billow <= this
  std::vector<FreeCoefficient> free;           // order of the outer unknowns
  double tolerance_cm = 0.005;
  int max_iterations = 30;
  double diameter_cm = 2.5;  // d used for "xd" spellings and reports
  std::string file;          // parameter file, for messages

  // Number of equality targets (free edge, radial height, loaded geometric height).
  int n_equalities() const;
};

// Reads the block (calls t.done()); d = annulus diameter in cm. Throws hv::InputError located at
// the offending key: a bad "xd" spelling, both spellings of the free edge, both radial-height
// targets, no target at all, unknown coefficient names, lo >= hi.
DesignTargets read_design_targets(ParamMap& t, double diameter_cm);

// "1.5d" -> 1.5 (also "1.5 d"); nullopt when the text is not <positive number>d.
std::optional<double> parse_multiple_of_d(const std::string& text);

}  // namespace hv::valvegen
