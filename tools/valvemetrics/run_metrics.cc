#include "tools/valvemetrics/run_metrics.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>

#include "common/errors.h"
#include "common/manifest.h"
#include "common/progress.h"
#include "common/units.h"
#include "tools/valvemetrics/frame_windows.h"
#include "tools/valvemetrics/orifice_area.h"
#include "tools/valvemetrics/series_csv.h"
#include "tools/valvemetrics/vtk_reader.h"

namespace hv::metrics {
namespace {

namespace fs = std::filesystem;

struct Frames {
  std::vector<double> t;
  std::vector<std::string> file;
};

// "<name>_<digits>.vtp" exactly: "<name>_scaffold_000100.vtp" is another structure's frame.
bool is_frame_file_of(const std::string& file, const std::string& name) {
  const std::string head = name + "_", tail = ".vtp";
  if (file.size() <= head.size() + tail.size() || file.rfind(head, 0) != 0) return false;
  if (file.compare(file.size() - tail.size(), tail.size(), tail) != 0) return false;
  for (size_t i = head.size(); i < file.size() - tail.size(); ++i)
    if (file[i] < '0' || file[i] > '9') return false;
  return true;
}

// Frames of one structure from lagrangian.pvd (group = structure name; files named
// <name>_NNNNNN.vtp when the group is empty), or all entries of fields.pvd.
Frames frames_of(const std::vector<PvdEntry>& entries, const std::string& group) {
  Frames f;
  for (const auto& e : entries) {
    bool take = group.empty() || e.group == group ||
                (e.group.empty() && is_frame_file_of(fs::path(e.file).filename().string(), group));
    if (!take) continue;
    f.t.push_back(e.time_s);
    f.file.push_back(e.file);
  }
  // Sorted by time; a restarted run may list a time twice: keep the last listing.
  std::vector<size_t> idx(f.t.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return f.t[a] < f.t[b]; });
  Frames s;
  for (size_t i : idx) {
    if (!s.t.empty() && s.t.back() == f.t[i]) {
      s.file.back() = f.file[i];
      continue;
    }
    s.t.push_back(f.t[i]);
    s.file.push_back(f.file[i]);
  }
  return s;
}

void require_file(const std::string& path, const std::string& what) {
  if (!fs::is_regular_file(path)) throw InputError(path + ": missing " + what);
}

std::vector<Eigen::Vector3d> valve_points(const std::string& file, long n_vertices) {
  VtkXmlFile v(file);
  if (v.type() != "PolyData") throw InputError(file + ": not a PolyData file");
  auto x = v.points();
  if (long(x.size() / 3) != n_vertices)
    throw InputError(file + ": " + std::to_string(x.size() / 3) + " points, the manifest has " +
                     std::to_string(n_vertices) + " vertices");
  std::vector<Eigen::Vector3d> p(x.size() / 3);
  for (size_t i = 0; i < p.size(); ++i) p[i] = {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
  return p;
}

}  // namespace

RunMetrics compute_run_metrics(const std::string& run_dir, MetricsConfig cfg) {
  RunMetrics r;
  r.run_dir = run_dir;
  if (!fs::is_directory(run_dir)) throw InputError(run_dir + ": run directory does not exist");
  const std::string run_info = (fs::path(run_dir) / "run_info.yaml").string();
  require_file(run_info, "run_info.yaml");
  r.info = read_run_info(run_info, run_dir);
  if (cfg.time_base == "cycle") {
    r.time_scale = r.info.cycle_s / cfg.reference_cycle_s;
    cfg.scale_times(r.time_scale);
  }

  // 1. Inputs: manifest, series, collections, frames (all checked before any work).
  require_file(r.info.manifest_path, "valve manifest (run_info.yaml valve.manifest)");
  const ValveManifest m = read_manifest(r.info.manifest_path);
  r.valve_name = r.info.valve_name.empty() ? m.name : r.info.valve_name;
  r.N = m.N, r.j_max = m.j_max, r.k_max = m.k_max, r.layers = m.layers, r.n_leaflets = m.n_leaflets;
  r.annulus_diameter_cm = m.annulus_diameter_cm;
  if (m.layers < 1 || long(m.layer_offset.size()) < m.layers || m.j_max < 2 || m.k_max < 2)
    throw InputError(r.info.manifest_path + ": manifest index map is incomplete");
  for (int l = 0; l < m.layers; ++l)
    if (m.vertex(l, m.j_max - 1, m.k_max - 1) >= m.n_vertices || m.layer_offset[l] < 0)
      throw InputError(r.info.manifest_path + ": layer " + std::to_string(l) +
                       " of the index map lies outside the " + std::to_string(m.n_vertices) +
                       " vertices");

  const std::string series_path = (fs::path(run_dir) / "series.csv").string();
  const Series series = read_series_csv(series_path);
  const auto& t_series = series.column(series.names[0]);
  const auto& q = series.column(cfg.flow_column);

  const std::string fields_pvd = (fs::path(run_dir) / "fields.pvd").string();
  const std::string lag_pvd = (fs::path(run_dir) / "lagrangian.pvd").string();
  require_file(fields_pvd, "fields.pvd");
  require_file(lag_pvd, "lagrangian.pvd");
  Frames fields = frames_of(read_pvd(fields_pvd), "");
  if (cfg.drop_last_field_frame &&
      fields.t.size() > 1) {  // the reference never reads the last dump
    fields.t.pop_back();
    fields.file.pop_back();
  }
  const Frames valve = frames_of(read_pvd(lag_pvd), r.valve_name);
  if (valve.t.empty())
    throw InputError(lag_pvd + ": no frames of structure '" + r.valve_name + "'");

  const size_t i_sys = nearest_frame(valve.t, cfg.systole_frame_s, lag_pvd, "mid-systole");
  const size_t i_dia = nearest_frame(valve.t, cfg.diastole_frame_s, lag_pvd, "mid-diastole");
  const FrameRange mean_w = frame_window(fields.t, cfg.mean_gradient_start_s,
                                         cfg.mean_gradient_end_s, fields_pvd, "mean-gradient");
  const FrameRange peak_w = frame_window(fields.t, cfg.peak_gradient_start_s,
                                         cfg.peak_gradient_end_s, fields_pvd, "peak-gradient");
  const size_t f0 = std::min(mean_w.first, peak_w.first), f1 = std::max(mean_w.last, peak_w.last);
  for (size_t i = f0; i <= f1; ++i)
    require_file(fields.file[i], "field frame listed in " + fields_pvd);
  require_file(valve.file[i_sys], "valve frame listed in " + lag_pvd);
  require_file(valve.file[i_dia], "valve frame listed in " + lag_pvd);
  r.flow = flow_volumes(t_series, q, cfg.flow, series_path);
  r.regurgitation = regurgitation(t_series, q, cfg.flow);

  // 2. Orifice area at mid-systole.
  const AnnulusLocalFrame frame(r.info.frame_centre, r.info.frame_normal, r.info.frame_reference);
  {
    r.systole_frame_time_s = valve.t[i_sys];
    r.systole_frame_file = valve.file[i_sys];
    auto x = valve_points(valve.file[i_sys], m.n_vertices);
    std::vector<Eigen::Vector2d> xy;
    for (int l = 0; l < m.layers; ++l)
      for (int k = 0; k < m.k_max; ++k)
        for (int j = 0; j < m.j_max; ++j) {
          Eigen::Vector3d p = frame.to_local(x[size_t(m.vertex(l, j, k))]);
          xy.emplace_back(p.x(), p.y());
        }
    OrificeArea o = orifice_area(xy);
    r.orifice_area_cm2 = o.area_cm2;
    r.orifice_alpha = o.alpha;
    r.orifice_boundary_points = o.boundary_points.size();
    r.orifice_loops = o.loops;
    spdlog::info(
        "orifice: t = {:.6f} s, {} points, boundary {} points in {} loop(s), area {:.4f} cm^2",
        r.systole_frame_time_s, xy.size(), r.orifice_boundary_points, o.loops, o.area_cm2);
  }

  // 3. Diastolic morphology.
  {
    r.diastole_frame_time_s = valve.t[i_dia];
    r.diastole_frame_file = valve.file[i_dia];
    auto x = valve_points(valve.file[i_dia], m.n_vertices);
    auto X = [&](int l, int j, int k) { return frame.to_local(x[size_t(m.vertex(l, j, k))]); };
    r.leaflets =
        leaflet_morphology(X, m.layers, m.j_max, m.k_max, m.n_leaflets, m.annulus_diameter_cm);
    for (size_t c = 0; c < r.leaflets.size(); ++c)
      spdlog::info(
          "leaflet {}: G_h {:.3f} cm, E_h {:.3f} cm, billow {:.3f} cm, F {:.3f} cm (F/d {:.3f})",
          c + 1, r.leaflets[c].geometric_height_cm, r.leaflets[c].effective_height_cm,
          r.leaflets[c].billow_cm, r.leaflets[c].free_edge_length_cm, r.leaflets[c].f_over_d);
  }

  // 4. Transvalvular gradient: dp(t) = pbar_LVOT - pbar_STJ over the lumen plane slices.
  {
    const Plane lvot =
        cfg.lvot_plane ? *cfg.lvot_plane
        : r.info.lvot_plane
            ? *r.info.lvot_plane
            : throw InputError(
                  run_info +
                  ": vessel.lvot_plane missing (and no gradient.lvot_plane in the config)");
    Plane stj = cfg.stj_plane ? *cfg.stj_plane
                : r.info.stj_plane
                    ? *r.info.stj_plane
                    : throw InputError(
                          run_info +
                          ": vessel.stj_plane missing (and no gradient.stj_plane in the config)");
    stj.origin += cfg.stj_offset_cm * stj.normal.normalized();
    r.lvot_plane_used = lvot;
    r.stj_plane_used = stj;
    std::optional<LumenPlaneSlice> s_lvot, s_stj;
    CellGrid g;
    Progress progress("gradient frames", double(f1 - f0 + 1), "frames");
    for (size_t i = f0; i <= f1; ++i) {
      if (!r.gradient_mmHg.empty())
        progress.update(double(i - f0), fmt::format("t {:.4f} s, dp {:.2f} mmHg", fields.t[i],
                                                    r.gradient_mmHg.back()));
      VtkXmlFile v(fields.file[i]);
      if (v.type() != "ImageData") throw InputError(fields.file[i] + ": not an ImageData file");
      if (!s_lvot) {
        auto c = v.cells();
        g.n = c;
        g.lo = v.origin();
        g.h = v.spacing();
        auto lumen = v.array("CellData", cfg.lumen_array);
        s_lvot.emplace(g, lumen, lvot, cfg.slice_spacing_h, cfg.lumen_rule);
        s_stj.emplace(g, lumen, stj, cfg.slice_spacing_h, cfg.lumen_rule);
        if (s_lvot->samples() == 0)
          throw InputError(fields.file[i] + ": the LVOT plane does not cut the lumen");
        if (s_stj->samples() == 0)
          throw InputError(fields.file[i] + ": the STJ plane does not cut the lumen");
        r.lvot_area_cm2 = s_lvot->area_cm2();
        r.stj_area_cm2 = s_stj->area_cm2();
      } else if (v.cells() != g.n) {
        throw InputError(fields.file[i] + ": grid differs from the first field frame");
      }
      auto p = v.array("CellData", cfg.pressure_array);
      r.gradient_times_s.push_back(fields.t[i]);
      r.gradient_mmHg.push_back(units::cgs_to_mmhg(s_lvot->mean(p) - s_stj->mean(p)));
    }
    progress.update(double(f1 - f0 + 1));
    progress.finish();
    double sum = 0;
    for (size_t i = mean_w.first; i <= mean_w.last; ++i) sum += r.gradient_mmHg[i - f0];
    r.mean_window_frames = mean_w.last - mean_w.first + 1;
    r.mean_gradient_mmHg = sum / double(r.mean_window_frames);
    r.mean_window_first_s = fields.t[mean_w.first];
    r.mean_window_last_s = fields.t[mean_w.last];
    size_t ipk = peak_w.first;
    for (size_t i = peak_w.first; i <= peak_w.last; ++i)
      if (r.gradient_mmHg[i - f0] > r.gradient_mmHg[ipk - f0]) ipk = i;
    r.peak_gradient_mmHg = r.gradient_mmHg[ipk - f0];
    r.peak_gradient_time_s = fields.t[ipk];
    r.peak_window_frames = peak_w.last - peak_w.first + 1;
    r.peak_window_first_s = fields.t[peak_w.first];
    r.peak_window_last_s = fields.t[peak_w.last];
    spdlog::info(
        "gradient: mean {:.2f} mmHg over {} frames ({:.4f}..{:.4f} s), peak {:.2f} mmHg at {:.4f} "
        "s",
        r.mean_gradient_mmHg, r.mean_window_frames, r.mean_window_first_s, r.mean_window_last_s,
        r.peak_gradient_mmHg, r.peak_gradient_time_s);
  }
  spdlog::info("flow: stroke volume {:.2f} ml, net {:.2f} ml, regurgitant {:.2f} ml",
               r.flow.stroke_volume_ml, r.flow.net_flow_ml, r.flow.regurgitant_volume_ml);
  return r;
}

}  // namespace hv::metrics
