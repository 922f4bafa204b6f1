#include "fsirun/run/aortic_run.h"

#include <omp.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "common/atomic_file.h"
#include "common/cli.h"
#include "common/errors.h"
#include "common/logging.h"
#include "common/manifest.h"
#include "common/progress.h"
#include "common/structure_io.h"
#include "common/units.h"
#include "common/vtk_xml.h"
#include "fsirun/aortic/aortic_case.h"
#include "fsirun/aortic/checkpoint.h"
#include "fsirun/aortic/series_csv.h"
#include "fsirun/fluid/cell_velocity.h"
#include "fsirun/fluid/navier_stokes.h"
#include "fsirun/run/run_config.h"
#include "fsirun/run/run_folder.h"

#include "fsirun/ib/damped_contact.h"
#include "fsirun/ib/ib_method.h"
#include "fsirun/ib/ring_meter.h"
#include "fsirun/ib/structure_polydata.h"

namespace hv::fsi {

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

struct AorticRunKeys {
  long lagrangian_every = 0;
  long checkpoint_every = 0;  // 0: only on a signal
  long checkpoint_keep = 3;
  double cfl_max = 0.5;
  double closed_valve_wall_cm = 0.0;          // > 0: a damped disc of this thickness at the annulus
  double closed_valve_kappa_factor = 1000.0;  // its damping, x 0.25 rho/dt
};

AorticRunKeys read_run_keys(ParamMap& root) {
  AorticRunKeys k;
  k.lagrangian_every = root.integer("lagrangian_every_steps", 0, Range::at_least(0));
  if (auto c = root.optional_map("checkpoint")) {
    k.checkpoint_every = c->integer("interval_steps", 0, Range::at_least(0));
    k.checkpoint_keep = c->integer("keep", 3, Range::at_least(1));
    c->done();
  }
  // Leak measurement: the leaflets replaced by a damped wall (kappa_factor x 0.25 rho/dt on
  // every DOF within thickness/2 of the annulus plane and inside the annulus radius + h).
  if (auto w = root.optional_map("closed_valve_wall")) {
    k.closed_valve_wall_cm = w->number("thickness_cm", Range::positive());
    k.closed_valve_kappa_factor =
        w->number("kappa_factor", k.closed_valve_kappa_factor, Range::positive());
    w->done();
  }
  if (auto g = root.optional_map("guards")) {
    k.cfl_max = g->number("cfl_max", 0.5, Range::positive());
    g->done();
  }
  return k;
}

// The annulus-plane meter: normal-component face DOFs on the face plane nearest the annulus
// centre, within the annulus radius. Q = sign * sum u_n h^2 (ml/s).
struct PlaneMeter {
  int axis = -1;
  double sign = 1.0;
  std::vector<size_t> dofs;
  double flux(const FaceField& u, double h) const {
    if (axis < 0) return std::nan("");
    double q = 0.0;
    for (size_t i : dofs) q += u.c[axis][i];  // fixed order: deterministic
    return sign * q * h * h;
  }
};

PlaneMeter annulus_meter(const MacGrid& g, const Eigen::Vector3d& centre,
                         const Eigen::Vector3d& normal, double radius) {
  PlaneMeter m;
  int a = 0;
  normal.cwiseAbs().maxCoeff(&a);
  if (std::abs(std::abs(normal[a]) - 1.0) > 1e-9) return m;  // not axis aligned
  m.axis = a;
  m.sign = normal[a] > 0 ? 1.0 : -1.0;
  const auto dims = g.face_dims(a);
  const int plane = int(std::lround((centre[a] - g.lo[a]) / g.h));
  if (plane < 0 || plane >= dims[a]) return PlaneMeter{};
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        const int idx[3] = {i, j, k};
        if (idx[a] != plane) continue;
        const auto x = g.face_position(a, i, j, k);
        Eigen::Vector3d r(x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]);
        r[a] = 0.0;
        if (r.norm() <= radius) m.dofs.push_back(g.face_index(a, i, j, k));
      }
  return m;
}

void write_fields(const std::string& path, const NavierStokes& ns,
                  const std::vector<uint8_t>& lumen) {
  const MacGrid& g = ns.grid();
  vtk::ImageData im;
  im.origin = {g.lo[0], g.lo[1], g.lo[2]};
  im.spacing = {g.h, g.h, g.h};
  im.cells = g.n;
  im.cell_data.push_back({"p", 1, ns.pressure(), true});              // dyn/cm^2
  im.cell_data.push_back({"u", 3, cell_centred_velocity(ns), true});  // cm/s
  im.cell_data.push_back({"lumen", 1, std::vector<double>(lumen.begin(), lumen.end()), true});
  vtk::write_vti(path, im);
}

// A .pvd collection that can be saved in a checkpoint and rebuilt on resume. Files at the
// same time are numbered as parts 0, 1, ... (one per structure) so ParaView shows them all.
struct Frames {
  std::vector<std::pair<double, std::string>> list;
  void add(double t, const std::string& f) { list.emplace_back(t, f); }
  void write(const std::string& pvd) const {
    std::ostringstream os;
    os.precision(17);
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
          "byte_order=\"LittleEndian\">\n"
       << "  <Collection>\n";
    int part = 0;
    for (size_t i = 0; i < list.size(); ++i) {
      part = (i > 0 && list[i].first == list[i - 1].first) ? part + 1 : 0;
      os << "    <DataSet timestep=\"" << list[i].first << "\" group=\"\" part=\"" << part
         << "\" file=\"" << list[i].second << "\"/>\n";
    }
    os << "  </Collection>\n</VTKFile>\n";
    write_file_atomic(pvd, os.str());
  }
  std::string serialize() const {
    std::ostringstream os;
    os.precision(17);
    for (const auto& [t, f] : list) os << t << " " << f << "\n";
    return os.str();
  }
  void deserialize(const std::string& s) {
    list.clear();
    std::istringstream is(s);
    double t;
    std::string f;
    while (is >> t >> f) list.emplace_back(t, f);
  }
};

std::vector<double> flatten(const FaceField& f) {
  std::vector<double> v;
  for (int d = 0; d < 3; ++d) v.insert(v.end(), f.c[d].begin(), f.c[d].end());
  return v;
}
void unflatten(const aortic::Checkpoint& c, const std::string& name, FaceField& f) {
  const std::vector<double> v = c.get_doubles(name);
  size_t n = 0;
  for (int d = 0; d < 3; ++d) n += f.c[d].size();
  if (v.size() != n)
    throw InputError(c.source() + ": entry '" + name + "' has the wrong size for this grid");
  size_t o = 0;
  for (int d = 0; d < 3; ++d) {
    std::copy(v.begin() + long(o), v.begin() + long(o + f.c[d].size()), f.c[d].begin());
    o += f.c[d].size();
  }
}

// The valve's leaflets at their current positions against the damped outside of the vessel
// (fsirun/ib/damped_contact.h): one line per leaflet, and a warning where the upper halves of
// the leaflets put more than 1 % of their kernel weight on damped DOFs.
void log_valve_damped_contact(const ib::IBMethod& ib, const std::string& valve,
                              const ValveManifest& vm, const DampingField& kappa, double rho,
                              double dt) {
  for (const auto& r : ib.structures()) {
    if (r.name != valve) continue;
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

std::string step_name(long step) {
  char b[32];
  std::snprintf(b, sizeof b, "%06ld", step);
  return b;
}

}  // namespace

int run_aortic(const DriverOptions& opt, ParamMap& root, bool resume) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  // 1. Validate everything before writing anything.
  RunConfig cfg =
      read_run_config(root);  // box, faces (checked, replaced by the vessel's), fluid, time
  const AorticRunKeys keys = read_run_keys(root);
  const aortic::AorticCaseConfig acfg = aortic::AorticCaseConfig::from_params(root);
  aortic::AorticCase ac(acfg, cfg.grid, cfg.dt, cfg.fluid.rho);
  BoxBoundary bc(cfg.grid, ac.face_conditions());
  // fftw_planner: measure times the transforms; the plans chosen go to <out>/fftw.wisdom and a
  // resumed run plans from that file, so it continues bit-identically.
  const std::string wisdom_path = opt.out_dir + "/fftw.wisdom";
  const bool wisdom_loaded =
      cfg.pressure.planner_measure && resume && import_fftw_wisdom(wisdom_path);
  NavierStokes ns(cfg.grid, bc, cfg.fluid, cfg.pressure);
  DampingField kappa = ac.damping();
  for (int d = 0; d < 3; ++d) ns.set_damping(d, kappa[d]);
  ns.set_variable_damping(ac.backflow_dof_indices());  // changed in place every step
  if (keys.closed_valve_wall_cm > 0) {
    const auto& vm = ac.vessel().manifest;
    const Eigen::Vector3d c = vm.annulus_frame.origin, nrm = vm.annulus_frame.normal.normalized();
    const double r = 0.5 * vm.annulus_diameter_cm + cfg.grid.h,
                 k0 = keys.closed_valve_kappa_factor * 0.25 * cfg.fluid.rho / cfg.dt;
    for (int d = 0; d < 3; ++d) {
      const auto m = cfg.grid.face_dims(d);
      for (int kk = 0; kk < m[2]; ++kk)
        for (int j = 0; j < m[1]; ++j)
          for (int i = 0; i < m[0]; ++i) {
            const Eigen::Vector3d x = cfg.grid.face_position(d, i, j, kk) - c;
            const double a = x.dot(nrm);
            if (std::abs(a) <= 0.5 * keys.closed_valve_wall_cm && (x - a * nrm).norm() <= r) {
              double& kv = kappa[d][cfg.grid.face_index(d, i, j, kk)];
              kv = std::max(kv, k0);
            }
          }
    }
    for (int d = 0; d < 3; ++d) ns.set_damping(d, kappa[d]);
  }
  ns.mutable_state().p.assign(cfg.grid.n_cells(), 0.0);
  std::string valve_name;
  std::string valve_dir, scaffold_name;
  if (acfg.valve) {
    const ValveManifest vm = acfg.valve->read_manifest();
    valve_name = vm.name;
    scaffold_name = vm.scaffold_name;
    valve_dir = acfg.valve->dir;
  }
  std::vector<std::string> held_log;
  std::unique_ptr<ib::IBMethod> ib;
  if (cfg.has_structures) {
    const auto mount = ac.valve_mount();
    ib = ib::IBMethod::from_params(root, ns, cfg.base_dir, mount ? &mount->T : nullptr);
  }
  // vessel.wall: targets - the reference's wall model: layered target points on the vessel
  // surface, a structure "vessel_wall" after the listed ones.
  if (acfg.vessel.wall == "targets") {
    if (!ib) ib = std::make_unique<ib::IBMethod>(cfg.grid, ib::ghost_rules_of(ns));
    ib::StructureOptions so;
    so.name = "vessel_wall";
    so.kernel = ib::Kernel::kIB5;
    // Points within h/2 of a bounded box face are left out (the face conditions hold the
    // fluid there, and the IB refuses markers on or beyond the box).
    const Structure all = aortic::wall_targets(ac.vessel().wall, acfg.vessel, so.name);
    Structure kept;
    kept.name = all.name;
    const auto lo = cfg.grid.lo, hi = cfg.grid.hi();
    for (const auto& tg : all.targets) {
      const Eigen::Vector3d x = all.vertices[size_t(tg.idx)];
      bool inside = true;
      for (int e = 0; e < 3; ++e)
        if (!cfg.grid.periodic[e] &&
            (x[e] < lo[e] + 0.5 * cfg.grid.h || x[e] > hi[e] - 0.5 * cfg.grid.h))
          inside = false;
      if (!inside) continue;
      kept.vertices.push_back(x);
      auto t2 = tg;
      t2.idx = int(kept.vertices.size() - 1);
      kept.targets.push_back(t2);
    }
    ib->add_structure(kept, so);
  }
  // Structures listed with `hold: damping` (the scaffold, for one) are held by the damping.
  if (ib && !ib->held_structures().empty()) {
    held_log = ib::apply_held_damping(*ib, cfg.fluid.rho, cfg.dt, kappa);
    for (int d = 0; d < 3; ++d) ns.set_damping(d, kappa[d]);
  }
  root.done();
  const std::string resolved = root.resolved_yaml();
  if (opt.print_config) {
    std::cout << "# " << version_string() << "\n" << resolved << "\n";
    return kExitOk;
  }
  if (opt.out_dir.empty()) throw InputError("fsirun: -o DIR is required");
  const RunFolder folder = RunFolder::claim(opt.out_dir, resume, opt.overwrite);
  const std::string ckdir = opt.out_dir + "/checkpoints";
  std::optional<aortic::Checkpoint> ck;
  if (resume) {
    std::vector<std::string> skipped;
    const auto last = aortic::latest_checkpoint(ckdir, &skipped);
    for (const auto& s : skipped) std::cerr << "fsirun: skipping damaged checkpoint: " << s << "\n";
    if (!last) throw InputError(ckdir + ": --resume: no valid checkpoint in this folder");
    ck = aortic::Checkpoint::read(*last);  // refuses a damaged file (InputError)
    if (ck->get_string("run/config") != resolved)
      throw InputError(*last +
                       ": --resume: the checkpoint was written by another run configuration");
  }

  // 2. Echo and create the output.
  make_directories(opt.out_dir + "/fields");
  make_directories(opt.out_dir + "/lagrangian");
  make_directories(ckdir);
  const int stale = aortic::prepare_checkpoint_folder(ckdir);
  setup_logging(opt.out_dir + "/run.log", opt.verbose);
  if (stale)
    spdlog::info("removed {} temporary checkpoint file(s) left by an interrupted run", stale);
  spdlog::info("{} - fsirun {} (aortic case{})", version_string(), opt.config_path,
               resume ? ", resumed" : "");
  spdlog::info("resolved configuration:\n{}", resolved);
  for (const auto& l : held_log) spdlog::info("{}", l);
  if (cfg.pressure.planner_measure) {
    if (resume && !wisdom_loaded)
      spdlog::warn(
          "{}: no FFTW wisdom to resume from: the transforms were planned again and may differ in "
          "the "
          "last bits from the run being continued",
          wisdom_path);
    if (!wisdom_loaded) write_file_atomic(wisdom_path, export_fftw_wisdom());
  }
  write_file_atomic(opt.out_dir + "/config.yaml",
                    "# " + std::string(version_string()) + "\n" + resolved + "\n");
  const double cycle = acfg.circulation.cycle_s;
  write_file_atomic(
      opt.out_dir + "/run_info.yaml",
      ac.run_info_yaml(cfg.output_every, double(cfg.steps) * cfg.dt / cycle, valve_name));
  const size_t cells = cfg.grid.n_cells();
  spdlog::info("pressure solve: {}", ns.pressure_solver().description());
  spdlog::info(
      "grid {} x {} x {} = {} cells, h = {} cm, dt = {} s, {} steps ({:.3f} cycles of {} s), {} "
      "threads",
      cfg.grid.n[0], cfg.grid.n[1], cfg.grid.n[2], cells, cfg.grid.h, cfg.dt, cfg.steps,
      double(cfg.steps) * cfg.dt / cycle, cycle, omp_get_max_threads());
  const std::vector<uint8_t> lumen = ac.lumen();
  const auto& vm = ac.vessel().manifest;
  const double annulus_r = 0.5 * (vm.annulus_diameter_cm > 0 ? vm.annulus_diameter_cm : 2.5);
  std::vector<std::string> extra;  // series.csv columns after the contract's seven
  const PlaneMeter meter =
      annulus_meter(cfg.grid, vm.annulus_frame.origin, vm.annulus_frame.normal, annulus_r);
  // Q_valve through the valve's .inst meter 0 (its annulus ring, moving with the markers; the
  // reference's IBInstrumentPanel, fsi-spec.md §2.4) when the valve has one; the face-plane flux
  // at the annulus is then kept as the extra column Q_annulus_plane_ml_per_s.
  std::vector<size_t> ring_loop;
  std::optional<ib::RingMeter> ring_meter;
  if (ib && !valve_dir.empty()) {
    const std::string inst = valve_dir + "/" + valve_name + ".inst";
    for (const auto& r : ib->structures())
      if (r.name == valve_name && fs::exists(inst)) {
        const Instruments ins = read_inst_file(inst, long(r.size()));
        std::vector<std::pair<int, size_t>> nodes;
        for (const auto& q : ins.points)
          if (q.meter == 0) nodes.push_back({q.node, r.begin + size_t(q.vertex)});
        std::sort(nodes.begin(), nodes.end());
        for (const auto& nd : nodes) ring_loop.push_back(nd.second);
      }
    if (ring_loop.size() >= 3)
      ring_meter.emplace(cfg.grid, ib::ghost_rules_of(ns), 0.5 * cfg.grid.h);
    log_valve_damped_contact(*ib, valve_name, acfg.valve->read_manifest(), kappa, cfg.fluid.rho,
                             cfg.dt);
  }
  if (!ring_loop.empty()) extra.push_back("Q_annulus_plane_ml_per_s");
  spdlog::info("Q_valve meter: {}; annulus-plane flux: {} face DOFs (r = {} cm){}",
               ring_loop.empty()
                   ? std::string("the annulus plane")
                   : fmt::format("{}.inst meter 0 ({} ring points)", valve_name, ring_loop.size()),
               meter.dofs.size(), annulus_r,
               meter.axis < 0 ? " - annulus normal not axis aligned: NaN" : "");

  // Lagrangian output: points in .vertex order, springs as lines (valve structures).
  std::vector<std::vector<std::array<long, 2>>> lines;
  if (ib)
    for (const auto& r : ib->structures()) {
      std::vector<std::array<long, 2>> l;
      const std::string sp = valve_dir + "/" + r.name + ".spring";
      if (!valve_dir.empty() && (r.name == valve_name || r.name == scaffold_name) && fs::exists(sp))
        for (const auto& s : read_spring_file(sp, long(r.size()))) l.push_back({s.i, s.j});
      lines.push_back(std::move(l));
    }

  // 3. State: fresh or from the checkpoint.
  Frames fields, lagr;
  std::optional<aortic::SeriesCsv> series;
  if (ck) {
    auto& s = ns.mutable_state();
    unflatten(*ck, "fluid/u", s.u);
    unflatten(*ck, "fluid/h_prev", s.h_prev);
    ck->get_doubles_into("fluid/p", s.p.data(), s.p.size());
    s.t = ck->get_double("fluid/t");
    s.step = long(ck->get_int("fluid/step"));
    ac.load(*ck);
    fields.deserialize(ck->get_string("out/fields"));
    lagr.deserialize(ck->get_string("out/lagrangian"));
    if (ib) {
      const std::vector<double> X = ck->get_doubles("ib/X");
      auto& P = ib->positions();
      if (X.size() != 3 * P.size())
        throw InputError(ck->source() + ": marker count differs from this run");
      for (size_t i = 0; i < P.size(); ++i)
        P[i] = Eigen::Vector3d(X[3 * i], X[3 * i + 1], X[3 * i + 2]);
      ib->initialize(ns);
    }
    series.emplace(aortic::SeriesCsv::resume(opt.out_dir + "/series.csv", extra,
                                             acfg.circulation.series_interval_steps, s.t));
    const long rows = long(ck->get_int("out/series_rows"));
    if (series->rows_written() != rows)
      throw InputError(opt.out_dir + "/series.csv: " + std::to_string(series->rows_written()) +
                       " rows up to the checkpoint, the checkpoint recorded " +
                       std::to_string(rows));
    spdlog::info("resumed from {} at step {} (t = {} s)", ck->source(), s.step, s.t);
  } else {
    series.emplace(opt.out_dir + "/series.csv", extra, acfg.circulation.series_interval_steps);
  }

  double output_s = 0.0;
  auto output_fields = [&]() {
    const auto t0 = Clock::now();
    const std::string name = "fields/fields_" + step_name(ns.state().step) + ".vti";
    write_fields(opt.out_dir + "/" + name, ns, lumen);
    fields.add(ns.time(), name);
    fields.write(opt.out_dir + "/fields.pvd");
    output_s += std::chrono::duration<double>(Clock::now() - t0).count();
  };
  auto output_lagrangian = [&]() {
    if (!ib) return;
    const auto t0 = Clock::now();
    for (size_t si = 0; si < ib->structures().size(); ++si) {
      const auto& r = ib->structures()[si];
      const vtk::PolyData pd = ib::structure_polydata(*ib, si, lines[si]);
      const std::string name = "lagrangian/" + r.name + "_" + step_name(ns.state().step) + ".vtp";
      vtk::write_vtp(opt.out_dir + "/" + name, pd);
      lagr.add(ns.time(), name);
    }
    lagr.write(opt.out_dir + "/lagrangian.pvd");
    output_s += std::chrono::duration<double>(Clock::now() - t0).count();
  };
  auto write_checkpoint = [&]() {
    aortic::Checkpoint c;
    const auto& s = ns.state();
    c.put_string("run/config", resolved);
    c.put_doubles("fluid/u", flatten(s.u));
    c.put_doubles("fluid/h_prev", flatten(s.h_prev));
    c.put_doubles("fluid/p", s.p);
    c.put_double("fluid/t", s.t);
    c.put_int("fluid/step", s.step);
    // The damping field's backflow part is rebuilt from u and the stored fluxes every step.
    ac.save(c);
    if (ib) {
      std::vector<double> X, U;
      for (const auto& x : ib->positions()) X.insert(X.end(), {x[0], x[1], x[2]});
      for (const auto& u : ib->velocities()) U.insert(U.end(), {u[0], u[1], u[2]});
      c.put_doubles("ib/X", X);
      c.put_doubles("ib/U", U);
    }
    c.put_string("out/fields", fields.serialize());
    c.put_string("out/lagrangian", lagr.serialize());
    series->sync();
    c.put_int("out/series_rows", series->rows_written());
    const std::string path = aortic::checkpoint_path(ckdir, s.step);
    c.write(path);
    aortic::keep_newest_checkpoints(ckdir, keys.checkpoint_keep);
    spdlog::info("checkpoint {} (step {}, t = {} s)", path, s.step, s.t);
  };

  // 4. Time stepping.
  g_stop_signal = 0;
  auto old_int = std::signal(SIGINT, on_stop_signal);
  auto old_term = std::signal(SIGTERM, on_stop_signal);
  struct Restore {
    decltype(old_int) a, b;
    ~Restore() {
      std::signal(SIGINT, a);
      std::signal(SIGTERM, b);
    }
  } restore{old_int, old_term};

  if (!ck) {
    output_fields();
    output_lagrangian();
  }
  const auto t_start = Clock::now();
  const double output_before_s = output_s;  // the initial frames are not part of the steps' time
  const long step0 = ns.state().step;
  Progress progress("fsirun", double(cfg.steps), "steps");
  progress.set_already_done(double(step0));
  const double h = cfg.grid.h;
  int rc = kExitOk;
  auto guard_fail = [](const std::string& what) {
    spdlog::error("{}", what);  // run.log; the outputs and checkpoints written so far stay valid
    throw GuardError(what);
  };
  while (ns.state().step < cfg.steps) {
    const long n = ns.state().step;
    const double t_n = ns.time();
    ac.begin_step(t_n);
    ns.boundary().set_opening_pressure(ac.inlet_face(), 0, ac.inlet_pressure());
    ns.boundary().set_opening_pressure(ac.outlet_face(), 0, ac.outlet_pressure());
    if (ac.backflow_dofs() > 0) {
      ac.update_backflow_damping(ns.velocity(), ns.damping_in_place());  // a few DOFs, in place
    }
    try {
      if (ib)
        ib->step(ns, cfg.dt);  // GuardError when a marker leaves the box
      else
        ns.advance(cfg.dt);
    } catch (const GuardError& e) {
      spdlog::error("run guard at step {}: {}", n + 1, e.what());  // run.log too
      throw;
    }
    if (n == step0 && ns.darcy_region().darcy_dofs > 0) {
      const auto& dr = ns.darcy_region();
      spdlog::info(
          "Darcy region (fsirun/fluid/darcy_region.h): {} of {} face DOFs ({:.1f} %) with H = 0 "
          "(kappa dt / rho >= {}, {} cells from any other DOF)",
          dr.darcy_dofs, dr.total_dofs, 100.0 * double(dr.darcy_dofs) / double(dr.total_dofs),
          cfg.fluid.darcy_kappa_dt_min, cfg.fluid.darcy_margin_cells);
    }
    // Guards (before anything of this step is written).
    const double umax = ns.max_velocity();
    if (!std::isfinite(umax) || !ns.pressure_finite())
      guard_fail("run guard: non-finite velocity at step " + std::to_string(n + 1) +
                 " (t = " + std::to_string(ns.time()) + " s)");
    const double cfl = umax * cfg.dt / h;
    if (cfl > keys.cfl_max)
      guard_fail("run guard: CFL " + std::to_string(cfl) + " > cfl_max " +
                 std::to_string(keys.cfl_max) + " at step " + std::to_string(n + 1) + " (max |u| " +
                 std::to_string(umax) + " cm/s)");
    const double q_in = -ns.face_flux(ac.inlet_face(), 0);
    const double q_out = ns.face_flux(ac.outlet_face(), 0);
    const double q_plane = meter.flux(ns.velocity(), h);
    double q_valve = q_plane;
    const long m = n + 1;
    if (ring_meter)
      q_valve =
          ring_meter->flux(ns.velocity(), ib->positions(), ring_loop, vm.annulus_frame.normal);
    ac.after_step(t_n, q_in, q_out, q_valve);
    if (series->due(m)) {
      std::vector<double> row = ac.series_row();
      if (!ring_loop.empty()) row.push_back(q_plane);
      series->append(row);
    }
    if ((cfg.output_every > 0 && m % cfg.output_every == 0) || m == cfg.steps) output_fields();
    if ((keys.lagrangian_every > 0 && m % keys.lagrangian_every == 0) || m == cfg.steps)
      output_lagrangian();
    if (keys.checkpoint_every > 0 && m % keys.checkpoint_every == 0) write_checkpoint();
    if (m % 16 == 0 || m == cfg.steps) {
      const auto row = ac.series_row();
      char status[200];
      std::snprintf(status, sizeof status,
                    "t %.5f s, cycle %.3f, P_LV %.1f mmHg, P_Ao %.1f mmHg, Q_out %.1f ml/s, "
                    "Q_valve %.1f ml/s, CFL %.3f",
                    row[0], std::fmod(row[0], cycle) / cycle, row[1], row[2], row[5], row[6], cfl);
      progress.update(double(m), status);
    }
    if (g_stop_signal) {
      spdlog::warn("signal {} at step {}: writing a checkpoint and stopping", int(g_stop_signal),
                   m);
      if (!(keys.checkpoint_every > 0 && m % keys.checkpoint_every == 0)) write_checkpoint();
      rc = 128 + int(g_stop_signal);
      break;
    }
  }
  const double total_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  progress.finish();
  series->sync();
  const long steps = ns.state().step - step0;
  const double loop_output_s = output_s - output_before_s;
  spdlog::info(
      "{} steps in {:.2f} s: {:.2f} ms/step, {:.1f} ns per cell-step (output {:.2f} s; "
      "{:.2f} ms/step without the output written during the steps)",
      steps, total_s, 1e3 * total_s / std::max(1L, steps),
      1e9 * total_s / (double(cells) * std::max(1L, steps)), output_s,
      1e3 * (total_s - loop_output_s) / std::max(1L, steps));
  {
    // Fluid stages in ns per cell-step (NavierStokes::times(), summed over this process's steps).
    const StageTimes& t = ns.times();
    const double per = 1e9 / (double(cells) * double(std::max(1L, t.steps)));
    // With the convection fused into the momentum pass (FluidProperties::fuse_convection) its
    // time is in the momentum figure.
    const bool fused = t.convection * per < 0.05;
    // The divergence of u* is taken inside the momentum pass where it can be (navier_stokes.cc).
    const bool div_fused = t.divergence == 0.0;
    spdlog::info(
        "fluid stages (ns per cell-step, {} steps): ghosts {:.1f}, {} {:.1f}, {}{}"
        "pressure {:.1f}, projection {:.1f}, fluid total {:.1f}; whole step {:.1f}",
        t.steps, t.ghosts * per,
        std::string(fused ? "convection+viscous+damping" : "viscous+damping") +
            (div_fused ? "+divergence" : ""),
        t.viscous * per,
        fused ? std::string() : fmt::format("convection {:.1f}, ", t.convection * per),
        div_fused ? std::string() : fmt::format("divergence {:.1f}, ", t.divergence * per),
        t.pressure * per, t.projection * per, t.total() * per,
        1e9 * total_s / (double(cells) * double(std::max(1L, steps))));
  }
  if (ib) spdlog::info("{}", ib->timing_table());
  return rc;
}

int run_aortic_resume(const DriverOptions& opt) {
  ParamMap root = ParamMap::load_file(opt.config_path);
  if (!root.has("circulation"))
    throw InputError(opt.config_path +
                     ": --resume needs an aortic run file (a `circulation:` section)");
  return run_aortic(opt, root, true);
}

}  // namespace hv::fsi
