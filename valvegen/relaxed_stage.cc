#include "valvegen/relaxed_stage.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

#include "common/errors.h"
#include "valvegen/equilibrium.h"

namespace hv::valvegen {

RelaxedResult solve_relaxed(const ValveCase& c, DesignResult& d) {
  RelaxedResult r;
  ValveMesh& m = *d.mesh;
  FreeEdgeSettings fs;
  fs.lambda_r = 1.0 + c.reference.strain_rad;
  fs.lambda_c = 1.0;  // extra_stretch_circ is not set in the paper initializer (§4)
  fs.a_min = c.free_edge.a_min_cm;
  fs.max_iterations = c.free_edge.respacing_iterations;
  fs.tol = c.free_edge.respacing_tol;
  r.free_edge = place_free_edge(m, d.ref, fs);
  const auto& fe = r.free_edge;
  spdlog::info(
      "free edge: a = {:.10f} cm (root {:.10f}{}), |F(a)|/L0 = {:.2e}; re-spacing {} after {} its, "
      "spread {:.2e}; uniform strain {:+.4f}%",
      fe.a, fe.a_root, fe.clamped ? ", clamped/lower end" : "", fe.root_residual_rel,
      fe.respacing_converged ? "converged" : "NOT converged", fe.iterations, fe.strain_spread,
      100.0 * fe.mean_strain);

  // §5: m has the free edge Dirichlet now.
  const auto links = build_links(m);
  std::vector<ExponentialLaw> laws;
  laws.reserve(links.size());
  for (const Link& l : links) laws.push_back(d.ref.law_of(l));
  Equilibrium<ExponentialLaw> sys(m, links, std::move(laws), 0.0);
  ContinuationSettings cs;
  cs.p_goal = 0.0;  // p_final
  cs.p_easy = -c.design.p_physical / 10.0;
  cs.goal_first = true;
  cs.max_continuations = c.solver.max_continuations_relaxed;
  spdlog::info("relaxed (zero-pressure) solve: {} unknowns, {}", 3 * m.interior().size(),
               describe_method(c, c.solver.relaxed_method));
  r.report = solve_with_continuation(sys, m.X, cs, newton_settings(c), "relaxed",
                                     make_solver(c, sys, c.solver.relaxed_method));
  if (!r.report.converged)
    throw ConvergenceError(
        fmt::format("relaxed zero-pressure solve did not converge ({}): last residual {:.3e} dyn, "
                    "pressure reached {}",
                    r.report.why, r.report.last_residual,
                    std::isnan(r.report.p_reached)
                        ? std::string("none")
                        : fmt::format("{:.4g} mmHg", r.report.p_reached / 1333.22368)));
  sys.set_pressure(0.0);
  r.residual = residual_norm(sys, m.X);
  spdlog::info("relaxed solve done: {} its, |F| = {:.3e} dyn, {:.2f} s", r.report.iterations,
               r.residual, r.report.seconds);
  m.set_free_edge_bc(false);  // §5 neumann reset (no phantom rows: the array keeps j_max columns)
  return r;
}

}  // namespace hv::valvegen
