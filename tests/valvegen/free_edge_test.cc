// Free edge (valvegen-spec.md §4) and the zero-pressure relaxation (§5) at N = 96 against the
// Octave reference numbers of §4.3 / §13: uniform free-edge strain +0.952% (1.8d), +3.465% (1.1d,
// clamp active), 1.8d root a = 1.1761, final free edge 4.5468 / 2.8608 cm.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/valvegen/test_support.h"
#include "valvegen/relaxed_stage.h"

using namespace hv::valvegen;
using namespace hv::valvegen::testing;

namespace {
ValveCase case_of(const PaperCase& pc, int N) {
  ValveCase c;
  c.N = N;
  c.design = coeffs_of(pc);
  if (pc.a_min >= 0) c.free_edge.a_min_cm = pc.a_min;
  return c;
}

class FreeEdge : public ::testing::TestWithParam<PaperCase> {};

TEST_P(FreeEdge, RootUniformStrainRelaxedSymmetric) {
  const PaperCase& pc = GetParam();
  const ValveCase c = case_of(pc, 96);
  DesignResult d = solve_design(c);
  const ValveMesh& m = *d.mesh;
  // Radial rest totals S_j for the |X(kf) - X(0)| = 1.54 S_j check below.
  std::vector<double> S(m.j_max(), 0.0);
  for (int j = 0; j < m.j_max(); ++j)
    for (int k = 0; k + 1 < m.k_max(); ++k) S[j] += d.ref.R_v[m.node(j, k)];
  const std::vector<Vec3> X_annulus(m.X.begin(), m.X.begin() + m.j_max());

  RelaxedResult r = solve_relaxed(c, d);
  const FreeEdgeReport& fe = r.free_edge;
  if (!fe.clamped) {
    EXPECT_LT(fe.root_residual_rel, 1e-10);
  } else {
    EXPECT_GE(fe.F_at_lo, 0.0);
  }
  if (fe.respacing_converged) {
    EXPECT_LT(fe.strain_spread, 1e-10);
  } else {
    ADD_FAILURE() << "re-spacing hit the iteration cap, spread " << fe.strain_spread;
  }
  // The final placement (§4.4) moves each target onto its ray at distance 1.54 S_j; at the
  // re-spacing fixed point that move vanishes, so the final spread is bounded by the last update
  // (~1e-8 seen).
  EXPECT_LT(fe.final_spread, 1e-7);
  EXPECT_LT(r.residual, 1e-3);
  double worst = 0;
  for (int j = 0; j < m.j_max(); ++j) {
    if (m.is_commissure_column(j)) continue;
    const double L = (m.X[m.node(j, m.k_max() - 1)] - X_annulus[j]).norm();
    worst = std::max(worst, std::abs(L - 1.54 * S[j]) / L);
  }
  EXPECT_LT(worst, 1e-14);
  double asym = 0.0;
  for (int k = 0; k < m.k_max(); ++k)
    for (int j = 0; j < m.n_each(); ++j) {
      const Vec3 a = m.X[m.node(j, k)], b = m.X[m.node(j + m.n_each(), k)];
      asym = std::max(asym, (Vec3(-a.x(), -a.y(), a.z()) - b).norm());
    }
  EXPECT_LT(asym, 1e-12);
  std::printf(
      "%-26s N=96 a %.4f (root %.4f%s) respacing %s %d its spread %.1e, free edge %.4f / rest %.4f "
      "cm, "
      "uniform strain %+.3f%% (final spread %.1e), relaxed |F| %.1e\n",
      pc.name.c_str(), fe.a, fe.a_root, fe.clamped ? " clamped" : "",
      fe.respacing_converged ? "conv" : "CAP", fe.iterations, fe.strain_spread,
      fe.free_edge_length_cm, fe.free_edge_rest_cm, 100 * fe.mean_strain, fe.final_spread,
      r.residual);
  if (pc.name == "bicuspid_1.8d") {
    EXPECT_NEAR(fe.a_root, 1.1761, 1e-4);
    EXPECT_NEAR(100 * fe.mean_strain, 0.952, 1e-3);
    EXPECT_NEAR(fe.free_edge_length_cm, 4.5468, 1e-4);
  }
  if (pc.name == "bicuspid_1.1d") {
    EXPECT_TRUE(fe.clamped);
    EXPECT_DOUBLE_EQ(fe.a, 0.1);
    EXPECT_NEAR(100 * fe.mean_strain, 3.465, 1e-3);
    EXPECT_NEAR(fe.free_edge_length_cm, 2.8608, 1e-4);
  }
  if (pc.name == "bicuspid_1.57d") {
    EXPECT_NEAR(fe.a_root, 0.8871, 1e-4);
  }
  if (pc.name == "bicuspid_1.4d") {
    EXPECT_NEAR(fe.a_root, 0.6100, 1e-4);
  }
  if (pc.name == "bicuspid_1.2d") {
    EXPECT_NEAR(fe.a_root, 0.1783, 1e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(PaperCases, FreeEdge, ::testing::ValuesIn(paper_cases()),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (char& ch : n)
                             if (ch == '.') ch = '_';
                           return n;
                         });
}  // namespace
