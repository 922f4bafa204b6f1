#include "fsirun/run/run_file.h"

#include "common/errors.h"

namespace hv::fsi {

namespace {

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

}  // namespace

RunFile RunFile::parse(const std::string& path, const char* aortic_only) {
  ParamMap root = ParamMap::load_file(path);
  if (aortic_only && !root.has("circulation"))
    throw InputError(path + ": " + aortic_only +
                     " needs an aortic run file (a `circulation:` section)");
  return parse(std::move(root));
}

RunFile RunFile::parse(ParamMap root) {
  RunFile f{std::move(root), {}, {}, {}, {}};
  ParamMap& r = f.root;
  RunConfig& c = f.run;
  c.base_dir = r.file_dir();
  {
    ParamMap box = r.map("box");
    read_box(box, c);
  }
  {
    ParamMap faces = r.map("faces");
    read_faces(faces, c);
  }
  if (auto fl = r.optional_map("fluid")) read_fluid(*fl, c);
  if (auto in = r.optional_map("initial")) read_initial(*in, c);
  const auto force = r.numbers("body_force_dyn_per_cm3", {0.0, 0.0, 0.0});
  if (force.size() != 3) r.fail("body_force_dyn_per_cm3", "needs 3 numbers");
  c.body_force = {force[0], force[1], force[2]};
  {
    ParamMap t = r.map("time");
    read_time(t, c);
  }
  if (auto d = r.optional_map("damping")) {
    c.damping = read_damping(*d);
    if (c.fluid.crank_nicolson && c.damping->kappa_factor > 0)
      r.fail("damping",
             "fluid.viscous: crank_nicolson takes no damping (its solve is a periodic FFT)");
  }
  if (auto p = r.optional_map("pressure_solver")) c.pressure = read_pressure_solver(*p);
  c.has_structures = r.has("structures");
  if (r.has("circulation")) {
    f.keys = read_run_keys(r);
    aortic::AorticCaseConfig a;
    {
      ParamMap m = r.map("circulation");
      a.circulation = aortic::CirculationParams::from_params(m);  // calls done()
    }
    {
      ParamMap m = r.map("vessel");
      a.vessel = aortic::VesselParams::from_params(m);
      m.done();
    }
    if (auto m = r.optional_map("valve")) {
      a.valve = aortic::ValveParams::from_params(*m);
      m->done();
    }
    f.aortic = std::move(a);
  }
  if (c.has_structures) f.structures = r.list("structures");
  return f;
}

std::string RunFile::done() {
  root.done();
  return root.resolved_yaml();
}

}  // namespace hv::fsi
