#include "valvegen/valve_case.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "common/errors.h"
#include "common/geometry.h"
#include "common/params.h"
#include "common/units.h"
#include "valvegen/resource_estimate.h"

namespace hv::valvegen {

ValveCase load_valve_case(const std::string& path, std::optional<long long> N_override) {
  ValveCase c;
  c.file = path;
  ParamMap root = ParamMap::load_file(path);
  c.case_name = root.string("name", std::filesystem::path(path).stem().string());
  c.N = int(root.integer("N", 384, Range::closed(kMinN, kMaxN)));
  if (c.N % 12 != 0)
    root.fail("N", "must be a multiple of 12", "a multiple of 12, e.g. 96, 192, 384");
  if (N_override) {
    // The flag obeys the key's range and rule.
    const long long n = *N_override;
    const std::string expect = "(expected an integer in [" + std::to_string(kMinN) + ", " +
                               std::to_string(kMaxN) + "], a multiple of 12, e.g. 96, 192, 384)";
    if (n < kMinN || n > kMaxN)
      throw InputError("command line: --N " + std::to_string(n) + ": out of range " + expect);
    if (n % 12 != 0)
      throw InputError("command line: --N " + std::to_string(n) + ": not a multiple of 12 " +
                       expect);
    c.N = int(n);
  }
  // A mesh that cannot fit the machine is refused before anything is allocated.
  if (const double need = peak_memory_bytes(c.N), have = physical_memory_bytes();
      have > 0 && need > have) {
    const std::string what =
        fmt::format("N = {} needs about {:.3g} GB of memory, this machine has {:.3g} GB", c.N,
                    need / 1e9, have / 1e9);
    if (N_override) throw InputError("command line: --N " + std::to_string(c.N) + ": " + what);
    root.fail("N", what, "a smaller N (e.g. 384)");
  }
  c.n_leaflets = int(root.integer("n_leaflets", 2, Range::closed(2, 2)));

  ParamMap g = root.map("geometry");
  // Physical ranges: an adult aortic annulus is 18-30 mm across (radius 0.5-2.5 cm allows
  // children and large animals); the commissures stand at most about one diameter above the nadirs.
  c.skeleton.r = g.number("radius_cm", 1.25, Range::closed(0.5, 2.5));
  c.skeleton.h1 =
      c.skeleton.r * g.number("commissure_height_over_r", 0.9, Range{0.0, 2.0, true, false});
  c.skeleton.hc =
      c.skeleton.r * g.number("commissure_tip_over_r", 0.5, Range{0.0, 1.0, true, false});
  if (c.skeleton.h_total() > 2.0 * c.skeleton.r)
    g.fail("commissure_tip_over_r",
           "puts the commissure tips higher than one diameter above the nadirs",
           "commissure_height_over_r + commissure_tip_over_r <= 2");
  g.done();

  c.design.p_physical = units::mmhg_to_cgs(root.number("pressure_mmHg", 60.0, Range::positive()));

  ParamMap t = root.map("tension");
  c.design.pressure_tension_ratio = t.number("pressure_tension_ratio", 0.00477, Range::positive());
  c.design.alpha_rel = t.number("alpha", 1.6, Range::positive());
  c.design.beta_rel = t.number("beta", 0.055, Range::positive());
  c.design.dec_base = t.number("dec_tension_coeff_base", 20.0, Range::positive());
  c.design.c_circ_dec = t.number("c_circ_dec", Range::positive());
  c.design.c_rad_dec = t.number("c_rad_dec", Range::positive());
  c.design.c_circ_dec_annulus =
      t.number("c_circ_dec_annulus", c.design.c_circ_dec, Range::positive());
  t.done();

  ParamMap r = root.map("reference");
  c.reference.strain_circ = r.number("strain_circ", 0.15, Range::positive());
  c.reference.strain_rad = r.number("strain_rad", 0.54, Range::positive());
  c.reference.b_circ = r.number("b_circ", 57.456509400487398, Range::positive());
  c.reference.b_rad = r.number("b_rad", 22.397200094241359, Range::positive());
  r.done();

  if (auto fe = root.optional_map("free_edge")) {
    if (fe->has("a_min_cm")) c.free_edge.a_min_cm = fe->number("a_min_cm", Range::non_negative());
    c.free_edge.respacing_iterations =
        int(fe->integer("respacing_iterations", 2000, Range::closed(1, 1e7)));
    c.free_edge.respacing_tol = fe->number("respacing_tol", 1e-10, Range::positive());
    fe->done();
  }

  if (auto s = root.optional_map("solver")) {
    c.solver.method = s->choice("method", "ceres", {"ceres", "newton"});
    c.solver.relaxed_method = s->choice("relaxed_method", "newton", {"newton", "ceres"});
    c.solver.linear_solver = s->choice("linear_solver", "sparselu", {"sparselu", "umfpack"});
    c.solver.tol_dyn = s->number("tol_dyn", 1e-3, Range::positive());
    c.solver.max_iterations = int(s->integer("max_iterations", 200, Range::closed(1, 1e6)));
    c.solver.max_halvings = int(s->integer("max_halvings", 20, Range::closed(0, 60)));
    c.solver.extra_iterations = int(s->integer("extra_iterations", 2, Range::closed(0, 10)));
    c.solver.max_continuations = int(s->integer("max_continuations", 100, Range::closed(0, 1e6)));
    c.solver.max_continuations_relaxed =
        int(s->integer("max_continuations_relaxed", 6, Range::closed(0, 1e6)));
    s->done();
  }

  if (auto o = root.optional_map("output")) {
    c.output.name = o->string("name", "");
    c.output.layers = int(o->integer("layers", 3, Range::closed(2, 16)));
    c.output.thickness_cm = o->number("thickness_cm", 0.044, Range::positive());
    c.output.scaffold_thickness_cm = o->number("scaffold_thickness_cm", 0.15, Range::positive());
    for (char ch : c.output.name)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
        o->fail("name", "'" + c.output.name + "' is not a plain file name",
                "letters, digits, '_', '-', '.'");
    o->done();
  }
  if (c.output.name.empty()) c.output.name = "aortic_no_partition_" + std::to_string(c.N);

  if (auto p = root.optional_map("placement")) {
    const auto tr = p->numbers("translation_cm", std::vector<double>{0, 0, 0});
    if (tr.size() != 3) p->fail("translation_cm", "needs 3 numbers", "[x, y, z]");
    const auto ax = p->numbers("rotation_axis", std::vector<double>{0, 0, 1});
    if (ax.size() != 3) p->fail("rotation_axis", "needs 3 numbers", "[x, y, z]");
    const Eigen::Vector3d axis(ax[0], ax[1], ax[2]);
    if (!(axis.norm() > 0)) p->fail("rotation_axis", "is the zero vector", "a nonzero axis");
    const double deg = p->number("rotation_deg", 0.0);
    p->done();
    c.placement.R = rotation_axis_angle(axis.normalized(), deg * units::kPi / 180.0);
    c.placement.t = Eigen::Vector3d(tr[0], tr[1], tr[2]);
    c.placement.identity = deg == 0.0 && c.placement.t.isZero(0.0);
  }
  if (auto tg = root.optional_map("targets"))
    c.targets = read_design_targets(*tg, 2.0 * c.skeleton.r);
  root.done();
  c.resolved_yaml = root.resolved_yaml();
  if (N_override) {  // the configuration echoed is the one used: N as the flag set it
    YAML::Node resolved = YAML::Load(c.resolved_yaml);
    resolved["N"] = c.N;
    YAML::Emitter e;
    e.SetDoublePrecision(17);
    e << resolved;
    c.resolved_yaml = std::string(e.c_str()) + "\n";
  }
  return c;
}

}  // namespace hv::valvegen
