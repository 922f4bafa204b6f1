// fsirun_ib_shell: runs an IB test problem from a YAML file (grid, fluid, time, structures)
// with the Navier-Stokes solver and prints one row per report step: step, t (s), max |u|
// (cm/s), Lagrangian energy (erg), kinetic energy (erg); then seconds per step and the IB
// stage table. Used for the shell benchmark of shared/bench/README.md
// (params/fsi/ib_tests/shell_*.yaml) until the fsirun driver reads the same problems.
//
//   fsirun_ib_shell params/fsi/ib_tests/shell_32.yaml RUN_DIR [--steps N]
//
// Structure directories are relative to RUN_DIR. Bad input: one line, exit 2, nothing written.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "common/cli.h"
#include "common/errors.h"
#include "common/params.h"
#include "fsirun/fluid/boundary_conditions.h"
#include "fsirun/fluid/navier_stokes.h"
#include "fsirun/ib/ib_method.h"

int main(int argc, char** argv) {
  return hv::run_guarded("fsirun_ib_shell", [&]() -> int {
    if (argc < 3) throw hv::InputError("usage: fsirun_ib_shell PROBLEM.yaml RUN_DIR [--steps N]");
    const std::string yaml = argv[1], run_dir = argv[2];
    long steps_override = -1;
    for (int a = 3; a < argc; ++a) {
      if (std::strcmp(argv[a], "--steps") == 0 && a + 1 < argc)
        steps_override = std::stol(argv[++a]);
      else
        throw hv::InputError(std::string("unknown argument '") + argv[a] + "'");
    }
    auto root = hv::ParamMap::load_file(yaml);
    hv::fsi::MacGrid g;
    auto gm = root.map("grid");
    const auto cells = gm.numbers("cells", 3, hv::Range::at_least(1));
    const auto lo = gm.numbers("lo_cm", std::vector<double>{0, 0, 0});
    g.h = gm.number("h_cm", hv::Range::positive());
    if (lo.size() != 3) gm.fail("lo_cm", "needs 3 numbers", "[x, y, z]");
    if (!gm.boolean("periodic", true))
      gm.fail("periodic", "this runner supports the periodic box only", "true");
    gm.done();
    for (int e = 0; e < 3; ++e) {
      g.n[e] = int(cells[e]);
      g.lo[e] = lo[e];
      g.periodic[e] = true;
    }
    auto fm = root.map("fluid");
    hv::fsi::FluidProperties props;
    props.rho = fm.number("rho", 1.0, hv::Range::positive());
    props.mu = fm.number("mu", 0.04, hv::Range::positive());
    // explicit (AB2, nu dt/h^2 <= 1/12) | crank_nicolson (the 128^3 benchmark: nu dt/h^2 = 0.128)
    props.crank_nicolson =
        fm.choice("viscous", "explicit", {"explicit", "crank_nicolson"}) == "crank_nicolson";
    fm.done();
    auto tm = root.map("time");
    const double dt = tm.number("dt_s", hv::Range::positive());
    long steps = tm.integer("steps", hv::Range::at_least(1));
    const long every = tm.integer("report_every", 10, hv::Range::at_least(1));
    tm.done();
    std::array<hv::fsi::FaceCondition, 6> faces;
    for (auto& f : faces) f.kind = hv::fsi::FaceKind::kPeriodic;
    hv::fsi::BoxBoundary bc(g, faces);
    hv::fsi::NavierStokes fluid(g, bc, props);
    auto ib = hv::fsi::ib::IBMethod::from_params(root, fluid, run_dir);
    root.done();
    if (steps_override > 0) steps = steps_override;

    std::printf("# %s\n# resolved configuration (%s):\n", hv::version_string(), yaml.c_str());
    std::printf("%s\n", root.resolved_yaml().c_str());
    std::printf("# %zu markers, %d x %d x %d cells, h %.6g cm, dt %.6g s, %ld steps\n",
                ib->n_markers(), g.n[0], g.n[1], g.n[2], g.h, dt, steps);
    std::printf("step,t_s,max_u_cm_per_s,lagrangian_energy_erg,kinetic_energy_erg\n");
    std::printf("%d,%.6e,%.6e,%.6e,%.6e\n", 0, 0.0, fluid.max_velocity(), ib->energy(),
                fluid.kinetic_energy());
    const auto t0 = std::chrono::steady_clock::now();
    for (long n = 1; n <= steps; ++n) {
      ib->step(fluid, dt);
      if (n % every == 0 || n == steps)
        std::printf("%ld,%.6e,%.6e,%.6e,%.6e\n", n, fluid.time(), fluid.max_velocity(),
                    ib->energy(), fluid.kinetic_energy());
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("# %.4f s per step (%.1f ns per cell-step), %ld steps, wall %.2f s\n", wall / steps,
                wall / steps / double(g.n_cells()) * 1e9, steps, wall);
    std::printf("%s", ib->timing_table().c_str());
    return 0;
  });
}
