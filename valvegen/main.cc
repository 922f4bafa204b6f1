// valvegen CASE.yaml -o DIR [--N n] [--threads n] [--print-config] [--export stl,ply,obj]
//          [--overwrite] [--version]
//
// Generates one valve directory (architecture.md "Valve directory"). Everything is validated
// before any work; the directory is assembled under DIR.tmp-<pid> and renamed to DIR at the end,
// so a failed run (bad input: exit 2, no convergence: exit 3) leaves nothing behind.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "common/atomic_file.h"
#include "common/cli.h"
#include "common/errors.h"
#include "valvegen/ipopt_target_solve.h"
#include "valvegen/pipeline.h"
#include "valvegen/resource_estimate.h"
#include "valvegen/valve_case.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  return hv::run_guarded("valvegen", [&]() -> int {
    CLI::App app{"valvegen: true-bicuspid aortic valve generator (valvegen-spec.md)"};
    app.footer(hv::kExitCodesHelp);
    std::string case_file, out_dir, exports;
    long long N = 0;
    bool print_config = false, overwrite = false;
    app.add_option("case", case_file, "valve case YAML (params/valves/*.yaml)")->required();
    app.add_option("-o,--output", out_dir, "output valve directory");
    auto* n_opt =
        app.add_option("--N", N, "mesh size N (multiple of 12 in [12, 4096]), overrides the file");
    app.add_flag("--print-config", print_config, "print the resolved configuration and exit");
    app.add_option("--export", exports, "inspection meshes through assimp: any of stl,ply,obj");
    app.add_flag("--overwrite", overwrite, "replace DIR if it exists");
    int threads = 1;
    app.add_option("--threads", threads,
                   "threads of the Ceres solves, at least 1 (default 1); more than the processors "
                   "available are reduced to them, with a warning")
        ->check(CLI::Range(1, 1000000));
    app.set_version_flag("--version", std::string(hv::version_string()));
    try {
      app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --version
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      throw hv::InputError(std::string("command line: ") + e.what());
    }
    std::optional<long long> N_flag;
    if (n_opt->count() > 0) N_flag = N;
    hv::valvegen::ValveCase vc = hv::valvegen::load_valve_case(case_file, N_flag);
    vc.solver.threads = hv::threads_for("valvegen", threads);
    const auto formats = hv::valvegen::parse_export_formats(exports);
    if (print_config) {
      std::printf("# %s\n%s\n", hv::version_string(), vc.resolved_yaml.c_str());
      return 0;
    }
    if (out_dir.empty()) throw hv::InputError("command line: -o DIR is required");
    if (fs::exists(out_dir) && !overwrite)
      throw hv::InputError("command line: -o " + out_dir +
                           ": exists (use --overwrite to replace it)");
    if (fs::exists(out_dir) && !fs::is_directory(out_dir))
      throw hv::InputError("command line: -o " + out_dir + ": exists and is not a directory");

    // The folder that receives DIR must take the valve before minutes of solving are spent.
    hv::require_writable_folder(fs::absolute(fs::path(out_dir)).parent_path().string(),
                                hv::valvegen::valve_directory_bytes(vc.N));

    std::printf("valvegen %s\n# resolved configuration of %s\n%s\n", hv::version_string(),
                case_file.c_str(), vc.resolved_yaml.c_str());
    std::fflush(stdout);
    if (vc.targets) {  // design to targets (issue 8): the coefficients found replace the case's;
      const auto tr = hv::valvegen::design_to_targets(vc, *vc.targets);  // out of reach: the
      vc.design = tr.coefficients;                                       // closest valve is
      hv::valvegen::run_pipeline(vc, out_dir, formats, overwrite);       // written, then exit 3
      hv::valvegen::record_targets_in_manifest(out_dir, *vc.targets, tr);
      hv::valvegen::require_reached(tr);
      return 0;
    }
    hv::valvegen::run_pipeline(vc, out_dir, formats, overwrite);
    return 0;
  });
}
