// A box with walls everywhere except: the -x face at traction p0 = 0 (open), and the +x face
// a wall containing one circular opening at pressure p1 (fsi-spec.md §2.1). Checks:
//   - flow enters through the opening (outward flux < 0) and leaves through -x (> 0);
//   - the two fluxes balance to round-off (div u = 0 and u_n = 0 on the walls);
//   - max |div u| h / max |u| <= 1e-12 every step;
//   - Stokes flow is linear in p1: doubling p1 doubles the steady opening flux.
#include <gtest/gtest.h>

#include "fluid_test_util.h"

namespace hv::fsi {
namespace {

struct Result {
  double q_open, q_out, worst_div;
  int iterations;
};

Result run(double p1, bool stokes, int steps) {
  using namespace test;
  // +x face coordinates are (y, z); the box is [0,1] x [0,0.5] x [0,0.5].
  std::array<FaceCondition, 6> faces{
      traction(0.0), mixed({circle_opening(0.25, 0.25, 0.15, p1)}), wall(), wall(), wall(), wall()};
  const MacGrid g = make_grid({16, 8, 8}, 1.0 / 16, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  FluidProperties fp;
  fp.stokes = stokes;
  NavierStokes ns(g, bc, fp);
  const double dt = 0.08 * g.h * g.h / fp.mu;
  Result r{0, 0, 0, 0};
  for (int s = 0; s < steps; ++s) {
    ns.advance(dt);
    r.worst_div = std::max(r.worst_div, ns.max_divergence() * g.h / ns.max_velocity());
    r.iterations = std::max(r.iterations, ns.last_pressure_report().iterations);
  }
  r.q_open = ns.face_flux(face_id(0, 1), 0);
  r.q_out = ns.face_flux(face_id(0, 0));
  return r;
}

TEST(FluidOpening, FluxIntoOpeningLeavesThroughOpenFace) {
  const Result r = run(2.0, false, 200);
  std::cout << "opening flux (outward) " << r.q_open << " ml/s, -x face " << r.q_out
            << " ml/s, sum " << r.q_open + r.q_out << ", max div*h/|u| " << r.worst_div
            << ", max PCG iterations " << r.iterations << "\n";
  EXPECT_LT(r.q_open, 0.0);
  EXPECT_GT(r.q_out, 0.0);
  EXPECT_LT(std::abs(r.q_open + r.q_out), 1e-12 * std::abs(r.q_open));
  EXPECT_LT(r.worst_div, 1e-12);
}

TEST(FluidOpening, StokesFluxLinearInPressure) {
  const Result a = run(1.0, true, 400), b = run(2.0, true, 400);
  std::cout << "Stokes opening flux p1=1: " << a.q_open << ", p1=2: " << b.q_open << ", ratio "
            << b.q_open / a.q_open << "\n";
  EXPECT_NEAR(b.q_open / a.q_open, 2.0, 1e-9);
}

}  // namespace
}  // namespace hv::fsi
