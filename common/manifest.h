// The valve manifest `valve.yaml`: what fsirun and valvemetrics need that the IBAMR text
// formats cannot carry (architecture.md, "Valve directory").
//
// Index map (0-based everywhere): leaflet vertex of layer l in [0, layers), circumferential
// column j in [0, j_max), radial row k in [0, k_max) is
//     vertex = layer_offset[l] + k * j_max + j
// in the leaflet structure <name>.vertex. Column j corresponds to valvegen-spec's 1-based
// j+1, i.e. angle theta = 2 pi (j+1) / N; k = 0 is the annulus, k = k_max-1 the free edge.
// Leaflet c (0-based) owns columns [c*N_each, (c+1)*N_each - 1) with its commissure columns
// at (c+1)*N_each - 1. Split vertices and the meter ring come after the layer blocks.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace hv {

struct AnnulusFrame {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();      // cm, centre of the virtual basal ring
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();     // unit axis, ventricle -> aorta
  Eigen::Vector3d reference = Eigen::Vector3d::UnitX();  // unit, toward the commissure at theta = 0
};

struct ValveManifest {
  int format_version = 1;
  std::string name;           // leaflet structure base name: <name>.vertex, ...
  std::string scaffold_name;  // scaffold structure base name (<name>_scaffold)
  std::string units = "cm";
  int N = 0;
  int n_leaflets = 2;
  int j_max = 0, k_max = 0;
  int layers = 3;
  std::vector<long> layer_offset;  // first vertex of each layer block
  long ring_offset = 0;            // first vertex of the meter ring (j_max points)
  long ring_count = 0;
  long n_vertices = 0;  // vertices in <name>.vertex
  double thickness_cm = 0.044;
  AnnulusFrame frame;
  double annulus_diameter_cm = 2.5;
  double b_circ = 0.0, b_rad = 0.0;       // exponential-law rates of spring functions 2 and 3
  std::map<std::string, double> summary;  // e.g. free_edge_rest_length_cm
  std::map<std::string, std::string> provenance;  // parameter_file, parameter_sha256, version, ...

  long vertex(int layer, int j, int k) const { return layer_offset[layer] + long(k) * j_max + j; }
  int n_each() const { return j_max / n_leaflets; }
};

// Read/write <dir>/valve.yaml (write is atomic). Read validates like any parameter file.
ValveManifest read_manifest(const std::string& path);
void write_manifest(const std::string& path, const ValveManifest& m);

}  // namespace hv
