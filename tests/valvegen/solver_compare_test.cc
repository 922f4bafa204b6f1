// Ceres (same residual, analytic Jacobian blocks) reaches the same loaded equilibrium as the
// Newton + SparseLU path; times of both are printed.
#include "tests/valvegen/test_support.h"
#include "valvegen/ceres_solver.h"

#include <gtest/gtest.h>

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
  const auto rn = solve_with_continuation(sys, Xn, cs, ns, "newton");
  ASSERT_TRUE(rn.converged);
  CeresSettings cers;
  const auto rc = solve_with_continuation(sys, Xc, cs, ns, "ceres",
                                          [&](const NonlinearSystem&, std::vector<Vec3>& X) {
                                            return ceres_solve(sys, X, cers);
                                          });
  ASSERT_TRUE(rc.converged) << rc.why;
  sys.set_pressure(cs.p_goal);
  EXPECT_LT(residual_norm(sys, Xc), 1e-3);
  double diff = 0.0;
  for (size_t i = 0; i < Xn.size(); ++i) diff = std::max(diff, (Xn[i] - Xc[i]).norm());
  // Both meet ||F|| < 1e-3 dyn; the stiffness is ~1e4-1e6 dyn/cm, so positions agree to << 1e-6 cm.
  EXPECT_LT(diff, 1e-6);
  std::printf("N=96 1.57d: newton %d its %.3f s, ceres %d its %.3f s, max |dX| %.3e cm\n",
              rn.iterations, rn.seconds, rc.iterations, rc.seconds, diff);
}
