// The alternative inside/outside mask: CGAL::Side_of_triangle_mesh on the CLOSED (capped)
// vessel surface (vessel.mask: side_of_mesh). No marked shell: a node is outside iff it lies
// outside the closed surface (on-boundary counts as inside), so the lumen is not shrunk by the
// 2x2x2 marking of the flood fill. The nodes are the lattice lo + (h/2) i, which holds every
// face DOF (a face coordinate along its axis, cell centres along the others) and every cell
// centre, and a position takes its nearest node (LatticeMask::nearest): each DOF is damped by
// the side of the wall it lies on. (The flood fill's floor lookup on the h lattice would give
// a DOF the side of a point up to h below it in each axis: the lumen shifted by h/2 toward
// +x, +y, +z, the wall moved half a cell into the vessel on the lower sides.)
#pragma once

#include "common/surface_mesh.h"
#include "fsirun/aortic/vessel.h"
#include "fsirun/fluid/mac_grid.h"

namespace hv::fsi::aortic {

// Throws hv::InputError (label = the surface file) if the surface is not closed.
LatticeMask side_of_mesh_mask(const TriangleMesh& closed_cm, const MacGrid& g,
                              const std::string& label);

}  // namespace hv::fsi::aortic
