#include "valvegen/design_stage.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/errors.h"
#include "valvegen/ceres_solver.h"
#include "valvegen/design_law.h"
#include "valvegen/equilibrium.h"

namespace hv::valvegen {

NewtonSettings newton_settings(const ValveCase& c) {
  NewtonSettings s;
  s.tol = c.solver.tol_dyn;
  s.max_iterations = c.solver.max_iterations;
  s.max_halvings = c.solver.max_halvings;
  s.extra_iterations = c.solver.extra_iterations;
  s.linear_solver = have_umfpack() ? c.solver.linear_solver : "sparselu";
  return s;
}

CeresSettings ceres_settings(const ValveCase& c) {
  CeresSettings s = c.solver.ceres;
  s.tol = c.solver.tol_dyn;
  s.max_iterations = c.solver.max_iterations;
  s.extra_iterations = c.solver.extra_iterations;
  s.threads = c.solver.threads;
  return s;
}

FixedPressureSolver make_solver(const ValveCase& c, const NonlinearSystem& sys,
                                const std::string& method) {
  if (method != "ceres") return nullptr;  // Newton
  // Ceres first; where it stops short (seen on the stiff exponential-law relaxed problem) the
  // same solve is redone with Newton from the same starting state, and the log says so.
  const CeresSettings cs = ceres_settings(c);
  const NewtonSettings ns = newton_settings(c);
  auto with_fallback = [cs, ns](auto* typed) -> FixedPressureSolver {
    return [typed, cs, ns](const NonlinearSystem& s, std::vector<Vec3>& X) {
      const std::vector<Vec3> X0 = X;
      NewtonReport r = ceres_solve(*typed, X, cs);
      if (r.converged) return r;
      spdlog::warn("ceres did not converge ({}, |F| = {:.3e} dyn); falling back to Newton", r.why,
                   r.residual);
      X = X0;
      NewtonReport n = newton_solve(s, X, ns);
      n.iterations += r.iterations;
      n.seconds += r.seconds;
      return n;
    };
  };
  if (auto* d = dynamic_cast<const Equilibrium<DecreasingTension>*>(&sys)) return with_fallback(d);
  if (auto* e = dynamic_cast<const Equilibrium<ExponentialLaw>*>(&sys)) return with_fallback(e);
  return nullptr;
}

std::string describe_method(const ValveCase& c, const std::string& method) {
  if (method == "ceres")
    return fmt::format("ceres ({}, {}, {} thread{})", c.solver.ceres.trust_region,
                       c.solver.ceres.linear_solver, c.solver.threads,
                       c.solver.threads == 1 ? "" : "s");
  return "newton (" + newton_settings(c).linear_solver + ")";
}

DesignResult solve_design(const ValveCase& c) {
  DesignResult r;
  r.mesh = std::make_unique<ValveMesh>(c.N, c.n_leaflets, c.skeleton);
  ValveMesh& m = *r.mesh;
  m.build_initial_guess();
  const auto links = build_links(m);
  Equilibrium<DecreasingTension> sys(m, links, design_laws(m, links, c.design), 0.0);
  ContinuationSettings cs;
  cs.p_easy = 0.0;
  cs.p_goal = -c.design.p_physical;
  cs.goal_first = false;
  cs.max_continuations = c.solver.max_continuations;
  spdlog::info("loaded design solve: N = {}, {} unknowns, {}", c.N, 3 * m.interior().size(),
               describe_method(c, c.solver.method));
  r.report = solve_with_continuation(sys, m.X, cs, newton_settings(c), "loaded",
                                     make_solver(c, sys, c.solver.method));
  if (!r.report.converged)
    throw ConvergenceError(fmt::format(
        "loaded design solve did not converge ({}): last residual {:.3e} dyn, pressure reached {} "
        "(goal {:.4g} mmHg)",
        r.report.why, r.report.last_residual,
        std::isnan(r.report.p_reached)
            ? std::string("none")
            : fmt::format("{:.4g} mmHg", r.report.p_reached / 1333.22368),
        cs.p_goal / 1333.22368));
  sys.set_pressure(cs.p_goal);
  r.residual = residual_norm(sys, m.X);
  r.ref = build_reference(m, m.X, c.design, c.reference);
  r.summary = summarize(m, m.X, r.ref, 0);
  for (int l = 0; l < m.n_leaflets(); ++l) r.per_leaflet.push_back(summarize(m, m.X, r.ref, l));
  spdlog::info("loaded solve done: {} solves, {} its, |F| = {:.3e} dyn, {:.2f} s", r.report.solves,
               r.report.iterations, r.residual, r.report.seconds);
  return r;
}

}  // namespace hv::valvegen
