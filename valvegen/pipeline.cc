#include "valvegen/pipeline.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "common/cli.h"
#include "common/errors.h"
#include "common/geometry.h"
#include "common/manifest.h"
#include "common/structure_io.h"
#include "valvegen/design_stage.h"
#include "valvegen/ibamr_output.h"
#include "valvegen/relaxed_stage.h"

namespace fs = std::filesystem;

namespace hv::valvegen {

namespace {
double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Removes the temporary directory unless released (failure leaves nothing).
struct TempDir {
  fs::path path;
  bool keep = false;
  ~TempDir() {
    if (!keep && !path.empty()) {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  }
};
}  // namespace

std::map<std::string, double> geometry_checks(const std::string& dir) {
  const ValveManifest man = read_manifest((fs::path(dir) / "valve.yaml").string());
  const Structure s = read_structure(dir, man.name);
  const RigidTransform to_local =
      RigidTransform::from_frame(man.frame.centre, man.frame.normal, man.frame.reference).inverse();
  auto X = [&](int layer, int j, int k) {
    return to_local.apply(s.vertices[man.vertex(layer, j, k)]);
  };
  std::map<std::string, double> g;
  const int ne = man.n_each(), kf = man.k_max - 1;
  for (int l = 0; l < man.n_leaflets; ++l) {
    double L = 0;
    int j = l == 0 ? man.j_max - 1 : l * ne - 1;
    for (int i = 0; i < ne; ++i) {
      const int jn = (j + 1) % man.j_max;
      L += (X(0, jn, kf) - X(0, j, kf)).norm();
      j = jn;
    }
    g[fmt::format("check_free_edge_arc_length_leaflet{}_cm", l)] = L;
    const int jc = l * ne + ne / 2 - 1;
    double H = 0;
    for (int k = 0; k < kf; ++k) H += (X(0, jc, k + 1) - X(0, jc, k)).norm();
    g[fmt::format("check_geometric_height_centre_fibre_leaflet{}_cm", l)] = H;
  }
  double zmin = 1e300;
  for (int layer = 0; layer < man.layers; ++layer)
    for (int k = 0; k < man.k_max; ++k)
      for (int j = 0; j < man.j_max; ++j) zmin = std::min(zmin, X(layer, j, k).z());
  g["check_lowest_leaflet_point_above_annulus_plane_cm"] = zmin;
  return g;
}

PipelineResult run_pipeline(const ValveCase& c, const std::string& out_dir,
                            const std::vector<std::string>& formats, bool overwrite) {
  PipelineResult res;
  const double t_all = now_s();
  double t = now_s();
  auto stage = [&](const std::string& name) {
    const double t1 = now_s();
    res.stage_seconds[name] = t1 - t;
    spdlog::info("stage {}: {:.2f} s", name, t1 - t);
    t = t1;
  };
  spdlog::info("[1/5] loaded design problem (§2)");
  DesignResult d = solve_design(c);
  const DesignSummary ds = d.summary;
  const double dia = 2.0 * c.skeleton.r;
  spdlog::info(
      "summary (§7): radius {:.4f} cm, pi r {:.4f} cm, geometric height goal 1.3 r = {:.4f} cm",
      c.skeleton.r, 3.14159265358979323846 * c.skeleton.r, 1.3 * c.skeleton.r);
  spdlog::info("  free edge loaded {:.4f} cm ({:.4f} d), rest {:.4f} cm ({:.4f} d), ratio {:.6f}",
               ds.free_edge_loaded_cm, ds.free_edge_loaded_cm / dia, ds.free_edge_rest_cm,
               ds.free_edge_rest_cm / dia, ds.free_edge_loaded_cm / ds.free_edge_rest_cm);
  spdlog::info("  radial height at leaflet centre: loaded {:.4f} cm, rest {:.4f} cm",
               ds.radial_height_loaded_cm, ds.radial_height_rest_cm);
  stage("loaded_solve");

  spdlog::info("[2/5] free edge (§4) and zero-pressure relaxation (§5)");
  const RelaxedResult rr = solve_relaxed(c, d);
  stage("relaxed_solve");

  spdlog::info("[3/5] thickening, ring, scaffold (§6)");
  ValveStructures vs = build_structures(c, *d.mesh, d.ref);
  place(vs, c.placement);
  stage("structures");
  spdlog::info(
      "  leaflets: {} vertices ({} per layer x {} + ring {} + split {}), {} springs, {} targets; "
      "scaffold: {} vertices ({} shell layers)",
      vs.leaflets.vertices.size(), d.mesh->n_nodes(), c.output.layers, vs.counts.ring_count,
      vs.counts.leaflet_vertices - c.output.layers * d.mesh->n_nodes() - vs.counts.ring_count,
      vs.leaflets.springs.size(), vs.leaflets.targets.size(), vs.scaffold.vertices.size(),
      vs.counts.scaffold_layers);

  spdlog::info("[4/5] writing {}", out_dir);
  const fs::path final_dir = fs::absolute(fs::path(out_dir));
  if (!final_dir.parent_path().empty()) fs::create_directories(final_dir.parent_path());
  TempDir tmp;
  tmp.path = final_dir.parent_path() /
             (final_dir.filename().string() + ".tmp-" + std::to_string(getpid()));
  fs::remove_all(tmp.path);
  fs::create_directories(tmp.path);
  write_structure(tmp.path.string(), vs.leaflets);
  write_structure(tmp.path.string(), vs.scaffold);

  ValveManifest man;
  man.name = c.output.name;
  man.scaffold_name = vs.scaffold.name;
  man.N = c.N;
  man.n_leaflets = c.n_leaflets;
  man.j_max = d.mesh->j_max();
  man.k_max = d.mesh->k_max();
  man.layers = c.output.layers;
  man.layer_offset = vs.counts.layer_offset;
  man.ring_offset = vs.counts.ring_offset;
  man.ring_count = vs.counts.ring_count;
  man.n_vertices = long(vs.leaflets.vertices.size());
  man.thickness_cm = c.output.thickness_cm;
  man.frame.centre = c.placement.t;
  man.frame.normal = c.placement.R * Eigen::Vector3d::UnitZ();
  man.frame.reference = c.placement.R * Eigen::Vector3d::UnitX();
  man.annulus_diameter_cm = dia;
  man.b_circ = c.reference.b_circ;
  man.b_rad = c.reference.b_rad;
  auto& S = res.summary;
  S["free_edge_loaded_length_cm"] = ds.free_edge_loaded_cm;
  S["free_edge_rest_length_cm"] = ds.free_edge_rest_cm;
  S["free_edge_rest_length_over_d"] = ds.free_edge_rest_cm / dia;
  S["free_edge_loaded_length_over_d"] = ds.free_edge_loaded_cm / dia;
  S["radial_height_loaded_cm"] = ds.radial_height_loaded_cm;
  S["radial_height_rest_cm"] = ds.radial_height_rest_cm;
  for (size_t l = 0; l < d.per_leaflet.size(); ++l) {
    S[fmt::format("leaflet{}_free_edge_loaded_length_cm", l)] =
        d.per_leaflet[l].free_edge_loaded_cm;
    S[fmt::format("leaflet{}_free_edge_rest_length_cm", l)] = d.per_leaflet[l].free_edge_rest_cm;
    S[fmt::format("leaflet{}_radial_height_loaded_cm", l)] =
        d.per_leaflet[l].radial_height_loaded_cm;
    S[fmt::format("leaflet{}_radial_height_rest_cm", l)] = d.per_leaflet[l].radial_height_rest_cm;
  }
  S["loaded_residual_dyn"] = d.residual;
  S["relaxed_residual_dyn"] = rr.residual;
  S["loaded_newton_iterations"] = d.report.iterations;
  S["relaxed_newton_iterations"] = rr.report.iterations;
  S["free_edge_a_cm"] = rr.free_edge.a;
  S["free_edge_a_root_cm"] = rr.free_edge.a_root;
  S["free_edge_a_clamped"] = rr.free_edge.clamped ? 1 : 0;
  S["free_edge_respacing_iterations"] = rr.free_edge.iterations;
  S["free_edge_respacing_converged"] = rr.free_edge.respacing_converged ? 1 : 0;
  S["free_edge_strain_spread"] = rr.free_edge.strain_spread;
  S["free_edge_relaxed_uniform_strain"] = rr.free_edge.mean_strain;
  S["free_edge_relaxed_length_cm"] = rr.free_edge.free_edge_length_cm;
  S["split_links"] = double(vs.counts.split_links);
  man.summary = S;
  man.provenance["parameter_file"] = fs::absolute(c.file).string();
  man.provenance["parameter_sha256"] = sha256_file(c.file);
  man.provenance["version"] = version_string();
  man.provenance["case"] = c.case_name;
  man.provenance["solver"] = c.solver.method;
  man.provenance["relaxed_solver"] = c.solver.relaxed_method;
  const std::string man_path = (tmp.path / "valve.yaml").string();
  write_manifest(man_path, man);
  // Geometry checks from the files just written, then stored in the manifest as well.
  for (const auto& [k, v] : geometry_checks(tmp.path.string())) S[k] = v;
  man.summary = S;
  write_manifest(man_path, man);
  stage("write_ibamr");

  spdlog::info("[5/5] inspection meshes");
  write_leaflet_vtp((tmp.path / (c.output.name + ".vtp")).string(), *d.mesh, vs, c.output.layers);
  for (const auto& f : formats) {
    const long nt = export_leaflet_mesh((tmp.path / (c.output.name + "." + f)).string(),
                                        f == "stl" ? "stlb" : f, *d.mesh, vs, c.output.layers);
    spdlog::info("  {}: {} triangles", f, nt);
  }
  stage("inspection");

  if (fs::exists(final_dir)) {
    if (!overwrite) throw InputError("-o " + out_dir + ": appeared during the run; not replaced");
    fs::remove_all(final_dir);
  }
  fs::rename(tmp.path, final_dir);
  tmp.keep = true;
  res.stage_seconds["total"] = now_s() - t_all;
  spdlog::info("summary of {} (N = {}):", c.case_name, c.N);
  for (const auto& [k, v] : S) spdlog::info("  {:52s} {:.6g}", k, v);
  spdlog::info("wrote {} in {:.2f} s", final_dir.string(), res.stage_seconds["total"]);
  return res;
}

}  // namespace hv::valvegen
