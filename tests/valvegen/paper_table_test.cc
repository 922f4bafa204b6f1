// Slow (label slow): at N = 384 the rest free-edge length and the radial rest height at the
// leaflet centre of every paper case match the commit titles of valvegen-spec.md §10 to 0.05 cm.
// Where a title gives the free edge twice, in cm and as a multiple of d = 2.5 cm, and the two
// disagree ("3.9 (1.6d)" for the less-bowl variant: 3.9 or 4.0 cm), the length must be within
// 0.05 cm of one of them (measured: 4.004 cm = 1.60d). Prints the comparison table.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/valvegen/test_support.h"
#include "valvegen/design_stage.h"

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
    const double by_cm = std::abs(s.free_edge_rest_cm - pc.title_free_edge_cm);
    const double by_d = pc.title_free_edge_d > 0
                            ? std::abs(s.free_edge_rest_cm - 2.5 * pc.title_free_edge_d)
                            : by_cm;
    EXPECT_LE(std::min(by_cm, by_d), 0.05)
        << pc.name << ": " << s.free_edge_rest_cm << " cm against the title's "
        << pc.title_free_edge_cm << " cm / " << pc.title_free_edge_d << "d";
    EXPECT_NEAR(s.radial_height_rest_cm, pc.title_radial_height_cm, 0.05) << pc.name;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "| %-26s | %.4f | %.4f | %.4f | %5.2f / %4.2f | %+.3f / %+.3f | %.1f s |",
                  pc.name.c_str(), s.free_edge_rest_cm, s.free_edge_rest_cm / 2.5,
                  s.radial_height_rest_cm, pc.title_free_edge_cm, pc.title_radial_height_cm,
                  s.free_edge_rest_cm - pc.title_free_edge_cm,
                  s.radial_height_rest_cm - pc.title_radial_height_cm, d.report.seconds);
    rows.push_back(buf);
  }
  std::printf(
      "| case | rest free edge cm | /d | radial rest height cm | title fe / rad | diff | loaded "
      "solve |\n");
  for (const auto& r : rows) std::printf("%s\n", r.c_str());
}
