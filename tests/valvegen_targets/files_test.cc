// The eight target files (issue 8): params/valves/target_<m>d.yaml asks for the paper's free-edge
// rest length m d (d = 2.5 cm) and the §10 radial rest height; the outer solve, started from the
// paper case's own coefficients, must reach the free edge (and the height) within 0.01 cm.
// N = HV_TARGETS_N (96 in the default set, 384 in the slow variant).
#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <cstdlib>

#include "valvegen/ipopt_target_solve.h"
#include "valvegen/valve_case.h"

#ifndef HV_TARGETS_N
#define HV_TARGETS_N 96
#endif

namespace hv::valvegen {
namespace {

class TargetFile : public ::testing::TestWithParam<const char*> {};

TEST_P(TargetFile, ReachesFreeEdgeAndHeight) {
  const std::string root = std::getenv("HV_SOURCE_ROOT") ? std::getenv("HV_SOURCE_ROOT") : ".";
  const std::string file = root + "/params/valves/target_" + GetParam() + ".yaml";
  const ValveCase c = load_valve_case(file, HV_TARGETS_N);
  ASSERT_TRUE(c.targets);
  const DesignTargets& t = *c.targets;
  const TargetSolveResult r = design_to_targets(c, t);
  const auto& s = r.best.out.summary;
  // One line per file for the report table.
  spdlog::info(
      "TABLE N={} target_{}: asked free edge {:.4f} cm, achieved {:.4f} cm ({:+.4f}); asked radial "
      "{:.4f}, "
      "achieved {:.4f} ({:+.4f}); c_circ_dec {:.5f} c_rad_dec {:.5f}; {} its, {} loaded solves, "
      "{:.2f} s",
      c.N, GetParam(), *t.free_edge_rest_cm, s.free_edge_rest_cm,
      s.free_edge_rest_cm - *t.free_edge_rest_cm, *t.radial_rest_height_cm, s.radial_height_rest_cm,
      s.radial_height_rest_cm - *t.radial_rest_height_cm, r.coefficients.c_circ_dec,
      r.coefficients.c_rad_dec, r.outer_iterations, r.inner_solves, r.seconds);
  EXPECT_TRUE(r.reached) << r.message;
  EXPECT_NEAR(s.free_edge_rest_cm, *t.free_edge_rest_cm, 0.01) << r.message;
  EXPECT_NEAR(s.radial_height_rest_cm, *t.radial_rest_height_cm, 0.01) << r.message;
  // The returned design (loaded state + reference) is the valve that was measured.
  EXPECT_NEAR(r.design.summary.free_edge_rest_cm, s.free_edge_rest_cm, 1e-9);
  EXPECT_NEAR(r.design.summary.radial_height_rest_cm, s.radial_height_rest_cm, 1e-9);
  EXPECT_LT(r.design.residual, c.solver.tol_dyn);
  // Loaded = 1.15 x rest on the free edge (§7), so the target also fixes the loaded length.
  EXPECT_NEAR(r.design.summary.free_edge_loaded_cm, 1.15 * r.design.summary.free_edge_rest_cm,
              1e-9);
}

INSTANTIATE_TEST_SUITE_P(Paper, TargetFile,
                         ::testing::Values("1.1d", "1.2d", "1.3d", "1.4d", "1.5d", "1.57d", "1.7d",
                                           "1.8d"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& ch : n)
                             if (ch == '.') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace hv::valvegen
