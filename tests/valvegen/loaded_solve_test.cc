// Loaded design equilibrium (valvegen-spec.md §2) for all 11 paper cases at N = 96, and the
// reference configuration of §3 built from it.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/valvegen/test_support.h"
#include "valvegen/reference_config.h"

using namespace hv::valvegen;
using namespace hv::valvegen::testing;

namespace {
constexpr double kP0 = -60.0 * 1333.22368;

class LoadedSolve : public ::testing::TestWithParam<PaperCase> {};

TEST_P(LoadedSolve, ConvergesSymmetricAndReferenceLawIsConsistent) {
  const PaperCase& pc = GetParam();
  ValveMesh m(96, 2, Skeleton{});
  m.build_initial_guess();
  const auto links = build_links(m);
  const DesignCoefficients coeffs = coeffs_of(pc);
  Equilibrium<DecreasingTension> sys(m, links, design_laws(m, links, coeffs), 0.0);
  std::vector<Vec3> X = m.X;
  ContinuationSettings cs;
  cs.p_easy = 0.0;
  cs.p_goal = kP0;
  NewtonSettings ns;
  const ContinuationReport rep = solve_with_continuation(sys, X, cs, ns, pc.name);
  ASSERT_TRUE(rep.converged) << rep.why;
  EXPECT_EQ(rep.p_reached, kP0);
  sys.set_pressure(kP0);
  EXPECT_LT(residual_norm(sys, X), 1e-3);

  // Leaflet 2 is leaflet 1 rotated by pi about z (x, y -> -x, -y).
  double asym = 0.0;
  for (int k = 0; k < m.k_max(); ++k)
    for (int j = 0; j < m.n_each(); ++j) {
      const Vec3 a = X[m.node(j, k)], b = X[m.node(j + m.n_each(), k)];
      asym = std::max(asym, (Vec3(-a.x(), -a.y(), a.z()) - b).norm());
    }
  EXPECT_LT(asym, 1e-12) << "leaflets are not mirror images";

  // Every link 1.15x (circ) / 1.54x (radial) its rest length; the law returns the design force.
  const ReferenceConfig ref = build_reference(m, X, coeffs, ReferenceLaw{});
  double worst_stretch = 0.0, worst_force = 0.0;
  for (const Link& l : links) {
    const double L = (X[l.b] - X[l.a]).norm();
    const ExponentialLaw e = ref.law_of(l);
    const double lambda = l.dir == LinkDir::kCirc ? 1.15 : 1.54;
    worst_stretch = std::max(worst_stretch, std::abs(L / e.R - lambda));
    double f_design, f_ref, df;
    design_law_of(m, l, coeffs).eval(L, f_design, df);
    e.eval(L, f_ref, df);
    worst_force = std::max(worst_force, std::abs(f_ref - f_design) / f_design);
  }
  EXPECT_LT(worst_stretch, 1e-14);
  EXPECT_LT(worst_force, 1e-13);

  const DesignSummary s = summarize(m, X, ref);
  EXPECT_NEAR(s.free_edge_loaded_cm / s.free_edge_rest_cm, 1.15, 1e-14);
  EXPECT_NEAR(s.radial_height_loaded_cm / s.radial_height_rest_cm, 1.54, 1e-14);
  std::printf("%-26s N=96 rest free edge %.4f cm (%.4f d), radial rest height %.4f cm; its %d\n",
              pc.name.c_str(), s.free_edge_rest_cm, s.free_edge_rest_cm / 2.5,
              s.radial_height_rest_cm, rep.iterations);
}

INSTANTIATE_TEST_SUITE_P(PaperCases, LoadedSolve, ::testing::ValuesIn(paper_cases()),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (char& c : n)
                             if (c == '.') c = '_';
                           return n;
                         });
}  // namespace
