// valvemetrics: the paper's metrics of one fsirun run directory (fsi-spec.md §5).
//
//   valvemetrics RUN_DIR [--config params/metrics/default.yaml] [-o RUN_DIR/metrics.yaml]
//
// Reads RUN_DIR/{run_info.yaml, series.csv, fields.pvd, lagrangian.pvd} and the valve
// manifest named in run_info.yaml, and writes metrics.yaml (atomically):
//   systole:  orifice area (inversion + CGAL alpha shape, §5.3) at the frame nearest
//             1.484166 s; mean gradient over the field frames in (1.42, 1.52] s and peak
//             gradient over (0.8, 1.6] s, from lumen plane slices at the LVOT and STJ (§5.2);
//             stroke, net and regurgitant volume from Q_outlet (§5.1)
//   diastole: per leaflet G_h, G_h/r, billow, E_h, E_h,min, ratios, F, F/d at the frame
//             nearest 1.28805 s (§5.4)
// All windows and frame times come from the config (defaults: the reference's).
// Exit codes: 0 ok, 2 bad input (bad YAML key, missing file or frame, run too short for a
// window; one line naming the file, nothing written), 1 other failure.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "common/cli.h"
#include "common/errors.h"
#include "common/logging.h"
#include "tools/valvemetrics/metrics_config.h"
#include "tools/valvemetrics/metrics_yaml.h"
#include "tools/valvemetrics/run_metrics.h"

int main(int argc, char** argv) {
  return hv::run_guarded("valvemetrics", [&]() -> int {
    CLI::App app{
        "valvemetrics: orifice area, gradients, stroke volume and leaflet morphology of a run"};
    app.footer(hv::kExitCodesHelp);
    std::string run_dir, config_path, out_path;
    bool print_config = false;
    app.add_option("RUN_DIR", run_dir, "fsirun run directory")->required();
    app.add_option("--config", config_path,
                   "metrics config YAML (default: built-in reference values)");
    app.add_option("-o,--output", out_path, "output file (default RUN_DIR/metrics.yaml)");
    app.add_flag("--print-config", print_config, "print the resolved config and exit");
    app.set_version_flag("--version", std::string(hv::version_string()));
    try {
      app.parse(argc, argv);
    } catch (const CLI::Success& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      throw hv::InputError(std::string("command line: ") + e.what());
    }
    hv::setup_logging();
    hv::metrics::MetricsConfig cfg = config_path.empty()
                                         ? hv::metrics::default_metrics_config()
                                         : hv::metrics::load_metrics_config(config_path);
    if (print_config) {
      std::cout << cfg.resolved_yaml << "\n";
      return 0;
    }
    if (out_path.empty()) out_path = (std::filesystem::path(run_dir) / "metrics.yaml").string();
    spdlog::info("{}", hv::version_string());
    spdlog::info("config {}:\n{}", cfg.source, cfg.resolved_yaml);
    hv::metrics::RunMetrics r = hv::metrics::compute_run_metrics(run_dir, cfg);
    hv::metrics::write_metrics_yaml(out_path, r, cfg);
    spdlog::info("wrote {}", out_path);
    return 0;
  });
}
