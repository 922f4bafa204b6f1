// Stage 1-3 of the pipeline (valvegen-spec.md §0): initial guess, loaded design solve with
// pressure continuation, reference lengths/stiffness, §7 summary.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "valvegen/ceres_solver.h"
#include "valvegen/newton_solver.h"
#include "valvegen/reference_config.h"
#include "valvegen/valve_case.h"
#include "valvegen/valve_mesh.h"

namespace hv::valvegen {

struct DesignResult {
  std::unique_ptr<ValveMesh> mesh;  // bc set of the loaded problem; mesh->X = loaded state
  ReferenceConfig ref;
  DesignSummary summary;                   // leaflet 0
  std::vector<DesignSummary> per_leaflet;  // every leaflet (mirror images: equal to round-off)
  ContinuationReport report;
  double residual = 0.0;  // ||F||_2 at p_0, dyn
};

// p_0 = -pressure (the cross-product normal points to the aortic side, §2.2).
// Throws hv::ConvergenceError (last residual, pressure reached) when the solve fails.
DesignResult solve_design(const ValveCase& c);

// A fixed-pressure solver for `method` (ceres | newton: nullptr, the Newton default of
// solve_with_continuation). Ceres falls back to Newton, logged, for a solve it cannot finish.
FixedPressureSolver make_solver(const ValveCase& c, const NonlinearSystem& sys,
                                const std::string& method);
// "ceres (dogleg, ...)" / "newton (sparselu)" for the log.
std::string describe_method(const ValveCase& c, const std::string& method);
NewtonSettings newton_settings(const ValveCase& c);
CeresSettings ceres_settings(const ValveCase& c);

}  // namespace hv::valvegen
