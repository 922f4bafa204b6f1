#include "valvegen/ceres_solver.h"

#include <ceres/ceres.h>
#include <omp.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace hv::valvegen {

namespace {
using Mat3 = Eigen::Matrix3d;
using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Mat3 cross_matrix(const Vec3& v) {
  Mat3 C;
  C << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return C;
}

// Residual of one interior node. Block 0 is the node, blocks 1.. its link neighbours.
template <class Law>
class NodeCost final : public ceres::CostFunction {
 public:
  NodeCost(std::vector<Law> laws, int jp, int jm, int kp, int km, double m, const double* p)
      : laws_(std::move(laws)), jp_(jp), jm_(jm), kp_(kp), km_(km), m_(m), p_(p) {
    set_num_residuals(3);
    for (size_t i = 0; i <= laws_.size(); ++i) mutable_parameter_block_sizes()->push_back(3);
  }

  bool Evaluate(double const* const* x, double* residuals, double** jac) const override {
    const int nb = int(laws_.size());
    Eigen::Map<const Vec3> X0(x[0]);
    Eigen::Map<Vec3> F(residuals);
    auto P = [&](int b) { return Eigen::Map<const Vec3>(x[b]); };
    const Vec3 A = P(jp_) - P(jm_), B = P(kp_) - P(km_);
    const double pm = *p_ * m_;
    F = pm * A.cross(B);
    Mat3 Jb[5];
    for (int b = 0; b <= nb; ++b) Jb[b].setZero();
    for (int b = 1; b <= nb; ++b) {
      const Vec3 d = P(b) - X0;
      const double L = d.norm();
      double f, df;
      laws_[b - 1].eval(L, f, df);
      F += (f / L) * d;
      if (jac) {
        const Vec3 t = d / L;
        const Mat3 tt = t * t.transpose();
        const Mat3 G = -df * tt - (f / L) * (Mat3::Identity() - tt);
        Jb[0] += G;
        Jb[b] -= G;
      }
    }
    if (!jac) return true;
    const Mat3 CA = pm * cross_matrix(A), CB = pm * cross_matrix(B);
    Jb[jp_] -= CB;
    Jb[jm_] += CB;
    Jb[kp_] += CA;
    Jb[km_] -= CA;
    for (int b = 0; b <= nb; ++b)
      if (jac[b]) Eigen::Map<RowMat3>{jac[b]} = Jb[b];
    return true;
  }

 private:
  std::vector<Law> laws_;
  int jp_, jm_, kp_, km_;  // block indices of the pressure stencil (0 = the node itself)
  double m_;
  const double* p_;
};

// The Newton path's stopping rule (newton_solver.h) on the Ceres iterations: done once
// 1/2 ||F||^2 < 1/2 tol^2 and `extra` further steps were taken, or at the first rejected step after
// that (the last accepted state is the answer).
class StopAtTolerance final : public ceres::IterationCallback {
 public:
  StopAtTolerance(double tol, int extra) : half_tol2_(0.5 * tol * tol), extra_(extra) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (taken_ < 0) {
      if (!(s.cost < half_tol2_)) return ceres::SOLVER_CONTINUE;
      taken_ = 0;
    } else if (!s.step_is_successful) {
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    } else {
      ++taken_;
    }
    return taken_ >= extra_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

 private:
  double half_tol2_;
  int extra_;
  int taken_ = -1;  // -1: not yet below tol; else polishing steps taken
};

// CHOLMOD (SuiteSparse 5) runs the loops of its supernodal factorization on a team of 4 OpenMP
// threads fixed at its compile time, whatever OMP_NUM_THREADS says. On a machine with fewer free
// cores the team's waits cost more than the loops save. While `on`, OpenMP regions run on the
// calling thread alone; Ceres' own threads (--threads) are std::threads and do not count.
class SerialOpenMP {
 public:
  explicit SerialOpenMP(bool on) : on_(on), saved_(omp_get_max_active_levels()) {
    if (on_) omp_set_max_active_levels(0);
  }
  ~SerialOpenMP() {
    if (on_) omp_set_max_active_levels(saved_);
  }
  SerialOpenMP(const SerialOpenMP&) = delete;
  SerialOpenMP& operator=(const SerialOpenMP&) = delete;

 private:
  bool on_;
  int saved_;
};

// Ceres spells its enums in capitals (SPARSE_NORMAL_CHOLESKY); the settings in lower case.
std::string upper_case(std::string s) {
  for (char& ch : s) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}
}  // namespace

ceres::Solver::Options ceres_options(const CeresSettings& st) {
  ceres::Solver::Options opt;
  if (!ceres::StringToLinearSolverType(upper_case(st.linear_solver), &opt.linear_solver_type))
    throw std::invalid_argument("ceres: unknown linear solver '" + st.linear_solver + "'");
  if (!ceres::StringToSparseLinearAlgebraLibraryType(upper_case(st.sparse_library),
                                                     &opt.sparse_linear_algebra_library_type))
    throw std::invalid_argument("ceres: unknown sparse library '" + st.sparse_library + "'");
  if (!ceres::IsSparseLinearAlgebraLibraryTypeAvailable(opt.sparse_linear_algebra_library_type))
    opt.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  if (!ceres::StringToTrustRegionStrategyType(upper_case(st.trust_region),
                                              &opt.trust_region_strategy_type))
    throw std::invalid_argument("ceres: unknown trust-region strategy '" + st.trust_region + "'");
  opt.initial_trust_region_radius = st.initial_radius;
  opt.jacobi_scaling = st.jacobi_scaling;
  if (!st.dogleg_lm_term) {
    // Dogleg solves (J^T J + mu diag(J^T J)) s = -J^T F with mu >= 1e-8, diag(J^T J) clamped to
    // [min_lm_diagonal, max_lm_diagonal]; the valve's softest modes lie below that term, which
    // turns the convergence linear. Clamping the diagonal to ~1e-30 removes the term (and, as the
    // same diagonal scales dogleg's region, makes every radius admit the full step).
    opt.min_lm_diagonal = 1e-32;
    opt.max_lm_diagonal = 1e-30;
  }
  opt.max_num_iterations = st.max_iterations;
  // Only the tolerance on ||F|| stops a solve (StopAtTolerance), as on the Newton path.
  opt.function_tolerance = 0.0;
  opt.gradient_tolerance = 0.0;
  opt.parameter_tolerance = 1e-16;
  opt.num_threads = st.threads;
  opt.logging_type = ceres::SILENT;
  return opt;
}

template <class Law>
NewtonReport ceres_solve(const Equilibrium<Law>& sys, std::vector<Vec3>& X,
                         const CeresSettings& st) {
  const auto t0 = std::chrono::steady_clock::now();
  const ValveMesh& m = sys.mesh();
  const auto& uk = m.unknown_of();
  // Neighbour lists of interior nodes: (neighbour node, law).
  std::vector<std::vector<std::pair<int, Law>>> nbrs(m.interior().size());
  const auto& links = sys.links();
  for (size_t l = 0; l < links.size(); ++l) {
    const Link& ln = links[l];
    if (uk[ln.a] >= 0) nbrs[uk[ln.a]].push_back({ln.b, sys.laws()[l]});
    if (uk[ln.b] >= 0) nbrs[uk[ln.b]].push_back({ln.a, sys.laws()[l]});
  }
  const double p = sys.pressure();
  ceres::Problem::Options po;
  ceres::Problem problem(po);
  for (size_t i = 0; i < m.interior().size(); ++i) {
    const int n = m.interior()[i];
    const PressureStencil& s = sys.stencils()[i];
    std::vector<double*> blocks{X[n].data()};
    std::vector<Law> laws;
    auto block_of = [&](int node) {
      if (node == n) return 0;
      for (size_t b = 0; b < nbrs[i].size(); ++b)
        if (nbrs[i][b].first == node) return int(b) + 1;
      throw std::logic_error("ceres_solve: pressure neighbour is not a link neighbour");
    };
    for (auto& [nb, law] : nbrs[i]) {
      blocks.push_back(X[nb].data());
      laws.push_back(law);
    }
    auto* cost = new NodeCost<Law>(std::move(laws), block_of(s.jp), block_of(s.jm), block_of(s.kp),
                                   block_of(s.km), s.m, &p);
    problem.AddResidualBlock(cost, nullptr, blocks);
  }
  for (int n = 0; n < m.n_nodes(); ++n)
    if (uk[n] < 0 && problem.HasParameterBlock(X[n].data()))
      problem.SetParameterBlockConstant(X[n].data());

  ceres::Solver::Options opt = ceres_options(st);
  StopAtTolerance stop(st.tol, st.extra_iterations);
  opt.callbacks.push_back(&stop);
  ceres::Solver::Summary summary;
  {
    const SerialOpenMP serial(!st.cholmod_openmp);
    ceres::Solve(opt, &problem, &summary);
  }

  NewtonReport rep;
  rep.iterations = std::max(0, summary.num_successful_steps - 1);  // less iteration 0
  rep.residual = residual_norm(sys, X);
  rep.converged = rep.residual < st.tol;
  if (!rep.converged) rep.why = "ceres: " + summary.message;
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

template NewtonReport ceres_solve(const Equilibrium<DecreasingTension>&, std::vector<Vec3>&,
                                  const CeresSettings&);
template NewtonReport ceres_solve(const Equilibrium<ExponentialLaw>&, std::vector<Vec3>&,
                                  const CeresSettings&);

}  // namespace hv::valvegen
