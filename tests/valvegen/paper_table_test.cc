// Slow (label slow): at N = 384 the rest free-edge length and the radial rest height at the
// leaflet centre of every paper case match the commit titles of valvegen-spec.md §10 to 0.05 cm.
// Prints the comparison table.
#include "tests/valvegen/test_support.h"
#include "valvegen/design_stage.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hv::valvegen;
using namespace hv::valvegen::testing;

TEST(ValvegenPaperTable, RestLengthsMatchCommitTitlesAtN384) {
  std::vector<std::string> rows;
  for (const PaperCase& pc : paper_cases()) {
    ValveCase c;
    c.N = 384;
    c.case_name = pc.name;
    c.design = coeffs_of(pc);
    const DesignResult d = solve_design(c);
    const DesignSummary& s = d.summary;
    EXPECT_NEAR(s.free_edge_rest_cm, pc.title_free_edge_cm, 0.05) << pc.name;
    EXPECT_NEAR(s.radial_height_rest_cm, pc.title_radial_height_cm, 0.05) << pc.name;
    char buf[256];
    std::snprintf(buf, sizeof buf, "| %-26s | %.4f | %.4f | %.4f | %5.2f / %4.2f | %+.3f / %+.3f | %.1f s |",
                  pc.name.c_str(), s.free_edge_rest_cm, s.free_edge_rest_cm / 2.5, s.radial_height_rest_cm,
                  pc.title_free_edge_cm, pc.title_radial_height_cm, s.free_edge_rest_cm - pc.title_free_edge_cm,
                  s.radial_height_rest_cm - pc.title_radial_height_cm, d.report.seconds);
    rows.push_back(buf);
  }
  std::printf("| case | rest free edge cm | /d | radial rest height cm | title fe / rad | diff | loaded solve |\n");
  for (const auto& r : rows) std::printf("%s\n", r.c_str());
}
