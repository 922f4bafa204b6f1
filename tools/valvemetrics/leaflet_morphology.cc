#include "tools/valvemetrics/leaflet_morphology.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace hv::metrics {

std::vector<LeafletMorphology> leaflet_morphology(const LocalVertex& X, int layers, int j_max,
                                                  int k_max, int n_leaflets, double d) {
  if (layers < 1 || k_max < 2 || n_leaflets < 1 || j_max % n_leaflets != 0 ||
      (j_max / n_leaflets) < 2 || (j_max / n_leaflets) % 2 != 0 || !(d > 0))
    throw std::invalid_argument("leaflet morphology: bad index space");
  const int n_each = j_max / n_leaflets;
  const int ventricular = layers - 1;  // the reference's layer 3 of 3
  const double r = 0.5 * d;
  std::vector<LeafletMorphology> out;
  for (int c = 0; c < n_leaflets; ++c) {
    LeafletMorphology m;
    const int jc = c * n_each + n_each / 2 - 1;
    for (int k = 1; k < k_max; ++k) m.geometric_height_cm += (X(0, jc, k) - X(0, jc, k - 1)).norm();
    m.effective_height_cm = X(0, jc, k_max - 1).z();
    double zmin = std::numeric_limits<double>::infinity();
    for (int j = c * n_each; j < (c + 1) * n_each - 1; ++j)
      for (int k = 0; k < k_max; ++k) zmin = std::min(zmin, X(ventricular, j, k).z());
    m.billow_cm = zmin;
    m.effective_height_min_cm = m.effective_height_cm - m.billow_cm;
    for (int j = c * n_each; j <= (c + 1) * n_each - 1; ++j) {
      int jm = (j - 1 + j_max) % j_max;
      m.free_edge_length_cm += (X(0, j, k_max - 1) - X(0, jm, k_max - 1)).norm();
    }
    m.gh_over_r = m.geometric_height_cm / r;
    m.eh_over_gh = m.effective_height_cm / m.geometric_height_cm;
    m.ehmin_over_gh = m.effective_height_min_cm / m.geometric_height_cm;
    m.f_over_d = m.free_edge_length_cm / d;
    out.push_back(m);
  }
  return out;
}

}  // namespace hv::metrics
