// vessel.yaml: the manifest of a vessel folder (written by tools/aortagen, or by hand for a
// patient surface; read by fsirun/aortic/vessel.h). Format version 1, lengths in cm; the keys
// are listed in params/vessels/README.md. Surfaces and rings are files in the same folder.
#pragma once

#include <Eigen/Core>
#include <string>

namespace hv {

struct PlaneSpec {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

struct VesselManifest {
  std::string dir;           // folder of vessel.yaml (set by the reader)
  std::string units = "cm";  // of the surface (rings are always cm)
  // File names: as written, relative to the folder; read_vessel_manifest resolves them
  // against dir.
  std::string surface, capped_surface, inlet_ring, outlet_ring;
  std::string inlet_face = "none", outlet_face = "none";  // "+x", ... or "none"
  double annulus_diameter_cm = 2.5;
  PlaneSpec annulus_frame;  // centre + axis (ventricle -> aorta)
  Eigen::Vector3d annulus_reference = Eigen::Vector3d::UnitX();
  PlaneSpec lvot_plane, stj_plane;

  // Informational blocks (aortagen writes them; the reader checks and keeps them).
  bool has_ring_planes = false;
  PlaneSpec inlet_plane, outlet_plane;
  bool has_bounds = false;
  Eigen::Vector3d bounds_lo = Eigen::Vector3d::Zero(), bounds_hi = Eigen::Vector3d::Zero();
  bool has_mesh = false;
  long mesh_vertices = 0, mesh_triangles = 0, mesh_ring_points = 0;
  double mesh_spacing_cm = 0.0, mesh_centreline_length_cm = 0.0;
  bool has_provenance = false;
  std::string program, parameter_file, parameter_sha256;
};

// Reads and validates path (hv::ParamMap: unknown keys are errors naming file:line:col);
// normals are normalized. Throws hv::InputError.
VesselManifest read_vessel_manifest(const std::string& path);

// The vessel.yaml text of m (every block; components below 1e-15 written as 0).
std::string vessel_manifest_yaml(const VesselManifest& m);

}  // namespace hv
