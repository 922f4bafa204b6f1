#include "tools/aortagen/vessel_manifest_writer.h"

#include "common/atomic_file.h"
#include "common/cli.h"
#include "common/structure_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

namespace hv::aortagen {

namespace {

void emit_vec(YAML::Emitter& e, const Eigen::Vector3d& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) e << (std::abs(v[i]) < 1e-15 ? 0.0 : v[i]);
  e << YAML::EndSeq;
}

void emit_plane(YAML::Emitter& e, const char* key, const Plane& p) {
  e << YAML::Key << key << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "origin_cm" << YAML::Value;
  emit_vec(e, p.origin);
  e << YAML::Key << "normal" << YAML::Value;
  emit_vec(e, p.normal);
  e << YAML::EndMap;
}

// "+x" .. "-z" when the normal is a coordinate axis to 1e-9, else "none".
std::string face_of(const Eigen::Vector3d& n) {
  for (int d = 0; d < 3; ++d) {
    if (std::abs(std::abs(n[d]) - 1) < 1e-9) return std::string(n[d] > 0 ? "+" : "-") + "xyz"[d];
  }
  return "none";
}

}  // namespace

std::string vessel_yaml(const Aorta& a, const AortaParams& p, const OutputNames& n,
                        const std::string& parameter_file, const std::string& parameter_sha256) {
  Eigen::Vector3d lo = a.capped.vertices[0], hi = lo;
  for (const auto& v : a.capped.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  YAML::Emitter e;
  e.SetDoublePrecision(15);
  e << YAML::BeginMap;
  e << YAML::Key << "format_version" << YAML::Value << 1;
  e << YAML::Key << "units" << YAML::Value << "cm";
  e << YAML::Key << "surface" << YAML::Value << n.base + ".stl";
  e << YAML::Key << "capped_surface" << YAML::Value << n.base + "_capped.stl";
  e << YAML::Key << "inlet_ring" << YAML::Value << n.base + "_inlet.vertex";
  e << YAML::Key << "outlet_ring" << YAML::Value << n.base + "_outlet.vertex";
  // The box face each ring lies on: its outward normal is -(flow direction) at the inlet
  // and +(flow direction) at the outlet.
  e << YAML::Key << "inlet_face" << YAML::Value << face_of(-a.inlet.normal);
  e << YAML::Key << "outlet_face" << YAML::Value << face_of(a.outlet.normal);
  e << YAML::Key << "annulus_diameter_cm" << YAML::Value << p.annulus_diameter_cm;
  e << YAML::Key << "annulus_frame" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "centre_cm" << YAML::Value;
  emit_vec(e, a.annulus.origin);
  e << YAML::Key << "normal" << YAML::Value;
  emit_vec(e, a.annulus.normal);
  e << YAML::Key << "reference" << YAML::Value;
  const Eigen::Vector3d ax = p.axis.normalized();
  emit_vec(e, (p.reference - p.reference.dot(ax) * ax).normalized());
  e << YAML::EndMap;
  emit_plane(e, "lvot_plane", a.lvot);
  emit_plane(e, "stj_plane", a.stj);
  emit_plane(e, "inlet_plane", a.inlet);
  emit_plane(e, "outlet_plane", a.outlet);
  e << YAML::Key << "bounds_cm" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "lo" << YAML::Value;
  emit_vec(e, lo);
  e << YAML::Key << "hi" << YAML::Value;
  emit_vec(e, hi);
  e << YAML::EndMap;
  e << YAML::Key << "mesh" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "vertices" << YAML::Value << a.wall.vertices.size();
  e << YAML::Key << "triangles" << YAML::Value << a.wall.triangles.size();
  e << YAML::Key << "ring_points" << YAML::Value << a.n_theta;
  e << YAML::Key << "spacing_cm" << YAML::Value << p.spacing_cm;
  e << YAML::Key << "centreline_length_cm" << YAML::Value << a.length_cm;
  e << YAML::EndMap;
  e << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "program" << YAML::Value << std::string("aortagen ") + version_string();
  e << YAML::Key << "parameter_file" << YAML::Value << parameter_file;
  e << YAML::Key << "parameter_sha256" << YAML::Value << parameter_sha256;
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

void write_outputs(const std::string& dir, const Aorta& a, const AortaParams& p,
                   const OutputNames& n, const std::string& parameter_file,
                   const std::string& parameter_sha256, const std::string& resolved_config) {
  namespace fs = std::filesystem;
  make_directories(dir);
  auto at = [&](const std::string& f) { return (fs::path(dir) / f).string(); };
  fsi::aortic::write_stl(at(n.base + ".stl"), a.wall);
  fsi::aortic::write_stl(at(n.base + "_capped.stl"), a.capped);
  write_vertex_file(at(n.base + "_inlet.vertex"), a.inlet_ring);
  write_vertex_file(at(n.base + "_outlet.vertex"), a.outlet_ring);
  write_file_atomic(at("config.yaml"), resolved_config);
  // vessel.yaml last: its presence means the folder is complete
  write_file_atomic(at("vessel.yaml"), vessel_yaml(a, p, n, parameter_file, parameter_sha256));
}

}  // namespace hv::aortagen
