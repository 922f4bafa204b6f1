// Lagrangian cost per marker-step on the coarse workload (performance.md): grid 96 x 48 x 128,
// h = 0.1 cm, the markers of an N = 192 (19,008) or N = 384 (74,880) valve (synthetic stand-in,
// synthetic_valve.h), IB_5. Single thread. Counters: ns_per_marker (per call of the stage).
//
//   ./bench_fsirun_ib --benchmark_counters_tabular=true
//
// One IB step costs: prepare x1 (the tile sort and the sorted copy of X^{n+1/2}), forces x1,
// spreading x1, interpolation x2 (the second at X^{n+1}: interpolate_at). Spreading and
// interpolation make their markers' stencils a block at a time (spread_interpolate.h), so
// BM_Spread and BM_Interpolate include them.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <memory>
#include <random>

#include "fsirun/ib/lagrangian_forces.h"
#include "fsirun/ib/ring_meter.h"
#include "fsirun/ib/spread_interpolate.h"
#include "tests/fsirun_ib/synthetic_valve.h"

namespace hv::fsi::ib {
namespace {

struct Workload {
  MacGrid grid;
  std::unique_ptr<SpreadInterpolate> transfer;
  LagrangianForces forces;
  std::vector<Vec3> X, U, F;
  std::vector<Kernel> kernel;
  FaceField u, f;
};

// Coarse box: lower faces traction (even normal rule), upper faces walls/openings (odd; the
// choice does not change the cost), no periodic axis.
Workload& workload(int N) {
  static std::unique_ptr<Workload> w[2];
  const int slot = N == 192 ? 0 : 1;
  if (w[slot]) return *w[slot];
  auto p = std::make_unique<Workload>();
  p->grid.n = {96, 48, 128};
  p->grid.h = 0.1;
  p->grid.lo = {0, 0, 0};
  GhostRules rules;
  for (int d = 0; d < 3; ++d)
    for (int e = 0; e < 3; ++e) {
      rules[d][e][0] = d == e ? GhostRule::kEven : GhostRule::kOdd;
      rules[d][e][1] = GhostRule::kOdd;
    }
  p->transfer = std::make_unique<SpreadInterpolate>(p->grid, rules);
  const hv::Structure s = testing::synthetic_valve(N, Vec3(4.8, 2.4, 5.8));
  p->X = s.vertices;
  p->forces.add_springs(s.springs, 0, 57.456509400487398, 22.397200094241359, s.name);
  p->forces.add_targets(s.targets, 0, p->X);
  p->kernel.assign(p->X.size(), Kernel::kIB5);
  p->U.assign(p->X.size(), Vec3::Zero());
  p->F.assign(p->X.size(), Vec3::Zero());
  p->u.resize(p->grid);
  p->f.resize(p->grid);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> nd;
  for (auto& a : p->u.c)
    for (auto& v : a) v = nd(rng);
  p->transfer->prepare(p->X, p->kernel);
  p->forces.compute(p->X, p->U, p->F);
  w[slot] = std::move(p);
  return *w[slot];
}

void per_marker(benchmark::State& state, size_t n) {
  state.counters["markers"] = double(n);
  state.counters["ns_per_marker"] =
      benchmark::Counter(double(n) * double(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Prepare(benchmark::State& state) {
  omp_set_num_threads(1);
  Workload& w = workload(int(state.range(0)));
  for (auto _ : state) w.transfer->prepare(w.X, w.kernel);
  per_marker(state, w.X.size());
}

void BM_Forces(benchmark::State& state) {
  omp_set_num_threads(1);
  Workload& w = workload(int(state.range(0)));
  for (auto _ : state) {
    w.forces.compute(w.X, w.U, w.F);
    benchmark::DoNotOptimize(w.F.data());
  }
  per_marker(state, w.X.size());
}

void BM_Spread(benchmark::State& state) {
  omp_set_num_threads(1);
  Workload& w = workload(int(state.range(0)));
  w.transfer->prepare(w.X, w.kernel);
  for (auto _ : state) {
    w.transfer->spread(w.F, w.f);  // accumulates; values grow but cost is the same
    benchmark::ClobberMemory();
  }
  per_marker(state, w.X.size());
}

void BM_Interpolate(benchmark::State& state) {
  omp_set_num_threads(1);
  Workload& w = workload(int(state.range(0)));
  w.transfer->prepare(w.X, w.kernel);
  for (auto _ : state) {
    w.transfer->interpolate(w.u, w.U);
    benchmark::DoNotOptimize(w.U.data());
  }
  per_marker(state, w.X.size());
}

// All Lagrangian work of one midpoint step (prepare, forces, spread incl. zeroing f,
// interpolation x2), the fluid advance excluded.
void BM_LagrangianStep(benchmark::State& state) {
  omp_set_num_threads(1);
  Workload& w = workload(int(state.range(0)));
  for (auto _ : state) {
    w.transfer->prepare(w.X, w.kernel);
    w.forces.compute(w.X, w.U, w.F);
    for (auto& a : w.f.c) std::fill(a.begin(), a.end(), 0.0);
    w.transfer->spread(w.F, w.f);
    w.transfer->interpolate_combination(0.5, w.u, 0.5, w.u, w.U);
    w.transfer->interpolate_at(w.X, w.kernel, w.u, w.U);
    benchmark::DoNotOptimize(w.U.data());
  }
  per_marker(state, w.X.size());
}

// The aortic run's Q_valve meter (fsirun/run/fsi_run.h): the flux through a ring of N points
// of radius 1.25 cm at the valve's height, web spacing h/2, IB_4 (4,992 samples for N = 192).
// ns_per_marker is per sample.
void BM_RingMeter(benchmark::State& state) {
  omp_set_num_threads(1);
  Workload& w = workload(192);
  GhostRules rules;
  for (int d = 0; d < 3; ++d)
    for (int e = 0; e < 3; ++e) rules[d][e] = {GhostRule::kOdd, GhostRule::kOdd};
  RingMeter meter(w.grid, rules, 0.5 * w.grid.h, Kernel::kIB4);
  const int n = int(state.range(0));
  std::vector<Vec3> ring(static_cast<size_t>(n));
  std::vector<size_t> loop(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * 3.141592653589793 * i / n;
    ring[size_t(i)] = Vec3(4.8 + 1.25 * std::cos(t), 2.4 + 1.25 * std::sin(t), 5.8);
    loop[size_t(i)] = size_t(i);
  }
  double q = 0.0;
  for (auto _ : state) {
    q += meter.flux(w.u, ring, loop, Vec3::UnitZ());
    benchmark::DoNotOptimize(q);
  }
  per_marker(state, meter.samples());
}

BENCHMARK(BM_Prepare)->Arg(192)->Arg(384)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Forces)->Arg(192)->Arg(384)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Spread)->Arg(192)->Arg(384)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Interpolate)->Arg(192)->Arg(384)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LagrangianStep)->Arg(192)->Arg(384)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RingMeter)->Arg(192)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hv::fsi::ib

BENCHMARK_MAIN();
