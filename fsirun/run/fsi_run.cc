#include "fsirun/run/fsi_run.h"

#include <omp.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>

#include "common/atomic_file.h"
#include "common/cli.h"
#include "common/errors.h"
#include "common/logging.h"
#include "common/manifest.h"
#include "common/progress.h"
#include "common/structure_io.h"
#include "common/vtk_xml.h"
#include "fsirun/aortic/annulus_meter.h"
#include "fsirun/aortic/aortic_case.h"
#include "fsirun/aortic/checkpoint.h"
#include "fsirun/aortic/series_csv.h"
#include "fsirun/fluid/damping.h"
#include "fsirun/fluid/navier_stokes.h"
#include "fsirun/ib/damped_contact.h"
#include "fsirun/ib/ib_method.h"
#include "fsirun/ib/ring_meter.h"
#include "fsirun/ib/structure_polydata.h"
#include "fsirun/run/run_file.h"
#include "fsirun/run/run_folder.h"
#include "fsirun/run/run_outputs.h"
#include "fsirun/run/run_state.h"

namespace hv::fsi {

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

// SIGINT and SIGTERM set g_stop_signal while the run is stepping (the run then writes a
// checkpoint and stops); the previous handlers come back with the scope.
struct StopSignals {
  using Handler = void (*)(int);
  Handler old_int, old_term;
  StopSignals() {
    g_stop_signal = 0;
    old_int = std::signal(SIGINT, on_stop_signal);
    old_term = std::signal(SIGTERM, on_stop_signal);
  }
  ~StopSignals() {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
  }
};

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

[[noreturn]] void guard_fail(const std::string& what) {
  spdlog::error("{}", what);  // run.log; the outputs and checkpoints written so far stay valid
  throw GuardError(what);
}

// The valve's leaflets at their current positions against the damped outside of the vessel
// (fsirun/ib/damped_contact.h): one line per leaflet, and a warning where the upper halves of
// the leaflets put more than 1 % of their kernel weight on damped DOFs.
void log_valve_damped_contact(const ib::IBMethod& ib, const ValveManifest& vm,
                              const DampingField& kappa, double rho, double dt) {
  for (const auto& r : ib.structures()) {
    if (r.name != vm.name) continue;
    const std::vector<Eigen::Vector3d> X(ib.positions().begin() + long(r.begin),
                                         ib.positions().begin() + long(r.end));
    const std::vector<ib::Kernel> K(X.size(), r.kernel);
    const auto w = ib::damped_kernel_weight(ib.grid(), ib.ghost_rules(), X, K, kappa, rho, dt);
    const auto lc = ib::leaflet_damped_contact(w, 0, vm);
    for (size_t c = 0; c < lc.size(); ++c) {
      spdlog::info(
          "valve leaflet {} (rows k >= k_max/2): kernel weight on damped DOFs (kappa dt/rho >= 1): "
          "mean {:.2f} %, max {:.1f} %, {} of {} markers above 1 %",
          c, 100 * lc[c].mean, 100 * lc[c].max, lc[c].held, lc[c].markers);
      if (lc[c].mean > 0.01)
        spdlog::warn(
            "valve leaflet {} lies within the kernel reach of the damped outside of the vessel "
            "({:.1f} % of its upper half's kernel weight): the damping will hold it there. Give "
            "the root more room behind the open leaflets (sinuses, STJ) or use a finer grid.",
            c, 100 * lc[c].mean);
    }
  }
}

}  // namespace

// Everything the run holds between its stages.
struct FsiRun::State {
  std::optional<RunFile> file;
  std::unique_ptr<aortic::AorticCase> ac;  // absent: a box-only run
  std::unique_ptr<NavierStokes> ns;
  std::unique_ptr<ib::IBMethod> ib;
  DampingField kappa;
  std::vector<std::string> held_log;
  std::string resolved;
  std::optional<RunFolder> folder;
  std::string ckdir, wisdom_path;
  bool wisdom_loaded = false;
  std::optional<aortic::Checkpoint> ck;
  std::optional<ValveManifest> valve;  // the valve's manifest, read once
  std::string valve_dir;
  // Flow meters, lumen and frames (aortic case).
  std::vector<uint8_t> lumen;
  PlaneMeter meter;
  double annulus_r = 0.0;
  std::vector<size_t> ring_loop;
  std::optional<ib::RingMeter> ring_meter;
  std::vector<std::vector<std::array<long, 2>>> lines;  // springs as lines, per structure
  Frames fields, lagr;
  std::optional<aortic::SeriesCsv> series;
  // Box-only outputs.
  BoxSeries box_series;
  vtk::Collection box_pvd, box_lagrangian_pvd;
  // The step.
  long n = 0, step0 = 0;
  double t_n = 0.0, umax = 0.0, cfl = 0.0;
  double q_in = 0.0, q_out = 0.0, q_plane = 0.0, q_valve = 0.0;
  std::optional<Progress> progress;
  double output_s = 0.0, steps_s = 0.0;

  const RunConfig& cfg() const { return file->run; }
  bool aortic() const { return ac != nullptr; }
  long m() const { return n + 1; }
  bool last() const { return m() == cfg().steps; }
  bool field_step() const {
    return (cfg().output_every > 0 && m() % cfg().output_every == 0) || last();
  }
};

FsiRun::FsiRun(DriverOptions opt) : opt_(std::move(opt)), s_(std::make_unique<State>()) {}
FsiRun::~FsiRun() = default;

int FsiRun::run() {
  if (opt_.threads > 0) omp_set_num_threads(opt_.threads);
  read_inputs();
  mount_structures();
  s_->resolved = s_->file->done();
  if (print_config()) return kExitOk;
  open_outputs();
  restore_checkpoint();
  std::optional<StopSignals> signals;
  if (s_->aortic()) signals.emplace();
  const auto t_start = Clock::now();
  const double output_before_s = s_->output_s;  // the initial frames are not the steps' time
  int rc = kExitOk;
  while (s_->ns->state().step < s_->cfg().steps) {
    s_->n = s_->ns->state().step;
    s_->t_n = s_->ns->time();
    set_boundary_pressures();
    advance();
    check_guards();
    measure_flows();
    update_windkessel();
    write_outputs();
    write_checkpoint();
    report_progress();
    if (stop_requested()) {
      rc = 128 + int(g_stop_signal);
      break;
    }
  }
  s_->steps_s = seconds_since(t_start);
  s_->output_s -= output_before_s;
  s_->progress->finish();
  if (s_->series) s_->series->sync();
  report_times();
  return rc;
}

// --- read the inputs ---------------------------------------------------------------------------

void FsiRun::read_inputs() {
  s_->file.emplace(RunFile::parse(opt_.config_path, opt_.resume ? "--resume" : nullptr));
  if (s_->file->aortic)
    build_aortic_fluid();
  else
    build_fluid();
}

// A box-only run: the faces of the run file, a body force, a damped cylinder's outside, an
// initial velocity.
void FsiRun::build_fluid() {
  const RunConfig& c = s_->cfg();
  BoxBoundary bc(c.grid, c.faces);
  s_->ns = std::make_unique<NavierStokes>(c.grid, bc, c.fluid, c.pressure);
  NavierStokes& ns = *s_->ns;
  ns.set_constant_force(c.body_force);
  if (c.damping) {
    const auto& d = *c.damping;
    const DampingField k = damping_outside_cylinder(c.grid, d.axis, d.centre, d.radius,
                                                    d.kappa_factor * c.fluid.rho / c.dt);
    for (int e = 0; e < 3; ++e) ns.set_damping(e, k[e]);
  }
  set_initial_condition(c, ns);
}

// The aortic case: the vessel's openings replace the inlet and outlet faces, the outside of
// the vessel is damped, the fluid starts at rest.
void FsiRun::build_aortic_fluid() {
  const RunConfig& c = s_->cfg();
  s_->ac = std::make_unique<aortic::AorticCase>(*s_->file->aortic, c.grid, c.dt, c.fluid.rho);
  aortic::AorticCase& ac = *s_->ac;
  BoxBoundary bc(c.grid, ac.face_conditions());
  // fftw_planner: measure times the transforms; the plans chosen go to <out>/fftw.wisdom and a
  // resumed run plans from that file, so it continues bit-identically.
  s_->wisdom_path = opt_.out_dir + "/fftw.wisdom";
  s_->wisdom_loaded =
      c.pressure.planner_measure && opt_.resume && import_fftw_wisdom(s_->wisdom_path);
  s_->ns = std::make_unique<NavierStokes>(c.grid, bc, c.fluid, c.pressure);
  NavierStokes& ns = *s_->ns;
  s_->kappa = ac.damping();
  for (int d = 0; d < 3; ++d) ns.set_damping(d, s_->kappa[d]);
  ns.set_variable_damping(ac.backflow_dof_indices());  // changed in place every step
  if (s_->file->keys->closed_valve_wall_cm > 0) add_closed_valve_wall();
  ns.mutable_state().p.assign(c.grid.n_cells(), 0.0);
  if (s_->file->aortic->valve) {
    s_->valve = s_->file->aortic->valve->read_manifest();
    s_->valve_dir = s_->file->aortic->valve->dir;
  }
}

// Leak measurement: a damped disc (kappa_factor x 0.25 rho/dt) of the given thickness across
// the annulus, out to the annulus radius + h, in place of the leaflets.
void FsiRun::add_closed_valve_wall() {
  const RunConfig& c = s_->cfg();
  const AorticRunKeys& keys = *s_->file->keys;
  const auto& vm = s_->ac->vessel().manifest;
  const Eigen::Vector3d o = vm.annulus_frame.origin, nrm = vm.annulus_frame.normal.normalized();
  const double r = 0.5 * vm.annulus_diameter_cm + c.grid.h,
               k0 = keys.closed_valve_kappa_factor * 0.25 * c.fluid.rho / c.dt;
  for (int d = 0; d < 3; ++d) {
    const auto m = c.grid.face_dims(d);
    for (int kk = 0; kk < m[2]; ++kk)
      for (int j = 0; j < m[1]; ++j)
        for (int i = 0; i < m[0]; ++i) {
          const Eigen::Vector3d x = c.grid.face_position(d, i, j, kk) - o;
          const double a = x.dot(nrm);
          if (std::abs(a) <= 0.5 * keys.closed_valve_wall_cm && (x - a * nrm).norm() <= r) {
            double& kv = s_->kappa[d][c.grid.face_index(d, i, j, kk)];
            kv = std::max(kv, k0);
          }
        }
  }
  for (int d = 0; d < 3; ++d) s_->ns->set_damping(d, s_->kappa[d]);
}

// --- mount the structures ----------------------------------------------------------------------

void FsiRun::mount_structures() {
  const RunConfig& c = s_->cfg();
  ParamList* list = s_->file->structures ? &*s_->file->structures : nullptr;
  if (!s_->aortic()) {
    if (c.has_structures) s_->ib = ib::IBMethod::from_list(list, *s_->ns, c.base_dir);
    if (s_->ib && !s_->ib->held_structures().empty()) s_->kappa = s_->ns->damping();
  } else {
    if (c.has_structures) {
      const auto mount = s_->ac->valve_mount();
      s_->ib = ib::IBMethod::from_list(list, *s_->ns, c.base_dir, mount ? &mount->T : nullptr);
    }
    if (s_->file->aortic->vessel.wall == "targets") add_vessel_wall_targets();
  }
  hold_structures_by_damping();
}

// vessel.wall: targets - the reference's wall model: layered target points on the vessel
// surface, a structure "vessel_wall" after the listed ones. Points within h/2 of a bounded box
// face are left out (the face conditions hold the fluid there, and the IB refuses markers on
// or beyond the box).
void FsiRun::add_vessel_wall_targets() {
  const RunConfig& c = s_->cfg();
  if (!s_->ib) s_->ib = std::make_unique<ib::IBMethod>(c.grid, ib::ghost_rules_of(*s_->ns));
  ib::StructureOptions so;
  so.name = "vessel_wall";
  so.kernel = ib::Kernel::kIB5;
  const Structure all =
      aortic::wall_targets(s_->ac->vessel().wall, s_->file->aortic->vessel, so.name);
  Structure kept;
  kept.name = all.name;
  const auto lo = c.grid.lo, hi = c.grid.hi();
  for (const auto& tg : all.targets) {
    const Eigen::Vector3d x = all.vertices[size_t(tg.idx)];
    bool inside = true;
    for (int e = 0; e < 3; ++e)
      if (!c.grid.periodic[e] && (x[e] < lo[e] + 0.5 * c.grid.h || x[e] > hi[e] - 0.5 * c.grid.h))
        inside = false;
    if (!inside) continue;
    kept.vertices.push_back(x);
    auto t2 = tg;
    t2.idx = int(kept.vertices.size() - 1);
    kept.targets.push_back(t2);
  }
  s_->ib->add_structure(kept, so);
}

// Structures listed with `hold: damping` (the scaffold, for one) are held by the damping.
void FsiRun::hold_structures_by_damping() {
  if (!s_->ib || s_->ib->held_structures().empty()) return;
  const RunConfig& c = s_->cfg();
  s_->held_log = ib::apply_held_damping(*s_->ib, c.fluid.rho, c.dt, s_->kappa);
  for (int d = 0; d < 3; ++d) s_->ns->set_damping(d, s_->kappa[d]);
}

bool FsiRun::print_config() {
  if (!opt_.print_config) return false;
  std::cout << "# " << version_string() << "\n" << s_->resolved << "\n";
  return true;
}

// --- open the outputs --------------------------------------------------------------------------

void FsiRun::open_outputs() {
  if (opt_.out_dir.empty()) throw InputError("fsirun: -o DIR is required");
  s_->folder.emplace(RunFolder::claim(opt_.out_dir, opt_.resume, opt_.overwrite));
  s_->ckdir = opt_.out_dir + "/checkpoints";
  if (opt_.resume) {
    std::vector<std::string> skipped;
    const auto last = aortic::latest_checkpoint(s_->ckdir, &skipped);
    for (const auto& f : skipped) std::cerr << "fsirun: skipping damaged checkpoint: " << f << "\n";
    if (!last) throw InputError(s_->ckdir + ": --resume: no valid checkpoint in this folder");
    s_->ck = aortic::Checkpoint::read(*last);  // refuses a damaged file (InputError)
    if (s_->ck->get_string("run/config") != s_->resolved)
      throw InputError(*last +
                       ": --resume: the checkpoint was written by another run configuration");
  }
  make_directories(opt_.out_dir + "/fields");
  int stale = 0;
  if (s_->aortic()) {
    make_directories(opt_.out_dir + "/lagrangian");
    make_directories(s_->ckdir);
    stale = aortic::prepare_checkpoint_folder(s_->ckdir);
  }
  setup_logging(opt_.out_dir + "/run.log", opt_.verbose);
  if (stale)
    spdlog::info("removed {} temporary checkpoint file(s) left by an interrupted run", stale);
  log_setup();
  if (s_->aortic()) {
    prepare_flow_meters();
    read_lagrangian_lines();
  } else if (s_->ib) {
    make_directories(opt_.out_dir + "/lagrangian");
  }
}

void FsiRun::log_setup() {
  const RunConfig& c = s_->cfg();
  spdlog::info("{} - fsirun {}{}", version_string(), opt_.config_path,
               s_->aortic() ? (opt_.resume ? " (aortic case, resumed)" : " (aortic case)") : "");
  spdlog::info("resolved configuration:\n{}", s_->resolved);
  for (const auto& l : s_->held_log) spdlog::info("{}", l);
  if (s_->aortic() && c.pressure.planner_measure) {
    if (opt_.resume && !s_->wisdom_loaded)
      spdlog::warn(
          "{}: no FFTW wisdom to resume from: the transforms were planned again and may differ in "
          "the last bits from the run being continued",
          s_->wisdom_path);
    if (!s_->wisdom_loaded) write_file_atomic(s_->wisdom_path, export_fftw_wisdom());
  }
  write_file_atomic(opt_.out_dir + "/config.yaml",
                    "# " + std::string(version_string()) + "\n" + s_->resolved + "\n");
  const double cycles =
      s_->aortic() ? double(c.steps) * c.dt / s_->file->aortic->circulation.cycle_s : 0.0;
  if (s_->aortic())
    write_file_atomic(
        opt_.out_dir + "/run_info.yaml",
        s_->ac->run_info_yaml(c.output_every, cycles, s_->valve ? s_->valve->name : std::string()));
  spdlog::info("pressure solve: {}", s_->ns->pressure_solver().description());
  spdlog::info("grid {} x {} x {} = {} cells, h = {} cm, dt = {} s, {} steps{}, {} threads",
               c.grid.n[0], c.grid.n[1], c.grid.n[2], c.grid.n_cells(), c.grid.h, c.dt, c.steps,
               s_->aortic() ? fmt::format(" ({:.3f} cycles of {} s)", cycles,
                                          s_->file->aortic->circulation.cycle_s)
                            : std::string(),
               omp_get_max_threads());
}

// Q_valve through the valve's .inst meter 0 (its annulus ring, moving with the markers; the
// reference's IBInstrumentPanel, fsi-spec.md §2.4) when the valve has one; the face-plane flux
// at the annulus is then kept as the extra column Q_annulus_plane_ml_per_s.
void FsiRun::prepare_flow_meters() {
  const RunConfig& c = s_->cfg();
  s_->lumen = s_->ac->lumen();
  const auto& vm = s_->ac->vessel().manifest;
  s_->annulus_r = 0.5 * (vm.annulus_diameter_cm > 0 ? vm.annulus_diameter_cm : 2.5);
  s_->meter =
      annulus_meter(c.grid, vm.annulus_frame.origin, vm.annulus_frame.normal, s_->annulus_r);
  if (s_->ib && s_->valve) {
    const std::string inst = s_->valve_dir + "/" + s_->valve->name + ".inst";
    for (const auto& r : s_->ib->structures())
      if (r.name == s_->valve->name && fs::exists(inst)) {
        const Instruments ins = read_inst_file(inst, long(r.size()));
        std::vector<std::pair<int, size_t>> nodes;
        for (const auto& q : ins.points)
          if (q.meter == 0) nodes.push_back({q.node, r.begin + size_t(q.vertex)});
        std::sort(nodes.begin(), nodes.end());
        for (const auto& nd : nodes) s_->ring_loop.push_back(nd.second);
      }
    if (s_->ring_loop.size() >= 3)
      s_->ring_meter.emplace(c.grid, ib::ghost_rules_of(*s_->ns), 0.5 * c.grid.h);
    log_valve_damped_contact(*s_->ib, *s_->valve, s_->kappa, c.fluid.rho, c.dt);
  }
  spdlog::info("Q_valve meter: {}; annulus-plane flux: {} face DOFs (r = {} cm){}",
               s_->ring_loop.empty() ? std::string("the annulus plane")
                                     : fmt::format("{}.inst meter 0 ({} ring points)",
                                                   s_->valve->name, s_->ring_loop.size()),
               s_->meter.dofs.size(), s_->annulus_r,
               s_->meter.axis < 0 ? " - annulus normal not axis aligned: NaN" : "");
}

// Lagrangian output of the aortic case: points in .vertex order, the valve's and scaffold's
// springs as lines (read from their .spring files).
void FsiRun::read_lagrangian_lines() {
  if (!s_->ib) return;
  for (const auto& r : s_->ib->structures()) {
    std::vector<std::array<long, 2>> l;
    const std::string sp = s_->valve_dir + "/" + r.name + ".spring";
    if (s_->valve && (r.name == s_->valve->name || r.name == s_->valve->scaffold_name) &&
        fs::exists(sp))
      for (const auto& q : read_spring_file(sp, long(r.size()))) l.push_back({q.i, q.j});
    s_->lines.push_back(std::move(l));
  }
}

// --- restore a checkpoint ----------------------------------------------------------------------

void FsiRun::restore_checkpoint() {
  const RunConfig& c = s_->cfg();
  std::vector<std::string> extra;  // series.csv columns after the contract's seven
  if (!s_->ring_loop.empty()) extra.push_back("Q_annulus_plane_ml_per_s");
  if (s_->ck) {
    const aortic::Checkpoint& ck = *s_->ck;
    const FluidState& st = restore_fluid_state(ck, *s_->ns);
    s_->ac->load(ck);
    s_->fields.deserialize(ck.get_string("out/fields"));
    s_->lagr.deserialize(ck.get_string("out/lagrangian"));
    if (s_->ib) restore_markers(ck, *s_->ib, *s_->ns);
    s_->series.emplace(
        aortic::SeriesCsv::resume(opt_.out_dir + "/series.csv", extra,
                                  s_->file->aortic->circulation.series_interval_steps, st.t));
    const long rows = long(ck.get_int("out/series_rows"));
    if (s_->series->rows_written() != rows)
      throw InputError(opt_.out_dir + "/series.csv: " + std::to_string(s_->series->rows_written()) +
                       " rows up to the checkpoint, the checkpoint recorded " +
                       std::to_string(rows));
    spdlog::info("resumed from {} at step {} (t = {} s)", ck.source(), st.step, st.t);
  } else if (s_->aortic()) {
    s_->series.emplace(opt_.out_dir + "/series.csv", extra,
                       s_->file->aortic->circulation.series_interval_steps);
    write_fields();
    write_lagrangian();
  } else {
    s_->box_series.header = box_series_header(*s_->ns);
    write_box_series();
    write_fields();
    write_lagrangian();
  }
  s_->step0 = s_->ns->state().step;
  s_->progress.emplace("fsirun", double(c.steps), "steps");
  s_->progress->set_already_done(double(s_->step0));
}

// --- the step ----------------------------------------------------------------------------------

// P_LV(t_n) at the inlet opening, P_Ao (the Windkessel after step n-1) at the outlet opening,
// backflow damping from the previous fluxes (a few DOFs, in place).
void FsiRun::set_boundary_pressures() {
  if (!s_->aortic()) return;
  aortic::AorticCase& ac = *s_->ac;
  NavierStokes& ns = *s_->ns;
  ac.begin_step(s_->t_n);
  ns.boundary().set_opening_pressure(ac.inlet_face(), 0, ac.inlet_pressure());
  ns.boundary().set_opening_pressure(ac.outlet_face(), 0, ac.outlet_pressure());
  if (ac.backflow_dofs() > 0) ac.update_backflow_damping(ns.velocity(), ns.damping_in_place());
}

void FsiRun::advance() {
  NavierStokes& ns = *s_->ns;
  try {
    if (s_->ib)
      s_->ib->step(ns, s_->cfg().dt);  // GuardError when a marker leaves the box
    else
      ns.advance(s_->cfg().dt);
  } catch (const GuardError& e) {
    if (s_->aortic()) spdlog::error("run guard at step {}: {}", s_->m(), e.what());
    throw;
  }
  const auto& rep = ns.last_pressure_report();
  spdlog::debug("step {} t {:.6e} s: pressure {} iterations, rel. residual {:.2e}, {:.3f} ms",
                ns.state().step, ns.time(), rep.iterations, rep.rel_residual, 1e3 * rep.seconds);
  if (s_->n == s_->step0 && ns.darcy_region().darcy_dofs > 0) {
    const auto& dr = ns.darcy_region();
    spdlog::info(
        "Darcy region (fsirun/fluid/darcy_region.h): {} of {} face DOFs ({:.1f} %) with H = 0 "
        "(kappa dt / rho >= {}, {} cells from any other DOF)",
        dr.darcy_dofs, dr.total_dofs, 100.0 * double(dr.darcy_dofs) / double(dr.total_dofs),
        s_->cfg().fluid.darcy_kappa_dt_min, s_->cfg().fluid.darcy_margin_cells);
  }
}

// Before anything of this step is written: finite u (and p), CFL = max |u| dt / h within its
// bound. The aortic case checks every step against guards.cfl_max; a box-only run every 16
// steps and at the output steps against 1.
void FsiRun::check_guards() {
  const RunConfig& c = s_->cfg();
  const NavierStokes& ns = *s_->ns;
  const std::string m = std::to_string(s_->m());
  if (!s_->aortic()) {
    if (!(s_->field_step() || s_->n % 16 == 0)) return;
    s_->umax = ns.max_velocity();
    if (!std::isfinite(s_->umax)) throw GuardError("non-finite velocity at step " + m);
    s_->cfl = s_->umax * c.dt / c.grid.h;
    if (s_->cfl > 1.0)
      throw GuardError("CFL " + std::to_string(s_->cfl) + " > 1 at step " + m + " (max |u| " +
                       std::to_string(s_->umax) + " cm/s)");
    return;
  }
  const double cfl_max = s_->file->keys->cfl_max;
  s_->umax = ns.max_velocity();
  if (!std::isfinite(s_->umax) || !ns.pressure_finite())
    guard_fail("run guard: non-finite velocity at step " + m +
               " (t = " + std::to_string(ns.time()) + " s)");
  s_->cfl = s_->umax * c.dt / c.grid.h;
  if (s_->cfl > cfl_max)
    guard_fail("run guard: CFL " + std::to_string(s_->cfl) + " > cfl_max " +
               std::to_string(cfl_max) + " at step " + m + " (max |u| " + std::to_string(s_->umax) +
               " cm/s)");
}

// Q_inlet into the box, Q_outlet out of it (the openings), Q_valve through the valve's ring
// meter (else the annulus plane), in ml/s.
void FsiRun::measure_flows() {
  if (!s_->aortic()) return;
  const NavierStokes& ns = *s_->ns;
  s_->q_in = -ns.face_flux(s_->ac->inlet_face(), 0);
  s_->q_out = ns.face_flux(s_->ac->outlet_face(), 0);
  s_->q_plane = s_->meter.flux(ns.velocity(), s_->cfg().grid.h);
  s_->q_valve = s_->q_plane;
  if (s_->ring_meter)
    s_->q_valve = s_->ring_meter->flux(ns.velocity(), s_->ib->positions(), s_->ring_loop,
                                       s_->ac->vessel().manifest.annulus_frame.normal);
}

// The Windkessel takes Q_outlet of the step just done (fsirun/aortic/windkessel.h).
void FsiRun::update_windkessel() {
  if (s_->aortic()) s_->ac->after_step(s_->t_n, s_->q_in, s_->q_out, s_->q_valve);
}

void FsiRun::write_outputs() {
  const long m = s_->m();
  if (!s_->aortic()) {
    if (!s_->field_step()) return;
    write_box_series();
    write_fields();
    write_lagrangian();
    return;
  }
  if (s_->series->due(m)) {
    std::vector<double> row = s_->ac->series_row();
    if (!s_->ring_loop.empty()) row.push_back(s_->q_plane);
    s_->series->append(row);
  }
  if (s_->field_step()) write_fields();
  const long every = s_->file->keys->lagrangian_every;
  if ((every > 0 && m % every == 0) || s_->last()) write_lagrangian();
}

bool FsiRun::checkpoint_due() const {
  const long every = s_->file->keys->checkpoint_every;
  return every > 0 && s_->m() % every == 0;
}

void FsiRun::write_checkpoint() {
  if (s_->aortic() && checkpoint_due()) save_checkpoint();
}

// The whole state: u, H^{n-1}, p, t, step, the circulation, the markers, the frames written
// and the series.csv rows, with the resolved configuration (a resume must match it).
void FsiRun::save_checkpoint() {
  aortic::Checkpoint c;
  const FluidState& st = s_->ns->state();
  c.put_string("run/config", s_->resolved);
  save_fluid_state(*s_->ns, c);
  // The damping field's backflow part is rebuilt from u and the stored fluxes every step.
  s_->ac->save(c);
  if (s_->ib) save_markers(*s_->ib, c);
  c.put_string("out/fields", s_->fields.serialize());
  c.put_string("out/lagrangian", s_->lagr.serialize());
  s_->series->sync();
  c.put_int("out/series_rows", s_->series->rows_written());
  const std::string path = aortic::checkpoint_path(s_->ckdir, st.step);
  c.write(path);
  aortic::keep_newest_checkpoints(s_->ckdir, s_->file->keys->checkpoint_keep);
  spdlog::info("checkpoint {} (step {}, t = {} s)", path, st.step, st.t);
}

// SIGINT / SIGTERM (the aortic case): a checkpoint at this step, then the run stops.
bool FsiRun::stop_requested() {
  if (!s_->aortic() || !g_stop_signal) return false;
  spdlog::warn("signal {} at step {}: writing a checkpoint and stopping", int(g_stop_signal),
               s_->m());
  if (!checkpoint_due()) save_checkpoint();
  return true;
}

void FsiRun::report_progress() {
  const long m = s_->m();
  char status[200];
  if (!s_->aortic()) {
    if (!(s_->field_step() || s_->n % 16 == 0)) return;
    std::snprintf(status, sizeof status, "t %.4e s, max|u| %.3e cm/s, CFL %.3f", s_->ns->time(),
                  s_->umax, s_->cfl);
  } else {
    if (!(m % 16 == 0 || s_->last())) return;
    const auto row = s_->ac->series_row();
    const double cycle = s_->file->aortic->circulation.cycle_s;
    std::snprintf(status, sizeof status,
                  "t %.5f s, cycle %.3f, P_LV %.1f mmHg, P_Ao %.1f mmHg, Q_out %.1f ml/s, "
                  "Q_valve %.1f ml/s, CFL %.3f",
                  row[0], std::fmod(row[0], cycle) / cycle, row[1], row[2], row[5], row[6],
                  s_->cfl);
  }
  s_->progress->update(double(m), status);
}

// --- outputs -----------------------------------------------------------------------------------

// fields/fields_<step>.vti and fields.pvd: the pressure and the cell-centred velocity (and in
// the aortic case the lumen mask).
void FsiRun::write_fields() {
  const auto t0 = Clock::now();
  const NavierStokes& ns = *s_->ns;
  const std::string name =
      "fields/fields_" + step_name(ns.state().step, s_->aortic() ? 6 : 8) + ".vti";
  if (s_->aortic()) {
    write_case_fields(opt_.out_dir + "/" + name, ns, s_->lumen, opt_.vtk_encoding());
    s_->fields.add(ns.time(), name);
    s_->fields.write(opt_.out_dir + "/fields.pvd");
  } else {
    write_box_fields(opt_.out_dir + "/" + name, ns, opt_.vtk_encoding());
    s_->box_pvd.add(ns.time(), name);
    s_->box_pvd.write(opt_.out_dir + "/fields.pvd");
  }
  s_->output_s += seconds_since(t0);
}

// lagrangian/<structure>_<step>.vtp and lagrangian.pvd: the markers, springs as lines.
void FsiRun::write_lagrangian() {
  if (!s_->ib) return;
  const auto t0 = Clock::now();
  const NavierStokes& ns = *s_->ns;
  const bool box = !s_->aortic();
  for (size_t si = 0; si < s_->ib->structures().size(); ++si) {
    const auto& r = s_->ib->structures()[si];
    const std::string name =
        "lagrangian/" + r.name + "_" + step_name(ns.state().step, box ? 8 : 6) + ".vtp";
    vtk::write_vtp(opt_.out_dir + "/" + name,
                   ib::structure_polydata(*s_->ib, si, box ? r.spring_lines : s_->lines[si]),
                   opt_.vtk_encoding());
    if (box)
      s_->box_lagrangian_pvd.add(ns.time(), name);
    else
      s_->lagr.add(ns.time(), name);
  }
  if (box)
    s_->box_lagrangian_pvd.write(opt_.out_dir + "/lagrangian.pvd");
  else
    s_->lagr.write(opt_.out_dir + "/lagrangian.pvd");
  s_->output_s += seconds_since(t0);
}

// A box-only run's series.csv: one row per output step, the file rewritten whole.
void FsiRun::write_box_series() {
  const auto t0 = Clock::now();
  s_->box_series.rows += box_series_row(*s_->ns);
  write_file_atomic(opt_.out_dir + "/series.csv", s_->box_series.header + s_->box_series.rows);
  s_->output_s += seconds_since(t0);
}

void FsiRun::report_times() const {
  const NavierStokes& ns = *s_->ns;
  const long steps = ns.state().step - s_->step0;
  if (s_->aortic())
    spdlog::info(
        "{}", case_times(ns.times(), s_->steps_s, s_->output_s, s_->cfg().grid.n_cells(), steps));
  else
    spdlog::info("{}", box_times(ns.times(), s_->steps_s, s_->output_s, s_->cfg().grid.n_cells()));
  if (s_->ib) spdlog::info("{}", s_->ib->timing_table());
}

}  // namespace hv::fsi
