// Recovery (issue 8): the outputs of a paper case's coefficients, given as targets to a solve
// started from other coefficients, are reached to 0.01 cm; the warm-started loaded state of the
// coefficients found is the one solve_design finds from scratch.
#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <chrono>

#include "valvegen/design_stage.h"
#include "valvegen/ipopt_target_solve.h"

namespace hv::valvegen {
namespace {

ValveCase paper_case(double c_circ, double c_rad, double c_ann, int N) {
  ValveCase c;
  c.file = "recovery_test";
  c.N = N;
  c.design.c_circ_dec = c_circ;
  c.design.c_rad_dec = c_rad;
  c.design.c_circ_dec_annulus = c_ann;
  return c;
}

TEST(TargetsRecovery, Basic157dFrom11dCoefficientsAtN96) {
  const ValveCase truth = paper_case(2.9, 1.3, 1.8, 96);  // 1.57d, commit 8e666fd
  const DesignResult ref = solve_design(truth);
  const double fe = ref.summary.free_edge_rest_cm, rh = ref.summary.radial_height_rest_cm;
  spdlog::info("1.57d at N = 96: free edge rest {:.6f} cm, radial rest {:.6f} cm", fe, rh);

  ValveCase start = paper_case(2.0, 1.08, 1.8, 96);  // start from the 1.1d coefficients
  DesignTargets t;
  t.free_edge_rest_cm = fe;
  t.radial_rest_height_cm = rh;
  t.free = {{TensionCoefficient::kCircDec, 0.5, 6.0}, {TensionCoefficient::kRadDec, 0.5, 6.0}};
  const auto t0 = std::chrono::steady_clock::now();
  const TargetSolveResult r = design_to_targets(start, t);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  spdlog::info("recovered c_circ_dec {:.6f}, c_rad_dec {:.6f} in {} its, {} solves, {:.2f} s",
               r.coefficients.c_circ_dec, r.coefficients.c_rad_dec, r.outer_iterations,
               r.inner_solves, secs);
  ASSERT_TRUE(r.reached) << r.message;
  EXPECT_NEAR(r.best.out.summary.free_edge_rest_cm, fe, 0.01);
  EXPECT_NEAR(r.best.out.summary.radial_height_rest_cm, rh, 0.01);
  EXPECT_NEAR(r.design.summary.free_edge_rest_cm, fe, 0.01);
  EXPECT_NEAR(r.design.summary.radial_height_rest_cm, rh, 0.01);

  // The loaded state of the coefficients found, solved from scratch, gives the same outputs.
  ValveCase found = start;
  found.design = r.coefficients;
  const DesignResult cold = solve_design(found);
  EXPECT_NEAR(cold.summary.free_edge_rest_cm, r.design.summary.free_edge_rest_cm, 1e-8);
  EXPECT_NEAR(cold.summary.radial_height_rest_cm, r.design.summary.radial_height_rest_cm, 1e-8);
}

// The loaded geometric height (arc length of the centre radial fibre under load) as the second
// target instead of the rest height: recovered to 0.01 cm, and it is 1.54 x the rest height.
TEST(TargetsRecovery, LoadedGeometricHeightAtN96) {
  const DesignResult ref = solve_design(paper_case(2.9, 1.3, 1.8, 96));
  DesignTargets t;
  t.free_edge_rest_cm = ref.summary.free_edge_rest_cm;
  t.loaded_geometric_height_cm = ref.summary.radial_height_loaded_cm;
  t.free = {{TensionCoefficient::kCircDec, 0.5, 6.0}, {TensionCoefficient::kRadDec, 0.5, 6.0}};
  const TargetSolveResult r = design_to_targets(paper_case(2.5, 1.2, 1.8, 96), t);
  ASSERT_TRUE(r.reached) << r.message;
  const auto& s = r.best.out.summary;
  EXPECT_NEAR(s.free_edge_rest_cm, *t.free_edge_rest_cm, 0.01);
  EXPECT_NEAR(s.radial_height_loaded_cm, *t.loaded_geometric_height_cm, 0.01);
  EXPECT_NEAR(s.radial_height_loaded_cm, 1.54 * s.radial_height_rest_cm, 1e-9);
}

// The billow bound is an inequality: the 1.8d free edge alone, with the loaded billow held
// below what the paper coefficients give (0.65 cm at N = 96), is met with the bound respected.
TEST(TargetsRecovery, BillowBoundIsRespected) {
  const ValveCase start = paper_case(2.98, 1.12, 2.5, 96);  // 1.8d
  const DesignResult base = solve_design(start);
  const double billow0 = design_outputs(*base.mesh, base.mesh->X, base.ref).loaded_billow_cm;
  DesignTargets t;
  t.free_edge_rest_cm = 4.5;
  t.max_loaded_billow_cm = billow0 - 0.1;
  t.free = {{TensionCoefficient::kCircDec, 0.5, 6.0}, {TensionCoefficient::kRadDec, 0.5, 6.0}};
  const TargetSolveResult r = design_to_targets(start, t);
  spdlog::info("billow at the start {:.4f} cm, bound {:.4f} cm, achieved {:.4f} cm", billow0,
               *t.max_loaded_billow_cm, r.best.out.loaded_billow_cm);
  ASSERT_TRUE(r.reached) << r.message;
  EXPECT_NEAR(r.best.out.summary.free_edge_rest_cm, 4.5, 0.01);
  EXPECT_LE(r.best.out.loaded_billow_cm, *t.max_loaded_billow_cm + t.tolerance_cm);
}

}  // namespace
}  // namespace hv::valvegen
