// Triangle surfaces through assimp: read a vessel surface (STL/OBJ/PLY/...), write binary
// STL. Coordinates in whatever units the caller says (fsirun/aortic/vessel.cc converts mm to cm).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace hv {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

// All meshes of the file merged into one, identical vertices joined (aiProcess_
// JoinIdenticalVertices), polygons triangulated. A missing/unreadable file or a file without
// triangles throws hv::InputError naming the file.
TriangleMesh read_surface(const std::string& path);

// Binary STL through assimp's "stlb" exporter, written atomically (hv::write_file_atomic).
void write_stl(const std::string& path, const TriangleMesh& mesh);

// Boundary loops: edges used by exactly one triangle, chained into closed loops (in the
// orientation of their triangles). Edges used by 3+ triangles are counted in `nonmanifold`.
struct MeshEdges {
  std::vector<std::vector<int>> boundary_loops;
  long nonmanifold = 0;
  long boundary_edges = 0;
  long interior_edges = 0;
  bool consistently_oriented = true;  // every interior edge traversed once each way
};
MeshEdges analyse_edges(const TriangleMesh& mesh);

}  // namespace hv
