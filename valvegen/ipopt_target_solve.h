// Design to targets (issue 8): find the decreasing-tension coefficients whose loaded design
// solve (valvegen-spec.md §2-3) gives the asked §7 outputs.
//
// Outer problem, solved with Ipopt (interior point, bounds on the coefficients):
//   minimise   f(c) = 1/2 sum_i ((y_i(c) - y_i*) / tol)^2        over the free coefficients c
//   subject to lo <= c <= hi,   billow(c) <= max_billow           (when asked)
// where y_i are the asked outputs (rest free-edge length, rest radial height or loaded
// geometric height) and each evaluation of y(c) is one loaded solve + reference derivation
// (ipopt_inner_design.h, warm-started from the nearest earlier solution).
// Derivatives: the Jacobian dy/dc by forward differences of the inner evaluation (one warm
// solve per free coefficient, step 1e-4 max(1, |c|), backward at an upper bound); Ipopt gets
// the exact gradient J^T r / tol of that model and the Gauss-Newton Hessian J^T J / tol^2 (the
// curvature of the billow constraint is left out). Every evaluated coefficient set is a real
// valve; the result is the evaluated valve closest to the targets (one meeting every target to
// tol if any, else the least 2-norm of the misfits, a billow-bound violation counted as a
// misfit), and the solve stops as soon as one meets every target to tol.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "valvegen/design_stage.h"
#include "valvegen/design_targets.h"
#include "valvegen/ipopt_inner_design.h"
#include "valvegen/valve_case.h"

namespace hv::valvegen {

// Asked vs achieved for one evaluated coefficient set.
struct TargetPoint {
  std::vector<double> x;      // free coefficients, in DesignTargets::free order
  DesignCoefficients design;  // all coefficients of that valve
  DesignOutputs out;
  std::vector<double> misfit_cm;   // achieved - asked, per equality target (free edge, radial)
  double billow_violation_cm = 0;  // max(0, billow - max_billow)
  double merit_cm = 0;             // max(|misfit|, violation); reached when <= tol
};

struct TargetIteration {
  int iteration = 0;     // Ipopt iteration
  TargetPoint point;     // Ipopt's current iterate
  double seconds = 0;    // since the start of the outer solve
  int inner_solves = 0;  // loaded solves so far
};

struct TargetSolveResult {
  bool reached = false;
  std::string message;              // asked vs achieved (and why not reached)
  TargetPoint best;                 // the closest valve evaluated
  DesignCoefficients coefficients;  // = best.design
  std::vector<TargetIteration> iterations;
  int outer_iterations = 0;
  int inner_solves = 0, cold_solves = 0;
  double seconds = 0;
  std::string ipopt_status;
  DesignResult design;  // loaded state, reference and summary of the closest valve
};

struct TargetSolveOptions {
  double fd_step = 1e-4;  // relative forward-difference step
  int print_level = 0;    // Ipopt's own output (0 = none; our report is via spdlog)
};

// Runs the outer solve from the case's coefficients (clamped into the bounds). Never throws for
// unreachable targets: check `reached` (or call require_reached). Throws hv::ConvergenceError
// when the loaded solve fails at the starting coefficients.
TargetSolveResult design_to_targets(const ValveCase& c, const DesignTargets& t,
                                    const TargetSolveOptions& o = {});

// Throws hv::ConvergenceError(r.message) unless r.reached.
void require_reached(const TargetSolveResult& r);

// Asked / achieved values, coefficients found and solve figures into a manifest summary map
// (keys prefixed target_, lengths in cm).
void add_target_summary(const DesignTargets& t, const TargetSolveResult& r,
                        std::map<std::string, double>& summary);

// After the pipeline wrote <dir>/valve.yaml for the coefficients found: adds the target_* keys
// to its summary (rewritten atomically).
void record_targets_in_manifest(const std::string& dir, const DesignTargets& t,
                                const TargetSolveResult& r);

// Table of the achieved targets, one line per target ("asked ... achieved ... misfit ...").
std::string describe_targets(const DesignTargets& t, const TargetPoint& p);

}  // namespace hv::valvegen
