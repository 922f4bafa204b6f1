// Relaxed initial geometry: free-edge placement (valvegen-spec.md §4, as corrected).
//
// For each non-commissure column j with annulus point P_j and radial rest length S_j:
//   y_fe = a sign(sin th_j) sin^2(th_j),   Q_j(a) = (x_j, y_fe, z_j + sqrt((lr S_j)^2 - (y_j -
//   y_fe)^2))
// (|Q_j - P_j| = lr S_j, lr = 1 + strain_rad). The offset a solves the scalar equation
//   F(a) = L_fe(Q(a)) - lc L_fe^0 = 0     (leaflet 0's free-edge length vs its rest length)
// bracketed on [a_lo, 2r] (a_lo = a_min if clamped, else 0); F(a_lo) >= 0 gives a = a_lo; then
// a := max(a, a_min). The targets are then re-spaced along the free-edge polyline until the
// free-edge link strain is uniform (§4.3), and every radial fibre is placed straight toward its
// target at stretch lr (§4.4).
//
// §11 quirks: the leaflet-2 tangent / leaflet-local target index inside the MATLAB re-spacing
// loop is NOT reproduced (each column uses its own target; only leaflet 0 is measured, so the
// result is the same); the radicand is clamped at 0 instead of going complex; the ray
// projection that makes the free-edge length drift from its rest length IS reproduced (physics
// of the reference pipeline: the relaxed free edge carries a small uniform strain).
#pragma once

#include <optional>
#include <vector>

#include "valvegen/reference_config.h"
#include "valvegen/valve_mesh.h"

namespace hv::valvegen {

struct FreeEdgeSettings {
  double lambda_r = 1.54;
  double lambda_c = 1.0;
  std::optional<double> a_min;
  int max_iterations = 2000;
  double tol = 1e-10;
};

struct FreeEdgeReport {
  double a_root = 0.0;             // root of F (or a_lo if F(a_lo) >= 0)
  double a = 0.0;                  // after the clamp
  bool clamped = false;            // the clamp / lower bracket end decided a
  double root_residual_rel = 0.0;  // |F(a_root)| / L_fe^0 (0 when a_root = a_lo by rule)
  double F_at_lo = 0.0;
  int iterations = 0;
  bool respacing_converged = false;
  double strain_spread = 0.0;  // sqrt(sum (e_j - mean)^2) of leaflet 0 after the last iteration
  double mean_strain = 0.0;    // mean free-edge link strain of the final placement (leaflet 0)
  double final_spread = 0.0;   // spread of the final placement (leaflet 0)
  double free_edge_length_cm = 0.0, free_edge_rest_cm = 0.0;
};

// F(a) of §4.2 for the given loaded mesh (annulus and commissure tips from mesh.X).
double free_edge_length_residual(const ValveMesh& mesh, const ReferenceConfig& ref, double lambda_r,
                                 double lambda_c, double a);

// Builds the relaxed initial geometry in mesh.X (annulus and commissure columns kept) and sets
// the free edge Dirichlet. mesh.X must be the loaded solution.
FreeEdgeReport place_free_edge(ValveMesh& mesh, const ReferenceConfig& ref,
                               const FreeEdgeSettings& s);

// Strains of leaflet l's free-edge links in X: |link| / R_u - 1.
std::vector<double> free_edge_strains(const ValveMesh& mesh, const std::vector<Vec3>& X,
                                      const ReferenceConfig& ref, int leaflet);

}  // namespace hv::valvegen
