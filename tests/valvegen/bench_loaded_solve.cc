// Loaded design solve (valvegen-spec.md §2, continuation 0 -> -60 mmHg) of the 1.57d case at
// N = 96, 192, 384, Ceres (the default) beside the Newton path with Eigen SparseLU and with
// UMFPACK: one line per (method, N), the three methods of each N one after another.
#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>

#include "valvegen/design_stage.h"

using namespace hv::valvegen;

namespace {
struct Method {
  const char* label;
  const char* method;
  const char* newton_linear;
};
constexpr Method kMethods[] = {
    {"ceres", "ceres", "sparselu"},
    {"newton/sparselu", "newton", "sparselu"},
    {"newton/umfpack", "newton", "umfpack"},
};

void BM_LoadedSolve(benchmark::State& state) {
  spdlog::set_level(spdlog::level::warn);
  const Method& m = kMethods[state.range(0)];
  ValveCase c;
  c.N = int(state.range(1));
  c.design.c_circ_dec = 2.9;
  c.design.c_rad_dec = 1.3;
  c.design.c_circ_dec_annulus = 1.8;
  c.solver.method = m.method;
  c.solver.linear_solver = m.newton_linear;
  state.SetLabel(m.label);
  for (auto _ : state) {
    DesignResult d = solve_design(c);
    benchmark::DoNotOptimize(d.residual);
    state.counters["iterations"] = d.report.iterations;
    if (!(d.residual < 1e-3)) state.SkipWithError("loaded solve did not reach 1e-3 dyn");
  }
}
}  // namespace

BENCHMARK(BM_LoadedSolve)
    ->ArgNames({"method", "N"})
    ->ArgsProduct({{0, 1, 2}, {96, 192, 384}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_MAIN();
