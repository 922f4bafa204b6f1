#include "tools/valvemetrics/run_info.h"

#include <filesystem>

#include "common/params.h"

namespace hv::metrics {
namespace {

Eigen::Vector3d vec3(ParamMap& m, const std::string& key) {
  auto v = m.numbers(key, 3);
  return {v[0], v[1], v[2]};
}

Plane plane(ParamMap m) {
  Plane p;
  p.origin = vec3(m, "origin");
  p.normal = vec3(m, "normal");
  if (!(p.normal.norm() > 0)) m.fail("normal", "has zero length", "a non-zero vector");
  p.normal.normalize();
  return p;
}

std::string resolve(const std::string& p, const std::string& run_dir) {
  namespace fs = std::filesystem;
  if (p.empty() || fs::path(p).is_absolute()) return p;
  fs::path in_run = fs::path(run_dir) / p;
  return fs::exists(in_run) ? in_run.string() : p;
}

}  // namespace

RunInfo read_run_info(const std::string& path, const std::string& run_dir) {
  ParamMap root = ParamMap::load_file(path);
  RunInfo r;
  r.file = path;
  ParamMap valve = root.map("valve");
  r.valve_dir = resolve(valve.string("dir", ""), run_dir);
  std::string manifest = valve.string("manifest", "");
  if (manifest.empty() && !r.valve_dir.empty())
    manifest = (std::filesystem::path(r.valve_dir) / "valve.yaml").string();
  if (manifest.empty()) valve.fail("manifest", "required key is missing", "path to valve.yaml");
  r.manifest_path = resolve(manifest, run_dir);
  r.valve_name = valve.string("name", "");
  ParamMap frame = valve.map("frame");
  r.frame_centre = vec3(frame, "centre");
  r.frame_normal = vec3(frame, "normal");
  r.frame_reference = vec3(frame, "reference");
  if (!(r.frame_normal.norm() > 0)) frame.fail("normal", "has zero length", "a non-zero vector");
  if (auto vessel = root.optional_map("vessel")) {
    if (auto p = vessel->optional_map("lvot_plane")) r.lvot_plane = plane(*p);
    if (auto p = vessel->optional_map("stj_plane")) r.stj_plane = plane(*p);
  }
  if (auto g = root.optional_map("grid")) {
    if (g->has("n")) {
      auto n = g->numbers("n", 3, Range::positive());
      r.grid_n = {long(n[0]), long(n[1]), long(n[2])};
    }
    if (g->has("lo")) {
      auto lo = g->numbers("lo", 3);
      r.grid_lo = {lo[0], lo[1], lo[2]};
    }
    r.h_cm = g->number("h", 0.0, Range::non_negative());
  }
  r.dt_s = root.number("dt_s", 0.0, Range::non_negative());
  r.cycle_s = root.number("cycle_s", 0.8, Range::positive());
  r.cycles = root.number("cycles", 0.0, Range::non_negative());
  r.output_interval_steps = root.integer("output_interval_steps", 0, Range::non_negative());
  return r;
}

}  // namespace hv::metrics
