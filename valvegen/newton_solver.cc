#include "valvegen/newton_solver.h"

#include <Eigen/SparseLU>
#ifdef HV_HAVE_UMFPACK
#include <Eigen/UmfPackSupport>
#endif
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace hv::valvegen {

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void add_step(const ValveMesh& m, const std::vector<Vec3>& X0, const Eigen::VectorXd& s, double a,
              std::vector<Vec3>& X) {
  X = X0;
  const auto& interior = m.interior();
  for (size_t i = 0; i < interior.size(); ++i) X[interior[i]] += a * s.segment<3>(3 * i);
}
}  // namespace

double residual_norm(const NonlinearSystem& sys, const std::vector<Vec3>& X) {
  Eigen::VectorXd F;
  sys.residual(X, F);
  return F.norm();
}

bool have_umfpack() {
#ifdef HV_HAVE_UMFPACK
  return true;
#else
  return false;
#endif
}

namespace {
template <class LU>
NewtonReport newton_impl(const NonlinearSystem& sys, std::vector<Vec3>& X,
                         const NewtonSettings& st) {
  const double t0 = now_s();
  NewtonReport rep;
  const ValveMesh& m = sys.mesh();
  Eigen::VectorXd F, s;
  SparseMatrix J;
  LU lu;
  bool pattern_done = false;
  sys.residual(X, F);
  double err = F.norm();
  std::vector<Vec3> Xtry;
  int extra = -1;  // -1: not yet converged; else extra iterations taken
  auto finish = [&](bool ok, const std::string& why) {
    rep.converged = ok;
    rep.residual = err;
    rep.why = why;
    rep.seconds = now_s() - t0;
    return rep;
  };
  while (true) {
    if (!std::isfinite(err)) return finish(false, "residual is not finite");
    if (extra < 0 && err < st.tol) extra = 0;
    if (extra >= st.extra_iterations) return finish(true, "");
    if (extra < 0 && rep.iterations >= st.max_iterations)
      return finish(false,
                    "no convergence in " + std::to_string(st.max_iterations) + " iterations");
    sys.jacobian(X, J);
    if (!pattern_done) {
      lu.analyzePattern(J);
      pattern_done = true;
    }
    lu.factorize(J);
    if (lu.info() != Eigen::Success) {
      if (extra >= 0) return finish(true, "");
      return finish(false, "singular Jacobian");
    }
    const Eigen::VectorXd rhs = -F;
    s = lu.solve(rhs);
    double a = 1.0, err_try = std::numeric_limits<double>::infinity();
    Eigen::VectorXd Ftry;
    int h = 0;
    for (; h <= st.max_halvings; ++h, a *= 0.5) {
      add_step(m, X, s, a, Xtry);
      sys.residual(Xtry, Ftry);
      err_try = Ftry.norm();
      if (err_try < err) break;
    }
    if (!(err_try < err)) {
      // After convergence a non-decreasing step is rejected; the previous iterate is the answer.
      if (extra >= 0) return finish(true, "");
      return finish(false,
                    "line search failed after " + std::to_string(st.max_halvings) + " halvings");
    }
    X.swap(Xtry);
    F.swap(Ftry);
    err = err_try;
    ++rep.iterations;
    if (extra >= 0) ++extra;
  }
}

}  // namespace

NewtonReport newton_solve(const NonlinearSystem& sys, std::vector<Vec3>& X,
                          const NewtonSettings& st) {
#ifdef HV_HAVE_UMFPACK
  if (st.linear_solver == "umfpack") return newton_impl<Eigen::UmfPackLU<SparseMatrix>>(sys, X, st);
#endif
  return newton_impl<Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>>>(sys, X, st);
}

ContinuationReport solve_with_continuation(NonlinearSystem& sys, std::vector<Vec3>& X,
                                           const ContinuationSettings& c, const NewtonSettings& st,
                                           const std::string& label,
                                           const FixedPressureSolver& solver) {
  const double t0 = now_s();
  ContinuationReport rep;
  rep.p_reached = std::numeric_limits<double>::quiet_NaN();
  auto attempt = [&](double p, std::vector<Vec3>& Xs) {
    sys.set_pressure(p);
    NewtonReport r = solver ? solver(sys, Xs) : newton_solve(sys, Xs, st);
    ++rep.solves;
    rep.iterations += r.iterations;
    rep.last_residual = r.residual;
    spdlog::info(
        "{}: p = {:.6g} dyn/cm^2 ({:.4g} mmHg): {} after {} its, |F| = {:.3e} dyn, {:.2f} s{}",
        label, p, p / 1333.22368, r.converged ? "converged" : "FAILED", r.iterations, r.residual,
        r.seconds, r.converged ? "" : " (" + r.why + ")");
    return r.converged;
  };
  auto done = [&](bool ok, const std::string& why) {
    rep.converged = ok;
    rep.why = why;
    rep.seconds = now_s() - t0;
    return rep;
  };
  if (c.goal_first) {
    std::vector<Vec3> Xs = X;
    if (attempt(c.p_goal, Xs)) {
      X.swap(Xs);
      rep.p_reached = c.p_goal;
      return done(true, "");
    }
  }
  {
    std::vector<Vec3> Xs = X;
    if (!attempt(c.p_easy, Xs)) return done(false, "solve at the starting pressure failed");
    X.swap(Xs);
    rep.p_reached = c.p_easy;
  }
  double p = c.p_easy, inc = c.p_goal - c.p_easy;
  int reductions = 0;
  while (p != c.p_goal) {
    double p_try = p + inc;
    if ((inc > 0 && p_try > c.p_goal) || (inc < 0 && p_try < c.p_goal)) p_try = c.p_goal;
    std::vector<Vec3> Xs = X;
    if (p_try == p)
      return done(false,
                  fmt::format("pressure continuation stalled at p = {:.6g} dyn/cm^2: the increment "
                              "{:.3g} dyn/cm^2 no longer changes p",
                              p, inc));
    if (attempt(p_try, Xs)) {
      // A step that converges without moving any node made no progress: the increment is below
      // what the tolerance resolves, and the same increment would be repeated without end.
      if (Xs == X)
        return done(false, fmt::format("pressure continuation stalled at p = {:.6g} dyn/cm^2: the "
                                       "increment {:.3g} dyn/cm^2 moves no node",
                                       p, inc));
      X.swap(Xs);
      p = p_try;
      rep.p_reached = p;
    } else {
      if (++reductions > c.max_continuations)
        return done(false, "gave up after " + std::to_string(c.max_continuations) +
                               " pressure-increment reductions");
      inc /= 4.0;
    }
  }
  return done(true, "");
}

}  // namespace hv::valvegen
