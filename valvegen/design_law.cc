#include "valvegen/design_law.h"

namespace hv::valvegen {

DecreasingTension design_law_of(const ValveMesh& mesh, const Link& link,
                                const DesignCoefficients& c) {
  const double tb = c.tension_base(), du = mesh.du();
  DecreasingTension law;
  law.du = du;
  double cdec;
  if (link.dir == LinkDir::kCirc) {
    const double w = double(mesh.row(link.a)) / (mesh.k_max() - 1);
    cdec = c.dec_base * ((1.0 - w) * c.c_circ_dec_annulus + w * c.c_circ_dec);
    law.a = c.alpha_rel * tb;
  } else {
    cdec = c.dec_base * c.c_rad_dec;
    law.a = c.beta_rel * tb;
  }
  law.cdu2 = (cdec * du) * (cdec * du);
  return law;
}

std::vector<DecreasingTension> design_laws(const ValveMesh& mesh, const std::vector<Link>& links,
                                           const DesignCoefficients& c) {
  std::vector<DecreasingTension> out;
  out.reserve(links.size());
  for (const Link& l : links) out.push_back(design_law_of(mesh, l, c));
  return out;
}

}  // namespace hv::valvegen
