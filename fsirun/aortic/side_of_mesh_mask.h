// The alternative inside/outside mask: CGAL::Side_of_triangle_mesh on the CLOSED (capped)
// vessel surface, evaluated at the same node lattice as the flood fill (vessel.h), so the two
// are interchangeable (vessel.mask: side_of_mesh). No marked shell: a node is outside iff it
// lies outside the closed surface (on-boundary counts as inside), so the lumen is not shrunk
// by the 2x2x2 marking of the flood fill.
#pragma once

#include "fsirun/aortic/surface_mesh.h"
#include "fsirun/aortic/vessel.h"
#include "fsirun/mac_grid.h"

namespace hv::fsi::aortic {

// Throws hv::InputError (label = the surface file) if the surface is not closed.
LatticeMask side_of_mesh_mask(const TriangleMesh& closed_cm, const MacGrid& g, const std::string& label);

}  // namespace hv::fsi::aortic
