// valvegen_loaded_timing: wall time of the loaded design solve (valvegen-spec.md §2, continuation
// 0 -> -60 mmHg) with Ceres against the Newton path, in alternating pairs so that both see the
// same load on a shared machine.
//
//   valvegen_loaded_timing [CASE.yaml] [--N 96,192,384] [--rounds 5] [--newton-linear sparselu]
//       [--ceres-linear sparse_normal_cholesky] [--trust-region levenberg_marquardt]
//       [--radius 1e16] [--sparse-library suite_sparse]
//       [--no-jacobi] [--dogleg-no-lm-term] [--cholmod-openmp] [--threads 1] [--only ceres|newton]
//
// Each round solves the case once with Newton and once with Ceres at every N (the order of the
// pair alternates between rounds). Prints one line per solve, then per N the median wall times,
// their ratio Ceres / Newton, the iterations and the largest node distance between the two
// loaded states.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <map>
#include <vector>

#include "valvegen/design_stage.h"

using namespace hv::valvegen;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"valvegen_loaded_timing: Ceres vs Newton on the loaded design solve"};
  std::string case_file = std::string(SOURCE_ROOT) + "/params/valves/bicuspid_1.57d.yaml";
  std::vector<int> Ns{96, 192, 384};
  int rounds = 5, threads = 1;
  CeresSettings cs;
  std::string newton_linear = "sparselu";
  bool no_jacobi = false;
  std::string only;
  app.add_option("case", case_file, "valve case YAML (default bicuspid_1.57d)");
  app.add_option("--N", Ns, "mesh sizes")->delimiter(',');
  app.add_option("--rounds", rounds, "alternating Newton/Ceres pairs per N");
  app.add_option("--newton-linear", newton_linear, "Newton sparse LU: sparselu | umfpack");
  app.add_option("--ceres-linear", cs.linear_solver,
                 "sparse_normal_cholesky | sparse_schur | iterative_schur | cgnr");
  app.add_option("--sparse-library", cs.sparse_library, "suite_sparse | eigen_sparse | cx_sparse");
  app.add_option("--trust-region", cs.trust_region, "levenberg_marquardt | dogleg");
  app.add_option("--radius", cs.initial_radius, "initial trust-region radius (Jacobi-scaled)");
  app.add_option("--only", only, "run one method only (ceres | newton), e.g. under a profiler");
  app.add_flag("--no-jacobi", no_jacobi, "Ceres without Jacobi scaling");
  bool no_lm_term = false;
  app.add_flag("--dogleg-no-lm-term", no_lm_term,
               "dogleg without the Levenberg-Marquardt term in its Gauss-Newton step");
  app.add_flag("--cholmod-openmp", cs.cholmod_openmp, "let CHOLMOD run its OpenMP team");
  app.add_option("--threads", threads, "Ceres threads");
  CLI11_PARSE(app, argc, argv);
  cs.jacobi_scaling = !no_jacobi;
  cs.dogleg_lm_term = !no_lm_term;
  spdlog::set_level(spdlog::level::warn);

  struct Times {
    std::vector<double> newton, ceres, newton_cpu, ceres_cpu;
    int newton_its = 0, ceres_its = 0;
    double max_dx = 0.0;
  };
  std::map<int, Times> table;
  for (int round = 0; round < rounds; ++round) {
    for (int N : Ns) {
      ValveCase c = load_valve_case(case_file, N);
      c.solver.linear_solver = newton_linear;
      c.solver.ceres = cs;
      c.solver.threads = threads;
      Times& t = table[N];
      std::vector<Vec3> X[2];
      for (int k = 0; k < 2; ++k) {
        const bool ceres = (k + round) % 2 == 0;
        c.solver.method = ceres ? "ceres" : "newton";
        if (!only.empty() && only != c.solver.method) continue;
        const auto t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        const DesignResult d = solve_design(c);
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
        (ceres ? t.ceres : t.newton).push_back(s);
        (ceres ? t.ceres_cpu : t.newton_cpu).push_back(cpu);
        (ceres ? t.ceres_its : t.newton_its) = d.report.iterations;
        X[ceres ? 1 : 0] = d.mesh->X;
        std::printf(
            "round %d N %d %-6s %7.3f s wall %7.3f s cpu  %3d its  %2d solves  |F| %.2e dyn\n",
            round, N, c.solver.method.c_str(), s, cpu, d.report.iterations, d.report.solves,
            d.residual);
        std::fflush(stdout);
      }
      for (size_t i = 0; i < std::min(X[0].size(), X[1].size()); ++i)
        t.max_dx = std::max(t.max_dx, (X[0][i] - X[1][i]).norm());
    }
  }
  std::printf(
      "\nmedians of %d rounds, wall (cpu) seconds; Ceres: %s, %s (%s), radius %g, jacobi %d, "
      "dogleg LM term %d, CHOLMOD OpenMP %d, %d thread(s)\n"
      "| N | Newton (%s) | Ceres | Ceres / Newton wall (cpu) | its N/C | max |dX| cm |\n"
      "|---|---|---|---|---|---|\n",
      rounds, cs.trust_region.c_str(), cs.linear_solver.c_str(), cs.sparse_library.c_str(),
      cs.initial_radius, int(cs.jacobi_scaling), int(cs.dogleg_lm_term), int(cs.cholmod_openmp),
      threads, newton_linear.c_str());
  for (const auto& [N, t] : table) {
    if (t.newton.empty() || t.ceres.empty()) continue;
    const double n = median(t.newton), c = median(t.ceres);
    const double nc = median(t.newton_cpu), cc = median(t.ceres_cpu);
    std::printf("| %d | %.3f (%.3f) | %.3f (%.3f) | %.2f (%.2f) | %d / %d | %.1e |\n", N, n, nc, c,
                cc, c / n, cc / nc, t.newton_its, t.ceres_its, t.max_dx);
  }
  return 0;
}
