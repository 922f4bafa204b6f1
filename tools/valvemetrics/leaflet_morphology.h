// Diastolic leaflet morphology (fsi-spec.md §5.4, with the review's column ranges), in the
// local annulus frame (annulus plane z = 0), per leaflet c (0-based) of N_each = j_max /
// n_leaflets columns. With the manifest's 0-based columns (column j = Matlab j + 1):
//   centre column      j_c = c N_each + N_each/2 - 1
//   G_h   = sum_{k=1}^{k_max-1} |X(j_c,k) - X(j_c,k-1)|    layer 0 (arc length, centre fibre)
//   E_h   = z of X(j_c, k_max-1)                            layer 0 (free-edge centre height)
//   billow (min_height_center) = min z over the LAST layer, j in [c N_each, (c+1) N_each - 1)
//          (the leaflet's columns without its commissure column), all k
//   E_h,min = E_h - billow
//   F     = sum_{j=c N_each}^{(c+1) N_each - 1} |X(j,k_max-1) - X(j-1,k_max-1)|  (j-1 wraps)
//   ratios G_h/r, E_h/G_h, E_h,min/G_h, F/d with d = 2 r the annulus diameter.
// All lengths in cm.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace hv::metrics {

struct LeafletMorphology {
  double geometric_height_cm = 0;      // G_h
  double effective_height_cm = 0;      // E_h
  double billow_cm = 0;                // min_height_center
  double effective_height_min_cm = 0;  // E_h,min
  double free_edge_length_cm = 0;      // F
  double gh_over_r = 0, eh_over_gh = 0, ehmin_over_gh = 0, f_over_d = 0;
};

// local(layer, j, k): the leaflet vertex in the local frame.
using LocalVertex = std::function<Eigen::Vector3d(int layer, int j, int k)>;

std::vector<LeafletMorphology> leaflet_morphology(const LocalVertex& local, int layers, int j_max,
                                                  int k_max, int n_leaflets,
                                                  double annulus_diameter_cm);

}  // namespace hv::metrics
