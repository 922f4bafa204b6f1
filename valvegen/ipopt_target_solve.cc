#include "valvegen/ipopt_target_solve.h"

#include "common/errors.h"
#include "common/manifest.h"

// Ipopt's headers need HAVE_CSTDDEF (pkg-config's cflags); set it here so this file also
// compiles where hv_valvegen does not carry PkgConfig::IPOPT's compile flags.
#ifndef HAVE_CSTDDEF
#define HAVE_CSTDDEF
#endif
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>
#include <filesystem>
#include <limits>
#include <map>

namespace hv::valvegen {

namespace {

using Ipopt::Index;
using Ipopt::Number;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double& coefficient(DesignCoefficients& d, TensionCoefficient c) {
  switch (c) {
    case TensionCoefficient::kCircDec:
      return d.c_circ_dec;
    case TensionCoefficient::kRadDec:
      return d.c_rad_dec;
    case TensionCoefficient::kCircDecAnnulus:
      return d.c_circ_dec_annulus;
  }
  return d.c_circ_dec;
}

// Achieved value of each equality target, in the order free edge, radial rest, loaded height.
std::vector<double> achieved(const DesignTargets& t, const DesignOutputs& o) {
  std::vector<double> y;
  if (t.free_edge_rest_cm) y.push_back(o.summary.free_edge_rest_cm);
  if (t.radial_rest_height_cm) y.push_back(o.summary.radial_height_rest_cm);
  if (t.loaded_geometric_height_cm) y.push_back(o.summary.radial_height_loaded_cm);
  return y;
}
std::vector<double> asked(const DesignTargets& t) {
  std::vector<double> y;
  if (t.free_edge_rest_cm) y.push_back(*t.free_edge_rest_cm);
  if (t.radial_rest_height_cm) y.push_back(*t.radial_rest_height_cm);
  if (t.loaded_geometric_height_cm) y.push_back(*t.loaded_geometric_height_cm);
  return y;
}

// The outer NLP. Evaluations are cached by coefficient vector, so Ipopt's repeated calls at one
// point (f, g, gradient, Jacobian, Hessian) cost one loaded solve plus n forward differences.
class TargetNlp final : public Ipopt::TNLP {
 public:
  TargetNlp(const ValveCase& c, const DesignTargets& t, const TargetSolveOptions& o,
            InnerDesignSolver& inner)
      : case_(c), t_(t), o_(o), inner_(inner), asked_(asked(t)), t0_(now_s()) {
    const int n = int(t_.free.size());
    x0_.resize(n);
    DesignCoefficients d = case_.design;
    for (int i = 0; i < n; ++i) {
      const auto& f = t_.free[i];
      x0_[i] = std::clamp(coefficient(d, f.which), f.lo, f.hi);
    }
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& style) override {
    n = Index(t_.free.size());
    m = t_.max_loaded_billow_cm ? 1 : 0;
    nnz_jac_g = m * n;
    nnz_h_lag = n * (n + 1) / 2;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = t_.free[i].lo;
      x_u[i] = t_.free[i].hi;
    }
    if (m == 1) {
      g_l[0] = -1e19;  // Ipopt's -infinity
      g_u[0] = *t_.max_loaded_billow_cm;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Index i = 0; i < n; ++i) x[i] = x0_[i];
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    const Eval* e = point(n, x);
    if (!e) return false;
    f = 0.0;
    for (double r : e->r) f += 0.5 * r * r;
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    const Eval* e = point(n, x);
    if (!e || !jacobian(n, x)) return false;
    for (Index j = 0; j < n; ++j) {
      g[j] = 0.0;
      for (size_t i = 0; i < e->r.size(); ++i) g[j] += e->J[i][j] * e->r[i];
    }
    current_ = e;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const Eval* e = point(n, x);
    if (!e) return false;
    if (m == 1) g[0] = e->p.out.loaded_billow_cm;
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      for (Index j = 0; j < n * m; ++j) {
        iRow[j] = 0;
        jCol[j] = j;
      }
      return true;
    }
    if (m == 0) return true;
    const Eval* e = point(n, x);
    if (!e || !jacobian(n, x)) return false;
    for (Index j = 0; j < n; ++j) values[j] = e->dbillow[j];
    return true;
  }

  // Gauss-Newton Hessian of the Lagrangian: obj_factor J^T J (constraint curvature omitted).
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    if (!values) {
      Index k = 0;
      for (Index i = 0; i < n; ++i)
        for (Index j = 0; j <= i; ++j, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      return true;
    }
    const Eval* e = point(n, x);
    if (!e || !jacobian(n, x)) return false;
    Index k = 0;
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j <= i; ++j, ++k) {
        double h = 0.0;
        for (size_t r = 0; r < e->r.size(); ++r) h += e->J[r][i] * e->J[r][j];
        values[k] = obj_factor * h;
      }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj, Number inf_pr, Number,
                             Number, Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (current_) {
      TargetIteration it;
      it.iteration = iter;
      it.point = current_->p;
      it.seconds = now_s() - t0_;
      it.inner_solves = inner_.solves();
      log_.push_back(it);
      std::string cs;
      for (size_t i = 0; i < t_.free.size(); ++i)
        cs += fmt::format("{} {:.6f}  ", coefficient_name(t_.free[i].which), it.point.x[i]);
      std::string ys;
      const auto y = achieved(t_, it.point.out);
      for (size_t i = 0; i < y.size(); ++i) ys += fmt::format("{:.5f}/{:.5f}  ", y[i], asked_[i]);
      spdlog::info(
          "targets it {:2d}: {}| achieved/asked cm {}| billow {:.4f} cm | max misfit {:.2e} cm | "
          "f {:.3e} inf_pr {:.1e} | {} loaded solves, {:.2f} s",
          iter, cs, ys, it.point.out.loaded_billow_cm, it.point.merit_cm, obj, inf_pr,
          it.inner_solves, it.seconds);
    }
    // Stop as soon as some evaluated valve meets every target: it is the answer.
    return !(best_ && best_->p.merit_cm <= t_.tolerance_cm);
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {}

  const TargetPoint* best() const { return best_ ? &best_->p : nullptr; }
  const std::vector<TargetIteration>& log() const { return log_; }
  int iterations() const { return iterations_; }
  double started() const { return t0_; }
  const std::string& first_failure() const { return first_failure_; }

 private:
  struct Eval {
    bool ok = false;
    TargetPoint p;
    std::vector<double> r;  // scaled misfits (y - y*) / tol
    bool have_J = false;
    std::vector<std::vector<double>> J;  // d r_i / d x_j
    std::vector<double> dbillow;         // d billow / d x_j
  };

  const Eval* point(Index n, const Number* x) {
    std::vector<double> key(x, x + n);
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      it = cache_.emplace(key, evaluate(key)).first;
      const Eval& e = it->second;
      if (e.ok && (!best_ || closer(e, *best_))) best_ = &e;
    }
    return it->second.ok ? &it->second : nullptr;
  }

  // Closest valve: one that meets every target to tol beats one that does not; otherwise (and
  // between two that do) the smaller 2-norm of the misfits, the quantity Ipopt minimises (the
  // billow violation counted as one more misfit).
  bool closer(const Eval& a, const Eval& b) const {
    const bool ma = a.p.merit_cm <= t_.tolerance_cm, mb = b.p.merit_cm <= t_.tolerance_cm;
    if (ma != mb) return ma;
    return l2(a) < l2(b);
  }
  static double l2(const Eval& e) {
    double s = e.p.billow_violation_cm * e.p.billow_violation_cm;
    for (double m : e.p.misfit_cm) s += m * m;
    return s;
  }

  Eval evaluate(const std::vector<double>& x) {
    Eval e;
    e.p.x = x;
    e.p.design = case_.design;
    for (size_t i = 0; i < x.size(); ++i) coefficient(e.p.design, t_.free[i].which) = x[i];
    const InnerEvaluation ev = inner_.evaluate(e.p.design);
    spdlog::debug("targets eval c = ({:.8f}, {:.8f}, {:.8f}): {} {} its, {:.3f} s",
                  e.p.design.c_circ_dec, e.p.design.c_rad_dec, e.p.design.c_circ_dec_annulus,
                  ev.ok ? (ev.warm ? "warm" : "cold") : "FAILED", ev.newton_iterations, ev.seconds);
    if (!ev.ok) {
      if (first_failure_.empty())
        first_failure_ = fmt::format("c_circ_dec = {}, c_rad_dec = {}, c_circ_dec_annulus = {}: {}",
                                     e.p.design.c_circ_dec, e.p.design.c_rad_dec,
                                     e.p.design.c_circ_dec_annulus, ev.why);
      return e;
    }
    e.ok = true;
    e.p.out = ev.out;
    const auto y = achieved(t_, ev.out);
    e.p.merit_cm = 0.0;
    for (size_t i = 0; i < y.size(); ++i) {
      e.p.misfit_cm.push_back(y[i] - asked_[i]);
      e.r.push_back((y[i] - asked_[i]) / t_.tolerance_cm);
      e.p.merit_cm = std::max(e.p.merit_cm, std::abs(y[i] - asked_[i]));
    }
    if (t_.max_loaded_billow_cm)
      e.p.billow_violation_cm = std::max(0.0, ev.out.loaded_billow_cm - *t_.max_loaded_billow_cm);
    e.p.merit_cm = std::max(e.p.merit_cm, e.p.billow_violation_cm);
    return e;
  }

  // Forward differences of the scaled misfits and the billow at x (cached in the point).
  bool jacobian(Index n, const Number* x) {
    std::vector<double> key(x, x + n);
    Eval& e = cache_.at(key);
    if (e.have_J) return true;
    const size_t ny = e.r.size();
    e.J.assign(ny, std::vector<double>(n, 0.0));
    e.dbillow.assign(n, 0.0);
    for (Index j = 0; j < n; ++j) {
      double h = o_.fd_step * std::max(1.0, std::abs(x[j]));
      if (x[j] + h > t_.free[j].hi) h = -h;
      std::vector<double> xs = key;
      xs[j] += h;
      const Eval* s = point(n, xs.data());
      if (!s) {  // the other side
        h = -h;
        xs[j] = key[j] + h;
        s = point(n, xs.data());
        if (!s) return false;
      }
      for (size_t i = 0; i < ny; ++i) e.J[i][j] = (s->r[i] - e.r[i]) / h;
      e.dbillow[j] = (s->p.out.loaded_billow_cm - e.p.out.loaded_billow_cm) / h;
    }
    e.have_J = true;
    return true;
  }

  const ValveCase& case_;
  const DesignTargets& t_;
  const TargetSolveOptions& o_;
  InnerDesignSolver& inner_;
  std::vector<double> asked_;
  std::vector<double> x0_;
  std::map<std::vector<double>, Eval> cache_;  // node-based: pointers stay valid
  const Eval* best_ = nullptr;
  const Eval* current_ = nullptr;
  std::vector<TargetIteration> log_;
  int iterations_ = 0;
  double t0_;
  std::string first_failure_;
};

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop (targets met)";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected (a loaded solve failed)";
    default:
      return fmt::format("Ipopt status {}", int(s));
  }
}

std::string cm_and_d(double v, double d) { return fmt::format("{:.4f} cm ({:.4f}d)", v, v / d); }

}  // namespace

std::string describe_targets(const DesignTargets& t, const TargetPoint& p) {
  std::string s;
  const auto& o = p.out.summary;
  auto line = [&](const std::string& what, double a, double y) {
    s += fmt::format("  {:<28} asked {:<22} achieved {:<22} misfit {:+.4f} cm\n", what,
                     cm_and_d(a, t.diameter_cm), cm_and_d(y, t.diameter_cm), y - a);
  };
  if (t.free_edge_rest_cm) line("free-edge rest length", *t.free_edge_rest_cm, o.free_edge_rest_cm);
  if (t.radial_rest_height_cm)
    line("radial rest height", *t.radial_rest_height_cm, o.radial_height_rest_cm);
  if (t.loaded_geometric_height_cm)
    line("loaded geometric height", *t.loaded_geometric_height_cm, o.radial_height_loaded_cm);
  if (t.max_loaded_billow_cm)
    s += fmt::format("  {:<28} asked <= {:.4f} cm, achieved {:.4f} cm{}\n", "loaded billow",
                     *t.max_loaded_billow_cm, p.out.loaded_billow_cm,
                     p.billow_violation_cm > 0 ? " (VIOLATED)" : "");
  return s;
}

TargetSolveResult design_to_targets(const ValveCase& c, const DesignTargets& t,
                                    const TargetSolveOptions& o) {
  InnerDesignSolver inner(c);
  Ipopt::SmartPtr<TargetNlp> nlp = new TargetNlp(c, t, o, inner);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", o.print_level);
  app->Options()->SetIntegerValue("max_iter", t.max_iterations);
  app->Options()->SetStringValue("hessian_approximation", "exact");  // Gauss-Newton, eval_h
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetNumericValue("tol", 1e-8);
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("Ipopt failed to initialise");

  std::string cs;
  for (const auto& f : t.free)
    cs += fmt::format(" {} in [{}, {}]", coefficient_name(f.which), f.lo, f.hi);
  spdlog::info(
      "design to targets ({} outer unknowns:{}; tolerance {} cm, at most {} Ipopt iterations)",
      t.free.size(), cs, t.tolerance_cm, t.max_iterations);
  const Ipopt::ApplicationReturnStatus st =
      app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));

  TargetSolveResult r;
  r.ipopt_status = status_name(st);
  r.iterations = nlp->log();
  r.outer_iterations = nlp->iterations();
  r.inner_solves = inner.solves();
  r.cold_solves = inner.cold_solves();
  const TargetPoint* best = nlp->best();
  if (!best)
    throw ConvergenceError(
        fmt::format("{}: design to targets: the loaded solve failed at the starting "
                    "coefficients ({}); Ipopt: {}",
                    c.file, nlp->first_failure(), r.ipopt_status));
  r.best = *best;
  r.coefficients = best->design;
  r.reached = best->merit_cm <= t.tolerance_cm;
  r.design = inner.design_result(r.coefficients);
  r.seconds = now_s() - nlp->started();

  std::string coef;
  for (size_t i = 0; i < t.free.size(); ++i) {
    const auto& f = t.free[i];
    const double v = best->x[i];
    const bool at_bound =
        std::abs(v - f.lo) <= 1e-3 * (f.hi - f.lo) || std::abs(v - f.hi) <= 1e-3 * (f.hi - f.lo);
    coef += fmt::format("{}{} = {:.6f}{}", i ? ", " : "", coefficient_name(f.which), v,
                        at_bound ? fmt::format(" (at its bound [{}, {}])", f.lo, f.hi) : "");
  }
  r.message = fmt::format(
      "{}: design to targets {} after {} Ipopt iterations, {} loaded solves ({} from scratch), "
      "{:.2f} s ({}); "
      "{}: {}\n{}",
      c.file, r.reached ? "reached" : "FAILED: targets out of reach", r.outer_iterations,
      r.inner_solves, r.cold_solves, r.seconds, r.ipopt_status,
      r.reached ? "coefficients found" : "closest valve has", coef, describe_targets(t, *best));
  if (!r.reached)
    r.message +=
        fmt::format("  max misfit {:.4f} cm > tolerance {} cm\n", best->merit_cm, t.tolerance_cm);
  if (r.reached)
    spdlog::info("{}", r.message);
  else
    spdlog::error("{}", r.message);
  return r;
}

void require_reached(const TargetSolveResult& r) {
  if (!r.reached) throw ConvergenceError(r.message);
}

void add_target_summary(const DesignTargets& t, const TargetSolveResult& r,
                        std::map<std::string, double>& s) {
  const auto& o = r.best.out.summary;
  if (t.free_edge_rest_cm) {
    s["target_free_edge_rest_length_asked_cm"] = *t.free_edge_rest_cm;
    s["target_free_edge_rest_length_achieved_cm"] = o.free_edge_rest_cm;
  }
  if (t.radial_rest_height_cm) {
    s["target_radial_rest_height_asked_cm"] = *t.radial_rest_height_cm;
    s["target_radial_rest_height_achieved_cm"] = o.radial_height_rest_cm;
  }
  if (t.loaded_geometric_height_cm) {
    s["target_loaded_geometric_height_asked_cm"] = *t.loaded_geometric_height_cm;
    s["target_loaded_geometric_height_achieved_cm"] = o.radial_height_loaded_cm;
  }
  if (t.max_loaded_billow_cm) s["target_max_loaded_billow_cm"] = *t.max_loaded_billow_cm;
  s["target_loaded_billow_achieved_cm"] = r.best.out.loaded_billow_cm;
  s["target_c_circ_dec"] = r.coefficients.c_circ_dec;
  s["target_c_rad_dec"] = r.coefficients.c_rad_dec;
  s["target_c_circ_dec_annulus"] = r.coefficients.c_circ_dec_annulus;
  s["target_tolerance_cm"] = t.tolerance_cm;
  s["target_max_misfit_cm"] = r.best.merit_cm;
  s["target_reached"] = r.reached ? 1.0 : 0.0;
  s["target_outer_iterations"] = r.outer_iterations;
  s["target_loaded_solves"] = r.inner_solves;
  s["target_seconds"] = r.seconds;
}

void record_targets_in_manifest(const std::string& dir, const DesignTargets& t,
                                const TargetSolveResult& r) {
  const std::string path = (std::filesystem::path(dir) / "valve.yaml").string();
  ValveManifest man = read_manifest(path);
  add_target_summary(t, r, man.summary);
  write_manifest(path, man);
}

}  // namespace hv::valvegen
