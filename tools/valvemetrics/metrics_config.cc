#include "tools/valvemetrics/metrics_config.h"

#include <yaml-cpp/yaml.h>

#include "common/params.h"

namespace hv::metrics {
namespace {

Plane read_plane(ParamMap m) {
  Plane p;
  auto o = m.numbers("origin", 3);
  auto n = m.numbers("normal", 3);
  p.origin = Eigen::Vector3d(o[0], o[1], o[2]);
  p.normal = Eigen::Vector3d(n[0], n[1], n[2]);
  if (!(p.normal.norm() > 0)) m.fail("normal", "has zero length", "a non-zero vector");
  p.normal.normalize();
  m.done();
  return p;
}

void read_window(ParamMap& m, const std::string& key, double& a, double& b) {
  auto w = m.numbers(key, {a, b}, Range::non_negative());
  if (w.size() != 2 || !(w[1] > w[0]))
    m.fail(key, "must be [start, end] with end > start", "two times in s");
  a = w[0];
  b = w[1];
}

MetricsConfig from_map(ParamMap root) {
  MetricsConfig c;
  c.time_base = root.choice("time_base", c.time_base, {"absolute", "cycle"});
  c.reference_cycle_s = root.number("reference_cycle_s", c.reference_cycle_s, Range::positive());
  if (auto f = root.optional_map("flow")) {
    c.flow_column = f->string("column", c.flow_column);
    c.flow.cycle_start_s = f->number("cycle_start_s", c.flow.cycle_start_s, Range::non_negative());
    c.flow.cycle_end_s = f->number("cycle_end_s", c.flow.cycle_end_s, Range::positive());
    c.flow.systole_start_s =
        f->number("systole_start_s", c.flow.systole_start_s, Range::non_negative());
    c.flow.systole_search_from_s =
        f->number("systole_search_from_s", c.flow.systole_search_from_s, Range::non_negative());
    c.flow.window_end_without_crossing =
        f->choice("no_crossing", "error", {"error", "window_end"}) == "window_end";
    c.flow.closure_lookback_s =
        f->number("closure_lookback_s", c.flow.closure_lookback_s, Range::closed(0.0, 10.0));
    c.flow.closed_below_ml_per_s =
        f->number("closed_below_ml_per_s", c.flow.closed_below_ml_per_s, Range::positive());
    if (!(c.flow.cycle_end_s > c.flow.cycle_start_s))
      f->fail("cycle_end_s", "must exceed cycle_start_s");
    f->done();
  }
  if (auto g = root.optional_map("gradient")) {
    read_window(*g, "mean_window_s", c.mean_gradient_start_s, c.mean_gradient_end_s);
    read_window(*g, "peak_window_s", c.peak_gradient_start_s, c.peak_gradient_end_s);
    c.drop_last_field_frame = g->boolean("drop_last_frame", c.drop_last_field_frame);
    c.slice_spacing_h =
        g->number("slice_spacing_h", c.slice_spacing_h, Range{0.0, 2.0, true, false});
    c.lumen_rule =
        g->choice("lumen_rule", "any", {"any", "all"}) == "all" ? LumenRule::kAll : LumenRule::kAny;
    c.pressure_array = g->string("pressure_array", c.pressure_array);
    c.lumen_array = g->string("lumen_array", c.lumen_array);
    if (auto p = g->optional_map("lvot_plane")) c.lvot_plane = read_plane(*p);
    if (auto p = g->optional_map("stj_plane")) c.stj_plane = read_plane(*p);
    c.stj_offset_cm = g->number("stj_offset_cm", c.stj_offset_cm, Range::closed(-10.0, 10.0));
    g->done();
  }
  if (auto f = root.optional_map("frames")) {
    c.systole_frame_s = f->number("systole_s", c.systole_frame_s, Range::non_negative());
    c.diastole_frame_s = f->number("diastole_s", c.diastole_frame_s, Range::non_negative());
    f->done();
  }
  root.done();
  c.resolved_yaml = describe(c);
  return c;
}

}  // namespace

std::string describe(const MetricsConfig& c) {
  YAML::Emitter e;
  auto plane = [&](const char* key, const std::optional<Plane>& p) {
    if (!p) return;
    e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "origin" << YAML::Value << YAML::Flow
      << std::vector<double>{p->origin.x(), p->origin.y(), p->origin.z()};
    e << YAML::Key << "normal" << YAML::Value << YAML::Flow
      << std::vector<double>{p->normal.x(), p->normal.y(), p->normal.z()};
    e << YAML::EndMap;
  };
  e << YAML::BeginMap;
  e << YAML::Key << "time_base" << YAML::Value << c.time_base;
  e << YAML::Key << "reference_cycle_s" << YAML::Value << c.reference_cycle_s;
  e << YAML::Key << "flow" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "column" << YAML::Value << c.flow_column;
  e << YAML::Key << "cycle_start_s" << YAML::Value << c.flow.cycle_start_s;
  e << YAML::Key << "cycle_end_s" << YAML::Value << c.flow.cycle_end_s;
  e << YAML::Key << "systole_start_s" << YAML::Value << c.flow.systole_start_s;
  e << YAML::Key << "systole_search_from_s" << YAML::Value << c.flow.systole_search_from_s;
  e << YAML::Key << "no_crossing" << YAML::Value
    << (c.flow.window_end_without_crossing ? "window_end" : "error");
  e << YAML::Key << "closure_lookback_s" << YAML::Value << c.flow.closure_lookback_s;
  e << YAML::Key << "closed_below_ml_per_s" << YAML::Value << c.flow.closed_below_ml_per_s;
  e << YAML::EndMap;
  e << YAML::Key << "gradient" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "mean_window_s" << YAML::Value << YAML::Flow
    << std::vector<double>{c.mean_gradient_start_s, c.mean_gradient_end_s};
  e << YAML::Key << "peak_window_s" << YAML::Value << YAML::Flow
    << std::vector<double>{c.peak_gradient_start_s, c.peak_gradient_end_s};
  e << YAML::Key << "drop_last_frame" << YAML::Value << c.drop_last_field_frame;
  e << YAML::Key << "slice_spacing_h" << YAML::Value << c.slice_spacing_h;
  e << YAML::Key << "lumen_rule" << YAML::Value
    << (c.lumen_rule == LumenRule::kAll ? "all" : "any");
  e << YAML::Key << "pressure_array" << YAML::Value << c.pressure_array;
  e << YAML::Key << "lumen_array" << YAML::Value << c.lumen_array;
  plane("lvot_plane", c.lvot_plane);
  plane("stj_plane", c.stj_plane);
  e << YAML::Key << "stj_offset_cm" << YAML::Value << c.stj_offset_cm;
  e << YAML::EndMap;
  e << YAML::Key << "frames" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "systole_s" << YAML::Value << c.systole_frame_s;
  e << YAML::Key << "diastole_s" << YAML::Value << c.diastole_frame_s;
  e << YAML::EndMap;
  e << YAML::EndMap;
  return e.c_str();
}

void MetricsConfig::scale_times(double s) {
  flow.cycle_start_s *= s;
  flow.cycle_end_s *= s;
  flow.systole_start_s *= s;
  flow.systole_search_from_s *= s;
  flow.closure_lookback_s *= s;
  mean_gradient_start_s *= s;
  mean_gradient_end_s *= s;
  peak_gradient_start_s *= s;
  peak_gradient_end_s *= s;
  systole_frame_s *= s;
  diastole_frame_s *= s;
}

MetricsConfig load_metrics_config(const std::string& path) {
  MetricsConfig c = from_map(ParamMap::load_file(path));
  c.source = path;
  return c;
}

MetricsConfig default_metrics_config() {
  MetricsConfig c = from_map(ParamMap::load_string("{}", "(built-in defaults)"));
  return c;
}

}  // namespace hv::metrics
