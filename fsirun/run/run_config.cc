#include "fsirun/run/run_config.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/errors.h"
#include "common/structure_io.h"
#include "common/units.h"

namespace hv::fsi {

namespace {

const char* kFaceNames[6] = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};

double read_pressure(ParamMap& m) {
  const bool mm = m.has("pressure_mmHg"), cgs = m.has("pressure_dyn_per_cm2");
  if (mm && cgs)
    m.fail("pressure_dyn_per_cm2", "give either pressure_mmHg or pressure_dyn_per_cm2");
  if (cgs) return m.number("pressure_dyn_per_cm2");
  return units::mmhg_to_cgs(m.number("pressure_mmHg", 0.0));
}

Opening read_opening(ParamMap& o, int axis, const std::string& base_dir) {
  Opening op;
  op.name = o.string("name");
  op.pressure = read_pressure(o);
  const auto ta = tangential_axes(axis);
  const int given = int(o.has("circle")) + int(o.has("polygon_cm")) + int(o.has("ring_file"));
  if (given != 1) o.fail("", "an opening needs exactly one of circle, polygon_cm, ring_file");
  if (o.has("circle")) {
    ParamMap c = o.map("circle");
    const auto centre = c.numbers("centre_cm", 2);
    const double r = c.number("radius_cm", Range::positive());
    const long k = c.integer("vertices", 64, Range::at_least(3));
    c.done();
    for (long i = 0; i < k; ++i) {
      const double t = 2.0 * units::kPi * double(i) / double(k);
      op.polygon.push_back({centre[0] + r * std::cos(t), centre[1] + r * std::sin(t)});
    }
  } else if (o.has("polygon_cm")) {
    const auto v = o.numbers("polygon_cm", 0);
    if (v.size() < 6 || v.size() % 2)
      o.fail("polygon_cm", "needs an even count >= 6 (a0, b0, a1, b1, ...)");
    for (size_t i = 0; i < v.size(); i += 2) op.polygon.push_back({v[i], v[i + 1]});
  } else {
    std::string path = o.string("ring_file");
    if (!path.empty() && path[0] != '/') path = base_dir + "/" + path;
    o.check_file("ring_file", path);
    std::vector<Vec3> pts;
    try {
      pts = read_vertex_file(path);
    } catch (const hv::InputError&) {
      throw;
    } catch (const std::exception& e) {
      o.fail("ring_file", e.what());
    }
    if (pts.size() < 3) o.fail("ring_file", "ring has fewer than 3 points");
    for (const auto& p : pts) op.polygon.push_back({p[ta[0]], p[ta[1]]});
  }
  return op;
}

}  // namespace

const char* face_name(int f) { return kFaceNames[f]; }

void read_box(ParamMap& box, RunConfig& c) {
  const auto lo = box.numbers("lo_cm", {0.0, 0.0, 0.0});
  const auto cells = box.numbers("cells", 3, Range::closed(1, 100000));
  if (lo.size() != 3) box.fail("lo_cm", "needs 3 numbers");
  for (int a = 0; a < 3; ++a) {
    if (cells[a] != std::floor(cells[a])) box.fail("cells", "cell counts must be integers");
    c.grid.n[a] = int(cells[a]);
    c.grid.lo[a] = lo[a];
  }
  {
    // The fields alone take about 180 bytes per cell (velocity, its previous step, momentum
    // right-hand sides, pressure, transform buffers: measured as the peak resident size of
    // box-only runs at 32^3 to 96^3). A box that cannot fit is refused before anything is
    // allocated.
    constexpr double kBytesPerCell = 180.0;
    const double need = cells[0] * cells[1] * cells[2] * kBytesPerCell;
    const double have = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
    if (have > 0 && need > have)
      box.fail("cells",
               fmt::format(
                   "{:g} x {:g} x {:g} cells need at least {:.3g} GB, this machine has {:.3g} GB",
                   cells[0], cells[1], cells[2], need / 1e9, have / 1e9),
               fmt::format("a box that fits the memory, about {:.3g} cells at most",
                           have / kBytesPerCell));
  }
  if (box.has("h_cm") == box.has("extents_cm"))
    box.fail("h_cm", "give exactly one of h_cm, extents_cm");
  if (box.has("h_cm")) {
    c.grid.h = box.number("h_cm", Range::positive());
  } else {
    const auto ext = box.numbers("extents_cm", 3, Range::positive());
    c.grid.h = ext[0] / c.grid.n[0];
    for (int a = 1; a < 3; ++a)
      if (std::abs(ext[a] / c.grid.n[a] - c.grid.h) > 1e-12 * c.grid.h)
        box.fail("extents_cm", "extents / cells must give one uniform spacing h");
  }
  box.done();
}

void read_faces(ParamMap& faces, RunConfig& c) {
  for (int f = 0; f < 6; ++f) {
    FaceCondition& fc = c.faces[f];
    auto m = faces.optional_map(kFaceNames[f]);
    if (!m) continue;  // default: no-slip wall
    const std::string kind = m->choice("kind", {"periodic", "velocity", "traction", "mixed"});
    if (kind == "periodic") {
      fc.kind = FaceKind::kPeriodic;
    } else if (kind == "velocity") {
      fc.kind = FaceKind::kVelocity;
      fc.normal_velocity = m->number("normal_velocity_cm_per_s", 0.0);
    } else if (kind == "traction") {
      fc.kind = FaceKind::kTraction;
      fc.pressure = read_pressure(*m);
    } else {
      fc.kind = FaceKind::kMixed;
      ParamList ol = m->list("openings");
      if (ol.size() == 0) m->fail("openings", "a mixed face needs at least one opening");
      for (auto& o : ol) {
        fc.openings.push_back(read_opening(o, f / 2, c.base_dir));
        o.done();
      }
    }
    m->done();
  }
  for (int a = 0; a < 3; ++a) {
    const bool p0 = c.faces[2 * a].kind == FaceKind::kPeriodic,
               p1 = c.faces[2 * a + 1].kind == FaceKind::kPeriodic;
    if (p0 != p1)
      faces.fail(kFaceNames[2 * a + (p0 ? 1 : 0)],
                 "periodic must be set on both faces of the axis");
    c.grid.periodic[a] = p0;
  }
  // Mixed faces: every opening must hold at least one boundary cell centre.
  for (int f = 0; f < 6; ++f) {
    if (c.faces[f].kind != FaceKind::kMixed) continue;
    try {
      BoxBoundary probe(c.grid, c.faces);
    } catch (const std::invalid_argument& e) {
      faces.fail(kFaceNames[f], e.what());
    }
  }
  faces.done();
}

void read_fluid(ParamMap& fl, RunConfig& c) {
  c.fluid.rho = fl.number("rho_g_per_cm3", 1.0, Range::positive());
  c.fluid.mu = fl.number("mu_poise", 0.04, Range::non_negative());
  const std::string conv =
      fl.choice("convection", "upwind_biased3", {"upwind_biased3", "upwind2", "centred2", "none"});
  c.fluid.stokes = conv == "none";
  c.fluid.convection = conv == "upwind2"    ? ConvectionScheme::kUpwind2
                       : conv == "centred2" ? ConvectionScheme::kCentred2
                                            : ConvectionScheme::kUpwindBiased3;
  c.fluid.crank_nicolson =
      fl.choice("viscous", "explicit", {"explicit", "crank_nicolson"}) == "crank_nicolson";
  if (c.fluid.crank_nicolson && !(c.grid.periodic[0] && c.grid.periodic[1] && c.grid.periodic[2]))
    fl.fail("viscous", "crank_nicolson needs every axis periodic", "viscous: explicit");
  // The Darcy region (fsirun/fluid/darcy_region.h): H = 0 deep in strongly damped regions.
  const bool darcy = fl.choice("damped_momentum", "darcy", {"darcy", "whole"}) == "darcy";
  const double kdt = fl.number("darcy_kappa_dt_min", 100.0, Range::at_least(10.0));
  const long margin = fl.integer("darcy_margin_cells", 3, Range::closed(2, 16));
  c.fluid.darcy_kappa_dt_min = darcy ? kdt : 0.0;
  c.fluid.darcy_margin_cells = int(margin);
  fl.done();
}

void read_initial(ParamMap& in, RunConfig& c) {
  c.initial = in.choice("kind", "zero", {"zero", "taylor_green", "uniform"});
  if (c.initial == "taylor_green") c.initial_amplitude = in.number("amplitude_cm_per_s", 1.0);
  if (c.initial == "uniform") {
    const auto v = in.numbers("velocity_cm_per_s", 3);
    c.initial_velocity = {v[0], v[1], v[2]};
  }
  in.done();
}

void read_time(ParamMap& t, RunConfig& c) {
  c.dt = t.number("dt_s", Range::positive());
  if (t.has("steps") == t.has("end_time_s"))
    t.fail("steps", "give exactly one of steps, end_time_s");
  // At most 1e9 steps: a year of wall time at 30 ms per step; anything longer is a typo (and
  // end_time_s / dt_s beyond a long would wrap around to a few steps).
  constexpr double kMaxSteps = 1e9;
  if (t.has("steps")) {
    c.steps = t.integer("steps", Range::closed(1, kMaxSteps));
  } else {
    const double te = t.number("end_time_s", Range::positive());
    if (te / c.dt > kMaxSteps)
      t.fail("end_time_s",
             fmt::format("{:g} s at dt_s {:g} s is {:.3g} steps", te, c.dt, te / c.dt),
             fmt::format("at most {:g} steps: end_time_s <= {:g} s", kMaxSteps, kMaxSteps * c.dt));
    c.steps = std::max(1L, long(std::llround(te / c.dt)));
  }
  c.output_every = t.integer("output_every_steps", 0, Range::at_least(0));
  const double nu_number = c.fluid.mu / c.fluid.rho * c.dt / (c.grid.h * c.grid.h);
  if (!c.fluid.crank_nicolson && nu_number > kMaxViscousNumber)
    t.fail("dt_s",
           "explicit viscosity needs nu dt / h^2 <= 1/12, here " + std::to_string(nu_number),
           "dt_s <= " +
               std::to_string(kMaxViscousNumber * c.grid.h * c.grid.h * c.fluid.rho / c.fluid.mu));
  t.done();
}

CylinderDamping read_damping(ParamMap& d) {
  CylinderDamping cd;
  ParamMap cyl = d.map("outside_cylinder");
  cd.axis = int(cyl.integer("axis", Range::closed(0, 2)));
  const auto cc = cyl.numbers("centre_cm", 3);
  cd.centre = {cc[0], cc[1], cc[2]};
  cd.radius = cyl.number("radius_cm", Range::positive());
  cyl.done();
  cd.kappa_factor = d.number("kappa_factor", 0.25, Range::non_negative());
  d.done();
  return cd;
}

PressureSolverOptions read_pressure_solver(ParamMap& p) {
  PressureSolverOptions o;
  const std::string method = p.choice("mixed_face_method", "auto", {"auto", "capacitance", "pcg"});
  o.method = method == "capacitance" ? MixedFaceMethod::kCapacitance
             : method == "pcg"       ? MixedFaceMethod::kPcg
                                     : MixedFaceMethod::kAuto;
  o.max_capacitance_cells = int(p.integer("max_capacitance_cells", 8000, Range::at_least(1)));
  o.mixed_as_wall = p.choice("mixed_preconditioner", "wall", {"wall", "traction"}) == "wall";
  o.rel_tolerance = p.number("tolerance", 1e-14, Range::positive());
  o.max_iterations = int(p.integer("max_iterations", 200, Range::at_least(1)));
  o.planner_measure = p.choice("fftw_planner", "estimate", {"estimate", "measure"}) == "measure";
  p.done();
  return o;
}

}  // namespace hv::fsi
