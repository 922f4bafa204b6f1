// Spring links of the leaflet mesh (valvegen-spec.md §1.1, §1.5) and the two force laws on them.
//
// A link joins nodes a -> b, either circumferential (b = (j+1, k), wrap at j_max) or radial
// (b = (j, k+1)); it is stored at its owner (j, k) = position of a. Links between two bc nodes
// carry no force on any unknown and are left out.
#pragma once

#include <cmath>
#include <vector>

#include "valvegen/valve_mesh.h"

namespace hv::valvegen {

enum class LinkDir { kCirc = 0, kRad = 1 };

struct Link {
  int a = 0, b = 0;  // node ids; the owner index is a
  LinkDir dir = LinkDir::kCirc;
};

// All links with at least one interior endpoint under the mesh's current bc set.
std::vector<Link> build_links(const ValveMesh& mesh);
// All links regardless of bc (for rest lengths of the whole mesh and for output).
std::vector<Link> build_all_links(const ValveMesh& mesh);

// Decreasing tension (§2.1): T(L) = a L^2 / ((c du)^2 + L^2); link force du T(L) in dyn.
struct DecreasingTension {
  double a = 0.0;     // alpha or beta (dyn per unit parameter length)
  double cdu2 = 0.0;  // (c du)^2, cm^2
  double du = 0.0;
  // Force magnitude f(L) = du T(L) and its derivative f'(L).
  void eval(double L, double& f, double& df) const {
    const double L2 = L * L, den = cdu2 + L2;
    f = du * a * L2 / den;
    df = du * a * 2.0 * L * cdu2 / (den * den);
  }
};

// Exponential law (§3.3): E = L/R - 1, f = kappa (exp(b E) - 1) for E >= 0, else 0.
struct ExponentialLaw {
  double kappa = 0.0;  // dyn
  double R = 0.0;      // rest length, cm
  double b = 0.0;      // rate
  void eval(double L, double& f, double& df) const {
    const double E = L / R - 1.0;
    if (E < 0.0) {
      f = 0.0;
      df = 0.0;
      return;
    }
    const double e = std::exp(b * E);
    f = kappa * (e - 1.0);
    df = kappa * b * e / R;
  }
};

}  // namespace hv::valvegen
