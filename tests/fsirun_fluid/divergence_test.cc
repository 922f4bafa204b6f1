// After each projection the discrete divergence is at round-off,
//   max |div u| h / max |u| <= 1e-12  (validation.md),
// for every kind of box condition, starting from a random (non-solenoidal) velocity.
#include <gtest/gtest.h>

#include "fluid_test_util.h"

namespace hv::fsi {
namespace {

struct Case {
  const char* name;
  std::array<FaceCondition, 6> faces;
};

std::vector<Case> cases() {
  using namespace test;
  const auto open_x = circle_opening(0.45, 0.35, 0.22, 50.0);  // on +x: (y, z)
  const auto open_z = circle_opening(0.8, 0.45, 0.2, 10.0);    // on +z: (x, y)
  return {
      {"periodic", {periodic(), periodic(), periodic(), periodic(), periodic(), periodic()}},
      {"walls", {wall(), wall(), wall(), wall(), wall(), wall()}},
      {"inflow-velocity+traction",
       {wall(2.0), traction(5.0), wall(), wall(), periodic(), periodic()}},
      {"traction",
       {traction(1.0), traction(-2.0), traction(0.5), traction(0), traction(3), traction(0)}},
      {"mixed+traction", {traction(0), mixed({open_x}), wall(), wall(), wall(), wall()}},
      {"mixed-walls", {wall(), mixed({open_x}), wall(), wall(), wall(), wall()}},
      {"aortic-like",
       {traction(0), mixed({open_x}), traction(0), wall(), traction(0), mixed({open_z})}},
  };
}

TEST(FluidDivergence, RoundOffAfterEveryProjection) {
  for (auto& c : cases()) {
    const MacGrid g = test::make_grid({16, 9, 9}, 0.1, {0, 0, 0}, c.faces);
    BoxBoundary bc(g, c.faces);
    NavierStokes ns(g, bc, FluidProperties{});
    test::randomize(ns.mutable_state().u, 11);
    ns.apply_velocity_conditions(ns.mutable_state().u);
    double worst = 0.0;
    for (int s = 0; s < 4; ++s) {
      ns.advance(0.01);
      const double r = ns.max_divergence() * g.h / ns.max_velocity();
      worst = std::max(worst, r);
      EXPECT_LT(r, 1e-12) << c.name << " step " << s;
    }
    std::cout << c.name << ": max |div u| h / max |u| = " << worst << ", PCG iterations (last) "
              << ns.last_pressure_report().iterations << "\n";
  }
}

}  // namespace
}  // namespace hv::fsi
