#include "valvegen/links.h"

namespace hv::valvegen {

namespace {
std::vector<Link> links_impl(const ValveMesh& m, bool skip_bc_pairs) {
  std::vector<Link> out;
  out.reserve(2 * m.n_nodes());
  const auto& bc = m.is_bc();
  for (int k = 0; k < m.k_max(); ++k)
    for (int j = 0; j < m.j_max(); ++j) {
      const int a = m.node(j, k);
      const int bu = m.node(m.j_next(j), k);
      if (!(skip_bc_pairs && bc[a] && bc[bu])) out.push_back({a, bu, LinkDir::kCirc});
      if (k + 1 < m.k_max()) {
        const int bv = m.node(j, k + 1);
        if (!(skip_bc_pairs && bc[a] && bc[bv])) out.push_back({a, bv, LinkDir::kRad});
      }
    }
  return out;
}
}  // namespace

std::vector<Link> build_links(const ValveMesh& mesh) { return links_impl(mesh, true); }
std::vector<Link> build_all_links(const ValveMesh& mesh) { return links_impl(mesh, false); }

}  // namespace hv::valvegen
