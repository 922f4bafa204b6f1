#include "valvegen/reference_config.h"

#include <cmath>

namespace hv::valvegen {

ReferenceConfig build_reference(const ValveMesh& mesh, const std::vector<Vec3>& X,
                                const DesignCoefficients& design, const ReferenceLaw& law) {
  ReferenceConfig ref;
  ref.law = law;
  const int n = mesh.n_nodes();
  ref.R_u.assign(n, 0.0);
  ref.k_u.assign(n, 0.0);
  ref.R_v.assign(n, 0.0);
  ref.k_v.assign(n, 0.0);
  const double den_c = std::exp(law.b_circ * law.strain_circ) - 1.0;
  const double den_r = std::exp(law.b_rad * law.strain_rad) - 1.0;
  for (const Link& l : build_links(mesh)) {
    const double L = (X[l.b] - X[l.a]).norm();
    double f, df;
    design_law_of(mesh, l, design).eval(L, f, df);
    if (l.dir == LinkDir::kCirc) {
      ref.R_u[l.a] = L / (1.0 + law.strain_circ);
      ref.k_u[l.a] = f / den_c;
    } else {
      ref.R_v[l.a] = L / (1.0 + law.strain_rad);
      ref.k_v[l.a] = f / den_r;
    }
  }
  return ref;
}

std::vector<int> free_edge_link_owners(const ValveMesh& m, int leaflet) {
  std::vector<int> owners;
  const int kf = m.k_max() - 1;
  int j = leaflet == 0 ? m.j_max() - 1 : leaflet * m.n_each() - 1;
  for (int i = 0; i < m.n_each(); ++i) {
    owners.push_back(m.node(j, kf));
    j = m.j_next(j);
  }
  return owners;
}

DesignSummary summarize(const ValveMesh& m, const std::vector<Vec3>& X, const ReferenceConfig& ref,
                        int leaflet) {
  DesignSummary s;
  for (int a : free_edge_link_owners(m, leaflet)) {
    const int b = m.node(m.j_next(m.col(a)), m.row(a));
    s.free_edge_loaded_cm += (X[b] - X[a]).norm();
    s.free_edge_rest_cm += ref.R_u[a];
  }
  const int jc = leaflet * m.n_each() + m.n_each() / 2 - 1;
  for (int k = 0; k + 1 < m.k_max(); ++k) {
    s.radial_height_loaded_cm += (X[m.node(jc, k + 1)] - X[m.node(jc, k)]).norm();
    s.radial_height_rest_cm += ref.R_v[m.node(jc, k)];
  }
  return s;
}

}  // namespace hv::valvegen
