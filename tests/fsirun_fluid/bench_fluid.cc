// One fluid step (no IB) on the coarse workload of performance.md, 96 x 48 x 128 cells,
// h = 1 mm, dt = 2e-5 s, lower faces traction 0 and openings on +x (inlet, 10 mmHg) and +z
// (outlet, 0) - the mixed-face PCG path - and on 128^3 periodic (direct transform).
// Run single-thread: OMP_NUM_THREADS=1 ./bench_fsirun_fluid
// Counters: ms per step, ns per cell-step by stage, pressure iterations per step.
#include <benchmark/benchmark.h>

#include <cmath>

#include "common/units.h"
#include "fsirun/fluid/boundary_conditions.h"
#include "fsirun/fluid/navier_stokes.h"

namespace hv::fsi {
namespace {

Opening circle(double c0, double c1, double r, double p) {
  Opening o;
  o.name.assign(1, 'o');
  o.pressure = p;
  for (int i = 0; i < 64; ++i) {
    const double t = 2 * M_PI * i / 64;
    o.polygon.push_back({c0 + r * std::cos(t), c1 + r * std::sin(t)});
  }
  return o;
}

void report(benchmark::State& st, const NavierStokes& ns, const StageTimes& t0, double cells) {
  const StageTimes& t = ns.times();
  const double steps = double(t.steps - t0.steps);
  const double per = 1e9 / (cells * steps);
  st.counters["ns_ghosts"] = (t.ghosts - t0.ghosts) * per;
  st.counters["ns_convection"] = (t.convection - t0.convection) * per;
  st.counters["ns_viscous"] = (t.viscous - t0.viscous) * per;
  st.counters["ns_divergence"] = (t.divergence - t0.divergence) * per;
  st.counters["ns_pressure"] = (t.pressure - t0.pressure) * per;
  st.counters["ns_projection"] = (t.projection - t0.projection) * per;
  st.counters["ns_total"] = (t.total() - t0.total()) * per;
  st.counters["ms_step"] = (t.total() - t0.total()) * 1e3 / steps;
  st.counters["pressure_iters"] = double(t.pressure_iterations - t0.pressure_iterations) / steps;
}

void BM_CoarseMixedFaces(benchmark::State& st) {
  MacGrid g;
  g.n = {96, 48, 128};
  g.h = 0.1;
  std::array<FaceCondition, 6> f{};
  f[0] = {FaceKind::kTraction, 0, 0, {}};
  f[1] = {FaceKind::kMixed, 0, 0, {circle(2.4, 8.0, 1.1, units::mmhg_to_cgs(10.0))}};  // +x: (y, z)
  f[2] = {FaceKind::kTraction, 0, 0, {}};
  f[3] = {FaceKind::kVelocity, 0, 0, {}};
  f[4] = {FaceKind::kTraction, 0, 0, {}};
  f[5] = {FaceKind::kMixed, 0, 0, {circle(6.0, 2.4, 1.1, 0.0)}};  // +z: (x, y)
  // arg 0: capacitance, 1: PCG (wall preconditioner), 2: PCG (traction), 3: capacitance with
  // FFTW_MEASURE plans, 4: as 3 with the correction by a second solve (the earlier method),
  // 5: as 3 with FFTW's r2r plans instead of the type-IV transform, 6: as 3 with the spectral
  // correction in sweeps of its own (not fused into the transform), 7: as 3 with the
  // convection in a pass of its own (not fused into the momentum pass)
  const int64_t arg = st.range(0);
  PressureSolverOptions po;
  po.method = (arg == 0 || arg >= 3) ? MixedFaceMethod::kCapacitance : MixedFaceMethod::kPcg;
  po.mixed_as_wall = arg != 2;
  po.planner_measure = arg >= 3;
  po.capacitance_two_solves = arg == 4;
  po.type4_transform = arg != 5;
  po.capacitance_unfused = arg == 6;
  FluidProperties fp;
  fp.fuse_convection = arg != 7;
  NavierStokes ns(g, BoxBoundary(g, f), fp, po);
  const double dt = 2e-5;
  for (int s = 0; s < 3; ++s) ns.advance(dt);  // past the start-up, warm PCG start
  const StageTimes t0 = ns.times();
  for (auto _ : st) ns.advance(dt);
  report(st, ns, t0, double(g.n_cells()));
  st.counters["setup_s"] = ns.pressure_solver().setup_seconds();
  st.counters["capacitance_k"] = double(ns.pressure_solver().capacitance_size());
}
BENCHMARK(BM_CoarseMixedFaces)
    ->Arg(0)
    ->Arg(3)
    ->Arg(7)
    ->Arg(6)
    ->Arg(5)
    ->Arg(4)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

void BM_Periodic128(benchmark::State& st) {
  MacGrid g;
  g.n = {128, 128, 128};
  g.h = 2 * M_PI / 128;
  g.periodic = {true, true, true};
  std::array<FaceCondition, 6> f{};
  for (auto& c : f) c.kind = FaceKind::kPeriodic;
  NavierStokes ns(g, BoxBoundary(g, f), FluidProperties{});
  auto& u = ns.mutable_state().u;
  for (int k = 0; k < 128; ++k)
    for (int j = 0; j < 128; ++j)
      for (int i = 0; i < 128; ++i) {
        auto x = g.face_position(0, i, j, k), y = g.face_position(1, i, j, k);
        u.c[0][g.face_index(0, i, j, k)] = std::sin(x[0]) * std::cos(x[1]) * std::cos(x[2]);
        u.c[1][g.face_index(1, i, j, k)] = -std::cos(y[0]) * std::sin(y[1]) * std::cos(y[2]);
      }
  const double dt = 0.05 * g.h;  // nu dt / h^2 = 0.04 < 1/12
  for (int s = 0; s < 2; ++s) ns.advance(dt);
  const StageTimes t0 = ns.times();
  for (auto _ : st) ns.advance(dt);
  report(st, ns, t0, double(g.n_cells()));
}
BENCHMARK(BM_Periodic128)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace hv::fsi

BENCHMARK_MAIN();
