#include "fsirun/run/ibamr_export.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/cli.h"
#include "common/errors.h"
#include "common/manifest.h"
#include "common/params.h"
#include "common/structure_io.h"
#include "fsirun/aortic/aortic_case.h"
#include "fsirun/fluid/fluid_interface.h"
#include "fsirun/ib/ib_method.h"
#include "fsirun/run/run_config.h"
#include "fsirun/run/run_file.h"

namespace hv::fsi {

namespace {

namespace fs = std::filesystem;
using D = IbamrDriverConstants;

// The grid and ghost rules the IB parser places and checks the structures on; nothing advances.
class GridOnly final : public FluidInterface {
 public:
  GridOnly(const MacGrid& g, const std::array<FaceCondition, 6>& faces) : g_(g), faces_(faces) {}
  const MacGrid& grid() const override { return g_; }
  const FaceField& velocity() const override { return u_; }
  const FaceField& previous_velocity() const override { return u_; }
  void advance(const FaceField&, double) override {
    throw std::logic_error("--export-ibamr: the grid-only fluid does not advance");
  }
  // As NavierStokes::ghost_rule: even for the normal component on a traction or mixed face.
  GhostRule ghost_rule(int component, int axis, int side) const override {
    if (g_.periodic[axis]) return GhostRule::kPeriodic;
    if (component != axis) return GhostRule::kOdd;
    const FaceKind k = faces_[face_id(axis, side)].kind;
    return (k == FaceKind::kTraction || k == FaceKind::kMixed) ? GhostRule::kEven : GhostRule::kOdd;
  }
  double time() const override { return 0.0; }

 private:
  MacGrid g_;
  std::array<FaceCondition, 6> faces_;
  FaceField u_;
};

// The shortest decimal that reads back as the same double, always with a '.' or an exponent
// (SAMRAI's parser takes a literal without either as an integer).
std::string num(double v) {
  char b[40];
  for (int p = 15; p <= 17; ++p) {
    std::snprintf(b, sizeof b, "%.*g", p, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  std::string s = b;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}
std::string quoted(const std::string& s) { return "\"" + s + "\""; }

bool same(double a, double b) {
  return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

// One structure of `structures:` as the run file lists it (the IB parser reads and checks the
// same keys; this pass only remembers where the files are and the per-structure switches).
struct ListedStructure {
  std::string name, dir;
  std::string kernel = "IB_5";
  bool held = false;
  bool springs = true, targets = true, beams = true;
  double b_circ = 0, b_rad = 0;
  bool has_b = false;
  std::string b_key;  // the key that gave b (manifest or b_circ), for messages
};

std::vector<ListedStructure> list_structures(const std::string& config_path) {
  ParamMap root = ParamMap::load_file(config_path);
  const std::string base = root.file_dir();
  std::vector<ListedStructure> out;
  auto list = root.optional_list("structures");
  if (!list) return out;
  for (ParamMap& item : *list) {
    ListedStructure s;
    s.name = item.string("name");
    const std::string dir = item.string("dir", ".");
    s.dir = fs::path(dir).is_absolute() ? dir : (fs::path(base) / dir).lexically_normal().string();
    s.kernel = item.string("kernel", "IB_5");
    s.held = item.string("hold", "markers") == "damping";
    s.springs = item.boolean("enable_springs", true);
    s.targets = item.boolean("enable_targets", true);
    s.beams = item.boolean("enable_beams", true);
    if (item.has("manifest")) {
      const std::string m = item.string("manifest");
      const ValveManifest vm =
          read_manifest(fs::path(m).is_absolute() ? m : (fs::path(base) / m).string());
      s.b_circ = vm.b_circ;
      s.b_rad = vm.b_rad;
      s.has_b = true;
      s.b_key = "manifest";
    } else if (item.has("b_circ") || item.has("b_rad")) {
      s.b_circ = item.number("b_circ", 0.0);
      s.b_rad = item.number("b_rad", 0.0);
      s.has_b = true;
      s.b_key = "b_circ";
    }
    out.push_back(s);
  }
  return out;
}

// Everything the deck and the files need, gathered and checked before anything is written.
struct Case {
  RunConfig cfg;
  aortic::AorticCaseConfig acfg;
  std::unique_ptr<aortic::AorticCase> ac;
  long checkpoint_every = 0;
  double cfl_max = 0.5;
  struct Placed {
    ListedStructure listed;
    std::vector<Vec3> vertices;  // placed as fsirun places them
  };
  std::vector<Placed> structures;
  Structure wall;
  std::string kernel = "IB_5";
  std::vector<std::string> differences;
};

// What main_aorta.cpp fixes: the inlet on x_hi, the outlet on z_hi, no periodic axis, the
// Windkessel start-up.
void check_fixed_by_driver(const Case& c, const std::string& config_path) {
  const auto& v = c.ac->vessel();
  const std::string vm = c.acfg.vessel.manifest;
  if (v.inlet.axis != 0 || v.inlet.side != 1)
    throw InputError(vm + ": the inlet ring lies on the " +
                     face_name(face_id(v.inlet.axis, v.inlet.side)) +
                     " face; main_aorta.cpp puts the inlet (LVOT) on x_hi");
  if (v.outlet.axis != 2 || v.outlet.side != 1)
    throw InputError(vm + ": the outlet ring lies on the " +
                     face_name(face_id(v.outlet.axis, v.outlet.side)) +
                     " face; main_aorta.cpp puts the outlet (aorta) on z_hi");
  for (int a = 0; a < 3; ++a)
    if (c.cfg.grid.periodic[a])
      throw InputError(config_path + ": faces: main_aorta.cpp has no periodic axis");
  const auto& wk = c.acfg.circulation.windkessel;
  const std::string wk_key = config_path + ": circulation.windkessel.";
  if (!same(wk.rcr_on_time_s, D::kRcrOnTime_s))
    throw InputError(wk_key + "rcr_on_time_s: main_aorta.cpp fixes it at 0.2 s");
  if (!same(wk.equal_pressure_until_s, D::kEqualFraction * D::kRcrOnTime_s))
    throw InputError(wk_key +
                     "equal_pressure_until_s: main_aorta.cpp fixes it at 0.1 rcr_on_time = 0.02 s");
  if (!same(wk.ramp_start_lv_time_s, D::kRampStartFraction * D::kRcrOnTime_s))
    throw InputError(wk_key +
                     "ramp_start_lv_time_s: main_aorta.cpp fixes it at rcr_on_time / 2 = 0.1 s");
  if (!wk.initial_equal_to_ventricle)
    throw InputError(wk_key + "initial_equal_to_ventricle: main_aorta.cpp fixes it at true");
}

// Every listed structure with its vertices placed as fsirun places them; spring functions
// and their b as main_aorta.cpp compiles them in, one kernel for all.
// ib is null only without structures (listed is then empty).
void place_structures(Case& c, const std::vector<ListedStructure>& listed, const ib::IBMethod* ib,
                      const std::string& config_path) {
  std::set<std::string> kernels;
  for (size_t i = 0; i < listed.size(); ++i) {
    const ListedStructure& s = listed[i];
    Case::Placed p{s, {}};
    if (s.held) {
      for (const auto& h : ib->held_structures())
        if (h.name == s.name) p.vertices = h.vertices;
      c.differences.push_back("structure " + s.name +
                              ": hold: damping in fsirun; target points (its every vertex) here");
    } else {
      const auto& r = ib->structure(s.name);
      p.vertices.assign(ib->positions().begin() + long(r.begin),
                        ib->positions().begin() + long(r.end));
    }
    kernels.insert(s.kernel);
    // Spring functions 2 and 3 are the driver's compiled-in laws: their b must be its b.
    std::set<int> fns;
    if (fs::exists(s.dir + "/" + s.name + ".spring"))
      for (const auto& sp : read_spring_file(s.dir + "/" + s.name + ".spring")) fns.insert(sp.fn);
    for (int fn : fns)
      if (fn < 0 || fn > 4)
        throw InputError(s.dir + "/" + s.name + ".spring: spring function " + std::to_string(fn) +
                         ": main_aorta.cpp registers 0 (linear) to 4 only");
    const std::string where = config_path + ": structures[" + std::to_string(i) + "]." + s.b_key;
    if (fns.count(2) && !same(s.b_circ, D::kBCirc))
      throw InputError(where + ": b_circ " + num(s.b_circ) +
                       " differs from main_aorta.cpp's spring function 2 (b = " + num(D::kBCirc) +
                       ")");
    if (fns.count(3) && !same(s.b_rad, D::kBRad))
      throw InputError(where + ": b_rad " + num(s.b_rad) +
                       " differs from main_aorta.cpp's spring function 3 (b = " + num(D::kBRad) +
                       ")");
    c.structures.push_back(std::move(p));
  }
  if (kernels.size() > 1)
    throw InputError(config_path +
                     ": structures: kernels IB_4 and IB_5 mixed; IBMethod has one delta_fcn");
  if (!kernels.empty()) c.kernel = *kernels.begin();
}

void wall_targets_in_box(Case& c) {
  const auto& v = c.ac->vessel();
  const std::string vm = c.acfg.vessel.manifest;
  // The vessel wall as the reference's target points, points within h/2 of a bounded face left
  // out as fsirun's `vessel.wall: targets` does.
  const Structure all = aortic::wall_targets(v.wall, c.acfg.vessel, "vessel_wall");
  c.wall.name = "vessel_wall";
  const auto lo = c.cfg.grid.lo, hi = c.cfg.grid.hi();
  const double h = c.cfg.grid.h;
  for (const auto& t : all.targets) {
    const Vec3 x = all.vertices[size_t(t.idx)];
    bool inside = true;
    for (int e = 0; e < 3; ++e)
      if (x[e] < lo[e] + 0.5 * h || x[e] > hi[e] - 0.5 * h) inside = false;
    if (!inside) continue;
    c.wall.vertices.push_back(x);
    auto t2 = t;
    t2.idx = int(c.wall.vertices.size() - 1);
    c.wall.targets.push_back(t2);
  }
  if (c.wall.vertices.empty())
    throw InputError(vm + ": the vessel gives no wall point inside the box");
}

void list_differences(Case& c) {
  // What the deck carries instead of the run's choice.
  auto& d = c.differences;
  const auto& fl = c.cfg.fluid;
  const char* conv = fl.stokes                                      ? "none (Stokes)"
                     : fl.convection == ConvectionScheme::kUpwind2  ? "upwind2"
                     : fl.convection == ConvectionScheme::kCentred2 ? "centred2"
                                                                    : "upwind_biased3";
  d.push_back(std::string("convection: fsirun ") + conv +
              ", AB2; here PPM, advective form, AB2 (the reference)");
  d.push_back(std::string("viscosity: fsirun ") +
              (fl.crank_nicolson ? "Crank-Nicolson" : "explicit AB2") +
              "; here Crank-Nicolson (IBAMR's TRAPEZOIDAL_RULE)");
  d.push_back("pressure: fsirun projects once per step; here IBAMR's coupled FGMRES Stokes solve");
  if (c.acfg.vessel.wall == "damping")
    d.push_back("vessel wall: fsirun's damping wall (outside the vessel at " +
                num(c.acfg.vessel.outside_kappa_factor) +
                " x 0.25 rho/dt); here the target points of vessel.targets (" +
                std::to_string(c.wall.vertices.size()) + " points, kappa " +
                num(c.acfg.vessel.target_kappa) + " dyn/cm) and the driver's 0.25 rho/dt outside");
  else if (!same(c.acfg.vessel.outside_kappa_factor, 1.0))
    d.push_back("damping outside the vessel: fsirun " + num(c.acfg.vessel.outside_kappa_factor) +
                " x 0.25 rho/dt; here the driver's 0.25 rho/dt");
  if (!c.acfg.vessel.damp_outside)
    d.push_back("damping outside the vessel: off (no VESSEL_FILENAME)");
  if (c.acfg.vessel.mask != "flood_fill")
    d.push_back("outside mask: fsirun " + c.acfg.vessel.mask +
                "; here the driver's flood fill from the wall points");
  if (fl.darcy_kappa_dt_min > 0)
    d.push_back("Darcy region (fsirun only): here the full momentum equation everywhere");
  d.push_back(
      "the reference's fourth structure (aorta_384_flow_extender_inside) has no counterpart and is "
      "not written");
}

Case read_case(const std::string& config_path) {
  Case c;
  RunFile f = RunFile::parse(config_path, "--export-ibamr");
  c.cfg = f.run;
  c.checkpoint_every = f.keys->checkpoint_every;
  c.cfl_max = f.keys->cfl_max;
  if (f.root.has("closed_valve_wall"))
    f.root.fail("closed_valve_wall",
                "main_aorta.cpp has no closed-valve wall; the IBAMR deck cannot carry it");
  c.acfg = *f.aortic;
  c.ac = std::make_unique<aortic::AorticCase>(c.acfg, c.cfg.grid, c.cfg.dt, c.cfg.fluid.rho);
  const auto faces = c.ac->face_conditions();
  const std::vector<ListedStructure> listed = list_structures(config_path);
  GridOnly grid_only(c.cfg.grid, faces);
  const auto mount = c.ac->valve_mount();
  std::unique_ptr<ib::IBMethod> ib;
  if (c.cfg.has_structures)
    ib = ib::IBMethod::from_list(&*f.structures, grid_only, c.cfg.base_dir,
                                 mount ? &mount->T : nullptr);
  f.done();

  check_fixed_by_driver(c, config_path);
  place_structures(c, listed, ib.get(), config_path);
  wall_targets_in_box(c);
  list_differences(c);
  return c;
}

// The deck's header (what differs from the fsirun run), the physics, the grid and the
// circulation model.
void deck_parameters(std::ostringstream& o, const std::string& config_path, const Case& c,
                     const std::string& vessel_file) {
  const MacGrid& g = c.cfg.grid;
  const auto hi = g.hi();
  const auto& wk = c.acfg.circulation.windkessel;
  o << "// IBAMR input deck for main_aorta.cpp (alexkaiser/heart_valves 8e666fd, "
       "USE_CIRC_MODEL_AORTA and\n"
       "// ENABLE_INSTRUMENTS) on IBAMR 0.13.0, written by "
    << version_string() << " fsirun --export-ibamr\n// from " << config_path << " (sha256 "
    << sha256_file(config_path)
    << ").\n// Run from this folder:\n"
       "//   mpirun -np <ranks> main_aorta input_aortic -velocity_ksp_type cg -velocity_pc_type "
       "none \\\n"
       "//       -velocity_ksp_max_it 1 -velocity_ksp_norm_type none\n"
       "// Different from the fsirun run:\n";
  for (const auto& s : c.differences) o << "//   " << s << "\n";
  o << "\n// physical parameters (cgs)\n"
    << "MU  = " << num(c.cfg.fluid.mu) << "\n"
    << "RHO = " << num(c.cfg.fluid.rho) << "\n\n"
    << "// grid: one level, uniform\n"
    << "MAX_LEVELS = 1\nREF_RATIO  = 4\n"
    << "NX = " << g.n[0] << "\nNY = " << g.n[1] << "\nNZ = " << g.n[2] << "\n"
    << "DX = " << num(g.h) << "\n"
    << "X_LOW = " << num(g.lo[0]) << "\nY_LOW = " << num(g.lo[1]) << "\nZ_LOW = " << num(g.lo[2])
    << "\n"
    << "X_HIGH = " << num(hi[0]) << "\nY_HIGH = " << num(hi[1]) << "\nZ_HIGH = " << num(hi[2])
    << "\n\n"
    << "// circulation model (main_aorta.cpp, CirculationModel_aorta.cpp)\n"
    << "R_proximal = " << num(wk.R_p) << "\n"
    << "C = " << num(wk.C) << "\n"
    << "R_distal = " << num(wk.R_d) << "\n"
    << "P_aorta_0_MMHG = " << num(wk.P_wk0_mmHg) << "\n"
    << "CYCLE_DURATION = " << num(c.acfg.circulation.cycle_s) << "\n"
    << "FOURIER_COEFFS_FILENAME_VENTRICLE = \"fourier_coeffs_ventricle.txt\"\n"
    << "BOUNDARY_FILENAME_VENTRICLE = \"lvot_bdry.vertex\"\n"
    << "BOUNDARY_FILENAME_AORTA = \"aorta_bdry.vertex\"\n";
  if (!vessel_file.empty()) o << "VESSEL_FILENAME = " << quoted(vessel_file) << "\n";
}

// The solver parameters, the initial conditions, the IB integrator and the structures.
void deck_solver(std::ostringstream& o, const Case& c, const std::vector<std::string>& names) {
  o << "MAX_RESTART_TO_WRITE = 20   // the driver stops after this many restart dumps (its "
       "watchdog restarts it)\n\n"
    << "// solver parameters\n"
    << "DELTA_FUNCTION      = " << quoted(c.kernel) << "\n"
    << "SOLVER_TYPE         = \"STAGGERED\"\n"
    << "START_TIME          = 0.0\n"
    << "END_TIME            = " << num(double(c.cfg.steps) * c.cfg.dt) << "   // " << c.cfg.steps
    << " steps\n"
    << "GROW_DT             = 2.0\n"
    << "NUM_CYCLES          = 1\n"
    << "CONVECTIVE_TS_TYPE  = \"ADAMS_BASHFORTH\"\n"
    << "CONVECTIVE_OP_TYPE  = \"PPM\"\n"
    << "CONVECTIVE_FORM     = \"ADVECTIVE\"\n"
    << "NORMALIZE_PRESSURE  = FALSE\n"
    << "CFL_MAX             = " << num(c.cfl_max)
    << "   // with ERROR_ON_DT_CHANGE: a stop above it, as fsirun's guards.cfl_max\n"
    << "DT                  = " << num(c.cfg.dt) << "\n"
    << "ERROR_ON_DT_CHANGE  = TRUE\n"
    << "VORTICITY_TAGGING   = TRUE\n"
    << "TAG_BUFFER          = 2\n"
    << "REGRID_CFL_INTERVAL = 0.5\n"
    << "OUTPUT_U            = TRUE\nOUTPUT_P            = TRUE\nOUTPUT_F            = TRUE\n"
    << "OUTPUT_OMEGA        = TRUE\nOUTPUT_DIV_U        = FALSE\n"
    << "ENABLE_LOGGING      = TRUE\n\n"
    << "VelocityInitialConditions {\n   function_0 = \"0.0\"\n   function_1 = \"0.0\"\n   "
       "function_2 = \"0.0\"\n}\n\n"
    << "PressureInitialConditions {\n   function = \"0.0\"\n}\n\n"
    << "IBHierarchyIntegrator {\n"
       "   start_time          = START_TIME\n   end_time            = END_TIME\n   grow_dt         "
       "    = GROW_DT\n"
       "   num_cycles          = NUM_CYCLES\n   regrid_cfl_interval = REGRID_CFL_INTERVAL\n"
       "   dt_max              = DT\n   error_on_dt_change  = ERROR_ON_DT_CHANGE\n   tag_buffer    "
       "      = TAG_BUFFER\n"
       "   enable_logging      = ENABLE_LOGGING\n}\n\n"
    << "IBMethod {\n   delta_fcn      = DELTA_FUNCTION\n   enable_logging = ENABLE_LOGGING\n}\n\n"
    << "IBStandardInitializer {\n   max_levels      = MAX_LEVELS\n   structure_names = ";
  for (size_t i = 0; i < names.size(); ++i) o << (i ? ", " : "") << quoted(names[i]);
  o << "\n";
  for (size_t i = 0; i < names.size(); ++i) {
    o << "   " << names[i] << " {\n      level_number = 0\n";
    if (i < c.structures.size()) {
      const ListedStructure& s = c.structures[i].listed;
      if (!s.springs) o << "      enable_springs = FALSE\n";
      if (!s.beams) o << "      enable_beams = FALSE\n";
      if (!s.targets && !s.held) o << "      enable_target_points = FALSE\n";
    }
    o << "   }\n";
  }
}

// The fluid integrator, Main (output cadence), the geometry and the gridding.
void deck_hierarchy(std::ostringstream& o, const Case& c) {
  const MacGrid& g = c.cfg.grid;
  o << "}\n\n"
    << "INSStaggeredHierarchyIntegrator {\n"
       "   mu                            = MU\n   rho                           = RHO\n"
       "   start_time                    = START_TIME\n   end_time                      = "
       "END_TIME\n"
       "   grow_dt                       = GROW_DT\n   convective_time_stepping_type = "
       "CONVECTIVE_TS_TYPE\n"
       "   convective_op_type            = CONVECTIVE_OP_TYPE\n   convective_difference_form    = "
       "CONVECTIVE_FORM\n"
       "   normalize_pressure            = NORMALIZE_PRESSURE\n   cfl                           = "
       "CFL_MAX\n"
       "   dt_max                        = DT\n   using_vorticity_tagging       = "
       "VORTICITY_TAGGING\n"
       "   vorticity_abs_thresh          = 0.125\n   tag_buffer                    = TAG_BUFFER\n"
       "   output_U                      = OUTPUT_U\n   output_P                      = OUTPUT_P\n"
       "   output_F                      = OUTPUT_F\n   output_Omega                  = "
       "OUTPUT_OMEGA\n"
       "   output_Div_U                  = OUTPUT_DIV_U\n   enable_logging                = "
       "ENABLE_LOGGING\n}\n\n"
    << "Main {\n   solver_type = SOLVER_TYPE\n   log_file_name = \"IB3d.log\"\n   log_all_nodes = "
       "FALSE\n"
    << "   viz_writer = \"VisIt\", \"Silo\"\n"
    << "   viz_dump_interval = " << c.cfg.output_every << "   // fsirun time.output_every_steps\n"
    << "   viz_dump_dirname = \"viz_IB3d\"\n   visit_number_procs_per_file = 1\n"
    << "   restart_dump_interval = " << c.checkpoint_every
    << "   // fsirun checkpoint.interval_steps\n"
    << "   restart_dump_dirname = \"restart_IB3d\"\n"
    << "   data_dump_interval = 0\n   data_dump_dirname = \"hier_data_IB3d\"\n   "
       "timer_dump_interval = 0\n}\n\n"
    << "CartesianGeometry {\n   domain_boxes = [ (0,0,0) , (" << g.n[0] - 1 << "," << g.n[1] - 1
    << "," << g.n[2] - 1
    << ") ]\n   x_lo = X_LOW, Y_LOW, Z_LOW\n   x_up = X_HIGH, Y_HIGH, Z_HIGH\n   "
       "periodic_dimension = 0, 0, 0\n}\n\n"
    << "GriddingAlgorithm {\n   max_levels = MAX_LEVELS\n   ratio_to_coarser {\n"
       "      level_1 = REF_RATIO, REF_RATIO, REF_RATIO\n   }\n"
       "   largest_patch_size {\n      level_0 = 512, 512, 512\n   }\n"
       "   smallest_patch_size {\n      level_0 = 16, 16, 16\n   }\n"
       "   efficiency_tolerance = 0.65\n   combine_efficiency   = 0.65\n"
       "   allow_patches_smaller_than_ghostwidth = TRUE\n"
       "   allow_patches_smaller_than_minimum_size_to_prevent_overlaps = TRUE\n"
       "   extend_tags_to_bdry = TRUE\n}\n\n"
    << "StandardTagAndInitialize {\n   tagging_method = \"GRADIENT_DETECTOR\"\n}\n\n"
    << "LoadBalancer {\n   bin_pack_method     = \"SPATIAL\"\n   max_workload_factor = 1\n}\n\n"
    << "TimerManager {\n   print_exclusive = FALSE\n   print_total     = TRUE\n   print_threshold "
       "= 0.1\n"
       "   timer_list      = \"IBAMR::*::*\", \"IBTK::*::*\", \"*::*::*\"\n}\n";
}

std::string deck(const std::string& config_path, const Case& c,
                 const std::vector<std::string>& names, const std::string& vessel_file) {
  std::ostringstream o;
  deck_parameters(o, config_path, c, vessel_file);
  deck_solver(o, c, names);
  deck_hierarchy(o, c);
  return o.str();
}

}  // namespace

IbamrExportResult export_ibamr(const std::string& config_path, const std::string& dir,
                               bool overwrite) {
  // 1. Everything read and checked.
  Case c = read_case(config_path);
  if (dir.empty()) throw InputError("command line: --export-ibamr needs a folder");
  std::error_code ec;
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError(dir + ": --export-ibamr: not a folder");
  if (fs::is_directory(dir) && !fs::is_empty(dir, ec) && !overwrite)
    throw InputError(dir +
                     ": --export-ibamr: the folder is not empty (an earlier export?); --overwrite "
                     "replaces its files");

  std::vector<std::string> names;
  for (const auto& s : c.structures) names.push_back(s.listed.name);
  names.push_back(c.wall.name);
  const std::set<std::string> unique(names.begin(), names.end());
  if (unique.size() != names.size())
    throw InputError(config_path + ": structures: a structure is named " + c.wall.name +
                     ", the wall's name in the deck");
  const std::string vessel_file = c.acfg.vessel.damp_outside ? c.wall.name + ".vertex" : "";

  // 2. The files.
  IbamrExportResult r;
  r.differences = c.differences;
  make_directories(dir);
  auto put = [&](const std::string& name, const std::string& text) {
    write_file_atomic(dir + "/" + name, text);
    r.files.push_back(name);
  };
  put("fourier_coeffs_ventricle.txt", c.ac->lv().coefficient_file_text());
  write_vertex_file(dir + "/lvot_bdry.vertex", c.ac->vessel().inlet_ring);
  write_vertex_file(dir + "/aorta_bdry.vertex", c.ac->vessel().outlet_ring);
  r.files.insert(r.files.end(), {"lvot_bdry.vertex", "aorta_bdry.vertex"});
  for (const auto& s : c.structures) {
    write_vertex_file(dir + "/" + s.listed.name + ".vertex", s.vertices);
    r.files.push_back(s.listed.name + ".vertex");
    for (const char* ext : {".spring", ".target", ".beam", ".inst"}) {
      const std::string from = s.listed.dir + "/" + s.listed.name + ext;
      if (!fs::exists(from)) continue;
      fs::copy_file(from, dir + "/" + s.listed.name + ext, fs::copy_options::overwrite_existing);
      r.files.push_back(s.listed.name + ext);
    }
  }
  write_structure(dir, c.wall);
  r.files.insert(r.files.end(), {c.wall.name + ".vertex", c.wall.name + ".target"});
  put("input_aortic", deck(config_path, c, names, vessel_file));
  return r;
}

int run_export_ibamr(const std::string& config_path, const std::string& dir, bool overwrite) {
  const IbamrExportResult r = export_ibamr(config_path, dir, overwrite);
  std::cout << "fsirun --export-ibamr: " << r.files.size() << " files in " << dir
            << " (input deck: input_aortic, for main_aorta.cpp on IBAMR 0.13.0):";
  for (const auto& f : r.files) std::cout << " " << f;
  std::cout << "\ndifferent from the fsirun run (listed in the deck's header too):\n";
  for (const auto& d : r.differences) std::cout << "  " << d << "\n";
  return kExitOk;
}

}  // namespace hv::fsi
