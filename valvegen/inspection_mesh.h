// Inspection meshes of the leaflets: <name>.vtp (VTK XML PolyData through common/vtk_xml.h, with
// stretch and tension as point data) and STL/PLY/OBJ copies written through assimp.
// Both use the layer grid points (no split vertices); each grid cell
// (j,k)-(j+1,k)-(j+1,k+1)-(j,k+1) is one quad in the .vtp and two triangles in the assimp meshes.
#pragma once

#include <string>
#include <vector>

#include "valvegen/ibamr_output.h"

namespace hv::valvegen {

// "stl,ply,obj" -> {"stl","ply","obj"}; throws hv::InputError for anything else.
std::vector<std::string> parse_export_formats(const std::string& list);

void write_leaflet_vtp(const std::string& path, const ValveMesh& mesh, const ValveStructures& s,
                       int layers);
// Returns the number of triangles written.
long export_leaflet_mesh(const std::string& path, const std::string& format, const ValveMesh& mesh,
                         const ValveStructures& s, int layers);

}  // namespace hv::valvegen
