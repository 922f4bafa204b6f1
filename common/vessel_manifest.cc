#include "common/vessel_manifest.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "common/params.h"

namespace hv {

namespace {

namespace fs = std::filesystem;

std::string resolve(const std::string& dir, const std::string& f) {
  if (f.empty() || fs::path(f).is_absolute()) return f;
  return (fs::path(dir) / f).lexically_normal().string();
}

Eigen::Vector3d vec3(ParamMap& m, const std::string& key) {
  const auto v = m.numbers(key, 3);
  return {v[0], v[1], v[2]};
}

PlaneSpec plane(ParamMap& parent, const std::string& key) {
  auto m = parent.map(key);
  PlaneSpec p;
  p.origin = vec3(m, "origin_cm");
  p.normal = vec3(m, "normal");
  if (p.normal.norm() == 0) m.fail("normal", "must not be zero");
  p.normal.normalize();
  m.done();
  return p;
}

void emit_vec(YAML::Emitter& e, const Eigen::Vector3d& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) e << (std::abs(v[i]) < 1e-15 ? 0.0 : v[i]);
  e << YAML::EndSeq;
}

void emit_plane(YAML::Emitter& e, const char* key, const PlaneSpec& p) {
  e << YAML::Key << key << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "origin_cm" << YAML::Value;
  emit_vec(e, p.origin);
  e << YAML::Key << "normal" << YAML::Value;
  emit_vec(e, p.normal);
  e << YAML::EndMap;
}

}  // namespace

VesselManifest read_vessel_manifest(const std::string& path) {
  auto m = ParamMap::load_file(path);
  VesselManifest v;
  v.dir = m.file_dir();
  m.integer("format_version", Range::closed(1, 1));
  v.units = m.choice("units", "cm", {"cm", "mm"});
  v.surface = resolve(v.dir, m.string("surface"));
  v.capped_surface = resolve(v.dir, m.string("capped_surface", ""));
  v.inlet_ring = resolve(v.dir, m.string("inlet_ring"));
  v.outlet_ring = resolve(v.dir, m.string("outlet_ring"));
  const std::vector<std::string> faces = {"+x", "-x", "+y", "-y", "+z", "-z", "none"};
  v.inlet_face = m.choice("inlet_face", "none", faces);
  v.outlet_face = m.choice("outlet_face", "none", faces);
  v.annulus_diameter_cm = m.number("annulus_diameter_cm", 2.5, Range::positive());
  if (m.has("annulus_frame")) {
    auto f = m.map("annulus_frame");
    v.annulus_frame.origin = vec3(f, "centre_cm");
    v.annulus_frame.normal = vec3(f, "normal").normalized();
    v.annulus_reference = vec3(f, "reference").normalized();
    f.done();
  }
  v.lvot_plane = plane(m, "lvot_plane");
  v.stj_plane = plane(m, "stj_plane");
  if (m.has("inlet_plane")) v.inlet_plane = plane(m, "inlet_plane");
  if (m.has("outlet_plane")) v.outlet_plane = plane(m, "outlet_plane");
  v.has_ring_planes = m.has("inlet_plane") && m.has("outlet_plane");
  if (auto b = m.optional_map("bounds_cm")) {
    const auto lo = b->numbers("lo", 3), hi = b->numbers("hi", 3);
    v.bounds_lo = {lo[0], lo[1], lo[2]};
    v.bounds_hi = {hi[0], hi[1], hi[2]};
    v.has_bounds = true;
    b->done();
  }
  if (auto me = m.optional_map("mesh")) {
    v.mesh_vertices = me->integer("vertices", Range::non_negative());
    v.mesh_triangles = me->integer("triangles", Range::non_negative());
    v.mesh_ring_points = me->integer("ring_points", Range::non_negative());
    v.mesh_spacing_cm = me->number("spacing_cm", Range::positive());
    v.mesh_centreline_length_cm = me->number("centreline_length_cm", Range::positive());
    v.has_mesh = true;
    me->done();
  }
  if (auto pr = m.optional_map("provenance")) {
    v.program = pr->string("program", "");
    v.parameter_file = pr->string("parameter_file", "");
    v.parameter_sha256 = pr->string("parameter_sha256", "");
    v.has_provenance = true;
    pr->done();
  }
  m.done();
  return v;
}

std::string vessel_manifest_yaml(const VesselManifest& m) {
  YAML::Emitter e;
  e.SetDoublePrecision(15);
  e << YAML::BeginMap;
  e << YAML::Key << "format_version" << YAML::Value << 1;
  e << YAML::Key << "units" << YAML::Value << m.units;
  e << YAML::Key << "surface" << YAML::Value << m.surface;
  e << YAML::Key << "capped_surface" << YAML::Value << m.capped_surface;
  e << YAML::Key << "inlet_ring" << YAML::Value << m.inlet_ring;
  e << YAML::Key << "outlet_ring" << YAML::Value << m.outlet_ring;
  e << YAML::Key << "inlet_face" << YAML::Value << m.inlet_face;
  e << YAML::Key << "outlet_face" << YAML::Value << m.outlet_face;
  e << YAML::Key << "annulus_diameter_cm" << YAML::Value << m.annulus_diameter_cm;
  e << YAML::Key << "annulus_frame" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "centre_cm" << YAML::Value;
  emit_vec(e, m.annulus_frame.origin);
  e << YAML::Key << "normal" << YAML::Value;
  emit_vec(e, m.annulus_frame.normal);
  e << YAML::Key << "reference" << YAML::Value;
  emit_vec(e, m.annulus_reference);
  e << YAML::EndMap;
  emit_plane(e, "lvot_plane", m.lvot_plane);
  emit_plane(e, "stj_plane", m.stj_plane);
  if (m.has_ring_planes) {
    emit_plane(e, "inlet_plane", m.inlet_plane);
    emit_plane(e, "outlet_plane", m.outlet_plane);
  }
  if (m.has_bounds) {
    e << YAML::Key << "bounds_cm" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "lo" << YAML::Value;
    emit_vec(e, m.bounds_lo);
    e << YAML::Key << "hi" << YAML::Value;
    emit_vec(e, m.bounds_hi);
    e << YAML::EndMap;
  }
  if (m.has_mesh) {
    e << YAML::Key << "mesh" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "vertices" << YAML::Value << m.mesh_vertices;
    e << YAML::Key << "triangles" << YAML::Value << m.mesh_triangles;
    e << YAML::Key << "ring_points" << YAML::Value << m.mesh_ring_points;
    e << YAML::Key << "spacing_cm" << YAML::Value << m.mesh_spacing_cm;
    e << YAML::Key << "centreline_length_cm" << YAML::Value << m.mesh_centreline_length_cm;
    e << YAML::EndMap;
  }
  if (m.has_provenance) {
    e << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "program" << YAML::Value << m.program;
    e << YAML::Key << "parameter_file" << YAML::Value << m.parameter_file;
    e << YAML::Key << "parameter_sha256" << YAML::Value << m.parameter_sha256;
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace hv
