// Stages 4-6 (valvegen-spec.md §4-5): free-edge placement, zero-pressure equilibrium with the
// exponential reference law (annulus, commissure columns and free edge Dirichlet), then the
// free edge is set free again (Neumann) for output, without a further solve.
#pragma once

#include "valvegen/design_stage.h"
#include "valvegen/free_edge.h"

namespace hv::valvegen {

struct RelaxedResult {
  FreeEdgeReport free_edge;
  ContinuationReport report;
  double residual = 0.0;  // ||F||_2 at p = 0 with the free edge fixed, dyn
};

// d.mesh->X: loaded state in, relaxed state out; d.mesh's bc set ends as annulus + commissures.
// Throws hv::ConvergenceError when the relaxed solve fails.
RelaxedResult solve_relaxed(const ValveCase& c, DesignResult& d);

}  // namespace hv::valvegen
