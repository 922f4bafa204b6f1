// The run's state where it starts: the initial velocity of a box-only run, and the fluid's and
// the markers' entries of a checkpoint (fsirun/aortic/checkpoint.h).
#pragma once

#include "fsirun/aortic/checkpoint.h"
#include "fsirun/fluid/navier_stokes.h"
#include "fsirun/ib/ib_method.h"
#include "fsirun/run/run_config.h"

namespace hv::fsi {

// `initial:` of the run file: zero, uniform, or the 2-D Taylor-Green vortex
//   u = A sin(kx x) cos(ky y), v = -A (kx/ky) cos(kx x) sin(ky y),  k = 2 pi / box length;
// then the wall conditions on u, and p = 0.
void set_initial_condition(const RunConfig& c, NavierStokes& ns);

// fluid/u, fluid/h_prev (each component after the other), fluid/p, fluid/t, fluid/step.
void save_fluid_state(const NavierStokes& ns, aortic::Checkpoint& c);
// The same back; throws hv::InputError where an entry does not fit this grid.
const FluidState& restore_fluid_state(const aortic::Checkpoint& c, NavierStokes& ns);

// ib/X, ib/U: the markers' positions and velocities, x y z per marker.
void save_markers(const ib::IBMethod& ib, aortic::Checkpoint& c);
// The positions back (the velocities follow from them: IBMethod::initialize).
void restore_markers(const aortic::Checkpoint& c, ib::IBMethod& ib, NavierStokes& ns);

}  // namespace hv::fsi
