// Analytic Jacobians of both equilibrium problems against central finite differences, and the
// Taylor test: ||F(X + eps V) - F(X) - eps J V|| must fall as eps^2.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/valvegen/test_support.h"
#include "valvegen/reference_config.h"

using namespace hv::valvegen;

namespace {

// A state that is not special: the initial guess with random interior perturbations.
std::vector<Vec3> perturbed_state(const ValveMesh& m, double amp, unsigned seed) {
  std::vector<Vec3> X = m.X;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  for (int n : m.interior()) X[n] += Vec3(u(gen), u(gen), u(gen));
  return X;
}

std::vector<Vec3> displaced(const ValveMesh& m, const std::vector<Vec3>& X,
                            const Eigen::VectorXd& v, double eps) {
  std::vector<Vec3> Y = X;
  for (size_t i = 0; i < m.interior().size(); ++i) Y[m.interior()[i]] += eps * v.segment<3>(3 * i);
  return Y;
}

// Max relative column error of J against central differences over a sample of columns.
double fd_check(const NonlinearSystem& sys, const std::vector<Vec3>& X, double h) {
  const ValveMesh& m = sys.mesh();
  SparseMatrix J;
  sys.jacobian(X, J);
  Eigen::MatrixXd Jd(J);
  const int n = int(J.cols());
  double worst = 0.0;
  Eigen::VectorXd Fp, Fm;
  for (int c = 0; c < n; c += std::max(1, n / 97)) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e(c) = 1.0;
    sys.residual(displaced(m, X, e, h), Fp);
    sys.residual(displaced(m, X, e, -h), Fm);
    Eigen::VectorXd fd = (Fp - Fm) / (2 * h);
    double rel = (fd - Jd.col(c)).norm() / Jd.col(c).norm();
    worst = std::max(worst, rel);
  }
  return worst;
}

void taylor_check(const NonlinearSystem& sys, const std::vector<Vec3>& X) {
  const ValveMesh& m = sys.mesh();
  SparseMatrix J;
  sys.jacobian(X, J);
  Eigen::VectorXd F0, F1;
  sys.residual(X, F0);
  std::mt19937 gen(7);
  std::normal_distribution<double> g;
  Eigen::VectorXd v(J.cols());
  for (int i = 0; i < v.size(); ++i) v(i) = g(gen);
  v *= 1e-3 / v.cwiseAbs().maxCoeff();  // displacement of at most 1e-3 cm at eps = 1
  double prev = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double eps = std::pow(0.5, i);
    sys.residual(displaced(m, X, v, eps), F1);
    const double r = (F1 - F0 - eps * (J * v)).norm();
    if (i > 0) {
      const double order = std::log2(prev / r);
      EXPECT_NEAR(order, 2.0, 0.1) << "eps " << eps;
      std::printf("  Taylor eps %.4f: |F(X+eps V) - F - eps J V| = %.3e, order %.3f\n", eps, r,
                  order);
    }
    prev = r;
  }
}

}  // namespace

TEST(ValvegenJacobian, DesignProblemMatchesFiniteDifferences) {
  ValveMesh m(48, 2, Skeleton{});
  m.build_initial_guess();
  const auto X = perturbed_state(m, 0.01, 1);
  const auto links = build_links(m);
  DesignCoefficients c;
  Equilibrium<DecreasingTension> sys(m, links, design_laws(m, links, c), -79993.42);
  const double e = fd_check(sys, X, 1e-6);
  std::printf("design Jacobian vs central differences: max column rel err %.3e\n", e);
  EXPECT_LT(e, 1e-6);
  taylor_check(sys, X);
}

TEST(ValvegenJacobian, ReferenceProblemMatchesFiniteDifferences) {
  ValveMesh m(48, 2, Skeleton{});
  m.build_initial_guess();
  const auto links = build_links(m);
  DesignCoefficients c;
  // Rest lengths from the initial guess; a perturbed state stretches most links (E > 0).
  ReferenceConfig ref = build_reference(m, m.X, c, ReferenceLaw{});
  for (auto* R : {&ref.R_u, &ref.R_v})
    for (double& x : *R) x *= 1.0 / 1.05;
  m.set_free_edge_bc(true);
  const auto links_ref = build_links(m);
  std::vector<ExponentialLaw> laws;
  for (const Link& l : links_ref) laws.push_back(ref.law_of(l));
  Equilibrium<ExponentialLaw> sys(m, links_ref, laws, -7999.3);
  const auto X = perturbed_state(m, 0.002, 2);
  const double e = fd_check(sys, X, 1e-7);
  std::printf("reference Jacobian vs central differences: max column rel err %.3e\n", e);
  EXPECT_LT(e, 1e-6);
  taylor_check(sys, X);
}
