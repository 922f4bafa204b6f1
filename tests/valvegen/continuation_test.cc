// Pressure continuation (valvegen-spec.md §2.5, newton_solver.h) with a scripted fixed-pressure
// solver: it reaches the goal through increment reductions, and it ends as soon as it stalls (a
// converged step that moves no node, or an increment that no longer changes p) instead of
// stepping without end by increments that move nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "valvegen/newton_solver.h"

using namespace hv::valvegen;

namespace {

// Only the pressure matters to the scripted solver; the mesh gives the state its size.
class PressureOnly final : public NonlinearSystem {
 public:
  PressureOnly() : mesh_(12, 2, Skeleton{}) { mesh_.build_initial_guess(); }
  const ValveMesh& mesh() const override { return mesh_; }
  void set_pressure(double p) override { p_ = p; }
  double pressure() const override { return p_; }
  void residual(const std::vector<Vec3>&, Eigen::VectorXd& F) const override { F.setZero(3); }
  void jacobian(const std::vector<Vec3>&, SparseMatrix& J) const override { J.resize(3, 3); }

 private:
  ValveMesh mesh_;
  double p_ = 0.0;
};

// Converges (moving node 0 to z = p) at pressures above `wall`; beyond it a solve fails, except
// that a pressure within `resolution` of the last state converges without moving anything (the
// residual of the old state is already below the tolerance). At most max_calls solves.
struct ScriptedSolver {
  double wall, resolution;
  int max_calls = 1000;
  int calls = 0;
  NewtonReport operator()(const NonlinearSystem& sys, std::vector<Vec3>& X) {
    if (++calls > max_calls) throw std::runtime_error("continuation did not stop");
    const double p = sys.pressure();
    NewtonReport r;
    if (std::abs(p - X[0].z()) < resolution) {
      r.converged = true;  // 0 iterations, state unchanged
      return r;
    }
    if (p < wall) {
      r.why = "line search failed";
      r.residual = 1e3;
      return r;
    }
    X[0].z() = p;
    r.converged = true;
    r.iterations = 3;
    return r;
  }
};

TEST(ValvegenContinuation, ReachesTheGoalThroughIncrementReductions) {
  PressureOnly sys;
  std::vector<Vec3> X = sys.mesh().X;
  X[0].z() = 0.0;
  ScriptedSolver s{-1e9, 1e-9};
  int failures_left = 2;  // the first two attempts beyond p = 0 fail
  auto solver = [&](const NonlinearSystem& q, std::vector<Vec3>& Y) {
    if (q.pressure() != 0.0 && failures_left > 0) {
      --failures_left;
      NewtonReport r;
      r.why = "line search failed";
      return r;
    }
    return s(q, Y);
  };
  ContinuationSettings c;
  c.p_goal = -80000.0;
  NewtonSettings ns;
  const ContinuationReport rep = solve_with_continuation(sys, X, c, ns, "scripted", solver);
  ASSERT_TRUE(rep.converged) << rep.why;
  EXPECT_EQ(rep.p_reached, -80000.0);
  EXPECT_EQ(X[0].z(), -80000.0);
  EXPECT_EQ(rep.solves, 1 + 2 + 16);  // p = 0, two failures, then 16 steps of 80000 / 16
}

TEST(ValvegenContinuation, StallEndsWithTheLastConvergedState) {
  PressureOnly sys;
  std::vector<Vec3> X = sys.mesh().X;
  X[0].z() = 0.0;
  ScriptedSolver s{-2412.49, 1e-6};
  ContinuationSettings c;
  c.p_goal = -79993.42;
  NewtonSettings ns;
  const ContinuationReport rep = solve_with_continuation(
      sys, X, c, ns, "scripted",
      [&](const NonlinearSystem& q, std::vector<Vec3>& Y) { return s(q, Y); });
  EXPECT_FALSE(rep.converged);
  EXPECT_NE(rep.why.find("stalled"), std::string::npos) << rep.why;
  // The last state is the last converged one, short of the wall.
  EXPECT_EQ(X[0].z(), rep.p_reached);
  EXPECT_LE(rep.p_reached, -2412.49 + 1.0);
  EXPECT_GE(rep.p_reached, -2412.49);
  // It stopped at the first step that moved nothing, well before max_continuations (100)
  // increment reductions.
  EXPECT_LT(s.calls, 100);
}

}  // namespace
