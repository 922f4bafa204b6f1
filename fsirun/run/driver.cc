#include "fsirun/run/driver.h"

#include <omp.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "common/atomic_file.h"
#include "common/cli.h"
#include "common/errors.h"
#include "common/logging.h"
#include "common/params.h"
#include "common/progress.h"
#include "common/vtk_xml.h"
#include "fsirun/fluid/cell_velocity.h"
#include "fsirun/fluid/damping.h"
#include "fsirun/fluid/navier_stokes.h"
#include "fsirun/run/aortic_run.h"
#include "fsirun/run/run_config.h"
#include "fsirun/run/run_folder.h"

#include "fsirun/ib/ib_method.h"
#include "fsirun/ib/structure_polydata.h"

namespace hv::fsi {

namespace {

using Clock = std::chrono::steady_clock;

void set_initial_condition(const RunConfig& c, NavierStokes& ns) {
  const MacGrid& g = ns.grid();
  auto& u = ns.mutable_state().u;
  if (c.initial == "uniform") {
    for (int d = 0; d < 3; ++d) std::fill(u.c[d].begin(), u.c[d].end(), c.initial_velocity[d]);
  } else if (c.initial == "taylor_green") {
    // u = A sin(kx x) cos(ky y), v = -A (kx/ky) cos(kx x) sin(ky y) over the box (2-D, x-y).
    const double kx = 2 * M_PI / (g.n[0] * g.h), ky = 2 * M_PI / (g.n[1] * g.h);
    for (int d = 0; d < 2; ++d) {
      const auto m = g.face_dims(d);
      for (int k = 0; k < m[2]; ++k)
        for (int j = 0; j < m[1]; ++j)
          for (int i = 0; i < m[0]; ++i) {
            const auto x = g.face_position(d, i, j, k);
            const double sx = x[0] - g.lo[0], sy = x[1] - g.lo[1];
            u.c[d][g.face_index(d, i, j, k)] =
                d == 0 ? c.initial_amplitude * std::sin(kx * sx) * std::cos(ky * sy)
                       : -c.initial_amplitude * kx / ky * std::cos(kx * sx) * std::sin(ky * sy);
          }
    }
  }
  ns.apply_velocity_conditions(u);
  ns.mutable_state().p.assign(g.n_cells(), 0.0);
}

struct Series {
  std::string header;
  std::string rows;
};

std::string series_header(const NavierStokes& ns) {
  std::string h = "step,t_s,max_u_cm_per_s,kinetic_energy_erg,max_div_per_s,pressure_iterations";
  for (int f = 0; f < 6; ++f) {
    if (ns.grid().periodic[f / 2]) continue;
    h += std::string(",flux_") + face_name(f) + "_ml_per_s";
    const auto& fc = ns.boundary().face(f);
    if (fc.kind == FaceKind::kMixed)
      for (const auto& o : fc.openings)
        h += std::string(",flux_") + face_name(f) + "_" + o.name + "_ml_per_s";
  }
  return h + "\n";
}

std::string series_row(const NavierStokes& ns) {
  std::ostringstream r;
  r.precision(10);
  r << ns.state().step << "," << ns.time() << "," << ns.max_velocity() << "," << ns.kinetic_energy()
    << "," << ns.max_divergence() << "," << ns.last_pressure_report().iterations;
  for (int f = 0; f < 6; ++f) {
    if (ns.grid().periodic[f / 2]) continue;
    r << "," << ns.face_flux(f);
    const auto& fc = ns.boundary().face(f);
    if (fc.kind == FaceKind::kMixed)
      for (size_t o = 0; o < fc.openings.size(); ++o) r << "," << ns.face_flux(f, int(o));
  }
  r << "\n";
  return r.str();
}

void write_fields(const std::string& path, const NavierStokes& ns) {
  const MacGrid& g = ns.grid();
  vtk::ImageData im;
  im.origin = g.lo;
  im.spacing = {g.h, g.h, g.h};
  im.cells = g.n;
  im.cell_data.push_back({"p_dyn_per_cm2", 1, ns.pressure(), true});
  im.cell_data.push_back({"u_cm_per_s", 3, cell_centred_velocity(ns), true});
  vtk::write_vti(path, im);
}

std::string timing_table(const StageTimes& t, double output_s, double total_s, size_t cells,
                         long steps) {
  const double per = 1e9 / (double(cells) * double(std::max(1L, steps)));
  char buf[160];
  std::string s = "timing (ns per cell-step, " + std::to_string(steps) + " steps, " +
                  std::to_string(cells) + " cells)\n";
  auto line = [&](const char* name, double sec) {
    std::snprintf(buf, sizeof buf, "  %-22s %10.2f ns  %8.3f ms/step\n", name, sec * per,
                  1e3 * sec / std::max(1L, steps));
    s += buf;
  };
  line("ghost fill", t.ghosts);
  if (t.convection * per >= 0.05) line("convection", t.convection);  // else fused into the next
  const bool div_fused = t.divergence == 0.0;  // taken inside the momentum pass (navier_stokes.cc)
  line((std::string(t.convection * per >= 0.05 ? "viscous+update" : "convection+viscous") +
        (div_fused ? "+divergence" : ""))
           .c_str(),
       t.viscous);
  if (!div_fused) line("divergence", t.divergence);
  line("pressure solve", t.pressure);
  line("projection", t.projection);
  line("output", output_s);
  line("other (IB, guards)", total_s - t.total() - output_s);
  line("total", total_s);
  std::snprintf(buf, sizeof buf, "  pressure iterations: %ld total, %.2f per step\n",
                t.pressure_iterations, double(t.pressure_iterations) / std::max(1L, steps));
  s += buf;
  return s;
}

}  // namespace

int run_fsirun(const DriverOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  // 1. Validate everything before writing anything.
  ParamMap root = ParamMap::load_file(opt.config_path);
  if (root.has("circulation")) return run_aortic(opt, root, /*resume=*/false);  // aortic_run.h
  RunConfig cfg = read_run_config(root);
  BoxBoundary bc(cfg.grid, cfg.faces);
  NavierStokes ns(cfg.grid, bc, cfg.fluid, cfg.pressure);
  ns.set_constant_force(cfg.body_force);
  if (cfg.damping) {
    const auto& d = *cfg.damping;
    const DampingField k = damping_outside_cylinder(cfg.grid, d.axis, d.centre, d.radius,
                                                    d.kappa_factor * cfg.fluid.rho / cfg.dt);
    for (int c = 0; c < 3; ++c) ns.set_damping(c, k[c]);
  }
  set_initial_condition(cfg, ns);
  std::unique_ptr<ib::IBMethod> ib;
  std::vector<std::string> held_log;
  if (cfg.has_structures) ib = ib::IBMethod::from_params(root, ns, cfg.base_dir);
  if (ib && !ib->held_structures().empty()) {
    DampingField k = ns.damping();
    held_log = ib::apply_held_damping(*ib, cfg.fluid.rho, cfg.dt, k);
    for (int c = 0; c < 3; ++c) ns.set_damping(c, k[c]);
  }
  root.done();
  const std::string resolved = root.resolved_yaml();
  if (opt.print_config) {
    std::cout << "# " << version_string() << "\n" << resolved << "\n";
    return kExitOk;
  }
  if (opt.out_dir.empty()) throw InputError("fsirun: -o DIR is required");
  const RunFolder folder = RunFolder::claim(opt.out_dir, false, opt.overwrite);

  // 2. Echo and create the output.
  make_directories(opt.out_dir + "/fields");
  setup_logging(opt.out_dir + "/run.log", opt.verbose);
  spdlog::info("{} - fsirun {}", version_string(), opt.config_path);
  spdlog::info("resolved configuration:\n{}", resolved);
  for (const auto& l : held_log) spdlog::info("{}", l);
  write_file_atomic(opt.out_dir + "/config.yaml",
                    "# " + std::string(version_string()) + "\n" + resolved + "\n");
  const size_t cells = cfg.grid.n_cells();
  spdlog::info("pressure solve: {}", ns.pressure_solver().description());
  spdlog::info("grid {} x {} x {} = {} cells, h = {} cm, dt = {} s, {} steps, {} threads",
               cfg.grid.n[0], cfg.grid.n[1], cfg.grid.n[2], cells, cfg.grid.h, cfg.dt, cfg.steps,
               omp_get_max_threads());

  // 3-4. Time stepping.
  Series series{series_header(ns), ""};
  vtk::Collection pvd, lagrangian_pvd;
  if (ib) make_directories(opt.out_dir + "/lagrangian");
  double output_s = 0.0;
  auto output = [&]() {
    const auto t0 = Clock::now();
    series.rows += series_row(ns);
    write_file_atomic(opt.out_dir + "/series.csv", series.header + series.rows);
    char name[64];
    std::snprintf(name, sizeof name, "fields/fields_%08ld.vti", ns.state().step);
    write_fields(opt.out_dir + "/" + name, ns);
    pvd.add(ns.time(), name);
    pvd.write(opt.out_dir + "/fields.pvd");
    // The structures' markers at the same steps: lagrangian/<name>_<step>.vtp (springs as lines).
    if (ib) {
      for (size_t si = 0; si < ib->structures().size(); ++si) {
        const auto& r = ib->structures()[si];
        std::snprintf(name, sizeof name, "_%08ld.vtp", ns.state().step);
        const std::string file = "lagrangian/" + r.name + name;
        vtk::write_vtp(opt.out_dir + "/" + file, ib::structure_polydata(*ib, si, r.spring_lines));
        lagrangian_pvd.add(ns.time(), file);
      }
      lagrangian_pvd.write(opt.out_dir + "/lagrangian.pvd");
    }
    output_s += std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const auto t_start = Clock::now();
  output();
  Progress progress("fsirun", double(cfg.steps), "steps");
  for (long s = 0; s < cfg.steps; ++s) {
    if (ib)
      ib->step(ns, cfg.dt);
    else
      ns.advance(cfg.dt);
    const auto& rep = ns.last_pressure_report();
    spdlog::debug("step {} t {:.6e} s: pressure {} iterations, rel. residual {:.2e}, {:.3f} ms",
                  ns.state().step, ns.time(), rep.iterations, rep.rel_residual, 1e3 * rep.seconds);
    const bool out_now =
        (cfg.output_every > 0 && ns.state().step % cfg.output_every == 0) || s + 1 == cfg.steps;
    if (out_now || s % 16 == 0) {
      const double umax = ns.max_velocity();
      if (!std::isfinite(umax))
        throw GuardError("non-finite velocity at step " + std::to_string(ns.state().step));
      const double cfl = umax * cfg.dt / cfg.grid.h;
      if (cfl > 1.0)
        throw GuardError("CFL " + std::to_string(cfl) + " > 1 at step " +
                         std::to_string(ns.state().step) + " (max |u| " + std::to_string(umax) +
                         " cm/s)");
      char status[96];
      std::snprintf(status, sizeof status, "t %.4e s, max|u| %.3e cm/s, CFL %.3f", ns.time(), umax,
                    cfl);
      progress.update(double(s + 1), status);
    }
    if (out_now) output();
  }
  const double total_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  progress.finish();

  // 5. Summary.
  const StageTimes& t = ns.times();
  spdlog::info("pressure solver: {} iterations in {} steps ({:.2f} per step), {:.3f} ms per solve",
               t.pressure_iterations, t.steps,
               double(t.pressure_iterations) / std::max(1L, t.steps),
               1e3 * t.pressure / std::max(1L, t.steps));
  spdlog::info("{}", timing_table(t, output_s, total_s, cells, t.steps));
  if (ib) spdlog::info("{}", ib->timing_table());
  return kExitOk;
}

}  // namespace hv::fsi
