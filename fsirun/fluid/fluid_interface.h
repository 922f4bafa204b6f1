// The seam between the fluid solver and the immersed-boundary method.
//
// The IB method (fsirun/ib/) drives a time step through this interface only:
//   predict markers, compute Lagrangian forces, spread them to `body_force`,
//   fluid.advance(body_force, dt), interpolate from fluid.velocity() (u^n and u^{n+1}),
//   correct markers.
// The Navier-Stokes solver (fsirun/fluid/navier_stokes.*) implements it.
#pragma once

#include "fsirun/fluid/mac_grid.h"

namespace hv::fsi {

// How the IB kernel folds weight that falls beyond a box face (fsi-spec.md §4.2, "physical-
// boundary handling"): ghost = -mirror for a Dirichlet component, ghost = +mirror for the
// normal component on a traction face; periodic wraps.
enum class GhostRule { kPeriodic, kOdd, kEven };

class FluidInterface {
 public:
  virtual ~FluidInterface() = default;
  virtual const MacGrid& grid() const = 0;
  // Current velocity u^n (cm/s) on faces.
  virtual const FaceField& velocity() const = 0;
  // Velocity at the start of the last advance() (u^n while velocity() holds u^{n+1}).
  virtual const FaceField& previous_velocity() const = 0;
  // Advance u^n -> u^{n+1}, p^{n+1/2}, with an Eulerian body force density f (dyn/cm^3) on
  // the velocity faces, over dt (s). Called once per step (not per point: the virtual call
  // is outside the hot loops).
  virtual void advance(const FaceField& body_force, double dt) = 0;
  // Ghost rule of velocity component d beyond face (axis, side); see GhostRule.
  virtual GhostRule ghost_rule(int component, int axis, int side) const = 0;
  virtual double time() const = 0;
};

}  // namespace hv::fsi
