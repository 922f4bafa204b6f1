// fsirun - incompressible Navier-Stokes (+ immersed boundary) on a uniform MAC grid in a box.
//
//   fsirun RUN.yaml -o DIR [--resume | --overwrite] [--print-config] [--threads n] [-v]
//          [--vtk-raw] [--version]
//   fsirun RUN.yaml --export-ibamr DIR [--overwrite]   (the case as an IBAMR input deck)
//
// RUN.yaml is described in fsirun/run/run_file.h (box, faces with openings, fluid, initial
// condition, body force, damping, time, pressure solver, structures, the aortic case); the run
// itself in fsirun/run/fsi_run.h. The whole input
// is validated first: a bad file or flag gives one line naming file:line:col and key, exit 2,
// and nothing is written. Writes DIR/config.yaml (resolved, with the version), DIR/series.csv,
// DIR/fields/*.vti + DIR/fields.pvd (p in dyn/cm^2, cell-averaged u in cm/s), DIR/run.log,
// and prints a timing table (ns per cell-step by stage). Exit codes: 0 ok, 2 bad input,
// 3 a solve did not converge, 4 a run guard tripped (NaN, CFL > 1, marker left the box).
//
// Example: fsirun params/fsi/tests/channel.yaml -o out/runs/channel
#include <CLI/CLI.hpp>
#include <iostream>

#include "common/cli.h"
#include "common/errors.h"
#include "fsirun/run/fsi_run.h"
#include "fsirun/run/ibamr_export.h"

int main(int argc, char** argv) {
  return hv::run_guarded("fsirun", [&]() {
    hv::fsi::DriverOptions opt;
    CLI::App app{"fsirun: Navier-Stokes + immersed boundary in a box"};
    app.footer(hv::kExitCodesHelp);
    app.add_option("config", opt.config_path, "run description (YAML)")->required();
    app.add_option("-o,--output,--out", opt.out_dir,
                   "output folder (one fsirun at a time; a folder with an earlier run needs "
                   "--resume or --overwrite)");
    app.add_flag("--print-config", opt.print_config, "print the resolved configuration and exit");
    app.add_option("--threads", opt.threads,
                   "OpenMP threads, at least 1 (default: OMP_NUM_THREADS); more than the "
                   "processors available are reduced to them, with a warning")
        ->check(CLI::Validator(
            [](std::string& v) {
              return v.find_first_not_of("0123456789") == std::string::npos && v.size() < 10 &&
                             std::stoi(v) >= 1
                         ? std::string()
                         : v + " is not a thread count (a whole number >= 1)";
            },
            "INT>=1"));
    auto* res = app.add_flag("--resume", opt.resume,
                             "aortic case: continue from the last checkpoint in DIR/checkpoints");
    app.add_flag("--overwrite", opt.overwrite, "replace the outputs of an earlier run in DIR")
        ->excludes(res);
    std::string ibamr_dir;
    app.add_option("--export-ibamr", ibamr_dir,
                   "aortic case: write it as an IBAMR input deck with its structure files into "
                   "this folder, run nothing (fsirun/run/ibamr_export.h)")
        ->excludes(res);
    app.add_flag("-v,--verbose", opt.verbose, "debug log: one solver report per step");
    app.add_flag("--vtk-raw", opt.vtk_raw,
                 "write the .vti/.vtp frames uncompressed (default: zlib-compressed VTK XML)");
    app.add_flag_callback("--version", [] {
      std::cout << hv::version_string() << "\n";
      throw CLI::Success();
    });
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::Success&) {
      return hv::kExitOk;
    } catch (const CLI::ParseError& e) {
      throw hv::InputError(std::string("command line: ") + e.what());
    }
    if (opt.threads > 0) opt.threads = hv::threads_for("fsirun", opt.threads);
    if (!ibamr_dir.empty())
      return hv::fsi::run_export_ibamr(opt.config_path, ibamr_dir, opt.overwrite);
    if (!opt.print_config && opt.out_dir.empty())
      throw hv::InputError("command line: -o DIR is required");
    return hv::fsi::FsiRun(opt).run();
  });
}
