#include "fsirun/fluid/cell_velocity.h"

namespace hv::fsi {

std::vector<double> cell_centred_velocity(const NavierStokes& ns) {
  const MacGrid& g = ns.grid();
  const auto& u = ns.velocity();
  std::vector<double> out(3 * g.n_cells());
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const size_t c = g.cell_index(i, j, k);
        const int idx[3] = {i, j, k};
        for (int d = 0; d < 3; ++d) {
          int hi[3] = {i, j, k};
          hi[d] =
              (g.periodic[d] && idx[d] + 1 == g.n[d]) ? 0 : idx[d] + 1;  // upper face of the cell
          out[3 * c + d] = 0.5 * (u.c[d][g.face_index(d, i, j, k)] +
                                  u.c[d][g.face_index(d, hi[0], hi[1], hi[2])]);
        }
      }
  return out;
}

}  // namespace hv::fsi
