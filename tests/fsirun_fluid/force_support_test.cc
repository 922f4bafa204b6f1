// The momentum pass skips the body force outside FaceField::support_z_*: with the support
// narrowed to the planes that hold the force, the step is bit-identical to the one that reads
// every plane, and a force outside a (wrongly) narrowed support is not applied.
#include <gtest/gtest.h>

#include <cstring>

#include "fluid_test_util.h"

namespace hv::fsi {
namespace {

bool same_bits(const FaceField& a, const FaceField& b) {
  for (int d = 0; d < 3; ++d)
    if (a.c[d].size() != b.c[d].size() ||
        std::memcmp(a.c[d].data(), b.c[d].data(), sizeof(double) * a.c[d].size()) != 0)
      return false;
  return true;
}

TEST(FluidForceSupport, NarrowSupportGivesTheSameStep) {
  using namespace test;
  const auto open_x = circle_opening(0.45, 0.6, 0.22, 50.0);
  const std::array<FaceCondition, 6> faces = {traction(0), mixed({open_x}), wall(),
                                              wall(),      traction(0),     wall()};
  const MacGrid g = make_grid({12, 9, 14}, 0.1, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  FaceField f;
  f.resize(g);
  const int k_lo = 5, k_hi = 8;  // force only on face planes 5..8
  for (int d = 0; d < 3; ++d) {
    const auto m = g.face_dims(d);
    const size_t plane = size_t(m[0]) * size_t(m[1]);
    for (int k = k_lo; k <= k_hi; ++k)
      for (size_t i = 0; i < plane; ++i)
        f.c[d][size_t(k) * plane + i] = 100.0 * std::sin(0.3 * double(i + k + d));
  }
  FaceField narrow = f, wrong = f;
  narrow.support_z_lo = k_lo, narrow.support_z_hi = k_hi;
  wrong.support_z_lo = k_lo + 1, wrong.support_z_hi = k_hi;  // plane 5 dropped
  std::array<std::unique_ptr<NavierStokes>, 3> ns;
  for (auto& p : ns) {
    p = std::make_unique<NavierStokes>(g, bc, FluidProperties{});
    randomize(p->mutable_state().u, 3);
    p->apply_velocity_conditions(p->mutable_state().u);
  }
  for (int s = 0; s < 3; ++s) {
    ns[0]->advance(f, 0.002);
    ns[1]->advance(narrow, 0.002);
    ns[2]->advance(wrong, 0.002);
  }
  EXPECT_TRUE(same_bits(ns[0]->velocity(), ns[1]->velocity()));
  EXPECT_FALSE(same_bits(ns[0]->velocity(), ns[2]->velocity()));
}

TEST(FluidForceSupport, ResizeAndFillResetTheSupport) {
  const MacGrid g = test::make_grid({4, 4, 4}, 0.1, {0, 0, 0},
                                    {test::periodic(), test::periodic(), test::periodic(),
                                     test::periodic(), test::periodic(), test::periodic()});
  FaceField f;
  f.support_z_lo = 2, f.support_z_hi = 1;
  f.resize(g);
  EXPECT_EQ(f.support_z_lo, 0);
  EXPECT_EQ(f.support_z_hi, std::numeric_limits<int>::max());
  f.support_z_lo = 3;
  f.fill(1.0);
  EXPECT_EQ(f.support_z_lo, 0);
}

}  // namespace
}  // namespace hv::fsi
