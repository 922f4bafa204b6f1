// aortagen: an idealized aortic root + ascending aorta for the aortic FSI case.
//
//   aortagen [CONFIG.yaml] -o DIR [--sinus-lobes 0|2|3] [--straight] [--spacing-cm H]
//            [--print-config] [--version]
//
// Writes into DIR: aorta.stl (open wall, binary STL through assimp), aorta_capped.stl
// (closed lumen), aorta_inlet.vertex / aorta_outlet.vertex (the rings, IBAMR vertex format,
// cm, box coordinates), config.yaml (resolved parameters) and vessel.yaml (surface and ring
// files, annulus frame, LVOT/STJ planes for the metrics, the box faces of the openings).
// CONFIG.yaml holds one mapping `aorta:` (tools/aortagen/aorta_geometry.h, params/vessels/).
// Bad YAML or flags: one line naming file:line:col and key, exit 2, nothing written.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "common/cli.h"
#include "common/errors.h"
#include "common/params.h"
#include "tools/aortagen/aorta_geometry.h"
#include "tools/aortagen/vessel_manifest_writer.h"

int main(int argc, char** argv) {
  CLI::App app{"aortagen: idealized aortic root + ascending aorta (STL, rings, vessel.yaml)"};
  app.footer(hv::kExitCodesHelp);
  std::string config, out_dir;
  int lobes = -1;
  bool straight = false, print_config = false;
  double spacing = 0;
  app.add_option("config", config, "parameter file with an `aorta:` mapping (optional)");
  app.add_option("-o,--output", out_dir, "output folder")->required();
  app.add_option("--sinus-lobes", lobes, "sinus bulges: 0, 2 or 3 (overrides the file)");
  app.add_flag("--straight", straight, "no bend (bend_angle_deg = 0)");
  app.add_option("--spacing-cm", spacing, "mesh spacing, cm (overrides the file)");
  app.add_flag("--print-config", print_config, "print the resolved parameters and exit");
  app.set_version_flag("--version", std::string(hv::version_string()));
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "aortagen: error: " << e.what() << std::endl;
    return hv::kExitBadInput;
  }
  return hv::run_guarded("aortagen", [&]() {
    using hv::aortagen::AortaParams;
    std::string yaml = config.empty() ? std::string("aorta: {}\n") : std::string();
    hv::ParamMap root = config.empty() ? hv::ParamMap::load_string(yaml, "<defaults>")
                                       : hv::ParamMap::load_file(config);
    AortaParams p;
    {
      auto m = root.has("aorta") ? root.map("aorta") : hv::ParamMap::load_string("{}", root.file());
      p = AortaParams::from_params(m);
      m.done();
    }
    root.done();
    if (lobes >= 0) {
      if (lobes != 0 && lobes != 2 && lobes != 3)
        throw hv::InputError("--sinus-lobes: must be 0, 2 or 3");
      p.sinus_lobes = lobes;
    }
    if (straight) p.bend_angle_deg = 0;
    if (spacing != 0) {
      if (!(spacing >= 1e-3 && spacing <= 1))
        throw hv::InputError("--spacing-cm: must be in [0.001, 1]");
      p.spacing_cm = spacing;
    }
    p.validate(config.empty() ? "aortagen" : config);
    std::string resolved = root.resolved_yaml();
    resolved += "# flags: sinus_lobes " + std::to_string(p.sinus_lobes) + ", bend_angle_deg " +
                std::to_string(p.bend_angle_deg) + ", spacing_cm " + std::to_string(p.spacing_cm) +
                "\n";
    std::cerr << "aortagen " << hv::version_string() << "\n" << resolved;
    if (print_config) return 0;
    const auto a = hv::aortagen::build_aorta(p);
    const std::string sha = config.empty() ? "" : hv::sha256_file(config);
    hv::aortagen::write_outputs(out_dir, a, p, {}, config, sha, resolved);
    std::fprintf(
        stderr, "aortagen: %zu vertices, %zu triangles, %d ring points, centreline %.3f cm -> %s\n",
        a.wall.vertices.size(), a.wall.triangles.size(), a.n_theta, a.length_cm, out_dir.c_str());
    return 0;
  });
}
