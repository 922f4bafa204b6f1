// The tabulated ghost fill (GhostFill, used by every step) gives bit for bit the padded fields
// of the line-by-line reference fill_ghosts(), for walls with a nonzero normal velocity,
// traction faces, mixed faces with openings on every axis, and periodic axes; and with
// copy_interior = false it fills the same ghosts around an interior that is already there.
#include <gtest/gtest.h>

#include <cstring>

#include "fluid_test_util.h"

namespace hv::fsi {
namespace {

using namespace test;

void expect_same_fill(const std::array<FaceCondition, 6>& faces, const char* what) {
  const MacGrid g = make_grid({12, 9, 10}, 0.1, {0, 0, 0}, faces);
  const BoxBoundary bc(g, faces);
  FaceField u;
  u.resize(g);
  randomize(u, 7);
  PaddedField ref, fast;
  ref.resize(g);
  fast.resize(g);
  fill_ghosts(g, bc, u, ref);
  const GhostFill gf(g, bc);
  gf.fill(bc, u, fast, /*copy_interior=*/true);
  for (int d = 0; d < 3; ++d)
    ASSERT_EQ(
        std::memcmp(ref.c[d].v.data(), fast.c[d].v.data(), ref.c[d].v.size() * sizeof(double)), 0)
        << what << ", component " << d;
  // Ghosts scrambled, interior kept: only the ghosts are refilled.
  for (int d = 0; d < 3; ++d) {
    PaddedComponent& pc = fast.c[d];
    for (int k = -kGhost; k < pc.m[2] + kGhost; ++k)
      for (int j = -kGhost; j < pc.m[1] + kGhost; ++j)
        for (int i = -kGhost; i < pc.m[0] + kGhost; ++i) {
          const bool interior =
              i >= 0 && i < pc.m[0] && j >= 0 && j < pc.m[1] && k >= 0 && k < pc.m[2];
          if (!interior) pc.v[size_t(pc.at(i, j, k))] = 1e300;
        }
  }
  gf.fill(bc, u, fast, /*copy_interior=*/false);
  for (int d = 0; d < 3; ++d)
    ASSERT_EQ(
        std::memcmp(ref.c[d].v.data(), fast.c[d].v.data(), ref.c[d].v.size() * sizeof(double)), 0)
        << what << " (interior kept), component " << d;
}

TEST(GhostFill, EqualsLineByLineReference) {
  expect_same_fill({traction(0), mixed({circle_opening(0.45, 0.5, 0.3, 5.0)}), traction(0),
                    wall(0.7), traction(0), mixed({circle_opening(0.6, 0.45, 0.3, 0.0)})},
                   "aortic-like box");
  expect_same_fill(
      {wall(-0.3), wall(1.1), mixed({circle_opening(0.6, 0.5, 0.3, 1.0)}), traction(2.0), wall(0.2),
       mixed({circle_opening(0.6, 0.45, 0.25, 0.0), circle_opening(0.3, 0.2, 0.1, 3.0)})},
      "walls and openings on every axis");
  expect_same_fill({periodic(), periodic(), wall(0.5), traction(0), periodic(), periodic()},
                   "periodic x and z");
  expect_same_fill({traction(1), wall(0.0), periodic(), periodic(),
                    mixed({circle_opening(0.6, 0.45, 0.3, 0.0)}), traction(0)},
                   "periodic y");
  expect_same_fill({periodic(), periodic(), periodic(), periodic(), periodic(), periodic()},
                   "periodic box");
}

// The normal velocity of a wall is read at each fill (it may change between steps).
TEST(GhostFill, ReadsTheWallVelocityEachCall) {
  std::array<FaceCondition, 6> faces{wall(0.0), wall(0.0),   traction(0),
                                     wall(0.0), traction(0), traction(0)};
  const MacGrid g = make_grid({8, 6, 6}, 0.1, {0, 0, 0}, faces);
  const BoxBoundary bc0(g, faces);
  const GhostFill gf(g, bc0);
  faces[1] = wall(2.5);
  const BoxBoundary bc1(g, faces);
  FaceField u;
  u.resize(g);
  randomize(u, 3);
  PaddedField ref, fast;
  ref.resize(g);
  fast.resize(g);
  fill_ghosts(g, bc1, u, ref);
  gf.fill(bc1, u, fast, true);
  for (int d = 0; d < 3; ++d)
    ASSERT_EQ(
        std::memcmp(ref.c[d].v.data(), fast.c[d].v.data(), ref.c[d].v.size() * sizeof(double)), 0)
        << "component " << d;
}

}  // namespace
}  // namespace hv::fsi
