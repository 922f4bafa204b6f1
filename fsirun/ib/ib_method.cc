#include "fsirun/ib/ib_method.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/errors.h"
#include "common/manifest.h"
#include "common/params.h"
#include "common/structure_io.h"

namespace hv::fsi::ib {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string join_path(const std::string& base, const std::string& rel) {
  namespace fs = std::filesystem;
  fs::path p(rel);
  if (p.is_absolute() || base.empty()) return p.string();
  return (fs::path(base) / p).lexically_normal().string();
}

}  // namespace

IBMethod::IBMethod(const MacGrid& grid, const GhostRules& rules)
    : grid_(grid), rules_(rules), transfer_(grid, rules) {
  f_.resize(grid_);
}

void IBMethod::add_structure(const hv::Structure& s, const StructureOptions& opt) {
  for (const auto& r : structures_)
    if (r.name == opt.name)
      throw std::invalid_argument("structure '" + opt.name + "' is listed twice");
  StructureRange r;
  r.name = opt.name;
  r.begin = X_.size();
  r.kernel = opt.kernel;
  const uint32_t offset = uint32_t(r.begin);
  for (const auto& v : s.vertices) X_.push_back(opt.transform.apply(v));
  r.end = X_.size();
  kernel_.resize(r.end, opt.kernel);
  if (opt.enable_springs) {
    // Errors name the file and line ("dir/name.spring:4: spring 2 (0, 1): ...").
    forces_.add_springs(s.springs, offset, opt.b_circ, opt.b_rad,
                        opt.dir.empty() ? opt.name : join_path(opt.dir, opt.name + ".spring"));
    r.n_springs = s.springs.size();
    for (const auto& sp : s.springs) r.spring_lines.push_back({long(sp.i), long(sp.j)});
  }
  if (opt.enable_targets) {
    forces_.add_targets(s.targets, offset, X_);
    r.n_targets = s.targets.size();
  }
  if (opt.enable_beams) {
    forces_.add_beams(s.beams, offset);
    r.n_beams = s.beams.size();
  }
  structures_.push_back(r);
  U_.assign(X_.size(), Vec3::Zero());
  initialized_ = false;
}

void IBMethod::add_structure_files(const StructureOptions& opt) {
  add_structure(hv::read_structure(opt.dir, opt.name), opt);
}

void IBMethod::set_external_force(std::vector<Vec3> F) {
  if (!F.empty() && F.size() != X_.size())
    throw std::invalid_argument("external force: one vector per marker expected");
  F_ext_ = std::move(F);
}

const StructureRange& IBMethod::structure(const std::string& name) const {
  for (const auto& r : structures_)
    if (r.name == name) return r;
  throw std::out_of_range("no structure named '" + name + "'");
}

namespace {

// name, dir, kernel, b_circ/b_rad (or a valve manifest's), transform (or the placement).
StructureOptions read_structure_options(hv::ParamMap& item, const std::string& base_dir,
                                        const hv::RigidTransform* placement,
                                        std::set<std::string>& names,
                                        std::set<std::string>& valve_parts) {
  StructureOptions opt;
  opt.name = item.string("name");
  if (opt.name.empty()) item.fail("name", "must not be empty");
  if (!names.insert(opt.name).second)
    item.fail("name", "structure '" + opt.name + "' is listed twice");
  opt.dir = join_path(base_dir, item.string("dir", "."));
  item.check_dir("dir", opt.dir);
  opt.kernel = kernel_from_name(item.choice("kernel", "IB_5", {"IB_4", "IB_5"}));
  const bool has_b = item.has("b_circ") || item.has("b_rad");
  if (item.has("manifest")) {
    if (has_b) item.fail("manifest", "give either manifest or b_circ/b_rad, not both");
    const std::string manifest = join_path(base_dir, item.string("manifest"));
    item.check_file("manifest", manifest);
    const hv::ValveManifest m = hv::read_manifest(manifest);
    valve_parts.insert({m.name, m.scaffold_name});
    opt.b_circ = m.b_circ;
    opt.b_rad = m.b_rad;
  } else {
    opt.b_circ = item.number("b_circ", 0.0, hv::Range::non_negative());
    opt.b_rad = item.number("b_rad", 0.0, hv::Range::non_negative());
  }
  if (placement) opt.transform = *placement;
  if (auto tr = item.optional_map("transform")) {
    const auto t = tr->numbers("translation_cm", std::vector<double>{0, 0, 0});
    if (t.size() != 3) tr->fail("translation_cm", "needs 3 numbers", "[x, y, z] in cm");
    auto axis = tr->numbers("rotation_axis", std::vector<double>{0, 0, 1});
    if (axis.size() != 3) tr->fail("rotation_axis", "needs 3 numbers", "[x, y, z]");
    const Vec3 a(axis[0], axis[1], axis[2]);
    if (!(a.norm() > 0.0)) tr->fail("rotation_axis", "must not be the zero vector");
    const double deg = tr->number("rotation_deg", 0.0, hv::Range::closed(-360.0, 360.0));
    tr->done();
    opt.transform.R = hv::rotation_axis_angle(a.normalized(), deg * std::numbers::pi / 180.0);
    opt.transform.t = Vec3(t[0], t[1], t[2]);
  }
  return opt;
}

// The parts' files: one the run file enables by name, or a valve's springs and targets (a
// valvegen valve always has both), must be there; another that is absent means the structure
// has none of that part, said at warning level.
void check_part_files(hv::ParamMap& item, const StructureOptions& opt, bool valve_part,
                      bool springs_asked, bool targets_asked, bool beams_asked) {
  const struct {
    const char* ext;
    bool enabled, required;
    const char* key;
  } parts[] = {{".spring", opt.enable_springs, springs_asked || valve_part, "enable_springs"},
               {".target", opt.enable_targets, targets_asked || valve_part, "enable_targets"},
               {".beam", opt.enable_beams, beams_asked, "enable_beams"}};
  for (const auto& part : parts) {
    const std::string f = join_path(opt.dir, opt.name + part.ext);
    // Beams are optional by nature (valvegen writes none): their absence is said only when
    // the run file asks for them.
    if (!part.enabled || std::filesystem::exists(f) ||
        (part.ext == std::string(".beam") && !part.required))
      continue;
    if (part.required)
      item.fail(valve_part && !item.has(part.key) ? "name" : part.key,
                "no file " + hv::echo(f, 300) +
                    (valve_part ? " (a valve's structure has springs and targets)" : ""),
                "the structure's " + std::string(part.ext) + " file");
    spdlog::warn("structure '{}': no {}: it has no {}s", hv::echo(opt.name), hv::echo(f, 300),
                 part.ext + 1);
  }
}

// A structure held by damping: every vertex a target, every placed vertex inside the box.
void check_held_vertices(hv::ParamMap& item, const hv::Structure& s, const StructureOptions& opt,
                         const MacGrid& grid, HeldStructure& hs) {
  std::vector<char> is_target(s.vertices.size(), 0);
  for (const auto& t : s.targets)
    if (t.idx >= 0 && size_t(t.idx) < is_target.size()) is_target[size_t(t.idx)] = 1;
  for (size_t k = 0; k < is_target.size(); ++k)
    if (!is_target[k])
      item.fail("hold", "structure '" + opt.name + "': vertex " + std::to_string(k) +
                            " is not a target point; only a rigid structure (every vertex a "
                            "target) can be held by damping");
  hs.name = opt.name;
  for (const auto& v : s.vertices) hs.vertices.push_back(opt.transform.apply(v));
  for (size_t k = 0; k < hs.vertices.size(); ++k)
    for (int e = 0; e < 3; ++e)
      if (!std::isfinite(hs.vertices[k][e]) ||
          (!grid.periodic[e] &&
           (hs.vertices[k][e] < grid.lo[e] || hs.vertices[k][e] > grid.hi()[e]))) {
        std::ostringstream os;
        os << "vertex " << k << " of structure '" << opt.name << "' at ("
           << hs.vertices[k].transpose() << ") lies outside the fluid box";
        item.fail("name", os.str());
      }
}

// Every marker must start inside the box (bounded axes).
void check_markers_inside(hv::ParamMap& item, const StructureRange& r, const std::vector<Vec3>& X,
                          const MacGrid& grid) {
  const auto lo = grid.lo;
  const auto hi = grid.hi();
  for (size_t k = r.begin; k < r.end; ++k)
    for (int e = 0; e < 3; ++e)
      if (!std::isfinite(X[k][e]) || (!grid.periodic[e] && (X[k][e] < lo[e] || X[k][e] > hi[e]))) {
        std::ostringstream os;
        os << "vertex " << (k - r.begin) << " of structure '" << r.name << "' at ("
           << X[k].transpose() << ") lies outside the fluid box";
        item.fail("name", os.str());
      }
}

}  // namespace

std::unique_ptr<IBMethod> IBMethod::from_params(hv::ParamMap& section, FluidInterface& fluid,
                                                const std::string& base_dir,
                                                const hv::RigidTransform* placement) {
  auto list = section.optional_list("structures");
  return from_list(list ? &*list : nullptr, fluid, base_dir, placement);
}

std::unique_ptr<IBMethod> IBMethod::from_list(hv::ParamList* list, FluidInterface& fluid,
                                              const std::string& base_dir,
                                              const hv::RigidTransform* placement) {
  auto ib = std::make_unique<IBMethod>(fluid.grid(), ghost_rules_of(fluid));
  if (!list) return ib;
  std::set<std::string> names;
  std::set<std::string> valve_parts;  // the leaflets and scaffold a manifest names
  for (hv::ParamMap& item : *list) {
    StructureOptions opt = read_structure_options(item, base_dir, placement, names, valve_parts);
    // hold: markers (IB markers, the reference) | damping (a rigid all-target structure held
    // by the fluid's damping on the DOFs within hold_radius_h x h of its vertices).
    const bool held = item.choice("hold", "markers", {"markers", "damping"}) == "damping";
    HeldStructure hs;
    if (held) {
      // Default 1 h: a wall of target markers acts about 1 h inside its points (fsirun_ib_pipe:
      // (R_eff - R)/h = -1.38 at R/h = 4, -0.75 at R/h = 8).
      hs.radius_cm = item.number("hold_radius_h", 1.0, hv::Range::closed(0.5, 4.0)) * ib->grid_.h;
      hs.kappa_factor = item.number("hold_kappa_factor", 1000.0, hv::Range::positive());
    }
    const bool springs_asked = item.has("enable_springs"),
               targets_asked = item.has("enable_targets"), beams_asked = item.has("enable_beams");
    opt.enable_springs = item.boolean("enable_springs", true);
    opt.enable_targets = item.boolean("enable_targets", true);
    opt.enable_beams = item.boolean("enable_beams", true);
    item.done();
    item.check_file("name", join_path(opt.dir, opt.name + ".vertex"));
    check_part_files(item, opt, valve_parts.count(opt.name) > 0, springs_asked, targets_asked,
                     beams_asked);
    const hv::Structure s = hv::read_structure(opt.dir, opt.name);  // InputError file:line
    if (held) {
      check_held_vertices(item, s, opt, ib->grid_, hs);
      ib->held_.push_back(std::move(hs));
      continue;
    }
    try {
      ib->add_structure(s, opt);
    } catch (const std::invalid_argument& e) {
      item.fail("name", e.what());
    }
    check_markers_inside(item, ib->structures().back(), ib->X_, ib->grid_);
  }
  return ib;
}

void IBMethod::prepare_stencils(const std::vector<Vec3>& X) {
  const auto t0 = Clock::now();
  try {
    transfer_.prepare(X, kernel_);
  } catch (const std::out_of_range& e) {
    throw hv::GuardError(std::string("immersed boundary: ") + e.what());
  }
  times_.stencils += seconds_since(t0);
}

void IBMethod::initialize(const FluidInterface& fluid) {
  const MacGrid& g = fluid.grid();
  if (g.n != grid_.n || g.h != grid_.h || g.lo != grid_.lo || g.periodic != grid_.periodic)
    throw std::invalid_argument(
        "IBMethod: the fluid's grid differs from the grid it was built for");
  prepare_stencils(X_);
  const auto t0 = Clock::now();
  transfer_.interpolate(fluid.velocity(), U_);  // U^n = J(X^n) u^n
  times_.interpolation += seconds_since(t0);
  X_half_.resize(X_.size());
  U_half_.assign(X_.size(), Vec3::Zero());
  F_.assign(X_.size(), Vec3::Zero());
  initialized_ = true;
}

// X^{n+1/2} = X^n + dt/2 U^n
void IBMethod::predict_markers(double dt) {
  const auto t0 = Clock::now();
  const size_t n = X_.size();
#pragma omp parallel for schedule(static) if (n > 200000)
  for (size_t k = 0; k < n; ++k) X_half_[k] = X_[k] + (0.5 * dt) * U_[k];
  times_.predict += seconds_since(t0);
}

// F^{n+1/2} = F_springs + F_beams + F_targets(X^{n+1/2}, U^n) + F_external
void IBMethod::compute_forces() {
  const auto t0 = Clock::now();
  forces_.compute(X_half_, U_, F_);
  if (!F_ext_.empty())
    for (size_t k = 0; k < F_.size(); ++k) F_[k] += F_ext_[k];
  times_.forces += seconds_since(t0);
}

// f^{n+1/2} = S(X^{n+1/2}) F^{n+1/2}
void IBMethod::spread_forces() {
  prepare_stencils(X_half_);
  const auto t0 = Clock::now();
  transfer_.clear_last_spread(f_);  // f_ is zero outside what the last spread wrote
  transfer_.spread(F_, f_);
  transfer_.last_spread_z_range(f_.support_z_lo, f_.support_z_hi);  // the fluid skips the rest
  times_.spreading += seconds_since(t0);
}

// U^{n+1/2} = J(X^{n+1/2}) (u^n + u^{n+1}) / 2   (stencils of X^{n+1/2} still prepared)
void IBMethod::interpolate_half_step(const FluidInterface& fluid) {
  const auto t0 = Clock::now();
  transfer_.interpolate_combination(0.5, fluid.previous_velocity(), 0.5, fluid.velocity(), U_half_);
  times_.interpolation += seconds_since(t0);
}

// X^{n+1} = X^n + dt U^{n+1/2}
void IBMethod::correct_markers(double dt) {
  const auto t0 = Clock::now();
  const size_t n = X_.size();
#pragma omp parallel for schedule(static) if (n > 200000)
  for (size_t k = 0; k < n; ++k) X_[k] += dt * U_half_[k];
  times_.correct += seconds_since(t0);
}

void IBMethod::step(FluidInterface& fluid, double dt) {
  if (X_.empty()) {  // no structure: plain fluid step
    for (auto& a : f_.c) std::fill(a.begin(), a.end(), 0.0);
    fluid.advance(f_, dt);
    ++times_.steps;
    return;
  }
  if (!initialized_) initialize(fluid);
  predict_markers(dt);
  compute_forces();
  spread_forces();
  {
    const auto t0 = Clock::now();
    fluid.advance(f_, dt);  // u^n -> u^{n+1}
    times_.fluid += seconds_since(t0);
  }
  interpolate_half_step(fluid);
  correct_markers(dt);
  // U^{n+1} = J(X^{n+1}) u^{n+1} for the next predictor (in the order sorted for X^{n+1/2},
  // a fraction of a cell away: an interpolation's value does not depend on the order); the
  // stencils of X^{n+1} are made and used block by block (in the interpolation's time).
  const auto t0 = Clock::now();
  try {
    transfer_.interpolate_at(X_, kernel_, fluid.velocity(), U_);
  } catch (const std::out_of_range& e) {
    throw hv::GuardError(std::string("immersed boundary: ") + e.what());
  }
  times_.interpolation += seconds_since(t0);
  ++times_.steps;
}

std::string IBMethod::timing_table() const {
  const double ms =
      double(std::max<long>(1, times_.steps)) * double(std::max<size_t>(1, X_.size()));
  auto row = [&](const char* name, double s) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "  %-14s %10.3f s %12.1f ns/marker-step %9.3f ms/step\n", name,
                  s, s * 1e9 / ms, s * 1e3 / double(std::max<long>(1, times_.steps)));
    return std::string(buf);
  };
  std::ostringstream os;
  os << "IB stages (" << times_.steps << " steps, " << X_.size() << " markers):\n";
  os << row("stencils", times_.stencils) << row("forces", times_.forces)
     << row("spreading", times_.spreading) << row("interpolation", times_.interpolation)
     << row("predict+corr", times_.predict + times_.correct) << row("fluid", times_.fluid);
  return os.str();
}

std::vector<std::string> apply_held_damping(const IBMethod& ib, double rho, double dt,
                                            DampingField& k) {
  std::vector<std::string> lines;
  for (const HeldStructure& hs : ib.held_structures()) {
    const double kappa = hs.kappa_factor * reference_kappa(rho, dt);
    const size_t n = hold_near_points(ib.grid(), hs.vertices, hs.radius_cm, kappa, k);
    std::ostringstream os;
    os << "structure '" << hs.name << "' held by damping (no markers): " << hs.vertices.size()
       << " vertices, " << n << " face DOFs within " << hs.radius_cm
       << " cm raised to kappa = " << kappa << " g/(cm^3 s)";
    lines.push_back(os.str());
  }
  return lines;
}

}  // namespace hv::fsi::ib
