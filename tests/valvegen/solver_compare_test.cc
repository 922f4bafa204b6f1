// Ceres (same residual, analytic Jacobian blocks) reaches the same loaded equilibrium as the
// Newton + SparseLU path; times of both are printed.
#include <gtest/gtest.h>

#include <ctime>

#include "tests/valvegen/test_support.h"
#include "valvegen/ceres_solver.h"

using namespace hv::valvegen;
using namespace hv::valvegen::testing;

TEST(ValvegenCeres, SameLoadedEquilibriumAsNewton) {
  const PaperCase& pc = paper_cases()[5];  // 1.57d
  ValveMesh m(96, 2, Skeleton{});
  m.build_initial_guess();
  const auto links = build_links(m);
  Equilibrium<DecreasingTension> sys(m, links, design_laws(m, links, coeffs_of(pc)), 0.0);
  ContinuationSettings cs;
  cs.p_goal = -60.0 * 1333.22368;
  NewtonSettings ns;
  std::vector<Vec3> Xn = m.X, Xc = m.X;
  // Process CPU time as well as wall time: the shared build machine is heavily loaded.
  auto cpu = [] { return double(std::clock()) / CLOCKS_PER_SEC; };
  double c0 = cpu();
  const auto rn = solve_with_continuation(sys, Xn, cs, ns, "newton");
  const double cpu_newton = cpu() - c0;
  NewtonSettings ns_slu = ns;
  ns_slu.linear_solver = "umfpack";
  std::vector<Vec3> Xl = m.X;
  c0 = cpu();
  const auto rl = solve_with_continuation(sys, Xl, cs, ns_slu, "newton-umfpack");
  const double cpu_slu = cpu() - c0;
  ASSERT_TRUE(rl.converged);
  ASSERT_TRUE(rn.converged);
  CeresSettings cers;
  c0 = cpu();
  const auto rc = solve_with_continuation(
      sys, Xc, cs, ns, "ceres",
      [&](const NonlinearSystem&, std::vector<Vec3>& X) { return ceres_solve(sys, X, cers); });
  const double cpu_ceres = cpu() - c0;
  ASSERT_TRUE(rc.converged) << rc.why;
  sys.set_pressure(cs.p_goal);
  EXPECT_LT(residual_norm(sys, Xc), 1e-3);
  double diff = 0.0;
  for (size_t i = 0; i < Xn.size(); ++i) diff = std::max(diff, (Xn[i] - Xc[i]).norm());
  // Both stop by the same rule (||F|| < 1e-3 dyn, then polishing steps while ||F|| falls), so
  // both reach the equilibrium to round-off: the valve is the same to far below 1e-9 cm.
  EXPECT_LT(diff, 1e-9);
  std::printf(
      "N=96 1.57d: newton/%s %d its %.3f s wall %.3f s cpu; newton/umfpack %d its %.3f s wall %.3f "
      "s cpu; "
      "ceres (Levenberg-Marquardt, SPARSE_NORMAL_CHOLESKY) %d its %.3f s wall %.3f s cpu; max |dX| "
      "%.3e cm\n",
      ns.linear_solver.c_str(), rn.iterations, rn.seconds, cpu_newton, rl.iterations, rl.seconds,
      cpu_slu, rc.iterations, rc.seconds, cpu_ceres, diff);
  // The same with SPARSE_SCHUR (Ceres picks the elimination groups itself).
  cers.linear_solver = "sparse_schur";
  std::vector<Vec3> Xs = m.X;
  c0 = cpu();
  const auto rs = solve_with_continuation(
      sys, Xs, cs, ns, "ceres-schur",
      [&](const NonlinearSystem&, std::vector<Vec3>& X) { return ceres_solve(sys, X, cers); });
  ASSERT_TRUE(rs.converged) << rs.why;
  std::printf("N=96 1.57d: ceres (SPARSE_SCHUR) %d its %.3f s wall %.3f s cpu\n", rs.iterations,
              rs.seconds, cpu() - c0);
}
