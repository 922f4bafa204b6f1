#include "valvegen/ipopt_inner_design.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "common/errors.h"
#include "valvegen/equilibrium.h"
#include "valvegen/newton_solver.h"

namespace hv::valvegen {

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
void coeffs_of(const DesignCoefficients& d, double c[3]) {
  c[0] = d.c_circ_dec;
  c[1] = d.c_rad_dec;
  c[2] = d.c_circ_dec_annulus;
}
}  // namespace

DesignOutputs design_outputs(const ValveMesh& mesh, const std::vector<Vec3>& X,
                             const ReferenceConfig& ref) {
  DesignOutputs o;
  o.summary = summarize(mesh, X, ref, 0);
  double zmin = std::numeric_limits<double>::infinity();
  for (const Vec3& x : X) zmin = std::min(zmin, x.z());
  o.loaded_billow_cm = 0.0 - zmin;  // (not -0.0 when the nadir node is the lowest)
  return o;
}

InnerDesignSolver::InnerDesignSolver(const ValveCase& c, int cache_size)
    : case_(c), mesh_(c.N, c.n_leaflets, c.skeleton), cache_size_(std::max(1, cache_size)) {
  mesh_.build_initial_guess();
  links_ = build_links(mesh_);
}

const InnerDesignSolver::Cached* InnerDesignSolver::nearest(const DesignCoefficients& d) const {
  double c[3];
  coeffs_of(d, c);
  const Cached* best = nullptr;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const Cached& e : cache_) {
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) d2 += (e.c[i] - c[i]) * (e.c[i] - c[i]);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = &e;
    }
  }
  return best;
}

InnerEvaluation InnerDesignSolver::solve(const DesignCoefficients& d, std::vector<Vec3>& X,
                                         ContinuationReport* cont) {
  const double t0 = now_s();
  InnerEvaluation ev;
  ++solves_;
  const double p_goal = -d.p_physical;
  Equilibrium<DecreasingTension> sys(mesh_, links_, design_laws(mesh_, links_, d), p_goal);
  const NewtonSettings ns = newton_settings(case_);
  const FixedPressureSolver solver = make_solver(case_, sys, case_.solver.method);
  ContinuationReport rep;
  rep.p_reached = std::numeric_limits<double>::quiet_NaN();

  // 1. Warm start at full pressure from the nearest cached loaded state.
  if (const Cached* w = nearest(d)) {
    X = w->X;
    sys.set_pressure(p_goal);
    const NewtonReport r = solver ? solver(sys, X) : newton_solve(sys, X, ns);
    rep.solves = 1;
    rep.iterations = r.iterations;
    rep.last_residual = r.residual;
    if (r.converged) {
      ev.ok = ev.warm = true;
      rep.converged = true;
      rep.p_reached = p_goal;
    } else {
      spdlog::debug("targets: warm start failed ({}), continuation from the initial guess", r.why);
    }
  }
  // 2. Fallback: the loaded solve of solve_design, pressure continuation from the §1.4 guess.
  if (!ev.ok) {
    ++cold_solves_;
    X = mesh_.X;
    ContinuationSettings cs;
    cs.p_easy = 0.0;
    cs.p_goal = p_goal;
    cs.goal_first = false;
    cs.max_continuations = case_.solver.max_continuations;
    const int warm_its = rep.iterations;
    rep = solve_with_continuation(sys, X, cs, ns, "targets loaded", solver);
    rep.iterations += warm_its;
    ev.ok = rep.converged;
    if (!ev.ok)
      ev.why = fmt::format("loaded solve failed ({}), last residual {:.3e} dyn", rep.why,
                           rep.last_residual);
  }
  ev.newton_iterations = rep.iterations;
  sys.set_pressure(p_goal);
  ev.residual = residual_norm(sys, X);
  ev.seconds = now_s() - t0;
  rep.seconds = ev.seconds;
  if (cont) *cont = rep;
  if (ev.ok) {
    Cached e;
    coeffs_of(d, e.c);
    e.X = X;
    cache_.push_back(std::move(e));
    if (int(cache_.size()) > cache_size_) cache_.pop_front();
  }
  return ev;
}

InnerEvaluation InnerDesignSolver::evaluate(const DesignCoefficients& d) {
  std::vector<Vec3> X;
  InnerEvaluation ev = solve(d, X, nullptr);
  if (ev.ok) {
    const ReferenceConfig ref = build_reference(mesh_, X, d, case_.reference);
    ev.out = design_outputs(mesh_, X, ref);
  }
  return ev;
}

DesignResult InnerDesignSolver::design_result(const DesignCoefficients& d) {
  DesignResult r;
  std::vector<Vec3> X;
  const InnerEvaluation ev = solve(d, X, &r.report);
  if (!ev.ok)
    throw ConvergenceError(
        fmt::format("loaded design solve for c_circ_dec = {}, c_rad_dec = {}, "
                    "c_circ_dec_annulus = {}: {}",
                    d.c_circ_dec, d.c_rad_dec, d.c_circ_dec_annulus, ev.why));
  r.mesh = std::make_unique<ValveMesh>(case_.N, case_.n_leaflets, case_.skeleton);
  r.mesh->X = std::move(X);
  r.residual = ev.residual;
  r.ref = build_reference(*r.mesh, r.mesh->X, d, case_.reference);
  r.summary = summarize(*r.mesh, r.mesh->X, r.ref, 0);
  return r;
}

}  // namespace hv::valvegen
