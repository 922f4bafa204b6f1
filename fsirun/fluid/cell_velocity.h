// Cell-centred velocity for output: each component is the average of the cell's two faces
// normal to it (u_c = (u_{i-1/2} + u_{i+1/2}) / 2), cm/s, 3 components per cell, x fastest.
#pragma once

#include <vector>

#include "fsirun/fluid/navier_stokes.h"

namespace hv::fsi {

std::vector<double> cell_centred_velocity(const NavierStokes& ns);

}  // namespace hv::fsi
