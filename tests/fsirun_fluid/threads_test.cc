// Reproducibility: the same run with the same thread count is bit-identical; with 1 and 2
// threads it agrees to round-off. The grid (40x24x40 = 38 400 cells) is above the size where
// the loops use threads (deterministic_sum.h), mixed faces with openings on +x and +z so the
// PCG path and its reductions are exercised.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "fluid_test_util.h"

namespace hv::fsi {
namespace {

FaceField run(int threads, bool fuse_convection = true, bool fuse_divergence = true,
              bool periodic_z = false, bool fuse_ghosts = true) {
  using namespace test;
  omp_set_num_threads(threads);
  std::array<FaceCondition, 6> faces{traction(0), mixed({circle_opening(0.6, 1.0, 0.4, 20.0)}),
                                     traction(0), wall(),
                                     traction(0), mixed({circle_opening(1.0, 0.6, 0.4, 5.0)})};
  if (periodic_z) faces[4] = faces[5] = periodic();
  const MacGrid g = make_grid({40, 24, 40}, 0.05, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  FluidProperties fp;
  fp.fuse_convection = fuse_convection;
  fp.fuse_divergence = fuse_divergence;
  fp.fuse_ghosts = fuse_ghosts;
  NavierStokes ns(g, bc, fp);
  for (int s = 0; s < 8; ++s) ns.advance(2e-4);
  return ns.velocity();
}

TEST(FluidThreads, BitIdenticalSameThreadsRoundOffAcross) {
  const FaceField a = run(2), b = run(2), c = run(1);
  double umax = 0, diff = 0;
  for (int d = 0; d < 3; ++d) {
    ASSERT_EQ(std::memcmp(a.c[d].data(), b.c[d].data(), a.c[d].size() * sizeof(double)), 0)
        << "component " << d;
    for (size_t i = 0; i < a.c[d].size(); ++i) {
      umax = std::max(umax, std::abs(a.c[d][i]));
      diff = std::max(diff, std::abs(a.c[d][i] - c.c[d][i]));
    }
  }
  std::cout << "max |u| " << umax << ", max |u(2 threads) - u(1 thread)| " << diff << "\n";
  EXPECT_GT(umax, 0.0);
  EXPECT_LT(diff, 1e-12 * umax);
}

// The convection computed row by row inside the momentum pass gives the same bits as its own
// pass (the same arithmetic, only the order of the passes differs).
TEST(FluidThreads, FusedConvectionIsBitIdenticalToItsOwnPass) {
  const FaceField fused = run(2, true), apart = run(2, false);
  for (int d = 0; d < 3; ++d)
    ASSERT_EQ(std::memcmp(fused.c[d].data(), apart.c[d].data(), fused.c[d].size() * sizeof(double)),
              0)
        << "component " << d;
}

// The wall conditions and the divergence of u* taken plane by plane inside the momentum pass
// (each thread's chunk of planes, its last plane after a barrier) give the same bits as their
// own passes, with 1 and 2 threads, on a bounded and on a periodic z axis.
TEST(FluidThreads, FusedDivergenceIsBitIdenticalToItsOwnPass) {
  for (int threads : {1, 2})
    for (bool periodic_z : {false, true}) {
      const FaceField fused = run(threads, true, true, periodic_z),
                      apart = run(threads, true, false, periodic_z);
      for (int d = 0; d < 3; ++d)
        ASSERT_EQ(
            std::memcmp(fused.c[d].data(), apart.c[d].data(), fused.c[d].size() * sizeof(double)),
            0)
            << "component " << d << ", " << threads << " threads, periodic z " << periodic_z;
    }
}

// The ghost layers of the padded u^{n+1} filled plane by plane inside the projection give the
// same bits as the ghost fill's own pass at the start of the next step.
TEST(FluidThreads, FusedGhostsAreBitIdenticalToTheirOwnPass) {
  for (int threads : {1, 2})
    for (bool periodic_z : {false, true}) {
      const FaceField fused = run(threads, true, true, periodic_z, true),
                      apart = run(threads, true, true, periodic_z, false);
      for (int d = 0; d < 3; ++d)
        ASSERT_EQ(
            std::memcmp(fused.c[d].data(), apart.c[d].data(), fused.c[d].size() * sizeof(double)),
            0)
            << "component " << d << ", " << threads << " threads, periodic z " << periodic_z;
    }
}

// A wall's normal velocity changed between steps (boundary().set_normal_velocity()): the
// ghosts the projection filled with the old one are refilled, so the run is bit-identical to
// one that fills them at each step.
TEST(FluidThreads, WallVelocityChangedBetweenStepsRefillsTheGhosts) {
  using namespace test;
  omp_set_num_threads(2);
  std::array<FaceCondition, 6> faces{traction(0), mixed({circle_opening(0.6, 1.0, 0.4, 20.0)}),
                                     wall(0.5),   wall(-1.0),
                                     traction(0), mixed({circle_opening(1.0, 0.6, 0.4, 5.0)})};
  const MacGrid g = make_grid({40, 24, 40}, 0.05, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  FluidProperties fused, apart;
  apart.fuse_ghosts = false;
  NavierStokes a(g, bc, fused), b(g, bc, apart);
  for (int s = 0; s < 6; ++s) {
    if (s == 3)
      for (NavierStokes* ns : {&a, &b}) ns->boundary().set_normal_velocity(face_id(1, 0), 2.0);
    a.advance(2e-4), b.advance(2e-4);
  }
  for (int d = 0; d < 3; ++d)
    ASSERT_EQ(std::memcmp(a.velocity().c[d].data(), b.velocity().c[d].data(),
                          a.velocity().c[d].size() * sizeof(double)),
              0)
        << "component " << d;
}

// The projection also writes u^{n+1} into the padded copy the next momentum pass reads; a
// velocity set through mutable_state() between steps must be the one the next step uses. Run A
// changes u through mutable_state() after 4 steps; run B starts from A's state at that point (a
// fresh solver, whose padded copy is filled from u): the next steps are bit-identical.
TEST(FluidThreads, VelocitySetBetweenStepsIsTheOneUsed) {
  using namespace test;
  omp_set_num_threads(2);
  std::array<FaceCondition, 6> faces{traction(0), mixed({circle_opening(0.6, 1.0, 0.4, 20.0)}),
                                     traction(0), wall(),
                                     traction(0), mixed({circle_opening(1.0, 0.6, 0.4, 5.0)})};
  const MacGrid g = make_grid({40, 24, 40}, 0.05, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  NavierStokes a(g, bc, FluidProperties{});
  for (int s = 0; s < 4; ++s) a.advance(2e-4);
  FluidState& st = a.mutable_state();
  for (int d = 0; d < 3; ++d)
    for (size_t i = 0; i < st.u.c[d].size(); ++i) st.u.c[d][i] *= 1.0 + 0.25 * std::sin(double(i));
  a.apply_velocity_conditions(st.u);
  NavierStokes b(g, bc, FluidProperties{});
  b.mutable_state() = a.state();
  for (int s = 0; s < 2; ++s) a.advance(2e-4), b.advance(2e-4);
  for (int d = 0; d < 3; ++d)
    ASSERT_EQ(std::memcmp(a.velocity().c[d].data(), b.velocity().c[d].data(),
                          a.velocity().c[d].size() * sizeof(double)),
              0)
        << "component " << d;
}

}  // namespace
}  // namespace hv::fsi
