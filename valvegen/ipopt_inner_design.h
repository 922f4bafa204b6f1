// Inner evaluation of the design-to-targets solve: for one set of tension coefficients, the
// loaded design solve (valvegen-spec.md §2), the reference lengths (§3) and the §7 outputs.
//
// Each evaluation is warm-started: Newton at the full design pressure p_0, starting from the
// loaded state of the previously evaluated coefficient set nearest to the new one. The loaded
// state depends smoothly on the coefficients, so a nearby solution is inside Newton's basin and a
// solve takes a few iterations instead of a pressure continuation. If the warm start fails the
// evaluation falls back to the pressure continuation from the §1.4 initial guess (exactly what
// solve_design does). Both end at ||F||_2 < tol_dyn, so the outputs mean the same either way.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "valvegen/design_law.h"
#include "valvegen/design_stage.h"
#include "valvegen/links.h"
#include "valvegen/reference_config.h"
#include "valvegen/valve_case.h"
#include "valvegen/valve_mesh.h"

namespace hv::valvegen {

// What the targets are measured on (§7 summary of leaflet 0, plus the loaded billow).
struct DesignOutputs {
  DesignSummary summary;
  // Loaded billow: depth of the lowest loaded leaflet node below the annulus nadir plane z = 0
  // (positive below the plane): -min_n z_n over the loaded state.
  double loaded_billow_cm = 0.0;
};

struct InnerEvaluation {
  bool ok = false;
  bool warm = false;  // converged from a warm start (false: continuation from scratch)
  DesignOutputs out;
  int newton_iterations = 0;
  double residual = 0.0;  // ||F||_2 at p_0, dyn
  double seconds = 0.0;
  std::string why;  // when !ok
};

class InnerDesignSolver {
 public:
  // The case supplies everything but the coefficients varied by the outer solve; it must outlive
  // this object. At most `cache_size` loaded states are kept for warm starts.
  explicit InnerDesignSolver(const ValveCase& c, int cache_size = 32);

  // Loaded solve + reference + outputs for the design coefficients d.
  InnerEvaluation evaluate(const DesignCoefficients& d);

  // A complete DesignResult (as solve_design returns) for d, warm-started like evaluate().
  // Throws hv::ConvergenceError if the loaded solve fails.
  DesignResult design_result(const DesignCoefficients& d);

  int solves() const { return solves_; }
  int cold_solves() const { return cold_solves_; }
  const ValveMesh& mesh() const { return mesh_; }

 private:
  struct Cached {
    double c[3];
    std::vector<Vec3> X;
  };
  // Solves the loaded problem for d into X; returns the evaluation record (out left empty).
  InnerEvaluation solve(const DesignCoefficients& d, std::vector<Vec3>& X,
                        ContinuationReport* cont);
  const Cached* nearest(const DesignCoefficients& d) const;

  const ValveCase& case_;
  ValveMesh mesh_;  // bc set of the loaded problem; mesh_.X = §1.4 initial guess
  std::vector<Link> links_;
  std::deque<Cached> cache_;
  int cache_size_;
  int solves_ = 0, cold_solves_ = 0;
};

DesignOutputs design_outputs(const ValveMesh& mesh, const std::vector<Vec3>& X,
                             const ReferenceConfig& ref);

}  // namespace hv::valvegen
