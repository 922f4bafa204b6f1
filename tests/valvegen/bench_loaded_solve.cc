// Loaded design solve (valvegen-spec.md §2, continuation 0 -> -60 mmHg) of the 1.57d case at
// N = 96, 192, 384 with the Newton path (UMFPACK / Eigen SparseLU) and Ceres.
#include "valvegen/design_stage.h"

#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>

using namespace hv::valvegen;

static void run(benchmark::State& state, const std::string& method, const std::string& lin) {
  spdlog::set_level(spdlog::level::warn);
  ValveCase c;
  c.N = int(state.range(0));
  c.design.c_circ_dec = 2.9;
  c.design.c_rad_dec = 1.3;
  c.design.c_circ_dec_annulus = 1.8;
  c.solver.method = method;
  c.solver.linear_solver = lin;
  for (auto _ : state) {
    DesignResult d = solve_design(c);
    benchmark::DoNotOptimize(d.residual);
    state.counters["newton_its"] = d.report.iterations;
    if (!(d.residual < 1e-3)) state.SkipWithError("loaded solve did not reach 1e-3 dyn");
  }
}
static void BM_LoadedNewtonUmfpack(benchmark::State& s) { run(s, "newton", "umfpack"); }
static void BM_LoadedNewtonSparseLU(benchmark::State& s) { run(s, "newton", "sparselu"); }
static void BM_LoadedCeres(benchmark::State& s) { run(s, "ceres", "umfpack"); }
BENCHMARK(BM_LoadedNewtonUmfpack)->Arg(96)->Arg(192)->Arg(384)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_LoadedNewtonSparseLU)->Arg(96)->Arg(192)->Arg(384)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_LoadedCeres)->Arg(96)->Arg(192)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_MAIN();
