// The Darcy region (fsirun/fluid/darcy_region.h): its rows against a brute-force search of the
// definition; a damped pipe stepped with and without it (the same flow to within the
// estimate of the dropped terms); the history stored where DOFs leave the region.
#include "fsirun/fluid/darcy_region.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "fluid_test_util.h"
#include "fsirun/fluid/damping.h"

namespace hv::fsi {
namespace {

constexpr double kRho = 1.0, kDt = 1e-3;

// kappa dt / rho = 1000 outside the cylinder of radius r about the x axis through (yc, zc),
// 0 inside; plus weak DOFs at a few scattered places outside.
DampingField pipe_damping(const MacGrid& g, double yc, double zc, double r) {
  DampingField k = damping_outside_cylinder(g, 0, {0.0, yc, zc}, r, 1000.0 * kRho / kDt);
  for (int d = 0; d < 3; ++d)
    for (size_t i = 7 * size_t(d + 1); i < k[d].size(); i += 997) k[d][i] = 0.5 * kRho / kDt;
  return k;
}

TEST(DarcyRegion, RowRangesHoldEveryDofOutsideTheDefinedRegion) {
  using namespace test;
  const std::array<FaceCondition, 6> faces = {traction(0), traction(0), wall(),
                                              wall(),      wall(),      wall()};
  const MacGrid g = make_grid({13, 17, 15}, 0.1, {0, 0, 0}, faces);
  DampingField k = pipe_damping(g, 0.85, 0.75, 0.45);
  std::array<std::vector<size_t>, 3> variable;
  variable[1] = {g.face_index(1, 2, 1, 1)};  // a corner DOF, strongly damped, declared variable
  ASSERT_GE(k[1][variable[1][0]], 100.0 * kRho / kDt);
  const size_t other = g.face_index(2, 1, 15, 12);  // strongly damped, another value
  ASSERT_GE(k[2][other], 100.0 * kRho / kDt);
  k[2][other] = 2000.0 * kRho / kDt;
  for (int margin : {2, 3}) {
    const DarcyRegion r = darcy_region(g, k, kDt, kRho, 100.0, margin, variable);
    long darcy = 0, total = 0;
    for (int d = 0; d < 3; ++d) {
      const auto m = g.face_dims(d);
      ASSERT_EQ(r.rows[d].size(), size_t(m[1]) * m[2]);
      auto weak = [&](int i, int j, int kk) {
        const size_t id = g.face_index(d, i, j, kk);
        return !(k[d][id] >= 100.0 * kRho / kDt) ||
               std::find(variable[d].begin(), variable[d].end(), id) != variable[d].end();
      };
      for (int kk = 0; kk < m[2]; ++kk)
        for (int j = 0; j < m[1]; ++j)
          for (int i = 0; i < m[0]; ++i) {
            bool in_region = true;  // every DOF within the margin strongly damped
            for (int c = std::max(0, kk - margin); c <= std::min(m[2] - 1, kk + margin); ++c)
              for (int b = std::max(0, j - margin); b <= std::min(m[1] - 1, j + margin); ++b)
                for (int a = std::max(0, i - margin); a <= std::min(m[0] - 1, i + margin); ++a)
                  if (weak(a, b, c)) in_region = false;
            const DarcyRow& row = r.rows[d][size_t(kk) * m[1] + j];
            const bool outside_range = i < row.first || i >= row.last;
            // Every DOF outside the range is in the region; one in the region may sit inside
            // the range only between two DOFs of the row that are not.
            if (outside_range) {
              EXPECT_TRUE(in_region) << d << " " << i << " " << j << " " << kk;
            }
            if (!in_region) {
              EXPECT_FALSE(outside_range) << d << " " << i << " " << j << " " << kk;
            }
            darcy += outside_range;
            ++total;
          }
      // Each row's kappa: the one value of its DOFs outside the range, NaN if they have two
      // or none.
      for (size_t row = 0; row < r.rows[d].size(); ++row) {
        const DarcyRow& dr = r.rows[d][row];
        std::vector<double> vals;
        for (int i = 0; i < m[0]; ++i)
          if (i < dr.first || i >= dr.last) vals.push_back(k[d][row * size_t(m[0]) + size_t(i)]);
        const bool one = !vals.empty() && std::all_of(vals.begin(), vals.end(),
                                                      [&](double v) { return v == vals[0]; });
        if (one) {
          EXPECT_EQ(dr.kappa, vals[0]) << d << " row " << row;
        } else {
          EXPECT_TRUE(std::isnan(dr.kappa)) << d << " row " << row;
        }
      }
    }
    EXPECT_EQ(r.darcy_dofs, darcy);
    EXPECT_EQ(r.total_dofs, total);
    EXPECT_GT(darcy, total / 10) << "margin " << margin;  // the test exercises a real region
  }
  // The declared DOF keeps its neighbours out: without it the corner rows are in the region.
  const DarcyRegion without = darcy_region(g, k, kDt, kRho, 100.0, 2);
  const DarcyRegion with = darcy_region(g, k, kDt, kRho, 100.0, 2, variable);
  EXPECT_GT(without.darcy_dofs, with.darcy_dofs);
  // Below the threshold nothing is in the region.
  EXPECT_EQ(darcy_region(g, k, kDt, kRho, 2000.0, 2).darcy_dofs, 0);
}

// A pipe held by a damping wall of kappa dt / rho = 1000 (its outside is the Darcy region)
// driven by a pressure drop, 40 steps from rest, with and without the region. The dropped H
// changes u* in the region by about dt |H| / (rho + kappa dt) per step, damped by the same
// factor: velocities there are ~1e-3 of the pipe's, so the difference anywhere is far below
// 1e-8 of the peak velocity.
TEST(DarcyRegion, DampedPipeFlowsAsWithTheWholeBalance) {
  using namespace test;
  const std::array<FaceCondition, 6> faces = {traction(20.0), traction(0.0), wall(),
                                              wall(),         wall(),        wall()};
  const MacGrid g = make_grid({12, 20, 20}, 0.05, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  DampingField k = damping_outside_cylinder(g, 0, {0.0, 0.5, 0.5}, 0.3, 1000.0 * kRho / kDt);
  FluidProperties whole_p, darcy_p;
  whole_p.darcy_kappa_dt_min = 0.0;
  darcy_p.darcy_kappa_dt_min = 100.0;
  NavierStokes whole(g, bc, whole_p), darcy(g, bc, darcy_p);
  for (int d = 0; d < 3; ++d) whole.set_damping(d, k[d]), darcy.set_damping(d, k[d]);
  for (int s = 0; s < 40; ++s) whole.advance(kDt), darcy.advance(kDt);
  EXPECT_EQ(whole.darcy_region().darcy_dofs, 0);
  EXPECT_GT(darcy.darcy_region().darcy_dofs, darcy.darcy_region().total_dofs / 4);
  double umax = 0.0, diff = 0.0;
  bool differ = false;
  for (int d = 0; d < 3; ++d)
    for (size_t i = 0; i < whole.velocity().c[d].size(); ++i) {
      const double a = whole.velocity().c[d][i], b = darcy.velocity().c[d][i];
      umax = std::max(umax, std::abs(a));
      diff = std::max(diff, std::abs(a - b));
      differ |= a != b;
    }
  EXPECT_GT(umax, 1.0);  // cm/s: the pipe flows
  EXPECT_TRUE(differ);   // the region changed the computation
  EXPECT_LT(diff, 1e-8 * umax) << "max |du| " << diff << " of " << umax;
  std::printf("max |u| %.6g cm/s, max |u_darcy - u_whole| %.3g cm/s\n", umax, diff);
  const double q_whole = whole.face_flux(1), q_darcy = darcy.face_flux(1);
  EXPECT_GT(q_whole, 0.0);
  EXPECT_NEAR(q_darcy, q_whole, 1e-8 * q_whole);
}

// When the damping changes the region is recomputed and H^{n-1} (0 in the old region, not
// stored) is stored as 0 where DOFs leave it: the next step is that of the whole balance
// from the same state with those history values 0. (The solver first runs with a weak
// damping, so the history in the later region holds old nonzero values.)
TEST(DarcyRegion, HistoryOfDofsLeavingTheRegionIsZero) {
  using namespace test;
  const std::array<FaceCondition, 6> faces = {traction(20.0), traction(0.0), wall(),
                                              wall(),         wall(),        wall()};
  const MacGrid g = make_grid({10, 16, 16}, 0.05, {0, 0, 0}, faces);
  BoxBoundary bc(g, faces);
  const DampingField strong =
      damping_outside_cylinder(g, 0, {0.0, 0.4, 0.4}, 0.25, 1000.0 * kRho / kDt);
  DampingField weak = strong;  // kappa dt / rho = 10: no Darcy region
  for (auto& c : weak)
    for (double& v : c) v *= 0.01;
  FluidProperties whole_p;
  whole_p.darcy_kappa_dt_min = 0.0;
  NavierStokes darcy(g, bc, FluidProperties{});
  for (int d = 0; d < 3; ++d) darcy.set_damping(d, weak[d]);
  randomize(darcy.mutable_state().u, 5);
  darcy.apply_velocity_conditions(darcy.mutable_state().u);
  for (int s = 0; s < 2; ++s) darcy.advance(kDt);
  EXPECT_EQ(darcy.darcy_region().darcy_dofs, 0);
  for (int d = 0; d < 3; ++d) darcy.set_damping(d, strong[d]);
  for (int s = 0; s < 2; ++s) darcy.advance(kDt);
  const DarcyRegion old = darcy.darcy_region();
  ASSERT_GT(old.darcy_dofs, 0);
  // The same state in a solver without the region, its history 0 in the old region.
  NavierStokes whole(g, bc, whole_p);
  FluidState st = darcy.state();
  long stale = 0;
  for (int d = 0; d < 3; ++d) {
    const int mx = g.face_dims(d)[0];
    for (size_t row = 0; row < old.rows[d].size(); ++row)
      for (int i = 0; i < mx; ++i)
        if (i < old.rows[d][row].first || i >= old.rows[d][row].last) {
          double& h = st.h_prev.c[d][row * size_t(mx) + size_t(i)];
          stale += h != 0.0;
          h = 0.0;
        }
  }
  EXPECT_GT(stale, old.darcy_dofs / 4);  // the old values are there: the clearing matters
  whole.mutable_state() = st;
  for (int d = 0; d < 3; ++d) darcy.set_damping(d, weak[d]), whole.set_damping(d, weak[d]);
  darcy.advance(kDt);
  whole.advance(kDt);
  EXPECT_EQ(darcy.darcy_region().darcy_dofs, 0);
  for (int d = 0; d < 3; ++d)
    EXPECT_EQ(std::memcmp(darcy.velocity().c[d].data(), whole.velocity().c[d].data(),
                          sizeof(double) * darcy.velocity().c[d].size()),
              0)
        << "component " << d;
}

}  // namespace
}  // namespace hv::fsi
