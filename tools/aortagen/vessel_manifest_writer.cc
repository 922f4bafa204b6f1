#include "tools/aortagen/vessel_manifest_writer.h"

#include <cmath>
#include <filesystem>

#include "common/atomic_file.h"
#include "common/cli.h"
#include "common/structure_io.h"

namespace hv::aortagen {

namespace {

// "+x" .. "-z" when the normal is a coordinate axis to 1e-9, else "none".
std::string face_of(const Eigen::Vector3d& n) {
  for (int d = 0; d < 3; ++d) {
    if (std::abs(std::abs(n[d]) - 1) < 1e-9) return std::string(n[d] > 0 ? "+" : "-") + "xyz"[d];
  }
  return "none";
}

PlaneSpec plane_spec(const Plane& p) { return {p.origin, p.normal}; }

}  // namespace

VesselManifest vessel_manifest(const Aorta& a, const AortaParams& p, const OutputNames& n,
                               const std::string& parameter_file,
                               const std::string& parameter_sha256) {
  VesselManifest m;
  m.units = "cm";
  m.surface = n.base + ".stl";
  m.capped_surface = n.base + "_capped.stl";
  m.inlet_ring = n.base + "_inlet.vertex";
  m.outlet_ring = n.base + "_outlet.vertex";
  // The box face each ring lies on: its outward normal is -(flow direction) at the inlet
  // and +(flow direction) at the outlet.
  m.inlet_face = face_of(-a.inlet.normal);
  m.outlet_face = face_of(a.outlet.normal);
  m.annulus_diameter_cm = p.annulus_diameter_cm;
  m.annulus_frame = plane_spec(a.annulus);
  const Eigen::Vector3d ax = p.axis.normalized();
  m.annulus_reference = (p.reference - p.reference.dot(ax) * ax).normalized();
  m.lvot_plane = plane_spec(a.lvot);
  m.stj_plane = plane_spec(a.stj);
  m.has_ring_planes = true;
  m.inlet_plane = plane_spec(a.inlet);
  m.outlet_plane = plane_spec(a.outlet);
  m.has_bounds = true;
  m.bounds_lo = m.bounds_hi = a.capped.vertices[0];
  for (const auto& v : a.capped.vertices)
    m.bounds_lo = m.bounds_lo.cwiseMin(v), m.bounds_hi = m.bounds_hi.cwiseMax(v);
  m.has_mesh = true;
  m.mesh_vertices = long(a.wall.vertices.size());
  m.mesh_triangles = long(a.wall.triangles.size());
  m.mesh_ring_points = a.n_theta;
  m.mesh_spacing_cm = p.spacing_cm;
  m.mesh_centreline_length_cm = a.length_cm;
  m.has_provenance = true;
  m.program = std::string("aortagen ") + version_string();
  m.parameter_file = parameter_file;
  m.parameter_sha256 = parameter_sha256;
  return m;
}

void write_outputs(const std::string& dir, const Aorta& a, const AortaParams& p,
                   const OutputNames& n, const std::string& parameter_file,
                   const std::string& parameter_sha256, const std::string& resolved_config) {
  namespace fs = std::filesystem;
  make_directories(dir);
  auto at = [&](const std::string& f) { return (fs::path(dir) / f).string(); };
  write_stl(at(n.base + ".stl"), a.wall);
  write_stl(at(n.base + "_capped.stl"), a.capped);
  write_vertex_file(at(n.base + "_inlet.vertex"), a.inlet_ring);
  write_vertex_file(at(n.base + "_outlet.vertex"), a.outlet_ring);
  write_file_atomic(at("config.yaml"), resolved_config);
  // vessel.yaml last: its presence means the folder is complete
  write_file_atomic(at("vessel.yaml"), vessel_manifest_yaml(vessel_manifest(a, p, n, parameter_file,
                                                                            parameter_sha256)));
}

}  // namespace hv::aortagen
