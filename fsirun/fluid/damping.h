// Brinkman damping fields (fsi-spec.md §2.5): a coefficient kappa >= 0 (g/(cm^3 s)) per face
// DOF of each velocity component, applied implicitly, (rho/dt + kappa) u* = ..., so a damped
// region is held still without limiting dt. The reference uses kappa = 0.25 rho / dt.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "fsirun/fluid/mac_grid.h"

namespace hv::fsi {

using DampingField = std::array<std::vector<double>, 3>;

inline double reference_kappa(double rho, double dt) { return 0.25 * rho / dt; }

// kappa * mask(x) at every face DOF position x of every component (mask(x) in [0, 1]).
DampingField damping_from_mask(const MacGrid& g, double kappa,
                               const std::function<double(const Eigen::Vector3d&)>& mask);

// kappa outside the infinite cylinder of radius R about the line through `centre` along
// `axis` (a rigid pipe wall for a fluid-only Hagen-Poiseuille problem).
DampingField damping_outside_cylinder(const MacGrid& g, int axis, const Eigen::Vector3d& centre,
                                      double radius, double kappa);

// Raises kappa to at least `kappa` at every face DOF within `radius` of one of the points
// (periodic axes wrap): a rigid structure held by the fluid's damping instead of target
// markers (performance.md: "no marker work where nothing moves"). Empty components of k are
// first filled with zeros. Returns the number of DOFs it raised.
size_t hold_near_points(const MacGrid& g, const std::vector<Eigen::Vector3d>& points, double radius,
                        double kappa, DampingField& k);

}  // namespace hv::fsi
