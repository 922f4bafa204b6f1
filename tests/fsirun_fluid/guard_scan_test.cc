// The run guards' scan (fsirun/fluid/guard_scan.h): max |a| and finiteness in one pass, NaN and
// infinities caught anywhere (in the four-lane blocks and in the tail), the AVX2 and scalar
// rows alike; and NavierStokes' per-step values (taken inside the projection) equal a full
// scan of the fields after the step.
#include "fsirun/fluid/guard_scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fluid_test_util.h"

namespace hv::fsi {
namespace {

TEST(GuardScan, MaxAbsAndFiniteness) {
  for (size_t n :
       {size_t(0), size_t(1), size_t(3), size_t(4), size_t(7), size_t(97), size_t(100000)}) {
    std::vector<double> a(n);
    double ref = 0.0;
    for (size_t i = 0; i < n; ++i) {
      a[i] = std::sin(0.37 * double(i)) * (i % 5 == 3 ? -2.0 : 1.0);
      ref = std::max(ref, std::abs(a[i]));
    }
    const GuardScan s = guard_scan(a.data(), n);
    EXPECT_EQ(s.max_abs_or_nan(), ref) << n;
    EXPECT_TRUE(s.finite()) << n;
    for (size_t at : {size_t(0), n / 2, n > 0 ? n - 1 : 0}) {
      if (n == 0) break;
      for (double bad :
           {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity()}) {
        std::vector<double> b = a;
        b[at] = bad;
        const GuardScan t = guard_scan(b.data(), n);
        EXPECT_FALSE(t.finite()) << n << " at " << at;
        EXPECT_TRUE(std::isnan(t.max_abs_or_nan())) << n << " at " << at;
      }
    }
  }
}

TEST(GuardScan, RowsAccumulate) {
  const std::vector<double> a = {1.0, -5.0, 2.0, 0.5, 3.0, -4.5, 0.0};
  double m = 0.0, z = 0.0;
  guard_scan_row(a.data(), 3, m, z);
  guard_scan_row(a.data() + 3, 4, m, z);
  EXPECT_EQ(m, 5.0);
  EXPECT_EQ(z, 0.0);
}

TEST(GuardScan, StepValuesEqualAFullScan) {
  using namespace test;
  const auto open_x = circle_opening(0.45, 0.35, 0.22, 50.0);
  const std::array<FaceCondition, 6> faces = {traction(0), mixed({open_x}), traction(0),
                                              wall(),      traction(0),     wall()};
  const MacGrid g = make_grid({16, 9, 9}, 0.1, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  NavierStokes ns(g, bc, FluidProperties{});
  randomize(ns.mutable_state().u, 5);
  ns.apply_velocity_conditions(ns.mutable_state().u);
  for (int s = 0; s < 3; ++s) {
    ns.advance(0.01);
    double full = 0.0;
    for (const auto& c : ns.velocity().c)
      full = std::max(full, guard_scan(c.data(), c.size()).max_abs_or_nan());
    EXPECT_EQ(ns.max_velocity(), full);
    EXPECT_GT(full, 0.0);
    EXPECT_TRUE(ns.pressure_finite());
  }
  // Values written between steps are seen (the step's scan no longer applies).
  ns.mutable_state().u.c[1][7] = 1e6;
  EXPECT_EQ(ns.max_velocity(), 1e6);
  ns.mutable_state().p[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ns.pressure_finite());
  ns.mutable_state().u.c[2][1] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(ns.max_velocity()));
}

}  // namespace
}  // namespace hv::fsi
